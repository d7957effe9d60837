//! The value references into RotorBlade's variable table, and the builder that hands them out
//! while the table is made section by section ([`super::table`], [`super::table_io`]), so that
//! the table and its references cannot disagree.

use crate::blade::{BladeOutputs, STATION_COUNT};
use crate::fmi::variables::Variable;

/// How many modes the FMU reports.
pub const MODE_COUNT: usize = 6;

/// Reads one output from the blade's outputs.
pub(super) type ScalarOutput = fn(&BladeOutputs) -> f64;
/// Reads one output of station k (0-based).
pub(super) type StationOutput = fn(&BladeOutputs, usize) -> f64;

/// The value references of the table, built together with it (see [`super::table`]).
#[derive(Clone, Debug, Default)]
pub struct Refs {
    // parameters
    pub(super) length: u32,
    pub(super) mass_per_length: u32,
    pub(super) ei_flap: u32,
    pub(super) ei_lag: u32,
    pub(super) gj: u32,
    pub(super) ea: u32,
    pub(super) k_m1_sq: u32,
    pub(super) k_m2_sq: u32,
    pub(super) k_a_sq: u32,
    pub(super) cg_offset: u32,
    pub(super) tension_axis_offset: u32,
    pub(super) eb1: u32,
    pub(super) eb2: u32,
    pub(super) ec1: u32,
    pub(super) chord: u32,
    pub(super) pretwist: u32,
    pub(super) elements: u32,
    pub(super) mesh_grading: u32,
    pub(super) structural_damping: u32,
    pub(super) root_offset: u32,
    pub(super) hub_type: u32,
    pub(super) flap_hinge_offset: u32,
    pub(super) lag_hinge_offset: u32,
    pub(super) pitch_link_offset: u32,
    pub(super) pitch_horn_length: u32,
    pub(super) flap_hinge_stiffness: u32,
    pub(super) flap_hinge_damping: u32,
    pub(super) lag_hinge_stiffness: u32,
    pub(super) lag_damper: u32,
    pub(super) pitch_link_type: u32,
    pub(super) swashplate_type: u32,
    /// The first of the `device.*` parameters ([`crate::models::device_table::parameter_variables`]).
    pub(super) device_first: u32,
    pub(super) device_engaged: u32,
    pub(super) gravity: u32,
    pub(super) speed_mode: u32,
    pub(super) spinup_acceleration: u32,
    pub(super) spinup_duration: u32,
    pub(super) initial_state: u32,
    pub(super) solver_step: u32,
    pub(super) rho_inf: u32,
    pub(super) newton_tolerance: u32,
    pub(super) solver_tolerance: u32,
    pub(super) min_step: u32,
    /// `solver.steps`, `solver.rejected_steps`, `solver.newton_iterations`.
    pub(super) solver_counters: [u32; 3],
    pub(super) modes_rotor_speed: u32,
    pub(super) aero_enabled: u32,
    pub(super) air_density: u32,
    pub(super) lift_slope: u32,
    pub(super) drag_coefficient: u32,
    pub(super) drag_coefficient_1: u32,
    pub(super) drag_coefficient_2: u32,
    pub(super) ac_offset: u32,
    pub(super) tip_loss: u32,
    pub(super) inflow_time_constant: u32,
    pub(super) blade_count: u32,
    pub(super) hh_amplitude: u32,
    pub(super) hh_harmonic: u32,
    pub(super) hh_phase: u32,
    /// `mode[k].frequency`, `.damping_ratio`, `.kind` (calculated parameters).
    pub(super) modes: [[u32; 3]; MODE_COUNT],
    // inputs
    pub(super) omega_input: u32,
    pub(super) omega_dot_input: u32,
    pub(super) tip_force_flap: u32,
    pub(super) tip_force_lag: u32,
    pub(super) collective: u32,
    pub(super) cyclic_cos: u32,
    pub(super) cyclic_sin: u32,
    pub(super) station_load: [[u32; 3]; STATION_COUNT],
    pub(super) swashplate_position_input: u32,
    pub(super) swashplate_velocity_input: u32,
    // outputs
    pub(super) scalar_outputs: Vec<(u32, ScalarOutput)>,
    pub(super) station_outputs: [Vec<(u32, StationOutput)>; STATION_COUNT],
}

/// A table and the value references into it, made in one pass so that they cannot disagree.
pub(super) struct Builder {
    vars: Vec<Variable>,
}

impl Builder {
    pub(super) fn add(&mut self, v: Variable) -> u32 {
        self.vars.push(v);
        (self.vars.len() - 1) as u32
    }
}

impl Builder {
    pub(super) fn new() -> Self {
        Builder { vars: Vec::new() }
    }

    /// The variables added so far, in value-reference order.
    pub(super) fn into_variables(self) -> Vec<Variable> {
        self.vars
    }
}
