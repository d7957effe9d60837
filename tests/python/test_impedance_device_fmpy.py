"""dist/ImpedanceDevice.fmu through fmpy: validation, physics of the linear limits, FMU state, instances,
refused parameters, communication-step independence, variable steps and the input-driven mode.

Parameter values are read from the model description (defaults) or set explicitly here; nothing is
hard-coded from the Rust sources. Tolerances are stated where they are used, with the reason.
"""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import FMI2_ERROR, ModelInfo, all_finite, numbers_in

# The contract of FMU.md (names users' scripts rely on).
PARAMETERS = [
    "device.mode",
    "device.actuating_mass",
    "device.controlled_mass",
    "device.k1",
    "device.k2",
    "device.c1",
    "device.c2",
    "device.friction_capacity",
    "excitation.mode",
    "excitation.amplitude",
    "excitation.frequency",
    "solver.step",
]
INPUTS = ["base.displacement", "base.velocity"]
OUTPUTS = [
    "actuator.position",
    "actuator.velocity",
    "swashplate.position",
    "swashplate.velocity",
    "device.friction_force",
    "device.engaged",
    "device.switch_indicator",
    "device.force_on_blade",
    "device.dissipated_energy",
]
MOTION = ["actuator.position", "actuator.velocity", "swashplate.position", "swashplate.velocity"]
REAL_OUTPUTS = [n for n in OUTPUTS if n != "device.engaged"]
MODES = ["unlocked", "locked", "switched"]


# --------------------------------------------------------------------------------------------------
# Analytical linear limits (MODEL.md section 5, seed Eq. 14 with the dampers beside the springs)


def transmissibility(mode: str, p: dict, omega: float) -> float:
    """|X_c / W_bl| of the swashplate for a harmonic pitch-horn motion w_bl at circular frequency omega.

    unlocked: the controlled mass alone on k1, c1 (the actuating mass hangs on k2, c2 and exerts nothing);
    locked:   both masses move together (stick) on k1 + k2, c1 + c2.
    """
    if mode == "unlocked":
        m, k, c = p["device.controlled_mass"], p["device.k1"], p["device.c1"]
    elif mode == "locked":
        m = p["device.actuating_mass"] + p["device.controlled_mass"]
        k = p["device.k1"] + p["device.k2"]
        c = p["device.c1"] + p["device.c2"]
    else:
        raise ValueError(mode)
    return abs((k + 1j * omega * c) / (k - m * omega**2 + 1j * omega * c))


def natural_frequency(mode: str, p: dict) -> float:
    """Undamped natural frequency (rad/s) of the linear limit."""
    if mode == "unlocked":
        return math.sqrt(p["device.k1"] / p["device.controlled_mass"])
    return math.sqrt((p["device.k1"] + p["device.k2"]) / (p["device.actuating_mass"] + p["device.controlled_mass"]))


def stick_force_amplitude(p: dict, omega: float, amplitude: float) -> float:
    """Friction force amplitude needed to keep the two masses stuck in the locked limit (actuating mass' balance)."""
    m = p["device.actuating_mass"] + p["device.controlled_mass"]
    k = p["device.k1"] + p["device.k2"]
    c = p["device.c1"] + p["device.c2"]
    x = amplitude * (k + 1j * omega * c) / (k - m * omega**2 + 1j * omega * c)
    f = -(p["device.actuating_mass"] * -(omega**2) * x + (p["device.k2"] + 1j * omega * p["device.c2"]) * (x - amplitude))
    return abs(f)


def harmonic_amplitude(t: np.ndarray, y: np.ndarray, omega: float) -> float:
    """Amplitude of the omega component of y(t), by least squares on [sin, cos, 1]."""
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return float(math.hypot(coef[0], coef[1]))


def defaults(model: ModelInfo) -> dict:
    return {name: model.start(name) for name in PARAMETERS}


def harmonic_start_values(model: ModelInfo, mode: str, **overrides) -> dict:
    values = {
        "device.mode": model.enum_value("device.mode", mode),
        "excitation.mode": model.enum_value("excitation.mode", "harmonic"),
    }
    values.update(overrides)
    return values


def scale_of(y: np.ndarray) -> float:
    return max(float(np.max(np.abs(y))), 1e-300)


# --------------------------------------------------------------------------------------------------
# The archive and its description


def test_validate_fmu_reports_no_problem(impedance_fmu):
    problems = validate_fmu(str(impedance_fmu))
    assert problems == [], "fmpy.validation.validate_fmu:\n" + "\n".join(problems)


def test_every_fmu_in_dist_validates_and_runs(dist_fmus):
    """FMU.md: validate_fmu reports nothing and simulate_fmu runs each FMU (50 default steps here)."""
    for path in dist_fmus:
        problems = validate_fmu(str(path))
        assert problems == [], f"{path.name}:\n" + "\n".join(problems)
        md = read_model_description(str(path))
        step = float(md.defaultExperiment.stepSize)
        result = simulate_fmu(str(path), stop_time=50 * step, output_interval=step)
        assert len(result) == 51, path.name
        for name in result.dtype.names:
            assert all_finite(result[name]), f"{path.name}: {name} is not finite"


def test_interface_contract(impedance_model: ModelInfo):
    md = impedance_model.md
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.modelExchange is None
    assert md.coSimulation.modelIdentifier == "ImpedanceDevice"
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate
    for name in PARAMETERS:
        assert impedance_model.var(name).causality == "parameter", name
    for name in INPUTS:
        v = impedance_model.var(name)
        assert (v.causality, v.type) == ("input", "Real"), name
    for name in OUTPUTS:
        assert impedance_model.var(name).causality == "output", name
    assert impedance_model.type("device.engaged") == "Boolean"
    for name in ("device.mode", "excitation.mode"):
        assert impedance_model.type(name) == "Enumeration", name
    assert [impedance_model.enum_value("device.mode", m) for m in MODES] == [1, 2, 3]
    assert [impedance_model.enum_value("excitation.mode", m) for m in ("input", "harmonic")] == [1, 2]
    for name in PARAMETERS + INPUTS + REAL_OUTPUTS:
        if impedance_model.type(name) == "Real":
            v = impedance_model.var(name)
            unit = v.unit or (v.declaredType.unit if v.declaredType else None)
            assert unit, f"{name} has no unit"


# --------------------------------------------------------------------------------------------------
# Each mode under the built-in harmonic excitation

ZETA = 0.05  # damping ratio set through c1, c2 for the transmissibility runs: low, and settles in a few seconds
RATIOS = [0.5, 2.0]  # excitation frequency / natural frequency: well away from resonance on either side
TRANSMISSIBILITY_RTOL = 1e-3  # omega dt <= 0.05: period error ~2e-4; start transient left: 1e-4


@pytest.mark.parametrize("ratio", RATIOS)
@pytest.mark.parametrize("mode", ["unlocked", "locked"])
def test_linear_limit_matches_analytical_transmissibility(impedance_model, simulate, mode, ratio):
    p = defaults(impedance_model)
    # Dampers for damping ratio ZETA in this mode's limit, split in proportion to the springs (k1 : k2).
    if mode == "unlocked":
        c_total = 2 * ZETA * math.sqrt(p["device.k1"] * p["device.controlled_mass"])
        p["device.c1"], p["device.c2"] = c_total, c_total * p["device.k2"] / p["device.k1"]
    else:
        k = p["device.k1"] + p["device.k2"]
        c_total = 2 * ZETA * math.sqrt(k * (p["device.actuating_mass"] + p["device.controlled_mass"]))
        p["device.c1"], p["device.c2"] = c_total * p["device.k1"] / k, c_total * p["device.k2"] / k
    wn = natural_frequency(mode, p)
    omega = ratio * wn
    amplitude = p["excitation.amplitude"] if p["excitation.amplitude"] > 0 else 1e-3
    # Internal step: omega * dt <= 0.05 keeps the integrator's period error (~(omega dt)^2 / 12) far below the tolerance.
    dt = min(p["solver.step"], 0.05 / max(omega, wn))
    capacity = max(p["device.friction_capacity"], 10 * stick_force_amplitude(p, omega, amplitude))
    cap_max = impedance_model.max("device.friction_capacity")
    assert cap_max is None or capacity <= cap_max, "friction capacity for a sure stick exceeds the declared max"

    settle = 9.2 / (ZETA * wn)  # exp(-zeta wn t) = 1e-4: the start transient is gone
    period = 2 * math.pi / omega
    window = 20 * period
    stop = settle + window
    start_values = harmonic_start_values(
        impedance_model, mode,
        **{
            "device.c1": p["device.c1"], "device.c2": p["device.c2"],
            "device.friction_capacity": capacity,
            "excitation.amplitude": amplitude, "excitation.frequency": omega / (2 * math.pi),
            "solver.step": dt,
        },
    )
    run = simulate(impedance_model, start_values, stop_time=stop, output_interval=dt, output=OUTPUTS)
    r = run.result
    for name in REAL_OUTPUTS:
        assert all_finite(r[name]), f"{name} is not finite in mode {mode}\n{run.log}"
    engaged = r["device.engaged"].astype(bool)
    if mode == "unlocked":
        assert not engaged.any(), "unlocked mode engaged the friction contact"
        assert np.all(r["device.friction_force"] == 0.0), "unlocked mode has a friction force"
    else:
        assert engaged.all(), "locked mode disengaged"
        slip = np.max(np.abs(r["actuator.velocity"] - r["swashplate.velocity"]))
        assert slip <= 1e-3 * scale_of(r["swashplate.velocity"]), f"locked mode slipped (max |va - vc| = {slip})"

    fit = r["time"] >= stop - window - 1e-12
    measured = harmonic_amplitude(r["time"][fit], r["swashplate.position"][fit], omega) / amplitude
    expected = transmissibility(mode, p, omega)
    assert measured == pytest.approx(expected, rel=TRANSMISSIBILITY_RTOL), (
        f"{mode}, f/fn = {ratio}: |Xc/W| = {measured:.5f}, analytical {expected:.5f}"
    )


@pytest.mark.parametrize("mode", MODES)
def test_each_mode_runs_with_finite_outputs_and_monotone_dissipation(impedance_model, simulate, mode):
    p = defaults(impedance_model)
    # Near the unlocked resonance, where the switched device has work to do.
    f = natural_frequency("unlocked", p) / (2 * math.pi)
    start_values = harmonic_start_values(impedance_model, mode, **{"excitation.frequency": f})
    run = simulate(impedance_model, start_values, stop_time=2.0, output_interval=p["solver.step"], output=OUTPUTS)
    r = run.result
    for name in REAL_OUTPUTS:
        assert all_finite(r[name]), f"{name} is not finite in mode {mode}\n{run.log}"
    assert scale_of(r["swashplate.position"]) > 0, "the swashplate did not move"
    energy = r["device.dissipated_energy"]
    assert energy[0] >= 0.0
    # Dissipated energy only grows; 1e-12 of its final value allows for round-off in its accumulation.
    assert np.all(np.diff(energy) >= -1e-12 * max(abs(energy[-1]), 1e-300)), "dissipated energy decreased"
    if "pitch_horn.displacement" in impedance_model.variables:
        # The built-in harmonic is excitation.amplitude * sin(2 pi excitation.frequency t) (its Enumeration item says so).
        a = impedance_model.start("excitation.amplitude")
        seen = simulate(impedance_model, start_values, stop_time=0.1, output_interval=p["solver.step"],
                        output=["pitch_horn.displacement"]).result
        expected = a * np.sin(2 * math.pi * f * seen["time"])
        assert np.max(np.abs(seen["pitch_horn.displacement"] - expected)) <= 1e-9 * a
    if mode == "switched":
        assert energy[-1] > 0.0, "the switched device dissipated no energy"
        assert r["device.engaged"].astype(bool).any(), "the switched device never engaged"


# --------------------------------------------------------------------------------------------------
# FMU state: get/set and serialize/deserialize


def _switched(model: ModelInfo) -> dict:
    p = defaults(model)
    return harmonic_start_values(model, "switched", **{"excitation.frequency": natural_frequency("unlocked", p) / (2 * math.pi)})


def _trajectory(s, n: int, h: float) -> np.ndarray:
    rows = []
    for _ in range(n):
        s.step(h)
        rows.append(np.concatenate([s.get_reals(REAL_OUTPUTS), [float(s.get(["device.engaged"])[0])]]))
    return np.array(rows)


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def test_state_save_continue_restore_continue_is_bit_for_bit(impedance_model, slave):
    h = impedance_model.start("solver.step")
    start_values = _switched(impedance_model)
    s = slave("saver")
    s.may_rewind = True
    s.initialize(start_values)
    _trajectory(s, 400, h)
    t_saved = s.time
    state = s.fmu.getFMUstate()
    first = _trajectory(s, 600, h)

    s.fmu.setFMUstate(state)
    s.time = t_saved
    again = _trajectory(s, 600, h)
    assert _same_bits(first, again), "fmi2SetFMUstate did not reproduce the run bit for bit\n" + s.describe()

    blob = s.fmu.serializeFMUstate(state)
    assert blob == s.fmu.serializeFMUstate(state), "serializing the same state twice gave different bytes"
    restored = s.fmu.deSerializeFMUstate(blob)
    s.fmu.setFMUstate(restored)
    s.time = t_saved
    from_bytes = _trajectory(s, 600, h)
    assert _same_bits(first, from_bytes), "deserialized state did not reproduce the run bit for bit\n" + s.describe()
    s.fmu.freeFMUstate(restored)
    s.fmu.freeFMUstate(state)

    # The bytes carry the whole state: a fresh instance that loads them continues the same way.
    other = slave("loader")
    other.may_rewind = True
    other.initialize(start_values)
    loaded = other.fmu.deSerializeFMUstate(blob)
    other.fmu.setFMUstate(loaded)
    other.time = t_saved
    elsewhere = _trajectory(other, 600, h)
    assert _same_bits(first, elsewhere), "a fresh instance did not continue the serialized state\n" + other.describe()
    other.fmu.freeFMUstate(loaded)


@pytest.mark.parametrize("damage", ["truncated", "corrupted", "empty"])
def test_damaged_serialized_state_is_refused(impedance_model, slave, damage):
    h = impedance_model.start("solver.step")
    s = slave("damaged")
    s.initialize(_switched(impedance_model))
    _trajectory(s, 50, h)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    s.fmu.freeFMUstate(state)
    if damage == "truncated":
        bad = blob[: len(blob) // 2]
    elif damage == "corrupted":
        middle = len(blob) // 2
        bad = blob[:middle] + bytes([blob[middle] ^ 0x5A]) + blob[middle + 1:]
    else:
        bad = b"\0" * 8
    s.log.clear()
    with pytest.raises(FMICallException) as refused:
        s.fmu.deSerializeFMUstate(bad)
    assert refused.value.status == FMI2_ERROR, s.describe()
    assert s.log.at_least(FMI2_ERROR), "the refusal was not logged\n" + s.describe()


def test_reset_returns_to_instantiated_state(impedance_model, slave):
    h = impedance_model.start("solver.step")
    start_values = _switched(impedance_model)
    s = slave("reset")
    s.initialize(start_values)
    first = _trajectory(s, 300, h)
    s.fmu.reset()
    s.initialize(start_values)
    second = _trajectory(s, 300, h)
    assert _same_bits(first, second), "a run after fmi2Reset differs from the first run\n" + s.describe()


# --------------------------------------------------------------------------------------------------
# Several instances in one process


def _two_setups(model: ModelInfo) -> tuple[dict, dict]:
    p = defaults(model)
    fn = natural_frequency("unlocked", p) / (2 * math.pi)
    a = harmonic_start_values(model, "switched", **{"excitation.frequency": fn})
    b = harmonic_start_values(model, "locked", **{
        "excitation.frequency": 0.7 * fn,
        "device.controlled_mass": 1.5 * p["device.controlled_mass"],
        "device.k1": 0.8 * p["device.k1"],
    })
    return a, b


def test_two_instances_interleaved_match_their_solo_runs(impedance_model, slave):
    h = impedance_model.start("solver.step")
    n = 800
    setup_a, setup_b = _two_setups(impedance_model)
    solo = {}
    for name, setup in (("a", setup_a), ("b", setup_b)):
        s = slave(f"solo_{name}")
        s.initialize(setup)
        solo[name] = _trajectory(s, n, h)
        s.close()
    assert not _same_bits(solo["a"], solo["b"]), "the two setups should give different runs"

    a, b = slave("a"), slave("b")
    a.initialize(setup_a)
    b.initialize(setup_b)
    rows_a, rows_b = [], []
    for _ in range(n):
        rows_a.append(_trajectory(a, 1, h)[0])
        rows_b.append(_trajectory(b, 1, h)[0])
    assert _same_bits(np.array(rows_a), solo["a"]), "instance a was disturbed by instance b\n" + a.describe()
    assert _same_bits(np.array(rows_b), solo["b"]), "instance b was disturbed by instance a\n" + b.describe()


def test_instances_on_their_own_threads(impedance_model, slave):
    h = impedance_model.start("solver.step")
    n = 800
    setups = _two_setups(impedance_model)
    solo = []
    for i, setup in enumerate(setups):
        s = slave(f"solo{i}")
        s.initialize(setup)
        solo.append(_trajectory(s, n, h))
        s.close()
    instances = [slave(f"thread{i}") for i in range(len(setups))]
    for s, setup in zip(instances, setups):
        s.initialize(setup)
    results: list = [None] * len(instances)
    errors: list = []

    def work(i):
        try:
            results[i] = _trajectory(instances[i], n, h)
        except Exception as e:  # reported below, in the main thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(instances))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for i in range(len(instances)):
        assert _same_bits(results[i], solo[i]), f"thread {i} differs from its solo run\n" + instances[i].describe()


def test_debug_logging_follows_fmi2SetDebugLogging(impedance_model, slave):
    """Debug messages (status OK) only in the categories switched on; the FMU passes back our instance name."""
    h = impedance_model.start("solver.step")
    categories = [c.name if hasattr(c, "name") else c for c in impedance_model.md.logCategories]
    assert "logEvents" in categories, categories
    s = slave("logging")
    s.initialize(_switched(impedance_model))
    _trajectory(s, 200, h)
    assert not [r for r in s.log.records if r.status == 0], "debug messages with loggingOn = false\n" + s.describe()
    s.fmu.setDebugLogging(True, ["logEvents"])
    _trajectory(s, 400, h)
    events = [r for r in s.log.records if r.status == 0]
    assert events, "no logEvents message from the switched device in 0.4 s\n" + s.describe()
    assert {r.category for r in events} == {"logEvents"}, {r.category for r in events}
    assert {r.instance for r in s.log.records} == {"logging"}
    s.fmu.setDebugLogging(False, [])
    s.log.clear()
    _trajectory(s, 200, h)
    assert not [r for r in s.log.records if r.status == 0], "debug messages after logging was switched off"


# --------------------------------------------------------------------------------------------------
# Refused parameters


def _bound_stated(model: ModelInfo, name: str, text: str) -> bool:
    bounds = [b for b in (model.min(name), model.max(name)) if b is not None]
    said = numbers_in(text)
    return any(math.isclose(b, x, rel_tol=1e-9, abs_tol=1e-300) for b in bounds for x in said)


BAD_VALUES = [
    ("device.actuating_mass", -1.0),
    ("device.controlled_mass", -0.5),
    ("device.k1", float("nan")),
    ("device.friction_capacity", float("nan")),
    ("solver.step", 0.0),
    ("solver.step", -1e-3),
]


@pytest.mark.parametrize("name,value", BAD_VALUES, ids=[f"{n}={v}" for n, v in BAD_VALUES])
def test_bad_parameter_is_refused_with_a_message(impedance_model, slave, name, value):
    """fmi2Error at fmi2SetReal (or, as FMI 2.0 also allows, when initialization ends), logged with the
    variable's name and its allowed range (the declared min or max appears in the message)."""
    assert impedance_model.min(name) is not None or impedance_model.max(name) is not None, (
        f"{name} declares no min/max, so no allowed range to state"
    )
    s = slave("bad")
    s.fmu.setupExperiment(startTime=0.0)
    refused = None
    try:
        s.set({name: value})
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
    except FMICallException as e:
        refused = e
    assert refused is not None, f"{name} = {value} was accepted\n" + s.describe()
    assert refused.status == FMI2_ERROR, f"{refused} (expected fmi2Error)\n" + s.describe()
    errors = "\n".join(r.message for r in s.log.at_least(FMI2_ERROR))
    assert name in errors, f"no error message names {name} (refused by {refused.function})\n" + s.describe()
    lines = [line for line in errors.splitlines() if name in line]
    assert any(_bound_stated(impedance_model, name, line) for line in lines), (
        f"the message does not state the allowed range [{impedance_model.min(name)}, {impedance_model.max(name)}]\n"
        + s.describe()
    )


def test_fixed_parameter_set_after_initialization_is_refused(impedance_model, slave):
    fixed = impedance_model.names(causality="parameter", variability="fixed")
    assert fixed, "the FMU declares no fixed parameter"
    for name in fixed:
        s = slave(f"fixed_{name}")
        s.initialize()
        s.log.clear()
        with pytest.raises(FMICallException) as refused:
            s.set({name: impedance_model.start(name)})  # a valid value: only the variability forbids it
        assert refused.value.status == FMI2_ERROR, s.describe()
        errors = "\n".join(r.message for r in s.log.at_least(FMI2_ERROR))
        assert name in errors, f"no error message names {name}\n" + s.describe()
        s.close()


def test_tunable_parameters_may_be_set_after_initialization(impedance_model, slave):
    tunable = impedance_model.names(causality="parameter", variability="tunable")
    s = slave("tunable")
    s.initialize()
    for name in tunable:
        s.set({name: impedance_model.start(name)})
    s.step(impedance_model.start("solver.step"))


# --------------------------------------------------------------------------------------------------
# Communication steps

# Communication steps that are whole multiples of solver.step leave the internal grid unchanged, so the
# results differ by round-off only (seen: 1e-12). Steps that are not change the internal grid (a step of
# 2.5 dt is taken as substeps that end on the communication point). The device is integrated exactly in each
# contact state and its events are located inside the step, so what the grid changes is the quadrature of
# the pitch-horn forcing over a substep, O((omega dt)^4): seen 3e-7 at dt = 1 ms and 3e-11 at 0.1 ms, at half
# the unlocked resonance. At FINE_STEP, 1e-6 of each channel's magnitude leaves room for the events of the
# switched device; a scheme of second order only (error (omega dt)^2 ~ 1e-3) would fail it.
ALIGNED_RTOL = 1e-9
UNALIGNED_RTOL = 1e-6
FINE_STEP = 1e-4


def _fine(model: ModelInfo, mode: str) -> dict:
    """A run resolved finely in time: excitation at half the unlocked resonance, solver.step = FINE_STEP."""
    p = defaults(model)
    return harmonic_start_values(model, mode, **{
        "excitation.frequency": 0.5 * natural_frequency("unlocked", p) / (2 * math.pi),
        "solver.step": FINE_STEP,
    })


def _compare(reference, other, rtol: float, what: str) -> None:
    t_ref = reference["time"]
    for name in MOTION + ["device.force_on_blade"]:
        common = np.isin(np.round(t_ref / 1e-9), np.round(other["time"] / 1e-9))
        y_ref = reference[name][common]
        y = other[name][np.isin(np.round(other["time"] / 1e-9), np.round(t_ref / 1e-9))]
        assert len(y) == len(y_ref) > 5, f"{what}: too few common time points"
        err = float(np.max(np.abs(y - y_ref)))
        assert err <= rtol * scale_of(reference[name]), (
            f"{what}: {name} differs by {err:.3e}, {err / scale_of(reference[name]):.2e} of its magnitude (rtol {rtol})"
        )


@pytest.mark.parametrize("mode", MODES)
def test_results_do_not_depend_on_the_communication_step(impedance_model, simulate, mode):
    dt, stop = FINE_STEP, 0.5
    start_values = _fine(impedance_model, mode)
    reference = simulate(impedance_model, start_values, stop_time=stop, output_interval=dt, output=OUTPUTS).result
    coarse = simulate(impedance_model, start_values, stop_time=stop, output_interval=10 * dt, output=OUTPUTS).result
    _compare(reference, coarse, ALIGNED_RTOL, f"{mode}: step {10 * dt} vs {dt}")
    odd = simulate(impedance_model, start_values, stop_time=stop, output_interval=2.5 * dt, output=OUTPUTS).result
    _compare(reference, odd, UNALIGNED_RTOL, f"{mode}: step {2.5 * dt} vs {dt}")


def test_variable_communication_step_sizes(impedance_model, slave, simulate):
    dt, stop = FINE_STEP, 0.5
    start_values = _fine(impedance_model, "switched")
    reference = simulate(impedance_model, start_values, stop_time=stop, output_interval=dt, output=OUTPUTS).result

    # Communication points: every 10 dt (compared with the reference) and 0-4 random points between them,
    # so steps range from ~1e-6 dt to 10 dt; every 20th window is skipped over by one step of 50 dt.
    rng = np.random.default_rng(20240601)
    windows = round(stop / (10 * dt))
    points, checkpoints, i = [], [], 0
    while i < windows:
        if i % 20 == 7 and i + 5 <= windows:
            i += 5
            points.append(i * 10 * dt)
        else:
            cuts = np.sort(rng.uniform(0.0, 10.0, size=rng.integers(0, 5)))
            if len(cuts) and rng.random() < 0.3:
                cuts = np.append(cuts, cuts[-1] + 1e-6)  # a near-zero step
            points.extend((i * 10 + c) * dt for c in cuts if c < 10.0)
            i += 1
            points.append(i * 10 * dt)
        checkpoints.append(points[-1])
    s = slave("variable")
    s.initialize(start_values)
    names = MOTION + ["device.force_on_blade"]
    rows = []
    wanted = set(checkpoints)
    for point in points:
        s.step_to(point)
        if point in wanted:
            rows.append(s.get_reals(names))
    rows = np.array(rows)
    other = {"time": np.array(checkpoints)}
    for k, name in enumerate(names):
        assert all_finite(rows[:, k]), name
        other[name] = rows[:, k]
    _compare(reference, other, UNALIGNED_RTOL, "variable steps vs fixed step")


# --------------------------------------------------------------------------------------------------
# The pitch-horn motion through the inputs


def test_input_mode_matches_the_built_in_harmonic(impedance_model, simulate):
    """The same sine fed through base.displacement/base.velocity at every communication point gives the
    built-in harmonic's response, up to the first-order hold of the inputs over a step.

    Over a step of length h the FMU moves the pitch horn as w_k + v_k (t - t_k), velocity v_k. For
    w = A sin(omega t) that lags the true motion by about A (omega h)^2 / 6 in displacement and A omega^2 h / 2
    in velocity, on average over a step, at the excitation frequency; through the swashplate's transmissibility
    |T| (springs k1, damper c1) that is |T| A [(omega h)^2 / 6 + (c1 / k1) omega^2 h / 2]. The rest of the hold
    error is at the sampling frequency 1/h, far above the resonances, and filtered out. The test allows three
    times the estimate (seen: 1.3 times); a zero-order hold, off by A omega h / 2, would exceed it fourfold.
    """
    p = defaults(impedance_model)
    h = p["solver.step"]
    wn = natural_frequency("unlocked", p)
    omega = 0.5 * wn
    amplitude = p["excitation.amplitude"] if p["excitation.amplitude"] > 0 else 1e-3
    stop = 1.0
    common = {"excitation.amplitude": amplitude, "excitation.frequency": omega / (2 * math.pi)}
    harmonic = simulate(impedance_model, harmonic_start_values(impedance_model, "unlocked", **common),
                        stop_time=stop, output_interval=h, output=OUTPUTS).result

    t = np.arange(0, round(stop / h) + 1) * h
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("base.displacement", np.float64), ("base.velocity", np.float64)])
    signal["time"] = t
    signal["base.displacement"] = amplitude * np.sin(omega * t)
    signal["base.velocity"] = amplitude * omega * np.cos(omega * t)
    input_mode = dict(common)
    input_mode["device.mode"] = impedance_model.enum_value("device.mode", "unlocked")
    input_mode["excitation.mode"] = impedance_model.enum_value("excitation.mode", "input")
    driven = simulate(impedance_model, input_mode, stop_time=stop, output_interval=h, output=OUTPUTS, input=signal).result
    assert all_finite(driven["swashplate.position"])

    estimate = transmissibility("unlocked", p, omega) * amplitude * (
        (omega * h) ** 2 / 6 + p["device.c1"] / p["device.k1"] * omega**2 * h / 2)
    err = float(np.max(np.abs(driven["swashplate.position"] - harmonic["swashplate.position"])))
    assert err <= 3 * estimate, (
        f"input-driven swashplate differs from the harmonic one by {err:.3e} m, more than 3 x the "
        f"first-order-hold estimate {estimate:.3e} m (omega h = {omega * h:.3f})"
    )
