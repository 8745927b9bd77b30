//! The heatmap of U_t: the grid's values through `apf_core`'s heat scale and viridis, as one
//! texture that is rebuilt only when the grid or the scaling changes.

use apf_core::analysis::{Grid, HeatScale, HeatScaling};
use egui::{Color32, pos2};

use super::Painting;
use crate::canvas::viridis;

/// The heatmap texture and what it shows (the grid's generation and the scaling).
pub(crate) struct HeatTexture {
    key: (u64, HeatScaling),
    texture: egui::TextureHandle,
}

fn image(grid: &Grid, scaling: HeatScaling) -> egui::ColorImage {
    let scale = HeatScale::for_grid(grid, scaling);
    let mut pixels = Vec::with_capacity(grid.nx * grid.ny);
    for row in (0..grid.ny).rev() {
        for i in 0..grid.nx {
            pixels.push(viridis(scale.position(grid.value(i, row))));
        }
    }
    egui::ColorImage::new([grid.nx, grid.ny], pixels)
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let Some(grid) = &p.ctx.derived.grid else {
        return;
    };
    let key = (grid.generation, p.ctx.settings.heat_scale);
    if p.heat.as_ref().is_none_or(|h| h.key != key) {
        let image = image(&grid.grid, key.1);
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
