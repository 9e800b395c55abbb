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
    app.layout.view = Some(view);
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
    inspect_ui(app, ui, &view);
}

/// Hovering a part of the PRB structure (not a handle, not while dragging):
/// a note beside the pointer says what it is and, at the instant shown and
/// over the steady cycle, its bending stress against the allowed stress, a
/// strut's force or a wing's rotation ([`canvas::inspection_text`]).
fn inspect_ui(app: &mut RingwingApp, ui: &egui::Ui, view: &render::View) {
    app.layout.inspection = None;
    if app.drag.is_some() || app.view.model_view != ModelView::Prb {
        return;
    }
    let Some(pointer) = ui.input(|i| i.pointer.hover_pos()) else {
        return;
    };
    let over_handle = app
        .layout
        .handle_positions
        .iter()
        .any(|(_, p)| p.distance(pointer) <= theme::HANDLE_RADIUS + 2.0);
    if !view.rect.contains(pointer) || over_handle {
        return;
    }
    let Some(solved) = app.jobs.solved.as_ref() else {
        return;
    };
    let mech = &solved.lin.mechanism;
    let rest = solved.lin.linear.system.rest();
    let shown = app.shown_configuration().unwrap_or_else(|| rest.clone());
    let drawn = crate::prb::pose(mech, &shown);
    let tolerance = f64::from(INSPECT_REACH) / view.points_per_metre;
    let Some(part) = canvas::part_at(
        &drawn,
        mech.ring.as_ref().map(|_| app.saved.design.ring.radius),
        view.to_world(pointer),
        tolerance,
    ) else {
        return;
    };
    // The instant shown at true scale (a mode's amplitude is arbitrary):
    // the forced response, which is linear, evaluated at a small multiple.
    let now = match app.view.motion {
        Motion::Mode(_) => None,
        motion => {
            let motion_shown = (&shown - rest) / app.view.exaggeration.max(1e-9);
            let scale = if motion == Motion::Forced {
                crate::analysis::probe_scale(motion_shown.amax())
            } else {
                1.0
            };
            Some((rest + motion_shown * scale, 1.0 / scale))
        }
    };
    let now_pose = now.as_ref().map(|(q, _)| crate::prb::pose(mech, q));
    let cycle = solved.steady_cycle();
    let text = canvas::inspection_text(
        mech,
        part,
        &drawn,
        now.as_ref()
            .zip(now_pose.as_ref())
            .map(|((q, gain), pose)| canvas::Instant {
                q,
                pose,
                gain: *gain,
            }),
        cycle,
    );
    if text.is_empty() {
        return;
    }
    egui::Area::new(egui::Id::unique("ringwing inspection"))
        .fixed_pos(pointer + egui::vec2(14.0, 14.0))
        .interactable(false)
        .order(egui::Order::Tooltip)
        .show(ui.ctx(), |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                ui.label(&text);
            });
        });
    app.layout.inspection = Some(text);
}

/// How near a part the pointer must be for its inspection, points.
const INSPECT_REACH: f32 = 5.0;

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
    app.layout.focused_handle = None;
    let handles: Vec<(Handle, [f64; 2], egui::Pos2)> = canvas::handles(design)
        .into_iter()
        .map(|(h, p)| (h, p, view.to_screen(p)))
        .collect();
    let mut focused_draw = None;
    for (i, &(handle, p, screen)) in handles.iter().enumerate() {
        let nearest = handles
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, (_, _, s))| s.distance(screen))
            .fold(f32::INFINITY, f32::min);
        let reach = (0.5 * nearest).clamp(2.0, 1.5 * theme::HANDLE_RADIUS);
        app.layout.handle_positions.push((handle, screen));
        let id = handle_id(handle);
        let response = ui
            .interact(
                canvas::handle_rect(screen, reach),
                id,
                canvas::handle_sense(),
            )
            .on_hover_text(format!(
                "{} ({}): drag it, or click it and use the arrow keys; Shift for a tenth of \
                 the step; Tab for the next handle under the pointer",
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
            app.layout.focused_handle = Some(handle);
            let under = handles_under(ui, &handles, i, &mut app.layout.tab_anchor);
            nudge_handle(app, ui, id, design, (handle, p), under.len() > 1);
            if let Some(next) = tab_target(ui, &under, i) {
                ui.memory_mut(|m| m.request_focus(handle_id(handles[next].0)));
            }
            // Drawn last, over the handles it may overlap.
            focused_draw = Some((handle, screen, active));
        } else {
            draw_handle(app, ui, view, palette, (handle, screen), false, active);
        }
    }
    if let Some((handle, screen, active)) = focused_draw {
        draw_handle(app, ui, view, palette, (handle, screen), true, active);
    }
}

/// The widget id of `handle`'s circle.
fn handle_id(handle: Handle) -> egui::Id {
    egui::Id::unique(("ringwing handle", format!("{handle:?}")))
}

/// The handles under the pointer while handle `i` has focus: those within
/// two handle radii of the pointer, nearest first, by their index in
/// `handles`. The pointer's place is kept in `anchor` (the focused
/// handle's where the pointer is more than three radii from it or gone),
/// so that every handle of the list finds the same list: the cycle is
/// stable.
fn handles_under(
    ui: &egui::Ui,
    handles: &[(Handle, [f64; 2], egui::Pos2)],
    i: usize,
    anchor: &mut Option<egui::Pos2>,
) -> Vec<usize> {
    let reach = 2.0 * theme::HANDLE_RADIUS;
    let own = handles[i].2;
    let near = |p: &egui::Pos2| p.distance(own) <= 1.5 * reach;
    let pointer = ui.input(|input| input.pointer.hover_pos()).filter(near);
    let centre = match pointer.or(*anchor) {
        Some(p) if near(&p) => p,
        _ => own,
    };
    *anchor = Some(centre);
    let mut under: Vec<(usize, f32)> = handles
        .iter()
        .enumerate()
        .map(|(j, h)| (j, h.2.distance(centre)))
        .filter(|(_, d)| *d <= reach)
        .collect();
    under.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
    under.into_iter().map(|(j, _)| j).collect()
}

/// Tab (Shift+Tab: backwards) on the focused handle `i`: the next of the
/// handles `under` the pointer, in a cycle.
fn tab_target(ui: &egui::Ui, under: &[usize], i: usize) -> Option<usize> {
    let at = under.iter().position(|&j| j == i)?;
    let n = under.len();
    if n < 2 {
        return None;
    }
    let backwards = ui.input_mut(|input| {
        if input.consume_key(egui::Modifiers::SHIFT, egui::Key::Tab) {
            Some(true)
        } else if input.consume_key(egui::Modifiers::NONE, egui::Key::Tab) {
            Some(false)
        } else {
            None
        }
    })?;
    Some(
        under[if backwards {
            (at + n - 1) % n
        } else {
            (at + 1) % n
        }],
    )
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
/// with Shift), one undo step. With `tab` the handle keeps the Tab key
/// (to cycle through the handles under the pointer) from egui's focus
/// order.
fn nudge_handle(
    app: &mut RingwingApp,
    ui: &egui::Ui,
    id: egui::Id,
    design: &Design,
    (handle, p): (Handle, [f64; 2]),
    tab: bool,
) {
    ui.memory_mut(|m| {
        m.set_focus_lock_filter(
            id,
            egui::EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                tab,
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

/// `handle`'s circle at `screen`; the `focused` one drawn apart (filled,
/// a wider ring) with its name and value beside it; while it is dragged
/// (`active`) its value, or why the drag is refused.
fn draw_handle(
    app: &RingwingApp,
    ui: &egui::Ui,
    view: &render::View,
    palette: &Palette,
    (handle, screen): (Handle, egui::Pos2),
    focused: bool,
    active: bool,
) {
    let painter = ui.painter_at(view.rect);
    let lit = focused || active;
    if lit {
        painter.circle_filled(
            screen,
            theme::HANDLE_RADIUS,
            palette.handle_active.gamma_multiply(0.35),
        );
    }
    let (color, width) = if lit {
        (palette.handle_active, 3.0)
    } else {
        (palette.handle, 2.0)
    };
    painter.circle_stroke(
        screen,
        theme::HANDLE_RADIUS,
        egui::Stroke::new(width, color),
    );
    if lit {
        let value = canvas::handle_value(&app.saved.design, handle);
        let (text, color) = match app.edit.as_ref().and_then(|e| e.refused.clone()) {
            Some(reason) if active => (format!("refused: {reason}"), palette.refused),
            _ if active => (value, palette.ink),
            _ => (format!("{}: {value}", handle.label()), palette.ink),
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
