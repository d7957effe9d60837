//! The impedance control device that replaces the pitch link (seed Eqs. 14-15,
//! `theory/device.md`).
//!
//! Pure physics, no FMI. Two masses on two springs and dampers to the pitch-horn point `w(t)`
//! (the base, [`BaseMotion`]): the actuating mass and the controlled mass (the swashplate, on an
//! optional support, or imposed by another model: [`Swashplate::External`]), joined by a
//! piezo-clamped friction contact that the state-switch law of seed Eq. 15 engages and releases
//! ([`DeviceMode`]). The device returns the force it puts back on the pitch horn.
//!
//! [`Device`] holds the parameters and the caches and steps a [`DeviceState`] that its caller
//! owns, exactly between contact events.
//!
//! | file | what it holds |
//! |---|---|
//! | `parameters.rs` | [`DeviceParameters`], their ranges, [`DeviceMode`], [`Swashplate`] (§1) |
//! | `state.rs` | [`DeviceState`]: motion, contact, energy books; its FMU encoding (§1, §6) |
//! | `base_motion.rs` | [`BaseMotion`] and its cubic Hermite inside an internal step (§1, §3) |
//! | `augmented.rs` | the augmented state and its affine functionals (§3) |
//! | `linear_system.rs` | the free and stuck system matrices (§1, §3) |
//! | `energy.rs` | energy rates as quadratic forms, Van Loan Gramians (§6) |
//! | `exact_flow.rs` | Taylor chunks, segments, cached flows of the full step (§3) |
//! | `events.rs` | watched event functions, bracketing and location (§4) |
//! | `contact.rs` | the contact law and the state switch with its dwell (seed Eq. 15, §2) |
//! | `integrator.rs` | [`Device`]: the grid of internal steps, the external swashplate (§3-§5) |
//! | `report.rs` | [`StepReport`], [`ContactEvent`], [`DeviceError`] |
//! | `analytic.rs` | the linear limits (§7) |

pub mod analytic;
mod augmented;
mod base_motion;
mod contact;
mod energy;
mod events;
mod exact_flow;
mod integrator;
mod linear_system;
mod parameters;
mod report;
mod state;

pub use base_motion::{BaseMotion, FirstOrderHold, Harmonic};
pub use integrator::{Device, MAX_INTERNAL_STEPS};
pub use parameters::{DeviceMode, DeviceParameters, ParameterError, Swashplate};
pub use report::{ContactEvent, DeviceError, StepReport, Transition};
pub use state::DeviceState;
