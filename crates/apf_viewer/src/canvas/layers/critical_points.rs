//! The critical points of U_t as the search classified them, drawn from the style table, with a
//! tooltip on hover.

use apf_core::analysis::{AnalysisReport, CriticalKind, CriticalPoint};
use apf_figure::style::Symbol;
use egui::vec2;

use super::shapes::on_screen;
use super::{LayerView, Painting};
use crate::canvas::style;

/// How close the pointer must be to a point for its tooltip, in screen points.
const HOVER: f32 = 9.0;

/// A point's kind in words.
fn describe(report: &AnalysisReport, p: &CriticalPoint) -> &'static str {
    match p.kind {
        CriticalKind::Minimum if report.global_minimum == Some(p.position) => "global minimum",
        CriticalKind::Minimum => "spurious local minimum",
        CriticalKind::Saddle => "saddle",
        CriticalKind::Maximum => "maximum",
        CriticalKind::Degenerate => "degenerate point",
    }
}

/// The symbol of a point of the report.
fn symbol(report: &AnalysisReport, p: &CriticalPoint) -> Symbol {
    Symbol::critical_point(p.kind, report.global_minimum == Some(p.position))
}

/// The legend's symbols of the layer: each kind with a point on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let report = &view.outputs.report;
    let mut symbols: Vec<Symbol> = report
        .critical_points
        .iter()
        .filter(|p| on_screen(view.t, p.position))
        .map(|p| symbol(report, p))
        .collect();
    symbols.sort_unstable();
    symbols.dedup();
    symbols
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let report = &p.outputs.report;
    let hover = p.response.hover_pos();
    let mut hovered = None;
    for point in &report.critical_points {
        let c = p.t.to_screen(point.position);
        style::marker(p.painter, c, symbol(report, point).style(), vec2(1.0, 0.0));
        if hover.is_some_and(|h| h.distance(c) < HOVER) {
            hovered = Some(*point);
        }
    }
    if let Some(point) = hovered {
        let kind = describe(report, &point);
        p.tooltip(format!(
            "{kind}\nx = ({:.4}, {:.4}) m\nU_t = {:.5}\nHessian eigenvalues {:.3}, {:.3}",
            point.position.x,
            point.position.y,
            point.potential,
            point.eigenvalues[0],
            point.eigenvalues[1]
        ));
    }
}
