//! Simplified Newton on the displacement increment (theory/time_integration.md §2): the
//! iteration matrix `S = K + (gamma'/beta') C + M / beta'` of the exact Jacobian, factored by
//! the banded LU and kept over iterations and steps while it converges well; Hairer & Wanner's
//! rate-based convergence test on the loads each correction removes, `|S_ii dq_i|`, against
//! `solver.newton_tolerance` times the blade's weight `m R g` (times R or R^2 for moment-like
//! rows).

// Loops over several parallel per-unknown vectors read clearer with an index.
#![allow(clippy::needless_range_loop)]

use super::integrator::Integrator;
use crate::blade::assembly::Structure;
use crate::blade::element::Drive;
use crate::blade::{BladeError, BladeState, STANDARD_GRAVITY, TangentAnchor};

/// The previous step's Newton contraction above which the next step rebuilds the iteration
/// matrix. A fresh matrix contracts by about 1e-3 per iteration in the seed case, and the first
/// correction is some 1e5 times the tolerance (the predictor misses the stiff axial and
/// bending terms), so a contraction of 0.01 already costs a third iteration in most steps,
/// while a rebuild costs a few iterations at 10 elements and some 30 at 200. Measured in the
/// seed case's bench with the element-wise drift bound: 0.3 gave 2.5 to 4.2 Newton iterations
/// a step (10 to 200 elements), 0.01 gives 2.0 to 2.9 up to 100 elements and 3.9 at 200.
pub(super) const REBUILD_CONTRACTION: f64 = 0.01;
/// Relative difference of step lengths below which the iteration matrix is reused.
pub(super) const DT_REUSE_TOLERANCE: f64 = 1e-9;

impl Integrator {
    pub(super) fn build_iteration(
        &mut self,
        st: &Structure,
        time: f64,
        anchor: &TangentAnchor,
    ) -> Result<(), BladeError> {
        let (bp, gp) = self.coeffs.derivatives(anchor.dt);
        let band = &mut self.iteration;
        band.clear();
        st.jacobian(
            &anchor.drive,
            &anchor.q,
            &anchor.qd,
            &anchor.qdd,
            [1.0, gp / bp, 1.0 / bp],
            |i, j, v| band.add(i, j, v),
        );
        for i in 0..st.ndof {
            if st.fixed[i] {
                band.fix(i);
            }
            // Not below the inertia's (the matrix of a stiffness-softened iterate may have a
            // small diagonal); the fixed rows' are 1 and their corrections 0.
            self.iteration_diag[i] = band.diagonal(i).abs().max(self.mass_diag[i] / bp);
        }
        band.factor().map_err(|_| BladeError::Singular {
            time,
            what: "iteration matrix",
        })?;
        self.iteration_anchor = Some(anchor.clone());
        self.refreshes += 1;
        Ok(())
    }

    /// The change of the iteration matrix's rotor-speed terms relative to the matrix: the
    /// gyroscopic terms `~ h dOmega`, and the centrifugal tension's, bounded element by element.
    ///
    /// An element of length `l` gets from a tension change `dT = m d(Omega^2) R_tip^2 / 2` (the
    /// root's, the largest) the transverse stiffness change `~ dT / l`, against its own part of
    /// the matrix, mass `m l / (beta h^2)` plus bending `12 EI / l^3` (the smaller EI). Their
    /// ratio is a bound on the relative change of `x^T S x` (Rayleigh: the element parts add),
    /// and so on how much the stale matrix slows modified Newton. With the mass term alone it
    /// would be `beta (h R / l)^2 d(Omega^2) / 2`, which grows as the square of the element
    /// count and rebuilt the matrix that often on fine meshes; with the bending term it is
    /// largest at `l^4 = 12 EI beta h^2 / m` and bounded whatever the mesh.
    pub(super) fn speed_drift(&self, st: &Structure, from: &Drive, to: &Drive, dt: f64) -> f64 {
        let w0 = from.frame.omega.to_array();
        let w1 = to.frame.omega.to_array();
        let dw =
            ((w1[0] - w0[0]).powi(2) + (w1[1] - w0[1]).powi(2) + (w1[2] - w0[2]).powi(2)).sqrt();
        let n0: f64 = w0.iter().map(|v| v * v).sum();
        let n1: f64 = w1.iter().map(|v| v * v).sum();
        let tip = st.root_offset + st.length;
        let bh2 = self.coeffs.beta * dt * dt;
        let bending = 12.0 * st.sc.ei_flap.min(st.sc.ei_lag) / st.sc.m;
        let worst = st
            .elements
            .iter()
            .map(|e| {
                let l2 = e.length * e.length;
                1.0 / (l2 / bh2 + bending / l2)
            })
            .fold(0.0, f64::max);
        dt * dw + 0.5 * tip * tip * (n1 - n0).abs() * worst
    }

    /// Builds the iteration matrix at the work iterate with `drive` and step `dt`, and makes it
    /// the state's anchor (so that a restored state rebuilds the same matrix).
    pub(super) fn rebuild_at_work(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        drive: &Drive,
        dt: f64,
    ) -> Result<(), BladeError> {
        let anchor = TangentAnchor {
            q: self.work.q.clone(),
            qd: self.work.qd.clone(),
            qdd: self.work.qdd.clone(),
            drive: *drive,
            dt,
        };
        self.build_iteration(st, state.time, &anchor)?;
        state.anchor = Some(anchor);
        Ok(())
    }

    /// Newton iterations on the work vectors (already holding the predictor); `hh` is the
    /// factor of the higher-harmonic load at the end of the step.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn newton(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        drive: &Drive,
        hh: f64,
        dt: f64,
        t1: f64,
    ) -> Result<usize, BladeError> {
        let (bp, gp) = self.coeffs.derivatives(dt);
        let n = st.ndof;
        let max_it = self.solver.max_iterations;
        let mut rebuilds_left = max_it / 2;
        // Hairer & Wanner's rate memory, with a slow growth (instead of their power 0.8) so
        // that a step accepted after one iteration re-measures the rate every few steps.
        let mut eta = (state.newton_eta * 1.25).clamp(1e-6, 1.0);
        let f_ext_max = self.f_ext.iter().fold(0.0f64, |a, b| a.max(b.abs()))
            + st.hh_shape.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        let tol_force = (self.solver.newton_tolerance * st.sc.m * st.length * STANDARD_GRAVITY)
            .max(st.rounding_floor(drive, f_ext_max));
        let inv_tol = 1.0 / tol_force;
        let mut prev: Option<f64> = None;
        // Whether the matrix was just rebuilt (the rate across a rebuild is not a contraction
        // factor of one matrix: it only checks for divergence).
        let mut rebuilt = false;
        for k in 1..=max_it {
            let w = &mut self.work;
            st.forces(drive, &w.q, &w.qd, &w.qdd, &mut w.r);
            for i in 0..n {
                let r = if st.fixed[i] {
                    0.0
                } else {
                    st.external_row(&self.f_ext, hh, i) - w.r[i]
                };
                w.r[i] = r;
            }
            if w.r.iter().any(|v| !v.is_finite()) {
                return Err(BladeError::NonFinite { time: t1 });
            }
            self.iteration.solve(&mut w.r);
            let mut err: f64 = 0.0;
            for i in 0..n {
                let dq = w.r[i];
                w.q[i] += dq;
                w.qd[i] += dq * (gp / bp);
                w.qdd[i] += dq / bp;
                err = err.max((dq * self.iteration_diag[i] * self.inv_units[i]).abs());
            }
            // The error is that of the loads the correction removes, |S_ii dq_i| (inertial
            // M_ii dq''_i plus elastic K_ii dq_i), against the tolerance: the inertial part alone
            // would accept errors in the modes the step does not resolve (K_ii beta' >> M_ii,
            // axial and high bending modes) that come back as spurious loads in the next step.
            err *= inv_tol;
            if !err.is_finite() {
                return Err(BladeError::NonFinite { time: t1 });
            }
            if rebuilt {
                rebuilt = false;
                let pe = prev.unwrap_or(f64::INFINITY);
                if err >= pe {
                    return Err(BladeError::NewtonFailure {
                        time: t1,
                        iterations: k,
                        error: err,
                    });
                }
                prev = None;
            }
            if let Some(pe) = prev {
                let theta = if pe > 0.0 { err / pe } else { 0.0 };
                state.newton_theta = theta;
                if theta >= 1.0 {
                    // Diverging: a matrix rebuilt at this iterate would only carry the
                    // divergence on (and can come out non-finite). The caller retries with a
                    // matrix from the predictor, then with halved substeps.
                    return Err(BladeError::NewtonFailure {
                        time: t1,
                        iterations: k,
                        error: err,
                    });
                }
                if theta > 0.5 && rebuilds_left > 0 {
                    // Converging slowly: rebuild the matrix at the current iterate (full
                    // Newton step from here on), deterministic in the state.
                    rebuilds_left -= 1;
                    self.rebuild_at_work(st, state, drive, dt)?;
                    // The next correction (the first with the new matrix) must still be
                    // smaller than this one, or the iteration is diverging.
                    prev = Some(err);
                    rebuilt = true;
                    eta = 1.0;
                    continue;
                }
                eta = theta / (1.0 - theta);
            }
            if eta * err <= 1.0 || err <= 1e-3 {
                state.newton_eta = eta;
                if prev.is_none() {
                    state.newton_theta = 0.0;
                }
                return Ok(k);
            }
            prev = Some(err);
        }
        Err(BladeError::NewtonFailure {
            time: t1,
            iterations: max_it,
            error: prev.unwrap_or(f64::NAN),
        })
    }
}
