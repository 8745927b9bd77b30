//! The curves of the plots panel: the Figure 5 cross-section on an attractor's x' axis, U_t
//! along the free cross-section line, and U_t along the run. Computed when the panel is shown,
//! keyed by the revision and the inputs.

use apf_core::DVec2;
use apf_core::analysis::cross_section::{self, AxisProfile};

use apf_core::sim::{Model, Outcome};

use super::SceneOutputs;

/// Samples along each cross-section.
pub const PROFILE_SAMPLES: usize = 400;

/// The curves for one revision.
#[derive(Clone, Debug)]
pub struct PlotData {
    /// The revision they were computed from.
    pub revision: u64,
    /// The attractor of the axis profile.
    pub attractor: usize,
    /// The axis profile (`None` when the attractor does not exist or lies on the goal).
    pub axis: Option<AxisProfile>,
    /// The free section line and U_t along it, as (distance from A, U_t).
    pub section: Option<([DVec2; 2], Vec<[f64; 2]>)>,
    /// U_t at each tick of the unicycle run (of the run so far when it was under way).
    pub path_potential: Vec<f64>,
}

impl PlotData {
    /// Whether these are the curves of `attractor` and `section` for `outputs`.
    pub fn is_for(
        &self,
        outputs: &SceneOutputs,
        attractor: usize,
        section: Option<[DVec2; 2]>,
    ) -> bool {
        // A run under way keeps the curve of its start; it is computed once the run is finished.
        let run = outputs.simulation(Model::Unicycle);
        let run_current =
            run.outcome == Outcome::Running || run.ticks.len() == self.path_potential.len();
        self.revision == outputs.revision
            && run_current
            && self.attractor == attractor
            && self.section.as_ref().map(|(line, _)| *line) == section
    }

    /// Computes the curves.
    pub fn new(outputs: &SceneOutputs, attractor: usize, section: Option<[DVec2; 2]>) -> Self {
        let field = &outputs.field;
        Self {
            revision: outputs.revision,
            attractor,
            axis: cross_section::axis_profile(field, attractor, PROFILE_SAMPLES),
            section: section.map(|[from, to]| {
                (
                    [from, to],
                    cross_section::line_profile(field, from, to, PROFILE_SAMPLES),
                )
            }),
            path_potential: outputs
                .simulation(Model::Unicycle)
                .ticks
                .iter()
                .map(|k| field.value(k.position))
                .collect(),
        }
    }
}
