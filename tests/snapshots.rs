//! Snapshots of each preset's modal frequencies, frequency-response peak and
//! start-up transient, rounded so that they are stable across machines.
//! They detect change; they are not the reference (the verification cases in
//! the other test files are). Review a changed snapshot like code:
//! `cargo insta review`, or `INSTA_UPDATE=always cargo test` and `git diff`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::fmt::Write as _;

use ringwing::analysis::frequency_response;
use ringwing::analysis::{Linearised, start_up};
use ringwing::design::{ARCHIVED_NAMES, PRESET_NAMES, preset};

/// `x` to `digits` significant figures.
fn sig(x: f64, digits: i32) -> String {
    if x == 0.0 {
        return "0".to_owned();
    }
    let magnitude = x.abs().log10().floor() as i32;
    let decimals = (digits - 1 - magnitude).max(0) as usize;
    format!("{x:.decimals$}")
}

fn summary(name: &str) -> String {
    let design = preset(name).unwrap();
    let lin = Linearised::new(&design).unwrap();
    let mut out = String::new();
    let _ = writeln!(out, "modes (Hz, kind):");
    for m in &lin.modal.modes {
        let _ = writeln!(out, "  {} {:?}", sig(m.frequency_hz, 4), m.kind);
    }
    let flapping = lin.flapping_hz().unwrap();
    let fr = frequency_response(
        &lin.linear,
        &lin.modal,
        lin.force_amplitude(),
        0.5 * flapping,
        1.5 * flapping,
        300,
    )
    .unwrap();
    let peak = fr.peak.unwrap();
    if name == "ring" {
        // Undamped: the peak's height and Q are unbounded; only its place is stable.
        let _ = writeln!(out, "peak: {} Hz", sig(peak.frequency_hz, 4));
    } else {
        let _ = writeln!(
            out,
            "peak: {} Hz, amplitude {}, Q {}, amplification {}",
            sig(peak.frequency_hz, 4),
            sig(peak.amplitude, 3),
            peak.quality_factor.map_or("none".to_owned(), |q| sig(q, 3)),
            sig(peak.amplification, 3)
        );
    }
    if name != "ring" {
        let samples = start_up(&design, 0.5, None).unwrap();
        let _ = writeln!(
            out,
            "start-up, largest |wing-root rotation| (deg) in each 0.05 s:"
        );
        for window in 0..10 {
            let (t0, t1) = (0.05 * window as f64, 0.05 * (window + 1) as f64);
            let largest = samples
                .iter()
                .filter(|s| s.time > t0 && s.time <= t1 + 1e-9)
                .map(|s| s.wing_root_rotation.abs())
                .fold(0.0, f64::max);
            let _ = writeln!(out, "  {t1:.2} s {:.1}", largest.to_degrees());
        }
    }
    out
}

#[test]
fn preset_summaries() {
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        insta::assert_snapshot!(name, summary(name));
    }
}
