//! The per-obstacle and per-attractor analysis and the full report that `apf analyze` prints and
//! the viewer shows.

use glam::DVec2;
use serde::Serialize;

use crate::bounds::{self, SaddleBound};
use crate::field::Field;
use crate::scene::{Region, Scene, SceneError};
use crate::shape::Shape;

use super::critical_points::{
    CoarseGrid, CriticalPoint, CriticalPoints, SearchOptions, find_critical_points,
};
use super::onset::OnsetOptions;
use super::onset_search::OnsetSearch;
use super::table1::{Table1Step, table1};

/// What the analysis says about one obstacle.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ObstacleReport {
    /// x_o of a disc; the anchor ([`Shape::anchor`]) of a wall or a polygon.
    pub position: DVec2,
    /// `wall` or `polygon` for those shapes; left out for the paper's disc.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kind: Option<&'static str>,
    /// The core that distances are measured to (not serialised: it is the scene's).
    #[serde(skip)]
    pub shape: Shape,
    /// R_o*, eq. (3); `None` when |∇U_o| never reaches s_ε.
    pub active_radius: Option<f64>,
    /// max |∇U_o| = β_o √γ_o e^{−1/2}.
    pub peak_gradient: f64,
}

/// What the analysis says about one local attractor. `None` marks a value that does not exist.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AttractorReport {
    /// x_a.
    pub position: DVec2,
    /// x'_a = ‖x_a − x_d‖.
    pub x_prime: f64,
    /// γ_a, eq. (5).
    pub gamma: f64,
    /// √(27/(4γ_a)), the bound of condition (18).
    pub condition_18_limit: f64,
    /// Condition (18): x'_a > √(27/(4γ_a)).
    pub condition_18: bool,
    /// x̃', eq. (19).
    pub x_tilde_prime: Option<f64>,
    /// α̃, eq. (20).
    pub alpha_tilde: Option<f64>,
    /// ε = x'_a − x̃'.
    pub epsilon: Option<f64>,
    /// α_a, absolute.
    pub alpha: f64,
    /// α_a / α̃.
    pub alpha_ratio: Option<f64>,
    /// The scale of this attractor's intensity: α̃, or σ x'_a² / 2 when α̃ does not exist
    /// ([`bounds::reference_alpha`]).
    pub reference_alpha: f64,
    /// R_a*, eq. (6); `None` when |∇U_a| never reaches s_ε.
    pub active_radius: Option<f64>,
    /// ε̃, eq. (21): ε if the segment x_a–x_d crosses some U_o*, else 0.
    pub epsilon_tilde: Option<f64>,
    /// Whether the segment x_a–x_d crosses any obstacle's active region U_o*.
    pub segment_crosses_obstacle: bool,
    /// Condition (8) against every obstacle: ‖x_a − x_o‖ > R_o* + ε̃. `None` when ε̃ does not exist.
    pub condition_8: Option<bool>,
    /// Condition (9): ‖x_a − x_d‖ ≥ R_a* (vacuous when there is no active region).
    pub condition_9: bool,
    /// The numeric onset of a spurious minimum with obstacles included, when it was computed.
    pub numeric_alpha_onset: Option<f64>,
    /// Whether the numeric onset search ran out of its work budget: `numeric_alpha_onset` is
    /// then `null` because it is not known, not because there is none.
    pub numeric_onset_incomplete: bool,
}

/// The obstacle reports, in scene order.
pub fn obstacle_reports(field: &Field) -> Vec<ObstacleReport> {
    field
        .obstacles()
        .iter()
        .map(|o| ObstacleReport {
            position: o.shape.anchor(),
            kind: match o.shape {
                Shape::Disc(_) => None,
                Shape::Wall(_) => Some("wall"),
                Shape::Polygon(_) => Some("polygon"),
            },
            shape: o.shape.clone(),
            active_radius: bounds::active_radius(
                o.gaussian.amplitude,
                o.gaussian.gamma,
                field.zero_threshold(),
            ),
            peak_gradient: o.gaussian.peak_gradient(),
        })
        .collect()
}

/// The attractor reports (without the numeric onset), in scene order.
pub fn attractor_reports(field: &Field) -> Vec<AttractorReport> {
    let obstacles = obstacle_reports(field);
    let goal = field.goal();
    field
        .attractors()
        .iter()
        .map(|a| {
            let alpha = -a.amplitude;
            let x_prime = a.center.distance(goal);
            let bound = SaddleBound::new(field.sigma(), x_prime, a.gamma);
            let crosses = obstacles.iter().any(|o| {
                o.active_radius
                    .is_some_and(|r| o.shape.distance_to_segment(a.center, goal) <= r)
            });
            let epsilon_tilde = if crosses {
                bound.map(|b| b.epsilon)
            } else {
                Some(0.0)
            };
            let condition_8 = epsilon_tilde.map(|eps| {
                obstacles
                    .iter()
                    .all(|o| o.shape.distance(a.center) > o.active_radius.unwrap_or(0.0) + eps)
            });
            let active_radius = bounds::active_radius(alpha, a.gamma, field.zero_threshold());
            AttractorReport {
                position: a.center,
                x_prime,
                gamma: a.gamma,
                condition_18_limit: bounds::condition_18_limit(a.gamma),
                condition_18: bounds::condition_18(x_prime, a.gamma),
                x_tilde_prime: bound.map(|b| b.x_tilde_prime),
                alpha_tilde: bound.map(|b| b.alpha_tilde),
                epsilon: bound.map(|b| b.epsilon),
                alpha,
                alpha_ratio: bound.map(|b| alpha / b.alpha_tilde),
                reference_alpha: bounds::reference_alpha(
                    field.sigma(),
                    x_prime,
                    bound.map(|b| b.alpha_tilde),
                ),
                active_radius,
                epsilon_tilde,
                segment_crosses_obstacle: crosses,
                condition_8,
                condition_9: active_radius.is_none_or(|r| x_prime >= r),
                numeric_alpha_onset: None,
                numeric_onset_incomplete: false,
            }
        })
        .collect()
}

/// What [`analyze`] computes beyond the closed forms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalysisOptions {
    /// The critical-point search.
    pub search: SearchOptions,
    /// The numeric onset per attractor; `None` skips it (it costs dozens of searches).
    pub onset: Option<OnsetOptions>,
    /// The most term evaluations the onsets of all attractors together may make. Each attractor,
    /// in order, gets an equal share of what is left (at most its own
    /// [`OnsetOptions::max_work`]), so that what one leaves unused goes to the next.
    pub onset_work: u64,
}

/// The default [`AnalysisOptions::onset_work`]: 300 M term evaluations (about 3 s on one core
/// of the project's CI machine).
pub const DEFAULT_ANALYSIS_ONSET_WORK: u64 = 300_000_000;

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            search: SearchOptions::default(),
            onset: Some(OnsetOptions::default()),
            onset_work: DEFAULT_ANALYSIS_ONSET_WORK,
        }
    }
}

/// The full analysis: the object `apf analyze` prints.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AnalysisReport {
    /// One entry per attractor, in scene order.
    pub attractors: Vec<AttractorReport>,
    /// One entry per obstacle, in scene order.
    pub obstacles: Vec<ObstacleReport>,
    /// The critical points of U_t in the region, sorted (see [`CriticalPoints::points`]).
    pub critical_points: Vec<CriticalPoint>,
    /// The lowest minimum.
    pub global_minimum: Option<DVec2>,
    /// How far the global minimum lies from x_d, in metres
    /// ([`CriticalPoints::global_minimum_offset`]); more than the goal tolerance fails Table 1's
    /// step 11, as a robot stops there.
    pub global_minimum_offset: Option<f64>,
    /// Minima other than the global one.
    pub spurious_minima: usize,
    /// A spurious minimum that the single-attractor bound does not explain: several attractors,
    /// each below its own α̃, and still a spurious minimum found numerically. It comes from the
    /// attractors' interaction.
    pub attractor_interaction: bool,
    /// #min − #saddle + #max; equal to `boundary_index` by Poincaré–Hopf when the search found
    /// everything.
    pub index_sum: i64,
    /// The winding number of ∇U_t along the region's border (1 when the goal's bowl dominates).
    pub boundary_index: i64,
    /// Whether the critical-point search ran to its end within its work budget, on a grid
    /// fine enough for every Gaussian.
    pub critical_points_complete: bool,
    /// Set when the search's finest grid was too coarse for the narrowest Gaussian
    /// ([`CriticalPoints::coarse_grid`]); left out of the JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_points_coarse_grid: Option<CoarseGrid>,
    /// The region searched.
    pub region: Region,
    /// The 11 steps of the paper's Table 1.
    pub table1: Vec<Table1Step>,
    /// The still obstacles (indices, ascending) that a robot within the goal tolerance of x_d
    /// would overlap ([`Scene::obstacles_blocking_goal`]): with any, no run can reach x_d.
    pub goal_blocked_by: Vec<usize>,
    /// The obstacles (indices, ascending) that the robot overlaps at its start
    /// ([`Scene::obstacles_overlapping_robot_at`]): a run ends in a collision at t = 0.
    pub start_blocked_by: Vec<usize>,
}

/// Validates `scene` and runs the whole analysis.
pub fn analyze(scene: &Scene, options: AnalysisOptions) -> Result<AnalysisReport, SceneError> {
    let field = Field::new(scene)?;
    Ok(analyze_field(scene, &field, options))
}

/// The whole analysis of an already validated field (`field` must be built from `scene`).
pub fn analyze_field(scene: &Scene, field: &Field, options: AnalysisOptions) -> AnalysisReport {
    let mut report = analyze_field_before_search(scene, field, options);
    let critical = find_critical_points(field, report.region, options.search);
    report.set_critical_points(scene, critical);
    report
}

/// [`analyze_field`] without the critical-point search, whose result
/// [`AnalysisReport::set_critical_points`] fills in later (the viewer spreads the search over
/// frames with a [`super::critical_points::CriticalPointSearch`]). Until then the report has no
/// critical point, `critical_points_complete` is false and Table 1's step 11 has no numeric check.
pub fn analyze_field_before_search(
    scene: &Scene,
    field: &Field,
    options: AnalysisOptions,
) -> AnalysisReport {
    let region = scene.default_region();
    let obstacles = obstacle_reports(field);
    let mut attractors = attractor_reports(field);
    if let Some(onset) = options.onset {
        let mut left = options.onset_work;
        let count = attractors.len();
        for (index, report) in attractors.iter_mut().enumerate() {
            let share = left / (count - index) as u64;
            let onset = OnsetOptions {
                max_work: onset.max_work.min(share),
                ..onset
            };
            if let Some(mut search) =
                OnsetSearch::new(field, region, index, report.alpha_tilde, onset)
            {
                report.numeric_alpha_onset = search.run_to_end();
                report.numeric_onset_incomplete = search.incomplete();
                left = left.saturating_sub(search.work_used());
            }
        }
    }
    let table1 = table1(scene, &obstacles, &attractors, None);
    AnalysisReport {
        attractor_interaction: false,
        attractors,
        obstacles,
        index_sum: 0,
        boundary_index: 1,
        critical_points_complete: false,
        critical_points_coarse_grid: None,
        global_minimum: None,
        global_minimum_offset: None,
        spurious_minima: 0,
        critical_points: Vec::new(),
        region,
        table1,
        goal_blocked_by: scene.obstacles_blocking_goal(),
        start_blocked_by: scene.obstacles_overlapping_robot_at(scene.robot.start),
    }
}

/// Whether a spurious minimum of `critical` is one that only the attractors' interaction
/// explains: there are several attractors, each below its own α̃ with every condition of the
/// bound holding ((8), (9), (18)), so that none makes a minimum alone, and a spurious minimum
/// lies within the active regions R_a* of at least two of them. A minimum outside them is the
/// obstacles' (a wall's pocket) or the goal's, not the attractors'.
pub(crate) fn interaction_explains(
    attractors: &[AttractorReport],
    critical: &CriticalPoints,
) -> bool {
    let each_alone_is_safe = attractors.iter().all(|a| {
        a.alpha_ratio.is_some_and(|r| r < 1.0)
            && a.condition_18
            && a.condition_8 != Some(false)
            && a.condition_9
    });
    let within = |p: DVec2, a: &AttractorReport| {
        a.active_radius.is_some_and(|r| p.distance(a.position) <= r)
    };
    attractors.len() > 1
        && each_alone_is_safe
        && critical
            .spurious()
            .any(|p| attractors.iter().filter(|a| within(p.position, a)).count() >= 2)
}

impl AnalysisReport {
    /// Fills in the result of the critical-point search over [`AnalysisReport::region`] of
    /// `scene` (the scene of this report), with Table 1's numeric check.
    pub fn set_critical_points(&mut self, scene: &Scene, critical: CriticalPoints) {
        self.table1 = table1(scene, &self.obstacles, &self.attractors, Some(&critical));
        self.attractor_interaction = interaction_explains(&self.attractors, &critical);
        self.index_sum = critical.index_sum();
        self.boundary_index = critical.boundary_index;
        self.critical_points_complete = critical.complete;
        self.critical_points_coarse_grid = critical.coarse_grid;
        self.global_minimum = critical.global_minimum;
        self.global_minimum_offset = critical.global_minimum_offset(scene.goal.position);
        self.spurious_minima = critical.spurious_minima;
        self.critical_points = critical.points;
    }

    /// The report as pretty JSON.
    pub fn to_json_pretty(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self)
    }
}
