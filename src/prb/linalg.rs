//! Small dense linear algebra the solver needs beyond nalgebra.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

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

    /// Zᵀ s Z for the symmetric `s` (n × n) and Z of
    /// [`Reflections::complement_mul`]:
    /// the trailing block of Qᵀ s Q, each reflection applied to both sides
    /// at once as the rank-two update H s H = s − v wᵀ − w vᵀ with
    /// p = τ s v and w = p − (τ/2)(vᵀp) v. Panics when `s` is not n × n.
    pub fn congruence(&self, s: &DMatrix<f64>) -> DMatrix<f64> {
        let (n, r) = self.shape();
        let mut b = s.clone();
        for (v, tau) in &self.reflections {
            let p = &b * v * *tau;
            let w = &p - v * (0.5 * tau * v.dot(&p));
            b.ger(-1.0, v, &w, 1.0);
            b.ger(-1.0, &w, v, 1.0);
        }
        b.view((r, r), (n - r, n - r)).into_owned()
    }

    /// (n, r): the size of the vectors and the number of reflections.
    fn shape(&self) -> (usize, usize) {
        let n = self.reflections.first().map_or(0, |(v, _)| v.len());
        (n, self.reflections.len())
    }
}

/// Solves the small complex system A x = b in place: `a` holds A by rows
/// (n × n, overwritten by its factors), `b` holds b and becomes x.
/// Gaussian elimination with partial pivoting on the largest |a_ij|²,
/// without the allocations of a general matrix type (the frequency
/// response solves one r × r capacitance per frequency). `false` where a
/// pivot is zero or not finite (a singular system).
pub fn solve_complex_in_place(a: &mut [Complex64], b: &mut [Complex64]) -> bool {
    let n = b.len();
    if a.len() != n * n {
        return false;
    }
    for col in 0..n {
        let mut pivot = col;
        for i in col + 1..n {
            if a[i * n + col].norm_sqr() > a[pivot * n + col].norm_sqr() {
                pivot = i;
            }
        }
        let p = a[pivot * n + col];
        if p.norm_sqr() == 0.0 || !p.is_finite() {
            return false;
        }
        if pivot != col {
            for j in 0..n {
                a.swap(pivot * n + j, col * n + j);
            }
            b.swap(pivot, col);
        }
        let inverse = p.inv();
        let (upper_rows, lower_rows) = a.split_at_mut((col + 1) * n);
        let pivot_row = &upper_rows[col * n + col + 1..];
        let (b_upper, b_lower) = b.split_at_mut(col + 1);
        let b_pivot = b_upper[col];
        for (row, bi) in lower_rows.chunks_exact_mut(n).zip(b_lower.iter_mut()) {
            let f = row[col] * inverse;
            for (x, u) in row[col + 1..].iter_mut().zip(pivot_row) {
                *x -= f * u;
            }
            *bi -= f * b_pivot;
        }
    }
    for col in (0..n).rev() {
        let row = &a[col * n..(col + 1) * n];
        let sum = row[col + 1..]
            .iter()
            .zip(&b[col + 1..])
            .fold(b[col], |sum, (u, x)| sum - u * x);
        b[col] = sum / row[col];
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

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
    }
    #[test]
    fn a_complex_system_solved_in_place_as_by_lu() {
        let n = 5;
        let a = DMatrix::from_fn(n, n, |r, c| {
            Complex64::new(
                ((r * 3 + c * 7) % 5) as f64 - 2.0,
                if r == c { -0.5 } else { 0.1 * c as f64 },
            )
        });
        let b = DVector::from_fn(n, |r, _| Complex64::new(r as f64 + 1.0, 0.5));
        let expected = a.clone().lu().solve(&b).unwrap();
        let mut rows: Vec<Complex64> = (0..n * n).map(|k| a[(k / n, k % n)]).collect();
        let mut x: Vec<Complex64> = b.iter().copied().collect();
        assert!(solve_complex_in_place(&mut rows, &mut x));
        for (got, want) in x.iter().zip(expected.iter()) {
            assert!((got - want).norm() < 1e-13 * want.norm().max(1.0));
        }
        let mut singular = vec![Complex64::new(1.0, 0.0); 4];
        assert!(!solve_complex_in_place(
            &mut singular,
            &mut [Complex64::new(1.0, 0.0); 2]
        ));
    }
}
