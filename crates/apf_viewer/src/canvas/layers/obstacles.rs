//! The obstacles: the body (the disc R_c, or a wall's or polygon's core grown by its radius), the
//! active region (the set within R_o* of the core, eq. 3), the handles of a shape's points and
//! the label, drawn from the style table, with their tooltips.

use apf_core::edit::Element;
use apf_figure::style::Symbol;
use egui::{Align2, Color32, Stroke, vec2};

use apf_core::Shape;

use super::mesh_cache::MeshKey;
use super::shapes::{
    any_on_screen, circle_on_screen, circle_points, element_symbols, label, visible_runs,
};
use super::{LayerView, Painting};
use crate::canvas::ViewTransform;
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
    let mut symbols = element_symbols(
        view.t,
        [Symbol::Obstacle, Symbol::ObstacleActiveRegion],
        markers,
        regions,
    );
    if view.outputs.moving_field.is_dynamic() {
        symbols.push(Symbol::ObstacleTrajectory);
    }
    symbols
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
        "{what}\nx = ({:.3}, {:.3}) m\n{radius} = {:.3} m\nβ_o = {}, γ_o = {}\nR_o* = {active}",
        p.x, p.y, o.radius, o.beta, o.gamma
    ))
}

/// The faint trajectory of each moving obstacle's anchor, from the start to the end of the run
/// (or of its time limit while the run is under way).
fn trajectories(p: &LayerView<'_>) -> Vec<egui::Shape> {
    let field = &p.outputs.moving_field;
    if !field.is_dynamic() {
        return Vec::new();
    }
    let run = p.outputs.simulation(p.ctx.settings.model);
    let end = if run.outcome == apf_core::sim::Outcome::Running {
        p.ctx.scene().robot.max_time
    } else {
        run.time
    };
    let way = Symbol::ObstacleTrajectory.style();
    let heatmap = p.heatmap_shown();
    field
        .obstacle_ways(end)
        .into_iter()
        .flat_map(|(_, points)| {
            let points: Vec<egui::Pos2> = points.into_iter().map(|q| p.t.to_screen(q)).collect();
            // Only what crosses the canvas: an obstacle at 1000 m/s runs hundreds of
            // kilometres, millions of dashes, off it.
            visible_runs(p.t, &points)
                .into_iter()
                .flat_map(|run| style::line_shapes(&run, way, heatmap))
                .collect::<Vec<_>>()
        })
        .collect()
}

/// The outline, on screen, of the set within `r` metres of a wall's or polygon's core.
fn outline(t: &ViewTransform, shape: &Shape, r: f64, points_per_turn: usize) -> Vec<egui::Pos2> {
    shape
        .outline(r, points_per_turn)
        .into_iter()
        .map(|q| t.to_screen(q))
        .collect()
}

/// A wall's or polygon's body drawn at least 2 px thick, as a disc is at least 2 px wide.
fn body_radius(t: &ViewTransform, o: &apf_core::Obstacle) -> f64 {
    o.radius.max(1.0 / t.scale)
}

/// What the layer draws of the walls and polygons and of the moving obstacles that stays the
/// same from frame to frame (tessellated once per scene, time shown, run and view): the bodies,
/// the active regions and the trajectories.
fn lasting_shapes(p: &LayerView<'_>) -> Vec<egui::Shape> {
    let mut shapes = trajectories(p);
    let scene = p.ctx.shown_scene();
    for (o, r) in scene.obstacles.iter().zip(&p.outputs.report.obstacles) {
        if o.shape.is_disc() {
            continue;
        }
        shapes.extend(style::region_shapes(
            &outline(p.t, &o.shape, body_radius(p.t, o), 48),
            Symbol::Obstacle.style(),
        ));
        if let Some(active) = r.active_radius {
            let mut points = outline(p.t, &o.shape, active, 96);
            points.extend(points.first().copied());
            shapes.extend(style::line_shapes(
                &points,
                Symbol::ObstacleActiveRegion.style(),
                true,
            ));
        }
    }
    shapes
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let run = p.outputs.simulation(p.ctx.settings.model);
    let key = MeshKey::new(p.t, p.painter.ctx().pixels_per_point())
        .with(p.outputs.revision)
        .with(p.outputs.shown_time.to_bits())
        .with(run.ticks.len() as u64);
    let view = LayerView {
        ctx: p.ctx,
        outputs: p.outputs,
        t: p.t,
    };
    p.meshes
        .obstacles
        .paint(p.painter, key, || lasting_shapes(&view));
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
                if let Some(active) = r.active_radius {
                    let points = circle_points(p.t, *center, active);
                    style::line(p.painter, &points, ring, true);
                }
                (c, radius)
            }
            shape => {
                if selected {
                    p.painter.add(egui::Shape::closed_line(
                        outline(p.t, shape, body_radius(p.t, o), 48),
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
        label(
            p.painter,
            c + vec2(radius * 0.75 + 4.0, -radius * 0.75 - 4.0),
            Align2::LEFT_BOTTOM,
            &format!("o{i}"),
            p.label_ground(),
        );
    }
    if let Some(Element::Obstacle(i) | Element::ObstaclePoint(i, _)) = p.hovered_element()
        && let Some(text) = tooltip(p, i)
    {
        p.tooltip(text);
    }
}
