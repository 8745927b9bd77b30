//! Whether a ray over a height field is clear of it: the visibility test of the surface
//! figure's lines and markers ([`crate::surface::Mesh::visible`]) and of the 3D view's marks.

use apf_core::DVec2;
use glam::DVec3;

/// A ray from a point towards the viewer, marched over a height field in even steps: sample `k`
/// is `from + direction · (step · k)`, for k = `first`, `first` + 1, … while k < `until`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeightRay {
    /// The point tested.
    pub from: DVec3,
    /// The ray's direction (its length is the unit of `step`).
    pub direction: DVec3,
    /// The step between samples, in units of `direction`.
    pub step: f64,
    /// The first sample, in steps (past the point itself, so that it does not hide itself).
    pub first: f64,
    /// Where the samples end, in steps (the eye, for a camera at a finite distance).
    pub until: f64,
}

impl HeightRay {
    /// Whether the surface leaves the ray clear: no sample, while it is below `top` and over
    /// the region (`inside`), has the surface's `height` above it by more than `tolerance`.
    pub fn is_clear(
        &self,
        top: f64,
        tolerance: f64,
        inside: impl Fn(DVec2) -> bool,
        height: impl Fn(DVec2) -> f64,
    ) -> bool {
        let mut k = self.first;
        while k < self.until {
            let q = self.from + self.direction * (self.step * k);
            if q.z > top || !inside(q.truncate()) {
                return true;
            }
            if height(q.truncate()) > q.z + tolerance {
                return false;
            }
            k += 1.0;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wall_across_the_ray_hides_the_point_and_one_past_the_end_does_not() {
        // A wall 1 high over x in [2, 3] on a flat floor; the ray rises 0.1 per unit of x.
        let height = |p: DVec2| if (2.0..=3.0).contains(&p.x) { 1.0 } else { 0.0 };
        let inside = |p: DVec2| p.x.abs() < 10.0;
        let ray = |until: f64| HeightRay {
            from: DVec3::ZERO,
            direction: DVec3::new(1.0, 0.0, 0.1),
            step: 0.25,
            first: 1.0,
            until,
        };
        assert!(!ray(f64::INFINITY).is_clear(5.0, 1e-3, inside, height));
        // The eye before the wall: clear.
        assert!(ray(4.0).is_clear(5.0, 1e-3, inside, height));
        // Above the wall's top the ray is clear whatever lies beyond.
        assert!(ray(f64::INFINITY).is_clear(0.05, 1e-3, inside, height));
    }
}
