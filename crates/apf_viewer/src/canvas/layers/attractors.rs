//! The local attractors: a diamond, the active region R_a* (eq. 6) dashed, and the label.

use egui::{Align2, Color32, FontId, Shape, Stroke, vec2};

use super::Painting;
use super::obstacles::SELECTED;
use super::shapes::dashed_circle;
use crate::session::Selection;

const ATTRACTOR: Color32 = Color32::from_rgb(0, 220, 255);

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let scene = p.ctx.scene();
    for (i, (a, r)) in scene
        .attractors
        .iter()
        .zip(&p.outputs.report.attractors)
        .enumerate()
    {
        let c = p.t.to_screen(a.position);
        let selected = p.ctx.session.selection == Some(Selection::Attractor(i));
        let color = if selected { SELECTED } else { ATTRACTOR };
        let s = 7.0;
        p.painter.add(Shape::convex_polygon(
            vec![
                c + vec2(0.0, -s),
                c + vec2(s, 0.0),
                c + vec2(0.0, s),
                c + vec2(-s, 0.0),
            ],
            color,
            Stroke::new(1.0, Color32::BLACK),
        ));
        if let Some(active) = r.active_radius {
            dashed_circle(
                p.painter,
                p.t,
                a.position,
                active,
                Stroke::new(1.2, ATTRACTOR),
            );
        }
        p.painter.text(
            c + vec2(9.0, -9.0),
            Align2::LEFT_BOTTOM,
            format!("a{i}"),
            FontId::proportional(12.0),
            color,
        );
    }
}
