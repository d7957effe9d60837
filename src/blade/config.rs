//! The blade's configuration: geometry, section, mesh, hub and solver settings, with their
//! validation (errors name the FMU variable).

use super::BladeError;
use super::hub::ArticulatedHub;
use super::section::SectionProperties;
use crate::limits::Limits;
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

impl SolverSettings {
    /// `solver.step`: 0.1 us to 0.1 s (100 steps of the seed's 1/rev period at the longest).
    pub const STEP: Limits = Limits::new(1e-7, 0.1, "s");
    /// `solver.rho_inf`: the generalized-alpha family's whole range.
    pub const RHO_INF: Limits = Limits::new(0.0, 1.0, "");
    /// `solver.newton_tolerance`: 1e-12 (near round-off of `m R g`) to 0.5.
    pub const NEWTON_TOLERANCE: Limits = Limits::new(1e-12, 0.5, "");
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

    /// `blade.length`: 0.1 m (a wind-tunnel model) to 20 m, beyond the largest helicopter
    /// blade (Mi-26: 16 m).
    pub const LENGTH: Limits = Limits::new(0.1, 20.0, "m");
    /// `blade.elements`: 1 to 60, so that initialization (statics and modes, about N^3.5) of
    /// every allowed mesh ends within seconds; the seed's case converges with 10.
    pub const ELEMENTS: Limits = Limits::new(1.0, 60.0, "");
    /// `blade.mesh_grading`: 1 (uniform) to 1000.
    pub const MESH_GRADING: Limits = Limits::new(1.0, 1000.0, "");
    /// `hub.blade_root_offset`: 0 to 20 m (a rotor's radius at most); further at most
    /// 10 blade.length.
    pub const ROOT_OFFSET: Limits = Limits::new(0.0, 20.0, "m");
    /// `environment.gravity`: 0 (off) to 100 m/s^2, ten standard gravities.
    pub const GRAVITY: Limits = Limits::new(0.0, 100.0, "m/s2");
    /// `blade.structural_damping`: 0 to 0.1 s, a damping ratio of 5 at 100 rad/s (beyond any
    /// structure's).
    pub const STRUCTURAL_DAMPING: Limits = Limits::new(0.0, 0.1, "s");

    /// Checks the configuration against the declared ranges, then the combinations; errors name
    /// the FMU variable at fault.
    pub fn validate(&self) -> Result<(), BladeError> {
        Self::LENGTH.check("blade.length", self.length)?;
        self.section.validate()?;
        Self::ELEMENTS.check("blade.elements", self.elements as f64)?;
        if (self.section.pretwist * self.length).abs() >= std::f64::consts::PI {
            return Err(invalid(
                "blade.pretwist",
                self.section.pretwist,
                "|pretwist * length| < pi rad",
            ));
        }
        Self::ROOT_OFFSET.check("hub.blade_root_offset", self.root_offset)?;
        if self.root_offset > 10.0 * self.length {
            return Err(invalid(
                "hub.blade_root_offset",
                self.root_offset,
                "at most 10 blade.length",
            ));
        }
        if let Some(h) = &self.articulated {
            h.validate(self.length)?;
        }
        Self::GRAVITY.check("environment.gravity", self.gravity)?;
        Self::STRUCTURAL_DAMPING.check("blade.structural_damping", self.structural_damping)?;
        Self::MESH_GRADING.check("blade.mesh_grading", self.mesh_grading)?;
        let s = &self.solver;
        SolverSettings::STEP.check("solver.step", s.step)?;
        SolverSettings::RHO_INF.check("solver.rho_inf", s.rho_inf)?;
        SolverSettings::NEWTON_TOLERANCE.check("solver.newton_tolerance", s.newton_tolerance)?;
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
