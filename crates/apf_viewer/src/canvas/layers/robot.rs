//! The robot's path (the run of the chosen model) and its footprint at the playback time, drawn
//! from the style table; with a sensing range, the robot's sensing circle and a ring on each
//! obstacle it senses then.

use apf_core::sim::Model;
use apf_figure::style::Symbol;
use egui::vec2;

use super::mesh_cache::MeshKey;
use super::shapes::{any_on_screen, on_screen, polyline, visible_runs};
use super::{LayerView, Painting};
use crate::canvas::style;

/// The symbol of the path of `model`.
pub fn path_symbol(model: Model) -> Symbol {
    match model {
        Model::Unicycle => Symbol::UnicyclePath,
        Model::Point => Symbol::HolonomicPath,
    }
}

/// The legend's symbols of the layer: the path and the footprint, where on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let model = view.ctx.settings.model;
    let run = view.outputs.simulation(model);
    let mut symbols = Vec::new();
    if any_on_screen(view.t, run.ticks.iter().map(|k| k.position)) {
        symbols.push(path_symbol(model));
    }
    let tick = run.tick_at(view.ctx.session.playback.time);
    if tick.is_some_and(|tick| on_screen(view.t, tick.position)) {
        symbols.push(Symbol::Robot);
    }
    // What the sensing draws, where it draws it (an obstacle sensed anywhere on screen).
    let robot = &view.ctx.scene().robot;
    if let (Some(tick), Some(range)) = (tick, robot.sensing_range) {
        if !super::shapes::circle_points(view.t, tick.position, range).is_empty() {
            symbols.push(Symbol::SensingRange);
        }
        let field = &view.outputs.field;
        let sensed = apf_core::sim::sensed_obstacles(field, robot, tick.position);
        if field
            .obstacles()
            .iter()
            .zip(sensed)
            .any(|(o, sensed)| sensed && any_on_screen(view.t, o.shape.outline(o.radius, 48)))
        {
            symbols.push(Symbol::SensedObstacle);
        }
    }
    symbols
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let model = p.ctx.settings.model;
    let run = p.outputs.simulation(model);
    // A run under way grows: its length is in the key.
    let key = MeshKey::new(p.t, p.painter.ctx().pixels_per_point())
        .with(p.outputs.revision)
        .with(model as u64)
        .with(run.ticks.len() as u64);
    let t = p.t;
    p.meshes.path.paint(p.painter, key, || {
        let points = polyline(t, run.ticks.iter().map(|k| k.position));
        visible_runs(t, &points)
            .iter()
            .flat_map(|run| style::line_shapes(run, path_symbol(model).style(), true))
            .collect()
    });
    let Some(tick) = run.tick_at(p.ctx.session.playback.time) else {
        return;
    };
    let robot = Symbol::Robot.style();
    let scene = p.ctx.scene();
    let radius = scene.robot.radius;
    let c = p.t.to_screen(tick.position);
    if let Some(range) = scene.robot.sensing_range {
        sensing(p, tick.position, range);
    }
    style::disc(p.painter, c, p.t.length(radius).max(3.0), robot);
    let dir = vec2(tick.heading.cos() as f32, -(tick.heading.sin() as f32));
    p.painter.line_segment(
        [c, c + dir * p.t.length(radius).max(8.0)],
        style::stroke(robot, true),
    );
}

/// The sensing circle of `range` metres about the robot at `position`, and a ring on each
/// obstacle of the field shown (at the playback time) that the robot senses from there.
fn sensing(p: &Painting<'_>, position: apf_core::DVec2, range: f64) {
    let circle = super::shapes::circle_points(p.t, position, range);
    style::line(p.painter, &circle, Symbol::SensingRange.style(), true);
    let robot = &p.ctx.scene().robot;
    let sensed = apf_core::sim::sensed_obstacles(&p.outputs.field, robot, position);
    for (o, sensed) in p.outputs.field.obstacles().iter().zip(sensed) {
        if !sensed {
            continue;
        }
        let outline: Vec<egui::Pos2> = o
            .shape
            .outline(o.radius + 4.0 / p.t.scale, 48)
            .into_iter()
            .map(|q| p.t.to_screen(q))
            .collect();
        let ring = Symbol::SensedObstacle.style();
        p.painter
            .add(egui::Shape::closed_line(outline, style::stroke(ring, true)));
    }
}
