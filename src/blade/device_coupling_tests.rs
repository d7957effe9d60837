//! The impedance control device in place of the rigid pitch link on the articulated hub
//! (issue 6, step 1; MODEL.md section 5): the root pitch as the third border unknown, the
//! device's force in the blade's Newton, and the device's own state and energy bookkeeping.

#![allow(clippy::field_reassign_with_default)] // configs read best as default + changes

use super::aero::AeroConfig;
use super::hub::{ArticulatedHub, Hinge, PitchRestraint};
use super::model::{BladeConfig, Structure};
use super::testing::{assert_jacobians_match_finite_differences, sample_state};
use crate::device::DeviceParameters;

/// The seed blade on an articulated hub: flap hinge 5 cm from the shaft, lag hinge 3 cm
/// further with a damper, the pitch bearing and a 5 cm leading-edge horn 4 cm beyond it.
fn articulated(elements: usize, restraint: PitchRestraint) -> BladeConfig {
    let mut c = BladeConfig::default();
    c.elements = elements;
    c.length = 1.1 - 0.12;
    c.articulated = Some(ArticulatedHub {
        flap_hinge_offset: 0.05,
        lag_hinge_offset: 0.03,
        pitch_link_offset: 0.04,
        pitch_horn_length: 0.05,
        flap: Hinge::default(),
        lag: Hinge {
            damping: 5.0,
            ..Hinge::default()
        },
        pitch_restraint: restraint,
    });
    c
}

/// The exact (dual-number) Jacobian with the root pitch as an unknown and the device's affine
/// force on the horn agrees with central differences (the shared check's tolerance).
#[test]
fn device_jacobian_matches_finite_differences() {
    let cfg = articulated(3, PitchRestraint::Device(DeviceParameters::default()));
    let aero = AeroConfig {
        enabled: true,
        ..AeroConfig::default()
    };
    let st = Structure::with_aero(&cfg, &aero);
    assert_eq!(st.hinge_dofs, 3);
    let mut drive = st.drive(0.3, 150.0, 5.0, [0.1, 0.2, 0.3]);
    drive.downwash = 3.0;
    drive.device_force = [12.0, -2.3e6, -40.0];
    let state = sample_state(st.ndof);
    assert_jacobians_match_finite_differences(&st, &drive, &state, true);
}
