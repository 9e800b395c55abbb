//! The finite-element check of a design (the paper, §4.5): the beam model's
//! modes, classified as the pseudo-rigid-body model's are.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::design::Design;
use crate::error::{Error, Result};
use crate::fe::{BeamRole, FeModel, MeshDensity, mesh};
use crate::prb::{
    FrequencyResponse, ModeKind, ResponsePoint, ellipse_semi_major_axis, response_point, sweep,
};

/// One mode of the beam model.
#[derive(Debug, Clone, PartialEq)]
pub struct FeMode {
    /// Eigenfrequency, Hz (0 for the rigid modes, whose computed values are
    /// round-off).
    pub frequency_hz: f64,
    /// Rigid, flapping or other.
    pub kind: ModeKind,
    /// Share of the actuator's participation (φᵀ f_act)²/ω² among the
    /// elastic modes (0 to 1): the mode's share of the static stroke under
    /// the actuator, φ at unit modal mass and f_act the unit force pair.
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
/// the elastic mode the actuator drives hardest. As in the PRB model that is
/// the largest actuator participation (φᵀf)², here weighted by 1/ω² (the
/// mode's share of the static stroke): on a fine mesh the actuator's point
/// loads excite every local mode of the ring, whose (φᵀf)² at unit modal
/// mass grows with the mode number, and without the weight a bare ring's
/// flapping mode would be one of its highest.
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
                actuator_participation: if rigid || f <= 0.0 {
                    0.0
                } else {
                    shape.dot(&actuator).powi(2) / (2.0 * PI * f).powi(2)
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

/// Wing 0's (spar node, ring node, tip node): its root rotation is the spar
/// node's rotation relative to the ring node's. The spar node is the first
/// past the flexure, or for a clamped wing the spar's first node past the
/// ring (its slope there).
fn wing_root(model: &FeModel) -> Option<(usize, usize, usize)> {
    let w = model.wings.first()?;
    let spar = if w.spar_root == w.ring {
        model
            .frame
            .beams
            .iter()
            .zip(&model.roles)
            .find(|(b, r)| b.a == w.ring && **r == BeamRole::Spar { wing: 0 })
            .map_or(w.tip, |(b, _)| b.b)
    } else {
        w.spar_root
    };
    Some((spar, w.ring, w.tip))
}

/// Modes kept in [`fe_frequency_response`]: every mode up to ten times the
/// sweep's last frequency, at least this many.
const LEAST_RESPONSE_MODES: usize = 30;
/// At most this many.
const MOST_RESPONSE_MODES: usize = 120;

/// The beam model's steady response to the actuator's force F₀ sin ωt over
/// `points` frequencies from `from_hz` to `to_hz`, by modal superposition:
/// (Ω² − ω² + iω Φᵀ C Φ) q = Φᵀ f F₀ on the modes up to ten times `to_hz`
/// (at least 30, at most 120), with the drag dampers of [`crate::fe::mesh`] coupling them.
/// Wing 0's root rotation is its spar's first node's rotation relative to
/// its ring node (for a clamped wing: the spar's slope at its first node
/// past the ring); the stroke is the change of the actuator points'
/// distance; peak, Q and amplification as in the PRB model.
pub fn fe_frequency_response(
    fe: &FeModalAnalysis,
    from_hz: f64,
    to_hz: f64,
    points: usize,
) -> Result<FrequencyResponse> {
    let model = &fe.model;
    let keep = fe
        .modes
        .iter()
        .position(|m| m.frequency_hz > 10.0 * to_hz.abs())
        .unwrap_or(fe.modes.len())
        .clamp(LEAST_RESPONSE_MODES, MOST_RESPONSE_MODES)
        .min(fe.modes.len());
    let modes = &fe.modes[..keep];
    let omega2: Vec<f64> = modes
        .iter()
        .map(|m| (2.0 * PI * m.frequency_hz).powi(2))
        .collect();
    let row = |dof: usize| DVector::from_fn(keep, |i, _| modes[i].shape[dof]);
    let [top, bottom] = model.actuator;
    let force_row = &row(3 * top + 1) - &row(3 * bottom + 1);
    let damping = DMatrix::from_fn(keep, keep, |i, j| {
        model
            .dampers
            .iter()
            .map(|&(dof, c)| c * modes[i].shape[dof] * modes[j].shape[dof])
            .sum::<f64>()
    });
    // Wing 0's root rotation and its tip's x and y.
    let wing = wing_root(model).map(|(spar, ring, tip)| {
        (
            &row(3 * spar + 2) - &row(3 * ring + 2),
            row(3 * tip),
            row(3 * tip + 1),
        )
    });
    let force = model.force_amplitude;
    let eval = |frequency_hz: f64| -> Result<ResponsePoint> {
        let w = 2.0 * PI * frequency_hz;
        let a = DMatrix::from_fn(keep, keep, |i, j| {
            let diagonal = if i == j { omega2[i] - w * w } else { 0.0 };
            Complex64::new(diagonal, w * damping[(i, j)])
        });
        let rhs = DVector::from_fn(keep, |i, _| Complex64::new(force * force_row[i], 0.0));
        let q = a.lu().solve(&rhs).ok_or_else(|| {
            Error::Solver(format!(
                "undamped FE resonance at {frequency_hz} Hz: the response is unbounded"
            ))
        })?;
        let dot =
            |r: &DVector<f64>| -> Complex64 { r.iter().zip(q.iter()).map(|(a, b)| b * *a).sum() };
        let (rotation, tip) = match &wing {
            Some((r, x, y)) => (dot(r), ellipse_semi_major_axis(dot(x), dot(y))),
            None => (Complex64::new(0.0, 0.0), 0.0),
        };
        response_point(frequency_hz, rotation, dot(&force_row), tip)
            .ok_or_else(|| Error::Solver(format!("non-finite FE response at {frequency_hz} Hz")))
    };
    sweep(&eval, wing.is_some(), from_hz, to_hz, points)
}

/// One instant of the beam model's start-up.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FeSample {
    /// Time, s.
    pub time: f64,
    /// Wing 0's root rotation (its spar's first node relative to its ring
    /// node; for a clamped wing the spar's slope at its first node past the
    /// ring), rad; 0 without wings.
    pub wing_root_rotation: f64,
    /// Change of the distance between the actuator's points, m.
    pub stroke: f64,
    /// Actuator force, N.
    pub force: f64,
    /// Kinetic plus strain energy, J.
    pub energy: f64,
}

/// HHT's α for the start-up: a little numerical damping of the beams'
/// unresolved axial modes.
pub const FE_START_UP_ALPHA: f64 = -0.05;

/// Steps per drive period of the beam model's start-up.
pub const FE_STEPS_PER_PERIOD: u32 = 48;

/// The beam model's nonlinear start-up from rest under the actuator force
/// F₀ sin 2πft over `duration` s, at `frequency_hz` or else the design's
/// drive frequency or else the FE flapping frequency (the paper's Fig. 9 for
/// the beam model): HHT-α on the co-rotational beams, lumped mass.
pub fn fe_start_up(
    fe: &FeModalAnalysis,
    design: &Design,
    duration: f64,
    frequency_hz: Option<f64>,
) -> Result<Vec<FeSample>> {
    super::check_duration(duration)?;
    let drive =
        super::drive_frequency(frequency_hz.or(design.actuator.drive_frequency_hz), || {
            fe.flapping_frequency_hz()
                .ok_or_else(|| Error::Solver("the design has no flapping mode".to_owned()))
        })?;
    let steps = (duration * drive * f64::from(FE_STEPS_PER_PERIOD)).ceil();
    if steps > 2.0e6 {
        return Err(Error::invalid(
            "duration",
            duration,
            format!("needs {steps:.0} steps at {drive} Hz; at most 2000000"),
        ));
    }
    let model = &fe.model;
    let mut mass = model.frame.lumped_mass();
    for &(node, m) in &model.point_masses {
        mass[3 * node] += m;
        mass[3 * node + 1] += m;
    }
    let n = model.frame.dof();
    let [top, bottom] = model.actuator;
    let mut pattern = DVector::zeros(n);
    pattern[3 * top + 1] = 1.0;
    pattern[3 * bottom + 1] = -1.0;
    let dynamics = crate::fe::FeDynamics {
        frame: model.frame.clone(),
        mass,
        dampers: model.dampers.clone(),
        force_pattern: pattern,
        force_amplitude: model.force_amplitude,
        drive_hz: drive,
        fixed: Vec::new(),
    };
    let h = 1.0 / (drive * f64::from(FE_STEPS_PER_PERIOD));
    let mut run = crate::fe::FeTransient::from_rest(dynamics, FE_START_UP_ALPHA, h)?;
    let root = wing_root(model);
    let nodes = &model.frame.nodes;
    let rest = (nodes[top][1] - nodes[bottom][1]).hypot(nodes[top][0] - nodes[bottom][0]);
    let sample = |run: &crate::fe::FeTransient| {
        let u = run.displacements();
        let rotation = root.map_or(0.0, |(spar, ring, _)| u[3 * spar + 2] - u[3 * ring + 2]);
        let dx = nodes[top][0] + u[3 * top] - nodes[bottom][0] - u[3 * bottom];
        let dy = nodes[top][1] + u[3 * top + 1] - nodes[bottom][1] - u[3 * bottom + 1];
        let t = run.time();
        FeSample {
            time: t,
            wing_root_rotation: rotation,
            stroke: dx.hypot(dy) - rest,
            force: model.force_amplitude * (2.0 * PI * drive * t).sin(),
            energy: run.energy(),
        }
    };
    let mut samples = vec![sample(&run)];
    while run.time() < duration - 0.5 * h {
        run.step()?;
        samples.push(sample(&run));
    }
    Ok(samples)
}
