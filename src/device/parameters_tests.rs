use super::*;
use crate::device::Device;

/// validate() names the FMU variable, the allowed range and the bad value.
#[test]
fn validate_refuses_out_of_range_parameters() {
    let bad = [
        (
            DeviceParameters {
                actuating_mass: -1.0,
                ..DeviceParameters::default()
            },
            "device.actuating_mass",
            "[0.001, 100] kg",
            "-1",
        ),
        (
            DeviceParameters {
                controlled_mass: f64::NAN,
                ..DeviceParameters::default()
            },
            "device.controlled_mass",
            "[0.001, 100] kg",
            "NaN",
        ),
        (
            DeviceParameters {
                k1: 0.0,
                ..DeviceParameters::default()
            },
            "device.k1",
            "[1, 1e10] N/m",
            "0",
        ),
        (
            DeviceParameters {
                k2: f64::INFINITY,
                ..DeviceParameters::default()
            },
            "device.k2",
            "[1, 1e10] N/m",
            "inf",
        ),
        (
            DeviceParameters {
                c2: -0.5,
                ..DeviceParameters::default()
            },
            "device.c2",
            "[0, 1e5] N.s/m",
            "-0.5",
        ),
        (
            DeviceParameters {
                friction_capacity: f64::NAN,
                ..DeviceParameters::default()
            },
            "device.friction_capacity",
            "[0, inf] N",
            "NaN",
        ),
        (
            DeviceParameters {
                min_dwell: 0.0,
                ..DeviceParameters::default()
            },
            "device.min_dwell",
            "[1e-6, 1] s",
            "0",
        ),
    ];
    for (p, variable, range, value) in bad {
        let e = p.validate().unwrap_err();
        assert_eq!(e.variable, variable);
        assert!(
            e.message.contains(range) && e.message.contains(value),
            "{e}"
        );
        assert!(e.to_string().starts_with(variable));
        assert_eq!(Device::new(p, 0.0).unwrap_err(), e);
    }
    assert!(DeviceParameters::default().validate().is_ok());
    let rigid = DeviceParameters {
        friction_capacity: f64::INFINITY,
        c1: 0.0,
        ..DeviceParameters::default()
    };
    assert!(rigid.validate().is_ok());
}

/// The masses, springs and dampers together: a mode faster than `MAX_RATE` is refused, naming
/// the spring of the mass at fault and the rate in scientific notation.
#[test]
fn validate_refuses_modes_faster_than_the_integrator_takes() {
    let stiff_actuator = DeviceParameters {
        k2: 1e10,
        actuating_mass: 1e-3,
        ..DeviceParameters::default()
    };
    let e = stiff_actuator.validate().unwrap_err();
    assert_eq!(e.variable, "device.k2");
    assert!(e.message.contains("= 3.182e6 1/s, at most 1e6 1/s"), "{e}");
    let damped_swashplate = DeviceParameters {
        c1: 1e5,
        controlled_mass: 1e-2,
        ..DeviceParameters::default()
    };
    assert_eq!(
        damped_swashplate.validate().unwrap_err().variable,
        "device.k1"
    );
    // The same swashplate in another model is not integrated here.
    let external = DeviceParameters {
        swashplate: Swashplate::External,
        ..damped_swashplate
    };
    assert!(external.validate().is_ok());
}
