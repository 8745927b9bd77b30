//! Gradient streamlines: curves tangent to −∇U_t, integrated with RK4 on the normalised field.

use glam::DVec2;
use serde::Serialize;

use crate::field::Field;
use crate::scene::Region;

/// Why a streamline stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StreamlineStop {
    /// It came within one step of the goal.
    Goal,
    /// |∇U| fell to about zero, or the direction reversed: it reached a critical point.
    Stationary,
    /// It left the region.
    DomainEdge,
    /// It reached the length cap.
    LengthCap,
    /// It entered an obstacle's physical disc.
    Obstacle,
}

/// One streamline.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Streamline {
    /// The vertices from the seed on, one per step.
    pub points: Vec<DVec2>,
    /// Why it stopped.
    pub stop: StreamlineStop,
}

/// Integration settings for [`streamline`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StreamlineOptions {
    /// The arc length of one RK4 step, in metres.
    pub step: f64,
    /// The largest length, in metres.
    pub max_length: f64,
    /// |∇U| below this counts as zero.
    pub min_gradient: f64,
}

impl StreamlineOptions {
    /// Steps of 1/250 of the region's larger side, a cap of four times its perimeter.
    pub fn for_region(region: Region) -> Self {
        let size = region.size();
        Self {
            step: size.max_element() / 250.0,
            max_length: 4.0 * (size.x + size.y),
            min_gradient: 1e-9,
        }
    }
}

/// Integrates the normalised −∇U_t from `seed` with classical RK4 at a fixed arc-length step.
///
/// Stops at the goal, where |∇U| ≈ 0 or the direction reverses (a critical point), at the edge of
/// `region`, at the length cap, or inside an obstacle's physical disc. A seed outside the region or
/// inside an obstacle gives a one-point line.
pub fn streamline(
    field: &Field,
    region: Region,
    seed: DVec2,
    options: StreamlineOptions,
) -> Streamline {
    let direction = |p: DVec2| -> Option<DVec2> {
        let g = field.gradient(p);
        let length = g.length();
        (length > options.min_gradient && length.is_finite()).then(|| -g / length)
    };
    let inside_obstacle = |p: DVec2| field.obstacles().iter().any(|o| o.gap(p) < 0.0);
    let mut points = vec![seed];
    let step = options.step.max(1e-9);
    let max_steps = (options.max_length / step).ceil().min(1e6) as usize;
    let stop = 'integrate: {
        if !region.contains(seed) {
            break 'integrate StreamlineStop::DomainEdge;
        }
        if inside_obstacle(seed) {
            break 'integrate StreamlineStop::Obstacle;
        }
        let mut p = seed;
        let mut previous: Option<DVec2> = None;
        for _ in 0..max_steps {
            if p.distance(field.goal()) <= step {
                break 'integrate StreamlineStop::Goal;
            }
            let Some(k1) = direction(p) else {
                break 'integrate StreamlineStop::Stationary;
            };
            if previous.is_some_and(|d| d.dot(k1) < -0.5) {
                break 'integrate StreamlineStop::Stationary;
            }
            let k2 = direction(p + 0.5 * step * k1).unwrap_or(k1);
            let k3 = direction(p + 0.5 * step * k2).unwrap_or(k2);
            let k4 = direction(p + step * k3).unwrap_or(k3);
            let delta = step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            p += delta;
            previous = Some(k1);
            points.push(p);
            if !region.contains(p) {
                break 'integrate StreamlineStop::DomainEdge;
            }
            if inside_obstacle(p) {
                break 'integrate StreamlineStop::Obstacle;
            }
        }
        StreamlineStop::LengthCap
    };
    Streamline { points, stop }
}

/// About `count` seeds evenly spaced over `region` on a grid that follows its aspect ratio,
/// each at the centre of its cell. Sorted row by row (y, then x).
pub fn streamline_seeds(region: Region, count: usize) -> Vec<DVec2> {
    if count == 0 {
        return Vec::new();
    }
    let size = region.size();
    let aspect = size.x / size.y;
    let columns = ((count as f64 * aspect).sqrt().round() as usize).clamp(1, count);
    let rows = count.div_ceil(columns).max(1);
    let mut seeds = Vec::with_capacity(rows * columns);
    for j in 0..rows {
        for i in 0..columns {
            seeds.push(DVec2::new(
                region.min.x + size.x * (i as f64 + 0.5) / columns as f64,
                region.min.y + size.y * (j as f64 + 0.5) / rows as f64,
            ));
        }
    }
    seeds
}

/// One streamline from each of `seeds`.
pub fn streamlines(
    field: &Field,
    region: Region,
    seeds: &[DVec2],
    options: StreamlineOptions,
) -> Vec<Streamline> {
    seeds
        .iter()
        .map(|&seed| streamline(field, region, seed, options))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;

    #[test]
    fn streamlines_end_at_the_goal_or_an_obstacle_and_descend() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let region = scene.default_region();
        let options = StreamlineOptions::for_region(region);
        let seeds = streamline_seeds(region, 64);
        assert!(seeds.len() >= 64 && seeds.len() < 80);
        let mut at_goal = 0;
        for line in streamlines(&field, region, &seeds, options) {
            for pair in line.points.windows(2) {
                assert!(
                    field.value(pair[1]) <= field.value(pair[0]) + 1e-9,
                    "ascends"
                );
            }
            at_goal += usize::from(line.stop == StreamlineStop::Goal);
            assert_ne!(line.stop, StreamlineStop::LengthCap);
        }
        assert!(
            at_goal > 40,
            "only {at_goal} of the streamlines reached the goal"
        );
    }

    #[test]
    fn seed_outside_the_region_is_a_single_point() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let region = scene.default_region();
        let line = streamline(
            &field,
            region,
            DVec2::splat(1e3),
            StreamlineOptions::for_region(region),
        );
        assert_eq!(line.points.len(), 1);
        assert_eq!(line.stop, StreamlineStop::DomainEdge);
    }
}
