//! The paper's Table 1 procedure as data: each of the 11 steps with its status, its numbers and a
//! sentence, so that the viewer and the CLI can show it.

use serde::Serialize;

use crate::scene::Scene;

use super::critical_points::CriticalPoints;
use super::report::{AttractorReport, ObstacleReport};

/// The outcome of one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StepStatus {
    /// A design choice was made; nothing to check.
    Done,
    /// The step's check holds.
    Pass,
    /// The step's check fails; the note says why.
    Fail,
    /// Nothing to do (e.g. no obstacle, no attractor).
    NotApplicable,
    /// The check could not decide: the numeric search ran out of its budget or its result is
    /// inconsistent (Poincaré–Hopf fails, no global minimum). Never shown as a pass.
    Unknown,
}

/// What a step value counts or measures, so that it is shown as such (a count as `3`, a
/// yes-or-no as `yes`, a measure as a decimal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ValueKind {
    /// A measured or designed quantity.
    Number,
    /// A whole number of things (critical points, an index).
    Count,
    /// A yes (1) or no (0).
    Flag,
}

/// A named number shown with a step. `value` is `None` where it does not exist.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepValue {
    /// The symbol, e.g. `R_o*[0]`.
    pub name: String,
    /// The number (a count or a flag as 0 or 1, see `kind`).
    pub value: Option<f64>,
    /// What it is.
    pub kind: ValueKind,
}

/// One step of Table 1.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table1Step {
    /// 1 to 11.
    pub step: u8,
    /// The paper's wording.
    pub action: &'static str,
    /// The equations or conditions used, e.g. `(18)`.
    pub equations: &'static str,
    /// The outcome.
    pub status: StepStatus,
    /// The numbers.
    pub values: Vec<StepValue>,
    /// One or two sentences: what was found, and for a failure why.
    pub note: String,
}

fn value(name: impl Into<String>, value: impl Into<Option<f64>>) -> StepValue {
    StepValue {
        kind: ValueKind::Number,
        name: name.into(),
        value: value.into(),
    }
}

fn count(name: impl Into<String>, count: f64) -> StepValue {
    StepValue {
        kind: ValueKind::Count,
        ..value(name, count)
    }
}

fn flag(name: impl Into<String>, flag: bool) -> StepValue {
    StepValue {
        kind: ValueKind::Flag,
        ..value(name, f64::from(u8::from(flag)))
    }
}

fn fmt(v: Option<f64>) -> String {
    v.map_or_else(|| "none".to_owned(), |v| format!("{v:.4}"))
}

/// Why the critical-point search cannot be trusted, if it cannot.
fn untrustworthy(found: &CriticalPoints) -> Option<String> {
    if let Some(coarse) = found.coarse_grid {
        Some(coarse.problem())
    } else if !found.complete {
        Some(
            "the critical-point search ran out of its work budget, so points may be missing"
                .to_owned(),
        )
    } else if found.global_minimum.is_none() {
        Some("the search found no minimum at all, although U_t has a global minimum".to_owned())
    } else if found.index_sum() != found.boundary_index {
        Some(format!(
            "Poincaré–Hopf fails (#min − #saddle + #max = {}, but ∇U_t winds {} time(s) around the region), so a point was missed",
            found.index_sum(),
            found.boundary_index
        ))
    } else if found.count(super::CriticalKind::Degenerate) > 0 {
        Some(format!(
            "{} degenerate critical point(s) (a zero eigenvalue) cannot be classified",
            found.count(super::CriticalKind::Degenerate)
        ))
    } else {
        None
    }
}

/// Builds the 11 steps. `critical` adds the numeric check of U_t to step 11.
pub fn table1(
    scene: &Scene,
    obstacles: &[ObstacleReport],
    attractors: &[AttractorReport],
    critical: Option<&CriticalPoints>,
) -> Vec<Table1Step> {
    vec![
        step1_start_and_goal(scene),
        step2_sigma(scene),
        step3_obstacles(scene),
        step4_obstacle_gains(scene),
        step5_active_radii(scene, obstacles),
        step6_attractors_outside(obstacles, attractors),
        step7_condition_18(attractors),
        step8_alpha_below_bound(attractors),
        step9_condition_8(scene, attractors),
        step10_condition_9(attractors),
        step11_total_potential(scene, attractors, critical),
    ]
}

/// Step 1: the start x_s and the goal x_d.
fn step1_start_and_goal(scene: &Scene) -> Table1Step {
    let start = scene.robot.start;
    let goal = scene.goal.position;
    Table1Step {
        step: 1,
        action: "define x_s and x_d",
        equations: "",
        status: StepStatus::Done,
        values: vec![
            value("x_s.x", start.x),
            value("x_s.y", start.y),
            value("x_d.x", goal.x),
            value("x_d.y", goal.y),
        ],
        note: format!(
            "Start at ({:.3}, {:.3}) m, goal at ({:.3}, {:.3}) m.",
            start.x, start.y, goal.x, goal.y
        ),
    }
}

/// Step 2: the goal's gain σ.
fn step2_sigma(scene: &Scene) -> Table1Step {
    Table1Step {
        step: 2,
        action: "choose σ",
        equations: "(1)",
        status: StepStatus::Done,
        values: vec![value("σ", scene.goal.sigma)],
        note: format!("The goal's quadratic gain is σ = {}.", scene.goal.sigma),
    }
}

/// Step 3: each obstacle's centre and physical radius.
fn step3_obstacles(scene: &Scene) -> Table1Step {
    let no_obstacle = scene.obstacles.is_empty();
    Table1Step {
        step: 3,
        action: "identify the obstacle x_o, R_o",
        equations: "",
        status: if no_obstacle {
            StepStatus::NotApplicable
        } else {
            StepStatus::Done
        },
        values: scene
            .obstacles
            .iter()
            .enumerate()
            .flat_map(|(i, o)| {
                [
                    value(format!("x_o.x[{i}]"), o.position().x),
                    value(format!("x_o.y[{i}]"), o.position().y),
                    value(format!("R_c[{i}]"), o.radius),
                ]
            })
            .collect(),
        note: if no_obstacle {
            "The scene has no obstacle.".to_owned()
        } else if scene.obstacles.iter().all(|o| o.shape.is_disc()) {
            format!("{} obstacle(s).", scene.obstacles.len())
        } else {
            format!(
                "{} obstacle(s), some of them walls or polygons: our extension of the paper, \
                 whose obstacles are discs. For those, x_o is the shape's anchor, U_o is the \
                 Gaussian of the distance to the shape, and steps 5, 6 and 9 measure distances \
                 to the shape instead of to x_o.",
                scene.obstacles.len()
            )
        },
    }
}

/// Step 4: each obstacle's γ_o and β_o, and the zero threshold s_ε.
fn step4_obstacle_gains(scene: &Scene) -> Table1Step {
    Table1Step {
        step: 4,
        action: "choose γ_o, β_o and s_ε",
        equations: "(2)",
        status: StepStatus::Done,
        values: scene
            .obstacles
            .iter()
            .enumerate()
            .flat_map(|(i, o)| {
                [
                    value(format!("γ_o[{i}]"), o.gamma),
                    value(format!("β_o[{i}]"), o.beta),
                ]
            })
            .chain([value("s_ε", scene.zero_threshold)])
            .collect(),
        note: format!("Zero threshold s_ε = {}.", scene.zero_threshold),
    }
}

/// Step 5: each obstacle's active radius R_o* from eq. (3); fails where it does not exist.
fn step5_active_radii(scene: &Scene, obstacles: &[ObstacleReport]) -> Table1Step {
    let no_obstacle = scene.obstacles.is_empty();
    let missing: Vec<usize> = obstacles
        .iter()
        .enumerate()
        .filter(|(_, o)| o.active_radius.is_none())
        .map(|(i, _)| i)
        .collect();
    Table1Step {
        step: 5,
        action: "use (3) to find R_o*",
        equations: "(3)",
        status: if no_obstacle {
            StepStatus::NotApplicable
        } else if missing.is_empty() {
            StepStatus::Pass
        } else {
            StepStatus::Fail
        },
        values: obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| value(format!("R_o*[{i}]"), o.active_radius))
            .collect(),
        note: if no_obstacle {
            "No obstacle, no active region.".to_owned()
        } else if missing.is_empty() {
            obstacles
                .iter()
                .enumerate()
                .map(|(i, o)| format!("R_o*[{i}] = {} m.", fmt(o.active_radius)))
                .collect::<Vec<_>>()
                .join(" ")
        } else {
            format!(
                "Obstacle(s) {missing:?}: |∇U_o| never reaches s_ε (s_ε² > β_o²γ_o/e), so eq. (3) has no solution; raise β_o or γ_o, or lower s_ε."
            )
        },
    }
}

/// Runs `check` on each attractor: not applicable without attractors, a pass when no check
/// fails, otherwise a failure with one sentence per failing attractor.
fn per_attractor(
    attractors: &[AttractorReport],
    check: impl Fn(&AttractorReport) -> Option<String>,
) -> (StepStatus, Vec<String>) {
    if attractors.is_empty() {
        return (
            StepStatus::NotApplicable,
            vec!["The scene has no local attractor.".to_owned()],
        );
    }
    let failures: Vec<String> = attractors
        .iter()
        .enumerate()
        .filter_map(|(i, a)| check(a).map(|why| format!("Attractor {i}: {why}")))
        .collect();
    if failures.is_empty() {
        (StepStatus::Pass, Vec::new())
    } else {
        (StepStatus::Fail, failures)
    }
}

/// The note of a per-attractor step: `ok` on a pass, otherwise the failures' sentences.
fn join(status: StepStatus, failures: Vec<String>, ok: String) -> String {
    if status == StepStatus::Pass {
        ok
    } else {
        failures.join(" ")
    }
}

/// Step 6: every attractor lies outside every obstacle's active region U_o*.
fn step6_attractors_outside(
    obstacles: &[ObstacleReport],
    attractors: &[AttractorReport],
) -> Table1Step {
    let (status, failures) = per_attractor(attractors, |a| {
        let inside: Vec<String> = obstacles
            .iter()
            .enumerate()
            .filter(|(_, o)| {
                o.active_radius
                    .is_some_and(|r| o.shape.distance(a.position) <= r)
            })
            .map(|(k, _)| k.to_string())
            .collect();
        (!inside.is_empty()).then(|| {
            format!(
                "it lies inside the active region of obstacle(s) {}; move it out.",
                inside.join(", ")
            )
        })
    });
    Table1Step {
        step: 6,
        action: "place the local attractor x_a outside U_o*",
        equations: "",
        status,
        values: attractors
            .iter()
            .enumerate()
            .flat_map(|(i, a)| {
                [
                    value(format!("x_a.x[{i}]"), a.position.x),
                    value(format!("x_a.y[{i}]"), a.position.y),
                ]
            })
            .collect(),
        note: join(
            status,
            failures,
            "Every attractor lies outside every U_o*.".to_owned(),
        ),
    }
}

/// Step 7: each attractor's distance x'_a to the goal satisfies condition (18).
fn step7_condition_18(attractors: &[AttractorReport]) -> Table1Step {
    let (status, failures) = per_attractor(attractors, |a| {
        (!a.condition_18).then(|| crate::bounds::condition_18_failure(a.x_prime, a.gamma))
    });
    Table1Step {
        step: 7,
        action: "obtain x'_a = ‖x_a − x_d‖, choose γ_a and verify (18)",
        equations: "(18)",
        status,
        values: attractors
            .iter()
            .enumerate()
            .flat_map(|(i, a)| {
                [
                    value(format!("x'_a[{i}]"), a.x_prime),
                    value(format!("√(27/4γ_a)[{i}]"), a.condition_18_limit),
                ]
            })
            .collect(),
        note: join(
            status,
            failures,
            "Condition (18) holds for every attractor.".to_owned(),
        ),
    }
}

/// Step 8: each attractor's α_a lies below its saddle bound α̃ of eq. (20).
fn step8_alpha_below_bound(attractors: &[AttractorReport]) -> Table1Step {
    let (status, failures) = per_attractor(attractors, |a| match a.alpha_tilde {
        None => Some("α̃ does not exist because condition (18) fails.".to_owned()),
        Some(bound) if a.alpha >= bound => Some(format!(
            "α_a = {:.4} is not below α̃ = {:.4} (ratio {:.3}): a local minimum appears near x̃'.",
            a.alpha,
            bound,
            a.alpha / bound
        )),
        Some(_) => None,
    });
    Table1Step {
        step: 8,
        action: "calculate α̃ with (20) and choose α_a < α̃",
        equations: "(19), (20)",
        status,
        values: attractors
            .iter()
            .enumerate()
            .flat_map(|(i, a)| {
                [
                    value(format!("x̃'[{i}]"), a.x_tilde_prime),
                    value(format!("α̃[{i}]"), a.alpha_tilde),
                    value(format!("α_a[{i}]"), a.alpha),
                    value(format!("α_a/α̃[{i}]"), a.alpha_ratio),
                ]
            })
            .collect(),
        note: join(
            status,
            failures,
            attractors
                .iter()
                .enumerate()
                .map(|(i, a)| format!("α_a[{i}] = {:.4} < α̃ = {}.", a.alpha, fmt(a.alpha_tilde)))
                .collect::<Vec<_>>()
                .join(" "),
        ),
    }
}

/// Step 9's failure where ε̃ falls back to a missing ε.
const NO_EPSILON: &str = "the segment x_a–x_d crosses an active region, so ε̃ = ε, but ε does not exist (condition (18) fails).";

/// Step 9: each attractor keeps ε̃ of eq. (21) clear of every obstacle, condition (8); a pass
/// without obstacles.
fn step9_condition_8(scene: &Scene, attractors: &[AttractorReport]) -> Table1Step {
    let (status, failures) = if scene.obstacles.is_empty() && !attractors.is_empty() {
        (StepStatus::Pass, Vec::new())
    } else {
        per_attractor(attractors, |a| match a.condition_8 {
            None => Some(NO_EPSILON.to_owned()),
            Some(false) => Some(format!(
                "condition (8) fails: the attractor is within R_o* + ε̃ (ε̃ = {}) of an obstacle, so the saddle may overlap the obstacle; move it further from the obstacle.",
                fmt(a.epsilon_tilde)
            )),
            Some(true) => None,
        })
    };
    Table1Step {
        step: 9,
        action: "calculate ε̃ with (21) and verify (8)",
        equations: "(21), (8)",
        status,
        values: attractors
            .iter()
            .enumerate()
            .flat_map(|(i, a)| {
                [
                    value(format!("ε[{i}]"), a.epsilon),
                    value(format!("ε̃[{i}]"), a.epsilon_tilde),
                    flag(format!("crosses U_o*[{i}]"), a.segment_crosses_obstacle),
                ]
            })
            .collect(),
        note: join(
            status,
            failures,
            "Condition (8) holds against every obstacle.".to_owned(),
        ),
    }
}

/// Step 10: each attractor's active radius R_a* of eq. (6) stays within x'_a, condition (9).
fn step10_condition_9(attractors: &[AttractorReport]) -> Table1Step {
    let (status, failures) = per_attractor(attractors, |a| {
        (!a.condition_9).then(|| {
            format!(
                "condition (9) fails: R_a* = {} m exceeds x'_a = {:.4} m, so the attractor perturbs the global minimum; lower α_a or raise γ_a.",
                fmt(a.active_radius),
                a.x_prime
            )
        })
    });
    Table1Step {
        step: 10,
        action: "find R_a* with (6) and verify (9)",
        equations: "(6), (9)",
        status,
        values: attractors
            .iter()
            .enumerate()
            .map(|(i, a)| value(format!("R_a*[{i}]"), a.active_radius))
            .collect(),
        note: join(
            status,
            failures,
            "Condition (9) holds for every attractor.".to_owned(),
        ),
    }
}

/// Step 11: the total potential U_t of eq. (7), with the numeric check of its critical points
/// when `critical` is given.
fn step11_total_potential(
    scene: &Scene,
    attractors: &[AttractorReport],
    critical: Option<&CriticalPoints>,
) -> Table1Step {
    let (status, values, note) = match critical {
        None => (
            StepStatus::Done,
            Vec::new(),
            "U_t = U_d + ΣU_o + ΣU_a.".to_owned(),
        ),
        Some(found) => critical_point_check(scene, attractors, found),
    };
    Table1Step {
        step: 11,
        action: "obtain U_t as (7)",
        equations: "(7)",
        status,
        values,
        note,
    }
}

/// The status, numbers and note of the numeric check of U_t's critical points in step 11.
fn critical_point_check(
    scene: &Scene,
    attractors: &[AttractorReport],
    found: &CriticalPoints,
) -> (StepStatus, Vec<StepValue>, String) {
    let goal = scene.goal.position;
    let offset = found.global_minimum_offset(goal);
    let values = vec![
        count("spurious minima", found.spurious_minima as f64),
        count("critical points", found.points.len() as f64),
        count("index sum", found.index_sum() as f64),
        count("border index", found.boundary_index as f64),
        value("|x_min − x_d|", offset),
    ];
    if let Some(problem) = untrustworthy(found) {
        (
            StepStatus::Unknown,
            values,
            format!(
                "The numeric check cannot decide: {problem}. {} spurious minimum(s) found so far.",
                found.spurious_minima
            ),
        )
    } else if let Some(global) = found
        .global_minimum
        .filter(|_| offset.is_some_and(|d| d > scene.robot.goal_tolerance))
    {
        (
            StepStatus::Fail,
            values,
            format!(
                "U_t has no minimum at the goal: its lowest minimum is at ({:.3}, {:.3}), {:.3} m from x_d (more than the goal tolerance, {} m), so a robot following −∇U_t stops there; {} other minimum(s). An attractor too strong or too close to x_d does this: see condition (9).",
                global.x,
                global.y,
                offset.unwrap_or_default(),
                scene.robot.goal_tolerance,
                found.spurious_minima
            ),
        )
    } else if found.spurious_minima == 0 {
        (
            StepStatus::Pass,
            values,
            format!(
                "U_t = U_d + ΣU_o + ΣU_a has {} critical point(s) and no spurious minimum (numeric search).",
                found.points.len()
            ),
        )
    } else {
        let note = if super::report::interaction_explains(attractors, found) {
            format!(
                "The numeric search finds {} spurious minimum(s) although every α_a < α̃: the bound is derived for one attractor; a spurious minimum exists here.",
                found.spurious_minima
            )
        } else {
            format!(
                "The numeric search finds {} spurious minimum(s) in U_t: a robot following −∇U_t can stop there.",
                found.spurious_minima
            )
        };
        (StepStatus::Fail, values, note)
    }
}
