//! What depends on the scene alone: the field, the analysis (without the numeric onset, which
//! fills in later), both simulations, and the heatmap's colour scales, fitted to the scene once
//! per revision (never to the part of it shown, so a zoom keeps every colour's value).
//!
//! The critical-point search and the two runs are computed a bounded amount of work at a time
//! ([`SceneOutputs::advance`]), so that the heaviest scene that validation accepts (a search
//! that spends its whole budget, a run of 10⁷ ticks) fills in over frames instead of freezing
//! the page. The amount is counted in term evaluations, not timed, so what a frame shows is the
//! same on every machine (and in every snapshot test): scenes of the usual size finish in the
//! frame that made them.

use apf_core::analysis::critical_points::CriticalPointSearch;
use apf_core::analysis::{self, AnalysisOptions, AnalysisReport, HeatScale, HeatScaling};
use apf_core::sim::{Model, Run, Simulation};
use apf_core::{Field, Scene};

/// The term evaluations (see [`Field::value_counting`]) a frame spends on the critical-point
/// search and the runs: about 13 ms of WebAssembly in headless Chromium on the project's
/// 2-core machine, so that a frame's compute stays under 50 ms even when the machine is busy
/// (at 1 200 000 the heaviest scene's frames took up to 58 ms in the browser test).
pub const WORK_PER_FRAME: u64 = 800_000;

/// The scene-level outputs of one revision, shown at one time.
///
/// A scene with moving obstacles has a field U_t(x, t): the runs go through it, while the
/// analysis and every picture describe the field frozen at [`SceneOutputs::shown_time`] (the
/// timeline's time), which [`SceneOutputs::show_time`] moves without restarting the runs.
#[derive(Clone, Debug)]
pub struct SceneOutputs {
    /// The document revision these were computed from.
    pub revision: u64,
    /// The time the analysis and the pictures describe, in seconds (0 for a still scene).
    pub shown_time: f64,
    /// The scene of that revision frozen at `shown_time` (the scene itself when still).
    pub scene: Scene,
    /// The field of `scene`: U_t at `shown_time`.
    pub field: Field,
    /// The field through time, which the runs are simulated on (equal to `field` for a still
    /// scene).
    pub moving_field: Field,
    /// The analysis, the object of `apf analyze`; the critical points fill in when the search
    /// is finished ([`SceneOutputs::searching`]), the numeric onsets as they finish.
    pub report: AnalysisReport,
    /// The critical-point search while it is under way.
    search: Option<CriticalPointSearch>,
    /// The unicycle run, eqs. (22)–(24).
    unicycle: Run,
    /// The holonomic point run.
    point: Run,
    /// The heatmap's scale with each scaling, over the analysis region.
    pub heat_scales: HeatScales,
}

/// The heatmap's colour scale of one scene with each scaling, fitted by
/// [`HeatScale::for_scene`] over the scene's analysis region: the canvas draws whatever part is
/// visible with it, and the figure export takes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatScales {
    /// With [`HeatScaling::Clamped`].
    pub clamped: HeatScale,
    /// With [`HeatScaling::Log`].
    pub log: HeatScale,
}

impl HeatScales {
    /// Both scales of `field` over `region`, from one sampling of the grid they fit to.
    pub fn new(field: &Field, region: apf_core::scene::Region) -> Self {
        let grid = HeatScale::scene_grid(field, region);
        Self {
            clamped: HeatScale::for_grid(&grid, HeatScaling::Clamped),
            log: HeatScale::for_grid(&grid, HeatScaling::Log),
        }
    }

    /// The scale with `scaling`.
    pub fn get(&self, scaling: HeatScaling) -> HeatScale {
        match scaling {
            HeatScaling::Clamped => self.clamped,
            HeatScaling::Log => self.log,
        }
    }
}

impl SceneOutputs {
    /// Everything for a scene, with the critical-point search and the runs not yet advanced
    /// (see [`SceneOutputs::advance`]); `None` when the scene is invalid.
    pub fn new(scene: &Scene, revision: u64) -> Option<Self> {
        let moving_field = Field::new(scene).ok()?;
        let field = moving_field.frozen_at(0.0);
        let (report, search) = analysis_of(scene, &field);
        let unicycle = Run::new(&moving_field, &scene.robot, Model::Unicycle);
        let point = Run::new(&moving_field, &scene.robot, Model::Point);
        let heat_scales = HeatScales::new(&field, report.region);
        Some(Self {
            revision,
            shown_time: 0.0,
            scene: scene.frozen_at(0.0).ok()?,
            field,
            moving_field,
            report,
            search: Some(search),
            unicycle,
            point,
            heat_scales,
        })
    }

    /// Shows the field of `document` (the scene of this revision) at time `t`: for a scene with
    /// moving obstacles, the frozen scene, its field and its analysis (the critical points
    /// searched anew) at `t`, without numeric onsets (an `OnsetJob` of that time finds them);
    /// the runs and the heat scales stay. Returns whether anything changed (never for a still
    /// scene).
    pub fn show_time(&mut self, document: &Scene, t: f64) -> bool {
        if !self.moving_field.is_dynamic() || t == self.shown_time || !t.is_finite() {
            return false;
        }
        let Ok(scene) = document.frozen_at(t) else {
            return false;
        };
        self.field = self.moving_field.frozen_at(t);
        let (report, search) = analysis_of(&scene, &self.field);
        // Without numeric onsets: those of the field at `t` come from a new `OnsetJob`.
        self.report = report;
        self.search = Some(search);
        self.scene = scene;
        self.shown_time = t;
        true
    }

    /// Spends about `work` term evaluations on the unicycle run, then the critical-point search,
    /// then the point run, in that order (a part that finishes leaves the rest of `work` to the
    /// next). Returns whether work is left.
    pub fn advance(&mut self, work: u64) -> bool {
        let per_tick = Run::work_per_tick(&self.moving_field);
        let mut left = work;
        while left > 0 && self.has_work() {
            let ticks = usize::try_from(left / per_tick)
                .unwrap_or(usize::MAX)
                .max(1);
            let spent = if !self.unicycle.is_finished() {
                advance_run(&mut self.unicycle, &self.moving_field, ticks) * per_tick
            } else if let Some(search) = self.search.as_mut() {
                let before = search.work_used();
                let finished = search.step(&self.field, left);
                let spent = search.work_used() - before;
                if finished {
                    let found = self
                        .search
                        .take()
                        .and_then(CriticalPointSearch::into_result);
                    if let Some(found) = found {
                        self.report.set_critical_points(&self.scene, found);
                    }
                }
                spent
            } else {
                advance_run(&mut self.point, &self.moving_field, ticks) * per_tick
            };
            left = left.saturating_sub(spent.max(1));
        }
        self.has_work()
    }

    /// Whether the search or a run is still under way.
    pub fn has_work(&self) -> bool {
        self.searching() || !self.unicycle.is_finished() || !self.point.is_finished()
    }

    /// Whether the critical-point search is under way (the report has no critical point yet).
    pub fn searching(&self) -> bool {
        self.search.is_some()
    }

    /// What is under way, for the status bar: the search with the share of its budget spent,
    /// and each run with the simulated time reached.
    pub fn progress(&self) -> Vec<String> {
        let mut parts = Vec::new();
        for run in [&self.unicycle, &self.point] {
            if !run.is_finished() {
                let run = run.simulation();
                parts.push(format!("{} run at t = {:.0} s", run.model.name(), run.time));
            }
        }
        if let Some(search) = &self.search {
            parts.push(format!(
                "critical points ({:.0} % of the budget)",
                100.0 * search.budget_spent()
            ));
        }
        parts
    }

    /// The heatmap's scale with `scaling`.
    pub fn heat_scale(&self, scaling: HeatScaling) -> HeatScale {
        self.heat_scales.get(scaling)
    }

    /// The run of `model`, so far while it is under way (its outcome is then
    /// [`apf_core::sim::Outcome::Running`]).
    pub fn simulation(&self, model: Model) -> &Simulation {
        match model {
            Model::Unicycle => self.unicycle.simulation(),
            Model::Point => self.point.simulation(),
        }
    }

    /// The start heading the run uses: the scene's, or −∇U_t at the start.
    pub fn start_heading(&self) -> f64 {
        self.scene.robot.heading.unwrap_or_else(|| {
            apf_core::sim::start_heading(&self.moving_field.frozen_at(0.0), &self.scene.robot)
        })
    }
}

/// The analysis of `scene` (with its field `field`) before the critical-point search, and the
/// search.
fn analysis_of(scene: &Scene, field: &Field) -> (AnalysisReport, CriticalPointSearch) {
    let options = AnalysisOptions {
        onset: None,
        ..AnalysisOptions::default()
    };
    let report = analysis::report::analyze_field_before_search(scene, field, options);
    let search = CriticalPointSearch::new(field, report.region, options.search);
    (report, search)
}

/// Advances `run` by at most `ticks`; the ticks integrated (at least one, the last tick).
fn advance_run(run: &mut Run, field: &Field, ticks: usize) -> u64 {
    let before = run.simulation().ticks.len();
    run.advance(field, ticks);
    (run.simulation().ticks.len() - before).max(1) as u64
}

#[cfg(test)]
mod tests {
    use super::*;
    use apf_core::analysis::report::analyze_field;
    use apf_core::sim::{Outcome, simulate};

    #[test]
    fn the_search_and_runs_fill_in_over_frames_and_end_as_the_cli_computes_them() {
        for preset in apf_core::presets::PRESETS {
            let scene = Scene::from_json(preset.json).expect("valid");
            let mut outputs = SceneOutputs::new(&scene, 1).expect("valid");
            assert!(outputs.searching() && outputs.has_work());
            assert!(outputs.report.critical_points.is_empty());
            // A small slice, so that every part spans several frames.
            let mut frames = 0;
            let mut saw_partial_run = false;
            while outputs.advance(2_000) {
                frames += 1;
                assert!(frames < 10_000, "{}", preset.name);
                let run = outputs.simulation(Model::Unicycle);
                saw_partial_run |= run.outcome == Outcome::Running && !run.ticks.is_empty();
                assert!(!outputs.progress().is_empty());
            }
            assert!(frames > 5 && saw_partial_run, "{}: {frames}", preset.name);
            let field = Field::new(&scene).expect("valid");
            let options = AnalysisOptions {
                onset: None,
                ..AnalysisOptions::default()
            };
            assert_eq!(
                outputs.report,
                analyze_field(&scene, &field, options),
                "{}",
                preset.name
            );
            for model in [Model::Unicycle, Model::Point] {
                let cli = simulate(&field, &scene.robot, model);
                assert_eq!(outputs.simulation(model), &cli, "{} {model:?}", preset.name);
            }
        }
    }

    #[test]
    fn a_scene_of_the_usual_size_is_complete_in_the_frame_that_made_it() {
        for preset in apf_core::presets::PRESETS {
            let scene = Scene::from_json(preset.json).expect("valid");
            let mut outputs = SceneOutputs::new(&scene, 1).expect("valid");
            assert!(!outputs.advance(WORK_PER_FRAME), "{}", preset.name);
        }
    }
}
