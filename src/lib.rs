//! RotorBlade: helicopter rotor blade dynamics and the seed paper's impedance control device,
//! exported as FMI 2.0 co-simulation FMUs.
//!
//! Layout:
//! - [`fmi`]: the generic FMI 2.0 co-simulation layer (knows nothing of blades);
//!   its `abi` submodule is the only place with `unsafe`, behind the thin exports that
//!   [`export_fmus!`] generates here for [`models::all`] ([`fmi2_exports`]).
//! - [`device`]: the impedance control device (seed Eqs. 14-15, theory/device.md).
//! - [`harmonic`]: least-squares harmonic fits for transmissibility.
//! - [`blade`]: the rotating elastic blade (theory/kinematics.md, structure.md, aerodynamics.md, time_integration.md).
//! - [`limits`]: the allowed ranges of the physical parameters, read by the physics and the FMUs.
//! - [`models`]: the FMUs: each model's variable table and its glue to the physics.
//! - [`numerics`]: the cubic Hermite basis and quadrature, the banded LU, dual numbers and the
//!   3-vector.
#![deny(unsafe_code)]

pub mod blade;
pub mod device;
pub mod fmi;
pub mod harmonic;
pub mod limits;
pub mod models;
pub mod numerics;

fmi::export_fmus!(models::all);
