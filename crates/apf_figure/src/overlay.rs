//! Lines and markers over a surface figure's mesh: draped on the surface (a path, an obstacle's
//! disc), at a height (an isoline), or on the floor, each resampled every half cell and cut where
//! the surface hides it, so that they can be drawn after the whole mesh as a few long paths.

use std::fmt::Write as _;

use apf_core::DVec2;
use glam::DVec3;

use crate::camera::Projection;
use crate::style::Style;
use crate::surface::Mesh;
use crate::symbols::{marker, stroke_layers};

/// The mesh and the projection that overlays are drawn with.
pub(crate) struct Overlay<'a> {
    /// The surface, for the heights and the visibility.
    pub mesh: &'a Mesh,
    /// The camera fitted to the page.
    pub projection: &'a Projection,
}

impl Overlay<'_> {
    /// `points` resampled so that no step is longer than half a cell, each with its height from
    /// `height` (the surface's for a draped line, a constant for an isoline or the floor).
    fn resample(&self, points: &[DVec2], height: impl Fn(DVec2) -> f64) -> Vec<DVec3> {
        let step = 0.5 * self.mesh.heights.spacing().min_element();
        let mut out = Vec::with_capacity(points.len() * 2);
        for (k, &p) in points.iter().enumerate() {
            if let Some(&previous) = k.checked_sub(1).and_then(|k| points.get(k)) {
                let pieces = (previous.distance(p) / step).ceil().clamp(1.0, 1e4) as usize;
                for s in 1..pieces {
                    let q = previous.lerp(p, s as f64 / pieces as f64);
                    out.push(q.extend(height(q)));
                }
            }
            out.push(p.extend(height(p)));
        }
        out
    }

    /// `points` draped on the surface.
    pub fn draped(&self, points: &[DVec2]) -> Vec<DVec3> {
        self.resample(points, |p| self.mesh.height_at(p))
    }

    /// `points` at the height `z`.
    pub fn at_height(&self, points: &[DVec2], z: f64) -> Vec<DVec3> {
        self.resample(points, |_| z)
    }

    /// Whether `p` lies over the mesh's region and the surface does not hide it.
    fn shown(&self, p: DVec3) -> bool {
        self.mesh.heights.region.contains(p.truncate()) && self.mesh.visible(self.projection, p)
    }

    /// Appends to `d` the parts of the line through `points` that lie over the region and that
    /// the surface does not hide, as SVG path data in pixels (a segment is kept when both its
    /// ends are seen).
    pub fn visible_path_data(&self, points: &[DVec3], d: &mut String) {
        let mut drawing = false;
        let mut previous: Option<(f64, f64)> = None;
        for p in points {
            if !self.shown(*p) {
                drawing = false;
                previous = None;
                continue;
            }
            let (x, y) = self.projection.px(*p);
            match (drawing, previous) {
                (true, _) => {
                    let _ = write!(d, "L{x:.1},{y:.1}");
                }
                (false, Some((px, py))) => {
                    let _ = write!(d, "M{px:.1},{py:.1}L{x:.1},{y:.1}");
                    drawing = true;
                }
                (false, None) => {}
            }
            previous = Some((x, y));
        }
    }

    /// Appends to `d` the whole line through `points` as SVG path data in pixels.
    pub fn path_data(&self, points: &[DVec3], closed: bool, d: &mut String) {
        for (k, p) in points.iter().enumerate() {
            let (x, y) = self.projection.px(*p);
            let _ = write!(d, "{}{x:.1},{y:.1}", if k == 0 { "M" } else { "L" });
        }
        if closed && points.len() > 2 {
            d.push('Z');
        }
    }

    /// The marker of `style` at data point `p` when it lies over the region and the surface does
    /// not hide it; whether it was drawn.
    pub fn marker_if_visible(&self, out: &mut String, style: &Style, p: DVec3) -> bool {
        if !self.shown(p) {
            return false;
        }
        self.marker(out, style, p, (1.0, 0.0));
        true
    }

    /// The marker of `style` at data point `p`, drawn whatever hides it (on the floor, which is
    /// drawn before the mesh).
    pub fn marker(&self, out: &mut String, style: &Style, p: DVec3, along: (f64, f64)) {
        let (x, y) = self.projection.px(p);
        let _ = writeln!(out, "{}", marker(style, x, y, along));
    }
}

/// The path data `d` stroked in `style` (casing first), over the coloured mesh when `heatmap`.
pub(crate) fn stroke_path(out: &mut String, d: &str, style: &Style, heatmap: bool) {
    if d.is_empty() {
        return;
    }
    for attrs in stroke_layers(style, heatmap, false) {
        let _ = writeln!(out, r#"<path d="{d}" {attrs}/>"#);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{BoxScale, Camera};
    use crate::surface::SurfaceClip;
    use apf_core::{Field, Scene};

    #[test]
    fn a_line_is_resampled_every_half_cell_and_cut_where_hidden() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let region = scene.default_region();
        let mesh = Mesh::sample(&field, region, SurfaceClip::Rim).expect("mesh");
        let scale = BoxScale::new(region.min, region.max, mesh.low, mesh.top, 0.5);
        let corners = [
            region.min.extend(mesh.low),
            region.max.extend(mesh.top),
            DVec2::new(region.min.x, region.max.y).extend(mesh.low),
            DVec2::new(region.max.x, region.min.y).extend(mesh.top),
        ];
        let projection = Projection::fit(
            Camera::default(),
            scale,
            &corners,
            0.0,
            0.0,
            DVec2::new(800.0, 600.0),
        );
        let overlay = Overlay {
            mesh: &mesh,
            projection: &projection,
        };
        let line = [scene.robot.start, scene.goal.position];
        let draped = overlay.draped(&line);
        let step = 0.5 * mesh.heights.spacing().min_element();
        assert!(draped.len() as f64 >= line[0].distance(line[1]) / step);
        for pair in draped.windows(2) {
            assert!(pair[0].truncate().distance(pair[1].truncate()) <= step * (1.0 + 1e-9));
        }
        assert!(
            draped
                .iter()
                .all(|p| (p.z - mesh.height_at(p.truncate())).abs() < 1e-12)
        );
        // On the surface it is seen from above; far below the floor it is hidden.
        let mut d = String::new();
        overlay.visible_path_data(&draped, &mut d);
        assert!(d.starts_with('M') && d.matches('L').count() > 10, "{d}");
        let buried = overlay.at_height(&line, mesh.low - 10.0);
        let mut d = String::new();
        overlay.visible_path_data(&buried, &mut d);
        assert!(d.is_empty(), "{d}");
    }
}
