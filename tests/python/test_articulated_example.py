"""examples/articulated_case.py on a short case: the first second of the seed's start-up on the articulated hub.

Checked: the script's main returns 0 and writes its CSV, with the columns it promises (the aerodynamic outputs
exactly when the aerodynamics is on), one row per
output interval, every value finite, and its three figures. And one number that says the hub is articulated:
the start-up's Euler moment turns the blade back round its lag hinge (hinge.lag < 0) against the lag spring.
"""

from __future__ import annotations

import csv
import sys

import numpy as np
import pytest

from conftest import ROOT, _require_fmu

sys.path.insert(0, str(ROOT / "examples"))
import articulated_case  # noqa: E402

STOP_TIME = 1.0  # s
FIGURES = ["articulated_hinge_angles.png", "articulated_tip_trajectory.png", "articulated_hub_loads.png"]


@pytest.mark.parametrize("aero", [True, False], ids=["hover", "no-aero"])
def test_articulated_example_writes_its_csv_and_figures(tmp_path, aero):
    fmu = _require_fmu("RotorBlade")
    argv = ["--fmu", str(fmu), "--stop-time", str(STOP_TIME), "--output-dir", str(tmp_path)]
    assert articulated_case.main(argv + ([] if aero else ["--no-aero"])) == 0

    expected = (["time"] + articulated_case.SERIES + (articulated_case.AERO_SERIES if aero else [])
                + articulated_case.PITCH_LINK_SERIES)
    with (tmp_path / "articulated_case.csv").open(newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == expected
    data = np.array(rows[1:], dtype=float)
    assert data.shape == (round(STOP_TIME / 1e-3) + 1, len(expected))  # t = 0 and every 1 ms step
    assert np.all(np.isfinite(data)), [n for n, col in zip(expected, data.T) if not np.all(np.isfinite(col))]
    column = dict(zip(expected, data.T))
    assert column["time"][-1] == pytest.approx(STOP_TIME)
    # The quasi-static lag angle at the start is -7.2 deg (articulated_case.quasi_static_lag_angle).
    assert np.min(column["hinge.lag"]) < -0.05, "the blade should lag back round its hinge in the start-up"

    for name in FIGURES:
        path = tmp_path / name
        assert path.is_file() and path.stat().st_size > 10_000, f"{name} missing or empty"
