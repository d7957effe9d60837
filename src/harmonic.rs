//! Least-squares harmonic fits, used to read a transmissibility off a simulated response
//! (`theory/device.md §7`: the swashplate's response at the excitation harmonic).
//!
//! Method: ordinary least squares of the samples on the basis `1, cos(k omega t), sin(k omega t)`,
//! `k = 1..=harmonics`, solved through the normal equations (Cholesky). Fit a steady state only: drop
//! the transient first, then fit over a whole number of excitation periods ([`whole_periods`] picks
//! that window). Over whole periods of uniformly spaced samples the basis is orthogonal, so each
//! coefficient is the discrete Fourier coefficient of its harmonic and a decaying transient or a
//! harmonic left out of the basis leaks into the fit only through its non-periodic part.
//!
//! Sign convention: the excitation of the device is a sine, `w = A sin(omega t)`, so the fit is read in
//! the sine form `y = mean + amplitude sin(omega t + phase)`; [`HarmonicFit::complex_amplitude`] is
//! `amplitude e^(i phase)`, so that the ratio of two fits' complex amplitudes is the transfer function
//! `H(omega)` in the `e^(i omega t)` convention of [`crate::device::analytic`].

use nalgebra::{Complex, DMatrix, DVector};
use std::ops::Range;

/// One harmonic fitted to a signal: `y(t) ~ mean + cos * cos(omega t) + sin * sin(omega t)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HarmonicFit {
    /// Mean of the signal over the window (signal units).
    pub mean: f64,
    /// Coefficient of `cos(omega t)` (signal units).
    pub cos: f64,
    /// Coefficient of `sin(omega t)` (signal units).
    pub sin: f64,
}

impl HarmonicFit {
    /// Amplitude `sqrt(cos^2 + sin^2)` (signal units).
    pub fn amplitude(&self) -> f64 {
        self.cos.hypot(self.sin)
    }

    /// Phase (rad) in the sine form `y = mean + amplitude sin(omega t + phase)`, in (-pi, pi].
    pub fn phase(&self) -> f64 {
        self.cos.atan2(self.sin)
    }

    /// `amplitude e^(i phase)`: the complex amplitude in the `e^(i omega t)` convention.
    pub fn complex_amplitude(&self) -> Complex<f64> {
        Complex::new(self.sin, self.cos)
    }

    /// The fitted signal at time `t` (s) for the angular frequency `omega` (rad/s) it was fitted with.
    pub fn evaluate(&self, t: f64, omega: f64) -> f64 {
        let (s, c) = (omega * t).sin_cos();
        self.mean + self.cos * c + self.sin * s
    }
}

/// Several harmonics of one fundamental fitted together:
/// `y(t) ~ mean + sum_k (cos[k-1] cos(k omega t) + sin[k-1] sin(k omega t))`.
#[derive(Clone, Debug, PartialEq)]
pub struct MultiHarmonicFit {
    /// Mean of the signal (signal units).
    pub mean: f64,
    /// Cosine coefficients of harmonics `1..=n` (signal units).
    pub cos: Vec<f64>,
    /// Sine coefficients of harmonics `1..=n` (signal units).
    pub sin: Vec<f64>,
}

impl MultiHarmonicFit {
    /// The fit of harmonic `k` (1-based) alone, with the common mean; `None` if `k` was not fitted.
    pub fn harmonic(&self, k: usize) -> Option<HarmonicFit> {
        let i = k.checked_sub(1)?;
        Some(HarmonicFit {
            mean: self.mean,
            cos: *self.cos.get(i)?,
            sin: *self.sin.get(i)?,
        })
    }
}

/// Least-squares fit of the fundamental `omega` (rad/s) to samples `y` at times `t` (s).
///
/// Returns NaN coefficients when the samples cannot determine the harmonic (fewer than three samples,
/// or all at the same phase).
///
/// # Panics
/// If `t` and `y` differ in length.
pub fn fit(t: &[f64], y: &[f64], omega: f64) -> HarmonicFit {
    let f = fit_harmonics(t, y, omega, 1);
    HarmonicFit {
        mean: f.mean,
        cos: f.cos[0],
        sin: f.sin[0],
    }
}

/// Least-squares fit of the mean and harmonics `1..=harmonics` of `omega` (rad/s).
///
/// Returns NaN coefficients when the normal equations are singular (fewer than `2 harmonics + 1`
/// samples, or samples that do not separate the harmonics).
///
/// # Panics
/// If `t` and `y` differ in length.
pub fn fit_harmonics(t: &[f64], y: &[f64], omega: f64, harmonics: usize) -> MultiHarmonicFit {
    assert_eq!(t.len(), y.len(), "harmonic fit: t and y differ in length");
    let n = 2 * harmonics + 1;
    let mut normal = DMatrix::<f64>::zeros(n, n);
    let mut rhs = DVector::<f64>::zeros(n);
    let mut basis = DVector::<f64>::zeros(n);
    for (&ti, &yi) in t.iter().zip(y) {
        basis[0] = 1.0;
        for k in 1..=harmonics {
            let (s, c) = (k as f64 * omega * ti).sin_cos();
            basis[2 * k - 1] = c;
            basis[2 * k] = s;
        }
        normal.ger(1.0, &basis, &basis, 1.0);
        rhs.axpy(yi, &basis, 1.0);
    }
    // A pivot that is tiny next to the largest diagonal term means the samples do not separate the
    // basis functions (rank deficiency shows up as a rounding-level pivot, not as a failed Cholesky).
    let largest = normal.diagonal().max();
    let solution = normal
        .cholesky()
        .filter(|ch| {
            ch.l_dirty()
                .diagonal()
                .iter()
                .all(|&l| l * l > 1e-10 * largest)
        })
        .map(|ch| ch.solve(&rhs));
    let coefficient = |i: usize| solution.as_ref().map_or(f64::NAN, |s| s[i]);
    MultiHarmonicFit {
        mean: coefficient(0),
        cos: (1..=harmonics).map(|k| coefficient(2 * k - 1)).collect(),
        sin: (1..=harmonics).map(|k| coefficient(2 * k)).collect(),
    }
}

/// Indices of the samples in the last `periods` whole periods of `omega` (rad/s): those with
/// `t_last - periods T < t <= t_last` (`T = 2 pi / omega`), half open so that uniformly spaced samples
/// whose spacing divides `T` cover each phase exactly `periods` times. Assumes `t` is increasing.
/// Returns the whole range when the record is shorter than the window.
pub fn whole_periods(t: &[f64], omega: f64, periods: usize) -> Range<usize> {
    let Some(&t_last) = t.last() else {
        return 0..0;
    };
    let window = periods as f64 * std::f64::consts::TAU / omega;
    // A small allowance so that a sample exactly one window before the last is excluded despite rounding.
    let start_time = t_last - window * (1.0 - 1e-9);
    let start = t.partition_point(|&ti| ti < start_time);
    start..t.len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};

    fn uniform(samples_per_period: usize, periods: usize, omega: f64, t0: f64) -> Vec<f64> {
        let dt = TAU / omega / samples_per_period as f64;
        (0..samples_per_period * periods)
            .map(|i| t0 + i as f64 * dt)
            .collect()
    }

    /// A pure sinusoid with a mean is recovered to rounding error (exact least squares).
    #[test]
    fn recovers_mean_amplitude_and_phase_of_a_sinusoid() {
        let omega = TAU * 37.0;
        let t = uniform(50, 7, omega, 0.123);
        let (a, phi, mean) = (2.5e-3, 0.7, -0.4);
        let y: Vec<f64> = t
            .iter()
            .map(|&t| mean + a * (omega * t + phi).sin())
            .collect();
        let f = fit(&t, &y, omega);
        assert!((f.mean - mean).abs() < 1e-12);
        assert!((f.amplitude() - a).abs() < 1e-14);
        assert!((f.phase() - phi).abs() < 1e-10);
        let z = f.complex_amplitude();
        assert!((z - Complex::from_polar(a, phi)).norm() < 1e-14);
        assert!((f.evaluate(t[17], omega) - y[17]).abs() < 1e-14);
    }

    /// Over whole periods, harmonics outside the basis do not leak into the fundamental
    /// (discrete orthogonality of uniformly sampled sines).
    #[test]
    fn other_harmonics_do_not_leak_over_whole_periods() {
        let omega = TAU * 10.0;
        let t = uniform(64, 5, omega, 0.0);
        let y: Vec<f64> = t
            .iter()
            .map(|&t| {
                (omega * t).cos() + 0.3 * (3.0 * omega * t).sin() + 0.2 * (2.0 * omega * t).cos()
            })
            .collect();
        let f = fit(&t, &y, omega);
        assert!((f.cos - 1.0).abs() < 1e-12 && f.sin.abs() < 1e-12 && f.mean.abs() < 1e-12);
        let m = fit_harmonics(&t, &y, omega, 3);
        assert!((m.cos[1] - 0.2).abs() < 1e-12 && (m.sin[2] - 0.3).abs() < 1e-12);
        assert!(m.harmonic(4).is_none());
        assert_eq!(m.harmonic(1).map(|h| h.cos.round()), Some(1.0));
    }

    /// Non-uniform samples: least squares still recovers an exactly representable signal.
    #[test]
    fn non_uniform_samples_are_fitted_exactly() {
        let omega = 3.0;
        let t: Vec<f64> = (0..200).map(|i| (i as f64 * 0.05).powf(1.3)).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| 1.0 + 2.0 * (omega * t).sin() - 0.5 * (omega * t).cos())
            .collect();
        let f = fit(&t, &y, omega);
        assert!(
            (f.mean - 1.0).abs() < 1e-10
                && (f.sin - 2.0).abs() < 1e-10
                && (f.cos + 0.5).abs() < 1e-10
        );
    }

    /// Too few samples give NaN, not a misleading number.
    #[test]
    fn underdetermined_fit_is_nan() {
        let f = fit(&[0.0, 1.0], &[1.0, 2.0], 1.0);
        assert!(f.mean.is_nan() && f.amplitude().is_nan());
        let f = fit(&[0.5; 10], &[1.0; 10], 1.0);
        assert!(f.amplitude().is_nan());
    }

    /// The window holds exactly `periods` periods of samples.
    #[test]
    fn whole_period_window() {
        let omega = PI; // period 2 s
        let t: Vec<f64> = (0..=100).map(|i| i as f64 * 0.1).collect(); // 0 ..= 10 s
        let r = whole_periods(&t, omega, 3);
        assert_eq!(r.len(), 60);
        assert!((t[r.start] - 4.1).abs() < 1e-12);
        assert_eq!(whole_periods(&t, omega, 100), 0..101);
        assert_eq!(whole_periods(&[], omega, 1), 0..0);
    }
}
