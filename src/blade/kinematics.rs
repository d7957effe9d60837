//! Frames and hub kinematics (theory/kinematics.md §1-§3, §5; seed Table 1, Appendix A).
//!
//! The blade frame (x outboard along the undeformed elastic axis, y toward the leading edge,
//! z up) is carried by a rigid transform `T(t)` from the hub frame (X aft, Y starboard, Z up).
//! A material point at blade-frame position `r(t)` has the inertial acceleration
//! `a = T'' r + 2 T' r' + T r''`; expressed in the blade frame that is
//! `a0 + alpha x r + omega x (omega x r) + 2 omega x r' + r''`, with `omega`, `alpha` the body
//! angular velocity and acceleration and `a0` the acceleration of the frame origin, which
//! [`RigidMotion::frame_motion`] extracts from `T, T', T''`. Every centrifugal, Coriolis and
//! Euler term of the hub motion comes from there; the element routines never hand-expand them.
//! The articulated hub is the same chain with the hinge angles as extra degrees of freedom
//! ([`dh_matrix`], [`seed_t6`]).

use crate::limits::{Limits, ParameterError, number};
use crate::numerics::dual::V3;
use nalgebra::{Matrix3, Matrix4, Vector3};
use serde::{Deserialize, Serialize};

/// A rigid transform and its first two time derivatives (4x4 homogeneous matrices).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidMotion {
    pub t: Matrix4<f64>,
    pub t_dot: Matrix4<f64>,
    pub t_ddot: Matrix4<f64>,
}

/// The motion of the blade frame, in blade-frame components.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct FrameMotion {
    /// Body angular velocity omega, rad/s.
    pub omega: V3<f64>,
    /// Body angular acceleration, rad/s^2.
    pub alpha: V3<f64>,
    /// Velocity of the frame origin, m/s.
    pub velocity: V3<f64>,
    /// Acceleration of the frame origin, m/s^2.
    pub acceleration: V3<f64>,
    /// Gravity in blade-frame components, m/s^2 (zero when gravity is off).
    pub gravity: V3<f64>,
}

impl RigidMotion {
    fn rotation(m: &Matrix4<f64>) -> Matrix3<f64> {
        m.fixed_view::<3, 3>(0, 0).into_owned()
    }
    fn translation(m: &Matrix4<f64>) -> Vector3<f64> {
        m.fixed_view::<3, 1>(0, 3).into_owned()
    }

    /// Body-frame angular velocity and acceleration and origin motion:
    /// `W = R^T R'` (skew, omega), `R^T R'' = W' + W W` (so alpha from `W'`),
    /// `v0 = R^T d'`, `a0 = R^T d''`. `gravity_hub` is gravity in hub components.
    pub fn frame_motion(&self, gravity_hub: V3<f64>) -> FrameMotion {
        let r = Self::rotation(&self.t);
        let rt = r.transpose();
        let w = rt * Self::rotation(&self.t_dot);
        let w2 = rt * Self::rotation(&self.t_ddot);
        let wdot = w2 - w * w;
        let v0 = rt * Self::translation(&self.t_dot);
        let a0 = rt * Self::translation(&self.t_ddot);
        let g = rt * Vector3::new(gravity_hub.x, gravity_hub.y, gravity_hub.z);
        // Skew parts (averaged, for rounding).
        let vee = |m: &Matrix3<f64>| {
            V3::new(
                0.5 * (m[(2, 1)] - m[(1, 2)]),
                0.5 * (m[(0, 2)] - m[(2, 0)]),
                0.5 * (m[(1, 0)] - m[(0, 1)]),
            )
        };
        FrameMotion {
            omega: vee(&w),
            alpha: vee(&wdot),
            velocity: V3::new(v0.x, v0.y, v0.z),
            acceleration: V3::new(a0.x, a0.y, a0.z),
            gravity: V3::new(g.x, g.y, g.z),
        }
    }

    /// The hingeless hub: rotation by the azimuth `psi` about the shaft (hub Z), the blade
    /// root at `root_offset` (m) from the shaft along the blade's x axis.
    pub fn hingeless(psi: f64, omega: f64, omega_dot: f64, root_offset: f64) -> Self {
        let (s, c) = psi.sin_cos();
        // T(psi) and its psi-derivatives; d/dt = omega d/dpsi, d2/dt2 = omega_dot d/dpsi + omega^2 d2/dpsi2.
        let t = Matrix4::new(
            c,
            -s,
            0.0,
            c * root_offset,
            s,
            c,
            0.0,
            s * root_offset,
            0.0,
            0.0,
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let dt = Matrix4::new(
            -s,
            -c,
            0.0,
            -s * root_offset,
            c,
            -s,
            0.0,
            c * root_offset,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        );
        let ddt = Matrix4::new(
            -c,
            s,
            0.0,
            -c * root_offset,
            -s,
            -c,
            0.0,
            -s * root_offset,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        );
        Self {
            t,
            t_dot: dt * omega,
            t_ddot: dt * omega_dot + ddt * (omega * omega),
        }
    }
}

/// Denavit-Hartenberg matrix `A_n` (seed, after Table 1): rotation `theta` about z, offset `d`
/// along z, length `l` along the new x, twist `alpha` about the new x.
pub fn dh_matrix(theta: f64, d: f64, l: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        l * ct,
        st,
        ct * ca,
        -ct * sa,
        l * st,
        0.0,
        sa,
        ca,
        d,
        0.0,
        0.0,
        0.0,
        1.0,
    )
}

/// `T6 = A1 A2 A3 A4 A_bl` of seed Table 1: azimuth `psi`, flap hinge `beta` at `e_star`,
/// lag hinge `zeta` a further `f` outboard, blade root a further `l_plus_p` outboard.
pub fn seed_t6(psi: f64, beta: f64, zeta: f64, e_star: f64, f: f64, l_plus_p: f64) -> Matrix4<f64> {
    use std::f64::consts::FRAC_PI_2;
    let a_bl = Matrix4::new(
        0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, l_plus_p, 0.0, 0.0, 0.0, 1.0,
    );
    dh_matrix(psi, 0.0, 0.0, 0.0)
        * dh_matrix(0.0, 0.0, e_star, FRAC_PI_2)
        * dh_matrix(beta, 0.0, f, -FRAC_PI_2)
        * dh_matrix(FRAC_PI_2 + zeta, 0.0, 0.0, FRAC_PI_2)
        * a_bl
}

/// The rotor-speed start-up of the seed: constant angular acceleration from rest, then
/// constant speed (theory/kinematics.md §5: 20.6 rad/s^2 for 10 s).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SpinUp {
    /// rad/s^2 (`rotor.spinup_acceleration`).
    pub acceleration: f64,
    /// s (`rotor.spinup_duration`).
    pub duration: f64,
}

impl Default for SpinUp {
    fn default() -> Self {
        Self {
            acceleration: 20.6,
            duration: 10.0,
        }
    }
}

impl SpinUp {
    /// A rotor speed (`modes.rotor_speed`, the start-up's final speed): 0 to 2000 rad/s, ten
    /// times the seed's 206 rad/s (its tip beyond Mach 6).
    pub const SPEED: Limits = Limits::new(0.0, 2000.0, "rad/s");
    /// `rotor.spinup_acceleration`: within 1e4 rad/s^2 either way.
    pub const ACCELERATION: Limits = Limits::new(-1e4, 1e4, "rad/s2");
    /// `rotor.spinup_duration`: 0 to 1e6 s (11.6 days).
    pub const DURATION: Limits = Limits::new(0.0, 1e6, "s");

    /// Checks the ranges, and the final speed `|acceleration * duration|` against
    /// [`SpinUp::SPEED`] (the error names `rotor.spinup_duration`).
    pub fn validate(&self) -> Result<(), ParameterError> {
        Self::ACCELERATION.check("rotor.spinup_acceleration", self.acceleration)?;
        Self::DURATION.check("rotor.spinup_duration", self.duration)?;
        let speed = (self.acceleration * self.duration).abs();
        if speed > Self::SPEED.max {
            return Err(ParameterError {
                variable: "rotor.spinup_duration",
                message: format!(
                    "with rotor.spinup_acceleration = {} rad/s2 reaches {} rad/s; at most {} rad/s",
                    number(self.acceleration),
                    number(speed),
                    number(Self::SPEED.max)
                ),
            });
        }
        Ok(())
    }

    /// `(psi, omega, omega_dot)` at time `t` (rest before t = 0).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let a = self.acceleration;
        let tf = self.duration.max(0.0);
        if t <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if t < tf {
            (0.5 * a * t * t, a * t, a)
        } else {
            (0.5 * a * tf * tf + a * tf * (t - tf), a * tf, 0.0)
        }
    }
}

/// Where the rotor speed comes from (`rotor.speed_mode`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum RotorSpeed {
    /// The built-in schedule, a function of absolute time.
    Schedule(SpinUp),
    /// Inputs held over the communication step: `omega(t) = omega + omega_dot (t - t_start)`.
    Input { omega: f64, omega_dot: f64 },
}

impl Default for RotorSpeed {
    fn default() -> Self {
        Self::Schedule(SpinUp::default())
    }
}

impl RotorSpeed {
    /// `(omega, omega_dot)` at time `t` of a step that started at `t_start`.
    pub fn speed(&self, t: f64, t_start: f64) -> (f64, f64) {
        match *self {
            Self::Schedule(s) => {
                let (_, w, wd) = s.at(t);
                (w, wd)
            }
            Self::Input { omega, omega_dot } => (omega + omega_dot * (t - t_start), omega_dot),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seed Appendix A, Eq., as printed.
    fn appendix_a(psi: f64, beta: f64, zeta: f64, e: f64, f: f64, lp: f64) -> Matrix4<f64> {
        let (sp, cp) = psi.sin_cos();
        let (sb, cb) = beta.sin_cos();
        let (sz, cz) = zeta.sin_cos();
        Matrix4::new(
            cp * cb * cz - sp * sz,
            -cp * cb * sz - sp * cz,
            -cp * sb,
            (cp * cb * cz - sp * sz) * lp + cp * cb * f + cp * e,
            sp * cb * cz + cp * sz,
            -sp * cb * sz + cp * cz,
            -sp * sb,
            (sp * cb * cz + cp * sz) * lp + sp * cb * f + sp * e,
            sb * cz,
            -sb * sz,
            cb,
            sb * cz * lp + sb * f,
            0.0,
            0.0,
            0.0,
            1.0,
        )
    }

    #[test]
    fn dh_chain_matches_seed_appendix_a() {
        // Product of the Table 1 matrices against the closed form, to rounding.
        for &(psi, beta, zeta) in &[(0.3, 0.1, -0.05), (2.0, -0.2, 0.15), (0.0, 0.0, 0.0)] {
            let a = seed_t6(psi, beta, zeta, 0.05, 0.03, 0.1);
            let b = appendix_a(psi, beta, zeta, 0.05, 0.03, 0.1);
            assert!((a - b).abs().max() < 1e-14, "{a} vs {b}");
        }
    }

    #[test]
    fn hingeless_frame_motion_is_shaft_rotation() {
        // omega = (0, 0, Omega), alpha = (0, 0, Omega_dot), origin acceleration
        // = centripetal -Omega^2 e along x and Euler Omega_dot e along y.
        let m = RigidMotion::hingeless(0.7, 30.0, 5.0, 0.2);
        let f = m.frame_motion(V3::new(0.0, 0.0, -9.81));
        let close = |a: V3<f64>, b: [f64; 3]| {
            let a = a.to_array();
            (0..3).all(|i| (a[i] - b[i]).abs() < 1e-11)
        };
        assert!(close(f.omega, [0.0, 0.0, 30.0]), "{:?}", f.omega);
        assert!(close(f.alpha, [0.0, 0.0, 5.0]), "{:?}", f.alpha);
        assert!(close(f.velocity, [0.0, 6.0, 0.0]));
        assert!(
            close(f.acceleration, [-180.0, 1.0, 0.0]),
            "{:?}",
            f.acceleration
        );
        assert!(close(f.gravity, [0.0, 0.0, -9.81]));
        // And the hingeless transform is T6 with the links and hinges at zero.
        let t6 = seed_t6(0.7, 0.0, 0.0, 0.0, 0.0, 0.0);
        let rot = |x: &Matrix4<f64>| x.fixed_view::<3, 3>(0, 0).into_owned();
        assert!((rot(&t6) - rot(&m.t)).abs().max() < 1e-14);
    }

    #[test]
    fn spin_up_schedule() {
        let s = SpinUp::default();
        assert_eq!(s.at(-1.0), (0.0, 0.0, 0.0));
        let (psi, w, wd) = s.at(5.0);
        assert!((psi - 257.5).abs() < 1e-12 && (w - 103.0).abs() < 1e-12 && wd == 20.6);
        let (psi, w, wd) = s.at(11.0);
        assert!((psi - (1030.0 + 206.0)).abs() < 1e-9 && (w - 206.0).abs() < 1e-12 && wd == 0.0);
    }
}
