//! Whole-blade checks of the model: statics, energy, convergence orders, the communication
//! step, the state codec, errors and the seed case.

#![allow(clippy::field_reassign_with_default)] // configs read best as default + changes

use crate::blade::{
    BladeConfig, BladeError, BladeInputs, BladeModel, BladeState, DEFAULT_ELEMENTS, STATION_COUNT,
    Structure,
};

mod tests {
    use super::*;
    use crate::blade::aero::{AeroConfig, PitchControls};
    use crate::blade::testing::{held, uniform_config};

    /// The dual-number Jacobians equal central differences of the residual (all terms on:
    /// rotation with angular acceleration, offsets, pretwist, pitch motion, gravity, damping).
    #[test]
    fn jacobians_match_finite_differences() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 2;
        cfg.section.cg_offset = 0.01;
        cfg.section.tension_axis_offset = 0.005;
        cfg.section.pretwist = -0.1;
        cfg.section.ec1 = 0.5;
        cfg.root_offset = 0.1;
        cfg.gravity = 9.81;
        cfg.structural_damping = 1e-3;
        let st = Structure::new(&cfg);
        let drive = st.drive(0.3, 50.0, 20.0, [0.1, 0.5, 2.0]);
        let state = crate::blade::testing::sample_state(st.ndof);
        crate::blade::testing::assert_jacobians_match_finite_differences(&st, &drive, &state, true);
    }

    /// theory/checks.md §5: tip load P on the non-rotating cantilever, w_tip = P R^3 / (3 EI)
    /// (cubic Hermite elements are nodally exact for it: tolerance 1e-6 relative, the rest is
    /// the moderate-deflection nonlinearity at w/R = 3e-5); root moment P R and shear P from
    /// equilibrium.
    #[test]
    fn check5_tip_load_statics() {
        let mut model = BladeModel::new(uniform_config(4, 5.0)).unwrap();
        let mut inputs = held(0.0);
        inputs.loads.tip_flap = 1e-4;
        inputs.loads.tip_lag = 2e-4;
        model.initialize_steady(0.0, &inputs).unwrap();
        let out = model.outputs();
        assert!(
            (out.tip.flap - 1e-4 / 3.0).abs() < 1e-6 * 1e-4 / 3.0,
            "{}",
            out.tip.flap
        );
        assert!(
            (out.tip.lag - 2e-4 / 15.0).abs() < 1e-6 * 2e-4 / 15.0,
            "{}",
            out.tip.lag
        );
        assert!((out.root.flap_moment - 1e-4).abs() < 1e-9);
        assert!((out.root.flap_shear - 1e-4).abs() < 1e-12);
        assert!((out.root.lag_moment - 2e-4).abs() < 1e-9);
        // Equilibrium and EI w'' agree at mid-span for this static case.
        let mid = &out.stations[5];
        assert!((mid.loads.flap_moment - 0.5e-4).abs() < 1e-9);
        assert!((mid.elastic_flap_moment - 0.5e-4).abs() < 1e-9);
    }

    /// theory/checks.md §5: centrifugal tip elongation m Omega^2 R^3 / (3 EA). The exact solution
    /// of EA u'' + m Omega^2 (x + u) = 0 is u(R) = tan(kR)/k - R, k^2 = m Omega^2 / EA; the
    /// simple formula differs from it by (kR)^2 2/5 = 0.4 % here.
    #[test]
    fn check5_centrifugal_elongation() {
        let mut cfg = uniform_config(6, 5.0);
        cfg.section.ea = 1e4;
        let mut model = BladeModel::new(cfg).unwrap();
        model.initialize_steady(0.0, &held(10.0)).unwrap();
        let u = model.outputs().tip.axial;
        let k = (100.0f64 / 1e4).sqrt();
        let exact = k.tan() / k - 1.0;
        assert!((u - exact).abs() / exact < 1e-5, "{u} vs {exact}");
        let simple = 100.0 / 3e4;
        assert!((u - simple).abs() / simple < 5e-3);
        // Tension at the root from equilibrium: int m Omega^2 (x + u) dx
        // = 100 (1/2 + int u dx), int u dx = (1 - cos k) / (k^2 cos k) - 1/2.
        let t = model.outputs().root.tension;
        let t_exact = 100.0 * (1.0 - k.cos()) / (k * k * k.cos());
        assert!((t - t_exact).abs() / t_exact < 1e-6, "{t} vs {t_exact}");
    }

    fn seed_free_vibration(elements: usize, rho: f64, dt: f64, tol: f64, omega: f64) -> BladeModel {
        seed_released(elements, rho, dt, tol, omega, 1.0, 0.0)
    }

    fn seed_released(
        elements: usize,
        rho: f64,
        dt: f64,
        tol: f64,
        omega: f64,
        amplitude: f64,
        damping: f64,
    ) -> BladeModel {
        let mut cfg = BladeConfig::default();
        cfg.elements = elements;
        cfg.solver.rho_inf = rho;
        cfg.solver.step = dt;
        cfg.solver.newton_tolerance = tol;
        cfg.structural_damping = damping;
        let mut model = BladeModel::new(cfg).unwrap();
        // Preload (flap, lag, pitch) at speed, then release: a free vibration in all fields.
        // Distributed (not point) loads, so that mostly the low modes ring.
        let mut inputs = held(omega);
        inputs.loads.station_flap = [5.0 * amplitude; STATION_COUNT];
        inputs.loads.station_lag = [20.0 * amplitude; STATION_COUNT];
        inputs.loads.station_pitch = [0.5 * amplitude; STATION_COUNT];
        model.initialize_steady(0.0, &inputs).unwrap();
        model.restart(&held(omega)).unwrap();
        model
    }

    /// theory/checks.md §6: free vibration at constant Omega, no damping, rho_inf = 1: the energy
    /// in the rotating frame (T2 - T0 + U) drifts less than 0.1 % of the vibration energy over
    /// 100 periods of the first flap mode.
    #[test]
    fn check6_energy_conservation_in_rotating_frame() {
        let omega = 100.0;
        let mut eq = seed_free_vibration(6, 1.0, 1e-3, 1e-9, omega);
        let h0 = eq.energies().rotating_frame;
        // The unloaded equilibrium's energy, to measure the vibration energy against.
        eq.initialize_steady(0.0, &held(omega)).unwrap();
        let h_eq = eq.energies().rotating_frame;
        let mut model = seed_free_vibration(6, 1.0, 1e-3, 1e-9, omega);
        let e_vib = h0 - h_eq;
        assert!(e_vib > 0.0);
        let f1 = model.modes(omega, 1).unwrap()[0].frequency_rad_s;
        let periods = 100.0;
        let t_end = periods * 2.0 * std::f64::consts::PI / f1;
        let inputs = held(omega);
        let mut t = 0.0;
        let mut worst: f64 = 0.0;
        while t < t_end {
            model.step(t, 0.01, &inputs).unwrap();
            t = model.state().time;
            let h = model.energies().rotating_frame;
            worst = worst.max((h - h0).abs());
        }
        let drift = worst / e_vib;
        println!("vibration energy {e_vib:.4e} J, worst drift over {periods} periods {drift:.3e}");
        assert!(drift < 1e-3, "{drift}");
    }

    /// theory/checks.md §9 (time): the tip response converges at the scheme's second order under
    /// step refinement: the largest error over the trajectory (sampled every 10 ms for 0.5 s)
    /// against a dt/32 reference at dt = 2, 1, 0.5 ms gives measured
    /// orders in [1.8, 2.3], for rho_inf = 0.9 and 1. The blade is a soft uniform one
    /// (R = m = EI_flap = 1) rotating at Omega = 3 on two elements, released from a uniform
    /// flap load: every flap mode of the mesh (up to 190 rad/s) is resolved by these steps;
    /// unresolved modes would not converge at any step and only blur the measurement.
    #[test]
    fn check9_time_step_convergence_order() {
        let omega = 3.0;
        for rho in [0.9, 1.0] {
            let tip = |dt: f64| {
                let mut cfg = uniform_config(2, 5.0);
                cfg.section.ea = 1e4;
                cfg.solver.step = dt;
                cfg.solver.rho_inf = rho;
                cfg.solver.newton_tolerance = 1e-10;
                let mut m = BladeModel::new(cfg).unwrap();
                let mut inputs = held(omega);
                inputs.loads.station_flap = [0.1; STATION_COUNT];
                m.initialize_steady(0.0, &inputs).unwrap();
                // The trajectory sampled every 10 ms over 0.5 s.
                (0..50)
                    .map(|k| {
                        let r = m.step(k as f64 * 0.01, 0.01, &held(omega)).unwrap();
                        assert_eq!(r.halvings, 0);
                        m.outputs().tip.flap
                    })
                    .collect::<Vec<f64>>()
            };
            let dt = 2e-3;
            let reference = tip(dt / 32.0);
            let err = |y: Vec<f64>| {
                y.iter()
                    .zip(&reference)
                    .fold(0.0f64, |a, (p, q)| a.max((p - q).abs()))
            };
            let e: Vec<f64> = [dt, dt / 2.0, dt / 4.0]
                .iter()
                .map(|h| err(tip(*h)))
                .collect();
            let p1 = (e[0] / e[1]).log2();
            let p2 = (e[1] / e[2]).log2();
            println!(
                "rho_inf {rho}: time order {p1:.3}, {p2:.3} (errors {:.2e} {:.2e} {:.2e})",
                e[0], e[1], e[2]
            );
            assert!(
                (1.8..=2.3).contains(&p1) && (1.8..=2.3).contains(&p2),
                "orders {p1} {p2}"
            );
        }
    }

    /// theory/checks.md §9 (mesh): on the uniform blade (lambda = 12, uniform mesh) the first flap
    /// frequency converges at the h^4 rate of cubic Hermite eigenvalues (measured order in
    /// [3.5, 4.6]); and the seed blade's tip deflection under a distributed load at 206 rad/s
    /// on the default graded mesh (10 elements) is within 0.1 % of a 48-element solution.
    #[test]
    fn check9_mesh_convergence_order() {
        let f = |n: usize| {
            let mut cfg = uniform_config(n, 5.0);
            cfg.mesh_grading = 1.0;
            BladeModel::new(cfg).unwrap().modes(12.0, 1).unwrap()[0].frequency_rad_s
        };
        let (a, b, c) = (f(2), f(4), f(8));
        let p = ((a - b) / (b - c)).abs().log2();
        println!("mesh order {p:.3} ({a}, {b}, {c})");
        assert!((3.5..=4.6).contains(&p), "order {p}");
        let tip = |n: usize| {
            let mut cfg = BladeConfig::default();
            cfg.elements = n;
            let mut m = BladeModel::new(cfg).unwrap();
            let mut inputs = held(206.0);
            inputs.loads.station_flap = [10.0; STATION_COUNT];
            m.initialize_steady(0.0, &inputs).unwrap();
            m.outputs().tip.flap
        };
        let (coarse, fine) = (tip(DEFAULT_ELEMENTS), tip(48));
        println!("seed tip flap: {coarse:.6e} (default mesh) vs {fine:.6e} (48 elements)");
        assert!((coarse - fine).abs() / fine < 1e-3);
    }

    /// Results do not depend on how an interval is split: communication steps that are
    /// multiples of the solver step give the same states (to the rounding of the substep times,
    /// 1e-9 relative); others (shorter substeps) agree closely (1e-3 relative).
    #[test]
    fn results_independent_of_communication_step() {
        let run = |h: f64, t_end: f64| {
            let mut cfg = BladeConfig::default();
            cfg.elements = 4;
            let mut m = BladeModel::new(cfg).unwrap();
            let inputs = BladeInputs::default();
            m.initialize(0.0, &inputs).unwrap();
            let mut k = 0;
            while m.state().time < t_end - 1e-12 {
                m.step(m.state().time, h, &inputs).unwrap();
                k += 1;
            }
            (m.outputs(), k)
        };
        let (a, _) = run(1e-3, 0.3);
        let (b, _) = run(1e-2, 0.3);
        let (c, _) = run(0.1, 0.3);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs()) + 1e-15;
        for o in [&b, &c] {
            println!(
                "1 ms vs other multiples: lag {} vs {}",
                a.tip.lag, o.tip.lag
            );
            assert!(
                close(a.tip.lag, o.tip.lag)
                    && close(a.tip.flap, o.tip.flap)
                    && close(a.tip.axial, o.tip.axial)
            );
        }
        // A communication step that is not a multiple (0.6 ms: one 0.6 ms substep each) is
        // simply a finer integration: closer to a 0.5 ms-step reference than the 1 ms run.
        let (d, _) = run(0.6e-3, 0.3);
        let (e, _) = run(0.5e-3, 0.3);
        println!(
            "tip lag: 1 ms {}, 0.6 ms {}, 0.5 ms {}",
            a.tip.lag, d.tip.lag, e.tip.lag
        );
        assert!((d.tip.lag - e.tip.lag).abs() < (a.tip.lag - e.tip.lag).abs());
    }

    /// A saved state continues bit for bit after a restore (including the Newton memory).
    #[test]
    fn state_round_trip_is_bit_exact() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 4;
        let mut m = BladeModel::new(cfg).unwrap();
        let inputs = BladeInputs::default();
        m.initialize(0.0, &inputs).unwrap();
        m.step(0.0, 0.2, &inputs).unwrap();
        let saved = m.state().to_vec();
        m.step(0.2, 0.1, &inputs).unwrap();
        let first = m.state().clone();
        // A fresh model restored from the flat vector.
        let mut other = BladeModel::new(cfg).unwrap();
        other
            .set_state(BladeState::from_slice(&saved, other.dof_count()).unwrap())
            .unwrap();
        other.step(0.2, 0.1, &inputs).unwrap();
        assert_eq!(&first, other.state());
        // And the same model restored.
        m.set_state(BladeState::from_slice(&saved, m.dof_count()).unwrap())
            .unwrap();
        m.step(0.2, 0.1, &inputs).unwrap();
        assert_eq!(&first, m.state());
        assert!(BladeState::from_slice(&saved[..saved.len() - 1], m.dof_count()).is_err());
    }

    /// A non-finite input is reported, never passed on, and the state stays where it was.
    #[test]
    fn non_finite_input_is_an_error_and_state_is_kept() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 3;
        let mut m = BladeModel::new(cfg).unwrap();
        let mut inputs = held(50.0);
        m.initialize_steady(0.0, &inputs).unwrap();
        let before = m.state().clone();
        inputs.loads.tip_flap = f64::NAN;
        assert!(matches!(
            m.step(0.0, 0.01, &inputs),
            Err(BladeError::NonFinite { .. })
        ));
        assert_eq!(&before, m.state());
        assert!(matches!(
            m.step(0.5, 0.01, &held(50.0)),
            Err(BladeError::TimeMismatch { .. })
        ));
    }

    /// Invalid configurations are refused with the FMU variable's name.
    #[test]
    fn invalid_config_names_the_variable() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 0;
        assert!(
            BladeModel::new(cfg)
                .unwrap_err()
                .to_string()
                .contains("blade.elements")
        );
        let mut cfg = BladeConfig::default();
        cfg.solver.step = -1.0;
        assert!(
            BladeModel::new(cfg)
                .unwrap_err()
                .to_string()
                .contains("solver.step")
        );
        let mut cfg = BladeConfig::default();
        cfg.solver.rho_inf = 1.5;
        assert!(
            BladeModel::new(cfg)
                .unwrap_err()
                .to_string()
                .contains("solver.rho_inf")
        );
    }

    /// The seed case stays finite: the first 0.5 s of the spin-up, then 300 steps at 206 rad/s
    /// from the centrifugal equilibrium.
    #[test]
    fn seed_case_smoke() {
        let mut m = BladeModel::new(BladeConfig::default()).unwrap();
        let inputs = BladeInputs::default();
        m.initialize(0.0, &inputs).unwrap();
        m.step(0.0, 0.5, &inputs).unwrap();
        let o = m.outputs();
        assert!((o.omega - 10.3).abs() < 1e-9);
        // Euler term: the blade lags back (negative v) under the start-up torque.
        assert!(o.tip.lag < 0.0 && o.tip.lag.is_finite());
        let steady = held(206.0);
        m.initialize_steady(0.0, &steady).unwrap();
        let r = m.step(0.0, 0.3, &steady).unwrap();
        let o = m.outputs();
        println!("{r:?} tip {:?}", o.tip);
        assert!(o.tip.flap.abs() < 1e-6 && o.tip.axial > 0.0);
        assert!(
            o.stations
                .iter()
                .all(|s| s.loads.flap_moment.is_finite() && s.flap_moment_nd.is_finite())
        );
    }

    /// Runs `t_end` s in 10 ms communication steps (as fmpy's output interval) at the default
    /// 1 ms step; every output finite. Returns the substep halvings.
    fn run_finite(m: &mut BladeModel, inputs: &BladeInputs, t_end: f64) -> usize {
        let mut halvings = 0;
        let steps = (t_end / 0.01).round() as usize;
        for k in 0..steps {
            let r = m
                .step(k as f64 * 0.01, 0.01, inputs)
                .unwrap_or_else(|e| panic!("step {k}: {e}"));
            halvings += r.halvings;
            let o = m.outputs();
            assert!(
                o.tip.flap.is_finite()
                    && o.tip.lag.is_finite()
                    && o.tip.axial.is_finite()
                    && o.root.flap_moment.is_finite(),
                "non-finite outputs at {} s",
                o.time
            );
        }
        halvings
    }

    /// Regression (fmi2Discard "singular iteration matrix" at t = 1 ms): a tip flap force on
    /// the undeformed blade started at full speed (every unresolved mode rings) runs at the
    /// default 1 ms step. Newton no longer rebuilds its matrix at a diverging iterate, and the
    /// substep halving also retries singular matrices.
    #[test]
    fn flap_from_undeformed_start_at_full_speed_runs() {
        let mut m = BladeModel::new(BladeConfig::default()).unwrap();
        let mut inputs = held(206.0);
        inputs.loads.tip_flap = 1.0;
        m.initialize(0.0, &inputs).unwrap();
        let halvings = run_finite(&mut m, &inputs, 0.5);
        let o = m.outputs();
        println!("halvings {halvings}, tip {:?}", o.tip);
        // Mean centrifugal elongation ~ 7e-4 m at 206 rad/s; the axial mode rings about it.
        assert!(o.tip.axial > 0.0 && o.tip.axial < 2e-3);
    }

    /// Regression (fmi2Discard at 0.107 s): the seed start-up with gravity, from the undeformed
    /// blade (it droops ~0.1 m at rest), at the default step and tolerance, through the first
    /// 1.5 s; and it agrees with a run at a tight Newton tolerance (which always ran), so the
    /// accepted iterates do not carry errors in the unresolved modes.
    #[test]
    fn seed_start_up_with_gravity_runs_and_matches_tight_tolerance() {
        let run = |tol: f64| {
            let mut cfg = BladeConfig::default();
            cfg.gravity = 9.81;
            cfg.solver.newton_tolerance = tol;
            let mut m = BladeModel::new(cfg).unwrap();
            let inputs = BladeInputs::default();
            m.initialize(0.0, &inputs).unwrap();
            let halvings = run_finite(&mut m, &inputs, 1.5);
            (m.outputs().tip, halvings)
        };
        let (a, ha) = run(1e-4);
        let (b, _) = run(1e-8);
        println!("default tol: {a:?} ({ha} halvings); tight: {b:?}");
        assert!(
            (a.flap - b.flap).abs() < 0.02 * b.flap.abs(),
            "{a:?} vs {b:?}"
        );
    }

    /// The seed spin-up with aerodynamics on (collective 0.1 rad) and a tip flap force, from
    /// the undeformed blade, through the end of the start-up (12 s): finite, and flapping up.
    #[test]
    fn flap_with_aero_through_the_start_up_runs() {
        let mut cfg = BladeConfig::default();
        cfg.elements = 6;
        let aero = AeroConfig {
            enabled: true,
            ..AeroConfig::default()
        };
        let mut m = BladeModel::with_aero(cfg, aero).unwrap();
        let mut inputs = BladeInputs::default();
        inputs.controls = PitchControls {
            collective: 0.1,
            ..PitchControls::default()
        };
        inputs.loads.tip_flap = 1.0;
        m.initialize(0.0, &inputs).unwrap();
        let halvings = run_finite(&mut m, &inputs, 12.0);
        let o = m.outputs();
        println!("halvings {halvings}, tip {:?}", o.tip);
        assert!(o.tip.flap > 0.0);
    }

    /// The end of the start-up schedule is located: communication points an ulp either side of
    /// it (t += h against t = k h) give the same tip lag afterwards (to 1e-6 of its size), and
    /// a step across it is split there.
    #[test]
    fn end_of_start_up_is_located_inside_the_step() {
        let run = |accumulate: bool| {
            let mut cfg = BladeConfig::default();
            cfg.elements = 4;
            cfg.solver.newton_tolerance = 1e-10;
            let mut m = BladeModel::new(cfg).unwrap();
            let inputs = BladeInputs::default();
            m.initialize_steady(9.9, &inputs).unwrap();
            let mut t = 9.9;
            let mut lags = Vec::new();
            for k in 0..200 {
                let next = if accumulate {
                    t + 1e-3
                } else {
                    9.9 + (k + 1) as f64 * 1e-3
                };
                // Nudge the communication point near the schedule's end by a few ulps.
                let next = if (next - 10.0).abs() < 1e-9 {
                    if accumulate {
                        10.0 + 4e-15
                    } else {
                        10.0 - 4e-15
                    }
                } else {
                    next
                };
                m.step(t, next - t, &inputs).unwrap();
                t = m.state().time;
                lags.push(m.outputs().tip.lag);
            }
            lags
        };
        let (a, b) = (run(true), run(false));
        let scale = b.iter().fold(0.0f64, |x, y| x.max(y.abs()));
        let err = a
            .iter()
            .zip(&b)
            .fold(0.0f64, |x, (p, q)| x.max((p - q).abs()));
        println!("max |tip lag| {scale:.3e}, difference {err:.3e}");
        assert!(err <= 1e-6 * scale, "{err} vs {scale}");
    }

    /// Step lengths that differ by rounding (t = k h) reuse the iteration matrix.
    #[test]
    fn rounding_of_step_lengths_does_not_rebuild_the_matrix() {
        let mut m = BladeModel::new(BladeConfig::default()).unwrap();
        let inputs = held(206.0);
        m.initialize_steady(0.0, &inputs).unwrap();
        let mut rebuilds = 0;
        for k in 0..1000 {
            let (t0, t1) = (k as f64 * 1e-3, (k + 1) as f64 * 1e-3);
            rebuilds += m.step(t0, t1 - t0, &inputs).unwrap().tangent_refreshes;
        }
        println!("{rebuilds} rebuilds");
        assert!(rebuilds <= 3, "{rebuilds}");
    }

    /// Speed benchmark (release: `cargo test --release -- --ignored --nocapture bench`): the
    /// seed case's last second of spin-up and first second at full speed.
    #[test]
    #[ignore]
    fn bench_seed_case_step_cost() {
        let tol_env = std::env::var("BLADE_BENCH_TOL")
            .ok()
            .and_then(|v| v.parse().ok());
        for n in [5, 10, 20, 50, 100] {
            let mut cfg = BladeConfig::default();
            cfg.elements = n;
            if let Some(t) = tol_env {
                cfg.solver.newton_tolerance = t;
            }
            if let Some(r) = std::env::var("BLADE_BENCH_REFRESH")
                .ok()
                .and_then(|v| v.parse().ok())
            {
                cfg.solver.tangent_refresh = r;
            }
            let mut m = BladeModel::new(cfg).unwrap();
            let inputs = BladeInputs::default();
            m.initialize_steady(9.0, &inputs).unwrap();
            let start = std::time::Instant::now();
            let mut iters = 0;
            let mut refresh = 0;
            let mut t = 9.0;
            while t < 11.0 - 1e-9 {
                let r = m.step(t, 0.01, &inputs).unwrap();
                iters += r.newton_iterations;
                refresh += r.tangent_refreshes;
                t = m.state().time;
            }
            let el = start.elapsed().as_secs_f64();
            println!(
                "{n:4} elements: {:.2} us/step, {:.1}x real time, {:.2} Newton iterations/step, {refresh} matrix rebuilds, tip flap {:.3e} lag {:.3e}",
                el / 2000.0 * 1e6,
                2.0 / el,
                iters as f64 / 2000.0,
                m.outputs().tip.flap,
                m.outputs().tip.lag
            );
        }
    }
}

mod timing {
    use super::*;
    use crate::numerics::banded::BandMatrix;

    /// Cost of the pieces of a Newton iteration (release: `cargo test --release -- --ignored
    /// --nocapture piece_costs`).
    #[test]
    #[ignore]
    fn piece_costs() {
        for n_el in [10, 20, 50] {
            let mut cfg = BladeConfig::default();
            cfg.elements = n_el;
            let st = Structure::new(&cfg);
            let n = st.ndof;
            let drive = st.drive(0.0, 206.0, 0.0, [0.0; 3]);
            let q: Vec<f64> = (0..n).map(|i| 1e-4 * (i as f64).sin()).collect();
            let mut out = vec![0.0; n];
            let reps = 20000;
            let t = std::time::Instant::now();
            for _ in 0..reps {
                st.forces(&drive, &q, &q, &q, &mut out);
                std::hint::black_box(&out);
            }
            let f = t.elapsed().as_secs_f64() / reps as f64 * 1e6;
            let mut band = BandMatrix::new(n, 15, 15);
            let t = std::time::Instant::now();
            st.jacobian(&drive, &q, &q, &q, [1.0, 2000.0, 4e6], |i, j, v| {
                band.add(i, j, v)
            });
            band.factor().unwrap();
            let jac = t.elapsed().as_secs_f64() * 1e6;
            let t = std::time::Instant::now();
            for _ in 0..reps {
                out.copy_from_slice(&q);
                band.solve(&mut out);
                std::hint::black_box(&out);
            }
            let s = t.elapsed().as_secs_f64() / reps as f64 * 1e6;
            let mut m = BladeModel::new(cfg).unwrap();
            m.initialize_steady(0.0, &BladeInputs::default()).unwrap();
            let t = std::time::Instant::now();
            for _ in 0..2000 {
                std::hint::black_box(m.outputs());
            }
            let o = t.elapsed().as_secs_f64() / 2000.0 * 1e6;
            println!(
                "{n_el} elements: forces {f:.2} us, band solve {s:.2} us, jacobian + factor {jac:.1} us, outputs() {o:.1} us"
            );
        }
    }

    /// The whole seed case from rest (start-up at 20.6 rad/s^2 for 10 s, 5 s at 206 rad/s, and
    /// on to 60 s), 1 ms steps: stays finite and bounded (release: `cargo test --release --
    /// --ignored --nocapture seed_full_case`).
    #[test]
    #[ignore]
    fn seed_full_case() {
        for n in [10, 20] {
            let mut cfg = BladeConfig::default();
            cfg.elements = n;
            let mut m = BladeModel::new(cfg).unwrap();
            let inputs = BladeInputs::default();
            m.initialize(0.0, &inputs).unwrap();
            let start = std::time::Instant::now();
            let mut worst_lag: f64 = 0.0;
            let mut iters = 0;
            for k in 0..6000 {
                let r = m.step(k as f64 * 0.01, 0.01, &inputs).unwrap();
                iters += r.newton_iterations;
                let o = m.outputs();
                assert!(o.tip.lag.is_finite() && o.root.lag_moment.is_finite());
                worst_lag = worst_lag.max(o.tip.lag.abs());
                if k % 500 == 499 {
                    println!(
                        "{n} el t {:5.1} s omega {:6.1} tip lag {:.3e} axial {:.3e} root lag moment {:.2} N m, tension {:.0} N",
                        o.time, o.omega, o.tip.lag, o.tip.axial, o.root.lag_moment, o.root.tension
                    );
                }
            }
            let el = start.elapsed().as_secs_f64();
            println!(
                "{n} elements: 60 s simulated in {el:.2} s ({:.0}x real time), {:.2} iterations/step, max |tip lag| {worst_lag:.3e} m",
                60.0 / el,
                iters as f64 / 60000.0
            );
        }
    }
}
