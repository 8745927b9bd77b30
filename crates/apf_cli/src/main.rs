//! `apf`: the command line of APF Lab. Argument parsing and I/O only; every number comes from
//! `apf_core`.
#![allow(clippy::print_stdout)]

mod bench;
mod cli_error;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use apf_core::analysis::{self, AnalysisOptions};
use apf_core::{Field, Scene, presets, sim};
use clap::{Parser, Subcommand, ValueEnum};

use cli_error::CliError;

/// APF Lab: the artificial potential field with local attractors, from the command line.
#[derive(Parser)]
#[command(name = "apf", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the analysis of a scene as JSON: bounds, Table 1, critical points, numeric onset.
    Analyze {
        /// The scene file (JSON), or `-` for standard input.
        scene: PathBuf,
        /// Skip the numeric onset (the slowest part).
        #[arg(long)]
        no_onset: bool,
    },
    /// Simulate the robot and print the outcome as JSON.
    Simulate {
        /// The scene file (JSON), or `-` for standard input.
        scene: PathBuf,
        /// The robot model.
        #[arg(long, value_enum, default_value_t = ModelArg::Unicycle)]
        model: ModelArg,
        /// Also write the path, one row per control tick, as CSV.
        #[arg(long)]
        csv: Option<PathBuf>,
    },
    /// List the preset scenes.
    Presets,
    /// Print one preset scene as JSON.
    Preset {
        /// The preset's name (see `apf presets`).
        name: String,
    },
    /// Time each step of a full refresh of the paper scene and print JSON (milliseconds).
    Bench {
        /// Grid nodes per axis.
        #[arg(long, default_value_t = 512)]
        grid: usize,
        /// Isoline levels.
        #[arg(long, default_value_t = 24)]
        levels: usize,
        /// Streamlines.
        #[arg(long, default_value_t = 64)]
        streamlines: usize,
        /// Repetitions; the median is reported.
        #[arg(long, default_value_t = 15)]
        repeat: usize,
    },
}

#[derive(Clone, Copy, ValueEnum)]
enum ModelArg {
    Unicycle,
    Point,
}

impl From<ModelArg> for sim::Model {
    fn from(model: ModelArg) -> Self {
        match model {
            ModelArg::Unicycle => Self::Unicycle,
            ModelArg::Point => Self::Point,
        }
    }
}

fn main() -> ExitCode {
    // A bug must still end in one line, never a backtrace.
    std::panic::set_hook(Box::new(|info| {
        eprintln!("apf: internal error: {info}");
    }));
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("apf: {error}");
            ExitCode::from(error.exit_code())
        }
    }
}

fn run(command: Command) -> Result<(), CliError> {
    match command {
        Command::Analyze {
            scene: path,
            no_onset,
        } => {
            let scene = load_scene(&path)?;
            let options = AnalysisOptions {
                onset: (!no_onset).then(Default::default),
                ..AnalysisOptions::default()
            };
            let report =
                analysis::analyze(&scene, options).map_err(|e| CliError::scene(&path, e))?;
            println!("{}", report.to_json_pretty());
        }
        Command::Simulate {
            scene: path,
            model,
            csv,
        } => {
            let scene = load_scene(&path)?;
            let field = Field::new(&scene).map_err(|e| CliError::scene(&path, e))?;
            let run = sim::simulate(&field, &scene.robot, model.into());
            if let Some(csv) = csv {
                std::fs::write(&csv, run.to_csv()).map_err(|e| CliError::write(&csv, &e))?;
            }
            println!(
                "{}",
                serde_json::to_string_pretty(&run).map_err(CliError::internal)?
            );
        }
        Command::Presets => {
            for preset in presets::PRESETS {
                println!("{:<28} {}", preset.name, preset.description);
            }
        }
        Command::Preset { name } => {
            let preset =
                presets::preset(&name).ok_or_else(|| CliError::UnknownPreset(name.clone()))?;
            print!("{}", preset.json);
        }
        Command::Bench {
            grid,
            levels,
            streamlines,
            repeat,
        } => {
            let report = bench::run(grid, levels, streamlines, repeat)?;
            println!(
                "{}",
                serde_json::to_string_pretty(&report).map_err(CliError::internal)?
            );
        }
    }
    Ok(())
}

/// Reads and validates a scene file (`-` reads standard input).
fn load_scene(path: &Path) -> Result<Scene, CliError> {
    let text = if path == Path::new("-") {
        std::io::read_to_string(std::io::stdin()).map_err(|e| CliError::read(path, &e))?
    } else {
        std::fs::read_to_string(path).map_err(|e| CliError::read(path, &e))?
    };
    Scene::from_json(&text).map_err(|e| CliError::scene(path, e))
}
