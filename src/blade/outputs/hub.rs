//! The blade's loads on the hub, the articulated hub's hinges and the rigid pitch link
//! (theory/structure.md §6, theory/kinematics.md §2 and §4).

use super::Snapshot;
use super::loads::SectionLoads;
use crate::blade::hub::blade_frame;
use crate::blade::pitch_link::Coordinate;
use crate::blade::{BladeState, Structure};
use crate::numerics::dual::V3;

/// The articulated hub's hinges (zero for the hingeless hub): angles (rad; flap up, lag
/// positive as the chain of seed Table 1 turns it), rates (rad/s), and the moments of the
/// hinge springs and dampers (N m).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HingeOutputs {
    pub flap: f64,
    pub lag: f64,
    pub flap_rate: f64,
    pub lag_rate: f64,
    pub flap_moment: f64,
    pub lag_moment: f64,
}

/// The root pitch and the rigid pitch link of the articulated hub.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PitchLinkOutputs {
    /// Root pitch theta (controls, plus the link's couplings), rad.
    pub root_pitch: f64,
    /// Height of the pitch horn's tip above its place at zero hinge angles and zero pitch
    /// (hub Z, m), and its rate (m/s): the device's input `w_bl` (0 without a link).
    pub horn_displacement: f64,
    pub horn_velocity: f64,
    /// Force of the link on the swashplate, positive up (hub +Z), N (0 without a link): the
    /// link holds the loads' moment about the pitch axis.
    pub force: f64,
}

/// The force (N) and moment (N m, about the hub centre) the blade exerts on the hub, in hub
/// axes, from the root loads `root`.
pub(super) fn hub_loads(at: &Snapshot, root: &SectionLoads) -> ([f64; 3], [f64; 3]) {
    let st = at.structure;
    let q = &at.state.q;
    let f = [root.tension, root.lag_shear, root.flap_shear];
    let mroot = [root.torque, -root.flap_moment, root.lag_moment];
    let (f, mroot, d) = match &st.hub {
        None => (f, mroot, V3::new(st.root_offset, 0.0, 0.0)),
        Some((_, geometry)) => {
            // From the root's axes to the rotating hub's through the hinges.
            let i = st.element_dofs;
            let b = blade_frame::<f64>(geometry, 0.0, 0.0, [q[i], 0.0, 0.0], [q[i + 1], 0.0, 0.0]);
            let rot = |v: [f64; 3]| {
                std::array::from_fn(|r| (0..3).map(|c| b.rotation[r][c] * v[c]).sum())
            };
            (rot(f), rot(mroot), b.position)
        }
    };
    let v3 = |v: [f64; 3]| V3::new(v[0], v[1], v[2]);
    let mh = v3(mroot).plus(d.cross(v3(f)));
    let (sp, cp) = at.state.azimuth.sin_cos();
    let rot = |v: [f64; 3]| [cp * v[0] - sp * v[1], sp * v[0] + cp * v[1], v[2]];
    (rot(f), rot([mh.x, mh.y, mh.z]))
}

/// The hinge angles, rates and moments (spring and damper) in `state` (zero for the
/// hingeless hub).
pub fn hinge_outputs(structure: &Structure, state: &BladeState) -> HingeOutputs {
    if structure.hub.is_none() {
        return HingeOutputs::default();
    }
    let (q, qd) = (&state.q, &state.qd);
    let i = structure.element_dofs;
    let (kf, cf) = structure.hinge_spring_of(0);
    let (kl, cl) = structure.hinge_spring_of(1);
    HingeOutputs {
        flap: q[i],
        lag: q[i + 1],
        flap_rate: qd[i],
        lag_rate: qd[i + 1],
        flap_moment: kf * q[i] + cf * qd[i],
        lag_moment: kl * q[i + 1] + cl * qd[i + 1],
    }
}

/// The root pitch, the horn tip's motion and the link force; `root_torque` is the loads'
/// moment about the root's x axis (the pitch axis), N m, and `bearing_to_root` the blade
/// root's distance outboard of the pitch bearing (`hub.blade_root_offset`, P), m.
pub(super) fn pitch_link_outputs(
    at: &Snapshot,
    bearing_to_root: f64,
    root_torque: f64,
) -> PitchLinkOutputs {
    let (st, state, drive) = (at.structure, at.state, at.drive);
    let mut out = PitchLinkOutputs {
        root_pitch: drive.pitch[0],
        ..Default::default()
    };
    if let Some((w, w_dot, _)) = st.horn_motion(drive.controls, &state.q, &state.qd) {
        // The device measures from the swashplate's rest: back to hub Z.
        let (rest, rest_rate) = st.swashplate_rest(drive.controls);
        out.horn_displacement = w + rest;
        out.horn_velocity = w_dot + rest_rate;
        // What the swashplate receives: k1, c1 and the friction.
        if let (Some(d), Some(record)) = (st.device(), &state.device) {
            out.force = record.state.force_on_swashplate(&d.parameters, w, w_dot);
        }
        return out;
    }
    let Some(link) = st.pitch_link() else {
        return out;
    };
    let i = st.element_dofs;
    let (q, qd, qdd) = (&state.q, &state.qd, &state.qdd);
    let c = |k: usize| Coordinate::new(q[i + k], qd[i + k], qdd[i + k]);
    let [t, td, tdd] = drive.pitch;
    let horn = link.horn_point_motion(c(0), c(1), Coordinate::new(t, td, tdd));
    out.horn_displacement = horn.position.z;
    out.horn_velocity = horn.velocity.z;
    // The horn tip relative to the root, in the root's axes (the bearing is P inboard): the
    // link's force F along the shaft (up) has the moment F (r x up)_x about the pitch axis,
    // which holds the loads' -root_torque; the swashplate takes -F.
    let sd = link.horn_length * link.horn_side.sign();
    let (s, c) = t.sin_cos();
    let r = [-bearing_to_root, sd * c, sd * s];
    let up = drive.up;
    let arm = r[1] * up.z - r[2] * up.y;
    if arm != 0.0 {
        out.force = root_torque / arm;
    }
    out
}
