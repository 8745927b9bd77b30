//! The heatmap and the isolines of U_t drawn on the GPU: a wgpu pipeline behind an `egui_wgpu`
//! paint callback whose fragment shader (`field.wgsl`) evaluates every term of the field per
//! pixel from a uniform buffer, maps U_t through the scene's heat scale and the colour map of
//! the CPU path, and draws the isolines at the core's levels with a constant width in pixels.
//! Nothing is sampled on the CPU per pixel, and the picture is crisp at any zoom.
//!
//! The resources are made once per wgpu device ([`install`]); where there is none (or the
//! user chose so) the canvas draws the CPU heatmap texture and isoline shapes instead, which
//! also remain the export's path.

use apf_core::analysis::{HeatScale, HeatScaling};
use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;

use crate::canvas::ViewTransform;

/// The most Gaussian terms the shader evaluates: every obstacle and attractor a valid scene
/// may have.
pub const MAX_TERMS: usize = apf_core::scene::MAX_OBSTACLES + apf_core::scene::MAX_ATTRACTORS;
/// The most isoline levels the shader draws.
pub const MAX_LEVELS: usize = 64;

/// The uniform buffer's size: six vectors, the terms and the levels (see `field.wgsl`).
const UNIFORM_FLOATS: usize = 4 * (6 + MAX_TERMS + MAX_LEVELS / 4);

/// The wgpu objects of the field pass, stored in egui_wgpu's callback resources.
struct FieldPipeline {
    pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    srgb_target: bool,
}

/// Makes the field pipeline for the render state's device and target format, and stores it
/// where the paint callbacks find it. Call once per render state (eframe's at start-up, a
/// test's own).
pub fn install(render_state: &RenderState) {
    let device = &render_state.device;
    let format = render_state.target_format;
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("apf field"),
        source: wgpu::ShaderSource::Wgsl(include_str!("field.wgsl").into()),
    });
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("apf field"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 2,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("apf field"),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("apf field"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    });
    let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("apf field"),
        size: (UNIFORM_FLOATS * 4) as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let colormap = colormap_texture(render_state);
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("apf field colour map"),
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("apf field"),
        layout: &layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(
                    &colormap.create_view(&wgpu::TextureViewDescriptor::default()),
                ),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: wgpu::BindingResource::Sampler(&sampler),
            },
        ],
    });
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(FieldPipeline {
            pipeline,
            uniforms,
            bind_group,
            srgb_target: format.is_srgb(),
        });
}

/// The colour map as a 256 × 1 sRGB texture: the CPU path's viridis at the texel centres.
fn colormap_texture(render_state: &RenderState) -> wgpu::Texture {
    const TEXELS: u32 = 256;
    let texture = render_state
        .device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("apf field colour map"),
            size: wgpu::Extent3d {
                width: TEXELS,
                height: 1,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8UnormSrgb,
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
        wgpu::Extent3d {
            width: TEXELS,
            height: 1,
            depth_or_array_layers: 1,
        },
    );
    texture
}

/// What one frame's field pass draws, in world units relative to the view's centre.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldPicture {
    /// The canvas's centre, in points.
    pub center_points: egui::Pos2,
    /// Points per metre (the callback scales by the pixels per point).
    pub points_per_metre: f32,
    /// The goal relative to the view's centre, and σ.
    pub goal: [f32; 3],
    /// Each Gaussian term: its centre relative to the view's centre, its amplitude, its γ.
    pub terms: Vec<[f32; 4]>,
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
}

impl FieldPicture {
    /// The picture of `field` in the view `t`, with the heat scale and levels given.
    pub fn new(
        field: &apf_core::Field,
        t: &ViewTransform,
        heat: HeatScale,
        levels: &[f64],
    ) -> Self {
        let center = t.center;
        let relative = |p: apf_core::DVec2| {
            let d = p - center;
            [d.x as f32, d.y as f32]
        };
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
            center_points: t.rect.center(),
            points_per_metre: t.scale as f32,
            goal: [gx, gy, field.sigma() as f32],
            terms,
            heat,
            levels,
            line_width: isoline.width,
            line_color: crate::canvas::style::color(isoline.stroke_over(true)),
            heatmap: true,
            isolines: true,
        }
    }

    /// The uniform buffer's contents for a framebuffer of `pixels_per_point` (see `field.wgsl`).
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
            self.line_width * pixels_per_point,
            f32::from(u8::from(self.heatmap)),
            f32::from(u8::from(self.isolines)),
        ]);
        out.extend(framebuffer_color(self.line_color, srgb_target));
        out.extend([f32::from(u8::from(srgb_target)), 0.0, 0.0, 0.0]);
        for k in 0..MAX_TERMS {
            out.extend(self.terms.get(k).copied().unwrap_or([0.0; 4]));
        }
        for k in 0..MAX_LEVELS {
            out.push(self.levels.get(k).copied().unwrap_or(0.0));
        }
        debug_assert_eq!(out.len(), UNIFORM_FLOATS);
        out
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

/// The paint callback of one frame's field pass.
struct FieldCallback {
    picture: FieldPicture,
}

impl CallbackTrait for FieldCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(field) = resources.get::<FieldPipeline>() {
            let floats = self
                .picture
                .uniforms(screen.pixels_per_point, field.srgb_target);
            let bytes: Vec<u8> = floats.iter().flat_map(|f| f.to_le_bytes()).collect();
            queue.write_buffer(&field.uniforms, 0, &bytes);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(field) = resources.get::<FieldPipeline>() {
            pass.set_pipeline(&field.pipeline);
            pass.set_bind_group(0, &field.bind_group, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}

/// Adds the field pass for `picture` over `rect` to the painter. Only one field pass is drawn
/// per frame (they share one uniform buffer).
pub fn paint(painter: &egui::Painter, rect: egui::Rect, picture: FieldPicture) {
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        FieldCallback { picture },
    ));
}
