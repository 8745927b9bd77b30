//! The state of one session that is not persisted and not derived: the selection, the tool, the
//! paste window, the last share link and export, and the messages shown in the status bar.

use apf_core::edit::Element;

use crate::canvas::Tool;
use crate::error::ViewerError;
use crate::playback::Playback;

/// A selectable scene element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Selection {
    /// `scene.obstacles[i]`.
    Obstacle(usize),
    /// `scene.attractors[i]`.
    Attractor(usize),
}

impl Selection {
    /// The element of the scene it selects.
    pub fn element(self) -> Element {
        match self {
            Self::Obstacle(i) => Element::Obstacle(i),
            Self::Attractor(i) => Element::Attractor(i),
        }
    }

    /// The selection of `element`, when it is selectable.
    pub fn of(element: Element) -> Option<Self> {
        match element {
            Element::Obstacle(i) | Element::ObstaclePoint(i, _) => Some(Self::Obstacle(i)),
            Element::Attractor(i) => Some(Self::Attractor(i)),
            Element::Start | Element::Goal => None,
        }
    }

    /// Whether it still names an element of a scene with these counts.
    pub fn exists(self, obstacles: usize, attractors: usize) -> bool {
        match self {
            Self::Obstacle(i) => i < obstacles,
            Self::Attractor(i) => i < attractors,
        }
    }
}

/// The session's state.
#[derive(Clone, Debug, Default)]
pub struct Session {
    /// The selected element.
    pub selection: Option<Selection>,
    /// What a drag on empty canvas does.
    pub tool: Tool,
    /// The playback of the run.
    pub playback: Playback,
    /// The paste window's text, when it is open.
    pub paste: Option<String>,
    /// The last share link made.
    pub share_link: Option<String>,
    /// The name and size in bytes of the last file exported.
    pub last_export: Option<(String, usize)>,
    /// The last error; the scene was left untouched.
    pub error: Option<ViewerError>,
    /// A notice shown until dismissed (e.g. "the stored state was corrupt").
    pub notice: Option<String>,
    /// Where native exports are written (`None`: the working directory); unused on the web.
    pub export_dir: Option<std::path::PathBuf>,
    /// Whether the panel's bottom sheet is open (narrow screens only; the canvas comes first).
    pub sheet_open: bool,
    /// Whether the legend is unfolded on a compact (phone) canvas; a wide canvas always shows it.
    pub legend_open: bool,
    /// Whether the help window is open (on the first visit it opens by itself).
    pub help_open: bool,
    /// The graphics backend in words ("wgpu on WebGL2 (…)"), once the renderer is known.
    pub graphics: Option<String>,
    /// Whether the GPU field pass is installed on the wgpu device the frames are drawn with
    /// (see [`crate::canvas::gpu_field::install`]).
    pub gpu_field: bool,
    /// Whether the 3D surface keeps its nodes' heights in a texture
    /// ([`crate::canvas::gpu_field::surface::caches_heights`]).
    pub surface_heights_cached: bool,
    /// The 3D view's samples per pixel
    /// ([`crate::canvas::gpu_field::InstallOptions::surface_samples`]); 0 without the GPU passes.
    pub surface_samples: u32,
    /// Whether the wgpu adapter is a software rasteriser ([`crate::graphics::is_software`]).
    pub software_renderer: bool,
    /// Whether the user is dragging something (a canvas marker, a pan or a widget).
    pub interacting: bool,
    /// Whether eframe clears each frame to the panels' colour ([`crate::App`]'s `clear_color`),
    /// so that the toolbar, the status bar and the side panel draw no fill of their own: a
    /// software rasteriser pays every pixel of every egui shape through egui's shader, and the
    /// clear costs next to nothing. Off where nothing clears to it (kittest's harness).
    pub panels_on_clear: bool,
}

impl Session {
    /// The fraction of the canvas's resolution the GPU passes render at: 1, or
    /// [`crate::graphics::SOFTWARE_RESOLUTION`] on a software rasteriser.
    pub fn field_resolution(&self) -> f32 {
        if self.software_renderer {
            crate::graphics::SOFTWARE_RESOLUTION
        } else {
            1.0
        }
    }
}
