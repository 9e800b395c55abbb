//! Each preset's resonance against numbers computed here, independently of
//! the library's sweep: the quality factor from the half-power points and
//! the amplification at the peak, both from the direct complex solve
//! (K − ω²M + iωC)X = f F₀ at single frequencies; and the start-up's
//! envelope against 1 − exp(−t/τ), τ = 2Q/ω (docs/model.md §6).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use ringwing::analysis::response_at;
use ringwing::analysis::{Linearised, start_up};
use ringwing::design::preset;
use ringwing::prb::LinearModel;

/// Wing 0's root-rotation amplitude at `f` Hz, rad, from the direct solve.
fn amplitude(lin: &LinearModel, force: f64, f: f64) -> f64 {
    response_at(lin, force, f)
        .unwrap()
        .wing_root_rotation_amplitude
}

/// The peak of `a` in [lo, hi] by golden-section search.
fn golden_max(a: &dyn Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..200 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if a(x1) < a(x2) {
            lo = x1;
        } else {
            hi = x2;
        }
    }
    0.5 * (lo + hi)
}

/// Where `a` crosses `level` between `inside` (above it) and `outside`
/// (below it), by bisection.
fn crossing(a: &dyn Fn(f64) -> f64, level: f64, mut inside: f64, mut outside: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (inside + outside);
        if a(mid) > level {
            inside = mid;
        } else {
            outside = mid;
        }
    }
    0.5 * (inside + outside)
}

/// The peak frequency (Hz) and quality factor f_peak/(f₂ − f₁) of the
/// wing-root rotation between 0.5 and 1.5 times the flapping frequency,
/// from a 4000-point scan, golden-section refinement and bisection for the
/// half-power points A_peak/√2.
fn independent_peak(lin: &Linearised) -> (f64, f64) {
    let f = lin.flapping_hz().unwrap();
    let force = lin.force_amplitude();
    let a = |x: f64| amplitude(&lin.linear, force, x);
    let n = 4000;
    let grid: Vec<f64> = (0..=n).map(|i| 0.5 * f + f * i as f64 / n as f64).collect();
    let best = (0..=n)
        .max_by(|&i, &j| a(grid[i]).total_cmp(&a(grid[j])))
        .unwrap();
    let peak = golden_max(&a, grid[best.saturating_sub(1)], grid[(best + 1).min(n)]);
    let level = a(peak) / 2f64.sqrt();
    let f1 = crossing(&a, level, peak, 0.5 * f);
    let f2 = crossing(&a, level, peak, 1.5 * f);
    (peak, peak / (f2 - f1))
}

/// The library's peak, Q and amplification (wing-tip over stroke amplitude
/// at the peak) of Designs 1 to 4 against the independent computation
/// (10⁻³; Design 1's Q is about 9000, its half-power band 0.02 Hz wide).
#[test]
fn quality_factor_and_amplification_from_the_half_power_points() {
    for name in ["design1", "design2", "design3", "design4"] {
        let lin = Linearised::new(&preset(name).unwrap()).unwrap();
        let peak = lin.analyze().unwrap().response.peak.unwrap();
        let (f_peak, q) = independent_peak(&lin);
        assert!(
            (peak.frequency_hz - f_peak).abs() < 1e-4 * f_peak,
            "{name}: peak {} Hz vs {f_peak} Hz",
            peak.frequency_hz
        );
        let library_q = peak.quality_factor.unwrap();
        assert!(
            (library_q - q).abs() < 1e-3 * q,
            "{name}: Q {library_q} vs {q}"
        );
        let at = response_at(&lin.linear, lin.force_amplitude(), f_peak).unwrap();
        let amplification = at.wing_tip_amplitude / at.stroke_amplitude;
        assert!(
            (peak.amplification - amplification).abs() < 1e-3 * amplification,
            "{name}: amplification {} vs {amplification}",
            peak.amplification
        );
    }
}

/// Design 3's start-up from rest, driven at its flapping frequency: the
/// largest wing-root rotation in the drive period before t follows the
/// envelope X_ss (1 − exp(−t/τ)), τ = 2Q/ω_n, with Q from the half-power
/// points and X_ss the amplitude the start-up settles at (its largest
/// rotation over 0.4 to 0.5 s, some 8τ on; the nonlinear transient's,
/// about 4 % below the linear steady amplitude): 16.5°, 22.3° and 24.4° at
/// 0.05, 0.10 and 0.15 s, within 5 %, in the paper's two-halves model.
#[test]
fn start_up_follows_the_resonance_envelope() {
    let design = common::paper_preset("design3");
    let lin = Linearised::new(&design).unwrap();
    let drive = lin.drive_hz().unwrap();
    let (_, q) = independent_peak(&lin);
    let tau = 2.0 * q / (2.0 * PI * lin.flapping_hz().unwrap());
    let samples = start_up(&design, 0.5, None).unwrap();
    let largest_in = |from: f64, to: f64| {
        samples
            .iter()
            .filter(|s| s.time > from && s.time <= to + 1e-9)
            .map(|s| s.wing_root_rotation.abs())
            .fold(0.0, f64::max)
    };
    let steady = largest_in(0.4, 0.5);
    for t in [0.05, 0.10, 0.15] {
        let expected = steady * (1.0 - (-t / tau).exp());
        let largest = largest_in(t - 1.0 / drive, t);
        assert!(
            (largest - expected).abs() < 0.05 * expected,
            "at {t} s: {:.2}° vs the envelope's {:.2}°",
            largest.to_degrees(),
            expected.to_degrees()
        );
    }
}
