//! Each attractor's x' axis from the goal, with the tangency point x̃' of eq. (19).

use egui::{Align2, Color32, FontId, Shape, Stroke, vec2};

use super::Painting;

const AXIS: Color32 = Color32::from_rgb(255, 240, 120);

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let goal = p.ctx.scene().goal.position;
    for a in &p.outputs.report.attractors {
        let dir = (a.position - goal).normalize_or_zero();
        let end = goal + dir * a.x_prime * 1.25;
        p.painter.extend(Shape::dashed_line(
            &[p.t.to_screen(goal), p.t.to_screen(end)],
            Stroke::new(1.0, AXIS),
            5.0,
            5.0,
        ));
        if let Some(x_tilde) = a.x_tilde_prime {
            let c = p.t.to_screen(goal + dir * x_tilde);
            let n = vec2(-(dir.y as f32), -(dir.x as f32)).normalized() * 7.0;
            p.painter
                .line_segment([c - n, c + n], Stroke::new(2.0, AXIS));
            p.painter.text(
                c + n * 1.6,
                Align2::CENTER_CENTER,
                "x˜'",
                FontId::proportional(13.0),
                AXIS,
            );
        }
    }
}
