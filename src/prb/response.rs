//! Steady-state harmonic response of the linearised mechanism:
//! (K_r − ω² M_r + iω C_r) X = f_r F₀, response x(t) = Im(X e^{iωt}) to the
//! force F₀ sin ωt, solved directly or in the modal basis. The complex
//! amplitudes of the outputs a designer reads ([`Harmonic`]) are what this
//! layer gives; `analysis` turns them into amplitudes, phases and sweeps.

use std::cell::Cell;
use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use super::linalg::{low_rank_factor, solve_split_complex, solve_symmetric_split_complex};
use super::linear::LinearModel;
use super::modal::ModalAnalysis;
use crate::error::{Error, Result};

/// The complex amplitudes of the steady response's outputs, x(t) =
/// Im(X e^{iωt}) under the force F₀ sin ωt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Wing 0's root rotation, rad (none without wings).
    pub root: Option<Complex64>,
    /// The actuator's stroke, m.
    pub stroke: Complex64,
    /// Wing 0's tip displacement along x and y, m (none without wings).
    pub tip: Option<[Complex64; 2]>,
}

/// How far (in ω²) above the highest frequency asked for a mode must lie for
/// [`ModalResponse`] to take it by its quasi-static series.
const STIFF_RATIO: f64 = 100.0;

/// Relative distance |ω_i² − ω²| / max(ω_i², ω²) to a mode within which
/// [`ModalResponse::at`] declines: the Woodbury identity's terms of order
/// 1/dᵢ cancel there, losing about ε / (ζ · |dᵢ| / ω_i²) of the response
/// (10⁻⁷ at ζ = 0.02).
const NEAR_RESONANCE: f64 = 1e-8;

/// Terms of the series of a stiff mode's response: its remainder is below
/// 100⁻⁴ = 10⁻⁸ of the stiff modes' part.
const SERIES_TERMS: usize = 4;

/// The complex amplitude X (independent coordinates) of the steady response
/// to the force pair F₀ sin(2π f t): (K_r − ω² M_r + iω C_r) X = f_r F₀.
/// The matrix is complex symmetric: its L D Lᵀ factor without pivoting
/// (`prb::linalg::solve_symmetric_split_complex`, half the LU's operations)
/// solves it where the solution's componentwise backward error stays
/// within 10⁻¹⁰; elsewhere Gaussian elimination with partial
/// pivoting does (`prb::linalg::solve_split_complex`).
pub fn harmonic_solution(
    lin: &LinearModel,
    force: f64,
    frequency_hz: f64,
) -> Result<DVector<Complex64>> {
    let omega = 2.0 * PI * frequency_hz;
    let k = lin.dof();
    let w2 = omega * omega;
    // The system's real and imaginary parts and right side, built afresh
    // for each solver (cheaper than a copy kept for the fallback).
    let system = || {
        let (stiffness, mass) = (lin.stiffness.as_slice(), lin.mass.as_slice());
        let dynamic: Vec<f64> = (stiffness.iter().zip(mass))
            .map(|(k, m)| k - w2 * m)
            .collect();
        let damping: Vec<f64> = lin.damping.as_slice().iter().map(|c| omega * c).collect();
        let force_vector: Vec<f64> = lin.actuator.iter().map(|a| a * force).collect();
        (dynamic, damping, force_vector, vec![0.0; k])
    };
    let (mut re, mut im, mut x_re, mut x_im) = system();
    if solve_symmetric_split_complex(&mut re, &mut im, &mut x_re, &mut x_im)
        && within_backward_error(lin, force, omega, &x_re, &x_im)
    {
        return Ok(DVector::from_fn(k, |r, _| Complex64::new(x_re[r], x_im[r])));
    }
    let (mut re, mut im, mut x_re, mut x_im) = system();
    if !solve_split_complex(&mut re, &mut im, &mut x_re, &mut x_im) {
        return Err(Error::Solver(format!(
            "the dynamic stiffness is singular at {frequency_hz} Hz (an undamped resonance)"
        )));
    }
    Ok(DVector::from_fn(k, |r, _| Complex64::new(x_re[r], x_im[r])))
}

/// The backward error up to which [`harmonic_solution`] keeps the
/// unpivoted factor's solution: X solves the system of a K_r, M_r, C_r and
/// force each of whose entries lies within this share of the given
/// (componentwise, after Oettli and Prager). Over 300 tolerance samples
/// each of the presets and the archived designs the factor's reaches
/// 4.5·10⁻¹³. Partial pivoting by magnitude does worse on these badly
/// scaled systems (a flexure's axial stiffness 10¹¹ times its bending
/// stiffness), 4·10⁻⁹ on Designs 2 to 4, as it mixes rows of different
/// units; symmetric elimination keeps each row's scale.
const BACKWARD_ERROR: f64 = 1e-10;

/// Whether X = `x_re` + i `x_im` solves (K − ω² M + iω C) X = f F₀ to
/// [`BACKWARD_ERROR`] row by row: |r| ≤ η ((|K| + ω² |M| + ω |C|) |X| + |f F₀|)
/// for the residual r (|X| bounded by |Re X| + |Im X|).
fn within_backward_error(
    lin: &LinearModel,
    force: f64,
    omega: f64,
    x_re: &[f64],
    x_im: &[f64],
) -> bool {
    let k = lin.dof();
    if k == 0 {
        // No coordinates: nothing to hold (and no columns to step over).
        return true;
    }
    let w2 = omega * omega;
    let mut r_re: Vec<f64> = lin.actuator.iter().map(|a| force * a).collect();
    let mut r_im = vec![0.0; k];
    let mut scale: Vec<f64> = r_re.iter().map(|f| f.abs()).collect();
    let matrices = [(&lin.stiffness, 1.0), (&lin.mass, -w2)];
    for (matrix, factor) in matrices {
        for (j, column) in matrix.as_slice().chunks_exact(k).enumerate() {
            let (xr, xi) = (factor * x_re[j], factor * x_im[j]);
            let size = xr.abs() + xi.abs();
            for (((re, im), s), &a) in r_re.iter_mut().zip(&mut r_im).zip(&mut scale).zip(column) {
                *re -= a * xr;
                *im -= a * xi;
                *s += a.abs() * size;
            }
        }
    }
    for (j, column) in lin.damping.as_slice().chunks_exact(k).enumerate() {
        let (xr, xi) = (omega * x_re[j], omega * x_im[j]);
        if xr == 0.0 && xi == 0.0 || column.iter().all(|&c| c == 0.0) {
            continue;
        }
        let size = xr.abs() + xi.abs();
        for (((re, im), s), &c) in r_re.iter_mut().zip(&mut r_im).zip(&mut scale).zip(column) {
            *re += c * xi;
            *im -= c * xr;
            *s += c.abs() * size;
        }
    }
    (r_re.iter().zip(&r_im).zip(&scale)).all(|((re, im), s)| re.hypot(*im) <= BACKWARD_ERROR * s)
}

/// [`harmonic_solution`] in the modal basis, for `lin`'s complete set of
/// modes `modal`: with mass-normalised modes Φ and the damping's low rank
/// (Φᵀ C_r Φ = U Uᵀ), X = Φ z where (D + iω U Uᵀ) z = Φᵀ f_r F₀, D = Λ − ω² I,
/// by the Sherman–Morrison–Woodbury identity. A mode within 10⁻³ of ω² (a
/// drive at resonance) would make D⁻¹ huge; its diagonal entry is shifted
/// by s = max(ω_i², ω²) and the shift taken back as one more column of the
/// low-rank term (D' + W S Wᵀ with W = [U, e_i], S = diag(iω I, −s)), so the
/// capacitance (S⁻¹ + Wᵀ D'⁻¹ W) stays of the damping's conditioning. This
/// costs O(k² r) instead of the direct solve's O(k³) complex LU. Falls back
/// to the direct solve for an incomplete set of modes; fails where the
/// direct solve would (an undamped resonance).
pub fn modal_harmonic_solution(
    lin: &LinearModel,
    modal: &ModalAnalysis,
    force: f64,
    frequency_hz: f64,
) -> Result<DVector<Complex64>> {
    let k = lin.dof();
    if modal.modes.len() != k || !(frequency_hz.is_finite() && frequency_hz > 0.0) {
        return harmonic_solution(lin, force, frequency_hz);
    }
    let omega = 2.0 * PI * frequency_hz;
    let w2 = omega * omega;
    let phi = DMatrix::from_fn(k, k, |r, c| modal.modes[c].reduced_shape[r]);
    let u = phi.tr_mul(&low_rank_factor(&lin.damping, 1e-12));
    let g = phi.tr_mul(&lin.actuator) * force;
    let mut near = Vec::new();
    let d: Vec<f64> = modal
        .modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let lambda = (2.0 * PI * m.frequency_hz).powi(2);
            let shift = lambda.max(w2);
            if (lambda - w2).abs() < 1e-3 * shift {
                near.push((i, shift));
                lambda - w2 + shift
            } else {
                lambda - w2
            }
        })
        .collect();
    let r = u.ncols();
    let p = r + near.len();
    let w = |i: usize, c: usize| -> f64 {
        if c < r {
            u[(i, c)]
        } else {
            f64::from(u8::from(near[c - r].0 == i))
        }
    };
    let zero = Complex64::new(0.0, 0.0);
    let mut capacitance = DMatrix::from_element(p, p, zero);
    let mut rhs = DVector::from_element(p, zero);
    for a in 0..p {
        capacitance[(a, a)] = if a < r {
            Complex64::new(0.0, -1.0 / omega)
        } else {
            Complex64::new(-1.0 / near[a - r].1, 0.0)
        };
        for i in 0..k {
            let wa = w(i, a) / d[i];
            if wa == 0.0 {
                continue;
            }
            rhs[a] += wa * g[i];
            for b in 0..p {
                capacitance[(a, b)] += wa * w(i, b);
            }
        }
    }
    // (nalgebra's LU of an empty matrix does not solve.)
    let y = if p == 0 {
        Some(rhs)
    } else {
        capacitance.lu().solve(&rhs)
    };
    let y = y.ok_or_else(|| {
        Error::Solver(format!(
            "the dynamic stiffness is singular at {frequency_hz} Hz (an undamped resonance)"
        ))
    })?;
    let z = DVector::from_fn(k, |i, _| {
        let coupling: Complex64 = (0..p).map(|a| y[a] * w(i, a)).sum();
        (g[i] - coupling) / d[i]
    });
    let phi = phi.map(|v| Complex64::new(v, 0.0));
    Ok(phi * z)
}

/// The complex amplitude rᵀ x of an output whose real row is `row` (m or
/// rad per coordinate) in the complex amplitude `x` of a steady response.
pub fn row_dot(row: &DVector<f64>, x: &DVector<Complex64>) -> Complex64 {
    row.iter().zip(x.iter()).map(|(r, x)| x * *r).sum()
}

/// The outputs of the steady response at `frequency_hz` to the force
/// amplitude `force` (N), from the direct solve ([`harmonic_solution`]).
pub fn harmonic_outputs(lin: &LinearModel, force: f64, frequency_hz: f64) -> Result<Harmonic> {
    let x = harmonic_solution(lin, force, frequency_hz)?;
    let dot = |row: &DVector<f64>| row_dot(row, &x);
    Ok(Harmonic {
        root: lin.wing_root_rows.first().map(dot),
        stroke: dot(lin.stroke_row()),
        tip: lin.wing_tip_rows.first().map(|[rx, ry]| [dot(rx), dot(ry)]),
    })
}

/// The frequency response in the modal basis, exact for the full linear
/// model: with mass-normalised modes Φ (Φᵀ M_r Φ = I, Φᵀ K_r Φ = Λ) and the
/// damping's low rank (drag acts at a few points: Φᵀ C_r Φ = U Uᵀ, U of rank
/// r), (Λ − ω² I + iω U Uᵀ) z = Φᵀ f_r is solved by the Sherman–Morrison–
/// Woodbury identity, z = D⁻¹g − D⁻¹U (I/(iω) + Uᵀ D⁻¹ U)⁻¹ Uᵀ D⁻¹ g with
/// D = Λ − ω² I.
///
/// Only a few outputs p·z are read, so every sum over the k modes that the
/// identity needs is a moment Σᵢ aᵢ/dᵢ of a vector a fixed by the model:
/// uᵢₐuᵢᵦ (the r × r capacitance), gᵢuᵢₐ (its right-hand side), pᵢgᵢ and
/// pᵢuᵢₐ (the outputs). Per frequency that is one real matrix–vector
/// product with 1/dᵢ and an r × r complex solve: O((r² + r n) k + r³)
/// instead of O(k³).
///
/// Modes far above the frequencies asked for (ω_i² ≥ `STIFF_RATIO` times
/// the highest) respond quasi-statically: their part of each moment is the
/// series Σₙ ω²ⁿ Σᵢ aᵢ/ω_i^(2n+2), summed beforehand to `SERIES_TERMS`
/// terms, whose remainder is below (1/`STIFF_RATIO`)^`SERIES_TERMS` of
/// it. The attached-ring model's stiff ring and connector directions, most
/// of its modes, then cost four columns.
pub struct ModalResponse {
    /// ω_i² of each mode, s⁻².
    eigenvalues: Vec<f64>,
    /// ω_i² of the modes summed exactly below the highest frequency asked
    /// for, s⁻².
    soft: Vec<f64>,
    /// ω² up to which the series for the other modes holds, s⁻².
    series_bound: f64,
    /// The moments of the soft modes, then the series' sums (rows ×
    /// (soft + `SERIES_TERMS`)).
    truncated: DMatrix<f64>,
    /// The damping's rank r.
    rank: usize,
    /// Whether wing 0's root rotation is an output (after the stroke).
    root: bool,
    /// Whether wing 0's tip x and y are outputs (after the root).
    tip: bool,
    /// The fixed vectors a, one per row (rows × k), in the order: the
    /// capacitance's upper triangle by rows, its right-hand side, then per
    /// output its direct term and its r coupling terms.
    moments: DMatrix<f64>,
    /// Work space of [`ModalResponse::at`], taken and put back by each
    /// call, so that a sweep allocates once.
    scratch: Cell<Scratch>,
}

/// [`ModalResponse::at`]'s work space: 1/dᵢ (and the series' powers of
/// ω²), the moments, the capacitance and its right-hand side.
#[derive(Default)]
struct Scratch {
    inverse: Vec<f64>,
    sums: Vec<f64>,
    capacitance: [Vec<f64>; 2],
    rhs: [Vec<f64>; 2],
}

impl ModalResponse {
    /// Prepares the modal solve from `lin` and its complete set of modes,
    /// for frequencies up to `highest_hz` (beyond it every mode is summed
    /// exactly).
    pub fn new(lin: &LinearModel, modal: &ModalAnalysis, highest_hz: f64) -> Result<ModalResponse> {
        let k = lin.dof();
        if modal.modes.len() != k {
            return Err(Error::Solver("incomplete set of modes".to_owned()));
        }
        let phi = DMatrix::from_fn(k, k, |r, c| modal.modes[c].reduced_shape[r]);
        let eigenvalues: Vec<f64> = modal
            .modes
            .iter()
            .map(|m| (2.0 * PI * m.frequency_hz).powi(2))
            .collect();
        // Φᵀ C_r Φ = (Φᵀ L)(Φᵀ L)ᵀ with C_r = L Lᵀ of the damping's rank.
        let u = phi.tr_mul(&low_rank_factor(&lin.damping, 1e-12));
        let g = phi.tr_mul(&lin.actuator);
        let mut projected = vec![phi.tr_mul(lin.stroke_row())];
        let root = lin.wing_root_rows.first();
        projected.extend(root.map(|row| phi.tr_mul(row)));
        let tip = lin.wing_tip_rows.first();
        if let Some([x, y]) = tip {
            projected.extend([phi.tr_mul(x), phi.tr_mul(y)]);
        }
        let r = u.ncols();
        let mut rows: Vec<DVector<f64>> = Vec::new();
        for a in 0..r {
            for b in a..r {
                rows.push(u.column(a).component_mul(&u.column(b)));
            }
        }
        rows.extend((0..r).map(|a| g.component_mul(&u.column(a))));
        for p in &projected {
            rows.push(p.component_mul(&g));
            rows.extend((0..r).map(|a| p.component_mul(&u.column(a))));
        }
        let moments = DMatrix::from_fn(rows.len(), k, |row, i| rows[row][i]);
        let series_bound = (2.0 * PI * highest_hz).powi(2);
        let stiff = |l: f64| l >= STIFF_RATIO * series_bound;
        let (soft_columns, stiff_columns): (Vec<usize>, Vec<usize>) =
            (0..k).partition(|&i| !stiff(eigenvalues[i]));
        let soft = soft_columns.iter().map(|&i| eigenvalues[i]).collect();
        // The series' sums: the stiff modes' moments times their 1/ω_i^(2n+2).
        let inverse_powers = DMatrix::from_fn(stiff_columns.len(), SERIES_TERMS, |j, n| {
            eigenvalues[stiff_columns[j]].powi(-(n as i32 + 1))
        });
        let series = moments.select_columns(&stiff_columns) * inverse_powers;
        let mut truncated = moments.select_columns(&soft_columns);
        truncated.extend(series.column_iter());
        Ok(ModalResponse {
            eigenvalues,
            soft,
            series_bound,
            truncated,
            rank: r,
            root: root.is_some(),
            tip: tip.is_some(),
            moments,
            scratch: Cell::default(),
        })
    }

    /// Whether the modal solve pays: the damping's rank well below the
    /// number of degrees of freedom (a flexible wing), else the direct
    /// solve is as cheap.
    pub fn pays(&self) -> bool {
        2 * self.rank < self.eigenvalues.len()
    }

    /// The outputs at `frequency_hz` under the force amplitude `force` (N);
    /// `None` within `NEAR_RESONANCE` of a mode where there is damping (the
    /// direct solve does better there), or at an undamped mode.
    pub fn at(&self, force: f64, frequency_hz: f64) -> Option<Harmonic> {
        let w2 = (2.0 * PI * frequency_hz).powi(2);
        let omega = w2.sqrt();
        let (exact, moments) = if w2 <= self.series_bound {
            (&self.soft, &self.truncated)
        } else {
            (&self.eigenvalues, &self.moments)
        };
        // Within NEAR_RESONANCE of a mode the terms of order 1/dᵢ cancel
        // to what the damping leaves: the direct solve takes over there.
        // Without damping zᵢ = gᵢ/dᵢ is exact, up to dᵢ = 0.
        let near = if self.rank > 0 { NEAR_RESONANCE } else { 0.0 };
        let columns = moments.ncols();
        let mut scratch = self.scratch.take();
        let Scratch {
            inverse,
            sums,
            capacitance: t,
            rhs: y,
        } = &mut scratch;
        inverse.clear();
        for &l in exact {
            let d = l - w2;
            if d.abs() <= near * l.max(w2) {
                self.scratch.set(scratch);
                return None;
            }
            inverse.push(1.0 / d);
        }
        let mut power = 1.0;
        while inverse.len() < columns {
            inverse.push(power);
            power *= w2;
        }
        // sums = moments · inverse, column by column (the matrix is stored
        // by columns).
        let rows = moments.nrows();
        sums.clear();
        sums.resize(rows, 0.0);
        for (column, &w) in moments.as_slice().chunks_exact(rows).zip(inverse.iter()) {
            for (s, m) in sums.iter_mut().zip(column) {
                *s += w * m;
            }
        }
        let r = self.rank;
        let triangle = r * (r + 1) / 2;
        // The capacitance I/(iω) + Uᵀ D⁻¹ U (symmetric: its real part from
        // the sums, its imaginary part on the diagonal) and its right-hand
        // side, which the solve turns into y.
        let [t_re, t_im] = t;
        let [y_re, y_im] = y;
        t_re.clear();
        t_re.resize(r * r, 0.0);
        t_im.clear();
        t_im.resize(r * r, 0.0);
        let mut next = 0;
        for a in 0..r {
            t_re[a * r + a] = sums[next];
            t_im[a * r + a] = -1.0 / omega;
            for b in a + 1..r {
                let s = sums[next + b - a];
                t_re[a * r + b] = s;
                t_re[b * r + a] = s;
            }
            next += r - a;
        }
        y_re.clear();
        y_re.extend((0..r).map(|a| force * sums[triangle + a]));
        y_im.clear();
        y_im.resize(r, 0.0);
        if !solve_split_complex(t_re, t_im, y_re, y_im) {
            self.scratch.set(scratch);
            return None;
        }
        let output = |o: usize| -> Complex64 {
            let base = triangle + r + o * (r + 1);
            let coupling: Complex64 = (0..r)
                .map(|a| Complex64::new(y_re[a], y_im[a]) * sums[base + 1 + a])
                .sum();
            Complex64::new(force * sums[base], 0.0) - coupling
        };
        let tip_first = 1 + usize::from(self.root);
        let harmonic = Harmonic {
            root: self.root.then(|| output(1)),
            stroke: output(0),
            tip: self.tip.then(|| [output(tip_first), output(tip_first + 1)]),
        };
        self.scratch.set(scratch);
        Some(harmonic)
    }
}
