//! The numeric onset of [`super::numeric_onset`], as a resumable search that does one
//! critical-point search per [`OnsetSearch::step`], so that an interactive caller can spread it
//! over many frames. Same ladder, same bisection, same result.

use crate::field::Field;
use crate::scene::Region;

use super::critical_points::find_critical_points;
use super::onset::{LADDER, OnsetOptions};

/// Where the search is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    /// Counting the spurious minima with the attractor switched off.
    Baseline,
    /// Climbing the ladder; the next rung is this index.
    Ladder(usize),
    /// Bisecting `low`..`high`.
    Bisect { high: f64 },
    /// Finished: the onset, or `None` when no rung made a spurious minimum.
    Done(Option<f64>),
}

/// A resumable numeric onset for one attractor. Each [`OnsetSearch::step`] runs exactly one
/// critical-point search.
#[derive(Clone, Debug)]
pub struct OnsetSearch {
    field: Field,
    region: Region,
    index: usize,
    reference: f64,
    options: OnsetOptions,
    baseline: usize,
    low: f64,
    phase: Phase,
}

impl OnsetSearch {
    /// Starts the search of [`super::numeric_onset`] with the same arguments.
    ///
    /// Returns `None` for an out-of-range index or a reference scale that is not a finite
    /// positive number (where `numeric_onset` returns `None` at once).
    pub fn new(
        field: &Field,
        region: Region,
        index: usize,
        reference_alpha: Option<f64>,
        options: OnsetOptions,
    ) -> Option<Self> {
        let attractor = field.attractors().get(index)?;
        let reference = reference_alpha
            .filter(|a| a.is_finite() && *a > 0.0)
            .unwrap_or_else(|| {
                0.5 * field.sigma() * attractor.center.distance_squared(field.goal())
            });
        if !(reference.is_finite() && reference > 0.0) {
            return None;
        }
        Some(Self {
            field: field.clone(),
            region,
            index,
            reference,
            options,
            baseline: 0,
            low: 0.0,
            phase: Phase::Baseline,
        })
    }

    fn spurious(&self, alpha: f64) -> usize {
        find_critical_points(
            &self.field.with_attractor_alpha(self.index, alpha),
            self.region,
            self.options.search,
        )
        .spurious_minima
    }

    /// Runs one critical-point search. Returns the result once finished (and on every later
    /// call): `Some(Some(onset))`, or `Some(None)` when no trial value up to 8× the reference
    /// makes a spurious minimum. Returns `None` while the search goes on.
    pub fn step(&mut self) -> Option<Option<f64>> {
        match self.phase {
            Phase::Baseline => {
                self.baseline = self.spurious(0.0);
                self.phase = Phase::Ladder(0);
            }
            Phase::Ladder(rung) => match LADDER.get(rung) {
                None => self.phase = Phase::Done(None),
                Some(ratio) => {
                    let alpha = ratio * self.reference;
                    if self.spurious(alpha) > self.baseline {
                        self.phase = Phase::Bisect { high: alpha };
                    } else {
                        self.low = alpha;
                        self.phase = Phase::Ladder(rung + 1);
                    }
                }
            },
            Phase::Bisect { high } => {
                if high - self.low > self.options.relative_tolerance * high {
                    let mid = 0.5 * (self.low + high);
                    if self.spurious(mid) > self.baseline {
                        self.phase = Phase::Bisect { high: mid };
                    } else {
                        self.low = mid;
                    }
                } else {
                    self.phase = Phase::Done(Some(high));
                }
            }
            Phase::Done(_) => {}
        }
        self.result()
    }

    /// The result when finished, else `None` (see [`OnsetSearch::step`]).
    pub fn result(&self) -> Option<Option<f64>> {
        match self.phase {
            Phase::Done(result) => Some(result),
            _ => None,
        }
    }

    /// The attractor this search is for.
    pub fn index(&self) -> usize {
        self.index
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;
    use crate::analysis::{attractor_reports, numeric_onset};

    #[test]
    fn stepped_search_equals_numeric_onset() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let region = scene.default_region();
        let reference = attractor_reports(&field)[0].alpha_tilde;
        let options = OnsetOptions::default();
        let expected = numeric_onset(&field, region, 0, reference, options);
        let mut search = OnsetSearch::new(&field, region, 0, reference, options).expect("index 0");
        let mut steps = 0;
        let result = loop {
            steps += 1;
            assert!(steps < 200, "the search does not finish");
            if let Some(result) = search.step() {
                break result;
            }
        };
        assert_eq!(result, expected);
        assert!(result.is_some());
        assert!(OnsetSearch::new(&field, region, 7, reference, options).is_none());
    }
}
