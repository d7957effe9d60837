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


def test_no_circle_of_files(report):
    assert report["circles"] == []


def test_no_file_over_600_lines(report):
    assert report["oversized"] == []
