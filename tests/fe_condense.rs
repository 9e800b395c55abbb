//! Static (Guyan) condensation of the free ring's beam mesh onto its
//! attachment nodes (docs/model.md §7), the first piece of a PRB ring that
//! sees where things attach: against Roark's diametral changes (thin ring,
//! Table 9.2 case 1), against a static solve of the whole mesh with the
//! same loads, its rigid-body null space and its mass.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use ringwing::fe::{Section, condense, ring};

/// R = 15 mm, 5 mm × 0.2 mm spring steel (docs/model.md §2's worked ring).
const R: f64 = 0.015;
const ELEMENTS: usize = 144;

fn section() -> Section {
    let (e, w, t, rho) = (210e9, 5e-3, 2e-4, 7850.0);
    Section {
        axial_stiffness: e * w * t,
        bending_stiffness: e * w * t.powi(3) / 12.0,
        line_density: rho * w * t,
    }
}

/// The full mesh's dense stiffness and mass, and the boundary degrees of
/// freedom of the nodes at 0°, 90°, 180° and 270° (all three each).
fn ring_matrices() -> (DMatrix<f64>, DMatrix<f64>, Vec<usize>) {
    let frame = ring(R, ELEMENTS, section());
    let rest = frame.rest_matrices(&[], &[]).unwrap();
    let nodes = [0, ELEMENTS / 4, ELEMENTS / 2, 3 * ELEMENTS / 4];
    let boundary = nodes
        .iter()
        .flat_map(|n| [3 * n, 3 * n + 1, 3 * n + 2])
        .collect();
    (rest.stiffness.to_dense(), rest.mass.to_dense(), boundary)
}

/// The least-squares solution of the singular K u = f for a
/// self-equilibrated f: the pseudo-inverse, rigid motions dropped.
fn solve_free(k: &DMatrix<f64>, f: &DVector<f64>) -> DVector<f64> {
    k.clone().pseudo_inverse(1e-10 * k.amax()).unwrap() * f
}

/// A pair of forces F pulling the nodes at 90° and 270° apart along y:
/// the loaded diameter grows by (π/4 − 2/π) F R³/EI and the other shrinks
/// by (2/π − 1/2) F R³/EI (Roark), within 0.1 % on 144 beams (measured
/// −0.032 % and −0.045 %: the straight beams' discretisation), from the
/// condensed stiffness alone.
#[test]
fn condensed_ring_has_roarks_diametral_changes() {
    let (k, m, boundary) = ring_matrices();
    let c = condense(&k, &m, &boundary).unwrap();
    let f_n = 1.0;
    // Boundary order: nodes 0°, 90°, 180°, 270°, (u, v, θ) each.
    let mut f = DVector::zeros(12);
    f[4] = f_n;
    f[10] = -f_n;
    let u = solve_free(&c.stiffness, &f);
    let ei = section().bending_stiffness;
    let scale = f_n * R.powi(3) / ei;
    let loaded = u[4] - u[10];
    let other = u[0] - u[6];
    let expected_loaded = (PI / 4.0 - 2.0 / PI) * scale;
    let expected_other = -(2.0 / PI - 0.5) * scale;
    assert!(
        (loaded - expected_loaded).abs() < 1e-3 * expected_loaded,
        "{loaded} vs Roark {expected_loaded}"
    );
    assert!(
        (other - expected_other).abs() < 1e-3 * expected_other.abs(),
        "{other} vs Roark {expected_other}"
    );
}

/// Condensation is exact in statics: the boundary's displacements under
/// loads at the boundary equal those of a static solve of the whole mesh
/// (10⁻⁸), for loads of every kind at every boundary node (self-
/// equilibrated).
#[test]
fn condensation_is_exact_in_statics() {
    let (k, m, boundary) = ring_matrices();
    let c = condense(&k, &m, &boundary).unwrap();
    // Forces and a couple that balance: +x at 0°, −x at 180°, +y at 90°,
    // −y at 270°, and equal and opposite moments at 0° and 90°.
    let loads = [
        (0, 0.3),
        (6, -0.3),
        (4, 0.7),
        (10, -0.7),
        (2, 1e-3),
        (5, -1e-3),
    ];
    let mut f_b = DVector::zeros(12);
    let mut f = DVector::zeros(k.nrows());
    for &(i, v) in &loads {
        f_b[i] = v;
        f[boundary[i]] = v;
    }
    // Node 0 held (its u, v, θ: boundary entries 0 to 2, full-mesh degrees
    // of freedom 0 to 2): both solves give the deformation relative to it.
    let held = |k: &DMatrix<f64>, f: &DVector<f64>| {
        let n = k.nrows();
        let k = k.view((3, 3), (n - 3, n - 3)).into_owned();
        let f = f.rows(3, n - 3).into_owned();
        k.cholesky().unwrap().solve(&f)
    };
    let u_b = held(&c.stiffness, &f_b);
    let u = held(&k, &f);
    let size = u_b.amax();
    for (j, &d) in boundary.iter().enumerate().skip(3) {
        let (x, y) = (u_b[j - 3], u[d - 3]);
        assert!((x - y).abs() < 1e-8 * size, "boundary {j}: {x} vs {y}");
    }
}

/// The free ring's condensed stiffness keeps exactly the three rigid-body
/// motions of the plane as its null space (eigenvalues below 10⁻⁹ of the
/// largest, the fourth above 10⁻⁶), and the condensed mass carries the
/// mesh's whole mass in each translation (10⁻⁹): n chords of 2R sin(π/n),
/// ρA each (7.9·10⁻⁵ below 2πR ρA at n = 144).
#[test]
fn condensed_ring_keeps_its_rigid_motions_and_its_mass() {
    let (k, m, boundary) = ring_matrices();
    let c = condense(&k, &m, &boundary).unwrap();
    let mut eig: Vec<f64> = c
        .stiffness
        .symmetric_eigenvalues()
        .iter()
        .copied()
        .collect();
    eig.sort_by(f64::total_cmp);
    let largest = eig[eig.len() - 1];
    assert!(eig[..3].iter().all(|l| l.abs() < 1e-9 * largest), "{eig:?}");
    assert!(eig[3] > 1e-6 * largest, "{eig:?}");
    let n = ELEMENTS as f64;
    let mass = n * 2.0 * R * (PI / n).sin() * section().line_density;
    for axis in 0..2 {
        let t = DVector::from_fn(12, |i, _| if i % 3 == axis { 1.0 } else { 0.0 });
        let carried = (t.transpose() * &c.mass * &t)[(0, 0)];
        assert!((carried - mass).abs() < 1e-9 * mass, "{carried} vs {mass}");
    }
}

/// A boundary out of range or repeated, or none at all for a free part
/// (its interior then floats), is refused with a reason.
#[test]
fn a_bad_boundary_is_refused() {
    let (k, m, _) = ring_matrices();
    assert!(condense(&k, &m, &[0, 0]).is_err());
    assert!(condense(&k, &m, &[k.nrows()]).is_err());
    let e = condense(&k, &m, &[]).unwrap_err().to_string();
    assert!(e.contains("not held"), "{e}");
}
