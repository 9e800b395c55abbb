//! A ring arc as a mesh of straight beams (docs/model.md §12): its
//! consistent mass on its two nodes, and its fixed-interface modes (the arc
//! clamped at both nodes). The mass comes from the arc's static shapes
//! (Guyan), which holds while the ring moves well below the arcs' own
//! clamped modes; the ring's nodes are spaced so that every arc's lowest
//! clamped mode lies above the band the model must resolve ([`arc_pieces`]).
//!
//! The beams have the ring's section, cubic transverse and linear axial
//! interpolation. Their stiffness and mass are banded (three coordinates a
//! node, so five entries below the diagonal), which makes every step here
//! linear in the mesh's size: the condensation's solves, and the band
//! Cholesky factor of K − ω² M that tells whether any clamped mode lies
//! below ω (Sylvester's law of inertia: none does exactly where K − ω² M is
//! positive definite). The lowest mode comes from inverse iteration, its
//! Rayleigh quotient then certified by that test.

use std::f64::consts::PI;

use crate::error::{Error, Result};
use crate::fe::{Section, consistent_mass, corotational, end_pair_rotation};

/// The straight beams of [`ArcMesh`]'s mesh along an arc of `span` rad.
pub(super) fn mesh_elements(span: f64) -> usize {
    ((span * MESH_PER_RADIAN).ceil() as usize).max(MIN_MESH)
}

/// Entries of a band row: the diagonal and the five below it.
const BAND: usize = 6;

/// The fewest beams in an arc's mesh: eight cubic beams put a clamped
/// beam's lowest mode within 10⁻⁴ of the Euler–Bernoulli value.
const MIN_MESH: usize = 8;

/// The beams per radian of arc in the mesh (one per 5°).
const MESH_PER_RADIAN: f64 = 36.0 / PI;

/// Inverse iteration stops when the Rayleigh quotient moves by less than
/// this share of itself.
const RAYLEIGH_TOLERANCE: f64 = 1e-12;

/// Inverse iterations at most.
const MAX_ITERATIONS: usize = 500;

/// The arcs [`arc_pieces`] stops at, rad (7.5°): a band beyond what arcs
/// this short resolve (a drive frequency far above the ring's own modes)
/// gets arcs of at most this, and the ring's modes above their clamped mode
/// stay coarse. It bounds the ring at 48 nodes and one more per gap between
/// attachments.
pub const MIN_ARC: f64 = PI / 24.0;

/// A symmetric band matrix: row i holds A(i, i − d) for d in 0..6.
#[derive(Debug, Clone, PartialEq)]
struct Banded(Vec<[f64; BAND]>);

impl Banded {
    fn zeros(n: usize) -> Banded {
        Banded(vec![[0.0; BAND]; n])
    }

    fn len(&self) -> usize {
        self.0.len()
    }

    /// A x into `out`.
    fn mul(&self, x: &[f64], out: &mut [f64]) {
        let n = self.len();
        for i in 0..n {
            let mut s = self.0[i][0] * x[i];
            s = self.add_below(i, x, s, |s, a, x| s + a * x);
            s = self.add_above(i, x, s, |s, a, x| s + a * x);
            out[i] = s;
        }
    }

    /// `s` combined by `step` with each A(i, i − d) x(i − d), d from 1 up:
    /// over fixed-length arrays away from the first rows, so that the loop
    /// unrolls without bounds checks (the same sums in the same order as
    /// the general loop).
    fn add_below(
        &self,
        i: usize,
        x: &[f64],
        mut s: f64,
        step: impl Fn(f64, f64, f64) -> f64,
    ) -> f64 {
        let row = &self.0[i];
        let below: Option<&[f64; BAND - 1]> = i
            .checked_sub(BAND - 1)
            .and_then(|from| x.get(from..i))
            .and_then(|b| b.try_into().ok());
        match below {
            Some(below) => {
                for d in 1..BAND {
                    s = step(s, row[d], below[BAND - 1 - d]);
                }
            }
            None => {
                for d in 1..BAND.min(i + 1) {
                    s = step(s, row[d], x[i - d]);
                }
            }
        }
        s
    }

    /// `s` combined by `step` with each A(i + d, i) x(i + d), d from 1 up,
    /// as [`Banded::add_below`] does below the diagonal.
    fn add_above(
        &self,
        i: usize,
        x: &[f64],
        mut s: f64,
        step: impl Fn(f64, f64, f64) -> f64,
    ) -> f64 {
        let n = self.len();
        let rows: Option<&[[f64; BAND]; BAND - 1]> =
            self.0.get(i + 1..i + BAND).and_then(|r| r.try_into().ok());
        let above: Option<&[f64; BAND - 1]> =
            x.get(i + 1..i + BAND).and_then(|a| a.try_into().ok());
        match (rows, above) {
            (Some(rows), Some(above)) => {
                for d in 1..BAND {
                    s = step(s, rows[d - 1][d], above[d - 1]);
                }
            }
            _ => {
                for d in 1..BAND.min(n - i) {
                    s = step(s, self.0[i + d][d], x[i + d]);
                }
            }
        }
        s
    }

    /// Column `j` of A.
    fn column(&self, j: usize) -> Vec<f64> {
        let n = self.len();
        let mut out = vec![0.0; n];
        for (i, v) in out
            .iter_mut()
            .enumerate()
            .take((j + BAND).min(n))
            .skip(j.saturating_sub(BAND - 1))
        {
            *v = if i >= j {
                self.0[i][i - j]
            } else {
                self.0[j][j - i]
            };
        }
        out
    }

    /// Factors A = L Lᵀ in place (L's band in A's); `false` where A is not
    /// positive definite.
    fn cholesky(&mut self) -> bool {
        let n = self.len();
        for i in 0..n {
            let first = i.saturating_sub(BAND - 1);
            for j in first..=i {
                let mut s = self.0[i][i - j];
                for k in first..j {
                    s -= self.0[i][i - k] * self.0[j][j - k];
                }
                if i == j {
                    if !(s > 0.0 && s.is_finite()) {
                        return false;
                    }
                    self.0[i][0] = s.sqrt();
                } else {
                    self.0[i][i - j] = s / self.0[j][0];
                }
            }
        }
        true
    }

    /// Solves L Lᵀ x = b in place, `self` holding L.
    fn solve(&self, x: &mut [f64]) {
        let n = self.len();
        for i in 0..n {
            let s = self.add_below(i, x, x[i], |s, a, x| s - a * x);
            x[i] = s / self.0[i][0];
        }
        for i in (0..n).rev() {
            let s = self.add_above(i, x, x[i], |s, a, x| s - a * x);
            x[i] = s / self.0[i][0];
        }
    }
}

/// An arc of a ring as a mesh of straight beams, banded: its stiffness
/// (N/m, N/rad, N m/rad) and consistent mass (kg, kg m, kg m²) on every
/// mesh node's displacement along and across its radius and its rotation,
/// the arc's two end nodes first and last, and the interior's (the arc
/// clamped at both ends). In those axes every beam of the evenly divided
/// arc has the same matrices. Its exact mass ρA R (b − a), which the
/// straight beams' chords miss by at most 3.2·10⁻⁴ (θ²/24 for beams of
/// θ = 5°), scales the condensed mass.
#[derive(Debug, Clone, PartialEq)]
pub struct ArcMesh {
    stiffness: Banded,
    mass: Banded,
    /// The arc's mass over the beams', ρA R (b − a) / (ρA Σ chords).
    mass_scale: f64,
    /// The end nodes' angles a and b, rad: their radial axes.
    ends: [f64; 2],
}

impl ArcMesh {
    /// The arc from angle `a` to `b` (rad, b > a, at most a turn) of a ring
    /// of `radius` m and `section`, meshed with one beam per 5° and at least
    /// eight. Refuses a span out of that range.
    pub fn new(section: &Section, radius: f64, a: f64, b: f64) -> Result<ArcMesh> {
        let span = b - a;
        if !(span > 0.0 && span <= 2.0 * PI + 1e-12 && radius > 0.0) {
            return Err(Error::invalid(
                "ring",
                span,
                "an arc's span must be in (0, 2π] rad",
            ));
        }
        let elements = mesh_elements(span);
        let step = span / elements as f64;
        let length = 2.0 * radius * (0.5 * step).sin();
        // A beam along x, then turned into its nodes' radial axes: the chord
        // from ψ to ψ + step runs at ψ + step/2 + π/2, so from the axes of
        // its first node it is turned by π/2 + step/2 and from those of its
        // second by π/2 − step/2, whichever beam it is.
        let (_, chord_stiffness) = corotational(
            section,
            [[0.0, 0.0], [length, 0.0]],
            &nalgebra::SVector::zeros(),
        );
        let chord_mass = consistent_mass(section, length, 0.0);
        let turn = end_pair_rotation([0.5 * PI + 0.5 * step, 0.5 * PI - 0.5 * step]);
        let ke = turn.transpose() * chord_stiffness * turn;
        let me = turn.transpose() * chord_mass * turn;
        let n = 3 * (elements + 1);
        let mut stiffness = Banded::zeros(n);
        let mut mass = Banded::zeros(n);
        for e in 0..elements {
            for r in 0..6 {
                for c in 0..=r {
                    let (i, j) = (3 * e + r, 3 * e + c);
                    stiffness.0[i][i - j] += ke[(r, c)];
                    mass.0[i][i - j] += me[(r, c)];
                }
            }
        }
        Ok(ArcMesh {
            stiffness,
            mass,
            mass_scale: radius * span / (elements as f64 * length),
            ends: [a, b],
        })
    }

    /// k K + m M on the interior (all but the end nodes' coordinates: the
    /// arc clamped at both ends), banded.
    fn interior(&self, k: f64, m: f64) -> Banded {
        let rows = self.stiffness.len() - 6;
        let mut out = Banded::zeros(rows);
        for (i, row) in out.0.iter_mut().enumerate() {
            let (ki, mi) = (&self.stiffness.0[i + 3], &self.mass.0[i + 3]);
            for d in 0..BAND.min(i + 1) {
                row[d] = k * ki[d] + m * mi[d];
            }
        }
        out
    }

    /// K − s M on the interior, banded.
    fn interior_shifted(&self, s: f64) -> Banded {
        self.interior(1.0, -s)
    }

    /// The arc's consistent mass on its two end nodes (x, y, φ of the node
    /// at `a`, then of the node at `b`, in the world's axes; kg, kg m,
    /// kg m²): the mesh's mass
    /// with the interior following the ends statically (Guyan,
    /// M_c = Tᵀ M T, T = [I; −K_ii⁻¹ K_ib]), scaled to the arc's exact mass.
    pub fn condensed_mass(&self) -> Result<[[f64; 6]; 6]> {
        let n = self.stiffness.len();
        let mut factor = self.interior_shifted(0.0);
        if !factor.cholesky() {
            return Err(Error::Solver(
                "a ring arc's interior is not held by its ends".to_owned(),
            ));
        }
        // The static shapes: column c is the mesh's displacement for a unit
        // displacement of end coordinate c, the interior following.
        let ends = [0, 1, 2, n - 3, n - 2, n - 1];
        let mut shapes = Vec::with_capacity(6);
        for &end in &ends {
            // The interior's right-hand side −K_ib: column `end` of K.
            let mut column = self.stiffness.column(end);
            column.iter_mut().for_each(|v| *v = -*v);
            factor.solve(&mut column[3..n - 3]);
            column[..3].fill(0.0);
            column[n - 3..].fill(0.0);
            column[end] = 1.0;
            shapes.push(column);
        }
        let mut full = [[0.0; 6]; 6];
        let mut m_shape = vec![0.0; n];
        for (c, shape) in shapes.iter().enumerate() {
            self.mass.mul(shape, &mut m_shape);
            for (row, other) in full.iter_mut().zip(&shapes) {
                row[c] =
                    self.mass_scale * other.iter().zip(&m_shape).map(|(x, y)| x * y).sum::<f64>();
            }
        }
        let radial =
            nalgebra::SMatrix::<f64, 6, 6>::from_fn(|r, c| 0.5 * (full[r][c] + full[c][r]));
        let turn = end_pair_rotation(self.ends);
        let world = turn.transpose() * radial * turn;
        let out: [[f64; 6]; 6] = std::array::from_fn(|r| std::array::from_fn(|c| world[(r, c)]));
        if !out.iter().flatten().all(|v| v.is_finite()) {
            return Err(Error::Solver(
                "the ring arc's mass is not finite".to_owned(),
            ));
        }
        Ok(out)
    }

    /// Whether every clamped mode lies above `omega` (rad/s): K − ω² M
    /// positive definite.
    pub fn modes_above(&self, omega: f64) -> bool {
        self.interior_shifted(omega * omega).cholesky()
    }

    /// The lowest clamped mode's frequency, Hz: inverse iteration's
    /// Rayleigh quotient, certified by [`ArcMesh::modes_above`] just below
    /// it (else found by bisection on that test).
    pub fn fundamental_hz(&self) -> Result<f64> {
        let mut factor = self.interior_shifted(0.0);
        if !factor.cholesky() {
            return Err(Error::Solver(
                "a ring arc clamped at both ends is not held".to_owned(),
            ));
        }
        let mass = self.interior(0.0, 1.0);
        let n = mass.len();
        // A start with a share of every mode: no symmetry of the arc's.
        let mut x: Vec<f64> = (0..n)
            .map(|i| 1.0 + (i as f64 * 0.618_034).fract())
            .collect();
        let mut mx = vec![0.0; n];
        let mut my = vec![0.0; n];
        let mut rayleigh = f64::INFINITY;
        for _ in 0..MAX_ITERATIONS {
            mass.mul(&x, &mut mx);
            let mut y = mx.clone();
            factor.solve(&mut y);
            mass.mul(&y, &mut my);
            let ymy: f64 = y.iter().zip(&my).map(|(a, b)| a * b).sum();
            let ymx: f64 = y.iter().zip(&mx).map(|(a, b)| a * b).sum();
            if !(ymy > 0.0 && ymy.is_finite()) {
                break;
            }
            let next = ymx / ymy;
            let scale = ymy.sqrt().recip();
            x = y.into_iter().map(|v| v * scale).collect();
            let settled = (rayleigh - next).abs() <= RAYLEIGH_TOLERANCE * next;
            rayleigh = next;
            if settled {
                break;
            }
        }
        let omega = rayleigh.max(0.0).sqrt();
        if omega.is_finite() && self.modes_above(omega * (1.0 - 1e-9)) {
            return Ok(omega / (2.0 * PI));
        }
        // Inverse iteration settled on a higher mode (or not at all):
        // bisect on the inertia test between 0 and where it fails.
        let mut high = if omega.is_finite() && omega > 0.0 {
            omega
        } else {
            1.0
        };
        while self.modes_above(high) {
            high *= 2.0;
            if !high.is_finite() {
                return Err(Error::Solver(
                    "a ring arc's clamped modes could not be bracketed".to_owned(),
                ));
            }
        }
        let mut low = 0.0;
        for _ in 0..200 {
            let mid = 0.5 * (low + high);
            if self.modes_above(mid) {
                low = mid;
            } else {
                high = mid;
            }
            if high - low <= 1e-12 * high {
                break;
            }
        }
        Ok(0.5 * (low + high) / (2.0 * PI))
    }
}

/// The lowest clamped (fixed-interface) mode of the arc of `span` rad of a
/// ring of `radius` m and `section`, Hz.
pub fn arc_fixed_interface_hz(section: &Section, radius: f64, span: f64) -> Result<f64> {
    ArcMesh::new(section, radius, 0.0, span)?.fundamental_hz()
}

/// The fewest equal arcs into which a gap of `span` rad between two ring
/// nodes splits so that each is at most `widest` rad and its lowest clamped
/// mode lies at or above `band_hz` (Hz; none asked at 0); where that would
/// take arcs shorter than [`MIN_ARC`], the fewest of at most [`MIN_ARC`].
pub fn arc_pieces(
    section: &Section,
    radius: f64,
    span: f64,
    widest: f64,
    band_hz: f64,
) -> Result<usize> {
    let mut pieces = ((span / widest - 1e-9).ceil() as usize).max(1);
    if band_hz.is_nan() || band_hz <= 0.0 {
        return Ok(pieces);
    }
    let most = ((span / MIN_ARC - 1e-9).ceil() as usize).max(pieces);
    let omega = 2.0 * PI * band_hz;
    while pieces < most {
        let arc = ArcMesh::new(section, radius, 0.0, span / pieces as f64)?;
        if arc.modes_above(omega) {
            return Ok(pieces);
        }
        pieces += 1;
    }
    Ok(most)
}
