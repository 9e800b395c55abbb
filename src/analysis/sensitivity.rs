//! Sensitivity: which dimension matters most. The normalised derivative
//! ∂ ln y / ∂ ln p of the flapping frequency, the steady wing amplitude and
//! the peak flexure stress with respect to every positive parameter of the
//! parameter table, by central differences in ln p.
//!
//! A normalised derivative of 1 means a 1 % larger parameter makes the
//! quantity 1 % larger. The thin-ring frequency f ∝ (t / R²) √(E / ρ) gives
//! the bare ring's exponents 1, −2, ½ and −½ (`tests/sensitivity.rs`).

use crate::design::{Design, PARAMETERS, Parameter};
use crate::error::{Error, Result};
use crate::fe::MeshDensity;

use super::{Linearised, fe_flapping_hz, steady_cycle};

/// The relative step of the central differences: p (1 ± h). Truncation
/// error goes as h² (10⁻⁸), the eigensolver's rounding as 10⁻¹² / h.
pub const RELATIVE_STEP: f64 = 1e-4;

/// Which model of a design is solved (the reports' `report::Model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyModel {
    /// The pseudo-rigid-body multibody model the design names.
    Prb,
    /// The beam finite-element model, meshed at this density (the studies
    /// read only its flapping frequency: its steady cycle is not computed).
    Fe(MeshDensity),
}

/// What a study reads from a solved design.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantities {
    /// The flapping eigenfrequency, Hz.
    pub flapping_hz: f64,
    /// The largest wing-root rotation amplitude of the steady cycle at the
    /// drive frequency, rad; `None` in the beam model, without wings, or at
    /// an undamped resonance.
    pub amplitude_rad: Option<f64>,
    /// The largest peak bending stress of a flexure over that cycle, Pa;
    /// `None` as the amplitude, or without flexures.
    pub peak_flexure_stress: Option<f64>,
}

/// `design`'s [`Quantities`] in `model`.
pub fn quantities(design: &Design, model: StudyModel) -> Result<Quantities> {
    match model {
        StudyModel::Prb => {
            let lin = Linearised::new(design)?;
            let flapping_hz = lin.flapping_hz()?;
            let cycle = steady_cycle(&lin, lin.drive_hz()?)?;
            let largest = |values: &[f64]| values.iter().copied().reduce(f64::max);
            Ok(Quantities {
                flapping_hz,
                amplitude_rad: cycle.as_ref().and_then(|c| largest(&c.wing_rotation)),
                peak_flexure_stress: cycle.as_ref().and_then(|c| largest(&c.flexure_stress)),
            })
        }
        StudyModel::Fe(density) => Ok(Quantities {
            flapping_hz: fe_flapping_hz(design, density)?,
            amplitude_rad: None,
            peak_flexure_stress: None,
        }),
    }
}

/// The normalised derivatives with respect to one parameter.
#[derive(Debug, Clone, Copy)]
pub struct Sensitivity {
    /// The parameter's row of the parameter table.
    pub parameter: &'static Parameter,
    /// Its value, SI.
    pub value: f64,
    /// ∂ ln f / ∂ ln p of the flapping frequency.
    pub flapping: f64,
    /// ∂ ln A / ∂ ln p of the steady wing amplitude, where there is one.
    pub amplitude: Option<f64>,
    /// ∂ ln σ / ∂ ln p of the peak flexure stress, where there is one.
    pub peak_stress: Option<f64>,
}

impl Sensitivity {
    /// The largest of its derivatives in magnitude.
    pub fn largest(&self) -> f64 {
        [Some(self.flapping), self.amplitude, self.peak_stress]
            .into_iter()
            .flatten()
            .map(f64::abs)
            .fold(0.0, f64::max)
    }

    /// Whether the design depends on the parameter at all: some
    /// derivative is not zero (a wing's section on a design without wings
    /// has every one zero).
    pub fn depended_on(&self) -> bool {
        self.largest() > 0.0
    }
}

/// A design's sensitivities, ranked by the magnitude of the flapping
/// frequency's derivative (largest first), and its quantities.
#[derive(Debug, Clone)]
pub struct SensitivityStudy {
    /// The design's quantities.
    pub at: Quantities,
    /// One row per positive parameter of the table the design has set and
    /// depends on.
    pub rows: Vec<Sensitivity>,
    /// The keys of the parameters it has set but does not depend on (a
    /// wing's section on a design without wings): every derivative zero.
    pub unused: Vec<&'static str>,
}

/// The normalised derivatives of `design`'s [`Quantities`] in `model` with
/// respect to every parameter of the table that is set and positive (a
/// logarithm needs a positive value), each by [`parameter_sensitivity`].
pub fn sensitivity(design: &Design, model: StudyModel) -> Result<SensitivityStudy> {
    let at = quantities(design, model)?;
    let mut rows = Vec::new();
    let mut unused = Vec::new();
    for parameter in PARAMETERS {
        match parameter_sensitivity(design, &at, parameter, model)? {
            Some(row) if row.depended_on() => rows.push(row),
            Some(_) => unused.push(parameter.key),
            None => {}
        }
    }
    rank(&mut rows);
    Ok(SensitivityStudy { at, rows, unused })
}

/// Orders `rows` by the magnitude of the flapping frequency's derivative,
/// largest first.
pub fn rank(rows: &mut [Sensitivity]) {
    rows.sort_by(|a, b| b.flapping.abs().total_cmp(&a.flapping.abs()));
}

/// The normalised derivatives of `design`'s quantities (`at`, in `model`)
/// with respect to `parameter`, by central differences at
/// p (1 ± [`RELATIVE_STEP`]); where one side is not a valid design, by the
/// one-sided difference. `None` where the design leaves it unset or it is
/// not positive; refused, naming it, where neither side is valid. A
/// parameter the design does not depend on has every derivative 0.
pub fn parameter_sensitivity(
    design: &Design,
    at: &Quantities,
    parameter: &'static Parameter,
    model: StudyModel,
) -> Result<Option<Sensitivity>> {
    let Some(value) = (parameter.get)(design) else {
        return Ok(None);
    };
    if !(value > 0.0 && value.is_finite()) {
        return Ok(None);
    }
    let solve = |factor: f64| -> Option<Quantities> {
        let mut changed = design.clone();
        (parameter.set)(&mut changed, value * factor);
        changed.validate().ok()?;
        quantities(&changed, model).ok()
    };
    let (up, down) = (solve(1.0 + RELATIVE_STEP), solve(1.0 - RELATIVE_STEP));
    let (hi, lo, span) = match (up, down) {
        (Some(u), Some(d)) => (
            u,
            d,
            (1.0 + RELATIVE_STEP).ln() - (1.0 - RELATIVE_STEP).ln(),
        ),
        (Some(u), None) => (u, *at, (1.0 + RELATIVE_STEP).ln()),
        (None, Some(d)) => (*at, d, -(1.0 - RELATIVE_STEP).ln()),
        (None, None) => {
            return Err(Error::invalid(
                parameter.key,
                value,
                format!(
                    "cannot be varied by ±{RELATIVE_STEP} of itself: neither side is a valid \
                     design"
                ),
            ));
        }
    };
    let derivative = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if a > 0.0 && b > 0.0 => Some((a.ln() - b.ln()) / span),
        _ => None,
    };
    Ok(Some(Sensitivity {
        parameter,
        value,
        flapping: derivative(Some(hi.flapping_hz), Some(lo.flapping_hz)).unwrap_or(0.0),
        amplitude: derivative(hi.amplitude_rad, lo.amplitude_rad),
        peak_stress: derivative(hi.peak_flexure_stress, lo.peak_flexure_stress),
    }))
}
