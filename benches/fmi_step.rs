//! Cost of one communication step and of one get/set round trip of all outputs, through the
//! generic FMI instance (the same code the C ABI calls, minus the pointer checks).
//!
//! `cargo bench --bench fmi_step` prints microseconds per call: the median of several
//! repetitions, so that a noisy machine disturbs the figure less.

mod common;

use common::median_us;

use std::hint::black_box;

use rotorblade::fmi::instance::Component;
use rotorblade::fmi::logging::Logger;
use rotorblade::fmi::variables::{Kind, VarType};

/// An initialized instance of model `id`, with the value references of its Real outputs and inputs.
struct Bench {
    component: Box<dyn Component>,
    outputs: Vec<u32>,
    inputs: Vec<u32>,
}

fn instance(id: &str) -> Bench {
    let entry = rotorblade::models::all()
        .expect("the model table builds")
        .into_iter()
        .find(|m| m.description.info.model_identifier == id)
        .expect("model exists");
    let reals = |kind: Kind| -> Vec<u32> {
        let vars = &entry.description.variables;
        (0..vars.len() as u32)
            .filter(|&i| {
                let v = &vars[i as usize];
                v.kind == kind && matches!(v.ty, VarType::Real { .. })
            })
            .collect()
    };
    let (outputs, inputs) = (reals(Kind::Output), reals(Kind::Input));
    let mut component = entry.instantiate(Logger::silent());
    component.setup_experiment(0.0, None).unwrap();
    component.enter_initialization_mode().unwrap();
    component.exit_initialization_mode().unwrap();
    Bench {
        component,
        outputs,
        inputs,
    }
}

fn main() {
    println!("machine: {}", common::machine());
    println!("load average (1, 5, 15 min): {}", common::load_average());

    bench_model("ImpedanceDevice");
}

fn bench_model(id: &str) {
    let Bench {
        component: mut c,
        outputs,
        inputs,
    } = instance(id);
    let h = 1e-3;
    let step = median_us(7, 2000, |i| {
        c.do_step(i as f64 * h, h).unwrap();
    });
    let mut values = vec![0.0; outputs.len()];
    let zeros = vec![0.0; inputs.len()];
    let t_end = 7.0 * 2000.0 * h;
    let mut k = 0usize;
    // A short step makes outputs stale; subtracting the bare step leaves the set + get cost.
    let round_trip = median_us(7, 2000, |_| {
        c.set_real(&inputs, &zeros).unwrap();
        c.do_step(t_end + k as f64 * 1e-6, 1e-6).unwrap();
        k += 1;
        c.get_real(&outputs, &mut values).unwrap();
        black_box(&values);
    }) - median_us(7, 2000, |_| {
        c.do_step(t_end + k as f64 * 1e-6, 1e-6).unwrap();
        k += 1;
    });
    let get_only = median_us(7, 20000, |_| {
        c.get_real(&outputs, &mut values).unwrap();
        black_box(&values);
    });
    println!(
        "{id}: fmi2DoStep (1 ms communication step, default solver.step): {step:.2} us; \
         set {} inputs + get {} outputs after a step: {round_trip:.2} us; \
         repeated get of all outputs (cached): {get_only:.3} us",
        inputs.len(),
        outputs.len()
    );
}
