//! Robot simulation on the field, deterministic, stepped at the fixed control rate with time passed
//! in (no clock).
//!
//! - [`Model::Unicycle`]: a differential-drive robot with gradient tracking, eqs. (22)–(24).
//! - [`Model::Point`]: a holonomic point moving along −∇U/|∇U| with the same speed law, for comparison.

mod contact;
mod leg;
mod metrics;
mod outcome;
mod point;
mod run;
mod sensing;
mod side;
mod unicycle;

pub use metrics::max_curvature;
pub use outcome::{Outcome, ProgressMonitor, STUCK_WINDOW};
pub use run::Run;
pub use sensing::{Sensors, is_limited, sensed_obstacles};
pub use side::{Side, passing_side, passing_side_of, side_of};

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::field::Field;
use crate::scene::Robot;

/// Which robot model to simulate.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Model {
    /// Differential drive with gradient tracking, eqs. (22)–(24).
    #[default]
    Unicycle,
    /// A holonomic point along −∇U/|∇U|.
    Point,
}

impl Model {
    /// The name used in the CLI and the JSON (`unicycle` or `point`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Unicycle => "unicycle",
            Self::Point => "point",
        }
    }

    /// Parses `unicycle` or `point`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "unicycle" => Some(Self::Unicycle),
            "point" => Some(Self::Point),
            _ => None,
        }
    }
}

/// The robot's state and command at one control tick.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tick {
    /// Time, in seconds.
    pub t: f64,
    /// Position, in metres.
    pub position: DVec2,
    /// Heading θ, radians counter-clockwise from +x.
    pub heading: f64,
    /// The linear speed commanded for the next interval, eq. (24).
    pub v: f64,
    /// The angular speed commanded for the next interval, eq. (22).
    pub omega: f64,
    /// φ, the heading error to −∇U_t, wrapped to (−π, π].
    pub heading_error: f64,
}

/// The result of one simulation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Simulation {
    /// The model simulated.
    pub model: Model,
    /// How it ended.
    pub outcome: Outcome,
    /// The time at the end, in seconds: a whole number of control intervals, but for a
    /// collision between two ticks, which ends the run at the contact.
    pub time: f64,
    /// Where it ended.
    pub final_position: DVec2,
    /// The distance travelled, in metres.
    pub path_length: f64,
    /// The smallest gap between the robot's disc and any obstacle's body at the control ticks,
    /// or at the contact between two ticks that ended the run (negative on collision); `None`
    /// when there is no obstacle.
    pub min_clearance: Option<f64>,
    /// The number of control intervals integrated.
    pub steps: usize,
    /// For each moving obstacle, in scene order, when and where the robot came closest to its
    /// body; left out of the JSON for a still scene.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub closest_approaches: Vec<ClosestApproach>,
    /// One entry per control tick, from the start.
    #[serde(skip)]
    pub ticks: Vec<Tick>,
}

/// The closest the robot came to one moving obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ClosestApproach {
    /// The obstacle's index in the scene.
    pub obstacle: usize,
    /// The time of the tick, in seconds.
    pub time: f64,
    /// Where the robot was.
    pub robot: DVec2,
    /// Where the obstacle's anchor was ([`crate::Shape::anchor`]: a disc's centre).
    pub obstacle_position: DVec2,
    /// The gap between the robot's disc and the obstacle's body then (negative on collision).
    pub gap: f64,
}

impl Simulation {
    /// The tick at time `t` or just before it (the first tick for negative `t`).
    pub fn tick_at(&self, t: f64) -> Option<&Tick> {
        let index = self.ticks.partition_point(|tick| tick.t <= t);
        self.ticks.get(index.saturating_sub(1))
    }

    /// The path as a CSV with header `t,x,y,theta,v,omega`, one row per control tick, then for
    /// each moving obstacle `i` of `field` (the field simulated) the columns `o{i}_x,o{i}_y`: where
    /// its anchor (a disc's centre) is at the tick.
    pub fn to_csv(&self, field: &Field) -> String {
        let moving: Vec<usize> = (0..field.obstacles().len())
            .filter(|&i| field.obstacle_moves(i))
            .collect();
        let mut csv = String::from("t,x,y,theta,v,omega");
        for i in &moving {
            csv.push_str(&format!(",o{i}_x,o{i}_y"));
        }
        csv.push('\n');
        for tick in &self.ticks {
            csv.push_str(&format!(
                "{:.6},{:.9},{:.9},{:.9},{:.9},{:.9}",
                tick.t, tick.position.x, tick.position.y, tick.heading, tick.v, tick.omega
            ));
            for &i in &moving {
                let p = field.obstacle_position(i, tick.t);
                csv.push_str(&format!(",{:.9},{:.9}", p.x, p.y));
            }
            csv.push('\n');
        }
        csv
    }
}

/// Wraps an angle to (−π, π].
pub fn wrap_angle(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let r = angle.rem_euclid(TAU);
    if r > PI { r - TAU } else { r }
}

/// Eq. (24): v = min(a₀t, v₀, √(2a₀d)).
pub fn speed_law(robot: &Robot, t: f64, distance_to_goal: f64) -> f64 {
    (robot.max_acceleration * t)
        .min(robot.max_speed)
        .min((2.0 * robot.max_acceleration * distance_to_goal.max(0.0)).sqrt())
        .max(0.0)
}

/// The start heading: `robot.heading`, or the direction of −∇U_t at the start (0 where ∇U_t = 0).
pub fn start_heading(field: &Field, robot: &Robot) -> f64 {
    robot.heading.unwrap_or_else(|| {
        let g = field.gradient(robot.start);
        if g.length_squared() > 0.0 {
            (-g.y).atan2(-g.x)
        } else {
            0.0
        }
    })
}

/// One control interval of a model: the command for the interval and the state after it.
struct Step {
    v: f64,
    omega: f64,
    heading_error: f64,
    position: DVec2,
    heading: f64,
    /// The way from the tick's position to `position`, for the check of contacts between ticks.
    leg: leg::Leg,
}

/// Simulates `model` on `field` from `robot.start` until it reaches the goal, gets stuck, collides
/// or runs out of time: a [`Run`] advanced to its end. Never loops more than
/// `max_time × control_rate + 1` times.
pub fn simulate(field: &Field, robot: &Robot, model: Model) -> Simulation {
    let mut run = Run::new(field, robot, model);
    while !run.advance(field, usize::MAX) {}
    run.into_simulation()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrap_angle_is_half_open() {
        assert!((wrap_angle(PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!(wrap_angle(0.0).abs() < 1e-15);
    }

    #[test]
    fn speed_law_takes_the_minimum() {
        let robot = Robot::default();
        assert_eq!(speed_law(&robot, 0.0, 1.0), 0.0);
        assert!((speed_law(&robot, 0.5, 1.0) - 0.075).abs() < 1e-15);
        assert!((speed_law(&robot, 10.0, 1.0) - 0.1).abs() < 1e-15);
        assert!((speed_law(&robot, 10.0, 0.01) - (0.003f64).sqrt()).abs() < 1e-15);
    }
}
