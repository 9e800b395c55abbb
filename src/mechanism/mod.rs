//! The general planar mechanism: rigid bodies, revolute joints with torsional
//! springs, linear elastic bushings, a ring super-element, beam connectors,
//! viscous dampers and an actuator force pair. Every design becomes one of these ([`Mechanism::from_design`]); the
//! solver in [`crate::prb`] knows nothing of rings or wings.
//!
//! All positions are world coordinates (m) in the rest configuration; every
//! body's frame is aligned with the world at rest, so a body's angle is its
//! rotation from rest (rad). A joint or element end with `None` for its body
//! is attached to the ground (the fixed world), which the designs never use
//! (they fly free) but the verification cases do.

mod arc_mesh;
mod build;
mod ring;

use serde::Serialize;

pub use crate::design::DriveSignal;

/// A planar rigid body.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Body {
    /// Name for display and for inspection ("R1", "wing 0 segment 2").
    pub name: String,
    /// Mass, kg.
    pub mass: f64,
    /// Moment of inertia about the centre of mass, kg m².
    pub moment_of_inertia: f64,
    /// Centre of mass at rest, m.
    pub centre: [f64; 2],
    /// What the body is in the design.
    pub role: BodyRole,
    /// The two points a member is drawn between at rest (a wing segment, a
    /// strut's rod), m; `None` for bodies drawn otherwise.
    pub ends: Option<[[f64; 2]; 2]>,
}

/// What a body stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyRole {
    /// A ring half (R1 upper, R2 lower) with its share of the actuator.
    RingHalf,
    /// Node `node` of the ring super-element.
    RingNode {
        /// Node index in the super-element.
        node: usize,
    },
    /// Segment `segment` of wing `wing` (root first).
    WingSegment {
        /// Wing index.
        wing: usize,
        /// Segment index from the root.
        segment: usize,
    },
    /// Strut `strut`.
    Strut {
        /// Strut index.
        strut: usize,
    },
    /// Anything else (hand-built mechanisms).
    Other,
}

impl BodyRole {
    /// The wing a wing segment belongs to.
    pub fn wing(self) -> Option<usize> {
        match self {
            BodyRole::WingSegment { wing, .. } => Some(wing),
            _ => None,
        }
    }

    /// The strut a strut's rod stands for.
    pub fn strut(self) -> Option<usize> {
        match self {
            BodyRole::Strut { strut } => Some(strut),
            _ => None,
        }
    }
}

/// The name of the flexure at end `end` (`"from"` or `"to"`) of strut
/// `strut`, as the mechanism names its joint or connector.
pub fn strut_flexure_name(strut: usize, end: &str) -> String {
    format!("strut {strut} {end} flexure")
}

/// The ring's bending limits: peak bending stress from the actuator's
/// stroke.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RingRating {
    /// Diametral stiffness k = EI/R³/(π/4 − 2/π), N/m.
    pub diametral_stiffness: f64,
    /// Mean radius, m.
    pub radius: f64,
    /// Section modulus I/(t/2) = w t²/6, m³.
    pub section_modulus: f64,
    /// Allowed bending stress, Pa.
    pub allowed_stress: f64,
}

impl RingRating {
    /// Peak bending stress (Pa) for a change `stroke` (m) of the loaded
    /// diameter: the force k·stroke gives the moment F R/π at the load points
    /// (Roark, Table 9.2 case 1), σ = M / (I/(t/2)).
    pub fn stress(&self, stroke: f64) -> f64 {
        self.diametral_stiffness * stroke.abs() * self.radius
            / std::f64::consts::PI
            / self.section_modulus
    }
}

/// Bending limits of a flexure hinge, for stress colouring and rotation limits.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlexureRating {
    /// Flexure length l, m.
    pub length: f64,
    /// Flexure thickness t, m.
    pub thickness: f64,
    /// Flexure width w, m.
    pub width: f64,
    /// Modulus used for bending (E or E/(1 − ν²)), Pa.
    pub modulus: f64,
    /// Allowed surface stress, Pa.
    pub allowed_stress: f64,
}

impl FlexureRating {
    /// Surface bending stress σ = E t θ / (2 l) (Pa) at rotation θ (rad)
    /// of a small-length flexural pivot (Howell 2001, §5.2).
    pub fn stress(&self, rotation: f64) -> f64 {
        self.modulus * self.thickness * rotation.abs() / (2.0 * self.length)
    }

    /// Surface bending stress σ = 6 M / (w t²) (Pa) under a bending moment
    /// `moment` (N m): for a pure moment, E t θ / (2 l).
    pub fn stress_from_moment(&self, moment: f64) -> f64 {
        6.0 * moment.abs() / (self.width * self.thickness * self.thickness)
    }

    /// Largest rotation before the allowed stress, θ_max = 2 σ l / (E t), rad.
    pub fn max_rotation(&self) -> f64 {
        2.0 * self.allowed_stress * self.length / (self.modulus * self.thickness)
    }
}

/// A revolute joint between two bodies (or a body and the ground), with a
/// torsional spring on the relative rotation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Joint {
    /// Name ("wing 0 hinge").
    pub name: String,
    /// First body.
    pub body_a: usize,
    /// Second body, `None` for the ground.
    pub body_b: Option<usize>,
    /// Joint position at rest, m.
    pub point: [f64; 2],
    /// Torsional stiffness on φ_a − φ_b, N m/rad (0 for a free pin).
    pub stiffness: f64,
    /// The flexure this joint stands for, if it is one.
    pub flexure: Option<FlexureRating>,
}

/// A linear elastic element between two bodies: energy ½ dᵀ K d, where d is
/// the displacement and rotation of `point` carried by body a relative to the
/// same point carried by body b, expressed in body b's frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Bushing {
    /// Name ("ring").
    pub name: String,
    /// First body.
    pub body_a: usize,
    /// Second body, `None` for the ground.
    pub body_b: Option<usize>,
    /// Reference point at rest, m.
    pub point: [f64; 2],
    /// Stiffness matrix on (dx, dy, dφ): N/m, N/rad, N m/rad blocks.
    pub stiffness: [[f64; 3]; 3],
}

/// A viscous damper from a body point to still air: force −c v.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Damper {
    /// Name ("wing 0 aerodynamic drag").
    pub name: String,
    /// Body.
    pub body: usize,
    /// Attachment point at rest, m.
    pub point: [f64; 2],
    /// Viscous damping coefficient c, N s/m.
    pub coefficient: f64,
    /// Quadratic drag coefficient κ, N s²/m²: the force is
    /// −(c + κ |v|) v at the point's velocity v.
    pub quadratic: f64,
}

/// An equal and opposite force pair along the line through two points:
/// F(t) = F₀ s(2π f t) with s the drive's [`DriveSignal::unit_force`]
/// (sin for the paper's drive), positive pushing the points apart.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ForcePair {
    /// First body.
    pub body_a: usize,
    /// Point on the first body at rest, m.
    pub point_a: [f64; 2],
    /// Second body, `None` for the ground.
    pub body_b: Option<usize>,
    /// Point on the second body at rest, m.
    pub point_b: [f64; 2],
    /// Force amplitude F₀, N.
    pub force_amplitude: f64,
    /// Its waveform.
    pub signal: DriveSignal,
}

/// A node of the ring super-element.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RingNode {
    /// The body standing for the ring's section there.
    pub body: usize,
    /// Its angle on the ring, rad from +x.
    pub angle: f64,
}

/// The ring as a linear super-element on the points where things attach to
/// it ([`ring_node_angles`]): a cycle of arcs between consecutive nodes,
/// each with its closed-form stiffness ([`arc_local_stiffness`]) riding in
/// its chord's co-rotated frame (a floating frame per arc), and its
/// consistent mass on its two nodes ([`arc_mass`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RingElement {
    /// Name ("ring").
    pub name: String,
    /// Its nodes, ascending in angle from the actuator's upper point.
    pub nodes: Vec<RingNode>,
    /// Its arcs: arc i runs from node i to node i + 1 (the last back to
    /// node 0).
    pub arcs: Vec<RingArc>,
    /// The band its nodes were spaced to resolve, Hz: every arc's lowest
    /// clamped mode at or above it, or its arcs at most [`MIN_ARC`] where
    /// the band asked for shorter ones ([`RingElement::resolves`] tells);
    /// 0 where none was asked (a node at every attachment, gaps split to
    /// [`MAX_ARC`] only).
    pub band_hz: f64,
    /// Its longest arc clamped at both its nodes: a shorter clamped arc
    /// lies within it, so its modes are the lowest of all the arcs'.
    #[serde(skip)]
    pub longest_arc: ArcMesh,
}

impl RingElement {
    /// Whether every arc's clamped (fixed-interface) modes lie at or above
    /// `band_hz` (Hz): the arcs' Guyan masses then carry the ring's own
    /// motion through the band.
    pub fn resolves(&self, band_hz: f64) -> bool {
        self.longest_arc
            .modes_above(2.0 * std::f64::consts::PI * band_hz)
    }

    /// Its arcs' lowest fixed-interface mode (its longest arc's, clamped
    /// at both its nodes), Hz: the arcs' Guyan masses are good well below
    /// it.
    pub fn fixed_interface_hz(&self) -> crate::error::Result<f64> {
        self.longest_arc.fundamental_hz()
    }

    /// Each arc with the bodies of its first and second node.
    pub fn arc_bodies(&self) -> impl Iterator<Item = (usize, usize, &RingArc)> {
        let n = self.nodes.len();
        self.arcs
            .iter()
            .enumerate()
            .map(move |(i, arc)| (self.nodes[i].body, self.nodes[(i + 1) % n].body, arc))
    }
}

/// One arc of the ring super-element.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RingArc {
    /// Its stiffness on its deformations relative to its chord (ū, θ̄ at its
    /// first node, θ̄ at its second): N/m, N/rad, N m/rad blocks.
    pub stiffness: [[f64; 3]; 3],
    /// Its consistent mass on (x, y, φ) of its first node, then of its
    /// second (kg, kg m, kg m²), constant in the world's axes.
    pub mass: [[f64; 6]; 6],
}

impl RingArc {
    /// Its law in its chord's co-rotated frame: linear, its
    /// [`RingArc::stiffness`].
    pub fn law(&self) -> crate::fe::LocalLaw {
        crate::fe::LocalLaw::Linear(nalgebra::Matrix3::from_fn(|r, c| self.stiffness[r][c]))
    }
}

/// A flexure as a massless co-rotational beam between a point of one body
/// and a point of another (the beam model's element with the shallow-arch
/// law of [`BeamConnector::law`]); no coordinates of its own.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BeamConnector {
    /// Name ("wing 0 hinge").
    pub name: String,
    /// The body at the beam's first end.
    pub body_a: usize,
    /// First end at rest, m.
    pub point_a: [f64; 2],
    /// The body at the second end, `None` for the ground.
    pub body_b: Option<usize>,
    /// Second end at rest, m.
    pub point_b: [f64; 2],
    /// Axial stiffness EA, N.
    pub axial_stiffness: f64,
    /// Bending stiffness EI, N m².
    pub bending_stiffness: f64,
    /// The flexure it stands for.
    pub flexure: Option<FlexureRating>,
}

impl BeamConnector {
    /// Its law in its co-rotated frame: Crisfield's shallow-arch beam, so
    /// that one element follows the elastica at a flexure's large rotations
    /// ([`crate::fe::LocalLaw::ShallowArch`]).
    pub fn law(&self) -> crate::fe::LocalLaw {
        crate::fe::LocalLaw::ShallowArch {
            axial_stiffness: self.axial_stiffness,
            bending_stiffness: self.bending_stiffness,
            length: (self.point_b[0] - self.point_a[0]).hypot(self.point_b[1] - self.point_a[1]),
        }
    }
}

/// What the analyses report for one wing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WingProbe {
    /// Name ("wing 0").
    pub name: String,
    /// The wing's root body; its rotation relative to `parent` is the
    /// wing-root rotation.
    pub root_body: usize,
    /// The body the wing is mounted on (its ring half or ring node), `None`
    /// for the ground.
    pub parent: Option<usize>,
    /// The body carrying the tip.
    pub tip_body: usize,
    /// Tip position at rest, m.
    pub tip_point: [f64; 2],
}

/// A complete planar mechanism.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mechanism {
    /// Rigid bodies.
    pub bodies: Vec<Body>,
    /// Revolute joints.
    pub joints: Vec<Joint>,
    /// Linear elastic bushings (the two-halves ring).
    pub bushings: Vec<Bushing>,
    /// The ring super-element (the attached-ring model).
    pub ring_element: Option<RingElement>,
    /// Flexures as beam connectors.
    pub connectors: Vec<BeamConnector>,
    /// Viscous dampers to still air.
    pub dampers: Vec<Damper>,
    /// The actuator, if any.
    pub actuator: Option<ForcePair>,
    /// Uniform gravity, m/s² (zero for the designs: free flight).
    pub gravity: [f64; 2],
    /// Wing probes, in the design's wing order.
    pub wings: Vec<WingProbe>,
    /// The design's requested drive frequency, Hz (`None`: the flapping mode).
    pub drive_frequency_hz: Option<f64>,
    /// The ring's bending limits, for a mechanism built from a design.
    pub ring: Option<RingRating>,
}

impl Mechanism {
    /// A mechanism with nothing in it, in free flight without gravity.
    pub fn empty() -> Mechanism {
        Mechanism {
            bodies: Vec::new(),
            joints: Vec::new(),
            bushings: Vec::new(),
            ring_element: None,
            connectors: Vec::new(),
            dampers: Vec::new(),
            actuator: None,
            gravity: [0.0, 0.0],
            wings: Vec::new(),
            drive_frequency_hz: None,
            ring: None,
        }
    }

    /// Number of generalised coordinates (x, y, φ per body).
    pub fn coordinate_count(&self) -> usize {
        3 * self.bodies.len()
    }

    /// Number of constraint equations (two per revolute joint).
    pub fn constraint_count(&self) -> usize {
        2 * self.joints.len()
    }

    /// Total mass, kg: the bodies' and the ring arcs'.
    pub fn total_mass(&self) -> f64 {
        let arcs: f64 = self
            .ring_element
            .iter()
            .flat_map(|r| &r.arcs)
            .map(|a| {
                // A rigid translation along x: 1ᵀ M_xx 1.
                a.mass[0][0] + a.mass[0][3] + a.mass[3][0] + a.mass[3][3]
            })
            .sum();
        self.bodies.iter().map(|b| b.mass).sum::<f64>() + arcs
    }

    /// A copy with no dampers and no actuator force: the conservative system.
    pub fn conservative(&self) -> Mechanism {
        let mut m = self.clone();
        m.dampers.clear();
        if let Some(a) = m.actuator.as_mut() {
            a.force_amplitude = 0.0;
        }
        m
    }
}

pub use arc_mesh::{ArcMesh, MIN_ARC, arc_fixed_interface_hz, arc_pieces};
pub use build::{RING_MODAL_MASS_FRACTION, ring_bushing_stiffness, spar_bending_stiffness};
pub use ring::{
    MAX_ARC, arc_compliance, arc_local_stiffness, arc_mass, arc_masses, arc_stiffness, ring_arcs,
    ring_condensed_stiffness, ring_node_angles,
};
