//! The impedance control device in place of the pitch link (theory/time_integration.md §5).
//! Within a substep the device in a fixed contact history is linear in the horn tip's end
//! motion `(w1, w1')`, so its end force is affine, `F = f0 + kw w1 + cw w1'`: three exact device
//! steps from the start state fit it about the predictor, Newton solves the blade with it, then
//! the device is stepped with the converged motion, locating its events; when its force differs
//! from the fit's (an event the fit did not see) the fit is redone about the converged motion and
//! Newton runs again.

use super::integrator::{DeviceStep, Integrator};
use crate::blade::assembly::{DevicePitch, Structure};
use crate::blade::element::Drive;
use crate::blade::{BladeError, BladeInputs, BladeState, DeviceRecord, STANDARD_GRAVITY};
use crate::device::{BaseMotion, Device, DeviceState, Swashplate};
use crate::numerics::hermite;

/// How many times a step refits the device's force model when the device's exact step finds
/// a contact history other than the fit's (an event the fit did not see).
const MAX_DEVICE_REFITS: usize = 2;

/// The device over one substep `[t0, t1]`: where it sits on the blade, its state at `t0` and
/// the horn tip's motion `(w, w')` (m, m/s) there.
#[derive(Clone, Copy, Debug)]
pub(super) struct DeviceSubstep<'a> {
    pub device: &'a DevicePitch,
    pub record: DeviceRecord,
    pub t0: f64,
    pub t1: f64,
    pub start: (f64, f64),
}

/// The horn tip's height over a substep `[t0, t1]` as the device sees it: the cubic Hermite
/// interpolant of its values and rates at the ends (the device interpolates the same way
/// between the ends of its internal steps, so a cut step sees the same cubic).
struct HornBase {
    t0: f64,
    t1: f64,
    start: (f64, f64),
    end: (f64, f64),
}

impl BaseMotion for HornBase {
    fn at(&self, t: f64) -> (f64, f64) {
        let h = self.t1 - self.t0;
        let snap = 1e-12 * h;
        if t <= self.t0 + snap {
            return self.start;
        }
        if t >= self.t1 - snap {
            return self.end;
        }
        hermite::interpolate_ends(self.start, self.end, h, (t - self.t0) / h)
    }
}

/// The device's integrator, which [`Integrator::set_state`] and
/// [`Integrator::start_device`] build with the state's record of the device.
fn engine(device: &mut Option<Device>, time: f64) -> Result<&mut Device, BladeError> {
    match device {
        Some(engine) => Ok(engine),
        None => Err(BladeError::Device {
            time,
            message: "the device's integrator was not started".into(),
        }),
    }
}

impl Integrator {
    /// Checks that `state` fits the structure (its unknowns, the device's state with the
    /// device) and builds the device's integrator on its grid.
    pub fn set_state(&mut self, st: &Structure, state: &BladeState) -> Result<(), BladeError> {
        let n = st.ndof;
        let ok = state.q.len() == n
            && state.qd.len() == n
            && state.qdd.len() == n
            && state.accel_aux.len() == n
            && state
                .anchor
                .as_ref()
                .is_none_or(|a| a.q.len() == n && a.qd.len() == n && a.qdd.len() == n);
        if !ok {
            return Err(BladeError::BadState(format!("expected {n} unknowns")));
        }
        match (st.device(), &state.device) {
            (None, None) => {}
            (Some(device), Some(record)) => {
                let origin = record.grid_origin;
                if self
                    .device
                    .as_ref()
                    .is_none_or(|d| d.grid_origin() != origin)
                {
                    let (engine, _) =
                        Device::start(device.parameters, origin, &|_: f64| (0.0, 0.0))
                            .map_err(|e| BladeError::BadState(e.to_string()))?;
                    self.device = Some(engine);
                }
            }
            _ => {
                return Err(BladeError::BadState(
                    "a pitch-link device state for a blade without one, or none for one with it"
                        .into(),
                ));
            }
        }
        Ok(())
    }

    /// The device's start with the blade's (`state` at its time, controls of `inputs`): moving
    /// with the horn tip and in its static equilibrium with it: the actuating mass where the
    /// tip is (k2 unloaded), the swashplate between the tip and its rest,
    /// `k1 (x_c - w) + k_s x_c = 0`, so the springs carry the static force
    /// `-k1 k_s / (k1 + k_s) w` of the steady start ([`DevicePitch::static_force`]); an external
    /// swashplate where its model has it. Nothing without the device or with its state set.
    pub(super) fn start_device(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        inputs: &BladeInputs,
    ) -> Result<(), BladeError> {
        let (Some(device), None) = (st.device(), &state.device) else {
            return Ok(());
        };
        let p = &device.parameters;
        let controls = st.drive_now(state, inputs).controls;
        let (w, w_dot, _) = device.horn_motion(controls, &state.q, &state.qd);
        let t0 = state.time;
        let (engine, mut start) =
            Device::start(*p, t0, &move |_: f64| (w, w_dot)).map_err(|e| BladeError::Device {
                time: t0,
                message: e.to_string(),
            })?;
        if p.swashplate == Swashplate::External {
            // Where the swashplate's model has it (k1 carries the static force).
            [start.x_c, start.v_c] = inputs.swashplate;
            start.swashplate_velocity_input = start.v_c;
        } else {
            start.x_c = p.k1 * w / (p.k1 + p.support_stiffness);
        }
        state.device = Some(DeviceRecord {
            state: start,
            grid_origin: t0,
            swashplate_input_time: t0,
        });
        self.device = Some(engine);
        Ok(())
    }

    /// An external swashplate's motion from `inputs` at the step's start, with the acceleration
    /// estimated from the velocity's change since the last input (zero at the first step): the
    /// held inputs of the communication step ([`Device::set_swashplate`]). Nothing otherwise.
    pub(super) fn impose_swashplate(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        inputs: &BladeInputs,
    ) -> Result<(), BladeError> {
        let Some(device) = st.device() else {
            return Ok(());
        };
        if device.parameters.swashplate != Swashplate::External || state.device.is_none() {
            return Ok(());
        }
        let drive = st.drive_now(state, inputs);
        let (w, w_dot, _) = device.horn_motion(drive.controls, &state.q, &state.qd);
        let base = (w, w_dot);
        let t = state.time;
        let Some(record) = state.device.as_mut() else {
            return Ok(());
        };
        let [x, v] = inputs.swashplate;
        let (t_last, v_last) = (
            record.swashplate_input_time,
            record.state.swashplate_velocity_input,
        );
        let a = if t > t_last {
            (v - v_last) / (t - t_last)
        } else {
            record.state.swashplate_acceleration
        };
        let engine = engine(&mut self.device, t)?;
        engine
            .set_swashplate(&mut record.state, t, [x, v, a], base)
            .map_err(|e| BladeError::Device {
                time: t,
                message: format!("swashplate.position_input, swashplate.velocity_input: {e}"),
            })?;
        record.swashplate_input_time = t;
        Ok(())
    }

    /// Turns the log of the device's internal steps on (kept until
    /// [`take_device_steps`](Self::take_device_steps)) or off. The steps of a step that fails
    /// stay in it.
    pub fn log_device_steps(&mut self, enabled: bool) {
        self.device_log = enabled.then(|| self.device_log.take().unwrap_or_default());
    }

    /// The device's internal steps since logging was turned on or last taken.
    pub fn take_device_steps(&mut self) -> Vec<DeviceStep> {
        self.device_log
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    }

    /// The device's state and its force on the horn at the end of the substep `sub` with the
    /// horn tip moving from its start to `end` (`(w, w')`, m and m/s); the record of its start
    /// is left as it was (the step runs on a copy).
    fn device_response(
        &mut self,
        sub: &DeviceSubstep,
        end: (f64, f64),
    ) -> Result<(DeviceState, f64), BladeError> {
        self.device_response_with_history(sub, end)
            .map(|(after, force, _)| (after, force))
    }

    /// [`device_response`](Self::device_response) with the step's contact history: its event
    /// counts (engagements, releases, sticks, slips).
    fn device_response_with_history(
        &mut self,
        sub: &DeviceSubstep,
        end: (f64, f64),
    ) -> Result<(DeviceState, f64, [usize; 4]), BladeError> {
        let (t0, t1, start) = (sub.t0, sub.t1, sub.start);
        let solver_step = self.solver.step;
        let mut after = sub.record.state;
        let engine = engine(&mut self.device, t0)?;
        let base = HornBase { t0, t1, start, end };
        let report = engine
            .step(&mut after, t0, t1 - t0, solver_step, &base)
            .map_err(|e| BladeError::Device {
                time: t0,
                message: e.to_string(),
            })?;
        let history = [
            report.engagements,
            report.disengagements,
            report.sticks,
            report.slips,
        ];
        let force = after.force_on_blade(engine.parameters(), end.0, end.1);
        Ok((after, force, history))
    }

    /// The device's end-of-substep force as an affine function of the horn tip's end motion,
    /// `[f0, kw, cw]` (`F = f0 + kw w1 + cw w1'`), about the guess `guess`: in a fixed contact
    /// history the device is linear in the base, so three exact steps give the map.
    pub(super) fn device_fit(
        &mut self,
        sub: &DeviceSubstep,
        guess: (f64, f64),
    ) -> Result<[f64; 3], BladeError> {
        let dw = 1e-6 * sub.device.horn.horn_length;
        let dv = dw / (sub.t1 - sub.t0);
        let (_, f, history) = self.device_response_with_history(sub, guess)?;
        // A contact event that happens on one side of the guess and not on the other makes a
        // one-sided difference the jump over the increment, not a slope: Newton would diverge on
        // it. When the forward step's contact history differs from the guess's, the backward
        // difference is taken too and, where the two disagree, the smaller slope is the contact
        // state's.
        let slope = |me: &mut Self, step: (f64, f64), size: f64| {
            let ahead = (guess.0 + step.0, guess.1 + step.1);
            let (_, forward, seen) = me.device_response_with_history(sub, ahead)?;
            let slope = (forward - f) / size;
            if seen == history {
                return Ok::<f64, BladeError>(slope);
            }
            let behind = (guess.0 - step.0, guess.1 - step.1);
            let (_, backward) = me.device_response(sub, behind)?;
            let back = (f - backward) / size;
            Ok(
                if (slope - back).abs() > 0.5 * slope.abs().max(back.abs()) {
                    if slope.abs() <= back.abs() {
                        slope
                    } else {
                        back
                    }
                } else {
                    slope
                },
            )
        };
        let kw = slope(self, (dw, 0.0), dw)?;
        let cw = slope(self, (0.0, dv), dv)?;
        Ok([f - kw * guess.0 - cw * guess.1, kw, cw])
    }

    /// Whether the iteration matrix's device stiffness (its anchor's fit, `kw + cw gamma' /
    /// beta'` of a substep `dt`) differs from `drive`'s by more than a quarter: modified Newton
    /// contracts by about that ratio in the pitch row, which the device's springs dominate.
    pub(super) fn device_matrix_stale(&self, state: &BladeState, drive: &Drive, dt: f64) -> bool {
        let Some(anchor) = &state.anchor else {
            return true;
        };
        let (bp, gp) = self.coeffs.derivatives(dt);
        let stiffness = |f: [f64; 3]| f[1] + f[2] * gp / bp;
        let (old, new) = (
            stiffness(anchor.drive.device_force),
            stiffness(drive.device_force),
        );
        (new - old).abs() > 0.25 * old.abs().max(new.abs())
    }

    /// After Newton converged with the device's fitted force: steps the device exactly with the
    /// converged horn motion (locating its contact events) and, while its force differs from
    /// the fit's by more than a tenth of the Newton tolerance (an event the fit did not see),
    /// refits about the converged motion and iterates again (at most [`MAX_DEVICE_REFITS`]
    /// times). Returns the device's state at the substep's end and the extra Newton iterations.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn settle_device(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        drive: &mut Drive,
        sub: &DeviceSubstep,
        hh: f64,
        dt: f64,
    ) -> Result<(DeviceState, usize), BladeError> {
        let t1 = sub.t1;
        let mut iterations = 0;
        let mut refits = 0;
        let mut fallback: Option<(Vec<f64>, Vec<f64>, Vec<f64>)> = None;
        let mut last: Option<DeviceState> = None;
        let tol_moment =
            0.1 * self.solver.newton_tolerance * st.sc.m * st.length * STANDARD_GRAVITY * st.length;
        loop {
            // A refit's Newton failed: back to the motion the last fit converged to, whose exact
            // device step is `last`, and keep the step there (the blade felt the fitted force
            // for this one substep, off by the last mismatch).
            let restored = match fallback.take() {
                Some((q, qd, qdd)) => {
                    self.work.q = q;
                    self.work.qd = qd;
                    self.work.qdd = qdd;
                    true
                }
                None => false,
            };
            let (w, w_dot, jet) =
                sub.device
                    .horn_motion(drive.controls, &self.work.q, &self.work.qd);
            let [f0, kw, cw] = drive.device_force;
            let (after, force) = match (restored, last) {
                (true, Some(after)) => (after, f0 + kw * w + cw * w_dot),
                _ => self.device_response(sub, (w, w_dot))?,
            };
            last = Some(after);
            let arm = jet.gradient.iter().fold(0.0f64, |a, g| a.max(g.abs()));
            let mismatch = (force - (f0 + kw * w + cw * w_dot)).abs() * arm;
            if mismatch <= tol_moment || refits == MAX_DEVICE_REFITS || restored {
                if let Some(log) = self.device_log.as_mut() {
                    log.push(DeviceStep {
                        t0: sub.t0,
                        t1,
                        start: sub.start,
                        end: (w, w_dot),
                    });
                }
                return Ok((after, iterations));
            }
            refits += 1;
            self.device_refits += 1;
            let converged = drive.device_force;
            drive.device_force = self.device_fit(sub, (w, w_dot))?;
            if self.device_matrix_stale(state, drive, dt) {
                self.rebuild_at_work(st, state, drive, dt)?;
                state.newton_eta = 1.0;
            }
            let saved = (
                self.work.q.clone(),
                self.work.qd.clone(),
                self.work.qdd.clone(),
            );
            match self.newton(st, state, drive, hh, dt, t1) {
                Ok(k) => iterations += k,
                Err(BladeError::NewtonFailure { .. }) if self.device_fallback => {
                    self.device_fallbacks += 1;
                    drive.device_force = converged;
                    fallback = Some(saved);
                }
                Err(e) => return Err(e),
            }
        }
    }
}
