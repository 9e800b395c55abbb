//! Flexure and ring ratings: the flexure pivots' stiffness, surface stress
//! and rotation limit, the plane-strain option (docs/model.md §3), and
//! the ring's peak bending stress from the actuator stroke (Roark, §2).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use ringwing::design::{Design, StrutEnd};
use ringwing::mechanism::{Joint, Mechanism};
use ringwing::prb::{LinearModel, modal_analysis, static_response};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Design 3 with its wing flexures made l × 3 mm × 50 µm spring steel,
/// E = 210 GPa, allowed stress 1200 MPa (the worked examples of docs/model.md §3).
fn design3_with_wing_hinge(length: f64) -> Design {
    let mut d = common::paper_preset("design3");
    let h = &mut d.wing_hinge;
    h.length = length;
    h.width = 3e-3;
    h.thickness = 50e-6;
    h.material.youngs_modulus = 210e9;
    h.material.yield_strength = 1200e6;
    // The strut ends past the flexure, on the rigid wing, as validation
    // asks (the joints' ratings do not depend on where they are).
    for strut in &mut d.struts {
        if let StrutEnd::Wing { position, .. } = &mut strut.to {
            *position = 3e-3;
        }
    }
    d
}

/// The root joints of the mechanism's wings (the wing flexures of a hinged
/// design), checked to be named and rated as flexures.
fn wing_hinges(mech: &Mechanism) -> Vec<&Joint> {
    assert!(!mech.wings.is_empty());
    mech.wings
        .iter()
        .map(|w| {
            let j = mech
                .joints
                .iter()
                .find(|j| j.name == format!("{} hinge", w.name))
                .unwrap();
            assert!(j.name.ends_with(" hinge"), "{}", j.name);
            assert!(j.flexure.is_some(), "{}", j.name);
            j
        })
        .collect()
}

/// The strut-end joints (a strut flexure at each end of each strut).
fn strut_flexures(mech: &Mechanism) -> Vec<&Joint> {
    let joints: Vec<&Joint> = mech
        .joints
        .iter()
        .filter(|j| j.name.starts_with("strut ") && j.name.ends_with(" flexure"))
        .collect();
    assert!(!joints.is_empty());
    joints
}

/// Small-length flexural pivot (Howell & Midha 1994), docs/model.md §3:
/// l × w × t = 1 mm × 3 mm × 50 µm, E = 210 GPa gives
/// K = E w t³/(12 l) = 6.5625 mN m/rad, and at an allowed surface stress of
/// 1200 MPa the largest rotation θ_max = 2 σ l/(E t) = 0.228571 rad =
/// 13.10°; doubling the length halves K to 3.2813 mN m/rad and doubles
/// θ_max to 26.19°. The surface stress σ = E t θ/(2 l) is 525 MPa at
/// θ = 0.1 rad for the 1 mm flexure (either sign of θ) and the allowed
/// stress at θ_max. Every wing hinge of the Design 3 mechanism carries
/// these numbers.
#[test]
fn wing_flexure_stiffness_stress_and_rotation_limit() {
    for (length, k_card, theta_card_deg) in [(1e-3, 6.5625e-3, 13.10), (2e-3, 3.2813e-3, 26.19)] {
        let mech = Mechanism::from_design(&design3_with_wing_hinge(length)).unwrap();
        let hinges = wing_hinges(&mech);
        assert_eq!(hinges.len(), 4);
        for j in hinges {
            // The card's K to its printed digits (5 significant), and the
            // exact closed form to 1e-9.
            assert!(
                rel(j.stiffness, k_card) < 2e-5,
                "{}: {}",
                j.name,
                j.stiffness
            );
            let k_exact = 6.5625e-3 * 1e-3 / length;
            assert!(
                rel(j.stiffness, k_exact) < 1e-9,
                "{}: {}",
                j.name,
                j.stiffness
            );
            let rating = j.flexure.as_ref().unwrap();
            assert_eq!(rating.length, length);
            assert_eq!(rating.thickness, 50e-6);
            assert_eq!(rating.modulus, 210e9);
            assert_eq!(rating.allowed_stress, 1200e6);
            let theta_max = rating.max_rotation();
            assert!(
                (theta_max.to_degrees() - theta_card_deg).abs() < 0.01,
                "{}: {}°",
                j.name,
                theta_max.to_degrees()
            );
            let theta_exact = 2.0 * 1200e6 * length / (210e9 * 50e-6);
            assert!(rel(theta_max, theta_exact) < 1e-12);
            assert!(rel(rating.stress(theta_max), 1200e6) < 1e-12);
            let sigma = 525e6 * 1e-3 / length;
            assert!(rel(rating.stress(0.1), sigma) < 1e-12);
            assert!(rel(rating.stress(-0.1), sigma) < 1e-12);
        }
    }
}

/// The plane-strain option (docs/model.md §3: E/(1 − ν²) for strips much
/// wider than thick): every wing and strut flexure of Design 3 becomes
/// 1/(1 − ν²) stiffer, with ν its own material's (0.30 for the wing
/// flexures, set to 0.35 for the strut flexures here so that the two are
/// told apart: ratios 1.098901 and 1.139601), its rating's modulus is
/// E/(1 − ν²) and its rotation limit shrinks by (1 − ν²). The ring, which
/// is no hinge, keeps its stiffness. The plain stiffnesses are the closed
/// form E w t³/(12 l) of each flexure's dimensions.
#[test]
fn plane_strain_option_scales_every_flexure_by_its_own_poisson_factor() {
    let mut plain = common::paper_preset("design3");
    plain.strut_hinge.material.poissons_ratio = 0.35;
    let mut strained = plain.clone();
    strained.options.plane_strain_hinges = true;
    let m_plain = Mechanism::from_design(&plain).unwrap();
    let m_strained = Mechanism::from_design(&strained).unwrap();

    let cases = [
        (
            &plain.wing_hinge,
            wing_hinges(&m_plain),
            wing_hinges(&m_strained),
            1.0 / (1.0 - 0.30 * 0.30),
        ),
        (
            &plain.strut_hinge,
            strut_flexures(&m_plain),
            strut_flexures(&m_strained),
            1.0 / (1.0 - 0.35 * 0.35),
        ),
    ];
    for (hinge, a, b, factor) in cases {
        assert_eq!(a.len(), b.len());
        let e = hinge.material.youngs_modulus;
        let k_plain = e * hinge.width * hinge.thickness.powi(3) / (12.0 * hinge.length);
        for (ja, jb) in a.iter().zip(&b) {
            assert_eq!(ja.name, jb.name);
            assert!(rel(ja.stiffness, k_plain) < 1e-12, "{}", ja.name);
            assert!(
                rel(jb.stiffness, factor * k_plain) < 1e-12,
                "{}: {} vs {}",
                jb.name,
                jb.stiffness / ja.stiffness,
                factor
            );
            let (ra, rb) = (ja.flexure.as_ref().unwrap(), jb.flexure.as_ref().unwrap());
            assert_eq!(ra.modulus, e);
            assert!(rel(rb.modulus, factor * e) < 1e-12);
            assert!(rel(rb.max_rotation(), ra.max_rotation() / factor) < 1e-12);
        }
    }
    assert_eq!(m_plain.bushings, m_strained.bushings);
}

/// The ring's peak bending stress from the actuator stroke s (change of the
/// loaded diameter), computed here from the design's R, w, t, E alone:
/// I = w t³/12, Roark's diametral stiffness (Table 9.2 case 1)
/// k = EI/R³/(π/4 − 2/π), the load F = k s, the moment at the load points
/// M = F R/π, the surface stress σ = M (t/2)/I. For Design 3 (R = 15 mm,
/// 5 mm × 0.15 mm, E = 210 GPa) k = 588.1 N/m and a 0.1 mm stroke gives
/// σ = 14.976 MPa. The mechanism's ring rating carries the design's radius,
/// section modulus w t²/6 and allowed stress, and the worked ring of
/// docs/model.md §2 (t = 0.2 mm, the "ring" preset) has k ≈ 1394 N/m.
#[test]
fn ring_stress_from_the_stroke_follows_roark() {
    for name in ["design3", "ring"] {
        let d = common::paper_preset(name);
        let ring = &d.ring;
        let (r, w, t, e) = (
            ring.radius,
            ring.width,
            ring.thickness,
            ring.material.youngs_modulus,
        );
        let i = w * t.powi(3) / 12.0;
        let k = e * i / r.powi(3) / (PI / 4.0 - 2.0 / PI);
        let mech = Mechanism::from_design(&d).unwrap();
        let rating = mech.ring.as_ref().unwrap();
        assert_eq!(rating.radius, r);
        assert!(rel(rating.section_modulus, w * t * t / 6.0) < 1e-12);
        assert_eq!(rating.allowed_stress, ring.material.yield_strength);
        assert!(rel(rating.diametral_stiffness, k) < 1e-9, "{name}");
        for stroke in [1e-4_f64, -2.5e-5, 1e-3] {
            let force = k * stroke.abs();
            let moment = force * r / PI;
            let sigma = moment * (t / 2.0) / i;
            assert!(
                rel(rating.stress(stroke), sigma) < 1e-9,
                "{name}, stroke {stroke}: {} vs {sigma}",
                rating.stress(stroke)
            );
        }
        match name {
            "design3" => {
                assert!(rel(k, 588.1) < 1e-4, "{k}");
                assert!(rel(rating.stress(1e-4), 14.976e6) < 1e-4);
            }
            _ => assert!(rel(rating.diametral_stiffness, 1394.0) < 1e-4),
        }
    }
}

/// The rating applied to the model's own stroke: for the bare free ring
/// (the "ring" preset) under the actuator's diametral pair F = 1 N, the
/// static stroke of the linearised mechanism is Roark's
/// (π/4 − 2/π) F R³/EI, so the rated stress is that of the moment F R/π at
/// the load points, σ = 6 F R/(π w t²) = 143.24 MPa, whatever the
/// stiffness.
#[test]
fn ring_stress_of_the_static_stroke_is_that_of_the_load_point_moment() {
    let d = common::paper_preset("ring");
    let mech = Mechanism::from_design(&d).unwrap();
    let lin = LinearModel::new(&mech).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    let x = static_response(&lin, &modal);
    let stroke = lin.stroke_row().dot(&x);
    let ring = &d.ring;
    let (r, w, t) = (ring.radius, ring.width, ring.thickness);
    let ei = ring.material.youngs_modulus * w * t.powi(3) / 12.0;
    assert!(rel(stroke, (PI / 4.0 - 2.0 / PI) * r.powi(3) / ei) < 1e-9);
    let sigma = 6.0 * r / (PI * w * t * t);
    assert!(rel(sigma, 143.24e6) < 1e-4, "{sigma}");
    let rated = mech.ring.as_ref().unwrap().stress(stroke);
    assert!(rel(rated, sigma) < 1e-9, "{rated} vs {sigma}");
}
