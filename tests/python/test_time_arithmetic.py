"""Results independent of the master's time arithmetic (issue 12 item 2): a master may give its communication
points as t = k h, as a running sum t += h, or as integer nanoseconds (libcosim); they differ by rounding, and
the FMU must compute the same thing from each, to its tolerance. Every FMU in dist/ at its defaults; the blades
at their operating speed (206 rad/s as an input, from the steady state) in hover (aerodynamics on) with a
collective of 0.1 rad, over 0.5 s
of 1 ms steps."""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import DIST

STEPS = 500
H = 1e-3


def _points(kind: str) -> list[float]:
    if kind == "k h":
        return [k * H for k in range(STEPS + 1)]
    if kind == "t += h":
        t, points = 0.0, [0.0]
        for _ in range(STEPS):
            t += H
            points.append(t)
        return points
    if kind == "nanoseconds":
        step_ns = round(H * 1e9)
        return [k * step_ns / 1e9 for k in range(STEPS + 1)]
    raise ValueError(kind)


def _outputs(md):
    return [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def _scale(path, reference: np.ndarray) -> np.ndarray:
    units = [v.unit or (v.declaredType.unit if v.declaredType else "") for v in _outputs(read_model_description(str(path)))]
    own = np.max(np.abs(reference), axis=0)
    family = {u: max(o for o, w in zip(own, units) if w == u) for u in set(units)}
    return np.maximum(own, np.array([max(1e-6 * family[u], ABSOLUTE_FLOOR) for u in units]))


def _item(md, name: str, item: str) -> int:
    """The value of the Enumeration item `item` of variable `name`."""
    variable = next(v for v in md.modelVariables if v.name == name)
    return int(next(i.value for i in variable.declaredType.items if i.name == item))


def _run(path, points: list[float]) -> np.ndarray:
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in _outputs(md)]
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="clock")
    rows = []
    try:
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        if "control.collective" in vr:
            for name, item in (("rotor.speed_mode", "input"), ("initial.state", "steady")):
                s.setInteger([vr[name]], [_item(md, name, item)])
            s.setBoolean([vr["aero.enabled"]], [True])
            s.setReal([vr["rotor.omega_input"], vr["control.collective"]], [206.0, 0.1])
        s.enterInitializationMode()
        s.exitInitializationMode()
        for t0, t1 in zip(points, points[1:]):
            s.doStep(t0, t1 - t0)
            rows.append(s.getReal(outputs))
        s.terminate()
    finally:
        s.freeInstance()
    return np.array(rows)


# The FMUs' own tolerance: Newton converges to solver.newton_tolerance, and rounding-level changes of a step move
# the converged solution within it; 1e-6 of each output's scale: its largest magnitude over the run, and at least
# 1e-6 of the largest output of the same unit (an output that stays at rounding level, such as the flap shear of a
# blade in vacuum or the friction energy of a contact that never slips, has no scale of its own).
TOLERANCE = 1e-6
# A scale of at least 1e-6 in SI units: when every output of a unit stays at rounding level, as the velocities
# (1e-12 m/s) of RotorBladeArticulatedDevice's blade held still on the servos' default support, none has a scale.
ABSOLUTE_FLOOR = 1e-6


@pytest.mark.parametrize("path", sorted(DIST.glob("*.fmu")), ids=lambda p: p.stem)
def test_the_masters_time_arithmetic_does_not_change_the_result(path):
    reference = _run(path, _points("k h"))
    scale = _scale(path, reference)
    for kind in ("t += h", "nanoseconds"):
        other = _run(path, _points(kind))
        assert np.isfinite(other).all()
        worst = np.max(np.abs(other - reference) / scale)
        assert worst <= TOLERANCE, f"{path.stem}, t as {kind}: {worst:.3e} of scale"
