//! The manufacturing-tolerance study beside the parameters: designs drawn
//! about the one shown under the default tolerances of hand-made parts,
//! each solved in its PRB model, the flapping frequency's histogram with
//! its mean, standard deviation and percentiles, and the shares refused or
//! overstressed. Solved sample by sample across frames once an edit has
//! settled, each sample the same as `ringwing tolerance` draws for the same
//! seed, so the finished study is the command line's.

use eframe::egui;
use egui_plot::{Bar, BarChart, Plot, VLine};
use web_time::{Duration, Instant};

use super::RingwingApp;
use super::theme::Palette;
use crate::analysis::{Tolerance, ToleranceStudy, default_tolerances, expand, tolerance_sample};
use crate::design::Design;

/// Wall-clock budget per frame for the study.
const BUDGET: Duration = Duration::from_millis(6);

/// The sample counts offered.
const COUNTS: [usize; 3] = [200, 1000, 5000];

/// A study of one design under way or done.
pub struct ToleranceJob {
    design: Design,
    samples: usize,
    /// The study so far: its tolerances, expanded, and the samples solved.
    study: Result<ToleranceStudy, String>,
}

impl ToleranceJob {
    fn new(design: &Design, samples: usize, seed: u64) -> ToleranceJob {
        let tolerances: Vec<Tolerance> = default_tolerances();
        ToleranceJob {
            design: design.clone(),
            samples,
            study: expand(design, &tolerances)
                .map(|tolerances| ToleranceStudy {
                    seed,
                    tolerances,
                    samples: Vec::with_capacity(samples),
                })
                .map_err(|e| e.to_string()),
        }
    }

    /// Whether every sample has been solved (or the study could not start).
    pub fn done(&self) -> bool {
        self.study
            .as_ref()
            .map_or(true, |s| s.samples.len() >= self.samples)
    }

    /// Solves samples until `budget` is spent.
    fn step(&mut self, budget: Duration) {
        let start = Instant::now();
        let Ok(study) = &mut self.study else {
            return;
        };
        while study.samples.len() < self.samples && start.elapsed() < budget {
            let index = study.samples.len();
            let sample = tolerance_sample(&self.design, &study.tolerances, study.seed, index);
            study.samples.push(sample);
        }
    }

    /// Whether this is the study of `design` with `samples` samples and
    /// `seed`.
    fn is_for(&self, design: &Design, samples: usize, seed: u64) -> bool {
        self.design == *design
            && self.samples == samples
            && self.study.as_ref().map_or(true, |s| s.seed == seed)
    }

    /// Whether this is the study of `design`.
    pub fn is_of(&self, design: &Design) -> bool {
        self.design == *design
    }

    /// The study (complete once [`ToleranceJob::done`]), or why it could
    /// not start.
    pub fn study(&self) -> Result<&ToleranceStudy, &str> {
        self.study.as_ref().map_err(String::as_str)
    }
}

/// The section's state: the study and what it asks for.
pub struct ToleranceView {
    job: Option<ToleranceJob>,
    samples: usize,
    seed: u64,
}

impl Default for ToleranceView {
    fn default() -> Self {
        ToleranceView {
            job: None,
            samples: COUNTS[0],
            seed: 1,
        }
    }
}

impl ToleranceView {
    /// The study of the design shown, once it is done.
    pub fn finished(&self) -> Option<&ToleranceJob> {
        self.job.as_ref().filter(|j| j.done())
    }

    /// The sample count and seed the section asks for.
    pub fn request(&self) -> (usize, u64) {
        (self.samples, self.seed)
    }
}

/// The Tolerances section: folded at first; once opened it studies the
/// design whenever no edit is under way and the design, the sample count
/// or the seed has changed.
pub fn tolerance_ui(app: &mut RingwingApp, ui: &mut egui::Ui, design: &Design) {
    let settled = app.edit.is_none();
    let palette = Palette::for_visuals(ui.visuals());
    egui::CollapsingHeader::new("Tolerances")
        .id_salt("tolerances")
        .show(ui, |ui| {
            let view = &mut app.tolerance;
            ui.horizontal(|ui| {
                ui.label("samples");
                for count in COUNTS {
                    ui.selectable_value(&mut view.samples, count, count.to_string());
                }
                ui.label("seed");
                ui.add(egui::DragValue::new(&mut view.seed).range(0..=u32::MAX));
            });
            if settled
                && view
                    .job
                    .as_ref()
                    .is_none_or(|j| !j.is_for(design, view.samples, view.seed))
            {
                view.job = Some(ToleranceJob::new(design, view.samples, view.seed));
            }
            let Some(job) = view.job.as_mut() else {
                return;
            };
            job.step(BUDGET);
            let study = match job.study() {
                Ok(study) => study,
                Err(e) => {
                    ui.colored_label(palette.refused, format!("no study: {e}"));
                    return;
                }
            };
            if !job.done() {
                ui.ctx().request_repaint();
                ui.weak(format!(
                    "solving {} of {} samples…",
                    study.samples.len(),
                    job.samples
                ));
            }
            ui.weak(
                "hand-made parts: flexure thickness ±10 %, length ±5 %, positions, ring \
                 thickness ±2 %, Young's modulus ±3 % (1 σ)",
            )
            .on_hover_text(
                "The default tolerances of `ringwing tolerance`, each sample drawn from the \
                 seed and its index, solved in the PRB model",
            );
            summary_ui(ui, study, &palette);
        });
}

/// The statistics line, the shares refused and overstressed, and the
/// histogram with the mean and the 5th and 95th percentiles marked.
fn summary_ui(ui: &mut egui::Ui, study: &ToleranceStudy, palette: &Palette) {
    let Some(stats) = study.statistics() else {
        if !study.samples.is_empty() {
            ui.colored_label(palette.refused, "no sample solved");
        }
        return;
    };
    let [p5, p50, p95] = stats.percentiles;
    ui.label(format!(
        "flapping {:.2} ± {:.2} Hz (5 %, 50 %, 95 %: {p5:.2}, {p50:.2}, {p95:.2} Hz)",
        stats.mean, stats.standard_deviation
    ));
    let n = study.samples.len().max(1) as f64;
    ui.label(format!(
        "refused {:.1} %, over an allowed stress {:.1} %",
        100.0 * study.refused() as f64 / n,
        100.0 * study.overstressed() as f64 / n
    ));
    let bars: Vec<Bar> = stats
        .histogram
        .iter()
        .map(|&(from, to, count)| {
            Bar::new(0.5 * (from + to), count as f64).width((to - from).max(1e-6))
        })
        .collect();
    Plot::new("tolerance histogram")
        .height(120.0)
        .x_axis_label("flapping frequency (Hz)")
        .y_axis_label("samples")
        .allow_scroll(false)
        .allow_drag(false)
        .show(ui, |plot| {
            plot.bar_chart(BarChart::new("samples", bars).color(palette.wing));
            plot.vline(VLine::new("mean", stats.mean));
            plot.vline(VLine::new("5 % and 95 %", p5));
            plot.vline(VLine::new("5 % and 95 %", p95));
        });
    ui.weak("lines: the 5th percentile, the mean, the 95th percentile");
}
