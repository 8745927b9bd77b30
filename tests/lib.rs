//! Shared helpers for the workspace tests (see `it/`).

use apf_core::analysis::{self, AnalysisOptions, AnalysisReport};
use apf_core::sim::{self, Model, Simulation};
use apf_core::{Field, Scene, presets};

/// The preset `name`, parsed.
pub fn preset(name: &str) -> Scene {
    let preset = presets::preset(name).unwrap_or_else(|| panic!("no preset {name}"));
    preset.scene().unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// Simulates `scene` with `model`.
pub fn run(scene: &Scene, model: Model) -> Simulation {
    let field = Field::new(scene).unwrap_or_else(|e| panic!("invalid scene: {e}"));
    sim::simulate(&field, &scene.robot, model)
}

/// The analysis of `scene` without the numeric onset (the slow part).
pub fn analyze_without_onset(scene: &Scene) -> AnalysisReport {
    let options = AnalysisOptions {
        onset: None,
        ..Default::default()
    };
    analysis::analyze(scene, options).unwrap_or_else(|e| panic!("invalid scene: {e}"))
}
