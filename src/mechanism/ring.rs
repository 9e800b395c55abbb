//! The thin ring condensed onto the points where things attach to it
//! (docs/model.md §12): a cycle of arcs between consecutive ring nodes,
//! each arc a linear super-element riding in the frame of its first node.
//!
//! - **Stiffness, in closed form.** An arc from angle a to angle b, held at
//!   a and loaded at b by (Fx, Fy, M), bends with the moment
//!   M(ψ) = M + (x_b − x(ψ)) Fy − (y_b − y(ψ)) Fx and stretches with the
//!   axial force N(ψ) = F · t(ψ), t = (−sin ψ, cos ψ); Castigliano gives its
//!   tip compliance C = ∫ₐᵇ (B Bᵀ/EI + A Aᵀ/EA) R dψ, and its stiffness is
//!   C⁻¹. With every attachment point a node, the arcs between nodes are
//!   independent, so their assembly is the ring's exact static condensation
//!   onto its nodes (thin ring, bending and stretching, no shear).
//! - **Mass, consistent.** Each arc's mass is condensed onto its two nodes
//!   (Guyan): a mesh of straight beams along the arc, its interior following
//!   statically ([`super::ArcMesh`]). That holds while the ring moves
//!   well below the arcs' own fixed-interface modes
//!   ([`super::arc_mesh`]); extra nodes split the gaps between
//!   attachments until every arc's lowest clamped mode lies above the band
//!   the model must resolve, and every arc is at most [`MAX_ARC`].

use std::f64::consts::PI;

use nalgebra::{DMatrix, Matrix3, SMatrix};

use super::arc_mesh::{ArcMesh, mesh_elements};
use crate::error::{Error, Result};
use crate::fe::{Section, end_pair_rotation};

/// The widest arc between two ring nodes, rad (90°), whatever the band:
/// each arc rides in its chord's frame with a linear law, which a wide arc
/// strains past in a large start-up. Measured: with arcs up to 150°, the
/// 0.5 s start-up of `design2-v1` (0.46 rad at the wing root, two arcs of
/// 116°) stopped at 0.354 s, its Newton iterations not converging; at 90°
/// it runs.
pub const MAX_ARC: f64 = PI / 2.0;

/// An expression c₀ + c_c cos ψ + c_s sin ψ.
#[derive(Clone, Copy)]
struct Trig {
    c0: f64,
    cc: f64,
    cs: f64,
}

/// ∫ over [a, b] of 1, cos, sin, cos², sin², sin cos.
struct Moments {
    one: f64,
    cos: f64,
    sin: f64,
    cos2: f64,
    sin2: f64,
    sincos: f64,
}

impl Moments {
    fn over(a: f64, b: f64) -> Moments {
        let (sa, ca) = a.sin_cos();
        let (sb, cb) = b.sin_cos();
        let half = 0.5 * (b - a);
        let quarter = 0.25 * ((2.0 * b).sin() - (2.0 * a).sin());
        Moments {
            one: b - a,
            cos: sb - sa,
            sin: ca - cb,
            cos2: half + quarter,
            sin2: half - quarter,
            sincos: 0.5 * (sb * sb - sa * sa),
        }
    }

    /// ∫ f g over the interval.
    fn product(&self, f: Trig, g: Trig) -> f64 {
        f.c0 * g.c0 * self.one
            + (f.c0 * g.cc + f.cc * g.c0) * self.cos
            + (f.c0 * g.cs + f.cs * g.c0) * self.sin
            + f.cc * g.cc * self.cos2
            + f.cs * g.cs * self.sin2
            + (f.cc * g.cs + f.cs * g.cc) * self.sincos
    }
}

/// The tip compliance (on Fx, Fy, M at angle `b`; m/N, m/(N m), rad/(N m)
/// blocks) of the arc from angle `a` to `b` (rad, b > a) of a ring of
/// `radius` R (m), held at `a`: bending stiffness EI (N m²), axial EA (N).
pub fn arc_compliance(
    bending_stiffness: f64,
    axial_stiffness: f64,
    radius: f64,
    a: f64,
    b: f64,
) -> Matrix3<f64> {
    let tip = [radius * b.cos(), radius * b.sin()];
    let bending = [
        Trig {
            c0: -tip[1],
            cc: 0.0,
            cs: radius,
        },
        Trig {
            c0: tip[0],
            cc: -radius,
            cs: 0.0,
        },
        Trig {
            c0: 1.0,
            cc: 0.0,
            cs: 0.0,
        },
    ];
    let axial = [
        Trig {
            c0: 0.0,
            cc: 0.0,
            cs: -1.0,
        },
        Trig {
            c0: 0.0,
            cc: 1.0,
            cs: 0.0,
        },
        Trig {
            c0: 0.0,
            cc: 0.0,
            cs: 0.0,
        },
    ];
    let moments = Moments::over(a, b);
    Matrix3::from_fn(|p, q| {
        radius
            * (moments.product(bending[p], bending[q]) / bending_stiffness
                + moments.product(axial[p], axial[q]) / axial_stiffness)
    })
}

/// The arc's stiffness C⁻¹ ([`arc_compliance`]); `None` where it is
/// singular.
pub fn arc_stiffness(
    bending_stiffness: f64,
    axial_stiffness: f64,
    radius: f64,
    a: f64,
    b: f64,
) -> Option<Matrix3<f64>> {
    let c = arc_compliance(bending_stiffness, axial_stiffness, radius, a, b);
    let k = c.try_inverse()?;
    k.iter()
        .all(|v| v.is_finite())
        .then(|| (k + k.transpose()) * 0.5)
}

/// The arc's stiffness on its deformations relative to its chord,
/// (ū, θ̄_a, θ̄_b): the chord's stretch (m) and each end's rotation from the
/// chord's (rad), as a co-rotational element has them
/// ([`crate::fe::corotational_with`]); N/m, N/rad, N m/rad blocks. From the
/// held-root tip stiffness K ([`arc_stiffness`]), K_l = Sᵀ K S, where S
/// gives the tip's displacement relative to the held root for each unit
/// deformation: (c, s, 0) for ū, (r_y, −r_x, −1) for θ̄_a (the root turning
/// under a still chord), (0, 0, 1) for θ̄_b; r = (L c, L s) the chord.
pub fn arc_local_stiffness(
    bending_stiffness: f64,
    axial_stiffness: f64,
    radius: f64,
    a: f64,
    b: f64,
) -> Option<Matrix3<f64>> {
    let k = arc_stiffness(bending_stiffness, axial_stiffness, radius, a, b)?;
    let r = [radius * (b.cos() - a.cos()), radius * (b.sin() - a.sin())];
    let l = r[0].hypot(r[1]);
    let s = Matrix3::new(r[0] / l, r[1], 0.0, r[1] / l, -r[0], 0.0, 0.0, -1.0, 1.0);
    let kl = s.transpose() * k * s;
    Some((kl + kl.transpose()) * 0.5)
}

/// The arc's consistent mass on its two end nodes (x, y, φ of the node at
/// `a`, then of the node at `b`; kg, kg m, kg m²), from the static shapes of
/// a mesh of straight beams of `section` along it ([`ArcMesh`]).
pub fn arc_mass(section: &Section, radius: f64, a: f64, b: f64) -> Result<[[f64; 6]; 6]> {
    ArcMesh::new(section, radius, a, b)?.condensed_mass()
}

/// Spans (rad) within which two arcs meshed alike share one consistent
/// mass, rotated: the mass changes by about its own size per radian of
/// span, so sharing it moves it by under 10⁻¹² of itself.
const SAME_SPAN: f64 = 1e-12;

/// [`arc_mass`] of each arc from `a` to `b` in `arcs`, each span's mass
/// found once (for spans meshed with the same number of beams): the arc
/// from `a` is the arc from 0 of the same span turned by `a` about the
/// ring's centre, M = Tᵀ M₀ T with T = [`end_pair_rotation`]`([a; 2])`. A ring
/// whose nodes repeat by symmetry has a few spans among its arcs. With
/// them, the mesh of the longest span (from 0), whose clamped modes are the
/// lowest of the arcs' (a shorter clamped arc lies within it). Refuses no
/// arcs.
pub fn arc_masses(
    section: &Section,
    radius: f64,
    arcs: &[(f64, f64)],
) -> Result<(Vec<[[f64; 6]; 6]>, ArcMesh)> {
    let mut spans: Vec<(f64, ArcMesh, [[f64; 6]; 6])> = Vec::new();
    let mut out = Vec::with_capacity(arcs.len());
    for &(a, b) in arcs {
        let span = b - a;
        let alike =
            |s: f64| (s - span).abs() <= SAME_SPAN && mesh_elements(s) == mesh_elements(span);
        let from_zero = match spans.iter().find(|(s, _, _)| alike(*s)) {
            Some((_, _, m)) => *m,
            None => {
                let mesh = ArcMesh::new(section, radius, 0.0, span)?;
                let m = mesh.condensed_mass()?;
                spans.push((span, mesh, m));
                m
            }
        };
        let t = end_pair_rotation([a; 2]);
        let m = t.transpose() * SMatrix::<f64, 6, 6>::from_fn(|r, c| from_zero[r][c]) * t;
        out.push(std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])));
    }
    let longest = spans
        .into_iter()
        .max_by(|p, q| p.0.total_cmp(&q.0))
        .map(|(_, mesh, _)| mesh)
        .ok_or_else(|| Error::invalid("ring", 0, "has no arcs"))?;
    Ok((out, longest))
}

/// The ring nodes' angles (rad, ascending from the actuator's upper point
/// at π/2, within [π/2, π/2 + 2π)): the `attachments` (any angles; those
/// within `same` rad of another merge) and extra nodes splitting every gap
/// evenly into `pieces(gap)` arcs ([`super::arc_pieces`]).
pub fn ring_node_angles(
    attachments: &[f64],
    same: f64,
    mut pieces: impl FnMut(f64) -> Result<usize>,
) -> Result<Vec<f64>> {
    let start = PI / 2.0;
    let mut fixed: Vec<f64> = attachments
        .iter()
        .map(|&a| start + (a - start).rem_euclid(2.0 * PI))
        .map(|a| {
            if a - start > 2.0 * PI - same {
                start
            } else {
                a
            }
        })
        .collect();
    fixed.push(start);
    fixed.sort_by(f64::total_cmp);
    fixed.dedup_by(|a, b| (*a - *b).abs() < same);
    let mut angles = Vec::new();
    for (i, &a) in fixed.iter().enumerate() {
        let b = fixed.get(i + 1).copied().unwrap_or(start + 2.0 * PI);
        let count = pieces(b - a)?.max(1);
        angles.extend((0..count).map(|k| a + (b - a) * k as f64 / count as f64));
    }
    Ok(angles)
}

/// The ring's arcs between its nodes at `angles` (ascending, one turn):
/// (first node, second node, start angle, end angle), rad; the last arc
/// closes the turn back to node 0.
pub fn ring_arcs(angles: &[f64]) -> impl Iterator<Item = (usize, usize, f64, f64)> + '_ {
    let n = angles.len();
    (0..n).map(move |i| {
        let j = (i + 1) % n;
        let b = if j == 0 {
            angles[0] + 2.0 * PI
        } else {
            angles[j]
        };
        (i, j, angles[i], b)
    })
}

/// The stiffness of the ring on all its nodes at `angles` (ascending, one
/// turn), assembled from its arcs linearised at rest: 3N square on
/// (dx, dy, dφ) of every node (N/m, N/rad, N m/rad). Singular, with the
/// three rigid motions of the plane as its null space. `None` where an arc's
/// compliance is singular.
pub fn ring_condensed_stiffness(
    bending_stiffness: f64,
    axial_stiffness: f64,
    radius: f64,
    angles: &[f64],
) -> Option<DMatrix<f64>> {
    let n = angles.len();
    let mut out = DMatrix::zeros(3 * n, 3 * n);
    for (i, j, a, b) in ring_arcs(angles) {
        let k = arc_stiffness(bending_stiffness, axial_stiffness, radius, a, b)?;
        // d = u_j − u_i − θ_i × (p_j − p_i), θ_j − θ_i.
        let r = [radius * (b.cos() - a.cos()), radius * (b.sin() - a.sin())];
        let mut t = DMatrix::<f64>::zeros(3, 3 * n);
        for c in 0..3 {
            t[(c, 3 * j + c)] += 1.0;
            t[(c, 3 * i + c)] -= 1.0;
        }
        t[(0, 3 * i + 2)] += r[1];
        t[(1, 3 * i + 2)] -= r[0];
        let kd = DMatrix::from_fn(3, 3, |r, c| k[(r, c)]);
        out += t.transpose() * kd * t;
    }
    Some(out)
}
