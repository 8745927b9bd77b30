//! The camera of the surface figures: an orthographic view from an azimuth and an elevation, as
//! MATLAB's `view(az, el)`, and its fit to a rectangle of the page.
//!
//! Conventions (MATLAB's): the azimuth turns the viewer about the vertical axis,
//! counter-clockwise seen from above, from a view along +y (azimuth 0: the viewer stands on the
//! −y side, +x to the right); the elevation lifts the viewer above the xy plane (90: seen from
//! straight above, +x right and +y up). The camera looks at "box coordinates": the figure scales
//! the data (metres, and U_t) into a box about the origin first ([`BoxScale`]).

use glam::{DVec2, DVec3};

use crate::FigureError;

/// The default azimuth, in degrees: from the front (−y), a little from +x. For a scene whose
/// goal lies right of its start (the paper's), the viewer looks into the goal's bowl, with the
/// start on the far, rising side and the attractors in front. (MATLAB's own default is −37.5°,
/// which looks from the start's side, where the bowl's rim hides the start.)
pub const DEFAULT_AZIMUTH: f64 = 20.0;
/// The default elevation, in degrees.
pub const DEFAULT_ELEVATION: f64 = 35.0;

/// An orthographic camera: where the viewer stands, as two angles in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The azimuth, in degrees, from −360 to 360 (360 turns it once around).
    pub azimuth: f64,
    /// The elevation, in degrees, from 0 (level with the xy plane) to 90 (straight above).
    pub elevation: f64,
}

impl Default for Camera {
    /// The default view, ([`DEFAULT_AZIMUTH`], [`DEFAULT_ELEVATION`]) = (20°, 35°).
    fn default() -> Self {
        Self {
            azimuth: DEFAULT_AZIMUTH,
            elevation: DEFAULT_ELEVATION,
        }
    }
}

impl Camera {
    /// A camera at `azimuth` and `elevation` degrees; refused when the azimuth is outside
    /// [−360, 360] (a larger one only turns the same view, and its caption would print every
    /// digit) or the elevation outside [0, 90] (a view from below would put the floor over the
    /// surface).
    pub fn new(azimuth: f64, elevation: f64) -> Result<Self, FigureError> {
        if !(azimuth.is_finite() && (-360.0..=360.0).contains(&azimuth)) {
            return Err(FigureError::BadView {
                field: "azimuth",
                problem: format!(
                    "must be between -360 and 360 degrees, got {}",
                    apf_core::text::Num(azimuth)
                ),
            });
        }
        if !(elevation.is_finite() && (0.0..=90.0).contains(&elevation)) {
            return Err(FigureError::BadView {
                field: "elevation",
                problem: format!(
                    "must be between 0 and 90 degrees, got {}",
                    apf_core::text::Num(elevation)
                ),
            });
        }
        Ok(Self { azimuth, elevation })
    }

    /// The unit vector from the scene towards the viewer:
    /// (sin az cos el, −cos az cos el, sin el).
    pub fn toward_viewer(&self) -> DVec3 {
        let (az, el) = (self.azimuth.to_radians(), self.elevation.to_radians());
        DVec3::new(az.sin() * el.cos(), -az.cos() * el.cos(), el.sin())
    }

    /// The unit vector that points right on the page: (cos az, sin az, 0).
    pub fn right(&self) -> DVec3 {
        let az = self.azimuth.to_radians();
        DVec3::new(az.cos(), az.sin(), 0.0)
    }

    /// The unit vector that points up on the page: toward the viewer × right.
    pub fn up(&self) -> DVec3 {
        self.toward_viewer().cross(self.right())
    }

    /// A point of box coordinates in view coordinates: (right, up, depth), the depth growing
    /// towards the viewer, so that a painter draws in ascending depth.
    pub fn view(&self, p: DVec3) -> DVec3 {
        DVec3::new(
            p.dot(self.right()),
            p.dot(self.up()),
            p.dot(self.toward_viewer()),
        )
    }
}

/// How data (x, y in metres, z in units of U_t) maps into the camera's box: x and y at one scale,
/// so that the floor keeps the region's shape, with the larger side 1 long; z from `z_low` to
/// `z_high` onto a height of `height`; the box centred on the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxScale {
    /// The data point at the box's centre.
    pub center: DVec3,
    /// Box units per metre, along x and y.
    pub horizontal: f64,
    /// Box units per unit of z.
    pub vertical: f64,
}

impl BoxScale {
    /// The box over `min`..`max` (x, y) and `z_low`..`z_high` (z), `height` box units tall.
    pub fn new(min: DVec2, max: DVec2, z_low: f64, z_high: f64, height: f64) -> Self {
        let side = (max - min).max_element().max(f64::MIN_POSITIVE);
        let span = (z_high - z_low).max(f64::MIN_POSITIVE);
        let middle = 0.5 * (min + max);
        Self {
            center: DVec3::new(middle.x, middle.y, 0.5 * (z_low + z_high)),
            horizontal: 1.0 / side,
            vertical: height / span,
        }
    }

    /// A data point in box coordinates.
    pub fn to_box(&self, p: DVec3) -> DVec3 {
        let d = p - self.center;
        DVec3::new(
            d.x * self.horizontal,
            d.y * self.horizontal,
            d.z * self.vertical,
        )
    }
}

/// The camera fitted to a rectangle of the page: data → pixels (y down) and depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// The camera.
    pub camera: Camera,
    /// Data → box coordinates.
    pub scale: BoxScale,
    /// Pixels per box unit.
    pub pixels: f64,
    /// The pixel of the box's centre.
    pub origin: DVec2,
}

impl Projection {
    /// The projection that fits every point of `corners` (data coordinates, e.g. the box's eight
    /// corners) into the rectangle at `left`, `top` of `size` pixels, centred, at one scale.
    pub fn fit(
        camera: Camera,
        scale: BoxScale,
        corners: &[DVec3],
        left: f64,
        top: f64,
        size: DVec2,
    ) -> Self {
        let mut low = DVec2::splat(f64::INFINITY);
        let mut high = DVec2::splat(f64::NEG_INFINITY);
        for corner in corners {
            let v = camera.view(scale.to_box(*corner));
            low = low.min(DVec2::new(v.x, v.y));
            high = high.max(DVec2::new(v.x, v.y));
        }
        let extent = (high - low).max(DVec2::splat(1e-9));
        let pixels = (size.x / extent.x).min(size.y / extent.y);
        let middle = 0.5 * (low + high);
        let center = DVec2::new(left, top) + 0.5 * size;
        Self {
            camera,
            scale,
            pixels,
            origin: DVec2::new(center.x - middle.x * pixels, center.y + middle.y * pixels),
        }
    }

    /// The pixel of data point `p` (y down).
    pub fn px(&self, p: DVec3) -> (f64, f64) {
        let v = self.camera.view(self.scale.to_box(p));
        (
            self.origin.x + v.x * self.pixels,
            self.origin.y - v.y * self.pixels,
        )
    }

    /// The depth of data point `p` in box units, growing towards the viewer.
    pub fn depth(&self, p: DVec3) -> f64 {
        self.camera.view(self.scale.to_box(p)).z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn the_axes_project_as_matlab_views_them() {
        // view(0, 0): looking along +y, x to the right, z up, −y towards the viewer.
        let front = Camera::new(0.0, 0.0).expect("valid");
        assert!(close(front.view(DVec3::X), DVec3::new(1.0, 0.0, 0.0)));
        assert!(close(front.view(DVec3::Z), DVec3::new(0.0, 1.0, 0.0)));
        assert!(close(front.view(-DVec3::Y), DVec3::new(0.0, 0.0, 1.0)));
        // view(0, 90): from above, x right and y up.
        let top = Camera::new(0.0, 90.0).expect("valid");
        assert!(close(top.view(DVec3::X), DVec3::new(1.0, 0.0, 0.0)));
        assert!(close(top.view(DVec3::Y), DVec3::new(0.0, 1.0, 0.0)));
        assert!(close(top.view(DVec3::Z), DVec3::new(0.0, 0.0, 1.0)));
        // view(90, 0): from +x, y to the right.
        let side = Camera::new(90.0, 0.0).expect("valid");
        assert!(close(side.view(DVec3::Y), DVec3::new(1.0, 0.0, 0.0)));
        assert!(close(side.view(DVec3::X), DVec3::new(0.0, 0.0, 1.0)));
        // The three page vectors are orthonormal at any view.
        let camera = Camera::new(-37.5, 30.0).expect("valid");
        let (r, u, f) = (camera.right(), camera.up(), camera.toward_viewer());
        for (a, b) in [(r, u), (u, f), (f, r)] {
            assert!(a.dot(b).abs() < 1e-12);
        }
        for v in [r, u, f] {
            assert!((v.length() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn a_known_point_lands_where_expected_and_nearer_points_are_deeper() {
        // A 2 m × 1 m floor from z = 0 to 4, 0.5 box units tall, seen from above at azimuth 0:
        // the page is the floor, 100 px per metre (the 2 m side fills 200 px).
        let scale = BoxScale::new(DVec2::ZERO, DVec2::new(2.0, 1.0), 0.0, 4.0, 0.5);
        let corners: Vec<DVec3> = [0.0, 2.0]
            .into_iter()
            .flat_map(|x| [0.0, 1.0].map(|y| DVec3::new(x, y, 0.0)))
            .collect();
        let top = Camera::new(0.0, 90.0).expect("valid");
        let page = DVec2::new(200.0, 200.0);
        let projection = Projection::fit(top, scale, &corners, 10.0, 20.0, page);
        let (x, y) = projection.px(DVec3::new(2.0, 1.0, 0.0));
        assert!(
            (x - 210.0).abs() < 1e-9 && (y - 70.0).abs() < 1e-9,
            "{x} {y}"
        );
        let (x, y) = projection.px(DVec3::new(1.0, 0.5, 4.0));
        assert!(
            (x - 110.0).abs() < 1e-9 && (y - 120.0).abs() < 1e-9,
            "{x} {y}"
        );
        // Higher is nearer from above; from the front (azimuth 0, elevation 0), −y is nearer.
        assert!(projection.depth(DVec3::new(1.0, 0.5, 4.0)) > projection.depth(DVec3::ZERO));
        let front = Projection::fit(
            Camera::new(0.0, 0.0).expect("valid"),
            scale,
            &corners,
            0.0,
            0.0,
            page,
        );
        assert!(front.depth(DVec3::new(1.0, 0.0, 0.0)) > front.depth(DVec3::new(1.0, 1.0, 0.0)));
        // From MATLAB's default view (−37.5°, 30°) the corner at (x min, y min) is the nearest of
        // the floor; from this crate's (20°, 35°), the corner at (x max, y min).
        let matlab = Camera::new(-37.5, 30.0).expect("valid");
        let default = Projection::fit(matlab, scale, &corners, 0.0, 0.0, page);
        let nearest = corners
            .iter()
            .max_by(|a, b| default.depth(**a).total_cmp(&default.depth(**b)))
            .expect("corners");
        assert_eq!(*nearest, DVec3::new(0.0, 0.0, 0.0));
        let ours = Projection::fit(Camera::default(), scale, &corners, 0.0, 0.0, page);
        let nearest = corners
            .iter()
            .max_by(|a, b| ours.depth(**a).total_cmp(&ours.depth(**b)))
            .expect("corners");
        assert_eq!(*nearest, DVec3::new(2.0, 0.0, 0.0));
    }

    #[test]
    fn views_outside_the_range_are_refused_by_field() {
        let error = Camera::new(0.0, 91.0).expect_err("above 90");
        assert_eq!(
            error.to_string(),
            "elevation: must be between 0 and 90 degrees, got 91"
        );
        let error = Camera::new(f64::NAN, 30.0).expect_err("NaN");
        assert!(error.to_string().starts_with("azimuth: "), "{error}");
        assert!(error.is_input_error());
    }
}
