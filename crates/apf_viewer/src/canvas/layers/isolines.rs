//! The isolines of U_t at the levels `apf_core` chose, drawn from the style table.

use apf_figure::style::Symbol;

use super::shapes::{polyline, within_layer_budget};
use super::{LayerView, Painting};
use crate::canvas::style;

/// The legend's symbols of the layer: the isolines, when the visible grid has any.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let drawn = view.ctx.derived.grid.as_ref().is_some_and(|grid| {
        if view.ctx.gpu_field() {
            !grid.levels.is_empty()
        } else {
            grid.isolines
                .iter()
                .any(|isoline| isoline.polylines.iter().any(|line| line.points.len() >= 2))
        }
    });
    if drawn {
        vec![Symbol::Isoline]
    } else {
        Vec::new()
    }
}

/// Paints the layer: on the GPU path the heatmap's pass draws them (or a pass of its own when
/// the heatmap is hidden), else as shapes.
pub fn paint(p: &mut Painting<'_>) {
    let heatmap = p.heatmap_shown();
    if p.ctx.gpu_field() {
        if !heatmap {
            super::heatmap::gpu_pass(p, false, true);
        }
        return;
    }
    let Some(grid) = &p.ctx.derived.grid else {
        return;
    };
    let isoline = Symbol::Isoline.style();
    let lines = grid.isolines.iter().flat_map(|level| &level.polylines);
    let runs = lines
        .map(|line| {
            let mut points = polyline(p.t, line.points.iter().copied());
            if line.closed
                && let Some(&first) = points.first()
            {
                points.push(first);
            }
            points
        })
        .collect();
    // The grid covers the view, so the lines are on screen; a field that folds on itself in
    // every cell still keeps to the layer's budget.
    for points in within_layer_budget(runs) {
        style::line(p.painter, &points, isoline, heatmap);
    }
}
