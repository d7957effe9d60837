//! The articulated hub's pitch horn and rigid pitch link (theory/kinematics.md §4; seed
//! Table 1, Appendix A, "Articulated Blade Boundary Conditions").
//!
//! Geometry, outboard from the shaft: the flap hinge at `E*` (`hub.flap_hinge_offset`), the lag
//! hinge a further `F` (`hub.lag_hinge_offset`), the pitch bearing with its horn a further `L`
//! (`hub.pitch_link_offset`). The horn, of length `d` (`hub.pitch_horn_length`), sticks out
//! chordwise from the pitch axis (blade x); its tip carries the pitch link.
//!
//! Frames: the rotating hub frame (the hub frame turned by the azimuth: X along the blade at
//! zero angles, Y toward the leading edge, Z up) and the bearing frame `T(beta, zeta) =
//! seed_t6(0, beta, zeta, E*, F, L)` (A_bl with the horn station `L` in place of `L + P`; x
//! along the pitch axis, y toward the leading edge, z up at zero angles). The horn tip sits at
//! `r(theta) = (0, s d cos theta, s d sin theta)` in the bearing frame: the seed's `r_p` with
//! `eta = s d`, `xi = 0`, so that positive pitch `theta` (about bearing x) is nose up. `s = +1`
//! for a horn toward the leading edge ([`HornSide`]). Written out (Appendix A at psi = 0):
//!
//! ```text
//! X = E* + cos b (F + L cos z) - s d (cos t cos b sin z + sin t sin b)
//! Y = L sin z + s d cos t cos z
//! Z = sin b (F + L cos z) + s d (sin t cos b - cos t sin b sin z)
//! ```
//!
//! The link: vertical (hub Z) and long, so it holds the horn tip's height at the swashplate
//! height `z_s` (measured in the rotating hub frame from the hub centre, at the link's upper
//! end): `Z(beta, zeta, theta) = z_s`. A link of finite length `l` would tilt by `delta / l`
//! when the tip moves `delta` horizontally and lower the tip by `delta^2 / (2 l)`: second
//! order, neglected. The shaft turns about Z, so the vertical components of the horn tip's
//! position, velocity and acceleration relative to the rotating hub frame are also the inertial
//! ones: they are the device's input `w_bl`, `w_bl'`, `w_bl''` (seed Eq. 14).
//!
//! Couplings, derived here from `Z` at `zeta = 0`, coning `beta0`, pitch `theta` (exact; the
//! small-angle case is `beta0 = 0`):
//!
//! ```text
//! K_pbeta = -dtheta/dbeta = (F + L) / (s d cos theta) - tan theta tan beta0   (= tan delta3)
//! K_pzeta = -dtheta/dzeta = -tan beta0
//! ```
//!
//! Flapping turns the horn tip about the flap hinge (along Y at zero angles), lifting it by
//! `(X - E*) beta` whatever its Y; pitch lifts it by `s d cos theta` per radian; so a leading-edge
//! horn pitches the blade nose down as it flaps up (positive delta3). `E*` never enters. At
//! `beta0 = 0` the lag hinge is vertical, lag moves the tip horizontally only and the vertical
//! link does not see it: no pitch-lag coupling, for every theta.
//!
//! The seed's two `phi_0` expressions against ours (with its `L + P_i`, the distance from the lag
//! hinge to the horn, as our `L`; the horn at the bearing):
//! - pitch-flap: `phi_0 = N / D beta`, `N = d cos t cos z + L sin z`, `D = (F + L cos b) cos z -
//!   d (cos t sin z + sin b sin t)`. `N` is our `Y` for a leading-edge horn exactly, and `D` is
//!   our `X - E*` except that `cos beta` is in the wrong place (it should multiply `F + L cos z`
//!   and the `d cos t sin z` term) and `F` wrongly carries `cos zeta` (F lies inboard of the lag
//!   hinge): `D - (X - E*) = F (cos z - cos b) - d cos t sin z (1 - cos b)`, second order. The
//!   ratio itself is the wrong one: the seed's `Y / (X - E*)`, linearized `d cos theta / (F + L)`
//!   (cot delta3), is the negative reciprocal of ours, `dtheta/dbeta = -(X - E*) / Y =
//!   -(F + L) / (d cos theta)`: the seed's blade would pitch up as it flaps up, and its
//!   coupling would vanish as the horn shortens, where a short horn couples most.
//! - pitch-lag: `phi_0 = -d sin t / (L cos z - d cos t sin z) zeta`, which is minus the horn
//!   tip's elevation over its radial distance as seen from the lag hinge (at beta = 0),
//!   linearized `-(d sin theta / L) zeta`: first order in theta and free of beta, where ours is
//!   zero at beta0 = 0 and `tan beta0 zeta` with coning, for any theta. Only the agreement that
//!   the coupling vanishes at theta = beta0 = 0 remains.

use super::error::BladeError;
use super::kinematics::seed_t6;
use crate::numerics::dual::V3;
use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Which side of the pitch axis the horn points to.
///
/// The seed's Fig. 2 is not in its text, but its pitch-flap expression has the horn tip's
/// leading-edge coordinate `d cos theta cos zeta + (L + P_i) sin zeta` as numerator, which is
/// that of a leading-edge horn; that side also gives the usual, stabilising positive delta3.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum HornSide {
    /// Toward the leading edge (blade +y), the seed's: `s = +1`.
    #[default]
    LeadingEdge,
    /// Toward the trailing edge: `s = -1`.
    TrailingEdge,
}

impl HornSide {
    /// `s`: +1 leading edge, -1 trailing edge.
    pub fn sign(self) -> f64 {
        match self {
            Self::LeadingEdge => 1.0,
            Self::TrailingEdge => -1.0,
        }
    }
}

/// The hinges, horn and link of an articulated hub. Lengths in m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PitchLinkGeometry {
    /// `E*`: flap hinge from the shaft (`hub.flap_hinge_offset`), m.
    pub flap_hinge_offset: f64,
    /// `F`: lag hinge outboard of the flap hinge (`hub.lag_hinge_offset`), m.
    pub lag_hinge_offset: f64,
    /// `L`: pitch bearing and horn outboard of the lag hinge (`hub.pitch_link_offset`), m.
    pub pitch_link_offset: f64,
    /// `d`: horn tip from the pitch axis (`hub.pitch_horn_length`), m.
    pub horn_length: f64,
    /// Chordwise side of the horn.
    pub horn_side: HornSide,
}

/// A scalar coordinate (an angle in rad or a height in m) and its first two time derivatives
/// (per s, per s^2).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coordinate {
    pub value: f64,
    pub rate: f64,
    pub acceleration: f64,
}

impl Coordinate {
    pub fn new(value: f64, rate: f64, acceleration: f64) -> Self {
        Self {
            value,
            rate,
            acceleration,
        }
    }
}

/// Position (m), velocity (m/s) and acceleration (m/s^2) of a point relative to the rotating
/// hub frame, in hub components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMotion {
    pub position: V3<f64>,
    pub velocity: V3<f64>,
    pub acceleration: V3<f64>,
}

/// The chain's 3-vector of a point computed with the jet's matrices.
fn point(v: Vector3<f64>) -> V3<f64> {
    V3::new(v.x, v.y, v.z)
}

/// Pitch held by the link, as a function of `x = (beta, zeta, z_s)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchSolution {
    /// `theta`, rad.
    pub theta: f64,
    /// `(dtheta/dbeta, dtheta/dzeta, dtheta/dz_s)`: rad/rad, rad/rad, rad/m.
    pub gradient: Vector3<f64>,
    /// `d2theta / dx_a dx_b` (symmetric; units to match).
    pub hessian: Matrix3<f64>,
}

/// The horn tip's height and its partial derivatives in `q = (beta, zeta, theta)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HornHeightJet {
    /// `Z`, m.
    pub height: f64,
    /// `dZ/dq_j`, m/rad.
    pub gradient: [f64; 3],
    /// `d2Z / dq_i dq_j`, m/rad^2.
    pub hessian: [[f64; 3]; 3],
}

/// The horn tip and its partial derivatives in `q = (beta, zeta, theta)`.
struct HornJet {
    position: Vector3<f64>,
    /// Column j: `dp/dq_j`.
    gradient: Matrix3<f64>,
    /// `[i][j]`: `d2p / dq_i dq_j`.
    hessian: [[Vector3<f64>; 3]; 3],
}

impl PitchLinkGeometry {
    /// Refuses non-finite or negative offsets and a horn that is not strictly positive (a
    /// zero horn cannot hold pitch).
    pub fn validate(&self) -> Result<(), BladeError> {
        let offsets = [
            ("hub.flap_hinge_offset", self.flap_hinge_offset),
            ("hub.lag_hinge_offset", self.lag_hinge_offset),
            ("hub.pitch_link_offset", self.pitch_link_offset),
        ];
        for (name, value) in offsets {
            if !(value.is_finite() && value >= 0.0) {
                return Err(BladeError::InvalidParameter {
                    name,
                    value,
                    allowed: "finite and >= 0 m".into(),
                });
            }
        }
        let d = self.horn_length;
        if !(d.is_finite() && d > 0.0) {
            return Err(BladeError::InvalidParameter {
                name: "hub.pitch_horn_length",
                value: d,
                allowed: "finite and > 0 m (a rigid pitch link needs a horn to hold pitch)".into(),
            });
        }
        Ok(())
    }

    /// The bearing frame `T(beta, zeta)` in the rotating hub frame (seed Table 1 at psi = 0).
    fn bearing_frame(&self, beta: f64, zeta: f64) -> Matrix4<f64> {
        seed_t6(
            0.0,
            beta,
            zeta,
            self.flap_hinge_offset,
            self.lag_hinge_offset,
            self.pitch_link_offset,
        )
    }

    /// `s d`, m.
    fn signed_horn(&self) -> f64 {
        self.horn_side.sign() * self.horn_length
    }

    /// `p = T r` and its derivatives. Each hinge angle enters one D-H factor, so `T` is affine
    /// in `(cos beta, sin beta)` and in `(cos zeta, sin zeta)`; for such `f`, shifts give the
    /// derivatives exactly: `f' = (f(x + pi/2) - f(x - pi/2)) / 2`, `f'' = (f(x + pi) - f(x)) / 2`.
    fn jet(&self, beta: f64, zeta: f64, theta: f64) -> HornJet {
        use std::f64::consts::{FRAC_PI_2 as H, PI};
        let t = |b, z| self.bearing_frame(b, z);
        let t0 = t(beta, zeta);
        let t_b = (t(beta + H, zeta) - t(beta - H, zeta)) * 0.5;
        let t_z = (t(beta, zeta + H) - t(beta, zeta - H)) * 0.5;
        let t_bb = (t(beta + PI, zeta) - t0) * 0.5;
        let t_zz = (t(beta, zeta + PI) - t0) * 0.5;
        let t_bz = (t(beta + H, zeta + H) - t(beta + H, zeta - H) - t(beta - H, zeta + H)
            + t(beta - H, zeta - H))
            * 0.25;
        let sd = self.signed_horn();
        let (s, c) = theta.sin_cos();
        let r = Vector4::new(0.0, sd * c, sd * s, 1.0);
        let r_t = Vector4::new(0.0, -sd * s, sd * c, 0.0);
        let r_tt = Vector4::new(0.0, -sd * c, -sd * s, 0.0);
        let (p_b, p_z, p_t) = ((t_b * r).xyz(), (t_z * r).xyz(), (t0 * r_t).xyz());
        let (p_bz, p_bt, p_zt) = ((t_bz * r).xyz(), (t_b * r_t).xyz(), (t_z * r_t).xyz());
        HornJet {
            position: (t0 * r).xyz(),
            gradient: Matrix3::from_columns(&[p_b, p_z, p_t]),
            hessian: [
                [(t_bb * r).xyz(), p_bz, p_bt],
                [p_bz, (t_zz * r).xyz(), p_zt],
                [p_bt, p_zt, (t0 * r_tt).xyz()],
            ],
        }
    }

    /// The horn tip (pitch-link attachment) in the rotating hub frame, m, at flap `beta`, lag
    /// `zeta` and pitch `theta` (rad).
    pub fn horn_point(&self, beta: f64, zeta: f64, theta: f64) -> V3<f64> {
        point(self.jet(beta, zeta, theta).position)
    }

    /// The horn tip's height `Z` (hub Z, m) at flap `beta`, lag `zeta` and pitch `theta` (rad),
    /// its gradient `dZ/d(beta, zeta, theta)` (m/rad) and Hessian (m/rad^2): the virtual work of
    /// a vertical force on the horn tip (the device's) on the hinge angles and the root pitch.
    pub fn horn_height_jet(&self, beta: f64, zeta: f64, theta: f64) -> HornHeightJet {
        let jet = self.jet(beta, zeta, theta);
        HornHeightJet {
            height: jet.position.z,
            gradient: [
                jet.gradient[(2, 0)],
                jet.gradient[(2, 1)],
                jet.gradient[(2, 2)],
            ],
            hessian: std::array::from_fn(|i| std::array::from_fn(|j| jet.hessian[i][j].z)),
        }
    }

    /// The horn tip's motion from the hinge angles and their rates and accelerations:
    /// `p' = p_q q'`, `p'' = p_q q'' + p_qq : q' q'`. Its Z components are `w_bl`, `w_bl'`,
    /// `w_bl''`.
    pub fn horn_point_motion(
        &self,
        beta: Coordinate,
        zeta: Coordinate,
        theta: Coordinate,
    ) -> PointMotion {
        let jet = self.jet(beta.value, zeta.value, theta.value);
        let qd = [beta.rate, zeta.rate, theta.rate];
        let qdd = Vector3::new(beta.acceleration, zeta.acceleration, theta.acceleration);
        let mut acceleration = jet.gradient * qdd;
        for (row, &qi) in jet.hessian.iter().zip(&qd) {
            for (p_ij, &qj) in row.iter().zip(&qd) {
                acceleration += p_ij * (qi * qj);
            }
        }
        PointMotion {
            position: point(jet.position),
            velocity: point(jet.gradient * Vector3::from(qd)),
            acceleration: point(acceleration),
        }
    }

    /// The swashplate height that sets the control pitch `theta_c` (rad) at `beta = zeta = 0`:
    /// `z_s = s d sin theta_c`, m.
    pub fn swashplate_height(&self, control_pitch: f64) -> f64 {
        self.horn_point(0.0, 0.0, control_pitch).z
    }

    /// The swashplate height of [`swashplate_height`](Self::swashplate_height) and its rate and
    /// acceleration for the control pitch `[theta_c, theta_c', theta_c'']`: `z_s = s d sin
    /// theta_c`, `z_s' = s d cos theta_c theta_c'`, `z_s'' = s d (cos theta_c theta_c'' - sin
    /// theta_c theta_c'^2)`.
    pub fn swashplate_motion(&self, controls: [f64; 3]) -> Coordinate {
        let sd = self.horn_length * self.horn_side.sign();
        let [t, td, tdd] = controls;
        let (s, c) = t.sin_cos();
        Coordinate::new(
            self.swashplate_height(t),
            sd * c * td,
            sd * (c * tdd - s * td * td),
        )
    }

    /// The pitch the link holds at flap `beta`, lag `zeta` (rad) and swashplate height `z_s` (m),
    /// with its first and second partial derivatives.
    ///
    /// From the Z row of the bearing frame `T`, `Z = z0 + s d (T_zy cos theta + T_zz sin theta)
    /// = z0 + s d rho sin(theta - gamma)`, `rho = hypot(T_zy, T_zz)`, `gamma = atan2(-T_zy,
    /// T_zz)`, so the root is closed-form (no Newton needed): `theta = gamma + asin(q)`,
    /// `q = (z_s - z0) / (s d rho)`, on the branch `cos(theta - gamma) > 0` that holds the zero
    /// configuration (the horn short of its toggle). `|q| >= 1` is refused: beyond the horn's
    /// reach, or at the toggle where the link cannot hold pitch. Derivatives by the implicit
    /// function theorem on `G(x, theta) = Z(beta, zeta, theta) - z_s = 0`:
    /// `theta_a = -G_a / G_t`, `theta_ab = -(G_ab + G_at theta_b + G_bt theta_a + G_tt theta_a
    /// theta_b) / G_t`.
    pub fn solve_pitch(
        &self,
        beta: f64,
        zeta: f64,
        swashplate_height: f64,
    ) -> Result<PitchSolution, BladeError> {
        let t = self.bearing_frame(beta, zeta);
        let (z0, rho) = (t[(2, 3)], t[(2, 1)].hypot(t[(2, 2)]));
        let gamma = (-t[(2, 1)]).atan2(t[(2, 2)]);
        let reach = self.horn_length * rho;
        let q = (swashplate_height - z0) / (self.signed_horn() * rho);
        if q.is_nan() || q.abs() >= 1.0 {
            return Err(BladeError::InvalidParameter {
                name: "swashplate height",
                value: swashplate_height,
                allowed: format!(
                    "in ({:.6e}, {:.6e}) m, the horn's reach at beta = {beta} rad, zeta = {zeta} rad",
                    z0 - reach,
                    z0 + reach
                ),
            });
        }
        let theta = gamma + q.asin();
        let jet = self.jet(beta, zeta, theta);
        let g = jet.gradient.row(2);
        let gg = |i: usize, j: usize| jet.hessian[i][j].z;
        let g_x = Vector3::new(g[0], g[1], -1.0);
        let g_xt = Vector3::new(gg(0, 2), gg(1, 2), 0.0);
        let g_xx = Matrix3::from_fn(|i, j| if i < 2 && j < 2 { gg(i, j) } else { 0.0 });
        let gradient = -g_x / g[2];
        let hessian = -(g_xx
            + g_xt * gradient.transpose()
            + gradient * g_xt.transpose()
            + gradient * gradient.transpose() * gg(2, 2))
            / g[2];
        Ok(PitchSolution {
            theta,
            gradient,
            hessian,
        })
    }

    /// Pitch and its rates from the hinge motion and the swashplate's:
    /// `theta' = theta_x . x'`, `theta'' = theta_x . x'' + x'^T theta_xx x'`, `x = (beta, zeta,
    /// z_s)`. Errors as [`Self::solve_pitch`].
    pub fn pitch_motion(
        &self,
        beta: Coordinate,
        zeta: Coordinate,
        swashplate: Coordinate,
    ) -> Result<Coordinate, BladeError> {
        let sol = self.solve_pitch(beta.value, zeta.value, swashplate.value)?;
        let xd = Vector3::new(beta.rate, zeta.rate, swashplate.rate);
        let xdd = Vector3::new(
            beta.acceleration,
            zeta.acceleration,
            swashplate.acceleration,
        );
        Ok(Coordinate::new(
            sol.theta,
            sol.gradient.dot(&xd),
            sol.gradient.dot(&xdd) + xd.dot(&(sol.hessian * xd)),
        ))
    }

    /// Pitch-flap coupling `K_pbeta = -dtheta/dbeta` (= tan delta3) at zero lag, coning `beta0`
    /// and pitch `theta` (rad): `(F + L) / (s d cos theta) - tan theta tan beta0`.
    pub fn pitch_flap_coupling(&self, coning: f64, theta: f64) -> f64 {
        (self.lag_hinge_offset + self.pitch_link_offset) / (self.signed_horn() * theta.cos())
            - theta.tan() * coning.tan()
    }

    /// Pitch-lag coupling `K_pzeta = -dtheta/dzeta` at zero lag and coning `beta0` (rad):
    /// `-tan beta0`, whatever the pitch and the geometry (zero without coning).
    pub fn pitch_lag_coupling(&self, coning: f64) -> f64 {
        -coning.tan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chain vector in nalgebra's form, for the tests' differences and norms.
    fn na(v: V3<f64>) -> Vector3<f64> {
        Vector3::new(v.x, v.y, v.z)
    }

    fn geometry(horn_side: HornSide) -> PitchLinkGeometry {
        PitchLinkGeometry {
            flap_hinge_offset: 0.05,
            lag_hinge_offset: 0.03,
            pitch_link_offset: 0.04,
            horn_length: 0.05,
            horn_side,
        }
    }

    const SIDES: [HornSide; 2] = [HornSide::LeadingEdge, HornSide::TrailingEdge];

    /// Central difference of step `h`.
    fn central<T>(f: impl Fn(f64) -> T, x: f64, h: f64) -> T
    where
        T: std::ops::Sub<Output = T> + std::ops::Div<f64, Output = T>,
    {
        (f(x + h) - f(x - h)) / (2.0 * h)
    }

    /// Angles and pitch heights to test at: hinge angles up to 0.2 rad, pitch up to 0.4 rad.
    fn cases() -> Vec<(f64, f64, f64)> {
        let mut v = Vec::new();
        for &beta in &[0.0, 0.12, -0.2] {
            for &zeta in &[0.0, -0.08, 0.15] {
                for &theta in &[0.0, 0.3, -0.4] {
                    v.push((beta, zeta, theta));
                }
            }
        }
        v
    }

    #[test]
    fn horn_point_matches_hand_geometry() {
        // Flap alone turns the horn about the flap hinge; lag alone (beta = 0) about the
        // vertical lag hinge; the horn tip is at s d (cos theta, sin theta) from the pitch axis.
        for side in SIDES {
            let g = geometry(side);
            let (e, f, l, sd) = (0.05, 0.03, 0.04, side.sign() * 0.05);
            let (b, z, t) = (0.2f64, -0.15f64, 0.3f64);
            let flap = Vector3::new(
                e + (f + l) * b.cos() - sd * t.sin() * b.sin(),
                sd * t.cos(),
                (f + l) * b.sin() + sd * t.sin() * b.cos(),
            );
            let lag = Vector3::new(
                e + f + l * z.cos() - sd * t.cos() * z.sin(),
                l * z.sin() + sd * t.cos() * z.cos(),
                sd * t.sin(),
            );
            assert!((na(g.horn_point(b, 0.0, t)) - flap).norm() < 1e-15);
            assert!((na(g.horn_point(0.0, z, t)) - lag).norm() < 1e-15);
        }
    }

    #[test]
    fn horn_point_motion_matches_finite_differences() {
        // A smooth hinge and pitch history (rates up to 1.6 rad/s); central differences of step
        // 1e-5 s: truncation h^2 |p'''| / 6 with |p'''|, |p''''| below ~100 m/s^3, m/s^4 here
        // (< 2e-9), rounding eps * |p| / h ~ 2e-12: tolerance 1e-8.
        let path = |t: f64| {
            let c = |a: f64, w: f64, p: f64| {
                let (s, co) = (w * t + p).sin_cos();
                Coordinate::new(a * s, a * w * co, -a * w * w * s)
            };
            (c(0.2, 3.0, 0.4), c(0.15, 5.0, 1.0), c(0.4, 4.0, -0.3))
        };
        for side in SIDES {
            let g = geometry(side);
            let motion = |t: f64| {
                let (b, z, th) = path(t);
                g.horn_point_motion(b, z, th)
            };
            for &t in &[0.0, 0.37, 1.1] {
                let m = motion(t);
                let v = central(|t| na(motion(t).position), t, 1e-5);
                let a = central(|t| na(motion(t).velocity), t, 1e-5);
                assert!(
                    (v - na(m.velocity)).norm() < 1e-8,
                    "{v} vs {:?}",
                    m.velocity
                );
                assert!(
                    (a - na(m.acceleration)).norm() < 1e-8,
                    "{a} vs {:?}",
                    m.acceleration
                );
            }
        }
    }

    #[test]
    fn solved_pitch_satisfies_the_link_constraint() {
        for side in SIDES {
            let g = geometry(side);
            for (beta, zeta, theta) in cases() {
                let z_s = g.horn_point(beta, zeta, theta).z;
                let sol = g.solve_pitch(beta, zeta, z_s).unwrap();
                assert!((g.horn_point(beta, zeta, sol.theta).z - z_s).abs() < 1e-12);
                // The branch that holds the configuration: the pitch it was built from.
                assert!(
                    (sol.theta - theta).abs() < 1e-12,
                    "{} vs {theta}",
                    sol.theta
                );
            }
        }
    }

    #[test]
    fn pitch_derivatives_match_finite_differences() {
        // theta(beta, zeta, z_s): central differences of theta (first) and of the exact
        // gradient (second), steps 1e-5 rad and 1e-5 d m. Third derivatives are at most
        // ~ (F + L)^3 / d^3 per rad^3 and 1 / d^3 per m^3 here (~1e4), so truncation is below
        // 1e-10 * 1e4 / 6 relative to the scale h, rounding eps / 1e-5 ~ 2e-11: tolerance 1e-7
        // times (1 + |exact|).
        for side in SIDES {
            let g = geometry(side);
            for (beta, zeta, theta) in cases() {
                let x = [beta, zeta, g.horn_point(beta, zeta, theta).z];
                let h = [1e-5, 1e-5, 1e-5 * g.horn_length];
                let sol = g.solve_pitch(x[0], x[1], x[2]).unwrap();
                for (a, (&xa, &ha)) in x.iter().zip(&h).enumerate() {
                    let at = |v: f64| {
                        let mut y = x;
                        y[a] = v;
                        g.solve_pitch(y[0], y[1], y[2]).unwrap()
                    };
                    let d1 = central(|v| at(v).theta, xa, ha);
                    let d2 = central(|v| at(v).gradient, xa, ha);
                    let ok = |fd: f64, exact: f64| (fd - exact).abs() < 1e-7 * (1.0 + exact.abs());
                    assert!(
                        ok(d1, sol.gradient[a]),
                        "d/dx{a}: {d1} vs {}",
                        sol.gradient[a]
                    );
                    for b in 0..3 {
                        assert!(ok(d2[b], sol.hessian[(a, b)]), "d2/dx{a}dx{b}");
                    }
                }
            }
        }
    }

    #[test]
    fn pitch_motion_keeps_the_horn_tip_on_the_swashplate() {
        // Exact: the horn tip driven by (beta, zeta, theta, rates) from pitch_motion moves
        // with the swashplate; and theta(t) against central differences (step 1e-4 s, as above).
        let path = |t: f64| {
            let c = |a: f64, w: f64, off: f64| {
                let (s, co) = (w * t).sin_cos();
                Coordinate::new(off + a * s, a * w * co, -a * w * w * s)
            };
            (c(0.15, 3.0, 0.05), c(0.1, 7.0, 0.0), c(0.01, 4.0, 0.01))
        };
        for side in SIDES {
            let g = geometry(side);
            let pitch = |t: f64| {
                let (b, z, s) = path(t);
                g.pitch_motion(b, z, s).unwrap()
            };
            for &t in &[0.0, 0.21, 0.9] {
                let (b, z, s) = path(t);
                let th = pitch(t);
                let m = g.horn_point_motion(b, z, th);
                assert!((m.position.z - s.value).abs() < 1e-12);
                assert!((m.velocity.z - s.rate).abs() < 1e-12);
                assert!((m.acceleration.z - s.acceleration).abs() < 1e-10);
                let rate = central(|t| pitch(t).value, t, 1e-4);
                let acc = central(|t| pitch(t).rate, t, 1e-4);
                assert!((rate - th.rate).abs() < 1e-6 * (1.0 + th.rate.abs()));
                assert!((acc - th.acceleration).abs() < 1e-6 * (1.0 + th.acceleration.abs()));
            }
        }
    }

    #[test]
    fn zero_offsets_and_angles_are_the_trivial_case() {
        // Horn tip on the flap hinge axis: no pitch-flap coupling; theta = asin(z_s / d).
        let g = PitchLinkGeometry {
            flap_hinge_offset: 0.0,
            lag_hinge_offset: 0.0,
            pitch_link_offset: 0.0,
            horn_length: 0.05,
            horn_side: HornSide::LeadingEdge,
        };
        assert!((na(g.horn_point(0.0, 0.0, 0.0)) - Vector3::new(0.0, 0.05, 0.0)).norm() < 1e-16);
        let sol = g.solve_pitch(0.0, 0.0, 0.02).unwrap();
        assert!((sol.theta - 0.4f64.asin()).abs() < 1e-15);
        let expect = Vector3::new(0.0, 0.0, 1.0 / (0.05 * sol.theta.cos()));
        assert!((sol.gradient - expect).norm() < 1e-12);
        assert_eq!(g.pitch_flap_coupling(0.0, 0.3), 0.0);
        // The seed geometry at zero angles: the horn tip at (E* + F + L, d, 0), theta_c = 0.
        let g = geometry(HornSide::LeadingEdge);
        let p = na(g.horn_point(0.0, 0.0, 0.0));
        assert!((p - Vector3::new(0.12, 0.05, 0.0)).norm() < 1e-16);
        assert!(g.swashplate_height(0.0).abs() < 1e-17);
        assert!((g.swashplate_height(0.2) - 0.05 * 0.2f64.sin()).abs() < 1e-17);
        let sol = g.solve_pitch(0.0, 0.0, 0.0).unwrap();
        assert!(sol.theta.abs() < 1e-16);
        assert!((sol.gradient - Vector3::new(-0.07 / 0.05, 0.0, 20.0)).norm() < 1e-12);
    }

    #[test]
    fn coupling_formulas_match_the_implicit_derivatives() {
        for side in SIDES {
            let g = geometry(side);
            for &coning in &[0.0, 0.06, -0.15] {
                for &theta in &[0.0, 0.25, -0.4] {
                    let z_s = g.horn_point(coning, 0.0, theta).z;
                    let sol = g.solve_pitch(coning, 0.0, z_s).unwrap();
                    let k_beta = g.pitch_flap_coupling(coning, theta);
                    let k_zeta = g.pitch_lag_coupling(coning);
                    assert!((k_beta + sol.gradient.x).abs() < 1e-12 * k_beta.abs());
                    assert!((k_zeta + sol.gradient.y).abs() < 1e-12);
                    // And against numbers: a central difference of the solved pitch.
                    let fd = |b: f64, z: f64| g.solve_pitch(b, z, z_s).unwrap().theta;
                    let k_fd = -central(|b| fd(b, 0.0), coning, 1e-6);
                    assert!((k_fd - k_beta).abs() < 1e-8 * k_beta.abs());
                    assert!((-central(|z| fd(coning, z), 0.0, 1e-6) - k_zeta).abs() < 1e-9);
                }
            }
        }
        // Leading-edge horn: flap up, nose down (positive delta3); the trailing edge reverses.
        let (le, te) = (
            geometry(HornSide::LeadingEdge),
            geometry(HornSide::TrailingEdge),
        );
        assert!((le.pitch_flap_coupling(0.0, 0.0) - 0.07 / 0.05).abs() < 1e-15);
        assert_eq!(
            te.pitch_flap_coupling(0.0, 0.2),
            -le.pitch_flap_coupling(0.0, 0.2)
        );
    }

    /// Seed, "Articulated Blade Boundary Conditions": the two phi_0 coefficients as printed,
    /// with its `L + P_i` (lag hinge to horn) as our `L`.
    fn seed_pitch_flap(g: &PitchLinkGeometry, beta: f64, zeta: f64, theta: f64) -> (f64, f64) {
        let (f, l, d) = (g.lag_hinge_offset, g.pitch_link_offset, g.horn_length);
        let (sb, cb, sz, cz, st, ct) = (
            beta.sin(),
            beta.cos(),
            zeta.sin(),
            zeta.cos(),
            theta.sin(),
            theta.cos(),
        );
        (
            d * ct * cz + l * sz,
            (f + l * cb) * cz - d * (ct * sz + sb * st),
        )
    }

    fn seed_pitch_lag(g: &PitchLinkGeometry, zeta: f64, theta: f64) -> f64 {
        let (l, d) = (g.pitch_link_offset, g.horn_length);
        -d * theta.sin() / (l * zeta.cos() - d * theta.cos() * zeta.sin())
    }

    #[test]
    fn seed_coupling_expressions_against_ours() {
        let g = geometry(HornSide::LeadingEdge);
        let (e, f, d) = (g.flap_hinge_offset, g.lag_hinge_offset, g.horn_length);
        // Pitch-flap: numerator = the horn tip's Y exactly; denominator = X - E* but for the
        // misplaced cos beta: D - (X - E*) = F (cos z - cos b) - d cos t sin z (1 - cos b).
        for (beta, zeta, theta) in cases() {
            let p = g.horn_point(beta, zeta, theta);
            let (n, den) = seed_pitch_flap(&g, beta, zeta, theta);
            assert!((n - p.y).abs() < 1e-15);
            let misplaced =
                f * (zeta.cos() - beta.cos()) - d * theta.cos() * zeta.sin() * (1.0 - beta.cos());
            assert!((den - (p.x - e) - misplaced).abs() < 1e-15);
        }
        for &theta in &[0.0, 0.25, -0.4] {
            // Linearized (beta = zeta = 0): seed d cos theta / (F + L) = -1 / (dtheta/dbeta).
            let (n, den) = seed_pitch_flap(&g, 0.0, 0.0, theta);
            let sol = g.solve_pitch(0.0, 0.0, g.swashplate_height(theta)).unwrap();
            assert!((n / den * sol.gradient.x + 1.0).abs() < 1e-12);
            assert!((n / den * g.pitch_flap_coupling(0.0, theta) - 1.0).abs() < 1e-12);
            // Pitch-lag: the seed's -d sin theta / L against our exact zero.
            let seed = seed_pitch_lag(&g, 0.0, theta);
            assert!((seed + d * theta.sin() / g.pitch_link_offset).abs() < 1e-15);
            assert!(sol.gradient.y.abs() < 1e-15);
            assert_eq!(g.pitch_lag_coupling(0.0), 0.0);
        }
        // Both agree only where all vanish: no pitch-lag coupling at theta = beta0 = 0.
        assert_eq!(seed_pitch_lag(&g, 0.0, 0.0), 0.0);
    }

    #[test]
    fn bad_geometry_and_unreachable_heights_are_refused() {
        let good = geometry(HornSide::LeadingEdge);
        assert!(good.validate().is_ok());
        let name = |g: PitchLinkGeometry| match g.validate() {
            Err(BladeError::InvalidParameter { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        for bad in [-0.01, f64::NAN, f64::INFINITY] {
            let with = |f: fn(&mut PitchLinkGeometry, f64)| {
                let mut g = good;
                f(&mut g, bad);
                g
            };
            assert_eq!(
                name(with(|g, v| g.flap_hinge_offset = v)),
                "hub.flap_hinge_offset"
            );
            assert_eq!(
                name(with(|g, v| g.lag_hinge_offset = v)),
                "hub.lag_hinge_offset"
            );
            assert_eq!(
                name(with(|g, v| g.pitch_link_offset = v)),
                "hub.pitch_link_offset"
            );
            assert_eq!(
                name(with(|g, v| g.horn_length = v)),
                "hub.pitch_horn_length"
            );
        }
        let zero_horn = PitchLinkGeometry {
            horn_length: 0.0,
            ..good
        };
        let err = zero_horn.validate().unwrap_err().to_string();
        assert!(
            err.contains("hub.pitch_horn_length") && err.contains("> 0"),
            "{err}"
        );
        // Beyond the reach z0 +- d at zero angles, and at the toggle itself.
        for z_s in [0.06, -0.051, 0.05, f64::NAN] {
            let err = good.solve_pitch(0.0, 0.0, z_s).unwrap_err().to_string();
            assert!(
                err.contains("swashplate height") && err.contains("reach"),
                "{err}"
            );
        }
        assert!(good.solve_pitch(0.0, 0.0, 0.0499).is_ok());
    }
}
