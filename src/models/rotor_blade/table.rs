//! RotorBlade's variable table and the value references into it, made in one pass so that
//! they cannot disagree. The table is in sections, in value-reference order: blade, hub, the
//! shared `device.*` block, rotor and solver, modes, aerodynamics (here), then inputs and
//! outputs ([`super::table_io`]).

use super::enums::{HubType, InitialState, PitchLinkType, RotorSpeedMode};
use super::refs::{Builder, MODE_COUNT, Refs};
use super::table_io;
use crate::blade::SolverSettings;
use crate::blade::hub::ArticulatedHub;
use crate::blade::{AeroConfig, BladeConfig, ModeKind, SectionProperties, SpinUp};
use crate::device::Swashplate;
use crate::fmi::enumeration::Enumeration;
use crate::fmi::variables::Kind::{CalculatedParameter, FixedParameter};
use crate::fmi::variables::Variable;
use crate::limits::Limits;
use crate::models::{device_table, limited};

/// Defaults of the articulated hub (the seed prints no values): a 4.5% flap hinge offset on
/// the seed's 1.1 m blade, the lag hinge 2 cm and the pitch bearing 3 cm further out.
pub(super) const DEFAULT_FLAP_HINGE_OFFSET: f64 = 0.05;
pub(super) const DEFAULT_LAG_HINGE_OFFSET: f64 = 0.02;
pub(super) const DEFAULT_PITCH_LINK_OFFSET: f64 = 0.03;
/// A 10 cm horn toward the leading edge: with the lag hinge and bearing 5 cm beyond the flap
/// hinge, a pitch-flap coupling tan delta3 = (F + L) / d = 0.5 (delta3 = 26.6 deg).
pub(super) const DEFAULT_PITCH_HORN_LENGTH: f64 = 0.1;

/// The RotorBlade variable table and its value references.
pub fn table() -> (Vec<Variable>, Refs) {
    let mut b = Builder::new();
    let mut r = Refs::default();
    blade(&mut b, &mut r);
    hub(&mut b, &mut r);
    rotor(&mut b, &mut r);
    modes(&mut b, &mut r);
    aero(&mut b, &mut r);
    table_io::inputs(&mut b, &mut r);
    table_io::outputs(&mut b, &mut r);
    (b.into_variables(), r)
}

/// The blade: length, section properties, mesh, damping, root offset.
#[rustfmt::skip] // a table: one variable a line
fn blade(b: &mut Builder, r: &mut Refs) {
    type S = SectionProperties;
    let s = S::seed_blade();
    let c = BladeConfig::default();
    r.length = b.add(limited(Variable::real("blade.length", FixedParameter, "m", "Blade length R from the root to the tip (seed: 1.1 m)").start(c.length), BladeConfig::LENGTH));
    r.mass_per_length = b.add(limited(Variable::real("blade.mass_per_length", FixedParameter, "kg/m", "Mass per unit length m (seed Appendix C)").start(s.mass_per_length), S::MASS_PER_LENGTH));
    r.ei_flap = b.add(limited(Variable::real("blade.EI_flap", FixedParameter, "N.m2", "Flap bending stiffness EI_y' (seed Appendix C: 10.56 N m^2)").start(s.ei_flap), S::BENDING));
    r.ei_lag = b.add(limited(Variable::real("blade.EI_lag", FixedParameter, "N.m2", "Lag (chordwise) bending stiffness EI_z'").start(s.ei_lag), S::BENDING));
    r.gj = b.add(limited(Variable::real("blade.GJ", FixedParameter, "N.m2", "Torsional stiffness GJ").start(s.gj), S::BENDING));
    r.ea = b.add(limited(Variable::real("blade.EA", FixedParameter, "N", "Axial stiffness EA (E = 73.1 GPa times the seed's A)").start(s.ea), S::AXIAL));
    r.k_m1_sq = b.add(limited(Variable::real("blade.k_m1_sq", FixedParameter, "m2", "Thickness-wise mass radius of gyration squared k_m1^2").start(s.k_m1_sq), S::GYRATION_SQ));
    r.k_m2_sq = b.add(limited(Variable::real("blade.k_m2_sq", FixedParameter, "m2", "Chordwise mass radius of gyration squared k_m2^2").start(s.k_m2_sq), S::GYRATION_SQ));
    r.k_a_sq = b.add(limited(Variable::real("blade.k_A_sq", FixedParameter, "m2", "Polar radius of gyration of the area k_A^2 (trapeze effect)").start(s.k_a_sq), S::GYRATION_SQ));
    r.cg_offset = b.add(limited(Variable::real("blade.cg_offset", FixedParameter, "m", "Centre-of-mass offset e ahead of the elastic axis").start(s.cg_offset), S::OFFSET));
    r.tension_axis_offset = b.add(limited(Variable::real("blade.tension_axis_offset", FixedParameter, "m", "Tension-axis offset e_A ahead of the elastic axis").start(s.tension_axis_offset), S::OFFSET));
    r.eb1 = b.add(limited(Variable::real("blade.EB1", FixedParameter, "N.m4", "Section constant E B1").start(s.eb1), S::QUARTIC));
    r.eb2 = b.add(limited(Variable::real("blade.EB2", FixedParameter, "N.m3", "Section constant E B2").start(s.eb2), S::EB2));
    r.ec1 = b.add(limited(Variable::real("blade.EC1", FixedParameter, "N.m4", "Warping rigidity E C1 (seed: 0)").start(s.ec1), S::QUARTIC));
    r.chord = b.add(limited(Variable::real("blade.chord", FixedParameter, "m", "Chord c (seed: 7.53 cm)").start(s.chord), S::CHORD));
    r.pretwist = b.add(limited(Variable::real("blade.pretwist", FixedParameter, "rad/m", "Built-in twist rate theta'").start(s.pretwist), S::PRETWIST));
    r.elements = b.add(limited(Variable::integer("blade.elements", FixedParameter, "Number of finite elements along the span").start(c.elements as i32), BladeConfig::ELEMENTS));
    r.mesh_grading = b.add(limited(Variable::real("blade.mesh_grading", FixedParameter, "", "Ratio of the tip element's length to the root element's (refines toward the root boundary layer)").start(c.mesh_grading), BladeConfig::MESH_GRADING));
    r.structural_damping = b.add(limited(Variable::real("blade.structural_damping", FixedParameter, "s", "Stiffness-proportional structural damping coefficient (0: none)").start(c.structural_damping), BladeConfig::STRUCTURAL_DAMPING));
    r.root_offset = b.add(limited(Variable::real("hub.blade_root_offset", FixedParameter, "m", "Hingeless hub: radial distance of the blade root from the shaft (seed: 0). Articulated: P, from the pitch bearing to the blade root").start(c.root_offset), BladeConfig::ROOT_OFFSET));
}

/// The hub: type, hinges, pitch horn, and what holds the horn.
#[rustfmt::skip] // a table: one variable a line
fn hub(b: &mut Builder, r: &mut Refs) {
    r.hub_type = b.add(Variable::enumeration("hub.type", FixedParameter, &HubType::TYPE, "Hingeless (cantilever) or fully articulated hub").start(HubType::Hingeless.value()));
    let hub_len = |name: &str, start: f64, desc: &str| {
        limited(Variable::real(name, FixedParameter, "m", desc).start(start), ArticulatedHub::OFFSET)
    };
    r.flap_hinge_offset = b.add(hub_len("hub.flap_hinge_offset", DEFAULT_FLAP_HINGE_OFFSET, "E*: distance of the flap hinge from the shaft (articulated hub)"));
    r.lag_hinge_offset = b.add(hub_len("hub.lag_hinge_offset", DEFAULT_LAG_HINGE_OFFSET, "F: distance of the lag hinge outboard of the flap hinge (articulated hub)"));
    r.pitch_link_offset = b.add(hub_len("hub.pitch_link_offset", DEFAULT_PITCH_LINK_OFFSET, "L: distance of the pitch bearing and pitch horn outboard of the lag hinge (articulated hub)"));
    r.pitch_horn_length = b.add(hub_len("hub.pitch_horn_length", DEFAULT_PITCH_HORN_LENGTH, "d: pitch horn toward the leading edge at the pitch bearing; the rigid pitch link, or the device (device.pitch_link), at its tip holds the root pitch (articulated hub; 0: no link, the root pitch is the controls')"));
    let hinge_param = |name: &str, limits: Limits, desc: &str| {
        limited(Variable::real(name, FixedParameter, limits.unit, desc).start(0.0), limits)
    };
    r.flap_hinge_stiffness = b.add(hinge_param("hub.flap_hinge_stiffness", ArticulatedHub::HINGE_STIFFNESS, "Spring about the flap hinge (articulated hub; 0: none)"));
    r.flap_hinge_damping = b.add(hinge_param("hub.flap_hinge_damping", ArticulatedHub::HINGE_DAMPING, "Damper about the flap hinge (articulated hub; 0: none)"));
    r.lag_hinge_stiffness = b.add(hinge_param("hub.lag_hinge_stiffness", ArticulatedHub::HINGE_STIFFNESS, "Spring about the lag hinge (articulated hub; 0: none)"));
    r.lag_damper = b.add(hinge_param("hub.lag_damper", ArticulatedHub::HINGE_DAMPING, "Lag damper about the lag hinge (articulated hub; 0: none)"));
    r.pitch_link_type = b.add(Variable::enumeration("device.pitch_link", FixedParameter, &PitchLinkType::TYPE, "What holds the pitch horn's tip (articulated hub): a rigid pitch link, or the impedance control device").start(PitchLinkType::Rigid.value()));
    let mut device_vars = device_table::parameter_variables().into_iter();
    r.device_first = b.add(device_vars.next().expect("device.mode"));
    for v in device_vars {
        b.add(v);
    }
    r.swashplate_type = b.add(Variable::enumeration("device.swashplate", FixedParameter, &Swashplate::TYPE, "Where the device's swashplate is (device.pitch_link = device): integrated here, or another model's, coupled through swashplate.position_input, swashplate.velocity_input and pitch_link.force").start(Swashplate::Internal.value()));
}

/// The environment, rotor speed, initial state and solver.
#[rustfmt::skip] // a table: one variable a line
fn rotor(b: &mut Builder, r: &mut Refs) {
    let c = BladeConfig::default();
    r.gravity = b.add(limited(Variable::real("environment.gravity", FixedParameter, "m/s2", "Gravity along the hub's -Z axis (0: off, the default)").start(c.gravity), BladeConfig::GRAVITY));
    r.speed_mode = b.add(Variable::enumeration("rotor.speed_mode", FixedParameter, &RotorSpeedMode::TYPE, "Source of the rotor speed: the built-in start-up schedule or the inputs").start(RotorSpeedMode::Schedule.value()));
    let spin = SpinUp::default();
    r.spinup_acceleration = b.add(limited(Variable::real("rotor.spinup_acceleration", FixedParameter, "rad/s2", "Angular acceleration of the start-up schedule (seed: 20.6 rad/s^2)").start(spin.acceleration), SpinUp::ACCELERATION));
    r.spinup_duration = b.add(limited(Variable::real("rotor.spinup_duration", FixedParameter, "s", "Duration of the start-up; constant speed afterwards (seed: 10 s)").start(spin.duration), SpinUp::DURATION));
    r.initial_state = b.add(Variable::enumeration("initial.state", FixedParameter, &InitialState::TYPE, "How the blade starts: undeformed at rest, or in the static equilibrium at the start speed").start(InitialState::Undeformed.value()));
    r.solver_step = b.add(limited(Variable::real("solver.step", FixedParameter, "s", "Largest internal time step of the generalized-alpha integrator (seed: 1 ms)").start(c.solver.step), SolverSettings::STEP));
    r.rho_inf = b.add(limited(Variable::real("solver.rho_inf", FixedParameter, "", "Spectral radius at infinite frequency of the generalized-alpha scheme (1: no numerical damping)").start(c.solver.rho_inf), SolverSettings::RHO_INF));
    r.solver_tolerance = b.add(Variable::real("solver.tolerance", FixedParameter, "", "Local error tolerance of the internal steps, relative and absolute: the RMS over the unknowns of each step's error estimate, scaled by solver.tolerance (unit + |q|) with unit blade.length for displacements, 1 rad over the element length for the twist rate and 1 rad for rotations, is held below 1 by shrinking the step (never above solver.step)").start(c.solver.tolerance).range(Some(1e-10), Some(1.0)));
    r.min_step = b.add(Variable::real("solver.min_step", FixedParameter, "s", "Smallest internal step the step-size control may take; a step that fails below it ends in fmi2Discard").start(c.solver.min_step).range(Some(1e-9), Some(0.1)));
    r.newton_tolerance = b.add(limited(Variable::real("solver.newton_tolerance", FixedParameter, "", "Newton tolerance as a fraction of the blade's weight m R g").start(c.solver.newton_tolerance), SolverSettings::NEWTON_TOLERANCE));
}

/// The modes reported as calculated parameters.
#[rustfmt::skip] // a table: one variable a line
fn modes(b: &mut Builder, r: &mut Refs) {
    r.modes_rotor_speed = b.add(limited(Variable::real("modes.rotor_speed", FixedParameter, "rad/s", "Rotor speed at which the mode[k] frequencies and damping ratios are computed (linearization about the static equilibrium at the start's collective, with the aerodynamics when on)").start(206.0), SpinUp::SPEED));
    for k in 0..MODE_COUNT {
        let n = k + 1;
        r.modes[k] = [
            b.add(Variable::real(format!("mode[{n}].frequency"), CalculatedParameter, "Hz", &format!("Damped natural frequency of mode {n} at modes.rotor_speed (rotating frame)"))),
            b.add(Variable::real(format!("mode[{n}].damping_ratio"), CalculatedParameter, "", &format!("Damping ratio of mode {n} at modes.rotor_speed"))),
            b.add(Variable::enumeration(format!("mode[{n}].kind"), CalculatedParameter, &ModeKind::TYPE, &format!("Motion that dominates mode {n}"))),
        ];
    }
}

/// The aerodynamics: strip theory, inflow, higher-harmonic excitation.
#[rustfmt::skip] // a table: one variable a line
fn aero(b: &mut Builder, r: &mut Refs) {
    type A = AeroConfig;
    let a = A::default();
    r.aero_enabled = b.add(Variable::boolean("aero.enabled", FixedParameter, "Quasi-steady hover aerodynamics (strip theory, uniform dynamic inflow) on").start(a.enabled));
    r.air_density = b.add(limited(Variable::real("aero.air_density", FixedParameter, "kg/m3", "Air density rho").start(a.air_density), A::AIR_DENSITY));
    r.lift_slope = b.add(limited(Variable::real("aero.lift_slope", FixedParameter, "1/rad", "Lift-curve slope a of the section (thin airfoil: 2 pi)").start(a.lift_slope), A::LIFT_SLOPE));
    r.drag_coefficient = b.add(limited(Variable::real("aero.drag_coefficient", FixedParameter, "", "Profile drag coefficient cd0").start(a.drag_coefficient), A::DRAG_COEFFICIENT));
    r.drag_coefficient_1 = b.add(limited(Variable::real("aero.drag_coefficient_1", FixedParameter, "1/rad", "Linear profile drag term cd1 (cd = cd0 + cd1 alpha + cd2 alpha^2)").start(a.drag_coefficient_1), A::DRAG_COEFFICIENT_1));
    r.drag_coefficient_2 = b.add(limited(Variable::real("aero.drag_coefficient_2", FixedParameter, "", "Quadratic profile drag term cd2, 1/rad^2").start(a.drag_coefficient_2), A::DRAG_COEFFICIENT_2));
    r.ac_offset = b.add(limited(Variable::real("aero.ac_offset", FixedParameter, "m", "Aerodynamic centre ahead of the elastic axis (at most one chord either way)").start(a.ac_offset), A::AC_OFFSET));
    r.tip_loss = b.add(Variable::boolean("aero.tip_loss", FixedParameter, "Prandtl tip-loss factor on lift and induced drag").start(a.tip_loss));
    r.inflow_time_constant = b.add(limited(Variable::real("aero.inflow_time_constant", FixedParameter, "s", "Time constant of the first-order uniform inflow (0: quasi-steady momentum inflow)").start(a.inflow_time_constant), A::INFLOW_TIME_CONSTANT));
    r.blade_count = b.add(limited(Variable::integer("rotor.blade_count", FixedParameter, "Blades of the rotor: solidity and the thrust the momentum inflow sees (the FMU simulates one blade)").start(a.blade_count as i32), A::BLADE_COUNT));
    r.hh_amplitude = b.add(limited(Variable::real("aero.hh_amplitude", FixedParameter, "N/m", "Higher-harmonic flap load at the tip, A (x/R)^2 cos(N psi + phase): stands for the N/rev vibratory loads").start(a.hh_amplitude), A::HH_AMPLITUDE));
    r.hh_harmonic = b.add(limited(Variable::integer("aero.hh_harmonic", FixedParameter, "Harmonic number N (per rev) of the higher-harmonic load").start(a.hh_harmonic as i32), A::HH_HARMONIC));
    r.hh_phase = b.add(limited(Variable::real("aero.hh_phase", FixedParameter, "rad", "Phase of the higher-harmonic load").start(a.hh_phase), A::HH_PHASE));
}
