//! The canvas layers: one table, [`LAYERS`], holds each layer's id, label, default visibility,
//! the `apf render` figure layer it maps to, its paint function and the symbols of the style
//! table it shows (one file per layer). The Layers menu, the persisted [`Layers`], the painting
//! order, the legend and the figure export all read the table, so a new layer is one row and one
//! file.
//!
//! Layers only draw what is already computed: nothing here computes anything about the field.

mod attractors;
mod axis;
mod colorbar;
mod critical_points;
mod goal_start;
mod heatmap;
mod holonomic;
mod isolines;
pub mod legend;
mod mesh_cache;
mod obstacles;
mod robot;
mod scale_bar;
pub(crate) mod shapes;
mod streamlines;
mod sweep_family;

use std::collections::BTreeMap;

use apf_core::analysis::HeatScale;
use apf_core::edit::Element;
use apf_figure::style::Symbol;
use serde::{Deserialize, Serialize};

use super::ViewTransform;
use super::interaction::Handle;
use crate::context::ViewerContext;
use crate::derived::SceneOutputs;

pub(crate) use heatmap::HeatTexture;
pub use legend::{COMPACT_WIDTH, KeyRects, key_rects};
pub use mesh_cache::{MeshCache, MeshCaches, MeshKey};
pub use robot::path_symbol;

/// What a layer reads to know what it shows: the frame's context, the outputs drawn and the
/// transform. Enough to list a layer's symbols without painting it (the legend, the test hook).
#[derive(Clone, Copy)]
pub struct LayerView<'a> {
    /// The frame's context.
    pub ctx: &'a ViewerContext<'a>,
    /// The scene-level outputs drawn.
    pub outputs: &'a SceneOutputs,
    /// The world↔screen transform of this frame.
    pub t: &'a ViewTransform,
}

impl LayerView<'_> {
    /// Whether the heatmap lies under the layers (otherwise the canvas is white, as a figure).
    pub fn heatmap_shown(&self) -> bool {
        heatmap_shown(self.ctx)
    }
}

/// Whether the heatmap is drawn under the layers in this frame.
pub fn heatmap_shown(ctx: &ViewerContext<'_>) -> bool {
    ctx.settings.layers.is_shown("heatmap") && ctx.derived.grid.is_some()
}

/// The colour bar of `scale` in the bottom-right corner of `rect`, sized as the plane's: the 3D
/// view's key to the surface's colours.
pub fn colour_bar(painter: &egui::Painter, rect: egui::Rect, scale: &HeatScale) -> egui::Rect {
    colorbar::paint(painter, rect, scale, &legend::KeyMetrics::for_canvas(rect))
}

/// How close the pointer must come to a point mark (a critical point, a tangency point), in
/// screen points, for its tooltip.
pub const HOVER: f32 = 9.0;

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
    /// The tessellated meshes of the streamlines and the paths.
    pub meshes: &'a mut MeshCaches,
    /// The marker under the pointer, when no drag is under way (for the tooltips).
    pub hovered: Option<Handle>,
    /// The tooltips the layers ask for this frame, shown together at the pointer after them.
    pub tooltips: &'a mut Vec<String>,
}

impl Painting<'_> {
    /// What the layer reads.
    pub fn view(&self) -> LayerView<'_> {
        LayerView {
            ctx: self.ctx,
            outputs: self.outputs,
            t: self.t,
        }
    }

    /// Whether the heatmap lies under the layers.
    pub fn heatmap_shown(&self) -> bool {
        heatmap_shown(self.ctx)
    }

    /// What the labels beside the markers lie on.
    pub fn label_ground(&self) -> shapes::Ground {
        if self.heatmap_shown() {
            shapes::Ground::Colour
        } else {
            shapes::Ground::White
        }
    }

    /// The scene element under the pointer (the heading tip counts as the start).
    pub fn hovered_element(&self) -> Option<Element> {
        match self.hovered? {
            Handle::Element(element) => Some(element),
            Handle::Heading => Some(Element::Start),
        }
    }

    /// Asks for `text` in the tooltip at the pointer (one tooltip holds every layer's).
    pub fn tooltip(&mut self, text: String) {
        self.tooltips.push(text);
    }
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
    /// The symbols of the style table it shows in this frame, for the legend.
    pub symbols: fn(&LayerView<'_>) -> Vec<Symbol>,
}

/// Every layer, in painting order (back to front).
pub const LAYERS: &[LayerSpec] = &[
    LayerSpec {
        id: "heatmap",
        label: "Heatmap of U_t",
        default: true,
        figure: Some("heatmap"),
        paint: heatmap::paint,
        symbols: heatmap::symbols,
    },
    LayerSpec {
        id: "isolines",
        label: "Isolines",
        default: true,
        figure: Some("isolines"),
        paint: isolines::paint,
        symbols: isolines::symbols,
    },
    LayerSpec {
        id: "streamlines",
        label: "Streamlines of −∇U_t",
        default: true,
        figure: Some("streamlines"),
        paint: streamlines::paint,
        symbols: streamlines::symbols,
    },
    LayerSpec {
        id: "axis",
        label: "x' axis and tangency point (eq. 19)",
        default: true,
        figure: None,
        paint: axis::paint,
        symbols: axis::symbols,
    },
    LayerSpec {
        id: "obstacles",
        label: "Obstacles and R_o*",
        default: true,
        figure: None,
        paint: obstacles::paint,
        symbols: obstacles::symbols,
    },
    LayerSpec {
        id: "attractors",
        label: "Attractors and R_a*",
        default: true,
        figure: None,
        paint: attractors::paint,
        symbols: attractors::symbols,
    },
    LayerSpec {
        id: "goal_start",
        label: "Goal and start",
        default: true,
        figure: None,
        paint: goal_start::paint,
        symbols: goal_start::symbols,
    },
    LayerSpec {
        id: "sweep_family",
        label: "Sweep family of paths",
        default: true,
        figure: None,
        paint: sweep_family::paint,
        symbols: sweep_family::symbols,
    },
    LayerSpec {
        id: "holonomic",
        label: "Holonomic path",
        default: true,
        figure: Some("path"),
        paint: holonomic::paint,
        symbols: holonomic::symbols,
    },
    LayerSpec {
        id: "robot",
        label: "Robot path and footprint",
        default: true,
        figure: Some("path"),
        paint: robot::paint,
        symbols: robot::symbols,
    },
    LayerSpec {
        id: "critical_points",
        label: "Critical points",
        default: true,
        figure: Some("critical"),
        paint: critical_points::paint,
        symbols: critical_points::symbols,
    },
    LayerSpec {
        id: "legend",
        label: "Legend, colour bar and scale bar",
        default: true,
        figure: None,
        paint: legend::paint,
        symbols: legend::symbols,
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

/// The symbols the shown layers draw in this frame, in the style table's order, each once:
/// what the canvas legend lists.
pub fn legend_symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let mut symbols: Vec<Symbol> = LAYERS
        .iter()
        .filter(|layer| view.ctx.settings.layers.is_shown(layer.id))
        .flat_map(|layer| (layer.symbols)(view))
        .collect();
    symbols.sort_unstable();
    symbols.dedup();
    symbols
}

/// The names of [`legend_symbols`], as the legend shows them (the test hook's `legend`).
pub fn legend_names(view: &LayerView<'_>) -> Vec<&'static str> {
    legend_symbols(view).into_iter().map(Symbol::name).collect()
}

/// Paints every shown layer, back to front, then the tooltip the layers asked for.
pub fn paint_all(painting: &mut Painting<'_>) {
    for layer in LAYERS {
        if painting.ctx.settings.layers.is_shown(layer.id) {
            (layer.paint)(painting);
        }
    }
    if !painting.tooltips.is_empty() {
        let text = painting.tooltips.join("\n\n");
        // In the paper's notation (x_a[0], R_a*), as the panels write it; wrapped at a
        // tooltip's width, not at the width the tooltip had in the frame before (a narrower
        // one's, when the pointer went from one marker to the next).
        painting.response.clone().on_hover_ui_at_pointer(|ui| {
            let width = ui.spacing().tooltip_width;
            ui.add(crate::math_text::MathLabel::new(&text).wrap_at(width));
        });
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
