//! The allowed range of a physical parameter, declared once beside the parameter: the physics
//! validates with it and the FMU's variable table declares it (`min`/`max` in the model
//! description, checked by fmi2SetReal), so that the two can never disagree.

use std::fmt;

/// A closed range `[min, max]` in `unit` (an infinite `max` declares no maximum). Both ends are
/// allowed: a declared minimum is the real one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value (`f64::INFINITY`: none).
    pub max: f64,
    /// SI unit of both, as the model description writes it.
    pub unit: &'static str,
}

impl Limits {
    /// The range `[min, max]` in `unit`.
    pub const fn new(min: f64, max: f64, unit: &'static str) -> Self {
        Self { min, max, unit }
    }

    /// Whether `value` lies in the range (NaN never does; +inf only with no maximum).
    pub fn contains(&self, value: f64) -> bool {
        value >= self.min && value <= self.max && (value.is_finite() || self.max == f64::INFINITY)
    }

    /// `Ok` for a value in the range, else an error naming `variable`, the range and the value.
    pub fn check(&self, variable: &'static str, value: f64) -> Result<(), ParameterError> {
        if self.contains(value) {
            Ok(())
        } else {
            Err(ParameterError {
                variable,
                message: format!("must be in {self}, got {}", number(value)),
            })
        }
    }
}

impl fmt::Display for Limits {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let max = if self.max == f64::INFINITY {
            "inf".to_string()
        } else {
            number(self.max)
        };
        write!(f, "[{}, {max}] {}", number(self.min), self.unit)
    }
}

/// A number as people read it: plain from 1e-3 to below 1e4, scientific otherwise (never 309
/// digits).
pub fn number(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-3..1e4).contains(&magnitude) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A parameter outside its allowed range, or a combination of parameters that does not hold.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParameterError {
    /// The FMU variable at fault, e.g. `device.k1`.
    pub variable: &'static str,
    /// What is allowed and what was given.
    pub message: String,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.variable, self.message)
    }
}

impl std::error::Error for ParameterError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_ends_are_allowed_and_nothing_outside() {
        let l = Limits::new(1e-3, 1e3, "kg");
        assert!(l.contains(1e-3) && l.contains(1e3) && l.contains(1.0));
        for bad in [0.0, 9.99e-4, 1000.001, f64::NAN, f64::INFINITY, -1.0] {
            assert!(!l.contains(bad), "{bad}");
        }
        assert!(Limits::new(0.0, f64::INFINITY, "N").contains(f64::INFINITY));
    }

    #[test]
    fn messages_name_the_variable_and_the_range_in_readable_numbers() {
        let e = Limits::new(1.0, 1e10, "N/m")
            .check("device.k2", 1e308)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "device.k2: must be in [1, 1e10] N/m, got 1e308"
        );
        assert_eq!(number(0.25), "0.25");
        assert_eq!(number(2.2e6), "2.2e6");
        assert_eq!(number(-5e-324), "-5e-324");
    }
}
