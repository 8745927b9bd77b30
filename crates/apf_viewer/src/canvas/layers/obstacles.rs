//! The obstacles: the physical disc R_c, the active region R_o* (eq. 3) and the label, drawn
//! from the style table, with their tooltips.

use apf_core::edit::Element;
use apf_figure::style::Symbol;
use egui::{Align2, Color32, Stroke, vec2};

use super::shapes::{circle_on_screen, circle_points, element_symbols, label};
use super::{LayerView, Painting};
use crate::canvas::style;
use crate::session::Selection;

/// The outline of the selected element.
pub const SELECTED: Color32 = Color32::from_rgb(255, 80, 200);

/// The legend's symbols of the layer: the discs and the active regions on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let elements = &view.ctx.scene().obstacles;
    let reports = &view.outputs.report.obstacles;
    let markers = elements
        .iter()
        .any(|o| circle_on_screen(view.t, o.position, o.radius));
    let regions = elements.iter().zip(reports);
    let regions = regions.map(|(o, r)| (o.position, r.active_radius));
    element_symbols(
        view.t,
        [Symbol::Obstacle, Symbol::ObstacleActiveRegion],
        markers,
        regions,
    )
}

/// The tooltip of obstacle `i`: its name, position, radius, β, γ and R_o*.
fn tooltip(p: &Painting<'_>, i: usize) -> Option<String> {
    let o = p.ctx.scene().obstacles.get(i)?;
    let active = p
        .outputs
        .report
        .obstacles
        .get(i)
        .and_then(|r| r.active_radius)
        .map_or_else(|| "none".to_owned(), |r| format!("{r:.3} m"));
    Some(format!(
        "obstacle x_o[{i}]\nx = ({:.3}, {:.3}) m\nR_c = {:.3} m\nβ = {}, γ = {}\nR_o* = {active}",
        o.position.x, o.position.y, o.radius, o.beta, o.gamma
    ))
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let scene = p.ctx.scene();
    let disc = Symbol::Obstacle.style();
    let ring = Symbol::ObstacleActiveRegion.style();
    for (i, (o, r)) in scene
        .obstacles
        .iter()
        .zip(&p.outputs.report.obstacles)
        .enumerate()
    {
        let c = p.t.to_screen(o.position);
        let radius = p.t.length(o.radius).max(2.0);
        style::disc(p.painter, c, radius, disc);
        if p.ctx.session.selection == Some(Selection::Obstacle(i)) {
            p.painter
                .circle_stroke(c, radius, Stroke::new(3.0, SELECTED));
        }
        if let Some(active) = r.active_radius {
            let points = circle_points(p.t, o.position, active);
            style::line(p.painter, &points, ring, true);
        }
        label(
            p.painter,
            c + vec2(radius * 0.75 + 4.0, -radius * 0.75 - 4.0),
            Align2::LEFT_BOTTOM,
            &format!("o{i}"),
        );
    }
    if let Some(Element::Obstacle(i)) = p.hovered_element()
        && let Some(text) = tooltip(p, i)
    {
        p.tooltip(text);
    }
}
