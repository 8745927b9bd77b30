//! Shapes the layers share: clipped circles, dashed circles, polylines and arrow heads.

use apf_core::DVec2;
use egui::{Color32, Painter, Pos2, Shape, Stroke, pos2};

use crate::canvas::ViewTransform;

/// The visible outline of a circle as screen points: empty when it misses the canvas, the arc
/// over the canvas when it is far larger than it (see `apf_figure::clip`).
pub fn circle_points(t: &ViewTransform, center: DVec2, radius: f64) -> Vec<Pos2> {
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

/// A dashed circle of `radius` metres about `center`.
pub fn dashed_circle(
    painter: &Painter,
    t: &ViewTransform,
    center: DVec2,
    radius: f64,
    stroke: Stroke,
) {
    let points = circle_points(t, center, radius);
    painter.extend(Shape::dashed_line(&points, stroke, 6.0, 4.0));
}

/// World points as screen points.
pub fn polyline(t: &ViewTransform, points: impl IntoIterator<Item = DVec2>) -> Vec<Pos2> {
    points.into_iter().map(|p| t.to_screen(p)).collect()
}

/// A filled triangular arrow head at `tip`, pointing along `dir`.
pub fn arrow_head(painter: &Painter, tip: Pos2, dir: egui::Vec2, size: f32, color: Color32) {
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
