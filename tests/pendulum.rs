//! Pendulums: the linearised hinge spring and the fully nonlinear release of
//! a Cartesian pendulum (physics card §5).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use ringwing::prb::{LinearModel, Transient, TransientSettings, modal_analysis};

/// A pinned wing of m = 0.2 g, J_cm of a 40 mm plate, pivot 20 mm from its
/// centre, on k = 10⁻³ N m/rad: ω² = k/(J_cm + m d²) = 9375 s⁻².
#[test]
fn torsional_hinge_pendulum() {
    let m = 0.2e-3;
    let j_cm = m * 0.04_f64.powi(2) / 12.0;
    let mech = common::hinged_body(m, j_cm, 0.02, 1e-3);
    let lin = LinearModel::new(&mech).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    assert_eq!(modal.modes.len(), 1);
    let omega = 2.0 * PI * modal.modes[0].frequency_hz;
    assert!(
        (omega * omega - 9375.0).abs() < 1e-9 * 9375.0,
        "{}",
        omega * omega
    );
}

/// A point mass on a 1 m massless rod released from the horizontal
/// (90°) under g = 9.81 m/s²: period 2.367842 s, 1.180341 times the
/// small-angle period. Large rotation, constraint forces and the
/// index-3 integrator together.
#[test]
fn cartesian_pendulum_released_from_ninety_degrees() {
    let mut mech = common::hinged_body(1.0, 1e-12, 1.0, 0.0);
    mech.gravity = [0.0, -9.81];
    let settings = TransientSettings {
        drive_hz: 0.0,
        time_step: 1e-3,
        rho_infinity: 1.0,
    };
    let mut run = Transient::from_rest(&mech, settings).unwrap();
    // Downward crossings of x = 0 (bob at the bottom) at T/4 and 3T/4.
    let mut crossings = Vec::new();
    let mut prev = (0.0, 1.0);
    while crossings.len() < 2 {
        run.step().unwrap();
        let x = run.configuration()[0];
        if prev.1 * x <= 0.0 && prev.1 != 0.0 {
            let t = prev.0 + (run.time() - prev.0) * prev.1 / (prev.1 - x);
            crossings.push(t);
        }
        prev = (run.time(), x);
        assert!(run.time() < 5.0);
    }
    let period = 2.0 * (crossings[1] - crossings[0]);
    assert!(
        (period - 2.367842).abs() < 1e-4 * 2.367842,
        "period {period}"
    );
    let small_angle = 2.0 * PI * (1.0 / 9.81_f64).sqrt();
    assert!((period / small_angle - 1.180341).abs() < 2e-4);
}
