//! The command line: batch access to every analysis, with `--set` overrides.
//!
//! Each subcommand parses its arguments ([`Command`]), builds its report
//! ([`crate::report`]) and writes it in the format asked for. Text output
//! uses mm, g, degrees and Hz for reading; `--json` and `--csv` output is SI
//! (frequencies in Hz, named `_hz`). Bad input exits with status 2 and a
//! one-line message naming the parameter and its rule.

mod args;

use std::path::Path;
use std::process::ExitCode;

use clap::Parser;

pub use args::{Cli, Command, DesignArgs, MapQuantityArg, MeshArgs, Model, ModelArgs, TableFormat};

use crate::analysis::{Axis, CheckSettings, MapQuantity};
use crate::design::{Design, PRESET_NAMES, PrbModel, is_named_design, preset};
use crate::error::{Error, Result};
use crate::report::{self, Format, Report, StartUpRequest, SweepRange, TransientModel};
use args::json_or_text;

/// Loads the design named by `args` (preset or file) and applies its overrides.
pub fn load_design(args: &DesignArgs) -> Result<Design> {
    let mut design = if is_named_design(&args.design) {
        preset(&args.design)?
    } else {
        let text = std::fs::read_to_string(&args.design).map_err(|e| Error::Malformed {
            source_name: args.design.clone(),
            message: format!(
                "cannot read the design file ({e}); presets are: {}",
                PRESET_NAMES.join(", ")
            ),
        })?;
        Design::from_json(&text, &args.design)?
    };
    let mut pairs = Vec::with_capacity(args.set.len());
    for item in &args.set {
        let Some((key, value)) = item.split_once('=') else {
            return Err(Error::invalid(
                "--set",
                item,
                "must have the form key=value, e.g. ring.thickness=0.0003",
            ));
        };
        pairs.push((key.trim(), value.trim()));
    }
    if !pairs.is_empty() {
        design = design.with_overrides(&pairs)?;
    }
    Ok(design)
}

/// Runs the command line; returns the process exit status.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if e.use_stderr() => {
            // A usage error on one line, as every other bad input.
            let text = e.render().to_string();
            let lines: Vec<&str> = text
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty() && !l.starts_with("For more information"))
                .collect();
            eprintln!("{}", lines.join("; "));
            return ExitCode::from(2);
        }
        Err(e) => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
    };
    let Some(command) = cli.command else {
        return open_app();
    };
    match run(&command) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            match e {
                Error::Solver(_) => ExitCode::from(1),
                _ => ExitCode::from(2),
            }
        }
    }
}

/// With no subcommand: the design explorer (with the `app` feature), else help.
fn open_app() -> ExitCode {
    #[cfg(all(feature = "app", not(target_arch = "wasm32")))]
    {
        match crate::app::run_native() {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: cannot open the app window: {e}");
                ExitCode::from(1)
            }
        }
    }
    #[cfg(not(all(feature = "app", not(target_arch = "wasm32"))))]
    {
        use clap::CommandFactory;
        let _ = Cli::command().print_help();
        ExitCode::SUCCESS
    }
}

/// `design` in the PRB model `model` asks for: the attached-ring model for
/// `--model attached`, the paper's two halves for `--model paper`, else as
/// the design names it.
fn with_model(mut design: Design, model: Model) -> Design {
    match model {
        Model::Attached => design.options.prb_model = PrbModel::Attached,
        Model::Paper => design.options.prb_model = PrbModel::TwoHalves,
        Model::Prb | Model::Fe => {}
    }
    design
}

/// Runs one command and returns what it prints: parses its arguments,
/// builds its report and writes it in the format asked for.
pub fn run(command: &Command) -> Result<String> {
    match command {
        Command::Presets => Ok(report::presets()?.to_text()),
        Command::Preset { name } => Ok(report::preset(name)?.to_text()),
        Command::Mechanism {
            design,
            json,
            model,
        } => {
            if *model == Model::Fe {
                return Err(Error::invalid(
                    "model",
                    "fe",
                    "must be a pseudo-rigid-body model (prb, attached or paper); export-inp \
                     writes the beam model",
                ));
            }
            report::mechanism(&with_model(load_design(design)?, *model))?.write(json_or_text(*json))
        }
        Command::Modal {
            design,
            json,
            models,
        } => {
            let (chosen, model) = load_in(design, models)?;
            report::modal(&chosen, model)?.write(json_or_text(*json))
        }
        Command::Sweep {
            design,
            from,
            to,
            points,
            format,
            models,
        } => {
            let (design, model) = load_in(design, models)?;
            let range = SweepRange {
                from_hz: *from,
                to_hz: *to,
                points: *points,
            };
            report::sweep(&design, model, range)?.write(format.format())
        }
        Command::Transient {
            design,
            duration,
            frequency,
            format,
            models,
            shape,
        } => {
            let request = StartUpRequest {
                duration: *duration,
                frequency_hz: *frequency,
            };
            transient(design, models, request, shape.as_deref(), format.format())
        }
        Command::Energy { design, json } => {
            report::energy(&load_design(design)?)?.write(json_or_text(*json))
        }
        Command::Lift { design, json } => {
            report::lift(&load_design(design)?)?.write(json_or_text(*json))
        }
        Command::Check {
            design,
            json,
            mass_target_g,
        } => {
            if !(mass_target_g.is_finite() && *mass_target_g > 0.0) {
                return Err(Error::invalid(
                    "mass-target-g",
                    mass_target_g,
                    "must be a positive mass in grams",
                ));
            }
            let settings = CheckSettings {
                mass_target: mass_target_g * 1e-3,
            };
            report::check(&load_design(design)?, settings)?.write(json_or_text(*json))
        }
        Command::Tune {
            design,
            target_hz,
            vary,
            json,
            models,
        } => {
            let (chosen, model) = load_in(design, models)?;
            report::tune(&chosen, vary, *target_hz, model)?.write(json_or_text(*json))
        }
        Command::Sensitivity {
            design,
            json,
            models,
        } => {
            let (chosen, model) = load_in(design, models)?;
            report::sensitivity(&chosen, model)?.write(json_or_text(*json))
        }
        Command::Map {
            design,
            x,
            y,
            quantity,
            format,
            models,
        } => {
            let (chosen, model) = load_in(design, models)?;
            let quantity = match quantity {
                MapQuantityArg::FlappingHz => MapQuantity::FlappingHz,
                MapQuantityArg::Amplitude => MapQuantity::Amplitude,
                MapQuantityArg::PeakStress => MapQuantity::PeakStress,
                MapQuantityArg::Lift => MapQuantity::Lift,
                MapQuantityArg::Check => MapQuantity::Check,
            };
            report::map(
                &chosen,
                Axis::parse("x", x)?,
                Axis::parse("y", y)?,
                quantity,
                model,
            )?
            .write(format.format())
        }
        Command::Tolerance {
            design,
            samples,
            seed,
            spec,
            json,
        } => tolerance(design, *samples, *seed, spec.as_deref(), *json),
        Command::ExportInp {
            design,
            output,
            mesh,
        } => export_inp(design, mesh, output),
    }
}

/// `tolerance`: the study of `design` under the tolerances of `spec` (the
/// defaults without one), with a progress bar on a terminal natively.
fn tolerance(
    design: &DesignArgs,
    samples: usize,
    seed: u64,
    spec: Option<&Path>,
    json: bool,
) -> Result<String> {
    let design = load_design(design)?;
    let tolerances = match spec {
        Some(path) => {
            let name = path.display().to_string();
            let text = std::fs::read_to_string(path).map_err(|e| Error::Malformed {
                source_name: name.clone(),
                message: format!("cannot read the tolerance spec ({e})"),
            })?;
            crate::analysis::parse_tolerances(&text, &name)?
        }
        None => crate::analysis::default_tolerances(),
    };
    #[cfg(not(target_arch = "wasm32"))]
    let report = {
        let bar = indicatif::ProgressBar::new(samples as u64);
        let report = report::tolerance(&design, &tolerances, samples, seed, &|| bar.inc(1));
        bar.finish_and_clear();
        report?
    };
    #[cfg(target_arch = "wasm32")]
    let report = report::tolerance(&design, &tolerances, samples, seed, &|| {})?;
    report.write(json_or_text(json))
}

/// `export-inp`: writes `design`'s beam model as a deck to `output`.
fn export_inp(design: &DesignArgs, mesh: &MeshArgs, output: &Path) -> Result<String> {
    let report = report::deck(&load_design(design)?, mesh.density(), output)?;
    write_file(output, &report.deck.text)?;
    Ok(report.to_text())
}

/// The design `design` names in the PRB model `models` asks for, and the
/// report layer's model.
fn load_in(design: &DesignArgs, models: &ModelArgs) -> Result<(Design, report::Model)> {
    let loaded = with_model(load_design(design)?, models.model);
    Ok((loaded, models.report_model()?))
}

/// `transient`: the start-up of `design` in the model `models` asks for,
/// with the beam model's deformed shape written to `shape`; refuses
/// `shape` on the PRB model.
fn transient(
    design: &DesignArgs,
    models: &ModelArgs,
    request: StartUpRequest,
    shape: Option<&Path>,
    format: Format,
) -> Result<String> {
    let model = models.report_model()?;
    if let (report::Model::Prb, Some(path)) = (model, shape) {
        return Err(Error::invalid(
            "shape",
            path.display(),
            "is the beam model's deformed shape: add --model fe",
        ));
    }
    let loaded = with_model(load_design(design)?, models.model);
    let mut report = report::transient(&loaded, model, request)?;
    if let (
        Some(path),
        TransientModel::Fe {
            shape: deformed,
            shape_file,
        },
    ) = (shape, &mut report.model)
    {
        write_file(path, &deformed.to_csv())?;
        *shape_file = Some(path.to_owned());
    }
    report.write(format)
}

/// Writes `text` to `path`, naming the file in the error.
fn write_file(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text)
        .map_err(|e| Error::invalid("output", path.display(), format!("cannot be written: {e}")))
}
