"""Shared fixtures for the Python tests of the FMUs in dist/.

- `impedance_fmu`: the path of dist/ImpedanceDevice.fmu (the test fails, not skips, when it is missing);
  `dist_fmus`: every FMU in dist/.
- `impedance_model`: its model description wrapped in `ModelInfo` (names -> value references, types,
  start values, min/max, variability), read with fmpy rather than hard-coded.
- `simulate`: fmpy's `simulate_fmu` with start values by name, returning the result and the captured log.
- `slave`: a factory of `Slave`, fmpy's low-level `FMU2Slave` with a capturing logger, for custom call
  sequences (state get/set, serialization, interleaved instances, bad parameters).
- `LogCapture`: the logger callback that keeps every message an instance sends, for assertions.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
from ctypes import byref
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy import calloc, free
from fmpy.model_description import ModelDescription, ScalarVariable

ROOT = Path(__file__).resolve().parents[2]
# The FMUs under test: dist/ of this checkout, or another folder named by ROTORBLADE_DIST.
DIST = Path(os.environ.get("ROTORBLADE_DIST", ROOT / "dist")).resolve()

STATUS_LABELS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
FMI2_OK, FMI2_WARNING, FMI2_DISCARD, FMI2_ERROR, FMI2_FATAL = range(5)


def _require_fmu(name: str) -> Path:
    path = DIST / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(
            f"{path} is missing: build it first with `make fmu` "
            "(cargo build --release --lib && cargo run --release -p fmu-build -- dist)",
            pytrace=False,
        )
    return path


# --------------------------------------------------------------------------------------------------
# Logging


@dataclass
class LogRecord:
    instance: str
    status: int
    category: str
    message: str

    def __str__(self) -> str:
        label = STATUS_LABELS[self.status] if 0 <= self.status < len(STATUS_LABELS) else str(self.status)
        return f"[{self.instance}] [{label}] [{self.category}] {self.message}"


class LogCapture:
    """fmi2CallbackLogger that records the messages (fmpy's native proxy has already formatted them)."""

    def __init__(self, echo: bool = False) -> None:
        self.records: list[LogRecord] = []
        self.echo = echo

    def __call__(self, component, instance_name, status, category, message) -> None:
        record = LogRecord(
            instance=(instance_name or b"").decode("utf-8", "replace"),
            status=int(status),
            category=(category or b"").decode("utf-8", "replace"),
            message=(message or b"").decode("utf-8", "replace"),
        )
        self.records.append(record)
        if self.echo:
            print(record)

    def clear(self) -> None:
        self.records.clear()

    def at_least(self, status: int) -> list[LogRecord]:
        return [r for r in self.records if r.status >= status]

    def text(self, min_status: int = FMI2_OK) -> str:
        return "\n".join(str(r) for r in self.records if r.status >= min_status)

    def __str__(self) -> str:
        return self.text() or "(no log messages)"


class _LogRouter:
    """One logger for every instance of the session, dispatching by componentEnvironment.

    fmpy's native proxy (fmpy.logging.addLoggerProxy, which formats the printf-style message) keeps a
    single static pointer to the last Python logger registered with it: every FMU instance's messages go
    there, and once that logger is garbage-collected the next message from any instance calls freed
    memory. So the session registers one logger that lives as long as the process and routes each
    message to its instance's LogCapture by the componentEnvironment given at fmi2Instantiate (the FMU
    must pass it back unchanged as the logger's first argument).
    """

    def __init__(self) -> None:
        self.captures: dict[int, LogCapture] = {}
        self.unrouted = LogCapture()
        self._next_env = 1
        self._thunk = fmi2CallbackLoggerTYPE(self._dispatch)  # never freed

    def _dispatch(self, env, instance_name, status, category, message) -> None:
        self.captures.get(env or 0, self.unrouted)(env, instance_name, status, category, message)

    def callbacks(self, log: LogCapture) -> fmi2CallbackFunctions:
        from fmpy.logging import addLoggerProxy

        env = self._next_env
        self._next_env += 1
        self.captures[env] = log
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = self._thunk
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        callbacks.componentEnvironment = env
        addLoggerProxy(byref(callbacks))  # callbacks.logger := the proxy; the proxy's target := self._thunk
        return callbacks


LOG_ROUTER = _LogRouter()


def make_callbacks(log: LogCapture) -> fmi2CallbackFunctions:
    """fmi2CallbackFunctions whose logger records into `log` (through fmpy's formatting proxy)."""
    return LOG_ROUTER.callbacks(log)


# --------------------------------------------------------------------------------------------------
# Model description


def _parse(value: str | None, type_: str) -> Any:
    if value is None:
        return None
    if type_ == "Real":
        return float(value)
    if type_ in ("Integer", "Enumeration"):
        return int(value)
    if type_ == "Boolean":
        return value in ("true", "1", True)
    return value


class ModelInfo:
    """The model description of one FMU, indexed by variable name."""

    def __init__(self, path: Path, unzipdir: Path) -> None:
        self.path = path
        self.unzipdir = unzipdir
        self.md: ModelDescription = read_model_description(str(path))
        self.variables: dict[str, ScalarVariable] = {v.name: v for v in self.md.modelVariables}

    @property
    def model_identifier(self) -> str:
        return self.md.coSimulation.modelIdentifier

    def var(self, name: str) -> ScalarVariable:
        try:
            return self.variables[name]
        except KeyError:
            raise AssertionError(f"{self.path.name} declares no variable {name!r}") from None

    def vr(self, name: str) -> int:
        return self.var(name).valueReference

    def type(self, name: str) -> str:
        return self.var(name).type

    def start(self, name: str) -> Any:
        v = self.var(name)
        return _parse(v.start, v.type)

    def min(self, name: str) -> float | None:
        v = self.var(name)
        value = v.min if v.min is not None else (v.declaredType.min if v.declaredType else None)
        return _parse(value, "Real") if value is not None else None

    def max(self, name: str) -> float | None:
        v = self.var(name)
        value = v.max if v.max is not None else (v.declaredType.max if v.declaredType else None)
        return _parse(value, "Real") if value is not None else None

    def enum_value(self, name: str, item: str) -> int:
        """The value of the enumeration item called `item` (e.g. 'locked') of variable `name`."""
        declared = self.var(name).declaredType
        assert declared is not None and declared.items, f"{name} is not an Enumeration with items"
        for it in declared.items:
            if it.name == item:
                return int(it.value)
        raise AssertionError(f"{name}: no enumeration item {item!r} in {[i.name for i in declared.items]}")

    def names(self, causality: str | None = None, variability: str | None = None) -> list[str]:
        return [
            v.name
            for v in self.md.modelVariables
            if (causality is None or v.causality == causality) and (variability is None or v.variability == variability)
        ]

    @property
    def outputs(self) -> list[str]:
        return self.names(causality="output")

    def real_outputs(self) -> list[str]:
        return [n for n in self.outputs if self.type(n) == "Real"]


# --------------------------------------------------------------------------------------------------
# fmpy's low-level API


class Slave:
    """One co-simulation instance through fmpy's FMU2Slave, with a capturing logger and an FMI call trace.

    Values are set and got by variable name; each call goes to the FMU as it stands, so a test can build
    any call sequence. fmpy raises FMICallException (with `.status`) for fmi2Discard, fmi2Error and fmi2Fatal.
    `logging_on` is fmi2Instantiate's loggingOn (debug messages); warnings and errors are logged regardless.
    """

    def __init__(self, model: ModelInfo, instance_name: str = "instance", logging_on: bool = False) -> None:
        self.model = model
        self.log = LogCapture()
        self.calls: list[str] = []
        self.worst_status = FMI2_OK  # the worst status any FMI call of this instance returned
        # False: doStep promises fmi2SetFMUstate is not called for earlier times (fmpy's default).
        self.may_rewind = False
        self._callbacks = make_callbacks(self.log)  # kept alive for the lifetime of the instance
        self.fmu = FMU2Slave(
            guid=model.md.guid,
            unzipDirectory=str(model.unzipdir),
            modelIdentifier=model.model_identifier,
            instanceName=instance_name,
            fmiCallLogger=self._record_call,
        )
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        self._freed = False
        self.time = 0.0

    def _record_call(self, message: str) -> None:
        self.calls.append(message)
        label = message.rsplit(" -> ", 1)[-1].strip().lower()
        statuses = [x.lower() for x in STATUS_LABELS]
        if label in statuses:
            self.worst_status = max(self.worst_status, statuses.index(label))

    # -- values by name
    def set(self, values: Mapping[str, Any]) -> None:
        for name, value in values.items():
            vr = [self.model.vr(name)]
            t = self.model.type(name)
            if t == "Real":
                self.fmu.setReal(vr, [float(value)])
            elif t in ("Integer", "Enumeration"):
                self.fmu.setInteger(vr, [int(value)])
            elif t == "Boolean":
                self.fmu.setBoolean(vr, [bool(value)])
            else:
                self.fmu.setString(vr, [str(value)])

    def get(self, names: Sequence[str]) -> list[Any]:
        out = []
        for name in names:
            vr = [self.model.vr(name)]
            t = self.model.type(name)
            if t == "Real":
                out.append(self.fmu.getReal(vr)[0])
            elif t in ("Integer", "Enumeration"):
                out.append(self.fmu.getInteger(vr)[0])
            elif t == "Boolean":
                out.append(bool(self.fmu.getBoolean(vr)[0]))
            else:
                out.append(self.fmu.getString(vr)[0])
        return out

    def get_reals(self, names: Sequence[str]) -> np.ndarray:
        return np.array(self.fmu.getReal([self.model.vr(n) for n in names]), dtype=float)

    # -- lifecycle
    def initialize(self, start_values: Mapping[str, Any] | None = None, start_time: float = 0.0,
                   stop_time: float | None = None) -> None:
        """setupExperiment, start values, enter and exit initialization mode."""
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        if start_values:
            self.set(start_values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = start_time

    def step(self, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h,
                        noSetFMUStatePriorToCurrentPoint=not self.may_rewind)
        self.time += h

    def step_to(self, t_next: float) -> None:
        """One doStep from the current time to exactly t_next (the step is the difference)."""
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=t_next - self.time,
                        noSetFMUStatePriorToCurrentPoint=not self.may_rewind)
        self.time = t_next

    def run(self, step_sizes: Iterable[float], outputs: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """Step through `step_sizes` from the current time; return times and the Real `outputs` after each step."""
        times, rows = [], []
        for h in step_sizes:
            self.step(h)
            times.append(self.time)
            rows.append(self.get_reals(outputs))
        return np.array(times), np.array(rows)

    def close(self) -> None:
        if self._freed:
            return
        self._freed = True
        if self.worst_status >= FMI2_FATAL:
            return  # after fmi2Fatal no FMI function may be called any more: leave the instance be
        try:
            if self.worst_status < FMI2_ERROR:
                self.fmu.terminate()
        finally:
            self.fmu.freeInstance()

    def describe(self) -> str:
        """The FMI call trace and the log, for assertion messages."""
        return "FMI calls:\n  " + "\n  ".join(self.calls[-40:]) + "\nlog:\n  " + str(self.log).replace("\n", "\n  ")


# --------------------------------------------------------------------------------------------------
# Fixtures


@pytest.fixture(scope="session")
def dist_fmus() -> list[Path]:
    """Every FMU in dist/ (at least ImpedanceDevice.fmu)."""
    _require_fmu("ImpedanceDevice")
    return sorted(DIST.glob("*.fmu"))


@pytest.fixture(scope="session")
def impedance_fmu() -> Path:
    return _require_fmu("ImpedanceDevice")


@pytest.fixture(scope="session")
def impedance_model(impedance_fmu: Path) -> Iterable[ModelInfo]:
    unzipdir = Path(tempfile.mkdtemp(prefix="ImpedanceDevice_"))
    extract(str(impedance_fmu), str(unzipdir))
    yield ModelInfo(impedance_fmu, unzipdir)
    shutil.rmtree(unzipdir, ignore_errors=True)


@dataclass
class SimulationRun:
    result: np.ndarray  # fmpy's structured array: 'time' and one field per recorded variable
    log: LogCapture = field(default_factory=LogCapture)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.result[name]


@pytest.fixture
def simulate(slave) -> Callable[..., SimulationRun]:
    """simulate(model, start_values=..., stop_time=..., output_interval=..., output=..., input=...).

    fmpy's simulate_fmu on an instance of our own (so its log is captured like any other instance's);
    the instance is freed with the test's other instances.
    """

    def _simulate(model: ModelInfo, start_values: Mapping[str, Any] | None = None, *, stop_time: float,
                  output_interval: float, output: Sequence[str] | None = None, **kwargs) -> SimulationRun:
        s = slave(f"simulate_fmu_{len(slave.made)}", model=model)
        result = simulate_fmu(
            str(model.unzipdir),
            model_description=model.md,
            fmu_instance=s.fmu,
            terminate=False,  # Slave.close terminates and frees it
            start_values=dict(start_values or {}),
            stop_time=stop_time,
            output_interval=output_interval,
            output=list(output) if output is not None else None,
            **kwargs,
        )
        return SimulationRun(result, s.log)

    return _simulate


@pytest.fixture
def slave(impedance_model: ModelInfo) -> Iterable[Callable[..., Slave]]:
    """slave(instance_name='a', model=impedance_model) -> Slave; every instance is freed after the test."""
    made: list[Slave] = []

    def _make(instance_name: str = "instance", model: ModelInfo | None = None, **kwargs) -> Slave:
        s = Slave(model or impedance_model, instance_name, **kwargs)
        made.append(s)
        return s

    _make.made = made
    yield _make
    for s in reversed(made):
        s.close()


def all_finite(values: np.ndarray) -> bool:
    return bool(np.all(np.isfinite(np.asarray(values, dtype=float))))


def numbers_in(text: str) -> list[float]:
    """Every decimal number written in `text` (for checking that a message states a range)."""
    import re

    found = []
    for token in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?inf(?:inity)?", text, re.IGNORECASE):
        try:
            found.append(float(token))
        except ValueError:
            pass
    return [x for x in found if not math.isnan(x)]
