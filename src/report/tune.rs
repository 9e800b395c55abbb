//! `tune`: the value of one parameter that puts the flapping mode at a
//! target frequency.

use serde_json::json;

use crate::analysis::{Tuning, fe_flapping_hz, prb_flapping_hz, tune as tune_design};
use crate::design::{Design, parameter};
use crate::error::Result;

use super::{Model, Report, json_text, prb_model_name};

/// A tuned parameter and the model it was tuned in.
#[derive(Debug, Clone, PartialEq)]
pub struct TuneReport {
    /// The search's result.
    pub tuning: Tuning,
    /// `prb` or `fe`, as `modal --json` names the model.
    pub model: &'static str,
    /// The PRB model's name where `model` is `prb`: `attached` or `paper`.
    pub prb_model: Option<&'static str>,
}

/// Tunes `key` of `design` so that `model`'s flapping frequency is
/// `target_hz` ([`crate::analysis::tune`]).
pub fn tune(design: &Design, key: &str, target_hz: f64, model: Model) -> Result<TuneReport> {
    let (tuning, model, prb_model) = match model {
        Model::Prb => {
            let tuning = tune_design(design, key, target_hz, &prb_flapping_hz)?;
            (tuning, "prb", Some(prb_model_name(design)))
        }
        Model::Fe(density) => {
            let solve = move |d: &Design| fe_flapping_hz(d, density);
            (tune_design(design, key, target_hz, &solve)?, "fe", None)
        }
    };
    Ok(TuneReport {
        tuning,
        model,
        prb_model,
    })
}

impl Report for TuneReport {
    /// The value found in the parameter's display unit (SI for a key
    /// outside the parameter table) and the command that reproduces it.
    fn to_text(&self) -> String {
        let t = &self.tuning;
        let shown = match parameter(&t.parameter) {
            Some(p) if !p.unit.is_empty() => format!(
                "{:.6} {} (was {:.6} {})",
                p.scale * t.value,
                p.unit,
                p.scale * t.start_value,
                p.unit
            ),
            _ => format!("{} (was {})", t.value, t.start_value),
        };
        let model = match self.prb_model {
            Some(prb) => format!("{} PRB model", prb),
            None => "beam model".to_owned(),
        };
        format!(
            "{} = {shown}\nputs the flapping mode of the {model} at {:.4} Hz (target {} Hz; {} designs solved)\nreproduce: modal DESIGN --set {}={}{}\n",
            t.parameter,
            t.flapping_frequency_hz,
            t.target_hz,
            t.evaluations,
            t.parameter,
            t.value,
            match self.prb_model {
                Some("paper") => " --model paper",
                Some(_) => "",
                None => " --model fe",
            }
        )
    }

    /// `{"parameter", "value", "start_value", "flapping_frequency_hz",
    /// "target_hz", "model", "prb_model", "evaluations"}`, SI; keys sorted.
    fn to_json(&self) -> Result<String> {
        let t = &self.tuning;
        json_text(&json!({
            "parameter": t.parameter,
            "value": t.value,
            "start_value": t.start_value,
            "flapping_frequency_hz": t.flapping_frequency_hz,
            "target_hz": t.target_hz,
            "model": self.model,
            "prb_model": self.prb_model,
            "evaluations": t.evaluations,
        }))
    }
}
