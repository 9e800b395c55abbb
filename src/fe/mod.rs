//! Planar beam finite elements: the co-rotational Euler–Bernoulli beam
//! (Crisfield 1991, ch. 7; Battini 2002; docs/model.md §7), a frame model of
//! nodes and beams, its linear modes and a load-stepped Newton solve of large
//! static deflections.
//!
//! Each node has (u, v, θ): displacement from its initial position (m) and
//! rotation (rad, not wrapped, so a beam may roll up past π).

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Matrix3, SMatrix, SVector, Vector3};

use crate::error::{Error, Result};

mod condense;
mod eigen;
mod inp;
mod mesh;
mod sparse;
mod transient;

pub use condense::{Condensed, condense};
pub use eigen::lowest_modes;
pub use inp::{FREQUENCY_MODES, InpDeck, SUBDIVISION, to_inp};
pub use mesh::{BeamRole, DisplacedBeam, FeModel, MeshDensity, WingNodes, mesh, node_translation};
pub use sparse::{Factor, Sparsity, SymmetricMatrix};
pub use transient::{FeDynamics, FeLoad, FeTransient};

type Vec6 = SVector<f64, 6>;
type Mat6 = SMatrix<f64, 6, 6>;

/// A beam's section and material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Axial stiffness EA, N.
    pub axial_stiffness: f64,
    /// Bending stiffness EI, N m².
    pub bending_stiffness: f64,
    /// Mass per length ρA, kg/m.
    pub line_density: f64,
}

/// A two-node beam between nodes `a` and `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Beam {
    /// First node.
    pub a: usize,
    /// Second node.
    pub b: usize,
    /// Section.
    pub section: Section,
}

/// Wraps an angle to (−π, π].
fn wrap(a: f64) -> f64 {
    if a > -std::f64::consts::PI && a <= std::f64::consts::PI {
        return a;
    }
    let w =
        (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
    if w <= -std::f64::consts::PI {
        w + 2.0 * std::f64::consts::PI
    } else {
        w
    }
}

/// The co-rotational element's internal force f_int = Bᵀ [N, M̄₁, M̄₂] and
/// tangent K_t = Bᵀ K_l B + z zᵀ N/l + (r zᵀ + z rᵀ)(M̄₁ + M̄₂)/l² for the
/// initial end points `x0` (m) and the element displacements
/// `u` = (u₁, v₁, θ₁, u₂, v₂, θ₂):
/// chord l, angle β; ū = (l² − L₀²)/(l + L₀); θ̄ᵢ = θᵢ + β₀ − β (wrapped);
/// N = EA ū/L₀, M̄₁ = (2EI/L₀)(2θ̄₁ + θ̄₂), M̄₂ = (2EI/L₀)(θ̄₁ + 2θ̄₂);
/// r = [−c, −s, 0, c, s, 0], z = [s, −c, 0, −s, c, 0]; B rows r,
/// −z/l + e₃, −z/l + e₆.
pub fn corotational(section: &Section, x0: [[f64; 2]; 2], u: &Vec6) -> (Vec6, Mat6) {
    corotational_with(&LocalLaw::Linear(local_stiffness(section, x0)), x0, u)
}

/// The Euler–Bernoulli beam's stiffness on its deformations (ū, θ̄₁, θ̄₂):
/// diag(EA/L₀) and (2EI/L₀) [2 1; 1 2] (N/m, N m/rad).
pub fn local_stiffness(section: &Section, x0: [[f64; 2]; 2]) -> Matrix3<f64> {
    let l0 = (x0[1][0] - x0[0][0]).hypot(x0[1][1] - x0[0][1]);
    let (ea, ei) = (section.axial_stiffness, section.bending_stiffness);
    Matrix3::new(
        ea / l0,
        0.0,
        0.0,
        0.0,
        4.0 * ei / l0,
        2.0 * ei / l0,
        0.0,
        2.0 * ei / l0,
        4.0 * ei / l0,
    )
}

/// How a two-node part's forces in its co-rotated frame, [N, M̄₁, M̄₂]
/// (N, N m), follow from its deformations ε = (ū, θ̄₁, θ̄₂) (m, rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LocalLaw {
    /// Linear: [N, M̄₁, M̄₂] = K_l ε, strain energy ½ εᵀ K_l ε (a beam, or a
    /// curved arc condensed onto its two ends). N/m, N/rad, N m/rad.
    Linear(Matrix3<f64>),
    /// Crisfield's shallow-arch beam (Crisfield 1991, §7.3): the axial
    /// strain of the chord plus the bow of the cubic deflection,
    /// ε = ū/L₀ + (2θ̄₁² − θ̄₁θ̄₂ + 2θ̄₂²)/30, and strain energy
    /// ½ EA L₀ ε² + (EI/L₀)(2θ̄₁² + 2θ̄₁θ̄₂ + 2θ̄₂²). The same stiffness as the
    /// linear beam at rest; under large end rotations the bow shortens the
    /// chord as the elastica does, and an axial force stiffens or softens
    /// bending by the beam-column's geometric stiffness (N L₀/30 [4 −1; −1 4]).
    /// One element of it follows the elastica within 0.5 % up to a 30° tip
    /// rotation, where the linear law is 4 % off (docs/model.md §12).
    ShallowArch {
        /// EA, N.
        axial_stiffness: f64,
        /// EI, N m².
        bending_stiffness: f64,
        /// L₀, m.
        length: f64,
    },
}

impl LocalLaw {
    /// The forces [N, M̄₁, M̄₂] and their derivatives by ε.
    fn forces(&self, e: &Vector3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
        match *self {
            LocalLaw::Linear(kl) => (kl * e, kl),
            LocalLaw::ShallowArch {
                axial_stiffness: ea,
                bending_stiffness: ei,
                length: l0,
            } => {
                let (t1, t2) = (e[1], e[2]);
                let (g1, g2) = ((4.0 * t1 - t2) / 30.0, (4.0 * t2 - t1) / 30.0);
                let n = ea * arch_strain(e, l0);
                let kb = 2.0 * ei / l0;
                let forces = Vector3::new(
                    n,
                    kb * (2.0 * t1 + t2) + n * l0 * g1,
                    kb * (t1 + 2.0 * t2) + n * l0 * g2,
                );
                let nl = n * l0 / 30.0;
                let eal = ea * l0;
                let tangent = Matrix3::new(
                    ea / l0,
                    ea * g1,
                    ea * g2,
                    ea * g1,
                    2.0 * kb + eal * g1 * g1 + 4.0 * nl,
                    kb + eal * g1 * g2 - nl,
                    ea * g2,
                    kb + eal * g1 * g2 - nl,
                    2.0 * kb + eal * g2 * g2 + 4.0 * nl,
                );
                (forces, tangent)
            }
        }
    }

    /// For the shallow-arch law with its axial force N (N) given rather than
    /// taken from ε: the forces [N, M̄₁, M̄₂], their derivatives by ε at that
    /// N, the elongation's gradient a = ∂(L₀ ε)/∂ε = [1, L₀ g₁, L₀ g₂] (with
    /// g₁ = (4θ̄₁ − θ̄₂)/30, g₂ = (4θ̄₂ − θ̄₁)/30), the elongation L₀ ε (m) and
    /// EA/L₀ (N/m). The law's own tangent is the derivative at N fixed plus
    /// (EA/L₀) a aᵀ. `None` for a linear law.
    fn forces_at_axial(
        &self,
        e: &Vector3<f64>,
        n: f64,
    ) -> Option<AxialSplit<Vector3<f64>, Matrix3<f64>>> {
        let LocalLaw::ShallowArch {
            axial_stiffness: ea,
            bending_stiffness: ei,
            length: l0,
        } = *self
        else {
            return None;
        };
        let (t1, t2) = (e[1], e[2]);
        let (g1, g2) = ((4.0 * t1 - t2) / 30.0, (4.0 * t2 - t1) / 30.0);
        let kb = 2.0 * ei / l0;
        let nl = n * l0 / 30.0;
        Some(AxialSplit {
            force: Vector3::new(
                n,
                kb * (2.0 * t1 + t2) + n * l0 * g1,
                kb * (t1 + 2.0 * t2) + n * l0 * g2,
            ),
            tangent: Matrix3::new(
                0.0,
                0.0,
                0.0,
                0.0,
                2.0 * kb + 4.0 * nl,
                kb - nl,
                0.0,
                kb - nl,
                2.0 * kb + 4.0 * nl,
            ),
            gradient: Vector3::new(1.0, l0 * g1, l0 * g2),
            elongation: l0 * arch_strain(e, l0),
            stiffness: ea / l0,
        })
    }

    /// The strain energy at ε, J.
    fn energy(&self, e: &Vector3<f64>) -> f64 {
        match *self {
            LocalLaw::Linear(kl) => 0.5 * e.dot(&(kl * e)),
            LocalLaw::ShallowArch {
                axial_stiffness: ea,
                bending_stiffness: ei,
                length: l0,
            } => {
                let (strain, t1, t2) = (arch_strain(e, l0), e[1], e[2]);
                0.5 * ea * l0 * strain * strain + ei / l0 * 2.0 * (t1 * t1 + t1 * t2 + t2 * t2)
            }
        }
    }
}

/// The shallow-arch axial strain ū/L₀ + (2θ̄₁² − θ̄₁θ̄₂ + 2θ̄₂²)/30 at
/// ε = (ū, θ̄₁, θ̄₂) for the rest length `l0` (m).
fn arch_strain(e: &Vector3<f64>, l0: f64) -> f64 {
    let (ubar, t1, t2) = (e[0], e[1], e[2]);
    ubar / l0 + (2.0 * t1 * t1 - t1 * t2 + 2.0 * t2 * t2) / 30.0
}

/// [`corotational`] for any part between two nodes whose forces in its
/// chord's frame follow `law`: with [N, M̄₁, M̄₂] and their derivatives D
/// by ε from the law, f_int = Bᵀ [N, M̄₁, M̄₂] and
/// K_t = Bᵀ D B + z zᵀ N/l + (r zᵀ + z rᵀ)(M̄₁ + M̄₂)/l².
pub fn corotational_with(law: &LocalLaw, x0: [[f64; 2]; 2], u: &Vec6) -> (Vec6, Mat6) {
    let d = deformation(x0, u);
    let (forces, dl) = law.forces(&Vector3::new(d.ubar, d.t1, d.t2));
    let (n, m1, m2) = (forces[0], forces[1], forces[2]);
    let (r, z, b) = strain_rows(&d);
    let f = b.transpose() * forces;
    let l = d.l;
    let k = b.transpose() * dl * b
        + z * z.transpose() * (n / l)
        + (r * z.transpose() + z * r.transpose()) * ((m1 + m2) / (l * l));
    (f, k)
}

/// A beam connector's forces with its axial force N given, for a mixed
/// (two-field) Newton iteration that carries N as an unknown of its own
/// (docs/model.md §5): the elongation e = L₀ ε and N = (EA/L₀) e are then
/// met only at convergence. `V` is the force's and the gradient's vector,
/// `M` the tangent's matrix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxialSplit<V, M> {
    /// The internal force with N given (N, N m).
    pub force: V,
    /// Its derivative by the displacements at N fixed (N/m, N/rad, N m/rad).
    pub tangent: M,
    /// The elongation's gradient ∂e/∂u (m/m, m/rad).
    pub gradient: V,
    /// The elongation e = L₀ ε, m.
    pub elongation: f64,
    /// EA/L₀, N/m: N = (EA/L₀) e for the law.
    pub stiffness: f64,
}

/// [`corotational_with`] with the shallow-arch law's axial force `n` (N)
/// given: f_int = Bᵀ [N, M̄₁(N), M̄₂(N)], its derivative at N fixed
/// Bᵀ D_N B + z zᵀ N/l + (r zᵀ + z rᵀ)(M̄₁ + M̄₂)/l², the elongation's
/// gradient Bᵀ a and the elongation. With n = (EA/L₀) e the force is
/// [`corotational_with`]'s and its tangent is the derivative at N fixed plus
/// (EA/L₀) (Bᵀ a)(Bᵀ a)ᵀ. `None` for a linear law.
pub fn corotational_at_axial(
    law: &LocalLaw,
    x0: [[f64; 2]; 2],
    u: &Vec6,
    n: f64,
) -> Option<AxialSplit<Vec6, Mat6>> {
    let d = deformation(x0, u);
    let local = law.forces_at_axial(&Vector3::new(d.ubar, d.t1, d.t2), n)?;
    let (m1, m2) = (local.force[1], local.force[2]);
    let (r, z, b) = strain_rows(&d);
    let l = d.l;
    Some(AxialSplit {
        force: b.transpose() * local.force,
        tangent: b.transpose() * local.tangent * b
            + z * z.transpose() * (n / l)
            + (r * z.transpose() + z * r.transpose()) * ((m1 + m2) / (l * l)),
        gradient: b.transpose() * local.gradient,
        elongation: local.elongation,
        stiffness: local.stiffness,
    })
}

/// [`corotational_at_axial`]'s internal force, elongation (m) and EA/L₀
/// (N/m) alone, without the tangent: for residuals.
pub fn corotational_force_at_axial(
    law: &LocalLaw,
    x0: [[f64; 2]; 2],
    u: &Vec6,
    n: f64,
) -> Option<(Vec6, f64, f64)> {
    let d = deformation(x0, u);
    let local = law.forces_at_axial(&Vector3::new(d.ubar, d.t1, d.t2), n)?;
    let (_, _, b) = strain_rows(&d);
    Some((
        b.transpose() * local.force,
        local.elongation,
        local.stiffness,
    ))
}

/// [`corotational_with`]'s internal force alone, f_int = Bᵀ [N, M̄₁, M̄₂],
/// without the tangent: for residuals and stresses.
pub fn corotational_force(law: &LocalLaw, x0: [[f64; 2]; 2], u: &Vec6) -> Vec6 {
    let d = deformation(x0, u);
    let (forces, _) = law.forces(&Vector3::new(d.ubar, d.t1, d.t2));
    let (_, _, b) = strain_rows(&d);
    b.transpose() * forces
}

/// The co-rotated frame's rows: r = ∂l/∂u, z (the chord's normal, ∂β l)
/// and B = ∂ε/∂u = [r; e₃ − z/l; e₆ − z/l].
fn strain_rows(d: &Deformation) -> (Vec6, Vec6, SMatrix<f64, 3, 6>) {
    let (l, c, s) = (d.l, d.c, d.s);
    let r = Vec6::from([-c, -s, 0.0, c, s, 0.0]);
    let z = Vec6::from([s, -c, 0.0, -s, c, 0.0]);
    let mut b = SMatrix::<f64, 3, 6>::zeros();
    b.set_row(0, &r.transpose());
    let mut row1 = -z / l;
    row1[2] += 1.0;
    let mut row2 = -z / l;
    row2[5] += 1.0;
    b.set_row(1, &row1.transpose());
    b.set_row(2, &row2.transpose());
    (r, z, b)
}

/// The strain energy of [`corotational_with`]'s part, J.
pub fn corotational_energy(law: &LocalLaw, x0: [[f64; 2]; 2], u: &Vec6) -> f64 {
    let d = deformation(x0, u);
    law.energy(&Vector3::new(d.ubar, d.t1, d.t2))
}

/// An element's chord and deformations in its co-rotated frame.
struct Deformation {
    /// Current chord length, m.
    l: f64,
    /// Cosine and sine of the current chord's angle.
    c: f64,
    s: f64,
    /// Stretch ū (m) and local end rotations θ̄₁, θ̄₂ (rad).
    ubar: f64,
    t1: f64,
    t2: f64,
}

fn deformation(x0: [[f64; 2]; 2], u: &Vec6) -> Deformation {
    let d0 = [x0[1][0] - x0[0][0], x0[1][1] - x0[0][1]];
    // √(x² + y²) rather than `hypot`: lengths of millimetres come nowhere
    // near over- or underflow, and `hypot` costs several times as much in
    // the transients' residuals.
    let l0 = (d0[0] * d0[0] + d0[1] * d0[1]).sqrt();
    let d = [d0[0] + u[3] - u[0], d0[1] + u[4] - u[1]];
    let l = (d[0] * d[0] + d[1] * d[1]).sqrt();
    // The chord's turn β − β₀ from rest, in [−π, π]: the angle from d₀ to
    // d, one arctangent of their cross and dot products.
    let rigid = (d0[0] * d[1] - d0[1] * d[0]).atan2(d0[0] * d[0] + d0[1] * d[1]);
    Deformation {
        l,
        c: d[0] / l,
        s: d[1] / l,
        ubar: (l * l - l0 * l0) / (l + l0),
        t1: wrap(u[2] - rigid),
        t2: wrap(u[5] - rigid),
    }
}

/// The element's strain energy ½ εᵀ K_l ε, J.
pub fn strain_energy(section: &Section, x0: [[f64; 2]; 2], u: &Vec6) -> f64 {
    corotational_energy(&LocalLaw::Linear(local_stiffness(section, x0)), x0, u)
}

/// Consistent mass of a beam of length `l0` (m) at angle `beta0` (rad):
/// linear axial and cubic transverse interpolation (ρA L/6 [2 1; 1 2];
/// ρA L/420 [156, 22L, 54, −13L; …]) rotated to global axes. Used in the rest
/// configuration for modal analysis.
pub fn consistent_mass(section: &Section, l0: f64, beta0: f64) -> Mat6 {
    let m = section.line_density * l0;
    let l = l0;
    let mut local = Mat6::zeros();
    local[(0, 0)] = m / 3.0;
    local[(3, 3)] = m / 3.0;
    local[(0, 3)] = m / 6.0;
    local[(3, 0)] = m / 6.0;
    let idx = [1, 2, 4, 5];
    let bend = [
        [156.0, 22.0 * l, 54.0, -13.0 * l],
        [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
        [54.0, 13.0 * l, 156.0, -22.0 * l],
        [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
    ];
    for (a, &i) in idx.iter().enumerate() {
        for (b, &j) in idx.iter().enumerate() {
            local[(i, j)] = m / 420.0 * bend[a][b];
        }
    }
    let t = end_pair_rotation([beta0; 2]);
    t.transpose() * local * t
}

/// The rotation of a two-node part's displacements (u, v, θ at each end)
/// from its reference axes (the world's, or its nodes') into axes turned
/// from those by `angles` (rad), one for each end: a part's matrix M in the
/// turned axes is Tᵀ M T in the reference ones.
pub fn end_pair_rotation(angles: [f64; 2]) -> SMatrix<f64, 6, 6> {
    let mut t = Mat6::zeros();
    for (k, angle) in [0, 3].into_iter().zip(angles) {
        let (s, c) = angle.sin_cos();
        t[(k, k)] = c;
        t[(k, k + 1)] = s;
        t[(k + 1, k)] = -s;
        t[(k + 1, k + 1)] = c;
        t[(k + 2, k + 2)] = 1.0;
    }
    t
}

/// A planar frame of beams.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Frame {
    /// Initial node positions, m.
    pub nodes: Vec<[f64; 2]>,
    /// Beams.
    pub beams: Vec<Beam>,
}

impl Frame {
    /// Number of degrees of freedom (3 per node).
    pub fn dof(&self) -> usize {
        3 * self.nodes.len()
    }

    fn element_dofs(beam: &Beam) -> [usize; 6] {
        let (a, b) = (3 * beam.a, 3 * beam.b);
        [a, a + 1, a + 2, b, b + 1, b + 2]
    }

    /// Internal forces and tangent stiffness at displacements `u`, the
    /// tangent on `sparsity` (this frame's, from [`Sparsity::of`]).
    pub fn internal(
        &self,
        u: &DVector<f64>,
        sparsity: &Arc<Sparsity>,
    ) -> (DVector<f64>, SymmetricMatrix) {
        let mut k = SymmetricMatrix::zeros(sparsity);
        let f = self.assemble(u, Some(&mut k));
        (f, k)
    }

    /// Internal forces at displacements `u`, without the tangent.
    pub fn internal_forces(&self, u: &DVector<f64>) -> DVector<f64> {
        self.assemble(u, None)
    }

    /// Each beam's displacements (u, v, θ at both ends), its degrees of
    /// freedom and its initial end points.
    fn elements<'a>(
        &'a self,
        u: &'a DVector<f64>,
    ) -> impl Iterator<Item = (&'a Beam, [usize; 6], Vec6, [[f64; 2]; 2])> + 'a {
        self.beams.iter().map(move |beam| {
            let dofs = Self::element_dofs(beam);
            let ue = Vec6::from_fn(|i, _| u[dofs[i]]);
            (beam, dofs, ue, [self.nodes[beam.a], self.nodes[beam.b]])
        })
    }

    /// The internal forces at `u`, adding the tangent into `tangent` when
    /// given.
    fn assemble(
        &self,
        u: &DVector<f64>,
        mut tangent: Option<&mut SymmetricMatrix>,
    ) -> DVector<f64> {
        let mut f = DVector::zeros(self.dof());
        for (index, (beam, dofs, ue, x0)) in self.elements(u).enumerate() {
            let (fe, ke) = corotational(&beam.section, x0, &ue);
            for i in 0..6 {
                f[dofs[i]] += fe[i];
            }
            if let Some(k) = tangent.as_deref_mut() {
                k.add_beam(index, &ke);
            }
        }
        f
    }

    /// The largest change of any beam's local end rotation θ̄ (rad) from
    /// displacements `from` to `to`. The local rotations are read modulo a
    /// turn, so a step in which one wraps past ±π (a node whipped round
    /// within the step, its strain through the half turn unseen) shows as
    /// a change near 2π.
    pub fn largest_local_turn(&self, from: &DVector<f64>, to: &DVector<f64>) -> f64 {
        self.elements(from)
            .zip(self.elements(to))
            .map(|((_, _, ua, x0), (_, _, ub, _))| {
                let (a, b) = (deformation(x0, &ua), deformation(x0, &ub));
                (b.t1 - a.t1).abs().max((b.t2 - a.t2).abs())
            })
            .fold(0.0, f64::max)
    }

    /// Strain energy at displacements `u`, J.
    pub fn strain_energy(&self, u: &DVector<f64>) -> f64 {
        self.elements(u)
            .map(|(beam, _, ue, x0)| strain_energy(&beam.section, x0, &ue))
            .sum()
    }

    /// Lumped (diagonal) mass: each beam's mass m split half to each end
    /// node's translations, and m L²/24 to each end's rotation (each half
    /// beam about its node). Frame-invariant, so the nonlinear transient
    /// uses it; the modes use the consistent mass.
    pub fn lumped_mass(&self) -> DVector<f64> {
        let mut m = DVector::zeros(self.dof());
        for beam in &self.beams {
            let (pa, pb) = (self.nodes[beam.a], self.nodes[beam.b]);
            let l = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
            let mass = beam.section.line_density * l;
            for node in [beam.a, beam.b] {
                m[3 * node] += 0.5 * mass;
                m[3 * node + 1] += 0.5 * mass;
                m[3 * node + 2] += mass * l * l / 24.0;
            }
        }
        m
    }

    /// Consistent mass matrix in the rest configuration, on `sparsity`
    /// (this frame's, from [`Sparsity::of`]).
    pub fn mass(&self, sparsity: &Arc<Sparsity>) -> SymmetricMatrix {
        let mut m = SymmetricMatrix::zeros(sparsity);
        for (index, beam) in self.beams.iter().enumerate() {
            let (pa, pb) = (self.nodes[beam.a], self.nodes[beam.b]);
            let (dx, dy) = (pb[0] - pa[0], pb[1] - pa[1]);
            m.add_beam(
                index,
                &consistent_mass(&beam.section, dx.hypot(dy), dy.atan2(dx)),
            );
        }
        m
    }

    /// The stiffness and consistent mass about the rest configuration, on
    /// this frame's sparsity, with `point_masses` (node, kg) added on the
    /// nodes' translations and `springs` (node, N/m) from the nodes to the
    /// ground along x and y.
    pub fn rest_matrices(
        &self,
        point_masses: &[(usize, f64)],
        springs: &[(usize, f64)],
    ) -> Result<RestMatrices> {
        let sparsity = Sparsity::of(self)?;
        let (_, mut stiffness) = self.internal(&DVector::zeros(self.dof()), &sparsity);
        let mut mass = self.mass(&sparsity);
        for &(node, m) in point_masses {
            mass.add_diagonal(3 * node, m);
            mass.add_diagonal(3 * node + 1, m);
        }
        for &(node, k) in springs {
            stiffness.add_diagonal(3 * node, k);
            stiffness.add_diagonal(3 * node + 1, k);
        }
        Ok(RestMatrices { stiffness, mass })
    }

    /// The `count` lowest natural frequencies (Hz, ascending) about the rest
    /// configuration with the degrees of freedom in `fixed` held at zero.
    pub fn frequencies(&self, fixed: &[usize], count: usize) -> Result<Vec<f64>> {
        let RestMatrices {
            stiffness: mut k,
            mass: mut m,
        } = self.rest_matrices(&[], &[])?;
        let held = held(self.dof(), fixed);
        k.hold(&held, 1.0);
        m.hold(&held, 0.0);
        let (lambda, _) = lowest_modes(&k, &m, &held, count)?;
        Ok(lambda.iter().map(|&l| hertz(l)).collect())
    }

    /// Static equilibrium f_int(u) = λ f_ext for λ rising to 1 in `steps`
    /// load steps, Newton's method in each; `fixed` degrees of freedom held
    /// at zero. The external load is dead (it keeps its direction). Newton
    /// stops when the largest increment is below 10⁻¹¹ of the frame's size.
    pub fn solve_static(
        &self,
        external: &DVector<f64>,
        fixed: &[usize],
        steps: usize,
    ) -> Result<DVector<f64>> {
        let sparsity = Sparsity::of(self)?;
        let held = held(self.dof(), fixed);
        let mut u = DVector::zeros(self.dof());
        let length_scale = self
            .nodes
            .iter()
            .flat_map(|p| p.iter())
            .fold(0.0f64, |a, b| a.max(b.abs()))
            .max(1e-3);
        for step in 1..=steps.max(1) {
            let load = external * (step as f64 / steps.max(1) as f64);
            let mut converged = false;
            for _ in 0..50 {
                let (f, k) = self.internal(&u, &sparsity);
                let du = solve_held(k, &load - f, &held)
                    .map_err(|e| e.in_context(format!("load step {step}")))?;
                u += &du;
                // A displacement norm: axially stiff beams make force
                // residuals meaningless near round-off.
                if du.amax() < 1e-11 * length_scale {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return Err(Error::Solver(format!(
                    "FE static Newton did not converge in load step {step}"
                )));
            }
        }
        Ok(u)
    }
}

/// A frame's stiffness K and mass M about its rest configuration
/// ([`Frame::rest_matrices`]).
#[derive(Debug, Clone)]
pub struct RestMatrices {
    /// Tangent stiffness at rest.
    pub stiffness: SymmetricMatrix,
    /// Consistent mass, point masses included.
    pub mass: SymmetricMatrix,
}

impl RestMatrices {
    /// The `count` lowest modes, free (no degree of freedom held):
    /// frequencies (Hz, ascending) and shapes (columns, unit modal mass).
    pub fn modes(&self, count: usize) -> Result<(Vec<f64>, DMatrix<f64>)> {
        let (lambda, shapes) = lowest_modes(&self.stiffness, &self.mass, &[], count)?;
        Ok((lambda.iter().map(|&l| hertz(l)).collect(), shapes))
    }

    /// The small-deflection static displacements K u = f, the `fixed`
    /// degrees of freedom held at zero.
    pub fn deflection(&self, load: &DVector<f64>, fixed: &[usize]) -> Result<DVector<f64>> {
        solve_held(
            self.stiffness.clone(),
            load.clone(),
            &held(load.len(), fixed),
        )
    }
}

/// Which of `n` degrees of freedom `fixed` lists.
fn held(n: usize, fixed: &[usize]) -> Vec<bool> {
    let mut held = vec![false; n];
    for &d in fixed {
        if let Some(h) = held.get_mut(d) {
            *h = true;
        }
    }
    held
}

/// The solution of K x = b with the `held` degrees of freedom at zero (their
/// rows and columns of K made the identity's, their entries of b zero).
fn solve_held(mut k: SymmetricMatrix, mut b: DVector<f64>, held: &[bool]) -> Result<DVector<f64>> {
    k.hold(held, 1.0);
    for (x, _) in b.iter_mut().zip(held).filter(|(_, h)| **h) {
        *x = 0.0;
    }
    Ok(k.factor()?.solve_vector(&b))
}

/// Frequency (Hz) of the eigenvalue ω² (rad²/s²), 0 for a negative one.
pub(crate) fn hertz(lambda: f64) -> f64 {
    lambda.max(0.0).sqrt() / (2.0 * std::f64::consts::PI)
}

/// A straight cantilever of `elements` beams along +x from the origin,
/// `length` m long.
pub fn straight(length: f64, elements: usize, section: Section) -> Frame {
    let n = elements.max(1);
    Frame {
        nodes: (0..=n)
            .map(|i| [length * i as f64 / n as f64, 0.0])
            .collect(),
        beams: (0..n)
            .map(|i| Beam {
                a: i,
                b: i + 1,
                section,
            })
            .collect(),
    }
}

/// A closed ring of `elements` straight beams on the circle of `radius` m,
/// node 0 at angle 0 (+x), counter-clockwise.
pub fn ring(radius: f64, elements: usize, section: Section) -> Frame {
    let n = elements.max(3);
    Frame {
        nodes: (0..n)
            .map(|i| {
                let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                [radius * a.cos(), radius * a.sin()]
            })
            .collect(),
        beams: (0..n)
            .map(|i| Beam {
                a: i,
                b: (i + 1) % n,
                section,
            })
            .collect(),
    }
}
