//! The step-size control's accuracy (theory/time_integration.md §4): the error against a fine
//! reference falls with `solver.tolerance` as the controller's order says, and the seed case
//! runs at `solver.step` with no rejection at the default tolerance.

use crate::blade::assembly::DOF_PER_NODE;
use crate::blade::testing::held;
use crate::blade::{BladeConfig, BladeInputs, BladeModel, STATION_COUNT};

/// The seed blade preloaded at 100 rad/s and released (a free vibration in flap, lag and
/// pitch), run 0.05 s in 1 ms communication steps at `tolerance`; the final nodal lag, flap and
/// twist, and the steps taken and rejected.
fn released(tolerance: f64) -> (Vec<f64>, usize, usize) {
    let mut cfg = BladeConfig::default();
    cfg.solver.tolerance = tolerance;
    cfg.solver.min_step = 1e-9;
    cfg.solver.newton_tolerance = 1e-10;
    let mut m = BladeModel::new(cfg).unwrap();
    let mut inputs = held(100.0);
    inputs.loads.station_flap = [5.0; STATION_COUNT];
    inputs.loads.station_lag = [20.0; STATION_COUNT];
    inputs.loads.station_pitch = [0.5; STATION_COUNT];
    m.initialize_steady(0.0, &inputs).unwrap();
    m.restart(&held(100.0)).unwrap();
    let (mut steps, mut rejected) = (0, 0);
    for k in 0..50 {
        let r = m.step(k as f64 * 1e-3, 1e-3, &held(100.0)).unwrap();
        steps += r.substeps;
        rejected += r.rejected;
    }
    // The nodal lag, flap and twist (the motion the outputs show).
    let q = &m.state().q;
    let nodal = (0..q.len())
        .filter(|i| matches!(i % DOF_PER_NODE, 2 | 4 | 6))
        .map(|i| q[i])
        .collect();
    (nodal, steps, rejected)
}

#[test]
fn error_falls_with_the_tolerance_as_the_controllers_order_says() {
    let (reference, _, _) = released(1e-10);
    let scale = reference.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let tolerances = [1e-5, 1e-6, 1e-7];
    let mut errors = Vec::new();
    for &tol in &tolerances {
        let (q, steps, rejected) = released(tol);
        let e = q
            .iter()
            .zip(&reference)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()))
            / scale;
        println!("tolerance {tol:.0e}: {steps} steps, {rejected} rejected, error {e:.3e}");
        errors.push(e);
    }
    // Second order with the local error held at the tolerance: steps ~ tol^(1/3), global
    // error ~ h^2 ~ tol^(2/3), a decade of tolerance 10^(2/3) = 4.6 in error.
    for w in errors.windows(2) {
        let slope = (w[0] / w[1]).log10();
        assert!((0.4..=1.1).contains(&slope), "slope {slope}: {errors:?}");
    }
}

#[test]
fn seed_case_at_the_default_tolerance_runs_at_the_solver_step() {
    let mut m = BladeModel::new(BladeConfig::default()).unwrap();
    let inputs = BladeInputs::default();
    m.initialize(0.0, &inputs).unwrap();
    for k in 0..200 {
        let r = m.step(k as f64 * 1e-3, 1e-3, &inputs).unwrap();
        assert_eq!((r.substeps, r.rejected), (1, 0), "step {k}");
    }
}
