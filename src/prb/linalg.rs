//! Small dense linear algebra the solver needs beyond nalgebra.

use nalgebra::DMatrix;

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
}
