//! The finite-element check of a design (the paper, §4.5): the beam model's
//! modes, classified as the pseudo-rigid-body model's are.

use nalgebra::DVector;

use crate::design::Design;
use crate::error::Result;
use crate::fe::{FeModel, MeshDensity, mesh};
use crate::prb::ModeKind;

/// One mode of the beam model.
#[derive(Debug, Clone, PartialEq)]
pub struct FeMode {
    /// Eigenfrequency, Hz (0 for the rigid modes, whose computed values are
    /// round-off).
    pub frequency_hz: f64,
    /// Rigid, flapping or other.
    pub kind: ModeKind,
    /// Share of the actuator's participation (φᵀ f_act)² among the elastic
    /// modes (0 to 1), φ at unit modal mass and f_act the unit force pair.
    pub actuator_participation: f64,
    /// Nodal displacements (u, v, θ per node; m, m, rad), unit modal mass.
    pub shape: DVector<f64>,
}

/// The modes of a design's beam model, ascending in frequency.
#[derive(Debug, Clone)]
pub struct FeModalAnalysis {
    /// The beam model.
    pub model: FeModel,
    /// The modes.
    pub modes: Vec<FeMode>,
    /// Index of the flapping mode in `modes`.
    pub flapping: Option<usize>,
}

impl FeModalAnalysis {
    /// The flapping eigenfrequency, Hz.
    pub fn flapping_frequency_hz(&self) -> Option<f64> {
        self.flapping
            .and_then(|i| self.modes.get(i))
            .map(|m| m.frequency_hz)
    }
}

/// Rigid-body modes of a free planar frame: two translations and a rotation.
const RIGID_MODES: usize = 3;

/// Meshes `design` at `density` and finds its modes. A free planar frame
/// has exactly three rigid-body modes, its three lowest; the flapping mode is
/// the elastic mode with the largest actuator participation, as in the PRB
/// model.
pub fn fe_modal_analysis(design: &Design, density: MeshDensity) -> Result<FeModalAnalysis> {
    let model = mesh(design, density)?;
    let (frequencies, shapes) = model.frame.modes(&model.point_masses)?;
    let mut actuator = DVector::zeros(model.frame.dof());
    let [top, bottom] = model.actuator;
    actuator[3 * top + 1] += 1.0;
    actuator[3 * bottom + 1] -= 1.0;
    let mut modes: Vec<FeMode> = frequencies
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            let shape = shapes.column(i).into_owned();
            let rigid = i < RIGID_MODES;
            FeMode {
                frequency_hz: if rigid { 0.0 } else { f },
                kind: if rigid {
                    ModeKind::Rigid
                } else {
                    ModeKind::Other
                },
                actuator_participation: if rigid {
                    0.0
                } else {
                    shape.dot(&actuator).powi(2)
                },
                shape,
            }
        })
        .collect();
    let total: f64 = modes.iter().map(|m| m.actuator_participation).sum();
    let mut flapping = None;
    let mut best = 0.0;
    for (i, m) in modes.iter_mut().enumerate() {
        if total > 0.0 {
            m.actuator_participation /= total;
        }
        if m.actuator_participation > best {
            best = m.actuator_participation;
            flapping = Some(i);
        }
    }
    if let Some(i) = flapping {
        modes[i].kind = ModeKind::Flapping;
    }
    Ok(FeModalAnalysis {
        model,
        modes,
        flapping,
    })
}
