//! What a designer asks of a design: its flapping mode, its resonance, its
//! start-up and its energy balance. Each function takes a [`Design`] (or its
//! [`Mechanism`]) and returns plain data.

mod aero;
mod checks;
mod energy;
mod fe;
mod map;
mod response;
mod sensitivity;
mod start_up;
mod tolerance;
mod tune;

pub use aero::{LiftAndPower, WingAerodynamics, lift_and_power, lift_and_power_in};
pub use checks::{
    BUCKLING_MARGIN, Bound, CLAMPED_PINNED_LENGTH_FACTOR, CLEARANCE_CAUTION, Check, CheckSettings,
    DEFAULT_MASS_TARGET, DesignChecks, LEVER_CAUTION, Part, RING_ENERGY_SHARE, RING_STROKE_CAUTION,
    RING_STROKE_LIMIT, Rule, STRESS_CAUTION, SteadyCycle, Verdict, clamped_pinned_buckling_load,
    design_checks, probe_scale, ring_bending_stress, ring_energy_share, segment_distance,
    steady_cycle, steady_stresses_within_allowed,
};
pub use energy::{EnergyBalance, energy_balance};
pub use fe::{
    FE_MODES, FE_START_UP_ALPHA, FE_STEPS_PER_PERIOD, FeModalAnalysis, FeMode, FeSnapshot,
    FeStartUp, fe_frequency_response, fe_modal_analysis, fe_start_up,
};
pub use map::{Axis, DesignMap, MAX_CELLS, MapCell, MapQuantity, design_map, map_cell};
pub use response::{
    FrequencyResponse, Peak, ResponsePoint, ellipse_semi_major_axis, frequency_response,
    response_at, response_point, sweep,
};
pub use sensitivity::{
    Quantities, RELATIVE_STEP, Sensitivity, SensitivityStudy, StudyModel, parameter_sensitivity,
    quantities, rank, sensitivity,
};
pub use start_up::{PrbStartUp, Progress, StartUp, StartUpSample};
pub use tolerance::{
    Distribution, FrequencyStatistics, HISTOGRAM_BINS, MAX_SAMPLES, Sample, Tolerance,
    ToleranceStudy, default_tolerances, expand, parse_tolerances, tolerance_sample,
    tolerance_study,
};
pub use tune::{TUNE_TOLERANCE_HZ, Tuning, tune};

use nalgebra::DVector;
use num_complex::Complex64;
use serde::Serialize;

use crate::design::Design;
use crate::error::{Error, Result};
use crate::mechanism::Mechanism;
use crate::modes::ModeKind;
use crate::prb::{
    LinearModel, ModalAnalysis, Transient, TransientSettings, flapping_frequency_hz,
    flapping_frequency_hz_by_inverse_iteration, harmonic_solution, modal_analysis,
    modal_harmonic_solution,
};

/// Duration of the start-up the app shows and the command line runs by
/// default, s (the paper's Fig. 9).
pub const START_UP_SECONDS: f64 = 0.5;

/// Steps per drive period of the start-up transient.
pub const TRANSIENT_STEPS_PER_PERIOD: u32 = 48;

/// Points of the frequency response computed by [`analyze`].
pub const SWEEP_POINTS: usize = 300;

/// The linear analyses of a design, re-run on every change.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Analysis {
    /// Eigenmodes.
    pub modal: ModalAnalysis,
    /// The drive frequency used: the design's, or the flapping frequency, Hz.
    pub drive_hz: f64,
    /// Frequency response from half to one and a half times the flapping
    /// frequency.
    pub response: FrequencyResponse,
}

/// The mechanism, its linearisation, modes and drive frequency.
pub struct Linearised {
    /// The mechanism.
    pub mechanism: Mechanism,
    /// Its linearisation about rest.
    pub linear: LinearModel,
    /// Its modes.
    pub modal: ModalAnalysis,
    /// Where a damper is quadratic (the quasi-steady drag), the viscous
    /// coefficients of the equivalent linearisation at the drive frequency
    /// that `linear`'s damping holds, N s/m per damper.
    pub equivalent_damping: Option<Vec<f64>>,
}

impl Linearised {
    /// Builds and linearises `design`, and finds its modes. The attached
    /// ring first gets a node at every attachment; where its arcs' lowest
    /// clamped mode then lies below [`RING_BAND_RATIO`] times the frequency
    /// of interest (the flapping mode's, or the drive's where higher), it is
    /// built again with its nodes spaced for that band
    /// ([`Mechanism::from_design_resolving`]), and the rebuilt model's band
    /// checked again. A quadratic drag enters the
    /// linear model as the viscous damping that takes the same energy per
    /// cycle in the steady cycle at the drive frequency.
    pub fn new(design: &Design) -> Result<Linearised> {
        let first = Mechanism::from_design(design)?;
        let (mechanism, (linear, modal)) = band_spaced(design, first, |mechanism| {
            let linear = LinearModel::new(mechanism)?;
            let modal = modal_analysis(&linear)?;
            let lowest = modal.elastic().next().map(|m| m.frequency_hz);
            let hz = modal.flapping_frequency_hz().or(lowest);
            Ok(((linear, modal), hz))
        })?;
        Linearised::with_modes(mechanism, linear, modal)
    }

    /// [`Linearised::new`] from the mechanism, its linearisation and modes.
    fn with_modes(
        mechanism: Mechanism,
        linear: LinearModel,
        modal: ModalAnalysis,
    ) -> Result<Linearised> {
        let mut lin = Linearised {
            mechanism,
            linear,
            modal,
            equivalent_damping: None,
        };
        lin.equivalent_damping = aero::linearise_drag(&mut lin)?;
        Ok(lin)
    }

    /// The flapping frequency, Hz.
    pub fn flapping_hz(&self) -> Result<f64> {
        self.modal
            .flapping_frequency_hz()
            .ok_or_else(no_flapping_mode)
    }

    /// The design's drive frequency, or the flapping frequency when it asks
    /// for none, Hz.
    pub fn drive_hz(&self) -> Result<f64> {
        match self.mechanism.drive_frequency_hz {
            Some(f) => Ok(f),
            None => self.flapping_hz(),
        }
    }

    /// The amplitude of the actuator force's harmonic at the drive
    /// frequency, N: F₀ for the paper's sine, |2b/(1 + b)²| F₀ for a pulling
    /// solenoid (its mean and its second harmonic act in the start-up only;
    /// the linear analyses see this harmonic, to within its phase).
    pub fn force_amplitude(&self) -> f64 {
        force_amplitude(&self.mechanism)
    }
}

impl Linearised {
    /// The modes plus a [`SWEEP_POINTS`]-point frequency response from half
    /// to one and a half times the flapping frequency.
    pub fn analyze(&self) -> Result<Analysis> {
        let flapping = self.flapping_hz()?;
        let response = frequency_response(
            &self.linear,
            &self.modal,
            self.force_amplitude(),
            0.5 * flapping,
            1.5 * flapping,
            SWEEP_POINTS,
        )?;
        Ok(Analysis {
            drive_hz: self.drive_hz()?,
            modal: self.modal.clone(),
            response,
        })
    }

    /// The steady forced response at `frequency_hz` in body coordinates: the
    /// complex amplitude Q (m, rad per body coordinate) with
    /// q(t) = q₀ + Im(Q e^{iωt}) under the force F₀ sin ωt.
    pub fn forced_response(&self, frequency_hz: f64) -> Result<DVector<Complex64>> {
        let x = modal_harmonic_solution(
            &self.linear,
            &self.modal,
            self.force_amplitude(),
            frequency_hz,
        )?;
        Ok(self.linear.to_body_complex(&x))
    }
}

/// The amplitude of `mechanism`'s actuator force's harmonic at the drive
/// frequency, N (see [`Linearised::force_amplitude`]).
fn force_amplitude(mechanism: &Mechanism) -> f64 {
    mechanism
        .actuator
        .as_ref()
        .map_or(0.0, |a| a.signal.harmonic_amplitude(a.force_amplitude))
}

/// Why a design without a flapping mode has no flapping frequency.
fn no_flapping_mode() -> Error {
    Error::Mechanism("the design has no flapping mode".to_owned())
}

/// The PRB mechanism `design`'s analyses solve: [`Linearised::new`]'s, its
/// ring's nodes spaced for its band. Where the design builds but cannot be
/// linearised, the mechanism as built (a node at every attachment), so
/// that it can still be inspected.
pub fn prb_mechanism(design: &Design) -> Result<Mechanism> {
    match Linearised::new(design) {
        Ok(lin) => Ok(lin.mechanism),
        Err(_) => Mechanism::from_design(design),
    }
}

/// How far above the frequency of interest the attached ring resolves its
/// own motion: every arc's lowest clamped (fixed-interface) mode at or
/// above this many times the flapping frequency (or the drive frequency
/// where higher; the lowest elastic mode's without a flapping mode). The
/// arcs' Guyan masses are then good to well past the frequency response's
/// 1.5 times the flapping frequency and the pulling drive's second harmonic
/// (docs/model.md §12).
pub const RING_BAND_RATIO: f64 = 10.0;

/// The frequency of interest of `mechanism`, Hz: its drive frequency or its
/// modes' `modal_hz` (the flapping mode's), whichever is higher.
fn interest_hz(mechanism: &Mechanism, modal_hz: Option<f64>) -> f64 {
    let modal = modal_hz.unwrap_or(0.0);
    mechanism
        .drive_frequency_hz
        .map_or(modal, |drive| drive.max(modal))
}

/// The band (Hz) the attached ring of `mechanism` must be built again to
/// resolve at the frequency of interest `interest_hz`; `None` where its
/// arcs already do, where it was already spaced for that band or more (as
/// far as its shortest arcs reach), or where it has none.
fn ring_band(mechanism: &Mechanism, interest_hz: f64) -> Option<f64> {
    let ring = mechanism.ring_element.as_ref()?;
    let band = RING_BAND_RATIO * interest_hz;
    (band.is_finite() && ring.band_hz < band && !ring.resolves(band)).then_some(band)
}

/// Most rebuilds of the attached ring for its band: spacing the nodes
/// moves the frequency of interest a little, so the rebuilt model's band is
/// checked again.
const MAX_RING_REBUILDS: usize = 3;

/// `design`'s PRB mechanism and what `solve` makes of it, the attached ring
/// spaced for its band: `first` (built with a node at every attachment,
/// [`Mechanism::from_design`]) solved, and
/// built again for [`RING_BAND_RATIO`] times the frequency of interest
/// while its arcs' clamped modes do not clear that. `solve` returns its
/// result and the modes' frequency of interest (Hz; `None` without one).
fn band_spaced<T>(
    design: &Design,
    first: Mechanism,
    solve: impl Fn(&Mechanism) -> Result<(T, Option<f64>)>,
) -> Result<(Mechanism, T)> {
    let mut mechanism = first;
    let (mut solved, mut hz) = solve(&mechanism)?;
    for _ in 0..MAX_RING_REBUILDS {
        let Some(band) = ring_band(&mechanism, interest_hz(&mechanism, hz)) else {
            break;
        };
        mechanism = Mechanism::from_design_resolving(design, band)?;
        (solved, hz) = solve(&mechanism)?;
    }
    Ok((mechanism, solved))
}

/// The flapping frequency of `design`'s PRB model (the one its options
/// name), Hz: [`Linearised::flapping_hz`] to the bit, and refused where
/// [`Linearised::new`] is. Without a quadratic drag to linearise, the mode
/// shapes are skipped ([`flapping_frequency_hz`]), which is what makes a
/// map or a tuning of the flapping frequency cheap. The ring is spaced as
/// [`Linearised::new`] spaces it, by the same frequencies.
pub fn prb_flapping_hz(design: &Design) -> Result<f64> {
    match without_shapes(design, flapping_frequency_hz)? {
        Some((_, _, hz)) => Ok(hz),
        None => Linearised::new(design)?.flapping_hz(),
    }
}

/// The flapping frequency of `design`'s PRB model (Hz) and whether its
/// steady-cycle stresses stay within the allowed: what a map's cell in the
/// app asks, [`Linearised::flapping_hz`] (to the bit) and
/// [`steady_stresses_within_allowed`]. Where [`prb_flapping_hz`] skips the
/// mode shapes and the model is damped, the steady response is the direct
/// solve of the dynamic stiffness ([`harmonic_solution`], the modal one's
/// to round-off) instead of the modes' superposition.
pub fn prb_flapping_within_allowed(design: &Design) -> Result<(f64, bool)> {
    flapping_within_allowed(design, flapping_frequency_hz)
}

/// [`prb_flapping_within_allowed`] with the flapping frequency from
/// inverse iteration where it shows the flapping mode
/// ([`flapping_frequency_hz_by_inverse_iteration`]: the modal analysis's
/// to 10⁻⁸ over the designs tested, not to the bit): what a tolerance
/// sample asks, where no other study's value has to match it to the bit.
/// The ring's spacing and the drive take that frequency, so a sample
/// within 10⁻⁸ of a rebuild's threshold or of an allowed stress could come
/// out the other way from the full analysis.
pub fn prb_flapping_within_allowed_by_inverse_iteration(design: &Design) -> Result<(f64, bool)> {
    flapping_within_allowed(design, flapping_frequency_hz_by_inverse_iteration)
}

/// [`prb_flapping_within_allowed`] with the flapping frequency of the
/// shape-free path from `flapping_hz`.
fn flapping_within_allowed(
    design: &Design,
    flapping_hz: fn(&LinearModel) -> Result<Option<f64>>,
) -> Result<(f64, bool)> {
    let lin = match without_shapes(design, flapping_hz)? {
        Some((mechanism, linear, hz)) if linear.is_damped() => {
            let drive = mechanism.drive_frequency_hz.unwrap_or(hz);
            let x = harmonic_solution(&linear, force_amplitude(&mechanism), drive)?;
            let cycle = checks::cycle_of(&mechanism, &linear, &x);
            return Ok((hz, checks::within_allowed(&mechanism, Some(&cycle))));
        }
        // Undamped: the modes tell an undamped resonance, which has no
        // steady cycle. The mechanism is the one `Linearised::new` builds.
        Some((mechanism, linear, _)) => {
            let modal = modal_analysis(&linear)?;
            Linearised::with_modes(mechanism, linear, modal)?
        }
        None => Linearised::new(design)?,
    };
    Ok((lin.flapping_hz()?, steady_stresses_within_allowed(&lin)?))
}

/// `design`'s PRB mechanism, its linearisation and its flapping frequency
/// (Hz) as [`Linearised::new`] finds them, but without the mode shapes
/// ([`flapping_frequency_hz`]), the ring spaced by the same frequencies;
/// `None` where the shapes are needed (a quadratic drag is linearised with
/// them) or where the solve fails (the ring is then spaced by its lowest
/// elastic mode, which only the modes give, and the whole modal analysis
/// says why). Fails where the design does not build.
fn without_shapes(
    design: &Design,
    flapping_hz: fn(&LinearModel) -> Result<Option<f64>>,
) -> Result<Option<(Mechanism, LinearModel, f64)>> {
    let first = Mechanism::from_design(design)?;
    if first.dampers.iter().any(|d| d.quadratic != 0.0) {
        return Ok(None);
    }
    let spaced = band_spaced(design, first, |mechanism| {
        let linear = LinearModel::new(mechanism)?;
        let hz = flapping_hz(&linear)?.ok_or_else(no_flapping_mode)?;
        Ok(((linear, hz), Some(hz)))
    });
    Ok(spaced
        .ok()
        .map(|(mechanism, (linear, hz))| (mechanism, linear, hz)))
}

/// The flapping frequency of `design`'s beam model meshed at `density`, Hz.
pub fn fe_flapping_hz(design: &Design, density: crate::fe::MeshDensity) -> Result<f64> {
    fe_modal_analysis(design, density)?
        .flapping_frequency_hz()
        .ok_or_else(|| Error::Solver("the design has no flapping mode".to_owned()))
}

/// Modal analysis plus a [`SWEEP_POINTS`]-point frequency response around the
/// flapping mode.
pub fn analyze(design: &Design) -> Result<Analysis> {
    Linearised::new(design)?.analyze()
}

/// Everything the design explorer re-solves when the design changes.
pub struct Resolved {
    /// Mechanism, linear model and modes.
    pub lin: Linearised,
    /// Modes and frequency response.
    pub analysis: Analysis,
    /// Forced response at the drive frequency, body coordinates (see
    /// [`Linearised::forced_response`]).
    pub forced: DVector<Complex64>,
    /// The start-up over [`START_UP_SECONDS`] at the drive frequency, ready
    /// to step from rest.
    pub start_up: PrbStartUp,
}

/// The per-change re-solve of the design explorer: build and linearise the
/// mechanism, modes, frequency response, the forced response to animate, and
/// the start-up transient's initial state.
pub fn resolve(design: &Design) -> Result<Resolved> {
    let lin = Linearised::new(design)?;
    let analysis = lin.analyze()?;
    let forced = lin.forced_response(analysis.drive_hz)?;
    let start_up = PrbStartUp::from_transient(
        Transient::from_rest(
            &lin.mechanism,
            TransientSettings::new(analysis.drive_hz, TRANSIENT_STEPS_PER_PERIOD),
        )?,
        START_UP_SECONDS,
    );
    Ok(Resolved {
        lin,
        analysis,
        forced,
        start_up,
    })
}

/// Refuses a start-up `duration` (s) that is not positive or over 100 s.
fn check_duration(duration: f64) -> Result<()> {
    if !(duration.is_finite() && duration > 0.0 && duration <= 100.0) {
        return Err(Error::invalid(
            "duration",
            duration,
            "must be a positive time in seconds, at most 100",
        ));
    }
    Ok(())
}

/// The drive frequency of a start-up, Hz: `frequency_hz` when given (and
/// positive), else `default`.
fn drive_frequency(
    frequency_hz: Option<f64>,
    default: impl FnOnce() -> Result<f64>,
) -> Result<f64> {
    match frequency_hz {
        Some(f) if f.is_finite() && f > 0.0 => Ok(f),
        Some(f) => Err(Error::invalid(
            "frequency",
            f,
            "must be a positive frequency in Hz",
        )),
        None => default(),
    }
}

/// The nonlinear start-up transient from rest over `duration` s at
/// `frequency_hz` (default: the design's drive frequency), as the paper's
/// Fig. 9 ([`PrbStartUp`] run to its end).
pub fn start_up(
    design: &Design,
    duration: f64,
    frequency_hz: Option<f64>,
) -> Result<Vec<StartUpSample>> {
    // Before the mechanism is built, so that a bad duration is what is
    // reported even for a design that would not build (PrbStartUp checks
    // it again for its other callers).
    check_duration(duration)?;
    let lin = Linearised::new(design)?;
    let mut run = PrbStartUp::new(&lin, duration, frequency_hz)?;
    while !run.advance(usize::MAX)?.finished {}
    Ok(run.into_samples())
}

/// Longest start-up run, in drive periods (48 steps each).
pub const MAX_START_UP_PERIODS: f64 = 20_000.0;

/// A mode as the mode tables (command line and app) show it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeSummary {
    /// Eigenfrequency, Hz.
    pub frequency_hz: f64,
    /// Rigid, flapping or other.
    pub kind: ModeKind,
    /// The actuator's participation share, 0 to 1 (the PRB model's share of
    /// (φᵀf)², the beam model's share of the static stroke).
    pub actuator_participation: f64,
    /// The beam model's share of the wing's static root rotation (negative
    /// for a mode that turns the wing the other way); none for the PRB
    /// model.
    pub wing_rotation_share: Option<f64>,
}

impl From<&crate::prb::Mode> for ModeSummary {
    fn from(m: &crate::prb::Mode) -> Self {
        ModeSummary {
            frequency_hz: m.frequency_hz,
            kind: m.kind,
            actuator_participation: m.actuator_participation,
            wing_rotation_share: None,
        }
    }
}

impl From<&FeMode> for ModeSummary {
    fn from(m: &FeMode) -> Self {
        ModeSummary {
            frequency_hz: m.frequency_hz,
            kind: m.kind,
            actuator_participation: m.actuator_participation,
            wing_rotation_share: Some(m.wing_rotation_share),
        }
    }
}
