//! `sensitivity`: the normalised derivatives of the flapping frequency,
//! the steady wing amplitude and the peak flexure stress with respect to
//! every positive parameter of the table, ranked.

use std::fmt::Write as _;

use serde_json::json;

use crate::analysis::{RELATIVE_STEP, SensitivityStudy, sensitivity as study};
use crate::design::Design;
use crate::error::Result;

use super::{Model, Report, json_text, prb_model_name};

/// A design's sensitivities and the model they were found in.
#[derive(Debug, Clone)]
pub struct SensitivityReport {
    /// The design's name.
    pub design: String,
    /// The study.
    pub study: SensitivityStudy,
    /// `prb` or `fe`, as `modal --json` names the model.
    pub model: &'static str,
    /// The PRB model's name where `model` is `prb`: `attached` or `paper`.
    pub prb_model: Option<&'static str>,
}

/// The sensitivities of `design` in `model` ([`crate::analysis::sensitivity`]).
pub fn sensitivity(design: &Design, model: Model) -> Result<SensitivityReport> {
    let (name, prb_model) = match model {
        Model::Prb => ("prb", Some(prb_model_name(design))),
        Model::Fe(_) => ("fe", None),
    };
    Ok(SensitivityReport {
        design: design.name.clone(),
        study: study(design, model)?,
        model: name,
        prb_model,
    })
}

/// A derivative as text, or "—" where there is none.
fn signed(value: Option<f64>) -> String {
    value.map_or_else(|| "—".to_owned(), |v| format!("{v:+.4}"))
}

impl Report for SensitivityReport {
    /// The quantities at the design, then one row per parameter: its key,
    /// its value in the panel's unit and the three derivatives.
    fn to_text(&self) -> String {
        let model = match self.prb_model {
            Some(prb) => format!("the {prb} PRB model"),
            None => "the beam model (its steady cycle is not computed: amplitude and stress need --model prb)".to_owned(),
        };
        let at = &self.study.at;
        let mut out = format!(
            "sensitivity of {} in {model}: ∂ ln y / ∂ ln p by central differences at ±{:.0e} of each value\n",
            self.design, RELATIVE_STEP
        );
        let _ = write!(out, "at the design: flapping {:.4} Hz", at.flapping_hz);
        if let Some(a) = at.amplitude_rad {
            let _ = write!(out, ", wing amplitude {:.3}°", a.to_degrees());
        }
        if let Some(s) = at.peak_flexure_stress {
            let _ = write!(out, ", peak flexure stress {:.1} MPa", s * 1e-6);
        }
        let _ = writeln!(out, "\nranked by the flapping frequency's derivative:");
        let _ = writeln!(
            out,
            "{:<34} {:>17}  {:>9}  {:>9}  {:>11}",
            "parameter", "value", "flapping", "amplitude", "peak stress"
        );
        for row in &self.study.rows {
            let p = row.parameter;
            let value = if p.unit.is_empty() {
                format!("{:.5}", p.scale * row.value)
            } else {
                format!("{:.5} {}", p.scale * row.value, p.unit)
            };
            let _ = writeln!(
                out,
                "{:<34} {:>17}  {:>9}  {:>9}  {:>11}",
                p.key,
                value,
                signed(Some(row.flapping)),
                signed(row.amplitude),
                signed(row.peak_stress)
            );
        }
        if !self.study.unused.is_empty() {
            let _ = writeln!(
                out,
                "not depended on (every derivative 0): {}",
                self.study.unused.join(", ")
            );
        }
        out
    }

    /// `{"design", "model", "prb_model", "relative_step", "flapping_frequency_hz",
    /// "amplitude_rad", "peak_flexure_stress_pa", "parameters": [{"key",
    /// "value", "flapping", "amplitude", "peak_stress"}], "unused": [key]}`,
    /// SI, ranked.
    fn to_json(&self) -> Result<String> {
        let at = &self.study.at;
        let rows: Vec<_> = self
            .study
            .rows
            .iter()
            .map(|r| {
                json!({
                    "key": r.parameter.key,
                    "value": r.value,
                    "flapping": r.flapping,
                    "amplitude": r.amplitude,
                    "peak_stress": r.peak_stress,
                })
            })
            .collect();
        json_text(&json!({
            "design": self.design,
            "model": self.model,
            "prb_model": self.prb_model,
            "relative_step": RELATIVE_STEP,
            "flapping_frequency_hz": at.flapping_hz,
            "amplitude_rad": at.amplitude_rad,
            "peak_flexure_stress_pa": at.peak_flexure_stress,
            "parameters": rows,
            "unused": self.study.unused,
        }))
    }
}
