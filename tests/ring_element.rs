//! The attached-ring model's ring super-element (docs/model.md §12) against
//! independent numbers: the static condensation of a fine beam mesh of the
//! ring onto the same nodes, Roark's diametral change, Hoppe's n = 2 pair,
//! and the ring's mass.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector, SVector};
use ringwing::analysis::{Linearised, RING_BAND_RATIO};
use ringwing::design::{Design, PrbModel, preset};
use ringwing::fe::{Section, condense, consistent_mass, corotational};
use ringwing::mechanism::{
    MAX_ARC, Mechanism, arc_fixed_interface_hz, arc_mass, arc_masses, arc_pieces, ring_arcs,
    ring_condensed_stiffness, ring_node_angles,
};
use ringwing::modes::ModeKind;
use ringwing::prb::{LinearModel, System, modal_analysis, static_response};

/// The bare ring preset in the attached-ring model.
fn attached_ring() -> Design {
    let mut d = preset("ring").unwrap();
    d.options.prb_model = PrbModel::Attached;
    d
}

/// The bare ring preset: R = 15 mm, 5 mm × 0.2 mm spring steel.
fn ring_section() -> (f64, Section) {
    let d = attached_ring();
    let r = &d.ring;
    let e = r.material.youngs_modulus;
    (
        r.radius,
        Section {
            axial_stiffness: e * r.width * r.thickness,
            bending_stiffness: e * r.width * r.thickness.powi(3) / 12.0,
            line_density: r.material.density * r.width * r.thickness,
        },
    )
}

/// Node angles of a ring with Design 3-like attachments.
fn attachment_angles() -> Vec<f64> {
    ring_node_angles(
        &[
            PI / 2.0,
            -PI / 2.0,
            PI / 3.0,
            2.0 * PI / 3.0,
            -0.697,
            -2.444,
        ],
        1e-9,
        |gap| Ok((gap / MAX_ARC).ceil() as usize),
    )
    .unwrap()
}

/// The ring meshed with `per_arc` straight beams between consecutive nodes,
/// condensed (Guyan) onto the nodes: its stiffness, 3N square.
fn mesh_condensed(radius: f64, section: &Section, angles: &[f64], per_arc: usize) -> DMatrix<f64> {
    let n = angles.len();
    let mut psi = Vec::new();
    for i in 0..n {
        let a = angles[i];
        let b = if i + 1 < n {
            angles[i + 1]
        } else {
            angles[0] + 2.0 * PI
        };
        psi.extend((0..per_arc).map(|k| a + (b - a) * k as f64 / per_arc as f64));
    }
    let count = psi.len();
    let point = |k: usize| [radius * psi[k].cos(), radius * psi[k].sin()];
    let mut k = DMatrix::zeros(3 * count, 3 * count);
    let mut m = DMatrix::zeros(3 * count, 3 * count);
    for e in 0..count {
        let (a, b) = (e, (e + 1) % count);
        let x0 = [point(a), point(b)];
        let d = [x0[1][0] - x0[0][0], x0[1][1] - x0[0][1]];
        let (_, ke) = corotational(section, x0, &SVector::zeros());
        let me = consistent_mass(section, d[0].hypot(d[1]), d[1].atan2(d[0]));
        let dofs = [3 * a, 3 * a + 1, 3 * a + 2, 3 * b, 3 * b + 1, 3 * b + 2];
        for r in 0..6 {
            for c in 0..6 {
                k[(dofs[r], dofs[c])] += ke[(r, c)];
                m[(dofs[r], dofs[c])] += me[(r, c)];
            }
        }
    }
    let boundary: Vec<usize> = (0..n)
        .flat_map(|i| {
            let node = i * per_arc;
            [3 * node, 3 * node + 1, 3 * node + 2]
        })
        .collect();
    condense(&k, &m, &boundary).unwrap().stiffness
}

/// The closed-form arcs assembled onto the nodes equal the static
/// condensation of a fine beam mesh (60 straight beams per arc, each under
/// 1°) onto the same nodes, entry by entry within 0.1 % of the largest
/// entry of its row and column block; and the assembly is singular with the
/// three rigid motions of the plane as its null space.
#[test]
fn the_arcs_equal_the_condensed_beam_mesh() {
    let (radius, s) = ring_section();
    let angles = attachment_angles();
    let closed =
        ring_condensed_stiffness(s.bending_stiffness, s.axial_stiffness, radius, &angles).unwrap();
    let mesh = mesh_condensed(radius, &s, &angles, 60);
    let n = angles.len();
    for bi in 0..n {
        for bj in 0..n {
            for r in 0..3 {
                for c in 0..3 {
                    let (i, j) = (3 * bi + r, 3 * bj + c);
                    let scale = (closed[(3 * bi + r, 3 * bi + r)]
                        * closed[(3 * bj + c, 3 * bj + c)])
                        .sqrt();
                    assert!(
                        (closed[(i, j)] - mesh[(i, j)]).abs() < 1e-3 * scale,
                        "K[{i},{j}]: closed form {} vs mesh {}",
                        closed[(i, j)],
                        mesh[(i, j)]
                    );
                }
            }
        }
    }
    for motion in 0..3 {
        let t = DVector::from_fn(3 * n, |i, _| {
            let a = angles[i / 3];
            let p = [radius * a.cos(), radius * a.sin()];
            match (motion, i % 3) {
                (0, 0) | (1, 1) | (2, 2) => 1.0,
                (2, 0) => -p[1],
                (2, 1) => p[0],
                _ => 0.0,
            }
        });
        let force = &closed * &t;
        assert!(
            force.amax() < 1e-9 * closed.amax() * t.amax(),
            "rigid motion {motion} loads the ring"
        );
    }
}

/// The solver's ring, linearised at rest (co-rotated arcs on their chords'
/// stretch and end rotations), is the same assembly: an identity of the
/// co-rotational map (10⁻⁹).
#[test]
fn the_solvers_ring_at_rest_is_the_closed_form_assembly() {
    let design = attached_ring();
    let mech = Mechanism::from_design(&design).unwrap();
    let ring = mech.ring_element.as_ref().unwrap();
    let angles: Vec<f64> = ring.nodes.iter().map(|n| n.angle).collect();
    let (radius, s) = ring_section();
    let closed =
        ring_condensed_stiffness(s.bending_stiffness, s.axial_stiffness, radius, &angles).unwrap();
    let sys = System::new(&mech);
    let n = sys.coordinates();
    let mut k = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    sys.tangent(
        sys.rest(),
        &DVector::zeros(sys.constraints()),
        &mut k,
        &mut c,
    );
    let nodes: Vec<usize> = ring
        .nodes
        .iter()
        .flat_map(|node| [3 * node.body, 3 * node.body + 1, 3 * node.body + 2])
        .collect();
    for (a, &i) in nodes.iter().enumerate() {
        for (b, &j) in nodes.iter().enumerate() {
            assert!(
                (k[(i, j)] - closed[(a, b)]).abs() < 1e-9 * closed.amax(),
                "K[{i},{j}] = {} vs {}",
                k[(i, j)],
                closed[(a, b)]
            );
        }
    }
}

/// Diametral point loads on the free ring: the loaded diameter changes by
/// (π/4 − 2/π) F R³/EI (Roark, Table 9.2 case 1; bending only), from a
/// static solve of the free-flying attached-ring mechanism; within 0.1 %
/// (the closed form adds the ring's stretching, 10⁻⁴ here).
#[test]
fn diametral_change_follows_roark() {
    let design = attached_ring();
    let lin = LinearModel::new(&Mechanism::from_design(&design).unwrap()).unwrap();
    let modal = modal_analysis(&lin).unwrap();
    let x = static_response(&lin, &modal);
    let stroke = lin.stroke_row().dot(&x);
    let (r, s) = ring_section();
    let roark = (PI / 4.0 - 2.0 / PI) * r.powi(3) / s.bending_stiffness;
    assert!((stroke - roark).abs() < 1e-3 * roark, "{stroke} vs {roark}");
}

/// Hoppe: ω₂ = (6/√5) √(EI/(ρA R⁴)), 566.8 Hz for the worked example; the
/// attached-ring model's first elastic pair (its nodes spaced for ten times
/// the pair's frequency: six, 60° apart, with the arcs' consistent mass)
/// within 0.5 %, both modes of the pair; three rigid modes; and the ring's
/// whole mass on its nodes (10⁻⁹).
#[test]
fn hoppe_n2_pair_and_the_rings_mass() {
    let design = attached_ring();
    let lin = Linearised::new(&design).unwrap();
    let (mech, modal) = (&lin.mechanism, &lin.modal);
    let ring = mech.ring_element.as_ref().unwrap();
    assert_eq!(ring.nodes.len(), 6);
    let pair_hz = modal.elastic().next().unwrap().frequency_hz;
    assert!(ring.fixed_interface_hz().unwrap() >= RING_BAND_RATIO * pair_hz);
    let rigid = modal
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Rigid)
        .count();
    assert_eq!(rigid, 3);
    let ring = &design.ring;
    let rho_a = ring.material.density * ring.width * ring.thickness;
    let hoppe = common::hoppe_n2_hz(ring);
    assert!((hoppe - 566.8).abs() < 0.1, "{hoppe}");
    let pair: Vec<f64> = modal.elastic().take(2).map(|m| m.frequency_hz).collect();
    for f in &pair {
        assert!((f - hoppe).abs() < 5e-3 * hoppe, "{f} vs {hoppe}");
    }
    assert!(
        matches!(modal.flapping, Some(3 | 4)),
        "the actuator drives one of the pair"
    );
    let ring_mass = rho_a * 2.0 * PI * ring.radius;
    let mass = mech.total_mass();
    assert!(
        (mass - ring_mass - design.actuator.mass).abs() < 1e-9 * ring_mass,
        "{mass} vs {ring_mass}"
    );
}

/// The arcs' masses as the mechanism takes them, one per span turned into
/// place, against each arc's own mesh condensed where it lies: equal to
/// 10⁻¹² of the largest entry, on a ring whose nodes repeat by symmetry
/// (arcs of four spans) and with one node moved off it.
#[test]
fn arcs_of_one_span_share_their_mass_turned_into_place() {
    let (radius, section) = ring_section();
    let mut moved = attachment_angles();
    moved[2] += 0.013;
    for angles in [attachment_angles(), moved] {
        let arcs: Vec<(f64, f64)> = ring_arcs(&angles).map(|(_, _, a, b)| (a, b)).collect();
        let (shared, _) = arc_masses(&section, radius, &arcs).unwrap();
        for (&(a, b), m) in arcs.iter().zip(&shared) {
            let own = arc_mass(&section, radius, a, b).unwrap();
            let scale = own.iter().flatten().fold(0.0_f64, |s, v| s.max(v.abs()));
            for (row, own_row) in m.iter().zip(&own) {
                for (v, w) in row.iter().zip(own_row) {
                    assert!((v - w).abs() <= 1e-12 * scale, "arc {a}..{b}: {v} vs {w}");
                }
            }
        }
    }
}

/// A dense mesh of `elements` straight beams of `section` along the arc
/// from 0 to `span` (rad) of a ring of `radius`: its stiffness and mass on
/// every node's (x, y, φ), and the sum of the beams' lengths.
fn dense_arc_mesh(
    section: &Section,
    radius: f64,
    span: f64,
    elements: usize,
) -> (DMatrix<f64>, DMatrix<f64>, f64) {
    let node = |k: usize| {
        let psi = span * k as f64 / elements as f64;
        [radius * psi.cos(), radius * psi.sin()]
    };
    let n = 3 * (elements + 1);
    let (mut k, mut m) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    let mut chords = 0.0;
    for e in 0..elements {
        let x0 = [node(e), node(e + 1)];
        let d = [x0[1][0] - x0[0][0], x0[1][1] - x0[0][1]];
        chords += d[0].hypot(d[1]);
        let (_, ke) = corotational(section, x0, &SVector::zeros());
        let me = consistent_mass(section, d[0].hypot(d[1]), d[1].atan2(d[0]));
        for r in 0..6 {
            for c in 0..6 {
                k[(3 * e + r, 3 * e + c)] += ke[(r, c)];
                m[(3 * e + r, 3 * e + c)] += me[(r, c)];
            }
        }
    }
    (k, m, chords)
}

/// The lowest eigenfrequency (Hz) of K x = ω² M x on the interior of a
/// dense mesh (its first and last node held), by nalgebra's dense
/// symmetric eigensolver on L⁻¹ M L⁻ᵀ, K = L Lᵀ.
fn dense_clamped_fundamental_hz(k: &DMatrix<f64>, m: &DMatrix<f64>) -> f64 {
    let n = k.nrows() - 6;
    let k_ii = k.view((3, 3), (n, n)).into_owned();
    let m_ii = m.view((3, 3), (n, n)).into_owned();
    let l = k_ii.cholesky().unwrap().l();
    let l_inv = l.try_inverse().unwrap();
    let a = &l_inv * m_ii * l_inv.transpose();
    let largest = a.symmetric_eigen().eigenvalues.max();
    (1.0 / largest).sqrt() / (2.0 * PI)
}

/// A shallow clamped arc is a clamped–clamped beam: a 0.1° arc of the
/// worked ring's strip on a radius of 5 m (8.7 mm long, 44 thicknesses; its
/// rise 0.03 of the section's radius of gyration) against
/// β₁² √(EI/ρA) / (2π L²), β₁ L = 4.730 04 (Blevins, Table 8-1), L = R ψ,
/// within 0.1 % (measured +0.013 %); and a 136° arc of the worked ring
/// (Design 3's widest gap) against nalgebra's dense eigensolution of a
/// mesh of 1° beams, within 0.5 % (measured +0.086 %: the 5° beams).
#[test]
fn clamped_arcs_follow_the_beam_and_a_finer_mesh() {
    let (radius, section) = ring_section();
    let long_radius = 5.0;
    let span = 0.1_f64.to_radians();
    let length = long_radius * span;
    let beam = 4.730_040_7_f64.powi(2) / (2.0 * PI * length * length)
        * (section.bending_stiffness / section.line_density).sqrt();
    let arc = arc_fixed_interface_hz(&section, long_radius, span).unwrap();
    assert!(
        (arc - beam).abs() < 1e-3 * beam,
        "{arc} Hz vs the beam's {beam} Hz"
    );

    let span = 136.0_f64.to_radians();
    let (k, m, _) = dense_arc_mesh(&section, radius, span, 136);
    let dense = dense_clamped_fundamental_hz(&k, &m);
    let arc = arc_fixed_interface_hz(&section, radius, span).unwrap();
    assert!(
        (arc - dense).abs() < 5e-3 * dense,
        "{arc} Hz vs the fine mesh's {dense} Hz"
    );
}

/// The banded condensation of an arc's mass against `fe::condense` (dense)
/// of the same mesh (a 60° arc, twelve beams of 5°) scaled to the arc's
/// exact mass: within 10⁻¹⁰ of the largest entry.
#[test]
fn an_arcs_banded_mass_equals_the_dense_condensation() {
    let (radius, section) = ring_section();
    let span = PI / 3.0;
    let (k, m, chords) = dense_arc_mesh(&section, radius, span, 12);
    let n = k.nrows();
    let dense = condense(&k, &m, &[0, 1, 2, n - 3, n - 2, n - 1])
        .unwrap()
        .mass
        * (radius * span / chords);
    let banded = arc_mass(&section, radius, 0.0, span).unwrap();
    let scale = dense.amax();
    for r in 0..6 {
        for c in 0..6 {
            let (v, w) = (banded[r][c], dense[(r, c)]);
            assert!((v - w).abs() <= 1e-10 * scale, "({r}, {c}): {v} vs {w}");
        }
    }
}

/// A gap splits into the fewest arcs whose clamped modes lie at or above
/// the band: with one piece fewer, an arc's mode falls below it; no band
/// asked, the gap splits only to `MAX_ARC`; a band no arc resolves gets
/// arcs of `MIN_ARC`, and Design 3 driven at 1 MHz solves with them.
#[test]
fn gaps_split_into_the_fewest_arcs_that_resolve_the_band() {
    let (radius, section) = ring_section();
    let gap = PI;
    assert_eq!(arc_pieces(&section, radius, gap, MAX_ARC, 0.0).unwrap(), 2);
    assert_eq!(
        arc_pieces(&section, radius, gap, MAX_ARC, 1e12).unwrap(),
        24
    );
    let fast = preset("design3")
        .unwrap()
        .with_override("actuator.drive_frequency_hz", "1e6")
        .unwrap();
    let lin = Linearised::new(&fast).unwrap();
    let ring = lin.mechanism.ring_element.as_ref().unwrap();
    assert!(ring.nodes.len() <= 48 + 10, "{} nodes", ring.nodes.len());
    assert!(ring.fixed_interface_hz().unwrap() < ring.band_hz);
    for band in [2e3, 1e4, 5e4] {
        let pieces = arc_pieces(&section, radius, gap, MAX_ARC, band).unwrap();
        let hz = |p: usize| arc_fixed_interface_hz(&section, radius, gap / p as f64).unwrap();
        assert!(
            hz(pieces) >= band,
            "{band} Hz: {pieces} pieces, {} Hz",
            hz(pieces)
        );
        assert!(
            pieces == 2 || hz(pieces - 1) < band,
            "{band} Hz: {pieces} pieces"
        );
    }
}

/// Spacing the ring's nodes for a band far above the one the analyses ask
/// (`RING_BAND_RATIO` times the flapping frequency, which every preset's
/// attachments already meet but the bare ring's): 50 times the flapping
/// frequency, or twice the arcs' lowest clamped mode where higher, moves no
/// preset's flapping frequency by more than 5·10⁻⁴ (measured: the bare
/// ring −1.5·10⁻⁴, Design 1 −4.0·10⁻⁴, Designs 2 to 4 −3·10⁻⁵, +3·10⁻⁶
/// and 0 at 10⁻⁶).
#[test]
fn a_wider_band_moves_no_flapping_frequency() {
    use ringwing::design::PRESET_NAMES;
    for &name in &PRESET_NAMES {
        let design = preset(name).unwrap();
        let lin = Linearised::new(&design).unwrap();
        let flapping = lin.flapping_hz().unwrap();
        let ring = lin.mechanism.ring_element.as_ref().unwrap();
        let band = (50.0 * flapping).max(2.0 * ring.fixed_interface_hz().unwrap());
        let wide = Mechanism::from_design_resolving(&design, band).unwrap();
        let modal = modal_analysis(&LinearModel::new(&wide).unwrap()).unwrap();
        let fine = modal.flapping_frequency_hz().unwrap();
        assert!(
            (fine - flapping).abs() < 5e-4 * fine,
            "{name}: {flapping} Hz vs {fine} Hz"
        );
        assert!(wide.ring_element.unwrap().nodes.len() > ring.nodes.len());
    }
}

/// The attached-ring model against the beam model (its default mesh) on
/// every preset and archived design: the flapping frequency within 1 %
/// (measured: ring −0.21 %, Design 1 −0.07 %, Designs 2 to 4 +0.01, +0.01
/// and +0.05 %, their first versions +0.12, +0.11 and +0.15 %), where the
/// paper's two-halves model parts from it by up to 20 %.
#[test]
fn the_attached_model_predicts_the_beam_models_flapping_frequency() {
    use ringwing::design::{ARCHIVED_NAMES, PRESET_NAMES};
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        let (prb, fe) = attached_and_fe(&preset(name).unwrap());
        assert!(
            (prb - fe).abs() < 1e-2 * fe,
            "{name}: attached PRB {prb} Hz vs FE {fe} Hz"
        );
    }
}

/// The attached-ring model's 0.5 s start-up against the beam model's on
/// Designs 2 to 4, each at its own model's drive (the flapping frequency):
/// the largest wing-root rotation within 5 % (measured: +0.80, +0.64 and
/// +0.47 %; both models put the paper's drag, −c v, on each wing's centre of
/// pressure).
#[test]
fn the_attached_start_up_follows_the_beam_model() {
    use ringwing::analysis::{StartUp, fe_modal_analysis, fe_start_up, start_up};
    use ringwing::fe::MeshDensity;
    for name in ["design2", "design3", "design4"] {
        let mut design = preset(name).unwrap();
        design.options.prb_model = PrbModel::Attached;
        let prb = start_up(&design, 0.5, None)
            .unwrap()
            .iter()
            .map(|s| s.wing_root_rotation.abs())
            .fold(0.0, f64::max);
        let fe_modes = fe_modal_analysis(&design, MeshDensity::default()).unwrap();
        let fe = fe_start_up(&fe_modes, &design, 0.5, None)
            .unwrap()
            .largest_rotation();
        assert!(
            (prb - fe).abs() < 0.05 * fe,
            "{name}: attached PRB {}° vs FE {}°",
            prb.to_degrees(),
            fe.to_degrees()
        );
    }
}

/// The attached-ring model starts up off resonance too: 0.3 s on Designs 2
/// to 4 at 0.8 to 1.25 times the flapping frequency, each step converged.
#[test]
fn the_attached_start_up_solves_off_resonance() {
    use ringwing::analysis::{Linearised, start_up};
    for name in ["design2", "design3", "design4"] {
        let mut design = preset(name).unwrap();
        design.options.prb_model = PrbModel::Attached;
        let f = Linearised::new(&design).unwrap().flapping_hz().unwrap();
        for ratio in [0.8, 0.9, 1.1, 1.25] {
            if let Err(e) = start_up(&design, 0.3, Some(ratio * f)) {
                panic!("{name} at {ratio} × {f} Hz: {e}");
            }
        }
    }
}

/// The attached model's and the beam model's flapping frequencies (Hz).
fn attached_and_fe(design: &Design) -> (f64, f64) {
    use ringwing::analysis::{Linearised, fe_modal_analysis};
    use ringwing::fe::MeshDensity;
    let mut d = design.clone();
    d.options.prb_model = PrbModel::Attached;
    let prb = Linearised::new(&d).unwrap().flapping_hz().unwrap();
    let fe = fe_modal_analysis(&d, MeshDensity::default())
        .unwrap()
        .flapping_frequency_hz()
        .unwrap();
    (prb, fe)
}

/// A sample across the design space, drawn from a fixed seed: Designs 2 to
/// 4 with every hinge at one elevation from 45° to 85°, every strut lever
/// 1 to 10 mm, ring thickness and radius ±40 % and both flexures' thickness
/// ±50 % about the preset. Where a draw is a valid design (all 24 are), the
/// attached model's flapping frequency is within 2 % of the beam model's
/// (measured: at most +0.57 %).
#[test]
fn the_attached_model_follows_the_beam_model_across_the_design_space() {
    let mut checked = 0;
    let mut worst: (f64, String) = (0.0, String::new());
    for (_, d) in common::design_space_draws(0x5249_4e47, 24) {
        if d.validate().is_err() {
            continue;
        }
        let (prb, fe) = attached_and_fe(&d);
        let error = prb / fe - 1.0;
        if error.abs() > worst.0.abs() {
            worst = (error, d.to_json());
        }
        checked += 1;
    }
    assert!(
        checked >= 18,
        "only {checked} of 24 draws are valid designs"
    );
    assert!(
        worst.0.abs() < 0.02,
        "attached PRB − FE = {:+.2} % on\n{}",
        100.0 * worst.0,
        worst.1
    );
}

/// Moving every hinge of Designs 2 to 4 together retunes the design in
/// both models alike: the derivative of the flapping frequency by the
/// hinges' elevation (central differences, ±2° about 60°) in the attached
/// model within 10 % of the beam model's (measured: −0.03, +0.12 and
/// +0.10 %; −14.7, −16.7 and −38.7 Hz/rad in the beam model, where the
/// paper's model does not move at all).
#[test]
fn the_hinge_angle_derivative_follows_the_beam_model() {
    for name in ["design2", "design3", "design4"] {
        let base = preset(name).unwrap();
        let h = 2f64.to_radians();
        let at = |a: f64| attached_and_fe(&common::with_hinge_elevation(&base, a));
        let ((p1, f1), (p2, f2)) = (at(60f64.to_radians() - h), at(60f64.to_radians() + h));
        let (dp, df) = ((p2 - p1) / (2.0 * h), (f2 - f1) / (2.0 * h));
        assert!(
            df.abs() > 1e-3 * f1,
            "{name}: the beam model's frequency hardly moves ({df} Hz/rad)"
        );
        assert!(
            (dp - df).abs() < 0.1 * df.abs(),
            "{name}: attached ∂f/∂θ = {dp} Hz/rad vs FE {df} Hz/rad"
        );
    }
}

/// Attachments closer along the ring than its thickness share one ring
/// node, each at its own point on it: Design 3 with strut 0's ring end
/// 0.004 rad (0.06 mm) from the lower right hinge builds one node fewer,
/// solves (as an arc element that short, its axial mode near 10 MHz would
/// swamp the modes in round-off) and keeps the beam model's flapping
/// frequency within 1 %.
#[test]
fn attachments_closer_than_the_ring_thickness_share_a_node() {
    use ringwing::design::StrutEnd;
    let base = preset("design3").unwrap();
    let mut close = base.clone();
    let hinge = close.wings[2].ring_angle;
    close.struts[0].from = StrutEnd::Ring {
        angle: hinge + 0.004,
    };
    close.validate().unwrap();
    let nodes = |d: &Design| {
        let mech = Mechanism::from_design(d).unwrap();
        mech.ring_element.unwrap().nodes.len()
    };
    assert_eq!(nodes(&close), nodes(&base) - 1);
    let (prb, fe) = attached_and_fe(&close);
    assert!(
        (prb - fe).abs() < 0.01 * fe,
        "{prb} Hz vs the beam model's {fe} Hz"
    );
}

/// A mode followed through an edit by its shape: every mode of Design 3 is
/// most like itself (MAC 1), and after moving every strut lever by 3 % the
/// flapping mode is most like the new flapping mode (MAC above 0.99).
#[test]
fn modes_are_followed_by_their_shape() {
    use ringwing::analysis::Linearised;
    use ringwing::design::StrutEnd;
    let base = Linearised::new(&preset("design3").unwrap()).unwrap();
    let mass = base.linear.system.mass_matrix();
    for (i, mode) in base.modal.modes.iter().enumerate().skip(3) {
        let (j, mac) = base.modal.most_like(&mode.shape, &mass).unwrap();
        assert_eq!(j, i);
        assert!((mac - 1.0).abs() < 1e-9, "mode {i}: {mac}");
    }
    let mut moved = preset("design3").unwrap();
    for strut in &mut moved.struts {
        if let StrutEnd::Wing { position, .. } = &mut strut.to {
            *position *= 1.03;
        }
    }
    let edited = Linearised::new(&moved).unwrap();
    let flapping = base.modal.flapping_mode().unwrap();
    let (j, mac) = edited
        .modal
        .most_like(&flapping.shape, &edited.linear.system.mass_matrix())
        .unwrap();
    assert_eq!(Some(j), edited.modal.flapping);
    assert!(mac > 0.99, "{mac}");
}
