//! The streamlines of −∇U_t, with an arrow head every 70 points of screen length, drawn from
//! the style table.

use apf_figure::style::Symbol;

use super::mesh_cache::MeshKey;
use super::shapes::{any_on_screen, arrow_head_shape, polyline, visible_runs, within_layer_budget};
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
    let runs = streams
        .lines
        .iter()
        .flat_map(|line| visible_runs(t, &polyline(t, line.points.iter().copied())))
        .collect();
    let mut shapes = Vec::new();
    for points in within_layer_budget(runs) {
        shapes.extend(style::line_shapes(&points, streamline, heatmap));
        for (tip, direction) in every_arc_length(&points, ARROW_SPACING) {
            shapes.push(arrow_head_shape(tip, direction, 6.0, head));
        }
    }
    shapes
}

/// The screen length between two arrow heads of a streamline, in points.
const ARROW_SPACING: f32 = 70.0;

/// The points at arc lengths `spacing`, 2 `spacing`, … along the polyline `points`, each with
/// the direction of its segment: where the arrow heads go, whatever the spacing of the points
/// (a simplified polyline has long segments where it is straight).
fn every_arc_length(points: &[egui::Pos2], spacing: f32) -> Vec<(egui::Pos2, egui::Vec2)> {
    let mut out = Vec::new();
    let mut next = spacing;
    let mut travelled = 0.0;
    for pair in points.windows(2) {
        let step = pair[1] - pair[0];
        let length = step.length();
        while length > 0.01 && travelled + length >= next {
            out.push((pair[0] + step * ((next - travelled) / length), step));
            next += spacing;
        }
        travelled += length;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::{pos2, vec2};

    #[test]
    fn arrow_heads_are_spaced_by_arc_length_on_long_and_short_segments() {
        // One straight segment of 250 points, then a bend of small steps.
        let mut points = vec![pos2(0.0, 0.0), pos2(250.0, 0.0)];
        points.extend((1..=100).map(|k| pos2(250.0, k as f32)));
        let arrows = every_arc_length(&points, 70.0);
        let tips: Vec<egui::Pos2> = arrows.iter().map(|(tip, _)| *tip).collect();
        assert_eq!(
            tips,
            vec![
                pos2(70.0, 0.0),
                pos2(140.0, 0.0),
                pos2(210.0, 0.0),
                pos2(250.0, 30.0),
                pos2(250.0, 100.0)
            ]
        );
        assert_eq!(arrows[0].1, vec2(250.0, 0.0), "along its segment");
        assert_eq!(arrows[3].1, vec2(0.0, 1.0));
        assert!(every_arc_length(&[pos2(0.0, 0.0), pos2(69.0, 0.0)], 70.0).is_empty());
    }
}
