//! The beam element: internal and inertial generalized forces of one element
//! (theory/kinematics.md §3, theory/structure.md §1-§3), generic over the scalar so that the
//! same code gives the residual (`f64`) and its exact Jacobians
//! ([`Dual`](crate::numerics::dual::Dual)).
//!
//! Degrees of freedom per node: `[u, u', v, v', w, w', phi, phi']` (extension, lag, flap,
//! elastic twist, each with its slope), so an element has 16.
//!
//! **Strain energy** per unit length (Hodges & Dowell moderate deflection, seed Eqs. 9-13),
//! with `theta_hat = theta + phi`, `c, s = cos, sin theta_hat`:
//! - axial strain `eps = u' + v'^2/2 + w'^2/2`, trapeze term `tau = theta' phi' + phi'^2/2`,
//! - section curvatures `kz = v'' c + w'' s` (lag, about the section's normal axis) and
//!   `ky = w'' c - v'' s` (flap, about the chord),
//! - `2 U' = EA eps^2 + 2 EA k_A^2 eps tau + EB1 tau^2 + EI_z' kz^2 + EI_y' ky^2
//!   - 2 EA e_A eps kz - 2 EB2 tau kz + GJ phi'^2 + EC1 phi''^2`.
//!
//! Its derivatives are the seed's resultants: tension `N = dU'/d eps` (Eq. 10), `M_z' = dU'/dkz`
//! (Eq. 13), `M_y' = -dU'/dky` (Eq. 12), and the torque of Eq. 11. The weak form (Hamilton's
//! principle) is `delta U` of that density, term by term.
//!
//! **Inertia**: a point of the section is `r = r_c + eta e2 + xi e3` with the axis point
//! `r_c = (x + u, v, w)` and the seed's section vectors
//! `e2 = (-(v' c + w' s), c, s)`, `e3 = (v' s - w' c, -s, c)` (warping displacement neglected).
//! Its exact acceleration `a = a0 + alpha x r + omega x (omega x r) + 2 omega x r' + r''`
//! (kinematics module) integrated over the section with `m`, `m e`, `m k_m2^2` (chordwise) and
//! `m k_m1^2` (thickness-wise) gives the virtual work `int rho a . delta r dA` in closed form;
//! since `delta r` is the exact variation of the same field, this is Lagrange's equations of the
//! assumed field, with all centrifugal, Coriolis and Euler terms, and energy-consistent.

use super::hub::HingeAxis;
use super::kinematics::FrameMotion;
use super::section::SectionProperties;
use super::section_kinematics::{PHI, U, V, W, interp, section_kinematics};
use crate::numerics::dual::{Over, Real, V3};
use crate::numerics::hermite::Element;

/// Section constants in the form the element uses.
#[derive(Clone, Copy, Debug)]
pub struct SectionConstants {
    pub m: f64,
    pub me: f64,
    pub mk1: f64,
    pub mk2: f64,
    pub ea: f64,
    pub ea_ka2: f64,
    pub ea_ea: f64,
    pub eb1: f64,
    pub eb2: f64,
    pub ei_flap: f64,
    pub ei_lag: f64,
    pub gj: f64,
    pub ec1: f64,
    pub pretwist: f64,
    /// Stiffness-proportional (Kelvin-Voigt) damping coefficient, s.
    pub damping: f64,
}

impl SectionConstants {
    pub fn new(s: &SectionProperties, damping: f64) -> Self {
        Self {
            m: s.mass_per_length,
            me: s.mass_per_length * s.cg_offset,
            mk1: s.mass_per_length * s.k_m1_sq,
            mk2: s.mass_per_length * s.k_m2_sq,
            ea: s.ea,
            ea_ka2: s.ea * s.k_a_sq,
            ea_ea: s.ea * s.tension_axis_offset,
            eb1: s.eb1,
            eb2: s.eb2,
            ei_flap: s.ei_flap,
            ei_lag: s.ei_lag,
            gj: s.gj,
            ec1: s.ec1,
            pretwist: s.pretwist,
            damping,
        }
    }
}

/// Everything prescribed at one instant: frame motion and the root pitch (rigid pitch link).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// The blade frame's motion (for the articulated hub: at the state's hinge angles; the
    /// Newton iterations recompute it from `rotor` and the iterate's).
    pub frame: FrameMotion,
    /// Rotor speed and angular acceleration about the shaft, rad/s and rad/s^2.
    pub rotor: [f64; 2],
    /// The control pitch (swashplate: collective, cyclic and the root-pitch input), its rate
    /// and acceleration; `pitch` is the root's, which a rigid pitch link makes differ.
    pub controls: [f64; 3],
    /// Root pitch theta_root, its rate and acceleration (rad, rad/s, rad/s^2): the rigid
    /// pitch link's input plus the swashplate controls.
    pub pitch: [f64; 3],
    /// Uniform induced downwash `lambda Omega R` through the disk, m/s (aerodynamics).
    pub downwash: f64,
    /// The hub's Z axis (the shaft, up) in blade-frame components: the downwash's direction.
    pub up: V3<f64>,
    /// The impedance control device's force on the horn tip (hub +Z, N) as an affine function
    /// of the tip's height `w` (m) and its rate `w'` (m/s) at the drive's instant:
    /// `[f0, kw, cw]`, `F = f0 + kw w + cw w'` (zero without the device).
    pub device_force: [f64; 3],
}

impl Default for Drive {
    fn default() -> Self {
        Self {
            frame: FrameMotion::default(),
            rotor: [0.0; 2],
            controls: [0.0; 3],
            pitch: [0.0; 3],
            downwash: 0.0,
            up: V3::new(0.0, 0.0, 1.0),
            device_force: [0.0; 3],
        }
    }
}

/// The blade frame's motion as the element routines see it (blade-frame components), with
/// the root pitch; `F` is `f64` when the motion is given, or the unknowns' scalar when it
/// moves with them (the articulated hub's hinges).
#[derive(Clone, Copy, Debug)]
pub struct Frame<F> {
    pub omega: V3<F>,
    pub alpha: V3<F>,
    /// Velocity of the origin.
    pub velocity: V3<F>,
    /// Acceleration of the origin minus gravity: the uniform part of `a`.
    pub acceleration: V3<F>,
    /// Root pitch, its rate and acceleration.
    pub pitch: [F; 3],
    /// The downwash velocity `lambda Omega R` along the hub's Z axis.
    pub downwash: V3<F>,
    /// The flap and lag hinges (articulated hub): their generalized forces are wanted.
    pub hinges: Option<[HingeAxis<F>; 2]>,
}

impl<F: Real> Frame<F> {
    /// The frame of a drive whose motion is given (constants for any scalar).
    pub fn of(drive: &Drive) -> Self {
        let f = &drive.frame;
        let a0 = drive.origin_acceleration();
        let up = drive.up;
        Self {
            omega: V3::constant(f.omega),
            alpha: V3::constant(f.alpha),
            velocity: V3::constant(f.velocity),
            acceleration: V3::constant(a0),
            pitch: drive.pitch.map(F::cst),
            downwash: V3::constant(up.scale(drive.downwash)),
            hinges: None,
        }
    }
}

impl Drive {
    /// The acceleration of the frame origin minus gravity: the uniform part of `a`.
    fn origin_acceleration(&self) -> V3<f64> {
        let f = &self.frame;
        f.acceleration.minus(f.gravity)
    }
}

#[inline(always)]
fn scatter<T: Real>(
    out: &mut [T; 16],
    field: usize,
    g: &crate::numerics::hermite::GaussPoint,
    f0: T,
    f1: T,
    f2: Option<T>,
) {
    let idx = [2 * field, 2 * field + 1, 8 + 2 * field, 9 + 2 * field];
    for k in 0..4 {
        let mut v = f0 * g.n[k] + f1 * g.n1[k];
        if let Some(f2) = f2 {
            v += f2 * g.n2[k];
        }
        out[idx[k]] += v * g.weight;
    }
}

/// `alpha x r + omega x (omega x r) + 2 omega x r' + r''`.
#[inline(always)]
fn relative_acceleration<T: Over<F>, F: Real>(
    f: &Frame<F>,
    r: V3<T>,
    rd: V3<T>,
    rdd: V3<T>,
) -> V3<T> {
    let wr = r.crossed_by_v(&f.omega);
    r.crossed_by_v(&f.alpha)
        .plus(wr.crossed_by_v(&f.omega))
        .plus(rd.crossed_by_v(&f.omega).scale(2.0))
        .plus(rdd)
}

/// Internal plus inertial generalized forces of one element (external loads excluded):
/// `out = int [delta U' + rho a . delta r] dx` per element degree of freedom, and with hinges
/// in the frame their generalized forces `hinge_out` (the inertial virtual work of a rigid
/// rotation about each hinge: the strain energy does not change under it).
#[allow(clippy::too_many_arguments)]
pub fn element_forces<T: Over<F>, F: Real>(
    el: &Element,
    sc: &SectionConstants,
    f: &Frame<F>,
    q: &[T; 16],
    qd: &[T; 16],
    qdd: &[T; 16],
    out: &mut [T; 16],
    hinge_out: &mut [T; 2],
) {
    for o in out.iter_mut() {
        *o = T::cst(0.0);
    }
    let a0 = &f.acceleration;
    let damped = sc.damping > 0.0;
    for g in &el.gauss {
        let (n, n1, n2) = (&g.n, &g.n1, &g.n2);
        let u = interp(q, U, n);
        let u1 = interp(q, U, n1);
        let v = interp(q, V, n);
        let v1 = interp(q, V, n1);
        let v2 = interp(q, V, n2);
        let w = interp(q, W, n);
        let w1 = interp(q, W, n1);
        let w2 = interp(q, W, n2);
        let phi = interp(q, PHI, n);
        let phi1 = interp(q, PHI, n1);
        let phi2 = interp(q, PHI, n2);
        let ud = interp(qd, U, n);
        let vd = interp(qd, V, n);
        let vd1 = interp(qd, V, n1);
        let wd = interp(qd, W, n);
        let wd1 = interp(qd, W, n1);
        let phid = interp(qd, PHI, n);
        let udd = interp(qdd, U, n);
        let vdd = interp(qdd, V, n);
        let vdd1 = interp(qdd, V, n1);
        let wdd = interp(qdd, W, n);
        let wdd1 = interp(qdd, W, n1);
        let phidd = interp(qdd, PHI, n);

        let theta = f.pitch[0] + sc.pretwist * g.x;
        let (k, p) = section_kinematics(
            g.x, theta, f.pitch[1], u, v, w, v1, w1, phi, ud, vd, wd, vd1, wd1, phid,
        );
        let (c, s) = (k.c, k.s);
        let pd = phidd + f.pitch[2];
        let (edd2, edd3) = k.second_derivatives(p, pd, vd1, wd1, vdd1, wdd1);
        let rcdd = V3::new(udd, vdd, wdd);
        let mut ac = relative_acceleration(f, k.rc, k.rcd, rcdd);
        ac.x = ac.x + a0.x;
        ac.y = ac.y + a0.y;
        ac.z = ac.z + a0.z;
        let a2 = relative_acceleration(f, k.e2, k.ed2, edd2);
        let a3 = relative_acceleration(f, k.e3, k.ed3, edd3);

        // Inertial coefficients of delta u, v, w, v', w', phi.
        let big_a = ac.scale(sc.me).plus(a2.scale(sc.mk2));
        let big_b = a3.scale(sc.mk1);
        let fu = ac.x * sc.m + a2.x * sc.me;
        let fv = ac.y * sc.m + a2.y * sc.me;
        let fw = ac.z * sc.m + a2.z * sc.me;
        let fv1 = big_b.x * s - big_a.x * c;
        let fw1 = -(big_a.x * s) - big_b.x * c;
        let fphi = big_a.dot(k.e3) - big_b.dot(k.e2);

        // Strains and resultants.
        let tw = phi1 + sc.pretwist;
        let mut eps = u1 + (v1 * v1 + w1 * w1) * 0.5;
        let mut tau = phi1 * (phi1 * 0.5 + sc.pretwist);
        let kz = v2 * c + w2 * s;
        let ky = w2 * c - v2 * s;
        let (mut kz_e, mut ky_e, mut phi1_e, mut phi2_e) = (kz, ky, phi1, phi2);
        if damped {
            // Kelvin-Voigt: the resultants see strain + damping * strain rate.
            let b = sc.damping;
            let ud1 = interp(qd, U, n1);
            let vd2 = interp(qd, V, n2);
            let wd2 = interp(qd, W, n2);
            let phid1 = interp(qd, PHI, n1);
            let phid2 = interp(qd, PHI, n2);
            eps += (ud1 + v1 * vd1 + w1 * wd1) * b;
            tau += tw * phid1 * b;
            kz_e += (vd2 * c + wd2 * s + ky * p) * b;
            ky_e += (wd2 * c - vd2 * s - kz * p) * b;
            phi1_e += phid1 * b;
            phi2_e += phid2 * b;
        }
        let nn = eps * sc.ea + tau * sc.ea_ka2 - kz_e * sc.ea_ea;
        let tq = eps * sc.ea_ka2 + tau * sc.eb1 - kz_e * sc.eb2;
        let mz = kz_e * sc.ei_lag - eps * sc.ea_ea - tau * sc.eb2;
        let my = ky_e * sc.ei_flap;

        scatter(out, U, g, fu, nn, None);
        scatter(out, V, g, fv, fv1 + nn * v1, Some(mz * c - my * s));
        scatter(out, W, g, fw, fw1 + nn * w1, Some(mz * s + my * c));
        scatter(
            out,
            PHI,
            g,
            fphi + mz * ky - my * kz,
            tq * tw + phi1_e * sc.gj,
            Some(phi2_e * sc.ec1),
        );
        if let Some(hinges) = &f.hinges {
            // Virtual work of the rotation d(angle) about a hinge: each point moves by
            // axis x (r - point); per unit length F . (axis x (rc - point)) + the section's
            // moment about rc, e2 x A + e3 x B (A, B its first moments of acceleration).
            let force = V3::new(fu, fv, fw);
            let moment = k.e2.cross(big_a).plus(k.e3.cross(big_b));
            for (h, o) in hinges.iter().zip(hinge_out.iter_mut()) {
                let arm = k.rc.minus_v(&h.point);
                *o += (arm.cross(force).plus(moment)).dot_v(&h.axis) * g.weight;
            }
        }
    }
}

/// Energies of one element (J), for outputs and the energy check.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ElementEnergies {
    /// Kinetic energy of the absolute (inertial) motion.
    pub kinetic: f64,
    /// Kinetic energy of the motion relative to the blade frame, `T2`.
    pub relative_kinetic: f64,
    /// Kinetic energy of the transport (frame) velocity, `T0`.
    pub transport_kinetic: f64,
    /// Strain energy.
    pub strain: f64,
    /// Gravity potential (zero when gravity is off).
    pub gravity: f64,
}

impl std::ops::AddAssign for ElementEnergies {
    fn add_assign(&mut self, o: Self) {
        self.kinetic += o.kinetic;
        self.relative_kinetic += o.relative_kinetic;
        self.transport_kinetic += o.transport_kinetic;
        self.strain += o.strain;
        self.gravity += o.gravity;
    }
}

/// Energies of one element at a state.
pub fn element_energies(
    el: &Element,
    sc: &SectionConstants,
    drive: &Drive,
    q: &[f64; 16],
    qd: &[f64; 16],
) -> ElementEnergies {
    let f = &drive.frame;
    let mut e = ElementEnergies::default();
    let kin = |a: V3<f64>, b: V3<f64>, c3: V3<f64>| {
        0.5 * (sc.m * a.dot(a) + 2.0 * sc.me * a.dot(b) + sc.mk2 * b.dot(b) + sc.mk1 * c3.dot(c3))
    };
    for g in &el.gauss {
        let (n, n1, n2) = (&g.n, &g.n1, &g.n2);
        let theta = drive.pitch[0] + sc.pretwist * g.x;
        let (k, _) = section_kinematics(
            g.x,
            theta,
            drive.pitch[1],
            interp(q, U, n),
            interp(q, V, n),
            interp(q, W, n),
            interp(q, V, n1),
            interp(q, W, n1),
            interp(q, PHI, n),
            interp(qd, U, n),
            interp(qd, V, n),
            interp(qd, W, n),
            interp(qd, V, n1),
            interp(qd, W, n1),
            interp(qd, PHI, n),
        );
        let v0 = f.velocity;
        let tc = v0.plus(k.rc.crossed_by(&f.omega));
        let t2 = k.e2.crossed_by(&f.omega);
        let t3 = k.e3.crossed_by(&f.omega);
        e.relative_kinetic += g.weight * kin(k.rcd, k.ed2, k.ed3);
        e.transport_kinetic += g.weight * kin(tc, t2, t3);
        e.kinetic += g.weight * kin(tc.plus(k.rcd), t2.plus(k.ed2), t3.plus(k.ed3));
        let gv = f.gravity;
        e.gravity -= g.weight * (sc.m * gv.dot(k.rc) + sc.me * gv.dot(k.e2));

        let u1 = interp(q, U, n1);
        let v1 = interp(q, V, n1);
        let w1 = interp(q, W, n1);
        let v2 = interp(q, V, n2);
        let w2 = interp(q, W, n2);
        let phi1 = interp(q, PHI, n1);
        let phi2 = interp(q, PHI, n2);
        let eps = u1 + 0.5 * (v1 * v1 + w1 * w1);
        let tau = phi1 * (0.5 * phi1 + sc.pretwist);
        let kz = v2 * k.c + w2 * k.s;
        let ky = w2 * k.c - v2 * k.s;
        let u2 = sc.ea * eps * eps
            + 2.0 * sc.ea_ka2 * eps * tau
            + sc.eb1 * tau * tau
            + sc.ei_lag * kz * kz
            + sc.ei_flap * ky * ky
            - 2.0 * sc.ea_ea * eps * kz
            - 2.0 * sc.eb2 * tau * kz
            + sc.gj * phi1 * phi1
            + sc.ec1 * phi2 * phi2;
        e.strain += g.weight * 0.5 * u2;
    }
    e
}

/// Section state at a point of an element, for loads and outputs.
#[derive(Clone, Copy, Debug, Default)]
pub struct PointState {
    pub x: f64,
    /// Axis position `r_c = (x + u, v, w)`, m.
    pub rc: V3<f64>,
    /// The lever-arm position of the moderate-deflection theory, `(x, v, w)`: the axial strain
    /// is neglected against 1 in the arms, as in the strain energy of the element.
    pub arm: V3<f64>,
    /// Inertial force per unit length on the section, `-int rho a dA` (N/m).
    pub inertial_force: V3<f64>,
    /// Inertial moment per unit length about the axis point, `-int rho (r - r_c) x a dA` (N).
    pub inertial_moment: V3<f64>,
    /// Elastic flap and lag bending moments (the `EI w''` route, N m, blade axes).
    pub elastic_flap_moment: f64,
    pub elastic_lag_moment: f64,
    /// Elastic tension `N` and torque (N, N m).
    pub elastic_tension: f64,
    pub elastic_torque: f64,
    /// Field values u, v, w, phi.
    pub fields: [f64; 4],
    /// Axis velocity relative to the blade frame `r_c' = (u', v', w')`, m/s.
    pub rcd: V3<f64>,
    /// Section pitch `theta + phi` (root pitch, pretwist, elastic twist), rad.
    pub theta_hat: f64,
}

/// The section state at local coordinate `s` in [0, 1] of element `el`.
pub fn point_state(
    el: &Element,
    sc: &SectionConstants,
    drive: &Drive,
    q: &[f64; 16],
    qd: &[f64; 16],
    qdd: &[f64; 16],
    s_local: f64,
) -> PointState {
    let (n, n1, n2) = crate::numerics::hermite::shape(s_local, el.length);
    let x = el.x_start + s_local * el.length;
    let f = Frame::<f64>::of(drive);
    let f = &f;
    let a0 = drive.origin_acceleration();
    let (u, v, w, phi) = (
        interp(q, U, &n),
        interp(q, V, &n),
        interp(q, W, &n),
        interp(q, PHI, &n),
    );
    let (v1, w1) = (interp(q, V, &n1), interp(q, W, &n1));
    let (vd1, wd1) = (interp(qd, V, &n1), interp(qd, W, &n1));
    let (vdd1, wdd1) = (interp(qdd, V, &n1), interp(qdd, W, &n1));
    let theta = drive.pitch[0] + sc.pretwist * x;
    let (k, p) = section_kinematics(
        x,
        theta,
        drive.pitch[1],
        u,
        v,
        w,
        v1,
        w1,
        phi,
        interp(qd, U, &n),
        interp(qd, V, &n),
        interp(qd, W, &n),
        vd1,
        wd1,
        interp(qd, PHI, &n),
    );
    let (c, s) = (k.c, k.s);
    let pd = interp(qdd, PHI, &n) + drive.pitch[2];
    let (edd2, edd3) = k.second_derivatives(p, pd, vd1, wd1, vdd1, wdd1);
    let rcdd = V3::new(interp(qdd, U, &n), interp(qdd, V, &n), interp(qdd, W, &n));
    let mut ac = relative_acceleration(f, k.rc, k.rcd, rcdd);
    ac.x += a0.x;
    ac.y += a0.y;
    ac.z += a0.z;
    let a2 = relative_acceleration(f, k.e2, k.ed2, edd2);
    let a3 = relative_acceleration(f, k.e3, k.ed3, edd3);
    let force = ac.scale(-sc.m).plus(a2.scale(-sc.me));
    // -int rho (eta e2 + xi e3) x (ac + eta a2 + xi a3)
    let moment =
        k.e2.cross(ac)
            .scale(-sc.me)
            .plus(k.e2.cross(a2).scale(-sc.mk2))
            .plus(k.e3.cross(a3).scale(-sc.mk1));

    let u1 = interp(q, U, &n1);
    let (v2, w2) = (interp(q, V, &n2), interp(q, W, &n2));
    let phi1 = interp(q, PHI, &n1);
    let phi2d = interp(q, PHI, &n2);
    let eps = u1 + 0.5 * (v1 * v1 + w1 * w1);
    let tau = phi1 * (0.5 * phi1 + sc.pretwist);
    let kz = v2 * c + w2 * s;
    let ky = w2 * c - v2 * s;
    let nn = eps * sc.ea + tau * sc.ea_ka2 - kz * sc.ea_ea;
    let tq = eps * sc.ea_ka2 + tau * sc.eb1 - kz * sc.eb2;
    let mz = kz * sc.ei_lag - eps * sc.ea_ea - tau * sc.eb2;
    let my = ky * sc.ei_flap;
    let _ = phi2d;
    PointState {
        x,
        rc: k.rc,
        arm: V3::new(x, k.rc.y, k.rc.z),
        inertial_force: force,
        inertial_moment: moment,
        // Section moments (about the chord: flap; about the normal: lag) turned to blade axes.
        elastic_flap_moment: my * c + mz * s,
        elastic_lag_moment: mz * c - my * s,
        elastic_tension: nn,
        elastic_torque: tq * (phi1 + sc.pretwist) + sc.gj * phi1,
        fields: [u, v, w, phi],
        rcd: k.rcd,
        theta_hat: theta + phi,
    }
}
