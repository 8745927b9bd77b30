//! The goal x_d and the start x_s with its heading arrow (whose tip is a drag handle), drawn
//! from the style table, with their tooltips.

use apf_core::edit::Element;
use apf_figure::style::Symbol;
use egui::{Align2, Stroke, vec2};

use super::shapes::{arrow_head, label, on_screen};
use super::{LayerView, Painting};
use crate::canvas::{HEADING_ARROW, style};

/// The legend's symbols of the layer: the goal and the start, where they are on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let scene = view.ctx.scene();
    [
        (Symbol::Goal, scene.goal.position),
        (Symbol::Start, scene.robot.start),
    ]
    .into_iter()
    .filter(|(_, p)| on_screen(view.t, *p))
    .map(|(symbol, _)| symbol)
    .collect()
}

/// The tooltip of the goal or the start: its name and its numbers.
fn tooltip(p: &Painting<'_>, element: Element) -> Option<String> {
    let scene = p.ctx.scene();
    match element {
        Element::Goal => Some(format!(
            "{}\nx = ({:.3}, {:.3}) m\nσ = {}",
            Symbol::Goal.name(),
            scene.goal.position.x,
            scene.goal.position.y,
            scene.goal.sigma
        )),
        Element::Start => {
            let source = if scene.robot.heading.is_some() {
                "set in the scene"
            } else {
                "along −∇U_t"
            };
            Some(format!(
                "{}\nx = ({:.3}, {:.3}) m\nheading {:.1}° ({source})\ndrag the arrow's tip to turn it",
                Symbol::Start.name(),
                scene.robot.start.x,
                scene.robot.start.y,
                p.outputs.start_heading().to_degrees()
            ))
        }
        _ => None,
    }
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let scene = p.ctx.scene();
    let start = Symbol::Start.style();
    let s = p.t.to_screen(scene.robot.start);
    let h = p.outputs.start_heading();
    let dir = vec2(h.cos() as f32, -(h.sin() as f32));
    let tip = s + dir * HEADING_ARROW;
    style::line(p.painter, &[s, tip - dir * 6.0], start, true);
    let head = style::color(start.casing.map_or(start.stroke, |c| c.color));
    arrow_head(p.painter, tip + dir * 1.5, dir, 12.0, head);
    arrow_head(p.painter, tip, dir, 9.0, style::color(start.stroke));
    p.painter
        .circle_stroke(tip, 5.0, Stroke::new(1.0, style::color(start.stroke)));
    style::marker(p.painter, s, start, dir);
    let ground = p.label_ground();
    label(
        p.painter,
        s + vec2(-10.0, 10.0),
        Align2::RIGHT_TOP,
        "x_s",
        ground,
    );
    let g = p.t.to_screen(scene.goal.position);
    style::marker(p.painter, g, Symbol::Goal.style(), dir);
    label(
        p.painter,
        g + vec2(10.0, 10.0),
        Align2::LEFT_TOP,
        "x_d",
        ground,
    );
    if let Some(text) = p.hovered_element().and_then(|e| tooltip(p, e)) {
        p.tooltip(text);
    }
}
