//! Steady-state harmonic response of the linearised mechanism:
//! (K_r − ω² M_r + iω C_r) X = f_r F₀, response x(t) = Im(X e^{iωt}) to the
//! force F₀ sin ωt, solved directly or in the modal basis. The complex
//! amplitudes of the outputs a designer reads ([`Harmonic`]) are what this
//! layer gives; `analysis` turns them into amplitudes, phases and sweeps.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use super::linalg::low_rank_factor;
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

/// Terms of the series of a stiff mode's response: its remainder is below
/// 100⁻⁴ = 10⁻⁸ of the stiff modes' part.
const SERIES_TERMS: usize = 4;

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

/// The outputs of the steady response at `frequency_hz` to the force
/// amplitude `force` (N), from the direct solve ([`harmonic_solution`]).
pub fn harmonic_outputs(lin: &LinearModel, force: f64, frequency_hz: f64) -> Result<Harmonic> {
    let x = harmonic_solution(lin, force, frequency_hz)?;
    let dot =
        |row: &DVector<f64>| -> Complex64 { row.iter().zip(x.iter()).map(|(r, x)| x * *r).sum() };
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
/// Modes far above the frequencies asked for (ω_i² ≥ [`STIFF_RATIO`] times
/// the highest) respond quasi-statically: their part of each moment is the
/// series Σₙ ω²ⁿ Σᵢ aᵢ/ω_i^(2n+2), summed beforehand to [`SERIES_TERMS`]
/// terms, whose remainder is below (1/[`STIFF_RATIO`])^[`SERIES_TERMS`] of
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
    /// (soft + [`SERIES_TERMS`])).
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
        let soft_columns: Vec<usize> = (0..k).filter(|&i| !stiff(eigenvalues[i])).collect();
        let soft = soft_columns.iter().map(|&i| eigenvalues[i]).collect();
        let columns = soft_columns.len();
        let truncated = DMatrix::from_fn(rows.len(), columns + SERIES_TERMS, |row, c| {
            if c < columns {
                return moments[(row, soft_columns[c])];
            }
            let n = (c - columns) as i32;
            (0..k)
                .filter(|&i| stiff(eigenvalues[i]))
                .map(|i| moments[(row, i)] / eigenvalues[i].powi(n + 1))
                .sum()
        });
        Ok(ModalResponse {
            eigenvalues,
            soft,
            series_bound,
            truncated,
            rank: r,
            root: root.is_some(),
            tip: tip.is_some(),
            moments,
        })
    }

    /// Whether the modal solve pays: the damping's rank well below the
    /// number of degrees of freedom (a flexible wing), else the direct
    /// solve is as cheap.
    pub fn pays(&self) -> bool {
        2 * self.rank < self.eigenvalues.len()
    }

    /// The outputs at `frequency_hz` under the force amplitude `force` (N);
    /// `None` where a mode's undamped resonance makes D singular.
    pub fn at(&self, force: f64, frequency_hz: f64) -> Option<Harmonic> {
        let w2 = (2.0 * PI * frequency_hz).powi(2);
        let omega = w2.sqrt();
        let scale = self.eigenvalues.iter().fold(w2, |a, &b| a.max(b));
        let (exact, moments) = if w2 <= self.series_bound {
            (&self.soft, &self.truncated)
        } else {
            (&self.eigenvalues, &self.moments)
        };
        let d: Vec<f64> = exact.iter().map(|l| l - w2).collect();
        if d.iter().any(|v| v.abs() <= 1e-13 * scale) {
            return None;
        }
        let series = (0..moments.ncols() - d.len()).scan(1.0, |power, _| {
            let term = *power;
            *power *= w2;
            Some(term)
        });
        let inverse =
            DVector::from_iterator(moments.ncols(), d.iter().map(|v| 1.0 / v).chain(series));
        let sums = moments * inverse;
        let r = self.rank;
        let triangle = r * (r + 1) / 2;
        let y = if r > 0 {
            let mut t = DMatrix::from_element(r, r, Complex64::new(0.0, 0.0));
            let mut next = 0;
            for a in 0..r {
                t[(a, a)] = Complex64::new(sums[next], -1.0 / omega);
                for b in a + 1..r {
                    let s = Complex64::new(sums[next + b - a], 0.0);
                    t[(a, b)] = s;
                    t[(b, a)] = s;
                }
                next += r - a;
            }
            let rhs = DVector::from_fn(r, |a, _| Complex64::new(force * sums[triangle + a], 0.0));
            t.lu().solve(&rhs)?
        } else {
            DVector::zeros(0)
        };
        let output = |o: usize| -> Complex64 {
            let base = triangle + r + o * (r + 1);
            let coupling: Complex64 = (0..r).map(|a| y[a] * sums[base + 1 + a]).sum();
            Complex64::new(force * sums[base], 0.0) - coupling
        };
        let tip_first = 1 + usize::from(self.root);
        Some(Harmonic {
            root: self.root.then(|| output(1)),
            stroke: output(0),
            tip: self.tip.then(|| [output(tip_first), output(tip_first + 1)]),
        })
    }
}
