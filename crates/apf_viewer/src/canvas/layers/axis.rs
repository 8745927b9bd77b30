//! Each attractor's x' axis from the goal, with the tangency point x̃' of eq. (19), drawn from
//! the style table.

use apf_core::DVec2;
use apf_core::analysis::AttractorReport;
use apf_figure::style::Symbol;
use egui::{Align2, vec2};

use super::shapes::{label, on_screen, segment_on_screen, visible_segment};
use super::{HOVER, LayerView, Painting};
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

/// What the tooltip says of attractor `i`'s tangency point at `at`.
fn tooltip(i: usize, a: &AttractorReport, x_tilde: f64, at: DVec2) -> String {
    let bound = a
        .alpha_tilde
        .map_or_else(String::new, |alpha| format!(" at α_a = α̃ = {alpha:.5}"));
    format!(
        "tangency point x̃' of a{i} (eq. 19)\n−A and B of eq. (15) touch here{bound}\n\
         x̃' = {x_tilde:.3} m from the goal along the x' axis\nx = ({:.3}, {:.3}) m",
        at.x, at.y
    )
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let goal = p.ctx.scene().goal.position;
    let heatmap = p.heatmap_shown();
    let hover = p
        .response
        .hover_pos()
        .filter(|_| p.hovered.is_none() && !p.response.dragged());
    let mut hovered = None;
    for (i, a) in p.outputs.report.attractors.iter().enumerate() {
        let (end, x_tilde) = axis(goal, a);
        let (g, e) = (p.t.to_screen(goal), p.t.to_screen(end));
        let axis_style = Symbol::AttractorAxis.style();
        let period = axis_style.dash.map_or(0.0, |dash| dash.on + dash.off);
        if let Some(shown) = visible_segment(p.t, g, e, period) {
            style::line(p.painter, &shown, axis_style, heatmap);
        }
        if let Some(x_tilde) = x_tilde {
            let c = p.t.to_screen(x_tilde);
            if let Some(x) = a.x_tilde_prime
                && hover.is_some_and(|h| h.distance(c) < HOVER)
            {
                hovered = Some(tooltip(i, a, x, x_tilde));
            }
            let along = (e - g).normalized();
            style::marker(p.painter, c, Symbol::TangencyPoint.style(), along);
            label(
                p.painter,
                c + vec2(8.0, -8.0),
                Align2::LEFT_BOTTOM,
                "x\u{303}'",
                p.label_ground(),
            );
        }
    }
    if let Some(text) = hovered {
        p.tooltip(text);
    }
}
