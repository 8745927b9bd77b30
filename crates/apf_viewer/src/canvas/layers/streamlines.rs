//! The streamlines of −∇U_t, with an arrow head every 70 points of screen length, drawn from
//! the style table.

use apf_figure::style::Symbol;

use super::mesh_cache::MeshKey;
use super::shapes::{any_on_screen, arrow_head_shape, polyline};
use super::{LayerView, Painting};
use crate::canvas::style;

/// The legend's symbols of the layer: the streamlines, when one is on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let drawn = view.ctx.derived.streams.as_ref().is_some_and(|streams| {
        streams.lines.iter().any(|line| {
            line.points.len() >= 2 && any_on_screen(view.t, line.points.iter().copied())
        })
    });
    if drawn {
        vec![Symbol::Streamline]
    } else {
        Vec::new()
    }
}

/// Paints the layer, from the cached mesh while the streamlines, the view and the background
/// stay the same.
pub fn paint(p: &mut Painting<'_>) {
    let Some(streams) = &p.ctx.derived.streams else {
        return;
    };
    let heatmap = p.heatmap_shown();
    let key = MeshKey::new(p.t, p.painter.ctx().pixels_per_point())
        .with(streams.revision.0)
        .with(streams.revision.1)
        .with(streams.seeds as u64)
        .with(u64::from(heatmap));
    let t = p.t;
    p.meshes
        .streamlines
        .paint(p.painter, key, || shapes(t, streams, heatmap));
}

/// Every streamline with its arrow heads (one every 70 points of screen length), as shapes.
fn shapes(
    t: &crate::canvas::ViewTransform,
    streams: &crate::derived::StreamOutputs,
    heatmap: bool,
) -> Vec<egui::Shape> {
    let streamline = Symbol::Streamline.style();
    let head = style::color(streamline.stroke_over(heatmap));
    let mut shapes = Vec::new();
    for line in &streams.lines {
        let points = polyline(t, line.points.iter().copied());
        if points.len() < 2 {
            continue;
        }
        shapes.extend(style::line_shapes(&points, streamline, heatmap));
        let mut travelled = 0.0;
        for pair in points.windows(2) {
            let step = pair[1] - pair[0];
            travelled += step.length();
            if travelled > 70.0 && step.length() > 0.01 {
                travelled = 0.0;
                shapes.push(arrow_head_shape(pair[1], step, 6.0, head));
            }
        }
    }
    shapes
}
