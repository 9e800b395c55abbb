//! The beam model's sparse linear algebra (`fe::Sparsity`,
//! `SymmetricMatrix::factor`, `fe::lowest_modes`) against nalgebra's dense
//! solvers on Design 3's whole beam model: the L D Lᵀ solve of a positive
//! definite and of an indefinite matrix, the count of negative pivots
//! against the dense eigenvalues below a shift (Sylvester's law of
//! inertia), and the reverse Cuthill–McKee order keeping the factor sparse.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{DMatrix, DVector};
use ringwing::design::preset;
use ringwing::fe::{MeshDensity, Sparsity, SymmetricMatrix, mesh};

/// Design 3's tangent stiffness K and consistent mass M at rest.
fn design3() -> (SymmetricMatrix, SymmetricMatrix) {
    let model = mesh(&preset("design3").unwrap(), MeshDensity::default()).unwrap();
    let rest = model.frame.rest_matrices(&[], &[]).unwrap();
    (rest.stiffness, rest.mass)
}

/// The dense generalized eigenvalues ω² of (K, M), ascending.
fn dense_eigenvalues(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Vec<f64> {
    let l_inv = m.clone().cholesky().unwrap().l().try_inverse().unwrap();
    let a = &l_inv * k * l_inv.transpose();
    let mut v: Vec<f64> = ((&a + a.transpose()) * 0.5)
        .symmetric_eigenvalues()
        .iter()
        .copied()
        .collect();
    v.sort_by(f64::total_cmp);
    v
}

/// A x = b for K + σM (positive definite) and K − σM (indefinite, σ above
/// the flapping mode's ω²) against the dense LU, relative 10⁻⁸ in the
/// residual; the negative pivots equal the dense eigenvalues below σ.
#[test]
fn ldlt_solves_definite_and_indefinite_matrices() {
    let (k, m) = design3();
    let n = k.size();
    let (kd, md) = (k.to_dense(), m.to_dense());
    let lambda = dense_eigenvalues(&kd, &md);
    let b = DVector::from_fn(n, |i, _| ((i * 7919) % 101) as f64 / 101.0 - 0.5);
    // ω² between the 10th and 11th modes: an indefinite K − σM.
    let sigma = 0.5 * (lambda[9] + lambda[10]);
    for (shift, negative) in [(-sigma, 0), (sigma, 10)] {
        let a = k.plus_scaled(&m, -shift).unwrap();
        let factor = a.factor().unwrap();
        assert_eq!(factor.negative_eigenvalues(), negative, "shift {shift}");
        let x = factor.solve_vector(&b);
        let dense = a.to_dense();
        let residual = (&dense * &x - &b).norm();
        assert!(
            residual < 1e-8 * (dense.norm() * x.norm()),
            "shift {shift}: residual {residual}"
        );
        let lu = dense.lu().solve(&b).unwrap();
        assert!((&x - &lu).norm() < 1e-6 * lu.norm(), "shift {shift}");
    }
}

/// The elimination order keeps the factor within one and a half times the
/// matrix's own entries (a dense factor of Design 3 would have n²/2 ≈
/// 162 000).
#[test]
fn the_factor_stays_sparse() {
    let model = mesh(&preset("design3").unwrap(), MeshDensity::default()).unwrap();
    let s = Sparsity::of(&model.frame).unwrap();
    let n = model.frame.dof();
    assert!(s.entries() < 20 * n, "{} entries", s.entries());
    assert!(
        2 * s.factor_entries() < 3 * s.entries(),
        "{} factor entries for {} matrix entries",
        s.factor_entries(),
        s.entries()
    );
}
