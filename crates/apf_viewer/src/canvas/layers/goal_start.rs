//! The goal x_d and the start x_s with its heading arrow (whose tip is a drag handle).

use egui::{Align2, Color32, FontId, Stroke, vec2};

use super::Painting;
use super::shapes::arrow_head;
use crate::canvas::HEADING_ARROW;

const GOAL: Color32 = Color32::from_rgb(255, 255, 255);

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let scene = p.ctx.scene();
    let g = p.t.to_screen(scene.goal.position);
    p.painter.circle_stroke(g, 8.0, Stroke::new(2.0, GOAL));
    p.painter.circle_filled(g, 3.0, GOAL);
    p.painter.text(
        g + vec2(10.0, 10.0),
        Align2::LEFT_TOP,
        "x_d",
        FontId::proportional(12.0),
        GOAL,
    );
    let s = p.t.to_screen(scene.robot.start);
    let h = p.outputs.start_heading();
    let dir = vec2(h.cos() as f32, -(h.sin() as f32));
    let tip = s + dir * HEADING_ARROW;
    p.painter.circle(
        s,
        6.0,
        Color32::from_rgb(40, 40, 40),
        Stroke::new(2.0, GOAL),
    );
    p.painter.line_segment([s, tip], Stroke::new(2.0, GOAL));
    arrow_head(p.painter, tip, dir, 9.0, GOAL);
    p.painter
        .circle_stroke(tip, 5.0, Stroke::new(1.0, Color32::from_white_alpha(140)));
    p.painter.text(
        s + vec2(-10.0, 10.0),
        Align2::RIGHT_TOP,
        "x_s",
        FontId::proportional(12.0),
        GOAL,
    );
}
