//! The canvas layers: one table, [`LAYERS`], holds each layer's id, label, default visibility,
//! the `apf render` figure layer it maps to, and its paint function (one file per layer). The
//! Layers menu, the persisted [`Layers`], the painting order and the figure export all read the
//! table, so a new layer is one row and one file.
//!
//! Layers only draw what is already computed: nothing here computes anything about the field.

mod attractors;
mod axis;
mod critical_points;
mod goal_start;
mod heatmap;
mod holonomic;
mod isolines;
mod obstacles;
mod robot;
pub(crate) mod shapes;
mod streamlines;
mod sweep_family;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::ViewTransform;
use crate::context::ViewerContext;
use crate::derived::SceneOutputs;

pub(crate) use heatmap::HeatTexture;

/// What a layer's paint function gets.
pub struct Painting<'a> {
    /// The canvas painter, clipped to the canvas.
    pub painter: &'a egui::Painter,
    /// The world↔screen transform of this frame.
    pub t: &'a ViewTransform,
    /// The frame's context.
    pub ctx: &'a ViewerContext<'a>,
    /// The scene-level outputs drawn.
    pub outputs: &'a SceneOutputs,
    /// The canvas's response (hover tooltips).
    pub response: &'a egui::Response,
    /// The heatmap's texture cache.
    pub(crate) heat: &'a mut Option<HeatTexture>,
}

/// One row of the layer table.
#[derive(Clone, Copy)]
pub struct LayerSpec {
    /// The id, also the key in the stored settings.
    pub id: &'static str,
    /// The label in the Layers menu.
    pub label: &'static str,
    /// Whether it is shown by default.
    pub default: bool,
    /// The `apf render --layers` name of the figure layer that draws it, if any.
    pub figure: Option<&'static str>,
    /// Paints it.
    pub paint: fn(&mut Painting<'_>),
}

/// Every layer, in painting order (back to front).
pub const LAYERS: &[LayerSpec] = &[
    LayerSpec {
        id: "heatmap",
        label: "Heatmap of U_t",
        default: true,
        figure: Some("heatmap"),
        paint: heatmap::paint,
    },
    LayerSpec {
        id: "isolines",
        label: "Isolines",
        default: true,
        figure: Some("isolines"),
        paint: isolines::paint,
    },
    LayerSpec {
        id: "streamlines",
        label: "Streamlines of −∇U_t",
        default: true,
        figure: Some("streamlines"),
        paint: streamlines::paint,
    },
    LayerSpec {
        id: "axis",
        label: "x' axis and x˜'",
        default: true,
        figure: None,
        paint: axis::paint,
    },
    LayerSpec {
        id: "obstacles",
        label: "Obstacles and R_o*",
        default: true,
        figure: None,
        paint: obstacles::paint,
    },
    LayerSpec {
        id: "attractors",
        label: "Attractors and R_a*",
        default: true,
        figure: None,
        paint: attractors::paint,
    },
    LayerSpec {
        id: "goal_start",
        label: "Goal and start",
        default: true,
        figure: None,
        paint: goal_start::paint,
    },
    LayerSpec {
        id: "sweep_family",
        label: "Sweep family of paths",
        default: true,
        figure: None,
        paint: sweep_family::paint,
    },
    LayerSpec {
        id: "holonomic",
        label: "Holonomic path",
        default: true,
        figure: Some("path"),
        paint: holonomic::paint,
    },
    LayerSpec {
        id: "robot",
        label: "Robot path and footprint",
        default: true,
        figure: Some("path"),
        paint: robot::paint,
    },
    LayerSpec {
        id: "critical_points",
        label: "Critical points",
        default: true,
        figure: Some("critical"),
        paint: critical_points::paint,
    },
];

/// The layer of `id`, if the table has it.
pub fn spec(id: &str) -> Option<&'static LayerSpec> {
    LAYERS.iter().find(|layer| layer.id == id)
}

/// Which layers are shown: stored as `{id: bool}`; an id not stored has its default, an id the
/// table does not know is ignored.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Layers {
    shown: BTreeMap<String, bool>,
}

impl Layers {
    /// Whether layer `id` is shown.
    pub fn is_shown(&self, id: &str) -> bool {
        spec(id).is_some_and(|layer| self.shown.get(id).copied().unwrap_or(layer.default))
    }

    /// The same layers with `id` shown or hidden.
    pub fn with(mut self, id: &str, shown: bool) -> Self {
        self.shown.insert(id.to_owned(), shown);
        self
    }

    /// The figure layers of the shown canvas layers: what `apf render --layers` takes.
    pub fn figure_layers(&self) -> apf_figure::Layers {
        let names: Vec<&str> = LAYERS
            .iter()
            .filter(|layer| self.is_shown(layer.id))
            .filter_map(|layer| layer.figure)
            .collect();
        // The table names only apf_figure's layers (tested), so nothing is dropped here.
        apf_figure::Layers::parse(&names.join(",")).unwrap_or(apf_figure::Layers::all(false))
    }
}

/// Paints every shown layer, back to front.
pub fn paint_all(painting: &mut Painting<'_>) {
    for layer in LAYERS {
        if painting.ctx.settings.layers.is_shown(layer.id) {
            (layer.paint)(painting);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_consistent_with_the_figures() {
        let mut ids: Vec<&str> = LAYERS.iter().map(|l| l.id).collect();
        ids.sort_unstable();
        ids.dedup();
        assert_eq!(ids.len(), LAYERS.len(), "ids are unique");
        for layer in LAYERS {
            if let Some(name) = layer.figure {
                assert!(apf_figure::LAYER_NAMES.contains(&name), "{name}");
            }
        }
        // Every figure layer is reachable from the canvas.
        for name in apf_figure::LAYER_NAMES {
            assert!(LAYERS.iter().any(|l| l.figure == Some(name)), "{name}");
        }
        let all = Layers::default();
        assert_eq!(all.figure_layers(), apf_figure::Layers::default());
        let no_paths = all.clone().with("robot", false).with("holonomic", false);
        assert!(!no_paths.figure_layers().path);
        assert!(
            all.clone().with("robot", false).figure_layers().path,
            "one of the two"
        );
    }

    #[test]
    fn stored_layers_read_the_old_format() {
        let layers: Layers =
            serde_json::from_str(r#"{"heatmap": false, "isolines": true, "retired": true}"#)
                .expect("json");
        assert!(!layers.is_shown("heatmap"));
        assert!(layers.is_shown("streamlines"), "not stored: the default");
        assert!(!layers.is_shown("retired"), "unknown to the table");
    }
}
