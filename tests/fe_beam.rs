//! The planar co-rotational beam element against closed forms (docs/model.md
//! §7): its tangent against finite differences, a cantilever's first
//! three frequencies, an end moment rolling a cantilever into a circle, and
//! Bisshopp & Drucker's large tip deflections.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use nalgebra::{DVector, SVector};
use ringwing::fe::{Section, corotational, ring, straight};

/// Strip 5 mm × 0.2 mm of spring steel (E = 210 GPa, ρ = 7850).
fn strip() -> Section {
    let (w, t, e) = (5e-3, 0.2e-3, 210e9);
    Section {
        axial_stiffness: e * w * t,
        bending_stiffness: e * w * t.powi(3) / 12.0,
        line_density: 7850.0 * w * t,
    }
}

/// K_t against central differences of f_int, relative 10⁻⁶, at a large
/// rotation and stretch.
#[test]
fn tangent_matches_finite_differences() {
    let s = strip();
    let x0 = [[0.01, 0.02], [0.014, 0.023]];
    let u = SVector::<f64, 6>::from([1e-4, -2e-4, 0.7, 3e-4, 1e-3, 1.9]);
    common::assert_tangent_matches_finite_differences(|u| corotational(&s, x0, u), u);
}

/// Cantilever L = 50 mm of the strip, 10 consistent-mass elements: (βL)² /(2π)
/// √(EI/(ρA L⁴)) with βL = 1.875104, 4.694091, 7.854757 within 0.05 %
/// (first: 66.84 Hz).
#[test]
fn cantilever_frequencies() {
    let s = strip();
    let l = 0.05;
    let frame = straight(l, 10, s);
    let f = frame.frequencies(&[0, 1, 2], 3).unwrap();
    let base = (s.bending_stiffness / (s.line_density * l.powi(4))).sqrt() / (2.0 * PI);
    // The axial modes are far above; the bending ones come first.
    for (i, bl) in [1.875104_f64, 4.694091, 7.854757].iter().enumerate() {
        let exact = bl * bl * base;
        assert!(
            (f[i] - exact).abs() < 5e-4 * exact,
            "mode {i}: {} vs {exact}",
            f[i]
        );
    }
    assert!((f[0] - 66.84).abs() < 0.05);
}

/// An end moment M = 2π EI/L rolls a cantilever into a full circle: the tip
/// returns to the root within 0.1 % of L with rotation 2π.
#[test]
fn end_moment_rolls_a_full_circle() {
    let s = strip();
    let l = 0.05;
    let n = 40;
    let frame = straight(l, n, s);
    let mut load = DVector::zeros(frame.dof());
    load[3 * n + 2] = 2.0 * PI * s.bending_stiffness / l;
    let u = frame.solve_static(&load, &[0, 1, 2], 40).unwrap();
    let tip = [l + u[3 * n], u[3 * n + 1]];
    assert!(tip[0].hypot(tip[1]) < 1e-3 * l, "tip at {tip:?}");
    assert!((u[3 * n + 2] - 2.0 * PI).abs() < 1e-6);
}

/// Tip load P across a cantilever, α = P L²/EI: tip deflection δv/L and
/// shortening δh/L from the elastica (Bisshopp & Drucker 1945), 40 elements,
/// within 0.1 %.
#[test]
fn bisshopp_drucker_large_tip_deflection() {
    let s = strip();
    let l = 0.05;
    let n = 40;
    let frame = straight(l, n, s);
    for (alpha, dv, dh) in [
        (1.0, 0.30172, 0.05643),
        (2.0, 0.49346, 0.16064),
        (5.0, 0.71379, 0.38763),
        (10.0, 0.81061, 0.55500),
    ] {
        let mut load = DVector::zeros(frame.dof());
        load[3 * n + 1] = -alpha * s.bending_stiffness / (l * l);
        let u = frame.solve_static(&load, &[0, 1, 2], 20).unwrap();
        let v = -u[3 * n + 1] / l;
        let h = -u[3 * n] / l;
        assert!(
            (v - dv).abs() < 1e-3 * dv,
            "α = {alpha}: δv/L = {v} vs {dv}"
        );
        assert!(
            (h - dh).abs() < 1e-3 * dh,
            "α = {alpha}: δh/L = {h} vs {dh}"
        );
    }
}

/// The free ring R = 15 mm of the strip, 48 elements: three rigid modes, then
/// Hoppe's in-plane pairs ω_n = n(n²−1)/√(n²+1) √(EI/(ρA R⁴)), n = 2, 3, 4
/// (566.8, 1603.1, 3073.8 Hz) within 0.5 %.
#[test]
fn free_ring_matches_hoppe() {
    let s = strip();
    let r = 0.015;
    let frame = ring(r, 48, s);
    let f = frame.frequencies(&[], 9).unwrap();
    assert!(f[..3].iter().all(|&x| x < 1.0), "rigid: {:?}", &f[..3]);
    let base = (s.bending_stiffness / (s.line_density * r.powi(4))).sqrt() / (2.0 * PI);
    for (k, n) in [2.0_f64, 3.0, 4.0].iter().enumerate() {
        let hoppe = n * (n * n - 1.0) / (n * n + 1.0).sqrt() * base;
        for f in [f[3 + 2 * k], f[4 + 2 * k]] {
            assert!((f - hoppe).abs() < 5e-3 * hoppe, "n = {n}: {f} vs {hoppe}");
        }
    }
}

/// Diametral point loads F on the 48-element ring (static, small load): the
/// loaded diameter shortens by (π/4 − 2/π) F R³/EI and the other lengthens by
/// (2/π − 1/2) F R³/EI (Roark, Table 9.2 case 1), within 0.5 %.
#[test]
fn ring_diametral_stiffness_from_a_static_solve() {
    let s = strip();
    let r = 0.015;
    let n = 48;
    let frame = ring(r, n, s);
    let (top, bottom, right, left) = (n / 4, 3 * n / 4, 0, n / 2);
    let f = 1e-3;
    let mut load = DVector::zeros(frame.dof());
    load[3 * top + 1] = -f;
    load[3 * bottom + 1] = f;
    // Hold the rigid motions: bottom node's x and y, top node's x.
    let fixed = [3 * bottom, 3 * bottom + 1, 3 * top];
    let u = frame.solve_static(&load, &fixed, 1).unwrap();
    let rr = r.powi(3) / s.bending_stiffness * f;
    let loaded = u[3 * top + 1] - u[3 * bottom + 1];
    let other = u[3 * right] - u[3 * left];
    let (a, b) = (PI / 4.0 - 2.0 / PI, 2.0 / PI - 0.5);
    assert!(
        (loaded + a * rr).abs() < 5e-3 * a * rr,
        "{loaded} vs {}",
        -a * rr
    );
    assert!(
        (other - b * rr).abs() < 5e-3 * b * rr,
        "{other} vs {}",
        b * rr
    );
}
