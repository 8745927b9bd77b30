//! U_t drawn on the GPU, from the same uniforms in two passes:
//! - [`plane`]: the 2D canvas's heatmap and isolines, behind an `egui_wgpu` paint callback whose
//!   fragment shader evaluates every term of the field per pixel, maps U_t through the scene's
//!   heat scale and the colour map of the CPU path, and draws the isolines at the core's levels
//!   with a constant width in pixels (crisp at any zoom, no CPU per pixel);
//! - [`surface`]: the 3D surface of U_t, a mesh whose heights the vertex shader evaluates,
//!   rendered into an offscreen target with its own depth buffer and drawn into the canvas.
//!
//! The shaders share `common.wgsl` (the uniforms, U_t, ∇U_t, the heat scale, the isolines). The
//! resources are made once per wgpu device ([`install`]); where there is none (or the user chose
//! so) the canvas draws the CPU heatmap texture and isoline shapes instead, which also remain the
//! export's path, and the 3D view says it needs the GPU.
//!
//! Everything lives in one uniform buffer (WebGL2 has no storage buffers, and guarantees 16 KiB
//! of uniform block): the Gaussian terms (disc obstacles and attractors), and the walls and
//! polygons as [`ShapedTerm`] records over a shared list of segments. A scene whose walls and
//! polygons have more edges than [`MAX_SEGMENTS`] does not fit ([`check`]), and the viewer draws
//! it on the CPU path instead.

mod offscreen;
pub mod plane;
pub mod surface;

use apf_core::analysis::{HeatScale, HeatScaling};
use apf_core::{DVec2, Field, Shape};
use eframe::egui_wgpu::RenderState;
use eframe::wgpu;

/// The most Gaussian terms the shaders evaluate: every obstacle and attractor a valid scene
/// may have.
pub const MAX_TERMS: usize = apf_core::scene::MAX_OBSTACLES + apf_core::scene::MAX_ATTRACTORS;
/// The most isoline levels the shaders draw.
pub const MAX_LEVELS: usize = 64;
/// The most walls and polygons the shaders evaluate: every obstacle a valid scene may have.
pub const MAX_SHAPES: usize = apf_core::scene::MAX_OBSTACLES;
/// The most segments (a wall's one, a polygon's edges) the walls and polygons may have in all:
/// a few rooms of walls and polygons. A scene with more is drawn on the CPU path ([`check`]).
pub const MAX_SEGMENTS: usize = 256;

/// The field uniform buffer's size in floats: seven vectors, the terms, the levels, two vectors
/// per wall or polygon and the segments (see `common.wgsl`); 8,560 bytes.
const UNIFORM_FLOATS: usize = 4 * (7 + MAX_TERMS + MAX_LEVELS / 4 + 2 * MAX_SHAPES + MAX_SEGMENTS);
// WebGL2 guarantees uniform blocks of 16 KiB.
const _: () = assert!(UNIFORM_FLOATS * 4 <= 16 * 1024);

/// Why the GPU passes cannot draw a field: its walls and polygons have more segments than the
/// uniform buffer holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TooManySegments {
    /// The segments the walls and polygons have in all (each wall one, each polygon its edges).
    pub segments: usize,
}

impl std::fmt::Display for TooManySegments {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the walls and polygons have {} edges in all, more than the {MAX_SEGMENTS} the GPU \
             field pass holds",
            self.segments
        )
    }
}

/// Whether the GPU passes can draw `field` exactly: its walls' and polygons' segments fit in
/// [`MAX_SEGMENTS`] (the Gaussian terms and the walls and polygons always fit their caps, which
/// are a valid scene's own).
pub fn check(field: &Field) -> Result<(), TooManySegments> {
    let segments: usize = field
        .shaped_obstacles()
        .map(|(o, _)| segment_count(&o.shape))
        .sum();
    if segments > MAX_SEGMENTS {
        Err(TooManySegments { segments })
    } else {
        Ok(())
    }
}

/// The segments a core is made of on the GPU: none for a disc (a Gaussian term), one for a
/// wall, one per edge for a polygon.
fn segment_count(shape: &Shape) -> usize {
    match shape {
        Shape::Disc(_) => 0,
        Shape::Wall(_) => 1,
        Shape::Polygon(vertices) => vertices.len(),
    }
}

/// The source of a shader that uses the common part, after the caps it is written for.
fn shader_source(own: &'static str) -> String {
    format!(
        "const MAX_TERMS: u32 = {MAX_TERMS}u;\n\
         const MAX_LEVEL_VEC4: u32 = {}u;\n\
         const MAX_SHAPES: u32 = {MAX_SHAPES}u;\n\
         const MAX_SHAPE_VEC4: u32 = {}u;\n\
         const MAX_SEGMENTS: u32 = {MAX_SEGMENTS}u;\n\
         {}\n{own}",
        MAX_LEVELS / 4,
        2 * MAX_SHAPES,
        include_str!("common.wgsl")
    )
}

/// How [`install_with`] makes the passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InstallOptions {
    /// Whether the 3D surface keeps its nodes' heights in a float texture, where the device can
    /// render one; otherwise (or where it cannot) every vertex evaluates the field every frame.
    pub cache_heights: bool,
    /// The samples per pixel of the 3D view (multisample anti-aliasing of the surface's edges):
    /// 4 by default, 1 on a software rasteriser, whose cost follows the samples it fills
    /// ([`InstallOptions::for_renderer`]). Any count from 4 up gives 4 where the device renders
    /// it, anything else 1: wgpu guarantees no other count.
    pub surface_samples: u32,
}

impl Default for InstallOptions {
    fn default() -> Self {
        Self {
            cache_heights: true,
            surface_samples: SURFACE_SAMPLES,
        }
    }
}

/// The 3D view's samples per pixel on a GPU.
pub const SURFACE_SAMPLES: u32 = 4;

impl InstallOptions {
    /// The options for a renderer: a software rasteriser draws the 3D view without
    /// multisampling.
    pub fn for_renderer(software: bool) -> Self {
        Self {
            surface_samples: if software { 1 } else { SURFACE_SAMPLES },
            ..Self::default()
        }
    }
}

/// Makes both passes' pipelines for the render state's device and target format, and stores
/// them where the paint callbacks find them. Call once per render state (eframe's at start-up,
/// a test's own).
pub fn install(render_state: &RenderState) {
    install_with(render_state, InstallOptions::default());
}

/// [`install`] with `options`.
pub fn install_with(render_state: &RenderState, options: InstallOptions) {
    let shared = Shared::new(render_state);
    let plane = plane::PlanePipeline::new(render_state, &shared);
    let surface = surface::SurfacePipeline::new(render_state, &shared, options);
    let mut renderer = render_state.renderer.write();
    renderer.callback_resources.insert(plane);
    renderer.callback_resources.insert(surface);
}

/// What both passes are made with: the field's bind group layout and the colour map, as linear
/// samples (for the surface's lighting) and as samples in the framebuffer's space (for the 2D
/// pass, which then writes them as they are: no conversion per pixel).
struct Shared {
    layout: wgpu::BindGroupLayout,
    colormap_linear: wgpu::TextureView,
    colormap_framebuffer: wgpu::TextureView,
    sampler: wgpu::Sampler,
    srgb_target: bool,
}

impl Shared {
    fn new(render_state: &RenderState) -> Self {
        let layout =
            render_state
                .device
                .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                    label: Some("apf field"),
                    entries: &[
                        wgpu::BindGroupLayoutEntry {
                            binding: 0,
                            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                            ty: wgpu::BindingType::Buffer {
                                ty: wgpu::BufferBindingType::Uniform,
                                has_dynamic_offset: false,
                                min_binding_size: None,
                            },
                            count: None,
                        },
                        texture_entry(1),
                        sampler_entry(2),
                    ],
                });
        let srgb_target = render_state.target_format.is_srgb();
        let view = |texture: wgpu::Texture| texture.create_view(&Default::default());
        let colormap_linear = view(colormap_texture(render_state, true));
        // An sRGB framebuffer takes linear colour; any other one takes the sRGB bytes as they are.
        let colormap_framebuffer = if srgb_target {
            colormap_linear.clone()
        } else {
            view(colormap_texture(render_state, false))
        };
        Self {
            layout,
            colormap_linear,
            colormap_framebuffer,
            sampler: linear_sampler(&render_state.device),
            srgb_target,
        }
    }

    /// A field uniform buffer and its bind group with the colour map `colormap` (each pass has
    /// its own, so that both can be drawn in one frame with different centres).
    fn field_binding(
        &self,
        device: &wgpu::Device,
        colormap: &wgpu::TextureView,
    ) -> (wgpu::Buffer, wgpu::BindGroup) {
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("apf field"),
            size: (UNIFORM_FLOATS * 4) as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("apf field"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: uniforms.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(colormap),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        (uniforms, bind_group)
    }
}

/// A full-screen-style pass's pipeline: no vertex buffers, `vs` and `fs` entry points of the
/// WGSL `source`, drawing into `format` with `blend`, with a depth test when `depth` is given,
/// at `samples` per pixel (those of the pass's attachments). The one place the passes'
/// pipelines are described.
fn pipeline(
    device: &wgpu::Device,
    label: &str,
    source: String,
    layouts: &[&wgpu::BindGroupLayout],
    (vs, fs): (&str, &str),
    (format, blend): (wgpu::TextureFormat, Option<wgpu::BlendState>),
    (depth, samples): (Option<wgpu::TextureFormat>, u32),
) -> wgpu::RenderPipeline {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let layouts: Vec<Option<&wgpu::BindGroupLayout>> = layouts.iter().copied().map(Some).collect();
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &layouts,
        immediate_size: 0,
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some(vs),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: depth.map(|format| wgpu::DepthStencilState {
            format,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: samples,
            ..wgpu::MultisampleState::default()
        },
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some(fs),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A filterable 2D float texture at `binding`, for both stages.
fn texture_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    float_texture_entry(binding, true)
}

/// A 2D float texture at `binding`, for both stages, filterable or not (a 32-bit float one is
/// not: it is read with `textureLoad`).
fn float_texture_entry(binding: u32, filterable: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

/// A fragment-visible filtering sampler at `binding`.
fn sampler_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
        count: None,
    }
}

fn linear_sampler(device: &wgpu::Device) -> wgpu::Sampler {
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("apf field"),
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    })
}

/// Writes `floats` into `buffer`, little-endian as the GPU reads them.
fn write_floats(queue: &wgpu::Queue, buffer: &wgpu::Buffer, floats: &[f32]) {
    let bytes: Vec<u8> = floats.iter().flat_map(|f| f.to_le_bytes()).collect();
    queue.write_buffer(buffer, 0, &bytes);
}

/// The colour map as a 256 × 1 texture of the CPU path's viridis at the texel centres: an sRGB
/// texture (sampled as linear colour) if `srgb`, else the same bytes sampled as they are.
fn colormap_texture(render_state: &RenderState, srgb: bool) -> wgpu::Texture {
    const TEXELS: u32 = 256;
    let size = wgpu::Extent3d {
        width: TEXELS,
        height: 1,
        depth_or_array_layers: 1,
    };
    let texture = render_state
        .device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("apf field colour map"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: if srgb {
                wgpu::TextureFormat::Rgba8UnormSrgb
            } else {
                wgpu::TextureFormat::Rgba8Unorm
            },
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
    let texels: Vec<u8> = (0..TEXELS)
        .flat_map(|k| {
            let c = crate::canvas::viridis((f64::from(k) + 0.5) / f64::from(TEXELS));
            [c.r(), c.g(), c.b(), 255]
        })
        .collect();
    render_state.queue.write_texture(
        wgpu::TexelCopyTextureInfo {
            texture: &texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        &texels,
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(4 * TEXELS),
            rows_per_image: Some(1),
        },
        size,
    );
    texture
}

/// What a pass draws of the field, in metres relative to a centre of its choice (the 2D view's
/// centre, the region's for the surface), so that f32 keeps its precision at any zoom.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldPicture {
    /// The canvas's centre, in points (the 2D pass maps pixels to metres about it).
    pub center_points: egui::Pos2,
    /// Points per metre (the 2D pass scales by the pixels per point).
    pub points_per_metre: f32,
    /// The goal relative to the centre, and σ.
    pub goal: [f32; 3],
    /// Each Gaussian term: its centre relative to the centre, its amplitude, its γ.
    pub terms: Vec<[f32; 4]>,
    /// Each wall and polygon, in scene order (at most [`MAX_SHAPES`]).
    pub shapes: Vec<ShapedTerm>,
    /// The walls' and polygons' segments, each its two ends relative to the centre (a.x, a.y,
    /// b.x, b.y): a wall's one, a polygon's edges from vertex k to k + 1 (at most
    /// [`MAX_SEGMENTS`]).
    pub segments: Vec<[f32; 4]>,
    /// The heat scale.
    pub heat: HeatScale,
    /// The isoline levels, sorted (at most [`MAX_LEVELS`]).
    pub levels: Vec<f32>,
    /// The isolines' width, in points.
    pub line_width: f32,
    /// The isolines' colour.
    pub line_color: egui::Color32,
    /// Whether to draw the heatmap.
    pub heatmap: bool,
    /// Whether to draw the isolines.
    pub isolines: bool,
    /// The fraction of the framebuffer's resolution the 2D pass renders at (1, or less on a
    /// software rasteriser, whose cost follows the pixels).
    pub resolution: f32,
}

impl FieldPicture {
    /// The picture of `field` about the world point `center`, with the heat scale and levels
    /// given; `center_points` and `points_per_metre` place it on a 2D canvas. A field that
    /// fails [`check`] loses the walls and polygons past the caps: draw it on the CPU path.
    pub fn new(field: &Field, center: DVec2, heat: HeatScale, levels: &[f64]) -> Self {
        let relative = |p: DVec2| {
            let d = p - center;
            [d.x as f32, d.y as f32]
        };
        let mut shapes = Vec::new();
        let mut segments: Vec<[f32; 4]> = Vec::new();
        for (obstacle, cutoff) in field.shaped_obstacles().take(MAX_SHAPES) {
            let first_segment = segments.len();
            let ends: Vec<[DVec2; 2]> = match &obstacle.shape {
                Shape::Disc(_) => continue,
                Shape::Wall(ends) => vec![*ends],
                Shape::Polygon(vertices) => (0..vertices.len())
                    .map(|k| [vertices[k], vertices[(k + 1) % vertices.len()]])
                    .collect(),
            };
            if first_segment + ends.len() > MAX_SEGMENTS {
                break;
            }
            segments.extend(ends.iter().map(|[a, b]| {
                let ([ax, ay], [bx, by]) = (relative(*a), relative(*b));
                [ax, ay, bx, by]
            }));
            shapes.push(ShapedTerm {
                first_segment,
                segment_count: ends.len(),
                polygon: matches!(obstacle.shape, Shape::Polygon(_)),
                amplitude: obstacle.gaussian.amplitude as f32,
                gamma: obstacle.gaussian.gamma as f32,
                center: relative(obstacle.gaussian.center),
                cutoff: cutoff as f32,
            });
        }
        let terms = field
            .gaussians()
            .take(MAX_TERMS)
            .map(|g| {
                let [x, y] = relative(g.center);
                [x, y, g.amplitude as f32, g.gamma as f32]
            })
            .collect();
        let [gx, gy] = relative(field.goal());
        let mut levels: Vec<f32> = levels.iter().map(|&l| l as f32).collect();
        levels.sort_by(f32::total_cmp);
        levels.truncate(MAX_LEVELS);
        let isoline = apf_figure::style::Symbol::Isoline.style();
        Self {
            center_points: egui::Pos2::ZERO,
            points_per_metre: 1.0,
            goal: [gx, gy, field.sigma() as f32],
            terms,
            shapes,
            segments,
            heat,
            levels,
            line_width: isoline.width,
            line_color: crate::canvas::style::color(isoline.stroke_over(true)),
            heatmap: true,
            isolines: true,
            resolution: 1.0,
        }
    }

    /// The uniform buffer's contents for a framebuffer of `pixels_per_point` (see
    /// `common.wgsl`).
    fn uniforms(&self, pixels_per_point: f32, srgb_target: bool) -> Vec<f32> {
        let mut out = Vec::with_capacity(UNIFORM_FLOATS);
        out.extend([
            self.center_points.x * pixels_per_point,
            self.center_points.y * pixels_per_point,
            self.points_per_metre * pixels_per_point,
            pixels_per_point,
        ]);
        out.extend([
            self.goal[0],
            self.goal[1],
            self.goal[2],
            self.terms.len() as f32,
        ]);
        let scaling = match self.heat.scaling {
            HeatScaling::Clamped => 0.0,
            HeatScaling::Log => 1.0,
        };
        out.extend([
            self.heat.low as f32,
            self.heat.high as f32,
            self.heat.knee as f32,
            scaling,
        ]);
        out.extend([
            self.levels.len() as f32,
            // At least one pixel of the target, so that a lower resolution keeps its lines.
            (self.line_width * pixels_per_point).max(1.0),
            f32::from(u8::from(self.heatmap)),
            f32::from(u8::from(self.isolines)),
        ]);
        out.extend(framebuffer_color(self.line_color, srgb_target));
        out.extend([
            f32::from(u8::from(srgb_target)),
            heat_normaliser(&self.heat),
            0.0,
            0.0,
        ]);
        out.extend([
            self.shapes.len() as f32,
            self.segments.len() as f32,
            0.0,
            0.0,
        ]);
        for k in 0..MAX_TERMS {
            out.extend(self.terms.get(k).copied().unwrap_or([0.0; 4]));
        }
        for k in 0..MAX_LEVELS {
            out.push(self.levels.get(k).copied().unwrap_or(0.0));
        }
        for k in 0..MAX_SHAPES {
            out.extend(self.shapes.get(k).map_or([0.0; 8], ShapedTerm::uniforms));
        }
        for k in 0..MAX_SEGMENTS {
            out.extend(self.segments.get(k).copied().unwrap_or([0.0; 4]));
        }
        debug_assert_eq!(out.len(), UNIFORM_FLOATS);
        out
    }
}

/// What the shaders multiply a value's distance along the heat scale by to get its position in
/// [0, 1] (see [`HeatScale::position`]): 1 / log(1 + (high − low) / knee) for the log scale,
/// 1 / (high − low) for the clamped one; 0 for an empty or invalid range (every value at 0).
fn heat_normaliser(heat: &HeatScale) -> f32 {
    let span = match heat.scaling {
        HeatScaling::Clamped => heat.high - heat.low,
        HeatScaling::Log => ((heat.high - heat.low) / heat.knee).ln_1p(),
    };
    if span > 0.0 && span.is_finite() {
        (1.0 / span) as f32
    } else {
        0.0
    }
}

/// A wall or a polygon as the shaders evaluate it: β e^{−γ d²/2} with d the distance to its
/// segments (0 inside a polygon, by the even–odd rule over its edges), as
/// [`apf_core::field::ObstacleTerm`] does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapedTerm {
    /// Its first segment in [`FieldPicture::segments`].
    pub first_segment: usize,
    /// How many segments it has: 1 for a wall, the vertices of a polygon.
    pub segment_count: usize,
    /// Whether it is a filled polygon (else a wall).
    pub polygon: bool,
    /// β.
    pub amplitude: f32,
    /// γ.
    pub gamma: f32,
    /// The centre of the core's bounding circle, relative to the picture's centre.
    pub center: [f32; 2],
    /// The distance from `center` beyond which the core leaves it out of U_t
    /// ([`Field::shaped_obstacles`]).
    pub cutoff: f32,
}

impl ShapedTerm {
    /// Its two uniform vectors (see `common.wgsl`).
    fn uniforms(&self) -> [f32; 8] {
        [
            self.first_segment as f32,
            self.segment_count as f32,
            self.amplitude,
            self.gamma,
            self.center[0],
            self.center[1],
            self.cutoff,
            f32::from(u8::from(self.polygon)),
        ]
    }
}

/// A straight-alpha colour in the framebuffer's space: linear for an sRGB framebuffer (the
/// hardware encodes it), gamma-encoded otherwise, as egui's own shader writes its colours.
fn framebuffer_color(color: egui::Color32, srgb_target: bool) -> [f32; 4] {
    let [r, g, b, a] = color.to_srgba_unmultiplied();
    let channel = |c: u8| {
        if srgb_target {
            egui::ecolor::linear_f32_from_gamma_u8(c)
        } else {
            f32::from(c) / 255.0
        }
    };
    [channel(r), channel(g), channel(b), f32::from(a) / 255.0]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The uniforms' vector index of a part of `common.wgsl`'s `Field`.
    const SHAPED: usize = 6;
    const SHAPES: usize = 7 + MAX_TERMS + MAX_LEVELS / 4;
    const SEGMENTS: usize = SHAPES + 2 * MAX_SHAPES;

    fn vector(floats: &[f32], index: usize) -> [f32; 4] {
        [0, 1, 2, 3].map(|k| floats[4 * index + k])
    }

    /// The shaders' position of `u` on the heat scale, as `common.wgsl`'s `heat_position`
    /// computes it from the uniforms.
    fn shader_position(heat: &HeatScale, u: f64) -> f64 {
        let normaliser = f64::from(heat_normaliser(heat));
        let t = match heat.scaling {
            HeatScaling::Clamped => (u - heat.low) * normaliser,
            HeatScaling::Log => ((u - heat.low).max(0.0) / heat.knee).ln_1p() * normaliser,
        };
        t.clamp(0.0, 1.0)
    }

    #[test]
    fn the_heat_normaliser_gives_the_cpu_positions() {
        for scaling in [HeatScaling::Clamped, HeatScaling::Log] {
            let heat = HeatScale {
                scaling,
                low: -0.3,
                high: 6.5,
                knee: 0.25,
            };
            for k in 0..=40 {
                let u = -1.0 + 0.2 * f64::from(k);
                let (gpu, cpu) = (shader_position(&heat, u), heat.position(u));
                assert!(
                    (gpu - cpu).abs() < 1e-6,
                    "{scaling:?} at {u}: {gpu} against {cpu}"
                );
            }
        }
        let empty = HeatScale {
            scaling: HeatScaling::Clamped,
            low: 1.0,
            high: 1.0,
            knee: 1.0,
        };
        assert_eq!(
            heat_normaliser(&empty),
            0.0,
            "no division by zero in the shader"
        );
    }

    #[test]
    fn walls_and_polygons_are_packed_after_the_levels() {
        let scene = apf_core::Scene::from_json(
            r#"{"goal": {"position": [2.5, 0.0]},
                "obstacles": [
                    {"position": [1.25, 0.0]},
                    {"wall": [[0.5, 0.5], [1.0, 0.75]], "radius": 0.05, "beta": 1, "gamma": 60},
                    {"polygon": [[1.6, -0.7], [2.1, -0.7], [2.1, -0.55], [1.75, -0.55],
                                 [1.75, -0.1], [1.6, -0.1]], "beta": 0.5, "gamma": 40}]}"#,
        )
        .expect("valid scene");
        let field = Field::new(&scene).expect("valid field");
        let heat = HeatScale {
            scaling: HeatScaling::Clamped,
            low: 0.0,
            high: 1.0,
            knee: 1.0,
        };
        let center = DVec2::new(1.0, 0.25);
        let floats = FieldPicture::new(&field, center, heat, &[0.5]).uniforms(1.0, true);
        assert_eq!(floats.len(), UNIFORM_FLOATS);
        // The disc is a Gaussian term, the wall and the polygon are not.
        assert_eq!(vector(&floats, 1)[3], 1.0);
        assert_eq!(vector(&floats, SHAPED), [2.0, 7.0, 0.0, 0.0]);
        // The wall: segment 0, one of them, β, γ; its reach about its bounding circle's centre.
        assert_eq!(vector(&floats, SHAPES), [0.0, 1.0, 1.0, 60.0]);
        let [cx, cy, cutoff, polygon] = vector(&floats, SHAPES + 1);
        assert!(
            (cx + 0.25).abs() < 1e-6 && (cy - 0.375).abs() < 1e-6,
            "{cx} {cy}"
        );
        assert!(cutoff > 0.5 && polygon == 0.0, "{cutoff} {polygon}");
        assert_eq!(vector(&floats, SHAPES + 2), [1.0, 6.0, 0.5, 40.0]);
        assert_eq!(vector(&floats, SHAPES + 3)[3], 1.0);
        // Segments are relative to the centre; the polygon's last edge closes it.
        assert_eq!(vector(&floats, SEGMENTS), [-0.5, 0.25, 0.0, 0.5]);
        let last = vector(&floats, SEGMENTS + 6);
        let expected = [0.6, -0.35, 0.6, -0.95];
        assert!(
            last.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-6),
            "{last:?}"
        );
        assert_eq!(vector(&floats, SEGMENTS + 7), [0.0; 4]);
        assert!(check(&field).is_ok());
    }
}
