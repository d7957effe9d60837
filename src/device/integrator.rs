//! The device's integrator (`theory/device.md §3`-§5): [`Device`] holds the parameters and the
//! caches and steps a [`DeviceState`] its caller owns, exactly between contact events, over
//! internal steps on a grid anchored at the start.

use super::augmented::{
    Augmented, FF, SystemMatrix, VA, VC, W, WD, XA, XC, stick_force_functional,
};
use super::base_motion::BaseMotion;
use super::contact::{self, Contact, EventKind};
use super::energy::Energy;
use super::events::{self, EVENT_TOLERANCE, Probe};
use super::exact_flow::{CellFlows, FlowCache, LazySegment, probe_count};
use super::linear_system::LinearSystem;
use super::parameters::{DeviceParameters, ParameterError};
use super::report::{ContactEvent, DeviceError, StepReport, Transition};
use super::state::DeviceState;
use crate::numerics::CLOCK_ROUNDING;
use crate::numerics::hermite::taylor_at_start;

/// The most work one [`Device::step`] does, in internal steps weighted by their probe points
/// (`1 + probes`; an internal step of the default device costs about 2 us): 5e7, tens of seconds.
/// A longer call is refused ([`DeviceError::TooManySteps`]) so that no step runs without bound.
pub const MAX_WORK: f64 = 5e7;

/// The most radians of the fastest mode one internal step spans (`rate_bound h`): a stiffer
/// device takes shorter internal steps, so that the probe points and Taylor chunks of a step,
/// and the memory they take, stay bounded (64 and 16).
const MAX_CELL_REACH: f64 = 64.0;

/// The impedance control device's exact piecewise-linear integrator: the parameters, the
/// augmented linear system, the cached flows of the full internal step and the origin of the
/// grid of internal steps. The state is the caller's ([`DeviceState`]); [`Device::step`]
/// advances it.
#[derive(Clone, Debug)]
pub struct Device {
    params: DeviceParameters,
    linear: LinearSystem,
    /// Internal steps lie on `grid_origin + k solver_step` (s).
    grid_origin: f64,
    flows: FlowCache,
    /// Located events, when logging is on.
    event_log: Option<Vec<ContactEvent>>,
    /// Scratch for the probe points of a segment.
    probes: Vec<Probe>,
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
    probes: &'a mut Vec<Probe>,
    /// Time of the event being handled (s).
    now: f64,
}

impl Device {
    /// A device with internal steps on the grid anchored at `grid_origin` (s), its start time
    /// (see [`DeviceState::at_rest`] for the state to start from). A device rebuilt with the same
    /// origin continues a saved state bit for bit.
    pub fn new(params: DeviceParameters, grid_origin: f64) -> Result<Self, ParameterError> {
        params.validate()?;
        Ok(Self {
            linear: LinearSystem::new(&params),
            params,
            grid_origin,
            flows: FlowCache::new(),
            event_log: None,
            probes: Vec::new(),
        })
    }

    /// The device and its state at rest relative to the base at `t0` (s), the grid's origin
    /// ([`Device::new`], [`DeviceState::at_rest`]).
    pub fn start(
        params: DeviceParameters,
        t0: f64,
        base: &dyn BaseMotion,
    ) -> Result<(Self, DeviceState), ParameterError> {
        let device = Self::new(params, t0)?;
        let state = DeviceState::at_rest(&params, t0, base)?;
        Ok((device, state))
    }

    /// Advances `state` from `t0` over `h` (s) with internal steps of at most `solver_step` (s)
    /// and of at most 64 rad of the fastest mode, driven by `base`, locating every contact event
    /// inside the steps. On an error `state` is
    /// that of the last completed internal step.
    pub fn step(
        &mut self,
        state: &mut DeviceState,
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
        let solver_step = solver_step.min(MAX_CELL_REACH / self.linear.rate_bound);
        let cells = (h / solver_step).ceil();
        if cells * (1 + probe_count(self.linear.rate_bound * solver_step)) as f64 > MAX_WORK {
            return Err(DeviceError::TooManySteps {
                t0,
                h,
                solver_step,
                limit: MAX_WORK,
            });
        }
        let mut report = StepReport::default();
        let t_end = t0 + h;
        // Times closer than `snap` are one: a billionth of a step, or the rounding of the clock
        // where the absolute time makes that larger (a cell never shrinks to rounding size).
        let snap = (1e-9 * solver_step).max(CLOCK_ROUNDING * t0.abs().max(t_end.abs()));
        let mut t = t0;
        let (mut w0, mut v0) = base.at(t);
        while t_end - t > snap {
            // The cell of the anchored grid that starts at or contains `t` (a point within
            // `snap` of `t` counts as `t`), ending at least `snap` after it.
            let mut k = ((t - self.grid_origin + snap) / solver_step).floor();
            let mut cell_end = self.grid_origin + (k + 1.0) * solver_step;
            while cell_end - t <= snap {
                k += 1.0;
                cell_end = self.grid_origin + (k + 1.0) * solver_step;
            }
            if t_end - cell_end <= snap {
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
            // A cell within `snap` of a full step takes the full step's cached flows; the base's
            // interpolant spans the cell's own length unless that is a full step to 1e-9 (at a
            // large absolute time the two differ by the clock's rounding, which divided by the
            // cube of a short step would make the base's jerk noise).
            let full = (length - solver_step).abs() <= snap;
            let base_length = if (length - solver_step).abs() <= 1e-9 * solver_step {
                solver_step
            } else {
                length
            };
            let taylor = taylor_at_start(w0, v0, w1, v1, base_length);
            let length = if full { solver_step } else { length };
            let flows = self.flows.get(&self.linear, length, full);
            let mut cell_report = StepReport::default();
            // A failed internal step leaves the state of the last completed one.
            let mut cell_state = *state;
            Cell {
                p: &self.params,
                linear: &self.linear,
                flows,
                state: &mut cell_state,
                report: &mut cell_report,
                log: self.event_log.as_mut(),
                probes: &mut self.probes,
                now: t,
            }
            .advance(t, length, taylor)?;
            *state = cell_state;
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

    /// Imposes on `state` an external swashplate's position `x_c` (m), velocity `v_c` (m/s) and
    /// acceleration `a_c` (m/s^2; see [`DeviceState::swashplate_acceleration`]), from which it
    /// then moves at constant acceleration until the next call: the held inputs of a
    /// co-simulation step (`theory/device.md §5`).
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
        state: &mut DeviceState,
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
        let p = &self.params;
        let mut report = StepReport::default();
        // Moving the end of k1 stores (or releases) its energy: the swashplate's work.
        let (w, _) = base;
        state.swashplate_work += 0.5 * p.k1 * ((x_c - w).powi(2) - (state.x_c - w).powi(2));
        let crossed = v_c * state.swashplate_velocity_input < 0.0;
        state.x_c = x_c;
        state.v_c = v_c;
        state.swashplate_acceleration = a_c;
        state.swashplate_velocity_input = v_c;
        let mut z = Augmented::zeros();
        state.pack_into(&mut z);
        (z[W], z[WD]) = base;
        let functional = stick_force_functional(p);
        let transition = contact::on_swashplate_jump(p, state, functional.eval(&z), crossed);
        record(&mut report, self.event_log.as_mut(), t, transition);
        state.pack_into(&mut z);
        state.friction_force = contact::friction_force(p, state, functional.eval(&z));
        Ok(report)
    }

    /// The parameters.
    pub fn parameters(&self) -> &DeviceParameters {
        &self.params
    }

    /// The origin of the grid of internal steps (s).
    pub fn grid_origin(&self) -> f64 {
        self.grid_origin
    }

    /// The friction force that would keep the two masses of `state` stuck, for base `w` (m),
    /// `w_dot` (m/s), in N.
    pub fn stick_force(&self, state: &DeviceState, w: f64, w_dot: f64) -> f64 {
        let mut z = Augmented::zeros();
        state.pack_into(&mut z);
        z[W] = w;
        z[WD] = w_dot;
        stick_force_functional(&self.params).eval(&z)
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
            let mut segment = LazySegment::new(a, z, remaining, rate_bound);
            let z_end = match cached {
                Some(flow) => flow.end * z,
                None => segment.get().state(remaining),
            };

            // Probe points: the state and its rate at least every PROBE_REACH of the fastest mode
            // (none needed when nothing is watched).
            let watches = events::watches(self.p, contact);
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
                    None => segment.get().state(tau),
                };
                probes.push((tau, zi, a * zi));
            }
            if count > 0 {
                probes.push((remaining, z_end, a * z_end));
            }
            let mut earliest = events::earliest(watches, &probes, count, &mut segment, tolerance);
            *self.probes = probes;
            if let Some(dwell_left) = contact::dwell_left(self.p, self.state, contact)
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
                        let seg = segment.get();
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
                self.state.unpack(&z);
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
        self.state.unpack(&z);
        let stick_force = stick_force_functional(self.p).eval(&z);
        self.state.friction_force = contact::friction_force(self.p, self.state, stick_force);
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

    /// Applies the contact law at an event ([`contact::on_event`]); `z` is the state just past
    /// it (its velocities updated by a stick) and `a` the dynamics that led there.
    fn on_event(&mut self, kind: EventKind, z: &mut Augmented, a: &SystemMatrix) {
        let controlled_acceleration = (a * *z)[VC];
        let stick_force = stick_force_functional(self.p).eval(z);
        let transition = contact::on_event(
            self.p,
            self.state,
            kind,
            stick_force,
            controlled_acceleration,
        );
        record(self.report, self.log.as_deref_mut(), self.now, transition);
        z[VA] = self.state.v_a;
        z[VC] = self.state.v_c;
    }
}

/// Counts a change of contact state in `report` and logs it at `time` (s).
fn record(
    report: &mut StepReport,
    log: Option<&mut Vec<ContactEvent>>,
    time: f64,
    transition: Option<Transition>,
) {
    let Some(transition) = transition else {
        return;
    };
    let counter = match transition {
        Transition::Engage => &mut report.engagements,
        Transition::Disengage => &mut report.disengagements,
        Transition::Stick => &mut report.sticks,
        Transition::Slip => &mut report.slips,
    };
    *counter += 1;
    report.events += 1;
    if let Some(log) = log {
        log.push(ContactEvent { time, transition });
    }
}
