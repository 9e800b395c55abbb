//! The live beam-model check: once an edit settles, the beam model's
//! flapping frequency of the design, solved in the background (natively on
//! a thread; in the browser, which has no threads here, in the frame after
//! the edit), for the results header beside the PRB model's.

use crate::analysis::fe_flapping_hz;
use crate::design::Design;
use crate::fe::MeshDensity;

/// The beam model's flapping frequency of `design`, Hz, or why there is
/// none.
fn flapping_hz(design: &Design) -> Result<f64, String> {
    fe_flapping_hz(design, MeshDensity::default()).map_err(|e| e.to_string())
}

/// The check of one design.
pub struct FeCheck {
    design: Design,
    state: State,
}

enum State {
    /// Natively: the thread's answer to come.
    #[cfg(not(target_arch = "wasm32"))]
    Running(std::sync::mpsc::Receiver<Result<f64, String>>),
    /// In the browser: to be solved at the next poll.
    #[cfg(target_arch = "wasm32")]
    Pending,
    Done(Result<f64, String>),
}

impl FeCheck {
    /// Starts the check of `design`.
    pub fn start(design: &Design) -> FeCheck {
        #[cfg(not(target_arch = "wasm32"))]
        let state = {
            let (sender, receiver) = std::sync::mpsc::channel();
            let copy = design.clone();
            std::thread::spawn(move || {
                // Nobody waiting any more (the design changed) is fine.
                let _ = sender.send(flapping_hz(&copy));
            });
            State::Running(receiver)
        };
        #[cfg(target_arch = "wasm32")]
        let state = State::Pending;
        FeCheck {
            design: design.clone(),
            state,
        }
    }

    /// The design checked.
    pub fn design(&self) -> &Design {
        &self.design
    }

    /// Moves the check on: collects the thread's answer, or in the browser
    /// solves it.
    pub fn poll(&mut self) {
        match &self.state {
            #[cfg(not(target_arch = "wasm32"))]
            State::Running(receiver) => match receiver.try_recv() {
                Ok(result) => self.state = State::Done(result),
                Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                    self.state = State::Done(Err("the beam-model check stopped".to_owned()));
                }
                Err(std::sync::mpsc::TryRecvError::Empty) => {}
            },
            #[cfg(target_arch = "wasm32")]
            State::Pending => self.state = State::Done(flapping_hz(&self.design)),
            State::Done(_) => {}
        }
    }

    /// The beam model's flapping frequency (Hz) or why there is none, once
    /// solved.
    pub fn result(&self) -> Option<&Result<f64, String>> {
        match &self.state {
            State::Done(result) => Some(result),
            _ => None,
        }
    }
}

/// The header's line comparing the PRB model's flapping frequency `prb_hz`
/// with the check: "FE 22.63 Hz, PRB +0.1 %", or that it runs or failed.
pub fn summary(check: Option<&FeCheck>, prb_hz: f64) -> String {
    match check.and_then(FeCheck::result) {
        Some(Ok(fe_hz)) => format!(
            "FE {fe_hz:.2} Hz, PRB {:+.1} %",
            100.0 * (prb_hz - fe_hz) / fe_hz
        ),
        Some(Err(e)) => format!("FE check: {e}"),
        None => "FE check running".to_owned(),
    }
}
