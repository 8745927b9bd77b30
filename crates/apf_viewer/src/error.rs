//! The viewer's errors: typed, each shown as one line in the status bar. The scene the user had
//! is never changed by a command that fails.

use apf_core::SceneError;
use apf_core::edit::EditError;

/// Why a command could not be carried out.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ViewerError {
    /// An edit would make the scene invalid.
    #[error(transparent)]
    Edit(#[from] EditError),
    /// Scene text (a file, pasted JSON, stored state) is not a valid scene.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// A `#scene=` share link cannot be read.
    #[error("share link: {0}")]
    ShareLink(String),
    /// A sweep cannot start or stopped at a member.
    #[error("sweep: {0}")]
    Sweep(String),
    /// The figure cannot be made.
    #[error("export: {0}")]
    Figure(#[from] apf_figure::FigureError),
    /// An export has nothing to export, or the file could not be delivered.
    #[error("export: {0}")]
    Export(String),
    /// The file picker could not open.
    #[error("import: {0}")]
    Import(String),
}
