//! The numeric onset: the smallest α_a at which the full field, obstacles included, has more
//! minima than it has without this attractor and at every lower α_a tried. The closed form α̃
//! (eq. 20) assumes U_o ≈ 0 near the attractor; this measures how far that holds.

use crate::field::Field;
use crate::scene::Region;

use super::critical_points::SearchOptions;
use super::onset_search::OnsetSearch;

/// The ladder of trial intensities, as multiples of the reference α, climbed before bisecting.
pub(super) const LADDER: [f64; 27] = [
    0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1.01, 1.03, 1.05, 1.1,
    1.2, 1.35, 1.5, 1.75, 2.0, 2.5, 3.0, 4.0, 6.0, 8.0,
];

/// Settings of [`numeric_onset`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnsetOptions {
    /// The critical-point search used at each trial α.
    pub search: SearchOptions,
    /// Bisection stops when the bracket is narrower than this fraction of α.
    pub relative_tolerance: f64,
    /// Search a window around the attractor over the terms that reach it (see
    /// [`OnsetSearch`]) rather than the whole region.
    pub localize: bool,
    /// The most term evaluations the whole onset search of one attractor may make.
    pub max_work: u64,
}

/// The default [`OnsetOptions::max_work`] for one attractor: 250 M term evaluations (the
/// L-shaped polygon preset's onset takes between 100 and 200 M).
pub const DEFAULT_ONSET_WORK: u64 = 250_000_000;

impl Default for OnsetOptions {
    fn default() -> Self {
        Self {
            search: SearchOptions::default(),
            relative_tolerance: 1e-5,
            localize: true,
            max_work: DEFAULT_ONSET_WORK,
        }
    }
}

/// The smallest α for attractor `index` at which `field` has more spurious minima in `region`
/// than it has with that attractor switched off (α = 0) and at every lower α tried (the fewest
/// minima seen so far): so that an attractor that first takes away a minimum an obstacle made
/// has its onset where the count rises again. The count cannot tell whose a minimum is, and a
/// dip between two trial values is not seen. The other attractors keep their α.
///
/// `reference_alpha` scales the search: pass α̃ when it exists. Otherwise the scale is
/// σ x'_a² / 2, the goal potential at the attractor. The ladder of trial values runs from 0.02 to
/// 8 times the reference; the bracket found is then bisected. This runs an
/// [`OnsetSearch`] to the end; interactive callers step one
/// instead.
///
/// Returns `None` for an out-of-range index, when no trial value up to 8× the reference makes a
/// spurious minimum, or when the work budget runs out (use the `OnsetSearch` to tell which).
pub fn numeric_onset(
    field: &Field,
    region: Region,
    index: usize,
    reference_alpha: Option<f64>,
    options: OnsetOptions,
) -> Option<f64> {
    OnsetSearch::new(field, region, index, reference_alpha, options)?.run_to_end()
}
