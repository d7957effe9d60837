//! Shared test fixtures: the uniform "classic table" blade in units where m = R = EI_flap = 1.

use super::element::Drive;
use super::kinematics::RotorSpeed;
use super::section::SectionProperties;
use super::{BladeConfig, BladeInputs, Structure};

/// A uniform Euler-Bernoulli blade, R = m = EI_flap = 1: rotary inertia and the couplings off,
/// extension nearly rigid (EA = 1e7) so that the classic inextensible results apply.
pub fn uniform_config(elements: usize, ei_lag: f64) -> BladeConfig {
    BladeConfig {
        length: 1.0,
        section: SectionProperties {
            mass_per_length: 1.0,
            cg_offset: 0.0,
            k_m1_sq: 1e-8,
            k_m2_sq: 1e-6,
            ea: 1e7,
            ei_flap: 1.0,
            ei_lag,
            gj: 1.0,
            k_a_sq: 0.0,
            tension_axis_offset: 0.0,
            eb1: 0.0,
            eb2: 0.0,
            ec1: 0.0,
            chord: 0.1,
            pretwist: 0.0,
        },
        elements,
        mesh_grading: 1.0,
        ..BladeConfig::default()
    }
}

/// A smooth, nonzero state `(q, q', q'')` of `n` unknowns to linearize about.
pub fn sample_state(n: usize) -> [Vec<f64>; 3] {
    let val = |i: usize, k: f64| 0.01 * ((i as f64 * 1.7 + k).sin());
    [
        (0..n).map(|i| val(i, 0.0)).collect(),
        (0..n).map(|i| val(i, 1.0) * 10.0).collect(),
        (0..n).map(|i| val(i, 2.0) * 100.0).collect(),
    ]
}

/// The exact (dual-number) Jacobians of `st.forces` with respect to q, q' (and q'' when
/// `with_mass`) agree with central differences: truncation (relative 1e-6) plus the rounding of
/// a central difference of step 1e-6.
pub fn assert_jacobians_match_finite_differences(
    st: &Structure,
    drive: &Drive,
    state: &[Vec<f64>; 3],
    with_mass: bool,
) {
    let n = st.ndof;
    let [q, qd, qdd] = state;
    let mut f0 = vec![0.0; n];
    st.forces(drive, q, qd, qdd, &mut f0);
    let fmag = f0.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let coefs = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let count = if with_mass { 3 } else { 2 };
    for (which, coef) in coefs.into_iter().take(count).enumerate() {
        let mut jac = vec![0.0; n * n];
        st.jacobian(drive, q, qd, qdd, coef, |i, j, v| jac[i * n + j] += v);
        for j in 0..n {
            let h = 1e-6;
            let mut args = state.clone();
            args[which][j] += h;
            let mut fp = vec![0.0; n];
            st.forces(drive, &args[0], &args[1], &args[2], &mut fp);
            args[which][j] -= 2.0 * h;
            let mut fm = vec![0.0; n];
            st.forces(drive, &args[0], &args[1], &args[2], &mut fm);
            for i in 0..n {
                let fd = (fp[i] - fm[i]) / (2.0 * h);
                let scale = 1e-6 * jac[i * n + j].abs() + 100.0 * f64::EPSILON * fmag / h;
                assert!(
                    (fd - jac[i * n + j]).abs() < scale,
                    "d{which} ({i},{j}): fd {fd} vs {}",
                    jac[i * n + j]
                );
            }
        }
    }
}

/// Inputs holding the rotor speed at `omega` (rad/s), everything else at rest.
pub fn held(omega: f64) -> BladeInputs {
    BladeInputs {
        rotor: RotorSpeed::Input {
            omega,
            omega_dot: 0.0,
        },
        ..BladeInputs::default()
    }
}
