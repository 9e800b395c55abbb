//! What the panels and the canvas ask of the app. They read the app's
//! state and push commands; [`super::RingwingApp::apply`], once per frame,
//! is the only place that writes the design, the history and the files.

use crate::design::{Design, PrbModel};

use super::{ModelView, Motion};

/// A request from the user interface.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// Accept this design if it validates and solves (one undo step), else
    /// keep the current one and say why.
    Propose(Design),
    /// Open the design read from the file `name` (one undo step): as
    /// [`Command::Propose`], and the file is what the design is then
    /// compared with and named after.
    OpenFile {
        /// The file's name or path, as shown.
        name: String,
        /// The design it holds.
        design: Design,
    },
    /// An edit that runs over several frames (a handle or a value dragged)
    /// begins: the design now is what undo returns to.
    BeginEdit,
    /// The edit's design this frame: solved and shown, or refused with the
    /// reason (kept beside the handle), without a step of history.
    PreviewEdit(Design),
    /// The edit ends: one undo step for all of it.
    EndEdit,
    /// One step back in the history.
    Undo,
    /// One step forward in the history.
    Redo,
    /// Open a shipped design by name (also Reset, with the design's own).
    OpenPreset(String),
    /// Open the design a link's fragment describes (typed into the
    /// browser's address bar); a rejected one opens Design 3 and says why.
    OpenLink(String),
    /// Keep, or stop keeping, the design's mirror symmetry in edits.
    SetSymmetric(bool),
    /// Show the PRB or the FE model in the results and on the canvas.
    SetModel(ModelView),
    /// Analyse the design in this pseudo-rigid-body model (a design option,
    /// so one undo step) and show the PRB results.
    SetPrbModel(PrbModel),
    /// What the canvas animates.
    SetMotion(Motion),
    /// Show the beam model's start-up on the canvas: replayed, or at its
    /// largest amplitude (`peak`).
    ShowFeStartUp {
        /// Whether to show the largest amplitude rather than the replay.
        peak: bool,
    },
    /// Play or pause the animation.
    SetPlaying(bool),
    /// Save the design as JSON (natively at the typed path; in the browser
    /// as a download).
    Save,
    /// Load a design JSON (natively from the typed path; in the browser from
    /// the file picker).
    Load,
    /// Open the file dialog for `Purpose` (natively, at the frame's end;
    /// its answer is carried out when it comes), or in the browser do what
    /// it is for at once: a download, or the file picker.
    OpenDialog(Purpose),
    /// Load the design JSON at this path, one of the recent files
    /// (natively).
    OpenRecent(String),
    /// Run the design checks on the design shown.
    RunChecks,
    /// Set the parameter at `key` (a row of the parameter table) to the
    /// value that puts the PRB flapping mode at `target_hz` (one undo
    /// step), or say why no value does.
    Tune {
        /// The parameter's dotted key.
        key: &'static str,
        /// The flapping frequency wanted, Hz.
        target_hz: f64,
    },
    /// Pin the design shown as the reference the canvas, the plots and the
    /// list of differences compare with (not an edit).
    PinReference,
    /// Stop comparing.
    ClearReference,
}

/// What a file dialog is for (natively; in the browser the export is a
/// download and Open the file picker).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    /// Open the design JSON picked.
    Open,
    /// Save the design as JSON there (and keep saving there).
    SaveAs,
    /// Write the plotted results as CSV, named after the path.
    ExportCsv,
    /// Write the structure to scale as SVG there.
    ExportSvg,
    /// Write the canvas as PNG there (in the browser: the SVG picture drawn
    /// as PNG).
    ExportPng,
}
