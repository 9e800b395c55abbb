//! Steady-state frequency response of the linearised mechanism:
//! (K_r − ω² M_r + iω C_r) X = f_r F₀, response x(t) = Im(X e^{iωt}) to the
//! force F₀ sin ωt.

use std::f64::consts::{PI, SQRT_2};

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

use super::linear::LinearModel;
use super::modal::ModalAnalysis;
use crate::error::{Error, Result};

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

/// The complex amplitude X (independent coordinates) of the steady response
/// to the force pair F₀ sin(2π f t): (K_r − ω² M_r + iω C_r) X = f_r F₀.
pub fn harmonic_solution(
    lin: &LinearModel,
    force: f64,
    frequency_hz: f64,
) -> Result<DVector<Complex64>> {
    let omega = 2.0 * PI * frequency_hz;
    let k = lin.dof();
    let z = DMatrix::from_fn(k, k, |r, c| {
        Complex64::new(
            lin.stiffness[(r, c)] - omega * omega * lin.mass[(r, c)],
            omega * lin.damping[(r, c)],
        )
    });
    let f = DVector::from_fn(k, |r, _| Complex64::new(lin.actuator[r] * force, 0.0));
    z.lu().solve(&f).ok_or_else(|| {
        Error::Solver(format!(
            "the dynamic stiffness is singular at {frequency_hz} Hz (an undamped resonance)"
        ))
    })
}

/// Solves the response at `frequency_hz`.
pub fn response_at(lin: &LinearModel, force: f64, frequency_hz: f64) -> Result<ResponsePoint> {
    let x = harmonic_solution(lin, force, frequency_hz)?;
    let dot =
        |row: &DVector<f64>| -> Complex64 { row.iter().zip(x.iter()).map(|(r, x)| x * *r).sum() };
    let root = lin
        .wing_root_rows
        .first()
        .map_or(Complex64::new(0.0, 0.0), dot);
    let stroke = dot(lin.stroke_row());
    let tip = lin
        .wing_tip_rows
        .first()
        .map_or(0.0, |[rx, ry]| ellipse_semi_major_axis(dot(rx), dot(ry)));
    response_point(frequency_hz, root, stroke, tip)
        .ok_or_else(|| Error::Solver(format!("non-finite response at {frequency_hz} Hz")))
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

/// The response a sweep looks at: wing 0's root rotation, or the stroke
/// where there are no wings.
fn primary(has_wings: bool, p: &ResponsePoint) -> f64 {
    if has_wings {
        p.wing_root_rotation_amplitude
    } else {
        p.stroke_amplitude
    }
}

/// The frequency response in the modal basis, exact for the full linear
/// model: with mass-normalised modes Φ (Φᵀ M_r Φ = I, Φᵀ K_r Φ = Λ) and the
/// damping's low rank (drag acts at a few points: Φᵀ C_r Φ = U Uᵀ, U of rank
/// r), (Λ − ω² I + iω U Uᵀ) z = Φᵀ f_r is solved by the Sherman–Morrison–
/// Woodbury identity, z = D⁻¹g − D⁻¹U (I/(iω) + Uᵀ D⁻¹ U)⁻¹ Uᵀ D⁻¹ g with
/// D = Λ − ω² I: O(k r + r³) per frequency instead of O(k³).
struct ModalResponse {
    /// ω_i² of each mode, s⁻².
    eigenvalues: Vec<f64>,
    /// Φᵀ f_r.
    force: DVector<f64>,
    /// U (k × r).
    damping: DMatrix<f64>,
    /// Outputs in modal coordinates: wing 0's root rotation, the stroke, and
    /// wing 0's tip x and y.
    root: Option<DVector<f64>>,
    stroke: DVector<f64>,
    tip: Option<[DVector<f64>; 2]>,
}

impl ModalResponse {
    /// Prepares the modal solve from `lin` and its complete set of modes.
    fn new(lin: &LinearModel, modal: &ModalAnalysis) -> Result<ModalResponse> {
        let k = lin.dof();
        if modal.modes.len() != k {
            return Err(Error::Solver("incomplete set of modes".to_owned()));
        }
        let phi = DMatrix::from_fn(k, k, |r, c| modal.modes[c].reduced_shape[r]);
        let eigenvalues = modal
            .modes
            .iter()
            .map(|m| (2.0 * PI * m.frequency_hz).powi(2))
            .collect();
        let c_modal = phi.tr_mul(&(&lin.damping * &phi));
        let c_modal = (&c_modal + c_modal.transpose()) * 0.5;
        let eig = c_modal.symmetric_eigen();
        let largest = eig.eigenvalues.amax();
        let keep: Vec<usize> = (0..k)
            .filter(|&i| eig.eigenvalues[i] > 1e-12 * largest && largest > 0.0)
            .collect();
        let damping = DMatrix::from_fn(k, keep.len(), |r, c| {
            eig.eigenvectors[(r, keep[c])] * eig.eigenvalues[keep[c]].sqrt()
        });
        let project = |row: &DVector<f64>| phi.tr_mul(row);
        Ok(ModalResponse {
            eigenvalues,
            force: phi.tr_mul(&lin.actuator),
            damping,
            root: lin.wing_root_rows.first().map(project),
            stroke: project(lin.stroke_row()),
            tip: lin
                .wing_tip_rows
                .first()
                .map(|[x, y]| [project(x), project(y)]),
        })
    }

    /// The response at `frequency_hz` to the force amplitude `force` (N);
    /// `None` where a mode's undamped resonance makes D singular.
    fn at(&self, force: f64, frequency_hz: f64) -> Option<ResponsePoint> {
        let w2 = (2.0 * PI * frequency_hz).powi(2);
        let omega = w2.sqrt();
        let scale = self.eigenvalues.iter().fold(w2, |a, &b| a.max(b));
        let d: Vec<f64> = self.eigenvalues.iter().map(|l| l - w2).collect();
        if d.iter().any(|v| v.abs() <= 1e-13 * scale) {
            return None;
        }
        let k = d.len();
        let mut z: Vec<Complex64> = (0..k)
            .map(|i| Complex64::new(force * self.force[i] / d[i], 0.0))
            .collect();
        let r = self.damping.ncols();
        if r > 0 {
            let u = &self.damping;
            let t = DMatrix::from_fn(r, r, |a, b| {
                let s: f64 = (0..k).map(|i| u[(i, a)] * u[(i, b)] / d[i]).sum();
                let diag = if a == b {
                    Complex64::new(0.0, -1.0 / omega)
                } else {
                    Complex64::new(0.0, 0.0)
                };
                diag + s
            });
            let rhs = DVector::from_fn(r, |a, _| {
                (0..k).map(|i| z[i] * u[(i, a)]).sum::<Complex64>()
            });
            let y = t.lu().solve(&rhs)?;
            for (i, zi) in z.iter_mut().enumerate() {
                let s: Complex64 = (0..r).map(|a| y[a] * u[(i, a)]).sum();
                *zi -= s / d[i];
            }
        }
        let dot =
            |row: &DVector<f64>| -> Complex64 { row.iter().zip(&z).map(|(r, z)| z * *r).sum() };
        let root = self.root.as_ref().map_or(Complex64::new(0.0, 0.0), dot);
        let stroke = dot(&self.stroke);
        let tip = self
            .tip
            .as_ref()
            .map_or(0.0, |[x, y]| ellipse_semi_major_axis(dot(x), dot(y)));
        response_point(frequency_hz, root, stroke, tip)
    }
}

/// Sweeps `points` frequencies evenly from `from_hz` to `to_hz` at the force
/// amplitude `force` (N), and finds the peak, its quality factor and the
/// amplitude amplification.
pub fn frequency_response(
    lin: &LinearModel,
    modal: &ModalAnalysis,
    force: f64,
    from_hz: f64,
    to_hz: f64,
    points: usize,
) -> Result<FrequencyResponse> {
    // The modal solve pays where the damping's rank is well below the
    // number of degrees of freedom (a flexible wing); else the direct solve.
    let solver = ModalResponse::new(lin, modal)?;
    let use_modal = 2 * solver.damping.ncols() < lin.dof();
    let eval = |f: f64| match use_modal.then(|| solver.at(force, f)).flatten() {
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
