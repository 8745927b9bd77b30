//! The app: it owns the document, the settings, the derived data and the session, and runs the
//! frame in one direction:
//!
//! 1. bring the derived data up to the document's revision (draft detail while dragging);
//! 2. build the read-only [`ViewerContext`] and let the toolbar, the status bar, the side panel
//!    and the canvas draw from it, each pushing commands into one queue;
//! 3. carry the queue out, in order (only here does anything change);
//! 4. advance the playback and give the background jobs this frame's budget.

use apf_core::Scene;
use apf_core::sim::Model;
use web_time::Instant;

use crate::canvas::{self, CanvasMemory, CanvasOutput, ViewTransform};
use crate::command::{
    Command, CommandQueue, DocumentCommand, IoCommand, JobCommand, UiCommand, ViewCommand,
};
use crate::context::ViewerContext;
use crate::derived::{Derived, Detail, DrawingRequest};
use crate::document::{Document, DocumentEdit};
use crate::error::ViewerError;
use crate::export::{self, ExportFile, FigureExport};
use crate::frame_stats::FrameStats;
use crate::panels::{HelpWindow, Panel, PasteWindow, SidePanel, StatusBar, Toolbar};
use crate::persistence::{self, Stored};
use crate::platform::{self, Delivery, Inbox};
use crate::session::{Selection, Session};
use crate::settings::{Settings, View};
use crate::share;
use crate::shortcuts;
use crate::sweep::SweepJob;

/// How long the background jobs may run in one frame, in ms.
pub const JOB_BUDGET_MS: f64 = 10.0;
/// Below this width, in points, the side panel becomes a bottom sheet under the canvas.
pub const NARROW_WIDTH: f32 = 760.0;

/// Below this width (in points) a window taller than wide puts the side panel under the canvas
/// (a tablet held upright); wider windows keep it at the side, which leaves the canvas enough.
pub const UPRIGHT_MAX_WIDTH: f32 = 1100.0;

/// The panels of the frame.
#[derive(Default)]
struct Panels {
    side: SidePanel,
}

/// The viewer app.
pub struct App {
    document: Document,
    settings: Settings,
    derived: Derived,
    session: Session,
    frame: FrameStats,
    canvas: CanvasMemory,
    canvas_output: Option<CanvasOutput>,
    panels: Panels,
    inbox: Inbox,
    egui_ctx: Option<egui::Context>,
    fonts_installed: bool,
}

impl App {
    /// Creates the app from eframe's creation context: restores the stored scene and settings
    /// (a part that cannot be read gives its default and a notice), then applies a `#scene=`
    /// fragment.
    pub fn new(cc: &eframe::CreationContext<'_>, fragment: Option<String>) -> Self {
        crate::fonts::install(&cc.egui_ctx);
        let stored = Stored::read(|key| cc.storage.and_then(|s| s.get_string(key)));
        let mut app = Self::from_stored(&stored);
        app.session.graphics = cc
            .wgpu_render_state
            .as_ref()
            .map(|render| crate::graphics::describe(&render.adapter.get_info()));
        app.session.panels_on_clear = true;
        if let Some(render_state) = &cc.wgpu_render_state {
            let software = crate::graphics::is_software(&render_state.adapter.get_info());
            app.install_gpu_field_with(
                render_state,
                canvas::gpu_field::InstallOptions::for_renderer(software),
            );
            app.session.software_renderer = software;
        }
        if let Some(fragment) = fragment.filter(|f| share::has_scene(f)) {
            app.run(Command::Ui(UiCommand::DismissError));
            app.load_fragment(&fragment, stored.scene.is_none());
        }
        platform::watch_hash(&app.inbox, &cc.egui_ctx);
        #[cfg(target_arch = "wasm32")]
        crate::web_accessibility::install(&cc.egui_ctx);
        app.egui_ctx = Some(cc.egui_ctx.clone());
        app.fonts_installed = true;
        app
    }

    /// The app from stored texts (see [`persistence::restore`]).
    pub fn from_stored(stored: &Stored) -> Self {
        let (scene, settings, notice) = persistence::restore(stored);
        // A first visit (or one before the introduction existed) opens it.
        let help_open = !settings.intro_seen;
        let mut app = Self::with_scene(scene, settings);
        app.session.notice = notice;
        app.session.help_open = help_open;
        app
    }

    /// The app showing `scene` with `settings`, nothing stored.
    pub fn with_scene(scene: Scene, settings: Settings) -> Self {
        let mut app = Self {
            document: Document::new(scene),
            settings,
            derived: Derived::default(),
            session: Session::default(),
            frame: FrameStats::default(),
            canvas: CanvasMemory::default(),
            canvas_output: None,
            panels: Panels::default(),
            inbox: Inbox::default(),
            egui_ctx: None,
            fonts_installed: false,
        };
        app.derived.update_scene(&app.document, 0.0);
        app
    }

    /// Makes the GPU field pass for `render_state` (the wgpu device the frames are drawn with)
    /// and draws the heatmap and the isolines with it while the settings ask for the GPU.
    pub fn install_gpu_field(&mut self, render_state: &eframe::egui_wgpu::RenderState) {
        self.install_gpu_field_with(render_state, canvas::gpu_field::InstallOptions::default());
    }

    /// [`App::install_gpu_field`] with the passes made with `options`.
    pub fn install_gpu_field_with(
        &mut self,
        render_state: &eframe::egui_wgpu::RenderState,
        options: canvas::gpu_field::InstallOptions,
    ) {
        canvas::gpu_field::install_with(render_state, options);
        self.session.gpu_field = true;
        self.session.surface_heights_cached =
            canvas::gpu_field::surface::caches_heights(render_state);
        self.session.surface_samples =
            canvas::gpu_field::surface::samples(render_state).unwrap_or(1);
    }

    /// Renders the GPU passes at [`crate::graphics::SOFTWARE_RESOLUTION`], as on a software
    /// rasteriser (which [`App::new`] detects from the adapter).
    pub fn with_software_resolution(mut self, software: bool) -> Self {
        self.session.software_renderer = software;
        self
    }

    /// The same app with native exports written into `dir` instead of the working directory.
    pub fn with_export_dir(mut self, dir: std::path::PathBuf) -> Self {
        self.session.export_dir = Some(dir);
        self
    }

    /// The document.
    pub fn document(&self) -> &Document {
        &self.document
    }

    /// The persisted settings.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The derived data.
    pub fn derived(&self) -> &Derived {
        &self.derived
    }

    /// The session's state.
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// The frame timings.
    pub fn frame_stats(&self) -> &FrameStats {
        &self.frame
    }

    /// The canvas's memory between frames (its caches).
    pub fn canvas_memory(&self) -> &CanvasMemory {
        &self.canvas
    }

    /// The canvas's transform as last drawn.
    pub fn canvas_transform(&self) -> Option<ViewTransform> {
        self.canvas_output.map(|out| out.transform)
    }

    /// The egui context, once the app has run a frame.
    pub fn egui_ctx(&self) -> Option<&egui::Context> {
        self.egui_ctx.as_ref()
    }

    /// The read-only context of the current state.
    pub fn context(&self) -> ViewerContext<'_> {
        ViewerContext {
            document: &self.document,
            settings: &self.settings,
            derived: &self.derived,
            session: &self.session,
            frame: &self.frame,
            transform: self.canvas_transform(),
            hover_world: self.canvas_output.and_then(|out| out.hover_world),
            canvas_mode: self.canvas_output.map(|out| out.mode),
        }
    }

    /// Carries out one command now, outside the frame loop (the test hook and tests), and brings
    /// the scene-level outputs up to date. Returns the error it caused, which is also shown.
    pub fn submit(&mut self, command: impl Into<Command>) -> Result<(), ViewerError> {
        let result = self.apply(command.into());
        if let Err(error) = &result {
            self.session.error = Some(error.clone());
        }
        self.derived
            .update_scene(&self.document, self.session.playback.time);
        self.request_repaint();
        result
    }

    /// Loads scene text (file content or pasted JSON); on failure the message is shown and
    /// returned, and the scene is left untouched.
    pub fn load_text(&mut self, text: &str) -> Result<(), ViewerError> {
        self.submit(DocumentCommand::LoadText(text.to_owned()))
    }

    /// Loads the scene of a share-link fragment, and its robot model where it names one (a
    /// model it does not know: the scene all the same, the model kept, and a line that says
    /// so); on failure shows the message and keeps the scene, which on a `first_visit` is the
    /// paper's, not one of the user's.
    pub fn load_fragment(&mut self, fragment: &str, first_visit: bool) {
        let result = share::link_from_fragment(fragment).and_then(|link| {
            self.load(link.scene)?;
            self.show_model(link.model)?;
            match link.unknown_model {
                Some(name) => Err(ViewerError::UnknownModel(name)),
                None => Ok(()),
            }
        });
        if let Err(error) = result {
            self.session.error = Some(match error {
                ViewerError::ShareLink(problem) if first_visit => {
                    ViewerError::ShareLinkOnFirstVisit(problem)
                }
                error => error,
            });
        }
    }

    /// Shows the run of `model`, where one is given (a share link's).
    fn show_model(&mut self, model: Option<Model>) -> Result<(), ViewerError> {
        match model.filter(|m| *m != self.settings.model) {
            Some(model) => {
                let mut settings = self.settings.clone();
                settings.model = model;
                self.apply(settings.into())
            }
            None => Ok(()),
        }
    }

    /// Asks for a new frame (after a change from outside the frame loop).
    pub fn request_repaint(&self) {
        if let Some(ctx) = &self.egui_ctx {
            ctx.request_repaint();
        }
    }

    fn run(&mut self, command: Command) {
        if let Err(error) = self.apply(command) {
            self.session.error = Some(error);
        }
    }

    /// Carries out one command; on error nothing the user had is lost.
    fn apply(&mut self, command: Command) -> Result<(), ViewerError> {
        match command {
            Command::Document(command) => self.apply_document(command)?,
            Command::View(command) => self.apply_view(command),
            Command::Settings(settings) => {
                self.settings = settings.sanitized(self.document.scene().attractors.len());
            }
            Command::Playback(command) => {
                let end = self.context().simulation_end();
                self.session.playback.apply(command, end);
            }
            Command::Io(command) => self.apply_io(command)?,
            Command::Job(command) => self.apply_job(command)?,
            Command::Ui(command) => self.apply_ui(command),
        }
        Ok(())
    }

    fn apply_document(&mut self, command: DocumentCommand) -> Result<(), ViewerError> {
        match command {
            DocumentCommand::Edit { edit, group } => {
                let scene = self.document.scene();
                let added = match edit {
                    DocumentEdit::AddObstacle(..) => {
                        Some(Selection::Obstacle(scene.obstacles.len()))
                    }
                    DocumentEdit::AddAttractor(_) => {
                        Some(Selection::Attractor(scene.attractors.len()))
                    }
                    _ => None,
                };
                let removed = matches!(edit, DocumentEdit::Remove(_));
                if self.document.apply(&edit, group)? {
                    if removed {
                        self.session.selection = None;
                    }
                    if let Some(selection) = added {
                        self.apply_view(ViewCommand::Select(Some(selection)));
                    }
                }
                self.session.error = None;
            }
            DocumentCommand::Load(scene) => self.load(*scene)?,
            DocumentCommand::LoadText(text) => {
                self.load(share::scene_from_text(&text)?)?;
                self.session.paste = None;
            }
            DocumentCommand::Undo => {
                self.document.undo();
                self.session.notice = None;
            }
            DocumentCommand::Redo => {
                self.document.redo();
                self.session.notice = None;
            }
        }
        self.keep_indices_valid();
        Ok(())
    }

    /// Loads a whole scene: one undo step, the view fitted, the playback reset, and the error
    /// and notice lines, which were about the scene before, cleared; so is a sweep of another
    /// scene (an edit only fades it, as a comparison; a new scene makes it a stranger's).
    fn load(&mut self, scene: Scene) -> Result<(), ViewerError> {
        self.document.load(scene)?;
        if self
            .derived
            .sweep
            .as_ref()
            .is_some_and(|job| job.base != *self.document.scene())
        {
            self.derived.sweep = None;
        }
        self.keep_indices_valid();
        self.apply_view(ViewCommand::Fit);
        self.session.playback = Default::default();
        self.session.error = None;
        self.session.notice = None;
        Ok(())
    }

    /// The selection and the plotted attractor name elements that exist.
    fn keep_indices_valid(&mut self) {
        let scene = self.document.scene();
        let (obstacles, attractors) = (scene.obstacles.len(), scene.attractors.len());
        if self
            .session
            .selection
            .is_some_and(|s| !s.exists(obstacles, attractors))
        {
            self.session.selection = None;
        }
        if self.settings.slider_attractor >= attractors {
            self.settings.slider_attractor = 0;
        }
    }

    fn apply_view(&mut self, command: ViewCommand) {
        match command {
            ViewCommand::Fit => {
                self.settings.view = match self.canvas_output {
                    Some(out) => {
                        let fit = ViewTransform::fit(
                            out.transform.rect,
                            self.document.scene().default_region(),
                        );
                        View {
                            center: fit.center,
                            scale: fit.scale,
                        }
                    }
                    None => View::default(),
                }
            }
            ViewCommand::SetView(view) => {
                if !view.needs_fit() {
                    self.settings.view = view;
                }
            }
            ViewCommand::SetOrbit(orbit) => self.settings.orbit = orbit.clamped(),
            ViewCommand::SetViewMode(mode) => self.settings.view_mode = mode,
            ViewCommand::Select(selection) => {
                self.session.selection = selection;
                if let Some(Selection::Attractor(i)) = selection {
                    self.settings.slider_attractor = i;
                }
            }
            ViewCommand::SetTool(tool) => self.session.tool = tool,
            ViewCommand::SetSection(section) => {
                self.settings.section = section.filter(|[a, b]| a.is_finite() && b.is_finite());
            }
        }
    }

    fn apply_io(&mut self, command: IoCommand) -> Result<(), ViewerError> {
        let scene = self.document.scene();
        let file = match command {
            IoCommand::ExportScene => ExportFile {
                name: "apf-scene.json".to_owned(),
                mime: "application/json",
                bytes: scene.to_json_pretty().into_bytes(),
            },
            IoCommand::ExportFigure(format) => {
                // A finished sweep of the scene shown goes into the figure, as in `apf render
                // --sweep`; one that cannot is left out, and the notice says why.
                let (family, left_out) = match self.derived.sweep.as_ref() {
                    None => (None, None),
                    Some(job) if job.base != *scene => {
                        (None, Some("the scene changed since the sweep".to_owned()))
                    }
                    Some(job) => match job.figure_family() {
                        Ok(family) => (Some(family), None),
                        Err(why) => (None, Some(why)),
                    },
                };
                let layers = self.settings.layers.figure_layers();
                // In the 3D view, the surface figure from its camera and at its clip height.
                // The figure's colours are the canvas's: the same scaling and the same values.
                let heat_scale = export::canvas_heat_scale(&self.context());
                let surface = (self.settings.view_mode == crate::settings::ViewMode::Surface)
                    .then(|| self.derived.outputs())
                    .flatten()
                    .map(|outputs| {
                        let orbit = &self.settings.orbit;
                        let clamped = outputs.heat_scale(apf_core::analysis::HeatScaling::Clamped);
                        (export::figure_camera(orbit), orbit.clip_height(&clamped))
                    });
                let figure = match surface {
                    Some(view) => export::surface_figure(
                        scene,
                        layers,
                        self.settings.export_size,
                        family,
                        (view, heat_scale),
                        format,
                    )?,
                    None => export::figure(
                        scene,
                        layers,
                        self.settings.export_size,
                        family,
                        heat_scale,
                        format,
                    )?,
                };
                self.deliver_figure(figure)?;
                if let Some(why) = left_out {
                    self.session.notice = Some(format!("The figure leaves the sweep out: {why}."));
                }
                return Ok(());
            }
            IoCommand::ExportPaperFigure(id, format) => {
                return self.deliver_figure(export::paper_figure(id, format)?);
            }
            IoCommand::ExportPathCsv => {
                let outputs = self.derived.outputs().ok_or_else(|| {
                    ViewerError::Export("the scene is invalid; there is no path".to_owned())
                })?;
                export::path_csv(
                    outputs.simulation(self.settings.model),
                    &outputs.moving_field,
                )
            }
            IoCommand::ExportSweepCsv => {
                let job = self
                    .derived
                    .sweep
                    .as_ref()
                    .ok_or_else(|| ViewerError::Export("run a sweep first".to_owned()))?;
                export::sweep_csv(&job.param, &job.rows())
            }
            IoCommand::Import => {
                let uploaded = self
                    .egui_ctx
                    .as_ref()
                    .is_some_and(|ctx| platform::upload(&self.inbox, ctx).is_ok());
                if !uploaded {
                    self.session.paste = Some(String::new());
                }
                return Ok(());
            }
            IoCommand::CopyShareLink => {
                let fragment = share::fragment_for(scene, self.settings.model);
                let link = format!("{}{fragment}", platform::base_url());
                platform::set_hash(&fragment);
                if let Some(ctx) = &self.egui_ctx {
                    ctx.copy_text(link.clone());
                }
                self.session.share_link = Some(link);
                self.session.notice = Some(format!(
                    "Share link copied to the clipboard (and put in the address bar): anyone \
                     who opens it sees this scene and the {} run.",
                    self.settings.model.name()
                ));
                return Ok(());
            }
        };
        self.deliver(file)
    }

    /// Offers a file for download (a file in the working directory natively).
    /// Delivers a figure: in the browser a PNG is rasterised by the page's canvas, and the
    /// download (or its failure) arrives later through the inbox.
    fn deliver_figure(&mut self, figure: FigureExport) -> Result<(), ViewerError> {
        #[cfg(target_arch = "wasm32")]
        if figure.format == export::FigureFormat::Png {
            let repaint = self.egui_ctx.clone();
            platform::download_svg_as_png(figure.name, &figure.svg, &self.inbox, repaint)
                .map_err(ViewerError::Export)?;
            self.session.error = None;
            return Ok(());
        }
        self.deliver(figure.into_file()?)
    }

    fn deliver(&mut self, file: ExportFile) -> Result<(), ViewerError> {
        platform::download(
            self.session.export_dir.as_deref(),
            &file.name,
            file.mime,
            &file.bytes,
        )
        .map_err(ViewerError::Export)?;
        if cfg!(not(target_arch = "wasm32")) {
            self.session.notice = Some(format!("Exported {}.", file.name));
        }
        self.session.last_export = Some((file.name.clone(), file.bytes.len()));
        self.session.error = None;
        Ok(())
    }

    fn apply_job(&mut self, command: JobCommand) -> Result<(), ViewerError> {
        match command {
            JobCommand::StartSweep(settings) => {
                // The panel keeps what was typed, even when the sweep cannot start.
                if settings.from.is_finite() && settings.to.is_finite() {
                    self.settings.sweep = settings.clone();
                }
                let job = SweepJob::new(self.document.scene(), &settings, self.settings.model)
                    .map_err(ViewerError::Sweep)?;
                self.derived.sweep = Some(job);
                self.frame.jobs_ms = 0.0;
                self.session.error = None;
            }
            JobCommand::ClearSweep => self.derived.sweep = None,
            JobCommand::RequestPlots(index) => {
                self.derived.request_plots(index, self.settings.section);
            }
        }
        Ok(())
    }

    fn apply_ui(&mut self, command: UiCommand) {
        match command {
            UiCommand::TogglePaste => {
                self.session.paste = match self.session.paste {
                    Some(_) => None,
                    None => Some(String::new()),
                }
            }
            UiCommand::SetPasteText(text) => {
                if self.session.paste.is_some() {
                    self.session.paste = Some(text);
                }
            }
            UiCommand::ToggleSheet => self.session.sheet_open = !self.session.sheet_open,
            UiCommand::ToggleHelp => self.session.help_open = !self.session.help_open,
            UiCommand::ToggleLegend => self.session.legend_open = !self.session.legend_open,
            UiCommand::CloseHelp => {
                self.session.help_open = false;
                self.settings.intro_seen = true;
            }
            UiCommand::DismissError => self.session.error = None,
            UiCommand::RefuseTyped(why) => self.session.error = Some(ViewerError::Typed(why)),
            UiCommand::UnknownLinkModel(name) => {
                self.session.error = Some(ViewerError::UnknownModel(name));
            }
            UiCommand::DismissNotice => self.session.notice = None,
            UiCommand::ShowNotice(text) => self.session.notice = Some(text),
            UiCommand::Lesson(lesson) => self.settings.lesson = lesson.clamped(),
            UiCommand::SideSection { title, open } => {
                self.settings.side_sections.insert(title.to_owned(), open);
            }
            UiCommand::PanelSize { panel, size } => {
                if crate::settings::PANEL_SIZES.contains(&size) {
                    self.settings.panel_sizes.insert(panel.to_owned(), size);
                }
            }
        }
    }

    /// Step 1: the derived data for this frame, measured.
    fn update_derived(&mut self) {
        let start = Instant::now();
        let detail = if self.session.interacting {
            Detail::DRAFT
        } else {
            Detail::FULL
        };
        let view = self.settings.view;
        // Before the canvas has a size, or while it must be fitted, there is no visible region.
        let region = self.canvas_output.filter(|_| !view.needs_fit()).map(|out| {
            ViewTransform {
                rect: out.transform.rect,
                center: view.center,
                scale: view.scale,
            }
            .visible_region()
        });
        let mut changed = self
            .derived
            .update_scene(&self.document, self.session.playback.time);
        changed |= self.derived.update_drawing(DrawingRequest {
            region,
            detail,
            isoline_count: self.settings.isoline_count,
            spacing: self.settings.level_spacing,
            trace_isolines: !self.context().gpu_field(),
        });
        if changed {
            self.frame
                .record_compute(start.elapsed().as_secs_f64() * 1e3);
        }
        self.frame.draft = self.session.interacting;
        if let Some(grid) = &self.derived.grid {
            self.frame.grid_nodes = grid.key.nodes;
        }
    }

    /// Text from outside the frame (an uploaded file, a changed fragment) as commands.
    fn deliveries(&mut self, queue: &mut CommandQueue) {
        let deliveries: Vec<Delivery> = self.inbox.borrow_mut().drain(..).collect();
        for delivery in deliveries {
            match delivery {
                Delivery::Upload(bytes) => match Scene::from_json_bytes(&bytes) {
                    Ok(scene) => queue.push(DocumentCommand::Load(Box::new(scene))),
                    Err(error) => self.session.error = Some(ViewerError::Scene(error)),
                },
                Delivery::Fragment(fragment) if share::has_scene(&fragment) => {
                    match share::link_from_fragment(&fragment) {
                        Ok(link) => {
                            if link.scene != *self.document.scene() {
                                queue.push(DocumentCommand::Load(Box::new(link.scene)));
                            }
                            if let Some(model) = link.model.filter(|m| *m != self.settings.model) {
                                let mut settings = self.settings.clone();
                                settings.model = model;
                                queue.push(settings);
                            }
                            if let Some(name) = link.unknown_model {
                                queue.push(UiCommand::UnknownLinkModel(name));
                            }
                        }
                        Err(error) => self.session.error = Some(error),
                    }
                }
                Delivery::Fragment(_) => {}
                Delivery::Exported { name, bytes } => {
                    self.session.last_export = Some((name, bytes));
                }
                Delivery::ExportFailed(why) => {
                    self.session.error = Some(ViewerError::Export(why));
                }
            }
        }
    }

    /// The whole UI, inside the given root `Ui`.
    pub fn ui_root(&mut self, ui: &mut egui::Ui) {
        let egui_ctx = ui.ctx().clone();
        if self.egui_ctx.is_none() {
            self.egui_ctx = Some(egui_ctx.clone());
        }
        if !self.fonts_installed {
            // The fonts apply from the next pass: draw nothing with the wrong ones.
            crate::fonts::install(&egui_ctx);
            self.fonts_installed = true;
            egui_ctx.request_repaint();
            return;
        }
        self.frame.begin();
        let mut queue = CommandQueue::default();
        self.deliveries(&mut queue);
        self.update_derived();
        self.draw(ui, &mut queue);
        for command in queue.drain() {
            self.run(command);
        }
        self.end_frame(&egui_ctx);
    }

    /// Step 2: every part of the UI draws from one context and queues commands.
    fn draw(&mut self, ui: &mut egui::Ui, queue: &mut CommandQueue) {
        let ctx = ViewerContext {
            document: &self.document,
            settings: &self.settings,
            derived: &self.derived,
            session: &self.session,
            frame: &self.frame,
            transform: self.canvas_output.map(|out| out.transform),
            hover_world: self.canvas_output.and_then(|out| out.hover_world),
            canvas_mode: self.canvas_output.map(|out| out.mode),
        };
        for command in shortcuts::commands(ui.ctx(), &ctx) {
            queue.push(command);
        }
        let width = ui.available_width();
        let height = ui.available_height();
        let narrow = width < NARROW_WIDTH;
        let frame = panel_frame(ui, self.session.panels_on_clear);
        egui::Panel::top("toolbar")
            .frame(frame)
            .show(ui, |ui| Toolbar { narrow }.ui(ui, &ctx, queue));
        egui::Panel::bottom("status")
            .frame(frame)
            .show(ui, |ui| StatusBar.ui(ui, &ctx, queue));
        // Where the side panel goes: (its placement, the panel, its default size and range,
        // whether its size is a width).
        let placement = if !narrow && width < UPRIGHT_MAX_WIDTH && height > width {
            // A tablet held upright: a side panel would leave the canvas a tall narrow strip in
            // which the scene fits small, so the panel sits under the canvas, always shown.
            let range = (0.25 * height)..=(0.6 * height);
            Some((
                "below",
                egui::Panel::bottom("below"),
                0.42 * height,
                range,
                false,
            ))
        } else if !narrow {
            // The canvas keeps at least 55 % of the width, so wide content cannot squeeze it.
            let range = 300.0..=(0.45 * width).max(300.0);
            Some(("side", egui::Panel::right("side"), 380.0, range, true))
        } else if self.session.sheet_open {
            // On a phone the canvas comes first; the panel is a bottom sheet under it.
            let range = (0.2 * height)..=(0.6 * height);
            Some((
                "sheet",
                egui::Panel::bottom("sheet"),
                0.45 * height,
                range,
                false,
            ))
        } else {
            None
        };
        if let Some((name, panel, default, range, across)) = placement {
            // It starts at the size it was last resized to (a setting), else its default.
            let size = ctx.settings.panel_size(name).unwrap_or(default);
            let side = &mut self.panels.side;
            let drawn = panel
                .frame(frame)
                .resizable(true)
                .default_size(size)
                .size_range(range)
                .show(ui, |ui| side.ui(ui, &ctx, queue))
                .response
                .rect;
            let drawn = if across {
                drawn.width()
            } else {
                drawn.height()
            };
            // A resize is kept once the pointer lets go, so that the next visit starts there.
            if !ui.input(|i| i.pointer.any_down()) && (drawn - size).abs() > 1.0 {
                queue.push(UiCommand::PanelSize {
                    panel: name,
                    size: drawn,
                });
            }
        }
        // A value typed into a field of the panel and refused there: the one-line error.
        if let Some(why) = crate::panels::widgets::take_typed_refusal(ui.ctx()) {
            queue.push(UiCommand::RefuseTyped(why));
        }
        PasteWindow.ui(ui, &ctx, queue);
        HelpWindow.ui(ui, &ctx, queue);
        let canvas = &mut self.canvas;
        let output = egui::CentralPanel::no_frame()
            .show(ui, |ui| canvas::ui(ui, &ctx, canvas, queue))
            .inner;
        self.canvas_output = Some(output);
    }

    /// Step 4: gestures, playback and the background jobs.
    fn end_frame(&mut self, egui_ctx: &egui::Context) {
        let pointer_down = egui_ctx.input(|i| i.pointer.any_down());
        if !pointer_down {
            self.document.end_gesture();
        }
        let dragging = self.canvas_output.is_some_and(|out| out.dragging);
        self.session.interacting = pointer_down && (dragging || egui_ctx.dragged_id().is_some());

        let end = self.context().simulation_end();
        let dt = f64::from(egui_ctx.input(|i| i.stable_dt));
        if self
            .session
            .playback
            .advance(dt, self.settings.speed, end, self.settings.looping)
        {
            egui_ctx.request_repaint();
        }

        let start = Instant::now();
        let turn = self.derived.run_jobs(self.session.interacting, || {
            start.elapsed().as_secs_f64() * 1e3 < JOB_BUDGET_MS
        });
        if turn.steps > 0 {
            self.frame.jobs_ms = self.frame.jobs_ms.max(start.elapsed().as_secs_f64() * 1e3);
        }
        if let Some(failure) = self.derived.sweep.as_mut().and_then(SweepJob::take_failure) {
            self.session.error = Some(ViewerError::Sweep(failure));
        }
        // Refine after a drag; keep going while jobs have work.
        if turn.work_left
            || self.derived.scene_has_work()
            || self.session.interacting
            || self.frame.draft
        {
            egui_ctx.request_repaint();
        }
    }
}

/// The toolbar's, the status bar's and the side panel's frame: egui's, without its fill where
/// eframe clears the frame to that colour already ([`Session::panels_on_clear`]).
fn panel_frame(ui: &egui::Ui, panels_on_clear: bool) -> egui::Frame {
    let frame = egui::Frame::side_top_panel(ui.style());
    if panels_on_clear {
        frame.fill(egui::Color32::TRANSPARENT)
    } else {
        frame
    }
}

impl eframe::App for App {
    /// The panels' colour (see [`Session::panels_on_clear`]); the canvas is covered by its own
    /// layers.
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.ui_root(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        for (key, text) in persistence::texts(self.document.scene(), &self.settings) {
            storage.set_string(key, text);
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
    use crate::command::PlaybackCommand;
    use apf_core::DVec2;

    fn app() -> App {
        App::with_scene(Scene::paper_default(), Settings::default())
    }

    #[test]
    fn commands_edit_select_and_undo() {
        let mut app = app();
        let before = app.document().scene().clone();
        let add = DocumentCommand::edit(DocumentEdit::AddObstacle(
            DVec2::new(0.5, 0.8),
            apf_core::edit::ObstacleKind::Disc,
        ));
        app.submit(add).expect("valid");
        assert_eq!(app.document().scene().obstacles.len(), 2);
        assert_eq!(app.session().selection, Some(Selection::Obstacle(1)));
        app.submit(DocumentCommand::Undo).expect("undo");
        assert_eq!(app.document().scene(), &before);
        assert_eq!(
            app.session().selection,
            None,
            "the selection named the removed obstacle"
        );
        app.submit(DocumentCommand::Redo).expect("redo");
        assert_eq!(app.document().scene().obstacles.len(), 2);
        // A new attractor is selected and becomes the plotted one.
        let add = DocumentCommand::edit(DocumentEdit::AddAttractor(DVec2::new(0.5, 1.0)));
        app.submit(add).expect("valid");
        assert_eq!(app.settings().slider_attractor, 1);
        let remove = DocumentCommand::edit(DocumentEdit::Remove(Selection::Attractor(1).element()));
        app.submit(remove).expect("valid");
        assert_eq!(app.settings().slider_attractor, 0);
        assert_eq!(app.session().selection, None);
    }

    #[test]
    fn bad_text_keeps_the_scene_and_says_why() {
        let mut app = app();
        let scene = app.document().scene().clone();
        let revision = app.document().revision();
        let error = app.load_text("{ bad").expect_err("not json");
        let message = error.to_string();
        assert!(
            message.starts_with("This is not a scene APF Lab can open: ")
                && message.ends_with("Your scene is unchanged."),
            "{message}"
        );
        assert_eq!(app.document().scene(), &scene);
        assert_eq!(app.document().revision(), revision);
        assert_eq!(app.session().error, Some(error));
        app.submit(UiCommand::DismissError).expect("dismissed");
        assert_eq!(app.session().error, None);
        // A sweep that cannot start says why in the viewer's words, with no CLI flag.
        let bad = crate::sweep::SweepSettings {
            path: "robot.strat.1".to_owned(),
            ..Default::default()
        };
        let error = app
            .submit(JobCommand::StartSweep(bad))
            .expect_err("bad path");
        assert_eq!(
            error.to_string(),
            "The sweep could not run: parameter robot.strat.1: `robot` has no field `strat`."
        );
        assert!(!error.to_string().contains("--"));
    }

    #[test]
    fn view_settings_and_playback_commands() {
        let mut app = app();
        let view = View {
            center: DVec2::new(1.0, 2.0),
            scale: 50.0,
        };
        app.submit(ViewCommand::SetView(view)).expect("ok");
        assert_eq!(app.settings().view, view);
        // A broken view is refused; the view stays.
        let broken = View {
            center: DVec2::new(f64::NAN, 0.0),
            scale: 50.0,
        };
        app.submit(ViewCommand::SetView(broken)).expect("ok");
        assert_eq!(app.settings().view, view);
        let mut settings = app.settings().clone();
        settings.isoline_count = 500;
        app.submit(settings).expect("ok");
        assert_eq!(app.settings().isoline_count, crate::settings::MAX_ISOLINES);
        app.submit(PlaybackCommand::Seek(3.0)).expect("ok");
        assert_eq!(app.session().playback.time, 3.0);
        app.submit(PlaybackCommand::TogglePlay).expect("ok");
        assert!(app.session().playback.playing);
        app.submit(DocumentCommand::Load(Box::new(Scene::paper_default())))
            .expect("ok");
        assert!(
            !app.session().playback.playing,
            "a load resets the playback"
        );
        app.submit(UiCommand::TogglePaste).expect("ok");
        app.submit(UiCommand::SetPasteText("{".to_owned()))
            .expect("ok");
        assert_eq!(app.session().paste.as_deref(), Some("{"));
    }
}
