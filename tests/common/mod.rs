//! Hand-built mechanisms for the verification cases, the `ringwing`
//! command run from a test, and a two-node element's tangent check.
#![allow(dead_code)]

use std::process::{Command, Output};

use nalgebra::{SMatrix, SVector};

use ringwing::design::Ring;
use ringwing::mechanism::{Body, BodyRole, Bushing, Damper, ForcePair, Joint, Mechanism};

fn empty() -> Mechanism {
    Mechanism::empty()
}

/// A body of mass `m` (kg) at the origin on a bushing to the ground with
/// stiffness `k` (N/m) along y, 4k along x and `k_phi` (N m/rad) in rotation,
/// a damper `c` (N s/m) at its centre and an actuator force `f0` (N) along y:
/// along y, m ÿ + c ẏ + k y = F₀ sin ωt.
pub fn mass_spring_damper(m: f64, k: f64, c: f64, f0: f64) -> Mechanism {
    let mut mech = empty();
    mech.bodies.push(Body {
        name: "mass".into(),
        mass: m,
        moment_of_inertia: m * 1e-4,
        centre: [0.0, 0.0],
        role: BodyRole::Other,
        ends: None,
    });
    mech.bushings.push(Bushing {
        name: "spring".into(),
        body_a: 0,
        body_b: None,
        point: [0.0, 0.0],
        stiffness: [[4.0 * k, 0.0, 0.0], [0.0, k, 0.0], [0.0, 0.0, k * 1e-2]],
    });
    mech.dampers.push(Damper {
        name: "damper".into(),
        body: 0,
        point: [0.0, 0.0],
        coefficient: c,
        quadratic: 0.0,
    });
    mech.actuator = Some(ForcePair {
        body_a: 0,
        point_a: [0.0, 0.0],
        body_b: None,
        point_b: [0.0, -1.0],
        force_amplitude: f0,
        signal: ringwing::design::Actuator::default().signal(),
    });
    mech
}

/// A body of mass `m` (kg) and moment of inertia `j_cm` (kg m²) with its
/// centre at (`d`, 0), pinned to the ground at the origin through a torsional
/// spring `k` (N m/rad).
pub fn hinged_body(m: f64, j_cm: f64, d: f64, k: f64) -> Mechanism {
    let mut mech = empty();
    mech.bodies.push(Body {
        name: "body".into(),
        mass: m,
        moment_of_inertia: j_cm,
        centre: [d, 0.0],
        role: BodyRole::Other,
        ends: None,
    });
    mech.joints.push(Joint {
        name: "pivot".into(),
        body_a: 0,
        body_b: None,
        point: [0.0, 0.0],
        stiffness: k,
        flexure: None,
    });
    mech
}

/// The `ringwing` binary run with `args`.
pub fn ringwing(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ringwing"))
        .args(args)
        .output()
        .unwrap()
}

/// The standard output of `ringwing` run with `args`, which must succeed.
pub fn ringwing_ok(args: &[&str]) -> String {
    let out = ringwing(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// A two-node element's tangent K_t at end displacements `u` against central
/// differences of its internal force, relative 10⁻⁶ of K_t's largest entry
/// (steps 10⁻¹⁰ m on translations, 10⁻⁷ rad on rotations).
pub fn assert_tangent_matches_finite_differences(
    element: impl Fn(&SVector<f64, 6>) -> (SVector<f64, 6>, SMatrix<f64, 6, 6>),
    u: SVector<f64, 6>,
) {
    let (_, k) = element(&u);
    let scale = k.amax();
    for j in 0..6 {
        let h = if j % 3 == 2 { 1e-7 } else { 1e-10 };
        let (mut up, mut um) = (u, u);
        up[j] += h;
        um[j] -= h;
        let col = (element(&up).0 - element(&um).0) / (2.0 * h);
        for i in 0..6 {
            assert!(
                (k[(i, j)] - col[i]).abs() < 1e-6 * scale,
                "K[{i},{j}] {} vs {}",
                k[(i, j)],
                col[i]
            );
        }
    }
}

/// Hoppe's n = 2 in-plane frequency of the free thin ring, Hz:
/// ω₂ = (6/√5) √(EI/(ρA R⁴)), EI = E w t³/12, ρA = ρ w t.
pub fn hoppe_n2_hz(ring: &Ring) -> f64 {
    let ei = ring.material.youngs_modulus * ring.width * ring.thickness.powi(3) / 12.0;
    let rho_a = ring.material.density * ring.width * ring.thickness;
    6.0 / 5f64.sqrt() * (ei / (rho_a * ring.radius.powi(4))).sqrt() / (2.0 * std::f64::consts::PI)
}

/// Shipped design `name` in the paper's two-halves PRB model (for the
/// checks of that model's own identities and calibration): for Designs 2 to
/// 4 their first versions, `design3-v1`, which were calibrated in it.
pub fn paper_preset(name: &str) -> ringwing::design::Design {
    let name = match name {
        "design2" | "design3" | "design4" => format!("{name}-v1"),
        other => other.to_owned(),
    };
    let mut design = ringwing::design::preset(&name).expect("a shipped design");
    design.options.prb_model = ringwing::design::PrbModel::TwoHalves;
    design
}

/// Every natural frequency (Hz, ascending) of a beam model's rest pencil by a
/// dense solve: the Cholesky reduction L⁻¹ K L⁻ᵀ and nalgebra's symmetric
/// eigensolver (the referee of the sparse eigensolver).
pub fn dense_frequencies(model: &ringwing::fe::FeModel) -> Vec<f64> {
    let rest = model
        .frame
        .rest_matrices(&model.point_masses, &model.springs)
        .unwrap();
    let (k, m) = (rest.stiffness.to_dense(), rest.mass.to_dense());
    let l_inv = m.cholesky().unwrap().l().try_inverse().unwrap();
    let a = &l_inv * &k * l_inv.transpose();
    let mut dense: Vec<f64> = (&a + a.transpose())
        .scale(0.5)
        .symmetric_eigenvalues()
        .iter()
        .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    dense.sort_by(f64::total_cmp);
    dense
}

/// `design` with every wing's ring point at `elevation` (rad) above or
/// below the horizontal, each in its own quadrant.
pub fn with_hinge_elevation(
    design: &ringwing::design::Design,
    elevation: f64,
) -> ringwing::design::Design {
    let mut d = design.clone();
    for mount in &mut d.wings {
        let (s, c) = mount.ring_angle.sin_cos();
        mount.ring_angle = (s.signum() * elevation.sin()).atan2(c.signum() * elevation.cos());
    }
    d
}

/// `count` designs across the design space the presets span, drawn from
/// `seed`, in turn about Designs 2, 3 and 4 (the preset's name beside each):
/// every hinge at one elevation from 45° to 85°, every strut lever 1 to
/// 10 mm, ring thickness and radius ±40 % and both flexures' thickness
/// ±50 %, the same change on every wing and strut (so that each draw keeps
/// its preset's mirror symmetry). Not every draw need be a valid design.
pub fn design_space_draws(
    mut seed: u64,
    count: usize,
) -> Vec<(&'static str, ringwing::design::Design)> {
    use ringwing::design::StrutEnd;
    // A 64-bit linear congruential generator (Knuth's MMIX constants).
    let mut uniform = |lo: f64, hi: f64| {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
    };
    (0..count)
        .map(|i| {
            let name = ["design2", "design3", "design4"][i % 3];
            let base = ringwing::design::preset(name).expect("a shipped design");
            let mut d = with_hinge_elevation(&base, uniform(45.0, 85.0).to_radians());
            let lever = uniform(1e-3, 10e-3);
            for strut in &mut d.struts {
                for end in [&mut strut.from, &mut strut.to] {
                    if let StrutEnd::Wing { position, .. } = end {
                        *position = lever;
                    }
                }
            }
            d.ring.thickness *= uniform(0.6, 1.4);
            d.ring.radius *= uniform(0.6, 1.4);
            let flexure = uniform(0.5, 1.5);
            d.wing_hinge.thickness *= flexure;
            d.strut_hinge.thickness *= flexure;
            (name, d)
        })
        .collect()
}
