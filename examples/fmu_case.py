"""What the example scripts share: an FMU's model description by variable name, and their --set NAME=VALUE
start values (a number, true/false, or an enumeration item by name). Copy it with the scripts that import it."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from fmpy import read_model_description


# The blade's tip deflections, root loads and hub loads (hub frame), in the order the scripts write them.
TIP_ROOT_HUB = [
    "tip.lag",
    "tip.flap",
    "tip.twist",
    "tip.axial",
    "root.tension",
    "root.lag_shear",
    "root.flap_shear",
    "root.torque",
    "root.lag_moment",
    "root.flap_moment",
    "hub.force_x",
    "hub.force_y",
    "hub.force_z",
    "hub.moment_x",
    "hub.moment_y",
    "hub.moment_z",
]


class Model:
    """The FMU's model description, by variable name."""

    def __init__(self, fmu_path: Path | str):
        self.md = read_model_description(str(fmu_path))
        self.vars = {v.name: v for v in self.md.modelVariables}

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def enum_items(self, name: str) -> dict[str, int]:
        return {it.name: int(it.value) for it in self.vars[name].declaredType.items}

    def start(self, name: str):
        v = self.vars[name]
        if v.type == "Real":
            return float(v.start)
        if v.type in ("Integer", "Enumeration"):
            return int(v.start)
        if v.type == "Boolean":
            return v.start in ("true", "1")
        return v.start

    def parse(self, name: str, text: str):
        """A --set value: a number, true/false, or an enumeration item by name."""
        v, text = self.vars[name], text.strip()
        if v.type == "Real":
            return float(text)
        if v.type == "Enumeration" and not text.lstrip("-").isdigit():
            items = self.enum_items(name)
            if text not in items:
                raise ValueError(f"{name} takes one of {sorted(items)}")
            return items[text]
        if v.type in ("Integer", "Enumeration"):
            return int(text)
        if v.type == "Boolean":
            return text.lower() in ("1", "true", "yes", "on")
        return text


def parse_sets(items: list[str], model: Model) -> dict:
    values = {}
    for item in items:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep or name not in model.vars:
            sys.exit(f"--set {item!r}: expected NAME=VALUE with NAME a variable of the FMU")
        try:
            values[name] = model.parse(name, text)
        except ValueError as e:
            sys.exit(f"--set {item!r}: {e}")
    return values


def set_start_values(fmu, model: Model, start_values: dict) -> None:
    """Sets each start value with the FMI setter of its variable's type (fmpy's FMU2Slave)."""
    for name, value in start_values.items():
        v = model.vars[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [value])
        elif v.type in ("Integer", "Enumeration"):
            fmu.setInteger([v.valueReference], [value])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [value])
        else:
            fmu.setString([v.valueReference], [value])


def start_up_parser(doc: str, root: Path, collective: float, set_example: str) -> argparse.ArgumentParser:
    """The command line the seed's start-up scripts share: the FMU, where to write, the run's length and
    steps, the aerodynamics switch and collective, and --set start values. A script adds its own."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=doc)
    parser.add_argument("--fmu", type=Path, default=root / "dist" / "RotorBlade.fmu")
    parser.add_argument("--output-dir", type=Path, default=root / "results")
    parser.add_argument("--stop-time", type=float, default=15.0, help="s (seed: 15)")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step, s (seed dt: 1 ms)")
    parser.add_argument("--output-interval", type=float, default=1e-3, help="time-series samples, s")
    parser.add_argument("--no-aero", action="store_true",
                        help="the structural-only case: aero.enabled = false (default: hover aerodynamics)")
    parser.add_argument("--collective", type=float, default=None,
                        help=f"collective pitch control.collective, rad (default {collective} with the "
                             "aerodynamics, 0 without)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help=f"a start value (repeatable, wins over the case's), e.g. {set_example}")
    return parser


def load_model(fmu: Path) -> Model:
    """The FMU's model description; exits with a hint when the FMU has not been built."""
    if not fmu.is_file():
        sys.exit(f"{fmu} is missing: build it with `make fmu`")
    return Model(fmu)
