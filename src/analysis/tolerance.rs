//! Manufacturing tolerances: the distribution of the flapping frequency
//! over designs drawn around a nominal one, and the share that is refused
//! or overstressed.
//!
//! Sample `i` draws from its own generator, seeded from the study's seed
//! and `i` alone, so a study is the same for a seed whatever the number of
//! threads that solve it. Natively the samples are solved in parallel.

use rand::RngExt as _;
use rand::SeedableRng;
use rand::rngs::Xoshiro256PlusPlus;
use rand_distr::StandardNormal;

use crate::design::Design;
use crate::error::{Error, Result};

use super::prb_flapping_within_allowed_by_inverse_iteration;

/// How a parameter scatters about its nominal value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Distribution {
    /// Normal, `spread` its standard deviation.
    Normal,
    /// Uniform within ± `spread`.
    Uniform,
}

/// One tolerance of a study: the parameter at `key` (a `*` stands for
/// every wing's or strut's index) scatters by `spread`, a fraction of its
/// value where `relative`, else in its SI unit.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerance {
    /// The dotted `--set` key, `*` for every index (`wings.*.ring_angle`).
    pub key: String,
    /// Normal or uniform.
    pub distribution: Distribution,
    /// Standard deviation (normal) or half-width (uniform): a fraction of
    /// the value where `relative`, else SI.
    pub spread: f64,
    /// Whether `spread` is a fraction of the nominal value.
    pub relative: bool,
}

impl Tolerance {
    fn new(key: &str, distribution: Distribution, spread: f64, relative: bool) -> Tolerance {
        Tolerance {
            key: key.to_owned(),
            distribution,
            spread,
            relative,
        }
    }
}

/// Tolerances of hand-made parts (the paper blames its hand-made flexure
/// hinges): the flexures' thickness ±10 % and length ±5 % (one standard
/// deviation), the wing roots' and the struts' ring ends' angles 0.01 rad
/// (0.6°), the struts' levers 0.2 mm, the ring's thickness ±2 % (rolled
/// strip) and its Young's modulus ±3 %.
pub fn default_tolerances() -> Vec<Tolerance> {
    use Distribution::Normal;
    vec![
        Tolerance::new("wing_hinge.thickness", Normal, 0.10, true),
        Tolerance::new("wing_hinge.length", Normal, 0.05, true),
        Tolerance::new("strut_hinge.thickness", Normal, 0.10, true),
        Tolerance::new("strut_hinge.length", Normal, 0.05, true),
        Tolerance::new("wings.*.ring_angle", Normal, 0.01, false),
        Tolerance::new("struts.*.from.angle", Normal, 0.01, false),
        Tolerance::new("struts.*.to.position", Normal, 2e-4, false),
        Tolerance::new("ring.thickness", Normal, 0.02, true),
        Tolerance::new("ring.material.youngs_modulus", Normal, 0.03, true),
    ]
}

/// The tolerances of a spec file: a JSON array of
/// `{"key", "distribution": "normal"|"uniform", "spread", "relative"}`;
/// `source` names the file in a refusal.
pub fn parse_tolerances(text: &str, source: &str) -> Result<Vec<Tolerance>> {
    let tolerances: Vec<Tolerance> = serde_json::from_str(text).map_err(|e| Error::Malformed {
        source_name: source.to_owned(),
        message: format!(
            "{e}; a spec is a JSON array of {{\"key\", \"distribution\": \"normal\"|\"uniform\", \
             \"spread\", \"relative\"}}"
        ),
    })?;
    for t in &tolerances {
        if !(t.spread.is_finite() && t.spread >= 0.0) {
            return Err(Error::invalid(
                &t.key,
                t.spread,
                "spread must be a non-negative number",
            ));
        }
    }
    Ok(tolerances)
}

/// `tolerances` with every `*` replaced by each index of the design's
/// wings or struts, kept where the key names a number of `design` (a
/// strut end on a wing has no ring angle), each with its nominal value.
/// A key without `*` that names no number is refused.
pub fn expand(design: &Design, tolerances: &[Tolerance]) -> Result<Vec<(String, f64, Tolerance)>> {
    let mut out = Vec::new();
    for t in tolerances {
        if t.key.contains('*') {
            let count = if t.key.starts_with("wings.") {
                design.wings.len()
            } else {
                design.struts.len()
            };
            for i in 0..count {
                let key = t.key.replace('*', &i.to_string());
                if let Ok(Some(value)) = design.number_at(&key) {
                    out.push((key, value, t.clone()));
                }
            }
        } else {
            let value = design.number_at(&t.key)?.ok_or_else(|| {
                Error::invalid(
                    &t.key,
                    "null",
                    "is unset: a tolerance needs a nominal value",
                )
            })?;
            out.push((t.key.clone(), value, t.clone()));
        }
    }
    Ok(out)
}

/// What became of one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sample {
    /// The drawn design is not a valid one.
    Refused,
    /// Solved: its flapping frequency (Hz) and whether its steady-cycle
    /// stresses stay within the allowed.
    Solved {
        /// The flapping frequency, Hz.
        flapping_hz: f64,
        /// Whether every flexure and the ring stay within their allowed
        /// stress over the steady cycle.
        within_allowed: bool,
    },
}

/// A study's result.
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceStudy {
    /// The seed.
    pub seed: u64,
    /// The tolerances applied, expanded: key, nominal value (SI), tolerance.
    pub tolerances: Vec<(String, f64, Tolerance)>,
    /// Every sample, in order.
    pub samples: Vec<Sample>,
}

/// Summary statistics of the solved samples' flapping frequency, Hz.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyStatistics {
    /// How many samples were solved.
    pub solved: usize,
    /// Mean, Hz.
    pub mean: f64,
    /// Standard deviation (n − 1), Hz.
    pub standard_deviation: f64,
    /// The 5th, 50th and 95th percentiles, Hz.
    pub percentiles: [f64; 3],
    /// The histogram: equal bins from the smallest to the largest, each
    /// (from Hz, to Hz, count).
    pub histogram: Vec<(f64, f64, usize)>,
}

/// Bins of the histogram.
pub const HISTOGRAM_BINS: usize = 20;

impl ToleranceStudy {
    /// The solved samples' frequencies, Hz, in sample order.
    pub fn frequencies(&self) -> Vec<f64> {
        self.samples
            .iter()
            .filter_map(|s| match s {
                Sample::Solved { flapping_hz, .. } => Some(*flapping_hz),
                Sample::Refused => None,
            })
            .collect()
    }

    /// How many samples were refused as designs.
    pub fn refused(&self) -> usize {
        self.samples
            .iter()
            .filter(|s| **s == Sample::Refused)
            .count()
    }

    /// How many solved samples exceed an allowed stress over the steady
    /// cycle.
    pub fn overstressed(&self) -> usize {
        self.samples
            .iter()
            .filter(|s| {
                matches!(
                    s,
                    Sample::Solved {
                        within_allowed: false,
                        ..
                    }
                )
            })
            .count()
    }

    /// The statistics of the solved frequencies; `None` if none solved.
    pub fn statistics(&self) -> Option<FrequencyStatistics> {
        let mut f = self.frequencies();
        if f.is_empty() {
            return None;
        }
        f.sort_by(f64::total_cmp);
        let n = f.len();
        let mean = f.iter().sum::<f64>() / n as f64;
        let variance = if n > 1 {
            f.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64
        } else {
            0.0
        };
        let (lo, hi) = (f[0], f[n - 1]);
        let width = (hi - lo) / HISTOGRAM_BINS as f64;
        let mut counts = vec![0; HISTOGRAM_BINS];
        for x in &f {
            let bin = if width > 0.0 {
                (((x - lo) / width) as usize).min(HISTOGRAM_BINS - 1)
            } else {
                0
            };
            counts[bin] += 1;
        }
        Some(FrequencyStatistics {
            solved: n,
            mean,
            standard_deviation: variance.sqrt(),
            percentiles: [0.05, 0.5, 0.95].map(|p| percentile(&f, p)),
            histogram: counts
                .into_iter()
                .enumerate()
                .map(|(k, c)| (lo + width * k as f64, lo + width * (k + 1) as f64, c))
                .collect(),
        })
    }

    /// The share of solved samples below `hz`: where a measured frequency
    /// falls in the distribution.
    pub fn share_below(&self, hz: f64) -> f64 {
        let f = self.frequencies();
        if f.is_empty() {
            return 0.0;
        }
        f.iter().filter(|x| **x < hz).count() as f64 / f.len() as f64
    }
}

/// The `p` quantile of sorted `values`, interpolated linearly between
/// ranks.
fn percentile(values: &[f64], p: f64) -> f64 {
    let rank = p * (values.len() - 1) as f64;
    let (below, above) = (rank.floor() as usize, rank.ceil() as usize);
    let t = rank - below as f64;
    values[below] * (1.0 - t) + values[above] * t
}

/// The most samples a study draws.
pub const MAX_SAMPLES: usize = 1_000_000;

/// Sample `index`'s generator: seeded from `seed` and `index` alone.
fn generator(seed: u64, index: usize) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(seed ^ (index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// Draws and solves sample `index` of the study of `design` under
/// `tolerances` (expanded by [`expand`]) with `seed`: the same sample
/// whoever asks and in whatever order, so that a study stepped across
/// frames (the app's) equals [`tolerance_study`]'s.
pub fn tolerance_sample(
    design: &Design,
    tolerances: &[(String, f64, Tolerance)],
    seed: u64,
    index: usize,
) -> Sample {
    let mut rng = generator(seed, index);
    let values: Vec<(&str, f64)> = tolerances
        .iter()
        .map(|(key, nominal, t)| {
            let z: f64 = match t.distribution {
                Distribution::Normal => rng.sample(StandardNormal),
                Distribution::Uniform => rng.random_range(-1.0..=1.0),
            };
            let value = if t.relative {
                nominal * (1.0 + t.spread * z)
            } else {
                nominal + t.spread * z
            };
            (key.as_str(), value)
        })
        .collect();
    let Ok(drawn) = design.with_numbers(&values) else {
        return Sample::Refused;
    };
    match prb_flapping_within_allowed_by_inverse_iteration(&drawn) {
        Ok((flapping_hz, within_allowed)) => Sample::Solved {
            flapping_hz,
            within_allowed,
        },
        Err(_) => Sample::Refused,
    }
}

/// Draws `samples` designs about `design` under `tolerances` with `seed`
/// and solves each in the design's PRB model; `progress` is called once per
/// sample solved (from any thread).
pub fn tolerance_study(
    design: &Design,
    tolerances: &[Tolerance],
    samples: usize,
    seed: u64,
    progress: &(dyn Fn() + Sync),
) -> Result<ToleranceStudy> {
    if !(1..=MAX_SAMPLES).contains(&samples) {
        return Err(Error::invalid(
            "samples",
            samples,
            format!("must be between 1 and {MAX_SAMPLES}"),
        ));
    }
    let expanded = expand(design, tolerances)?;
    let solve = |index: usize| {
        let s = tolerance_sample(design, &expanded, seed, index);
        progress();
        s
    };
    #[cfg(not(target_arch = "wasm32"))]
    let drawn: Vec<Sample> = {
        use rayon::prelude::*;
        (0..samples).into_par_iter().map(solve).collect()
    };
    #[cfg(target_arch = "wasm32")]
    let drawn: Vec<Sample> = (0..samples).map(solve).collect();
    Ok(ToleranceStudy {
        seed,
        tolerances: expanded,
        samples: drawn,
    })
}
