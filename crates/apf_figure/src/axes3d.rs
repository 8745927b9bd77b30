//! The axes of a surface figure: the floor of the box, the x and y axes along its two edges
//! nearest the viewer with ticks in metres, and the vertical U_t axis at its corner leftmost on
//! the page.

use std::fmt::Write as _;

use apf_core::{DVec2, Region};
use glam::DVec3;

use crate::camera::{BoxScale, Camera, Projection};
use crate::layout::escape;
use crate::ticks::{nice_ticks, tick_label};

/// The box the surface stands in: the region on the floor, from `floor` up to `top`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct AxisBox {
    /// The region spanned by the floor.
    pub region: Region,
    /// The height of the floor.
    pub floor: f64,
    /// The lowest height of the surface.
    pub low: f64,
    /// The height of the box's top.
    pub top: f64,
}

impl AxisBox {
    /// The floor's four corners, counter-clockwise from (x min, y min).
    pub fn floor_corners(&self) -> [DVec3; 4] {
        let (min, max) = (self.region.min, self.region.max);
        [
            DVec3::new(min.x, min.y, self.floor),
            DVec3::new(max.x, min.y, self.floor),
            DVec3::new(max.x, max.y, self.floor),
            DVec3::new(min.x, max.y, self.floor),
        ]
    }
}

/// The floor as a light plane with a grey outline, and its outline as the clip path `floor`
/// for what is drawn on it.
pub(crate) fn draw_floor(out: &mut String, projection: &Projection, axis_box: &AxisBox) {
    let d = floor_path(projection, axis_box);
    let _ = writeln!(
        out,
        r##"<defs><clipPath id="floor"><path d="{d}"/></clipPath></defs><path d="{d}" fill="#f3f3f3" stroke="#8a8a8a" stroke-width="1"/>"##
    );
}

fn floor_path(projection: &Projection, axis_box: &AxisBox) -> String {
    let mut d = String::new();
    for (k, corner) in axis_box.floor_corners().iter().enumerate() {
        let (x, y) = projection.px(*corner);
        let _ = write!(d, "{}{x:.2},{y:.2}", if k == 0 { "M" } else { " L" });
    }
    d.push_str(" Z");
    d
}

/// The corner of the floor leftmost on the page, where the U_t axis stands (it depends on the
/// camera and the box only, not on the fit to the page).
pub(crate) fn z_axis_corner(camera: &Camera, scale: &BoxScale, axis_box: &AxisBox) -> DVec3 {
    let left = |c: DVec3| camera.view(scale.to_box(c)).x;
    let corners = axis_box.floor_corners();
    let mut best = corners[0];
    for corner in corners {
        if left(corner) < left(best) {
            best = corner;
        }
    }
    best
}

/// The vertical U_t axis, drawn before the mesh so that the surface passes in front of it.
pub(crate) fn draw_z_axis_line(out: &mut String, projection: &Projection, axis_box: &AxisBox) {
    let corner = z_axis_corner(&projection.camera, &projection.scale, axis_box);
    let (x0, y0) = projection.px(corner);
    let (x1, y1) = projection.px(DVec3::new(corner.x, corner.y, axis_box.top));
    let _ = writeln!(
        out,
        r##"<line x1="{x0:.2}" y1="{y0:.2}" x2="{x1:.2}" y2="{y1:.2}" stroke="#444" stroke-width="1"/>"##
    );
}

/// The ticks and labels of the three axes: x and y in metres along the floor's edges nearest the
/// viewer, U_t on the vertical axis.
pub(crate) fn draw_ticks(out: &mut String, projection: &Projection, axis_box: &AxisBox) -> f64 {
    let toward = projection.camera.toward_viewer();
    let (min, max) = (axis_box.region.min, axis_box.region.max);
    let long = (max - min).max_element();
    // The edge along x nearest the viewer, and the way out of the floor from it.
    let (y_edge, out_y) = if toward.y <= 0.0 {
        (min.y, -1.0)
    } else {
        (max.y, 1.0)
    };
    let (x_edge, out_x) = if toward.x <= 0.0 {
        (min.x, -1.0)
    } else {
        (max.x, 1.0)
    };
    let at = |p: DVec2| projection.px(p.extend(axis_box.floor));
    let tick = 0.02 * long;
    let gap = 0.06 * long;
    let _ = writeln!(out, r#"<g id="axes" font-size="13">"#);
    // The right edge of the labels and titles drawn, for what goes beside the box.
    let mut right = f64::NEG_INFINITY;
    let xs = nice_ticks(min.x, max.x, 6);
    let step = xs.get(1).zip(xs.first()).map_or(1.0, |(b, a)| b - a);
    for x in &xs {
        let a = at(DVec2::new(*x, y_edge));
        let b = at(DVec2::new(*x, y_edge + out_y * tick));
        let label = at(DVec2::new(*x, y_edge + out_y * gap));
        right = right.max(tick_with_label(out, a, b, label, &tick_label(*x, step)));
    }
    let ys = nice_ticks(min.y, max.y, 4);
    let step = ys.get(1).zip(ys.first()).map_or(1.0, |(b, a)| b - a);
    for y in &ys {
        let a = at(DVec2::new(x_edge, *y));
        let b = at(DVec2::new(x_edge + out_x * tick, *y));
        let label = at(DVec2::new(x_edge + out_x * gap, *y));
        right = right.max(tick_with_label(out, a, b, label, &tick_label(*y, step)));
    }
    // Each axis' title beyond its tick labels, half-way along the edge: pushed out on the page
    // from the labels' line, away from the floor, until it clears the widest label (13 px text,
    // about 7.5 px a character; the title about 42 px wide and 15 px tall).
    let widest = |ticks: &[f64], step: f64| {
        ticks
            .iter()
            .map(|t| tick_label(*t, step).chars().count())
            .max()
            .unwrap_or(1) as f64
            * 7.5
    };
    let step_x = xs.get(1).zip(xs.first()).map_or(1.0, |(b, a)| b - a);
    let titles = [
        (
            DVec2::new(0.5 * (min.x + max.x), y_edge),
            DVec2::new(0.0, out_y),
            "x [m]",
            widest(&xs, step_x),
        ),
        (
            DVec2::new(x_edge, 0.5 * (min.y + max.y)),
            DVec2::new(out_x, 0.0),
            "y [m]",
            widest(&ys, step),
        ),
    ];
    for (middle, outward, title, label_width) in titles {
        let (ax, ay) = at(middle);
        let (bx, by) = at(middle + outward * gap);
        let length = (bx - ax).hypot(by - ay).max(1e-9);
        let (ux, uy) = ((bx - ax) / length, (by - ay) / length);
        let clear =
            ((0.5 * label_width + 21.0 + 6.0) / ux.abs().max(1e-6)).min(22.0 / uy.abs().max(1e-6));
        let (x, y) = (bx + clear * ux, by + clear * uy);
        right = right.max(x + 21.0);
        let _ = writeln!(
            out,
            r#"<text x="{x:.2}" y="{:.2}" text-anchor="middle" font-size="15">{title}</text>"#,
            y + 5.0
        );
    }
    let corner = z_axis_corner(&projection.camera, &projection.scale, axis_box);
    // Ticks over the surface's heights only: the floor below them is not a value of U_t.
    let span = axis_box.top - axis_box.low;
    let zs = nice_ticks(axis_box.low - 0.02 * span, axis_box.top, 5);
    let step = zs.get(1).zip(zs.first()).map_or(1.0, |(b, a)| b - a);
    let mut leftmost = f64::INFINITY;
    for z in &zs {
        let (x, y) = projection.px(DVec3::new(corner.x, corner.y, *z));
        let _ = writeln!(
            out,
            r##"<line x1="{x:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="#444"/><text x="{:.2}" y="{:.2}" text-anchor="end">{}</text>"##,
            x - 6.0,
            x - 9.0,
            y + 4.5,
            tick_label(*z, step)
        );
        leftmost = leftmost.min(x - 9.0 - 7.5 * tick_label(*z, step).chars().count() as f64);
    }
    let (bottom_x, bottom_y) = projection.px(corner);
    let (_, top_y) = projection.px(DVec3::new(corner.x, corner.y, axis_box.top));
    let (cx, cy) = (
        leftmost.min(bottom_x - 40.0) - 12.0,
        0.5 * (bottom_y + top_y),
    );
    let _ = writeln!(
        out,
        r#"<text x="{cx:.2}" y="{cy:.2}" text-anchor="middle" font-size="15" transform="rotate(-90 {cx:.2} {cy:.2})">{}</text>"#,
        escape("U_t")
    );
    let _ = writeln!(out, "</g>");
    right
}

/// A tick from `a` to `b` (pixels) and its `label` centred at `at`; the label's right edge.
fn tick_with_label(
    out: &mut String,
    a: (f64, f64),
    b: (f64, f64),
    at: (f64, f64),
    label: &str,
) -> f64 {
    let _ = writeln!(
        out,
        r##"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#444"/><text x="{:.2}" y="{:.2}" text-anchor="middle">{label}</text>"##,
        a.0,
        a.1,
        b.0,
        b.1,
        at.0,
        at.1 + 4.5
    );
    // 13 px text, about 7.5 px a character.
    at.0 + 3.75 * label.chars().count() as f64
}
