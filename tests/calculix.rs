//! The exported CalculiX deck (`ringwing export-inp`) run in CalculiX
//! (`ccx`, Debian's calculix-ccx 2.20), an established FE code: for every
//! preset, CalculiX has a mode within 1 % of the project's own FE flapping
//! frequency, and the bare ring's first pair is within 1 % of Hoppe's
//! formula. Without `ccx` on the PATH the test says so and passes; the test
//! command (scripts/test.sh) installs it.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::path::Path;
use std::process::Command;

use ringwing::analysis::fe_modal_analysis;
use ringwing::design::{PRESET_NAMES, preset};
use ringwing::fe::MeshDensity;

/// The frequencies (Hz) of the `E I G E N V A L U E   O U T P U T` block of
/// a CalculiX .dat file: its fourth column (physics card §10).
fn ccx_frequencies(dat: &str) -> Vec<f64> {
    let Some(start) = dat.find("E I G E N V A L U E   O U T P U T") else {
        return Vec::new();
    };
    dat[start..]
        .lines()
        .filter_map(|l| {
            let cols: Vec<&str> = l.split_whitespace().collect();
            (cols.len() == 5 && cols[0].parse::<usize>().is_ok())
                .then(|| cols[3].parse::<f64>().ok())
                .flatten()
        })
        .collect()
}

fn run_ccx(dir: &Path, design: &str) -> Vec<f64> {
    let deck = dir.join(format!("{design}.inp"));
    common::ringwing_ok(&["export-inp", design, "-o", deck.to_str().unwrap()]);
    let run = Command::new("ccx")
        .arg("-i")
        .arg(design)
        .current_dir(dir)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success() && !log.contains("*ERROR"),
        "ccx on {design}: {log}"
    );
    let dat = std::fs::read_to_string(dir.join(format!("{design}.dat"))).unwrap();
    ccx_frequencies(&dat)
}

#[test]
fn calculix_reproduces_the_fe_flapping_frequency() {
    if Command::new("ccx").arg("-v").output().is_err() {
        eprintln!("ccx (calculix-ccx) is not installed: CalculiX check skipped");
        return;
    }
    let dir = std::env::temp_dir().join(format!("ringwing-ccx-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in PRESET_NAMES {
        let ours = fe_modal_analysis(&preset(name).unwrap(), MeshDensity::default()).unwrap();
        let theirs = run_ccx(&dir, name);
        let flapping = if name == "ring" {
            // The bare ring's first elastic pair, against Hoppe n = 2.
            let d = preset("ring").unwrap();
            let r = &d.ring;
            let ei = r.material.youngs_modulus * r.width * r.thickness.powi(3) / 12.0;
            let rho_a = r.material.density * r.width * r.thickness;
            6.0 / 5f64.sqrt() * (ei / (rho_a * r.radius.powi(4))).sqrt()
                / (2.0 * std::f64::consts::PI)
        } else {
            ours.flapping_frequency_hz().unwrap()
        };
        let nearest = theirs
            .iter()
            .copied()
            .min_by(|a, b| (a - flapping).abs().total_cmp(&(b - flapping).abs()))
            .unwrap();
        assert!(
            (nearest - flapping).abs() < 0.01 * flapping,
            "{name}: CalculiX {nearest} Hz, ours {flapping} Hz (all: {theirs:?})"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
