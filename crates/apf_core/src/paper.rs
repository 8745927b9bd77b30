//! The paper's values: the scene of its test 1 (Section 3, "Application"), the one home of the
//! defaults.
//!
//! The scene file's serde defaults, [`Robot::default`](crate::Robot) and
//! [`Scene::paper_default`](crate::Scene::paper_default) read these constants, and tests tie the
//! preset `assets/scenes/paper-test1.json` to them. A value the paper does not give says so.
//! The paper gives no start heading: see [`Scene::paper_default`](crate::Scene::paper_default).

use glam::DVec2;

/// x_d, the goal, in metres (Section 3, test 1: x_d = [2.5, 0]ᵀ m).
pub const GOAL: DVec2 = DVec2::new(2.5, 0.0);
/// σ of eq. (1) (Section 3, test 1: σ = 0.5).
pub const SIGMA: f64 = 0.5;
/// x_o, in metres: "in the middle between the starting and the desired robot positions"
/// (Section 3).
pub const OBSTACLE_POSITION: DVec2 = DVec2::new(1.25, 0.0);
/// R_c, the obstacle's radius, in metres (Section 3: R_c = 0.135 m).
pub const OBSTACLE_RADIUS: f64 = 0.135;
/// β_o of eq. (2) (Section 3 and Figure 7: β_o = 1).
pub const OBSTACLE_BETA: f64 = 1.0;
/// γ_o of eq. (2), in 1/m² (Section 3: |∇U_o| at R_o = 0.135 + 0.105 + 0.01 m is 30 % of its
/// maximum, so γ_o = 80.35).
pub const OBSTACLE_GAMMA: f64 = 80.35;
/// x_a, the local attractor, in metres (Section 3, test 1: x_a = [0.64, −0.46]ᵀ m).
pub const ATTRACTOR_POSITION: DVec2 = DVec2::new(0.64, -0.46);
/// γ_a of eq. (5), in 1/m² (Section 3, test 1: γ_a = 17.02).
pub const ATTRACTOR_GAMMA: f64 = 17.02;
/// α_a / α̃_a (Section 3, test 1: α_a = 0.8 α̃_a with α̃_a from eq. (20); the paper rounds α_a
/// to 0.266).
pub const ALPHA_RATIO: f64 = 0.8;
/// s_ε, the zero threshold of eqs. (3) and (6). The paper names it (Table 1, step 4) but gives
/// no value; 0.01 is this project's choice.
pub const ZERO_THRESHOLD: f64 = 0.01;
/// x_s, in metres (Section 3, test 1: x_s = [0, 0.05]ᵀ m, the lowest of the y_s from 0.05 to
/// 0.15 m).
pub const START: DVec2 = DVec2::new(0.0, 0.05);
/// The radius of the robot's footprint, in metres (Section 3: the Turtlebot's 0.105 m in
/// R_o = 0.135 + 0.105 + s).
pub const ROBOT_RADIUS: f64 = 0.105;
/// a₀ of eq. (24), in m/s² (Section 3: a₀ = 0.15 m/s²).
pub const MAX_ACCELERATION: f64 = 0.15;
/// v₀ of eq. (24), in m/s (Section 3: v₀ = 0.1 m/s).
pub const MAX_SPEED: f64 = 0.1;
/// K of eq. (22), in 1/s (Section 3: K = 5).
pub const HEADING_GAIN: f64 = 5.0;
/// The control frequency, in Hz (Section 3: 30 Hz).
pub const CONTROL_RATE: f64 = 30.0;
/// The distance to the goal at which the robot counts as arrived, in metres. Not in the paper;
/// this project's choice.
pub const GOAL_TOLERANCE: f64 = 0.01;
/// The simulated time after which a run is a timeout, in seconds. Not in the paper; this
/// project's choice.
pub const MAX_TIME: f64 = 300.0;
