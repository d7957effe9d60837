"""dist/RotorBladeArticulatedDevice.fmu, the variant of RotorBlade preset to the articulated hub with the device in
place of the pitch link, the rotor speed from the inputs and a steady start.

It exists because libcosim (libcosimpy 0.0.6) drops every Enumeration variable, so through it RotorBlade.fmu
always runs with its default Enumerations. The variant is the same binary with other start values, so:
- fmpy validates it with no problem reported;
- through fmpy it gives RotorBlade.fmu's outputs with the same four Enumerations set explicitly, bit for bit
  (the same code from the same values, called the same way);
- through libcosim, which sees none of its Enumerations, it runs in the preset configuration: its outputs equal
  fmpy's replay of libcosim's exact calls bit for bit, and show the articulated hub and the device at work
  (the device's swashplate moves, the flap hinge flaps).

The case: hover at 206 rad/s and 0.1 rad collective with aerodynamics and an N/rev flap load (2000 N/m at
4/rev) to make it move, the swashplate on a support spring (2.75e5 N/m, 20 N s/m: without it the swashplate
floats and the blade cannot hold its collective, as in examples/device_hover.py), 0.1 s at the default 1 ms.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path
from typing import Iterable

import numpy as np
import pytest
from fmpy import extract
from fmpy.validation import validate_fmu
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import DIST, ModelInfo, all_finite
from libcosim_helpers import libcosim_step_times, record, recorded, set_initial_values
from test_rotor_blade_fmpy import rotor_fmu, rotor_model  # noqa: F401 (fixtures)

VARIANT = "RotorBladeArticulatedDevice"
# What the variant presets (its description; src/models/mod.rs).
PRESETS = {
    "hub.type": "articulated",
    "device.pitch_link": "device",
    "rotor.speed_mode": "input",
    "initial.state": "steady",
}
# Reals the variant presets too: the servos' support under the swashplate (src/models/mod.rs), so that its
# default blade holds its collective (issue 12 item 3).
REAL_PRESETS = {"device.support_stiffness": 1e6, "device.support_damping": 20.0}
# Reals and a Boolean: libcosim sets these.
CASE = {
    "rotor.omega_input": 206.0,
    "modes.rotor_speed": 206.0,
    "control.collective": 0.1,
    "device.support_stiffness": 2.75e5,
    "device.support_damping": 20.0,
    "aero.enabled": True,
    "aero.hh_amplitude": 2000.0,
    "aero.hh_harmonic": 4,
}
RECORDED = ["root.pitch", "hinge.flap", "hinge.lag", "swashplate.position", "pitch_horn.displacement", "tip.flap",
            "root.flap_moment", "device.force_on_blade"]
N_STEPS = 100


@pytest.fixture(scope="session")
def variant_fmu() -> Path:
    path = DIST / f"{VARIANT}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build it first with `make fmu`", pytrace=False)
    return path


@pytest.fixture(scope="session")
def variant_model(variant_fmu: Path) -> Iterable[ModelInfo]:
    unzipdir = Path(tempfile.mkdtemp(prefix=f"{VARIANT}_"))
    extract(str(variant_fmu), str(unzipdir))
    yield ModelInfo(variant_fmu, unzipdir)
    shutil.rmtree(unzipdir, ignore_errors=True)


def run_in_fmpy(slave, model: ModelInfo, start_values: dict, times: list[float]) -> dict[str, np.ndarray]:
    """FMU2Slave stepped through `times` (doStep(t_k, t_{k+1} - t_k)); RECORDED after each step."""
    s = slave(f"{model.model_identifier}_{len(slave.made)}", model=model)
    s.initialize(start_values)
    rows = []
    for k in range(len(times) - 1):
        s.time = times[k]
        s.step_to(times[k + 1])
        rows.append(s.get_reals(RECORDED))
    rows = np.array(rows)
    return {name: rows[:, i] for i, name in enumerate(RECORDED)}


def assert_identical(a: dict, b: dict, what: str) -> None:
    for name in RECORDED:
        if a[name].tobytes() != b[name].tobytes():
            k = int(np.argmax(a[name] != b[name]))
            pytest.fail(f"{name}: {what} differ, first after step {k + 1}: {a[name][k]!r} vs {b[name][k]!r}")


def test_the_variant_validates(variant_fmu):
    problems = validate_fmu(str(variant_fmu))
    assert problems == [], "fmpy.validation.validate_fmu:\n" + "\n".join(problems)


def test_the_variant_is_rotor_blade_with_other_enumeration_starts(variant_model, rotor_model):
    md, base = variant_model.md, rotor_model.md
    assert variant_model.model_identifier == VARIANT and md.modelName == VARIANT
    assert md.guid != base.guid
    assert "libcosim" in md.description
    for name, item in PRESETS.items():
        assert variant_model.start(name) == variant_model.enum_value(name, item), name
        assert rotor_model.start(name) != variant_model.start(name), f"{name}: RotorBlade already starts there"
    # Every other variable is RotorBlade's, start value included.
    assert [v.name for v in md.modelVariables] == [v.name for v in base.modelVariables]
    for v, b in zip(md.modelVariables, base.modelVariables):
        same = (v.valueReference, v.type, v.causality, v.variability, v.initial, v.min, v.max, v.unit, v.description)
        assert same == (b.valueReference, b.type, b.causality, b.variability, b.initial, b.min, b.max, b.unit,
                        b.description), v.name
        if v.name in REAL_PRESETS:
            assert float(v.start) == REAL_PRESETS[v.name] != float(b.start), v.name
        elif v.name not in PRESETS:
            assert v.start == b.start, v.name


def test_fmpy_gives_rotor_blade_s_outputs_with_the_enumerations_set(slave, variant_model, rotor_model):
    dt = variant_model.start("solver.step")
    times = [k * dt for k in range(N_STEPS + 1)]
    variant = run_in_fmpy(slave, variant_model, CASE, times)
    enums = {name: rotor_model.enum_value(name, item) for name, item in PRESETS.items()}
    base = run_in_fmpy(slave, rotor_model, {**enums, **CASE}, times)
    for name in RECORDED:
        assert all_finite(variant[name]), name
    assert np.ptp(variant["hinge.flap"]) > 0 and np.ptp(variant["swashplate.position"]) > 0, "nothing moved"
    assert_identical(variant, base, "the variant and RotorBlade with its presets set")


def test_libcosim_runs_the_variant_as_fmpy_does(slave, variant_model):
    dt = variant_model.start("solver.step")
    step_ns = round(dt * 1e9)
    assert step_ns / 1e9 == dt, f"solver.step {dt} s is not a whole number of nanoseconds"

    execution = CosimExecution.from_step_size(step_size=step_ns)
    local_slave = CosimLocalSlave(fmu_path=str(variant_model.path), instance_name="variant")
    index = execution.add_local_slave(local_slave=local_slave)
    assert index >= 0, f"libcosim could not load {VARIANT}.fmu"
    seen = {v.name.decode() for v in execution.slave_variables(index)}
    assert not seen & set(PRESETS), "libcosim lists Enumerations now: the variant may no longer be needed"
    set_initial_values(execution, index, variant_model, CASE)
    observer = CosimObserver.create_time_series(buffer_size=N_STEPS + 16)
    execution.add_observer(observer=observer)
    record(observer, index, variant_model, RECORDED)
    assert execution.simulate_until(target_time=N_STEPS * step_ns), f"libcosim stopped: {execution.status()}"
    cosim = recorded(observer, index, variant_model, RECORDED, N_STEPS)

    for name in RECORDED:
        assert all_finite(cosim[name]), name
    # The preset configuration, not RotorBlade's defaults: the collective is held through the device (its
    # swashplate moves under the N/rev load) on the flapping articulated hub.
    assert np.all(np.abs(cosim["root.pitch"] - CASE["control.collective"]) < 0.02), cosim["root.pitch"][:5]
    assert np.ptp(cosim["swashplate.position"]) > 0 and np.ptp(cosim["hinge.flap"]) > 0

    fmpy = run_in_fmpy(slave, variant_model, CASE, libcosim_step_times(step_ns, N_STEPS))
    assert_identical(cosim, fmpy, "libcosim's run of the variant and fmpy's replay of its calls")
