//! From a [`Design`] to beams: the finite-element model that checks the
//! pseudo-rigid-body one (the paper, §4.5).
//!
//! - The ring is a closed strip of straight beams with a node at every
//!   attachment angle (each wing hinge, each strut end, the actuator's two
//!   points at ±90°) and the gaps between them filled evenly, at least
//!   [`MeshDensity::ring_elements`] beams in all.
//! - A hinged wing's flexure is a thin beam of the hinge's real length,
//!   thickness and width from the ring node along the wing, and the spar
//!   (spar stiffness, spar plus membrane mass per length) runs from the
//!   flexure's end to the tip at `wing.span` from the ring point, as the
//!   attached-ring PRB model has it. A clamped wing (Design 1) is spar from
//!   the ring point on.
//! - A strut is a strut flexure at each end with the rod between them,
//!   joined rigidly to the ring node and to the wing at its attachment
//!   (validation keeps it on the spar, past the wing's flexure); an end
//!   offset from the span is reached by a stiff arm.
//! - The actuator's mass is lumped half at (0, R) and half at (0, −R), where
//!   its force pair acts.
//! - Drag: the paper's viscous damper −c v at each wing's centre of
//!   pressure, c on both translations of the node there, as in the PRB
//!   models.
//!
//! Free flight: no node is held.

use std::f64::consts::PI;

use super::{Beam, Frame, Section};
use crate::design::{Design, DriveSignal, FlexureHinge, Rod, StrutEnd, WingRoot};
use crate::error::{Error, Result};

/// How finely a design is meshed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeshDensity {
    /// Least number of ring beams (the ring gets more where attachment
    /// angles split its uniform spacing).
    pub ring_elements: usize,
    /// Beams along each flexure hinge.
    pub flexure_elements: usize,
    /// Beams along each wing spar.
    pub spar_elements: usize,
    /// Beams along each strut's rod between its flexures.
    pub strut_elements: usize,
}

impl Default for MeshDensity {
    /// 72 ring beams, 4 per flexure, 10 per spar, 4 per strut rod.
    fn default() -> Self {
        MeshDensity {
            ring_elements: 72,
            flexure_elements: 4,
            spar_elements: 10,
            strut_elements: 4,
        }
    }
}

impl MeshDensity {
    /// The default mesh with `factor` times as many beams in every part
    /// (at least 1 times).
    pub fn refined(factor: usize) -> MeshDensity {
        let d = MeshDensity::default();
        let k = factor.max(1);
        MeshDensity {
            ring_elements: d.ring_elements * k,
            flexure_elements: d.flexure_elements * k,
            spar_elements: d.spar_elements * k,
            strut_elements: d.strut_elements * k,
        }
    }
}

/// What each beam of the mesh stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BeamRole {
    /// Part of the ring.
    Ring,
    /// Part of wing `wing`'s hinge flexure.
    WingFlexure {
        /// Index into the design's wings.
        wing: usize,
    },
    /// Part of wing `wing`'s spar.
    Spar {
        /// Index into the design's wings.
        wing: usize,
    },
    /// A stiff arm of wing `wing` off its spar, of the spar's rod without
    /// the membrane, to a strut end offset from the span.
    Bracket {
        /// Index into the design's wings.
        wing: usize,
    },
    /// Part of a flexure at an end of strut `strut`.
    StrutFlexure {
        /// Index into the design's struts.
        strut: usize,
    },
    /// Part of strut `strut`'s rod.
    StrutRod {
        /// Index into the design's struts.
        strut: usize,
    },
}

impl BeamRole {
    /// The role's name: `ring`, `wing_flexure`, `spar`, `bracket`,
    /// `strut_flexure` or `strut_rod`.
    pub fn name(self) -> &'static str {
        match self {
            BeamRole::Ring => "ring",
            BeamRole::WingFlexure { .. } => "wing_flexure",
            BeamRole::Spar { .. } => "spar",
            BeamRole::Bracket { .. } => "bracket",
            BeamRole::StrutFlexure { .. } => "strut_flexure",
            BeamRole::StrutRod { .. } => "strut_rod",
        }
    }

    /// The wing's or strut's index, if the beam belongs to one.
    pub fn part(self) -> Option<usize> {
        match self {
            BeamRole::Ring => None,
            BeamRole::WingFlexure { wing }
            | BeamRole::Spar { wing }
            | BeamRole::Bracket { wing } => Some(wing),
            BeamRole::StrutFlexure { strut } | BeamRole::StrutRod { strut } => Some(strut),
        }
    }
}

/// The nodes that tell a wing's motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WingNodes {
    /// The ring node the wing is attached to.
    pub ring: usize,
    /// The spar's first node (past the flexure; the ring node itself for a
    /// clamped wing): the wing-root rotation is its rotation relative to
    /// the ring node's.
    pub spar_root: usize,
    /// The tip node.
    pub tip: usize,
    /// The node at the centre of pressure.
    pub centre_of_pressure: usize,
}

/// A design as beams.
#[derive(Debug, Clone)]
pub struct FeModel {
    /// Nodes and beams.
    pub frame: Frame,
    /// What each beam of `frame.beams` stands for.
    pub roles: Vec<BeamRole>,
    /// Lumped point masses: (node, kg), on both translations.
    pub point_masses: Vec<(usize, f64)>,
    /// The actuator's nodes: (0, R), pushed towards +y, and (0, −R),
    /// pushed towards −y.
    pub actuator: [usize; 2],
    /// Actuator force amplitude, N.
    pub force_amplitude: f64,
    /// The actuator force's waveform.
    pub signal: DriveSignal,
    /// Per wing of the design.
    pub wings: Vec<WingNodes>,
    /// Aerodynamic drag as viscous dampers on single degrees of freedom:
    /// (degree of freedom, coefficient in N s/m or N m s/rad).
    pub dampers: Vec<(usize, f64)>,
    /// Quadratic drag −κ |v| v on a node's velocity: (node, κ in N s²/m²),
    /// the quasi-steady drag ([`Design::wing_drag`]).
    pub drag: Vec<(usize, f64)>,
    /// The test rig's springs from ring nodes to the ground along x and y:
    /// (node, N/m); none in free flight.
    pub springs: Vec<(usize, f64)>,
}

impl FeModel {
    /// The springs to the ground on single degrees of freedom (N/m), as
    /// the transient takes them.
    pub fn spring_dofs(&self) -> Vec<(usize, f64)> {
        self.springs
            .iter()
            .flat_map(|&(node, k)| [(3 * node, k), (3 * node + 1, k)])
            .collect()
    }
}

/// A beam of the model with its ends where a displacement puts them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplacedBeam {
    /// What the beam stands for.
    pub role: BeamRole,
    /// Its two ends, m.
    pub ends: [[f64; 2]; 2],
}

impl FeModel {
    /// Every beam, in order, with its ends at rest moved by
    /// `translation(node)` (m): for example `|n| node_translation(u, n)`
    /// scaled, for the nodal displacements u.
    pub fn displaced_beams(&self, translation: &dyn Fn(usize) -> [f64; 2]) -> Vec<DisplacedBeam> {
        let nodes = &self.frame.nodes;
        let at = |node: usize| {
            let d = translation(node);
            nodes.get(node).map_or(d, |p| [p[0] + d[0], p[1] + d[1]])
        };
        self.frame
            .beams
            .iter()
            .zip(&self.roles)
            .map(|(beam, role)| DisplacedBeam {
                role: *role,
                ends: [at(beam.a), at(beam.b)],
            })
            .collect()
    }
}

/// Node `node`'s translation (u, v; m) in the nodal displacements `u`
/// (u, v, θ per node; m, m, rad); zero for a node `u` does not have.
pub fn node_translation(u: &nalgebra::DVector<f64>, node: usize) -> [f64; 2] {
    match (u.get(3 * node), u.get(3 * node + 1)) {
        (Some(&x), Some(&y)) => [x, y],
        _ => [0.0, 0.0],
    }
}

fn rectangle(e: f64, rho: f64, width: f64, thickness: f64) -> Section {
    Section {
        axial_stiffness: e * width * thickness,
        bending_stiffness: e * width * thickness.powi(3) / 12.0,
        line_density: rho * width * thickness,
    }
}

fn rod(r: &Rod, extra_line_density: f64) -> Section {
    let d = r.diameter;
    let e = r.material.youngs_modulus;
    Section {
        axial_stiffness: e * PI * d * d / 4.0,
        bending_stiffness: e * PI * d.powi(4) / 64.0,
        line_density: r.material.density * PI * d * d / 4.0 + extra_line_density,
    }
}

fn flexure(h: &FlexureHinge, plane_strain: bool) -> Section {
    rectangle(
        h.bending_modulus(plane_strain),
        h.material.density,
        h.width,
        h.thickness,
    )
}

/// Wraps an angle to [0, 2π).
fn turn(a: f64) -> f64 {
    a.rem_euclid(2.0 * PI)
}

/// The shortest beam the mesher makes, as a share of the ring radius.
const MIN_BEAM_FRACTION: f64 = 1e-6;

/// Angles closer than this (rad) share a ring node.
const SAME_ANGLE: f64 = 1e-9;

struct Builder {
    frame: Frame,
    roles: Vec<BeamRole>,
}

impl Builder {
    fn node(&mut self, p: [f64; 2]) -> usize {
        self.frame.nodes.push(p);
        self.frame.nodes.len() - 1
    }

    fn beam(&mut self, a: usize, b: usize, section: Section, role: BeamRole) {
        self.frame.beams.push(Beam { a, b, section });
        self.roles.push(role);
    }

    /// A straight line of `count` beams from node `a` to a new node at `to`;
    /// returns the new end node.
    fn line(
        &mut self,
        a: usize,
        to: [f64; 2],
        count: usize,
        section: Section,
        role: BeamRole,
    ) -> usize {
        let from = self.frame.nodes[a];
        let count = count.max(1);
        let mut last = a;
        for k in 1..=count {
            let s = k as f64 / count as f64;
            let p = [
                from[0] + s * (to[0] - from[0]),
                from[1] + s * (to[1] - from[1]),
            ];
            let next = self.node(p);
            self.beam(last, next, section, role);
            last = next;
        }
        last
    }
}

/// Builds the beam model of `design` at `density` after validating it.
pub fn mesh(design: &Design, density: MeshDensity) -> Result<FeModel> {
    design.validate()?;
    let sections = Sections::of(design);
    let angles = ring_angles(design, density);
    let mut b = Builder {
        frame: Frame {
            nodes: Vec::new(),
            beams: Vec::new(),
        },
        roles: Vec::new(),
    };
    let r = design.ring.radius;
    for &a in &angles {
        b.node([r * a.cos(), r * a.sin()]);
    }
    let count = angles.len();
    for i in 0..count {
        b.beam(i, (i + 1) % count, sections.ring, BeamRole::Ring);
    }
    let actuator = [
        ring_node(&angles, PI / 2.0)?,
        ring_node(&angles, -PI / 2.0)?,
    ];
    let mut wings = Vec::new();
    let mut dampers = Vec::new();
    let mut drag = Vec::new();
    // Per wing: (position along the span m, node) of its stations.
    let mut stations: Vec<Vec<(f64, usize)>> = Vec::new();
    for i in 0..design.wings.len() {
        let (nodes, list) = mesh_wing(&mut b, design, density, &sections, &angles, i)?;
        let (c, quadratic) = design.wing_drag(wing_centre_of_pressure(design, i));
        dampers.push((3 * nodes.centre_of_pressure, c));
        dampers.push((3 * nodes.centre_of_pressure + 1, c));
        if quadratic > 0.0 {
            drag.push((nodes.centre_of_pressure, quadratic));
        }
        wings.push(nodes);
        stations.push(list);
    }
    for i in 0..design.struts.len() {
        mesh_strut(&mut b, design, density, &sections, &angles, &stations, i)?;
    }
    check_beam_lengths(&b, r)?;
    let half = 0.5 * design.actuator.mass;
    let mut point_masses = if half > 0.0 {
        vec![(actuator[0], half), (actuator[1], half)]
    } else {
        Vec::new()
    };
    let rig = &design.suspension;
    let mut springs = Vec::new();
    for &angle in rig.held_points() {
        let node = ring_node(&angles, angle)?;
        if rig.mass > 0.0 {
            point_masses.push((node, rig.mass));
        }
        if rig.stiffness > 0.0 {
            springs.push((node, rig.stiffness));
        }
    }
    Ok(FeModel {
        frame: b.frame,
        roles: b.roles,
        point_masses,
        actuator,
        force_amplitude: design.actuator.force_amplitude,
        signal: design.actuator.signal(),
        wings,
        dampers,
        drag,
        springs,
    })
}

/// The sections a design's beams are made of.
struct Sections {
    ring: Section,
    wing_flexure: Section,
    strut_flexure: Section,
    /// The spar with the membrane's mass.
    spar: Section,
    /// Arms to offset strut ends: the spar's rod, without the membrane.
    bracket: Section,
    strut_rod: Section,
}

impl Sections {
    fn of(design: &Design) -> Sections {
        let ring = &design.ring;
        let plane_strain = design.options.plane_strain_hinges;
        let w = &design.wing;
        let membrane = w.membrane.material.density * w.membrane.thickness * w.chord;
        Sections {
            ring: rectangle(
                ring.material.youngs_modulus,
                ring.material.density,
                ring.width,
                ring.thickness,
            ),
            wing_flexure: flexure(&design.wing_hinge, plane_strain),
            strut_flexure: flexure(&design.strut_hinge, plane_strain),
            spar: rod(&w.spar, membrane),
            bracket: rod(&w.spar, 0.0),
            strut_rod: rod(&design.strut, 0.0),
        }
    }
}

/// The ring nodes' angles (rad, ascending from the first attachment): a
/// node at every attachment angle (the actuator's, each wing's, each strut
/// end's on the ring), the gaps filled evenly at no more than the density's
/// spacing.
fn ring_angles(design: &Design, density: MeshDensity) -> Vec<f64> {
    let mut fixed: Vec<f64> = vec![turn(PI / 2.0), turn(-PI / 2.0)];
    fixed.extend(design.wings.iter().map(|m| turn(m.ring_angle)));
    fixed.extend(design.suspension.held_points().iter().map(|&a| turn(a)));
    for s in &design.struts {
        for end in [&s.from, &s.to] {
            if let StrutEnd::Ring { angle } = end {
                fixed.push(turn(*angle));
            }
        }
    }
    fixed.sort_by(f64::total_cmp);
    fixed.dedup_by(|a, b| (*a - *b).abs() < SAME_ANGLE);
    let spacing = 2.0 * PI / density.ring_elements.max(8) as f64;
    let mut angles = Vec::new();
    for (i, &a) in fixed.iter().enumerate() {
        let b = if i + 1 < fixed.len() {
            fixed[i + 1]
        } else {
            fixed[0] + 2.0 * PI
        };
        let pieces = ((b - a) / spacing).ceil().max(1.0) as usize;
        angles.extend((0..pieces).map(|k| a + (b - a) * k as f64 / pieces as f64));
    }
    angles
}

/// The ring node at `angle` (rad) among the ring nodes' `angles`.
fn ring_node(angles: &[f64], angle: f64) -> Result<usize> {
    let t = turn(angle);
    angles
        .iter()
        .position(|&a| {
            let d = (a - t).abs();
            d < SAME_ANGLE || (2.0 * PI - d).abs() < SAME_ANGLE
        })
        .ok_or_else(|| Error::invalid("ring", angle, "no ring node at this angle"))
}

/// Where the spar of wing `i` starts along its span, m: at the flexure's
/// end, or at the ring point for a clamped wing.
fn spar_start(design: &Design, i: usize) -> f64 {
    match design.wings.get(i).map(|m| m.root) {
        Some(WingRoot::Hinged) => design.wing_hinge.length.min(design.wing.span),
        _ => 0.0,
    }
}

/// Where the drag of wing `i` acts along its span, m (not inside the
/// flexure).
fn wing_centre_of_pressure(design: &Design, i: usize) -> f64 {
    let w = &design.wing;
    (w.centre_of_pressure_fraction * w.span).max(spar_start(design, i))
}

/// Wing `i` as beams from its ring node: a hinged wing's flexure, then the
/// spar through its stations (the centre of pressure, the strut
/// attachments, evenly spaced nodes) to the tip. Returns its nodes and its
/// stations (position along the span m, node).
fn mesh_wing(
    b: &mut Builder,
    design: &Design,
    density: MeshDensity,
    sections: &Sections,
    angles: &[f64],
    i: usize,
) -> Result<(WingNodes, Vec<(f64, usize)>)> {
    let w = &design.wing;
    let mount = &design.wings[i];
    let root = ring_node(angles, mount.ring_angle)?;
    let origin = design.ring_point(mount.ring_angle);
    let dir = mount.side.sign();
    let point = |s: f64| [origin[0] + dir * s, origin[1]];
    let start = spar_start(design, i);
    let cp = wing_centre_of_pressure(design, i);
    let mut at: Vec<f64> = vec![cp];
    let ns = density.spar_elements.max(1);
    at.extend((1..=ns).map(|k| start + (w.span - start) * k as f64 / ns as f64));
    // Strut ends on this wing, on the spar.
    for s in &design.struts {
        for end in [&s.from, &s.to] {
            if let StrutEnd::Wing { wing, position, .. } = end
                && *wing == i
            {
                at.push(position.min(w.span));
            }
        }
    }
    at.sort_by(f64::total_cmp);
    at.dedup_by(|a, b| (*a - *b).abs() < 1e-9 * w.span);
    at.retain(|&s| s > start + 1e-9 * w.span);
    let mut last = root;
    if start > 0.0 {
        last = b.line(
            root,
            point(start),
            density.flexure_elements,
            sections.wing_flexure,
            BeamRole::WingFlexure { wing: i },
        );
    }
    let spar_root = last;
    let mut list = vec![(start, spar_root)];
    let mut cp_node = spar_root;
    for &s in &at {
        let node = b.node(point(s));
        b.beam(last, node, sections.spar, BeamRole::Spar { wing: i });
        if (s - cp).abs() < 1e-9 * w.span {
            cp_node = node;
        }
        list.push((s, node));
        last = node;
    }
    let nodes = WingNodes {
        ring: root,
        spar_root,
        tip: last,
        centre_of_pressure: cp_node,
    };
    Ok((nodes, list))
}

/// The node strut `i`'s `end` is joined to: its ring node, or the wing
/// station nearest its position (on a stiff arm where it is offset).
fn strut_end_node(
    b: &mut Builder,
    design: &Design,
    sections: &Sections,
    angles: &[f64],
    stations: &[Vec<(f64, usize)>],
    (i, end): (usize, &StrutEnd),
) -> Result<usize> {
    match *end {
        StrutEnd::Ring { angle } => ring_node(angles, angle),
        StrutEnd::Wing {
            wing,
            position,
            offset,
        } => {
            let names_no_wing =
                || Error::invalid(format!("struts.{i}.wing"), wing, "names no wing");
            let list = stations.get(wing).ok_or_else(names_no_wing)?;
            let p = position.min(design.wing.span);
            let node = list
                .iter()
                .min_by(|a, b| (a.0 - p).abs().total_cmp(&(b.0 - p).abs()))
                .map(|&(_, n)| n)
                .ok_or_else(names_no_wing)?;
            if offset == 0.0 {
                return Ok(node);
            }
            let q = b.frame.nodes[node];
            // A stiff arm of the spar's section, without the membrane's mass.
            Ok(b.line(
                node,
                [q[0], q[1] + offset],
                1,
                sections.bracket,
                BeamRole::Bracket { wing },
            ))
        }
    }
}

/// Strut `i` as beams between its two end nodes: a flexure of the strut
/// hinge's length at each end, the rod between.
fn mesh_strut(
    b: &mut Builder,
    design: &Design,
    density: MeshDensity,
    sections: &Sections,
    angles: &[f64],
    stations: &[Vec<(f64, usize)>],
    i: usize,
) -> Result<()> {
    let s = &design.struts[i];
    let ends = [
        strut_end_node(b, design, sections, angles, stations, (i, &s.from))?,
        strut_end_node(b, design, sections, angles, stations, (i, &s.to))?,
    ];
    let (pa, pb) = (b.frame.nodes[ends[0]], b.frame.nodes[ends[1]]);
    let length = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
    // Validation keeps every strut longer than its two flexures.
    let lf = design.strut_hinge.length;
    let u = [(pb[0] - pa[0]) / length, (pb[1] - pa[1]) / length];
    let at = |d: f64| [pa[0] + d * u[0], pa[1] + d * u[1]];
    let nf = density.flexure_elements.max(1);
    let flex_role = BeamRole::StrutFlexure { strut: i };
    let a = b.line(ends[0], at(lf), nf, sections.strut_flexure, flex_role);
    let c = b.line(
        a,
        at(length - lf),
        density.strut_elements,
        sections.strut_rod,
        BeamRole::StrutRod { strut: i },
    );
    // The last flexure ends on the existing wing node.
    let mut last = c;
    for k in 1..nf {
        let next = b.node(at(length - lf + lf * k as f64 / nf as f64));
        b.beam(last, next, sections.strut_flexure, flex_role);
        last = next;
    }
    b.beam(last, ends[1], sections.strut_flexure, flex_role);
    Ok(())
}

/// Refuses attachments a hair apart, which would leave beams too short to
/// be stiff finitely (EA/L): no beam shorter than [`MIN_BEAM_FRACTION`] of
/// the ring radius `r` (m), naming the part.
fn check_beam_lengths(b: &Builder, r: f64) -> Result<()> {
    let shortest = MIN_BEAM_FRACTION * r;
    for (beam, role) in b.frame.beams.iter().zip(&b.roles) {
        let (pa, pb) = (b.frame.nodes[beam.a], b.frame.nodes[beam.b]);
        let length = (pb[0] - pa[0]).hypot(pb[1] - pa[1]);
        if length.is_nan() || length <= shortest {
            let part = match *role {
                BeamRole::Ring => "ring".to_owned(),
                BeamRole::WingFlexure { wing }
                | BeamRole::Spar { wing }
                | BeamRole::Bracket { wing } => format!("wings.{wing}"),
                BeamRole::StrutFlexure { strut } | BeamRole::StrutRod { strut } => {
                    format!("struts.{strut}")
                }
            };
            return Err(Error::invalid(
                part,
                format!("a beam {length:.3e} m long"),
                format!(
                    "attachments must be at least {shortest:.1e} m apart to be meshed \
                     (merge them or move them apart)"
                ),
            ));
        }
    }
    Ok(())
}
