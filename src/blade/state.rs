//! The blade's state and its flat codec ([`BladeState::to_vec`], the layout the FMU state
//! serializes): the unknowns and their rates, the generalized-alpha history, the Newton rate
//! memory, the state the iteration matrix was built from, the inflow and the device's state.

use super::BladeError;
use super::element::Drive;
use super::kinematics::FrameMotion;
use crate::device::DeviceState;
use crate::numerics::dual::V3;

/// The state the iteration matrix was built from.
#[derive(Clone, Debug, PartialEq)]
pub struct TangentAnchor {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    pub drive: Drive,
    pub dt: f64,
}

/// Everything needed to resume a simulation (Clone; flat `Vec<f64>` with [`to_vec`](Self::to_vec)).
#[derive(Clone, Debug, PartialEq)]
pub struct BladeState {
    pub time: f64,
    /// Rotor azimuth psi, rad (not wrapped).
    pub azimuth: f64,
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    /// The generalized-alpha auxiliary acceleration `a`.
    pub accel_aux: Vec<f64>,
    /// Newton rate memory (Hairer's eta) and the last contraction factor.
    pub newton_eta: f64,
    pub newton_theta: f64,
    pub anchor: Option<TangentAnchor>,
    /// Uniform inflow ratio lambda (the dynamic-inflow state; 0 without aerodynamics).
    pub inflow: f64,
    /// The impedance control device in place of the pitch link (None otherwise).
    pub device: Option<DeviceRecord>,
}

/// The state of the device at the horn tip, as the blade's state carries it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeviceRecord {
    pub state: DeviceState,
    /// Where the device's grid of internal steps is anchored (its start time), s.
    pub grid_origin: f64,
    /// When an external swashplate's motion was last imposed (s): with the velocity it was
    /// given ([`DeviceState::swashplate_velocity_input`]) the next step's acceleration is
    /// estimated from it ([`BladeModel::step`](crate::blade::BladeModel::step)).
    pub swashplate_input_time: f64,
}

/// Values of a [`DeviceRecord`] in [`BladeState::to_vec`], with the device force model of the
/// tangent anchor's drive (3).
const DEVICE_LEN: usize = DeviceState::LEN + 5;

impl DeviceRecord {
    fn to(&self, anchor_force: [f64; 3], out: &mut Vec<f64>) {
        out.extend_from_slice(&self.state.to_values());
        out.extend_from_slice(&[self.grid_origin, self.swashplate_input_time]);
        out.extend_from_slice(&anchor_force);
    }

    fn from(v: &[f64]) -> Result<(Self, [f64; 3]), BladeError> {
        let n = DeviceState::LEN;
        let state = DeviceState::from_values(&v[..n]).map_err(BladeError::BadState)?;
        let record = Self {
            state,
            grid_origin: v[n],
            swashplate_input_time: v[n + 1],
        };
        Ok((record, [v[n + 2], v[n + 3], v[n + 4]]))
    }
}

/// A drive's frame motion (15), rotor speed and acceleration (2), up direction (3) and
/// control pitch (3).
const FRAME_LEN: usize = 23;

fn frame_to(d: &Drive, out: &mut Vec<f64>) {
    let f = &d.frame;
    out.extend_from_slice(&f.omega.to_array());
    out.extend_from_slice(&f.alpha.to_array());
    out.extend_from_slice(&f.velocity.to_array());
    out.extend_from_slice(&f.acceleration.to_array());
    out.extend_from_slice(&f.gravity.to_array());
    out.extend_from_slice(&d.rotor);
    out.extend_from_slice(&d.up.to_array());
    out.extend_from_slice(&d.controls);
}

/// The drive of [`frame_to`]'s values, the pitch and the downwash.
fn drive_from(s: &[f64], pitch: [f64; 3], downwash: f64) -> Drive {
    let a = |i: usize| [s[i], s[i + 1], s[i + 2]];
    let v = |i: usize| V3::new(s[i], s[i + 1], s[i + 2]);
    Drive {
        frame: FrameMotion {
            omega: v(0),
            alpha: v(3),
            velocity: v(6),
            acceleration: v(9),
            gravity: v(12),
        },
        rotor: [s[15], s[16]],
        controls: a(20),
        pitch,
        downwash,
        up: v(17),
        device_force: [0.0; 3],
    }
}

impl BladeState {
    pub(crate) fn zeros(n: usize) -> Self {
        Self {
            time: 0.0,
            azimuth: 0.0,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
            accel_aux: vec![0.0; n],
            newton_eta: 1.0,
            newton_theta: 0.0,
            anchor: None,
            inflow: 0.0,
            device: None,
        }
    }

    /// Flat layout: `[n, t, psi, eta, theta, has_anchor, q, q', q'', a,
    /// (dt, frame(23), pitch(3), downwash, q, q', q'') if has_anchor, inflow,
    /// (device state ([`DeviceState::LEN`]), grid origin, swashplate input time, anchor's device force model (3)) with the device]`.
    pub fn to_vec(&self) -> Vec<f64> {
        let n = self.q.len();
        let mut v = Vec::with_capacity(7 + 7 * n + 20);
        v.extend_from_slice(&[
            n as f64,
            self.time,
            self.azimuth,
            self.newton_eta,
            self.newton_theta,
            if self.anchor.is_some() { 1.0 } else { 0.0 },
        ]);
        v.extend_from_slice(&self.q);
        v.extend_from_slice(&self.qd);
        v.extend_from_slice(&self.qdd);
        v.extend_from_slice(&self.accel_aux);
        if let Some(a) = &self.anchor {
            v.push(a.dt);
            frame_to(&a.drive, &mut v);
            v.extend_from_slice(&a.drive.pitch);
            v.push(a.drive.downwash);
            v.extend_from_slice(&a.q);
            v.extend_from_slice(&a.qd);
            v.extend_from_slice(&a.qdd);
        }
        v.push(self.inflow);
        if let Some(d) = &self.device {
            let force = self
                .anchor
                .as_ref()
                .map_or([0.0; 3], |a| a.drive.device_force);
            d.to(force, &mut v);
        }
        v
    }

    /// The inverse of [`to_vec`](Self::to_vec); `n` is the model's unknown count.
    pub fn from_slice(s: &[f64], n: usize) -> Result<Self, BladeError> {
        if s.len() < 6 || s[0] != n as f64 {
            return Err(BladeError::BadState(format!("expected {n} unknowns")));
        }
        let has_anchor = s[5] == 1.0;
        let len = 7
            + 4 * n
            + if has_anchor {
                1 + FRAME_LEN + 4 + 3 * n
            } else {
                0
            };
        let with_device = s.len() == len + DEVICE_LEN;
        if !(s.len() == len || with_device) || s.iter().any(|x| !x.is_finite()) {
            return Err(BladeError::BadState(format!(
                "expected {len} finite values ({} with the device), got {}",
                len + DEVICE_LEN,
                s.len()
            )));
        }
        let device = if with_device {
            Some(DeviceRecord::from(&s[len..])?)
        } else {
            None
        };
        let part = |k: usize| s[6 + k * n..6 + (k + 1) * n].to_vec();
        let anchor = if has_anchor {
            let b = 6 + 4 * n;
            let a = b + 1 + FRAME_LEN + 4;
            let mut drive = drive_from(
                &s[b + 1..b + 1 + FRAME_LEN],
                [s[a - 4], s[a - 3], s[a - 2]],
                s[a - 1],
            );
            if let Some((_, force)) = device {
                drive.device_force = force;
            }
            Some(TangentAnchor {
                dt: s[b],
                drive,
                q: s[a..a + n].to_vec(),
                qd: s[a + n..a + 2 * n].to_vec(),
                qdd: s[a + 2 * n..a + 3 * n].to_vec(),
            })
        } else {
            None
        };
        Ok(Self {
            time: s[1],
            azimuth: s[2],
            newton_eta: s[3],
            newton_theta: s[4],
            q: part(0),
            qd: part(1),
            qdd: part(2),
            accel_aux: part(3),
            anchor,
            inflow: s[len - 1],
            device: device.map(|(d, _)| d),
        })
    }
}
