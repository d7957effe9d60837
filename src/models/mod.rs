//! The FMUs this library exports. One binary holds every model; `fmi2Instantiate` picks the
//! model whose GUID (a hash of its description) the importer passes.

use crate::fmi::description::Description;
use crate::fmi::instance::{Component, Instance};
use crate::fmi::logging::Logger;
use crate::fmi::model::Model;

pub mod impedance_device;
pub mod rotor_blade;

/// One exported model.
pub struct Entry {
    pub description: Description,
    pub guid: String,
    pub instantiate: fn(String, Logger) -> Box<dyn Component>,
}

fn entry<M: Model>() -> Entry {
    let description = Description::of::<M>();
    let guid = description.guid();
    Entry {
        description,
        guid,
        instantiate: |guid, logger| Box::new(Instance::<M>::new(guid, logger)),
    }
}

/// Every model of this binary.
pub fn all() -> Vec<Entry> {
    vec![
        entry::<impedance_device::ImpedanceDevice>(),
        entry::<rotor_blade::RotorBlade>(),
    ]
}
