//! The shipped designs: the paper's Designs 1 to 4 and the bare free ring,
//! and the archived first versions of Designs 2 to 4.
//!
//! Each is a JSON file under `assets/designs/`, compiled in, so the same files
//! serve the command line, the app and anyone reading them.

use super::Design;
use crate::error::{Error, Result};

/// Preset names, in the order they are listed: the bare ring and Designs 1
/// to 4, each passing the design checks.
pub const PRESET_NAMES: [&str; 5] = ["ring", "design1", "design2", "design3", "design4"];

/// Archived designs, opened by name like the presets but not offered among
/// them: `design2-v1` to `design4-v1`, the first versions of Designs 2 to 4,
/// calibrated in the paper's two-halves PRB model to Table 1. A link without
/// a preset version (`v=2`) names them. They fail the design checks.
pub const ARCHIVED_NAMES: [&str; 3] = ["design2-v1", "design3-v1", "design4-v1"];

fn preset_text(name: &str) -> Option<&'static str> {
    Some(match name {
        "ring" => include_str!("../../assets/designs/ring.json"),
        "design1" => include_str!("../../assets/designs/design1.json"),
        "design2" => include_str!("../../assets/designs/design2.json"),
        "design3" => include_str!("../../assets/designs/design3.json"),
        "design4" => include_str!("../../assets/designs/design4.json"),
        "design2-v1" => include_str!("../../assets/designs/design2-v1.json"),
        "design3-v1" => include_str!("../../assets/designs/design3-v1.json"),
        "design4-v1" => include_str!("../../assets/designs/design4-v1.json"),
        _ => return None,
    })
}

/// Whether `name` names a preset or an archived design.
pub fn is_named_design(name: &str) -> bool {
    preset_text(name).is_some()
}

/// The preset or archived design called `name` (one of [`PRESET_NAMES`] or
/// [`ARCHIVED_NAMES`]).
pub fn preset(name: &str) -> Result<Design> {
    let text = preset_text(name).ok_or_else(|| {
        Error::invalid(
            "preset",
            name,
            format!(
                "must be one of: {} (or an archived design: {})",
                PRESET_NAMES.join(", "),
                ARCHIVED_NAMES.join(", ")
            ),
        )
    })?;
    Design::from_json(text, &format!("assets/designs/{name}.json"))
}
