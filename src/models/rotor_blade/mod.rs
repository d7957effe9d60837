//! RotorBlade.fmu: the rotating elastic blade of [`crate::blade`] (`theory/kinematics.md`,
//! `theory/structure.md`, `theory/aerodynamics.md`, `theory/device.md`,
//! `theory/time_integration.md`), hingeless or articulated with a rigid pitch link or the
//! impedance control device, with the seed's start-up or an input rotor speed, and external tip
//! and distributed loads as inputs.
//!
//! Glue only: [`enums`] (the Enumerations as Rust enums), [`table`] and [`table_io`] (the
//! variable table in sections, FMU.md names) with [`refs`] (the value references into it and
//! the builder that hands them out), [`mapping`] (values to the blade's configuration and
//! inputs), [`saved_state`] (the FMU state's fields, declared once for both directions), and
//! here the [`Model`] (stepping, outputs, saving and loading).

mod enums;
mod mapping;
mod refs;
mod saved_state;
mod table;
mod table_io;

pub use enums::{HubType, InitialState, PitchLinkType, RotorSpeedMode};
pub use refs::{MODE_COUNT, Refs};
pub use table::table;

use crate::blade::{BladeError, BladeModel, Mode, ModeKind, SpinUp};
use crate::fmi::enumeration::Enumeration;
use crate::fmi::logging::Logger;
use crate::fmi::model::{DefaultExperiment, Model, ModelInfo, StepError, Values};
use crate::fmi::serialization::{StateReader, StateWriter};
use crate::fmi::variables::Variable;
use crate::limits::number;
use mapping::{aero_config, config, controls};
use saved_state::SavedState;

const DOCUMENTATION: &str = r#"
<p>A rotating, uniform helicopter blade, hingeless or on a fully articulated hub, with elastic flap <i>w</i>, lag <i>v</i>,
twist <i>&phi;</i> and extension <i>u</i>, after the moderate-deflection theory of Hodges and
Dowell (NASA TN D-7818) that the seed paper follows. The inertial loads come from the exact
kinematics of the rotating hub frame (centrifugal, Coriolis and angular-acceleration terms); the
weak form from Hamilton's principle is discretized by Galerkin finite elements (cubic Hermite in
every field) and integrated by the implicit generalized-alpha method (Chung and Hulbert 1993)
with Newton iterations on a banded solver. Spanwise moments and shears are recovered from the
equilibrium of everything outboard of each station (seed Eqs. 4-6), which reads the root
boundary layer right on a coarse mesh.</p>
<p>With <code>hub.type = articulated</code> the blade hangs on flap and lag hinges with offsets
(seed Table 1); its root pitch is held by a rigid pitch link at the tip of the pitch horn (with
the pitch-flap and pitch-lag couplings of its geometry) or, with <code>device.pitch_link =
device</code>, by the semi-active impedance control device (seed Eqs. 14-15) whose swashplate
rests on the support spring <code>device.support_stiffness</code>.</p>
<p>Defaults: the seed's blade (Appendix C, NACA 0012 aluminium shell, 1.1 m) and manoeuvre
(20.6 rad/s<sup>2</sup> for 10 s, then 206 rad/s). Sources of truth: the project's theory manual
(documentation/theory/: kinematics, structure, aerodynamics, time integration) and its checks
(checks.md §1-§9: rotating cantilever frequencies of Wright et al. 1982 within 0.3%, lag and torsion
relations, statics, energy conservation, hover aerodynamics, convergence order).</p>
"#;

/// The RotorBlade FMU.
#[derive(Clone, Debug)]
pub struct RotorBlade {
    blade: BladeModel,
    /// The lowest modes at `modes.rotor_speed`.
    modes: Vec<Mode>,
    refs: Refs,
    speed_mode: RotorSpeedMode,
    spin_up: SpinUp,
    /// Accepted and rejected internal steps and Newton iterations since the initialization (part
    /// of the FMU state).
    counters: [f64; 3],
}

impl RotorBlade {
    /// The model with its parameters, before any initial state.
    fn build(values: &Values) -> Result<Self, String> {
        let refs = table().1;
        let blade = BladeModel::with_aero(config(values, &refs)?, aero_config(values, &refs))
            .map_err(|e| e.to_string())?;
        let controls = controls(values, &refs);
        controls.validate().map_err(|e| e.to_string())?;
        let omega = values.real(refs.modes_rotor_speed);
        SpinUp::SPEED
            .check("modes.rotor_speed", omega)
            .map_err(|e| e.to_string())?;
        let spin_up = SpinUp {
            acceleration: values.real(refs.spinup_acceleration),
            duration: values.real(refs.spinup_duration),
        };
        spin_up.validate().map_err(|e| e.to_string())?;
        let modes = blade
            .modes_at(omega, controls.collective, MODE_COUNT)
            .map_err(|e| {
                format!("the modes at modes.rotor_speed = {omega} rad/s could not be computed: {e}")
            })?;
        Ok(RotorBlade {
            blade,
            modes,
            speed_mode: values.enumeration(refs.speed_mode),
            spin_up,
            refs,
            counters: [0.0; 3],
        })
    }
}

/// An initialization that failed, naming the variables it depends on: a static solution that
/// does not exist (or a singular stiffness) is the parameters' doing, e.g. gravity on a blade at
/// rest whose hinges and pitch restraint hold nothing.
fn start_error(e: BladeError, start: InitialState, values: &Values, r: &Refs) -> String {
    match e {
        BladeError::NoEquilibrium { .. } | BladeError::Singular { .. } => {
            let what = match start {
                InitialState::Steady => "initial.state = steady: the static equilibrium",
                InitialState::Undeformed => "the initial static solution",
            };
            format!(
                "{what} under environment.gravity = {} m/s2 failed: {e}; \
                 what holds the blade against it (hub.flap_hinge_stiffness, hub.lag_hinge_stiffness, \
                 device.support_stiffness) is too weak for it, or set environment.gravity = 0",
                number(values.real(r.gravity))
            )
        }
        _ => e.to_string(),
    }
}

/// A Newton failure or a singular matrix may pass with a smaller step: the importer can retry
/// (fmi2Discard); anything else leaves the instance unusable (fmi2Error).
fn step_error(e: BladeError) -> StepError {
    match e {
        BladeError::NewtonFailure { .. }
        | BladeError::Singular { .. }
        | BladeError::StepTooSmall { .. } => StepError::Discard(e.to_string()),
        _ => StepError::Error(e.to_string()),
    }
}

impl Model for RotorBlade {
    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "RotorBlade",
            model_name: "RotorBlade",
            description: "Rotating elastic helicopter blade: nonlinear flap-lag-torsion-extension (Hodges-Dowell), finite elements, generalized-alpha",
            documentation: DOCUMENTATION,
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 15.0,
                step_size: 1e-3,
            },
            log_categories: &[(
                "logSolver",
                "Substeps, rejected substeps, Newton iterations, step halvings and tangent refreshes of each communication step",
            )],
        }
    }

    fn variables() -> Vec<Variable> {
        table().0
    }

    fn new(values: &Values, start_time: f64) -> Result<Self, String> {
        let mut model = RotorBlade::build(values)?;
        let inputs = model.inputs(values);
        let start: InitialState = values.enumeration(model.refs.initial_state);
        if start == InitialState::Steady {
            model.blade.initialize_steady(start_time, &inputs)
        } else {
            model.blade.initialize(start_time, &inputs)
        }
        .map_err(|e| start_error(e, start, values, &model.refs))?;
        Ok(model)
    }

    fn write_outputs(&self, values: &mut Values) {
        for (k, [f, z, kind]) in self.refs.modes.iter().enumerate() {
            let (freq, zeta, kind_value) = match self.modes.get(k) {
                Some(m) => (m.frequency_hz, m.damping_ratio, m.kind.value()),
                None => (0.0, 0.0, ModeKind::Axial.value()),
            };
            values.set_real(*f, freq);
            values.set_real(*z, zeta);
            values.set_integer(*kind, kind_value);
        }
        let o = self.blade.outputs();
        values.set_boolean(self.refs.device_engaged, o.device.engaged);
        for (vr, count) in self.refs.solver_counters.iter().zip(self.counters) {
            values.set_real(*vr, count);
        }
        for (vr, f) in &self.refs.scalar_outputs {
            values.set_real(*vr, f(&o));
        }
        for (k, fields) in self.refs.station_outputs.iter().enumerate() {
            for (vr, f) in fields {
                values.set_real(*vr, f(&o, k));
            }
        }
    }

    fn do_step(
        &mut self,
        values: &Values,
        time: f64,
        step: f64,
        log: &mut Logger,
    ) -> Result<(), StepError> {
        let inputs = self.inputs(values);
        let report = self.blade.step(time, step, &inputs).map_err(step_error)?;
        self.counters[0] += report.substeps as f64;
        self.counters[1] += report.rejected as f64;
        self.counters[2] += report.newton_iterations as f64;
        if log.enabled("logSolver") {
            log.debug(
                "logSolver",
                &format!(
                    "t = {time} s + {step} s: {} substeps, {} rejected, {} Newton iterations, {} halvings, {} tangent refreshes",
                    report.substeps, report.rejected, report.newton_iterations, report.halvings, report.tangent_refreshes
                ),
            );
        }
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        SavedState::of(self.blade.inputs(), self.blade.state(), self.counters).save(w);
    }

    fn load(values: &Values, r: &mut StateReader) -> Result<Self, String> {
        let mut model = RotorBlade::build(values)?;
        let saved = SavedState::load(r)?;
        let inputs = saved.inputs()?;
        let state = saved.blade_state(model.blade.dof_count())?;
        model.blade.set_state(state).map_err(|e| e.to_string())?;
        model.blade.set_inputs(inputs).map_err(|e| e.to_string())?;
        model.counters = saved.solver_counters;
        Ok(model)
    }
}

#[cfg(test)]
#[path = "state_format_tests.rs"]
mod state_format_tests;
