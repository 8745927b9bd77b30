//! Parameter sweeps: one scene, one field path, a range of values, one simulation per value.
//!
//! The core only defines the family of scenes and the measure of one run; running the family (in
//! parallel on native, across frames in the browser) is the caller's business.

use glam::DVec2;
use serde::Serialize;

use crate::field::Field;
use crate::scene::{Scene, SceneError};
use crate::sim::{self, Model, Outcome, Side};
use crate::text::Num;

/// The virtual parameter that moves the start around the goal, keeping its distance: the angle
/// of x_s − x_d, in degrees counter-clockwise from +x.
pub const START_ANGLE: &str = "robot.start_angle";

/// Why a sweep cannot run.
///
/// The messages name the sweep's own fields (`parameter PATH`, `count`, `from, to`), never a
/// caller's option: the CLI and the viewer put their own names in front of
/// [`SweepError::problem`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// The parameter path does not name a number in the scene.
    #[error("parameter {path}: {problem}")]
    BadPath {
        /// The path given.
        path: String,
        /// What is wrong with it.
        problem: String,
    },
    /// The number of runs is out of range.
    #[error("count: {0}")]
    BadCount(String),
    /// A bound of the range is not a finite number.
    #[error("from, to: {0}")]
    BadBounds(String),
    /// The family would simulate more control ticks than [`MAX_SWEEP_TICKS`].
    #[error("count: {}", too_much_work(*count, *total))]
    TooMuchWork {
        /// The number of runs.
        count: usize,
        /// The ticks of all runs together, at most.
        total: f64,
    },
    /// A swept value makes the scene invalid.
    #[error("{path} = {}: {error}", Num(*value))]
    Scene {
        /// The path swept.
        path: String,
        /// The value that broke the scene.
        value: f64,
        /// Why.
        error: SceneError,
    },
}

impl SweepError {
    /// What is wrong, without the name of the field it is about: the message after
    /// `parameter PATH: `, `count: ` or `from, to: `. For [`SweepError::Scene`], the scene's
    /// own error, which names the scene field.
    pub fn problem(&self) -> String {
        match self {
            Self::BadPath { problem, .. } => problem.clone(),
            Self::BadCount(problem) | Self::BadBounds(problem) => problem.clone(),
            Self::TooMuchWork { count, total } => too_much_work(*count, *total),
            Self::Scene { error, .. } => error.to_string(),
        }
    }
}

fn too_much_work(count: usize, total: f64) -> String {
    format!(
        "{count} runs of up to max_time × control_rate ticks each make {} control ticks in all, more than the limit of {}; lower the count or robot.max_time",
        Num(total),
        Num(MAX_SWEEP_TICKS)
    )
}

/// The most control ticks a whole family may simulate (the sum over its members of
/// `robot.max_time × robot.control_rate`).
pub const MAX_SWEEP_TICKS: f64 = 2.0e8;

/// `count` evenly spaced values from `from` to `to`, both included (`from` alone when `count` is
/// 1), each rounded to 15 significant digits of the larger bound, so that the steps of decimal
/// bounds are decimal.
pub fn sweep_values(from: f64, to: f64, count: usize) -> Result<Vec<f64>, SweepError> {
    if count == 0 || count > 100_000 {
        return Err(SweepError::BadCount(format!(
            "must be between 1 and 100000, got {count}"
        )));
    }
    if !(from.is_finite() && to.is_finite()) {
        return Err(SweepError::BadBounds(format!(
            "must be finite numbers, got {} and {}",
            Num(from),
            Num(to)
        )));
    }
    Ok((0..count)
        .map(|k| {
            if count == 1 {
                from
            } else {
                // From `from` by whole steps where `to − from` is finite (so that whole bounds
                // over whole steps give whole values, as `robot.seed` needs), else interpolated
                // so that no intermediate overflows.
                let t = k as f64 / (count - 1) as f64;
                let span = to - from;
                if k + 1 == count {
                    to
                } else if span.is_finite() {
                    // To 15 significant digits of the larger bound: 0.4 + 0.5 · 2/5 is
                    // 0.6000000000000001 in f64, which the CSV and the legends printed, and
                    // −0.1 + 0.3 · 1/3 is 1.4e-17; the values meant are 0.6 and 0. Whole values
                    // of 10¹⁵ and more keep every digit.
                    let value = from + span * k as f64 / (count - 1) as f64;
                    let scale = from.abs().max(to.abs());
                    if scale > 0.0 {
                        let magnitude = scale.log10().floor() as i32;
                        let decimals = (14 - magnitude).clamp(0, 330) as usize;
                        format!("{value:.decimals$}").parse().unwrap_or(value)
                    } else {
                        value
                    }
                } else {
                    from * (1.0 - t) + to * t
                }
            }
        })
        .collect())
}

/// The family of a sweep: `count` values of `path` from `from` to `to`, each with its validated
/// scene, in order. Every member is built (and so checked) before any is run.
pub fn members(
    scene: &Scene,
    path: &str,
    from: f64,
    to: f64,
    count: usize,
) -> Result<Vec<(f64, Scene)>, SweepError> {
    let members: Vec<(f64, Scene)> = sweep_values(from, to, count)?
        .into_iter()
        .map(|value| apply_parameter(scene, path, value).map(|member| (value, member)))
        .collect::<Result<_, _>>()?;
    let total: f64 = members
        .iter()
        .map(|(_, m)| m.robot.max_time * m.robot.control_rate)
        .sum();
    if total > MAX_SWEEP_TICKS {
        return Err(SweepError::TooMuchWork { count, total });
    }
    Ok(members)
}

/// A sweep parameter in the paper's notation: its symbol (`α_a[0]`, `y_s`) and its unit (`m`,
/// `1/m²`; `α̃` for a multiple of the bound, empty for a pure number). `None` for a path
/// without one (it is then shown as written).
pub fn parameter_symbol(path: &str) -> Option<(String, &'static str)> {
    if path == START_ANGLE {
        return Some(("start angle around the goal".to_owned(), "°"));
    }
    let keys: Vec<&str> = path.split('.').collect();
    Some(match keys.as_slice() {
        ["attractors", i, "alpha_ratio"] => (format!("α_a[{i}]"), "α̃"),
        ["attractors", i, "alpha"] => (format!("α_a[{i}]"), ""),
        ["attractors", i, "gamma"] => (format!("γ_a[{i}]"), "1/m²"),
        ["attractors", i, "position", "0"] => (format!("x of x_a[{i}]"), "m"),
        ["attractors", i, "position", "1"] => (format!("y of x_a[{i}]"), "m"),
        ["obstacles", i, "position", "0"] => (format!("x of x_o[{i}]"), "m"),
        ["obstacles", i, "position", "1"] => (format!("y of x_o[{i}]"), "m"),
        ["obstacles", i, "beta"] => (format!("β_o[{i}]"), ""),
        ["obstacles", i, "gamma"] => (format!("γ_o[{i}]"), "1/m²"),
        ["goal", "sigma"] => ("σ".to_owned(), ""),
        ["robot", "start", "0"] => ("x_s".to_owned(), "m"),
        ["robot", "start", "1"] => ("y_s".to_owned(), "m"),
        ["robot", "heading_gain"] => ("K".to_owned(), ""),
        ["robot", "max_speed"] => ("v₀".to_owned(), "m/s"),
        ["robot", "max_acceleration"] => ("a₀".to_owned(), "m/s²"),
        _ => return None,
    })
}

/// A sweep parameter as an axis label: `α_a[0] / α̃`, `y_s [m]`, the path itself when it has no
/// symbol ([`parameter_symbol`]).
pub fn parameter_axis_label(path: &str) -> String {
    match parameter_symbol(path) {
        Some((symbol, "α̃")) => format!("{symbol} / α̃"),
        Some((symbol, "")) => symbol,
        Some((symbol, unit)) => format!("{symbol} [{unit}]"),
        None => path.to_owned(),
    }
}

/// A value of a sweep parameter with its unit: `0.4 α̃`, `0.05 m`, `182°`, a bare number for a
/// path without one. Four significant digits.
pub fn parameter_value(path: &str, value: f64) -> String {
    let v = Num(crate::text::significant(value, 4));
    match parameter_symbol(path) {
        Some((_, "")) | None => v.to_string(),
        Some((_, "°")) => format!("{v}°"),
        Some((_, unit)) => format!("{v} {unit}"),
    }
}

/// A member of a family, for a legend: `α_a[0] = 0.4 α̃`, `y_s = 0.05 m`, `start at 182°`,
/// `path = value` for a path without a symbol.
pub fn parameter_label(path: &str, value: f64) -> String {
    let shown = parameter_value(path, value);
    if path == START_ANGLE {
        // Short: a legend has three of them, beside the scene.
        return format!("start at {shown}");
    }
    match parameter_symbol(path) {
        Some((symbol, _)) => format!("{symbol} = {shown}"),
        None => format!("{path} = {shown}"),
    }
}

/// A whole family, for a legend or a notice: `α_a[0] = 0.4 α̃ … 0.9 α̃ (6 runs)`.
pub fn parameter_range_label(path: &str, from: f64, to: f64, count: usize) -> String {
    format!(
        "{} … {} ({count} runs)",
        parameter_label(path, from),
        parameter_value(path, to)
    )
}

/// A copy of `scene` with the number at `path` set to `value`, validated.
///
/// `path` is a dotted field path in the scene schema, with list indices as numbers:
/// `robot.start.1`, `obstacles.0.gamma`, `attractors.0.alpha_ratio`, `goal.sigma`. Setting an
/// attractor's `alpha_ratio` drops its `alpha` and vice versa. [`START_ANGLE`] is also accepted.
pub fn apply_parameter(scene: &Scene, path: &str, value: f64) -> Result<Scene, SweepError> {
    let bad = |problem: String| SweepError::BadPath {
        path: path.to_owned(),
        problem,
    };
    if path == START_ANGLE {
        if !(-360.0..=360.0).contains(&value) {
            return Err(bad(format!(
                "must be between -360 and 360 degrees, got {}",
                Num(value)
            )));
        }
        let mut out = scene.clone();
        let radius = scene.robot.start.distance(scene.goal.position);
        let angle = value.to_radians();
        out.robot.start = scene.goal.position + radius * DVec2::new(angle.cos(), angle.sin());
        return validated(out, path, value);
    }
    let mut json = serde_json::to_value(scene).map_err(|e| bad(e.to_string()))?;
    let keys: Vec<&str> = path.split('.').collect();
    if keys.iter().any(|k| k.is_empty()) {
        return Err(bad(
            "empty path segment; write e.g. `robot.start.1`".to_owned()
        ));
    }
    let (last, parents) = keys
        .split_last()
        .ok_or_else(|| bad("empty path".to_owned()))?;
    let mut node = &mut json;
    let mut walked = String::new();
    for key in parents {
        node = step(node, key, &walked).map_err(bad)?;
        walked = if walked.is_empty() {
            (*key).to_owned()
        } else {
            format!("{walked}.{key}")
        };
    }
    // A whole value goes in as an integer, so that integer fields (`robot.seed`) take it.
    let number = if value.fract() == 0.0 && value.abs() < 9.0e15 {
        Some(serde_json::Number::from(value as i64))
    } else {
        serde_json::Number::from_f64(value)
    }
    .ok_or_else(|| bad(format!("{value} is not a finite number")))?;
    match node {
        serde_json::Value::Object(map) => {
            if let Some(existing) = map.get(*last)
                && !existing.is_number()
            {
                return Err(bad(format!("`{last}` is not a number")));
            }
            if walked.starts_with("attractors.") {
                match *last {
                    "alpha" => drop(map.remove("alpha_ratio")),
                    "alpha_ratio" => drop(map.remove("alpha")),
                    _ => {}
                }
            }
            map.insert((*last).to_owned(), serde_json::Value::Number(number));
        }
        serde_json::Value::Array(items) => {
            let index: usize = last
                .parse()
                .map_err(|_| bad(format!("`{last}` is not a list index")))?;
            let len = items.len();
            let slot = items
                .get_mut(index)
                .ok_or_else(|| bad(out_of_range(index, len, &format!("`{walked}`"))))?;
            if !slot.is_number() {
                return Err(bad(format!("element {index} is not a number")));
            }
            *slot = serde_json::Value::Number(number);
        }
        _ => return Err(bad(format!("`{walked}` has no fields"))),
    }
    let text = json.to_string();
    match Scene::from_json(&text) {
        Ok(out) => Ok(out),
        // The position is in the JSON written here, not in anything the caller wrote.
        Err(SceneError::Syntax { field, message }) => {
            let (message, _) = crate::text::split_json_place(&message);
            Err(bad(if field == path {
                message.to_owned()
            } else {
                format!("{field}: {message}")
            }))
        }
        Err(error) => Err(SweepError::Scene {
            path: path.to_owned(),
            value,
            error,
        }),
    }
}

/// The number at `path` in `scene` (see [`apply_parameter`] for the paths), or `None` where
/// there is none: a path that names no number, an attractor's `alpha_ratio` when the scene
/// gives its `alpha` (and the other way round), [`START_ANGLE`] with the start on the goal.
pub fn parameter_current(scene: &Scene, path: &str) -> Option<f64> {
    if path == START_ANGLE {
        let offset = scene.robot.start - scene.goal.position;
        return (offset != DVec2::ZERO).then(|| offset.y.atan2(offset.x).to_degrees());
    }
    if path.split('.').any(str::is_empty) {
        return None;
    }
    let json = serde_json::to_value(scene).ok()?;
    let pointer = format!("/{}", path.replace('.', "/"));
    json.pointer(&pointer)?.as_f64().filter(|v| v.is_finite())
}

/// A range to offer when `path` is chosen for a sweep in `scene`, as (from, to), around the
/// parameter's value there: a multiple of α̃ from 0.4 to 0.9 (test 3's range, all below the
/// bound); a coordinate of the start ± 0.05 m (test 1 swept y_s over 0.05–0.15 m) and of an
/// attractor or an obstacle ± 0.1 m; the start's angle ± 30° in whole degrees; any other
/// number from half to one and a half times its value (± 1 around zero). `None` where the path
/// names no number.
pub fn suggested_range(scene: &Scene, path: &str) -> Option<(f64, f64)> {
    let keys: Vec<&str> = path.split('.').collect();
    if let ["attractors", _, "alpha_ratio"] = keys.as_slice() {
        // Defined (and in the schema) whether or not the scene gives the ratio itself.
        return step_index(&keys, scene.attractors.len()).map(|_| (0.4, 0.9));
    }
    let value = parameter_current(scene, path)?;
    let half_width = match keys.as_slice() {
        _ if path == START_ANGLE => 30.0,
        ["robot", "start", _] => 0.05,
        [_, _, "position", _] => 0.1,
        _ if value == 0.0 => 1.0,
        _ => 0.5 * value.abs(),
    };
    let (from, to) = (value - half_width, value + half_width);
    Some(if path == START_ANGLE {
        // Whole degrees, as a user would type them (178.854° ± 30° gives 149° to 209°).
        (from.round().max(-360.0), to.round().min(360.0))
    } else {
        (from, to)
    })
}

/// The list index in `keys[1]`, when it is below `len`.
fn step_index(keys: &[&str], len: usize) -> Option<usize> {
    keys.get(1)?.parse().ok().filter(|&i| i < len)
}

fn validated(scene: Scene, path: &str, value: f64) -> Result<Scene, SweepError> {
    scene
        .validate()
        .map(|()| scene)
        .map_err(|error| SweepError::Scene {
            path: path.to_owned(),
            value,
            error,
        })
}

fn step<'v>(
    node: &'v mut serde_json::Value,
    key: &str,
    walked: &str,
) -> Result<&'v mut serde_json::Value, String> {
    let place = if walked.is_empty() {
        "the scene".to_owned()
    } else {
        format!("`{walked}`")
    };
    match node {
        serde_json::Value::Object(map) => map
            .get_mut(key)
            .ok_or_else(|| format!("{place} has no field `{key}`")),
        serde_json::Value::Array(items) => {
            let len = items.len();
            let index: usize = key
                .parse()
                .map_err(|_| format!("`{key}` is not a list index for {place}"))?;
            items
                .get_mut(index)
                .ok_or_else(|| out_of_range(index, len, &place))
        }
        _ => Err(format!("{place} has no fields")),
    }
}

/// Why `index` is out of the range of `place`, a list of `len` entries.
fn out_of_range(index: usize, len: usize, place: &str) -> String {
    let entries = match len {
        0 => "is empty".to_owned(),
        1 => "has 1 entry, index 0".to_owned(),
        _ => format!("has {len} entries, indices 0 to {}", len - 1),
    };
    format!("index {index} is out of range: {place} {entries}")
}

/// The measures of one run of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepRow {
    /// The run's index, from 0.
    pub index: usize,
    /// The parameter's value.
    pub value: f64,
    /// How the run ended.
    pub outcome: Outcome,
    /// The side on which the path passes the first obstacle; `None` without obstacles.
    pub side: Option<Side>,
    /// The final time, in seconds.
    pub time: f64,
    /// The distance travelled, in metres.
    pub path_length: f64,
    /// The smallest clearance to an obstacle, in metres.
    pub min_clearance: Option<f64>,
    /// The largest path curvature, in 1/m.
    pub max_curvature: f64,
    /// Where the run ended.
    pub final_position: DVec2,
}

/// Simulates one member of a sweep and measures it. `scene` must be valid (as returned by
/// [`apply_parameter`]); an invalid one gives a [`SceneError`].
pub fn run_member(
    scene: &Scene,
    model: Model,
    index: usize,
    value: f64,
) -> Result<(SweepRow, sim::Simulation), SceneError> {
    let field = Field::new(scene)?;
    let run = sim::simulate(&field, &scene.robot, model);
    let side = sim::passing_side_of(
        &field,
        0,
        &run.ticks,
        scene.robot.start,
        scene.goal.position,
    );
    let row = SweepRow {
        index,
        value,
        outcome: run.outcome,
        side,
        time: run.time,
        path_length: run.path_length,
        min_clearance: run.min_clearance,
        max_curvature: sim::max_curvature(run.ticks.iter().map(|t| t.position), 1e-3),
        final_position: run.final_position,
    };
    Ok((row, run))
}

fn csv_number(value: Option<f64>) -> String {
    value.map_or_else(String::new, |v| format!("{v}"))
}

/// The rows as CSV, one per run, with the parameter's path as the second column's name.
/// Missing values (no obstacle: no side, no clearance) are empty cells.
pub fn rows_to_csv(param: &str, rows: &[SweepRow]) -> String {
    let mut out = format!(
        "index,{param},outcome,side,time,path_length,min_clearance,max_curvature,final_x,final_y\n"
    );
    for row in rows {
        let side = match row.side {
            Some(Side::Left) => "left",
            Some(Side::Right) => "right",
            None => "",
        };
        out.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{}\n",
            row.index,
            row.value,
            row.outcome.name(),
            side,
            row.time,
            row.path_length,
            csv_number(row.min_clearance),
            row.max_curvature,
            row.final_position.x,
            row.final_position.y
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_set_numbers() {
        let scene = Scene::paper_default();
        let moved = apply_parameter(&scene, "robot.start.1", 0.15).expect("valid");
        assert_eq!(moved.robot.start.y, 0.15);
        let gamma = apply_parameter(&scene, "obstacles.0.gamma", 50.0).expect("valid");
        assert_eq!(gamma.obstacles[0].gamma, 50.0);
        let absolute = apply_parameter(&scene, "attractors.0.alpha", 0.2).expect("valid");
        assert_eq!(
            (
                absolute.attractors[0].alpha,
                absolute.attractors[0].alpha_ratio
            ),
            (Some(0.2), None)
        );
        let turned = apply_parameter(&scene, START_ANGLE, 1e300).expect_err("too far round");
        assert_eq!(
            turned.to_string(),
            "parameter robot.start_angle: must be between -360 and 360 degrees, got 1e300"
        );
        let around = apply_parameter(&scene, START_ANGLE, 90.0).expect("valid");
        let r = scene.robot.start.distance(scene.goal.position);
        assert!((around.robot.start - DVec2::new(2.5, r)).length() < 1e-12);
    }

    #[test]
    fn suggested_ranges_surround_the_current_value() {
        let scene = Scene::paper_default();
        let y = scene.robot.start.y;
        let (from, to) = suggested_range(&scene, "robot.start.1").expect("a number");
        assert!((from - (y - 0.05)).abs() < 1e-15 && (to - (y + 0.05)).abs() < 1e-15);
        let x_o = scene.obstacles[0].position().x;
        let (from, to) = suggested_range(&scene, "obstacles.0.position.0").expect("a number");
        assert!((from - (x_o - 0.1)).abs() < 1e-15 && (to - (x_o + 0.1)).abs() < 1e-15);
        let gamma = scene.obstacles[0].gamma;
        assert_eq!(
            suggested_range(&scene, "obstacles.0.gamma"),
            Some((0.5 * gamma, 1.5 * gamma))
        );
        assert_eq!(
            suggested_range(&scene, "attractors.0.alpha_ratio"),
            Some((0.4, 0.9))
        );
        // Every value in the range gives a valid scene here.
        for (path, (from, to)) in ["robot.start.1", "obstacles.0.gamma", START_ANGLE]
            .into_iter()
            .filter_map(|path| Some((path, suggested_range(&scene, path)?)))
        {
            for value in [from, to] {
                apply_parameter(&scene, path, value).expect("a valid member");
            }
        }
        let angle = parameter_current(&scene, START_ANGLE).expect("start off the goal");
        let (from, to) = suggested_range(&scene, START_ANGLE).expect("an angle");
        assert_eq!((from, to), ((angle - 30.0).round(), (angle + 30.0).round()));
        assert!(from.fract() == 0.0 && to.fract() == 0.0, "{from} {to}");
        let turned = apply_parameter(&scene, START_ANGLE, angle).expect("valid");
        assert!((turned.robot.start - scene.robot.start).length() < 1e-12);
        for path in [
            "attractors.5.alpha_ratio",
            "robot.nothing",
            "goal",
            "",
            "robot..start",
        ] {
            assert_eq!(suggested_range(&scene, path), None, "{path}");
        }
    }

    #[test]
    fn bad_paths_say_what_is_wrong() {
        let scene = Scene::paper_default();
        let message = |path: &str| {
            apply_parameter(&scene, path, 1.0)
                .expect_err("bad")
                .to_string()
        };
        assert_eq!(
            message("robot.strat.1"),
            "parameter robot.strat.1: `robot` has no field `strat`"
        );
        assert_eq!(
            message("obstacles.3.gamma"),
            "parameter obstacles.3.gamma: index 3 is out of range: `obstacles` has 1 entry, index 0"
        );
        let mut two_attractors = scene.clone();
        two_attractors.attractors.push(scene.attractors[0].clone());
        assert_eq!(
            apply_parameter(&two_attractors, "attractors.2.alpha", 1.0)
                .expect_err("bad")
                .to_string(),
            "parameter attractors.2.alpha: index 2 is out of range: `attractors` has 2 entries, \
             indices 0 to 1"
        );
        let mut none = scene.clone();
        none.attractors.clear();
        assert_eq!(
            apply_parameter(&none, "attractors.0.alpha", 1.0)
                .expect_err("bad")
                .to_string(),
            "parameter attractors.0.alpha: index 0 is out of range: `attractors` is empty"
        );
        assert_eq!(
            message("robot.start.2"),
            "parameter robot.start.2: index 2 is out of range: `robot.start` has 2 entries, \
             indices 0 to 1"
        );
        // An unknown last field is named once, without a place in JSON the caller never saw.
        assert_eq!(
            message("robot.nope").split(", expected").next(),
            Some("parameter robot.nope: unknown field `nope`")
        );
        assert!(
            !message("robot.nope").contains(" at line ")
                && !message("robot.nope").contains("(line "),
            "{}",
            message("robot.nope")
        );
        assert!(
            message("goal").contains("has no fields") || message("goal").contains("not a number"),
            "{}",
            message("goal")
        );
        assert!(
            message("goal.colour").starts_with("parameter goal.colour: unknown field `colour`"),
            "{}",
            message("goal.colour")
        );
        assert!(
            apply_parameter(&scene, "goal.sigma", -1.0)
                .expect_err("invalid")
                .to_string()
                .starts_with("goal.sigma = -1: goal.sigma: must be")
        );
    }

    #[test]
    fn messages_name_the_fields_not_a_callers_flags() {
        let scene = Scene::paper_default();
        let count = sweep_values(0.0, 1.0, 0).expect_err("no runs");
        assert_eq!(
            count.to_string(),
            "count: must be between 1 and 100000, got 0"
        );
        assert_eq!(count.problem(), "must be between 1 and 100000, got 0");
        let bounds = sweep_values(0.0, f64::NAN, 3).expect_err("not finite");
        assert_eq!(
            bounds.to_string(),
            "from, to: must be finite numbers, got 0 and NaN"
        );
        let mut slow = scene.clone();
        slow.robot.max_time = 6e4;
        let work = members(&slow, "robot.start.1", 0.0, 0.1, 1000).expect_err("too much");
        assert_eq!(
            work.to_string(),
            format!("count: {}", work.problem()),
            "one wording, the field in front"
        );
        assert!(
            work.problem().starts_with("1000 runs of up to")
                && work
                    .problem()
                    .ends_with("; lower the count or robot.max_time"),
            "{work}"
        );
        for error in [count, bounds, work] {
            assert!(!error.to_string().contains("--"), "{error}");
        }
        // A value the field cannot take says so without a place in the JSON written here.
        let seed = apply_parameter(&scene, "robot.seed", 1.25).expect_err("not whole");
        assert_eq!(
            seed.to_string(),
            "parameter robot.seed: must be a whole number from 0 to 18446744073709551615, got 1.25"
        );
    }

    #[test]
    fn values_include_both_ends() {
        assert_eq!(sweep_values(0.0, 1.0, 3).expect("ok"), vec![0.0, 0.5, 1.0]);
        assert_eq!(sweep_values(2.0, 5.0, 1).expect("ok"), vec![2.0]);
        // Decimal bounds give decimal steps, not 0.6000000000000001.
        assert_eq!(
            sweep_values(0.4, 0.9, 6).expect("ok"),
            vec![0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
        );
        // Through zero: 0, not 1.4e-17.
        assert_eq!(
            sweep_values(-0.1, 0.2, 4).expect("ok"),
            vec![-0.1, 0.0, 0.1, 0.2]
        );
        // Whole values of 10¹⁵ keep every digit (a seed sweep).
        let seeds = sweep_values(1e15, 1e15 + 10.0, 11).expect("ok");
        assert_eq!(
            seeds,
            (0..=10).map(|k| 1e15 + f64::from(k)).collect::<Vec<_>>()
        );
        assert_eq!(sweep_values(0.0, 0.0, 3).expect("ok"), vec![0.0; 3]);
        assert_eq!(sweep_values(-1e300, 1e300, 3).expect("ok")[1], 0.0);
        assert!(sweep_values(0.0, 1.0, 0).is_err());
    }

    #[test]
    fn members_and_axes_are_named_in_the_papers_notation() {
        assert_eq!(
            parameter_label("attractors.0.alpha_ratio", 0.4),
            "α_a[0] = 0.4 α̃"
        );
        assert_eq!(
            parameter_label("attractors.1.alpha", 0.332_47),
            "α_a[1] = 0.3325"
        );
        assert_eq!(parameter_label(START_ANGLE, 30.0), "start at 30°");
        assert_eq!(parameter_label("robot.start.1", 0.05), "y_s = 0.05 m");
        assert_eq!(parameter_label("robot.seed", 7.0), "robot.seed = 7");
        assert_eq!(
            parameter_axis_label("attractors.0.alpha_ratio"),
            "α_a[0] / α̃"
        );
        assert_eq!(parameter_axis_label("obstacles.1.gamma"), "γ_o[1] [1/m²]");
        assert_eq!(parameter_axis_label("robot.seed"), "robot.seed");
        assert_eq!(
            parameter_range_label("attractors.0.alpha_ratio", 0.4, 0.9, 6),
            "α_a[0] = 0.4 α̃ … 0.9 α̃ (6 runs)"
        );
        assert_eq!(
            parameter_range_label(START_ANGLE, 182.0, 198.0, 3),
            "start at 182° … 198° (3 runs)"
        );
    }
}
