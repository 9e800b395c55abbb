//! The top bar: the preset picker, undo and redo, symmetry, the theme,
//! the files and the status line.

use eframe::egui;

use super::theme::Palette;
use super::{Command, RingwingApp};
use crate::design::{PRESET_NAMES, preset};

/// Width of the design picker, points.
const PICKER_WIDTH: f32 = 120.0;

/// Preset picker, history, symmetry, theme, files and the last message.
pub fn top_bar_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    egui::Panel::top("top bar").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.strong("ringwing");
            let mut chosen = None;
            let label = ui.label("design");
            // A fixed width (a long file name is cut short), so that the
            // bar's buttons stay where they are.
            ui.scope(|ui| {
                ui.set_max_width(PICKER_WIDTH);
                egui::ComboBox::from_id_salt("design picker")
                    .width(PICKER_WIDTH)
                    .truncate()
                    .selected_text(app.origin().to_owned())
                    .show_ui(ui, |ui| {
                        for name in PRESET_NAMES {
                            let title = preset(name).map(|d| d.name).unwrap_or_default();
                            if ui
                                .selectable_label(
                                    app.saved.preset == name,
                                    format!("{name}: {title}"),
                                )
                                .clicked()
                            {
                                chosen = Some(name);
                            }
                        }
                    })
                    .response
                    .labelled_by(label.id)
                    .on_hover_text(format!("{}: open one of the shipped designs", app.origin()));
            });
            if let Some(name) = chosen {
                app.commands.push(Command::OpenPreset(name.to_owned()));
            }
            if ui
                .add_enabled(app.history.can_undo(), egui::Button::new("Undo"))
                .on_hover_text("Undo the last edit (Ctrl+Z)")
                .clicked()
            {
                app.commands.push(Command::Undo);
            }
            if ui
                .add_enabled(app.history.can_redo(), egui::Button::new("Redo"))
                .on_hover_text("Redo (Ctrl+Shift+Z)")
                .clicked()
            {
                app.commands.push(Command::Redo);
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to the preset this design started from")
                .clicked()
            {
                app.commands
                    .push(Command::OpenPreset(app.saved.preset.clone()));
            }
            app.layout.controls.clear();
            let mut symmetric = app.saved.symmetric;
            let checkbox = ui
                .checkbox(&mut symmetric, "symmetric")
                .on_hover_text("Dragging one wing, hinge or strut end moves its mirror images too");
            if checkbox.changed() {
                app.commands.push(Command::SetSymmetric(symmetric));
            }
            app.layout.controls.push(("symmetric", checkbox.rect));
            theme_ui(ui);
            super::files::files_ui(app, ui);
            let check = ui.button("Check").on_hover_text(
                "Check the design: stresses over the steady cycle and the start-up, strut \
                 buckling, clearances, the PRB model's validity and the mass (listed under the \
                 results, failing parts marked on the canvas)",
            );
            app.layout.controls.push(("check", check.rect));
            if check.clicked() {
                app.commands.push(Command::RunChecks);
            }
        });
        // Always one status line, so that a message does not shift the canvas.
        match (&app.message, &app.notice) {
            (Some(m), _) => ui.colored_label(
                Palette::for_visuals(ui.visuals()).refused,
                format!("refused: {m}"),
            ),
            (None, Some(n)) => ui.label(n.as_str()),
            (None, None) => ui.weak("drag the handles on the canvas, or type values on the left"),
        };
    });
}

/// Light and dark themes.
fn theme_ui(ui: &mut egui::Ui) {
    let dark = ui.visuals().dark_mode;
    if ui
        .selectable_label(!dark, "Light")
        .on_hover_text("Light theme")
        .clicked()
    {
        ui.ctx().set_theme(egui::Theme::Light);
    }
    if ui
        .selectable_label(dark, "Dark")
        .on_hover_text("Dark theme")
        .clicked()
    {
        ui.ctx().set_theme(egui::Theme::Dark);
    }
}
