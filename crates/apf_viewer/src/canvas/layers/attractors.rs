//! The local attractors: the marker, the active region R_a* (eq. 6) and the label, drawn from
//! the style table, with their tooltips.

use apf_core::edit::Element;
use apf_figure::style::Symbol;
use egui::{Align2, Stroke, vec2};

use super::obstacles::SELECTED;
use super::shapes::{circle_points, element_symbols, label, on_screen};
use super::{LayerView, Painting};
use crate::canvas::style;
use crate::session::Selection;

/// The legend's symbols of the layer: the markers and the active regions on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let elements = &view.ctx.shown_scene().attractors;
    let reports = &view.outputs.report.attractors;
    let markers = elements.iter().any(|a| on_screen(view.t, a.position));
    let regions = elements.iter().zip(reports);
    let regions = regions.map(|(a, r)| (a.position, r.active_radius));
    element_symbols(
        view.t,
        [Symbol::Attractor, Symbol::AttractorActiveRegion],
        markers,
        regions,
    )
}

/// The tooltip of attractor `i`: its name, position, α (and its ratio to the saddle bound), γ
/// and R_a*.
fn tooltip(p: &Painting<'_>, i: usize) -> Option<String> {
    let a = p.ctx.shown_scene().attractors.get(i)?;
    let r = p.outputs.report.attractors.get(i)?;
    let ratio = r
        .alpha_ratio
        .map_or_else(String::new, |ratio| format!(" = {ratio:.3} α̃"));
    let active = r
        .active_radius
        .map_or_else(|| "none".to_owned(), |radius| format!("{radius:.3} m"));
    Some(format!(
        "local attractor x_a[{i}]\nx = ({:.3}, {:.3}) m\nα_a = {:.5}{ratio}\nγ_a = {}\nR_a* = {active}",
        a.position.x, a.position.y, r.alpha, a.gamma
    ))
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let scene = p.ctx.shown_scene();
    let diamond = Symbol::Attractor.style();
    let ring = Symbol::AttractorActiveRegion.style();
    for (i, (a, r)) in scene
        .attractors
        .iter()
        .zip(&p.outputs.report.attractors)
        .enumerate()
    {
        let c = p.t.to_screen(a.position);
        if let Some(active) = r.active_radius {
            let points = circle_points(p.t, a.position, active);
            style::line(p.painter, &points, ring, true);
        }
        style::marker(p.painter, c, diamond, vec2(1.0, 0.0));
        if p.ctx.session.selection == Some(Selection::Attractor(i)) {
            p.painter
                .circle_stroke(c, diamond.size + 3.0, Stroke::new(2.5, SELECTED));
        }
        label(
            p.painter,
            c + vec2(9.0, -9.0),
            Align2::LEFT_BOTTOM,
            &format!("a{i}"),
            p.label_ground(),
        );
    }
    if let Some(Element::Attractor(i)) = p.hovered_element()
        && let Some(text) = tooltip(p, i)
    {
        p.tooltip(text);
    }
}
