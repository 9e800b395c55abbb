//! The wings' quasi-steady aerodynamics in the steady cycle: lift against
//! the vehicle's weight, aerodynamic power against the actuator's, and the
//! equivalent linear damping (`crate::aero`, docs/model.md §13); and the
//! equivalent linearisation by which the linear analyses see a quadratic
//! drag.

use serde::Serialize;

use super::{Linearised, SteadyCycle, response_at, steady_cycle};
use crate::aero::{STANDARD_GRAVITY, equivalent_viscous, linearise};
use crate::design::{Design, DragModel};
use crate::error::Result;
use crate::prb::{modal_harmonic_solution, row_dot};

/// Replaces a quadratic drag's zero linear damping in `lin` by the viscous
/// damping that takes the same energy per cycle in the steady cycle at the
/// drive frequency (equivalent linearisation: cᵢ = c_vᵢ + (8/(3π)) κᵢ Vᵢ,
/// with Vᵢ the velocity amplitude of damper i's point in the response to
/// that damping), by [`linearise`]'s fixed point. Returns the coefficients (N s/m, one per damper),
/// or `None` where no damper is quadratic.
pub(crate) fn linearise_drag(lin: &mut Linearised) -> Result<Option<Vec<f64>>> {
    let system = &lin.linear.system;
    let quadratic = system.damper_quadratic_coefficients();
    if quadratic.iter().all(|k| *k == 0.0) {
        return Ok(None);
    }
    let viscous = system.damper_coefficients();
    let drive = lin.drive_hz()?;
    let omega = 2.0 * std::f64::consts::PI * drive;
    let force = lin.force_amplitude();
    if force == 0.0 {
        lin.linear.set_damper_coefficients(&viscous)?;
        return Ok(Some(viscous));
    }
    // A start: each point moving at the ring's radius times ω.
    let start = omega * lin.linear.length_scale;
    let start = viscous
        .iter()
        .zip(&quadratic)
        .map(|(v, k)| v + equivalent_viscous(*k, start))
        .collect();
    let c = linearise(start, |c| {
        lin.linear.set_damper_coefficients(c)?;
        let x = modal_harmonic_solution(&lin.linear, &lin.modal, force, drive)?;
        let dot = |r: &nalgebra::DVector<f64>| row_dot(r, &x).norm();
        Ok::<_, crate::Error>(
            lin.linear
                .damper_rows
                .iter()
                .zip(viscous.iter().zip(&quadratic))
                .map(|([rx, ry], (v, k))| {
                    v + equivalent_viscous(*k, omega * dot(rx).hypot(dot(ry)))
                })
                .collect(),
        )
    })?;
    lin.linear.set_damper_coefficients(&c)?;
    Ok(Some(c))
}

/// One wing's quasi-steady aerodynamics in the steady cycle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WingAerodynamics {
    /// Stroke amplitude Φ₀ (the root rotation's), rad.
    pub amplitude: f64,
    /// Cycle-averaged lift ¼ ρ C_L I₂ Φ₀² ω², N.
    pub mean_lift: f64,
    /// Cycle-averaged aerodynamic power (4/(3π)) k Φ₀³ ω³, W.
    pub mean_power: f64,
    /// The linear rotational damping that dissipates as much per cycle at
    /// this amplitude, (8/(3π)) k ω Φ₀, N m s.
    pub equivalent_damping: f64,
}

/// The wings' quasi-steady lift and power in the linear model's steady
/// cycle at the drive frequency, whichever drag the design's model applies.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LiftAndPower {
    /// Drive frequency, Hz.
    pub drive_hz: f64,
    /// Which drag the motion was computed with.
    pub drag_model: DragModel,
    /// Angle of attack, rad.
    pub angle_of_attack: f64,
    /// Lift coefficient C_L there.
    pub lift_coefficient: f64,
    /// Drag coefficient C_D there.
    pub drag_coefficient: f64,
    /// Per wing.
    pub wings: Vec<WingAerodynamics>,
    /// All wings' cycle-averaged lift, N.
    pub lift: f64,
    /// The vehicle's weight (all its masses times g), N.
    pub weight: f64,
    /// All wings' cycle-averaged aerodynamic power, W.
    pub aerodynamic_power: f64,
    /// The actuator's mean power in the steady cycle, ½ ω F₀ |S| sin(−ψ_s), W.
    pub actuator_power: f64,
}

impl LiftAndPower {
    /// Lift over weight.
    pub fn lift_to_weight(&self) -> f64 {
        self.lift / self.weight
    }
}

/// The quasi-steady lift and power of `design`'s wings in the steady cycle
/// of `lin` (its linear model, at the drive frequency); `None` at an
/// undamped resonance, which has no steady cycle.
pub fn lift_and_power(design: &Design, lin: &Linearised) -> Result<Option<LiftAndPower>> {
    match steady_cycle(lin, lin.drive_hz()?)? {
        Some(cycle) => lift_and_power_in(design, lin, &cycle).map(Some),
        None => Ok(None),
    }
}

/// [`lift_and_power`] in `cycle`, `lin`'s steady cycle at its drive
/// frequency.
pub fn lift_and_power_in(
    design: &Design,
    lin: &Linearised,
    cycle: &SteadyCycle,
) -> Result<LiftAndPower> {
    let drive = lin.drive_hz()?;
    let omega = 2.0 * std::f64::consts::PI * drive;
    let wing = design.quasi_steady_wing();
    let wings: Vec<WingAerodynamics> = cycle
        .wing_rotation
        .iter()
        .map(|&amplitude| WingAerodynamics {
            amplitude,
            mean_lift: wing.mean_lift(amplitude, omega),
            mean_power: wing.mean_power(amplitude, omega),
            equivalent_damping: wing.equivalent_damping(amplitude, omega),
        })
        .collect();
    let force = lin.force_amplitude();
    let response = response_at(&lin.linear, force, drive)?;
    let actuator_power =
        0.5 * omega * force * response.stroke_amplitude * (-response.stroke_phase).sin();
    Ok(LiftAndPower {
        drive_hz: drive,
        drag_model: design.aerodynamics.model,
        angle_of_attack: design.aerodynamics.angle_of_attack,
        lift_coefficient: wing.lift_coefficient,
        drag_coefficient: wing.drag_coefficient,
        lift: wings.iter().map(|w| w.mean_lift).sum(),
        aerodynamic_power: wings.iter().map(|w| w.mean_power).sum(),
        weight: lin.mechanism.total_mass() * STANDARD_GRAVITY,
        wings,
        actuator_power,
    })
}
