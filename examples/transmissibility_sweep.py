#!/usr/bin/env python3
"""Transmissibility sweep of the impedance control device on Dask: rotor speed x harmonic x mode x friction capacity.

Every case of the grid (rotor speed Omega, excitation harmonic N, device mode, friction capacity) is one
simulation of the backend's FMU (dist/ImpedanceDevice.fmu or dist/RotorBlade.fmu), run as one task on a Dask
cluster: a LocalCluster on this machine by default (`--workers`), or an existing cluster given by its scheduler address (`--scheduler tcp://host:8786`),
so the same sweep runs on one machine or many without changes. The FMU file is read once by the client and
shipped to every worker by a worker plugin, which extracts it once per worker (not once per case) into the
worker's local directory: the workers need fmpy and numpy, not a shared file system. A line is printed for
every finished case.

Backends (`--backend`), one case runner each, sharing the grid, the cluster, the progress lines, the CSV
writer and the plots (a `Backend` record in BACKENDS says what differs):
- `device` (default), `run_case_device`: the stand-alone ImpedanceDevice.fmu driven by its built-in harmonic
  excitation (`excitation.mode = harmonic`): the pitch-horn point moves as A sin(2 pi f t) with
  f = N Omega / (2 pi), the N-th rotor harmonic (A: --amplitude, m). Method below.
- `blade`, `run_case_blade`: RotorBlade.fmu in examples/device_hover.py's hover case (its start_values:
  articulated hub, rotor.speed_mode = input, initial.state = steady, aero on, collective 0.1 rad, lag spring
  50 N m/rad and damper 5 N m s/rad, a 2.75e5 N/m, 20 N s/m support under the swashplate) at the case's rotor
  speed (rotor.omega_input = modes.rotor_speed = Omega), with the device in place of the pitch link in the
  case's mode and friction capacity, or with the rigid link (mode `rigid`, the baseline). The blade excites
  it: the N/rev flap load aero.hh_amplitude (x/R)^2 cos(N psi), aero.hh_harmonic = N (--amplitude, N/m,
  default 2000). Method under "Blade backend" below; CSV transmissibility_sweep_blade.csv.

Method (what each number in the CSV means):
- Settling, from the damping. The FMU starts both masses where the pitch horn is and moving with it (springs
  relaxed), so each linear sub-system of the device (the swashplate on k1, c1; the actuating mass on k2, c2;
  both stuck together on k1 + k2, c1 + c2) starts off its steady motion by about the pitch-horn velocity
  A omega: a free vibration of amplitude about A (1 + omega / omega_n) that decays as exp(-sigma t),
  sigma = c / (2 m) = zeta omega_n. The fit window starts when the slowest of them is below settle_tolerance
  x A (default 1e-5): after max over the sub-systems of ln((1 + omega / omega_n) / settle_tolerance) / sigma,
  rounded up to a whole number of excitation periods. With the FMU's defaults the unlocked swashplate decides
  (sigma = 5 /s, damping ratio 1.44%, omega_n / 2 pi = 55.1 Hz): 2.4 s at 48 Hz, 2.6 s at 210 Hz. Friction
  only adds dissipation. Near the unlocked resonance the switched device can stay aperiodic (see
  documentation/impedance_device.md); `steady_state_drift` shows it.
- Window. `periods` (default 20) whole excitation periods, sampled uniformly with n samples a period,
  n = max(64, period / device.min_dwell): the FMU's anti-chattering rule keeps every engaged and every open
  interval at least min_dwell long, so no engagement falls between two samples and the engagement count is
  exact (with min_dwell = 0, n is 4096 and the count a lower bound). solver.step is set to the sample step (omega_excitation * step <= 2 pi / 64), so the FMU's cubic
  Hermite interpolation of the pitch-horn motion over a step is off by less than (omega step)^4 / 384 = 2.4e-7.
- Harmonic fit. Least squares on [cos(omega t), sin(omega t), 1] over the window, omega = 2 pi f, for the
  pitch-horn motion w_bl (output pitch_horn.displacement), the swashplate x_c (swashplate.position), the force
  in the k1/c1 link that the swashplate receives, F_s = k1 (x_c - w_bl) + c1 (x_c' - w_bl') (computed here from
  the FMU's positions and velocities and its k1, c1: the FMU's device.force_on_blade is the whole device's force
  on the pitch horn, k2 and c2 included, reported as blade_force_amplitude_n), and the swashplate's net force
  F_f - F_s = m_c x_c'' (swashplate_net_force_amplitude_n): while the contact is engaged the swashplate also
  receives the friction force from the actuating mass, so when stuck most of the force reaches it through
  k2 and the contact rather than through the k1 link.
  Over whole periods of uniform samples the fit is the discrete Fourier coefficient at omega.
- Transmissibility: motion |X_c| / |W_bl|; force |F_s| / (k1 |W_bl|), the swashplate's link force over the
  static force of k1 stretched by the pitch-horn amplitude. For the unlocked device F_s = -m_c x_c'', so the
  force ratio is (omega / omega_n)^2 |X_c / W_bl| and tends to 1 far above the resonance (the swashplate
  stands still and k1 carries the whole pitch-horn motion). Phase: arg(X_c / W_bl) in degrees.
- Residual of the fit: the RMS of what the fit leaves (all other harmonics and any aperiodic part) over the
  RMS of the fitted fundamental: 0 for a harmonic response; for the linear modes here the start transient
  left, about settle_tolerance A / |X_c| (under 2e-4 over the default grid).
- steady_state_drift: |A_2 - A_1| / A of the swashplate fundamental fitted over the first and over the last
  half of the window (periods // 2 each): ~0 when the response has settled to a periodic state.
- steady_state: `open` (never engaged in the window), `locked` (engaged and stuck throughout: two-body
  motion), `slipping` (engaged throughout, slipping part of the time), `switching` (engages and releases).
  The switched device's steady state can depend on its start; this sweep always starts from rest.
- engagements: number of engagements in the window (engagements_per_cycle = that / periods).
- friction_energy_per_cycle_j and dissipated_energy_per_cycle_j (friction plus the viscous dampers): the FMU's
  device.friction_dissipated_energy and device.dissipated_energy over the window, divided by periods.
- unlocked_linear_* and locked_linear_*: the analytical transfer functions of the linear limits
  (`linear_transfer`), for reference in every row.

Blade backend (what each number in transmissibility_sweep_blade.csv means):
- Settling, from the lag. The blade starts in its static equilibrium (initial.state = steady) and the N/rev load
  switches on at t = 0; what rings longest is the least damped mode, and of the blade's own modes that is the
  lag. The runner reads the FMU's mode table at the case's speed during initialization (mode[k].frequency in
  Hz, mode[k].damping_ratio, mode[k].kind = lag), takes sigma = zeta omega_n of the least damped lag mode and
  settles for ln(1 / settle_tolerance) / sigma (default tolerance 1e-3), rounded up to whole revolutions. With
  the 5 N m s/rad lag damper the lag mode is 10.1 Hz at zeta = 0.14 (sigma = 9.0 /s; without the damper
  zeta = 0.005 and sigma = 0.34 /s), so the settling is 0.76-0.79 s at 206 rad/s, longer than device_hover's
  0.5 s (its 1%). Not covered by this rule, and reported by steady_state_drift instead: the switched contact's
  own slow settling (its N/rev servo load approaches its final value at about 3.5 /s from rest at 206 rad/s,
  4/rev, 2 N: 2% off after 0.5 s, 0.6% after 0.75 s, 0.05% after 1.5 s), and with the device the FMU's mode
  table has a near-undamped mode at 1/rev (zeta = 0.0024) that the runs do not show ringing; it is left out.
- Window: whole revolutions, at least `periods` excitation periods (ceil(periods / N) revolutions), sampled at
  the device rule's n samples a period (so solver.step <= period / 64 and <= device.min_dwell: about 0.1 ms
  at 4/rev, finer than device_hover's 0.25 ms, which moves the rigid link's 4/rev load by 2.6%). Every
  communication step is one sample step, the settling's too, the same call sequence as any fixed-step master.
- servo_load_amplitude_n: the N/rev amplitude of what the servos carry, device_hover.servo_load: the rigid
  link's pitch_link.force, or the support spring and damper's k_s (x_c - x_rest) + c_s x_c' under the device
  (not pitch_link.force, whose meaning in device mode may change). root_torque_amplitude_nm: of root.torque,
  the blade's torque about its elastic axis at the root, the same output in every mode; root_pitching_load_n
  = that / d (hub.pitch_horn_length), the force at the horn tip that would hold it. servo_load_ratio = servo
  load / root pitching load: 1.004 for the rigid link (the rest: the root's pitch inertia and geometry).
- swashplate_amplitude_m, pitch_horn_amplitude_m (swashplate.position, pitch_horn.displacement) and
  motion_ratio = their ratio |X_c / W_bl|; the rigid link holds the horn tip still (both ~0), so its
  motion_ratio is nan. steady_state_drift: of the servo load, over halves of whole revolutions (the loads
  carry every rotor harmonic). steady_state as for the device, `rigid` for the rigid link; friction_energy_per_rev_j and dissipated_energy_per_rev_j per
  revolution. lag_mode_frequency_hz, lag_mode_damping_ratio: the mode the settling came from.

Writes under results/ (or --out):
  transmissibility_sweep.csv              one row per case (tidy)
  transmissibility_maps.png               |X_c / W_bl| over rotor speed and N, one map per mode and capacity
  force_transmissibility_maps.png         |F_s| / (k1 |W_bl|), likewise
  transmissibility_vs_frequency.png       every case against its excitation frequency, with the linear theory
  friction_capacity_curves.png            transmissibility and friction energy against the friction capacity
and with --backend blade:
  transmissibility_sweep_blade.csv        one row per case (tidy)
  blade_servo_load_ratio_maps.png         servo load / root pitching load over rotor speed and N, per mode and capacity
  blade_motion_ratio_maps.png             |X_c / W_bl|, likewise (the device's modes)
  blade_friction_capacity_curves.png      the servo-load ratio and friction energy per rev against the capacity

Run (dask.distributed installed; the FMU built with `make fmu`):
  .venv/bin/python examples/transmissibility_sweep.py                 # default grid, LocalCluster
  .venv/bin/python examples/transmissibility_sweep.py --quick         # a tiny grid, seconds
  .venv/bin/python examples/transmissibility_sweep.py --workers 8 --speeds 150:220:2.5 --harmonics 1:8
  .venv/bin/python examples/transmissibility_sweep.py --scheduler tcp://host:8786   # an existing cluster
  .venv/bin/python examples/transmissibility_sweep.py --backend blade --quick --workers 2   # the blade, 8 cases
On a remote cluster the workers get fmu_case.py and device_hover.py (which the blade backend imports) by
Client.upload_file; they need fmpy and numpy.
"""

from __future__ import annotations

import argparse
import atexit
import csv
import hashlib
import math
import os
import shutil
import sys
import tempfile
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from itertools import product
from pathlib import Path
from typing import Callable, Iterable, Iterator, Sequence

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

import device_hover
from fmu_case import Model, set_start_values

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FMU = ROOT / "dist" / "ImpedanceDevice.fmu"
DEFAULT_BLADE_FMU = ROOT / "dist" / "RotorBlade.fmu"
MODES = ("unlocked", "locked", "switched")  # the device's
BLADE_MODES = ("rigid",) + MODES  # the blade's: its rigid pitch link as the baseline, then the device in its place
COLORS = {"rigid": "black", "unlocked": "tab:blue", "locked": "tab:orange", "switched": "tab:green"}
NOMINAL_ROTOR_SPEED = 206.0  # rad/s, the seed rotor's
# The modules a remote cluster's workers import besides this one (Client.upload_file, in this order).
HELPER_MODULES = (Path(__file__).with_name("fmu_case.py"), Path(__file__).with_name("device_hover.py"))

# The default grid: the seed rotor's speed range around 206 rad/s, its 2-6/rev band, every mode, and friction
# capacities around the FMU's default of 200 N.
DEFAULT_SPEEDS = "150:220:5,206"
DEFAULT_HARMONICS = "2:6"
DEFAULT_CAPACITIES = "50,100,200,400"
QUICK = {"speeds": "180,206", "harmonics": "2,4", "capacities": "100,400"}
# The blade's: capacities around device_hover's 2.5 N (its horn tip moves some 10-20 µm; from about 6 N the
# switched contact sticks at its first engagement and stays locked), an N/rev flap load of device_hover's
# 2000 N/m (x/R)^2.
BLADE_GRID = {"speeds": "170:220:10,206", "harmonics": "2:6", "capacities": "1,2.5,6"}
BLADE_QUICK = {"speeds": "206", "harmonics": "4,6", "capacities": "2.5"}
DEFAULT_BLADE_AMPLITUDE = 2000.0  # N/m at the tip, aero.hh_amplitude
DEFAULT_BLADE_SETTLE_TOLERANCE = 1e-3  # the lag mode's start transient left, relative to its start

DEFAULT_PERIODS = 20
DEFAULT_SETTLE_TOLERANCE = 1e-5  # start transient left in the window, relative to the pitch-horn amplitude
MAX_SETTLE_TIME = 10.0  # s: the cap when a damper is zero and the transient would never decay
MIN_SAMPLES_PER_PERIOD = 64
MAX_SAMPLES_PER_PERIOD = 4096
STUCK_RELATIVE_SLIP = 1e-6  # |x_a' - x_c'| below this fraction of the swashplate's peak velocity: stuck

DEVICE_PARAMETERS = (
    "device.actuating_mass",
    "device.controlled_mass",
    "device.k1",
    "device.k2",
    "device.c1",
    "device.c2",
    "device.friction_capacity",
    "device.min_dwell",
    "excitation.amplitude",
    "solver.step",
)
# Outputs sampled in the window, in this order (device.engaged, a Boolean, separately).
DEVICE_OUTPUTS = (
    "pitch_horn.displacement",
    "pitch_horn.velocity",
    "swashplate.position",
    "swashplate.velocity",
    "actuator.velocity",
    "device.friction_force",
    "device.force_on_blade",
    "device.dissipated_energy",
    "device.friction_dissipated_energy",
)

# Outputs of RotorBlade.fmu sampled in the window (looked up by name: value references change between builds).
BLADE_OUTPUTS = (
    "pitch_link.force",
    "root.torque",
    "pitch_horn.displacement",
    "pitch_horn.velocity",
    "swashplate.position",
    "swashplate.velocity",
    "actuator.velocity",
    "device.friction_force",
    "device.force_on_blade",
    "device.dissipated_energy",
    "device.friction_dissipated_energy",
    "device.engaged",
)
BLADE_PARAMETERS = ("device.pitch_link", "device.mode", "device.friction_capacity", "device.min_dwell",
                    "device.support_stiffness", "device.support_damping", "hub.pitch_horn_length", "rotor.speed_mode",
                    "rotor.omega_input", "modes.rotor_speed", "aero.hh_amplitude", "aero.hh_harmonic",
                    "mode[1].frequency", "mode[1].damping_ratio", "mode[1].kind", "solver.step")

# The CSV's columns, in order: the case, then what was measured, then how. The case's amplitude column is the
# backend's (a pitch-horn amplitude in m, or the blade's flap load in N/m).
CASE_COLUMNS = [
    "rotor_speed_rad_s",
    "harmonic",
    "excitation_frequency_hz",
    "mode",
    "friction_capacity_n",
]
RUN_COLUMNS = ["settle_time_s", "periods", "samples_per_period", "solver_step_s", "run_time_s", "worker"]
RESULT_COLUMNS = [
    "pitch_horn_amplitude_m",
    "swashplate_amplitude_m",
    "transmissibility",
    "phase_deg",
    "swashplate_force_amplitude_n",
    "force_transmissibility",
    "swashplate_net_force_amplitude_n",
    "blade_force_amplitude_n",
    "motion_fit_residual",
    "force_fit_residual",
    "swashplate_peak_ratio",
    "steady_state_drift",
    "steady_state",
    "engagements",
    "engagements_per_cycle",
    "engaged_fraction",
    "stuck_fraction",
    "friction_energy_per_cycle_j",
    "dissipated_energy_per_cycle_j",
    "unlocked_linear_transmissibility",
    "locked_linear_transmissibility",
    "unlocked_linear_force_transmissibility",
    "locked_linear_force_transmissibility",
]
COLUMNS = CASE_COLUMNS + ["excitation_amplitude_m"] + RESULT_COLUMNS + RUN_COLUMNS
BLADE_RESULT_COLUMNS = [
    "servo_load_amplitude_n",
    "root_torque_amplitude_nm",
    "root_pitching_load_n",
    "servo_load_ratio",
    "swashplate_amplitude_m",
    "pitch_horn_amplitude_m",
    "motion_ratio",
    "servo_load_fit_residual",
    "steady_state_drift",
    "steady_state",
    "engagements",
    "engagements_per_cycle",
    "engaged_fraction",
    "stuck_fraction",
    "friction_energy_per_rev_j",
    "dissipated_energy_per_rev_j",
    "lag_mode_frequency_hz",
    "lag_mode_damping_ratio",
    "revolutions",
]
BLADE_COLUMNS = CASE_COLUMNS + ["hh_amplitude_n_per_m"] + BLADE_RESULT_COLUMNS + RUN_COLUMNS


# --------------------------------------------------------------------------------------------------
# The cases


@dataclass(frozen=True)
class FmuSource:
    """Where a case's FMU comes from: its path on the client and the SHA-256 of its bytes (its identity on
    the workers, which get the bytes from FmuPlugin rather than from the path).

    Outside a Dask worker the FMU is extracted from `path` once per FmuSource object and kept in it (`_local`,
    never pickled): no module-level state, which cloudpickle would copy into every task of a script's run."""

    path: str
    sha256: str
    _local: dict = field(default_factory=dict, compare=False, repr=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, compare=False, repr=False)

    def __getstate__(self) -> dict:
        return {"path": self.path, "sha256": self.sha256}

    def __setstate__(self, state: dict) -> None:
        for name, value in state.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_local", {})
        object.__setattr__(self, "_lock", threading.Lock())

    @classmethod
    def from_path(cls, path: str | os.PathLike) -> "FmuSource":
        path = Path(path).resolve()
        return cls(str(path), hashlib.sha256(path.read_bytes()).hexdigest())

    @property
    def plugin_name(self) -> str:
        return f"rotorblade-fmu-{self.sha256[:16]}"


@dataclass(frozen=True)
class Case:
    """One point of the sweep. Lengths in m, forces in N, speeds in rad/s."""

    rotor_speed_rad_s: float
    harmonic: int
    mode: str
    friction_capacity_n: float
    excitation_amplitude: float  # the backend's: pitch-horn amplitude (m) or the blade's flap load (N/m)
    fmu: FmuSource
    periods: int = DEFAULT_PERIODS
    settle_tolerance: float = DEFAULT_SETTLE_TOLERANCE
    backend: str = "device"

    @property
    def excitation_frequency_hz(self) -> float:
        return self.harmonic * self.rotor_speed_rad_s / (2 * math.pi)

    def describe(self) -> dict:
        return {
            "rotor_speed_rad_s": self.rotor_speed_rad_s,
            "harmonic": self.harmonic,
            "excitation_frequency_hz": self.excitation_frequency_hz,
            "mode": self.mode,
            "friction_capacity_n": self.friction_capacity_n,
            BACKENDS[self.backend].amplitude_column: self.excitation_amplitude,
        }

    def label(self) -> str:
        return (f"{self.mode:8s} Omega={self.rotor_speed_rad_s:6.1f} rad/s N={self.harmonic:d} "
                f"f={self.excitation_frequency_hz:7.2f} Hz Fmax={self.friction_capacity_n:g} N")


def build_cases(speeds: Sequence[float], harmonics: Sequence[int], modes: Sequence[str],
                capacities: Sequence[float], amplitude: float, fmu: FmuSource, periods: int = DEFAULT_PERIODS,
                settle_tolerance: float = DEFAULT_SETTLE_TOLERANCE, backend: str = "device") -> list[Case]:
    """The full grid, mode-major. The unlocked device never engages and the rigid link has no contact, so their
    capacity does not matter; their cases are still run at every capacity so that each (mode, capacity) slice of
    the table is complete."""
    return [
        Case(float(s), int(n), m, float(c), float(amplitude), fmu, periods, settle_tolerance, backend)
        for m, c, s, n in product(modes, capacities, speeds, harmonics)
    ]


# --------------------------------------------------------------------------------------------------
# Linear limits, settling, harmonic fit (pure functions; the test derives its own transfer functions)


def linear_transfer(mode: str, p: dict, omega: float) -> tuple[complex, complex]:
    """(X_c / W_bl, F_s / W_bl) of the linear limits, for a harmonic pitch-horn motion at omega (rad/s).

    unlocked (documentation/theory/device.md §7 with F_f = 0): the swashplate alone on k1, c1:
        X_c / W = (k1 + i omega c1) / (k1 - m_c omega^2 + i omega c1)
    locked (stuck, x_a = x_c): both masses on both springs and dampers:
        X_c / W = (K + i omega C) / (K - (m_a + m_c) omega^2 + i omega C),  K = k1 + k2,  C = c1 + c2
    and in both the swashplate's link force F_s = (k1 + i omega c1) (X_c - W).
    """
    k1, c1 = p["device.k1"], p["device.c1"]
    if mode == "unlocked":
        m, k, c = p["device.controlled_mass"], k1, c1
    elif mode == "locked":
        m = p["device.actuating_mass"] + p["device.controlled_mass"]
        k, c = k1 + p["device.k2"], c1 + p["device.c2"]
    else:
        raise ValueError(f"no linear limit for mode {mode!r}")
    motion = (k + 1j * omega * c) / (k - m * omega**2 + 1j * omega * c)
    return motion, (k1 + 1j * omega * c1) * (motion - 1.0)


def linear_subsystems(p: dict) -> list[tuple[str, float, float]]:
    """(name, decay rate sigma = c / (2 m) in 1/s, natural frequency sqrt(k / m) in rad/s) of each linear
    sub-system of the device: what a start transient rings at and how fast it dies."""
    m_a, m_c = p["device.actuating_mass"], p["device.controlled_mass"]
    k1, k2, c1, c2 = p["device.k1"], p["device.k2"], p["device.c1"], p["device.c2"]
    return [
        ("swashplate on k1, c1 (open)", c1 / (2 * m_c), math.sqrt(k1 / m_c)),
        ("actuating mass on k2, c2 (open)", c2 / (2 * m_a), math.sqrt(k2 / m_a)),
        ("both masses stuck", (c1 + c2) / (2 * (m_a + m_c)), math.sqrt((k1 + k2) / (m_a + m_c))),
    ]


def settle_time(p: dict, omega: float, tolerance: float) -> float:
    """When every linear start transient, of amplitude about A (1 + omega / omega_n) at the start, has decayed
    below tolerance x A (s; at most MAX_SETTLE_TIME, which an undamped sub-system gets)."""
    worst = 0.0
    for _, sigma, omega_n in linear_subsystems(p):
        if sigma <= 0:
            return MAX_SETTLE_TIME
        worst = max(worst, math.log((1 + omega / omega_n) / tolerance) / sigma)
    return min(worst, MAX_SETTLE_TIME)


@dataclass
class HarmonicFit:
    """y(t) ~ mean + Re(phasor e^{i omega t}) by least squares; residual = RMS(rest) / RMS(fundamental)."""

    mean: float
    phasor: complex
    residual: float

    @property
    def amplitude(self) -> float:
        return abs(self.phasor)


def harmonic_fit(t: np.ndarray, y: np.ndarray, omega: float) -> HarmonicFit:
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    (a, b, mean), *_ = np.linalg.lstsq(basis, y, rcond=None)
    phasor = complex(a, -b)  # a cos + b sin = Re((a - i b) e^{i omega t})
    rest = y - basis @ np.array([a, b, mean])
    fundamental_rms = abs(phasor) / math.sqrt(2)
    residual = float(np.sqrt(np.mean(rest**2)) / fundamental_rms) if fundamental_rms > 0 else 0.0
    return HarmonicFit(float(mean), phasor, residual)


@dataclass
class Window:
    """The sampled steady-state window of one case: n_periods * samples_per_period + 1 samples, uniformly
    spaced over whole excitation periods (the last sample closes the window: it is used for the energies and
    the last engagement, not in the fits). Whatever backend produced it, the analysis is the same."""

    time: np.ndarray
    pitch_horn: np.ndarray
    pitch_horn_velocity: np.ndarray
    swashplate: np.ndarray
    swashplate_velocity: np.ndarray
    actuator_velocity: np.ndarray
    friction_force: np.ndarray
    blade_force: np.ndarray
    engaged: np.ndarray
    dissipated_energy: np.ndarray
    friction_energy: np.ndarray
    periods: int
    samples_per_period: int


def steady_state_metrics(window: Window, omega: float, p: dict) -> dict:
    """Everything the CSV reports about a window (see the module docstring for the definitions)."""
    fit = slice(0, len(window.time) - 1)  # whole periods, the closing sample left out
    t = window.time[fit]
    k1, c1 = p["device.k1"], p["device.c1"]
    link_force = (k1 * (window.swashplate - window.pitch_horn)
                  + c1 * (window.swashplate_velocity - window.pitch_horn_velocity))

    w = harmonic_fit(t, window.pitch_horn[fit], omega)
    xc = harmonic_fit(t, window.swashplate[fit], omega)
    fs = harmonic_fit(t, link_force[fit], omega)
    fb = harmonic_fit(t, window.blade_force[fit], omega)
    net = harmonic_fit(t, window.friction_force[fit] - link_force[fit], omega)
    if w.amplitude <= 0:
        raise ValueError("the pitch-horn motion has no component at the excitation frequency")

    unlocked_x, unlocked_f = linear_transfer("unlocked", p, omega)
    locked_x, locked_f = linear_transfer("locked", p, omega)
    return {
        "pitch_horn_amplitude_m": w.amplitude,
        "swashplate_amplitude_m": xc.amplitude,
        "transmissibility": xc.amplitude / w.amplitude,
        "phase_deg": math.degrees(np.angle(xc.phasor / w.phasor)),
        "swashplate_force_amplitude_n": fs.amplitude,
        "force_transmissibility": fs.amplitude / (k1 * w.amplitude),
        "swashplate_net_force_amplitude_n": net.amplitude,
        "blade_force_amplitude_n": fb.amplitude,
        "motion_fit_residual": xc.residual,
        "force_fit_residual": fs.residual,
        "swashplate_peak_ratio": float(np.max(np.abs(window.swashplate[fit] - xc.mean))) / w.amplitude,
        "steady_state_drift": half_drift(window, window.swashplate, omega, xc),
        **contact_metrics(window, window.periods, "cycle"),
        "unlocked_linear_transmissibility": abs(unlocked_x),
        "locked_linear_transmissibility": abs(locked_x),
        "unlocked_linear_force_transmissibility": abs(unlocked_f) / k1,
        "locked_linear_force_transmissibility": abs(locked_f) / k1,
    }


def half_drift(window: Window, y: np.ndarray, omega: float, whole: HarmonicFit,
               half_periods: int | None = None) -> float:
    """|A_2 - A_1| / A: the fundamental of y fitted over the first and over the last `half_periods` periods of
    the window (default periods // 2) against the whole window's A; ~0 once the response has settled."""
    half = (window.periods // 2 if half_periods is None else half_periods) * window.samples_per_period
    n_fit = len(window.time) - 1
    t = window.time
    first = harmonic_fit(t[:half], y[:half], omega)
    last = harmonic_fit(t[n_fit - half:n_fit], y[n_fit - half:n_fit], omega)
    return abs(last.amplitude - first.amplitude) / max(whole.amplitude, 1e-300)


def half_revolutions(window: Window, revolutions: int) -> int | None:
    """The excitation periods in half the window's whole revolutions (None, half the periods, for one)."""
    if revolutions < 2:
        return None
    return (revolutions // 2) * (window.periods // revolutions)


def contact_metrics(window: Window, cycles: int, per: str) -> dict:
    """The friction contact over a window: its steady state, engagements and energies, the counts and energies
    per cycle of the CSV (`per`: "cycle", an excitation period, or "rev", a revolution; `cycles` of them)."""
    engaged = window.engaged.astype(bool)
    inside = engaged[1:]  # the state over (t_0, t_end]
    engagements = int(np.count_nonzero(engaged[1:] & ~engaged[:-1]))
    releases = int(np.count_nonzero(~engaged[1:] & engaged[:-1]))
    slip = np.abs(window.actuator_velocity - window.swashplate_velocity)[1:]
    velocity_scale = max(float(np.max(np.abs(window.swashplate_velocity))), 1e-300)
    stuck = inside & (slip <= STUCK_RELATIVE_SLIP * velocity_scale)
    if not inside.any():
        state = "open"
    elif inside.all() and releases == 0 and engagements == 0:
        state = "locked" if stuck.all() else "slipping"
    else:
        state = "switching"
    return {
        "steady_state": state,
        "engagements": engagements,
        "engagements_per_cycle": engagements / window.periods,
        "engaged_fraction": float(np.mean(inside)),
        "stuck_fraction": float(np.mean(stuck)),
        f"friction_energy_per_{per}_j": float(window.friction_energy[-1] - window.friction_energy[0]) / cycles,
        f"dissipated_energy_per_{per}_j": float(window.dissipated_energy[-1] - window.dissipated_energy[0]) / cycles,
    }


def blade_metrics(window: Window, servo_load: np.ndarray, root_torque: np.ndarray, omega: float, horn_arm: float,
                  revolutions: int, mode: str) -> dict:
    """What the blade backend's CSV reports about a window (see the module docstring): the N/rev amplitudes of
    the servo load, the root torque, the swashplate and the pitch horn, their ratios, and the contact."""
    fit = slice(0, len(window.time) - 1)
    t = window.time[fit]
    servo = harmonic_fit(t, servo_load[fit], omega)
    torque = harmonic_fit(t, root_torque[fit], omega)
    xc = harmonic_fit(t, window.swashplate[fit], omega)
    w = harmonic_fit(t, window.pitch_horn[fit], omega)
    root_load = torque.amplitude / horn_arm
    contact = contact_metrics(window, revolutions, "rev")
    if mode == "rigid":
        contact["steady_state"] = "rigid"
    return {
        "servo_load_amplitude_n": servo.amplitude,
        "root_torque_amplitude_nm": torque.amplitude,
        "root_pitching_load_n": root_load,
        "servo_load_ratio": servo.amplitude / root_load,
        "swashplate_amplitude_m": xc.amplitude,
        "pitch_horn_amplitude_m": w.amplitude,
        # The rigid link holds the horn tip where the swashplate puts it: both stand still, no ratio.
        "motion_ratio": math.nan if mode == "rigid" else xc.amplitude / w.amplitude,
        "servo_load_fit_residual": servo.residual,
        # Halves of whole revolutions: the blade's loads carry every harmonic of the rotor (1/rev, the lag
        # mode's), which a fit over part of a revolution would take for a drift of the N/rev one.
        "steady_state_drift": half_drift(window, servo_load, omega, servo, half_revolutions(window, revolutions)),
        **contact,
    }


# --------------------------------------------------------------------------------------------------
# The FMU on a worker: extracted once per worker process


class LoadedFmu:
    """An extracted FMU and its model description by variable name (fmu_case.Model), shared by the cases
    (threads) of one process. fmpy's FMU2Slave changes the process' working directory while it loads the
    library, so instances are made and freed under a lock."""

    def __init__(self, fmu_file: Path, unzipdir: Path) -> None:
        self.unzipdir = unzipdir
        self.model = Model(fmu_file)
        self.md = self.model.md
        self.variables = self.model.vars
        self.lock = threading.Lock()

    def starts(self, names: Iterable[str]) -> dict:
        return {name: float(self.variables[name].start) for name in names}

    @classmethod
    def from_bytes(cls, data: bytes, folder: Path) -> "LoadedFmu":
        folder.mkdir(parents=True, exist_ok=True)
        fmu_file = folder / "model.fmu"
        fmu_file.write_bytes(data)
        unzipdir = folder / "unzipped"
        extract(str(fmu_file), str(unzipdir))
        return cls(fmu_file, unzipdir)

    def vr(self, name: str) -> int:
        try:
            return self.variables[name].valueReference
        except KeyError:
            raise KeyError(f"the FMU declares no variable {name!r}") from None

    def enum_value(self, name: str, item: str) -> int:
        for it in self.variables[name].declaredType.items:
            if it.name == item:
                return int(it.value)
        raise KeyError(f"{name}: no item {item!r}")

    def instantiate(self, instance_name: str) -> FMU2Slave:
        with self.lock:
            slave = FMU2Slave(guid=self.md.guid, unzipDirectory=str(self.unzipdir),
                              modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=instance_name)
            slave.instantiate()  # fmpy's default callbacks: they live as long as the process
        return slave

    def free(self, slave: FMU2Slave) -> None:
        with self.lock:
            slave.freeInstance()


def fmu_defaults(path: str | os.PathLike, names: Iterable[str] = DEVICE_PARAMETERS) -> dict:
    """The FMU's default (start) values of `names` (default DEVICE_PARAMETERS), read from its model description."""
    variables = {v.name: v for v in read_model_description(str(path)).modelVariables}
    return {name: float(variables[name].start) for name in names}


try:  # the plugin base class only matters on a cluster; the case runners work without dask
    from distributed import WorkerPlugin as _WorkerPluginBase
except ImportError:  # pragma: no cover
    _WorkerPluginBase = object


class FmuPlugin(_WorkerPluginBase):
    """Ships the FMU's bytes to every worker (present and future) and extracts it there once, into the
    worker's local directory; removed with the worker."""

    idempotent = True  # registering the same FMU again leaves the workers' copies be

    def __init__(self, source: FmuSource) -> None:
        self.source = source
        self.name = source.plugin_name
        self.data = Path(source.path).read_bytes()
        self.loaded: LoadedFmu | None = None
        self.folder: Path | None = None

    def setup(self, worker) -> None:
        self.folder = Path(worker.local_directory) / self.name
        self.loaded = LoadedFmu.from_bytes(self.data, self.folder)

    def teardown(self, worker) -> None:
        if self.folder is not None:
            shutil.rmtree(self.folder, ignore_errors=True)


def loaded_fmu(source: FmuSource) -> LoadedFmu:
    """The FMU extracted on this worker by FmuPlugin; outside a Dask worker (or on a worker without the
    plugin), extracted from source.path once per FmuSource object and removed when the process exits."""
    try:
        from distributed import get_worker

        plugin = get_worker().plugins.get(source.plugin_name)
        if plugin is not None and getattr(plugin, "loaded", None) is not None:
            return plugin.loaded
    except (ImportError, ValueError):  # not on a Dask worker
        pass
    with source._lock:
        if "fmu" not in source._local:
            data = Path(source.path).read_bytes()
            if hashlib.sha256(data).hexdigest() != source.sha256:
                raise RuntimeError(f"{source.path} changed since the sweep started")
            folder = Path(tempfile.mkdtemp(prefix="rotorblade_fmu_"))
            atexit.register(shutil.rmtree, folder, True)
            source._local["fmu"] = LoadedFmu.from_bytes(data, folder)
        return source._local["fmu"]


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return str(get_worker().address)
    except (ImportError, ValueError):
        return f"local:{os.getpid()}"


# --------------------------------------------------------------------------------------------------
# The backends: one case runner each


@dataclass(frozen=True)
class WindowPlan:
    """How a case is sampled: samples_per_period samples a period of `step` (= solver.step), the window's first
    sample at first_index * step (the settling before it), `periods` excitation periods in the window."""

    samples_per_period: int
    step: float
    first_index: int
    periods: int

    @property
    def samples(self) -> int:
        return self.periods * self.samples_per_period + 1

    @property
    def settle_time_s(self) -> float:
        return self.first_index * self.step

    def times(self) -> np.ndarray:
        return (self.first_index + np.arange(self.samples)) * self.step


def samples_per_period(case: Case, min_dwell: float) -> int:
    """n = max(64, period / min_dwell) samples an excitation period (at most 4096): no engagement or release
    falls between two samples."""
    period = 1.0 / case.excitation_frequency_hz
    dwell = min_dwell if min_dwell > 0 else period / MAX_SAMPLES_PER_PERIOD
    return min(max(MIN_SAMPLES_PER_PERIOD, math.ceil(period / dwell)), MAX_SAMPLES_PER_PERIOD)


def window_plan(case: Case, min_dwell: float, settle_s: float, periods_per_unit: int = 1) -> WindowPlan:
    """The sampling of a case: the settling rounded up, and the window's periods, to whole units of
    periods_per_unit excitation periods (1 for the device; N, a revolution, for the blade)."""
    n = samples_per_period(case, min_dwell)
    unit = periods_per_unit / case.excitation_frequency_hz
    first_index = math.ceil(settle_s / unit) * periods_per_unit * n
    periods = math.ceil(case.periods / periods_per_unit) * periods_per_unit
    return WindowPlan(n, 1.0 / (case.excitation_frequency_hz * n), first_index, periods)


def sample_window(fmu: LoadedFmu, start: dict, plan_at_init: Callable[[FMU2Slave], WindowPlan],
                  outputs: Sequence[str], settle_in_one_step: bool) -> tuple[WindowPlan, dict]:
    """One FMU2Slave: the start values set, plan_at_init(slave) called in initialization mode (where the
    calculated parameters can be read), then the settling (in one communication step, or one step a sample),
    then one step a sample through the window, reading `outputs` (Real or Boolean) after each. Returns the plan
    and {name: samples}, with "time"."""
    reals = [n for n in outputs if fmu.variables[n].type == "Real"]
    flags = [n for n in outputs if fmu.variables[n].type == "Boolean"]
    real_vrs, flag_vrs = [fmu.vr(n) for n in reals], [fmu.vr(n) for n in flags]
    slave = fmu.instantiate(f"case_{os.getpid()}_{threading.get_ident()}")
    try:
        slave.setupExperiment(startTime=0.0)
        set_start_values(slave, fmu.model, start)
        slave.enterInitializationMode()
        plan = plan_at_init(slave)
        slave.exitInitializationMode()
        values = np.empty((plan.samples, len(reals)))
        states = np.empty((plan.samples, len(flags)), dtype=bool)
        now = 0.0

        def advance(index: int) -> None:
            nonlocal now
            t_next = index * plan.step
            slave.doStep(currentCommunicationPoint=now, communicationStepSize=t_next - now)
            now = t_next

        for index in ([plan.first_index] if settle_in_one_step else range(1, plan.first_index + 1)):
            if index:
                advance(index)
        for k in range(plan.samples):
            if k:
                advance(plan.first_index + k)
            values[k] = slave.getReal(real_vrs)
            if flag_vrs:
                states[k] = slave.getBoolean(flag_vrs)
        slave.terminate()
    finally:
        fmu.free(slave)
    if not np.all(np.isfinite(values)):
        raise FloatingPointError("the FMU returned non-finite outputs")
    channel = {name: values[:, i] for i, name in enumerate(reals)}
    channel.update({name: states[:, i] for i, name in enumerate(flags)})
    channel["time"] = plan.times()
    return plan, channel


def device_window(channel: dict, plan: WindowPlan) -> Window:
    """The Window of a sampled run, from the device's outputs (both FMUs name them alike)."""
    return Window(
        time=channel["time"],
        pitch_horn=channel["pitch_horn.displacement"],
        pitch_horn_velocity=channel["pitch_horn.velocity"],
        swashplate=channel["swashplate.position"],
        swashplate_velocity=channel["swashplate.velocity"],
        actuator_velocity=channel["actuator.velocity"],
        friction_force=channel["device.friction_force"],
        blade_force=channel["device.force_on_blade"],
        engaged=channel["device.engaged"],
        dissipated_energy=channel["device.dissipated_energy"],
        friction_energy=channel["device.friction_dissipated_energy"],
        periods=plan.periods,
        samples_per_period=plan.samples_per_period,
    )


def run_columns(plan: WindowPlan, started: float) -> dict:
    return {
        "settle_time_s": plan.settle_time_s,
        "periods": plan.periods,
        "samples_per_period": plan.samples_per_period,
        "solver_step_s": plan.step,
        "run_time_s": time.perf_counter() - started,
        "worker": _worker_name(),
    }


def run_case_device(case: Case) -> dict:
    """The stand-alone ImpedanceDevice.fmu under its built-in harmonic pitch-horn motion: one CSV row.

    One FMU2Slave per case: parameters set, one communication step through the settling time, then one step
    per sample through the window, reading the outputs after each."""
    started = time.perf_counter()
    fmu = loaded_fmu(case.fmu)
    p = fmu.starts(DEVICE_PARAMETERS)
    p["device.friction_capacity"] = case.friction_capacity_n
    p["excitation.amplitude"] = case.excitation_amplitude
    omega = 2 * math.pi * case.excitation_frequency_hz
    plan = window_plan(case, p["device.min_dwell"], settle_time(p, omega, case.settle_tolerance))
    p["solver.step"] = plan.step
    start = {
        "device.mode": fmu.enum_value("device.mode", case.mode),
        "excitation.mode": fmu.enum_value("excitation.mode", "harmonic"),
        "device.friction_capacity": case.friction_capacity_n,
        "excitation.amplitude": case.excitation_amplitude,
        "excitation.frequency": case.excitation_frequency_hz,
        "solver.step": plan.step,
    }
    try:
        plan, channel = sample_window(fmu, start, lambda slave: plan, DEVICE_OUTPUTS + ("device.engaged",), True)
    except FloatingPointError as e:
        raise FloatingPointError(f"{case.label()}: {e}") from None
    row = case.describe()
    row.update(steady_state_metrics(device_window(channel, plan), omega, p))
    row.update(run_columns(plan, started))
    return row


def lag_mode(slave: FMU2Slave, model: Model) -> tuple[float, float, float]:
    """(frequency in Hz, damping ratio, decay rate sigma = zeta omega_n in 1/s) of the blade's least damped lag
    mode among mode[k] at modes.rotor_speed, read from the calculated parameters of an initializing instance."""
    lag = model.enum_items("mode[1].kind")["lag"]
    found = []
    k = 1
    while f"mode[{k}].frequency" in model.vars:
        if slave.getInteger([model.vr(f"mode[{k}].kind")])[0] == lag:
            f, zeta = slave.getReal([model.vr(f"mode[{k}].frequency"), model.vr(f"mode[{k}].damping_ratio")])
            omega_n = 2 * math.pi * f / math.sqrt(max(1.0 - zeta * zeta, 1e-300))
            found.append((f, zeta, zeta * omega_n))
        k += 1
    if not found:
        raise RuntimeError("the FMU reports no lag mode among mode[k].kind")
    return min(found, key=lambda m: m[2])


def run_case_blade(case: Case) -> dict:
    """RotorBlade.fmu with the device in place of its pitch link (or the rigid link, mode "rigid") in
    device_hover's hover case at the case's rotor speed, under its N/rev flap load: one CSV row.

    The start values are device_hover.start_values' with the case's rotor speed (rotor.omega_input and
    modes.rotor_speed), friction capacity and solver step; the settling is from the lag mode the FMU reports at
    that speed, read during initialization. Every step is one sample step, the settling's too."""
    started = time.perf_counter()
    fmu = loaded_fmu(case.fmu)
    omega_rotor = case.rotor_speed_rad_s
    min_dwell = float(fmu.variables["device.min_dwell"].start)
    n = samples_per_period(case, min_dwell)
    start = device_hover.start_values(fmu.model, case.mode, case.harmonic, case.excitation_amplitude, {
        "rotor.omega_input": omega_rotor, "modes.rotor_speed": omega_rotor,
        "device.friction_capacity": case.friction_capacity_n,
        "solver.step": 1.0 / (case.excitation_frequency_hz * n)})
    lag: list[tuple[float, float, float]] = []

    def plan_at_init(slave: FMU2Slave) -> WindowPlan:
        lag.append(lag_mode(slave, fmu.model))
        settle = MAX_SETTLE_TIME if lag[0][2] <= 0 else min(math.log(1 / case.settle_tolerance) / lag[0][2],
                                                            MAX_SETTLE_TIME)
        return window_plan(case, min_dwell, settle, case.harmonic)

    try:
        plan, channel = sample_window(fmu, start, plan_at_init, BLADE_OUTPUTS, False)
    except FloatingPointError as e:
        raise FloatingPointError(f"{case.label()}: {e}") from None
    if not math.isclose(plan.step, start["solver.step"], rel_tol=1e-15):
        raise AssertionError("the plan's step is not the solver step")  # the same rule, so never
    servo = device_hover.servo_load(channel, start, fmu.model, case.mode)
    horn_arm = start.get("hub.pitch_horn_length", fmu.model.start("hub.pitch_horn_length"))
    revolutions = plan.periods // case.harmonic
    row = case.describe()
    row.update(blade_metrics(device_window(channel, plan), servo, channel["root.torque"],
                             2 * math.pi * case.excitation_frequency_hz, horn_arm, revolutions, case.mode))
    row.update({"lag_mode_frequency_hz": lag[0][0], "lag_mode_damping_ratio": lag[0][1], "revolutions": revolutions})
    row.update(run_columns(plan, started))
    return row


@dataclass(frozen=True)
class Backend:
    """What the sweep needs to know about a backend besides its case runner: its FMU, modes and default grid,
    its CSV, plots and progress line, and what its --amplitude means."""

    runner: Callable[[Case], dict]
    fmu: Path
    modes: tuple[str, ...]
    columns: list[str]
    amplitude_column: str
    amplitude_variable: str  # the FMU variable --amplitude sets; its range bounds it
    default_amplitude: float | None  # None: the FMU's start value of amplitude_variable
    grid: dict
    quick: dict
    settle_tolerance: float
    required: tuple[str, ...]  # variables the FMU must declare
    ratio: str  # the column the summary reports (lower is better)
    csv_name: str
    plots: Callable[[Sequence[dict], Path, Path, float], list[Path]]
    progress: Callable[[dict], str]
    window_note: Callable[[Sequence[Case], Path], str]
    ranges: Callable[[argparse.Namespace], list[tuple[str, list[float], str]]]  # (what, values, variable)


# --------------------------------------------------------------------------------------------------
# Running the sweep on Dask


@contextmanager
def dask_client(workers: int = 2, scheduler: str | None = None, threads_per_worker: int = 1,
                processes: bool = True, dashboard_address: str | None = None,
                connect_timeout: float = 30.0) -> Iterator:
    """A Client of an existing cluster (`scheduler`) or of a LocalCluster of `workers` workers, closed after."""
    from distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler, timeout=connect_timeout)
        try:
            yield client
        finally:
            client.close()
        return
    # The scheduler always serves HTTP (the dashboard, with bokeh, and health checks): on a free port by default.
    with LocalCluster(n_workers=workers, threads_per_worker=threads_per_worker, processes=processes,
                      dashboard_address=dashboard_address or ":0") as cluster, Client(cluster) as client:
        yield client


@dataclass
class SweepResult:
    rows: list[dict]
    failures: list[tuple[Case, str]] = field(default_factory=list)
    wall_time_s: float = 0.0


def _progress_line(done: int, total: int, case: Case, row: dict | None, error: str | None, t0: float) -> str:
    head = f"[{done:{len(str(total))}d}/{total} {100 * done / total:5.1f}%] {case.label()}"
    if error is not None:
        return f"{head}  FAILED: {error}"
    return (f"{head}  {BACKENDS[case.backend].progress(row)}  {row['steady_state']:9s} "
            f"{row['engagements_per_cycle']:4.1f} eng/cycle  "
            f"{row['run_time_s']:5.2f} s  (elapsed {time.perf_counter() - t0:6.1f} s)")


def _device_progress(row: dict) -> str:
    return f"|Xc/W|={row['transmissibility']:9.4f}  |Fs|/(k1 W)={row['force_transmissibility']:9.4f}"


def _blade_progress(row: dict) -> str:
    return (f"servo {row['servo_load_amplitude_n']:8.4f} N  servo/root={row['servo_load_ratio']:7.4f}  "
            f"|Xc/W|={row['motion_ratio']:7.4f}")


def run_sweep(cases: Sequence[Case], client=None, runner: Callable[[Case], dict] | None = None,
              echo: Callable[[str], None] | None = print) -> SweepResult:
    """Run every case: as tasks on the Dask `client`, or in this process if it is None, with `runner` or else
    its backend's runner. One progress line per finished case (as they complete). A failed case is reported
    and left out of the rows."""
    t0 = time.perf_counter()
    result = SweepResult(rows=[])
    total = len(cases)

    def record(done: int, case: Case, row: dict | None, error: str | None) -> None:
        if row is not None:
            result.rows.append(row)
        else:
            result.failures.append((case, error or "?"))
        if echo:
            echo(_progress_line(done, total, case, row, error, t0))

    runners = {case: runner or BACKENDS[case.backend].runner for case in cases}
    if client is None:
        for i, case in enumerate(cases, 1):
            try:
                record(i, case, runners[case](case), None)
            except Exception as e:  # reported, and the sweep goes on
                record(i, case, None, f"{type(e).__name__}: {e}")
    else:
        from distributed import as_completed

        _ship_code(client, set(runners.values()))
        for source in {c.fmu for c in cases}:
            client.register_plugin(FmuPlugin(source))
        futures = {}
        for case in cases:
            future = client.submit(runners[case], case, pure=False, retries=1)  # retries: a lost worker
            futures[future.key] = (future, case)
        try:
            for done, (future, outcome) in enumerate(
                    as_completed([f for f, _ in futures.values()], with_results=True, raise_errors=False), 1):
                case = futures[future.key][1]
                if future.status == "error":
                    error = future.exception()
                    record(done, case, None, f"{type(error).__name__}: {error}")
                else:
                    record(done, case, outcome, None)
        except KeyboardInterrupt:
            client.cancel([f for f, _ in futures.values()])
            raise
    result.rows.sort(key=_row_order)
    result.wall_time_s = time.perf_counter() - t0
    return result


def _ship_code(client, runners: Iterable[Callable]) -> None:
    """Make the runners' modules, and the example modules they import (HELPER_MODULES), importable on a cluster
    that does not have these files (another machine, another folder). A script's own code (__main__) is sent by
    value with every task anyway, but what it imports is not. An imported module is pickled by reference, so for
    an external scheduler its file is uploaded to the scheduler (which unpickles the task graph) and to the
    workers with Client.upload_file. Not for a LocalCluster: its workers inherit this process' sys.path, and its
    scheduler runs in this process, where upload_file would reload the module."""
    if getattr(client, "cluster", None) is not None:
        return
    files = list(HELPER_MODULES)
    for runner in runners:
        module = sys.modules.get(getattr(runner, "__module__", ""))
        if module is None or module.__name__ == "__main__" or not getattr(module, "__file__", None):
            continue
        if Path(module.__file__).stem != module.__name__.rpartition(".")[2] or "." in module.__name__:
            raise RuntimeError(f"import {Path(module.__file__).name} as a top-level module to run it on Dask, "
                               f"not as {module.__name__}")
        files.append(Path(module.__file__))
    for path in dict.fromkeys(files):  # in order, once each: fmu_case before the modules that import it
        client.upload_file(str(path))


def _row_order(row: dict) -> tuple:
    mode = BLADE_MODES.index(row["mode"]) if row["mode"] in BLADE_MODES else len(BLADE_MODES)
    return (mode, row["friction_capacity_n"], row["rotor_speed_rad_s"], row["harmonic"])


def write_csv(rows: Sequence[dict], path: Path, columns: Sequence[str] = COLUMNS) -> None:
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns, extrasaction="raise")
        writer.writeheader()
        writer.writerows(rows)


# --------------------------------------------------------------------------------------------------
# Plots


def _edges(values: Sequence[float]) -> np.ndarray:
    v = np.asarray(values, dtype=float)
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def _grid_axes(rows: Sequence[dict]):
    speeds = sorted({r["rotor_speed_rad_s"] for r in rows})
    harmonics = sorted({r["harmonic"] for r in rows})
    modes = [m for m in BLADE_MODES if any(r["mode"] == m for r in rows)]
    capacities = sorted({r["friction_capacity_n"] for r in rows})
    return speeds, harmonics, modes, capacities


def plot_maps(rows: Sequence[dict], quantity: str, label: str, path: Path, resonances: dict | None = None,
              caption: str = "") -> None:
    """One heat map per (capacity, mode): `quantity` over rotor speed (x) and harmonic N (y), log colour scale
    shared by all (a mode without a positive value, the rigid link's motion ratio, is left out); the passive
    resonances N Omega / 2 pi = f_n ({"unlocked": rad/s, "locked": rad/s}) drawn as lines; o = locked steady
    state, x = slipping (engaged, not stuck) in the cells."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    speeds, harmonics, modes, capacities = _grid_axes(rows)
    modes = [m for m in modes if any(r["mode"] == m and r[quantity] > 0 for r in rows)]
    index = {(r["mode"], r["friction_capacity_n"], r["rotor_speed_rad_s"], r["harmonic"]): r for r in rows}
    values = np.array([r[quantity] for r in rows if r[quantity] > 0])
    norm = LogNorm(vmin=values.min(), vmax=values.max())
    fig, axes = plt.subplots(len(capacities), len(modes), figsize=(4.2 * len(modes), 3.0 * len(capacities) + 0.6),
                             squeeze=False, sharex=True, sharey=True, constrained_layout=True)
    x_edges, y_edges = _edges(speeds), _edges(harmonics)
    dense = np.linspace(x_edges[0], x_edges[-1], 200)
    mesh = None
    for i, capacity in enumerate(capacities):
        for j, mode in enumerate(modes):
            ax = axes[i][j]
            z = np.full((len(harmonics), len(speeds)), np.nan)
            for a, n in enumerate(harmonics):
                for b, s in enumerate(speeds):
                    r = index.get((mode, capacity, s, n))
                    if r is None:
                        continue
                    z[a, b] = r[quantity]
                    marker = "x" if r["steady_state"] == "slipping" else None
                    if mode == "switched" and r["steady_state"] == "locked":
                        marker = "o"
                    if marker:
                        ax.plot(s, n, marker, color="white", ms=4, mfc="none", mew=0.8)
            mesh = ax.pcolormesh(x_edges, y_edges, np.ma.masked_invalid(z), norm=norm, cmap="viridis", shading="flat")
            for name, wn in (resonances or {}).items():
                ax.plot(dense, wn / dense, ls="--" if name == "unlocked" else ":", color="white", lw=1.0)
            ax.set_ylim(y_edges[0], y_edges[-1])
            ax.set_xlim(x_edges[0], x_edges[-1])
            ax.set_yticks(harmonics)
            ax.set_title(f"{mode}, F_max = {capacity:g} N", fontsize=9)
            if i == len(capacities) - 1:
                ax.set_xlabel("rotor speed Omega [rad/s]")
            if j == 0:
                ax.set_ylabel("harmonic N [/rev]")
    fig.colorbar(mesh, ax=axes, shrink=0.8, label=label)
    fig.suptitle(f"{label}: {caption}; o locked steady state, x slipping", fontsize=9)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_vs_frequency(rows: Sequence[dict], p: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    _, _, modes, capacities = _grid_axes(rows)
    f_all = np.array([r["excitation_frequency_hz"] for r in rows])
    dense = np.geomspace(f_all.min() * 0.9, f_all.max() * 1.1, 800)
    fig, axes = plt.subplots(1, len(capacities), figsize=(4.5 * len(capacities), 4.2), squeeze=False, sharey=True,
                             constrained_layout=True)
    for ax, capacity in zip(axes[0], capacities):
        for mode in ("unlocked", "locked"):
            curve = [abs(linear_transfer(mode, p, 2 * math.pi * f)[0]) for f in dense]
            ax.plot(dense, curve, color=COLORS[mode], lw=1, label=f"{mode}: linear theory")
        for mode in modes:
            sel = [r for r in rows if r["mode"] == mode and r["friction_capacity_n"] == capacity]
            f = np.array([r["excitation_frequency_hz"] for r in sel])
            t = np.array([r["transmissibility"] for r in sel])
            st = np.array([r["steady_state"] for r in sel])
            filled = st == ("locked" if mode == "locked" else "switching" if mode == "switched" else "open")
            ax.plot(f[filled], t[filled], "o", color=COLORS[mode], ms=4, label=f"{mode}: FMU")
            if (~filled).any():
                ax.plot(f[~filled], t[~filled], "x" if mode == "locked" else "s", color=COLORS[mode], ms=5, mfc="none",
                        label="locked: FMU, slipping" if mode == "locked" else f"{mode}: FMU, locked steady state")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"F_max = {capacity:g} N", fontsize=9)
        ax.set_xlabel("excitation frequency N Omega / 2 pi [Hz]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("|X_c / W_bl|")
    axes[0][0].legend(fontsize=7)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_capacity_curves(rows: Sequence[dict], path: Path, nominal_speed: float = NOMINAL_ROTOR_SPEED,
                         quantity: str = "transmissibility", label: str = "|X_c / W_bl|",
                         energy: str = "friction_energy_per_cycle_j", energy_label: str = "friction energy per cycle [J]") -> None:
    """At the grid's rotor speed nearest `nominal_speed`, one column per harmonic: `quantity` (top) and the
    friction energy (bottom) against the friction capacity; the modes without a contact (unlocked, rigid) as
    lines."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    speeds, harmonics, modes, capacities = _grid_axes(rows)
    speed = min(speeds, key=lambda s: abs(s - nominal_speed))
    fig, axes = plt.subplots(2, len(harmonics), figsize=(3.4 * len(harmonics), 6.0), squeeze=False, sharex=True,
                             constrained_layout=True)
    for j, n in enumerate(harmonics):
        top, bottom = axes[0][j], axes[1][j]
        for mode in modes:
            sel = sorted((r for r in rows if r["mode"] == mode and r["harmonic"] == n and r["rotor_speed_rad_s"] == speed),
                         key=lambda r: r["friction_capacity_n"])
            if not sel:
                continue
            caps = [r["friction_capacity_n"] for r in sel]
            if mode in ("unlocked", "rigid"):
                top.axhline(np.mean([r[quantity] for r in sel]), color=COLORS[mode], ls=":", label=mode)
                continue
            top.plot(caps, [r[quantity] for r in sel], "o-" if mode == "switched" else "s--",
                     color=COLORS[mode], ms=4, label=mode)
            bottom.plot(caps, [r[energy] for r in sel],
                        "o-" if mode == "switched" else "s--", color=COLORS[mode], ms=4, label=mode)
        f = n * speed / (2 * math.pi)
        top.set_title(f"N = {n} ({f:.1f} Hz)", fontsize=9)
        top.set_yscale("log")
        bottom.set_xscale("log")
        bottom.set_xticks(capacities)
        bottom.set_xticklabels([f"{c:g}" for c in capacities], fontsize=7)
        bottom.minorticks_off()
        bottom.set_ylim(bottom=0)
        bottom.set_xlabel("friction capacity F_max [N]")
        for a in (top, bottom):
            a.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel(label)
    axes[1][0].set_ylabel(energy_label)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"Friction capacity at Omega = {speed:g} rad/s", fontsize=10)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_plots(rows: Sequence[dict], p: dict, out: Path, nominal_speed: float = NOMINAL_ROTOR_SPEED) -> list[Path]:
    """The device backend's plots; p: its parameters (fmu_defaults, with the case's amplitude)."""
    paths = [out / "transmissibility_maps.png", out / "force_transmissibility_maps.png",
             out / "transmissibility_vs_frequency.png", out / "friction_capacity_curves.png"]
    resonances = {"unlocked": math.sqrt(p["device.k1"] / p["device.controlled_mass"]),
                  "locked": math.sqrt((p["device.k1"] + p["device.k2"])
                                      / (p["device.actuating_mass"] + p["device.controlled_mass"]))}
    caption = (f"pitch-horn amplitude {rows[0]['excitation_amplitude_m'] * 1e3:g} mm; "
               "dashed: unlocked resonance, dotted: locked resonance")
    plot_maps(rows, "transmissibility", "|X_c / W_bl|", paths[0], resonances, caption)
    plot_maps(rows, "force_transmissibility", "|F_s| / (k1 |W_bl|)", paths[1], resonances, caption)
    plot_vs_frequency(rows, p, paths[2])
    plot_capacity_curves(rows, paths[3], nominal_speed)
    return paths


def _device_plots(rows: Sequence[dict], fmu: Path, out: Path, nominal_speed: float) -> list[Path]:
    p = fmu_defaults(fmu)
    p["excitation.amplitude"] = rows[0]["excitation_amplitude_m"]
    return write_plots(rows, p, out, nominal_speed)


def write_blade_plots(rows: Sequence[dict], out: Path, nominal_speed: float = NOMINAL_ROTOR_SPEED) -> list[Path]:
    """The blade backend's plots: maps of the servo-load ratio and of the motion ratio, and the capacity curves."""
    paths = [out / "blade_servo_load_ratio_maps.png", out / "blade_motion_ratio_maps.png",
             out / "blade_friction_capacity_curves.png"]
    caption = f"{rows[0]['hh_amplitude_n_per_m']:g} N/m (x/R)^2 N/rev flap load"
    plot_maps(rows, "servo_load_ratio", "servo load / (root torque / d)", paths[0], None, caption)
    plot_maps(rows, "motion_ratio", "|X_c / W_bl|", paths[1], None, caption)
    plot_capacity_curves(rows, paths[2], nominal_speed, "servo_load_ratio", "servo load / (root torque / d)",
                         "friction_energy_per_rev_j", "friction energy per revolution [J]")
    return paths


def summary(rows: Sequence[dict], ratio: str = "transmissibility") -> list[str]:
    """A few numbers: per mode the range of the `ratio` column, and how often switching beats every passive
    mode (every other mode in the rows)."""
    lines = []
    modes = [m for m in BLADE_MODES if any(r["mode"] == m for r in rows)]
    for mode in modes:
        t = np.array([r[ratio] for r in rows if r["mode"] == mode])
        states = sorted({r["steady_state"] for r in rows if r["mode"] == mode})
        lines.append(f"{mode:8s}: {len(t)} cases, {ratio} min {t.min():.4f} median {np.median(t):.4f} "
                     f"max {t.max():.4f}; steady states {', '.join(states)}")
    passive = [m for m in modes if m != "switched"]
    index = {(r["mode"], r["friction_capacity_n"], r["rotor_speed_rad_s"], r["harmonic"]): r for r in rows}
    wins, compared, ratios = 0, 0, []
    for (mode, c, s, n), r in index.items():
        others = [index.get((m, c, s, n)) for m in passive]
        if mode != "switched" or len(passive) < 2 or any(o is None for o in others):
            continue
        compared += 1
        best_passive = min(o[ratio] for o in others)
        ratios.append(r[ratio] / best_passive)
        wins += r[ratio] < best_passive
    if compared:
        ratios = np.array(ratios)
        lines.append(f"switched below all of {', '.join(passive)} in {wins}/{compared} cases; switched / best "
                     f"passive: median {np.median(ratios):.3f}, min {ratios.min():.3f}, max {ratios.max():.3f}")
    return lines


def _device_window_note(cases: Sequence[Case], fmu: Path) -> str:
    p = fmu_defaults(fmu)
    p["excitation.amplitude"] = cases[0].excitation_amplitude
    tolerance = cases[0].settle_tolerance
    settles = [settle_time(p, 2 * math.pi * c.excitation_frequency_hz, tolerance) for c in cases]
    slowest = min(linear_subsystems(p), key=lambda s: s[1])
    return (f"fit window: {cases[0].periods} periods after {min(settles):.2f}-{max(settles):.2f} s of settling "
            f"(start transient below {tolerance:g} x amplitude; slowest: {slowest[0]}, decay rate {slowest[1]:g} /s)")


def _blade_window_note(cases: Sequence[Case], fmu: Path) -> str:
    tolerance = cases[0].settle_tolerance
    return (f"fit window: at least {cases[0].periods} excitation periods in whole revolutions, after the settling "
            f"ln(1 / {tolerance:g}) / sigma_lag rounded up to whole revolutions (sigma_lag: the decay rate of the "
            f"FMU's least damped lag mode at the case's speed; in the CSV)")


def _device_ranges(args: argparse.Namespace) -> list[tuple[str, list[float], str]]:
    frequencies = [n * s / (2 * math.pi) for s in args.speeds for n in args.harmonics]
    return [("--amplitude", [args.amplitude], "excitation.amplitude"),
            ("excitation frequency N Omega / 2 pi (Hz, from --speeds and --harmonics)", frequencies,
             "excitation.frequency")]


def _blade_ranges(args: argparse.Namespace) -> list[tuple[str, list[float], str]]:
    return [("--amplitude", [args.amplitude], "aero.hh_amplitude"),
            ("--harmonics", args.harmonics, "aero.hh_harmonic"),
            ("--speeds", args.speeds, "modes.rotor_speed")]


BACKENDS: dict[str, Backend] = {
    "device": Backend(
        runner=run_case_device, fmu=DEFAULT_FMU, modes=MODES, columns=COLUMNS,
        amplitude_column="excitation_amplitude_m", amplitude_variable="excitation.amplitude", default_amplitude=None,
        grid={"speeds": DEFAULT_SPEEDS, "harmonics": DEFAULT_HARMONICS, "capacities": DEFAULT_CAPACITIES},
        quick=QUICK, settle_tolerance=DEFAULT_SETTLE_TOLERANCE,
        required=DEVICE_PARAMETERS + DEVICE_OUTPUTS + ("device.mode", "excitation.mode", "device.engaged"),
        ratio="transmissibility", csv_name="transmissibility_sweep.csv", plots=_device_plots,
        progress=_device_progress, window_note=_device_window_note, ranges=_device_ranges),
    "blade": Backend(
        runner=run_case_blade, fmu=DEFAULT_BLADE_FMU, modes=BLADE_MODES, columns=BLADE_COLUMNS,
        amplitude_column="hh_amplitude_n_per_m", amplitude_variable="aero.hh_amplitude",
        default_amplitude=DEFAULT_BLADE_AMPLITUDE, grid=BLADE_GRID, quick=BLADE_QUICK,
        settle_tolerance=DEFAULT_BLADE_SETTLE_TOLERANCE, required=BLADE_PARAMETERS + BLADE_OUTPUTS,
        ratio="servo_load_ratio", csv_name="transmissibility_sweep_blade.csv",
        plots=lambda rows, fmu, out, nominal: write_blade_plots(rows, out, nominal),
        progress=_blade_progress, window_note=_blade_window_note, ranges=_blade_ranges),
}


# --------------------------------------------------------------------------------------------------
# Command line


def parse_number_list(text: str, kind: type = float) -> list:
    """'150:220:5,206' -> [150, 155, ..., 220, 206]: items separated by commas, each a number or an inclusive
    range start:stop[:step] (step 1 by default). Sorted, duplicates removed."""
    values = []
    for item in text.split(","):
        item = item.strip()
        if not item:
            raise ValueError(f"empty item in {text!r}")
        parts = item.split(":")
        if len(parts) == 1:
            values.append(kind(parts[0]))
            continue
        if len(parts) not in (2, 3):
            raise ValueError(f"{item!r} is neither a number nor start:stop[:step]")
        start, stop = kind(parts[0]), kind(parts[1])
        step = kind(parts[2]) if len(parts) == 3 else kind(1)
        if not step > 0:
            raise ValueError(f"{item!r}: the step must be > 0")
        if stop < start:
            raise ValueError(f"{item!r}: stop is below start")
        count = int(math.floor((stop - start) / step + 1e-9)) + 1
        values.extend(kind(start + i * step) if kind is int else round(start + i * step, 12) for i in range(count))
    if any(not math.isfinite(v) for v in values):
        raise ValueError(f"{text!r} has a non-finite value")
    return sorted(set(values))


def _grid_argument(kind: type, what: str, check: Callable[[float], bool], rule: str):
    def parse(text: str):
        try:
            values = parse_number_list(text, kind)
        except ValueError as e:
            raise argparse.ArgumentTypeError(f"bad {what} {text!r}: {e}") from None
        bad = [v for v in values if not check(v)]
        if bad:
            raise argparse.ArgumentTypeError(f"bad {what} {bad}: each must be {rule}")
        return values
    return parse


def _int_list(text: str) -> list[int]:
    for item in text.replace(":", ",").split(","):
        try:
            int(item)
        except ValueError:
            raise argparse.ArgumentTypeError(f"bad harmonics {text!r}: {item!r} is not a whole number") from None
    return _grid_argument(int, "harmonics", lambda n: n >= 1, "a whole number >= 1")(text)


def _modes(text: str) -> list[str]:
    """Any mode of either backend, in BLADE_MODES order; parse_args checks them against the chosen backend's."""
    modes = [m.strip() for m in text.split(",") if m.strip()]
    bad = [m for m in modes if m not in BLADE_MODES]
    if bad or not modes:
        raise argparse.ArgumentTypeError(f"bad modes {text!r}: choose from {', '.join(BLADE_MODES)}")
    return [m for m in BLADE_MODES if m in modes]


def _positive(kind: type, what: str):
    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{what} must be a number, not {text!r}") from None
        if not (math.isfinite(value) and value > 0):
            raise argparse.ArgumentTypeError(f"{what} must be > 0, not {text!r}")
        return value
    return parse


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        epilog="Lists: comma-separated numbers or inclusive ranges start:stop[:step], e.g. 150:220:5,206.",
    )
    parser.add_argument("--backend", choices=sorted(BACKENDS), default="device",
                        help="device: ImpedanceDevice.fmu under a prescribed pitch-horn motion; blade: RotorBlade.fmu "
                             "with the device (or the rigid link) under the blade's N/rev flap load "
                             "(default: %(default)s)")
    parser.add_argument("--fmu", type=Path, default=None,
                        help=f"the backend's FMU (default: {DEFAULT_FMU} or, for the blade, {DEFAULT_BLADE_FMU})")
    parser.add_argument("--speeds", type=_grid_argument(float, "speeds", lambda v: v > 0, "> 0"),
                        default=None, help=f"rotor speeds Omega, rad/s (default {DEFAULT_SPEEDS}; "
                                           f"blade {BLADE_GRID['speeds']})")
    parser.add_argument("--harmonics", type=_int_list, default=None,
                        help=f"excitation harmonics N, per rev (default {DEFAULT_HARMONICS})")
    parser.add_argument("--modes", type=_modes, default=None,
                        help=f"modes (default: all of the backend's: {', '.join(MODES)}; blade also rigid)")
    parser.add_argument("--capacities", type=_grid_argument(float, "capacities", lambda v: v >= 0, ">= 0"),
                        default=None, help=f"friction capacities F_max, N (default {DEFAULT_CAPACITIES}; "
                                           f"blade {BLADE_GRID['capacities']})")
    parser.add_argument("--amplitude", type=_positive(float, "--amplitude"), default=None,
                        help="device: pitch-horn amplitude, m (default: the FMU's excitation.amplitude); blade: "
                             f"the N/rev flap load aero.hh_amplitude, N/m at the tip (default {DEFAULT_BLADE_AMPLITUDE:g})")
    parser.add_argument("--periods", type=int, default=DEFAULT_PERIODS,
                        help="excitation periods in the fit window, >= 2 (default %(default)s)")
    parser.add_argument("--settle-tolerance", type=float, default=None,
                        help="start transient left when the window starts, in (0, 1): device, relative to the "
                             f"pitch-horn amplitude (default {DEFAULT_SETTLE_TOLERANCE:g}); blade, the lag mode's "
                             f"relative to its start (default {DEFAULT_BLADE_SETTLE_TOLERANCE:g})")
    parser.add_argument("--quick", action="store_true",
                        help=f"a tiny grid: speeds {QUICK['speeds']}, harmonics {QUICK['harmonics']}, "
                             f"capacities {QUICK['capacities']}; blade: speeds {BLADE_QUICK['speeds']}, harmonics "
                             f"{BLADE_QUICK['harmonics']}, capacities {BLADE_QUICK['capacities']} "
                             "(explicit grids still win)")
    parser.add_argument("--workers", type=int, default=min(os.cpu_count() or 1, 4),
                        help="LocalCluster workers; 0 runs the cases in this process without Dask (default %(default)s)")
    parser.add_argument("--threads-per-worker", type=int, default=1, help="(default %(default)s)")
    parser.add_argument("--threads", action="store_true",
                        help="LocalCluster workers as threads of this process instead of processes")
    parser.add_argument("--scheduler", default=None,
                        help="address of an existing Dask scheduler, e.g. tcp://host:8786 (then --workers is ignored)")
    parser.add_argument("--dashboard", default=None, metavar="ADDRESS",
                        help="LocalCluster dashboard address, e.g. :8787 (needs bokeh; default: a free port)")
    parser.add_argument("--nominal-speed", type=_positive(float, "--nominal-speed"), default=NOMINAL_ROTOR_SPEED,
                        help="rotor speed of the friction-capacity curves, rad/s (nearest in the grid; default %(default)s)")
    parser.add_argument("--out", type=Path, default=ROOT / "results", help="output folder (default: %(default)s)")
    parser.add_argument("--quiet", action="store_true", help="no line per finished case")
    return parser


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    parser = build_parser()
    args = parser.parse_args(argv)
    backend = BACKENDS[args.backend]
    grid = backend.quick if args.quick else backend.grid
    if args.fmu is None:
        args.fmu = backend.fmu
    if args.modes is None:
        args.modes = list(backend.modes)
    bad = [m for m in args.modes if m not in backend.modes]
    if bad:
        parser.error(f"--modes {','.join(bad)}: the {args.backend} backend has no such mode; choose from "
                     f"{', '.join(backend.modes)}")
    if args.settle_tolerance is None:
        args.settle_tolerance = backend.settle_tolerance
    if args.speeds is None:
        args.speeds = parse_number_list(grid["speeds"], float)
    if args.harmonics is None:
        args.harmonics = parse_number_list(grid["harmonics"], int)
    if args.capacities is None:
        args.capacities = parse_number_list(grid["capacities"], float)
    if args.periods < 2:
        parser.error(f"--periods must be at least 2 (the drift check compares two halves), not {args.periods}")
    if not 0 < args.settle_tolerance < 1:
        parser.error(f"--settle-tolerance must be in (0, 1), not {args.settle_tolerance}")
    if args.workers < 0:
        parser.error(f"--workers must be >= 0, not {args.workers}")
    if args.threads_per_worker < 1:
        parser.error(f"--threads-per-worker must be >= 1, not {args.threads_per_worker}")
    if args.scheduler is not None and "://" not in args.scheduler and ":" not in args.scheduler:
        parser.error(f"--scheduler {args.scheduler!r} is not an address such as tcp://host:8786")
    if not args.fmu.is_file():
        parser.error(f"--fmu {args.fmu} is missing: build it with `make fmu`")
    try:
        md = read_model_description(str(args.fmu))
    except Exception as e:
        parser.error(f"--fmu {args.fmu} is not a readable FMU: {e}")
    names = {v.name: v for v in md.modelVariables}
    missing = [n for n in backend.required if n not in names]
    if missing:
        parser.error(f"--fmu {args.fmu} lacks the variables of the {args.backend} backend {missing}")
    if args.amplitude is None:
        args.amplitude = (backend.default_amplitude if backend.default_amplitude is not None
                          else float(names[backend.amplitude_variable].start))
    for what, values, variable in backend.ranges(args):
        _check_range(parser, what, values, names[variable])
    return args


def _check_range(parser, what: str, values: Iterable[float], variable) -> None:
    declared = variable.declaredType
    low = variable.min if variable.min is not None else getattr(declared, "min", None)
    high = variable.max if variable.max is not None else getattr(declared, "max", None)
    for v in values:
        if (low is not None and v < float(low)) or (high is not None and v > float(high)):
            parser.error(f"{what} {v:g} is outside the FMU's range [{low}, {high}] of {variable.name}")


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    backend = BACKENDS[args.backend]
    source = FmuSource.from_path(args.fmu)
    cases = build_cases(args.speeds, args.harmonics, args.modes, args.capacities, args.amplitude, source,
                        args.periods, args.settle_tolerance, args.backend)
    runner = backend.runner
    print(f"{len(cases)} cases ({args.backend} backend, {args.fmu.name}): {len(args.speeds)} rotor speeds "
          f"{args.speeds[0]:g}-{args.speeds[-1]:g} rad/s x harmonics {args.harmonics} x modes {args.modes} x "
          f"capacities {args.capacities} N; {backend.amplitude_column} {args.amplitude:g}")
    print(backend.window_note(cases, args.fmu))
    args.out.mkdir(parents=True, exist_ok=True)

    try:
        if args.workers == 0 and not args.scheduler:
            print("running in this process (--workers 0)")
            result = run_sweep(cases, None, runner, None if args.quiet else print)
        else:
            with dask_client(args.workers, args.scheduler, args.threads_per_worker, not args.threads,
                             args.dashboard) as client:
                nthreads = client.nthreads()
                print(f"Dask: scheduler {client.scheduler.address}, {len(nthreads)} workers, "
                      f"{sum(nthreads.values())} threads")
                result = run_sweep(cases, client, runner, None if args.quiet else print)
    except OSError as e:
        sys.exit(f"could not reach the Dask scheduler {args.scheduler or '(local)'}: {e}")

    csv_path = args.out / backend.csv_name
    write_csv(result.rows, csv_path, backend.columns)
    print(f"wrote {csv_path} ({len(result.rows)} rows) in {result.wall_time_s:.1f} s wall time, "
          f"{sum(r['run_time_s'] for r in result.rows):.1f} s of case run time")
    if result.rows:
        for path in backend.plots(result.rows, args.fmu, args.out, args.nominal_speed):
            print(f"wrote {path}")
        for line in summary(result.rows, backend.ratio):
            print(line)
    if result.failures:
        print(f"{len(result.failures)} of {len(cases)} cases failed:", file=sys.stderr)
        for case, error in result.failures:
            print(f"  {case.label()}: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
