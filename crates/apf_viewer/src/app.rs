//! The app: one persisted [`State`] (the scene, the view and the settings), the undo history,
//! the runtime caches beside it, and the deferred [`Command`]s that every edit goes through.

use apf_core::analysis::LevelSpacing;
use apf_core::sim::Model;
use apf_core::{DVec2, Field, Scene};
use serde::{Deserialize, Serialize};
use web_time::Instant;

use crate::canvas::{self, ViewTransform};
use crate::compute::{Cache, Detail, HeatScale};
use crate::export::{self, ExportFile, FigureFormat};
use crate::lesson::LessonState;
use crate::panels;
use crate::platform::{self, Delivery, Inbox};
use crate::share;
use crate::sweep::{SweepJob, SweepSettings};

/// The eframe storage key of [`State`], stored as JSON.
pub const STORAGE_KEY: &str = "apf_lab_state";

/// The most scenes kept for undo.
const HISTORY_LIMIT: usize = 200;

/// The default fonts, with Hack after Ubuntu-Light in the proportional family: Hack has the
/// glyphs of the paper's notation that Ubuntu-Light lacks (∇, ‖, the combining tilde of α̃).
pub fn install_fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        family.insert(1.min(family.len()), "Hack".to_owned());
    }
    ctx.set_fonts(fonts);
}

/// Which layers the canvas draws.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Layers {
    /// The heatmap of U_t.
    pub heatmap: bool,
    /// The isolines.
    pub isolines: bool,
    /// The gradient streamlines.
    pub streamlines: bool,
    /// The obstacles with R_o*.
    pub obstacles: bool,
    /// The attractors with R_a*.
    pub attractors: bool,
    /// The goal and the start.
    pub goal_start: bool,
    /// The robot's path and footprint.
    pub robot: bool,
    /// The holonomic comparison path.
    pub holonomic: bool,
    /// The critical points.
    pub critical_points: bool,
    /// The x' axis with x̃'.
    pub axis: bool,
}

impl Default for Layers {
    fn default() -> Self {
        Self {
            heatmap: true,
            isolines: true,
            streamlines: true,
            obstacles: true,
            attractors: true,
            goal_start: true,
            robot: true,
            holonomic: true,
            critical_points: true,
            axis: true,
        }
    }
}

/// The part of the view that persists: where the camera looks, in world metres.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct View {
    /// The world point at the centre of the canvas.
    pub center: DVec2,
    /// Screen points per metre; 0 means "fit on the next frame".
    pub scale: f64,
}

impl Default for View {
    fn default() -> Self {
        Self {
            center: DVec2::ZERO,
            scale: 0.0,
        }
    }
}

/// Everything that persists across reloads. Caches live in [`App`], beside it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct State {
    /// The scene being edited.
    pub scene: Scene,
    /// The camera.
    pub view: View,
    /// The visible layers.
    pub layers: Layers,
    /// The heatmap scaling.
    pub heat_scale: HeatScale,
    /// The number of isolines.
    pub isoline_count: usize,
    /// Their spacing.
    pub level_spacing: LevelSpacing,
    /// The robot model shown on the timeline and reported.
    pub model: Model,
    /// The playback speed multiplier.
    pub speed: f64,
    /// The attractor the α_a slider controls.
    pub slider_attractor: usize,
    /// The design rule's distance R, in metres.
    pub design_distance: f64,
    /// The design rule's percentage p.
    pub design_percent: f64,
    /// The size of exported figures, in pixels.
    #[serde(deserialize_with = "or_default")]
    pub export_size: [u32; 2],
    /// The sweep panel's settings.
    #[serde(deserialize_with = "or_default")]
    pub sweep: SweepSettings,
    /// Where the guided lesson is.
    #[serde(deserialize_with = "or_default")]
    pub lesson: LessonState,
    /// The free cross-section line drawn on the canvas, from and to, in metres.
    #[serde(deserialize_with = "or_default")]
    pub section: Option<[DVec2; 2]>,
}

/// Reads a stored setting, or its default when the stored value does not fit: one bad setting
/// must not cost the user the stored scene.
fn or_default<'de, D, T>(deserializer: D) -> Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de> + Default,
{
    let value = serde_json::Value::deserialize(deserializer)?;
    Ok(T::deserialize(value).unwrap_or_default())
}

impl Default for State {
    fn default() -> Self {
        Self {
            scene: Scene::paper_default(),
            view: View::default(),
            layers: Layers::default(),
            heat_scale: HeatScale::default(),
            isoline_count: 24,
            level_spacing: LevelSpacing::Quantile,
            model: Model::Unicycle,
            speed: 4.0,
            slider_attractor: 0,
            design_distance: 0.25,
            design_percent: 30.0,
            export_size: [1600, 1200],
            sweep: SweepSettings::default(),
            lesson: LessonState::default(),
            section: None,
        }
    }
}

/// A selectable scene element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selection {
    /// `scene.obstacles[i]`.
    Obstacle(usize),
    /// `scene.attractors[i]`.
    Attractor(usize),
}

/// A deferred action. Widgets return these; [`App::apply`] carries them out after the UI pass.
#[must_use]
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Replace the scene by an edited one. Edits with the same `group` during one pointer press
    /// (one drag) make a single undo step.
    Edit {
        /// The edited scene.
        scene: Box<Scene>,
        /// The widget or drag that made it.
        group: Option<egui::Id>,
    },
    /// Load a whole new scene (preset, import, link): one undo step, then fit the view.
    Load(Box<Scene>),
    /// Parse scene text and load it; on failure show the message and keep the scene.
    LoadText(String),
    /// Undo the last edit.
    Undo,
    /// Redo the last undone edit.
    Redo,
    /// Add an obstacle at a world point.
    AddObstacle(DVec2),
    /// Add an attractor at a world point.
    AddAttractor(DVec2),
    /// Delete an element.
    Delete(Selection),
    /// Select an element, or nothing.
    Select(Option<Selection>),
    /// Fit the view to the scene.
    Fit,
    /// Set the camera.
    SetView(View),
    /// Export the scene as a JSON download.
    Export,
    /// Open the upload dialog (web) or the paste window (native).
    Import,
    /// Copy the share link of the scene.
    CopyShareLink,
    /// Show or hide the paste window.
    TogglePaste,
    /// Start or pause the playback.
    TogglePlay,
    /// Go back to t = 0 and pause.
    ResetPlayback,
    /// Jump to simulated time t.
    Seek(f64),
    /// Export the figure of the scene (the `apf render` figure of the visible layers).
    ExportFigure(FigureFormat),
    /// Export the path of the shown run as CSV.
    ExportPathCsv,
    /// Export the rows of the sweep as CSV.
    ExportSweepCsv,
    /// Start a sweep of the current scene with these settings (they become the panel's).
    StartSweep(SweepSettings),
    /// Drop the sweep and its overlay.
    ClearSweep,
    /// Open or close the lesson, at a step.
    Lesson(LessonState),
    /// Set or clear the free cross-section line.
    SetSection(Option<[DVec2; 2]>),
}

/// A direction through the undo history.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Travel {
    /// Undo.
    Back,
    /// Redo.
    Forward,
}

/// Undo and redo stacks of whole scenes.
#[derive(Clone, Debug, Default)]
pub struct History {
    undo: Vec<Scene>,
    redo: Vec<Scene>,
}

impl History {
    fn push(&mut self, scene: Scene) {
        self.undo.push(scene);
        if self.undo.len() > HISTORY_LIMIT {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    /// Whether there is something to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is something to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}

/// Per-frame timing, measured with a clock in the viewer (never in the core).
#[derive(Clone, Debug, Default)]
pub struct FrameStats {
    /// The compute time of the last frame that recomputed something, in ms.
    pub compute_ms: f64,
    /// Recent compute times of frames that recomputed, in ms.
    pub recent_compute: Vec<f64>,
    /// Recent frame intervals, in seconds.
    pub recent_dt: Vec<f64>,
    /// The last frame's start.
    pub last_frame: Option<Instant>,
    /// The number of grid nodes along x and y last drawn.
    pub grid_nodes: [usize; 2],
    /// The time of the last onset step, in ms.
    pub onset_step_ms: f64,
    /// The longest time one frame spent on sweep runs, in ms, since the sweep started.
    pub sweep_step_ms: f64,
    /// Whether the last frame drew at the draft detail (so a refined frame must follow).
    pub draft: bool,
}

fn median(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied().unwrap_or(0.0)
}

fn push_window(values: &mut Vec<f64>, value: f64) {
    values.push(value);
    if values.len() > 120 {
        values.remove(0);
    }
}

impl FrameStats {
    /// The median compute time over recent recomputing frames, in ms.
    pub fn median_compute_ms(&self) -> f64 {
        median(&self.recent_compute)
    }

    /// Frames per second from the median recent frame interval, over active frames only (egui
    /// sleeps when nothing changes; gaps over 0.25 s are idle time, not frames).
    pub fn fps(&self) -> f64 {
        let active: Vec<f64> = self
            .recent_dt
            .iter()
            .copied()
            .filter(|dt| *dt < 0.25)
            .collect();
        let dt = median(&active);
        if dt > 0.0 { 1.0 / dt } else { 0.0 }
    }
}

/// The viewer app.
pub struct App {
    /// The persisted state.
    pub state: State,
    /// Undo/redo.
    pub history: History,
    /// Derived data, recomputed from `state`.
    pub cache: Cache,
    /// The selected element.
    pub selection: Option<Selection>,
    /// A notice shown until dismissed (e.g. "the stored state was corrupt").
    pub notice: Option<String>,
    /// The last error (bad input); the scene is left untouched.
    pub error: Option<String>,
    /// The playback time, in simulated seconds.
    pub time: f64,
    /// Whether the playback runs.
    pub playing: bool,
    /// Timing.
    pub frame: FrameStats,
    /// The transform of the last drawn canvas.
    pub transform: Option<ViewTransform>,
    /// Whether the user is dragging something (canvas marker, pan or a slider).
    pub interacting: bool,
    /// Runtime state of the canvas (the drag under way, the context-menu point).
    pub canvas: canvas::CanvasState,
    /// The paste window's text, when it is open.
    pub paste: Option<String>,
    /// The last share link made.
    pub share_link: Option<String>,
    /// The cursor's world position over the canvas.
    pub hover_world: Option<DVec2>,
    /// The sweep under way or finished.
    pub sweep: Option<SweepJob>,
    /// The name and size in bytes of the last file exported.
    pub last_export: Option<(String, usize)>,
    edit_group: Option<egui::Id>,
    fonts_installed: bool,
    inbox: Inbox,
    pending: Vec<Command>,
    ctx: Option<egui::Context>,
}

impl App {
    /// Creates the app from eframe's creation context: restores the stored state (or starts from
    /// the default scene with a notice when it is corrupt), then applies a `#scene=` fragment.
    pub fn new(cc: &eframe::CreationContext<'_>, fragment: Option<String>) -> Self {
        install_fonts(&cc.egui_ctx);
        let stored = cc.storage.and_then(|s| s.get_string(STORAGE_KEY));
        let mut app = Self::from_stored(stored.as_deref());
        if let Some(fragment) = fragment.filter(|f| share::has_scene(f)) {
            let _ = app.load_fragment(&fragment);
        }
        platform::watch_hash(&app.inbox, &cc.egui_ctx);
        app.ctx = Some(cc.egui_ctx.clone());
        app.fonts_installed = true;
        app
    }

    /// The app from stored state text (`None`: nothing stored). Corrupt or invalid stored state
    /// gives the default scene and a notice saying so.
    pub fn from_stored(stored: Option<&str>) -> Self {
        let (state, notice) = match stored {
            None => (State::default(), None),
            Some(text) => match serde_json::from_str::<State>(text) {
                Ok(state) => match Field::new(&state.scene) {
                    Ok(_) => (state, None),
                    Err(e) => (
                        State::default(),
                        Some(format!(
                            "The saved scene was invalid ({e}); starting from the default scene."
                        )),
                    ),
                },
                Err(e) => (
                    State::default(),
                    Some(format!(
                        "The saved state could not be read ({e}); starting from the default scene."
                    )),
                ),
            },
        };
        Self::with_state(state, notice)
    }

    /// The app with a given state.
    pub fn with_state(state: State, notice: Option<String>) -> Self {
        let mut app = Self {
            state,
            history: History::default(),
            cache: Cache::default(),
            selection: None,
            notice,
            error: None,
            time: 0.0,
            playing: false,
            frame: FrameStats::default(),
            transform: None,
            interacting: false,
            canvas: canvas::CanvasState::default(),
            paste: None,
            share_link: None,
            hover_world: None,
            sweep: None,
            last_export: None,
            edit_group: None,
            fonts_installed: false,
            inbox: Inbox::default(),
            pending: Vec::new(),
            ctx: None,
        };
        app.after_scene_change();
        app
    }

    /// Queues a command for the end of the frame.
    pub fn queue(&mut self, command: Command) {
        self.pending.push(command);
    }

    /// Loads scene text (file content or pasted JSON). On failure the message is shown and
    /// returned, and the scene is left untouched.
    pub fn load_text(&mut self, text: &str) -> Result<(), String> {
        let parsed = share::scene_from_text(text);
        self.load_parsed(parsed)
    }

    /// Loads the scene of a share-link fragment; on failure shows the message and keeps the scene.
    pub fn load_fragment(&mut self, fragment: &str) -> Result<(), String> {
        let parsed = share::scene_from_fragment(fragment);
        self.load_parsed(parsed)
    }

    fn load_parsed(&mut self, parsed: Result<Scene, String>) -> Result<(), String> {
        match parsed {
            Ok(scene) => {
                self.load(scene);
                Ok(())
            }
            Err(message) => {
                self.error = Some(message.clone());
                Err(message)
            }
        }
    }

    fn load(&mut self, scene: Scene) {
        if Field::new(&scene).is_err() {
            return;
        }
        if scene != self.state.scene {
            self.history
                .push(std::mem::replace(&mut self.state.scene, scene));
        }
        self.after_scene_change();
        self.state.view.scale = 0.0;
        self.time = 0.0;
        self.playing = false;
        self.error = None;
    }

    fn after_scene_change(&mut self) {
        self.cache.update_scene(&self.state.scene);
        let n_obstacles = self.state.scene.obstacles.len();
        let n_attractors = self.state.scene.attractors.len();
        self.selection = match self.selection {
            Some(Selection::Obstacle(i)) if i < n_obstacles => self.selection,
            Some(Selection::Attractor(i)) if i < n_attractors => self.selection,
            _ => None,
        };
        if self.state.slider_attractor >= n_attractors {
            self.state.slider_attractor = 0;
        }
    }

    fn edit(&mut self, scene: Scene, group: Option<egui::Id>) {
        if scene == self.state.scene {
            return;
        }
        if let Err(e) = Field::new(&scene) {
            self.error = Some(e.to_string());
            return;
        }
        let coalesce = group.is_some() && group == self.edit_group;
        let previous = std::mem::replace(&mut self.state.scene, scene);
        if !coalesce {
            self.history.push(previous);
        }
        self.edit_group = group;
        self.error = None;
        self.after_scene_change();
    }

    /// Carries out one command.
    pub fn apply(&mut self, command: Command) {
        match command {
            Command::Edit { scene, group } => self.edit(*scene, group),
            Command::Load(scene) => self.load(*scene),
            Command::LoadText(text) => {
                if self.load_text(&text).is_ok() {
                    self.paste = None;
                }
            }
            Command::Undo => self.travel(Travel::Back),
            Command::Redo => self.travel(Travel::Forward),
            Command::AddObstacle(at) => {
                let mut scene = self.state.scene.clone();
                let mut obstacle = scene
                    .obstacles
                    .last()
                    .cloned()
                    .unwrap_or_else(|| Scene::paper_default().obstacles[0].clone());
                obstacle.position = at;
                scene.obstacles.push(obstacle);
                let index = scene.obstacles.len() - 1;
                self.edit(scene, None);
                if self.state.scene.obstacles.len() == index + 1 {
                    self.selection = Some(Selection::Obstacle(index));
                }
            }
            Command::AddAttractor(at) => {
                let mut scene = self.state.scene.clone();
                let mut attractor = Scene::paper_default().attractors[0].clone();
                attractor.position = at;
                // A ratio needs α̃, which may not exist here; fall back to an absolute α.
                scene.attractors.push(attractor.clone());
                if Field::new(&scene).is_err() {
                    scene.attractors.pop();
                    attractor.alpha_ratio = None;
                    attractor.alpha = Some(0.05);
                    scene.attractors.push(attractor);
                }
                let index = scene.attractors.len() - 1;
                self.edit(scene, None);
                if self.state.scene.attractors.len() == index + 1 {
                    self.selection = Some(Selection::Attractor(index));
                    self.state.slider_attractor = index;
                }
            }
            Command::Delete(selection) => {
                let mut scene = self.state.scene.clone();
                match selection {
                    Selection::Obstacle(i) if i < scene.obstacles.len() => {
                        scene.obstacles.remove(i);
                    }
                    Selection::Attractor(i) if i < scene.attractors.len() => {
                        scene.attractors.remove(i);
                    }
                    _ => return,
                }
                self.selection = None;
                self.edit(scene, None);
            }
            Command::Select(selection) => {
                self.selection = selection;
                if let Some(Selection::Attractor(i)) = selection {
                    self.state.slider_attractor = i;
                }
            }
            Command::Fit => self.state.view.scale = 0.0,
            Command::SetView(view) => self.state.view = view,
            Command::Export => self.deliver(Ok(ExportFile {
                name: "apf-scene.json",
                mime: "application/json",
                bytes: self.state.scene.to_json_pretty().into_bytes(),
            })),
            Command::ExportFigure(format) => {
                // A finished sweep of the scene shown goes into the figure, as in `apf render
                // --sweep`; one that cannot is left out, and the notice says why.
                let (family, left_out) = match self.sweep.as_ref() {
                    None => (None, None),
                    Some(job) if job.base != self.state.scene => {
                        (None, Some("the scene changed since the sweep".to_owned()))
                    }
                    Some(job) => match job.figure_family() {
                        Ok(family) => (Some(family), None),
                        Err(why) => (None, Some(why)),
                    },
                };
                let file = export::figure(
                    &self.state.scene,
                    &self.state.layers,
                    self.state.export_size,
                    family,
                    format,
                );
                self.deliver(file);
                if let Some(why) = left_out
                    && self.error.is_none()
                {
                    self.notice = Some(format!("The figure leaves the sweep out: {why}."));
                }
            }
            Command::ExportPathCsv => {
                let file = self
                    .cache
                    .scene
                    .as_ref()
                    .map(|s| export::path_csv(s.simulation(self.state.model)))
                    .ok_or_else(|| "export: the scene is invalid; there is no path".to_owned());
                self.deliver(file);
            }
            Command::ExportSweepCsv => {
                let file = self
                    .sweep
                    .as_ref()
                    .map(|job| export::sweep_csv(&job.param, &job.rows()))
                    .ok_or_else(|| "export: run a sweep first".to_owned());
                self.deliver(file);
            }
            Command::StartSweep(settings) => {
                match SweepJob::new(&self.state.scene, &settings, self.state.model) {
                    Ok(job) => {
                        self.sweep = Some(job);
                        self.error = None;
                        self.frame.sweep_step_ms = 0.0;
                    }
                    Err(message) => self.error = Some(format!("sweep: {message}")),
                }
                // The panel keeps what was typed (finite: its fields have ranges).
                if settings.from.is_finite() && settings.to.is_finite() {
                    self.state.sweep = settings;
                }
            }
            Command::ClearSweep => self.sweep = None,
            Command::Lesson(lesson) => self.state.lesson = lesson.clamped(),
            Command::SetSection(section) => self.state.section = section,
            Command::Import => {
                let uploaded = self
                    .ctx
                    .as_ref()
                    .is_some_and(|ctx| platform::upload(&self.inbox, ctx).is_ok());
                if !uploaded {
                    self.paste = Some(String::new());
                }
            }
            Command::CopyShareLink => {
                let fragment = share::fragment_for(&self.state.scene);
                let link = format!("{}{fragment}", platform::base_url());
                platform::set_hash(&fragment);
                if let Some(ctx) = &self.ctx {
                    ctx.copy_text(link.clone());
                }
                self.share_link = Some(link);
            }
            Command::TogglePaste => {
                self.paste = match self.paste {
                    Some(_) => None,
                    None => Some(String::new()),
                }
            }
            Command::TogglePlay => {
                let end = self.simulation_end();
                if !self.playing && self.time >= end {
                    self.time = 0.0;
                }
                self.playing = !self.playing;
            }
            Command::ResetPlayback => {
                self.time = 0.0;
                self.playing = false;
            }
            Command::Seek(t) => {
                self.time = t.clamp(0.0, self.simulation_end());
                self.playing = false;
            }
        }
    }

    /// Undoes (back) or redoes (forward) one edit: the scene moves from one stack to the other.
    fn travel(&mut self, direction: Travel) {
        let History { undo, redo } = &mut self.history;
        let (from, to) = match direction {
            Travel::Back => (undo, redo),
            Travel::Forward => (redo, undo),
        };
        if let Some(scene) = from.pop() {
            to.push(std::mem::replace(&mut self.state.scene, scene));
            self.edit_group = None;
            self.after_scene_change();
        }
    }

    /// Offers a file for download (a file in the working directory natively), or shows why not.
    fn deliver(&mut self, file: Result<ExportFile, String>) {
        let delivered = file.and_then(|f| platform::download(f.name, f.mime, &f.bytes).map(|()| f));
        match delivered {
            Ok(file) => {
                if cfg!(not(target_arch = "wasm32")) {
                    self.notice = Some(format!("Exported {}.", file.name));
                }
                self.last_export = Some((file.name.to_owned(), file.bytes.len()));
            }
            Err(message) => self.error = Some(message),
        }
    }

    /// Runs sweep members for up to `budget_ms` of this frame. Returns whether runs remain.
    fn step_sweep(&mut self, budget_ms: f64) -> bool {
        let Some(job) = self.sweep.as_mut().filter(|job| !job.is_done()) else {
            return false;
        };
        let start = Instant::now();
        let result = job.step(|| start.elapsed().as_secs_f64() * 1e3 < budget_ms);
        let spent = start.elapsed().as_secs_f64() * 1e3;
        self.frame.sweep_step_ms = self.frame.sweep_step_ms.max(spent);
        if let Err(message) = result {
            self.error = Some(format!("sweep: {message}"));
            self.sweep = None;
            return false;
        }
        !job.is_done()
    }

    /// Each attractor's absolute α as last analysed (empty when the scene is invalid).
    pub fn current_alphas(&self) -> Vec<f64> {
        self.cache
            .scene
            .as_ref()
            .map(|s| s.report.attractors.iter().map(|a| a.alpha).collect())
            .unwrap_or_default()
    }

    /// The end time of the shown simulation.
    pub fn simulation_end(&self) -> f64 {
        self.cache
            .scene
            .as_ref()
            .map_or(0.0, |s| s.simulation(self.state.model).time)
    }

    /// The state as the test hook's JSON: `{"scene", "analysis", "simulation", "frame"}`.
    pub fn state_json(&mut self) -> String {
        self.cache.update_scene(&self.state.scene);
        let outputs = self.cache.scene.as_ref();
        let value = serde_json::json!({
            "scene": self.state.scene,
            "analysis": outputs.map(|s| &s.report),
            "simulation": outputs.map(|s| s.simulation(self.state.model)),
            "frame": {
                "compute_ms": self.frame.compute_ms,
                "compute_ms_median": self.frame.median_compute_ms(),
                "fps": self.frame.fps(),
                "grid_nodes": self.frame.grid_nodes,
                "onset_step_ms": self.frame.onset_step_ms,
                "sweep_step_ms": self.frame.sweep_step_ms,
                "onset_done": self.cache.onset_done(),
                "time": self.time,
                "playing": self.playing,
                "error": self.error,
                "notice": self.notice,
                "last_export": self.last_export.as_ref().map(|(name, bytes)| {
                    serde_json::json!({ "name": name, "bytes": bytes })
                }),
            },
            "lesson": {
                "open": self.state.lesson.open,
                "step": self.state.lesson.clamped().step,
                "title": crate::lesson::LESSON[self.state.lesson.clamped().step].title,
                "highlight": format!("{:?}", crate::lesson::LESSON[self.state.lesson.clamped().step].highlight),
            },
            "sweep": self.sweep.as_ref().map(|job| serde_json::json!({
                "param": job.param,
                "total": job.total(),
                "done": job.members.len(),
                "rows": job.rows(),
            })),
        });
        value.to_string()
    }

    /// [`App::state_json`] without bringing the cache up to date first (for `&self` callers).
    pub fn clone_state_json(&self) -> String {
        let mut copy = Self::with_state(self.state.clone(), None);
        copy.frame = self.frame.clone();
        copy.state_json()
    }

    /// Where world point `(x, y)` was drawn in the last frame, in egui points from the top-left
    /// of the app's area.
    pub fn world_to_screen(&self, x: f64, y: f64) -> Option<[f64; 2]> {
        self.transform.map(|t| {
            let p = t.to_screen(DVec2::new(x, y));
            [f64::from(p.x), f64::from(p.y)]
        })
    }

    /// egui points per CSS pixel on the web (1 unless the user zoomed egui).
    pub fn zoom_factor(&self) -> f64 {
        self.ctx
            .as_ref()
            .map_or(1.0, |ctx| f64::from(ctx.zoom_factor()))
    }

    /// The egui context, once the app has run a frame.
    pub fn egui_ctx(&self) -> Option<egui::Context> {
        self.ctx.clone()
    }

    /// Asks for a new frame (after a change from outside the frame loop).
    pub fn request_repaint(&self) {
        if let Some(ctx) = &self.ctx {
            ctx.request_repaint();
        }
    }

    fn drain_inbox(&mut self) {
        let deliveries: Vec<Delivery> = self.inbox.borrow_mut().drain(..).collect();
        for delivery in deliveries {
            let _ = match delivery {
                Delivery::Upload(text) => self.load_text(&text),
                Delivery::Fragment(fragment) if share::has_scene(&fragment) => {
                    let unchanged =
                        share::scene_from_fragment(&fragment).is_ok_and(|s| s == self.state.scene);
                    if unchanged {
                        Ok(())
                    } else {
                        self.load_fragment(&fragment)
                    }
                }
                Delivery::Fragment(_) => Ok(()),
            };
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        use egui::{Key, KeyboardShortcut, Modifiers};
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let redo = ctx.input_mut(|i| {
            i.consume_shortcut(&KeyboardShortcut::new(
                Modifiers::COMMAND | Modifiers::SHIFT,
                Key::Z,
            )) || i.consume_shortcut(&KeyboardShortcut::new(Modifiers::COMMAND, Key::Y))
        });
        let undo = ctx
            .input_mut(|i| i.consume_shortcut(&KeyboardShortcut::new(Modifiers::COMMAND, Key::Z)));
        let delete = ctx.input(|i| i.key_pressed(Key::Delete) || i.key_pressed(Key::Backspace));
        if redo {
            self.queue(Command::Redo);
        } else if undo {
            self.queue(Command::Undo);
        }
        if delete && let Some(selection) = self.selection {
            self.queue(Command::Delete(selection));
        }
    }

    /// Brings the derived data up to date and measures how long it took. Called by the canvas
    /// after its interaction and before it paints, so every layer shows this frame's scene.
    pub fn recompute(&mut self, visible: apf_core::scene::Region) {
        let start = Instant::now();
        let detail = if self.interacting {
            Detail::DRAFT
        } else {
            Detail::FULL
        };
        self.frame.draft = self.interacting;
        let mut changed = self.cache.update_scene(&self.state.scene);
        changed |= self.cache.update_drawing(
            visible,
            detail,
            self.state.isoline_count,
            self.state.level_spacing,
        );
        if changed {
            self.frame.compute_ms = start.elapsed().as_secs_f64() * 1e3;
            push_window(&mut self.frame.recent_compute, self.frame.compute_ms);
        }
        if let Some(grid) = &self.cache.grid {
            self.frame.grid_nodes = grid.key.nodes;
        }
    }

    /// The whole UI, inside the given root `Ui`.
    pub fn ui_root(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        if self.ctx.is_none() {
            self.ctx = Some(ctx.clone());
        }
        if !self.fonts_installed {
            // The fonts apply from the next pass: draw nothing with the wrong ones.
            install_fonts(&ctx);
            self.fonts_installed = true;
            ctx.request_repaint();
            return;
        }
        let now = Instant::now();
        if let Some(last) = self.frame.last_frame {
            push_window(
                &mut self.frame.recent_dt,
                now.duration_since(last).as_secs_f64(),
            );
        }
        self.frame.last_frame = Some(now);
        self.drain_inbox();
        self.shortcuts(&ctx);

        let commands = panels::toolbar(ui, self);
        self.run(commands);
        let commands = panels::status_bar(ui, self);
        self.run(commands);
        let commands = panels::side_panel(ui, self);
        self.run(commands);
        let commands = panels::paste_window(&ctx, self);
        self.run(commands);
        egui::CentralPanel::no_frame().show(ui, |ui| {
            let commands = canvas::ui(ui, self);
            self.run(commands);
        });
        let pending = std::mem::take(&mut self.pending);
        self.run(pending);

        // Playback with a fixed simulated clock, decoupled from the frame rate.
        if self.playing {
            let dt = f64::from(ctx.input(|i| i.stable_dt)).min(0.1);
            self.time += dt * self.state.speed;
            let end = self.simulation_end();
            if self.time >= end {
                self.time = end;
                self.playing = false;
            }
            ctx.request_repaint();
        }
        let pointer_down = ctx.input(|i| i.pointer.any_down());
        if !pointer_down {
            self.edit_group = None;
        }
        self.interacting = pointer_down && (self.canvas.dragging() || ctx.dragged_id().is_some());
        // A sweep runs a few members a frame, so the UI stays live in the browser too.
        if self.step_sweep(8.0) {
            ctx.request_repaint();
        }
        // Refine after a drag, then spend idle frames on the numeric onset, one search a frame.
        if self.interacting || self.frame.draft {
            ctx.request_repaint();
        } else if !self.cache.onset_done() {
            let start = Instant::now();
            self.cache.step_onset();
            self.frame.onset_step_ms = start.elapsed().as_secs_f64() * 1e3;
            ctx.request_repaint();
        }
    }

    fn run(&mut self, commands: Vec<Command>) {
        for command in commands {
            self.apply(command);
        }
    }
}

impl eframe::App for App {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.ui_root(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if let Ok(text) = serde_json::to_string(&self.state) {
            storage.set_string(STORAGE_KEY, text);
        }
    }

    fn auto_save_interval(&self) -> std::time::Duration {
        std::time::Duration::from_secs(3)
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corrupt_state_gives_default_and_notice() {
        let app = App::from_stored(Some("{ this is not json"));
        assert_eq!(app.state.scene, Scene::paper_default());
        assert!(
            app.notice
                .as_deref()
                .is_some_and(|n| n.contains("default scene"))
        );
        let app = App::from_stored(None);
        assert!(app.notice.is_none());
    }

    #[test]
    fn a_bad_stored_setting_keeps_the_stored_scene() {
        let mut state = State::default();
        state.scene.goal.sigma = 0.7;
        let mut value = serde_json::to_value(&state).expect("json");
        // What serde_json writes for an infinite bound: null.
        value["sweep"]["from"] = serde_json::Value::Null;
        value["slider_attractor"] = serde_json::json!(5);
        let app = App::from_stored(Some(&value.to_string()));
        assert!(app.notice.is_none(), "{:?}", app.notice);
        assert_eq!(app.state.scene.goal.sigma, 0.7);
        assert_eq!(app.state.sweep, SweepSettings::default());
        assert_eq!(app.state.slider_attractor, 0);
    }

    #[test]
    fn undo_redo_and_bad_text() {
        let mut app = App::from_stored(None);
        let before = app.state.scene.clone();
        app.apply(Command::AddObstacle(DVec2::new(0.5, 0.8)));
        assert_eq!(app.state.scene.obstacles.len(), 2);
        app.apply(Command::Undo);
        assert_eq!(app.state.scene, before);
        app.apply(Command::Redo);
        assert_eq!(app.state.scene.obstacles.len(), 2);
        let scene = app.state.scene.clone();
        assert!(app.load_text("{ bad").is_err());
        assert_eq!(app.state.scene, scene);
        assert!(app.error.is_some());
    }
}
