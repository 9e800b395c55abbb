//! The start-up of a mirror-symmetric design on one body of each set of
//! mirror images (docs/model.md §5): how many coordinates the symmetry
//! leaves, counted by hand from the bodies' places, and the reduced
//! start-up against the whole mechanism's, step by step.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use nalgebra::DVector;
use ringwing::analysis::Linearised;
use ringwing::design::{Design, DragModel, Waveform, preset};
use ringwing::prb::{Transient, TransientSample, TransientSettings, rest_configuration};

/// The start-up of `design` over `duration` s at 48 steps per period, with
/// or without its mirror symmetry: its samples, how many coordinates its
/// Newton iteration solved for, and its last configuration (m, rad).
fn start_up(
    design: &Design,
    duration: f64,
    mirror: bool,
) -> (Vec<TransientSample>, Option<usize>, DVector<f64>) {
    let lin = Linearised::new(design).unwrap();
    let settings = TransientSettings {
        mirror_symmetry: mirror,
        ..TransientSettings::new(lin.drive_hz().unwrap(), 48)
    };
    let mut run = Transient::from_rest(&lin.mechanism, settings).unwrap();
    let coordinates = run.mirror_coordinates().unwrap();
    let samples = run.run(duration).unwrap();
    (samples, coordinates, run.configuration().clone())
}

/// The whole mechanism's configuration `reduced` ends in (every body, the
/// mirror images included) equals `whole`'s to 10⁻⁹ of the largest
/// displacement from `rest`.
fn assert_same_configuration(
    name: &str,
    rest: &DVector<f64>,
    whole: &DVector<f64>,
    reduced: &DVector<f64>,
) {
    let largest = (whole - rest).amax();
    assert!(
        (whole - reduced).amax() <= 1e-9 * largest,
        "{name}: configurations {:e} apart of {largest:e}",
        (whole - reduced).amax()
    );
}

/// One quantity of a sample.
type Quantity = fn(&TransientSample) -> f64;

/// Every sample of `reduced` equals `whole`'s to 10⁻⁹ of the largest value
/// of its kind.
fn assert_same_motion(name: &str, whole: &[TransientSample], reduced: &[TransientSample]) {
    assert_eq!(whole.len(), reduced.len(), "{name}: sample count");
    let quantities: [(&str, Quantity); 3] = [
        ("wing-root rotation", |s| s.wing_root_rotation),
        ("stroke", |s| s.stroke),
        ("energy", |s| s.energy),
    ];
    for (what, value) in quantities {
        let largest = whole.iter().map(|s| value(s).abs()).fold(0.0, f64::max);
        assert!(largest > 0.0, "{name}: no {what}");
        for (w, r) in whole.iter().zip(reduced) {
            assert!(
                (value(w) - value(r)).abs() <= 1e-9 * largest,
                "{name}: {what} at t = {} s: {} whole, {} reduced",
                w.time,
                value(w),
                value(r)
            );
        }
    }
}

/// Design 2 is its own image in the vertical axis only (its wings left and
/// right, its hinges above the horizontal): the actuator's two ring nodes
/// move along the axis (1 coordinate each), the other three node pairs,
/// the wing pair and the strut pair 3 each: 17 of 36. Design 3 is its own
/// image in both axes: the actuator's nodes 1, the two quartets of ring
/// nodes at the hinges and strut ends 3 each, the nodes at 0° and 180°
/// (across the vertical axis only) 1, the four wings 3 and the four struts
/// 3: 14 of 60. Design 4: the actuator's nodes 1, the quartet at the
/// hinges 3, the nodes at 0° and 180° 1, the wings 3 and its two struts on
/// the horizontal axis 1: 9 of 42.
#[test]
fn the_presets_symmetry_leaves_the_coordinates_counted_by_hand() {
    for (name, reduced, whole) in [("design2", 17, 36), ("design3", 14, 60), ("design4", 9, 42)] {
        let d = preset(name).unwrap();
        let lin = Linearised::new(&d).unwrap();
        let settings = TransientSettings::new(lin.drive_hz().unwrap(), 48);
        let mut run = Transient::from_rest(&lin.mechanism, settings).unwrap();
        assert_eq!(run.configuration().len(), whole, "{name}");
        assert_eq!(run.mirror_coordinates().unwrap(), Some(reduced), "{name}");
    }
}

/// The second method: the same start-up over every body. The two solve
/// the same equations to Newton's tolerance, so they agree far below any
/// physical tolerance (10⁻⁹ of each quantity's largest value, where they
/// were seen to agree to 10⁻¹³).
#[test]
fn the_reduced_start_up_is_the_whole_mechanisms() {
    for name in ["design2", "design3", "design4"] {
        let d = preset(name).unwrap();
        let (whole, none, q_whole) = start_up(&d, 0.3, false);
        let (reduced, some, q_reduced) = start_up(&d, 0.3, true);
        assert_eq!(none, None);
        assert!(some.is_some(), "{name}");
        assert_same_motion(name, &whole, &reduced);
        let rest = rest_configuration(&Linearised::new(&d).unwrap().mechanism);
        assert_same_configuration(name, &rest, &q_whole, &q_reduced);
    }
}

/// Every kind of element the reduction weighs: the test rig's springs to
/// the ground (bushings), the quasi-steady drag (quadratic dampers) and a
/// biased solenoid, whose pull at t = 0 starts the run with an
/// acceleration.
#[test]
fn the_rig_the_quasi_steady_drag_and_a_biased_solenoid_reduce_alike() {
    let mut d = preset("design3").unwrap();
    d.suspension.stiffness = 20.0;
    d.suspension.mass = 2e-4;
    d.aerodynamics.model = DragModel::QuasiSteady;
    d.actuator.waveform = Waveform::Pulling;
    d.actuator.current_bias = 0.5;
    let (whole, _, _) = start_up(&d, 0.2, false);
    let (reduced, coordinates, _) = start_up(&d, 0.2, true);
    assert!(coordinates.is_some());
    assert!(whole[0].force < 0.0, "the solenoid pulls (F < 0) at t = 0");
    assert_same_motion("design3 on the rig", &whole, &reduced);
}

/// A design that is not its own mirror image is integrated whole: one
/// wing's hinge moved breaks both mirrors; both upper wings' hinges moved
/// alike keep the vertical axis only (half the bodies).
#[test]
fn a_design_off_its_symmetry_keeps_only_the_mirrors_it_has() {
    let d = preset("design3").unwrap();
    let mut one = d.clone();
    one.wings[0].ring_angle += 0.05;
    let (_, coordinates, _) = start_up(&one, 0.01, true);
    assert_eq!(coordinates, None);
    let mut upper = d.clone();
    upper.wings[0].ring_angle += 0.05;
    upper.wings[1].ring_angle -= 0.05;
    let (whole, _, _) = start_up(&upper, 0.2, false);
    let (reduced, coordinates, _) = start_up(&upper, 0.2, true);
    // The vertical axis alone: the actuator's two ring nodes on it 1 each;
    // the five pairs of ring nodes (the upper hinges, the lower, both
    // pairs of strut ends, the nodes at 0° and 180°), the two wing pairs
    // and the two strut pairs 3 each: 2 + 15 + 6 + 6 = 29 of 60.
    assert_eq!(coordinates, Some(29));
    assert_same_motion("design3, upper hinges moved", &whole, &reduced);
}

/// What the reduction rests on: the whole mechanism's start-up from rest
/// keeps its symmetry by itself. Bodies paired here by their rest centres
/// alone (mirrored within 10⁻¹² m, equal masses); over Design 3's 0.5 s
/// start-up, and over 1 s driven by an unbiased solenoid at half its
/// frequency (whose pull's second harmonic drives the flapping), every
/// pair's displacements stay mirror images to 10⁻¹⁰ of the largest
/// displacement of their kind (a motion breaking the symmetry would start
/// from round-off and grow).
#[test]
fn the_whole_mechanisms_start_up_keeps_its_symmetry() {
    let sine = preset("design3").unwrap();
    let mut pulling = sine.clone();
    pulling.actuator.waveform = Waveform::Pulling;
    pulling.actuator.current_bias = 0.0;
    for (d, drive_share, duration) in [(sine, 1.0, 0.5), (pulling, 0.5, 1.0)] {
        let lin = Linearised::new(&d).unwrap();
        let bodies = &lin.mechanism.bodies;
        let mirrors = [[-1.0, 1.0, -1.0], [1.0, -1.0, -1.0]];
        let pairs: Vec<(usize, usize, [f64; 3])> = mirrors
            .iter()
            .flat_map(|signs| {
                bodies.iter().enumerate().map(move |(b, body)| {
                    let image = bodies
                        .iter()
                        .position(|other| {
                            (other.centre[0] - signs[0] * body.centre[0]).abs() < 1e-12
                                && (other.centre[1] - signs[1] * body.centre[1]).abs() < 1e-12
                                && other.mass == body.mass
                        })
                        .expect("every body has a mirror image");
                    (b, image, *signs)
                })
            })
            .collect();
        let settings = TransientSettings {
            mirror_symmetry: false,
            ..TransientSettings::new(drive_share * lin.flapping_hz().unwrap(), 48)
        };
        let mut run = Transient::from_rest(&lin.mechanism, settings).unwrap();
        let rest = run.configuration().clone();
        let (mut largest, mut defect) = ([0.0_f64; 3], [0.0_f64; 3]);
        while run.time() < duration {
            run.step().unwrap();
            let u = run.configuration() - &rest;
            for &(b, image, signs) in &pairs {
                for c in 0..3 {
                    largest[c] = largest[c].max(u[3 * b + c].abs());
                    defect[c] = defect[c].max((u[3 * image + c] - signs[c] * u[3 * b + c]).abs());
                }
            }
        }
        for c in 0..3 {
            assert!(largest[c] > 0.0);
            assert!(
                defect[c] < 1e-10 * largest[c],
                "{:?}, coordinate {c}: {:e} of {:e}",
                d.actuator.waveform,
                defect[c],
                largest[c]
            );
        }
    }
}

/// Across the design space the presets span, drawn from a fixed seed:
/// Designs 2 to 4 with every hinge at one elevation from 45° to 85°, every
/// strut lever 1 to 10 mm, ring thickness and radius ±40 % and both
/// flexures' thickness ±50 %. Every valid draw is found symmetric, and its
/// reduced start-up is the whole one's.
#[test]
fn symmetric_designs_across_the_design_space_reduce_exactly() {
    let mut checked = 0;
    for (i, (name, d)) in common::design_space_draws(0x4d49_5252, 12)
        .into_iter()
        .enumerate()
    {
        if d.validate().is_err() {
            continue;
        }
        let (whole, _, q_whole) = start_up(&d, 0.15, false);
        let (reduced, coordinates, q_reduced) = start_up(&d, 0.15, true);
        let label = format!("draw {i} ({name})");
        assert!(coordinates.is_some(), "{label}: not found symmetric");
        assert_same_motion(&label, &whole, &reduced);
        let rest = rest_configuration(&Linearised::new(&d).unwrap().mechanism);
        assert_same_configuration(&label, &rest, &q_whole, &q_reduced);
        checked += 1;
    }
    assert!(checked >= 9, "only {checked} of 12 draws are valid designs");
}
