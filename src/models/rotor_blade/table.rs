//! RotorBlade's variable table and the value references into it, made in one pass so that
//! they cannot disagree. The table is in sections, in value-reference order: blade, hub, the
//! shared `device.*` block, rotor and solver, modes, aerodynamics (here), then inputs and
//! outputs ([`super::table_io`]).

use super::enums::{HubType, InitialState, PitchLinkType, RotorSpeedMode};
use super::refs::{Builder, MODE_COUNT, Refs};
use super::table_io;
use crate::blade::{AeroConfig, BladeConfig, ModeKind, SectionProperties, SpinUp};
use crate::device::Swashplate;
use crate::fmi::enumeration::Enumeration;
use crate::fmi::variables::{Kind, Variable};
use crate::models::device_table;

/// Defaults of the articulated hub (the seed prints no values): a 4.5% flap hinge offset on
/// the seed's 1.1 m blade, the lag hinge 2 cm and the pitch bearing 3 cm further out.
pub(super) const DEFAULT_FLAP_HINGE_OFFSET: f64 = 0.05;
pub(super) const DEFAULT_LAG_HINGE_OFFSET: f64 = 0.02;
pub(super) const DEFAULT_PITCH_LINK_OFFSET: f64 = 0.03;
/// A 10 cm horn toward the leading edge: with the lag hinge and bearing 5 cm beyond the flap
/// hinge, a pitch-flap coupling tan delta3 = (F + L) / d = 0.5 (delta3 = 26.6 deg).
pub(super) const DEFAULT_PITCH_HORN_LENGTH: f64 = 0.1;

pub(super) fn real_param(
    name: &str,
    unit: &'static str,
    start: f64,
    min: Option<f64>,
    desc: &str,
) -> Variable {
    Variable::real(name, Kind::FixedParameter, unit, desc)
        .start(start)
        .range(min, None)
}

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
fn blade(b: &mut Builder, r: &mut Refs) {
    let s = SectionProperties::seed_blade();
    let c = BladeConfig::default();
    let pos = Some(0.0);
    r.length = b.add(
        real_param(
            "blade.length",
            "m",
            c.length,
            Some(1e-3),
            "Blade length R from the root to the tip (seed: 1.1 m)",
        )
        .range(Some(1e-3), Some(100.0)),
    );
    r.mass_per_length = b.add(real_param(
        "blade.mass_per_length",
        "kg/m",
        s.mass_per_length,
        Some(1e-9),
        "Mass per unit length m (seed Appendix C)",
    ));
    r.ei_flap = b.add(real_param(
        "blade.EI_flap",
        "N.m2",
        s.ei_flap,
        Some(1e-9),
        "Flap bending stiffness EI_y' (seed Appendix C: 10.56 N m^2)",
    ));
    r.ei_lag = b.add(real_param(
        "blade.EI_lag",
        "N.m2",
        s.ei_lag,
        Some(1e-9),
        "Lag (chordwise) bending stiffness EI_z'",
    ));
    r.gj = b.add(real_param(
        "blade.GJ",
        "N.m2",
        s.gj,
        Some(1e-9),
        "Torsional stiffness GJ",
    ));
    r.ea = b.add(real_param(
        "blade.EA",
        "N",
        s.ea,
        Some(1e-9),
        "Axial stiffness EA (E = 73.1 GPa times the seed's A)",
    ));
    r.k_m1_sq = b.add(real_param(
        "blade.k_m1_sq",
        "m2",
        s.k_m1_sq,
        pos,
        "Thickness-wise mass radius of gyration squared k_m1^2",
    ));
    r.k_m2_sq = b.add(real_param(
        "blade.k_m2_sq",
        "m2",
        s.k_m2_sq,
        pos,
        "Chordwise mass radius of gyration squared k_m2^2",
    ));
    r.k_a_sq = b.add(real_param(
        "blade.k_A_sq",
        "m2",
        s.k_a_sq,
        pos,
        "Polar radius of gyration of the area k_A^2 (trapeze effect)",
    ));
    r.cg_offset = b.add(
        Variable::real(
            "blade.cg_offset",
            Kind::FixedParameter,
            "m",
            "Centre-of-mass offset e ahead of the elastic axis",
        )
        .start(s.cg_offset),
    );
    r.tension_axis_offset = b.add(
        Variable::real(
            "blade.tension_axis_offset",
            Kind::FixedParameter,
            "m",
            "Tension-axis offset e_A ahead of the elastic axis",
        )
        .start(s.tension_axis_offset),
    );
    r.eb1 = b.add(real_param(
        "blade.EB1",
        "N.m4",
        s.eb1,
        pos,
        "Section constant E B1",
    ));
    r.eb2 = b.add(
        Variable::real(
            "blade.EB2",
            Kind::FixedParameter,
            "N.m3",
            "Section constant E B2",
        )
        .start(s.eb2),
    );
    r.ec1 = b.add(real_param(
        "blade.EC1",
        "N.m4",
        s.ec1,
        pos,
        "Warping rigidity E C1 (seed: 0)",
    ));
    r.chord = b.add(real_param(
        "blade.chord",
        "m",
        s.chord,
        Some(1e-6),
        "Chord c (seed: 7.53 cm)",
    ));
    r.pretwist = b.add(
        Variable::real(
            "blade.pretwist",
            Kind::FixedParameter,
            "rad/m",
            "Built-in twist rate theta'",
        )
        .start(s.pretwist),
    );
    r.elements = b.add(
        Variable::integer(
            "blade.elements",
            Kind::FixedParameter,
            "Number of finite elements along the span",
        )
        .start(c.elements as i32)
        .range(Some(1.0), Some(2000.0)),
    );
    r.mesh_grading = b.add(
        real_param("blade.mesh_grading", "", c.mesh_grading, Some(1.0), "Ratio of the tip element's length to the root element's (refines toward the root boundary layer)")
            .range(Some(1.0), Some(1000.0)),
    );
    r.structural_damping = b.add(
        real_param(
            "blade.structural_damping",
            "s",
            c.structural_damping,
            pos,
            "Stiffness-proportional structural damping coefficient (0: none)",
        )
        .range(pos, Some(0.999)),
    );
    r.root_offset = b.add(real_param(
        "hub.blade_root_offset",
        "m",
        c.root_offset,
        pos,
        "Hingeless hub: radial distance of the blade root from the shaft (seed: 0). Articulated: P, from the pitch bearing to the blade root",
    ));
}

/// The hub: type, hinges, pitch horn, and what holds the horn.
fn hub(b: &mut Builder, r: &mut Refs) {
    let c = BladeConfig::default();
    let pos = Some(0.0);
    r.hub_type = b.add(
        Variable::enumeration(
            "hub.type",
            Kind::FixedParameter,
            &HubType::TYPE,
            "Hingeless (cantilever) or fully articulated hub",
        )
        .start(HubType::Hingeless.value()),
    );
    let hub_len = |name: &str, start: f64, desc: &str| {
        real_param(name, "m", start, pos, desc).range(pos, Some(c.length))
    };
    r.flap_hinge_offset = b.add(hub_len(
        "hub.flap_hinge_offset",
        DEFAULT_FLAP_HINGE_OFFSET,
        "E*: distance of the flap hinge from the shaft (articulated hub)",
    ));
    r.lag_hinge_offset = b.add(hub_len(
        "hub.lag_hinge_offset",
        DEFAULT_LAG_HINGE_OFFSET,
        "F: distance of the lag hinge outboard of the flap hinge (articulated hub)",
    ));
    r.pitch_link_offset = b.add(hub_len(
        "hub.pitch_link_offset",
        DEFAULT_PITCH_LINK_OFFSET,
        "L: distance of the pitch bearing and pitch horn outboard of the lag hinge (articulated hub)",
    ));
    r.pitch_horn_length = b.add(hub_len(
        "hub.pitch_horn_length",
        DEFAULT_PITCH_HORN_LENGTH,
        "d: pitch horn toward the leading edge at the pitch bearing; the rigid pitch link, or the device (device.pitch_link), at its tip holds the root pitch (articulated hub; 0: no link, the root pitch is the controls')",
    ));
    let hinge_param = |name: &str, unit: &'static str, desc: &str| {
        real_param(name, unit, 0.0, pos, desc).range(pos, Some(1e9))
    };
    r.flap_hinge_stiffness = b.add(hinge_param(
        "hub.flap_hinge_stiffness",
        "N.m/rad",
        "Spring about the flap hinge (articulated hub; 0: none)",
    ));
    r.flap_hinge_damping = b.add(hinge_param(
        "hub.flap_hinge_damping",
        "N.m.s/rad",
        "Damper about the flap hinge (articulated hub; 0: none)",
    ));
    r.lag_hinge_stiffness = b.add(hinge_param(
        "hub.lag_hinge_stiffness",
        "N.m/rad",
        "Spring about the lag hinge (articulated hub; 0: none)",
    ));
    r.lag_damper = b.add(hinge_param(
        "hub.lag_damper",
        "N.m.s/rad",
        "Lag damper about the lag hinge (articulated hub; 0: none)",
    ));
    r.pitch_link_type = b.add(
        Variable::enumeration(
            "device.pitch_link",
            Kind::FixedParameter,
            &PitchLinkType::TYPE,
            "What holds the pitch horn's tip (articulated hub): a rigid pitch link, or the impedance control device",
        )
        .start(PitchLinkType::Rigid.value()),
    );
    let mut device_vars = device_table::parameter_variables().into_iter();
    r.device_first = b.add(device_vars.next().expect("device.mode"));
    for v in device_vars {
        b.add(v);
    }
    r.swashplate_type = b.add(
        Variable::enumeration(
            "device.swashplate",
            Kind::FixedParameter,
            &Swashplate::TYPE,
            "Where the device's swashplate is (device.pitch_link = device): integrated here, or another model's, coupled through swashplate.position_input, swashplate.velocity_input and pitch_link.force",
        )
        .start(Swashplate::Internal.value()),
    );
}

/// The environment, rotor speed, initial state and solver.
fn rotor(b: &mut Builder, r: &mut Refs) {
    let c = BladeConfig::default();
    let pos = Some(0.0);
    r.gravity = b.add(
        real_param(
            "environment.gravity",
            "m/s2",
            c.gravity,
            pos,
            "Gravity along the hub's -Z axis (0: off, the default)",
        )
        .range(pos, Some(999.0)),
    );
    r.speed_mode = b.add(
        Variable::enumeration(
            "rotor.speed_mode",
            Kind::FixedParameter,
            &RotorSpeedMode::TYPE,
            "Source of the rotor speed: the built-in start-up schedule or the inputs",
        )
        .start(RotorSpeedMode::Schedule.value()),
    );
    let spin = SpinUp::default();
    r.spinup_acceleration = b.add(
        Variable::real(
            "rotor.spinup_acceleration",
            Kind::FixedParameter,
            "rad/s2",
            "Angular acceleration of the start-up schedule (seed: 20.6 rad/s^2)",
        )
        .start(spin.acceleration)
        .range(Some(-1e4), Some(1e4)),
    );
    r.spinup_duration = b.add(real_param(
        "rotor.spinup_duration",
        "s",
        spin.duration,
        pos,
        "Duration of the start-up; constant speed afterwards (seed: 10 s)",
    ));
    r.initial_state = b.add(Variable::enumeration("initial.state", Kind::FixedParameter, &InitialState::TYPE, "How the blade starts: undeformed at rest, or in the static equilibrium at the start speed").start(InitialState::Undeformed.value()));
    r.solver_step = b.add(
        real_param(
            "solver.step",
            "s",
            c.solver.step,
            Some(1e-7),
            "Largest internal time step of the generalized-alpha integrator (seed: 1 ms)",
        )
        .range(Some(1e-7), Some(0.1)),
    );
    r.rho_inf = b.add(
        real_param("solver.rho_inf", "", c.solver.rho_inf, pos, "Spectral radius at infinite frequency of the generalized-alpha scheme (1: no numerical damping)")
            .range(pos, Some(1.0)),
    );
    r.newton_tolerance = b.add(
        real_param(
            "solver.newton_tolerance",
            "",
            c.solver.newton_tolerance,
            Some(1e-12),
            "Newton tolerance as a fraction of the blade's weight m R g",
        )
        .range(Some(1e-12), Some(0.5)),
    );
}

/// The the modes reported as calculated parameters.
fn modes(b: &mut Builder, r: &mut Refs) {
    let pos = Some(0.0);
    r.modes_rotor_speed = b.add(
        real_param("modes.rotor_speed", "rad/s", 206.0, pos, "Rotor speed at which the mode[k] frequencies and damping ratios are computed (linearization about the static equilibrium at the start's collective, with the aerodynamics when on)")
            .range(pos, Some(1e4)),
    );
    for k in 0..MODE_COUNT {
        let n = k + 1;
        r.modes[k] = [
            b.add(Variable::real(
                format!("mode[{n}].frequency"),
                Kind::CalculatedParameter,
                "Hz",
                &format!(
                    "Damped natural frequency of mode {n} at modes.rotor_speed (rotating frame)"
                ),
            )),
            b.add(Variable::real(
                format!("mode[{n}].damping_ratio"),
                Kind::CalculatedParameter,
                "",
                &format!("Damping ratio of mode {n} at modes.rotor_speed"),
            )),
            b.add(Variable::enumeration(
                format!("mode[{n}].kind"),
                Kind::CalculatedParameter,
                &ModeKind::TYPE,
                &format!("Motion that dominates mode {n}"),
            )),
        ];
    }
}

/// The aerodynamics: strip theory, inflow, higher-harmonic excitation.
fn aero(b: &mut Builder, r: &mut Refs) {
    let pos = Some(0.0);
    let a = AeroConfig::default();
    r.aero_enabled = b.add(
        Variable::boolean(
            "aero.enabled",
            Kind::FixedParameter,
            "Quasi-steady hover aerodynamics (strip theory, uniform dynamic inflow) on",
        )
        .start(a.enabled),
    );
    r.air_density = b.add(
        real_param(
            "aero.air_density",
            "kg/m3",
            a.air_density,
            pos,
            "Air density rho",
        )
        .range(pos, Some(10.0)),
    );
    r.lift_slope = b.add(
        real_param(
            "aero.lift_slope",
            "1/rad",
            a.lift_slope,
            pos,
            "Lift-curve slope a of the section (thin airfoil: 2 pi)",
        )
        .range(pos, Some(20.0)),
    );
    r.drag_coefficient = b.add(
        real_param(
            "aero.drag_coefficient",
            "",
            a.drag_coefficient,
            pos,
            "Profile drag coefficient cd0",
        )
        .range(pos, Some(1.0)),
    );
    r.drag_coefficient_1 = b.add(
        Variable::real(
            "aero.drag_coefficient_1",
            Kind::FixedParameter,
            "1/rad",
            "Linear profile drag term cd1 (cd = cd0 + cd1 alpha + cd2 alpha^2)",
        )
        .start(a.drag_coefficient_1)
        .range(Some(-10.0), Some(10.0)),
    );
    r.drag_coefficient_2 = b.add(
        real_param(
            "aero.drag_coefficient_2",
            "",
            a.drag_coefficient_2,
            pos,
            "Quadratic profile drag term cd2, 1/rad^2",
        )
        .range(pos, Some(100.0)),
    );
    r.ac_offset = b.add(
        Variable::real(
            "aero.ac_offset",
            Kind::FixedParameter,
            "m",
            "Aerodynamic centre ahead of the elastic axis (at most one chord either way)",
        )
        .start(a.ac_offset)
        .range(Some(-1.0), Some(1.0)),
    );
    r.tip_loss = b.add(
        Variable::boolean(
            "aero.tip_loss",
            Kind::FixedParameter,
            "Prandtl tip-loss factor on lift and induced drag",
        )
        .start(a.tip_loss),
    );
    r.inflow_time_constant = b.add(
        real_param(
            "aero.inflow_time_constant",
            "s",
            a.inflow_time_constant,
            pos,
            "Time constant of the first-order uniform inflow (0: quasi-steady momentum inflow)",
        )
        .range(pos, Some(10.0)),
    );
    r.blade_count = b.add(
        Variable::integer("rotor.blade_count", Kind::FixedParameter, "Blades of the rotor: solidity and the thrust the momentum inflow sees (the FMU simulates one blade)")
            .start(a.blade_count as i32)
            .range(Some(1.0), Some(12.0)),
    );
    r.hh_amplitude = b.add(Variable::real("aero.hh_amplitude", Kind::FixedParameter, "N/m", "Higher-harmonic flap load at the tip, A (x/R)^2 cos(N psi + phase): stands for the N/rev vibratory loads").start(a.hh_amplitude).range(Some(-1e5), Some(1e5)));
    r.hh_harmonic = b.add(
        Variable::integer(
            "aero.hh_harmonic",
            Kind::FixedParameter,
            "Harmonic number N (per rev) of the higher-harmonic load",
        )
        .start(a.hh_harmonic as i32)
        .range(Some(1.0), Some(64.0)),
    );
    r.hh_phase = b.add(
        Variable::real(
            "aero.hh_phase",
            Kind::FixedParameter,
            "rad",
            "Phase of the higher-harmonic load",
        )
        .start(a.hh_phase)
        .range(Some(-100.0), Some(100.0)),
    );
}
