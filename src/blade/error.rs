//! The blade's errors. Messages name the FMU variable where one is at fault.

use crate::limits::{ParameterError, number};
use std::fmt;

/// Errors of the blade model. Messages name the FMU variable where one is at fault.
#[derive(Clone, Debug, PartialEq)]
pub enum BladeError {
    /// A parameter outside its allowed range.
    InvalidParameter {
        name: &'static str,
        value: f64,
        allowed: String,
    },
    /// A parameter outside its declared range ([`crate::limits::Limits`]).
    Parameter(ParameterError),
    /// Newton iterations did not converge.
    NewtonFailure {
        time: f64,
        iterations: usize,
        error: f64,
    },
    /// A step that failed (Newton, a singular matrix or a non-finite state) even at the
    /// smallest internal step the step-size control may take (`solver.min_step`).
    StepTooSmall {
        time: f64,
        step: f64,
        cause: Box<BladeError>,
    },
    /// A non-finite number appeared in the state or residual.
    NonFinite { time: f64 },
    /// The iteration (or another) matrix is singular.
    Singular { time: f64, what: &'static str },
    /// A step that does not start where the state is.
    TimeMismatch { expected: f64, got: f64 },
    /// A serialized state of the wrong size or shape.
    BadState(String),
    /// The static equilibrium could not be found.
    NoEquilibrium { omega: f64, residual: f64 },
    /// The impedance control device in place of the pitch link could not take its step.
    Device { time: f64, message: String },
}

impl fmt::Display for BladeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter {
                name,
                value,
                allowed,
            } => {
                write!(f, "invalid {name} = {}: allowed {allowed}", number(*value))
            }
            Self::Parameter(e) => write!(f, "invalid {e}"),
            Self::NewtonFailure {
                time,
                iterations,
                error,
            } => write!(
                f,
                "blade Newton iterations failed at t = {time} s after {iterations} iterations (error {error:.3e} in tolerance units); try a smaller solver.step"
            ),
            Self::StepTooSmall { time, step, cause } => write!(
                f,
                "blade step from t = {time} s failed with the internal step reduced to {step:.3e} s (solver.min_step): {cause}; lower solver.min_step, or check the inputs and parameters"
            ),
            Self::NonFinite { time } => write!(f, "blade state became non-finite at t = {time} s"),
            Self::Singular { time, what } => write!(f, "singular {what} at t = {time} s"),
            Self::TimeMismatch { expected, got } => {
                write!(
                    f,
                    "step starts at t = {got} s but the blade state is at t = {expected} s"
                )
            }
            Self::BadState(s) => write!(f, "bad blade state: {s}"),
            Self::Device { time, message } => {
                write!(f, "pitch-link device at t = {time} s: {message}")
            }
            Self::NoEquilibrium { omega, residual } => write!(
                f,
                "no static equilibrium found at rotor speed {omega} rad/s (residual {residual:.3e})"
            ),
        }
    }
}

impl std::error::Error for BladeError {}

impl From<ParameterError> for BladeError {
    fn from(e: ParameterError) -> Self {
        Self::Parameter(e)
    }
}
