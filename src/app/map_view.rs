//! The design-space map beside the parameters: the PRB flapping frequency
//! over two parameters of the table, ±30 % about the design's values, the
//! Tune row's target as a contour, the designs that are refused or
//! overstressed in the steady cycle shaded, the design shown marked.
//! Clicking the map moves the design there (one undo step). Its cells are
//! solved across frames within a budget, so the app keeps drawing.

use eframe::egui;
use web_time::{Duration, Instant};

use super::theme::Palette;
use super::{Command, RingwingApp};
use crate::analysis::{Axis, MapCell, map_cell};
use crate::design::{Design, PARAMETERS, parameter};

/// Cells along each axis.
pub const CELLS: usize = 40;

/// The map's span about the design's value: ±30 %.
const SPAN: f64 = 0.3;

/// Wall-clock budget per frame for the cells.
const BUDGET: Duration = Duration::from_millis(6);

/// A map of one design under way or done.
pub struct MapJob {
    /// The design the map varies (its two axes' values are those it was
    /// started at).
    design: Design,
    x: Axis,
    y: Axis,
    /// The cells solved so far, row by row (y), x fastest.
    cells: Vec<MapCell>,
    /// The time spent solving cells, over all frames.
    solving: Duration,
}

impl MapJob {
    fn new(design: &Design, x_key: &'static str, y_key: &'static str) -> Option<MapJob> {
        let axis = |key: &'static str| {
            let value = design.number_at(key).ok().flatten()?;
            (value > 0.0).then(|| Axis {
                key: key.to_owned(),
                from: value * (1.0 - SPAN),
                to: value * (1.0 + SPAN),
                points: CELLS,
            })
        };
        Some(MapJob {
            design: design.clone(),
            x: axis(x_key)?,
            y: axis(y_key)?,
            cells: Vec::with_capacity(CELLS * CELLS),
            solving: Duration::ZERO,
        })
    }

    /// Whether every cell is solved.
    pub fn done(&self) -> bool {
        self.cells.len() >= CELLS * CELLS
    }

    /// The axes, horizontal then vertical.
    pub fn axes(&self) -> (&Axis, &Axis) {
        (&self.x, &self.y)
    }

    /// The cells, row by row (y), x fastest.
    pub fn cells(&self) -> &[MapCell] {
        &self.cells
    }

    fn step(&mut self, budget: Duration) {
        let (xs, ys) = (self.x.values(), self.y.values());
        let start = Instant::now();
        while !self.done() && start.elapsed() < budget {
            let k = self.cells.len();
            let (i, j) = (k % CELLS, k / CELLS);
            self.cells.push(map_cell(
                &self.design,
                (&self.x.key, xs[i]),
                (&self.y.key, ys[j]),
            ));
        }
        self.solving += start.elapsed();
    }

    /// The time spent solving the cells so far, over all frames, s.
    pub fn solving_seconds(&self) -> f64 {
        self.solving.as_secs_f64()
    }

    /// Whether `design` differs from the mapped one in the two axes' values
    /// at most: then the map still holds and only its marker moves.
    fn holds_for(&self, design: &Design) -> bool {
        let mut moved = self.design.clone();
        for axis in [&self.x, &self.y] {
            if let (Some(p), Ok(Some(v))) = (parameter(&axis.key), design.number_at(&axis.key)) {
                (p.set)(&mut moved, v);
            }
        }
        moved == *design
    }
}

/// The map's state: its axes and its job.
pub struct MapView {
    x_key: &'static str,
    y_key: &'static str,
    job: Option<MapJob>,
}

impl Default for MapView {
    fn default() -> Self {
        MapView {
            x_key: "ring.thickness",
            y_key: "wing_hinge.thickness",
            job: None,
        }
    }
}

impl MapView {
    /// The map, once every cell is solved.
    pub fn finished(&self) -> Option<&MapJob> {
        self.job().filter(|j| j.done())
    }

    /// The map under way or done.
    pub fn job(&self) -> Option<&MapJob> {
        self.job.as_ref()
    }
}

/// The Design-space map section: folded at first; once opened it maps the
/// design whenever no edit is under way and a parameter other than its
/// axes has changed.
pub fn map_ui(app: &mut RingwingApp, ui: &mut egui::Ui, design: &Design) {
    let settled = app.edit.is_none();
    let target = app.view.tune.target_hz.or(app.jobs.shown_flapping_hz);
    let palette = Palette::for_visuals(ui.visuals());
    let section = egui::CollapsingHeader::new("Design-space map")
        .id_salt("design-space map")
        .show(ui, |ui| {
            let view = &mut app.map;
            for (label, key) in [("across", &mut view.x_key), ("up", &mut view.y_key)] {
                ui.horizontal(|ui| {
                    let name = ui.label(label);
                    egui::ComboBox::from_id_salt(("map axis", label))
                        .selected_text(*key)
                        .show_ui(ui, |ui| {
                            for p in PARAMETERS {
                                if (p.get)(design).is_some_and(|v| v > 0.0) {
                                    ui.selectable_value(key, p.key, p.key);
                                }
                            }
                        })
                        .response
                        .labelled_by(name.id);
                });
            }
            let stale = view.job.as_ref().is_none_or(|j| {
                j.x.key != view.x_key || j.y.key != view.y_key || !j.holds_for(design)
            });
            if settled && stale {
                view.job = MapJob::new(design, view.x_key, view.y_key);
            }
            let Some(job) = view.job.as_mut() else {
                ui.weak("choose two parameters the design has set");
                return;
            };
            job.step(BUDGET);
            if !job.done() {
                ui.ctx().request_repaint();
            }
            let (clicked, rect) = draw(ui, job, design, target, &palette);
            app.layout.controls.push(("design map", rect));
            ui.weak(format!(
                "PRB flapping frequency, ±{:.0} % about the design; the line: {} Hz; shaded: refused or \
                 over an allowed stress; click to move the design there",
                100.0 * SPAN,
                target.map_or_else(|| "—".to_owned(), |t| format!("{t:.2}"))
            ))
            .on_hover_text(format!(
                "{} of {} cells solved in {:.2} s of computing across frames",
                job.cells.len(),
                CELLS * CELLS,
                job.solving_seconds()
            ));
            if let Some(moved) = clicked {
                app.commands.push(Command::Propose(moved));
            }
        });
    app.layout
        .controls
        .push(("design map header", section.header_response.rect));
}

/// The heat map, the contour at `target`, the shading and the marker; the
/// design a click asks for, and where the map was drawn.
fn draw(
    ui: &mut egui::Ui,
    job: &MapJob,
    design: &Design,
    target: Option<f64>,
    palette: &Palette,
) -> (Option<Design>, egui::Rect) {
    let side = ui.available_width().clamp(120.0, 280.0);
    let (rect, response) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::click());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, ui.visuals().extreme_bg_color);
    let cell = side / CELLS as f32;
    let solved: Vec<f64> = job.cells.iter().filter_map(|c| c.flapping_hz).collect();
    let lo = solved.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = solved.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let at = |i: usize, j: usize| {
        egui::pos2(
            rect.left() + cell * i as f32,
            rect.bottom() - cell * (j + 1) as f32,
        )
    };
    for (k, c) in job.cells.iter().enumerate() {
        let (i, j) = (k % CELLS, k / CELLS);
        let r = egui::Rect::from_min_size(at(i, j), egui::vec2(cell, cell));
        match c.flapping_hz {
            Some(f) => {
                let t = if hi > lo {
                    ((f - lo) / (hi - lo)) as f32
                } else {
                    0.5
                };
                painter.rect_filled(r, 0.0, heat(t));
                if !c.within_allowed {
                    painter.rect_filled(r, 0.0, egui::Color32::from_black_alpha(140));
                }
            }
            None => {
                painter.rect_filled(r, 0.0, egui::Color32::from_gray(70));
            }
        }
    }
    if let Some(target) = target.filter(|_| job.done()) {
        contour(&painter, job, target, &|i, j| {
            at(i, j) + egui::vec2(0.5 * cell, 0.5 * cell)
        });
    }
    let position = |axis: &Axis| {
        design
            .number_at(&axis.key)
            .ok()
            .flatten()
            .map(|v| ((v - axis.from) / (axis.to - axis.from)) as f32)
    };
    if let (Some(u), Some(v)) = (position(&job.x), position(&job.y)) {
        let centre = egui::pos2(rect.left() + u * side, rect.bottom() - v * side);
        let stroke = egui::Stroke::new(2.0, palette.ink);
        painter.line_segment(
            [centre - egui::vec2(6.0, 0.0), centre + egui::vec2(6.0, 0.0)],
            stroke,
        );
        painter.line_segment(
            [centre - egui::vec2(0.0, 6.0), centre + egui::vec2(0.0, 6.0)],
            stroke,
        );
    }
    let clicked = response
        .interact_pointer_pos()
        .filter(|_| response.clicked())
        .and_then(|pointer| {
            let u = f64::from((pointer.x - rect.left()) / side);
            let v = f64::from((rect.bottom() - pointer.y) / side);
            let mut moved = design.clone();
            for (axis, t) in [(&job.x, u), (&job.y, v)] {
                let p = parameter(&axis.key)?;
                (p.set)(
                    &mut moved,
                    axis.from + t.clamp(0.0, 1.0) * (axis.to - axis.from),
                );
            }
            Some(moved)
        });
    (clicked, rect)
}

/// A colour from blue (0) through green to red (1).
fn heat(t: f32) -> egui::Color32 {
    let t = t.clamp(0.0, 1.0);
    let r = (255.0 * (1.5 * t - 0.25).clamp(0.0, 1.0)) as u8;
    let g = (255.0 * (1.0 - (2.0 * t - 1.0).abs()).clamp(0.0, 1.0)) as u8;
    let b = (255.0 * (1.25 - 1.5 * t).clamp(0.0, 1.0)) as u8;
    egui::Color32::from_rgb(r, g, b)
}

/// The `target` contour by marching squares over the cells' centres
/// (`centre(i, j)`), refused cells left out.
fn contour(
    painter: &egui::Painter,
    job: &MapJob,
    target: f64,
    centre: &dyn Fn(usize, usize) -> egui::Pos2,
) {
    let value = |i: usize, j: usize| job.cells[j * CELLS + i].flapping_hz.map(|f| f - target);
    let stroke = egui::Stroke::new(2.0, egui::Color32::WHITE);
    for j in 0..CELLS - 1 {
        for i in 0..CELLS - 1 {
            let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let Some(v) = corners
                .iter()
                .map(|&(a, b)| value(a, b))
                .collect::<Option<Vec<f64>>>()
            else {
                continue;
            };
            let mut crossings = Vec::new();
            for e in 0..4 {
                let (a, b) = (e, (e + 1) % 4);
                if (v[a] < 0.0) != (v[b] < 0.0) {
                    let t = (v[a] / (v[a] - v[b])) as f32;
                    let (pa, pb) = (
                        centre(corners[a].0, corners[a].1),
                        centre(corners[b].0, corners[b].1),
                    );
                    crossings.push(pa + (pb - pa) * t);
                }
            }
            for pair in crossings.chunks_exact(2) {
                painter.line_segment([pair[0], pair[1]], stroke);
            }
        }
    }
}
