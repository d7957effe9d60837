use super::*;

/// The base motions: the harmonic's velocity is its displacement's derivative; the hold is linear.
#[test]
fn base_motions() {
    let h = Harmonic {
        amplitude: 2e-3,
        frequency: 50.0,
    };
    let (t, dt) = (0.0123, 1e-7);
    let derivative = (h.at(t + dt).0 - h.at(t - dt).0) / (2.0 * dt);
    assert!((derivative - h.at(t).1).abs() < 1e-7);
    assert!((h.at(0.005).0 - 2e-3).abs() < 1e-15); // a quarter period
    let hold = FirstOrderHold {
        t0: 1.0,
        displacement: 0.5,
        velocity: -2.0,
    };
    assert_eq!(hold.at(1.25), (0.0, -2.0));
}

/// At 2^20 s (12 days) plus a quarter period of 64 Hz, both exact in binary, the harmonic is at its
/// crest to the rounding of its own result: its velocity within 1e-12 of `A omega` (a phase
/// computed as the one product `omega t` would be off by 6e-8 rad there, the velocity by 6e-8).
#[test]
fn harmonic_phase_keeps_its_precision_at_large_times() {
    let h = Harmonic {
        amplitude: 2e-3,
        frequency: 64.0,
    };
    let t = 1048576.0 + 1.0 / 256.0;
    let (w, v) = h.at(t);
    let peak_rate = h.amplitude * h.omega();
    assert!((w - h.amplitude).abs() <= 1e-15 * h.amplitude, "{w}");
    assert!(v.abs() <= 1e-12 * peak_rate, "{v}");
    let (_, v_rounded) = (h.omega() * t).sin_cos();
    assert!(
        v_rounded.abs() > 1e-9,
        "the test's time must defeat the plain product"
    );
}
