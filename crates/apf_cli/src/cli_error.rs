//! The CLI's errors: each prints as one line naming the file, the field and the problem.

use std::fmt;
use std::path::Path;

use apf_core::SceneError;
use apf_core::sweep::SweepError;
use apf_figure::FigureError;

/// An error that ends the command.
#[derive(Debug)]
pub enum CliError {
    /// A file could not be read or written.
    Io {
        /// The file.
        path: String,
        /// What the OS said.
        message: String,
    },
    /// The scene file is invalid.
    Scene {
        /// The file (empty when not from a file).
        path: String,
        /// The field and the problem.
        error: SceneError,
    },
    /// No preset has this name.
    UnknownPreset(String),
    /// A bad option value.
    Usage(String),
    /// A bug: serialisation failed, or a figure that was drawn failed to rasterise or encode.
    Internal(String),
    /// Standard output was closed by its reader (`apf presets | head -1`); the process ends
    /// quietly with status 0.
    ClosedPipe,
    /// Ctrl-C stopped a sweep; the finished rows were written.
    Interrupted {
        /// The runs finished and written.
        finished: usize,
        /// The runs asked for.
        total: usize,
    },
}

impl CliError {
    /// A read failure of `path`.
    pub fn read(path: &Path, error: &std::io::Error) -> Self {
        Self::Io {
            path: path.display().to_string(),
            message: format!("cannot read the file: {error}"),
        }
    }

    /// A write failure of `path`.
    pub fn write(path: &Path, error: &std::io::Error) -> Self {
        Self::Io {
            path: path.display().to_string(),
            message: format!("cannot write the file: {error}"),
        }
    }

    /// An invalid scene in `path`.
    pub fn scene(path: &Path, error: SceneError) -> Self {
        Self::Scene {
            path: path.display().to_string(),
            error,
        }
    }

    /// A figure that cannot be drawn for the scene in `path`, in the words of `apf render`'s
    /// flags. Errors about the input ([`FigureError::is_input_error`]) exit with 2; a failure to
    /// draw the asked figure (rasterising or encoding the PNG) exits with 1.
    pub fn figure(path: &Path, error: FigureError) -> Self {
        if !error.is_input_error() {
            return Self::Internal(error.to_string());
        }
        let flag = match &error {
            FigureError::Scene(scene) => return Self::scene(path, scene.clone()),
            FigureError::Sweep(sweep) => return Self::sweep(path, "--sweep", sweep.clone()),
            FigureError::UnknownLayer(_) => "--layers",
            FigureError::BadSize(_) => "--size",
            FigureError::TooManyPaths(_) => "--count",
            FigureError::BadView { field, .. } => return Self::view(field, &error),
            FigureError::UnknownFigure(_) => return Self::Usage(error.problem()),
            FigureError::Render(_) => return Self::Internal(error.to_string()),
        };
        Self::Usage(format!("{flag}: {}", error.problem()))
    }

    /// A view option of `apf render --view 3d` out of range, under its flag (`--azimuth`,
    /// `--elevation`, `--clip`).
    fn view(field: &str, error: &FigureError) -> Self {
        Self::Usage(format!("--{field}: {}", error.problem()))
    }

    /// A figure of the paper that cannot be drawn: a bad `--size` or an unknown ID exit with 2;
    /// anything else is a bug of the figure's definition (its presets are valid) and exits
    /// with 1, naming the figure.
    pub fn paper_figure(id: &str, error: FigureError) -> Self {
        match &error {
            FigureError::BadSize(_) => Self::Usage(format!("--size: {}", error.problem())),
            FigureError::UnknownFigure(_) => Self::Usage(error.problem()),
            _ => Self::Internal(format!("figure {id}: {error}")),
        }
    }

    /// A sweep that cannot run on the scene in `path`, in the words of the command's flags:
    /// `param_flag` is the option that gave the parameter path (`--param` for `apf sweep`,
    /// `--sweep` for `apf render`). A member's invalid scene names the file.
    pub fn sweep(path: &Path, param_flag: &str, error: SweepError) -> Self {
        Self::Usage(match &error {
            SweepError::BadPath { path, problem } => format!("{param_flag} {path}: {problem}"),
            SweepError::BadCount(_) | SweepError::TooMuchWork { .. } => {
                format!("--count: {}", error.problem())
            }
            SweepError::BadBounds(_) => format!("--from, --to: {}", error.problem()),
            SweepError::Scene { .. } => format!("{}: {error}", path.display()),
        })
    }

    /// A bug in serialisation.
    pub fn internal(error: impl fmt::Display) -> Self {
        Self::Internal(error.to_string())
    }

    /// 2 for bad input, 1 for internal errors, 130 after Ctrl-C (as shells report SIGINT), 0 for
    /// a closed pipe.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Internal(_) => 1,
            Self::Interrupted { .. } => 130,
            Self::ClosedPipe => 0,
            _ => 2,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, message } => write!(f, "{path}: {message}"),
            Self::Scene { path, error } if path.is_empty() => write!(f, "{}", plain(error)),
            Self::Scene { path, error } => write!(f, "{path}: {}", plain(error)),
            Self::UnknownPreset(name) => {
                write!(f, "unknown preset `{name}`; `apf presets` lists them")
            }
            Self::Usage(message) => write!(f, "{message}"),
            Self::Internal(message) => write!(f, "internal error: {message}"),
            Self::ClosedPipe => write!(f, "standard output was closed"),
            Self::Interrupted { finished, total } => write!(
                f,
                "interrupted: {finished} of {total} runs finished and written"
            ),
        }
    }
}

/// A scene error with its JSON syntax in plain words (as the viewer says it), after the field
/// it is in (`scene` for the top level: every scene message of the CLI names one); the rest as
/// the core wrote it.
fn plain(error: &SceneError) -> String {
    match error {
        SceneError::Syntax { field, message } => {
            match apf_core::text::plain_json_syntax(field, message) {
                Some(words) => format!("{field}: {words}"),
                None => error.to_string(),
            }
        }
        _ => error.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use apf_core::Scene;

    fn figure(error: FigureError) -> (u8, String) {
        let error = CliError::figure(Path::new("scene.json"), error);
        (error.exit_code(), error.to_string())
    }

    #[test]
    fn figure_errors_about_the_input_exit_2_and_failed_renderings_1() {
        let scene = Scene::from_json(r#"{"goal": {"position": [0, 0], "sigma": -1}}"#)
            .expect_err("invalid");
        assert_eq!(
            figure(FigureError::Scene(scene)),
            (
                2,
                "scene.json: goal.sigma: must be a finite number greater than zero, got -1"
                    .to_owned()
            )
        );
        let layers = apf_figure::Layers::parse("colour").expect_err("unknown");
        assert_eq!(figure(layers).0, 2);
        let size = apf_figure::parse_size("8000x8000").expect_err("too large");
        assert_eq!(
            figure(size),
            (
                2,
                "--size: at most 16000000 pixels (e.g. 4000x4000) are drawn, got 8000x8000 = 64000000"
                    .to_owned()
            )
        );
        assert_eq!(
            figure(FigureError::TooManyPaths(501)),
            (
                2,
                "--count: must be between 1 and 500 (the paths a figure draws), got 501".to_owned()
            )
        );
        assert_eq!(
            figure(FigureError::Render("empty image".to_owned())),
            (
                1,
                "internal error: rendering the PNG failed: empty image".to_owned()
            )
        );
    }

    #[test]
    fn view_and_paper_figure_errors_name_their_flags() {
        let elevation = apf_figure::Camera::new(0.0, 120.0).expect_err("too high");
        assert_eq!(
            figure(elevation),
            (
                2,
                "--elevation: must be between 0 and 90 degrees, got 120".to_owned()
            )
        );
        let unknown = FigureError::UnknownFigure("9".to_owned());
        let error = CliError::paper_figure("9", unknown);
        assert_eq!(error.exit_code(), 2);
        assert!(
            error
                .to_string()
                .starts_with("unknown figure `9`; the figures are 1a, 1b, "),
            "{error}"
        );
        let size = apf_figure::parse_size("10x10").expect_err("too small");
        assert_eq!(
            CliError::paper_figure("2a", size).to_string(),
            "--size: each side must be between 200 and 8000 pixels, got 10x10"
        );
        let bug = CliError::paper_figure("2a", FigureError::Render("x".to_owned()));
        assert_eq!(bug.exit_code(), 1);
        assert_eq!(
            bug.to_string(),
            "internal error: figure 2a: rendering the PNG failed: x"
        );
    }

    #[test]
    fn sweep_errors_name_the_flag_that_gave_the_value() {
        let scene = Scene::paper_default();
        let file = Path::new("scene.json");
        let bad_path = apf_core::sweep::apply_parameter(&scene, "robot.strat.1", 1.0)
            .expect_err("no such field");
        assert_eq!(
            CliError::sweep(file, "--param", bad_path.clone()).to_string(),
            "--param robot.strat.1: `robot` has no field `strat`"
        );
        assert_eq!(
            CliError::figure(file, FigureError::Sweep(bad_path)).to_string(),
            "--sweep robot.strat.1: `robot` has no field `strat`"
        );
        let count = apf_core::sweep::sweep_values(0.0, 1.0, 0).expect_err("no runs");
        assert_eq!(
            CliError::sweep(file, "--param", count).to_string(),
            "--count: must be between 1 and 100000, got 0"
        );
        let bounds = apf_core::sweep::sweep_values(f64::INFINITY, 1.0, 2).expect_err("infinite");
        assert_eq!(
            CliError::sweep(file, "--param", bounds).to_string(),
            "--from, --to: must be finite numbers, got inf and 1"
        );
        let member = apf_core::sweep::apply_parameter(&scene, "goal.sigma", -1.0)
            .expect_err("invalid member");
        let member = CliError::sweep(file, "--param", member);
        assert_eq!(member.exit_code(), 2);
        assert!(
            member
                .to_string()
                .starts_with("scene.json: goal.sigma = -1: goal.sigma: must be"),
            "{member}"
        );
    }
}
