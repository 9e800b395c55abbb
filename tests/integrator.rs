//! The generalised-α integrator's order of accuracy and its conservation of
//! the centre of mass under internal forces, and the reduction of viscous
//! dampers to the hinge (docs/model.md §4 and §5).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use nalgebra::DVector;
use ringwing::analysis::{Linearised, TRANSIENT_STEPS_PER_PERIOD};
use ringwing::mechanism::{Damper, Mechanism};
use ringwing::prb::{LinearModel, Transient, TransientSettings};

/// Releases `mech` at rest from `q0`, steps 2¼ periods of the circular
/// frequency `omega` with `steps_per_period` steps (a multiple of 4) and
/// returns the error of coordinate `coordinate` against its exact
/// `amplitude · cos ωt` at the run's final time.
///
/// Why 2¼ periods and not a whole number: the method's leading error on a
/// free oscillator is its period error Δω/ω = O((ωh)²) (its amplitude error
/// is O((ωh)³) per radian for ρ∞ < 1 and zero for ρ∞ = 1). The error
/// A[cos ω̃t − cos ωt] ≈ −A sin(ωt) Δω t − ½ A cos(ωt) (Δω t)² shows the
/// phase error to first order only where sin ωt ≠ 0; at whole periods it
/// is quadratic in it and the measured order comes out as 4 (measured:
/// 3.99 and 4.02). At 2¼ periods sin ωt = 1 and cos ωt = 0.
fn release_error(
    mech: &Mechanism,
    q0: DVector<f64>,
    omega: f64,
    coordinate: usize,
    amplitude: f64,
    steps_per_period: u32,
    rho_infinity: f64,
) -> f64 {
    let mut settings = TransientSettings::new(omega / (2.0 * PI), steps_per_period);
    settings.rho_infinity = rho_infinity;
    let mut run = Transient::from_configuration(mech, settings, q0).unwrap();
    assert_eq!(steps_per_period % 4, 0);
    for _ in 0..(9 * steps_per_period / 4) {
        run.step().unwrap();
    }
    let t = run.time();
    assert!((t * omega / (2.0 * PI) - 2.25).abs() < 1e-9, "t = {t}");
    run.configuration()[coordinate] - amplitude * (omega * t).cos()
}

/// log₂ of the error ratio between N and 2N steps per period, for the
/// start-up's ρ∞ (the default of `TransientSettings::new`, N = the start-up's
/// `TRANSIENT_STEPS_PER_PERIOD`) and for ρ∞ = 1; with the errors.
fn measured_orders(
    mech: &Mechanism,
    q0: &DVector<f64>,
    omega: f64,
    coordinate: usize,
    amplitude: f64,
) -> Vec<(f64, f64, f64, f64)> {
    let start_up_rho = TransientSettings::new(1.0, TRANSIENT_STEPS_PER_PERIOD).rho_infinity;
    assert_eq!(start_up_rho, 0.95);
    let n = TRANSIENT_STEPS_PER_PERIOD;
    [start_up_rho, 1.0]
        .iter()
        .map(|&rho| {
            let coarse = release_error(mech, q0.clone(), omega, coordinate, amplitude, n, rho);
            let fine = release_error(mech, q0.clone(), omega, coordinate, amplitude, 2 * n, rho);
            (rho, coarse, fine, (coarse / fine).abs().log2())
        })
        .collect()
}

/// Second order of the generalised-α method (Chung & Hulbert 1993; Arnold &
/// Brüls 2007 for index-3 DAEs), as an ODE: the undamped, unforced
/// mass-spring (m = 2 g, k = 800 N/m, ω = √(k/m) = 632.46 rad/s, no joints)
/// released at rest from y₀ = 1 mm has y(t) = y₀ cos ωt exactly. After 2¼
/// periods at h = T/48 (the start-up's step) and h/2, the error ratio is
/// 2² within 10 % (log₂ between 1.8 and 2.2), for ρ∞ = 0.95 (the
/// start-up's) and ρ∞ = 1 (the trapezoidal rule).
#[test]
fn generalised_alpha_is_second_order_on_a_mass_spring() {
    let (m, k, y0) = (2e-3, 800.0, 1e-3);
    let mech = common::mass_spring_damper(m, k, 0.0, 0.0);
    let q0 = DVector::from_vec(vec![0.0, y0, 0.0]);
    for (rho, coarse, fine, order) in measured_orders(&mech, &q0, (k / m).sqrt(), 1, y0) {
        assert!(
            (1.8..=2.2).contains(&order),
            "rho {rho}: errors {coarse:e}, {fine:e}, order {order}"
        );
        // The errors are the method's, not round-off or Newton's.
        assert!(fine.abs() > 1e-9 * y0, "rho {rho}: {fine:e}");
    }
}

/// At ρ∞ = 1 the generalised-α method is the trapezoidal rule (α_m = α_f =
/// ½, γ = ½, β = ¼, and a_n = q̈_n from a consistent start), whose discrete
/// solution of the free oscillator released at rest is known in closed form
/// (Newmark's average-acceleration method: y_{n+1} − 2 cos(ω̃h) y_n + y_{n−1}
/// = 0 with y₁ = y₀ cos ω̃h): y_n = y₀ cos(n ω̃ h), tan(ω̃h/2) = ωh/2, a
/// pure period elongation without amplitude error. The mass-spring of the
/// test above after 2¼ periods at h = T/48 must reproduce it to round-off
/// (10⁻⁹ of the 2 % error), and stay within ±y₀ at every step.
#[test]
fn trapezoidal_rule_reproduces_its_closed_form_discrete_solution() {
    let (m, k, y0) = (2e-3, 800.0, 1e-3);
    let mech = common::mass_spring_damper(m, k, 0.0, 0.0);
    let omega = (k / m).sqrt();
    let mut settings = TransientSettings::new(omega / (2.0 * PI), TRANSIENT_STEPS_PER_PERIOD);
    settings.rho_infinity = 1.0;
    let h = settings.time_step;
    let omega_h = 2.0 * (0.5 * omega * h).atan();
    let q0 = DVector::from_vec(vec![0.0, y0, 0.0]);
    let mut run = Transient::from_configuration(&mech, settings, q0).unwrap();
    let steps = 9 * TRANSIENT_STEPS_PER_PERIOD / 4;
    for n in 1..=steps {
        run.step().unwrap();
        let y = run.configuration()[1];
        let discrete = y0 * (f64::from(n) * omega_h).cos();
        assert!(y.abs() <= y0 * (1.0 + 1e-12), "step {n}: {y:e}");
        if n == steps {
            let error = discrete - y0 * (omega * run.time()).cos();
            assert!(error.abs() > 1e-2 * y0, "{error:e}");
            assert!(
                (y - discrete).abs() < 1e-9 * error.abs(),
                "{y:e} vs {discrete:e}"
            );
        }
    }
}

/// Second order with the constraint (the index-3 DAE): a body pinned to
/// the ground 20 mm from its centre with a torsional spring (the card's
/// pinned wing, m = 0.2 g, J_cm of a 40 mm plate, k = 10⁻³ N m/rad,
/// ω² = k/(J_cm + m d²) = 9375 s⁻²) released at rest from φ₀ = 0.2 rad.
/// About a fixed pin, (J_cm + m d²) φ̈ = −k φ holds at any amplitude, so
/// φ(t) = φ₀ cos ωt exactly although the coordinates (x, y, φ) move on a
/// circle. Errors after 2¼ periods at h = T/48 and h/2: log₂ of their
/// ratio between 1.8 and 2.2 for ρ∞ = 0.95 and 1.
#[test]
fn generalised_alpha_is_second_order_on_a_pinned_body() {
    let (m, d, k, phi0) = (0.2e-3, 0.02, 1e-3, 0.2_f64);
    let j_cm = m * 0.04_f64.powi(2) / 12.0;
    let mech = common::hinged_body(m, j_cm, d, k);
    let omega = (k / (j_cm + m * d * d)).sqrt();
    assert!((omega * omega - 9375.0).abs() < 1e-9 * 9375.0);
    let q0 = DVector::from_vec(vec![d * phi0.cos(), d * phi0.sin(), phi0]);
    for (rho, coarse, fine, order) in measured_orders(&mech, &q0, omega, 2, phi0) {
        assert!(
            (1.8..=2.2).contains(&order),
            "rho {rho}: errors {coarse:e}, {fine:e}, order {order}"
        );
        assert!(fine.abs() > 1e-6 * phi0, "rho {rho}: {fine:e}");
    }
}

/// Mass-weighted centre of the bodies in configuration `q` (x, y, φ per
/// body), m.
fn centre_of_mass(mech: &Mechanism, q: &DVector<f64>) -> [f64; 2] {
    let total = mech.total_mass();
    let mut c = [0.0; 2];
    for (i, b) in mech.bodies.iter().enumerate() {
        c[0] += b.mass * q[3 * i];
        c[1] += b.mass * q[3 * i + 1];
    }
    [c[0] / total, c[1] / total]
}

/// The actuator is an internal force pair (docs/model.md §1), and so are the
/// ring bushing, the hinge springs and the joints' constraint forces: in
/// free flight they cannot move the centre of mass. Design 3 without its
/// dampers, driven by its actuator at its flapping frequency from rest for
/// 0.1 s (the start-up's 48 steps per period, ρ∞ = 0.95): the mass-weighted
/// centre of the bodies stays where it started, while the ring halves
/// stroke by a fraction of a millimetre.
///
/// Design 3 is mirror-symmetric about both axes, which alone would keep its
/// centre at the origin; the second run scales the masses of R1 (×1.5),
/// wing 0 (×0.6) and strut 1 (×2) to break every symmetry, so that only
/// momentum conservation can hold the centre. The generalised-α update is
/// linear in the accelerations, and every Newton correction keeps
/// Σ m q̈ = Σ(internal forces) = 0, so the discrete scheme conserves it
/// exactly; what remains is the round-off of updating coordinates of
/// |q| ≲ 0.05 m (ε|q| ≈ 10⁻¹⁷ m per operation) over ~100 steps of a few
/// Newton iterations each, i.e. of order 10⁻¹⁷ to 10⁻¹⁶ m (measured:
/// 1·10⁻¹⁷ and 2·10⁻¹⁷ m). The tolerance, 10⁻¹⁴ m, is about 1000 ε|q| and
/// 10⁻¹¹ of the stroke (≈ 0.9 mm): a net force that is not internal, even
/// one of 10⁻¹⁴ N over the 0.1 s, would move the ≈ 2.2 g mechanism's
/// centre by F t²/(2M) ≈ 2·10⁻¹⁴ m.
#[test]
fn internal_forces_keep_the_centre_of_mass_in_place() {
    let lin = Linearised::new(&common::paper_preset("design3")).unwrap();
    let drive = lin.flapping_hz().unwrap();
    let mut free = lin.mechanism.clone();
    free.dampers.clear();
    assert!(free.actuator.as_ref().unwrap().force_amplitude > 0.0);
    assert_eq!(free.gravity, [0.0, 0.0]);
    let mut lopsided = free.clone();
    let scale = |m: &mut Mechanism, name: &str, f: f64| {
        let b = m.bodies.iter_mut().find(|b| b.name.starts_with(name));
        b.unwrap().mass *= f;
    };
    scale(&mut lopsided, "R1", 1.5);
    scale(&mut lopsided, "wing 0", 0.6);
    scale(&mut lopsided, "strut 1", 2.0);
    for (name, mech) in [("design3", &free), ("lopsided", &lopsided)] {
        let settings = TransientSettings::new(drive, TRANSIENT_STEPS_PER_PERIOD);
        let mut run = Transient::from_rest(mech, settings).unwrap();
        let start = centre_of_mass(mech, run.configuration());
        let (mut drift, mut stroke) = (0.0_f64, 0.0_f64);
        while run.time() < 0.1 {
            run.step().unwrap();
            let c = centre_of_mass(mech, run.configuration());
            drift = drift.max((c[0] - start[0]).hypot(c[1] - start[1]));
            stroke = stroke.max(run.sample().stroke.abs());
        }
        assert!(drift < 1e-14, "{name}: centre moved {drift:e} m");
        assert!(stroke > 1e-5, "{name}: stroke {stroke:e} m");
    }
}

/// A viscous damper c at a body point p (force −c v_p) on a body pinned to
/// the ground at the origin: v_p = φ̇ ẑ × p, so its dissipation c |v_p|² is
/// that of a rotational damper c |p|² on φ (docs/model.md §4: equivalent
/// to a rotational damper c r_cp² at the hinge). Body centre at 20 mm,
/// c = 2.5·10⁻³ N s/m at r = 28 mm on the body's axis and at the same
/// distance 40° off it: the 1 × 1 reduced damping matrix (the reduced
/// coordinate is φ itself) is c r² = 1.96·10⁻⁶ N m s.
#[test]
fn damper_on_a_hinged_body_is_a_rotational_damper_c_r_squared() {
    let (m, d, c, r) = (0.2e-3, 0.02, 2.5e-3, 0.028_f64);
    let j_cm = m * 0.04_f64.powi(2) / 12.0;
    for angle in [0.0_f64, 40.0_f64.to_radians()] {
        let mut mech = common::hinged_body(m, j_cm, d, 1e-3);
        mech.dampers.push(Damper {
            name: "drag".into(),
            body: 0,
            point: [r * angle.cos(), r * angle.sin()],
            coefficient: c,
            quadratic: 0.0,
        });
        let lin = LinearModel::new(&mech).unwrap();
        assert_eq!(lin.dof(), 1);
        assert_eq!(lin.basis[(2, 0)], 1.0, "the reduced coordinate is φ");
        let expected = c * r * r;
        assert!((expected - 1.96e-6).abs() < 1e-12 * 1.96e-6);
        let got = lin.damping[(0, 0)];
        assert!(
            (got - expected).abs() < 1e-9 * expected,
            "angle {angle}: {got:e} vs {expected:e}"
        );
    }
}

/// Design 3's rigid hinged wings: each wing's drag damper, as the mechanism
/// builds it, sits on the wing's body at r_cp = 0.7 × 35 mm = 24.5 mm from
/// its hinge with the design's c = 2.5·10⁻³ N s/m. That wing alone, pinned
/// to the ground at its hinge point with its damper, has the reduced
/// rotational damping c r_cp² = 1.500625·10⁻⁶ N m s.
#[test]
fn design3_wing_damper_reduces_to_c_r_cp_squared_at_the_hinge() {
    let design = common::paper_preset("design3");
    let mech = Mechanism::from_design(&design).unwrap();
    let c = design.aerodynamics.damping_coefficient;
    let r_cp = design.wing.centre_of_pressure_fraction * design.wing.span;
    assert_eq!(design.wing.segments, 1);
    assert!((c * r_cp * r_cp - 1.500625e-6).abs() < 1e-12 * 1.500625e-6);
    assert_eq!(mech.wings.len(), 4);
    for (i, probe) in mech.wings.iter().enumerate() {
        let hinge = mech
            .joints
            .iter()
            .find(|j| j.name == format!("{} hinge", probe.name))
            .unwrap();
        let body = hinge.body_a;
        let dampers: Vec<&Damper> = mech.dampers.iter().filter(|d| d.body == body).collect();
        assert_eq!(dampers.len(), 1, "wing {i}");
        let damper = dampers[0];
        assert_eq!(damper.coefficient, c);
        let arm = (damper.point[0] - hinge.point[0]).hypot(damper.point[1] - hinge.point[1]);
        assert!((arm - r_cp).abs() < 1e-12, "wing {i}: {arm}");

        let mut alone = Mechanism::empty();
        alone.bodies.push(mech.bodies[body].clone());
        let mut pin = hinge.clone();
        pin.body_a = 0;
        pin.body_b = None;
        alone.joints.push(pin);
        let mut drag = damper.clone();
        drag.body = 0;
        alone.dampers.push(drag);
        let lin = LinearModel::new(&alone).unwrap();
        assert_eq!(lin.basis[(2, 0)], 1.0, "the reduced coordinate is φ");
        let expected = c * r_cp * r_cp;
        let got = lin.damping[(0, 0)];
        assert!(
            (got - expected).abs() < 1e-9 * expected,
            "wing {i}: {got:e} vs {expected:e}"
        );
    }
}

/// A start that cannot begin is refused on the first step, and on every
/// step after: a massless body pulled by a biased solenoid at t = 0 has no
/// consistent initial acceleration, whether the run uses the mechanism's
/// mirror symmetry (it is its own image in the vertical axis) or not.
#[test]
fn a_start_without_a_consistent_acceleration_is_refused_at_every_step() {
    let mut mech = common::mass_spring_damper(0.0, 800.0, 0.4, 0.1);
    if let Some(actuator) = &mut mech.actuator {
        actuator.signal = ringwing::design::DriveSignal {
            waveform: ringwing::design::Waveform::Pulling,
            bias: 0.5,
        };
    }
    for mirror_symmetry in [true, false] {
        let settings = TransientSettings {
            mirror_symmetry,
            ..TransientSettings::new(100.0, 48)
        };
        let mut run = Transient::from_rest(&mech, settings).unwrap();
        for _ in 0..2 {
            let refused = run.step().unwrap_err().to_string();
            assert!(refused.contains("initial acceleration"), "{refused}");
            assert_eq!(run.time(), 0.0);
        }
    }
}
