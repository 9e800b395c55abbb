//! The sensitivity study against independent numbers: the thin ring's
//! closed-form exponents, wider central differences taken here through the
//! `--set` path, and the linear response's exact scalings.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ringwing::analysis::{Quantities, StudyModel, quantities, sensitivity};
use ringwing::design::{Design, preset};
use ringwing::fe::MeshDensity;

/// The row of `key` in `design`'s study: (flapping, amplitude, stress).
fn row(study: &ringwing::analysis::SensitivityStudy, key: &str) -> (f64, Option<f64>, Option<f64>) {
    let r = study
        .rows
        .iter()
        .find(|r| r.parameter.key == key)
        .unwrap_or_else(|| panic!("no row {key}"));
    (r.flapping, r.amplitude, r.peak_stress)
}

/// The bare ring's n = 2 frequency goes as (t / R²) √(E / ρ) (Hoppe), and
/// not with the strip's width: in the PRB model to 10⁻³, in the beam model
/// to 1 %.
#[test]
fn the_bare_ring_follows_the_thin_ring_exponents() {
    let ring = preset("ring").unwrap();
    for (model, tolerance) in [
        (StudyModel::Prb, 1e-3),
        (StudyModel::Fe(MeshDensity::default()), 1e-2),
    ] {
        let study = sensitivity(&ring, model).unwrap();
        for (key, exponent) in [
            ("ring.radius", -2.0),
            ("ring.thickness", 1.0),
            ("ring.material.youngs_modulus", 0.5),
            ("ring.material.density", -0.5),
        ] {
            let (flapping, _, _) = row(&study, key);
            assert!(
                (flapping - exponent).abs() < tolerance,
                "{model:?} {key}: {flapping} against {exponent}"
            );
        }
        assert!(
            study.unused.contains(&"wing.span"),
            "a ring without wings does not depend on them: {:?}",
            study.unused
        );
        let width = study
            .rows
            .iter()
            .find(|r| r.parameter.key == "ring.width")
            .map_or(0.0, |r| r.flapping);
        assert!(width.abs() < tolerance, "{model:?} width {width}");
    }
}

/// `key` of `design` set to `value` through the `--set` path.
fn with(design: &Design, key: &str, value: f64) -> Quantities {
    let changed = design
        .with_overrides(&[(key, value.to_string().as_str())])
        .unwrap();
    quantities(&changed, StudyModel::Prb).unwrap()
}

/// Design 3's derivatives of all three quantities equal central
/// differences at ±1 % taken through `--set` overrides, to 1 % (their
/// truncation error is about 10⁻⁴ relative).
#[test]
fn design3_derivatives_equal_wider_central_differences() {
    let design = preset("design3").unwrap();
    let study = sensitivity(&design, StudyModel::Prb).unwrap();
    assert!(study.rows.len() >= 15, "{} rows", study.rows.len());
    for key in [
        "ring.thickness",
        "ring.radius",
        "wing_hinge.thickness",
        "wing_hinge.length",
        "wing.span",
        "strut_hinge.thickness",
    ] {
        let value = design.number_at(key).unwrap().unwrap();
        let (up, down) = (
            with(&design, key, value * 1.01),
            with(&design, key, value * 0.99),
        );
        let span = 1.01_f64.ln() - 0.99_f64.ln();
        let d = |a: f64, b: f64| (a.ln() - b.ln()) / span;
        let expected = [
            d(up.flapping_hz, down.flapping_hz),
            d(up.amplitude_rad.unwrap(), down.amplitude_rad.unwrap()),
            d(
                up.peak_flexure_stress.unwrap(),
                down.peak_flexure_stress.unwrap(),
            ),
        ];
        let (flapping, amplitude, stress) = row(&study, key);
        for (name, found, wanted) in [
            ("flapping", flapping, expected[0]),
            ("amplitude", amplitude.unwrap(), expected[1]),
            ("stress", stress.unwrap(), expected[2]),
        ] {
            assert!(
                (found - wanted).abs() <= 0.01 * wanted.abs().max(0.05),
                "{key} {name}: {found} against {wanted}"
            );
        }
    }
}

/// The steady response is linear in the force, and at the undamped natural
/// frequency of a lightly damped resonance goes as 1 / c: the force's
/// derivatives of amplitude and stress are 1 and the frequency's 0; the
/// damping coefficient's amplitude derivative is −1 to 1 %.
#[test]
fn the_linear_response_scales_with_the_force_and_the_damping() {
    let design = preset("design3").unwrap();
    let study = sensitivity(&design, StudyModel::Prb).unwrap();
    let (flapping, amplitude, stress) = row(&study, "actuator.force_amplitude");
    assert!(flapping.abs() < 1e-9, "{flapping}");
    assert!((amplitude.unwrap() - 1.0).abs() < 1e-6, "{amplitude:?}");
    assert!((stress.unwrap() - 1.0).abs() < 1e-6, "{stress:?}");
    let (_, amplitude, _) = row(&study, "aerodynamics.damping_coefficient");
    assert!((amplitude.unwrap() + 1.0).abs() < 1e-2, "{amplitude:?}");
}
