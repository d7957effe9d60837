"""The crate's structure (issue 11): the generic FMI layer names nothing of this crate outside src/fmi/, no circle
of files, no source file over 600 non-test lines. tests/structure/check.py reads it from the source and prints the
report (`python tests/structure/check.py`)."""

import importlib.util
from pathlib import Path

import pytest

_spec = importlib.util.spec_from_file_location(
    "structure_check", Path(__file__).resolve().parents[1] / "structure" / "check.py")
check = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(check)


@pytest.fixture(scope="module")
def report():
    return check.report()


def test_the_fmi_layer_names_no_model_and_no_physics(report):
    assert report["fmi_imports_outside"] == []


def test_the_checker_sees_a_path_written_out_and_a_circle():
    """The checker itself: `crate::models::all()` written in code is an edge, and a <-> b is a circle."""
    assert check.INLINE.findall("let m = crate::models::all();") == ["crate::models::all"]
    edges = {("a",): {("b",)}, ("b",): {("a",)}, ("c",): {("a",)}}
    assert check.circles(edges) == [[("a",), ("b",)]]


def _in_physics(module: str) -> bool:
    return module.split("::")[0] in ("blade", "numerics")


def test_no_circle_of_files_in_the_blade_and_the_numerics(report):
    assert [c for c in report["circles"] if any(_in_physics(m) for m in c)] == []


@pytest.mark.xfail(strict=True, reason="known debt (issue 11): rotor_blade table <-> table_io")
def test_no_circle_of_files(report):
    assert report["circles"] == []


def test_no_file_over_600_lines_in_the_blade_and_the_numerics(report):
    assert [(n, f) for n, f in report["oversized"] if f.startswith(("src/blade/", "src/numerics/"))] == []


@pytest.mark.xfail(strict=True, reason="known debt (issue 11): src/fmi/abi.rs (971 lines), "
                   "src/models/rotor_blade/table.rs (609)")
def test_no_file_over_600_lines(report):
    assert report["oversized"] == []
