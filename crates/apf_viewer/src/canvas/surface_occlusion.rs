//! Which of the 3D view's marks the surface hides. The marks are egui shapes drawn over the
//! picture, without its depth buffer, so each point of a mark is tested on the CPU: the ray from
//! it to the camera is marched over a coarse grid of U_t (the core's [`Grid`], sampled once per
//! field and region and kept between frames), and the point is hidden where the surface rises
//! above the ray, with the march by which `apf render --view 3d` cuts its lines
//! (`apf_figure::height_ray`).

use std::sync::Arc;

use apf_core::analysis::Grid;
use apf_core::scene::Region;
use apf_core::{DVec2, Field};
use apf_figure::height_ray::HeightRay;
use glam::Vec3;

use super::gpu_field::surface::SurfaceCamera;

/// The most nodes along each side of the grid.
const MAX_NODES: usize = 128;
/// The fewest nodes along each side; a field too costly for these is not tested (every mark
/// is drawn, as before the test existed).
const MIN_NODES: usize = 24;
/// What sampling the grid may cost, in Gaussian evaluations ([`Field::term_cost`] a node). It
/// is sampled on the UI thread, again in every frame of a drag, on top of the background jobs
/// (`derived::scene_outputs::WORK_PER_FRAME`, 0.8 M a frame): the paper's scene takes 128² × 2
/// (through the grid's factorised Gaussians, a fraction of a millisecond), the room of five
/// walls and an attractor 128² × 6, 64 polygons of 64 corners none.
const SAMPLING_BUDGET: usize = 300_000;

/// U_t on a coarse grid over the surface's region, for the marks' visibility.
pub struct Occluder {
    grid: Grid,
    /// The region's centre, the origin of the surface's coordinates.
    center: DVec2,
}

impl Occluder {
    /// The grid of `field` over `region`, with as many nodes as [`SAMPLING_BUDGET`] pays for,
    /// at most [`MAX_NODES`] a side; `None` when not even [`MIN_NODES`] are paid for.
    pub fn new(field: &Field, region: Region) -> Option<Self> {
        let cost = field.term_cost().max(1);
        let nodes = ((SAMPLING_BUDGET / cost) as f64).sqrt() as usize;
        if nodes < MIN_NODES {
            return None;
        }
        let nodes = nodes.min(MAX_NODES);
        Some(Self {
            grid: Grid::sample(field, region, nodes, nodes),
            center: region.center(),
        })
    }

    /// The occluder of `field` over `region` that an earlier frame sampled under `key` (a
    /// revision of the field), or a new one, kept for the next frames.
    pub fn cached(
        ctx: &egui::Context,
        key: impl std::hash::Hash + std::fmt::Debug,
        field: &Field,
        region: Region,
    ) -> Option<Arc<Self>> {
        let region_bits = [region.min, region.max].map(|p| [p.x.to_bits(), p.y.to_bits()]);
        let id = egui::Id::NULL.with(("apf_surface_occluder", key, region_bits));
        if let Some(kept) = ctx.data(|d| d.get_temp::<Option<Arc<Self>>>(id)) {
            return kept;
        }
        let occluder = Self::new(field, region).map(Arc::new);
        // One kept at a time: the last one sampled.
        ctx.data_mut(|d| {
            d.remove_by_type::<Option<Arc<Self>>>();
            d.insert_temp(id, occluder.clone());
        });
        occluder
    }

    /// The surface this grid gives under `camera`'s heights (its clip and vertical scale), for
    /// the frames drawn with it.
    pub fn under<'a>(&self, camera: &'a SurfaceCamera) -> OccludingSurface<'a> {
        let grid = &self.grid;
        let heights = (0..grid.ny)
            .flat_map(|j| (0..grid.nx).map(move |i| camera.height_of(grid.value(i, j))))
            .collect();
        let spacing = grid.spacing();
        let corner = grid.region.min - self.center;
        OccludingSurface {
            camera,
            heights,
            nodes: [grid.nx, grid.ny],
            corner: [corner.x as f32, corner.y as f32],
            spacing: [spacing.x as f32, spacing.y as f32],
        }
    }
}

/// The heights of an [`Occluder`]'s nodes under one camera, in the surface's coordinates.
pub struct OccludingSurface<'a> {
    camera: &'a SurfaceCamera,
    /// Row by row (y), each along x.
    heights: Vec<f32>,
    nodes: [usize; 2],
    /// The region's lower corner relative to its centre.
    corner: [f32; 2],
    spacing: [f32; 2],
}

impl OccludingSurface<'_> {
    /// The grid's smaller spacing, in metres: a line is tested at least this often, so that a
    /// long segment is cut where its middle passes behind the surface.
    pub fn cell(&self) -> f64 {
        f64::from(self.spacing[0].min(self.spacing[1]))
    }

    /// The height of the drawn surface over `(x, y)` (relative to the region's centre):
    /// bilinear between the nodes, clipped as the mesh is (a point outside the region is moved
    /// onto its border).
    fn height_at(&self, x: f32, y: f32) -> f32 {
        let [nx, ny] = self.nodes;
        let u = ((x - self.corner[0]) / self.spacing[0]).clamp(0.0, (nx - 1) as f32);
        let v = ((y - self.corner[1]) / self.spacing[1]).clamp(0.0, (ny - 1) as f32);
        let i = (u.floor() as usize).min(nx - 2);
        let j = (v.floor() as usize).min(ny - 2);
        let (s, t) = (u - i as f32, v - j as f32);
        let h = |i: usize, j: usize| self.heights[j * nx + i];
        let bottom = h(i, j) * (1.0 - s) + h(i + 1, j) * s;
        let top = h(i, j + 1) * (1.0 - s) + h(i + 1, j + 1) * s;
        bottom * (1.0 - t) + top * t
    }

    /// Whether `point` (in the surface's coordinates, on or just above the surface) is seen from
    /// the camera: the ray from it to the eye is marched a cell at a time over the region
    /// ([`HeightRay`], as the surface figure's), from one and a half cells away (so that a point
    /// does not hide itself on the coarse grid; a peak nearer than that hides nothing), and the
    /// point is hidden where the surface rises above the ray by more than a hundredth of the
    /// surface's height.
    pub fn visible(&self, point: Vec3) -> bool {
        let toward = (self.camera.eye - point).as_dvec3();
        let horizontal = toward.truncate().length();
        if horizontal < 1e-6 {
            return true;
        }
        let step = self.cell() / horizontal;
        let highest = f64::from(self.camera.highest());
        let tolerance = 0.01 * highest.max(1e-6);
        let [nx, ny] = self.nodes;
        let low = DVec2::new(f64::from(self.corner[0]), f64::from(self.corner[1]));
        let high = low
            + DVec2::new(
                f64::from(self.spacing[0]) * (nx - 1) as f64,
                f64::from(self.spacing[1]) * (ny - 1) as f64,
            );
        HeightRay {
            from: point.as_dvec3(),
            direction: toward,
            step,
            first: 1.5,
            until: 1.0 / step,
        }
        .is_clear(
            highest + tolerance,
            tolerance,
            |q| q.cmpge(low).all() && q.cmple(high).all(),
            |q| f64::from(self.height_at(q.x as f32, q.y as f32)),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::gpu_field::surface;

    /// Test 2's obstacle alone on a flat floor (σ tiny): a cone 1 tall at (1.25, 0).
    fn cone() -> (Field, Region) {
        let mut scene = apf_core::presets::preset("paper-test2")
            .expect("preset")
            .scene()
            .expect("valid");
        scene.goal.sigma = apf_core::scene::SIGMA_RANGE.0;
        let region = Region {
            min: DVec2::new(0.25, -1.0),
            max: DVec2::new(2.25, 1.0),
        };
        (Field::new(&scene).expect("field"), region)
    }

    #[test]
    fn a_peak_hides_the_floor_behind_it_and_not_the_floor_in_front() {
        let (field, region) = cone();
        let occluder = Occluder::new(&field, region).expect("cheap enough");
        // Level with the floor from −x (azimuth 180°), a little above it; unclipped.
        let camera = surface::camera([2.0, 2.0], (180.0, 4.0, 1.0), [0.0, 0.0], 1.0, (0.0, 1.0));
        // The region's centre is the cone's axis: the floor behind it (+x) is hidden, the
        // floor in front (−x) and beside it (±y) is seen, and so is the peak.
        let on_floor = |x: f32, y: f32| Vec3::new(x, y, 0.0);
        let surface = occluder.under(&camera);
        assert!(!surface.visible(on_floor(0.4, 0.0)), "behind");
        assert!(surface.visible(on_floor(-0.4, 0.0)), "in front");
        assert!(surface.visible(on_floor(0.4, 0.8)), "beside");
        let peak = Vec3::new(0.0, 0.0, camera.height_of(field.value(region.center())));
        assert!(surface.visible(peak), "the peak");
        // From straight above nothing is hidden.
        let above = surface::camera([2.0, 2.0], (180.0, 90.0, 1.0), [0.0, 0.0], 1.0, (0.0, 1.0));
        assert!(occluder.under(&above).visible(on_floor(0.4, 0.0)));
    }

    #[test]
    fn a_field_too_costly_to_sample_is_not_tested() {
        let (field, region) = cone();
        let cheap = Occluder::new(&field, region).expect("cheap");
        assert_eq!(cheap.grid.nx, MAX_NODES);
        let mut heavy = apf_core::presets::preset("paper-test2")
            .expect("preset")
            .scene()
            .expect("valid");
        // 64 polygons of 64 corners cost 64 · 33 Gaussians a node: 11 nodes a side, too few.
        let corners: Vec<DVec2> = (0..64)
            .map(|k| {
                let a = std::f64::consts::TAU * f64::from(k) / 64.0;
                DVec2::new(a.cos(), a.sin()) * 0.05
            })
            .collect();
        let template = heavy.obstacles[0].clone();
        heavy.obstacles = (0..64)
            .map(|k| {
                let mut obstacle = template.clone();
                let shift = DVec2::new(0.2 * f64::from(k % 8), 0.2 * f64::from(k / 8));
                obstacle.shape =
                    apf_core::Shape::Polygon(corners.iter().map(|c| *c + shift).collect());
                obstacle
            })
            .collect();
        let field = Field::new(&heavy).expect("field");
        assert_eq!(field.term_cost(), 64 * 33);
        assert!(Occluder::new(&field, region).is_none());
    }
}
