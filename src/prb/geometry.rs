//! Where a mechanism's parts are in a configuration q (x, y, φ per body at
//! its centre of mass): world points of the bodies, the members between
//! their joints, the flexures' rotations and the actuator's ends, for
//! whoever draws or inspects the mechanism. SI units: m, rad.

use std::convert::Infallible;

use nalgebra::{DVector, SVector};

use crate::fe::{LocalLaw, corotational_energy, corotational_force};
use crate::mechanism::{BeamConnector, BodyRole, FlexureRating, Mechanism};
use crate::roots::illinois;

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
    /// Its body's index in the mechanism.
    pub body: usize,
    /// What the body is.
    pub role: BodyRole,
    /// Its two ends in the world, m.
    pub ends: [[f64; 2]; 2],
}

/// A flexure hinge in a configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flexure<'a> {
    /// Its joint's or connector's name ("wing 0 hinge", "strut 1 to
    /// flexure").
    pub name: &'a str,
    /// Its pivot in the world, m.
    pub point: [f64; 2],
    /// Its rotation (the relative rotation of its two bodies), rad.
    pub rotation: f64,
    /// Its peak surface bending stress, Pa: E t θ / (2 l) for a pin,
    /// 6 M / (w t²) from the larger end moment for a beam connector.
    pub stress: f64,
    /// The surface bending stress at each of its ends with the sign of its
    /// rotation or end moment, Pa (both the same for a pin): linear in a
    /// small motion, so that a steady cycle's peak follows from its sine and
    /// cosine parts.
    pub end_stress: [f64; 2],
    /// Its two ends in the world, m (both at the pivot for a pin).
    pub ends: [[f64; 2]; 2],
    /// Its axial force along its chord, N, tension positive (a beam
    /// connector's; 0 for a pin, whose force is a constraint's).
    pub axial_force: f64,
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
                body: b,
                role: body.role,
                ends: [world_point(mech, q, b, p0), world_point(mech, q, b, p1)],
            })
        })
        .collect();
    let pins = mech.joints.iter().filter_map(|j| {
        let rating = j.flexure.as_ref()?;
        let point = world_point(mech, q, j.body_a, j.point);
        let rotation = body_rotation(q, Some(j.body_a)) - body_rotation(q, j.body_b);
        let stress = rating.stress(rotation);
        Some(Flexure {
            name: &j.name,
            point,
            rotation,
            stress,
            end_stress: [stress.copysign(rotation); 2],
            ends: [point, point],
            axial_force: 0.0,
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
    let ([pa, pb], u) = beam_ends(mech, q, (c.body_a, c.point_a), (c.body_b, c.point_b));
    let (ra, rb) = (u[2], u[5]);
    let f = corotational_force(&c.law(), [c.point_a, c.point_b], &u);
    let chord = [pb[0] - pa[0], pb[1] - pa[1]];
    let length = chord[0].hypot(chord[1]);
    // The force on the second end along the chord: N e for a bar in
    // tension N.
    let axial_force = if length > 0.0 {
        (f[3] * chord[0] + f[4] * chord[1]) / length
    } else {
        0.0
    };
    let end_stress = [f[2], f[5]].map(|m| rating.stress_from_moment(m).copysign(m));
    Some(Flexure {
        name: &c.name,
        point: [0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1])],
        rotation: rb - ra,
        stress: end_stress[0].abs().max(end_stress[1].abs()),
        end_stress,
        ends: [pa, pb],
        axial_force,
        rating,
    })
}

/// Where the ends of a beam between point `pa` of body `a` and point `pb`
/// of body `b` (`None`: the ground) are in configuration `q` (m), and their
/// displacements from rest (u, v, θ at each end; m, rad).
fn beam_ends(
    mech: &Mechanism,
    q: &DVector<f64>,
    (a, pa): (usize, [f64; 2]),
    (b, pb): (Option<usize>, [f64; 2]),
) -> ([[f64; 2]; 2], SVector<f64, 6>) {
    let wa = world_point(mech, q, a, pa);
    let wb = b.map_or(pb, |b| world_point(mech, q, b, pb));
    let u = SVector::<f64, 6>::from([
        wa[0] - pa[0],
        wa[1] - pa[1],
        body_rotation(q, Some(a)),
        wb[0] - pb[0],
        wb[1] - pb[1],
        body_rotation(q, b),
    ]);
    ([wa, wb], u)
}

/// Each arc of `mech`'s ring super-element with its law, its ends at rest
/// (its nodes' centres, m) and their displacements in configuration `q`.
fn ring_arcs<'a>(
    mech: &'a Mechanism,
    q: &'a DVector<f64>,
) -> impl Iterator<Item = (LocalLaw, [[f64; 2]; 2], SVector<f64, 6>)> + 'a {
    mech.ring_element.iter().flat_map(move |ring| {
        ring.arc_bodies().map(move |(a, b, arc)| {
            let (pa, pb) = (mech.bodies[a].centre, mech.bodies[b].centre);
            let (_, u) = beam_ends(mech, q, (a, pa), (Some(b), pb));
            (arc.law(), [pa, pb], u)
        })
    })
}

/// The bending moment along each arc of `mech`'s ring super-element in
/// configuration `q`, in the order of its arcs; `None` for a mechanism
/// without the super-element. Between its nodes an arc carries no load but
/// its own inertia, which its Guyan mass leaves to the nodes, so its moment
/// is the statics of its end forces (`arc_moment`).
pub fn ring_arc_moments(mech: &Mechanism, q: &DVector<f64>) -> Option<Vec<ArcMoment>> {
    let ring = mech.ring_element.as_ref()?;
    let angles: Vec<f64> = ring.nodes.iter().map(|n| n.angle).collect();
    let chord = |p: [[f64; 2]; 2]| (p[1][1] - p[0][1]).atan2(p[1][0] - p[0][0]);
    let moments = ring_arcs(mech, q)
        .zip(crate::mechanism::ring_arcs(&angles))
        .map(|((law, x0, u), (_, _, a, b))| {
            let f = corotational_force(&law, x0, &u);
            // The arc turns with its chord; its shape stays the rest arc's.
            let moved = [
                [x0[0][0] + u[0], x0[0][1] + u[1]],
                [x0[1][0] + u[3], x0[1][1] + u[4]],
            ];
            let radius = x0[0][0].hypot(x0[0][1]);
            arc_moment(radius, (a, b), chord(moved) - chord(x0), &f)
        })
        .collect();
    Some(moments)
}

/// The largest bending moment along the ring super-element in
/// configuration `q`, N m; `None` for a mechanism without the
/// super-element: at a node or where the moment turns within an arc
/// ([`ring_arc_moments`]).
pub fn ring_peak_moment(mech: &Mechanism, q: &DVector<f64>) -> Option<f64> {
    ring_arc_moments(mech, q).map(|arcs| arcs.iter().map(ArcMoment::peak).fold(0.0, f64::max))
}

/// The bending moment along a ring arc, N m: M(ψ) = `constant` +
/// `cos` cos ψ + `sin` sin ψ for ψ from `from` to `to` (rad, the arc's rest
/// angles about the ring's centre).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcMoment {
    /// The arc's first end, rad.
    pub from: f64,
    /// The arc's second end, rad.
    pub to: f64,
    /// The constant term, N m.
    pub constant: f64,
    /// The coefficient of cos ψ, N m.
    pub cos: f64,
    /// The coefficient of sin ψ, N m.
    pub sin: f64,
}

/// The grid, rad, on which [`ArcMoment::peak_over_cycle`] brackets the
/// turning points of the cycle's moment amplitude along an arc.
const CYCLE_PEAK_GRID: f64 = std::f64::consts::PI / 128.0;

impl ArcMoment {
    /// M(ψ), N m.
    pub fn at(&self, psi: f64) -> f64 {
        let (s, c) = psi.sin_cos();
        self.constant + self.cos * c + self.sin * s
    }

    /// The largest |M| along the arc, N m: at an end or at ψ =
    /// atan2(sin, cos) or that plus π, where M turns.
    pub fn peak(&self) -> f64 {
        let mut peak = self.at(self.from).abs().max(self.at(self.to).abs());
        let turning = self.sin.atan2(self.cos);
        for k in -2..=2 {
            for extreme in [turning, turning + std::f64::consts::PI] {
                let psi = extreme + 2.0 * std::f64::consts::PI * f64::from(k);
                if psi > self.from && psi < self.to {
                    peak = peak.max(self.at(psi).abs());
                }
            }
        }
        peak
    }

    /// The largest |M| along the arc over a harmonic cycle whose moment is
    /// M(ψ, t) = `self`(ψ) sin ωt + `quadrature`(ψ) cos ωt (the same arc),
    /// N m: at each ψ the cycle's peak is the amplitude
    /// a(ψ) = |(M_s(ψ), M_c(ψ))|, largest at an end or where a² turns.
    /// a² is a trigonometric polynomial of degree two in ψ, so a²′ has at
    /// most four zeros in a turn; they are bracketed on a grid of π/128 rad
    /// and found by regula falsi ([`illinois`]). A maximum of a² missed between
    /// two zeros within one grid cell lies above the cell's ends by under
    /// (π/128)³ ≈ 1.5·10⁻⁵ of the largest a² over the whole turn (not only
    /// over the arc). The ends are taken in ascending order.
    pub fn peak_over_cycle(&self, quadrature: &ArcMoment) -> f64 {
        let (from, to) = (self.from.min(self.to), self.from.max(self.to));
        let amplitude = |psi: f64| self.at(psi).hypot(quadrature.at(psi));
        // ½ (a²)′ = M_s M_s′ + M_c M_c′.
        let slope = |psi: f64| {
            let (s, c) = psi.sin_cos();
            let turn = |m: &ArcMoment| m.sin * c - m.cos * s;
            self.at(psi) * turn(self) + quadrature.at(psi) * turn(quadrature)
        };
        let span = to - from;
        let cells = ((span / CYCLE_PEAK_GRID).ceil() as usize).clamp(1, 4096);
        let step = span / cells as f64;
        // To the last few bits of ψ.
        let tolerance = 4.0 * f64::EPSILON * from.abs().max(to.abs()).max(1.0);
        let mut peak = amplitude(from).max(amplitude(to));
        let (mut x0, mut g0) = (from, slope(from));
        for k in 1..=cells {
            let x1 = if k == cells {
                to
            } else {
                from + step * k as f64
            };
            let g1 = slope(x1);
            if g0 > 0.0 && g1 <= 0.0 {
                let Ok(turn) = illinois((x0, g0), (x1, g1), tolerance, |x| {
                    Ok::<_, Infallible>(slope(x))
                });
                peak = peak.max(amplitude(turn));
            }
            (x0, g0) = (x1, g1);
        }
        peak
    }
}

/// The moment along a ring arc of `radius` (m) from angle `a` to `b` (rad,
/// the arc's rest angles about the ring's centre) turned by `turn` rad,
/// held by the end forces `f` (Fx, Fy, M on its first end, then on its
/// second; N, N m, world axes). Cut at ψ, the piece from ψ to b is held by
/// the second end's forces: M(ψ) = M_b + d(ψ) × F_b, d = p_b − p(ψ). With
/// G = F_b turned back by `turn` into the rest arc's axes,
/// M(ψ) = C + A cos ψ + B sin ψ, A = −R G_y, B = R G_x.
pub fn arc_moment(radius: f64, (a, b): (f64, f64), turn: f64, f: &SVector<f64, 6>) -> ArcMoment {
    let (s, c) = turn.sin_cos();
    let g = [c * f[3] + s * f[4], -s * f[3] + c * f[4]];
    ArcMoment {
        from: a,
        to: b,
        constant: f[5] + radius * b.cos() * g[1] - radius * b.sin() * g[0],
        cos: -radius * g[1],
        sin: radius * g[0],
    }
}

/// Where a mechanism's strain energy sits in a configuration, J.
#[derive(Debug, Clone, PartialEq)]
pub struct StrainEnergies {
    /// The ring's: its super-element's arcs, or the two halves' bushing.
    pub ring: f64,
    /// Each flexure's (a joint's spring or a beam connector's), by name.
    pub flexures: Vec<(String, f64)>,
    /// The other springs' (the joints of a flexible wing's segments).
    pub other: f64,
}

impl StrainEnergies {
    /// The whole strain energy, J.
    pub fn total(&self) -> f64 {
        self.ring + self.other + self.flexures.iter().map(|(_, e)| e).sum::<f64>()
    }
}

/// The strain energy of each elastic part of `mech` in configuration `q`.
pub fn strain_energies(mech: &Mechanism, q: &DVector<f64>) -> StrainEnergies {
    let mut out = StrainEnergies {
        ring: 0.0,
        flexures: Vec::new(),
        other: 0.0,
    };
    for j in &mech.joints {
        let rel = body_rotation(q, Some(j.body_a)) - body_rotation(q, j.body_b);
        let e = 0.5 * j.stiffness * rel * rel;
        if j.flexure.is_some() {
            out.flexures.push((j.name.clone(), e));
        } else {
            out.other += e;
        }
    }
    for c in &mech.connectors {
        let (_, u) = beam_ends(mech, q, (c.body_a, c.point_a), (c.body_b, c.point_b));
        let e = corotational_energy(&c.law(), [c.point_a, c.point_b], &u);
        if c.flexure.is_some() {
            out.flexures.push((c.name.clone(), e));
        } else {
            out.other += e;
        }
    }
    out.ring += ring_arcs(mech, q)
        .map(|(law, x0, u)| corotational_energy(&law, x0, &u))
        .sum::<f64>();
    for bu in &mech.bushings {
        // The two halves' ring: the relative motion (dx, dy in the second
        // body's frame, dφ) of the bushing's point, as the solver's.
        let a = world_point(mech, q, bu.body_a, bu.point);
        let b = bu
            .body_b
            .map_or(bu.point, |b| world_point(mech, q, b, bu.point));
        let phi_b = body_rotation(q, bu.body_b);
        let (sin, cos) = phi_b.sin_cos();
        let w = [a[0] - b[0], a[1] - b[1]];
        let d = [
            cos * w[0] + sin * w[1],
            -sin * w[0] + cos * w[1],
            body_rotation(q, Some(bu.body_a)) - phi_b,
        ];
        let mut e = 0.0;
        for r in 0..3 {
            for c in 0..3 {
                e += 0.5 * d[r] * bu.stiffness[r][c] * d[c];
            }
        }
        out.ring += e;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Timoshenko's ring under a diametral load P (along y, at ±90°):
    /// M(ψ) = P R (1/π − ½ cos ψ) from the equator, held at ψ = 60° by the
    /// ring's constant internal force (0, P/2). The arc from −60° to 60°
    /// bends most at the equator, P R (½ − 1/π), where no node is; and so
    /// turned by 0.3 rad with its forces.
    #[test]
    fn an_arcs_peak_moment_can_lie_between_its_nodes() {
        let (p, r) = (2.0, 0.015);
        let b = std::f64::consts::FRAC_PI_3;
        let at_b = p * r * (1.0 / std::f64::consts::PI - 0.5 * b.cos());
        let equator = p * r * (0.5 - 1.0 / std::f64::consts::PI);
        for turn in [0.0_f64, 0.3] {
            let (s, c) = turn.sin_cos();
            let force = [-s * 0.5 * p, c * 0.5 * p];
            let f = SVector::<f64, 6>::from([0.0, 0.0, 0.0, force[0], force[1], at_b]);
            let peak = arc_moment(r, (-b, b), turn, &f).peak();
            assert!(
                (peak - equator).abs() < 1e-12 * equator,
                "{peak} vs {equator}"
            );
        }
        // Over the loaded half, from −90° to 90°, the load points bend most.
        let f =
            SVector::<f64, 6>::from([0.0, 0.0, 0.0, 0.0, 0.5 * p, p * r / std::f64::consts::PI]);
        let peak = arc_moment(r, (-2.0 * b * 0.75, 2.0 * b * 0.75), 0.0, &f).peak();
        let load_point = p * r / std::f64::consts::PI;
        assert!(
            (peak - load_point).abs() < 1e-12 * load_point,
            "{peak} vs {load_point}"
        );
    }

    /// The cycle's peak moment along an arc against a brute-force search
    /// over 3600 instants and 2000 points of the arc: never below it, and
    /// above it by no more than the grid's misses (2·10⁻⁶).
    #[test]
    fn an_arcs_peak_over_a_cycle_is_the_largest_amplitude_along_it() {
        let arcs = [
            ((-0.7, 0.8), [0.3, -1.2, 0.5], [-0.9, 0.4, 1.1]),
            ((0.1, 1.6), [1.0, 0.2, -0.3], [0.05, 1.0, 0.7]),
            ((2.0, 2.2), [-0.2, 0.9, 0.9], [0.8, -0.1, 0.3]),
            ((-1.5, 0.0), [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            // |cos ψ| over four radians: two maxima inside, at 0 and π.
            ((-0.5, 3.5), [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]),
            // A short arc whose maximum, at 0, is inside it.
            ((-0.05, 0.04), [0.0, 1.0, 0.0], [0.0, 0.0, 0.3]),
        ];
        for ((from, to), s, c) in arcs {
            let moment = |m: [f64; 3]| ArcMoment {
                from,
                to,
                constant: m[0],
                cos: m[1],
                sin: m[2],
            };
            let (sin, cos) = (moment(s), moment(c));
            let mut brute: f64 = 0.0;
            for j in 0..=2000 {
                let psi = from + (to - from) * f64::from(j) / 2000.0;
                for k in 0..3600 {
                    let (a, b) = (2.0 * std::f64::consts::PI * f64::from(k) / 3600.0).sin_cos();
                    brute = brute.max((sin.at(psi) * a + cos.at(psi) * b).abs());
                }
            }
            let peak = sin.peak_over_cycle(&cos);
            assert!(peak >= brute - 1e-12, "{peak} below {brute}");
            assert!(peak <= brute * (1.0 + 2e-6), "{peak} above {brute}");
        }
    }
}
