//! The quasi-steady aerodynamics (docs/model.md §13): the drag through the
//! mechanism against a hand calculation, the equivalent linearisation
//! against the nonlinear steady cycle and against the beam model's own,
//! and the lift report against physics.md's formulas.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use nalgebra::DVector;
use ringwing::aero::{QuasiSteadyWing, equivalent_viscous};
use ringwing::analysis::{Linearised, energy_balance, lift_and_power};
use ringwing::design::{Design, DragModel, preset};
use ringwing::mechanism::Damper;
use ringwing::prb::System;

fn quasi_steady(name: &str) -> Design {
    let mut d = preset(name).unwrap();
    d.aerodynamics.model = DragModel::QuasiSteady;
    d
}

/// A rigid 45 × 20 mm wing at 45° turning about its root at a constant
/// 10 rad/s, its drag a quadratic damper at 30 mm: the damper's power over
/// the rate is the blade element's torque k Ω² = 2.1396·10⁻⁶ N m (by hand:
/// ½ · 1.225 · 1.70375 · 2.0503·10⁻⁸ · 10²), and what the system reports
/// dissipated is κ (rΩ)³.
#[test]
fn the_drag_through_the_mechanism_is_the_blade_elements_at_constant_rate() {
    let wing = QuasiSteadyWing::rectangular(0.045, 0.020, 45f64.to_radians(), 1.225);
    let (r, rate) = (0.03, 10.0);
    let kappa = wing.point_drag_coefficient(r);
    let mut mech = common::hinged_body(0.2e-3, 1e-8, 0.02, 1e-3);
    mech.dampers.push(Damper {
        name: "drag".into(),
        body: 0,
        point: [r, 0.0],
        coefficient: 0.0,
        quadratic: kappa,
    });
    let system = System::new(&mech);
    let q = system.rest().clone();
    // The body turns about the pivot at the origin: its centre (0.02, 0)
    // moves along y.
    let v = DVector::from_vec(vec![0.0, 0.02 * rate, rate]);
    let mut out = DVector::zeros(3);
    system.forces(&q, &v, 0.0, 0.0, &mut out);
    let torque = out.dot(&v) / rate;
    assert!((torque + 2.1396e-6).abs() < 1e-4 * 2.1396e-6, "{torque}");
    assert!((torque - wing.drag_torque(rate)).abs() < 1e-12);
    let dissipated = system.dissipated_power(&q, &v);
    assert!((dissipated - kappa * (r * rate).powi(3)).abs() < 1e-12 * dissipated);
}

/// At small amplitude the mechanism is linear, and the equivalent
/// linearisation (same energy per cycle at the steady amplitude) is exact
/// for a sinusoidal stroke: Design 3 under the quasi-steady drag, driven
/// at a twentieth of its force, turns its wings as far in the nonlinear
/// start-up run to a steady cycle as in the linear model (2 %; measured
/// 0.7 %). The nonlinear cycle's own energy balance closes to 10⁻⁴.
#[test]
fn the_equivalent_linearisation_matches_the_nonlinear_steady_cycle() {
    let mut d = quasi_steady("design3");
    d.actuator.force_amplitude /= 20.0;
    let lin = Linearised::new(&d).unwrap();
    let lift = lift_and_power(&d, &lin).unwrap().unwrap();
    let linear = lift.wings[0].amplitude;
    let balance = energy_balance(&d).unwrap();
    let nonlinear = balance.wing_root_amplitude;
    assert!(
        (nonlinear - linear).abs() < 0.02 * linear,
        "nonlinear {} deg, linear {} deg",
        nonlinear.to_degrees(),
        linear.to_degrees()
    );
    assert!(balance.relative_imbalance < 1e-4);
}

/// The linear model's damping is the fixed point of the linearisation:
/// each damper's coefficient is (8/(3π)) κ V at its own velocity amplitude
/// V in the response to that damping (10⁻⁸), and the viscous design has
/// none to linearise.
#[test]
fn the_equivalent_damping_is_the_fixed_point() {
    let d = quasi_steady("design3");
    let lin = Linearised::new(&d).unwrap();
    let c = lin.equivalent_damping.clone().unwrap();
    let kappa = lin.linear.system.damper_quadratic_coefficients();
    let drive = lin.drive_hz().unwrap();
    let omega = 2.0 * std::f64::consts::PI * drive;
    let x = ringwing::prb::harmonic_solution(&lin.linear, lin.force_amplitude(), drive).unwrap();
    for ((c, k), [rx, ry]) in c.iter().zip(&kappa).zip(&lin.linear.damper_rows) {
        let dot = |r: &DVector<f64>| ringwing::prb::row_dot(r, &x).norm();
        let v = omega * dot(rx).hypot(dot(ry));
        let expected = equivalent_viscous(*k, v);
        assert!(
            (c - expected).abs() < 1e-8 * expected,
            "{c} against {expected}"
        );
    }
    assert!(
        Linearised::new(&preset("design3").unwrap())
            .unwrap()
            .equivalent_damping
            .is_none()
    );
}

/// Two models, each linearising its own drag: the beam model's frequency
/// response under the quasi-steady drag peaks where the PRB model's does,
/// as high (2 %; measured 0.3 %), on Designs 2 to 4.
#[test]
fn the_beam_model_linearises_the_drag_alike() {
    use ringwing::analysis::{fe_frequency_response, fe_modal_analysis, frequency_response};
    for name in ["design2", "design3", "design4"] {
        let d = quasi_steady(name);
        let lin = Linearised::new(&d).unwrap();
        let f = lin.flapping_hz().unwrap();
        let prb = frequency_response(
            &lin.linear,
            &lin.modal,
            lin.force_amplitude(),
            0.9 * f,
            1.1 * f,
            41,
        )
        .unwrap();
        let fe = fe_modal_analysis(&d, ringwing::fe::MeshDensity::default()).unwrap();
        let fe = fe_frequency_response(&fe, 0.9 * f, 1.1 * f, 41).unwrap();
        let peak = |r: &ringwing::analysis::FrequencyResponse| {
            r.points
                .iter()
                .map(|p| p.wing_root_rotation_amplitude)
                .fold(0.0, f64::max)
        };
        let (a, b) = (peak(&prb), peak(&fe));
        assert!((a - b).abs() < 0.02 * b, "{name}: PRB {a}, FE {b}");
    }
}

/// The lift report against physics.md §7 computed here from the design's
/// planform and the report's own amplitudes: per wing ¼ ρ C_L I₂ Φ₀² ω²
/// with I₂ = c R³/3, the power (4/(3π)) k Φ₀³ ω³ with k = ½ ρ C_D c R⁴/4,
/// and the weight the mechanism's mass times g.
#[test]
fn the_lift_report_follows_the_blade_element_formulas() {
    for d in [preset("design3").unwrap(), quasi_steady("design3")] {
        let lin = Linearised::new(&d).unwrap();
        let l = lift_and_power(&d, &lin).unwrap().unwrap();
        let omega = 2.0 * std::f64::consts::PI * l.drive_hz;
        let (span, chord) = (d.wing.span, d.wing.chord);
        let rho = d.aerodynamics.air_density;
        let i2 = chord * span.powi(3) / 3.0;
        let k = 0.5 * rho * 1.7037459 * chord * span.powi(4) / 4.0;
        let mut lift = 0.0;
        for w in &l.wings {
            let expected = 0.25 * rho * 1.8045614 * i2 * (w.amplitude * omega).powi(2);
            assert!((w.mean_lift - expected).abs() < 1e-6 * expected);
            let power =
                4.0 / (3.0 * std::f64::consts::PI) * k * w.amplitude.powi(3) * omega.powi(3);
            assert!((w.mean_power - power).abs() < 1e-6 * power);
            lift += expected;
        }
        assert!((l.lift - lift).abs() < 1e-6 * lift);
        let weight = lin.mechanism.total_mass() * 9.80665;
        assert!((l.weight - weight).abs() < 1e-12);
    }
}
