//! The discretized structure (theory/structure.md §3-§5): the graded mesh of cubic Hermite
//! elements, the map of unknowns (eight per node, then the articulated hub's flap and lag and,
//! with the device, the root pitch), the residual `f(q, q', q'')` of the internal, inertial and
//! aerodynamic forces, and the generalized external forces.

// Loops over several parallel per-unknown vectors read clearer with an index.
#![allow(clippy::needless_range_loop)]

use super::root::{DevicePitch, RootPitch, hinged_frame, link_pitch, set_hinged_frame};
use crate::blade::aero::{
    AeroConfig, AeroParams, element_thrust_terms, momentum_inflow, subtract_element_aero,
};
use crate::blade::element::{Drive, Frame, SectionConstants, element_forces};
use crate::blade::hub::{ArticulatedHub, HingeAxis, HubGeometry, blade_frame};
use crate::blade::kinematics::RigidMotion;
use crate::blade::pitch_link::{HornHeightJet, PitchLinkGeometry};
use crate::blade::stations::{self, StationTable};
use crate::blade::{BladeConfig, BladeInputs, BladeState, ExternalLoads, STANDARD_GRAVITY};
use crate::numerics::dual::{Real, V3};
use crate::numerics::hermite::Element;

/// Unknowns per node: `[u, u', v, v', w, w', phi, phi']`.
pub const DOF_PER_NODE: usize = 8;
/// The row of the root's elastic twist (fixed: the root pitch carries the pitch).
pub(super) const ROOT_TWIST_ROW: usize = 6;

/// The discretized structure: what does not change during a simulation.
#[derive(Clone, Debug)]
pub struct Structure {
    pub sc: SectionConstants,
    pub elements: Vec<Element>,
    pub ndof: usize,
    /// Unknowns of the elements' nodes (the first ones); the articulated hub's flap and lag
    /// angles follow them (`ndof = element_dofs + hinge_dofs`).
    pub element_dofs: usize,
    pub hinge_dofs: usize,
    /// The articulated hub and its chain's geometry (None: hingeless).
    pub hub: Option<(ArticulatedHub, HubGeometry)>,
    /// What holds the root pitch.
    pub pitch: RootPitch,
    pub fixed: Vec<bool>,
    pub length: f64,
    /// Radial distance of the root from the shaft at zero hinge angles, m.
    pub root_offset: f64,
    pub gravity: f64,
    /// The aerodynamics (None when off).
    pub aero: Option<AeroParams>,
    /// Generalized force of the higher-harmonic lift at unit `cos(N psi + phase)` (empty when
    /// its amplitude is zero), with `N` and the phase.
    pub hh_shape: Vec<f64>,
    pub hh_harmonic: f64,
    pub hh_phase: f64,
}

impl Structure {
    /// The structure without aerodynamics.
    pub fn new(config: &BladeConfig) -> Self {
        Self::with_aero(config, &AeroConfig::default())
    }

    /// The structure with the aerodynamics of `aero` (when enabled) and its higher-harmonic
    /// excitation (when its amplitude is not zero).
    pub fn with_aero(config: &BladeConfig, aero: &AeroConfig) -> Self {
        let ne = config.elements;
        // Geometric grading: h_k = h_0 r^k with r^(ne - 1) = mesh_grading.
        let ratio = if ne > 1 {
            config.mesh_grading.powf(1.0 / (ne - 1) as f64)
        } else {
            1.0
        };
        let weights: Vec<f64> = (0..ne).map(|k| ratio.powi(k as i32)).collect();
        let total: f64 = weights.iter().sum();
        let mut x = 0.0;
        let mut elements = Vec::with_capacity(ne);
        for (k, w) in weights.iter().enumerate() {
            let h = if k + 1 == ne {
                config.length - x
            } else {
                config.length * w / total
            };
            elements.push(Element::new(x, h));
            x += h;
        }
        let element_dofs = DOF_PER_NODE * (ne + 1);
        let hub = config
            .articulated
            .map(|h| (h, h.geometry(config.root_offset)));
        let pitch = RootPitch::of(hub.as_ref().map(|(h, _)| h), element_dofs);
        let hinge_dofs = if hub.is_some() {
            2 + pitch.unknowns()
        } else {
            0
        };
        let ndof = element_dofs + hinge_dofs;
        let mut fixed = vec![false; ndof];
        if let Some((h, _)) = &hub {
            fixed[element_dofs] = h.flap.locked;
            fixed[element_dofs + 1] = h.lag.locked;
        }
        // Cantilever root: u = v = v' = w = w' = phi = 0 (seed, "Cantilever Blade Boundary
        // Conditions"); u' free; phi' = 0 (warping restraint) only with a warping rigidity.
        for k in [0, 2, 3, 4, 5, 6] {
            fixed[k] = true;
        }
        if config.section.ec1 > 0.0 {
            fixed[7] = true;
        }
        let root_radius = config.root_radius();
        let radius = root_radius + config.length;
        let mut hh_shape = Vec::new();
        if aero.hh_amplitude != 0.0 {
            hh_shape = vec![0.0; ndof];
            for (e, el) in elements.iter().enumerate() {
                for g in &el.gauss {
                    let p = aero.hh_lift(root_radius, radius, g.x) * g.weight;
                    let o = DOF_PER_NODE * e;
                    for (k, idx) in [4, 5, 12, 13].into_iter().enumerate() {
                        hh_shape[o + idx] += p * g.n[k];
                    }
                }
            }
        }
        let mut structure = Self {
            sc: SectionConstants::new(&config.section, config.structural_damping),
            elements,
            ndof,
            element_dofs,
            hinge_dofs,
            pitch,
            hub,
            fixed,
            length: config.length,
            root_offset: root_radius,
            gravity: config.gravity,
            aero: aero
                .enabled
                .then(|| AeroParams::new(aero, config.section.chord, root_radius, config.length)),
            hh_shape,
            hh_harmonic: aero.hh_harmonic as f64,
            hh_phase: aero.hh_phase,
        };
        if !structure.hh_shape.is_empty() {
            // The load's moments about the hinges (articulated hub), as for the external loads.
            let mut shape = std::mem::take(&mut structure.hh_shape);
            structure.add_hinge_moments(
                |x| (0.0, aero.hh_lift(root_radius, radius, x)),
                (0.0, 0.0),
                &mut shape,
            );
            structure.hh_shape = shape;
        }
        structure
    }

    /// The factor `cos(N psi + phase)` of the higher-harmonic load at azimuth `psi`.
    pub fn hh_factor(&self, psi: f64) -> f64 {
        if self.hh_shape.is_empty() {
            0.0
        } else {
            (self.hh_harmonic * psi + self.hh_phase).cos()
        }
    }

    /// External generalized force `f_ext + hh * hh_shape` of row `i`.
    #[inline(always)]
    pub fn external_row(&self, f_ext: &[f64], hh: f64, i: usize) -> f64 {
        if self.hh_shape.is_empty() {
            f_ext[i]
        } else {
            f_ext[i] + hh * self.hh_shape[i]
        }
    }

    /// `(c0, c1)`: the rotor thrust coefficient is `c0 - c1 lambda` with the blade's motion
    /// frozen (zero without aerodynamics or at rest).
    pub fn thrust_coefficient_terms(&self, drive: &Drive, q: &[f64], qd: &[f64]) -> (f64, f64) {
        let Some(p) = &self.aero else {
            return (0.0, 0.0);
        };
        let unit = p.thrust_unit(drive.rotor[0]);
        if unit <= 0.0 || !unit.is_finite() {
            return (0.0, 0.0);
        }
        let (mut t0, mut t1) = (0.0, 0.0);
        for (e, el) in self.elements.iter().enumerate() {
            let o = DOF_PER_NODE * e;
            let qe: &[f64; 16] = q[o..o + 16].try_into().expect("element slice");
            let qde: &[f64; 16] = qd[o..o + 16].try_into().expect("element slice");
            let (a, b) = element_thrust_terms(el, p, drive, self.sc.pretwist, qe, qde);
            t0 += a;
            t1 += b;
        }
        (p.blade_count * t0 / unit, p.blade_count * t1 / unit)
    }

    /// The momentum inflow ratio consistent with the blade's present motion (0 without
    /// aerodynamics).
    pub fn momentum_inflow(&self, drive: &Drive, q: &[f64], qd: &[f64]) -> f64 {
        let (c0, c1) = self.thrust_coefficient_terms(drive, q, qd);
        momentum_inflow(c0, c1)
    }

    /// The drive at azimuth `psi`: for the hingeless hub its frame; for the articulated one
    /// the frame at zero hinge angles (see [`at_hinges`](Self::at_hinges)).
    pub fn drive(&self, psi: f64, omega: f64, omega_dot: f64, pitch: [f64; 3]) -> Drive {
        let root = if self.hub.is_some() {
            0.0
        } else {
            self.root_offset
        };
        let mut d = Drive {
            frame: RigidMotion::hingeless(psi, omega, omega_dot, root).frame_motion(V3::new(
                0.0,
                0.0,
                -self.gravity,
            )),
            rotor: [omega, omega_dot],
            controls: pitch,
            pitch,
            downwash: 0.0,
            up: V3::new(0.0, 0.0, 1.0),
            device_force: [0.0; 3],
        };
        if self.hub.is_some() {
            let z = vec![0.0; self.ndof];
            self.at_hinges(&mut d, &z, &z, &z);
        }
        d
    }

    /// The hinge angle, rate and acceleration of hinge `k` (0 flap, 1 lag; 2 the root pitch
    /// with the device) in the unknowns.
    #[inline]
    pub(super) fn hinge_of<T: Real>(&self, q: &[T], qd: &[T], qdd: &[T], k: usize) -> [T; 3] {
        let i = self.element_dofs + k;
        [q[i], qd[i], qdd[i]]
    }

    /// Sets the drive's frame (and up direction) to the articulated hub's at the hinge motion
    /// in `q`, `qd`, `qdd` (nothing for the hingeless hub).
    pub fn at_hinges(&self, drive: &mut Drive, q: &[f64], qd: &[f64], qdd: &[f64]) {
        let Some((_, geometry)) = &self.hub else {
            return;
        };
        let theta = match &self.pitch {
            RootPitch::Device(_) => self.hinge_of(q, qd, qdd, 2),
            RootPitch::Controls | RootPitch::Link(_) => [0.0; 3],
        };
        set_hinged_frame(
            geometry,
            self.gravity,
            &self.pitch,
            drive,
            self.hinge_of(q, qd, qdd, 0),
            self.hinge_of(q, qd, qdd, 1),
            theta,
        );
    }

    /// The frame the elements see: the drive's (hingeless hub), or the articulated hub's at
    /// the hinge motion `beta`, `zeta` (angle, rate, acceleration) in the unknowns' scalar.
    /// With the device the root pitch is `theta` (else unused).
    pub(super) fn frame<F: Real>(
        &self,
        drive: &Drive,
        beta: [F; 3],
        zeta: [F; 3],
        theta: [F; 3],
    ) -> Frame<F> {
        match &self.hub {
            None => Frame::of(drive),
            Some((_, geometry)) => hinged_frame(
                geometry,
                self.gravity,
                &self.pitch,
                drive,
                beta,
                zeta,
                theta,
            ),
        }
    }

    /// The rigid pitch link (None without one).
    pub fn pitch_link(&self) -> Option<&PitchLinkGeometry> {
        self.pitch.link()
    }

    /// The impedance control device in place of the link (None without one).
    pub fn device(&self) -> Option<&DevicePitch> {
        self.pitch.device()
    }

    /// The unknown of the root pitch (with the device in place of the link).
    pub fn pitch_dof(&self) -> Option<usize> {
        self.device().map(DevicePitch::pitch_dof)
    }

    /// [`DevicePitch::horn_motion`] (None without the device).
    pub fn horn_motion(
        &self,
        controls: [f64; 3],
        q: &[f64],
        qd: &[f64],
    ) -> Option<(f64, f64, HornHeightJet)> {
        self.device().map(|d| d.horn_motion(controls, q, qd))
    }

    /// [`DevicePitch::static_force`] (zero without the device).
    pub fn device_static_force(&self, swashplate: f64) -> [f64; 3] {
        self.device()
            .map_or([0.0; 3], |d| d.static_force(swashplate))
    }

    /// [`DevicePitch::swashplate_rest`] ((0, 0) without the device).
    pub fn swashplate_rest(&self, controls: [f64; 3]) -> (f64, f64) {
        self.device()
            .map_or((0.0, 0.0), |d| d.swashplate_rest(controls))
    }

    /// [`DevicePitch::force_on_blade`] (0 without the device).
    pub fn device_force(&self, state: &BladeState, controls: [f64; 3]) -> f64 {
        self.device()
            .map_or(0.0, |d| d.force_on_blade(state, controls))
    }

    /// Hinge springs and dampers: `(stiffness, damping)` of hinge `k`.
    pub fn hinge_spring_of(&self, k: usize) -> (f64, f64) {
        self.hinge_spring(k)
    }

    pub(super) fn hinge_spring(&self, k: usize) -> (f64, f64) {
        match &self.hub {
            Some((h, _)) => {
                let hinge = if k == 0 { h.flap } else { h.lag };
                (hinge.stiffness, hinge.damping)
            }
            None => (0.0, 0.0),
        }
    }

    /// Generalized forces on the hinge rows of loads along the undeformed blade at zero hinge
    /// angles: distributed `(lag, flap)` per unit length `load(x)`, and tip forces.
    fn add_hinge_moments(
        &self,
        load: impl Fn(f64) -> (f64, f64),
        tip: (f64, f64),
        out: &mut [f64],
    ) {
        let Some((_, geometry)) = &self.hub else {
            return;
        };
        let b = blade_frame::<f64>(geometry, 0.0, 0.0, [0.0; 3], [0.0; 3]);
        let moment = |x: f64, fy: f64, fz: f64, h: &HingeAxis<f64>| {
            let arm = V3::new(x - h.point.x, -h.point.y, -h.point.z);
            arm.cross(V3::new(0.0, fy, fz)).dot(h.axis)
        };
        for (k, h) in b.hinges.iter().enumerate() {
            let mut m = moment(self.length, tip.0, tip.1, h);
            for el in &self.elements {
                for g in &el.gauss {
                    let (fy, fz) = load(g.x);
                    m += g.weight * moment(g.x, fy, fz, h);
                }
            }
            out[self.element_dofs + k] += m;
        }
    }

    /// Internal plus inertial forces (no external loads): `out = f(q, q', q'')`.
    pub fn forces(&self, drive: &Drive, q: &[f64], qd: &[f64], qdd: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|v| *v = 0.0);
        let (beta, zeta) = if self.hub.is_some() {
            (self.hinge_of(q, qd, qdd, 0), self.hinge_of(q, qd, qdd, 1))
        } else {
            ([0.0; 3], [0.0; 3])
        };
        let theta = match &self.pitch {
            RootPitch::Device(_) => self.hinge_of(q, qd, qdd, 2),
            RootPitch::Controls | RootPitch::Link(_) => [0.0; 3],
        };
        let frame = self.frame(drive, beta, zeta, theta);
        let lambda = self.aero.map_or(0.0, |p| p.inflow_ratio(drive));
        let mut fe = [0.0; 16];
        let mut hinge = [0.0; 2];
        for (e, el) in self.elements.iter().enumerate() {
            let o = DOF_PER_NODE * e;
            let qe: &[f64; 16] = q[o..o + 16].try_into().expect("element slice");
            let qde: &[f64; 16] = qd[o..o + 16].try_into().expect("element slice");
            let qdde: &[f64; 16] = qdd[o..o + 16].try_into().expect("element slice");
            element_forces(el, &self.sc, &frame, qe, qde, qdde, &mut fe, &mut hinge);
            if let Some(p) = &self.aero {
                subtract_element_aero(
                    el,
                    p,
                    &frame,
                    lambda,
                    self.sc.pretwist,
                    qe,
                    qde,
                    &mut fe,
                    &mut hinge,
                );
            }
            for (r, f) in out[o..o + 16].iter_mut().zip(fe.iter()) {
                *r += f;
            }
        }
        if self.hub.is_some() {
            // The link's reaction: a hinge rotation turns the blade in pitch by dtheta/dangle,
            // against the loads' moment about the pitch axis, which the root twist's row holds.
            let gradient = match &self.pitch {
                RootPitch::Link(link) => link_pitch(link, drive.controls, beta, zeta).1.0,
                RootPitch::Controls | RootPitch::Device(_) => [0.0; 2],
            };
            let root_torque = out[ROOT_TWIST_ROW];
            for (k, angle) in [beta, zeta].iter().enumerate() {
                let (ks, cs) = self.hinge_spring(k);
                out[self.element_dofs + k] =
                    hinge[k] + ks * angle[0] + cs * angle[1] + gradient[k] * root_torque;
            }
            if let Some((w, w_dot, jet)) = self.horn_motion(drive.controls, q, qd) {
                // The root pitch's row: the loads' moment about the pitch axis (the root twist
                // row, a reaction while the other twist rows balance), and the device's force
                // F on the horn tip does the virtual work F dZ on flap, lag and pitch.
                let [f0, kw, cw] = drive.device_force;
                let force = f0 + kw * w + cw * w_dot;
                let i = self.element_dofs;
                out[i + 2] = root_torque;
                for k in 0..3 {
                    out[i + k] -= force * jet.gradient[k];
                }
            }
        }
    }

    /// Generalized external forces of the loads.
    pub fn external_forces(&self, loads: &ExternalLoads, out: &mut [f64]) {
        out.iter_mut().for_each(|v| *v = 0.0);
        let tip = DOF_PER_NODE * self.elements.len();
        out[tip + 2] += loads.tip_lag;
        out[tip + 4] += loads.tip_flap;
        let interp = |table: &StationTable, x: f64| stations::interpolate(table, self.length, x);
        let any = |t: &StationTable| t.iter().any(|v| *v != 0.0);
        self.add_hinge_moments(
            |x| {
                (
                    interp(&loads.station_lag, x),
                    interp(&loads.station_flap, x),
                )
            },
            (loads.tip_lag, loads.tip_flap),
            out,
        );
        if !(any(&loads.station_flap) || any(&loads.station_lag) || any(&loads.station_pitch)) {
            // The root twist row holds no load here, nor then the root pitch's.
            return;
        }
        for (e, el) in self.elements.iter().enumerate() {
            let o = DOF_PER_NODE * e;
            for g in &el.gauss {
                let loads_at = [
                    (2, interp(&loads.station_lag, g.x)),
                    (4, interp(&loads.station_flap, g.x)),
                    (6, interp(&loads.station_pitch, g.x)),
                ];
                for (field, p) in loads_at {
                    let idx = [field, field + 1, field + 8, field + 9];
                    for k in 0..4 {
                        out[o + idx[k]] += g.weight * p * g.n[k];
                    }
                }
            }
        }
        if let Some(i) = self.pitch_dof() {
            // The root pitch turns every section as a uniform twist would: its generalized
            // load is the root twist row's (the others balance their own).
            out[i] = out[ROOT_TWIST_ROW];
        }
    }

    /// Newton tolerance per row: `tol m R g`, times R for moment-like rows, R^2 for phi'.
    pub fn tolerances(&self, tol: f64) -> Vec<f64> {
        let f = tol * self.sc.m * self.length * STANDARD_GRAVITY;
        self.row_units().iter().map(|u| f * u).collect()
    }

    /// Length unit of each row's generalized force relative to a force (1, R or R^2).
    pub fn row_units(&self) -> Vec<f64> {
        let r = self.length;
        (0..self.ndof)
            .map(|i| match i % DOF_PER_NODE {
                _ if i >= self.element_dofs => r,
                0 | 2 | 4 => 1.0,
                7 => r * r,
                _ => r,
            })
            .collect()
    }

    /// A force below which rows cannot be resolved in double precision: rounding of the largest
    /// forces in play (centrifugal, Euler, gravity, external), N.
    pub fn rounding_floor(&self, drive: &Drive, f_ext_max: f64) -> f64 {
        let f = &drive.frame;
        let norm = |v: &V3<f64>| (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
        let w = norm(&f.omega);
        let r = self.length + self.root_offset;
        let accel = w * w * r + norm(&f.alpha) * r + norm(&f.acceleration) + norm(&f.gravity);
        1e3 * f64::EPSILON * (self.sc.m * self.length * accel + f_ext_max)
    }

    /// The drive at azimuth `psi` (rad), rotor speed `omega` (rad/s), acceleration `omega_dot`
    /// (rad/s^2) and inflow ratio `lambda`, with the controls of `inputs`: for the articulated
    /// hub the frame at the hinge motion of `state` (the Newton iterations recompute it at each
    /// iterate's), with the device the force it exerts at `state`.
    pub fn drive_at(
        &self,
        state: &BladeState,
        inputs: &BladeInputs,
        psi: f64,
        omega: f64,
        omega_dot: f64,
        lambda: f64,
    ) -> Drive {
        let mut d = self.drive(
            psi,
            omega,
            omega_dot,
            inputs.control_pitch(psi, omega, omega_dot),
        );
        if let Some(a) = &self.aero {
            d.downwash = lambda * omega * a.radius;
        }
        self.at_hinges(&mut d, &state.q, &state.qd, &state.qdd);
        if let Some(device) = self.device() {
            d.device_force = [device.force_on_blade(state, d.controls), 0.0, 0.0];
        }
        d
    }

    /// The drive (frame motion, pitch and inflow) at the time of `state` with `inputs`.
    pub fn drive_now(&self, state: &BladeState, inputs: &BladeInputs) -> Drive {
        let (omega, omega_dot) = inputs.rotor.speed(state.time, state.time);
        self.drive_at(state, inputs, state.azimuth, omega, omega_dot, state.inflow)
    }
}
