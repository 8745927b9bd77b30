//! Which side of an obstacle a path passes on.

use glam::DVec2;
use serde::Serialize;

/// A side relative to the direction of travel from the start to the goal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// To the left of the direction start → goal (counter-clockwise).
    Left,
    /// To the right.
    Right,
}

/// The side of `point` relative to `center`, seen along the direction `start` → `goal`.
/// `None` when the point lies on the line through `center` (or start = goal).
pub fn side_of(point: DVec2, center: DVec2, start: DVec2, goal: DVec2) -> Option<Side> {
    let cross = (goal - start).perp_dot(point - center);
    if cross > 0.0 {
        Some(Side::Left)
    } else if cross < 0.0 {
        Some(Side::Right)
    } else {
        None
    }
}

/// The side on which `path` passes `center`: the side of the path's point closest to it.
/// `None` for an empty path or an exactly central pass.
pub fn passing_side(
    path: impl IntoIterator<Item = DVec2>,
    center: DVec2,
    start: DVec2,
    goal: DVec2,
) -> Option<Side> {
    let closest = path.into_iter().min_by(|a, b| {
        a.distance_squared(center)
            .total_cmp(&b.distance_squared(center))
    })?;
    side_of(closest, center, start, goal)
}
