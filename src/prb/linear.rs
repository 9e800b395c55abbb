//! The mechanism linearised about its rest configuration, with the
//! constraints eliminated (docs/model.md §5):
//!
//! N = null(Φ_q(q₀)), M_r = Nᵀ M N, K_r = Nᵀ [K_t + ∂(Φ_qᵀ λ₀)/∂q] N,
//! C_r = Nᵀ C N, f_r = Nᵀ f_act,
//!
//! so that M_r ẍ + C_r ẋ + K_r x = f_r F(t) for q = q₀ + N x.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use super::linalg::{largest_magnitude, null_space};
use super::system::System;
use crate::error::{Error, Result};
use crate::mechanism::Mechanism;

/// Relative pivot tolerance for the rank of Φ_q.
const RANK_TOLERANCE: f64 = 1e-9;

/// A mechanism linearised about rest, in independent coordinates x.
pub struct LinearModel {
    /// The equations it came from.
    pub system: System,
    /// Null-space basis N (n × k): q − q₀ = N x.
    pub basis: DMatrix<f64>,
    /// M_r (k × k).
    pub mass: DMatrix<f64>,
    /// K_r (k × k).
    pub stiffness: DMatrix<f64>,
    /// C_r (k × k): the dampers' viscous coefficients, or what
    /// [`LinearModel::set_damper_coefficients`] put there.
    pub damping: DMatrix<f64>,
    /// Per damper: the rows of x giving its point's x and y displacement (m).
    pub damper_rows: Vec<[DVector<f64>; 2]>,
    /// f_r: the reduced generalised force of a unit actuator force (k).
    pub actuator: DVector<f64>,
    /// Per wing: the row of x giving the wing-root rotation (rad).
    pub wing_root_rows: Vec<DVector<f64>>,
    /// Per wing: the rows of x giving the tip's x and y displacement (m).
    pub wing_tip_rows: Vec<[DVector<f64>; 2]>,
    /// The rigid-body motions of free flight in x (k × 3: translation along
    /// x, along y, rotation about the origin); k × 0 when grounded.
    pub rigid: DMatrix<f64>,
    /// A length of the mechanism, m: the ring's radius, or its largest
    /// distance of a body from the origin.
    pub length_scale: f64,
    /// Whether the mechanism has no joints, so that `basis` is the identity.
    unconstrained: bool,
}

impl LinearModel {
    /// Linearises `mech` about its rest configuration.
    ///
    /// Fails when the joints over-constrain the mechanism (Φ_q loses rank: a
    /// strut lined up with a hinge, two struts duplicating each other) or when
    /// the rest configuration is not an equilibrium.
    pub fn new(mech: &Mechanism) -> Result<LinearModel> {
        let system = System::new(mech);
        let n = system.coordinates();
        let m = system.constraints();
        let q0 = system.rest().clone();
        let mut jac = DMatrix::zeros(m, n);
        system.constraint_jacobian(&q0, &mut jac);
        let (basis, rank, free) = null_space(&jac, RANK_TOLERANCE);
        if rank < m {
            return Err(Error::Mechanism(format!(
                "the joints over-constrain the mechanism ({m} constraint equations but only \
                 {rank} independent): a strut cannot close its loop or lines up with a hinge"
            )));
        }
        // Constraint forces at rest: Φ_qᵀ λ₀ = Q(q₀, 0, 0) less the drive's
        // force at t = 0 (a biased solenoid's is not zero), zero without
        // gravity.
        let mut q_rest = DVector::zeros(n);
        system.forces(&q0, &DVector::zeros(n), 0.0, 0.0, &mut q_rest);
        let mut f_act = DVector::zeros(n);
        system.actuator_vector(&q0, &mut f_act);
        q_rest.axpy(-system.actuator_force(0.0, 0.0), &f_act, 1.0);
        // The tangent without constraint forces: the whole tangent where
        // they are zero, and the force scale in any case.
        let mut k_full = DMatrix::zeros(n, n);
        let mut c_full = DMatrix::zeros(n, n);
        system.tangent(&q0, &DVector::zeros(m), &mut k_full, &mut c_full);
        // Forces below round-off of the largest spring force (its largest
        // stiffness entry times its size) count as zero.
        let force_scale = largest_magnitude(k_full.as_slice()) * q0.amax().max(1e-3) * 1e-12;
        let lambda0 = if q_rest.amax() <= force_scale {
            None
        } else {
            let jt = jac.transpose();
            let normal = &jac * &jt;
            let lambda = normal
                .cholesky()
                .ok_or_else(|| Error::Mechanism("singular constraint Jacobian".to_owned()))?
                .solve(&(&jac * &q_rest));
            let residual = &q_rest - &jt * &lambda;
            if residual.amax() > 1e-9 * q_rest.amax() + force_scale {
                return Err(Error::Mechanism(
                    "the rest configuration is not an equilibrium".to_owned(),
                ));
            }
            Some(lambda)
        };
        if let Some(lambda) = &lambda0 {
            system.tangent(&q0, lambda, &mut k_full, &mut c_full);
        }
        // Without joints the basis is the identity: x = q − q₀.
        let unconstrained = m == 0;
        let bt = basis.transpose();
        let project = |a: DMatrix<f64>| {
            if unconstrained { a } else { &bt * (a * &basis) }
        };
        let project_row = |v: DVector<f64>| if unconstrained { v } else { &bt * v };
        let mass = project(system.mass_matrix().clone());
        let stiffness = project(k_full);
        let damping = project(c_full);
        let actuator = project_row(f_act);
        let wings = mech.wings.len();
        let wing_root_rows = (0..wings)
            .map(|w| project_row(system.wing_root_row(w)))
            .collect();
        let damper_rows = (0..mech.dampers.len())
            .map(|d| {
                let [rx, ry] = system.damper_rows(&q0, d);
                [project_row(rx), project_row(ry)]
            })
            .collect();
        let wing_tip_rows = (0..wings)
            .map(|w| {
                let [rx, ry] = system.wing_tip_rows(&q0, w);
                [project_row(rx), project_row(ry)]
            })
            .collect();
        let rigid = if system.is_pinned() {
            DMatrix::zeros(basis.ncols(), 0)
        } else {
            let motions = rigid_motions(&system, &basis, &free)?;
            if system.is_grounded() {
                unsprung(&motions, &stiffness)
            } else {
                motions
            }
        };
        let length_scale = mech.ring.as_ref().map_or_else(
            || {
                mech.bodies
                    .iter()
                    .map(|b| b.centre[0].hypot(b.centre[1]))
                    .fold(0.0, f64::max)
            },
            |r| r.radius,
        );
        Ok(LinearModel {
            unconstrained,
            length_scale,
            rigid,
            system,
            basis,
            mass,
            stiffness: symmetrise(stiffness),
            damping: symmetrise(damping),
            actuator,
            wing_root_rows,
            wing_tip_rows,
            damper_rows,
        })
    }

    /// Replaces the damping by the dampers' with viscous coefficients
    /// `coefficients` (N s/m, one per damper): C_r = Σ cᵢ (rₓrₓᵀ + r_y r_yᵀ),
    /// the linear model of drag that is not viscous (an equivalent
    /// linearisation). Fails when the count is not the dampers'.
    pub fn set_damper_coefficients(&mut self, coefficients: &[f64]) -> Result<()> {
        if coefficients.len() != self.damper_rows.len() {
            return Err(Error::Mechanism(format!(
                "{} damper coefficients for {} dampers",
                coefficients.len(),
                self.damper_rows.len()
            )));
        }
        let k = self.dof();
        let mut damping = DMatrix::zeros(k, k);
        for (c, [rx, ry]) in coefficients.iter().zip(&self.damper_rows) {
            damping.ger(*c, rx, rx, 1.0);
            damping.ger(*c, ry, ry, 1.0);
        }
        self.damping = damping;
        Ok(())
    }

    /// Whether any damper acts: C_r has an entry that is not zero.
    pub fn is_damped(&self) -> bool {
        self.damping.as_slice().iter().any(|&c| c != 0.0)
    }

    /// A motion in body coordinates, N x, from one in independent
    /// coordinates x (no product where the basis is the identity).
    pub fn to_body(&self, x: &DVector<f64>) -> DVector<f64> {
        if self.unconstrained {
            x.clone()
        } else {
            &self.basis * x
        }
    }

    /// [`LinearModel::to_body`] of a complex amplitude.
    pub fn to_body_complex(&self, x: &DVector<Complex64>) -> DVector<Complex64> {
        if self.unconstrained {
            x.clone()
        } else {
            self.basis.map(|v| Complex64::new(v, 0.0)) * x
        }
    }

    /// Number of independent coordinates k.
    pub fn dof(&self) -> usize {
        self.mass.nrows()
    }

    /// The reduced row giving the actuator stroke (m) from x: the stroke is
    /// f_actᵀ δq = f_rᵀ x.
    pub fn stroke_row(&self) -> &DVector<f64> {
        &self.actuator
    }
}

/// The three rigid-body motions of the rest configuration, in body
/// coordinates (1, 0, 0), (0, 1, 0) and (−y, x, 1) per body, expressed in the
/// independent coordinates: the basis is the identity on the free
/// coordinates, so x = t restricted to them. They satisfy the constraints, so
/// N x reproduces t; a residual means the joints do not allow free flight.
fn rigid_motions(system: &System, basis: &DMatrix<f64>, free: &[usize]) -> Result<DMatrix<f64>> {
    let n = system.coordinates();
    let q0 = system.rest();
    let t = DMatrix::from_fn(n, 3, |r, c| match (r % 3, c) {
        (0, 0) | (1, 1) | (2, 2) => 1.0,
        (0, 2) => -q0[r + 1],
        (1, 2) => q0[r - 1],
        _ => 0.0,
    });
    let x = DMatrix::from_fn(free.len(), 3, |r, c| t[(free[r], c)]);
    // Without joints the basis is the identity and N x is t itself.
    let residual = if system.constraints() == 0 {
        0.0
    } else {
        (basis * &x - &t).amax()
    };
    if residual > 1e-6 * t.amax() {
        return Err(Error::Mechanism(
            "the joints do not allow the rigid motions of free flight".to_owned(),
        ));
    }
    Ok(x)
}

/// The rigid motions among `motions` (k × 3) that the springs to the
/// ground leave free: the null space of their stiffness Rᵀ K_r R (3 × 3;
/// the elastic parts add only round-off to it), eigenvalues below 10⁻⁹ of
/// the largest counting as zero. A rig holding one point leaves the
/// rotation about it; two points leave none.
fn unsprung(motions: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> DMatrix<f64> {
    let s = motions.tr_mul(&(stiffness * motions));
    let s = (&s + s.transpose()) * 0.5;
    let eigen = s.symmetric_eigen();
    let largest = eigen.eigenvalues.amax();
    let free: Vec<usize> = (0..eigen.eigenvalues.len())
        .filter(|&i| eigen.eigenvalues[i].abs() <= 1e-9 * largest)
        .collect();
    let columns: Vec<DVector<f64>> = free
        .iter()
        .map(|&i| motions * eigen.eigenvectors.column(i))
        .collect();
    if columns.is_empty() {
        DMatrix::zeros(motions.nrows(), 0)
    } else {
        DMatrix::from_columns(&columns)
    }
}

/// (A + Aᵀ) / 2, in place: each pair's mean, (a_ij + a_ji) · 0.5, the
/// diagonal kept (as (a_ii + a_ii) · 0.5 is).
fn symmetrise(mut a: DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows().min(a.ncols());
    for j in 0..n {
        for i in j + 1..n {
            let mean = (a[(i, j)] + a[(j, i)]) * 0.5;
            a[(i, j)] = mean;
            a[(j, i)] = mean;
        }
    }
    a
}
