//! The attached-ring PRB model's flexure, one massless co-rotational beam
//! connector with Crisfield's shallow-arch law (`BeamConnector::law`,
//! docs/model.md §12), as a cantilever under tip force and moment up to a
//! 30° tip rotation: against the elastica (Bisshopp & Drucker's published
//! tip deflection, the circular arc of a pure end moment) and against the
//! 40-element beam-model cantilever, within 1 %. And its tangent against
//! finite differences.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use nalgebra::{DVector, Matrix3, SVector, Vector3};
use ringwing::fe::{
    LocalLaw, Section, corotational_at_axial, corotational_force_at_axial, corotational_with,
    straight,
};

/// A wing flexure of the presets' kind: 3 mm × 5 mm × 25 µm spring steel.
const LENGTH: f64 = 3e-3;

fn flexure() -> Section {
    let (w, t, e) = (5e-3, 25e-6, 210e9);
    Section {
        axial_stiffness: e * w * t,
        bending_stiffness: e * w * t.powi(3) / 12.0,
        line_density: 0.0,
    }
}

fn law() -> LocalLaw {
    let s = flexure();
    LocalLaw::ShallowArch {
        axial_stiffness: s.axial_stiffness,
        bending_stiffness: s.bending_stiffness,
        length: LENGTH,
    }
}

/// The tip (u, v, θ) (m, m, rad) of one connector clamped at the origin and
/// lying along x, under a dead tip force `p` along y (N) and moment `m`
/// (N m): Newton on the tip's three coordinates in 20 load steps.
fn connector_tip(p: f64, m: f64) -> Vector3<f64> {
    let x0 = [[0.0, 0.0], [LENGTH, 0.0]];
    let mut tip = Vector3::zeros();
    for step in 1..=20 {
        let load = Vector3::new(0.0, p, m) * (f64::from(step) / 20.0);
        for _ in 0..50 {
            let u = SVector::<f64, 6>::from([0.0, 0.0, 0.0, tip[0], tip[1], tip[2]]);
            let (f, k) = corotational_with(&law(), x0, &u);
            let residual = Vector3::new(f[3], f[4], f[5]) - load;
            let k_tip = Matrix3::from_fn(|r, c| k[(3 + r, 3 + c)]);
            let du = k_tip.lu().solve(&(-residual)).unwrap();
            tip += du;
            if du[0].abs().max(du[1].abs()) < 1e-14 * LENGTH && du[2].abs() < 1e-12 {
                break;
            }
        }
    }
    tip
}

/// The same cantilever in the beam model: 40 linear co-rotational elements.
fn fe_tip(p: f64, m: f64) -> Vector3<f64> {
    let n = 40;
    let frame = straight(LENGTH, n, flexure());
    let mut load = DVector::zeros(frame.dof());
    load[3 * n + 1] = p;
    load[3 * n + 2] = m;
    let u = frame.solve_static(&load, &[0, 1, 2], 20).unwrap();
    Vector3::new(u[3 * n], u[3 * n + 1], u[3 * n + 2])
}

/// `got` within `tol` relative of `want`, or a message naming `what`.
fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * want.abs(),
        "{what}: {got} vs {want} ({:+.3} %)",
        100.0 * (got / want - 1.0)
    );
}

/// α = P L²/EI = 1 (a 26.4° tip rotation): Bisshopp & Drucker's tip
/// deflection δv/L = 0.30172 and shortening δh/L = 0.05643 within 1 %
/// (measured −0.35 % and −0.5 %; the linear local law misses them by +3.2
/// and −12 %).
#[test]
fn tip_force_follows_bisshopp_and_drucker() {
    let ei = flexure().bending_stiffness;
    let tip = connector_tip(ei / (LENGTH * LENGTH), 0.0);
    close("δv/L", tip[1] / LENGTH, 0.30172, 0.01);
    close("δh/L", -tip[0] / LENGTH, 0.05643, 0.01);
}

/// A pure end moment M = EI θ/L rolls the strip into a circular arc: the
/// tip turns by θ and sits at (L sin θ/θ, L (1 − cos θ)/θ); at θ = 30° the
/// connector holds the rotation exactly and the tip's position within 1 %
/// of its displacement.
#[test]
fn end_moment_bends_a_circular_arc() {
    let ei = flexure().bending_stiffness;
    let theta = 30f64.to_radians();
    let tip = connector_tip(0.0, ei * theta / LENGTH);
    close("tip rotation", tip[2], theta, 1e-9);
    close(
        "tip deflection",
        tip[1],
        LENGTH * (1.0 - theta.cos()) / theta,
        0.01,
    );
    close(
        "tip shortening",
        -tip[0],
        LENGTH * (1.0 - theta.sin() / theta),
        0.01,
    );
}

/// Tip forces, moments and both together up to a 30° tip rotation: the
/// connector's tip within 1 % of the 40-element beam-model cantilever's
/// deflection and rotation, and of its shortening where that is above a
/// hundredth of the length.
#[test]
fn combined_tip_loads_follow_the_beam_model() {
    let ei = flexure().bending_stiffness;
    let force = ei / (LENGTH * LENGTH);
    let moment = ei / LENGTH;
    for (alpha, beta) in [
        (0.5, 0.0),
        (1.2, 0.0),
        (0.0, 0.4),
        (0.5, 0.2),
        (0.8, -0.3),
        (-0.4, 0.45),
    ] {
        let (p, m) = (alpha * force, beta * moment);
        let (got, want) = (connector_tip(p, m), fe_tip(p, m));
        let case = format!("P L²/EI = {alpha}, M L/EI = {beta}");
        assert!(
            want[2].abs() > 5f64.to_radians() && want[2].abs() < 31f64.to_radians(),
            "{case}: a tip rotation of {}° is outside the tested range",
            want[2].to_degrees()
        );
        close(&format!("{case}: deflection"), got[1], want[1], 0.01);
        close(&format!("{case}: rotation"), got[2], want[2], 0.01);
        if want[0].abs() > 0.01 * LENGTH {
            close(&format!("{case}: shortening"), got[0], want[0], 0.01);
        }
    }
}

/// The shallow-arch law's K_t against central differences of f_int,
/// relative 10⁻⁶ of its largest entry, at a large rotation and stretch.
#[test]
fn tangent_matches_finite_differences() {
    let x0 = [[0.01, 0.02], [0.013, 0.021]];
    let u = SVector::<f64, 6>::from([1e-5, -2e-5, 0.4, 3e-5, 4e-4, 0.9]);
    common::assert_tangent_matches_finite_differences(|u| corotational_with(&law(), x0, u), u);
}

/// The law with its axial force given (the transient's mixed Newton
/// iteration): at N = (EA/L₀) e it is the law itself, force for force, and
/// its tangent at N fixed plus (EA/L₀) g gᵀ is the law's tangent; at any N
/// its tangent is the derivative of its force at that N, and g the
/// derivative of the elongation, against central differences.
#[test]
fn the_law_with_its_axial_force_given_is_the_law() {
    let x0 = [[0.01, 0.02], [0.013, 0.021]];
    let u = SVector::<f64, 6>::from([1e-5, -2e-5, 0.4, 3e-5, 4e-4, 0.9]);
    let (f, k) = corotational_with(&law(), x0, &u);
    let (_, elongation, stiffness) = corotational_force_at_axial(&law(), x0, &u, 0.0).unwrap();
    let n = stiffness * elongation;
    let split = corotational_at_axial(&law(), x0, &u, n).unwrap();
    assert!((split.force - f).amax() < 1e-12 * f.amax(), "force");
    let g = split.gradient;
    let k_split = split.tangent + g * g.transpose() * split.stiffness;
    assert!((k_split - k).amax() < 1e-10 * k.amax(), "tangent");
    let s = flexure();
    assert!((stiffness - s.axial_stiffness / LENGTH).abs() < 1e-9 * stiffness);
    // At an axial force far from the elongation's, the split's own
    // derivatives.
    let given = 0.3 * n + 0.05;
    common::assert_tangent_matches_finite_differences(
        |u| {
            let split = corotational_at_axial(&law(), x0, u, given).unwrap();
            (split.force, split.tangent)
        },
        u,
    );
    for j in 0..6 {
        let h = if j % 3 == 2 { 1e-7 } else { 1e-10 };
        let (mut up, mut um) = (u, u);
        up[j] += h;
        um[j] -= h;
        let e = |u: &SVector<f64, 6>| corotational_force_at_axial(&law(), x0, u, given).unwrap().1;
        let fd = (e(&up) - e(&um)) / (2.0 * h);
        assert!(
            (g[j] - fd).abs() < 1e-7 * g.amax(),
            "g[{j}] {} vs {fd}",
            g[j]
        );
    }
    let linear = LocalLaw::Linear(Matrix3::identity());
    assert!(corotational_at_axial(&linear, x0, &u, 1.0).is_none());
}
