"""dist/RotorBlade.fmu's articulated hub with its rigid pitch link (issue 5): the link keeps the pitch horn's
tip on the swashplate while the blade cones (the pitch-flap coupling pitches it down), and the link force holds
the blade's moment about the pitch axis.

The geometry comes from the FMU's start values: flap hinge E*, lag hinge F beyond it, pitch bearing and horn L
beyond that, horn length d toward the leading edge. Tolerances are stated where they are used.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from test_rotor_blade_fmpy import (  # noqa: F401 (fixtures)
    constant_speed,
    enum,
    rotor,
    rotor_fmu,
    rotor_model,
)

OMEGA = 206.0  # rad/s, the seed's speed


def articulated(model, **extra):
    return constant_speed(model, OMEGA, **{"hub.type": enum(model, "hub.type", "articulated"), **extra})


def test_the_link_keeps_the_horn_on_the_swashplate_while_the_blade_cones(rotor_model, rotor):
    """In hover at 0.1 rad collective the blade cones (and lags back under the drag); the rigid link keeps the
    pitch horn's tip at the swashplate's height d sin(theta_c), so the root pitch drops below the collective.

    Two checks, both independent of the FMU's own link code: the horn tip's height, from the chain written out
    in src/blade/pitch_link.rs (Z = sin b (F + L cos z) + d (sin t cos b - cos t sin b sin z)), at the FMU's
    hinge angles and root pitch equals d sin(theta_c) to 1e-12 m (round-off of the closed-form solve); and the
    expansion of that constraint in small angles, theta_c - theta = (F + L) beta / (d cos theta) - beta zeta
    (tan delta3 times the coning, and the coning-lag term), holds within 1 % (the terms left out are of third
    order, (theta_c - theta)^2 tan(theta) / 2 and beta^3 (F + L) / (6 d), both under 0.1 % here)."""
    theta_c = 0.1
    s = rotor("link_coning")
    s.initialize(articulated(rotor_model, **{"aero.enabled": True, "control.collective": theta_c}))
    s.run([1e-3] * 50, ["hinge.flap"])
    beta0, zeta0, theta, horn, force = s.get(
        ["hinge.flap", "hinge.lag", "root.pitch", "pitch_horn.displacement", "pitch_link.force"])
    d = rotor_model.start("hub.pitch_horn_length")
    f, l = rotor_model.start("hub.lag_hinge_offset"), rotor_model.start("hub.pitch_link_offset")
    print(f"coning {beta0:.5f} rad, lag {zeta0:.2e} rad, root pitch {theta:.5f} rad, horn {horn:.6e} m, "
          f"link force {force:.3f} N")
    assert beta0 > 0.01, f"coning {beta0} rad: the blade should cone in hover"
    z_tip = (math.sin(beta0) * (f + l * math.cos(zeta0))
             + d * (math.sin(theta) * math.cos(beta0) - math.cos(theta) * math.sin(beta0) * math.sin(zeta0)))
    assert abs(z_tip - d * math.sin(theta_c)) < 1e-12, f"the horn tip is {z_tip - d * math.sin(theta_c)} m off"
    assert abs(horn - d * math.sin(theta_c)) < 1e-12, "pitch_horn.displacement is not the horn tip's height"
    assert theta < theta_c, "flapping up must pitch the blade down (positive delta3)"
    expansion = (f + l) * beta0 / (d * math.cos(theta)) - beta0 * zeta0
    assert (theta_c - theta) == pytest.approx(expansion, rel=0.01)

def test_the_link_force_holds_a_pitching_moment(rotor_model, rotor):
    """A uniform nose-up pitching moment M' along the blade (station[k].load_pitch), no aerodynamics, zero
    collective, from the steady state: the link holds the loads' moment about the pitch axis with its arm
    d cos theta. That moment is M' R less the propeller moment of the twisted sections, m Omega^2 (k_m2^2 -
    k_m1^2) sin(theta + phi) cos(theta + phi) per unit length (phi the elastic twist, from the station outputs;
    about 1.5 % of M' R here), so pitch_link.force = (M' R - propeller) / (d cos theta) on the swashplate
    (upward: the leading-edge horn is held down). Within 0.2 %: the propeller integral by the trapezoid rule
    over the 11 stations (error ~ 1 % of a 1.5 % term), the coning's change of the arm (second order, the
    blade barely flaps without aerodynamics)."""
    m_pitch = 0.5  # N m/m
    s = rotor("link_force")
    start = articulated(rotor_model, **{f"station[{k}].load_pitch": m_pitch for k in range(1, 12)})
    s.initialize(start)
    s.run([1e-3] * 20, ["hinge.flap"])
    force, theta = s.get(["pitch_link.force", "root.pitch"])
    twist = np.array(s.get([f"station[{k}].twist" for k in range(1, 12)]))
    length = rotor_model.start("blade.length")
    x = np.linspace(0.0, length, 11)  # the stations are at x/R = (k - 1) / 10
    d = rotor_model.start("hub.pitch_horn_length")
    stiffening = (rotor_model.start("blade.mass_per_length") * OMEGA**2
                  * (rotor_model.start("blade.k_m2_sq") - rotor_model.start("blade.k_m1_sq")))
    pitch = theta + twist
    propeller = stiffening * float(np.trapezoid(np.sin(pitch) * np.cos(pitch), x))
    expected = (m_pitch * length - propeller) / (d * math.cos(theta))
    print(f"pitch_link.force {force:.5f} N, (M' R - propeller) / (d cos theta) = {expected:.5f} N "
          f"(propeller {propeller:.2e} N m, theta {theta:.3e} rad)")
    assert propeller > 0.005 * m_pitch * length, "the twist should be large enough to test the propeller term"
    assert force == pytest.approx(expected, rel=0.002)

def test_without_a_horn_the_root_pitch_is_the_collective(rotor_model, rotor):
    """hub.pitch_horn_length = 0: no link, no coupling: the root pitch is the control pitch whatever the coning,
    and the link outputs are zero."""
    s = rotor("no_link")
    s.initialize(articulated(rotor_model, **{"aero.enabled": True, "control.collective": 0.1,
                                             "hub.pitch_horn_length": 0.0}))
    s.run([1e-3] * 20, ["hinge.flap"])
    beta0, theta, horn, force = s.get(["hinge.flap", "root.pitch", "pitch_horn.displacement", "pitch_link.force"])
    assert beta0 > 0.01
    assert theta == 0.1 and horn == 0.0 and force == 0.0
