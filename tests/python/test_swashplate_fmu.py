"""Swashplate.fmu, built here with pythonfmu from tests/python/swashplate: the partner FMU of a second
toolchain for coupling with RotorBlade.fmu's external swashplate.

The model, m x'' + c x' + k x = F with F held over each communication step, is integrated exactly, so its
only numerical error is round-off: about 1e-16 per step, growing at most linearly over the few hundred steps
run here (< 1e-13 of each channel's magnitude). The trajectories are held to 1e-10 of their magnitude: far
above that round-off, far below what any integrator that is not exact would give at these steps (omega h =
0.1 to 0.45: even fourth-order Runge-Kutta errs by about (omega h)^5 / 120, 8e-8 or more, per step).

Reference solutions come from the textbook closed forms and, for every damping regime, from the matrix
exponential of the first-order system computed independently here (Taylor series with scaling and squaring),
evaluated at each time directly, not stepped.

pythonfmu runs the model inside this interpreter (fmpy and libcosim are Python hosts here, so libpython's
symbols are already loaded). It cannot return fmi2Error from Python, and a Python exception becomes
fmi2Fatal (after which its fmi2FreeInstance releases the instance's objects twice): non-physical parameters
are refused with an error message and fmi2Discard on every step. Its binary also corrupts the heap at the
exit of any process that loaded it, unless swashplate.runtime's exit handler runs first.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu
from libcosimpy.CosimEnums import CosimExecutionState
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import FMI2_DISCARD, FMI2_ERROR, ModelInfo, Slave, numbers_in
from libcosim_helpers import libcosim_step_times, record, recorded
from swashplate import build_swashplate_fmu
from swashplate.coupling import connect_real
from swashplate.runtime import release_pythonfmu_at_exit

OUTPUTS = ["swashplate.position", "swashplate.velocity"]
EXACT_RTOL = 1e-10  # see the module docstring


# --------------------------------------------------------------------------------------------------
# Fixtures


@pytest.fixture(scope="session")
def swashplate_fmu(tmp_path_factory) -> Path:
    """Swashplate.fmu, built once per session into a temporary folder."""
    release_pythonfmu_at_exit()  # else the process may abort at exit (swashplate/runtime.py)
    return build_swashplate_fmu(tmp_path_factory.mktemp("swashplate_fmu"))


@pytest.fixture(scope="session")
def swashplate_model(swashplate_fmu: Path):
    unzipdir = Path(tempfile.mkdtemp(prefix="Swashplate_"))
    extract(str(swashplate_fmu), str(unzipdir))
    yield ModelInfo(swashplate_fmu, unzipdir)
    shutil.rmtree(unzipdir, ignore_errors=True)


@pytest.fixture
def swashplate(swashplate_model):
    """swashplate(start_values, instance_name=...) -> a Slave (conftest), initialized unless start_values is
    None, with pythonfmu's logging on (it passes on no message otherwise); freed after the test."""
    made: list[Slave] = []

    def _make(start_values: dict | None, instance_name: str = "swashplate") -> Slave:
        s = Slave(swashplate_model, instance_name, logging_on=True)
        made.append(s)
        if start_values is not None:
            s.initialize(start_values)
        return s

    yield _make
    for s in reversed(made):
        s.close()


def simulate(swashplate, model: ModelInfo, start_values: dict, **kwargs):
    """fmpy's simulate_fmu on one of our instances (its log captured), and the instance."""
    s = swashplate(None, instance_name="simulate_fmu")
    result = simulate_fmu(str(model.unzipdir), model_description=model.md, fmu_instance=s.fmu, terminate=False,
                          start_values=start_values, **kwargs)
    return result, s


def parameters(mass: float, stiffness: float, damping: float, x0: float = 0.0, v0: float = 0.0,
               force: float = 0.0, rest: float = 0.0) -> dict[str, float]:
    return {
        "swashplate.mass": mass,
        "swashplate.support_stiffness": stiffness,
        "swashplate.support_damping": damping,
        "swashplate.rest_position": rest,
        "swashplate.initial_position": x0,
        "swashplate.initial_velocity": v0,
        "pitch_link.force": force,
    }


def run(slave: Slave, h: float, n_steps: int) -> tuple[np.ndarray, np.ndarray]:
    """Times and (position, velocity) after each of n_steps steps of h from the slave's current time."""
    return slave.run([h] * n_steps, OUTPUTS)


# --------------------------------------------------------------------------------------------------
# References


def expm(a: np.ndarray) -> np.ndarray:
    """Matrix exponential: Taylor series of a / 2^s (norm <= 1/2, 24 terms), squared s times."""
    norm = float(np.max(np.sum(np.abs(a), axis=1)))
    s = max(0, math.ceil(math.log2(norm / 0.5))) if norm > 0 else 0
    b = a / 2.0**s
    term = result = np.eye(len(a))
    for j in range(1, 25):
        term = term @ b / j
        result = result + term
    for _ in range(s):
        result = result @ result
    return result


def matrix_exponential_solution(p: dict[str, float], times: np.ndarray) -> np.ndarray:
    """(x, v) at each time of m x'' + c x' + k (x - x_r) = F, F constant: exp(A t) on the state (x, v, F + k x_r)."""
    m, k, c = p["swashplate.mass"], p["swashplate.support_stiffness"], p["swashplate.support_damping"]
    a = np.array([[0.0, 1.0, 0.0], [-k / m, -c / m, 1.0 / m], [0.0, 0.0, 0.0]])
    load = p["pitch_link.force"] + k * p.get("swashplate.rest_position", 0.0)
    z0 = np.array([p["swashplate.initial_position"], p["swashplate.initial_velocity"], load])
    return np.array([(expm(a * t) @ z0)[:2] for t in times])


def assert_close(name: str, got: np.ndarray, expected: np.ndarray, rtol: float = EXACT_RTOL) -> None:
    scale = float(np.max(np.abs(expected)))
    assert scale > 0, f"{name}: the reference is zero everywhere, the comparison would prove nothing"
    err = float(np.max(np.abs(got - expected)))
    assert err <= rtol * scale, f"{name}: off by {err:.3e} = {err / scale:.2e} of its magnitude {scale:.3e}"


# --------------------------------------------------------------------------------------------------
# The archive


def test_validate_fmu_reports_nothing(swashplate_fmu):
    assert validate_fmu(str(swashplate_fmu)) == []


def test_interface(swashplate_model: ModelInfo):
    """The names the coupling relies on, a unit and a description on every variable, no direct feedthrough."""
    md = swashplate_model.md
    assert md.coSimulation.modelIdentifier == "Swashplate"
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    expected = {
        "swashplate.mass": ("parameter", "kg"),
        "swashplate.support_stiffness": ("parameter", "N/m"),
        "swashplate.support_damping": ("parameter", "N.s/m"),
        "swashplate.rest_position": ("parameter", "m"),
        "swashplate.initial_position": ("parameter", "m"),
        "swashplate.initial_velocity": ("parameter", "m/s"),
        "pitch_link.force": ("input", "N"),
        "swashplate.position": ("output", "m"),
        "swashplate.velocity": ("output", "m/s"),
    }
    got = {v.name: (v.causality, v.unit) for v in md.modelVariables}
    assert got == expected
    declared_units = {u.name for u in md.unitDefinitions}
    for v in md.modelVariables:
        assert v.type == "Real" and v.description, v.name
        assert v.unit in declared_units, f"{v.name}: unit {v.unit} has no UnitDefinition"
    for unknown in md.outputs:  # None would mean "depends on every input"
        assert unknown.dependencies == [], f"{unknown.variable.name} declares a direct dependency"
    initial = {u.variable.name: [d.name for d in u.dependencies] for u in md.initialUnknowns}
    assert initial == {"swashplate.position": ["swashplate.initial_position"],
                       "swashplate.velocity": ["swashplate.initial_velocity"]}


def test_outputs_do_not_feed_through_the_force(swashplate):
    """Setting the input changes no output before the next step (so a loop through it is not algebraic)."""
    s = swashplate(parameters(1.0, 1e4, 10.0, x0=1e-3))
    before = s.get_reals(OUTPUTS)
    s.set({"pitch_link.force": 100.0})
    assert np.array_equal(s.get_reals(OUTPUTS), before)
    s.step(1e-3)
    free = swashplate(parameters(1.0, 1e4, 10.0, x0=1e-3), instance_name="unforced")
    free.step(1e-3)
    assert not np.array_equal(s.get_reals(OUTPUTS), free.get_reals(OUTPUTS)), "the force had no effect"


# --------------------------------------------------------------------------------------------------
# Exact integration


def test_free_vibration_is_the_closed_form_at_sqrt_k_over_m(swashplate):
    """Undamped, from an initial displacement, no force: x = x0 cos(w0 t), w0 = sqrt(k/m), 4.5 periods."""
    m, k, x0, h = 2.5, 1.6e5, 2e-3, 1e-3
    w0 = math.sqrt(k / m)  # 253 rad/s, w0 h = 0.25
    s = swashplate(parameters(m, k, 0.0, x0=x0))
    n = round(4.5 * 2 * math.pi / w0 / h)
    t, out = run(s, h, n)
    assert_close("position", out[:, 0], x0 * np.cos(w0 * t))
    assert_close("velocity", out[:, 1], -x0 * w0 * np.sin(w0 * t))

    # The frequency from the output alone: samples of a harmonic obey x[k+1] + x[k-1] = 2 cos(w h) x[k].
    x = np.concatenate([[x0], out[:, 0]])
    two_cos = float(np.dot(x[2:] + x[:-2], x[1:-1]) / np.dot(x[1:-1], x[1:-1]))
    w_measured = math.acos(two_cos / 2) / h
    assert abs(w_measured - w0) <= 1e-9 * w0, f"measured {w_measured} rad/s, sqrt(k/m) = {w0} rad/s"


def test_step_response_settles_at_the_static_deflection(swashplate):
    """From rest under a constant force, damping ratio 0.1: the closed form, then x -> F/k, v -> 0."""
    m, k, zeta, force, h = 1.0, 1e5, 0.1, 50.0, 1e-3
    w0 = math.sqrt(k / m)
    c = 2 * zeta * math.sqrt(k * m)
    s = swashplate(parameters(m, k, c, force=force))
    t, out = run(s, h, 300)  # 15 periods of the damped response
    wd, decay = w0 * math.sqrt(1 - zeta**2), np.exp(-zeta * w0 * t)
    static = force / k
    x_expected = static * (1 - decay * (np.cos(wd * t) + zeta * w0 / wd * np.sin(wd * t)))
    v_expected = static * decay * (w0**2 / wd) * np.sin(wd * t)
    assert_close("position", out[:, 0], x_expected)
    assert_close("velocity", out[:, 1], v_expected)
    assert np.max(out[:, 0]) > 1.5 * static, "no overshoot: the response is not the under-damped one"

    # Long steps to t = 3 s, where the transient is exp(-zeta w0 t) = e^-95 of its start.
    s.run([0.05] * 54, OUTPUTS)
    assert s.time == pytest.approx(3.0, abs=1e-12)
    x_end, v_end = s.get_reals(OUTPUTS)
    assert abs(x_end - static) <= 1e-12 * static, f"x = {x_end} m, F/k = {static} m"
    assert abs(v_end) <= 1e-12 * static * w0, f"v = {v_end} m/s"


REGIMES = {  # (mass kg, stiffness N/m, damping N s/m, communication step s)
    "under-damped": (1.0, 1e4, 60.0, 1e-3),  # zeta 0.3
    "critically damped": (1.0, 1e4, 200.0, 1e-3),  # (c/2m)^2 == k/m exactly
    "near-critical, under": (1.0, 1e4, 200.0 * (1 - 1e-12), 1e-3),  # wd h = 1.4e-7
    "near-critical, over": (1.0, 1e4, 200.0 * (1 + 1e-12), 1e-3),
    "over-damped": (1.0, 1e4, 800.0, 1e-3),  # zeta 4
    "over-damped, long steps": (1.0, 1e4, 800.0, 2e-2),  # the fast mode decays by e^-16 per step
    "damper, no spring": (0.5, 0.0, 5.0, 1e-3),
    "free mass": (0.5, 0.0, 0.0, 1e-3),
}


@pytest.mark.parametrize("regime", REGIMES)
def test_every_damping_regime_matches_the_matrix_exponential(swashplate, regime):
    m, k, c, h = REGIMES[regime]
    # The spring relaxed at 2 mm (the servos' height): it moves the static deflection, not the dynamics.
    p = parameters(m, k, c, x0=1e-3, v0=-0.2, force=30.0, rest=2e-3)
    t, out = run(swashplate(p), h, 300 if h < 1e-2 else 40)
    reference = matrix_exponential_solution(p, t)
    assert_close(f"{regime}: position", out[:, 0], reference[:, 0])
    assert_close(f"{regime}: velocity", out[:, 1], reference[:, 1])


def test_results_do_not_depend_on_the_communication_step(swashplate):
    """Under a constant force the zero-order hold is exact: 1 ms steps, 0.1 ms steps and uneven steps agree."""
    p = parameters(1.0, 2e5, 20.0, x0=-5e-4, v0=0.1, force=-40.0)
    coarse = swashplate(p, instance_name="coarse")
    fine = swashplate(p, instance_name="fine")
    uneven = swashplate(p, instance_name="uneven")
    rng = np.random.default_rng(7)
    for _ in range(50):  # to t = 50 ms, compared every 1 ms
        coarse.step(1e-3)
        fine.run([1e-4] * 10, OUTPUTS)
        cuts = np.sort(rng.uniform(0.0, 1e-3, size=3))
        uneven.run(np.diff(np.concatenate([[0.0], cuts, [1e-3]])), OUTPUTS)
        a, b, u = coarse.get_reals(OUTPUTS), fine.get_reals(OUTPUTS), uneven.get_reals(OUTPUTS)
        # scales: the amplitude of the motion (0.5 mm, 0.1 m/s) and its velocity
        assert np.all(np.abs(b - a) <= 1e-11 * np.array([1e-3, 0.3])), (coarse.time, a, b)
        assert np.all(np.abs(u - a) <= 1e-11 * np.array([1e-3, 0.3])), (coarse.time, a, u)


# --------------------------------------------------------------------------------------------------
# Refusals


BAD_PARAMETERS = [
    ("swashplate.mass", 0.0),
    ("swashplate.mass", -1.0),
    ("swashplate.support_stiffness", -10.0),
    ("swashplate.support_damping", -0.5),
    ("swashplate.initial_position", math.inf),
    ("swashplate.rest_position", -math.inf),
]


@pytest.mark.parametrize("name, value", BAD_PARAMETERS, ids=[f"{n}={v}" for n, v in BAD_PARAMETERS])
def test_non_physical_parameter_is_refused_with_a_message(swashplate, name, value):
    s = swashplate({name: value})  # pythonfmu cannot fail fmi2ExitInitializationMode with fmi2Error
    errors = s.log.at_least(FMI2_ERROR)
    assert errors, f"no error logged for {name} = {value}:\n{s.describe()}"
    assert name in errors[0].message and value in numbers_in(errors[0].message), errors[0].message
    x_before = s.get_reals(OUTPUTS)
    with pytest.raises(FMICallException) as refused:
        s.step(1e-3)
    assert refused.value.status == FMI2_DISCARD, s.describe()
    assert np.array_equal(s.get_reals(OUTPUTS), x_before), "a refused step moved the swashplate"


def test_physical_edge_values_are_accepted(swashplate):
    """No spring and no damper is a free mass, not an error."""
    s = swashplate(parameters(0.1, 0.0, 0.0, force=1.0))
    s.step(0.2)
    assert not s.log.at_least(FMI2_ERROR), s.describe()
    assert s.get_reals(OUTPUTS) == pytest.approx([0.5 * 1.0 / 0.1 * 0.2**2, 1.0 / 0.1 * 0.2], rel=1e-14)


def test_non_finite_force_is_refused(swashplate):
    s = swashplate(parameters(1.0, 1e4, 10.0, x0=1e-3))
    s.step(1e-3)
    before = s.get_reals(OUTPUTS)
    s.set({"pitch_link.force": math.nan})
    with pytest.raises(FMICallException) as refused:
        s.step(1e-3)
    assert refused.value.status == FMI2_DISCARD
    assert "pitch_link.force" in s.log.text(FMI2_ERROR)
    assert np.array_equal(s.get_reals(OUTPUTS), before)


def test_simulate_fmu_stops_at_the_start_on_a_bad_parameter(swashplate, swashplate_model):
    """fmpy's simulate_fmu ends the run at the first fmi2Discard, the FMU asking to terminate: no time passes."""
    result, s = simulate(swashplate, swashplate_model, {"swashplate.mass": -1.0}, stop_time=0.1,
                         output_interval=1e-3)
    assert np.all(result["time"] == 0.0), result["time"]
    assert "swashplate.mass" in s.log.text(FMI2_ERROR), s.describe()


# --------------------------------------------------------------------------------------------------
# OSP libcosim


def _libcosim_slave(execution: CosimExecution, model: ModelInfo, name: str, start_values: dict):
    local_slave = CosimLocalSlave(fmu_path=str(model.path), instance_name=name)
    index = execution.add_local_slave(local_slave=local_slave)
    assert index >= 0, f"libcosim could not add {model.path.name} as {name}"
    for var, value in start_values.items():
        assert execution.real_initial_value(slave_index=index, variable_reference=model.vr(var), value=float(value))
    return local_slave, index


def test_libcosim_gives_fmpys_trajectory_under_a_constant_force(swashplate_model, swashplate):
    step_ns, n_steps = 1_000_000, 400
    p = parameters(1.0, 2e5, 20.0, x0=1e-3, force=80.0)
    execution = CosimExecution.from_step_size(step_size=step_ns)
    local_slave, index = _libcosim_slave(execution, swashplate_model, "swashplate", p)  # kept alive to the end
    observer = CosimObserver.create_time_series(buffer_size=n_steps + 16)
    execution.add_observer(observer=observer)
    record(observer, index, swashplate_model, OUTPUTS)
    assert execution.simulate_until(target_time=n_steps * step_ns), execution.status()
    cosim = recorded(observer, index, swashplate_model, OUTPUTS, n_steps)

    # fmpy called exactly as libcosim calls the FMU (time points k * step_ns / 1e9): the same numbers.
    replay = swashplate(p, instance_name="replay")
    times = libcosim_step_times(step_ns, n_steps)
    rows = []
    for k in range(n_steps):
        replay.time = times[k]
        replay.step_to(times[k + 1])
        rows.append(replay.get_reals(OUTPUTS))
    rows = np.array(rows)
    for i, name in enumerate(OUTPUTS):
        assert cosim[name].tobytes() == rows[:, i].tobytes(), f"{name}: libcosim differs from fmpy's replay"

    # fmpy's simulate_fmu at 1 ms (steps that differ from libcosim's by ulps), and the exact solution.
    result, _ = simulate(swashplate, swashplate_model, p, stop_time=n_steps * 1e-3, output_interval=1e-3,
                         output=OUTPUTS)
    reference = matrix_exponential_solution(p, cosim["time"])
    for i, name in enumerate(OUTPUTS):
        assert_close(f"{name} vs simulate_fmu", cosim[name], result[name][1:], rtol=1e-12)
        assert_close(f"{name} vs exact", cosim[name], reference[:, i])
    assert abs(cosim["swashplate.position"][-1] - 80.0 / 2e5) < 0.05 * 80.0 / 2e5, "not settling at F/k"


def test_libcosim_connection_holds_the_other_slaves_output_over_the_step(swashplate_model, swashplate):
    """Two swashplates, A's position feeding B's force input (a plumbing check, units aside): over step k
    B sees A's output at t_k, A's initial value over the first step. The coupling with RotorBlade relies on it."""
    step_ns, n_steps = 1_000_000, 200
    pa = parameters(1.0, 1e4, 5.0, x0=2.0)  # A swings +-2 "m", so B is driven by +-2 "N"
    pb = parameters(0.2, 5e4, 2.0)
    execution = CosimExecution.from_step_size(step_size=step_ns)
    slave_a, a = _libcosim_slave(execution, swashplate_model, "a", pa)
    slave_b, b = _libcosim_slave(execution, swashplate_model, "b", pb)
    connect_real(execution, a, "swashplate.position", b, "pitch_link.force")
    with pytest.raises(ValueError):
        connect_real(execution, a, "swashplate.position", b, "swashplate.mass")  # a parameter, not an input
    with pytest.raises(LookupError):
        connect_real(execution, a, "swashplate.tilt", b, "pitch_link.force")
    observer = CosimObserver.create_time_series(buffer_size=n_steps + 16)
    execution.add_observer(observer=observer)
    record(observer, a, swashplate_model, OUTPUTS)
    record(observer, b, swashplate_model, OUTPUTS)
    assert execution.simulate_until(target_time=n_steps * step_ns), execution.status()
    out_a = recorded(observer, a, swashplate_model, OUTPUTS, n_steps)
    out_b = recorded(observer, b, swashplate_model, OUTPUTS, n_steps)

    replay = swashplate(pb, instance_name="replay_b")
    times = libcosim_step_times(step_ns, n_steps)
    held = np.concatenate([[pa["swashplate.initial_position"]], out_a["swashplate.position"][:-1]])
    rows = []
    for k in range(n_steps):
        replay.time = times[k]
        replay.set({"pitch_link.force": float(held[k])})
        replay.step_to(times[k + 1])
        rows.append(replay.get_reals(OUTPUTS))
    rows = np.array(rows)
    assert np.max(np.abs(rows[:, 0])) > 0, "B never moved"
    for i, name in enumerate(OUTPUTS):
        assert out_b[name].tobytes() == rows[:, i].tobytes(), f"B's {name} is not the response to A's held output"


def test_libcosim_refuses_a_bad_parameter(swashplate_model):
    execution = CosimExecution.from_step_size(step_size=1_000_000)
    local_slave, index = _libcosim_slave(execution, swashplate_model, "bad", {"swashplate.mass": -2.0})
    assert not execution.step()
    status = execution.status()
    assert CosimExecutionState(status.state) == CosimExecutionState.ERROR and status.current_time == 0, status
