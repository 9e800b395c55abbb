//! The bare free ring against thin-ring theory (physics card §2): Roark's
//! diametral stiffness and Hoppe's n = 2 in-plane bending frequency.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::PI;

use ringwing::design::preset;
use ringwing::mechanism::{Mechanism, ring_bushing_stiffness};
use ringwing::prb::{LinearModel, ModeKind, modal_analysis, static_response};

/// R = 15 mm, 5 mm × 0.2 mm spring steel: EI = 7.000·10⁻⁴ N m², k ≈ 1394 N/m.
#[test]
fn worked_example_stiffness() {
    let ei = 210e9 * 0.005 * 0.0002_f64.powi(3) / 12.0;
    assert!((ei - 7.0e-4).abs() < 1e-9);
    let k = ring_bushing_stiffness(ei, 0.015).unwrap();
    assert!((k[1][1] - 1394.0).abs() < 1.0, "{}", k[1][1]);
    // Roark: k = EI/R³ / (π/4 − 2/π).
    let roark = ei / 0.015_f64.powi(3) / (PI / 4.0 - 2.0 / PI);
    assert!((k[1][1] - roark).abs() < 1e-9 * roark);
    // Symmetric and positive definite.
    for r in 0..3 {
        for c in 0..3 {
            assert!((k[r][c] - k[c][r]).abs() < 1e-9 * k[1][1]);
        }
    }
    let det = nalgebra::Matrix3::from_fn(|r, c| k[r][c]).determinant();
    assert!(det > 0.0 && k[0][0] > 0.0 && k[2][2] > 0.0);
}

/// Diametral point loads F: the loaded diameter changes by
/// (π/4 − 2/π) F R³/EI = 0.148778 F R³/EI (Roark, Table 9.2 case 1), here
/// from a static solve of the whole free-flying ring mechanism.
#[test]
fn static_diametral_stiffness_of_the_free_ring() {
    let design = preset("ring").unwrap();
    let mech = Mechanism::from_design(&design).unwrap();
    let lin = LinearModel::new(&mech).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    let x = static_response(&lin, &modal);
    let stroke = lin.stroke_row().dot(&x);
    let r = design.ring.radius;
    let ei =
        design.ring.material.youngs_modulus * design.ring.width * design.ring.thickness.powi(3)
            / 12.0;
    let expected = 0.148778 * r.powi(3) / ei;
    assert!(
        (stroke - expected).abs() < 5e-3 * expected,
        "{stroke} vs {expected}"
    );
}

/// Hoppe: ω₂ = 2.6833 √(EI/(ρA R⁴)); 566.8 Hz for the worked example. The
/// ring's lumped masses are chosen to reproduce it (see
/// `RING_MODAL_MASS_FRACTION`), so this checks the lumping as implemented.
/// Also: three rigid modes of free flight.
#[test]
fn hoppe_n2_frequency_and_rigid_modes() {
    let design = preset("ring").unwrap();
    let lin = LinearModel::new(&Mechanism::from_design(&design).unwrap()).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    let rigid = modal
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Rigid)
        .count();
    assert_eq!(rigid, 3);
    let f = modal.flapping_frequency_hz().unwrap();
    assert!((f - 566.8).abs() < 5e-3 * 566.8, "{f}");
    let ring = &design.ring;
    let ei = ring.material.youngs_modulus * ring.width * ring.thickness.powi(3) / 12.0;
    let rho_a = ring.material.density * ring.width * ring.thickness;
    let hoppe = 2.6833 * (ei / (rho_a * ring.radius.powi(4))).sqrt() / (2.0 * PI);
    assert!((f - hoppe).abs() < 1e-4 * hoppe, "{f} vs {hoppe}");
    let mass: f64 = Mechanism::from_design(&design).unwrap().total_mass();
    assert!(
        (mass - 2.0 * 0.297152 * 0.7398e-3).abs() < 1e-3 * mass,
        "{mass}"
    );
}
