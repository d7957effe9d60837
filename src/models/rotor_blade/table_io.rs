//! The inputs and outputs sections of RotorBlade's variable table (see [`super::table`]).

use super::refs::{Builder, Refs, ScalarOutput, StationOutput};
use crate::blade::STATION_COUNT;
use crate::blade::aero::MAX_CONTROL_ANGLE;
use crate::blade::stations::station_fraction;
use crate::fmi::variables::Kind::{Input, Output};
use crate::fmi::variables::Variable;

/// The inputs: rotor speed, tip loads, controls, distributed loads, swashplate.
#[rustfmt::skip] // a table: one variable a line
pub(super) fn inputs(b: &mut Builder, r: &mut Refs) {
    r.omega_input = b.add(Variable::real("rotor.omega_input", Input, "rad/s", "Rotor speed when rotor.speed_mode = input").start(0.0));
    r.omega_dot_input = b.add(Variable::real("rotor.omega_dot_input", Input, "rad/s2", "Rotor angular acceleration when rotor.speed_mode = input").start(0.0));
    r.tip_force_flap = b.add(Variable::real("tip.force_flap", Input, "N", "External tip force along the blade's flap axis (up)").start(0.0));
    r.tip_force_lag = b.add(Variable::real("tip.force_lag", Input, "N", "External tip force along the blade's lag axis (toward the leading edge)").start(0.0));
    let control = |name: &str, desc: &str| {
        Variable::real(name, Input, "rad", desc)
            .start(0.0)
            .range(Some(-MAX_CONTROL_ANGLE), Some(MAX_CONTROL_ANGLE))
    };
    r.collective = b.add(control("control.collective", "Collective pitch theta0 from the swashplate"));
    r.cyclic_cos = b.add(control("control.cyclic_cos", "Cyclic pitch theta1c (multiplies cos psi)"));
    r.cyclic_sin = b.add(control("control.cyclic_sin", "Cyclic pitch theta1s (multiplies sin psi)"));
    for k in 0..STATION_COUNT {
        let n = k + 1;
        let x = station_fraction(k);
        r.station_load[k] = [
            b.add(Variable::real(format!("station[{n}].load_flap"), Input, "N/m", &format!("External flap load per unit length at x/R = {x:.1} (interpolated linearly between stations)")).start(0.0)),
            b.add(Variable::real(format!("station[{n}].load_lag"), Input, "N/m", &format!("External lag load per unit length at x/R = {x:.1}")).start(0.0)),
            b.add(Variable::real(format!("station[{n}].load_pitch"), Input, "N.m/m", &format!("External pitching moment per unit length about the elastic axis at x/R = {x:.1}")).start(0.0)),
        ];
    }
    r.swashplate_position_input = b.add(Variable::real("swashplate.position_input", Input, "m", "External swashplate's height at the pitch link, hub Z (device.swashplate = external; unused otherwise); held over the step with swashplate.velocity_input and the acceleration their change implies").start(0.0));
    r.swashplate_velocity_input = b.add(Variable::real("swashplate.velocity_input", Input, "m/s", "Rate of swashplate.position_input (device.swashplate = external)").start(0.0));
}

/// The outputs: scalars, then per station.
#[rustfmt::skip] // a table: one variable a line
pub(super) fn outputs(b: &mut Builder, r: &mut Refs) {
    let scalars: [(&str, &'static str, &str, ScalarOutput); 49] = [
        ("rotor.omega", "rad/s", "Rotor speed Omega", |o| o.omega),
        ("rotor.azimuth", "rad", "Rotor azimuth psi (not wrapped)", |o| o.azimuth),
        ("tip.axial", "m", "Elastic axial displacement u of the tip", |o| o.tip.axial),
        ("tip.lag", "m", "Lag deflection v of the tip", |o| o.tip.lag),
        ("tip.flap", "m", "Flap deflection w of the tip", |o| o.tip.flap),
        ("tip.twist", "rad", "Elastic twist phi of the tip", |o| o.tip.twist),
        ("root.tension", "N", "Tension at the root, from equilibrium of the whole blade", |o| o.root.tension),
        ("root.lag_shear", "N", "Lag shear force at the root", |o| o.root.lag_shear),
        ("root.flap_shear", "N", "Flap shear force at the root", |o| o.root.flap_shear),
        ("root.torque", "N.m", "Torque about the elastic axis at the root", |o| o.root.torque),
        ("root.flap_moment", "N.m", "Flap bending moment at the root", |o| o.root.flap_moment),
        ("root.lag_moment", "N.m", "Lag bending moment at the root", |o| o.root.lag_moment),
        ("hub.force_x", "N", "Force of the blade on the hub, hub X (aft)", |o| o.hub_force[0]),
        ("hub.force_y", "N", "Force of the blade on the hub, hub Y (starboard)", |o| o.hub_force[1]),
        ("hub.force_z", "N", "Force of the blade on the hub, hub Z (up)", |o| o.hub_force[2]),
        ("hub.moment_x", "N.m", "Moment of the blade on the hub about its centre, hub X", |o| o.hub_moment[0]),
        ("hub.moment_y", "N.m", "Moment of the blade on the hub about its centre, hub Y", |o| o.hub_moment[1]),
        ("hub.moment_z", "N.m", "Moment of the blade on the hub about its centre, hub Z", |o| o.hub_moment[2]),
        ("hinge.flap", "rad", "Flap hinge angle beta, positive up (articulated hub; 0 hingeless)", |o| o.hinge.flap),
        ("hinge.lag", "rad", "Lag hinge angle zeta of seed Table 1 (articulated hub; 0 hingeless)", |o| o.hinge.lag),
        ("hinge.flap_rate", "rad/s", "Flap hinge rate", |o| o.hinge.flap_rate),
        ("hinge.lag_rate", "rad/s", "Lag hinge rate", |o| o.hinge.lag_rate),
        ("hinge.flap_moment", "N.m", "Moment of the flap hinge's spring and damper on the blade's flapping", |o| o.hinge.flap_moment),
        ("hinge.lag_moment", "N.m", "Moment of the lag hinge's spring and lag damper", |o| o.hinge.lag_moment),
        ("root.pitch", "rad", "Root pitch theta: the controls, plus the pitch link's pitch-flap and pitch-lag couplings (articulated hub)", |o| o.pitch_link.root_pitch),
        ("pitch_horn.displacement", "m", "Height of the pitch horn's tip (the link's or the device's attachment, w_bl) above its place at zero hinge angles and pitch, hub Z (articulated hub with a pitch horn; 0 otherwise)", |o| o.pitch_link.horn_displacement),
        ("pitch_horn.velocity", "m/s", "Rate of pitch_horn.displacement", |o| o.pitch_link.horn_velocity),
        ("pitch_link.force", "N", "Force of the pitch link on the swashplate, positive up (hub +Z): the rigid link's, or the device's through k1, c1 and the actuating mass's friction (device.pitch_link = device; with device.swashplate = external the force for the swashplate's model); articulated hub with a pitch horn, 0 otherwise", |o| o.pitch_link.force),
        ("actuator.position", "m", "Actuating mass position x_a, hub Z (device.pitch_link = device; 0 otherwise)", |o| o.device.actuator_position),
        ("actuator.velocity", "m/s", "Actuating mass velocity dx_a/dt", |o| o.device.actuator_velocity),
        ("swashplate.position", "m", "Controlled mass (swashplate) position x_c, hub Z (device.pitch_link = device; 0 otherwise)", |o| o.device.swashplate_position),
        ("swashplate.velocity", "m/s", "Controlled mass (swashplate) velocity dx_c/dt", |o| o.device.swashplate_velocity),
        ("device.friction_force", "N", "Friction force F_f on the controlled mass (seed Eq. 14)", |o| o.device.friction_force),
        ("device.switch_indicator", "m2/s2", "State-switch indicator C = x_c' (x_a' - x_c') (seed Eq. 15)", |o| o.device.switch_indicator),
        ("device.force_on_blade", "N", "Force of the device's springs and dampers on the pitch horn's tip, positive up (hub +Z)", |o| o.device.force_on_blade),
        ("device.dissipated_energy", "J", "Energy dissipated by friction and the viscous dampers since the start", |o| o.device.dissipated_energy),
        ("device.friction_dissipated_energy", "J", "Energy dissipated by friction since the start", |o| o.device.friction_dissipation),
        ("device.work_on_blade", "J", "Work done on the blade by the device since the start (minus the pitch horn's work on the device)", |o| o.device.work_on_blade),
        ("device.stored_energy", "J", "Kinetic energy of the device's masses plus the energy of its springs (with device.swashplate = external: the actuating mass, k1 and k2)", |o| o.device.stored_energy),
        ("device.swashplate_work", "J", "Work done on the device by the external swashplate since the start (device.swashplate = external; 0 otherwise): it and minus device.work_on_blade go into device.stored_energy and device.dissipated_energy", |o| o.device.swashplate_work),
        ("energy.kinetic", "J", "Kinetic energy of the blade's absolute motion", |o| o.energy.kinetic),
        ("energy.strain", "J", "Strain energy of the blade", |o| o.energy.strain),
        ("energy.rotating_frame", "J", "Energy in the rotating frame T2 - T0 + U (conserved at constant speed without damping or loads)", |o| o.energy.rotating_frame),
        ("aero.thrust", "N", "Thrust of the whole rotor (rotor.blade_count identical blades)", |o| o.aero.thrust),
        ("aero.torque", "N.m", "Aerodynamic torque of the whole rotor", |o| o.aero.torque),
        ("aero.power", "W", "Aerodynamic power of the whole rotor", |o| o.aero.power),
        ("aero.CT", "", "Thrust coefficient T / (rho pi R^2 (Omega R)^2)", |o| o.aero.ct),
        ("aero.CQ", "", "Torque coefficient Q / (rho pi R^2 (Omega R)^2 R)", |o| o.aero.cq),
        ("aero.inflow_ratio", "", "Uniform inflow ratio lambda", |o| o.aero.inflow_ratio),
    ];
    for (name, unit, desc, f) in scalars {
        let vr = b.add(Variable::real(name, Output, unit, desc));
        r.scalar_outputs.push((vr, f));
    }
    r.solver_counters = [
        b.add(Variable::real("solver.steps", Output, "", "Internal steps of the blade's integrator accepted since the initialization (part of the FMU state)")),
        b.add(Variable::real("solver.rejected_steps", Output, "", "Internal steps rejected by the step-size control (error estimate above solver.tolerance, or Newton failing) since the initialization (part of the FMU state)")),
        b.add(Variable::real("solver.newton_iterations", Output, "", "Newton iterations of the blade's integrator since the initialization (part of the FMU state)")),
    ];
    r.device_engaged = b.add(Variable::boolean("device.engaged", Output, "Whether the device's friction contact is engaged (device.pitch_link = device)"));
    let per_station: [(&str, &'static str, &str, StationOutput); 16] = [
        ("flap", "m", "Flap deflection w", |o, k| o.stations[k].flap),
        ("lag", "m", "Lag deflection v", |o, k| o.stations[k].lag),
        ("twist", "rad", "Elastic twist phi", |o, k| o.stations[k].twist),
        ("flap_moment", "N.m", "Flap bending moment, from equilibrium of the part outboard", |o, k| o.stations[k].loads.flap_moment),
        ("lag_moment", "N.m", "Lag bending moment, from equilibrium of the part outboard", |o, k| o.stations[k].loads.lag_moment),
        ("flap_shear", "N", "Flap shear force", |o, k| o.stations[k].loads.flap_shear),
        ("lag_shear", "N", "Lag shear force", |o, k| o.stations[k].loads.lag_shear),
        ("torque", "N.m", "Torque about the elastic axis", |o, k| o.stations[k].loads.torque),
        ("tension", "N", "Tension", |o, k| o.stations[k].loads.tension),
        ("flap_moment_nd", "", "Flap bending moment / (m Omega^2 R^2), as in the seed's Figs. 3-4", |o, k| o.stations[k].flap_moment_nd),
        ("flap_shear_nd", "", "Flap shear / (m Omega^2 R)", |o, k| o.stations[k].flap_shear_nd),
        ("lag_moment_nd", "", "Lag bending moment / (m Omega^2 R^2)", |o, k| o.stations[k].lag_moment_nd),
        ("lag_shear_nd", "", "Lag shear / (m Omega^2 R)", |o, k| o.stations[k].lag_shear_nd),
        ("aero_lift", "N/m", "Aerodynamic lift per unit length (up)", |o, k| o.aero.stations[k].lift),
        ("aero_drag", "N/m", "Aerodynamic in-plane force per unit length, profile plus induced drag (aft)", |o, k| o.aero.stations[k].drag),
        ("aero_moment", "N.m/m", "Aerodynamic pitching moment per unit length about the elastic axis (nose up)", |o, k| o.aero.stations[k].moment),
    ];
    for k in 0..STATION_COUNT {
        let x = station_fraction(k);
        for (field, unit, desc, f) in per_station {
            let vr = b.add(Variable::real(format!("station[{}].{field}", k + 1), Output, unit, &format!("{desc} at x/R = {x:.1}")));
            r.station_outputs[k].push((vr, f));
        }
    }
}
