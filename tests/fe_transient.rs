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
use ringwing::analysis::{FE_START_UP_ALPHA, StartUp};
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
            drag: Vec::new(),
            springs: Vec::new(),
            signal: ringwing::design::Actuator::default().signal(),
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
/// frequency (the paper's Fig. 9): it runs to the end; the actuator's work
/// as the integrator sums it equals ∫F d(stroke) from the samples (the
/// force acts along the line between the actuator's ends, so that is all
/// its work; 10⁻³, the two sums' difference); past 0.05 s, kinetic plus
/// strain energy plus the drag's dissipation never exceeds that work, and
/// falls short of it only by HHT's own numerical damping at α = −0.05: at
/// most 2 % of the work for Designs 2 to 4 (measured 0.06 % to 0.07 %) and
/// 75 % for Design 1 (measured 67 %: its drive excites a resonance that
/// almost nothing else damps, Q about 9000); the deformed shape kept is at
/// the largest wing-root rotation. Designs 2 to 4 (Q 3 to 5, settled by
/// 0.4 s) end at the steady amplitude of `fe_frequency_response` at the
/// drive frequency within 4 % (wing-root rotation and stroke; measured
/// −0.4 to −3.0 % in rotation and −0.5 to −3.8 % in stroke, the most on
/// Design 2, whose ring's stroke reaches 5 % of its radius: the ring's
/// own nonlinearity, which the linear response does not have).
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
        let numerical_loss = if name == "design1" { 0.75 } else { 0.02 };
        let mut work = 0.0;
        let mut shortfall: f64 = 0.0;
        for (a, b) in s.iter().zip(&s[1..]) {
            work += 0.5 * (a.force + b.force) * (b.stroke - a.stroke);
            if b.time <= 0.05 {
                continue;
            }
            let held = b.energy + b.dissipated;
            shortfall = shortfall.max(1.0 - held / b.actuator_work);
            assert!(
                (b.actuator_work - work).abs() < 1e-3 * work,
                "{name} at {} s: work {} J, ∫F ds {work} J",
                b.time,
                b.actuator_work
            );
            assert!(
                held <= b.actuator_work && held >= (1.0 - numerical_loss) * b.actuator_work,
                "{name} at {} s: energy + dissipated {held} J, work {} J",
                b.time,
                b.actuator_work
            );
        }
        eprintln!(
            "{name}: numerical loss up to {:.2} % of the work",
            100.0 * shortfall
        );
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
        eprintln!(
            "{name}: steady rotation {:+.2} %, stroke {:+.2} %",
            100.0 * (rotation / r0 - 1.0),
            100.0 * (stroke / s0 - 1.0)
        );
        assert!(
            (rotation - r0).abs() < 0.04 * r0,
            "{name}: {rotation} vs {r0} rad"
        );
        assert!(
            (stroke - s0).abs() < 0.04 * s0,
            "{name}: {stroke} vs {s0} m"
        );
    }
}

/// The start-up of Designs 2 to 4 in the beam model with the trapezoidal
/// rule (HHT's α = 0, no numerical damping of its own), and of Design 3
/// under the quadratic quasi-steady drag at 0.01 N (its wings turning about
/// as far as the preset's; measured 0.9·10⁻⁴ there, 1.3·10⁻³ at the
/// preset's force, where they turn twice as far and the strain energy's
/// trapezoid errs as the viscous drive's does at twice its force), and on a
/// test rig (its springs' energy counted with the beams'): kinetic plus
/// strain energy plus
/// the drag's dissipation equals the actuator's work within
/// 5·10⁻⁴ of the work at every step past the first period (measured
/// 0.6·10⁻⁴ to 1.8·10⁻⁴). The step's kinetic, work and dissipation terms
/// are exact for the rule; what remains is its trapezoid on the
/// co-rotational beams' strain energy, Δu·(f_n + f_n+1)/2 against ΔU (a
/// Newton tolerance 10⁴ times tighter left it unchanged).
#[test]
fn the_trapezoidal_start_up_balances_its_energy() {
    use ringwing::analysis::{FeStartUp, fe_modal_analysis};
    use ringwing::design::preset;
    use ringwing::fe::MeshDensity;

    let mut quasi_steady = preset("design3").unwrap();
    quasi_steady.aerodynamics.model = ringwing::design::DragModel::QuasiSteady;
    quasi_steady.actuator.force_amplitude = 0.01;
    let mut on_a_rig = preset("design3").unwrap();
    on_a_rig.suspension.stiffness = 50.0;
    on_a_rig.suspension.mass = 5e-4;
    let designs = ["design2", "design3", "design4"]
        .map(|name| (name, preset(name).unwrap()))
        .into_iter()
        .chain([("design3, quasi-steady drag", quasi_steady)])
        .chain([("design3 on a test rig", on_a_rig)]);
    for (name, d) in designs {
        let fe = fe_modal_analysis(&d, MeshDensity::default()).unwrap();
        let mut run = FeStartUp::with_alpha(&fe, &d, 0.2, None, 0.0).unwrap();
        while !run.advance(64).unwrap().finished {}
        let period = 1.0 / run.drive_hz();
        let mut worst: f64 = 0.0;
        for s in run.samples().iter().filter(|s| s.time > period) {
            let imbalance = (s.energy + s.dissipated - s.actuator_work).abs() / s.actuator_work;
            worst = worst.max(imbalance);
        }
        assert!(worst < 5e-4, "{name}: {worst}");
    }
}
