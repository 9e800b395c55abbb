//! Tuning: the value of one design parameter that puts the flapping mode at
//! a target frequency.
//!
//! [`tune`] scans outward from the parameter's present value, nearest
//! values first, until the flapping frequency crosses the target or the
//! design stops being valid, then closes the bracket with the Illinois
//! variant of regula falsi. A positive length, stiffness or mass is scanned
//! in ratios (the frequency goes as a power of it); an angle in steps. The
//! frequency comes from a function of the design, so that the same search
//! tunes the PRB model and the beam model.

use crate::design::Design;
use crate::error::{Error, Result};

/// How close the tuned flapping frequency must come to the target, Hz.
/// The search aims far closer (`AIM_RELATIVE`); a result further off
/// than this means the flapping frequency jumps across the target (the
/// flapping mode changes there) and is refused.
pub const TUNE_TOLERANCE_HZ: f64 = 0.01;

/// The search stops once the frequency is this close to the target,
/// relative.
const AIM_RELATIVE: f64 = 1e-9;

/// Ratio between neighbouring values of the scan of a positive parameter:
/// 2^(1/4), about 19 %.
const SCAN_RATIO: f64 = 1.189_207_115_002_721;

/// Step of the scan of an angle, rad (about 1.4°).
const SCAN_ANGLE_STEP: f64 = 0.025;

/// Scan steps each way: 24 ratios (64 times up or down) or 64 angle steps
/// (1.6 rad).
const SCAN_STEPS_RATIO: usize = 24;
const SCAN_STEPS_ANGLE: usize = 64;

/// Iterations of the root finder inside a bracket.
const MAX_ITERATIONS: usize = 100;

/// A tuned design.
#[derive(Debug, Clone, PartialEq)]
pub struct Tuning {
    /// The dotted key varied.
    pub parameter: String,
    /// Its value before tuning, SI.
    pub start_value: f64,
    /// The value found, SI.
    pub value: f64,
    /// The target, Hz.
    pub target_hz: f64,
    /// The flapping frequency at `value`, Hz.
    pub flapping_frequency_hz: f64,
    /// How many designs were solved.
    pub evaluations: usize,
    /// The design with `parameter` at `value`.
    pub design: Design,
}

/// How the scan steps through a parameter's values.
#[derive(Debug, Clone, Copy)]
enum Scan {
    /// Values v₀ r^k.
    Ratio,
    /// Values v₀ + k h, rad.
    Angle,
}

impl Scan {
    /// The scan for `key` from `start`; a key that is neither an angle nor
    /// positive is refused.
    fn for_key(key: &str, start: f64) -> Result<Scan> {
        if key.rsplit('.').next().is_some_and(|k| k.ends_with("angle")) {
            Ok(Scan::Angle)
        } else if start > 0.0 {
            Ok(Scan::Ratio)
        } else {
            Err(Error::invalid(
                key,
                start,
                "cannot be tuned: tuning varies a positive value (in ratios) or an angle",
            ))
        }
    }

    /// The search coordinate of value `v`: ln v for ratios, v for angles.
    fn coordinate(self, v: f64) -> f64 {
        match self {
            Scan::Ratio => v.ln(),
            Scan::Angle => v,
        }
    }

    /// The value at search coordinate `s`.
    fn value(self, s: f64) -> f64 {
        match self {
            Scan::Ratio => s.exp(),
            Scan::Angle => s,
        }
    }

    /// The step between scanned coordinates.
    fn step(self) -> f64 {
        match self {
            Scan::Ratio => SCAN_RATIO.ln(),
            Scan::Angle => SCAN_ANGLE_STEP,
        }
    }

    fn steps(self) -> usize {
        match self {
            Scan::Ratio => SCAN_STEPS_RATIO,
            Scan::Angle => SCAN_STEPS_ANGLE,
        }
    }
}

/// One solved point of the search: coordinate, value, frequency − target.
#[derive(Debug, Clone, Copy)]
struct Point {
    s: f64,
    value: f64,
    hz: f64,
    miss: f64,
}

/// The search over one parameter.
struct Search<'a> {
    design: &'a Design,
    key: &'a str,
    target_hz: f64,
    scan: Scan,
    flapping_hz: &'a dyn Fn(&Design) -> Result<f64>,
    evaluations: usize,
}

impl Search<'_> {
    /// The design with the key at search coordinate `s`, and its flapping
    /// frequency.
    fn solve(&mut self, s: f64) -> Result<(Design, Point)> {
        let value = self.scan.value(s);
        self.evaluations += 1;
        let design = self.design.with_override(self.key, &value.to_string())?;
        let hz = (self.flapping_hz)(&design)?;
        Ok((
            design,
            Point {
                s,
                value,
                hz,
                miss: hz - self.target_hz,
            },
        ))
    }

    fn point(&mut self, s: f64) -> Result<Point> {
        self.solve(s).map(|(_, p)| p)
    }

    /// Closes the bracket [a, b] (misses of opposite signs) by the
    /// Illinois method; the point found.
    fn close(&mut self, mut a: Point, mut b: Point) -> Result<Point> {
        let aim = AIM_RELATIVE * self.target_hz.abs().max(1.0);
        let (mut fa, mut fb) = (a.miss, b.miss);
        let mut side = 0i8;
        let mut best = if a.miss.abs() < b.miss.abs() { a } else { b };
        for _ in 0..MAX_ITERATIONS {
            if best.miss.abs() <= aim || (b.s - a.s).abs() <= 1e-14 * a.s.abs().max(1.0) {
                break;
            }
            let s = (a.s * fb - b.s * fa) / (fb - fa);
            let s = if s.is_finite() && s > a.s.min(b.s) && s < a.s.max(b.s) {
                s
            } else {
                0.5 * (a.s + b.s)
            };
            let c = self.point(s)?;
            if c.miss.abs() < best.miss.abs() {
                best = c;
            }
            if (c.miss > 0.0) == (fb > 0.0) {
                b = c;
                fb = c.miss;
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            } else {
                a = c;
                fa = c.miss;
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            }
        }
        Ok(best)
    }
}

/// The value of the parameter at dotted `key` (any number of the design a
/// `--set` can name) that puts the flapping frequency, as `flapping_hz`
/// computes it, at `target_hz`: the nearest such value to the present one
/// within the values the design accepts. Fails, saying which frequencies
/// the valid values reach, when none reaches the target, and when the
/// flapping frequency jumps across it.
pub fn tune(
    design: &Design,
    key: &str,
    target_hz: f64,
    flapping_hz: &dyn Fn(&Design) -> Result<f64>,
) -> Result<Tuning> {
    if !(target_hz.is_finite() && target_hz > 0.0) {
        return Err(Error::invalid(
            "target-hz",
            target_hz,
            "must be a positive frequency in Hz",
        ));
    }
    let start_value = design.number_at(key)?.ok_or_else(|| {
        Error::invalid(key, "null", "is unset: set it to a number before tuning it")
    })?;
    let scan = Scan::for_key(key, start_value)?;
    let mut search = Search {
        design,
        key,
        target_hz,
        scan,
        flapping_hz,
        evaluations: 0,
    };
    let start = search.point(scan.coordinate(start_value))?;
    let found = if start.miss == 0.0 {
        start
    } else {
        let bracket = scan_for_bracket(&mut search, start)?;
        search.close(bracket.0, bracket.1)?
    };
    if (found.hz - target_hz).abs() > TUNE_TOLERANCE_HZ {
        return Err(Error::invalid(
            "target-hz",
            target_hz,
            format!(
                "is not reached by {key}: the flapping frequency jumps across it at {key} ≈ {:e} \
                 (the flapping mode changes there), coming no closer than {:.4} Hz",
                found.value, found.hz
            ),
        ));
    }
    let (tuned, point) = search.solve(found.s)?;
    Ok(Tuning {
        parameter: key.to_owned(),
        start_value,
        value: point.value,
        target_hz,
        flapping_frequency_hz: point.hz,
        evaluations: search.evaluations,
        design: tuned,
    })
}

/// Scans outward from `start`, both ways and nearest first, for two
/// neighbouring points whose misses differ in sign. A way ends at the first
/// value the design refuses (or cannot solve).
fn scan_for_bracket(search: &mut Search, start: Point) -> Result<(Point, Point)> {
    let scan = search.scan;
    let mut ways = [(1.0, Some(start), None::<Error>), (-1.0, Some(start), None)];
    let (mut low, mut high) = (start, start);
    let (mut least, mut most) = (start.value, start.value);
    for k in 1..=scan.steps() {
        for (direction, last, stopped) in &mut ways {
            let Some(previous) = *last else { continue };
            let s = start.s + *direction * k as f64 * scan.step();
            match search.point(s) {
                Ok(p) => {
                    if (p.miss > 0.0) != (previous.miss > 0.0) || p.miss == 0.0 {
                        return Ok((previous, p));
                    }
                    least = least.min(p.value);
                    most = most.max(p.value);
                    if p.hz < low.hz {
                        low = p;
                    }
                    if p.hz > high.hz {
                        high = p;
                    }
                    *last = Some(p);
                }
                Err(e) => {
                    *last = None;
                    *stopped = Some(e);
                }
            }
        }
        if ways.iter().all(|w| w.1.is_none()) {
            break;
        }
    }
    let key = search.key;
    let limits: Vec<String> = ways
        .iter()
        .filter_map(|(_, _, stopped)| stopped.as_ref().map(|e| format!("beyond: {e}")))
        .collect();
    let limits = if limits.is_empty() {
        String::new()
    } else {
        format!("; {}", limits.join("; "))
    };
    Err(Error::invalid(
        "target-hz",
        search.target_hz,
        format!(
            "is out of reach of {key}: from {key} = {least:e} to {most:e} the flapping frequency \
             stays between {:.4} Hz ({key} = {:e}) and {:.4} Hz ({key} = {:e}){limits}",
            low.hz, low.value, high.hz, high.value
        ),
    ))
}
