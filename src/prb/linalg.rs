//! Small dense linear algebra the solver needs beyond nalgebra.

use nalgebra::{DMatrix, DVector};

/// A basis of the null space of `a` (m × n), the rank of `a`, and the free
/// columns (the coordinates chosen as independent: row f of the basis is the
/// unit vector of its column).
///
/// Gauss–Jordan elimination to reduced row echelon form with partial
/// pivoting, column by column; a column whose best pivot is below
/// `rel_tol · max|a|` is free. Each free column f gives the basis vector with
/// 1 at f and −R[i, f] at the i-th pivot column (coordinate partitioning:
/// the free coordinates are the independent ones). Cost O(m² n).
pub fn null_space(a: &DMatrix<f64>, rel_tol: f64) -> (DMatrix<f64>, usize, Vec<usize>) {
    let (m, n) = a.shape();
    let mut r = a.clone();
    let scale = a.amax().max(f64::MIN_POSITIVE);
    let tol = rel_tol * scale;
    let mut pivots: Vec<usize> = Vec::with_capacity(m.min(n));
    let mut free: Vec<usize> = Vec::with_capacity(n);
    let mut row = 0;
    for col in 0..n {
        if row == m {
            free.push(col);
            continue;
        }
        let (mut best, mut best_val) = (row, 0.0);
        for i in row..m {
            let v = r[(i, col)].abs();
            if v > best_val {
                best = i;
                best_val = v;
            }
        }
        if best_val <= tol {
            free.push(col);
            continue;
        }
        r.swap_rows(row, best);
        let p = r[(row, col)];
        for j in col..n {
            r[(row, j)] /= p;
        }
        for i in 0..m {
            if i != row {
                let f = r[(i, col)];
                if f != 0.0 {
                    for j in col..n {
                        let v = r[(row, j)];
                        r[(i, j)] -= f * v;
                    }
                }
            }
        }
        pivots.push(col);
        row += 1;
    }
    let mut basis = DMatrix::zeros(n, free.len());
    for (k, &f) in free.iter().enumerate() {
        basis[(f, k)] = 1.0;
        for (i, &p) in pivots.iter().enumerate() {
            basis[(p, k)] = -r[(i, f)];
        }
    }
    (basis, pivots.len(), free)
}

/// A factor L (n × r) of the symmetric positive semi-definite `a` (n × n)
/// with a ≈ L Lᵀ and r its numerical rank: the pivoted Cholesky
/// factorisation, stopped once the largest remaining diagonal is below
/// `rel_tol` times a's largest. Cost O(n² r), against O(n³) for an
/// eigendecomposition, for matrices of low rank such as the damping of a
/// few dampers.
pub fn low_rank_factor(a: &DMatrix<f64>, rel_tol: f64) -> DMatrix<f64> {
    let n = a.nrows();
    let mut residual: Vec<f64> = (0..n).map(|i| a[(i, i)]).collect();
    let largest = residual.iter().fold(0.0, |m: f64, &d| m.max(d));
    let mut columns: Vec<Vec<f64>> = Vec::new();
    while columns.len() < n {
        let (pivot, &d) = residual
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap_or((0, &0.0));
        if d <= rel_tol * largest || d <= 0.0 {
            break;
        }
        let root = d.sqrt();
        let column: Vec<f64> = (0..n)
            .map(|i| {
                let earlier: f64 = columns.iter().map(|c| c[i] * c[pivot]).sum();
                (a[(i, pivot)] - earlier) / root
            })
            .collect();
        for (r, l) in residual.iter_mut().zip(&column) {
            *r -= l * l;
        }
        residual[pivot] = 0.0;
        columns.push(column);
    }
    DMatrix::from_fn(n, columns.len(), |i, c| columns[c][i])
}

/// The largest magnitude among `values` (0 for none), as nalgebra's `amax`
/// folds it, NaNs included (simba's `simd_max`: a ≥ b ? a : b), over a
/// contiguous slice: a fifth of the instructions of `amax`'s general
/// matrix iterator.
pub fn largest_magnitude(values: &[f64]) -> f64 {
    let mut all = values.iter().map(|v| v.abs());
    let first = all.next().unwrap_or(0.0);
    all.fold(first, |a, b| if a >= b { a } else { b })
}

/// The Householder reflections of a tall matrix's QR factorisation,
/// Q = H₁ H₂ … H_r with Hⱼ = I − τⱼ vⱼ vⱼᵀ and Qᵀ a = [R; 0] for a's r
/// columns: the orthonormal complement of a's range, and congruences onto
/// it, without forming Q.
pub struct Reflections {
    /// (vⱼ, τⱼ) per column of a; τⱼ = 0 for a column with nothing left
    /// below its diagonal.
    reflections: Vec<(DVector<f64>, f64)>,
}

impl Reflections {
    /// The reflections that reduce `a` (n × r, r ≤ n) to upper triangular
    /// form, each chosen as in LAPACK's dgeqr2 (vⱼ's diagonal entry
    /// x₀ − α with α = −sign(x₀) ‖x‖, so that nothing cancels).
    pub fn new(mut a: DMatrix<f64>) -> Reflections {
        let (n, r) = a.shape();
        let mut reflections = Vec::with_capacity(r.min(n));
        for j in 0..r.min(n) {
            let mut v = DVector::zeros(n);
            v.rows_mut(j, n - j).copy_from(&a.view((j, j), (n - j, 1)));
            let norm = v.norm();
            if norm == 0.0 {
                reflections.push((v, 0.0));
                continue;
            }
            let alpha = if v[j] > 0.0 { -norm } else { norm };
            v[j] -= alpha;
            let tau = 2.0 / v.norm_squared();
            // The remaining columns: a ← a − τ v (vᵀ a).
            let rest = a.columns_range(j..);
            let w = rest.tr_mul(&v);
            a.columns_range_mut(j..).ger(-tau, &v, &w, 1.0);
            reflections.push((v, tau));
        }
        Reflections { reflections }
    }

    /// Z y for Z the last n − r columns of Q (an orthonormal basis of the
    /// complement of a's range, n × (n − r)) and `y` with n − r rows:
    /// Q [0; y], the reflections applied in turn, without forming Z.
    /// Panics when `y` has not n − r rows (the elastic problem's size).
    pub fn complement_mul(&self, y: &DMatrix<f64>) -> DMatrix<f64> {
        let (n, r) = self.shape();
        let mut z = DMatrix::zeros(n, y.ncols());
        z.rows_mut(r, n - r).copy_from(y);
        for (v, tau) in self.reflections.iter().rev() {
            let w = z.tr_mul(v);
            z.ger(-tau, v, &w, 1.0);
        }
        z
    }

    /// Z y for one vector `y` with n − r rows ([`Reflections::complement_mul`]
    /// of one column). Panics when `y` has not n − r rows.
    pub fn complement_mul_vector(&self, y: &DVector<f64>) -> DVector<f64> {
        let (n, r) = self.shape();
        let mut z = DVector::zeros(n);
        z.rows_mut(r, n - r).copy_from(y);
        for (v, tau) in self.reflections.iter().rev() {
            let d = v.dot(&z);
            z.axpy(-tau * d, v, 1.0);
        }
        z
    }

    /// Zᵀ v for Z of [`Reflections::complement_mul`] and `v` with n rows:
    /// the trailing n − r entries of Qᵀ v = H_r … H₁ v. Panics when `v`
    /// has not n rows.
    pub fn complement_transpose_mul(&self, v: &DVector<f64>) -> DVector<f64> {
        let (n, r) = self.shape();
        let mut z = v.clone();
        for (h, tau) in &self.reflections {
            let d = h.dot(&z);
            z.axpy(-tau * d, h, 1.0);
        }
        z.rows(r, n - r).into_owned()
    }

    /// Zᵀ s Z for the symmetric `s` (n × n) and Z of
    /// [`Reflections::complement_mul`]:
    /// the trailing block of Qᵀ s Q, each reflection applied to both sides
    /// at once as the rank-two update H s H = s − v wᵀ − w vᵀ with
    /// p = τ s v and w = p − (τ/2)(vᵀp) v, on the lower triangle (the
    /// upper one is neither read nor updated, and comes back its mirror).
    /// Panics when `s` is not n × n.
    pub fn congruence(&self, s: &DMatrix<f64>) -> DMatrix<f64> {
        let (n, r) = self.shape();
        let mut b = s.clone();
        let columns = b.as_mut_slice();
        for (v, tau) in &self.reflections {
            let p = symmetric_mul_lower(columns, n, 0, v) * *tau;
            let w = &p - v * (0.5 * tau * v.dot(&p));
            subtract_symmetric_rank_two_lower(columns, n, 0, v, &w);
        }
        let m = n - r;
        let mut trailing = Vec::with_capacity(m * m);
        for c in r..n {
            trailing.extend_from_slice(&columns[c * n + r..(c + 1) * n]);
        }
        let mut trailing = DMatrix::from_vec(m, m, trailing);
        trailing.fill_upper_triangle_with_lower_triangle();
        trailing
    }

    /// (n, r): the size of the vectors and the number of reflections.
    fn shape(&self) -> (usize, usize) {
        let n = self.reflections.first().map_or(0, |(v, _)| v.len());
        (n, self.reflections.len())
    }
}

/// The eigenvalues λⱼ of the symmetric `a` (n × n; only its lower
/// triangle enters the reduction) and the projections of chosen vectors
/// onto its unit eigenvectors yⱼ: `tracked` (m × n) holds the vectors as
/// its rows wᵢᵀ and comes back as W Y, column j holding wᵢᵀ yⱼ, followed
/// by the n rows of Y itself when `eigenvectors`. The eigenvalues come in
/// no particular order, column j with λⱼ. `None` where `a` has a
/// non-finite entry, `tracked` has not n columns, or the iteration does
/// not converge.
///
/// Householder reduction to tridiagonal form, then implicit symmetric QR
/// steps with Wilkinson's shift (Golub & Van Loan, Algorithms 8.3.1 and
/// 8.3.3, as nalgebra's `SymmetricEigen`), each reflection and rotation
/// applied to the tracked rows as it is made; the eigenvectors' Householder
/// product is assembled backwards, as LAPACK's dorgtr does. The eigenvalues
/// are the same with or without the eigenvectors, and each tracked row's
/// projections the same whatever else is tracked: a study that needs two
/// projections pays O(1) per rotation where the eigenvectors cost O(n).
pub fn symmetric_eigen(
    mut a: DMatrix<f64>,
    mut tracked: DMatrix<f64>,
    eigenvectors: bool,
) -> Option<(Vec<f64>, DMatrix<f64>)> {
    let n = a.nrows();
    if a.ncols() != n || tracked.ncols() != n {
        return None;
    }
    if !a.as_slice().iter().all(|x| x.is_finite()) {
        return None;
    }
    // Over the contiguous entries: nalgebra's element iterators cost several
    // instructions an entry.
    let scale = a.as_slice().iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    if scale > 0.0 {
        a.as_mut_slice().iter_mut().for_each(|x| *x /= scale);
    }
    let mut off = vec![0.0; n.saturating_sub(1)];
    let mut reflections = Vec::new();
    let columns = a.as_mut_slice();
    for i in 0..n.saturating_sub(2) {
        let first = i + 1;
        let mut v = DVector::from_column_slice(&columns[i * n + first..(i + 1) * n]);
        let mut unit = 1.0;
        let mut squared = v.norm_squared();
        if squared < f64::MIN_POSITIVE / f64::EPSILON {
            let largest = v.amax();
            if largest == 0.0 {
                continue;
            }
            // Entries so small that ‖v‖² would underflow: v scaled by a
            // power of two (exactly; the reflection is the same).
            unit = 2f64.powi((largest.log2().floor() as i32).max(f64::MIN_EXP - 1));
            v /= unit;
            squared = v.norm_squared();
        }
        let norm = squared.sqrt();
        let alpha = if v[0] > 0.0 { -norm } else { norm };
        off[i] = alpha * unit;
        v[0] -= alpha;
        let tau = 2.0 / v.norm_squared();
        let p = symmetric_mul_lower(columns, n, first, &v) * tau;
        let w = &p - &v * (0.5 * tau * v.dot(&p));
        // The trailing block's lower triangle: H B H = B − v wᵀ − w vᵀ.
        subtract_symmetric_rank_two_lower(columns, n, first, &v, &w);
        reflect_columns(&mut tracked, first, &v, tau);
        if eigenvectors {
            reflections.push((first, v, tau));
        }
    }
    if n >= 2 {
        off[n - 2] = a[(n - 1, n - 2)];
    }
    if eigenvectors {
        // H₀ H₁ … applied to I from the last: each touches only the
        // trailing block that the later ones have filled.
        let mut q = DMatrix::identity(n, n);
        for (first, v, tau) in reflections.iter().rev() {
            let mut block = q.view_range_mut(*first.., *first..);
            let w = block.tr_mul(v);
            block.ger(-tau, v, &w, 1.0);
        }
        let m = tracked.nrows();
        let mut both = DMatrix::zeros(m + n, n);
        both.rows_mut(0, m).copy_from(&tracked);
        both.rows_mut(m, n).copy_from(&q);
        tracked = both;
    }
    let mut diag: Vec<f64> = (0..n).map(|i| a[(i, i)]).collect();
    tridiagonal_qr(&mut diag, &mut off, &mut tracked)?;
    for d in &mut diag {
        *d *= scale;
    }
    Some((diag, tracked))
}

/// B v for the symmetric trailing block B = a[first.., first..] of the
/// n × n matrix `columns` (column-major, its lower triangle read): each
/// column gives its dot product with v and its share of the others in one
/// pass.
fn symmetric_mul_lower(columns: &[f64], n: usize, first: usize, v: &DVector<f64>) -> DVector<f64> {
    let v = v.as_slice();
    let mut p = vec![0.0; v.len()];
    for (j, &vj) in v.iter().enumerate() {
        let column = &columns[(first + j) * n + first + j..(first + j + 1) * n];
        let (below, vt, pt) = (&column[1..], &v[j + 1..], &mut p[j + 1..]);
        let len = below.len().min(vt.len()).min(pt.len());
        let mut dot = column[0] * vj;
        for k in 0..len {
            dot += below[k] * vt[k];
            pt[k] += below[k] * vj;
        }
        p[j] += dot;
    }
    DVector::from_vec(p)
}

/// B ← B − v wᵀ − w vᵀ on the lower triangle of the trailing block
/// B = a[first.., first..] of the n × n matrix `columns` (column-major).
fn subtract_symmetric_rank_two_lower(
    columns: &mut [f64],
    n: usize,
    first: usize,
    v: &DVector<f64>,
    w: &DVector<f64>,
) {
    let (v, w) = (v.as_slice(), w.as_slice());
    for j in 0..v.len() {
        let column = &mut columns[(first + j) * n + first + j..(first + j + 1) * n];
        let (vt, wt) = (&v[j..], &w[j..]);
        let (vj, wj) = (v[j], w[j]);
        let len = column.len().min(vt.len()).min(wt.len());
        for k in 0..len {
            column[k] -= vt[k] * wj + wt[k] * vj;
        }
    }
}

/// `tracked` ← `tracked` H on its columns from `first` on, for the
/// reflection H = I − τ v vᵀ: each row r takes −τ (r·v) vᵀ.
fn reflect_columns(tracked: &mut DMatrix<f64>, first: usize, v: &DVector<f64>, tau: f64) {
    let m = tracked.nrows();
    let columns = tracked.as_mut_slice();
    let mut dots = vec![0.0; m];
    for (k, vk) in v.iter().enumerate() {
        let column = &columns[(first + k) * m..(first + k + 1) * m];
        for (d, c) in dots.iter_mut().zip(column) {
            *d += c * vk;
        }
    }
    for (k, vk) in v.iter().enumerate() {
        let column = &mut columns[(first + k) * m..(first + k + 1) * m];
        for (c, d) in column.iter_mut().zip(&dots) {
            *c -= tau * d * vk;
        }
    }
}

/// Columns i and i + 1 of `tracked` (m × n) turned by the plane rotation
/// [c, s; −s, c]: (cᵢ, cᵢ₊₁) ← (c cᵢ − s cᵢ₊₁, s cᵢ + c cᵢ₊₁).
fn rotate_columns(tracked: &mut DMatrix<f64>, i: usize, c: f64, s: f64) {
    let m = tracked.nrows();
    let (left, right) = tracked.as_mut_slice().split_at_mut((i + 1) * m);
    for (p, q) in left[i * m..].iter_mut().zip(&mut right[..m]) {
        let (x, y) = (*p, *q);
        *p = c * x - s * y;
        *q = s * x + c * y;
    }
}

/// Whether the off-diagonal `e` between diagonal entries `a` and `b` is
/// negligible beside them.
fn negligible(e: f64, a: f64, b: f64) -> bool {
    e.abs() <= f64::EPSILON * (a.abs() + b.abs())
}

/// The unreduced block (start, end) that ends lowest at or above `end`,
/// the negligible off-diagonals that bound it set to zero; (0, 0) when
/// nothing is left.
fn unreduced_block(diag: &[f64], off: &mut [f64], end: usize) -> (usize, usize) {
    let mut end = end;
    while end > 0 && negligible(off[end - 1], diag[end - 1], diag[end]) {
        off[end - 1] = 0.0;
        end -= 1;
    }
    if end == 0 {
        return (0, 0);
    }
    let mut start = end - 1;
    while start > 0 {
        if negligible(off[start - 1], diag[start - 1], diag[start]) {
            off[start - 1] = 0.0;
            break;
        }
        start -= 1;
    }
    (start, end)
}

/// Diagonalises the symmetric tridiagonal matrix (`diag`, `off`) in place
/// by implicit QR steps with Wilkinson's shift, a 2 × 2 block by its
/// Jacobi rotation (Golub & Van Loan, Algorithm 8.4.1); every rotation
/// also turns `tracked`'s columns. `None` after 30 steps per row without
/// convergence.
fn tridiagonal_qr(diag: &mut [f64], off: &mut [f64], tracked: &mut DMatrix<f64>) -> Option<()> {
    let n = diag.len();
    if n < 2 {
        return Some(());
    }
    let mut steps = 0;
    let (mut start, mut end) = unreduced_block(diag, off, n - 1);
    while end != start {
        steps += 1;
        if steps > 30 * n {
            return None;
        }
        if end - start > 1 {
            let m = end - 1;
            let shift = nalgebra::linalg::wilkinson_shift(diag[m], diag[end], off[m]);
            let (mut x, mut y) = (diag[start] - shift, off[start]);
            for i in start..end {
                if y == 0.0 {
                    break;
                }
                let j = i + 1;
                // The rotation that takes (x, y) to (r, 0).
                let sign = if x < 0.0 { -1.0 } else { 1.0 };
                let r = (x * x + y * y).sqrt();
                let inverse = 1.0 / r;
                let (c, s) = (x.abs() * inverse, -y * sign * inverse);
                if i > start {
                    off[i - 1] = sign * r;
                }
                let (dii, djj, dij) = (diag[i], diag[j], off[i]);
                let (cc, ss, cs) = (c * c, s * s, c * s);
                let b = 2.0 * cs * dij;
                diag[i] = cc * dii + ss * djj - b;
                diag[j] = ss * dii + cc * djj + b;
                off[i] = cs * (dii - djj) + dij * (cc - ss);
                if i + 1 < end {
                    x = off[i];
                    y = -s * off[i + 1];
                    off[i + 1] *= c;
                }
                rotate_columns(tracked, i, c, s);
            }
            if negligible(off[m], diag[m], diag[end]) {
                end -= 1;
            }
        } else {
            let (a, b, d) = (diag[start], off[start], diag[end]);
            if b != 0.0 {
                let tau = (d - a) / (2.0 * b);
                let sign = if tau < 0.0 { -1.0 } else { 1.0 };
                let t = sign / (tau.abs() + (1.0 + tau * tau).sqrt());
                let c = 1.0 / (1.0 + t * t).sqrt();
                diag[start] = a - t * b;
                diag[end] = d + t * b;
                off[start] = 0.0;
                rotate_columns(tracked, start, c, t * c);
            }
            end -= 1;
        }
        (start, end) = unreduced_block(diag, off, end);
    }
    Some(())
}

/// The order n of a complex system held apart as [`solve_split_complex`]
/// takes it, `None` where the sizes do not agree.
fn split_size(re: &[f64], im: &[f64], b_re: &[f64], b_im: &[f64]) -> Option<usize> {
    let n = b_re.len();
    (re.len() == n * n && im.len() == n * n && b_im.len() == n).then_some(n)
}

/// The forward substitution's step k: b_i −= l_ik b_k below the diagonal,
/// the multipliers l_ik in column k of `re` and `im`.
fn forward_step(re: &[f64], im: &[f64], b_re: &mut [f64], b_im: &mut [f64], k: usize) {
    let n = b_re.len();
    let (bk_re, bk_im) = (b_re[k], b_im[k]);
    for i in k + 1..n {
        let (l_re, l_im) = (re[k * n + i], im[k * n + i]);
        b_re[i] -= l_re * bk_re - l_im * bk_im;
        b_im[i] -= l_re * bk_im + l_im * bk_re;
    }
}

/// Column k of the n × n `re`, `im` (by columns) below the diagonal divided by its
/// diagonal entry a_kk, whose squared magnitude is `size`: the multipliers
/// a_ik / a_kk.
#[inline]
fn divide_below_diagonal(re: &mut [f64], im: &mut [f64], n: usize, k: usize, size: f64) {
    let (inv_re, inv_im) = (re[k * n + k] / size, -im[k * n + k] / size);
    let below = k * n + k + 1..(k + 1) * n;
    for (l_re, l_im) in re[below.clone()].iter_mut().zip(&mut im[below]) {
        let (x, y) = (*l_re, *l_im);
        *l_re = x * inv_re - y * inv_im;
        *l_im = x * inv_im + y * inv_re;
    }
}

/// Column j of the n × n `re`, `im` (j > k), from row `from` down, less
/// column k's multipliers there times `u`: an elimination's update of one
/// column. Nothing where u is zero.
#[inline]
fn subtract_multiples(
    re: &mut [f64],
    im: &mut [f64],
    n: usize,
    k: usize,
    j: usize,
    from: usize,
    (u_re, u_im): (f64, f64),
) {
    if u_re == 0.0 && u_im == 0.0 {
        return;
    }
    let (left_re, right_re) = re.split_at_mut(j * n);
    let (left_im, right_im) = im.split_at_mut(j * n);
    let multipliers = left_re[k * n + from..(k + 1) * n]
        .iter()
        .zip(&left_im[k * n + from..(k + 1) * n]);
    let column = right_re[from..n].iter_mut().zip(&mut right_im[from..n]);
    for ((c_re, c_im), (l_re, l_im)) in column.zip(multipliers) {
        *c_re -= l_re * u_re - l_im * u_im;
        *c_im -= l_re * u_im + l_im * u_re;
    }
}

/// (v_re + i v_im) / a_kk for the diagonal entry k of the n × n `re`, `im`.
fn over_pivot(re: &[f64], im: &[f64], v_re: f64, v_im: f64, k: usize, n: usize) -> (f64, f64) {
    let (d_re, d_im) = (re[k * n + k], im[k * n + k]);
    let size = d_re * d_re + d_im * d_im;
    (
        (v_re * d_re + v_im * d_im) / size,
        (v_im * d_re - v_re * d_im) / size,
    )
}

/// Solves the complex symmetric system A x = b (A = Aᵀ, not Hermitian) in
/// place by A = L D Lᵀ without pivoting, the parts apart as in
/// [`solve_split_complex`]: `re` and `im` hold A by columns (n × n; the
/// lower triangle is read and overwritten by L and D), `b_re` and `b_im`
/// hold b and become x. Half the operations of the LU, as only the lower
/// triangle is updated; without pivoting its accuracy is not assured, so
/// its caller checks the residual. `false` where a pivot is zero or not
/// finite, or the sizes do not agree.
pub fn solve_symmetric_split_complex(
    re: &mut [f64],
    im: &mut [f64],
    b_re: &mut [f64],
    b_im: &mut [f64],
) -> bool {
    let Some(n) = split_size(re, im, b_re, b_im) else {
        return false;
    };
    let mut unscaled_re = vec![0.0; n];
    let mut unscaled_im = vec![0.0; n];
    for k in 0..n {
        let (d_re, d_im) = (re[k * n + k], im[k * n + k]);
        let size = d_re * d_re + d_im * d_im;
        if size == 0.0 || !size.is_finite() {
            return false;
        }
        // Column k below the diagonal, a_ik, kept; then l_ik = a_ik / d_k.
        let below = k * n + k + 1..(k + 1) * n;
        unscaled_re[k + 1..].copy_from_slice(&re[below.clone()]);
        unscaled_im[k + 1..].copy_from_slice(&im[below]);
        divide_below_diagonal(re, im, n, k, size);
        forward_step(re, im, b_re, b_im, k);
        // a_ij −= l_ik a_jk for i ≥ j > k.
        for j in k + 1..n {
            subtract_multiples(re, im, n, k, j, j, (unscaled_re[j], unscaled_im[j]));
        }
    }
    // D⁻¹, then L⁻ᵀ.
    for k in (0..n).rev() {
        let (mut x_re, mut x_im) = over_pivot(re, im, b_re[k], b_im[k], k, n);
        let later = (re[k * n + k + 1..(k + 1) * n].iter())
            .zip(&im[k * n + k + 1..(k + 1) * n])
            .zip(b_re[k + 1..].iter().zip(&b_im[k + 1..]));
        for ((l_re, l_im), (v_re, v_im)) in later {
            x_re -= l_re * v_re - l_im * v_im;
            x_im -= l_re * v_im + l_im * v_re;
        }
        b_re[k] = x_re;
        b_im[k] = x_im;
    }
    true
}

/// Solves the complex system A x = b in place, each held as its real and
/// imaginary parts: `re` and `im` hold A by columns (n × n, overwritten by
/// its factors), `b_re` and `b_im` hold b and become x. Gaussian
/// elimination with partial pivoting on the largest |a_ij|²; the parts are
/// apart so that the elimination's inner loops run over contiguous reals,
/// which vectorise (a quarter of the instructions of a complex LU that
/// multiplies `Complex64`s one by one, and without a general matrix type's
/// allocations). `false` where a pivot is zero or not finite (a singular
/// system) or the sizes do not agree.
pub fn solve_split_complex(
    re: &mut [f64],
    im: &mut [f64],
    b_re: &mut [f64],
    b_im: &mut [f64],
) -> bool {
    let Some(n) = split_size(re, im, b_re, b_im) else {
        return false;
    };
    for k in 0..n {
        let magnitude = |i: usize| re[k * n + i].powi(2) + im[k * n + i].powi(2);
        let mut pivot = k;
        for i in k + 1..n {
            if magnitude(i) > magnitude(pivot) {
                pivot = i;
            }
        }
        let size = magnitude(pivot);
        if size == 0.0 || !size.is_finite() {
            return false;
        }
        if pivot != k {
            for j in 0..n {
                re.swap(j * n + k, j * n + pivot);
                im.swap(j * n + k, j * n + pivot);
            }
            b_re.swap(k, pivot);
            b_im.swap(k, pivot);
        }
        // The multipliers a_ik / a_kk, in column k below the diagonal.
        divide_below_diagonal(re, im, n, k, size);
        forward_step(re, im, b_re, b_im, k);
        for j in k + 1..n {
            subtract_multiples(re, im, n, k, j, k + 1, (re[j * n + k], im[j * n + k]));
        }
    }
    for k in (0..n).rev() {
        let (x_re, x_im) = over_pivot(re, im, b_re[k], b_im[k], k, n);
        b_re[k] = x_re;
        b_im[k] = x_im;
        let column = re[k * n..k * n + k].iter().zip(&im[k * n..k * n + k]);
        for ((u_re, u_im), (bi_re, bi_im)) in column.zip(b_re.iter_mut().zip(b_im.iter_mut())) {
            *bi_re -= u_re * x_re - u_im * x_im;
            *bi_im -= u_re * x_im + u_im * x_re;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_complex::Complex64;

    #[test]
    fn null_space_of_a_rank_two_matrix() {
        let a = DMatrix::from_row_slice(
            3,
            4,
            &[1.0, 2.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 2.0],
        );
        let (n, rank, free) = null_space(&a, 1e-12);
        assert_eq!(free.len(), 2);
        assert_eq!(rank, 2);
        assert_eq!(n.ncols(), 2);
        assert!((&a * &n).amax() < 1e-12);
        assert_eq!(n.rank(1e-12), 2);
    }

    #[test]
    fn low_rank_factor_of_three_dampers() {
        let b = DMatrix::from_fn(9, 3, |r, c| {
            ((r * 7 + c * 3) % 5) as f64 - 2.0 + 0.1 * c as f64
        });
        let a = &b * b.transpose();
        let l = low_rank_factor(&a, 1e-12);
        assert_eq!(l.ncols(), 3);
        assert!((&l * l.transpose() - &a).amax() < 1e-12 * a.amax());
        assert_eq!(low_rank_factor(&DMatrix::zeros(4, 4), 1e-12).ncols(), 0);
    }
    #[test]
    fn reflections_give_the_orthonormal_complement_and_its_congruence() {
        let a = DMatrix::from_fn(7, 3, |r, c| {
            ((r * 5 + c * 3) % 7) as f64 - 3.0 + 0.2 * c as f64
        });
        let b = DMatrix::from_fn(7, 7, |r, c| {
            ((r * 3 + c * 2) % 5) as f64 + (r == c) as u8 as f64
        });
        let s = &b + b.transpose();
        let reflections = Reflections::new(a.clone());
        let z = reflections.complement_mul(&DMatrix::identity(4, 4));
        assert_eq!(z.shape(), (7, 4));
        assert!((z.tr_mul(&z) - DMatrix::identity(4, 4)).amax() < 1e-14);
        assert!(z.tr_mul(&a).amax() < 1e-13 * a.amax());
        let direct = z.tr_mul(&(&s * &z));
        assert!((reflections.congruence(&s) - direct).amax() < 1e-13 * s.amax());
        let v = DVector::from_fn(7, |r, _| (r as f64).cos());
        let projected = reflections.complement_transpose_mul(&v);
        assert!((projected - z.tr_mul(&v)).amax() < 1e-14);
    }
    /// A symmetric test matrix, n × n, with a spread of entries.
    fn symmetric(n: usize, spread: f64) -> DMatrix<f64> {
        let b = DMatrix::from_fn(n, n, |r, c| {
            ((r * 7 + c * 3) % 11) as f64 - 5.0 + 0.3 * (r as f64 - c as f64)
        });
        let grade = DMatrix::from_fn(n, n, |r, c| spread.powf((r + c) as f64 / (2 * n) as f64));
        (&b + b.transpose()).component_mul(&grade)
    }

    #[test]
    fn symmetric_eigen_agrees_with_nalgebra_and_gives_orthonormal_vectors() {
        for (n, spread) in [(1, 1.0), (2, 1.0), (3, 1.0), (9, 1.0), (24, 1e6)] {
            let a = symmetric(n, spread);
            let (values, y) = symmetric_eigen(a.clone(), DMatrix::zeros(0, n), true).unwrap();
            let mut ours = values.clone();
            ours.sort_by(f64::total_cmp);
            let mut theirs: Vec<f64> = a
                .clone()
                .symmetric_eigen()
                .eigenvalues
                .iter()
                .copied()
                .collect();
            theirs.sort_by(f64::total_cmp);
            let norm = a.amax();
            for (o, t) in ours.iter().zip(&theirs) {
                assert!(
                    (o - t).abs() < 1e-12 * norm * n as f64,
                    "{n}: {o} against {t}"
                );
            }
            assert!((y.tr_mul(&y) - DMatrix::identity(n, n)).amax() < 1e-13 * n as f64);
            let lambda = DMatrix::from_diagonal(&DVector::from_vec(values));
            assert!((&a * &y - &y * lambda).amax() < 1e-13 * norm * n as f64);
        }
    }

    #[test]
    fn tracked_projections_do_not_depend_on_what_else_is_tracked() {
        let n = 12;
        let a = symmetric(n, 1e3);
        let w = DMatrix::from_fn(2, n, |r, c| (r + 1) as f64 * (c as f64).sin());
        let (values, projections) = symmetric_eigen(a.clone(), w.clone(), false).unwrap();
        let (all_values, all) = symmetric_eigen(a, w.clone(), true).unwrap();
        assert_eq!(values, all_values);
        assert_eq!(projections, all.rows(0, 2).into_owned());
        let direct = &w * all.rows(2, n);
        assert!((direct - projections).amax() < 1e-13 * w.amax() * n as f64);
    }

    #[test]
    fn symmetric_eigen_of_repeated_and_separate_eigenvalues() {
        // Q diag(1, 2, 2, 3, 0) Qᵀ for a reflection Q.
        let v = DVector::from_vec(vec![1.0, -2.0, 0.5, 3.0, 1.0]);
        let q: DMatrix<f64> =
            DMatrix::identity(5, 5) - &v * v.transpose() * (2.0 / v.norm_squared());
        let lambda = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2.0, 2.0, 3.0, 0.0]));
        let a = &q * lambda * q.transpose();
        let (values, y) = symmetric_eigen(a.clone(), DMatrix::zeros(0, 5), true).unwrap();
        let mut sorted = values.clone();
        sorted.sort_by(f64::total_cmp);
        for (got, want) in sorted.iter().zip([0.0, 1.0, 2.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-14 * 8.0, "{got} against {want}");
        }
        assert!((y.tr_mul(&y) - DMatrix::identity(5, 5)).amax() < 1e-14 * 8.0);
        let diagonal = DMatrix::from_diagonal(&DVector::from_vec(vec![4.0, -1.0, 2.0]));
        let (values, y) = symmetric_eigen(diagonal, DMatrix::zeros(0, 3), true).unwrap();
        assert_eq!(values, vec![4.0, -1.0, 2.0]);
        assert_eq!(y, DMatrix::identity(3, 3));
        assert!(
            symmetric_eigen(
                DMatrix::from_element(2, 2, f64::NAN),
                DMatrix::zeros(0, 2),
                true
            )
            .is_none()
        );
        assert!(symmetric_eigen(DMatrix::identity(3, 3), DMatrix::zeros(1, 2), false).is_none());
        let mut one_nan = DMatrix::identity(2, 2);
        one_nan[(1, 0)] = f64::NAN;
        one_nan[(0, 1)] = f64::NAN;
        assert!(symmetric_eigen(one_nan, DMatrix::zeros(0, 2), false).is_none());
        // A coupling of 10⁻¹⁶⁰ beside 1: its square would underflow.
        let mut tiny = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 2e-160, 1e-160]));
        tiny[(2, 0)] = 1e-160;
        tiny[(0, 2)] = 1e-160;
        tiny[(2, 1)] = 1e-160;
        tiny[(1, 2)] = 1e-160;
        let (values, y) = symmetric_eigen(tiny.clone(), DMatrix::zeros(0, 3), true).unwrap();
        assert!(values.iter().all(|v| v.is_finite()));
        assert!((y.tr_mul(&y) - DMatrix::identity(3, 3)).amax() < 1e-14 * 8.0);
    }

    #[test]
    fn the_largest_magnitude_is_amax() {
        let cases: [&[f64]; 7] = [
            &[],
            &[0.0, -0.0],
            &[1.0, -3.5, 2.0, 3.5],
            &[f64::NAN, 2.0, -7.0],
            &[1.0, f64::NAN, -7.0, f64::INFINITY],
            &[7.0, f64::NAN, 1.0],
            &[1.0, f64::NAN],
        ];
        for values in cases {
            let expected = DVector::from_column_slice(values).amax();
            let got = largest_magnitude(values);
            assert!(
                got == expected || got.is_nan() && expected.is_nan(),
                "{values:?}"
            );
        }
    }

    #[test]
    fn a_complex_symmetric_system_solved_by_its_ldlt_as_by_lu() {
        for n in [1, 4, 19] {
            let a = DMatrix::from_fn(n, n, |r, c| {
                let (i, j) = (r.min(c), r.max(c));
                match j - i {
                    0 => Complex64::new(6.0 + i as f64 * 0.3, 0.4),
                    1 => Complex64::new(-1.5, 0.1 * i as f64),
                    _ if (i + j) % 4 == 0 => Complex64::new(0.25, -0.05),
                    _ => Complex64::new(0.0, 0.0),
                }
            });
            let b = DVector::from_fn(n, |r, _| Complex64::new(r as f64 - 2.0, 0.5));
            let expected = a.clone().lu().solve(&b).unwrap();
            let (mut re, mut im): (Vec<f64>, Vec<f64>) = a.iter().map(|z| (z.re, z.im)).unzip();
            // The upper triangle is not read.
            for c in 1..n {
                re[c * n] = f64::NAN;
            }
            let (mut x_re, mut x_im): (Vec<f64>, Vec<f64>) = b.iter().map(|z| (z.re, z.im)).unzip();
            assert!(solve_symmetric_split_complex(
                &mut re, &mut im, &mut x_re, &mut x_im
            ));
            for ((r, i), want) in x_re.iter().zip(&x_im).zip(expected.iter()) {
                let got = Complex64::new(*r, *i);
                assert!((got - want).norm() < 1e-13 * want.norm().max(1.0), "{n}");
            }
        }
        // A zero pivot, which pivoting would have avoided.
        let (mut re, mut im) = (vec![0.0, 1.0, 1.0, 0.0], vec![0.0; 4]);
        assert!(!solve_symmetric_split_complex(
            &mut re,
            &mut im,
            &mut [1.0, 1.0],
            &mut [0.0, 0.0]
        ));
        assert!(!solve_symmetric_split_complex(
            &mut [1.0; 3],
            &mut [0.0; 3],
            &mut [1.0],
            &mut [0.0]
        ));
    }

    #[test]
    fn a_complex_system_solved_in_place_as_by_lu() {
        for n in [1, 5, 23] {
            let a = DMatrix::from_fn(n, n, |r, c| {
                Complex64::new(
                    ((r * 3 + c * 7) % 5) as f64 - 2.0,
                    if r == c { -0.5 } else { 0.1 * c as f64 },
                )
            });
            let b = DVector::from_fn(n, |r, _| Complex64::new(r as f64 + 1.0, 0.5));
            let expected = a.clone().lu().solve(&b).unwrap();
            let (mut re, mut im): (Vec<f64>, Vec<f64>) = a.iter().map(|z| (z.re, z.im)).unzip();
            let (mut x_re, mut x_im): (Vec<f64>, Vec<f64>) = b.iter().map(|z| (z.re, z.im)).unzip();
            assert!(solve_split_complex(&mut re, &mut im, &mut x_re, &mut x_im));
            for ((r, i), want) in x_re.iter().zip(&x_im).zip(expected.iter()) {
                let got = Complex64::new(*r, *i);
                assert!((got - want).norm() < 1e-13 * want.norm().max(1.0), "{n}");
            }
        }
        let (mut re, mut im) = (vec![1.0; 4], vec![0.0; 4]);
        assert!(!solve_split_complex(
            &mut re,
            &mut im,
            &mut [1.0, 1.0],
            &mut [0.0, 0.0]
        ));
    }
}
