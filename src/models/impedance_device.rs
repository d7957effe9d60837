//! ImpedanceDevice.fmu: the seed's impedance control device alone (`theory/device.md`), driven
//! by a pitch-horn motion from the inputs or from a built-in harmonic.
//!
//! This file is glue only: the variable table and the mapping of values to
//! [`crate::device`], where the physics lives.

use std::f64::consts::TAU;

use crate::device::{
    BaseMotion, Device, DeviceError, DeviceState, FirstOrderHold, Harmonic, analytic,
};
use crate::fmi::enumeration::Enumeration;
use crate::fmi::logging::Logger;
use crate::fmi::model::{DefaultExperiment, Model, ModelInfo, StepError, Values};
use crate::fmi::serialization::{StateReader, StateWriter};
use crate::fmi::variables::{Kind, Variable};
use crate::fmi_enumeration;
use crate::limits::Limits;
use crate::models::{device_table, limited};

/// `solver.step` of the device: 0.1 us to 0.1 s, the device's exact flow takes any step
/// within it (its internal steps are further bound by its fastest mode).
pub const SOLVER_STEP: Limits = Limits::new(1e-7, 0.1, "s");

fmi_enumeration! {
    /// `excitation.mode`: where the pitch-horn motion comes from.
    pub enum ExcitationMode as "ExcitationMode" {
        Input = "input":
            "The pitch-horn motion comes from base.displacement and base.velocity",
        Harmonic = "harmonic":
            "Built-in pitch-horn motion excitation.amplitude * sin(2 pi excitation.frequency t)",
    }
}

/// Value references (= positions in [`ImpedanceDevice::variables`]): the `device.*` block
/// first, from 0.
pub mod vr {
    use super::device_table;

    pub const MODE: u32 = device_table::MODE;
    pub const ACTUATING_MASS: u32 = device_table::ACTUATING_MASS;
    pub const CONTROLLED_MASS: u32 = device_table::CONTROLLED_MASS;
    pub const K1: u32 = device_table::K1;
    pub const K2: u32 = device_table::K2;
    pub const C1: u32 = device_table::C1;
    pub const C2: u32 = device_table::C2;
    pub const FRICTION_CAPACITY: u32 = device_table::FRICTION_CAPACITY;
    pub const MIN_DWELL: u32 = device_table::MIN_DWELL;
    pub const SUPPORT_STIFFNESS: u32 = device_table::SUPPORT_STIFFNESS;
    pub const SUPPORT_DAMPING: u32 = device_table::SUPPORT_DAMPING;
    pub const EXCITATION_MODE: u32 = 11;
    pub const EXCITATION_AMPLITUDE: u32 = 12;
    pub const EXCITATION_FREQUENCY: u32 = 13;
    pub const SOLVER_STEP: u32 = 14;
    pub const BASE_DISPLACEMENT: u32 = 15;
    pub const BASE_VELOCITY: u32 = 16;
    pub const ACTUATOR_POSITION: u32 = 17;
    pub const ACTUATOR_VELOCITY: u32 = 18;
    pub const SWASHPLATE_POSITION: u32 = 19;
    pub const SWASHPLATE_VELOCITY: u32 = 20;
    pub const FRICTION_FORCE: u32 = 21;
    pub const ENGAGED: u32 = 22;
    pub const SWITCH_INDICATOR: u32 = 23;
    pub const FORCE_ON_BLADE: u32 = 24;
    pub const DISSIPATED_ENERGY: u32 = 25;
    pub const FRICTION_DISSIPATED_ENERGY: u32 = 26;
    pub const PITCH_HORN_DISPLACEMENT: u32 = 27;
    pub const PITCH_HORN_VELOCITY: u32 = 28;
    pub const RESONANCE_UNLOCKED: u32 = 29;
    pub const RESONANCE_LOCKED: u32 = 30;
}

const DOCUMENTATION: &str = r#"
<p>The semi-active impedance control device of Gransden, Ghorashi, Langlois and Nitzsche
(seed paper, "Application of Impedance Control", Eqs. 14-15), which replaces the pitch link of a
rotor blade. An actuating mass <i>m<sub>a</sub></i> on spring <i>k<sub>2</sub></i> and the
controlled mass <i>m<sub>c</sub></i> (the swashplate) on spring <i>k<sub>1</sub></i> both connect
to the pitch-horn point <i>w<sub>bl</sub></i>; a piezo-clamped friction contact of capacity
<i>F<sub>max</sub> = &mu;N</i> couples the two masses:</p>
<pre>
m_a x_a'' + c2 (x_a' - w') + k2 (x_a - w) = -F_f
m_c x_c'' + c1 (x_c' - w') + k1 (x_c - w) + c_s x_c' + k_s x_c = +F_f
</pre>
<p>The support spring and damper <i>k<sub>s</sub></i>, <i>c<sub>s</sub></i> from the
swashplate to the frame (<code>device.support_stiffness</code>,
<code>device.support_damping</code>) are zero by default, as in the seed: the swashplate then
floats on <i>k<sub>1</sub></i>.</p>
<p>Engaged, the contact sticks (the masses move as one) while the force needed is below
<i>F<sub>max</sub></i> and slips with <i>F<sub>f</sub> = F<sub>max</sub></i> otherwise. In
<code>switched</code> mode the state-switch law <i>C = x<sub>c</sub>'(x<sub>a</sub>' -
x<sub>c</sub>')</i> engages the contact when <i>C &lt; 0</i> and releases it when <i>C &gt; 0</i>,
with a minimum dwell time against chattering. Engagement, release, stick and slip are located
inside each communication step. Sources of truth: the project's theory manual
(documentation/theory/device.md) and its check (checks.md §8: the locked and unlocked limits match
the analytical two-body and three-body transmissibility).</p>
<p>In <code>input</code> excitation mode the pitch-horn motion over a communication step is the
first-order hold <i>w(t) = base.displacement + base.velocity (t - t<sub>k</sub>)</i>.</p>
"#;

/// The ImpedanceDevice FMU.
#[derive(Clone, Debug)]
pub struct ImpedanceDevice {
    /// The integrator (parameters, caches, the grid anchored at the start time).
    device: Device,
    /// The device's state, which `device` steps.
    state: DeviceState,
    excitation: Excitation,
    solver_step: f64,
    /// Start time (s): the device's internal steps lie on a grid anchored there.
    start_time: f64,
    /// Time of the last communication point (s).
    time: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Excitation {
    Input,
    Harmonic(Harmonic),
}

impl Excitation {
    /// The pitch-horn motion over the step that starts at `t0`.
    fn base(self, values: &Values, t0: f64) -> Box<dyn BaseMotion> {
        match self {
            Excitation::Input => Box::new(FirstOrderHold {
                t0,
                displacement: values.real(vr::BASE_DISPLACEMENT),
                velocity: values.real(vr::BASE_VELOCITY),
            }),
            Excitation::Harmonic(h) => Box::new(h),
        }
    }
}

impl Model for ImpedanceDevice {
    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "ImpedanceDevice",
            model_name: "ImpedanceDevice",
            description: "Semi-active impedance control device replacing a rotor blade's pitch link (seed Eqs. 14-15)",
            documentation: DOCUMENTATION,
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 2.0,
                step_size: 1e-3,
            },
            log_categories: &[],
        }
    }

    #[rustfmt::skip] // a table: one variable a line
    fn variables() -> Vec<Variable> {
        use Kind::*;
        let inputs = [vr::BASE_DISPLACEMENT, vr::BASE_VELOCITY];
        let mut v = device_table::parameter_variables();
        v.extend(vec![
            Variable::enumeration("excitation.mode", FixedParameter, &ExcitationMode::TYPE, "Source of the pitch-horn motion: inputs or built-in harmonic").start(ExcitationMode::Harmonic.value()),
            limited(Variable::real("excitation.amplitude", FixedParameter, "m", "Amplitude of the built-in harmonic pitch-horn motion").start(1e-3), Harmonic::AMPLITUDE),
            limited(Variable::real("excitation.frequency", FixedParameter, "Hz", "Frequency of the built-in harmonic pitch-horn motion").start(20.0), Harmonic::FREQUENCY),
            limited(Variable::real("solver.step", FixedParameter, "s", "Largest internal solver step, independent of the communication step").start(1e-3), SOLVER_STEP),
            Variable::real("base.displacement", Input, "m", "Pitch-horn point displacement w_bl (used when excitation.mode = input)").start(0.0),
            Variable::real("base.velocity", Input, "m/s", "Pitch-horn point velocity dw_bl/dt (used when excitation.mode = input)").start(0.0),
            Variable::real("actuator.position", Output, "m", "Actuating mass position x_a"),
            Variable::real("actuator.velocity", Output, "m/s", "Actuating mass velocity dx_a/dt"),
            Variable::real("swashplate.position", Output, "m", "Controlled mass (swashplate) position x_c"),
            Variable::real("swashplate.velocity", Output, "m/s", "Controlled mass (swashplate) velocity dx_c/dt"),
            Variable::real("device.friction_force", Output, "N", "Friction force F_f on the controlled mass (seed Eq. 14)"),
            Variable::boolean("device.engaged", Output, "Whether the friction contact is engaged"),
            Variable::real("device.switch_indicator", Output, "m2/s2", "State-switch indicator C = x_c' (x_a' - x_c') (seed Eq. 15)"),
            Variable::real("device.force_on_blade", Output, "N", "Force of the device's springs and dampers on the pitch horn").depends_on(&inputs),
            Variable::real("device.dissipated_energy", Output, "J", "Energy dissipated by friction and the viscous dampers since the start"),
            Variable::real("device.friction_dissipated_energy", Output, "J", "Energy dissipated by friction since the start"),
            Variable::real("pitch_horn.displacement", Output, "m", "Pitch-horn point displacement w_bl the device sees").depends_on(&inputs),
            Variable::real("pitch_horn.velocity", Output, "m/s", "Pitch-horn point velocity the device sees").depends_on(&inputs),
            Variable::real("device.resonance_unlocked", CalculatedParameter, "Hz", "Natural frequency of the swashplate with the contact open, sqrt(k1/m_c)/(2 pi)"),
            Variable::real("device.resonance_locked", CalculatedParameter, "Hz", "Natural frequency with the contact stuck, sqrt((k1+k2)/(m_a+m_c))/(2 pi)"),
        ]);
        v
    }

    fn new(values: &Values, start_time: f64) -> Result<Self, String> {
        let params = device_table::parameters_from(values, 0)?;
        let excitation = match values.enumeration(vr::EXCITATION_MODE) {
            ExcitationMode::Input => Excitation::Input,
            ExcitationMode::Harmonic => {
                let h = Harmonic {
                    amplitude: values.real(vr::EXCITATION_AMPLITUDE),
                    frequency: values.real(vr::EXCITATION_FREQUENCY),
                };
                h.validate().map_err(|e| e.to_string())?;
                Excitation::Harmonic(h)
            }
        };
        let solver_step = values.real(vr::SOLVER_STEP);
        SOLVER_STEP
            .check("solver.step", solver_step)
            .map_err(|e| e.to_string())?;
        let base = excitation.base(values, start_time);
        let (device, state) =
            Device::start(params, start_time, base.as_ref()).map_err(|e| e.to_string())?;
        Ok(ImpedanceDevice {
            device,
            state,
            excitation,
            solver_step,
            start_time,
            time: start_time,
        })
    }

    fn write_outputs(&self, values: &mut Values) {
        let s = &self.state;
        let (w, w_dot) = self.excitation.base(values, self.time).at(self.time);
        let p = self.device.parameters();
        let outputs = [
            (vr::ACTUATOR_POSITION, s.x_a),
            (vr::ACTUATOR_VELOCITY, s.v_a),
            (vr::SWASHPLATE_POSITION, s.x_c),
            (vr::SWASHPLATE_VELOCITY, s.v_c),
            (vr::FRICTION_FORCE, s.friction_force),
            (vr::SWITCH_INDICATOR, s.switch_indicator()),
            (vr::FORCE_ON_BLADE, s.force_on_blade(p, w, w_dot)),
            (vr::DISSIPATED_ENERGY, s.dissipated_energy()),
            (vr::FRICTION_DISSIPATED_ENERGY, s.friction_dissipation),
            (vr::PITCH_HORN_DISPLACEMENT, w),
            (vr::PITCH_HORN_VELOCITY, w_dot),
            (
                vr::RESONANCE_UNLOCKED,
                analytic::natural_frequency_unlocked(p) / TAU,
            ),
            (
                vr::RESONANCE_LOCKED,
                analytic::natural_frequency_locked(p) / TAU,
            ),
        ];
        for (r, v) in outputs {
            values.set_real(r, v);
        }
        values.set_boolean(vr::ENGAGED, s.engaged);
    }

    fn do_step(
        &mut self,
        values: &Values,
        time: f64,
        step: f64,
        log: &mut Logger,
    ) -> Result<(), StepError> {
        let base = self.excitation.base(values, time);
        let log_events = log.enabled("logEvents");
        self.device.log_events(log_events);
        self.device
            .step(&mut self.state, time, step, self.solver_step, base.as_ref())
            .map_err(|e| match e {
                // A shorter communication step passes: the importer may retry (fmi2Discard).
                DeviceError::TooManySteps { .. } => StepError::Discard(e.to_string()),
                _ => StepError::Error(e.to_string()),
            })?;
        if log_events {
            for e in self.device.take_events() {
                log.debug(
                    "logEvents",
                    &format!("t = {:.9} s: {:?}", e.time, e.transition),
                );
            }
        }
        self.time = time + step;
        Ok(())
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64(self.start_time);
        w.f64(self.time);
        save_device_state(&self.state, w);
    }

    fn load(values: &Values, r: &mut StateReader) -> Result<Self, String> {
        let start_time = r.f64()?;
        let time = r.f64()?;
        let mut model = ImpedanceDevice::new(values, start_time)?;
        model.time = time;
        model.state = load_device_state(r)?;
        Ok(model)
    }
}

fn save_device_state(s: &DeviceState, w: &mut StateWriter) {
    w.f64s(&s.to_values());
}

fn load_device_state(r: &mut StateReader) -> Result<DeviceState, String> {
    DeviceState::from_values(&r.f64s(DeviceState::LEN)?)
}
