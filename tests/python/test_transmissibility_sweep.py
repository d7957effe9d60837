"""examples/transmissibility_sweep.py: a tiny sweep through dist/ImpedanceDevice.fmu on a Dask LocalCluster.

Twelve cases, at rotor speed 200 rad/s: harmonics N = 3 and 5 (95.5 and 159.2 Hz, between the unlocked
resonance at 55.1 Hz and the locked one at 216.8 Hz), every mode, friction capacities 200 N (the FMU's default,
below the stick force of the locked device there, so it slips) and 5000 N (above it, so it sticks). They run on a
LocalCluster of 2 single-threaded worker processes, the script's default kind: the FMU and the script's code reach
the workers the way they reach a remote cluster (a worker plugin, Client.upload_file).

Checked: the CSV is tidy and complete; the unlocked and the sticking locked device match the analytical transfer
functions of the linear three-body and two-body systems (MODEL.md section 5 and check 8), derived here from the
equations of motion, not taken from the script; the switched device (200 N) transmits less motion and less link
force than either passive mode and dissipates energy by friction; with 5000 N its first engagement sticks and it
stays locked (the from-rest branch of documentation/impedance_device.md).
"""

from __future__ import annotations

import csv
import math
import sys
from itertools import product

import numpy as np
import pytest

from conftest import ROOT, ModelInfo

sys.path.insert(0, str(ROOT / "examples"))
import transmissibility_sweep as sweep  # noqa: E402

ROTOR_SPEED = 200.0  # rad/s
HARMONICS = [3, 5]
CAPACITIES = [200.0, 5000.0]  # N
MODES = ["unlocked", "locked", "switched"]

# The linear modes against theory. What separates the FMU's steady state from the analytical one:
# - the start transient left in the fit window: below settle_tolerance x A by construction (the script's
#   settling rule, 1e-5), so at most settle_tolerance / |X_c / W| = 7e-5 of the fitted amplitude here
#   (|X_c / W| >= 0.137), and less after the fit over whole excitation periods rejects most of it;
# - the FMU's cubic Hermite interpolation of the pitch-horn motion over a solver step: (omega dt)^4 / 384
#   = 2.4e-7 at 64 steps a period;
# - nothing from the fit itself: over whole periods of uniform samples it is exact for a harmonic response.
# So 1e-3 is 14 times the worst bound (seen: 2.4e-6 over the script's default grid of 960 cases). A modelling
# error is far larger: the actuating mass left out of the locked limit moves |X_c / W| by 5% (N = 3) and 19%
# (N = 5) here.
LINEAR_RTOL = 1e-3


def device_parameters(model: ModelInfo) -> dict:
    return {name: float(model.start(name)) for name in (
        "device.actuating_mass", "device.controlled_mass", "device.k1", "device.k2", "device.c1", "device.c2",
        "excitation.amplitude")}


def linear_response(p: dict, omega: float, contact: str) -> dict:
    """Steady harmonic response of seed Eq. 14 with the dampers (MODEL.md section 5) to w_bl = W e^{i omega t}, W = 1.

        m_a x_a'' + c2 (x_a' - w') + k2 (x_a - w) = -F_f
        m_c x_c'' + c1 (x_c' - w') + k1 (x_c - w) = +F_f
    with F_f = 0 (contact open: three bodies) or x_a = x_c (stuck: two bodies, F_f the stick force), solved for
    the phasors (X_a, X_c, F_f). Returns X_c / W, the link force F_s / W = (k1 + i omega c1)(X_c - W) / W, and
    the stick force amplitude per unit W.
    """
    z1 = p["device.k1"] + 1j * omega * p["device.c1"]
    z2 = p["device.k2"] + 1j * omega * p["device.c2"]
    a = np.array([
        [z2 - p["device.actuating_mass"] * omega**2, 0.0, 1.0],
        [0.0, z1 - p["device.controlled_mass"] * omega**2, -1.0],
        [0.0, 0.0, 1.0] if contact == "open" else [1.0, -1.0, 0.0],
    ], dtype=complex)
    b = np.array([z2, z1, 0.0], dtype=complex)
    x_a, x_c, f_f = np.linalg.solve(a, b)
    return {"motion": x_c, "link_force": z1 * (x_c - 1.0), "stick_force": abs(f_f)}


@pytest.fixture(scope="module")
def tiny_sweep(impedance_fmu, tmp_path_factory):
    try:
        import distributed  # noqa: F401
    except ImportError:  # the sweep runs on Dask: a missing requirement fails these tests, it does not skip them
        pytest.fail("dask.distributed is not installed: requirements.txt pins dask[distributed] and distributed "
                    "(`make venv`)", pytrace=False)
    source = sweep.FmuSource.from_path(impedance_fmu)
    model_md = sweep.fmu_defaults(impedance_fmu)
    cases = sweep.build_cases([ROTOR_SPEED], HARMONICS, MODES, CAPACITIES, model_md["excitation.amplitude"], source)
    lines: list[str] = []
    with sweep.dask_client(workers=2, threads_per_worker=1, processes=True) as client:
        result = sweep.run_sweep(cases, client, echo=lines.append)
        plugin_loaded = client.run(
            lambda dask_worker, name=source.plugin_name: getattr(dask_worker.plugins.get(name), "loaded", None) is not None)
    out = tmp_path_factory.mktemp("transmissibility_sweep")
    csv_path = out / "transmissibility_sweep.csv"
    sweep.write_csv(result.rows, csv_path)
    return {"cases": cases, "result": result, "lines": lines, "csv": csv_path, "out": out,
            "plugin_loaded": plugin_loaded}


def _rows(tiny_sweep) -> dict:
    with open(tiny_sweep["csv"], newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {(r["mode"], float(r["friction_capacity_n"]), int(r["harmonic"])): r for r in rows}


def test_every_case_ran_on_the_cluster(tiny_sweep):
    result = tiny_sweep["result"]
    assert not result.failures, "\n".join(f"{c.label()}: {e}" for c, e in result.failures)
    assert len(tiny_sweep["lines"]) == len(tiny_sweep["cases"]), "one progress line per finished case"
    assert all("/12 " in line for line in tiny_sweep["lines"]), tiny_sweep["lines"][:2]
    workers = {r["worker"] for r in result.rows}
    assert all(w.startswith("tcp://") for w in workers), workers
    # The FMU was shipped and extracted once per worker by the plugin, and the cases used that copy.
    assert len(tiny_sweep["plugin_loaded"]) == 2 and all(tiny_sweep["plugin_loaded"].values()), tiny_sweep["plugin_loaded"]


def test_csv_is_tidy_and_complete(tiny_sweep):
    with open(tiny_sweep["csv"], newline="") as fh:
        reader = csv.DictReader(fh)
        header = reader.fieldnames
        rows = list(reader)
    assert header == sweep.COLUMNS
    assert len(rows) == len(MODES) * len(CAPACITIES) * len(HARMONICS), "one row per case"
    keys = [(r["mode"], float(r["friction_capacity_n"]), float(r["rotor_speed_rad_s"]), int(r["harmonic"])) for r in rows]
    assert len(set(keys)) == len(keys), "a case appears twice"
    assert set(keys) == set(product(MODES, CAPACITIES, [ROTOR_SPEED], HARMONICS))
    text_columns = {"mode", "steady_state", "worker"}
    for r in rows:
        for name in sweep.COLUMNS:
            assert r[name] != "", f"{name} is empty in {r}"
            if name not in text_columns:
                value = float(r[name])
                assert math.isfinite(value), f"{name} = {r[name]} in {r['mode']} N={r['harmonic']}"
        f = float(r["excitation_frequency_hz"])
        assert f == pytest.approx(int(r["harmonic"]) * float(r["rotor_speed_rad_s"]) / (2 * math.pi), rel=1e-12)
        assert r["steady_state"] in ("open", "locked", "slipping", "switching")
        assert float(r["run_time_s"]) > 0


@pytest.mark.parametrize("harmonic", HARMONICS)
@pytest.mark.parametrize("capacity", CAPACITIES)
def test_unlocked_matches_the_three_body_transfer_function(tiny_sweep, impedance_model, harmonic, capacity):
    p = device_parameters(impedance_model)
    r = _rows(tiny_sweep)[("unlocked", capacity, harmonic)]
    omega = 2 * math.pi * float(r["excitation_frequency_hz"])
    theory = linear_response(p, omega, "open")
    assert r["steady_state"] == "open" and float(r["engagements"]) == 0
    assert float(r["transmissibility"]) == pytest.approx(abs(theory["motion"]), rel=LINEAR_RTOL)
    assert float(r["force_transmissibility"]) == pytest.approx(abs(theory["link_force"]) / p["device.k1"], rel=LINEAR_RTOL)
    assert float(r["pitch_horn_amplitude_m"]) == pytest.approx(p["excitation.amplitude"], rel=1e-9)
    # Open contact: the swashplate's net force is its link force, m_c omega^2 |X_c|.
    net = p["device.controlled_mass"] * omega**2 * abs(theory["motion"]) * p["excitation.amplitude"]
    assert float(r["swashplate_net_force_amplitude_n"]) == pytest.approx(net, rel=LINEAR_RTOL)
    assert float(r["friction_energy_per_cycle_j"]) == 0.0


@pytest.mark.parametrize("harmonic", HARMONICS)
def test_sticking_locked_matches_the_two_body_transfer_function(tiny_sweep, impedance_model, harmonic):
    p = device_parameters(impedance_model)
    rows = _rows(tiny_sweep)
    omega = 2 * math.pi * float(rows[("locked", 5000.0, harmonic)]["excitation_frequency_hz"])
    theory = linear_response(p, omega, "stuck")
    stick_force = theory["stick_force"] * p["excitation.amplitude"]
    # The capacities bracket the stick force, so the locked device sticks at one and slips at the other.
    assert 200.0 < stick_force < 5000.0, stick_force
    stuck, slipping = rows[("locked", 5000.0, harmonic)], rows[("locked", 200.0, harmonic)]
    assert stuck["steady_state"] == "locked", stuck
    assert float(stuck["stuck_fraction"]) == 1.0
    assert float(stuck["transmissibility"]) == pytest.approx(abs(theory["motion"]), rel=LINEAR_RTOL)
    assert float(stuck["force_transmissibility"]) == pytest.approx(abs(theory["link_force"]) / p["device.k1"], rel=LINEAR_RTOL)
    # Stuck: the link force and the friction force together accelerate the swashplate, m_c omega^2 |X_c|.
    net = p["device.controlled_mass"] * omega**2 * abs(theory["motion"]) * p["excitation.amplitude"]
    assert float(stuck["swashplate_net_force_amplitude_n"]) == pytest.approx(net, rel=LINEAR_RTOL)
    assert slipping["steady_state"] == "slipping", slipping
    assert float(slipping["friction_energy_per_cycle_j"]) > 0


@pytest.mark.parametrize("harmonic", HARMONICS)
def test_switched_transmits_less_than_both_passive_modes(tiny_sweep, harmonic):
    """At 200 N, checked with the FMU first (200 rad/s; |X_c / W|, then |F_s| / (k1 W)):
    N = 3: switched 0.19, 0.94; unlocked 0.50, 1.50; locked (slipping) 0.80, 1.11; locked stuck (5000 N) 1.24;
    N = 5: switched 0.048, 0.99; unlocked 0.137, 1.14; locked (slipping) 0.263, 1.09; locked stuck 2.17.
    The motion is compared with the stuck locked device too; its k1-link force is not (0.24 at N = 3: stuck,
    most of the force reaches the swashplate through k2 and the contact), its net force on the swashplate is."""
    rows = _rows(tiny_sweep)
    switched = rows[("switched", 200.0, harmonic)]
    same_capacity = [rows[("unlocked", 200.0, harmonic)], rows[("locked", 200.0, harmonic)]]
    stuck = rows[("locked", 5000.0, harmonic)]
    assert switched["steady_state"] == "switching", switched
    assert float(switched["engagements"]) > 0
    for other in same_capacity + [stuck]:
        what = f"{other['mode']} at {other['friction_capacity_n']} N"
        assert float(switched["transmissibility"]) < float(other["transmissibility"]), what
        assert float(switched["swashplate_net_force_amplitude_n"]) < float(other["swashplate_net_force_amplitude_n"]), what
    for other in same_capacity:
        what = f"{other['mode']} at {other['friction_capacity_n']} N"
        assert float(switched["force_transmissibility"]) < float(other["force_transmissibility"]), what
    assert float(switched["friction_energy_per_cycle_j"]) > 0, "the switching contact dissipates no energy"
    assert float(switched["dissipated_energy_per_cycle_j"]) >= float(switched["friction_energy_per_cycle_j"])


@pytest.mark.parametrize("harmonic", HARMONICS)
def test_switched_with_ample_capacity_stays_locked(tiny_sweep, harmonic):
    """5000 N is above the stick force: the first engagement sticks, C = 0 while stuck, and the contact never
    releases, so the switched device ends in the locked steady state (no friction work in the window)."""
    rows = _rows(tiny_sweep)
    switched, locked = rows[("switched", 5000.0, harmonic)], rows[("locked", 5000.0, harmonic)]
    assert switched["steady_state"] == "locked", switched
    # Once stuck, what is left of the start transient decays at (c1 + c2) / 2 (m_a + m_c) = 12 /s: after the
    # 2.4 s of settling both runs sit on the same steady state to ~1e-12.
    assert float(switched["transmissibility"]) == pytest.approx(float(locked["transmissibility"]), rel=1e-9)
    assert float(switched["friction_energy_per_cycle_j"]) == 0.0


def test_plots_are_written(tiny_sweep, impedance_fmu):
    out = tiny_sweep["out"]
    p = sweep.fmu_defaults(impedance_fmu)
    for path in sweep.write_plots(tiny_sweep["result"].rows, p, out):
        assert path.is_file() and path.stat().st_size > 10_000, path
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path


@pytest.mark.parametrize("argv,message", [
    (["--harmonics", "0"], "harmonics"),
    (["--harmonics", "2.5"], "whole number"),
    (["--speeds", "fast"], "speeds"),
    (["--speeds", "220:150"], "stop is below start"),
    (["--modes", "unlocked,rigid"], "choose from"),
    (["--capacities", "-5"], ">= 0"),
    (["--periods", "1"], "--periods"),
    (["--workers", "-1"], "--workers"),
    (["--speeds", "30000"], "outside the FMU's range"),
    (["--fmu", "/nonexistent/ImpedanceDevice.fmu"], "is missing"),
])
def test_bad_arguments_are_refused_with_a_message(impedance_fmu, capsys, argv, message):
    args = argv if "--fmu" in argv else ["--fmu", str(impedance_fmu)] + argv
    with pytest.raises(SystemExit) as exit_:
        sweep.parse_args(args)
    assert exit_.value.code == 2
    assert message in capsys.readouterr().err


def test_default_and_quick_grids(impedance_fmu):
    full = sweep.parse_args(["--fmu", str(impedance_fmu)])
    assert full.speeds[0] == 150.0 and full.speeds[-1] == 220.0 and 206.0 in full.speeds
    assert full.harmonics == [2, 3, 4, 5, 6] and full.modes == MODES and len(full.capacities) == 4
    quick = sweep.parse_args(["--fmu", str(impedance_fmu), "--quick"])
    assert len(quick.speeds) * len(quick.harmonics) * len(quick.modes) * len(quick.capacities) <= 24


# --------------------------------------------------------------------------------------------------
# The blade backend: RotorBlade.fmu with the device (or the rigid link) under the blade's N/rev flap load

BLADE_SPEED = 206.0  # rad/s
BLADE_HARMONIC = 4
BLADE_CAPACITY = 2.0  # N, device_hover's: the locked contact slips, the switched one switches
BLADE_AMPLITUDE = 2000.0  # N/m (x/R)^2
BLADE_MODES = ["rigid", "switched"]
# Short runs: the lag transient to 1e-2 of its start (0.51 s at 206 rad/s), 8 excitation periods (2 revolutions).
BLADE_SETTLE_TOLERANCE = 1e-2
BLADE_PERIODS = 8


@pytest.fixture(scope="module")
def blade_fmu():
    path = ROOT / "dist" / "RotorBlade.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build it with `make fmu`", pytrace=False)
    return path


@pytest.fixture(scope="module")
def blade_sweep(blade_fmu, tmp_path_factory):
    source = sweep.FmuSource.from_path(blade_fmu)
    cases = sweep.build_cases([BLADE_SPEED], [BLADE_HARMONIC], BLADE_MODES, [BLADE_CAPACITY], BLADE_AMPLITUDE, source,
                              BLADE_PERIODS, BLADE_SETTLE_TOLERANCE, backend="blade")
    lines: list[str] = []
    with sweep.dask_client(workers=2, threads_per_worker=1, processes=True) as client:
        result = sweep.run_sweep(cases, client, echo=lines.append)
    csv_path = tmp_path_factory.mktemp("blade_sweep") / "transmissibility_sweep_blade.csv"
    sweep.write_csv(result.rows, csv_path, sweep.BLADE_COLUMNS)
    with open(csv_path, newline="") as fh:
        reader = csv.DictReader(fh)
        header, rows = reader.fieldnames, list(reader)
    return {"cases": cases, "result": result, "lines": lines, "header": header,
            "rows": {r["mode"]: r for r in rows}, "n_rows": len(rows), "out": csv_path.parent}


def test_blade_csv_has_a_row_per_case_with_the_documented_columns(blade_sweep):
    result = blade_sweep["result"]
    assert not result.failures, "\n".join(f"{c.label()}: {e}" for c, e in result.failures)
    assert blade_sweep["header"] == sweep.BLADE_COLUMNS
    assert blade_sweep["n_rows"] == len(BLADE_MODES) and set(blade_sweep["rows"]) == set(BLADE_MODES)
    assert len(blade_sweep["lines"]) == len(BLADE_MODES) and all("/2 " in line for line in blade_sweep["lines"])
    for mode, r in blade_sweep["rows"].items():
        assert float(r["rotor_speed_rad_s"]) == BLADE_SPEED and int(r["harmonic"]) == BLADE_HARMONIC
        assert float(r["hh_amplitude_n_per_m"]) == BLADE_AMPLITUDE
        assert r["worker"].startswith("tcp://")
        # Whole revolutions after whole revolutions of settling; at least BLADE_PERIODS excitation periods.
        rev = 2 * math.pi / BLADE_SPEED
        assert int(r["periods"]) == int(r["revolutions"]) * BLADE_HARMONIC >= BLADE_PERIODS
        settle_revs = float(r["settle_time_s"]) / rev
        assert settle_revs == pytest.approx(round(settle_revs), abs=1e-9)
        # The settling is ln(1 / tolerance) / sigma of the lag mode the FMU reports, rounded up to a revolution.
        f, zeta = float(r["lag_mode_frequency_hz"]), float(r["lag_mode_damping_ratio"])
        sigma = zeta * 2 * math.pi * f / math.sqrt(1 - zeta**2)
        wanted = math.log(1 / BLADE_SETTLE_TOLERANCE) / sigma
        assert wanted <= float(r["settle_time_s"]) < wanted + rev + 1e-9
    assert blade_sweep["rows"]["rigid"]["steady_state"] == "rigid"
    assert blade_sweep["rows"]["rigid"]["motion_ratio"] == "nan", "the rigid link has no motion ratio"
    assert float(blade_sweep["rows"]["switched"]["engagements"]) > 0


def test_blade_ratios_are_consistent_with_the_amplitudes(blade_sweep, blade_fmu):
    from fmpy import read_model_description

    horn_arm = float({v.name: v for v in read_model_description(str(blade_fmu)).modelVariables}[
        "hub.pitch_horn_length"].start)
    for mode, r in blade_sweep["rows"].items():
        root_load = float(r["root_torque_amplitude_nm"]) / horn_arm
        assert float(r["root_pitching_load_n"]) == pytest.approx(root_load, rel=1e-12)
        assert float(r["servo_load_ratio"]) == pytest.approx(float(r["servo_load_amplitude_n"]) / root_load, rel=1e-12)
        if mode != "rigid":
            assert float(r["motion_ratio"]) == pytest.approx(
                float(r["swashplate_amplitude_m"]) / float(r["pitch_horn_amplitude_m"]), rel=1e-12)
    # The rigid link carries the root torque to the swashplate through the horn arm, to within the pitch inertia
    # and geometry of the root (seen: 1.004).
    assert float(blade_sweep["rows"]["rigid"]["servo_load_ratio"]) == pytest.approx(1.0, abs=0.02)


def test_blade_rigid_servo_load_is_pitch_link_force_from_a_direct_fmpy_run(blade_sweep, blade_fmu):
    """The same case through fmpy's simulate_fmu, its start values written out here (examples/device_hover.py's
    hover case at the sweep's step), and the N/rev amplitude of pitch_link.force as the discrete Fourier
    coefficient over the row's window."""
    from fmpy import simulate_fmu

    r = blade_sweep["rows"]["rigid"]
    step, n = float(r["solver_step_s"]), int(r["samples_per_period"])
    first = round(float(r["settle_time_s"]) / step)
    count = int(r["periods"]) * n
    start = {"rotor.omega_input": BLADE_SPEED, "modes.rotor_speed": BLADE_SPEED,
             "aero.enabled": True, "control.collective": 0.1,
             "aero.hh_amplitude": BLADE_AMPLITUDE, "aero.hh_harmonic": BLADE_HARMONIC,
             "device.support_stiffness": 2.75e5, "device.support_damping": 20.0, "hub.lag_hinge_stiffness": 50.0,
             "hub.lag_damper": 5.0, "rotor.blade_count": 4, "solver.step": step}
    md = read_model_description_items(blade_fmu)
    for name, item in (("rotor.speed_mode", "input"), ("initial.state", "steady"), ("hub.type", "articulated")):
        start[name] = md[name][item]  # the items' values, by name
    out = simulate_fmu(str(blade_fmu), fmi_type="CoSimulation", start_values=start, output=["pitch_link.force"],
                       output_interval=step, stop_time=(first + count) * step)
    k = np.rint(out["time"] / step).astype(int)
    window = (k >= first) & (k < first + count)
    assert np.count_nonzero(window) == count
    omega = 2 * math.pi * float(r["excitation_frequency_hz"])
    phasor = 2 / count * np.sum(out["pitch_link.force"][window] * np.exp(-1j * omega * k[window] * step))
    assert float(r["servo_load_amplitude_n"]) == pytest.approx(abs(phasor), rel=1e-9)


def read_model_description_items(fmu) -> dict:
    from fmpy import read_model_description

    return {v.name: {it.name: int(it.value) for it in v.declaredType.items}
            for v in read_model_description(str(fmu)).modelVariables if v.type == "Enumeration" and v.declaredType}


def test_blade_plots_are_written(blade_sweep):
    for path in sweep.write_blade_plots(blade_sweep["result"].rows, blade_sweep["out"]):
        assert path.is_file() and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path


@pytest.mark.parametrize("argv,message", [
    (["--backend", "rotor"], "invalid choice"),
    (["--backend", "device", "--modes", "rigid"], "no such mode"),
    (["--backend", "blade", "--harmonics", "65"], "outside the FMU's range"),
    (["--backend", "blade", "--amplitude", "-1"], "--amplitude must be > 0"),
    (["--backend", "blade", "--fmu", "/nonexistent/RotorBlade.fmu"], "is missing"),
])
def test_bad_blade_arguments_are_refused_with_a_message(capsys, argv, message):
    with pytest.raises(SystemExit) as exit_:
        sweep.parse_args(argv)
    assert exit_.value.code == 2
    assert message in capsys.readouterr().err


def test_blade_backend_defaults(blade_fmu):
    args = sweep.parse_args(["--backend", "blade", "--quick"])
    assert args.fmu.name == "RotorBlade.fmu" and args.modes == ["rigid", "unlocked", "locked", "switched"]
    assert args.amplitude == sweep.DEFAULT_BLADE_AMPLITUDE
    assert args.settle_tolerance == sweep.DEFAULT_BLADE_SETTLE_TOLERANCE
    assert sweep.BACKENDS["blade"].runner is sweep.run_case_blade
