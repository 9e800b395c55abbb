//! Nonlinear (large-rotation) time integration of the constrained equations
//! of motion by the generalised-α method for index-3 DAEs (Arnold & Brüls,
//! Multibody Syst. Dyn. 18, 2007; docs/model.md §5):
//!
//! q_{n+1} = q_n + h q̇_n + h²(½ − β) a_n + h² β a_{n+1}
//! q̇_{n+1} = q̇_n + h(1 − γ) a_n + h γ a_{n+1}
//! (1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) q̈_{n+1} + α_f q̈_n
//! M q̈_{n+1} + Φ_qᵀ λ_{n+1} = Q(q_{n+1}, q̇_{n+1}, t_{n+1}),  Φ(q_{n+1}) = 0,
//!
//! with α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ + α_f − α_m,
//! β = (γ + ½)²/4. Newton's iteration matrix is scaled by 1/β' ∝ h² (Bottasso,
//! Bauchau & Cardona 2008) so that the position constraints are met to
//! round-off at every step; ρ∞ < 1 damps the unresolved stiff modes of the
//! hinges, ρ∞ = 1 (the trapezoidal rule) damps nothing and lets the
//! multipliers of index-3 constraints grow.
//!
//! The integrator is stepped ([`Transient::step`]) so that a caller can spread
//! a long run over frames; [`Transient::run`] steps to an end time. A run
//! from rest of a mechanism that is its own mirror image solves for one body
//! of each set of mirror images (`super::mirror`).

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::mirror::Mirror;
use super::sparse_lu::{SparseLu, Symbolic};
use super::system::{AxialRow, GivenAxial, System};
use crate::error::{Error, Result};
use crate::mechanism::Mechanism;

/// Settings of a transient run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransientSettings {
    /// Drive frequency, Hz.
    pub drive_hz: f64,
    /// Time step, s.
    pub time_step: f64,
    /// Spectral radius at infinite frequency ρ∞ ∈ [0, 1].
    pub rho_infinity: f64,
    /// Whether a run from rest of a mechanism that is its own mirror image
    /// integrates one body of each set of mirror images (the same equations
    /// on the symmetric motion, a quarter of the work on a four-wing
    /// design; docs/model.md §5) rather than every body.
    pub mirror_symmetry: bool,
}

impl TransientSettings {
    /// Settings with `steps_per_period` steps per drive period and the
    /// default ρ∞ = 0.95: enough numerical damping to keep the index-3
    /// multipliers and the hinges' unresolved stiff modes quiet (ρ∞ = 1 is
    /// weakly unstable for index-3 constraints), little enough that an
    /// undamped flapping motion at 96 steps per period loses under 10⁻⁴ of
    /// its energy in 100 periods.
    pub fn new(drive_hz: f64, steps_per_period: u32) -> TransientSettings {
        TransientSettings {
            drive_hz,
            time_step: 1.0 / (drive_hz * f64::from(steps_per_period.max(1))),
            rho_infinity: 0.95,
            mirror_symmetry: true,
        }
    }
}

/// One recorded instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransientSample {
    /// Time, s.
    pub time: f64,
    /// Wing-root rotation of wing 0, rad.
    pub wing_root_rotation: f64,
    /// Actuator stroke (change of the actuator points' distance), m.
    pub stroke: f64,
    /// Actuator force, N.
    pub force: f64,
    /// Kinetic plus potential energy, J.
    pub energy: f64,
    /// Largest constraint violation |Φ|, m.
    pub constraint_violation: f64,
}

/// The state being solved for in a step, kept between steps so that a step
/// allocates nothing.
struct NextState {
    q: DVector<f64>,
    v: DVector<f64>,
    acc: DVector<f64>,
    lambda: DVector<f64>,
    /// The beam connectors' axial forces, N.
    axial: Vec<f64>,
    /// The part of the generalised-α acceleration a_{n+1} known before the
    /// step: (α_f q̈_n − α_m a_n) / (1 − α_m).
    a_known: DVector<f64>,
}

impl NextState {
    fn zeros(n: usize, m: usize, beams: usize) -> NextState {
        NextState {
            q: DVector::zeros(n),
            v: DVector::zeros(n),
            acc: DVector::zeros(n),
            lambda: DVector::zeros(m),
            axial: vec![0.0; beams],
            a_known: DVector::zeros(n),
        }
    }
}

/// The state of a running transient.
pub struct Transient {
    system: System,
    /// The mechanism's mirror symmetry where the run uses it: Newton's
    /// unknowns are then the reduced coordinates, and the equations those
    /// of the representatives (q, q̇, q̈ stay whole and symmetric).
    mirror: Option<Mirror>,
    /// Whether to look for the mirror symmetry (a run from rest).
    seek_mirror: bool,
    settings: TransientSettings,
    alpha_m: f64,
    alpha_f: f64,
    gamma: f64,
    beta: f64,
    time: f64,
    q: DVector<f64>,
    v: DVector<f64>,
    acc: DVector<f64>,
    previous_acc: DVector<f64>,
    a: DVector<f64>,
    lambda: DVector<f64>,
    /// The beam connectors' axial forces N, N: unknowns of the Newton
    /// iteration beside q and λ (a mixed, two-field form), equal to their
    /// elongations' (EA/L₀) e(q) at convergence.
    axial: Vec<f64>,
    lu: Option<Factors>,
    /// The beam connectors' elongation rows at the factored matrix's state.
    axial_rows: Vec<AxialRow>,
    /// Work space: each beam connector's (EA/L₀) e(q) − N, N.
    mismatch: Vec<f64>,
    /// The Newton matrix's pattern; with the mirror symmetry and the work
    /// space, prepared on the first step ([`Transient::prepare`]).
    symbolic: Option<Symbolic>,
    last_iterations: usize,
    // Work space.
    phi: DVector<f64>,
    jac: DMatrix<f64>,
    forces: DVector<f64>,
    /// Work space: M q̈ (N, N m).
    mass_acc: DVector<f64>,
    k_t: DMatrix<f64>,
    newton: DMatrix<f64>,
    c_t: DMatrix<f64>,
    rhs: DVector<f64>,
    delta: DVector<f64>,
    /// Work space: Newton's increment of q (m, rad).
    delta_q: DVector<f64>,
    /// Work space: the reduced accelerations and their Tᵀ M T product.
    reduced_acc: DVector<f64>,
    reduced_mass_acc: DVector<f64>,
    next: NextState,
    // Energy accounting, J.
    actuator_work: f64,
    dissipated: f64,
    last_actuator_power: f64,
    last_dissipated_power: f64,
    act_vec: DVector<f64>,
}

/// How many times a step that Newton cannot converge is halved.
const MAX_HALVINGS: u32 = 4;
/// Newton tolerance (m, rad) on the error an accepted iterate keeps (the
/// increments' estimate, below) and on the flexures' elongation mismatch
/// (m). Far below the motion:
/// the error each accepted step keeps adds up over the steps, and at 10⁻⁷
/// it made the energy of an undamped Design 3 grow by 4.4·10⁻³ over 100
/// periods (tests/energy.rs holds 10⁻⁴).
const INCREMENT_TOLERANCE: f64 = 1e-11;
/// Newton tolerance on the constraints, m (ten times below the 1e-9 m the
/// start-up must keep).
const CONSTRAINT_TOLERANCE: f64 = 1e-10;
/// Largest ratio of successive Newton increments before the iteration
/// matrix is refreshed (modified Newton otherwise reuses it across steps).
/// At the tight [`INCREMENT_TOLERANCE`] a refresh pays sooner than many
/// slowly contracting iterations: 0.3 ran Design 3's start-up about 10 %
/// faster than 0.9.
const SLOW_CONTRACTION: f64 = 0.3;
/// A step that needed more Newton iterations than this refreshes the
/// iteration matrix for the next.
const REFACTOR_AFTER: usize = 3;
/// Largest residual of the sparse solve for the initial acceleration, a
/// share of |A| |x| + |b| (else it is solved again with pivoting).
const INITIAL_RESIDUAL: f64 = 1e-10;

/// Newton iterations before giving up on a step.
const MAX_ITERATIONS: usize = 40;

/// Refuses an initial state `x` (`what`) without one entry per coordinate
/// of `system`.
fn check_size(system: &System, x: &DVector<f64>, what: &str) -> Result<()> {
    if x.len() == system.coordinates() {
        Ok(())
    } else {
        Err(Error::Solver(format!("{what} has the wrong size")))
    }
}

impl Transient {
    /// Starts from rest in the rest configuration; a mechanism that is its
    /// own mirror image integrates one of each set of mirror images
    /// ([`TransientSettings::mirror_symmetry`]). Like the other starts, it
    /// is prepared on the first step, which refuses a state that cannot
    /// start (no consistent initial acceleration).
    pub fn from_rest(mech: &Mechanism, settings: TransientSettings) -> Result<Transient> {
        let system = System::new(mech);
        let q = system.rest().clone();
        let v = DVector::zeros(system.coordinates());
        Transient::from_state(system, settings.mirror_symmetry, settings, q, v)
    }

    /// Starts from the configuration `q` (projected onto the constraints) at
    /// rest, for release tests.
    pub fn from_configuration(
        mech: &Mechanism,
        settings: TransientSettings,
        q: DVector<f64>,
    ) -> Result<Transient> {
        let system = System::new(mech);
        check_size(&system, &q, "initial configuration")?;
        let q = project(&system, q)?;
        let v = DVector::zeros(system.coordinates());
        Transient::from_state(system, false, settings, q, v)
    }

    /// Starts from the rest configuration with the velocity `v` (m/s, rad/s
    /// per coordinate), for release tests: a mode given as a velocity
    /// starts without the stretch a linear mode shape puts into axially
    /// stiff connectors at a finite amplitude.
    pub fn from_velocity(
        mech: &Mechanism,
        settings: TransientSettings,
        v: DVector<f64>,
    ) -> Result<Transient> {
        let system = System::new(mech);
        check_size(&system, &v, "initial velocity")?;
        let q = system.rest().clone();
        Transient::from_state(system, false, settings, q, v)
    }

    fn from_state(
        system: System,
        seek_mirror: bool,
        settings: TransientSettings,
        q: DVector<f64>,
        v: DVector<f64>,
    ) -> Result<Transient> {
        let rho = settings.rho_infinity;
        if !(0.0..=1.0).contains(&rho) {
            return Err(Error::invalid("rho_infinity", rho, "must be in [0, 1]"));
        }
        if !(settings.time_step.is_finite() && settings.time_step > 0.0) {
            return Err(Error::invalid(
                "time_step",
                settings.time_step,
                "must be a positive number of seconds",
            ));
        }
        if !(settings.drive_hz.is_finite() && settings.drive_hz >= 0.0) {
            return Err(Error::invalid(
                "frequency",
                settings.drive_hz,
                "must be a non-negative frequency in Hz",
            ));
        }
        let alpha_m = (2.0 * rho - 1.0) / (rho + 1.0);
        let alpha_f = rho / (rho + 1.0);
        let gamma = 0.5 + alpha_f - alpha_m;
        let beta = 0.25 * (gamma + 0.5).powi(2);
        let n = system.coordinates();
        let m = system.constraints();
        let mut t = Transient {
            settings,
            alpha_m,
            alpha_f,
            gamma,
            beta,
            time: 0.0,
            acc: DVector::zeros(n),
            previous_acc: DVector::zeros(n),
            a: DVector::zeros(n),
            lambda: DVector::zeros(m),
            axial: Vec::new(),
            lu: None,
            axial_rows: Vec::new(),
            mismatch: Vec::new(),
            symbolic: None,
            last_iterations: 0,
            phi: DVector::zeros(m),
            jac: DMatrix::zeros(m, n),
            forces: DVector::zeros(n),
            mass_acc: DVector::zeros(n),
            k_t: DMatrix::zeros(n, n),
            newton: DMatrix::zeros(0, 0),
            c_t: DMatrix::zeros(n, n),
            rhs: DVector::zeros(0),
            delta: DVector::zeros(0),
            delta_q: DVector::zeros(n),
            reduced_acc: DVector::zeros(0),
            reduced_mass_acc: DVector::zeros(0),
            next: NextState::zeros(n, m, 0),
            actuator_work: 0.0,
            dissipated: 0.0,
            last_actuator_power: 0.0,
            last_dissipated_power: 0.0,
            act_vec: DVector::zeros(n),
            q,
            v,
            system,
            mirror: None,
            seek_mirror,
        };
        t.record_powers();
        Ok(t)
    }

    /// Finds the mirror symmetry (for a run from rest that may use it) and
    /// the Newton matrix's pattern, sizes the work space, and takes the beam
    /// connectors' axial forces and the consistent acceleration at the
    /// initial state: on the first step, so that a run built and not yet
    /// stepped costs little (the app's re-solve builds one at every drag).
    /// An initial state that cannot start is refused there.
    fn prepare(&mut self) -> Result<()> {
        if self.symbolic.is_some() {
            return Ok(());
        }
        let mirror = if self.seek_mirror {
            Mirror::find(&self.system)
        } else {
            None
        };
        let symbolic = newton_pattern(&self.system, mirror.as_ref())?;
        let n = self.system.coordinates();
        let m = self.system.constraints();
        let equations = mirror
            .as_ref()
            .map_or(&self.system, |mirror| &mirror.system);
        let beams = equations.beam_connectors();
        self.axial = vec![0.0; beams];
        equations.axial_forces(&self.q, &mut self.axial);
        self.axial_rows = vec![AxialRow::default(); beams];
        self.mismatch = vec![0.0; beams];
        self.next = NextState::zeros(n, m, beams);
        let unknowns = mirror.as_ref().map_or(n + m, Mirror::size);
        let reduced = mirror.as_ref().map_or(0, Mirror::size);
        self.newton = DMatrix::zeros(unknowns, unknowns);
        self.rhs = DVector::zeros(unknowns);
        self.delta = DVector::zeros(unknowns);
        self.reduced_acc = DVector::zeros(reduced);
        self.reduced_mass_acc = DVector::zeros(reduced);
        self.mirror = mirror;
        self.symbolic = Some(symbolic);
        let started = self.initial_acceleration();
        if started.is_err() {
            // Not prepared: the next step tries again and is refused again.
            self.symbolic = None;
            self.mirror = None;
        }
        started
    }

    /// Consistent initial acceleration and multipliers:
    /// [M Φ_qᵀ; Φ_q 0] [q̈; λ] = [Q; γ].
    fn initial_acceleration(&mut self) -> Result<()> {
        let n = self.system.coordinates();
        let m = self.system.constraints();
        self.system.forces(
            &self.q,
            &self.v,
            self.time,
            self.settings.drive_hz,
            &mut self.forces,
        );
        let mut g = DVector::zeros(m);
        self.system
            .constraint_acceleration_rhs(&self.q, &self.v, &mut g);
        if self.forces.amax() == 0.0 && g.amax() == 0.0 {
            // At rest and unloaded (the start-up from rest): q̈ = 0, λ = 0.
            self.acc.fill(0.0);
            self.lambda.fill(0.0);
            self.a.fill(0.0);
            return Ok(());
        }
        let singular = || {
            Error::Mechanism(
                "no consistent initial acceleration: the mass matrix (with the joints' \
                 constraints) is singular at the initial state"
                    .to_owned(),
            )
        };
        if let Some(mirror) = &self.mirror {
            // Tᵀ M T z̈ = Tᵀ Q (no joints in a reduced system).
            let mut b = DVector::zeros(mirror.size());
            mirror.reduce(self.forces.as_slice(), b.as_mut_slice());
            let x = mirror.mass.clone().lu().solve(&b).ok_or_else(singular)?;
            mirror.expand(x.as_slice(), self.acc.as_mut_slice());
            self.lambda.fill(0.0);
            self.a.copy_from(&self.acc);
            self.previous_acc.copy_from(&self.acc);
            return Ok(());
        }
        self.system.constraint_jacobian(&self.q, &mut self.jac);
        let mut a = DMatrix::zeros(n + m, n + m);
        self.system.add_mass(&mut a, 1.0);
        a.view_mut((0, n), (n, m)).copy_from(&self.jac.transpose());
        a.view_mut((n, 0), (m, n)).copy_from(&self.jac);
        let mut b = DVector::zeros(n + m);
        b.rows_mut(0, n).copy_from(&self.forces);
        b.rows_mut(n, m).copy_from(&g);
        // The iteration matrix's sparse pattern holds the mass's and the
        // Jacobian's: factor there first, densely only where a pivot fails.
        let mut x = DVector::zeros(n + m);
        let symbolic = self.symbolic.as_ref().ok_or_else(unprepared)?;
        let mut factors = Factors::new(symbolic, &a, SparseLu::default()).ok_or_else(singular)?;
        let mut solved = factors.solve(symbolic, &b, &mut x);
        // The sparse factors do not pivot: keep their answer only where it
        // solves the system to round-off (dense factors already pivoted).
        if let Factors::Sparse(_) = factors {
            let residual = (&a * &x - &b).amax();
            let scale = a.amax() * x.amax() + b.amax();
            if !(solved && residual.is_finite() && residual <= INITIAL_RESIDUAL * scale) {
                factors = Factors::dense(&a).ok_or_else(singular)?;
                solved = factors.solve(symbolic, &b, &mut x);
            }
        }
        if !solved {
            return Err(singular());
        }
        self.acc.copy_from(&x.rows(0, n));
        self.lambda.copy_from(&x.rows(n, m));
        self.a.copy_from(&self.acc);
        self.previous_acc.copy_from(&self.acc);
        Ok(())
    }

    fn record_powers(&mut self) {
        self.system.actuator_vector(&self.q, &mut self.act_vec);
        let force = self
            .system
            .actuator_force(self.time, self.settings.drive_hz);
        self.last_actuator_power = force * self.act_vec.dot(&self.v);
        self.last_dissipated_power = self.system.dissipated_power(&self.q, &self.v);
    }

    /// Factors the scaled iteration matrix
    /// [M + (γ'/β') C + K_t/β', Φ_qᵀ; Φ_q, 0] at (q, λ) and the beam
    /// connectors' axial forces `axial` (N).
    fn factor(
        &mut self,
        q: &DVector<f64>,
        lambda: &DVector<f64>,
        axial: &[f64],
        beta_p: f64,
        gamma_p: f64,
    ) -> Result<()> {
        self.assemble_newton(q, lambda, axial, beta_p, gamma_p);
        let sparse = match self.lu.take() {
            Some(Factors::Sparse(lu)) => lu,
            _ => SparseLu::default(),
        };
        let symbolic = self.symbolic.as_ref().ok_or_else(unprepared)?;
        let factors = Factors::new(symbolic, &self.newton, sparse).ok_or_else(|| {
            Error::Mechanism(
                "the iteration matrix is singular: the mechanism has reached a locked \
                 configuration"
                    .to_owned(),
            )
        })?;
        self.lu = Some(factors);
        Ok(())
    }

    /// The scaled iteration matrix [M + (γ'/β') C + K_t/β', Φ_qᵀ; Φ_q, 0],
    /// assembled into `self.newton`, with the beam connectors' axial forces
    /// condensed out (K_t from [`System::tangent_at_axial`]) and their
    /// elongation rows kept in `self.axial_rows`.
    fn assemble_newton(
        &mut self,
        q: &DVector<f64>,
        lambda: &DVector<f64>,
        axial: &[f64],
        beta_p: f64,
        gamma_p: f64,
    ) {
        let n = self.system.coordinates();
        let m = self.system.constraints();
        self.system.constraint_jacobian(q, &mut self.jac);
        equations(&self.system, &self.mirror).tangent_at_axial(
            q,
            lambda,
            axial,
            &mut self.axial_rows,
            &mut self.k_t,
            &mut self.c_t,
        );
        let damping = gamma_p / beta_p;
        let compliance = 1.0 / beta_p;
        if let Some(mirror) = &self.mirror {
            // Tᵀ (M + (γ'/β') C + K_t/β') T, the representatives' K_t and C
            // weighted by their orbits.
            self.newton.copy_from(&mirror.mass);
            mirror.add_reduced(&self.k_t, compliance, &mut self.newton);
            mirror.add_reduced(&self.c_t, damping, &mut self.newton);
            return;
        }
        let s = &mut self.newton;
        // K_t/β' + (γ'/β') C into the top left block, column by column over
        // contiguous slices (nalgebra's element iterators cost several times
        // more on a 60 × 60 matrix assembled at every refresh), with 1/β'
        // multiplied rather than divided (a division per entry cost more
        // than the rest of the assembly).
        if n > 0 {
            let stiffness = self.k_t.as_slice().chunks_exact(n);
            let columns = s.as_mut_slice().chunks_exact_mut(n + m);
            for ((out, k), c) in columns
                .zip(stiffness)
                .zip(self.c_t.as_slice().chunks_exact(n))
            {
                for ((o, &k), &c) in out[..n].iter_mut().zip(k).zip(c) {
                    *o = k * compliance + c * damping;
                }
            }
        }
        self.system.add_mass(s, 1.0);
        s.view_mut((0, n), (n, m)).tr_copy_from(&self.jac);
        s.view_mut((n, 0), (m, n)).copy_from(&self.jac);
    }

    /// Advances one time step; after an error the state is the last
    /// converged (part of a) step's.
    pub fn step(&mut self) -> Result<()> {
        self.advance(self.settings.time_step, 0)
    }

    /// Advances by `h` (s). Modified Newton first; a step it cannot converge
    /// is solved again from the same state with the matrix refreshed every
    /// iteration (the stiff connectors' geometric stiffness changes fast),
    /// and failing that as two half steps, down to [`MAX_HALVINGS`] times.
    fn advance(&mut self, h: f64, halvings: u32) -> Result<()> {
        self.prepare()?;
        let n = self.system.coordinates();
        let mut next = std::mem::replace(&mut self.next, NextState::zeros(0, 0, 0));
        let solved = match self.solve_step(&mut next, h, false) {
            Ok(()) => Ok(()),
            Err(_) => self.solve_step(&mut next, h, true),
        };
        if solved.is_ok() {
            // Accept: the new state moves in, the old one becomes work space.
            std::mem::swap(&mut self.q, &mut next.q);
            std::mem::swap(&mut self.v, &mut next.v);
            std::mem::swap(&mut self.lambda, &mut next.lambda);
            std::mem::swap(&mut self.axial, &mut next.axial);
            std::mem::swap(&mut self.previous_acc, &mut self.acc);
            std::mem::swap(&mut self.acc, &mut next.acc);
            let c = (1.0 - self.alpha_f) / (1.0 - self.alpha_m);
            for i in 0..n {
                self.a[i] = next.a_known[i] + c * self.acc[i];
            }
            self.time += h;
            let (pa0, pd0) = (self.last_actuator_power, self.last_dissipated_power);
            self.record_powers();
            self.actuator_work += 0.5 * h * (pa0 + self.last_actuator_power);
            self.dissipated += 0.5 * h * (pd0 + self.last_dissipated_power);
        }
        self.next = next;
        match solved {
            Err(_) if halvings < MAX_HALVINGS => {
                self.lu = None;
                self.advance(0.5 * h, halvings + 1)?;
                self.advance(0.5 * h, halvings + 1)
            }
            other => other,
        }
    }

    /// Solves the step from the current state into `next` (q, v, q̈, λ at
    /// t + h, and the known part of a_{n+1}), leaving `self`'s state as it is.
    fn solve_step(&mut self, next: &mut NextState, h: f64, full: bool) -> Result<()> {
        let (am, af, g, b) = (self.alpha_m, self.alpha_f, self.gamma, self.beta);
        let n = self.system.coordinates();
        let m = self.system.constraints();
        // a_{n+1} = a_known + c q̈_{n+1}; predictor q̈_{n+1} = 2 q̈_n − q̈_{n−1}
        // (the solution does not depend on the predictor, only the number of
        // Newton iterations does).
        let c = (1.0 - af) / (1.0 - am);
        for i in 0..n {
            let a_known = (af * self.acc[i] - am * self.a[i]) / (1.0 - am);
            let acc = 2.0 * self.acc[i] - self.previous_acc[i];
            let a_pred = a_known + c * acc;
            next.a_known[i] = a_known;
            next.acc[i] = acc;
            next.q[i] = self.q[i] + h * self.v[i] + h * h * ((0.5 - b) * self.a[i] + b * a_pred);
            next.v[i] = self.v[i] + h * ((1.0 - g) * self.a[i] + g * a_pred);
        }
        next.lambda.copy_from(&self.lambda);
        next.axial.copy_from_slice(&self.axial);
        let (q, v, acc, lambda, axial) = (
            &mut next.q,
            &mut next.v,
            &mut next.acc,
            &mut next.lambda,
            &mut next.axial,
        );
        let beta_p = (1.0 - am) / (h * h * b * (1.0 - af));
        let gamma_p = g / (h * b);
        let t_next = self.time + h;
        if full || self.lu.is_none() || self.last_iterations > REFACTOR_AFTER {
            self.factor(q, lambda, axial, beta_p, gamma_p)?;
        }
        let mut previous_size = f64::INFINITY;
        // Whether the last increment was solved with the present factors.
        let mut same_matrix = false;
        for iterations in 1..=MAX_ITERATIONS {
            // r = M q̈ + Φ_qᵀ λ − Q with the beam connectors' axial forces N
            // as they stand, and their equations (EA/L₀) e(q) − N = 0
            // condensed in along the factored matrix's elongation rows g:
            // r + gᵀ((EA/L₀) e − N), scaled by 1/β'. With the rows at q this
            // is the displacement form's residual (N enters r linearly);
            // with the rows frozen the iteration still ends on the
            // displacement form's solution, since the mismatch vanishes
            // there. It differs in taking the geometric stiffness from N.
            equations(&self.system, &self.mirror).residual_parts(
                q,
                v,
                lambda,
                t_next,
                self.settings.drive_hz,
                Some(GivenAxial {
                    forces: axial,
                    mismatch: &mut self.mismatch,
                }),
                &mut self.forces,
                &mut self.phi,
            );
            for (row, &mismatch) in self.axial_rows.iter().zip(&self.mismatch) {
                row.add_to(-mismatch * row.weight(), self.forces.as_mut_slice());
            }
            let scale = -1.0 / beta_p;
            if let Some(mirror) = &self.mirror {
                // Tᵀ (M q̈ − Q) with q̈ = T z̈.
                for (z, &c) in self.reduced_acc.iter_mut().zip(&mirror.sources) {
                    *z = acc[c];
                }
                self.reduced_mass_acc
                    .gemv(1.0, &mirror.mass, &self.reduced_acc, 0.0);
                mirror.reduce(self.forces.as_slice(), self.rhs.as_mut_slice());
                for (r, &ma) in self.rhs.iter_mut().zip(&self.reduced_mass_acc) {
                    *r = (ma - *r) * scale;
                }
            } else {
                self.system.mass_times(acc, &mut self.mass_acc);
                for i in 0..n {
                    self.rhs[i] = (self.mass_acc[i] - self.forces[i]) * scale;
                }
                for i in 0..m {
                    self.rhs[n + i] = -self.phi[i];
                }
            }
            let solved = match (&mut self.lu, &self.symbolic) {
                (Some(factors), Some(symbolic)) => {
                    factors.solve(symbolic, &self.rhs, &mut self.delta)
                }
                _ => false,
            };
            if !solved {
                return Err(Error::Solver("Newton step failed".to_owned()));
            }
            if !self.delta.iter().all(|d| d.is_finite()) {
                return Err(Error::Solver(format!(
                    "non-finite Newton step at t = {t_next:.6} s"
                )));
            }
            match &self.mirror {
                Some(mirror) => mirror.expand(self.delta.as_slice(), self.delta_q.as_mut_slice()),
                None => self.delta_q.copy_from(&self.delta.rows(0, n)),
            }
            let dq = &self.delta_q;
            // ΔN = (EA/L₀)(g Δq) + (EA/L₀) e − N; the elongations' mismatch
            // (m) is held to the increments' tolerance.
            let mut stretch = 0.0_f64;
            for ((n_k, row), &mismatch) in
                axial.iter_mut().zip(&self.axial_rows).zip(&self.mismatch)
            {
                *n_k += mismatch + row.stiffness() * row.dot(dq.as_slice());
                stretch = stretch.max((mismatch / row.stiffness()).abs());
            }
            *q += dq;
            v.axpy(gamma_p, dq, 1.0);
            acc.axpy(beta_p, dq, 1.0);
            if m > 0 {
                lambda.axpy(beta_p, &self.delta.rows(n, m), 1.0);
            }
            let size = dq.amax();
            // The error left after this increment, from the contraction
            // rate θ of the last two under the same matrix: θ/(1 − θ) |Δq|
            // (Hairer & Wanner, Solving ODEs II, §IV.8); the increment
            // itself at the first and after a refresh.
            let rate = size / previous_size;
            let remaining = if same_matrix && rate < 1.0 {
                size * rate / (1.0 - rate)
            } else {
                size
            };
            if remaining < INCREMENT_TOLERANCE
                && stretch < INCREMENT_TOLERANCE
                && self.phi.amax() < CONSTRAINT_TOLERANCE
            {
                self.last_iterations = iterations;
                return Ok(());
            }
            if !full && size > previous_size {
                // A growing increment with an old matrix: start again from
                // the predictor with full Newton rather than follow it.
                return Err(Error::Solver("modified Newton diverged".to_owned()));
            }
            same_matrix = !(full || size > SLOW_CONTRACTION * previous_size);
            if !same_matrix {
                // Slow convergence with an old matrix: refresh it.
                self.factor(q, lambda, axial, beta_p, gamma_p)?;
            }
            previous_size = size;
        }
        Err(Error::Solver(format!(
            "Newton did not converge at t = {t_next:.6} s (time step {h:.3e} s too large?)"
        )))
    }

    /// Steps until `end_time` (s), recording a sample after every step
    /// (and one at the start when at t = 0).
    pub fn run(&mut self, end_time: f64) -> Result<Vec<TransientSample>> {
        let mut samples = Vec::new();
        if self.time == 0.0 {
            samples.push(self.sample());
        }
        while self.time < end_time - 0.5 * self.settings.time_step {
            self.step()?;
            samples.push(self.sample());
        }
        Ok(samples)
    }

    /// The current instant.
    pub fn sample(&self) -> TransientSample {
        let mut phi = DVector::zeros(self.system.constraints());
        self.system.constraint_values(&self.q, &mut phi);
        TransientSample {
            time: self.time,
            wing_root_rotation: self.system.wing_root_rotation(&self.q, 0),
            stroke: self.system.stroke(&self.q),
            force: self
                .system
                .actuator_force(self.time, self.settings.drive_hz),
            energy: self.energy(),
            constraint_violation: phi.amax(),
        }
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The time step, s.
    pub fn time_step(&self) -> f64 {
        self.settings.time_step
    }

    /// The drive frequency, Hz.
    pub fn drive_hz(&self) -> f64 {
        self.settings.drive_hz
    }

    /// Current configuration q (m, rad).
    pub fn configuration(&self) -> &DVector<f64> {
        &self.q
    }

    /// How many coordinates Newton's iteration solves for where the run
    /// uses the mechanism's mirror symmetry (one body of each set of mirror
    /// images, less those the symmetry holds at rest); `None` where it
    /// integrates every body. Prepares a run not yet stepped.
    pub fn mirror_coordinates(&mut self) -> Result<Option<usize>> {
        self.prepare()?;
        Ok(self.mirror.as_ref().map(Mirror::size))
    }

    /// The assembled equations.
    pub fn system(&self) -> &System {
        &self.system
    }

    /// Kinetic plus potential energy, J.
    pub fn energy(&self) -> f64 {
        // The representatives' potential energy, weighted by their orbits
        // (gravity's on every body), is the whole system's on a symmetric
        // motion.
        let elastic = equations(&self.system, &self.mirror).potential_energy(&self.q);
        self.system.kinetic_energy(&self.v) + elastic
    }

    /// Work done by the actuator since the start, J (trapezoidal rule on
    /// F ṡ over the steps).
    pub fn actuator_work(&self) -> f64 {
        self.actuator_work
    }

    /// Energy dissipated by the dampers since the start, J (trapezoidal rule
    /// on q̇ᵀ C q̇ over the steps).
    pub fn dissipated_energy(&self) -> f64 {
        self.dissipated
    }
}

/// Factors of the iteration matrix: on the sparsity pattern, or dense with
/// partial pivoting where a pattern pivot is too small.
enum Factors {
    Sparse(SparseLu),
    Dense(nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>),
}

impl Factors {
    /// `a` factored in the pattern `sym` without pivoting (in `sparse`'s
    /// buffers), or densely with partial pivoting where a sparse pivot
    /// fails; `None` where `a` is singular.
    fn new(sym: &Symbolic, a: &DMatrix<f64>, mut sparse: SparseLu) -> Option<Factors> {
        if sparse.factor(sym, a) {
            Some(Factors::Sparse(sparse))
        } else {
            Factors::dense(a)
        }
    }

    /// `a` factored densely with partial pivoting; `None` where singular.
    fn dense(a: &DMatrix<f64>) -> Option<Factors> {
        let lu = a.clone().lu();
        lu.is_invertible().then_some(Factors::Dense(lu))
    }

    /// Solves A x = `b` into `x`; `false` where the solve fails.
    fn solve(&mut self, sym: &Symbolic, b: &DVector<f64>, x: &mut DVector<f64>) -> bool {
        match self {
            Factors::Sparse(lu) => {
                lu.solve(sym, b, x);
                true
            }
            Factors::Dense(lu) => {
                x.copy_from(b);
                lu.solve_mut(x)
            }
        }
    }
}

/// The sparsity pattern of the iteration matrix and its elimination order,
/// from the matrix at a generic configuration (every body turned a little,
/// every multiplier nonzero) so that no structural nonzero is zero by
/// accident.
fn newton_pattern(system: &System, mirror: Option<&Mirror>) -> Result<Symbolic> {
    let n = system.coordinates();
    let m = system.constraints();
    let mut q = system.rest().clone();
    for i in 0..n {
        q[i] += if i % 3 == 2 { 0.1 } else { 1e-4 } * (1.0 + (i as f64 * 0.77).sin());
    }
    let lambda = DVector::from_fn(m, |i, _| 1.0 + 0.1 * i as f64);
    let mut jac = DMatrix::zeros(m, n);
    let mut k = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    system.constraint_jacobian(&q, &mut jac);
    system.tangent(&q, &lambda, &mut k, &mut c);
    let mut s = DMatrix::zeros(n + m, n + m);
    let mass = system.mass_matrix();
    for i in 0..n {
        for j in 0..n {
            s[(i, j)] = k[(i, j)].abs()
                + c[(i, j)].abs()
                + mass[(i, j)].abs()
                + if i == j { 1.0 } else { 0.0 };
        }
    }
    s.view_mut((0, n), (n, m)).copy_from(&jac.transpose());
    s.view_mut((n, 0), (m, n)).copy_from(&jac);
    let bad = || Error::Solver("bad elimination order".to_owned());
    match mirror {
        // The reduced matrix's pattern: Tᵀ |S| |T|, so that nothing
        // cancels, in the order of the representatives' bodies.
        Some(mirror) => {
            let r = mirror.size();
            let mut reduced = DMatrix::zeros(r, r);
            for (a, ca) in mirror.coordinates.iter().enumerate() {
                for (b, cb) in mirror.coordinates.iter().enumerate() {
                    if let (Some((i, _)), Some((j, _))) = (ca, cb) {
                        reduced[(*i, *j)] += s[(a, b)].abs();
                    }
                }
            }
            let order: Vec<usize> = (0..r).collect();
            Symbolic::new(&reduced, &order).ok_or_else(bad)
        }
        None => Symbolic::new(&s, &system.newton_order()).ok_or_else(bad),
    }
}

/// The error of a solve asked for before [`Transient::prepare`] (which every
/// caller runs first).
fn unprepared() -> Error {
    Error::Solver("the transient was not prepared".to_owned())
}

/// The equations Newton's iteration evaluates: the representatives' where
/// the run uses the mechanism's mirror symmetry.
fn equations<'a>(system: &'a System, mirror: &'a Option<Mirror>) -> &'a System {
    mirror.as_ref().map_or(system, |mirror| &mirror.system)
}

/// Gauss–Newton projection of q onto Φ(q) = 0 along Φ_qᵀ.
fn project(system: &System, mut q: DVector<f64>) -> Result<DVector<f64>> {
    let m = system.constraints();
    let n = system.coordinates();
    let mut phi = DVector::zeros(m);
    let mut jac = DMatrix::zeros(m, n);
    for _ in 0..50 {
        system.constraint_values(&q, &mut phi);
        if phi.amax() < CONSTRAINT_TOLERANCE {
            return Ok(q);
        }
        system.constraint_jacobian(&q, &mut jac);
        let normal = &jac * jac.transpose();
        let y = normal.lu().solve(&phi).ok_or_else(|| {
            Error::Mechanism("cannot assemble the initial configuration".to_owned())
        })?;
        q -= jac.tr_mul(&y);
    }
    Err(Error::Mechanism(
        "the initial configuration cannot be assembled".to_owned(),
    ))
}
