//! The parameter panel: the design's parameters ([`PARAMETERS`]), grouped,
//! in display units (mm, µm, g, N, Hz).
//!
//! [`PARAMETERS`]: crate::design::PARAMETERS

use eframe::egui;

use super::canvas::{End, end_of_mut};
use super::{Command, RingwingApp};
use crate::design::{
    Design, DragModel, Group, Optional, PARAMETERS, Parameter, StrutEnd, UnsetMeans, Waveform,
    parameter,
};

/// Where an unticked "drive at the flapping mode" starts the drive frequency
/// when no flapping frequency has been solved, Hz.
const FALLBACK_DRIVE_HZ: f64 = 20.0;

/// The egui id of each group's grid.
fn grid_id(group: Group) -> &'static str {
    match group {
        Group::Ring => "ring",
        Group::Hinges => "hinges",
        Group::Wings => "wings",
        Group::Struts => "struts",
        Group::Actuator => "actuator",
        Group::Aerodynamics => "aero",
        Group::TestRig => "test rig",
    }
}

/// A value's field: what it is, how it is shown and how the design takes
/// it.
struct Field {
    label: String,
    tooltip: &'static str,
    /// The display unit, and display units per SI unit.
    unit: &'static str,
    scale: f64,
    /// Decimals shown, fixed so that a field reads alike before and after
    /// a drag.
    decimals: usize,
}

/// Decimals that show `reference` (display units) to five significant
/// digits, at most six.
fn decimals_for(reference: f64) -> usize {
    if reference == 0.0 || !reference.is_finite() {
        return 3;
    }
    significant_decimals(reference).min(6)
}

/// Decimals that show `x` to five significant digits (0 for 0).
pub(super) fn significant_decimals(x: f64) -> usize {
    if x == 0.0 || !x.is_finite() {
        return 0;
    }
    (4 - x.abs().log10().floor() as i32).max(0) as usize
}

/// One field's row at `value_si`: its label and its value in display units.
/// A typed value is proposed (one undo step); a dragged value is solved
/// every frame and recorded as one undo step when the drag stops. `set`
/// puts an SI value into a copy of the design.
fn field_ui(
    app: &mut RingwingApp,
    ui: &mut egui::Ui,
    field: &Field,
    value_si: f64,
    set: &dyn Fn(&mut Design, f64),
) {
    let label_response = ui.label(&field.label).on_hover_text(field.tooltip);
    let mut shown = value_si * field.scale;
    let speed = (shown.abs() * 0.005).max(1e-4);
    let response = ui
        .add(
            egui::DragValue::new(&mut shown)
                .speed(speed)
                .fixed_decimals(field.decimals)
                .update_while_editing(false)
                .suffix(format!(" {}", field.unit)),
        )
        .labelled_by(label_response.id)
        .on_hover_text(field.tooltip);
    ui.end_row();
    if response.drag_started() {
        app.commands.push(Command::BeginEdit);
    }
    if response.changed() {
        let mut candidate = app.saved.design.clone();
        set(&mut candidate, shown / field.scale);
        // While dragging a value: re-solve every frame, one undo step.
        app.commands
            .push(if response.dragged() || app.edit.is_some() {
                Command::PreviewEdit(candidate)
            } else {
                Command::Propose(candidate)
            });
    }
    if response.drag_stopped() {
        app.commands.push(Command::EndEdit);
    }
}

/// One parameter's row of the table, at `value_si`, its precision set by
/// what the design was opened with.
fn parameter_ui(app: &mut RingwingApp, ui: &mut egui::Ui, parameter: &Parameter, value_si: f64) {
    let reference = (parameter.get)(app.origin_design()).unwrap_or(value_si) * parameter.scale;
    let field = Field {
        label: parameter.label.to_owned(),
        tooltip: parameter.tooltip,
        unit: parameter.unit,
        scale: parameter.scale,
        decimals: decimals_for(reference),
    };
    field_ui(app, ui, &field, value_si, &|d, v| (parameter.set)(d, v));
}

/// Where things attach, one field each: every wing's hinge on the ring
/// (degrees from the horizontal through the ring's centre) and every strut
/// end (on the ring in degrees, on a wing in mm from its root along the
/// span), as the canvas's handles set them.
fn positions_ui(app: &mut RingwingApp, ui: &mut egui::Ui, design: &Design) {
    egui::CollapsingHeader::new("Positions")
        .default_open(false)
        .show(ui, |ui| {
            egui::Grid::new("positions").num_columns(2).show(ui, |ui| {
                for (i, mount) in design.wings.iter().enumerate() {
                    let field = degrees(
                        format!("wing {i} hinge"),
                        "Where the wing's root sits on the ring",
                    );
                    field_ui(app, ui, &field, mount.ring_angle, &move |d, v| {
                        if let Some(m) = d.wings.get_mut(i) {
                            m.ring_angle = v;
                        }
                    });
                }
                for (k, strut) in design.struts.iter().enumerate() {
                    for (end, at) in [(End::From, &strut.from), (End::To, &strut.to)] {
                        strut_end_ui(app, ui, (k, end), at);
                    }
                }
            });
        });
}

/// A field of a ring angle, in degrees.
fn degrees(label: String, tooltip: &'static str) -> Field {
    Field {
        label,
        tooltip,
        unit: "°",
        scale: 180.0 / std::f64::consts::PI,
        decimals: 3,
    }
}

/// The field of strut `k`'s end `end`, which stands `at`.
fn strut_end_ui(app: &mut RingwingApp, ui: &mut egui::Ui, (k, end): (usize, End), at: &StrutEnd) {
    let end_name = end.key();
    match *at {
        StrutEnd::Ring { angle } => {
            let field = degrees(
                format!("strut {k} {end_name}: ring"),
                "Where the strut's end sits on the ring",
            );
            field_ui(app, ui, &field, angle, &move |d, v| {
                if let Some(StrutEnd::Ring { angle }) = end_of_mut(d, k, end) {
                    *angle = v;
                }
            });
        }
        StrutEnd::Wing { wing, position, .. } => {
            let field = Field {
                label: format!("strut {k} {end_name}: wing {wing}"),
                tooltip: "The strut's lever: its end's distance from the wing's root along the span",
                unit: "mm",
                scale: 1e3,
                decimals: 3,
            };
            field_ui(app, ui, &field, position, &move |d, v| {
                if let Some(StrutEnd::Wing { position, .. }) = end_of_mut(d, k, end) {
                    *position = v;
                }
            });
        }
    }
}

/// The checkbox of an optional parameter, ticked while `design` leaves it
/// unset; unticking it starts the parameter at what it stood for.
fn unset_ui(
    app: &mut RingwingApp,
    ui: &mut egui::Ui,
    design: &Design,
    parameter: &Parameter,
    optional: &Optional,
) {
    let mut unset = (parameter.get)(design).is_none();
    let start = match optional.means {
        UnsetMeans::FlappingFrequency => app.jobs.shown_flapping_hz.unwrap_or(FALLBACK_DRIVE_HZ),
    };
    if ui
        .checkbox(&mut unset, optional.label)
        .on_hover_text(optional.tooltip)
        .changed()
    {
        let mut candidate = design.clone();
        if unset {
            (optional.clear)(&mut candidate);
        } else {
            (parameter.set)(&mut candidate, start);
        }
        app.commands.push(Command::Propose(candidate));
    }
    ui.end_row();
}

/// The parameters, grouped, in mm, µm, g, N, Hz: each group's rows of
/// [`crate::design::PARAMETERS`] in order, an optional one's checkbox
/// before its row, its row only while it is set.
pub fn parameters_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    egui::ScrollArea::vertical().show(ui, |ui| {
        // Every row shows the design as the frame began, even once an
        // earlier row's change has replaced the app's.
        let design = app.saved.design.clone();
        if app.modified() {
            ui.heading(format!("{} (modified)", design.name))
                .on_hover_text(format!(
                    "changed since {} was opened or saved",
                    app.origin()
                ));
        } else {
            ui.heading(&design.name);
        }
        about_ui(app, ui, &design);
        tune_ui(app, ui);
        super::sensitivity_view::sensitivity_ui(app, ui, &design);
        super::map_view::map_ui(app, ui, &design);
        super::tolerance_view::tolerance_ui(app, ui, &design);
        for group in Group::ALL {
            egui::CollapsingHeader::new(group.title())
                .default_open(true)
                .show(ui, |ui| {
                    egui::Grid::new(grid_id(group))
                        .num_columns(2)
                        .show(ui, |ui| {
                            for parameter in group.parameters() {
                                if let Some(optional) = &parameter.optional {
                                    unset_ui(app, ui, &design, parameter, optional);
                                }
                                if let Some(value) = (parameter.get)(&design) {
                                    parameter_ui(app, ui, parameter, value);
                                }
                            }
                            match group {
                                Group::Actuator => waveform_ui(app, ui, &design),
                                Group::Aerodynamics => drag_model_ui(app, ui, &design),
                                _ => {}
                            }
                        });
                });
        }
        positions_ui(app, ui, &design);
    });
}

/// The actuator's waveform: the paper's sine or a solenoid that only pulls
/// (one undo step).
fn waveform_ui(app: &mut RingwingApp, ui: &mut egui::Ui, design: &Design) {
    choice_ui(
        app,
        ui,
        design,
        (
            "waveform",
            "The actuator force's waveform over a drive period",
        ),
        &[
            (
                Waveform::Sine,
                "sine",
                "The paper's force pair F₀ sin 2πft, pushing and pulling",
            ),
            (
                Waveform::Pulling,
                "pulling",
                "A solenoid, which only pulls: F ∝ i² with i = I₀ + I₁ sin 2πft, F₀ the peak \
                 pull; without a bias it pulls at twice the current's frequency",
            ),
        ],
        |d| d.actuator.waveform,
        |d, w| d.actuator.waveform = w,
    );
}

/// A row of mutually exclusive choices for one of the design's settings
/// (`label` with its hover text; each choice with its label and hover
/// text); a click proposes the design with it (one undo step).
fn choice_ui<T: Copy + PartialEq>(
    app: &mut RingwingApp,
    ui: &mut egui::Ui,
    design: &Design,
    (label, hover): (&str, &str),
    choices: &[(T, &str, &str)],
    get: impl Fn(&Design) -> T,
    set: impl Fn(&mut Design, T),
) {
    ui.label(label).on_hover_text(hover);
    ui.horizontal(|ui| {
        for &(value, text, hover) in choices {
            let selected = get(design) == value;
            if ui
                .selectable_label(selected, text)
                .on_hover_text(hover)
                .clicked()
                && !selected
            {
                let mut candidate = design.clone();
                set(&mut candidate, value);
                app.commands.push(Command::Propose(candidate));
            }
        }
    });
    ui.end_row();
}

/// The drag the wings feel: the paper's viscous damper or the quasi-steady
/// blade-element drag (one undo step).
fn drag_model_ui(app: &mut RingwingApp, ui: &mut egui::Ui, design: &Design) {
    choice_ui(
        app,
        ui,
        design,
        (
            "drag model",
            "Which drag acts on the wings in every analysis; the lift and power are \
             quasi-steady either way",
        ),
        &[
            (
                DragModel::Viscous,
                "viscous",
                "The paper's viscous damper c at each wing's centre of pressure",
            ),
            (
                DragModel::QuasiSteady,
                "quasi-steady",
                "Translational drag of Sane & Dickinson (2001) on a rectangular wing at the \
                 angle of attack: a quadratic damper in the start-up, its equivalent linear \
                 damping at the steady amplitude in the linear analyses",
            ),
        ],
        |d| d.aerodynamics.model,
        |d, m| d.aerodynamics.model = m,
    );
}

/// The design's own name and description, as saved in its file: each an
/// edit (one undo step) when its field loses focus, so that a design saved
/// from a preset need not keep the preset's.
fn about_ui(app: &mut RingwingApp, ui: &mut egui::Ui, design: &Design) {
    egui::CollapsingHeader::new("About this design")
        .id_salt("about")
        .show(ui, |ui| {
            text_field(app, ui, "name", &design.name, false, |d, t| d.name = t);
            text_field(app, ui, "description", &design.description, true, |d, t| {
                d.description = t
            });
        });
}

/// A text field for `value` under `label`: the text typed is kept while
/// the field has focus and proposed through `set` when it loses it.
fn text_field(
    app: &mut RingwingApp,
    ui: &mut egui::Ui,
    label: &str,
    value: &str,
    multiline: bool,
    set: fn(&mut Design, String),
) {
    let id = egui::Id::unique(("ringwing about", label));
    let mut text = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| value.to_owned());
    let title = ui.label(label);
    let edit = if multiline {
        egui::TextEdit::multiline(&mut text).desired_rows(4)
    } else {
        egui::TextEdit::singleline(&mut text)
    };
    let response = ui
        .add(edit.desired_width(f32::INFINITY))
        .labelled_by(title.id);
    if response.has_focus() {
        ui.data_mut(|d| d.insert_temp(id, text));
    } else {
        ui.data_mut(|d| d.remove::<String>(id));
        if response.lost_focus() && text != value {
            let mut candidate = app.saved.design.clone();
            set(&mut candidate, text);
            app.commands.push(Command::Propose(candidate));
        }
    }
}

/// The Tune row: the parameter to vary, the flapping frequency wanted (Hz)
/// and the button that asks for the value between them.
fn tune_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    egui::CollapsingHeader::new("Tune")
        .default_open(true)
        .show(ui, |ui| {
            egui::Grid::new("tune").num_columns(2).show(ui, |ui| {
                let vary = ui
                    .label("vary")
                    .on_hover_text("The parameter the tuning sets");
                let chosen = parameter(app.view.tune.key);
                let title =
                    |p: &Parameter| format!("{} {}", p.group.title().to_lowercase(), p.label);
                egui::ComboBox::from_id_salt("tune key")
                    .selected_text(chosen.map_or_else(String::new, title))
                    .show_ui(ui, |ui| {
                        for p in PARAMETERS.iter().filter(|p| p.optional.is_none()) {
                            ui.selectable_value(&mut app.view.tune.key, p.key, title(p))
                                .on_hover_text(p.tooltip);
                        }
                    })
                    .response
                    .labelled_by(vary.id);
                ui.end_row();
                let label = ui
                    .label("flapping at")
                    .on_hover_text("The PRB flapping frequency wanted");
                let mut target = app
                    .view
                    .tune
                    .target_hz
                    .or(app.jobs.shown_flapping_hz)
                    .unwrap_or(FALLBACK_DRIVE_HZ);
                let field = ui
                    .add(
                        egui::DragValue::new(&mut target)
                            .speed(0.01)
                            .range(0.01..=1e5)
                            .max_decimals(3)
                            .suffix(" Hz"),
                    )
                    .labelled_by(label.id);
                if field.changed() {
                    app.view.tune.target_hz = Some(target);
                }
                ui.end_row();
                ui.label("");
                let button = ui.button("Tune").on_hover_text(
                    "Set the parameter so that the flapping mode sits at the target",
                );
                app.layout.controls.push(("tune", button.rect));
                if button.clicked() {
                    app.commands.push(Command::Tune {
                        key: app.view.tune.key,
                        target_hz: target,
                    });
                }
                ui.end_row();
            });
        });
}
