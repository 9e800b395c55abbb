//! The sensitivity study beside the parameters: a tornado chart of the
//! normalised derivatives ∂ ln y / ∂ ln p of one quantity, a bar per
//! parameter naming its key, largest first. Solved parameter by parameter
//! across frames (a few milliseconds each) once an edit has settled, so
//! that a drag stays smooth in the browser too.

use eframe::egui;
use web_time::{Duration, Instant};

use super::RingwingApp;
use super::theme::Palette;
use crate::analysis::{
    Quantities, Sensitivity, StudyModel, parameter_sensitivity, quantities, rank,
};
use crate::design::{Design, PARAMETERS};

/// Wall-clock budget per frame for the study.
const BUDGET: Duration = Duration::from_millis(4);

/// How many bars show until "all" is ticked.
const SHOWN: usize = 10;

/// The quantity whose derivatives the chart shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Quantity {
    /// The flapping frequency.
    #[default]
    Flapping,
    /// The steady wing amplitude at the drive frequency.
    Amplitude,
    /// The peak flexure stress over that cycle.
    PeakStress,
}

impl Quantity {
    /// The chart's selector label.
    fn label(self) -> &'static str {
        match self {
            Quantity::Flapping => "frequency",
            Quantity::Amplitude => "amplitude",
            Quantity::PeakStress => "stress",
        }
    }

    /// `row`'s derivative of this quantity, where it has one.
    pub fn of(self, row: &Sensitivity) -> Option<f64> {
        match self {
            Quantity::Flapping => Some(row.flapping),
            Quantity::Amplitude => row.amplitude,
            Quantity::PeakStress => row.peak_stress,
        }
    }
}

/// A study of one design under way or done.
pub struct SensitivityJob {
    design: Design,
    at: Result<Quantities, String>,
    /// The next row of the parameter table to differentiate.
    next: usize,
    /// The rows found so far that the design depends on, ranked.
    rows: Vec<Sensitivity>,
    failed: Option<String>,
}

impl SensitivityJob {
    fn new(design: &Design) -> SensitivityJob {
        SensitivityJob {
            design: design.clone(),
            at: quantities(design, StudyModel::Prb).map_err(|e| e.to_string()),
            next: 0,
            rows: Vec::new(),
            failed: None,
        }
    }

    /// Whether every parameter has been differentiated (or the study
    /// failed).
    pub fn done(&self) -> bool {
        self.next >= PARAMETERS.len()
    }

    /// Differentiates parameters until `budget` is spent.
    fn step(&mut self, budget: Duration) {
        let Ok(at) = self.at else {
            self.next = PARAMETERS.len();
            return;
        };
        let start = Instant::now();
        while !self.done() && start.elapsed() < budget {
            match parameter_sensitivity(&self.design, &at, &PARAMETERS[self.next], StudyModel::Prb)
            {
                Ok(Some(row)) if row.depended_on() => self.rows.push(row),
                Ok(_) => {}
                Err(e) => {
                    self.failed = Some(e.to_string());
                    self.next = PARAMETERS.len();
                }
            }
            self.next += 1;
        }
        rank(&mut self.rows);
    }

    /// Whether this is the study of `design`.
    pub fn is_of(&self, design: &Design) -> bool {
        self.design == *design
    }

    /// The rows found, ranked by the flapping frequency's derivative.
    pub fn rows(&self) -> &[Sensitivity] {
        &self.rows
    }
}

/// The chart's state: the study and what it shows.
#[derive(Default)]
pub struct SensitivityView {
    job: Option<SensitivityJob>,
    quantity: Quantity,
    all: bool,
}

impl SensitivityView {
    /// The study of the design shown, once it is done.
    pub fn finished(&self) -> Option<&SensitivityJob> {
        self.job.as_ref().filter(|j| j.done())
    }
}

/// The Sensitivity section: folded at first; once opened it studies the
/// design whenever no edit is under way and the design has changed.
pub fn sensitivity_ui(app: &mut RingwingApp, ui: &mut egui::Ui, design: &Design) {
    let settled = app.edit.is_none();
    let palette = Palette::for_visuals(ui.visuals());
    egui::CollapsingHeader::new("Sensitivity")
        .id_salt("sensitivity")
        .show(ui, |ui| {
            let view = &mut app.sensitivity;
            if settled && view.job.as_ref().is_none_or(|j| j.design != *design) {
                view.job = Some(SensitivityJob::new(design));
            }
            ui.horizontal(|ui| {
                for quantity in [
                    Quantity::Flapping,
                    Quantity::Amplitude,
                    Quantity::PeakStress,
                ] {
                    if ui
                        .selectable_label(view.quantity == quantity, quantity.label())
                        .clicked()
                    {
                        view.quantity = quantity;
                    }
                }
                ui.checkbox(&mut view.all, "all");
            });
            let Some(job) = view.job.as_mut() else {
                return;
            };
            job.step(BUDGET);
            if !job.done() {
                ui.ctx().request_repaint();
                ui.weak(format!(
                    "solving {} of {} parameters…",
                    job.next,
                    PARAMETERS.len()
                ));
            }
            if let Err(e) = &job.at {
                ui.colored_label(palette.refused, format!("no study: {e}"));
                return;
            }
            if let Some(e) = &job.failed {
                ui.colored_label(palette.refused, e.as_str());
            }
            ui.weak("∂ ln y / ∂ ln p: the % change of y for 1 % more of p")
                .on_hover_text(
                    "Central differences at ±0.01 % of each value in the PRB model, as \
                     `ringwing sensitivity` computes them",
                );
            tornado(ui, job.rows(), view.quantity, view.all, &palette);
        });
}

/// The bars: `rows` by the magnitude of `quantity`'s derivative, the
/// first [`SHOWN`] unless `all`, each with its key and value.
fn tornado(
    ui: &mut egui::Ui,
    rows: &[Sensitivity],
    quantity: Quantity,
    all: bool,
    palette: &Palette,
) {
    let mut shown: Vec<(&str, f64)> = rows
        .iter()
        .filter_map(|r| quantity.of(r).map(|v| (r.parameter.key, v)))
        .collect();
    if shown.is_empty() {
        ui.weak("this design has no such quantity (no wings, or an undamped resonance)");
        return;
    }
    shown.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    let largest = shown.first().map_or(1.0, |r| r.1.abs()).max(1e-12);
    if !all {
        shown.truncate(SHOWN);
    }
    let width = ui.available_width();
    let key_width = (0.5 * width).max(90.0);
    let bar_width = (width - key_width - 50.0).max(40.0);
    for (key, value) in shown {
        ui.horizontal(|ui| {
            ui.allocate_ui_with_layout(
                egui::vec2(key_width, 16.0),
                egui::Layout::left_to_right(egui::Align::Center),
                |ui| {
                    ui.set_width(key_width);
                    ui.add(egui::Label::new(egui::RichText::new(key).small()).truncate());
                },
            );
            let (rect, response) =
                ui.allocate_exact_size(egui::vec2(bar_width, 12.0), egui::Sense::hover());
            let centre = rect.center().x;
            let end = centre + (value / largest) as f32 * 0.5 * rect.width();
            let bar =
                egui::Rect::from_x_y_ranges(centre.min(end)..=centre.max(end), rect.y_range());
            let colour = if value >= 0.0 {
                palette.wing
            } else {
                palette.refused
            };
            ui.painter().rect_filled(bar, 1.0, colour);
            ui.painter().vline(
                centre,
                rect.y_range(),
                egui::Stroke::new(1.0, ui.visuals().weak_text_color()),
            );
            response.on_hover_text(format!("{key}: {value:+.4}"));
            ui.label(egui::RichText::new(format!("{value:+.2}")).small());
        });
    }
}
