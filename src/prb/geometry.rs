//! Where a mechanism's parts are in a configuration q (x, y, φ per body at
//! its centre of mass): world points of the bodies, the members between
//! their joints, the flexures' rotations and the actuator's ends, for
//! whoever draws or inspects the mechanism. SI units: m, rad.

use nalgebra::{DVector, SVector};

use crate::fe::corotational_with;
use crate::mechanism::{BeamConnector, BodyRole, FlexureRating, Mechanism};

/// World position (m) of the point `p` (m, at rest) carried by body `b` in
/// configuration `q`; `p` itself where `b` or `q` does not have that body.
pub fn world_point(mech: &Mechanism, q: &DVector<f64>, b: usize, p: [f64; 2]) -> [f64; 2] {
    let Some(body) = mech.bodies.get(b) else {
        return p;
    };
    if q.len() < 3 * b + 3 {
        return p;
    }
    let (sin, cos) = q[3 * b + 2].sin_cos();
    let s = [p[0] - body.centre[0], p[1] - body.centre[1]];
    [
        q[3 * b] + cos * s[0] - sin * s[1],
        q[3 * b + 1] + sin * s[0] + cos * s[1],
    ]
}

/// Body `b`'s rotation from rest in `q`, rad (0 for the ground or a body
/// `q` does not have).
pub fn body_rotation(q: &DVector<f64>, b: Option<usize>) -> f64 {
    b.and_then(|b| q.get(3 * b + 2)).copied().unwrap_or(0.0)
}

/// The configuration at rest: every body at its centre, unturned.
pub fn rest_configuration(mech: &Mechanism) -> DVector<f64> {
    DVector::from_iterator(
        mech.coordinate_count(),
        mech.bodies
            .iter()
            .flat_map(|b| [b.centre[0], b.centre[1], 0.0]),
    )
}

/// A rigid member drawn between two of its joints: a wing segment (from
/// its proximal joint to the next segment's joint or the tip) or a strut.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Member {
    /// What the body is.
    pub role: BodyRole,
    /// Its two ends in the world, m.
    pub ends: [[f64; 2]; 2],
}

/// A flexure hinge in a configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flexure<'a> {
    /// Its pivot in the world, m.
    pub point: [f64; 2],
    /// Its rotation (the relative rotation of its two bodies), rad.
    pub rotation: f64,
    /// Its peak surface bending stress, Pa: E t θ / (2 l) for a pin,
    /// 6 M / (w t²) from the larger end moment for a beam connector.
    pub stress: f64,
    /// Its two ends in the world, m (both at the pivot for a pin).
    pub ends: [[f64; 2]; 2],
    /// Its bending limits.
    pub rating: &'a FlexureRating,
}

/// The mechanism's parts in configuration `q`.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose<'a> {
    /// The actuator's two points, m (none without an actuator).
    pub actuator: Option<[[f64; 2]; 2]>,
    /// The change of the actuator points' distance from rest, m.
    pub stroke: f64,
    /// The midpoint of the actuator's points, m: where the ring's centre is.
    pub ring_centre: [f64; 2],
    /// The mean rotation of the actuator's two bodies, rad: the ring's.
    pub ring_rotation: f64,
    /// The wing segments and struts.
    pub members: Vec<Member>,
    /// The flexure hinges.
    pub flexures: Vec<Flexure<'a>>,
}

/// The parts of `mech` in configuration `q` (at rest where `q` does not fit
/// the mechanism).
pub fn pose<'a>(mech: &'a Mechanism, q: &DVector<f64>) -> Pose<'a> {
    let rest;
    let q = if q.len() == mech.coordinate_count() {
        q
    } else {
        rest = rest_configuration(mech);
        &rest
    };
    let actuator = mech.actuator.as_ref().map(|a| {
        let pa = world_point(mech, q, a.body_a, a.point_a);
        let pb = a
            .body_b
            .map_or(a.point_b, |b| world_point(mech, q, b, a.point_b));
        [pa, pb]
    });
    let (stroke, ring_centre, ring_rotation) = match (&mech.actuator, actuator) {
        (Some(a), Some([pa, pb])) => {
            let length = (pa[0] - pb[0]).hypot(pa[1] - pb[1]);
            let rest_length = (a.point_a[0] - a.point_b[0]).hypot(a.point_a[1] - a.point_b[1]);
            (
                length - rest_length,
                [0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])],
                0.5 * (body_rotation(q, Some(a.body_a)) + body_rotation(q, a.body_b)),
            )
        }
        _ => (0.0, [0.0, 0.0], 0.0),
    };
    let members = mech
        .bodies
        .iter()
        .enumerate()
        .filter_map(|(b, body)| {
            let [p0, p1] = body.ends?;
            Some(Member {
                role: body.role,
                ends: [world_point(mech, q, b, p0), world_point(mech, q, b, p1)],
            })
        })
        .collect();
    let pins = mech.joints.iter().filter_map(|j| {
        let rating = j.flexure.as_ref()?;
        let point = world_point(mech, q, j.body_a, j.point);
        let rotation = body_rotation(q, Some(j.body_a)) - body_rotation(q, j.body_b);
        Some(Flexure {
            point,
            rotation,
            stress: rating.stress(rotation),
            ends: [point, point],
            rating,
        })
    });
    let beams = mech
        .connectors
        .iter()
        .filter_map(|c| connector_flexure(mech, q, c));
    let flexures = pins.chain(beams).collect();
    Pose {
        actuator,
        stroke,
        ring_centre,
        ring_rotation,
        members,
        flexures,
    }
}

/// A beam connector standing for a flexure, in configuration `q`.
fn connector_flexure<'a>(
    mech: &Mechanism,
    q: &DVector<f64>,
    c: &'a BeamConnector,
) -> Option<Flexure<'a>> {
    let rating = c.flexure.as_ref()?;
    let pa = world_point(mech, q, c.body_a, c.point_a);
    let pb = c
        .body_b
        .map_or(c.point_b, |b| world_point(mech, q, b, c.point_b));
    let (ra, rb) = (body_rotation(q, Some(c.body_a)), body_rotation(q, c.body_b));
    let u = SVector::<f64, 6>::from([
        pa[0] - c.point_a[0],
        pa[1] - c.point_a[1],
        ra,
        pb[0] - c.point_b[0],
        pb[1] - c.point_b[1],
        rb,
    ]);
    let (f, _) = corotational_with(&c.law(), [c.point_a, c.point_b], &u);
    Some(Flexure {
        point: [0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])],
        rotation: rb - ra,
        stress: rating.stress_from_moment(f[2].abs().max(f[5].abs())),
        ends: [pa, pb],
        rating,
    })
}
