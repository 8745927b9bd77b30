//! What depends on the scene alone: the field, the analysis (without the numeric onset, which
//! fills in later), both simulations, and the heatmap's colour scales, fitted to the scene once
//! per revision (never to the part of it shown, so a zoom keeps every colour's value).

use apf_core::analysis::{self, AnalysisOptions, AnalysisReport, HeatScale, HeatScaling};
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
    /// Both scales of `field` over `region`.
    pub fn new(field: &Field, region: apf_core::scene::Region) -> Self {
        Self {
            clamped: HeatScale::for_scene(field, region, HeatScaling::Clamped),
            log: HeatScale::for_scene(field, region, HeatScaling::Log),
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
        let heat_scales = HeatScales::new(&field, report.region);
        Some(Self {
            revision,
            scene: scene.clone(),
            field,
            report,
            unicycle,
            point,
            heat_scales,
        })
    }

    /// The heatmap's scale with `scaling`.
    pub fn heat_scale(&self, scaling: HeatScaling) -> HeatScale {
        self.heat_scales.get(scaling)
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
