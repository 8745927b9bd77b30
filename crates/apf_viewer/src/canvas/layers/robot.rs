//! The robot's path (the run of the chosen model) and its footprint at the playback time.

use egui::{Color32, Shape, Stroke, vec2};

use super::Painting;
use super::shapes::polyline;

const PATH: Color32 = Color32::from_rgb(255, 140, 30);

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let run = p.outputs.simulation(p.ctx.settings.model);
    let points = polyline(p.t, run.ticks.iter().map(|k| k.position));
    p.painter.add(Shape::line(points, Stroke::new(2.5, PATH)));
    let Some(tick) = run.tick_at(p.ctx.session.playback.time) else {
        return;
    };
    let radius = p.ctx.scene().robot.radius;
    let c = p.t.to_screen(tick.position);
    p.painter.circle(
        c,
        p.t.length(radius).max(3.0),
        Color32::from_rgba_unmultiplied(255, 140, 30, 70),
        Stroke::new(1.5, PATH),
    );
    let dir = vec2(tick.heading.cos() as f32, -(tick.heading.sin() as f32));
    p.painter.line_segment(
        [c, c + dir * p.t.length(radius).max(8.0)],
        Stroke::new(2.0, PATH),
    );
}
