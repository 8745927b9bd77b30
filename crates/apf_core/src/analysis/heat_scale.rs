//! How a heatmap maps U_t to a colour position in [0, 1]: one definition for the viewer's canvas
//! and the exported figures, so that both show the same colours for the same values.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::Grid;
use crate::field::Field;
use crate::scene::Region;

/// The mapping of U_t to [0, 1].
///
/// The default is [`HeatScaling::Log`]: fitted to a scene ([`HeatScale::for_scene`]) it leaves
/// under 1 % of a fitted view at either end of the colour map, where the clamp paints the top
/// 15 % of the values it was fitted to one flat colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeatScaling {
    /// Linear from the minimum up to the 85th percentile of the values, clamped above.
    Clamped,
    /// Logarithmic in the height above the minimum, with a knee at 1/40 of the range, so that
    /// the goal's quadratic bowl does not wash out the detail near obstacles and attractors.
    #[default]
    Log,
}

/// The knee of [`HeatScaling::Log`], as a fraction of the value range.
pub const LOG_KNEE_FRACTION: f64 = 1.0 / 40.0;
/// The percentile at which [`HeatScaling::Clamped`] saturates.
pub const CLAMP_PERCENTILE: usize = 85;
/// The nodes along each side of the coarse grid [`HeatScale::for_scene`] fits a scene's scale to.
pub const SCENE_FIT_NODES: usize = 129;
/// The side of the square [`HeatScale::for_scene`] fits a scene's scale over, in multiples of
/// the larger side of the scene's region.
pub const SCENE_FIT_GROWTH: f64 = 1.5;

/// A heat scale fitted to a set of values: [`HeatScale::position`] maps a value into [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatScale {
    /// The mapping.
    pub scaling: HeatScaling,
    /// The value at position 0.
    pub low: f64,
    /// The value at position 1 (values above clamp to 1).
    pub high: f64,
    /// The log knee (unused by [`HeatScaling::Clamped`]).
    pub knee: f64,
}

impl HeatScale {
    /// The scale of a scene: fitted once, by [`HeatScale::for_grid`], to a coarse grid of
    /// [`SCENE_FIT_NODES`]² nodes over `region` (the scene's analysis region) grown to a square
    /// [`SCENE_FIT_GROWTH`] times its larger side, about its centre. The region alone would leave
    /// the margins that a screen shows around it (a canvas fitted to a wide region shows far more
    /// above and below it) past the scale's top, one flat colour; over the square the log scale
    /// leaves under 1 % of the views fitted on a desktop or a phone at either end of the colour
    /// map. The scale depends on the field and the region only: one colour means one value
    /// whatever part of the scene is shown, at any zoom, on the canvas and in the exported
    /// figures alike.
    pub fn for_scene(field: &Field, region: Region, scaling: HeatScaling) -> Self {
        Self::for_grid(&Self::scene_grid(field, region), scaling)
    }

    /// The grid [`HeatScale::for_scene`] fits to: [`SCENE_FIT_NODES`]² nodes over the square
    /// [`SCENE_FIT_GROWTH`] times the larger side of `region`, about its centre. Sample it once
    /// to fit both scalings.
    pub fn scene_grid(field: &Field, region: Region) -> Grid {
        let half = DVec2::splat(0.5 * SCENE_FIT_GROWTH * region.size().max_element());
        let square = Region {
            min: region.center() - half,
            max: region.center() + half,
        };
        Grid::sample(field, square, SCENE_FIT_NODES, SCENE_FIT_NODES)
    }

    /// The scale fitted to the values of `grid`. A flat grid gets a tiny positive span, so every
    /// position is finite.
    pub fn for_grid(grid: &Grid, scaling: HeatScaling) -> Self {
        let (low, high) = grid.range();
        let span = (high - low).max(1e-12);
        let high = match scaling {
            HeatScaling::Log => low + span,
            HeatScaling::Clamped => {
                // Every 7th value: the percentile of a large grid at a seventh of the cost.
                let mut sample: Vec<f64> = grid
                    .values
                    .iter()
                    .step_by(7)
                    .copied()
                    .filter(|v| v.is_finite())
                    .collect();
                sample.sort_by(f64::total_cmp);
                sample
                    .get(sample.len() * CLAMP_PERCENTILE / 100)
                    .copied()
                    .unwrap_or(high)
                    .max(low + 1e-12)
            }
        };
        Self {
            scaling,
            low,
            high,
            knee: (span * LOG_KNEE_FRACTION).max(1e-12),
        }
    }

    /// Where `value` lies on the scale, in [0, 1] (NaN gives 0).
    pub fn position(&self, value: f64) -> f64 {
        let t = match self.scaling {
            HeatScaling::Clamped => (value - self.low) / (self.high - self.low),
            HeatScaling::Log => {
                ((value - self.low).max(0.0) / self.knee).ln_1p()
                    / ((self.high - self.low) / self.knee).ln_1p()
            }
        };
        if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) }
    }

    /// The value at position `t` in [0, 1] (the inverse of [`HeatScale::position`]), for
    /// colour-bar ticks.
    pub fn value_at(&self, t: f64) -> f64 {
        let t = t.clamp(0.0, 1.0);
        match self.scaling {
            HeatScaling::Clamped => self.low + t * (self.high - self.low),
            HeatScaling::Log => {
                let top = ((self.high - self.low) / self.knee).ln_1p();
                self.low + self.knee * (t * top).exp_m1()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Field, Scene};

    #[test]
    fn both_scalings_span_zero_to_one_and_invert() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let grid = Grid::sample(&field, scene.default_region(), 64, 48);
        let (low, high) = grid.range();
        for scaling in [HeatScaling::Clamped, HeatScaling::Log] {
            let scale = HeatScale::for_grid(&grid, scaling);
            assert_eq!(scale.position(low), 0.0, "{scaling:?}");
            assert_eq!(scale.position(high), 1.0, "{scaling:?}");
            assert_eq!(scale.position(f64::NAN), 0.0);
            for t in [0.1, 0.5, 0.9] {
                let back = scale.position(scale.value_at(t));
                assert!((back - t).abs() < 1e-9, "{scaling:?} {t} -> {back}");
            }
        }
        // The clamp saturates at the 85th percentile: 15 % of the sampled values are at 1.
        let clamped = HeatScale::for_grid(&grid, HeatScaling::Clamped);
        let saturated = grid
            .values
            .iter()
            .filter(|v| clamped.position(**v) >= 1.0)
            .count() as f64
            / grid.values.len() as f64;
        assert!((saturated - 0.15).abs() < 0.03, "{saturated}");
        // The scene's scale: the same for the region whatever view is drawn, and over a view
        // fitted to the region (here a square one) almost nothing lies at either end.
        let region = scene.default_region();
        let log = HeatScale::for_scene(&field, region, HeatScaling::Log);
        assert_eq!(log, HeatScale::for_scene(&field, region, HeatScaling::Log));
        let half = DVec2::splat(0.5 / 0.95 * region.size().max_element());
        let view = Region {
            min: region.center() - half,
            max: region.center() + half,
        };
        let shown = Grid::sample(&field, view, 200, 200);
        let flat = shown
            .values
            .iter()
            .map(|v| log.position(*v))
            .filter(|t| *t <= 0.01 || *t >= 0.99)
            .count() as f64
            / shown.values.len() as f64;
        assert!(flat < 0.01, "{flat}");
        assert_eq!(HeatScaling::default(), HeatScaling::Log);
        // The log scale lifts the low values above the linear map's.
        let log = HeatScale::for_grid(&grid, HeatScaling::Log);
        let quarter = low + 0.1 * (high - low);
        assert!(log.position(quarter) > 0.3, "{}", log.position(quarter));
    }
}
