//! A family of robot paths drawn over a figure: one run per value of a swept parameter, as in the
//! paper's Figures 10a (start heights) and 12a (attractor intensities). Built here, from
//! `apf_core::sweep`, so that `apf render --sweep` and the viewer's export of a sweep draw the
//! very same family.

use apf_core::sim::Model;
use apf_core::sweep;
use apf_core::{DVec2, Scene};

use crate::FigureError;
use crate::decimate::{MAX_FIGURE_PATH_POINTS, simplify_to};

/// The most members a figure draws (each is a full-resolution path in the SVG).
pub const MAX_MEMBERS: usize = 500;

/// The swept parameter and each member's value and path.
#[derive(Clone, Debug, PartialEq)]
pub struct PathFamily {
    /// The parameter's field path, e.g. `attractors.0.alpha_ratio`, for the legend.
    pub param: String,
    /// (value, path) of each run, in the order of the values.
    pub members: Vec<(f64, Vec<DVec2>)>,
}

impl PathFamily {
    /// Simulates the family of `scene` over `count` values of `param` from `from` to `to`
    /// (`apf_core::sweep`), one run after the other.
    pub fn simulate(
        scene: &Scene,
        param: &str,
        from: f64,
        to: f64,
        count: usize,
        model: Model,
    ) -> Result<Self, FigureError> {
        if count == 0 || count > MAX_MEMBERS {
            return Err(FigureError::TooManyPaths(count));
        }
        let members = sweep::members(scene, param, from, to, count).map_err(FigureError::Sweep)?;
        Self::run(scene, param, members, model)
    }

    /// The family of `scene` over the given `values` of `param` (not evenly spaced: the paper's
    /// α_a = 0.4, 0.6 and 0.9 α̃ of Figure 12a), with the checks of [`PathFamily::simulate`].
    pub fn simulate_values(
        scene: &Scene,
        param: &str,
        values: &[f64],
        model: Model,
    ) -> Result<Self, FigureError> {
        if values.is_empty() || values.len() > MAX_MEMBERS {
            return Err(FigureError::TooManyPaths(values.len()));
        }
        let members = values
            .iter()
            .map(|&value| sweep::apply_parameter(scene, param, value).map(|m| (value, m)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(FigureError::Sweep)?;
        let total: f64 = members
            .iter()
            .map(|(_, m)| m.robot.max_time * m.robot.control_rate)
            .sum();
        if total > sweep::MAX_SWEEP_TICKS {
            return Err(FigureError::Sweep(sweep::SweepError::TooMuchWork {
                count: values.len(),
                total,
            }));
        }
        Self::run(scene, param, members, model)
    }

    /// Runs each member in turn and keeps its path.
    fn run(
        scene: &Scene,
        param: &str,
        members: Vec<(f64, Scene)>,
        model: Model,
    ) -> Result<Self, FigureError> {
        let count = members.len();
        // Each path is decimated as soon as it is simulated, to a quarter pixel of the largest
        // figure, so that the family holds a bounded number of points however long the runs.
        let tolerance = scene.default_region().size().max_element() / (4.0 * 8000.0);
        let cap = (MAX_FIGURE_PATH_POINTS / count.max(1)).max(16);
        let members = members
            .into_iter()
            .enumerate()
            .map(|(index, (value, member))| {
                let (_, run) = sweep::run_member(&member, model, index, value)?;
                let path: Vec<DVec2> = run.ticks.iter().map(|t| t.position).collect();
                Ok((value, simplify_to(&path, tolerance, cap)))
            })
            .collect::<Result<Vec<_>, FigureError>>()?;
        Ok(Self {
            param: param.to_owned(),
            members,
        })
    }

    /// Where `value` lies between the first and the last member's values, from 0 to 1.
    pub fn position(&self, value: f64) -> f64 {
        let first = self.members.first().map_or(0.0, |m| m.0);
        let last = self.members.last().map_or(0.0, |m| m.0);
        if (last - first).abs() > 0.0 {
            ((value - first) / (last - first)).clamp(0.0, 1.0)
        } else {
            0.5
        }
    }
}
