"""Time and work without limits (issue 12 item 6): for the ImpedanceDevice FMUs a simulated day at 1 s
communication steps, a start at 1e6 s that gives the run from 0 s (for the blades too), and a communication step beyond the work bound
of one fmi2DoStep answered by fmi2Discard, after which a master restores the state it saved and goes on with a
shorter step (item 7).

The day runs the built-in harmonic at 1 Hz with internal steps of 50 ms (20 a period: the linear devices'
responses are smooth there), so that it costs seconds; what it checks is the clock, not the accuracy: the internal
grid, the harmonic's phase and the state stay exact across 2^15 s, 2^16 s and the end of the day."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime
from fmpy.fmi1 import FMICallException

from conftest import DIST, FMI2_DISCARD

DEVICES = ["ImpedanceDevice", "ImpedanceDeviceLocked", "ImpedanceDeviceUnlocked"]
POSITIONS = ["actuator.position", "swashplate.position", "actuator.velocity", "swashplate.velocity"]


class Device:
    """One ImpedanceDevice instance with start values by name."""

    def __init__(self, name: str, start_time: float, start_values: dict[str, float]) -> None:
        path = DIST / f"{name}.fmu"
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=start_time)
        for k, v in start_values.items():
            self.fmu.setReal([self.vr[k]], [v])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.start_time = start_time
        self.steps = 0
        self.time = start_time

    def step(self, h: float) -> None:
        """One communication step of h, the points at start + k h (no sum of rounded steps)."""
        end = self.start_time + (self.steps + 1) * h
        self.fmu.doStep(self.time, end - self.time)
        self.steps += 1
        self.time = end

    def positions(self) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[n] for n in POSITIONS]))

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()


# Internal steps of 20 ms: a divisor of the period, and within the 64 rad of the fastest mode (about 3000 1/s)
# that an internal step may span (a 50 ms step would be cut to 21 ms, out of step with the period).
SLOW = {"excitation.frequency": 1.0, "solver.step": 0.02}
SCALE = np.array([1.0, 1.0, 2 * math.pi, 2 * math.pi]) * 1e-3  # base amplitude (velocity: x omega)


def _periodic_drift(name: str, start: float, seconds: int, settle: int = 100) -> float:
    """Runs `name` from `start` in 1 s steps; the largest change of its state between communication points (all
    at one phase of the 1 Hz base) after `settle` s, in units of SCALE. Every state on the way is finite."""
    d = Device(name, start, SLOW)
    states = []
    try:
        for k in range(seconds):
            d.step(1.0)
            p = d.positions()
            assert np.isfinite(p).all(), f"{name}: non-finite state at {d.time} s"
            if k >= settle:
                states.append(p)
    finally:
        d.close()
    assert d.time == start + seconds
    states = np.array(states)
    return float(np.max((states.max(axis=0) - states.min(axis=0)) / SCALE))


def test_a_simulated_day_at_one_second_steps_stays_periodic():
    """The unlocked (linear) device over a whole day: once the start transient has died away (the modes are
    damped at 1.4% of critical, gone within seconds), its state at every second of the day is one and the same
    within 1e-8 of scale, across 2^15 s, 2^16 s and the end of the day: the clock's rounding grows to 1.5e-11 s
    at a day (a phase of 1e-10 rad of the base, 5e-8 rad of the 472 Hz actuator mode), measured 1.2e-9."""
    assert _periodic_drift("ImpedanceDeviceUnlocked", 0.0, 86400) < 1e-8


@pytest.mark.parametrize("start", [32000.0, 65000.0, 85800.0])
@pytest.mark.parametrize("name", ["ImpedanceDevice", "ImpedanceDeviceLocked"])
def test_the_switched_and_locked_devices_cross_the_clocks_powers_of_two(name, start):
    """The devices with a friction contact (whose day would take minutes) over 1000 s across 2^15 s, 2^16 s and
    the end of a day: periodic within 1e-9 of scale once settled, every state finite."""
    assert _periodic_drift(name, start, 1000) < 1e-9


@pytest.mark.parametrize("name", DEVICES)
def test_a_start_at_a_million_seconds_gives_the_run_from_zero(name):
    """At 20 Hz, 1e6 s is a whole number of periods: the run from 1e6 s is the run from 0 s, to the rounding of
    the clock there (1.2e-10 s, a phase of 1.5e-8 rad), within 1e-6 of scale over 0.5 s at 1 ms steps."""
    runs = []
    for t0 in (0.0, 1e6):
        d = Device(name, t0, {})
        try:
            rows = []
            for _ in range(500):
                d.step(1e-3)
                rows.append(d.positions())
        finally:
            d.close()
        runs.append(np.array(rows))
    scale = np.max(np.abs(runs[0]), axis=0)
    assert np.isfinite(runs[1]).all()
    assert np.max(np.abs(runs[0] - runs[1]) / scale) < 1e-6


def test_a_step_beyond_the_work_bound_is_discarded_and_the_master_can_go_back():
    """One fmi2DoStep of 1e5 s (1e9 internal steps of 0.1 ms) is refused with fmi2Discard without running (the
    message is tests/device_time.rs's); fmi2LastSuccessfulTime is where the step started; the state saved before it restores, and the same
    span in 1 s steps goes on."""
    d = Device("ImpedanceDevice", 0.0, {"solver.step": 1e-4})
    try:
        d.step(0.5)
        saved = d.fmu.getFMUstate()
        with pytest.raises(FMICallException) as refused:
            d.fmu.doStep(d.time, 1e5)
        assert refused.value.status == FMI2_DISCARD
        assert d.fmu.getRealStatus(fmi2LastSuccessfulTime) == 0.5
        d.fmu.setFMUstate(saved)
        for _ in range(3):
            d.step(1.0)
        assert np.isfinite(d.positions()).all()
        d.fmu.freeFMUstate(saved)
    finally:
        d.close()


@pytest.mark.parametrize("name", ["RotorBlade", "RotorBladeArticulatedDevice", "RotorBladeExternalSwashplate"])
def test_a_blade_started_at_a_million_seconds_gives_the_run_from_zero(name):
    """The blades at their operating speed as an input (the built-in spin-up schedule is a function of absolute
    time, its start at t = 0), in hover from the steady state with 0.1 rad collective, 0.3 s of 1 ms steps from
    0 s and from 1e6 s: the same number of internal steps and Newton iterations (the clock's rounding there,
    1.2e-10 s, is no reason to split a step or rebuild the iteration matrix; before, every step was split in
    two), and every output within 1e-6 of its scale (test_time_arithmetic's scale; measured 4e-8, the azimuth's
    rounding at 1e6 s turning the hub loads into the fixed frame)."""
    from test_time_arithmetic import _item, _outputs, _scale

    path = DIST / f"{name}.fmu"
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = _outputs(md)
    runs = []
    for t0 in (0.0, 1e6):
        s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        rows = []
        try:
            s.instantiate()
            s.setupExperiment(startTime=t0)
            for variable, item in (("rotor.speed_mode", "input"), ("initial.state", "steady")):
                s.setInteger([vr[variable]], [_item(md, variable, item)])
            s.setBoolean([vr["aero.enabled"]], [True])
            s.setReal([vr["rotor.omega_input"], vr["control.collective"]], [206.0, 0.1])
            s.enterInitializationMode()
            s.exitInitializationMode()
            for k in range(300):
                a, b = t0 + k * 1e-3, t0 + (k + 1) * 1e-3
                s.doStep(a, b - a)
                rows.append(s.getReal([v.valueReference for v in outputs]))
            s.terminate()
        finally:
            s.freeInstance()
        runs.append(np.array(rows))
    counters = [i for i, v in enumerate(outputs) if v.name in ("solver.steps", "solver.newton_iterations")]
    assert len(counters) == 2
    assert np.array_equal(runs[0][:, counters], runs[1][:, counters])
    worst = np.max(np.abs(runs[1] - runs[0]) / _scale(path, runs[0]))
    assert worst < 1e-6, f"{name}: {worst:.3e} of scale"
