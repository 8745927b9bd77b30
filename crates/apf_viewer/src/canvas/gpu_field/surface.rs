//! The 3D pass: the surface of U_t as a mesh whose heights the vertex shader evaluates
//! (`surface.wgsl`), with the isolines on it, and the floor as one quad whose pixels evaluate
//! the field (it is flat: a mesh would only add triangles), rendered in the callback's
//! prepare step into an `Offscreen` target with its own depth buffer at the canvas's size in
//! pixels, then drawn into egui's pass.

use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;
use glam::{Mat4, Vec3};

use super::offscreen::{ColorAttachment, DEPTH_FORMAT, Offscreen, begin_pass, pixel_size};
use super::{
    FieldPicture, InstallOptions, Shared, float_texture_entry, framebuffer_color, pipeline,
    shader_source, write_floats,
};

/// The mesh's nodes per side.
pub const MESH_NODES: u32 = 256;

/// Where the camera is and how the surface's heights are scaled: what the overlays need to put
/// a marker where the surface shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceCamera {
    /// World (relative to the region's centre, metres, height up) to clip space.
    pub view_projection: Mat4,
    /// The region's corner relative to its centre, and its size, in metres.
    pub grid: [f32; 4],
    /// U_t at height 0, U_t where the surface is clipped, metres of height per unit of U_t,
    /// the floor's height.
    pub height: [f32; 4],
    /// Where the camera stands, in the same coordinates.
    pub eye: Vec3,
}

impl SurfaceCamera {
    /// The height of the surface where U_t is `u`.
    pub fn height_of(&self, u: f64) -> f32 {
        let [low, top, scale, _] = self.height;
        ((u as f32).min(top) - low) * scale
    }

    /// The height of the clipped surface's top, where U_t reaches the clip height.
    pub fn highest(&self) -> f32 {
        let [low, top, scale, _] = self.height;
        ((top - low) * scale).max(0.0)
    }

    /// Where the world point (relative to the region's centre) appears in `rect`, or `None`
    /// behind the camera.
    pub fn project(&self, rect: egui::Rect, point: Vec3) -> Option<egui::Pos2> {
        let clip = self.view_projection * point.extend(1.0);
        if clip.w <= 1e-6 {
            return None;
        }
        let ndc = clip.truncate() / clip.w;
        Some(egui::pos2(
            rect.left() + 0.5 * (ndc.x + 1.0) * rect.width(),
            rect.top() + 0.5 * (1.0 - ndc.y) * rect.height(),
        ))
    }

    /// The point of the surface under `pos` in `rect` (relative to the region's centre, with
    /// its height), given the surface's height at each point of the ground: the first place
    /// where the ray through `pos` crosses the surface (from above, or from below where the
    /// underside shows: nothing is culled), or `None` where the ray misses it or `rect` is
    /// empty.
    pub fn pick(
        &self,
        rect: egui::Rect,
        pos: egui::Pos2,
        surface_height: impl Fn(f32, f32) -> f32,
    ) -> Option<Vec3> {
        if !(rect.width() > 0.0 && rect.height() > 0.0) {
            return None;
        }
        let ndc_x = 2.0 * (pos.x - rect.left()) / rect.width() - 1.0;
        let ndc_y = 1.0 - 2.0 * (pos.y - rect.top()) / rect.height();
        let inverse = self.view_projection.inverse();
        let unproject = |depth: f32| {
            let p = inverse * glam::Vec4::new(ndc_x, ndc_y, depth, 1.0);
            (p.w.abs() > 1e-12).then(|| p.truncate() / p.w)
        };
        let (near, far) = (unproject(0.0)?, unproject(1.0)?);
        let direction = far - near;
        // Where the ray is over the region, between the floor and the clip height.
        let [x0, y0, w, h] = self.grid;
        let floor = self.height[3];
        let highest = self.highest();
        let (t0, t1) = slab(
            near,
            direction,
            Vec3::new(x0, y0, floor),
            Vec3::new(x0 + w, y0 + h, highest + 1e-3 * w.max(h)),
        )?;
        let point = |t: f32| near + direction * t;
        let above = |t: f32| {
            let p = point(t);
            p.z - surface_height(p.x, p.y)
        };
        let (mut before, mut was_above) = (t0, above(t0) > 0.0);
        for k in 1..=PICK_STEPS {
            let t = t0 + (t1 - t0) * k as f32 / PICK_STEPS as f32;
            let is_above = above(t) > 0.0;
            if was_above != is_above {
                let (mut a, mut b) = (before, t);
                for _ in 0..30 {
                    let mid = 0.5 * (a + b);
                    if (above(mid) > 0.0) == was_above {
                        a = mid;
                    } else {
                        b = mid;
                    }
                }
                return Some(point(0.5 * (a + b)));
            }
            (before, was_above) = (t, is_above);
        }
        None
    }

    fn uniforms(&self) -> Vec<f32> {
        let light = Vec3::new(-0.4, -0.5, 1.0).normalize();
        let mut out: Vec<f32> = self.view_projection.to_cols_array().to_vec();
        out.extend(self.grid);
        out.extend(self.height);
        out.extend([light.x, light.y, light.z, MESH_NODES as f32]);
        out
    }
}

/// The samples along a ray in [`SurfaceCamera::pick`], between where it enters and leaves the
/// box over the region from the floor to the clip height (at most about one per cell of the
/// mesh across the region's diagonal), then a bisection.
const PICK_STEPS: usize = 400;

/// The part `(t0, t1)` of `origin + t·direction`, t in 0..=1, inside the box from `low` to
/// `high`, or `None` if it misses the box.
fn slab(origin: Vec3, direction: Vec3, low: Vec3, high: Vec3) -> Option<(f32, f32)> {
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for axis in 0..3 {
        let (o, d) = (origin[axis], direction[axis]);
        if d.abs() < 1e-12 {
            if o < low[axis] || o > high[axis] {
                return None;
            }
            continue;
        }
        let (a, b) = ((low[axis] - o) / d, (high[axis] - o) / d);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
    }
    (t0 < t1).then_some((t0, t1))
}

/// The camera's vertical field of view, in degrees.
const FIELD_OF_VIEW_DEGREES: f32 = 30.0;

/// How far the camera is from the point it looks at, for a region `extent` metres across on a
/// canvas of `aspect`, `zoom` times closer than the framing distance.
fn framing_distance(extent: f32, aspect: f32, zoom: f64) -> f32 {
    let narrow = (FRAMING_ASPECT / aspect.max(0.1)).max(1.0);
    2.4 * extent * narrow / zoom as f32
}

/// The metres one point of `rect` spans at the point the camera looks at, for a region of
/// `size` metres seen at `zoom`: a pan's step, so that the ground follows the pointer.
pub fn metres_per_point(size: [f64; 2], zoom: f64, rect: egui::Rect) -> f64 {
    let extent = size[0].max(size[1]) as f32;
    let height = rect.height().max(1.0);
    let distance = framing_distance(extent, rect.width() / height, zoom);
    f64::from(2.0 * distance * (0.5 * FIELD_OF_VIEW_DEGREES.to_radians()).tan() / height)
}

/// The narrowest canvas (width over height) the framing distance shows the whole region on;
/// a narrower one, a phone held upright, moves the camera back in proportion, since the field
/// of view is vertical.
const FRAMING_ASPECT: f32 = 0.9;

/// The camera looking at a region of `size` metres from `azimuth` and `elevation` (degrees),
/// `zoom` times closer than the framing distance, at `target` (relative to the region's centre),
/// for a canvas of `aspect` (width over height); heights from `low` to `top` of U_t span about
/// half the region.
pub fn camera(
    size: [f64; 2],
    (azimuth, elevation, zoom): (f64, f64, f64),
    target: [f64; 2],
    aspect: f32,
    (low, top): (f64, f64),
) -> SurfaceCamera {
    let extent = size[0].max(size[1]) as f32;
    let scale = 0.45 * extent / ((top - low) as f32).max(1e-12);
    let look_at = Vec3::new(target[0] as f32, target[1] as f32, 0.15 * extent);
    let (az, el) = (
        (azimuth as f32).to_radians(),
        (elevation as f32).to_radians(),
    );
    let distance = framing_distance(extent, aspect, zoom);
    let eye = look_at + distance * Vec3::new(el.cos() * az.cos(), el.cos() * az.sin(), el.sin());
    let view = Mat4::look_at_rh(eye, look_at, Vec3::Z);
    let projection = Mat4::perspective_rh(
        FIELD_OF_VIEW_DEGREES.to_radians(),
        aspect.max(0.1),
        0.02 * distance,
        10.0 * distance,
    );
    let (w, h) = (size[0] as f32, size[1] as f32);
    SurfaceCamera {
        view_projection: projection * view,
        grid: [-0.5 * w, -0.5 * h, w, h],
        height: [low as f32, top as f32, scale, -0.25 * extent],
        eye,
    }
}

/// The format of the heights target: U_t, ∂U_t/∂x, ∂U_t/∂y at full precision.
const HEIGHTS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;

/// Whether the device can render into a [`HEIGHTS_FORMAT`] target and read it back in a vertex
/// shader (WebGL2 needs `EXT_color_buffer_float` for the first).
fn can_cache_heights(render_state: &RenderState) -> bool {
    let usages = render_state
        .adapter
        .get_texture_format_features(HEIGHTS_FORMAT)
        .allowed_usages;
    usages.contains(wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING)
}

/// Whether the 3D pass installed on `render_state` ([`super::install`]) keeps its nodes'
/// heights in a texture (else each vertex evaluates the field).
pub fn caches_heights(render_state: &RenderState) -> bool {
    installed(render_state, |surface| surface.heights.is_some()).unwrap_or(false)
}

/// `read` of the 3D pass installed on `render_state`, or `None` before [`super::install`].
fn installed<T>(render_state: &RenderState, read: impl FnOnce(&SurfacePipeline) -> T) -> Option<T> {
    render_state
        .renderer
        .read()
        .callback_resources
        .get::<SurfacePipeline>()
        .map(read)
}

/// U_t and ∇U_t at the mesh's nodes in a float texture, a node per texel, written only when
/// the field or the region changes: orbiting the camera then evaluates no field, which a
/// software rasteriser's vertex stage pays at every node of every frame otherwise.
struct HeightCache {
    /// Writes the heights (`fs_heights`).
    pass: wgpu::RenderPipeline,
    /// The mesh whose vertices read them (`vs_surface_cached`).
    surface: wgpu::RenderPipeline,
    target: wgpu::TextureView,
    bind_group: wgpu::BindGroup,
    /// The field's and the camera's grid uniforms the texture holds the heights of.
    written_for: Option<(Vec<f32>, [f32; 4])>,
}

impl HeightCache {
    fn new(
        device: &wgpu::Device,
        (format, samples): (wgpu::TextureFormat, u32),
        layouts: [&wgpu::BindGroupLayout; 2],
    ) -> Self {
        let heights_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("apf surface heights"),
            entries: &[float_texture_entry(0, false)],
        });
        let target = device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some("apf surface heights"),
                size: wgpu::Extent3d {
                    width: MESH_NODES,
                    height: MESH_NODES,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: HEIGHTS_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            })
            .create_view(&wgpu::TextureViewDescriptor::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("apf surface heights"),
            layout: &heights_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(&target),
            }],
        });
        let pass = pipeline(
            device,
            "apf surface heights",
            shader_source(include_str!("surface.wgsl")),
            &layouts,
            ("vs_heights", "fs_heights"),
            (HEIGHTS_FORMAT, None),
            (None, 1),
        );
        let [field, camera] = layouts;
        let surface = surface_pipeline(
            device,
            (format, samples),
            &[field, camera, &heights_layout],
            ("vs_surface_cached", "fs_surface"),
        );
        Self {
            pass,
            surface,
            target,
            bind_group,
            written_for: None,
        }
    }

    /// Writes the heights of `key` (the field's and the grid's uniforms, already in the bound
    /// buffers) unless the texture holds them already.
    fn update(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
        bind_groups: [&wgpu::BindGroup; 2],
        key: (Vec<f32>, [f32; 4]),
    ) {
        if self.written_for.as_ref() == Some(&key) {
            return;
        }
        let mut pass = begin_pass(
            ColorAttachment::Single(&self.target),
            None,
            encoder,
            wgpu::Color::TRANSPARENT,
        );
        pass.set_pipeline(&self.pass);
        pass.set_bind_group(0, bind_groups[0], &[]);
        pass.set_bind_group(1, bind_groups[1], &[]);
        pass.draw(0..3, 0..1);
        drop(pass);
        self.written_for = Some(key);
    }
}

/// The 3D pass's wgpu objects, in egui_wgpu's callback resources.
pub(super) struct SurfacePipeline {
    surface: wgpu::RenderPipeline,
    floor: wgpu::RenderPipeline,
    /// The nodes' heights in a texture, where the device can render floats.
    heights: Option<HeightCache>,
    offscreen: Offscreen,
    field_uniforms: wgpu::Buffer,
    field_bind_group: wgpu::BindGroup,
    camera_uniforms: wgpu::Buffer,
    camera_bind_group: wgpu::BindGroup,
    indices: wgpu::Buffer,
    index_count: u32,
    srgb_target: bool,
}

impl SurfacePipeline {
    pub(super) fn new(
        render_state: &RenderState,
        shared: &Shared,
        options: InstallOptions,
    ) -> Self {
        let device = &render_state.device;
        let format = render_state.target_format;
        let samples = supported_samples(render_state, options.surface_samples);
        let camera_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("apf surface camera"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let camera_uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("apf surface camera"),
            size: 4 * (16 + 12),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let camera_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("apf surface camera"),
            layout: &camera_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: camera_uniforms.as_entire_binding(),
            }],
        });
        let layouts = [&shared.layout, &camera_layout];
        let targets = (format, samples);
        let surface = surface_pipeline(device, targets, &layouts, ("vs_surface", "fs_surface"));
        let floor = surface_pipeline(device, targets, &layouts, ("vs_floor", "fs_floor"));
        let heights = (options.cache_heights && can_cache_heights(render_state))
            .then(|| HeightCache::new(device, targets, layouts));
        let (field_uniforms, field_bind_group) =
            shared.field_binding(device, &shared.colormap_linear);
        let indices = mesh_indices();
        let index_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("apf surface mesh"),
            size: (indices.len() * 4) as u64,
            usage: wgpu::BufferUsages::INDEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        render_state.queue.write_buffer(&index_buffer, 0, &bytes);
        Self {
            surface,
            floor,
            heights,
            offscreen: Offscreen::new(device, format, true, samples),
            field_uniforms,
            field_bind_group,
            camera_uniforms,
            camera_bind_group,
            indices: index_buffer,
            index_count: indices.len() as u32,
            srgb_target: shared.srgb_target,
        }
    }
}

/// The indices of the mesh's triangles, two per cell, row by row.
fn mesh_indices() -> Vec<u32> {
    let n = MESH_NODES;
    let mut indices = Vec::with_capacity(((n - 1) * (n - 1) * 6) as usize);
    for j in 0..n - 1 {
        for i in 0..n - 1 {
            let a = j * n + i;
            let (b, c, d) = (a + 1, a + n, a + n + 1);
            indices.extend([a, b, d, a, d, c]);
        }
    }
    indices
}

/// A pipeline of `surface.wgsl` with the entry points `entries` (the surface's or the floor's),
/// depth-tested, into a target of `format` at `samples` per pixel.
fn surface_pipeline(
    device: &wgpu::Device,
    (format, samples): (wgpu::TextureFormat, u32),
    layouts: &[&wgpu::BindGroupLayout],
    entries: (&str, &str),
) -> wgpu::RenderPipeline {
    pipeline(
        device,
        "apf surface",
        shader_source(include_str!("surface.wgsl")),
        layouts,
        entries,
        (format, None),
        (Some(DEPTH_FORMAT), samples),
    )
}

/// The samples per pixel for `wanted`: 4 where at least 4 are wanted and the device renders
/// both the colour target and the depth buffer at 4, else 1. wgpu validates other counts
/// against the device's guaranteed ones (1 and 4) unless it has adapter-specific format
/// features, so no other count is offered.
fn supported_samples(render_state: &RenderState, wanted: u32) -> u32 {
    let renders = |format| {
        render_state
            .adapter
            .get_texture_format_features(format)
            .flags
            .sample_count_supported(4)
    };
    if wanted >= 4 && renders(render_state.target_format) && renders(DEPTH_FORMAT) {
        4
    } else {
        1
    }
}

/// The samples per pixel the 3D view was made with (see [`InstallOptions::surface_samples`]),
/// or `None` before [`super::install`].
pub fn samples(render_state: &RenderState) -> Option<u32> {
    installed(render_state, |surface| surface.offscreen.samples())
}

/// The paint callback of one frame's 3D pass.
struct SurfaceCallback {
    picture: FieldPicture,
    camera: SurfaceCamera,
    rect: egui::Rect,
    background: egui::Color32,
}

impl CallbackTrait for SurfaceCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(surface) = resources.get_mut::<SurfacePipeline>() else {
            return Vec::new();
        };
        let ppp = screen.pixels_per_point * self.picture.resolution;
        let size = pixel_size(self.rect, ppp);
        let floats = self.picture.uniforms(ppp, surface.srgb_target);
        write_floats(queue, &surface.field_uniforms, &floats);
        write_floats(queue, &surface.camera_uniforms, &self.camera.uniforms());
        if let Some(heights) = &mut surface.heights {
            let bind_groups = [&surface.field_bind_group, &surface.camera_bind_group];
            heights.update(encoder, bind_groups, (floats, self.camera.grid));
        }
        let [r, g, b, _] = framebuffer_color(self.background, surface.srgb_target);
        let target = surface.offscreen.target(device, size);
        let clear = wgpu::Color {
            r: f64::from(r),
            g: f64::from(g),
            b: f64::from(b),
            a: 1.0,
        };
        let mut pass = Offscreen::begin(target, encoder, clear);
        match &surface.heights {
            Some(heights) => {
                pass.set_pipeline(&heights.surface);
                pass.set_bind_group(2, &heights.bind_group, &[]);
            }
            None => pass.set_pipeline(&surface.surface),
        }
        pass.set_bind_group(0, &surface.field_bind_group, &[]);
        pass.set_bind_group(1, &surface.camera_bind_group, &[]);
        pass.set_index_buffer(surface.indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..surface.index_count, 0, 0..1);
        // The floor after the surface, so that the depth test skips the pixels it hides before
        // their shader evaluates the field.
        pass.set_pipeline(&surface.floor);
        pass.draw(0..6, 0..1);
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(surface) = resources.get::<SurfacePipeline>() {
            // The target was cleared to the opaque background.
            surface.offscreen.paint(pass, true);
        }
    }
}

/// Adds the 3D pass of `picture` (made about the region's centre) seen by `camera` over `rect`.
/// One 3D pass is drawn per frame (it has one offscreen target).
pub fn paint(
    painter: &egui::Painter,
    rect: egui::Rect,
    picture: FieldPicture,
    camera: SurfaceCamera,
    background: egui::Color32,
) {
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SurfaceCallback {
            picture,
            camera,
            rect,
            background,
        },
    ));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether the region's floor corners are all drawn across a canvas of `aspect` (between
    /// its left and right edges) at the default orbit (300°, 35°).
    fn floor_in_view(aspect: f32) -> bool {
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0 * aspect, 400.0));
        let camera = camera(
            [2.5, 1.6],
            (300.0, 35.0, 1.0),
            [0.0, 0.0],
            aspect,
            (0.0, 1.0),
        );
        let [x, y, w, h] = camera.grid;
        [(x, y), (x + w, y), (x, y + h), (x + w, y + h)]
            .into_iter()
            .all(|(cx, cy)| {
                let corner = Vec3::new(cx, cy, camera.height[3]);
                camera
                    .project(rect, corner)
                    .is_some_and(|p| rect.x_range().contains(p.x))
            })
    }

    #[test]
    fn a_pick_finds_the_point_of_the_surface_drawn_under_the_pointer() {
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(900.0, 600.0));
        // A bowl and a bump, clipped at U = 1.
        let u = |x: f32, y: f32| 0.3 * (x * x + y * y) + 0.8 * (-8.0 * (x * x + y * y)).exp();
        for (azimuth, elevation) in [(300.0, 35.0), (20.0, 60.0), (160.0, 15.0)] {
            let camera = camera(
                [2.5, 1.6],
                (azimuth, elevation, 1.0),
                [0.0, 0.0],
                1.5,
                (0.0, 1.0),
            );
            let height = |x: f32, y: f32| camera.height_of(f64::from(u(x, y)));
            for (x, y) in [(0.0, 0.0), (0.6, -0.3), (-1.0, 0.5), (0.2, 0.7)] {
                let on_surface = Vec3::new(x, y, height(x, y));
                let drawn = camera.project(rect, on_surface).expect("in front");
                let picked = camera.pick(rect, drawn, height).expect("on the surface");
                // The point seen there: this one, unless a nearer part of the surface hides it,
                // in which case the picked point is nearer and drawn at the same place.
                let back = camera.project(rect, picked).expect("in front");
                assert!(
                    back.distance(drawn) < 0.5,
                    "{azimuth} {elevation} {x} {y}: {back:?}"
                );
                assert!(
                    (picked.z - height(picked.x, picked.y)).abs() < 1e-3,
                    "on the surface: {picked:?}"
                );
                // And it is the nearest such point: no nearer than the camera sees.
                let depth = |p: Vec3| (camera.view_projection * p.extend(1.0)).w;
                assert!(
                    depth(picked) <= depth(on_surface) + 1e-4,
                    "{picked:?} {on_surface:?}"
                );
            }
            // Just behind the bump, seen from the default camera, the bump is what is drawn:
            // the pick is on the bump, nearer than the hidden point.
            if (azimuth, elevation) == (300.0, 35.0) {
                let (sin, cos) = 300f32.to_radians().sin_cos();
                let (x, y) = (-0.12 * cos, -0.12 * sin);
                let hidden = Vec3::new(x, y, height(x, y));
                let drawn = camera.project(rect, hidden).expect("in front");
                let picked = camera.pick(rect, drawn, height).expect("on the surface");
                let depth = |p: Vec3| (camera.view_projection * p.extend(1.0)).w;
                assert!(
                    depth(picked) < depth(hidden) - 0.01,
                    "{picked:?} {hidden:?}"
                );
                assert!(picked.truncate().length() < 0.12, "on the bump: {picked:?}");
            }
            // The top of the bump hides from no camera: it is the point picked.
            let top = Vec3::new(0.0, 0.0, height(0.0, 0.0));
            let drawn = camera.project(rect, top).expect("in front");
            let picked = camera.pick(rect, drawn, height).expect("on the surface");
            assert!(picked.distance(top) < 0.01, "{picked:?}");
            // Above the horizon there is no surface, and an empty canvas has none.
            assert_eq!(camera.pick(rect, egui::pos2(450.0, 1.0), height), None);
            let empty = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::Vec2::ZERO);
            assert_eq!(camera.pick(empty, egui::Pos2::ZERO, height), None);
        }
    }

    #[test]
    fn an_upright_phone_sees_the_whole_region() {
        // A phone held upright (390 × 790 points), a square canvas and a landscape one: the
        // region's floor fits across each (the field of view is vertical, so width is what a
        // narrow canvas lacks).
        for aspect in [0.49, 0.95, 1.4] {
            assert!(floor_in_view(aspect), "aspect {aspect}");
        }
    }
}
