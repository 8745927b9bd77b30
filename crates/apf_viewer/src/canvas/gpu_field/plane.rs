//! The 2D pass: U_t per pixel over the canvas (`field.wgsl`), drawn straight into egui's render
//! pass by a paint callback.

use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;

use super::{FieldPicture, Shared, shader_source, write_floats};
use crate::canvas::ViewTransform;

/// The 2D pass's wgpu objects, in egui_wgpu's callback resources.
pub(super) struct PlanePipeline {
    pipeline: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    srgb_target: bool,
}

impl PlanePipeline {
    pub(super) fn new(render_state: &RenderState, shared: &Shared) -> Self {
        let device = &render_state.device;
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("apf field plane"),
            source: wgpu::ShaderSource::Wgsl(shader_source(include_str!("field.wgsl")).into()),
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("apf field plane"),
            bind_group_layouts: &[Some(&shared.layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("apf field plane"),
            layout: Some(&layout),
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
                    format: render_state.target_format,
                    blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let (uniforms, bind_group) = shared.field_binding(device);
        Self {
            pipeline,
            uniforms,
            bind_group,
            srgb_target: shared.srgb_target,
        }
    }
}

/// The paint callback of one frame's 2D pass.
struct PlaneCallback {
    picture: FieldPicture,
}

impl CallbackTrait for PlaneCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(plane) = resources.get::<PlanePipeline>() {
            let floats = self
                .picture
                .uniforms(screen.pixels_per_point, plane.srgb_target);
            write_floats(queue, &plane.uniforms, &floats);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(plane) = resources.get::<PlanePipeline>() {
            pass.set_pipeline(&plane.pipeline);
            pass.set_bind_group(0, &plane.bind_group, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}

/// Adds the 2D pass of `picture` (made about the view's centre) over the canvas of `t`. One 2D
/// pass is drawn per frame (it has one uniform buffer).
pub fn paint(painter: &egui::Painter, t: &ViewTransform, mut picture: FieldPicture) {
    picture.center_points = t.rect.center();
    picture.points_per_metre = t.scale as f32;
    painter.add(egui_wgpu::Callback::new_paint_callback(
        t.rect,
        PlaneCallback { picture },
    ));
}
