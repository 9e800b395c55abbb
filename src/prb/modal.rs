//! Modal analysis of the linearised mechanism: K_r x = ω² M_r x.

use nalgebra::DVector;
use serde::Serialize;

use super::linear::LinearModel;
use crate::error::{Error, Result};

/// What a mode is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// A rigid-body mode of free flight (zero frequency).
    Rigid,
    /// The mode the actuator drives hardest.
    Flapping,
    /// Any other elastic mode.
    Other,
}

/// One eigenmode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Eigenfrequency, Hz (0 for rigid modes).
    pub frequency_hz: f64,
    /// Rigid, flapping or other.
    pub kind: ModeKind,
    /// Share of the actuator's participation |φᵀ f_act|² / (φᵀ M φ) that this
    /// mode takes among the elastic modes (0 to 1).
    pub actuator_participation: f64,
    /// Mode shape in independent coordinates x, unit modal mass.
    #[serde(skip)]
    pub reduced_shape: DVector<f64>,
    /// Mode shape in body coordinates (x, y, φ per body; m, m, rad), unit
    /// modal mass.
    #[serde(skip)]
    pub shape: DVector<f64>,
}

/// All modes, ascending in frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalAnalysis {
    /// The modes.
    pub modes: Vec<Mode>,
    /// Index of the flapping mode in `modes`, if the mechanism has an actuator.
    pub flapping: Option<usize>,
}

impl ModalAnalysis {
    /// The flapping mode.
    pub fn flapping_mode(&self) -> Option<&Mode> {
        self.flapping.and_then(|i| self.modes.get(i))
    }

    /// The flapping eigenfrequency, Hz.
    pub fn flapping_frequency_hz(&self) -> Option<f64> {
        self.flapping_mode().map(|m| m.frequency_hz)
    }

    /// The elastic (non-rigid) modes.
    pub fn elastic(&self) -> impl Iterator<Item = &Mode> {
        self.modes.iter().filter(|m| m.kind != ModeKind::Rigid)
    }
}

/// Relative size below which an eigenvalue ω² counts as zero.
const ZERO_EIGENVALUE: f64 = 1e-9;

/// Solves K_r x = ω² M_r x by Cholesky reduction to a symmetric standard
/// problem (L⁻¹ K_r L⁻ᵀ y = ω² y, x = L⁻ᵀ y), flags the rigid-body modes and
/// names the flapping mode: the elastic mode with the largest actuator
/// participation (x·f_r)² / (xᵀ M_r x) (the paper, §5: "not necessarily the
/// first eigenfrequency").
///
/// Fails when M_r is not positive definite, or when the mechanism has more
/// zero-frequency modes than free flight allows (a degree of freedom that
/// nothing holds).
pub fn modal_analysis(lin: &LinearModel) -> Result<ModalAnalysis> {
    let k = lin.dof();
    if k == 0 {
        return Ok(ModalAnalysis {
            modes: Vec::new(),
            flapping: None,
        });
    }
    let chol =
        lin.mass.clone().cholesky().ok_or_else(|| {
            Error::Mechanism("the mass matrix is not positive definite".to_owned())
        })?;
    let l = chol.l();
    let l_inv = l
        .clone()
        .try_inverse()
        .ok_or_else(|| Error::Solver("singular mass factor".to_owned()))?;
    let a = &l_inv * &lin.stiffness * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    if !a.iter().all(|v| v.is_finite()) {
        return Err(Error::Solver("non-finite stiffness".to_owned()));
    }
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let largest = eig.eigenvalues.amax().max(f64::MIN_POSITIVE);
    let expected_rigid = if lin.system.is_grounded() { 0 } else { 3 };
    let l_inv_t = l_inv.transpose();

    let mut modes = Vec::with_capacity(k);
    let mut zero = 0;
    for &i in &order {
        let lambda = eig.eigenvalues[i];
        let x: DVector<f64> = &l_inv_t * eig.eigenvectors.column(i);
        let is_zero = lambda.abs() <= ZERO_EIGENVALUE * largest;
        if !is_zero && lambda < 0.0 {
            return Err(Error::Mechanism(
                "the rest configuration is unstable (negative stiffness)".to_owned(),
            ));
        }
        if is_zero {
            zero += 1;
        }
        let shape = &lin.basis * &x;
        let participation = x.dot(&lin.actuator).powi(2);
        modes.push(Mode {
            frequency_hz: if is_zero {
                0.0
            } else {
                lambda.sqrt() / (2.0 * std::f64::consts::PI)
            },
            kind: if is_zero {
                ModeKind::Rigid
            } else {
                ModeKind::Other
            },
            actuator_participation: participation,
            reduced_shape: x,
            shape,
        });
    }
    if zero > expected_rigid {
        return Err(Error::Mechanism(format!(
            "{} degree(s) of freedom have no stiffness: a joint or strut leaves part of the \
             mechanism free to move",
            zero - expected_rigid
        )));
    }
    let total: f64 = modes
        .iter()
        .filter(|m| m.kind != ModeKind::Rigid)
        .map(|m| m.actuator_participation)
        .sum();
    let mut flapping = None;
    let mut best = 0.0;
    for (i, m) in modes.iter_mut().enumerate() {
        if m.kind == ModeKind::Rigid {
            m.actuator_participation = 0.0;
            continue;
        }
        m.actuator_participation = if total > 0.0 {
            m.actuator_participation / total
        } else {
            0.0
        };
        if m.actuator_participation > best {
            best = m.actuator_participation;
            flapping = Some(i);
        }
    }
    if let Some(i) = flapping {
        modes[i].kind = ModeKind::Flapping;
    }
    Ok(ModalAnalysis { modes, flapping })
}

/// The static response to a unit actuator force from the elastic modes:
/// x = Σ φ_i (φ_iᵀ f_r) / ω_i² (rigid modes carry no internal force).
pub fn static_response(lin: &LinearModel, modal: &ModalAnalysis) -> DVector<f64> {
    let mut x = DVector::zeros(lin.dof());
    for m in modal.elastic() {
        let omega = 2.0 * std::f64::consts::PI * m.frequency_hz;
        x += &m.reduced_shape * (m.reduced_shape.dot(&lin.actuator) / (omega * omega));
    }
    x
}
