//! A parameter sweep in the viewer: the family of scenes of `apf_core::sweep`, simulated a few
//! members per frame so that the UI never freezes (in the browser there is one thread), and kept
//! with the paths for the canvas overlay and the rows for the plots and the CSV export.

use apf_core::sim::Model;
use apf_core::sweep::{self, SweepRow};
use apf_core::{DVec2, Scene};
use serde::{Deserialize, Serialize};

/// The most points kept per path for the overlay (the run's ticks are decimated evenly).
const OVERLAY_POINTS: usize = 160;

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
    /// 0.4, 0.6 and 0.9.
    pub fn figure_12a() -> Self {
        Self {
            path: "attractors.0.alpha_ratio".to_owned(),
            from: 0.4,
            to: 0.9,
            count: 6,
        }
    }

    /// Test 1 over the start heights of the paper's Figures 9 and 10a (y_s from 0.05 to 0.15 m).
    pub fn figure_10a() -> Self {
        Self {
            path: "robot.start.1".to_owned(),
            from: 0.05,
            to: 0.15,
            count: 3,
        }
    }
}

/// The parameters offered in the picker for `scene`, as (path, description), in scene order.
pub fn parameter_choices(scene: &Scene) -> Vec<(String, String)> {
    let mut choices = vec![
        (
            "robot.start.1".to_owned(),
            "start y, as in test 1".to_owned(),
        ),
        ("robot.start.0".to_owned(), "start x".to_owned()),
        (
            sweep::START_ANGLE.to_owned(),
            "start angle around the goal [°]".to_owned(),
        ),
    ];
    for i in 0..scene.attractors.len() {
        choices.push((
            format!("attractors.{i}.alpha_ratio"),
            format!("a{i}: α/α˜, as in test 3"),
        ));
        choices.push((format!("attractors.{i}.position.0"), format!("a{i}: x")));
        choices.push((format!("attractors.{i}.position.1"), format!("a{i}: y")));
    }
    for i in 0..scene.obstacles.len() {
        choices.push((format!("obstacles.{i}.position.0"), format!("o{i}: x")));
        choices.push((format!("obstacles.{i}.position.1"), format!("o{i}: y")));
    }
    choices
}

/// One finished run of the family.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepMember {
    /// Its measures.
    pub row: SweepRow,
    /// Its path, decimated to at most [`OVERLAY_POINTS`] points (the last point is kept).
    pub path: Vec<DVec2>,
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
}

impl SweepJob {
    /// Prepares the family; a bad path, an empty range or a value that makes the scene invalid
    /// gives the one-line message of `apf sweep`.
    pub fn new(base: &Scene, settings: &SweepSettings, model: Model) -> Result<Self, String> {
        let values = sweep::sweep_values(settings.from, settings.to, settings.count)
            .map_err(|e| e.to_string())?;
        if settings.count > 1000 {
            return Err("--count: the viewer runs at most 1000; use `apf sweep` for more".into());
        }
        let scenes = values
            .into_iter()
            .map(|value| {
                sweep::apply_parameter(base, settings.path.trim(), value)
                    .map(|scene| (value, scene))
                    .map_err(|e| e.to_string())
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            param: settings.path.trim().to_owned(),
            settings: settings.clone(),
            base: base.clone(),
            model,
            scenes,
            members: Vec::new(),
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

    /// Runs members until `keep_going` says stop, at least one per call. Returns an error line
    /// if a member cannot be simulated.
    pub fn step(&mut self, mut keep_going: impl FnMut() -> bool) -> Result<(), String> {
        while !self.is_done() {
            let index = self.members.len();
            let (value, scene) = &self.scenes[index];
            let (row, run) = sweep::run_member(scene, self.model, index, *value)
                .map_err(|e| format!("{} = {value}: {e}", self.param))?;
            let stride = run.ticks.len().div_ceil(OVERLAY_POINTS).max(1);
            let mut path: Vec<DVec2> = run
                .ticks
                .iter()
                .step_by(stride)
                .map(|t| t.position)
                .collect();
            if let Some(last) = run.ticks.last()
                && path.last() != Some(&last.position)
            {
                path.push(last.position);
            }
            self.members.push(SweepMember { row, path });
            if !keep_going() {
                break;
            }
        }
        Ok(())
    }

    /// The family at full resolution for a figure (`apf render --sweep` with these settings
    /// draws the same), when the sweep is finished.
    pub fn figure_family(&self) -> Option<Result<apf_figure::PathFamily, String>> {
        self.is_done().then(|| {
            apf_figure::PathFamily::simulate(
                &self.base,
                &self.param,
                self.settings.from,
                self.settings.to,
                self.settings.count,
                self.model,
            )
            .map_err(|e| format!("export: {e}"))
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
    use apf_core::sim::{Outcome, Side};

    #[test]
    fn the_family_runs_in_slices_and_matches_the_core() {
        let scene = apf_core::presets::preset("paper-test3")
            .and_then(|p| p.scene().ok())
            .expect("preset");
        let mut job =
            SweepJob::new(&scene, &SweepSettings::figure_12a(), Model::Unicycle).expect("job");
        assert_eq!(job.total(), 6);
        // Two runs per slice: three slices.
        let mut slices = 0;
        while !job.is_done() {
            let mut left = 2;
            job.step(|| {
                left -= 1;
                left > 0
            })
            .expect("runs");
            slices += 1;
        }
        assert_eq!(slices, 3);
        for member in &job.members {
            assert_eq!(member.row.outcome, Outcome::Reached);
            // The attractor lies below the line start → goal: on its right.
            assert_eq!(member.row.side, Some(Side::Right), "{:?}", member.row);
            assert!(member.path.len() <= OVERLAY_POINTS + 1);
            assert_eq!(Some(member.row.final_position), member.path.last().copied());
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
            "--param robot.strat.1: `robot` has no field `strat`"
        );
        let empty = SweepSettings {
            count: 0,
            ..SweepSettings::default()
        };
        assert!(SweepJob::new(&scene, &empty, Model::Unicycle).is_err());
        assert!(!message.contains('\n'));
    }
}
