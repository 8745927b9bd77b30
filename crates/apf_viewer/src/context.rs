//! The read-only view of one frame that the toolbar, the side panel and the canvas all draw
//! from. It is built once the derived data is up to date, so every part of a frame shows the
//! same scene and the same numbers; changes go back as commands.

use apf_core::{DVec2, Scene};

use crate::canvas::{ViewTransform, gpu_field};
use crate::derived::{Derived, SceneOutputs};
use crate::document::Document;
use crate::frame_stats::FrameStats;
use crate::session::Session;
use crate::settings::Settings;

/// Everything a part of the UI may read in a frame.
#[derive(Clone, Copy)]
pub struct ViewerContext<'a> {
    /// The document: the scene, its revision and its history.
    pub document: &'a Document,
    /// The persisted settings.
    pub settings: &'a Settings,
    /// The derived data, up to date with the document.
    pub derived: &'a Derived,
    /// The session: selection, tool, playback, messages.
    pub session: &'a Session,
    /// The frame timings.
    pub frame: &'a FrameStats,
    /// The canvas's transform as last drawn (`None` before the first canvas frame).
    pub transform: Option<ViewTransform>,
    /// The cursor's world position over the canvas, in metres.
    pub hover_world: Option<DVec2>,
    /// The view mode the canvas was last drawn in (`None` before its first frame).
    pub canvas_mode: Option<crate::settings::ViewMode>,
}

impl<'a> ViewerContext<'a> {
    /// The scene being edited.
    pub fn scene(&self) -> &'a Scene {
        self.document.scene()
    }

    /// Whether the GPU field pass draws the heatmap and the isolines: it is installed, the
    /// settings ask for it and the scene fits its uniforms (else the CPU path draws them, see
    /// [`ViewerContext::gpu_field_refusal`]).
    pub fn gpu_field(&self) -> bool {
        self.session.gpu_field
            && self.settings.renderer == crate::settings::Renderer::Gpu
            && self.gpu_field_refusal().is_none()
    }

    /// Why the GPU field pass cannot draw this scene, if so: its walls and polygons have more
    /// segments than the pass holds ([`gpu_field::check`]). The 2D canvas then draws the CPU
    /// heatmap and isolines, and the 3D view says why it shows nothing.
    pub fn gpu_field_refusal(&self) -> Option<gpu_field::TooManySegments> {
        self.outputs()
            .and_then(|outputs| gpu_field::check(&outputs.field).err())
    }

    /// The scene as drawn: the document's scene frozen at the time the outputs show (moving
    /// obstacles where they are at the timeline's time), else the document's scene.
    pub fn shown_scene(&self) -> &'a Scene {
        self.outputs()
            .map_or_else(|| self.scene(), |outputs| &outputs.scene)
    }

    /// The scene-level outputs of this frame (`None` only if the scene could not be analysed).
    pub fn outputs(&self) -> Option<&'a SceneOutputs> {
        self.derived.outputs()
    }

    /// The start heading actually used: the scene's, or −∇U_t at the start.
    pub fn start_heading(&self) -> f64 {
        self.outputs().map_or(0.0, SceneOutputs::start_heading)
    }

    /// The world point at the centre of the canvas, with the digits a point resolves (the goal
    /// before the first canvas frame): where the toolbar adds an element.
    pub fn view_center(&self) -> DVec2 {
        self.transform.map_or(self.scene().goal.position, |t| {
            t.resolved(t.to_world(t.rect.center()))
        })
    }

    /// The end time of the run shown.
    pub fn simulation_end(&self) -> f64 {
        self.outputs()
            .map_or(0.0, |s| s.simulation(self.settings.model).time)
    }
}
