//! The streamlines of −∇U_t, with an arrow head every 70 points of screen length, drawn from
//! the style table.

use apf_figure::style::Symbol;

use std::sync::Arc;

use egui::epaint::Tessellator;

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

/// The streamlines tessellated once, with what they were drawn for: the streamlines'
/// revision and seeds, the transform, the background and the pixels per point. A frame with the
/// same key draws the mesh as it is (egui would re-tessellate thousands of feathered polylines
/// every frame otherwise).
pub(crate) struct StreamlineMesh {
    key: (u64, usize, [u64; 6], bool, u32),
    mesh: Arc<egui::Mesh>,
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let Some(streams) = &p.ctx.derived.streams else {
        return;
    };
    let heatmap = p.heatmap_shown();
    let pixels_per_point = p.painter.ctx().pixels_per_point();
    let r = p.t.rect;
    let key = (
        streams.revision,
        streams.seeds,
        [
            f64::from(r.min.x).to_bits(),
            f64::from(r.min.y).to_bits(),
            f64::from(r.max.x).to_bits(),
            p.t.center.x.to_bits(),
            p.t.center.y.to_bits(),
            p.t.scale.to_bits(),
        ],
        heatmap,
        pixels_per_point.to_bits(),
    );
    if p.streamlines
        .as_ref()
        .is_none_or(|cached| cached.key != key)
    {
        let shapes = shapes(p, streams, heatmap);
        let options = p.painter.ctx().tessellation_options(|o| *o);
        // Lines and filled triangles only: no text, no discs from the font atlas.
        let mut tessellator = Tessellator::new(pixels_per_point, options, [1, 1], Vec::new());
        let mut mesh = egui::Mesh::default();
        for shape in shapes {
            tessellator.tessellate_shape(shape, &mut mesh);
        }
        *p.streamline_tessellations += 1;
        *p.streamlines = Some(StreamlineMesh {
            key,
            mesh: Arc::new(mesh),
        });
    }
    if let Some(cached) = p.streamlines.as_ref() {
        p.painter.add(egui::Shape::Mesh(cached.mesh.clone()));
    }
}

/// Every streamline with its arrow heads (one every 70 points of screen length), as shapes.
fn shapes(
    p: &Painting<'_>,
    streams: &crate::derived::StreamOutputs,
    heatmap: bool,
) -> Vec<egui::Shape> {
    let streamline = Symbol::Streamline.style();
    let head = style::color(streamline.stroke_over(heatmap));
    let mut shapes = Vec::new();
    for line in &streams.lines {
        let points = polyline(p.t, line.points.iter().copied());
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
