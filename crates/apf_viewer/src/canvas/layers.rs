//! The canvas layers, painted back to front from the cached outputs. Nothing here computes
//! anything about the field: it only draws what `apf_core` returned.

use apf_core::DVec2;
use apf_core::analysis::CriticalKind;
use egui::{Align2, Color32, FontId, Painter, Pos2, Response, Shape, Stroke, pos2, vec2};

use super::{HEADING_ARROW, ViewTransform, start_heading, viridis};
use crate::app::{App, Selection};
use crate::compute::{GridKey, HeatScale};

/// The heatmap texture and what it shows.
pub(crate) struct HeatTexture {
    key: (GridKey, HeatScale),
    texture: egui::TextureHandle,
}

const OBSTACLE: Color32 = Color32::from_rgb(230, 230, 230);
const ATTRACTOR: Color32 = Color32::from_rgb(0, 220, 255);
const GOAL: Color32 = Color32::from_rgb(255, 255, 255);
const PATH: Color32 = Color32::from_rgb(255, 140, 30);
const HOLONOMIC: Color32 = Color32::from_rgb(255, 215, 160);
const SELECTED: Color32 = Color32::from_rgb(255, 80, 200);

fn heat_image(grid: &apf_core::analysis::Grid, scale: HeatScale) -> egui::ColorImage {
    let (lo, hi) = grid.range();
    let span = (hi - lo).max(1e-12);
    // Presentation only: a percentile clamp or a log map so that the bowl does not wash out.
    let top = match scale {
        HeatScale::Clamped => {
            let mut sample: Vec<f64> = grid.values.iter().step_by(7).copied().collect();
            sample.sort_by(f64::total_cmp);
            sample
                .get(sample.len() * 85 / 100)
                .copied()
                .unwrap_or(hi)
                .max(lo + 1e-12)
        }
        HeatScale::Log => hi,
    };
    let floor = span * 1e-3;
    let map = |v: f64| match scale {
        HeatScale::Clamped => (v - lo) / (top - lo),
        HeatScale::Log => (1.0 + (v - lo) / floor).ln() / (1.0 + span / floor).ln(),
    };
    let mut pixels = Vec::with_capacity(grid.nx * grid.ny);
    for row in (0..grid.ny).rev() {
        for i in 0..grid.nx {
            pixels.push(viridis(map(grid.value(i, row))));
        }
    }
    egui::ColorImage::new([grid.nx, grid.ny], pixels)
}

/// The visible outline of a circle as screen points: empty when it misses the canvas, the arc
/// over the canvas when it is far larger than it (see `apf_figure::clip`).
fn circle_points(t: &ViewTransform, center: DVec2, radius: f64) -> Vec<Pos2> {
    use apf_figure::clip::{CircleOutline, circle_outline};
    let c = t.to_screen(center);
    let r = f64::from(t.length(radius));
    let rect = t.rect;
    let bounds = (
        f64::from(rect.left()),
        f64::from(rect.top()),
        f64::from(rect.right()),
        f64::from(rect.bottom()),
    );
    let (start, end, n) = match circle_outline((f64::from(c.x), f64::from(c.y)), r, bounds) {
        CircleOutline::Hidden => return Vec::new(),
        CircleOutline::Whole => (
            0.0,
            std::f64::consts::TAU,
            ((r * 0.5) as usize).clamp(24, 256),
        ),
        CircleOutline::Arc { start, end } => (start, end, 256),
    };
    (0..=n)
        .map(|k| {
            let a = start + (end - start) * k as f64 / n as f64;
            pos2(
                (f64::from(c.x) + r * a.cos()) as f32,
                (f64::from(c.y) + r * a.sin()) as f32,
            )
        })
        .collect()
}

fn dashed_circle(painter: &Painter, t: &ViewTransform, center: DVec2, radius: f64, stroke: Stroke) {
    let points = circle_points(t, center, radius);
    painter.extend(Shape::dashed_line(&points, stroke, 6.0, 4.0));
}

fn polyline(t: &ViewTransform, points: &[DVec2]) -> Vec<Pos2> {
    points.iter().map(|&p| t.to_screen(p)).collect()
}

fn arrow_head(painter: &Painter, tip: Pos2, dir: egui::Vec2, size: f32, color: Color32) {
    let d = dir.normalized();
    let n = d.rot90();
    painter.add(Shape::convex_polygon(
        vec![
            tip,
            tip - d * size + n * size * 0.5,
            tip - d * size - n * size * 0.5,
        ],
        color,
        Stroke::NONE,
    ));
}

/// Paints every enabled layer.
pub(super) fn paint(
    ui: &egui::Ui,
    painter: &Painter,
    response: &Response,
    app: &mut App,
    t: &ViewTransform,
) {
    painter.rect_filled(t.rect, 0.0, Color32::from_gray(20));
    let layers = app.state.layers.clone();
    let heat_scale = app.state.heat_scale;

    if layers.heatmap
        && let Some(grid) = &app.cache.grid
    {
        let key = (grid.key.clone(), heat_scale);
        let stale = app.canvas.heat.as_ref().is_none_or(|h| h.key != key);
        if stale {
            let image = heat_image(&grid.grid, heat_scale);
            match app.canvas.heat.as_mut() {
                Some(heat) => {
                    heat.texture.set(image, egui::TextureOptions::LINEAR);
                    heat.key = key;
                }
                None => {
                    let texture =
                        ui.ctx()
                            .load_texture("heatmap", image, egui::TextureOptions::LINEAR);
                    app.canvas.heat = Some(HeatTexture { key, texture });
                }
            }
        }
        if let Some(heat) = &app.canvas.heat {
            let rect = t.screen_rect(grid.grid.region);
            painter.image(
                heat.texture.id(),
                rect,
                egui::Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0)),
                Color32::WHITE,
            );
        }
    }
    if layers.isolines
        && let Some(grid) = &app.cache.grid
    {
        let stroke = Stroke::new(1.0, Color32::from_white_alpha(110));
        for isoline in &grid.isolines {
            for line in &isoline.polylines {
                let mut points = polyline(t, &line.points);
                if line.closed
                    && let Some(&first) = points.first()
                {
                    points.push(first);
                }
                painter.add(Shape::line(points, stroke));
            }
        }
    }
    if layers.streamlines
        && let Some(streams) = &app.cache.streams
    {
        let color = Color32::from_rgba_unmultiplied(255, 255, 255, 60);
        for line in &streams.lines {
            let points = polyline(t, &line.points);
            if points.len() < 2 {
                continue;
            }
            painter.add(Shape::line(points.clone(), Stroke::new(1.0, color)));
            // An arrow head every 70 points of screen length, pointing downhill.
            let mut travelled = 0.0;
            for pair in points.windows(2) {
                let step = pair[1] - pair[0];
                travelled += step.length();
                if travelled > 70.0 && step.length() > 0.01 {
                    travelled = 0.0;
                    arrow_head(painter, pair[1], step, 6.0, Color32::from_white_alpha(120));
                }
            }
        }
    }
    let Some(outputs) = app.cache.scene.as_ref() else {
        return;
    };
    let scene = &app.state.scene;
    let report = &outputs.report;

    if layers.axis {
        for a in &report.attractors {
            let goal = scene.goal.position;
            let dir = (a.position - goal).normalize_or_zero();
            let end = goal + dir * a.x_prime * 1.25;
            painter.extend(Shape::dashed_line(
                &[t.to_screen(goal), t.to_screen(end)],
                Stroke::new(1.0, Color32::from_rgb(255, 240, 120)),
                5.0,
                5.0,
            ));
            if let Some(x_tilde) = a.x_tilde_prime {
                let p = t.to_screen(goal + dir * x_tilde);
                let n = vec2(-(dir.y as f32), -(dir.x as f32)).normalized() * 7.0;
                painter.line_segment(
                    [p - n, p + n],
                    Stroke::new(2.0, Color32::from_rgb(255, 240, 120)),
                );
                painter.text(
                    p + n * 1.6,
                    Align2::CENTER_CENTER,
                    "x˜'",
                    FontId::proportional(13.0),
                    Color32::from_rgb(255, 240, 120),
                );
            }
        }
    }
    if layers.obstacles {
        for (i, (o, r)) in scene.obstacles.iter().zip(&report.obstacles).enumerate() {
            let c = t.to_screen(o.position);
            let selected = app.selection == Some(Selection::Obstacle(i));
            painter.circle(
                c,
                t.length(o.radius).max(2.0),
                Color32::from_rgba_unmultiplied(60, 60, 60, 230),
                Stroke::new(
                    if selected { 3.0 } else { 1.5 },
                    if selected { SELECTED } else { OBSTACLE },
                ),
            );
            if let Some(active) = r.active_radius {
                dashed_circle(painter, t, o.position, active, Stroke::new(1.2, OBSTACLE));
            }
            painter.text(
                c,
                Align2::CENTER_CENTER,
                format!("o{i}"),
                FontId::proportional(11.0),
                OBSTACLE,
            );
        }
    }
    if layers.attractors {
        for (i, (a, r)) in scene.attractors.iter().zip(&report.attractors).enumerate() {
            let c = t.to_screen(a.position);
            let selected = app.selection == Some(Selection::Attractor(i));
            let color = if selected { SELECTED } else { ATTRACTOR };
            let s = 7.0;
            painter.add(Shape::convex_polygon(
                vec![
                    c + vec2(0.0, -s),
                    c + vec2(s, 0.0),
                    c + vec2(0.0, s),
                    c + vec2(-s, 0.0),
                ],
                color,
                Stroke::new(1.0, Color32::BLACK),
            ));
            if let Some(active) = r.active_radius {
                dashed_circle(painter, t, a.position, active, Stroke::new(1.2, ATTRACTOR));
            }
            painter.text(
                c + vec2(9.0, -9.0),
                Align2::LEFT_BOTTOM,
                format!("a{i}"),
                FontId::proportional(12.0),
                color,
            );
        }
    }
    if layers.goal_start {
        let g = t.to_screen(scene.goal.position);
        painter.circle_stroke(g, 8.0, Stroke::new(2.0, GOAL));
        painter.circle_filled(g, 3.0, GOAL);
        painter.text(
            g + vec2(10.0, 10.0),
            Align2::LEFT_TOP,
            "x_d",
            FontId::proportional(12.0),
            GOAL,
        );
        let s = t.to_screen(scene.robot.start);
        let h = start_heading(app);
        let dir = vec2(h.cos() as f32, -(h.sin() as f32));
        let tip = s + dir * HEADING_ARROW;
        painter.circle(
            s,
            6.0,
            Color32::from_rgb(40, 40, 40),
            Stroke::new(2.0, GOAL),
        );
        painter.line_segment([s, tip], Stroke::new(2.0, GOAL));
        arrow_head(painter, tip, dir, 9.0, GOAL);
        painter.circle_stroke(tip, 5.0, Stroke::new(1.0, Color32::from_white_alpha(140)));
        painter.text(
            s + vec2(-10.0, 10.0),
            Align2::RIGHT_TOP,
            "x_s",
            FontId::proportional(12.0),
            GOAL,
        );
    }
    super::overlays::sweep_family(painter, app, t);
    if layers.holonomic {
        let points: Vec<Pos2> = outputs
            .point
            .ticks
            .iter()
            .map(|k| t.to_screen(k.position))
            .collect();
        painter.add(Shape::line(points, Stroke::new(1.2, HOLONOMIC)));
    }
    if layers.robot {
        let run = outputs.simulation(app.state.model);
        let points: Vec<Pos2> = run.ticks.iter().map(|k| t.to_screen(k.position)).collect();
        painter.add(Shape::line(points, Stroke::new(2.5, PATH)));
        if let Some(tick) = run.tick_at(app.time) {
            let c = t.to_screen(tick.position);
            painter.circle(
                c,
                t.length(scene.robot.radius).max(3.0),
                Color32::from_rgba_unmultiplied(255, 140, 30, 70),
                Stroke::new(1.5, PATH),
            );
            let dir = vec2(tick.heading.cos() as f32, -(tick.heading.sin() as f32));
            painter.line_segment(
                [c, c + dir * t.length(scene.robot.radius).max(8.0)],
                Stroke::new(2.0, PATH),
            );
        }
    }
    if layers.critical_points {
        let hover = response.hover_pos();
        let mut hovered = None;
        for p in &report.critical_points {
            let c = t.to_screen(p.position);
            let spurious =
                p.kind == CriticalKind::Minimum && report.global_minimum != Some(p.position);
            match p.kind {
                CriticalKind::Minimum => {
                    let color = if spurious {
                        Color32::from_rgb(255, 60, 60)
                    } else {
                        Color32::from_rgb(80, 255, 120)
                    };
                    painter.circle(c, 6.0, color, Stroke::new(1.5, Color32::BLACK));
                }
                CriticalKind::Saddle => {
                    let s = 6.0;
                    let stroke = Stroke::new(3.0, Color32::from_rgb(255, 200, 0));
                    painter.line_segment([c + vec2(-s, -s), c + vec2(s, s)], stroke);
                    painter.line_segment([c + vec2(-s, s), c + vec2(s, -s)], stroke);
                }
                CriticalKind::Maximum => {
                    painter.add(Shape::convex_polygon(
                        vec![c + vec2(0.0, -7.0), c + vec2(6.5, 5.0), c + vec2(-6.5, 5.0)],
                        Color32::from_rgb(220, 90, 255),
                        Stroke::new(1.0, Color32::BLACK),
                    ));
                }
                CriticalKind::Degenerate => {
                    painter.rect_stroke(
                        egui::Rect::from_center_size(c, vec2(10.0, 10.0)),
                        0.0,
                        Stroke::new(2.0, Color32::WHITE),
                        egui::StrokeKind::Middle,
                    );
                }
            }
            if hover.is_some_and(|h| h.distance(c) < 9.0) {
                hovered = Some(*p);
            }
        }
        if let Some(p) = hovered {
            let kind = match p.kind {
                CriticalKind::Minimum if report.global_minimum == Some(p.position) => {
                    "global minimum"
                }
                CriticalKind::Minimum => "spurious local minimum",
                CriticalKind::Saddle => "saddle",
                CriticalKind::Maximum => "maximum",
                CriticalKind::Degenerate => "degenerate point",
            };
            response.clone().on_hover_ui_at_pointer(|ui| {
                ui.label(format!(
                    "{kind}\nx = ({:.4}, {:.4}) m\nU_t = {:.5}\nHessian eigenvalues {:.3}, {:.3}",
                    p.position.x, p.position.y, p.potential, p.eigenvalues[0], p.eigenvalues[1]
                ));
            });
        }
    }
}
