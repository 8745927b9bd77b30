//! The paths of a sweep, each coloured by where its value lies in the swept range. A family made
//! from another scene than the one shown is drawn faded.

use egui::{Color32, Shape, Stroke};

use apf_figure::style::Symbol;

use super::shapes::{polyline, visible_runs, within_layer_budget};
use super::{LayerView, Painting};
use crate::canvas::family_color;

/// The legend's symbols of the layer: none from the style table; the sweep has its own legend
/// (`overlays::sweep_legend`).
pub fn symbols(_view: &LayerView<'_>) -> Vec<Symbol> {
    Vec::new()
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let Some(job) = &p.ctx.derived.sweep else {
        return;
    };
    let fade = if job.base == *p.ctx.scene() {
        1.0
    } else {
        0.35
    };
    let color_of = |member: &crate::sweep::SweepMember| {
        family_color(job.position_in_range(member.row.value)).gamma_multiply(fade)
    };
    // The family's lines on screen, within one budget for them all.
    let (mut colors, mut runs) = (Vec::new(), Vec::new());
    for member in &job.members {
        for run in visible_runs(p.t, &polyline(p.t, member.overlay_points())) {
            colors.push(color_of(member));
            runs.push(run);
        }
    }
    for (color, points) in colors.into_iter().zip(within_layer_budget(runs)) {
        p.painter.add(Shape::line(
            points.clone(),
            Stroke::new(3.4, Color32::from_black_alpha(150).gamma_multiply(fade)),
        ));
        p.painter.add(Shape::line(points, Stroke::new(1.8, color)));
    }
    for member in &job.members {
        if let Some(&end) = member.path.last() {
            p.painter
                .circle_filled(p.t.to_screen(end), 3.0, color_of(member));
        }
    }
}
