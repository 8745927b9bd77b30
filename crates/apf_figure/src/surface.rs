//! The mesh of a surface figure: U_t sampled on a grid of cells over the scene's region, clipped
//! at a height, each cell a colour-mapped, Lambert-lit quadrilateral, drawn back to front (the
//! painter's algorithm) as merged SVG paths, like MATLAB's `surf`.
//!
//! The painter's order is exact for a height field seen orthographically from above: a view ray
//! crosses the cells in an order that moves, in both grid indices, towards the viewer, so drawing
//! the rows from the far one to the near one, and each row from its far end to its near end,
//! draws every cell before any cell that can hide it.

use std::fmt::Write as _;

use apf_core::analysis::{Grid, HeatScale};
use apf_core::{DVec2, Field, Region};
use glam::DVec3;

use crate::FigureError;
use crate::camera::Projection;
use crate::colormap::viridis;

/// Cells along the longer side of the region.
pub const MESH_CELLS_LONG: usize = 72;
/// The fewest cells along the shorter side.
pub const MESH_CELLS_SHORT_MIN: usize = 48;

/// Where a surface is clipped: the values above the height are drawn at it (a flat cap), so that
/// the repulsive peaks do not squash the rest of the surface.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum SurfaceClip {
    /// At the rim: the highest value of U_t on the border of the region. The goal's quadratic
    /// bowl sets the rim, so the bowl is drawn whole and only what rises above it (an obstacle's
    /// peak near the rim's height or above) is cut. The default.
    #[default]
    Rim,
    /// At this value of U_t (it must lie above the lowest value over the region).
    At(f64),
    /// Nowhere: the whole surface.
    None,
}

/// U_t on the mesh's nodes, clipped.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    /// The clipped heights on the nodes (a grid of the region: `heights.value(i, j)`).
    pub heights: Grid,
    /// The lowest value of U_t on the nodes.
    pub low: f64,
    /// The highest height drawn: the clip, or the highest value when nothing is clipped.
    pub top: f64,
    /// The clip height when some node was clipped.
    pub clipped_at: Option<f64>,
}

impl Mesh {
    /// Samples U_t of `field` over `region` ([`MESH_CELLS_LONG`] cells along the longer side, at
    /// least [`MESH_CELLS_SHORT_MIN`] along the other) and clips it at `clip`.
    pub fn sample(field: &Field, region: Region, clip: SurfaceClip) -> Result<Self, FigureError> {
        let size = region.size();
        let long = size.max_element().max(f64::MIN_POSITIVE);
        let cells = |side: f64| {
            ((MESH_CELLS_LONG as f64 * side / long).round() as usize)
                .clamp(MESH_CELLS_SHORT_MIN, MESH_CELLS_LONG)
        };
        let raw = Grid::sample(field, region, cells(size.x) + 1, cells(size.y) + 1);
        let (low, high) = raw.range();
        let limit = match clip {
            SurfaceClip::Rim => rim(&raw),
            SurfaceClip::None => high,
            SurfaceClip::At(height) => {
                if !(height.is_finite() && height > low) {
                    return Err(FigureError::BadView {
                        field: "clip",
                        problem: format!(
                            "must be a number above the lowest value of U_t over the region, {}, got {}",
                            apf_core::text::Num(low),
                            apf_core::text::Num(height)
                        ),
                    });
                }
                height
            }
        };
        // A flat field has no height to clip.
        let limit = if limit > low { limit } else { high };
        let clipped_at = (high > limit).then_some(limit);
        let top = high.min(limit).max(low + 1e-12);
        let values = raw.values.iter().map(|v| v.min(top)).collect();
        let heights = Grid::from_values(region, raw.nx, raw.ny, values).ok_or_else(|| {
            FigureError::Render("the mesh's grid could not be rebuilt".to_owned())
        })?;
        Ok(Self {
            heights,
            low,
            top,
            clipped_at,
        })
    }

    /// The node `(i, j)` with its clipped height, as a data point.
    pub fn node(&self, i: usize, j: usize) -> DVec3 {
        let p = self.heights.node(i, j);
        DVec3::new(p.x, p.y, self.heights.value(i, j))
    }

    /// The height of the drawn surface over `p` (bilinear between the nodes of its cell; `p`
    /// outside the region is moved onto its border).
    pub fn height_at(&self, p: DVec2) -> f64 {
        let grid = &self.heights;
        let spacing = grid.spacing();
        let u = ((p.x - grid.region.min.x) / spacing.x).clamp(0.0, (grid.nx - 1) as f64);
        let v = ((p.y - grid.region.min.y) / spacing.y).clamp(0.0, (grid.ny - 1) as f64);
        let i = (u.floor() as usize).min(grid.nx - 2);
        let j = (v.floor() as usize).min(grid.ny - 2);
        let (s, t) = (u - i as f64, v - j as f64);
        let bottom = grid.value(i, j) * (1.0 - s) + grid.value(i + 1, j) * s;
        let upper = grid.value(i, j + 1) * (1.0 - s) + grid.value(i + 1, j + 1) * s;
        bottom * (1.0 - t) + upper * t
    }

    /// Whether the data point `p` (on or just above the surface) is seen from the camera: the ray
    /// from it towards the viewer is marched over the mesh in steps of half a cell, and `p` is
    /// hidden where the surface rises above the ray (by more than a 500th of the surface's
    /// height, so that a point of the surface does not hide itself).
    pub fn visible(&self, projection: &Projection, p: DVec3) -> bool {
        let toward = projection.camera.toward_viewer();
        let scale = projection.scale;
        let ray = DVec3::new(
            toward.x / scale.horizontal,
            toward.y / scale.horizontal,
            toward.z / scale.vertical,
        );
        let horizontal = ray.truncate().length();
        if horizontal < 1e-12 {
            return true;
        }
        let region = self.heights.region;
        crate::height_ray::HeightRay {
            from: p,
            direction: ray,
            step: 0.5 * self.heights.spacing().min_element() / horizontal,
            first: 1.0,
            until: f64::INFINITY,
        }
        .is_clear(
            self.top,
            2e-3 * (self.top - self.low),
            |q| region.contains(q),
            |q| self.height_at(q),
        )
    }

    /// The cells as SVG, back to front: each a quadrilateral filled with `colour` of its mean
    /// height (e.g. viridis on the heat scale), lit by a Lambert term from `light` (a unit vector
    /// in box coordinates), and outlined in its own colour so that no seam shows between cells.
    /// Runs of cells of one colour (quantised to steps of 4 of 255) share one path.
    pub fn write_faces(
        &self,
        out: &mut String,
        projection: &Projection,
        colour: &dyn Fn(f64) -> [u8; 3],
        light: DVec3,
    ) {
        let (nx, ny) = (self.heights.nx, self.heights.ny);
        let toward = projection.camera.toward_viewer();
        // Far to near: a cell nearer the viewer along x has a larger i when the viewer looks
        // from +x (toward.x > 0), and likewise along y.
        let columns: Vec<usize> = ordered(nx - 1, toward.x >= 0.0);
        let rows: Vec<usize> = ordered(ny - 1, toward.y >= 0.0);
        let _ = writeln!(
            out,
            r#"<g id="surface" stroke-width="0.7" stroke-linejoin="round">"#
        );
        let mut run_colour: Option<[u8; 3]> = None;
        let mut run = String::new();
        for &j in &rows {
            for &i in &columns {
                let corners = [
                    self.node(i, j),
                    self.node(i + 1, j),
                    self.node(i + 1, j + 1),
                    self.node(i, j + 1),
                ];
                let lit = face_colour(&corners, projection, colour, light);
                if run_colour != Some(lit) {
                    flush(out, &mut run, run_colour);
                    run_colour = Some(lit);
                }
                for (k, corner) in corners.iter().enumerate() {
                    let (x, y) = projection.px(*corner);
                    let _ = write!(run, "{}{x:.1},{y:.1}", if k == 0 { "M" } else { "L" });
                }
                run.push('Z');
            }
        }
        flush(out, &mut run, run_colour);
        let _ = writeln!(out, "</g>");
    }
}

/// The colour of the cell with `corners`: `colour` of its mean height, times
/// 0.35 + 0.65 |n · light| (two-sided Lambert, n the normal in box coordinates), quantised.
fn face_colour(
    corners: &[DVec3; 4],
    projection: &Projection,
    colour: &dyn Fn(f64) -> [u8; 3],
    light: DVec3,
) -> [u8; 3] {
    let mean = corners.iter().map(|c| c.z).sum::<f64>() / 4.0;
    let boxed = corners.map(|c| projection.scale.to_box(c));
    let normal = (boxed[2] - boxed[0])
        .cross(boxed[3] - boxed[1])
        .try_normalize()
        .unwrap_or(DVec3::Z);
    let shade = 0.35 + 0.65 * normal.dot(light).abs();
    colour(mean).map(|c| {
        let lit = (f64::from(c) * shade).round() as u32;
        ((lit + 2) / 4 * 4).min(255) as u8
    })
}

/// Viridis on `scale`: the colour of a height on the heat scale.
pub fn heat_colour(scale: &HeatScale) -> impl Fn(f64) -> [u8; 3] + '_ {
    move |value| viridis(scale.position(value))
}

/// `0..count`, ascending when `ascending`, else descending.
fn ordered(count: usize, ascending: bool) -> Vec<usize> {
    if ascending {
        (0..count).collect()
    } else {
        (0..count).rev().collect()
    }
}

/// Writes the run of cells of `colour` as one path and empties it.
fn flush(out: &mut String, run: &mut String, colour: Option<[u8; 3]>) {
    if let (Some([r, g, b]), false) = (colour, run.is_empty()) {
        let hex = format!("#{r:02x}{g:02x}{b:02x}");
        let _ = writeln!(out, r#"<path d="{run}" fill="{hex}" stroke="{hex}"/>"#);
    }
    run.clear();
}

/// The highest value on the border of `grid`.
fn rim(grid: &Grid) -> f64 {
    let (nx, ny) = (grid.nx, grid.ny);
    let along_x = (0..nx).flat_map(|i| [grid.value(i, 0), grid.value(i, ny - 1)]);
    let along_y = (0..ny).flat_map(|j| [grid.value(0, j), grid.value(nx - 1, j)]);
    along_x
        .chain(along_y)
        .filter(|v| v.is_finite())
        .fold(f64::NEG_INFINITY, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::{BoxScale, Camera};
    use apf_core::Scene;

    fn projection(mesh: &Mesh, camera: Camera) -> Projection {
        let region = mesh.heights.region;
        let scale = BoxScale::new(region.min, region.max, mesh.low, mesh.top, 0.5);
        let corners: Vec<DVec3> = [region.min.x, region.max.x]
            .into_iter()
            .flat_map(|x| {
                [region.min.y, region.max.y]
                    .into_iter()
                    .flat_map(move |y| [mesh.low, mesh.top].map(|z| DVec3::new(x, y, z)))
            })
            .collect();
        Projection::fit(camera, scale, &corners, 0.0, 0.0, DVec2::new(800.0, 600.0))
    }

    #[test]
    fn the_rim_clips_the_peaks_and_keeps_the_bowl() {
        // A tall obstacle in the paper's scene: its peak rises above the rim and is cut there.
        let mut scene = Scene::paper_default();
        scene.obstacles[0].beta = 20.0;
        let field = Field::new(&scene).expect("valid");
        let region = scene.default_region();
        let mesh = Mesh::sample(&field, region, SurfaceClip::Rim).expect("mesh");
        let clip = mesh.clipped_at.expect("the peak is clipped");
        assert!(clip < 20.0 && clip > 1.0, "{clip}");
        assert_eq!(mesh.top, clip);
        assert!(mesh.heights.values.iter().all(|v| *v <= clip));
        // The goal's bowl is whole: near the goal the height is U_t itself.
        let goal = scene.goal.position;
        assert!((mesh.height_at(goal) - field.value(goal)).abs() < 1e-2);
        // Unclipped, the top is the peak; a clip below the lowest value is refused by field.
        let whole = Mesh::sample(&field, region, SurfaceClip::None).expect("mesh");
        assert_eq!(whole.clipped_at, None);
        assert!(whole.top > 19.0);
        let error = Mesh::sample(&field, region, SurfaceClip::At(-1.0)).expect_err("too low");
        assert!(
            error
                .to_string()
                .starts_with("clip: must be a number above")
        );
        assert!(Mesh::sample(&field, region, SurfaceClip::At(f64::NAN)).is_err());
    }

    #[test]
    fn the_far_cells_come_first_and_a_hidden_point_is_hidden() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let mesh = Mesh::sample(&field, scene.default_region(), SurfaceClip::Rim).expect("mesh");
        // MATLAB's default view, from (−x, −y) above.
        let camera = Camera::new(-37.5, 30.0).expect("valid");
        let projection = projection(&mesh, camera);
        let scale = HeatScale::for_grid(&mesh.heights, Default::default());
        let mut svg = String::new();
        mesh.write_faces(
            &mut svg,
            &projection,
            &heat_colour(&scale),
            camera.toward_viewer(),
        );
        // The first cell drawn is the farthest, the last the nearest.
        let first_point = |path: &str| -> (f64, f64) {
            let d = path.split("d=\"M").nth(1).expect("a path");
            let (x, rest) = d.split_once(',').expect("x");
            let y = rest.split('L').next().expect("y");
            (x.parse().expect("x"), y.parse().expect("y"))
        };
        let paths: Vec<&str> = svg.lines().filter(|l| l.starts_with("<path")).collect();
        let (first, last) = (paths[0], paths[paths.len() - 1]);
        // Seen from MATLAB's default view (from −x, −y, above), the far corner (x max, y max) is
        // drawn first and lies higher on the page than the near corner (x min, y min), drawn last.
        let region = mesh.heights.region;
        let far = projection.px(DVec3::new(region.max.x, region.max.y, mesh.low));
        let near = projection.px(DVec3::new(region.min.x, region.min.y, mesh.low));
        assert!(far.1 < near.1);
        let (f, l) = (first_point(first), first_point(last));
        assert!(f.1 < l.1, "first {f:?} last {l:?}");
        let depth = |p: DVec3| projection.depth(p);
        assert!(
            depth(DVec3::new(region.max.x, region.max.y, 0.0))
                < depth(DVec3::new(region.min.x, region.min.y, 0.0))
        );
        // The goal, at the bottom of the bowl, is seen from above; a point just under the
        // surface is not, when the surface between it and the viewer is higher.
        let goal = scene.goal.position;
        let on_goal = DVec3::new(goal.x, goal.y, mesh.height_at(goal));
        assert!(mesh.visible(&projection, on_goal));
        let top_view = self::projection(&mesh, Camera::new(0.0, 90.0).expect("valid"));
        assert!(mesh.visible(&top_view, on_goal));
        let low = Camera::new(-37.5, 2.0).expect("valid");
        let grazing = self::projection(&mesh, low);
        let below = DVec3::new(goal.x, goal.y, mesh.low - 0.5);
        assert!(!mesh.visible(&grazing, below));
    }
}
