//! Shared test fixtures: the uniform "classic table" blade in units where m = R = EI_flap = 1.

use super::model::BladeConfig;
use super::section::SectionProperties;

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
