//! Refusals as a designer reads them: one line, the value in the unit the
//! panels and handles show (degrees, millimetres, the parameter table's
//! units) rather than the SI value the library checked.

use super::parameters::significant_decimals;
use crate::design::parameter;
use crate::error::Error;

/// `error` as one line in display units.
pub fn refusal_text(error: &Error) -> String {
    let text = match error {
        Error::InvalidParameter { key, value, rule } => match value.parse::<f64>() {
            Ok(v) if v.is_finite() => format!("{key} = {}: {rule}", shown_value(key, v)),
            _ => error.to_string(),
        },
        other => other.to_string(),
    };
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The value `v` (SI) of parameter `key` in its display unit: a ring
/// angle in degrees, a position or offset along a wing in millimetres, a
/// key of the parameter table in its unit.
fn shown_value(key: &str, v: f64) -> String {
    if key.ends_with("angle") {
        format!("{:.2}°", v.to_degrees())
    } else if key.ends_with("position") || key.ends_with("offset") {
        format!("{:.3} mm", v * 1e3)
    } else if let Some(p) = parameter(key) {
        format!("{} {}", significant(v * p.scale), p.unit)
    } else {
        v.to_string()
    }
}

/// `x` to five significant digits, without trailing zeros.
fn significant(x: f64) -> String {
    let text = format!("{x:.*}", significant_decimals(x));
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_read_in_degrees_and_lengths_in_their_units() {
        let e = Error::invalid("wings.0.ring_angle", 0.01, "must lie on a ring half");
        assert_eq!(
            refusal_text(&e),
            "wings.0.ring_angle = 0.57°: must lie on a ring half"
        );
        let e = Error::invalid(
            "struts.1.to.position",
            0.0005,
            "must lie on\n   the rigid wing",
        );
        assert_eq!(
            refusal_text(&e),
            "struts.1.to.position = 0.500 mm: must lie on the rigid wing"
        );
        let e = Error::invalid("ring.thickness", 0.00015, "must be positive");
        assert_eq!(
            refusal_text(&e),
            "ring.thickness = 150 µm: must be positive"
        );
        let e = Error::invalid("struts.0", "ring to ring", "a strut must end on a wing");
        assert_eq!(
            refusal_text(&e),
            "struts.0 = ring to ring: a strut must end on a wing"
        );
    }
}
