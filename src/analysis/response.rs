//! The frequency response a designer reads, whichever model produced it:
//! amplitudes and phases at each frequency of a sweep, the resonance peak,
//! its quality factor from the half-power bandwidth and the amplitude
//! amplification (docs/model.md §6). The PRB model's response is solved by
//! [`crate::prb`] (directly, or in the modal basis where that pays), the
//! beam model's in [`super::fe`]; both are swept by [`sweep`].

use std::f64::consts::SQRT_2;

use num_complex::Complex64;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::prb::{Harmonic, LinearModel, ModalAnalysis, ModalResponse, harmonic_outputs};

/// The response at one frequency, at the design's force amplitude.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ResponsePoint {
    /// Drive frequency, Hz.
    pub frequency_hz: f64,
    /// Wing-root rotation amplitude of wing 0, rad (0 without wings).
    pub wing_root_rotation_amplitude: f64,
    /// Its phase relative to the force, rad (response lags: negative).
    pub wing_root_rotation_phase: f64,
    /// Actuator stroke amplitude, m.
    pub stroke_amplitude: f64,
    /// Its phase relative to the force, rad.
    pub stroke_phase: f64,
    /// Wing-tip displacement amplitude of wing 0 (semi-major axis of its
    /// elliptic path), m.
    pub wing_tip_amplitude: f64,
}

/// The resonance peak of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Frequency of the largest response, Hz (refined between grid points).
    pub frequency_hz: f64,
    /// The response there: wing-root rotation (rad), or the stroke (m) for a
    /// design without wings.
    pub amplitude: f64,
    /// Quality factor from the half-power bandwidth, f_peak / (f₂ − f₁).
    pub quality_factor: Option<f64>,
    /// Wing-tip displacement over actuator stroke at the peak (0 without wings).
    pub amplification: f64,
}

/// A frequency sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrequencyResponse {
    /// The sweep, ascending in frequency.
    pub points: Vec<ResponsePoint>,
    /// The largest response in the sweep; `None` when the force is zero.
    pub peak: Option<Peak>,
}

/// A response point from the complex amplitudes of the root rotation (rad)
/// and stroke (m) and the tip's amplitude (m); `None` if any is not finite.
pub fn response_point(
    frequency_hz: f64,
    root: Complex64,
    stroke: Complex64,
    tip: f64,
) -> Option<ResponsePoint> {
    let point = ResponsePoint {
        frequency_hz,
        wing_root_rotation_amplitude: root.norm(),
        wing_root_rotation_phase: root.arg(),
        stroke_amplitude: stroke.norm(),
        stroke_phase: stroke.arg(),
        wing_tip_amplitude: tip,
    };
    [
        point.wing_root_rotation_amplitude,
        point.stroke_amplitude,
        tip,
    ]
    .iter()
    .all(|v| v.is_finite())
    .then_some(point)
}

/// The largest displacement of a point moving as (Im(X e^{iωt}), Im(Y e^{iωt})):
/// the semi-major axis of its ellipse, the largest singular value of
/// [[Re X, Im X], [Re Y, Im Y]].
pub fn ellipse_semi_major_axis(x: Complex64, y: Complex64) -> f64 {
    let half_sum = 0.5 * (x.norm_sqr() + y.norm_sqr());
    let det = x.re * y.im - x.im * y.re;
    (half_sum + (half_sum * half_sum - det * det).max(0.0).sqrt()).sqrt()
}

/// The response point of the PRB model's outputs `h` at `frequency_hz`;
/// `None` if any is not finite.
fn point_of(frequency_hz: f64, h: &Harmonic) -> Option<ResponsePoint> {
    let zero = Complex64::new(0.0, 0.0);
    let tip = h.tip.map_or(0.0, |[x, y]| ellipse_semi_major_axis(x, y));
    response_point(frequency_hz, h.root.unwrap_or(zero), h.stroke, tip)
}

/// Solves the PRB model's response at `frequency_hz` directly.
pub fn response_at(lin: &LinearModel, force: f64, frequency_hz: f64) -> Result<ResponsePoint> {
    point_of(frequency_hz, &harmonic_outputs(lin, force, frequency_hz)?)
        .ok_or_else(|| Error::Solver(format!("non-finite response at {frequency_hz} Hz")))
}

/// The response a sweep looks at: wing 0's root rotation, or the stroke
/// where there are no wings.
fn primary(has_wings: bool, p: &ResponsePoint) -> f64 {
    if has_wings {
        p.wing_root_rotation_amplitude
    } else {
        p.stroke_amplitude
    }
}

/// The PRB model's frequency response: sweeps `points` frequencies evenly
/// from `from_hz` to `to_hz` at the force amplitude `force` (N), and finds
/// the peak, its quality factor and the amplitude amplification. Solved in
/// the modal basis where the drag's rank is well below the number of
/// degrees of freedom ([`ModalResponse`]), else directly.
pub fn frequency_response(
    lin: &LinearModel,
    modal: &ModalAnalysis,
    force: f64,
    from_hz: f64,
    to_hz: f64,
    points: usize,
) -> Result<FrequencyResponse> {
    // The peak and half-power searches stay within the sweep's band but
    // for a band's width beyond it.
    let solver = ModalResponse::new(lin, modal, 2.0 * to_hz)?;
    let use_modal = solver.pays();
    let eval = |f: f64| match use_modal
        .then(|| solver.at(force, f).and_then(|h| point_of(f, &h)))
        .flatten()
    {
        Some(p) => Ok(p),
        None => response_at(lin, force, f),
    };
    sweep(
        &eval,
        !lin.wing_root_rows.is_empty(),
        from_hz,
        to_hz,
        points,
    )
}

/// Sweeps `eval` (the response at a frequency in Hz) over `points`
/// frequencies evenly from `from_hz` to `to_hz`, and finds the peak of wing
/// 0's root rotation (of the stroke without wings), its quality factor from
/// the half-power points and the amplification there.
pub fn sweep(
    eval: &dyn Fn(f64) -> Result<ResponsePoint>,
    has_wings: bool,
    from_hz: f64,
    to_hz: f64,
    points: usize,
) -> Result<FrequencyResponse> {
    if !(from_hz.is_finite() && from_hz > 0.0) {
        return Err(Error::invalid(
            "from",
            from_hz,
            "must be a positive frequency in Hz",
        ));
    }
    if !(to_hz.is_finite() && to_hz > from_hz) {
        return Err(Error::invalid(
            "to",
            to_hz,
            "must be a frequency above --from",
        ));
    }
    if !(2..=100_000).contains(&points) {
        return Err(Error::invalid(
            "points",
            points,
            "must be between 2 and 100000",
        ));
    }
    let step = (to_hz - from_hz) / (points - 1) as f64;
    let sweep = (0..points)
        .map(|i| eval(from_hz + step * i as f64))
        .collect::<Result<Vec<_>>>()?;
    let peak = find_peak(eval, has_wings, &sweep, step)?;
    Ok(FrequencyResponse {
        points: sweep,
        peak,
    })
}

fn find_peak(
    eval: &dyn Fn(f64) -> Result<ResponsePoint>,
    has_wings: bool,
    sweep: &[ResponsePoint],
    step: f64,
) -> Result<Option<Peak>> {
    let Some((best, _)) = sweep
        .iter()
        .enumerate()
        .max_by(|a, b| primary(has_wings, a.1).total_cmp(&primary(has_wings, b.1)))
    else {
        return Ok(None);
    };
    if primary(has_wings, &sweep[best]) <= 0.0 {
        return Ok(None);
    }
    let amp = |f: f64| -> Result<f64> { Ok(primary(has_wings, &eval(f)?)) };
    // Golden-section search for the maximum between the neighbouring grid points.
    let lo_edge = sweep[best].frequency_hz - step;
    let mut a = lo_edge.max(sweep[0].frequency_hz).max(1e-9);
    let mut b = (sweep[best].frequency_hz + step).min(sweep[sweep.len() - 1].frequency_hz);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (amp(c)?, amp(d)?);
    for _ in 0..60 {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = amp(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = amp(d)?;
        }
        if b - a < 1e-10 * b {
            break;
        }
    }
    let f_peak = 0.5 * (a + b);
    let at_peak = eval(f_peak)?;
    let peak_amp = primary(has_wings, &at_peak);
    let target = peak_amp / SQRT_2;
    let lower = half_power(f_peak, target, -1.0, &amp)?;
    let upper = half_power(f_peak, target, 1.0, &amp)?;
    let quality_factor = match (lower, upper) {
        (Some(f1), Some(f2)) if f2 > f1 => Some(f_peak / (f2 - f1)),
        _ => None,
    };
    let amplification = if at_peak.stroke_amplitude > 0.0 {
        at_peak.wing_tip_amplitude / at_peak.stroke_amplitude
    } else {
        0.0
    };
    Ok(Some(Peak {
        frequency_hz: f_peak,
        amplitude: peak_amp,
        quality_factor,
        amplification,
    }))
}

/// The frequency on one side (`dir` = ±1) of the peak where the response
/// falls to `target`, by bracketing outwards and bisection.
fn half_power(
    f_peak: f64,
    target: f64,
    dir: f64,
    amp: &dyn Fn(f64) -> Result<f64>,
) -> Result<Option<f64>> {
    let mut inner = f_peak;
    let mut offset = 1e-3 * f_peak;
    let mut outer = None;
    for _ in 0..40 {
        let f = f_peak + dir * offset;
        if f <= 0.0 {
            break;
        }
        if amp(f)? < target {
            outer = Some(f);
            break;
        }
        inner = f;
        offset *= 2.0;
    }
    let Some(mut outer) = outer else {
        return Ok(None);
    };
    for _ in 0..80 {
        let mid = 0.5 * (inner + outer);
        if amp(mid)? < target {
            outer = mid;
        } else {
            inner = mid;
        }
        if (outer - inner).abs() < 1e-12 * f_peak {
            break;
        }
    }
    Ok(Some(0.5 * (inner + outer)))
}
