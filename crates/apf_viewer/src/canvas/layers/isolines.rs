//! The isolines of U_t at the levels `apf_core` chose.

use egui::{Color32, Shape, Stroke};

use super::Painting;
use super::shapes::polyline;

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let Some(grid) = &p.ctx.derived.grid else {
        return;
    };
    let stroke = Stroke::new(1.0, Color32::from_white_alpha(110));
    for isoline in &grid.isolines {
        for line in &isoline.polylines {
            let mut points = polyline(p.t, line.points.iter().copied());
            if line.closed
                && let Some(&first) = points.first()
            {
                points.push(first);
            }
            p.painter.add(Shape::line(points, stroke));
        }
    }
}
