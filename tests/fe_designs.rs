//! The beam model of every design (`fe::mesh`) and its modes
//! (`analysis::fe_modal_analysis`), against numbers from the design's own
//! dimensions: Hoppe's free-ring frequencies through the mesher, the mesh's
//! geometry and mass, the three rigid modes of free flight, and convergence
//! under mesh refinement.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use ringwing::analysis::fe_modal_analysis;
use ringwing::design::{ARCHIVED_NAMES, PRESET_NAMES, StrutEnd, WingRoot, preset};
use ringwing::fe::{BeamRole, MeshDensity, mesh};
use ringwing::modes::ModeKind;

fn length(frame: &ringwing::fe::Frame, beam: &ringwing::fe::Beam) -> f64 {
    let (a, b) = (frame.nodes[beam.a], frame.nodes[beam.b]);
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// The bare ring through the design mesher (72 beams): Hoppe's in-plane
/// pairs ω_n = n(n²−1)/√(n²+1) √(EI/(ρA R⁴)), n = 2, 3, 4 (docs/model.md §2:
/// 566.8, 1603.1, 3073.8 Hz for this ring) within 0.5 %.
#[test]
fn the_bare_ring_preset_rings_at_hoppes_frequencies() {
    let d = preset("ring").unwrap();
    let fe = fe_modal_analysis(&d, MeshDensity::default()).unwrap();
    let r = &d.ring;
    let ei = r.material.youngs_modulus * r.width * r.thickness.powi(3) / 12.0;
    let rho_a = r.material.density * r.width * r.thickness;
    let base = (ei / (rho_a * r.radius.powi(4))).sqrt() / (2.0 * PI);
    // The actuator's force pair drives the n = 2 pair hardest.
    let f2 = 6.0 / 5f64.sqrt() * base;
    let flapping = fe.flapping_frequency_hz().unwrap();
    assert!(
        (flapping - f2).abs() < 5e-3 * f2,
        "flapping {flapping} vs {f2}"
    );
    for (k, n) in [2.0_f64, 3.0, 4.0].iter().enumerate() {
        let hoppe = n * (n * n - 1.0) / (n * n + 1.0).sqrt() * base;
        for m in [&fe.modes[3 + 2 * k], &fe.modes[4 + 2 * k]] {
            let f = m.frequency_hz;
            assert!((f - hoppe).abs() < 5e-3 * hoppe, "n = {n}: {f} vs {hoppe}");
        }
    }
}

/// Every preset's mesh: at least 48 ring beams; a ring node at every wing
/// hinge, strut end and actuator point; each hinged wing's flexure of the
/// hinge's real length and bending stiffness, centred on its ring point; each strut's flexures of the
/// strut hinge's length; the total mass equal to the sum of the parts
/// computed from the design's dimensions.
#[test]
fn every_preset_meshes_to_its_real_geometry_and_mass() {
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        let d = preset(name).unwrap();
        let model = mesh(&d, MeshDensity::default()).unwrap();
        let frame = &model.frame;
        let r = d.ring.radius;
        let ring_beams = model.roles.iter().filter(|r| **r == BeamRole::Ring).count();
        assert!(ring_beams >= 48, "{name}: {ring_beams} ring beams");
        let on_ring = |angle: f64| {
            let p = [r * angle.cos(), r * angle.sin()];
            frame
                .nodes
                .iter()
                .any(|n| (n[0] - p[0]).hypot(n[1] - p[1]) < 1e-12)
        };
        assert!(
            on_ring(PI / 2.0) && on_ring(-PI / 2.0),
            "{name}: actuator nodes"
        );
        for w in &d.wings {
            assert!(
                on_ring(w.ring_angle),
                "{name}: hinge node at {}",
                w.ring_angle
            );
        }
        for s in &d.struts {
            for end in [&s.from, &s.to] {
                if let StrutEnd::Ring { angle } = end {
                    assert!(on_ring(*angle), "{name}: strut node at {angle}");
                }
            }
        }
        let h = &d.wing_hinge;
        let hinge_ei =
            h.bending_modulus(d.options.plane_strain_hinges) * h.width * h.thickness.powi(3) / 12.0;
        for (i, mount) in d.wings.iter().enumerate() {
            let flexure: Vec<_> = frame
                .beams
                .iter()
                .zip(&model.roles)
                .filter(|(_, r)| **r == BeamRole::WingFlexure { wing: i })
                .map(|(b, _)| b)
                .collect();
            let total: f64 = flexure.iter().map(|b| length(frame, b)).sum();
            match mount.root {
                WingRoot::Hinged => {
                    assert!((total - h.length).abs() < 1e-12, "{name} wing {i}: {total}");
                    for b in &flexure {
                        let ei = b.section.bending_stiffness;
                        assert!((ei - hinge_ei).abs() < 1e-9 * hinge_ei);
                    }
                    // From the ring point along the wing, as the attached
                    // PRB model's connector.
                    let p = d.ring_point(mount.ring_angle);
                    let dir = mount.side.sign();
                    let xs: Vec<f64> = flexure
                        .iter()
                        .flat_map(|b| [frame.nodes[b.a][0], frame.nodes[b.b][0]])
                        .collect();
                    let (lo, hi) = xs
                        .iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                            (a.min(x), b.max(x))
                        });
                    let (near, far) = if dir > 0.0 { (lo, hi) } else { (hi, lo) };
                    assert!(
                        (near - p[0]).abs() < 1e-12 && (far - p[0] - dir * h.length).abs() < 1e-12,
                        "{name} wing {i}: flexure from {lo} to {hi} m, ring point {}",
                        p[0]
                    );
                }
                WingRoot::Clamped => assert!(flexure.is_empty()),
            }
        }
        for (i, _) in d.struts.iter().enumerate() {
            let total: f64 = frame
                .beams
                .iter()
                .zip(&model.roles)
                .filter(|(_, r)| **r == BeamRole::StrutFlexure { strut: i })
                .map(|(b, _)| length(frame, b))
                .sum();
            let expected = 2.0 * d.strut_hinge.length;
            assert!(
                (total - expected).abs() < 1e-12,
                "{name} strut {i}: {total}"
            );
        }
        // Mass from the design: ring, flexures, spars and membranes, strut
        // rods and their flexures, actuator; a hinged wing's flexure runs
        // from its ring point along the wing, the spar from its end.
        let ring_mass = d.ring.material.density * 2.0 * PI * r * d.ring.width * d.ring.thickness;
        let w = &d.wing;
        let spar_density = w.spar.material.density * PI * w.spar.diameter.powi(2) / 4.0
            + w.membrane.material.density * w.membrane.thickness * w.chord;
        let flexure_density =
            |f: &ringwing::design::FlexureHinge| f.material.density * f.width * f.thickness;
        let mut expected = ring_mass + d.actuator.mass;
        for mount in &d.wings {
            let flexure = match mount.root {
                WingRoot::Hinged => h.length,
                WingRoot::Clamped => 0.0,
            };
            expected += flexure_density(h) * flexure + spar_density * (w.span - flexure);
        }
        let rod_density = d.strut.material.density * PI * d.strut.diameter.powi(2) / 4.0;
        for s in &d.struts {
            let (a, b) = (
                d.strut_end_point(&s.from).unwrap(),
                d.strut_end_point(&s.to).unwrap(),
            );
            let l = (b[0] - a[0]).hypot(b[1] - a[1]);
            let lf = d.strut_hinge.length;
            expected += flexure_density(&d.strut_hinge) * 2.0 * lf + rod_density * (l - 2.0 * lf);
        }
        let chord_mass: f64 = frame
            .beams
            .iter()
            .map(|b| b.section.line_density * length(frame, b))
            .sum::<f64>()
            + model.point_masses.iter().map(|p| p.1).sum::<f64>();
        // Straight ring chords are a little shorter than the arc.
        let chord_ring =
            ring_mass * (ring_beams as f64 / PI * (PI / ring_beams as f64).sin() - 1.0);
        assert!(
            (chord_mass - (expected + chord_ring)).abs() < 1e-3 * expected,
            "{name}: mesh {chord_mass} kg, design {expected} kg"
        );
    }
}

/// Free flight: exactly three rigid modes, far below the first elastic one,
/// and a flapping mode wherever there is an actuator force.
#[test]
fn three_rigid_modes_then_the_elastic_ones() {
    for name in ["design1", "design2", "design3", "design4"] {
        let fe = fe_modal_analysis(&preset(name).unwrap(), MeshDensity::default()).unwrap();
        let kinds: Vec<_> = fe.modes.iter().map(|m| m.kind).collect();
        assert_eq!(&kinds[..3], &[ModeKind::Rigid; 3], "{name}");
        assert!(
            fe.modes[3].frequency_hz > 1.0,
            "{name}: {}",
            fe.modes[3].frequency_hz
        );
        assert_eq!(
            kinds.iter().filter(|k| **k == ModeKind::Flapping).count(),
            1
        );
        assert!(fe.flapping_frequency_hz().is_some());
    }
}

/// Halving every element changes the flapping frequency by less than 0.5 %.
#[test]
fn the_flapping_frequency_converges_under_refinement() {
    for name in ["design1", "design3"] {
        let d = preset(name).unwrap();
        let coarse = MeshDensity::default();
        let fine = MeshDensity {
            ring_elements: 2 * coarse.ring_elements,
            flexure_elements: 2 * coarse.flexure_elements,
            spar_elements: 2 * coarse.spar_elements,
            strut_elements: 2 * coarse.strut_elements,
        };
        let f0 = fe_modal_analysis(&d, coarse)
            .unwrap()
            .flapping_frequency_hz()
            .unwrap();
        let f1 = fe_modal_analysis(&d, fine)
            .unwrap()
            .flapping_frequency_hz()
            .unwrap();
        assert!((f1 - f0).abs() < 5e-3 * f1, "{name}: {f0} -> {f1} Hz");
    }
}

/// The FE frequency response by modal superposition against the direct
/// complex solve (K − ω²M + iωC) x = f F₀ of the whole beam model, at three
/// frequencies around Design 1's and Design 3's flapping modes: wing-root
/// rotation and stroke within 0.5 %.
#[test]
fn the_fe_frequency_response_matches_the_direct_solve() {
    use nalgebra::{DMatrix, DVector};
    use num_complex::Complex64;
    use ringwing::analysis::fe_frequency_response;

    for name in ["design1", "design3"] {
        let fe = fe_modal_analysis(&preset(name).unwrap(), MeshDensity::default()).unwrap();
        let f0 = fe.flapping_frequency_hz().unwrap();
        let model = &fe.model;
        let n = model.frame.dof();
        let rest = model
            .frame
            .rest_matrices(&model.point_masses, &model.springs)
            .unwrap();
        let (k, m) = (rest.stiffness.to_dense(), rest.mass.to_dense());
        let mut c = DMatrix::<f64>::zeros(n, n);
        for &(dof, coefficient) in &model.dampers {
            c[(dof, dof)] += coefficient;
        }
        let [top, bottom] = model.actuator;
        let mut f = DVector::zeros(n);
        f[3 * top + 1] = model.force_amplitude;
        f[3 * bottom + 1] = -model.force_amplitude;
        let sweep = fe_frequency_response(&fe, 0.9 * f0, 1.1 * f0, 3).unwrap();
        for p in &sweep.points {
            let w = 2.0 * PI * p.frequency_hz;
            let a = DMatrix::from_fn(n, n, |i, j| {
                Complex64::new(k[(i, j)] - w * w * m[(i, j)], w * c[(i, j)])
            });
            let x = a.lu().solve(&f.map(|v| Complex64::new(v, 0.0))).unwrap();
            let stroke = (x[3 * top + 1] - x[3 * bottom + 1]).norm();
            assert!(
                (p.stroke_amplitude - stroke).abs() < 5e-3 * stroke,
                "{name} at {} Hz: stroke {} vs {stroke}",
                p.frequency_hz,
                p.stroke_amplitude
            );
            let wing = model.wings[0];
            if wing.spar_root != wing.ring {
                let rotation = (x[3 * wing.spar_root + 2] - x[3 * wing.ring + 2]).norm();
                assert!(
                    (p.wing_root_rotation_amplitude - rotation).abs() < 5e-3 * rotation,
                    "{name}: rotation {} vs {rotation}",
                    p.wing_root_rotation_amplitude
                );
            }
        }
    }
}

/// Design 1, whose wings are clamped beams, resonates alike in both models:
/// FE and PRB peaks within 1 %, quality factors within 10 %.
#[test]
fn design1_resonates_alike_in_the_fe_and_prb_models() {
    use ringwing::analysis::{Linearised, fe_frequency_response, frequency_response};

    let d = preset("design1").unwrap();
    let lin = Linearised::new(&d).unwrap();
    let prb = frequency_response(
        &lin.linear,
        &lin.modal,
        lin.force_amplitude(),
        150.0,
        210.0,
        200,
    )
    .unwrap()
    .peak
    .unwrap();
    let fe = fe_modal_analysis(&d, MeshDensity::default()).unwrap();
    let fe = fe_frequency_response(&fe, 150.0, 210.0, 200)
        .unwrap()
        .peak
        .unwrap();
    assert!((fe.frequency_hz - prb.frequency_hz).abs() < 0.01 * prb.frequency_hz);
    let (qf, qp) = (fe.quality_factor.unwrap(), prb.quality_factor.unwrap());
    assert!((qf - qp).abs() < 0.1 * qp, "Q: FE {qf}, PRB {qp}");
}

/// The sparse shift-invert block Krylov eigensolver (`fe::lowest_modes`)
/// against nalgebra's dense symmetric eigensolver on the Cholesky-reduced
/// pencil L⁻¹ K L⁻ᵀ of every preset's whole beam model: the 57 lowest
/// elastic frequencies within 10⁻⁵ (the rigid modes read 0 in both), and
/// the actuator participation shares of the modes found adding up to at most
/// 1 (to the round-off of the static solve, 10⁻⁵) and more than 0.9. On the
/// bare ring and Design 1: the short thin flexures of Designs 2 to 4 (10 µm
/// of the presets; 0.86 to 1.2 mm of the archived first versions) put the
/// pencil's largest eigenvalue near 10¹⁸ s⁻², where the dense solver's
/// backward error ε‖A‖ (about 100 s⁻²) is half a per cent of the flapping
/// mode's ω² (Design 2 came out 0.1 % off in frequency, its first version
/// 0.04 %), so it cannot referee them (CalculiX does, `tests/calculix.rs`).
#[test]
fn sparse_modes_match_the_dense_eigensolver() {
    use ringwing::analysis::FE_MODES;

    for name in ["ring", "design1"] {
        let fe = fe_modal_analysis(&preset(name).unwrap(), MeshDensity::default()).unwrap();
        let n = fe.model.frame.dof();
        let dense = common::dense_frequencies(&fe.model);
        assert_eq!(fe.modes.len(), FE_MODES.min(n), "{name}");
        for (i, mode) in fe.modes.iter().enumerate().skip(3) {
            let d = dense[i];
            assert!(
                (mode.frequency_hz - d).abs() <= 1e-5 * d,
                "{name} mode {i}: {} vs dense {d} Hz",
                mode.frequency_hz
            );
        }
        assert!(
            dense[..3].iter().all(|&f| f < 1.0),
            "{name}: {:?}",
            &dense[..3]
        );
        let shares: f64 = fe.modes.iter().map(|m| m.actuator_participation).sum();
        assert!(
            shares <= 1.0 + 1e-5 && shares > 0.9,
            "{name}: shares {shares}"
        );
    }
}
