//! The rotating elastic blade: configuration, inputs, structure, state, time integration,
//! outputs and linearization (theory/structure.md, theory/kinematics.md,
//! theory/aerodynamics.md, theory/time_integration.md).
//!
//! Typical use:
//! ```
//! use rotorblade::blade::{BladeConfig, BladeInputs, BladeModel};
//! let mut config = BladeConfig::default();
//! config.elements = 4;
//! let mut blade = BladeModel::new(config).unwrap();
//! let inputs = BladeInputs::default(); // the seed's spin-up schedule, no external loads
//! blade.initialize(0.0, &inputs).unwrap();
//! blade.step(0.0, 0.01, &inputs).unwrap();
//! let out = blade.outputs();
//! assert!(out.tip.flap.is_finite());
//! ```

pub mod aero;
#[cfg(test)]
mod articulated_tests;
pub mod assembly;
pub mod config;
#[cfg(test)]
mod device_coupling_tests;
pub mod element;
pub mod error;
pub mod hub;
pub mod inputs;
pub mod kinematics;
pub mod linearize;
pub mod model;
#[cfg(test)]
mod model_tests;
pub mod outputs;
pub mod pitch_link;
pub mod section;
pub mod section_kinematics;
pub mod solver;
pub mod state;
pub mod stations;
#[cfg(test)]
mod testing;

pub use aero::{AeroConfig, PitchControls};
pub use assembly::{DOF_PER_NODE, DevicePitch, RootPitch, Structure};
pub use config::{
    BladeConfig, DEFAULT_ELEMENTS, DEFAULT_MESH_GRADING, STANDARD_GRAVITY, SolverSettings,
};
pub use error::BladeError;
pub use hub::PitchRestraint;
pub use inputs::{BladeInputs, ExternalLoads};
pub use kinematics::{FrameMotion, RigidMotion, RotorSpeed, SpinUp};
pub use linearize::{Linearization, Mode, ModeKind};
pub use model::BladeModel;
pub use outputs::{
    AeroOutputs, BladeOutputs, DeviceOutputs, Energies, HingeOutputs, PitchLinkOutputs,
    SectionAero, SectionLoads, Station, TipDeflection,
};
pub use section::SectionProperties;
pub use solver::{DeviceStep, Integrator, StepReport};
pub use state::{BladeState, DeviceRecord, TangentAnchor};
pub use stations::STATION_COUNT;
