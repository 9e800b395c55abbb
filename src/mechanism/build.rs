//! From a [`Design`] to its pseudo-rigid-body [`Mechanism`] (the paper, §4.5).

use std::f64::consts::PI;

use nalgebra::Matrix3;

use super::arc_mesh::arc_pieces;
use super::ring::{MAX_ARC, arc_local_stiffness, arc_masses, ring_arcs, ring_node_angles};
use super::{
    BeamConnector, Body, BodyRole, Bushing, Damper, FlexureRating, ForcePair, Joint, Mechanism,
    RingArc, RingElement, RingNode, RingRating, WingProbe, strut_flexure_name,
};
use crate::design::{Design, FlexureHinge, FlexureModel, PrbModel, StrutEnd, WingRoot};
use crate::error::{Error, Result};
use crate::fe::Section;

/// Attachments closer along the ring than this many ring thicknesses share
/// one ring node (each at its own point on it). An arc that short is not a
/// thin curved beam but a solid block, and as an element its axial mode
/// (some 10 MHz) would swamp the mechanism's modes in round-off.
const SAME_NODE_THICKNESSES: f64 = 1.0;

/// Share of the ring's mass lumped on each of R1 and R2: 0.29715.
///
/// The paper lumps the ring's mass in R1 and R2 with an unstated
/// interpolation. This lumping gives the diameter coordinate the ring's modal
/// mass m_Δ = m/2 = 0.14857 m_ring, so that Roark's diametral stiffness
/// k = 6.7214 EI/R³ and the two lumps reproduce Hoppe's n = 2 frequency
/// ω₂ = (6/√5) √(EI/(ρA R⁴)) exactly: 2k/m = ω₂² gives
/// m = 2 / ((π/4 − 2/π) · (36/5) · 2π) m_ring = 10 / (72π (π/4 − 2/π)) m_ring.
/// The rest of the ring's mass sits near the nodes of that mode and is left
/// out; the actuator's mass, which the paper notes dominates, is lumped in
/// full.
pub const RING_MODAL_MASS_FRACTION: f64 = 10.0 / (72.0 * PI * (PI / 4.0 - 2.0 / PI));

/// The ring's stiffness as a bushing at its top point (0, R), carried by R1,
/// relative to its bottom half R2 (N/m, N/rad, N m/rad blocks on dx, dy, dφ).
///
/// Castigliano on the two semicircular arcs from bottom to top (thin ring,
/// bending only): an arc loaded at the top by (Fx, Fy, M) has the moment
/// M(ψ) = M − R(1 − cos ψ) Fx ∓ R sin ψ Fy, giving the compliance
/// C = (R/EI) [[3π/2 R², ±2R², −πR], [±2R², π/2 R², ∓2R], [−πR, ∓2R, π]];
/// the two arcs act in parallel, K = C_right⁻¹ + C_left⁻¹. Its yy entry is
/// Roark's diametral stiffness 1/(π/4 − 2/π) · EI/R³ (Roark, Table 9.2 case 1).
pub fn ring_bushing_stiffness(bending_stiffness: f64, radius: f64) -> Option<[[f64; 3]; 3]> {
    let r = radius;
    let arc = |s: f64| {
        Matrix3::new(
            1.5 * PI * r * r,
            s * 2.0 * r * r,
            -PI * r,
            s * 2.0 * r * r,
            0.5 * PI * r * r,
            -s * 2.0 * r,
            -PI * r,
            -s * 2.0 * r,
            PI,
        ) * (r / bending_stiffness)
    };
    let k = arc(1.0).try_inverse()? + arc(-1.0).try_inverse()?;
    Some([
        [k[(0, 0)], k[(0, 1)], k[(0, 2)]],
        [k[(1, 0)], k[(1, 1)], k[(1, 2)]],
        [k[(2, 0)], k[(2, 1)], k[(2, 2)]],
    ])
}

/// Torsional stiffness K = E w t³ / (12 l) of a small-length flexural pivot
/// (Howell & Midha 1994), N m/rad, with its rating.
fn flexure(h: &FlexureHinge, plane_strain: bool) -> (f64, FlexureRating) {
    let modulus = h.bending_modulus(plane_strain);
    let k = modulus * h.width * h.thickness.powi(3) / (12.0 * h.length);
    (
        k,
        FlexureRating {
            length: h.length,
            thickness: h.thickness,
            width: h.width,
            modulus,
            allowed_stress: h.material.yield_strength,
        },
    )
}

/// How a wing's first segment is held by a joint.
struct RootJoint {
    /// Parent body, `None` for the ground.
    parent: Option<usize>,
    /// Joint position at rest, m.
    point: [f64; 2],
    /// Torsional stiffness, N m/rad.
    stiffness: f64,
    /// The flexure it stands for, if any.
    rating: Option<FlexureRating>,
    /// Joint name after "wing i ".
    name: &'static str,
}

/// Where a wing is mounted and how its first segment is held.
struct WingMount {
    /// The ring point the wing's span is measured from, m.
    root: [f64; 2],
    /// Direction along x, ±1.
    dir: f64,
    /// Where the rigid wing starts along the span, m (past its flexure in
    /// the attached-ring model).
    start: f64,
    /// The body it is mounted on, for its root rotation.
    parent: Option<usize>,
    /// The joint holding its first segment, if a joint does.
    joint: Option<RootJoint>,
}

/// Mass per unit span of a wing (spar plus membrane), kg/m.
fn wing_line_density(design: &Design) -> f64 {
    let w = &design.wing;
    w.spar.material.density * PI * w.spar.diameter.powi(2) / 4.0
        + w.membrane.material.density * w.membrane.thickness * w.chord
}

/// Bending stiffness EI of the wing spar, N m².
pub fn spar_bending_stiffness(design: &Design) -> f64 {
    let d = design.wing.spar.diameter;
    design.wing.spar.material.youngs_modulus * PI * d.powi(4) / 64.0
}

/// Stiffness of a clamped root, 2EI/h: the first half-segment of beam between
/// the clamp and the first segment's midpoint.
fn clamp_stiffness(design: &Design) -> f64 {
    2.0 * spar_bending_stiffness(design) * f64::from(design.wing.segments) / design.wing.span
}

struct WingBodies {
    /// Body index of each segment, root first.
    segments: Vec<usize>,
    /// Where the first segment starts along the span, m.
    start: f64,
    /// Segment length, m.
    segment_length: f64,
}

impl WingBodies {
    /// The segment carrying the point `position` (m) along the span
    /// (validation keeps a strut end past the wing's flexure, where the
    /// first segment starts).
    fn segment_at(&self, position: f64) -> usize {
        let k = ((position - self.start) / self.segment_length).max(0.0) as usize;
        self.segments[k.min(self.segments.len() - 1)]
    }
}

fn add(p: [f64; 2], d: [f64; 2]) -> [f64; 2] {
    [p[0] + d[0], p[1] + d[1]]
}

/// The point a fraction `f` of the way from `a` to `b`.
fn lerp(a: [f64; 2], b: [f64; 2], f: f64) -> [f64; 2] {
    [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
}

/// A flexure's beam section: EA and EI with the bending modulus, as the beam
/// model's flexures (N, N m²).
fn flexure_section(h: &FlexureHinge, plane_strain: bool) -> Section {
    let e = h.bending_modulus(plane_strain);
    Section {
        axial_stiffness: e * h.width * h.thickness,
        bending_stiffness: e * h.width * h.thickness.powi(3) / 12.0,
        line_density: h.material.density * h.width * h.thickness,
    }
}

/// Hangs `m` from the design's test rig (nothing in free flight): at each
/// of its points on the ring, on the body `body_at` names there, a spring
/// of `suspension.stiffness` to the ground along x and y (none in rotation:
/// the wire holds a point) and the mass `suspension.mass`, which moves the
/// body's centre of mass and adds its moment of inertia.
fn add_suspension(
    m: &mut Mechanism,
    design: &Design,
    body_at: impl Fn(f64) -> Result<usize>,
) -> Result<()> {
    let rig = &design.suspension;
    for (i, &angle) in rig.held_points().iter().enumerate() {
        let body = body_at(angle)?;
        let point = design.ring_point(angle);
        if let Some(b) = m.bodies.get_mut(body) {
            add_point_mass(b, point, rig.mass);
        }
        if rig.stiffness > 0.0 {
            let k = rig.stiffness;
            m.bushings.push(Bushing {
                name: format!("suspension {i}"),
                body_a: body,
                body_b: None,
                point,
                stiffness: [[k, 0.0, 0.0], [0.0, k, 0.0], [0.0, 0.0, 0.0]],
            });
        }
    }
    Ok(())
}

/// Adds a point mass `mass` (kg) at `point` (m) to `body`: the centre of
/// mass moves to the weighted mean and the moment of inertia about it
/// gains both parts' parallel-axis terms.
fn add_point_mass(body: &mut Body, point: [f64; 2], mass: f64) {
    let total = body.mass + mass;
    if mass <= 0.0 || total <= 0.0 {
        return;
    }
    let centre = [
        (body.mass * body.centre[0] + mass * point[0]) / total,
        (body.mass * body.centre[1] + mass * point[1]) / total,
    ];
    let squared = |a: [f64; 2]| (a[0] - centre[0]).powi(2) + (a[1] - centre[1]).powi(2);
    body.moment_of_inertia += body.mass * squared(body.centre) + mass * squared(point);
    body.mass = total;
    body.centre = centre;
}

fn ring_rating(design: &Design) -> RingRating {
    let ring = &design.ring;
    let ei = ring.material.youngs_modulus * ring.width * ring.thickness.powi(3) / 12.0;
    RingRating {
        diametral_stiffness: ei / ring.radius.powi(3) / (PI / 4.0 - 2.0 / PI),
        radius: ring.radius,
        section_modulus: ring.width * ring.thickness.powi(2) / 6.0,
        allowed_stress: ring.material.yield_strength,
    }
}

impl Mechanism {
    /// Adds wing `i` of `design` as a chain of `wing.segments` rigid segments
    /// from `mount.start` along the span to the tip at `wing.span` from the
    /// ring point, its drag damper and its probe.
    fn add_wing(&mut self, design: &Design, i: usize, mount: WingMount) -> WingBodies {
        let w = &design.wing;
        let n = w.segments as usize;
        let start = mount.start.min(w.span);
        let h = (w.span - start) / n as f64;
        let line_density = wing_line_density(design);
        let spar_ei = spar_bending_stiffness(design);
        let along = |s: f64| add(mount.root, [mount.dir * s, 0.0]);
        let mut segments = Vec::with_capacity(n);
        for k in 0..n {
            let (s0, s1) = (start + k as f64 * h, start + (k + 1) as f64 * h);
            self.bodies.push(Body {
                name: if n == 1 {
                    format!("wing {i}")
                } else {
                    format!("wing {i} segment {k}")
                },
                mass: line_density * h,
                moment_of_inertia: line_density * h.powi(3) / 12.0,
                centre: along(0.5 * (s0 + s1)),
                role: BodyRole::WingSegment {
                    wing: i,
                    segment: k,
                },
                ends: Some([along(s0), along(s1)]),
            });
            let body = self.bodies.len() - 1;
            if k > 0 {
                self.joints.push(Joint {
                    name: format!("wing {i} spar joint {k}"),
                    body_a: body,
                    body_b: Some(body - 1),
                    point: along(s0),
                    stiffness: spar_ei / h,
                    flexure: None,
                });
            }
            segments.push(body);
        }
        if let Some(j) = mount.joint {
            self.joints.push(Joint {
                name: format!("wing {i} {}", j.name),
                body_a: segments[0],
                body_b: j.parent,
                point: j.point,
                stiffness: j.stiffness,
                flexure: j.rating,
            });
        }
        let cp = (w.centre_of_pressure_fraction * w.span).max(start);
        let cp_segment = (((cp - start) / h) as usize).min(n - 1);
        let (coefficient, quadratic) = design.wing_drag(cp);
        self.dampers.push(Damper {
            name: format!("wing {i} aerodynamic drag"),
            body: segments[cp_segment],
            point: along(cp),
            coefficient,
            quadratic,
        });
        self.wings.push(WingProbe {
            name: format!("wing {i}"),
            root_body: segments[0],
            parent: mount.parent,
            tip_body: segments[n - 1],
            tip_point: along(w.span),
        });
        WingBodies {
            segments,
            start,
            segment_length: h,
        }
    }

    /// The design's wing section alone as a cantilever: `wing.segments`
    /// rigid segments along +x from a clamp at the origin (the ground), with
    /// the same joint stiffnesses as a clamped wing of the design. For
    /// checking the PRB discretisation against the cantilever's
    /// frequencies.
    pub fn clamped_wing(design: &Design) -> Result<Mechanism> {
        design.validate()?;
        let mut m = Mechanism::empty();
        let mount = WingMount {
            root: [0.0, 0.0],
            dir: 1.0,
            start: 0.0,
            parent: None,
            joint: Some(RootJoint {
                parent: None,
                point: [0.0, 0.0],
                stiffness: clamp_stiffness(design),
                rating: None,
                name: "root clamp",
            }),
        };
        m.add_wing(design, 0, mount);
        Ok(m)
    }

    /// Builds the pseudo-rigid-body mechanism of `design` after validating
    /// it, in the model its options name: the attached ring
    /// ([`PrbModel::Attached`], the default) or the paper's two halves
    /// ([`PrbModel::TwoHalves`]).
    ///
    /// The attached ring gets a node at every attachment and no more than
    /// [`MAX_ARC`] requires; [`Mechanism::from_design_resolving`] spaces its
    /// nodes for a band of frequencies.
    pub fn from_design(design: &Design) -> Result<Mechanism> {
        Mechanism::from_design_resolving(design, 0.0)
    }

    /// [`Mechanism::from_design`] with the attached ring's nodes spaced so
    /// that every arc's lowest clamped mode lies at or above `band_hz` (Hz):
    /// its Guyan masses then carry the ring's own motion up to the band. The
    /// paper's two halves have no arcs and ignore it.
    pub fn from_design_resolving(design: &Design, band_hz: f64) -> Result<Mechanism> {
        design.validate()?;
        match design.options.prb_model {
            PrbModel::Attached => attached(design, band_hz),
            PrbModel::TwoHalves => two_halves(design),
        }
    }
}

/// The paper's model (§4.5).
///
/// - R1 (upper half) and R2 (lower half) are point-like lumps at the
///   half-ring centroids (0, ±2R/π), each carrying
///   [`RING_MODAL_MASS_FRACTION`] of the ring's mass, half the actuator
///   mass, and a moment of inertia m_lump R² (1 − 4/π²): that of a half
///   ring of mass m_lump about its centroid (the actuator halves are point
///   masses at the centroid).
/// - The ring is a [`Bushing`] at (0, R) with [`ring_bushing_stiffness`].
/// - Each wing is `wing.segments` rigid segments along the span from its
///   ring point; the root joint there is the wing flexure (hinged) or a
///   clamp of stiffness 2EI/h (clamped; the first half-segment of beam), the
///   joints between segments have EI/h (h = span/segments): the PRB chain
///   whose frequencies converge to the cantilever's as h → 0.
/// - Each strut is a rigid rod with a strut flexure (a pin) at each end.
/// - Drag is a damper at each wing's centre of pressure, viscous or
///   quadratic ([`Design::wing_drag`]).
/// - The actuator pushes (0, R) on R1 and (0, −R) on R2 apart.
fn two_halves(design: &Design) -> Result<Mechanism> {
    let ring = &design.ring;
    let r = ring.radius;
    let e_ring = ring.material.youngs_modulus;
    let ei_ring = e_ring * ring.width * ring.thickness.powi(3) / 12.0;
    let ring_mass = ring.material.density * 2.0 * PI * r * ring.width * ring.thickness;
    let lumped = RING_MODAL_MASS_FRACTION * ring_mass;
    let ring_j = lumped * r * r * (1.0 - 4.0 / (PI * PI));
    let half_actuator = 0.5 * design.actuator.mass;
    let centroid = 2.0 * r / PI;
    let half = |name: &str, y: f64| Body {
        name: name.to_owned(),
        mass: lumped + half_actuator,
        moment_of_inertia: ring_j,
        centre: [0.0, y],
        role: BodyRole::RingHalf,
        ends: None,
    };
    let mut m = Mechanism {
        bodies: vec![
            half("R1 (upper ring half)", centroid),
            half("R2 (lower ring half)", -centroid),
        ],
        actuator: Some(ForcePair {
            body_a: 0,
            point_a: [0.0, r],
            body_b: Some(1),
            point_b: [0.0, -r],
            force_amplitude: design.actuator.force_amplitude,
            signal: design.actuator.signal(),
        }),
        drive_frequency_hz: design.actuator.drive_frequency_hz,
        ring: Some(ring_rating(design)),
        ..Mechanism::empty()
    };
    let stiffness = ring_bushing_stiffness(ei_ring, r)
        .ok_or_else(|| Error::invalid("ring", "stiffness", "the ring's compliance is singular"))?;
    m.bushings.push(Bushing {
        name: "ring".to_owned(),
        body_a: 0,
        body_b: Some(1),
        point: [0.0, r],
        stiffness,
    });

    let plane_strain = design.options.plane_strain_hinges;
    let (wing_k, wing_rating) = flexure(&design.wing_hinge, plane_strain);
    let (strut_k, strut_rating) = flexure(&design.strut_hinge, plane_strain);
    // R1 (0) carries the upper half's points, R2 (1) the lower's.
    let ring_body = |angle: f64| if angle.sin() > 0.0 { 0 } else { 1 };
    add_suspension(&mut m, design, |angle| Ok(ring_body(angle)))?;

    let mut wing_bodies = Vec::new();
    for (i, mount) in design.wings.iter().enumerate() {
        let (stiffness, rating, name) = match mount.root {
            WingRoot::Hinged => (wing_k, Some(wing_rating.clone()), "hinge"),
            WingRoot::Clamped => (clamp_stiffness(design), None, "root clamp"),
        };
        let parent = Some(ring_body(mount.ring_angle));
        let root = design.ring_point(mount.ring_angle);
        let mount = WingMount {
            root,
            dir: mount.side.sign(),
            start: 0.0,
            parent,
            joint: Some(RootJoint {
                parent,
                point: root,
                stiffness,
                rating,
                name,
            }),
        };
        wing_bodies.push(m.add_wing(design, i, mount));
    }

    for i in 0..design.struts.len() {
        let ends = strut_ends(design, i, &wing_bodies, ring_body)?;
        let [(_, pa), (_, pb)] = ends;
        m.bodies.push(strut_rod(design, i, [pa, pb]));
        let body = m.bodies.len() - 1;
        for (j, end_name) in ["from", "to"].iter().enumerate() {
            m.joints.push(Joint {
                name: strut_flexure_name(i, end_name),
                body_a: body,
                body_b: Some(ends[j].0),
                point: ends[j].1,
                stiffness: strut_k,
                flexure: Some(strut_rating.clone()),
            });
        }
    }
    Ok(m)
}

/// Strut `i`'s rigid rod between the rest points `ends` (m): a uniform rod
/// of the strut's section.
fn strut_rod(design: &Design, i: usize, ends: [[f64; 2]; 2]) -> Body {
    let [pa, pb] = ends;
    let length = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
    let area = PI * design.strut.diameter.powi(2) / 4.0;
    let mass = design.strut.material.density * area * length;
    Body {
        name: format!("strut {i}"),
        mass,
        moment_of_inertia: mass * length * length / 12.0,
        centre: lerp(pa, pb, 0.5),
        role: BodyRole::Strut { strut: i },
        ends: Some(ends),
    }
}

/// The bodies and rest points (m) of strut `i`'s two ends: on the ring, the
/// body `ring_body` names for its angle; on a wing, the wing's segment
/// there.
fn strut_ends(
    design: &Design,
    i: usize,
    wing_bodies: &[WingBodies],
    ring_body: impl Fn(f64) -> usize,
) -> Result<[(usize, [f64; 2]); 2]> {
    let strut = &design.struts[i];
    let mut out = [(0usize, [0.0; 2]); 2];
    for (j, end) in [&strut.from, &strut.to].iter().enumerate() {
        let point = design
            .strut_end_point(end)
            .ok_or_else(|| Error::invalid(format!("struts.{i}"), "end", "names no wing"))?;
        let body = match **end {
            StrutEnd::Ring { angle } => ring_body(angle),
            StrutEnd::Wing { wing, position, .. } => wing_bodies
                .get(wing)
                .ok_or_else(|| Error::invalid(format!("struts.{i}.wing"), wing, "names no wing"))?
                .segment_at(position),
        };
        out[j] = (body, point);
    }
    Ok(out)
}

/// The attached-ring model (docs/model.md §12): the ring as a super-element
/// with a node at every point where something attaches to it, flexures that
/// float.
///
/// - The ring's nodes are at the actuator's two points, each wing's ring
///   point and each strut's ring end, with extra nodes where these leave
///   gaps wider than [`MAX_ARC`] or arcs whose lowest clamped mode would
///   lie below `band_hz` ([`arc_pieces`]). Each node is a body (the ring's
///   section there: its translation and rotation); the actuator's mass is
///   lumped half on each of its two nodes. Between consecutive nodes the
///   ring is an arc with its closed-form stiffness in its chord's
///   co-rotated frame, and its consistent mass on its two nodes
///   ([`RingElement`]).
/// - A hinged wing's flexure runs from its ring point along the wing for its
///   length, as in the beam model ([`crate::fe::mesh`]); the rigid wing
///   (spar and membrane) starts at the flexure's end and reaches to
///   `wing.span` from the ring point. The flexure is a [`BeamConnector`]
///   between the ring node and the wing ([`FlexureModel::Beam`]) or
///   Howell's pin K = EI/l at its middle ([`FlexureModel::Pin`]). A clamped
///   wing starts at its ring point, held by the clamp 2EI/h.
/// - A strut's flexures run from each end along the strut for their length,
///   the rigid rod between them; an end on a wing sits on the wing's
///   segment there (validation keeps it past the wing's flexure).
/// - Drag is a damper at each wing's centre of pressure (not inside its
///   flexure), viscous or quadratic ([`Design::wing_drag`]); the actuator pushes its two ring nodes apart.
fn attached(design: &Design, band_hz: f64) -> Result<Mechanism> {
    let ring = &design.ring;
    let r = ring.radius;
    let e_ring = ring.material.youngs_modulus;
    let ei_ring = e_ring * ring.width * ring.thickness.powi(3) / 12.0;
    let ea_ring = e_ring * ring.width * ring.thickness;
    let ring_section = Section {
        axial_stiffness: ea_ring,
        bending_stiffness: ei_ring,
        line_density: ring.material.density * ring.width * ring.thickness,
    };
    let mut attachments = vec![PI / 2.0, -PI / 2.0];
    attachments.extend(design.wings.iter().map(|w| w.ring_angle));
    attachments.extend(design.suspension.held_points());
    for s in &design.struts {
        for end in [&s.from, &s.to] {
            if let StrutEnd::Ring { angle } = end {
                attachments.push(*angle);
            }
        }
    }
    let same = SAME_NODE_THICKNESSES * ring.thickness / r;
    let angles = ring_node_angles(&attachments, same, |gap| {
        arc_pieces(&ring_section, r, gap, MAX_ARC, band_hz)
    })?;
    // The node an attachment merged into: the nearest, within `same`.
    let node_at = |angle: f64| -> Result<usize> {
        let apart = |a: f64| {
            let d = (a - angle).rem_euclid(2.0 * PI);
            d.min(2.0 * PI - d)
        };
        angles
            .iter()
            .enumerate()
            .min_by(|a, b| apart(*a.1).total_cmp(&apart(*b.1)))
            .filter(|(_, a)| apart(**a) <= same * (1.0 + 1e-9))
            .map(|(i, _)| i)
            .ok_or_else(|| Error::invalid("ring", angle, "no ring node at this angle"))
    };
    let top = node_at(PI / 2.0)?;
    let bottom = node_at(-PI / 2.0)?;
    let half_actuator = 0.5 * design.actuator.mass;
    let mut m = Mechanism {
        actuator: Some(ForcePair {
            body_a: top,
            point_a: [0.0, r],
            body_b: Some(bottom),
            point_b: [0.0, -r],
            force_amplitude: design.actuator.force_amplitude,
            signal: design.actuator.signal(),
        }),
        drive_frequency_hz: design.actuator.drive_frequency_hz,
        ring: Some(ring_rating(design)),
        ..Mechanism::empty()
    };
    for (k, &a) in angles.iter().enumerate() {
        let carries = if k == top || k == bottom {
            half_actuator
        } else {
            0.0
        };
        m.bodies.push(Body {
            name: format!(
                "ring node {k} ({:.1} deg)",
                a.to_degrees().rem_euclid(360.0)
            ),
            mass: carries,
            moment_of_inertia: 0.0,
            centre: design.ring_point(a),
            role: BodyRole::RingNode { node: k },
            ends: None,
        });
    }
    let spans: Vec<(f64, f64)> = ring_arcs(&angles).map(|(_, _, a, b)| (a, b)).collect();
    let (masses, longest_arc) = arc_masses(&ring_section, r, &spans)?;
    let mut arcs = Vec::with_capacity(angles.len());
    for (&(a, b), mass) in spans.iter().zip(masses) {
        let k = arc_local_stiffness(ei_ring, ea_ring, r, a, b).ok_or_else(|| {
            Error::invalid("ring", "stiffness", "an arc's compliance is singular")
        })?;
        arcs.push(RingArc {
            stiffness: std::array::from_fn(|p| std::array::from_fn(|q| k[(p, q)])),
            mass,
        });
    }
    add_suspension(&mut m, design, node_at)?;
    m.ring_element = Some(RingElement {
        name: "ring".to_owned(),
        nodes: angles
            .iter()
            .enumerate()
            .map(|(body, &angle)| RingNode { body, angle })
            .collect(),
        arcs,
        band_hz,
        longest_arc,
    });

    let plane_strain = design.options.plane_strain_hinges;
    let pins = design.options.flexures == FlexureModel::Pin;
    let (wing_k, wing_rating) = flexure(&design.wing_hinge, plane_strain);
    let (strut_k, strut_rating) = flexure(&design.strut_hinge, plane_strain);
    let wing_section = flexure_section(&design.wing_hinge, plane_strain);
    let strut_section = flexure_section(&design.strut_hinge, plane_strain);

    let mut wing_bodies = Vec::new();
    let mut wing_connectors = Vec::new();
    for (i, mount) in design.wings.iter().enumerate() {
        let node = node_at(mount.ring_angle)?;
        let root = design.ring_point(mount.ring_angle);
        let dir = mount.side.sign();
        let length = design.wing_hinge.length;
        let (start, joint) = match (mount.root, pins) {
            (WingRoot::Clamped, _) => (
                0.0,
                Some(RootJoint {
                    parent: Some(node),
                    point: root,
                    stiffness: clamp_stiffness(design),
                    rating: None,
                    name: "root clamp",
                }),
            ),
            (WingRoot::Hinged, true) => (
                length,
                Some(RootJoint {
                    parent: Some(node),
                    point: add(root, [0.5 * dir * length, 0.0]),
                    stiffness: wing_k,
                    rating: Some(wing_rating.clone()),
                    name: "hinge",
                }),
            ),
            (WingRoot::Hinged, false) => (length, None),
        };
        let bodies = m.add_wing(
            design,
            i,
            WingMount {
                root,
                dir,
                start,
                parent: Some(node),
                joint,
            },
        );
        if mount.root == WingRoot::Hinged && !pins {
            wing_connectors.push(BeamConnector {
                name: format!("wing {i} hinge"),
                body_a: node,
                point_a: root,
                body_b: Some(bodies.segments[0]),
                point_b: add(root, [dir * bodies.start, 0.0]),
                axial_stiffness: wing_section.axial_stiffness,
                bending_stiffness: wing_section.bending_stiffness,
                flexure: Some(wing_rating.clone()),
            });
        }
        wing_bodies.push(bodies);
    }
    m.connectors.extend(wing_connectors);

    for i in 0..design.struts.len() {
        let ring_node = |angle: f64| node_at(angle).unwrap_or(top);
        let ends = strut_ends(design, i, &wing_bodies, ring_node)?;
        let [(_, pa), (_, pb)] = ends;
        let length = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
        let f = design.strut_hinge.length / length;
        let rod = [lerp(pa, pb, f), lerp(pa, pb, 1.0 - f)];
        m.bodies.push(strut_rod(design, i, rod));
        let body = m.bodies.len() - 1;
        for (j, end_name) in ["from", "to"].iter().enumerate() {
            let name = strut_flexure_name(i, end_name);
            if pins {
                m.joints.push(Joint {
                    name,
                    body_a: body,
                    body_b: Some(ends[j].0),
                    point: lerp(ends[j].1, rod[j], 0.5),
                    stiffness: strut_k,
                    flexure: Some(strut_rating.clone()),
                });
            } else {
                m.connectors.push(BeamConnector {
                    name,
                    body_a: ends[j].0,
                    point_a: ends[j].1,
                    body_b: Some(body),
                    point_b: rod[j],
                    axial_stiffness: strut_section.axial_stiffness,
                    bending_stiffness: strut_section.bending_stiffness,
                    flexure: Some(strut_rating.clone()),
                });
            }
        }
    }
    Ok(m)
}
