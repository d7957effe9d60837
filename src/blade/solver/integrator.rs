//! The integrator's settings and scratch (theory/time_integration.md §1-§2, §5): the
//! generalized-alpha coefficients, the iteration matrix and the state it was built from, the
//! factored mass matrix, the work vectors and the device's integrator with its log. The solver's
//! files add its behaviour one way: [`newton`](super::newton) solves a step,
//! [`device_coupling`](super::device_coupling) couples the device through Newton, and
//! [`stepper`](super::stepper) advances a communication step in substeps on top of both.

// Loops over several parallel per-unknown vectors read clearer with an index.
#![allow(clippy::needless_range_loop)]

use super::gen_alpha::GenAlpha;
use crate::blade::assembly::{DOF_PER_NODE, Structure};
use crate::blade::element::Drive;
use crate::blade::{BladeError, BladeState, SolverSettings, TangentAnchor};
use crate::device::Device;
use crate::numerics::banded::BorderedBand;

/// One internal step of the device at the horn tip: from `t0` to `t1` (s) with the horn tip's
/// height and rate `(w, w')` (m, m/s) at the two ends, which the device interpolates by the
/// cubic Hermite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeviceStep {
    pub t0: f64,
    pub t1: f64,
    pub start: (f64, f64),
    pub end: (f64, f64),
}

/// Work vectors of a step (allocated once).
#[derive(Clone, Debug)]
pub(super) struct Work {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    pub r: Vec<f64>,
}

/// The time integrator of a blade: its settings and scratch (nothing of it is state: a saved
/// [`BladeState`] resumes bit for bit in a fresh one).
#[derive(Clone, Debug)]
pub struct Integrator {
    pub(super) solver: SolverSettings,
    pub(super) coeffs: GenAlpha,
    pub(super) iteration: BorderedBand,
    pub(super) iteration_anchor: Option<TangentAnchor>,
    /// 1 / (length unit of the row): the error norm in force units.
    pub(super) inv_units: Vec<f64>,
    /// The unit of each unknown, the absolute scale of the step-size control's tolerance
    /// ([`dof_units`]).
    pub(super) dof_units: Vec<f64>,
    /// The state before the substep being tried (restored when it is rejected).
    pub(super) retry: BladeState,
    /// The largest scaled error estimate of the substeps of the step being tried.
    pub(super) step_error: f64,
    pub(super) work: Work,
    pub(super) backup: BladeState,
    /// Factored mass matrix of the undeformed blade (acceleration jumps at input changes).
    pub(super) mass0: BorderedBand,
    /// Its diagonal, for the Newton error measure.
    pub(super) mass_diag: Vec<f64>,
    /// The diagonal of the iteration matrix in use (before factorization): the Newton error
    /// measure.
    pub(super) iteration_diag: Vec<f64>,
    /// The generalized external forces of the inputs' loads.
    pub(super) f_ext: Vec<f64>,
    pub(super) refreshes: usize,
    pub(super) halvings: usize,
    /// The device's integrator (with the device in place of the link), its grid anchored at
    /// the state's record's origin; the device's state lives in the record.
    pub(super) device: Option<Device>,
    pub(super) device_refits: usize,
    /// Substeps kept at the last converged motion because a refit's Newton failed.
    pub(super) device_fallbacks: usize,
    /// Whether a refit's Newton failure may keep the substep (only once the substep has been
    /// halved as far as allowed).
    pub(super) device_fallback: bool,
    /// The device's internal steps, when logging is on ([`Integrator::log_device_steps`]).
    pub(super) device_log: Option<Vec<DeviceStep>>,
}

impl Integrator {
    /// The integrator of `structure` with the settings `solver`.
    pub fn new(structure: &Structure, solver: SolverSettings) -> Result<Self, BladeError> {
        let n = structure.ndof;
        let inv_units = structure.row_units().iter().map(|u| 1.0 / u).collect();
        let dof_units = dof_units(structure);
        let mut mass0 = BorderedBand::new(n, structure.hinge_dofs, 15, 15);
        let zero = vec![0.0; n];
        structure.jacobian(
            &Drive::default(),
            &zero,
            &zero,
            &zero,
            [0.0, 0.0, 1.0],
            |i, j, v| mass0.add(i, j, v),
        );
        let mut mass_diag = vec![0.0; n];
        for i in 0..n {
            if structure.fixed[i] {
                mass0.fix(i);
            }
            mass_diag[i] = mass0.diagonal(i).abs();
        }
        mass0.factor().map_err(|_| BladeError::Singular {
            time: 0.0,
            what: "mass matrix",
        })?;
        Ok(Self {
            solver,
            mass0,
            mass_diag,
            iteration_diag: vec![0.0; n],
            coeffs: GenAlpha::new(solver.rho_inf),
            iteration: BorderedBand::new(n, structure.hinge_dofs, 15, 15),
            iteration_anchor: None,
            inv_units,
            dof_units,
            retry: BladeState::zeros(n),
            step_error: 0.0,
            work: Work {
                q: vec![0.0; n],
                qd: vec![0.0; n],
                qdd: vec![0.0; n],
                r: vec![0.0; n],
            },
            backup: BladeState::zeros(n),
            f_ext: vec![0.0; n],
            refreshes: 0,
            halvings: 0,
            device: None,
            device_refits: 0,
            device_fallbacks: 0,
            device_fallback: false,
            device_log: None,
        })
    }
}

/// The unit of each unknown, the absolute scale of the step-size control's tolerance
/// (theory/time_integration.md §4): R for displacements, 1 rad for the slopes, the twist and
/// the hinge angles, and 1 rad over the shorter adjacent element's length for the twist rate
/// (whose error moves the twist inside the element by about that times the length).
fn dof_units(st: &Structure) -> Vec<f64> {
    let nodes = st.element_dofs / DOF_PER_NODE;
    let node_length = |k: usize| {
        let left = k.checked_sub(1).and_then(|e| st.elements.get(e));
        let right = st.elements.get(k).filter(|_| k + 1 < nodes);
        [left, right]
            .into_iter()
            .flatten()
            .map(|e| e.length)
            .fold(f64::INFINITY, f64::min)
    };
    (0..st.ndof)
        .map(|i| match i % DOF_PER_NODE {
            _ if i >= st.element_dofs => 1.0,
            0 | 2 | 4 => st.length,
            7 => 1.0 / node_length(i / DOF_PER_NODE).min(st.length),
            _ => 1.0,
        })
        .collect()
}
