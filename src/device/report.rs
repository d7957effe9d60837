//! What a device step reports: the count of contact changes, the located events and the
//! errors.

use serde::{Deserialize, Serialize};
use std::fmt;

/// What happened during one [`Device::step`](super::Device::step) call.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepReport {
    /// Internal steps taken (cells of the solver grid, not counting cuts at events).
    pub substeps: usize,
    /// Changes of contact state inside the call (the sum of the four counts below).
    pub events: usize,
    /// Open -> engaged.
    pub engagements: usize,
    /// Engaged -> open.
    pub disengagements: usize,
    /// Slipping -> sticking (an engagement that sticks at once counts as an engagement only).
    pub sticks: usize,
    /// Sticking -> slipping, or a slip that reverses its direction.
    pub slips: usize,
}

impl StepReport {
    /// Adds `other`'s counts (a later call's) to these.
    pub fn absorb(&mut self, other: &StepReport) {
        self.substeps += other.substeps;
        self.events += other.events;
        self.engagements += other.engagements;
        self.disengagements += other.disengagements;
        self.sticks += other.sticks;
        self.slips += other.slips;
    }
}

/// A change of contact state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Transition {
    /// Open -> engaged (sticking or slipping).
    Engage,
    /// Engaged -> open.
    Disengage,
    /// Slipping -> sticking.
    Stick,
    /// Sticking -> slipping, or a slip reversing its direction.
    Slip,
}

/// A located contact event (see [`Device::log_events`](super::Device::log_events)).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactEvent {
    /// Time of the event (s), located inside the internal step.
    pub time: f64,
    /// What changed.
    pub transition: Transition,
}

/// A step that could not be taken. The device keeps the state of the last completed internal step.
#[derive(Clone, Debug, PartialEq)]
pub enum DeviceError {
    /// Step size, solver step or start time not finite, or not positive where required.
    InvalidStep {
        /// Start time of the call (s).
        t0: f64,
        /// Length of the call (s).
        h: f64,
        /// Internal solver step (s).
        solver_step: f64,
    },
    /// The base motion returned a non-finite displacement or velocity.
    NonFiniteBase {
        /// Time of the offending evaluation (s).
        time: f64,
    },
    /// The state became non-finite (overflow from extreme inputs).
    NonFiniteState {
        /// Time of the internal step that failed (s).
        time: f64,
    },
    /// The call needs more internal steps than [`crate::device::MAX_INTERNAL_STEPS`].
    TooManySteps {
        /// Start time of the call (s).
        t0: f64,
        /// Length of the call (s).
        h: f64,
        /// Internal solver step (s).
        solver_step: f64,
        /// The most internal steps of one call.
        limit: f64,
    },
    /// Too many contact events within one internal step.
    Chattering {
        /// Time reached (s).
        time: f64,
        /// Events counted in the internal step.
        events: usize,
    },
}

impl fmt::Display for DeviceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DeviceError::InvalidStep { t0, h, solver_step } => write!(
                f,
                "invalid device step: t0 = {t0} s, h = {h} s (finite, >= 0), solver step = {solver_step} s (finite, > 0)"
            ),
            DeviceError::NonFiniteBase { time } => {
                write!(f, "pitch-horn motion is not finite at t = {time} s")
            }
            DeviceError::NonFiniteState { time } => {
                write!(
                    f,
                    "device state became non-finite in the step from t = {time} s"
                )
            }
            DeviceError::TooManySteps {
                t0,
                h,
                solver_step,
                limit,
            } => write!(
                f,
                "a device step of {h:e} s from t = {t0} s needs {:e} internal steps of {solver_step:e} s, more than the {limit:e} one step may take: use a shorter communication step",
                h / solver_step
            ),
            DeviceError::Chattering { time, events } => write!(
                f,
                "device contact chattering: {events} events in one internal step at t = {time} s (increase device.min_dwell)"
            ),
        }
    }
}

impl std::error::Error for DeviceError {}
