//! Every critical point (∇U_t = 0) of the full field in a region, obstacles included, classified by
//! its Hessian.
//!
//! The search:
//! 1. samples ∇U_t on a grid fine enough to resolve the narrowest Gaussian;
//! 2. seeds a Levenberg–Marquardt solve of ∇U = 0 at every node where |∇U|² is a discrete local
//!    minimum, at every cell around which ∇U winds (non-zero index) and at every cell where both
//!    components of ∇U change sign;
//! 3. descends U_t from each saddle along both unstable directions, which finds the minima that a
//!    saddle-node bifurcation creates next to it, however close the pair is;
//! 4. classifies by the Hessian's eigenvalues, deduplicates, adds the points on a crease of a
//!    polygon's distance (where ∇U_t jumps instead of vanishing: [`Crease`]) and sorts;
//! 5. checks Poincaré–Hopf and, if it fails, searches again on a finer grid.
//!
//! The work is counted in term evaluations (one Gaussian or the goal at one point) against
//! [`SearchOptions::max_work`], so that any scene finishes in bounded time; a search that runs out
//! says so ([`CriticalPoints::complete`]). Counting, not timing, keeps the result deterministic.

mod crease;
mod grid;
mod search;
mod solver;

pub use crease::Crease;
pub use search::CriticalPointSearch;

use glam::DVec2;
use serde::Serialize;

use crate::field::Field;
use crate::scene::Region;
use solver::Solver;

/// The type of a critical point, from the signs of the Hessian's eigenvalues.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CriticalKind {
    /// Both eigenvalues positive.
    Minimum,
    /// Eigenvalues of opposite signs.
    Saddle,
    /// Both eigenvalues negative.
    Maximum,
    /// An eigenvalue is zero to within tolerance (e.g. exactly at a saddle-node bifurcation).
    Degenerate,
}

/// A point where ∇U_t = 0, or, on a crease of a polygon's distance, where 0 lies between the
/// one-sided gradients ([`Crease`]).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CriticalPoint {
    /// Its type: by the Hessian, or on a crease by the curvature along it.
    pub kind: CriticalKind,
    /// Its position, in metres.
    pub position: DVec2,
    /// U_t there.
    pub potential: f64,
    /// The Hessian's eigenvalues, ascending; `None` on a crease, where U_t has no Hessian.
    pub eigenvalues: Option<[f64; 2]>,
    /// For a point on a crease, which one and how it lies there; `None` (left out) for a
    /// smooth critical point.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crease: Option<Crease>,
}

/// The result of [`find_critical_points`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CriticalPoints {
    /// Every critical point found, sorted by kind (minimum, saddle, maximum, degenerate), then x, then y.
    pub points: Vec<CriticalPoint>,
    /// The minimum with the lowest U_t, if any.
    pub global_minimum: Option<DVec2>,
    /// The number of minima other than the global one.
    pub spurious_minima: usize,
    /// The index ∇U_t has around the region's border: the winding number of ∇U_t along it, which
    /// the critical points inside must add up to (Poincaré–Hopf). 1 when the quadratic goal
    /// dominates on the border.
    pub boundary_index: i64,
    /// Whether the search ran to its end on a grid that resolves every Gaussian; `false` when
    /// it ran out of its work budget ([`SearchOptions::max_work`]), or when its grid is too
    /// coarse ([`CriticalPoints::coarse_grid`]), and points may be missing.
    pub complete: bool,
    /// Set when even the search's finest grid (at twice [`SearchOptions::max_nodes_per_axis`])
    /// has cells more than twice as wide as the narrowest Gaussian: such a grid can step over
    /// a bump's maximum and its saddle together, whose indices cancel, so that Poincaré–Hopf
    /// holds with both missing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coarse_grid: Option<CoarseGrid>,
    /// The term evaluations the search made.
    #[serde(skip)]
    pub work: u64,
}

/// A search grid too coarse for the narrowest Gaussian ([`CriticalPoints::coarse_grid`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CoarseGrid {
    /// The grid's cell, in metres.
    pub cell: f64,
    /// The narrowest Gaussian's width 1/√γ, in metres.
    pub width: f64,
}

impl CoarseGrid {
    /// What it means for the search, in words (for Table 1 and the viewer).
    pub fn problem(&self) -> String {
        format!(
            "the critical-point search's grid (cells of {} m) is too coarse for the narrowest \
             Gaussian (1/√γ = {} m), so points may be missing",
            crate::text::Num(crate::text::significant(self.cell, 3)),
            crate::text::Num(crate::text::significant(self.width, 3)),
        )
    }
}

impl Default for CriticalPoints {
    fn default() -> Self {
        Self {
            points: Vec::new(),
            global_minimum: None,
            spurious_minima: 0,
            boundary_index: 1,
            complete: true,
            coarse_grid: None,
            work: 0,
        }
    }
}

impl CriticalPoints {
    /// The result of a search that ran out of its budget before finding anything.
    fn incomplete() -> Self {
        Self {
            complete: false,
            ..Self::default()
        }
    }

    /// The number of points of `kind`.
    pub fn count(&self, kind: CriticalKind) -> usize {
        self.points.iter().filter(|p| p.kind == kind).count()
    }

    /// #min − #saddle + #max over the non-degenerate points. Poincaré–Hopf says it is 1 when every
    /// critical point of U_t lies in the region (U_t grows like the quadratic bowl at infinity).
    pub fn index_sum(&self) -> i64 {
        self.count(CriticalKind::Minimum) as i64 - self.count(CriticalKind::Saddle) as i64
            + self.count(CriticalKind::Maximum) as i64
    }

    /// Whether the points found are consistent: their index sum equals the border's index and
    /// none is degenerate. When this fails, a point was missed or the field is too flat to resolve.
    pub fn consistent(&self) -> bool {
        self.index_sum() == self.boundary_index && self.count(CriticalKind::Degenerate) == 0
    }

    /// Whether the search is complete and consistent, so that its count of minima can be trusted.
    pub fn trustworthy(&self) -> bool {
        self.complete && self.consistent()
    }

    /// How far the global minimum lies from `goal` (x_d); `None` when no minimum was found. An
    /// attractor close to x_d or above its bound can pull the lowest minimum off the goal, or
    /// take the goal's minimum away, so that a robot stops short of x_d with no spurious minimum
    /// counted.
    pub fn global_minimum_offset(&self, goal: DVec2) -> Option<f64> {
        self.global_minimum.map(|p| p.distance(goal))
    }

    /// The spurious minima: every minimum but the global one.
    pub fn spurious(&self) -> impl Iterator<Item = &CriticalPoint> {
        let global = self.global_minimum;
        self.points
            .iter()
            .filter(move |p| p.kind == CriticalKind::Minimum && Some(p.position) != global)
    }
}

/// Accuracy settings of [`find_critical_points`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchOptions {
    /// Grid cells along the region's larger side, before refining for narrow Gaussians.
    pub base_cells: usize,
    /// The grid spacing is at most this fraction of the narrowest Gaussian's width 1/√γ.
    pub width_fraction: f64,
    /// The most grid nodes along either axis.
    pub max_nodes_per_axis: usize,
    /// The most term evaluations (one Gaussian or the goal at one point; see
    /// [`Field::value_counting`]) the search may make, refinements included. On one core of the
    /// project's 2-core CI machine 50 M take about 0.4–0.8 s.
    pub max_work: u64,
}

/// The default [`SearchOptions::max_work`]: 50 M term evaluations.
pub const DEFAULT_SEARCH_WORK: u64 = 50_000_000;

impl Default for SearchOptions {
    fn default() -> Self {
        Self {
            base_cells: 96,
            width_fraction: 0.3,
            max_nodes_per_axis: 400,
            max_work: DEFAULT_SEARCH_WORK,
        }
    }
}

/// Finds, classifies, deduplicates and sorts every critical point of `field` in `region`.
///
/// When the points found break Poincaré–Hopf (their index sum differs from the border's index),
/// a point was missed (two points of opposite index in one cell cancel in the winding count): the
/// search is repeated on a grid twice as fine, at most twice, and the best result is kept. The
/// whole search stays within [`SearchOptions::max_work`]; see [`CriticalPoints::complete`].
pub fn find_critical_points(
    field: &Field,
    region: Region,
    options: SearchOptions,
) -> CriticalPoints {
    CriticalPointSearch::new(field, region, options).run_to_end(field, None)
}

/// The gradient grids of a field split as ∇U = ∇U_rest + A ∇g, where g is one attractor's
/// Gaussian at unit amplitude and A its amplitude (−α): kept between the searches of one
/// numeric onset, whose fields differ only in that A, so that each search samples the grid with
/// one multiply-add per node instead of one evaluation of every term.
#[derive(Clone, Debug, Default)]
pub struct SplitGradients {
    attractor: usize,
    /// (nx, ny, ∇U_rest, ∇g) for each grid size sampled so far.
    grids: Vec<(usize, usize, Vec<DVec2>, Vec<DVec2>)>,
}

impl SplitGradients {
    /// An empty cache for attractor `attractor` of the fields to be searched.
    pub fn new(attractor: usize) -> Self {
        Self {
            attractor,
            grids: Vec::new(),
        }
    }
}

/// [`find_critical_points`] for a field that differs from the earlier ones given with `split`
/// only in the amplitude of `split`'s attractor: the same result, with the grids reused.
pub fn find_critical_points_split(
    field: &Field,
    region: Region,
    options: SearchOptions,
    split: &mut SplitGradients,
) -> CriticalPoints {
    CriticalPointSearch::new(field, region, options).run_to_end(field, Some(split))
}

/// The end of step 4: the classified points sorted by kind, then x, then y, with the global
/// minimum (the lowest one) and the count of the other, spurious, minima.
fn summarize(
    mut points: Vec<CriticalPoint>,
    boundary_index: i64,
    complete: bool,
) -> CriticalPoints {
    points.sort_by(|a, b| {
        a.kind
            .cmp(&b.kind)
            .then(a.position.x.total_cmp(&b.position.x))
            .then(a.position.y.total_cmp(&b.position.y))
    });
    let global_minimum = points
        .iter()
        .filter(|p| p.kind == CriticalKind::Minimum)
        .min_by(|a, b| a.potential.total_cmp(&b.potential))
        .map(|p| p.position);
    let spurious_minima = points
        .iter()
        .filter(|p| p.kind == CriticalKind::Minimum)
        .count()
        .saturating_sub(1);
    CriticalPoints {
        points,
        global_minimum,
        spurious_minima,
        boundary_index,
        complete,
        coarse_grid: None,
        work: 0,
    }
}

fn classify_all(field: &Field, positions: &[DVec2], solver: &Solver) -> Vec<CriticalPoint> {
    positions
        .iter()
        .map(|&position| {
            let sample = solver.work.sample(field, position);
            let eigenvalues = sample.hessian.eigenvalues();
            let tolerance = solver.curvature_tolerance;
            let kind = if eigenvalues.iter().any(|l| l.abs() <= tolerance) {
                CriticalKind::Degenerate
            } else if eigenvalues[0] > 0.0 {
                CriticalKind::Minimum
            } else if eigenvalues[1] < 0.0 {
                CriticalKind::Maximum
            } else {
                CriticalKind::Saddle
            };
            CriticalPoint {
                kind,
                position,
                potential: sample.value,
                eigenvalues: Some(eigenvalues),
                crease: None,
            }
        })
        .collect()
}

/// Merges points closer than `distance`, keeping the first in (x, y) order; the result is sorted.
/// Only the kept points within `distance` in x are compared, so this is near-linear.
fn dedupe(mut points: Vec<DVec2>, distance: f64) -> Vec<DVec2> {
    points.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let mut kept: Vec<DVec2> = Vec::with_capacity(points.len());
    for p in points {
        let close = kept
            .iter()
            .rev()
            .take_while(|q| p.x - q.x < distance)
            .any(|q| q.distance(p) < distance);
        if !close {
            kept.push(p);
        }
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::grid::winding_number;
    use super::*;
    use crate::Scene;

    #[test]
    fn winding_of_a_source_and_a_saddle() {
        let source = [
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.0, -1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(-1.0, 1.0),
        ];
        assert_eq!(winding_number(source), 1);
        let saddle = [
            DVec2::new(-1.0, 1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, -1.0),
            DVec2::new(-1.0, -1.0),
        ];
        assert_eq!(winding_number(saddle), -1);
    }

    #[test]
    fn goal_only_has_one_minimum_at_the_goal() {
        let scene = Scene::from_json(r#"{"goal": {"position": [1, 2]}}"#).expect("valid");
        let field = Field::new(&scene).expect("valid");
        let found = find_critical_points(&field, scene.default_region(), SearchOptions::default());
        assert_eq!(found.points.len(), 1);
        assert_eq!(found.points[0].kind, CriticalKind::Minimum);
        assert!(found.points[0].position.distance(DVec2::new(1.0, 2.0)) < 1e-10);
        assert_eq!(found.spurious_minima, 0);
    }

    #[test]
    fn paper_scene_has_no_spurious_minimum_and_satisfies_poincare_hopf() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let found = find_critical_points(&field, scene.default_region(), SearchOptions::default());
        assert_eq!(found.spurious_minima, 0, "{:?}", found.points);
        assert_eq!(found.index_sum(), 1, "{:?}", found.points);
        let global = found.global_minimum.expect("a minimum");
        assert!(global.distance(scene.goal.position) < 0.01);
        // The obstacle makes a maximum near its centre and a classical saddle beside it.
        assert_eq!(found.count(CriticalKind::Maximum), 1);
        assert_eq!(found.count(CriticalKind::Saddle), 1);
        assert!(found.complete);
    }

    #[test]
    fn a_grid_too_coarse_for_a_gaussian_does_not_call_its_points_complete() {
        // Test 2 in a region of ±10⁴ m: even the finest grid's 800 nodes a side are 25 m
        // apart, the obstacle 0.11 m wide. Its maximum and saddle were both missed, their
        // indices cancel, so Poincaré–Hopf held, and the search was reported complete.
        let scene = crate::presets::preset("paper-test2")
            .expect("preset")
            .scene()
            .expect("valid");
        let field = Field::new(&scene).expect("valid");
        let huge = Region {
            min: DVec2::splat(-1e4),
            max: DVec2::splat(1e4),
        };
        let found = find_critical_points(&field, huge, SearchOptions::default());
        assert!(!found.complete);
        let coarse = found.coarse_grid.expect("too coarse");
        assert!((coarse.cell - 2e4 / 799.0).abs() < 1e-9, "{coarse:?}");
        assert!((coarse.width - 1.0 / 80.35f64.sqrt()).abs() < 1e-12);
        assert!(
            coarse
                .problem()
                .starts_with("the critical-point search's grid (cells of 25 m)")
        );
        // A region the finer grids resolve is complete, refined past the first grid (400 nodes
        // over ±50 m are 0.25 m apart, over twice the obstacle's width; 800 are 0.125 m).
        let wide = Region {
            min: DVec2::splat(-50.0),
            max: DVec2::splat(50.0),
        };
        let found = find_critical_points(&field, wide, SearchOptions::default());
        assert!(
            found.complete && found.coarse_grid.is_none(),
            "{:?}",
            found.coarse_grid
        );
        assert_eq!(found.count(CriticalKind::Maximum), 1, "{:?}", found.points);
    }
}
