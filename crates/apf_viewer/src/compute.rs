//! The derived data the viewer draws, all computed by `apf_core` and cached by its inputs. Nothing
//! here is persisted; everything can be rebuilt from the scene and the settings.
//!
//! The per-frame work (field, analysis without onset, both simulations, grid, isolines,
//! streamlines) runs only when its inputs change. The numeric onset, which costs dozens of
//! critical-point searches, runs one search per frame through
//! [`apf_core::analysis::onset_search::OnsetSearch`], and only while nothing is being dragged.

use apf_core::analysis::onset_search::OnsetSearch;
use apf_core::analysis::{
    self, AnalysisOptions, AnalysisReport, Grid, Isoline, LevelSpacing, OnsetOptions, Streamline,
    StreamlineOptions,
};
use apf_core::scene::Region;
use apf_core::sim::{self, Model, Simulation};
use apf_core::{Field, Scene};
use serde::{Deserialize, Serialize};

/// How finely the field is sampled and how many streamlines are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Detail {
    /// Grid cells along the larger side of the visible region.
    pub grid_cells: usize,
    /// Streamline seeds over the analysis region.
    pub streamline_seeds: usize,
}

impl Detail {
    /// At rest.
    pub const FULL: Self = Self {
        grid_cells: 260,
        streamline_seeds: 56,
    };
    /// While dragging: a quarter of the nodes, so that every frame stays cheap.
    pub const DRAFT: Self = Self {
        grid_cells: 130,
        streamline_seeds: 32,
    };
}

/// How the heatmap maps U_t to colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeatScale {
    /// Linear up to the 85th percentile of the visible values, clamped above.
    #[default]
    Clamped,
    /// Logarithmic in U − min U.
    Log,
}

/// Everything that depends on the scene alone.
#[derive(Clone, Debug)]
pub struct SceneOutputs {
    /// The scene these were computed from.
    pub scene: Scene,
    /// Its field.
    pub field: Field,
    /// The analysis, the object of `apf analyze`; the numeric onsets fill in as they finish.
    pub report: AnalysisReport,
    /// The unicycle run, eqs. (22)–(24).
    pub unicycle: Simulation,
    /// The holonomic point run.
    pub point: Simulation,
}

impl SceneOutputs {
    /// Computes everything for a scene; `None` when the scene is invalid.
    pub fn new(scene: &Scene) -> Option<Self> {
        let field = Field::new(scene).ok()?;
        let report = analysis::report::analyze_field(
            scene,
            &field,
            AnalysisOptions {
                onset: None,
                ..AnalysisOptions::default()
            },
        );
        let unicycle = sim::simulate(&field, &scene.robot, Model::Unicycle);
        let point = sim::simulate(&field, &scene.robot, Model::Point);
        Some(Self {
            scene: scene.clone(),
            field,
            report,
            unicycle,
            point,
        })
    }

    /// The run of `model`.
    pub fn simulation(&self, model: Model) -> &Simulation {
        match model {
            Model::Unicycle => &self.unicycle,
            Model::Point => &self.point,
        }
    }
}

/// The inputs of [`GridOutputs`].
#[derive(Clone, Debug, PartialEq)]
pub struct GridKey {
    /// The scene.
    pub scene: Scene,
    /// The sampled region (the visible part of the world).
    pub region: Region,
    /// Nodes along x and y.
    pub nodes: [usize; 2],
    /// The number of isolines.
    pub isoline_count: usize,
    /// Their spacing.
    pub spacing: LevelSpacing,
}

/// The sampled field and its isolines.
#[derive(Clone, Debug)]
pub struct GridOutputs {
    /// What these were computed from.
    pub key: GridKey,
    /// U_t on the grid.
    pub grid: Grid,
    /// The isolines at [`analysis::isoline_levels`].
    pub isolines: Vec<Isoline>,
}

/// The streamlines and what they were computed from.
#[derive(Clone, Debug)]
pub struct StreamOutputs {
    /// The scene and the seed count.
    pub key: (Scene, usize),
    /// One streamline per seed.
    pub lines: Vec<Streamline>,
}

/// The incremental numeric onsets of one scene, one attractor after the other.
#[derive(Clone, Debug)]
pub struct OnsetJob {
    /// The scene being searched.
    pub scene: Scene,
    /// The search under way, if any.
    pub current: Option<OnsetSearch>,
    /// The next attractor to start.
    pub next: usize,
    /// The finished results, by attractor.
    pub results: Vec<Option<Option<f64>>>,
    /// Whether each finished search ran out of its work budget.
    pub incomplete: Vec<bool>,
}

/// All cached outputs.
#[derive(Default)]
pub struct Cache {
    /// The scene-level outputs.
    pub scene: Option<SceneOutputs>,
    /// The grid and isolines.
    pub grid: Option<GridOutputs>,
    /// The streamlines.
    pub streams: Option<StreamOutputs>,
    /// The numeric onset job.
    pub onset: Option<OnsetJob>,
}

impl Cache {
    /// Brings the scene-level outputs up to date. Returns whether anything was recomputed.
    pub fn update_scene(&mut self, scene: &Scene) -> bool {
        if self.scene.as_ref().is_some_and(|s| &s.scene == scene) {
            return false;
        }
        if let Some(outputs) = SceneOutputs::new(scene) {
            self.scene = Some(outputs);
            self.apply_onsets();
        }
        true
    }

    /// Brings the grid, the isolines and the streamlines up to date for `region` at `detail`.
    /// Returns whether anything was recomputed.
    pub fn update_drawing(
        &mut self,
        region: Region,
        detail: Detail,
        isoline_count: usize,
        spacing: LevelSpacing,
    ) -> bool {
        let Some(outputs) = &self.scene else {
            return false;
        };
        let size = region.size();
        let cell = size.max_element() / detail.grid_cells.max(8) as f64;
        let nodes = [
            ((size.x / cell).ceil() as usize + 1).clamp(2, 1024),
            ((size.y / cell).ceil() as usize + 1).clamp(2, 1024),
        ];
        let key = GridKey {
            scene: outputs.scene.clone(),
            region,
            nodes,
            isoline_count,
            spacing,
        };
        let mut changed = false;
        if self.grid.as_ref().is_none_or(|g| g.key != key) {
            let grid = Grid::sample(&outputs.field, region, nodes[0], nodes[1]);
            let levels = analysis::isoline_levels(&grid, isoline_count, spacing);
            let isolines = analysis::isolines(&grid, &levels);
            self.grid = Some(GridOutputs {
                key,
                grid,
                isolines,
            });
            changed = true;
        }
        let stream_key = (outputs.scene.clone(), detail.streamline_seeds);
        if self.streams.as_ref().is_none_or(|s| s.key != stream_key) {
            let analysis_region = outputs.report.region;
            let seeds = analysis::streamline_seeds(analysis_region, detail.streamline_seeds);
            let lines = analysis::streamlines(
                &outputs.field,
                analysis_region,
                &seeds,
                StreamlineOptions::for_region(analysis_region),
            );
            self.streams = Some(StreamOutputs {
                key: stream_key,
                lines,
            });
            changed = true;
        }
        changed
    }

    /// Runs one critical-point search of the numeric onset. Returns whether work remains.
    pub fn step_onset(&mut self) -> bool {
        let Some(outputs) = &self.scene else {
            return false;
        };
        let count = outputs.report.attractors.len();
        if self.onset.as_ref().is_none_or(|j| j.scene != outputs.scene) {
            self.onset = Some(OnsetJob {
                scene: outputs.scene.clone(),
                current: None,
                next: 0,
                results: vec![None; count],
                incomplete: vec![false; count],
            });
        }
        let region = outputs.report.region;
        let Some(job) = self.onset.as_mut() else {
            return false;
        };
        if job.current.is_none() {
            if job.next >= count {
                return false;
            }
            let index = job.next;
            job.next += 1;
            let reference = outputs.report.attractors[index].alpha_tilde;
            job.current = OnsetSearch::new(
                &outputs.field,
                region,
                index,
                reference,
                OnsetOptions::default(),
            );
            if job.current.is_none() {
                job.results[index] = Some(None);
            }
            return true;
        }
        if let Some(search) = job.current.as_mut()
            && let Some(result) = search.step()
        {
            job.results[search.index()] = Some(result);
            job.incomplete[search.index()] = search.incomplete();
            job.current = None;
            self.apply_onsets();
        }
        true
    }

    /// Whether every onset of the current scene is known.
    pub fn onset_done(&self) -> bool {
        match (&self.scene, &self.onset) {
            (Some(s), Some(job)) => job.scene == s.scene && job.results.iter().all(Option::is_some),
            (Some(s), None) => s.report.attractors.is_empty(),
            _ => true,
        }
    }

    /// Copies the finished onsets into the report.
    fn apply_onsets(&mut self) {
        if let (Some(outputs), Some(job)) = (self.scene.as_mut(), self.onset.as_ref())
            && job.scene == outputs.scene
        {
            for ((report, result), incomplete) in outputs
                .report
                .attractors
                .iter_mut()
                .zip(&job.results)
                .zip(&job.incomplete)
            {
                if let Some(onset) = result {
                    report.numeric_alpha_onset = *onset;
                    report.numeric_onset_incomplete = *incomplete;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn onset_fills_in_step_by_step() {
        let mut cache = Cache::default();
        let scene = Scene::paper_default();
        assert!(cache.update_scene(&scene));
        assert!(!cache.update_scene(&scene));
        let mut steps = 0;
        while cache.step_onset() {
            steps += 1;
            assert!(steps < 300);
        }
        assert!(cache.onset_done());
        let onset = cache
            .scene
            .as_ref()
            .and_then(|s| s.report.attractors[0].numeric_alpha_onset);
        assert!(onset.is_some_and(|a| a > 0.0));
    }
}
