//! From RotorBlade's values to the blade's configuration and inputs: each Enumeration read as
//! its Rust enum ([`super::enums`]).

use super::RotorBlade;
use super::enums::{HubType, PitchLinkType, RotorSpeedMode};
use super::refs::Refs;
use crate::blade::PitchRestraint;
use crate::blade::hub::{ArticulatedHub, Hinge};
use crate::blade::{
    AeroConfig, BladeConfig, BladeInputs, ExternalLoads, PitchControls, RotorSpeed, STATION_COUNT,
    SectionProperties, SolverSettings,
};
use crate::device::{DeviceParameters, Swashplate};
use crate::fmi::model::Values;
use crate::models::device_table;

pub(super) fn config(values: &Values, r: &Refs) -> Result<BladeConfig, String> {
    let v = |vr: u32| values.real(vr);
    let defaults = BladeConfig::default();
    let hub: HubType = values.enumeration(r.hub_type);
    let with_device =
        values.enumeration::<PitchLinkType>(r.pitch_link_type) == PitchLinkType::Device;
    if with_device && hub != HubType::Articulated {
        return Err(
            "device.pitch_link = device needs hub.type = articulated (the device acts on the pitch horn of the articulated hub)"
                .into(),
        );
    }
    let swashplate: Swashplate = values.enumeration(r.swashplate_type);
    if swashplate == Swashplate::External && !with_device {
        return Err(
            "device.swashplate = external needs device.pitch_link = device (the external swashplate is the device's)"
                .into(),
        );
    }
    let device = if with_device {
        DeviceParameters {
            swashplate,
            ..device_table::parameters_from(values, r.device_first)?
        }
    } else {
        DeviceParameters::default()
    };
    Ok(BladeConfig {
        length: v(r.length),
        section: SectionProperties {
            mass_per_length: v(r.mass_per_length),
            cg_offset: v(r.cg_offset),
            k_m1_sq: v(r.k_m1_sq),
            k_m2_sq: v(r.k_m2_sq),
            ea: v(r.ea),
            ei_flap: v(r.ei_flap),
            ei_lag: v(r.ei_lag),
            gj: v(r.gj),
            k_a_sq: v(r.k_a_sq),
            tension_axis_offset: v(r.tension_axis_offset),
            eb1: v(r.eb1),
            eb2: v(r.eb2),
            ec1: v(r.ec1),
            chord: v(r.chord),
            pretwist: v(r.pretwist),
        },
        elements: values.integer(r.elements).max(0) as usize,
        mesh_grading: v(r.mesh_grading),
        structural_damping: v(r.structural_damping),
        root_offset: v(r.root_offset),
        articulated: (hub == HubType::Articulated).then(|| ArticulatedHub {
            flap_hinge_offset: v(r.flap_hinge_offset),
            lag_hinge_offset: v(r.lag_hinge_offset),
            pitch_link_offset: v(r.pitch_link_offset),
            pitch_horn_length: v(r.pitch_horn_length),
            flap: Hinge {
                stiffness: v(r.flap_hinge_stiffness),
                damping: v(r.flap_hinge_damping),
                locked: false,
            },
            lag: Hinge {
                stiffness: v(r.lag_hinge_stiffness),
                damping: v(r.lag_damper),
                locked: false,
            },
            pitch_restraint: if with_device {
                PitchRestraint::Device(device)
            } else {
                PitchRestraint::Rigid
            },
        }),
        gravity: v(r.gravity),
        solver: SolverSettings {
            step: v(r.solver_step),
            rho_inf: v(r.rho_inf),
            newton_tolerance: v(r.newton_tolerance),
            tolerance: v(r.solver_tolerance),
            min_step: v(r.min_step),
            ..defaults.solver
        },
    })
}

pub(super) fn aero_config(values: &Values, r: &Refs) -> AeroConfig {
    let v = |vr: u32| values.real(vr);
    AeroConfig {
        enabled: values.boolean(r.aero_enabled),
        air_density: v(r.air_density),
        lift_slope: v(r.lift_slope),
        drag_coefficient: v(r.drag_coefficient),
        drag_coefficient_1: v(r.drag_coefficient_1),
        drag_coefficient_2: v(r.drag_coefficient_2),
        ac_offset: v(r.ac_offset),
        tip_loss: values.boolean(r.tip_loss),
        inflow_time_constant: v(r.inflow_time_constant),
        blade_count: values.integer(r.blade_count).max(1) as usize,
        hh_amplitude: v(r.hh_amplitude),
        hh_harmonic: values.integer(r.hh_harmonic).max(1) as usize,
        hh_phase: v(r.hh_phase),
    }
}

/// The swashplate's pitch controls from the inputs.
pub(super) fn controls(values: &Values, r: &Refs) -> PitchControls {
    PitchControls {
        collective: values.real(r.collective),
        cyclic_cos: values.real(r.cyclic_cos),
        cyclic_sin: values.real(r.cyclic_sin),
    }
}

impl RotorBlade {
    /// The blade's inputs from the values (the rotor speed from the inputs or the schedule).
    pub(super) fn inputs(&self, values: &Values) -> BladeInputs {
        let r = &self.refs;
        let mut loads = ExternalLoads {
            tip_flap: values.real(r.tip_force_flap),
            tip_lag: values.real(r.tip_force_lag),
            ..Default::default()
        };
        for k in 0..STATION_COUNT {
            let [f, l, p] = r.station_load[k];
            loads.station_flap[k] = values.real(f);
            loads.station_lag[k] = values.real(l);
            loads.station_pitch[k] = values.real(p);
        }
        BladeInputs {
            rotor: if self.speed_mode == RotorSpeedMode::Input {
                RotorSpeed::Input {
                    omega: values.real(r.omega_input),
                    omega_dot: values.real(r.omega_dot_input),
                }
            } else {
                RotorSpeed::Schedule(self.spin_up)
            },
            controls: controls(values, r),
            loads,
            swashplate: [
                values.real(r.swashplate_position_input),
                values.real(r.swashplate_velocity_input),
            ],
        }
    }
}
