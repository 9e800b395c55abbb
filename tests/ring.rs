//! The bare free ring against thin-ring theory (docs/model.md §2): Roark's
//! diametral stiffness and Hoppe's n = 2 in-plane bending frequency.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use ringwing::design::preset;
use ringwing::mechanism::{Mechanism, ring_bushing_stiffness};
use ringwing::modes::ModeKind;
use ringwing::prb::{LinearModel, modal_analysis, static_response};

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
/// from a static solve of the whole free-flying ring mechanism. The PRB
/// ring is Roark's bushing, so this is an identity of the model (10⁻⁹),
/// checking the static solve and the free-flight constraints around it; the
/// beam model checks Roark independently (tests/fe_beam.rs).
#[test]
fn static_diametral_stiffness_of_the_free_ring() {
    let design = common::paper_preset("ring");
    let mech = Mechanism::from_design(&design).unwrap();
    let lin = LinearModel::new(&mech).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    let x = static_response(&lin, &modal);
    let stroke = lin.stroke_row().dot(&x);
    let r = design.ring.radius;
    let ei =
        design.ring.material.youngs_modulus * design.ring.width * design.ring.thickness.powi(3)
            / 12.0;
    let expected = (PI / 4.0 - 2.0 / PI) * r.powi(3) / ei;
    assert!(
        (stroke - expected).abs() < 1e-9 * expected,
        "{stroke} vs {expected}"
    );
}

/// Hoppe: ω₂ = (6/√5) √(EI/(ρA R⁴)); 566.8 Hz for the worked example. The
/// ring's lumps are sized to reproduce it: each carries 10/(72π(π/4 − 2/π))
/// = 0.2971524 of the ring's mass, so that Roark's stiffness on the
/// diameter's reduced mass gives Hoppe's frequency. Both are identities of
/// the lumping (10⁻⁹), not independent checks of it: that is
/// [`prb_ring_with_actuator_masses_against_the_beam_model`]. Also: three
/// rigid modes of free flight.
#[test]
fn hoppe_n2_frequency_and_rigid_modes() {
    let design = common::paper_preset("ring");
    let lin = LinearModel::new(&Mechanism::from_design(&design).unwrap()).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    let rigid = modal
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Rigid)
        .count();
    assert_eq!(rigid, 3);
    let f = modal.flapping_frequency_hz().unwrap();
    assert!((f - 566.8).abs() < 1e-3 * 566.8, "{f}: the worked example");
    let ring = &design.ring;
    let rho_a = ring.material.density * ring.width * ring.thickness;
    let hoppe = common::hoppe_n2_hz(ring);
    assert!((f - hoppe).abs() < 1e-9 * hoppe, "{f} vs {hoppe}");
    let ring_mass = rho_a * 2.0 * PI * ring.radius;
    let fraction = 10.0 / (72.0 * PI * (PI / 4.0 - 2.0 / PI));
    let mass: f64 = Mechanism::from_design(&design).unwrap().total_mass();
    assert!(
        (mass - 2.0 * fraction * ring_mass).abs() < 1e-9 * mass,
        "{mass}"
    );
}

/// The PRB ring carrying the actuator's mass (half at each of (0, ±R))
/// against the beam model of the same ring with the same point masses, a
/// second method that knows nothing of the lumping: the lumps, sized for
/// the bare ring's n = 2 mode, stay within 1 % of the beam model's first
/// elastic mode from a light to a heavy solenoid (measured 0.62 %, 0.51 %
/// and 0.26 % below it at 0.2, 1.5 and 5 g; the beam model itself is
/// 0.09 % above Hoppe on the bare ring).
#[test]
fn prb_ring_with_actuator_masses_against_the_beam_model() {
    use ringwing::analysis::fe_modal_analysis;
    use ringwing::fe::MeshDensity;
    for actuator_mass in [0.2e-3, 1.5e-3, 5e-3] {
        let mut design = preset("ring").unwrap();
        design.actuator.mass = actuator_mass;
        let lin = LinearModel::new(&Mechanism::from_design(&design).unwrap()).unwrap();
        let prb = modal_analysis(&lin)
            .unwrap()
            .flapping_frequency_hz()
            .unwrap();
        let fe = fe_modal_analysis(&design, MeshDensity::default())
            .unwrap()
            .flapping_frequency_hz()
            .unwrap();
        assert!(
            (prb - fe).abs() < 1e-2 * fe,
            "actuator {actuator_mass} kg: PRB {prb} Hz vs FE {fe} Hz"
        );
    }
}
