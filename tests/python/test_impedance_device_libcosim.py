"""dist/ImpedanceDevice.fmu in OSP libcosim (PyPI libcosimpy): it loads, runs, and gives fmpy's trajectory.

libcosim keeps time in integer nanoseconds and calls
    fmi2DoStep(t_k, t_{k+1} - t_k)   with t_k = (k * step_ns) / 1e9   (cosim::to_double_time_point),
which can differ by an ulp or so from fmpy's t_k = k * h. So:
- replaying libcosim's exact time points through fmpy's FMU2Slave must give the same numbers bit for bit
  (the FMU is deterministic and both importers call it the same way);
- fmpy's simulate_fmu at the same step agrees to 1e-9 of each channel's magnitude: the ulp-level
  differences of the communication points reach the outputs only through sin(omega t) and the step length.
  That holds where the device's motion is not itself sensitive to round-off: at half the unlocked
  resonance. At the resonance the switched device amplifies a 1e-16 perturbation to 1e-2 within 0.5 s
  (at any solver.step), so there only the replay of identical calls is compared.

libcosim (libcosimc in libcosimpy 0.0.6) lists no Enumeration variable and cannot set one ("Variable with
value reference N and type integer not found"): through it, `device.mode` and `excitation.mode` keep the
FMU's defaults. The modes it cannot select it gets from the variants preset to them,
dist/ImpedanceDeviceUnlocked.fmu and dist/ImpedanceDeviceLocked.fmu (the same binary; fmpy replays the same
variant).
"""

from __future__ import annotations

import math
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import DIST, ModelInfo, all_finite
from libcosim_helpers import libcosim_step_times, record, recorded, set_initial_values

RECORDED = [
    "swashplate.position",
    "swashplate.velocity",
    "actuator.position",
    "actuator.velocity",
    "device.force_on_blade",
    "device.dissipated_energy",
]
SIMULATE_FMU_RTOL = 1e-9
DURATION_S = 2.0


def _settable(model: ModelInfo, name: str) -> bool:
    return model.type(name) != "Enumeration"


# The variant preset to each device.mode that is not ImpedanceDevice's default (src/models/mod.rs).
MODE_VARIANTS = {"unlocked": "ImpedanceDeviceUnlocked", "locked": "ImpedanceDeviceLocked"}


@pytest.fixture(scope="module")
def mode_variants():
    """{mode: ModelInfo} of the variants preset to the modes libcosim cannot select."""
    models, dirs = {}, []
    for mode, name in MODE_VARIANTS.items():
        path = DIST / f"{name}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} is missing: build it first with `make fmu`", pytrace=False)
        dirs.append(Path(tempfile.mkdtemp(prefix=f"{name}_")))
        extract(str(path), str(dirs[-1]))
        models[mode] = ModelInfo(path, dirs[-1])
    yield models
    for d in dirs:
        shutil.rmtree(d, ignore_errors=True)


def base_motion(t, amplitude: float, omega: float):
    """Pitch-horn displacement and velocity fed in input mode (scalars or arrays)."""
    return amplitude * np.sin(omega * t), amplitude * omega * np.cos(omega * t)


class Scenario:
    """What to run: start values (by name) and, in input mode, the pitch-horn motion fed before each step."""

    def __init__(self, model: ModelInfo, start_values: dict, drive_inputs: bool):
        self.model = model
        self.start_values = start_values
        self.drive_inputs = drive_inputs
        amplitude = model.start("excitation.amplitude") or 1e-3
        frequency = start_values.get("excitation.frequency", model.start("excitation.frequency"))
        self.amplitude, self.omega = amplitude, 2 * math.pi * frequency

    def inputs_at(self, t: float) -> tuple[float, float]:
        return base_motion(t, self.amplitude, self.omega)


def run_in_libcosim(sc: Scenario, step_ns: int, n_steps: int) -> dict[str, np.ndarray]:
    """One execution with the FMU as its only slave; returns the time points (s) and RECORDED after each step."""
    model = sc.model
    execution = CosimExecution.from_step_size(step_size=step_ns)
    local_slave = CosimLocalSlave(fmu_path=str(model.path), instance_name="device")  # kept alive until the end
    index = execution.add_local_slave(local_slave=local_slave)
    assert index >= 0, "libcosim could not add the FMU as a slave"

    set_initial_values(execution, index, model, sc.start_values)

    # The default time-series buffer keeps only the last 10 000 samples.
    observer = CosimObserver.create_time_series(buffer_size=n_steps + 16)
    execution.add_observer(observer=observer)
    record(observer, index, model, RECORDED)

    if sc.drive_inputs:
        # The override manipulator sets the inputs before each step, at the step's start time.
        manipulator = CosimManipulator.create_override()
        execution.add_manipulator(manipulator=manipulator)
        vrs = [model.vr("base.displacement"), model.vr("base.velocity")]
        for t in libcosim_step_times(step_ns, n_steps)[:-1]:
            assert manipulator.slave_real_values(index, vrs, [float(x) for x in sc.inputs_at(t)])
            assert execution.step(), f"libcosim step failed: {execution.status()}"
    else:
        assert execution.simulate_until(target_time=n_steps * step_ns), f"libcosim stopped: {execution.status()}"
    status = execution.status()
    assert status.current_time == n_steps * step_ns, status

    return recorded(observer, index, model, RECORDED, n_steps)


def replay_in_fmpy(slave_factory, sc: Scenario, step_ns: int, n_steps: int) -> dict[str, np.ndarray]:
    """fmpy's FMU2Slave called exactly as libcosim calls the FMU."""
    s = slave_factory("replay", model=sc.model)
    s.initialize(sc.start_values)
    rows = []
    times = libcosim_step_times(step_ns, n_steps)
    for k in range(n_steps):
        s.time = times[k]
        if sc.drive_inputs:
            s.set(dict(zip(("base.displacement", "base.velocity"), map(float, sc.inputs_at(times[k])))))
        s.step_to(times[k + 1])
        rows.append(s.get_reals(RECORDED))
    rows = np.array(rows)
    return {name: rows[:, i] for i, name in enumerate(RECORDED)}


def simulate_in_fmpy(simulate, sc: Scenario, dt: float, n_steps: int):
    kwargs = {}
    if sc.drive_inputs:
        t = np.arange(n_steps + 1) * dt
        signal = np.zeros(len(t), dtype=[("time", float), ("base.displacement", float), ("base.velocity", float)])
        signal["time"] = t
        signal["base.displacement"], signal["base.velocity"] = base_motion(t, sc.amplitude, sc.omega)
        kwargs["input"] = signal
    return simulate(sc.model, sc.start_values, stop_time=n_steps * dt, output_interval=dt, output=RECORDED,
                    **kwargs).result


def test_every_fmu_in_dist_runs_in_libcosim(dist_fmus):
    """Each FMU loads in libcosim and takes 50 steps of its default step size with its defaults."""
    from fmpy import read_model_description

    for path in dist_fmus:
        md = read_model_description(str(path))
        step_ns = round(float(md.defaultExperiment.stepSize) * 1e9)
        execution = CosimExecution.from_step_size(step_size=step_ns)
        local_slave = CosimLocalSlave(fmu_path=str(path), instance_name="fmu")
        index = execution.add_local_slave(local_slave=local_slave)
        assert index >= 0, f"libcosim could not load {path.name}"
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer=observer)
        assert execution.simulate_until(target_time=50 * step_ns), f"{path.name}: {execution.status()}"
        outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        values = observer.last_real_values(slave_index=index, variable_references=outputs)
        assert all_finite(np.array(values)), path.name


def test_libcosim_reads_the_model_description(impedance_model):
    execution = CosimExecution.from_step_size(step_size=1_000_000)
    local_slave = CosimLocalSlave(fmu_path=str(impedance_model.path), instance_name="device")
    index = execution.add_local_slave(local_slave=local_slave)
    assert index >= 0
    seen = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    expected = {v.name: v.valueReference for v in impedance_model.md.modelVariables if v.type != "Enumeration"}
    assert seen == expected, "libcosim (FMI Library) reads the variables differently from fmpy"


def _scenario(model: ModelInfo, mode: str, ratio: float, variants: dict) -> Scenario:
    """Harmonic excitation at `ratio` times the unlocked resonance, in device mode `mode` (from the variant preset
    to it when libcosim cannot set it)."""
    if not _settable(model, "device.mode") and model.start("device.mode") != model.enum_value("device.mode", mode):
        model = variants[mode]
        assert model.start("device.mode") == model.enum_value("device.mode", mode), model.path.name
    f = ratio * math.sqrt(model.start("device.k1") / model.start("device.controlled_mass")) / (2 * math.pi)
    start_values = {"excitation.frequency": f}
    wanted = {"device.mode": model.enum_value("device.mode", mode)}
    if _settable(model, "excitation.mode"):
        wanted["excitation.mode"] = model.enum_value("excitation.mode", "harmonic")
    for name, value in wanted.items():
        if _settable(model, name):
            start_values[name] = value
        elif value != model.start(name):
            pytest.xfail(f"libcosim cannot set the Enumeration {name}; the FMU's default is {model.start(name)}")
    excitation = start_values.get("excitation.mode", model.start("excitation.mode"))
    drive_inputs = excitation == model.enum_value("excitation.mode", "input")
    # fmpy gets every value explicitly; libcosim only those it can set (the rest are the same defaults).
    sc = Scenario(model, start_values, drive_inputs)
    sc.fmpy_start_values = {**wanted, **start_values}
    return sc


@pytest.mark.parametrize("ratio", [0.5, 1.0], ids=["half-resonance", "resonance"])
@pytest.mark.parametrize("mode", ["unlocked", "locked", "switched"])
def test_libcosim_gives_fmpys_trajectory(impedance_model, mode_variants, slave, simulate, mode, ratio):
    dt = impedance_model.start("solver.step")
    step_ns = round(dt * 1e9)
    assert step_ns / 1e9 == dt, f"solver.step {dt} s is not a whole number of nanoseconds"
    n_steps = round(DURATION_S / dt)
    sc = _scenario(impedance_model, mode, ratio, mode_variants)

    cosim = run_in_libcosim(sc, step_ns, n_steps)
    for name in RECORDED:
        assert all_finite(cosim[name]), name
    assert np.max(np.abs(cosim["swashplate.position"])) > 0, "the swashplate did not move in libcosim"

    fmpy_sc = Scenario(sc.model, sc.fmpy_start_values, sc.drive_inputs)
    replay = replay_in_fmpy(slave, fmpy_sc, step_ns, n_steps)
    for name in RECORDED:
        if cosim[name].tobytes() != replay[name].tobytes():
            k = int(np.argmax(cosim[name] != replay[name]))
            pytest.fail(f"{mode}: {name} from libcosim differs from fmpy's replay of the same calls, first at "
                        f"step {k + 1}: {cosim[name][k]!r} vs {replay[name][k]!r}")

    if ratio == 1.0 and mode == "switched":
        return  # round-off sensitive here: fmpy's k * h time points differ from libcosim's by ulps
    run = simulate_in_fmpy(simulate, fmpy_sc, dt, n_steps)
    assert len(run) == n_steps + 1 and np.allclose(run["time"][1:], cosim["time"], rtol=0, atol=1e-12)
    for name in RECORDED:
        scale = max(float(np.max(np.abs(run[name]))), 1e-300)
        err = float(np.max(np.abs(run[name][1:] - cosim[name])))
        assert err <= SIMULATE_FMU_RTOL * scale, (
            f"{mode}: {name} libcosim vs fmpy simulate_fmu differ by {err:.3e} = {err / scale:.2e} of its magnitude"
        )
