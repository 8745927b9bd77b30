//! Shapes tessellated once and drawn as the same mesh while what they were drawn for stays the
//! same (the data's revision, the view, the pixels per point): egui would re-tessellate every
//! feathered polyline of the streamlines and the paths in every frame otherwise.

use std::sync::Arc;

use egui::epaint::Tessellator;
use egui::{Mesh, Painter, Shape};

use crate::canvas::ViewTransform;

/// What a cached mesh was drawn for: the view and the pixels per point, and what the layer adds
/// (its data's revision, a length, a flag).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MeshKey(Vec<u64>);

impl MeshKey {
    /// The key of the view `t` at `pixels_per_point`.
    pub fn new(t: &ViewTransform, pixels_per_point: f32) -> Self {
        let r = t.rect;
        Self(vec![
            u64::from(r.min.x.to_bits()),
            u64::from(r.min.y.to_bits()),
            u64::from(r.max.x.to_bits()),
            u64::from(r.max.y.to_bits()),
            t.center.x.to_bits(),
            t.center.y.to_bits(),
            t.scale.to_bits(),
            u64::from(pixels_per_point.to_bits()),
        ])
    }

    /// The key with `value` added.
    pub fn with(mut self, value: u64) -> Self {
        self.0.push(value);
        self
    }
}

/// One layer's cached mesh.
#[derive(Default)]
pub struct MeshCache {
    key: Option<MeshKey>,
    mesh: Arc<Mesh>,
    tessellations: u64,
}

impl MeshCache {
    /// Paints the shapes `build` makes, tessellated anew only when `key` differs from the last.
    pub fn paint(&mut self, painter: &Painter, key: MeshKey, build: impl FnOnce() -> Vec<Shape>) {
        if self.key.as_ref() != Some(&key) {
            let ctx = painter.ctx();
            let options = ctx.tessellation_options(|o| *o);
            // Lines and filled polygons only: no text, no discs from the font atlas.
            let mut tessellator =
                Tessellator::new(ctx.pixels_per_point(), options, [1, 1], Vec::new());
            let mut mesh = Mesh::default();
            for shape in build() {
                tessellator.tessellate_shape(shape, &mut mesh);
            }
            self.mesh = Arc::new(mesh);
            self.key = Some(key);
            self.tessellations += 1;
        }
        painter.add(Shape::Mesh(self.mesh.clone()));
    }

    /// How many times it was tessellated.
    pub fn tessellations(&self) -> u64 {
        self.tessellations
    }
}

/// The canvas's cached meshes, one per layer that has one.
#[derive(Default)]
pub struct MeshCaches {
    /// The streamlines with their arrow heads.
    pub streamlines: MeshCache,
    /// The path of the run shown.
    pub path: MeshCache,
    /// The holonomic point's path.
    pub holonomic: MeshCache,
    /// The walls' and polygons' bodies and active regions, and the moving obstacles' paths.
    pub obstacles: MeshCache,
}
