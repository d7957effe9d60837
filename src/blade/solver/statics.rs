//! Static equilibrium and the consistent start (theory/time_integration.md §3): damped Newton
//! on `f(q, 0, 0) = f_ext` with Deuflhard's natural monotonicity test, the trim with the
//! momentum inflow, and the initial acceleration `q''_0 = M^-1 (f_ext - f(q_0, q'_0, 0))`.

// Loops over several parallel per-unknown vectors read clearer with an index.
#![allow(clippy::needless_range_loop)]

use super::integrator::Integrator;
use crate::blade::assembly::Structure;
use crate::blade::element::Drive;
use crate::blade::kinematics::RotorSpeed;
use crate::blade::{BladeError, BladeInputs, BladeState};
use crate::numerics::banded::BorderedBand;

impl Structure {
    /// The static equilibrium with the inflow consistent with it: alternates
    /// [`solve_static`](Self::solve_static) with the momentum inflow until the inflow ratio
    /// settles (to 1e-12). `drive_at(downwash)` gives the drive for a downwash; returns the
    /// inflow ratio. Without aerodynamics it is one static solve.
    pub fn solve_trim(
        &self,
        drive_at: impl Fn(f64) -> Drive,
        f_ext: &[f64],
        q: &mut [f64],
        tol: f64,
        lambda0: f64,
    ) -> Result<f64, BladeError> {
        let Some(p) = self.aero else {
            self.solve_static(&drive_at(0.0), f_ext, q, tol)?;
            return Ok(0.0);
        };
        let zero = vec![0.0; self.ndof];
        let mut lambda = lambda0;
        for _ in 0..200 {
            let wr = drive_at(0.0).rotor[0] * p.radius;
            let drive = drive_at(lambda * wr);
            self.solve_static(&drive, f_ext, q, tol)?;
            // The thrust of the solved state: its hinge angles and root pitch (the drive's are
            // those of zero hinge angles and the controls).
            let mut at_state = drive;
            self.at_hinges(&mut at_state, q, &zero, &zero);
            let next = self.momentum_inflow(&at_state, q, &zero);
            let done = (next - lambda).abs() <= 1e-12 * (1.0 + lambda.abs());
            lambda = next;
            if done {
                self.solve_static(&drive_at(lambda * wr), f_ext, q, tol)?;
                return Ok(lambda);
            }
        }
        Err(BladeError::NoEquilibrium {
            omega: drive_at(0.0).rotor[0],
            residual: f64::NAN,
        })
    }

    /// Solves the static equilibrium `f(q, 0, 0) = f_ext` by damped Newton from `q`.
    pub fn solve_static(
        &self,
        drive: &Drive,
        f_ext: &[f64],
        q: &mut [f64],
        tol: f64,
    ) -> Result<(), BladeError> {
        let n = self.ndof;
        let zero = vec![0.0; n];
        let mut tols = self.tolerances(tol);
        let mut r = vec![0.0; n];
        let mut band = BorderedBand::new(n, self.hinge_dofs, 15, 15);
        // Floor the tolerance at the rounding level of the largest force in play.
        self.forces(drive, q, &zero, &zero, &mut r);
        let fmag = r
            .iter()
            .chain(f_ext.iter())
            .fold(0.0f64, |a, b| a.max(b.abs()));
        let floor = 1e3 * f64::EPSILON * fmag;
        let r_len = self.length;
        for (t, unit) in tols.iter_mut().zip(self.row_units()) {
            *t = t.max(floor * unit);
        }
        let omega = drive.rotor[0];
        let norm = |r: &[f64]| -> f64 {
            r.iter()
                .zip(tols.iter())
                .zip(self.fixed.iter())
                .filter(|(_, f)| !**f)
                .map(|((r, t), _)| (r / t).abs())
                .fold(0.0, f64::max)
        };
        let eval = |q: &[f64], r: &mut Vec<f64>| {
            self.forces(drive, q, &zero, &zero, r);
            for i in 0..n {
                r[i] -= f_ext[i];
                if self.fixed[i] {
                    r[i] = 0.0;
                }
            }
        };
        eval(q, &mut r);
        let mut res = norm(&r);
        let mut trial = vec![0.0; n];
        let mut rt = vec![0.0; n];
        // Unknowns in comparable units: displacements / R, slopes and angles, phi' R.
        let units: Vec<f64> = self.row_units().iter().map(|u| u / r_len).collect();
        for _ in 0..100 {
            if res <= 1.0 {
                return Ok(());
            }
            band.clear();
            self.jacobian(drive, q, &zero, &zero, [1.0, 0.0, 0.0], |i, j, v| {
                band.add(i, j, v)
            });
            for i in 0..n {
                if self.fixed[i] {
                    band.fix(i);
                }
            }
            band.factor().map_err(|_| BladeError::Singular {
                time: 0.0,
                what: "static stiffness matrix",
            })?;
            let mut dq: Vec<f64> = r.iter().map(|v| -v).collect();
            band.solve(&mut dq);
            // Damped Newton with Deuflhard's natural monotonicity test: a step is accepted when
            // the next (simplified) Newton correction is smaller than this one. The residual
            // itself is a poor merit function here: the axial rows weigh EA (v'^2 + w'^2)/2.
            let dnorm = |d: &[f64]| -> f64 {
                d.iter()
                    .zip(units.iter())
                    .fold(0.0f64, |a, (x, u)| a.max((x * u).abs()))
            };
            let d0 = dnorm(&dq);
            let mut lambda = 1.0;
            loop {
                for i in 0..n {
                    trial[i] = q[i] + lambda * dq[i];
                }
                eval(&trial, &mut rt);
                let mut bar: Vec<f64> = rt.iter().map(|v| -v).collect();
                band.solve(&mut bar);
                let d1 = dnorm(&bar);
                if (d1.is_finite() && d1 < (1.0 - 0.25 * lambda) * d0) || lambda < 1e-4 {
                    q.copy_from_slice(&trial);
                    std::mem::swap(&mut r, &mut rt);
                    res = norm(&r);
                    break;
                }
                lambda *= 0.5;
            }
            if !res.is_finite() {
                break;
            }
        }
        Err(BladeError::NoEquilibrium {
            omega,
            residual: res,
        })
    }
}

impl Integrator {
    /// Starts `state` at time `t0` from the undeformed blade at rest relative to the hub, with
    /// the consistent initial acceleration.
    pub fn initialize(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        t0: f64,
        inputs: &BladeInputs,
    ) -> Result<(), BladeError> {
        *state = start_at(st, t0, inputs);
        if let Some(i) = st.pitch_dof() {
            // The root pitch starts at the controls' (the device has no pitch of its own).
            let c = st.drive_now(state, inputs).controls;
            state.q[i] = c[0];
            state.qd[i] = c[1];
        }
        // The quasi-steady inflow of the blade's initial motion.
        let drive = st.drive_now(state, inputs);
        state.inflow = st.momentum_inflow(&drive, &state.q, &state.qd);
        self.consistent_start(st, state, inputs)
    }

    /// Starts `state` at time `t0` from the static (centrifugal) equilibrium at the rotor speed
    /// of `inputs` at `t0`, with the consistent initial acceleration.
    pub fn initialize_steady(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        t0: f64,
        inputs: &BladeInputs,
    ) -> Result<(), BladeError> {
        *state = start_at(st, t0, inputs);
        let n = st.ndof;
        let (w, _) = inputs.rotor.speed(t0, t0);
        let psi = state.azimuth;
        // The pitch angle at psi, without its rates (a static problem).
        let drive = |downwash: f64| {
            let c = inputs.control_pitch(psi, w, 0.0);
            let mut d = st.drive(psi, w, 0.0, [c[0], 0.0, 0.0]);
            d.downwash = downwash;
            d.device_force = st.device_static_force(inputs.swashplate[0]);
            d
        };
        st.external_forces(&inputs.loads, &mut self.f_ext);
        let mut q = vec![0.0; n];
        if let Some(i) = st.pitch_dof() {
            // From the controls' pitch; the floating device holds no static pitch, so the
            // equilibrium's is the blade's own moment balance.
            q[i] = drive(0.0).controls[0];
        }
        let lambda = st.solve_trim(
            drive,
            &self.f_ext,
            &mut q,
            self.solver.newton_tolerance * 1e-3,
            0.0,
        )?;
        state.q = q;
        state.inflow = lambda;
        self.consistent_start(st, state, inputs)
    }

    /// Completes a start: the device's state (with the device), the external loads of
    /// `inputs`, and the acceleration consistent with the state's motion.
    pub(crate) fn consistent_start(
        &mut self,
        st: &Structure,
        state: &mut BladeState,
        inputs: &BladeInputs,
    ) -> Result<(), BladeError> {
        let n = st.ndof;
        self.start_device(st, state, inputs)?;
        st.external_forces(&inputs.loads, &mut self.f_ext);
        let drive = st.drive_now(state, inputs);
        let zero = vec![0.0; n];
        let mut r = vec![0.0; n];
        st.forces(&drive, &state.q, &state.qd, &zero, &mut r);
        let mut m = BorderedBand::new(n, st.hinge_dofs, 15, 15);
        st.jacobian(
            &drive,
            &state.q,
            &state.qd,
            &zero,
            [0.0, 0.0, 1.0],
            |i, j, v| m.add(i, j, v),
        );
        let hh = st.hh_factor(state.azimuth);
        for i in 0..n {
            r[i] = st.external_row(&self.f_ext, hh, i) - r[i];
            if st.fixed[i] {
                m.fix(i);
                r[i] = 0.0;
            }
        }
        m.factor().map_err(|_| BladeError::Singular {
            time: state.time,
            what: "mass matrix",
        })?;
        m.solve(&mut r);
        if r.iter().any(|v| !v.is_finite()) {
            return Err(BladeError::NonFinite { time: state.time });
        }
        state.qdd.copy_from_slice(&r);
        state.accel_aux.copy_from_slice(&r);
        state.anchor = None;
        state.newton_eta = 1.0;
        state.newton_theta = 0.0;
        Ok(())
    }
}

/// The state at rest at time `t0`, at the azimuth of the rotor speed's schedule (0 with the
/// rotor speed an input).
fn start_at(st: &Structure, t0: f64, inputs: &BladeInputs) -> BladeState {
    let mut state = BladeState::zeros(st.ndof);
    state.time = t0;
    state.azimuth = match inputs.rotor {
        RotorSpeed::Schedule(s) => s.at(t0).0,
        RotorSpeed::Input { .. } => 0.0,
    };
    state
}
