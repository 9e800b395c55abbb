//! `presets` and `preset`: the shipped designs.

use std::fmt::Write as _;

use crate::design::{self, ARCHIVED_NAMES, Design, PRESET_NAMES};
use crate::error::Result;

use super::Report;

/// One shipped design.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PresetEntry {
    /// The name it is asked for by: `ring`, `design1`, …
    pub key: &'static str,
    /// The design's own name.
    pub name: String,
    /// An archived design: opened by name, not offered among the presets.
    pub archived: bool,
}

/// The shipped designs, in their order: the presets, then the archived
/// designs.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PresetsReport {
    /// The designs.
    pub presets: Vec<PresetEntry>,
}

/// Lists the shipped designs.
pub fn presets() -> Result<PresetsReport> {
    let archived = ARCHIVED_NAMES.iter().map(|key| (key, true));
    let presets = PRESET_NAMES
        .iter()
        .map(|key| (key, false))
        .chain(archived)
        .map(|(&key, archived)| {
            Ok(PresetEntry {
                key,
                name: design::preset(key)?.name,
                archived,
            })
        })
        .collect::<Result<_>>()?;
    Ok(PresetsReport { presets })
}

impl Report for PresetsReport {
    /// One line per design: its key, then its name; the archived designs
    /// under their own heading.
    fn to_text(&self) -> String {
        let mut out = String::new();
        let mut heading = false;
        for p in &self.presets {
            if p.archived && !heading {
                out.push_str("archived (they fail the design checks):\n");
                heading = true;
            }
            let _ = writeln!(out, "{:<10} {}", p.key, p.name);
        }
        out
    }
}

/// A shipped design.
#[derive(Debug, Clone, PartialEq)]
pub struct PresetReport {
    /// The design.
    pub design: Design,
}

/// The shipped design `name`.
pub fn preset(name: &str) -> Result<PresetReport> {
    Ok(PresetReport {
        design: design::preset(name)?,
    })
}

impl Report for PresetReport {
    /// The design's JSON, which is how a design reads.
    fn to_text(&self) -> String {
        self.design.to_json() + "\n"
    }

    fn to_json(&self) -> Result<String> {
        Ok(self.to_text())
    }
}
