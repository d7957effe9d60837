"""The device's swashplate in another model: RotorBlade with device.swashplate = external, coupled to
Swashplate.fmu (pythonfmu, a second toolchain) in OSP libcosim and in an fmpy master loop, against RotorBlade
with the same swashplate inside (device.swashplate = internal), run alone.

The case: the seed blade in hover at 206 rad/s and 0.1 rad collective on the articulated hub, a 6/rev flap
load of 2000 N/m (x/R)^2, the device in place of the pitch link with its swashplate (1 kg) on a 1e6 N/m,
20 N s/m support and a 2.5 N friction capacity (the README's device condition), 0.4 s at the 0.0625 ms solver
step. The Swashplate FMU is the internal swashplate exactly: the same mass, support spring and damper, its
spring relaxed at the height where RotorBlade's internal swashplate rests (d sin(collective)), started where
RotorBlade's internal swashplate starts (its steady state).

What "the same result within the coupling error" means here: libcosim's fixed-step algorithm gives each model
the other's outputs at the start of a communication step, held over it (RotorBlade holds the swashplate's
height and rate and the acceleration their change implies, the Swashplate the force), so the coupled run
differs from the monolithic one by a first-order coupling error. Compared: the 6/rev amplitudes of the
swashplate's height and of the root pitch over the whole revolutions after 0.2 s (least squares on cos, sin and
a constant), at communication steps of 0.25, 0.125 and 0.0625 ms. Asserted: each halving cuts the relative
difference below 0.6 of the last (0.5 expected) wherever it is above 1%; the two finest runs extrapolated
linearly to a zero step (Richardson: 2 A(h/2) - A(h)) give the internal amplitude within 3%; at 0.0625 ms the
difference is within 15% for the swashplate and 1% for the root pitch (measured: switched 11.5% and 0.16%,
locked 1.8% and 0.18%, unlocked 0.35% and 0.001%). The switched device is the most sensitive: its switching
instants move with the held swashplate velocity, and its N/rev swashplate motion is the smallest. (Its
trajectory is compared by its harmonic response: the dwell-timed switching makes pointwise differences
non-monotone in the step; the Rust tests, src/blade/device_coupling_tests.rs and src/device.rs, check the
trajectories where they converge.) Here the swashplate is another FMU, built by another toolchain, in
another importer.

libcosim cannot set Enumerations (it drops them), so it loads dist/RotorBladeExternalSwashplate.fmu, the
variant preset to this configuration, and can run only the default device.mode, switched; the fmpy master loop
sets them on RotorBlade.fmu and runs every mode.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from pathlib import Path
from typing import Iterable

import numpy as np
import pytest
from fmpy import extract
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import DIST, ModelInfo, all_finite
from libcosim_helpers import record, recorded, set_initial_values
from swashplate.coupling import connect_rotor_blade_to_swashplate
from test_rotor_blade_fmpy import rotor_fmu, rotor_model  # noqa: F401 (fixtures)
from test_swashplate_fmu import swashplate_fmu, swashplate_model  # noqa: F401 (fixtures)

VARIANT = "RotorBladeExternalSwashplate"
COLLECTIVE = 0.1
OMEGA = 206.0
HARMONIC = 6
STOP = 0.4
SETTLE = 0.2
SOLVER_STEP = 6.25e-5
STEPS = (2.5e-4, 1.25e-4, 6.25e-5)  # communication steps, s
# Reals, Integers and a Boolean (libcosim sets these).
CASE = {
    "rotor.omega_input": OMEGA,
    "control.collective": COLLECTIVE,
    "hub.lag_hinge_stiffness": 50.0,
    "hub.lag_damper": 5.0,
    "rotor.blade_count": 4,
    "aero.enabled": True,
    "aero.hh_amplitude": 2000.0,
    "aero.hh_harmonic": HARMONIC,
    "device.friction_capacity": 2.5,
    "device.support_stiffness": 1e6,
    "device.support_damping": 20.0,
    "solver.step": SOLVER_STEP,
}
PRESETS = {"hub.type": "articulated", "device.pitch_link": "device", "rotor.speed_mode": "input",
           "initial.state": "steady"}
COMPARED = ["swashplate.position", "root.pitch"]
BOUNDS = {"swashplate.position": 0.15, "root.pitch": 0.01}  # of the internal N/rev amplitude, at 0.0625 ms
EXTRAPOLATED = 0.03  # the Richardson extrapolation's bound
FLOOR = 0.01  # differences below this need not halve


@pytest.fixture(scope="module")
def variant_model() -> Iterable[ModelInfo]:
    path = DIST / f"{VARIANT}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build it first with `make fmu`", pytrace=False)
    unzipdir = Path(tempfile.mkdtemp(prefix=f"{VARIANT}_"))
    extract(str(path), str(unzipdir))
    yield ModelInfo(path, unzipdir)
    shutil.rmtree(unzipdir, ignore_errors=True)


def enumerations(model: ModelInfo, mode: str, swashplate: str) -> dict:
    items = {**PRESETS, "device.mode": mode, "device.swashplate": swashplate}
    return {name: model.enum_value(name, item) for name, item in items.items()}


@pytest.fixture(scope="module")
def internal_runs(rotor_model) -> dict:
    """The internal swashplate's run of every mode at the solver step: {mode: (start height, N/rev amplitudes)}."""
    from conftest import Slave

    runs = {}
    for mode in ["unlocked", "locked", "switched"]:
        s = Slave(rotor_model, f"internal_{mode}")
        try:
            s.initialize({**CASE, **enumerations(rotor_model, mode, "internal")})
            start = s.get_reals(["swashplate.position"])[0]
            n = round(STOP / SOLVER_STEP)
            _, out = s.run([SOLVER_STEP] * n, COMPARED)
        finally:
            s.close()
        runs[mode] = (start, nrev_amplitudes({name: out[:, i] for i, name in enumerate(COMPARED)}, SOLVER_STEP))
    return runs


def swashplate_values(rotor_model: ModelInfo, start: float) -> dict:
    """Swashplate.fmu as RotorBlade's internal swashplate: its mass and support, relaxed at the rest height
    d sin(collective) of the pitch horn's tip (hub Z) at the collective, started at `start`."""
    rest = rotor_model.start("hub.pitch_horn_length") * math.sin(COLLECTIVE)
    return {"swashplate.mass": rotor_model.start("device.controlled_mass"),
            "swashplate.support_stiffness": CASE["device.support_stiffness"],
            "swashplate.support_damping": CASE["device.support_damping"],
            "swashplate.rest_position": rest, "swashplate.initial_position": start,
            "swashplate.initial_velocity": 0.0}


def nrev_amplitudes(samples: dict[str, np.ndarray], h: float) -> dict[str, float]:
    """The 6/rev amplitude of each compared output (samples after steps 1..n of h) over the whole revolutions
    after SETTLE: least squares on cos, sin and a constant."""
    t = (np.arange(len(samples[COMPARED[0]])) + 1) * h
    period = 2.0 * math.pi / OMEGA
    revolutions = math.floor((t[-1] - SETTLE) / period + 1e-9)
    keep = t > t[-1] - revolutions * period + 1e-9
    omega = HARMONIC * OMEGA
    basis = np.column_stack([np.cos(omega * t[keep]), np.sin(omega * t[keep]), np.ones(int(keep.sum()))])
    out = {}
    for name in COMPARED:
        a, b, _ = np.linalg.lstsq(basis, samples[name][keep], rcond=None)[0]
        out[name] = float(math.hypot(a, b))
    return out


def check_first_order(amplitudes: dict[float, dict], internal: dict, what: str) -> None:
    steps = sorted(amplitudes, reverse=True)
    error = {h: {n: amplitudes[h][n] / internal[n] - 1.0 for n in COMPARED} for h in steps}
    print(f"{what}: N/rev amplitude relative to the internal swashplate's, at {[h * 1e3 for h in steps]} ms: "
          + "; ".join(f"{n} " + ", ".join(f"{error[h][n]:+.2e}" for h in steps) for n in COMPARED))
    for n in COMPARED:
        for coarse, fine in zip(steps, steps[1:]):
            if abs(error[coarse][n]) > FLOOR:
                assert abs(error[fine][n]) < 0.6 * abs(error[coarse][n]), \
                    f"{what}: {n} not first order: {error[coarse][n]:.3g} -> {error[fine][n]:.3g}"
        h, h2 = steps[-1], steps[-2]
        extrapolated = 2.0 * amplitudes[h][n] - amplitudes[h2][n]
        assert abs(extrapolated / internal[n] - 1.0) < EXTRAPOLATED, f"{what}: {n} extrapolates to {extrapolated}"
        assert abs(error[h][n]) < BOUNDS[n], f"{what}: {n} off by {error[h][n]:.3g} at {h} s"


# --------------------------------------------------------------------------------------------------
# libcosim


def run_in_libcosim(variant_model: ModelInfo, swashplate_model: ModelInfo, swashplate: dict, start: float,
                    h: float) -> dict[str, np.ndarray]:
    step_ns = round(h * 1e9)
    assert step_ns / 1e9 == h
    n_steps = round(STOP / h)
    execution = CosimExecution.from_step_size(step_size=step_ns)
    blade = execution.add_local_slave(CosimLocalSlave(fmu_path=str(variant_model.path), instance_name="blade"))
    plate = execution.add_local_slave(CosimLocalSlave(fmu_path=str(swashplate_model.path),
                                                      instance_name="swashplate"))
    assert blade >= 0 and plate >= 0, "libcosim could not load the FMUs"
    connect_rotor_blade_to_swashplate(execution, blade, plate)
    # The swashplate's start for the steady start (libcosim also passes it on during initialization).
    blade_values = {**CASE, "swashplate.position_input": start, "swashplate.velocity_input": 0.0}
    set_initial_values(execution, blade, variant_model, blade_values)
    set_initial_values(execution, plate, swashplate_model, swashplate)
    observer = CosimObserver.create_time_series(buffer_size=n_steps + 16)
    execution.add_observer(observer=observer)
    record(observer, blade, variant_model, ["root.pitch", "pitch_link.force"])
    record(observer, plate, swashplate_model, ["swashplate.position"])
    assert execution.simulate_until(target_time=n_steps * step_ns), f"libcosim stopped: {execution.status()}"
    out = recorded(observer, blade, variant_model, ["root.pitch", "pitch_link.force"], n_steps)
    out.update(recorded(observer, plate, swashplate_model, ["swashplate.position"], n_steps))
    for name, values in out.items():
        assert all_finite(values), name
    return out


def test_libcosim_couples_the_external_swashplate_to_the_internal_one_s_result(variant_model, swashplate_model,
                                                                            rotor_model, internal_runs):
    """Switched (the variant's device.mode): RotorBladeExternalSwashplate + Swashplate.fmu in libcosim at 0.25
    and 0.125 ms give the internal swashplate's run within the first-order coupling error (module docstring)."""
    for name, item in {**PRESETS, "device.swashplate": "external"}.items():
        assert variant_model.start(name) == variant_model.enum_value(name, item), name
    assert variant_model.start("device.mode") == variant_model.enum_value("device.mode", "switched")
    start, internal = internal_runs["switched"]
    swashplate = swashplate_values(rotor_model, start)
    amplitudes = {}
    for h in STEPS:
        coupled = run_in_libcosim(variant_model, swashplate_model, swashplate, start, h)
        assert np.ptp(coupled["pitch_link.force"]) > 1.0, "the device must load the swashplate"
        amplitudes[h] = nrev_amplitudes(coupled, h)
    check_first_order(amplitudes, internal, "libcosim, switched")


# --------------------------------------------------------------------------------------------------
# fmpy master loop


def run_in_fmpy(slave, rotor_model: ModelInfo, swashplate_model: ModelInfo, mode: str, swashplate: dict,
                start: float, h: float) -> dict[str, np.ndarray]:
    """RotorBlade.fmu (device.swashplate = external) and Swashplate.fmu stepped as libcosim does: both from the
    values at the step's start."""
    blade = slave("blade", model=rotor_model)
    blade.initialize({**CASE, **enumerations(rotor_model, mode, "external"),
                      "swashplate.position_input": start, "swashplate.velocity_input": 0.0})
    plate = slave("swashplate", model=swashplate_model, logging_on=True)
    plate.initialize(swashplate)
    rows = []
    for k in range(round(STOP / h)):
        force = blade.get_reals(["pitch_link.force"])[0]
        position, velocity = plate.get_reals(["swashplate.position", "swashplate.velocity"])
        blade.set({"swashplate.position_input": position, "swashplate.velocity_input": velocity})
        plate.set({"pitch_link.force": force})
        blade.step(h)
        plate.step(h)
        rows.append([plate.get_reals(["swashplate.position"])[0], blade.get_reals(["root.pitch"])[0]])
    rows = np.array(rows)
    return {name: rows[:, i] for i, name in enumerate(COMPARED)}


@pytest.mark.parametrize("mode", ["unlocked", "locked"])
def test_fmpy_couples_the_external_swashplate_to_the_internal_one_s_result(slave, rotor_model, swashplate_model,
                                                                         internal_runs, mode):
    """The device modes libcosim cannot select, through RotorBlade.fmu with device.swashplate = external and
    Swashplate.fmu in a Python master stepping as libcosim does: the same bounds."""
    start, internal = internal_runs[mode]
    swashplate = swashplate_values(rotor_model, start)
    amplitudes = {h: nrev_amplitudes(run_in_fmpy(slave, rotor_model, swashplate_model, mode, swashplate, start, h), h)
                  for h in STEPS}
    check_first_order(amplitudes, internal, f"fmpy, {mode}")


def test_external_swashplate_needs_the_device(slave, rotor_model):
    """device.swashplate = external without the device is refused at initialization, naming both variables."""
    from fmpy.fmi1 import FMICallException

    s = slave("refused", model=rotor_model)
    s.fmu.setupExperiment(startTime=0.0)
    s.set({"hub.type": rotor_model.enum_value("hub.type", "articulated"),
           "device.swashplate": rotor_model.enum_value("device.swashplate", "external")})
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    text = s.log.text()
    assert "device.swashplate" in text and "device.pitch_link" in text, text
