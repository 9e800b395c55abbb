//! The assembled equations against finite differences: forces are minus the
//! gradient of the potential, the tangent stiffness is the derivative of the
//! forces plus the constraint term, and Φ_q is the derivative of Φ.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{DMatrix, DVector};
use ringwing::design::{FlexureModel, PrbModel, preset};
use ringwing::mechanism::Mechanism;
use ringwing::prb::System;

fn system(name: &str) -> System {
    System::new(&Mechanism::from_design(&preset(name).unwrap()).unwrap())
}

/// A perturbed configuration: small rotations and translations of every body.
fn perturbed(sys: &System) -> DVector<f64> {
    let mut q = sys.rest().clone();
    for i in 0..q.len() {
        q[i] += if i % 3 == 2 { 0.02 } else { 2e-5 } * ((i as f64) * 1.7).sin();
    }
    q
}

#[test]
fn forces_are_minus_the_potential_gradient() {
    for name in ["design2", "design3", "design4", "design1"] {
        let sys = system(name);
        let q = perturbed(&sys);
        let n = sys.coordinates();
        let mut f = DVector::zeros(n);
        sys.forces(&q, &DVector::zeros(n), 0.0, 0.0, &mut f);
        for i in 0..n {
            let h = if i % 3 == 2 { 1e-7 } else { 1e-9 };
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[i] += h;
            qm[i] -= h;
            let grad = (sys.potential_energy(&qp) - sys.potential_energy(&qm)) / (2.0 * h);
            let scale = f.amax();
            assert!((f[i] + grad).abs() < 1e-6 * scale, "{name} coordinate {i}");
        }
    }
}

/// The tangent is exact, at rest and deformed, in both PRB models:
/// K_t = −∂Q/∂q + ∂(Φ_qᵀλ)/∂q for any λ, the bushings' geometric stiffness
/// and the beam connectors' included.
#[test]
fn tangent_stiffness_matches_finite_differences() {
    let mut attached = preset("design3").unwrap();
    attached.options.prb_model = PrbModel::Attached;
    let mut pins = attached.clone();
    pins.options.flexures = FlexureModel::Pin;
    for (name, design) in [
        ("attached", attached),
        ("attached with pins", pins),
        ("two halves", preset("design3").unwrap()),
    ] {
        let sys = System::new(&Mechanism::from_design(&design).unwrap());
        let n = sys.coordinates();
        let m = sys.constraints();
        for (state, q) in [("rest", sys.rest().clone()), ("deformed", perturbed(&sys))] {
            let lambda = DVector::from_fn(m, |i, _| 0.01 * ((i as f64) * 0.9).cos());
            let mut k = DMatrix::zeros(n, n);
            let mut c = DMatrix::zeros(n, n);
            sys.tangent(&q, &lambda, &mut k, &mut c);
            let residual = |q: &DVector<f64>| {
                let mut f = DVector::zeros(n);
                sys.forces(q, &DVector::zeros(n), 0.0, 0.0, &mut f);
                let mut jac = DMatrix::zeros(m, n);
                sys.constraint_jacobian(q, &mut jac);
                jac.tr_mul(&lambda) - f
            };
            for j in 0..n {
                let h = if j % 3 == 2 { 1e-6 } else { 1e-8 };
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[j] += h;
                qm[j] -= h;
                let col = (residual(&qp) - residual(&qm)) / (2.0 * h);
                // Each column against its own scale: the soft rotations of
                // the ring's nodes sit beside stiff connector stretches.
                let scale = col.amax().max(k.column(j).amax()).max(1e-30);
                for i in 0..n {
                    assert!(
                        (k[(i, j)] - col[i]).abs() < 1e-5 * scale,
                        "{name} {state}: K[{i},{j}] = {} vs {}",
                        k[(i, j)],
                        col[i]
                    );
                }
            }
        }
    }
}

#[test]
fn constraint_jacobian_matches_finite_differences() {
    let sys = system("design4");
    let n = sys.coordinates();
    let m = sys.constraints();
    let q = perturbed(&sys);
    let mut jac = DMatrix::zeros(m, n);
    sys.constraint_jacobian(&q, &mut jac);
    for j in 0..n {
        let h = 1e-7;
        let (mut qp, mut qm) = (q.clone(), q.clone());
        qp[j] += h;
        qm[j] -= h;
        let (mut pp, mut pm) = (DVector::zeros(m), DVector::zeros(m));
        sys.constraint_values(&qp, &mut pp);
        sys.constraint_values(&qm, &mut pm);
        let col = (pp - pm) / (2.0 * h);
        for i in 0..m {
            assert!((jac[(i, j)] - col[i]).abs() < 1e-8, "Φ_q[{i},{j}]");
        }
    }
}
