//! An offscreen colour target (with a depth buffer when asked, and multisampled when asked,
//! resolved at the end of the pass) that a pass renders into during the callback's prepare
//! step, and the blit that draws it into egui's render pass over the callback's rect
//! (`blit.wgsl`, linear filtering, premultiplied alpha). The 3D view needs it for its depth
//! buffer and its samples; the 2D pass uses it on a software rasteriser to render at a lower
//! resolution.

use eframe::wgpu;

use super::{linear_sampler, pipeline, sampler_entry, texture_entry};

/// The depth buffer's format.
pub(super) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The pixels of a target covering `rect` (in points) at `pixels_per_point`, at least one each way.
pub(super) fn pixel_size(rect: egui::Rect, pixels_per_point: f32) -> [u32; 2] {
    [
        ((rect.width() * pixels_per_point).round() as u32).max(1),
        ((rect.height() * pixels_per_point).round() as u32).max(1),
    ]
}

/// The target at one size.
pub(super) struct Target {
    size: [u32; 2],
    /// The colour attachment, or where the multisampled one resolves to: what the blit draws.
    pub(super) color: wgpu::TextureView,
    /// The multisampled colour attachment, when the offscreen has more than one sample.
    multisampled: Option<wgpu::TextureView>,
    /// The depth attachment, when the offscreen was made with one (with the samples of the
    /// colour).
    pub(super) depth: Option<wgpu::TextureView>,
    blit: wgpu::BindGroup,
}

/// The blit pipelines and the target, remade when the size changes.
pub(super) struct Offscreen {
    /// Copies an opaque picture (a software rasteriser pays for each blend).
    opaque_blit: wgpu::RenderPipeline,
    /// Blends a premultiplied picture over what is below.
    blended_blit: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    format: wgpu::TextureFormat,
    with_depth: bool,
    samples: u32,
    target: Option<Target>,
}

impl Offscreen {
    /// An offscreen of `format` (egui's target format), with a depth buffer if `with_depth`,
    /// at `samples` per pixel (resolved before the blit).
    pub(super) fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        with_depth: bool,
        samples: u32,
    ) -> Self {
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("apf offscreen picture"),
            entries: &[texture_entry(0), sampler_entry(1)],
        });
        let blit = |blend| {
            pipeline(
                device,
                "apf offscreen blit",
                include_str!("blit.wgsl").to_owned(),
                &[&layout],
                ("vs_blit", "fs_blit"),
                (format, blend),
                (None, 1),
            )
        };
        Self {
            opaque_blit: blit(None),
            blended_blit: blit(Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING)),
            layout,
            sampler: linear_sampler(device),
            format,
            with_depth,
            samples,
            target: None,
        }
    }

    /// Its samples per pixel.
    pub(super) fn samples(&self) -> u32 {
        self.samples
    }

    /// The target of `size` pixels, made anew when the size changed.
    pub(super) fn target(&mut self, device: &wgpu::Device, size: [u32; 2]) -> &Target {
        if self.target.as_ref().is_none_or(|t| t.size != size) {
            let extent = wgpu::Extent3d {
                width: size[0],
                height: size[1],
                depth_or_array_layers: 1,
            };
            let texture = |format, usage, samples, label| {
                device
                    .create_texture(&wgpu::TextureDescriptor {
                        label: Some(label),
                        size: extent,
                        mip_level_count: 1,
                        sample_count: samples,
                        dimension: wgpu::TextureDimension::D2,
                        format,
                        usage,
                        view_formats: &[],
                    })
                    .create_view(&wgpu::TextureViewDescriptor::default())
            };
            let color = texture(
                self.format,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                1,
                "apf offscreen picture",
            );
            let multisampled = (self.samples > 1).then(|| {
                texture(
                    self.format,
                    wgpu::TextureUsages::RENDER_ATTACHMENT,
                    self.samples,
                    "apf offscreen samples",
                )
            });
            let depth = self.with_depth.then(|| {
                texture(
                    DEPTH_FORMAT,
                    wgpu::TextureUsages::RENDER_ATTACHMENT,
                    self.samples,
                    "apf offscreen depth",
                )
            });
            let blit = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("apf offscreen picture"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&color),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(&self.sampler),
                    },
                ],
            });
            self.target = Some(Target {
                size,
                color,
                multisampled,
                depth,
                blit,
            });
        }
        self.target.as_ref().expect("made above")
    }

    /// A render pass into the target, cleared to `clear` (and the depth to 1).
    pub(super) fn begin<'e>(
        target: &'e Target,
        encoder: &'e mut wgpu::CommandEncoder,
        clear: wgpu::Color,
    ) -> wgpu::RenderPass<'e> {
        let attachment = match &target.multisampled {
            Some(samples) => ColorAttachment::Resolved {
                samples,
                into: &target.color,
            },
            None => ColorAttachment::Single(&target.color),
        };
        begin_pass(attachment, target.depth.as_ref(), encoder, clear)
    }

    /// Draws the target, if one was rendered, over the callback's rect: copied if `opaque` (its
    /// every pixel has alpha 1), else blended.
    pub(super) fn paint(&self, pass: &mut wgpu::RenderPass<'static>, opaque: bool) {
        if let Some(target) = &self.target {
            pass.set_pipeline(if opaque {
                &self.opaque_blit
            } else {
                &self.blended_blit
            });
            pass.set_bind_group(0, &target.blit, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}

/// Where a pass draws its colour.
pub(super) enum ColorAttachment<'e> {
    /// Into one texture, a sample per pixel.
    Single(&'e wgpu::TextureView),
    /// Into a multisampled texture, resolved into a texture of one sample per pixel at the end
    /// of the pass (the samples themselves need not be kept).
    Resolved {
        /// The multisampled texture.
        samples: &'e wgpu::TextureView,
        /// The texture it resolves into.
        into: &'e wgpu::TextureView,
    },
}

/// A render pass into `color` (and `depth`, when given), cleared to `clear` (and the depth to 1).
pub(super) fn begin_pass<'e>(
    color: ColorAttachment<'e>,
    depth: Option<&'e wgpu::TextureView>,
    encoder: &'e mut wgpu::CommandEncoder,
    clear: wgpu::Color,
) -> wgpu::RenderPass<'e> {
    let (view, resolve_target, store) = match color {
        ColorAttachment::Single(view) => (view, None, wgpu::StoreOp::Store),
        ColorAttachment::Resolved { samples, into } => {
            (samples, Some(into), wgpu::StoreOp::Discard)
        }
    };
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("apf offscreen"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(clear),
                store,
            },
        })],
        depth_stencil_attachment: depth.map(|view| wgpu::RenderPassDepthStencilAttachment {
            view,
            depth_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(1.0),
                store: wgpu::StoreOp::Discard,
            }),
            stencil_ops: None,
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}
