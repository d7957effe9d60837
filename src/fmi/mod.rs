//! The generic FMI 2.0 co-simulation layer. It knows nothing of blades: a model plugs in
//! through [`model::Model`] and its variable table ([`variables`]).
//!
//! - [`export`]: `export_fmus!`, which binds a crate's models to the exported C functions;
//! - [`registry`]: the models one binary exports, built once per process, found by GUID;
//! - [`abi`]: the C functions behind the exports, the `unsafe` code of the crate (types, guards,
//!   lifecycle and values, FMU state and co-simulation);
//! - [`state_machine`]: which call is legal in which state, as a const table;
//! - [`instance`]: lifecycle, values, stepping and FMU state for any model;
//! - [`enumeration`]: typed Enumerations, a Rust enum and its FMI items declared together;
//! - [`description`]: modelDescription.xml and the GUID, from the table;
//! - [`variant`]: a model's description with other start values (for importers that cannot
//!   set some variables);
//! - [`serialization`]: the versioned, checksummed FMU state format;
//! - [`logging`]: messages by category through the importer's callback;
//! - [`uri`]: `fmuResourceLocation` as a `file:` URI.

pub mod abi;
pub mod description;
pub mod enumeration;
pub mod export;
pub mod instance;
pub mod logging;
pub mod model;
pub mod registry;
pub mod serialization;
pub mod state_machine;
pub mod uri;
pub mod variables;
pub mod variant;

pub use crate::export_fmus;

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}
