//! Cross-section constants of the blade (seed Eqs. 10-13 and Appendix C; theory/structure.md §2).
//!
//! Coordinates of the section: `eta` along the chord (positive toward the leading edge, which
//! for the hingeless blade is the direction of rotation) and `xi` thickness-wise. As theory/structure.md §2
//! explains, the seed's `k_m1^2` is the thickness-wise mass radius of gyration
//! (`int rho xi^2 / m`, the small one) and `k_m2^2` the chordwise one (`int rho eta^2 / m`).

use super::error::BladeError;
use crate::limits::{Limits, number};
use serde::{Deserialize, Serialize};

/// Young's modulus assumed for the seed's aluminium blade (Pa): the seed does not print E;
/// 73.1 GPa (2024-T3) turns its geometric constants A, B1, B2 into EA, EB1, EB2.
pub const SEED_YOUNG_MODULUS: f64 = 73.1e9;

/// Section properties of a (uniform) blade, SI units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SectionProperties {
    /// m, kg/m (`blade.mass_per_length`).
    pub mass_per_length: f64,
    /// e, centre-of-mass offset ahead of the elastic axis, m (`blade.cg_offset`).
    pub cg_offset: f64,
    /// k_m1^2, thickness-wise mass radius of gyration squared, m^2 (`blade.k_m1_sq`).
    pub k_m1_sq: f64,
    /// k_m2^2, chordwise mass radius of gyration squared, m^2 (`blade.k_m2_sq`).
    pub k_m2_sq: f64,
    /// EA, N (`blade.EA`).
    pub ea: f64,
    /// EI_y', flap bending stiffness, N m^2 (`blade.EI_flap`).
    pub ei_flap: f64,
    /// EI_z', lag (chordwise) bending stiffness, N m^2 (`blade.EI_lag`).
    pub ei_lag: f64,
    /// GJ, N m^2 (`blade.GJ`).
    pub gj: f64,
    /// k_A^2, polar radius of gyration of the area, m^2 (`blade.k_A_sq`): trapeze effect.
    pub k_a_sq: f64,
    /// e_A, tension-axis offset ahead of the elastic axis, m (`blade.tension_axis_offset`).
    pub tension_axis_offset: f64,
    /// E B1, N m^4 (`blade.EB1`).
    pub eb1: f64,
    /// E B2, N m^3 (`blade.EB2`).
    pub eb2: f64,
    /// E C1, warping rigidity, N m^4 (`blade.EC1`); when positive, the root also restrains
    /// warping (`phi' = 0`).
    pub ec1: f64,
    /// Chord, m (`blade.chord`); bounds the offsets, used by the aerodynamics.
    pub chord: f64,
    /// Built-in twist rate theta', rad/m (`blade.pretwist`): theta(x) = theta_root + pretwist x.
    pub pretwist: f64,
}

impl SectionProperties {
    /// The seed's blade (Appendix C, NACA 0012 aluminium shell, chord 7.53 cm, skin 1.5 mm)
    /// with E = 73.1 GPa: EA = 1.528e7 N, EB1 = 6.90 N m^4, EB2 = 3.387e3 N m^3.
    ///
    /// Note: the seed's B2 (4.634e-8 m^5) breaks the Cauchy-Schwarz bound
    /// |B2| <= sqrt(I_z' B1) = 2.8e-9 m^5, so the quartic part of the strain energy in the
    /// twist rate is not positive for |phi'| above about 0.8 rad/m. The seed case never gets
    /// near that; [`validate`](Self::validate) checks the linearized stiffness only.
    pub fn seed_blade() -> Self {
        let e = SEED_YOUNG_MODULUS;
        Self {
            mass_per_length: 0.5788,
            cg_offset: 1.722e-12,
            k_m1_sq: 7.217e-7,
            k_m2_sq: 4.094e-4,
            ea: e * 2.090e-4,
            ei_flap: 10.56,
            ei_lag: 5.988e3,
            gj: 3.047e2,
            k_a_sq: 4.101e-4,
            tension_axis_offset: 1.053e-11,
            eb1: e * 9.440e-11,
            eb2: e * 4.634e-8,
            ec1: 0.0,
            chord: 0.0753,
            pretwist: 0.0,
        }
    }

    /// k_m^2 = k_m1^2 + k_m2^2, m^2.
    pub fn k_m_sq(&self) -> f64 {
        self.k_m1_sq + self.k_m2_sq
    }

    /// `blade.mass_per_length`: 1 g/m (a thin strip) to 1e4 kg/m, far above a full-scale
    /// blade's 10-20 kg/m.
    pub const MASS_PER_LENGTH: Limits = Limits::new(1e-3, 1e4, "kg/m");
    /// `blade.EI_flap`, `blade.EI_lag`, `blade.GJ`: 1e-3 N m^2 (a thin film) to 1e9 N m^2, a
    /// hundred times a full-scale blade's lag stiffness (about 1e7 N m^2).
    pub const BENDING: Limits = Limits::new(1e-3, 1e9, "N.m2");
    /// `blade.EA`: 1 N to 1e12 N, a steel section of 5 m^2 (a full-scale blade: about 1e9 N;
    /// the rigid-blade checks take the seed's 1.5e7 N times 1e4).
    pub const AXIAL: Limits = Limits::new(1.0, 1e12, "N");
    /// `blade.k_m1_sq`, `blade.k_m2_sq`, `blade.k_A_sq`: 0 to 1 m^2 (a radius of gyration of
    /// 1 m, half the largest chord); the mass radii are further bound by the chord.
    pub const GYRATION_SQ: Limits = Limits::new(0.0, 1.0, "m2");
    /// `blade.cg_offset`, `blade.tension_axis_offset`: within 1 m of the elastic axis (half the
    /// largest chord); further bound by half the blade's chord.
    pub const OFFSET: Limits = Limits::new(-1.0, 1.0, "m");
    /// `blade.EB1`, `blade.EC1`: 0 to 1e9 N m^4 (seed: EB1 = 6.9 N m^4, EC1 = 0).
    pub const QUARTIC: Limits = Limits::new(0.0, 1e9, "N.m4");
    /// `blade.EB2`: within 1e9 N m^3 either way (seed: 3.4e3 N m^3).
    pub const EB2: Limits = Limits::new(-1e9, 1e9, "N.m3");
    /// `blade.chord`: 1 mm to 2 m, beyond any rotor blade's (full scale: 0.5-0.8 m).
    pub const CHORD: Limits = Limits::new(1e-3, 2.0, "m");
    /// `blade.pretwist`: within 10 rad/m either way; with the length, |pretwist * length| < pi.
    pub const PRETWIST: Limits = Limits::new(-10.0, 10.0, "rad/m");

    /// Checks every constant against its range, then the combinations; the error names the FMU
    /// variable at fault.
    pub fn validate(&self) -> Result<(), BladeError> {
        for (limits, name, v) in [
            (
                Self::MASS_PER_LENGTH,
                "blade.mass_per_length",
                self.mass_per_length,
            ),
            (Self::BENDING, "blade.EI_flap", self.ei_flap),
            (Self::BENDING, "blade.EI_lag", self.ei_lag),
            (Self::BENDING, "blade.GJ", self.gj),
            (Self::AXIAL, "blade.EA", self.ea),
            (Self::CHORD, "blade.chord", self.chord),
            (Self::GYRATION_SQ, "blade.k_m1_sq", self.k_m1_sq),
            (Self::GYRATION_SQ, "blade.k_m2_sq", self.k_m2_sq),
            (Self::GYRATION_SQ, "blade.k_A_sq", self.k_a_sq),
            (Self::OFFSET, "blade.cg_offset", self.cg_offset),
            (
                Self::OFFSET,
                "blade.tension_axis_offset",
                self.tension_axis_offset,
            ),
            (Self::QUARTIC, "blade.EB1", self.eb1),
            (Self::EB2, "blade.EB2", self.eb2),
            (Self::QUARTIC, "blade.EC1", self.ec1),
            (Self::PRETWIST, "blade.pretwist", self.pretwist),
        ] {
            limits.check(name, v)?;
        }
        let half_chord = 0.5 * self.chord;
        for (name, v) in [
            ("blade.cg_offset", self.cg_offset),
            ("blade.tension_axis_offset", self.tension_axis_offset),
        ] {
            if v.abs() >= half_chord {
                return Err(BladeError::InvalidParameter {
                    name,
                    value: v,
                    allowed: format!("|value| < {} m (half blade.chord)", number(half_chord)),
                });
            }
        }
        // The torsional inertia must be positive (k_m^2 > 0), and the mass radii of gyration
        // cannot exceed the section's half chord.
        let km = self.k_m_sq();
        if km <= 0.0 || km > half_chord * half_chord {
            return Err(BladeError::InvalidParameter {
                name: "blade.k_m2_sq",
                value: self.k_m2_sq,
                allowed: format!(
                    "k_m1_sq + k_m2_sq in (0, {}] m2 (positive torsional inertia, within half the chord)",
                    number(half_chord * half_chord)
                ),
            });
        }
        self.check_coupled_stiffness()
    }

    /// The linearized section stiffness in (axial strain, twist rate, lag curvature) about the
    /// built-in twist must be positive definite (theory/structure.md §2). Checked on its
    /// correlation form `r_ij = k_ij / sqrt(k_ii k_jj)` (no overflow for any allowed value);
    /// the error names the coupling at fault: `k_A_sq` (axial-twist), `tension_axis_offset`
    /// (axial-lag) or `EB2` (twist-lag).
    fn check_coupled_stiffness(&self) -> Result<(), BladeError> {
        let tw = self.pretwist;
        let diagonal = [self.ea, self.gj + self.eb1 * tw * tw, self.ei_lag];
        let r = |k: f64, i: usize, j: usize| k / (diagonal[i].sqrt() * diagonal[j].sqrt());
        let r01 = r(self.ea * self.k_a_sq * tw, 0, 1);
        let r02 = r(-self.ea * self.tension_axis_offset, 0, 2);
        let r12 = r(-self.eb2 * tw, 1, 2);
        let determinant = 1.0 - r01 * r01 - r02 * r02 - r12 * r12 + 2.0 * r01 * r02 * r12;
        if r01.abs() < 1.0 && r02.abs() < 1.0 && r12.abs() < 1.0 && determinant > 0.0 {
            return Ok(());
        }
        let (name, value, _, what) = [
            (
                "blade.k_A_sq",
                self.k_a_sq,
                r01,
                "|EA k_A_sq pretwist| < sqrt(EA (GJ + EB1 pretwist^2))",
            ),
            (
                "blade.tension_axis_offset",
                self.tension_axis_offset,
                r02,
                "|EA tension_axis_offset| < sqrt(EA EI_lag)",
            ),
            (
                "blade.EB2",
                self.eb2,
                r12,
                "|EB2 pretwist| < sqrt((GJ + EB1 pretwist^2) EI_lag)",
            ),
        ]
        .into_iter()
        .map(|(n, v, r, w)| (n, v, r.abs(), w))
        .fold(
            ("", 0.0, -1.0, ""),
            |best, c| if c.2 > best.2 { c } else { best },
        );
        Err(BladeError::InvalidParameter {
            name,
            value,
            allowed: format!(
                "with blade.pretwist = {}: a positive definite section stiffness ({what})",
                number(tw)
            ),
        })
    }
}

impl Default for SectionProperties {
    fn default() -> Self {
        Self::seed_blade()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_constants_match_model_md_table() {
        // The seed case (theory/structure.md §2): EA = 1.528e7 N, EB1 = 6.90 N m^4,
        // EB2 = 3.387e3 N m^3 (E = 73.1 GPa).
        let s = SectionProperties::seed_blade();
        assert!((s.ea - 1.528e7).abs() / 1.528e7 < 1e-3);
        assert!((s.eb1 - 6.90).abs() / 6.90 < 1e-3);
        assert!((s.eb2 - 3.387e3).abs() / 3.387e3 < 1e-3);
        // k_m^2 = 4.101e-4 m^2 within the table's rounding.
        assert!((s.k_m_sq() - 4.101e-4).abs() < 1e-7);
        s.validate().unwrap();
    }

    #[test]
    fn invalid_values_name_the_fmu_variable() {
        let mut s = SectionProperties::seed_blade();
        s.ei_flap = -1.0;
        let msg = s.validate().unwrap_err().to_string();
        assert!(
            msg.contains("blade.EI_flap") && msg.contains("[0.001, 1e9] N.m2"),
            "{msg}"
        );
        let mut s = SectionProperties::seed_blade();
        s.gj = f64::NAN;
        assert!(s.validate().unwrap_err().to_string().contains("blade.GJ"));
        let mut s = SectionProperties::seed_blade();
        s.cg_offset = 0.1;
        assert!(
            s.validate()
                .unwrap_err()
                .to_string()
                .contains("blade.cg_offset")
        );
        let mut s = SectionProperties::seed_blade();
        s.pretwist = 2.0; // EB2 * theta' too large for GJ * EI_lag
        assert!(s.validate().unwrap_err().to_string().contains("blade.EB2"));
        // Each coupling is named, never overflowing into another's name (issue 12).
        let mut s = SectionProperties::seed_blade();
        s.ea = 1e11;
        s.pretwist = 0.5;
        s.k_a_sq = 0.1;
        let msg = s.validate().unwrap_err().to_string();
        assert!(msg.contains("blade.k_A_sq"), "{msg}");
        let mut s = SectionProperties::seed_blade();
        s.ea = 1e308;
        let msg = s.validate().unwrap_err().to_string();
        assert!(
            msg.contains("blade.EA") && msg.contains("got 1e308"),
            "{msg}"
        );
    }
}
