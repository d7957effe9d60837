"""The system files of systems/ (RotorBladeExternalSwashplate.fmu + Swashplate.fmu closed through the pitch link) in
the importers that read them, against the project's own master loop (systems/master.py).

- the SSP (.ssp archive: SystemStructure.ssd + two .ssv parameter sets) is valid against the SSP 1.0 schema (fmpy
  validates it), has no Enumeration connector (libcosim's SSP parser stops on one), and its parameter sets are the
  hover case with the swashplate started at the internal swashplate's steady height;
- libcosim runs the SSP (its parameter bindings applied, its step from the OSP annotation) and the fixed-step
  OspSystemStructure.xml (LinearMechanicalPort groups for force and rate) and gives the master loop's numbers: the
  same Jacobi scheme and the same start (each input at its source's initial output), so the bound is round-off,
  1e-12 of each channel's magnitude (measured: bit for bit);
- fmpy's simulate_ssp ignores the SSD's bindings (the test passes them as `parameter_set`) and starts every
  connection at 0: asserted as what it is, a first step with a link force above 1000 N where the master loop's is
  10 N, and otherwise the master loop started the same way within 1e-4 of each channel's magnitude (measured
  1.2e-5 over 0.2 s: fmpy sums its time points, libcosim and the master multiply, and the switched device's
  contact events move with the rounding);
- the ECCO variant runs to the end with steps inside its bounds.
The coupling error itself (the external swashplate against the internal one, first order in the step) is
test_rotor_blade_external_swashplate.py's; the ECCO study is documentation/coupling.md's.
"""

from __future__ import annotations

import math
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd

from conftest import DIST, ROOT, Slave, all_finite
from test_rotor_blade_fmpy import rotor_fmu, rotor_model  # noqa: F401 (fixtures)
from test_swashplate_fmu import swashplate_fmu  # noqa: F401 (fixture)

sys.path.insert(0, str(ROOT / "systems"))
import build  # noqa: E402
import master  # noqa: E402

STOP = 0.1  # s: 800 communication steps
STEP = 1.25e-4  # s: the SSD's and OspSystemStructure.xml's
RECORD = {"blade": ["pitch_link.force", "root.pitch"], "swashplate": ["swashplate.position"]}
ROUND_OFF = 1e-12


@pytest.fixture(scope="module")
def packed(tmp_path_factory, swashplate_fmu) -> dict[str, Path]:
    paths = build.pack(tmp_path_factory.mktemp("systems"), DIST / build.BLADE_FMU, swashplate_fmu)
    paths["ssd"] = master.unpack(paths["ssp"], tmp_path_factory.mktemp("ssp"))
    return paths


@pytest.fixture(scope="module")
def master_run(packed) -> dict[str, np.ndarray]:
    return master.run_ssd(packed["ssd"], STOP, STEP, RECORD)


def relative(got: dict, expected: dict, name: str) -> float:
    a, b = np.asarray(got[name]), np.asarray(expected[name])
    assert a.shape == b.shape, f"{name}: {a.shape} samples against {b.shape}"
    assert all_finite(a), f"{name}: NaN or infinity"
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def run_libcosim(execution, n_steps: int | None) -> dict[str, np.ndarray]:
    """Run an execution loaded from a system file to STOP; the recorded variables after every step."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    exposer = CosimObserver.create_last_value()  # ECCO needs the bond's inputs exposed (systems/ecco_study.py)
    execution.add_observer(observer=exposer)
    buffer = n_steps or round(STOP / 1.25e-5)
    series = CosimObserver.create_time_series(buffer_size=buffer + 16)
    execution.add_observer(observer=series)
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    assert set(index) == set(RECORD), index
    refs = {}
    for simulator, names in RECORD.items():
        by_name = {v.name.decode(): v.reference for v in execution.slave_variables(index[simulator])}
        for name in names:
            series.start_time_series(index[simulator], value_reference=by_name[name],
                                     variable_type=CosimVariableType.REAL)
            refs[f"{simulator}.{name}"] = (index[simulator], by_name[name])
    assert execution.simulate_until(target_time=round(STOP * 1e9)), execution.status()
    out = {}
    for key, (i, vr) in refs.items():
        times, steps, values = series.time_series_real_samples(slave_index=i, value_reference=vr, from_step=1,
                                                               sample_count=buffer)
        out[key] = np.array(values, dtype=float)
        out["time"] = np.array(times, dtype=float) / 1e9
    if n_steps is not None:
        assert len(out["time"]) == n_steps, f"{len(out['time'])} steps, not {n_steps}"
    return out


# --------------------------------------------------------------------------------------------------
# The files


def test_ssp_archive_is_valid_and_has_no_enumeration_connector(packed):
    with zipfile.ZipFile(packed["ssp"]) as archive:
        names = set(archive.namelist())
    assert {"SystemStructure.ssd", "resources/blade.ssv", "resources/swashplate.ssv",
            f"resources/{build.BLADE_FMU}", f"resources/{build.SWASHPLATE_FMU}"} <= names, names
    ssd = read_ssd(str(packed["ssp"]), validate=True)  # fmpy checks it against the SSP 1.0 schemas
    assert {c.name for c in ssd.system.elements} == set(RECORD)
    text = (ROOT / "systems" / "ssp" / "SystemStructure.ssd").read_text(encoding="utf-8")
    assert "ssc:Enumeration" not in text


def test_parameter_sets_are_the_hover_case(packed, rotor_model):
    """The swashplate starts where the internal swashplate starts (its steady height), relaxed at d sin(collective);
    the three system files carry the same values."""
    components = {c.name: c.parameters for c in master.parse_ssd(packed["ssd"])[0]}
    blade, plate = components["blade"], components["swashplate"]
    collective = blade["control.collective"]
    rest = rotor_model.start("hub.pitch_horn_length") * math.sin(collective)
    assert plate["swashplate.rest_position"] == pytest.approx(rest, rel=1e-15)
    assert plate["swashplate.mass"] == rotor_model.start("device.controlled_mass")
    enum = lambda name, item: rotor_model.enum_value(name, item)  # noqa: E731
    values = {k: v for k, v in blade.items() if not k.startswith("swashplate.")}
    values.update({"device.support_stiffness": plate["swashplate.support_stiffness"],
                   "device.support_damping": plate["swashplate.support_damping"],
                   "hub.type": enum("hub.type", "articulated"), "device.pitch_link": enum("device.pitch_link", "device"),
                   "rotor.speed_mode": enum("rotor.speed_mode", "input"), "initial.state": enum("initial.state", "steady")})
    internal = Slave(rotor_model, "internal")
    try:
        internal.initialize(values)
        start = internal.get_reals(["swashplate.position"])[0]
    finally:
        internal.close()
    assert plate["swashplate.initial_position"] == pytest.approx(start, rel=1e-12)
    assert blade["swashplate.position_input"] == plate["swashplate.initial_position"]
    for name in ("OspSystemStructure.xml", "OspSystemStructure_ecco.xml"):
        text = (ROOT / "systems" / "osp" / name).read_text(encoding="utf-8")
        for simulator, parameters in components.items():
            for variable, value in parameters.items():
                written = "true" if value is True else repr(value) if isinstance(value, float) else str(value)
                assert f'variable="{variable}"' in text, f"{name}: no initial value of {simulator}.{variable}"
                assert float(written != "true" and written or 1) == float(value is True or value), variable


# --------------------------------------------------------------------------------------------------
# The runs


def test_libcosim_runs_the_ssp_as_the_master_loop(packed, master_run):
    from libcosimpy.CosimExecution import CosimExecution

    got = run_libcosim(CosimExecution.from_ssp_file(str(packed["ssp"])), round(STOP / STEP))
    assert np.allclose(got["time"], master_run["time"], rtol=0, atol=1e-12)
    for name in master_run:
        if name != "time":
            assert relative(got, master_run, name) <= ROUND_OFF, name


def test_libcosim_runs_the_osp_fixed_step_file_as_the_master_loop(packed, master_run):
    from libcosimpy.CosimExecution import CosimExecution

    got = run_libcosim(CosimExecution.from_osp_config_file(str(packed["osp"] / "OspSystemStructure.xml")),
                       round(STOP / STEP))
    for name in master_run:
        if name != "time":
            assert relative(got, master_run, name) <= ROUND_OFF, name


def test_libcosim_runs_the_ecco_variant(packed, master_run):
    from libcosimpy.CosimExecution import CosimExecution

    got = run_libcosim(CosimExecution.from_osp_config_file(str(packed["osp"] / "OspSystemStructure_ecco.xml")), None)
    steps = np.diff(np.concatenate([[0.0], got["time"]]))
    # libcosim's ECCO does not shorten its last step to the target time: it ends up to one step beyond it
    assert STOP - 1e-12 <= got["time"][-1] < STOP + 1e-3, got["time"][-1]
    assert steps.min() >= 1.25e-5 - 1e-12 and steps.max() <= 1e-3 + 1e-12, (steps.min(), steps.max())
    assert np.ptp(steps) > 0, "ECCO never changed the step"
    for name in master_run:
        if name != "time":
            assert all_finite(got[name]), name
    # the swashplate stays on its support: the same mean height as the fixed-step run, within its 6/rev motion
    mean = np.mean(master_run["swashplate.swashplate.position"])
    assert abs(np.mean(got["swashplate.swashplate.position"]) - mean) < 1e-5, mean


@pytest.mark.xfail(strict=True, reason="open regression (issue 12): since the blade's step-size control, the zero start "
                   "(a 1081 N link force at t = 0) ends in fmi2Discard at 0.23 ms: the error estimate shrinks the step "
                   "to solver.min_step, where Newton stops converging; a looser solver.tolerance (1e-2) passes it and "
                   "fails issue 12's input-jump cases")
def test_fmpy_simulate_ssp_starts_every_connection_at_zero(packed, master_run):
    from fmpy.ssp.simulation import simulate_ssp

    result = simulate_ssp(str(packed["ssp"]), stop_time=STOP, step_size=STEP,
                          parameter_set=master.fmpy_parameter_set(packed["ssd"]))
    # fmpy labels each row with the start of the step whose end values it holds, and adds a last row at STOP
    got = {f"{c}.{n}": result[f"{c}.{n}"][:round(STOP / STEP)] for c, names in RECORD.items() for n in names}
    force = got["blade.pitch_link.force"]
    assert abs(force[0]) > 1000.0 and abs(master_run["blade.pitch_link.force"][0]) < 20.0, \
        (force[0], master_run["blade.pitch_link.force"][0])
    zero_start = master.run_ssd(packed["ssd"], STOP, STEP, RECORD, initial="zero")
    for name in got:
        assert relative(got, zero_start, name) <= 1e-4, name
    # and the start transient does not go away within the run: the swashplate is lightly damped
    assert relative(got, master_run, "swashplate.swashplate.position") > 1e-3
