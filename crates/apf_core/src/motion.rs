//! How an obstacle moves: at a constant velocity, or along waypoints at a constant speed. The
//! paper's obstacles stand still; its future work asks for "dynamic obstacles".
//!
//! A motion is a pure function of time: the displacement of the obstacle from where the scene
//! places it, so that the field U_t(x, t) and every run on it are reproducible bit for bit.

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// The most waypoints a motion may have.
pub const MAX_WAYPOINTS: usize = 64;

/// How an obstacle moves from where the scene places it (its anchor, [`crate::Shape::anchor`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "MotionFile", into = "MotionFile")]
pub enum Motion {
    /// A constant velocity, in m/s, for ever.
    Velocity(DVec2),
    /// From the anchor through each waypoint in turn at `speed` m/s; then back to the anchor and
    /// round again when `looped`, else it stops at the last waypoint.
    Waypoints {
        /// The points visited after the start, in metres.
        points: Vec<DVec2>,
        /// The speed along the way, in m/s (> 0).
        speed: f64,
        /// Whether the way closes back to the start and repeats.
        looped: bool,
    },
}

/// A motion as the scene file writes it: `{"velocity": [vx, vy]}` or `{"waypoints": [[x, y], …],
/// "speed": v, "loop": true|false}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct MotionFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    velocity: Option<DVec2>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    waypoints: Option<Vec<DVec2>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    speed: Option<f64>,
    #[serde(default, rename = "loop", skip_serializing_if = "Option::is_none")]
    looped: Option<bool>,
}

impl TryFrom<MotionFile> for Motion {
    type Error = String;

    fn try_from(file: MotionFile) -> Result<Self, String> {
        match (file.velocity, file.waypoints) {
            (Some(velocity), None) => {
                if file.speed.is_some() || file.looped.is_some() {
                    return Err("`speed` and `loop` go with `waypoints`, not `velocity`".to_owned());
                }
                Ok(Self::Velocity(velocity))
            }
            (None, Some(points)) => Ok(Self::Waypoints {
                points,
                speed: file
                    .speed
                    .ok_or_else(|| "`waypoints` needs a `speed` in m/s".to_owned())?,
                looped: file.looped.unwrap_or(false),
            }),
            (Some(_), Some(_)) => {
                Err("give one of `velocity` and `waypoints`, not both".to_owned())
            }
            (None, None) => {
                Err("give `velocity: [vx, vy]` or `waypoints: [[x, y], …]` with `speed`".to_owned())
            }
        }
    }
}

impl From<Motion> for MotionFile {
    fn from(motion: Motion) -> Self {
        match motion {
            Motion::Velocity(velocity) => Self {
                velocity: Some(velocity),
                waypoints: None,
                speed: None,
                looped: None,
            },
            Motion::Waypoints {
                points,
                speed,
                looped,
            } => Self {
                velocity: None,
                waypoints: Some(points),
                speed: Some(speed),
                looped: Some(looped),
            },
        }
    }
}

impl Motion {
    /// The displacement at time `t` (s, clamped at 0) of an obstacle whose anchor is `start`.
    pub fn displacement(&self, start: DVec2, t: f64) -> DVec2 {
        let t = t.max(0.0);
        match self {
            Self::Velocity(velocity) => *velocity * t,
            Self::Waypoints {
                points,
                speed,
                looped,
            } => {
                // The way's legs, from the start through each waypoint (and back when looped),
                // walked twice without a copy: once for its length, once to the point reached.
                let legs = || {
                    let ends = points.iter().copied().chain(looped.then_some(start));
                    std::iter::once(start)
                        .chain(points.iter().copied())
                        .zip(ends)
                };
                let total: f64 = legs().map(|(a, b)| a.distance(b)).sum();
                if total <= 0.0 {
                    return DVec2::ZERO;
                }
                let mut s = speed * t;
                if *looped {
                    s = s.rem_euclid(total);
                }
                let mut last = start;
                for (a, b) in legs() {
                    let length = a.distance(b);
                    if s <= length && length > 0.0 {
                        return a.lerp(b, s / length) - start;
                    }
                    s -= length;
                    last = b;
                }
                last - start
            }
        }
    }

    /// The fastest the obstacle ever moves, in m/s: |velocity|, or the waypoints' speed.
    pub fn max_speed(&self) -> f64 {
        match self {
            Self::Velocity(velocity) => velocity.length(),
            Self::Waypoints { speed, .. } => *speed,
        }
    }

    /// The points a motion names, for validation.
    pub fn points(&self) -> &[DVec2] {
        match self {
            Self::Velocity(_) => &[],
            Self::Waypoints { points, .. } => points,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_velocity_moves_linearly_and_waypoints_stop_or_loop() {
        let start = DVec2::new(1.0, 0.0);
        assert_eq!(
            Motion::Velocity(DVec2::new(0.0, -0.1)).displacement(start, 5.0),
            DVec2::new(0.0, -0.5)
        );
        let way = |looped| Motion::Waypoints {
            points: vec![DVec2::new(2.0, 0.0), DVec2::new(2.0, 1.0)],
            speed: 0.5,
            looped,
        };
        // 1 m to the first waypoint (2 s), 1 m up (2 s), then stop or √2 m back.
        assert_eq!(way(false).displacement(start, 1.0), DVec2::new(0.5, 0.0));
        assert_eq!(way(false).displacement(start, 3.0), DVec2::new(1.0, 0.5));
        assert_eq!(way(false).displacement(start, 60.0), DVec2::new(1.0, 1.0));
        let period = (2.0 + 2f64.sqrt()) / 0.5;
        let d = way(true).displacement(start, period + 1.0);
        assert!((d - DVec2::new(0.5, 0.0)).length() < 1e-12, "{d}");
        assert_eq!(way(true).displacement(start, -3.0), DVec2::ZERO);
    }
}
