//! The numeric onset of [`super::numeric_onset`], as a resumable search that does one
//! critical-point search per [`OnsetSearch::step`], so that an interactive caller can spread it
//! over many frames. Same ladder, same bisection, same result.
//!
//! The search is local: the minimum an attractor creates lies where the attractor acts, so each
//! search runs in a window around the attractor (where its curvature exceeds 10⁻⁶ σ at the
//! largest trial α) over the terms that reach that window. Its cost then depends on the terms
//! near the attractor, not on the whole scene, and the onset of every attractor of a scene costs
//! near-linear in the number of attractors. A work budget bounds each search
//! ([`OnsetOptions::max_work`]); a search that runs out reports itself incomplete.

use crate::field::Field;
use crate::scene::Region;

use super::critical_points::{
    CriticalKind, SearchOptions, SplitGradients, find_critical_points_split,
};
use super::onset::{LADDER, OnsetOptions};

/// The relative floor below which a term's curvature is left out of the local search.
const LOCAL_FLOOR: f64 = 1e-6;

/// Where the search is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    /// Counting the minima with the attractor switched off.
    Baseline,
    /// Climbing the ladder; the next rung is this index.
    Ladder(usize),
    /// Bisecting `low`..`high`.
    Bisect { high: f64 },
    /// Finished: the onset, or `None` when no rung made a spurious minimum (or the budget ran
    /// out: see [`OnsetSearch::incomplete`]).
    Done(Option<f64>),
}

/// A resumable numeric onset for one attractor. Each [`OnsetSearch::step`] runs exactly one
/// critical-point search.
#[derive(Clone, Debug)]
pub struct OnsetSearch {
    /// The field searched: the local field around the attractor, or the whole field.
    field: Field,
    /// The attractor's index in `field`.
    local_index: usize,
    /// The region searched: the window around the attractor, or the whole region.
    region: Option<Region>,
    index: usize,
    reference: f64,
    options: OnsetOptions,
    work_left: u64,
    incomplete: bool,
    /// The grids of the field without the attractor, reused by every step.
    split: SplitGradients,
    /// The fewest minima seen so far: with the attractor off, then at each lower trial α. An
    /// attractor can first take a minimum away (one that an obstacle made, where it pulls the
    /// robot off it) and only make its own higher up; the onset is where the count rises above
    /// this floor, not above the count at α = 0.
    floor: usize,
    low: f64,
    phase: Phase,
    steps: usize,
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
        let reference = crate::bounds::reference_alpha(
            field.sigma(),
            attractor.center.distance(field.goal()),
            reference_alpha,
        );
        if !(reference.is_finite() && reference > 0.0) {
            return None;
        }
        let (search_field, local_index, search_region) = if options.localize {
            let strongest = LADDER[LADDER.len() - 1] * reference;
            let floor = LOCAL_FLOOR * field.sigma();
            let probe = crate::field::Gaussian {
                amplitude: -strongest,
                ..*attractor
            };
            let reach = Field::influence_radius(&probe, floor).max(3.0 / attractor.gamma.sqrt());
            let window = intersect(
                Region {
                    min: attractor.center - glam::DVec2::splat(reach),
                    max: attractor.center + glam::DVec2::splat(reach),
                },
                region,
            );
            match window {
                Some(window) => {
                    let (local, local_index) = field.local_field(window, floor, index)?;
                    (local, local_index, Some(window))
                }
                // The attractor acts nowhere in the region: it cannot make a minimum there.
                None => (field.clone(), index, None),
            }
        } else {
            (field.clone(), index, Some(region))
        };
        Some(Self {
            field: search_field,
            local_index,
            region: search_region,
            index,
            reference,
            options,
            work_left: options.max_work,
            incomplete: false,
            split: SplitGradients::new(local_index),
            floor: 0,
            low: 0.0,
            steps: 0,
            phase: if search_region.is_some() {
                Phase::Baseline
            } else {
                Phase::Done(None)
            },
        })
    }

    /// The number of minima in the searched region at intensity `alpha`, or `None` when the
    /// budget ran out before the search finished.
    fn minima(&mut self, alpha: f64) -> Option<usize> {
        let region = self.region?;
        let options = SearchOptions {
            max_work: self.work_left,
            ..self.options.search
        };
        let found = find_critical_points_split(
            &self.field.with_attractor_alpha(self.local_index, alpha),
            region,
            options,
            &mut self.split,
        );
        self.work_left = self.work_left.saturating_sub(found.work);
        found.complete.then(|| found.count(CriticalKind::Minimum))
    }

    /// Runs one critical-point search. Returns the result once finished (and on every later
    /// call): `Some(Some(onset))`, or `Some(None)` when no trial value up to 8× the reference
    /// makes a spurious minimum or the work budget ran out ([`OnsetSearch::incomplete`]).
    /// Returns `None` while the search goes on.
    pub fn step(&mut self) -> Option<Option<f64>> {
        if !matches!(self.phase, Phase::Done(_)) {
            self.steps += 1;
        }
        match self.phase {
            Phase::Baseline => match self.minima(0.0) {
                Some(count) => {
                    self.floor = count;
                    self.phase = Phase::Ladder(0);
                }
                None => self.give_up(),
            },
            Phase::Ladder(rung) => match LADDER.get(rung) {
                None => self.phase = Phase::Done(None),
                Some(ratio) => {
                    let alpha = ratio * self.reference;
                    match self.minima(alpha) {
                        Some(count) if count > self.floor => {
                            self.phase = Phase::Bisect { high: alpha };
                        }
                        Some(count) => {
                            self.floor = count;
                            self.low = alpha;
                            self.phase = Phase::Ladder(rung + 1);
                        }
                        None => self.give_up(),
                    }
                }
            },
            Phase::Bisect { high } => {
                if high - self.low > self.options.relative_tolerance * high {
                    let mid = 0.5 * (self.low + high);
                    match self.minima(mid) {
                        Some(count) if count > self.floor => {
                            self.phase = Phase::Bisect { high: mid };
                        }
                        Some(count) => {
                            self.floor = count;
                            self.low = mid;
                        }
                        None => self.give_up(),
                    }
                } else {
                    self.phase = Phase::Done(Some(high));
                }
            }
            Phase::Done(_) => {}
        }
        self.result()
    }

    /// Steps the search to its end and returns its result (see [`OnsetSearch::step`]). Every
    /// step spends work, so this ends within [`OnsetOptions::max_work`].
    pub fn run_to_end(&mut self) -> Option<f64> {
        loop {
            if let Some(result) = self.step() {
                return result;
            }
        }
    }

    fn give_up(&mut self) {
        self.incomplete = true;
        self.phase = Phase::Done(None);
    }

    /// The result when finished, else `None` (see [`OnsetSearch::step`]).
    pub fn result(&self) -> Option<Option<f64>> {
        match self.phase {
            Phase::Done(result) => Some(result),
            _ => None,
        }
    }

    /// Whether the search stopped because its work budget ran out: its `None` then means
    /// "not known", not "no onset up to 8× the reference".
    pub fn incomplete(&self) -> bool {
        self.incomplete
    }

    /// The term evaluations made so far.
    pub fn work_used(&self) -> u64 {
        self.options.max_work - self.work_left
    }

    /// The number of Gaussian terms the search evaluates (the local field's, when localised).
    pub fn terms(&self) -> usize {
        self.field.term_count()
    }

    /// The attractor this search is for.
    pub fn index(&self) -> usize {
        self.index
    }

    /// The critical-point searches run so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// While bisecting, the interval known to hold the onset, `[below, above]`.
    pub fn bracket(&self) -> Option<[f64; 2]> {
        match self.phase {
            Phase::Bisect { high } => Some([self.low, high]),
            _ => None,
        }
    }
}

/// The overlap of two regions, `None` when it is thinner than a millionth of `b`.
fn intersect(a: Region, b: Region) -> Option<Region> {
    let overlap = Region {
        min: a.min.max(b.min),
        max: a.max.min(b.max),
    };
    let thinnest = 1e-6 * b.size().max_element();
    (overlap.size().x > thinnest && overlap.size().y > thinnest).then_some(overlap)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;
    use crate::analysis::{attractor_reports, find_critical_points};

    /// The onset found independently of [`OnsetSearch`]: full critical-point searches of the
    /// whole field over the whole region (no window, no reused grids, no ladder), scanning α in
    /// steps of `step` from 0 until a trial has more minima than every lower one, then bisecting
    /// that step down to `tolerance` relative. Returns the upper end of the final bracket.
    fn reference_onset(field: &Field, region: Region, step: f64, tolerance: f64) -> f64 {
        let minima = |alpha: f64| {
            let found = find_critical_points(
                &field.with_attractor_alpha(0, alpha),
                region,
                SearchOptions::default(),
            );
            assert!(
                found.complete,
                "the reference search at α = {alpha} is incomplete"
            );
            found.count(CriticalKind::Minimum)
        };
        let mut floor = minima(0.0);
        let mut high = (1..=200)
            .map(|k| f64::from(k) * step)
            .find(|&alpha| {
                let count = minima(alpha);
                floor = floor.min(count);
                count > floor
            })
            .expect("a spurious minimum below 200 steps");
        let mut low = high - step;
        while high - low > tolerance * high {
            let mid = 0.5 * (low + high);
            let count = minima(mid);
            if count > floor {
                high = mid;
            } else {
                floor = count;
                low = mid;
            }
        }
        high
    }

    #[test]
    fn the_onset_agrees_with_a_plain_scan_and_bisection() {
        let paper = Scene::paper_default();
        // The obstacle next to the saddle x̃: the onset moves away from α̃ (tests/it/onset.rs),
        // so agreeing there is not agreeing with the closed form.
        let mut near = paper.clone();
        near.obstacles[0].shape = crate::Shape::Disc(glam::DVec2::new(1.05, -0.25));
        for (name, scene) in [("paper", paper), ("obstacle near x̃", near)] {
            let field = Field::new(&scene).expect("valid");
            let region = scene.default_region();
            let alpha_tilde = attractor_reports(&field)[0].alpha_tilde.expect("α̃ exists");
            let mut search = OnsetSearch::new(
                &field,
                region,
                0,
                Some(alpha_tilde),
                OnsetOptions::default(),
            )
            .expect("index 0");
            let onset = search.run_to_end().expect("an onset");
            assert!(!search.incomplete(), "{name}");
            assert_eq!(search.result(), Some(Some(onset)), "{name}: finished");
            let reference = reference_onset(&field, region, 0.05 * alpha_tilde, 1e-7);
            // OnsetSearch returns the top of a bracket of 1e-5 α
            // (OnsetOptions::relative_tolerance), found on its window's own grid; allow 2e-5 α.
            assert!(
                (onset - reference).abs() <= 2e-5 * reference,
                "{name}: OnsetSearch {onset}, scan and bisection {reference} (α̃ = {alpha_tilde})"
            );
        }
    }

    #[test]
    fn the_bracket_narrows_onto_the_onset_one_step_at_a_time() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let alpha_tilde = attractor_reports(&field)[0].alpha_tilde;
        let mut search = OnsetSearch::new(
            &field,
            scene.default_region(),
            0,
            alpha_tilde,
            OnsetOptions::default(),
        )
        .expect("index 0");
        let mut brackets = Vec::new();
        let onset = loop {
            let before = search.steps();
            let result = search.step();
            assert_eq!(search.steps(), before + 1, "one search per step");
            if let Some(result) = result {
                break result.expect("an onset");
            }
            brackets.extend(search.bracket());
        };
        assert!(brackets.len() > 5, "{brackets:?}");
        for pair in brackets.windows(2) {
            let ([a0, b0], [a1, b1]) = (pair[0], pair[1]);
            assert!(a1 >= a0 && b1 <= b0 && b1 - a1 < b0 - a0, "{pair:?}");
        }
        let [low, high] = *brackets.last().expect("bisected");
        assert!(low < onset && onset <= high, "{low} < {onset} <= {high}");
        let steps = search.steps();
        assert_eq!(search.step(), Some(Some(onset)));
        assert_eq!(search.steps(), steps, "a finished search does not count on");
    }

    #[test]
    fn the_local_search_finds_the_onset_of_the_whole_field() {
        for name in ["paper-test1", "corridor-two-attractors"] {
            let scene = crate::presets::preset(name)
                .and_then(|p| Scene::from_json(p.json).ok())
                .expect("a valid preset");
            let field = Field::new(&scene).expect("valid");
            let region = scene.default_region();
            for (index, report) in attractor_reports(&field).iter().enumerate() {
                let local = OnsetOptions::default();
                let whole = OnsetOptions {
                    localize: false,
                    ..local
                };
                let mut local_search =
                    OnsetSearch::new(&field, region, index, report.alpha_tilde, local)
                        .expect("index in range");
                let mut whole_search =
                    OnsetSearch::new(&field, region, index, report.alpha_tilde, whole)
                        .expect("index in range");
                let (a, b) = (local_search.run_to_end(), whole_search.run_to_end());
                assert!(!local_search.incomplete() && !whole_search.incomplete());
                let (a, b) = (a.expect("an onset"), b.expect("an onset"));
                assert!(
                    (a - b).abs() <= 3e-5 * b,
                    "{name}[{index}]: local {a}, whole field {b}"
                );
            }
        }
    }

    #[test]
    fn a_spent_budget_is_reported_incomplete_not_as_no_onset() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let options = OnsetOptions {
            max_work: 1000,
            ..OnsetOptions::default()
        };
        let mut search =
            OnsetSearch::new(&field, scene.default_region(), 0, None, options).expect("index 0");
        assert_eq!(search.run_to_end(), None);
        assert!(search.incomplete());
        assert!(OnsetSearch::new(&field, scene.default_region(), 7, None, options).is_none());
    }
}
