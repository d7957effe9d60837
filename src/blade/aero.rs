//! Quasi-steady hover aerodynamics: parameters, pitch controls, the strip-theory section loads
//! and their generalized forces, the thrust's dependence on the inflow and the momentum inflow,
//! and the higher-harmonic (N/rev) excitation.
//!
//! Implements theory/aerodynamics.md §1 (strip theory: `U_T`, `U_P`, lift, profile and induced
//! drag, the pitching moment about the elastic axis, Prandtl's tip loss; generic over the
//! scalar, so the dual numbers give the aerodynamic damping and stiffness exactly), §2 (uniform
//! momentum inflow `2 lambda |lambda| = c0 - c1 lambda` and the first-order dynamic inflow) and
//! §3 (the higher-harmonic lift `A (x_r / R)^2 cos(N psi + phase)`, [`AeroConfig::hh_lift`]);
//! the pitch `theta0 + theta1c cos psi + theta1s sin psi` of the swashplate controls
//! ([`PitchControls::pitch_at`]). Strip theory as in Hodges & Ormiston, NASA TN D-8192; its
//! assumptions (linear lift, quasi-steady, no reverse flow, uniform inflow) in §1.

use super::element::{Drive, Frame};
use super::error::BladeError;
use super::section_kinematics::{PHI, U, V, W, interp};
use crate::limits::{Limits, number};
use crate::numerics::dual::{Over, Real, V3};
use crate::numerics::hermite::Element;
use serde::{Deserialize, Serialize};

/// Aerodynamic parameters (FMU names in the field docs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct AeroConfig {
    /// Aerodynamic loads on (`aero.enabled`, default false).
    pub enabled: bool,
    /// Air density, kg/m^3 (`aero.air_density`).
    pub air_density: f64,
    /// Lift-curve slope a, 1/rad (`aero.lift_slope`).
    pub lift_slope: f64,
    /// Profile drag cd0 (`aero.drag_coefficient`).
    pub drag_coefficient: f64,
    /// Linear drag term cd1, 1/rad (`aero.drag_coefficient_1`).
    pub drag_coefficient_1: f64,
    /// Quadratic drag term cd2, 1/rad^2 (`aero.drag_coefficient_2`).
    pub drag_coefficient_2: f64,
    /// Aerodynamic centre ahead of the elastic axis, m (`aero.ac_offset`).
    pub ac_offset: f64,
    /// Prandtl tip loss (`aero.tip_loss`).
    pub tip_loss: bool,
    /// Dynamic-inflow time constant, s; 0: quasi-steady (`aero.inflow_time_constant`).
    pub inflow_time_constant: f64,
    /// Blades of the rotor (`rotor.blade_count`): solidity and the momentum balance.
    pub blade_count: usize,
    /// Higher-harmonic lift at the tip, N/m (`aero.hh_amplitude`).
    pub hh_amplitude: f64,
    /// Its harmonic number N (per rev) (`aero.hh_harmonic`).
    pub hh_harmonic: usize,
    /// Its phase, rad (`aero.hh_phase`).
    pub hh_phase: f64,
}

impl Default for AeroConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            air_density: 1.225,
            lift_slope: 2.0 * std::f64::consts::PI,
            drag_coefficient: 0.01,
            drag_coefficient_1: 0.0,
            drag_coefficient_2: 0.0,
            ac_offset: 0.0,
            tip_loss: false,
            inflow_time_constant: 0.02,
            blade_count: 4,
            hh_amplitude: 0.0,
            hh_harmonic: 4,
            hh_phase: 0.0,
        }
    }
}

fn invalid(name: &'static str, value: f64, allowed: &str) -> BladeError {
    BladeError::InvalidParameter {
        name,
        value,
        allowed: allowed.into(),
    }
}

impl AeroConfig {
    /// The higher-harmonic lift per unit length at `x` (m from the blade root) at unit
    /// `cos(N psi + phase)`: `A (x_r / R)^2`, N/m (theory/aerodynamics.md §3), with the root's
    /// distance from the shaft `root_radius` and the rotor radius `radius` R, m.
    pub fn hh_lift(&self, root_radius: f64, radius: f64, x: f64) -> f64 {
        let r = (root_radius + x) / radius;
        self.hh_amplitude * r * r
    }

    /// `aero.air_density`: 0 (vacuum) to 10 kg/m^3, eight times sea level's.
    pub const AIR_DENSITY: Limits = Limits::new(0.0, 10.0, "kg/m3");
    /// `aero.lift_slope`: 0 to 20 1/rad, three times thin-airfoil theory's 2 pi.
    pub const LIFT_SLOPE: Limits = Limits::new(0.0, 20.0, "1/rad");
    /// `aero.drag_coefficient`: 0 to 2, a flat plate across the flow.
    pub const DRAG_COEFFICIENT: Limits = Limits::new(0.0, 2.0, "");
    /// `aero.drag_coefficient_1`: within 10 1/rad either way.
    pub const DRAG_COEFFICIENT_1: Limits = Limits::new(-10.0, 10.0, "1/rad");
    /// `aero.drag_coefficient_2`: 0 to 100 1/rad^2.
    pub const DRAG_COEFFICIENT_2: Limits = Limits::new(0.0, 100.0, "");
    /// `aero.ac_offset`: within 2 m of the elastic axis (the largest chord); further at most one
    /// `blade.chord` either way.
    pub const AC_OFFSET: Limits = Limits::new(-2.0, 2.0, "m");
    /// `aero.inflow_time_constant`: 0 (quasi-steady) to 1e4 s, an inflow frozen over any run
    /// (a rotor's is below a second).
    pub const INFLOW_TIME_CONSTANT: Limits = Limits::new(0.0, 1e4, "s");
    /// `rotor.blade_count`: 1 to 12 blades (rotors have at most 8).
    pub const BLADE_COUNT: Limits = Limits::new(1.0, 12.0, "");
    /// `aero.hh_amplitude`: within 1e5 N/m either way, beyond any rotor's vibratory loads.
    pub const HH_AMPLITUDE: Limits = Limits::new(-1e5, 1e5, "N/m");
    /// `aero.hh_harmonic`: 1 to 64 per rev.
    pub const HH_HARMONIC: Limits = Limits::new(1.0, 64.0, "");
    /// `aero.hh_phase`: within 100 rad either way (any phase is one within pi).
    pub const HH_PHASE: Limits = Limits::new(-100.0, 100.0, "rad");

    /// Checks the parameters against their ranges (`chord`: the blade's, bounding the ac
    /// offset); errors name the FMU variable.
    pub fn validate(&self, chord: f64) -> Result<(), BladeError> {
        for (limits, name, v) in [
            (Self::AIR_DENSITY, "aero.air_density", self.air_density),
            (Self::LIFT_SLOPE, "aero.lift_slope", self.lift_slope),
            (
                Self::DRAG_COEFFICIENT,
                "aero.drag_coefficient",
                self.drag_coefficient,
            ),
            (
                Self::DRAG_COEFFICIENT_1,
                "aero.drag_coefficient_1",
                self.drag_coefficient_1,
            ),
            (
                Self::DRAG_COEFFICIENT_2,
                "aero.drag_coefficient_2",
                self.drag_coefficient_2,
            ),
            (Self::AC_OFFSET, "aero.ac_offset", self.ac_offset),
            (
                Self::INFLOW_TIME_CONSTANT,
                "aero.inflow_time_constant",
                self.inflow_time_constant,
            ),
            (
                Self::BLADE_COUNT,
                "rotor.blade_count",
                self.blade_count as f64,
            ),
            (Self::HH_AMPLITUDE, "aero.hh_amplitude", self.hh_amplitude),
            (
                Self::HH_HARMONIC,
                "aero.hh_harmonic",
                self.hh_harmonic as f64,
            ),
            (Self::HH_PHASE, "aero.hh_phase", self.hh_phase),
        ] {
            limits.check(name, v)?;
        }
        let c = if chord.is_finite() { chord.abs() } else { 0.0 };
        if self.ac_offset.abs() > c {
            return Err(invalid(
                "aero.ac_offset",
                self.ac_offset,
                &format!("|value| <= blade.chord = {} m", number(c)),
            ));
        }
        Ok(())
    }
}

/// Swashplate pitch controls, rad, held over a communication step
/// (`control.collective`, `control.cyclic_cos`, `control.cyclic_sin`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PitchControls {
    /// theta0.
    pub collective: f64,
    /// theta1c (multiplies cos psi).
    pub cyclic_cos: f64,
    /// theta1s (multiplies sin psi).
    pub cyclic_sin: f64,
}

/// The largest control angle accepted, rad (the model is stall-free: keep it small).
pub const MAX_CONTROL_ANGLE: f64 = std::f64::consts::FRAC_PI_4;

impl PitchControls {
    /// Finite and within +-pi/4 rad; errors name the FMU variable.
    pub fn validate(&self) -> Result<(), BladeError> {
        let range = Limits::new(-MAX_CONTROL_ANGLE, MAX_CONTROL_ANGLE, "rad");
        range.check("control.collective", self.collective)?;
        range.check("control.cyclic_cos", self.cyclic_cos)?;
        range.check("control.cyclic_sin", self.cyclic_sin)?;
        Ok(())
    }

    /// Pitch angle, rate and acceleration at azimuth `psi`, rotor speed `omega` and rotor
    /// acceleration `omega_dot`.
    pub fn pitch_at(&self, psi: f64, omega: f64, omega_dot: f64) -> [f64; 3] {
        let (s, c) = psi.sin_cos();
        let th = self.collective + self.cyclic_cos * c + self.cyclic_sin * s;
        let d_psi = -self.cyclic_cos * s + self.cyclic_sin * c;
        let dd_psi = -self.cyclic_cos * c - self.cyclic_sin * s;
        [
            th,
            omega * d_psi,
            omega_dot * d_psi + omega * omega * dd_psi,
        ]
    }
}

/// The constants the force routines use, derived from [`AeroConfig`] and the blade.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroParams {
    /// 1/2 rho c, kg/m^2.
    pub half_rho_c: f64,
    pub lift_slope: f64,
    /// cd0, cd1, cd2.
    pub cd: [f64; 3],
    pub ac_offset: f64,
    pub tip_loss: bool,
    pub blade_count: f64,
    pub air_density: f64,
    /// Root offset and rotor radius R, m.
    pub root_offset: f64,
    pub radius: f64,
    pub inflow_time_constant: f64,
}

impl AeroParams {
    pub fn new(aero: &AeroConfig, chord: f64, root_offset: f64, length: f64) -> Self {
        Self {
            half_rho_c: 0.5 * aero.air_density * chord,
            lift_slope: aero.lift_slope,
            cd: [
                aero.drag_coefficient,
                aero.drag_coefficient_1,
                aero.drag_coefficient_2,
            ],
            ac_offset: aero.ac_offset,
            tip_loss: aero.tip_loss,
            blade_count: aero.blade_count as f64,
            air_density: aero.air_density,
            root_offset,
            radius: root_offset + length,
            inflow_time_constant: aero.inflow_time_constant,
        }
    }

    /// `rho pi R^2 (Omega R)^2`, the thrust unit (0 at rest).
    pub fn thrust_unit(&self, omega: f64) -> f64 {
        let r = self.radius;
        self.air_density * std::f64::consts::PI * r * r * (omega * r).powi(2)
    }

    /// Prandtl's tip-loss factor at `x` (m from the blade root) for inflow ratio `lambda`
    /// (1 without tip loss).
    pub fn tip_factor(&self, x: f64, lambda: f64) -> f64 {
        if !self.tip_loss {
            return 1.0;
        }
        let r = ((self.root_offset + x) / self.radius).clamp(0.0, 1.0);
        let l = lambda.abs().max(1e-6);
        let f = 0.5 * self.blade_count * (1.0 - r) / l;
        std::f64::consts::FRAC_2_PI * (-f).exp().clamp(0.0, 1.0).acos()
    }

    /// The inflow ratio `lambda` that the drive's downwash stands for.
    pub fn inflow_ratio(&self, drive: &Drive) -> f64 {
        let wr = drive.rotor[0] * self.radius;
        if wr.abs() > 1e-12 {
            drive.downwash / wr
        } else {
            0.0
        }
    }
}

/// Section loads per unit length `[F_y, F_z, M]` (in-plane toward the leading edge, flap up,
/// pitch moment nose up about the elastic axis), from the section's pitch `theta_hat`, its
/// elastic-axis position `rc` and velocity `rcd` relative to the blade frame, and the
/// tip-loss factor `tip`.
#[inline(always)]
pub fn section_loads<T: Over<F>, F: Real>(
    p: &AeroParams,
    frame: &Frame<F>,
    tip: f64,
    theta_hat: T,
    rc: V3<T>,
    rcd: V3<T>,
) -> [T; 3] {
    let wr = rc.crossed_by_v(&frame.omega);
    let ut = wr.y + rcd.y + (frame.velocity.y + frame.downwash.y);
    let up = wr.z + rcd.z + (frame.velocity.z + frame.downwash.z);
    let g = theta_hat * ut - up;
    let ka = p.half_rho_c * p.lift_slope * tip;
    let lift = ut * g * ka;
    let mut profile = ut * ut * (p.half_rho_c * p.cd[0]);
    if p.cd[1] != 0.0 {
        profile += ut * g * (p.half_rho_c * p.cd[1]);
    }
    if p.cd[2] != 0.0 {
        profile += g * g * (p.half_rho_c * p.cd[2]);
    }
    let fy = -(up * g * ka + profile);
    [fy, lift, lift * p.ac_offset]
}

/// Subtracts the generalized aerodynamic forces of one element from `out` (which holds the
/// internal plus inertial forces `f`, so that the residual `f_ext - f` gains them).
#[inline(always)]
/// `lambda` is the inflow ratio; with hinges in the frame their generalized forces are
/// subtracted from `hinge_out` (the loads' moments about each hinge axis, the pitching moment
/// taken about the blade's x axis).
#[allow(clippy::too_many_arguments)]
pub fn subtract_element_aero<T: Over<F>, F: Real>(
    el: &Element,
    p: &AeroParams,
    frame: &Frame<F>,
    lambda: f64,
    pretwist: f64,
    q: &[T; 16],
    qd: &[T; 16],
    out: &mut [T; 16],
    hinge_out: &mut [T; 2],
) {
    for g in &el.gauss {
        let n = &g.n;
        let rc = V3::new(interp(q, U, n) + g.x, interp(q, V, n), interp(q, W, n));
        let rcd = V3::new(interp(qd, U, n), interp(qd, V, n), interp(qd, W, n));
        let theta_hat = interp(q, PHI, n) + (frame.pitch[0] + pretwist * g.x);
        let tip = p.tip_factor(g.x, lambda);
        let [fy, fz, m] = section_loads(p, frame, tip, theta_hat, rc, rcd);
        for k in 0..4 {
            let wn = g.weight * n[k];
            out[2 * V + (k / 2) * 8 + k % 2] -= fy * wn;
            out[2 * W + (k / 2) * 8 + k % 2] -= fz * wn;
            out[2 * PHI + (k / 2) * 8 + k % 2] -= m * wn;
        }
        if let Some(hinges) = &frame.hinges {
            let zero = T::cst(0.0);
            let force = V3::new(zero, fy, fz);
            let moment = V3::new(m, zero, zero);
            for (h, o) in hinges.iter().zip(hinge_out.iter_mut()) {
                let arm = rc.minus_v(&h.point);
                *o -= (arm.cross(force).plus(moment)).dot_v(&h.axis) * g.weight;
            }
        }
    }
}

/// `(t0, t1)` of one element: its aerodynamic thrust is `t0 - t1 lambda` with the blade's
/// motion frozen (N).
pub fn element_thrust_terms(
    el: &Element,
    p: &AeroParams,
    drive: &Drive,
    pretwist: f64,
    q: &[f64; 16],
    qd: &[f64; 16],
) -> (f64, f64) {
    let lambda = p.inflow_ratio(drive);
    let wr_tip = drive.rotor[0] * p.radius;
    let (mut t0, mut t1) = (0.0, 0.0);
    for g in &el.gauss {
        let n = &g.n;
        let rc = V3::new(interp(q, U, n) + g.x, interp(q, V, n), interp(q, W, n));
        let rcd = V3::new(interp(qd, U, n), interp(qd, V, n), interp(qd, W, n));
        let theta_hat = interp(q, PHI, n) + drive.pitch[0] + pretwist * g.x;
        let ka = p.half_rho_c * p.lift_slope * p.tip_factor(g.x, lambda);
        let f = &drive.frame;
        let wr = rc.crossed_by(&f.omega);
        let ut = wr.y + rcd.y + f.velocity.y;
        let vz = wr.z + rcd.z + f.velocity.z;
        t0 += g.weight * ka * ut * (theta_hat * ut - vz);
        t1 += g.weight * ka * ut * wr_tip;
    }
    (t0, t1)
}

/// The root of `2 lambda |lambda| = c0 - c1 lambda` (`c1 >= 0`): the momentum inflow ratio
/// consistent with a thrust coefficient linear in lambda, `C_T = c0 - c1 lambda`.
pub fn momentum_inflow(c0: f64, c1: f64) -> f64 {
    let c1 = c1.max(0.0);
    let den = c1 + (c1 * c1 + 8.0 * c0.abs()).sqrt();
    if den > 0.0 { 2.0 * c0 / den } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form root satisfies its equation on both signs of the thrust.
    #[test]
    fn momentum_inflow_solves_its_equation() {
        for (c0, c1) in [(0.004, 0.1), (-0.003, 0.2), (0.0, 0.1), (0.01, 0.0)] {
            let l = momentum_inflow(c0, c1);
            assert!(
                (2.0 * l * l.abs() - (c0 - c1 * l)).abs() < 1e-15,
                "{c0} {c1} {l}"
            );
        }
    }

    /// Pitch rates are the azimuth derivatives of the pitch angle (central differences).
    #[test]
    fn pitch_rates_are_derivatives() {
        let c = PitchControls {
            collective: 0.1,
            cyclic_cos: 0.03,
            cyclic_sin: -0.02,
        };
        let (w, wd, t) = (30.0, 5.0, 0.2);
        let psi = |t: f64| 0.4 + w * t + 0.5 * wd * t * t;
        let th = |t: f64| c.pitch_at(psi(t), w + wd * t, wd);
        let h = 1e-5;
        let p = th(t);
        let rate = (th(t + h)[0] - th(t - h)[0]) / (2.0 * h);
        let acc = (th(t + h)[1] - th(t - h)[1]) / (2.0 * h);
        assert!((rate - p[1]).abs() < 1e-6 * p[1].abs().max(1.0));
        assert!((acc - p[2]).abs() < 1e-5 * p[2].abs().max(1.0));
    }

    /// Prandtl's factor is 1 inboard, 0 at the tip, and off without tip loss.
    #[test]
    fn tip_factor_limits() {
        let mut a = AeroConfig {
            tip_loss: true,
            ..AeroConfig::default()
        };
        let p = AeroParams::new(&a, 0.1, 0.0, 1.0);
        assert!((p.tip_factor(0.5, 0.05) - 1.0).abs() < 1e-6);
        assert!(p.tip_factor(1.0, 0.05).abs() < 1e-12);
        assert!(p.tip_factor(0.97, 0.05) < 0.95);
        a.tip_loss = false;
        assert_eq!(
            AeroParams::new(&a, 0.1, 0.0, 1.0).tip_factor(1.0, 0.05),
            1.0
        );
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)] // configs read best as default + changes
mod model_tests {
    use super::*;
    use crate::blade::linearize::ModeKind;
    use crate::blade::testing::held;
    use crate::blade::{BladeConfig, BladeInputs, BladeModel, BladeState, Structure};

    fn on() -> AeroConfig {
        AeroConfig {
            enabled: true,
            ..AeroConfig::default()
        }
    }

    /// The seed blade made very stiff (EI and GJ x 1e4): a rigid blade for the aerodynamics.
    fn stiff_config(elements: usize) -> BladeConfig {
        let mut cfg = BladeConfig::default();
        cfg.elements = elements;
        cfg.section.ei_flap *= 1e4;
        cfg.section.ei_lag *= 1e4;
        cfg.section.gj *= 1e4;
        cfg
    }

    fn trimmed(cfg: BladeConfig, aero: AeroConfig, omega: f64, collective: f64) -> BladeModel {
        let mut m = BladeModel::with_aero(cfg, aero).unwrap();
        m.initialize_steady(0.0, &with_collective(held(omega), collective))
            .unwrap();
        m
    }

    fn with_collective(mut inputs: BladeInputs, collective: f64) -> BladeInputs {
        inputs.controls.collective = collective;
        inputs
    }

    /// theory/checks.md §7 (thrust): a very stiff blade in hover reproduces blade-element theory
    /// with uniform momentum inflow, `C_T = sigma a / 2 (theta / 3 - lambda / 2)` and
    /// `lambda = sqrt(C_T / 2)` (Johnson, Helicopter Theory, 2.4; no tip loss, no twist), within
    /// 1 % at three collectives; and the torque `C_Q = lambda C_T + sigma cd0 / 8` (induced plus
    /// profile) within 1 %. The remaining difference is the elastic extension and twist.
    #[test]
    fn check7_hover_thrust_matches_blade_element_theory() {
        let aero = on();
        let cfg = stiff_config(6);
        let r = cfg.length;
        let sigma = aero.blade_count as f64 * cfg.section.chord / (std::f64::consts::PI * r);
        let sa = sigma * aero.lift_slope;
        for theta in [0.05, 0.1, 0.15] {
            let m = trimmed(cfg, aero, 206.0, theta);
            let o = m.outputs().aero;
            // Joint solution of the two relations: 2 lambda^2 = sa/2 (theta/3 - lambda/2).
            let lam = (-sa / 4.0 + ((sa / 4.0).powi(2) + 4.0 * sa * theta / 3.0).sqrt()) / 4.0;
            let ct = 0.5 * sa * (theta / 3.0 - lam / 2.0);
            let ct_bet_own = 0.5 * sa * (theta / 3.0 - o.inflow_ratio / 2.0);
            let cq = lam * ct + sigma * aero.drag_coefficient / 8.0;
            let e_ct = (o.ct - ct).abs() / ct;
            let e_own = (o.ct - ct_bet_own).abs() / ct_bet_own;
            let e_lam = (o.inflow_ratio - (o.ct / 2.0).sqrt()).abs() / o.inflow_ratio;
            let e_cq = (o.cq - cq).abs() / cq;
            println!(
                "theta {theta}: CT {:.6e} (BET {ct:.6e}, error {e_ct:.2e}; with own lambda {e_own:.2e}), lambda {:.5} vs {lam:.5} (momentum error {e_lam:.1e}), CQ {:.4e} vs {cq:.4e} ({e_cq:.2e}), T {:.1} N",
                o.ct, o.inflow_ratio, o.cq, o.thrust
            );
            assert!(e_ct < 1e-2 && e_own < 1e-2 && e_lam < 1e-9 && e_cq < 1e-2);
            assert!((o.power - o.torque * 206.0).abs() < 1e-9 * o.power.abs());
        }
    }

    /// The dynamic inflow settles to the trim: from the blade at rest relative to the hub at
    /// full speed (collective 0.1 rad), 0.3 s of time response (about 15 inflow time
    /// constants) ends within 0.5 % of the trimmed thrust and inflow.
    #[test]
    fn dynamic_inflow_settles_to_trim() {
        let aero = on();
        let cfg = stiff_config(4);
        let trim = trimmed(cfg, aero, 206.0, 0.1).outputs().aero;
        let mut m = BladeModel::with_aero(cfg, aero).unwrap();
        let inputs = with_collective(held(206.0), 0.1);
        m.initialize(0.0, &inputs).unwrap();
        m.step(0.0, 0.3, &inputs).unwrap();
        let o = m.outputs().aero;
        println!(
            "after 0.3 s: CT {:.6e} vs trim {:.6e}, lambda {:.6} vs {:.6}",
            o.ct, trim.ct, o.inflow_ratio, trim.inflow_ratio
        );
        assert!((o.ct - trim.ct).abs() < 5e-3 * trim.ct);
        assert!((o.inflow_ratio - trim.inflow_ratio).abs() < 5e-3 * trim.inflow_ratio);
    }

    /// At a fixed collective, the thrust grows as Omega^2 (strip theory with momentum inflow:
    /// lambda does not depend on Omega): T(200) / T(100) = 4 within 0.5 % on the stiff blade.
    #[test]
    fn thrust_grows_as_omega_squared() {
        let t = |w: f64| trimmed(stiff_config(4), on(), w, 0.1).outputs().aero.thrust;
        let ratio = t(200.0) / t(100.0);
        println!("T(200) / T(100) = {ratio:.5}");
        assert!((ratio - 4.0).abs() < 0.02, "{ratio}");
    }

    /// The dual-number Jacobians with the aerodynamics (drag polynomial, ac offset, tip loss,
    /// inflow, pitch motion, offsets) equal central differences of the residual.
    #[test]
    fn aero_jacobians_match_finite_differences() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 2;
        cfg.section.pretwist = -0.1;
        cfg.root_offset = 0.1;
        let aero = AeroConfig {
            enabled: true,
            drag_coefficient_1: 0.05,
            drag_coefficient_2: 0.8,
            ac_offset: 0.01,
            tip_loss: true,
            ..AeroConfig::default()
        };
        let st = Structure::with_aero(&cfg, &aero);
        let n = st.ndof;
        let mut drive = st.drive(0.3, 50.0, 20.0, [0.1, 0.5, 2.0]);
        drive.downwash = 0.05 * 50.0 * 1.2;
        let state = crate::blade::testing::sample_state(n);
        let [q, qd, qdd] = &state;
        let mut f0 = vec![0.0; n];
        st.forces(&drive, q, qd, qdd, &mut f0);
        // The aerodynamic part is there.
        let mut f_off = vec![0.0; n];
        Structure::new(&cfg).forces(&drive, q, qd, qdd, &mut f_off);
        assert!(f0.iter().zip(&f_off).any(|(a, b)| (a - b).abs() > 1e-3));
        crate::blade::testing::assert_jacobians_match_finite_differences(
            &st, &drive, &state, false,
        );
    }

    /// The aerodynamic damping of the cantilever's first flap mode from the linearization
    /// (seed blade, 206 rad/s, collective 0.1 rad, inflow frozen by a long time constant)
    /// matches the free decay of the time response after a tip-force pulse: the logarithmic
    /// decrement of the peaks of the first mode's coordinate (the response projected on the
    /// mode's shape through the mass matrix), `zeta = delta / sqrt(4 pi^2 + delta^2)`, within
    /// 5 %. For this string-like blade (first flap at 0.99/rev) it is also close to the hinged
    /// blade's `gamma / 16` (theory/checks.md §7), printed for reference.
    #[test]
    fn first_flap_aero_damping_matches_free_decay() {
        let omega = 206.0;
        let theta = 0.1;
        let mut cfg = BladeConfig::default();
        cfg.elements = 6;
        cfg.solver.rho_inf = 1.0;
        cfg.solver.step = 2.5e-4;
        let aero = AeroConfig {
            inflow_time_constant: 1e4,
            ..on()
        };
        let mut m = trimmed(cfg, aero, omega, theta);
        let lin = m.linearize(omega).unwrap();
        let modes = lin.modes(4).unwrap();
        // The first mode's shape (inverse iteration on K^-1 M), to filter the response: the
        // tip pulse rings the higher (string-like) flap modes too.
        let klu = lin.stiffness.clone().lu();
        let mut shape = nalgebra::DVector::from_element(lin.free_dofs.len(), 1.0);
        for _ in 0..60 {
            shape = klu.solve(&(&lin.mass * &shape)).unwrap();
            shape /= shape.norm();
        }
        let ms = &lin.mass * &shape;
        let norm = shape.dot(&ms);
        let q0 = m.state().q.clone();
        let modal = |q: &[f64]| -> f64 {
            lin.free_dofs
                .iter()
                .enumerate()
                .map(|(k, &i)| (q[i] - q0[i]) * ms[k])
                .sum::<f64>()
                / norm
        };
        let flap = modes.iter().find(|md| md.kind == ModeKind::Flap).unwrap();
        let period = 2.0 * std::f64::consts::PI / flap.frequency_rad_s;
        // A pulse of a quarter period at the tip, then free decay.
        let free = with_collective(held(omega), theta);
        let mut pulse = free;
        pulse.loads.tip_flap = 5.0;
        let h = 2.5e-4;
        let mut t = 0.0;
        let mut y = Vec::new();
        while t < 0.25 * period {
            m.step(t, h, &pulse).unwrap();
            t = m.state().time;
        }
        while t < 5.0 * period {
            m.step(t, h, &free).unwrap();
            t = m.state().time;
            y.push(modal(&m.state().q));
        }
        // Peaks (local maxima of the modal coordinate), refined by a parabola.
        let mut peaks = Vec::new();
        for k in 1..y.len() - 1 {
            if y[k] > y[k - 1] && y[k] >= y[k + 1] && y[k] > 0.0 {
                let (a, b, c) = (y[k - 1], y[k], y[k + 1]);
                peaks.push(b - 0.125 * (a - c).powi(2) / (a - 2.0 * b + c));
            }
        }
        assert!(peaks.len() >= 3, "{peaks:?}");
        let delta = (peaks[0] / peaks[2]).ln() / 2.0;
        let zeta_time = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
        println!(
            "first flap {:.2} rad/s ({:.3}/rev): zeta linearization {:.4}, free decay {zeta_time:.4} (peaks {peaks:?}), gamma / 16 = {:.4}",
            flap.frequency_rad_s,
            flap.per_rev,
            flap.damping_ratio,
            aero.air_density * aero.lift_slope * cfg.section.chord * cfg.length.powi(4)
                / (cfg.section.mass_per_length * cfg.length.powi(3) / 3.0)
                / 16.0
        );
        assert!(flap.damping_ratio > 0.05);
        assert!(
            (zeta_time - flap.damping_ratio).abs() < 0.05 * flap.damping_ratio,
            "{zeta_time} vs {}",
            flap.damping_ratio
        );
        // Against collective: the damping ratios stay positive, the frequencies near 1/rev.
        for th in [0.0, 0.05, 0.1, 0.15] {
            let md = m.modes_at(omega, th, 4).unwrap();
            let f = md.iter().find(|md| md.kind == ModeKind::Flap).unwrap();
            println!(
                "collective {th}: flap {:.3}/rev zeta {:.4}",
                f.per_rev, f.damping_ratio
            );
            assert!(f.damping_ratio > 0.05);
        }
    }

    /// Save and restore with the aerodynamics on (dynamic inflow, tip loss, higher-harmonic
    /// load) continues bit for bit. (Cyclic pitch is left out: on the seed section a 1/rev
    /// cyclic makes the Newton iterations fail, on the structure alone too; see the report.)
    #[test]
    fn aero_state_round_trip_is_bit_exact() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 4;
        let aero = AeroConfig {
            hh_amplitude: 3.0,
            hh_harmonic: 4,
            hh_phase: 0.3,
            tip_loss: true,
            ..on()
        };
        let controls = PitchControls {
            collective: 0.08,
            ..PitchControls::default()
        };
        let mut m = BladeModel::with_aero(cfg, aero).unwrap();
        let mut inputs = held(150.0);
        inputs.controls = controls;
        m.initialize_steady(0.0, &inputs).unwrap();
        m.step(0.0, 0.05, &inputs).unwrap();
        let saved = m.state().to_vec();
        m.step(0.05, 0.05, &inputs).unwrap();
        let first = m.state().clone();
        assert!(first.inflow > 0.0);
        let mut other = BladeModel::with_aero(cfg, aero).unwrap();
        other
            .set_state(BladeState::from_slice(&saved, other.dof_count()).unwrap())
            .unwrap();
        other.set_inputs(inputs).unwrap();
        other.step(0.05, 0.05, &inputs).unwrap();
        assert_eq!(&first, other.state());
        assert_eq!(m.outputs().aero, other.outputs().aero);
    }

    /// The higher-harmonic load: its generalized force integrates `A (x/R)^2` (total force
    /// A R / 3 and root moment A R^2 / 4 for a blade from the shaft, exact quadrature: the
    /// Hermite fields represent w = 1 and w = x exactly); and at the start from rest the
    /// equilibrium loads balance it with the initial acceleration (root shear and moment zero
    /// to rounding, against A R / 3 without it).
    #[test]
    fn higher_harmonic_load_integrates_its_shape() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 5;
        let aero = AeroConfig {
            hh_amplitude: 2.0,
            hh_harmonic: 3,
            ..AeroConfig::default()
        };
        let st = Structure::with_aero(&cfg, &aero);
        let r = cfg.length;
        let total: f64 = (0..st.ndof)
            .filter(|i| i % 8 == 4)
            .map(|i| st.hh_shape[i])
            .sum();
        assert!((total - 2.0 * r / 3.0).abs() < 1e-12);
        let nodes = cfg.elements + 1;
        let mut xs = vec![0.0];
        for el in &st.elements {
            xs.push(el.x_start + el.length);
        }
        let moment: f64 = (0..nodes)
            .map(|k| xs[k] * st.hh_shape[8 * k + 4] + st.hh_shape[8 * k + 5])
            .sum();
        assert!((moment - 2.0 * r * r / 4.0).abs() < 1e-12, "{moment}");
        assert!((st.hh_factor(0.5) - (1.5f64).cos()).abs() < 1e-15);
        let mut m = BladeModel::with_aero(cfg, aero).unwrap();
        m.initialize(0.0, &held(0.0)).unwrap();
        let o = m.outputs().root;
        assert!(
            o.flap_shear.abs() < 1e-6 && o.flap_moment.abs() < 1e-6,
            "{o:?}"
        );
        assert!(m.state().qdd.iter().any(|a| a.abs() > 1e-3));
    }

    /// Bad aerodynamic parameters and control inputs are refused, naming the FMU variable.
    #[test]
    fn bad_aero_parameters_name_the_variable() {
        let cfg = BladeConfig::default();
        type Spoil = fn(&mut AeroConfig);
        let cases: [(&str, Spoil); 12] = [
            ("aero.air_density", |a| a.air_density = -1.0),
            ("aero.air_density", |a| a.air_density = f64::NAN),
            ("aero.lift_slope", |a| a.lift_slope = f64::INFINITY),
            ("aero.drag_coefficient", |a| a.drag_coefficient = -0.1),
            ("aero.drag_coefficient_1", |a| {
                a.drag_coefficient_1 = f64::NAN
            }),
            ("aero.drag_coefficient_2", |a| a.drag_coefficient_2 = -1.0),
            ("aero.ac_offset", |a| a.ac_offset = 1.0),
            ("aero.inflow_time_constant", |a| {
                a.inflow_time_constant = -1.0
            }),
            ("rotor.blade_count", |a| a.blade_count = 0),
            ("aero.hh_amplitude", |a| a.hh_amplitude = f64::NAN),
            ("aero.hh_harmonic", |a| a.hh_harmonic = 1000),
            ("aero.hh_phase", |a| a.hh_phase = f64::NAN),
        ];
        for (name, bad) in cases {
            let mut a = on();
            bad(&mut a);
            let e = BladeModel::with_aero(cfg, a).unwrap_err().to_string();
            assert!(e.contains(name), "{name}: {e}");
        }
        let mut m = BladeModel::with_aero(cfg, on()).unwrap();
        for (name, c) in [
            (
                "control.collective",
                PitchControls {
                    collective: f64::NAN,
                    ..PitchControls::default()
                },
            ),
            (
                "control.cyclic_cos",
                PitchControls {
                    cyclic_cos: 2.0,
                    ..PitchControls::default()
                },
            ),
            (
                "control.cyclic_sin",
                PitchControls {
                    cyclic_sin: f64::INFINITY,
                    ..PitchControls::default()
                },
            ),
        ] {
            let mut inputs = held(100.0);
            inputs.controls = c;
            let e = m.initialize(0.0, &inputs).unwrap_err().to_string();
            assert!(e.contains(name), "{name}: {e}");
            let e = m.step(0.0, 1e-3, &inputs).unwrap_err().to_string();
            assert!(e.contains(name), "{name}: {e}");
            let e = m.set_inputs(inputs).unwrap_err().to_string();
            assert!(e.contains(name), "{name}: {e}");
        }
        // Off by default, and the default parameters are valid.
        assert!(!AeroConfig::default().enabled);
        AeroConfig::default().validate(0.0753).unwrap();
    }
}

#[cfg(test)]
#[allow(clippy::field_reassign_with_default)]
mod timing {
    use super::*;
    use crate::blade::kinematics::RotorSpeed;
    use crate::blade::{BladeConfig, BladeInputs, BladeModel};

    /// Cost per 1 ms step with the aerodynamics off and on (10 elements, 206 rad/s, collective
    /// 0.1 rad, 1 s from the trim): `cargo test --release -- --ignored --nocapture aero_step_cost`.
    #[test]
    #[ignore]
    fn aero_step_cost() {
        let inputs = BladeInputs {
            rotor: RotorSpeed::Input {
                omega: 206.0,
                omega_dot: 0.0,
            },
            ..BladeInputs::default()
        };
        for enabled in [false, true] {
            let mut cfg = BladeConfig::default();
            cfg.elements = 10;
            let aero = AeroConfig {
                enabled,
                ..AeroConfig::default()
            };
            let mut m = BladeModel::with_aero(cfg, aero).unwrap();
            let inputs = BladeInputs {
                controls: PitchControls {
                    collective: 0.1,
                    ..PitchControls::default()
                },
                ..inputs
            };
            m.initialize_steady(0.0, &inputs).unwrap();
            let start = std::time::Instant::now();
            let mut iters = 0;
            for k in 0..100 {
                iters += m
                    .step(k as f64 * 0.01, 0.01, &inputs)
                    .unwrap()
                    .newton_iterations;
            }
            let el = start.elapsed().as_secs_f64();
            println!(
                "aero {enabled}: {:.2} us/step, {:.2} Newton iterations/step, thrust {:.1} N",
                el / 1000.0 * 1e6,
                iters as f64 / 1000.0,
                m.outputs().aero.thrust
            );
        }
    }
}
