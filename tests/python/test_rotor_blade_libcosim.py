"""dist/RotorBlade.fmu in OSP libcosim (PyPI libcosimpy): it loads, runs the seed's start-up and gives
fmpy's trajectory.

libcosim keeps time in integer nanoseconds and calls
    fmi2DoStep(t_k, t_{k+1} - t_k)   with t_k = (k * step_ns) / 1e9,
which can differ by an ulp or so from fmpy's simulate_fmu (t_k = k * h). So:
- replaying libcosim's exact time points through fmpy's FMU2Slave must give the same numbers bit for bit
  (the FMU is deterministic and both importers call it the same way);
- fmpy's simulate_fmu at the same step agrees within the Newton tolerance's reach: an ulp in a
  communication point can change where a Newton iteration stops, and solver.newton_tolerance (1e-4 of
  m R g = 6e-4 N, against the lag tip stiffness 3 EI_lag / R^3 = 1.3e4 N/m: 5e-8 m, 1e-4 of the tip's lag)
  bounds what that changes. Allowed: 1e-3 of each channel's magnitude (test_rotor_blade_fmpy.py measures the
  same effect between communication steps of 1 and 5 ms: 1.1e-4 over these 2 s).

libcosim (libcosimc in libcosimpy 0.0.6) lists no Enumeration variable and cannot set one, so through it
`rotor.speed_mode` and `initial.state` keep the FMU's defaults: the seed's schedule from rest, which is the
case run here (its first 2 s: the start-up's lag ring, ~95 periods).
"""

from __future__ import annotations

import numpy as np
import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import ModelInfo, all_finite
from libcosim_helpers import libcosim_step_times, record, recorded, set_initial_values
from test_rotor_blade_fmpy import rotor, rotor_fmu, rotor_model, rotor_simulate  # noqa: F401 (fixtures)

RECORDED = [
    "rotor.omega",
    "tip.lag",
    "tip.axial",
    "root.lag_moment",
    "root.tension",
    "station[6].lag_shear",
]
DURATION_S = 2.0
SIMULATE_FMU_RTOL = 1e-3


def run_in_libcosim(model: ModelInfo, start_values: dict, step_ns: int, n_steps: int) -> dict[str, np.ndarray]:
    """One execution with the FMU as its only slave; the time points (s) and RECORDED after each step."""
    execution = CosimExecution.from_step_size(step_size=step_ns)
    local_slave = CosimLocalSlave(fmu_path=str(model.path), instance_name="blade")  # kept alive until the end
    index = execution.add_local_slave(local_slave=local_slave)
    assert index >= 0, "libcosim could not add the FMU as a slave"
    set_initial_values(execution, index, model, start_values)

    # The default time-series buffer keeps only the last 10 000 samples.
    observer = CosimObserver.create_time_series(buffer_size=n_steps + 16)
    execution.add_observer(observer=observer)
    record(observer, index, model, RECORDED)
    assert execution.simulate_until(target_time=n_steps * step_ns), f"libcosim stopped: {execution.status()}"
    status = execution.status()
    assert status.current_time == n_steps * step_ns, status

    return recorded(observer, index, model, RECORDED, n_steps)


def replay_in_fmpy(rotor_factory, start_values: dict, step_ns: int, n_steps: int) -> dict[str, np.ndarray]:
    """fmpy's FMU2Slave called exactly as libcosim calls the FMU."""
    s = rotor_factory("replay")
    s.initialize(start_values)
    times = libcosim_step_times(step_ns, n_steps)
    rows = []
    for k in range(n_steps):
        s.time = times[k]
        s.step_to(times[k + 1])
        rows.append(s.get_reals(RECORDED))
    rows = np.array(rows)
    return {name: rows[:, i] for i, name in enumerate(RECORDED)}


def test_libcosim_reads_the_model_description(rotor_model):
    execution = CosimExecution.from_step_size(step_size=1_000_000)
    local_slave = CosimLocalSlave(fmu_path=str(rotor_model.path), instance_name="blade")
    index = execution.add_local_slave(local_slave=local_slave)
    assert index >= 0
    seen = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    expected = {v.name: v.valueReference for v in rotor_model.md.modelVariables if v.type != "Enumeration"}
    assert seen == expected, "libcosim (FMI Library) reads the variables differently from fmpy"


@pytest.mark.parametrize("elements", [None, 20], ids=["default-mesh", "20-elements"])
def test_libcosim_gives_fmpys_seed_trajectory(rotor_model, rotor, rotor_simulate, elements):
    dt = rotor_model.start("solver.step")
    step_ns = round(dt * 1e9)
    assert step_ns / 1e9 == dt, f"solver.step {dt} s is not a whole number of nanoseconds"
    n_steps = round(DURATION_S / dt)
    start_values = {} if elements is None else {"blade.elements": elements}  # an Integer: libcosim can set it

    cosim = run_in_libcosim(rotor_model, start_values, step_ns, n_steps)
    for name in RECORDED:
        assert all_finite(cosim[name]), name
    assert np.ptp(cosim["tip.lag"]) > 0, "the blade did not move in libcosim"
    a = rotor_model.start("rotor.spinup_acceleration")
    assert np.allclose(cosim["rotor.omega"], a * cosim["time"], rtol=1e-12, atol=1e-9), "libcosim: rotor.omega off"

    replay = replay_in_fmpy(rotor, start_values, step_ns, n_steps)
    for name in RECORDED:
        if cosim[name].tobytes() != replay[name].tobytes():
            k = int(np.argmax(cosim[name] != replay[name]))
            pytest.fail(f"{name} from libcosim differs from fmpy's replay of the same calls, first at step "
                        f"{k + 1}: {cosim[name][k]!r} vs {replay[name][k]!r}")

    run = rotor_simulate(start_values, stop_time=n_steps * dt, output_interval=dt, output=RECORDED).result
    assert len(run) == n_steps + 1 and np.allclose(run["time"][1:], cosim["time"], rtol=0, atol=1e-12)
    for name in RECORDED:
        scale = max(float(np.max(np.abs(run[name]))), 1e-300)
        err = float(np.max(np.abs(run[name][1:] - cosim[name])))
        print(f"{name}: libcosim vs simulate_fmu {err / scale:.2e} of its magnitude")
        assert err <= SIMULATE_FMU_RTOL * scale, (
            f"{name}: libcosim vs fmpy simulate_fmu differ by {err:.3e} = {err / scale:.2e} of its magnitude"
        )
