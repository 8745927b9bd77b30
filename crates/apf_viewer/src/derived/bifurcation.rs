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

/// Whether the diagram of attractor `index` is the same for scenes `a` and `b`: they differ at
/// most in that attractor's intensity and in the robot (the critical points depend on neither).
/// Compared in place, without copying either scene.
pub fn same_diagram(a: &Scene, b: &Scene, index: usize) -> bool {
    let attractors_match = a.attractors.len() == b.attractors.len()
        && a.attractors
            .iter()
            .zip(&b.attractors)
            .enumerate()
            .all(|(i, (x, y))| {
                if i == index {
                    x.position == y.position && x.gamma == y.gamma
                } else {
                    x == y
                }
            });
    attractors_match
        && a.goal == b.goal
        && a.obstacles == b.obstacles
        && a.zero_threshold == b.zero_threshold
        && a.region == b.region
}

/// The diagram under way or finished.
#[derive(Clone, Debug)]
pub struct BifurcationJob {
    /// The attractor.
    pub index: usize,
    /// The scene it was computed for (its intensity of attractor `index` does not matter).
    pub scene: Scene,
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
            scene: outputs.scene.clone(),
            alpha_tilde,
            scan,
        })
    }

    /// Whether this job is the diagram of attractor `index` of `scene`.
    pub fn is_for(&self, scene: &Scene, index: usize) -> bool {
        self.index == index && same_diagram(&self.scene, scene, index)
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
