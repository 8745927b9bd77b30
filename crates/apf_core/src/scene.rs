//! The scene model: the scene-file contract (serde), its defaults (the paper's values) and its
//! validation into typed errors that name the offending field.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::bounds;
use crate::motion::{MAX_WAYPOINTS, Motion};
use crate::paper;
use crate::shape::{MAX_POLYGON_VERTICES, Shape, ShapeProblem};
use crate::text::{Num, sanitize, sanitize_message};

/// The most obstacles a scene may hold; larger scenes are rejected as too large.
pub const MAX_OBSTACLES: usize = 64;
/// The most local attractors a scene may hold; larger scenes are rejected as too large.
pub const MAX_ATTRACTORS: usize = 64;
/// The most control ticks one simulation may take (`robot.max_time × robot.control_rate`).
pub const MAX_CONTROL_TICKS: f64 = 2.0e6;
/// The most term evaluations one run may cost: [`MAX_CONTROL_TICKS`] ticks of a scene of 64
/// discs and 64 attractors (see [`Scene::tick_cost`]), a few seconds on one core.
pub const MAX_RUN_WORK: f64 = MAX_CONTROL_TICKS * 128.0;
/// The largest coordinate magnitude accepted, in metres.
pub const MAX_COORDINATE: f64 = 1.0e4;
/// The largest scene text accepted, in bytes, by every reader: the CLI, pasted JSON, uploads,
/// share links and stored state. A full scene of 64 obstacles and 64 attractors, pretty-printed,
/// is about 30 kB.
pub const MAX_SCENE_BYTES: usize = 1 << 20;
/// σ of the goal lies in this closed range, in 1/s²-like units of U per m².
pub const SIGMA_RANGE: (f64, f64) = (1e-6, 1e6);
/// γ of every Gaussian lies in this closed range, in 1/m².
pub const GAMMA_RANGE: (f64, f64) = (1e-6, 1e8);
/// The largest β_o or α_a accepted.
pub const MAX_AMPLITUDE: f64 = 1e6;
/// The largest `alpha_ratio` accepted.
pub const MAX_ALPHA_RATIO: f64 = 1e3;
/// The largest s_ε accepted.
pub const MAX_ZERO_THRESHOLD: f64 = 1e6;
/// The largest robot speed v₀ and acceleration a₀ accepted, in m/s and m/s².
pub const MAX_ROBOT_RATE: f64 = 1e3;
/// The largest heading gain K accepted, in 1/s.
pub const MAX_HEADING_GAIN: f64 = 1e4;
/// The control frequency lies in this closed range, in Hz.
pub const CONTROL_RATE_RANGE: (f64, f64) = (0.1, 1e4);
/// The smallest side of an explicit region, in metres.
pub const MIN_REGION_SIDE: f64 = 1e-3;

/// A complete scene: the goal, the obstacles, the local attractors and the robot.
///
/// This is the scene-file contract shared by the CLI and the viewer. Only `goal` is required;
/// everything else defaults to the paper's values. Unknown fields are rejected.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// The global attractor x_d, eq. (1).
    pub goal: Goal,
    /// The obstacles, eq. (2).
    #[serde(default)]
    pub obstacles: Vec<Obstacle>,
    /// The local attractors, eq. (5).
    #[serde(default)]
    pub attractors: Vec<Attractor>,
    /// The zero threshold s_ε of eqs. (3) and (6).
    #[serde(default = "default_zero_threshold")]
    pub zero_threshold: f64,
    /// The robot and its controller, eqs. (22)–(24).
    #[serde(default)]
    pub robot: Robot,
    /// The region used for analysis and plots; `None` means [`Scene::default_region`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub region: Option<Region>,
}

/// The goal x_d and the gain σ of the quadratic potential, eq. (1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Goal {
    /// x_d, in metres.
    pub position: DVec2,
    /// σ > 0.
    #[serde(default = "default_sigma")]
    pub sigma: f64,
}

/// An obstacle with its Gaussian repulsive potential: the paper's disc, eq. (2), or a wall or a
/// polygon, whose Gaussian is of the distance to that core ([`Shape`]).
///
/// In the scene file an obstacle has exactly one of `position` (a disc), `wall: [[x1, y1], [x2,
/// y2]]` and `polygon: [[x, y], …]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ObstacleFile", into = "ObstacleFile")]
pub struct Obstacle {
    /// The core: x_o of a disc, a wall's ends or a polygon's vertices, in metres.
    pub shape: Shape,
    /// The physical radius around the core, in metres: the disc's R_c, a wall's half-thickness,
    /// a polygon's margin. The body is the core grown by it.
    pub radius: f64,
    /// β_o > 0, the peak of the Gaussian.
    pub beta: f64,
    /// γ_o > 0, the decay of the Gaussian, in 1/m².
    pub gamma: f64,
    /// How the obstacle moves; `None` (left out) for the paper's still obstacle.
    pub motion: Option<Motion>,
}

impl Obstacle {
    /// The paper's disc obstacle at `position`, with the paper's radius, β_o and γ_o.
    pub fn disc(position: DVec2) -> Self {
        Self {
            shape: Shape::Disc(position),
            radius: paper::OBSTACLE_RADIUS,
            beta: paper::OBSTACLE_BETA,
            gamma: paper::OBSTACLE_GAMMA,
            motion: None,
        }
    }

    /// How far the obstacle has moved at time `t` from where the scene places it.
    pub fn displacement(&self, t: f64) -> DVec2 {
        self.motion
            .as_ref()
            .map_or(DVec2::ZERO, |m| m.displacement(self.position(), t))
    }

    /// The point that stands for the obstacle ([`Shape::anchor`]): a disc's centre.
    pub fn position(&self) -> DVec2 {
        self.shape.anchor()
    }

    /// The gap between the body (the core grown by the radius) and `p`: negative inside.
    pub fn gap(&self, p: DVec2) -> f64 {
        self.shape.distance(p) - self.radius
    }
}

/// An obstacle as the scene file writes it: one of `position`, `wall` and `polygon`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ObstacleFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    position: Option<DVec2>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    wall: Option<[DVec2; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    polygon: Option<Vec<DVec2>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    radius: Option<f64>,
    #[serde(default = "default_beta")]
    beta: f64,
    #[serde(default = "default_obstacle_gamma")]
    gamma: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    motion: Option<Motion>,
}

impl TryFrom<ObstacleFile> for Obstacle {
    type Error = String;

    fn try_from(file: ObstacleFile) -> Result<Self, String> {
        let (shape, default_radius) = match (file.position, file.wall, file.polygon) {
            (Some(position), None, None) => (Shape::Disc(position), paper::OBSTACLE_RADIUS),
            (None, Some(ends), None) => (Shape::Wall(ends), DEFAULT_WALL_HALF_THICKNESS),
            (None, None, Some(vertices)) => (Shape::Polygon(vertices), 0.0),
            (None, None, None) => {
                return Err(
                    "give one of `position` (a disc), `wall` (two ends) and `polygon` (vertices)"
                        .to_owned(),
                );
            }
            _ => {
                return Err("give only one of `position`, `wall` and `polygon`".to_owned());
            }
        };
        Ok(Self {
            shape,
            radius: file.radius.unwrap_or(default_radius),
            beta: file.beta,
            gamma: file.gamma,
            motion: file.motion,
        })
    }
}

impl From<Obstacle> for ObstacleFile {
    fn from(obstacle: Obstacle) -> Self {
        let (mut position, mut wall, mut polygon) = (None, None, None);
        match obstacle.shape {
            Shape::Disc(p) => position = Some(p),
            Shape::Wall(ends) => wall = Some(ends),
            Shape::Polygon(vertices) => polygon = Some(vertices),
        }
        Self {
            position,
            wall,
            polygon,
            radius: Some(obstacle.radius),
            beta: obstacle.beta,
            gamma: obstacle.gamma,
            motion: obstacle.motion,
        }
    }
}

/// A wall's half-thickness when the file leaves `radius` out, in metres.
pub const DEFAULT_WALL_HALF_THICKNESS: f64 = 0.05;

/// A local attractor with its negative Gaussian potential, eq. (5).
///
/// The intensity is given either as an absolute `alpha` or as `alpha_ratio`, a fraction of this
/// attractor's own bound α̃ (eq. 20). Exactly one of the two must be present.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Attractor {
    /// x_a, in metres.
    pub position: DVec2,
    /// γ_a > 0, in 1/m².
    #[serde(default = "default_attractor_gamma")]
    pub gamma: f64,
    /// α_a ≥ 0, absolute.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
    /// α_a / α̃_a ≥ 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha_ratio: Option<f64>,
    /// The index of the obstacle this attractor moves with, keeping its offset; `None` (left
    /// out) for an attractor that stays put.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attached_to: Option<usize>,
}

/// The robot: its start, its size and the gradient-tracking controller of eqs. (22)–(24).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Robot {
    /// x_s, in metres.
    pub start: DVec2,
    /// The start heading, radians counter-clockwise from +x; `None` (left out) faces −∇U_t at the start.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading: Option<f64>,
    /// The radius of the robot's footprint disc, in metres.
    pub radius: f64,
    /// a₀ of eq. (24), in m/s².
    pub max_acceleration: f64,
    /// v₀ of eq. (24), in m/s.
    pub max_speed: f64,
    /// K of eq. (22), in 1/s.
    pub heading_gain: f64,
    /// The control frequency, in Hz.
    pub control_rate: f64,
    /// The distance to the goal at which the robot counts as arrived, in metres.
    pub goal_tolerance: f64,
    /// The simulated time after which the run is a timeout, in seconds.
    pub max_time: f64,
    /// How far the robot senses, in metres: an obstacle (and the attractors attached to it) acts
    /// on the robot only while its body is within this distance. `None` (left out): the robot
    /// knows every obstacle, as in the paper.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensing_range: Option<f64>,
    /// The standard deviation, in metres, of the error on each sensed obstacle position, drawn
    /// afresh at each control tick (0, left out: exact sensing).
    #[serde(skip_serializing_if = "is_zero")]
    pub sensor_noise: f64,
    /// The seed of the sensor noise's generator, so that a noisy run is reproducible.
    #[serde(skip_serializing_if = "is_zero_seed")]
    pub seed: u64,
}

fn is_zero(value: &f64) -> bool {
    *value == 0.0
}

fn is_zero_seed(value: &u64) -> bool {
    *value == 0
}

/// The largest sensor noise accepted, in metres.
pub const MAX_SENSOR_NOISE: f64 = 10.0;

/// An axis-aligned rectangle in the world frame, for analysis and plots.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Region {
    /// The lower-left corner.
    pub min: DVec2,
    /// The upper-right corner.
    pub max: DVec2,
}

impl Region {
    /// The width and height.
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }

    /// The centre.
    pub fn center(&self) -> DVec2 {
        0.5 * (self.min + self.max)
    }

    /// Whether `p` lies inside or on the border.
    pub fn contains(&self, p: DVec2) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// This region grown by `margin` on every side.
    pub fn expanded(&self, margin: f64) -> Self {
        Self {
            min: self.min - DVec2::splat(margin),
            max: self.max + DVec2::splat(margin),
        }
    }
}

/// The paper's robot ([`crate::paper`]), with no start heading (see [`Scene::paper_default`]).
impl Default for Robot {
    fn default() -> Self {
        Self {
            start: paper::START,
            heading: None,
            radius: paper::ROBOT_RADIUS,
            max_acceleration: paper::MAX_ACCELERATION,
            max_speed: paper::MAX_SPEED,
            heading_gain: paper::HEADING_GAIN,
            control_rate: paper::CONTROL_RATE,
            goal_tolerance: paper::GOAL_TOLERANCE,
            max_time: paper::MAX_TIME,
            sensing_range: None,
            sensor_noise: 0.0,
            seed: 0,
        }
    }
}

// The serde defaults of the scene file: the paper's values, from `crate::paper`.
fn default_zero_threshold() -> f64 {
    paper::ZERO_THRESHOLD
}
fn default_sigma() -> f64 {
    paper::SIGMA
}
fn default_beta() -> f64 {
    paper::OBSTACLE_BETA
}
fn default_obstacle_gamma() -> f64 {
    paper::OBSTACLE_GAMMA
}
fn default_attractor_gamma() -> f64 {
    paper::ATTRACTOR_GAMMA
}

/// Why serialising a [`Scene`] cannot fail (see [`Scene::to_json`]).
const SCENE_SERIALISES: &str = "a Scene is plain structs of f64 with derived Serialize and no maps, which serde_json always writes";

/// Why a scene was rejected. Every variant names the field, as a path such as `obstacles[0].gamma`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SceneError {
    /// The text is not valid JSON, or does not match the schema (a missing or unknown field).
    #[error("{field}: {message}")]
    Syntax {
        /// The path of the field where parsing failed (`scene` for the top level).
        field: String,
        /// What the parser reported.
        message: String,
    },
    /// A value that must be a finite number greater than zero is not.
    #[error("{field}: must be a finite number greater than zero, got {}", Num(*value))]
    NotPositive {
        /// The field's path.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// A value that must be a finite number of zero or more is not.
    #[error("{field}: must be a finite number of zero or more, got {}", Num(*value))]
    Negative {
        /// The field's path.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// A coordinate is not finite or is absurdly large.
    #[error("{field}: must be a finite coordinate within ±{} m, got {}", Num(MAX_COORDINATE), Num(*value))]
    BadCoordinate {
        /// The field's path.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// An attractor gives both `alpha` and `alpha_ratio`.
    #[error("{field}: give exactly one of `alpha` and `alpha_ratio`, not both")]
    BothIntensities {
        /// The attractor's path.
        field: String,
    },
    /// An attractor gives neither `alpha` nor `alpha_ratio`.
    #[error("{field}: give one of `alpha` and `alpha_ratio`")]
    MissingIntensity {
        /// The attractor's path.
        field: String,
    },
    /// `alpha_ratio` is given but the bound α̃ does not exist, because condition (18) fails.
    #[error(
        "{field}: alpha_ratio needs the bound α̃, which does not exist here: condition (18) fails \
         (x'_a = {} m is not above √(27/(4γ_a)) = {} m); give an absolute `alpha`",
        Num(*x_prime), Num(*limit)
    )]
    NoAlphaTilde {
        /// The field's path.
        field: String,
        /// x'_a, the attractor's distance from the goal.
        x_prime: f64,
        /// √(27/(4γ_a)), the smallest x'_a for which condition (18) holds.
        limit: f64,
    },
    /// A list is longer than the scene size limit.
    #[error("{field}: at most {max} entries are allowed, got {count}")]
    TooMany {
        /// The list's path.
        field: String,
        /// The number of entries given.
        count: usize,
        /// The limit.
        max: usize,
    },
    /// The region is empty, inverted or too small.
    #[error(
        "region: `max` must exceed `min` by at least {} m in both x and y",
        Num(MIN_REGION_SIDE)
    )]
    EmptyRegion,
    /// The simulation would take too many control ticks.
    #[error(
        "robot.max_time: max_time × control_rate = {} control ticks, more than the limit of {}",
        Num(*ticks),
        Num(MAX_CONTROL_TICKS)
    )]
    TooManyTicks {
        /// The number of control ticks asked for.
        ticks: f64,
    },
    /// The run would cost more than [`MAX_RUN_WORK`] term evaluations: its polygons, moving
    /// obstacles or limited sensing make each tick dearer than a disc scene's.
    #[error(
        "robot.max_time: max_time × control_rate = {} control ticks of {} term evaluations each \
         (the scene's polygons, moving obstacles and sensing); this scene allows at most {} ticks",
        Num(*ticks),
        Num(*cost),
        Num(*max)
    )]
    TooMuchRunWork {
        /// The number of control ticks asked for.
        ticks: f64,
        /// What one tick costs ([`Scene::tick_cost`]).
        cost: f64,
        /// The most ticks this scene allows.
        max: f64,
    },
    /// A value is a finite number of the right sign but outside the range where the mathematics
    /// holds in f64.
    #[error("{field}: must be between {} and {}, got {}; {reason}", Num(*min), Num(*max), Num(*value))]
    OutOfRange {
        /// The field's path.
        field: String,
        /// The rejected value.
        value: f64,
        /// The smallest value accepted.
        min: f64,
        /// The largest value accepted.
        max: f64,
        /// Why the range stops there.
        reason: &'static str,
    },
    /// A value of the right sign is larger than the mathematics holds in f64.
    #[error("{field}: must be at most {}, got {}; {reason}", Num(*max), Num(*value))]
    AboveMaximum {
        /// The field's path.
        field: String,
        /// The rejected value.
        value: f64,
        /// The largest value accepted.
        max: f64,
        /// Why the range stops there.
        reason: &'static str,
    },
    /// An attractor is attached to an obstacle that does not exist.
    #[error("{field}: there is no obstacle {index} (the scene has {count})")]
    NoSuchObstacle {
        /// The field's path.
        field: String,
        /// The index given.
        index: usize,
        /// How many obstacles the scene has.
        count: usize,
    },
    /// A wall or polygon that is not a valid core (see [`Shape::check`]).
    #[error("{field}: {problem}")]
    BadShape {
        /// The shape's path, e.g. `obstacles[2].polygon`.
        field: String,
        /// What is wrong with it.
        problem: ShapeProblem,
    },
    /// The scene text is longer than [`MAX_SCENE_BYTES`].
    #[error(
        "scene: too large ({bytes} bytes or more; at most {MAX_SCENE_BYTES} bytes are accepted)"
    )]
    TooLarge {
        /// The size seen (at least; a reader stops after the limit).
        bytes: usize,
    },
}

impl SceneError {
    /// The path of the field the error is about.
    pub fn field(&self) -> &str {
        match self {
            Self::Syntax { field, .. }
            | Self::NotPositive { field, .. }
            | Self::Negative { field, .. }
            | Self::BadCoordinate { field, .. }
            | Self::BothIntensities { field }
            | Self::MissingIntensity { field }
            | Self::NoAlphaTilde { field, .. }
            | Self::TooMany { field, .. }
            | Self::OutOfRange { field, .. }
            | Self::AboveMaximum { field, .. }
            | Self::BadShape { field, .. }
            | Self::NoSuchObstacle { field, .. } => field,
            Self::TooLarge { .. } => "scene",
            Self::EmptyRegion => "region",
            Self::TooManyTicks { .. } | Self::TooMuchRunWork { .. } => "robot.max_time",
        }
    }
}

fn positive(field: impl FnOnce() -> String, value: f64) -> Result<(), SceneError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SceneError::NotPositive {
            field: field(),
            value,
        })
    }
}

fn non_negative(field: impl FnOnce() -> String, value: f64) -> Result<(), SceneError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(SceneError::Negative {
            field: field(),
            value,
        })
    }
}

/// Why the amplitudes stop at [`MAX_AMPLITUDE`] and the decays in [`GAMMA_RANGE`].
const OVERFLOW_REASON: &str = "beyond it the products of the field's terms (β γ², α γ², σ x²) overflow f64 or its critical points cannot be resolved";

fn in_range(
    field: impl FnOnce() -> String,
    value: f64,
    (min, max): (f64, f64),
    reason: &'static str,
) -> Result<(), SceneError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else if min <= f64::MIN_POSITIVE && value >= min {
        // The sign was checked first: only the upper bound can fail, so say just that.
        Err(SceneError::AboveMaximum {
            field: field(),
            value,
            max,
            reason,
        })
    } else {
        Err(SceneError::OutOfRange {
            field: field(),
            value,
            min,
            max,
            reason,
        })
    }
}

/// Positive and finite (the sign message), then within `range` (the range message).
fn positive_in(
    field: impl Fn() -> String,
    value: f64,
    range: (f64, f64),
    reason: &'static str,
) -> Result<(), SceneError> {
    positive(&field, value)?;
    in_range(field, value, range, reason)
}

/// Zero or more and finite (the sign message), then at most `max` (the range message).
fn non_negative_to(
    field: impl Fn() -> String,
    value: f64,
    max: f64,
    reason: &'static str,
) -> Result<(), SceneError> {
    non_negative(&field, value)?;
    in_range(field, value, (0.0, max), reason)
}

fn coordinate(field: impl Fn() -> String, p: DVec2) -> Result<(), SceneError> {
    for (axis, value) in [(0, p.x), (1, p.y)] {
        if !(value.is_finite() && value.abs() <= MAX_COORDINATE) {
            return Err(SceneError::BadCoordinate {
                field: format!("{}[{axis}]", field()),
                value,
            });
        }
    }
    Ok(())
}

/// An obstacle's motion: a finite velocity of at most [`MAX_ROBOT_RATE`], or 1 to
/// [`MAX_WAYPOINTS`] waypoints in the world and a speed in (0, [`MAX_ROBOT_RATE`]].
fn validate_motion(i: usize, motion: &Motion) -> Result<(), SceneError> {
    let reason = "faster than anything a control tick can follow";
    match motion {
        Motion::Velocity(velocity) => {
            for (axis, value) in [(0, velocity.x), (1, velocity.y)] {
                in_range(
                    || format!("obstacles[{i}].motion.velocity[{axis}]"),
                    value,
                    (-MAX_ROBOT_RATE, MAX_ROBOT_RATE),
                    reason,
                )?;
            }
        }
        Motion::Waypoints { points, speed, .. } => {
            if points.is_empty() || points.len() > MAX_WAYPOINTS {
                return Err(SceneError::OutOfRange {
                    field: format!("obstacles[{i}].motion.waypoints"),
                    value: points.len() as f64,
                    min: 1.0,
                    max: MAX_WAYPOINTS as f64,
                    reason: "the number of waypoints",
                });
            }
            for (k, point) in points.iter().enumerate() {
                coordinate(|| format!("obstacles[{i}].motion.waypoints[{k}]"), *point)?;
            }
            positive_in(
                || format!("obstacles[{i}].motion.speed"),
                *speed,
                (f64::MIN_POSITIVE, MAX_ROBOT_RATE),
                reason,
            )?;
        }
    }
    Ok(())
}

/// Refuses a scene, or a part of one, written as a JSON array: serde would read a struct from
/// one, so `[[[1, 2]]]` would otherwise be a scene.
fn check_objects(value: &serde_json::Value) -> Result<(), SceneError> {
    use serde_json::Value;
    let must_be_object = |field: String, value: &Value| match value {
        Value::Object(_) => Ok(()),
        other => Err(SceneError::Syntax {
            field,
            message: format!("must be a JSON object, got {}", json_kind(other)),
        }),
    };
    must_be_object("scene".to_owned(), value)?;
    for key in ["goal", "robot", "region"] {
        if let Some(part) = value.get(key)
            && !part.is_null()
        {
            must_be_object(key.to_owned(), part)?;
        }
    }
    for key in ["obstacles", "attractors"] {
        if let Some(Value::Array(items)) = value.get(key) {
            for (i, item) in items.iter().enumerate() {
                must_be_object(format!("{key}[{i}]"), item)?;
            }
        }
    }
    Ok(())
}

fn json_kind(value: &serde_json::Value) -> &'static str {
    use serde_json::Value;
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

impl Scene {
    /// The paper's test-1 scene (Section 3: y_s = 0.05 m, α_a = 0.8 α̃), from [`crate::paper`]:
    /// what a scene file that gives only the goal's, the obstacle's and the attractor's
    /// positions and `alpha_ratio` reads as.
    ///
    /// It equals the preset `paper-test1` (`assets/scenes/paper-test1.json`) in every field but
    /// `robot.heading`. The paper gives no start heading (eq. (24) only starts the robot at
    /// rest), so this scene leaves it out as the scene file's default does (`None`: the robot
    /// starts facing −∇U_t), while the preset files spell every field out and pin it to 0 (+x,
    /// towards the goal), so that a file's path does not depend on that default. Tests in
    /// `tests/it/scene_contract.rs` hold the three together.
    pub fn paper_default() -> Self {
        Self {
            goal: Goal {
                position: paper::GOAL,
                sigma: paper::SIGMA,
            },
            obstacles: vec![Obstacle::disc(paper::OBSTACLE_POSITION)],
            attractors: vec![Attractor {
                position: paper::ATTRACTOR_POSITION,
                gamma: paper::ATTRACTOR_GAMMA,
                alpha: None,
                alpha_ratio: Some(paper::ALPHA_RATIO),
                attached_to: None,
            }],
            zero_threshold: paper::ZERO_THRESHOLD,
            robot: Robot::default(),
            region: None,
        }
    }

    /// Parses and validates a scene file.
    ///
    /// Errors name the field, e.g. `obstacles[0].gamma: must be a finite number greater than zero, got -1`.
    /// Text over [`MAX_SCENE_BYTES`] is refused unread; a UTF-8 byte-order mark is skipped; the
    /// scene and each of its parts must be JSON objects. Echoed user text (an unknown key) has
    /// its control characters escaped and is cut to a readable length.
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        if text.len() > MAX_SCENE_BYTES {
            return Err(SceneError::TooLarge { bytes: text.len() });
        }
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if text.trim().is_empty() {
            return Err(SceneError::Syntax {
                field: "scene".to_owned(),
                message: crate::text::EMPTY_TEXT.to_owned(),
            });
        }
        // A text that is not an object is refused for what it is before serde reads it: serde
        // reads a struct from an array, and a deep or cut-short one would be refused at a
        // path inside it (`[0][0]: …`).
        if !text.trim_start().starts_with('{') {
            let message = match serde_json::from_str::<serde_json::Value>(text) {
                Ok(value) => format!("must be a JSON object, got {}", json_kind(&value)),
                Err(_) if text.trim_start().starts_with('[') => {
                    "must be a JSON object, got an array".to_owned()
                }
                Err(_) => crate::text::NOT_JSON_TEXT.to_owned(),
            };
            return Err(SceneError::Syntax {
                field: "scene".to_owned(),
                message,
            });
        }
        let mut deserializer = serde_json::Deserializer::from_str(text);
        let typed: Result<Self, _> = serde_path_to_error::deserialize(&mut deserializer);
        // Well-formed JSON of the wrong shape (`[1, 2]`) is refused for its shape: serde's
        // words for it ("expected struct Goal") name no field of the file.
        // Lists nested past serde's limit are refused for that, at the scene: else serde would
        // read a struct from the first of them and name a path deep inside (`[0][0][0]: …`).
        if typed.is_err() {
            match serde_json::from_str::<serde_json::Value>(text) {
                Ok(value) => check_objects(&value)?,
                Err(error) if error.to_string().starts_with("recursion limit exceeded") => {
                    return Err(SceneError::Syntax {
                        field: "scene".to_owned(),
                        message: sanitize_message(&error.to_string()),
                    });
                }
                Err(_) => {}
            }
        }
        let scene = typed.map_err(|error| {
            // serde_path_to_error writes `?` for a segment it could not name (e.g. at EOF).
            let path = error.path().to_string().replace(".?", "").replace('?', "");
            let field = if path == "." || path.is_empty() {
                "scene".to_owned()
            } else {
                sanitize(&path, crate::text::MAX_ECHOED_CHARS)
            };
            let message = error.into_inner().to_string();
            SceneError::Syntax {
                field,
                message: sanitize_message(
                    &crate::text::plain_type_error(&message)
                        .unwrap_or_else(|| crate::text::plain_place(&message)),
                ),
            }
        })?;
        deserializer.end().map_err(|error| SceneError::Syntax {
            field: "scene".to_owned(),
            message: sanitize_message(&error.to_string()),
        })?;
        // serde also reads a struct from a JSON array (`[[[1, 2]]]` would be a scene); refuse it.
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|error| SceneError::Syntax {
                field: "scene".to_owned(),
                message: sanitize_message(&error.to_string()),
            })?;
        check_objects(&value)?;
        scene.validate()?;
        Ok(scene)
    }

    /// [`Scene::from_json`] for raw bytes, as read from a file, standard input or an upload:
    /// refuses more than [`MAX_SCENE_BYTES`] and text that is not UTF-8, with the byte offset.
    pub fn from_json_bytes(bytes: &[u8]) -> Result<Self, SceneError> {
        if bytes.len() > MAX_SCENE_BYTES {
            return Err(SceneError::TooLarge { bytes: bytes.len() });
        }
        let text = std::str::from_utf8(bytes).map_err(|error| SceneError::Syntax {
            field: "scene".to_owned(),
            message: format!(
                "not UTF-8 text (invalid byte at offset {})",
                error.valid_up_to()
            ),
        })?;
        Self::from_json(text)
    }

    /// Serialises the scene as pretty JSON in the scene-file schema. This cannot fail (see
    /// [`Scene::to_json`]).
    pub fn to_json_pretty(&self) -> String {
        serde_json::to_string_pretty(self).expect(SCENE_SERIALISES)
    }

    /// Serialises the scene as compact JSON in the scene-file schema.
    ///
    /// This cannot fail: a scene is structs, vectors and options of `f64` (points as
    /// two-element arrays), with derived `Serialize`, no maps and no custom serialiser; serde_json
    /// writes a non-finite float (possible only in a scene built in code, never in a valid one)
    /// as `null` rather than failing.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect(SCENE_SERIALISES)
    }

    /// Checks every value; the first problem found is returned, naming its field.
    pub fn validate(&self) -> Result<(), SceneError> {
        self.resolved_alphas().map(|_| ())
    }

    /// Validates the scene and resolves each attractor's absolute α_a (from `alpha_ratio` when
    /// given that way). The result has one entry per attractor, in order.
    pub fn resolved_alphas(&self) -> Result<Vec<f64>, SceneError> {
        self.validate_goal()?;
        self.validate_counts()?;
        self.validate_obstacles()?;
        positive_in(
            || "zero_threshold".to_owned(),
            self.zero_threshold,
            (f64::MIN_POSITIVE, MAX_ZERO_THRESHOLD),
            "a larger s_ε leaves no active region to any term",
        )?;
        self.validate_robot()?;
        self.validate_region()?;
        self.attractors
            .iter()
            .enumerate()
            .map(|(i, attractor)| self.resolved_alpha(i, attractor))
            .collect()
    }

    /// The goal: a finite position, and σ within [`SIGMA_RANGE`].
    fn validate_goal(&self) -> Result<(), SceneError> {
        coordinate(|| "goal.position".to_owned(), self.goal.position)?;
        positive_in(
            || "goal.sigma".to_owned(),
            self.goal.sigma,
            SIGMA_RANGE,
            OVERFLOW_REASON,
        )
    }

    /// At most [`MAX_OBSTACLES`] obstacles and [`MAX_ATTRACTORS`] attractors.
    fn validate_counts(&self) -> Result<(), SceneError> {
        if self.obstacles.len() > MAX_OBSTACLES {
            return Err(SceneError::TooMany {
                field: "obstacles".to_owned(),
                count: self.obstacles.len(),
                max: MAX_OBSTACLES,
            });
        }
        if self.attractors.len() > MAX_ATTRACTORS {
            return Err(SceneError::TooMany {
                field: "attractors".to_owned(),
                count: self.attractors.len(),
                max: MAX_ATTRACTORS,
            });
        }
        Ok(())
    }

    /// Each obstacle's position, radius, β_o and γ_o.
    fn validate_obstacles(&self) -> Result<(), SceneError> {
        for (i, obstacle) in self.obstacles.iter().enumerate() {
            let key = match obstacle.shape {
                Shape::Disc(_) => "position",
                Shape::Wall(_) => "wall",
                Shape::Polygon(_) => "polygon",
            };
            if let Shape::Polygon(vertices) = &obstacle.shape
                && vertices.len() > MAX_POLYGON_VERTICES
            {
                return Err(SceneError::TooMany {
                    field: format!("obstacles[{i}].polygon"),
                    count: vertices.len(),
                    max: MAX_POLYGON_VERTICES,
                });
            }
            for (k, point) in obstacle.shape.points().iter().enumerate() {
                coordinate(
                    || match obstacle.shape {
                        Shape::Disc(_) => format!("obstacles[{i}].position"),
                        _ => format!("obstacles[{i}].{key}[{k}]"),
                    },
                    *point,
                )?;
            }
            obstacle
                .shape
                .check()
                .map_err(|problem| SceneError::BadShape {
                    field: format!("obstacles[{i}].{key}"),
                    problem,
                })?;
            non_negative_to(
                || format!("obstacles[{i}].radius"),
                obstacle.radius,
                MAX_COORDINATE,
                "a larger body does not fit in the world",
            )?;
            if let Some(motion) = &obstacle.motion {
                validate_motion(i, motion)?;
            }
            positive_in(
                || format!("obstacles[{i}].beta"),
                obstacle.beta,
                (f64::MIN_POSITIVE, MAX_AMPLITUDE),
                OVERFLOW_REASON,
            )?;
            positive_in(
                || format!("obstacles[{i}].gamma"),
                obstacle.gamma,
                GAMMA_RANGE,
                OVERFLOW_REASON,
            )?;
        }
        Ok(())
    }

    /// The optional `region`: finite corners, at least [`MIN_REGION_SIDE`] each way.
    fn validate_region(&self) -> Result<(), SceneError> {
        if let Some(region) = &self.region {
            coordinate(|| "region.min".to_owned(), region.min)?;
            coordinate(|| "region.max".to_owned(), region.max)?;
            let size = region.size();
            if !(size.x >= MIN_REGION_SIDE && size.y >= MIN_REGION_SIDE) {
                return Err(SceneError::EmptyRegion);
            }
        }
        Ok(())
    }

    /// Validates attractor `i` and resolves its absolute α_a: exactly one of `alpha` and
    /// `alpha_ratio` must be given.
    fn resolved_alpha(&self, i: usize, attractor: &Attractor) -> Result<f64, SceneError> {
        coordinate(|| format!("attractors[{i}].position"), attractor.position)?;
        if let Some(obstacle) = attractor.attached_to
            && obstacle >= self.obstacles.len()
        {
            return Err(SceneError::NoSuchObstacle {
                field: format!("attractors[{i}].attached_to"),
                index: obstacle,
                count: self.obstacles.len(),
            });
        }
        positive_in(
            || format!("attractors[{i}].gamma"),
            attractor.gamma,
            GAMMA_RANGE,
            OVERFLOW_REASON,
        )?;
        match (attractor.alpha, attractor.alpha_ratio) {
            (Some(_), Some(_)) => Err(SceneError::BothIntensities {
                field: format!("attractors[{i}]"),
            }),
            (None, None) => Err(SceneError::MissingIntensity {
                field: format!("attractors[{i}]"),
            }),
            (Some(alpha), None) => {
                non_negative_to(
                    || format!("attractors[{i}].alpha"),
                    alpha,
                    MAX_AMPLITUDE,
                    OVERFLOW_REASON,
                )?;
                Ok(alpha)
            }
            (None, Some(ratio)) => self.alpha_from_ratio(i, attractor, ratio),
        }
    }

    /// α_a = `ratio` × α̃ for attractor `i`, given as `alpha_ratio`; an error where α̃ does not
    /// exist (condition (18) fails) or α_a leaves the amplitude limit.
    fn alpha_from_ratio(
        &self,
        i: usize,
        attractor: &Attractor,
        ratio: f64,
    ) -> Result<f64, SceneError> {
        non_negative_to(
            || format!("attractors[{i}].alpha_ratio"),
            ratio,
            MAX_ALPHA_RATIO,
            "a larger ratio makes α_a overflow the field's range",
        )?;
        let x_prime = attractor.position.distance(self.goal.position);
        let bound = bounds::SaddleBound::new(self.goal.sigma, x_prime, attractor.gamma)
            .ok_or_else(|| SceneError::NoAlphaTilde {
                field: format!("attractors[{i}].alpha_ratio"),
                x_prime,
                limit: bounds::condition_18_limit(attractor.gamma),
            })?;
        let alpha = ratio * bound.alpha_tilde;
        if alpha > MAX_AMPLITUDE {
            return Err(SceneError::AboveMaximum {
                field: format!("attractors[{i}].alpha_ratio"),
                value: ratio,
                max: MAX_AMPLITUDE / bound.alpha_tilde,
                reason: "α_a = alpha_ratio × α̃ must stay within the amplitude limit",
            });
        }
        Ok(alpha)
    }

    fn validate_robot(&self) -> Result<(), SceneError> {
        let robot = &self.robot;
        coordinate(|| "robot.start".to_owned(), robot.start)?;
        if let Some(heading) = robot.heading
            && !(heading.is_finite() && heading.abs() <= 1e6)
        {
            return Err(SceneError::OutOfRange {
                field: "robot.heading".to_owned(),
                value: heading,
                min: -1e6,
                max: 1e6,
                reason: "an angle in radians",
            });
        }
        non_negative_to(
            || "robot.radius".to_owned(),
            robot.radius,
            MAX_COORDINATE,
            "a larger robot does not fit in the world",
        )?;
        let rate_reason = "beyond it one control tick crosses the whole world";
        positive_in(
            || "robot.max_acceleration".to_owned(),
            robot.max_acceleration,
            (f64::MIN_POSITIVE, MAX_ROBOT_RATE),
            rate_reason,
        )?;
        positive_in(
            || "robot.max_speed".to_owned(),
            robot.max_speed,
            (f64::MIN_POSITIVE, MAX_ROBOT_RATE),
            rate_reason,
        )?;
        non_negative_to(
            || "robot.heading_gain".to_owned(),
            robot.heading_gain,
            MAX_HEADING_GAIN,
            "a larger gain only turns the robot faster than one tick can show",
        )?;
        positive_in(
            || "robot.control_rate".to_owned(),
            robot.control_rate,
            CONTROL_RATE_RANGE,
            "slower control is no longer a controller, faster only costs ticks",
        )?;
        positive_in(
            || "robot.goal_tolerance".to_owned(),
            robot.goal_tolerance,
            (f64::MIN_POSITIVE, MAX_COORDINATE),
            "a larger tolerance does not fit in the world",
        )?;
        if let Some(range) = robot.sensing_range {
            positive_in(
                || "robot.sensing_range".to_owned(),
                range,
                (f64::MIN_POSITIVE, MAX_COORDINATE),
                "a larger range sees the whole world",
            )?;
        }
        non_negative_to(
            || "robot.sensor_noise".to_owned(),
            robot.sensor_noise,
            MAX_SENSOR_NOISE,
            "a larger error says nothing of where the obstacle is",
        )?;
        positive(|| "robot.max_time".to_owned(), robot.max_time)?;
        let ticks = robot.max_time * robot.control_rate;
        if ticks > MAX_CONTROL_TICKS {
            return Err(SceneError::TooManyTicks { ticks });
        }
        let cost = self.tick_cost();
        if ticks * cost > MAX_RUN_WORK {
            return Err(SceneError::TooMuchRunWork {
                ticks,
                cost,
                max: (MAX_RUN_WORK / cost).floor(),
            });
        }
        Ok(())
    }

    /// What one control tick of a run costs, in term evaluations (the unit of
    /// [`MAX_RUN_WORK`]): one per disc, wall and attractor; a polygon 1 + half its vertices;
    /// with moving obstacles each of those again (the field is moved at each tick), and with
    /// limited sensing once more (the field the robot senses). At most 128 for a scene of discs.
    pub fn tick_cost(&self) -> f64 {
        let terms: f64 = self
            .obstacles
            .iter()
            .map(|o| match &o.shape {
                Shape::Polygon(vertices) => 1.0 + vertices.len().div_ceil(2) as f64,
                _ => 1.0,
            })
            .sum::<f64>()
            + self.attractors.len() as f64;
        let copies = 1.0
            + f64::from(u8::from(self.is_dynamic()))
            + f64::from(u8::from(crate::sim::is_limited(&self.robot)));
        (terms * copies).max(1.0)
    }

    /// The obstacles (indices, ascending) whose body, where the scene places it (at t = 0),
    /// comes closer to `p` than the robot's radius: a robot centred at `p` would overlap them,
    /// as the run's collision test counts it. Empty when `p` is clear.
    pub fn obstacles_overlapping_robot_at(&self, p: DVec2) -> Vec<usize> {
        self.obstacles_within(p, self.robot.radius, |_| true)
    }

    /// The still obstacles (indices, ascending) that a robot anywhere within the goal tolerance
    /// of x_d would overlap: their body comes closer to x_d than the robot's radius less the
    /// tolerance. With any, no run reaches the goal; a moving obstacle may clear it later and is
    /// left out.
    pub fn obstacles_blocking_goal(&self) -> Vec<usize> {
        let reach = self.robot.radius - self.robot.goal_tolerance;
        self.obstacles_within(self.goal.position, reach, |o| o.motion.is_none())
    }

    /// The obstacles of `kind` whose body comes closer to `p` than `distance`, ascending.
    fn obstacles_within(
        &self,
        p: DVec2,
        distance: f64,
        kind: impl Fn(&Obstacle) -> bool,
    ) -> Vec<usize> {
        self.obstacles
            .iter()
            .enumerate()
            .filter(|(_, o)| kind(o) && o.gap(p) < distance)
            .map(|(index, _)| index)
            .collect()
    }

    /// Whether some obstacle moves (and with it the field, U_t(x, t)).
    pub fn is_dynamic(&self) -> bool {
        self.obstacles.iter().any(|o| o.motion.is_some())
    }

    /// The scene frozen at time `t`: every moving obstacle where it is then, and every attractor
    /// attached to one moved with it, all of them still; an attached attractor given by
    /// `alpha_ratio` keeps the α_a it has at time 0 (as an absolute `alpha`), so that the field
    /// at `t` is the one a run meets. A still scene is returned as it is. `self` must be valid.
    pub fn frozen_at(&self, t: f64) -> Result<Self, SceneError> {
        if !self.is_dynamic() {
            return Ok(self.clone());
        }
        let alphas = self.resolved_alphas()?;
        let displacements: Vec<DVec2> = self.obstacles.iter().map(|o| o.displacement(t)).collect();
        let mut frozen = self.clone();
        for (obstacle, d) in frozen.obstacles.iter_mut().zip(&displacements) {
            if obstacle.motion.take().is_some() {
                obstacle.shape = obstacle.shape.translated(*d);
            }
        }
        for (attractor, alpha) in frozen.attractors.iter_mut().zip(alphas) {
            if let Some(k) = attractor.attached_to.take() {
                attractor.position += displacements[k];
                attractor.alpha = Some(alpha);
                attractor.alpha_ratio = None;
            }
        }
        Ok(frozen)
    }

    /// The region for analysis and plots: `region` when given, otherwise the bounding box of the
    /// goal, the start, the obstacles (with their physical discs) and the attractors, grown by a
    /// margin of 25% of its larger side, and at least 0.5 m.
    pub fn default_region(&self) -> Region {
        if let Some(region) = self.region {
            return region;
        }
        let mut min = self.goal.position.min(self.robot.start);
        let mut max = self.goal.position.max(self.robot.start);
        for obstacle in &self.obstacles {
            let (lo, hi) = obstacle.shape.bounds();
            min = min.min(lo - DVec2::splat(obstacle.radius));
            max = max.max(hi + DVec2::splat(obstacle.radius));
        }
        for attractor in &self.attractors {
            min = min.min(attractor.position);
            max = max.max(attractor.position);
        }
        let size = max - min;
        let margin = (0.25 * size.max_element()).max(0.5);
        Region { min, max }.expanded(margin)
    }
}
