//! `map`: one quantity over a grid of two parameters.

use std::fmt::Write as _;

use serde_json::json;

use crate::analysis::{Axis, DesignMap, MapQuantity, design_map};
use crate::design::Design;
use crate::error::Result;

use super::{Model, Report, json_text};

/// A design-space map.
#[derive(Debug, Clone, PartialEq)]
pub struct MapReport {
    /// The design's name.
    pub design: String,
    /// The map.
    pub map: DesignMap,
    /// `prb` or `fe`.
    pub model: &'static str,
}

/// The map of `quantity` of `design` over `x` and `y` in `model`
/// ([`crate::analysis::design_map`]).
pub fn map(
    design: &Design,
    x: Axis,
    y: Axis,
    quantity: MapQuantity,
    model: Model,
) -> Result<MapReport> {
    let name = match model {
        Model::Prb => "prb",
        Model::Fe(_) => "fe",
    };
    Ok(MapReport {
        design: design.name.clone(),
        map: design_map(design, x, y, quantity, model)?,
        model: name,
    })
}

/// The quantity's name in the output, and its factor and unit as text.
fn quantity(q: MapQuantity) -> (&'static str, f64, &'static str) {
    match q {
        MapQuantity::FlappingHz => ("flapping_hz", 1.0, "Hz"),
        MapQuantity::Amplitude => ("amplitude_rad", 180.0 / std::f64::consts::PI, "°"),
        MapQuantity::PeakStress => ("peak_stress_pa", 1e-6, "MPa"),
        MapQuantity::Lift => ("lift_n", 1e3, "mN"),
        MapQuantity::Check => ("failing_checks", 1.0, "checks"),
    }
}

impl Report for MapReport {
    /// A grid: the x values across, a row per y value, the cells in Hz,
    /// degrees, MPa, mN or failing checks ("—" where the design is refused).
    fn to_text(&self) -> String {
        let m = &self.map;
        let (name, factor, unit) = quantity(m.quantity);
        let mut out = format!(
            "{name} ({unit}) of {} in the {} model over {} (across) and {} (down), SI values\n",
            self.design, self.model, m.x.key, m.y.key
        );
        let _ = write!(out, "{:>12}", "");
        for x in m.x.values() {
            let _ = write!(out, " {x:>10.4e}");
        }
        out.push('\n');
        for (j, y) in m.y.values().into_iter().enumerate() {
            let _ = write!(out, "{y:>12.4e}");
            for i in 0..m.x.points {
                match m.values[j * m.x.points + i] {
                    Some(v) => {
                        let _ = write!(out, " {:>10.4}", v * factor);
                    }
                    None => {
                        let _ = write!(out, " {:>10}", "—");
                    }
                }
            }
            out.push('\n');
        }
        if let Some(reason) = &m.first_refusal {
            let refused = m.values.iter().filter(|v| v.is_none()).count();
            let _ = writeln!(out, "{refused} cells empty; the first: {reason}");
        }
        out
    }

    /// A header `X_KEY,Y_KEY,QUANTITY`, then one row per cell (x fastest),
    /// SI; an empty value where the design is refused.
    fn to_csv(&self) -> Result<String> {
        let m = &self.map;
        let (name, _, _) = quantity(m.quantity);
        let mut out = format!("{},{},{name}\n", m.x.key, m.y.key);
        for (j, y) in m.y.values().into_iter().enumerate() {
            for (i, x) in m.x.values().into_iter().enumerate() {
                let v = m.values[j * m.x.points + i].map_or_else(String::new, |v| v.to_string());
                let _ = writeln!(out, "{x},{y},{v}");
            }
        }
        Ok(out)
    }

    /// `{"design", "model", "quantity", "x": {"key", "values"}, "y": {…},
    /// "values": [[row of x values] per y value], "first_refusal"}`, SI,
    /// `null` for a refused cell.
    fn to_json(&self) -> Result<String> {
        let m = &self.map;
        let (name, _, _) = quantity(m.quantity);
        let rows: Vec<&[Option<f64>]> = m.values.chunks(m.x.points).collect();
        json_text(&json!({
            "design": self.design,
            "model": self.model,
            "quantity": name,
            "x": {"key": m.x.key, "values": m.x.values()},
            "y": {"key": m.y.key, "values": m.y.values()},
            "values": rows,
            "first_refusal": m.first_refusal,
        }))
    }
}
