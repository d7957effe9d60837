//! The integrator (theory/time_integration.md §4): a communication step `[t0, t0 + H]` on the
//! grid of `ceil(H / solver.step)` equal substeps with the inputs held, each grid interval in
//! controlled steps ([`step_control`](super::step_control)): one step to the grid point when its
//! error estimate is within `solver.tolerance`, else shorter ones (and shorter after a Newton
//! failure) down to `solver.min_step`, the grid point hit exactly; a substep whose Newton fails
//! is halved (a few times) first; the spin-up schedule's end is a breakpoint. The top of the
//! solver: `step` -> `controlled_to` (the step-size control) -> `advance_across` (the
//! breakpoint) -> `advance` (halving) -> `substep` (one generalized-alpha step by
//! [`newton`](super::newton), with the device by [`device_coupling`](super::device_coupling));
//! the scratch it works in is [`Integrator`]'s (`integrator.rs`).

// Loops over several parallel per-unknown vectors read clearer with an index.
#![allow(clippy::needless_range_loop)]

use super::device_coupling::DeviceSubstep;
use super::integrator::Integrator;
use super::newton::{DT_REUSE_TOLERANCE, REBUILD_CONTRACTION};
use super::step_control;
use crate::blade::assembly::Structure;
use crate::blade::config::invalid;
use crate::blade::element::Drive;
use crate::blade::kinematics::RotorSpeed;
use crate::blade::{BladeError, BladeInputs, BladeState, DeviceRecord};
use crate::numerics::CLOCK_ROUNDING;

/// How many times a failing substep may be halved before the failure is reported.
const MAX_SPLITS: usize = 5;
/// A substep ending this close to the spin-up schedule's end (as a fraction of `solver.step`)
/// ends at it (so that no sliver of a substep is left).
const BREAKPOINT_SNAP: f64 = 1e-6;
/// A step within this fraction of the distance to the next grid point ends at it (the grid's
/// spacing and the distance differ by the rounding of the communication points).
const STEP_SNAP: f64 = 1e-9;

/// The fraction of `length` (s) below which two times near `t` (s) are one: `STEP_SNAP`, or the
/// clock's rounding at `t` where that is larger.
fn snap_fraction(t: f64, length: f64) -> f64 {
    STEP_SNAP.max(CLOCK_ROUNDING * t.abs() / length)
}

/// What one [`BladeModel::step`](crate::blade::BladeModel::step) did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepReport {
    /// Accepted substeps (controlled steps; a step across the spin-up's end counts once).
    pub substeps: usize,
    /// Substeps rejected by the step-size control: on the error estimate or because Newton
    /// failed even halved (`halvings`).
    pub rejected: usize,
    /// Substeps that had to be halved for Newton to converge.
    pub halvings: usize,
    pub newton_iterations: usize,
    pub tangent_refreshes: usize,
    /// Refits of the device's force model (a contact event moved it within a substep).
    pub device_refits: usize,
    /// Substeps kept at the motion of the last converged fit because a refit's Newton failed
    /// (the blade felt the fitted device force there, off by the refit's mismatch).
    pub device_fallbacks: usize,
}

impl Integrator {
    /// Advances from `t0` (the state's time) to `t0 + h` on the grid of equal substeps of at
    /// most `solver.step`, each in controlled steps, with the inputs held. On error the state
    /// is left at `t0`.
    pub fn step(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        last: &mut BladeInputs,
        t0: f64,
        h: f64,
        inputs: &BladeInputs,
    ) -> Result<StepReport, BladeError> {
        let tol_t = 1e-9 * (1.0 + t0.abs()).max(self.solver.step);
        if (t0 - state.time).abs() > tol_t.max(1e-9) {
            return Err(BladeError::TimeMismatch {
                expected: state.time,
                got: t0,
            });
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(invalid("communication step", h, "finite and > 0"));
        }
        self.apply_inputs(st, state, last, inputs)?;
        let slack = snap_fraction(t0 + h, self.solver.step);
        let n_sub = ((h / self.solver.step) - slack).ceil().max(1.0) as usize;
        let dt = h / n_sub as f64;
        self.backup.clone_from(state);
        if let Err(e) = self.impose_swashplate(st, state, inputs) {
            std::mem::swap(state, &mut self.backup);
            return Err(e);
        }
        let mut report = StepReport::default();
        let start_refreshes = self.refreshes;
        let start_halvings = self.halvings;
        let start_refits = self.device_refits;
        let start_fallbacks = self.device_fallbacks;
        let breakpoint = schedule_breakpoint(inputs);
        // The controlled step, at most the grid's `dt`; each communication step starts at `dt`
        // (the inputs may have jumped), so that the steps are a function of the state.
        let mut h_next = dt;
        for i in 0..n_sub {
            let grid = if i + 1 == n_sub {
                t0 + h
            } else {
                t0 + (i + 1) as f64 * dt
            };
            if let Err(e) = self.controlled_to(
                st,
                state,
                inputs,
                grid,
                t0,
                breakpoint,
                &mut h_next,
                &mut report,
            ) {
                std::mem::swap(state, &mut self.backup);
                return Err(e);
            }
        }
        report.tangent_refreshes = self.refreshes - start_refreshes;
        report.halvings = self.halvings - start_halvings;
        report.device_refits = self.device_refits - start_refits;
        report.device_fallbacks = self.device_fallbacks - start_fallbacks;
        Ok(report)
    }

    /// Advances from the state's time to the grid point `grid` in controlled steps: the step
    /// `h_next` (at most the grid's spacing), shrunk on a rejection (error estimate above the
    /// tolerance, or Newton failing even halved) and grown back after accepted steps; the
    /// remainder to the grid point is split evenly so that it is hit exactly. With no rejection
    /// and no estimate above `SAFETY^3` this is one step to `grid`.
    #[allow(clippy::too_many_arguments)]
    fn controlled_to(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        inputs: &BladeInputs,
        grid: f64,
        t_start: f64,
        breakpoint: Option<f64>,
        h_next: &mut f64,
        report: &mut StepReport,
    ) -> Result<(), BladeError> {
        let h_max = self.solver.step.max(grid - state.time);
        let h_min = self.solver.min_step;
        loop {
            let ta = state.time;
            let remaining = grid - ta;
            // The rest of the grid interval in equal steps of at most `h_next`.
            let t1 = if remaining <= *h_next * (1.0 + snap_fraction(grid, *h_next)) {
                grid
            } else {
                ta + remaining / (remaining / *h_next).ceil()
            };
            let h_try = t1 - ta;
            self.retry.clone_from(state);
            let log_len = self.device_log.as_ref().map_or(0, Vec::len);
            self.step_error = 0.0;
            let err = match self.advance_across(st, state, inputs, t1, t_start, breakpoint) {
                Ok(k) => {
                    report.newton_iterations += k;
                    self.step_error
                }
                Err(
                    e @ (BladeError::NewtonFailure { .. }
                    | BladeError::NonFinite { .. }
                    | BladeError::Singular { .. }),
                ) => {
                    if h_try <= h_min * (1.0 + STEP_SNAP) {
                        return Err(BladeError::StepTooSmall {
                            time: ta,
                            step: h_try,
                            cause: Box::new(e),
                        });
                    }
                    f64::INFINITY
                }
                Err(e) => return Err(e),
            };
            if err <= 1.0 || h_try <= h_min * (1.0 + STEP_SNAP) {
                // Accepted (at the smallest step even above the tolerance).
                report.substeps += 1;
                *h_next = step_control::next_step(h_try, err).min(h_max);
                if t1 == grid {
                    return Ok(());
                }
                continue;
            }
            // Rejected: back to the substep's start and retry shorter.
            std::mem::swap(state, &mut self.retry);
            if let Some(log) = &mut self.device_log {
                log.truncate(log_len);
            }
            report.rejected += 1;
            let shrunk = if err.is_finite() {
                step_control::next_step(h_try, err)
            } else {
                step_control::FAILURE_FACTOR * h_try
            };
            *h_next = shrunk.max(h_min);
        }
    }

    /// Advances from the state's time to `t1`, located at the schedule's `breakpoint`: a
    /// substep across it is split there; the substep ending at it (to a few ulps of the
    /// communication points, `BREAKPOINT_SNAP` of the solver step) sees the angular
    /// acceleration's left limit and is followed by the acceleration jump (as for an input
    /// change), so which step removes the Euler load does not depend on the round-off of the
    /// communication points, and the kink costs no order of accuracy.
    #[allow(clippy::too_many_arguments)]
    fn advance_across(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        inputs: &BladeInputs,
        t1: f64,
        t_start: f64,
        breakpoint: Option<f64>,
    ) -> Result<usize, BladeError> {
        let ta = state.time;
        let Some(tb) = breakpoint else {
            return self.advance(st, state, inputs, t1, t1 - ta, t_start, 0, false);
        };
        let snap = BREAKPOINT_SNAP * self.solver.step;
        if t1 < tb - snap || ta >= tb - snap {
            // Entirely before (left limit at the end too) or after the breakpoint.
            return self.advance(st, state, inputs, t1, t1 - ta, t_start, 0, false);
        }
        let mut k = 0;
        let at_end = t1 <= tb + snap;
        let t_mid = if at_end { t1 } else { tb };
        k += self.advance(st, state, inputs, t_mid, t_mid - ta, t_start, 0, true)?;
        // The right limit: past the schedule's end the angular acceleration is zero.
        let (w, _) = inputs.rotor.speed(state.time, t_start);
        let drive = st.drive_at(state, inputs, state.azimuth, w, 0.0, state.inflow);
        self.acceleration_jump(st, state, drive)?;
        if !at_end {
            k += self.advance(st, state, inputs, t1, t1 - tb, t_start, 0, false)?;
        }
        Ok(k)
    }

    /// Takes new inputs at a communication point. When they change the loads or the hub
    /// motion at the current time, the acceleration jumps: `q''` (and the generalized-alpha
    /// variable `a` with it) is shifted by `M0^-1` times the new imbalance, so that a load step
    /// costs no order of accuracy (`M0`: the constant mass matrix of the undeformed blade).
    fn apply_inputs(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        last: &mut BladeInputs,
        inputs: &BladeInputs,
    ) -> Result<(), BladeError> {
        let old_drive = st.drive_now(state, last);
        let new_drive = st.drive_now(state, inputs);
        let changed = inputs.loads != last.loads || old_drive != new_drive;
        *last = *inputs;
        if !changed {
            return Ok(());
        }
        st.external_forces(&inputs.loads, &mut self.f_ext);
        self.acceleration_jump(st, state, new_drive)
    }

    /// Shifts `q''` (and `a` with it) by `M0^-1` times the imbalance of the equation of motion
    /// at the state with the drive `new_drive` and the loads in `f_ext`.
    fn acceleration_jump(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        new_drive: Drive,
    ) -> Result<(), BladeError> {
        // The convergence rate is not known across a jump.
        state.newton_eta = 1.0;
        let n = st.ndof;
        let hh = st.hh_factor(state.azimuth);
        let w = &mut self.work;
        let s = state;
        // f is linear in q'': a fixed-point iteration on M0 converges at the (small) rate
        // |I - M0^-1 M(q)|.
        for _ in 0..6 {
            st.forces(&new_drive, &s.q, &s.qd, &s.qdd, &mut w.r);
            for i in 0..n {
                w.r[i] = if st.fixed[i] {
                    0.0
                } else {
                    st.external_row(&self.f_ext, hh, i) - w.r[i]
                };
            }
            self.mass0.solve(&mut w.r);
            if w.r.iter().any(|v| !v.is_finite()) {
                return Err(BladeError::NonFinite { time: s.time });
            }
            let mut big: f64 = 0.0;
            let mut change: f64 = 0.0;
            for i in 0..n {
                s.qdd[i] += w.r[i];
                s.accel_aux[i] += w.r[i];
                big = big.max(s.qdd[i].abs());
                change = change.max(w.r[i].abs());
            }
            if change <= 1e-12 * big {
                break;
            }
        }
        Ok(())
    }

    /// One substep to `t1`; if Newton fails even with a fresh matrix, the substep is split in
    /// two halves (recursively, a few times) before the failure is reported.
    #[allow(clippy::too_many_arguments)]
    fn advance(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        inputs: &BladeInputs,
        t1: f64,
        dt: f64,
        t_start: f64,
        depth: usize,
        left_limit: bool,
    ) -> Result<usize, BladeError> {
        match self.substep(st, state, inputs, t1, dt, t_start, left_limit) {
            Ok(k) => Ok(k),
            Err(
                e @ (BladeError::NewtonFailure { .. }
                | BladeError::NonFinite { .. }
                | BladeError::Singular { .. }),
            ) if depth < MAX_SPLITS => {
                let _ = e;
                self.halvings += 1;
                let t_mid = state.time + 0.5 * dt;
                let k1 = self.advance(
                    st,
                    state,
                    inputs,
                    t_mid,
                    0.5 * dt,
                    t_start,
                    depth + 1,
                    false,
                )?;
                let k2 = self.advance(
                    st,
                    state,
                    inputs,
                    t1,
                    0.5 * dt,
                    t_start,
                    depth + 1,
                    left_limit,
                )?;
                Ok(k1 + k2)
            }
            Err(BladeError::NewtonFailure { .. })
                if st.device().is_some() && !self.device_fallback =>
            {
                // Halved as far as allowed: let the device's refits keep the substep at the last
                // converged fit instead of failing it (see `settle_device`).
                self.device_fallback = true;
                let r = self.substep(st, state, inputs, t1, dt, t_start, left_limit);
                self.device_fallback = false;
                r
            }
            Err(e) => Err(e),
        }
    }

    /// One substep to `t1`; `left_limit`: it ends at the schedule's breakpoint, where the
    /// angular acceleration takes its value from before.
    #[allow(clippy::too_many_arguments)]
    fn substep(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        inputs: &BladeInputs,
        t1: f64,
        dt: f64,
        t_start: f64,
        left_limit: bool,
    ) -> Result<usize, BladeError> {
        let (w1, mut wd1) = inputs.rotor.speed(t1, t_start);
        if let (true, RotorSpeed::Schedule(s)) = (left_limit, inputs.rotor) {
            wd1 = s.acceleration;
        }
        let psi1 = match inputs.rotor {
            RotorSpeed::Schedule(s) => s.at(t1).0,
            RotorSpeed::Input { .. } => {
                let (w0, _) = inputs.rotor.speed(state.time, t_start);
                state.azimuth + 0.5 * dt * (w0 + w1)
            }
        };
        let lambda1 = self.next_inflow(st, state, inputs, dt, t_start);
        let mut drive = st.drive_at(state, inputs, psi1, w1, wd1, lambda1);
        // The horn tip's motion relative to the swashplate's rest at the substep's start, with
        // the rest of the start's control pitch (so that it continues the last substep's end).
        let device = match (st.device(), state.device) {
            (Some(device), Some(record)) => {
                let (w0, wd0) = inputs.rotor.speed(state.time, t_start);
                let c = inputs.control_pitch(state.azimuth, w0, wd0);
                let (w, w_dot, _) = device.horn_motion(c, &state.q, &state.qd);
                Some(DeviceSubstep {
                    device,
                    record,
                    t0: state.time,
                    t1,
                    start: (w, w_dot),
                })
            }
            (None, _) => None,
            (Some(_), None) => {
                return Err(BladeError::BadState("no state of the device".into()));
            }
        };
        let hh = st.hh_factor(psi1);

        let mut refreshed_here = false;
        let needs_refresh = match &state.anchor {
            None => true,
            Some(a) => {
                // Relative: step lengths that differ by rounding (t = k h, integer
                // nanoseconds, a large absolute time) reuse the matrix; a function of the state
                // and the step only.
                (a.dt - dt).abs()
                    > DT_REUSE_TOLERANCE.max(CLOCK_ROUNDING * state.time.abs() / dt) * dt
                    || state.newton_theta > REBUILD_CONTRACTION
                    || self.speed_drift(st, &a.drive, &drive, dt) > self.solver.tangent_refresh
            }
        };
        for attempt in 0..2 {
            let w = &mut self.work;
            self.coeffs
                .predict(dt, state, &mut w.q, &mut w.qd, &mut w.qdd);
            if let Some(sub) = &device {
                // The device's force as an affine function of the horn's end motion, fitted
                // about the predictor's.
                let (w, w_dot, _) =
                    sub.device
                        .horn_motion(drive.controls, &self.work.q, &self.work.qd);
                drive.device_force = self.device_fit(sub, (w, w_dot))?;
            }
            // A device whose one-step stiffness moved (its contact state changed) makes the
            // iteration matrix's pitch row wrong by the ratio, which diverges beyond two.
            let stale = device.is_some() && self.device_matrix_stale(state, &drive, dt);
            if ((needs_refresh || stale) && attempt == 0) || attempt == 1 {
                self.rebuild_at_work(st, state, &drive, dt)?;
                refreshed_here = true;
                state.newton_eta = 1.0;
            } else if self.iteration_anchor != state.anchor {
                // A restored state: rebuild exactly the matrix its run was using.
                let anchor = state.anchor.clone().expect("anchor present");
                self.build_iteration(st, state.time, &anchor)?;
            }
            match self.newton(st, state, &drive, hh, dt, t1) {
                Ok(k) => {
                    let k = match &device {
                        Some(sub) => {
                            let (after, extra) =
                                self.settle_device(st, state, &mut drive, sub, hh, dt)?;
                            state.device = Some(DeviceRecord {
                                state: after,
                                ..sub.record
                            });
                            k + extra
                        }
                        None => k,
                    };
                    self.step_error = self.step_error.max(self.local_error(st, state, dt));
                    let w = &self.work;
                    self.coeffs.accept(state, &w.q, &w.qd, &w.qdd);
                    state.time = t1;
                    state.azimuth = psi1;
                    state.inflow = lambda1;
                    return Ok(k);
                }
                Err(e) => {
                    if attempt == 1 || refreshed_here {
                        return Err(e);
                    }
                }
            }
        }
        unreachable!("the second attempt returns")
    }

    /// The inflow ratio at the end of a substep of `dt` from the state: the dynamic inflow
    /// `tau lambda' = lambda_mom - lambda` integrated exponentially with the momentum inflow
    /// of the blade's motion at the start of the substep (quasi-steady when `tau = 0`).
    fn next_inflow(
        &self,
        st: &Structure,
        state: &BladeState,
        inputs: &BladeInputs,
        dt: f64,
        t_start: f64,
    ) -> f64 {
        let Some(p) = &st.aero else {
            return 0.0;
        };
        let (w, wd) = inputs.rotor.speed(state.time, t_start);
        let drive = st.drive_at(state, inputs, state.azimuth, w, wd, state.inflow);
        let target = st.momentum_inflow(&drive, &state.q, &state.qd);
        let tau = p.inflow_time_constant;
        if tau > 0.0 {
            target + (state.inflow - target) * (-dt / tau).exp()
        } else {
            target
        }
    }
}

/// The end of the spin-up schedule (where the angular acceleration drops to zero), if the
/// rotor speed follows it.
fn schedule_breakpoint(inputs: &BladeInputs) -> Option<f64> {
    match inputs.rotor {
        RotorSpeed::Schedule(s) if s.duration > 0.0 && s.acceleration != 0.0 => Some(s.duration),
        _ => None,
    }
}
