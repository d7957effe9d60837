"""The blade's step-size control inside fmi2DoStep (issue 12 items 1, 3 and 7;
documentation/theory/time_integration.md §4), through fmpy at 1 ms communication steps with the default
solver settings.

- The issue's named regressions on dist/RotorBladeArticulatedDevice.fmu at 206 rad/s (its defaults, the
  swashplate on the servos' support): a collective of 1e-6 rad and of 1e-2 rad, a 1 mN tip.force_flap, and a
  collective ramp to 0.1 rad with a 2 N tip force all complete without fmi2Discard, every output finite.
- The counters solver.steps, solver.rejected_steps and solver.newton_iterations: the seed case (RotorBlade at its
  defaults) runs at solver.step with no rejection; the 1e-2 rad collective needs rejections.
- The variant's default support holds the collective (mean root pitch near the rigid link's).
- After an fmi2Discard (the control switched off by solver.min_step = solver.step), fmi2GetRealStatus
  (fmi2LastSuccessfulTime) is the communication point where the failed step began, and the state saved
  before the step, restored by fmi2SetFMUstate, goes on with smaller communication steps.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path
from typing import Iterable

import numpy as np
import pytest
from fmpy import extract
from fmpy.fmi1 import FMICallException

from conftest import DIST, FMI2_DISCARD, ModelInfo, all_finite

FMI2_LAST_SUCCESSFUL_TIME = 2
COUNTERS = ["solver.steps", "solver.rejected_steps", "solver.newton_iterations"]
HOVER = {"rotor.omega_input": 206.0, "modes.rotor_speed": 206.0}
H = 1e-3


def _model(name: str) -> Iterable[ModelInfo]:
    path = DIST / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build it first with `make fmu`", pytrace=False)
    unzipdir = Path(tempfile.mkdtemp(prefix=f"{name}_"))
    extract(str(path), str(unzipdir))
    yield ModelInfo(path, unzipdir)
    shutil.rmtree(unzipdir, ignore_errors=True)


@pytest.fixture(scope="module")
def device_model() -> Iterable[ModelInfo]:
    yield from _model("RotorBladeArticulatedDevice")


@pytest.fixture(scope="module")
def blade_model() -> Iterable[ModelInfo]:
    yield from _model("RotorBlade")


def run(slave, model: ModelInfo, starts: dict, inputs, steps: int) -> tuple[object, np.ndarray]:
    """`steps` communication steps of H with `inputs(t)` set before each; every Real output after each."""
    s = slave(f"run_{len(slave.made)}", model=model)
    s.initialize(starts)
    outputs = model.real_outputs()
    rows = []
    for _ in range(steps):
        s.set(inputs(s.time))
        try:
            s.step(H)
        except FMICallException as e:
            pytest.fail(f"fmi2DoStep failed at t = {s.time} s: {e}\n{s.describe()}")
        rows.append(s.get_reals(outputs))
    return s, np.array(rows)


REGRESSIONS = {
    "collective_1e-6": (lambda t: {"control.collective": 1e-6}, 200),
    "collective_1e-2": (lambda t: {"control.collective": 1e-2}, 100),
    "tip_force_1mN": (lambda t: {"tip.force_flap": 1e-3}, 100),
    "ramp_and_2N": (lambda t: {"control.collective": min(0.1, t), "tip.force_flap": 2.0}, 150),
}


@pytest.mark.parametrize("case", sorted(REGRESSIONS))
def test_issue_12_regressions_complete(slave, device_model: ModelInfo, case: str) -> None:
    inputs, steps = REGRESSIONS[case]
    s, rows = run(slave, device_model, HOVER, inputs, steps)
    assert all_finite(rows)
    taken, rejected, iterations = s.get_reals(COUNTERS)
    assert taken >= steps and rejected >= 0 and iterations >= taken
    if case == "collective_1e-2":
        # The collective's jump at t = 0 makes Newton diverge at a full step: the control shrinks it.
        assert rejected > 0 and taken > steps


def test_seed_case_runs_at_the_solver_step(slave, blade_model: ModelInfo) -> None:
    s, rows = run(slave, blade_model, {}, lambda t: {}, 100)
    assert all_finite(rows)
    taken, rejected, iterations = s.get_reals(COUNTERS)
    assert (taken, rejected) == (100, 0)
    assert 100 <= iterations <= 10 * 100


def test_default_support_holds_the_collective(slave, device_model: ModelInfo) -> None:
    collective = 0.05
    s, _ = run(slave, device_model, {**HOVER, "control.collective": collective}, lambda t: {}, 50)
    (pitch,) = s.get_reals(["root.pitch"])
    # The rigid link holds `collective`; the servos' support gives way by the pitch-link load over k_s.
    assert abs(pitch - collective) < 0.1 * collective, pitch


def test_rollback_after_discard(slave, device_model: ModelInfo) -> None:
    s = slave("rollback", model=device_model)
    s.may_rewind = True
    s.initialize({**HOVER, "solver.min_step": 1e-3})
    s.step(H)
    s.set({"control.collective": 1e-2})
    saved = s.fmu.getFMUstate()
    with pytest.raises(FMICallException) as failure:
        s.step(H)
    assert failure.value.status == FMI2_DISCARD
    assert "solver.min_step" in s.log.text()
    assert s.fmu.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME) == pytest.approx(H, abs=1e-15)
    s.fmu.setFMUstate(saved)
    s.time = H
    small = 1e-5
    for _ in range(100):
        s.step(small)
    assert s.time == pytest.approx(2 * H)
    assert all_finite(s.get_reals(device_model.real_outputs()))
    s.fmu.freeFMUstate(saved)
