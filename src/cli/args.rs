//! The command line's arguments: the subcommands and their options, as clap
//! parses them, and what they ask of the [`report`] layer.

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::error::{Error, Result};
use crate::fe::MeshDensity;
use crate::report::{self, Format};

/// Which model of a design to analyse.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Model {
    /// The pseudo-rigid-body multibody model the design names (by default
    /// the attached-ring model).
    Prb,
    /// The attached-ring PRB model: the ring condensed onto its attachment
    /// points, flexures as beam connectors.
    Attached,
    /// The paper's PRB model: two rigid ring halves, flexures as pins at
    /// the ring points.
    Paper,
    /// The beam finite-element model.
    Fe,
}

/// ringwing: resonant ring-type wing actuation mechanisms for flapping-wing
/// micro air vehicles.
#[derive(Debug, Parser)]
#[command(name = "ringwing", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// A design and the overrides applied to it.
#[derive(Debug, Args)]
pub struct DesignArgs {
    /// A preset name (see `ringwing presets`) or the path of a design JSON file.
    pub design: String,
    /// Override a parameter: `--set ring.thickness=0.0003` (SI units;
    /// repeatable, applied in order).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// The beam model's mesh.
#[derive(Debug, Args)]
pub struct MeshArgs {
    /// With the beam model: its mesh N (1 to 4) times finer than the default
    /// (72 ring beams, 4 per flexure, 10 per spar, 4 per strut rod).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u8).range(1..=4))]
    pub refine: u8,
}

impl MeshArgs {
    /// The mesh density asked for.
    pub fn density(&self) -> MeshDensity {
        MeshDensity::refined(usize::from(self.refine))
    }

    /// The report layer's `model`: the beam model at the density asked for,
    /// or the PRB model, which refuses `--refine`.
    pub fn model(&self, model: Model) -> Result<report::Model> {
        match model {
            Model::Prb | Model::Attached | Model::Paper => self.prb().map(|()| report::Model::Prb),
            Model::Fe => Ok(report::Model::Fe(self.density())),
        }
    }

    /// Refuses `--refine` on the PRB model, which has no mesh.
    fn prb(&self) -> Result<()> {
        if self.refine == 1 {
            Ok(())
        } else {
            Err(Error::invalid(
                "refine",
                self.refine,
                "refines the beam model's mesh: add --model fe",
            ))
        }
    }
}

/// Which model to analyse, and the beam model's mesh.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// The pseudo-rigid-body model (default) or the beam finite elements.
    #[arg(long, value_enum, default_value = "prb")]
    pub model: Model,
    /// The beam mesh.
    #[command(flatten)]
    pub mesh: MeshArgs,
}

impl ModelArgs {
    /// The report layer's `model` ([`MeshArgs::model`]).
    pub fn report_model(&self) -> Result<report::Model> {
        self.mesh.model(self.model)
    }
}

/// What a map's cells hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MapQuantityArg {
    /// The flapping eigenfrequency, Hz.
    #[value(name = "flapping_hz", alias = "flapping-hz")]
    FlappingHz,
    /// The steady wing amplitude at the drive frequency, rad.
    Amplitude,
    /// The peak flexure stress over that cycle, Pa.
    #[value(name = "peak_stress", alias = "peak-stress")]
    PeakStress,
    /// All wings' quasi-steady mean lift in that cycle, N.
    Lift,
    /// How many design checks fail (0: it passes them all).
    Check,
}

/// Output format of tabular results.
#[derive(Debug, Args)]
#[group(multiple = false)]
pub struct TableFormat {
    /// Comma-separated values, SI units, one row per sample.
    #[arg(long)]
    pub csv: bool,
    /// One JSON object, SI units.
    #[arg(long)]
    pub json: bool,
}

impl TableFormat {
    /// The format asked for: JSON, CSV, or else text.
    pub fn format(&self) -> Format {
        if self.json {
            Format::Json
        } else if self.csv {
            Format::Csv
        } else {
            Format::Text
        }
    }
}

/// JSON where `json` is set, else text.
pub fn json_or_text(json: bool) -> Format {
    if json { Format::Json } else { Format::Text }
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the shipped designs.
    Presets,
    /// Print a shipped design as JSON.
    Preset {
        /// Preset name.
        name: String,
    },
    /// Print the pseudo-rigid-body mechanism a design generates.
    Mechanism {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// Print JSON (SI units) instead of a table.
        #[arg(long)]
        json: bool,
        /// Which pseudo-rigid-body model (`fe` has none: `export-inp` writes
        /// the beam model).
        #[arg(long, value_enum, default_value = "prb")]
        model: Model,
    },
    /// Eigenfrequencies and the flapping mode.
    Modal {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// The model and the beam model's mesh.
        #[command(flatten)]
        models: ModelArgs,
    },
    /// Steady-state frequency response of the wing-root rotation and stroke.
    Sweep {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// First frequency, Hz.
        #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
        from: f64,
        /// Last frequency, Hz.
        #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
        to: f64,
        /// Number of frequencies.
        #[arg(long, value_name = "N", default_value_t = 300)]
        points: usize,
        /// Output format.
        #[command(flatten)]
        format: TableFormat,
        /// The model and the beam model's mesh.
        #[command(flatten)]
        models: ModelArgs,
    },
    /// Nonlinear start-up transient from rest (the paper's Fig. 9).
    Transient {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// Simulated time, s.
        #[arg(
            long,
            value_name = "S",
            default_value_t = 0.5,
            allow_negative_numbers = true
        )]
        duration: f64,
        /// Drive frequency, Hz (default: the design's, else the flapping mode).
        #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
        frequency: Option<f64>,
        /// Output format.
        #[command(flatten)]
        format: TableFormat,
        /// The model and the beam model's mesh.
        #[command(flatten)]
        models: ModelArgs,
        /// With `--model fe`: write the deformed shape at the largest
        /// wing-root rotation (the largest stroke for a design without
        /// wings; the paper's Fig. 8) to this CSV file, one row per beam, SI
        /// units.
        #[arg(long, value_name = "FILE.csv")]
        shape: Option<std::path::PathBuf>,
    },
    /// Energy balance of a steady cycle (the paper's Eq. 2).
    Energy {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// The wings' quasi-steady lift and power in the steady cycle, against
    /// the vehicle's weight and the actuator's power.
    Lift {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Check the design: stresses, strut buckling, clearances, the PRB
    /// model's validity and the mass, each against its limit.
    Check {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// The vehicle's mass target, g.
        #[arg(
            long,
            value_name = "G",
            default_value_t = 4.0,
            allow_negative_numbers = true
        )]
        mass_target_g: f64,
    },
    /// Find the value of one parameter that puts the flapping mode at a
    /// target frequency.
    Tune {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// The flapping frequency wanted, Hz.
        #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
        target_hz: f64,
        /// The parameter to vary: any numeric key `--set` accepts
        /// (`ring.thickness`, `struts.0.to.position`, `wings.1.ring_angle`).
        #[arg(long, value_name = "KEY")]
        vary: String,
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// The model and the beam model's mesh.
        #[command(flatten)]
        models: ModelArgs,
    },
    /// Which parameters matter most: the normalised derivatives
    /// ∂ ln y / ∂ ln p of the flapping frequency, the steady wing amplitude
    /// and the peak flexure stress for every positive parameter, ranked.
    Sensitivity {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// The model and the beam model's mesh (the beam model gives the
        /// flapping frequency's derivatives only).
        #[command(flatten)]
        models: ModelArgs,
    },
    /// A design-space map: one quantity over a grid of two parameters, each
    /// cell the design with both `--set`.
    Map {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// The horizontal axis: KEY:FROM:TO:N (SI values).
        #[arg(long, value_name = "KEY:FROM:TO:N", allow_hyphen_values = true)]
        x: String,
        /// The vertical axis: KEY:FROM:TO:N (SI values).
        #[arg(long, value_name = "KEY:FROM:TO:N", allow_hyphen_values = true)]
        y: String,
        /// What the cells hold.
        #[arg(long, value_enum, default_value = "flapping-hz")]
        quantity: MapQuantityArg,
        /// Output format.
        #[command(flatten)]
        format: TableFormat,
        /// The model and the beam model's mesh (the beam model maps the
        /// flapping frequency only).
        #[command(flatten)]
        models: ModelArgs,
    },
    /// Manufacturing tolerances: the flapping frequency's distribution over
    /// designs drawn about this one, and the shares refused or overstressed
    /// (PRB model, in parallel; the same for a seed whatever the threads).
    Tolerance {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// How many designs to draw.
        #[arg(long, value_name = "N", default_value_t = 1000)]
        samples: usize,
        /// The random seed.
        #[arg(long, value_name = "S", default_value_t = 1)]
        seed: u64,
        /// A JSON array of {"key", "distribution": "normal"|"uniform",
        /// "spread", "relative"} (default: hand-made parts' tolerances).
        #[arg(long, value_name = "FILE.json")]
        spec: Option<std::path::PathBuf>,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Write the beam finite-element model as a CalculiX / Abaqus input deck
    /// (B31 beams, in-plane constraints, a *FREQUENCY step).
    ExportInp {
        /// The design and its overrides.
        #[command(flatten)]
        design: DesignArgs,
        /// The deck to write.
        #[arg(short, long, value_name = "FILE.inp")]
        output: std::path::PathBuf,
        /// The beam mesh.
        #[command(flatten)]
        mesh: MeshArgs,
    },
}
