//! The device's parameters (FMU names `device.*`), their ranges and the derived masses and
//! stiffnesses (`theory/device.md §1`).

pub use crate::limits::ParameterError;
use crate::limits::{Limits, number};
use serde::{Deserialize, Serialize};

// ---------------------------------------------------------------------------------------------------

/// How the friction contact between the actuating and the controlled mass is operated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DeviceMode {
    /// Never engaged: three-body motion, the two masses independent.
    Unlocked,
    /// Always engaged: two-body motion while the stick force is within the capacity, slip beyond.
    Locked,
    /// Engaged and released by the state-switch law of seed Eq. 15.
    Switched,
}

/// Where the controlled mass (the swashplate) is integrated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Swashplate {
    /// Here: the controlled mass on `k1`, `c1` and its support spring and damper.
    #[default]
    Internal,
    /// In another model: its position and velocity are imposed ([`Device::set_swashplate`](super::Device::set_swashplate)),
    /// `device.controlled_mass` and the support are not used, and the device's force on it
    /// ([`DeviceState::force_on_swashplate`](super::DeviceState::force_on_swashplate)) is what that model receives.
    External,
}

/// Parameters of the device (FMU names `device.*`). SI units.
///
/// The defaults are scaled to the seed rotor (206 rad/s, 1/rev = 32.8 Hz; the 2-6/rev band is
/// 65.6-197 Hz): the unlocked swashplate resonance `sqrt(k1 / m_c)` = 55 Hz (1.7/rev) lies just below the
/// band and the locked resonance `sqrt((k1 + k2) / (m_a + m_c))` = 217 Hz (6.6/rev) just above it, so each
/// passive state has a resonance at one end of the band and the switched device moves between them.
/// Viscous damping is light (damping ratio 1.4% unlocked, 0.9% locked), enough for a harmonic response
/// to settle within about a second. The friction capacity (200 N) was chosen by sweeping 20-300 Hz at a
/// 1 mm base amplitude (tests): the switched device's peak transmissibility is 1.05, against passive
/// peaks of 34.7 (unlocked) and 56.8 (locked); from rest it stays locked after its first engagement up
/// to about 48 Hz and keeps switching above. 300 N gives a similar peak, 30-100 N a worse one. The
/// masses are free choices (only the frequencies and ratios matter); all of them remain parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DeviceParameters {
    /// Contact operation (`device.mode`).
    pub mode: DeviceMode,
    /// Actuating mass `m_a` (kg), > 0.
    pub actuating_mass: f64,
    /// Controlled mass `m_c`, the swashplate's share (kg), > 0.
    pub controlled_mass: f64,
    /// Stiffness `k1` from the pitch horn to the controlled mass (N/m), > 0.
    pub k1: f64,
    /// Stiffness `k2` from the pitch horn to the actuating mass (N/m), > 0.
    pub k2: f64,
    /// Viscous damper `c1` beside `k1` (N s/m), >= 0.
    pub c1: f64,
    /// Viscous damper `c2` beside `k2` (N s/m), >= 0.
    pub c2: f64,
    /// Friction capacity `F_max = mu N` of the engaged contact (N), >= 0; `+inf` clamps rigidly.
    pub friction_capacity: f64,
    /// Minimum time between two switches of the contact in switched mode (s), > 0 (anti-chattering).
    pub min_dwell: f64,
    /// Support spring `k_s` from the controlled mass to the frame (N/m), >= 0 (0: none, the
    /// seed's Eq. 14): the swashplate's servo stiffness. Its rest position is `x_c = 0`, so a
    /// user measures positions from the swashplate's rest height.
    pub support_stiffness: f64,
    /// Viscous damper `c_s` beside the support spring (N s/m), >= 0.
    pub support_damping: f64,
    /// Where the swashplate is integrated (`device.swashplate`).
    #[serde(default)]
    pub swashplate: Swashplate,
}

impl Default for DeviceParameters {
    fn default() -> Self {
        Self {
            mode: DeviceMode::Switched,
            actuating_mass: 0.25,
            controlled_mass: 1.0,
            // sqrt(1.2e5 / 1) = 346 rad/s = 55.1 Hz (1.7/rev).
            k1: 1.2e5,
            // sqrt((1.2e5 + 2.2e6) / 1.25) = 1362 rad/s = 216.8 Hz (6.6/rev);
            // actuator alone sqrt(2.2e6 / 0.25) = 2966 rad/s = 472 Hz.
            k2: 2.2e6,
            // Damping ratios 10 / (2 sqrt(1.2e5 * 1)) = 1.44%, 20 / (2 sqrt(2.2e6 * 0.25)) = 1.35%,
            // locked 30 / (2 sqrt(2.32e6 * 1.25)) = 0.88%.
            c1: 10.0,
            c2: 20.0,
            // About k1 x 1.7 mm: of the order of the spring forces at a 1 mm excitation.
            friction_capacity: 200.0,
            // 0.1 ms: a piezo clamp's switching time, 2% of the 6/rev period.
            min_dwell: 1e-4,
            // The seed's device: the swashplate floats on k1.
            support_stiffness: 0.0,
            support_damping: 0.0,
            swashplate: Swashplate::Internal,
        }
    }
}

impl DeviceParameters {
    /// `device.actuating_mass` and `device.controlled_mass`: 1 g to 100 kg, around the default
    /// device's 0.25 and 1 kg by more than two orders either way.
    pub const MASS: Limits = Limits::new(1e-3, 100.0, "kg");
    /// `device.k1`, `device.k2`: 1 N/m to 1e10 N/m, ten times a steel pitch link's axial
    /// stiffness (about 1e9 N/m).
    pub const STIFFNESS: Limits = Limits::new(1.0, 1e10, "N/m");
    /// `device.support_stiffness`: as [`DeviceParameters::STIFFNESS`], from 0 (no support: the
    /// seed's floating swashplate).
    pub const SUPPORT_STIFFNESS: Limits = Limits::new(0.0, Self::STIFFNESS.max, "N/m");
    /// `device.c1`, `device.c2` and `device.support_damping`: up to 1e5 N s/m.
    pub const DAMPING: Limits = Limits::new(0.0, 1e5, "N.s/m");
    /// `device.friction_capacity`: from 0 (no clamping) to +inf (a rigid clamp).
    pub const FRICTION_CAPACITY: Limits = Limits::new(0.0, f64::INFINITY, "N");
    /// `device.min_dwell`: 1 us (faster than any piezo clamp switches) to 1 s.
    pub const MIN_DWELL: Limits = Limits::new(1e-6, 1.0, "s");
    /// The fastest mode the integrator takes, `sqrt(k/m) + c/m` of either mass (1/s): 1e6 1/s, a
    /// mode at 160 kHz. Its Taylor series in time stays within the range of floating point.
    pub const MAX_RATE: f64 = 1e6;

    /// Checks every parameter against its range ([`Limits`]) and the masses, springs and
    /// dampers together against [`DeviceParameters::MAX_RATE`].
    pub fn validate(&self) -> Result<(), ParameterError> {
        Self::MASS.check("device.actuating_mass", self.actuating_mass)?;
        Self::MASS.check("device.controlled_mass", self.controlled_mass)?;
        Self::STIFFNESS.check("device.k1", self.k1)?;
        Self::STIFFNESS.check("device.k2", self.k2)?;
        Self::DAMPING.check("device.c1", self.c1)?;
        Self::DAMPING.check("device.c2", self.c2)?;
        Self::FRICTION_CAPACITY.check("device.friction_capacity", self.friction_capacity)?;
        Self::SUPPORT_STIFFNESS.check("device.support_stiffness", self.support_stiffness)?;
        Self::DAMPING.check("device.support_damping", self.support_damping)?;
        Self::MIN_DWELL.check("device.min_dwell", self.min_dwell)?;
        self.check_rates()
    }

    /// The rate `sqrt(k/m) + c/m` of each mass on its springs and dampers, within
    /// [`DeviceParameters::MAX_RATE`]; the error names the mass's spring.
    fn check_rates(&self) -> Result<(), ParameterError> {
        let (kc, cc) = self.controlled_stiffness();
        let rate = |k: f64, c: f64, m: f64| (k / m).sqrt() + c / m;
        let mut masses = vec![(
            "device.k2",
            "sqrt(k2 / m_a) + c2 / m_a",
            rate(self.k2, self.c2, self.actuating_mass),
        )];
        if !self.external() {
            masses.push((
                "device.k1",
                "sqrt((k1 + k_s) / m_c) + (c1 + c_s) / m_c",
                rate(kc, cc, self.controlled_mass),
            ));
        }
        for (variable, formula, value) in masses {
            if value > Self::MAX_RATE {
                return Err(ParameterError {
                    variable,
                    message: format!(
                        "with its mass and damper gives a mode faster than the integrator takes: {formula} = {value:.3e} 1/s, at most {} 1/s",
                        number(Self::MAX_RATE)
                    ),
                });
            }
        }
        Ok(())
    }

    pub(super) fn total_mass(&self) -> f64 {
        self.actuating_mass + self.controlled_mass
    }

    pub(super) fn external(&self) -> bool {
        self.swashplate == Swashplate::External
    }

    /// Each mass's share of the pair's momentum, `(m_a, m_c) / (m_a + m_c)`: the common velocity
    /// of a stuck pair is `s_a x_a' + s_c x_c'`. An external swashplate's motion is imposed: `(0, 1)`.
    pub(super) fn stick_shares(&self) -> (f64, f64) {
        if self.external() {
            (0.0, 1.0)
        } else {
            let m = self.actuating_mass + self.controlled_mass;
            (self.actuating_mass / m, self.controlled_mass / m)
        }
    }

    /// The pair's reduced mass `m_a m_c / (m_a + m_c)` (`m_a` against an external swashplate).
    pub(super) fn pair_mass(&self) -> f64 {
        self.actuating_mass * self.stick_shares().1
    }

    /// Everything that holds the controlled mass to the pitch horn and the frame: `k1 + k_s`,
    /// `c1 + c_s`.
    pub(super) fn controlled_stiffness(&self) -> (f64, f64) {
        (
            self.k1 + self.support_stiffness,
            self.c1 + self.support_damping,
        )
    }
}

#[cfg(test)]
#[path = "parameters_tests.rs"]
mod tests;
