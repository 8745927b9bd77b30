//! The viewer's persisted settings, kept apart from the scene: the camera, the visible layers,
//! the heatmap and isolines, playback, the panels' inputs. Each field is read on its own, so one
//! stored value that no longer fits falls back to its default and costs nothing else.

use std::collections::BTreeMap;

use apf_core::DVec2;
use apf_core::analysis::{HeatScaling, LevelSpacing};
use apf_core::sim::Model;
use serde::{Deserialize, Serialize};

use crate::canvas::layers::Layers;
use crate::lesson::LessonState;
use crate::sweep::SweepSettings;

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

impl View {
    /// Whether the view must be fitted to the scene before drawing.
    pub fn needs_fit(&self) -> bool {
        !(self.scale.is_finite() && self.scale > 0.0 && self.center.is_finite())
    }
}

/// Who draws the heatmap and the isolines of the canvas.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Renderer {
    /// The GPU, per pixel, where a wgpu device runs the field pass; else the CPU.
    #[default]
    Gpu,
    /// The CPU: a sampled grid as a texture and the isolines as shapes (the export's path).
    Cpu,
}

impl Renderer {
    /// The name in the test hook and the menus.
    pub fn name(self) -> &'static str {
        match self {
            Self::Gpu => "gpu",
            Self::Cpu => "cpu",
        }
    }
}

/// What the canvas shows: the plane, the surface of U_t, or both side by side.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ViewMode {
    /// The 2D canvas.
    #[default]
    Plane,
    /// The 3D surface of U_t.
    Surface,
    /// The plane on the left, the surface on the right.
    Split,
}

impl ViewMode {
    /// The name in the test hook and the toolbar: `2d`, `3d` or `split`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Plane => "2d",
            Self::Surface => "3d",
            Self::Split => "split",
        }
    }

    /// The mode of `name` (see [`ViewMode::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        [Self::Plane, Self::Surface, Self::Split]
            .into_iter()
            .find(|mode| mode.name() == name)
    }

    /// Whether the 2D canvas is shown.
    pub fn shows_plane(self) -> bool {
        self != Self::Surface
    }

    /// Whether the surface is shown.
    pub fn shows_surface(self) -> bool {
        self != Self::Plane
    }
}

/// The 3D view's camera: it orbits the scene's region.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Orbit {
    /// The camera's direction about the vertical, in degrees counter-clockwise from +x.
    pub azimuth: f64,
    /// Its height above the floor's plane, in degrees (5 to 89).
    pub elevation: f64,
    /// 1 frames the region; larger is closer (0.3 to 8).
    pub zoom: f64,
    /// Where it looks, relative to the region's centre, in metres.
    pub target: DVec2,
    /// Where the surface is clipped, as a multiple of the clamped heat scale's top (0.1 to 20):
    /// the repulsive peaks dominate the picture otherwise.
    pub clip: f64,
}

impl Default for Orbit {
    fn default() -> Self {
        Self {
            azimuth: 300.0,
            elevation: 35.0,
            zoom: 1.0,
            target: DVec2::ZERO,
            clip: 1.0,
        }
    }
}

impl Orbit {
    /// The value of U_t the surface is cut at: `clip` times the span of the `clamped` heat
    /// scale (the scene's, clamped) above its low end.
    pub fn clip_height(&self, clamped: &apf_core::analysis::HeatScale) -> f64 {
        clamped.low + (clamped.high - clamped.low) * self.clip
    }

    /// The camera with every value inside its range (a stored or dragged value may not be).
    pub fn clamped(self) -> Self {
        let finite = |v: f64, default: f64| if v.is_finite() { v } else { default };
        let defaults = Self::default();
        Self {
            azimuth: finite(self.azimuth, defaults.azimuth).rem_euclid(360.0),
            elevation: finite(self.elevation, defaults.elevation).clamp(5.0, 89.0),
            zoom: finite(self.zoom, 1.0).clamp(0.3, 8.0),
            target: if self.target.is_finite() {
                self.target
            } else {
                DVec2::ZERO
            },
            clip: finite(self.clip, 1.0).clamp(0.1, 20.0),
        }
    }
}

/// The most isolines drawn.
pub const MAX_ISOLINES: usize = 80;
/// The playback speeds offered, in simulated seconds per real second.
pub const SPEEDS: [f64; 7] = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0];
/// The range of an exported figure's sides, in pixels.
pub const EXPORT_SIDE: std::ops::RangeInclusive<u32> = 200..=4000;

/// Everything that persists across reloads but the scene.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The camera.
    #[serde(deserialize_with = "or_default")]
    pub view: View,
    /// The visible layers.
    #[serde(deserialize_with = "or_default")]
    pub layers: Layers,
    /// The heatmap's scaling (the log scale by default; a stored choice is kept).
    #[serde(deserialize_with = "or_default")]
    pub heat_scale: HeatScaling,
    /// The number of isolines.
    #[serde(deserialize_with = "or_default")]
    pub isoline_count: usize,
    /// Their spacing.
    #[serde(deserialize_with = "or_default")]
    pub level_spacing: LevelSpacing,
    /// The robot model shown on the timeline and reported.
    #[serde(deserialize_with = "or_default")]
    pub model: Model,
    /// The playback speed multiplier.
    #[serde(deserialize_with = "or_default")]
    pub speed: f64,
    /// Whether the playback starts again at the end.
    #[serde(deserialize_with = "or_default")]
    pub looping: bool,
    /// The attractor the plots and the x' axis are for.
    #[serde(deserialize_with = "or_default")]
    pub slider_attractor: usize,
    /// The design rule's distance R, in metres.
    #[serde(deserialize_with = "or_default")]
    pub design_distance: f64,
    /// The design rule's percentage p.
    #[serde(deserialize_with = "or_default")]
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
    /// Whether the first-visit introduction was read and closed.
    #[serde(deserialize_with = "or_default")]
    pub intro_seen: bool,
    /// The free cross-section line drawn on the canvas, from and to, in metres.
    #[serde(deserialize_with = "or_default")]
    pub section: Option<[DVec2; 2]>,
    /// Who draws the heatmap and the isolines.
    #[serde(deserialize_with = "or_default")]
    pub renderer: Renderer,
    /// The plane, the surface or both.
    #[serde(deserialize_with = "or_default")]
    pub view_mode: ViewMode,
    /// The 3D view's camera.
    #[serde(deserialize_with = "or_default")]
    pub orbit: Orbit,
    /// The side panel's sections that were opened or closed, by title, and whether they are
    /// open; the others are as their panel starts them (see [`Settings::section_open`]).
    #[serde(deserialize_with = "or_default")]
    pub side_sections: BTreeMap<String, bool>,
    /// The sizes the side panel was resized to, in points, by placement (see
    /// [`Settings::panel_size`]).
    #[serde(deserialize_with = "or_default")]
    pub panel_sizes: BTreeMap<String, f32>,
}

/// Reads a stored setting, or its default when the stored value does not fit.
fn or_default<'de, D, T>(deserializer: D) -> Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de> + Default,
{
    let value = serde_json::Value::deserialize(deserializer)?;
    Ok(T::deserialize(value).unwrap_or_default())
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            view: View::default(),
            layers: Layers::default(),
            heat_scale: HeatScaling::default(),
            isoline_count: 24,
            level_spacing: LevelSpacing::Quantile,
            model: Model::Unicycle,
            speed: 4.0,
            looping: false,
            slider_attractor: 0,
            design_distance: 0.25,
            design_percent: 30.0,
            export_size: [1600, 1200],
            sweep: SweepSettings::default(),
            lesson: LessonState::default(),
            intro_seen: false,
            section: None,
            renderer: Renderer::default(),
            view_mode: ViewMode::default(),
            orbit: Orbit::default(),
            side_sections: BTreeMap::new(),
            panel_sizes: BTreeMap::new(),
        }
    }
}

/// The placements of the side panel whose size is kept: beside the canvas ("side"), under it
/// on an upright tablet ("below"), and the phone's bottom sheet ("sheet").
pub const PANEL_PLACEMENTS: [&str; 3] = ["below", "sheet", "side"];
/// The panel sizes kept, in points (each placement also clamps to its window).
pub const PANEL_SIZES: std::ops::RangeInclusive<f32> = 50.0..=10_000.0;

/// The most side-panel sections whose state is kept (there are about a dozen).
pub const MAX_SIDE_SECTIONS: usize = 64;
/// The longest section title whose state is kept, in bytes.
pub const MAX_SECTION_TITLE: usize = 80;

impl Settings {
    /// The size the side panel's `placement` was resized to, if it was.
    pub fn panel_size(&self, placement: &str) -> Option<f32> {
        self.panel_sizes.get(placement).copied()
    }

    /// Whether the side panel's section `title` is open: as it was last opened or closed, or
    /// `default_open` if it never was.
    pub fn section_open(&self, title: &str, default_open: bool) -> bool {
        self.side_sections
            .get(title)
            .copied()
            .unwrap_or(default_open)
    }

    /// The settings with every value inside the range its control offers (stored values may
    /// come from an older version or be edited by hand), for a scene of `attractors` attractors.
    pub fn sanitized(mut self, attractors: usize) -> Self {
        let defaults = Self::default();
        if self.view.needs_fit() {
            self.view = View::default();
        }
        self.isoline_count = self.isoline_count.min(MAX_ISOLINES);
        self.orbit = self.orbit.clamped();
        if !SPEEDS.contains(&self.speed) {
            self.speed = defaults.speed;
        }
        if self.slider_attractor >= attractors {
            self.slider_attractor = 0;
        }
        if !(self.design_distance.is_finite() && (1e-4..=100.0).contains(&self.design_distance)) {
            self.design_distance = defaults.design_distance;
        }
        if !(self.design_percent.is_finite() && (0.01..=100.0).contains(&self.design_percent)) {
            self.design_percent = defaults.design_percent;
        }
        for side in &mut self.export_size {
            *side = (*side).clamp(*EXPORT_SIDE.start(), *EXPORT_SIDE.end());
        }
        if !(self.sweep.from.is_finite() && self.sweep.to.is_finite()) {
            self.sweep = SweepSettings::default();
        }
        self.lesson = self.lesson.clamped();
        // A hand-edited store could name any number of sections; the panel has a dozen.
        self.side_sections
            .retain(|title, _| title.len() <= MAX_SECTION_TITLE);
        while self.side_sections.len() > MAX_SIDE_SECTIONS {
            self.side_sections.pop_last();
        }
        self.panel_sizes.retain(|name, size| {
            PANEL_PLACEMENTS.contains(&name.as_str()) && PANEL_SIZES.contains(size)
        });
        if self
            .section
            .is_some_and(|[a, b]| !(a.is_finite() && b.is_finite()))
        {
            self.section = None;
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stored_panel_sizes_are_kept_for_known_placements_within_bounds() {
        let mut value = serde_json::to_value(Settings::default()).expect("json");
        value["panel_sizes"] = serde_json::json!({
            "side": 520.0, "sheet": 1e9, "below": -3.0, "elsewhere": 400.0
        });
        let settings = serde_json::from_value::<Settings>(value)
            .expect("read")
            .sanitized(1);
        assert_eq!(settings.panel_size("side"), Some(520.0));
        assert_eq!(settings.panel_size("sheet"), None, "too large");
        assert_eq!(settings.panel_size("below"), None, "negative");
        assert_eq!(settings.panel_size("elsewhere"), None, "no such placement");
    }

    #[test]
    fn a_stored_section_state_is_kept_within_bounds() {
        let mut value = serde_json::to_value(Settings::default()).expect("json");
        let many: serde_json::Map<String, serde_json::Value> = (0..1000)
            .map(|i| {
                (
                    format!("section {i:04}"),
                    serde_json::Value::Bool(i % 2 == 0),
                )
            })
            .chain([("x".repeat(500), serde_json::Value::Bool(false))])
            .collect();
        value["side_sections"] = serde_json::Value::Object(many);
        let settings = serde_json::from_value::<Settings>(value)
            .expect("read")
            .sanitized(1);
        assert_eq!(settings.side_sections.len(), MAX_SIDE_SECTIONS);
        assert!(settings.section_open("section 0000", false));
        assert!(!settings.section_open("section 0001", true));
        assert!(settings.section_open(&"x".repeat(500), true), "dropped");
        // Not a map of booleans: the defaults, and nothing else is lost.
        let mut value = serde_json::to_value(Settings::default()).expect("json");
        value["side_sections"] = serde_json::json!({"Presets": "yes"});
        value["isoline_count"] = serde_json::json!(12);
        let settings = serde_json::from_value::<Settings>(value).expect("read");
        assert!(settings.side_sections.is_empty());
        assert_eq!(settings.isoline_count, 12);
    }

    #[test]
    fn a_bad_stored_value_falls_back_alone() {
        let mut value = serde_json::to_value(Settings::default()).expect("json");
        value["isoline_count"] = serde_json::json!(12);
        value["sweep"]["from"] = serde_json::Value::Null;
        value["speed"] = serde_json::json!("fast");
        value["export_size"] = serde_json::json!([5000, 300]);
        value["slider_attractor"] = serde_json::json!(5);
        let settings: Settings = serde_json::from_value(value).expect("read");
        let settings = settings.sanitized(1);
        assert_eq!(settings.isoline_count, 12);
        assert_eq!(settings.sweep, SweepSettings::default());
        assert_eq!(settings.speed, 4.0);
        assert_eq!(settings.export_size, [4000, 300]);
        assert_eq!(settings.slider_attractor, 0);
    }

    #[test]
    fn a_stored_heat_scale_is_kept_and_a_missing_one_takes_the_default() {
        let read = |json: &str| -> Settings { serde_json::from_str(json).expect("read") };
        // Settings stored before the default became the log scale keep the user's choice.
        assert_eq!(
            read(r#"{"heat_scale": "clamped"}"#).heat_scale,
            HeatScaling::Clamped
        );
        assert_eq!(
            read(r#"{"heat_scale": "log"}"#).heat_scale,
            HeatScaling::Log
        );
        assert_eq!(read("{}").heat_scale, HeatScaling::Log, "the default");
        let unknown = read(r#"{"heat_scale": "sqrt", "isoline_count": 7}"#);
        assert_eq!(unknown.heat_scale, HeatScaling::Log);
        assert_eq!(unknown.isoline_count, 7, "the rest is read");
        assert_eq!(Settings::default().heat_scale, HeatScaling::Log);
    }
}
