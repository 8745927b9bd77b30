//! What depends on the scene alone: the field, the analysis (without the numeric onset, which
//! fills in later) and both simulations.

use apf_core::analysis::{self, AnalysisOptions, AnalysisReport};
use apf_core::sim::{self, Model, Simulation};
use apf_core::{Field, Scene};

/// The scene-level outputs of one revision.
#[derive(Clone, Debug)]
pub struct SceneOutputs {
    /// The document revision these were computed from.
    pub revision: u64,
    /// The scene of that revision.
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
    pub fn new(scene: &Scene, revision: u64) -> Option<Self> {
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
            revision,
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

    /// The start heading the run uses: the scene's, or −∇U_t at the start.
    pub fn start_heading(&self) -> f64 {
        self.scene
            .robot
            .heading
            .unwrap_or_else(|| sim::start_heading(&self.field, &self.scene.robot))
    }
}
