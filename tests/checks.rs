//! The design checks against closed forms: a flexure's stress at a given
//! rotation and end load, Euler's load of a clamped–pinned strip, the
//! clearance of two rotating segments; the ring's share of the flapping
//! mode's strain energy against the beam model's; and what `check` reports
//! on the presets.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use nalgebra::DVector;
use ringwing::analysis::{
    Check, CheckSettings, DesignChecks, Linearised, Part, Rule, Verdict,
    clamped_pinned_buckling_load, design_checks, fe_modal_analysis, ring_energy_share,
    segment_distance,
};
use ringwing::design::{ARCHIVED_NAMES, PRESET_NAMES, StrutEnd, preset};
use ringwing::fe::{BeamRole, MeshDensity, strain_energy};
use ringwing::mechanism::{BeamConnector, Body, BodyRole, FlexureRating, Mechanism};
use ringwing::prb::pose;

/// A 3 mm × 2 mm × 25 µm spring-steel flexure.
const LENGTH: f64 = 3e-3;
const WIDTH: f64 = 2e-3;
const THICKNESS: f64 = 25e-6;
const MODULUS: f64 = 210e9;

fn inertia() -> f64 {
    WIDTH * THICKNESS.powi(3) / 12.0
}

/// One flexure from a free body's point (l, 0) to the ground at the origin:
/// a cantilever clamped at the origin whose tip is the body.
fn cantilever() -> Mechanism {
    let mut m = Mechanism::empty();
    m.bodies.push(Body {
        name: "tip".into(),
        mass: 1e-3,
        moment_of_inertia: 1e-9,
        centre: [LENGTH, 0.0],
        role: BodyRole::Other,
        ends: None,
    });
    m.connectors.push(BeamConnector {
        name: "flexure".into(),
        body_a: 0,
        point_a: [LENGTH, 0.0],
        body_b: None,
        point_b: [0.0, 0.0],
        axial_stiffness: MODULUS * WIDTH * THICKNESS,
        bending_stiffness: MODULUS * inertia(),
        flexure: Some(FlexureRating {
            length: LENGTH,
            thickness: THICKNESS,
            width: WIDTH,
            modulus: MODULUS,
            allowed_stress: 600e6,
        }),
    });
    m
}

/// The cantilever's tip where a tip force `p` (N, across) and moment `m`
/// (N m) put it by Euler–Bernoulli theory, with the inextensible beam's
/// shortening ∫ ½ w′² dx (so that it carries no axial force) plus an axial
/// stretch `du` (m).
fn tip_configuration(p: f64, m: f64, du: f64) -> DVector<f64> {
    let ei = MODULUS * inertia();
    let v = p * LENGTH.powi(3) / (3.0 * ei) + m * LENGTH.powi(2) / (2.0 * ei);
    let theta = p * LENGTH.powi(2) / (2.0 * ei) + m * LENGTH / ei;
    // w′(x) = (P/EI)(L x − x²/2) + (M/EI) x; three-point Gauss–Legendre
    // is exact for the quartic ½ w′².
    let slope = |x: f64| p / ei * (LENGTH * x - 0.5 * x * x) + m / ei * x;
    let half = 0.5 * LENGTH;
    let g = (0.6_f64).sqrt();
    let shortening = half
        * 0.5
        * (5.0 / 9.0 * slope(half * (1.0 - g)).powi(2)
            + 8.0 / 9.0 * slope(half).powi(2)
            + 5.0 / 9.0 * slope(half * (1.0 + g)).powi(2));
    DVector::from_vec(vec![LENGTH - shortening + du, v, theta])
}

/// Under a pure end moment the flexure turns θ = M l / EI and its surface
/// stress is Howell's E t θ / (2 l); under a tip force and moment the root
/// carries M + P l, so σ = 6 (M + P l) / (w t²); stretched by δ its axial
/// force is E A δ / l. Small loads, where the elastica is the linear beam
/// (10⁻³).
#[test]
fn a_flexures_stress_and_force_follow_its_end_loads() {
    let mech = cantilever();
    let ei = MODULUS * inertia();
    let m = 1e-6;
    let theta = m * LENGTH / ei;
    let flexure = pose(&mech, &tip_configuration(0.0, m, 0.0)).flexures[0];
    let howell = MODULUS * THICKNESS * theta / (2.0 * LENGTH);
    assert!(
        (flexure.stress / howell - 1.0).abs() < 1e-3,
        "{} vs {howell}",
        flexure.stress
    );
    assert!((flexure.rotation.abs() - theta).abs() < 1e-3 * theta);

    let p = 2e-4;
    let flexure = pose(&mech, &tip_configuration(p, m, 0.0)).flexures[0];
    let root = 6.0 * (m + p * LENGTH) / (WIDTH * THICKNESS * THICKNESS);
    assert!(
        (flexure.stress / root - 1.0).abs() < 1e-3,
        "{} vs {root}",
        flexure.stress
    );

    let stretch = 1e-9;
    let flexure = pose(&mech, &tip_configuration(0.0, 0.0, stretch)).flexures[0];
    let tension = MODULUS * WIDTH * THICKNESS * stretch / LENGTH;
    assert!(
        (flexure.axial_force / tension - 1.0).abs() < 1e-3,
        "{} vs {tension}",
        flexure.axial_force
    );
    let flexure = pose(&mech, &tip_configuration(0.0, 0.0, -stretch)).flexures[0];
    assert!(
        (flexure.axial_force / tension + 1.0).abs() < 1e-3,
        "compression is negative"
    );
}

/// Euler's load of a clamped–pinned column is 20.19 E I / l² (Timoshenko
/// & Gere, Theory of Elastic Stability, §2.5: the root of tan kl = kl,
/// kl = 4.4934).
#[test]
fn a_clamped_pinned_strips_euler_load() {
    let load = clamped_pinned_buckling_load(MODULUS, 2e-3, THICKNESS, WIDTH);
    let kl: f64 = 4.493_409_457_909_064;
    let exact = kl * kl * MODULUS * inertia() / (2e-3_f64).powi(2);
    assert!((load / exact - 1.0).abs() < 1e-3, "{load} vs {exact}");
    assert!((kl * kl - 20.19).abs() < 0.01);
}

/// Two wings of span L hinged at (0, ±h), turned towards each other by θ:
/// their tips are closest, 2 (h − L sin θ) apart, until they cross.
#[test]
fn the_clearance_of_two_rotating_segments() {
    let (h, span) = (13e-3, 35e-3);
    let wing = |sign: f64, theta: f64| -> [[f64; 2]; 2] {
        [
            [0.0, sign * h],
            [span * theta.cos(), sign * (h - span * theta.sin())],
        ]
    };
    for degrees in [0.0_f64, 5.0, 10.0, 20.0] {
        let theta = degrees.to_radians();
        let d = segment_distance(wing(1.0, theta), wing(-1.0, theta));
        let exact = 2.0 * (h - span * theta.sin());
        assert!((d - exact).abs() < 1e-12, "{degrees}°: {d} vs {exact}");
    }
    // Past sin θ = h / L the wings cross.
    let theta = (h / span).asin() + 0.05;
    assert_eq!(segment_distance(wing(1.0, theta), wing(-1.0, theta)), 0.0);
    // Collinear and apart; a point's distance to a segment's interior.
    let a = [[0.0, 0.0], [1.0, 0.0]];
    assert!((segment_distance(a, [[3.0, 0.0], [4.0, 0.0]]) - 2.0).abs() < 1e-15);
    assert!((segment_distance(a, [[0.5, 2.0], [0.5, 1.0]]) - 1.0).abs() < 1e-15);
}

/// The beam model's share of the flapping mode's strain energy held by
/// the ring's beams.
fn fe_ring_share(name: &str) -> f64 {
    let fe = fe_modal_analysis(&preset(name).unwrap(), MeshDensity::default()).unwrap();
    let mode = &fe.modes[fe.flapping.unwrap()];
    let frame = &fe.model.frame;
    // Small, so that the energies are the linear mode's.
    let scale = 1e-6 / mode.shape.amax();
    let (mut ring, mut total) = (0.0, 0.0);
    for (beam, role) in frame.beams.iter().zip(&fe.model.roles) {
        let dofs = [
            3 * beam.a,
            3 * beam.a + 1,
            3 * beam.a + 2,
            3 * beam.b,
            3 * beam.b + 1,
            3 * beam.b + 2,
        ];
        let u = nalgebra::SVector::<f64, 6>::from_fn(|i, _| scale * mode.shape[dofs[i]]);
        let e = strain_energy(
            &beam.section,
            [frame.nodes[beam.a], frame.nodes[beam.b]],
            &u,
        );
        total += e;
        if *role == BeamRole::Ring {
            ring += e;
        }
    }
    ring / total
}

/// The ring's share of the flapping mode's strain energy, the check of the
/// paper's ring-resonator premise, against the beam model's share in its
/// ring beams (a second method: 1 % of the share); the presets' rings hold
/// at least 60 % (82, 81 and 86 %), the archived first versions' less than
/// a quarter (17, 18 and 22 %: no ring resonators); the bare ring holds all
/// of it.
#[test]
fn the_rings_energy_share_agrees_with_the_beam_model() {
    let ring = Linearised::new(&preset("ring").unwrap()).unwrap();
    assert!((ring_energy_share(&ring).unwrap() - 1.0).abs() < 1e-9);
    for name in PRESET_NAMES
        .iter()
        .chain(&ARCHIVED_NAMES)
        .filter(|n| n.starts_with("design") && **n != "design1")
    {
        let prb = ring_energy_share(&Linearised::new(&preset(name).unwrap()).unwrap()).unwrap();
        let fe = fe_ring_share(name);
        assert!(
            (prb / fe - 1.0).abs() < 0.01,
            "{name}: PRB {prb:.4}, FE {fe:.4}"
        );
        if name.ends_with("-v1") {
            assert!(prb < 0.25, "{name}: not a ring resonator ({prb:.3})");
        } else {
            assert!(prb >= 0.6, "{name}: a ring resonator ({prb:.3})");
        }
    }
}

/// Every preset passes every check at its own drive and force (the bare
/// ring, driven well below its resonance, and Designs 2 to 4 without a
/// warning; Design 1 with the ring's stroke over its radius, 7.7 %, as its
/// one warning).
#[test]
fn every_preset_passes_every_check() {
    for name in PRESET_NAMES {
        let checks = design_checks(&preset(name).unwrap(), CheckSettings::default()).unwrap();
        let expected = if name == "design1" {
            Verdict::Warn
        } else {
            Verdict::Pass
        };
        let worst: Vec<_> = checks
            .checks
            .iter()
            .filter(|c| c.verdict != Verdict::Pass)
            .collect();
        assert_eq!(checks.verdict(), expected, "{name}: {worst:?}");
    }
}

/// What `check` finds on the first version of Design 3: its strut ends
/// lie just past its shortened wing flexures, so the lever is barely one
/// flexure length (a warning: the design's own numbers), its wing flexures
/// pass the allowed stress, the ring holds a small share of the energy, and
/// its mass is the mechanism's.
#[test]
fn the_first_design3_fails_the_checks_the_issue_names() {
    let design = preset("design3-v1").unwrap();
    let checks = design_checks(&design, CheckSettings::default()).unwrap();
    assert_eq!(checks.verdict(), Verdict::Fail);
    let find = |rule: Rule, part: &Part| {
        checks
            .checks
            .iter()
            .find(|c| c.rule == rule && &c.part == part)
            .unwrap_or_else(|| panic!("{rule:?} on {part}"))
    };
    let StrutEnd::Wing { position, .. } = design.struts[0].to else {
        panic!("strut 0 ends on wing 0");
    };
    let lever = find(Rule::StrutLever, &Part::StrutEnd { strut: 0, wing: 0 });
    assert_eq!(lever.value, position / design.wing_hinge.length);
    assert!(lever.value > 1.0 && lever.value < 1.1, "{}", lever.value);
    assert_eq!(lever.verdict, Verdict::Warn);
    let hinge = Part::Flexure {
        name: "wing 0 hinge".into(),
    };
    assert_eq!(
        find(Rule::FlexureStressSteady, &hinge).verdict,
        Verdict::Fail
    );
    assert_eq!(
        find(Rule::FlexureStressStartUp, &hinge).verdict,
        Verdict::Fail
    );
    assert_eq!(
        find(Rule::RingEnergyShare, &Part::Ring).verdict,
        Verdict::Warn
    );
    let mass = find(Rule::VehicleMass, &Part::Vehicle);
    let mechanism = Linearised::new(&design).unwrap().mechanism.total_mass();
    assert!((mass.value / mechanism - 1.0).abs() < 1e-12);
    assert_eq!(mass.verdict, Verdict::Pass);
    let light = design_checks(&design, CheckSettings { mass_target: 1e-3 }).unwrap();
    let mass = first(&light, Rule::VehicleMass);
    assert_eq!(mass.verdict, Verdict::Fail);
    assert!((mass.margin - 1e-3 / mass.value).abs() < 1e-15);
}

/// The command line prints the table and the JSON (of a design that
/// fails), and refuses a mass target that is no mass.
#[test]
fn the_check_command_reports_each_rule() {
    let text = common::ringwing_ok(&["check", "design3-v1"]);
    assert!(
        text.contains("WARN   strut lever / wing flexure length"),
        "{text}"
    );
    assert!(text.contains("checks:"), "{text}");
    let json: serde_json::Value =
        serde_json::from_str(&common::ringwing_ok(&["check", "design3-v1", "--json"])).unwrap();
    assert_eq!(json["verdict"], "fail");
    let checks = json["checks"].as_array().unwrap();
    assert!(checks.iter().any(|c| c["rule"] == "strut_buckling"
        && c["part"]["kind"] == "flexure"
        && c["verdict"] == "pass"));
    let out = common::ringwing(&["check", "design3", "--mass-target-g", "-1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("mass-target-g = -1")
    );
}

/// Design 1's two wings point opposite ways from one clamp at the ring's
/// top: they meet there by design, which is no clash.
#[test]
fn wings_from_one_root_are_not_a_clash() {
    let checks = design_checks(&preset("design1").unwrap(), CheckSettings::default()).unwrap();
    assert!(
        checks.checks.iter().all(|c| c.rule != Rule::WingClearance),
        "{:?}",
        checks.checks
    );
}

/// The bare ring driven at its own n = 2 frequency has no damping, so it has
/// no steady cycle: its steady stress and stroke are unbounded (infinite,
/// "unbounded" in the table, `null` in the JSON) and fail, where the linear
/// solve alone would have shown round-off-sized numbers near 10¹³ MPa.
#[test]
fn an_undamped_drive_at_resonance_has_no_steady_cycle() {
    let mut ring = preset("ring").unwrap();
    ring.actuator.drive_frequency_hz = None;
    let checks = design_checks(&ring, CheckSettings::default()).unwrap();
    let steady = first(&checks, Rule::RingStressSteady);
    assert_eq!(steady.value, f64::INFINITY);
    assert_eq!(steady.verdict, Verdict::Fail);
    let start = first(&checks, Rule::RingStressStartUp);
    assert!(start.value.is_finite(), "the start-up is finite");
    let text = common::ringwing_ok(&["check", "ring", "--set", "actuator.drive_frequency_hz=null"]);
    assert!(
        text.contains("ring stress, steady cycle") && text.contains("unbounded"),
        "{text}"
    );
}

/// The first check of `rule` among `checks`.
fn first(checks: &DesignChecks, rule: Rule) -> &Check {
    checks.checks.iter().find(|c| c.rule == rule).unwrap()
}

/// Preset `name` in the PRB model `prb` with flexures `flexures`,
/// linearised, its drive frequency (Hz) and its steady cycle there.
fn steady_cycle_in(
    name: &str,
    prb: ringwing::design::PrbModel,
    flexures: ringwing::design::FlexureModel,
) -> (
    ringwing::design::Design,
    Linearised,
    f64,
    ringwing::analysis::SteadyCycle,
) {
    let mut design = preset(name).unwrap();
    design.options.prb_model = prb;
    design.options.flexures = flexures;
    let lin = Linearised::new(&design).unwrap();
    let drive = lin.drive_hz().unwrap();
    let cycle = ringwing::analysis::steady_cycle(&lin, drive)
        .unwrap()
        .unwrap();
    (design, lin, drive, cycle)
}

/// The steady cycle the explorer shows for a hovered part is the one the
/// checks rate (a wiring test: both read `steady_cycle`): per flexure and
/// for the ring the same peaks as the steady-cycle checks (10⁻⁹); and wing
/// 0's root amplitude that of the direct frequency response at the drive
/// frequency (10⁻⁶), an independent solve.
#[test]
fn the_inspected_steady_cycle_is_the_checks_and_the_sweeps() {
    use ringwing::analysis::response_at;
    use ringwing::design::{FlexureModel, PrbModel};
    for name in ["design2", "design3", "design4"] {
        let (design, lin, drive, cycle) =
            steady_cycle_in(name, PrbModel::Attached, FlexureModel::Beam);
        let checks = design_checks(&design, CheckSettings::default()).unwrap();
        let rated: Vec<f64> = checks
            .checks
            .iter()
            .filter(|c| c.rule == Rule::FlexureStressSteady)
            .map(|c| c.value)
            .collect();
        assert_eq!(rated.len(), cycle.flexure_stress.len(), "{name}");
        for (a, b) in cycle.flexure_stress.iter().zip(&rated) {
            assert!((a - b).abs() <= 1e-9 * b, "{name}: {a} vs {b}");
        }
        let ring = first(&checks, Rule::RingStressSteady).value;
        assert!((cycle.ring_stress - ring).abs() <= 1e-9 * ring, "{name}");
        let swept = response_at(&lin.linear, lin.force_amplitude(), drive)
            .unwrap()
            .wing_root_rotation_amplitude;
        assert!(
            (cycle.wing_rotation[0] - swept).abs() <= 1e-6 * swept,
            "{name}: {} vs {swept}",
            cycle.wing_rotation[0]
        );
    }
}

/// The steady cycle's peaks, found from the odd parts of four instants,
/// against the cycle sampled at 3600 instants of the mechanism's own
/// nonlinear functions at a motion ten times smaller than the probe's
/// (10⁻⁷ of the largest coordinate), where the quadratic terms are ten
/// times smaller too: every flexure's stress and the ring's within 10⁻⁵
/// (the sampling misses a peak by up to 1 − cos(π/3600) ≈ 4·10⁻⁷); each
/// strut flexure connector's largest compression, from its axial force's
/// odd part at a motion of 10⁻⁵ of the largest coordinate (ten times the
/// probe's), within 10⁻³ (measured 1.1·10⁻⁴, on Design 2's strut-to-wing
/// flexures, whose axial amplitude is small). In the
/// checks' model (the attached ring, beam flexures) on Designs 2 to 4, and
/// in the paper's (two halves, pins; the ring's stress from its stroke) on
/// Design 3.
#[test]
fn the_steady_cycles_peaks_are_the_linear_models() {
    use ringwing::analysis::ring_bending_stress;
    use ringwing::design::{FlexureModel, PrbModel};
    use ringwing::prb::rest_configuration;
    let models = [
        ("design2", PrbModel::Attached, FlexureModel::Beam),
        ("design3", PrbModel::Attached, FlexureModel::Beam),
        ("design4", PrbModel::Attached, FlexureModel::Beam),
        ("design3", PrbModel::TwoHalves, FlexureModel::Pin),
    ];
    for (name, prb, flexures) in models {
        let (_, lin, drive, cycle) = steady_cycle_in(name, prb, flexures);
        let mech = &lin.mechanism;
        let forced = lin.forced_response(drive).unwrap();
        let rest = rest_configuration(mech);
        let largest = forced.iter().map(|z| z.norm()).fold(0.0, f64::max);
        // The configuration at instant k of 3600 of the motion scaled to
        // `size` of the largest coordinate, or of the opposite motion.
        let instant = |size: f64, k: u32, sign: f64| {
            let (s, c) = (2.0 * std::f64::consts::PI * f64::from(k) / 3600.0).sin_cos();
            let scale = sign * size / largest;
            DVector::from_iterator(
                rest.len(),
                rest.iter()
                    .zip(forced.iter())
                    .map(|(r, z)| r + scale * (z.re * s + z.im * c)),
            )
        };
        let count = cycle.flexure_stress.len();
        let (mut stress, mut compression, mut ring) = (vec![0.0; count], vec![0.0; count], 0.0);
        let scale = 1e-7 / largest;
        for k in 0..3600 {
            let q = instant(1e-7, k, 1.0);
            let p = pose(mech, &q);
            for (i, f) in p.flexures.iter().enumerate() {
                stress[i] = f64::max(stress[i], f.stress / scale);
            }
            ring = f64::max(ring, ring_bending_stress(mech, &q, &p).unwrap() / scale);
            // The axial force's odd part, (N(q₀ + s x) − N(q₀ − s x)) / 2,
            // at 10⁻⁵: a strut flexure's axial amplitude is small enough that
            // its force's second order, which the odd part cancels, shows.
            // Sampled whole at 10⁻⁷, the second order moved Design 2's
            // strut-to-wing peaks by 5·10⁻⁴ and the difference's round-off
            // by up to 10⁻³.
            let odd_scale = 1e-5 / largest;
            let (plus, minus) = (
                pose(mech, &instant(1e-5, k, 1.0)),
                pose(mech, &instant(1e-5, k, -1.0)),
            );
            for (i, (f, g)) in plus.flexures.iter().zip(&minus.flexures).enumerate() {
                let odd = 0.5 * (f.axial_force - g.axial_force);
                compression[i] = f64::max(compression[i], -odd / odd_scale);
            }
        }
        let at_rest = pose(mech, &rest);
        for (i, f) in at_rest.flexures.iter().enumerate() {
            let rel = stress[i] / cycle.flexure_stress[i] - 1.0;
            assert!(rel.abs() < 1e-5, "{name} {}: stress {rel:e}", f.name);
            if f.name.starts_with("strut") && flexures == FlexureModel::Beam {
                let rel = compression[i] / cycle.flexure_force[i] - 1.0;
                assert!(rel.abs() < 1e-3, "{name} {}: compression {rel:e}", f.name);
            }
        }
        let rel = ring / cycle.ring_stress - 1.0;
        assert!(rel.abs() < 1e-5, "{name} {prb:?} ring: {rel:e}");
    }
}
