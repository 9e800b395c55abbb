//! Design checks: whether a design could be built and whether the PRB
//! model holds for it, rule by rule, each with its value, its limit, its
//! margin and a verdict.
//!
//! The checks run in the attached-ring PRB model with beam flexures (the
//! model that agrees with the beam model and gives every flexure its end
//! moments and axial force), whatever model the design names:
//!
//! - **stress**: the peak surface bending stress 6 M / (w t²) of every
//!   flexure from the larger of its end moments, and of the ring from the
//!   largest moment along it (at a node or between two, from its arcs' end
//!   forces), over the steady cycle at the design's drive
//!   frequency and force (the linear model's response, whose peaks follow
//!   exactly from four instants: [`steady_cycle`]) and over
//!   the nonlinear start-up from rest (0.5 s at the drive frequency, which
//!   ends in the nonlinear steady cycle where the design's quality factor is
//!   below about 10), against the material's allowed stress (a warning above
//!   80 % of it);
//! - **buckling** of each strut flexure: Euler's load of a clamped–pinned
//!   strip, π² E I / (0.699 l)² (Timoshenko & Gere, §2.4), over the largest
//!   compressive force in it over both, at least 3;
//! - **clearance** between the spars of two wings (but two pointing opposite
//!   ways from one root), and between a wing's spar and a strut not
//!   attached to it, over the nonlinear start-up: the
//!   closest approach of their centre lines less their radii, at least 0
//!   (a warning below 0.5 mm);
//! - **validity of the PRB model**: a strut's lever on its wing (its
//!   distance from the root) at least the wing flexure's length (else the
//!   strut would push on the flexure itself; a warning below five times);
//!   the ring's share of the strain energy in the flapping mode (a warning
//!   below 60 %: the paper's premise is a ring resonator); the ring's
//!   largest stroke over its radius (thin-ring theory is linear: a warning
//!   above 5 %, a failure above 10 %);
//! - **mass** of the vehicle (bodies and ring; the flexures are massless in
//!   the model, about a milligram each) against a target, 4 g by default.

use nalgebra::DVector;
use serde::Serialize;

use super::{Linearised, PrbStartUp, START_UP_SECONDS, StartUp};
use crate::design::{Design, FlexureModel, PrbModel, StrutEnd, WingRoot};
use crate::error::{Error, Result};
use crate::mechanism::{BodyRole, Mechanism};
use crate::prb::{
    ArcMoment, Pose, modal_harmonic_solution, pose, rest_configuration, ring_arc_moments,
    ring_peak_moment, row_dot, strain_energies,
};

/// The vehicle's mass target of the paper's micro air vehicle, kg.
pub const DEFAULT_MASS_TARGET: f64 = 0.004;

/// Stress above this share of the allowed stress is a warning.
pub const STRESS_CAUTION: f64 = 0.8;

/// The least ratio of a strut flexure's Euler load to its largest
/// compressive force.
pub const BUCKLING_MARGIN: f64 = 3.0;

/// Effective length factor of a clamped–pinned column (Timoshenko & Gere):
/// P_cr = π² E I / (0.699 l)² = 20.19 E I / l².
pub const CLAMPED_PINNED_LENGTH_FACTOR: f64 = 0.699;

/// Clearance below this is a warning, m.
pub const CLEARANCE_CAUTION: f64 = 0.5e-3;

/// A strut lever below this many wing flexure lengths is a warning.
pub const LEVER_CAUTION: f64 = 5.0;

/// The ring's least share of the flapping mode's strain energy for a ring
/// resonator.
pub const RING_ENERGY_SHARE: f64 = 0.6;

/// The ring's stroke over its radius above which thin-ring theory fails,
/// and above which it is a warning.
pub const RING_STROKE_LIMIT: f64 = 0.10;
/// See [`RING_STROKE_LIMIT`].
pub const RING_STROKE_CAUTION: f64 = 0.05;

/// The largest body coordinate of a mode or of the linear steady response
/// scaled down to evaluate its energies, stresses and forces, rad or m
/// (small, so that they are the linear model's).
const ENERGY_PROBE_ROTATION: f64 = 1e-6;

/// What a check is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    /// A flexure's peak bending stress over the steady cycle.
    FlexureStressSteady,
    /// A flexure's peak bending stress over the start-up.
    FlexureStressStartUp,
    /// The ring's peak bending stress over the steady cycle.
    RingStressSteady,
    /// The ring's peak bending stress over the start-up.
    RingStressStartUp,
    /// A strut flexure's Euler load over its largest compressive force.
    StrutBuckling,
    /// The closest approach of two wings' spars.
    WingClearance,
    /// The closest approach of a wing's spar and a strut.
    WingStrutClearance,
    /// A strut's lever on its wing over the wing flexure's length.
    StrutLever,
    /// The ring's share of the flapping mode's strain energy.
    RingEnergyShare,
    /// The ring's largest stroke over its radius.
    RingStroke,
    /// The vehicle's mass.
    VehicleMass,
}

impl Rule {
    /// The rule in words.
    pub fn title(self) -> &'static str {
        match self {
            Rule::FlexureStressSteady => "flexure stress, steady cycle",
            Rule::FlexureStressStartUp => "flexure stress, start-up",
            Rule::RingStressSteady => "ring stress, steady cycle",
            Rule::RingStressStartUp => "ring stress, start-up",
            Rule::StrutBuckling => "strut flexure buckling (Euler load / peak compression)",
            Rule::WingClearance => "clearance between wings",
            Rule::WingStrutClearance => "clearance between wing and strut",
            Rule::StrutLever => "strut lever / wing flexure length",
            Rule::RingEnergyShare => "ring's share of the flapping mode's strain energy",
            Rule::RingStroke => "ring stroke / radius",
            Rule::VehicleMass => "vehicle mass",
        }
    }

    /// The value's SI unit (empty for a ratio) and the display unit and
    /// scale.
    pub fn units(self) -> (&'static str, &'static str, f64) {
        match self {
            Rule::FlexureStressSteady
            | Rule::FlexureStressStartUp
            | Rule::RingStressSteady
            | Rule::RingStressStartUp => ("Pa", "MPa", 1e-6),
            Rule::WingClearance | Rule::WingStrutClearance => ("m", "mm", 1e3),
            Rule::StrutBuckling | Rule::StrutLever => ("", "", 1.0),
            Rule::RingEnergyShare | Rule::RingStroke => ("", "%", 100.0),
            Rule::VehicleMass => ("kg", "g", 1e3),
        }
    }
}

/// The part a check is about.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Part {
    /// The whole vehicle.
    Vehicle,
    /// The ring.
    Ring,
    /// A flexure, by its name in the mechanism ("wing 0 hinge", "strut 1
    /// to flexure").
    Flexure {
        /// Its name.
        name: String,
    },
    /// Two wings.
    Wings {
        /// Their indices in the design.
        wings: [usize; 2],
    },
    /// A wing and a strut.
    WingAndStrut {
        /// The wing's index.
        wing: usize,
        /// The strut's index.
        strut: usize,
    },
    /// A strut's end on a wing.
    StrutEnd {
        /// The strut's index.
        strut: usize,
        /// The wing's index.
        wing: usize,
    },
}

impl std::fmt::Display for Part {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Part::Vehicle => write!(f, "vehicle"),
            Part::Ring => write!(f, "ring"),
            Part::Flexure { name } => write!(f, "{name}"),
            Part::Wings { wings: [a, b] } => write!(f, "wings {a} and {b}"),
            Part::WingAndStrut { wing, strut } => write!(f, "wing {wing} and strut {strut}"),
            Part::StrutEnd { strut, wing } => write!(f, "strut {strut} on wing {wing}"),
        }
    }
}

/// A check's outcome.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Within the limit and the caution.
    Pass,
    /// Within the limit but near it, or a rule of the PRB model's premise
    /// broken.
    Warn,
    /// Beyond the limit.
    Fail,
}

/// Which side of its limit a value must lie on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// value ≤ limit; margin = limit / value.
    AtMost,
    /// value ≥ limit; margin = value / limit (clearance: value − limit, m).
    AtLeast,
}

/// One rule applied to one part.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// The rule.
    pub rule: Rule,
    /// The part.
    pub part: Part,
    /// The value, SI (the rule's unit, [`Rule::units`]).
    pub value: f64,
    /// The limit, SI.
    pub limit: f64,
    /// Which side of the limit the value must lie on.
    pub bound: Bound,
    /// How far inside the limit the value is: limit / value or value /
    /// limit (1: at the limit; above 1: inside); for a clearance, whose
    /// limit is zero, the clearance itself, m.
    pub margin: f64,
    /// Pass, warn or fail.
    pub verdict: Verdict,
}

impl Check {
    /// The check of `value` against `limit`: failing beyond it (or only
    /// warning where `breach` is [`Verdict::Warn`]), warning beyond
    /// `caution`.
    fn new(
        rule: Rule,
        part: Part,
        value: f64,
        limit: f64,
        bound: Bound,
        caution: Option<f64>,
        breach: Verdict,
    ) -> Check {
        let (beyond, near) = match bound {
            Bound::AtMost => (value > limit, caution.is_some_and(|c| value > c)),
            Bound::AtLeast => (value < limit, caution.is_some_and(|c| value < c)),
        };
        let margin = match (bound, limit == 0.0) {
            (Bound::AtLeast, true) => value,
            (Bound::AtMost, _) => limit / value,
            (Bound::AtLeast, false) => value / limit,
        };
        let verdict = if beyond || value.is_nan() {
            breach
        } else if near {
            Verdict::Warn
        } else {
            Verdict::Pass
        };
        Check {
            rule,
            part,
            value,
            limit,
            bound,
            margin,
            verdict,
        }
    }
}

/// What the checks are measured against.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CheckSettings {
    /// The vehicle's mass target, kg.
    pub mass_target: f64,
}

impl Default for CheckSettings {
    fn default() -> Self {
        CheckSettings {
            mass_target: DEFAULT_MASS_TARGET,
        }
    }
}

/// Every check of a design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignChecks {
    /// The drive frequency of the steady cycle and the start-up, Hz.
    pub drive_frequency_hz: f64,
    /// The checks, rule by rule.
    pub checks: Vec<Check>,
}

impl DesignChecks {
    /// How many checks have `verdict`.
    pub fn count(&self, verdict: Verdict) -> usize {
        self.checks.iter().filter(|c| c.verdict == verdict).count()
    }

    /// The checks, those that fail first, then those that warn, then those
    /// that pass, each in their order.
    pub fn worst_first(&self) -> Vec<&Check> {
        let mut rows: Vec<&Check> = self.checks.iter().collect();
        rows.sort_by_key(|c| std::cmp::Reverse(c.verdict));
        rows
    }

    /// The worst verdict.
    pub fn verdict(&self) -> Verdict {
        self.checks
            .iter()
            .map(|c| c.verdict)
            .max()
            .unwrap_or(Verdict::Pass)
    }
}

/// The largest values over a run, per part.
struct Extremes {
    /// Per flexure of the pose, in its order: peak stress, Pa.
    flexure_stress: Vec<f64>,
    /// Per flexure: the largest compressive force, N (0: never in
    /// compression).
    compression: Vec<f64>,
    /// The ring's peak bending stress, Pa.
    ring_stress: f64,
    /// The ring's largest |stroke|, m.
    stroke: f64,
    /// Per pair of members' parts: the closest approach of their centre
    /// lines, m.
    approach: Vec<f64>,
}

impl Extremes {
    /// The steady cycle of an undamped drive at resonance, which has none:
    /// its amplitude grows without bound, and so every stress, force and
    /// the stroke.
    fn unbounded(&mut self) {
        self.flexure_stress.fill(f64::INFINITY);
        self.compression.fill(f64::INFINITY);
        self.ring_stress = f64::INFINITY;
        self.stroke = f64::INFINITY;
    }
}

/// Whether the drive at `drive_hz` meets an elastic mode that the actuator
/// excites with no damping at all: then there is no steady cycle (the
/// linear response's amplitude grows without bound; only the round-off of
/// the solve keeps it finite).
fn drives_an_undamped_resonance(lin: &Linearised, drive_hz: f64) -> bool {
    !lin.linear.is_damped()
        && lin.modal.elastic().any(|m| {
            (m.frequency_hz / drive_hz - 1.0).abs() < UNDAMPED_RESONANCE
                && m.actuator_participation > 0.0
        })
}

/// How close (relative) an undamped drive must come to an eigenfrequency
/// to count as at resonance.
const UNDAMPED_RESONANCE: f64 = 1e-6;

/// The scale that brings a linear motion whose largest coordinate is
/// `largest` (m or rad) down to `ENERGY_PROBE_ROTATION`, where what is
/// evaluated (stresses, forces, the stroke) is the linear model's; 1 for
/// no motion. Divide what is evaluated there by it.
pub fn probe_scale(largest: f64) -> f64 {
    if largest > 0.0 {
        ENERGY_PROBE_ROTATION / largest
    } else {
        1.0
    }
}

/// The steady cycle of `lin` (in its own PRB model) at `drive_hz`; `None`
/// at an undamped resonance, which has none.
///
/// The linear response is q(t) = q₀ + Q_s sin ωt + Q_c cos ωt, and every
/// quantity bounded here is linear in it: a flexure's end stresses and
/// axial force, the stroke, and the coefficients of the moment along each
/// ring arc. So each is y(t) = y_s sin ωt + y_c cos ωt, with its peak over
/// the cycle |(y_s, y_c)|. Each of y_s and y_c is the odd part of the
/// mechanism's own (nonlinear) functions at a small multiple of the motion
/// ([`probe_scale`]), (y(q₀ + s Q) − y(q₀ − s Q)) / 2s, from four instants
/// (q₀ ± s Q_s, q₀ ± s Q_c): a large rotation superposed linearly would
/// stretch the flexures, and the odd part cancels the quadratic terms (the
/// shortening of a bent flexure's chord), which at the probe's scale
/// reached 0.2 % of a strut flexure's axial force.
pub fn steady_cycle(lin: &Linearised, drive_hz: f64) -> Result<Option<SteadyCycle>> {
    if drives_an_undamped_resonance(lin, drive_hz) {
        return Ok(None);
    }
    let x = modal_harmonic_solution(&lin.linear, &lin.modal, lin.force_amplitude(), drive_hz)?;
    Ok(Some(cycle_of(&lin.mechanism, &lin.linear, &x)))
}

/// The steady cycle of `mech` (linearised as `linear`) whose response has
/// the complex amplitude `x` (independent coordinates), as
/// [`steady_cycle`] finds it.
pub(super) fn cycle_of(
    mech: &Mechanism,
    linear: &crate::prb::LinearModel,
    x: &DVector<num_complex::Complex64>,
) -> SteadyCycle {
    let forced = linear.to_body_complex(x);
    let rest = rest_configuration(mech);
    let scale = probe_scale(forced.iter().map(|z| z.norm()).fold(0.0, f64::max));
    let instant = |part: fn(&num_complex::Complex64) -> f64, sign: f64| {
        DVector::from_iterator(
            rest.len(),
            rest.iter()
                .zip(forced.iter())
                .map(|(r, z)| r + sign * scale * part(z)),
        )
    };
    // q₀ + s Q_s, q₀ − s Q_s, q₀ + s Q_c, q₀ − s Q_c.
    let instants = [
        instant(|z| z.re, 1.0),
        instant(|z| z.re, -1.0),
        instant(|z| z.im, 1.0),
        instant(|z| z.im, -1.0),
    ];
    let odd = |plus: f64, minus: f64| 0.5 * (plus - minus) / scale;
    let poses = instants.each_ref().map(|q| pose(mech, q));
    let [sp, sm, cp, cm] = &poses;
    let peak = |y: &dyn Fn(&Pose) -> f64| odd(y(sp), y(sm)).hypot(odd(y(cp), y(cm)));
    let mut cycle = SteadyCycle {
        flexure_stress: Vec::with_capacity(sp.flexures.len()),
        flexure_force: Vec::with_capacity(sp.flexures.len()),
        ring_stress: 0.0,
        stroke: peak(&|p| p.stroke),
        wing_rotation: linear
            .wing_root_rows
            .iter()
            .map(|row| row_dot(row, x).norm())
            .collect(),
    };
    for i in 0..sp.flexures.len() {
        let end = |e: usize| peak(&|p| p.flexures.get(i).map_or(0.0, |f| f.end_stress[e]));
        cycle.flexure_stress.push(max_keeping_nan(end(0), end(1)));
        cycle
            .flexure_force
            .push(peak(&|p| p.flexures.get(i).map_or(0.0, |f| f.axial_force)));
    }
    if let Some(ring) = &mech.ring {
        let arcs = instants.each_ref().map(|q| ring_arc_moments(mech, q));
        cycle.ring_stress = match arcs {
            [Some(sp), Some(sm), Some(cp), Some(cm)] => {
                let odd_arc = |plus: &ArcMoment, minus: &ArcMoment| ArcMoment {
                    constant: odd(plus.constant, minus.constant),
                    cos: odd(plus.cos, minus.cos),
                    sin: odd(plus.sin, minus.sin),
                    ..*plus
                };
                let moment = (0..sp.len())
                    .map(|k| odd_arc(&sp[k], &sm[k]).peak_over_cycle(&odd_arc(&cp[k], &cm[k])));
                moment.fold(0.0, max_keeping_nan) / ring.section_modulus
            }
            _ => ring.stress(cycle.stroke),
        };
    }
    cycle
}

/// The larger of `a` and `b`, or NaN where either is: a stress that could
/// not be evaluated must not pass for zero.
fn max_keeping_nan(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// The linear model's steady cycle at the drive frequency, part by part:
/// what the explorer shows for a part the pointer is over.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyCycle {
    /// Per flexure, in the order of [`crate::prb::pose`]'s flexures: its
    /// peak bending stress over the cycle, Pa.
    pub flexure_stress: Vec<f64>,
    /// Per flexure: the amplitude of its axial force over the cycle, N,
    /// which is its largest tension and its largest compression (a beam
    /// connector's; 0 for a pin, whose force is a constraint's).
    pub flexure_force: Vec<f64>,
    /// The ring's peak bending stress over the cycle, Pa (0 without a
    /// ring): from its arcs' end forces, at the nodes and between them, in
    /// the attached-ring model; from the stroke (Roark) in the paper's.
    pub ring_stress: f64,
    /// The amplitude of the ring's stroke, m.
    pub stroke: f64,
    /// Per wing: its root rotation's amplitude, rad.
    pub wing_rotation: Vec<f64>,
}

/// The ring's peak bending stress in configuration `q` (its `pose`), Pa:
/// from its arcs' end forces, at the nodes and between them, in the
/// attached-ring model; from the stroke (Roark) in the paper's; `None`
/// without a ring.
pub fn ring_bending_stress(mech: &Mechanism, q: &DVector<f64>, pose: &Pose) -> Option<f64> {
    let ring = mech.ring.as_ref()?;
    let stress = ring_peak_moment(mech, q)
        .map_or_else(|| ring.stress(pose.stroke), |m| m / ring.section_modulus);
    Some(stress.abs())
}

/// A pair of parts whose clearance is checked: the members of each (their
/// indices in a pose's members) and the sum of their radii.
struct Pair {
    part: Part,
    rule: Rule,
    first: Vec<usize>,
    second: Vec<usize>,
    radii: f64,
}

/// The pairs of parts whose clearance is checked: every two wings, and
/// every wing with every strut not attached to it.
fn clearance_pairs(design: &Design, mech: &Mechanism) -> Vec<Pair> {
    // The members of a pose are the bodies with ends, in order.
    let members_of = |want: &dyn Fn(BodyRole) -> bool| -> Vec<usize> {
        mech.bodies
            .iter()
            .filter(|b| b.ends.is_some())
            .enumerate()
            .filter(|(_, b)| want(b.role))
            .map(|(m, _)| m)
            .collect()
    };
    let wing = |w: usize| members_of(&|r| r.wing() == Some(w));
    let strut = |s: usize| members_of(&|r| r.strut() == Some(s));
    let spar = 0.5 * design.wing.spar.diameter;
    let rod = 0.5 * design.strut.diameter;
    let mut pairs = Vec::new();
    for a in 0..design.wings.len() {
        for b in a + 1..design.wings.len() {
            // Two wings pointing opposite ways from one root (Design 1's
            // clamped pair) meet there by design.
            let (wa, wb) = (&design.wings[a], &design.wings[b]);
            let (ra, rb) = (
                design.ring_point(wa.ring_angle),
                design.ring_point(wb.ring_angle),
            );
            if wa.side != wb.side && (ra[0] - rb[0]).hypot(ra[1] - rb[1]) < 2.0 * spar {
                continue;
            }
            pairs.push(Pair {
                part: Part::Wings { wings: [a, b] },
                rule: Rule::WingClearance,
                first: wing(a),
                second: wing(b),
                radii: 2.0 * spar,
            });
        }
        for (s, mount) in design.struts.iter().enumerate() {
            let attached = [&mount.from, &mount.to]
                .iter()
                .any(|end| matches!(end, StrutEnd::Wing { wing, .. } if *wing == a));
            if !attached {
                pairs.push(Pair {
                    part: Part::WingAndStrut { wing: a, strut: s },
                    rule: Rule::WingStrutClearance,
                    first: wing(a),
                    second: strut(s),
                    radii: spar + rod,
                });
            }
        }
    }
    pairs
}

/// The closest distance between the segments `a` and `b` (m); 0 where
/// they cross.
pub fn segment_distance(a: [[f64; 2]; 2], b: [[f64; 2]; 2]) -> f64 {
    let cross = |o: [f64; 2], p: [f64; 2], q: [f64; 2]| {
        (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])
    };
    let (d1, d2) = (cross(b[0], b[1], a[0]), cross(b[0], b[1], a[1]));
    let (d3, d4) = (cross(a[0], a[1], b[0]), cross(a[0], a[1], b[1]));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return 0.0;
    }
    let to_segment = |p: [f64; 2], s: [[f64; 2]; 2]| {
        let d = [s[1][0] - s[0][0], s[1][1] - s[0][1]];
        let length2 = d[0] * d[0] + d[1] * d[1];
        let t = if length2 > 0.0 {
            (((p[0] - s[0][0]) * d[0] + (p[1] - s[0][1]) * d[1]) / length2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p[0] - s[0][0] - t * d[0]).hypot(p[1] - s[0][1] - t * d[1])
    };
    to_segment(a[0], b)
        .min(to_segment(a[1], b))
        .min(to_segment(b[0], a))
        .min(to_segment(b[1], a))
}

impl Extremes {
    fn new(flexures: usize, pairs: usize) -> Extremes {
        Extremes {
            flexure_stress: vec![0.0; flexures],
            compression: vec![0.0; flexures],
            ring_stress: 0.0,
            stroke: 0.0,
            approach: vec![f64::INFINITY; pairs],
        }
    }

    /// Takes in the configuration `q` of `mech`, its stresses, forces and
    /// stroke.
    fn add(&mut self, mech: &Mechanism, pairs: &[Pair], q: &DVector<f64>) {
        let p = pose(mech, q);
        for (i, f) in p.flexures.iter().enumerate() {
            if let (Some(s), Some(c)) =
                (self.flexure_stress.get_mut(i), self.compression.get_mut(i))
            {
                *s = s.max(f.stress);
                *c = c.max(-f.axial_force);
            }
        }
        let ring = ring_bending_stress(mech, q, &p).unwrap_or(0.0);
        self.ring_stress = self.ring_stress.max(ring);
        self.stroke = self.stroke.max(p.stroke.abs());
        for (pair, closest) in pairs.iter().zip(&mut self.approach) {
            for a in pair.first.iter().filter_map(|&m| p.members.get(m)) {
                for b in pair.second.iter().filter_map(|&m| p.members.get(m)) {
                    *closest = closest.min(segment_distance(a.ends, b.ends));
                }
            }
        }
    }
}

/// `design` in the model the checks use: the attached ring, beam flexures.
fn checked_model(design: &Design) -> Design {
    let mut d = design.clone();
    d.options.prb_model = PrbModel::Attached;
    d.options.flexures = FlexureModel::Beam;
    d
}

/// Euler's load of a clamped–pinned strip of `length` (m), `thickness` (m)
/// and `width` (m) with bending modulus `modulus` (Pa): π² E I / (0.699 l)²
/// with I = w t³ / 12, N.
pub fn clamped_pinned_buckling_load(modulus: f64, length: f64, thickness: f64, width: f64) -> f64 {
    let inertia = width * thickness.powi(3) / 12.0;
    std::f64::consts::PI.powi(2) * modulus * inertia
        / (CLAMPED_PINNED_LENGTH_FACTOR * length).powi(2)
}

/// The ring's share of the strain energy of `lin`'s flapping mode (0 to 1).
pub fn ring_energy_share(lin: &Linearised) -> Result<f64> {
    let mode = lin
        .modal
        .flapping_mode()
        .ok_or_else(|| Error::Mechanism("the design has no flapping mode".to_owned()))?;
    let largest = mode.shape.amax();
    if largest == 0.0 {
        return Err(Error::Mechanism(
            "the flapping mode does not move".to_owned(),
        ));
    }
    let q = rest_configuration(&lin.mechanism) + &mode.shape * probe_scale(largest);
    let energies = strain_energies(&lin.mechanism, &q);
    Ok(energies.ring / energies.total())
}

/// Whether every flexure and the ring stay within their allowed stress
/// over `lin`'s steady cycle at its drive frequency, as the steady rules of
/// [`design_checks`] judge them; an undamped resonance, which has no steady
/// cycle, is not.
pub fn steady_stresses_within_allowed(lin: &Linearised) -> Result<bool> {
    let cycle = steady_cycle(lin, lin.drive_hz()?)?;
    Ok(within_allowed(&lin.mechanism, cycle.as_ref()))
}

/// Whether every flexure and the ring of `mech` stay within their allowed
/// stress over `cycle`; no steady cycle (an undamped resonance) is not.
pub(super) fn within_allowed(mech: &Mechanism, cycle: Option<&SteadyCycle>) -> bool {
    let Some(cycle) = cycle else {
        return false;
    };
    let at_rest = pose(mech, &rest_configuration(mech));
    let flexures = at_rest
        .flexures
        .iter()
        .zip(&cycle.flexure_stress)
        .all(|(f, stress)| *stress <= f.rating.allowed_stress);
    let ring = mech
        .ring
        .as_ref()
        .is_none_or(|r| cycle.ring_stress <= r.allowed_stress);
    flexures && ring
}

/// Every check of `design` at its drive frequency and force (see the
/// module's documentation).
pub fn design_checks(design: &Design, settings: CheckSettings) -> Result<DesignChecks> {
    let model = checked_model(design);
    let lin = Linearised::new(&model)?;
    let mech = &lin.mechanism;
    let drive = lin.drive_hz()?;
    let rest = rest_configuration(mech);
    let pairs = clearance_pairs(design, mech);
    let at_rest = pose(mech, &rest);
    let flexure_count = at_rest.flexures.len();

    // The steady cycle of the linear model (none at an undamped resonance).
    let steady = match steady_cycle(&lin, drive)? {
        Some(cycle) => Extremes {
            flexure_stress: cycle.flexure_stress,
            compression: cycle.flexure_force,
            ring_stress: cycle.ring_stress,
            stroke: cycle.stroke,
            approach: Vec::new(),
        },
        None => {
            let mut unbounded = Extremes::new(flexure_count, 0);
            unbounded.unbounded();
            unbounded
        }
    };
    let mut start = Extremes::new(flexure_count, pairs.len());
    let mut run = PrbStartUp::new(&lin, START_UP_SECONDS, Some(drive))?;
    while !run.advance(1)?.finished {
        start.add(mech, &pairs, run.configuration());
    }
    start.add(mech, &pairs, run.configuration());

    let mut checks = Vec::new();
    for (i, f) in at_rest.flexures.iter().enumerate() {
        let part = || Part::Flexure {
            name: f.name.to_owned(),
        };
        let allowed = f.rating.allowed_stress;
        for (rule, run) in [
            (Rule::FlexureStressSteady, &steady),
            (Rule::FlexureStressStartUp, &start),
        ] {
            checks.push(Check::new(
                rule,
                part(),
                run.flexure_stress[i],
                allowed,
                Bound::AtMost,
                Some(STRESS_CAUTION * allowed),
                Verdict::Fail,
            ));
        }
    }
    if let Some(ring) = &mech.ring {
        for (rule, run) in [
            (Rule::RingStressSteady, &steady),
            (Rule::RingStressStartUp, &start),
        ] {
            checks.push(Check::new(
                rule,
                Part::Ring,
                run.ring_stress,
                ring.allowed_stress,
                Bound::AtMost,
                Some(STRESS_CAUTION * ring.allowed_stress),
                Verdict::Fail,
            ));
        }
    }
    for (i, f) in at_rest.flexures.iter().enumerate() {
        if !f.name.starts_with("strut") {
            continue;
        }
        let r = f.rating;
        let load = clamped_pinned_buckling_load(r.modulus, r.length, r.thickness, r.width);
        let compression = steady.compression[i].max(start.compression[i]);
        checks.push(Check::new(
            Rule::StrutBuckling,
            Part::Flexure {
                name: f.name.to_owned(),
            },
            load / compression,
            BUCKLING_MARGIN,
            Bound::AtLeast,
            None,
            Verdict::Fail,
        ));
    }
    for (k, pair) in pairs.iter().enumerate() {
        let approach = start.approach[k];
        checks.push(Check::new(
            pair.rule,
            pair.part.clone(),
            approach - pair.radii,
            0.0,
            Bound::AtLeast,
            Some(CLEARANCE_CAUTION),
            Verdict::Fail,
        ));
    }
    for (s, mount) in design.struts.iter().enumerate() {
        for end in [&mount.from, &mount.to] {
            if let StrutEnd::Wing { wing, position, .. } = end
                && design
                    .wings
                    .get(*wing)
                    .is_some_and(|w| w.root == WingRoot::Hinged)
            {
                checks.push(Check::new(
                    Rule::StrutLever,
                    Part::StrutEnd {
                        strut: s,
                        wing: *wing,
                    },
                    position / design.wing_hinge.length,
                    1.0,
                    Bound::AtLeast,
                    Some(LEVER_CAUTION),
                    Verdict::Fail,
                ));
            }
        }
    }
    if mech.ring.is_some() && lin.modal.flapping_mode().is_some() {
        checks.push(Check::new(
            Rule::RingEnergyShare,
            Part::Ring,
            ring_energy_share(&lin)?,
            RING_ENERGY_SHARE,
            Bound::AtLeast,
            None,
            Verdict::Warn,
        ));
    }
    checks.push(Check::new(
        Rule::RingStroke,
        Part::Ring,
        steady.stroke.max(start.stroke) / design.ring.radius,
        RING_STROKE_LIMIT,
        Bound::AtMost,
        Some(RING_STROKE_CAUTION),
        Verdict::Fail,
    ));
    checks.push(Check::new(
        Rule::VehicleMass,
        Part::Vehicle,
        mech.total_mass(),
        settings.mass_target,
        Bound::AtMost,
        None,
        Verdict::Fail,
    ));
    Ok(DesignChecks {
        drive_frequency_hz: drive,
        checks,
    })
}
