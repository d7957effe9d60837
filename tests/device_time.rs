//! The device's integrator against the clock (`theory/device.md §3`): results independent of the
//! absolute time (a start at 1e6 s, the crossing of 2^15 s where the clock's rounding passes the
//! old snap), progress at internal steps near the clock's resolution, and a bound on the work of
//! one call.

use rotorblade::device::{
    BaseMotion, Device, DeviceError, DeviceMode, DeviceParameters, DeviceState, Harmonic,
    MAX_INTERNAL_STEPS,
};

/// The seed's 6/rev-like excitation of the default device: 1 mm at 40 Hz.
const BASE: Harmonic = Harmonic {
    amplitude: 1e-3,
    frequency: 40.0,
};

/// Runs the default device in `mode` from rest at `t0` over `span` (s) in calls of `h` with
/// internal steps of `solver_step`, the base shifted so that it sees `BASE` from its own start.
fn run(mode: DeviceMode, t0: f64, span: f64, h: f64, solver_step: f64) -> DeviceState {
    let p = DeviceParameters {
        mode,
        ..DeviceParameters::default()
    };
    let base = move |t: f64| BASE.at(t - t0);
    let (mut device, mut state) = Device::start(p, t0, &base).unwrap();
    let calls = (span / h).round() as usize;
    for k in 0..calls {
        let t = t0 + k as f64 * h;
        device
            .step(&mut state, t, h, solver_step, &base)
            .unwrap_or_else(|e| panic!("{mode:?} from {t0} s: {e}"));
    }
    state
}

fn positions(s: &DeviceState) -> [f64; 4] {
    [s.x_a, s.x_c, s.v_a, s.v_c]
}

/// A start at 1e6 s gives the run from 0 s: the clock's rounding there (1.2e-10 s) moves the
/// internal steps' ends by parts in 1e7 of a 1 ms step, so positions and velocities agree within
/// 1e-6 of the base amplitude (velocity: of amplitude x omega), every mode.
#[test]
fn a_start_at_a_million_seconds_gives_the_same_run() {
    for mode in [
        DeviceMode::Unlocked,
        DeviceMode::Locked,
        DeviceMode::Switched,
    ] {
        let early = run(mode, 0.0, 0.5, 1e-3, 1e-3);
        let late = run(mode, 1e6, 0.5, 1e-3, 1e-3);
        let scale = [1.0, 1.0, BASE.omega(), BASE.omega()].map(|s| s * BASE.amplitude);
        for ((a, b), s) in positions(&early).iter().zip(positions(&late)).zip(scale) {
            assert!((a - b).abs() <= 1e-6 * s, "{mode:?}: {a} against {b}");
        }
    }
}

/// Crossing 2^15 s (where the old grid index produced cells of rounding length and a non-finite
/// state) and 2^16 s in calls of 10 ms: every state finite and bounded by the static response.
#[test]
fn crossing_powers_of_two_of_the_clock_stays_finite() {
    for t0 in [32768.0 - 0.05, 65536.0 - 0.05] {
        let s = run(DeviceMode::Switched, t0, 0.1, 0.01, 1e-3);
        assert!(positions(&s).iter().all(|x| x.is_finite()), "{s:?}");
        assert!(s.x_c.abs() < 100.0 * BASE.amplitude);
    }
}

/// Internal steps of 1e-7 s past 1 s and of 1e-5 s past 16384 s (where the old grid index
/// rounded to a zero-length cell and the call never returned) finish, with the expected number
/// of internal steps (one per grid cell, the call's ends on the grid).
#[test]
fn internal_steps_near_the_clocks_resolution_make_progress() {
    for (t0, solver_step) in [(1.0, 1e-7), (16384.0, 1e-5), (86400.0, 1e-5)] {
        let p = DeviceParameters::default();
        let (mut device, mut state) = Device::start(p, t0, &BASE).unwrap();
        let h = 1e-3;
        let report = device.step(&mut state, t0, h, solver_step, &BASE).unwrap();
        let cells = (h / solver_step).round() as usize;
        assert!(
            report.substeps.abs_diff(cells) <= 1,
            "from {t0} s: {} internal steps for {cells} cells",
            report.substeps
        );
    }
}

/// A call that would take more than `MAX_INTERNAL_STEPS` internal steps is refused, with a
/// message giving its size, and leaves the state as it was.
#[test]
fn a_call_beyond_the_work_bound_is_refused() {
    let p = DeviceParameters::default();
    let (mut device, mut state) = Device::start(p, 0.0, &BASE).unwrap();
    let before = state;
    let h = 2.0 * MAX_INTERNAL_STEPS * 1e-4;
    let error = device.step(&mut state, 0.0, h, 1e-4, &BASE).unwrap_err();
    assert!(matches!(error, DeviceError::TooManySteps { .. }), "{error}");
    assert!(error.to_string().contains("2e7 internal steps"), "{error}");
    assert_eq!(positions(&state), positions(&before));
}
