//! The paper's observations on its designs, in every model: Design 4's
//! wings turn about half as far as Design 3's for the same ring
//! deformation, and Design 4 has eigenmodes close to its flapping mode.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ringwing::analysis::{
    Linearised, ModeSummary, fe_frequency_response, fe_modal_analysis, response_at,
};
use ringwing::design::{Design, PrbModel, preset};
use ringwing::fe::MeshDensity;
use ringwing::modes::ModeKind;

/// Well below every elastic mode: the response is the static one.
const QUASI_STATIC_HZ: f64 = 0.5;

fn in_model(name: &str, model: PrbModel) -> Design {
    let mut d = preset(name).unwrap();
    d.options.prb_model = model;
    d
}

/// Wing 0's root rotation per actuator stroke under the actuator's force
/// pair, quasi-static, rad/m, in a PRB model.
fn prb_turn_per_stroke(design: &Design) -> f64 {
    let lin = Linearised::new(design).unwrap();
    let p = response_at(&lin.linear, lin.force_amplitude(), QUASI_STATIC_HZ).unwrap();
    p.wing_root_rotation_amplitude / p.stroke_amplitude
}

/// The same in the beam model.
fn fe_turn_per_stroke(design: &Design) -> f64 {
    let fe = fe_modal_analysis(design, MeshDensity::default()).unwrap();
    let r = fe_frequency_response(&fe, QUASI_STATIC_HZ, 1.01 * QUASI_STATIC_HZ, 2).unwrap();
    let p = &r.points[0];
    p.wing_root_rotation_amplitude / p.stroke_amplitude
}

/// "Design 4's wings turn about half as far as Design 3's for the same
/// ring deformation": its struts join an upper and a lower wing, so the
/// ring's stroke shares itself between two wing rotations. With the same
/// general dimensions (each pair differs only in its struts), the ratio of
/// wing rotation per stroke of the presets is 0.52 in the attached-ring
/// and the beam model (which agree within 1 %) and 0.50 in the paper's
/// two-halves model, which moves every hinge and strut end as its rigid
/// half. The archived first versions, whose struts end just past their
/// wing flexures (levers 1.21 and 0.91 mm on flexures of 1.2 and 0.9 mm),
/// give 0.66 in the paper's model but 0.82 in the two that see where
/// things attach: the observation holds for the presets only.
#[test]
fn design4s_wings_turn_about_half_as_far_as_design3s() {
    for (suffix, range, paper_range) in [("", 0.4..0.6, 0.4..0.6), ("-v1", 0.75..0.9, 0.6..0.75)] {
        let (d3, d4) = (format!("design3{suffix}"), format!("design4{suffix}"));
        let attached = prb_turn_per_stroke(&in_model(&d4, PrbModel::Attached))
            / prb_turn_per_stroke(&in_model(&d3, PrbModel::Attached));
        let fe =
            fe_turn_per_stroke(&preset(&d4).unwrap()) / fe_turn_per_stroke(&preset(&d3).unwrap());
        let paper = prb_turn_per_stroke(&in_model(&d4, PrbModel::TwoHalves))
            / prb_turn_per_stroke(&in_model(&d3, PrbModel::TwoHalves));
        for (model, ratio) in [("attached", attached), ("fe", fe)] {
            assert!(
                range.contains(&ratio),
                "{d4} over {d3}, {model}: {ratio:.3}"
            );
        }
        assert!((attached / fe - 1.0).abs() < 0.01, "{attached} vs {fe}");
        assert!(
            paper_range.contains(&paper),
            "{d4} over {d3}, the paper's model: {paper:.3}"
        );
    }
}

/// The elastic modes other than the flapping one within 10 % of it.
fn near_flapping(modes: &[ModeSummary]) -> usize {
    let Some(flapping) = modes.iter().find(|m| m.kind == ModeKind::Flapping) else {
        panic!("no flapping mode");
    };
    modes
        .iter()
        .filter(|m| m.kind == ModeKind::Other)
        .filter(|m| (m.frequency_hz / flapping.frequency_hz - 1.0).abs() < 0.1)
        .count()
}

/// "Design 4 has eigenmodes close to its flapping mode": the archived
/// first version has two other elastic modes within 10 % of it (−9 % and
/// +4.5 %) in the default PRB model and in the beam model, where Design 3's
/// has none. The presets have none: their flapping modes are the ring's,
/// and Design 4's wing pairs swinging with their struts, held by the
/// flexures alone, lie at 9.3 and 9.6 Hz, far below its 26.26 Hz.
#[test]
fn design4_has_eigenmodes_close_to_its_flapping_mode() {
    for (name, expected) in [
        ("design4-v1", 2),
        ("design3-v1", 0),
        ("design4", 0),
        ("design3", 0),
    ] {
        let design = preset(name).unwrap();
        let lin = Linearised::new(&design).unwrap();
        let prb: Vec<ModeSummary> = lin.modal.modes.iter().map(ModeSummary::from).collect();
        let fe = fe_modal_analysis(&design, MeshDensity::default()).unwrap();
        let fe: Vec<ModeSummary> = fe.modes.iter().map(ModeSummary::from).collect();
        assert_eq!(near_flapping(&prb), expected, "{name}, PRB");
        assert_eq!(near_flapping(&fe), expected, "{name}, FE");
    }
}
