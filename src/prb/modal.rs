//! Modal analysis of the linearised mechanism: K_r x = ω² M_r x.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::linalg::{Reflections, symmetric_eigen};
use super::linear::LinearModel;
use crate::error::{Error, Result};
use crate::fe::hertz;
use crate::modes::{ModeKind, flapping_mode, share};

/// One eigenmode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Eigenfrequency, Hz (0 for rigid modes).
    pub frequency_hz: f64,
    /// Rigid, flapping or other.
    pub kind: ModeKind,
    /// Share of the static stroke under the actuator that this mode carries,
    /// (φᵀf)²/ω² of fᵀK⁺f at unit modal mass (0 to 1 over the elastic
    /// modes).
    pub actuator_participation: f64,
    /// Share of wing 0's static root rotation under the actuator that this
    /// mode carries, (φᵀf)(φ_θ)/ω² of θ = (K⁺f)_θ (0 for a design without
    /// wings; may be negative where a mode turns the wing the other way).
    pub wing_rotation_share: f64,
    /// Mode shape in independent coordinates x, unit modal mass.
    #[serde(skip)]
    pub reduced_shape: DVector<f64>,
    /// Mode shape in body coordinates (x, y, φ per body; m, m, rad), unit
    /// modal mass.
    #[serde(skip)]
    pub shape: DVector<f64>,
}

/// All modes, ascending in frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalAnalysis {
    /// The modes.
    pub modes: Vec<Mode>,
    /// Index of the flapping mode in `modes`, if the mechanism has an actuator.
    pub flapping: Option<usize>,
}

impl ModalAnalysis {
    /// The flapping mode.
    pub fn flapping_mode(&self) -> Option<&Mode> {
        self.flapping.and_then(|i| self.modes.get(i))
    }

    /// The flapping eigenfrequency, Hz.
    pub fn flapping_frequency_hz(&self) -> Option<f64> {
        self.flapping_mode().map(|m| m.frequency_hz)
    }

    /// The elastic (non-rigid) modes.
    pub fn elastic(&self) -> impl Iterator<Item = &Mode> {
        self.modes.iter().filter(|m| m.kind != ModeKind::Rigid)
    }

    /// The mode whose shape is most like `shape` (body coordinates of the
    /// same bodies, as [`Mode::shape`]) and how alike, by the mass-weighted
    /// modal assurance criterion MAC = (aᵀMb)² / ((aᵀMa)(bᵀMb)) with
    /// `mass` the body coordinates' mass matrix (1: the same shape, 0:
    /// mass-orthogonal). `None` when the sizes differ or `shape` carries
    /// no mass. This follows a mode through an edit by its shape rather
    /// than by its rank.
    pub fn most_like(&self, shape: &DVector<f64>, mass: &DMatrix<f64>) -> Option<(usize, f64)> {
        if shape.len() != mass.nrows() || mass.nrows() != mass.ncols() {
            return None;
        }
        let weighted = mass * shape;
        let own = shape.dot(&weighted);
        if own <= 0.0 {
            return None;
        }
        self.modes
            .iter()
            .enumerate()
            .filter(|(_, m)| m.shape.len() == shape.len())
            .map(|(i, m)| {
                let cross = m.shape.dot(&weighted);
                let theirs = m.shape.dot(&(mass * &m.shape));
                (i, cross * cross / (own * theirs))
            })
            .filter(|(_, mac)| mac.is_finite())
            .max_by(|a, b| a.1.total_cmp(&b.1))
    }
}

/// Relative size (to the largest) below which an elastic eigenvalue ω²
/// counts as a degree of freedom with no stiffness. The round-off of the
/// reduced eigenproblem is about ε λ_max ≈ 2·10⁻¹⁶ λ_max, so this sits 50
/// times above it: the attached-ring model's stiff directions reach
/// λ_max ≈ 10¹⁵ s⁻², where a 5 Hz mode is 10⁻¹² of it.
const ZERO_EIGENVALUE: f64 = 1e-14;

/// The lower triangle of the square `a` replaced by the mean of `a` and
/// aᵀ, the part of (a + aᵀ)/2 that the Cholesky factorisation and the
/// eigensolver read; the upper triangle is left as it was.
fn symmetrise_lower(a: &mut DMatrix<f64>) {
    let n = a.nrows();
    for j in 0..n {
        for i in j + 1..n {
            a[(i, j)] = (a[(i, j)] + a[(j, i)]) * 0.5;
        }
    }
}

/// L⁻¹ for the Cholesky factor L Lᵀ = `mass`; `Err` with `why` when `mass`
/// is not positive definite. Column c of L⁻¹ is zero above c, so each is
/// one triangular solve of L's trailing block: n³/6 operations.
fn inverse_cholesky_factor(mass: DMatrix<f64>, why: &str) -> Result<DMatrix<f64>> {
    let refuse = || Error::Mechanism(why.to_owned());
    let l = mass.cholesky().ok_or_else(refuse)?.unpack();
    let n = l.nrows();
    let mut inverse = DMatrix::identity(n, n);
    for c in 0..n {
        let trailing = l.view_range(c.., c..);
        if !trailing.solve_lower_triangular_mut(&mut inverse.view_range_mut(c.., c)) {
            return Err(refuse());
        }
    }
    Ok(inverse)
}

/// The modes as [`modal_analysis`] and [`flapping_frequency_hz`] both
/// find them, with or without their shapes: one computation, so that a
/// study's flapping frequency equals the modal analysis's to the bit.
struct Spectrum {
    /// The rigid-body motions, mass-normalised, one per column
    /// (independent coordinates).
    rigid: DMatrix<f64>,
    /// The elastic eigenvalues ω², s⁻², ascending.
    eigenvalues: Vec<f64>,
    /// Each elastic mode's share of the static stroke (as
    /// [`Mode::actuator_participation`]).
    stroke: Vec<f64>,
    /// Each elastic mode's share of wing 0's static root rotation (as
    /// [`Mode::wing_rotation_share`]).
    rotation: Vec<f64>,
    /// The elastic mode shapes, one column per eigenvalue (independent
    /// coordinates, unit modal mass), where asked for.
    shapes: Option<DMatrix<f64>>,
    /// The flapping mode's index among all modes, the rigid ones first.
    flapping: Option<usize>,
}

impl Spectrum {
    /// Solves the eigenproblem of `lin`, the elastic shapes only when
    /// `shapes` (see [`modal_analysis`]). The actuator's and the wing
    /// root's components of each mode, φᵀf = yᵀ(L⁻¹ Zᵀ f), are carried
    /// through the eigensolver as two tracked rows, the same rows with or
    /// without the shapes.
    fn new(lin: &LinearModel, shapes: bool) -> Result<Spectrum> {
        let k = lin.dof();
        let rigid = &lin.rigid;
        // The elastic problem (Zᵀ M Z, Zᵀ K Z) and the reflections that
        // give the basis Z, k × (k − rigid) (none without rigid modes:
        // Z = I).
        let (normalised, mut m_e, k_e, complement) = if rigid.ncols() > 0 {
            // Rigid modes, mass-normalised: X (Xᵀ M X)^(-1/2) via Cholesky.
            let m_rr = rigid.tr_mul(&(&lin.mass * rigid));
            let l_inv = inverse_cholesky_factor(m_rr, "the rigid-body motions carry no mass")?;
            // An orthonormal basis of the M-orthogonal complement of the
            // rigid motions, null(Rᵀ M) = range(M R)⊥: the last columns of
            // the full Q of M R's Householder QR. (A row-echelon null space
            // pivots on the first entry above its tolerance, which can be
            // tiny beside the others: its basis then has entries of 10¹¹
            // and the elastic frequencies came out with random errors of
            // 10⁻⁴.) Zᵀ A Z is the trailing block of Qᵀ A Q, which the
            // reflections give in O(k²) where the products with Z cost
            // O(k³).
            let reflections = Reflections::new(&lin.mass * rigid);
            (
                rigid * l_inv.transpose(),
                reflections.congruence(&lin.mass),
                reflections.congruence(&lin.stiffness),
                Some(reflections),
            )
        } else {
            (
                DMatrix::zeros(k, 0),
                lin.mass.clone(),
                lin.stiffness.clone(),
                None,
            )
        };
        let n = m_e.nrows();
        let mut spectrum = Spectrum {
            rigid: normalised,
            eigenvalues: Vec::with_capacity(n),
            stroke: Vec::with_capacity(n),
            rotation: Vec::with_capacity(n),
            shapes: None,
            flapping: None,
        };
        if n == 0 {
            spectrum.shapes = shapes.then(|| DMatrix::zeros(k, 0));
            return Ok(spectrum);
        }
        symmetrise_lower(&mut m_e);
        let l_inv = inverse_cholesky_factor(m_e, "the mass matrix is not positive definite")?;
        let mut a = &l_inv * k_e * l_inv.transpose();
        symmetrise_lower(&mut a);
        let lower_finite = (0..n).all(|j| (j..n).all(|i| a[(i, j)].is_finite()));
        if !lower_finite {
            return Err(Error::Solver("non-finite stiffness".to_owned()));
        }
        let project = |v: &DVector<f64>| -> DVector<f64> {
            match &complement {
                Some(reflections) => &l_inv * reflections.complement_transpose_mul(v),
                None => &l_inv * v,
            }
        };
        let mut tracked = DMatrix::zeros(2, n);
        tracked.set_row(0, &project(&lin.actuator).transpose());
        if let Some(row) = lin.wing_root_rows.first() {
            tracked.set_row(1, &project(row).transpose());
        }
        let (eigenvalues, projected) = symmetric_eigen(a, tracked, shapes)
            .ok_or_else(|| Error::Solver("the eigenvalue iteration did not converge".to_owned()))?;
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&i, &j| eigenvalues[i].total_cmp(&eigenvalues[j]));
        let largest = eigenvalues
            .iter()
            .fold(0.0, |m: f64, l| m.max(l.abs()))
            .max(f64::MIN_POSITIVE);
        let (mut stroke_total, mut rotation_total) = (0.0, 0.0);
        for &i in &order {
            let lambda = eigenvalues[i];
            if lambda <= ZERO_EIGENVALUE * largest {
                return Err(Error::Mechanism(
                    "a degree of freedom has no stiffness: a joint or strut leaves part of the \
                     mechanism free to move"
                        .to_owned(),
                ));
            }
            let drive = projected[(0, i)];
            let stroke = drive * drive / lambda;
            let rotation = drive * projected[(1, i)] / lambda;
            stroke_total += stroke;
            rotation_total += rotation;
            spectrum.eigenvalues.push(lambda);
            spectrum.stroke.push(stroke);
            spectrum.rotation.push(rotation);
        }
        for (stroke, rotation) in spectrum.stroke.iter_mut().zip(&mut spectrum.rotation) {
            *stroke = share(stroke_total, *stroke);
            *rotation = share(rotation_total, *rotation);
        }
        if shapes {
            let y = projected.rows(2, n).select_columns(&order);
            let elastic = l_inv.transpose() * y;
            spectrum.shapes = Some(match &complement {
                Some(reflections) => reflections.complement_mul(&elastic),
                None => elastic,
            });
        }
        // As in the beam model: the wing's rotation tells the flapping mode.
        let rigid_modes = std::iter::repeat_n((ModeKind::Rigid, 0.0, 0.0), spectrum.rigid.ncols());
        let elastic_modes = spectrum
            .rotation
            .iter()
            .zip(&spectrum.stroke)
            .map(|(&rotation, &stroke)| (ModeKind::Other, rotation, stroke));
        spectrum.flapping = flapping_mode(
            rigid_modes.chain(elastic_modes),
            rotation_total,
            stroke_total,
            lin.length_scale,
        );
        Ok(spectrum)
    }
}

/// Solves K_r x = ω² M_r x and names the modes.
///
/// The rigid-body motions of free flight are known exactly
/// ([`LinearModel::rigid`]); they are split off first, and the elastic modes
/// are found in their M_r-orthogonal complement Z (Zᵀ M_r X_rigid = 0) by
/// Cholesky reduction to a symmetric standard problem
/// (L⁻¹ Zᵀ K_r Z L⁻ᵀ y = ω² y, x = Z L⁻ᵀ y), solved by
/// `symmetric_eigen`. This keeps the tiny rigid eigenvalues' round-off
/// from ever being mistaken for elastic modes, however wide the spread of
/// frequencies.
///
/// The flapping mode (the paper, §5: "not necessarily the first
/// eigenfrequency") is told by the wing's motion, as in the beam model
/// ([`crate::analysis::fe_modal_analysis`]): the elastic mode that carries
/// the largest share of wing 0's static root rotation under the actuator,
/// (φᵀf)(φ_θ)/ω²; where the actuator does not turn the wing statically (no
/// wings, or clamped wings at the ring's equator) the largest share of the
/// static stroke, (φᵀf)²/ω². The attached-ring model has the ring's own
/// ovalisation as a mode, which takes most of the stroke but turns the
/// wings little.
///
/// Fails when M_r is not positive definite, or when an elastic mode has no
/// stiffness (a degree of freedom that nothing holds).
pub fn modal_analysis(lin: &LinearModel) -> Result<ModalAnalysis> {
    let spectrum = Spectrum::new(lin, true)?;
    let mut modes = Vec::with_capacity(lin.dof());
    for x in spectrum.rigid.column_iter() {
        let x: DVector<f64> = x.into_owned();
        modes.push(Mode {
            frequency_hz: 0.0,
            kind: ModeKind::Rigid,
            actuator_participation: 0.0,
            wing_rotation_share: 0.0,
            shape: lin.to_body(&x),
            reduced_shape: x,
        });
    }
    if let Some(shapes) = &spectrum.shapes {
        for (i, x) in shapes.column_iter().enumerate() {
            let x: DVector<f64> = x.into_owned();
            modes.push(Mode {
                frequency_hz: hertz(spectrum.eigenvalues[i]),
                kind: ModeKind::Other,
                actuator_participation: spectrum.stroke[i],
                wing_rotation_share: spectrum.rotation[i],
                shape: lin.to_body(&x),
                reduced_shape: x,
            });
        }
    }
    if let Some(mode) = spectrum.flapping.and_then(|i| modes.get_mut(i)) {
        mode.kind = ModeKind::Flapping;
    }
    Ok(ModalAnalysis {
        modes,
        flapping: spectrum.flapping,
    })
}

/// The flapping eigenfrequency of `lin`, Hz, as [`modal_analysis`] finds it
/// (to the bit), without the mode shapes: the eigensolver then carries two
/// rows instead of the eigenvectors. `None` where the mechanism has no
/// flapping mode; fails where [`modal_analysis`] does.
pub fn flapping_frequency_hz(lin: &LinearModel) -> Result<Option<f64>> {
    let spectrum = Spectrum::new(lin, false)?;
    let rigid = spectrum.rigid.ncols();
    Ok(spectrum
        .flapping
        .and_then(|i| i.checked_sub(rigid))
        .and_then(|i| spectrum.eigenvalues.get(i))
        .map(|&lambda| hertz(lambda)))
}

/// The flapping eigenfrequency of `lin`, Hz, as [`flapping_frequency_hz`]
/// finds it (to round-off, not to the bit), by inverse iteration where the
/// mode it converges to can be shown to be the flapping one without the
/// others, else by [`flapping_frequency_hz`] itself.
///
/// Inverse iteration x ← K⁻¹ M x on the elastic problem starts from the
/// static response u = K⁻¹ f to the actuator, whose modes it weights by
/// their (φᵀf)/ω²: it converges to the lowest mode that the actuator
/// moves. Here the Ritz pair of the lowest ω² in the Krylov subspace of
/// its iterates (Rayleigh–Ritz on Vᵀ K V, V kept M-orthonormal) reaches that
/// limit in fewer steps of one Cholesky factor (about six on Design 3
/// against eight), unless modes below that
/// one grow from round-off first (Design 1's flexible wings, Design 4's
/// two modes at 9.4 and 9.7 Hz), which it gives up on once its residual
/// stops falling. It shows the flapping modes of Designs 2 and 3, which
/// carry over 90 % of the static stroke; the first versions' carry 30 %
/// (their ring's ovalisation the rest), too little for the bound below,
/// and go to the full eigensolver.
///
/// It is accepted where the residual of the pencil (M, K) in the K⁻¹
/// norm puts an eigenvalue within 10⁻⁸ of the Rayleigh quotient (the
/// residual bound of a symmetric matrix, ‖A y − μ y‖/‖y‖, for
/// A = L⁻¹ M L⁻ᵀ, K = L Lᵀ, y = Lᵀ x), and where its mode wins
/// [`flapping_mode`]'s choice whatever the other modes are: the static
/// totals S = fᵀK⁻¹f, R = gᵀK⁻¹f and T = gᵀK⁻¹g (g wing 0's root row)
/// bound the others' shares, Σ_{i≠j} |(φᵢᵀf)(φᵢᵀg)|/ω_i² ≤ √((S − s_j)(T − t_j))
/// by Cauchy and Schwarz (s_j, t_j the mode's own (φᵀf)²/ω² and
/// (φᵀg)²/ω²), so a mode whose own share of R exceeds that bound is the
/// largest; where the actuator does not turn the wing, a mode with over
/// half of the static stroke is. Where either test fails or is too close
/// to call, the full eigensolver decides.
///
/// The bound holds for an exact mode shape. An accepted x may still mix
/// in a mode whose eigenvalue lies within about 200 times the tolerance
/// (2·10⁻⁶) of its own, and a pair whose combined share wins could then
/// be taken for the one of the two that `flapping_mode` would not pick:
/// the frequency returned is then off by at most that gap. Over the
/// presets, the archived designs and 128 generated ones the two paths
/// agree to 10⁻⁸ (measured 4.7·10⁻¹⁰ on Design 2, the full eigensolver's
/// round-off: its matrix spans eleven decades of ω²).
///
/// Differences from [`flapping_frequency_hz`], none reachable by a design
/// that validates today: a degree of freedom whose stiffness is positive
/// but below 10⁻¹⁴ of the stiffest (relative to its mass), or a mass
/// matrix that is only semidefinite, is refused there and solved here; a
/// degree of freedom with no stiffness at all fails the Cholesky
/// factorisation here too and is refused by the full path.
pub fn flapping_frequency_hz_by_inverse_iteration(lin: &LinearModel) -> Result<Option<f64>> {
    match certified_flapping_eigenvalue(lin) {
        Some(lambda) => Ok(Some(hertz(lambda))),
        None => flapping_frequency_hz(lin),
    }
}

/// Inverse iterations at most before the full eigensolver takes over.
const MAX_INVERSE_ITERATIONS: usize = 40;
/// The residual bound, a share of the Rayleigh quotient, at which inverse
/// iteration has converged: an eigenvalue of the pencil lies within 10⁻⁸
/// of it (the quotient's own error is of the order of the bound's square
/// over the gap to the next mode). The residual's round-off floor lies at
/// 1 to 2·10⁻⁹ for a tenth of Design 3's tolerance samples.
const INVERSE_ITERATION_TOLERANCE: f64 = 1e-8;
/// Inverse iteration gives up where its residual has not halved over this
/// many steps (Design 3's falls by 7 or more a step).
const STALLED_AFTER: usize = 3;
/// The share of a static total by which the certificate must clear its
/// bound.
const CERTIFICATE_SLACK: f64 = 1e-4;

/// The flapping eigenvalue ω² (s⁻²) of
/// [`flapping_frequency_hz_by_inverse_iteration`]; `None` where it is not
/// shown.
fn certified_flapping_eigenvalue(lin: &LinearModel) -> Option<f64> {
    let root = lin.wing_root_rows.first();
    let symmetric = |mut a: DMatrix<f64>| {
        symmetrise_lower(&mut a);
        a.fill_upper_triangle_with_lower_triangle();
        a
    };
    let reflections = (lin.rigid.ncols() > 0).then(|| Reflections::new(&lin.mass * &lin.rigid));
    let (k, f, g) = match &reflections {
        Some(r) => (
            r.congruence(&lin.stiffness),
            r.complement_transpose_mul(&lin.actuator),
            root.map(|row| r.complement_transpose_mul(row)),
        ),
        None => (
            symmetric(lin.stiffness.clone()),
            lin.actuator.clone(),
            root.cloned(),
        ),
    };
    // M's products: Zᵀ M Z x through the reflections where there are rigid
    // motions (M's congruence would cost more than the products it
    // serves), else M itself.
    let grounded = match reflections {
        Some(_) => DMatrix::zeros(0, 0),
        None => symmetric(lin.mass.clone()),
    };
    let mass_times = |x: &DVector<f64>| match &reflections {
        Some(r) => r.complement_transpose_mul(&times(&lin.mass, &r.complement_mul_vector(x))),
        None => times(&grounded, x),
    };
    let n = k.nrows();
    if n == 0 {
        return None;
    }
    let g = g.unwrap_or_else(|| DVector::zeros(n));
    let factor = k.clone().cholesky()?;
    let u = factor.solve(&f);
    let w = factor.solve(&g);
    let (stroke, rotation, turning) = (f.dot(&u), g.dot(&u), g.dot(&w));
    if !(stroke.is_finite() && stroke > 0.0 && rotation.is_finite() && turning.is_finite()) {
        return None;
    }
    // As `flapping_mode` decides whether the wing's rotation or the stroke
    // tells the flapping mode; too close to call is left to it.
    let (turn, threshold) = (rotation.abs() * lin.length_scale, 1e-3 * stroke);
    if (turn - threshold).abs() <= CERTIFICATE_SLACK * (turn + threshold) {
        return None;
    }
    let turns = turn > threshold;
    let l = factor.l();
    let size = u.amax();
    if !(size > 0.0 && size.is_finite()) {
        return None;
    }
    // The Krylov subspace of K⁻¹M from u, M-orthonormal (each new vector
    // orthogonalised twice against the others), with the products M v and
    // K v of its vectors: its Ritz pair of the lowest ω² is inverse
    // iteration's limit, reached in fewer steps.
    let mut next = u / size;
    let (mut basis, mut m_basis, mut k_basis): (Vec<DVector<f64>>, Vec<DVector<f64>>, Vec<_>) =
        (Vec::new(), Vec::new(), Vec::new());
    let mut residuals = Vec::with_capacity(MAX_INVERSE_ITERATIONS);
    for _ in 0..MAX_INVERSE_ITERATIONS {
        let mut v = next;
        let mut mv = mass_times(&v);
        for _ in 0..2 {
            for (b, mb) in basis.iter().zip(&m_basis) {
                let c = mb.dot(&v);
                v.axpy(-c, b, 1.0);
                mv.axpy(-c, mb, 1.0);
            }
        }
        let norm = v.dot(&mv).sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return None;
        }
        v /= norm;
        mv /= norm;
        k_basis.push(times(&k, &v));
        basis.push(v);
        m_basis.push(mv);
        let m = basis.len();
        let projected = DMatrix::from_fn(m, m, |i, j| {
            0.5 * (basis[i].dot(&k_basis[j]) + basis[j].dot(&k_basis[i]))
        });
        let ritz = projected.symmetric_eigen();
        let lowest = ritz.eigenvalues.imin();
        let y = ritz.eigenvectors.column(lowest);
        let combine = |vectors: &[DVector<f64>]| -> DVector<f64> {
            let mut out = DVector::zeros(n);
            for (vector, &c) in vectors.iter().zip(y.iter()) {
                out.axpy(c, vector, 1.0);
            }
            out
        };
        let (x, mx, kx) = (combine(&basis), combine(&m_basis), combine(&k_basis));
        let (xmx, xkx) = (x.dot(&mx), x.dot(&kx));
        if !(xmx > 0.0 && xkx > 0.0 && xmx.is_finite() && xkx.is_finite()) {
            return None;
        }
        // The pencil (M, K): μ = xᵀMx / xᵀKx = 1/ω², its residual
        // s = M x − μ K x in the K⁻¹ norm against x's K norm.
        let mu = xmx / xkx;
        let residual = l.solve_lower_triangular(&(&mx - &kx * mu))?.norm() / (mu * xkx.sqrt());
        if residual <= INVERSE_ITERATION_TOLERANCE {
            let phi = &x / xmx.sqrt();
            let lambda = xkx / xmx;
            let (drive, turned) = (phi.dot(&f), phi.dot(&g));
            let own_stroke = drive * drive / lambda;
            let others_stroke = stroke - own_stroke + CERTIFICATE_SLACK * stroke;
            let wins = if turns {
                let own = drive * turned / lambda;
                let others_turning =
                    turning - turned * turned / lambda + CERTIFICATE_SLACK * turning;
                own * rotation > 0.0
                    && own.abs() > (others_stroke.max(0.0) * others_turning.max(0.0)).sqrt()
            } else {
                own_stroke > others_stroke
            };
            return wins.then_some(lambda);
        }
        let stalled = residuals
            .len()
            .checked_sub(STALLED_AFTER)
            .and_then(|i| residuals.get(i))
            .is_some_and(|&earlier| residual > 0.5 * earlier);
        if stalled || !residual.is_finite() {
            return None;
        }
        residuals.push(residual);
        next = factor.solve(&m_basis[m - 1]);
    }
    None
}

/// A x for the square `a`, column by column over its contiguous entries
/// (a quarter of the instructions of nalgebra's general product at 57 × 57;
/// `linalg`'s `symmetric_mul_lower`, which reads half the entries, made a
/// tolerance sample 2 % slower).
fn times(a: &DMatrix<f64>, x: &DVector<f64>) -> DVector<f64> {
    let n = a.nrows();
    let mut y = vec![0.0; n];
    if n > 0 {
        for (column, &xj) in a.as_slice().chunks_exact(n).zip(x.as_slice()) {
            for (yi, &aij) in y.iter_mut().zip(column) {
                *yi += aij * xj;
            }
        }
    }
    DVector::from_vec(y)
}

/// The static response to a unit actuator force from the elastic modes:
/// x = Σ φ_i (φ_iᵀ f_r) / ω_i² (rigid modes carry no internal force).
pub fn static_response(lin: &LinearModel, modal: &ModalAnalysis) -> DVector<f64> {
    let mut x = DVector::zeros(lin.dof());
    for m in modal.elastic() {
        let omega = 2.0 * std::f64::consts::PI * m.frequency_hz;
        x += &m.reduced_shape * (m.reduced_shape.dot(&lin.actuator) / (omega * omega));
    }
    x
}

#[cfg(test)]
#[allow(clippy::expect_used, clippy::panic)]
mod tests {
    use super::*;
    use crate::design::{ARCHIVED_NAMES, PRESET_NAMES, preset};
    use crate::mechanism::Mechanism;

    /// Inverse iteration shows the flapping modes of Designs 2 and 3 (so
    /// that their tolerance samples take the cheap path)
    /// at the full eigensolver's frequency to 10⁻⁸ (measured 4.7·10⁻¹⁰ on
    /// Design 2: the full eigensolver's round-off, whose matrix spans
    /// eleven decades of ω²). Where modes lie below the flapping one,
    /// inverse iteration from zero tends to them and the full eigensolver
    /// decides: Design 1's flexible wings, and Design 4's two modes at
    /// 9.4 and 9.7 Hz, which its actuator does not move but which grow
    /// from round-off by 7.8 times an iteration; the first versions'
    /// flapping modes carry too little of the stroke for the bound. The
    /// bare ring's is shown by the stroke.
    #[test]
    fn inverse_iteration_shows_the_shipped_flapping_modes() {
        for name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
            let design = preset(name).expect("a shipped design");
            let mechanism = Mechanism::from_design(&design).expect("it builds");
            let lin = LinearModel::new(&mechanism).expect("it linearises");
            let full = flapping_frequency_hz(&lin)
                .expect("it solves")
                .expect("it has a flapping mode");
            match certified_flapping_eigenvalue(&lin) {
                Some(lambda) => {
                    let fast = hertz(lambda);
                    assert!(
                        (fast - full).abs() <= 1e-8 * full,
                        "{name}: {fast} against {full} Hz"
                    );
                }
                None => assert!(
                    !["ring", "design2", "design3"].contains(name),
                    "{name}: inverse iteration did not show the flapping mode"
                ),
            }
        }
    }
}
