//! The bifurcation diagram of one attractor, one α sample per step, computed only when a panel
//! asks for it. It does not depend on the attractor's own α, so moving the α_a slider keeps it.

use apf_core::Scene;
use apf_core::analysis::bifurcation::{BifurcationScan, BranchPoint};

use super::SceneOutputs;
use super::scheduler::Job;

/// Samples of α/α̃ in [0, 1.5] (step 1.5/40, never exactly 1).
pub const SAMPLES: usize = 41;
/// The top of the diagram, as a multiple of α̃.
pub const MAX_RATIO: f64 = 1.5;
/// How far from the x' axis a critical point may lie to be drawn, in metres.
pub const BAND: f64 = 0.3;

/// The scene with attractor `index`'s intensity left out: what the diagram depends on.
pub fn key_scene(scene: &Scene, index: usize) -> Scene {
    let mut key = scene.clone();
    if let Some(a) = key.attractors.get_mut(index) {
        a.alpha = None;
        a.alpha_ratio = None;
    }
    key
}

/// The diagram under way or finished.
#[derive(Clone, Debug)]
pub struct BifurcationJob {
    /// The attractor.
    pub index: usize,
    /// The scene it was computed for, without that attractor's intensity.
    pub key: Scene,
    /// α̃ of the attractor, the unit of the diagram's x axis.
    pub alpha_tilde: f64,
    scan: BifurcationScan,
}

impl BifurcationJob {
    /// The job for attractor `index` of `outputs`; `None` when α̃ does not exist or the
    /// attractor lies on the goal.
    pub fn new(outputs: &SceneOutputs, index: usize) -> Option<Self> {
        let alpha_tilde = outputs.report.attractors.get(index)?.alpha_tilde?;
        let scan = BifurcationScan::new(
            &outputs.field,
            outputs.scene.default_region(),
            index,
            alpha_tilde,
            MAX_RATIO,
            SAMPLES,
            BAND,
        )?;
        Some(Self {
            index,
            key: key_scene(&outputs.scene, index),
            alpha_tilde,
            scan,
        })
    }

    /// Whether this job is the diagram of attractor `index` of `scene`.
    pub fn is_for(&self, scene: &Scene, index: usize) -> bool {
        self.index == index && self.key == key_scene(scene, index)
    }

    /// The fraction of samples done, from 0 to 1.
    pub fn progress(&self) -> f64 {
        self.scan.progress()
    }

    /// Whether the diagram is complete.
    pub fn is_done(&self) -> bool {
        self.scan.is_done()
    }

    /// The points found so far, sorted by ratio, then x'.
    pub fn points(&self) -> &[BranchPoint] {
        self.scan.points()
    }
}

impl Job for BifurcationJob {
    fn name(&self) -> &'static str {
        "bifurcation diagram"
    }

    fn has_work(&self) -> bool {
        !self.scan.is_done()
    }

    fn runs_while_interacting(&self) -> bool {
        false
    }

    fn step(&mut self) {
        self.scan.step();
    }
}
