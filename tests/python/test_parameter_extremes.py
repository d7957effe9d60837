"""Extremes over every Real and Integer parameter of every FMU (issue 12, item 5): a value
outside the declared range is refused at fmi2SetReal/fmi2SetInteger with fmi2Error and a
message naming the variable and its range; a value inside runs a few steps with finite outputs
or ends in an error naming a variable; no case aborts the process or hangs.

The cases (parameter_sweep.py, seeded) run in two worker processes; each case has a timeout,
and a worker that dies (an abort) or overruns (a hang) is replaced from the next case on.
"""

from __future__ import annotations

import json
import os
import select
import subprocess
import sys
import time
from pathlib import Path

from conftest import DIST, _require_fmu
from parameter_sweep import cases

WORKER = Path(__file__).resolve().parent / "parameter_sweep.py"
WORKERS = 2
CASE_TIMEOUT = 30.0  # s: the largest mesh initializes in about 3 s


def _run_chunk(chunk: list) -> list[tuple[tuple, str, str]]:
    """Runs `chunk` in a worker; returns (case, verdict, detail) for every case."""
    results = []
    pending = list(chunk)
    while pending:
        worker = subprocess.Popen(
            [sys.executable, str(WORKER), str(DIST)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
        )
        for case in pending:
            worker.stdin.write(json.dumps(case) + "\n")
        worker.stdin.close()
        while pending:
            case = pending[0]
            line = _read_line(worker, CASE_TIMEOUT + 30.0)  # "start" (the model may be loading)
            if line is None:
                results.append((case, "abort" if worker.poll() is not None else "hang", "before start"))
                pending.pop(0)
                break
            line = _read_line(worker, CASE_TIMEOUT)
            if line is None:
                dead = worker.poll() is not None
                results.append((case, "abort" if dead else "hang", f"exit {worker.returncode}"))
                pending.pop(0)
                break
            verdict, detail = json.loads(line)
            results.append((case, verdict, detail))
            pending.pop(0)
        if worker.poll() is None:
            worker.kill()
        worker.wait()
    return results


def _read_line(worker: subprocess.Popen, timeout: float) -> str | None:
    ready, _, _ = select.select([worker.stdout], [], [], timeout)
    if not ready:
        return None
    line = worker.stdout.readline()
    return line or None


def test_extremes_of_every_parameter_are_refused_or_run():
    _require_fmu("RotorBlade")
    _require_fmu("ImpedanceDevice")
    all_cases = cases(DIST)
    assert len(all_cases) > 500, len(all_cases)
    chunks = [all_cases[k::WORKERS] for k in range(WORKERS)]
    started = time.time()
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(WORKERS) as pool:
        results = [r for part in pool.map(_run_chunk, chunks) for r in part]
    assert len(results) == len(all_cases)
    failures = [r for r in results if r[1] != "ok"]
    summary = {}
    for _, verdict, _ in results:
        summary[verdict] = summary.get(verdict, 0) + 1
    report = "\n".join(f"{c[0]} {c[1]} = {c[2]}: {v}: {d[:300]}" for c, v, d in failures[:40])
    print(f"{len(results)} cases in {time.time() - started:.0f} s: {summary}")
    assert not failures, f"{len(failures)} of {len(results)} cases failed ({summary}):\n{report}"
