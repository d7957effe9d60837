//! The `device.*` parameter block, declared once and shared by every FMU that holds the
//! impedance control device (ImpedanceDevice from value reference 0, RotorBlade further on):
//! the variables, their offsets in the block, and their mapping to [`DeviceParameters`].

use crate::device::{DeviceMode, DeviceParameters};
use crate::fmi::enumeration::Enumeration;
use crate::fmi::model::Values;
use crate::fmi::variables::{Kind, Variable};
use crate::fmi_enumeration;
use crate::models::limited;

fmi_enumeration! {
    // `device.mode`: the physics' [`DeviceMode`].
    impl DeviceMode as "DeviceMode" {
        Unlocked = "unlocked":
            "The friction contact never engages: three-body motion",
        Locked = "locked":
            "The contact is always engaged: two-body motion while it sticks",
        Switched = "switched":
            "The state-switch law of seed Eq. 15 engages and releases the contact",
    }
}

// Offsets of the parameters in the block (value reference = first + offset).
pub const MODE: u32 = 0;
pub const ACTUATING_MASS: u32 = 1;
pub const CONTROLLED_MASS: u32 = 2;
pub const K1: u32 = 3;
pub const K2: u32 = 4;
pub const C1: u32 = 5;
pub const C2: u32 = 6;
pub const FRICTION_CAPACITY: u32 = 7;
pub const MIN_DWELL: u32 = 8;
pub const SUPPORT_STIFFNESS: u32 = 9;
pub const SUPPORT_DAMPING: u32 = 10;
/// How many variables the block has.
pub const COUNT: u32 = 11;

/// The device's parameters from the values of [`parameter_variables`], declared from value
/// reference `first` on (ImpedanceDevice's table starts with them; RotorBlade's has them further on).
pub fn parameters_from(values: &Values, first: u32) -> Result<DeviceParameters, String> {
    let real = |k: u32| values.real(first + k);
    let p = DeviceParameters {
        mode: values.enumeration(first + MODE),
        actuating_mass: real(ACTUATING_MASS),
        controlled_mass: real(CONTROLLED_MASS),
        k1: real(K1),
        k2: real(K2),
        c1: real(C1),
        c2: real(C2),
        friction_capacity: real(FRICTION_CAPACITY),
        min_dwell: real(MIN_DWELL),
        support_stiffness: real(SUPPORT_STIFFNESS),
        support_damping: real(SUPPORT_DAMPING),
        swashplate: Default::default(),
    };
    p.validate().map_err(|e| e.to_string())?;
    Ok(p)
}

/// The `device.*` parameters (FMU.md), in the order of the offsets above, with the
/// defaults of [`DeviceParameters`]: the same declarations in every FMU that holds a device.
#[rustfmt::skip] // a table: one variable a line
pub fn parameter_variables() -> Vec<Variable> {
    use Kind::FixedParameter;
    let d = DeviceParameters::default();
    type P = DeviceParameters;
    vec![
        Variable::enumeration("device.mode", FixedParameter, &DeviceMode::TYPE, "Friction contact mode: unlocked, locked or switched (state-switch law)").start(d.mode.value()),
        limited(Variable::real("device.actuating_mass", FixedParameter, "kg", "Actuating mass m_a (seed Eq. 14)").start(d.actuating_mass), P::MASS),
        limited(Variable::real("device.controlled_mass", FixedParameter, "kg", "Controlled mass m_c, the swashplate's share (seed Eq. 14)").start(d.controlled_mass), P::MASS),
        limited(Variable::real("device.k1", FixedParameter, "N/m", "Spring k1 from the pitch horn to the controlled mass (swashplate)").start(d.k1), P::STIFFNESS),
        limited(Variable::real("device.k2", FixedParameter, "N/m", "Spring k2 from the pitch horn to the actuating mass").start(d.k2), P::STIFFNESS),
        limited(Variable::real("device.c1", FixedParameter, "N.s/m", "Viscous damper c1 beside k1").start(d.c1), P::DAMPING),
        limited(Variable::real("device.c2", FixedParameter, "N.s/m", "Viscous damper c2 beside k2").start(d.c2), P::DAMPING),
        limited(Variable::real("device.friction_capacity", FixedParameter, "N", "Friction capacity F_max = mu N of the piezo-clamped contact").start(d.friction_capacity), P::FRICTION_CAPACITY),
        limited(Variable::real("device.min_dwell", FixedParameter, "s", "Minimum time between two switches of the state-switch law (anti-chattering)").start(d.min_dwell), P::MIN_DWELL),
        limited(Variable::real("device.support_stiffness", FixedParameter, "N/m", "Support spring k_s from the controlled mass (swashplate) to the frame, the servo stiffness; rest at swashplate.position = 0 (0: none, the seed's floating swashplate)").start(d.support_stiffness), P::SUPPORT_STIFFNESS),
        limited(Variable::real("device.support_damping", FixedParameter, "N.s/m", "Viscous damper c_s beside the support spring").start(d.support_damping), P::DAMPING),
    ]
}
