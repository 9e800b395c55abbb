//! The canvas: the structure to scale drawn by the project's renderer, its
//! animation, the scale bar, the captions, the parts the design checks
//! mark and the handles.

use eframe::egui::{self, Align2, FontId};

use super::canvas::{self, CheckMark, Handle};
use super::fe_view::{self, ModelView};
use super::recorder::frame_at;
use super::theme::{self, Palette};
use super::{Command, Drag, Motion, RingwingApp};
use crate::analysis::Verdict;
use crate::design::Design;
use crate::render::{self, Scene};

/// The canvas: the structure to scale, its animation and the handles.
pub fn canvas_ui(app: &mut RingwingApp, ui: &mut egui::Ui) {
    let rect = ui.available_rect_before_wrap();
    let palette = Palette::for_visuals(ui.visuals());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, palette.background);
    let design = app.saved.design.clone();
    let view = zoom_and_pan(app, ui, &design, rect);
    let mut scene = Scene::default();
    let fe = app
        .fe_flapping_hz()
        .and(app.jobs.fe.result())
        .filter(|_| app.view.model_view == ModelView::Fe);
    let mut fe_label = None;
    if let Some(result) = fe {
        let record = result
            .start_up_record()
            .filter(|r| app.view.motion == Motion::StartUp && !r.frames.is_empty());
        if let Some(record) = record {
            let shape = if app.view.fe_peak {
                &record.peak[..]
            } else {
                frame_at(
                    &record.frames,
                    record.frame_interval_secs,
                    app.view.sim_time_secs,
                )
                .unwrap_or(&record.peak[..])
            };
            fe_view::start_up_scene(result, shape, app.view.exaggeration, &palette, &mut scene);
            fe_label = Some(if app.view.fe_peak {
                format!(
                    "beam model, start-up at its largest wing-root rotation (t = {:.3} s; the paper's Fig. 8)",
                    record.peak_time_secs
                )
            } else {
                "beam model, start-up replayed".to_owned()
            });
        } else {
            // The beam model in a mode: the chosen one, else the flapping
            // mode.
            let mode = match app.view.motion {
                Motion::Mode(i) => i,
                _ => result.modal.flapping.unwrap_or(0),
            };
            let f = result
                .modal
                .modes
                .get(mode)
                .map_or(1.0, |m| m.frequency_hz.max(1.0));
            // Cosine: paused at t = 0 the shape shows at full amplitude.
            let phase = (2.0 * std::f64::consts::PI * f * app.view.sim_time_secs).cos();
            let scale = fe_view::mode_scale(result, mode, design.ring.radius)
                * app.view.exaggeration
                * phase;
            fe_view::mode_scene(result, mode, scale, &palette, &mut scene);
            fe_label = Some(match app.view.motion {
                Motion::Mode(i) => format!("beam model, mode {} (amplitude arbitrary)", i + 1),
                _ => "beam model, flapping mode (amplitude arbitrary)".to_owned(),
            });
        }
    } else if let Some(solved) = &app.jobs.solved {
        let mech = &solved.lin.mechanism;
        let rest = solved.lin.linear.system.rest().clone();
        if let Some(reference) = app.reference() {
            let (d, m, q) = reference.ghost();
            canvas::structure(d, m, q, &palette, Some(palette.reference), &mut scene);
        }
        canvas::structure(
            &design,
            mech,
            &rest,
            &palette,
            Some(palette.ghost),
            &mut scene,
        );
        if let Some(q) = app.shown_configuration() {
            canvas::structure(&design, mech, &q, &palette, None, &mut scene);
        }
    }
    render::paint(&painter, &scene, &view, app.wgpu);
    check_marks_ui(app, &painter, &view, &palette, &design);
    let bar = canvas::scale_bar(&painter, &view, &palette);
    if fe_label.is_none() {
        canvas::stress_legend(&painter, bar, &palette);
    }
    let label = fe_label.unwrap_or_else(|| match app.view.motion {
        Motion::Forced => "forced response at the drive frequency".to_owned(),
        Motion::StartUp => "start-up transient, replayed".to_owned(),
        Motion::Mode(i) => format!("mode {} (amplitude arbitrary)", i + 1),
    });
    let exaggeration = if (app.view.exaggeration - 1.0).abs() > 1e-9 {
        format!(", displacements ×{:.1}", app.view.exaggeration)
    } else {
        String::new()
    };
    let caption = format!(
        "{label}{exaggeration}; slow motion ×{:.0}",
        app.saved.slow_motion
    );
    // Wrapped to the canvas's width: the beam model's captions are long.
    let galley = ui.fonts_mut(|f| {
        f.layout(
            caption,
            FontId::proportional(13.0),
            palette.ink,
            (rect.width() - 16.0).max(80.0),
        )
    });
    painter.galley(rect.left_top() + egui::vec2(8.0, 8.0), galley, palette.ink);
    let solve_ms = app
        .jobs
        .solved
        .as_ref()
        .map_or(0.0, |s| s.solve_time.as_secs_f64() * 1e3);
    app.layout.timings_rect = painter.text(
        rect.right_bottom() + egui::vec2(-8.0, -8.0),
        Align2::RIGHT_BOTTOM,
        // Fixed widths, so that the text's rectangle (which image tests
        // mask) stays the same whatever the times are, up to 9999 ms.
        format!(
            "frame {:6.1} ms · solve {solve_ms:7.2} ms",
            app.layout.frame_time.as_secs_f64() * 1e3
        ),
        FontId::monospace(12.0),
        palette.ink,
    );
    handles_ui(app, ui, &view, &palette, &design);
}

/// How much one point of wheel scrolling zooms (e-fold per 500 points).
const WHEEL_ZOOM: f64 = 0.002;

/// The canvas's view: the fitted one, zoomed and panned as the designer
/// asked and kept per design. The wheel (or a pinch) zooms about the
/// pointer, dragging the empty canvas pans, a double-click or the F key
/// fits the structure again. Interacts before the handles, so that they,
/// on top, win the pointer.
fn zoom_and_pan(
    app: &mut RingwingApp,
    ui: &mut egui::Ui,
    design: &Design,
    rect: egui::Rect,
) -> render::View {
    let fitted = canvas::fit_view(design, rect);
    let key = app.saved.preset.clone();
    let mut zoom = app.view.zooms.get(&key).copied().unwrap_or_default();
    let background = ui
        .interact(
            rect,
            egui::Id::unique("ringwing canvas background"),
            egui::Sense::click_and_drag(),
        )
        .on_hover_text("wheel or pinch: zoom · drag: pan · double-click or F: fit");
    background.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "canvas"));
    if background.dragged() {
        zoom.pan(&fitted, background.drag_delta());
    }
    let pointer = ui
        .input(|i| i.pointer.hover_pos())
        .filter(|p| rect.contains(*p));
    let fit_key = pointer.is_some()
        && !ui.ctx().egui_wants_keyboard_input()
        && ui.input_mut(|i| i.consume_key(egui::Modifiers::NONE, egui::Key::F));
    if background.double_clicked() || fit_key {
        zoom = canvas::CanvasZoom::default();
    }
    if let Some(at) = pointer {
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = f64::from(pinch) * (f64::from(scroll) * WHEEL_ZOOM).exp();
        if factor != 1.0 {
            zoom.zoom_about(&fitted, factor, at);
        }
    }
    app.view.zooms.insert(key, zoom);
    zoom.apply(&fitted)
}

/// Marks the parts whose design checks fail (in the refusal colour) or
/// warn, while the checks are of the design shown in the PRB view.
fn check_marks_ui(
    app: &RingwingApp,
    painter: &egui::Painter,
    view: &render::View,
    palette: &Palette,
    design: &Design,
) {
    let (Some((Ok(checks), true)), Some(solved), ModelView::Prb) =
        (app.checks(), &app.jobs.solved, app.view.model_view)
    else {
        return;
    };
    let mech = &solved.lin.mechanism;
    let q = app
        .shown_configuration()
        .unwrap_or_else(|| solved.lin.linear.system.rest().clone());
    for (verdict, mark) in canvas::check_marks(design, mech, &q, checks) {
        let color = match verdict {
            Verdict::Fail => palette.refused,
            _ => theme::stress_color(0.9),
        };
        let stroke = egui::Stroke::new(2.0, color);
        match mark {
            CheckMark::Point(p) => {
                painter.circle_stroke(view.to_screen(p), 2.0 * theme::HINGE_RADIUS, stroke);
            }
            CheckMark::Member([a, b]) => {
                painter.line_segment([view.to_screen(a), view.to_screen(b)], stroke);
            }
            CheckMark::Ring(c, r) => {
                painter.circle_stroke(
                    view.to_screen(c),
                    (r * view.points_per_metre) as f32,
                    stroke,
                );
            }
        }
    }
}

/// Every handle of `design`: its hit area (each reaching at most halfway
/// to its nearest neighbour, so that a drag takes the handle nearest the
/// pointer), its drag and arrow-key nudges, and its circle and value.
fn handles_ui(
    app: &mut RingwingApp,
    ui: &mut egui::Ui,
    view: &render::View,
    palette: &Palette,
    design: &Design,
) {
    app.layout.handle_positions.clear();
    let handles: Vec<(Handle, [f64; 2], egui::Pos2)> = canvas::handles(design)
        .into_iter()
        .map(|(h, p)| (h, p, view.to_screen(p)))
        .collect();
    for (i, &(handle, p, screen)) in handles.iter().enumerate() {
        let nearest = handles
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, (_, _, s))| s.distance(screen))
            .fold(f32::INFINITY, f32::min);
        let reach = (0.5 * nearest).clamp(2.0, 1.5 * theme::HANDLE_RADIUS);
        app.layout.handle_positions.push((handle, screen));
        let id = egui::Id::unique(("ringwing handle", format!("{handle:?}")));
        let response = ui
            .interact(
                canvas::handle_rect(screen, reach),
                id,
                canvas::handle_sense(),
            )
            .on_hover_text(format!(
                "{} ({}): drag it, or click it and use the arrow keys; Shift for a tenth of \
                 the step",
                handle.label(),
                canvas::handle_value(design, handle)
            ));
        let label = handle.label();
        response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Slider, true, label.clone()));
        let active = drag_handle(app, ui, &response, view, design, (handle, p));
        if response.clicked() {
            response.request_focus();
        }
        let focused = response.has_focus();
        if focused {
            nudge_handle(app, ui, id, design, (handle, p));
        }
        draw_handle(
            app,
            ui,
            view,
            palette,
            (handle, screen),
            active || focused,
            active,
        );
    }
}

/// A drag of `handle` (at rest at `p`, m): begins an edit, previews the
/// design the pointer's motion from its press asks for each frame, ends the
/// edit when released. Returns whether the handle is being dragged this
/// frame (its release frame included).
fn drag_handle(
    app: &mut RingwingApp,
    ui: &egui::Ui,
    response: &egui::Response,
    view: &render::View,
    design: &Design,
    (handle, p): (Handle, [f64; 2]),
) -> bool {
    if response.drag_started() {
        let press = ui
            .input(|i| i.pointer.press_origin())
            .map_or(p, |o| view.to_world(o));
        app.drag = Some(Drag {
            handle,
            anchor: p,
            press,
            view: *view,
            fine: false,
            base: p,
            last: p,
        });
        app.commands.push(Command::BeginEdit);
    }
    let active = app.drag.as_ref().is_some_and(|d| d.handle == handle);
    let (pointer, fine) = ui.input(|i| (i.pointer.latest_pos(), i.modifiers.shift));
    if response.dragged()
        && active
        && let (Some(pointer), Some(drag)) = (pointer, app.drag.as_mut())
    {
        let now = drag.view.to_world(pointer);
        if fine != drag.fine {
            // Shift pressed or released: go on from where the handle is.
            drag.fine = fine;
            drag.base = drag.last;
            drag.press = now;
        }
        let gain = if fine { FINE_STEP } else { 1.0 };
        let to = [
            drag.base[0] + gain * (now[0] - drag.press[0]),
            drag.base[1] + gain * (now[1] - drag.press[1]),
        ];
        drag.last = to;
        let anchor = drag.anchor;
        // From the design the drag began on, which the edit keeps.
        let start = app.edit.as_ref().map_or(design, |e| &e.start);
        let candidate = canvas::dragged(start, handle, anchor, to, app.saved.symmetric);
        app.commands.push(Command::PreviewEdit(candidate));
    }
    if response.drag_stopped() && app.drag.take().is_some() {
        app.commands.push(Command::EndEdit);
    }
    active
}

/// The part of the pointer's motion or of a nudge that a handle follows
/// with Shift held.
const FINE_STEP: f64 = 0.1;

/// The arrow keys on the focused `handle` (widget `id`, at rest at `p`,
/// m): each moves its target point by [`canvas::NUDGE`] (a tenth of it
/// with Shift), one undo step.
fn nudge_handle(
    app: &mut RingwingApp,
    ui: &egui::Ui,
    id: egui::Id,
    design: &Design,
    (handle, p): (Handle, [f64; 2]),
) {
    ui.memory_mut(|m| {
        m.set_focus_lock_filter(
            id,
            egui::EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                ..Default::default()
            },
        );
    });
    let step = canvas::NUDGE;
    let nudge = ui.input_mut(|i| {
        [
            (egui::Key::ArrowLeft, [-step, 0.0]),
            (egui::Key::ArrowRight, [step, 0.0]),
            (egui::Key::ArrowUp, [0.0, step]),
            (egui::Key::ArrowDown, [0.0, -step]),
        ]
        .into_iter()
        .find_map(|(key, d)| {
            // Shift first: a pattern without it matches with it held too.
            if i.consume_key(egui::Modifiers::SHIFT, key) {
                Some(d.map(|x| x * FINE_STEP))
            } else if i.consume_key(egui::Modifiers::NONE, key) {
                Some(d)
            } else {
                None
            }
        })
    });
    if let Some(d) = nudge {
        let to = [p[0] + d[0], p[1] + d[1]];
        let candidate = canvas::dragged(design, handle, p, to, app.saved.symmetric);
        app.commands.push(Command::Propose(candidate));
    }
}

/// `handle`'s circle at `screen`, highlighted where `lit`; while it is
/// dragged (`active`) its value, or why the drag is refused, beside it.
fn draw_handle(
    app: &RingwingApp,
    ui: &egui::Ui,
    view: &render::View,
    palette: &Palette,
    (handle, screen): (Handle, egui::Pos2),
    lit: bool,
    active: bool,
) {
    let color = if lit {
        palette.handle_active
    } else {
        palette.handle
    };
    ui.painter_at(view.rect).circle_stroke(
        screen,
        theme::HANDLE_RADIUS,
        egui::Stroke::new(2.0, color),
    );
    if active {
        let (text, color) = match app.edit.as_ref().and_then(|e| e.refused.clone()) {
            Some(reason) => (format!("refused: {reason}"), palette.refused),
            None => (canvas::handle_value(&app.saved.design, handle), palette.ink),
        };
        // One line, on the side of the handle with the room for it.
        let (pivot, offset) = if screen.x > view.rect.center().x {
            (egui::Align2::RIGHT_BOTTOM, egui::vec2(-12.0, -12.0))
        } else {
            (egui::Align2::LEFT_BOTTOM, egui::vec2(12.0, -12.0))
        };
        egui::Area::new(egui::Id::unique("ringwing handle value"))
            .fixed_pos(screen + offset)
            .pivot(pivot)
            .interactable(false)
            .show(ui.ctx(), |ui| {
                ui.add(egui::Label::new(egui::RichText::new(text).color(color)).extend());
            });
    }
}
