"""An unchanged input is a no-op, bit for bit (issue 12 item 4): many masters set every input before every step
(fmpy with an input table, libcosim, OMSimulator), most of them to the value it already has. For every FMU in
dist/, a run that reads every input and sets it back in initialization mode and before every step gives exactly
the outputs of the run that never sets one."""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import DIST

STEPS = 40
STEP = 1e-3


def _fmus():
    return sorted(DIST.glob("*.fmu"))


def _run(path, set_back: bool) -> np.ndarray:
    md = read_model_description(str(path))
    unzipped = extract(str(path))
    inputs = {"Real": [], "Integer": [], "Boolean": []}
    outputs = []
    for v in md.modelVariables:
        kind = "Integer" if v.type == "Enumeration" else v.type
        if v.causality == "input" and kind in inputs:
            inputs[kind].append(v.valueReference)
        if v.causality == "output" and v.type == "Real":
            outputs.append(v.valueReference)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="noop")
    getters = {"Real": s.getReal, "Integer": s.getInteger, "Boolean": s.getBoolean}
    setters = {"Real": s.setReal, "Integer": s.setInteger, "Boolean": s.setBoolean}

    def set_every_input_back():
        for kind, vrs in inputs.items():
            if vrs:
                setters[kind](vrs, getters[kind](vrs))

    rows = []
    try:
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        if set_back:
            set_every_input_back()
        s.exitInitializationMode()
        for k in range(STEPS):
            if set_back:
                set_every_input_back()
            s.doStep(k * STEP, STEP)
            rows.append(s.getReal(outputs))
        s.terminate()
    finally:
        s.freeInstance()
    assert sum(len(v) for v in inputs.values()) > 0 or md.modelName == "ImpedanceDevice"
    return np.array(rows)


@pytest.mark.parametrize("path", _fmus(), ids=lambda p: p.stem)
def test_setting_every_input_to_its_own_value_changes_nothing(path):
    untouched = _run(path, set_back=False)
    set_back = _run(path, set_back=True)
    assert np.isfinite(untouched).all()
    assert np.array_equal(untouched, set_back), (
        f"{path.stem}: max difference {np.max(np.abs(untouched - set_back)):.3e}")
