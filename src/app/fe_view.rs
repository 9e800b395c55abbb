//! The beam finite-element check in the app: the FE modes, frequency
//! response and nonlinear start-up of the current design, solved without
//! freezing the app (natively on a background thread; in the browser, which
//! has no threads here, in stages across frames: the modes, the sweep, then
//! the start-up a frame's budget at a time), and the FE mesh drawn in a mode
//! shape, replaying the start-up, or at the start-up's largest amplitude by
//! the same renderer.

use std::time::Duration;

use eframe::egui::Color32;
use web_time::Instant;

use crate::analysis::{FeModalAnalysis, FeStartUp, fe_frequency_response, fe_modal_analysis};
use crate::design::Design;
use crate::fe::{BeamRole, MeshDensity};
use crate::prb::FrequencyResponse;
use crate::render::{Scene, Segment};

use super::theme::Palette;

/// Which model the results panel and the mode animation show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelView {
    /// The pseudo-rigid-body model (solved on every change).
    Prb,
    /// The beam finite-element model (solved on demand).
    Fe,
}

/// The solved beam model of one design.
pub struct FeResult {
    /// Its modes.
    pub modal: FeModalAnalysis,
    /// Its response from half to one and a half times the FE flapping
    /// frequency.
    pub response: Option<FrequencyResponse>,
    /// Its start-up from rest at the design's drive frequency or else the
    /// FE flapping frequency, as far as it got.
    pub start_up: Option<FeStartUpRecord>,
    /// Time the solve took.
    pub solve_time: Duration,
}

/// The beam model's start-up as the app shows it.
pub struct FeStartUpRecord {
    /// (time s, wing-root rotation rad), one per step.
    pub samples: Vec<[f64; 2]>,
    /// Each step's nodal displacements (u, v per node, m; f32 to keep the
    /// record light).
    pub frames: Vec<Vec<f32>>,
    /// Index into `frames` of the largest amplitude.
    pub peak: usize,
    /// Drive frequency, Hz.
    pub drive_hz: f64,
    /// Time step, s.
    pub step: f64,
    /// Why it stopped short of its duration, if it did.
    pub failure: Option<String>,
}

impl FeStartUpRecord {
    /// Largest wing-root rotation, rad.
    pub fn largest_rotation(&self) -> f64 {
        self.samples.iter().map(|s| s[1].abs()).fold(0.0, f64::max)
    }
}

/// Points of the app's FE sweep.
const FE_SWEEP_POINTS: usize = 200;

/// Duration of the app's FE start-up, s (the paper's Fig. 9).
pub const FE_START_UP_SECONDS: f64 = 0.5;

/// Share of a browser frame the FE start-up may take.
#[cfg(target_arch = "wasm32")]
const START_UP_BUDGET: Duration = Duration::from_millis(50);

/// A start-up being stepped and recorded.
struct Recorder {
    run: FeStartUp,
    frames: Vec<Vec<f32>>,
}

impl Recorder {
    fn new(modal: &FeModalAnalysis, design: &Design) -> Result<Recorder, String> {
        // At the design's drive frequency, or else the FE flapping
        // frequency, as the command line's `transient --model fe`.
        let run =
            FeStartUp::new(modal, design, FE_START_UP_SECONDS, None).map_err(|e| e.to_string())?;
        let mut r = Recorder {
            frames: Vec::new(),
            run,
        };
        r.record();
        Ok(r)
    }

    fn record(&mut self) {
        let u = self.run.displacements();
        self.frames.push(
            (0..u.len() / 3)
                .flat_map(|n| [u[3 * n] as f32, u[3 * n + 1] as f32])
                .collect(),
        );
    }

    /// Steps until finished, failed, or `budget` is spent; true when done
    /// either way.
    fn advance(&mut self, budget: Option<Duration>) -> Result<bool, String> {
        let t0 = Instant::now();
        while !self.run.is_finished() {
            if budget.is_some_and(|b| t0.elapsed() >= b) {
                return Ok(false);
            }
            self.run.advance(1).map_err(|e| e.to_string())?;
            self.record();
        }
        Ok(true)
    }

    fn finish(self, failure: Option<String>) -> FeStartUpRecord {
        FeStartUpRecord {
            samples: self
                .run
                .samples()
                .iter()
                .map(|s| [s.time, s.wing_root_rotation])
                .collect(),
            frames: self.frames,
            peak: self.run.peak_sample(),
            drive_hz: self.run.drive_hz(),
            step: self.run.time_step(),
            failure,
        }
    }
}

/// The start-up of `modal`'s model, run to its end or its failure.
#[cfg(not(target_arch = "wasm32"))]
fn start_up(modal: &FeModalAnalysis, design: &Design) -> Option<FeStartUpRecord> {
    let mut r = Recorder::new(modal, design).ok()?;
    let failure = r.advance(None).err();
    Some(r.finish(failure))
}

/// Where the FE solve of the current design stands.
pub enum FeState {
    /// Not asked for since the design last changed.
    Idle,
    /// Solving; `stage` says what.
    Running(Box<Job>),
    /// Solved.
    Done(Box<FeResult>),
    /// Refused or failed, with the reason.
    Failed(String),
}

/// A running FE solve.
pub struct Job {
    started: Instant,
    #[cfg(not(target_arch = "wasm32"))]
    receiver: std::sync::mpsc::Receiver<Result<FeResult, String>>,
    #[cfg(target_arch = "wasm32")]
    design: Design,
    #[cfg(target_arch = "wasm32")]
    stage: Stage,
}

/// Where a browser FE solve is.
#[cfg(target_arch = "wasm32")]
enum Stage {
    Modes,
    Sweep(FeModalAnalysis),
    StartUp(Box<(FeModalAnalysis, Option<FrequencyResponse>, Recorder)>),
    Between,
}

impl Job {
    /// What the job is doing, for the progress line.
    pub fn stage(&self) -> String {
        #[cfg(target_arch = "wasm32")]
        match &self.stage {
            Stage::Sweep(_) => return "frequency response".to_owned(),
            Stage::StartUp(s) => {
                return format!("start-up, {:.0} %", 100.0 * s.2.run.progress());
            }
            Stage::Modes | Stage::Between => {}
        }
        #[cfg(not(target_arch = "wasm32"))]
        return "modes, frequency response, start-up".to_owned();
        #[cfg(target_arch = "wasm32")]
        "modes".to_owned()
    }

    /// Seconds since the job started.
    pub fn elapsed(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }
}

fn response(modal: &FeModalAnalysis) -> Option<FrequencyResponse> {
    let f = modal.flapping_frequency_hz()?;
    fe_frequency_response(modal, 0.5 * f, 1.5 * f, FE_SWEEP_POINTS).ok()
}

#[cfg(not(target_arch = "wasm32"))]
fn solve(design: &Design) -> Result<FeResult, String> {
    let t0 = Instant::now();
    let modal = fe_modal_analysis(design, MeshDensity::default()).map_err(|e| e.to_string())?;
    let response = response(&modal);
    let start_up = start_up(&modal, design);
    Ok(FeResult {
        modal,
        response,
        start_up,
        solve_time: t0.elapsed(),
    })
}

impl FeState {
    /// Starts solving `design`.
    pub fn start(design: &Design) -> FeState {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let (sender, receiver) = std::sync::mpsc::channel();
            let design = design.clone();
            let spawned = std::thread::Builder::new()
                .name("ringwing FE solve".to_owned())
                .spawn(move || {
                    let _ = sender.send(solve(&design));
                });
            match spawned {
                Ok(_) => FeState::Running(Box::new(Job {
                    started: Instant::now(),
                    receiver,
                })),
                Err(e) => FeState::Failed(format!("cannot start the FE solve: {e}")),
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            FeState::Running(Box::new(Job {
                started: Instant::now(),
                design: design.clone(),
                stage: Stage::Modes,
            }))
        }
    }

    /// Moves a running solve on: natively, collects the thread's result if
    /// it is there; in the browser, runs the next stage.
    pub fn poll(&mut self) {
        let FeState::Running(job) = self else {
            return;
        };
        #[cfg(not(target_arch = "wasm32"))]
        {
            use std::sync::mpsc::TryRecvError;
            match job.receiver.try_recv() {
                Ok(Ok(result)) => *self = FeState::Done(Box::new(result)),
                Ok(Err(e)) => *self = FeState::Failed(e),
                Err(TryRecvError::Empty) => {}
                Err(TryRecvError::Disconnected) => {
                    *self = FeState::Failed("the FE solve stopped".to_owned());
                }
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            match std::mem::replace(&mut job.stage, Stage::Between) {
                Stage::Modes | Stage::Between => {
                    match fe_modal_analysis(&job.design, MeshDensity::default()) {
                        Ok(m) => job.stage = Stage::Sweep(m),
                        Err(e) => *self = FeState::Failed(e.to_string()),
                    }
                }
                Stage::Sweep(modal) => {
                    let response = response(&modal);
                    match Recorder::new(&modal, &job.design) {
                        Ok(r) => job.stage = Stage::StartUp(Box::new((modal, response, r))),
                        Err(_) => {
                            let solve_time = job.started.elapsed();
                            *self = FeState::Done(Box::new(FeResult {
                                modal,
                                response,
                                start_up: None,
                                solve_time,
                            }));
                        }
                    }
                }
                Stage::StartUp(mut s) => match s.2.advance(Some(START_UP_BUDGET)) {
                    Ok(false) => job.stage = Stage::StartUp(s),
                    done => {
                        let (modal, response, recorder) = *s;
                        let solve_time = job.started.elapsed();
                        *self = FeState::Done(Box::new(FeResult {
                            modal,
                            response,
                            start_up: Some(recorder.finish(done.err())),
                            solve_time,
                        }));
                    }
                },
            }
        }
    }

    /// The result, when solved.
    pub fn result(&self) -> Option<&FeResult> {
        match self {
            FeState::Done(r) => Some(r),
            _ => None,
        }
    }
}

/// The FE mesh displaced by `scale` × mode `mode`'s shape (m) into `scene`;
/// the undeformed mesh as a ghost first.
pub fn mode_scene(
    result: &FeResult,
    mode: usize,
    scale: f64,
    palette: &Palette,
    scene: &mut Scene,
) {
    let Some(m) = result.modal.modes.get(mode) else {
        return;
    };
    deformed_scene(
        result,
        &|node| [m.shape[3 * node] * scale, m.shape[3 * node + 1] * scale],
        palette,
        scene,
    );
}

/// The FE mesh in start-up frame `frame`, displacements times `scale`,
/// into `scene`; the undeformed mesh as a ghost first.
pub fn start_up_scene(
    result: &FeResult,
    record: &FeStartUpRecord,
    frame: usize,
    scale: f64,
    palette: &Palette,
    scene: &mut Scene,
) {
    let Some(u) = record.frames.get(frame) else {
        return;
    };
    let at = |node: usize| {
        [
            f64::from(u.get(2 * node).copied().unwrap_or(0.0)) * scale,
            f64::from(u.get(2 * node + 1).copied().unwrap_or(0.0)) * scale,
        ]
    };
    deformed_scene(result, &at, palette, scene);
}

/// The FE mesh with each node moved by `displacement(node)` (m) into
/// `scene`, after the undeformed mesh as a ghost.
fn deformed_scene(
    result: &FeResult,
    displacement: &dyn Fn(usize) -> [f64; 2],
    palette: &Palette,
    scene: &mut Scene,
) {
    let model = &result.modal.model;
    let nodes = &model.frame.nodes;
    let at = |node: usize, moved: bool| {
        let d = if moved {
            displacement(node)
        } else {
            [0.0, 0.0]
        };
        [nodes[node][0] + d[0], nodes[node][1] + d[1]]
    };
    for beam in &model.frame.beams {
        scene.segments.push(Segment {
            a: at(beam.a, false),
            b: at(beam.b, false),
            width: 1.0,
            color: palette.ghost,
        });
    }
    for (beam, role) in model.frame.beams.iter().zip(&model.roles) {
        let (color, width): (Color32, f32) = match role {
            BeamRole::Ring => (palette.ink, 2.0),
            BeamRole::WingFlexure { .. } | BeamRole::StrutFlexure { .. } => {
                (palette.handle_active, 2.0)
            }
            BeamRole::Spar { .. } | BeamRole::Bracket { .. } => (palette.wing, 2.5),
            BeamRole::StrutRod { .. } => (palette.strut, 2.0),
        };
        scene.segments.push(Segment {
            a: at(beam.a, true),
            b: at(beam.b, true),
            width,
            color,
        });
    }
}

/// The amplitude (m per unit modal coordinate) that shows mode `mode` with
/// its largest translation at a tenth of the ring radius `radius` (m).
pub fn mode_scale(result: &FeResult, mode: usize, radius: f64) -> f64 {
    let Some(m) = result.modal.modes.get(mode) else {
        return 0.0;
    };
    let largest = (0..m.shape.len() / 3)
        .map(|n| m.shape[3 * n].hypot(m.shape[3 * n + 1]))
        .fold(0.0, f64::max)
        .max(1e-12);
    0.1 * radius / largest
}
