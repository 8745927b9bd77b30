//! The one world↔screen transform of the canvas.
//!
//! World: metres, x right, y up. Screen: egui points, x right, y down. The transform is a uniform
//! scale (points per metre) about the canvas centre, with y flipped.

use apf_core::DVec2;
use apf_core::scene::Region;
use egui::{Pos2, Rect, pos2};

/// Maps world metres (y up) to screen points (y down) inside `rect`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTransform {
    /// The canvas on screen.
    pub rect: Rect,
    /// The world point drawn at the centre of `rect`.
    pub center: DVec2,
    /// Screen points per metre (> 0).
    pub scale: f64,
}

impl ViewTransform {
    /// The transform that shows `region` whole inside `rect`, with a small margin.
    pub fn fit(rect: Rect, region: Region) -> Self {
        let size = region.size().max(DVec2::splat(1e-6));
        let scale =
            (f64::from(rect.width()) / size.x).min(f64::from(rect.height()) / size.y) * 0.95;
        Self {
            rect,
            center: region.center(),
            scale: scale.max(1e-6),
        }
    }

    /// World → screen.
    pub fn to_screen(&self, p: DVec2) -> Pos2 {
        let c = self.rect.center();
        pos2(
            c.x + ((p.x - self.center.x) * self.scale) as f32,
            c.y - ((p.y - self.center.y) * self.scale) as f32,
        )
    }

    /// The world point `p` with the digits a screen point resolves at this scale (see
    /// [`crate::resolution`]): where an element dragged or added on the canvas is put.
    pub fn resolved(&self, p: DVec2) -> DVec2 {
        crate::resolution::rounded_point(p, 1.0 / self.scale)
    }

    /// Screen → world: the world point drawn at screen point `p`.
    pub fn to_world(&self, p: Pos2) -> DVec2 {
        let c = self.rect.center();
        DVec2::new(
            self.center.x + f64::from(p.x - c.x) / self.scale,
            self.center.y - f64::from(p.y - c.y) / self.scale,
        )
    }

    /// A world length in screen points.
    pub fn length(&self, metres: f64) -> f32 {
        (metres * self.scale) as f32
    }

    /// The visible world rectangle.
    pub fn visible_region(&self) -> Region {
        let a = self.to_world(self.rect.left_bottom());
        let b = self.to_world(self.rect.right_top());
        Region { min: a, max: b }
    }

    /// The screen rectangle of a world region.
    pub fn screen_rect(&self, region: Region) -> Rect {
        Rect::from_two_pos(self.to_screen(region.min), self.to_screen(region.max))
    }

    /// Zooms by `factor` about the screen point `about`, which keeps its world point.
    pub fn zoomed(&self, factor: f64, about: Pos2) -> Self {
        let anchor = self.to_world(about);
        let scale = (self.scale * factor).clamp(1.0, 1e6);
        let c = self.rect.center();
        let offset = DVec2::new(f64::from(about.x - c.x), -f64::from(about.y - c.y)) / scale;
        Self {
            scale,
            center: anchor - offset,
            ..*self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_zoom_about_cursor() {
        let rect = Rect::from_min_size(pos2(10.0, 20.0), egui::vec2(400.0, 300.0));
        let region = Region {
            min: DVec2::new(-1.0, -1.0),
            max: DVec2::new(3.0, 1.0),
        };
        let t = ViewTransform::fit(rect, region);
        let p = DVec2::new(0.7, -0.3);
        assert!(t.to_world(t.to_screen(p)).distance(p) < 1e-4);
        assert!(
            t.to_screen(DVec2::new(0.0, 1.0)).y < t.to_screen(DVec2::ZERO).y,
            "y is up"
        );
        let about = pos2(100.0, 80.0);
        let z = t.zoomed(2.0, about);
        assert!(z.to_world(about).distance(t.to_world(about)) < 1e-4);
    }
}
