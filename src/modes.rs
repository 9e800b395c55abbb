//! What kind a mode of a free-flying design is, in either model: one of
//! the three rigid-body modes of free flight, the flapping mode, or another
//! elastic mode. The PRB model (`prb::modal_analysis`) and the beam model
//! (`analysis::fe_modal_analysis`) each classify their modes so.

use serde::Serialize;

/// What a mode is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// A rigid-body mode of free flight (zero frequency).
    Rigid,
    /// The flapping mode: in either model the elastic mode that carries the
    /// largest share of the wing's static root rotation under the actuator,
    /// or of the static stroke where the actuator does not turn the wing
    /// ([`flapping_mode`]).
    Flapping,
    /// Any other elastic mode.
    Other,
}

impl ModeKind {
    /// `rigid`, `flapping` or `other`, as the JSON has it.
    pub fn name(self) -> &'static str {
        match self {
            ModeKind::Rigid => "rigid",
            ModeKind::Flapping => "flapping",
            ModeKind::Other => "other",
        }
    }
}

/// `part` as a share of `whole`, 0 where `whole` is 0.
pub fn share(whole: f64, part: f64) -> f64 {
    if whole != 0.0 { part / whole } else { 0.0 }
}

/// The index of the flapping mode among `modes`, each given as its kind,
/// its share of the wing's static root rotation and its share of the
/// static stroke under the actuator. The wing's rotation tells the
/// flapping mode where the actuator turns it, |θ| `length` above 10⁻³ of
/// the stroke (`static_rotation` rad, `static_stroke` and `length` m); a
/// clamped wing at the ring's equator, whose root slope the symmetric
/// ovalisation leaves at zero, is told by the stroke. Rigid modes and
/// modes with no positive share are never the flapping mode.
pub fn flapping_mode(
    modes: impl IntoIterator<Item = (ModeKind, f64, f64)>,
    static_rotation: f64,
    static_stroke: f64,
    length: f64,
) -> Option<usize> {
    let turns = static_rotation.abs() * length > 1e-3 * static_stroke.abs();
    modes
        .into_iter()
        .enumerate()
        .filter(|&(_, (kind, _, _))| kind != ModeKind::Rigid)
        .map(|(i, (_, rotation, stroke))| (i, if turns { rotation } else { stroke }))
        .filter(|&(_, score)| score > 0.0)
        .max_by(|(_, a), (_, b)| a.total_cmp(b))
        .map(|(i, _)| i)
}
