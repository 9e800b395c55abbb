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
    // The maximum between the neighbouring grid points, by Brent's method.
    let lo_edge = sweep[best].frequency_hz - step;
    let a = lo_edge.max(sweep[0].frequency_hz).max(1e-9);
    let b = (sweep[best].frequency_hz + step).min(sweep[sweep.len() - 1].frequency_hz);
    let f_peak = brent_maximum(&amp, a, b)?;
    let at_peak = eval(f_peak)?;
    let peak_amp = primary(has_wings, &at_peak);
    let target = peak_amp / SQRT_2;
    // The sweep's own points bracket each half-power point where it
    // reaches that far.
    let grid: Vec<(f64, f64)> = sweep
        .iter()
        .map(|p| (p.frequency_hz, primary(has_wings, p)))
        .collect();
    let lower = half_power((f_peak, peak_amp), target, -1.0, &amp, &grid)?;
    let upper = half_power((f_peak, peak_amp), target, 1.0, &amp, &grid)?;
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

/// Relative tolerance of the peak's frequency: √ε, the most a maximum's
/// place can be known to (the response is flat to round-off within it).
const PEAK_TOLERANCE: f64 = 1.5e-8;

/// Relative tolerance of a half-power frequency.
const HALF_POWER_TOLERANCE: f64 = 1e-12;

/// The maximum of `amp` on [a, b] (Hz), by Brent's method (parabolic
/// interpolation safeguarded by golden sections; Brent 1973, ch. 5), to
/// [`PEAK_TOLERANCE`].
fn brent_maximum(amp: &dyn Fn(f64) -> Result<f64>, mut a: f64, mut b: f64) -> Result<f64> {
    let golden = 0.5 * (3.0 - 5f64.sqrt());
    let f = |x: f64| -> Result<f64> { Ok(-amp(x)?) };
    let mut x = a + golden * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x)?;
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        let tol = PEAK_TOLERANCE * x.abs() + 1e-300;
        let t2 = 2.0 * tol;
        if (x - m).abs() <= t2 - 0.5 * (b - a) {
            break;
        }
        let mut parabolic = false;
        if e.abs() > tol {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let previous = e;
            e = d;
            if p.abs() < (0.5 * q * previous).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < t2 || b - u < t2 {
                    d = if x < m { tol } else { -tol };
                }
                parabolic = true;
            }
        }
        if !parabolic {
            e = if x < m { b - x } else { a - x };
            d = golden * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else if d > 0.0 {
            x + tol
        } else {
            x - tol
        };
        let fu = f(u)?;
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok(x)
}

/// The frequency on one side (`dir` = ±1) of the peak (its frequency and
/// amplitude) where the response falls to `target`: bracketed by the sweep's points (`grid`: frequency,
/// amplitude) where they reach past it, else by stepping outwards, then
/// found by the Illinois variant of regula falsi to
/// [`HALF_POWER_TOLERANCE`].
fn half_power(
    (f_peak, peak_amp): (f64, f64),
    target: f64,
    dir: f64,
    amp: &dyn Fn(f64) -> Result<f64>,
    grid: &[(f64, f64)],
) -> Result<Option<f64>> {
    // (frequency, amplitude − target) on either side of the crossing.
    let mut inner = (f_peak, peak_amp - target);
    let mut outer = None;
    let beyond = grid.iter().filter(|(f, _)| dir * (f - f_peak) > 0.0);
    let outward: Vec<&(f64, f64)> = if dir > 0.0 {
        beyond.collect()
    } else {
        beyond.rev().collect()
    };
    for &&(f, a) in &outward {
        if a < target {
            outer = Some((f, a - target));
            break;
        }
        inner = (f, a - target);
    }
    if outer.is_none() {
        // Past the last sweep point reached (already known to lie above
        // the target), else from the peak.
        let mut offset = if inner.0 == f_peak {
            1e-3 * f_peak
        } else {
            2.0 * (inner.0 - f_peak).abs()
        };
        for _ in 0..40 {
            let f = f_peak + dir * offset;
            if f <= 0.0 {
                break;
            }
            let g = amp(f)? - target;
            if g < 0.0 {
                outer = Some((f, g));
                break;
            }
            inner = (f, g);
            offset *= 2.0;
        }
    }
    let Some(outer) = outer else {
        return Ok(None);
    };
    let tolerance = HALF_POWER_TOLERANCE * f_peak;
    crate::roots::illinois(inner, outer, tolerance, |f| Ok(amp(f)? - target)).map(Some)
}
