//! Step-size control of the blade's substeps (theory/time_integration.md §4): the local error
//! estimate of a generalized-alpha step and the controller that picks the next step from it.
//!
//! The estimate is Zienkiewicz and Xie's (1991) for the Newmark family,
//! `e = (beta - 1/6) h^2 (q''_{n+1} - q''_n)`: the cubic term of the displacement's Taylor series
//! that the step's `beta` gets wrong, `O(h^3)` like the scheme's local error, and a multiple of
//! the distance between the predictor (`q''_{n+1} = q''_n`) and the converged step. Each free
//! unknown is scaled by `tolerance (unit + |q|)` (the units of `integrator.rs`), and the
//! norm is the RMS over them. The controller is the
//! elementary one of that order, `h_new = h * clamp(SAFETY * err^(-1/3), MIN_FACTOR,
//! MAX_FACTOR)`, never above `solver.step`.

// Loops over several parallel per-unknown vectors read clearer with an index.
#![allow(clippy::needless_range_loop)]

use super::integrator::Integrator;
use crate::blade::BladeState;
use crate::blade::assembly::Structure;

/// The controller's safety factor on the step the estimate asks for.
const SAFETY: f64 = 0.9;
/// The largest shrink of one rejection (and of one accepted step's successor).
const MIN_FACTOR: f64 = 0.2;
/// The largest growth from one step to the next.
const MAX_FACTOR: f64 = 5.0;
/// The shrink after a step whose Newton failed (even halved, see `stepper.rs`).
pub(super) const FAILURE_FACTOR: f64 = 0.25;
/// The exponent of the controller: 1 / (order + 1) for the second-order scheme.
const EXPONENT: f64 = 1.0 / 3.0;

impl Integrator {
    /// The scaled RMS error estimate of the step of `dt` from `state` whose converged
    /// acceleration is in the work vectors (before it is accepted): 1 is the tolerance.
    pub(super) fn local_error(&self, st: &Structure, state: &BladeState, dt: f64) -> f64 {
        let c = (self.coeffs.beta - 1.0 / 6.0) * dt * dt;
        let tol = self.solver.tolerance;
        let w = &self.work;
        let mut sum = 0.0;
        let mut count = 0usize;
        for i in 0..st.ndof {
            if st.fixed[i] {
                continue;
            }
            let scale = tol * (self.dof_units[i] + w.q[i].abs().max(state.q[i].abs()));
            let e = c * (w.qdd[i] - state.qdd[i]) / scale;
            sum += e * e;
            count += 1;
        }
        if count == 0 {
            0.0
        } else {
            (sum / count as f64).sqrt()
        }
    }
}

/// The next step after a step of `h` with the scaled error `err` (accepted when `err <= 1`,
/// else the step to retry with).
pub(super) fn next_step(h: f64, err: f64) -> f64 {
    let factor = if err > 0.0 {
        (SAFETY * err.powf(-EXPONENT)).clamp(MIN_FACTOR, MAX_FACTOR)
    } else {
        MAX_FACTOR
    };
    h * factor
}

#[cfg(test)]
#[path = "step_control_tests.rs"]
mod tests;
