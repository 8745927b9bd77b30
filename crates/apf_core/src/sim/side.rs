//! Which side of an obstacle a path passes on.

use glam::DVec2;
use serde::Serialize;

use crate::shape::Shape;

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

/// The side on which `path` passes the core `shape`: the side of the path's point nearest the
/// core, relative to the core's point nearest it (a disc's centre). `None` for an empty path, an
/// exactly central pass, or a path that enters a polygon's core.
pub fn passing_side(
    path: impl IntoIterator<Item = DVec2>,
    shape: &Shape,
    start: DVec2,
    goal: DVec2,
) -> Option<Side> {
    let (closest, offset) = path
        .into_iter()
        .map(|p| (p, shape.nearest(p).offset))
        .min_by(|a, b| a.1.length_squared().total_cmp(&b.1.length_squared()))?;
    side_of(closest, closest - offset, start, goal)
}

/// [`passing_side`] for obstacle `index` of `field`, which may move: each tick of `ticks` is
/// compared with the obstacle where it is at that tick's time. `None` as for [`passing_side`],
/// or for an index out of range.
pub fn passing_side_of(
    field: &crate::field::Field,
    index: usize,
    ticks: &[super::Tick],
    start: DVec2,
    goal: DVec2,
) -> Option<Side> {
    let shape = &field.obstacles().get(index)?.shape;
    if !field.obstacle_moves(index) {
        return passing_side(ticks.iter().map(|t| t.position), shape, start, goal);
    }
    // The nearest approach with the obstacle where it was then: the robot's offset from the
    // moved core is its offset from the still core at the robot's point less the displacement.
    let (closest, offset) = ticks
        .iter()
        .map(|tick| {
            let moved = field.obstacle_displacement(index, tick.t);
            (tick.position, shape.nearest(tick.position - moved).offset)
        })
        .min_by(|a, b| a.1.length_squared().total_cmp(&b.1.length_squared()))?;
    side_of(closest, closest - offset, start, goal)
}
