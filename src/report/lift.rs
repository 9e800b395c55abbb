//! `lift`: the wings' quasi-steady lift and power in the steady cycle,
//! against the vehicle's weight and the actuator's power.

use crate::analysis::{LiftAndPower, Linearised, lift_and_power};
use crate::design::{Design, DragModel};
use crate::error::{Error, Result};

use super::{Report, json_text};

/// The wings' lift and power in the steady cycle at the drive frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct LiftReport {
    /// The results, SI.
    pub lift: LiftAndPower,
}

/// The quasi-steady lift and power of `design`'s steady cycle (its PRB
/// model); refused at an undamped resonance, which has no steady cycle.
pub fn lift(design: &Design) -> Result<LiftReport> {
    let lin = Linearised::new(design)?;
    lift_and_power(design, &lin)?
        .map(|lift| LiftReport { lift })
        .ok_or_else(|| {
            Error::invalid(
                "aerodynamics.damping_coefficient",
                design.aerodynamics.damping_coefficient,
                "must be positive for a steady cycle at resonance (or choose the quasi-steady drag)",
            )
        })
}

impl Report for LiftReport {
    /// Angles in degrees, lift and weight in mN, power in mW.
    fn to_text(&self) -> String {
        let l = &self.lift;
        let model = match l.drag_model {
            DragModel::Viscous => "viscous (the paper's damper; the lift is quasi-steady)",
            DragModel::QuasiSteady => {
                "quasi-steady (equivalent linear damping in the steady cycle)"
            }
        };
        let mut out = format!(
            "drive frequency: {:.3} Hz\ndrag: {model}\nangle of attack: {:.1} deg (C_L {:.4}, C_D {:.4})\n\n",
            l.drive_hz,
            l.angle_of_attack.to_degrees(),
            l.lift_coefficient,
            l.drag_coefficient
        );
        out.push_str("wing  amplitude (deg)  mean lift (mN)  aero power (mW)  c_eq (N m s)\n");
        for (i, w) in l.wings.iter().enumerate() {
            out.push_str(&format!(
                "{i:>4}  {:>15.2}  {:>14.4}  {:>15.4}  {:>12.4e}\n",
                w.amplitude.to_degrees(),
                1e3 * w.mean_lift,
                1e3 * w.mean_power,
                w.equivalent_damping
            ));
        }
        out.push_str(&format!(
            "\nlift: {:.4} mN against a weight of {:.4} mN (lift/weight {:.3})\naerodynamic power: {:.4} mW; actuator power: {:.4} mW\n",
            1e3 * l.lift,
            1e3 * l.weight,
            l.lift_to_weight(),
            1e3 * l.aerodynamic_power,
            1e3 * l.actuator_power
        ));
        out
    }

    /// The results as serde writes them, in their fields' order.
    fn to_json(&self) -> Result<String> {
        json_text(&self.lift)
    }
}
