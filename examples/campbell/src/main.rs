//! Campbell diagram data of the seed blade: the lowest modes of the default configuration
//! (the seed's blade, default element count) at rotor speeds 0 to 240 rad/s in steps of
//! 5 rad/s, from the linearization about the centrifugal equilibrium at each speed
//! (`BladeModel::modes`). Frequencies are damped frequencies in the rotating frame, Hz.
//!
//! `cargo run --release -p campbell -- results/campbell.csv` writes a tidy CSV (one row
//! per speed and mode: `omega_rad_s,mode,frequency_hz,damping_ratio,kind`, mode 1 the lowest at
//! that speed, kind the motion holding most of the mode's kinetic energy) and prints the modes
//! at rest and at the seed's operating speed (206 rad/s, off the grid). `examples/campbell_plot.py` draws it.

use std::error::Error;
use std::fmt::Write as _;
use std::path::PathBuf;

use rotorblade::blade::{BladeConfig, BladeModel, Mode, ModeKind};

/// Modes per rotor speed.
const MODES: usize = 8;
/// Rotor speeds, rad/s: 0, 5, ..., 240.
const OMEGA_STEP: f64 = 5.0;
const OMEGA_MAX: f64 = 240.0;
/// The seed's operating speed, rad/s.
const OPERATING: f64 = 206.0;

fn kind_name(kind: ModeKind) -> &'static str {
    match kind {
        ModeKind::Axial => "axial",
        ModeKind::Lag => "lag",
        ModeKind::Flap => "flap",
        ModeKind::Torsion => "torsion",
    }
}

fn print_modes(omega: f64, elements: usize, modes: &[Mode]) {
    println!("rotor speed {omega} rad/s ({elements} elements, rotating frame):");
    println!(
        "  {:>4} {:>8} {:>12} {:>9} {:>10}",
        "mode", "kind", "freq (Hz)", "per rev", "damping"
    );
    for (k, m) in modes.iter().enumerate() {
        let per_rev = if omega > 0.0 {
            format!("{:.3}", m.per_rev)
        } else {
            "-".into()
        };
        println!(
            "  {:>4} {:>8} {:>12.4} {:>9} {:>10.2e}",
            k + 1,
            kind_name(m.kind),
            m.frequency_hz,
            per_rev,
            m.damping_ratio
        );
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let path = std::env::args()
        .nth(1)
        .map_or_else(|| PathBuf::from("results/campbell.csv"), PathBuf::from);
    let config = BladeConfig::default();
    let blade = BladeModel::new(config)?;
    let mut csv = String::from("omega_rad_s,mode,frequency_hz,damping_ratio,kind\n");
    let speeds = (OMEGA_MAX / OMEGA_STEP).round() as usize;
    let mut rows = 0;
    for i in 0..=speeds {
        let omega = i as f64 * OMEGA_STEP;
        let modes = blade.modes(omega, MODES)?;
        for (k, m) in modes.iter().enumerate() {
            writeln!(
                csv,
                "{omega},{},{:.8e},{:.6e},{}",
                k + 1,
                m.frequency_hz,
                m.damping_ratio,
                kind_name(m.kind)
            )?;
            rows += 1;
        }
        if omega == 0.0 {
            print_modes(omega, config.elements, &modes);
        }
    }
    // The operating speed is off the 5 rad/s grid: printed, not written.
    print_modes(OPERATING, config.elements, &blade.modes(OPERATING, MODES)?);
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(&path, csv)?;
    println!(
        "wrote {} ({rows} rows: {} speeds, {MODES} modes each)",
        path.display(),
        speeds + 1
    );
    Ok(())
}
