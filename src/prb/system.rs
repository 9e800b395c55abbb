//! The equations of motion of a [`Mechanism`] in absolute coordinates
//! (Newton–Euler with constraints; Nikravesh, *Computer-Aided Analysis of
//! Mechanical Systems*, ch. 11):
//!
//! M q̈ + Φ_qᵀ λ = Q(q, q̇, t),  Φ(q) = 0,
//!
//! with q = (x, y, φ) of each body's centre of mass, M = diag(m, m, J) constant,
//! Φ the revolute joints' position constraints r_a + A(φ_a) s_a − r_b − A(φ_b) s_b
//! (m), and Q the forces of springs, bushings, dampers, actuator and gravity.

use std::cell::Cell;

use nalgebra::{DMatrix, DVector, SVector};

use crate::fe::{
    LocalLaw, corotational_at_axial, corotational_energy, corotational_force,
    corotational_force_at_axial, corotational_with,
};
use crate::mechanism::Mechanism;

/// A body-fixed point: body index (or ground) and offset from the centre in
/// the body frame, m.
#[derive(Debug, Clone, Copy)]
struct Attach {
    body: Option<usize>,
    /// Body-frame offset (or, for the ground, the world point), m.
    s: [f64; 2],
}

impl Attach {
    /// The ground's origin.
    fn ground() -> Attach {
        Attach {
            body: None,
            s: [0.0, 0.0],
        }
    }

    fn new(mech: &Mechanism, body: Option<usize>, point: [f64; 2]) -> Attach {
        match body.and_then(|b| mech.bodies.get(b).map(|body| (b, body))) {
            Some((b, body)) => Attach {
                body: Some(b),
                s: [point[0] - body.centre[0], point[1] - body.centre[1]],
            },
            None => Attach {
                body: None,
                s: point,
            },
        }
    }

    /// World position and the rotated offset A s (m).
    fn place(&self, p: &Pose) -> ([f64; 2], [f64; 2]) {
        let q = p.q;
        match self.body {
            Some(b) => {
                let (sin, cos) = p.rotation(b);
                let a_s = [
                    cos * self.s[0] - sin * self.s[1],
                    sin * self.s[0] + cos * self.s[1],
                ];
                ([q[3 * b] + a_s[0], q[3 * b + 1] + a_s[1]], a_s)
            }
            None => (self.s, [0.0, 0.0]),
        }
    }

    /// World velocity of the point, m/s.
    fn velocity(&self, p: &Pose, v: &DVector<f64>) -> [f64; 2] {
        match self.body {
            Some(b) => {
                let (_, a_s) = self.place(p);
                let w = v[3 * b + 2];
                [v[3 * b] - w * a_s[1], v[3 * b + 1] + w * a_s[0]]
            }
            None => [0.0, 0.0],
        }
    }

    fn angle(&self, q: &DVector<f64>) -> f64 {
        self.body.map_or(0.0, |b| q[3 * b + 2])
    }
}

/// Bodies whose rotations a [`Pose`] keeps on the stack; larger mechanisms
/// (long PRB wing chains) use the heap.
const INLINE_BODIES: usize = 24;

/// A configuration with each body's (sin φ, cos φ) evaluated once, when
/// first asked for: an evaluation that acts on a few bodies (the dampers'
/// power, a mirror-reduced system's representatives) turns only those. It
/// is built several times per time step, so small mechanisms do not
/// allocate.
struct Pose<'a> {
    q: &'a DVector<f64>,
    /// (sin φ, cos φ) per body, NaN until evaluated.
    inline: [Cell<(f64, f64)>; INLINE_BODIES],
    heap: Vec<Cell<(f64, f64)>>,
}

impl<'a> Pose<'a> {
    fn new(q: &'a DVector<f64>) -> Pose<'a> {
        let bodies = q.len() / 3;
        let unknown = || Cell::new((f64::NAN, f64::NAN));
        let heap = if bodies <= INLINE_BODIES {
            Vec::new()
        } else {
            (0..bodies).map(|_| unknown()).collect()
        };
        Pose {
            q,
            inline: std::array::from_fn(|_| unknown()),
            heap,
        }
    }

    /// (sin φ, cos φ) of body `b`.
    fn rotation(&self, b: usize) -> (f64, f64) {
        let cell = if self.heap.is_empty() {
            &self.inline[b]
        } else {
            &self.heap[b]
        };
        let known = cell.get();
        if known.0.is_nan() {
            let turned = self.q[3 * b + 2].sin_cos();
            cell.set(turned);
            turned
        } else {
            known
        }
    }
}

/// Adds f · (∂x_p/∂q)ᵀ to `out` for a body point p: a force f at p.
fn add_point_force(out: &mut DVector<f64>, att: &Attach, a_s: [f64; 2], f: [f64; 2]) {
    if let Some(b) = att.body {
        out[3 * b] += f[0];
        out[3 * b + 1] += f[1];
        out[3 * b + 2] += a_s[0] * f[1] - a_s[1] * f[0];
    }
}

/// Adds the generalised force of a force and moment `f` = (fx, fy, m) at a
/// body point to `out`.
fn add_end_force(out: &mut DVector<f64>, att: &Attach, a_s: [f64; 2], f: [f64; 3]) {
    if let Some(b) = att.body {
        add_point_force(out, att, a_s, [f[0], f[1]]);
        out[3 * b + 2] += f[2];
    }
}

/// The point Jacobian ∂x_p/∂(x, y, φ) of one body: [[1, 0, −(As)_y], [0, 1, (As)_x]].
fn point_jacobian(a_s: [f64; 2]) -> [[f64; 3]; 2] {
    [[1.0, 0.0, -a_s[1]], [0.0, 1.0, a_s[0]]]
}

/// Adds c Jᵀ J of a body point to the damping matrix.
fn add_point_damping(out: &mut DMatrix<f64>, att: &Attach, a_s: [f64; 2], c: f64) {
    if let Some(b) = att.body {
        let j = point_jacobian(a_s);
        for r in 0..3 {
            for s in 0..3 {
                out[(3 * b + r, 3 * b + s)] += c * (j[0][r] * j[0][s] + j[1][r] * j[1][s]);
            }
        }
    }
}

struct JointEq {
    a: Attach,
    b: Attach,
    stiffness: f64,
}

#[derive(Clone)]
struct BushingEq {
    a: Attach,
    b: Attach,
    k: [[f64; 3]; 3],
    /// How many mirror images it stands for (1 but in a mirror-reduced
    /// system's representatives, [`System::representatives`]).
    weight: f64,
    /// Deformation at rest, zero but for the round-off of the body offsets;
    /// subtracted so that the rest configuration is exactly unloaded.
    rest: [f64; 3],
}

/// A co-rotational element between two body points: a beam connector (a
/// flexure) or a ring arc.
#[derive(Clone)]
struct ConnectorEq {
    a: Attach,
    b: Attach,
    /// How many mirror images it stands for.
    weight: f64,
    /// The element's ends at rest, m.
    x0: [[f64; 2]; 2],
    /// Its forces on (ū, θ̄_a, θ̄_b) in its chord's frame.
    law: LocalLaw,
}

/// A constant block of the mass matrix over six coordinates (a ring arc's
/// consistent mass on its two nodes).
#[derive(Clone)]
struct MassBlock {
    coords: [usize; 6],
    m: [[f64; 6]; 6],
}

#[derive(Clone)]
struct DamperEq {
    at: Attach,
    /// How many mirror images it stands for.
    weight: f64,
    c: f64,
    /// Quadratic drag κ, N s²/m².
    kappa: f64,
}

impl DamperEq {
    /// The damper's coefficient at point velocity `vp`: c + κ |v|, N s/m.
    fn coefficient_at(&self, vp: [f64; 2]) -> f64 {
        self.c + self.kappa * vp[0].hypot(vp[1])
    }
}

#[derive(Clone)]
struct ActuatorEq {
    a: Attach,
    b: Attach,
    /// How many mirror images it stands for.
    weight: f64,
    amplitude: f64,
    signal: crate::mechanism::DriveSignal,
    rest_length: f64,
}

/// A beam connector's elongation e (m) as a row over the coordinates of its
/// two bodies, ∂e/∂q, with its EA/L₀: frozen with the iteration matrix of
/// the transient's mixed Newton iteration, which carries each connector's
/// axial force as an unknown of its own (docs/model.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxialRow {
    /// The coordinates the row spans (x, y, φ of each end's body; a grounded
    /// end's entries are zero).
    coords: [usize; 6],
    /// ∂e/∂q at those coordinates, m/m and m/rad.
    values: [f64; 6],
    /// EA/L₀, N/m.
    stiffness: f64,
    /// How many mirror images of the connector it stands for (1 but in a
    /// mirror-reduced system's representatives; 0 in the default row, which
    /// stands for none).
    weight: f64,
}

impl AxialRow {
    /// ∂e/∂q · `dq`, m.
    pub fn dot(&self, dq: &[f64]) -> f64 {
        self.coords
            .iter()
            .zip(&self.values)
            .map(|(&c, &v)| v * dq[c])
            .sum()
    }

    /// Adds `scale` (∂e/∂q)ᵀ to `out` (a force `scale`, N, along the
    /// elongation).
    pub fn add_to(&self, scale: f64, out: &mut [f64]) {
        for (&c, &v) in self.coords.iter().zip(&self.values) {
            out[c] += scale * v;
        }
    }

    /// EA/L₀, N/m.
    pub fn stiffness(&self) -> f64 {
        self.stiffness
    }

    /// How many mirror images of its connector the row stands for: the
    /// weight of its condensed equation in the residual (1 but in a
    /// mirror-reduced system).
    pub fn weight(&self) -> f64 {
        self.weight
    }
}

/// The beam connectors' axial forces given to an evaluation of the
/// equations rather than taken from their elongations (the transient's mixed
/// Newton iteration). Both slices hold one entry per beam connector
/// ([`System::beam_connectors`]).
pub struct GivenAxial<'a> {
    /// Each beam connector's axial force N, N.
    pub forces: &'a [f64],
    /// Written: each one's (EA/L₀) e(q) − N, N.
    pub mismatch: &'a mut [f64],
}

/// One of a system's force elements, for finding its mirror images
/// ([`super::mirror`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Element {
    Bushing(usize),
    /// A beam connector or a ring arc, by its index among both.
    Connector(usize),
    Damper(usize),
    Actuator,
}

/// An element that can stand for several mirror images of itself.
trait Weighted: Clone {
    fn weight_mut(&mut self) -> &mut f64;
}

macro_rules! weighted {
    ($($element:ty),*) => {
        $(impl Weighted for $element {
            fn weight_mut(&mut self) -> &mut f64 {
                &mut self.weight
            }
        })*
    };
}

weighted!(BushingEq, ConnectorEq, DamperEq, ActuatorEq);

/// Copies of the `items` that `index` picks out of `elements`, each with
/// its weight.
fn weighted_copies<T: Weighted>(
    items: &[T],
    elements: &[(Element, f64)],
    index: impl Fn(Element) -> Option<usize>,
) -> Vec<T> {
    elements
        .iter()
        .filter_map(|&(e, weight)| {
            let mut item = items.get(index(e)?)?.clone();
            *item.weight_mut() = weight;
            Some(item)
        })
        .collect()
}

/// Assembled equations of one mechanism, evaluated at any state.
pub struct System {
    mass: Vec<f64>,
    mass_blocks: Vec<MassBlock>,
    gravity: [f64; 2],
    joints: Vec<JointEq>,
    bushings: Vec<BushingEq>,
    connectors: Vec<ConnectorEq>,
    /// The first `beam_connectors` of `connectors` are the flexures' beams
    /// (shallow-arch law), the rest the ring's arcs.
    beam_connectors: usize,
    dampers: Vec<DamperEq>,
    actuator: Option<ActuatorEq>,
    /// Per wing: its root body, the body it is mounted on, its tip.
    probes: Vec<(usize, Option<usize>, Attach)>,
    rest: DVector<f64>,
}

impl System {
    /// Assembles `mech`.
    pub fn new(mech: &Mechanism) -> System {
        let mass: Vec<f64> = mech
            .bodies
            .iter()
            .flat_map(|b| [b.mass, b.mass, b.moment_of_inertia])
            .collect();
        let rest = super::rest_configuration(mech);
        let joints = mech
            .joints
            .iter()
            .map(|j| JointEq {
                a: Attach::new(mech, Some(j.body_a), j.point),
                b: Attach::new(mech, j.body_b, j.point),
                stiffness: j.stiffness,
            })
            .collect();
        let bushings = mech
            .bushings
            .iter()
            .map(|bu| BushingEq {
                a: Attach::new(mech, Some(bu.body_a), bu.point),
                b: Attach::new(mech, bu.body_b, bu.point),
                weight: 1.0,
                k: bu.stiffness,
                rest: [0.0; 3],
            })
            .collect::<Vec<_>>();
        let beams = mech.connectors.iter().map(|c| ConnectorEq {
            a: Attach::new(mech, Some(c.body_a), c.point_a),
            b: Attach::new(mech, c.body_b, c.point_b),
            weight: 1.0,
            x0: [c.point_a, c.point_b],
            law: c.law(),
        });
        let ring_arcs = || mech.ring_element.iter().flat_map(|ring| ring.arc_bodies());
        let arcs = ring_arcs().map(|(a, b, arc)| {
            let (pa, pb) = (mech.bodies[a].centre, mech.bodies[b].centre);
            ConnectorEq {
                a: Attach::new(mech, Some(a), pa),
                b: Attach::new(mech, Some(b), pb),
                weight: 1.0,
                x0: [pa, pb],
                law: arc.law(),
            }
        });
        let connectors = beams.chain(arcs).collect();
        let beam_connectors = mech.connectors.len();
        let mass_blocks = ring_arcs()
            .map(|(a, b, arc)| MassBlock {
                coords: [3 * a, 3 * a + 1, 3 * a + 2, 3 * b, 3 * b + 1, 3 * b + 2],
                m: arc.mass,
            })
            .collect();
        let dampers = mech
            .dampers
            .iter()
            .map(|d| DamperEq {
                at: Attach::new(mech, Some(d.body), d.point),
                weight: 1.0,
                c: d.coefficient,
                kappa: d.quadratic,
            })
            .collect();
        let actuator = mech.actuator.as_ref().map(|a| ActuatorEq {
            a: Attach::new(mech, Some(a.body_a), a.point_a),
            b: Attach::new(mech, a.body_b, a.point_b),
            weight: 1.0,
            amplitude: a.force_amplitude,
            signal: a.signal,
            rest_length: (a.point_a[0] - a.point_b[0]).hypot(a.point_a[1] - a.point_b[1]),
        });
        let probes = mech
            .wings
            .iter()
            .map(|w| {
                (
                    w.root_body,
                    w.parent,
                    Attach::new(mech, Some(w.tip_body), w.tip_point),
                )
            })
            .collect();
        let mut bushings = bushings;
        for bu in &mut bushings {
            bu.rest = Self::bushing_deformation(bu, &Pose::new(&rest)).0;
        }
        System {
            mass,
            mass_blocks,
            gravity: mech.gravity,
            joints,
            bushings,
            connectors,
            beam_connectors,
            dampers,
            actuator,
            probes,
            rest,
        }
    }

    /// The elimination order of the Newton matrix [·, Φ_qᵀ; Φ_q, 0]
    /// (coordinates first, then two multipliers per joint).
    pub fn newton_order(&self) -> Vec<usize> {
        let joints: Vec<(usize, Option<usize>)> = self
            .joints
            .iter()
            .map(|j| (j.a.body.unwrap_or(0), j.b.body))
            .collect();
        let couplings: Vec<(usize, usize)> = self
            .bushings
            .iter()
            .filter_map(|b| b.a.body.zip(b.b.body))
            .chain(
                self.connectors
                    .iter()
                    .filter_map(|c| c.a.body.zip(c.b.body)),
            )
            .collect();
        super::sparse_lu::block_order(self.mass.len() / 3, &joints, &couplings)
    }

    /// The force elements: bushings, connectors, dampers and the actuator
    /// (not the joints, nor gravity, which acts on every body).
    pub(crate) fn elements(&self) -> Vec<Element> {
        let bushings = (0..self.bushings.len()).map(Element::Bushing);
        let connectors = (0..self.connectors.len()).map(Element::Connector);
        let dampers = (0..self.dampers.len()).map(Element::Damper);
        let actuator = self.actuator.iter().map(|_| Element::Actuator);
        bushings
            .chain(connectors)
            .chain(dampers)
            .chain(actuator)
            .collect()
    }

    /// The bodies an element acts on (`None` for the ground).
    pub(crate) fn element_bodies(&self, element: Element) -> [Option<usize>; 2] {
        match element {
            Element::Bushing(i) => [self.bushings[i].a.body, self.bushings[i].b.body],
            Element::Connector(i) => [self.connectors[i].a.body, self.connectors[i].b.body],
            Element::Damper(i) => [self.dampers[i].at.body, None],
            Element::Actuator => self
                .actuator
                .as_ref()
                .map_or([None, None], |a| [a.a.body, a.b.body]),
        }
    }

    /// One element's generalised forces at (q, q̇, t) (N, N m), into `out`.
    pub(crate) fn element_forces(
        &self,
        element: Element,
        q: &DVector<f64>,
        v: &DVector<f64>,
        (t, drive_hz): (f64, f64),
        out: &mut DVector<f64>,
    ) {
        let pose = Pose::new(q);
        out.fill(0.0);
        match element {
            Element::Bushing(i) => Self::add_bushing_forces(&self.bushings[i], &pose, out),
            Element::Connector(i) => {
                Self::add_connector_forces(&self.connectors[i], &pose, None, out);
            }
            Element::Damper(i) => Self::add_damper_forces(&self.dampers[i], &pose, v, out),
            Element::Actuator => {
                if let Some(act) = &self.actuator {
                    self.add_actuator_forces(act, &pose, t, drive_hz, out);
                }
            }
        }
    }

    /// The system of the bodies of this one, their masses, gravity and
    /// the given elements only, each standing for `weight` mirror images of
    /// itself (the representatives of a mirror-symmetric system; joints are
    /// not carried over). Its forces, tangent, damping and potential energy
    /// are the weighted sums over those elements; what it reports of single
    /// elements (the dampers' power, the actuator's stroke) is not
    /// weighted.
    pub(crate) fn representatives(&self, elements: &[(Element, f64)]) -> System {
        let beams = self.beam_connectors;
        let connectors: Vec<ConnectorEq> = [true, false]
            .iter()
            .flat_map(|&beam| {
                // Beam connectors first, then the ring's arcs.
                weighted_copies(&self.connectors, elements, |e| match e {
                    Element::Connector(i) if (i < beams) == beam => Some(i),
                    _ => None,
                })
            })
            .collect();
        let beam_connectors = elements
            .iter()
            .filter(|(e, _)| matches!(*e, Element::Connector(i) if i < beams))
            .count();
        let bushings = weighted_copies(&self.bushings, elements, |e| match e {
            Element::Bushing(i) => Some(i),
            _ => None,
        });
        let dampers = weighted_copies(&self.dampers, elements, |e| match e {
            Element::Damper(i) => Some(i),
            _ => None,
        });
        let actuator = self.actuator.as_slice();
        let actuator = weighted_copies(actuator, elements, |e| {
            (e == Element::Actuator).then_some(0)
        })
        .pop();
        System {
            mass: self.mass.clone(),
            mass_blocks: self.mass_blocks.clone(),
            gravity: self.gravity,
            joints: Vec::new(),
            bushings,
            connectors,
            beam_connectors,
            dampers,
            actuator,
            probes: self.probes.clone(),
            rest: self.rest.clone(),
        }
    }

    /// Number of beam connectors (flexures), whose axial forces the
    /// transient's mixed Newton iteration carries.
    pub fn beam_connectors(&self) -> usize {
        self.beam_connectors
    }

    /// Each beam connector's axial force (EA/L₀) e(q) at `q`, N, into `out`.
    pub fn axial_forces(&self, q: &DVector<f64>, out: &mut [f64]) {
        let pose = Pose::new(q);
        for (c, n) in self.connectors.iter().zip(out.iter_mut()) {
            let (_, u) = Self::connector_ends(c, &pose);
            *n = corotational_force_at_axial(&c.law, c.x0, &u, 0.0)
                .map_or(0.0, |(_, elongation, stiffness)| stiffness * elongation);
        }
    }

    /// Number of coordinates n.
    pub fn coordinates(&self) -> usize {
        self.mass.len()
    }

    /// Number of constraint equations m.
    pub fn constraints(&self) -> usize {
        2 * self.joints.len()
    }

    /// The rest configuration q₀.
    pub fn rest(&self) -> &DVector<f64> {
        &self.rest
    }

    /// M v: the mass matrix (kg, kg m, kg m²) times `v`, into `out`.
    pub fn mass_times(&self, v: &DVector<f64>, out: &mut DVector<f64>) {
        for (i, (o, m)) in out.iter_mut().zip(&self.mass).enumerate() {
            *o = m * v[i];
        }
        for block in &self.mass_blocks {
            let vb = block.coords.map(|c| v[c]);
            for (&cr, m) in block.coords.iter().zip(&block.m) {
                out[cr] += m.iter().zip(&vb).map(|(m, v)| m * v).sum::<f64>();
            }
        }
    }

    /// Adds `scale` M to the square `out` (n × n or larger, M in its top
    /// left).
    pub fn add_mass<S>(
        &self,
        out: &mut nalgebra::Matrix<f64, nalgebra::Dyn, nalgebra::Dyn, S>,
        scale: f64,
    ) where
        S: nalgebra::StorageMut<f64, nalgebra::Dyn, nalgebra::Dyn>,
    {
        for (i, m) in self.mass.iter().enumerate() {
            out[(i, i)] += scale * m;
        }
        for block in &self.mass_blocks {
            for (r, &cr) in block.coords.iter().enumerate() {
                for (c, &cc) in block.coords.iter().enumerate() {
                    out[(cr, cc)] += scale * block.m[r][c];
                }
            }
        }
    }

    /// The mass matrix M (n × n; kg, kg m, kg m²).
    pub fn mass_matrix(&self) -> DMatrix<f64> {
        let n = self.coordinates();
        let mut m = DMatrix::zeros(n, n);
        self.add_mass(&mut m, 1.0);
        m
    }

    /// Whether anything is attached to the ground (no free-flight rigid modes).
    pub fn is_grounded(&self) -> bool {
        self.is_pinned() || self.bushings.iter().any(|b| b.b.body.is_none())
    }

    /// Whether a joint, a connector or the actuator holds a body to the
    /// ground (not only bushings, whose springs leave the rigid motions as
    /// coordinates).
    pub fn is_pinned(&self) -> bool {
        self.joints.iter().any(|j| j.b.body.is_none())
            || self.connectors.iter().any(|c| c.b.body.is_none())
            || self.actuator.as_ref().is_some_and(|a| a.b.body.is_none())
    }

    /// Φ(q), m.
    pub fn constraint_values(&self, q: &DVector<f64>, out: &mut DVector<f64>) {
        self.constraint_values_at(&Pose::new(q), out);
    }

    fn constraint_values_at(&self, pose: &Pose, out: &mut DVector<f64>) {
        for (i, j) in self.joints.iter().enumerate() {
            let (pa, _) = j.a.place(pose);
            let (pb, _) = j.b.place(pose);
            out[2 * i] = pa[0] - pb[0];
            out[2 * i + 1] = pa[1] - pb[1];
        }
    }

    /// Φ_q(q) (m × n); rows of a joint: ∂x_a/∂q_a − ∂x_b/∂q_b.
    pub fn constraint_jacobian(&self, q: &DVector<f64>, out: &mut DMatrix<f64>) {
        let pose = Pose::new(q);
        out.as_mut_slice().fill(0.0);
        for (i, j) in self.joints.iter().enumerate() {
            for (att, sign) in [(&j.a, 1.0), (&j.b, -1.0)] {
                if let Some(b) = att.body {
                    let (_, a_s) = att.place(&pose);
                    let jac = point_jacobian(a_s);
                    for r in 0..2 {
                        for c in 0..3 {
                            out[(2 * i + r, 3 * b + c)] += sign * jac[r][c];
                        }
                    }
                }
            }
        }
    }

    /// The Newton residual's parts at one configuration, with one evaluation
    /// of the bodies' rotations: `forces` = Q(q, q̇, t) − Φ_qᵀ λ (N, N m) and
    /// `phi` = Φ(q) (m). With `axial`, the beam connectors act with the
    /// axial forces given there, and their mismatch is written there.
    #[allow(clippy::too_many_arguments)]
    pub fn residual_parts(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        lambda: &DVector<f64>,
        t: f64,
        drive_hz: f64,
        axial: Option<GivenAxial>,
        forces: &mut DVector<f64>,
        phi: &mut DVector<f64>,
    ) {
        let pose = Pose::new(q);
        self.forces_at(&pose, v, t, drive_hz, axial, forces);
        // −Φ_qᵀ λ and Φ together, each joint's points placed once.
        for (i, j) in self.joints.iter().enumerate() {
            let f = [-lambda[2 * i], -lambda[2 * i + 1]];
            let (pa, a_s) = j.a.place(&pose);
            let (pb, b_s) = j.b.place(&pose);
            add_point_force(forces, &j.a, a_s, f);
            add_point_force(forces, &j.b, b_s, [-f[0], -f[1]]);
            phi[2 * i] = pa[0] - pb[0];
            phi[2 * i + 1] = pa[1] - pb[1];
        }
    }

    /// Adds `scale` Φ_qᵀ λ to `out`: the joints' constraint forces λ (N),
    /// without forming Φ_q.
    pub fn add_constraint_forces(
        &self,
        q: &DVector<f64>,
        lambda: &DVector<f64>,
        scale: f64,
        out: &mut DVector<f64>,
    ) {
        self.add_constraint_forces_at(&Pose::new(q), lambda, scale, out);
    }

    fn add_constraint_forces_at(
        &self,
        pose: &Pose,
        lambda: &DVector<f64>,
        scale: f64,
        out: &mut DVector<f64>,
    ) {
        for (i, j) in self.joints.iter().enumerate() {
            let f = [scale * lambda[2 * i], scale * lambda[2 * i + 1]];
            let (_, a_s) = j.a.place(pose);
            add_point_force(out, &j.a, a_s, f);
            let (_, b_s) = j.b.place(pose);
            add_point_force(out, &j.b, b_s, [-f[0], -f[1]]);
        }
    }

    /// The velocity-independent part γ of the acceleration constraint
    /// Φ_q q̈ = γ: for a joint, A_a s_a φ̇_a² − A_b s_b φ̇_b² (m/s²).
    pub fn constraint_acceleration_rhs(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        out: &mut DVector<f64>,
    ) {
        let pose = Pose::new(q);
        for (i, j) in self.joints.iter().enumerate() {
            let mut g = [0.0; 2];
            for (att, sign) in [(&j.a, 1.0), (&j.b, -1.0)] {
                if let Some(b) = att.body {
                    let (_, a_s) = att.place(&pose);
                    let w = v[3 * b + 2];
                    g[0] += sign * a_s[0] * w * w;
                    g[1] += sign * a_s[1] * w * w;
                }
            }
            out[2 * i] = g[0];
            out[2 * i + 1] = g[1];
        }
    }

    /// The bushing's deformation d (in body b's frame) and its Jacobian
    /// ∂d/∂(q_a, q_b) (3 × 6).
    fn bushing_deformation(bu: &BushingEq, p: &Pose) -> ([f64; 3], [[f64; 6]; 3]) {
        let q = p.q;
        let (pa, a_s_a) = bu.a.place(p);
        let (pb, _) = bu.b.place(p);
        let phi_b = bu.b.angle(q);
        let (sin, cos) = phi_b.sin_cos();
        let w = [pa[0] - pb[0], pa[1] - pb[1]];
        // d_xy = A_bᵀ w
        let d = [
            cos * w[0] + sin * w[1] - bu.rest[0],
            -sin * w[0] + cos * w[1] - bu.rest[1],
            bu.a.angle(q) - phi_b - bu.rest[2],
        ];
        let mut jac = [[0.0; 6]; 3];
        // ∂/∂r_a = A_bᵀ; ∂/∂φ_a = A_bᵀ (A_a' s_a) with A_a' s_a = (−(As)_y, (As)_x)
        let da = [-a_s_a[1], a_s_a[0]];
        jac[0][0] = cos;
        jac[0][1] = sin;
        jac[1][0] = -sin;
        jac[1][1] = cos;
        jac[0][2] = cos * da[0] + sin * da[1];
        jac[1][2] = -sin * da[0] + cos * da[1];
        jac[2][2] = 1.0;
        if bu.b.body.is_some() {
            // ∂/∂r_b = −A_bᵀ; ∂/∂φ_b = −E (d_xy + s_b), E = [[0, −1], [1, 0]]
            jac[0][3] = -cos;
            jac[0][4] = -sin;
            jac[1][3] = sin;
            jac[1][4] = -cos;
            let u = [d[0] + bu.rest[0] + bu.b.s[0], d[1] + bu.rest[1] + bu.b.s[1]];
            jac[0][5] = u[1];
            jac[1][5] = -u[0];
            jac[2][5] = -1.0;
        }
        (d, jac)
    }

    /// The bushing's geometric stiffness Σ_r (K d)_r ∇²d_r. With
    /// w = r_a + A_a s_a − r_b and the world force F = A_b (K d)_xy, the
    /// energy's force part is F·w, whose second derivatives are
    /// F·(−A_a s_a) on φ_a φ_a, −F·w on φ_b φ_b, F·(A_a s_a) on φ_a φ_b and
    /// ±(E F) on φ_b r_a, φ_b r_b (E the quarter turn).
    fn add_bushing_geometric_stiffness(
        bu: &BushingEq,
        pose: &Pose,
        d: [f64; 3],
        stiffness: &mut DMatrix<f64>,
    ) {
        let g: [f64; 2] =
            std::array::from_fn(|r| bu.weight * (0..3).map(|c| bu.k[r][c] * d[c]).sum::<f64>());
        let Some(b) = bu.b.body else {
            // Body b is the ground: A_b = I and only φ_a φ_a remains.
            if let Some(a) = bu.a.body {
                let (_, a_s) = bu.a.place(pose);
                stiffness[(3 * a + 2, 3 * a + 2)] -= g[0] * a_s[0] + g[1] * a_s[1];
            }
            return;
        };
        let Some(a) = bu.a.body else { return };
        let (sin, cos) = pose.rotation(b);
        let f = [cos * g[0] - sin * g[1], sin * g[0] + cos * g[1]];
        let ef = [-f[1], f[0]];
        let (pa, a_s) = bu.a.place(pose);
        let q = pose.q;
        let w = [pa[0] - q[3 * b], pa[1] - q[3 * b + 1]];
        let (fa, fb) = (3 * a + 2, 3 * b + 2);
        let fas = f[0] * a_s[0] + f[1] * a_s[1];
        stiffness[(fa, fa)] -= fas;
        stiffness[(fb, fb)] -= f[0] * w[0] + f[1] * w[1];
        stiffness[(fa, fb)] += fas;
        stiffness[(fb, fa)] += fas;
        for k in 0..2 {
            stiffness[(fb, 3 * a + k)] += ef[k];
            stiffness[(3 * a + k, fb)] += ef[k];
            stiffness[(fb, 3 * b + k)] -= ef[k];
            stiffness[(3 * b + k, fb)] -= ef[k];
        }
    }

    fn bushing_columns(bu: &BushingEq) -> [Option<usize>; 6] {
        let mut cols = [None; 6];
        for (k, att) in [&bu.a, &bu.b].iter().enumerate() {
            if let Some(b) = att.body {
                for c in 0..3 {
                    cols[3 * k + c] = Some(3 * b + c);
                }
            }
        }
        cols
    }

    /// The actuator force F(t) = F₀ s(2π f t), N (its waveform's s).
    pub fn actuator_force(&self, t: f64, frequency_hz: f64) -> f64 {
        self.actuator.as_ref().map_or(0.0, |a| {
            a.amplitude
                * a.signal
                    .unit_force(2.0 * std::f64::consts::PI * frequency_hz * t)
        })
    }

    /// The generalised force of a unit actuator force pair, (∂s/∂q)ᵀ, where s
    /// is the distance between the actuator points; its dot product with q̇ is
    /// the stroke rate ṡ (m/s).
    pub fn actuator_vector(&self, q: &DVector<f64>, out: &mut DVector<f64>) {
        let pose = Pose::new(q);
        out.as_mut_slice().fill(0.0);
        let Some(act) = &self.actuator else {
            return;
        };
        let (pa, a_s_a) = act.a.place(&pose);
        let (pb, a_s_b) = act.b.place(&pose);
        let (dx, dy) = (pa[0] - pb[0], pa[1] - pb[1]);
        let len = dx.hypot(dy);
        if len <= 0.0 {
            return;
        }
        let u = [dx / len, dy / len];
        add_point_force(out, &act.a, a_s_a, u);
        add_point_force(out, &act.b, a_s_b, [-u[0], -u[1]]);
    }

    /// Actuator stroke: change of the distance between its points from rest, m.
    pub fn stroke(&self, q: &DVector<f64>) -> f64 {
        let pose = Pose::new(q);
        self.actuator.as_ref().map_or(0.0, |act| {
            let (pa, _) = act.a.place(&pose);
            let (pb, _) = act.b.place(&pose);
            (pa[0] - pb[0]).hypot(pa[1] - pb[1]) - act.rest_length
        })
    }

    /// Relative rotation φ_a − φ_b of joint `joint` (rad).
    pub fn joint_rotation(&self, q: &DVector<f64>, joint: usize) -> f64 {
        self.joints
            .get(joint)
            .map_or(0.0, |j| j.a.angle(q) - j.b.angle(q))
    }

    /// Rotation of each joint (rad), in joint order.
    pub fn joint_rotations(&self, q: &DVector<f64>) -> Vec<f64> {
        (0..self.joints.len())
            .map(|j| self.joint_rotation(q, j))
            .collect()
    }

    /// Wing-root rotation of wing `wing` (rad): its root body's rotation
    /// relative to the body it is mounted on; 0 where there is no such wing.
    pub fn wing_root_rotation(&self, q: &DVector<f64>, wing: usize) -> f64 {
        let angle = |b: Option<usize>| b.map_or(0.0, |b| q[3 * b + 2]);
        self.probes
            .get(wing)
            .map_or(0.0, |&(root, parent, _)| angle(Some(root)) - angle(parent))
    }

    /// Tip position of wing `wing` (m).
    pub fn wing_tip(&self, q: &DVector<f64>, wing: usize) -> Option<[f64; 2]> {
        let pose = Pose::new(q);
        self.probes.get(wing).map(|(_, _, tip)| tip.place(&pose).0)
    }

    /// Row selecting the wing-root rotation (φ_a − φ_b) from q.
    pub fn wing_root_row(&self, wing: usize) -> DVector<f64> {
        let mut row = DVector::zeros(self.coordinates());
        if let Some(&(root, parent, _)) = self.probes.get(wing) {
            row[3 * root + 2] += 1.0;
            if let Some(b) = parent {
                row[3 * b + 2] -= 1.0;
            }
        }
        row
    }

    /// Rows (x, y) of the tip-point Jacobian of wing `wing` at q.
    pub fn wing_tip_rows(&self, q: &DVector<f64>, wing: usize) -> [DVector<f64>; 2] {
        match self.probes.get(wing) {
            Some((_, _, tip)) => self.point_rows(q, tip),
            None => self.point_rows(q, &Attach::ground()),
        }
    }

    /// Rows (x, y) of the point Jacobian of damper `damper` at q (zero rows
    /// for a damper it does not have).
    pub fn damper_rows(&self, q: &DVector<f64>, damper: usize) -> [DVector<f64>; 2] {
        match self.dampers.get(damper) {
            Some(d) => self.point_rows(q, &d.at),
            None => self.point_rows(q, &Attach::ground()),
        }
    }

    /// The viscous coefficient of each damper, N s/m.
    pub fn damper_coefficients(&self) -> Vec<f64> {
        self.dampers.iter().map(|d| d.c).collect()
    }

    /// The quadratic drag coefficient κ of each damper, N s²/m².
    pub fn damper_quadratic_coefficients(&self) -> Vec<f64> {
        self.dampers.iter().map(|d| d.kappa).collect()
    }

    fn point_rows(&self, q: &DVector<f64>, at: &Attach) -> [DVector<f64>; 2] {
        let pose = Pose::new(q);
        let mut rows = [
            DVector::zeros(self.coordinates()),
            DVector::zeros(self.coordinates()),
        ];
        if let Some(b) = at.body {
            let (_, a_s) = at.place(&pose);
            let jac = point_jacobian(a_s);
            for r in 0..2 {
                for c in 0..3 {
                    rows[r][3 * b + c] = jac[r][c];
                }
            }
        }
        rows
    }

    /// Potential energy V(q) of springs, bushings and gravity, J (each
    /// element's times its weight).
    pub fn potential_energy(&self, q: &DVector<f64>) -> f64 {
        let pose = Pose::new(q);
        let mut e = 0.0;
        for j in &self.joints {
            let rel = j.a.angle(q) - j.b.angle(q);
            e += 0.5 * j.stiffness * rel * rel;
        }
        for bu in &self.bushings {
            let (d, _) = Self::bushing_deformation(bu, &pose);
            for r in 0..3 {
                for c in 0..3 {
                    e += bu.weight * (0.5 * d[r] * bu.k[r][c] * d[c]);
                }
            }
        }
        for c in &self.connectors {
            let (_, u) = Self::connector_ends(c, &pose);
            e += c.weight * corotational_energy(&c.law, c.x0, &u);
        }
        let g = self.gravity_forces();
        e - g.dot(&(q - &self.rest))
    }

    /// The generalised forces of gravity, M times the gravity field on every
    /// translation (N); constant.
    fn gravity_forces(&self) -> DVector<f64> {
        let n = self.coordinates();
        let field = DVector::from_fn(n, |i, _| match i % 3 {
            0 => self.gravity[0],
            1 => self.gravity[1],
            _ => 0.0,
        });
        let mut out = DVector::zeros(n);
        if self.gravity != [0.0, 0.0] {
            self.mass_times(&field, &mut out);
        }
        out
    }

    /// A connector's end displacements (u, v, θ at each end; m, rad) from
    /// rest, and the rotated end offsets A s (m) of its two bodies.
    fn connector_ends(c: &ConnectorEq, pose: &Pose) -> ([[f64; 2]; 2], SVector<f64, 6>) {
        let q = pose.q;
        let (pa, a_s) = c.a.place(pose);
        let (pb, b_s) = c.b.place(pose);
        let u = SVector::<f64, 6>::from([
            pa[0] - c.x0[0][0],
            pa[1] - c.x0[0][1],
            c.a.angle(q),
            pb[0] - c.x0[1][0],
            pb[1] - c.x0[1][1],
            c.b.angle(q),
        ]);
        ([a_s, b_s], u)
    }

    /// A connector's elongation gradient `g` over its end displacements
    /// (u, v, θ at each end) as a row over its bodies' coordinates: each
    /// end's φ entry is g_θ − (As)_y g_u + (As)_x g_v.
    fn axial_row(
        c: &ConnectorEq,
        offsets: [[f64; 2]; 2],
        g: &SVector<f64, 6>,
        stiffness: f64,
    ) -> AxialRow {
        let mut row = AxialRow {
            stiffness,
            weight: c.weight,
            ..AxialRow::default()
        };
        for (e, (att, s)) in [(&c.a, offsets[0]), (&c.b, offsets[1])]
            .into_iter()
            .enumerate()
        {
            if let Some(b) = att.body {
                let (gu, gv, gt) = (g[3 * e], g[3 * e + 1], g[3 * e + 2]);
                row.coords[3 * e..3 * e + 3].copy_from_slice(&[3 * b, 3 * b + 1, 3 * b + 2]);
                row.values[3 * e..3 * e + 3].copy_from_slice(&[gu, gv, gt - s[1] * gu + s[0] * gv]);
            }
        }
        row
    }

    /// Kinetic energy ½ q̇ᵀ M q̇, J.
    pub fn kinetic_energy(&self, v: &DVector<f64>) -> f64 {
        let mut mv = DVector::zeros(v.len());
        self.mass_times(v, &mut mv);
        0.5 * mv.dot(v)
    }

    /// Power dissipated by the dampers, Σ (c + κ |v_p|) |v_p|², W.
    pub fn dissipated_power(&self, q: &DVector<f64>, v: &DVector<f64>) -> f64 {
        let pose = Pose::new(q);
        self.dampers
            .iter()
            .map(|d| {
                let vp = d.at.velocity(&pose, v);
                d.coefficient_at(vp) * (vp[0] * vp[0] + vp[1] * vp[1])
            })
            .sum()
    }

    /// Generalised forces Q(q, q̇, t) (N, N m): springs, bushings, dampers,
    /// actuator at `drive_hz`, gravity.
    pub fn forces(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        t: f64,
        drive_hz: f64,
        out: &mut DVector<f64>,
    ) {
        self.forces_at(&Pose::new(q), v, t, drive_hz, None, out);
    }

    fn forces_at(
        &self,
        pose: &Pose,
        v: &DVector<f64>,
        t: f64,
        drive_hz: f64,
        mut axial: Option<GivenAxial>,
        out: &mut DVector<f64>,
    ) {
        debug_assert!(axial.as_ref().is_none_or(|a| {
            a.forces.len() >= self.beam_connectors && a.mismatch.len() >= self.beam_connectors
        }));
        let q = pose.q;
        out.as_mut_slice().fill(0.0);
        for j in &self.joints {
            let torque = j.stiffness * (j.a.angle(q) - j.b.angle(q));
            if let Some(b) = j.a.body {
                out[3 * b + 2] -= torque;
            }
            if let Some(b) = j.b.body {
                out[3 * b + 2] += torque;
            }
        }
        for bu in &self.bushings {
            Self::add_bushing_forces(bu, pose, out);
        }
        for (i, c) in self.connectors.iter().enumerate() {
            let given = axial
                .as_mut()
                .filter(|_| i < self.beam_connectors)
                .map(|given| (given.forces[i], &mut given.mismatch[i]));
            Self::add_connector_forces(c, pose, given, out);
        }
        for d in &self.dampers {
            Self::add_damper_forces(d, pose, v, out);
        }
        if let Some(act) = &self.actuator {
            self.add_actuator_forces(act, pose, t, drive_hz, out);
        }
        if self.gravity != [0.0, 0.0] {
            *out += self.gravity_forces();
        }
    }

    /// Adds a bushing's generalised forces (times its weight) to `out`.
    fn add_bushing_forces(bu: &BushingEq, pose: &Pose, out: &mut DVector<f64>) {
        let (d, jac) = Self::bushing_deformation(bu, pose);
        let kd: [f64; 3] = std::array::from_fn(|r| (0..3).map(|c| bu.k[r][c] * d[c]).sum());
        for (k, col) in Self::bushing_columns(bu).iter().enumerate() {
            if let Some(col) = col {
                out[*col] -= bu.weight * (0..3).map(|r| jac[r][k] * kd[r]).sum::<f64>();
            }
        }
    }

    /// Adds a connector's generalised forces (times its weight) to `out`;
    /// with `given` = (N, mismatch), it acts with the axial force N (N) and
    /// its (EA/L₀) e − N is written into the mismatch.
    fn add_connector_forces(
        c: &ConnectorEq,
        pose: &Pose,
        given: Option<(f64, &mut f64)>,
        out: &mut DVector<f64>,
    ) {
        let ([a_s, b_s], u) = Self::connector_ends(c, pose);
        let split = given.and_then(|(axial, mismatch)| {
            let (f, elongation, stiffness) = corotational_force_at_axial(&c.law, c.x0, &u, axial)?;
            *mismatch = stiffness * elongation - axial;
            Some(f)
        });
        let f = split.unwrap_or_else(|| corotational_force(&c.law, c.x0, &u));
        let w = -c.weight;
        add_end_force(out, &c.a, a_s, [w * f[0], w * f[1], w * f[2]]);
        add_end_force(out, &c.b, b_s, [w * f[3], w * f[4], w * f[5]]);
    }

    /// Adds a damper's generalised forces (times its weight) to `out`.
    fn add_damper_forces(d: &DamperEq, pose: &Pose, v: &DVector<f64>, out: &mut DVector<f64>) {
        let vp = d.at.velocity(pose, v);
        let (_, a_s) = d.at.place(pose);
        let c = d.weight * d.coefficient_at(vp);
        add_point_force(out, &d.at, a_s, [-c * vp[0], -c * vp[1]]);
    }

    /// Adds the actuator's generalised forces at `t` (s; times its weight)
    /// to `out`.
    fn add_actuator_forces(
        &self,
        act: &ActuatorEq,
        pose: &Pose,
        t: f64,
        drive_hz: f64,
        out: &mut DVector<f64>,
    ) {
        let f = act.weight * self.actuator_force(t, drive_hz);
        if f != 0.0 {
            let (pa, a_s_a) = act.a.place(pose);
            let (pb, a_s_b) = act.b.place(pose);
            let (dx, dy) = (pa[0] - pb[0], pa[1] - pb[1]);
            let len = dx.hypot(dy);
            if len > 0.0 {
                let u = [f * dx / len, f * dy / len];
                add_point_force(out, &act.a, a_s_a, u);
                add_point_force(out, &act.b, a_s_b, [-u[0], -u[1]]);
            }
        }
    }

    /// Tangent stiffness K_t = −∂Q/∂q + ∂(Φ_qᵀ λ)/∂q and damping C = −∂Q/∂q̇
    /// at rest velocity (a quadratic damper's κ adds nothing there).
    ///
    /// Springs, bushings and beam connectors are exact: a bushing contributes
    /// Jᵀ K J and its geometric stiffness (the ring's internal forces on the
    /// turning offsets of its arcs). The constraint term of a joint
    /// adds −λ·(A_a s_a) on φ_a φ_a and +λ·(A_b s_b) on φ_b φ_b. Dampers give
    /// c Jᵀ J; the actuator's follower dependence on q is left out.
    pub fn tangent(
        &self,
        q: &DVector<f64>,
        lambda: &DVector<f64>,
        stiffness: &mut DMatrix<f64>,
        damping: &mut DMatrix<f64>,
    ) {
        self.tangent_at(q, lambda, None, stiffness, damping);
    }

    /// [`System::tangent`] for the transient's mixed Newton iteration: the
    /// beam connectors' geometric stiffness from the axial forces `axial`
    /// (N) rather than from their elongations, and each one's elongation row
    /// written into `rows`. Their stiffness is (EA/L₀) (∂e/∂q)ᵀ ∂e/∂q plus
    /// the derivative at N fixed; with `axial` the elongations' forces it is
    /// [`System::tangent`]. `axial` and `rows` hold one entry per beam
    /// connector.
    pub fn tangent_at_axial(
        &self,
        q: &DVector<f64>,
        lambda: &DVector<f64>,
        axial: &[f64],
        rows: &mut [AxialRow],
        stiffness: &mut DMatrix<f64>,
        damping: &mut DMatrix<f64>,
    ) {
        self.tangent_at(q, lambda, Some((axial, rows)), stiffness, damping);
    }

    fn tangent_at(
        &self,
        q: &DVector<f64>,
        lambda: &DVector<f64>,
        mut axial: Option<(&[f64], &mut [AxialRow])>,
        stiffness: &mut DMatrix<f64>,
        damping: &mut DMatrix<f64>,
    ) {
        debug_assert!(axial.as_ref().is_none_or(|(forces, rows)| {
            forces.len() >= self.beam_connectors && rows.len() >= self.beam_connectors
        }));
        let pose = Pose::new(q);
        stiffness.as_mut_slice().fill(0.0);
        damping.as_mut_slice().fill(0.0);
        for (i, j) in self.joints.iter().enumerate() {
            let ids = [j.a.body, j.b.body];
            let signs = [1.0, -1.0];
            for (r, br) in ids.iter().enumerate() {
                for (c, bc) in ids.iter().enumerate() {
                    if let (Some(br), Some(bc)) = (br, bc) {
                        stiffness[(3 * br + 2, 3 * bc + 2)] += j.stiffness * signs[r] * signs[c];
                    }
                }
            }
            let l = [lambda[2 * i], lambda[2 * i + 1]];
            for (att, sign) in [(&j.a, 1.0), (&j.b, -1.0)] {
                if let Some(b) = att.body {
                    let (_, a_s) = att.place(&pose);
                    stiffness[(3 * b + 2, 3 * b + 2)] -= sign * (l[0] * a_s[0] + l[1] * a_s[1]);
                }
            }
        }
        for bu in &self.bushings {
            let (d, jac) = Self::bushing_deformation(bu, &pose);
            Self::add_bushing_geometric_stiffness(bu, &pose, d, stiffness);
            let cols = Self::bushing_columns(bu);
            for (a, ca) in cols.iter().enumerate() {
                let Some(ca) = ca else { continue };
                for (b, cb) in cols.iter().enumerate() {
                    let Some(cb) = cb else { continue };
                    let mut s = 0.0;
                    for r in 0..3 {
                        for c in 0..3 {
                            s += jac[r][a] * bu.k[r][c] * jac[c][b];
                        }
                    }
                    stiffness[(*ca, *cb)] += bu.weight * s;
                }
            }
        }
        for (i, c) in self.connectors.iter().enumerate() {
            let ([a_s, b_s], u) = Self::connector_ends(c, &pose);
            let given = axial.as_mut().filter(|_| i < self.beam_connectors);
            let split = given.and_then(|(forces, rows)| {
                let split = corotational_at_axial(&c.law, c.x0, &u, forces[i])?;
                rows[i] = Self::axial_row(c, [a_s, b_s], &split.gradient, split.stiffness);
                let g = split.gradient;
                Some((
                    split.force,
                    split.tangent + g * g.transpose() * split.stiffness,
                ))
            });
            let (f, k) = split.unwrap_or_else(|| corotational_with(&c.law, c.x0, &u));
            let (f, mut k) = (f * c.weight, k * c.weight);
            // From the element's end coordinates (u, v, θ) to its bodies'
            // (x, y, φ): K ← Jᵀ K J with each end's J = [[1, 0, −(As)_y],
            // [0, 1, (As)_x], [0, 0, 1]], which only mixes into the φ
            // column and row: φ's = θ's − (As)_y u's + (As)_x v's.
            let ends = [(c.a.body, a_s), (c.b.body, b_s)];
            for (e, (_, s)) in ends.iter().enumerate() {
                let (u, v, phi) = (3 * e, 3 * e + 1, 3 * e + 2);
                for r in 0..6 {
                    k[(r, phi)] += -s[1] * k[(r, u)] + s[0] * k[(r, v)];
                }
                for col in 0..6 {
                    k[(phi, col)] += -s[1] * k[(u, col)] + s[0] * k[(v, col)];
                }
            }
            for (ea, &(ba, sa)) in ends.iter().enumerate() {
                let Some(ba) = ba else { continue };
                for (eb, &(bb, _)) in ends.iter().enumerate() {
                    let Some(bb) = bb else { continue };
                    for col in 0..3 {
                        for r in 0..3 {
                            stiffness[(3 * ba + r, 3 * bb + col)] += k[(3 * ea + r, 3 * eb + col)];
                        }
                    }
                }
                // The offset's turn: ∂²(A s)/∂φ² = −A s.
                let fa = [f[3 * ea], f[3 * ea + 1]];
                stiffness[(3 * ba + 2, 3 * ba + 2)] -= fa[0] * sa[0] + fa[1] * sa[1];
            }
        }
        for d in &self.dampers {
            let (_, a_s) = d.at.place(&pose);
            add_point_damping(damping, &d.at, a_s, d.weight * d.c);
        }
    }
}
