//! The design explorer: one eframe app where dragging the geometry re-solves
//! the pseudo-rigid-body dynamics every frame.
//!
//! The app holds one design and the results solved from it. The panels and
//! the canvas read the app and return [`Command`]s; [`RingwingApp::apply`],
//! once per frame, carries them out and is the only place that writes the
//! design and the history. Every edit (handle, slider, typed value,
//! preset, undo) is validated and solved before it is accepted; a refused
//! edit keeps the last valid design shown and says why. The UI never does
//! physics: it asks `crate::analysis` and draws what comes back.

mod canvas;
mod canvas_view;
mod command;
#[cfg(not(target_arch = "wasm32"))]
mod dialogs;
mod fe_check;
mod fe_view;
mod files;
mod history;
mod map_view;
mod parameters;
mod recorder;
mod refusal;
mod results;
mod sensitivity_view;
mod theme;
mod tolerance_view;
mod top_bar;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use canvas::{End, Handle};
pub use command::{Command, Purpose};
pub use fe_view::ModelView;

use std::time::Duration;

use eframe::egui::{self, Pos2};
use nalgebra::DVector;
use num_complex::Complex64;
use web_time::Instant;

use crate::analysis::{
    Analysis, CheckSettings, DesignChecks, Linearised, PrbStartUp, design_checks, prb_flapping_hz,
    resolve,
};
use crate::design::{Design, from_fragment, preset, to_fragment};
use history::History;
use recorder::Recorder;

/// What the canvas animates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// The steady forced response at the drive frequency.
    Forced,
    /// Mode `i` of the modal analysis (amplitude arbitrary: scaled to 15° of
    /// wing rotation or a tenth of the ring radius).
    Mode(usize),
    /// The start-up transient, replayed.
    StartUp,
}

/// What is kept between runs (eframe persistence).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Saved {
    /// The last design.
    pub design: Design,
    /// The preset it started from.
    pub preset: String,
    /// Edits keep the design's mirror symmetry.
    pub symmetric: bool,
    /// Slow-motion factor: simulated time runs this many times slower.
    pub slow_motion: f64,
    /// Path where Save writes and Load reads the design (natively).
    pub path: String,
    /// The files last saved or opened, most recent first, absolute paths
    /// (natively).
    pub recent: Vec<String>,
}

impl Default for Saved {
    fn default() -> Self {
        Saved {
            design: default_design(),
            preset: "design3".to_owned(),
            symmetric: true,
            slow_motion: 50.0,
            path: "design.json".to_owned(),
            recent: Vec::new(),
        }
    }
}

/// A file's name without its folders, as the picker shows it.
fn file_label(path: &str) -> String {
    path.rsplit(['/', '\\']).next().unwrap_or(path).to_owned()
}

/// Design 3, the app's default. The presets are compiled in and tested, so
/// this cannot fail; should it ever, the bare ring, and failing that the
/// empty placeholder, which does not solve and says so.
fn default_design() -> Design {
    preset("design3")
        .or_else(|_| preset("ring"))
        .unwrap_or_default()
}

/// The results of the accepted design.
pub struct Solved {
    /// Mechanism, linear model and modes.
    pub lin: Linearised,
    /// Modes and frequency response.
    pub analysis: Analysis,
    /// Forced response at the drive frequency, body coordinates.
    pub forced: DVector<Complex64>,
    /// Time the solve took.
    pub solve_time: Duration,
    /// The steady cycle part by part, worked out when a part is first
    /// inspected (`None` inside: an undamped resonance, or it failed).
    pub cycle: std::cell::OnceCell<Option<crate::analysis::SteadyCycle>>,
    /// The wings' quasi-steady lift and power in that cycle, worked out
    /// when first shown (`None` inside: no steady cycle, or it failed).
    pub lift: std::cell::OnceCell<Option<crate::analysis::LiftAndPower>>,
}

impl Solved {
    /// The steady cycle, worked out on first use (`None`: an undamped
    /// resonance, or it failed).
    pub fn steady_cycle(&self) -> Option<&crate::analysis::SteadyCycle> {
        self.cycle
            .get_or_init(|| {
                crate::analysis::steady_cycle(&self.lin, self.analysis.drive_hz)
                    .ok()
                    .flatten()
            })
            .as_ref()
    }
}

/// Wall-clock budget per frame for stepping the transient.
const TRANSIENT_BUDGET: Duration = Duration::from_millis(4);

/// An active drag of a handle on the canvas (the edit it makes is
/// [`Edit`]).
struct Drag {
    handle: Handle,
    /// The handle's position at rest when the drag began, m.
    anchor: [f64; 2],
    /// Where the pointer was pressed, m (the handle follows the pointer's
    /// motion from there, so grabbing it off-centre does not make it jump).
    press: [f64; 2],
    /// The canvas view when the drag began (kept, so that a drag that
    /// changes the ring's size does not rescale under the pointer).
    view: crate::render::View,
    /// Whether the handle moves a tenth of the pointer's motion (Shift
    /// held); toggling it goes on from where the handle was asked to be.
    fine: bool,
    /// Where the pointer's motion since `press` starts from, m: the anchor,
    /// or the point asked for when Shift was last pressed or released.
    base: [f64; 2],
    /// The point the last frame's pointer asked for, m.
    last: [f64; 2],
}

/// An edit running over several frames (a handle or a value dragged).
struct Edit {
    /// The design when it began: what undo returns to.
    start: Design,
    /// Why this frame's design was refused, if it was.
    refused: Option<String>,
}

/// What runs for the design shown: the PRB solve and its start-up, and
/// the beam model's solve.
struct Jobs {
    solved: Option<Solved>,
    /// The PRB start-up, stepped a few milliseconds each frame.
    start_up: Option<Recorder<PrbStartUp>>,
    /// The flapping frequency shown, Hz, for tests.
    shown_flapping_hz: Option<f64>,
    /// The FE solve of `fe_design`.
    fe: fe_view::FeState,
    /// The design the FE state belongs to.
    fe_design: Option<Design>,
    /// The live check of the last settled design's beam-model flapping
    /// frequency, shown beside the PRB model's.
    fe_check: Option<fe_check::FeCheck>,
    /// The last design checks asked for, with the design they checked.
    checks: Option<(Design, Result<DesignChecks, String>)>,
}

/// How the results are shown (not saved).
struct ViewSettings {
    motion: Motion,
    playing: bool,
    /// Displacement exaggeration (1: true scale).
    exaggeration: f64,
    /// Simulated time shown, s.
    sim_time_secs: f64,
    /// Which model the results and mode animation show.
    model_view: ModelView,
    /// Whether the beam model's start-up shows its largest amplitude (the
    /// paper's Fig. 8) rather than replaying.
    fe_peak: bool,
    /// The parameter panel's tuning controls.
    tune: TuneSettings,
    /// Whether the results panel scrolls the design checks into view next
    /// frame (they have just run).
    reveal_checks: bool,
    /// The canvas's zoom and pan per design (by the name the picker shows),
    /// restored when the design is opened again.
    zooms: std::collections::HashMap<String, canvas::CanvasZoom>,
}

/// What the parameter panel's Tune row varies and aims at.
struct TuneSettings {
    /// The parameter to vary, a key of [`crate::design::PARAMETERS`].
    key: &'static str,
    /// The flapping frequency wanted, Hz; `None` until typed (the field
    /// shows the present flapping frequency).
    target_hz: Option<f64>,
}

/// What the last frame drew where, and its timing (for hit tests, the
/// browser test and the timings caption).
struct Layout {
    /// Screen position of each handle in the last frame.
    handle_positions: Vec<(Handle, Pos2)>,
    /// Where the frame and solve times were drawn (tests mask it).
    timings_rect: egui::Rect,
    /// Where the named controls were drawn in the last frame
    /// (the browser test clicks them).
    controls: Vec<(&'static str, egui::Rect)>,
    frame_time: Duration,
    last_frame: Option<Instant>,
    /// What the hovered part's inspection says this frame.
    inspection: Option<String>,
    /// The canvas's view in the last frame.
    view: Option<crate::render::View>,
    /// The handle with keyboard focus in the last frame.
    focused_handle: Option<Handle>,
    /// Where the handles Tab cycles through are gathered (the pointer's
    /// last place near the focused handle).
    tab_anchor: Option<Pos2>,
}

/// What the design shown was opened from: a preset or a file, by the name
/// the picker shows, and its design then (the design is "modified" once it
/// differs).
struct Origin {
    label: String,
    design: Design,
}

impl Origin {
    /// Preset `name`, or `design` where no preset is called so.
    fn preset(name: &str, design: &Design) -> Origin {
        Origin {
            label: name.to_owned(),
            design: preset(name).unwrap_or_else(|_| design.clone()),
        }
    }
}

/// The app: what is saved, the edit path (history, the edit under way,
/// this frame's commands, the last refusal), what runs, how it is shown,
/// and the last frame's layout.
pub struct RingwingApp {
    saved: Saved,
    /// What the design was opened from.
    origin: Origin,
    history: History,
    /// The last refused edit, with its reason.
    message: Option<String>,
    /// What the last command that succeeded has to say (a tuning's
    /// result), until the next edit.
    notice: Option<String>,
    /// The edit under way, if one is.
    edit: Option<Edit>,
    /// A handle being dragged on the canvas.
    drag: Option<Drag>,
    /// What the panels asked for this frame, carried out by
    /// [`RingwingApp::apply`] at its end.
    commands: Vec<Command>,
    jobs: Jobs,
    view: ViewSettings,
    layout: Layout,
    /// Whether the wgpu canvas pipeline is installed.
    wgpu: bool,
    /// The browser page around the app.
    #[cfg(target_arch = "wasm32")]
    page: Option<web::Page>,
    /// The design pinned for comparison.
    reference: Option<Reference>,
    /// The sensitivity chart and its study.
    sensitivity: sensitivity_view::SensitivityView,
    /// The design-space map and its cells.
    map: map_view::MapView,
    /// The tolerance study and its samples.
    tolerance: tolerance_view::ToleranceView,
    /// The file dialog and the PNG export under way (natively).
    #[cfg(not(target_arch = "wasm32"))]
    files: files::FileJobs,
}

/// A design pinned for comparison, with what the views draw of it.
pub struct Reference {
    /// What the picker named the design when it was pinned.
    pub label: String,
    /// The design.
    pub design: Design,
    /// Its mechanism and rest configuration, for the canvas's ghost.
    mechanism: crate::mechanism::Mechanism,
    rest: DVector<f64>,
    /// Its flapping frequency, Hz.
    pub flapping_hz: Option<f64>,
    /// Its frequency response.
    response: crate::analysis::FrequencyResponse,
    /// Its start-up's wing-root rotation, (s, rad) pairs: filled when its
    /// run is complete.
    start_up: Vec<[f64; 2]>,
}

impl Reference {
    /// The design, mechanism and rest configuration the canvas draws.
    fn ghost(&self) -> (&Design, &crate::mechanism::Mechanism, &DVector<f64>) {
        (&self.design, &self.mechanism, &self.rest)
    }
}

impl RingwingApp {
    /// Creates the app, restoring the last design if eframe kept one.
    pub fn new(cc: &eframe::CreationContext<'_>) -> RingwingApp {
        let saved: Saved = cc
            .storage
            .and_then(|s| eframe::get_value(s, eframe::APP_KEY))
            .unwrap_or_default();
        let wgpu = match cc.wgpu_render_state.as_ref() {
            Some(rs) => {
                crate::render::install(rs);
                true
            }
            None => false,
        };
        Self::with_saved(saved, wgpu)
    }

    /// An app on `saved` (for tests and the web entry); `wgpu` tells whether
    /// the canvas pipeline was installed.
    pub fn with_saved(saved: Saved, wgpu: bool) -> RingwingApp {
        let mut app = RingwingApp {
            origin: Origin::preset(&saved.preset, &saved.design),
            saved,
            history: History::default(),
            message: None,
            notice: None,
            edit: None,
            drag: None,
            commands: Vec::new(),
            jobs: Jobs {
                solved: None,
                start_up: None,
                shown_flapping_hz: None,
                checks: None,
                fe: fe_view::FeState::Idle,
                fe_design: None,
                fe_check: None,
            },
            view: ViewSettings {
                motion: Motion::Forced,
                playing: true,
                exaggeration: 1.0,
                sim_time_secs: 0.0,
                model_view: ModelView::Prb,
                fe_peak: false,
                tune: TuneSettings {
                    key: "ring.thickness",
                    target_hz: None,
                },
                reveal_checks: false,
                zooms: std::collections::HashMap::new(),
            },
            layout: Layout {
                handle_positions: Vec::new(),
                timings_rect: egui::Rect::NOTHING,
                controls: Vec::new(),
                frame_time: Duration::ZERO,
                last_frame: None,
                inspection: None,
                view: None,
                focused_handle: None,
                tab_anchor: None,
            },
            wgpu,
            #[cfg(target_arch = "wasm32")]
            page: None,
            reference: None,
            sensitivity: sensitivity_view::SensitivityView::default(),
            map: map_view::MapView::default(),
            tolerance: tolerance_view::ToleranceView::default(),
            #[cfg(not(target_arch = "wasm32"))]
            files: files::FileJobs::default(),
        };
        let design = app.saved.design.clone();
        if let Err(e) = app.solve(design) {
            app.message = Some(format!(
                "the saved design does not solve ({e}); opened Design 3"
            ));
            let _ = app.solve(default_design());
        }
        app
    }

    /// Replaces the kept state (design, preset, settings) and solves it,
    /// clearing the history.
    pub fn replace_saved(&mut self, saved: Saved) {
        let design = saved.design.clone();
        let old = std::mem::replace(&mut self.saved.design, saved.design.clone());
        match self.solve(design) {
            Ok(()) => {
                self.origin = Origin::preset(&saved.preset, &saved.design);
                self.saved = saved;
                self.history = History::default();
                self.message = None;
            }
            Err(e) => {
                self.saved.design = old;
                self.message = Some(format!("the design does not solve: {e}"));
            }
        }
    }

    /// Opens preset `name`.
    pub fn open_preset(&mut self, name: &str) {
        match preset(name) {
            Ok(d) => {
                if self.propose(d.clone()) {
                    self.saved.preset = name.to_owned();
                    self.origin = Origin {
                        label: name.to_owned(),
                        design: d,
                    };
                }
            }
            Err(e) => self.message = Some(e.to_string()),
        }
    }

    /// Opens the design a link's fragment describes (`preset=NAME&key=value…`,
    /// with or without the `#`). A rejected fragment opens Design 3 and the
    /// message says why.
    pub fn open_link(&mut self, fragment: &str) {
        match from_fragment(fragment) {
            Ok((preset, design)) => {
                let saved = Saved {
                    design,
                    preset,
                    ..self.saved.clone()
                };
                self.replace_saved(saved);
            }
            Err(e) => {
                let saved = Saved {
                    design: default_design(),
                    preset: "design3".to_owned(),
                    ..self.saved.clone()
                };
                self.replace_saved(saved);
                self.message = Some(format!(
                    "the link's design was rejected ({e}); opened Design 3"
                ));
            }
        }
    }

    /// The current design as a link fragment (without the `#`), relative to
    /// the preset it started from.
    pub fn link_fragment(&self) -> Option<String> {
        to_fragment(&self.saved.design, &self.saved.preset).ok()
    }

    /// Plays or pauses the animation (paused, the app repaints only on input).
    pub fn set_playing(&mut self, playing: bool) {
        self.view.playing = playing;
    }

    /// The current design.
    pub fn design(&self) -> &Design {
        &self.saved.design
    }

    /// The flapping frequency shown, Hz.
    pub fn flapping_hz(&self) -> Option<f64> {
        self.jobs.shown_flapping_hz
    }

    /// Where the frame and solve times were drawn in the last frame (they
    /// change from run to run; image tests mask them).
    pub fn timings_rect(&self) -> egui::Rect {
        self.layout.timings_rect
    }

    /// Shows the PRB or the FE model in the results and mode animation; the
    /// FE model is solved when first shown for a design.
    pub fn set_model_view(&mut self, view: ModelView) {
        self.view.model_view = view;
    }

    /// The FE flapping frequency, Hz, once the FE model of the current
    /// design is solved.
    pub fn fe_flapping_hz(&self) -> Option<f64> {
        if self.jobs.fe_design.as_ref() != Some(&self.saved.design) {
            return None;
        }
        self.jobs.fe.result()?.modal.flapping_frequency_hz()
    }

    /// The FE start-up's largest wing-root rotation, rad, once the FE model
    /// of the current design is solved.
    pub fn fe_largest_rotation(&self) -> Option<f64> {
        self.fe_flapping_hz()?;
        Some(self.jobs.fe.result()?.start_up_record()?.largest_rotation())
    }

    /// How long the FE solve of the shown design took, s.
    pub fn fe_solve_seconds(&self) -> Option<f64> {
        self.fe_flapping_hz()?;
        Some(self.jobs.fe.result()?.solve_time.as_secs_f64())
    }

    /// Whether the FE model is being solved (its modes, or its start-up).
    pub fn fe_running(&self) -> bool {
        self.jobs.fe.busy()
    }

    /// How long the FE start-up of the shown design took, s (in the
    /// browser, across its frames).
    pub fn fe_start_up_seconds(&self) -> Option<f64> {
        self.fe_flapping_hz()?;
        Some(
            self.jobs
                .fe
                .result()?
                .start_up_record()?
                .compute_time
                .as_secs_f64(),
        )
    }

    /// Keeps the FE solve in step with the design while the FE model is
    /// shown.
    fn step_fe(&mut self) {
        // Not while a handle or a value is being dragged: each frame's
        // design would start a solve that the next frame throws away.
        let dragging = self.edit.is_some();
        if self.view.model_view == ModelView::Fe
            && !dragging
            && self.jobs.fe_design.as_ref() != Some(&self.saved.design)
        {
            self.jobs.fe = fe_view::FeState::start(&self.saved.design);
            self.jobs.fe_design = Some(self.saved.design.clone());
        }
        self.jobs.fe.poll();
    }

    /// Starts the live beam-model check of the design once an edit settles
    /// (not while a handle or value is dragged) while a PRB view shows it
    /// (the FE view solves the beam model itself), and moves it on.
    fn step_fe_check(&mut self) {
        let settled = self.edit.is_none() && self.view.model_view == ModelView::Prb;
        if settled && self.current_fe_check().is_none() {
            self.jobs.fe_check = Some(fe_check::FeCheck::start(&self.saved.design));
        }
        if let Some(check) = self.jobs.fe_check.as_mut() {
            check.poll();
        }
    }

    /// The live beam-model check of the current design, if one is under
    /// way or done.
    fn current_fe_check(&self) -> Option<&fe_check::FeCheck> {
        self.jobs
            .fe_check
            .as_ref()
            .filter(|c| c.design() == &self.saved.design)
    }

    /// The live check's beam-model flapping frequency, Hz, once solved for
    /// the current design.
    pub fn fe_check_hz(&self) -> Option<f64> {
        self.current_fe_check()?.result()?.as_ref().ok().copied()
    }

    /// Where the named controls (`symmetric`, natively `file menu`, in the
    /// browser `save`, `load`, `export csv`, `export svg` and `export png`,
    /// then `model prb`, `model paper`, `model fe`, `tune`, `check`) were
    /// drawn in the last frame.
    pub fn controls(&self) -> &[(&'static str, egui::Rect)] {
        &self.layout.controls
    }

    /// The message of the last refused edit.
    pub fn message(&self) -> Option<&str> {
        self.message.as_deref()
    }

    /// The mode animated, if one is (its index in the mode table).
    pub fn animated_mode(&self) -> Option<usize> {
        match self.view.motion {
            Motion::Mode(i) => Some(i),
            _ => None,
        }
    }

    /// Where the canvas was drawn in the last frame, points.
    pub fn canvas_rect(&self) -> Option<egui::Rect> {
        self.layout.view.map(|v| v.rect)
    }

    /// The sensitivity chart's rows (ranked by the flapping frequency's
    /// derivative), once its study of the design shown is done.
    pub fn sensitivity_rows(&self) -> Option<&[crate::analysis::Sensitivity]> {
        self.sensitivity
            .finished()
            .filter(|j| j.is_of(&self.saved.design))
            .map(sensitivity_view::SensitivityJob::rows)
    }

    /// The design-space map, once every cell is solved: its axes and cells
    /// (row by row, x fastest).
    pub fn design_map(
        &self,
    ) -> Option<(
        &crate::analysis::Axis,
        &crate::analysis::Axis,
        &[crate::analysis::MapCell],
    )> {
        let job = self.map.finished()?;
        let (x, y) = job.axes();
        Some((x, y, job.cells()))
    }

    /// The tolerance study of the design shown, once every sample is
    /// solved, and the sample count and seed it was asked for.
    pub fn tolerance_study(&self) -> Option<(&crate::analysis::ToleranceStudy, (usize, u64))> {
        self.tolerance
            .finished()
            .filter(|j| j.is_of(&self.saved.design))
            .and_then(|j| j.study().ok())
            .map(|s| (s, self.tolerance.request()))
    }

    /// The recent files the File menu lists, most recent first.
    pub fn recent_files(&self) -> &[String] {
        &self.saved.recent
    }

    /// The canvas's zoom over the fitted view and the world point at its
    /// centre (m) for the design shown.
    pub fn canvas_zoom(&self) -> (f64, [f64; 2]) {
        let z = self
            .view
            .zooms
            .get(&self.saved.preset)
            .copied()
            .unwrap_or_default();
        (z.zoom, z.centre)
    }

    /// Screen position of `handle` in the last frame.
    pub fn handle_position(&self, handle: Handle) -> Option<Pos2> {
        self.layout
            .handle_positions
            .iter()
            .find(|(h, _)| *h == handle)
            .map(|(_, p)| *p)
    }

    /// Solves `design` and makes it current; the design is unchanged on error.
    fn solve(&mut self, design: Design) -> crate::Result<()> {
        let t0 = Instant::now();
        let resolved = resolve(&design)?;
        let solve_time = t0.elapsed();
        // The mode animated follows its shape through the edit, not its rank.
        if let Motion::Mode(i) = self.view.motion
            && let Some(old) = self.jobs.solved.as_ref()
            && let Some(shape) = old.lin.modal.modes.get(i).map(|m| &m.shape)
            && let Some((j, _)) = resolved
                .lin
                .modal
                .most_like(shape, &resolved.lin.linear.system.mass_matrix())
        {
            self.view.motion = Motion::Mode(j);
        }
        self.jobs.shown_flapping_hz = resolved.lin.modal.flapping_frequency_hz();
        self.jobs.start_up = Some(Recorder::new(resolved.start_up));
        self.jobs.solved = Some(Solved {
            lin: resolved.lin,
            analysis: resolved.analysis,
            forced: resolved.forced,
            solve_time,
            cycle: std::cell::OnceCell::new(),
            lift: std::cell::OnceCell::new(),
        });
        self.saved.design = design;
        if let Motion::Mode(i) = self.view.motion
            && self
                .jobs
                .solved
                .as_ref()
                .is_none_or(|s| i >= s.analysis.modal.modes.len())
        {
            self.view.motion = Motion::Forced;
        }
        Ok(())
    }

    /// Accepts `candidate` if it validates and solves, recording the old
    /// design for undo; otherwise keeps the current design and shows why.
    /// Returns whether it was accepted.
    pub fn propose(&mut self, candidate: Design) -> bool {
        if candidate == self.saved.design {
            return true;
        }
        let previous = self.saved.design.clone();
        self.notice = None;
        match self.solve(candidate) {
            Ok(()) => {
                self.history.record(previous);
                self.message = None;
                true
            }
            Err(e) => {
                self.message = Some(refusal::refusal_text(&e));
                false
            }
        }
    }

    /// Carries out `command` (see [`Command`]).
    pub fn apply(&mut self, command: Command) {
        match command {
            Command::Propose(design) => {
                self.propose(design);
            }
            Command::OpenFile { name, design } => {
                if self.propose(design.clone()) {
                    self.notice = Some(format!("opened {name}"));
                    self.origin = Origin {
                        label: file_label(&name),
                        design,
                    };
                }
            }
            Command::BeginEdit => {
                self.edit = Some(Edit {
                    start: self.saved.design.clone(),
                    refused: None,
                });
            }
            Command::PreviewEdit(design) => {
                self.notice = None;
                let refused = self.solve(design).err().map(|e| refusal::refusal_text(&e));
                self.message.clone_from(&refused);
                if let Some(edit) = self.edit.as_mut() {
                    edit.refused = refused;
                }
            }
            Command::EndEdit => {
                if let Some(edit) = self.edit.take()
                    && edit.start != self.saved.design
                {
                    self.history.record(edit.start);
                }
            }
            Command::Undo => self.undo(),
            Command::Redo => self.redo(),
            Command::OpenPreset(name) => self.open_preset(&name),
            Command::OpenLink(fragment) => self.open_link(&fragment),
            Command::SetSymmetric(on) => self.saved.symmetric = on,
            Command::SetModel(view) => self.view.model_view = view,
            Command::SetPrbModel(model) => {
                let mut design = self.saved.design.clone();
                design.options.prb_model = model;
                if self.propose(design) {
                    self.view.model_view = ModelView::Prb;
                }
            }
            Command::SetMotion(motion) => self.view.motion = motion,
            Command::ShowFeStartUp { peak } => {
                self.view.motion = Motion::StartUp;
                self.view.fe_peak = peak;
            }
            Command::SetPlaying(playing) => self.view.playing = playing,
            Command::Save => files::save(self),
            Command::Load => files::load(self),
            Command::OpenDialog(purpose) => files::request(self, purpose),
            Command::OpenRecent(path) => {
                self.saved.path = path;
                files::load(self);
            }
            Command::Tune { key, target_hz } => self.tune(key, target_hz),
            Command::PinReference => self.pin_reference(),
            Command::ClearReference => {
                self.reference = None;
                self.notice = Some("stopped comparing".to_owned());
            }
            Command::RunChecks => {
                let design = self.saved.design.clone();
                let checks =
                    design_checks(&design, CheckSettings::default()).map_err(|e| e.to_string());
                self.jobs.checks = Some((design, checks));
                self.view.reveal_checks = true;
            }
        }
    }

    /// Tunes the parameter at `key` so that the design's PRB flapping mode
    /// sits at `target_hz` (one undo step), saying what it set; or keeps
    /// the design and says why no value does.
    fn tune(&mut self, key: &'static str, target_hz: f64) {
        if self.edit.is_some() {
            return;
        }
        self.view.tune.target_hz = Some(target_hz);
        match crate::analysis::tune(&self.saved.design, key, target_hz, &prb_flapping_hz) {
            Ok(tuned) => {
                if self.propose(tuned.design) {
                    let shown = crate::design::parameter(key).map_or_else(
                        || tuned.value.to_string(),
                        |p| format!("{:.4} {}", p.scale * tuned.value, p.unit),
                    );
                    self.notice = Some(format!(
                        "tuned {key} to {shown}: flapping mode at {:.3} Hz",
                        tuned.flapping_frequency_hz
                    ));
                }
            }
            Err(e) => self.message = Some(e.to_string()),
        }
    }

    /// The design checks and whether they are of the design shown (`false`:
    /// the design changed since they ran); `None` before any ran.
    pub fn checks(&self) -> Option<(&Result<DesignChecks, String>, bool)> {
        self.jobs
            .checks
            .as_ref()
            .map(|(design, checks)| (checks, design == &self.saved.design))
    }

    /// The name of what the design was opened from, as the picker shows
    /// it: a preset, or the file it was loaded from or saved to.
    pub fn origin(&self) -> &str {
        &self.origin.label
    }

    /// The design as it was opened or last saved.
    pub fn origin_design(&self) -> &Design {
        &self.origin.design
    }

    /// Whether the design differs from what it was opened from.
    pub fn modified(&self) -> bool {
        self.saved.design != self.origin.design
    }

    /// The design now is what `name` (a file it was saved to) holds.
    fn saved_as(&mut self, name: &str) {
        self.origin = Origin {
            label: file_label(name),
            design: self.saved.design.clone(),
        };
    }

    /// Carries out a file dialog's answer: `path` for `purpose`, or
    /// nothing when it was cancelled (or no dialog could be shown).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn answer_dialog(&mut self, purpose: Purpose, path: Option<std::path::PathBuf>) {
        let Some(path) = path else {
            self.notice = Some("no file chosen".to_owned());
            return;
        };
        let Some(path) = path.to_str().map(str::to_owned) else {
            self.message = Some(format!(
                "cannot use {}: its path is not UTF-8",
                path.display()
            ));
            return;
        };
        match purpose {
            Purpose::Open => {
                self.saved.path = path;
                files::load(self);
            }
            Purpose::SaveAs => {
                self.saved.path = path;
                files::save(self);
            }
            Purpose::ExportCsv => files::export_csv(self, &path),
            Purpose::ExportSvg => files::export_svg(self, &path),
            Purpose::ExportPng => files::export_png(self, &path),
        }
    }

    /// What the last successful command has to say, if anything.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// Carries out the commands the panels gave this frame, in order.
    fn apply_commands(&mut self) {
        for command in std::mem::take(&mut self.commands) {
            self.apply(command);
        }
    }

    /// Undoes the last edit (not while a handle is being dragged).
    pub fn undo(&mut self) {
        self.step_history(true);
    }

    /// Redoes the last undone edit (not while a handle is being dragged).
    pub fn redo(&mut self) {
        self.step_history(false);
    }

    /// One step back (`back`) or forward in the history; a design that no
    /// longer solves (it did before) leaves the history as it was.
    fn step_history(&mut self, back: bool) {
        if self.edit.is_some() {
            return;
        }
        let current = self.saved.design.clone();
        let before = self.history.clone();
        let target = if back {
            self.history.undo(&current)
        } else {
            self.history.redo(&current)
        };
        if let Some(d) = target
            && let Err(e) = self.solve(d)
        {
            self.history = before;
            self.message = Some(e.to_string());
        }
    }

    /// Steps the start-up transient to its end (for tests and exports that
    /// must not depend on frame timing).
    pub fn finish_start_up(&mut self) {
        while self.jobs.start_up.as_ref().is_some_and(|j| !j.done()) {
            self.step_start_up();
        }
    }

    /// Steps the start-up transient within the frame's budget.
    fn step_start_up(&mut self) {
        if let Some(job) = self.jobs.start_up.as_mut() {
            // Never cancelled: a new design replaces the job instead.
            let _ = job.advance(Some(TRANSIENT_BUDGET), &|| false);
            // A reference pinned before its start-up was done takes it once
            // it is (while the design is still the reference's).
            if let Some(reference) = self.reference.as_mut()
                && reference.start_up.is_empty()
                && job.done()
                && reference.design == self.saved.design
            {
                reference.start_up = job.rotations();
            }
        }
    }

    /// Pins the design shown as the reference, with its solved results.
    fn pin_reference(&mut self) {
        let Some(solved) = &self.jobs.solved else {
            self.message = Some("nothing to pin: the design has not been solved".to_owned());
            return;
        };
        let start_up = self
            .jobs
            .start_up
            .as_ref()
            .filter(|job| job.done())
            .map(|job| job.rotations())
            .unwrap_or_default();
        self.reference = Some(Reference {
            label: self.origin.label.clone(),
            design: self.saved.design.clone(),
            mechanism: solved.lin.mechanism.clone(),
            rest: solved.lin.linear.system.rest().clone(),
            flapping_hz: solved.lin.flapping_hz().ok(),
            response: solved.analysis.response.clone(),
            start_up,
        });
        self.notice = Some(format!(
            "pinned {} as the reference: edit to compare",
            self.origin.label
        ));
    }

    /// The handle with keyboard focus in the last frame.
    pub fn focused_handle(&self) -> Option<Handle> {
        self.layout.focused_handle
    }

    /// Where the world point `p` (m) was on screen in the last frame.
    pub fn to_screen(&self, p: [f64; 2]) -> Option<Pos2> {
        self.layout.view.map(|v| v.to_screen(p))
    }

    /// What the inspection of the part under the pointer says, if the
    /// pointer is over one.
    pub fn inspection(&self) -> Option<&str> {
        self.layout.inspection.as_deref()
    }

    /// The design pinned for comparison.
    pub fn reference(&self) -> Option<&Reference> {
        self.reference.as_ref()
    }

    /// The configuration the canvas shows now.
    fn shown_configuration(&self) -> Option<DVector<f64>> {
        let solved = self.jobs.solved.as_ref()?;
        let q0 = solved.lin.linear.system.rest().clone();
        let k = self.view.exaggeration;
        match self.view.motion {
            Motion::Forced => {
                let w =
                    2.0 * std::f64::consts::PI * solved.analysis.drive_hz * self.view.sim_time_secs;
                let e = Complex64::new(w.cos(), w.sin());
                Some(&q0 + solved.forced.map(|z| (z * e).im * k))
            }
            Motion::Mode(i) => {
                let mode = solved.analysis.modal.modes.get(i)?;
                let root = solved
                    .lin
                    .linear
                    .wing_root_rows
                    .first()
                    .map_or(0.0, |r| r.dot(&mode.reduced_shape).abs());
                // Rigid modes carry no wing-root rotation (only round-off).
                let scale = if root > 1e-6 * mode.reduced_shape.norm() {
                    15f64.to_radians() / root
                } else {
                    let largest = mode.shape.amax().max(1e-12);
                    0.1 * self.saved.design.ring.radius / largest
                } * k;
                let w = 2.0
                    * std::f64::consts::PI
                    * mode.frequency_hz.max(1.0)
                    * self.view.sim_time_secs;
                Some(&q0 + &mode.shape * (scale * w.sin()))
            }
            Motion::StartUp => {
                let job = self.jobs.start_up.as_ref()?;
                let frame = job.frame_at(self.view.sim_time_secs)?;
                let q = DVector::from_iterator(frame.len(), frame.iter().map(|&x| f64::from(x)));
                if q.len() != q0.len() {
                    return None;
                }
                Some(&q0 + (q - &q0) * k)
            }
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        if ctx.text_edit_focused() {
            return; // a text field's own undo
        }
        let undo = egui::KeyboardShortcut::new(egui::Modifiers::COMMAND, egui::Key::Z);
        let redo = egui::KeyboardShortcut::new(
            egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
            egui::Key::Z,
        );
        let redo_y = egui::KeyboardShortcut::new(egui::Modifiers::COMMAND, egui::Key::Y);
        let save = egui::KeyboardShortcut::new(egui::Modifiers::COMMAND, egui::Key::S);
        let save_as = egui::KeyboardShortcut::new(
            egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
            egui::Key::S,
        );
        let open = egui::KeyboardShortcut::new(egui::Modifiers::COMMAND, egui::Key::O);
        if ctx.input_mut(|i| i.consume_shortcut(&redo) || i.consume_shortcut(&redo_y)) {
            self.commands.push(Command::Redo);
        } else if ctx.input_mut(|i| i.consume_shortcut(&undo)) {
            self.commands.push(Command::Undo);
        } else if ctx.input_mut(|i| i.consume_shortcut(&save_as)) {
            self.commands.push(Command::OpenDialog(Purpose::SaveAs));
        } else if ctx.input_mut(|i| i.consume_shortcut(&save)) {
            self.commands.push(Command::Save);
        } else if ctx.input_mut(|i| i.consume_shortcut(&open)) {
            self.commands.push(Command::OpenDialog(Purpose::Open));
        }
    }
}

impl eframe::App for RingwingApp {
    fn logic(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        let now = Instant::now();
        if let Some(last) = self.layout.last_frame {
            self.layout.frame_time = now - last;
            if self.view.playing {
                let dt = (now - last).as_secs_f64().min(0.1);
                self.view.sim_time_secs += dt / self.saved.slow_motion.max(1.0);
            }
        }
        self.layout.last_frame = Some(now);
        self.shortcuts(ctx);
        #[cfg(not(target_arch = "wasm32"))]
        files::receive(self, ctx);
        files::open_dropped(self, ctx);
        #[cfg(target_arch = "wasm32")]
        web::each_frame(self);
        self.step_start_up();
        self.step_fe();
        self.step_fe_check();
        let checking = self
            .jobs
            .fe_check
            .as_ref()
            .is_some_and(|c| c.result().is_none());
        let computing =
            self.jobs.start_up.as_ref().is_some_and(|j| !j.done()) || self.fe_running() || checking;
        if self.view.playing || computing {
            ctx.request_repaint();
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        // Side panels that leave the canvas room on a tablet as on a laptop.
        let width = ui.available_width();
        top_bar::top_bar_ui(self, ui);
        egui::Panel::left("parameters")
            .resizable(true)
            .default_size((0.24 * width).clamp(190.0, 300.0))
            .show(ui, |ui| parameters::parameters_ui(self, ui));
        egui::Panel::right("results")
            .resizable(true)
            .default_size((0.33 * width).clamp(240.0, 420.0))
            .show(ui, |ui| results::results_ui(self, ui));
        egui::CentralPanel::default().show(ui, |ui| canvas_view::canvas_ui(self, ui));
        files::drop_hint(ui.ctx());
        self.apply_commands();
        #[cfg(not(target_arch = "wasm32"))]
        files::start_requests(self, ui.ctx());
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, eframe::APP_KEY, &self.saved);
    }

    /// In the browser, the design is written to local storage every second:
    /// eframe 0.37 listens for an `onbeforeunload` event, which no browser
    /// sends (the event is `beforeunload`), so it never saves on close.
    #[cfg(target_arch = "wasm32")]
    fn auto_save_interval(&self) -> Duration {
        Duration::from_secs(1)
    }
}

/// Opens the app in a native window.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("ringwing")
            .with_inner_size([1280.0, 800.0]),
        ..Default::default()
    };
    eframe::run_native(
        "ringwing",
        options,
        Box::new(|cc| Ok(Box::new(RingwingApp::new(cc)))),
    )
}
