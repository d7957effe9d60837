//! The FMUs this library exports. One binary holds every model; `fmi2Instantiate` picks the
//! model whose GUID (a hash of its description) the importer passes.
//!
//! An entry is a model, or a variant of one ([`Variant`]): the same model with other start
//! values in its description, for importers that cannot set those variables (OSP libcosim
//! cannot set Enumerations).

use crate::fmi::registry::Entry;
use crate::fmi::variables::{VarType, Variable};
use crate::fmi::variant::Start::{Item, Real};
use crate::fmi::variant::Variant;
use crate::limits::Limits;

pub mod device_table;
pub mod impedance_device;
pub mod rotor_blade;

/// `variable` with the range `limits` (the physics' declaration, [`crate::limits`]): its
/// `min`/`max` in the model description and fmi2SetReal's check. An infinite end declares none.
/// A Real's unit must be the declaration's (a table bug, caught by every test that builds it).
pub(crate) fn limited(variable: Variable, limits: Limits) -> Variable {
    if let VarType::Real { unit, .. } = &variable.ty {
        assert_eq!(
            unit.unwrap_or(""),
            limits.unit,
            "{}: the table's unit is not the declared range's",
            variable.name
        );
    }
    let end = |x: f64| x.is_finite().then_some(x);
    variable.range(end(limits.min), end(limits.max))
}

use impedance_device::ImpedanceDevice;
use rotor_blade::RotorBlade;

/// RotorBlade on the articulated hub with the device as pitch link: the configuration of the
/// seed's device studies, preset for importers that leave every Enumeration at its start.
pub const ROTOR_BLADE_ARTICULATED_DEVICE: Variant = Variant {
    model_identifier: "RotorBladeArticulatedDevice",
    model_name: "RotorBladeArticulatedDevice",
    description: "RotorBlade preset to the articulated hub with the impedance control device in place of the pitch link, rotor speed from the inputs and a steady start (for importers such as OSP libcosim that cannot set Enumerations)",
    documentation: r#"
<p>This is <code>RotorBlade</code>, the same model and binary, with other start values for the
Enumeration parameters listed below: the articulated hub, the impedance control device in place of
the pitch link, the rotor speed from the inputs <code>rotor.omega_input</code> and
<code>rotor.omega_dot_input</code>, and a start from the static equilibrium at that speed.</p>
<p>Why: OSP libcosim (libcosimpy 0.0.6) drops every FMI 2.0 Enumeration variable when it reads a
model description, so through it an Enumeration parameter always keeps the FMU's start value. Loading
this FMU gives the configuration that <code>RotorBlade.fmu</code> gives with these values set by the
importer; every other variable, and the behaviour, are RotorBlade's. Importers that can set
Enumerations (fmpy, OMSimulator, ...) may still change them here.</p>
<p>The swashplate stands on the servos: <code>device.support_stiffness</code> = 1e6 N/m and
<code>device.support_damping</code> = 20 N s/m by default here (RotorBlade's own defaults are 0, the
seed's floating swashplate, which holds no collective). 1e6 N/m is the order of a servo actuator's
stiffness at the seed blade's scale: full-scale hydraulic main-rotor servos are of order 1e7 to
1e8 N/m, for pitch-link loads some hundred times the seed blade's; with the 1 kg controlled mass
and k1 it puts the swashplate's mode at about 1060 rad/s (5/rev at 206 rad/s) with 1% damping, and
a pitch-link load P deflects it by P / k_s (1 um per N). 0 (floating) stays available as a value.
Set the rotor speed <code>rotor.omega_input</code> (0 by default); both are Reals, which libcosim
sets.</p>
"#,
    starts: &[
        ("hub.type", Item("articulated")),
        ("device.pitch_link", Item("device")),
        ("rotor.speed_mode", Item("input")),
        ("initial.state", Item("steady")),
        ("device.support_stiffness", Real(SERVO_SUPPORT_STIFFNESS)),
        ("device.support_damping", Real(SERVO_SUPPORT_DAMPING)),
    ],
};

/// The servos' stiffness under the swashplate of [`ROTOR_BLADE_ARTICULATED_DEVICE`], N/m (see
/// its documentation for where the value comes from).
pub const SERVO_SUPPORT_STIFFNESS: f64 = 1e6;
/// The servos' damping beside [`SERVO_SUPPORT_STIFFNESS`], N s/m (about 1% of critical).
pub const SERVO_SUPPORT_DAMPING: f64 = 20.0;

/// RotorBlade preset for coupling the device to another vendor's swashplate in OSP libcosim.
pub const ROTOR_BLADE_EXTERNAL_SWASHPLATE: Variant = Variant {
    model_identifier: "RotorBladeExternalSwashplate",
    model_name: "RotorBladeExternalSwashplate",
    description: "RotorBlade preset to the articulated hub with the impedance control device in place of the pitch link and its swashplate external (swashplate.position_input, swashplate.velocity_input in, pitch_link.force out), rotor speed from the inputs and a steady start (for importers such as OSP libcosim that cannot set Enumerations)",
    documentation: r#"
<p>This is <code>RotorBlade</code>, the same model and binary, with other start values for the
Enumeration parameters listed below: the articulated hub, the impedance control device in place of
the pitch link with its swashplate in another model (<code>device.swashplate = external</code>), the
rotor speed from the inputs and a start from the static equilibrium at that speed, with the
swashplate where <code>swashplate.position_input</code> has it.</p>
<p>Why: OSP libcosim (libcosimpy 0.0.6) drops every FMI 2.0 Enumeration variable when it reads a
model description, so through it an Enumeration parameter always keeps the FMU's start value. Loading
this FMU gives the configuration that <code>RotorBlade.fmu</code> gives with these values set by the
importer; every other variable, and the behaviour, are RotorBlade's.</p>
<p>Connect the swashplate model's height and rate (hub Z, up) to <code>swashplate.position_input</code>
and <code>swashplate.velocity_input</code>, and <code>pitch_link.force</code> (the device's force on
the swashplate, up) to its force input; set <code>rotor.omega_input</code>. The swashplate model
holds the collective: its support must hold the pitch horn at the height of the pitch wanted, about
<code>hub.pitch_horn_length sin(collective)</code>. The coupling is explicit: keep the
communication step well below the swashplate's period (see documentation/rotor_blade.md).</p>
"#,
    starts: &[
        ("hub.type", Item("articulated")),
        ("device.pitch_link", Item("device")),
        ("device.swashplate", Item("external")),
        ("rotor.speed_mode", Item("input")),
        ("initial.state", Item("steady")),
    ],
};

/// The documentation of an ImpedanceDevice variant preset to `device.mode` = `mode`.
macro_rules! impedance_device_documentation {
    ($mode:literal) => {
        concat!(
            r#"
<p>This is <code>ImpedanceDevice</code>, the same model and binary, with <code>device.mode = "#,
            $mode,
            r#"</code> as its start value instead of <code>switched</code>.</p>
<p>Why: OSP libcosim (libcosimpy 0.0.6) drops every FMI 2.0 Enumeration variable when it reads a
model description, so through it <code>ImpedanceDevice.fmu</code> always runs switched (and with
its built-in harmonic excitation, <code>excitation.mode = harmonic</code>: set
<code>excitation.amplitude</code> and <code>excitation.frequency</code>). Every other variable, and
the behaviour, are ImpedanceDevice's.</p>
"#
        )
    };
}

/// ImpedanceDevice always open, for importers that cannot set `device.mode`.
pub const IMPEDANCE_DEVICE_UNLOCKED: Variant = Variant {
    model_identifier: "ImpedanceDeviceUnlocked",
    model_name: "ImpedanceDeviceUnlocked",
    description: "ImpedanceDevice preset to device.mode = unlocked (the contact always open), for importers such as OSP libcosim that cannot set Enumerations",
    documentation: impedance_device_documentation!("unlocked"),
    starts: &[("device.mode", Item("unlocked"))],
};

/// ImpedanceDevice always engaged, for importers that cannot set `device.mode`.
pub const IMPEDANCE_DEVICE_LOCKED: Variant = Variant {
    model_identifier: "ImpedanceDeviceLocked",
    model_name: "ImpedanceDeviceLocked",
    description: "ImpedanceDevice preset to device.mode = locked (the contact always engaged), for importers such as OSP libcosim that cannot set Enumerations",
    documentation: impedance_device_documentation!("locked"),
    starts: &[("device.mode", Item("locked"))],
};

/// Every model and variant of this binary. An error is a mistake in a variant's start values
/// (the packaging tool and a test report it).
pub fn all() -> Result<Vec<Entry>, String> {
    Ok(vec![
        Entry::model::<ImpedanceDevice>(),
        Entry::variant::<ImpedanceDevice>(&IMPEDANCE_DEVICE_UNLOCKED)?,
        Entry::variant::<ImpedanceDevice>(&IMPEDANCE_DEVICE_LOCKED)?,
        Entry::model::<RotorBlade>(),
        Entry::variant::<RotorBlade>(&ROTOR_BLADE_ARTICULATED_DEVICE)?,
        Entry::variant::<RotorBlade>(&ROTOR_BLADE_EXTERNAL_SWASHPLATE)?,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::description::VariantOf;
    use crate::fmi::instance::Instance;
    use crate::fmi::logging::Logger;
    use crate::fmi::variables::Value;

    fn by_id(entries: &[Entry], id: &str) -> usize {
        entries
            .iter()
            .position(|e| e.description.info.model_identifier == id)
            .unwrap_or_else(|| panic!("{id} is not exported"))
    }

    #[test]
    fn identifiers_and_guids_are_distinct() {
        let entries = all().unwrap();
        for (i, a) in entries.iter().enumerate() {
            for b in &entries[i + 1..] {
                let (ia, ib) = (
                    a.description.info.model_identifier,
                    b.description.info.model_identifier,
                );
                assert_ne!(ia, ib, "two entries would write {ia}.fmu");
                assert_ne!(a.guid, b.guid, "{ia} and {ib} share a GUID");
            }
        }
    }

    #[test]
    fn the_variant_starts_from_its_presets() {
        let entries = all().unwrap();
        let variant = &entries[by_id(&entries, "RotorBladeArticulatedDevice")];
        let base = &entries[by_id(&entries, "RotorBlade")];
        let vars = &variant.description.variables;
        let instance = Instance::<RotorBlade>::new(
            variant.guid.clone(),
            vars.clone().into(),
            Logger::silent(),
        );
        let values = instance.values();
        let mut preset = Vec::new();
        for (name, item) in [
            ("hub.type", "articulated"),
            ("device.pitch_link", "device"),
            ("rotor.speed_mode", "input"),
            ("initial.state", "steady"),
        ] {
            let vr = vars.iter().position(|v| v.name == name).unwrap();
            let crate::fmi::variables::VarType::Enumeration(e) = &vars[vr].ty else {
                panic!("{name} is an Enumeration");
            };
            let value = e.value_of(item).unwrap();
            assert_eq!(values.get(vr as u32), Value::Integer(value), "{name}");
            assert_ne!(
                base.description.variables[vr].start,
                Some(Value::Integer(value)),
                "{name}: the base model already starts there"
            );
            preset.push(vr as u32);
        }
        // The servos' support under the swashplate (issue 12 item 3).
        for (name, value) in [
            ("device.support_stiffness", SERVO_SUPPORT_STIFFNESS),
            ("device.support_damping", SERVO_SUPPORT_DAMPING),
        ] {
            let vr = vars.iter().position(|v| v.name == name).unwrap();
            assert_eq!(values.get(vr as u32), Value::Real(value), "{name}");
            assert_eq!(base.description.variables[vr].start, Some(Value::Real(0.0)));
            preset.push(vr as u32);
        }
        // Every other start value is the base model's.
        for (vr, (v, b)) in vars.iter().zip(&base.description.variables).enumerate() {
            if !preset.contains(&(vr as u32)) {
                assert_eq!(v, b, "{}", v.name);
            }
        }
        let Some(VariantOf {
            base: of, presets, ..
        }) = &variant.description.variant
        else {
            panic!("the variant records its base");
        };
        assert_eq!(*of, "RotorBlade");
        assert_eq!(presets.iter().map(|p| p.0).collect::<Vec<_>>(), preset);
        // The base starts from its own table.
        let b = Instance::<RotorBlade>::new(
            base.guid.clone(),
            base.description.variables.clone().into(),
            Logger::silent(),
        );
        assert_eq!(b.values().get(preset[0]), Value::Integer(1));
    }
}
