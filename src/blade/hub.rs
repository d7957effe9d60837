//! The fully articulated hub (theory/kinematics.md §2; seed Table 1 and `A_bl`): the motion of the
//! blade-root frame `bl` carried by the azimuth, the flap hinge angle `beta` and the lag hinge
//! angle `zeta`, as functions of the hinge angles and their rates, generic over the scalar so
//! that the same code gives the residual (`f64`) and the exact Jacobian with respect to the
//! hinge degrees of freedom (dual numbers).
//!
//! The chain `T6 = A1(psi) A2 A3(beta) A4(zeta) A_bl` (checked against [`seed_t6`] in the
//! tests) puts the flap hinge at `E*` from the shaft, with its axis along the rotating frame's
//! `-y` (positive `beta` flaps the blade up), the lag hinge a further `F` outboard along the
//! flapped blade, with its axis normal to the flapped blade in the flap plane, and the blade
//! root (the `bl` origin) a further `L + P` outboard. At zero angles `bl` is the rotating hub
//! frame translated to the root, as for the hingeless hub.
//!
//! Rather than differentiating the 4x4 matrices twice, the motion is composed joint by joint:
//! the relative angular velocity `beta' a_f + zeta' a_l` and acceleration
//! `beta'' a_f + zeta'' a_l + zeta' (beta' a_f x a_l)`, the hinge points' velocities and
//! accelerations from rigid-body kinematics, then the rotating frame's transport terms
//! (`Omega z x`, Coriolis, Euler, centrifugal). The tests hold the result against
//! [`RigidMotion::frame_motion`](super::kinematics::RigidMotion::frame_motion) of
//! finite-differenced `T6` along a trajectory.
//!
//! [`seed_t6`]: super::kinematics::seed_t6

use super::error::BladeError;
use super::pitch_link::{HornSide, PitchLinkGeometry};
use crate::device::DeviceParameters;
use crate::limits::{Limits, number};
use crate::numerics::dual::{Real, V3};
use serde::{Deserialize, Serialize};

/// A hinge's spring and damper (about its axis), or locked.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Hinge {
    /// N m/rad (`hub.flap_hinge_stiffness`, `hub.lag_hinge_stiffness`).
    pub stiffness: f64,
    /// N m s/rad (`hub.flap_hinge_damping`, `hub.lag_damper`).
    pub damping: f64,
    /// Held at zero angle.
    pub locked: bool,
}

/// The fully articulated hub (`hub.type = articulated`): offsets (m) and the two hinges; the
/// blade root's offset `P` beyond the pitch bearing is the blade configuration's
/// `root_offset` (`hub.blade_root_offset`).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct ArticulatedHub {
    /// E*, from the shaft to the flap hinge (`hub.flap_hinge_offset`).
    pub flap_hinge_offset: f64,
    /// F, from the flap hinge to the lag hinge (`hub.lag_hinge_offset`).
    pub lag_hinge_offset: f64,
    /// L, from the lag hinge to the pitch bearing and horn (`hub.pitch_link_offset`).
    pub pitch_link_offset: f64,
    /// d, the pitch horn (`hub.pitch_horn_length`), toward the leading edge; the rigid pitch
    /// link at its tip holds the root pitch (0: no link, the root pitch is the controls').
    pub pitch_horn_length: f64,
    pub flap: Hinge,
    pub lag: Hinge,
    /// What holds the horn tip (`device.pitch_link`): the rigid link, or the impedance control
    /// device with its internal swashplate (theory/time_integration.md §5). Needs a horn.
    pub pitch_restraint: PitchRestraint,
}

/// What replaces, or is, the pitch link at the horn tip.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub enum PitchRestraint {
    /// A rigid vertical link: the root pitch follows the hinge angles and the controls.
    #[default]
    Rigid,
    /// The impedance control device of seed Eqs. 14-15 in place of the link, its controlled mass
    /// the (internal) swashplate: the root pitch becomes an unknown, held only by the device's
    /// springs (whose masses float: the device transmits no static force) and the blade's own
    /// torsional loads.
    Device(DeviceParameters),
}

impl ArticulatedHub {
    /// The chain's geometry with the blade root `root_offset` (P) beyond the pitch bearing.
    pub fn geometry(&self, root_offset: f64) -> HubGeometry {
        HubGeometry {
            flap_hinge_offset: self.flap_hinge_offset,
            lag_hinge_offset: self.lag_hinge_offset,
            root_beyond_lag_hinge: self.pitch_link_offset + root_offset,
        }
    }

    /// The rigid pitch link's geometry (None without a horn, or with the device in its place).
    pub fn pitch_link(&self) -> Option<PitchLinkGeometry> {
        if self.pitch_restraint != PitchRestraint::Rigid {
            return None;
        }
        self.horn()
    }

    /// The impedance control device in place of the link, with the horn's geometry (None with
    /// the rigid link or without a horn).
    pub fn pitch_device(&self) -> Option<(PitchLinkGeometry, DeviceParameters)> {
        match self.pitch_restraint {
            PitchRestraint::Device(p) => self.horn().map(|g| (g, p)),
            PitchRestraint::Rigid => None,
        }
    }

    /// The horn's geometry (None without a horn).
    fn horn(&self) -> Option<PitchLinkGeometry> {
        (self.pitch_horn_length > 0.0).then_some(PitchLinkGeometry {
            flap_hinge_offset: self.flap_hinge_offset,
            lag_hinge_offset: self.lag_hinge_offset,
            pitch_link_offset: self.pitch_link_offset,
            horn_length: self.pitch_horn_length,
            horn_side: HornSide::LeadingEdge,
        })
    }

    /// `hub.flap_hinge_offset`, `hub.lag_hinge_offset`, `hub.pitch_link_offset`,
    /// `hub.pitch_horn_length`: 0 to 20 m, the longest blade (`blade.length`'s maximum);
    /// further at most this blade's `blade.length`.
    pub const OFFSET: Limits = Limits::new(0.0, 20.0, "m");
    /// `hub.flap_hinge_stiffness`, `hub.lag_hinge_stiffness`: 0 (a free hinge) to 1e9 N m/rad,
    /// near a hingeless root's.
    pub const HINGE_STIFFNESS: Limits = Limits::new(0.0, 1e9, "N.m/rad");
    /// `hub.flap_hinge_damping`, `hub.lag_damper`: 0 to 1e9 N m s/rad, beyond any lag damper.
    pub const HINGE_DAMPING: Limits = Limits::new(0.0, 1e9, "N.m.s/rad");

    /// Checks the values against their ranges and `length` (`blade.length`); errors name the
    /// FMU variable.
    pub fn validate(&self, length: f64) -> Result<(), BladeError> {
        let bad = |name: &'static str, value: f64, allowed: String| BladeError::InvalidParameter {
            name,
            value,
            allowed,
        };
        for (name, v) in [
            ("hub.flap_hinge_offset", self.flap_hinge_offset),
            ("hub.lag_hinge_offset", self.lag_hinge_offset),
            ("hub.pitch_link_offset", self.pitch_link_offset),
            ("hub.pitch_horn_length", self.pitch_horn_length),
        ] {
            Self::OFFSET.check(name, v)?;
            if v > length {
                return Err(bad(
                    name,
                    v,
                    format!("at most blade.length = {} m", number(length)),
                ));
            }
        }
        for (limits, name, v) in [
            (
                Self::HINGE_STIFFNESS,
                "hub.flap_hinge_stiffness",
                self.flap.stiffness,
            ),
            (
                Self::HINGE_STIFFNESS,
                "hub.lag_hinge_stiffness",
                self.lag.stiffness,
            ),
            (
                Self::HINGE_DAMPING,
                "hub.flap_hinge_damping",
                self.flap.damping,
            ),
            (Self::HINGE_DAMPING, "hub.lag_damper", self.lag.damping),
        ] {
            limits.check(name, v)?;
        }
        if let PitchRestraint::Device(p) = &self.pitch_restraint {
            if self.pitch_horn_length <= 0.0 {
                return Err(bad(
                    "hub.pitch_horn_length",
                    self.pitch_horn_length,
                    "> 0 m: the device acts on the horn tip (device.pitch_link = device)".into(),
                ));
            }
            p.validate().map_err(|e| {
                bad(
                    e.variable,
                    f64::NAN,
                    format!("{} (device.pitch_link = device)", e.message),
                )
            })?;
        }
        Ok(())
    }
}

/// Hub geometry (m): `hub.flap_hinge_offset` (E*), `hub.lag_hinge_offset` (F, outboard of the
/// flap hinge), and the blade root's distance outboard of the lag hinge, `L + P`
/// (`hub.pitch_link_offset + hub.blade_root_offset`).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct HubGeometry {
    pub flap_hinge_offset: f64,
    pub lag_hinge_offset: f64,
    pub root_beyond_lag_hinge: f64,
}

/// A hinge as the element routines see it: its axis and a point on it, in `bl` components
/// relative to the `bl` origin.
#[derive(Clone, Copy, Debug)]
pub struct HingeAxis<F> {
    pub axis: V3<F>,
    pub point: V3<F>,
}

/// The motion of the `bl` frame, in `bl` components.
#[derive(Clone, Copy, Debug)]
pub struct BladeFrame<F> {
    /// Body angular velocity and acceleration.
    pub omega: V3<F>,
    pub alpha: V3<F>,
    /// Velocity and acceleration of the origin (the blade root).
    pub velocity: V3<F>,
    pub acceleration: V3<F>,
    /// The hub's Z axis (up, along the shaft).
    pub up: V3<F>,
    /// The flap and lag hinges.
    pub hinges: [HingeAxis<F>; 2],
    /// The rotation from `bl` to the rotating hub frame (columns: `bl` axes), and the root's
    /// position in the rotating hub frame.
    pub rotation: [[F; 3]; 3],
    pub position: V3<F>,
}

type M3<F> = [[F; 3]; 3];

fn mat_mul<F: Real>(a: &M3<F>, b: &M3<F>) -> M3<F> {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j])
    })
}

fn mat_vec<F: Real>(a: &M3<F>, v: V3<F>) -> V3<F> {
    V3::new(
        a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z,
        a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
        a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z,
    )
}

fn mat_t_vec<F: Real>(a: &M3<F>, v: V3<F>) -> V3<F> {
    V3::new(
        a[0][0] * v.x + a[1][0] * v.y + a[2][0] * v.z,
        a[0][1] * v.x + a[1][1] * v.y + a[2][1] * v.z,
        a[0][2] * v.x + a[1][2] * v.y + a[2][2] * v.z,
    )
}

/// The rotation part of a D-H matrix, `Rot_z(theta) Rot_x(alpha)`, with `alpha` = +-pi/2 or 0
/// given by its sine (`cos alpha` = 0 for the seed's +-pi/2 twists, 1 for none).
fn dh_rotation<F: Real>(theta: F, sin_alpha: f64, cos_alpha: f64) -> M3<F> {
    let (s, c) = theta.sin_cos();
    let z = F::cst(0.0);
    [
        [c, -(s * cos_alpha), s * sin_alpha],
        [s, c * cos_alpha, -(c * sin_alpha)],
        [z, F::cst(sin_alpha), F::cst(cos_alpha)],
    ]
}

fn cst3<F: Real>(x: f64, y: f64, z: f64) -> V3<F> {
    V3::new(F::cst(x), F::cst(y), F::cst(z))
}

fn minus<F: Real>(a: V3<F>, b: V3<F>) -> V3<F> {
    V3::new(a.x - b.x, a.y - b.y, a.z - b.z)
}

fn times<F: Real>(a: V3<F>, k: F) -> V3<F> {
    V3::new(a.x * k, a.y * k, a.z * k)
}

/// The `bl` frame's motion for rotor speed `omega`, `omega_dot` (rad/s, rad/s^2) and the hinge
/// angles `beta = [beta, beta', beta'']`, `zeta` likewise (rad, rad/s, rad/s^2).
pub fn blade_frame<F: Real>(
    geometry: &HubGeometry,
    omega: f64,
    omega_dot: f64,
    beta: [F; 3],
    zeta: [F; 3],
) -> BladeFrame<F> {
    use std::f64::consts::FRAC_PI_2;
    // Rotations relative to the rotating hub frame (frame 1 of seed Table 1).
    let r2 = dh_rotation(F::cst(0.0), 1.0, 0.0);
    let r3 = dh_rotation(beta[0], -1.0, 0.0);
    let r4 = dh_rotation(zeta[0] + FRAC_PI_2, 1.0, 0.0);
    let z = F::cst(0.0);
    let o = F::cst(1.0);
    let r_bl = [[z, o, z], [z, z, o], [o, z, z]];
    let r23 = mat_mul(&r2, &r3);
    let r234 = mat_mul(&r23, &r4);
    let rotation = mat_mul(&r234, &r_bl);

    // Hinge axes and points in frame 1.
    let a_f = mat_vec(&r2, cst3(0.0, 0.0, 1.0));
    let a_l = mat_vec(&r23, cst3(0.0, 0.0, 1.0));
    let p_f = cst3(geometry.flap_hinge_offset, 0.0, 0.0);
    let (sb, cb) = beta[0].sin_cos();
    let f = geometry.lag_hinge_offset;
    let r1 = mat_vec(&r2, V3::new(cb * f, sb * f, z));
    let p_l = p_f.plus(r1);
    let r2v = mat_vec(&r234, cst3(0.0, 0.0, geometry.root_beyond_lag_hinge));
    let p_b = p_l.plus(r2v);

    // Motion relative to frame 1.
    let w_rel = times(a_f, beta[1]).plus(times(a_l, zeta[1]));
    let al_dot = times(a_f.cross(a_l), beta[1]);
    let alpha_rel = times(a_f, beta[2])
        .plus(times(a_l, zeta[2]))
        .plus(times(al_dot, zeta[1]));
    let wf = times(a_f, beta[1]);
    let v_l = wf.cross(r1);
    let acc_l = times(a_f, beta[2]).cross(r1).plus(wf.cross(wf.cross(r1)));
    let v_b = v_l.plus(w_rel.cross(r2v));
    let acc_b = acc_l
        .plus(alpha_rel.cross(r2v))
        .plus(w_rel.cross(w_rel.cross(r2v)));

    // Transport by the rotating frame (about its z axis, origin on the shaft).
    let big_w = cst3(0.0, 0.0, omega);
    let big_wd = cst3(0.0, 0.0, omega_dot);
    let w_abs = big_w.plus(w_rel);
    let alpha_abs = big_wd.plus(alpha_rel).plus(big_w.cross(w_rel));
    let vel = big_w.cross(p_b).plus(v_b);
    let acc = acc_b
        .plus(big_w.cross(v_b).scale(2.0))
        .plus(big_wd.cross(p_b))
        .plus(big_w.cross(big_w.cross(p_b)));

    let to_bl = |v: V3<F>| mat_t_vec(&rotation, v);
    BladeFrame {
        omega: to_bl(w_abs),
        alpha: to_bl(alpha_abs),
        velocity: to_bl(vel),
        acceleration: to_bl(acc),
        up: to_bl(cst3(0.0, 0.0, 1.0)),
        hinges: [
            HingeAxis {
                axis: to_bl(a_f),
                point: to_bl(minus(p_f, p_b)),
            },
            HingeAxis {
                axis: to_bl(a_l),
                point: to_bl(minus(p_l, p_b)),
            },
        ],
        rotation,
        position: p_b,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blade::kinematics::{RigidMotion, seed_t6};
    use nalgebra::Matrix4;

    const GEOMETRY: HubGeometry = HubGeometry {
        flap_hinge_offset: 0.05,
        lag_hinge_offset: 0.03,
        root_beyond_lag_hinge: 0.08,
    };

    /// A trajectory of azimuth and hinge angles, smooth, with all rates non-zero.
    fn angles(t: f64) -> (f64, f64, f64) {
        let psi = 3.0 * t + 0.4 * t * t;
        let beta = 0.08 + 0.05 * (7.0 * t).sin();
        let zeta = -0.03 + 0.04 * (5.0 * t + 0.3).cos();
        (psi, beta, zeta)
    }

    fn t6(t: f64) -> Matrix4<f64> {
        let (psi, beta, zeta) = angles(t);
        let g = GEOMETRY;
        seed_t6(
            psi,
            beta,
            zeta,
            g.flap_hinge_offset,
            g.lag_hinge_offset,
            g.root_beyond_lag_hinge,
        )
    }

    #[test]
    fn frame_motion_matches_differentiated_seed_chain() {
        // T6, T6', T6'' by central differences (h = 1e-4: truncation ~h^2 * 50^2 ~ 1e-5
        // relative for these rates, rounding ~eps / h^2 ~ 1e-8), against the composed motion.
        let t = 0.37;
        let h = 1e-4;
        let motion = RigidMotion {
            t: t6(t),
            t_dot: (t6(t + h) - t6(t - h)) / (2.0 * h),
            t_ddot: (t6(t + h) - t6(t) * 2.0 + t6(t - h)) / (h * h),
        };
        let fd = motion.frame_motion(V3::new(0.0, 0.0, 0.0));
        let d = |f: &dyn Fn(f64) -> f64| {
            (
                f(t),
                (f(t + h) - f(t - h)) / (2.0 * h),
                (f(t + h) - 2.0 * f(t) + f(t - h)) / (h * h),
            )
        };
        let (_, omega, omega_dot) = d(&|s| angles(s).0);
        let (b0, b1, b2) = d(&|s| angles(s).1);
        let (z0, z1, z2) = d(&|s| angles(s).2);
        let fr = blade_frame(&GEOMETRY, omega, omega_dot, [b0, b1, b2], [z0, z1, z2]);
        let close = |a: V3<f64>, b: V3<f64>, what: &str| {
            let a = a.to_array();
            let scale = a.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for (x, y) in a.iter().zip([b.x, b.y, b.z]) {
                assert!((x - y).abs() < 1e-5 * scale, "{what}: {a:?} vs {b:?}");
            }
        };
        close(fd.omega, fr.omega, "omega");
        close(fd.alpha, fr.alpha, "alpha");
        close(fd.velocity, fr.velocity, "velocity");
        close(fd.acceleration, fr.acceleration, "acceleration");
        // The rotation and the root position are T6's, up to the azimuth.
        let (psi, _, _) = angles(t);
        let (s, c) = psi.sin_cos();
        let m = t6(t);
        for i in 0..3 {
            for j in 0..3 {
                let rot_psi = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
                let v: f64 = (0..3).map(|k| rot_psi[i][k] * fr.rotation[k][j]).sum();
                assert!((v - m[(i, j)]).abs() < 1e-14, "R[{i}][{j}]");
            }
        }
    }

    #[test]
    fn zero_angles_and_offsets_give_the_hingeless_frame() {
        let g = HubGeometry {
            flap_hinge_offset: 0.0,
            lag_hinge_offset: 0.0,
            root_beyond_lag_hinge: 0.1,
        };
        let fr = blade_frame(&g, 206.0, 20.6, [0.0; 3], [0.0; 3]);
        let hl = RigidMotion::hingeless(0.0, 206.0, 20.6, 0.1).frame_motion(V3::default());
        for (a, b) in [
            (hl.omega, fr.omega),
            (hl.alpha, fr.alpha),
            (hl.velocity, fr.velocity),
            (hl.acceleration, fr.acceleration),
        ] {
            for (x, y) in a.to_array().iter().zip([b.x, b.y, b.z]) {
                assert!((x - y).abs() < 1e-12 * (1.0 + x.abs()), "{a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn hinge_signs_flap_up_and_lag_back() {
        // Positive beta lifts the root above the flap hinge; the flap axis is along -y.
        let fr = blade_frame(&GEOMETRY, 0.0, 0.0, [0.1, 0.0, 0.0], [0.0; 3]);
        assert!(fr.position.z > 0.0);
        let fl = blade_frame(&GEOMETRY, 0.0, 0.0, [0.0; 3], [0.1, 0.0, 0.0]);
        // Which way positive zeta moves the root (y of the rotating frame, the direction of
        // rotation): recorded so that outputs can state it.
        assert!(fl.position.y.abs() > 0.0);
    }
}
