//! The critical points of U_t as the search classified them, drawn from the style table, with a
//! tooltip on hover.

use apf_core::analysis::{AnalysisReport, CriticalKind, CriticalPoint};
use apf_core::text::Fixed;
use apf_figure::style::Symbol;
use egui::vec2;

use super::shapes::on_screen;
use super::{HOVER, LayerView, Painting};
use crate::canvas::style;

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
            hovered = Some(point);
        }
    }
    if let Some(point) = hovered {
        p.tooltip(tooltip(report, point));
    }
}

/// What the tooltip says of a point: its kind, place and U_t, and what classified it (the
/// Hessian, or on a crease the curvature along it).
fn tooltip(report: &AnalysisReport, point: &CriticalPoint) -> String {
    let kind = describe(report, point);
    let place = format!(
        "x = ({}, {}) m\nU_t = {}",
        Fixed(point.position.x, 4),
        Fixed(point.position.y, 4),
        Fixed(point.potential, 5)
    );
    match (&point.crease, point.eigenvalues) {
        (Some(crease), _) => {
            let names: Vec<String> = crease.edges.iter().map(usize::to_string).collect();
            let (edges, shape) = match names.as_slice() {
                [a, b] => (format!("edges {a} and {b}"), "a crease"),
                [first @ .., last] => (
                    format!("edges {} and {last}", first.join(", ")),
                    "a meeting of creases",
                ),
                [] => (String::new(), "a crease"),
            };
            let along = crease.curvature_along.map_or(String::new(), |c| {
                format!("curvature along the crease {c:.3}, ")
            });
            format!(
                "{kind} on {shape} of o{}: its {edges} are equally near, so ∇U_t jumps there \
                 instead of vanishing\n{place}\n{along}jump of ∇U_t across it {:.3}",
                crease.obstacle, crease.slope_jump
            )
        }
        (None, Some([low, high])) => {
            format!("{kind}\n{place}\nHessian eigenvalues {low:.3}, {high:.3}")
        }
        (None, None) => format!("{kind}\n{place}"),
    }
}

#[cfg(test)]
mod tests {
    use apf_core::DVec2;
    use apf_core::analysis::Crease;

    use super::*;

    #[test]
    fn a_point_on_a_crease_says_so_instead_of_giving_eigenvalues() {
        let report = report_without_minima();
        let mut point = CriticalPoint {
            kind: CriticalKind::Minimum,
            position: DVec2::new(1.0, -0.25),
            potential: 0.5,
            eigenvalues: Some([1.0, 2.0]),
            crease: None,
        };
        assert!(tooltip(&report, &point).ends_with("Hessian eigenvalues 1.000, 2.000"));
        point.eigenvalues = None;
        point.crease = Some(Crease {
            obstacle: 2,
            edges: vec![0, 1],
            curvature_along: Some(8.4716),
            slope_jump: 1.4642,
        });
        let text = tooltip(&report, &point);
        assert!(text.starts_with("spurious local minimum on a crease of o2: its edges 0 and 1"));
        assert!(text.ends_with("curvature along the crease 8.472, jump of ∇U_t across it 1.464"));
        assert!(!text.contains("Hessian"));
    }

    /// A report without critical points (the search not run), so no minimum is the global one.
    fn report_without_minima() -> AnalysisReport {
        let scene = apf_core::Scene::paper_default();
        let field = apf_core::Field::new(&scene).expect("valid");
        let options = apf_core::analysis::AnalysisOptions {
            onset: None,
            ..Default::default()
        };
        apf_core::analysis::report::analyze_field_before_search(&scene, &field, options)
    }
}
