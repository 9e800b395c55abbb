//! What each subcommand reports, as plain data, and how a report is written.
//!
//! One function per subcommand computes its report: [`presets`], [`preset`],
//! [`mechanism`], [`modal`], [`sweep`], [`transient`], [`energy`], [`lift`], [`tune`],
//! [`check`], [`sensitivity`], [`map`], [`tolerance`] and [`deck`]. A report holds SI values and no formatting. The [`Report`]
//! trait writes it as text (mm, g, degrees and Hz, for reading), as CSV or
//! as JSON (SI, frequencies in Hz, named `_hz`). Each CSV column is defined
//! once, in [`csv`], and the app's export selects from the same columns.
//!
//! This layer imports no clap and no egui. The command line parses its
//! arguments into a report's inputs and picks the format, and the app
//! writes its plotted results through [`csv::table`].

mod check;
pub mod csv;
mod deck;
mod energy;
mod lift;
mod map;
mod mechanism;
mod modal;
mod presets;
mod sensitivity;
mod sweep;
mod tolerance;
mod transient;
mod tune;

pub use check::{CheckReport, check, limit_text, value_text};
pub use deck::{DeckReport, deck};
pub use energy::{EnergyReport, energy};
pub use lift::{LiftReport, lift};
pub use map::{MapReport, map};
pub use mechanism::{MechanismReport, mechanism};
pub use modal::{MeshSize, ModalReport, modal};
pub use presets::{PresetEntry, PresetReport, PresetsReport, preset, presets};
pub use sensitivity::{SensitivityReport, sensitivity};
pub use sweep::{SweepRange, SweepReport, sweep};
pub use tolerance::{ToleranceReport, tolerance};
pub use transient::{
    DeformedBeam, DeformedShape, StartUpRequest, TransientModel, TransientReport, transient,
};
pub use tune::{TuneReport, tune};

use crate::error::{Error, Result};

/// Which model of a design a report analyses: the analyses' own choice.
pub use crate::analysis::StudyModel as Model;

/// The formats a report is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// For reading: mm, g, degrees and Hz.
    Text,
    /// Comma-separated values, SI units, one row per sample.
    Csv,
    /// One JSON document, SI units.
    Json,
}

impl Format {
    /// `text`, `csv` or `json`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Text => "text",
            Format::Csv => "csv",
            Format::Json => "json",
        }
    }
}

/// A subcommand's result, written in the formats it offers.
///
/// Every report is text; the tables (`sweep`, `transient`) are also CSV,
/// and the analyses JSON. The default [`Report::to_csv`] and
/// [`Report::to_json`] refuse, naming the format.
pub trait Report {
    /// The report for reading: mm, g, degrees and Hz.
    fn to_text(&self) -> String;

    /// The report as one JSON document, SI units, ending in a newline.
    fn to_json(&self) -> Result<String> {
        Err(unavailable(Format::Json))
    }

    /// The report's table as CSV, SI units: a header, then one row per
    /// sample.
    fn to_csv(&self) -> Result<String> {
        Err(unavailable(Format::Csv))
    }

    /// The report in `format`.
    fn write(&self, format: Format) -> Result<String> {
        match format {
            Format::Text => Ok(self.to_text()),
            Format::Csv => self.to_csv(),
            Format::Json => self.to_json(),
        }
    }
}

/// The refusal of a format a report does not offer.
fn unavailable(format: Format) -> Error {
    Error::invalid("format", format.name(), "is not offered by this report")
}

/// `value` as pretty-printed JSON with a final newline. A struct keeps its
/// fields' order; a [`serde_json::Value`] object has its keys sorted.
fn json_text(value: &impl serde::Serialize) -> Result<String> {
    serde_json::to_string_pretty(value)
        .map(|s| s + "\n")
        .map_err(|e| Error::Solver(format!("cannot write JSON: {e}")))
}

/// The name of `design`'s PRB model, as the reports write it: `attached`
/// or `paper`.
fn prb_model_name(design: &crate::design::Design) -> &'static str {
    match design.options.prb_model {
        crate::design::PrbModel::Attached => "attached",
        crate::design::PrbModel::TwoHalves => "paper",
    }
}

/// The actuator's drive in words, forces in mN: the sine's amplitude, or a
/// pulling solenoid's mean pull and its two harmonics (at the drive
/// frequency `drive_hz` and twice it; "f" and "2f" where it is not known
/// yet), so that a designer sees what it excites.
pub fn drive_text(
    signal: &crate::design::DriveSignal,
    force_amplitude: f64,
    drive_hz: Option<f64>,
) -> String {
    let at = |multiple: f64| match drive_hz {
        Some(f) => format!("{:.2} Hz", multiple * f),
        None if multiple == 1.0 => "f".to_owned(),
        None => "2f".to_owned(),
    };
    let mn = |share: f64| 1e3 * force_amplitude * share.abs();
    match signal.waveform {
        crate::design::Waveform::Sine => {
            format!("sine, {:.2} mN at {}", mn(1.0), at(1.0))
        }
        crate::design::Waveform::Pulling => format!(
            "pulling solenoid (bias {:.2}): mean pull {:.2} mN, {:.2} mN at {}, {:.2} mN at {}",
            signal.bias,
            mn(signal.mean()),
            mn(signal.fundamental()),
            at(1.0),
            mn(signal.second_harmonic()),
            at(2.0)
        ),
    }
}
