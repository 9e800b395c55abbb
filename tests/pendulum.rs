//! Pendulums: the linearised hinge spring and the fully nonlinear release of
//! a Cartesian pendulum (docs/model.md §5).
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
        mirror_symmetry: true,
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

/// The circular frequency² of the single mode of `mech` (one degree of
/// freedom), s⁻².
fn omega_squared(mech: &ringwing::mechanism::Mechanism) -> f64 {
    let lin = LinearModel::new(mech).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    assert_eq!(modal.modes.len(), 1);
    let omega = 2.0 * PI * modal.modes[0].frequency_hz;
    omega * omega
}

/// A compound pendulum hanging under gravity, linearised about its
/// equilibrium: a body of mass m = 50 g and J_cm = m (0.1 m)²/12 (a 100 mm
/// bar) with its centre at (L, 0), L = 0.3 m, pinned at the origin, with
/// gravity g = 9.81 m/s² along +x so that it hangs along +x at rest. The
/// pin carries the weight, λ₀ = (m g, 0), and the only restoring stiffness
/// is the constraint term ∂(Φ_qᵀ λ₀)/∂q = m g L on φ (docs/model.md §5):
/// ω² = m g L/(J_cm + m L²) = 32.400 s⁻². The point-mass limit
/// (J_cm → 0) is the simple pendulum's g/L = 32.7 s⁻².
///
/// Without the λ₀ term of `LinearModel::new` (K_r = Nᵀ K_t N alone) there
/// is no spring at all: K_r = 0 and the modal analysis refuses the
/// mechanism ("a degree of freedom has no stiffness"), so this test fails
/// if the term is dropped or λ₀ is taken as zero.
#[test]
fn hanging_pendulum_is_held_by_the_constraint_force_at_rest() {
    let (m, l, g) = (0.05, 0.3, 9.81);
    let j_cm = m * 0.1_f64.powi(2) / 12.0;
    let mut mech = common::hinged_body(m, j_cm, l, 0.0);
    mech.gravity = [g, 0.0];
    let expected = m * g * l / (j_cm + m * l * l);
    let w2 = omega_squared(&mech);
    assert!(
        (w2 - expected).abs() < 1e-9 * expected,
        "{w2} vs {expected}"
    );

    let mut point = common::hinged_body(m, 0.0, l, 0.0);
    point.gravity = [g, 0.0];
    let w2 = omega_squared(&point);
    assert!((w2 - g / l).abs() < 1e-9 * g / l, "{w2} vs {}", g / l);
}

/// The sign of the λ₀ term: the same pendulum with a torsional spring
/// k = 0.5 N m/rad at the pin, hanging (gravity along +x) and inverted
/// (gravity along −x, the body balanced above the pin, the spring holding
/// it): ω² = (k ± m g L)/(J_cm + m L²) = 142.49 s⁻² and 77.69 s⁻². Without
/// the λ₀ term both would be k/(J_cm + m L²) = 110.09 s⁻²; with its sign
/// reversed they would swap.
#[test]
fn gravity_stiffens_the_hanging_and_softens_the_inverted_pendulum() {
    let (m, l, g, k) = (0.05, 0.3, 9.81, 0.5);
    let j_cm = m * 0.1_f64.powi(2) / 12.0;
    let inertia = j_cm + m * l * l;
    for (sign, name) in [(1.0, "hanging"), (-1.0, "inverted")] {
        let mut mech = common::hinged_body(m, j_cm, l, k);
        mech.gravity = [sign * g, 0.0];
        let expected = (k + sign * m * g * l) / inertia;
        let w2 = omega_squared(&mech);
        assert!(
            (w2 - expected).abs() < 1e-9 * expected,
            "{name}: {w2} vs {expected}"
        );
    }
}
