//! Tuning one parameter to a target flapping frequency: against the thin
//! ring's closed-form scaling, through both models, and the refusals.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{ringwing, ringwing_ok as ok};
use ringwing::analysis::{TUNE_TOLERANCE_HZ, fe_flapping_hz, prb_flapping_hz, tune};
use ringwing::design::preset;
use ringwing::error::Error;
use ringwing::fe::MeshDensity;

/// The bare ring's frequencies all go as √E (every stiffness is E times a
/// shape factor, no mass depends on E): the modulus that doubles the
/// flapping frequency is four times the steel's.
#[test]
fn doubling_the_bare_rings_frequency_takes_four_times_the_modulus() {
    let ring = preset("ring").unwrap();
    let f0 = prb_flapping_hz(&ring).unwrap();
    let t = tune(
        &ring,
        "ring.material.youngs_modulus",
        2.0 * f0,
        &prb_flapping_hz,
    )
    .unwrap();
    let e0 = ring.ring.material.youngs_modulus;
    assert!(
        ((t.value / e0) - 4.0).abs() < 1e-6,
        "E ratio {} for twice the frequency",
        t.value / e0
    );
    assert!((t.flapping_frequency_hz - 2.0 * f0).abs() < TUNE_TOLERANCE_HZ);
    assert_eq!(t.design.ring.material.youngs_modulus, t.value);
}

/// A thin ring in bending has stiffness ∝ E w t³ and mass ∝ ρ w t, so its
/// n = 2 frequency goes as t (Hoppe): two thirds of the frequency take two
/// thirds of the thickness, up to the ring's stretching, of order (t/R)².
#[test]
fn the_bare_rings_frequency_goes_as_its_thickness() {
    let ring = preset("ring").unwrap();
    let f0 = prb_flapping_hz(&ring).unwrap();
    let t = tune(&ring, "ring.thickness", f0 * 2.0 / 3.0, &prb_flapping_hz).unwrap();
    let ratio = t.value / ring.ring.thickness;
    assert!((ratio - 2.0 / 3.0).abs() < 1e-3, "thickness ratio {ratio}");
}

/// Tuning lands within the tolerance in the PRB and in the beam model, and
/// the value found reproduces the frequency when set.
#[test]
fn tuning_lands_on_the_target_in_both_models() {
    let design = preset("design3").unwrap();
    let prb = tune(&design, "wing_hinge.thickness", 25.0, &prb_flapping_hz).unwrap();
    assert!((prb.flapping_frequency_hz - 25.0).abs() < TUNE_TOLERANCE_HZ);
    let set = design
        .with_override("wing_hinge.thickness", &prb.value.to_string())
        .unwrap();
    assert_eq!(prb_flapping_hz(&set).unwrap(), prb.flapping_frequency_hz);

    let density = MeshDensity::default();
    let fe_hz = |d: &ringwing::design::Design| fe_flapping_hz(d, density);
    let fe = tune(&design, "wing_hinge.thickness", 25.0, &fe_hz).unwrap();
    assert!((fe.flapping_frequency_hz - 25.0).abs() < TUNE_TOLERANCE_HZ);
    // The two models agree on the design to about a per cent, so on the
    // value that tunes it too.
    let apart = (fe.value - prb.value).abs() / fe.value;
    assert!(apart < 0.02, "PRB and FE tuned values {apart:.4} apart");
}

/// An angle is scanned in steps (it may be negative); the lower wing's
/// hinge tunes as well as the upper one's.
#[test]
fn an_angle_is_tuned_in_steps() {
    let design = preset("design2").unwrap();
    let f0 = prb_flapping_hz(&design).unwrap();
    let t = tune(&design, "wings.0.ring_angle", f0 * 1.01, &prb_flapping_hz).unwrap();
    assert!((t.flapping_frequency_hz - f0 * 1.01).abs() < TUNE_TOLERANCE_HZ);
    assert!(t.value != design.wings[0].ring_angle);
}

/// A target no valid value reaches is refused, naming the target, the key,
/// the frequencies the valid values reach and the rule that ends them.
#[test]
fn an_unreachable_target_is_reported() {
    let design = preset("design3").unwrap();
    let err = tune(&design, "ring.thickness", 2500.0, &prb_flapping_hz).unwrap_err();
    let text = err.to_string();
    assert!(matches!(err, Error::InvalidParameter { ref key, .. } if key == "target-hz"));
    assert!(text.contains("out of reach of ring.thickness"), "{text}");
    assert!(text.contains("thin-ring theory"), "{text}");
}

/// Keys that cannot be tuned, and targets that are no frequency.
#[test]
fn what_cannot_be_tuned_is_refused() {
    let design = preset("design3").unwrap();
    for (key, target, words) in [
        ("ring.thicknes", 25.0, "unknown parameter `ring.thicknes`"),
        ("name", 25.0, "not a number"),
        ("struts.0.to.offset", 25.0, "cannot be tuned"),
        ("actuator.drive_frequency_hz", 25.0, "is unset"),
        ("ring.thickness", -1.0, "positive frequency"),
        ("ring.thickness", f64::NAN, "positive frequency"),
    ] {
        let err = tune(&design, key, target, &prb_flapping_hz).unwrap_err();
        assert!(err.to_string().contains(words), "{key}: {err}");
    }
}

/// The command line prints what `modal --set` reproduces, and refuses in
/// one line with status 2.
#[test]
fn the_tune_command_prints_a_value_that_modal_reproduces() {
    let out: serde_json::Value = serde_json::from_str(&ok(&[
        "tune",
        "design3",
        "--target-hz",
        "23.5",
        "--vary",
        "ring.thickness",
        "--json",
    ]))
    .unwrap();
    assert_eq!(out["parameter"], "ring.thickness");
    assert_eq!(out["model"], "prb");
    assert_eq!(out["prb_model"], "attached");
    let value = out["value"].as_f64().unwrap();
    let set = format!("ring.thickness={value}");
    let modal: serde_json::Value =
        serde_json::from_str(&ok(&["modal", "design3", "--set", &set, "--json"])).unwrap();
    let hz = modal["flapping_frequency_hz"].as_f64().unwrap();
    assert_eq!(hz, out["flapping_frequency_hz"].as_f64().unwrap());
    assert!((hz - 23.5).abs() < TUNE_TOLERANCE_HZ);

    let refused = ringwing(&[
        "tune",
        "design3",
        "--target-hz",
        "2500",
        "--vary",
        "ring.thickness",
    ]);
    assert_eq!(refused.status.code(), Some(2));
    let err = String::from_utf8(refused.stderr).unwrap();
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("target-hz = 2500"), "{err}");
}
