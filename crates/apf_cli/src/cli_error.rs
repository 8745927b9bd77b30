//! The CLI's errors: each prints as one line naming the file, the field and the problem.

use std::fmt;
use std::path::Path;

use apf_core::SceneError;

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
    /// A bug: serialisation failed.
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

    /// A figure that cannot be drawn for the scene in `path`.
    pub fn figure(path: &Path, error: apf_figure::FigureError) -> Self {
        use apf_figure::FigureError;
        match error {
            FigureError::Scene(error) => Self::scene(path, error),
            FigureError::Sweep(error @ apf_core::sweep::SweepError::Scene { .. }) => {
                Self::sweep(path, error)
            }
            FigureError::Render(message) => Self::Internal(message),
            other => Self::Usage(other.to_string()),
        }
    }

    /// A sweep that cannot run on the scene in `path`: a member's invalid scene names the file.
    pub fn sweep(path: &Path, error: apf_core::sweep::SweepError) -> Self {
        match error {
            apf_core::sweep::SweepError::Scene { .. } => {
                Self::Usage(format!("{}: {error}", path.display()))
            }
            other => Self::Usage(other.to_string()),
        }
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
            Self::Scene { path, error } if path.is_empty() => write!(f, "{error}"),
            Self::Scene { path, error } => write!(f, "{path}: {error}"),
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
