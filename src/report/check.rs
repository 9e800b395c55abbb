//! `check`: the design checks, rule by rule, with value, limit, margin and
//! verdict.

use std::fmt::Write as _;

use serde_json::json;

use crate::analysis::{Bound, Check, CheckSettings, DesignChecks, Verdict, design_checks};
use crate::design::Design;
use crate::error::Result;

use super::{Report, json_text};

/// The checks of a design.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckReport {
    /// The checks.
    pub checks: DesignChecks,
}

/// Checks `design` against `settings` ([`crate::analysis::design_checks`]).
pub fn check(design: &Design, settings: CheckSettings) -> Result<CheckReport> {
    Ok(CheckReport {
        checks: design_checks(design, settings)?,
    })
}

/// `v` (SI) in `check`'s display unit ("703.762 MPa"); where it is
/// infinite, "unbounded" for a value that must stay below its limit (an
/// undamped drive at resonance) and "none" for one that must stay above
/// (the buckling margin of a strut never in compression).
fn shown(check: &Check, v: f64) -> String {
    let (_, unit, scale) = check.rule.units();
    match (v.is_finite(), check.bound) {
        (true, _) => format!("{:.3} {unit}", v * scale),
        (false, Bound::AtMost) => "unbounded".to_owned(),
        (false, Bound::AtLeast) => "none".to_owned(),
    }
}

/// A check's value in its display unit, for the text table and the app.
pub fn value_text(check: &Check) -> String {
    shown(check, check.value)
}

/// A check's limit with its side, in its display unit ("≤ 600.000 MPa").
pub fn limit_text(check: &Check) -> String {
    let side = match check.bound {
        Bound::AtMost => "≤",
        Bound::AtLeast => "≥",
    };
    format!("{side} {}", shown(check, check.limit))
}

/// A verdict as the table writes it.
fn verdict_text(v: Verdict) -> &'static str {
    match v {
        Verdict::Pass => "pass",
        Verdict::Warn => "WARN",
        Verdict::Fail => "FAIL",
    }
}

impl Report for CheckReport {
    /// One row per check in MPa, mm, %, g, the worst first, then the
    /// count of each verdict.
    fn to_text(&self) -> String {
        let c = &self.checks;
        let mut out = format!(
            "design checks at the drive frequency {:.3} Hz (attached-ring PRB model, beam \
             flexures; steady cycle and 0.5 s start-up)\n\n{:<6} {:<54} {:<22} {:>12} {:>14} {:>8}\n",
            c.drive_frequency_hz, "", "rule", "part", "value", "limit", "margin"
        );
        for r in c.worst_first() {
            let margin = if r.limit == 0.0 {
                String::new()
            } else if r.margin.is_finite() {
                format!("{:.2}", r.margin)
            } else {
                "∞".to_owned()
            };
            let _ = writeln!(
                out,
                "{:<6} {:<54} {:<22} {:>12} {:>14} {:>8}",
                verdict_text(r.verdict),
                r.rule.title(),
                r.part.to_string(),
                value_text(r),
                limit_text(r),
                margin
            );
        }
        let _ = writeln!(
            out,
            "\n{} checks: {} pass, {} warn, {} fail",
            c.checks.len(),
            c.count(Verdict::Pass),
            c.count(Verdict::Warn),
            c.count(Verdict::Fail)
        );
        out
    }

    /// `{"drive_frequency_hz", "verdict", "checks": [{"rule", "part",
    /// "value", "limit", "bound", "margin", "verdict"}]}`, SI (an infinite
    /// value or margin, as a strut never in compression has, is `null`);
    /// keys sorted.
    fn to_json(&self) -> Result<String> {
        json_text(&json!({
            "drive_frequency_hz": self.checks.drive_frequency_hz,
            "verdict": self.checks.verdict(),
            "checks": self.checks.checks,
        }))
    }
}
