//! The heatmap of U_t: the visible grid's values through the scene's heat scale (fitted once
//! per revision over the analysis region, in `derived::scene_outputs`, so that a zoom changes no
//! colour's value) and viridis, as one texture that is rebuilt only when the grid or the scale
//! changes.

use apf_core::analysis::{Grid, HeatScale};
use apf_figure::style::Symbol;
use egui::{Color32, pos2};

use super::{LayerView, Painting};
use crate::canvas::gpu_field::{self, FieldPicture};
use crate::canvas::viridis;

/// The heatmap texture and what it shows (the grid's generation and the scale).
pub(crate) struct HeatTexture {
    key: (u64, HeatScale),
    texture: egui::TextureHandle,
}

fn image(grid: &Grid, scale: &HeatScale) -> egui::ColorImage {
    let mut pixels = Vec::with_capacity(grid.nx * grid.ny);
    for row in (0..grid.ny).rev() {
        for i in 0..grid.nx {
            pixels.push(viridis(scale.position(grid.value(i, row))));
        }
    }
    egui::ColorImage::new([grid.nx, grid.ny], pixels)
}

/// The legend's symbols of the layer: none (the colour bar explains the heatmap).
pub fn symbols(_view: &LayerView<'_>) -> Vec<Symbol> {
    Vec::new()
}

/// Paints the layer: the GPU field pass (with the isolines, when shown), or the CPU texture.
pub fn paint(p: &mut Painting<'_>) {
    if p.ctx.gpu_field() {
        let isolines = p.ctx.settings.layers.is_shown("isolines");
        gpu_pass(p, true, isolines);
        return;
    }
    let Some(grid) = &p.ctx.derived.grid else {
        return;
    };
    let key = (
        grid.generation,
        p.outputs.heat_scale(p.ctx.settings.heat_scale),
    );
    if p.heat.as_ref().is_none_or(|h| h.key != key) {
        let image = image(&grid.grid, &key.1);
        match p.heat.as_mut() {
            Some(heat) => {
                heat.texture.set(image, egui::TextureOptions::LINEAR);
                heat.key = key;
            }
            None => {
                let texture =
                    p.painter
                        .ctx()
                        .load_texture("heatmap", image, egui::TextureOptions::LINEAR);
                *p.heat = Some(HeatTexture { key, texture });
            }
        }
    }
    if let Some(heat) = p.heat.as_ref() {
        p.painter.image(
            heat.texture.id(),
            p.t.screen_rect(grid.grid.region),
            egui::Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0)),
            Color32::WHITE,
        );
    }
}

/// The GPU field pass over the canvas, at the scene's heat scale and the levels the core chose
/// for the visible grid.
pub fn gpu_pass(p: &mut Painting<'_>, heatmap: bool, isolines: bool) {
    let levels = p
        .ctx
        .derived
        .grid
        .as_ref()
        .map_or(&[][..], |grid| &grid.levels[..]);
    let heat = p.outputs.heat_scale(p.ctx.settings.heat_scale);
    let mut picture = FieldPicture::new(&p.outputs.field, p.t.center, heat, levels);
    picture.heatmap = heatmap;
    picture.isolines = isolines;
    picture.resolution = p.ctx.session.field_resolution();
    if !heatmap {
        let isoline = Symbol::Isoline.style();
        picture.line_color = crate::canvas::style::color(isoline.stroke_over(false));
    }
    gpu_field::plane::paint(p.painter, p.t, picture);
}
