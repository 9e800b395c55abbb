//! The test rig (physics.md §12): springs and masses from ring points to
//! the ground lift the free-flight rigid modes to the closed form of a mass
//! on springs, in both models; stiffness raises and mass lowers every
//! frequency (Rayleigh).

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::PI;

use ringwing::analysis::{Linearised, fe_modal_analysis};
use ringwing::design::{Design, preset};
use ringwing::fe::MeshDensity;
use ringwing::modes::ModeKind;

/// The PRB (attached-ring) and beam models' frequencies of `design`, Hz,
/// and how many of their modes are rigid.
fn frequencies(design: &Design) -> [(Vec<f64>, usize); 2] {
    let lin = Linearised::new(design).unwrap();
    let prb: Vec<f64> = lin.modal.modes.iter().map(|m| m.frequency_hz).collect();
    let prb_rigid = lin
        .modal
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Rigid)
        .count();
    let fe = fe_modal_analysis(design, MeshDensity::default()).unwrap();
    let fe_rigid = fe
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Rigid)
        .count();
    let fe = fe.modes.iter().map(|m| m.frequency_hz).collect();
    [(prb, prb_rigid), (fe, fe_rigid)]
}

/// The bare ring (R 20 mm, 5 × 0.2 mm steel, 0.74 g) on springs k = 10 N/m
/// at its top and bottom, with 0.1 g at each: all its mass sits at the
/// radius, so J = M R² and its two translations and its rotation all have
/// ω = √(2k/M), M = 0.74 + 0.2 g: 23.22 Hz (0.5 %; the ring's own modes lie
/// at 500 Hz), where free flight has three rigid modes. Held at the top
/// alone (with its 0.1 g) it keeps the rotation about that point, and its
/// other two modes are √(k/M) along the spring and, sideways, a sway about
/// the centre of mass G with ω² = k (1/M + d²/J_G): G sits m R/M above the
/// ring's centre, d = R − m R/M below the spring, J_G = M R² − m² R²/M
/// (M = 0.84 g: 17.37 and 23.22 Hz).
#[test]
fn the_rigs_springs_lift_the_rigid_modes_to_a_mass_on_springs() {
    let mut ring = preset("ring").unwrap();
    let r = &ring.ring;
    let ring_mass = r.material.density * 2.0 * PI * r.radius * r.width * r.thickness;
    assert!((ring_mass - 0.7398e-3).abs() < 1e-7);
    for (model, (_, rigid)) in ["PRB", "FE"].iter().zip(frequencies(&ring)) {
        assert_eq!(rigid, 3, "{model}: free flight");
    }
    let (k, m) = (10.0, 1e-4);
    ring.suspension.stiffness = k;
    ring.suspension.mass = m;
    let total = ring_mass + 2.0 * m;
    let expected = (2.0 * k / total).sqrt() / (2.0 * PI);
    assert!((expected - 23.22).abs() < 0.01, "{expected}");
    for (model, (f, rigid)) in ["PRB", "FE"].iter().zip(frequencies(&ring)) {
        assert_eq!(rigid, 0, "{model}: the rig holds every rigid motion");
        for f in &f[..3] {
            assert!(
                (f - expected).abs() < 5e-3 * expected,
                "{model}: {f} Hz against {expected} Hz"
            );
        }
        assert!(f[3] > 400.0, "{model}: the ring's own modes stay up");
    }
    ring.suspension.points = vec![PI / 2.0];
    let total = ring_mass + m;
    let radius = ring.ring.radius;
    let lever = radius * (1.0 - m / total);
    let inertia = total * radius * radius - m * m * radius * radius / total;
    let along = (k / total).sqrt() / (2.0 * PI);
    let sideways = (k * (1.0 / total + lever * lever / inertia)).sqrt() / (2.0 * PI);
    assert!((along - 17.37).abs() < 0.01 && (sideways - 23.22).abs() < 0.01);
    for (model, (f, rigid)) in ["PRB", "FE"].iter().zip(frequencies(&ring)) {
        assert_eq!(rigid, 1, "{model}: the rotation about the held point");
        assert!(
            (f[1] - along).abs() < 5e-3 * along,
            "{model}: {} against {along}",
            f[1]
        );
        assert!(
            (f[2] - sideways).abs() < 5e-3 * sideways,
            "{model}: {} against {sideways}",
            f[2]
        );
    }
}

/// Rayleigh: a stiffness added to a structure cannot lower any of its
/// frequencies, and a mass added cannot raise any. Design 3 on springs of
/// 50 N/m at the actuator's points has every mode at or above free
/// flight's (past the rigid ones), and with 0.5 g there at or below; the
/// flapping mode moves the same way in both models, which agree within 1 %.
#[test]
fn stiffness_raises_and_mass_lowers_every_frequency() {
    let free = preset("design3").unwrap();
    let mut sprung = free.clone();
    sprung.suspension.stiffness = 50.0;
    let mut loaded = free.clone();
    loaded.suspension.mass = 5e-4;
    let models = frequencies(&free)
        .into_iter()
        .zip(frequencies(&sprung))
        .zip(frequencies(&loaded));
    for (model, (((f0, _), (fs, _)), (fm, rigid))) in ["PRB", "FE"].iter().zip(models) {
        assert_eq!(rigid, 3, "{model}: a mass alone holds nothing");
        // The i-th frequency of each, counting free flight's rigid modes.
        for i in 3..12 {
            assert!(
                fs[i] >= f0[i] * (1.0 - 1e-6),
                "{model} mode {i}: {} < {}",
                fs[i],
                f0[i]
            );
            assert!(
                fm[i] <= f0[i] * (1.0 + 1e-6),
                "{model} mode {i}: {} > {}",
                fm[i],
                f0[i]
            );
        }
    }
    let flapping = |design: &Design| {
        let prb = Linearised::new(design).unwrap().flapping_hz().unwrap();
        let fe = fe_modal_analysis(design, MeshDensity::default())
            .unwrap()
            .flapping_frequency_hz()
            .unwrap();
        assert!((prb - fe).abs() < 0.01 * fe, "{prb} against {fe}");
        prb
    };
    let (a, b, c) = (flapping(&free), flapping(&sprung), flapping(&loaded));
    assert!(b > a && c < a, "{a} {b} {c}");
}
