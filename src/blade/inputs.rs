//! What drives the blade over a step: the one input channel (rotor speed, pitch controls,
//! external loads, an external swashplate's motion).

use super::aero::PitchControls;
use super::kinematics::RotorSpeed;
use super::stations::StationTable;
use serde::{Deserialize, Serialize};

/// External loads in blade-frame directions (fixed, not following the deformation).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct ExternalLoads {
    /// Tip force along blade z (flap, up), N (`tip.force_flap`).
    pub tip_flap: f64,
    /// Tip force along blade y (lag, toward the leading edge), N (`tip.force_lag`).
    pub tip_lag: f64,
    /// Distributed loads per unit length on the station grid ([`stations`](super::stations)),
    /// linearly interpolated between stations: flap (N/m, `station[k].load_flap`), lag (N/m),
    /// pitch moment about the elastic axis (N m/m).
    pub station_flap: StationTable,
    pub station_lag: StationTable,
    pub station_pitch: StationTable,
}

/// What drives the blade over a step, held over it.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct BladeInputs {
    pub rotor: RotorSpeed,
    /// The swashplate's pitch controls (`control.*`), checked where a step or an
    /// initialization takes them.
    #[serde(default)]
    pub controls: PitchControls,
    pub loads: ExternalLoads,
    /// An external swashplate's height and its rate (hub Z, m and m/s) at the step's start
    /// (the device with `Swashplate::External`; unused otherwise).
    #[serde(default)]
    pub swashplate: [f64; 2],
}

impl BladeInputs {
    /// The control pitch (angle, rate, acceleration: rad, rad/s, rad/s^2) at azimuth `psi`
    /// (rad), rotor speed `omega` (rad/s) and acceleration `omega_dot` (rad/s^2): the root
    /// pitch of a blade without a pitch link (theory/kinematics.md §4). Adding +0.0 turns a
    /// negative zero positive, as the sum with the former root-pitch input (always zero) did,
    /// so that states and outputs keep their bits.
    pub fn control_pitch(&self, psi: f64, omega: f64, omega_dot: f64) -> [f64; 3] {
        self.controls
            .pitch_at(psi, omega, omega_dot)
            .map(|angle| 0.0 + angle)
    }
}
