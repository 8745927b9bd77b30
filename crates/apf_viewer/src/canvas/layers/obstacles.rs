//! The obstacles: the body (the disc R_c, or a wall's or polygon's core grown by its radius), the
//! active region (the set within R_o* of the core, eq. 3), the handles of a shape's points and
//! the label, drawn from the style table, with their tooltips.

use apf_core::edit::Element;
use apf_figure::style::Symbol;
use egui::{Align2, Color32, Stroke, vec2};

use apf_core::Shape;

use super::shapes::{any_on_screen, circle_on_screen, circle_points, element_symbols, label};
use super::{LayerView, Painting};
use crate::canvas::style;
use crate::session::Selection;

/// The outline of the selected element.
pub const SELECTED: Color32 = Color32::from_rgb(255, 80, 200);

/// The radius of the handle on each end of a wall and each vertex of a polygon, in points.
pub const HANDLE_RADIUS: f32 = 4.5;

/// The legend's symbols of the layer: the discs and the active regions on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let elements = &view.ctx.shown_scene().obstacles;
    let reports = &view.outputs.report.obstacles;
    let markers = elements.iter().any(|o| match &o.shape {
        Shape::Disc(center) => circle_on_screen(view.t, *center, o.radius),
        shape => any_on_screen(view.t, shape.outline(o.radius, 32)),
    });
    let regions = elements.iter().zip(reports);
    let regions = regions.map(|(o, r)| (o.position(), r.active_radius));
    element_symbols(
        view.t,
        [Symbol::Obstacle, Symbol::ObstacleActiveRegion],
        markers,
        regions,
    )
}

/// The tooltip of obstacle `i`: its name, position, radius, β, γ and R_o*.
fn tooltip(p: &Painting<'_>, i: usize) -> Option<String> {
    let o = p.ctx.shown_scene().obstacles.get(i)?;
    let active = p
        .outputs
        .report
        .obstacles
        .get(i)
        .and_then(|r| r.active_radius)
        .map_or_else(|| "none".to_owned(), |r| format!("{r:.3} m"));
    let p = o.position();
    let (what, radius) = match &o.shape {
        Shape::Disc(_) => (format!("obstacle x_o[{i}]"), "R_c"),
        Shape::Wall(_) => (format!("wall o{i} (midpoint)"), "half-thickness"),
        Shape::Polygon(v) => (
            format!("polygon o{i}, {} vertices (their mean)", v.len()),
            "margin",
        ),
    };
    Some(format!(
        "{what}\nx = ({:.3}, {:.3}) m\n{radius} = {:.3} m\nβ = {}, γ = {}\nR_o* = {active}",
        p.x, p.y, o.radius, o.beta, o.gamma
    ))
}

/// The faint trajectory of each moving obstacle's anchor, from the start to the end of the run
/// (or of its time limit while the run is under way), sampled every twentieth of it.
fn trajectories(p: &Painting<'_>) {
    let field = &p.outputs.moving_field;
    if !field.is_dynamic() {
        return;
    }
    let run = p.outputs.simulation(p.ctx.settings.model);
    let end = if run.outcome == apf_core::sim::Outcome::Running {
        p.ctx.scene().robot.max_time
    } else {
        run.time
    }
    .max(p.ctx.session.playback.time);
    let stroke = Stroke::new(1.5, Color32::from_rgba_unmultiplied(255, 255, 255, 110));
    for i in (0..field.obstacles().len()).filter(|&i| field.obstacle_moves(i)) {
        let samples = 200;
        let points: Vec<egui::Pos2> = (0..=samples)
            .map(|k| {
                p.t.to_screen(field.obstacle_position(i, end * f64::from(k) / f64::from(samples)))
            })
            .collect();
        p.painter
            .extend(egui::Shape::dashed_line(&points, stroke, 5.0, 5.0));
    }
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    trajectories(p);
    let scene = p.ctx.shown_scene();
    let disc = Symbol::Obstacle.style();
    let ring = Symbol::ObstacleActiveRegion.style();
    for (i, (o, r)) in scene
        .obstacles
        .iter()
        .zip(&p.outputs.report.obstacles)
        .enumerate()
    {
        let selected = p.ctx.session.selection == Some(Selection::Obstacle(i));
        let (c, radius) = match &o.shape {
            Shape::Disc(center) => {
                let c = p.t.to_screen(*center);
                let radius = p.t.length(o.radius).max(2.0);
                style::disc(p.painter, c, radius, disc);
                if selected {
                    p.painter
                        .circle_stroke(c, radius, Stroke::new(3.0, SELECTED));
                }
                (c, radius)
            }
            shape => {
                // At least 2 px thick on screen, as a disc is at least 2 px wide.
                let grown = o.radius.max(1.0 / p.t.scale);
                let outline: Vec<egui::Pos2> = shape
                    .outline(grown, 48)
                    .into_iter()
                    .map(|q| p.t.to_screen(q))
                    .collect();
                style::region(p.painter, &outline, disc);
                if selected {
                    p.painter.add(egui::Shape::closed_line(
                        outline,
                        Stroke::new(3.0, SELECTED),
                    ));
                }
                for q in shape.points() {
                    p.painter.circle(
                        p.t.to_screen(*q),
                        HANDLE_RADIUS,
                        Color32::WHITE,
                        Stroke::new(1.5, Color32::from_gray(40)),
                    );
                }
                (p.t.to_screen(shape.anchor()), 6.0)
            }
        };
        if let Some(active) = r.active_radius {
            let points = match &o.shape {
                Shape::Disc(center) => circle_points(p.t, *center, active),
                shape => {
                    let mut points: Vec<egui::Pos2> = shape
                        .outline(active, 96)
                        .into_iter()
                        .map(|q| p.t.to_screen(q))
                        .collect();
                    points.extend(points.first().copied());
                    points
                }
            };
            style::line(p.painter, &points, ring, true);
        }
        label(
            p.painter,
            c + vec2(radius * 0.75 + 4.0, -radius * 0.75 - 4.0),
            Align2::LEFT_BOTTOM,
            &format!("o{i}"),
        );
    }
    if let Some(Element::Obstacle(i) | Element::ObstaclePoint(i, _)) = p.hovered_element()
        && let Some(text) = tooltip(p, i)
    {
        p.tooltip(text);
    }
}
