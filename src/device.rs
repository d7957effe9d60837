//! The impedance control device that replaces the pitch link (seed Eqs. 14-15, MODEL.md section 5).
//!
//! Pure physics: no FMI here. The blade (or an FMU input) drives the pitch-horn point `w(t)` through a
//! [`BaseMotion`]; the device returns the force it puts back on the pitch horn.
//!
//! # Model
//! Flap direction, seed Eq. 14 with viscous dampers beside the springs:
//! ```text
//! m_a x_a'' + c2 (x_a' - w') + k2 (x_a - w) = -F_f                      actuating mass
//! m_c x_c'' + c1 (x_c' - w') + k1 (x_c - w) + c_s x_c' + k_s x_c = +F_f  controlled mass
//! ```
//! The controlled mass is the swashplate; its optional support spring and damper `k_s`, `c_s` to
//! the frame (the servo's stiffness; zero in the seed's Eq. 14, where it floats) hold its rest
//! position `x_c = 0`, so that a blade on the device keeps its collective pitch.
//! With an external swashplate ([`Swashplate::External`]) the controlled mass, its support and
//! its dynamics belong to another model: its motion is imposed, moving at constant velocity
//! between [`Device::set_swashplate`] updates (the held inputs of a co-simulation step), and the
//! device's force on it, `-k1 (x_c - w) - c1 (x_c' - w') + F_f`, is what goes out. Everything
//! below holds with `m_c -> infinity` (stuck, the pair moves at `x_c'`; the stick force is `-P_a`).
//! `F_f` is the friction force the actuating mass puts on the controlled mass (and `-F_f` the reaction).
//! Friction opposes relative motion: while slipping `F_f = F_max sign(x_a' - x_c')`, so the friction power
//! `-F_f (x_a' - x_c') = -F_max |x_a' - x_c'|` is never positive.
//!
//! Contact states: *open* (`F_f = 0`), *slipping* (`F_f = +-F_max`), *sticking* (`x_a' = x_c'`, the two
//! masses move as one with their relative displacement frozen, `F_f` = the stick force
//! `(m_a P_c - m_c P_a) / (m_a + m_c)` with `P_c = k1 (x_c - w) + c1 (x_c' - w') + k_s x_c + c_s x_c'`,
//! `P_a = k2 (x_a - w) + c2 (x_a' - w')`, which keeps the accelerations equal). A stick lasts while
//! `|F_f| <= F_max`; at `|F_f| = F_max` slip starts in the direction `sign(F_f)`; a slip that brings the
//! relative velocity to zero sticks if the stick force is within capacity there, else it reverses.
//! With `F_max = +inf` an engagement at non-zero relative velocity is a plastic impact (momentum kept,
//! relative kinetic energy booked as friction dissipation).
//!
//! Modes ([`DeviceMode`]): unlocked (always open), locked (always engaged: sticks, and with a finite
//! `F_max` slips when the stick force exceeds it) and switched: the state-switch law of seed Eq. 15,
//! `C = x_c' (x_a' - x_c')`: engage when `C < 0` (friction then opposes the swashplate's velocity),
//! disengage when `C > 0` (friction would drive it). While sticking `C = 0` exactly, so a stuck
//! contact stays engaged until the stick force reaches `F_max` and slip starts; at that instant the law is
//! applied to the direction the slip takes.
//!
//! Anti-chattering: the contact cannot switch (engage or disengage) again less than `min_dwell` after its
//! last switch (a piezo clamp's switching time). When the law asks for a switch during the dwell, the
//! switch happens at the end of the dwell if `C` still asks for it. Without it the law has a sliding mode
//! on `x_c' = 0` (engaging reverses `x_c'`, disengaging reverses it back) with infinitely fast switching;
//! with it that sliding mode becomes a chatter of period about `2 min_dwell` that holds the swashplate
//! nearly still. Stick/slip transitions are not subject to the dwell (they are friction, not control).
//!
//! # Integration
//! Between events each contact state is a linear time-invariant system driven by the base, so each
//! segment is integrated exactly: the state is augmented with the Taylor coefficients of the base
//! displacement (`w, w', w'', w'''`) and the friction force, and propagated by the flow of the
//! augmented system, `z(t) = e^(A t) z0` (unconditionally stable, no numerical damping, no period
//! error at any step). Full internal steps use cached matrix exponentials; segments cut by events use
//! the Taylor series of the flow, in chunks of at most 4 rad of the fastest mode. The only
//! approximation is the base motion inside an internal step: the cubic Hermite interpolant of `w` and
//! `w'` at the step ends, exact for a first-order hold (FMU inputs); for a harmonic its error is at
//! most `(omega h)^4 / 384` of the amplitude and `(omega h)^4 / 720` at the excitation harmonic
//! (3.3e-3 at 6/rev of the seed rotor, 197 Hz, with the default 1 ms step; 3e-7 at 0.1 ms). A
//! second-order implicit scheme (trapezoidal, Newmark average acceleration) would have a period error
//! of about 10% at 197 Hz and 1 ms, which moves the lightly damped resonances the device is about;
//! hence exact integration. Internal steps lie on a grid anchored at the start time and are cut by the
//! ends of each [`Device::step`] call, so splitting an interval into calls changes only the
//! interpolation in the steps that a call boundary cuts.
//!
//! The energy terms are integrated exactly as well: the viscous dissipation and the pitch horn's work
//! are quadratic in the augmented state, integrated by Van Loan's block exponential (cached steps) or
//! term by term on the Taylor series (cut segments); the friction dissipation is `F_max` times the
//! slip distance. So work = stored energy change + dissipation holds to rounding.
//!
//! # Events
//! Each contact state watches a few event functions, all affine in the augmented state: `x_c'` and
//! `x_a' - x_c'` (the factors of `C`) while open, the relative velocity (and `x_c'` if switched) while
//! slipping, `F_max -+ F_f` while sticking; plus the end of a dwell, a known time. They are sampled at
//! probe points at least every radian of the fastest mode; a change of side between two probes, or a
//! dip of the function's cubic Hermite interpolant between them (values and exact derivatives) that
//! the exact flow confirms, brackets an event. The Illinois method on the exact flow locates it to
//! 1e-12 of the step, the segment is cut at the bracket's far side (so the function is already on its
//! new side), the contact law is applied with the crossing function taken on the side its derivative
//! points to (a graze switches nothing), and integration goes on with the same base interpolant.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};
use std::fmt;

// ---------------------------------------------------------------------------------------------------
// Base motion
// ---------------------------------------------------------------------------------------------------

/// The motion of the pitch-horn point `w_bl` that drives the device (the base).
pub trait BaseMotion {
    /// Pitch-horn point displacement (m) and velocity (m/s) at time `t` (s).
    fn at(&self, t: f64) -> (f64, f64);
}

/// Any function of time returning `(w, w')` is a base motion.
impl<F: Fn(f64) -> (f64, f64)> BaseMotion for F {
    fn at(&self, t: f64) -> (f64, f64) {
        self(t)
    }
}

/// Harmonic base motion `w = amplitude sin(2 pi frequency t)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Harmonic {
    /// Amplitude (m).
    pub amplitude: f64,
    /// Frequency (Hz).
    pub frequency: f64,
}

impl Harmonic {
    /// Angular frequency (rad/s).
    pub fn omega(&self) -> f64 {
        std::f64::consts::TAU * self.frequency
    }
}

impl BaseMotion for Harmonic {
    fn at(&self, t: f64) -> (f64, f64) {
        let omega = self.omega();
        let (s, c) = (omega * t).sin_cos();
        (self.amplitude * s, self.amplitude * omega * c)
    }
}

/// Base motion held to first order over a communication step: `w = d + v (t - t0)`, `w' = v`
/// (how an FMU input pair `base.displacement`, `base.velocity` is held).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FirstOrderHold {
    /// Time the hold starts from (s).
    pub t0: f64,
    /// Displacement at `t0` (m).
    pub displacement: f64,
    /// Velocity, held constant (m/s).
    pub velocity: f64,
}

impl BaseMotion for FirstOrderHold {
    fn at(&self, t: f64) -> (f64, f64) {
        (
            self.displacement + self.velocity * (t - self.t0),
            self.velocity,
        )
    }
}

// ---------------------------------------------------------------------------------------------------
// Parameters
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
    /// In another model: its position and velocity are imposed ([`Device::set_swashplate`]),
    /// `device.controlled_mass` and the support are not used, and the device's force on it
    /// ([`DeviceState::force_on_swashplate`]) is what that model receives.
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

/// A parameter outside its allowed range.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParameterError {
    /// The FMU variable name, e.g. `device.k1`.
    pub variable: &'static str,
    /// What is allowed and what was given.
    pub message: String,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.variable, self.message)
    }
}

impl std::error::Error for ParameterError {}

impl DeviceParameters {
    /// Checks every parameter against its allowed range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        fn positive(variable: &'static str, unit: &str, value: f64) -> Result<(), ParameterError> {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(ParameterError {
                    variable,
                    message: format!("must be finite and > 0 {unit}, got {value}"),
                })
            }
        }
        fn non_negative(
            variable: &'static str,
            unit: &str,
            value: f64,
        ) -> Result<(), ParameterError> {
            if value.is_finite() && value >= 0.0 {
                Ok(())
            } else {
                Err(ParameterError {
                    variable,
                    message: format!("must be finite and >= 0 {unit}, got {value}"),
                })
            }
        }
        positive("device.actuating_mass", "kg", self.actuating_mass)?;
        positive("device.controlled_mass", "kg", self.controlled_mass)?;
        positive("device.k1", "N/m", self.k1)?;
        positive("device.k2", "N/m", self.k2)?;
        non_negative("device.c1", "N s/m", self.c1)?;
        non_negative("device.c2", "N s/m", self.c2)?;
        if self.friction_capacity.is_nan() || self.friction_capacity < 0.0 {
            return Err(ParameterError {
                variable: "device.friction_capacity",
                message: format!(
                    "must be >= 0 N (+inf for a rigid clamp), got {}",
                    self.friction_capacity
                ),
            });
        }
        non_negative("device.support_stiffness", "N/m", self.support_stiffness)?;
        non_negative("device.support_damping", "N s/m", self.support_damping)?;
        positive("device.min_dwell", "s", self.min_dwell)
    }

    fn total_mass(&self) -> f64 {
        self.actuating_mass + self.controlled_mass
    }

    fn external(&self) -> bool {
        self.swashplate == Swashplate::External
    }

    /// Each mass's share of the pair's momentum, `(m_a, m_c) / (m_a + m_c)`: the common velocity
    /// of a stuck pair is `s_a x_a' + s_c x_c'`. An external swashplate's motion is imposed: `(0, 1)`.
    fn stick_shares(&self) -> (f64, f64) {
        if self.external() {
            (0.0, 1.0)
        } else {
            let m = self.actuating_mass + self.controlled_mass;
            (self.actuating_mass / m, self.controlled_mass / m)
        }
    }

    /// The pair's reduced mass `m_a m_c / (m_a + m_c)` (`m_a` against an external swashplate).
    fn pair_mass(&self) -> f64 {
        self.actuating_mass * self.stick_shares().1
    }

    /// Everything that holds the controlled mass to the pitch horn and the frame: `k1 + k_s`,
    /// `c1 + c_s`.
    fn controlled_stiffness(&self) -> (f64, f64) {
        (
            self.k1 + self.support_stiffness,
            self.c1 + self.support_damping,
        )
    }
}

// ---------------------------------------------------------------------------------------------------
// State, report, errors
// ---------------------------------------------------------------------------------------------------

/// Everything needed to resume the device exactly (all public, for field-by-field serialization).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DeviceState {
    /// Actuating mass position `x_a` (m).
    pub x_a: f64,
    /// Actuating mass velocity `x_a'` (m/s).
    pub v_a: f64,
    /// Controlled mass (swashplate) position `x_c` (m).
    pub x_c: f64,
    /// Controlled mass velocity `x_c'` (m/s).
    pub v_c: f64,
    /// Contact engaged (piezo clamp on).
    pub engaged: bool,
    /// Engaged and sticking (`v_a == v_c`); false while slipping or open.
    pub sticking: bool,
    /// Direction of slip, `sign(v_a - v_c)` as +1 or -1, while engaged and slipping; 0 otherwise.
    pub slip_direction: i8,
    /// Time since the contact last engaged or disengaged (s); starts at `min_dwell`.
    pub time_in_contact_state: f64,
    /// Friction force on the controlled mass `F_f` (N): 0 open, `slip_direction F_max` slipping,
    /// the stick force sticking (at the end of the last step).
    pub friction_force: f64,
    /// Energy dissipated by friction since the start (J).
    pub friction_dissipation: f64,
    /// Energy dissipated by the viscous dampers since the start (J).
    pub viscous_dissipation: f64,
    /// Work done on the device by the pitch horn since the start (J).
    pub base_work: f64,
    /// Work done on the device by an external swashplate since the start (J; 0 with the
    /// internal one).
    #[serde(default)]
    pub swashplate_work: f64,
    /// An external swashplate's acceleration, as its model reports or its importer estimates
    /// it (m/s^2; [`Device::set_swashplate`]): its imposed motion between updates has this
    /// constant acceleration, so a stuck pair's friction carries the actuating mass's inertia
    /// (`-m_a a_c`) into the stick limit and the force on the swashplate; the jumps at the
    /// updates are only what the extrapolation missed.
    #[serde(default)]
    pub swashplate_acceleration: f64,
    /// The external swashplate's velocity at the last update, as given (m/s): the switching
    /// law acts when the next one has the other sign.
    #[serde(default)]
    pub swashplate_velocity_input: f64,
}

impl DeviceState {
    /// How many values [`to_values`](Self::to_values) gives.
    pub const LEN: usize = 15;

    /// The state as numbers in a fixed order (the flags 0 or 1, the slip direction -1, 0 or
    /// 1), for FMU state serialization; [`from_values`](Self::from_values) reads them back.
    pub fn to_values(&self) -> [f64; Self::LEN] {
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        [
            self.x_a,
            self.v_a,
            self.x_c,
            self.v_c,
            flag(self.engaged),
            flag(self.sticking),
            f64::from(self.slip_direction),
            self.time_in_contact_state,
            self.friction_force,
            self.friction_dissipation,
            self.viscous_dissipation,
            self.base_work,
            self.swashplate_work,
            self.swashplate_acceleration,
            self.swashplate_velocity_input,
        ]
    }

    /// The state [`to_values`](Self::to_values) wrote; an error names the value that cannot be
    /// one (a flag that is not 0 or 1, a slip direction that is not -1, 0 or 1, too few values).
    pub fn from_values(v: &[f64]) -> Result<Self, String> {
        if v.len() < Self::LEN {
            return Err(format!(
                "device state: {} values, expected {}",
                v.len(),
                Self::LEN
            ));
        }
        let flag = |x: f64| match x {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(format!("device state: flag {x}, expected 0 or 1")),
        };
        let slip_direction = match v[6] {
            -1.0 => -1,
            0.0 => 0,
            1.0 => 1,
            x => {
                return Err(format!(
                    "device state: slip direction {x}, expected -1, 0 or 1"
                ));
            }
        };
        Ok(Self {
            x_a: v[0],
            v_a: v[1],
            x_c: v[2],
            v_c: v[3],
            engaged: flag(v[4])?,
            sticking: flag(v[5])?,
            slip_direction,
            time_in_contact_state: v[7],
            friction_force: v[8],
            friction_dissipation: v[9],
            viscous_dissipation: v[10],
            base_work: v[11],
            swashplate_work: v[12],
            swashplate_acceleration: v[13],
            swashplate_velocity_input: v[14],
        })
    }

    /// Kinetic energy of the two masses (J; the actuating mass's alone with an external
    /// swashplate).
    pub fn kinetic_energy(&self, p: &DeviceParameters) -> f64 {
        let controlled = if p.external() {
            0.0
        } else {
            p.controlled_mass * self.v_c * self.v_c
        };
        0.5 * (p.actuating_mass * self.v_a * self.v_a + controlled)
    }

    /// Energy stored in the springs for base displacement `w` (m), in J (the support spring's
    /// included, unless the swashplate is external).
    pub fn potential_energy(&self, p: &DeviceParameters, w: f64) -> f64 {
        let support = if p.external() {
            0.0
        } else {
            p.support_stiffness * self.x_c * self.x_c
        };
        0.5 * (p.k1 * (self.x_c - w).powi(2) + p.k2 * (self.x_a - w).powi(2) + support)
    }

    /// Force of the device on the swashplate (N, positive along `w`) for the base displacement
    /// `w` (m) and velocity `w_dot` (m/s): `-k1 (x_c - w) - c1 (x_c' - w') + F_f`, the link
    /// `k1`, `c1` and the friction of the actuating mass (with the last step's `F_f`).
    pub fn force_on_swashplate(&self, p: &DeviceParameters, w: f64, w_dot: f64) -> f64 {
        -p.k1 * (self.x_c - w) - p.c1 * (self.v_c - w_dot) + self.friction_force
    }

    /// Relative velocity `v_a - v_c` (m/s).
    pub fn relative_velocity(&self) -> f64 {
        self.v_a - self.v_c
    }

    /// Force on the pitch horn (N, positive along `w`) for the base displacement `w` (m) and
    /// velocity `w_dot` (m/s): `k1 (x_c - w) + k2 (x_a - w) + c1 (x_c' - w') + c2 (x_a' - w')`.
    pub fn force_on_blade(&self, p: &DeviceParameters, w: f64, w_dot: f64) -> f64 {
        p.k1 * (self.x_c - w)
            + p.k2 * (self.x_a - w)
            + p.c1 * (self.v_c - w_dot)
            + p.c2 * (self.v_a - w_dot)
    }
}

/// What happened during one [`Device::step`] call.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StepReport {
    /// Internal steps taken (cells of the solver grid, not counting cuts at events).
    pub substeps: usize,
    /// Changes of contact state inside the call (the sum of the four counts below).
    pub events: usize,
    /// Open -> engaged.
    pub engagements: usize,
    /// Engaged -> open.
    pub disengagements: usize,
    /// Slipping -> sticking (an engagement that sticks at once counts as an engagement only).
    pub sticks: usize,
    /// Sticking -> slipping, or a slip that reverses its direction.
    pub slips: usize,
}

impl StepReport {
    fn absorb(&mut self, other: &StepReport) {
        self.substeps += other.substeps;
        self.events += other.events;
        self.engagements += other.engagements;
        self.disengagements += other.disengagements;
        self.sticks += other.sticks;
        self.slips += other.slips;
    }
}

/// A change of contact state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Transition {
    /// Open -> engaged (sticking or slipping).
    Engage,
    /// Engaged -> open.
    Disengage,
    /// Slipping -> sticking.
    Stick,
    /// Sticking -> slipping, or a slip reversing its direction.
    Slip,
}

/// A located contact event (see [`Device::log_events`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactEvent {
    /// Time of the event (s), located inside the internal step.
    pub time: f64,
    /// What changed.
    pub transition: Transition,
}

/// A step that could not be taken. The device keeps the state of the last completed internal step.
#[derive(Clone, Debug, PartialEq)]
pub enum DeviceError {
    /// Step size, solver step or start time not finite, or not positive where required.
    InvalidStep {
        /// Start time of the call (s).
        t0: f64,
        /// Length of the call (s).
        h: f64,
        /// Internal solver step (s).
        solver_step: f64,
    },
    /// The base motion returned a non-finite displacement or velocity.
    NonFiniteBase {
        /// Time of the offending evaluation (s).
        time: f64,
    },
    /// The state became non-finite (overflow from extreme inputs).
    NonFiniteState {
        /// Time of the internal step that failed (s).
        time: f64,
    },
    /// Too many contact events within one internal step.
    Chattering {
        /// Time reached (s).
        time: f64,
        /// Events counted in the internal step.
        events: usize,
    },
}

impl fmt::Display for DeviceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DeviceError::InvalidStep { t0, h, solver_step } => write!(
                f,
                "invalid device step: t0 = {t0} s, h = {h} s (finite, >= 0), solver step = {solver_step} s (finite, > 0)"
            ),
            DeviceError::NonFiniteBase { time } => {
                write!(f, "pitch-horn motion is not finite at t = {time} s")
            }
            DeviceError::NonFiniteState { time } => {
                write!(
                    f,
                    "device state became non-finite in the step from t = {time} s"
                )
            }
            DeviceError::Chattering { time, events } => write!(
                f,
                "device contact chattering: {events} events in one internal step at t = {time} s (increase device.min_dwell)"
            ),
        }
    }
}

impl std::error::Error for DeviceError {}

// ---------------------------------------------------------------------------------------------------
// Augmented linear system
// ---------------------------------------------------------------------------------------------------

/// Augmented state: `[x_a, v_a, x_c, v_c, w, w', w'', w''', F_f, a_c]`, `a_c` an external
/// swashplate's (constant) acceleration.
const DIM: usize = 10;
type Augmented = SVector<f64, DIM>;
type SystemMatrix = SMatrix<f64, DIM, DIM>;
const XA: usize = 0;
const VA: usize = 1;
const XC: usize = 2;
const VC: usize = 3;
const W: usize = 4;
const WD: usize = 5;
const WDD: usize = 6;
const WDDD: usize = 7;
const FF: usize = 8;
const AC: usize = 9;

/// Open and slipping share the free dynamics (friction enters as the constant state `F_f`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dynamics {
    Free,
    Stuck,
}

/// Taylor series of a segment: most terms kept, and the largest `rate_bound * length` of one chunk
/// (truncation 4^40 / 40! = 1.5e-24, cancellation at most e^4 = 55 times rounding).
const TAYLOR_TERMS: usize = 41;
const TAYLOR_REACH: f64 = 4.0;

/// Event functions are sampled at least every `PROBE_REACH / rate_bound` (1 rad of the fastest mode),
/// where the cubic Hermite interpolant of a sinusoid is good to 1/384 of its amplitude.
const PROBE_REACH: f64 = 1.0;

/// Events are located to this fraction of the internal step.
const EVENT_TOLERANCE: f64 = 1e-12;

#[derive(Clone, Debug)]
struct LinearSystem {
    free: SystemMatrix,
    stuck: SystemMatrix,
    /// Bound on the spectral radius of both matrices (1/s).
    rate_bound: f64,
    free_energy: EnergyRates,
    stuck_energy: EnergyRates,
}

/// A product `weight (l . z)(m . z)` of two linear functionals of the augmented state.
type Product = (f64, Augmented, Augmented);

/// The energy rates, quadratic in the augmented state: as sums of products of linear functionals
/// (integrated term by term on a Taylor series) and as symmetric forms `z^T Q z` (for Gramians).
#[derive(Clone, Debug)]
struct EnergyRates {
    /// Viscous dissipation `c1 (v_c - w')^2 + c2 (v_a - w')^2 + c_s v_c^2` (W).
    viscous: [Product; 3],
    /// Power of the pitch horn into the device, `-F_blade w'` (W).
    base: [Product; 1],
    /// Power of an external swashplate into the device, minus its force on the swashplate
    /// times `x_c'` (W); `None` with the internal one. It depends on the dynamics: stuck, the
    /// actuating mass moves with the swashplate, which holds the whole force on the pitch
    /// horn and accelerates the actuating mass.
    swashplate: Option<Product>,
    viscous_form: SystemMatrix,
    base_form: SystemMatrix,
    swashplate_form: SystemMatrix,
}

/// Viscous dissipation, the pitch horn's work and an external swashplate's work over a
/// stretch of time (J).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Energy {
    viscous: f64,
    base: f64,
    swashplate: f64,
}

impl std::ops::Add for Energy {
    type Output = Energy;
    fn add(self, o: Energy) -> Energy {
        Energy {
            viscous: self.viscous + o.viscous,
            base: self.base + o.base,
            swashplate: self.swashplate + o.swashplate,
        }
    }
}

impl EnergyRates {
    fn new(p: &DeviceParameters, dynamics: Dynamics) -> Self {
        let functional = |terms: &[(usize, f64)]| {
            let mut c = Augmented::zeros();
            for &(i, value) in terms {
                c[i] += value;
            }
            c
        };
        let controlled_damper = functional(&[(VC, 1.0), (WD, -1.0)]);
        let actuator_damper = functional(&[(VA, 1.0), (WD, -1.0)]);
        let blade_force = functional(&[
            (XC, p.k1),
            (XA, p.k2),
            (W, -p.k1 - p.k2),
            (VC, p.c1),
            (VA, p.c2),
            (WD, -p.c1 - p.c2),
        ]);
        let base_velocity = functional(&[(WD, 1.0)]);
        let support_damper = functional(&[(VC, 1.0)]);
        let support_damping = if p.external() { 0.0 } else { p.support_damping };
        let viscous = [
            (p.c1, controlled_damper, controlled_damper),
            (p.c2, actuator_damper, actuator_damper),
            (support_damping, support_damper, support_damper),
        ];
        let base = [(-1.0, blade_force, base_velocity)];
        // The swashplate's force on the device: open or slipping, `k1 (x_c - w) + c1 (x_c' -
        // w') - F_f`; stuck, the whole force on the horn plus what accelerates the actuating mass.
        let swashplate = p.external().then(|| {
            let force = match dynamics {
                Dynamics::Free => {
                    functional(&[(XC, p.k1), (W, -p.k1), (VC, p.c1), (WD, -p.c1), (FF, -1.0)])
                }
                Dynamics::Stuck => {
                    let mut force = blade_force;
                    force[AC] += p.actuating_mass;
                    force
                }
            };
            (1.0, force, support_damper)
        });
        let form = |products: &[Product]| {
            products
                .iter()
                .fold(SystemMatrix::zeros(), |q, (weight, l, m)| {
                    q + (l * m.transpose() + m * l.transpose()) * (0.5 * weight)
                })
        };
        Self {
            viscous_form: form(&viscous),
            base_form: form(&base),
            swashplate_form: form(swashplate.as_slice()),
            viscous,
            base,
            swashplate,
        }
    }
}

/// `int_0^length e^(A^T s) Q e^(A s) ds` by Van Loan's block exponential (IEEE TAC 23, 1978):
/// `exp([[-A^T, Q], [0, A]] length) = [[., F12], [0, F22]]`, the integral is `F22^T F12`.
fn gramian(a: &SystemMatrix, q: &SystemMatrix, length: f64) -> SystemMatrix {
    let mut block = SMatrix::<f64, { 2 * DIM }, { 2 * DIM }>::zeros();
    block
        .fixed_view_mut::<DIM, DIM>(0, 0)
        .copy_from(&(-a.transpose()));
    block.fixed_view_mut::<DIM, DIM>(0, DIM).copy_from(q);
    block.fixed_view_mut::<DIM, DIM>(DIM, DIM).copy_from(a);
    let e = (block * length).exp();
    e.fixed_view::<DIM, DIM>(DIM, DIM).transpose() * e.fixed_view::<DIM, DIM>(0, DIM)
}

impl LinearSystem {
    fn new(p: &DeviceParameters) -> Self {
        let (ma, mc) = (p.actuating_mass, p.controlled_mass);
        let m = ma + mc;
        let (kc, cc) = p.controlled_stiffness();
        let mut free = SystemMatrix::zeros();
        free[(XA, VA)] = 1.0;
        free[(VA, XA)] = -p.k2 / ma;
        free[(VA, VA)] = -p.c2 / ma;
        free[(VA, W)] = p.k2 / ma;
        free[(VA, WD)] = p.c2 / ma;
        free[(VA, FF)] = -1.0 / ma;
        free[(XC, VC)] = 1.0;
        if p.external() {
            free[(VC, AC)] = 1.0;
        } else {
            free[(VC, XC)] = -kc / mc;
            free[(VC, VC)] = -cc / mc;
            free[(VC, W)] = p.k1 / mc;
            free[(VC, WD)] = p.c1 / mc;
            free[(VC, FF)] = 1.0 / mc;
        }
        // The base interpolant is a cubic: its Taylor coefficients shift down.
        free[(W, WD)] = 1.0;
        free[(WD, WDD)] = 1.0;
        free[(WDD, WDDD)] = 1.0;

        let mut stuck = free;
        for row in [VA, VC] {
            for col in 0..DIM {
                stuck[(row, col)] = 0.0;
            }
            // The stuck pair moves with an external swashplate.
            if p.external() {
                stuck[(row, AC)] = 1.0;
            } else {
                stuck[(row, XA)] = -p.k2 / m;
                stuck[(row, XC)] = -kc / m;
                stuck[(row, VA)] = -p.c2 / m;
                stuck[(row, VC)] = -cc / m;
                stuck[(row, W)] = (p.k1 + p.k2) / m;
                stuck[(row, WD)] = (p.c1 + p.c2) / m;
            }
        }
        let rate = |k: f64, c: f64, m: f64| (k / m).sqrt() + c / m;
        let rate_bound = if p.external() {
            rate(p.k2, p.c2, ma)
        } else {
            rate(p.k2, p.c2, ma)
                .max(rate(kc, cc, mc))
                .max(rate(kc + p.k2, cc + p.c2, m))
        };
        Self {
            free,
            stuck,
            rate_bound,
            free_energy: EnergyRates::new(p, Dynamics::Free),
            stuck_energy: EnergyRates::new(p, Dynamics::Stuck),
        }
    }

    fn matrix(&self, dynamics: Dynamics) -> &SystemMatrix {
        match dynamics {
            Dynamics::Free => &self.free,
            Dynamics::Stuck => &self.stuck,
        }
    }

    fn energy(&self, dynamics: Dynamics) -> &EnergyRates {
        match dynamics {
            Dynamics::Free => &self.free_energy,
            Dynamics::Stuck => &self.stuck_energy,
        }
    }
}

/// The Taylor series of the exact flow over a chunk of a segment: `z(start + s) = sum_k s^k / k! y_k`,
/// `y_k = A^k z(start)`, with enough terms for the remainder `reach^n / n!` to drop below 1e-18.
struct Chunk {
    start: f64,
    terms: [Augmented; TAYLOR_TERMS],
    used: usize,
}

impl Chunk {
    fn new(a: &SystemMatrix, z0: Augmented, start: f64, reach: f64) -> Self {
        let mut used = 1;
        let mut bound = 1.0;
        while used < TAYLOR_TERMS && (bound > 1e-18 || (used as f64) < reach) {
            bound *= reach / used as f64;
            used += 1;
        }
        let mut terms = [Augmented::zeros(); TAYLOR_TERMS];
        terms[0] = z0;
        for k in 1..used {
            terms[k] = a * terms[k - 1];
        }
        Self { start, terms, used }
    }

    fn state(&self, s: f64) -> Augmented {
        let mut acc = self.terms[self.used - 1];
        for k in (0..self.used - 1).rev() {
            acc = self.terms[k] + acc * (s / (k + 1) as f64);
        }
        acc
    }

    fn value(&self, f: &Affine, s: f64) -> f64 {
        let mut acc = f.c.dot(&self.terms[self.used - 1]);
        for k in (0..self.used - 1).rev() {
            acc = f.c.dot(&self.terms[k]) + acc * (s / (k + 1) as f64);
        }
        acc + f.d
    }

    /// Viscous dissipation, pitch-horn and swashplate work over `[0, s]` of the chunk: each rate
    /// is a sum of products of the polynomials `sum_j (l . y_j) s^j / j!`, integrated term by term.
    fn energy(&self, rates: &EnergyRates, s: f64) -> Energy {
        let used = self.used;
        let mut powers = [0.0; 2 * TAYLOR_TERMS];
        let mut power = 1.0;
        for (n, slot) in powers.iter_mut().enumerate().skip(1).take(2 * used - 1) {
            power *= s;
            *slot = power / n as f64;
        }
        let integral = |products: &[Product]| {
            let mut total = 0.0;
            for (weight, l, m) in products {
                let (mut lp, mut mp) = ([0.0; TAYLOR_TERMS], [0.0; TAYLOR_TERMS]);
                let mut factorial = 1.0;
                for j in 0..used {
                    if j > 0 {
                        factorial *= j as f64;
                    }
                    lp[j] = l.dot(&self.terms[j]) / factorial;
                    mp[j] = m.dot(&self.terms[j]) / factorial;
                }
                let mut sum = 0.0;
                for j in 0..used {
                    for k in 0..used {
                        sum += lp[j] * mp[k] * powers[j + k + 1];
                    }
                }
                total += weight * sum;
            }
            total
        };
        Energy {
            viscous: integral(&rates.viscous),
            base: integral(&rates.base),
            swashplate: integral(rates.swashplate.as_slice()),
        }
    }
}

/// Exact flow of a segment from `z0` over `length`: Taylor series over chunks short against the
/// fastest mode (`rate_bound * chunk <= TAYLOR_REACH`), each started from the end of the one before.
struct Segment {
    first: Chunk,
    rest: Vec<Chunk>,
    chunk_length: f64,
}

impl Segment {
    fn new(a: &SystemMatrix, z0: Augmented, length: f64, rate_bound: f64) -> Self {
        let chunks = (rate_bound * length / TAYLOR_REACH).ceil().max(1.0) as usize;
        let chunk_length = length / chunks as f64;
        let reach = rate_bound * chunk_length;
        let first = Chunk::new(a, z0, 0.0, reach);
        let mut rest: Vec<Chunk> = Vec::with_capacity(chunks - 1);
        for i in 1..chunks {
            let previous = rest.last().unwrap_or(&first);
            let z = previous.state(chunk_length);
            rest.push(Chunk::new(a, z, i as f64 * chunk_length, reach));
        }
        Self {
            first,
            rest,
            chunk_length,
        }
    }

    fn chunk(&self, tau: f64) -> &Chunk {
        let index = (tau / self.chunk_length).floor();
        if index < 1.0 || self.rest.is_empty() {
            &self.first
        } else {
            &self.rest[(index as usize - 1).min(self.rest.len() - 1)]
        }
    }

    fn state(&self, tau: f64) -> Augmented {
        let chunk = self.chunk(tau);
        chunk.state(tau - chunk.start)
    }

    fn value(&self, f: &Affine, tau: f64) -> f64 {
        let chunk = self.chunk(tau);
        chunk.value(f, tau - chunk.start)
    }

    /// Viscous dissipation, work of the pitch horn and of an external swashplate (J) over
    /// `[0, tau]`, integrated exactly.
    fn energy(&self, rates: &EnergyRates, tau: f64) -> Energy {
        let mut total = Energy::default();
        for chunk in std::iter::once(&self.first).chain(&self.rest) {
            if chunk.start >= tau && chunk.start > 0.0 {
                break;
            }
            let end = (chunk.start + self.chunk_length).min(tau);
            total = total + chunk.energy(rates, end - chunk.start);
        }
        total
    }
}

/// Probe intervals for a segment of `reach = rate_bound * length`.
fn probe_count(reach: f64) -> usize {
    (reach / PROBE_REACH).ceil().max(1.0) as usize
}

/// Exact flow of one internal step length under one dynamics: `e^(A h)` and the energy Gramians.
#[derive(Clone, Debug)]
struct Flow {
    end: SystemMatrix,
    /// `e^(A h i / n)` at the interior probe points `i = 1 .. n - 1`.
    probes: Vec<SystemMatrix>,
    viscous: SystemMatrix,
    base: SystemMatrix,
    /// With an external swashplate.
    swashplate: Option<SystemMatrix>,
}

impl Flow {
    fn new(a: &SystemMatrix, rates: &EnergyRates, length: f64, rate_bound: f64) -> Self {
        let count = probe_count(rate_bound * length);
        Self {
            end: (a * length).exp(),
            probes: (1..count)
                .map(|i| (a * (length * i as f64 / count as f64)).exp())
                .collect(),
            viscous: gramian(a, &rates.viscous_form, length),
            base: gramian(a, &rates.base_form, length),
            swashplate: rates
                .swashplate
                .map(|_| gramian(a, &rates.swashplate_form, length)),
        }
    }

    /// The energy of the flow from `z`.
    fn energy(&self, z: &Augmented) -> Energy {
        Energy {
            viscous: z.dot(&(self.viscous * z)),
            base: z.dot(&(self.base * z)),
            swashplate: self.swashplate.map_or(0.0, |q| z.dot(&(q * z))),
        }
    }
}

/// Flows of one internal step length, for both dynamics.
#[derive(Clone, Debug)]
struct CellFlows {
    length: f64,
    free: Flow,
    stuck: Flow,
}

impl CellFlows {
    fn new(linear: &LinearSystem, length: f64) -> Self {
        Self {
            length,
            free: Flow::new(&linear.free, &linear.free_energy, length, linear.rate_bound),
            stuck: Flow::new(
                &linear.stuck,
                &linear.stuck_energy,
                length,
                linear.rate_bound,
            ),
        }
    }

    fn matches(&self, length: f64) -> bool {
        (self.length - length).abs() <= 1e-12 * self.length
    }

    fn get(&self, dynamics: Dynamics) -> &Flow {
        match dynamics {
            Dynamics::Free => &self.free,
            Dynamics::Stuck => &self.stuck,
        }
    }
}

/// `g(z) = c . z + d`.
#[derive(Clone, Copy, Debug)]
struct Affine {
    c: Augmented,
    d: f64,
}

impl Affine {
    fn eval(&self, z: &Augmented) -> f64 {
        self.c.dot(z) + self.d
    }

    fn unit(index: usize) -> Self {
        let mut c = Augmented::zeros();
        c[index] = 1.0;
        Self { c, d: 0.0 }
    }
}

fn relative_velocity_functional() -> Affine {
    let mut c = Augmented::zeros();
    c[VA] = 1.0;
    c[VC] = -1.0;
    Affine { c, d: 0.0 }
}

/// The stick force `(m_a P_c - m_c P_a) / (m_a + m_c)` as a functional of the augmented state
/// (`P_c` with the support spring's `k_s x_c + c_s x_c'`); `-P_a` against an external
/// swashplate, minus what carries the actuating mass along the swashplate's acceleration
/// (`-P_a - m_a a_c`, [`DeviceState::swashplate_acceleration`]).
fn stick_force_functional(p: &DeviceParameters) -> Affine {
    let (sa, sc) = p.stick_shares();
    let (kc, cc) = p.controlled_stiffness();
    let mut c = Augmented::zeros();
    c[XC] = sa * kc;
    c[VC] = sa * cc;
    c[XA] = -sc * p.k2;
    c[VA] = -sc * p.c2;
    c[W] = sc * p.k2 - sa * p.k1;
    c[WD] = sc * p.c2 - sa * p.c1;
    // What carries the actuating mass along the external swashplate's acceleration.
    if p.external() {
        c[AC] = -p.actuating_mass;
    }
    Affine { c, d: 0.0 }
}

/// Which way an event function is crossing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum EventKind {
    ControlledVelocityZero,
    RelativeVelocityZero,
    StickLimit,
    DwellExpired,
}

/// An event function watched in a contact state; `sigma` fixes the side it starts on when known.
#[derive(Clone, Copy, Debug)]
struct Watch {
    kind: EventKind,
    f: Affine,
    sigma: Option<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Contact {
    Open,
    Slipping(f64),
    Sticking,
}

impl Contact {
    fn of(s: &DeviceState) -> Self {
        if !s.engaged {
            Contact::Open
        } else if s.sticking {
            Contact::Sticking
        } else {
            let direction = match s.slip_direction {
                d if d > 0 => 1.0,
                d if d < 0 => -1.0,
                _ if s.v_a < s.v_c => -1.0,
                _ => 1.0,
            };
            Contact::Slipping(direction)
        }
    }

    fn dynamics(self) -> Dynamics {
        match self {
            Contact::Sticking => Dynamics::Stuck,
            _ => Dynamics::Free,
        }
    }
}

fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The side an event function starts on: its sign, or if it starts at zero the sign it moves to.
fn reference_sign(g0: f64, d0: f64, g_end: f64) -> f64 {
    if g0 != 0.0 {
        sign(g0)
    } else if d0 != 0.0 {
        sign(d0)
    } else {
        sign(g_end)
    }
}

/// First interior point where the cubic Hermite interpolant of an event function (values `g0`, `g1`,
/// derivatives `d0`, `d1` over `length`) has crossed to the side `sigma g < 0`, if any.
fn hermite_dip(g0: f64, d0: f64, g1: f64, d1: f64, length: f64, sigma: f64) -> Option<f64> {
    const SAMPLES: usize = 16;
    (1..SAMPLES)
        .map(|j| j as f64 / SAMPLES as f64)
        .find_map(|u| {
            let u2 = u * u;
            let u3 = u2 * u;
            let p = (2.0 * u3 - 3.0 * u2 + 1.0) * g0
                + (u3 - 2.0 * u2 + u) * length * d0
                + (3.0 * u2 - 2.0 * u3) * g1
                + (u3 - u2) * length * d1;
            (sigma * p < 0.0).then_some(u * length)
        })
}

/// Illinois method on `[a, b]` with `sigma g(a) >= 0 > sigma g(b)`; returns the far end `b` of the
/// final bracket (where the function is already on the new side).
fn locate(
    segment: &Segment,
    f: &Affine,
    sigma: f64,
    mut a: f64,
    mut b: f64,
    tolerance: f64,
) -> f64 {
    let g = |tau: f64| sigma * segment.value(f, tau);
    let (mut ga, mut gb) = (g(a).max(0.0), g(b));
    let mut last_side = 0;
    for _ in 0..200 {
        if b - a <= tolerance {
            break;
        }
        let mut t = (a * gb - b * ga) / (gb - ga);
        if !(t > a && t < b) {
            t = 0.5 * (a + b);
        }
        let gt = g(t);
        if gt < 0.0 {
            b = t;
            gb = gt;
            if last_side == -1 {
                ga *= 0.5;
            }
            last_side = -1;
        } else {
            a = t;
            ga = gt;
            if last_side == 1 {
                gb *= 0.5;
            }
            last_side = 1;
        }
    }
    b
}

/// Taylor coefficients `[w, w', w'', w''']` at the start of the cubic Hermite interpolant of
/// `(w0, v0)` and `(w1, v1)` over `length`.
fn hermite_taylor(w0: f64, v0: f64, w1: f64, v1: f64, length: f64) -> [f64; 4] {
    let d = w1 - w0 - v0 * length;
    let e = v1 - v0;
    let a3 = (6.0 * e * length - 12.0 * d) / length.powi(3);
    let a2 = (e - 0.5 * a3 * length * length) / length;
    [w0, v0, a2, a3]
}

// ---------------------------------------------------------------------------------------------------
// The device
// ---------------------------------------------------------------------------------------------------

/// The impedance control device: parameters, state and the exact piecewise-linear integrator.
#[derive(Clone, Debug)]
pub struct Device {
    params: DeviceParameters,
    state: DeviceState,
    linear: LinearSystem,
    /// Internal steps lie on `grid_origin + k solver_step`.
    grid_origin: f64,
    flows: FlowCache,
    /// Located events, when logging is on.
    event_log: Option<Vec<ContactEvent>>,
    probes: Vec<(f64, Augmented, Augmented)>,
}

/// Matrix exponentials of the full internal step.
///
/// Only the full step (exactly `solver_step`) is cached; a shorter cell (cut by a communication
/// point) always integrates through the Taylor series. So the arithmetic of a step depends on
/// the state and the step alone, never on what the cache saw before: a state restored into a
/// fresh instance continues bit for bit.
#[derive(Clone, Debug)]
struct FlowCache {
    full: Option<Box<CellFlows>>,
}

impl FlowCache {
    /// Flows for a full internal step of `length`; `None` for a partial one.
    fn get(&mut self, linear: &LinearSystem, length: f64, full: bool) -> Option<&CellFlows> {
        if !full {
            return None;
        }
        if !self.full.as_ref().is_some_and(|f| f.matches(length)) {
            self.full = Some(Box::new(CellFlows::new(linear, length)));
        }
        self.full.as_deref()
    }
}

/// Everything one internal step needs, borrowed apart from the device so the state can change.
struct Cell<'a> {
    p: &'a DeviceParameters,
    linear: &'a LinearSystem,
    flows: Option<&'a CellFlows>,
    state: &'a mut DeviceState,
    report: &'a mut StepReport,
    log: Option<&'a mut Vec<ContactEvent>>,
    /// Scratch for the probe points `(tau, z, A z)` of a segment.
    probes: &'a mut Vec<(f64, Augmented, Augmented)>,
    /// Time of the event being handled (s).
    now: f64,
}

impl Device {
    /// A device at rest relative to the base at `t0` (s): `x_a = x_c = w(t0)` and `v_a = v_c = w'(t0)`,
    /// so the springs and dampers are unloaded and the start puts no impulse on the blade. The contact
    /// starts open (unlocked, and switched since `C = 0` is not negative) or sticking (locked).
    pub fn new(
        params: DeviceParameters,
        t0: f64,
        base: &dyn BaseMotion,
    ) -> Result<Self, ParameterError> {
        params.validate()?;
        let (w, w_dot) = base.at(t0);
        if !(w.is_finite() && w_dot.is_finite() && t0.is_finite()) {
            return Err(ParameterError {
                variable: "base.displacement",
                message: format!(
                    "the pitch-horn motion at the start must be finite, got w = {w} m, w' = {w_dot} m/s at t = {t0} s"
                ),
            });
        }
        let locked = params.mode == DeviceMode::Locked;
        let state = DeviceState {
            x_a: w,
            v_a: w_dot,
            x_c: w,
            v_c: w_dot,
            engaged: locked,
            sticking: locked,
            slip_direction: 0,
            time_in_contact_state: params.min_dwell,
            friction_force: 0.0,
            friction_dissipation: 0.0,
            viscous_dissipation: 0.0,
            base_work: 0.0,
            swashplate_work: 0.0,
            swashplate_acceleration: 0.0,
            swashplate_velocity_input: w_dot,
        };
        Ok(Self {
            linear: LinearSystem::new(&params),
            params,
            state,
            grid_origin: t0,
            flows: FlowCache { full: None },
            event_log: None,
            probes: Vec::new(),
        })
    }

    /// Advances the device from `t0` over `h` (s) with internal steps of at most `solver_step` (s),
    /// driven by `base`, locating every contact event inside the steps.
    pub fn step(
        &mut self,
        t0: f64,
        h: f64,
        solver_step: f64,
        base: &dyn BaseMotion,
    ) -> Result<StepReport, DeviceError> {
        if !(t0.is_finite()
            && h.is_finite()
            && h >= 0.0
            && solver_step.is_finite()
            && solver_step > 0.0)
        {
            return Err(DeviceError::InvalidStep { t0, h, solver_step });
        }
        let mut report = StepReport::default();
        let t_end = t0 + h;
        let snap = 1e-9 * solver_step;
        let mut t = t0;
        let (mut w0, mut v0) = base.at(t);
        while t_end - t > snap {
            // The cell of the anchored grid that starts at or contains `t`.
            let k = ((t - self.grid_origin) / solver_step + 1e-9).floor();
            let mut cell_end = self.grid_origin + (k + 1.0) * solver_step;
            if (t_end - cell_end).abs() <= snap || cell_end > t_end {
                cell_end = t_end;
            }
            let length = cell_end - t;
            let (w1, v1) = base.at(cell_end);
            if !(w0.is_finite() && v0.is_finite()) {
                return Err(DeviceError::NonFiniteBase { time: t });
            }
            if !(w1.is_finite() && v1.is_finite()) {
                return Err(DeviceError::NonFiniteBase { time: cell_end });
            }
            let full = (length - solver_step).abs() <= snap;
            let length = if full { solver_step } else { length };
            let flows = self.flows.get(&self.linear, length, full);
            let taylor = hermite_taylor(w0, v0, w1, v1, length);
            let mut cell_report = StepReport::default();
            let mut state = self.state;
            Cell {
                p: &self.params,
                linear: &self.linear,
                flows,
                state: &mut state,
                report: &mut cell_report,
                log: self.event_log.as_mut(),
                probes: &mut self.probes,
                now: t,
            }
            .advance(t, length, taylor)?;
            self.state = state;
            report.absorb(&cell_report);
            report.substeps += 1;
            t = cell_end;
            (w0, v0) = (w1, v1);
        }
        Ok(report)
    }

    /// Turns the event log on (kept until [`Device::take_events`]) or off (and drops it).
    pub fn log_events(&mut self, enabled: bool) {
        self.event_log = if enabled {
            Some(self.event_log.take().unwrap_or_default())
        } else {
            None
        };
    }

    /// The events located since logging was turned on or last taken.
    pub fn take_events(&mut self) -> Vec<ContactEvent> {
        self.event_log
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    }

    /// The current state.
    pub fn state(&self) -> &DeviceState {
        &self.state
    }

    /// Replaces the state (e.g. restoring a saved FMU state). The caller keeps it consistent:
    /// `sticking` implies `engaged` and `v_a == v_c`. The grid of internal steps stays anchored at the
    /// `t0` given to [`Device::new`], so a device rebuilt with the same `t0` resumes exactly.
    pub fn set_state(&mut self, s: DeviceState) {
        self.state = s;
    }

    /// Imposes an external swashplate's position `x_c` (m), velocity `v_c` (m/s) and
    /// acceleration `a_c` (m/s^2; see [`DeviceState::swashplate_acceleration`]), from which it
    /// then moves at constant acceleration until the next call: the held inputs of a
    /// co-simulation step.
    /// The contact law is applied to the jump as at an event at time `t` (s), with the base at
    /// `base = (w, w')`: a stuck pair stays stuck (a plastic impact carries the actuating mass
    /// to the new velocity; the swashplate does the impulse's work and the relative kinetic
    /// energy is booked as friction dissipation; a stick force now beyond the capacity starts
    /// a slip at the next step's start); a slip whose relative velocity the jump brought to
    /// zero or past it sticks or slips as at that event; in switched mode, when `v_c` has the
    /// other sign than at the last update, the law `C = x_c' (x_a' - x_c')` is applied with it
    /// (engage if `C < 0`, release if the slip would drive the swashplate, once the dwell is
    /// over). The law watches the swashplate's velocity only here, where it is known: a zero
    /// crossing of its extrapolation between updates, or a velocity at rounding level about
    /// zero, switches nothing (the relative velocity is still watched between updates).
    /// Returns the changes of contact state.
    pub fn set_swashplate(
        &mut self,
        t: f64,
        [x_c, v_c, a_c]: [f64; 3],
        base: (f64, f64),
    ) -> Result<StepReport, DeviceError> {
        if !(x_c.is_finite() && v_c.is_finite() && a_c.is_finite()) {
            return Err(DeviceError::NonFiniteBase { time: t });
        }
        assert!(
            self.params.external(),
            "set_swashplate needs device.swashplate = external"
        );
        let mut report = StepReport::default();
        let mut state = self.state;
        // Moving the end of k1 stores (or releases) its energy: the swashplate's work.
        let (w, _) = base;
        state.swashplate_work +=
            0.5 * self.params.k1 * ((x_c - w).powi(2) - (state.x_c - w).powi(2));
        let crossed = v_c * state.swashplate_velocity_input < 0.0;
        state.x_c = x_c;
        state.v_c = v_c;
        state.swashplate_acceleration = a_c;
        state.swashplate_velocity_input = v_c;
        let mut z = Augmented::zeros();
        state.pack_into(&mut z);
        (z[W], z[WD]) = base;
        let mut cell = Cell {
            p: &self.params,
            linear: &self.linear,
            flows: None,
            state: &mut state,
            report: &mut report,
            log: self.event_log.as_mut(),
            probes: &mut self.probes,
            now: t,
        };
        cell.on_swashplate_jump(&mut z, crossed);
        self.state = state;
        Ok(report)
    }

    /// The parameters.
    pub fn parameters(&self) -> &DeviceParameters {
        &self.params
    }

    /// The state-switch indicator `C = x_c' (x_a' - x_c')` of seed Eq. 15 (m^2/s^2).
    pub fn switch_indicator(&self) -> f64 {
        self.state.v_c * (self.state.v_a - self.state.v_c)
    }

    /// Force of the device on the pitch horn (N, positive along `w`) for the base displacement `w` (m)
    /// and velocity `w_dot` (m/s): `k1 (x_c - w) + k2 (x_a - w) + c1 (x_c' - w') + c2 (x_a' - w')`.
    pub fn force_on_blade(&self, w: f64, w_dot: f64) -> f64 {
        self.state.force_on_blade(&self.params, w, w_dot)
    }

    /// The friction force that would keep the two masses stuck, for base `w` (m), `w_dot` (m/s), in N.
    pub fn stick_force(&self, w: f64, w_dot: f64) -> f64 {
        let mut z = Augmented::zeros();
        self.state.pack_into(&mut z);
        z[W] = w;
        z[WD] = w_dot;
        stick_force_functional(&self.params).eval(&z)
    }

    /// Energy dissipated since the start, friction plus viscous (J).
    pub fn dissipated_energy(&self) -> f64 {
        self.state.friction_dissipation + self.state.viscous_dissipation
    }

    /// Mechanical energy stored in the device for base displacement `w` (m), in J.
    pub fn stored_energy(&self, w: f64) -> f64 {
        self.state.kinetic_energy(&self.params) + self.state.potential_energy(&self.params, w)
    }
}

impl DeviceState {
    fn pack_into(&self, z: &mut Augmented) {
        z[XA] = self.x_a;
        z[VA] = self.v_a;
        z[XC] = self.x_c;
        z[VC] = self.v_c;
        z[AC] = self.swashplate_acceleration;
    }
}

impl Cell<'_> {
    /// Integrates one internal step of `length` from `t_start` with the base interpolant `taylor`.
    fn advance(&mut self, t_start: f64, length: f64, taylor: [f64; 4]) -> Result<(), DeviceError> {
        let mut z = Augmented::zeros();
        self.state.pack_into(&mut z);
        for (i, value) in taylor.into_iter().enumerate() {
            z[W + i] = value;
        }
        let tolerance = EVENT_TOLERANCE * length;
        // The dwell bounds the contact switches in a step; allow a few stick/slip events per switch.
        let max_events = 1000 + (8.0 * (length / self.p.min_dwell).ceil()).min(1e9) as usize;
        let mut events = 0usize;
        let mut s = 0.0;
        while s < length {
            let remaining = length - s;
            let contact = Contact::of(self.state);
            z[FF] = match contact {
                Contact::Slipping(direction) => direction * self.p.friction_capacity,
                _ => 0.0,
            };
            let dynamics = contact.dynamics();
            let a = self.linear.matrix(dynamics);
            let cached = if s == 0.0 {
                self.flows.map(|f| f.get(dynamics))
            } else {
                None
            };
            let rate_bound = self.linear.rate_bound;
            let mut segment: Option<Segment> = None;
            let z_end = match cached {
                Some(flow) => flow.end * z,
                None => segment
                    .get_or_insert_with(|| Segment::new(a, z, remaining, rate_bound))
                    .state(remaining),
            };

            // Probe points: the state and its rate at least every PROBE_REACH of the fastest mode
            // (none needed when nothing is watched).
            let watches = self.watches(contact);
            let mut probes = std::mem::take(self.probes);
            probes.clear();
            probes.push((0.0, z, a * z));
            let count = match cached {
                _ if watches.iter().all(Option::is_none) => 0,
                Some(flow) => flow.probes.len() + 1,
                None => probe_count(rate_bound * remaining),
            };
            for i in 1..count {
                let tau = remaining * i as f64 / count as f64;
                let zi = match cached {
                    Some(flow) => flow.probes[i - 1] * z,
                    None => segment
                        .get_or_insert_with(|| Segment::new(a, z, remaining, rate_bound))
                        .state(tau),
                };
                probes.push((tau, zi, a * zi));
            }
            if count > 0 {
                probes.push((remaining, z_end, a * z_end));
            }

            // The earliest event in (0, remaining]: the first probe interval over which an event
            // function changes side, or where its cubic interpolant dips across and the exact flow agrees.
            let mut earliest: Option<(f64, EventKind)> = None;
            for watch in watches.into_iter().flatten() {
                let g = |i: usize| watch.f.eval(&probes[i].1);
                let d = |i: usize| watch.f.c.dot(&probes[i].2);
                let sigma = watch
                    .sigma
                    .unwrap_or_else(|| reference_sign(g(0), d(0), g(count)));
                if sigma == 0.0 {
                    continue;
                }
                let tau = if sigma * g(0) < 0.0 {
                    Some(0.0)
                } else {
                    let mut bracket = None;
                    for i in 0..count {
                        let (lo, hi) = (probes[i].0, probes[i + 1].0);
                        if earliest.is_some_and(|(t, _)| lo >= t) {
                            break;
                        }
                        if sigma * g(i + 1) < 0.0 {
                            bracket = Some((lo, hi));
                            break;
                        }
                        if let Some(dip) =
                            hermite_dip(g(i), d(i), g(i + 1), d(i + 1), hi - lo, sigma)
                        {
                            let seg = segment
                                .get_or_insert_with(|| Segment::new(a, z, remaining, rate_bound));
                            if sigma * seg.value(&watch.f, lo + dip) < 0.0 {
                                bracket = Some((lo, lo + dip));
                                break;
                            }
                        }
                    }
                    bracket.map(|(lo, hi)| {
                        let seg = segment
                            .get_or_insert_with(|| Segment::new(a, z, remaining, rate_bound));
                        locate(seg, &watch.f, sigma, lo, hi, tolerance)
                    })
                };
                if let Some(tau) = tau.filter(|&tau| earliest.is_none_or(|(t, _)| tau < t)) {
                    earliest = Some((tau, watch.kind));
                }
            }
            *self.probes = probes;
            let dwell_left = self.p.min_dwell - self.state.time_in_contact_state;
            if self.p.mode == DeviceMode::Switched
                && contact != Contact::Sticking
                && dwell_left > 0.0
                && dwell_left <= remaining
                && earliest.is_none_or(|(t, _)| dwell_left < t)
            {
                earliest = Some((dwell_left, EventKind::DwellExpired));
            }

            let tau = earliest.map_or(remaining, |(tau, _)| tau);
            if tau > 0.0 {
                let (z_tau, energy) = match (cached, earliest) {
                    (Some(flow), None) => (z_end, flow.energy(&z)),
                    _ => {
                        let seg = segment
                            .get_or_insert_with(|| Segment::new(a, z, remaining, rate_bound));
                        let z_tau = if earliest.is_none() {
                            z_end
                        } else {
                            seg.state(tau)
                        };
                        (z_tau, seg.energy(self.linear.energy(dynamics), tau))
                    }
                };
                z = self.accumulate(contact, &z, z_tau, energy, tau);
            }
            s = if earliest.is_none() { length } else { s + tau };
            if let Some((_, kind)) = earliest {
                if kind == EventKind::DwellExpired {
                    self.state.time_in_contact_state = self.p.min_dwell;
                }
                self.unpack(&z);
                self.now = t_start + s;
                self.on_event(kind, &mut z, a);
                events += 1;
                if events > max_events {
                    return Err(DeviceError::Chattering {
                        time: t_start + s,
                        events,
                    });
                }
            }
            if !z.iter().all(|x| x.is_finite()) {
                return Err(DeviceError::NonFiniteState { time: t_start });
            }
        }
        self.unpack(&z);
        self.state.friction_force = match Contact::of(self.state) {
            Contact::Open => 0.0,
            Contact::Slipping(direction) => direction * self.p.friction_capacity,
            Contact::Sticking => stick_force_functional(self.p).eval(&z),
        };
        let finite = [
            self.state.friction_force,
            self.state.friction_dissipation,
            self.state.viscous_dissipation,
            self.state.base_work,
            self.state.swashplate_work,
        ];
        if !finite.iter().all(|x| x.is_finite()) {
            return Err(DeviceError::NonFiniteState { time: t_start });
        }
        Ok(())
    }

    fn unpack(&mut self, z: &Augmented) {
        self.state.x_a = z[XA];
        self.state.v_a = z[VA];
        self.state.x_c = z[XC];
        self.state.v_c = z[VC];
    }

    /// Event functions watched in a contact state.
    fn watches(&self, contact: Contact) -> [Option<Watch>; 2] {
        let switched = self.p.mode == DeviceMode::Switched;
        // An external swashplate's velocity is known at the updates, where the law sees it
        // ([`Device::set_swashplate`]); between them it is an extrapolation, whose zero
        // crossings (and the jumps back at the next update) would switch the contact for
        // nothing and hold it a dwell in the wrong state.
        let watch_controlled = switched && !self.p.external();
        let controlled = Watch {
            kind: EventKind::ControlledVelocityZero,
            f: Affine::unit(VC),
            sigma: None,
        };
        let relative = Watch {
            kind: EventKind::RelativeVelocityZero,
            f: relative_velocity_functional(),
            sigma: None,
        };
        match contact {
            Contact::Open if switched => [watch_controlled.then_some(controlled), Some(relative)],
            Contact::Open => [None, None],
            Contact::Slipping(direction) => [
                Some(Watch {
                    sigma: Some(direction),
                    ..relative
                }),
                watch_controlled.then_some(controlled),
            ],
            Contact::Sticking if self.p.friction_capacity.is_finite() => {
                let force = stick_force_functional(self.p);
                let limit = |s: f64| Watch {
                    kind: EventKind::StickLimit,
                    f: Affine {
                        c: force.c * -s,
                        d: self.p.friction_capacity,
                    },
                    sigma: Some(1.0),
                };
                [Some(limit(1.0)), Some(limit(-1.0))]
            }
            Contact::Sticking => [None, None],
        }
    }

    /// Books the energy of a segment of length `tau` from `z0` to `z1` (`energy`: its viscous
    /// dissipation and the work done on the device) and returns the end state (stuck velocities
    /// made equal).
    fn accumulate(
        &mut self,
        contact: Contact,
        z0: &Augmented,
        mut z1: Augmented,
        energy: Energy,
        tau: f64,
    ) -> Augmented {
        let p = self.p;
        self.state.viscous_dissipation += energy.viscous;
        self.state.base_work += energy.base;
        self.state.swashplate_work += energy.swashplate;
        match contact {
            Contact::Slipping(_) => {
                let slip = (z1[XA] - z0[XA]) - (z1[XC] - z0[XC]);
                self.state.friction_dissipation += z0[FF] * slip;
            }
            Contact::Sticking => {
                let (sa, sc) = p.stick_shares();
                let v = sa * z1[VA] + sc * z1[VC];
                z1[VA] = v;
                z1[VC] = v;
            }
            Contact::Open => {}
        }
        self.state.time_in_contact_state += tau;
        z1
    }

    /// Applies the contact law at an event; `z` is the state just past it and `a` the dynamics that led
    /// there. A function that has just crossed zero is taken to be on the side its derivative points to,
    /// so that a graze (touching zero and turning back) switches nothing.
    fn on_event(&mut self, kind: EventKind, z: &mut Augmented, a: &SystemMatrix) {
        let p = self.p;
        let switched = p.mode == DeviceMode::Switched;
        let rate = a * *z;
        let after = |value: f64, derivative: f64| {
            if derivative != 0.0 {
                sign(derivative)
            } else {
                sign(value)
            }
        };
        let v_c = if kind == EventKind::ControlledVelocityZero {
            after(z[VC], rate[VC])
        } else {
            z[VC]
        };
        let dwell_over = self.state.time_in_contact_state >= p.min_dwell;
        let stick_force = stick_force_functional(p).eval(z);
        match (Contact::of(self.state), kind) {
            (Contact::Open, EventKind::RelativeVelocityZero) => {
                // Open, the relative acceleration is the stick force over the pair's reduced mass.
                if v_c * after(z[VA] - z[VC], stick_force) < 0.0 && dwell_over {
                    self.engage(true, stick_force, z);
                }
            }
            (Contact::Open, _) => {
                if v_c * (z[VA] - z[VC]) < 0.0 && dwell_over {
                    self.engage(false, stick_force, z);
                }
            }
            (Contact::Slipping(_), EventKind::RelativeVelocityZero) => {
                if stick_force.abs() <= p.friction_capacity {
                    self.stick(z);
                } else {
                    self.stick_silently(z);
                    let direction = sign(stick_force);
                    if switched && v_c * direction > 0.0 && dwell_over {
                        self.disengage();
                    } else {
                        self.slip(direction);
                    }
                }
            }
            (Contact::Slipping(direction), _) => {
                if switched && v_c * direction > 0.0 && dwell_over {
                    self.disengage();
                }
            }
            (Contact::Sticking, EventKind::StickLimit) => {
                let direction = sign(stick_force);
                if switched && v_c * direction > 0.0 && dwell_over {
                    self.disengage();
                } else {
                    self.slip(direction);
                }
            }
            (Contact::Sticking, _) => {}
        }
    }

    /// The contact law after an imposed jump of an external swashplate's velocity
    /// ([`Device::set_swashplate`]); `z` holds the state with the new velocity, `crossed` when
    /// it has the other sign than the last update's. It is the law at an event: a slip whose
    /// relative velocity the jump brought to zero or past it is at
    /// [`EventKind::RelativeVelocityZero`] (it sticks, or slips on the stick force's side), and
    /// a crossing is the switching law's [`EventKind::ControlledVelocityZero`].
    fn on_swashplate_jump(&mut self, z: &mut Augmented, crossed: bool) {
        let p = self.p;
        // The jump is not a crossing: the law takes the new `x_c'`'s side.
        let a = SystemMatrix::zeros();
        match Contact::of(self.state) {
            // The clamp carries the actuating mass to the swashplate's new velocity.
            Contact::Sticking => self.stick_silently(z),
            Contact::Slipping(direction) if (z[VA] - z[VC]) * direction <= 0.0 => {
                self.on_event(EventKind::RelativeVelocityZero, z, &a);
            }
            Contact::Slipping(_) | Contact::Open if p.mode == DeviceMode::Switched && crossed => {
                self.on_event(EventKind::ControlledVelocityZero, z, &a);
            }
            Contact::Slipping(_) | Contact::Open => {}
        }
        self.unpack(z);
        self.state.friction_force = match Contact::of(self.state) {
            Contact::Open => 0.0,
            Contact::Slipping(direction) => direction * p.friction_capacity,
            Contact::Sticking => stick_force_functional(p).eval(z),
        };
    }

    /// Engages; `at_relative_rest` when the event was the relative velocity reaching zero.
    fn engage(&mut self, at_relative_rest: bool, stick_force: f64, z: &mut Augmented) {
        self.state.engaged = true;
        self.state.time_in_contact_state = 0.0;
        self.record(Transition::Engage);
        let v_rel = z[VA] - z[VC];
        if at_relative_rest || v_rel == 0.0 {
            self.stick_silently(z);
            if stick_force.abs() > self.p.friction_capacity {
                self.set_slip(sign(stick_force));
            }
        } else if self.p.friction_capacity.is_infinite() {
            self.stick_silently(z);
        } else {
            self.set_slip(sign(v_rel));
        }
    }

    fn record(&mut self, transition: Transition) {
        let counter = match transition {
            Transition::Engage => &mut self.report.engagements,
            Transition::Disengage => &mut self.report.disengagements,
            Transition::Stick => &mut self.report.sticks,
            Transition::Slip => &mut self.report.slips,
        };
        *counter += 1;
        self.report.events += 1;
        if let Some(log) = self.log.as_deref_mut() {
            log.push(ContactEvent {
                time: self.now,
                transition,
            });
        }
    }

    fn disengage(&mut self) {
        self.state.engaged = false;
        self.state.sticking = false;
        self.state.slip_direction = 0;
        self.state.time_in_contact_state = 0.0;
        self.record(Transition::Disengage);
    }

    fn stick(&mut self, z: &mut Augmented) {
        self.record(Transition::Stick);
        self.stick_silently(z);
    }

    /// Sticks, bringing both masses to their common (momentum) velocity; the relative kinetic energy
    /// this removes (rounding-small after a located slip, finite after a rigid clamp's impact) is
    /// booked as friction dissipation. An external swashplate keeps its velocity and does the
    /// impulse's work on the actuating mass.
    fn stick_silently(&mut self, z: &mut Augmented) {
        let (sa, sc) = self.p.stick_shares();
        let v_rel = z[VA] - z[VC];
        let v = sa * z[VA] + sc * z[VC];
        self.state.friction_dissipation += 0.5 * self.p.pair_mass() * v_rel * v_rel;
        if self.p.external() {
            self.state.swashplate_work += self.p.actuating_mass * (v - z[VA]) * v;
        }
        z[VA] = v;
        z[VC] = v;
        self.unpack(z);
        self.state.sticking = true;
        self.state.slip_direction = 0;
    }

    fn slip(&mut self, direction: f64) {
        self.record(Transition::Slip);
        self.set_slip(direction);
    }

    fn set_slip(&mut self, direction: f64) {
        self.state.sticking = false;
        self.state.slip_direction = if direction < 0.0 { -1 } else { 1 };
    }
}

// ---------------------------------------------------------------------------------------------------
// Linear limits
// ---------------------------------------------------------------------------------------------------

/// The linear limits of the device (MODEL.md check 8): always open (three bodies: base, actuating mass,
/// controlled mass, the two masses independent) or always stuck (two bodies). Harmonic base motion
/// `w = Re(W e^(i omega t))`; every function returns the complex ratio to `W`; `omega` in rad/s.
pub mod analytic {
    use super::DeviceParameters;
    use nalgebra::Complex;

    /// `X / W` of a mass `m` (kg) on a spring `k` (N/m) and damper `c` (N s/m) to a moving base:
    /// `(k + i omega c) / (k - omega^2 m + i omega c)`.
    pub fn base_excited(m: f64, k: f64, c: f64, omega: f64) -> Complex<f64> {
        let support = Complex::new(k, omega * c);
        support / (support - m * omega * omega)
    }

    /// `X / W` of a mass `m` on a spring `k`, damper `c` to the moving base and a support spring
    /// `ks`, damper `cs` to the frame: `(k + i omega c) / (k + ks - omega^2 m + i omega (c + cs))`.
    pub fn supported(m: f64, k: f64, c: f64, ks: f64, cs: f64, omega: f64) -> Complex<f64> {
        let link = Complex::new(k, omega * c);
        link / (link + Complex::new(ks, omega * cs) - m * omega * omega)
    }

    /// Swashplate motion over base motion, unlocked: `X_c / W`.
    pub fn transmissibility_unlocked(p: &DeviceParameters, omega: f64) -> Complex<f64> {
        let (ks, cs) = (p.support_stiffness, p.support_damping);
        supported(p.controlled_mass, p.k1, p.c1, ks, cs, omega)
    }

    /// Actuating mass motion over base motion, unlocked: `X_a / W`.
    pub fn actuator_transmissibility_unlocked(p: &DeviceParameters, omega: f64) -> Complex<f64> {
        base_excited(p.actuating_mass, p.k2, p.c2, omega)
    }

    /// Swashplate (and actuating mass) motion over base motion, locked: `X_c / W`.
    pub fn transmissibility_locked(p: &DeviceParameters, omega: f64) -> Complex<f64> {
        let (ks, cs) = (p.support_stiffness, p.support_damping);
        supported(p.total_mass(), p.k1 + p.k2, p.c1 + p.c2, ks, cs, omega)
    }

    /// The springs' and dampers' force on the pitch horn over base motion (N/m), from the
    /// masses' motion ratios `X_c / W`, `X_a / W`: `(k1 + i omega c1) (X_c / W - 1) + (k2 + i
    /// omega c2) (X_a / W - 1)`.
    fn horn_force(
        p: &DeviceParameters,
        omega: f64,
        xc: Complex<f64>,
        xa: Complex<f64>,
    ) -> Complex<f64> {
        Complex::new(p.k1, omega * p.c1) * (xc - 1.0)
            + Complex::new(p.k2, omega * p.c2) * (xa - 1.0)
    }

    /// Force on the pitch horn over base motion, unlocked (N/m); without a support spring it is
    /// `omega^2 (m_a X_a + m_c X_c) / W`, minus the masses' total inertia force.
    pub fn blade_force_unlocked(p: &DeviceParameters, omega: f64) -> Complex<f64> {
        let xc = transmissibility_unlocked(p, omega);
        horn_force(p, omega, xc, actuator_transmissibility_unlocked(p, omega))
    }

    /// Force on the pitch horn over base motion, locked (N/m); without a support spring
    /// `omega^2 (m_a + m_c) X / W`.
    pub fn blade_force_locked(p: &DeviceParameters, omega: f64) -> Complex<f64> {
        let x = transmissibility_locked(p, omega);
        horn_force(p, omega, x, x)
    }

    /// Friction force needed to keep the masses stuck over base motion, locked (N/m):
    /// `(m_a P_c - m_c P_a) / (m_a + m_c)` with `P_c = (k1 + i omega c1) (X / W - 1) + (k_s + i
    /// omega c_s) X / W`, `P_a = (k2 + i omega c2) (X / W - 1)`. With a stuck offset `delta = x_a
    /// - x_c` a constant adds to it (`-k1 k2 delta / (k1 + k2)` without a support).
    pub fn stick_force_locked(p: &DeviceParameters, omega: f64) -> Complex<f64> {
        let x = transmissibility_locked(p, omega);
        let pc = Complex::new(p.k1, omega * p.c1) * (x - 1.0)
            + Complex::new(p.support_stiffness, omega * p.support_damping) * x;
        let pa = Complex::new(p.k2, omega * p.c2) * (x - 1.0);
        (pc * p.actuating_mass - pa * p.controlled_mass) / p.total_mass()
    }

    /// Undamped natural frequency of the swashplate, unlocked: `sqrt((k1 + k_s) / m_c)` (rad/s).
    pub fn natural_frequency_unlocked(p: &DeviceParameters) -> f64 {
        ((p.k1 + p.support_stiffness) / p.controlled_mass).sqrt()
    }

    /// Undamped natural frequency of the actuating mass, unlocked: `sqrt(k2 / m_a)` (rad/s).
    pub fn natural_frequency_actuator(p: &DeviceParameters) -> f64 {
        (p.k2 / p.actuating_mass).sqrt()
    }

    /// Undamped natural frequency, locked: `sqrt((k1 + k2 + k_s) / (m_a + m_c))` (rad/s).
    pub fn natural_frequency_locked(p: &DeviceParameters) -> f64 {
        ((p.k1 + p.k2 + p.support_stiffness) / p.total_mass()).sqrt()
    }

    /// Frequency of the peak of `|base_excited|` (rad/s):
    /// `omega_n sqrt((sqrt(1 + 8 zeta^2) - 1) / (4 zeta^2))`, `zeta = c / (2 sqrt(k m))`.
    pub fn peak_frequency(m: f64, k: f64, c: f64) -> f64 {
        let omega_n = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        if zeta == 0.0 {
            return omega_n;
        }
        let z2 = zeta * zeta;
        omega_n * (((1.0 + 8.0 * z2).sqrt() - 1.0) / (4.0 * z2)).sqrt()
    }

    /// Peak frequency of the unlocked swashplate transmissibility (rad/s; without a support).
    pub fn peak_frequency_unlocked(p: &DeviceParameters) -> f64 {
        peak_frequency(p.controlled_mass, p.k1, p.c1)
    }

    /// Peak frequency of the locked transmissibility (rad/s; without a support).
    pub fn peak_frequency_locked(p: &DeviceParameters) -> f64 {
        peak_frequency(p.total_mass(), p.k1 + p.k2, p.c1 + p.c2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harmonic;
    use nalgebra::Complex;
    use std::f64::consts::{PI, TAU};

    const AMPLITUDE: f64 = 1e-3;

    /// A harmonic-excitation run: 32 samples per period, the internal step the largest divisor of the
    /// sample interval not above `max_solver_step`.
    struct Run {
        params: DeviceParameters,
        frequency: f64,
        max_solver_step: f64,
        /// Simulated time before the fit window (s).
        settle: f64,
        fit_periods: usize,
        /// Start state (default: at rest relative to the base).
        start: Option<DeviceState>,
    }

    /// The steady response read off a run.
    struct Response {
        /// `X_c / W` at the excitation harmonic.
        transmissibility: Complex<f64>,
        /// Force on the blade over `W` at the excitation harmonic (N/m).
        blade_force: Complex<f64>,
        /// Largest `|x_c - mean|` over the fit window, over the base amplitude.
        peak_ratio: f64,
        /// Events over the fit window.
        window: StepReport,
        events: Vec<ContactEvent>,
        device: Device,
    }

    impl Run {
        fn new(params: DeviceParameters, frequency: f64) -> Self {
            Self {
                params,
                frequency,
                max_solver_step: 2.5e-4,
                settle: 1.0,
                fit_periods: 20,
                start: None,
            }
        }

        fn go(&self) -> Response {
            let base = Harmonic {
                amplitude: AMPLITUDE,
                frequency: self.frequency,
            };
            let samples = 32;
            let dt = 1.0 / self.frequency / samples as f64;
            let solver_step = dt / (dt / self.max_solver_step).ceil();
            let mut device = Device::new(self.params, 0.0, &base).unwrap();
            if let Some(start) = self.start {
                device.set_state(start);
            }
            device.log_events(true);
            let settle_samples = (self.settle / dt).ceil() as usize;
            let total = settle_samples + self.fit_periods * samples;
            let (mut t_fit, mut x_fit, mut f_fit) = (Vec::new(), Vec::new(), Vec::new());
            let mut window = StepReport::default();
            for i in 0..total {
                let t = i as f64 * dt;
                let report = device.step(t, dt, solver_step, &base).unwrap();
                if i >= settle_samples {
                    window.absorb(&report);
                    let (w, w_dot) = base.at(t + dt);
                    t_fit.push(t + dt);
                    x_fit.push(device.state().x_c);
                    f_fit.push(device.force_on_blade(w, w_dot));
                }
            }
            let omega = base.omega();
            let fit = harmonic::fit(&t_fit, &x_fit, omega);
            let peak = x_fit
                .iter()
                .map(|x| (x - fit.mean).abs())
                .fold(0.0, f64::max);
            Response {
                transmissibility: fit.complex_amplitude() / AMPLITUDE,
                blade_force: harmonic::fit(&t_fit, &f_fit, omega).complex_amplitude() / AMPLITUDE,
                peak_ratio: peak / AMPLITUDE,
                window,
                events: device.take_events(),
                device,
            }
        }
    }

    fn with_mode(mode: DeviceMode) -> DeviceParameters {
        DeviceParameters {
            mode,
            ..DeviceParameters::default()
        }
    }

    /// The steady state of the rigidly locked device at t = 0 under `AMPLITUDE sin(omega t)`.
    fn locked_steady_state(p: &DeviceParameters, omega: f64) -> DeviceState {
        let h = analytic::transmissibility_locked(p, omega);
        let (x, v) = (AMPLITUDE * h.im, AMPLITUDE * omega * h.re);
        DeviceState {
            x_a: x,
            v_a: v,
            x_c: x,
            v_c: v,
            engaged: true,
            sticking: true,
            slip_direction: 0,
            time_in_contact_state: p.min_dwell,
            friction_force: 0.0,
            friction_dissipation: 0.0,
            viscous_dissipation: 0.0,
            base_work: 0.0,
            swashplate_work: 0.0,
            swashplate_acceleration: 0.0,
            swashplate_velocity_input: 0.0,
        }
    }

    /// The sweep of the transmissibility tests: 20-300 Hz, log spaced, plus the analytic peaks of both
    /// passive modes (55 Hz unlocked, 217 Hz locked).
    fn sweep() -> Vec<f64> {
        let p = DeviceParameters::default();
        let mut f: Vec<f64> = (0..14)
            .map(|i| 20.0 * 15f64.powf(i as f64 / 13.0))
            .collect();
        f.push(analytic::peak_frequency_unlocked(&p) / TAU);
        f.push(analytic::peak_frequency_locked(&p) / TAU);
        f.sort_by(f64::total_cmp);
        f
    }

    /// MODEL.md check 8: with the contact always open or always (rigidly) locked the device is linear and
    /// its swashplate and blade-force transmissibilities are the analytical ones
    /// ([`analytic::transmissibility_unlocked`], [`analytic::transmissibility_locked`] and the blade
    /// forces), within 1% over 20-300 Hz, through both resonances.
    ///
    /// Why 1% is honest here: the integration of the linear system is exact, so the only numerical error
    /// is the cubic interpolation of the base inside an internal step, `(omega h)^4 / 384` of the amplitude
    /// (1.3e-4 at 300 Hz with h = 1.04e-4 s, the sample interval there; 6e-5 at 100 Hz with
    /// h = 2.5e-4 s). The start transient decays as `exp(-zeta omega_n t)`, slowest for the unlocked
    /// swashplate (zeta omega_n = 5.0 /s), so after 2 s it is 4.5e-5 of its start value; the fit over 20
    /// whole periods suppresses what is left further. Damping is the default (1.4% / 0.9%).
    #[test]
    fn passive_modes_match_the_analytical_transmissibility() {
        let mut worst: f64 = 0.0;
        // With and without a support spring (servo) to the frame: unlocked it moves the
        // swashplate's resonance from 55 Hz to 103 Hz, locked from 217 Hz to 226 Hz.
        for (mode, capacity, support) in [
            (DeviceMode::Unlocked, 200.0, (0.0, 0.0)),
            (DeviceMode::Locked, f64::INFINITY, (0.0, 0.0)),
            (DeviceMode::Unlocked, 200.0, (3e5, 15.0)),
            (DeviceMode::Locked, f64::INFINITY, (3e5, 15.0)),
        ] {
            let p = DeviceParameters {
                friction_capacity: capacity,
                support_stiffness: support.0,
                support_damping: support.1,
                ..with_mode(mode)
            };
            for f in sweep() {
                let omega = TAU * f;
                let r = Run {
                    settle: 2.0,
                    ..Run::new(p, f)
                }
                .go();
                let (motion, force) = match mode {
                    DeviceMode::Unlocked => (
                        analytic::transmissibility_unlocked(&p, omega),
                        analytic::blade_force_unlocked(&p, omega),
                    ),
                    _ => (
                        analytic::transmissibility_locked(&p, omega),
                        analytic::blade_force_locked(&p, omega),
                    ),
                };
                let motion_error = (r.transmissibility.norm() / motion.norm() - 1.0).abs();
                let force_error = (r.blade_force.norm() / force.norm() - 1.0).abs();
                let phase_error = (r.transmissibility / motion).arg().abs();
                assert!(
                    motion_error < 0.01 && force_error < 0.01 && phase_error < 0.01,
                    "{mode:?} (support {support:?}) at {f:.1} Hz: |X_c/W| {:.5} vs {:.5}, |F/W| {:.2} vs {:.2}, phase {phase_error:.2e} rad",
                    r.transmissibility.norm(),
                    motion.norm(),
                    r.blade_force.norm(),
                    force.norm()
                );
                assert_eq!(r.window.events, 0);
                worst = worst.max(motion_error).max(force_error);
            }
        }
        println!(
            "passive transmissibility: largest relative error {:.2e}",
            worst
        );
    }

    /// At the default 1 ms internal step (calls of 1 ms too), the passive transmissibilities stay within
    /// 0.5% of the analytical ones at 2-6/rev of the seed rotor (65.6-197 Hz): the interpolation error
    /// at the excitation harmonic is the mean of the cubic Hermite error, `(omega h)^4 / 720`, 3.3e-3
    /// at 6/rev (measured 3.0e-3 unlocked, 3.2e-3 locked).
    #[test]
    fn default_step_is_accurate_over_the_2_to_6_per_rev_band() {
        let one_per_rev = 206.0 / TAU;
        for (mode, capacity) in [
            (DeviceMode::Unlocked, 200.0),
            (DeviceMode::Locked, f64::INFINITY),
        ] {
            let p = DeviceParameters {
                friction_capacity: capacity,
                ..with_mode(mode)
            };
            for n in 2..=6 {
                let f = n as f64 * one_per_rev;
                let omega = TAU * f;
                let base = Harmonic {
                    amplitude: AMPLITUDE,
                    frequency: f,
                };
                let mut d = Device::new(p, 0.0, &base).unwrap();
                let (mut t, mut x) = (Vec::new(), Vec::new());
                for i in 0..3000 {
                    d.step(i as f64 * 1e-3, 1e-3, 1e-3, &base).unwrap();
                    if i >= 2000 {
                        t.push((i + 1) as f64 * 1e-3);
                        x.push(d.state().x_c);
                    }
                }
                let fit = harmonic::fit(&t, &x, omega);
                let exact = match mode {
                    DeviceMode::Unlocked => analytic::transmissibility_unlocked(&p, omega),
                    _ => analytic::transmissibility_locked(&p, omega),
                };
                let error = (fit.amplitude() / AMPLITUDE / exact.norm() - 1.0).abs();
                assert!(error < 0.005, "{mode:?} at {n}/rev: error {error:.2e}");
            }
        }
    }

    /// The switched device against the linear passive peaks (analytical, held to the simulation by the
    /// test above): over the same sweep at 1 mm, both its fundamental transmissibility and its largest
    /// excursion `max |x_c - mean| / A` stay below a tenth of the lower passive peak (unlocked 34.7 at
    /// 55 Hz, locked 56.6 at 217 Hz), and it dissipates energy.
    #[test]
    fn switched_mode_beats_both_passive_modes() {
        let p = DeviceParameters::default();
        let unlocked_peak =
            analytic::transmissibility_unlocked(&p, analytic::peak_frequency_unlocked(&p)).norm();
        let locked_peak =
            analytic::transmissibility_locked(&p, analytic::peak_frequency_locked(&p)).norm();
        let (mut peak, mut excursion): (f64, f64) = (0.0, 0.0);
        for f in sweep() {
            let r = Run::new(p, f).go();
            assert!(
                r.device.dissipated_energy() > 0.0,
                "no dissipation at {f:.1} Hz"
            );
            peak = peak.max(r.transmissibility.norm());
            excursion = excursion.max(r.peak_ratio);
        }
        println!(
            "switched peak |X_c/W| {peak:.3} (excursion {excursion:.3}); passive peaks unlocked {unlocked_peak:.2}, locked {locked_peak:.2}; ratios {:.4} / {:.4}",
            peak / unlocked_peak,
            peak / locked_peak
        );
        let margin = 0.1;
        assert!(peak < margin * unlocked_peak.min(locked_peak));
        assert!(excursion < margin * unlocked_peak.min(locked_peak));
    }

    /// MODEL.md: "at some frequencies the masses stick at the first engagement and stay locked, at others
    /// they keep switching". Measured with the defaults at 1 mm from rest: up to about 48 Hz the first
    /// engagement sticks for good; from about 50 Hz the contact keeps switching. Whether a stuck contact
    /// can stay stuck follows from the locked steady state: its stick force `A |stick_force_locked|`
    /// stays within `F_max` = 200 N below about 69 Hz. So between 50 and 69 Hz the steady state depends
    /// on the start (from rest it switches, from the locked steady state it stays locked), and above
    /// 69 Hz even a locked start breaks away.
    #[test]
    fn switched_mode_branches_depend_on_frequency_and_start() {
        let p = DeviceParameters::default();
        let stick_force = |f: f64| AMPLITUDE * analytic::stick_force_locked(&p, TAU * f).norm();

        // Locked branch: one engagement that sticks, then nothing; the response is the locked one.
        let r = Run::new(p, 35.0).go();
        let transitions: Vec<Transition> = r.events.iter().map(|e| e.transition).collect();
        assert!(
            transitions == [Transition::Engage]
                || transitions == [Transition::Engage, Transition::Stick],
            "35 Hz: {transitions:?}"
        );
        assert!(r.device.state().sticking);
        let locked = analytic::transmissibility_locked(&p, TAU * 35.0);
        assert!((r.transmissibility.norm() / locked.norm() - 1.0).abs() < 0.01);

        // Switching branch: several engagements and releases every period, from any start.
        for (f, start) in [
            (60.0, None),
            (150.0, None),
            (150.0, Some(locked_steady_state(&p, TAU * 150.0))),
        ] {
            let r = Run {
                start,
                ..Run::new(p, f)
            }
            .go();
            let per_period = |n: usize| n as f64 / 20.0;
            println!(
                "{f} Hz (locked start: {}): {:.2} engagements, {:.2} events per period, |X_c/W| {:.3}",
                start.is_some(),
                per_period(r.window.engagements),
                per_period(r.window.events),
                r.transmissibility.norm()
            );
            assert!(
                per_period(r.window.engagements) >= 1.0
                    && per_period(r.window.disengagements) >= 1.0
            );
        }
        assert!(stick_force(150.0) > p.friction_capacity);

        // Start dependence: at 60 Hz a locked start stays locked, since its stick force is within capacity.
        assert!(stick_force(60.0) < p.friction_capacity);
        let r = Run {
            start: Some(locked_steady_state(&p, TAU * 60.0)),
            ..Run::new(p, 60.0)
        }
        .go();
        assert!(r.events.is_empty() && r.device.state().sticking);
    }

    /// Undamped oscillator `m x'' + k x = force` from `(x0, v0)`: position and velocity after `tau`.
    fn oscillator(m: f64, k: f64, force: f64, x0: f64, v0: f64, tau: f64) -> (f64, f64) {
        let omega = (k / m).sqrt();
        let x_eq = force / k;
        let (s, c) = (omega * tau).sin_cos();
        (
            x_eq + (x0 - x_eq) * c + v0 / omega * s,
            -(x0 - x_eq) * omega * s + v0 * c,
        )
    }

    /// First `tau` in (0, span] where `g` turns negative, by scanning at `step` then bisection.
    fn first_negative(g: impl Fn(f64) -> f64, span: f64, step: f64) -> Option<f64> {
        let mut a = step * 1e-3;
        while a < span {
            let b = a + step;
            if g(b) < 0.0 {
                let (mut lo, mut hi) = (a, b);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if g(mid) < 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                return Some(hi);
            }
            a = b;
        }
        None
    }

    /// Events are located inside the internal step at their exact times. Closed form: without dampers
    /// and with the base at rest, each mass is an undamped oscillator with a constant friction force.
    /// Released from `x_a = x_c = 1 mm`, the contact engages when `x_a' - x_c'` first crosses zero
    /// (C turns negative) with a stick force beyond capacity, so it slips (`F_f = +F_max`) until `x_c'`
    /// or `x_a' - x_c'` next crosses zero. Both times must match the closed form within 1e-10 s
    /// (1e-7 of the 1 ms internal step), the second event's kind too.
    #[test]
    fn events_are_located_at_the_exact_time() {
        let p = DeviceParameters {
            c1: 0.0,
            c2: 0.0,
            min_dwell: 1e-6,
            ..DeviceParameters::default()
        };
        let (ma, mc, fmax) = (p.actuating_mass, p.controlled_mass, p.friction_capacity);
        let still = FirstOrderHold {
            t0: 0.0,
            displacement: 0.0,
            velocity: 0.0,
        };
        let mut device = Device::new(p, 0.0, &still).unwrap();
        let x0 = 1e-3;
        device.set_state(DeviceState {
            x_a: x0,
            x_c: x0,
            v_a: 0.0,
            v_c: 0.0,
            ..*device.state()
        });
        device.log_events(true);
        device.step(0.0, 4e-3, 1e-3, &still).unwrap();
        let events = device.take_events();

        // Phase 1, open: both masses oscillate freely.
        let free = |tau: f64| {
            let (xa, va) = oscillator(ma, p.k2, 0.0, x0, 0.0, tau);
            let (xc, vc) = oscillator(mc, p.k1, 0.0, x0, 0.0, tau);
            (xa, va, xc, vc)
        };
        let t1 = first_negative(|t| -(free(t).1 - free(t).3), 4e-3, 1e-6).unwrap();
        let (xa1, va1, xc1, vc1) = free(t1);
        let stick_force = (ma * p.k1 * xc1 - mc * p.k2 * xa1) / (ma + mc);
        assert!(
            vc1 < 0.0 && stick_force > fmax,
            "the set-up should engage slipping upwards"
        );
        // Phase 2, slipping with F_f = +F_max on the swashplate, -F_max on the actuator.
        let slip = |tau: f64| {
            let (xa, va) = oscillator(ma, p.k2, -fmax, xa1, va1, tau);
            let (xc, vc) = oscillator(mc, p.k1, fmax, xc1, vc1, tau);
            (xa, va, xc, vc)
        };
        let relative_zero = first_negative(|t| slip(t).1 - slip(t).3, 4e-3, 1e-6).unwrap();
        let controlled_zero = first_negative(|t| -slip(t).3, 4e-3, 1e-6).unwrap();
        // The contact law at the second event: x_c' reaching zero turns C positive (disengage); the
        // relative velocity reaching zero sticks within capacity, else slips on or disengages by C.
        let (t2, second) = if controlled_zero < relative_zero {
            (t1 + controlled_zero, Transition::Disengage)
        } else {
            let (xa, _, xc, vc) = slip(relative_zero);
            let stick_force = (ma * p.k1 * xc - mc * p.k2 * xa) / (ma + mc);
            let transition = if stick_force.abs() <= fmax {
                Transition::Stick
            } else if vc * stick_force > 0.0 {
                Transition::Disengage
            } else {
                Transition::Slip
            };
            (t1 + relative_zero, transition)
        };
        println!("closed form: engage {t1:.12} s, {second:?} {t2:.12} s; device: {events:?}");
        assert!(events.len() >= 2);
        assert_eq!(events[0].transition, Transition::Engage);
        assert_eq!(events[1].transition, second);
        assert!(
            (events[0].time - t1).abs() < 1e-10,
            "engage at {} s, exact {t1} s",
            events[0].time
        );
        assert!(
            (events[1].time - t2).abs() < 1e-10,
            "second at {} s, exact {t2} s",
            events[1].time
        );
    }

    /// With a harmonic base the base interpolation is the only approximation, so event times converge
    /// as the internal step shrinks: the event sequence of a switching run (150 Hz, first 30 ms) at
    /// 1 ms, 0.5 ms and 0.25 ms matches a run at 10 us event by event, each time within 3e-5 s at 1 ms
    /// (0.45% of the period) and converging (asserted: at least fourfold per halving). The interpolation
    /// error is O(h^4) in `w`, and its O(h^3) part in `w'` averages out over each step, so the times
    /// converge at about fourth order (measured 1.3e-5, 3.6e-7, 3.0e-8 s).
    #[test]
    fn event_times_converge_with_the_internal_step() {
        let p = DeviceParameters::default();
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 150.0,
        };
        let events = |solver_step: f64| {
            let mut d = Device::new(p, 0.0, &base).unwrap();
            d.log_events(true);
            d.step(0.0, 0.03, solver_step, &base).unwrap();
            d.take_events()
        };
        let fine = events(1e-5);
        assert!(fine.len() > 5);
        let mut errors = Vec::new();
        for solver_step in [1e-3, 5e-4, 2.5e-4] {
            let coarse = events(solver_step);
            assert_eq!(coarse.len(), fine.len(), "at {solver_step} s");
            let mut worst: f64 = 0.0;
            for (c, f) in coarse.iter().zip(&fine) {
                assert_eq!(c.transition, f.transition);
                worst = worst.max((c.time - f.time).abs());
            }
            errors.push(worst);
        }
        println!(
            "{} events; largest time error at 1, 0.5, 0.25 ms: {:.2e}, {:.2e}, {:.2e} s",
            fine.len(),
            errors[0],
            errors[1],
            errors[2]
        );
        assert!(errors[0] < 3e-5);
        assert!(errors[1] < errors[0] / 4.0 && errors[2] < errors[1] / 4.0);
    }

    /// Deterministic pseudo-random numbers in [0, 1).
    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Splitting an interval into calls of arbitrary sizes leaves the result as it was in one call:
    /// the grid of internal steps is anchored, so only the steps a call boundary cuts interpolate the
    /// base differently, by up to `(omega h)^4 / 384` = 2e-7 of the amplitude there. Switching at 150 Hz,
    /// 0.2 s, internal step 0.1 ms; state within 1e-6 of its scale, same number of events.
    #[test]
    fn splitting_into_calls_does_not_change_the_result() {
        let p = DeviceParameters::default();
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 150.0,
        };
        let (t_end, solver_step) = (0.2, 1e-4);
        let mut one = Device::new(p, 0.0, &base).unwrap();
        let one_report = one.step(0.0, t_end, solver_step, &base).unwrap();
        let mut many = Device::new(p, 0.0, &base).unwrap();
        let mut many_report = StepReport::default();
        let (mut t, mut seed, mut calls) = (0.0, 7u64, 0);
        while t < t_end {
            let h = (1e-5 + 3e-3 * lcg(&mut seed)).min(t_end - t);
            many_report.absorb(&many.step(t, h, solver_step, &base).unwrap());
            t += h;
            calls += 1;
        }
        let (a, b) = (one.state(), many.state());
        let x_scale = AMPLITUDE;
        let v_scale = AMPLITUDE * base.omega();
        let difference = [
            (a.x_a - b.x_a).abs() / x_scale,
            (a.x_c - b.x_c).abs() / x_scale,
            (a.v_a - b.v_a).abs() / v_scale,
            (a.v_c - b.v_c).abs() / v_scale,
            (a.friction_dissipation - b.friction_dissipation).abs() / a.friction_dissipation,
        ]
        .into_iter()
        .fold(0.0, f64::max);
        println!(
            "one call vs {calls} calls: largest relative difference {difference:.2e}, events {} vs {}",
            one_report.events, many_report.events
        );
        assert_eq!(one_report.events, many_report.events);
        assert!(difference < 1e-6);
    }

    /// Exact integration: with a first-order-hold base (exactly a cubic) the result does not depend on
    /// the internal step, through events, whether a step is integrated by its Taylor series
    /// (`rate * h <= 4`) or by the matrix exponential (h = 4 ms, rate * h = 12). Agreement within 1e-9.
    #[test]
    fn first_order_hold_results_do_not_depend_on_the_internal_step() {
        let p = DeviceParameters::default();
        let ramp = FirstOrderHold {
            t0: 0.0,
            displacement: 2e-4,
            velocity: 0.05,
        };
        let run = |solver_step: f64| {
            let mut d = Device::new(p, 0.0, &ramp).unwrap();
            d.set_state(DeviceState {
                x_a: -1e-3,
                x_c: 5e-4,
                v_a: 0.0,
                v_c: 0.1,
                ..*d.state()
            });
            let mut report = StepReport::default();
            for i in 0..10 {
                report.absorb(&d.step(i as f64 * 4e-3, 4e-3, solver_step, &ramp).unwrap());
            }
            (*d.state(), report)
        };
        let (reference, reference_report) = run(1e-5);
        assert!(reference_report.events > 3);
        for solver_step in [1e-3, 4e-3] {
            let (s, report) = run(solver_step);
            assert_eq!(report.events, reference_report.events);
            let difference = [
                (s.x_a - reference.x_a).abs() / 1e-3,
                (s.x_c - reference.x_c).abs() / 1e-3,
                (s.v_a - reference.v_a).abs(),
                (s.v_c - reference.v_c).abs(),
                (s.viscous_dissipation - reference.viscous_dissipation).abs()
                    / reference.viscous_dissipation,
                (s.friction_dissipation - reference.friction_dissipation).abs()
                    / reference.friction_dissipation,
                (s.base_work - reference.base_work).abs() / reference.viscous_dissipation,
            ]
            .into_iter()
            .fold(0.0, f64::max);
            println!("internal step {solver_step}: largest difference from 10 us {difference:.2e}");
            assert!(difference < 1e-9);
        }
    }

    /// Energy balance: the work of the pitch horn equals the change of stored energy plus the friction
    /// and viscous dissipation (0.5% required; the scheme conserves it to rounding and quadrature).
    /// Switched with chatter (60 Hz), switched with a rigid clamp (plastic impacts), locked slipping,
    /// switched on a support spring.
    #[test]
    fn energy_balance_holds() {
        let cases = [
            (DeviceParameters::default(), 60.0),
            (
                DeviceParameters {
                    friction_capacity: f64::INFINITY,
                    ..DeviceParameters::default()
                },
                150.0,
            ),
            (
                DeviceParameters {
                    friction_capacity: 50.0,
                    ..with_mode(DeviceMode::Locked)
                },
                217.0,
            ),
            // Switched on a support spring and damper (their energy and dissipation booked).
            (
                DeviceParameters {
                    support_stiffness: 3e5,
                    support_damping: 15.0,
                    ..DeviceParameters::default()
                },
                90.0,
            ),
        ];
        for (p, f) in cases {
            let base = Harmonic {
                amplitude: AMPLITUDE,
                frequency: f,
            };
            let mut d = Device::new(p, 0.0, &base).unwrap();
            let stored_start = d.stored_energy(base.at(0.0).0);
            let report = d.step(0.0, 0.5, 1e-3, &base).unwrap();
            let s = *d.state();
            let stored = d.stored_energy(base.at(0.5).0) - stored_start;
            let imbalance = s.base_work - stored - s.friction_dissipation - s.viscous_dissipation;
            println!(
                "{:?} F_max {} at {f} Hz: work {:.4} J, friction {:.4} J, viscous {:.4} J, imbalance {:.1e} ({} events)",
                p.mode,
                p.friction_capacity,
                s.base_work,
                s.friction_dissipation,
                s.viscous_dissipation,
                imbalance / s.base_work,
                report.events
            );
            assert!(s.friction_dissipation > 0.0 && s.viscous_dissipation > 0.0);
            assert!((imbalance / s.base_work).abs() < 0.005);
        }
    }

    /// Locked mode with a finite capacity is a friction damper: near the locked resonance the stick
    /// force exceeds F_max, the contact slips (never opens), and the response stays well below the
    /// rigid locked peak.
    #[test]
    fn locked_mode_slips_beyond_capacity() {
        let p = DeviceParameters {
            friction_capacity: 50.0,
            ..with_mode(DeviceMode::Locked)
        };
        let f = analytic::peak_frequency_locked(&p) / TAU;
        let r = Run::new(p, f).go();
        println!(
            "locked, F_max 50 N, {f:.1} Hz: {:?}, |X_c/W| {:.3}",
            r.window,
            r.transmissibility.norm()
        );
        assert!(r.window.slips > 0 && r.device.state().friction_dissipation > 0.0);
        assert!(
            r.events
                .iter()
                .all(|e| e.transition != Transition::Disengage)
        );
        let rigid = analytic::transmissibility_locked(&p, TAU * f).norm();
        assert!(r.transmissibility.norm() < 0.5 * rigid);
    }

    /// validate() names the FMU variable, the allowed range and the bad value.
    #[test]
    fn validate_refuses_out_of_range_parameters() {
        let bad = [
            (
                DeviceParameters {
                    actuating_mass: -1.0,
                    ..DeviceParameters::default()
                },
                "device.actuating_mass",
                "> 0 kg",
                "-1",
            ),
            (
                DeviceParameters {
                    controlled_mass: f64::NAN,
                    ..DeviceParameters::default()
                },
                "device.controlled_mass",
                "> 0 kg",
                "NaN",
            ),
            (
                DeviceParameters {
                    k1: 0.0,
                    ..DeviceParameters::default()
                },
                "device.k1",
                "> 0 N/m",
                "0",
            ),
            (
                DeviceParameters {
                    k2: f64::INFINITY,
                    ..DeviceParameters::default()
                },
                "device.k2",
                "finite",
                "inf",
            ),
            (
                DeviceParameters {
                    c2: -0.5,
                    ..DeviceParameters::default()
                },
                "device.c2",
                ">= 0 N s/m",
                "-0.5",
            ),
            (
                DeviceParameters {
                    friction_capacity: f64::NAN,
                    ..DeviceParameters::default()
                },
                "device.friction_capacity",
                ">= 0 N",
                "NaN",
            ),
            (
                DeviceParameters {
                    min_dwell: 0.0,
                    ..DeviceParameters::default()
                },
                "device.min_dwell",
                "> 0 s",
                "0",
            ),
        ];
        for (p, variable, range, value) in bad {
            let e = p.validate().unwrap_err();
            assert_eq!(e.variable, variable);
            assert!(
                e.message.contains(range) && e.message.contains(value),
                "{e}"
            );
            assert!(e.to_string().starts_with(variable));
            let still = |_t: f64| (0.0, 0.0);
            assert_eq!(Device::new(p, 0.0, &still).unwrap_err(), e);
        }
        assert!(DeviceParameters::default().validate().is_ok());
        let rigid = DeviceParameters {
            friction_capacity: f64::INFINITY,
            c1: 0.0,
            ..DeviceParameters::default()
        };
        assert!(rigid.validate().is_ok());
    }

    /// A non-finite base or a bad step is reported, and the state is not overwritten with NaN.
    #[test]
    fn failures_are_reported_not_passed_on() {
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 100.0,
        };
        let mut d = Device::new(DeviceParameters::default(), 0.0, &base).unwrap();
        d.step(0.0, 0.01, 1e-3, &base).unwrap();
        let before = *d.state();
        let broken = |t: f64| {
            if t > 0.0125 {
                (f64::NAN, 0.0)
            } else {
                base.at(t)
            }
        };
        let e = d.step(0.01, 0.01, 1e-3, &broken).unwrap_err();
        assert!(matches!(e, DeviceError::NonFiniteBase { time } if time > 0.0125));
        assert!(d.state().x_c.is_finite() && d.state().x_c != before.x_c);
        assert!(matches!(
            d.step(0.0, -1.0, 1e-3, &base),
            Err(DeviceError::InvalidStep { .. })
        ));
        assert!(matches!(
            d.step(0.0, 1e-3, 0.0, &base),
            Err(DeviceError::InvalidStep { .. })
        ));
        assert!(e.to_string().contains("not finite"));
        assert_eq!(
            d.step(0.02, 0.0, 1e-3, &base).unwrap(),
            StepReport::default()
        );
    }

    /// The start: at rest relative to the base (no load on the blade), contact set by the mode.
    #[test]
    fn starts_at_rest_relative_to_the_base() {
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 40.0,
        };
        let t0 = 0.013;
        let (w, w_dot) = base.at(t0);
        for (mode, engaged) in [
            (DeviceMode::Unlocked, false),
            (DeviceMode::Locked, true),
            (DeviceMode::Switched, false),
        ] {
            let d = Device::new(with_mode(mode), t0, &base).unwrap();
            let s = d.state();
            assert_eq!((s.x_a, s.x_c, s.v_a, s.v_c), (w, w, w_dot, w_dot));
            assert_eq!((s.engaged, s.sticking), (engaged, engaged));
            assert_eq!(d.force_on_blade(w, w_dot), 0.0);
            assert_eq!(d.switch_indicator(), 0.0);
            assert!(d.stick_force(w, w_dot).abs() < 1e-9);
            assert_eq!(d.dissipated_energy(), 0.0);
        }
    }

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

    /// The analytical limits are consistent with their equations of motion: the blade force equals both
    /// the spring and damper forces `(k + i omega c)(X - W)` and the inertia `omega^2 m X`; the peak
    /// frequency formula maximizes `|base_excited|`; both transmissibilities tend to 1 at low frequency.
    #[test]
    fn analytic_limits_are_consistent() {
        let p = DeviceParameters::default();
        for omega in [10.0, 400.0, 1500.0] {
            let h = analytic::transmissibility_locked(&p, omega);
            let springs = Complex::new(p.k1 + p.k2, omega * (p.c1 + p.c2)) * (h - 1.0);
            assert!(
                (springs - analytic::blade_force_locked(&p, omega)).norm() < 1e-9 * springs.norm()
            );
            let hc = analytic::transmissibility_unlocked(&p, omega);
            let ha = analytic::actuator_transmissibility_unlocked(&p, omega);
            let springs = Complex::new(p.k1, omega * p.c1) * (hc - 1.0)
                + Complex::new(p.k2, omega * p.c2) * (ha - 1.0);
            assert!(
                (springs - analytic::blade_force_unlocked(&p, omega)).norm()
                    < 1e-9 * springs.norm()
            );
        }
        let (m, k, c) = (1.0, 1.2e5, 10.0);
        let peak = analytic::peak_frequency(m, k, c);
        let at = |omega: f64| analytic::base_excited(m, k, c, omega).norm();
        assert!(at(peak) > at(peak * (1.0 + 1e-4)) && at(peak) > at(peak * (1.0 - 1e-4)));
        assert!((analytic::transmissibility_unlocked(&p, 1e-3).norm() - 1.0).abs() < 1e-9);
        assert!((analytic::transmissibility_locked(&p, 1e-3).norm() - 1.0).abs() < 1e-9);
        assert!((analytic::natural_frequency_locked(&p) / TAU - 216.8).abs() < 0.1);
        assert!((analytic::natural_frequency_unlocked(&p) / TAU - 55.13).abs() < 0.01);
        assert!((analytic::natural_frequency_actuator(&p) / PI / 2.0 - 472.1).abs() < 0.1);
    }

    /// The event log holds what the step reports count.
    #[test]
    fn event_log_matches_the_report() {
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 150.0,
        };
        let mut d = Device::new(DeviceParameters::default(), 0.0, &base).unwrap();
        d.log_events(true);
        let r = d.step(0.0, 0.05, 1e-3, &base).unwrap();
        let events = d.take_events();
        assert_eq!(events.len(), r.events);
        assert_eq!(
            r.events,
            r.engagements + r.disengagements + r.sticks + r.slips
        );
        assert!(events.windows(2).all(|w| w[0].time <= w[1].time));
        assert!(events.iter().all(|e| e.time > 0.0 && e.time < 0.05));
        assert!(d.take_events().is_empty());
        d.log_events(false);
        d.step(0.05, 0.05, 1e-3, &base).unwrap();
        assert!(d.take_events().is_empty());
    }

    /// The default device on a 2e5 N/m, 20 N s/m support, and a 1 mm base motion at 180 Hz.
    fn supported_at_180_hz() -> (DeviceParameters, Harmonic) {
        let p = DeviceParameters {
            support_stiffness: 2e5,
            support_damping: 20.0,
            ..DeviceParameters::default()
        };
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 180.0,
        };
        (p, base)
    }

    /// An unlocked device's actuating mass does not feel the swashplate: moving an external
    /// swashplate as the internal one moves leaves it where the internal device has it, to
    /// rounding, while the swashplate's position is replaced at every point.
    #[test]
    fn unlocked_actuating_mass_ignores_an_external_swashplate() {
        let (supported, base) = supported_at_180_hz();
        let p = DeviceParameters {
            mode: DeviceMode::Unlocked,
            ..supported
        };
        let external = DeviceParameters {
            swashplate: Swashplate::External,
            ..p
        };
        let mut inside = Device::new(p, 0.0, &base).unwrap();
        let mut outside = Device::new(external, 0.0, &base).unwrap();
        let h = 1e-4;
        for k in 0..500 {
            let t = k as f64 * h;
            let s = *inside.state();
            outside
                .set_swashplate(t, [s.x_c, s.v_c, 0.0], base.at(t))
                .unwrap();
            assert_eq!(outside.state().x_c, s.x_c);
            inside.step(t, h, h, &base).unwrap();
            outside.step(t, h, h, &base).unwrap();
            let (a, b) = (inside.state(), outside.state());
            assert!((a.x_a - b.x_a).abs() <= 1e-12 * AMPLITUDE, "{k}");
            assert!(
                (a.v_a - b.v_a).abs() <= 1e-12 * AMPLITUDE * base.omega(),
                "{k}"
            );
        }
    }

    /// The external device coupled to a swashplate integrated beside it, as a co-simulation
    /// does it: each model sees the other's output at the start of the communication step,
    /// held over it (the swashplate, `m_c x'' + c_s x' + k_s x = F`, integrated exactly for
    /// the held force `F`). The largest difference of the swashplate's position from the
    /// internal device's, over its largest `|x_c|`, at communication steps `steps`.
    fn co_simulation_errors(p: DeviceParameters, base: &Harmonic, steps: &[f64]) -> Vec<f64> {
        let stop = 0.05;
        let external = DeviceParameters {
            swashplate: Swashplate::External,
            ..p
        };
        // The swashplate's flow with the force as a constant state: [x, v, F].
        let (m, k, c) = (p.controlled_mass, p.support_stiffness, p.support_damping);
        let a = SMatrix::<f64, 3, 3>::new(0.0, 1.0, 0.0, -k / m, -c / m, 1.0 / m, 0.0, 0.0, 0.0);
        steps
            .iter()
            .map(|&h| {
                let flow = (a * h).exp();
                let n = (stop / h).round() as usize;
                let mut inside = Device::new(p, 0.0, base).unwrap();
                let mut outside = Device::new(external, 0.0, base).unwrap();
                let mut swashplate = SVector::<f64, 3>::new(0.0, base.at(0.0).1, 0.0);
                let (mut error, mut peak) = (0.0f64, 0.0f64);
                let mut last_velocity = swashplate[1];
                for i in 0..n {
                    let t = i as f64 * h;
                    let (w, w_dot) = base.at(t);
                    // Jacobi, as libcosim: both models step from the values at t; the
                    // acceleration by the backward difference of the velocities passed.
                    swashplate[2] = outside.state().force_on_swashplate(&p, w, w_dot);
                    let motion = [
                        swashplate[0],
                        swashplate[1],
                        (swashplate[1] - last_velocity) / h,
                    ];
                    last_velocity = swashplate[1];
                    outside.set_swashplate(t, motion, (w, w_dot)).unwrap();
                    swashplate = flow * swashplate;
                    inside.step(t, h, h, base).unwrap();
                    outside.step(t, h, h, base).unwrap();
                    let (xi, xo) = (inside.state().x_c, swashplate[0]);
                    error = error.max((xi - xo).abs());
                    peak = peak.max(xi.abs());
                }
                error / peak
            })
            .collect()
    }

    /// The external swashplate in a co-simulation with its swashplate reproduces the internal
    /// device: the coupling error is first order in the communication step (each halving from
    /// 100 to 12.5 us must cut it below 0.6 of the last; 0.5 expected) and within 1% of the
    /// swashplate's motion at 12.5 us (180 Hz: omega h = 0.014), in every mode, with the
    /// contact slipping when engaged (40 N). At the default 200 N the switched device falls
    /// into its dwell-timed chatter about `x_c' = 0` here, whose switching pattern any
    /// perturbation reshuffles: its trajectory then matches only to about 2% at every step
    /// (the FMU tests compare its harmonic response instead).
    #[test]
    fn external_swashplate_co_simulation_converges_to_the_internal_one() {
        let (supported, base) = supported_at_180_hz();
        let steps = [1e-4, 5e-5, 2.5e-5, 1.25e-5];
        for (name, mode) in [
            ("unlocked", DeviceMode::Unlocked),
            ("locked, slipping", DeviceMode::Locked),
            ("switched", DeviceMode::Switched),
        ] {
            let p = DeviceParameters {
                mode,
                friction_capacity: 40.0,
                ..supported
            };
            let errors = co_simulation_errors(p, &base, &steps);
            println!(
                "{name}: max |x_c error| / max |x_c| = {:?} at {steps:?} s",
                errors
                    .iter()
                    .map(|e| format!("{e:.2e}"))
                    .collect::<Vec<_>>()
            );
            assert!(errors.windows(2).all(|e| e[1] < 0.6 * e[0]), "{name}");
            assert!(errors[3] < 0.01, "{name}: {:e}", errors[3]);
        }
    }

    /// With an external swashplate the work of the pitch horn and of the swashplate equals the
    /// change of stored energy plus the dissipation, to 1e-9 of the work (exact integration;
    /// the impacts at the swashplate's velocity jumps are booked exactly), in every mode and
    /// with a rigid clamp, under a swashplate moving at another frequency than the horn.
    #[test]
    fn external_swashplate_energy_balance_holds() {
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 130.0,
        };
        let swashplate = Harmonic {
            amplitude: 0.6 * AMPLITUDE,
            frequency: 47.0,
        };
        for (mode, capacity) in [
            (DeviceMode::Unlocked, 200.0),
            (DeviceMode::Locked, 60.0),
            (DeviceMode::Switched, 200.0),
            (DeviceMode::Switched, f64::INFINITY),
        ] {
            let p = DeviceParameters {
                mode,
                friction_capacity: capacity,
                swashplate: Swashplate::External,
                ..DeviceParameters::default()
            };
            let mut d = Device::new(p, 0.0, &base).unwrap();
            let stored_start = d.stored_energy(base.at(0.0).0);
            let h = 2e-4;
            let mut events = 0;
            for k in 0..1000 {
                let t = k as f64 * h;
                let (x, v) = swashplate.at(t);
                let a = -(swashplate.omega() * swashplate.omega()) * x;
                events += d.set_swashplate(t, [x, v, a], base.at(t)).unwrap().events;
                events += d.step(t, h, 1e-4, &base).unwrap().events;
            }
            let s = *d.state();
            let stored = d.stored_energy(base.at(0.2).0) - stored_start;
            let work = s.base_work + s.swashplate_work;
            let imbalance = work - stored - s.friction_dissipation - s.viscous_dissipation;
            println!(
                "{mode:?} F_max {capacity}: horn {:.4e} J, swashplate {:.4e} J, friction {:.4e} J, viscous {:.4e} J, imbalance {:.1e} ({events} events)",
                s.base_work,
                s.swashplate_work,
                s.friction_dissipation,
                s.viscous_dissipation,
                imbalance / work.abs()
            );
            assert!((imbalance / s.viscous_dissipation).abs() < 1e-9);
            assert!(s.swashplate_work != 0.0);
            if mode != DeviceMode::Unlocked {
                assert!(s.friction_dissipation > 0.0 && events > 0);
            }
        }
    }

    /// A rigid clamp stays stuck to an external swashplate through its velocity jumps: the
    /// actuating mass moves with it (same velocity, the offset kept), and the swashplate moves
    /// at the constant acceleration it was given.
    #[test]
    fn rigid_clamp_follows_an_external_swashplate() {
        let p = DeviceParameters {
            mode: DeviceMode::Locked,
            friction_capacity: f64::INFINITY,
            swashplate: Swashplate::External,
            ..DeviceParameters::default()
        };
        let base = Harmonic {
            amplitude: AMPLITUDE,
            frequency: 100.0,
        };
        let swashplate = Harmonic {
            amplitude: 0.5 * AMPLITUDE,
            frequency: 60.0,
        };
        let mut d = Device::new(p, 0.0, &base).unwrap();
        let h = 1e-4;
        for k in 0..200 {
            let t = k as f64 * h;
            let (x, v) = swashplate.at(t);
            let a = -(swashplate.omega() * swashplate.omega()) * x;
            d.set_swashplate(t, [x, v, a], base.at(t)).unwrap();
            let offset = d.state().x_a - d.state().x_c;
            let r = d.step(t, h, h, &base).unwrap();
            let s = d.state();
            assert_eq!(r.events, 0);
            assert!(s.sticking && s.v_a == s.v_c);
            assert!((s.v_c - (v + a * h)).abs() < 1e-15);
            assert!((s.x_a - s.x_c - offset).abs() < 1e-15);
            assert!((s.x_c - (x + v * h + 0.5 * a * h * h)).abs() < 1e-15);
        }
    }
}
