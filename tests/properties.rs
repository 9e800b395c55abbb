//! Over random valid designs the solver never panics: every analysis
//! returns finite results or a clear error. Beyond that, the answers obey
//! the physics that holds for every design: eigenfrequencies scale as the
//! square root of the Young's moduli, a free mechanism has three rigid modes
//! and one flapping mode, and most generated designs do solve.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::{RngAlgorithm, RngSeed, TestRng, TestRunner};
use ringwing::analysis::{
    FeModalAnalysis, Linearised, analyze, fe_modal_analysis, prb_flapping_hz,
    prb_flapping_within_allowed, prb_flapping_within_allowed_by_inverse_iteration, start_up,
    steady_stresses_within_allowed,
};
use ringwing::design::{ARCHIVED_NAMES, Design, PRESET_NAMES, PrbModel, StrutEnd, preset};
use ringwing::error::Error;
use ringwing::fe::MeshDensity;
use ringwing::modes::ModeKind;

/// A preset with its geometry and sections perturbed over wide ranges: the
/// bare ring, Design 1 and the first versions of Designs 2 to 4, whose
/// hinges at 60° leave room to turn them by up to ±0.4 rad (the redesigned
/// presets' at 80° would cross to the ring's other side half the time).
fn design() -> impl Strategy<Value = Design> {
    (
        prop::sample::select(vec![
            "ring",
            "design1",
            "design2-v1",
            "design3-v1",
            "design4-v1",
        ]),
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
                            StrutEnd::Wing { position, .. } => *position = hl + lever,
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

/// The coarse beam mesh the properties use (fast; the physics checked here
/// does not depend on the mesh).
const COARSE: MeshDensity = MeshDensity {
    ring_elements: 48,
    flexure_elements: 2,
    spar_elements: 4,
    strut_elements: 2,
};

/// `d` with every Young's modulus in it multiplied by `s`: ring, both
/// flexure hinges, spar, membrane and strut; and a drive frequency the
/// design names by √s, as its modes go (the attached ring spaces its nodes
/// for the higher of the drive and the flapping frequency).
fn with_moduli_scaled(d: &Design, s: f64) -> Design {
    let mut d = d.clone();
    if let Some(f) = d.actuator.drive_frequency_hz.as_mut() {
        *f *= s.sqrt();
    }
    for material in [
        &mut d.ring.material,
        &mut d.wing_hinge.material,
        &mut d.strut_hinge.material,
        &mut d.wing.spar.material,
        &mut d.wing.membrane.material,
        &mut d.strut.material,
    ] {
        material.youngs_modulus *= s;
    }
    d
}

/// Checks that `scaled` is `base` times √s mode by mode: elastic modes to
/// 10⁻⁶ relative, rigid ones (0 Hz) to 10⁻⁹ of the highest frequency.
fn frequencies_scale(
    base: &[f64],
    scaled: &[f64],
    s: f64,
    tolerance: f64,
) -> Result<(), TestCaseError> {
    prop_assert_eq!(base.len(), scaled.len());
    let root = s.sqrt();
    let top = base.iter().copied().fold(0.0, f64::max) * root;
    for (i, (&f, &g)) in base.iter().zip(scaled).enumerate() {
        let want = f * root;
        prop_assert!(
            (g - want).abs() <= tolerance * want + 1e-9 * top,
            "mode {}: {} Hz × √{} = {} Hz, found {} Hz",
            i,
            f,
            s,
            want,
            g
        );
    }
    Ok(())
}

/// `cases` cases drawn from a fixed seed: the same cases on every run and
/// every machine, so that a failure is reproduced by rerunning the test and
/// never lands by chance. No failure file: the seed is the record.
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(0x5249_4e47),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A deterministic stream of [`design`]s: the same designs on every run.
fn generated_designs(count: usize) -> Vec<Design> {
    let mut runner = TestRunner::new_with_rng(
        ProptestConfig::default(),
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    let strategy = design();
    (0..count)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect()
}

/// Most generated designs are valid and solve, so the properties in this
/// file test the solver rather than the validation. Over 256 designs drawn with
/// a fixed seed, 223 (87 %) validate and every one of those solves: the
/// PRB modes and sweep (`analyze`), and for the first 64 (56 valid) the
/// beam model's modes on the coarse mesh. The 33 refused are all Design 1
/// variants whose wing, moved along the ring, crossed to the other side of
/// the ring's top ("must be on the wing's own side"). Floors asserted: 80 %
/// of all designs solve with the PRB model, 75 % with the beam model, and
/// every design that validates solves with both.
#[test]
fn most_generated_designs_solve() {
    let designs = generated_designs(256);
    let valid = designs.iter().filter(|d| d.validate().is_ok()).count();
    let mut prb = 0;
    for d in &designs {
        match analyze(d) {
            Ok(_) => prb += 1,
            Err(e) => assert!(
                d.validate().is_err(),
                "a valid design fails to solve: {e}\n{}",
                d.to_json()
            ),
        }
    }
    assert!(
        prb as f64 >= 0.80 * designs.len() as f64,
        "{prb} of {} designs solve (measured: 223)",
        designs.len()
    );
    assert_eq!(prb, valid, "every valid design solves, and only those");
    let mut fe = 0;
    for d in &designs[..64] {
        match fe_modal_analysis(d, COARSE) {
            Ok(_) => fe += 1,
            Err(e) => assert!(
                d.validate().is_err(),
                "a valid design's beam model fails: {e}\n{}",
                d.to_json()
            ),
        }
    }
    assert!(fe >= 48, "{fe} of 64 beam models solve (measured: 56)");
}

/// The flapping frequency without the mode shapes (what maps and tuning
/// use) is the modal analysis's to the bit, and refused where it is: over
/// every preset and archived design in both PRB models, and 128 generated
/// designs. So is the frequency of an app's map cell, and a tolerance
/// sample's (inverse iteration where it shows the flapping mode) to 10⁻⁸,
/// each with its steady stresses' verdict from the direct solve of the
/// dynamic stiffness the same as from the modes.
#[test]
fn the_flapping_frequency_alone_equals_the_modal_analysis_s() {
    let named = PRESET_NAMES.iter().chain(&ARCHIVED_NAMES).flat_map(|name| {
        let d = preset(name).unwrap();
        let mut paper = d.clone();
        paper.options.prb_model = PrbModel::TwoHalves;
        [d, paper]
    });
    let mut solved = 0;
    for d in named.chain(generated_designs(128)) {
        let alone = prb_flapping_hz(&d);
        let full = Linearised::new(&d).and_then(|lin| lin.flapping_hz());
        let checked = Linearised::new(&d)
            .and_then(|lin| Ok((lin.flapping_hz()?, steady_stresses_within_allowed(&lin)?)));
        // A map cell's frequency is the modal analysis's to the bit; a
        // tolerance sample's, by inverse iteration where it shows the
        // flapping mode, to the full eigensolver's round-off.
        for (sampled, tolerance) in [
            (prb_flapping_within_allowed(&d), 0.0),
            (prb_flapping_within_allowed_by_inverse_iteration(&d), 1e-8),
        ] {
            match (&sampled, &checked) {
                (Ok((a, a_within)), Ok((f, f_within))) => {
                    assert!((a - f).abs() <= tolerance * f, "{a} against {f}");
                    assert_eq!(a_within, f_within, "{}", d.to_json());
                }
                (Err(a), Err(f)) => assert_eq!(a.to_string(), f.to_string()),
                (a, f) => panic!("{a:?} against {f:?}\n{}", d.to_json()),
            }
        }
        match (alone, full) {
            (Ok(a), Ok(f)) => {
                assert_eq!(a.to_bits(), f.to_bits(), "{a} against {f}");
                solved += 1;
            }
            (Err(a), Err(f)) => assert_eq!(a.to_string(), f.to_string()),
            (a, f) => panic!("{a:?} against {f:?}\n{}", d.to_json()),
        }
    }
    assert!(solved > 100, "{solved} designs solved");
}

proptest! {
    #![proptest_config(config(64))]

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
        match fe_modal_analysis(&d, COARSE) {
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

    /// Numbers given to `with_numbers` come out as their texts do from
    /// `with_overrides`: the same design, or the same refusal (an unknown
    /// key, a key set twice, a flag or a name given a number, an index given
    /// a fraction, a number the rules refuse, one not finite).
    #[test]
    fn numbers_are_set_as_their_texts_are(
        pairs in prop::collection::vec(
            (
                prop::sample::select(vec![
                    "ring.radius", "ring.thickness", "wing.segments", "wings.0.ring_angle",
                    "wings.00.ring_angle", "struts.1.to.position", "struts.0.to.wing",
                    "actuator.drive_frequency_hz", "options.plane_strain_hinges", "wings.0.side",
                    "ring", "nope.x", "wings.9.ring_angle",
                ]),
                prop_oneof![any::<f64>(), (-3i32..40).prop_map(f64::from), 1e-4..0.1f64],
            ),
            1..4,
        ),
    ) {
        let base = preset("design3").unwrap();
        let texts: Vec<(&str, String)> = pairs.iter().map(|&(k, v)| (k, v.to_string())).collect();
        let by_text: Vec<(&str, &str)> = texts.iter().map(|(k, t)| (*k, t.as_str())).collect();
        match (base.with_overrides(&by_text), base.with_numbers(&pairs)) {
            (Ok(a), Ok(b)) => prop_assert_eq!(a, b),
            (Err(a), Err(b)) => prop_assert_eq!(a.to_string(), b.to_string()),
            (a, b) => prop_assert!(false, "{:?} against {:?}", a.map(|_| ()), b.map(|_| ())),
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

    /// Stiffness is linear in every Young's modulus and mass independent of
    /// it, so scaling all moduli by s scales K by s and leaves M: every PRB
    /// eigenfrequency scales by √s (relative 10⁻⁶; the rigid modes stay at
    /// 0 Hz), and the flapping frequency with them. Powers of four only:
    /// with other factors K's rounding changes, and on the generated
    /// designs' worst-conditioned cases (two wings a few 10⁻⁵ rad apart on a
    /// ring, flexures 5 µm thick) a mode then moved by 1.6·10⁻⁶; and the
    /// attached-ring model's arc masses come from a Cholesky condensation of
    /// the arc's stiffness, exact under scaling only where √s is (at s = 0.5
    /// a 50 µm ring's mode moved by 1.7·10⁻⁵). That is round-off rather than
    /// physics; the presets are checked at other factors in
    /// `prb_preset_frequencies_scale_as_the_root_of_the_moduli`.
    #[test]
    fn prb_frequencies_scale_as_the_root_of_the_moduli(
        d in design(),
        s in prop::sample::select(vec![0.25, 4.0, 1.0 / 16.0, 16.0]),
    ) {
        let Ok(base) = Linearised::new(&d) else { return Ok(()) };
        let scaled = Linearised::new(&with_moduli_scaled(&d, s)).unwrap();
        frequencies_scale(&prb_frequencies(&base), &prb_frequencies(&scaled), s, 1e-6)?;
        let (f, g) = (base.flapping_hz().unwrap(), scaled.flapping_hz().unwrap());
        prop_assert!((g - f * s.sqrt()).abs() <= 1e-6 * g, "flapping {} Hz -> {} Hz at s = {}", f, g, s);
    }

    /// Every valid design's PRB model (one `Linearised::new` accepts) is a
    /// free planar mechanism: exactly three rigid modes, first and at 0 Hz,
    /// then positive elastic frequencies in ascending order; exactly one
    /// flapping mode, the one `flapping` names, which takes the largest
    /// share of the wing's static rotation or of the static stroke (the
    /// stroke shares sum to 1).
    #[test]
    fn every_valid_design_has_three_rigid_modes_and_one_flapping_mode(d in design()) {
        let Ok(lin) = Linearised::new(&d) else { return Ok(()) };
        let modes = &lin.modal.modes;
        let count = |k: ModeKind| modes.iter().filter(|m| m.kind == k).count();
        prop_assert_eq!(count(ModeKind::Rigid), 3);
        prop_assert_eq!(count(ModeKind::Flapping), 1);
        prop_assert!(modes[..3].iter().all(|m| m.kind == ModeKind::Rigid && m.frequency_hz == 0.0));
        prop_assert!(modes[3..].iter().all(|m| m.frequency_hz > 0.0));
        prop_assert!(modes.windows(2).all(|w| w[0].frequency_hz <= w[1].frequency_hz));
        let flapping = lin.modal.flapping.unwrap();
        prop_assert_eq!(modes[flapping].kind, ModeKind::Flapping);
        let total: f64 = modes.iter().map(|m| m.actuator_participation).sum();
        prop_assert!((total - 1.0).abs() < 1e-9, "participation shares sum to {}", total);
        // The flapping mode carries the largest share of the wing's static
        // rotation, or of the static stroke where the wing does not turn.
        let best_turn = modes.iter().map(|m| m.wing_rotation_share).fold(0.0, f64::max);
        let best_stroke = modes.iter().map(|m| m.actuator_participation).fold(0.0, f64::max);
        prop_assert!(
            modes[flapping].wing_rotation_share == best_turn
                || modes[flapping].actuator_participation == best_stroke
        );
    }
}

proptest! {
    #![proptest_config(config(16))]

    /// The beam model has no stiffness that is not a Young's modulus times
    /// a section property (EA, EI of every beam), and its masses hold no
    /// modulus: scaling every modulus by a power of two, which scales K
    /// exactly in floating point, scales every eigenfrequency by √s
    /// (relative 10⁻⁶; measured: at most 4·10⁻¹⁶ on the generated designs),
    /// and the scaled model keeps three rigid modes and one flapping mode.
    /// Powers of two only: with other factors K's rounding changes, and on
    /// the generated designs' worst-conditioned frames (thin flexures
    /// beside a thick ring) the modes then move by up to
    /// 10⁻⁵ (seen over 300 cases), round-off rather than physics; the
    /// presets below are checked at other factors.
    #[test]
    fn fe_frequencies_scale_as_the_root_of_the_moduli(
        d in design(),
        s in prop::sample::select(vec![0.25, 0.5, 2.0, 4.0]),
    ) {
        let Ok(base) = fe_modal_analysis(&d, COARSE) else { return Ok(()) };
        let scaled = fe_modal_analysis(&with_moduli_scaled(&d, s), COARSE).unwrap();
        frequencies_scale(&fe_frequencies(&base), &fe_frequencies(&scaled), s, 1e-6)?;
        for fe in [&base, &scaled] {
            prop_assert_eq!(fe.modes.iter().filter(|m| m.kind == ModeKind::Rigid).count(), 3);
            prop_assert_eq!(fe.modes.iter().filter(|m| m.kind == ModeKind::Flapping).count(), 1);
        }
    }
}

fn prb_frequencies(lin: &Linearised) -> Vec<f64> {
    lin.modal.modes.iter().map(|m| m.frequency_hz).collect()
}

fn fe_frequencies(fe: &FeModalAnalysis) -> Vec<f64> {
    fe.modes.iter().map(|m| m.frequency_hz).collect()
}

/// On the presets, in both PRB models, the √s scaling holds for factors
/// that are not powers of two, where K's rounding changes: every
/// eigenfrequency within 10⁻⁶.
#[test]
fn prb_preset_frequencies_scale_as_the_root_of_the_moduli() {
    for name in ["ring", "design1", "design2", "design3", "design4"] {
        for model in [PrbModel::TwoHalves, PrbModel::Attached] {
            let mut d = preset(name).unwrap();
            d.options.prb_model = model;
            let base = Linearised::new(&d).unwrap();
            for s in [0.3, 3.3] {
                let scaled = Linearised::new(&with_moduli_scaled(&d, s)).unwrap();
                if let Err(e) =
                    frequencies_scale(&prb_frequencies(&base), &prb_frequencies(&scaled), s, 1e-6)
                {
                    panic!("{name}, {model:?}, s = {s}: {e}");
                }
            }
        }
    }
}

/// On the presets, at the beam model's default mesh, the √s scaling holds
/// for factors that are not powers of two, where K's rounding changes:
/// every eigenfrequency within 10⁻⁶ on the presets (measured: at most
/// 5.6·10⁻⁷, on Design 4's 9.4 Hz mode, held by 10 µm flexures alone), and
/// within 2·10⁻⁴ on the archived first versions of Designs 2 to 4, whose
/// 16 µm wing flexures under 1 mm put their softest modes further below the
/// mesh's stiffest (measured 7.7·10⁻⁵, on the first Design 2's 26.3 Hz
/// mode).
#[test]
fn fe_preset_frequencies_scale_as_the_root_of_the_moduli() {
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        let tolerance = if ARCHIVED_NAMES.contains(&name) {
            2e-4
        } else {
            1e-6
        };
        let d = preset(name).unwrap();
        let base = fe_modal_analysis(&d, MeshDensity::refined(1)).unwrap();
        for s in [0.3, 3.3] {
            let scaled =
                fe_modal_analysis(&with_moduli_scaled(&d, s), MeshDensity::refined(1)).unwrap();
            if let Err(e) = frequencies_scale(
                &fe_frequencies(&base),
                &fe_frequencies(&scaled),
                s,
                tolerance,
            ) {
                panic!("{name}, s = {s}: {e}");
            }
        }
    }
}

/// A plausible variant of the first Design 2 (drawn by the generator) on
/// which the sparse eigensolver's Krylov subspace (`fe::lowest_modes`) once
/// ran out before its modes converged, and Rayleigh–Ritz on it returned the
/// two lowest elastic modes 4.4 and 1.7 % off a dense solve of the same K
/// and M. The solver now falls back to that dense solve when its subspace is
/// exhausted. Checked here against the dense solve ([`common::dense_frequencies`])
/// to 10⁻³, well above the problem's round-off, as designed and with every
/// modulus × 1.7 (÷√1.7). Its strut ends lie past its 3.2 mm wing flexures,
/// on the rigid wing, as validation asks.
#[test]
fn fe_frequencies_scale_on_an_ill_conditioned_design() {
    let d = preset("design2-v1")
        .unwrap()
        .with_overrides(&[
            ("ring.radius", "0.012615127978977089"),
            ("ring.thickness", "0.0004514768974412742"),
            ("ring.width", "0.009322161161702376"),
            ("wing_hinge.length", "0.003222308045689587"),
            ("wing_hinge.thickness", "3.0365531221390083e-05"),
            ("strut_hinge.thickness", "3.0365531221390083e-05"),
            ("wing.span", "0.028085137966163916"),
            ("wing.spar.diameter", "0.001457744329461997"),
            ("wings.0.ring_angle", "1.0972780479067803"),
            ("wings.1.ring_angle", "2.0443146056830126"),
            ("struts.0.from.angle", "-0.7290635829762743"),
            ("struts.0.to.position", "0.004798783"),
            ("struts.1.from.angle", "-1.9128021973267224"),
            ("struts.1.to.position", "0.004798783"),
            ("actuator.mass", "0.012767634692334832"),
            ("actuator.force_amplitude", "0.17464362523538252"),
            ("aerodynamics.damping_coefficient", "0.004950198976304952"),
        ])
        .unwrap();
    let s: f64 = 1.7;
    let base = fe_modal_analysis(&d, MeshDensity::refined(1)).unwrap();
    let scaled = fe_modal_analysis(&with_moduli_scaled(&d, s), MeshDensity::refined(1)).unwrap();
    let dense = common::dense_frequencies(&base.model);
    let (f, g) = (fe_frequencies(&base), fe_frequencies(&scaled));
    for mode in [3, 4] {
        for (found, what) in [
            (f[mode], "as designed"),
            (g[mode] / s.sqrt(), "moduli × 1.7, ÷√1.7"),
        ] {
            assert!(
                (found - dense[mode]).abs() < 1e-3 * dense[mode],
                "mode {mode} ({what}): {found} Hz, dense solve {} Hz",
                dense[mode]
            );
        }
    }
}

/// `Design::default()` is the empty placeholder the app falls back to only
/// if its compiled-in presets failed: validation refuses it, so it can
/// never pass for a design.
#[test]
fn the_default_design_is_refused() {
    let e = Design::default().validate().unwrap_err();
    assert!(e.to_string().contains("schema_version"), "{e}");
}
