//! How a simulation ends, and the progress monitor that detects a robot that is stuck.

use serde::Serialize;

/// How a simulation ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Within `goal_tolerance` of the goal.
    Reached,
    /// Not at the goal and no progress over [`STUCK_WINDOW`], e.g. trapped in a local minimum.
    Stuck,
    /// The robot's disc overlapped an obstacle's physical disc.
    Collision,
    /// `max_time` was exceeded.
    Timeout,
    /// The run is still being computed: only the run so far of a [`super::Run`] under way has
    /// it, never a finished simulation.
    Running,
}

impl Outcome {
    /// The JSON name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Reached => "reached",
            Self::Stuck => "stuck",
            Self::Collision => "collision",
            Self::Timeout => "timeout",
            Self::Running => "running",
        }
    }
}

/// Simulated seconds without progress after which a robot counts as stuck.
pub const STUCK_WINDOW: f64 = 10.0;
/// A new closest distance to the goal counts as progress when it is this much closer, in metres.
const DISTANCE_PROGRESS: f64 = 1e-3;
/// A new lowest U_t counts as progress when it is this fraction of the start's potential span lower.
const POTENTIAL_PROGRESS: f64 = 1e-5;

/// Tracks the best distance to the goal and the lowest potential seen. Progress is either getting
/// closer to the goal or descending the potential (so a detour around an obstacle, which descends
/// U_t, is progress); a robot that does neither for [`STUCK_WINDOW`] seconds is stuck.
#[derive(Clone, Debug)]
pub struct ProgressMonitor {
    best_distance: f64,
    best_potential: f64,
    potential_step: f64,
    last_progress: f64,
}

impl ProgressMonitor {
    /// A monitor for a run starting at potential `start_potential`.
    pub fn new(start_potential: f64) -> Self {
        Self {
            best_distance: f64::INFINITY,
            best_potential: f64::INFINITY,
            potential_step: POTENTIAL_PROGRESS * start_potential.abs().max(1e-3),
            last_progress: 0.0,
        }
    }

    /// Records the state at time `t`; returns whether the robot is stuck.
    pub fn is_stuck(&mut self, t: f64, distance: f64, potential: f64) -> bool {
        if distance < self.best_distance - DISTANCE_PROGRESS {
            self.best_distance = distance;
            self.last_progress = t;
        }
        if potential < self.best_potential - self.potential_step {
            self.best_potential = potential;
            self.last_progress = t;
        }
        t - self.last_progress > STUCK_WINDOW
    }
}
