//! Quasi-steady aerodynamics of a flapping wing: the translational lift and
//! drag coefficients of Sane & Dickinson (J. Exp. Biol. 204, 2001) and the
//! blade-element sums of a rigid wing turning about its root (Sane &
//! Dickinson 2002; Whitney & Wood, JFM 660, 2010), for a sinusoidal stroke
//! Φ(t) = Φ₀ sin ωt (docs/model.md §13). The mechanism applies the drag as
//! a quadratic damper at each wing's centre of pressure; the analyses turn
//! a steady amplitude into lift, power and an equivalent viscous damping.

/// Air density at sea level and 15 °C, kg/m³ (ISA).
pub const SEA_LEVEL_AIR_DENSITY: f64 = 1.225;

/// Standard gravity, m/s² (for a vehicle's weight).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// Translational lift coefficient at angle of attack `alpha` (rad):
/// C_L = 0.225 + 1.58 sin(2.13 α − 7.20°), α in degrees (Sane & Dickinson
/// 2001, their fit to the robotic fly).
pub fn lift_coefficient(alpha: f64) -> f64 {
    let degrees = alpha.to_degrees();
    0.225 + 1.58 * (2.13 * degrees - 7.20).to_radians().sin()
}

/// Translational drag coefficient at angle of attack `alpha` (rad):
/// C_D = 1.92 − 1.55 cos(2.04 α − 9.82°), α in degrees (Sane & Dickinson
/// 2001).
pub fn drag_coefficient(alpha: f64) -> f64 {
    let degrees = alpha.to_degrees();
    1.92 - 1.55 * (2.04 * degrees - 9.82).to_radians().cos()
}

/// The blade-element moments I_k = ∫ c(r) rᵏ dr of a rectangular wing of
/// `span` × `chord` (m) from its root (the stroke axis): I₂ = c R³/3, m⁴,
/// and I₃ = c R⁴/4, m⁵.
pub fn rectangular_moments(span: f64, chord: f64) -> [f64; 2] {
    [chord * span.powi(3) / 3.0, chord * span.powi(4) / 4.0]
}

/// A wing's quasi-steady aerodynamics: density, coefficients and its
/// planform's blade-element moments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiSteadyWing {
    /// Air density ρ, kg/m³.
    pub air_density: f64,
    /// Lift coefficient C_L at the wing's angle of attack.
    pub lift_coefficient: f64,
    /// Drag coefficient C_D at the wing's angle of attack.
    pub drag_coefficient: f64,
    /// I₂ = ∫ c r² dr, m⁴.
    pub second_moment: f64,
    /// I₃ = ∫ c r³ dr, m⁵.
    pub third_moment: f64,
}

impl QuasiSteadyWing {
    /// A rectangular wing of `span` × `chord` (m) at angle of attack
    /// `alpha` (rad) in air of `air_density` (kg/m³).
    pub fn rectangular(span: f64, chord: f64, alpha: f64, air_density: f64) -> Self {
        let [second_moment, third_moment] = rectangular_moments(span, chord);
        QuasiSteadyWing {
            air_density,
            lift_coefficient: lift_coefficient(alpha),
            drag_coefficient: drag_coefficient(alpha),
            second_moment,
            third_moment,
        }
    }

    /// The drag torque coefficient k = ½ ρ C_D I₃, N m s² (torque about the
    /// stroke axis τ = −k Φ̇ |Φ̇|).
    pub fn drag_torque_coefficient(&self) -> f64 {
        0.5 * self.air_density * self.drag_coefficient * self.third_moment
    }

    /// The coefficient κ = k / r³ of a quadratic damper F = −κ |v| v at
    /// distance `r` (m) from the stroke axis that gives the same torque on
    /// a rigid wing turning about its root, N s²/m².
    pub fn point_drag_coefficient(&self, r: f64) -> f64 {
        self.drag_torque_coefficient() / r.powi(3)
    }

    /// The lift at stroke rate `rate` (rad/s): L = ½ ρ C_L Φ̇² I₂, N.
    pub fn lift(&self, rate: f64) -> f64 {
        0.5 * self.air_density * self.lift_coefficient * rate * rate * self.second_moment
    }

    /// The drag torque about the stroke axis at stroke rate `rate` (rad/s):
    /// τ = −k Φ̇ |Φ̇|, N m.
    pub fn drag_torque(&self, rate: f64) -> f64 {
        -self.drag_torque_coefficient() * rate * rate.abs()
    }

    /// The cycle-averaged lift of a stroke of amplitude `amplitude` (rad) at
    /// `omega` (rad/s): ¼ ρ C_L I₂ Φ₀² ω², N.
    pub fn mean_lift(&self, amplitude: f64, omega: f64) -> f64 {
        0.25 * self.air_density
            * self.lift_coefficient
            * self.second_moment
            * (amplitude * omega).powi(2)
    }

    /// The energy the drag takes per cycle: (8/3) k Φ₀³ ω², J.
    pub fn energy_per_cycle(&self, amplitude: f64, omega: f64) -> f64 {
        8.0 / 3.0 * self.drag_torque_coefficient() * amplitude.powi(3) * omega * omega
    }

    /// The cycle-averaged aerodynamic power: (4/(3π)) k Φ₀³ ω³, W.
    pub fn mean_power(&self, amplitude: f64, omega: f64) -> f64 {
        self.energy_per_cycle(amplitude, omega) * omega / (2.0 * std::f64::consts::PI)
    }

    /// The linear rotational damping that takes the same energy per cycle
    /// at this amplitude: c_eq = (8/(3π)) k ω Φ₀, N m s (a viscous damper
    /// c_v at r_cp maps as c_v r_cp² = c_eq).
    pub fn equivalent_damping(&self, amplitude: f64, omega: f64) -> f64 {
        equivalent_viscous(self.drag_torque_coefficient(), omega * amplitude)
    }
}

/// The viscous coefficient that takes the same energy per cycle as a
/// quadratic damper of coefficient `quadratic` (F = −κ |v| v) moving
/// sinusoidally at velocity amplitude `velocity_amplitude`: (8/(3π)) κ V
/// (N s/m from N s²/m² and m/s; N m s from N m s² and rad/s).
pub fn equivalent_viscous(quadratic: f64, velocity_amplitude: f64) -> f64 {
    8.0 / (3.0 * std::f64::consts::PI) * quadratic * velocity_amplitude
}

/// Steps the equivalent linearisation's fixed point ([`linearise`]) takes
/// at most.
pub const MAX_LINEARISATION_STEPS: usize = 200;

/// [`linearise`] stops when no coefficient moves by more than this share of
/// the largest.
pub const LINEARISATION_TOLERANCE: f64 = 1e-10;

/// The equivalent linearisation's fixed point c = c′(c) from `start`,
/// where `equivalent(c)` gives the viscous coefficients that the steady
/// response to the damping c asks for (each (8/(3π)) κ V at its point's
/// velocity amplitude V, plus any viscous part). Stepped as
/// c ← √(c c′(c)): at resonance, where V ∝ 1/c, it lands in one step, and
/// elsewhere each step halves the error's logarithm.
pub fn linearise<E>(
    start: Vec<f64>,
    mut equivalent: impl FnMut(&[f64]) -> Result<Vec<f64>, E>,
) -> Result<Vec<f64>, E> {
    let mut c = start;
    for _ in 0..MAX_LINEARISATION_STEPS {
        let next: Vec<f64> = equivalent(&c)?
            .iter()
            .zip(&c)
            .map(|(target, c)| (target * c).sqrt())
            .collect();
        let largest = next.iter().fold(0.0_f64, |a, b| a.max(*b));
        let moved = next
            .iter()
            .zip(&c)
            .fold(0.0_f64, |a, (n, o)| a.max((n - o).abs()));
        c = next;
        if moved <= LINEARISATION_TOLERANCE * largest {
            break;
        }
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs()
    }

    /// The coefficients at 0°, 45° and 90° as physics.md tabulates them
    /// (C_D(0°) = 0.3927 is the fit's value, not π/8).
    #[test]
    #[allow(clippy::approx_constant)]
    fn sane_dickinson_coefficients() {
        for (deg, cl, cd) in [
            (0.0, 0.0270, 0.3927),
            (45.0, 1.8046, 1.7037),
            (90.0, 0.1010, 3.4609),
        ] {
            let a = f64::to_radians(deg);
            assert!((lift_coefficient(a) - cl).abs() < 1e-4, "C_L({deg})");
            assert!((drag_coefficient(a) - cd).abs() < 1e-4, "C_D({deg})");
        }
    }

    /// A wing held at 45° and turned at a constant 10 rad/s, by hand:
    /// L = ½ · 1.225 · 1.80456 · 10² · 6.075·10⁻⁷ = 6.7147·10⁻⁵ N and
    /// τ = ½ · 1.225 · 1.70375 · 2.0503·10⁻⁸ · 10² = 2.1396·10⁻⁶ N m, the
    /// same torque as the point damper at 30 mm.
    #[test]
    fn constant_angle_and_rate_by_hand() {
        let wing = QuasiSteadyWing::rectangular(0.045, 0.020, 45f64.to_radians(), 1.225);
        assert!(close(wing.lift(10.0), 6.7147e-5, 1e-4));
        assert!(close(wing.lift(-10.0), 6.7147e-5, 1e-4));
        assert!(close(wing.drag_torque(10.0), -2.1396e-6, 1e-4));
        assert!(close(wing.drag_torque(-10.0), 2.1396e-6, 1e-4));
        let r = 0.03;
        let v = r * 10.0;
        let torque = wing.point_drag_coefficient(r) * v * v * r;
        assert!(close(torque, 2.1396e-6, 1e-4));
    }

    /// physics.md §7's worked wing: 45 mm × 20 mm, 25 Hz, Φ₀ = 40°, α = 45°.
    #[test]
    fn worked_example_of_physics_md() {
        let wing = QuasiSteadyWing::rectangular(0.045, 0.020, 45f64.to_radians(), 1.225);
        let omega = 2.0 * std::f64::consts::PI * 25.0;
        let amplitude = 40f64.to_radians();
        assert!(close(wing.second_moment, 6.075e-7, 1e-6));
        assert!(close(wing.third_moment, 2.0503e-8, 1e-4));
        assert!(close(wing.mean_lift(amplitude, omega), 4.037e-3, 1e-3));
        assert!(close(wing.drag_torque_coefficient(), 2.1396e-8, 1e-3));
        assert!(close(wing.mean_power(amplitude, omega), 11.98e-3, 1e-3));
        assert!(close(
            wing.equivalent_damping(amplitude, omega),
            1.9916e-6,
            1e-3
        ));
    }
}
