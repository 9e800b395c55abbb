//! Sparse symmetric matrices of a frame and their L D Lᵀ factors.
//!
//! A frame couples only the nodes a beam joins, so its stiffness and mass
//! matrices are sparse: 3 × 3 blocks at the node pairs of each beam. The
//! nodes are numbered for elimination by reverse Cuthill–McKee (George & Liu
//! 1981, §4.3), which keeps the fill of the factor near the matrix's band:
//! along a ring and its branches the factor of Design 3 (570 unknowns) has
//! about eight entries a column. The factorisation is the up-looking sparse
//! L D Lᵀ of Davis (2005, "Algorithm 849: a concise sparse Cholesky
//! factorization package", ACM TOMS 31(4)) on that order, without pivoting:
//! it takes the indefinite iteration matrices of a transient in which a
//! flexure buckles as well as the positive definite ones, and counts the
//! negative pivots (Sylvester's law of inertia: the negative eigenvalues).
//! The pattern and the elimination tree are worked out once per frame, and
//! every matrix of the frame shares them.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use super::{Frame, Mat6};
use crate::error::{Error, Result};

/// The sparsity pattern of a frame's matrices in elimination order.
#[derive(Debug)]
pub struct Sparsity {
    /// Row and column of each degree of freedom (3 per node) in the
    /// elimination order.
    position: Vec<usize>,
    /// The degree of freedom at each row and column of the elimination
    /// order.
    dof_at: Vec<usize>,
    /// Where each column of the whole (both triangles) matrix starts in
    /// `rows`, by columns in elimination order, and where the last ends.
    offsets: Vec<usize>,
    /// Row of each stored entry, ascending within a column.
    rows: Vec<usize>,
    /// Each beam's 36 entries (row-major over its 6 degrees of freedom) as
    /// indices into the values.
    beam_slots: Vec<[usize; 36]>,
    /// Each degree of freedom's diagonal entry as an index into the values.
    diagonal_slots: Vec<usize>,
    /// Parent of each column in the elimination tree (`None` at a root).
    parent: Vec<Option<usize>>,
    /// Where each column of L starts, and where the last ends.
    factor_offsets: Vec<usize>,
}

impl Sparsity {
    /// The pattern of `frame`'s matrices. Refuses a frame without nodes
    /// and a beam that does not join two of its nodes.
    pub fn of(frame: &Frame) -> Result<Arc<Sparsity>> {
        let nodes = frame.nodes.len();
        if nodes == 0 {
            return Err(Error::Solver("FE frame has no nodes".to_owned()));
        }
        let mut neighbours = vec![Vec::new(); nodes];
        for (i, beam) in frame.beams.iter().enumerate() {
            if beam.a >= nodes || beam.b >= nodes || beam.a == beam.b {
                return Err(Error::Solver(format!(
                    "FE beam {i} joins nodes {} and {} of a frame of {nodes}",
                    beam.a, beam.b
                )));
            }
            neighbours[beam.a].push(beam.b);
            neighbours[beam.b].push(beam.a);
        }
        for list in &mut neighbours {
            list.sort_unstable();
            list.dedup();
        }
        let order = reverse_cuthill_mckee(&neighbours);
        let mut node_position = vec![0; nodes];
        for (p, &node) in order.iter().enumerate() {
            node_position[node] = p;
        }
        let position: Vec<usize> = (0..3 * nodes)
            .map(|d| 3 * node_position[d / 3] + d % 3)
            .collect();
        // Column by column in elimination order: the rows of the node and of
        // its neighbours, ascending.
        let mut offsets = Vec::with_capacity(3 * nodes + 1);
        let mut indices = Vec::new();
        offsets.push(0);
        for &node in &order {
            let mut rows: Vec<usize> = std::iter::once(node)
                .chain(neighbours[node].iter().copied())
                .map(|n| node_position[n])
                .collect();
            rows.sort_unstable();
            for _ in 0..3 {
                for &r in &rows {
                    indices.extend([3 * r, 3 * r + 1, 3 * r + 2]);
                }
                offsets.push(indices.len());
            }
        }
        let n = 3 * nodes;
        // Every entry asked for is in the pattern: a beam's nodes are each
        // other's neighbours, and a node is its own.
        let slot = |row: usize, column: usize| -> usize {
            let (start, end) = (offsets[column], offsets[column + 1]);
            start + indices[start..end].binary_search(&row).unwrap_or(0)
        };
        let beam_slots = frame
            .beams
            .iter()
            .map(|beam| {
                let dofs = Frame::element_dofs(beam);
                std::array::from_fn(|k| slot(position[dofs[k / 6]], position[dofs[k % 6]]))
            })
            .collect();
        let mut dof_at = vec![0; n];
        for (d, &p) in position.iter().enumerate() {
            dof_at[p] = d;
        }
        let diagonal_slots = (0..n).map(|d| slot(position[d], position[d])).collect();
        let (parent, factor_offsets) = elimination_tree(&offsets, &indices);
        Ok(Arc::new(Sparsity {
            position,
            dof_at,
            offsets,
            rows: indices,
            beam_slots,
            diagonal_slots,
            parent,
            factor_offsets,
        }))
    }

    /// Entries stored, both triangles.
    pub fn entries(&self) -> usize {
        self.rows.len()
    }

    /// Entries of the factor L below its unit diagonal.
    pub fn factor_entries(&self) -> usize {
        self.factor_offsets.last().copied().unwrap_or(0)
    }
}

/// The elimination tree of the matrix whose columns `offsets`/`rows` hold
/// and the column starts of its factor L (Davis 2005, `ldl_symbolic`): for
/// each column k, every row i < k in it is followed up the tree until a
/// column already marked for k, each column passed gaining an entry in row k.
fn elimination_tree(offsets: &[usize], rows: &[usize]) -> (Vec<Option<usize>>, Vec<usize>) {
    let n = offsets.len().saturating_sub(1);
    let mut parent = vec![None; n];
    let mut count = vec![0usize; n];
    let mut flag = vec![usize::MAX; n];
    for k in 0..n {
        flag[k] = k;
        for &row in &rows[offsets[k]..offsets[k + 1]] {
            let mut i = row;
            while i < k && flag[i] != k {
                if parent[i].is_none() {
                    parent[i] = Some(k);
                }
                count[i] += 1;
                flag[i] = k;
                match parent[i] {
                    Some(p) => i = p,
                    None => break,
                }
            }
        }
    }
    let mut starts = Vec::with_capacity(n + 1);
    starts.push(0);
    for c in count {
        let last = starts.last().copied().unwrap_or(0);
        starts.push(last + c);
    }
    (parent, starts)
}

/// Nodes in reverse Cuthill–McKee order: breadth first from a node of least
/// degree in each connected part, neighbours by rising degree, the whole
/// order reversed.
fn reverse_cuthill_mckee(neighbours: &[Vec<usize>]) -> Vec<usize> {
    let n = neighbours.len();
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut by_degree: Vec<usize> = (0..n).collect();
    by_degree.sort_by_key(|&i| neighbours[i].len());
    for &start in &by_degree {
        if seen[start] {
            continue;
        }
        seen[start] = true;
        let first = order.len();
        order.push(start);
        let mut next = first;
        while next < order.len() {
            let node = order[next];
            next += 1;
            let mut fresh: Vec<usize> = neighbours[node]
                .iter()
                .copied()
                .filter(|&m| !seen[m])
                .collect();
            fresh.sort_by_key(|&m| neighbours[m].len());
            for m in fresh {
                seen[m] = true;
                order.push(m);
            }
        }
    }
    order.reverse();
    order
}

/// A symmetric matrix on a frame's [`Sparsity`], indexed by the frame's
/// degrees of freedom (u, v, θ per node).
#[derive(Debug, Clone)]
pub struct SymmetricMatrix {
    sparsity: Arc<Sparsity>,
    values: Vec<f64>,
}

impl SymmetricMatrix {
    /// The zero matrix on `sparsity`.
    pub fn zeros(sparsity: &Arc<Sparsity>) -> SymmetricMatrix {
        SymmetricMatrix {
            sparsity: Arc::clone(sparsity),
            values: vec![0.0; sparsity.entries()],
        }
    }

    /// Number of rows (and columns).
    pub fn size(&self) -> usize {
        self.sparsity.position.len()
    }

    /// Adds beam `beam`'s 6 × 6 element matrix.
    pub(super) fn add_beam(&mut self, beam: usize, element: &Mat6) {
        if let Some(slots) = self.sparsity.beam_slots.get(beam) {
            for (k, &s) in slots.iter().enumerate() {
                self.values[s] += element[(k / 6, k % 6)];
            }
        }
    }

    /// Adds `value` to the diagonal entry of degree of freedom `dof`.
    pub fn add_diagonal(&mut self, dof: usize, value: f64) {
        if let Some(&s) = self.sparsity.diagonal_slots.get(dof) {
            self.values[s] += value;
        }
    }

    /// This matrix times `factor`.
    pub fn scaled(mut self, factor: f64) -> SymmetricMatrix {
        for v in &mut self.values {
            *v *= factor;
        }
        self
    }

    /// This matrix plus `factor` times `other` (which must share the
    /// pattern; a matrix of another frame is refused).
    pub fn plus_scaled(&self, other: &SymmetricMatrix, factor: f64) -> Result<SymmetricMatrix> {
        if !Arc::ptr_eq(&self.sparsity, &other.sparsity) {
            return Err(Error::Solver(
                "FE matrices of different frames cannot be added".to_owned(),
            ));
        }
        let values = self
            .values
            .iter()
            .zip(&other.values)
            .map(|(a, b)| a + factor * b)
            .collect();
        Ok(SymmetricMatrix {
            sparsity: Arc::clone(&self.sparsity),
            values,
        })
    }

    /// Replaces the rows and columns of the degrees of freedom in `held` by
    /// `diagonal` times those of the identity: with 1, a solve leaves them at
    /// the right-hand side's value (zero for a zero right-hand side there);
    /// with 0, a mass matrix gives them no inertia.
    pub fn hold(&mut self, held: &[bool], diagonal: f64) {
        let s = &self.sparsity;
        let mut is_held = vec![false; s.position.len()];
        for (d, &h) in held.iter().enumerate() {
            if h && let Some(&p) = s.position.get(d) {
                is_held[p] = true;
            }
        }
        for column in 0..s.position.len() {
            for k in s.offsets[column]..s.offsets[column + 1] {
                let row = s.rows[k];
                if is_held[row] || is_held[column] {
                    self.values[k] = if row == column { diagonal } else { 0.0 };
                }
            }
        }
    }

    /// The product of this matrix and `x`.
    pub fn multiply(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let s = &self.sparsity;
        let mut y = DMatrix::zeros(x.nrows(), x.ncols());
        for j in 0..x.ncols() {
            for column in 0..s.position.len() {
                let xc = x[(s.dof_at[column], j)];
                for k in s.offsets[column]..s.offsets[column + 1] {
                    y[(s.dof_at[s.rows[k]], j)] += self.values[k] * xc;
                }
            }
        }
        y
    }

    /// The diagonal, by degree of freedom.
    pub fn to_diagonal(&self) -> DVector<f64> {
        DVector::from_fn(self.size(), |d, _| {
            self.values[self.sparsity.diagonal_slots[d]]
        })
    }

    /// The same matrix, dense.
    pub fn to_dense(&self) -> DMatrix<f64> {
        let n = self.size();
        self.multiply(&DMatrix::identity(n, n))
    }

    /// The factors L D Lᵀ of this matrix in the elimination order (Davis
    /// 2005, `ldl_numeric`: row k of L by a sparse triangular solve along
    /// the elimination tree). Fails on a non-finite entry or a pivot below
    /// 10⁻¹³ of the largest entry of its column on and above the diagonal
    /// (a singular matrix: a mechanism free to move, or a member exactly at
    /// its buckling load).
    pub fn factor(&self) -> Result<Factor> {
        if !self.values.iter().all(|x| x.is_finite()) {
            return Err(Error::Solver(
                "FE matrix is not finite (a beam of zero length?)".to_owned(),
            ));
        }
        let s = &self.sparsity;
        let n = s.position.len();
        let total = s.factor_entries();
        let mut l_rows = vec![0usize; total];
        let mut l_values = vec![0.0; total];
        let mut d = vec![0.0; n];
        let mut filled = vec![0usize; n];
        let mut y = vec![0.0; n];
        let mut flag = vec![usize::MAX; n];
        let mut pattern = vec![0usize; n];
        let mut negative = 0;
        for k in 0..n {
            // The nonzero pattern of row k of L, in topological order, and
            // the column k of A above and on the diagonal scattered into y.
            let mut top = n;
            flag[k] = k;
            let mut largest = 0.0f64;
            for p in s.offsets[k]..s.offsets[k + 1] {
                let mut i = s.rows[p];
                if i > k {
                    continue;
                }
                y[i] += self.values[p];
                largest = largest.max(self.values[p].abs());
                let mut len = 0;
                while flag[i] != k {
                    pattern[len] = i;
                    len += 1;
                    flag[i] = k;
                    match s.parent[i] {
                        Some(parent) => i = parent,
                        None => break,
                    }
                }
                while len > 0 {
                    len -= 1;
                    top -= 1;
                    pattern[top] = pattern[len];
                }
            }
            d[k] = y[k];
            y[k] = 0.0;
            for &i in &pattern[top..n] {
                let yi = y[i];
                y[i] = 0.0;
                let start = s.factor_offsets[i];
                for p in start..start + filled[i] {
                    y[l_rows[p]] -= l_values[p] * yi;
                }
                let l_ki = yi / d[i];
                d[k] -= l_ki * yi;
                let p = start + filled[i];
                l_rows[p] = k;
                l_values[p] = l_ki;
                filled[i] += 1;
            }
            if !(d[k].abs() > 1e-13 * largest && d[k].is_finite()) {
                return Err(Error::Solver(format!(
                    "FE matrix is singular (pivot {} of {n})",
                    k + 1
                )));
            }
            if d[k] < 0.0 {
                negative += 1;
            }
        }
        Ok(Factor {
            sparsity: Arc::clone(&self.sparsity),
            l_rows,
            l_values,
            d,
            negative,
        })
    }
}

/// A factored [`SymmetricMatrix`]: L (unit lower triangular, by columns in
/// the elimination order) and D.
#[derive(Debug, Clone)]
pub struct Factor {
    sparsity: Arc<Sparsity>,
    l_rows: Vec<usize>,
    l_values: Vec<f64>,
    d: Vec<f64>,
    negative: usize,
}

impl Factor {
    /// Negative pivots of D: the matrix's negative eigenvalues.
    pub fn negative_eigenvalues(&self) -> usize {
        self.negative
    }

    /// The solution X of A X = B for every column of `b`.
    pub fn solve(&self, b: &DMatrix<f64>) -> DMatrix<f64> {
        let s = &self.sparsity;
        let p = &s.position;
        let n = p.len();
        let mut x = DMatrix::zeros(n, b.ncols());
        let mut work = vec![0.0; n];
        for j in 0..b.ncols() {
            for (dof, &row) in p.iter().enumerate() {
                work[row] = b[(dof, j)];
            }
            for c in 0..n {
                let xc = work[c];
                for q in s.factor_offsets[c]..s.factor_offsets[c + 1] {
                    work[self.l_rows[q]] -= self.l_values[q] * xc;
                }
            }
            for (w, d) in work.iter_mut().zip(&self.d) {
                *w /= d;
            }
            for c in (0..n).rev() {
                let mut xc = work[c];
                for q in s.factor_offsets[c]..s.factor_offsets[c + 1] {
                    xc -= self.l_values[q] * work[self.l_rows[q]];
                }
                work[c] = xc;
            }
            for (dof, &row) in p.iter().enumerate() {
                x[(dof, j)] = work[row];
            }
        }
        x
    }

    /// The solution x of A x = b.
    pub fn solve_vector(&self, b: &DVector<f64>) -> DVector<f64> {
        let x = self.solve(&DMatrix::from_column_slice(b.len(), 1, b.as_slice()));
        DVector::from_column_slice(x.as_slice())
    }
}
