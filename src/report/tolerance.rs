//! `tolerance`: the distribution of the flapping frequency over designs
//! drawn from manufacturing tolerances.

use std::fmt::Write as _;

use serde_json::json;

use crate::analysis::{FrequencyStatistics, Tolerance, ToleranceStudy, tolerance_study};
use crate::design::Design;
use crate::error::{Error, Result};

use super::{Report, json_text};

/// A tolerance study of a design.
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceReport {
    /// The design's name.
    pub design: String,
    /// The nominal design's flapping frequency, Hz.
    pub nominal_hz: f64,
    /// The study.
    pub study: ToleranceStudy,
    /// Its statistics.
    pub statistics: FrequencyStatistics,
}

/// The tolerance study of `design` ([`crate::analysis::tolerance_study`]),
/// in its PRB model; `progress` is called once per sample.
pub fn tolerance(
    design: &Design,
    tolerances: &[Tolerance],
    samples: usize,
    seed: u64,
    progress: &(dyn Fn() + Sync),
) -> Result<ToleranceReport> {
    let nominal_hz = crate::analysis::prb_flapping_hz(design)?;
    let study = tolerance_study(design, tolerances, samples, seed, progress)?;
    let statistics = study.statistics().ok_or_else(|| {
        Error::invalid(
            "tolerances",
            samples,
            "leave no sample a valid design: narrow the spreads",
        )
    })?;
    Ok(ToleranceReport {
        design: design.name.clone(),
        nominal_hz,
        study,
        statistics,
    })
}

impl Report for ToleranceReport {
    /// The tolerances, then the frequency's statistics and histogram and
    /// the shares refused and overstressed.
    fn to_text(&self) -> String {
        let s = &self.statistics;
        let n = self.study.samples.len();
        let mut out = format!(
            "tolerance study of {}: {n} samples, seed {}\ntolerances (one standard deviation, or the half-width of a uniform spread):\n",
            self.design, self.study.seed
        );
        for (key, nominal, t) in &self.study.tolerances {
            let spread = if t.relative {
                format!("{:.1} %", 100.0 * t.spread)
            } else {
                format!("{} (SI)", t.spread)
            };
            let _ = writeln!(
                out,
                "  {key:<30} {nominal:>12.5e}  {:?} ± {spread}",
                t.distribution
            );
        }
        let [p5, p50, p95] = s.percentiles;
        let _ = writeln!(
            out,
            "flapping frequency: nominal {:.3} Hz; mean {:.3} Hz, standard deviation {:.3} Hz ({:.1} %)\npercentiles: 5th {p5:.3}, 50th {p50:.3}, 95th {p95:.3} Hz",
            self.nominal_hz,
            s.mean,
            s.standard_deviation,
            100.0 * s.standard_deviation / s.mean
        );
        let largest = s.histogram.iter().map(|b| b.2).max().unwrap_or(1).max(1);
        for (from, to, count) in &s.histogram {
            let bar = "#".repeat((40 * count).div_ceil(largest).min(40));
            let _ = writeln!(out, "  {from:>8.3} – {to:<8.3} Hz {count:>7} {bar}");
        }
        let share = |k: usize| 100.0 * k as f64 / n as f64;
        let _ = writeln!(
            out,
            "refused as designs: {:.1} %; over an allowed stress in the steady cycle: {:.1} %",
            share(self.study.refused()),
            share(self.study.overstressed())
        );
        out
    }

    /// `{"design", "samples", "seed", "nominal_hz", "mean_hz",
    /// "standard_deviation_hz", "percentiles_hz": {"p5", "p50", "p95"},
    /// "histogram": [{"from_hz", "to_hz", "count"}], "refused",
    /// "overstressed", "tolerances": [{"key", "nominal", "distribution",
    /// "spread", "relative"}]}`, SI.
    fn to_json(&self) -> Result<String> {
        let s = &self.statistics;
        let tolerances: Vec<_> = self
            .study
            .tolerances
            .iter()
            .map(|(key, nominal, t)| {
                json!({
                    "key": key,
                    "nominal": nominal,
                    "distribution": t.distribution,
                    "spread": t.spread,
                    "relative": t.relative,
                })
            })
            .collect();
        let histogram: Vec<_> = s
            .histogram
            .iter()
            .map(|(from, to, count)| json!({"from_hz": from, "to_hz": to, "count": count}))
            .collect();
        json_text(&json!({
            "design": self.design,
            "samples": self.study.samples.len(),
            "seed": self.study.seed,
            "nominal_hz": self.nominal_hz,
            "mean_hz": s.mean,
            "standard_deviation_hz": s.standard_deviation,
            "percentiles_hz": {"p5": s.percentiles[0], "p50": s.percentiles[1], "p95": s.percentiles[2]},
            "histogram": histogram,
            "refused": self.study.refused(),
            "overstressed": self.study.overstressed(),
            "tolerances": tolerances,
        }))
    }
}
