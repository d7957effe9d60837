"""dist/RotorBlade.fmu with the impedance control device in place of the pitch link (issue 6): the device's
variables through fmpy, against the rigid link, its energy bookkeeping, and its refusals.

The Rust tests hold the coupling itself (src/blade/device_coupling_tests.rs: the stand-alone replay to round-off,
the stiff locked device against the rigid link, the energy balance, the state round trip). Here the same holds
through the FMU's variables, which is what users see. Tolerances are stated where they are used.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import FMI2_ERROR, ROOT
from test_rotor_blade_fmpy import (  # noqa: F401 (fixtures)
    _refusal,
    constant_speed,
    enum,
    rotor,
    rotor_fmu,
    rotor_model,
)

OMEGA = 206.0  # rad/s
COLLECTIVE = 0.1  # rad


def hover(model, **extra):
    return constant_speed(model, OMEGA, **{"hub.type": enum(model, "hub.type", "articulated"), "aero.enabled": True,
                                           "control.collective": COLLECTIVE, **extra})


def with_device(model, mode: str, **extra):
    return hover(model, **{"device.pitch_link": enum(model, "device.pitch_link", "device"),
                           "device.mode": enum(model, "device.mode", mode), **extra})


def test_a_stiff_locked_device_on_a_stiff_support_stands_for_the_rigid_link(rotor_model, rotor):
    """Hover at 0.1 rad: a locked device with 1e8 N/m springs on a 1e8 N/m support, from its steady state, gives
    the rigid link's root pitch, coning, lag and link force over 0.1 s. Bound: the springs' static compliance,
    the link force over k1 k_s / (k1 + k_s) and over dZ/dtheta ~ d: 2e-7 m / 0.1 m = 2e-6 rad at 10 N; three
    times that plus 1e-6 rad (the Newton tolerance's share) for the angles, 1e-4 of the force for the force.
    (Under an N/rev load the two differ more, by the device's masses riding on the horn and by the 1 ms step's
    resolution of the stiff pitch spring: that comparison is the Rust tests' and the demo's, not a bound here.)"""
    stiff = {"device.k1": 1e8, "device.k2": 1e8, "device.support_stiffness": 1e8, "device.c1": 500.0,
             "device.c2": 500.0, "device.support_damping": 500.0, "device.friction_capacity": 1e12}
    names = ["root.pitch", "hinge.flap", "hinge.lag", "pitch_link.force"]
    runs = []
    for start in (hover(rotor_model), with_device(rotor_model, "locked", **stiff)):
        s = rotor("stiff")
        s.initialize(start)
        runs.append(s.run([1e-3] * 100, names)[1])
    rigid, device = runs
    force = np.max(np.abs(rigid[:, 3]))
    compliance = force / (1e8 * 1e8 / 2e8) / rotor_model.start("hub.pitch_horn_length")
    tol = 3.0 * compliance + 1e-6
    diff = np.max(np.abs(rigid - device), axis=0)
    print(f"largest differences: pitch {diff[0]:.2e} rad, flap {diff[1]:.2e} rad, lag {diff[2]:.2e} rad, "
          f"force {diff[3]:.2e} N of {force:.2f} N; tolerance {tol:.2e} rad")
    assert force > 5.0, "the link must carry a load"
    assert rigid[-1, 0] > 0.05, "the collective must hold"
    assert max(diff[:3]) <= tol
    assert diff[3] <= 1e-4 * force


@pytest.mark.parametrize("mode", ["unlocked", "locked", "switched"])
def test_the_device_books_its_energy_and_holds_the_collective(rotor_model, rotor, mode):
    """Each device mode on the default device with a support spring, 4/rev excitation, 0.3 s: the work the
    device does on the blade is minus what the horn does on the device, which its stored energy and its
    dissipation take: -device.work_on_blade = stored energy change + device.dissipated_energy, within 1% of
    the work (the device integrates its energy exactly; 1% is the issue's bound). The support holds the
    collective: the mean root pitch within 5% of the rigid link's. Friction dissipates only where the contact
    can slip: positive in switched mode, zero unlocked."""
    start = with_device(rotor_model, mode, **{"aero.hh_amplitude": 2000.0, "aero.hh_harmonic": 4,
                                             "device.support_stiffness": 2.75e5, "device.support_damping": 20.0,
                                             "device.friction_capacity": 6.0})
    s = rotor(f"energy_{mode}")
    s.initialize(start)
    names = ["device.work_on_blade", "device.stored_energy", "device.dissipated_energy",
             "device.friction_dissipated_energy", "root.pitch"]
    e0 = s.get_reals(names)
    _, rows = s.run([1e-3] * 300, names)
    work, stored, dissipated, friction = -rows[-1, 0], rows[-1, 1] - e0[1], rows[-1, 2], rows[-1, 3]
    imbalance = work - stored - dissipated
    print(f"{mode}: work on the device {work:.4e} J, stored {stored:.3e} J, dissipated {dissipated:.4e} J "
          f"(friction {friction:.3e} J), imbalance {imbalance:.2e} J; mean pitch {np.mean(rows[:, 4]):.4f} rad")
    assert work > 0.0 and np.all(np.isfinite(rows))
    assert abs(imbalance) <= 0.01 * work
    rigid = rotor("rigid")
    rigid.initialize(hover(rotor_model, **{"aero.hh_amplitude": 2000.0, "aero.hh_harmonic": 4}))
    _, r = rigid.run([1e-3] * 300, ["root.pitch"])
    assert np.mean(rows[:, 4]) == pytest.approx(np.mean(r[:, 0]), rel=0.05)
    if mode == "switched":
        assert friction > 0.0
    if mode == "unlocked":
        assert friction == 0.0


def test_the_device_needs_the_articulated_hub(rotor_model, rotor):
    """device.pitch_link = device on the hingeless hub: fmi2Error at initialization, naming the variable."""
    s = rotor("hingeless_device")
    s.fmu.setupExperiment(startTime=0.0)
    refused = None
    try:
        s.set({"device.pitch_link": enum(rotor_model, "device.pitch_link", "device")})
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
    except FMICallException as e:
        refused = e
    text = _refusal(s, "device.pitch_link", refused, "device")
    assert "articulated" in text and refused.status == FMI2_ERROR


def test_a_bad_device_parameter_is_refused_with_its_name(rotor_model, rotor):
    """A negative support spring with the device in place: fmi2Error naming device.support_stiffness."""
    s = rotor("bad_support")
    s.fmu.setupExperiment(startTime=0.0)
    refused = None
    try:
        s.set(with_device(rotor_model, "switched", **{"device.support_stiffness": -1.0}))
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
    except FMICallException as e:
        refused = e
    _refusal(s, "device.support_stiffness", refused, -1.0)
    assert math.isfinite(rotor_model.start("device.support_stiffness"))


def test_a_chattering_switched_device_does_not_fail_the_step(rotor_fmu):
    """examples/device_hover.py's switched case on a 1e5 N/m support with a 10 N friction capacity at 1 ms
    steps, whose contact events fall inside most steps: the device's force fit straddled an event in one of its
    one-sided differences and Newton diverged on that jump, so at 0.81 s fmi2DoStep returned fmi2Discard even
    with the step halved five times. It now runs to 1 s with finite outputs and the contact slipping."""
    import sys

    sys.path.insert(0, str(ROOT / "examples"))
    import device_hover

    model = device_hover.Model(rotor_fmu)
    extra = {"device.support_stiffness": 1e5, "device.friction_capacity": 10.0, "solver.step": 1e-3}
    values = device_hover.start_values(model, "switched", 4, 2000.0, extra)
    s = device_hover.simulate(rotor_fmu, model, values, 1.0, 1e-3)
    assert all(np.all(np.isfinite(v)) for v in s.values())
    assert s["time"][-1] == pytest.approx(1.0)
    assert s["device.friction_dissipated_energy"][-1] > 0.0, "the contact should slip and dissipate"


def test_the_switched_device_transmits_the_least_n_rev_load_to_the_servos(rotor_fmu):
    """The issue's claim, at examples/device_hover.py's condition (the seed's hover, 206 rad/s and 0.1 rad
    collective, a 6/rev flap load of 2000 N/m (x/R)^2; the device on a 1e6 N/m support with a 2.5 N friction
    capacity; 0.125 ms steps; the fit over whole revolutions from 0.5 to 1 s): the switched device's N/rev servo
    load is below the rigid link's and both passive modes' by a margin. Measured 50.4% below the best other
    mode (unlocked): 3.33 N against 6.72 (unlocked), 7.37 (locked), 8.97 N (rigid). It stayed 42-53% when the
    friction capacity went x0.8 or x1.25, the step 0.25 or 0.0625 ms, the window 0.8-1.5 s, or the load's phase
    0-4.5 rad (README). Asserted: at least 30% below, and friction energy dissipated in switched mode."""
    import sys

    sys.path.insert(0, str(ROOT / "examples"))
    import device_hover

    model = device_hover.Model(rotor_fmu)
    rows, _ = device_hover.compare_modes(rotor_fmu, model, device_hover.HARMONIC, device_hover.AMPLITUDE, {},
                                         1.0, 0.5, device_hover.STEP)
    load = {r["mode"]: r["servo_load_n"] for r in rows}
    best_other = min(load[m] for m in ("rigid", "unlocked", "locked"))
    print(f"N/rev servo loads {load}; switched {1 - load['switched'] / best_other:.1%} below the best other")
    assert load["switched"] <= 0.7 * best_other
    switched = next(r for r in rows if r["mode"] == "switched")
    assert switched["friction_energy_per_rev_j"] > 0.0
    assert 0.0 < switched["engaged_fraction"] < 1.0, "the law must switch the contact"
