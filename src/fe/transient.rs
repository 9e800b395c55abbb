//! Nonlinear transient of a beam frame: HHT-α (Hilber, Hughes & Taylor
//! 1977; docs/model.md §7) on the co-rotational beams, Newton's method in each
//! step.
//!
//! M a_{n+1} + C [(1+α) v_{n+1} − α v_n] + (1+α) f_int(u_{n+1}) − α f_int(u_n)
//! = (1+α) f_ext(t_{n+1}) − α f_ext(t_n), with Newmark's
//! u_{n+1} = u_n + h v_n + h² [(½ − β) a_n + β a_{n+1}],
//! v_{n+1} = v_n + h [(1 − γ) a_n + γ a_{n+1}], α ∈ [−⅓, 0], γ = ½ − α,
//! β = (1 − α)²/4. The mass is lumped (frame-invariant: no gyroscopic
//! terms at large rotation), the damping viscous on single degrees of
//! freedom, the external force F₀ sin 2πft either a dead pattern or an
//! actuator's pair along the line between its two nodes ([`FeLoad`]).
//! Newton converges on the displacement increment (the axially stiff beams
//! make force residuals meaningless near round-off) and reuses its factors
//! across steps until convergence slows.

use std::sync::Arc;

use nalgebra::DVector;

use super::{Factor, Frame, Sparsity};
use crate::design::DriveSignal;
use crate::error::{Error, Result};

/// A frame's dynamics.
#[derive(Debug, Clone)]
pub struct FeDynamics {
    /// The beams.
    pub frame: Frame,
    /// Diagonal mass (kg, kg m²) per degree of freedom.
    pub mass: DVector<f64>,
    /// Viscous dampers: (degree of freedom, N s/m or N m s/rad).
    pub dampers: Vec<(usize, f64)>,
    /// Quadratic drag −κ |v| v on a node's translation: (node, κ in
    /// N s²/m²).
    pub drag: Vec<(usize, f64)>,
    /// Linear springs to the ground on single degrees of freedom (a test
    /// rig's): (degree of freedom, N/m).
    pub springs: Vec<(usize, f64)>,
    /// How the external force of amplitude F₀ acts.
    pub load: FeLoad,
    /// Force amplitude F₀, N.
    pub force_amplitude: f64,
    /// The force's waveform: F(t) = F₀ s(2π f t).
    pub signal: DriveSignal,
    /// Drive frequency, Hz.
    pub drive_hz: f64,
    /// Degrees of freedom held at zero.
    pub fixed: Vec<usize>,
}

/// Newton stops when the largest increment is below this share of the
/// frame's size (m) or this many radians.
const INCREMENT_TOLERANCE: f64 = 1e-9;
/// Newton iterations before a step gives up.
const MAX_ITERATIONS: usize = 40;
/// A step that needed more iterations than this refreshes the factors.
const REFACTOR_AFTER: usize = 4;
/// Largest ratio of successive increments before the factors are refreshed.
const SLOW_CONTRACTION: f64 = 0.25;
/// Largest rotation of a node in one Newton iteration, rad: a longer
/// increment is shortened to it (a thin flexure bent hard by a strut
/// otherwise overshoots by whole radians and Newton wanders).
const MAX_ROTATION_INCREMENT: f64 = 0.2;
/// Largest change of a beam's local end rotation in one step, rad: a
/// larger one is a node whipped round within the step (or through ±π, where
/// the co-rotational angle wraps and the strain energy in between goes
/// unseen), so the step is refused and halved.
const MAX_LOCAL_TURN: f64 = 0.5;
/// Times a failed step is halved, each half retried, before the step fails
/// (down to 1/64 of the step).
const MAX_HALVINGS: u32 = 6;

/// Where the external force F₀ s(2πft) acts.
#[derive(Debug, Clone)]
pub enum FeLoad {
    /// On every degree of freedom by this pattern (N per N, N m per N),
    /// keeping its direction (a dead load).
    Dead(DVector<f64>),
    /// On the two nodes, equal and opposite along the current line between
    /// them, pushing them apart for a positive force: an actuator between
    /// the nodes, whose force is internal, so that it neither turns nor
    /// pushes the free structure as a whole. Its load stiffness is left out
    /// of Newton's iteration matrix (the force is small beside the beams').
    Pair([usize; 2]),
}

/// The frame's internal forces at displacements `u` plus the springs'
/// k u (N, N m).
fn internal_forces(dynamics: &FeDynamics, u: &DVector<f64>) -> DVector<f64> {
    let mut f = dynamics.frame.internal_forces(u);
    for &(d, k) in &dynamics.springs {
        if d < u.len() {
            f[d] += k * u[d];
        }
    }
    f
}

/// A running transient.
pub struct FeTransient {
    dynamics: FeDynamics,
    alpha: f64,
    gamma: f64,
    beta: f64,
    /// Time step, s.
    h: f64,
    time: f64,
    u: DVector<f64>,
    v: DVector<f64>,
    a: DVector<f64>,
    f_int: DVector<f64>,
    damping: DVector<f64>,
    /// Work of the external force since the start, J: over each step, its
    /// displacement increment times the mean of the force at the step's
    /// two ends.
    actuator_work: f64,
    /// Energy the dampers have dissipated since the start, J: over each
    /// step, its displacement increment times the mean damping force.
    dissipated: f64,
    free: Vec<bool>,
    length_scale: f64,
    sparsity: Arc<Sparsity>,
    /// The factored iteration matrix and the step it was built for, s.
    factors: Option<(Factor, f64)>,
    last_iterations: usize,
}

impl FeTransient {
    /// Starts from rest at t = 0 with HHT's `alpha` (in [−⅓, 0]; 0 is the
    /// energy-conserving trapezoidal rule) and time step `h` (s).
    pub fn from_rest(dynamics: FeDynamics, alpha: f64, h: f64) -> Result<FeTransient> {
        let n = dynamics.frame.dof();
        Self::new(dynamics, alpha, h, DVector::zeros(n), DVector::zeros(n))
    }

    /// Starts at displacements `u` (m, rad) and velocities `v` at t = 0.
    pub fn new(
        dynamics: FeDynamics,
        alpha: f64,
        h: f64,
        u: DVector<f64>,
        v: DVector<f64>,
    ) -> Result<FeTransient> {
        if !(-1.0 / 3.0..=0.0).contains(&alpha) {
            return Err(Error::invalid("alpha", alpha, "must be in [-1/3, 0]"));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(Error::invalid(
                "time_step",
                h,
                "must be a positive number of seconds",
            ));
        }
        let n = dynamics.frame.dof();
        if dynamics.mass.len() != n
            || matches!(&dynamics.load, FeLoad::Dead(p) if p.len() != n)
            || matches!(dynamics.load, FeLoad::Pair([a, b]) if a == b || 3 * a.max(b) + 2 >= n)
            || u.len() != n
            || v.len() != n
        {
            return Err(Error::Solver("FE transient: sizes disagree".to_owned()));
        }
        if dynamics.mass.iter().any(|m| !(m.is_finite() && *m > 0.0)) {
            return Err(Error::Solver(
                "FE transient: every degree of freedom needs mass".to_owned(),
            ));
        }
        let mut free = vec![true; n];
        for &d in &dynamics.fixed {
            if let Some(f) = free.get_mut(d) {
                *f = false;
            }
        }
        let mut damping = DVector::zeros(n);
        for &(d, c) in &dynamics.dampers {
            if d < n {
                damping[d] += c;
            }
        }
        let length_scale = dynamics
            .frame
            .nodes
            .iter()
            .flat_map(|p| p.iter())
            .fold(0.0f64, |a, b| a.max(b.abs()))
            .max(1e-3);
        let f_int = internal_forces(&dynamics, &u);
        let sparsity = Sparsity::of(&dynamics.frame)?;
        let mut t = FeTransient {
            alpha,
            gamma: 0.5 - alpha,
            beta: 0.25 * (1.0 - alpha).powi(2),
            h,
            time: 0.0,
            a: DVector::zeros(n),
            f_int,
            damping,
            actuator_work: 0.0,
            dissipated: 0.0,
            free,
            length_scale,
            sparsity,
            factors: None,
            last_iterations: 0,
            dynamics,
            u,
            v,
        };
        // Consistent initial acceleration: M a = f_ext − C v − f_int.
        let f = t.external(0.0, &t.u);
        let f_d = t.damping_forces(&t.v);
        for i in 0..n {
            t.a[i] = if t.free[i] {
                (f[i] - f_d[i] - t.f_int[i]) / t.dynamics.mass[i]
            } else {
                0.0
            };
        }
        Ok(t)
    }

    /// The dampers' forces at velocities `v`: c v on each viscous degree of
    /// freedom plus κ |v| v on each node with quadratic drag (N; they act
    /// against the motion).
    fn damping_forces(&self, v: &DVector<f64>) -> DVector<f64> {
        let mut f = self.damping.component_mul(v);
        for &(node, kappa) in &self.dynamics.drag {
            let (x, y) = (3 * node, 3 * node + 1);
            if y < v.len() {
                let speed = v[x].hypot(v[y]);
                f[x] += kappa * speed * v[x];
                f[y] += kappa * speed * v[y];
            }
        }
        f
    }

    /// The external force at `time` (s) on the frame displaced by `u`.
    fn external(&self, time: f64, u: &DVector<f64>) -> DVector<f64> {
        let d = &self.dynamics;
        let force = d.force_amplitude
            * d.signal
                .unit_force(2.0 * std::f64::consts::PI * d.drive_hz * time);
        match &d.load {
            FeLoad::Dead(pattern) => pattern * force,
            &FeLoad::Pair([a, b]) => {
                let nodes = &d.frame.nodes;
                let dx = nodes[a][0] + u[3 * a] - nodes[b][0] - u[3 * b];
                let dy = nodes[a][1] + u[3 * a + 1] - nodes[b][1] - u[3 * b + 1];
                let length = dx.hypot(dy);
                let mut f = DVector::zeros(u.len());
                if length > 0.0 {
                    let (ex, ey) = (force * dx / length, force * dy / length);
                    f[3 * a] = ex;
                    f[3 * a + 1] = ey;
                    f[3 * b] = -ex;
                    f[3 * b + 1] = -ey;
                }
                f
            }
        }
    }

    /// Factors J = M/(βh²) + (1+α) γ/(βh) C + (1+α) K_t(u) for the step
    /// `h`, fixed degrees of freedom replaced by identity rows. J is
    /// positive definite unless the tangent has lost more stiffness than the
    /// inertia term supplies (a thin flexure buckling within the step); the
    /// L D Lᵀ factors take it either way.
    fn factor(&mut self, u: &DVector<f64>, h: f64) -> Result<()> {
        let (_, k) = self.dynamics.frame.internal(u, &self.sparsity);
        let (b, g, al) = (self.beta, self.gamma, self.alpha);
        let mut j = k.scaled(1.0 + al);
        for &(d, k) in &self.dynamics.springs {
            if d < u.len() {
                j.add_diagonal(d, (1.0 + al) * k);
            }
        }
        for (d, (&m, &c)) in self
            .dynamics
            .mass
            .iter()
            .zip(self.damping.iter())
            .enumerate()
        {
            j.add_diagonal(d, m / (b * h * h) + (1.0 + al) * g / (b * h) * c);
        }
        // A quadratic damper's tangent κ (|v| I + v vᵀ/|v|), by its trace's
        // share on each translation at the step's start.
        for &(node, kappa) in &self.dynamics.drag {
            let (x, y) = (3 * node, 3 * node + 1);
            if y < self.v.len() {
                let c = 1.5 * kappa * self.v[x].hypot(self.v[y]);
                j.add_diagonal(x, (1.0 + al) * g / (b * h) * c);
                j.add_diagonal(y, (1.0 + al) * g / (b * h) * c);
            }
        }
        let held: Vec<bool> = self.free.iter().map(|f| !f).collect();
        j.hold(&held, 1.0);
        let factor = j.factor().map_err(|e| {
            e.in_context(format!(
                "FE transient, step from t = {:.6} s to {:.6} s",
                self.time,
                self.time + h
            ))
        })?;
        self.factors = Some((factor, h));
        Ok(())
    }

    /// Advances one time step. Where Newton fails (a thin flexure bent hard
    /// by a strut's load, say) the step is retried in halves; after an error
    /// the state is the last step's.
    pub fn step(&mut self) -> Result<()> {
        // A failed attempt leaves the state as it was: only the halves,
        // which may fail after one of them succeeded, need it kept.
        if self.advance(self.h).is_ok() {
            return Ok(());
        }
        let saved = (
            self.u.clone(),
            self.v.clone(),
            self.a.clone(),
            self.f_int.clone(),
            self.time,
            self.actuator_work,
            self.dissipated,
        );
        let result = self.advance_in_halves(self.h, 1);
        if result.is_err() {
            (
                self.u,
                self.v,
                self.a,
                self.f_int,
                self.time,
                self.actuator_work,
                self.dissipated,
            ) = saved;
        }
        result
    }

    /// Advances by `h` s, or where Newton fails by two halves of it, each
    /// halved again where it fails, [`MAX_HALVINGS`] deep.
    fn advance_halving(&mut self, h: f64, depth: u32) -> Result<()> {
        match self.advance(h) {
            Ok(()) => Ok(()),
            Err(_) if depth < MAX_HALVINGS => self.advance_in_halves(h, depth + 1),
            Err(e) => Err(e),
        }
    }

    /// Advances by `h` s as two halves, at halving depth `depth`.
    fn advance_in_halves(&mut self, h: f64, depth: u32) -> Result<()> {
        let target = self.time + h;
        self.advance_halving(0.5 * h, depth)?;
        self.advance_halving(target - self.time, depth)
    }

    /// Newmark's acceleration and velocity at the end of a step of `h` s
    /// that ends at displacements `u`: a = (u − u_n − h v_n)/(βh²) −
    /// (½ − β)/β a_n (0 on held degrees of freedom), v = v_n + h [(1 − γ) a_n
    /// + γ a].
    fn newmark(&self, u: &DVector<f64>, h: f64) -> (DVector<f64>, DVector<f64>) {
        let (b, g) = (self.beta, self.gamma);
        let a = DVector::from_fn(u.len(), |i, _| {
            if self.free[i] {
                (u[i] - self.u[i] - h * self.v[i]) / (b * h * h) - (0.5 - b) / b * self.a[i]
            } else {
                0.0
            }
        });
        let v = &self.v + (&self.a * (1.0 - g) + &a * g) * h;
        (a, v)
    }

    /// Advances by `h` s.
    fn advance(&mut self, h: f64) -> Result<()> {
        let n = self.u.len();
        let al = self.alpha;
        let t1 = self.time + h;
        let external_old = self.external(self.time, &self.u);
        let f_old = &external_old * al;
        // Predictor: the step at constant acceleration.
        let mut u = &self.u + &self.v * h + &self.a * (0.5 * h * h);
        // Factors for a step within a millionth of this one will do: the
        // second half of a halved step differs from the first by round-off.
        let stale = !matches!(&self.factors, Some((_, step)) if (step - h).abs() <= 1e-6 * h);
        if stale || self.last_iterations > REFACTOR_AFTER {
            self.factor(&u, h)?;
        }
        let f_d_old = self.damping_forces(&self.v);
        let mut previous = f64::INFINITY;
        for iteration in 1..=MAX_ITERATIONS {
            let f_int = internal_forces(&self.dynamics, &u);
            let f_alpha = self.external(t1, &u) * (1.0 + al) - &f_old;
            let (a, v) = self.newmark(&u, h);
            let f_d = self.damping_forces(&v);
            let mut r = DVector::zeros(n);
            for i in 0..n {
                if !self.free[i] {
                    continue;
                }
                r[i] = -(self.dynamics.mass[i] * a[i] + (1.0 + al) * f_d[i] - al * f_d_old[i]
                    + (1.0 + al) * f_int[i]
                    - al * self.f_int[i]
                    - f_alpha[i]);
            }
            let du = match &self.factors {
                Some((factors, _)) => factors.solve_vector(&r),
                None => return Err(Error::Solver("FE transient: no factors".to_owned())),
            };
            if !du.iter().all(|x| x.is_finite()) {
                return Err(Error::Solver(format!(
                    "FE transient: non-finite Newton step at t = {t1:.6} s"
                )));
            }
            let turn = (0..n / 3).map(|i| du[3 * i + 2].abs()).fold(0.0, f64::max);
            if turn > MAX_ROTATION_INCREMENT {
                u += &du * (MAX_ROTATION_INCREMENT / turn);
            } else {
                u += &du;
            }
            let size = (0..n)
                .map(|i| {
                    let scale = if i % 3 == 2 { 1.0 } else { self.length_scale };
                    du[i].abs() / scale
                })
                .fold(0.0, f64::max);
            if size < INCREMENT_TOLERANCE {
                let turn = self.dynamics.frame.largest_local_turn(&self.u, &u);
                if turn > MAX_LOCAL_TURN {
                    return Err(Error::Solver(format!(
                        "FE transient: a beam end turned {turn:.2} rad within the step to \
                         t = {t1:.6} s (a thin flexure whipping round)"
                    )));
                }
                let (a_new, v_new) = self.newmark(&u, h);
                // The step's work terms on its displacement increment, each
                // force the mean of its values at the step's two ends.
                let du = &u - &self.u;
                let external_new = self.external(t1, &u);
                self.actuator_work += 0.5 * du.dot(&(&external_old + &external_new));
                self.dissipated += 0.5 * du.dot(&(&f_d_old + self.damping_forces(&v_new)));
                self.f_int = internal_forces(&self.dynamics, &u);
                self.u = u;
                self.v = v_new;
                self.a = a_new;
                self.time = t1;
                self.last_iterations = iteration;
                return Ok(());
            }
            if size > SLOW_CONTRACTION * previous {
                self.factor(&u, h)?;
            }
            previous = size;
        }
        Err(Error::Solver(format!(
            "FE transient: Newton did not converge at t = {t1:.6} s"
        )))
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Current displacements (m, rad).
    pub fn displacements(&self) -> &DVector<f64> {
        &self.u
    }

    /// Work of the external force since the start, J (over each step, the
    /// displacement increment times the mean of the force at its ends).
    ///
    /// With the trapezoidal rule (α = 0) the equilibria at a step's two ends,
    /// averaged and multiplied by its displacement increment, give
    /// ΔT + Δu·(f_int,n + f_int,n+1)/2 + ΔD = ΔW exactly, so that kinetic
    /// plus strain energy plus [`FeTransient::dissipated_energy`] equals
    /// this work up to the trapezoid's error on the strain energy; HHT's
    /// α < 0 dissipates a little more on top.
    pub fn actuator_work(&self) -> f64 {
        self.actuator_work
    }

    /// Energy the viscous dampers have dissipated since the start, J (over
    /// each step, the displacement increment times the mean damping force).
    pub fn dissipated_energy(&self) -> f64 {
        self.dissipated
    }

    /// Kinetic plus strain energy, J.
    pub fn energy(&self) -> f64 {
        let kinetic: f64 = self
            .v
            .iter()
            .zip(self.dynamics.mass.iter())
            .map(|(v, m)| 0.5 * m * v * v)
            .sum();
        let springs: f64 = self
            .dynamics
            .springs
            .iter()
            .filter_map(|&(d, k)| self.u.get(d).map(|u| 0.5 * k * u * u))
            .sum();
        kinetic + self.dynamics.frame.strain_energy(&self.u) + springs
    }
}
