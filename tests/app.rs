//! The design explorer under egui_kittest, rendered headless with wgpu
//! (lavapipe): it starts on every preset, a dragged hinge handle changes the
//! design and the shown flapping frequency, undo restores both, and a drag
//! that would break the mechanism is refused with its reason shown.
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use ringwing::analysis::{Linearised, StartUp};
use ringwing::app::{Handle, Purpose, RingwingApp, Saved};
use ringwing::design::{DragModel, PRESET_NAMES, preset};

fn harness(name: &str) -> Harness<'static, RingwingApp> {
    harness_sized(name, [1280.0, 800.0])
}

fn harness_sized(name: &str, size: [f32; 2]) -> Harness<'static, RingwingApp> {
    let design = preset(name).unwrap();
    let mut harness = Harness::builder()
        .with_size(size)
        .wgpu()
        .build_eframe(move |cc| {
            let saved = Saved {
                design,
                preset: name.to_owned(),
                ..Saved::default()
            };
            let mut app = RingwingApp::new(cc);
            app.replace_saved(saved);
            app.set_playing(false);
            app
        });
    harness.run_steps(3);
    harness
}

fn shown_label(f: f64) -> String {
    format!("flapping frequency {f:.2} Hz")
}

/// Presses at `start` and moves the pointer by `delta` points in `moves`
/// steps, one frame each, without releasing.
fn press_and_move(
    harness: &mut Harness<'static, RingwingApp>,
    start: egui::Pos2,
    delta: egui::Vec2,
    moves: usize,
) {
    harness.hover_at(start);
    harness.run_steps(1);
    harness.drag_at(start);
    harness.run_steps(1);
    for k in 1..=moves {
        harness.hover_at(start + delta * (k as f32 / moves as f32));
        harness.run_steps(1);
    }
}

/// Clicks `handle`, which gives it keyboard focus.
fn focus(harness: &mut Harness<'static, RingwingApp>, handle: Handle) {
    let at = harness.state().handle_position(handle).unwrap();
    harness.hover_at(at);
    harness.run_steps(1);
    harness.drag_at(at);
    harness.run_steps(1);
    harness.drop_at(at);
    harness.run_steps(1);
}

/// Drags `handle` by `delta` points in a few pointer moves.
fn drag(harness: &mut Harness<'static, RingwingApp>, handle: Handle, delta: egui::Vec2) {
    let start = harness.state().handle_position(handle).unwrap();
    press_and_move(harness, start, delta, 4);
    harness.drop_at(start + delta);
    harness.run_steps(2);
}

#[test]
fn starts_on_every_preset() {
    for name in PRESET_NAMES {
        let harness = harness(name);
        let f = harness.state().flapping_hz().unwrap();
        let expected = Linearised::new(&preset(name).unwrap())
            .unwrap()
            .flapping_hz()
            .unwrap();
        assert_eq!(f, expected, "{name}: the app's solve is the library's");
        assert!(harness.query_by_label(&shown_label(f)).is_some(), "{name}");
        assert!(harness.state().message().is_none(), "{name}");
    }
}

/// With symmetry locked, the mirror images follow a dragged hinge.
#[test]
fn a_symmetric_hinge_drag_moves_the_mirror_images() {
    let mut harness = harness("design3");
    let before = harness.state().design().clone();
    drag(&mut harness, Handle::WingRoot(0), egui::vec2(-15.0, -20.0));
    let after = harness.state().design().clone();
    let a = after.wings[0].ring_angle;
    assert!(
        a > before.wings[0].ring_angle,
        "the hinge moved up the ring"
    );
    let pi = std::f64::consts::PI;
    assert!((after.wings[1].ring_angle - (pi - a)).abs() < 1e-9);
    assert!((after.wings[2].ring_angle + a).abs() < 1e-9);
    assert!((after.wings[3].ring_angle - (a - pi)).abs() < 1e-9);
}

/// One hinge moved alone (symmetry unlocked) detunes the flapping mode; undo
/// restores the design and the frequency. (Moved symmetrically, the hinges
/// hardly change it: in the PRB model the ring halves are rigid and a
/// horizontal wing's lever is its strut's attachment distance, whatever the
/// strut's tilt.)
#[test]
fn dragging_a_hinge_changes_the_design_and_undo_restores_it() {
    let mut harness = harness("design3");
    harness.get_by_label("symmetric").click();
    harness.run_steps(1);
    let before = harness.state().design().clone();
    let f0 = harness.state().flapping_hz().unwrap();
    drag(&mut harness, Handle::WingRoot(0), egui::vec2(-30.0, -20.0));
    let after = harness.state().design().clone();
    assert!(after.wings[0].ring_angle > before.wings[0].ring_angle);
    assert_eq!(after.wings[1], before.wings[1], "symmetry unlocked");
    let f1 = harness.state().flapping_hz().unwrap();
    assert!((f1 - f0).abs() > 0.01, "{f0} -> {f1}");
    let expected = Linearised::new(&after).unwrap().flapping_hz().unwrap();
    assert_eq!(
        f1, expected,
        "the shown frequency is the library's solve of the dragged design"
    );
    assert!(harness.query_by_label(&shown_label(f1)).is_some());
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &before);
    let f2 = harness.state().flapping_hz().unwrap();
    assert!((f2 - f0).abs() < 1e-9);
    assert!(harness.query_by_label(&shown_label(f0)).is_some());
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &after, "redo");
}

#[test]
fn an_invalid_drag_is_refused_with_its_reason() {
    let mut harness = harness("design3");
    let before = harness.state().design().clone();
    // Drag wing 0's hinge down onto the horizontal diameter, where the ring
    // halves meet: no hinge may sit there.
    let hinge = harness
        .state()
        .handle_position(Handle::WingRoot(0))
        .unwrap();
    let equator = harness.state().handle_position(Handle::RingRadius).unwrap();
    let delta = equator - hinge;
    let start = hinge;
    press_and_move(&mut harness, start, delta, 6);
    harness.run_steps(1);
    let message = harness.state().message().unwrap().to_owned();
    // One line, the angle in degrees as the handle's own label shows it.
    assert!(
        message.starts_with("wings.0.ring_angle = ") && message.contains("°: must lie"),
        "{message}"
    );
    assert!(!message.contains('\n'), "{message}");
    // Said at the handle and in the status line.
    let shown = harness
        .query_all_by_label_contains("refused: wings.0.ring_angle")
        .count();
    assert!(shown >= 2, "shown {shown} times");
    harness.drop_at(start + delta);
    harness.run_steps(2);
    // The last valid design stays: wing 0 stopped short of the equator.
    let angle = harness.state().design().wings[0].ring_angle;
    assert!(
        angle.sin() > 0.03 && angle < before.wings[0].ring_angle,
        "{angle}"
    );
}

/// The whole app on Design 3, paused at t = 0 after the start-up transient
/// and the header's beam-model check have finished, rendered by wgpu (the canvas through the project's own
/// pipeline) and compared with `tests/snapshots/design3.png`; the frame and
/// solve times are masked. `UPDATE_SNAPSHOTS=1 cargo test --release --test
/// app` rewrites it.
#[test]
fn design3_snapshot() {
    let mut harness = harness_sized("design3", [1100.0, 700.0]);
    settled_snapshot(&mut harness, "design3");
}

/// An image snapshot `name` once the start-up and the live FE check are
/// done (the timings, which vary, masked).
fn settled_snapshot(harness: &mut Harness<'static, RingwingApp>, name: &str) {
    harness.state_mut().finish_start_up();
    wait_until(harness, 1000, "the FE check", RingwingApp::fe_check_hz);
    harness.run_steps(3);
    let timings = harness.state().timings_rect();
    harness.mask(timings.expand(2.0));
    harness.snapshot_options(name, &egui_kittest::SnapshotOptions::new().threshold(2.0));
}

/// A clicked handle takes keyboard focus; the arrow keys nudge it by
/// 0.25 mm, through the same validation as a drag.
#[test]
fn arrow_keys_nudge_a_focused_handle() {
    let mut harness = harness("design3");
    let r0 = harness.state().design().ring.radius;
    focus(&mut harness, Handle::RingRadius);
    for _ in 0..2 {
        harness.key_press(egui::Key::ArrowRight);
        harness.run_steps(2);
    }
    let r1 = harness.state().design().ring.radius;
    assert!(
        (r1 - r0 - 0.5e-3).abs() < 1e-9,
        "{r0} -> {r1}: focus stayed"
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    let r2 = harness.state().design().ring.radius;
    assert!(
        (r2 - r0 - 0.25e-3).abs() < 1e-9,
        "undo takes one nudge back"
    );
}

/// A handle grabbed off-centre follows the pointer's motion, not its
/// absolute position: a drag along the wing moves the strut's attachment by
/// the drag's length. The grab is 4 px off the handle's centre along the
/// wing (the direction the drag follows), so a handle that jumped to the
/// pointer would land 4 px, a quarter of the drag, away.
#[test]
fn an_off_centre_grab_does_not_make_the_handle_jump() {
    let mut harness = harness("design2");
    harness.get_by_label("symmetric").click();
    harness.run_steps(1);
    let before = harness.state().design().clone();
    let handle = Handle::StrutWing(0, ringwing::app::End::To);
    let centre = harness.state().handle_position(handle).unwrap();
    // Design 2's wing 0 lies along +x.
    let grab = centre + egui::vec2(4.0, 0.0);
    let hinge = harness
        .state()
        .handle_position(Handle::WingRoot(0))
        .unwrap();
    // Points per metre from two known handles: hinge to strut end is the lever.
    let ringwing::design::StrutEnd::Wing {
        position: lever, ..
    } = before.struts[0].to
    else {
        panic!("design2's strut 0 ends on wing 0");
    };
    let scale = f64::from(centre.x - hinge.x) / lever;
    press_and_move(&mut harness, grab, egui::vec2(20.0, 0.0), 4);
    harness.drop_at(grab + egui::vec2(20.0, 0.0));
    harness.run_steps(2);
    let ringwing::design::StrutEnd::Wing {
        position: after, ..
    } = harness.state().design().struts[0].to
    else {
        panic!("still on the wing");
    };
    let expected = lever + 20.0 / scale;
    assert!(
        (after - expected).abs() < 0.02 * lever,
        "{lever} -> {after}, expected {expected}"
    );
}

/// A link's fragment opens its design, and the app's own fragment of an
/// edited design reproduces it exactly (the browser keeps it in the address
/// bar).
#[test]
fn a_link_opens_its_design_and_an_edit_gives_a_link_back() {
    let mut harness = harness("design3");
    harness
        .state_mut()
        .open_link("#preset=design2&ring.thickness=0.00026");
    harness.run_steps(2);
    // A link without the presets' version was made for the first Design 2.
    let expected = preset("design2-v1")
        .unwrap()
        .with_override("ring.thickness", "0.00026")
        .unwrap();
    assert_eq!(harness.state().design(), &expected);
    assert_eq!(harness.state().message(), None);
    let link = harness.state().link_fragment().unwrap();
    assert!(link.starts_with("v=2&preset=design2-v1&"), "{link}");
    let mut other = harness_sized("design1", [1280.0, 800.0]);
    other.state_mut().open_link(&link);
    assert_eq!(other.state().design(), &expected);
}

/// A malformed or hostile fragment is refused with its reason, and the app
/// opens Design 3.
#[test]
fn a_garbage_link_opens_design3_and_says_why() {
    for garbage in [
        "#preset=design9",
        "#%3Cscript%3E",
        "#preset=design2&ring.radius=-1",
        "#preset=design2&ring.radius",
        "#preset=design2&no.such.key=1",
    ] {
        let mut harness = harness("design1");
        harness.state_mut().open_link(garbage);
        harness.run_steps(2);
        assert_eq!(
            harness.state().design(),
            &preset("design3").unwrap(),
            "{garbage}"
        );
        let message = harness.state().message().unwrap_or_default().to_owned();
        assert!(message.contains("rejected"), "{garbage}: {message}");
        harness.run_steps(1);
    }
}

/// Runs frames, at most `frames` of them 5 ms apart, until `read` gives a
/// value (the FE solve runs on a background thread); `what` names it.
fn wait_until(
    harness: &mut Harness<'static, RingwingApp>,
    frames: usize,
    what: &str,
    read: impl Fn(&RingwingApp) -> Option<f64>,
) -> f64 {
    for _ in 0..frames {
        harness.run_steps(1);
        if let Some(x) = read(harness.state()) {
            return x;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    panic!("{what} did not finish");
}

/// Runs frames until the FE solve of the shown design is done; returns its
/// flapping frequency, Hz.
fn wait_for_fe(harness: &mut Harness<'static, RingwingApp>) -> f64 {
    wait_until(harness, 1000, "the FE solve", RingwingApp::fe_flapping_hz)
}

/// Runs frames until the FE start-up of the shown design has run; returns
/// its largest wing-root rotation, rad.
fn wait_for_fe_start_up(harness: &mut Harness<'static, RingwingApp>) -> f64 {
    wait_until(
        harness,
        2000,
        "the FE start-up",
        RingwingApp::fe_largest_rotation,
    )
}

/// The FE switch solves the beam model of the shown design in the
/// background, shows its flapping frequency and its start-up's largest
/// wing-root rotation (the same as the library's), its modes and the
/// comparison with the PRB model and Table 1, and solves again after an
/// edit.
#[test]
fn the_fe_switch_solves_the_beam_model_in_the_background() {
    use ringwing::analysis::{fe_modal_analysis, fe_start_up};
    use ringwing::fe::MeshDensity;

    let mut harness = harness("design3");
    harness.get_by_label("FE beams").click();
    harness.run_steps(1);
    let f = wait_for_fe(&mut harness);
    let expected = fe_modal_analysis(&preset("design3").unwrap(), MeshDensity::default())
        .unwrap()
        .flapping_frequency_hz()
        .unwrap();
    assert!((f - expected).abs() < 1e-9, "{f} vs {expected}");
    // The start-up ran with the modes, at the FE flapping frequency (the
    // preset has no drive frequency of its own).
    let fe = fe_modal_analysis(&preset("design3").unwrap(), MeshDensity::default()).unwrap();
    let largest = fe_start_up(&fe, &preset("design3").unwrap(), 0.5, None)
        .unwrap()
        .samples()
        .iter()
        .map(|s| s.wing_root_rotation.abs())
        .fold(0.0, f64::max);
    let shown = wait_for_fe_start_up(&mut harness);
    assert!((shown - largest).abs() < 1e-12, "{shown} vs {largest}");
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label(&format!("FE flapping frequency {f:.2} Hz"))
            .is_some()
    );
    assert!(harness.query_by_label("this FE").is_some());
    assert!(
        harness.query_all_by_label(&format!("{f:.2}")).count() >= 1,
        "Table 1 row"
    );
    // An edit makes the FE result stale until it is solved again: said so
    // while the drag is under way.
    harness.get_by_label("symmetric").click();
    harness.run_steps(1);
    let hinge = harness
        .state()
        .handle_position(Handle::WingRoot(0))
        .unwrap();
    let nudge = egui::vec2(-10.0, -8.0);
    press_and_move(&mut harness, hinge, nudge, 3);
    assert!(
        harness
            .query_by_label_contains("stale: of the design before this edit")
            .is_some(),
        "marked stale while dragging"
    );
    harness.drop_at(hinge + nudge);
    harness.run_steps(2);
    drag(&mut harness, Handle::WingRoot(0), egui::vec2(-30.0, -20.0));
    let g = wait_for_fe(&mut harness);
    assert!((g - f).abs() > 1e-6, "re-solved: {f} -> {g}");
    let dragged = fe_modal_analysis(harness.state().design(), MeshDensity::default())
        .unwrap()
        .flapping_frequency_hz()
        .unwrap();
    assert!((g - dragged).abs() < 1e-9, "{g} vs the library's {dragged}");
    harness.get_by_label("PRB").click();
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label(&shown_label(harness.state().flapping_hz().unwrap()))
            .is_some()
    );
}

/// The FE view of Design 3, paused at t = 0: the beam mesh in its flapping
/// mode (the wings flapping on their flexures) over the undeformed mesh,
/// drawn by the project's renderer, beside the FE results and start-up;
/// then the start-up's deformed shape at its largest wing-root rotation
/// (the paper's Fig. 8). Compared with `tests/snapshots/design3_fe.png` and
/// `design3_fe_peak.png`, timings masked.
#[test]
fn design3_fe_snapshot() {
    let mut harness = harness_sized("design3", [1100.0, 700.0]);
    harness.get_by_label("FE beams").click();
    harness.run_steps(1);
    wait_for_fe(&mut harness);
    wait_for_fe_start_up(&mut harness);
    // The PRB start-up drawn beside the FE one, whole.
    harness.state_mut().finish_start_up();
    harness.run_steps(3);
    let timings = harness.state().timings_rect();
    harness.mask(timings.expand(2.0));
    let options = egui_kittest::SnapshotOptions::new().threshold(2.0);
    harness.snapshot_options("design3_fe", &options);
    harness.get_by_label("largest amplitude").click();
    harness.run_steps(3);
    let timings = harness.state().timings_rect();
    harness.mask(timings.expand(2.0));
    harness.snapshot_options("design3_fe_peak", &options);
}

/// The File menu's Save writes the design as JSON at the typed path, and
/// its Load proposes it back (one undo step), through the frame's commands.
#[test]
fn save_and_load_at_the_typed_path() {
    let path = std::env::temp_dir().join(format!("ringwing-app-{}.json", std::process::id()));
    let path_text = path.to_str().unwrap().to_owned();
    let mut harness = harness("design3");
    let design = harness.state().design().clone();
    harness.state_mut().replace_saved(Saved {
        design: design.clone(),
        preset: "design3".to_owned(),
        path: path_text.clone(),
        ..Saved::default()
    });
    harness.run_steps(1);
    let file = path.file_name().unwrap().to_str().unwrap().to_owned();
    let menu_at = |h: &Harness<'static, RingwingApp>| {
        h.state()
            .controls()
            .iter()
            .find(|(name, _)| *name == "file menu")
            .map(|(_, r)| *r)
            .unwrap()
    };
    let before_save = menu_at(&harness);
    file_menu(&mut harness, "Save Ctrl+S");
    assert_eq!(
        menu_at(&harness),
        before_save,
        "the picker's long file name moves no button"
    );
    let saved =
        ringwing::design::Design::from_json(&std::fs::read_to_string(&path).unwrap(), "").unwrap();
    assert_eq!(saved, design);
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.starts_with("saved the design to ") && notice.ends_with(&file),
        "{notice}"
    );
    assert_eq!(harness.state().origin(), file, "the picker names the file");
    harness.state_mut().open_preset("design2");
    harness.run_steps(2);
    assert_ne!(harness.state().design(), &design);
    assert_eq!(harness.state().origin(), "design2");
    file_menu(&mut harness, "Load");
    assert_eq!(harness.state().design(), &design, "loaded");
    assert_eq!(harness.state().message(), None);
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.starts_with("opened ") && notice.ends_with(&file),
        "{notice}"
    );
    assert_eq!(harness.state().origin(), file);
    assert!(!harness.state().modified());
    assert!(
        harness.query_by_label(&design.name).is_some(),
        "no modified mark"
    );
    drag(&mut harness, Handle::WingRoot(0), egui::vec2(-6.0, -8.0));
    assert!(harness.state().modified());
    assert!(
        harness
            .query_by_label(&format!("{} (modified)", design.name))
            .is_some(),
        "the heading marks the change"
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert!(!harness.state().modified(), "undone, as it was opened");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(
        harness.state().design(),
        &preset("design2").unwrap(),
        "undo the load"
    );
    harness
        .state_mut()
        .answer_dialog(Purpose::ExportCsv, Some(path.with_extension("csv")));
    harness.run_steps(2);
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(notice.starts_with("exported "), "{notice}");
    let exported: Vec<&str> = notice["exported ".len()..].split(" and ").collect();
    assert!(!exported.is_empty());
    for csv in exported {
        assert!(csv.ends_with(".csv"), "{csv}");
        std::fs::remove_file(csv).unwrap();
    }
    std::fs::remove_file(&path).unwrap();
}

/// A parameter's value dragged in the panel re-solves every frame and is
/// one undo step when the drag stops.
#[test]
fn a_dragged_value_is_one_undo_step() {
    let mut harness = harness("design3");
    let before = harness.state().design().clone();
    let field = harness.get_by_label("radius").rect().center();
    press_and_move(&mut harness, field, egui::vec2(40.0, 0.0), 4);
    let during = harness.state().design().ring.radius;
    assert!(
        during > before.ring.radius,
        "re-solved while dragging: {during}"
    );
    harness.drop_at(field + egui::vec2(40.0, 0.0));
    harness.run_steps(2);
    let after = harness.state().design().clone();
    assert!(after.ring.radius > before.ring.radius);
    let expected = Linearised::new(&after).unwrap().flapping_hz().unwrap();
    assert_eq!(harness.state().flapping_hz(), Some(expected));
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(
        harness.state().design(),
        &before,
        "one undo step for the drag"
    );
}

/// The model switch offers three models: the default PRB (the attached
/// ring), the paper's PRB and the FE beams. "paper PRB" analyses the design
/// in the paper's two-halves model (the shown frequency is the library's
/// solve of it in that model; undo returns to the default one), on the
/// first Design 3, which was calibrated in it. Once an
/// edit settles, the results header shows the live beam-model check beside
/// the PRB frequency, "FE 22.63 Hz, PRB +0.1 %", with the library's FE
/// flapping frequency of the design.
#[test]
fn the_model_switch_has_three_models_and_the_header_checks_the_beam_model() {
    use ringwing::analysis::fe_modal_analysis;
    use ringwing::design::PrbModel;
    use ringwing::fe::MeshDensity;

    let mut harness = harness("design3-v1");
    let design = preset("design3-v1").unwrap();
    assert_eq!(design.options.prb_model, PrbModel::Attached);
    let fe = fe_modal_analysis(&design, MeshDensity::default())
        .unwrap()
        .flapping_frequency_hz()
        .unwrap();
    let checked = wait_until(&mut harness, 1000, "the FE check", RingwingApp::fe_check_hz);
    assert!((checked - fe).abs() < 1e-9, "{checked} vs {fe}");
    harness.run_steps(1);
    let prb = harness.state().flapping_hz().unwrap();
    let line = format!("FE {fe:.2} Hz, PRB {:+.1} %", 100.0 * (prb - fe) / fe);
    assert!(harness.query_by_label(&line).is_some(), "{line}");

    harness.get_by_label("paper PRB").click();
    harness.run_steps(2);
    let mut paper = design.clone();
    paper.options.prb_model = PrbModel::TwoHalves;
    assert_eq!(harness.state().design(), &paper);
    let f = harness.state().flapping_hz().unwrap();
    let expected = Linearised::new(&paper).unwrap().flapping_hz().unwrap();
    assert_eq!(f, expected);
    assert!(
        (f - 21.88).abs() < 0.01,
        "the paper's model keeps Table 1: {f}"
    );
    assert!(harness.query_by_label(&shown_label(f)).is_some());
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &design);
    assert_eq!(harness.state().flapping_hz().unwrap(), prb);
}

/// The Tune row: a typed target and the Tune button set the chosen
/// parameter (the ring's thickness by default) to the value the library's
/// tuning finds, as one undo step, and say what they set; a target no
/// value reaches is refused with the reason and keeps the design.
#[test]
fn the_tune_row_puts_the_flapping_mode_at_the_typed_target() {
    use ringwing::analysis::{TUNE_TOLERANCE_HZ, prb_flapping_hz, tune};

    let mut harness = harness("design3");
    let before = harness.state().design().clone();
    harness.get_by_label("flapping at").click();
    harness.run_steps(1);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.get_by_label("flapping at").type_text("25");
    harness.key_press(egui::Key::Enter);
    harness.run_steps(2);
    press_control(&mut harness, "tune");
    let expected = tune(&before, "ring.thickness", 25.0, &prb_flapping_hz).unwrap();
    assert_eq!(harness.state().design(), &expected.design);
    let f = harness.state().flapping_hz().unwrap();
    assert!((f - 25.0).abs() < TUNE_TOLERANCE_HZ, "{f}");
    let notice = harness.state().notice().unwrap().to_owned();
    assert!(notice.starts_with("tuned ring.thickness to"), "{notice}");
    assert!(harness.query_by_label(&notice).is_some(), "{notice}");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &before, "one undo step");

    harness.state_mut().apply(ringwing::app::Command::Tune {
        key: "ring.thickness",
        target_hz: 2500.0,
    });
    harness.run_steps(1);
    assert_eq!(harness.state().design(), &before);
    let refused = harness.state().message().unwrap();
    assert!(
        refused.contains("out of reach of ring.thickness"),
        "{refused}"
    );
}

/// Presses the named control (as `RingwingApp::controls` lists it).
fn press_control(harness: &mut Harness<'static, RingwingApp>, name: &str) {
    let at = harness
        .state()
        .controls()
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, rect)| rect.center())
        .unwrap_or_else(|| panic!("no control {name}"));
    click_at(harness, at);
}

/// Presses and releases the pointer at `at`, a frame each, then runs two.
fn click_at(harness: &mut Harness<'static, RingwingApp>, at: egui::Pos2) {
    harness.hover_at(at);
    harness.run_steps(1);
    harness.drag_at(at);
    harness.run_steps(1);
    harness.drop_at(at);
    harness.run_steps(2);
}

/// The Check button runs the library's design checks on the design shown
/// and lists them with the count of each verdict; once the design changes
/// they are marked stale.
#[test]
fn the_check_button_lists_the_design_checks_and_marks_them_stale() {
    use ringwing::analysis::{CheckSettings, Verdict, design_checks};

    let mut harness = harness("design3");
    assert!(harness.state().checks().is_none());
    press_control(&mut harness, "check");
    let expected = design_checks(&preset("design3").unwrap(), CheckSettings::default()).unwrap();
    let (shown, current) = harness.state().checks().unwrap();
    assert!(current);
    assert_eq!(shown.as_ref().unwrap(), &expected);
    let count = |v: Verdict| expected.checks.iter().filter(|c| c.verdict == v).count();
    let summary = format!(
        "{} checks at {:.2} Hz: {} pass, {} warn, {} fail",
        expected.checks.len(),
        expected.drive_frequency_hz,
        count(Verdict::Pass),
        count(Verdict::Warn),
        count(Verdict::Fail)
    );
    assert!(harness.query_by_label(&summary).is_some(), "{summary}");
    assert!(
        harness
            .query_by_label("stale: the design changed; press Check")
            .is_none()
    );
    harness.state_mut().open_preset("design2");
    harness.run_steps(2);
    assert!(!harness.state().checks().unwrap().1);
    assert!(
        harness
            .query_by_label("stale: the design changed; press Check")
            .is_some()
    );
}

/// The canvas zooms about the pointer (a pinch or Ctrl+wheel: egui's zoom
/// delta), the empty canvas pans when dragged, and F fits the structure
/// again; none of it is an edit of the design, and the view is kept for
/// the design when another is opened and this one again.
#[test]
fn the_canvas_zooms_about_the_pointer_pans_and_fits() {
    let mut harness = harness("design3");
    let before = harness.state().design().clone();
    let at =
        |h: &Harness<'static, RingwingApp>| h.state().handle_position(Handle::WingRoot(0)).unwrap();
    let fitted = at(&harness);
    // The ring's centre, between the upper right and the lower left hinge:
    // no handle there.
    let lower_left = harness
        .state()
        .handle_position(Handle::WingRoot(3))
        .unwrap();
    let centre = fitted + (lower_left - fitted) * 0.5;
    harness.hover_at(centre);
    harness.run_steps(1);
    harness.event(egui::Event::Zoom(2.0));
    harness.run_steps(2);
    let zoomed = at(&harness);
    let expected = centre + (fitted - centre) * 2.0;
    assert!(
        zoomed.distance(expected) < 0.5,
        "zoomed about the pointer: {zoomed:?}, expected {expected:?}"
    );
    settled_snapshot(&mut harness, "design3_zoomed");
    let delta = egui::vec2(30.0, -20.0);
    press_and_move(&mut harness, centre, delta, 4);
    harness.drop_at(centre + delta);
    harness.run_steps(2);
    let panned = at(&harness);
    assert!(
        panned.distance(zoomed + delta) < 0.5,
        "panned with the pointer: {panned:?}, expected {:?}",
        zoomed + delta
    );
    assert_eq!(
        harness.state().design(),
        &before,
        "zoom and pan are no edit"
    );
    let kept = harness.state().canvas_zoom();
    assert!((kept.0 - 2.0).abs() < 1e-6, "zoom {}", kept.0);
    harness.state_mut().open_preset("design2");
    harness.run_steps(2);
    assert_eq!(
        harness.state().canvas_zoom(),
        (1.0, [0.0, 0.0]),
        "design 2 fitted"
    );
    harness.state_mut().open_preset("design3");
    harness.run_steps(2);
    assert_eq!(
        harness.state().canvas_zoom(),
        kept,
        "the view is kept per design"
    );
    harness.hover_at(centre);
    harness.run_steps(1);
    harness.key_press(egui::Key::F);
    harness.run_steps(2);
    assert_eq!(
        harness.state().canvas_zoom(),
        (1.0, [0.0, 0.0]),
        "F fits the structure again"
    );
}

/// Ctrl+Y redoes, as Ctrl+Shift+Z does.
#[test]
fn ctrl_y_redoes() {
    let mut harness = harness("design3");
    let before = harness.state().design().clone();
    drag(&mut harness, Handle::WingRoot(0), egui::vec2(-10.0, -12.0));
    let after = harness.state().design().clone();
    assert_ne!(after, before);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &before);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Y);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &after);
}

/// Where things attach has fields of its own (the Positions section): a
/// typed hinge angle in degrees and a typed strut lever in mm set exactly
/// those values, each one undo step.
#[test]
fn positions_have_fields_in_degrees_and_millimetres() {
    // Tall enough that the whole parameter panel shows without scrolling.
    let mut harness = harness_sized("design3", [1280.0, 2400.0]);
    let before = harness.state().design().clone();
    harness.get_by_label("Positions").click();
    harness.run_steps(2);
    for (label, text) in [("wing 0 hinge", "75"), ("strut 0 to: wing 0", "6")] {
        harness.get_by_label(label).click();
        harness.run_steps(1);
        harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        harness.get_by_label(label).type_text(text);
        harness.key_press(egui::Key::Enter);
        harness.run_steps(2);
    }
    let after = harness.state().design().clone();
    assert!((after.wings[0].ring_angle - 75f64.to_radians()).abs() < 1e-12);
    let ringwing::design::StrutEnd::Wing { position, .. } = after.struts[0].to else {
        panic!("strut 0 ends on wing 0");
    };
    assert!((position - 6e-3).abs() < 1e-15, "{position}");
    assert_eq!(after.wings[1], before.wings[1], "one value each");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &before, "two undo steps");
}

/// Shift gives a tenth of the step: an arrow nudge of the ring radius moves
/// it 0.025 mm, and a drag of it with Shift held follows a tenth of the
/// pointer's motion, going on from where the handle was when Shift was
/// pressed.
#[test]
fn shift_gives_a_tenth_of_the_step() {
    let mut harness = harness("design3");
    let r0 = harness.state().design().ring.radius;
    focus(&mut harness, Handle::RingRadius);
    harness.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::ArrowRight);
    harness.run_steps(2);
    let r1 = harness.state().design().ring.radius;
    assert!((r1 - r0 - 0.025e-3).abs() < 1e-12, "{r0} -> {r1}");

    // A plain drag of 20 points, then 20 more with Shift held.
    let at = harness.state().handle_position(Handle::RingRadius).unwrap();
    let step = egui::vec2(20.0, 0.0);
    press_and_move(&mut harness, at, step, 4);
    let plain = harness.state().design().ring.radius - r1;
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::SHIFT));
    for k in 1..=4 {
        harness.hover_at(at + step + step * (k as f32 / 4.0));
        harness.run_steps(1);
    }
    let fine = harness.state().design().ring.radius - r1 - plain;
    harness.drop_at(at + step * 2.0);
    harness.run_steps(2);
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    assert!(plain > 0.0, "{plain}");
    assert!(
        (fine / plain - 0.1).abs() < 0.02,
        "Shift: {fine} m for the same motion that gave {plain} m"
    );
}

/// A click anywhere on a row of the mode table animates that mode: here on
/// the flapping mode's frequency cell.
#[test]
fn a_whole_row_of_the_mode_table_selects_its_mode() {
    let mut harness = harness_sized("design3", [1280.0, 2400.0]);
    let lin = Linearised::new(&preset("design3").unwrap()).unwrap();
    let flapping = lin.modal.flapping.unwrap();
    let cell = format!("{:.3}", lin.modal.modes[flapping].frequency_hz);
    assert_eq!(harness.state().animated_mode(), None);
    harness.get_by_label(&cell).click();
    harness.run_steps(2);
    assert_eq!(harness.state().animated_mode(), Some(flapping));
}

/// A file dropped onto the window, as the native integration hands it over.
#[derive(Debug)]
struct Dropped(std::path::PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

/// A design JSON dropped onto the window opens (one undo step), and the
/// picker names the file; a dropped file that is not a design says why and
/// keeps the design. Ctrl+S saves at the typed path.
#[test]
fn a_dropped_design_file_opens_and_ctrl_s_saves() {
    let mut harness = harness("design3");
    let design = preset("design2").unwrap();
    let dir = std::env::temp_dir();
    let dropped = dir.join(format!("ringwing-dropped-{}.json", std::process::id()));
    std::fs::write(&dropped, design.to_json()).unwrap();
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(dropped.clone())));
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &design, "opened");
    let file = dropped.file_name().unwrap().to_str().unwrap();
    assert_eq!(harness.state().origin(), file, "named after the file");
    assert_eq!(harness.state().message(), None);
    let notes = dir.join(format!("ringwing-notes-{}.txt", std::process::id()));
    std::fs::write(&notes, "the wing flexures").unwrap();
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(notes.clone())));
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &design, "kept");
    let message = harness.state().message().unwrap_or_default().to_owned();
    assert!(message.contains("ringwing-notes-"), "{message}");
    std::fs::remove_file(&notes).unwrap();
    std::fs::remove_file(&dropped).unwrap();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(
        harness.state().design(),
        &preset("design3").unwrap(),
        "undo the drop"
    );

    let path = std::env::temp_dir().join(format!("ringwing-drop-{}.json", std::process::id()));
    let design = at_path(&mut harness, &path);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::S);
    harness.run_steps(2);
    let saved =
        ringwing::design::Design::from_json(&std::fs::read_to_string(&path).unwrap(), "").unwrap();
    assert_eq!(saved, design);
    std::fs::remove_file(&path).unwrap();
}

/// Pinning the design as the reference draws it under the design, adds its
/// curves to the plots and lists the values an edit changed from it;
/// clearing it ends the comparison. With an image snapshot of the compare
/// view.
#[test]
fn compare_pins_a_reference_and_lists_what_differs() {
    let mut harness = harness_sized("design3", [1100.0, 700.0]);
    harness.state_mut().finish_start_up();
    harness.run_steps(2);
    harness.get_by_label("Pin as reference").click();
    harness.run_steps(2);
    let reference = harness.state().reference().unwrap();
    assert_eq!(reference.label, "design3");
    assert_eq!(&reference.design, harness.state().design());
    assert!(
        harness
            .query_by_label("no value differs from the reference")
            .is_some()
    );
    drag(&mut harness, Handle::WingRoot(0), egui::vec2(-6.0, -8.0));
    harness.state_mut().finish_start_up();
    harness.run_steps(2);
    let changed =
        ringwing::design::differences(&preset("design3").unwrap(), harness.state().design());
    assert!(!changed.is_empty(), "the drag changed the design");
    assert!(
        changed.iter().all(|d| d.key.starts_with("wings.")),
        "{changed:?}"
    );
    let heading = match changed.len() {
        1 => "1 value differs from the reference".to_owned(),
        n => format!("{n} values differ from the reference"),
    };
    assert!(harness.query_by_label(&heading).is_some(), "{heading}");
    assert!(
        harness
            .query_by_label_contains("wings.0.ring_angle: reference 80.000°, now ")
            .is_some(),
        "the row names the hinge in degrees"
    );
    settled_snapshot(&mut harness, "design3_compare");
    harness.get_by_label("Clear reference").click();
    harness.run_steps(2);
    assert!(harness.state().reference().is_none());
    assert!(
        harness
            .query_by_label_contains("differs from the reference")
            .is_none()
    );
}

/// Hovering a part shows what it is and its stress or force: a point on
/// the ring at 45° (where its n = 2 stroke moves it least) shows the ring's
/// bending stress with the peak the steady-cycle check rates; the middle
/// of strut 0 (where strut 2 crosses it) shows a strut's axial force, now
/// and over the cycle; nothing is inspected away from the structure.
#[test]
fn hovering_a_part_inspects_it() {
    use ringwing::analysis::{CheckSettings, Rule, design_checks};
    let mut harness = harness("design3");
    let design = harness.state().design().clone();
    let r = design.ring.radius;
    let at45 = harness
        .state()
        .to_screen([
            r * std::f64::consts::FRAC_1_SQRT_2,
            r * std::f64::consts::FRAC_1_SQRT_2,
        ])
        .unwrap();
    harness.hover_at(at45);
    harness.run_steps(2);
    let text = harness.state().inspection().unwrap_or_default().to_owned();
    let checks = design_checks(&design, CheckSettings::default()).unwrap();
    let ring = checks
        .checks
        .iter()
        .find(|c| c.rule == Rule::RingStressSteady)
        .unwrap()
        .value;
    assert!(text.starts_with("ring\n"), "{text}");
    assert!(
        text.contains(&format!("{:.0} MPa peak over the steady cycle", ring / 1e6)),
        "{text}"
    );
    assert!(text.contains("allowed 600 MPa"), "{text}");
    let strut = harness.state().to_screen([0.009341, 0.0007]).unwrap();
    harness.hover_at(strut);
    harness.run_steps(2);
    let text = harness.state().inspection().unwrap_or_default().to_owned();
    // Struts 0 and 2 cross there, in planes of their own.
    assert!(
        text.starts_with("strut 0\naxial force: ") || text.starts_with("strut 2\naxial force: "),
        "{text}"
    );
    assert!(text.contains("mN now ("), "{text}");
    assert!(text.contains("mN peak over the steady cycle"), "{text}");
    // Between the actuator and strut 0, 4 mm from each.
    let empty = harness.state().to_screen([0.0045, 0.5 * r]).unwrap();
    harness.hover_at(empty);
    harness.run_steps(2);
    assert_eq!(harness.state().inspection(), None);
}

/// Where handles overlap (the canvas zoomed out until they do), Tab on the
/// focused handle moves the focus to the next handle under the pointer and
/// Shift+Tab back; the focused handle is drawn apart with its name and
/// value.
#[test]
fn tab_cycles_the_handles_under_the_pointer() {
    let mut harness = harness("design3");
    let root = harness
        .state()
        .handle_position(Handle::WingRoot(0))
        .unwrap();
    harness.hover_at(root);
    harness.run_steps(1);
    harness.event(egui::Event::Zoom(0.3));
    harness.run_steps(2);
    focus(&mut harness, Handle::WingRoot(0));
    assert_eq!(harness.state().focused_handle(), Some(Handle::WingRoot(0)));
    let label = format!("{}: ", Handle::WingRoot(0).label());
    assert!(
        harness.query_by_label_contains(&label).is_some(),
        "the focused handle's name and value"
    );
    let at = harness
        .state()
        .handle_position(Handle::WingRoot(0))
        .unwrap();
    let mut seen = vec![Handle::WingRoot(0)];
    for _ in 0..6 {
        harness.key_press(egui::Key::Tab);
        harness.run_steps(2);
        let now = harness.state().focused_handle().unwrap();
        if now == Handle::WingRoot(0) {
            break;
        }
        let p = harness.state().handle_position(now).unwrap();
        assert!(p.distance(at) <= 24.0, "{now:?} is under the pointer");
        seen.push(now);
    }
    assert!(seen.len() >= 2, "Tab moved the focus: {seen:?}");
    assert_eq!(
        harness.state().focused_handle(),
        Some(Handle::WingRoot(0)),
        "the cycle came back: {seen:?}"
    );
    harness.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::Tab);
    harness.run_steps(2);
    assert_eq!(
        harness.state().focused_handle(),
        seen.last().copied(),
        "Shift+Tab goes back"
    );
}

/// A design's name and description are edited under "About this design"
/// (one undo step each), so that a design saved from a preset says what it
/// is; the heading follows the name.
#[test]
fn the_design_is_named_and_described_in_the_panel() {
    let mut harness = harness_sized("design3", [1280.0, 2400.0]);
    let before = harness.state().design().clone();
    harness.get_by_label("About this design").click();
    harness.run_steps(2);
    for (label, text) in [
        ("name", "Stiffer Design 3"),
        ("description", "Design 3 with a thicker ring."),
    ] {
        harness.get_by_label(label).click();
        harness.run_steps(1);
        harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        harness.get_by_label(label).type_text(text);
        harness.run_steps(1);
        // Focus leaves the field (Escape): the edit is proposed.
        harness.key_press(egui::Key::Escape);
        harness.run_steps(2);
    }
    let after = harness.state().design().clone();
    assert_eq!(after.name, "Stiffer Design 3");
    assert_eq!(after.description, "Design 3 with a thicker ring.");
    assert!(
        harness
            .query_by_label("Stiffer Design 3 (modified)")
            .is_some(),
        "the heading follows the name"
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design().name, "Stiffer Design 3");
    assert_eq!(harness.state().design().description, before.description);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &before, "two undo steps");
}

/// A file dialog's answers: Save As writes there and Save then keeps
/// writing there; Open opens the file picked; both put the file first in
/// Open Recent, whose entry opens it again; a cancelled dialog and a file
/// that cannot be read keep the design; Export PNG writes the canvas as it
/// is drawn.
#[test]
fn file_dialogs_save_as_open_recent_and_export_png() {
    let folder = std::env::temp_dir().join(format!("ringwing-dialogs-{}", std::process::id()));
    std::fs::create_dir_all(&folder).unwrap();
    let path = folder.join("tuned.json");
    let mut harness = harness("design3");
    let design = harness.state().design().clone();
    harness
        .state_mut()
        .answer_dialog(Purpose::SaveAs, Some(path.clone()));
    harness.run_steps(2);
    let saved = ringwing::design::Design::from_json(&std::fs::read_to_string(&path).unwrap(), "");
    assert_eq!(saved.unwrap(), design);
    let absolute = path.to_str().unwrap().to_owned();
    assert_eq!(
        harness.state().recent_files(),
        std::slice::from_ref(&absolute)
    );
    assert_eq!(harness.state().origin(), "tuned.json");

    harness.state_mut().open_preset("design2");
    harness.run_steps(2);
    harness.state_mut().answer_dialog(Purpose::Open, None);
    harness.run_steps(2);
    assert_eq!(harness.state().notice(), Some("no file chosen"));
    assert_eq!(harness.state().design(), &preset("design2").unwrap());
    let missing = folder.join("missing.json");
    harness
        .state_mut()
        .answer_dialog(Purpose::Open, Some(missing.clone()));
    harness.run_steps(2);
    let message = harness.state().message().unwrap_or_default().to_owned();
    assert!(message.starts_with("cannot read "), "{message}");
    assert_eq!(harness.state().design(), &preset("design2").unwrap());
    assert_eq!(
        harness.state().recent_files(),
        std::slice::from_ref(&absolute)
    );

    harness
        .state_mut()
        .answer_dialog(Purpose::Open, Some(path.clone()));
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &design, "opened");
    harness.state_mut().open_preset("design4");
    harness.run_steps(2);
    harness.get_by_label("File").click();
    harness.run_steps(2);
    harness.get_by_label("Open Recent").hover();
    harness.run_steps(2);
    harness.get_by_label("tuned.json").click();
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &design, "opened from Open Recent");
    assert_eq!(harness.state().origin(), "tuned.json");

    let png_path = folder.join("canvas.png");
    harness
        .state_mut()
        .answer_dialog(Purpose::ExportPng, Some(png_path.clone()));
    harness.run_steps(3);
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.starts_with("exported ") && notice.ends_with("canvas.png"),
        "{notice}"
    );
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&png_path).unwrap(),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
    let frame = reader.next_frame(&mut pixels).unwrap();
    let canvas = harness.state().canvas_rect().unwrap();
    assert_eq!(
        (frame.width, frame.height),
        (
            canvas.width().round() as u32,
            canvas.height().round() as u32
        ),
        "the canvas's size (one pixel a point)"
    );
    let first = &pixels[..4];
    let drawn = pixels.chunks(4).filter(|p| *p != first).count();
    assert!(
        drawn > 2000,
        "the structure drawn over the background: {drawn} pixels"
    );
    std::fs::remove_dir_all(&folder).unwrap();
}

/// Export SVG writes the structure to scale beside the typed path: an SVG
/// document in millimetres (its width between the ring's diameter and the
/// wings' span plus margins), lines for the parts, the scale bar, and the
/// notice with the path.
#[test]
fn export_svg_writes_the_structure_to_scale() {
    let path = std::env::temp_dir().join(format!("ringwing-svg-{}.json", std::process::id()));
    let mut harness = harness("design3");
    let design = at_path(&mut harness, &path);
    let svg_path = path.with_extension("svg");
    harness
        .state_mut()
        .answer_dialog(Purpose::ExportSvg, Some(svg_path.clone()));
    harness.run_steps(2);
    let text = std::fs::read_to_string(&svg_path).unwrap();
    let notice = harness.state().notice().unwrap_or_default().to_owned();
    assert!(
        notice.starts_with("exported ") && notice.ends_with(".svg"),
        "{notice}"
    );
    assert!(text.starts_with("<svg "), "{text}");
    let width: f64 = text
        .split("width=\"")
        .nth(1)
        .and_then(|w| w.split("mm\"").next())
        .and_then(|w| w.parse().ok())
        .unwrap();
    let span = 2.0 * (design.ring.radius + design.wing.span) * 1e3;
    assert!(
        width > 2.0 * design.ring.radius * 1e3 && width < 1.3 * span,
        "{width} mm wide"
    );
    assert!(text.matches("<line ").count() > 50, "the parts");
    assert!(text.contains(" mm</text>"), "the scale bar");
    std::fs::remove_file(&svg_path).unwrap();
}

/// Opens the File menu and clicks its entry `label`.
fn file_menu(harness: &mut Harness<'static, RingwingApp>, label: &str) {
    harness.get_by_label("File").click();
    harness.run_steps(2);
    harness.get_by_label(label).click();
    harness.run_steps(2);
}

/// Types `path` as the file path of `harness`'s design (Design 3), which it
/// returns.
fn at_path(
    harness: &mut Harness<'static, RingwingApp>,
    path: &std::path::Path,
) -> ringwing::design::Design {
    let design = harness.state().design().clone();
    harness.state_mut().replace_saved(Saved {
        design: design.clone(),
        preset: "design3".to_owned(),
        path: path.to_str().unwrap().to_owned(),
        ..Saved::default()
    });
    harness.run_steps(2);
    design
}

/// The Sensitivity section studies the design across frames once opened:
/// its rows are the library's `sensitivity` of the design shown, number for
/// number, each bar names its key, and after an edit the study follows the
/// new design.
#[test]
fn the_sensitivity_chart_is_the_librarys_study() {
    use ringwing::analysis::{StudyModel, sensitivity};
    let mut harness = harness("design3");
    harness.get_by_label("Sensitivity").click();
    let rows_of = |app: &RingwingApp| {
        app.sensitivity_rows().map(|rows| {
            rows.iter()
                .map(|r| (r.parameter.key, r.flapping, r.peak_stress))
                .collect::<Vec<_>>()
        })
    };
    wait_until(&mut harness, 500, "the study", |app| {
        app.sensitivity_rows().map(|r| r.len() as f64)
    });
    let expected = sensitivity(harness.state().design(), StudyModel::Prb).unwrap();
    let found = rows_of(harness.state()).unwrap();
    assert_eq!(
        found,
        expected
            .rows
            .iter()
            .map(|r| (r.parameter.key, r.flapping, r.peak_stress))
            .collect::<Vec<_>>()
    );
    harness.run_steps(2);
    assert!(
        harness
            .query_by_label(expected.rows[0].parameter.key)
            .is_some(),
        "the largest bar names {}",
        expected.rows[0].parameter.key
    );
    harness.get_by_label("stress").click();
    harness.run_steps(2);
    let by_stress = expected
        .rows
        .iter()
        .max_by(|a, b| {
            a.peak_stress
                .unwrap()
                .abs()
                .total_cmp(&b.peak_stress.unwrap().abs())
        })
        .unwrap();
    assert!(harness.query_by_label(by_stress.parameter.key).is_some());
    drag(&mut harness, Handle::WingRoot(0), egui::vec2(-6.0, -8.0));
    wait_until(
        &mut harness,
        500,
        "the study of the dragged design",
        |app| app.sensitivity_rows().map(|r| r.len() as f64),
    );
    let dragged = sensitivity(harness.state().design(), StudyModel::Prb).unwrap();
    assert_eq!(
        rows_of(harness.state()).unwrap()[0].1,
        dragged.rows[0].flapping,
        "the study follows the edit"
    );
}

/// The Design-space map section maps the PRB flapping frequency over two
/// parameters, ±30 % about the design: its cells are the library's
/// `design_map` of the same axes, number for number; a click moves the
/// design to the values under the pointer (one undo step), and the map,
/// whose axes those are, stays.
#[test]
fn the_design_space_map_is_the_librarys_and_a_click_moves_the_design() {
    use ringwing::analysis::{MapQuantity, StudyModel, design_map};
    let mut harness = harness("design3");
    let design = harness.state().design().clone();
    harness.get_by_label("Design-space map").click();
    wait_until(&mut harness, 5000, "the map", |app| {
        app.design_map().map(|m| m.2.len() as f64)
    });
    let (x, y, cells) = {
        let (x, y, cells) = harness.state().design_map().unwrap();
        (x.clone(), y.clone(), cells.to_vec())
    };
    assert_eq!(
        (x.key.as_str(), y.key.as_str()),
        ("ring.thickness", "wing_hinge.thickness")
    );
    let value = |key: &str| design.number_at(key).unwrap().unwrap();
    assert!(
        (x.from - 0.7 * value(&x.key)).abs() < 1e-15 && (x.to - 1.3 * value(&x.key)).abs() < 1e-15
    );
    let expected = design_map(
        &design,
        x.clone(),
        y.clone(),
        MapQuantity::FlappingHz,
        StudyModel::Prb,
    )
    .unwrap();
    assert_eq!(
        cells.iter().map(|c| c.flapping_hz).collect::<Vec<_>>(),
        expected.values
    );
    let rect = harness
        .state()
        .controls()
        .iter()
        .find(|(n, _)| *n == "design map")
        .map(|(_, r)| *r)
        .unwrap();
    let at = egui::pos2(
        rect.left() + 0.25 * rect.width(),
        rect.bottom() - 0.75 * rect.height(),
    );
    click_at(&mut harness, at);
    let moved = harness.state().design().clone();
    let near = |found: f64, axis: &ringwing::analysis::Axis, t: f64| {
        let wanted = axis.from + t * (axis.to - axis.from);
        assert!(
            (found - wanted).abs() < 1e-6 * wanted,
            "{}: {found} against {wanted}",
            axis.key
        );
    };
    near(moved.ring.thickness, &x, 0.25);
    near(moved.wing_hinge.thickness, &y, 0.75);
    assert!(harness.state().design_map().is_some(), "the map stays");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &design, "one undo step");
}

/// The aero group's drag model switch makes the design's drag
/// quasi-steady (one undo step), and the results header's lift line is the
/// library's `lift_and_power` of the design shown, under either drag.
#[test]
fn the_drag_model_switch_and_the_lift_line_are_the_librarys() {
    use ringwing::analysis::lift_and_power;
    // Tall enough that the aero group shows without scrolling.
    let mut harness = harness_sized("design3", [1280.0, 2400.0]);
    let before = harness.state().design().clone();
    let line = |design: &ringwing::design::Design| {
        let lin = Linearised::new(design).unwrap();
        let l = lift_and_power(design, &lin).unwrap().unwrap();
        format!(
            "lift {:.2} mN = {:.2} × weight ({:.1} mN)",
            1e3 * l.lift,
            l.lift_to_weight(),
            1e3 * l.weight
        )
    };
    harness.run_steps(2);
    assert!(
        harness.query_by_label_contains(&line(&before)).is_some(),
        "{}",
        line(&before)
    );
    harness.get_by_label("quasi-steady").click();
    harness.run_steps(3);
    let after = harness.state().design().clone();
    assert_eq!(after.aerodynamics.model, DragModel::QuasiSteady);
    let mut expected = before.clone();
    expected.aerodynamics.model = DragModel::QuasiSteady;
    assert_eq!(after, expected, "the drag model only");
    assert!(
        harness.query_by_label_contains(&line(&after)).is_some(),
        "{}",
        line(&after)
    );
    assert_ne!(line(&after), line(&before));
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &before, "one undo step");
}

/// The actuator group's waveform switch makes the drive a pulling solenoid
/// (one undo step), and the results header then names its mean pull and
/// its harmonics as the command line's `drive_text` words them.
#[test]
fn the_waveform_switch_shows_what_the_solenoid_excites() {
    let mut harness = harness_sized("design3", [1280.0, 2400.0]);
    let before = harness.state().design().clone();
    harness.get_by_label("pulling").click();
    harness.run_steps(3);
    let after = harness.state().design().clone();
    let mut expected = before.clone();
    expected.actuator.waveform = ringwing::design::Waveform::Pulling;
    assert_eq!(after, expected, "the waveform only");
    let drive = Linearised::new(&after).unwrap().drive_hz().unwrap();
    let text = ringwing::report::drive_text(
        &after.actuator.signal(),
        after.actuator.force_amplitude,
        Some(drive),
    );
    assert!(text.contains("mean pull 27.00 mN"), "{text}");
    assert!(harness.query_by_label_contains(&text).is_some(), "{text}");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(harness.state().design(), &before, "one undo step");
}

/// The Tolerances section, once opened, draws and solves 200 samples about
/// the design across frames: the finished study is the library's
/// `tolerance_study` of the same design, tolerances, count and seed, sample
/// for sample, and its summary line shows that study's mean and standard
/// deviation.
#[test]
fn the_tolerance_study_is_the_librarys() {
    use ringwing::analysis::{default_tolerances, tolerance_study};
    let mut harness = harness_sized("design3", [1280.0, 2400.0]);
    harness.get_by_label("Tolerances").click();
    wait_until(&mut harness, 3000, "the tolerance study", |app| {
        app.tolerance_study().map(|(s, _)| s.samples.len() as f64)
    });
    let (found, request) = {
        let (study, request) = harness.state().tolerance_study().unwrap();
        (study.clone(), request)
    };
    assert_eq!(request, (200, 1));
    let expected = tolerance_study(
        harness.state().design(),
        &default_tolerances(),
        200,
        1,
        &|| {},
    )
    .unwrap();
    assert_eq!(found, expected);
    harness.run_steps(2);
    let stats = expected.statistics().unwrap();
    let line = format!(
        "flapping {:.2} ± {:.2} Hz",
        stats.mean, stats.standard_deviation
    );
    assert!(harness.query_by_label_contains(&line).is_some(), "{line}");
}

/// A test rig shows on the canvas: each of its two springs a zigzag of
/// eight legs to a ground bar, nine more lines each in the exported
/// picture than in free flight, drawn twice there (the structure and its
/// ghost at rest).
#[test]
fn the_canvas_draws_the_test_rigs_springs() {
    let lines = |rig: bool| {
        let path =
            std::env::temp_dir().join(format!("ringwing-rig-{rig}-{}.svg", std::process::id()));
        let mut harness = harness("design3");
        if rig {
            let mut design = harness.state().design().clone();
            design.suspension.stiffness = 50.0;
            assert!(harness.state_mut().propose(design));
        }
        harness.run_steps(2);
        harness
            .state_mut()
            .answer_dialog(Purpose::ExportSvg, Some(path.clone()));
        harness.run_steps(2);
        let text = std::fs::read_to_string(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        text.matches("<line ").count()
    };
    assert_eq!(lines(true), lines(false) + 2 * 18);
}
