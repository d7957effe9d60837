//! The blade root's pitch (theory/kinematics.md §4, theory/structure.md §5): imposed by the
//! controls, held by a rigid pitch link from the swashplate to the horn, or by the impedance
//! control device in the link's place, whose root pitch is an unknown (theory/time_integration.md
//! §5); and the articulated hub's frame at the hinge motion (theory/kinematics.md §2).

use crate::blade::BladeState;
use crate::blade::element::{Drive, Frame};
use crate::blade::hub::{ArticulatedHub, HubGeometry, blade_frame};
use crate::blade::kinematics::FrameMotion;
use crate::blade::pitch_link::{HornHeightJet, PitchLinkGeometry};
use crate::device::{DeviceParameters, Swashplate};
use crate::numerics::dual::Real;

/// What holds the blade root's pitch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RootPitch {
    /// The controls' pitch, imposed (the hingeless hub, or an articulated one without a horn).
    Controls,
    /// A rigid pitch link: the root pitch follows the hinge angles and the swashplate.
    Link(PitchLinkGeometry),
    /// The impedance control device in place of the link: the root pitch is the third border
    /// unknown, after flap and lag.
    Device(DevicePitch),
}

impl RootPitch {
    /// The restraint of the articulated hub `hub` whose border unknowns start at `first`
    /// (the controls' pitch for the hingeless hub).
    pub fn of(hub: Option<&ArticulatedHub>, first: usize) -> Self {
        let Some(hub) = hub else {
            return Self::Controls;
        };
        if let Some((horn, parameters)) = hub.pitch_device() {
            return Self::Device(DevicePitch {
                horn,
                parameters,
                first,
            });
        }
        hub.pitch_link().map_or(Self::Controls, Self::Link)
    }

    /// How many border unknowns it adds to the hub's hinges (the device's root pitch: 1).
    pub fn unknowns(&self) -> usize {
        match self {
            Self::Device(_) => 1,
            Self::Controls | Self::Link(_) => 0,
        }
    }
}

/// The gradient and Hessian of the root pitch a rigid pitch link holds in the hinge angles
/// (flap, lag).
pub(super) type LinkSlopes = ([f64; 2], [[f64; 2]; 2]);

/// The impedance control device at the horn tip: the horn's geometry, the device's parameters
/// and where the border unknowns (flap, lag, root pitch) start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DevicePitch {
    pub horn: PitchLinkGeometry,
    pub parameters: DeviceParameters,
    /// The unknown of the flap hinge; lag and the root pitch follow.
    pub first: usize,
}

impl DevicePitch {
    /// The unknown of the root pitch.
    pub fn pitch_dof(&self) -> usize {
        self.first + 2
    }

    /// The horn tip's height `w` (m) and its rate `w'` (m/s) relative to the swashplate's rest
    /// (the device's base), and the height's jet, at the hinge and pitch motion of `q`, `qd`.
    /// The rest is [`swashplate_rest`](Self::swashplate_rest) of the control pitch `controls`:
    /// the device's positions are measured from it, so its support spring holds the collective.
    pub fn horn_motion(
        &self,
        controls: [f64; 3],
        q: &[f64],
        qd: &[f64],
    ) -> (f64, f64, HornHeightJet) {
        let i = self.first;
        let jet = self.horn.horn_height_jet(q[i], q[i + 1], q[i + 2]);
        let rate: f64 = (0..3).map(|k| jet.gradient[k] * qd[i + k]).sum();
        let (rest, rest_rate) = self.swashplate_rest(controls);
        (jet.height - rest, rate - rest_rate, jet)
    }

    /// The device's static force on the horn tip as the affine model `[f0, kw, cw]` of
    /// [`Drive::device_force`]: the swashplate on k1 and its support in series, `-k1 k_s / (k1 +
    /// k_s)` per metre of the tip above the rest (the actuating mass floats on k2 and carries
    /// nothing); zero without a support. An external swashplate held at the height
    /// `swashplate` (m) pulls through k1 alone: `k1 (swashplate - w)`.
    pub fn static_force(&self, swashplate: f64) -> [f64; 3] {
        let p = &self.parameters;
        if p.swashplate == Swashplate::External {
            [p.k1 * swashplate, -p.k1, 0.0]
        } else {
            [
                0.0,
                -p.k1 * p.support_stiffness / (p.k1 + p.support_stiffness),
                0.0,
            ]
        }
    }

    /// The swashplate's rest height and its rate (hub Z, m and m/s) for the control pitch
    /// `controls` (angle, rate, acceleration): the height of the horn tip at that pitch and zero
    /// hinge angles, where the servos hold the swashplate. Measuring the device from it leaves
    /// its springs' extensions and the friction law unchanged and puts the servos' rest in its
    /// support spring; the inertia of the rest's own acceleration on the device's masses
    /// (`m d^2 z_rest / dt^2`, zero for a constant collective) is left out. An external
    /// swashplate sets the pitch itself: the device measures from hub Z = 0.
    pub fn swashplate_rest(&self, controls: [f64; 3]) -> (f64, f64) {
        if self.parameters.swashplate == Swashplate::External {
            return (0.0, 0.0);
        }
        let rest = self.horn.swashplate_motion(controls);
        (rest.value, rest.rate)
    }

    /// The device's force on the horn tip at `state` (N, hub +Z), with the swashplate's rest at
    /// the control pitch `controls`; 0 for a state without the device's.
    pub fn force_on_blade(&self, state: &BladeState, controls: [f64; 3]) -> f64 {
        let Some(record) = &state.device else {
            return 0.0;
        };
        let (w, w_dot, _) = self.horn_motion(controls, &state.q, &state.qd);
        record.state.force_on_blade(&self.parameters, w, w_dot)
    }
}

impl RootPitch {
    /// The rigid pitch link (None without one).
    pub fn link(&self) -> Option<&PitchLinkGeometry> {
        match self {
            Self::Link(link) => Some(link),
            Self::Controls | Self::Device(_) => None,
        }
    }

    /// The impedance control device in place of the link (None without one).
    pub fn device(&self) -> Option<&DevicePitch> {
        match self {
            Self::Device(device) => Some(device),
            Self::Controls | Self::Link(_) => None,
        }
    }
}

/// Sets the drive's frame (and up direction) to the articulated hub's of chain `geometry` at
/// the hinge motion `beta`, `zeta` (angle, rate, acceleration), with gravity `gravity` (m/s^2)
/// along the shaft, and its pitch to what `pitch` holds (the device's: `theta`).
pub(super) fn set_hinged_frame(
    geometry: &HubGeometry,
    gravity: f64,
    pitch: &RootPitch,
    drive: &mut Drive,
    beta: [f64; 3],
    zeta: [f64; 3],
    theta: [f64; 3],
) {
    let b = blade_frame(geometry, drive.rotor[0], drive.rotor[1], beta, zeta);
    drive.frame = FrameMotion {
        omega: b.omega,
        alpha: b.alpha,
        velocity: b.velocity,
        acceleration: b.acceleration,
        gravity: b.up.scale(-gravity),
    };
    drive.up = b.up;
    match pitch {
        RootPitch::Controls => {}
        RootPitch::Link(link) => {
            let (pitch, _) = link_pitch(link, drive.controls, beta, zeta);
            drive.pitch = pitch;
        }
        RootPitch::Device(_) => drive.pitch = theta,
    }
}

/// The frame the elements see on the articulated hub of chain `geometry` at the hinge motion
/// `beta`, `zeta` (angle, rate, acceleration) in the unknowns' scalar, with gravity `gravity`
/// (m/s^2) along the shaft; the root pitch is what `pitch` holds (the device's: `theta`).
pub(super) fn hinged_frame<F: Real>(
    geometry: &HubGeometry,
    gravity: f64,
    pitch: &RootPitch,
    drive: &Drive,
    beta: [F; 3],
    zeta: [F; 3],
    theta: [F; 3],
) -> Frame<F> {
    let b = blade_frame(geometry, drive.rotor[0], drive.rotor[1], beta, zeta);
    let pitch = match pitch {
        RootPitch::Link(link) => link_pitch(link, drive.controls, beta, zeta).0,
        RootPitch::Device(_) => theta,
        RootPitch::Controls => drive.pitch.map(F::cst),
    };
    Frame {
        omega: b.omega,
        alpha: b.alpha,
        velocity: b.velocity,
        // Minus gravity, which is -g along the shaft.
        acceleration: b.acceleration.plus(b.up.scale(gravity)),
        pitch,
        downwash: b.up.scale(drive.downwash),
        hinges: Some(b.hinges),
    }
}

/// The root pitch (angle, rate, acceleration) the rigid pitch link holds at the hinge
/// motion `beta`, `zeta` for the control pitch `controls` (the swashplate height that gives
/// it at zero hinge angles), in the unknowns' scalar, and its gradient and Hessian in the
/// hinge angles. The values are exact; the dual parts carry the first derivatives of the
/// angle and rate and of the acceleration with respect to the hinge accelerations and rates
/// (its second-order dependence on the angles through the rates, a third derivative, is
/// left out: it vanishes at rest and only slows Newton a little). NaN when the link
/// cannot hold the pitch (beyond the horn's reach), which fails the step.
pub(super) fn link_pitch<F: Real>(
    link: &PitchLinkGeometry,
    controls: [f64; 3],
    beta: [F; 3],
    zeta: [F; 3],
) -> ([F; 3], LinkSlopes) {
    let swash = link.swashplate_motion(controls);
    let v = |a: [F; 3]| [a[0].value(), a[1].value(), a[2].value()];
    let (b, z) = (v(beta), v(zeta));
    let Ok(sol) = link.solve_pitch(b[0], z[0], swash.value) else {
        return ([F::cst(f64::NAN); 3], ([f64::NAN; 2], [[f64::NAN; 2]; 2]));
    };
    let g = sol.gradient;
    let xd = nalgebra::Vector3::new(b[1], z[1], swash.rate);
    let xdd = nalgebra::Vector3::new(b[2], z[2], swash.acceleration);
    let hxd = sol.hessian * xd;
    let theta = sol.theta;
    let theta_d = g.dot(&xd);
    let theta_dd = g.dot(&xdd) + xd.dot(&hxd);
    let d = |a: [F; 3], k: usize, v0: f64| a[k] - v0;
    let pitch = [
        d(beta, 0, b[0]) * g[0] + d(zeta, 0, z[0]) * g[1] + theta,
        d(beta, 1, b[1]) * g[0]
            + d(zeta, 1, z[1]) * g[1]
            + d(beta, 0, b[0]) * hxd[0]
            + d(zeta, 0, z[0]) * hxd[1]
            + theta_d,
        d(beta, 2, b[2]) * g[0]
            + d(zeta, 2, z[2]) * g[1]
            + d(beta, 1, b[1]) * (2.0 * hxd[0])
            + d(zeta, 1, z[1]) * (2.0 * hxd[1])
            + theta_dd,
    ];
    let h = sol.hessian;
    (
        pitch,
        (
            [g[0], g[1]],
            [[h[(0, 0)], h[(0, 1)]], [h[(1, 0)], h[(1, 1)]]],
        ),
    )
}
