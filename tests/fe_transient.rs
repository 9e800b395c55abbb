//! The beam frame's nonlinear transient (HHT-α on co-rotational beams,
//! `fe::FeTransient`) against closed forms: a cantilever released from its
//! static deflection swings at its first bending frequency, the undamped
//! trapezoidal rule (α = 0) keeps its energy, and the start-up's α = −0.05
//! dissipates a little and never gains at large deflection. Every preset's
//! 0.5 s beam-model start-up runs, never holds more energy than the
//! actuator has put in, and (Designs 2 to 4, damped enough to settle in
//! 0.5 s) ends at the amplitude of the steady frequency response by modal
//! superposition; Design 1's runs from the command line.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use nalgebra::DVector;
use ringwing::analysis::FE_START_UP_ALPHA;
use ringwing::fe::{FeDynamics, FeLoad, FeTransient, Section, straight};

/// Strip 5 mm × 0.2 mm of spring steel, 50 mm long, 20 beams: analytic first
/// bending frequency (1.875104)²/(2π) √(EI/(ρA L⁴)) = 66.84 Hz.
fn cantilever() -> (FeDynamics, f64) {
    let (w, t, e) = (5e-3, 0.2e-3, 210e9);
    let s = Section {
        axial_stiffness: e * w * t,
        bending_stiffness: e * w * t.powi(3) / 12.0,
        line_density: 7850.0 * w * t,
    };
    let l = 0.05;
    let frame = straight(l, 20, s);
    let f1 = 1.875104_f64.powi(2) / (2.0 * PI)
        * (s.bending_stiffness / (s.line_density * l.powi(4))).sqrt();
    let n = frame.dof();
    let mut mass = frame.lumped_mass();
    // The clamp's degrees of freedom are held; give them a mass anyway.
    for d in 0..3 {
        mass[d] = mass[d].max(1e-9);
    }
    (
        FeDynamics {
            mass,
            dampers: Vec::new(),
            load: FeLoad::Dead(DVector::zeros(n)),
            force_amplitude: 0.0,
            drive_hz: 0.0,
            fixed: vec![0, 1, 2],
            frame,
        },
        f1,
    )
}

/// The static deflection under a tip load `p` (N).
fn deflected(d: &FeDynamics, p: f64) -> DVector<f64> {
    let n = d.frame.dof();
    let mut load = DVector::zeros(n);
    load[n - 2] = p;
    d.frame.solve_static(&load, &[0, 1, 2], 10).unwrap()
}

/// The cantilever released from rest at its static deflection under a
/// 1 mN tip load, stepped by the undamped trapezoidal rule (α = 0) at 200
/// steps per period: the run, f₁ (Hz), the step (s) and the degrees of
/// freedom.
fn released_from_a_small_deflection() -> (FeTransient, f64, f64, usize) {
    let (d, f1) = cantilever();
    let u0 = deflected(&d, 1e-3);
    let n = d.frame.dof();
    let h = 1.0 / (200.0 * f1);
    let run = FeTransient::new(d, 0.0, h, u0, DVector::zeros(n)).unwrap();
    (run, f1, h, n)
}

/// Released from a small static deflection, the tip swings at the first
/// bending frequency: the period from its zero crossings over five cycles
/// within 1 % of the analytic one.
#[test]
fn a_released_cantilever_swings_at_its_first_frequency() {
    let (mut run, f1, h, n) = released_from_a_small_deflection();
    let mut crossings = Vec::new();
    let mut last = run.displacements()[n - 2];
    while crossings.len() < 11 && run.time() < 10.0 / f1 {
        run.step().unwrap();
        let y = run.displacements()[n - 2];
        if last > 0.0 && y <= 0.0 || last < 0.0 && y >= 0.0 {
            // Linear interpolation of the crossing time.
            crossings.push(run.time() - h * y / (y - last));
        }
        last = y;
    }
    assert!(crossings.len() >= 11, "{} crossings", crossings.len());
    let period = (crossings[10] - crossings[0]) / 5.0;
    let f = 1.0 / period;
    assert!((f - f1).abs() < 0.01 * f1, "{f} Hz vs {f1} Hz");
}

/// Released from a small deflection, the undamped trapezoidal rule (α = 0)
/// keeps the energy within 10⁻⁶ over three periods.
#[test]
fn the_trapezoidal_rule_keeps_the_energy() {
    let (mut run, f1, ..) = released_from_a_small_deflection();
    let e0 = run.energy();
    while run.time() < 3.0 / f1 {
        run.step().unwrap();
        let e = run.energy();
        assert!(
            (e - e0).abs() < 1e-6 * e0,
            "t = {}: {e} vs {e0}",
            run.time()
        );
    }
}

/// Released from a deflection of a quarter of its length (geometrically
/// nonlinear), HHT with the start-up's α = −0.05 stays within 10⁻⁴ above
/// its starting energy and loses less than 1 % of it over three periods.
#[test]
fn hht_dissipates_a_little_at_large_deflection() {
    let (d, f1) = cantilever();
    let u0 = deflected(&d, 0.25);
    let n = d.frame.dof();
    let tip = u0[n - 2];
    assert!(tip > 0.2 * 0.05, "tip deflection {tip} m");
    let h = 1.0 / (400.0 * f1);
    let mut run = FeTransient::new(d, FE_START_UP_ALPHA, h, u0, DVector::zeros(n)).unwrap();
    let e0 = run.energy();
    let mut last = e0;
    while run.time() < 3.0 / f1 {
        run.step().unwrap();
        last = run.energy();
        assert!(
            last < e0 * (1.0 + 1e-4),
            "energy rose at t = {}: {e0} -> {last}",
            run.time()
        );
    }
    assert!(last > 0.99 * e0 && last < e0, "kept {last} of {e0} J");
}

/// `transient --model fe` on Design 1 (clamped beam wings): samples from
/// rest, finite, the stroke growing under the actuator.
#[test]
fn design1_starts_up_in_the_beam_model() {
    let out = common::ringwing_ok(&[
        "transient",
        "design1",
        "--model",
        "fe",
        "--duration",
        "0.02",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["model"], "fe");
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples[0]["time"].as_f64().unwrap(), 0.0);
    let strokes: Vec<f64> = samples
        .iter()
        .map(|s| s["stroke"].as_f64().unwrap().abs())
        .collect();
    assert!(strokes.iter().all(|s| s.is_finite()));
    let early = strokes[..strokes.len() / 4]
        .iter()
        .cloned()
        .fold(0.0, f64::max);
    let late = strokes[strokes.len() / 2..]
        .iter()
        .cloned()
        .fold(0.0, f64::max);
    assert!(late > early, "the stroke grows: {early} -> {late} m");
}

/// Every preset's 0.5 s start-up of the beam model at its FE flapping
/// frequency (the paper's Fig. 9): it runs to the end; its kinetic plus
/// strain energy never exceeds the actuator's work ∫F d(stroke) so far (the
/// actuator's force acts along the line between its ends, so that is all
/// its work; 10⁻⁸ J of Newton's tolerance); the deformed shape kept is at
/// the largest wing-root rotation. Designs 2 to 4 (Q about 3, settled
/// within 0.2 s) end at the steady amplitude of `fe_frequency_response` at
/// the drive frequency within 5 % (wing-root rotation and stroke; the
/// beams' nonlinearity at 10° to 15° of rotation takes up to 2 %).
#[test]
fn every_preset_starts_up_in_the_beam_model() {
    use ringwing::analysis::{fe_frequency_response, fe_modal_analysis, fe_start_up};
    use ringwing::design::preset;
    use ringwing::fe::MeshDensity;

    for name in ["design1", "design2", "design3", "design4"] {
        let d = preset(name).unwrap();
        let fe = fe_modal_analysis(&d, MeshDensity::default()).unwrap();
        let f = fe.flapping_frequency_hz().unwrap();
        let run = fe_start_up(&fe, &d, 0.5, Some(f)).unwrap();
        let s = run.samples();
        assert!(s.last().unwrap().time > 0.5 - run.time_step(), "{name}");
        let mut work = 0.0;
        for (a, b) in s.iter().zip(&s[1..]) {
            work += 0.5 * (a.force + b.force) * (b.stroke - a.stroke);
            assert!(
                b.energy <= work + 1e-8,
                "{name} at {} s: energy {} J, work {work} J",
                b.time,
                b.energy
            );
        }
        let peak = run.peak();
        let largest = s
            .iter()
            .map(|x| x.wing_root_rotation.abs())
            .fold(0.0, f64::max);
        assert_eq!(s[run.peak_sample()].time, peak.time);
        assert_eq!(
            s[run.peak_sample()].wing_root_rotation.abs(),
            largest,
            "{name}"
        );
        if name == "design1" {
            continue;
        }
        let steady = fe_frequency_response(&fe, f, f * (1.0 + 1e-6), 2)
            .unwrap()
            .points[0];
        let late: Vec<_> = s.iter().filter(|x| x.time > 0.4).collect();
        let rotation = late
            .iter()
            .map(|x| x.wing_root_rotation.abs())
            .fold(0.0, f64::max);
        let stroke = late.iter().map(|x| x.stroke.abs()).fold(0.0, f64::max);
        let (r0, s0) = (steady.wing_root_rotation_amplitude, steady.stroke_amplitude);
        assert!(
            (rotation - r0).abs() < 0.05 * r0,
            "{name}: {rotation} vs {r0} rad"
        );
        assert!(
            (stroke - s0).abs() < 0.05 * s0,
            "{name}: {stroke} vs {s0} m"
        );
    }
}
