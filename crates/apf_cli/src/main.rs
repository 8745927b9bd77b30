//! `apf`: the command line of APF Lab. Argument parsing and I/O only; every number comes from
//! `apf_core`.
#![allow(clippy::print_stdout)]

mod bench;
mod cli_error;
mod field;
mod figure;
mod io;
mod sweep;

use std::ffi::OsString;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use apf_core::analysis::{self, AnalysisOptions, HeatScaling};
use apf_core::{Field, presets, sim};
use clap::{Args, Parser, Subcommand, ValueEnum};

use cli_error::CliError;
use io::{check_not_input, load_scene, print, print_raw, write_file};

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
        /// Analyse the field frozen at this time, in seconds, with moving obstacles where they
        /// are then.
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        at: f64,
    },
    /// Simulate the robot and print the outcome as JSON.
    Simulate {
        /// The scene file (JSON), or `-` for standard input.
        scene: PathBuf,
        /// The robot model.
        #[arg(long, value_enum, default_value_t = ModelArg::Unicycle)]
        model: ModelArg,
        /// Also write the path, one row per control tick, as CSV; `-` prints the CSV on
        /// standard output instead of the JSON.
        #[arg(long)]
        csv: Option<PathBuf>,
    },
    /// Run one simulation per value of a scene parameter, in parallel; one row per run.
    Sweep {
        /// The scene file (JSON), or `-` for standard input.
        scene: PathBuf,
        /// The field path to vary, e.g. `robot.start.1`, `attractors.0.alpha_ratio`,
        /// `obstacles.0.position.0`, or `robot.start_angle` (degrees around the goal).
        #[arg(long)]
        param: String,
        /// The first value.
        #[arg(long, allow_negative_numbers = true)]
        from: f64,
        /// The last value.
        #[arg(long, allow_negative_numbers = true)]
        to: f64,
        /// The number of runs.
        #[arg(long)]
        count: usize,
        /// The robot model.
        #[arg(long, value_enum, default_value_t = ModelArg::Unicycle)]
        model: ModelArg,
        /// Write the rows to this file (`.csv` or `.json`) instead of printing JSON.
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Render a publication figure (SVG or PNG): axes in metres, colorbar, legend; the plane
    /// figure, or with `--view 3d` the surface U_t.
    Render(RenderArgs),
    /// Regenerate a figure of the paper as SVG or PNG (`apf figure list` lists them).
    Figure(FigureArgs),
    /// Print U_t, ∇U_t and the Hessian at points, as JSON: `apf field SCENE X Y [X Y …]`.
    Field {
        /// The scene file (JSON), or `-` for standard input.
        scene: PathBuf,
        /// The points, as X Y pairs in metres.
        #[arg(allow_negative_numbers = true)]
        coordinates: Vec<f64>,
        /// Also the points of this CSV file, one `x,y` per line (a header line is allowed).
        #[arg(long)]
        points: Option<PathBuf>,
        /// The time, in seconds, for moving obstacles.
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        at: f64,
    },
    /// List the preset scenes.
    Presets,
    /// Print one preset scene as JSON.
    Preset {
        /// The preset's name (see `apf presets`), or a paper preset's short name as the
        /// viewer's button shows it (`test1` for `paper-test1`).
        name: String,
    },
    /// Time each step of a full refresh of the paper scene (or a preset) and print JSON
    /// (milliseconds).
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
        /// The preset to refresh instead of the paper scene (see `apf presets`; a paper
        /// preset's short name works too).
        #[arg(long)]
        preset: Option<String>,
    },
}

/// The arguments of `apf render`.
#[derive(Args)]
struct RenderArgs {
    /// The scene file (JSON), or `-` for standard input.
    scene: PathBuf,
    /// The output file; `.svg` or `.png`.
    #[arg(long)]
    out: PathBuf,
    /// Comma-separated layers: heatmap, isolines, streamlines, path, critical.
    #[arg(long, default_value = "heatmap,isolines,streamlines,path,critical")]
    layers: String,
    /// The size in pixels, WIDTHxHEIGHT.
    #[arg(long, default_value = "1600x1200")]
    size: String,
    /// A title above the plot.
    #[arg(long)]
    title: Option<String>,
    /// Overlay a family of paths, one per value of this scene field path (as `apf sweep
    /// --param`), e.g. `attractors.0.alpha_ratio` for the paper's Figure 12a.
    #[arg(long, requires_all = ["from", "to", "count"])]
    sweep: Option<String>,
    /// The family's first value.
    #[arg(long, allow_negative_numbers = true, requires = "sweep")]
    from: Option<f64>,
    /// The family's last value.
    #[arg(long, allow_negative_numbers = true, requires = "sweep")]
    to: Option<f64>,
    /// The number of paths in the family.
    #[arg(long, requires = "sweep")]
    count: Option<usize>,
    /// The robot model of the family.
    #[arg(long, value_enum, default_value_t = ModelArg::Unicycle)]
    model: ModelArg,
    /// The heatmap's colour scale, fitted to the scene as the viewer's canvas fits it (the
    /// viewer's default is the same); in the 3D view, fitted to the surface drawn.
    #[arg(long, value_enum, default_value_t = HeatScaleArg::Log)]
    heat_scale: HeatScaleArg,
    /// The view: `2d`, the plane figure, or `3d`, the surface U_t over the region, like
    /// MATLAB's `surf` (streamlines are not drawn in 3D).
    #[arg(long, value_enum, default_value_t = ViewArg::Plane)]
    view: ViewArg,
    /// The 3D view's azimuth in degrees, −360 to 360, as MATLAB's `view` (0 looks along +y from
    /// the −y side, counter-clockwise seen from above); default 20 (from the front, a little
    /// from +x).
    #[arg(long, allow_negative_numbers = true)]
    azimuth: Option<f64>,
    /// The 3D view's elevation in degrees, from 0 to 90; default 35.
    #[arg(long, allow_negative_numbers = true)]
    elevation: Option<f64>,
    /// The 3D view's clip height in units of U_t, or `none`. By default the surface is clipped
    /// at the highest value of U_t on the region's border (the rim of the goal's bowl), so that
    /// the obstacles' peaks do not squash the rest.
    #[arg(long, allow_negative_numbers = true)]
    clip: Option<String>,
}

/// The arguments of `apf figure`.
#[derive(Args)]
struct FigureArgs {
    /// The figure's ID, e.g. `2a` or `B1b`; or `list` to list them.
    id: String,
    /// The output file; `.svg` or `.png` (required for a figure).
    #[arg(long)]
    out: Option<PathBuf>,
    /// The size in pixels, WIDTHxHEIGHT; each figure has its own default.
    #[arg(long)]
    size: Option<String>,
    /// With `list`: print the table as JSON.
    #[arg(long)]
    json: bool,
}

/// `--view`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ViewArg {
    /// The plane figure.
    #[value(name = "2d")]
    Plane,
    /// The surface U_t.
    #[value(name = "3d")]
    Surface,
}

/// `--heat-scale`: the heatmap's scaling.
#[derive(Clone, Copy, ValueEnum)]
enum HeatScaleArg {
    /// Logarithmic in the height above the minimum.
    Log,
    /// Linear, saturating at a percentile of the values.
    Clamped,
}

impl From<HeatScaleArg> for HeatScaling {
    fn from(scale: HeatScaleArg) -> Self {
        match scale {
            HeatScaleArg::Log => Self::Log,
            HeatScaleArg::Clamped => Self::Clamped,
        }
    }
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

/// The arguments with each negative number in exponent form (`-1e-5`) written out in decimals
/// (`-0.00001`, the same f64: Rust prints the shortest decimal that reads back to it). clap takes
/// a negative number for a value, not a flag, only in decimals: `apf field SCENE 1 -1e-5` was
/// refused with "unexpected argument '-1'".
fn plain_negative_numbers(args: impl Iterator<Item = OsString>) -> Vec<OsString> {
    args.map(|arg| {
        let Some(text) = arg.to_str() else {
            return arg;
        };
        let exponent_form = text.starts_with('-')
            && text[1..].starts_with(|c: char| c.is_ascii_digit() || c == '.')
            && text.contains(['e', 'E']);
        match text.parse::<f64>() {
            Ok(value) if exponent_form && value.is_finite() => OsString::from(value.to_string()),
            _ => arg,
        }
    })
    .collect()
}

/// A usage error of clap in one line, as every other refusal: its message and its tips, without
/// the usage block (`apf help COMMAND` prints that).
fn usage_error_line(error: &clap::Error) -> String {
    let text = error.render().to_string();
    let lines = text
        .lines()
        .take_while(|line| !line.starts_with("Usage:"))
        .map(str::trim)
        .filter(|line| !line.is_empty() && !line.starts_with("For more information"))
        .map(|line| line.strip_prefix("error: ").unwrap_or(line));
    // The message, with the list that follows a colon ("not provided:\n  <SCENE>"), then tips.
    let (mut message, mut tips) = (String::new(), Vec::new());
    for line in lines {
        if line.starts_with("tip:") {
            tips.push(line);
        } else if message.is_empty() || message.ends_with(':') || line.starts_with('[') {
            if !message.is_empty() {
                message.push(' ');
            }
            message.push_str(line);
        } else {
            message.push_str(", ");
            message.push_str(line);
        }
    }
    if message.is_empty() {
        message.push_str("the arguments are not valid");
    }
    let message = if tips.is_empty() {
        message
    } else {
        format!("{message} ({})", tips.join("; "))
    };
    apf_core::text::sanitize_message(&format!("{message}; see `apf help`"))
}

fn main() -> ExitCode {
    // A bug must still end in one line, never a backtrace.
    std::panic::set_hook(Box::new(|info| {
        let message = apf_core::text::sanitize(&info.to_string(), 400);
        let _ = writeln!(std::io::stderr(), "apf: internal error: {message}");
    }));
    let cli = match Cli::try_parse_from(plain_negative_numbers(std::env::args_os())) {
        Ok(cli) => cli,
        Err(error) if !error.use_stderr() => {
            // --help and --version: clap's own text, on standard output.
            let _ = error.print();
            return ExitCode::SUCCESS;
        }
        Err(error) => {
            let _ = writeln!(std::io::stderr(), "apf: {}", usage_error_line(&error));
            return ExitCode::from(2);
        }
    };
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        // The reader went away (`apf presets | head -1`): end quietly, as `cat` does.
        Err(CliError::ClosedPipe) => ExitCode::SUCCESS,
        Err(error) => {
            // Whatever the user typed (a preset name, a path) cannot break the one line.
            let message = apf_core::text::sanitize_message(&error.to_string());
            let _ = writeln!(std::io::stderr(), "apf: {message}");
            ExitCode::from(error.exit_code())
        }
    }
}

fn run(command: Command) -> Result<(), CliError> {
    match command {
        Command::Analyze {
            scene,
            no_onset,
            at,
        } => run_analyze(&scene, no_onset, at),
        Command::Simulate { scene, model, csv } => run_simulate(&scene, model, csv.as_deref()),
        Command::Sweep {
            scene,
            param,
            from,
            to,
            count,
            model,
            out,
        } => run_sweep(&scene, &param, from, to, count, model, out.as_deref()),
        Command::Render(args) => run_render(args),
        Command::Figure(args) => run_figure(args),
        Command::Field {
            scene,
            coordinates,
            points,
            at,
        } => field::run(&scene, &coordinates, points.as_deref(), at),
        Command::Presets => run_presets(),
        Command::Preset { name } => run_preset(&name),
        Command::Bench {
            grid,
            levels,
            streamlines,
            repeat,
            preset,
        } => run_bench(grid, levels, streamlines, repeat, preset.as_deref()),
    }
}

/// `apf analyze`: the analysis of the scene at `path` as JSON, the numeric onset unless
/// `no_onset`.
fn run_analyze(path: &Path, no_onset: bool, at: f64) -> Result<(), CliError> {
    let scene = io::frozen_at(&load_scene(path)?, at, path)?;
    let options = AnalysisOptions {
        onset: (!no_onset).then(Default::default),
        ..AnalysisOptions::default()
    };
    let report = analysis::analyze(&scene, options).map_err(|e| CliError::scene(path, e))?;
    print(&report.to_json_pretty().map_err(CliError::internal)?)
}

/// `apf simulate`: one run of the robot as JSON, and its path as CSV into `csv` when given
/// (on standard output, in place of the JSON, when `csv` is `-`).
fn run_simulate(path: &Path, model: ModelArg, csv: Option<&Path>) -> Result<(), CliError> {
    let to_stdout = csv == Some(Path::new("-"));
    if let Some(csv) = csv.filter(|_| !to_stdout) {
        check_not_input("--csv", csv, &[path])?;
    }
    let scene = load_scene(path)?;
    let field = Field::new(&scene).map_err(|e| CliError::scene(path, e))?;
    let run = sim::simulate(&field, &scene.robot, model.into());
    match csv {
        // `-` is standard output, as for the scene: the CSV goes there, in place of the JSON.
        Some(_) if to_stdout => return print(run.to_csv(&field).trim_end()),
        Some(csv) => write_file(csv, run.to_csv(&field).as_bytes())?,
        None => {}
    }
    print(&serde_json::to_string_pretty(&run).map_err(CliError::internal)?)
}

/// `apf sweep`: `count` runs with `param` from `from` to `to`, printed or written to `out`; an
/// error after writing the finished rows when Ctrl-C stopped it.
fn run_sweep(
    path: &Path,
    param: &str,
    from: f64,
    to: f64,
    count: usize,
    model: ModelArg,
    out: Option<&Path>,
) -> Result<(), CliError> {
    if let Some(out) = out {
        check_not_input("--out", out, &[path])?;
        sweep::check_extension(out)?;
    }
    let scene = load_scene(path)?;
    let outcome = sweep::run(path, &scene, param, from, to, count, model.into())?;
    sweep::write(param, &outcome.rows, out)?;
    if outcome.interrupted {
        return Err(CliError::Interrupted {
            finished: outcome.rows.len(),
            total: count,
        });
    }
    Ok(())
}

/// `apf render`: the figure of the scene as SVG or PNG, by the extension of `--out`.
fn run_render(args: RenderArgs) -> Result<(), CliError> {
    let RenderArgs {
        scene: path,
        out,
        layers,
        size,
        title,
        sweep,
        from,
        to,
        count,
        model,
        heat_scale,
        view,
        azimuth,
        elevation,
        clip,
    } = args;
    check_not_input("--out", &out, &[&path])?;
    if view == ViewArg::Plane && (azimuth.is_some() || elevation.is_some() || clip.is_some()) {
        return Err(CliError::Usage(
            "--azimuth, --elevation and --clip apply to --view 3d only".to_owned(),
        ));
    }
    let clip = clip.as_deref().map(parse_clip).transpose()?;
    if !matches!(
        out.extension().and_then(|e| e.to_str()),
        Some("svg" | "png")
    ) {
        return Err(CliError::Usage(format!(
            "--out {}: the file must end in .svg or .png",
            out.display()
        )));
    }
    let scene = load_scene(&path)?;
    let (width, height) = apf_figure::parse_size(&size).map_err(|e| CliError::figure(&path, e))?;
    let layers = apf_figure::Layers::parse(&layers).map_err(|e| CliError::figure(&path, e))?;
    let family = match (sweep, from, to, count) {
        (Some(param), Some(from), Some(to), Some(count)) => Some(
            apf_figure::PathFamily::simulate(&scene, &param, from, to, count, model.into())
                .map_err(|e| CliError::figure(&path, e))?,
        ),
        _ => None,
    };
    let heat_scale = apf_figure::HeatmapScale::Fitted(heat_scale.into());
    let svg = if view == ViewArg::Surface {
        let camera = apf_figure::Camera {
            azimuth: azimuth.unwrap_or(apf_figure::camera::DEFAULT_AZIMUTH),
            elevation: elevation.unwrap_or(apf_figure::camera::DEFAULT_ELEVATION),
        };
        let figure = apf_figure::SurfaceFigure {
            width,
            height,
            layers,
            camera,
            clip: clip.unwrap_or_default(),
            title,
            family,
            heat_scale,
            ..Default::default()
        };
        apf_figure::surface_svg(&scene, &figure)
    } else {
        let figure = apf_figure::Figure {
            width,
            height,
            layers,
            title,
            family,
            heat_scale,
            ..Default::default()
        };
        apf_figure::figure_svg(&scene, &figure)
    }
    .map_err(|e| CliError::figure(&path, e))?;
    // The extension was checked before the work.
    let bytes = if out.extension().is_some_and(|e| e == "png") {
        apf_figure::svg_to_png(&svg).map_err(|e| CliError::figure(&path, e))?
    } else {
        svg.into_bytes()
    };
    write_file(&out, &bytes)
}

/// `--clip`: a height of U_t, or `none`.
fn parse_clip(text: &str) -> Result<apf_figure::SurfaceClip, CliError> {
    if text.trim() == "none" {
        return Ok(apf_figure::SurfaceClip::None);
    }
    text.trim()
        .parse::<f64>()
        .map(apf_figure::SurfaceClip::At)
        .map_err(|_| {
            CliError::Usage(format!(
                "--clip: `{text}` is not a height of U_t (a number) or `none`"
            ))
        })
}

/// `apf figure`: `list` (`--json`), or the figure `id` written to `--out`.
fn run_figure(args: FigureArgs) -> Result<(), CliError> {
    let FigureArgs {
        id,
        out,
        size,
        json,
    } = args;
    if id == "list" {
        if out.is_some() || size.is_some() {
            return Err(CliError::Usage(
                "--out, --size: `apf figure list` writes no file; give a figure's ID".to_owned(),
            ));
        }
        return figure::list(json);
    }
    if json {
        return Err(CliError::Usage(
            "--json: applies to `apf figure list` only".to_owned(),
        ));
    }
    figure::write(&id, out.as_deref(), size.as_deref())
}

/// `apf presets`: one line per preset, its name and its description.
fn run_presets() -> Result<(), CliError> {
    let list: Vec<String> = presets::PRESETS
        .iter()
        .map(|preset| format!("{:<28} {}", preset.name, preset.description))
        .collect();
    print(&list.join("\n"))
}

/// `apf preset`: the scene JSON of preset `name`, as stored.
fn run_preset(name: &str) -> Result<(), CliError> {
    let preset = presets::preset(name).ok_or_else(|| CliError::UnknownPreset(name.to_owned()))?;
    print_raw(preset.json)
}

/// `apf bench`: the median timings of a full refresh of the paper scene, as JSON.
fn run_bench(
    grid: usize,
    levels: usize,
    streamlines: usize,
    repeat: usize,
    preset: Option<&str>,
) -> Result<(), CliError> {
    let scene = match preset {
        None => apf_core::Scene::paper_default(),
        Some(name) => presets::preset(name)
            .ok_or_else(|| {
                CliError::Usage(format!(
                    "--preset: no preset `{}` (see `apf presets`)",
                    apf_core::text::sanitize(name, 80)
                ))
            })?
            .scene()
            .map_err(CliError::internal)?,
    };
    let report = bench::run(&scene, grid, levels, streamlines, repeat)?;
    print(&serde_json::to_string_pretty(&report).map_err(CliError::internal)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_numbers_in_exponent_form_are_values() {
        let args = [
            "apf", "field", "s.json", "1", "-1e-5", "-2.5E3", "-x", "-1e400", "--at",
        ];
        let plain = plain_negative_numbers(args.iter().map(OsString::from));
        let plain: Vec<&str> = plain.iter().map(|a| a.to_str().expect("text")).collect();
        assert_eq!(
            plain,
            [
                "apf", "field", "s.json", "1", "-0.00001", "-2500", "-x", "-1e400", "--at"
            ]
        );
        let cli = Cli::try_parse_from(plain_negative_numbers(
            ["apf", "field", "s.json", "1", "-1e-5"]
                .iter()
                .map(OsString::from),
        ))
        .expect("parses");
        let Command::Field { coordinates, .. } = cli.command else {
            panic!("not field");
        };
        assert_eq!(coordinates, [1.0, -1e-5]);
    }

    #[test]
    fn render_takes_the_viewers_default_heat_scale() {
        let cli = Cli::try_parse_from(["apf", "render", "scene.json", "--out", "fig.svg"])
            .expect("parses");
        let Command::Render(args) = cli.command else {
            panic!("not render");
        };
        assert_eq!(HeatScaling::from(args.heat_scale), HeatScaling::default());
        let cli = Cli::try_parse_from([
            "apf",
            "render",
            "scene.json",
            "--out",
            "fig.svg",
            "--heat-scale",
            "clamped",
        ])
        .expect("parses");
        let Command::Render(args) = cli.command else {
            panic!("not render");
        };
        assert_eq!(HeatScaling::from(args.heat_scale), HeatScaling::Clamped);
    }
}
