//! The presets of Designs 2, 3 and 4 land on the paper's Table 1 FE
//! flapping eigenfrequencies (22.58, 21.88, 26.26 Hz) within 2 %, and the
//! flapping mode is the one the actuator drives hardest, not necessarily the
//! lowest.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ringwing::analysis::Linearised;
use ringwing::design::{PRESET_NAMES, preset};
use ringwing::prb::ModeKind;

#[test]
fn presets_match_the_paper_table_1_fe_column() {
    for (name, paper_hz) in [("design2", 22.58), ("design3", 21.88), ("design4", 26.26)] {
        let lin = Linearised::new(&preset(name).unwrap()).unwrap();
        let f = lin.flapping_hz().unwrap();
        assert!(
            (f - paper_hz).abs() < 0.02 * paper_hz,
            "{name}: {f} Hz vs {paper_hz} Hz"
        );
    }
}

#[test]
fn every_preset_has_three_rigid_modes_and_one_flapping_mode() {
    for name in PRESET_NAMES {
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
/// reduced system, on every preset, across and beyond the sweep.
#[test]
fn modal_frequency_response_equals_the_direct_solve() {
    use ringwing::prb::{frequency_response, response_at};
    for name in PRESET_NAMES {
        let lin = Linearised::new(&preset(name).unwrap()).unwrap();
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
                    (a - b).abs() <= 1e-7 * b.abs().max(1e-30),
                    "{name} at {} Hz: {a} vs {b}",
                    p.frequency_hz
                );
            }
            if d.stroke_amplitude > 0.0 {
                let dphi = (p.stroke_phase - d.stroke_phase).sin().abs();
                assert!(dphi < 1e-7, "{name}: phase");
            }
        }
    }
}
