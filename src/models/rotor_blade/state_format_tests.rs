//! The layout of RotorBlade's FMU state, pinned byte for byte: states saved by an earlier build
//! must load in this one, so the layout only ever changes with the format's version.

use super::*;
use crate::blade::{BladeInputs, ExternalLoads, PitchControls, RotorSpeed};
use crate::fmi::model::Values;
use crate::fmi::serialization::{StateReader, StateWriter};

fn model() -> (Values, RotorBlade) {
    let values = Values::from_table(&table().0);
    let model = RotorBlade::new(&values, 0.0).expect("the default RotorBlade builds");
    (values, model)
}

fn inputs(rotor: RotorSpeed) -> BladeInputs {
    let station = |scale: f64| std::array::from_fn(|k| scale * (k as f64 + 0.5));
    BladeInputs {
        rotor,
        controls: PitchControls {
            collective: 0.01,
            cyclic_cos: 0.02,
            cyclic_sin: -0.03,
        },
        loads: ExternalLoads {
            tip_flap: 1.5,
            tip_lag: -2.5,
            station_flap: station(0.25),
            station_lag: station(-0.125),
            station_pitch: station(0.0625),
        },
        swashplate: [0.004, -0.005],
    }
}

/// The layout written out field by field: rotor speed (tag, two values), the former root-pitch
/// input (three zeros), tip loads, station loads, swashplate, controls, the blade's state, the
/// solver's counters.
fn expected(
    tag: u32,
    speed: [f64; 2],
    i: &BladeInputs,
    state: &[f64],
    counters: [f64; 3],
) -> Vec<u8> {
    let mut e = Vec::new();
    let u32 = |e: &mut Vec<u8>, v: u32| e.extend_from_slice(&v.to_le_bytes());
    let f64s = |e: &mut Vec<u8>, v: &[f64], prefix: bool| {
        if prefix {
            e.extend_from_slice(&(v.len() as u32).to_le_bytes());
        }
        for x in v {
            e.extend_from_slice(&x.to_le_bytes());
        }
    };
    u32(&mut e, tag);
    f64s(&mut e, &speed, false);
    f64s(&mut e, &[0.0; 3], true);
    f64s(&mut e, &[i.loads.tip_flap, i.loads.tip_lag], false);
    f64s(&mut e, &i.loads.station_flap, true);
    f64s(&mut e, &i.loads.station_lag, true);
    f64s(&mut e, &i.loads.station_pitch, true);
    f64s(&mut e, &i.swashplate, true);
    let c = i.controls;
    f64s(&mut e, &[c.collective, c.cyclic_cos, c.cyclic_sin], true);
    u32(&mut e, state.len() as u32);
    f64s(&mut e, state, true);
    f64s(&mut e, &counters, true);
    e
}

fn saved(model: &RotorBlade) -> Vec<u8> {
    let mut w = StateWriter::new();
    model.save(&mut w);
    w.into_payload()
}

#[test]
fn the_state_layout_is_pinned_and_round_trips() {
    for (tag, speed, rotor) in [
        (
            0,
            [20.6, 10.0],
            RotorSpeed::Schedule(SpinUp {
                acceleration: 20.6,
                duration: 10.0,
            }),
        ),
        (
            1,
            [3.5, -0.25],
            RotorSpeed::Input {
                omega: 3.5,
                omega_dot: -0.25,
            },
        ),
    ] {
        let (values, mut model) = model();
        let i = inputs(rotor);
        model.blade.set_inputs(i).unwrap();
        let counters = [12.0, 3.0, 45.0];
        model.counters = counters;
        let bytes = saved(&model);
        let state = model.blade.state().to_vec();
        assert_eq!(
            bytes,
            expected(tag, speed, &i, &state, counters),
            "rotor speed tag {tag}"
        );
        let mut r = StateReader::new(&bytes);
        let loaded = RotorBlade::load(&values, &mut r).unwrap();
        r.finish().unwrap();
        assert_eq!(*loaded.blade.inputs(), i);
        assert_eq!(saved(&loaded), bytes, "load then save gives the same bytes");
    }
}

#[test]
fn a_state_with_an_unknown_rotor_speed_tag_is_refused() {
    let (values, model) = model();
    let mut bytes = saved(&model);
    bytes[..4].copy_from_slice(&7u32.to_le_bytes());
    let err = RotorBlade::load(&values, &mut StateReader::new(&bytes)).unwrap_err();
    assert!(err.contains("rotor speed mode 7"), "{err}");
}

#[test]
fn a_short_state_is_refused() {
    let (values, model) = model();
    let bytes = saved(&model);
    let err =
        RotorBlade::load(&values, &mut StateReader::new(&bytes[..bytes.len() - 8])).unwrap_err();
    assert!(err.contains("ends early"), "{err}");
}
