//! The beam finite-element check in the app: the FE modes and frequency
//! response of the current design, solved without freezing the app
//! (natively on a background thread; in the browser, which has no threads
//! here, one stage per frame: the modes, then the sweep), and the FE mesh
//! drawn in a mode shape by the same renderer.

use std::time::Duration;

use eframe::egui::Color32;
use web_time::Instant;

use crate::analysis::{FeModalAnalysis, fe_frequency_response, fe_modal_analysis};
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
    /// Time the solve took.
    pub solve_time: Duration,
}

/// Points of the app's FE sweep.
const FE_SWEEP_POINTS: usize = 200;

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
    modal: Option<FeModalAnalysis>,
}

impl Job {
    /// What the job is doing, for the progress line.
    pub fn stage(&self) -> &'static str {
        #[cfg(target_arch = "wasm32")]
        if self.modal.is_some() {
            return "frequency response";
        }
        "modes"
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
    Ok(FeResult {
        modal,
        response,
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
                modal: None,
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
            match job.modal.take() {
                None => match fe_modal_analysis(&job.design, MeshDensity::default()) {
                    Ok(m) => job.modal = Some(m),
                    Err(e) => *self = FeState::Failed(e.to_string()),
                },
                Some(modal) => {
                    let response = response(&modal);
                    let solve_time = job.started.elapsed();
                    *self = FeState::Done(Box::new(FeResult {
                        modal,
                        response,
                        solve_time,
                    }));
                }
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
    let model = &result.modal.model;
    let Some(m) = result.modal.modes.get(mode) else {
        return;
    };
    let nodes = &model.frame.nodes;
    let at = |node: usize, k: f64| {
        [
            nodes[node][0] + k * m.shape[3 * node],
            nodes[node][1] + k * m.shape[3 * node + 1],
        ]
    };
    for beam in &model.frame.beams {
        scene.segments.push(Segment {
            a: at(beam.a, 0.0),
            b: at(beam.b, 0.0),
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
            BeamRole::Spar { .. } => (palette.wing, 2.5),
            BeamRole::StrutRod { .. } => (palette.strut, 2.0),
        };
        scene.segments.push(Segment {
            a: at(beam.a, scale),
            b: at(beam.b, scale),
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
