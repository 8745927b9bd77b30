//! The derived data: everything the viewer shows that `apf_core` computes from the document and
//! the settings. It is brought up to date once per frame, before anything is drawn, from the
//! document's revision (never by comparing copies of the scene), at draft detail while the user
//! drags. The slow parts are incremental [`scheduler::Job`]s that share one frame budget.
//! Nothing here uses egui, and nothing is persisted.

pub mod bifurcation;
pub mod drawing;
pub mod onset;
pub mod plots;
pub mod scene_outputs;
pub mod scheduler;

pub use bifurcation::BifurcationJob;
pub use drawing::{Detail, GridKey, GridOutputs, StreamOutputs};
pub use onset::{OnsetJob, OnsetResult};
pub use plots::PlotData;
pub use scene_outputs::{HeatScales, SceneOutputs};
pub use scheduler::{Job, Scheduler, Turn};

use apf_core::DVec2;
use apf_core::analysis::LevelSpacing;
use apf_core::scene::Region;

use crate::document::Document;
use crate::sweep::SweepJob;

/// Every derived output and job.
#[derive(Default)]
pub struct Derived {
    /// The scene-level outputs of the document's revision.
    pub scene: Option<SceneOutputs>,
    /// The grid and isolines of the visible region.
    pub grid: Option<GridOutputs>,
    /// The streamlines.
    pub streams: Option<StreamOutputs>,
    /// The numeric onsets of the revision shown.
    pub onset: Option<OnsetJob>,
    /// The bifurcation diagram a panel asked for.
    pub bifurcation: Option<BifurcationJob>,
    /// The curves of the plots panel, when it is shown.
    pub plots: Option<PlotData>,
    /// The sweep under way or finished (started by the user, not by the revision).
    pub sweep: Option<SweepJob>,
    /// The last known onset of each attractor, kept across revisions until the new one is
    /// known, so the slider can show it as stale meanwhile.
    last_onsets: Vec<Option<f64>>,
    scheduler: Scheduler,
    generation: u64,
}

/// What is known of an attractor's numeric onset in this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OnsetView {
    /// Known for this scene.
    Known(f64),
    /// Being recomputed; this was the value before the last change.
    Stale(f64),
    /// Being computed, with no earlier value.
    Pending,
    /// The search ran out of its work budget.
    Unknown,
    /// No trial intensity makes a spurious minimum.
    None,
}

/// What the canvas needs drawn this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawingRequest {
    /// The visible part of the world; `None` before the canvas has a size.
    pub region: Option<Region>,
    /// The detail.
    pub detail: Detail,
    /// The number of isolines.
    pub isoline_count: usize,
    /// Their spacing.
    pub spacing: LevelSpacing,
    /// Whether the isolines are traced on the CPU (else the GPU draws them from the levels).
    pub trace_isolines: bool,
}

impl Derived {
    /// The scene-level outputs.
    pub fn outputs(&self) -> Option<&SceneOutputs> {
        self.scene.as_ref()
    }

    /// Brings the scene-level outputs up to the document's revision, shows them at `time` (the
    /// timeline's, for moving obstacles), and advances their search and runs by one frame's
    /// work ([`scene_outputs::WORK_PER_FRAME`]). Returns whether anything was computed.
    pub fn update_scene(&mut self, document: &Document, time: f64) -> bool {
        let revision = document.revision();
        if self.scene.as_ref().is_some_and(|s| s.revision == revision) {
            self.remember_onsets();
            let Some(outputs) = self.scene.as_mut() else {
                return false;
            };
            let moved = outputs.show_time(document.scene(), time);
            // Moving obstacles: the onset is of the field at the time shown, searched once the
            // time rests (during playback each frame has a new one, and a search per frame
            // would only be thrown away).
            if moved {
                self.onset = None;
            } else if self.onset.is_none() {
                self.onset = Some(OnsetJob::new(outputs));
            }
            if !outputs.has_work() {
                return moved;
            }
            outputs.advance(scene_outputs::WORK_PER_FRAME);
            return true;
        }
        self.remember_onsets();
        self.scene = SceneOutputs::new(document.scene(), revision);
        if let Some(outputs) = self.scene.as_mut() {
            outputs.show_time(document.scene(), time);
            outputs.advance(scene_outputs::WORK_PER_FRAME);
        }
        let count = self.scene.as_ref().map_or(0, |s| s.report.attractors.len());
        if self.last_onsets.len() != count {
            // Attractors were added or removed: the old values no longer match by index.
            self.last_onsets = vec![None; count];
        }
        self.onset = self.scene.as_ref().map(OnsetJob::new);
        if let (Some(job), Some(outputs)) = (&self.bifurcation, &self.scene)
            && !job.is_for(&outputs.scene, job.index)
        {
            self.bifurcation = None;
        }
        true
    }

    /// Brings the grid, the isolines and the streamlines up to date. Returns whether anything
    /// was recomputed.
    pub fn update_drawing(&mut self, request: DrawingRequest) -> bool {
        let Some(outputs) = &self.scene else {
            return false;
        };
        let mut changed = false;
        if let Some(region) = request.region {
            let key = GridKey::new(
                (outputs.revision, outputs.shown_time.to_bits()),
                region,
                request.detail,
                request.isoline_count,
                request.spacing,
                request.trace_isolines,
            );
            if self.grid.as_ref().is_none_or(|g| g.key != key) {
                self.generation += 1;
                self.grid = Some(GridOutputs::new(outputs, key, self.generation));
                changed = true;
            }
        }
        let seeds = request.detail.streamline_seeds;
        if self.streams.as_ref().is_none_or(|s| {
            s.revision != (outputs.revision, outputs.shown_time.to_bits()) || s.seeds != seeds
        }) {
            self.streams = Some(StreamOutputs::new(outputs, seeds));
            changed = true;
        }
        changed
    }

    /// Brings the plots' curves up to date for `attractor` and the free `section`, and starts
    /// the attractor's bifurcation diagram (the plots panel asks each frame it is shown).
    pub fn request_plots(&mut self, attractor: usize, section: Option<[DVec2; 2]>) {
        if let Some(outputs) = &self.scene
            && self
                .plots
                .as_ref()
                .is_none_or(|p| !p.is_for(outputs, attractor, section))
        {
            self.plots = Some(PlotData::new(outputs, attractor, section));
        }
        self.request_bifurcation(attractor);
    }

    /// Starts the bifurcation diagram of attractor `index` unless it is computed or under way.
    pub fn request_bifurcation(&mut self, index: usize) {
        let Some(outputs) = &self.scene else {
            return;
        };
        if self
            .bifurcation
            .as_ref()
            .is_some_and(|job| job.is_for(&outputs.scene, index))
        {
            return;
        }
        self.bifurcation = BifurcationJob::new(outputs, index);
    }

    /// The bifurcation diagram of attractor `index` of the scene shown, when one is computed or
    /// under way.
    pub fn bifurcation_for(&self, index: usize) -> Option<&BifurcationJob> {
        let outputs = self.scene.as_ref()?;
        self.bifurcation
            .as_ref()
            .filter(|job| job.is_for(&outputs.scene, index))
    }

    /// Runs the jobs for one frame's budget (see [`Scheduler::run`]) and copies the finished
    /// onsets into the report.
    pub fn run_jobs(&mut self, interacting: bool, time_left: impl FnMut() -> bool) -> Turn {
        let mut jobs: Vec<&mut dyn Job> = Vec::new();
        if let Some(job) = self.onset.as_mut() {
            jobs.push(job);
        }
        if let Some(job) = self.bifurcation.as_mut() {
            jobs.push(job);
        }
        if let Some(job) = self.sweep.as_mut() {
            jobs.push(job);
        }
        let turn = self.scheduler.run(&mut jobs, interacting, time_left);
        self.apply_onsets();
        turn
    }

    /// Whether the scene-level outputs still have work (a search or a run under way).
    pub fn scene_has_work(&self) -> bool {
        self.scene.as_ref().is_some_and(SceneOutputs::has_work)
    }

    /// The names of the jobs with work left, for the status bar: "analysis" while the scene's
    /// search or runs are under way, then the incremental jobs.
    pub fn busy(&self) -> Vec<&'static str> {
        let jobs: [Option<&dyn Job>; 3] = [
            self.onset.as_ref().map(|j| j as &dyn Job),
            self.bifurcation.as_ref().map(|j| j as &dyn Job),
            self.sweep.as_ref().map(|j| j as &dyn Job),
        ];
        let analysis = self.scene_has_work().then_some("analysis");
        analysis
            .into_iter()
            .chain(
                jobs.into_iter()
                    .flatten()
                    .filter(|job| job.has_work())
                    .map(|job| job.name()),
            )
            .collect()
    }

    /// What is known of attractor `index`'s onset, with the last value while it is recomputed.
    pub fn onset_view(&self, index: usize) -> OnsetView {
        let result = self
            .onset
            .as_ref()
            .and_then(|job| job.results.get(index).copied().flatten());
        match result {
            Some(result) => match result.onset {
                Some(onset) => OnsetView::Known(onset),
                None if result.incomplete => OnsetView::Unknown,
                None => OnsetView::None,
            },
            None => match self.last_onsets.get(index).copied().flatten() {
                Some(last) => OnsetView::Stale(last),
                None => OnsetView::Pending,
            },
        }
    }

    /// Whether every onset of the revision and time shown is known (not while the timeline
    /// moves moving obstacles: the search waits for it to rest).
    pub fn onset_done(&self) -> bool {
        match (&self.onset, &self.scene) {
            (Some(job), Some(outputs)) => job.time == outputs.shown_time && job.is_done(),
            (None, Some(_)) => false,
            (_, None) => true,
        }
    }

    /// Keeps the onsets known so far, shown as stale while the next ones are searched.
    fn remember_onsets(&mut self) {
        let Some(outputs) = &self.scene else {
            return;
        };
        let count = outputs.report.attractors.len();
        self.last_onsets.resize(count, None);
        for (last, report) in self.last_onsets.iter_mut().zip(&outputs.report.attractors) {
            if report.numeric_alpha_onset.is_some() {
                *last = report.numeric_alpha_onset;
            }
        }
    }

    /// Copies the finished onsets into the report of the same revision and time.
    fn apply_onsets(&mut self) {
        let (Some(outputs), Some(job)) = (self.scene.as_mut(), self.onset.as_ref()) else {
            return;
        };
        if job.revision != outputs.revision || job.time != outputs.shown_time {
            return;
        }
        for (report, result) in outputs.report.attractors.iter_mut().zip(&job.results) {
            if let Some(result) = result {
                report.numeric_alpha_onset = result.onset;
                report.numeric_onset_incomplete = result.incomplete;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use apf_core::Scene;

    #[test]
    fn the_onset_fills_in_step_by_step_and_matches_the_core() {
        let scene = Scene::paper_default();
        let document = Document::new(scene.clone());
        let mut derived = Derived::default();
        assert!(derived.update_scene(&document, 0.0));
        assert!(!derived.update_scene(&document, 0.0), "same revision");
        let mut frames = 0;
        while derived.run_jobs(false, || false).work_left {
            frames += 1;
            assert!(frames < 300);
        }
        assert!(frames > 3, "one search a frame, not all at once");
        let onset = derived
            .outputs()
            .and_then(|s| s.report.attractors[0].numeric_alpha_onset);
        // The same onset from `apf analyze`'s code path.
        let field = apf_core::Field::new(&scene).expect("valid");
        let report = apf_core::analysis::report::analyze_field(
            &scene,
            &field,
            apf_core::analysis::AnalysisOptions::default(),
        );
        assert_eq!(onset, report.attractors[0].numeric_alpha_onset);
        assert!(onset.is_some_and(|a| a > 0.0));
    }

    #[test]
    fn with_moving_obstacles_the_onset_is_of_the_field_at_the_time_shown() {
        let scene = apf_core::presets::preset("crossing-obstacle")
            .and_then(|p| p.scene().ok())
            .expect("a preset");
        let document = Document::new(scene.clone());
        let mut derived = Derived::default();
        let onset_at = |derived: &mut Derived, time: f64| {
            derived.update_scene(&document, time);
            let mut frames = 0;
            // The analysis and the runs finish first, then the onset.
            while !derived.onset_done() || derived.outputs().is_some_and(SceneOutputs::has_work) {
                derived.update_scene(&document, time);
                derived.run_jobs(false, || false);
                frames += 1;
                assert!(frames < 2000, "the onset at {time} s finishes");
            }
            derived
                .outputs()
                .and_then(|s| s.report.attractors[0].numeric_alpha_onset)
        };
        let at_start = onset_at(&mut derived, 0.0);
        let later = onset_at(&mut derived, 20.0);
        // Each is the core's onset of the field frozen then; they differ, as the obstacle moved
        // (before, the onset of t = 0 stayed on at 20 s, beside a spurious minimum it missed).
        for (time, onset) in [(0.0, at_start), (20.0, later)] {
            let frozen = scene.frozen_at(time).expect("valid");
            let field = apf_core::Field::new(&frozen).expect("valid");
            let report = apf_core::analysis::report::analyze_field(
                &frozen,
                &field,
                apf_core::analysis::AnalysisOptions::default(),
            );
            assert_eq!(
                onset, report.attractors[0].numeric_alpha_onset,
                "at {time} s"
            );
        }
        assert_ne!(at_start, later);
    }

    #[test]
    fn the_last_onset_shows_as_stale_until_the_new_one_is_known() {
        let mut document = Document::new(Scene::paper_default());
        let mut derived = Derived::default();
        derived.update_scene(&document, 0.0);
        assert_eq!(derived.onset_view(0), OnsetView::Pending);
        while derived.run_jobs(false, || true).work_left {}
        let OnsetView::Known(first) = derived.onset_view(0) else {
            panic!("known: {:?}", derived.onset_view(0));
        };
        let to = DVec2::new(0.6, -0.5);
        let edit = crate::document::DocumentEdit::Move(apf_core::edit::Element::Attractor(0), to);
        document.apply(&edit, None).expect("valid");
        derived.update_scene(&document, 0.0);
        assert_eq!(derived.onset_view(0), OnsetView::Stale(first));
        // Progress is reported while the search runs.
        derived.run_jobs(false, || false);
        derived.run_jobs(false, || false);
        assert!(
            derived
                .onset
                .as_ref()
                .and_then(|j| j.progress(0))
                .is_some_and(|(n, _)| n >= 1)
        );
        // A second change before the first finished keeps the last known value.
        let edit = crate::document::DocumentEdit::Move(
            apf_core::edit::Element::Attractor(0),
            DVec2::new(0.6, -0.55),
        );
        document.apply(&edit, None).expect("valid");
        derived.update_scene(&document, 0.0);
        assert_eq!(derived.onset_view(0), OnsetView::Stale(first));
        while derived.run_jobs(false, || true).work_left {}
        let OnsetView::Known(second) = derived.onset_view(0) else {
            panic!("known: {:?}", derived.onset_view(0));
        };
        assert_ne!(first, second, "the attractor moved");
        // Adding an attractor: no stale value for anyone (indices no longer match).
        let add = crate::document::DocumentEdit::AddAttractor(DVec2::new(0.5, 1.0));
        document.apply(&add, None).expect("valid");
        derived.update_scene(&document, 0.0);
        assert_eq!(derived.onset_view(0), OnsetView::Pending);
    }

    #[test]
    fn the_bifurcation_runs_on_request_and_survives_alpha_changes() {
        let mut document = Document::new(Scene::paper_default());
        let mut derived = Derived::default();
        derived.update_scene(&document, 0.0);
        assert!(derived.bifurcation_for(0).is_none());
        derived.request_bifurcation(0);
        while derived.run_jobs(false, || true).work_left {}
        let points = derived.bifurcation_for(0).expect("computed").points().len();
        assert!(points > 41, "{points}");
        // Changing this attractor's α keeps the diagram; moving it drops it.
        let edit = crate::document::DocumentEdit::SetAlpha(0, 0.01);
        document.apply(&edit, None).expect("valid");
        derived.update_scene(&document, 0.0);
        assert!(derived.bifurcation_for(0).is_some_and(|j| j.is_done()));
        let to = DVec2::new(0.6, -0.6);
        let edit = crate::document::DocumentEdit::Move(apf_core::edit::Element::Attractor(0), to);
        document.apply(&edit, None).expect("valid");
        derived.update_scene(&document, 0.0);
        assert!(derived.bifurcation_for(0).is_none());
    }
}
