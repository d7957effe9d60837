//! RotorBlade's FMU state: the blade's inputs and state as one ordered list of fields
//! ([`SavedState::walk`]) that saving and loading both walk (see
//! [`crate::fmi::serialization::StateCodec`]), so the two directions cannot disagree. The layout
//! is pinned byte for byte by `state_format_tests.rs`.

use crate::blade::{
    BladeInputs, BladeState, ExternalLoads, PitchControls, RotorSpeed, STATION_COUNT, SpinUp,
};
use crate::fmi::serialization::{StateCodec, StateReader, StateWriter};

/// [`SavedState::rotor_speed_mode`] of the start-up schedule.
const SCHEDULE: u32 = 0;
/// [`SavedState::rotor_speed_mode`] of the rotor speed inputs.
const INPUT: u32 = 1;

/// The fields of the FMU state, in their serialized order.
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct SavedState {
    /// How the rotor speed is given: [`SCHEDULE`] or [`INPUT`].
    rotor_speed_mode: u32,
    /// The schedule's acceleration (rad/s²) and duration (s), or the input Ω (rad/s) and Ω̇
    /// (rad/s²).
    rotor_speed: [f64; 2],
    /// The former root-pitch input, rad, always zero: kept so that saved states keep their layout.
    former_root_pitch: [f64; 3],
    /// Tip forces along flap and lag, N.
    tip_flap: f64,
    tip_lag: f64,
    /// Distributed loads at the stations: flap and lag (N/m), pitch moment (N m/m).
    station_flap: [f64; STATION_COUNT],
    station_lag: [f64; STATION_COUNT],
    station_pitch: [f64; STATION_COUNT],
    /// An external swashplate's height (m) and rate (m/s).
    swashplate: [f64; 2],
    /// Collective, cyclic cos and cyclic sin, rad.
    controls: [f64; 3],
    /// How many values the blade's state has.
    blade_state_len: u32,
    /// The blade's state, flat ([`BladeState::to_vec`]).
    blade_state: Vec<f64>,
    /// The solver's counters: accepted and rejected internal steps, Newton iterations.
    pub(super) solver_counters: [f64; 3],
}

impl SavedState {
    /// The one declaration of the layout: every field, in order, for either direction.
    fn walk<C: StateCodec>(&mut self, c: &mut C) -> Result<(), C::Error> {
        c.u32_field(&mut self.rotor_speed_mode)?;
        c.f64_field(&mut self.rotor_speed[0])?;
        c.f64_field(&mut self.rotor_speed[1])?;
        c.f64_array(&mut self.former_root_pitch)?;
        c.f64_field(&mut self.tip_flap)?;
        c.f64_field(&mut self.tip_lag)?;
        c.f64_array(&mut self.station_flap)?;
        c.f64_array(&mut self.station_lag)?;
        c.f64_array(&mut self.station_pitch)?;
        c.f64_array(&mut self.swashplate)?;
        c.f64_array(&mut self.controls)?;
        c.u32_field(&mut self.blade_state_len)?;
        c.f64_vec(&mut self.blade_state, self.blade_state_len as usize)?;
        c.f64_array(&mut self.solver_counters)
    }

    /// The fields of the blade's inputs and state.
    pub(super) fn of(inputs: &BladeInputs, state: &BladeState, solver_counters: [f64; 3]) -> Self {
        let (rotor_speed_mode, rotor_speed) = match inputs.rotor {
            RotorSpeed::Schedule(s) => (SCHEDULE, [s.acceleration, s.duration]),
            RotorSpeed::Input { omega, omega_dot } => (INPUT, [omega, omega_dot]),
        };
        let l = &inputs.loads;
        let c = inputs.controls;
        let blade_state = state.to_vec();
        SavedState {
            rotor_speed_mode,
            rotor_speed,
            former_root_pitch: [0.0; 3],
            tip_flap: l.tip_flap,
            tip_lag: l.tip_lag,
            station_flap: l.station_flap,
            station_lag: l.station_lag,
            station_pitch: l.station_pitch,
            swashplate: inputs.swashplate,
            controls: [c.collective, c.cyclic_cos, c.cyclic_sin],
            blade_state_len: blade_state.len() as u32,
            blade_state,
            solver_counters,
        }
    }

    pub(super) fn save(mut self, w: &mut StateWriter) {
        let Ok(()) = self.walk(w);
    }

    /// The fields read back; a damaged or short payload is refused.
    pub(super) fn load(r: &mut StateReader) -> Result<Self, String> {
        let mut s = SavedState::default();
        s.walk(r)?;
        Ok(s)
    }

    /// The blade's inputs.
    pub(super) fn inputs(&self) -> Result<BladeInputs, String> {
        let [a, b] = self.rotor_speed;
        let rotor = match self.rotor_speed_mode {
            SCHEDULE => RotorSpeed::Schedule(SpinUp {
                acceleration: a,
                duration: b,
            }),
            INPUT => RotorSpeed::Input {
                omega: a,
                omega_dot: b,
            },
            t => return Err(format!("serialized FMU state holds rotor speed mode {t}")),
        };
        let [collective, cyclic_cos, cyclic_sin] = self.controls;
        Ok(BladeInputs {
            rotor,
            controls: PitchControls {
                collective,
                cyclic_cos,
                cyclic_sin,
            },
            loads: ExternalLoads {
                tip_flap: self.tip_flap,
                tip_lag: self.tip_lag,
                station_flap: self.station_flap,
                station_lag: self.station_lag,
                station_pitch: self.station_pitch,
            },
            swashplate: self.swashplate,
        })
    }

    /// The blade's state, for a blade of `dof_count` degrees of freedom.
    pub(super) fn blade_state(&self, dof_count: usize) -> Result<BladeState, String> {
        BladeState::from_slice(&self.blade_state, dof_count).map_err(|e| e.to_string())
    }
}
