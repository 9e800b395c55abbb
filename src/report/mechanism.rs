//! `mechanism`: the pseudo-rigid-body mechanism a design generates.

use std::fmt::Write as _;

use serde_json::json;

use crate::analysis::prb_mechanism;
use crate::design::Design;
use crate::error::{Error, Result};
use crate::mechanism::{MIN_ARC, Mechanism};

use super::{Report, json_text};

/// The PRB mechanism of a design, at rest, SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct MechanismReport {
    /// Its bodies, joints, bushings, dampers and actuator.
    pub mechanism: Mechanism,
}

/// Builds the PRB mechanism of `design`: the one its analyses solve
/// ([`prb_mechanism`]).
pub fn mechanism(design: &Design) -> Result<MechanismReport> {
    Ok(MechanismReport {
        mechanism: prb_mechanism(design)?,
    })
}

impl Report for MechanismReport {
    /// Counts and total mass, then each body, joint, bushing, damper and
    /// the actuator, in g, g mm², mm and N mm/rad.
    fn to_text(&self) -> String {
        let mut out = String::new();
        bodies_and_joints(&mut out, &self.mechanism);
        force_elements(&mut out, &self.mechanism);
        out
    }

    /// The mechanism as serde writes it, with its units and its numbers of
    /// coordinates and constraints.
    fn to_json(&self) -> Result<String> {
        let mech = &self.mechanism;
        let mut value = serde_json::to_value(mech)
            .map_err(|e| Error::Solver(format!("cannot write JSON: {e}")))?;
        if let Some(obj) = value.as_object_mut() {
            obj.insert(
                "units".to_owned(),
                json!({
                    "length": "m", "mass": "kg", "moment_of_inertia": "kg m^2",
                    "torsional_stiffness": "N m/rad", "bushing_stiffness": "N/m, N/rad, N m/rad on (dx, dy, dphi)",
                    "ring arc stiffness": "N/m, N/rad, N m/rad on the chord's stretch and the two ends' rotations from the chord",
                    "ring arc mass": "kg, kg m, kg m^2 on (x, y, phi) of its two nodes",
                    "axial_stiffness": "N", "bending_stiffness": "N m^2",
                    "damping_coefficient": "N s/m", "force": "N", "angle": "rad",
                    "frequency": "Hz (ring_element's band_hz and fixed_interface_hz too)",
                    "body index": "position in bodies; body_b null is the ground"
                }),
            );
            if let (Some(ring), Some(element)) = (
                &mech.ring_element,
                obj.get_mut("ring_element").and_then(|v| v.as_object_mut()),
            ) {
                element.insert(
                    "fixed_interface_hz".to_owned(),
                    json!(ring.fixed_interface_hz()?),
                );
            }
            obj.insert("coordinates".to_owned(), json!(mech.coordinate_count()));
            obj.insert("constraints".to_owned(), json!(mech.constraint_count()));
        }
        json_text(&value)
    }
}

/// The name of body `b`, or `ground`.
fn body_name(mech: &Mechanism, b: Option<usize>) -> String {
    b.and_then(|b| mech.bodies.get(b))
        .map_or("ground".to_owned(), |b| b.name.clone())
}

/// The counts, the bodies and the joints.
fn bodies_and_joints(out: &mut String, mech: &Mechanism) {
    let _ = writeln!(
        out,
        "{} bodies, {} joints, {} coordinates, {} constraints, total mass {:.4} g\n",
        mech.bodies.len(),
        mech.joints.len(),
        mech.coordinate_count(),
        mech.constraint_count(),
        1e3 * mech.total_mass()
    );
    out.push_str("bodies: mass (g), moment of inertia (g mm^2), centre (mm)\n");
    for b in &mech.bodies {
        let _ = writeln!(
            out,
            "  {:<40} {:>9.4} {:>12.4}  ({:.3}, {:.3})",
            b.name,
            1e3 * b.mass,
            1e9 * b.moment_of_inertia,
            1e3 * b.centre[0],
            1e3 * b.centre[1]
        );
    }
    out.push_str("joints: bodies, point (mm), torsional stiffness (N mm/rad)\n");
    for j in &mech.joints {
        let _ = writeln!(
            out,
            "  {:<28} {} / {}  ({:.3}, {:.3})  {:.5}",
            j.name,
            body_name(mech, Some(j.body_a)),
            body_name(mech, j.body_b),
            1e3 * j.point[0],
            1e3 * j.point[1],
            1e3 * j.stiffness
        );
    }
}

/// The bushings, the dampers and the actuator.
fn force_elements(out: &mut String, mech: &Mechanism) {
    let name = |b: Option<usize>| body_name(mech, b);
    for b in &mech.bushings {
        let _ = writeln!(
            out,
            "bushing {}: {} / {} at ({:.3}, {:.3}) mm, axial stiffness {:.2} N/m",
            b.name,
            name(Some(b.body_a)),
            name(b.body_b),
            1e3 * b.point[0],
            1e3 * b.point[1],
            b.stiffness[1][1]
        );
    }
    if let Some(ring) = &mech.ring_element {
        let clamped = ring.fixed_interface_hz().unwrap_or(f64::NAN);
        let band = if ring.band_hz <= 0.0 {
            String::new()
        } else if ring.resolves(ring.band_hz) {
            format!(" (nodes spaced for {:.0} Hz)", ring.band_hz)
        } else {
            format!(
                " (nodes spaced for {:.0} Hz as far as arcs of {:.1} deg reach)",
                ring.band_hz,
                MIN_ARC.to_degrees()
            )
        };
        let _ = writeln!(
            out,
            "ring super-element {}: {} nodes, {} arcs, lowest clamped arc mode {clamped:.0} Hz{band}",
            ring.name,
            ring.nodes.len(),
            ring.arcs.len(),
        );
    }
    for c in &mech.connectors {
        let _ = writeln!(
            out,
            "beam connector {}: {} / {}, EA {:.4e} N, EI {:.4e} N mm^2",
            c.name,
            located(&name(Some(c.body_a)), c.point_a),
            located(&name(c.body_b), c.point_b),
            c.axial_stiffness,
            1e6 * c.bending_stiffness
        );
    }
    for d in &mech.dampers {
        let _ = writeln!(
            out,
            "damper {}: {} at ({:.3}, {:.3}) mm, {:.4e} N s/m",
            d.name,
            name(Some(d.body)),
            1e3 * d.point[0],
            1e3 * d.point[1],
            d.coefficient
        );
    }
    if let Some(a) = &mech.actuator {
        let _ = writeln!(
            out,
            "actuator: {} / {}, amplitude {:.4} N",
            located(&name(Some(a.body_a)), a.point_a),
            located(&name(a.body_b), a.point_b),
            a.force_amplitude
        );
        let _ = writeln!(
            out,
            "drive: {}",
            super::drive_text(&a.signal, a.force_amplitude, mech.drive_frequency_hz)
        );
    }
}

/// A body's name and a point on it (m), as "name (x, y) mm".
fn located(body: &str, point: [f64; 2]) -> String {
    format!("{body} ({:.3}, {:.3}) mm", 1e3 * point[0], 1e3 * point[1])
}
