//! Energy: conservation in undamped, unforced motion; constraint drift; the
//! balance of actuator work and aerodynamic dissipation over a steady cycle
//! (the paper's Eq. 2; docs/model.md §5, §6).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::f64::consts::PI;

use ringwing::analysis::{Linearised, TRANSIENT_STEPS_PER_PERIOD, energy_balance, start_up};
use ringwing::design::{Design, PrbModel, preset};
use ringwing::prb::{Transient, TransientSettings};

/// `design` released at rest with its flapping mode's velocity for a 10°
/// wing-root amplitude (a velocity rather than a displaced shape: a linear
/// shape at a finite amplitude stretches the attached model's axially stiff
/// connectors), with no damping and no force, integrated for 100 periods at
/// `steps` steps per period with ρ∞ = `rho_infinity`: the largest relative
/// change of the total energy and the largest constraint violation (m).
fn released_flapping(design: &Design, steps: u32, rho_infinity: f64) -> (f64, f64) {
    let lin = Linearised::new(design).unwrap();
    let flapping = lin.modal.flapping_mode().unwrap();
    let root = lin.linear.wing_root_rows[0].dot(&flapping.reduced_shape);
    let scale = 10f64.to_radians() / root.abs();
    let f = flapping.frequency_hz;
    let v = &flapping.shape * (scale * 2.0 * PI * f);
    let conservative = lin.mechanism.conservative();
    let settings = TransientSettings {
        rho_infinity,
        ..TransientSettings::new(f, steps)
    };
    let mut run = Transient::from_velocity(&conservative, settings, v).unwrap();
    let e0 = run.sample().energy;
    let mut worst: f64 = 0.0;
    let mut drift: f64 = 0.0;
    let mut largest: f64 = 0.0;
    while run.time() < 100.0 / f {
        run.step().unwrap();
        let s = run.sample();
        worst = worst.max((s.energy - e0).abs() / e0);
        drift = drift.max(s.constraint_violation);
        largest = largest.max(s.wing_root_rotation.abs());
    }
    assert!(largest > 9.5f64.to_radians(), "the wing kept swinging");
    (worst, drift)
}

/// Design 3 in the paper's model released in its flapping mode:
/// the total energy stays within 10⁻⁴ of its start over 100 periods
/// (generalised-α with the start-up transient's ρ∞ = 0.95 at 96 steps per
/// period; its numerical damping falls with the step), and the joints stay
/// closed to 10⁻⁹ m.
#[test]
fn energy_is_conserved_over_a_hundred_periods() {
    let (worst, drift) = released_flapping(
        &common::paper_preset("design3"),
        2 * TRANSIENT_STEPS_PER_PERIOD,
        0.95,
    );
    eprintln!("relative energy drift {worst:.3e}, constraint drift {drift:.3e} m");
    assert!(worst < 1e-4, "relative energy drift {worst}");
    assert!(drift < 1e-9, "constraint drift {drift} m");
}

/// The same in the attached-ring model (no joints, so no constraint
/// drift), on Designs 2 to 4 at 192 steps per period: within 10⁻⁴
/// (measured 3.3·10⁻⁵, 3.2·10⁻⁵ and 3.6·10⁻⁵). At 96 steps the energy's
/// swing within a period is 1.3 to 1.4·10⁻⁴ while it ends the 100 periods
/// within 7·10⁻⁵ of its start: the error falls as the step squared.
/// Newton must converge far below the motion for this: with increments
/// accepted at 10⁻⁷ (m, rad) the energy grew by 4.4·10⁻³ on Design 3 at
/// 192 steps, and by 4·10⁻⁴ at 10⁻⁹.
#[test]
fn the_attached_model_keeps_its_energy_over_a_hundred_periods() {
    for name in ["design2", "design3", "design4"] {
        let mut d = preset(name).unwrap();
        d.options.prb_model = PrbModel::Attached;
        let (worst, drift) = released_flapping(&d, 4 * TRANSIENT_STEPS_PER_PERIOD, 0.95);
        assert!(worst < 1e-4, "{name}: relative energy drift {worst}");
        assert!(drift < 1e-9, "{name}: constraint drift {drift} m");
    }
}

/// The start-up transient of every preset keeps the joints closed.
#[test]
fn start_up_keeps_constraints_closed() {
    for name in ["design1", "design2", "design3", "design4"] {
        let samples = start_up(&preset(name).unwrap(), 0.5, None).unwrap();
        let drift = samples
            .iter()
            .map(|s| s.constraint_violation.unwrap())
            .fold(0.0, f64::max);
        assert!(drift < 1e-9, "{name}: {drift} m");
        assert!(samples.iter().all(|s| s.wing_root_rotation.is_finite()));
    }
}

/// Mass-spring-damper at resonance: X = F₀/(c ω), so the actuator's work per
/// cycle is π F₀ X = π F₀²/(c ω) and equals the dissipation.
#[test]
fn single_degree_of_freedom_cycle_work_matches_closed_form() {
    let (m, k, c, f0) = (2e-3, 800.0, 0.4, 0.1);
    let mech = common::mass_spring_damper(m, k, c, f0);
    let w = (k / m).sqrt();
    let f = w / (2.0 * PI);
    let steps = 200;
    let settings = TransientSettings {
        drive_hz: f,
        time_step: 1.0 / (f * f64::from(steps)),
        rho_infinity: 1.0,
        mirror_symmetry: true,
    };
    let mut run = Transient::from_rest(&mech, settings).unwrap();
    // τ = 2m/c = 0.01 s; 40 periods at 100 Hz is 40 τ.
    for _ in 0..(40 * steps) {
        run.step().unwrap();
    }
    let (w0, d0) = (run.actuator_work(), run.dissipated_energy());
    for _ in 0..steps {
        run.step().unwrap();
    }
    let work = run.actuator_work() - w0;
    let dissipated = run.dissipated_energy() - d0;
    let expected = PI * f0 * f0 / (c * w);
    assert!(
        (work - expected).abs() < 1e-3 * expected,
        "{work} vs {expected}"
    );
    assert!(
        (dissipated - expected).abs() < 1e-3 * expected,
        "{dissipated} vs {expected}"
    );
}

/// Designs 2, 3 and 4 driven at their flapping frequency: over a steady
/// cycle of the nonlinear transient the actuator's work equals the
/// aerodynamic dissipation within 1 %.
#[test]
fn steady_cycle_energy_balance_of_the_presets() {
    for name in ["design2", "design3", "design4"] {
        let e = energy_balance(&preset(name).unwrap()).unwrap();
        assert!(e.relative_imbalance < 0.01, "{name}: {e:?}");
        assert!(e.actuator_work > 0.0 && e.dissipated > 0.0);
        // The linear model's cycle balances too (exactly, in theory).
        let lin = (e.linear_actuator_work - e.linear_dissipated).abs() / e.linear_dissipated;
        assert!(lin < 1e-6, "{name}: linear {lin}");
    }
}

/// Designs 2, 3 and 4 driven at their flapping frequency, run for as many
/// periods as `energy_balance` needed to settle: over the next cycle the
/// actuator's work, integrated step by step from force and velocity, equals
/// π F₀ X sin φ, with the stroke's fundamental amplitude X and its lag φ
/// behind the force taken from the same cycle's stroke by Fourier
/// projection (1 %). Only the fundamental of the stroke does work against
/// a sinusoidal force, so the harmonics of the nonlinear response drop out.
#[test]
fn steady_cycle_work_is_pi_f0_x_sin_phi() {
    let steps = 200;
    for name in ["design2", "design3", "design4"] {
        let design = preset(name).unwrap();
        let periods = energy_balance(&design).unwrap().periods;
        let lin = Linearised::new(&design).unwrap();
        let drive = lin.drive_hz().unwrap();
        let f0 = lin.force_amplitude();
        let mut run =
            Transient::from_rest(&lin.mechanism, TransientSettings::new(drive, steps)).unwrap();
        for _ in 0..periods * steps as usize {
            run.step().unwrap();
        }
        let w0 = run.actuator_work();
        let omega = 2.0 * PI * drive;
        // Trapezoidal Fourier projection over one period, s = a sin ωt + b cos ωt + ….
        let (mut a, mut b) = (0.0, 0.0);
        let first = run.sample();
        let mut previous = (first.time, first.stroke);
        for _ in 0..steps {
            run.step().unwrap();
            let s = run.sample();
            let expected_force = f0 * (omega * s.time).sin();
            assert!(
                (s.force - expected_force).abs() < 1e-9 * f0,
                "{name}: F₀ sin ωt"
            );
            let dt = s.time - previous.0;
            let (sin0, cos0) = (omega * previous.0).sin_cos();
            let (sin1, cos1) = (omega * s.time).sin_cos();
            a += 0.5 * dt * (previous.1 * sin0 + s.stroke * sin1);
            b += 0.5 * dt * (previous.1 * cos0 + s.stroke * cos1);
            previous = (s.time, s.stroke);
        }
        let (a, b) = (a * 2.0 * drive, b * 2.0 * drive);
        let x = a.hypot(b);
        let sin_phi = -b / x;
        let expected = PI * f0 * x * sin_phi;
        let work = run.actuator_work() - w0;
        assert!(
            (work - expected).abs() < 1e-2 * expected,
            "{name}: work {work} J vs π F₀ X sin φ = {expected} J (X = {x} m, sin φ = {sin_phi})"
        );
    }
}
