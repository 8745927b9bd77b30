//! The scene model: the scene-file contract (serde), its defaults (the paper's values) and its
//! validation into typed errors that name the offending field.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::bounds;

/// The most obstacles a scene may hold; larger scenes are rejected as too large.
pub const MAX_OBSTACLES: usize = 64;
/// The most local attractors a scene may hold; larger scenes are rejected as too large.
pub const MAX_ATTRACTORS: usize = 64;
/// The most control ticks one simulation may take (`robot.max_time × robot.control_rate`).
pub const MAX_CONTROL_TICKS: f64 = 2.0e6;
/// The largest coordinate magnitude accepted, in metres.
pub const MAX_COORDINATE: f64 = 1.0e4;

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

/// A disc obstacle with its Gaussian repulsive potential, eq. (2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// x_o, in metres.
    pub position: DVec2,
    /// The physical radius R_c of the disc, in metres.
    #[serde(default = "default_obstacle_radius")]
    pub radius: f64,
    /// β_o > 0, the peak of the Gaussian.
    #[serde(default = "default_beta")]
    pub beta: f64,
    /// γ_o > 0, the decay of the Gaussian, in 1/m².
    #[serde(default = "default_obstacle_gamma")]
    pub gamma: f64,
}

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
}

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

impl Default for Robot {
    fn default() -> Self {
        Self {
            start: DVec2::new(0.0, 0.05),
            heading: None,
            radius: 0.105,
            max_acceleration: 0.15,
            max_speed: 0.1,
            heading_gain: 5.0,
            control_rate: 30.0,
            goal_tolerance: 0.01,
            max_time: 300.0,
        }
    }
}

fn default_zero_threshold() -> f64 {
    0.01
}
fn default_sigma() -> f64 {
    0.5
}
fn default_obstacle_radius() -> f64 {
    0.135
}
fn default_beta() -> f64 {
    1.0
}
fn default_obstacle_gamma() -> f64 {
    80.35
}
fn default_attractor_gamma() -> f64 {
    17.02
}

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
    #[error("{field}: must be a finite number greater than zero, got {value}")]
    NotPositive {
        /// The field's path.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// A value that must be a finite number of zero or more is not.
    #[error("{field}: must be a finite number of zero or more, got {value}")]
    Negative {
        /// The field's path.
        field: String,
        /// The rejected value.
        value: f64,
    },
    /// A coordinate is not finite or is absurdly large.
    #[error("{field}: must be a finite coordinate within ±{MAX_COORDINATE} m, got {value}")]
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
         (x'_a = {x_prime:.4} m is not above √(27/(4γ_a)) = {limit:.4} m); give an absolute `alpha`"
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
    /// The region is empty or inverted.
    #[error("region: `min` must be below `max` in both x and y")]
    EmptyRegion,
    /// The simulation would take too many control ticks.
    #[error(
        "robot.max_time: max_time × control_rate = {ticks} control ticks, more than the limit of {MAX_CONTROL_TICKS}"
    )]
    TooManyTicks {
        /// The number of control ticks asked for.
        ticks: f64,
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
            | Self::TooMany { field, .. } => field,
            Self::EmptyRegion => "region",
            Self::TooManyTicks { .. } => "robot.max_time",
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

impl Scene {
    /// The paper's test-1 scene (y_s = 0.05 m, α_a = 0.8 α̃).
    pub fn paper_default() -> Self {
        Self {
            goal: Goal {
                position: DVec2::new(2.5, 0.0),
                sigma: 0.5,
            },
            obstacles: vec![Obstacle {
                position: DVec2::new(1.25, 0.0),
                radius: 0.135,
                beta: 1.0,
                gamma: 80.35,
            }],
            attractors: vec![Attractor {
                position: DVec2::new(0.64, -0.46),
                gamma: 17.02,
                alpha: None,
                alpha_ratio: Some(0.8),
            }],
            zero_threshold: 0.01,
            robot: Robot::default(),
            region: None,
        }
    }

    /// Parses and validates a scene file.
    ///
    /// Errors name the field, e.g. `obstacles[0].gamma: must be a finite number greater than zero, got -1`.
    pub fn from_json(text: &str) -> Result<Self, SceneError> {
        let mut deserializer = serde_json::Deserializer::from_str(text);
        let scene: Self = serde_path_to_error::deserialize(&mut deserializer).map_err(|error| {
            // serde_path_to_error writes `?` for a segment it could not name (e.g. at EOF).
            let path = error.path().to_string().replace(".?", "").replace('?', "");
            let field = if path == "." || path.is_empty() {
                "scene".to_owned()
            } else {
                path
            };
            SceneError::Syntax {
                field,
                message: error.into_inner().to_string(),
            }
        })?;
        deserializer.end().map_err(|error| SceneError::Syntax {
            field: "scene".to_owned(),
            message: error.to_string(),
        })?;
        scene.validate()?;
        Ok(scene)
    }

    /// Serialises the scene as pretty JSON in the scene-file schema.
    pub fn to_json_pretty(&self) -> String {
        // Serialising plain data with finite floats cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Serialises the scene as compact JSON in the scene-file schema.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Checks every value; the first problem found is returned, naming its field.
    pub fn validate(&self) -> Result<(), SceneError> {
        self.resolved_alphas().map(|_| ())
    }

    /// Validates the scene and resolves each attractor's absolute α_a (from `alpha_ratio` when
    /// given that way). The result has one entry per attractor, in order.
    pub fn resolved_alphas(&self) -> Result<Vec<f64>, SceneError> {
        coordinate(|| "goal.position".to_owned(), self.goal.position)?;
        positive(|| "goal.sigma".to_owned(), self.goal.sigma)?;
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
        for (i, obstacle) in self.obstacles.iter().enumerate() {
            coordinate(|| format!("obstacles[{i}].position"), obstacle.position)?;
            non_negative(|| format!("obstacles[{i}].radius"), obstacle.radius)?;
            positive(|| format!("obstacles[{i}].beta"), obstacle.beta)?;
            positive(|| format!("obstacles[{i}].gamma"), obstacle.gamma)?;
        }
        positive(|| "zero_threshold".to_owned(), self.zero_threshold)?;
        let robot = &self.robot;
        coordinate(|| "robot.start".to_owned(), robot.start)?;
        if let Some(heading) = robot.heading
            && !heading.is_finite()
        {
            return Err(SceneError::BadCoordinate {
                field: "robot.heading".to_owned(),
                value: heading,
            });
        }
        non_negative(|| "robot.radius".to_owned(), robot.radius)?;
        positive(
            || "robot.max_acceleration".to_owned(),
            robot.max_acceleration,
        )?;
        positive(|| "robot.max_speed".to_owned(), robot.max_speed)?;
        non_negative(|| "robot.heading_gain".to_owned(), robot.heading_gain)?;
        positive(|| "robot.control_rate".to_owned(), robot.control_rate)?;
        positive(|| "robot.goal_tolerance".to_owned(), robot.goal_tolerance)?;
        positive(|| "robot.max_time".to_owned(), robot.max_time)?;
        let ticks = robot.max_time * robot.control_rate;
        if ticks > MAX_CONTROL_TICKS {
            return Err(SceneError::TooManyTicks { ticks });
        }
        if let Some(region) = &self.region {
            coordinate(|| "region.min".to_owned(), region.min)?;
            coordinate(|| "region.max".to_owned(), region.max)?;
            if !(region.min.x < region.max.x && region.min.y < region.max.y) {
                return Err(SceneError::EmptyRegion);
            }
        }
        let mut alphas = Vec::with_capacity(self.attractors.len());
        for (i, attractor) in self.attractors.iter().enumerate() {
            coordinate(|| format!("attractors[{i}].position"), attractor.position)?;
            positive(|| format!("attractors[{i}].gamma"), attractor.gamma)?;
            let alpha = match (attractor.alpha, attractor.alpha_ratio) {
                (Some(_), Some(_)) => {
                    return Err(SceneError::BothIntensities {
                        field: format!("attractors[{i}]"),
                    });
                }
                (None, None) => {
                    return Err(SceneError::MissingIntensity {
                        field: format!("attractors[{i}]"),
                    });
                }
                (Some(alpha), None) => {
                    non_negative(|| format!("attractors[{i}].alpha"), alpha)?;
                    alpha
                }
                (None, Some(ratio)) => {
                    non_negative(|| format!("attractors[{i}].alpha_ratio"), ratio)?;
                    let x_prime = attractor.position.distance(self.goal.position);
                    let bound = bounds::SaddleBound::new(self.goal.sigma, x_prime, attractor.gamma)
                        .ok_or_else(|| SceneError::NoAlphaTilde {
                            field: format!("attractors[{i}].alpha_ratio"),
                            x_prime,
                            limit: bounds::condition_18_limit(attractor.gamma),
                        })?;
                    ratio * bound.alpha_tilde
                }
            };
            alphas.push(alpha);
        }
        Ok(alphas)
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
            min = min.min(obstacle.position - DVec2::splat(obstacle.radius));
            max = max.max(obstacle.position + DVec2::splat(obstacle.radius));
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
