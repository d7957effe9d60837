//! Numerics shared by the blade and the device, with nothing of either in them.
//!
//! - [`hermite`]: the cubic Hermite basis (elements, the horn tip's motion over a substep) and
//!   Gauss-Legendre quadrature (theory/structure.md §4);
//! - [`banded`]: the banded LU of the iteration matrix (theory/time_integration.md §2);
//! - [`dual`]: the scalars `f64` and [`Dual`](dual::Dual) (exact Jacobians) and the one
//!   3-vector [`V3`](dual::V3), generic over them;
//! - [`CLOCK_ROUNDING`]: the rounding of an absolute time that counts as zero.

pub mod banded;
pub mod dual;
pub mod hermite;

/// Relative rounding of the clock below which two times are one (64 ulps of the absolute time):
/// at a large absolute time the communication points' rounding exceeds a billionth of a step,
/// and must count as zero all the same (theory/device.md §3, theory/time_integration.md §4).
pub const CLOCK_ROUNDING: f64 = 64.0 * f64::EPSILON;
