//! The holonomic point's path, for comparison with the unicycle's.

use egui::{Color32, Shape, Stroke};

use super::Painting;
use super::shapes::polyline;

const HOLONOMIC: Color32 = Color32::from_rgb(255, 215, 160);

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let points = polyline(p.t, p.outputs.point.ticks.iter().map(|k| k.position));
    p.painter
        .add(Shape::line(points, Stroke::new(1.2, HOLONOMIC)));
}
