//! The rules a design must satisfy before a mechanism is built from it.

use std::fmt::{self, Display};

use super::{Design, FlexureHinge, Material, Rod, StrutEnd, WingRoot};
use crate::error::{Error, Result};

/// A parameter's key as the key of its part and its own name or index
/// (`wing_hinge.material`, `wings.2`), joined by a dot only where a
/// refusal names it: every drawn design of a tolerance study is validated,
/// and writing out each rule's key had cost more than the rules.
#[derive(Clone, Copy)]
struct Dotted<A, B>(A, B);

impl<A: Display, B: Display> Display for Dotted<A, B> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.0, self.1)
    }
}

/// Largest number of wings or struts a design may have.
pub const MAX_PARTS: usize = 8;
/// Largest number of rigid segments per wing.
pub const MAX_SEGMENTS: u32 = 64;
/// Smallest distance of a hinge or strut end from the horizontal diameter,
/// where the ring's halves R1 and R2 meet, as an angle (rad): 2°.
pub const MIN_EQUATOR_ANGLE: f64 = 2.0 * std::f64::consts::PI / 180.0;

/// The largest bias I₀/I₁ of a pulling solenoid's current (beyond it the
/// drive is a steady pull with a ripple).
const MAX_CURRENT_BIAS: f64 = 1000.0;

/// The most points a test rig holds the ring at.
const MAX_SUSPENSION_POINTS: usize = 8;

/// The densest air a design may fly in, kg/m³ (eight atmospheres).
const MAX_AIR_DENSITY: f64 = 10.0;

fn positive(key: impl Display, value: f64) -> Result<()> {
    if !value.is_finite() {
        return Err(Error::invalid(
            key.to_string(),
            value,
            "must be a finite number",
        ));
    }
    if value <= 0.0 {
        return Err(Error::invalid(key.to_string(), value, "must be positive"));
    }
    Ok(())
}

fn non_negative(key: impl Display, value: f64) -> Result<()> {
    if !value.is_finite() {
        return Err(Error::invalid(
            key.to_string(),
            value,
            "must be a finite number",
        ));
    }
    if value < 0.0 {
        return Err(Error::invalid(
            key.to_string(),
            value,
            "must be zero or positive",
        ));
    }
    Ok(())
}

fn finite(key: impl Display, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(
            key.to_string(),
            value,
            "must be a finite number",
        ))
    }
}

fn material(key: &dyn Display, m: &Material) -> Result<()> {
    positive(Dotted(key, "youngs_modulus"), m.youngs_modulus)?;
    positive(Dotted(key, "density"), m.density)?;
    positive(Dotted(key, "yield_strength"), m.yield_strength)?;
    let nu = m.poissons_ratio;
    let nu_key = Dotted(key, "poissons_ratio");
    finite(nu_key, nu)?;
    if !(0.0..0.5).contains(&nu) {
        return Err(Error::invalid(
            nu_key.to_string(),
            nu,
            "must be in [0, 0.5)",
        ));
    }
    Ok(())
}

fn hinge(key: &dyn Display, h: &FlexureHinge) -> Result<()> {
    positive(Dotted(key, "length"), h.length)?;
    positive(Dotted(key, "thickness"), h.thickness)?;
    positive(Dotted(key, "width"), h.width)?;
    if h.thickness >= h.length {
        return Err(Error::invalid(
            format!("{key}.thickness"),
            h.thickness,
            format!(
                "must be smaller than {key}.length ({}): a flexure is longer than it is thick",
                h.length
            ),
        ));
    }
    material(&Dotted(key, "material"), &h.material)
}

fn rod(key: &dyn Display, r: &Rod) -> Result<()> {
    positive(Dotted(key, "diameter"), r.diameter)?;
    material(&Dotted(key, "material"), &r.material)
}

fn ring_angle(key: &dyn Display, angle: f64) -> Result<()> {
    finite(key, angle)?;
    if angle.abs() > 2.0 * std::f64::consts::PI {
        return Err(Error::invalid(
            key.to_string(),
            angle,
            "must be between -2π and 2π rad (one turn either way)",
        ));
    }
    if angle.sin().abs() < MIN_EQUATOR_ANGLE.sin() {
        return Err(Error::invalid(
            key.to_string(),
            angle,
            "must lie on the upper (R1) or lower (R2) half of the ring, at least 2° from the \
             horizontal diameter where the halves meet",
        ));
    }
    Ok(())
}

/// Checks `design` rule by rule; the first broken rule is returned.
pub fn validate(design: &Design) -> Result<()> {
    if design.schema_version != super::SCHEMA_VERSION {
        return Err(Error::invalid(
            "schema_version",
            design.schema_version,
            format!("must be {}", super::SCHEMA_VERSION),
        ));
    }
    let ring = &design.ring;
    positive("ring.radius", ring.radius)?;
    positive("ring.thickness", ring.thickness)?;
    positive("ring.width", ring.width)?;
    if ring.thickness > ring.radius / 5.0 {
        return Err(Error::invalid(
            "ring.thickness",
            ring.thickness,
            format!(
                "must be at most a fifth of ring.radius ({} m) for thin-ring theory",
                ring.radius
            ),
        ));
    }
    material(&"ring.material", &ring.material)?;
    hinge(&"wing_hinge", &design.wing_hinge)?;
    hinge(&"strut_hinge", &design.strut_hinge)?;

    let wing = &design.wing;
    positive("wing.span", wing.span)?;
    if design.wings.iter().any(|w| w.root == WingRoot::Hinged)
        && design.wing_hinge.length >= wing.span
    {
        return Err(Error::invalid(
            "wing_hinge.length",
            design.wing_hinge.length,
            format!(
                "must be shorter than wing.span ({} m): the flexure is part of a hinged wing",
                wing.span
            ),
        ));
    }
    positive("wing.chord", wing.chord)?;
    rod(&"wing.spar", &wing.spar)?;
    non_negative("wing.membrane.thickness", wing.membrane.thickness)?;
    material(&"wing.membrane.material", &wing.membrane.material)?;
    let cp = wing.centre_of_pressure_fraction;
    finite("wing.centre_of_pressure_fraction", cp)?;
    if cp <= 0.0 || cp > 1.0 {
        return Err(Error::invalid(
            "wing.centre_of_pressure_fraction",
            cp,
            "must be in (0, 1]: a fraction of the span from the root",
        ));
    }
    if wing.segments == 0 || wing.segments > MAX_SEGMENTS {
        return Err(Error::invalid(
            "wing.segments",
            wing.segments,
            format!("must be between 1 and {MAX_SEGMENTS}"),
        ));
    }
    rod(&"strut", &design.strut)?;

    let act = &design.actuator;
    non_negative("actuator.mass", act.mass)?;
    non_negative("actuator.force_amplitude", act.force_amplitude)?;
    if let Some(f) = act.drive_frequency_hz {
        positive("actuator.drive_frequency_hz", f)?;
    }
    non_negative("actuator.current_bias", act.current_bias)?;
    if act.current_bias > MAX_CURRENT_BIAS {
        return Err(Error::invalid(
            "actuator.current_bias",
            act.current_bias,
            format!("must be at most {MAX_CURRENT_BIAS} (I₀/I₁)"),
        ));
    }
    let rig = &design.suspension;
    non_negative("suspension.stiffness", rig.stiffness)?;
    non_negative("suspension.mass", rig.mass)?;
    if rig.points.len() > MAX_SUSPENSION_POINTS {
        return Err(Error::invalid(
            "suspension.points",
            rig.points.len(),
            format!("at most {MAX_SUSPENSION_POINTS} points"),
        ));
    }
    for (i, angle) in rig.points.iter().enumerate() {
        ring_angle(&Dotted("suspension.points", i), *angle)?;
    }
    let aero = &design.aerodynamics;
    non_negative("aerodynamics.damping_coefficient", aero.damping_coefficient)?;
    positive("aerodynamics.angle_of_attack", aero.angle_of_attack)?;
    if aero.angle_of_attack > std::f64::consts::FRAC_PI_2 {
        return Err(Error::invalid(
            "aerodynamics.angle_of_attack",
            aero.angle_of_attack,
            "must be between 0 and 90° (π/2 rad)",
        ));
    }
    positive("aerodynamics.air_density", aero.air_density)?;
    if aero.air_density > MAX_AIR_DENSITY {
        return Err(Error::invalid(
            "aerodynamics.air_density",
            aero.air_density,
            format!("must be at most {MAX_AIR_DENSITY} kg/m³ (a gas, not a liquid)"),
        ));
    }

    if design.wings.len() > MAX_PARTS {
        return Err(Error::invalid(
            "wings",
            design.wings.len(),
            format!("at most {MAX_PARTS} wings"),
        ));
    }
    if design.struts.len() > MAX_PARTS {
        return Err(Error::invalid(
            "struts",
            design.struts.len(),
            format!("at most {MAX_PARTS} struts"),
        ));
    }
    for (i, mount) in design.wings.iter().enumerate() {
        let key = Dotted(Dotted("wings", i), "ring_angle");
        ring_angle(&key, mount.ring_angle)?;
        if mount.side.sign() * mount.ring_angle.cos() < -1e-9 {
            return Err(Error::invalid(
                key.to_string(),
                mount.ring_angle,
                "must be on the wing's own side of the ring (a right wing on the right half), \
                 so that the wing points away from the ring",
            ));
        }
        // Two wings on one side run parallel at rest from their roots:
        // closer than a spar's diameter, their flexures and spars overlap.
        let height = |angle: f64| design.ring.radius * angle.sin();
        if let Some((j, other)) = design.wings[..i].iter().enumerate().find(|(_, w)| {
            w.side == mount.side
                && (height(w.ring_angle) - height(mount.ring_angle)).abs()
                    < design.wing.spar.diameter
        }) {
            return Err(Error::invalid(
                key.to_string(),
                mount.ring_angle,
                format!(
                    "puts wing {i}'s root {:.2} mm from wing {j}'s (at {:.4} rad), less than the \
                     spar's diameter ({:.2} mm) apart across the span: the two wings' flexures \
                     and spars would overlap",
                    1e3 * (height(other.ring_angle) - height(mount.ring_angle)).abs(),
                    other.ring_angle,
                    1e3 * design.wing.spar.diameter
                ),
            ));
        }
    }
    for (i, strut) in design.struts.iter().enumerate() {
        validate_strut(design, i, &strut.from, &strut.to)?;
    }
    Ok(())
}

fn validate_strut(design: &Design, i: usize, from: &StrutEnd, to: &StrutEnd) -> Result<()> {
    let mut wings_on = Vec::new();
    for (end_name, end) in [("from", from), ("to", to)] {
        let key = Dotted(Dotted("struts", i), end_name);
        match *end {
            StrutEnd::Ring { angle } => ring_angle(&Dotted(&key, "angle"), angle)?,
            StrutEnd::Wing {
                wing,
                position,
                offset,
            } => {
                let Some(mount) = design.wings.get(wing) else {
                    return Err(Error::invalid(
                        format!("{key}.wing"),
                        wing,
                        format!(
                            "must name one of the design's {} wings (0 to {})",
                            design.wings.len(),
                            design.wings.len().saturating_sub(1)
                        ),
                    ));
                };
                positive(Dotted(&key, "position"), position)?;
                if position > design.wing.span {
                    return Err(Error::invalid(
                        format!("{key}.position"),
                        position,
                        format!(
                            "must lie on the wing: at most wing.span ({} m) from the root",
                            design.wing.span
                        ),
                    ));
                }
                let flexure = design.wing_hinge.length;
                if mount.root == WingRoot::Hinged && position < flexure {
                    return Err(Error::invalid(
                        format!("{key}.position"),
                        position,
                        format!(
                            "must lie on the rigid wing, at least the flexure's length \
                             (wing_hinge.length = {flexure} m) from wing {wing}'s hinge: a strut \
                             on the flexure bends it sideways"
                        ),
                    ));
                }
                finite(Dotted(&key, "offset"), offset)?;
                if offset.abs() > design.wing.span {
                    return Err(Error::invalid(
                        format!("{key}.offset"),
                        offset,
                        "must be at most wing.span from the spar",
                    ));
                }
                if mount.root == WingRoot::Clamped && design.wing.segments > 1 && offset != 0.0 {
                    return Err(Error::invalid(
                        format!("{key}.offset"),
                        offset,
                        "must be 0 on a segmented (flexible) wing",
                    ));
                }
                wings_on.push(wing);
            }
        }
    }
    match wings_on.as_slice() {
        [] => {
            return Err(Error::invalid(
                format!("struts.{i}"),
                "ring to ring",
                "a strut must end on at least one wing",
            ));
        }
        [a, b] if a == b => {
            return Err(Error::invalid(
                format!("struts.{i}.to.wing"),
                b,
                "must be a different wing from struts.{i}.from.wing: a strut on one wing only \
                 stiffens it",
            ));
        }
        _ => {}
    }
    // A strut from a ring half to a wing hinged on that same half locks the wing.
    for (end_name, end, other) in [("from", from, to), ("to", to, from)] {
        if let (StrutEnd::Ring { angle }, StrutEnd::Wing { wing, .. }) = (end, other)
            && let Some(mount) = design.wings.get(*wing)
            && angle.sin().signum() == mount.ring_angle.sin().signum()
        {
            return Err(Error::invalid(
                format!("struts.{i}.{end_name}.angle"),
                angle,
                format!(
                    "must be on the other half of the ring from wing {wing}'s root: a strut to \
                     the same half cannot move the wing"
                ),
            ));
        }
    }
    let (Some(a), Some(b)) = (design.strut_end_point(from), design.strut_end_point(to)) else {
        return Ok(());
    };
    let length = (a[0] - b[0]).hypot(a[1] - b[1]);
    let min = 2.0 * design.strut_hinge.length;
    if length < min {
        return Err(Error::invalid(
            format!("struts.{i}"),
            format!("{length:.6} m long"),
            format!(
                "cannot close its loop: a strut must be longer than its two flexures \
                 (2 × strut_hinge.length = {min} m)"
            ),
        ));
    }
    // The strut must not pass through the hinge of a wing it drives: its lever
    // arm about the hinge would be zero.
    for &w in &wings_on {
        let Some(h) = design.wing_root(w) else {
            continue;
        };
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let lever = ((h[0] - a[0]) * dy - (h[1] - a[1]) * dx).abs() / length;
        if lever < 1e-3 * design.wing.span {
            return Err(Error::invalid(
                format!("struts.{i}"),
                format!("lever arm {lever:.2e} m about wing {w}'s root"),
                "cannot close its loop: the strut's line passes through the wing's hinge, so it \
                 cannot turn the wing",
            ));
        }
    }
    Ok(())
}
