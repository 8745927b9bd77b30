//! The holonomic point: it moves along −∇U/|∇U| with the speed law of eq. (24).

use glam::DVec2;

use super::leg::Leg;
use super::{Step, wrap_angle};
use crate::field::Field;

/// One control interval: the direction −∇U/|∇U| sampled at the tick, held for `dt`. Where
/// ∇U = 0 the point stays put.
pub(super) fn step(field: &Field, position: DVec2, heading: f64, v: f64, dt: f64) -> Step {
    let desired = -field.gradient(position);
    let Some(direction) = desired.try_normalize() else {
        return Step {
            v: 0.0,
            omega: 0.0,
            heading_error: 0.0,
            position,
            heading,
            leg: Leg::Line {
                start: position,
                velocity: DVec2::ZERO,
                heading,
            },
        };
    };
    let new_heading = direction.y.atan2(direction.x);
    let heading_error = wrap_angle(new_heading - heading);
    Step {
        v,
        omega: heading_error / dt,
        heading_error,
        position: position + v * dt * direction,
        heading: new_heading,
        leg: Leg::Line {
            start: position,
            velocity: v * direction,
            heading: new_heading,
        },
    }
}
