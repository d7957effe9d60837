"""dist/RotorBlade.fmu through fmpy: validation, free vibration against the FMU's own linearization, the
seed's start-up case (15 s and 60 s), the seed's moment-shear check along the span, communication-step
independence, FMU state, and refused values.

Parameter values come from the model description (the seed case is the FMU's default experiment) or are
set explicitly here; the blade's constants used in the analytical estimates are read from the FMU's start
values, nothing from the Rust sources. Each tolerance is stated where it is used, with the reason.

Fixtures for RotorBlade are defined here (conftest.py holds the ImpedanceDevice ones); the libcosim test
imports them from this module.
"""

from __future__ import annotations

import functools
import math
import shutil
import tempfile
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np
import pytest
from fmpy import extract, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import DIST, FMI2_DISCARD, FMI2_ERROR, ModelInfo, Slave, SimulationRun, all_finite, numbers_in

N_STATIONS = 11  # FMU.md: output stations k = 1..11 at x/R = (k-1)/10


# --------------------------------------------------------------------------------------------------
# Fixtures


@pytest.fixture(scope="session")
def rotor_fmu() -> Path:
    path = DIST / "RotorBlade.fmu"
    if not path.is_file():
        pytest.fail(
            f"{path} is missing: build it first with `make fmu` "
            "(cargo build --release --lib && cargo run --release -p fmu-build -- dist)",
            pytrace=False,
        )
    return path


@pytest.fixture(scope="session")
def rotor_model(rotor_fmu: Path) -> Iterable[ModelInfo]:
    unzipdir = Path(tempfile.mkdtemp(prefix="RotorBlade_"))
    extract(str(rotor_fmu), str(unzipdir))
    yield ModelInfo(rotor_fmu, unzipdir)
    shutil.rmtree(unzipdir, ignore_errors=True)


@pytest.fixture
def rotor(slave, rotor_model: ModelInfo) -> Callable[..., Slave]:
    """rotor(instance_name) -> Slave of RotorBlade (conftest's `slave`: freed after the test)."""

    def _make(instance_name: str = "blade", **kwargs) -> Slave:
        return slave(instance_name, model=rotor_model, **kwargs)

    return _make


@pytest.fixture
def rotor_simulate(simulate, rotor_model: ModelInfo) -> Callable[..., SimulationRun]:
    """conftest's `simulate` (fmpy's simulate_fmu on an instance of our own) for RotorBlade."""
    return functools.partial(simulate, rotor_model)


# --------------------------------------------------------------------------------------------------
# Helpers


def station_names(quantity: str) -> list[str]:
    return [f"station[{k}].{quantity}" for k in range(1, N_STATIONS + 1)]


def stations(s: Slave, quantities: Sequence[str]) -> dict[str, np.ndarray]:
    """The spanwise distribution (11 stations, root to tip) of each quantity at the instance's current time."""
    names = [n for q in quantities for n in station_names(q)]
    values = s.get_reals(names).reshape(len(quantities), N_STATIONS)
    return dict(zip(quantities, values))


def blade_constants(model: ModelInfo) -> dict[str, float]:
    names = ["blade.length", "blade.mass_per_length", "blade.EI_flap", "blade.EI_lag", "blade.EA",
             "rotor.spinup_acceleration", "rotor.spinup_duration"]
    return {n.split(".", 1)[1]: float(model.start(n)) for n in names}


def enum(model: ModelInfo, name: str, item: str) -> int:
    return model.enum_value(name, item)


def constant_speed(model: ModelInfo, omega: float, **extra) -> dict[str, Any]:
    """Rotor speed from the inputs at a constant omega, starting from the static equilibrium at that speed,
    with the FMU's modes linearized at the same speed."""
    return {
        "rotor.speed_mode": enum(model, "rotor.speed_mode", "input"),
        "rotor.omega_input": omega,
        "rotor.omega_dot_input": 0.0,
        "initial.state": enum(model, "initial.state", "steady"),
        "modes.rotor_speed": omega,
        **extra,
    }


def scale_of(y) -> float:
    return max(float(np.max(np.abs(y))), 1e-300)


def common(reference, other) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the time points the two results share (to the nanosecond)."""
    a = np.round(np.asarray(reference["time"]) / 1e-9).astype(np.int64)
    b = np.round(np.asarray(other["time"]) / 1e-9).astype(np.int64)
    _, i, j = np.intersect1d(a, b, return_indices=True)
    return i, j


def aero_on(model: ModelInfo) -> bool:
    return "aero.enabled" in model.variables and bool(model.start("aero.enabled"))


# --------------------------------------------------------------------------------------------------
# The archive


def test_validate_fmu_reports_no_problem(rotor_fmu):
    problems = validate_fmu(str(rotor_fmu))
    assert problems == [], "fmpy.validation.validate_fmu:\n" + "\n".join(problems)


def test_names_of_the_contract_are_declared(rotor_model: ModelInfo):
    """The FMU.md names this file relies on, with their causality (a missing name fails here, not deep in a run)."""
    md = rotor_model.md
    assert md.coSimulation.modelIdentifier == "RotorBlade"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    expected = {
        "parameter": ["blade.length", "blade.mass_per_length", "blade.EI_flap", "blade.EI_lag", "blade.EA",
                      "blade.elements", "rotor.speed_mode", "rotor.spinup_acceleration", "rotor.spinup_duration",
                      "initial.state", "solver.step", "solver.rho_inf", "environment.gravity", "modes.rotor_speed"],
        "input": ["rotor.omega_input", "rotor.omega_dot_input", "tip.force_flap", "tip.force_lag"],
        "output": ["rotor.omega", "tip.axial", "tip.lag", "tip.flap", "tip.twist", "root.tension",
                   "root.lag_moment", "root.flap_moment"]
        + [n for q in ("flap", "lag", "tension", "flap_moment", "lag_moment", "flap_shear", "lag_shear",
                       "flap_moment_nd", "lag_moment_nd", "flap_shear_nd", "lag_shear_nd") for n in station_names(q)],
        "calculatedParameter": ["mode[1].frequency", "mode[1].kind", "mode[2].frequency", "mode[2].kind"],
    }
    for causality, names in expected.items():
        for name in names:
            assert rotor_model.var(name).causality == causality, name
    assert "x/R = 0.1" in rotor_model.var("station[2].lag_moment").description


# --------------------------------------------------------------------------------------------------
# Free vibration at constant speed: rings at the frequency of the FMU's own linearization

PULSE_FORCE = 1.0  # N, at the tip
PULSE_DURATION = 5e-3  # s: short against every period of interest (>= 3.8 ms for the 6th mode at 206 rad/s)
COMM_STEP = 1e-3  # s: the output sampling (Nyquist 500 Hz)
RING_SOLVER_STEP = 2e-4  # s
MIN_PERIODS = 200
# The record holds >= MIN_PERIODS periods, so one FFT bin (1/T) is <= 0.5 % of the frequency and the peak
# bin alone lies within 0.25 %; a Hann window zero-padded 16x with a parabolic fit places an isolated line
# to a small fraction of a bin. With solver.step = 0.2 ms the integrator's period error, ~(omega dt)^2 / 12,
# is <= 3.3e-4 for the 49 Hz lag mode. So 0.5 % is the tolerance: four times the worst of those, and still
# tight enough to catch a wrong frequency (the default solver.step of 1 ms alone shifts the lag mode by 0.8 %).
FREQUENCY_RTOL = 5e-3


def dominant_frequency(t: np.ndarray, y: np.ndarray, oversample: int = 16) -> float:
    """The frequency of the highest line of the spectrum of y(t) (uniform samples), interpolated."""
    y = y - np.mean(y)
    dt = float(t[1] - t[0])
    n = len(y) * oversample
    spectrum = np.abs(np.fft.rfft(y * np.hanning(len(y)), n))
    f = np.fft.rfftfreq(n, dt)
    k = int(np.argmax(spectrum[1:-1])) + 1
    a, b, c = np.log(spectrum[k - 1:k + 2])
    shift = 0.5 * (a - c) / (a - 2 * b + c)
    return float(f[k] + shift * (f[1] - f[0]))


RINGS = [
    (206.0, "flap", "hingeless"),
    (206.0, "lag", "hingeless"),
    (100.0, "flap", "hingeless"),
    (100.0, "lag", "hingeless"),
    # The elastic seed blade on the articulated hub (default offsets, free hinges): its lowest flap and
    # lag modes are the hinge modes, measured on the hinge angles.
    (206.0, "flap", "articulated"),
    (206.0, "lag", "articulated"),
]


@pytest.mark.parametrize("omega,kind,hub", RINGS, ids=[f"{k}-{w:g}rad_s-{h}" for w, k, h in RINGS])
def test_free_vibration_rings_at_the_linearized_frequency(rotor_model, rotor, omega, kind, hub):
    """A short tip-force pulse at constant rotor speed, from the static equilibrium; the tip then rings
    freely (no damping, no aerodynamics). Its dominant frequency is that of the FMU's lowest mode of this
    kind (mode[k].frequency, rotating frame, linearized at modes.rotor_speed = omega)."""
    s = rotor(f"ring_{kind}_{hub}")
    s.initialize(constant_speed(rotor_model, omega, **{"solver.step": RING_SOLVER_STEP,
                                                       "hub.type": enum(rotor_model, "hub.type", hub)}))
    kinds = [s.get([f"mode[{k}].kind"])[0] for k in range(1, 7)]
    freqs = [s.get([f"mode[{k}].frequency"])[0] for k in range(1, 7)]
    flap, lag = enum(rotor_model, "mode[1].kind", "flap"), enum(rotor_model, "mode[1].kind", "lag")
    if hub == "hingeless":
        assert kinds[0] == flap, f"mode 1 should be the first flap mode at {omega} rad/s: kinds {kinds}, {freqs} Hz"
    wanted = flap if kind == "flap" else lag
    assert wanted in kinds, f"no {kind} mode among the first six: kinds {kinds}"
    k_mode = kinds.index(wanted) + 1
    f_mode = freqs[k_mode - 1]
    assert all(math.isfinite(f) and f > 0 for f in freqs), freqs

    tip = f"tip.{kind}" if hub == "hingeless" else f"hinge.{kind}"
    y0 = s.get([tip])[0]
    force = f"tip.force_{kind}"
    s.set({force: PULSE_FORCE})
    s.run([COMM_STEP] * round(PULSE_DURATION / COMM_STEP), [tip])
    s.set({force: 0.0})
    record = max(5.0, MIN_PERIODS / f_mode)
    t, y = s.run([COMM_STEP] * math.ceil(record / COMM_STEP), [tip])
    y = y[:, 0]
    assert all_finite(y), s.describe()
    length = rotor_model.start("blade.length")
    assert abs(y0) < 1e-6 * length, f"{tip} = {y0} m before the pulse: not the static equilibrium"
    amplitude = 0.5 * float(np.ptp(y))
    assert 0 < amplitude < 1e-2 * length, f"ring amplitude {amplitude} m: not a small-amplitude free vibration"

    measured = dominant_frequency(t, y)
    if hub == "articulated":
        # A tip pulse puts most of the hinge angle's motion into the first elastic flap mode of the hinged
        # blade (the rigid flapping mode's line is the smaller one): the line must be that of one of the FMU's
        # modes of this kind, the nearest.
        same = [k for k in range(1, 7) if kinds[k - 1] == wanted]
        k_mode = min(same, key=lambda k: abs(freqs[k - 1] - measured))
        f_mode = freqs[k_mode - 1]
    print(f"{tip} at {omega} rad/s: {measured:.4f} Hz over {t[-1] - t[0]:.2f} s, mode[{k_mode}] {f_mode:.4f} Hz, "
          f"{measured / f_mode - 1:+.2e}; amplitude {amplitude:.3e} m")
    assert measured == pytest.approx(f_mode, rel=FREQUENCY_RTOL), (
        f"{tip} at {omega} rad/s rings at {measured:.4f} Hz; mode[{k_mode}] ({kind}) is {f_mode:.4f} Hz "
        f"({measured / f_mode - 1:+.2e})"
    )


# --------------------------------------------------------------------------------------------------
# The seed's case: start-up at 20.6 rad/s^2 for 10 s, then 206 rad/s (the FMU's defaults)

SEED_OUTPUT_INTERVAL = 0.01  # s; 10 internal steps of the default solver.step (1 ms) per communication step
# Constant-speed checks against the linear closed forms u_tip = m Omega^2 R^3 / (3 EA), T_root = m Omega^2 R^2 / 2.
# They omit the self-stretching of the centrifugal load, m Omega^2 u, a relative correction of order
# m Omega^2 R^2 / EA = 1.6e-3 at 206 rad/s: 0.5 % allows for it three times over.
CENTRIFUGAL_RTOL = 5e-3
# The start-up's Euler load m Omega_dot x (lag direction) is applied as a step at t = 0 and removed as a step
# at the end of the start-up: the undamped blade's lag response to a step is at most twice the static
# deflection, delta = 11 m Omega_dot R^5 / (120 EI_lag) (uniform cantilever under a load growing linearly to
# the tip), and the removal step adds no more than the same 2 delta swing about zero. Centrifugal stiffening
# only lowers it; 5 % allows for the higher modes' share.
LAG_STEP_FACTOR = 2.0 * 1.05


def seed_bounds(r, model: ModelInfo, run_log) -> None:
    c = blade_constants(model)
    R, m = c["length"], c["mass_per_length"]
    t = r["time"]
    for name in model.real_outputs():
        assert all_finite(r[name]), f"{name} is not finite\n{run_log}"

    # The schedule: Omega = a t during the start-up, then a * duration.
    omega_expected = c["spinup_acceleration"] * np.minimum(t, c["spinup_duration"])
    omega_final = c["spinup_acceleration"] * c["spinup_duration"]
    assert omega_final == pytest.approx(206.0)
    assert np.max(np.abs(r["rotor.omega"] - omega_expected)) <= 1e-9 * omega_final, "rotor.omega is off the schedule"
    assert r["rotor.omega"][-1] == pytest.approx(206.0, rel=1e-12)

    delta = 11 * m * c["spinup_acceleration"] * R**5 / (120 * c["EI_lag"])
    lag_max = float(np.max(np.abs(r["tip.lag"])))
    assert lag_max <= LAG_STEP_FACTOR * delta, (
        f"max |tip.lag| = {lag_max:.4e} m exceeds {LAG_STEP_FACTOR} x the static Euler-load deflection "
        f"{delta:.4e} m (= {LAG_STEP_FACTOR * delta / R:.2%} of R)"
    )
    assert lag_max < 1e-2 * R
    print(f"max |tip.lag| = {lag_max:.4e} m = {lag_max / delta:.3f} x the static Euler-load deflection {delta:.4e} m "
          f"({lag_max / R:.3%} of R); max |tip.flap| = {np.max(np.abs(r['tip.flap'])):.2e} m, "
          f"max |tip.twist| = {np.max(np.abs(r['tip.twist'])):.2e} rad")
    if not aero_on(model):
        # Nothing loads flap or torsion except through the section offsets e, e_A ~ 1e-11 m.
        assert np.max(np.abs(r["tip.flap"])) <= 1e-9 * R, "tip.flap moved without flap loads"
        assert np.max(np.abs(r["tip.twist"])) <= 1e-9, "tip.twist moved without torsional loads"

    steady = t >= c["spinup_duration"] + 0.5
    u_lin = m * omega_final**2 * R**3 / (3 * c["EA"])
    t_lin = m * omega_final**2 * R**2 / 2
    print(f"tip.axial / (m Omega^2 R^3 / 3 EA) - 1 in [{np.min(r['tip.axial'][steady] / u_lin - 1):+.2e}, "
          f"{np.max(r['tip.axial'][steady] / u_lin - 1):+.2e}]; root.tension / (m Omega^2 R^2 / 2) - 1 in "
          f"[{np.min(r['root.tension'][steady] / t_lin - 1):+.2e}, "
          f"{np.max(r['root.tension'][steady] / t_lin - 1):+.2e}]")
    assert np.all(np.abs(r["tip.axial"][steady] / u_lin - 1) <= CENTRIFUGAL_RTOL), (
        f"tip.axial at constant speed {r['tip.axial'][steady][[0, -1]]} m vs m Omega^2 R^3 / (3 EA) = {u_lin:.5e} m"
    )
    assert np.all(np.abs(r["root.tension"][steady] / t_lin - 1) <= CENTRIFUGAL_RTOL), (
        f"root.tension at constant speed {r['root.tension'][steady][[0, -1]]} N vs m Omega^2 R^2 / 2 = {t_lin:.1f} N"
    )


@pytest.mark.parametrize("stop_time", [15.0, 60.0])
def test_seed_case_runs_with_bounded_outputs(rotor_model, rotor_simulate, stop_time):
    run = rotor_simulate({}, stop_time=stop_time, output_interval=SEED_OUTPUT_INTERVAL,
                         output=rotor_model.real_outputs())
    r = run.result
    assert r["time"][-1] == pytest.approx(stop_time), "the run stopped early"
    seed_bounds(r, rotor_model, run.log)
    if stop_time > 30:
        # Stable far beyond the seed's 7.6 s: no growth of the lag ring at constant speed (the integrator, at
        # solver.rho_inf < 1, can only take energy out), over 45 s = ~2200 lag periods.
        t, lag = r["time"], r["tip.lag"]
        early = 0.5 * np.ptp(lag[(t >= 10.5) & (t <= 15.5)])
        late = 0.5 * np.ptp(lag[t >= stop_time - 5])
        energy = r["energy.rotating_frame"]
        e0 = energy[np.searchsorted(t, 10.5)]
        print(f"lag ring amplitude {early:.4e} m at 10.5-15.5 s, {late:.4e} m at {stop_time - 5:g}-{stop_time:g} s; "
              f"rotating-frame energy change {np.max(energy[t >= 10.5] - energy[np.searchsorted(t, 10.5)]):+.3e} J")
        assert late <= early * 1.01, f"the lag ring grew from {early:.3e} m to {late:.3e} m"
        assert np.max(energy[t >= 10.5] - e0) <= 1e-9 * abs(e0), "rotating-frame energy grew at constant speed"


# --------------------------------------------------------------------------------------------------
# The seed's own check: the derivative of the bending moment along the span is the shear

# Stations 0.1 R apart. The moments and shears come from the equilibrium of the part outboard of each
# station; for the deflected blade that equilibrium reads -dM/dx = V - T v' (lag; flap: w'), T the tension.
# Fourth-order central differences (stations 3..9) have a truncation error h^4 M^(5) / 30, below 1e-3 of the
# largest shear here; second-order ones (stations 2..10) err by about h^2 M''' / 6, i.e. h^2 / (3 R^2) = 0.33 %
# of the shear for the Euler load's cubic moment. Tolerances, relative to the largest |V| along the span at
# that instant, or the load's static root shear V0 when larger (the lag ring makes |V| pass near zero: at
# t = 13 s of the seed case max |V| is 0.56 N against V0 = m Omega_dot R^2 / 2 = 7.2 N):
DERIVATIVE_RTOL_4 = 2e-3
DERIVATIVE_RTOL_2 = 1e-2


def derivative_errors(st: dict[str, np.ndarray], direction: str, h: float, v0: float) -> tuple[float, float]:
    """max |-dM/dx - (V - T u')| / max(max |V|, v0) with 4th- and 2nd-order central differences."""
    M, V, T, u = (st[f"{direction}_moment"], st[f"{direction}_shear"], st["tension"], st[direction])

    def d4(y):
        return (-y[4:] + 8 * y[3:-1] - 8 * y[1:-3] + y[:-4]) / (12 * h)

    def d2(y):
        return (y[2:] - y[:-2]) / (2 * h)

    scale = max(scale_of(V), v0)
    e4 = np.max(np.abs(-d4(M) - (V[2:-2] - T[2:-2] * d4(u)))) / scale
    e2 = np.max(np.abs(-d2(M) - (V[1:-1] - T[1:-1] * d2(u)))) / scale
    return float(e4), float(e2)


def check_derivatives(s: Slave, model: ModelInfo, direction: str, instants: Sequence[float], step: float,
                      what: str, v0: float) -> list[str]:
    h = model.start("blade.length") / (N_STATIONS - 1)
    quantities = [direction, "tension", f"{direction}_moment", f"{direction}_shear"]
    lines = []
    for t in instants:
        n = round((t - s.time) / step)
        if n > 0:
            s.run([step] * n, ["tip.lag"])
        st = stations(s, quantities)
        assert all_finite(np.concatenate(list(st.values()))), f"{what}: non-finite station outputs at {t} s"
        e4, e2 = derivative_errors(st, direction, h, v0)
        v_max = scale_of(st[f"{direction}_shear"])
        lines.append(f"t = {s.time:5.2f} s, max|V| = {v_max:8.3f} N: 4th-order {e4:.2e}, 2nd-order {e2:.2e}")
        assert v_max > 1e-3 * v0, f"{what}: no {direction} shear at {t} s (max {v_max} N): nothing to check"
        assert e4 <= DERIVATIVE_RTOL_4 and e2 <= DERIVATIVE_RTOL_2, (
            f"{what}: -d({direction}_moment)/dx differs from {direction}_shear - tension * slope\n" + "\n".join(lines)
        )
    return lines


SNAPSHOTS = [0.5, 2.0] + [float(t) for t in range(5, 16)]  # the seed's curves: t = 5 .. 15 s, from 50 % speed


def test_lag_moment_derivative_matches_shear_in_the_seed_case(rotor_model, rotor):
    """Seed Figs. 3 (lag) at 1 s intervals from 50 % speed, plus two early instants: without aerodynamics
    the lag loads (Euler and Coriolis) are the only ones along the span."""
    s = rotor("seed_lag")
    s.initialize({})
    c = blade_constants(rotor_model)
    v0 = c["mass_per_length"] * c["spinup_acceleration"] * c["length"] ** 2 / 2
    lines = check_derivatives(s, rotor_model, "lag", SNAPSHOTS, SEED_OUTPUT_INTERVAL, "seed case, lag", v0)
    print("\n".join(lines))


@pytest.mark.parametrize("omega", [206.0, 100.0])
def test_flap_moment_derivative_matches_shear_under_gravity(rotor_model, rotor, omega):
    """Gravity (9.81 m/s^2 along the hub's -Z) gives the flap direction a load; at constant speed from the
    static equilibrium, where the centrifugal tension's T w' carries most of the shear."""
    s = rotor("gravity_flap")
    s.initialize(constant_speed(rotor_model, omega, **{"environment.gravity": 9.81}))
    c = blade_constants(rotor_model)
    v0 = c["mass_per_length"] * 9.81 * c["length"]
    lines = check_derivatives(s, rotor_model, "flap", [0.0, 0.5], SEED_OUTPUT_INTERVAL, f"gravity at {omega} rad/s",
                              v0)
    print("\n".join(lines))


def test_seed_case_with_gravity(rotor_model, rotor):
    """The seed's start-up with gravity on, from the blade at rest sagging under its weight (initial.state =
    steady): runs to 15 s, and the flap moment's derivative is the shear at the seed's instants (5 .. 15 s,
    where the blade is stiffened by at least 103 rad/s).

    From the undeformed blade (the default start) gravity arrives as a step load at t = 0 and rings every
    flap mode undamped (no aerodynamics; the integrator's damping only reaches the modes the step does not
    resolve). The third and higher flap modes have half-wavelengths near 2-3 station spacings, which the
    differences across 11 stations cannot follow: there the check measures the differencing, not the loads
    (from the undeformed start: up to 3.2e-2 in 4th order and 5.1e-2 in 2nd order at 6-9 s, falling to 1.4e-3
    at 10 s as the rotor stiffens the blade). A blade at rest already sags; from that state the spin-up is
    slow against the flap modes and the distribution stays smooth enough to difference."""
    s = rotor("seed_gravity")
    s.initialize({"environment.gravity": 9.81, "initial.state": enum(rotor_model, "initial.state", "steady")})
    c = blade_constants(rotor_model)
    v0 = c["mass_per_length"] * 9.81 * c["length"]
    lines = check_derivatives(s, rotor_model, "flap", [float(t) for t in range(5, 16)], SEED_OUTPUT_INTERVAL,
                              "seed case with gravity, flap", v0)
    print("\n".join(lines))


# --------------------------------------------------------------------------------------------------
# Communication steps

COMM_STOP = 2.0  # s of the seed case: the lag ring of the start-up step, ~95 periods
# Steps that are whole multiples of solver.step keep the internal grid; the runs then differ only by the
# Newton iterations' convergence (the communication points differ by ulps, which can change where an
# iteration stops): solver.newton_tolerance = 1e-4 of m R g = 6e-4 N against the lag tip stiffness
# 3 EI_lag / R^3 = 1.3e4 N/m is 5e-8 m, 1e-4 of the tip's lag. Allowed: 1e-3 of max |tip.lag|.
# With the Newton tolerance at 1e-11 the same runs must agree to 1e-7: the time grid itself is unchanged.
ALIGNED_RTOL = 1e-3
ALIGNED_TIGHT_RTOL = 1e-7


def _lag_runs(rotor_simulate, steps, start_values=None, stop=COMM_STOP):
    return {h: rotor_simulate(start_values or {}, stop_time=stop, output_interval=h,
                              output=["tip.lag", "tip.axial"]).result for h in steps}


def _difference(reference, other, name="tip.lag", until=None) -> float:
    i, j = common(reference, other)
    assert len(i) > 50, "too few common time points"
    keep = np.ones(len(i), bool) if until is None else reference["time"][i] <= until + 1e-9
    return float(np.max(np.abs(reference[name][i][keep] - other[name][j][keep])))


@pytest.mark.parametrize("newton_tolerance,rtol", [(None, ALIGNED_RTOL), (1e-11, ALIGNED_TIGHT_RTOL)],
                         ids=["default-newton-tolerance", "newton-tolerance-1e-11"])
def test_communication_steps_that_are_multiples_of_solver_step(rotor_model, rotor_simulate, newton_tolerance, rtol):
    """Communication steps of 1, 2, 5 and 10 ms with solver.step = 1 ms (the seed case, first 2 s)."""
    assert rotor_model.start("solver.step") == 1e-3
    sv = {} if newton_tolerance is None else {"solver.newton_tolerance": newton_tolerance}
    runs = _lag_runs(rotor_simulate, [1e-3, 2e-3, 5e-3, 1e-2], sv)
    reference = runs[1e-3]
    scale = scale_of(reference["tip.lag"])
    for h, r in runs.items():
        err = _difference(reference, r)
        print(f"{h * 1e3:g} ms vs 1 ms: {err / scale:.2e} of max |tip.lag|")
        assert err <= rtol * scale, (
            f"tip.lag with a {h * 1e3:g} ms communication step differs from the 1 ms run by {err:.3e} m "
            f"= {err / scale:.2e} of its magnitude (allowed {rtol:.0e})"
        )


def test_communication_step_shorter_than_solver_step(rotor_model, rotor_simulate, rotor):
    """A 0.5 ms communication step with solver.step = 1 ms: the FMU takes 0.5 ms internal steps (solver.step
    is the largest internal step), so
    - it is the run with solver.step = 0.5 ms at a 1 ms communication step, up to the Newton tolerance
      (same internal grid: ALIGNED_RTOL);
    - against the 1 ms run it differs by the integrator's own error, which for the undamped 47-49 Hz lag ring
      (omega dt = 0.3 at 1 ms) is mostly phase: the relative period error (omega dt)^2 / 12 accumulates to
      dphi(t) = omega t [(omega dt)^2 - (omega dt / 2)^2] / 12 between the two runs, a difference of at most
      2 A sin(dphi / 2) on a ring of amplitude A. Allowed: that, with dphi taken 1.5 times, over 0.5 s;
    - and the scheme converges: halving the step again shrinks the difference at least 3 times (4 for a
      second-order scheme once the phase error dominates).
    """
    stop = 0.5
    runs = _lag_runs(rotor_simulate, [1e-3, 5e-4, 2.5e-4], stop=stop)
    same_grid = rotor_simulate({"solver.step": 5e-4}, stop_time=stop, output_interval=1e-3,
                               output=["tip.lag", "tip.axial"]).result
    scale = scale_of(runs[1e-3]["tip.lag"])
    err_grid = _difference(same_grid, runs[5e-4])
    assert err_grid <= ALIGNED_RTOL * scale, (
        f"0.5 ms communication steps differ from solver.step = 0.5 ms by {err_grid / scale:.2e} of |tip.lag|"
    )

    s = rotor("modes")
    s.initialize({})
    kinds = [s.get([f"mode[{k}].kind"])[0] for k in range(1, 7)]
    f_lag = s.get([f"mode[{kinds.index(enum(rotor_model, 'mode[1].kind', 'lag')) + 1}].frequency"])[0]
    w, dt = 2 * math.pi * f_lag, 1e-3
    amplitude = 0.5 * float(np.ptp(runs[1e-3]["tip.lag"]))
    dphi = w * stop * ((w * dt) ** 2 - (w * dt / 2) ** 2) / 12
    bound = 2 * amplitude * math.sin(min(1.5 * dphi / 2, math.pi / 2))
    err_half = _difference(runs[1e-3], runs[5e-4])
    assert err_half <= bound, (
        f"tip.lag at 0.5 ms vs 1 ms communication steps differs by {err_half:.3e} m over {stop} s, more than the "
        f"phase-error estimate {bound:.3e} m (ring amplitude {amplitude:.3e} m, dphi {dphi:.3f} rad)"
    )
    err_quarter = _difference(runs[5e-4], runs[2.5e-4])
    print(f"same grid: {err_grid / scale:.2e}; 0.5 vs 1 ms: {err_half:.3e} m (bound {bound:.3e} m, "
          f"A {amplitude:.3e} m, "
          f"dphi {dphi:.3f} rad); 0.25 vs 0.5 ms: {err_quarter:.3e} m, ratio {err_half / err_quarter:.2f}")
    assert err_half >= 3 * err_quarter, (
        f"halving the step again shrank the difference only {err_half / err_quarter:.2f} times"
    )


ROUND_OFF_RTOL = 1e-4


def test_end_of_start_up_does_not_depend_on_round_off_of_the_communication_points(rotor_model, rotor):
    """Two masters at the same 1 ms step: one accumulates t += h (10000 steps end 2e-12 s past 10 s), the
    other computes t = k h (exactly 10 s). Everything else equal (Newton tolerance 1e-11, so the iterations
    cannot tell them apart), the runs must agree to ROUND_OFF_RTOL of max |tip.lag| through the end of the
    start-up; with the schedule's breakpoint off the grid (rotor.spinup_duration = 10.0005 s) they do, to 5e-6."""
    h, n = 1e-3, 12000
    sv = {"solver.newton_tolerance": 1e-11}
    accumulating, exact = rotor("accumulating"), rotor("exact")
    accumulating.initialize(sv)
    exact.initialize(sv)
    a, b = [], []
    for k in range(n):
        accumulating.step(h)
        exact.step_to((k + 1) * h)
        a.append(accumulating.get_reals(["tip.lag"])[0])
        b.append(exact.get_reals(["tip.lag"])[0])
    a, b = np.array(a), np.array(b)
    err = float(np.max(np.abs(a - b))) / scale_of(b)
    first = int(np.argmax(np.abs(a - b) > ROUND_OFF_RTOL * scale_of(b))) + 1
    assert err <= ROUND_OFF_RTOL, (
        f"t += h and t = k h differ by {err:.2e} of max |tip.lag|, "
        f"first beyond {ROUND_OFF_RTOL:.0e} at t = {first * h:.3f} s"
    )


# --------------------------------------------------------------------------------------------------
# FMU state: get/set and serialize/deserialize


def _trajectory(s: Slave, n: int, h: float, names: Sequence[str]) -> np.ndarray:
    return s.run([h] * n, names)[1]


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def test_state_save_continue_restore_continue_is_bit_for_bit(rotor_model, rotor):
    """Seed case, 1 ms communication steps: saved at 1 s (mid start-up, lag ringing), 300 steps on; restored
    (from the state and from its bytes, in this instance and a fresh one), the same 300 steps bit for bit."""
    h = 1e-3
    names = rotor_model.real_outputs()
    s = rotor("saver")
    s.may_rewind = True
    s.initialize({})
    _trajectory(s, 1000, h, ["tip.lag"])
    t_saved = s.time
    state = s.fmu.getFMUstate()
    first = _trajectory(s, 300, h, names)
    assert np.ptp(first[:, names.index("tip.lag")]) > 0

    s.fmu.setFMUstate(state)
    s.time = t_saved
    again = _trajectory(s, 300, h, names)
    assert _same_bits(first, again), "fmi2SetFMUstate did not reproduce the run bit for bit\n" + s.describe()

    blob = s.fmu.serializeFMUstate(state)
    assert blob == s.fmu.serializeFMUstate(state), "serializing the same state twice gave different bytes"
    restored = s.fmu.deSerializeFMUstate(blob)
    s.fmu.setFMUstate(restored)
    s.time = t_saved
    from_bytes = _trajectory(s, 300, h, names)
    assert _same_bits(first, from_bytes), "the deserialized state did not reproduce the run\n" + s.describe()
    s.fmu.freeFMUstate(restored)
    s.fmu.freeFMUstate(state)

    other = rotor("loader")
    other.may_rewind = True
    other.initialize({})
    loaded = other.fmu.deSerializeFMUstate(blob)
    other.fmu.setFMUstate(loaded)
    other.time = t_saved
    elsewhere = _trajectory(other, 300, h, names)
    assert _same_bits(first, elsewhere), "a fresh instance did not continue the serialized state\n" + other.describe()
    other.fmu.freeFMUstate(loaded)

    # Damaged bytes are refused, with a message (each by a fresh instance: after fmi2Error only freeing is allowed).
    damaged = {"truncated": blob[: len(blob) // 2],
               "corrupted": blob[:100] + bytes([blob[100] ^ 0x5A]) + blob[101:]}
    for what, bad in damaged.items():
        victim = rotor(f"damaged_{what}")
        victim.initialize({})
        with pytest.raises(FMICallException) as refused:
            victim.fmu.deSerializeFMUstate(bad)
        assert refused.value.status == FMI2_ERROR, f"{what}: " + victim.describe()
        assert victim.log.at_least(FMI2_ERROR), f"the {what} state's refusal was not logged\n" + victim.describe()


# --------------------------------------------------------------------------------------------------
# Refused values

BAD_PARAMETERS = [
    ("blade.EI_flap", -1.0),
    ("blade.elements", 0),
    ("solver.step", 0.0),
    ("blade.mass_per_length", float("nan")),
]


def _refusal(s: Slave, name: str, refused: FMICallException | None, value) -> str:
    assert refused is not None, f"{name} = {value} was accepted\n" + s.describe()
    assert refused.status == FMI2_ERROR, f"{refused} (expected fmi2Error)\n" + s.describe()
    errors = "\n".join(r.message for r in s.log.at_least(FMI2_ERROR))
    lines = [line for line in errors.splitlines() if name in line]
    assert lines, f"no error message names {name}\n" + s.describe()
    return "\n".join(lines)


@pytest.mark.parametrize("name,value", BAD_PARAMETERS, ids=[f"{n}={v}" for n, v in BAD_PARAMETERS])
def test_bad_parameter_is_refused_with_a_message(rotor_model, rotor, name, value):
    """fmi2Error (at the set call, or as FMI 2.0 also allows when initialization ends), logged with the
    variable's name and its allowed range: the declared min (or max) appears in the message."""
    bounds = [b for b in (rotor_model.min(name), rotor_model.max(name)) if b is not None]
    assert bounds, f"{name} declares no min/max"
    s = rotor("bad")
    s.fmu.setupExperiment(startTime=0.0)
    refused = None
    try:
        s.set({name: value})
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
    except FMICallException as e:
        refused = e
    text = _refusal(s, name, refused, value)
    said = numbers_in(text)
    assert any(math.isclose(b, x, rel_tol=1e-9) for b in bounds for x in said), (
        f"the message does not state the allowed range {bounds}:\n{text}"
    )


def test_nan_input_is_refused_with_a_message(rotor_model, rotor):
    """A NaN tip.force_flap between steps: fmi2Error, and the message names the input and says it must be finite."""
    s = rotor("nan_input")
    s.initialize({})
    s.step(1e-3)
    refused = None
    try:
        s.set({"tip.force_flap": float("nan")})
        s.step(1e-3)
    except FMICallException as e:
        refused = e
    text = _refusal(s, "tip.force_flap", refused, "NaN")
    assert "finite" in text.lower(), f"the message does not say the allowed range (finite values):\n{text}"


# --------------------------------------------------------------------------------------------------
# The articulated hub in the seed's start-up

def test_seed_case_with_the_articulated_hub_runs_stably(rotor_model, rotor_simulate):
    """The seed's start-up (20.6 rad/s^2 for 10 s, then 206 rad/s to 15 s) on the articulated hub. A free lag
    hinge has no restoring moment at rest, so the start-up's Euler moment would turn the blade round its lag
    hinge: a lag spring (50 N m/rad) and damper (5 N m s/rad) hold it, as lag stops and dampers do on a real
    hub. Then the quasi-static lag angle at the start, -I_lag Omega_dot / k (I_lag about the lag hinge of the
    blade from L + P beyond it), is the largest, and the lag angle returns to zero at constant speed."""
    k, c = 50.0, 5.0
    run = rotor_simulate({"hub.type": enum(rotor_model, "hub.type", "articulated"), "hub.lag_hinge_stiffness": k,
                          "hub.lag_damper": c}, stop_time=15.0, output_interval=0.01,
                         output=["hinge.lag", "hinge.flap", "tip.lag", "root.lag_moment", "rotor.omega"])
    r = run.result
    assert r["time"][-1] == pytest.approx(15.0), "the run stopped early"
    for name in ["hinge.lag", "hinge.flap", "tip.lag", "root.lag_moment"]:
        assert all_finite(r[name]), name
    length = rotor_model.start("blade.length")
    m = rotor_model.start("blade.mass_per_length")
    arm = rotor_model.start("hub.pitch_link_offset") + rotor_model.start("hub.blade_root_offset")
    inertia = m * ((arm + length) ** 3 - arm ** 3) / 3
    quasi_static = inertia * rotor_model.start("rotor.spinup_acceleration") / k
    peak = float(np.max(np.abs(r["hinge.lag"])))
    print(f"peak |hinge.lag| {peak:.4f} rad against the quasi-static start {quasi_static:.4f} rad; "
          f"at 15 s {r['hinge.lag'][-1]:.2e} rad")
    # The step onset of the Euler moment overshoots the quasi-static angle by at most 2x (undamped limit).
    assert quasi_static <= peak <= 2.0 * quasi_static
    assert abs(r["hinge.flap"]).max() == 0.0, "no flap load without gravity and aerodynamics"
    assert abs(r["hinge.lag"][-1]) < 1e-3 * quasi_static, "the lag angle does not return to zero at 206 rad/s"
