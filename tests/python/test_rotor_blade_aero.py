"""dist/RotorBlade.fmu's hover aerodynamics through fmpy (issue 4; MODEL.md section 4 and check 7):
blade-element theory on a very stiff blade, thrust against Omega^2, the aerodynamic damping of the first flap
mode (the FMU's linearization against its own time response), the seed's start-up with aerodynamics, refused
aerodynamic parameters and inputs, and the higher-harmonic (N/rev) excitation.

The constants of the analytical estimates (chord, radius, lift slope, cd0, blade count) are the FMU's start
values, nothing from the Rust sources. Each tolerance is stated where it is used, with the reason.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import FMI2_ERROR, ModelInfo, Slave, all_finite, numbers_in
from test_rotor_blade_fmpy import (  # noqa: F401 (fixtures)
    N_STATIONS,
    blade_constants,
    constant_speed,
    enum,
    rotor,
    rotor_fmu,
    rotor_model,
    rotor_simulate,
)

OMEGA = 206.0  # rad/s: the seed's final speed
STIFF = 1e4  # the "very stiff" blade: EI_flap, EI_lag and GJ times this


def x_over_r() -> np.ndarray:
    return np.arange(N_STATIONS) / (N_STATIONS - 1)


def hover(model: ModelInfo, omega: float, collective: float, **extra) -> dict[str, Any]:
    """Constant rotor speed, from the hover trim at that speed (static equilibrium with the inflow iterated to
    momentum consistency), aerodynamics on, the collective as the input's start value."""
    return constant_speed(model, omega, **{
        "aero.enabled": True,
        "control.collective": collective,
        "environment.gravity": 0.0,
        **extra,
    })


def stiff_blade(model: ModelInfo, *, axial_too: bool = False) -> dict[str, Any]:
    """The seed blade with EI_flap, EI_lag and GJ (and EA when axial_too) STIFF times larger, no pretwist, no
    tip loss, quasi-steady inflow (aero.inflow_time_constant = 0), constant cd (cd1 = cd2 = 0), the
    aerodynamic centre on the elastic axis, the blade root on the shaft: blade-element theory's assumptions."""
    values = {n: STIFF * float(model.start(n)) for n in ("blade.EI_flap", "blade.EI_lag", "blade.GJ")}
    if axial_too:
        values["blade.EA"] = STIFF * float(model.start("blade.EA"))
    values.update({
        "blade.pretwist": 0.0,
        "aero.tip_loss": False,
        "aero.inflow_time_constant": 0.0,
        "aero.drag_coefficient_1": 0.0,
        "aero.drag_coefficient_2": 0.0,
        "aero.ac_offset": 0.0,
        "hub.blade_root_offset": 0.0,
    })
    return values


class Rotor:
    """The rotor constants from the FMU's start values."""

    def __init__(self, model: ModelInfo) -> None:
        self.blades = int(model.start("rotor.blade_count"))
        self.chord = float(model.start("blade.chord"))
        self.radius = float(model.start("blade.length"))  # root offset 0 (stiff_blade sets it)
        self.lift_slope = float(model.start("aero.lift_slope"))
        self.cd0 = float(model.start("aero.drag_coefficient"))
        self.rho = float(model.start("aero.air_density"))
        self.mass = float(model.start("blade.mass_per_length"))
        self.solidity = self.blades * self.chord / (math.pi * self.radius)

    def bet(self, theta: float) -> tuple[float, float, float]:
        """Blade-element theory in hover with uniform momentum inflow, solved by fixed-point iteration:
        C_T = sigma a / 2 (theta / 3 - lambda / 2), lambda = sqrt(C_T / 2); C_Q = lambda C_T + sigma cd0 / 8.
        Returns (C_T, lambda, C_Q)."""
        sa = self.solidity * self.lift_slope
        lam = math.sqrt(max(sa / 2 * theta / 3, 0.0) / 2)  # the inflow of the thrust without inflow
        for _ in range(200):
            ct = sa / 2 * (theta / 3 - lam / 2)
            new = 0.5 * (lam + math.sqrt(max(ct, 0.0) / 2))  # relaxed: the plain iteration can overshoot
            if abs(new - lam) <= 1e-15:
                break
            lam = new
        ct = sa / 2 * (theta / 3 - lam / 2)
        closed = sa / 16 * (math.sqrt(1 + 64 * theta / (3 * sa)) - 1)  # the same pair in closed form
        assert lam == pytest.approx(closed, rel=1e-12), "the BET iteration did not converge"
        return ct, lam, lam * ct + self.solidity * self.cd0 / 8

    def thrust_unit(self, omega: float) -> float:
        return self.rho * math.pi * self.radius**2 * (omega * self.radius) ** 2

    def lock_number(self) -> float:
        """gamma = rho a c R^4 / I_b with I_b = m R^3 / 3 (uniform blade about the root)."""
        return self.rho * self.lift_slope * self.chord * self.radius**4 / (self.mass * self.radius**3 / 3)


def simpson(y: np.ndarray, h: float) -> float:
    """Simpson's rule on an odd number of equally spaced samples: exact for cubics."""
    assert len(y) % 2 == 1
    return float(h / 3 * (y[0] + y[-1] + 4 * np.sum(y[1:-1:2]) + 2 * np.sum(y[2:-1:2])))


AERO_OUTPUTS = ["aero.thrust", "aero.torque", "aero.power", "aero.CT", "aero.CQ", "aero.inflow_ratio"]


def trimmed(s: Slave, seconds: float = 0.1, step: float = 1e-2) -> dict[str, float]:
    """The aero outputs at the start and after `seconds` of stepping at constant speed (they must agree:
    the start is the trim)."""
    at_start = dict(zip(AERO_OUTPUTS, s.get_reals(AERO_OUTPUTS)))
    s.run([step] * round(seconds / step), ["tip.flap"])
    after = dict(zip(AERO_OUTPUTS, s.get_reals(AERO_OUTPUTS)))
    for name in AERO_OUTPUTS:
        assert math.isfinite(after[name]), f"{name} = {after[name]}\n{s.describe()}"
        assert after[name] == pytest.approx(at_start[name], rel=1e-6, abs=1e-12), (
            f"{name} drifted from the trim: {at_start[name]} at the start, {after[name]} after {seconds} s"
        )
    return after


# --------------------------------------------------------------------------------------------------
# MODEL.md check 7: blade-element theory for hover on a very stiff blade

# Tolerance of the brief and of issue 4: 1 %. With EI and GJ stiff the blade still stretches under the
# centrifugal load (EA is the seed's): U_T = Omega (x + u) with u_tip / R = m Omega^2 R^2 / (3 EA) = 6.6e-4, which
# raises the thrust by ~0.15 % (measured) against the inextensible theory. With EA stiff as well the blade is
# rigid, and the strip theory on the FMU's quadrature must give blade-element theory to its round-off: 1e-4.
BET_RTOL = 1e-2
RIGID_BET_RTOL = 1e-4
COLLECTIVES = [0.05, 0.10, 0.15]


@pytest.mark.parametrize("axial_too,rtol", [(False, BET_RTOL), (True, RIGID_BET_RTOL)],
                         ids=["EI-GJ-stiff", "EI-GJ-EA-stiff"])
@pytest.mark.parametrize("theta", COLLECTIVES)
def test_stiff_blade_reproduces_blade_element_theory(rotor_model, rotor, theta, axial_too, rtol):
    """C_T = sigma a / 2 (theta / 3 - lambda / 2) with lambda = sqrt(C_T / 2), sigma = N c / (pi R); the
    inflow ratio is sqrt(C_T / 2) of the FMU's own C_T and of the theory's; C_Q = lambda C_T + sigma cd0 / 8;
    the coefficients are the forces over rho pi R^2 (Omega R)^2 (R); power = Omega torque; the station lift
    and in-plane force integrate (Simpson, exact for the quadratic lift and cubic torque integrand of the
    rigid blade) to the rotor's thrust and torque over rotor.blade_count blades."""
    rot = Rotor(rotor_model)
    s = rotor(f"bet_{theta}")
    s.initialize(hover(rotor_model, OMEGA, theta, **stiff_blade(rotor_model, axial_too=axial_too)))
    got = trimmed(s)
    ct, lam, cq = rot.bet(theta)
    print(f"theta = {theta}: C_T {got['aero.CT']:.6e} vs BET {ct:.6e} ({got['aero.CT'] / ct - 1:+.2e}); "
          f"lambda {got['aero.inflow_ratio']:.6f} vs {lam:.6f} ({got['aero.inflow_ratio'] / lam - 1:+.2e}); "
          f"C_Q {got['aero.CQ']:.6e} vs lambda C_T + sigma cd0 / 8 = {cq:.6e} ({got['aero.CQ'] / cq - 1:+.2e}); "
          f"T = {got['aero.thrust']:.2f} N, Q = {got['aero.torque']:.3f} N m, P = {got['aero.power']:.1f} W "
          f"(sigma = {rot.solidity:.5f})")
    assert got["aero.CT"] == pytest.approx(ct, rel=rtol), "C_T differs from blade-element theory"
    assert got["aero.inflow_ratio"] == pytest.approx(math.sqrt(got["aero.CT"] / 2), rel=rtol), (
        "aero.inflow_ratio is not sqrt(aero.CT / 2)")
    assert got["aero.inflow_ratio"] == pytest.approx(lam, rel=rtol), "the inflow differs from the theory's"
    assert got["aero.CQ"] == pytest.approx(cq, rel=rtol), "C_Q differs from lambda C_T + sigma cd0 / 8"

    # The outputs' own definitions (round-off only).
    unit = rot.thrust_unit(OMEGA)
    assert got["aero.CT"] == pytest.approx(got["aero.thrust"] / unit, rel=1e-9)
    assert got["aero.CQ"] == pytest.approx(got["aero.torque"] / (unit * rot.radius), rel=1e-9)
    assert got["aero.power"] == pytest.approx(OMEGA * got["aero.torque"], rel=1e-9)

    # The sectional loads: L = 1/2 rho c a (U_T^2 theta - U_T U_P), U_T = Omega x, U_P = lambda Omega R;
    # in-plane (aft) D = 1/2 rho c (a U_P (theta U_T - U_P) + cd0 U_T^2); no moment about the elastic axis.
    x = x_over_r() * rot.radius
    names = [f"station[{k}].{q}" for q in ("aero_lift", "aero_drag", "aero_moment") for k in range(1, N_STATIONS + 1)]
    lift, drag, moment = s.get_reals(names).reshape(3, N_STATIONS)
    lam_fmu = got["aero.inflow_ratio"]
    half = 0.5 * rot.rho * rot.chord
    ut, up = OMEGA * x, lam_fmu * OMEGA * rot.radius
    lift_theory = half * rot.lift_slope * (ut**2 * theta - ut * up)
    drag_theory = half * (rot.lift_slope * up * (theta * ut - up) + rot.cd0 * ut**2)
    lift_err = float(np.max(np.abs(lift - lift_theory))) / float(np.max(np.abs(lift_theory)))
    drag_err = float(np.max(np.abs(drag - drag_theory))) / float(np.max(np.abs(drag_theory)))
    print(f"  stations: lift within {lift_err:.1e}, in-plane force within {drag_err:.1e} of the strip formulas; "
          f"max |aero_moment| = {np.max(np.abs(moment)):.1e} N m/m")
    assert lift_err <= rtol and drag_err <= rtol, (
        f"station aero_lift {lift} vs {lift_theory}; aero_drag {drag} vs {drag_theory}")
    assert np.max(np.abs(moment)) <= 1e-9 * np.max(np.abs(lift)) * rot.chord, "moment without an ac offset"
    h = rot.radius / (N_STATIONS - 1)
    assert rot.blades * simpson(lift, h) == pytest.approx(got["aero.thrust"], rel=rtol)
    assert rot.blades * simpson(drag * x, h) == pytest.approx(got["aero.torque"], rel=rtol)


# Thrust grows as Omega^2: C_T does not depend on the speed for the stiff blade. What remains is the centrifugal
# stretch (u / R ~ 6.6e-4 at 206 rad/s, a quarter of it at 100) and the flap and twist of a blade 1e4 times
# stiffer than the seed's: well below the brief's 1 %.
OMEGA_SQUARED_RTOL = 1e-2


def test_thrust_grows_as_omega_squared(rotor_model, rotor):
    rot = Rotor(rotor_model)
    theta = 0.1
    thrust = {}
    for omega in (100.0, 200.0):
        s = rotor(f"omega_{omega:g}")
        s.initialize(hover(rotor_model, omega, theta, **stiff_blade(rotor_model)))
        got = trimmed(s)
        thrust[omega] = got["aero.thrust"]
        ct, _, _ = rot.bet(theta)
        assert got["aero.CT"] == pytest.approx(ct, rel=BET_RTOL)
    ratio = thrust[200.0] / thrust[100.0]
    print(f"T(100 rad/s) = {thrust[100.0]:.3f} N, T(200 rad/s) = {thrust[200.0]:.3f} N: ratio {ratio:.5f} "
          f"({ratio / 4 - 1:+.2e} from 4)")
    assert ratio == pytest.approx(4.0, rel=OMEGA_SQUARED_RTOL)


# --------------------------------------------------------------------------------------------------
# Aerodynamic damping of the first flap mode: the linearization (mode[k].damping_ratio) against the FMU's free
# decay after a pulse

PULSE_LOAD = 20.0  # N/m at the tip, distributed as (x/R)^2 (~ the first flap mode shape): 0.27 mm of tip flap
PULSE_DURATION = 3e-3  # s: short against the first flap period (31 ms)
DECAY_SAMPLE = 5e-4  # s: the output sampling (Nyquist 1 kHz, above the sixth mode's 263 Hz)
DECAY_SOLVER_STEP = 2.5e-4  # s: the integrator's own damping and period error at 33 Hz are ~1e-4 here
# (solver.rho_inf stays at its default 0.9; at the default 1 ms step the fit moves by only -0.15 %).
DECAY_RECORD = 0.2  # s: the first flap mode (zeta ~ 0.2) decays by e^-8 over it
DECAY_SKIP = 5e-3  # s after the pulse: the load's end is a step, the fit starts after it
# The pulse rings the lag mode (coupled through the 0.1 rad collective, zeta ~ 0.002) and the higher flap
# modes as well; a fit of one or two damped sinusoids is biased by them (measured: 1 % to 10 %, depending on
# the window). So the free decay is fitted with as many damped exponentials as the FMU reports modes (six:
# the matrix-pencil method, order 12), and the pole nearest mode[1]'s frequency is the first flap mode.
# Tolerance: the brief's 5 %; measured for the damping ratio 0.02 % with the inflow frozen, 0.3 % (tip.flap)
# and 0.9 % (root.flap_moment) at the default inflow time constant, whose inflow dynamics also lower the
# frequency by 2.1 %. (With aero.inflow_time_constant = 0 the inflow follows the blade's flapping within a
# step and the decay's damping ratio is 40 % lower than the linearization's: not tested, see the docstring.)
DAMPING_RTOL = 5e-2
FIT_ORDER = 12


def matrix_pencil(y: np.ndarray, dt: float, order: int) -> np.ndarray:
    """The continuous-time poles s_i of y_n = sum_i c_i exp(s_i n dt), by the matrix-pencil method (Hua &
    Sarkar 1990): SVD of the Hankel matrix of the samples, truncated to `order` singular vectors."""
    n = len(y)
    pencil = n // 2
    hankel = np.array([y[i:i + pencil + 1] for i in range(n - pencil)])
    _, _, vh = np.linalg.svd(hankel, full_matrices=False)
    v = vh[:order].T
    z = np.linalg.eigvals(np.linalg.pinv(v[:-1]) @ v[1:])
    return np.log(z.astype(complex)) / dt


def fitted_modes(t: np.ndarray, y: np.ndarray, order: int) -> list[tuple[float, float]]:
    """(damped frequency Hz, damping ratio) of each oscillating pole pair of the fit, by frequency."""
    poles = matrix_pencil(y, float(t[1] - t[0]), order)
    return sorted((abs(p.imag) / (2 * math.pi), -p.real / abs(p)) for p in poles if p.imag > 1e-9)


@pytest.mark.parametrize("inflow_time_constant", [10.0, None],
                         ids=["inflow-frozen-10s", "inflow-default"])
def test_first_flap_mode_damping_matches_the_free_decay(rotor_model, rotor, inflow_time_constant):
    """The seed blade at 206 rad/s and collective 0.1 rad, from the hover trim. The linearization holds the
    uniform inflow at its trim value (it is not one of its degrees of freedom), which the time response does
    when aero.inflow_time_constant is long against the 31 ms flap period (10 s: the largest allowed); at the
    default time constant (0.02 s) it is an approximation, still within the tolerance."""
    theta = 0.1
    extra = {"solver.step": DECAY_SOLVER_STEP}
    if inflow_time_constant is not None:
        extra["aero.inflow_time_constant"] = inflow_time_constant
    s = rotor("decay")
    s.initialize(hover(rotor_model, OMEGA, theta, **extra))
    flap = enum(rotor_model, "mode[1].kind", "flap")
    modes = [tuple(s.get([f"mode[{k}].frequency", f"mode[{k}].damping_ratio", f"mode[{k}].kind"]))
             for k in range(1, 7)]
    f1, zeta1, kind1 = modes[0]
    assert kind1 == flap, f"mode 1 should be the first flap mode at {OMEGA} rad/s: {modes}"
    assert 0 < zeta1 < 1, f"mode[1].damping_ratio = {zeta1}: no aerodynamic damping\n{modes}"

    outputs = ["tip.flap", "root.flap_moment"]
    y0 = s.get_reals(outputs)
    shape = x_over_r() ** 2
    loads = {f"station[{k}].load_flap": PULSE_LOAD * shape[k - 1] for k in range(1, N_STATIONS + 1)}
    s.set(loads)
    s.run([DECAY_SAMPLE] * round(PULSE_DURATION / DECAY_SAMPLE), outputs)
    s.set({name: 0.0 for name in loads})
    t, y = s.run([DECAY_SAMPLE] * round(DECAY_RECORD / DECAY_SAMPLE), outputs)
    assert all_finite(y), s.describe()
    y = y - y0
    amplitude = float(np.max(np.abs(y[:, 0])))
    length = rotor_model.start("blade.length")
    assert 1e-6 * length < amplitude < 1e-3 * length, f"tip.flap ring of {amplitude} m: not a small free decay"

    keep = t >= t[0] + DECAY_SKIP
    rot = Rotor(rotor_model)
    lines = [f"mode[1]: {f1:.4f} Hz, zeta {zeta1:.5f} (Lock number {rot.lock_number():.3f}: gamma / 16 = "
             f"{rot.lock_number() / 16:.5f} for a hinged rigid blade); tip ring {amplitude:.2e} m"]
    for j, name in enumerate(outputs):
        fit = fitted_modes(t[keep], y[keep, j], FIT_ORDER)
        f_fit, zeta_fit = min(fit, key=lambda m: abs(m[0] - f1))
        others = ", ".join(f"{f:.2f} Hz/{z:.4f}" for f, z in fit if f != f_fit)
        lines.append(f"{name}: {f_fit:.4f} Hz, zeta {zeta_fit:.5f} ({zeta_fit / zeta1 - 1:+.2%}; frequency "
                     f"{f_fit / f1 - 1:+.2%}); other poles {others}")
        assert zeta_fit == pytest.approx(zeta1, rel=DAMPING_RTOL), "\n".join(lines)
        assert f_fit == pytest.approx(f1, rel=DAMPING_RTOL), "\n".join(lines)
    print("\n".join(lines))


# --------------------------------------------------------------------------------------------------
# The seed's case with its hover aerodynamics

# The seed says only that its hover results come from "basic aerodynamic excitations, see Ref 4" (Hodges &
# Ormiston, NASA TN D-8192): it prints no collective pitch, density, lift slope or blade count. Here: the FMU's
# defaults (sea-level air, a = 2 pi, cd0 = 0.01, 4 blades, inflow time constant 0.02 s) and 0.1 rad collective.
SEED_COLLECTIVE = 0.1
# At constant speed after the start-up the thrust, C_T, inflow and tip flap must be the constant-speed hover
# trim's: the start-up leaves a lag ring (a coupled flap part) that the aerodynamics damps only weakly. 2 %
# ("within a few percent" of the brief; measured from 10.5 s on: 8e-4 for the thrust and C_T, 3e-5 for the
# inflow, 1.8e-3 for the tip flap; at 15 s: 6e-5, 1e-6 and 2e-5).
SEED_HOVER_RTOL = 2e-2


def _seed_with_aero(rotor_model, rotor_simulate, rotor, extra, step):
    run = rotor_simulate({"aero.enabled": True, "control.collective": SEED_COLLECTIVE, **extra}, stop_time=15.0,
                         output_interval=step, output=rotor_model.real_outputs())
    r = run.result
    assert r["time"][-1] == pytest.approx(15.0), "the run stopped early"
    for name in rotor_model.real_outputs():
        assert all_finite(r[name]), f"{name} is not finite\n{run.log}"
    accel, duration = rotor_model.start("rotor.spinup_acceleration"), rotor_model.start("rotor.spinup_duration")
    t = r["time"]
    assert np.max(np.abs(r["rotor.omega"] - accel * np.minimum(t, duration))) <= 1e-9 * OMEGA

    trim = rotor("hover_trim")
    trim.initialize(hover(rotor_model, OMEGA, SEED_COLLECTIVE, **extra))
    names = ["aero.thrust", "aero.CT", "aero.inflow_ratio", "aero.CQ", "tip.flap", "tip.lag", "tip.twist"]
    ref = dict(zip(names, trim.get_reals(names)))
    end = {n: float(r[n][-1]) for n in names}
    print("at 15 s (seed start-up) vs the constant-speed hover trim at 206 rad/s:\n" + "\n".join(
        f"  {n:18s} {end[n]: .6e}  {ref[n]: .6e}  ({end[n] / ref[n] - 1:+.1e})" for n in names))
    steady = t >= duration + 0.5
    for n in ("aero.thrust", "aero.CT", "aero.inflow_ratio", "tip.flap"):
        worst = float(np.max(np.abs(r[n][steady] / ref[n] - 1)))
        print(f"  {n}: within {worst:.1e} of the trim from {duration + 0.5:g} s on")
        assert worst <= SEED_HOVER_RTOL, f"{n} at constant speed departs {worst:.2e} from the hover trim {ref[n]}"

    # Bounded: the flap overshoots the trim's only early in the start-up (measured 1.44 times at t = 0.24 s,
    # Omega = 5 rad/s, where the aerodynamic flap damping, proportional to Omega, is still small and the inflow
    # is still building up, so the lift runs ahead of the trim's): twice the trim's is the bound. The thrust
    # grows as Omega^2 along the start-up (C_T within 5 % of the final trim's from 50 % speed on: the elastic
    # twist and flap change with the speed; measured 1.8 %), and nothing is negative that should not be.
    length = rotor_model.start("blade.length")
    flap_max = float(np.max(np.abs(r["tip.flap"])))
    assert flap_max <= 2.0 * abs(ref["tip.flap"]) and flap_max < 0.1 * length, f"max |tip.flap| = {flap_max} m"
    half = t >= duration / 2
    ct_dev = float(np.max(np.abs(r["aero.CT"][half] / ref["aero.CT"] - 1)))
    assert ct_dev <= 5e-2, f"C_T departs {ct_dev:.2%} from the trim's during the start-up"
    assert np.all(r["aero.thrust"] >= 0) and np.all(r["aero.power"] >= 0)
    print(f"max |tip.flap| {flap_max * 1e3:.3f} mm, max |tip.lag| {np.max(np.abs(r['tip.lag'])) * 1e3:.3f} mm; "
          f"C_T within {ct_dev:.2%} of the trim's from 50 % speed on")


SEED_RUNS = [
    pytest.param(1e-3, {}, id="comm-step-1ms"),
    pytest.param(1e-2, {}, id="comm-step-10ms"),
    pytest.param(1e-2, {"blade.elements": 40}, id="comm-step-10ms-40-elements"),
]


@pytest.mark.parametrize("step,extra", SEED_RUNS)
def test_seed_case_with_aerodynamics(rotor_model, rotor_simulate, rotor, step, extra):
    """The seed's start-up from rest (20.6 rad/s^2 for 10 s, then 206 rad/s) with its hover aerodynamics,
    through fmpy's simulate_fmu at the communication step given (solver.step 1 ms), on the FMU's default mesh
    and on 40 elements (the seed used 99). Before the solver's robustness fix these discarded ('singular
    iteration matrix') at t = 2.172 s (10 ms steps) and t = 0.357 s (40 elements)."""
    _seed_with_aero(rotor_model, rotor_simulate, rotor, extra, step)


# --------------------------------------------------------------------------------------------------
# Refused aerodynamic parameters and inputs

BAD = [
    ("aero.air_density", -1.0, "parameter"),
    ("aero.lift_slope", float("nan"), "parameter"),
    ("rotor.blade_count", 0, "parameter"),
    ("control.collective", float("nan"), "parameter"),  # an input's start value, before initialization
    ("control.collective", 1.0, "parameter"),
    ("control.collective", float("nan"), "input"),  # between steps
    ("control.collective", 1.0, "input"),  # beyond pi/4
]


@pytest.mark.parametrize("name,value,when", BAD, ids=[f"{n}={v}-{w}" for n, v, w in BAD])
def test_bad_aerodynamic_value_is_refused_with_a_message(rotor_model, rotor, name, value, when):
    """fmi2Error (at the set call, or when initialization ends), logged with the variable's name and its
    declared range; never a NaN output."""
    bounds = [b for b in (rotor_model.min(name), rotor_model.max(name)) if b is not None]
    assert bounds, f"{name} declares no min/max"
    s = rotor("bad")
    refused = None
    try:
        if when == "parameter":
            s.fmu.setupExperiment(startTime=0.0)
            s.set({"aero.enabled": True, name: value})
            s.fmu.enterInitializationMode()
            s.fmu.exitInitializationMode()
            s.step(1e-3)
        else:
            s.initialize(hover(rotor_model, OMEGA, 0.1))
            s.step(1e-3)
            s.set({name: value})
            s.step(1e-3)
    except FMICallException as e:
        refused = e
    assert refused is not None, f"{name} = {value} was accepted: outputs {s.get_reals(AERO_OUTPUTS)}\n{s.describe()}"
    assert refused.status == FMI2_ERROR, f"{refused} (expected fmi2Error)\n" + s.describe()
    lines = [r.message for r in s.log.at_least(FMI2_ERROR) if name in r.message]
    assert lines, f"no error message names {name}\n" + s.describe()
    said = numbers_in("\n".join(lines))
    assert any(math.isclose(b, x, rel_tol=1e-9, abs_tol=1e-12) for b in bounds for x in said), (
        f"the message does not state the declared range {bounds}:\n" + "\n".join(lines))
    print("\n".join(lines))


def _declared_bounds() -> list:
    cases = []
    for name in ["aero.air_density", "aero.lift_slope", "aero.drag_coefficient", "aero.drag_coefficient_1",
                 "aero.drag_coefficient_2", "aero.inflow_time_constant", "rotor.blade_count", "aero.hh_amplitude",
                 "aero.hh_harmonic", "aero.hh_phase"]:
        for side in ("min", "max"):
            cases.append(pytest.param(name, side, id=f"{name}-{side}"))
    return cases


@pytest.mark.parametrize("name,side", _declared_bounds())
def test_declared_bounds_of_the_aerodynamic_parameters_are_accepted(rotor_model, rotor, name, side):
    """What the model description allows, the FMU accepts: each aerodynamic parameter at its declared min and
    max initializes (with the modes linearized at 206 rad/s with the aerodynamics) and steps, from the seed's
    start at rest, with finite outputs. (aero.ac_offset is bounded by the chord, as its description says: FMI
    cannot declare a range that depends on another parameter.)"""
    value = rotor_model.min(name) if side == "min" else rotor_model.max(name)
    assert value is not None
    s = rotor("bounds")
    try:
        s.initialize({"aero.enabled": True, "control.collective": 0.05, name: value})
        s.step(1e-3)
    except FMICallException:
        pytest.fail(f"{name} = {value} (its declared {side}) was refused:\n{s.log.text()}")
    assert all_finite(s.get_reals(rotor_model.real_outputs()))


# --------------------------------------------------------------------------------------------------
# Higher-harmonic excitation

HH_AMPLITUDE = 5.0  # N/m at the tip
HH_HARMONIC = 4
HH_SETTLE = 1.0  # s (34 revolutions): the flap modes' transients (zeta >= 0.025 with aerodynamics) have died
HH_REVOLUTIONS = 20  # whole revolutions fitted: an even number, so that the lightly damped lag ring of the
#                      trim at 0.1 rad collective (49.2 Hz = 1.50/rev, zeta 0.002) is orthogonal to the harmonics
HH_SAMPLE = 1e-3  # s: 7.6 samples per 4/rev period
HH_SOLVER_STEP = 2.5e-4  # s
HH_MAX = 8  # harmonics fitted: 0..8/rev
# The response is linear in the amplitude to the blade's nonlinearity at a 4/rev flap of ~1e-5 m about the
# trim (1e-5 relative and less) and the fit's leakage, which scales with the response too. The brief's 2 %.
HH_LINEAR_RTOL = 2e-2


def harmonics(psi: np.ndarray, y: np.ndarray, revolutions: int, highest: int) -> tuple[np.ndarray, float]:
    """Least-squares fit of y = c0 + sum_n (a_n cos n psi + b_n sin n psi) over the first whole `revolutions`
    of the record; returns the complex amplitudes [c0, a_1 - i b_1, ...] and the residual's rms."""
    keep = psi - psi[0] < 2 * math.pi * revolutions
    assert psi[keep][-1] - psi[0] > 2 * math.pi * revolutions * (1 - 1e-2), "the record is shorter than asked"
    psi, y = psi[keep], y[keep]
    cols = [np.ones_like(psi)]
    for n in range(1, highest + 1):
        cols += [np.cos(n * psi), np.sin(n * psi)]
    a = np.array(cols).T
    c, *_ = np.linalg.lstsq(a, y, rcond=None)
    residual = float(np.sqrt(np.mean((y - a @ c) ** 2)))
    return np.array([c[0]] + [c[2 * n - 1] - 1j * c[2 * n] for n in range(1, highest + 1)]), residual


def hh_response(rotor_model, rotor, collective: float, amplitude: float, phase: float = 0.0):
    s = rotor(f"hh_{amplitude:g}_{phase:g}")
    s.initialize(hover(rotor_model, OMEGA, collective, **{
        "solver.step": HH_SOLVER_STEP, "aero.hh_amplitude": amplitude, "aero.hh_harmonic": HH_HARMONIC,
        "aero.hh_phase": phase}))
    s.run([HH_SAMPLE] * round(HH_SETTLE / HH_SAMPLE), ["root.flap_moment"])
    n = math.ceil((HH_REVOLUTIONS + 0.5) * 2 * math.pi / OMEGA / HH_SAMPLE)
    _, y = s.run([HH_SAMPLE] * n, ["root.flap_moment", "rotor.azimuth"])
    assert all_finite(y), s.describe()
    return harmonics(y[:, 1], y[:, 0], HH_REVOLUTIONS, HH_MAX)


@pytest.mark.parametrize("collective", [0.0, 0.1])
def test_higher_harmonic_load_gives_a_linear_n_per_rev_root_moment(rotor_model, rotor, collective):
    """aero.hh_amplitude = 5 N/m at 4/rev, constant 206 rad/s, aerodynamics on (they damp the transients):
    root.flap_moment has a 4/rev component, far above its other harmonics, twice as large at twice the
    amplitude, turned by the phase parameter, and absent without the excitation."""
    base, res_base = hh_response(rotor_model, rotor, collective, HH_AMPLITUDE)
    double, res_double = hh_response(rotor_model, rotor, collective, 2 * HH_AMPLITUDE)
    turned, _ = hh_response(rotor_model, rotor, collective, HH_AMPLITUDE, math.pi / 2)
    none, _ = hh_response(rotor_model, rotor, collective, 0.0)
    n = HH_HARMONIC
    a1, a2 = abs(base[n]), abs(double[n])
    others = max(abs(base[k]) for k in range(1, HH_MAX + 1) if k != n)
    print(f"collective {collective}: 4/rev root.flap_moment {a1:.5e} N m at {HH_AMPLITUDE} N/m, {a2:.5e} at "
          f"{2 * HH_AMPLITUDE} N/m: ratio {a2 / a1:.5f}; largest other harmonic {others:.1e}; phase "
          f"{math.degrees(np.angle(base[n])):.2f} deg, with hh_phase = pi/2 "
          f"{math.degrees(np.angle(turned[n])):.2f} deg; mean {base[0].real:.4f} N m (without: "
          f"{none[0].real:.4f}); residual rms {res_base:.1e} / {res_double:.1e} N m")
    assert a1 > 1e-4, f"no 4/rev root flap moment ({a1} N m)"
    assert others <= 1e-2 * a1, "the response is not at the excitation's harmonic"
    assert a2 / a1 == pytest.approx(2.0, rel=HH_LINEAR_RTOL)
    # A phase of pi/2 turns the load, cos(4 psi + pi/2), and so the 4/rev response, by +90 degrees.
    assert turned[n] / base[n] == pytest.approx(1j, abs=HH_LINEAR_RTOL)
    assert abs(none[n]) <= 1e-6 * a1
    # The excitation is not part of the thrust the inflow sees: the mean moment is the trim's.
    assert base[0].real == pytest.approx(none[0].real, rel=1e-3, abs=1e-6)


def test_higher_harmonic_load_at_rest_is_the_declared_distribution(rotor_model, rotor):
    """At Omega = 0 the azimuth stays 0 and the excitation is the static load A (x/R)^2 cos(phase) per unit
    length: on a stiff blade the root flap moment and shear average to A R^2 cos(phase) / 4 and
    A R cos(phase) / 3 (the load comes on as a step at t = 0 and rings about them; the mean over ~200
    periods of the 0.2 kHz first mode is within 0.2 %: 1 %)."""
    R = rotor_model.start("blade.length")
    phase = 1.0
    s = rotor("hh_rest")
    s.initialize(constant_speed(rotor_model, 0.0, **stiff_blade(rotor_model), **{
        "aero.hh_amplitude": HH_AMPLITUDE, "aero.hh_harmonic": HH_HARMONIC, "aero.hh_phase": phase}))
    _, y = s.run([1e-3] * 1000, ["root.flap_moment", "root.flap_shear", "rotor.azimuth"])
    assert np.all(y[:, 2] == 0.0)
    moment, shear = float(np.mean(y[:, 0])), float(np.mean(y[:, 1]))
    m_exp, v_exp = HH_AMPLITUDE * R**2 * math.cos(phase) / 4, HH_AMPLITUDE * R * math.cos(phase) / 3
    print(f"root.flap_moment {moment:.5f} N m vs A R^2 cos(phase) / 4 = {m_exp:.5f}; root.flap_shear {shear:.5f} N "
          f"vs A R cos(phase) / 3 = {v_exp:.5f}")
    assert moment == pytest.approx(m_exp, rel=1e-2)
    assert shear == pytest.approx(v_exp, rel=1e-2)


# --------------------------------------------------------------------------------------------------
# Cyclic pitch

CYCLIC_SETTLE = 1.0  # s: the flap transient (zeta about 0.2 with aerodynamics) has died by then
CYCLIC_REVOLUTIONS = 10
# Hover, flap frequency near 1/rev: cyclic pitch theta1c cos(psi) tilts the disk by beta1s = -theta1c,
# flapping 90 degrees behind the pitch (Johnson, Helicopter Theory, hover flapping; exact for a hinged
# blade at nu = 1). The seed blade's first flap mode is at 1.02/rev: (nu^2 - 1) 8 / gamma = 0.1 detunes
# the amplitude by 0.5% and the phase by 5 degrees; its tip moves as R beta for a mode shape close to the
# rigid one. Allowed: 3% in amplitude, 8 degrees in phase; linear in theta1c within 1%.
CYCLIC_RTOL = 3e-2
CYCLIC_PHASE_TOL = math.radians(8.0)


def cyclic_response(rotor_model, rotor, cyclic_cos: float) -> complex:
    s = rotor(f"cyclic_{cyclic_cos:g}")
    s.initialize(hover(rotor_model, OMEGA, 0.1, **{"control.cyclic_cos": cyclic_cos, "solver.step": 5e-4}))
    s.run([HH_SAMPLE] * round(CYCLIC_SETTLE / HH_SAMPLE), ["tip.flap"])
    n = math.ceil((CYCLIC_REVOLUTIONS + 0.5) * 2 * math.pi / OMEGA / HH_SAMPLE)
    _, y = s.run([HH_SAMPLE] * n, ["tip.flap", "rotor.azimuth"])
    assert all_finite(y), s.describe()
    c, _ = harmonics(y[:, 1], y[:, 0], CYCLIC_REVOLUTIONS, 2)
    return c[1]


def test_cyclic_pitch_tilts_the_disk_by_the_cyclic_angle(rotor_model, rotor):
    """control.cyclic_cos through the FMU at constant 206 rad/s in hover (collective 0.1 rad): the tip's 1/rev
    flapping is R theta1c, 90 degrees behind the pitch, and linear in theta1c."""
    length = blade_constants(rotor_model)["length"]
    small, large = 0.01, 0.02
    a, b = cyclic_response(rotor_model, rotor, small), cyclic_response(rotor_model, rotor, large)
    tilt = abs(a) / (length * small)
    # c[1] = a_1 - i b_1 of y = a_1 cos psi + b_1 sin psi; a sine response to a cosine input is -90 degrees.
    lag = -np.angle(a)
    print(f"1/rev tip flap / (R theta1c) = {tilt:.4f}, phase behind the pitch {math.degrees(lag):.2f} deg, "
          f"linearity {abs(b) / abs(a):.5f}")
    assert tilt == pytest.approx(1.0, rel=CYCLIC_RTOL)
    assert abs(lag - math.pi / 2) <= CYCLIC_PHASE_TOL
    assert abs(b) / abs(a) == pytest.approx(large / small, rel=1e-2)
