//! LU factorisation on a fixed sparsity pattern, for the small, sparse Newton
//! matrices of the transient ([M + …, Φ_qᵀ; Φ_q, 0]: a few hundred nonzeros
//! among a few thousand entries, the same pattern at every step).
//!
//! The pattern is analysed once ([`Symbolic`]): a fill-reducing elimination
//! order ([`block_order`]) and the filled pattern of L and U for that order
//! without pivoting. Each numeric factorisation ([`SparseLu::factor`]) then
//! updates only the entries of that pattern. The order eliminates a
//! constraint block only after one of its bodies, so its diagonal pivot is
//! filled; a pivot that is nevertheless tiny (below 10⁻¹⁰ of its column)
//! is refused, and the caller falls back to a dense factorisation with
//! partial pivoting.

use std::collections::BTreeSet;

use nalgebra::{DMatrix, DVector};

/// A diagonal pivot must be at least this fraction of its column's largest
/// entry. Static pivoting: the coordinate block (M + …, symmetric positive
/// definite) is eliminated before the multipliers it fills, which keeps the
/// factors bounded although its pivots (masses, ~10⁻⁴ kg) are far smaller
/// than the constraint entries below them (~1); a Newton iteration built on
/// these factors corrects any loss of accuracy through its residual.
const PIVOT_THRESHOLD: f64 = 1e-10;

/// A fill-reducing elimination order for the Newton matrix of a mechanism
/// with `bodies` bodies (3 coordinates each, first) and one 2-row constraint
/// block per entry of `joints` (its two bodies, `None` for the ground), plus
/// the body-to-body `couplings` of force elements.
///
/// Greedy minimum degree on the graph of bodies and joints. A joint's block
/// has a zero diagonal; it becomes eligible only once all of its bodies have
/// been eliminated, so that its pivots come from −Φ A⁻¹ Φᵀ over all the
/// coordinates it constrains, which is negative definite for independent
/// constraints (with only one of two bodies eliminated the block can be
/// singular: a hinged wing's point moves in one direction only). Returns the
/// scalar order: entry i is the row and column placed i-th.
pub fn block_order(
    bodies: usize,
    joints: &[(usize, Option<usize>)],
    couplings: &[(usize, usize)],
) -> Vec<usize> {
    let nodes = bodies + joints.len();
    let mut adj: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); nodes];
    let mut link = |a: usize, b: usize| {
        if a != b && a < nodes && b < nodes {
            adj[a].insert(b);
            adj[b].insert(a);
        }
    };
    for (j, &(a, b)) in joints.iter().enumerate() {
        link(bodies + j, a);
        if let Some(b) = b {
            link(bodies + j, b);
            link(a, b);
        }
    }
    for &(a, b) in couplings {
        link(a, b);
    }
    // Bodies not yet eliminated, per joint.
    let mut pending: Vec<usize> = (0..nodes)
        .map(|i| {
            if i < bodies {
                0
            } else {
                1 + usize::from(joints[i - bodies].1.is_some())
            }
        })
        .collect();
    let mut done = vec![false; nodes];
    let mut order = Vec::with_capacity(3 * bodies + 2 * joints.len());
    for _ in 0..nodes {
        let next = (0..nodes)
            .filter(|&i| !done[i] && pending[i] == 0)
            .min_by_key(|&i| adj[i].len())
            .or_else(|| (0..nodes).find(|&i| !done[i]));
        let Some(v) = next else { break };
        done[v] = true;
        let neighbours: Vec<usize> = adj[v].iter().copied().collect();
        if v < bodies {
            for (j, &(a, b)) in joints.iter().enumerate() {
                if a == v || b == Some(v) {
                    pending[bodies + j] = pending[bodies + j].saturating_sub(1);
                }
            }
        }
        for &a in &neighbours {
            adj[a].remove(&v);
            for &b in &neighbours {
                if a != b {
                    adj[a].insert(b);
                }
            }
        }
        if v < bodies {
            order.extend(3 * v..3 * v + 3);
        } else {
            let row = 3 * bodies + 2 * (v - bodies);
            order.extend(row..row + 2);
        }
    }
    order
}

/// The elimination order and the filled pattern of L and U, in the
/// permuted indices.
#[derive(Debug, Clone)]
pub struct Symbolic {
    n: usize,
    order: Vec<usize>,
    /// L's columns j < i, row by row, ascending (`lower_start[i]..lower_start[i + 1]`).
    lower_cols: Vec<usize>,
    lower_start: Vec<usize>,
    /// U's columns j > i, row by row, ascending (`upper_start[i]..upper_start[i + 1]`).
    upper_cols: Vec<usize>,
    upper_start: Vec<usize>,
    /// The input's entries of each permuted row, (column, index into the
    /// column-major input matrix), row by row (`input_start`).
    input: Vec<(usize, usize)>,
    input_start: Vec<usize>,
}

impl Symbolic {
    /// Analyses the pattern of `pattern` (its nonzero entries, plus the
    /// diagonal) for elimination in `order`; `None` when `order` is not a
    /// permutation of its indices.
    pub fn new(pattern: &DMatrix<f64>, order: &[usize]) -> Option<Symbolic> {
        let n = pattern.nrows();
        let mut seen = vec![false; n];
        if pattern.ncols() != n || order.len() != n {
            return None;
        }
        for &i in order {
            if i >= n || seen[i] {
                return None;
            }
            seen[i] = true;
        }
        let mut filled = vec![false; n * n];
        for i in 0..n {
            for j in 0..n {
                filled[i * n + j] = i == j || pattern[(order[i], order[j])] != 0.0;
            }
        }
        let (mut input, mut input_start) = (Vec::new(), vec![0]);
        for i in 0..n {
            input.extend(
                (0..n)
                    .filter(|&j| filled[i * n + j])
                    .map(|j| (j, order[j] * n + order[i])),
            );
            input_start.push(input.len());
        }
        for k in 0..n {
            let below: Vec<usize> = (k + 1..n).filter(|&i| filled[i * n + k]).collect();
            let right: Vec<usize> = (k + 1..n).filter(|&j| filled[k * n + j]).collect();
            for &i in &below {
                for &j in &right {
                    filled[i * n + j] = true;
                }
            }
        }
        let (mut lower_cols, mut lower_start) = (Vec::new(), vec![0]);
        let (mut upper_cols, mut upper_start) = (Vec::new(), vec![0]);
        for i in 0..n {
            lower_cols.extend((0..i).filter(|&j| filled[i * n + j]));
            lower_start.push(lower_cols.len());
            upper_cols.extend((i + 1..n).filter(|&j| filled[i * n + j]));
            upper_start.push(upper_cols.len());
        }
        Some(Symbolic {
            n,
            order: order.to_vec(),
            lower_cols,
            lower_start,
            upper_cols,
            upper_start,
            input,
            input_start,
        })
    }

    /// L's columns in row `i` and the range of their values.
    fn lower(&self, i: usize) -> (&[usize], std::ops::Range<usize>) {
        let range = self.lower_start[i]..self.lower_start[i + 1];
        (&self.lower_cols[range.clone()], range)
    }

    /// U's columns in row `i` and the range of their values.
    fn upper(&self, i: usize) -> (&[usize], std::ops::Range<usize>) {
        let range = self.upper_start[i]..self.upper_start[i + 1];
        (&self.upper_cols[range.clone()], range)
    }
}

/// Numeric factors P A Pᵀ = L U on a [`Symbolic`] pattern, row by row
/// (up-looking): each row of A is scattered into a dense work row, the rows
/// of U above it are subtracted in ascending order (only their pattern),
/// and the row is gathered into L's and U's packed rows. Every entry sees
/// the same subtractions in the same order as in Gaussian elimination, with
/// the multipliers taken by the pivot's reciprocal.
#[derive(Debug, Clone, Default)]
pub struct SparseLu {
    /// L below the diagonal, row by row in the pattern's order.
    lower: Vec<f64>,
    /// U above the diagonal, row by row in the pattern's order.
    upper: Vec<f64>,
    /// U's diagonal.
    diagonal: Vec<f64>,
    /// 1 / U's diagonal.
    inverse_diagonal: Vec<f64>,
    /// Work space: a dense row of the factorisation, or of a solve.
    x: Vec<f64>,
}

impl SparseLu {
    /// Factors `a`, whose nonzeros must lie in the pattern `sym` was built
    /// from, reusing this buffer; `false` (and unusable factors) when a
    /// diagonal pivot is zero or below 10⁻¹⁰ of its column.
    pub fn factor(&mut self, sym: &Symbolic, a: &DMatrix<f64>) -> bool {
        let n = sym.n;
        if a.nrows() != n || a.ncols() != n {
            return false;
        }
        let src = a.as_slice();
        self.lower.resize(sym.lower_cols.len(), 0.0);
        self.upper.resize(sym.upper_cols.len(), 0.0);
        self.diagonal.resize(n, 0.0);
        self.inverse_diagonal.resize(n, 0.0);
        self.x.clear();
        self.x.resize(n, 0.0);
        let x = &mut self.x;
        for i in 0..n {
            for &(j, from) in &sym.input[sym.input_start[i]..sym.input_start[i + 1]] {
                x[j] = src[from];
            }
            let (lower_cols, lower_range) = sym.lower(i);
            for (&k, at) in lower_cols.iter().zip(lower_range) {
                // The pivot against this entry of its column, as
                // elimination would see it.
                if self.diagonal[k].abs() < PIVOT_THRESHOLD * x[k].abs() {
                    return false;
                }
                let l = x[k] * self.inverse_diagonal[k];
                self.lower[at] = l;
                x[k] = 0.0;
                let (upper_cols, upper_range) = sym.upper(k);
                for (&j, &u) in upper_cols.iter().zip(&self.upper[upper_range]) {
                    x[j] -= l * u;
                }
            }
            let pivot = x[i];
            if pivot == 0.0 || !pivot.is_finite() {
                return false;
            }
            self.diagonal[i] = pivot;
            self.inverse_diagonal[i] = 1.0 / pivot;
            x[i] = 0.0;
            let (upper_cols, upper_range) = sym.upper(i);
            for (&j, at) in upper_cols.iter().zip(upper_range) {
                self.upper[at] = x[j];
                x[j] = 0.0;
            }
        }
        true
    }

    /// Solves A x = b into `out`.
    pub fn solve(&mut self, sym: &Symbolic, b: &DVector<f64>, out: &mut DVector<f64>) {
        let n = sym.n;
        let x = &mut self.x;
        x.clear();
        x.extend(sym.order.iter().map(|&i| b[i]));
        for i in 0..n {
            let (cols, range) = sym.lower(i);
            x[i] -= gathered_dot(cols, &self.lower[range], x);
        }
        for i in (0..n).rev() {
            let (cols, range) = sym.upper(i);
            x[i] = (x[i] - gathered_dot(cols, &self.upper[range], x)) * self.inverse_diagonal[i];
        }
        for (i, &c) in sym.order.iter().enumerate() {
            out[c] = x[i];
        }
    }
}

/// Σ values[k] x[cols[k]], in four running sums so that the additions do
/// not wait on each other.
fn gathered_dot(cols: &[usize], values: &[f64], x: &[f64]) -> f64 {
    let mut sums = [0.0; 4];
    let (mut cols_4, mut values_4) = (cols.chunks_exact(4), values.chunks_exact(4));
    for (c, v) in (&mut cols_4).zip(&mut values_4) {
        for k in 0..4 {
            sums[k] += v[k] * x[c[k]];
        }
    }
    let rest: f64 = (cols_4.remainder().iter())
        .zip(values_4.remainder())
        .map(|(&j, &v)| v * x[j])
        .sum();
    (sums[0] + sums[1]) + (sums[2] + sums[3]) + rest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_saddle_point_system_in_a_valid_order() {
        // [[2, 0, 1], [0, 3, 1], [1, 1, 0]]: the zero diagonal comes last.
        let a = DMatrix::from_row_slice(3, 3, &[2.0, 0.0, 1.0, 0.0, 3.0, 1.0, 1.0, 1.0, 0.0]);
        let b = DVector::from_column_slice(&[1.0, 2.0, 3.0]);
        for order in [[0, 1, 2], [1, 0, 2]] {
            let sym = Symbolic::new(&a, &order).unwrap();
            let mut lu = SparseLu::default();
            assert!(lu.factor(&sym, &a));
            let mut x = DVector::zeros(3);
            lu.solve(&sym, &b, &mut x);
            assert!((&a * &x - &b).amax() < 1e-12, "{order:?}");
        }
        // Eliminating the zero diagonal first is refused.
        let sym = Symbolic::new(&a, &[2, 0, 1]).unwrap();
        assert!(!SparseLu::default().factor(&sym, &a));
        assert!(Symbolic::new(&a, &[0, 0, 1]).is_none());
    }

    /// A 12 × 12 unsymmetric matrix with rows of up to eleven entries (so
    /// that the solve's dot products run in their four sums and their
    /// remainder), factored in a shuffled order: the solve against the
    /// dense LU's.
    #[test]
    fn factors_and_solves_a_fuller_matrix() {
        let n = 12;
        let a = DMatrix::from_fn(n, n, |i, j| {
            if i == j {
                20.0 + i as f64
            } else if (i * 7 + j * 3) % 5 < 3 {
                ((i * n + j) as f64 * 0.37).sin()
            } else {
                0.0
            }
        });
        let b = DVector::from_fn(n, |i, _| (i as f64 * 1.3).cos());
        let order = [3, 0, 7, 11, 1, 5, 9, 2, 10, 4, 8, 6];
        let sym = Symbolic::new(&a, &order).unwrap();
        let mut lu = SparseLu::default();
        assert!(lu.factor(&sym, &a));
        let mut x = DVector::zeros(n);
        lu.solve(&sym, &b, &mut x);
        let expected = a.clone().lu().solve(&b).unwrap();
        assert!((&x - &expected).amax() < 1e-13, "{x} vs {expected}");
        assert!(sym.lower_cols.len() > 20, "rows long enough to test");
    }

    #[test]
    fn block_order_is_a_permutation_that_defers_constraint_blocks() {
        // A chain ground - 0 - 1 - 2 of three bodies and three joints.
        let order = block_order(3, &[(0, None), (1, Some(0)), (2, Some(1))], &[]);
        let mut sorted = order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, (0..15).collect::<Vec<_>>());
        assert!(order[0] < 9, "a body comes first");
    }
}
