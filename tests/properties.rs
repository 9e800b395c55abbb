//! Over random valid designs the solver never panics: every analysis
//! returns finite results or a clear error.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use proptest::prelude::*;
use ringwing::analysis::{analyze, fe_modal_analysis, start_up};
use ringwing::design::{Design, StrutEnd, preset};
use ringwing::error::Error;
use ringwing::fe::MeshDensity;

/// A preset with its geometry and sections perturbed over wide ranges.
fn design() -> impl Strategy<Value = Design> {
    (
        prop::sample::select(vec!["ring", "design1", "design2", "design3", "design4"]),
        (0.005..0.04f64, 5e-5..0.6e-3f64, 1e-3..0.01f64),
        (5e-6..1e-4f64, 0.5e-3..5e-3f64),
        (0.01..0.06f64, 0.2e-3..2e-3f64, 1u32..6),
        (0.1e-3..6e-3f64, -0.4..0.4f64, -0.3..0.3f64),
        (0.0..0.02f64, 0.0..1.0f64, 0.0..0.01f64),
    )
        .prop_map(
            |(
                name,
                (r, t, w),
                (ht, hl),
                (span, spar, segments),
                (lever, da, ds),
                (mass, force, c),
            )| {
                let mut d = preset(name).unwrap();
                d.ring.radius = r;
                d.ring.thickness = t;
                d.ring.width = w;
                d.wing_hinge.thickness = ht;
                d.wing_hinge.length = hl;
                d.strut_hinge.thickness = ht;
                d.wing.span = span;
                d.wing.spar.diameter = spar;
                if name == "design1" {
                    d.wing.segments = segments;
                }
                for mount in &mut d.wings {
                    mount.ring_angle += da * mount.ring_angle.sin().signum() * mount.side.sign();
                }
                for strut in &mut d.struts {
                    for end in [&mut strut.from, &mut strut.to] {
                        match end {
                            StrutEnd::Ring { angle } => *angle += ds,
                            StrutEnd::Wing { position, .. } => *position = lever,
                        }
                    }
                }
                d.actuator.mass = mass;
                d.actuator.force_amplitude = force;
                d.aerodynamics.damping_coefficient = c;
                d
            },
        )
}

fn finite(x: f64) -> bool {
    x.is_finite()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn analyses_return_finite_results_or_a_clear_error(d in design()) {
        match analyze(&d) {
            Ok(a) => {
                prop_assert!(a.modal.modes.iter().all(|m| finite(m.frequency_hz)));
                prop_assert!(finite(a.drive_hz) && a.drive_hz > 0.0);
                for p in &a.response.points {
                    prop_assert!(finite(p.wing_root_rotation_amplitude) && finite(p.stroke_amplitude));
                }
                match start_up(&d, 0.02, None) {
                    Ok(samples) => prop_assert!(samples.iter().all(|s| finite(s.wing_root_rotation) && finite(s.energy))),
                    Err(e) => prop_assert!(!e.to_string().is_empty()),
                }
            }
            Err(Error::InvalidParameter { key, rule, .. }) => {
                prop_assert!(!key.is_empty() && !rule.is_empty());
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    /// The beam model of any valid design meshes and solves, or says why:
    /// finite frequencies, three rigid modes, a flapping mode where the
    /// actuator pushes.
    #[test]
    fn the_beam_model_returns_finite_modes_or_a_clear_error(d in design()) {
        let coarse = MeshDensity { ring_elements: 48, flexure_elements: 2, spar_elements: 4, strut_elements: 2 };
        match fe_modal_analysis(&d, coarse) {
            Ok(fe) => {
                prop_assert!(fe.modes.iter().all(|m| finite(m.frequency_hz) && m.shape.iter().all(|x| finite(*x))));
                prop_assert!(fe.modes.len() > 3);
                if d.actuator.force_amplitude > 0.0 {
                    prop_assert!(fe.flapping_frequency_hz().is_some());
                }
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    /// Overrides with arbitrary text never panic and keep the design valid.
    #[test]
    fn arbitrary_overrides_are_accepted_or_refused(
        key in prop::sample::select(vec![
            "ring.radius", "ring.thickness", "wing.segments", "wings.0.ring_angle",
            "struts.1.to.position", "actuator.drive_frequency_hz", "wing.spar.material.density",
            "options.plane_strain_hinges", "wings.0.side", "struts.0.from", "ring", "nope.x",
        ]),
        value in prop_oneof![
            any::<f64>().prop_map(|v| v.to_string()),
            "[a-z{}\\[\\]0-9.,:\" -]{0,12}",
        ],
    ) {
        let base = preset("design3").unwrap();
        if let Ok(d) = base.with_override(key, &value) {
            prop_assert!(d.validate().is_ok());
        }
    }

    /// Arbitrary URL fragments never panic: a design or a clear error.
    #[test]
    fn arbitrary_fragments_are_accepted_or_refused(
        tail in "[a-z0-9._=&%#\\[\\]{}\":-]{0,80}",
    ) {
        for fragment in [tail.clone(), format!("preset=design3&{tail}")] {
            match ringwing::design::from_fragment(&fragment) {
                Ok((_, d)) => prop_assert!(d.validate().is_ok()),
                Err(e) => prop_assert!(!e.to_string().is_empty()),
            }
        }
    }
}
