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
    /// Rows i > k with L[i, k] in the pattern.
    below: Vec<Vec<usize>>,
    /// Columns j < i with L[i, j] in the pattern, by row.
    lower_rows: Vec<Vec<usize>>,
    /// Columns j > i with U[i, j] in the pattern, by row.
    upper_rows: Vec<Vec<usize>>,
    /// Every filled position: (index into the row-major factor buffer,
    /// index into the column-major input matrix).
    entries: Vec<(usize, usize)>,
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
        let mut below = vec![Vec::new(); n];
        let mut upper_rows = vec![Vec::new(); n];
        let mut lower_rows = vec![Vec::new(); n];
        for k in 0..n {
            below[k] = (k + 1..n).filter(|&i| filled[i * n + k]).collect();
            upper_rows[k] = (k + 1..n).filter(|&j| filled[k * n + j]).collect();
            for &i in &below[k] {
                lower_rows[i].push(k);
                for &j in &upper_rows[k] {
                    filled[i * n + j] = true;
                }
            }
        }
        let entries = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .filter(|&(i, j)| filled[i * n + j])
            .map(|(i, j)| (i * n + j, order[j] * n + order[i]))
            .collect();
        Some(Symbolic {
            n,
            order: order.to_vec(),
            below,
            lower_rows,
            upper_rows,
            entries,
        })
    }
}

/// Numeric factors P A Pᵀ = L U on a [`Symbolic`] pattern, in a dense
/// row-major buffer: only the rows the pattern says are nonzero below each
/// pivot are updated, each as one contiguous (vectorisable) row operation.
/// Entries outside the filled pattern are zero and stay zero, since the
/// pattern is closed under elimination.
#[derive(Debug, Clone, Default)]
pub struct SparseLu {
    w: Vec<f64>,
    /// L below the diagonal, row by row in `Symbolic::lower_rows` order.
    lower: Vec<f64>,
    /// U above the diagonal, row by row in `Symbolic::upper_rows` order.
    upper: Vec<f64>,
    /// 1 / U's diagonal.
    inverse_diagonal: Vec<f64>,
    /// Work space of a solve.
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
        self.w.resize(n * n, 0.0);
        let w = &mut self.w;
        let src = a.as_slice();
        for &(to, from) in &sym.entries {
            w[to] = src[from];
        }
        for k in 0..n {
            let (head, tail) = w.split_at_mut((k + 1) * n);
            let pivot_row = &head[k * n + k + 1..(k + 1) * n];
            let pivot = head[k * n + k];
            let largest = sym.below[k]
                .iter()
                .map(|&i| tail[(i - k - 1) * n + k].abs())
                .fold(0.0, f64::max);
            if pivot == 0.0 || !pivot.is_finite() || pivot.abs() < PIVOT_THRESHOLD * largest {
                return false;
            }
            for &i in &sym.below[k] {
                let row = &mut tail[(i - k - 1) * n..(i - k) * n];
                let l = row[k] / pivot;
                row[k] = l;
                for (a, &b) in row[k + 1..].iter_mut().zip(pivot_row) {
                    *a -= l * b;
                }
            }
        }
        self.lower.clear();
        self.upper.clear();
        self.inverse_diagonal.clear();
        for i in 0..n {
            let row = &w[i * n..(i + 1) * n];
            self.lower.extend(sym.lower_rows[i].iter().map(|&j| row[j]));
            self.upper.extend(sym.upper_rows[i].iter().map(|&j| row[j]));
            self.inverse_diagonal.push(1.0 / row[i]);
        }
        true
    }

    /// Solves A x = b into `out`.
    pub fn solve(&mut self, sym: &Symbolic, b: &DVector<f64>, out: &mut DVector<f64>) {
        let n = sym.n;
        let x = &mut self.x;
        x.clear();
        x.extend(sym.order.iter().map(|&i| b[i]));
        let mut at = 0;
        for i in 0..n {
            let cols = &sym.lower_rows[i];
            let vals = &self.lower[at..at + cols.len()];
            at += cols.len();
            let s: f64 = cols.iter().zip(vals).map(|(&j, &l)| l * x[j]).sum();
            x[i] -= s;
        }
        let mut end = self.upper.len();
        for i in (0..n).rev() {
            let cols = &sym.upper_rows[i];
            let vals = &self.upper[end - cols.len()..end];
            end -= cols.len();
            let s: f64 = cols.iter().zip(vals).map(|(&j, &u)| u * x[j]).sum();
            x[i] = (x[i] - s) * self.inverse_diagonal[i];
        }
        for (i, &c) in sym.order.iter().enumerate() {
            out[c] = x[i];
        }
    }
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
