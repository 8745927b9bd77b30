//! The numeric onsets of one revision at the time shown, one critical-point search per step,
//! attractor after attractor, through [`apf_core::analysis::onset_search::OnsetSearch`].

use apf_core::Field;
use apf_core::analysis::OnsetOptions;
use apf_core::analysis::onset_search::OnsetSearch;
use apf_core::scene::Region;

use super::SceneOutputs;
use super::scheduler::Job;

/// The finished onset of one attractor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnsetResult {
    /// The onset, or `None` when no α up to the search's top makes a spurious minimum.
    pub onset: Option<f64>,
    /// Whether the search ran out of its work budget (then `onset` is not known).
    pub incomplete: bool,
}

/// The onsets of one revision.
#[derive(Clone, Debug)]
pub struct OnsetJob {
    /// The revision searched.
    pub revision: u64,
    /// The time its field is frozen at (moving obstacles): the onset is of that field.
    pub time: f64,
    field: Field,
    region: Region,
    references: Vec<Option<f64>>,
    current: Option<OnsetSearch>,
    next: usize,
    /// The finished results, by attractor.
    pub results: Vec<Option<OnsetResult>>,
}

impl OnsetJob {
    /// The job for the outputs of a revision at the time they show.
    pub fn new(outputs: &SceneOutputs) -> Self {
        let references: Vec<Option<f64>> = outputs
            .report
            .attractors
            .iter()
            .map(|a| a.alpha_tilde)
            .collect();
        Self {
            revision: outputs.revision,
            time: outputs.shown_time,
            field: outputs.field.clone(),
            region: outputs.report.region,
            results: vec![None; references.len()],
            references,
            current: None,
            next: 0,
        }
    }

    /// Whether every onset is known.
    pub fn is_done(&self) -> bool {
        self.results.iter().all(Option::is_some)
    }

    /// How far the search of attractor `index` is: `None` when it is finished or not started,
    /// else its critical-point searches so far and, while bisecting, the bracket of the onset.
    pub fn progress(&self, index: usize) -> Option<(usize, Option<[f64; 2]>)> {
        self.current
            .as_ref()
            .filter(|search| search.index() == index)
            .map(|search| (search.steps(), search.bracket()))
    }
}

impl Job for OnsetJob {
    fn name(&self) -> &'static str {
        "numeric onset"
    }

    fn has_work(&self) -> bool {
        !self.is_done()
    }

    fn runs_while_interacting(&self) -> bool {
        false
    }

    fn step(&mut self) {
        let Some(search) = self.current.as_mut() else {
            let Some(index) = (self.next < self.results.len()).then_some(self.next) else {
                return;
            };
            self.next += 1;
            self.current = OnsetSearch::new(
                &self.field,
                self.region,
                index,
                self.references[index],
                OnsetOptions::default(),
            );
            if self.current.is_none() {
                self.results[index] = Some(OnsetResult {
                    onset: None,
                    incomplete: false,
                });
            }
            return;
        };
        if let Some(onset) = search.step() {
            self.results[search.index()] = Some(OnsetResult {
                onset,
                incomplete: search.incomplete(),
            });
            self.current = None;
        }
    }
}
