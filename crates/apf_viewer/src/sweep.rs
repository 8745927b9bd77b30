//! A parameter sweep in the viewer: the family of scenes of `apf_core::sweep`, simulated a few
//! members per frame so that the UI never freezes (in the browser there is one thread), and kept
//! with the paths for the canvas overlay and the rows for the plots and the CSV export.

use apf_core::sim::Model;
use apf_core::sweep::{self, SweepRow};
use apf_core::{DVec2, Scene};
use serde::{Deserialize, Serialize};

/// About the most points kept per path for the overlay: the run's ticks are decimated evenly and
/// the last one is always kept, so a path has at most one more.
const OVERLAY_POINTS: usize = 160;
/// The most runs the viewer sweeps (`apf sweep` has no such limit).
pub const MAX_RUNS: usize = 1000;

/// What to sweep: the persisted settings of the sweep panel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SweepSettings {
    /// A field path of the scene schema, e.g. `robot.start.1`, or `robot.start_angle`.
    pub path: String,
    /// The first value.
    pub from: f64,
    /// The last value.
    pub to: f64,
    /// The number of runs.
    pub count: usize,
}

impl Default for SweepSettings {
    fn default() -> Self {
        Self {
            path: "robot.start.1".to_owned(),
            from: -0.3,
            to: 0.3,
            count: 13,
        }
    }
}

impl SweepSettings {
    /// The paper's Figure 12a (test 3): α_a from 0.4 α̃ to 0.9 α̃, which includes the paper's
    /// 0.4, 0.6 and 0.9 (the figure's own sweep, [`apf_figure::paper::FIGURE_12A_SWEEP`]).
    pub fn figure_12a() -> Self {
        apf_figure::paper::FIGURE_12A_SWEEP.into()
    }

    /// Test 1 over the start heights of the paper's Figures 9 and 10a (y_s from 0.05 to 0.15 m).
    pub fn figure_10a() -> Self {
        apf_figure::paper::FIGURE_10A_SWEEP.into()
    }
}

impl From<apf_figure::paper::FigureSweep> for SweepSettings {
    fn from(sweep: apf_figure::paper::FigureSweep) -> Self {
        Self {
            path: sweep.path.to_owned(),
            from: sweep.from,
            to: sweep.to,
            count: sweep.count,
        }
    }
}

/// The parameters offered in the picker for `scene`, as (path, description), in scene order;
/// the descriptions are [`sweep::parameter_axis_label`]'s (math text), with the paper's test a choice reproduces.
pub fn parameter_choices(scene: &Scene) -> Vec<(String, String)> {
    let mut paths = vec![
        "robot.start.1".to_owned(),
        "robot.start.0".to_owned(),
        sweep::START_ANGLE.to_owned(),
    ];
    for i in 0..scene.attractors.len() {
        paths.push(format!("attractors.{i}.alpha_ratio"));
        paths.push(format!("attractors.{i}.position.0"));
        paths.push(format!("attractors.{i}.position.1"));
    }
    for i in 0..scene.obstacles.len() {
        paths.push(format!("obstacles.{i}.position.0"));
        paths.push(format!("obstacles.{i}.position.1"));
    }
    paths
        .into_iter()
        .map(|path| {
            let label = sweep::parameter_axis_label(&path);
            let description = match path.as_str() {
                "robot.start.1" => format!("{label}, as in test 1"),
                // Test 3 swept the one attractor's intensity; a second one is no test's.
                "attractors.0.alpha_ratio" => format!("{label}, as in test 3"),
                _ => label,
            };
            (path, description)
        })
        .collect()
}

/// One finished run of the family.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepMember {
    /// Its measures.
    pub row: SweepRow,
    /// Its path at every control tick.
    pub path: Vec<DVec2>,
}

impl SweepMember {
    /// The path for the overlay: about `OVERLAY_POINTS` evenly spaced ticks, and the last.
    pub fn overlay_points(&self) -> impl Iterator<Item = DVec2> + '_ {
        let stride = self.path.len().div_ceil(OVERLAY_POINTS).max(1);
        let last = self.path.len().saturating_sub(1);
        self.path
            .iter()
            .enumerate()
            .filter(move |(k, _)| k % stride == 0 || *k == last)
            .map(|(_, p)| *p)
    }
}

/// A sweep under way or finished.
#[derive(Clone, Debug)]
pub struct SweepJob {
    /// The path swept.
    pub param: String,
    /// The settings it was started with.
    pub settings: SweepSettings,
    /// The scene the family was made from.
    pub base: Scene,
    /// The robot model.
    pub model: Model,
    /// The members' scenes, validated up front, in order of their values.
    scenes: Vec<(f64, Scene)>,
    /// The runs finished so far, in order.
    pub members: Vec<SweepMember>,
    failure: Option<String>,
}

impl crate::derived::Job for SweepJob {
    fn name(&self) -> &'static str {
        "sweep"
    }

    fn has_work(&self) -> bool {
        !self.is_done()
    }

    fn runs_while_interacting(&self) -> bool {
        true
    }

    fn step(&mut self) {
        self.run_next();
    }
}

impl SweepJob {
    /// Prepares the family; a bad path, a bad range or count, or a value that makes the scene
    /// invalid gives the core's one-line message.
    pub fn new(base: &Scene, settings: &SweepSettings, model: Model) -> Result<Self, String> {
        if !(1..=MAX_RUNS).contains(&settings.count) {
            return Err(format!(
                "runs: must be between 1 and {MAX_RUNS}, got {} (`apf sweep` runs more)",
                settings.count
            ));
        }
        let scenes = sweep::members(
            base,
            settings.path.trim(),
            settings.from,
            settings.to,
            settings.count,
        )
        .map_err(|e| e.to_string())?;
        Ok(Self {
            param: settings.path.trim().to_owned(),
            settings: settings.clone(),
            base: base.clone(),
            model,
            scenes,
            members: Vec::new(),
            failure: None,
        })
    }

    /// The number of runs in the family.
    pub fn total(&self) -> usize {
        self.scenes.len()
    }

    /// Whether every run is finished.
    pub fn is_done(&self) -> bool {
        self.members.len() >= self.scenes.len()
    }

    /// The range of the swept values, (first, last).
    pub fn range(&self) -> (f64, f64) {
        let first = self.scenes.first().map_or(0.0, |(v, _)| *v);
        let last = self.scenes.last().map_or(0.0, |(v, _)| *v);
        (first, last)
    }

    /// Where `value` lies in the range, from 0 to 1 (0.5 for a one-value family).
    pub fn position_in_range(&self, value: f64) -> f64 {
        let (first, last) = self.range();
        if (last - first).abs() > 0.0 {
            ((value - first) / (last - first)).clamp(0.0, 1.0)
        } else {
            0.5
        }
    }

    /// Runs the next member. If it cannot be simulated, the family stops there (the finished
    /// runs are kept) and `SweepJob::failure` says why.
    pub fn run_next(&mut self) {
        if self.is_done() {
            return;
        }
        let index = self.members.len();
        let (value, scene) = &self.scenes[index];
        let value = *value;
        match sweep::run_member(scene, self.model, index, value) {
            Ok((row, run)) => {
                let path = run.ticks.iter().map(|t| t.position).collect();
                self.members.push(SweepMember { row, path });
            }
            Err(e) => {
                self.scenes.truncate(index);
                self.failure = Some(format!("{} = {value}: {e}", self.param));
            }
        }
    }

    /// Why the family stopped early, once (the app shows it as an error).
    pub fn take_failure(&mut self) -> Option<String> {
        self.failure.take()
    }

    /// The family at full resolution for a figure, when the sweep is finished: the runs are
    /// deterministic, so `apf render --sweep` with these settings draws the same paths. A figure
    /// takes at most [`apf_figure::MAX_MEMBERS`] of them.
    pub fn figure_family(&self) -> Result<apf_figure::PathFamily, String> {
        if !self.is_done() {
            return Err("the sweep is still running".to_owned());
        }
        if self.members.len() > apf_figure::MAX_MEMBERS {
            return Err(format!(
                "a figure draws at most {} paths, the sweep has {}",
                apf_figure::MAX_MEMBERS,
                self.members.len()
            ));
        }
        Ok(apf_figure::PathFamily {
            param: self.param.clone(),
            members: self
                .members
                .iter()
                .map(|m| (m.row.value, m.path.clone()))
                .collect(),
        })
    }

    /// The finished rows.
    pub fn rows(&self) -> Vec<SweepRow> {
        self.members.iter().map(|m| m.row.clone()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_named_in_the_papers_notation() {
        let label = sweep::parameter_axis_label;
        assert_eq!(label("attractors.0.alpha_ratio"), "α_a[0] / α̃");
        assert_eq!(label("robot.start.1"), "y_s [m]");
        assert_eq!(label("robot.seed"), "robot.seed");
        for (path, _) in parameter_choices(&Scene::paper_default()) {
            assert_ne!(label(&path), path, "{path} has a name");
        }
    }
    use apf_core::sim::{Outcome, Side};

    #[test]
    fn the_family_runs_in_slices_and_matches_the_core() {
        let scene = apf_core::presets::preset("paper-test3")
            .and_then(|p| p.scene().ok())
            .expect("preset");
        let mut job =
            SweepJob::new(&scene, &SweepSettings::figure_12a(), Model::Unicycle).expect("job");
        assert_eq!(job.total(), 6);
        // One run per step.
        for done in 1..=6 {
            job.run_next();
            assert_eq!(job.members.len(), done);
        }
        assert!(job.is_done() && job.take_failure().is_none());
        for member in &job.members {
            assert_eq!(member.row.outcome, Outcome::Reached);
            // The attractor lies below the line start → goal: on its right.
            assert_eq!(member.row.side, Some(Side::Right), "{:?}", member.row);
            let overlay: Vec<DVec2> = member.overlay_points().collect();
            assert!(overlay.len() <= OVERLAY_POINTS + 1 && overlay.len() > 10);
            assert_eq!(Some(member.row.final_position), overlay.last().copied());
            assert_eq!(overlay.first(), member.path.first());
        }
        // The same member computed by the core directly.
        let alone = sweep::apply_parameter(&scene, "attractors.0.alpha_ratio", 0.6).expect("valid");
        let (row, _) = sweep::run_member(&alone, Model::Unicycle, 2, 0.6).expect("valid");
        assert!((job.members[2].row.value - 0.6).abs() < 1e-12);
        assert!((job.members[2].row.path_length - row.path_length).abs() < 1e-9);
    }

    #[test]
    fn bad_settings_give_one_line() {
        let scene = Scene::paper_default();
        let bad_path = SweepSettings {
            path: "robot.strat.1".to_owned(),
            ..SweepSettings::default()
        };
        let message = SweepJob::new(&scene, &bad_path, Model::Unicycle).expect_err("bad path");
        assert_eq!(
            message,
            "parameter robot.strat.1: `robot` has no field `strat`"
        );
        let empty = SweepSettings {
            count: 0,
            ..SweepSettings::default()
        };
        assert!(SweepJob::new(&scene, &empty, Model::Unicycle).is_err());
        assert!(!message.contains('\n'));
    }
}
