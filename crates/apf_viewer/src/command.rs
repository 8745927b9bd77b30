//! What the toolbar, the panels, the canvas and the keyboard ask for. They read the frame's
//! [`crate::context::ViewerContext`] and push commands into a [`CommandQueue`]; the app carries
//! the queue out at the end of the frame, so that every part of a frame sees the same state.
//!
//! The commands are split by what they change: the document (undoable), the view, the settings,
//! the playback, files, background jobs and the UI's own state.

use apf_core::{DVec2, Scene};

use crate::canvas::Tool;
use crate::document::DocumentEdit;
use crate::export::FigureFormat;
use crate::history::EditGroup;
use crate::lesson::LessonState;
use crate::session::Selection;
use crate::settings::{Settings, View};
use crate::sweep::SweepSettings;

/// A change of the document: undoable.
#[derive(Clone, Debug, PartialEq)]
pub enum DocumentCommand {
    /// An edit; the edits of one gesture (`group`) make one undo step.
    Edit {
        /// The edit.
        edit: DocumentEdit,
        /// The drag or widget that made it.
        group: Option<EditGroup>,
    },
    /// Load a whole new scene (preset, import, link): one undo step, then fit the view.
    Load(Box<Scene>),
    /// Parse scene text and load it; on failure the message is shown and the scene kept.
    LoadText(String),
    /// Undo the last step.
    Undo,
    /// Redo the last undone step.
    Redo,
}

/// A change of what is looked at.
#[derive(Clone, Debug, PartialEq)]
pub enum ViewCommand {
    /// Fit the view to the scene.
    Fit,
    /// Set the camera.
    SetView(View),
    /// Select an element, or nothing.
    Select(Option<Selection>),
    /// Choose what a drag on empty canvas does.
    SetTool(Tool),
    /// Set or clear the free cross-section line.
    SetSection(Option<[DVec2; 2]>),
    /// Set the 3D view's camera (clamped to its ranges).
    SetOrbit(crate::settings::Orbit),
    /// Show the plane, the surface or both.
    SetViewMode(crate::settings::ViewMode),
}

/// Playback of the simulated run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PlaybackCommand {
    /// Start or pause.
    TogglePlay,
    /// Go back to t = 0 and pause.
    Reset,
    /// Jump to simulated time t and pause.
    Seek(f64),
    /// Move forward by this many simulated seconds (one control tick) and pause.
    Step(f64),
}

/// Files in and out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IoCommand {
    /// Export the scene as a JSON download.
    ExportScene,
    /// Export the figure of the scene (the `apf render` figure of the visible layers).
    ExportFigure(FigureFormat),
    /// Export figure `id` of the paper (as `apf figure ID --out FILE`).
    ExportPaperFigure(&'static str, FigureFormat),
    /// Export the path of the shown run as CSV.
    ExportPathCsv,
    /// Export the rows of the sweep as CSV.
    ExportSweepCsv,
    /// Open the upload dialog (web) or the paste window (native).
    Import,
    /// Copy the share link of the scene.
    CopyShareLink,
}

/// Background work.
#[derive(Clone, Debug, PartialEq)]
pub enum JobCommand {
    /// Start a sweep of the current scene with these settings (they become the panel's).
    StartSweep(SweepSettings),
    /// Drop the sweep and its overlay.
    ClearSweep,
    /// Bring the plots of this attractor up to date, with its bifurcation diagram (the plots
    /// panel asks each frame it is shown).
    RequestPlots(usize),
}

/// The UI's own state: windows and messages.
#[derive(Clone, Debug, PartialEq)]
pub enum UiCommand {
    /// Show or hide the paste window.
    TogglePaste,
    /// The paste window's text as typed.
    SetPasteText(String),
    /// Open or close the panel's bottom sheet (narrow screens).
    ToggleSheet,
    /// Opens or closes the help window.
    ToggleHelp,
    /// Unfolds or folds the legend of a compact canvas.
    ToggleLegend,
    /// Closes the help window and remembers that the first-visit introduction was read.
    CloseHelp,
    /// Hide the error line.
    DismissError,
    /// Say in the error line that a typed value was refused: the field and why.
    RefuseTyped(String),
    /// Say in the error line that a share link named a robot model there is not (after its
    /// scene was loaded, which clears the line).
    UnknownLinkModel(String),
    /// Hide the notice line.
    DismissNotice,
    /// Show this in the notice line (what a loaded preset is, for instance).
    ShowNotice(String),
    /// Open or close the lesson, at a step.
    Lesson(LessonState),
    /// Remember the size a placement of the side panel was resized to.
    PanelSize {
        /// The placement: "side" (its width), "below" or "sheet" (their heights).
        panel: &'static str,
        /// Its size in points.
        size: f32,
    },
    /// Open or close a section of the side panel, by its title.
    SideSection {
        /// The section's title.
        title: &'static str,
        /// Whether it is to be open.
        open: bool,
    },
}

/// Anything the UI asks for.
#[must_use]
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Change the document.
    Document(DocumentCommand),
    /// Change the view.
    View(ViewCommand),
    /// Replace the persisted settings by an edited copy.
    Settings(Box<Settings>),
    /// Control the playback.
    Playback(PlaybackCommand),
    /// Import or export.
    Io(IoCommand),
    /// Start or stop background work.
    Job(JobCommand),
    /// Change the UI's own state.
    Ui(UiCommand),
}

impl From<DocumentCommand> for Command {
    fn from(command: DocumentCommand) -> Self {
        Self::Document(command)
    }
}

impl From<ViewCommand> for Command {
    fn from(command: ViewCommand) -> Self {
        Self::View(command)
    }
}

impl From<Settings> for Command {
    fn from(settings: Settings) -> Self {
        Self::Settings(Box::new(settings))
    }
}

impl From<PlaybackCommand> for Command {
    fn from(command: PlaybackCommand) -> Self {
        Self::Playback(command)
    }
}

impl From<IoCommand> for Command {
    fn from(command: IoCommand) -> Self {
        Self::Io(command)
    }
}

impl From<JobCommand> for Command {
    fn from(command: JobCommand) -> Self {
        Self::Job(command)
    }
}

impl From<UiCommand> for Command {
    fn from(command: UiCommand) -> Self {
        Self::Ui(command)
    }
}

impl DocumentCommand {
    /// An edit that is its own undo step.
    pub fn edit(edit: DocumentEdit) -> Self {
        Self::Edit { edit, group: None }
    }
}

/// The commands of one frame, in the order they were pushed.
#[derive(Debug, Default)]
pub struct CommandQueue {
    commands: Vec<Command>,
}

impl CommandQueue {
    /// Queues a command.
    pub fn push(&mut self, command: impl Into<Command>) {
        self.commands.push(command.into());
    }

    /// Takes every queued command, oldest first.
    pub fn drain(&mut self) -> Vec<Command> {
        std::mem::take(&mut self.commands)
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.commands.is_empty()
    }
}
