//! Each attractor's x' axis from the goal, with the tangency point x̃' of eq. (19), drawn from
//! the style table.

use apf_core::DVec2;
use apf_core::analysis::AttractorReport;
use apf_figure::style::Symbol;
use egui::{Align2, vec2};

use super::shapes::{label, on_screen, segment_on_screen, visible_segment};
use super::{LayerView, Painting};
use crate::canvas::style;

/// The axis's end (a quarter past the attractor) and the tangency point, in metres.
fn axis(goal: DVec2, a: &AttractorReport) -> (DVec2, Option<DVec2>) {
    let dir = (a.position - goal).normalize_or_zero();
    (
        goal + dir * a.x_prime * 1.25,
        a.x_tilde_prime.map(|x| goal + dir * x),
    )
}

/// The legend's symbols of the layer: the axes and the tangency points on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let goal = view.ctx.scene().goal.position;
    let axes: Vec<_> = view
        .outputs
        .report
        .attractors
        .iter()
        .map(|a| axis(goal, a))
        .collect();
    let mut symbols = Vec::new();
    if axes
        .iter()
        .any(|(end, _)| segment_on_screen(view.t, goal, *end))
    {
        symbols.push(Symbol::AttractorAxis);
    }
    if axes
        .iter()
        .any(|(_, x)| x.is_some_and(|x| on_screen(view.t, x)))
    {
        symbols.push(Symbol::TangencyPoint);
    }
    symbols
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let goal = p.ctx.scene().goal.position;
    let heatmap = p.heatmap_shown();
    for a in &p.outputs.report.attractors {
        let (end, x_tilde) = axis(goal, a);
        let (g, e) = (p.t.to_screen(goal), p.t.to_screen(end));
        let axis_style = Symbol::AttractorAxis.style();
        let period = axis_style.dash.map_or(0.0, |dash| dash.on + dash.off);
        if let Some(shown) = visible_segment(p.t, g, e, period) {
            style::line(p.painter, &shown, axis_style, heatmap);
        }
        if let Some(x_tilde) = x_tilde {
            let c = p.t.to_screen(x_tilde);
            let along = (e - g).normalized();
            style::marker(p.painter, c, Symbol::TangencyPoint.style(), along);
            label(
                p.painter,
                c + vec2(8.0, -8.0),
                Align2::LEFT_BOTTOM,
                "x\u{303}'",
            );
        }
    }
}
