//! The motion of the pitch-horn point that drives the device (the base; `theory/device.md §1`).
//! Inside an internal step the device sees its cubic Hermite interpolant
//! ([`crate::numerics::hermite::taylor_at_start`], §3).

use crate::limits::{Limits, ParameterError};
use serde::{Deserialize, Serialize};

/// The motion of the pitch-horn point `w_bl` that drives the device (the base).
pub trait BaseMotion {
    /// Pitch-horn point displacement (m) and velocity (m/s) at time `t` (s).
    fn at(&self, t: f64) -> (f64, f64);
}

/// Any function of time returning `(w, w')` is a base motion.
impl<F: Fn(f64) -> (f64, f64)> BaseMotion for F {
    fn at(&self, t: f64) -> (f64, f64) {
        self(t)
    }
}

/// Harmonic base motion `w = amplitude sin(2 pi frequency t)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Harmonic {
    /// Amplitude (m).
    pub amplitude: f64,
    /// Frequency (Hz).
    pub frequency: f64,
}

impl Harmonic {
    /// `excitation.amplitude`: 0 to 1 m, ten times a pitch horn's length.
    pub const AMPLITUDE: Limits = Limits::new(0.0, 1.0, "m");
    /// `excitation.frequency`: 0 (still) to 1e4 Hz, 300 times the seed rotor's 1/rev.
    pub const FREQUENCY: Limits = Limits::new(0.0, 1e4, "Hz");

    /// Checks the amplitude and the frequency against their ranges.
    pub fn validate(&self) -> Result<(), ParameterError> {
        Self::AMPLITUDE.check("excitation.amplitude", self.amplitude)?;
        Self::FREQUENCY.check("excitation.frequency", self.frequency)
    }

    /// Angular frequency (rad/s).
    pub fn omega(&self) -> f64 {
        std::f64::consts::TAU * self.frequency
    }
}

impl BaseMotion for Harmonic {
    /// The phase is reduced to one period in cycles before it meets `2 pi`: the product
    /// `frequency t` split exactly into its rounded value and its error (`mul_add`), the whole
    /// cycles dropped. So the phase keeps full precision at any absolute time (as one product
    /// `omega t` it is off by 3e-8 rad at 1e6 s, and over a 10 us internal step the base's
    /// interpolated jerk would be noise).
    fn at(&self, t: f64) -> (f64, f64) {
        let cycles = self.frequency * t;
        let rounding = self.frequency.mul_add(t, -cycles);
        let phase = std::f64::consts::TAU * ((cycles - cycles.trunc()) + rounding);
        let (s, c) = phase.sin_cos();
        let omega = self.omega();
        (self.amplitude * s, self.amplitude * omega * c)
    }
}

/// Base motion held to first order over a communication step: `w = d + v (t - t0)`, `w' = v`
/// (how an FMU input pair `base.displacement`, `base.velocity` is held).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FirstOrderHold {
    /// Time the hold starts from (s).
    pub t0: f64,
    /// Displacement at `t0` (m).
    pub displacement: f64,
    /// Velocity, held constant (m/s).
    pub velocity: f64,
}

impl BaseMotion for FirstOrderHold {
    fn at(&self, t: f64) -> (f64, f64) {
        (
            self.displacement + self.velocity * (t - self.t0),
            self.velocity,
        )
    }
}

#[cfg(test)]
#[path = "base_motion_tests.rs"]
mod tests;
