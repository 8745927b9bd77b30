//! The obstacles: the physical disc R_c, the active region R_o* (eq. 3) dashed, and the label.

use egui::{Align2, Color32, FontId, Stroke};

use super::Painting;
use super::shapes::dashed_circle;
use crate::session::Selection;

const OBSTACLE: Color32 = Color32::from_rgb(230, 230, 230);
/// The outline of the selected element.
pub const SELECTED: Color32 = Color32::from_rgb(255, 80, 200);

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let scene = p.ctx.scene();
    for (i, (o, r)) in scene
        .obstacles
        .iter()
        .zip(&p.outputs.report.obstacles)
        .enumerate()
    {
        let c = p.t.to_screen(o.position);
        let selected = p.ctx.session.selection == Some(Selection::Obstacle(i));
        p.painter.circle(
            c,
            p.t.length(o.radius).max(2.0),
            Color32::from_rgba_unmultiplied(60, 60, 60, 230),
            Stroke::new(
                if selected { 3.0 } else { 1.5 },
                if selected { SELECTED } else { OBSTACLE },
            ),
        );
        if let Some(active) = r.active_radius {
            dashed_circle(
                p.painter,
                p.t,
                o.position,
                active,
                Stroke::new(1.2, OBSTACLE),
            );
        }
        p.painter.text(
            c,
            Align2::CENTER_CENTER,
            format!("o{i}"),
            FontId::proportional(11.0),
            OBSTACLE,
        );
    }
}
