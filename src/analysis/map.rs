//! Design-space maps: one quantity over a grid of two parameters, each cell
//! the design with both set through the `--set` path (so that a cell equals
//! a single `modal --set` run). Cells are solved in parallel natively.

use crate::design::Design;
use crate::error::{Error, Result};

use super::{
    CheckSettings, Linearised, StudyModel, Verdict, design_checks, fe_flapping_hz, lift_and_power,
    prb_flapping_hz, prb_flapping_within_allowed, quantities,
};

/// The most cells a map solves.
pub const MAX_CELLS: usize = 250_000;

/// One axis of a map: a parameter's dotted key and the values it takes,
/// evenly from `from` to `to` (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The dotted key, as `--set` names it.
    pub key: String,
    /// First value, SI.
    pub from: f64,
    /// Last value, SI.
    pub to: f64,
    /// Number of values, at least 2.
    pub points: usize,
}

impl Axis {
    /// Reads `KEY:FROM:TO:N` (SI values); `name` is the option it came
    /// from, for the refusal.
    pub fn parse(name: &str, text: &str) -> Result<Axis> {
        let rule = "must be KEY:FROM:TO:N, e.g. ring.thickness:0.0001:0.0003:40 (SI values, N ≥ 2)";
        let parts: Vec<&str> = text.split(':').collect();
        let [key, from, to, points] = parts[..] else {
            return Err(Error::invalid(name, text, rule));
        };
        let number = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        match (number(from), number(to), points.trim().parse::<usize>()) {
            (Some(from), Some(to), Ok(points)) if points >= 2 && from != to => Ok(Axis {
                key: key.trim().to_owned(),
                from,
                to,
                points,
            }),
            _ => Err(Error::invalid(name, text, rule)),
        }
    }

    /// The axis's values, SI.
    pub fn values(&self) -> Vec<f64> {
        let step = (self.to - self.from) / (self.points - 1) as f64;
        (0..self.points)
            .map(|i| self.from + step * i as f64)
            .collect()
    }
}

/// What a map shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapQuantity {
    /// The flapping eigenfrequency, Hz.
    FlappingHz,
    /// The steady wing amplitude at the drive frequency, rad (PRB model).
    Amplitude,
    /// The peak flexure stress over that cycle, Pa (PRB model).
    PeakStress,
    /// All wings' quasi-steady cycle-averaged lift in that cycle, N (PRB
    /// model).
    Lift,
    /// How many design checks fail (0: a design that passes them all;
    /// [`design_checks`] with the default settings, PRB model).
    Check,
}

impl MapQuantity {
    /// Its name, as `--quantity` takes it.
    pub fn name(self) -> &'static str {
        match self {
            MapQuantity::FlappingHz => "flapping_hz",
            MapQuantity::Amplitude => "amplitude",
            MapQuantity::PeakStress => "peak_stress",
            MapQuantity::Lift => "lift",
            MapQuantity::Check => "check",
        }
    }

    /// Whether the quantity comes from the PRB model's steady cycle or
    /// checks, which the beam model does not compute.
    fn needs_prb(self) -> bool {
        !matches!(self, MapQuantity::FlappingHz)
    }
}

/// A map: `values[j * x.points + i]` is the quantity at the `i`th value of
/// `x` and the `j`th of `y`; `None` where that design is refused (or has no
/// such quantity), with the first such reason kept.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignMap {
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// What the cells hold.
    pub quantity: MapQuantity,
    /// The cells, row by row (y), SI.
    pub values: Vec<Option<f64>>,
    /// Why the first refused cell was refused, if one was.
    pub first_refusal: Option<String>,
}

/// `design` with the keys of `x` and `y` set to their values through the
/// `--set` path (validated).
fn with_both(design: &Design, (x_key, x): (&str, f64), (y_key, y): (&str, f64)) -> Result<Design> {
    let (x, y) = (x.to_string(), y.to_string());
    design.with_overrides(&[(x_key, x.as_str()), (y_key, y.as_str())])
}

/// The quantity at one cell: `design` with `x` and `y` set.
fn cell(
    design: &Design,
    x: (&str, f64),
    y: (&str, f64),
    quantity: MapQuantity,
    model: StudyModel,
) -> Result<Option<f64>> {
    let changed = with_both(design, x, y)?;
    match (quantity, model) {
        (MapQuantity::FlappingHz, StudyModel::Prb) => prb_flapping_hz(&changed).map(Some),
        (MapQuantity::FlappingHz, StudyModel::Fe(density)) => {
            fe_flapping_hz(&changed, density).map(Some)
        }
        (MapQuantity::Amplitude, _) => Ok(quantities(&changed, StudyModel::Prb)?.amplitude_rad),
        (MapQuantity::PeakStress, _) => {
            Ok(quantities(&changed, StudyModel::Prb)?.peak_flexure_stress)
        }
        (MapQuantity::Lift, _) => {
            Ok(lift_and_power(&changed, &Linearised::new(&changed)?)?.map(|l| l.lift))
        }
        (MapQuantity::Check, _) => {
            let checks = design_checks(&changed, CheckSettings::default())?;
            Ok(Some(checks.count(Verdict::Fail) as f64))
        }
    }
}

/// The map of `quantity` of `design` over `x` and `y` in `model` (the
/// amplitude and the stress in the PRB model only). Both keys must name
/// numbers of the design and differ; a refused cell is empty.
pub fn design_map(
    design: &Design,
    x: Axis,
    y: Axis,
    quantity: MapQuantity,
    model: StudyModel,
) -> Result<DesignMap> {
    for (name, axis) in [("x", &x), ("y", &y)] {
        design.number_at(&axis.key).map_err(|e| {
            Error::invalid(
                name,
                &axis.key,
                format!("must name a number of the design: {e}"),
            )
        })?;
    }
    if x.key == y.key {
        return Err(Error::invalid("y", &y.key, "must differ from --x's key"));
    }
    if quantity.needs_prb() && matches!(model, StudyModel::Fe(_)) {
        return Err(Error::invalid(
            "quantity",
            quantity.name(),
            "needs the PRB model: the beam model's steady cycle and checks are not computed",
        ));
    }
    let cells = x.points.saturating_mul(y.points);
    if cells > MAX_CELLS {
        return Err(Error::invalid(
            "x, y",
            cells,
            format!("make at most {MAX_CELLS} cells"),
        ));
    }
    let (xs, ys) = (x.values(), y.values());
    let points: Vec<(f64, f64)> = ys
        .iter()
        .flat_map(|&yv| xs.iter().map(move |&xv| (xv, yv)))
        .collect();
    let solve = |&(xv, yv): &(f64, f64)| {
        cell(design, (&x.key, xv), (&y.key, yv), quantity, model).map_err(|e| e.to_string())
    };
    #[cfg(not(target_arch = "wasm32"))]
    let solved: Vec<std::result::Result<Option<f64>, String>> = {
        use rayon::prelude::*;
        points.par_iter().map(solve).collect()
    };
    #[cfg(target_arch = "wasm32")]
    let solved: Vec<std::result::Result<Option<f64>, String>> = points.iter().map(solve).collect();
    let first_refusal = solved.iter().find_map(|c| c.as_ref().err().cloned());
    Ok(DesignMap {
        x,
        y,
        quantity,
        values: solved.into_iter().map(|c| c.ok().flatten()).collect(),
        first_refusal,
    })
}

/// One cell of the explorer's map: the PRB flapping frequency, Hz (`None`:
/// the design is refused), and whether its steady-cycle stresses stay
/// within the allowed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapCell {
    /// The flapping frequency, Hz; `None` where the design is refused.
    pub flapping_hz: Option<f64>,
    /// Whether every flexure and the ring stay within their allowed stress
    /// over the steady cycle.
    pub within_allowed: bool,
}

/// The cell of `design` with `x` and `y` set through the `--set` path.
pub fn map_cell(design: &Design, x: (&str, f64), y: (&str, f64)) -> MapCell {
    let solved = with_both(design, x, y).and_then(|changed| prb_flapping_within_allowed(&changed));
    match solved {
        Ok((flapping_hz, within_allowed)) => MapCell {
            flapping_hz: Some(flapping_hz),
            within_allowed,
        },
        Err(_) => MapCell {
            flapping_hz: None,
            within_allowed: false,
        },
    }
}
