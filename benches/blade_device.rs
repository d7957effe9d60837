//! Cost of RotorBlade's communication step with the impedance control device in place of the
//! pitch link, against the rigid link, at examples/device_hover.py's condition (206 rad/s, 0.1 rad
//! collective, 6/rev flap load, support 1e6 N/m, friction capacity 2.5 N, 0.125 ms steps), through
//! the generic FMI instance: the rigid link, the device unlocked, locked and switched with its
//! swashplate inside, and switched with an external swashplate moving as a 6/rev sinusoid.
//!
//! `cargo bench --bench blade_device` prints microseconds per 0.125 ms step (the median of five
//! repetitions of 0.1 s, after 0.2 s of settling) and the ratio to the rigid link's.

mod common;

use common::median_us;

use rotorblade::fmi::instance::Component;
use rotorblade::fmi::logging::Logger;
use rotorblade::fmi::variables::VarType;

const STEP: f64 = 1.25e-4;
const OMEGA: f64 = 206.0;

/// An initialized RotorBlade at the condition, with the Enumerations `choices` (name, item).
fn instance(choices: &[(&str, &str)]) -> (Box<dyn Component>, Option<[u32; 2]>) {
    let entry = rotorblade::models::all()
        .expect("the model table builds")
        .into_iter()
        .find(|m| m.description.info.model_identifier == "RotorBlade")
        .expect("RotorBlade exists");
    let vars = &entry.description.variables;
    let vr = |name: &str| {
        vars.iter()
            .position(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}")) as u32
    };
    let mut c = entry.instantiate(Logger::silent());
    c.setup_experiment(0.0, None).unwrap();
    let enums = [
        ("rotor.speed_mode", "input"),
        ("initial.state", "steady"),
        ("hub.type", "articulated"),
    ];
    for (name, item) in enums.iter().chain(choices) {
        let VarType::Enumeration(e) = &vars[vr(name) as usize].ty else {
            panic!("{name} is not an Enumeration")
        };
        c.set_integer(&[vr(name)], &[e.value_of(item).expect("an item")])
            .unwrap();
    }
    let reals = [
        ("rotor.omega_input", OMEGA),
        ("modes.rotor_speed", OMEGA),
        ("control.collective", 0.1),
        ("aero.hh_amplitude", 2000.0),
        ("device.friction_capacity", 2.5),
        ("device.support_stiffness", 1e6),
        ("device.support_damping", 20.0),
        ("hub.lag_hinge_stiffness", 50.0),
        ("hub.lag_damper", 5.0),
        ("solver.step", STEP),
        // The external swashplate starts at the rest height d sin(collective).
        ("swashplate.position_input", 0.1 * 0.1f64.sin()),
    ];
    for (name, value) in reals {
        c.set_real(&[vr(name)], &[value]).unwrap();
    }
    c.set_integer(&[vr("aero.hh_harmonic")], &[6]).unwrap();
    c.set_integer(&[vr("rotor.blade_count")], &[4]).unwrap();
    c.set_boolean(&[vr("aero.enabled")], &[true]).unwrap();
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    let external = choices.contains(&("device.swashplate", "external"));
    let inputs = external.then(|| {
        [
            vr("swashplate.position_input"),
            vr("swashplate.velocity_input"),
        ]
    });
    (c, inputs)
}

/// Microseconds per step: the median over `reps` repetitions of `n` steps, after `settle` steps.
fn per_step(
    c: &mut dyn Component,
    inputs: Option<[u32; 2]>,
    settle: usize,
    reps: usize,
    n: usize,
) -> f64 {
    let mut k = 0usize;
    let mut step = |c: &mut dyn Component| {
        let t = k as f64 * STEP;
        if let Some(vrs) = inputs {
            // A 10 um 6/rev swashplate motion about its rest.
            let w = 6.0 * OMEGA;
            let rest = 0.1 * 0.1f64.sin();
            c.set_real(
                &vrs,
                &[rest + 1e-5 * (w * t).sin(), 1e-5 * w * (w * t).cos()],
            )
            .unwrap();
        }
        c.do_step(t, STEP).unwrap();
        k += 1;
    };
    for _ in 0..settle {
        step(c);
    }
    median_us(reps, n, |_| step(c))
}

fn main() {
    println!("machine: {}", common::machine());
    println!("load average (1, 5, 15 min): {}", common::load_average());
    let cases: [(&str, &[(&str, &str)]); 5] = [
        ("rigid link", &[]),
        (
            "device unlocked",
            &[("device.pitch_link", "device"), ("device.mode", "unlocked")],
        ),
        (
            "device locked",
            &[("device.pitch_link", "device"), ("device.mode", "locked")],
        ),
        (
            "device switched",
            &[("device.pitch_link", "device"), ("device.mode", "switched")],
        ),
        (
            "device switched, external swashplate",
            &[
                ("device.pitch_link", "device"),
                ("device.mode", "switched"),
                ("device.swashplate", "external"),
            ],
        ),
    ];
    let (settle, reps, n) = (1600, 5, 800);
    let mut rigid = None;
    for (name, choices) in cases {
        let (mut c, inputs) = instance(choices);
        let us = per_step(c.as_mut(), inputs, settle, reps, n);
        let base = *rigid.get_or_insert(us);
        println!(
            "{name:38}: {us:7.1} us per {:.3} ms step ({:.2} x the rigid link's; {:.1} x real time)",
            STEP * 1e3,
            us / base,
            STEP * 1e6 / us
        );
    }
}
