//! The streamlines of −∇U_t, with an arrow head every 70 points of screen length.

use egui::{Color32, Shape, Stroke};

use super::Painting;
use super::shapes::{arrow_head, polyline};

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let Some(streams) = &p.ctx.derived.streams else {
        return;
    };
    let color = Color32::from_rgba_unmultiplied(255, 255, 255, 60);
    for line in &streams.lines {
        let points = polyline(p.t, line.points.iter().copied());
        if points.len() < 2 {
            continue;
        }
        p.painter
            .add(Shape::line(points.clone(), Stroke::new(1.0, color)));
        let mut travelled = 0.0;
        for pair in points.windows(2) {
            let step = pair[1] - pair[0];
            travelled += step.length();
            if travelled > 70.0 && step.length() > 0.01 {
                travelled = 0.0;
                arrow_head(
                    p.painter,
                    pair[1],
                    step,
                    6.0,
                    Color32::from_white_alpha(120),
                );
            }
        }
    }
}
