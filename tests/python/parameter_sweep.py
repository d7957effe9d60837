"""The sweep of extremes over every Real and Integer parameter of every FMU (issue 12): the cases,
and a worker that runs them one after another in its own process (see test_parameter_extremes.py,
which starts the workers, times each case and restarts a worker that died or hung).

Worker protocol: `python parameter_sweep.py DIST` reads one JSON case per line on stdin
(`[fmu, variable, value]`, value a number or "nan"/"inf"/"-inf") and answers, per case, a line
`start` when it begins and a JSON `[verdict, detail]` line when it ends.
"""

from __future__ import annotations

import json
import math
import random
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from conftest import FMI2_ERROR, ModelInfo, Slave  # noqa: E402
from fmpy import extract  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402

SEED = 12
REAL_EXTREMES = [-1.0, 0.0, 1e-300, 1e-12, 1e9, 1e20, 1e100, 1e308, math.nan, math.inf]
INTEGER_EXTREMES = [-1, 0, 1, 2, 1000, 100000, 2**31 - 1, -(2**31)]
STEPS = 3
STEP = 1e-3


def swept(model: ModelInfo) -> list[str]:
    """The Real and Integer parameters of `model`."""
    return [
        v.name
        for v in model.md.modelVariables
        if v.causality == "parameter" and v.type in ("Real", "Integer")
    ]


def values_of(model: ModelInfo, name: str, rng: random.Random) -> list[float]:
    """The extremes, the declared ends, just outside them, and two seeded values inside."""
    lo, hi = model.min(name), model.max(name)
    if model.type(name) == "Integer":
        out = list(INTEGER_EXTREMES)
        for end, step in ((lo, -1), (hi, 1)):
            if end is not None:
                out += [int(end), int(end) + step]
        if lo is not None and hi is not None:
            out += [rng.randint(int(lo), int(hi)) for _ in range(2)]
        return [v for v in dict.fromkeys(out) if -(2**31) <= v < 2**31]
    out = list(REAL_EXTREMES)
    for end, direction in ((lo, -1.0), (hi, 1.0)):
        if end is not None:
            out += [end, end + direction * max(abs(end), 1.0) * 1e-6]
    if lo is not None and hi is not None:
        if lo > 0:
            out += [math.exp(rng.uniform(math.log(lo), math.log(hi))) for _ in range(2)]
        else:
            out += [rng.uniform(lo, hi) for _ in range(2)]
    return list(dict.fromkeys(out))


def encode(x: float) -> float | str:
    return x if math.isfinite(x) else repr(float(x))


def decode(x: float | str) -> float:
    return float(x) if isinstance(x, str) else x


def cases(dist: Path) -> list[tuple[str, str, float | str]]:
    """Every case, in a fixed order (seeded)."""
    rng = random.Random(SEED)
    out = []
    for path in sorted(dist.glob("*.fmu")):
        if path.stem in ("Swashplate", "Airframe") or not path.stem.startswith(("RotorBlade", "ImpedanceDevice")):
            continue
        model = ModelInfo(path, Path(tempfile.gettempdir()))
        for name in swept(model):
            out += [(path.stem, name, encode(v)) for v in values_of(model, name, rng)]
    return out


def names_a_variable(model: ModelInfo, text: str) -> bool:
    return any(name in text for name in model.variables)


def run_case(model: ModelInfo, name: str, value: float) -> tuple[str, str]:
    """One case in a fresh instance: ("ok", ...) or a failure verdict with what happened."""
    lo, hi = model.min(name), model.max(name)
    integer = model.type(name) == "Integer"
    inside = (math.isfinite(value) and (lo is None or value >= lo) and (hi is None or value <= hi))
    s = Slave(model, instance_name="sweep")
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        try:
            s.set({name: int(value) if integer else value})
        except FMICallException as e:
            text = s.log.text()
            if inside:
                return "refused-inside", f"status {e.status}: {text}"
            if e.status != FMI2_ERROR or name not in text or "allowed" not in text:
                return "bad-refusal", f"status {e.status}: {text}"
            return "ok", "refused when set"
        if not inside:
            return "accepted-outside", f"range [{lo}, {hi}]"
        outputs = model.real_outputs()
        try:
            s.fmu.exitInitializationMode()
            for _ in range(STEPS):
                s.step(STEP)
            y = s.get_reals(outputs)
        except FMICallException as e:
            text = s.log.text()
            if names_a_variable(model, text):
                return "ok", f"ended in status {e.status} naming a variable"
            return "unnamed-error", f"status {e.status}: {text}"
        bad = [n for n, v in zip(outputs, y) if not math.isfinite(v)]
        if bad:
            return "non-finite", ", ".join(bad[:5])
        return "ok", "ran"
    finally:
        s.close()


def main() -> None:
    dist = Path(sys.argv[1])
    models: dict[str, ModelInfo] = {}
    for line in sys.stdin:
        fmu, name, value = json.loads(line)
        print("start", flush=True)
        if fmu not in models:
            path = dist / f"{fmu}.fmu"
            models[fmu] = ModelInfo(path, Path(extract(str(path))))
        try:
            verdict = run_case(models[fmu], name, decode(value))
        except Exception as e:  # noqa: BLE001 - any surprise is a verdict, not a crash
            verdict = ("exception", repr(e))
        print(json.dumps(verdict), flush=True)


if __name__ == "__main__":
    main()
