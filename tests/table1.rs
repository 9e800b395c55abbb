//! The presets of Designs 2, 3 and 4 (and their first versions) against
//! the paper's Table 1, the
//! flapping mode (the one the actuator drives hardest, not necessarily the
//! lowest), and the modal frequency response against the direct solve.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ringwing::analysis::Linearised;
use ringwing::design::{ARCHIVED_NAMES, PRESET_NAMES, PrbModel, preset};
use ringwing::modes::ModeKind;

/// The paper's Table 1 FE column, Hz.
const TABLE_1: [(&str, f64); 3] = [("design2", 22.58), ("design3", 21.88), ("design4", 26.26)];

/// The presets were calibrated on the beam model: only each ring's
/// thickness was tuned (`ringwing tune … --vary ring.thickness --model fe`)
/// until the beam model's flapping frequency landed on Table 1's FE column
/// (within 0.5 %; a regression pin of that calibration, measured within
/// 10⁻⁷); the default PRB model, which is independent of the beam model,
/// then agrees with it within 1 % (measured ≤ 0.04 %).
#[test]
fn presets_are_calibrated_on_the_beam_model_and_the_prb_model_follows() {
    use ringwing::analysis::fe_flapping_hz;
    use ringwing::fe::MeshDensity;

    for (name, paper_hz) in TABLE_1 {
        let design = preset(name).unwrap();
        let fe = fe_flapping_hz(&design, MeshDensity::default()).unwrap();
        assert!(
            (fe / paper_hz - 1.0).abs() < 0.005,
            "{name}: FE {fe} Hz vs Table 1 {paper_hz} Hz"
        );
        let prb = Linearised::new(&design).unwrap().flapping_hz().unwrap();
        assert!(
            (prb / fe - 1.0).abs() < 0.01,
            "{name}: PRB {prb} Hz vs FE {fe} Hz"
        );
    }
}

/// A regression check of a calibration, not a check of the physics: the
/// first versions' strut levers were bisected until the flapping frequency
/// of the paper's two-halves PRB model landed on the paper's Table 1 FE
/// column (22.58, 21.88, 26.26 Hz), so this pins that model's output on
/// the archived `design2-v1` to `design4-v1` at 10⁻⁴, keeping the paper's
/// results reproducible. Their wing flexures were since shortened to lie
/// inside the levers at the same stiffness E w t³/(12 l), which is all the
/// paper's model sees of them, so the calibration stands. What guards the physics is the PRB model against the beam
/// model and the closed forms of the other test files.
#[test]
fn the_first_presets_stay_on_their_table_1_calibration() {
    for (name, paper_hz) in TABLE_1 {
        let name = format!("{name}-v1");
        let name = name.as_str();
        let mut design = preset(name).unwrap();
        design.options.prb_model = PrbModel::TwoHalves;
        let lin = Linearised::new(&design).unwrap();
        let f = lin.flapping_hz().unwrap();
        assert!(
            (f - paper_hz).abs() < 1e-4 * paper_hz,
            "{name}: {f} Hz vs {paper_hz} Hz"
        );
    }
}

#[test]
fn every_preset_has_three_rigid_modes_and_one_flapping_mode() {
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        let lin = Linearised::new(&preset(name).unwrap()).unwrap();
        let kinds: Vec<_> = lin.modal.modes.iter().map(|m| m.kind).collect();
        assert_eq!(
            kinds.iter().filter(|k| **k == ModeKind::Rigid).count(),
            3,
            "{name}"
        );
        assert_eq!(
            kinds.iter().filter(|k| **k == ModeKind::Flapping).count(),
            1,
            "{name}"
        );
        let f: Vec<f64> = lin.modal.modes.iter().map(|m| m.frequency_hz).collect();
        assert!(f.windows(2).all(|w| w[0] <= w[1]), "{name}: ascending");
    }
}

/// Design 4's struts join wing to wing, so each side is a four-bar linkage
/// held only by its flexures: two softer modes lie below the flapping mode
/// (the paper notes Design 4's neighbouring eigenmodes).
#[test]
fn design4_flapping_mode_is_not_the_lowest() {
    let lin = Linearised::new(&preset("design4").unwrap()).unwrap();
    let first_elastic = lin
        .modal
        .modes
        .iter()
        .position(|m| m.kind != ModeKind::Rigid)
        .unwrap();
    assert_ne!(lin.modal.flapping, Some(first_elastic));
}

/// The frequency response in the modal basis (with the damping's low rank,
/// Sherman–Morrison–Woodbury) equals the direct complex solve of the full
/// reduced system, on every preset in both PRB models, across and beyond
/// the sweep. The attached-ring model's frequencies span five decades (its
/// flexure connectors' and ring nodes' stiff directions reach 200 kHz),
/// which costs both solves digits: there they agree to 10⁻⁵ (measured
/// 2.9·10⁻⁶ at most).
#[test]
fn modal_frequency_response_equals_the_direct_solve() {
    use ringwing::analysis::{frequency_response, response_at};
    for (name, model, lin) in every_preset_in_both_models() {
        let tolerance = match model {
            PrbModel::TwoHalves => 1e-7,
            PrbModel::Attached => 1e-5,
        };
        let f = lin.flapping_hz().unwrap();
        let force = lin.force_amplitude();
        let fr = frequency_response(&lin.linear, &lin.modal, force, 0.3 * f, 2.0 * f, 57).unwrap();
        for p in &fr.points {
            let d = response_at(&lin.linear, force, p.frequency_hz).unwrap();
            for (a, b) in [
                (
                    p.wing_root_rotation_amplitude,
                    d.wing_root_rotation_amplitude,
                ),
                (p.stroke_amplitude, d.stroke_amplitude),
                (p.wing_tip_amplitude, d.wing_tip_amplitude),
            ] {
                assert!(
                    (a - b).abs() <= tolerance * b.abs().max(1e-30),
                    "{name} ({model:?}) at {} Hz: {a} vs {b}",
                    p.frequency_hz
                );
            }
            if d.stroke_amplitude > 0.0 {
                let dphi = (p.stroke_phase - d.stroke_phase).sin().abs();
                assert!(dphi < tolerance, "{name} ({model:?}): phase");
            }
        }
    }
}

/// The forced response the explorer animates (every coordinate's complex
/// amplitude, from the modes by the Woodbury identity) equals the direct
/// complex solve, on every preset in both PRB models: at the drive
/// frequency, exactly at the flapping resonance (where a mode's D entry
/// vanishes and is shifted into the low-rank term) and off it (the bare
/// ring, undamped, has no solution at resonance in either); to 10⁻⁶ of
/// the largest amplitude in the attached-ring model and 10⁻⁷ in the
/// paper's (measured 2.1·10⁻⁸ at most).
#[test]
fn modal_forced_response_equals_the_direct_solve() {
    use ringwing::prb::{harmonic_solution, modal_harmonic_solution};
    for (name, model, lin) in every_preset_in_both_models() {
        let tolerance = match model {
            PrbModel::TwoHalves => 1e-7,
            PrbModel::Attached => 1e-6,
        };
        let force = lin.force_amplitude();
        let flapping = lin.flapping_hz().unwrap();
        for f in [
            lin.drive_hz().unwrap(),
            flapping,
            0.7 * flapping,
            3.0 * flapping,
        ] {
            let modal = modal_harmonic_solution(&lin.linear, &lin.modal, force, f);
            let undamped = lin.linear.damping.amax() == 0.0;
            let (Ok(modal), Ok(direct)) = (modal, harmonic_solution(&lin.linear, force, f)) else {
                // The bare ring has no damping: at its resonance there is no
                // steady response (the direct LU may still return round-off).
                assert!(undamped && f == flapping, "{name} ({model:?}) at {f} Hz");
                continue;
            };
            let error = (&modal - &direct).camax();
            assert!(
                error <= tolerance * direct.camax(),
                "{name} ({model:?}) at {f} Hz: {error:e} of {:e}",
                direct.camax()
            );
        }
    }
}

/// Next to a mode the modal solve's terms of order 1/(ω_i² − ω²) cancel to
/// what the damping leaves. Within 10⁻⁸ of a mode it hands over to the
/// direct solve; outside it agrees with the direct solve as across the
/// sweep, here from 2·10⁻⁸ to 10⁻³ either side of every preset's flapping
/// mode in both PRB models.
#[test]
fn modal_response_holds_next_to_resonance() {
    use ringwing::prb::{ModalResponse, harmonic_outputs};
    for (name, model, lin) in every_preset_in_both_models() {
        if lin.linear.damping.amax() == 0.0 {
            continue;
        }
        let tolerance = match model {
            PrbModel::TwoHalves => 1e-7,
            PrbModel::Attached => 1e-5,
        };
        let f = lin.flapping_hz().unwrap();
        let force = lin.force_amplitude();
        let solver = ModalResponse::new(&lin.linear, &lin.modal, 2.0 * f).unwrap();
        for x in [2e-8, 1e-6, 1e-4, 1e-3]
            .into_iter()
            .flat_map(|e| [1.0 - e, 1.0 + e])
        {
            let modal = solver.at(force, x * f).unwrap();
            let direct = harmonic_outputs(&lin.linear, force, x * f).unwrap();
            let (a, b) = (modal.stroke, direct.stroke);
            assert!(
                (a - b).norm() <= tolerance * b.norm(),
                "{name} ({model:?}) at {x} f: stroke {a} vs {b}"
            );
            if let (Some(a), Some(b)) = (modal.root, direct.root) {
                assert!(
                    (a - b).norm() <= tolerance * b.norm(),
                    "{name} ({model:?}) at {x} f: root {a} vs {b}"
                );
            }
        }
    }
}

/// Every preset and archived design linearised in both PRB models.
fn every_preset_in_both_models() -> impl Iterator<Item = (&'static str, PrbModel, Linearised)> {
    PRESET_NAMES
        .iter()
        .chain(&ARCHIVED_NAMES)
        .flat_map(|&n| [(n, PrbModel::TwoHalves), (n, PrbModel::Attached)])
        .map(|(name, model)| {
            let mut design = preset(name).unwrap();
            design.options.prb_model = model;
            (name, model, Linearised::new(&design).unwrap())
        })
}
