"""What the libcosim tests of both FMUs share: libcosim's time points and reading its time series."""

from __future__ import annotations

import numpy as np
from libcosimpy.CosimEnums import CosimVariableType

from conftest import ModelInfo


def libcosim_step_times(step_ns: int, n_steps: int) -> list[float]:
    """The communication points (s) libcosim passes: it keeps time in integer nanoseconds."""
    return [(k * step_ns) / 1e9 for k in range(n_steps + 1)]


def record(observer, index: int, model: ModelInfo, names) -> None:
    """Start a Real time series of each variable in `names` on a time-series observer."""
    for name in names:
        assert observer.start_time_series(index, value_reference=model.vr(name), variable_type=CosimVariableType.REAL)


def recorded(observer, index: int, model: ModelInfo, names, n_steps: int) -> dict[str, np.ndarray]:
    """The samples after steps 1..n_steps of each variable, and their times (s) under 'time'."""
    out: dict[str, np.ndarray] = {}
    for name in names:
        # from_step=1 and an exact count: libcosimpy trims the sample list by counting step-number-0 entries.
        times, steps, values = observer.time_series_real_samples(
            slave_index=index, value_reference=model.vr(name), from_step=1, sample_count=n_steps
        )
        assert list(steps) == list(range(1, n_steps + 1)), f"{name}: libcosim sampled steps {steps[:3]}..{steps[-3:]}"
        out[name] = np.array(values, dtype=float)
        out["time"] = np.array(times, dtype=np.int64) / 1e9
    return out


def set_initial_values(execution, index: int, model: ModelInfo, values: dict) -> None:
    """Set each Real, Integer or Boolean of `values` (by name) as an initial value of a slave; libcosim cannot
    set Enumerations (it drops them), so asking for one fails."""
    for name, value in values.items():
        vr, kind = model.vr(name), model.type(name)
        if kind == "Real":
            ok = execution.real_initial_value(slave_index=index, variable_reference=vr, value=float(value))
        elif kind == "Integer":
            ok = execution.integer_initial_value(slave_index=index, variable_reference=vr, value=int(value))
        elif kind == "Boolean":
            ok = execution.boolean_initial_value(slave_index=index, variable_reference=vr, value=bool(value))
        else:
            raise AssertionError(f"libcosim cannot set {name} ({kind})")
        assert ok, f"libcosim refused the initial value {name} = {value}"
