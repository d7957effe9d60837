//! The generic co-simulation instance: lifecycle, values, stepping and FMU state, for any
//! [`Model`]. Safe Rust; the ABI layer turns C pointers into calls of [`Component`].

use std::any::Any;
use std::sync::Arc;

use super::Status;
use super::logging::Logger;
use super::model::{Model, StepError, Values};
use super::serialization::{self, StateReader, StateWriter};
use super::state_machine::State;
use super::variables::{Causality, Kind, SetPhase, Value, VarType, Variable, number};

/// Why a call did not succeed: the status to return and the message to log.
#[derive(Clone, Debug, PartialEq)]
pub struct Refusal {
    pub status: Status,
    pub message: String,
}

impl Refusal {
    pub fn error(message: impl Into<String>) -> Self {
        Refusal {
            status: Status::Error,
            message: message.into(),
        }
    }

    pub fn discard(message: impl Into<String>) -> Self {
        Refusal {
            status: Status::Discard,
            message: message.into(),
        }
    }
}

pub type Outcome = Result<(), Refusal>;

/// An instance as the ABI layer sees it: object-safe, so that one binary can hold several models.
pub trait Component: Send {
    fn state(&self) -> State;
    fn set_state(&mut self, state: State);
    fn logger(&mut self) -> &mut Logger;
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome;
    fn enter_initialization_mode(&mut self) -> Outcome;
    fn exit_initialization_mode(&mut self) -> Outcome;
    fn terminate(&mut self) -> Outcome;
    fn reset(&mut self) -> Outcome;
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome;
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome;
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Outcome;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome;
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Outcome;
    fn do_step(&mut self, time: f64, step: f64) -> Outcome;
    /// Communication time reached by the last completed step (s).
    fn time(&self) -> f64;
    fn get_fmu_state(&self) -> Box<dyn Any + Send>;
    fn set_fmu_state(&mut self, snapshot: &(dyn Any + Send)) -> Outcome;
    fn serialize_fmu_state(&self, snapshot: &(dyn Any + Send)) -> Result<Vec<u8>, Refusal>;
    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Refusal>;
}

/// A saved FMU state (what `fmi2GetFMUstate` hands out).
#[derive(Clone)]
struct Snapshot<M> {
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    model: Option<M>,
}

/// One instance of model `M`.
pub struct Instance<M: Model> {
    guid: String,
    /// The variable table, shared by every instance of the same registry entry.
    vars: Arc<[Variable]>,
    logger: Logger,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    /// Built when parameters are final (exit of initialization), or earlier on demand to
    /// compute initial outputs; dropped when a parameter or an input changes before the exit
    /// of initialization.
    model: Option<M>,
    /// Outputs must be recomputed before the next get (an input changed or a step was taken).
    outputs_stale: bool,
}

impl<M: Model> Instance<M> {
    /// A new instance whose values start from `vars`: [`Model::variables`], or a variant's
    /// table (the same variables with other start values, see [`super::variant`]).
    pub fn new(guid: String, vars: Arc<[Variable]>, logger: Logger) -> Self {
        let values = Values::from_table(&vars);
        let start_time = M::info().default_experiment.start_time;
        Instance {
            guid,
            vars,
            logger,
            state: State::Instantiated,
            time: start_time,
            start_time,
            stop_time: None,
            values,
            model: None,
            outputs_stale: true,
        }
    }

    /// The values as the model sees them (tests).
    pub fn values(&self) -> &Values {
        &self.values
    }

    fn variable(&self, vr: u32) -> Result<&Variable, Refusal> {
        self.vars.get(vr as usize).ok_or_else(|| {
            Refusal::error(format!(
                "value reference {vr} does not exist (this FMU has 0..{})",
                self.vars.len().saturating_sub(1)
            ))
        })
    }

    /// Builds the model from the current values if it is not built yet.
    fn ensure_model(&mut self) -> Outcome {
        if self.model.is_none() {
            let model = M::new(&self.values, self.start_time).map_err(Refusal::error)?;
            self.model = Some(model);
            self.outputs_stale = true;
        }
        Ok(())
    }

    /// Makes the outputs current before a get.
    fn refresh_outputs(&mut self) -> Outcome {
        self.ensure_model()?;
        if self.outputs_stale {
            if let Some(model) = &self.model {
                model.write_outputs(&mut self.values);
            }
            self.outputs_stale = false;
        }
        Ok(())
    }

    fn get<T>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        extract: impl Fn(&VarType, Value) -> Option<T>,
        type_name: &str,
    ) -> Outcome {
        check_lengths(vrs.len(), out.len())?;
        self.refresh_outputs()?;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let var = self.variable(*vr)?;
            *slot = extract(&var.ty, self.values.get(*vr)).ok_or_else(|| {
                Refusal::error(format!(
                    "{} (value reference {vr}) is not {type_name}",
                    var.name
                ))
            })?;
        }
        Ok(())
    }

    fn set(&mut self, vrs: &[u32], values: &[Value], type_name: &str) -> Outcome {
        check_lengths(vrs.len(), values.len())?;
        let phase = match self.state {
            State::Instantiated | State::InitializationMode => SetPhase::BeforeInit,
            _ => SetPhase::Stepping,
        };
        // Check all before applying any, so that a refused call changes nothing.
        for (vr, value) in vrs.iter().zip(values) {
            let var = self.variable(*vr)?;
            let type_ok = matches!(
                (&var.ty, value),
                (VarType::Real { .. }, Value::Real(_))
                    | (
                        VarType::Integer { .. } | VarType::Enumeration(_),
                        Value::Integer(_)
                    )
                    | (VarType::Boolean, Value::Boolean(_))
            );
            if !type_ok {
                return Err(Refusal::error(format!(
                    "{} (value reference {vr}) is not {type_name}",
                    var.name
                )));
            }
            if !var.settable(phase) {
                return Err(Refusal::error(match (var.kind, phase) {
                    (Kind::FixedParameter, SetPhase::Stepping) => format!(
                        "{} is a fixed parameter: it can be set only before fmi2ExitInitializationMode",
                        var.name
                    ),
                    _ => format!(
                        "{} is {} and cannot be set by the importer",
                        var.name,
                        var.causality().as_str()
                    ),
                }));
            }
            var.check(*value).map_err(Refusal::error)?;
        }
        let mut changed = false;
        for (vr, value) in vrs.iter().zip(values) {
            if self.values.get(*vr) != *value {
                changed = true;
                self.values.set(*vr, *value);
            }
        }
        self.outputs_stale = true;
        if phase == SetPhase::BeforeInit {
            // Model::new reads the inputs too (a steady start is the equilibrium at the start's
            // rotor speed, controls and an external swashplate's height): a model built early
            // for a get is stale after either. libcosim sets inputs in initialization mode after
            // a get.
            if changed {
                self.model = None;
            }
        } else if let Some(model) = &mut self.model {
            model.values_changed(&self.values).map_err(Refusal::error)?;
        }
        Ok(())
    }

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self.values.clone(),
            model: self.model.clone(),
        }
    }

    fn write_snapshot(&self, s: &Snapshot<M>) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.u32(u32::from(s.state.to_byte()));
        w.f64(s.time);
        w.f64(s.start_time);
        w.bool(s.stop_time.is_some());
        w.f64(s.stop_time.unwrap_or(0.0));
        w.u32(s.values.len() as u32);
        for v in s.values.as_slice() {
            match v {
                Value::Real(x) => {
                    w.u32(0);
                    w.f64(*x);
                }
                Value::Integer(i) => {
                    w.u32(1);
                    w.i32(*i);
                }
                Value::Boolean(b) => {
                    w.u32(2);
                    w.bool(*b);
                }
            }
        }
        w.bool(s.model.is_some());
        if let Some(m) = &s.model {
            m.save(&mut w);
        }
        serialization::frame(&self.guid, &w.into_payload())
    }

    fn read_snapshot(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let payload = serialization::unframe(&self.guid, bytes)?;
        let mut r = StateReader::new(payload);
        let state = u8::try_from(r.u32()?)
            .ok()
            .and_then(State::from_byte)
            .ok_or("serialized FMU state holds an unknown instance state")?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let has_stop = r.bool()?;
        let stop = r.f64()?;
        check_times(
            time,
            start_time,
            has_stop.then_some(stop),
            M::info().default_experiment.step_size,
        )?;
        let n = r.u32()? as usize;
        if n != self.vars.len() {
            return Err(format!(
                "serialized FMU state has {n} variables; this model has {}",
                self.vars.len()
            ));
        }
        let mut values = Vec::with_capacity(n);
        for var in self.vars.iter() {
            let v = match r.u32()? {
                0 => Value::Real(r.f64()?),
                1 => Value::Integer(r.i32()?),
                2 => Value::Boolean(r.bool()?),
                t => return Err(format!("serialized FMU state holds value tag {t}")),
            };
            if std::mem::discriminant(&v) != std::mem::discriminant(&var.zero()) {
                return Err(format!(
                    "serialized FMU state holds a value of another type for {}",
                    var.name
                ));
            }
            // Content as well as framing: what a set would refuse, a state may not bring in.
            // Every Enumeration must be an item; parameters and inputs within their ranges.
            let settable = matches!(var.causality(), Causality::Parameter | Causality::Input);
            if settable || matches!(var.ty, VarType::Enumeration(_)) {
                var.check(v)
                    .map_err(|e| format!("serialized FMU state refused: {e}"))?;
            }
            values.push(v);
        }
        let values = Values::from_vec(values);
        let model = if r.bool()? {
            Some(M::load(&values, &mut r)?)
        } else {
            None
        };
        r.finish()?;
        Ok(Snapshot {
            state,
            time,
            start_time,
            stop_time: has_stop.then_some(stop),
            values,
            model,
        })
    }
}

/// The times of a serialized state: finite, `start <= time <= stop`, and a time from which the
/// model's default communication step still advances (not, e.g., 1e300 s).
fn check_times(time: f64, start: f64, stop: Option<f64>, step: f64) -> Result<(), String> {
    let refuse = |what: String| Err(format!("serialized FMU state refused: {what}"));
    if !(time.is_finite() && start.is_finite()) {
        return refuse(format!(
            "time = {time} s, startTime = {start} s must be finite"
        ));
    }
    if time < start - time_tolerance(start) {
        return refuse(format!(
            "time = {} s is before startTime = {} s",
            number(time),
            number(start)
        ));
    }
    if let Some(stop) = stop
        && !(stop.is_finite() && stop >= time - time_tolerance(time))
    {
        return refuse(format!(
            "stopTime = {} s is before time = {} s",
            number(stop),
            number(time)
        ));
    }
    if time + step == time {
        return refuse(format!(
            "time = {} s: a step of {} s no longer advances it",
            number(time),
            number(step)
        ));
    }
    Ok(())
}

fn check_lengths(nvr: usize, nvalues: usize) -> Outcome {
    if nvr != nvalues {
        return Err(Refusal::error(format!(
            "{nvr} value references but {nvalues} values"
        )));
    }
    Ok(())
}

/// How far the importer's communication point may be from the instance's time: libcosim keeps
/// time in integer nanoseconds, so its points carry rounding of that order.
fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

impl<M: Model> Component for Instance<M> {
    fn state(&self) -> State {
        self.state
    }

    fn set_state(&mut self, state: State) {
        self.state = state;
    }

    fn logger(&mut self) -> &mut Logger {
        &mut self.logger
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome {
        if !start_time.is_finite() {
            return Err(Refusal::error(format!(
                "startTime = {start_time} is not finite"
            )));
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return Err(Refusal::error(format!(
                "stopTime = {stop} must be finite and >= startTime = {start_time}"
            )));
        }
        self.start_time = start_time;
        self.time = start_time;
        self.stop_time = stop_time;
        self.model = None;
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> Outcome {
        self.state = State::InitializationMode;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> Outcome {
        self.ensure_model()?;
        self.state = State::StepComplete;
        Ok(())
    }

    fn terminate(&mut self) -> Outcome {
        self.state = State::Terminated;
        Ok(())
    }

    fn reset(&mut self) -> Outcome {
        let logger = std::mem::replace(&mut self.logger, Logger::silent());
        let vars = Arc::clone(&self.vars);
        *self = Instance::new(std::mem::take(&mut self.guid), vars, logger);
        Ok(())
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.get(
            vrs,
            out,
            |ty, v| match (ty, v) {
                (VarType::Real { .. }, Value::Real(x)) => Some(x),
                _ => None,
            },
            "a Real",
        )
    }

    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.get(
            vrs,
            out,
            |ty, v| match (ty, v) {
                (VarType::Integer { .. } | VarType::Enumeration(_), Value::Integer(x)) => Some(x),
                _ => None,
            },
            "an Integer or Enumeration",
        )
    }

    fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Outcome {
        self.get(
            vrs,
            out,
            |ty, v| match (ty, v) {
                (VarType::Boolean, Value::Boolean(x)) => Some(x),
                _ => None,
            },
            "a Boolean",
        )
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        let v: Vec<Value> = values.iter().map(|x| Value::Real(*x)).collect();
        self.set(vrs, &v, "a Real")
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        let v: Vec<Value> = values.iter().map(|x| Value::Integer(*x)).collect();
        self.set(vrs, &v, "an Integer or Enumeration")
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Outcome {
        let v: Vec<Value> = values.iter().map(|x| Value::Boolean(*x)).collect();
        self.set(vrs, &v, "a Boolean")
    }

    fn do_step(&mut self, time: f64, step: f64) -> Outcome {
        if !(step.is_finite() && step > 0.0) {
            return Err(Refusal::error(format!(
                "communicationStepSize = {step} s; allowed: > 0 s"
            )));
        }
        if !time.is_finite() || (time - self.time).abs() > time_tolerance(self.time) {
            return Err(Refusal::error(format!(
                "currentCommunicationPoint = {time} s, but the FMU is at {} s",
                self.time
            )));
        }
        if let Some(stop) = self.stop_time
            && time + step > stop + time_tolerance(stop)
        {
            return Err(Refusal::error(format!(
                "the step from {time} s by {step} s passes stopTime = {stop} s"
            )));
        }
        let model = self
            .model
            .as_mut()
            .expect("a model exists in stepComplete: built at exit of initialization");
        match model.do_step(&self.values, time, step, &mut self.logger) {
            Ok(()) => {
                self.time = time + step;
                self.outputs_stale = true;
                Ok(())
            }
            Err(StepError::Discard(m)) => {
                self.state = State::StepFailed;
                Err(Refusal::discard(m))
            }
            Err(StepError::Error(m)) => Err(Refusal::error(m)),
        }
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn get_fmu_state(&self) -> Box<dyn Any + Send> {
        Box::new(self.snapshot())
    }

    fn set_fmu_state(&mut self, snapshot: &(dyn Any + Send)) -> Outcome {
        let s = downcast::<M>(snapshot)?;
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.values = s.values.clone();
        self.model = s.model.clone();
        self.outputs_stale = true;
        Ok(())
    }

    fn serialize_fmu_state(&self, snapshot: &(dyn Any + Send)) -> Result<Vec<u8>, Refusal> {
        Ok(self.write_snapshot(downcast::<M>(snapshot)?))
    }

    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Refusal> {
        let s = self.read_snapshot(bytes).map_err(Refusal::error)?;
        Ok(Box::new(s))
    }
}

fn downcast<M: Model>(snapshot: &(dyn Any + Send)) -> Result<&Snapshot<M>, Refusal> {
    snapshot
        .downcast_ref::<Snapshot<M>>()
        .ok_or_else(|| Refusal::error("the FMU state was made by an instance of another model"))
}
