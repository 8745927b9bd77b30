//! The scene's own marks in a figure, each drawn from the style table ([`crate::style`]): the
//! obstacles and their active regions, the attractors with theirs and their x' axes, the robot
//! paths, the goal and the start, and the critical points. Each adds its legend entries.

use std::fmt::Write as _;

use apf_core::analysis;
use apf_core::bounds::{self, SaddleBound};
use apf_core::sim::{self, Model};
use apf_core::{DVec2, Field, Scene, Shape};

use crate::decimate::{MAX_FIGURE_PATH_POINTS, simplify_to};
use crate::layout::{Frame, Legend, circle, polyline};
use crate::style::{Style, Symbol};
use crate::symbols::{marker, stroke_layers};

/// A line of `style` through `points`, each of its strokes in turn (casing first).
fn styled_polyline(out: &mut String, frame: &Frame, points: &[DVec2], style: &Style) {
    for attrs in stroke_layers(style, true, false) {
        polyline(out, frame, points, false, &attrs);
    }
}

/// A long line of `style` through `points`: its points written once, under `id`, and each of its
/// strokes a `<use>` of them, so that a cased path does not double the figure's size.
fn shared_polyline(out: &mut String, frame: &Frame, points: &[DVec2], id: &str, style: &Style) {
    if points.len() < 2 {
        return;
    }
    let _ = writeln!(out, "<defs>");
    polyline(out, frame, points, false, &format!(r#"id="{id}""#));
    let _ = writeln!(out, "</defs>");
    for attrs in stroke_layers(style, true, false) {
        let _ = writeln!(out, r##"<use href="#{id}" {attrs}/>"##);
    }
}

/// A circle of `radius` metres in `style`, each of its strokes in turn (the fill with the last).
fn styled_circle(out: &mut String, frame: &Frame, center: DVec2, radius: f64, style: &Style) {
    for attrs in stroke_layers(style, true, true) {
        circle(out, frame, center, radius, &attrs);
    }
}

/// The marker of `symbol` at world point `p`.
fn place(out: &mut String, frame: &Frame, symbol: Symbol, p: DVec2, along: (f64, f64)) {
    let (x, y) = frame.px(p);
    let _ = writeln!(out, "{}", marker(symbol.style(), x, y, along));
}

/// The x' axis of each attractor (from the goal through the attractor), with the tangency point
/// x̃' of eq. (19) marked where the saddle bound exists.
pub fn draw_attractor_axes(out: &mut String, frame: &Frame, scene: &Scene, legend: &mut Legend) {
    let goal = scene.goal.position;
    let mut tangency = false;
    for attractor in &scene.attractors {
        styled_polyline(
            out,
            frame,
            &[goal, attractor.position],
            Symbol::AttractorAxis.style(),
        );
        let x_prime = attractor.position.distance(goal);
        if let Some(bound) = SaddleBound::new(scene.goal.sigma, x_prime, attractor.gamma) {
            let x_tilde = goal + (attractor.position - goal) * (bound.x_tilde_prime / x_prime);
            let (gx, gy) = frame.px(goal);
            let (ax, ay) = frame.px(attractor.position);
            let length = (ax - gx).hypot(ay - gy).max(1e-9);
            let along = ((ax - gx) / length, (ay - gy) / length);
            place(out, frame, Symbol::TangencyPoint, x_tilde, along);
            let (x, y) = frame.px(x_tilde);
            let _ = writeln!(
                out,
                r#"<text x="{:.1}" y="{:.1}" fill="{}" font-size="13">x̃'</text>"#,
                x + 7.0,
                y - 6.0,
                Symbol::TangencyPoint.style().stroke.hex()
            );
            tangency = true;
        }
    }
    if !scene.attractors.is_empty() {
        legend.push_symbol(Symbol::AttractorAxis);
    }
    if tangency {
        legend.push_symbol(Symbol::TangencyPoint);
    }
}

/// The set within `r` of `shape`, in `style`: a circle for a disc, the outline for a wall or a
/// polygon (filled where the style fills).
fn styled_region(
    out: &mut String,
    frame: &Frame,
    shape: &Shape,
    r: f64,
    style: &Style,
    filled: bool,
) {
    match shape {
        Shape::Disc(center) => {
            for attrs in stroke_layers(style, true, filled) {
                circle(out, frame, *center, r, &attrs);
            }
        }
        _ => {
            let outline = shape.outline(r, 96);
            for attrs in stroke_layers(style, true, filled) {
                polyline(out, frame, &outline, true, &attrs);
            }
        }
    }
}

/// Each obstacle's body (a disc R_c, or a wall's or polygon's core grown by its radius) and, where
/// it exists, its active region, the set within R_o* of the core.
pub fn draw_obstacles(out: &mut String, frame: &Frame, scene: &Scene, legend: &mut Legend) {
    let mut active = false;
    for obstacle in &scene.obstacles {
        styled_region(
            out,
            frame,
            &obstacle.shape,
            obstacle.radius,
            Symbol::Obstacle.style(),
            true,
        );
        if let Some(r) = bounds::active_radius(obstacle.beta, obstacle.gamma, scene.zero_threshold)
        {
            styled_region(
                out,
                frame,
                &obstacle.shape,
                r,
                Symbol::ObstacleActiveRegion.style(),
                true,
            );
            active = true;
        }
    }
    if !scene.obstacles.is_empty() {
        legend.push_symbol(Symbol::Obstacle);
    }
    if active {
        legend.push_symbol(Symbol::ObstacleActiveRegion);
    }
}

/// Each attractor's marker and, where it exists, its active region R_a* (from the field's
/// resolved amplitude).
pub fn draw_attractors(
    out: &mut String,
    frame: &Frame,
    scene: &Scene,
    field: &Field,
    legend: &mut Legend,
) {
    let mut active = false;
    for (attractor, gaussian) in scene.attractors.iter().zip(field.attractors()) {
        if let Some(r) =
            bounds::active_radius(gaussian.amplitude, gaussian.gamma, scene.zero_threshold)
        {
            styled_circle(
                out,
                frame,
                attractor.position,
                r,
                Symbol::AttractorActiveRegion.style(),
            );
            active = true;
        }
        place(
            out,
            frame,
            Symbol::Attractor,
            attractor.position,
            (1.0, 0.0),
        );
    }
    if !scene.attractors.is_empty() {
        legend.push_symbol(Symbol::Attractor);
    }
    if active {
        legend.push_symbol(Symbol::AttractorActiveRegion);
    }
}

fn positions(run: &sim::Simulation) -> Vec<DVec2> {
    run.ticks.iter().map(|t| t.position).collect()
}

/// The simulated holonomic and unicycle paths, simplified to the figure's resolution, and the
/// ways of the moving obstacles during the unicycle's run (drawn for a `heatmap` under them or a
/// white figure).
pub fn draw_paths(
    out: &mut String,
    frame: &Frame,
    scene: &Scene,
    field: &Field,
    heatmap: bool,
    legend: &mut Legend,
) {
    // A path never needs more points than the figure has pixels along it.
    let tolerance = 0.25 / frame.scale;
    let budget = MAX_FIGURE_PATH_POINTS / 4;
    let point = sim::simulate(field, &scene.robot, Model::Point);
    let path = simplify_to(&positions(&point), tolerance, budget);
    drop(point.ticks);
    legend.keep_clear.extend(&path);
    shared_polyline(
        out,
        frame,
        &path,
        "holonomic-path",
        Symbol::HolonomicPath.style(),
    );
    let unicycle = sim::simulate(field, &scene.robot, Model::Unicycle);
    // Where the moving obstacles go while the unicycle runs, as the canvas draws it.
    let ways = field.obstacle_ways(unicycle.time);
    for (_, way) in &ways {
        // Faint white over the heatmap, grey on a white figure.
        for attrs in stroke_layers(Symbol::ObstacleTrajectory.style(), heatmap, false) {
            polyline(out, frame, way, false, &attrs);
        }
    }
    if !ways.is_empty() {
        legend.push_symbol(Symbol::ObstacleTrajectory);
    }
    let path = simplify_to(&positions(&unicycle), tolerance, budget);
    legend.keep_clear.extend(&path);
    shared_polyline(
        out,
        frame,
        &path,
        "unicycle-path",
        Symbol::UnicyclePath.style(),
    );
    legend.push_named(
        Symbol::UnicyclePath,
        format!(
            "{} ({})",
            Symbol::UnicyclePath.name(),
            unicycle.outcome.name()
        ),
    );
    legend.push_named(
        Symbol::HolonomicPath,
        format!(
            "{} ({})",
            Symbol::HolonomicPath.name(),
            point.outcome.name()
        ),
    );
}

/// The goal's marker, and the start's with its heading line.
pub fn draw_goal_and_start(
    out: &mut String,
    frame: &Frame,
    scene: &Scene,
    field: &Field,
    legend: &mut Legend,
) {
    let start = Symbol::Start.style();
    let (sx, sy) = frame.px(scene.robot.start);
    let heading = sim::start_heading(field, &scene.robot);
    let tip = (sx + 18.0 * heading.cos(), sy - 18.0 * heading.sin());
    for attrs in stroke_layers(start, true, false) {
        let _ = writeln!(
            out,
            r#"<line x1="{sx:.2}" y1="{sy:.2}" x2="{:.2}" y2="{:.2}" {attrs}/>"#,
            tip.0, tip.1
        );
    }
    place(out, frame, Symbol::Start, scene.robot.start, (1.0, 0.0));
    place(out, frame, Symbol::Goal, scene.goal.position, (1.0, 0.0));
    legend.push_symbol(Symbol::Goal);
    legend.push_symbol(Symbol::Start);
}

/// The critical points of U_t in the scene's region, one marker per kind; the legend lists the
/// kinds found, in the table's order.
pub fn draw_critical_points(
    out: &mut String,
    frame: &Frame,
    scene: &Scene,
    field: &Field,
    legend: &mut Legend,
) {
    let found = analysis::find_critical_points(field, scene.default_region(), Default::default());
    legend
        .markers
        .extend(found.points.iter().map(|p| p.position));
    let mut kinds: Vec<Symbol> = Vec::new();
    for p in &found.points {
        let symbol = Symbol::critical_point(p.kind, found.global_minimum == Some(p.position));
        place(out, frame, symbol, p.position, (1.0, 0.0));
        if !kinds.contains(&symbol) {
            kinds.push(symbol);
        }
    }
    kinds.sort_unstable();
    for symbol in kinds {
        legend.push_symbol(symbol);
    }
}
