//! Rotor totals and sectional airloads of the blade's motion (theory/aerodynamics.md §1, §5).

use super::Snapshot;
use super::loads::aero_at;
use crate::blade::aero::section_loads;
use crate::blade::element::{Drive, Frame};
use crate::blade::section_kinematics::{PHI, U, V, W, interp};
use crate::blade::stations::{STATION_COUNT, station_x};
use crate::blade::{BladeState, Structure};
use crate::numerics::dual::V3;

/// Aerodynamic loads per unit length at one output station (N/m, N m/m).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionAero {
    /// Lift (flap direction, up) (`station[k].aero_lift`).
    pub lift: f64,
    /// In-plane drag, profile plus induced, positive aft (`station[k].aero_drag`).
    pub drag: f64,
    /// Pitching moment about the elastic axis, nose up (`station[k].aero_moment`).
    pub moment: f64,
}

/// Rotor aerodynamic outputs (all zero when the aerodynamics is off).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AeroOutputs {
    /// Thrust of the whole rotor (`rotor.blade_count` blades), N (`aero.thrust`).
    pub thrust: f64,
    /// Aerodynamic torque the rotor needs, N m (`aero.torque`).
    pub torque: f64,
    /// Power, W (`aero.power`).
    pub power: f64,
    /// `T / (rho pi R^2 (Omega R)^2)` (`aero.CT`).
    pub ct: f64,
    /// `Q / (rho pi R^2 (Omega R)^2 R)` (`aero.CQ`).
    pub cq: f64,
    /// Uniform inflow ratio lambda (`aero.inflow_ratio`).
    pub inflow_ratio: f64,
    /// Sectional loads at the stations.
    pub stations: [SectionAero; STATION_COUNT],
}

/// The rotor's aerodynamic outputs in `state` with the frame motion, pitch and inflow of
/// `drive` (zero when the aerodynamics is off): the blade's strip-theory loads along the shaft
/// and about it, times the blade count.
pub fn aero_outputs(structure: &Structure, state: &BladeState, drive: &Drive) -> AeroOutputs {
    let Some(a) = structure.aero else {
        return AeroOutputs::default();
    };
    let at = Snapshot {
        structure,
        state,
        drive,
    };
    let frame = Frame::<f64>::of(drive);
    let lambda = a.inflow_ratio(drive);
    let (mut thrust, mut torque) = (0.0, 0.0);
    for (e, el) in structure.elements.iter().enumerate() {
        let (q, qd, _) = at.element_slices(e);
        for g in &el.gauss {
            let n = &g.n;
            let rc = V3::new(interp(&q, U, n) + g.x, interp(&q, V, n), interp(&q, W, n));
            let rcd = V3::new(interp(&qd, U, n), interp(&qd, V, n), interp(&qd, W, n));
            let th = interp(&q, PHI, n) + drive.pitch[0] + structure.sc.pretwist * g.x;
            let tip = a.tip_factor(g.x, lambda);
            let [fy, fz, _] = section_loads(&a, &frame, tip, th, rc, rcd);
            // Along the shaft (the blade frame's z when the blade is not flapped).
            thrust += g.weight * (fy * drive.up.y + fz * drive.up.z);
            torque -= g.weight * fy * (a.root_offset + rc.x);
        }
    }
    thrust *= a.blade_count;
    torque *= a.blade_count;
    let omega = drive.rotor[0];
    let unit = a.thrust_unit(omega);
    let (ct, cq) = if unit > 0.0 {
        (thrust / unit, torque / (unit * a.radius))
    } else {
        (0.0, 0.0)
    };
    let stations = std::array::from_fn(|k| {
        let (e, s) = at.locate(station_x(structure.length, k));
        let [fy, fz, m] = aero_at(&at, &at.point(e, s));
        SectionAero {
            lift: fz,
            drag: -fy,
            moment: m,
        }
    });
    AeroOutputs {
        thrust,
        torque,
        power: torque * omega,
        ct,
        cq,
        inflow_ratio: state.inflow,
        stations,
    }
}
