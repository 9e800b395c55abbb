//! The results panel: the model switch, the flapping frequency, the
//! animation controls, the frequency response and start-up plots, the mode
//! table, the paper's Table 1 and the design checks.

use eframe::egui::{self, RichText};
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

use super::fe_check;
use super::fe_view::{self, FeState, ModelView, StartUpState};
use super::theme::{self, Palette};
use super::{Command, Motion, RingwingApp};
use crate::analysis::{FrequencyResponse, ModeSummary, START_UP_SECONDS, StartUp as _, Verdict};
use crate::design::{Difference, PrbModel, differences, parameter};
use crate::report::{limit_text, value_text};

/// The paper's Table 1: (preset, FE frequency Hz, test frequency Hz).
const TABLE_1: [(&str, f64, f64); 3] = [
    ("design2", 22.58, 26.0),
    ("design3", 21.88, 28.0),
    ("design4", 26.26, 24.0),
];

/// Summary, animation controls, plots, mode table and Table 1.
pub fn results_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    egui::ScrollArea::vertical().show(ui, |ui| {
        ui.horizontal(|ui| {
            ui.label("model");
            let shown = app.view.model_view;
            let prb_model = app.saved.design.options.prb_model;
            let choices = [
                (
                    "model prb",
                    "PRB",
                    Some(PrbModel::Attached),
                    "The pseudo-rigid-body model that sees where hinges and struts attach \
                     (the ring condensed onto its attachment points, flexures as beams), \
                     re-solved on every change",
                ),
                (
                    "model paper",
                    "paper PRB",
                    Some(PrbModel::TwoHalves),
                    "The paper's pseudo-rigid-body model: two rigid ring halves, flexures as \
                     pins at the ring (the presets' Table 1 calibration), re-solved on every \
                     change",
                ),
                (
                    "model fe",
                    "FE beams",
                    None,
                    "The beam finite-element model of the same design (real flexures, the \
                     ring's own modes), solved in the background",
                ),
            ];
            for (name, label, model, hover) in choices {
                let selected = match model {
                    Some(m) => shown == ModelView::Prb && prb_model == m,
                    None => shown == ModelView::Fe,
                };
                let response = ui.selectable_label(selected, label).on_hover_text(hover);
                app.layout.controls.push((name, response.rect));
                if response.clicked() && !selected {
                    app.commands.push(match model {
                        Some(m) if m != prb_model => Command::SetPrbModel(m),
                        Some(_) => Command::SetModel(ModelView::Prb),
                        None => Command::SetModel(ModelView::Fe),
                    });
                }
            }
        });
        if let Some(results) = ModelResults::of(app, ui) {
            model_results_ui(app, ui, &results);
        }
        ui.separator();
        table_1_ui(app, ui);
        ui.separator();
        checks_ui(app, ui);
    });
}

/// The design checks (the top bar's Check button runs them, and they
/// scroll into view): the count of each verdict and one row per check,
/// those that warn or fail first and the passing ones folded, in MPa, mm,
/// %, g; marked stale once the design has changed since they ran.
fn checks_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    let heading = ui.strong("Design checks");
    if std::mem::take(&mut app.view.reveal_checks) {
        heading.scroll_to_me(Some(egui::Align::TOP));
    }
    let palette = Palette::for_visuals(ui.visuals());
    match app.checks() {
        None => {
            ui.weak("press Check above to check the design");
        }
        Some((Err(e), _)) => {
            ui.colored_label(palette.refused, format!("the checks did not run: {e}"));
        }
        Some((Ok(checks), current)) => {
            if !current {
                ui.colored_label(palette.refused, "stale: the design changed; press Check");
            }
            ui.label(format!(
                "{} checks at {:.2} Hz: {} pass, {} warn, {} fail",
                checks.checks.len(),
                checks.drive_frequency_hz,
                checks.count(Verdict::Pass),
                checks.count(Verdict::Warn),
                checks.count(Verdict::Fail)
            ));
            let row = |ui: &mut egui::Ui, check: &crate::analysis::Check| {
                let (text, color) = match check.verdict {
                    Verdict::Pass => ("pass", ui.visuals().weak_text_color()),
                    Verdict::Warn => ("warn", theme::stress_color(0.9)),
                    Verdict::Fail => ("FAIL", palette.refused),
                };
                ui.horizontal_wrapped(|ui| {
                    ui.colored_label(color, text);
                    ui.label(format!(
                        "{}: {}, {} {}",
                        check.part,
                        check.rule.title(),
                        value_text(check),
                        limit_text(check)
                    ));
                });
            };
            let (flagged, passing): (Vec<_>, Vec<_>) = checks
                .worst_first()
                .into_iter()
                .partition(|c| c.verdict != Verdict::Pass);
            for check in flagged {
                row(ui, check);
            }
            egui::CollapsingHeader::new(format!("{} passing", passing.len()))
                .id_salt("passing checks")
                .show(ui, |ui| {
                    for check in passing {
                        row(ui, check);
                    }
                });
        }
    }
}

/// What the results view shows of the model shown, whichever it is.
struct ModelResults {
    /// The model: its name's prefix before the heading ("" or "FE ").
    model: ModelView,
    flapping_hz: f64,
    solve_time: std::time::Duration,
    /// A line under the heading: the drive, or the mesh's size.
    details: String,
    response: Option<FrequencyResponse>,
    /// Frequencies marked on the response plot: (name, Hz).
    marks: Vec<(&'static str, f64)>,
    modes: Vec<ModeSummary>,
    /// Whether they are of a design before the one shown (the beam model
    /// while an edit is under way, re-solved once it settles).
    stale: bool,
}

impl ModelResults {
    /// The results of the model shown, or `None` (saying why in `ui`) while
    /// there are none: the beam model not solved yet, or failed.
    fn of(app: &RingwingApp, ui: &mut egui::Ui) -> Option<ModelResults> {
        if app.view.model_view == ModelView::Prb {
            let Some(solved) = &app.jobs.solved else {
                ui.label("no solution");
                return None;
            };
            let response = &solved.analysis.response;
            let mut marks = Vec::new();
            if let Some(peak) = &response.peak {
                marks.push(("flapping peak", peak.frequency_hz));
            }
            marks.push(("drive", solved.analysis.drive_hz));
            return Some(ModelResults {
                model: ModelView::Prb,
                flapping_hz: app.jobs.shown_flapping_hz.unwrap_or(0.0),
                solve_time: solved.solve_time,
                details: match &solved.lin.mechanism.actuator {
                    Some(a) if a.signal.waveform == crate::design::Waveform::Pulling => format!(
                        "drive frequency {:.2} Hz: {}",
                        solved.analysis.drive_hz,
                        crate::report::drive_text(
                            &a.signal,
                            a.force_amplitude,
                            Some(solved.analysis.drive_hz)
                        )
                    ),
                    _ => format!("drive frequency {:.2} Hz", solved.analysis.drive_hz),
                },
                response: Some(response.clone()),
                marks,
                modes: solved
                    .analysis
                    .modal
                    .modes
                    .iter()
                    .map(ModeSummary::from)
                    .collect(),
                stale: false,
            });
        }
        match &app.jobs.fe {
            FeState::Idle => {
                ui.label("the beam model is solved when shown");
                None
            }
            FeState::Running(job) => {
                ui.horizontal(|ui| {
                    ui.spinner();
                    ui.label(format!(
                        "solving the beam model: {} ({:.1} s)",
                        job.stage(),
                        job.elapsed_secs()
                    ));
                });
                None
            }
            FeState::Failed(e) => {
                ui.colored_label(
                    Palette::for_visuals(ui.visuals()).refused,
                    format!("the beam model failed: {e}"),
                );
                None
            }
            FeState::Done(result) => {
                let modal = &result.modal;
                let frame = &modal.model.frame;
                Some(ModelResults {
                    model: ModelView::Fe,
                    flapping_hz: modal.flapping_frequency_hz().unwrap_or(0.0),
                    solve_time: result.solve_time,
                    details: format!(
                        "beam model: {} nodes, {} beams",
                        frame.nodes.len(),
                        frame.beams.len()
                    ),
                    response: result.response.clone(),
                    marks: Vec::new(),
                    modes: modal
                        .modes
                        .iter()
                        .take(FE_MODES_SHOWN)
                        .map(ModeSummary::from)
                        .collect(),
                    stale: app.fe_flapping_hz().is_none(),
                })
            }
        }
    }
}

/// One model's results: its flapping frequency, the response's peak, Q
/// and amplification, the frequency response, its start-up and its mode
/// table (click a mode to animate it).
fn model_results_ui(app: &mut RingwingApp, ui: &mut egui::Ui, results: &ModelResults) {
    let (prefix, table, modes_label) = match results.model {
        ModelView::Prb => ("", "modes", "modes (click to animate)"),
        ModelView::Fe => ("FE ", "FE modes", "FE modes (click to animate the mesh)"),
    };
    ui.heading(format!(
        "{prefix}flapping frequency {:.2} Hz",
        results.flapping_hz
    ))
    .on_hover_text(format!(
        "solved in {:.0} ms",
        results.solve_time.as_secs_f64() * 1e3
    ));
    if results.model == ModelView::Prb {
        ui.label(fe_check::summary(
            app.current_fe_check(),
            results.flapping_hz,
        ))
        .on_hover_text(
            "The beam finite-element model's flapping frequency of this design, solved \
                 in the background once an edit settles, and how far the PRB model is from it",
        );
    }
    if results.stale {
        ui.colored_label(
            Palette::for_visuals(ui.visuals()).refused,
            "stale: of the design before this edit; the beam model is solved again once it settles",
        );
    }
    ui.label(&results.details);
    if results.model == ModelView::Prb {
        lift_ui(app, ui);
    }
    if let Some(response) = &results.response {
        response_summary_ui(ui, response);
    }
    ui.separator();
    if results.model == ModelView::Prb {
        compare_ui(app, ui);
        ui.separator();
        motion_ui(app, ui);
        ui.separator();
    }
    if let Some(response) = &results.response {
        ui.label(format!(
            "{prefix}frequency response: wing-root rotation amplitude"
        ));
        let line = match results.model {
            ModelView::Prb => "wing-root rotation",
            ModelView::Fe => "wing-root rotation (FE)",
        };
        let reference = app
            .reference()
            .filter(|_| results.model == ModelView::Prb)
            .map(|r| &r.response);
        response_plot_ui(
            ui,
            &table_id(prefix, "frequency response"),
            line,
            response,
            reference,
            &results.marks,
        );
    }
    match results.model {
        ModelView::Prb => prb_start_up_ui(app, ui),
        ModelView::Fe => fe_start_up_state_ui(app, ui),
    }
    ui.separator();
    ui.label(modes_label);
    if let Some(i) = mode_table_ui(ui, table, &results.modes, app.view.motion) {
        app.commands.push(Command::SetMotion(Motion::Mode(i)));
    }
}

/// The wings' quasi-steady lift against the vehicle's weight and the
/// aerodynamic power against the actuator's, in the PRB model's steady
/// cycle (mN, mW).
fn lift_ui(app: &RingwingApp, ui: &mut egui::Ui) {
    let Some(solved) = &app.jobs.solved else {
        return;
    };
    let lift = solved.lift.get_or_init(|| {
        solved.steady_cycle().and_then(|cycle| {
            crate::analysis::lift_and_power_in(&app.saved.design, &solved.lin, cycle).ok()
        })
    });
    if let Some(l) = lift {
        let color = if l.lift_to_weight() >= 1.0 {
            ui.visuals().text_color()
        } else {
            Palette::for_visuals(ui.visuals()).refused
        };
        ui.colored_label(
            color,
            format!(
                "lift {:.2} mN = {:.2} × weight ({:.1} mN); aero {:.2} mW, actuator {:.2} mW",
                1e3 * l.lift,
                l.lift_to_weight(),
                1e3 * l.weight,
                1e3 * l.aerodynamic_power,
                1e3 * l.actuator_power
            ),
        )
        .on_hover_text(format!(
            "Quasi-steady (Sane & Dickinson) at {:.0}° angle of attack, C_L {:.2}: the \
             cycle-averaged lift ¼ρC_L I₂Φ₀²ω² of all wings at their steady amplitude, and the \
             blade-element drag power, beside the actuator's mean power in the same cycle",
            l.angle_of_attack.to_degrees(),
            l.lift_coefficient
        ));
    }
}

/// The id of a model's plot or table: `name`, after the model's prefix.
fn table_id(prefix: &str, name: &str) -> String {
    format!("{prefix}{name}")
}

fn motion_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        let mut motion = app.view.motion;
        ui.selectable_value(&mut motion, Motion::Forced, "forced response")
            .on_hover_text("Steady response at the drive frequency");
        ui.selectable_value(&mut motion, Motion::StartUp, "start-up")
            .on_hover_text("Replay the start-up transient from rest");
        if motion != app.view.motion {
            app.commands.push(Command::SetMotion(motion));
        }
        let play = if app.view.playing { "Pause" } else { "Play" };
        if ui
            .button(play)
            .on_hover_text("Play or pause the animation")
            .clicked()
        {
            app.commands.push(Command::SetPlaying(!app.view.playing));
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label("slow motion ×");
        ui.add(egui::Slider::new(&mut app.saved.slow_motion, 1.0..=500.0).logarithmic(true))
            .labelled_by(label.id)
            .on_hover_text("Simulated time runs this many times slower than real time");
    });
    ui.horizontal(|ui| {
        let label = ui.label("displacement ×");
        ui.add(egui::Slider::new(&mut app.view.exaggeration, 1.0..=20.0))
            .labelled_by(label.id)
            .on_hover_text("Exaggerate displacements from rest (1 is true scale)");
    });
}

/// The PRB model's start-up: wing-root rotation over time (the paper's
/// Fig. 9), or why it stopped.
fn prb_start_up_ui(app: &RingwingApp, ui: &mut egui::Ui) {
    ui.label(format!(
        "start-up: wing-root rotation over the first {START_UP_SECONDS} s (the paper's Fig. 9)"
    ));
    let samples = app
        .jobs
        .start_up
        .as_ref()
        .map(|j| j.rotations())
        .unwrap_or_default();
    if let Some(e) = app.jobs.start_up.as_ref().and_then(|j| j.failure.as_ref()) {
        ui.colored_label(Palette::for_visuals(ui.visuals()).refused, e);
    }
    let reference_color = Palette::for_visuals(ui.visuals()).reference;
    Plot::new("start-up")
        .height(160.0)
        .x_axis_label("time (s)")
        .y_axis_label("rotation (rad)")
        .allow_scroll(false)
        .show(ui, |plot| {
            if let Some(reference) = app.reference().filter(|r| !r.start_up.is_empty()) {
                plot.line(
                    Line::new("reference", PlotPoints::from(reference.start_up.clone()))
                        .color(reference_color),
                );
            }
            plot.line(Line::new("wing-root rotation", PlotPoints::from(samples)));
        });
    if let Some(job) = &app.jobs.start_up {
        ui.label(format!("at {:.2} Hz", job.run.drive_hz()));
    }
}

/// Pin the design as the reference or clear it; with one pinned, its name
/// and flapping frequency and every value in which the design now differs
/// from it, in the panel's units.
fn compare_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        let (name, label, hover, command) = match app.reference() {
            None => (
                "pin reference",
                "Pin as reference",
                "Keep this design to compare edits with: drawn under the design on the \
                 canvas, its curves in the plots, and the values that differ listed here",
                Command::PinReference,
            ),
            Some(_) => (
                "clear reference",
                "Clear reference",
                "Stop comparing with the pinned design",
                Command::ClearReference,
            ),
        };
        let button = ui.button(label).on_hover_text(hover);
        app.layout.controls.push((name, button.rect));
        if button.clicked() {
            app.commands.push(command);
        }
        if let Some(reference) = app.reference() {
            let f = reference
                .flapping_hz
                .map_or_else(String::new, |f| format!(", flapping {f:.2} Hz"));
            ui.colored_label(
                Palette::for_visuals(ui.visuals()).reference,
                format!("reference: {}{f}", reference.label),
            );
        }
    });
    let Some(reference) = app.reference() else {
        return;
    };
    let changed: Vec<Difference> = differences(&reference.design, app.design())
        .into_iter()
        .filter(|d| d.key != "description")
        .collect();
    egui::CollapsingHeader::new(match changed.len() {
        0 => "no value differs from the reference".to_owned(),
        1 => "1 value differs from the reference".to_owned(),
        n => format!("{n} values differ from the reference"),
    })
    .id_salt("differences")
    .default_open(true)
    .show(ui, |ui| {
        for d in &changed {
            ui.label(difference_text(d));
        }
    });
}

/// One difference as "key: reference X, now Y", numbers in the panel's unit
/// (angles in degrees, positions in mm).
fn difference_text(d: &Difference) -> String {
    let shown = |v: &Option<serde_json::Value>| match v {
        None => "none".to_owned(),
        Some(serde_json::Value::Number(n)) => n
            .as_f64()
            .map_or_else(|| n.to_string(), |x| number_text(&d.key, x)),
        Some(serde_json::Value::String(s)) => s.clone(),
        Some(other) => other.to_string(),
    };
    format!(
        "{}: reference {}, now {}",
        d.key,
        shown(&d.first),
        shown(&d.second)
    )
}

/// A value at `key` in its display unit: the parameter table's where it has
/// the key, degrees for angles, mm for positions along a wing.
fn number_text(key: &str, x: f64) -> String {
    let last = key.rsplit('.').next().unwrap_or(key);
    let (value, unit) = match parameter(key) {
        Some(p) => (x * p.scale, p.unit),
        None if last.contains("angle") => (x.to_degrees(), "°"),
        None if matches!(last, "position" | "offset") => (x * 1e3, "mm"),
        None => (x, ""),
    };
    let decimals = super::parameters::significant_decimals(value);
    let space = if unit.is_empty() || unit == "°" {
        ""
    } else {
        " "
    };
    format!("{value:.decimals$}{space}{unit}")
}

/// A frequency response's peak, quality factor and amplification, as
/// both models' results show them.
fn response_summary_ui(ui: &mut egui::Ui, response: &FrequencyResponse) {
    if let Some(peak) = &response.peak {
        ui.label(format!(
            "response peak {:.2} Hz, Q {}, amplification {:.1}",
            peak.frequency_hz,
            peak.quality_factor
                .map_or("—".to_owned(), |q| format!("{q:.2}")),
            peak.amplification
        ));
    }
}

/// A frequency response's wing-root rotation amplitude over frequency,
/// with vertical `marks` (name, Hz), and a legend where there are marks.
fn response_plot_ui(
    ui: &mut egui::Ui,
    id: &str,
    line: &str,
    response: &FrequencyResponse,
    reference: Option<&FrequencyResponse>,
    marks: &[(&str, f64)],
) {
    let points = |response: &FrequencyResponse| -> Vec<[f64; 2]> {
        response
            .points
            .iter()
            .map(|p| [p.frequency_hz, p.wing_root_rotation_amplitude.to_degrees()])
            .collect()
    };
    let mut plot = Plot::new(id)
        .height(160.0)
        .x_axis_label("frequency (Hz)")
        .y_axis_label("rotation (deg)")
        .allow_scroll(false);
    if !marks.is_empty() || reference.is_some() {
        plot = plot.legend(Legend::default());
    }
    let palette = Palette::for_visuals(ui.visuals());
    plot.show(ui, |plot| {
        if let Some(reference) = reference {
            plot.line(
                Line::new("reference", PlotPoints::from(points(reference)))
                    .color(palette.reference),
            );
        }
        plot.line(Line::new(line, PlotPoints::from(points(response))));
        for &(name, f) in marks {
            plot.vline(VLine::new(name, f));
        }
    });
}

/// A mode table (with the wing-rotation share where the rows have it);
/// returns the mode clicked.
fn mode_table_ui(
    ui: &mut egui::Ui,
    id: &str,
    rows: &[ModeSummary],
    motion: Motion,
) -> Option<usize> {
    let mut chosen = None;
    let wing = rows.iter().any(|r| r.wing_rotation_share.is_some());
    egui::Grid::new(id)
        .striped(true)
        .num_columns(if wing { 5 } else { 4 })
        .show(ui, |ui| {
            ui.strong("#");
            ui.strong("frequency (Hz)");
            ui.strong("kind");
            ui.strong("actuator share")
                .on_hover_text("The actuator's participation in the mode: in the PRB model its share of (φᵀf)², in the beam model its share of the static stroke");
            if wing {
                ui.strong("wing share")
                    .on_hover_text("The mode's share of the first wing's static root rotation under the actuator: where the actuator turns that wing, the beam model's flapping mode has the largest");
            }
            ui.end_row();
            for (i, row) in rows.iter().enumerate() {
                // Round-off shares print as 0, not −0.0.
                let percent = |x: f64| format!("{:.1} %", 100.0 * x + 0.0);
                let mut cells = vec![
                    format!("{}", i + 1),
                    format!("{:.3}", row.frequency_hz),
                    row.kind.name().to_owned(),
                    percent(row.actuator_participation),
                ];
                if let Some(w) = row.wing_rotation_share {
                    cells.push(percent(if w.abs() < 5e-4 { 0.0 } else { w }));
                }
                // Every cell of a row selects its mode, and the row shows
                // selected whole.
                let selected = motion == Motion::Mode(i);
                for text in cells {
                    if ui
                        .selectable_label(selected, text)
                        .on_hover_text("Animate this mode shape")
                        .clicked()
                    {
                        chosen = Some(i);
                    }
                }
                ui.end_row();
            }
        });
    chosen
}

fn table_1_ui(app: &RingwingApp, ui: &mut egui::Ui) {
    ui.label("the paper's Table 1 beside this design: flapping eigenfrequency (Hz)");
    let ours = |value: Option<f64>| {
        value.map_or(RichText::new("—"), |f| {
            RichText::new(format!("{f:.2}")).strong()
        })
    };
    egui::Grid::new("table 1")
        .striped(true)
        .num_columns(5)
        .show(ui, |ui| {
            ui.strong("design");
            ui.strong("paper FE");
            ui.strong("paper test");
            ui.strong("this PRB");
            ui.strong("this FE");
            ui.end_row();
            for (name, fe, test) in TABLE_1 {
                ui.label(name);
                ui.label(format!("{fe:.2}"));
                ui.label(format!("{test:.0}"));
                let this = app.saved.preset == name;
                ui.label(ours(app.jobs.shown_flapping_hz.filter(|_| this)));
                ui.label(ours(app.fe_flapping_hz().filter(|_| this)));
                ui.end_row();
            }
        });
}

/// The beam model's start-up: its progress, or it beside the PRB model's
/// (see [`fe_start_up_ui`]), or why it did not run.
fn fe_start_up_state_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    let FeState::Done(result) = &app.jobs.fe else {
        return;
    };
    let mut shape = None;
    match &result.start_up {
        StartUpState::Running(job) => {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label(format!(
                    "the beam model's start-up: {:.0} %",
                    100.0 * job.progress()
                ));
            });
        }
        StartUpState::Done(record) => shape = fe_start_up_ui(app, record, ui),
        StartUpState::Refused(e) => {
            ui.colored_label(
                Palette::for_visuals(ui.visuals()).refused,
                format!("no start-up of the beam model: {e}"),
            );
        }
    }
    if let Some(peak) = shape {
        app.commands.push(Command::ShowFeStartUp { peak });
    }
}

/// The beam model's start-up beside the PRB model's: wing-root rotation
/// over time, the largest of each, and the choice of replaying it or showing
/// its largest amplitude on the canvas (returns `Some(peak)` when one is
/// chosen).
fn fe_start_up_ui(
    app: &RingwingApp,
    record: &fe_view::FeStartUpRecord,
    ui: &mut egui::Ui,
) -> Option<bool> {
    ui.label(format!(
        "FE start-up at {:.2} Hz: wing-root rotation over the first {} s (the paper's Fig. 9)",
        record.drive_hz,
        fe_view::FE_START_UP_SECONDS
    ));
    if let Some(e) = &record.failure {
        ui.colored_label(
            Palette::for_visuals(ui.visuals()).refused,
            format!(
                "stopped at {:.3} s: {e}",
                record.samples.last().map_or(0.0, |s| s[0])
            ),
        );
    }
    let prb = app
        .jobs
        .start_up
        .as_ref()
        .map(|j| (j.rotations(), j.run.drive_hz(), j.run.largest_rotation()))
        .unwrap_or_default();
    let prb_largest = prb.2;
    Plot::new("FE start-up")
        .height(160.0)
        .x_axis_label("time (s)")
        .y_axis_label("rotation (rad)")
        .legend(Legend::default())
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.line(Line::new("FE", PlotPoints::from(record.samples.clone())));
            plot.line(Line::new(
                format!("PRB at {:.2} Hz", prb.1),
                PlotPoints::from(prb.0),
            ));
        });
    ui.label(format!(
        "largest wing-root rotation: FE {:.1}°, PRB {:.1}°",
        record.largest_rotation().to_degrees(),
        prb_largest.to_degrees()
    ));
    let showing = app.view.motion == Motion::StartUp;
    let mut choice = None;
    ui.horizontal(|ui| {
        if ui
            .selectable_label(showing && !app.view.fe_peak, "replay start-up")
            .on_hover_text("Replay the beam model's start-up on the canvas")
            .clicked()
        {
            choice = Some(false);
        }
        if ui
            .selectable_label(showing && app.view.fe_peak, "largest amplitude")
            .on_hover_text(
                "The deformed shape at the largest wing-root rotation (the paper's Fig. 8)",
            )
            .clicked()
        {
            choice = Some(true);
        }
    });
    choice
}

/// FE modes listed in the table (the rest are far above the flapping mode).
const FE_MODES_SHOWN: usize = 16;
