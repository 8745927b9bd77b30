//! The 2D pass: U_t per pixel over the canvas (`field.wgsl`), drawn straight into egui's render
//! pass by a paint callback, or, at a lower resolution (on a software rasteriser), into an
//! `Offscreen` target that is then drawn over the canvas.

use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;

use super::offscreen::{Offscreen, pixel_size};
use super::{FieldPicture, Shared, pipeline, shader_source, write_floats};
use crate::canvas::ViewTransform;

/// The 2D pass's wgpu objects, in egui_wgpu's callback resources.
pub(super) struct PlanePipeline {
    /// Writes its pixels as they are: into the cleared offscreen target, and over the canvas
    /// when the heatmap makes them opaque (a software rasteriser pays for each blend).
    opaque: wgpu::RenderPipeline,
    /// Blends its premultiplied pixels over the canvas: the isolines without the heatmap.
    blended: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    srgb_target: bool,
    offscreen: Offscreen,
    /// The uniforms and the size the offscreen picture was rendered with: a frame that changes
    /// neither (hovering, the robot's playback) draws it again without evaluating the field.
    rendered_for: Option<(Vec<f32>, [u32; 2])>,
}

impl PlanePipeline {
    pub(super) fn new(render_state: &RenderState, shared: &Shared) -> Self {
        let device = &render_state.device;
        let with_blend = |blend| {
            pipeline(
                device,
                "apf field plane",
                shader_source(include_str!("field.wgsl")),
                &[&shared.layout],
                ("vs_main", "fs_main"),
                (render_state.target_format, blend),
                (None, 1),
            )
        };
        let (uniforms, bind_group) = shared.field_binding(device, &shared.colormap_framebuffer);
        Self {
            opaque: with_blend(None),
            blended: with_blend(Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING)),
            uniforms,
            bind_group,
            srgb_target: shared.srgb_target,
            offscreen: Offscreen::new(device, render_state.target_format, false, 1),
            rendered_for: None,
        }
    }
}

/// The paint callback of one frame's 2D pass.
struct PlaneCallback {
    picture: FieldPicture,
    rect: egui::Rect,
}

impl PlaneCallback {
    fn offscreen(&self) -> bool {
        self.picture.resolution < 1.0
    }
}

impl CallbackTrait for PlaneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(plane) = resources.get_mut::<PlanePipeline>() else {
            return Vec::new();
        };
        if !self.offscreen() {
            let floats = self
                .picture
                .uniforms(screen.pixels_per_point, plane.srgb_target);
            write_floats(queue, &plane.uniforms, &floats);
            return Vec::new();
        }
        // The target's pixels are the canvas's at this resolution, its centre the canvas's.
        let scale = screen.pixels_per_point * self.picture.resolution;
        let size = pixel_size(self.rect, scale);
        let picture = FieldPicture {
            center_points: egui::pos2(0.5 * size[0] as f32, 0.5 * size[1] as f32) / scale,
            ..self.picture.clone()
        };
        let floats = picture.uniforms(scale, plane.srgb_target);
        let key = (floats, size);
        if plane.rendered_for.as_ref() == Some(&key) {
            return Vec::new();
        }
        write_floats(queue, &plane.uniforms, &key.0);
        plane.rendered_for = Some(key);
        let target = plane.offscreen.target(device, size);
        let mut pass = Offscreen::begin(target, encoder, wgpu::Color::TRANSPARENT);
        pass.set_pipeline(&plane.opaque);
        pass.set_bind_group(0, &plane.bind_group, &[]);
        pass.draw(0..3, 0..1);
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(plane) = resources.get::<PlanePipeline>() else {
            return;
        };
        if self.offscreen() {
            plane.offscreen.paint(pass, self.picture.heatmap);
        } else {
            pass.set_pipeline(if self.picture.heatmap {
                &plane.opaque
            } else {
                &plane.blended
            });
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
        PlaneCallback {
            picture,
            rect: t.rect,
        },
    ));
}
