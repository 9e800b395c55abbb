//! The finite-element check of a design (the paper, §4.5): the beam model's
//! modes, classified as the pseudo-rigid-body model's are.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::design::Design;
use crate::error::{Error, Result};
use crate::fe::{BeamRole, FeModel, MeshDensity, mesh};
use crate::modes::{ModeKind, flapping_mode, share};
use crate::prb::row_dot;

use super::response::{
    FrequencyResponse, ResponsePoint, ellipse_semi_major_axis, response_point, sweep,
};
use super::start_up::{Progress, StartUp, StartUpSample};

/// One mode of the beam model.
#[derive(Debug, Clone, PartialEq)]
pub struct FeMode {
    /// Eigenfrequency, Hz (0 for the rigid modes, whose computed values are
    /// round-off).
    pub frequency_hz: f64,
    /// Rigid, flapping or other.
    pub kind: ModeKind,
    /// The mode's share (φᵀ f_act)²/ω² of the static stroke f_actᵀ K⁺ f_act
    /// under the actuator (0 to 1; the shares of every elastic mode add up
    /// to 1), φ at unit modal mass and f_act the unit force pair.
    pub actuator_participation: f64,
    /// The mode's share (φᵀ f_act)(φ_θ)/ω² of wing 0's static root rotation
    /// θ = (K⁺ f_act)_θ under the actuator (the shares of every elastic
    /// mode add up to 1; a mode that turns the wing against the static
    /// rotation has a negative share), φ_θ the mode's wing-root rotation; 0
    /// without wings.
    pub wing_rotation_share: f64,
    /// Nodal displacements (u, v, θ per node; m, m, rad), unit modal mass.
    pub shape: DVector<f64>,
}

/// The modes of a design's beam model, ascending in frequency: the
/// [`FE_MODES`] lowest.
#[derive(Debug, Clone)]
pub struct FeModalAnalysis {
    /// The beam model.
    pub model: FeModel,
    /// The modes.
    pub modes: Vec<FeMode>,
    /// Index of the flapping mode in `modes`.
    pub flapping: Option<usize>,
    /// Where the model's drag is quadratic (`model.drag`), the viscous
    /// dampers of its equivalent linearisation at the drive frequency that
    /// the frequency response adds to `model.dampers`: (degree of freedom,
    /// N s/m).
    pub equivalent_dampers: Vec<(usize, f64)>,
}

impl FeModalAnalysis {
    /// The flapping eigenfrequency, Hz.
    pub fn flapping_frequency_hz(&self) -> Option<f64> {
        self.flapping
            .and_then(|i| self.modes.get(i))
            .map(|m| m.frequency_hz)
    }
}

/// The rigid-body modes a planar frame keeps on `model`'s springs to the
/// ground: two translations and a rotation in free flight, the rotation
/// about the one point held where every spring holds the same point, none
/// where springs hold two points: 3 less the rank of the springs'
/// stiffness on the rigid motions, Σ k [[1, 0, −y], [0, 1, x], [−y, x, x² + y²]].
fn rigid_modes(model: &FeModel) -> usize {
    if model.springs.is_empty() {
        return 3;
    }
    let mut s = nalgebra::Matrix3::<f64>::zeros();
    for &(node, k) in &model.springs {
        let [x, y] = model.frame.nodes[node];
        s += nalgebra::Matrix3::new(1.0, 0.0, -y, 0.0, 1.0, x, -y, x, x * x + y * y) * k;
    }
    let scale = s.trace();
    let eigen = s.symmetric_eigen();
    eigen
        .eigenvalues
        .iter()
        .filter(|l| l.abs() <= 1e-10 * scale)
        .count()
}

/// Modes the FE modal analysis finds: the lowest 60 (three of them rigid),
/// or all of a smaller model's.
pub const FE_MODES: usize = 60;

/// Meshes `design` at `density` and finds its [`FE_MODES`] lowest modes
/// (sparse, [`crate::fe::lowest_modes`]). A free planar frame has exactly
/// three rigid-body modes, its three lowest; a test rig leaves it fewer
/// (`rigid_modes`). The flapping mode is the
/// elastic mode that carries the largest share of wing 0's static root
/// rotation under the actuator, (φᵀf)(φ_θ)/ω² of θ = (K⁺f)_θ, or for a
/// design without wings (or whose wing the actuator does not turn
/// statically) the largest share of the static stroke,
/// (φᵀf)²/ω² of fᵀK⁺f; a static solve gives both wholes, so the shares are
/// of every mode, found or not. The PRB model's rigid struts tie the
/// ring's ovalisation to the wings in one symmetric mode, which the
/// actuator drives alone; in the beam model the ring also ovalises against
/// nearly still wings, a mode of its own that takes most of the stroke, so
/// here the wings' motion tells the flapping mode. The weight 1/ω² keeps
/// the fine mesh's local ring modes, whose (φᵀf)² at unit modal mass grows
/// with the mode number, from winning.
pub fn fe_modal_analysis(design: &Design, density: MeshDensity) -> Result<FeModalAnalysis> {
    let model = mesh(design, density)?;
    let rest = model
        .frame
        .rest_matrices(&model.point_masses, &model.springs)?;
    let (frequencies, shapes) = rest.modes(FE_MODES)?;
    let mut actuator = DVector::zeros(model.frame.dof());
    let [top, bottom] = model.actuator;
    actuator[3 * top + 1] += 1.0;
    actuator[3 * bottom + 1] -= 1.0;
    // K⁺f from a static solve with one node held (none on a rig that holds
    // the frame): the pair is in equilibrium, so in free flight the held
    // node takes no reaction.
    let rigid_count = rigid_modes(&model);
    let held: &[usize] = if rigid_count == 0 { &[] } else { &[0, 1, 2] };
    let deflection = rest.deflection(&actuator, held)?;
    let static_stroke = actuator.dot(&deflection);
    let root = wing_root(&model).map(|(spar, ring, _)| (3 * spar + 2, 3 * ring + 2));
    let static_rotation = root.map_or(0.0, |(s, r)| deflection[s] - deflection[r]);
    let mut modes: Vec<FeMode> = frequencies
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            let shape = shapes.column(i).into_owned();
            let rigid = i < rigid_count || f <= 0.0;
            let (stroke, rotation) = if rigid {
                (0.0, 0.0)
            } else {
                let w2 = (2.0 * PI * f).powi(2);
                let drive = shape.dot(&actuator);
                let turn = root.map_or(0.0, |(s, r)| shape[s] - shape[r]);
                (drive * drive / w2, drive * turn / w2)
            };
            FeMode {
                frequency_hz: if i < rigid_count { 0.0 } else { f },
                kind: if i < rigid_count {
                    ModeKind::Rigid
                } else {
                    ModeKind::Other
                },
                actuator_participation: if rigid {
                    0.0
                } else {
                    share(static_stroke, stroke)
                },
                wing_rotation_share: if rigid {
                    0.0
                } else {
                    share(static_rotation, rotation)
                },
                shape,
            }
        })
        .collect();
    let flapping = flapping_mode(
        modes
            .iter()
            .map(|m| (m.kind, m.wing_rotation_share, m.actuator_participation)),
        static_rotation,
        static_stroke,
        design.ring.radius,
    );
    if let Some(i) = flapping {
        modes[i].kind = ModeKind::Flapping;
    }
    let mut fe = FeModalAnalysis {
        model,
        modes,
        flapping,
        equivalent_dampers: Vec::new(),
    };
    if !fe.model.drag.is_empty() {
        let drive = match design.actuator.drive_frequency_hz {
            Some(f) => Some(f),
            None => fe.flapping_frequency_hz(),
        };
        if let Some(drive) = drive {
            fe.equivalent_dampers = linearise_drag(&fe, drive, design.ring.radius)?;
        }
    }
    Ok(fe)
}

/// The modes the modal superposition keeps for frequencies up to `to_hz`:
/// every mode found up to ten times it, at least [`LEAST_RESPONSE_MODES`].
fn kept_modes(fe: &FeModalAnalysis, to_hz: f64) -> usize {
    fe.modes
        .iter()
        .position(|m| m.frequency_hz > 10.0 * to_hz.abs())
        .unwrap_or(fe.modes.len())
        .max(LEAST_RESPONSE_MODES)
        .min(fe.modes.len())
}

/// Φᵀ C Φ on the first `keep` modes for viscous dampers (degree of
/// freedom, N s/m).
fn modal_damping(modes: &[FeMode], dampers: &[(usize, f64)]) -> DMatrix<f64> {
    let keep = modes.len();
    DMatrix::from_fn(keep, keep, |i, j| {
        dampers
            .iter()
            .map(|&(dof, c)| c * modes[i].shape[dof] * modes[j].shape[dof])
            .sum::<f64>()
    })
}

/// The modal amplitudes q of the steady response to the actuator's F₀ sin ωt
/// at `frequency_hz`: (Ω² − ω² + iω Φᵀ C Φ) q = Φᵀ f F₀.
fn modal_response(
    fe: &FeModalAnalysis,
    modes: &[FeMode],
    damping: &DMatrix<f64>,
    frequency_hz: f64,
) -> Result<DVector<Complex64>> {
    let keep = modes.len();
    let [top, bottom] = fe.model.actuator;
    let w = 2.0 * PI * frequency_hz;
    let a = DMatrix::from_fn(keep, keep, |i, j| {
        let diagonal = if i == j {
            (2.0 * PI * modes[i].frequency_hz).powi(2) - w * w
        } else {
            0.0
        };
        Complex64::new(diagonal, w * damping[(i, j)])
    });
    let force = fe.model.signal.harmonic_amplitude(fe.model.force_amplitude);
    let rhs = DVector::from_fn(keep, |i, _| {
        let s = &modes[i].shape;
        Complex64::new(force * (s[3 * top + 1] - s[3 * bottom + 1]), 0.0)
    });
    a.lu().solve(&rhs).ok_or_else(|| {
        Error::Solver(format!(
            "undamped FE resonance at {frequency_hz} Hz: the response is unbounded"
        ))
    })
}

/// The beam model's equivalent linearisation of its quadratic drag at
/// `drive_hz`, as the PRB model's (`analysis::aero`): each drag node's
/// viscous c = (8/(3π)) κ V at its velocity amplitude V in the response to
/// that damping, by [`crate::aero::linearise`]. `radius` (m) sets the
/// start.
fn linearise_drag(fe: &FeModalAnalysis, drive_hz: f64, radius: f64) -> Result<Vec<(usize, f64)>> {
    let model = &fe.model;
    let modes = &fe.modes[..kept_modes(fe, drive_hz)];
    let omega = 2.0 * PI * drive_hz;
    let as_dampers = |c: &[f64]| -> Vec<(usize, f64)> {
        model
            .drag
            .iter()
            .zip(c)
            .flat_map(|(&(node, _), &c)| [(3 * node, c), (3 * node + 1, c)])
            .collect()
    };
    if model.signal.harmonic_amplitude(model.force_amplitude) == 0.0 {
        return Ok(as_dampers(&vec![0.0; model.drag.len()]));
    }
    let start = model
        .drag
        .iter()
        .map(|&(_, k)| crate::aero::equivalent_viscous(k, omega * radius))
        .collect();
    let base = modal_damping(modes, &model.dampers);
    let c = crate::aero::linearise(start, |c| {
        let damping = &base + modal_damping(modes, &as_dampers(c));
        let q = modal_response(fe, modes, &damping, drive_hz)?;
        let amplitude = |dof: usize| -> f64 {
            modes
                .iter()
                .zip(q.iter())
                .map(|(m, q)| q * m.shape[dof])
                .sum::<Complex64>()
                .norm()
        };
        Ok::<_, Error>(
            model
                .drag
                .iter()
                .map(|&(node, k)| {
                    let velocity = omega * amplitude(3 * node).hypot(amplitude(3 * node + 1));
                    crate::aero::equivalent_viscous(k, velocity)
                })
                .collect(),
        )
    })?;
    Ok(as_dampers(&c))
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

/// Modes kept in [`fe_frequency_response`]: every mode found up to ten times
/// the sweep's last frequency, at least this many.
const LEAST_RESPONSE_MODES: usize = 30;

/// The beam model's steady response to the actuator's force F₀ sin ωt over
/// `points` frequencies from `from_hz` to `to_hz`, by modal superposition:
/// (Ω² − ω² + iω Φᵀ C Φ) q = Φᵀ f F₀ on the modes found up to ten times
/// `to_hz` (at least 30), with the drag dampers of [`crate::fe::mesh`]
/// (and a quadratic drag's equivalent ones, `equivalent_dampers`)
/// coupling them.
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
    let keep = kept_modes(fe, to_hz);
    let modes = &fe.modes[..keep];
    let row = |dof: usize| DVector::from_fn(keep, |i, _| modes[i].shape[dof]);
    let [top, bottom] = model.actuator;
    let force_row = &row(3 * top + 1) - &row(3 * bottom + 1);
    let damping =
        modal_damping(modes, &model.dampers) + modal_damping(modes, &fe.equivalent_dampers);
    // Wing 0's root rotation and its tip's x and y.
    let wing = wing_root(model).map(|(spar, ring, tip)| {
        (
            &row(3 * spar + 2) - &row(3 * ring + 2),
            row(3 * tip),
            row(3 * tip + 1),
        )
    });
    let eval = |frequency_hz: f64| -> Result<ResponsePoint> {
        let q = modal_response(fe, modes, &damping, frequency_hz)?;
        let dot = |r: &DVector<f64>| row_dot(r, &q);
        let (rotation, tip) = match &wing {
            Some((r, x, y)) => (dot(r), ellipse_semi_major_axis(dot(x), dot(y))),
            None => (Complex64::new(0.0, 0.0), 0.0),
        };
        response_point(frequency_hz, rotation, dot(&force_row), tip)
            .ok_or_else(|| Error::Solver(format!("non-finite FE response at {frequency_hz} Hz")))
    };
    sweep(&eval, wing.is_some(), from_hz, to_hz, points)
}

/// HHT's α for the start-up: a little numerical damping of the beams'
/// unresolved axial modes.
pub const FE_START_UP_ALPHA: f64 = -0.05;

/// Steps per drive period of the beam model's start-up.
pub const FE_STEPS_PER_PERIOD: u32 = 48;

/// The beam model's displacements at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct FeSnapshot {
    /// Time, s.
    pub time: f64,
    /// Nodal displacements (u, v, θ per node; m, m, rad) from the mesh's
    /// rest positions.
    pub displacements: DVector<f64>,
}

/// The beam model's nonlinear start-up from rest under the actuator force
/// F₀ sin 2πft (the paper's Fig. 9 for the beam model, and its Fig. 8, the
/// deformed shape at the largest amplitude): HHT-α on the co-rotational
/// beams, lumped mass, [`FE_STEPS_PER_PERIOD`] steps per drive period. It is
/// stepped, so that a caller can spread it over frames: [`FeStartUp::new`],
/// then [`FeStartUp::advance`] until it is finished.
pub struct FeStartUp {
    run: crate::fe::FeTransient,
    /// Duration, s.
    duration: f64,
    /// Time step, s.
    step: f64,
    drive_hz: f64,
    force_amplitude: f64,
    signal: crate::design::DriveSignal,
    actuator: [usize; 2],
    /// Rest distance of the actuator's points, m.
    rest_gap: f64,
    root: Option<(usize, usize, usize)>,
    nodes: Vec<[f64; 2]>,
    samples: Vec<StartUpSample>,
    peak: FeSnapshot,
    /// Index of `peak` in `samples`.
    peak_sample: usize,
    /// The amplitude at `peak`: rad, or m without wings.
    peak_amplitude: f64,
}

impl FeStartUp {
    /// Sets up the start-up of `fe`'s beam model over `duration` s, at
    /// `frequency_hz` or else the design's drive frequency or else the FE
    /// flapping frequency. Refuses a duration that is not positive and
    /// finite or is over 100 s, and one that needs more than 2 000 000
    /// steps.
    pub fn new(
        fe: &FeModalAnalysis,
        design: &Design,
        duration: f64,
        frequency_hz: Option<f64>,
    ) -> Result<FeStartUp> {
        Self::with_alpha(fe, design, duration, frequency_hz, FE_START_UP_ALPHA)
    }

    /// As [`FeStartUp::new`], with HHT's `alpha` (in [−⅓, 0]; 0 is the
    /// trapezoidal rule, which dissipates nothing of its own) in place of
    /// [`FE_START_UP_ALPHA`].
    pub fn with_alpha(
        fe: &FeModalAnalysis,
        design: &Design,
        duration: f64,
        frequency_hz: Option<f64>,
        alpha: f64,
    ) -> Result<FeStartUp> {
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
        let dynamics = crate::fe::FeDynamics {
            frame: model.frame.clone(),
            mass,
            dampers: model.dampers.clone(),
            drag: model.drag.clone(),
            springs: model.spring_dofs(),
            load: crate::fe::FeLoad::Pair(model.actuator),
            force_amplitude: model.force_amplitude,
            signal: model.signal,
            drive_hz: drive,
            fixed: Vec::new(),
        };
        let step = 1.0 / (drive * f64::from(FE_STEPS_PER_PERIOD));
        let run = crate::fe::FeTransient::from_rest(dynamics, alpha, step)?;
        let nodes = model.frame.nodes.clone();
        let rest_gap = (nodes[top][1] - nodes[bottom][1]).hypot(nodes[top][0] - nodes[bottom][0]);
        let mut start = FeStartUp {
            peak: FeSnapshot {
                time: 0.0,
                displacements: DVector::zeros(n),
            },
            run,
            duration,
            step,
            drive_hz: drive,
            force_amplitude: model.force_amplitude,
            signal: model.signal,
            actuator: model.actuator,
            rest_gap,
            root: wing_root(model),
            nodes,
            samples: Vec::new(),
            peak_sample: 0,
            peak_amplitude: 0.0,
        };
        start.samples.push(start.sample());
        Ok(start)
    }

    fn sample(&self) -> StartUpSample {
        let u = self.run.displacements();
        let [top, bottom] = self.actuator;
        let nodes = &self.nodes;
        let rotation = self
            .root
            .map_or(0.0, |(spar, ring, _)| u[3 * spar + 2] - u[3 * ring + 2]);
        let dx = nodes[top][0] + u[3 * top] - nodes[bottom][0] - u[3 * bottom];
        let dy = nodes[top][1] + u[3 * top + 1] - nodes[bottom][1] - u[3 * bottom + 1];
        let t = self.run.time();
        StartUpSample {
            time: t,
            wing_root_rotation: rotation,
            stroke: dx.hypot(dy) - self.rest_gap,
            force: self.force_amplitude * self.signal.unit_force(2.0 * PI * self.drive_hz * t),
            energy: self.run.energy(),
            actuator_work: self.run.actuator_work(),
            dissipated: self.run.dissipated_energy(),
            constraint_violation: None,
        }
    }

    /// Index into [`FeStartUp::samples`] of [`FeStartUp::peak`].
    pub fn peak_sample(&self) -> usize {
        self.peak_sample
    }

    /// The displacements now.
    pub fn displacements(&self) -> &DVector<f64> {
        self.run.displacements()
    }

    /// The displacements at the largest amplitude so far: the largest
    /// wing-root rotation, or without wings the largest stroke.
    pub fn peak(&self) -> &FeSnapshot {
        &self.peak
    }
}

impl StartUp for FeStartUp {
    fn advance(&mut self, steps: usize) -> Result<Progress> {
        for _ in 0..steps {
            if self.progress().finished {
                break;
            }
            self.run.step()?;
            let s = self.sample();
            let amplitude = if self.root.is_some() {
                s.wing_root_rotation.abs()
            } else {
                s.stroke.abs()
            };
            if amplitude > self.peak_amplitude {
                self.peak_amplitude = amplitude;
                self.peak_sample = self.samples.len();
                self.peak = FeSnapshot {
                    time: s.time,
                    displacements: self.run.displacements().clone(),
                };
            }
            self.samples.push(s);
        }
        Ok(self.progress())
    }

    fn samples(&self) -> &[StartUpSample] {
        &self.samples
    }

    fn duration(&self) -> f64 {
        self.duration
    }

    fn time_step(&self) -> f64 {
        self.step
    }

    fn drive_hz(&self) -> f64 {
        self.drive_hz
    }
}

/// The beam model's start-up ([`FeStartUp`]) run to its end.
pub fn fe_start_up(
    fe: &FeModalAnalysis,
    design: &Design,
    duration: f64,
    frequency_hz: Option<f64>,
) -> Result<FeStartUp> {
    let mut start = FeStartUp::new(fe, design, duration, frequency_hz)?;
    while !start.advance(usize::MAX)?.finished {}
    Ok(start)
}
