//! The blade's configuration: geometry, section, mesh, hub and solver settings, with their
//! validation (errors name the FMU variable).

use super::BladeError;
use super::hub::ArticulatedHub;
use super::section::SectionProperties;
use serde::{Deserialize, Serialize};

/// Element count used when none is given (from the convergence study in the tests).
pub const DEFAULT_ELEMENTS: usize = 10;
/// Default tip-to-root element length ratio.
pub const DEFAULT_MESH_GRADING: f64 = 8.0;
/// Standard gravity, m/s^2: the force scale of the Newton tolerance (`m R g`).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Default `solver.tolerance`: see theory/time_integration.md §4 (the seed and articulated
/// cases stay at `solver.step`, their estimate peaking well below it).
pub const DEFAULT_TOLERANCE: f64 = 1e-3;

/// Numerical settings of the time integration (theory/time_integration.md §1, §2, §4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverSettings {
    /// Largest internal step, s (`solver.step`).
    pub step: f64,
    /// Spectral radius at infinite frequency, in [0, 1] (`solver.rho_inf`).
    pub rho_inf: f64,
    /// Newton tolerance, as a fraction of the blade's weight `m R g`.
    pub newton_tolerance: f64,
    /// Newton iterations per step before the iteration matrix is rebuilt (then once more).
    pub max_iterations: usize,
    /// Relative change of the rotor-speed terms of the iteration matrix that triggers a rebuild.
    pub tangent_refresh: f64,
    /// Local error tolerance of a step, relative and absolute (`solver.tolerance`): the RMS
    /// over the free unknowns of the step's error estimate, each scaled by
    /// `tolerance (unit + |q|)` (unit: R for displacements, 1 rad for rotations), is held at
    /// or below 1 (theory/time_integration.md §4).
    pub tolerance: f64,
    /// Smallest internal step the step-size control may take, s (`solver.min_step`).
    pub min_step: f64,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            step: 1e-3,
            rho_inf: 0.9,
            newton_tolerance: 1e-4,
            max_iterations: 25,
            tangent_refresh: 0.1,
            tolerance: DEFAULT_TOLERANCE,
            min_step: 1e-6,
        }
    }
}

/// Blade and hub configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BladeConfig {
    /// Blade length R from the root to the tip, m (`blade.length`).
    pub length: f64,
    pub section: SectionProperties,
    /// Number of finite elements (`blade.elements`).
    pub elements: usize,
    /// Radial distance of the blade root from the shaft (hingeless hub), or from the pitch
    /// bearing (articulated hub: `P`), m (`hub.blade_root_offset`).
    pub root_offset: f64,
    /// The fully articulated hub (`hub.type = articulated`); `None`: hingeless.
    pub articulated: Option<ArticulatedHub>,
    /// Gravity magnitude along hub -Z, m/s^2; 0 turns gravity off (default).
    pub gravity: f64,
    /// Stiffness-proportional (Kelvin-Voigt) structural damping coefficient, s (default 0).
    pub structural_damping: f64,
    /// Ratio of the tip element's length to the root element's (geometric grading toward
    /// the root, where a centrifugally stiffened blade has its bending boundary layer); 1 is a
    /// uniform mesh.
    pub mesh_grading: f64,
    pub solver: SolverSettings,
}

impl Default for BladeConfig {
    fn default() -> Self {
        Self {
            length: 1.1,
            section: SectionProperties::seed_blade(),
            elements: DEFAULT_ELEMENTS,
            root_offset: 0.0,
            articulated: None,
            gravity: 0.0,
            structural_damping: 0.0,
            mesh_grading: DEFAULT_MESH_GRADING,
            solver: SolverSettings::default(),
        }
    }
}

pub(crate) fn invalid(name: &'static str, value: f64, allowed: &str) -> BladeError {
    BladeError::InvalidParameter {
        name,
        value,
        allowed: allowed.into(),
    }
}

impl BladeConfig {
    /// Radial distance of the blade root from the shaft at zero hinge angles, m.
    pub fn root_radius(&self) -> f64 {
        match &self.articulated {
            None => self.root_offset,
            Some(h) => {
                h.flap_hinge_offset + h.lag_hinge_offset + h.pitch_link_offset + self.root_offset
            }
        }
    }

    /// Checks the configuration; errors name the FMU variable.
    pub fn validate(&self) -> Result<(), BladeError> {
        if !(self.length.is_finite() && self.length > 0.0 && self.length <= 100.0) {
            return Err(invalid("blade.length", self.length, "in (0, 100] m"));
        }
        self.section.validate()?;
        if !(1..=2000).contains(&self.elements) {
            return Err(invalid(
                "blade.elements",
                self.elements as f64,
                "an integer in [1, 2000]",
            ));
        }
        if (self.section.pretwist * self.length).abs() >= std::f64::consts::PI {
            return Err(invalid(
                "blade.pretwist",
                self.section.pretwist,
                "|pretwist * length| < pi rad",
            ));
        }
        if !(self.root_offset.is_finite()
            && self.root_offset >= 0.0
            && self.root_offset <= 10.0 * self.length)
        {
            return Err(invalid(
                "hub.blade_root_offset",
                self.root_offset,
                "in [0, 10 blade.length] m",
            ));
        }
        if let Some(h) = &self.articulated {
            h.validate(self.length)?;
        }
        if !(self.gravity.is_finite() && self.gravity >= 0.0 && self.gravity < 1000.0) {
            return Err(invalid(
                "gravity",
                self.gravity,
                "in [0, 1000) m/s^2 (0: off)",
            ));
        }
        if !(self.structural_damping.is_finite()
            && self.structural_damping >= 0.0
            && self.structural_damping < 1.0)
        {
            return Err(invalid(
                "blade.structural_damping",
                self.structural_damping,
                "in [0, 1) s",
            ));
        }
        if !(self.mesh_grading.is_finite()
            && self.mesh_grading >= 1.0
            && self.mesh_grading <= 1000.0)
        {
            return Err(invalid(
                "blade.mesh_grading",
                self.mesh_grading,
                "in [1, 1000]",
            ));
        }
        let s = &self.solver;
        if !(s.step.is_finite() && s.step >= 1e-7 && s.step <= 0.1) {
            return Err(invalid("solver.step", s.step, "in [1e-7, 0.1] s"));
        }
        if !(s.rho_inf.is_finite() && (0.0..=1.0).contains(&s.rho_inf)) {
            return Err(invalid("solver.rho_inf", s.rho_inf, "in [0, 1]"));
        }
        if !(s.newton_tolerance.is_finite() && s.newton_tolerance > 0.0 && s.newton_tolerance < 1.0)
        {
            return Err(invalid(
                "solver.newton_tolerance",
                s.newton_tolerance,
                "in (0, 1)",
            ));
        }
        if !(1..=200).contains(&s.max_iterations) {
            return Err(invalid(
                "solver.max_iterations",
                s.max_iterations as f64,
                "in [1, 200]",
            ));
        }
        if !(s.tangent_refresh.is_finite() && s.tangent_refresh > 0.0 && s.tangent_refresh <= 1.0) {
            return Err(invalid(
                "solver.tangent_refresh",
                s.tangent_refresh,
                "in (0, 1]",
            ));
        }
        if !(s.tolerance.is_finite() && s.tolerance >= 1e-10 && s.tolerance <= 1.0) {
            return Err(invalid("solver.tolerance", s.tolerance, "in [1e-10, 1]"));
        }
        if !(s.min_step.is_finite() && s.min_step >= 1e-9 && s.min_step <= s.step) {
            return Err(invalid(
                "solver.min_step",
                s.min_step,
                "in [1e-9 s, solver.step]",
            ));
        }
        Ok(())
    }
}
