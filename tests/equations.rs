//! The assembled equations against finite differences: forces are minus the
//! gradient of the potential, the tangent stiffness is the derivative of the
//! forces plus the constraint term, and Φ_q is the derivative of Φ.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use nalgebra::{DMatrix, DVector};
use ringwing::design::{FlexureModel, PrbModel, preset};
use ringwing::mechanism::Mechanism;
use ringwing::prb::{AxialRow, GivenAxial, System};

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

/// The mixed evaluation of the transient's Newton iteration, with the beam
/// connectors' axial forces given: at the forces of their elongations it is
/// the displacement form's (forces, tangent; mismatch zero), a given force
/// shows as its mismatch, and each elongation row is the derivative of the
/// elongation (central differences).
#[test]
fn the_equations_with_given_axial_forces_are_the_equations() {
    let sys = system("design3");
    let (n, m, beams) = (sys.coordinates(), sys.constraints(), sys.beam_connectors());
    assert!(beams > 0, "design3 has beam flexures");
    let q = perturbed(&sys);
    let v = DVector::zeros(n);
    let lambda = DVector::from_fn(m, |i, _| 0.01 * ((i as f64) * 0.9).cos());
    let mut axial = vec![0.0; beams];
    sys.axial_forces(&q, &mut axial);
    let (mut f, mut phi) = (DVector::zeros(n), DVector::zeros(m));
    sys.residual_parts(&q, &v, &lambda, 0.01, 20.0, None, &mut f, &mut phi);
    // Forces, Φ and mismatch with the axial forces `given`.
    let mixed = |given: &[f64]| {
        let (mut f, mut phi) = (DVector::zeros(n), DVector::zeros(m));
        let mut mismatch = vec![1.0; beams];
        let axial = GivenAxial {
            forces: given,
            mismatch: &mut mismatch,
        };
        sys.residual_parts(&q, &v, &lambda, 0.01, 20.0, Some(axial), &mut f, &mut phi);
        (f, phi, mismatch)
    };
    let (f_mixed, phi_mixed, mismatch) = mixed(&axial);
    assert!((&f - &f_mixed).amax() < 1e-12 * f.amax(), "forces");
    assert_eq!(phi, phi_mixed);
    let largest = axial.iter().fold(0.0_f64, |a, &b| a.max(b.abs()));
    assert!(
        mismatch.iter().all(|x| x.abs() < 1e-12 * largest),
        "{mismatch:?}"
    );
    let shifted: Vec<f64> = axial.iter().map(|x| x + 0.25).collect();
    let (_, _, mismatch) = mixed(&shifted);
    assert!(
        mismatch.iter().all(|x| (x + 0.25).abs() < 1e-9),
        "{mismatch:?}"
    );

    let (mut k, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    let (mut k_mixed, mut c_mixed) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    let mut rows = vec![AxialRow::default(); beams];
    sys.tangent(&q, &lambda, &mut k, &mut c);
    sys.tangent_at_axial(&q, &lambda, &axial, &mut rows, &mut k_mixed, &mut c_mixed);
    assert!((&k - &k_mixed).amax() < 1e-10 * k.amax(), "tangent");
    assert_eq!(c, c_mixed);
    for j in 0..n {
        let h = if j % 3 == 2 { 1e-7 } else { 1e-9 };
        let (mut qp, mut qm) = (q.clone(), q.clone());
        qp[j] += h;
        qm[j] -= h;
        let (mut np, mut nm) = (vec![0.0; beams], vec![0.0; beams]);
        sys.axial_forces(&qp, &mut np);
        sys.axial_forces(&qm, &mut nm);
        let mut e_j = vec![0.0; n];
        e_j[j] = 1.0;
        for (b, row) in rows.iter().enumerate() {
            let fd = (np[b] - nm[b]) / (2.0 * h) / row.stiffness();
            let got = row.dot(&e_j);
            assert!(
                (got - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                "row {b}, coordinate {j}: {got} vs {fd}"
            );
        }
    }
}
