//! The solenoid that only pulls (physics.md §12): its waveform against its
//! Fourier series, and what it excites in the start-up against the linear
//! model's response to each harmonic.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ringwing::analysis::{Linearised, start_up};
use ringwing::design::{Actuator, Design, Waveform, preset};
use ringwing::prb::{harmonic_outputs, static_response};

/// The Fourier coefficients of F/F₀ over one period by the trapezoidal
/// rule on 4096 points (exact for trigonometric polynomials of this
/// degree): the mean, and (sin kφ, cos kφ) for k = 1 to 4.
fn fourier(unit: impl Fn(f64) -> f64) -> (f64, Vec<(f64, f64)>) {
    let n = 4096;
    let phases: Vec<f64> = (0..n)
        .map(|i| 2.0 * std::f64::consts::PI * i as f64 / n as f64)
        .collect();
    let mean = phases.iter().map(|&p| unit(p)).sum::<f64>() / n as f64;
    let harmonics = (1..=4)
        .map(|k| {
            let k = f64::from(k);
            let s = phases.iter().map(|&p| unit(p) * (k * p).sin()).sum::<f64>() * 2.0 / n as f64;
            let c = phases.iter().map(|&p| unit(p) * (k * p).cos()).sum::<f64>() * 2.0 / n as f64;
            (s, c)
        })
        .collect();
    (mean, harmonics)
}

/// With i = I₀ + I₁ sin φ and F ∝ i², F/F₀ = −(b + sin φ)²/(1 + b)² has the
/// mean −(b² + ½)/(1 + b)², −2b/(1 + b)² sin φ and ½/(1 + b)² cos 2φ, and no
/// other harmonic (10⁻¹²); its peak pull is F₀. Without a bias it pulls at
/// twice the current's frequency only; the sine is the sine.
#[test]
fn the_pulling_waveform_is_its_fourier_series() {
    for b in [0.0, 0.25, 1.0, 3.0] {
        let signal = Actuator {
            waveform: Waveform::Pulling,
            current_bias: b,
            ..Actuator::default()
        }
        .signal();
        let (mean, harmonics) = fourier(|p| signal.unit_force(p));
        let d = (1.0 + b) * (1.0 + b);
        assert!(
            (mean + (b * b + 0.5) / d).abs() < 1e-12,
            "b {b}: mean {mean}"
        );
        assert!((signal.mean() - mean).abs() < 1e-12);
        let (s1, c1) = harmonics[0];
        assert!(
            (s1 + 2.0 * b / d).abs() < 1e-12 && c1.abs() < 1e-12,
            "b {b}"
        );
        assert!((signal.fundamental() - s1).abs() < 1e-12);
        let (s2, c2) = harmonics[1];
        assert!(s2.abs() < 1e-12 && (c2 - 0.5 / d).abs() < 1e-12, "b {b}");
        assert!((signal.second_harmonic() - c2).abs() < 1e-12);
        for &(s, c) in &harmonics[2..] {
            assert!(
                s.abs() < 1e-12 && c.abs() < 1e-12,
                "b {b}: a third or fourth harmonic"
            );
        }
        let peak = (0..1000)
            .map(|i| signal.unit_force(2.0 * std::f64::consts::PI * f64::from(i) / 1000.0))
            .fold(0.0_f64, f64::min);
        assert!((peak + 1.0).abs() < 1e-5, "b {b}: peak pull {peak}");
    }
    let sine = Actuator::default().signal();
    let (mean, harmonics) = fourier(|p| sine.unit_force(p));
    assert!(mean.abs() < 1e-12 && (harmonics[0].0 - 1.0).abs() < 1e-12);
    assert_eq!(
        (sine.mean(), sine.fundamental(), sine.second_harmonic()),
        (0.0, 1.0, 0.0)
    );
}

/// Design 3 with a solenoid that pulls without a bias, its current at half
/// the flapping frequency: the force's only harmonic, ½ F₀ cos 2φ, sits on
/// the resonance. After 3 s from rest (about 30 time constants) the wing
/// swings by the linear model's response to ½ F₀ at the flapping frequency
/// about the static rotation under the mean pull −½ F₀ (each 3 %; measured
/// −1.8 % and +2.2 %: the nonlinear mechanism's at 6.6° of swing).
#[test]
fn an_unbiased_solenoid_at_half_the_frequency_drives_the_resonance() {
    let mut d: Design = preset("design3").unwrap();
    let lin = Linearised::new(&d).unwrap();
    let flapping = lin.flapping_hz().unwrap();
    let f0 = d.actuator.force_amplitude;
    d.actuator.waveform = Waveform::Pulling;
    d.actuator.current_bias = 0.0;
    d.actuator.drive_frequency_hz = Some(0.5 * flapping);
    let samples = start_up(&d, 3.0, None).unwrap();
    // The last two force periods (one current period).
    let last = samples.iter().filter(|s| s.time > 3.0 - 2.0 / flapping);
    let (lo, hi) = last.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
        (lo.min(s.wing_root_rotation), hi.max(s.wing_root_rotation))
    });
    let swing = 0.5 * (hi - lo);
    let offset = 0.5 * (hi + lo);
    let h = harmonic_outputs(&lin.linear, 0.5 * f0, flapping).unwrap();
    let expected_swing = h.root.unwrap().norm();
    let statics = static_response(&lin.linear, &lin.modal);
    let expected_offset = -0.5 * f0 * lin.linear.wing_root_rows[0].dot(&statics);
    assert!(
        (swing - expected_swing).abs() < 0.03 * expected_swing,
        "swing {} deg, linear {} deg",
        swing.to_degrees(),
        expected_swing.to_degrees()
    );
    assert!(
        (offset - expected_offset).abs() < 0.03 * expected_offset.abs(),
        "offset {} deg, static {} deg",
        offset.to_degrees(),
        expected_offset.to_degrees()
    );
}

/// The linear analyses see the harmonic at the drive frequency: a pulling
/// solenoid with bias b drives the steady cycle as a sine of amplitude
/// 2b/(1 + b)² F₀ would (10⁻¹²). In both start-ups it pulls the ring
/// together on average, and with a bias of 1 the two models' largest wing
/// rotation over 0.5 s agree (5 %; measured 0.5 %).
#[test]
fn the_linear_analyses_see_the_fundamental() {
    let sine = preset("design3").unwrap();
    let mut pulling = sine.clone();
    pulling.actuator.waveform = Waveform::Pulling;
    pulling.actuator.current_bias = 0.5;
    let a = Linearised::new(&sine).unwrap();
    let b = Linearised::new(&pulling).unwrap();
    let share = 2.0 * 0.5 / 1.5_f64.powi(2);
    assert!(
        (b.force_amplitude() - share * a.force_amplitude()).abs() < 1e-12 * a.force_amplitude()
    );
    pulling.actuator.current_bias = 1.0;
    let prb = start_up(&pulling, 0.5, None).unwrap();
    let fe = ringwing::analysis::fe_modal_analysis(&pulling, ringwing::fe::MeshDensity::default())
        .unwrap();
    let fe = ringwing::analysis::fe_start_up(&fe, &pulling, 0.5, None).unwrap();
    let fe = ringwing::analysis::StartUp::samples(&fe);
    let largest = |s: &[ringwing::analysis::StartUpSample]| {
        s.iter()
            .map(|s| s.wing_root_rotation.abs())
            .fold(0.0, f64::max)
    };
    let mean_stroke = |s: &[ringwing::analysis::StartUpSample]| {
        s.iter().map(|s| s.stroke).sum::<f64>() / s.len() as f64
    };
    let (p, f) = (largest(&prb), largest(fe));
    assert!((p - f).abs() < 0.05 * f, "PRB {p}, FE {f}");
    assert!(mean_stroke(&prb) < 0.0 && mean_stroke(fe) < 0.0);
}
