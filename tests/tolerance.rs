//! The tolerance study: reproducible for a seed whatever the thread count,
//! its statistics against the closed form of a uniform scatter of the bare
//! ring's thickness (f ∝ t), a zero spread giving the nominal design, and
//! the mean converging with the number of samples.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ringwing::analysis::{
    Distribution, Sample, Tolerance, default_tolerances, parse_tolerances, prb_flapping_hz,
    tolerance_study,
};
use ringwing::design::preset;

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

/// One, two and four threads draw and solve the same samples for a seed;
/// another seed draws others.
#[test]
fn a_seed_gives_the_same_study_on_any_number_of_threads() {
    let design = preset("design3").unwrap();
    let run = |threads: usize, seed: u64| {
        in_pool(threads, || {
            tolerance_study(&design, &default_tolerances(), 64, seed, &|| {}).unwrap()
        })
    };
    let one = run(1, 7);
    assert_eq!(one.samples, run(2, 7).samples);
    assert_eq!(one.samples, run(4, 7).samples);
    assert_ne!(one.samples, run(2, 8).samples);
    assert!(
        one.tolerances.len() >= 9,
        "the defaults expand over the wings and struts: {:?}",
        one.tolerances.iter().map(|t| &t.0).collect::<Vec<_>>()
    );
}

/// The bare ring's frequency goes as its thickness t (Hoppe), so a uniform
/// scatter of t by ±s makes f uniform on f₀ (1 ± s): mean f₀, standard
/// deviation f₀ s / √3, 5th and 95th percentiles f₀ (1 ∓ 0.9 s).
#[test]
fn a_uniform_thickness_scatter_of_the_ring_has_the_closed_form_statistics() {
    let ring = preset("ring").unwrap();
    let f0 = prb_flapping_hz(&ring).unwrap();
    let s = 0.05;
    let spec = [Tolerance {
        key: "ring.thickness".to_owned(),
        distribution: Distribution::Uniform,
        spread: s,
        relative: true,
    }];
    let study = tolerance_study(&ring, &spec, 4000, 3, &|| {}).unwrap();
    assert_eq!(study.refused(), 0);
    let stats = study.statistics().unwrap();
    assert_eq!(stats.solved, 4000);
    let sigma = f0 * s / 3f64.sqrt();
    assert!(
        (stats.mean - f0).abs() < 4.0 * sigma / 4000f64.sqrt(),
        "mean {} against {f0}",
        stats.mean
    );
    assert!(
        (stats.standard_deviation / sigma - 1.0).abs() < 0.05,
        "σ {} against {sigma}",
        stats.standard_deviation
    );
    let [p5, p50, p95] = stats.percentiles;
    for (found, wanted) in [
        (p5, f0 * (1.0 - 0.9 * s)),
        (p50, f0),
        (p95, f0 * (1.0 + 0.9 * s)),
    ] {
        assert!(
            (found - wanted).abs() < 0.03 * f0 * s,
            "{found} against {wanted}"
        );
    }
    let counted: usize = stats.histogram.iter().map(|b| b.2).sum();
    assert_eq!(counted, 4000);
    assert!(
        (study.share_below(f0) - 0.5).abs() < 0.03,
        "{}",
        study.share_below(f0)
    );
}

/// With every spread zero each sample is the nominal design (its flapping
/// frequency by inverse iteration, the modal analysis's to round-off); as the
/// samples grow from 200 to 2000 the mean of Design 3's scatter settles
/// within the standard error of the smaller study.
#[test]
fn zero_spreads_give_the_nominal_design_and_the_mean_converges() {
    let design = preset("design3").unwrap();
    let nominal = prb_flapping_hz(&design).unwrap();
    let zero: Vec<Tolerance> = default_tolerances()
        .into_iter()
        .map(|t| Tolerance { spread: 0.0, ..t })
        .collect();
    let still = tolerance_study(&design, &zero, 8, 1, &|| {}).unwrap();
    for s in &still.samples {
        match s {
            // Inverse iteration, the modal analysis's to its round-off.
            Sample::Solved { flapping_hz, .. } => {
                assert!((flapping_hz - nominal).abs() <= 1e-8 * nominal)
            }
            Sample::Refused => panic!("the nominal design refused"),
        }
    }
    let small = tolerance_study(&design, &default_tolerances(), 200, 11, &|| {}).unwrap();
    let large = tolerance_study(&design, &default_tolerances(), 2000, 12, &|| {}).unwrap();
    let (a, b) = (small.statistics().unwrap(), large.statistics().unwrap());
    let error = a.standard_deviation / (a.solved as f64).sqrt();
    assert!(
        (a.mean - b.mean).abs() < 4.0 * error,
        "means {} and {} (standard error {error})",
        a.mean,
        b.mean
    );
    assert!(b.standard_deviation > 0.0);
}

/// A spec names its key, distribution and spread; a wrong distribution or
/// a negative spread is refused naming what is wrong; a key the design
/// lacks is refused naming it.
#[test]
fn a_spec_file_is_read_and_checked() {
    let spec = parse_tolerances(
        r#"[{"key": "wing_hinge.thickness", "distribution": "uniform", "spread": 0.2, "relative": true}]"#,
        "spec.json",
    )
    .unwrap();
    assert_eq!(spec[0].distribution, Distribution::Uniform);
    let err = parse_tolerances(
        r#"[{"key": "wing_hinge.thickness", "distribution": "gaussian", "spread": 0.2, "relative": true}]"#,
        "spec.json",
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("spec.json") && err.contains("gaussian"),
        "{err}"
    );
    let err = parse_tolerances(
        r#"[{"key": "ring.thickness", "distribution": "normal", "spread": -1, "relative": true}]"#,
        "spec.json",
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("ring.thickness"), "{err}");
    let bad = [Tolerance {
        key: "ring.colour".to_owned(),
        distribution: Distribution::Normal,
        spread: 0.1,
        relative: true,
    }];
    let err = tolerance_study(&preset("design3").unwrap(), &bad, 4, 1, &|| {})
        .unwrap_err()
        .to_string();
    assert!(err.contains("ring.colour"), "{err}");
}
