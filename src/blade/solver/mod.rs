//! Time integration of the blade (theory/time_integration.md §1-§5): generalized-alpha steps
//! solved by Newton, the statics and the consistent start, the device in place of the pitch
//! link, and the integrator that takes communication steps in substeps.
//!
//! One way, bottom to top: `integrator` (the settings and scratch type) <- `newton` (one step's
//! Newton) <- `device_coupling` (the device's force fit around Newton) <- `step_control` (the
//! substeps' error estimate and controller) <- `stepper` (the communication step in controlled
//! substeps); `statics` starts the integrator.

mod device_coupling;
mod gen_alpha;
mod integrator;
mod newton;
mod statics;
mod step_control;
mod stepper;

pub use integrator::{DeviceStep, Integrator};
pub use stepper::StepReport;
