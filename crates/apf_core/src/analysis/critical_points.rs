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
//! 4. classifies by the Hessian's eigenvalues, deduplicates and sorts;
//! 5. checks Poincaré–Hopf and, if it fails, searches again on a finer grid.
//!
//! The work is counted in term evaluations (one Gaussian or the goal at one point) against
//! [`SearchOptions::max_work`], so that any scene finishes in bounded time; a search that runs out
//! says so ([`CriticalPoints::complete`]). Counting, not timing, keeps the result deterministic.

use std::cell::Cell;

use glam::DVec2;
use serde::Serialize;

use crate::field::{Field, FieldSample};
use crate::scene::Region;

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

/// A point where ∇U_t = 0.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CriticalPoint {
    /// Its type.
    pub kind: CriticalKind,
    /// Its position, in metres.
    pub position: DVec2,
    /// U_t there.
    pub potential: f64,
    /// The Hessian's eigenvalues, ascending.
    pub eigenvalues: [f64; 2],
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
    /// Whether the search ran to its end; `false` when it ran out of its work budget
    /// ([`SearchOptions::max_work`]) and points may be missing.
    pub complete: bool,
    /// The term evaluations the search made.
    #[serde(skip)]
    pub work: u64,
}

impl Default for CriticalPoints {
    fn default() -> Self {
        Self {
            points: Vec::new(),
            global_minimum: None,
            spurious_minima: 0,
            boundary_index: 1,
            complete: true,
            work: 0,
        }
    }
}

impl CriticalPoints {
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

/// Counts term evaluations against a budget. A `Cell`: the search is single-threaded.
struct Work {
    used: Cell<u64>,
    limit: u64,
}

impl Work {
    fn new(limit: u64) -> Self {
        Self {
            used: Cell::new(0),
            limit,
        }
    }

    /// Records `terms` term evaluations; `false` once the budget is spent.
    fn spend(&self, terms: usize) -> bool {
        let used = self.used.get().saturating_add(terms as u64);
        self.used.set(used);
        used <= self.limit
    }

    fn exhausted(&self) -> bool {
        self.used.get() > self.limit
    }

    /// ∇U at `p`, counted.
    fn gradient(&self, field: &Field, p: DVec2) -> DVec2 {
        let mut terms = 0;
        let gradient = field.gradient_counting(p, &mut terms);
        self.spend(terms);
        gradient
    }

    /// U, ∇U and the Hessian at `p`, counted.
    fn sample(&self, field: &Field, p: DVec2) -> FieldSample {
        let mut terms = 0;
        let sample = field.sample_counting(p, &mut terms);
        self.spend(terms);
        sample
    }

    /// U at `p`, counted.
    fn value(&self, field: &Field, p: DVec2) -> f64 {
        let mut terms = 0;
        let value = field.value_counting(p, &mut terms);
        self.spend(terms);
        value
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
    search(field, region, options, None)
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
    search(field, region, options, Some(split))
}

fn search(
    field: &Field,
    region: Region,
    options: SearchOptions,
    mut split: Option<&mut SplitGradients>,
) -> CriticalPoints {
    let work = Work::new(options.max_work);
    let extent = region.size().max_element();
    let narrowest = field
        .gaussians()
        .map(|g| 1.0 / g.gamma.sqrt())
        .fold(f64::INFINITY, f64::min);
    let mut spacing =
        (extent / options.base_cells.max(4) as f64).min(options.width_fraction * narrowest);
    let mut found = search_on_grid(
        field,
        region,
        spacing,
        options.max_nodes_per_axis,
        &work,
        split.as_deref_mut(),
    );
    for _ in 0..2 {
        if found.consistent() || !found.complete {
            break;
        }
        spacing *= 0.5;
        let finer = search_on_grid(
            field,
            region,
            spacing,
            options.max_nodes_per_axis * 2,
            &work,
            split.as_deref_mut(),
        );
        if !finer.complete {
            // The finer grid did not finish: keep what the coarser one found, flagged.
            found.complete = false;
            break;
        }
        if finer.points.len() >= found.points.len() || finer.consistent() {
            found = finer;
        }
    }
    found.work = work.used.get();
    found
}

/// One search on a grid of about `spacing` (steps 1 to 4 of the module's list).
fn search_on_grid(
    field: &Field,
    region: Region,
    spacing: f64,
    max_nodes: usize,
    work: &Work,
    split: Option<&mut SplitGradients>,
) -> CriticalPoints {
    let grid = SearchGrid::new(region, spacing, max_nodes);
    let Some(gradients) = sample_gradients(field, grid, work, split) else {
        return incomplete();
    };
    let g = |i: usize, j: usize| gradients[j * grid.nx + i];
    let solver = Solver::new(field, region, work);
    let boundary_index = boundary_winding(grid.nx, grid.ny, &g);
    let seeds = seeds(grid, &g);
    let mut found = stationary_points(&solver, &seeds);
    let kick = (0.25 * spacing).min(1e-3 * region.size().max_element());
    let capped = descend_from_saddles(field, &solver, kick, &mut found);
    let complete = !work.exhausted() && !capped;
    let points = classify_all(field, &dedupe(found, solver.merge_distance), &solver);
    summarize(points, boundary_index, complete)
}

/// The nodes of one search grid: `nx` × `ny`, evenly spaced over `region`, corners included.
#[derive(Clone, Copy)]
struct SearchGrid {
    region: Region,
    size: DVec2,
    nx: usize,
    ny: usize,
}

impl SearchGrid {
    /// Nodes about `spacing` apart: 8 to `max_nodes` (at least 8) along each axis.
    fn new(region: Region, spacing: f64, max_nodes: usize) -> Self {
        let size = region.size();
        let max_nodes = max_nodes.max(8);
        let nx = ((size.x / spacing).ceil() as usize + 1).clamp(8, max_nodes);
        let ny = ((size.y / spacing).ceil() as usize + 1).clamp(8, max_nodes);
        Self {
            region,
            size,
            nx,
            ny,
        }
    }

    /// Node `(i, j)`.
    fn node(self, i: usize, j: usize) -> DVec2 {
        self.region.min
            + self.size
                * DVec2::new(
                    i as f64 / (self.nx - 1) as f64,
                    j as f64 / (self.ny - 1) as f64,
                )
    }

    /// Every node, row by row.
    fn nodes(self) -> impl Iterator<Item = DVec2> {
        (0..self.ny).flat_map(move |j| (0..self.nx).map(move |i| self.node(i, j)))
    }
}

/// Step 1: ∇U at every node, row by row, counted; `None` once the work budget is spent. With
/// `split` (and its attractor in the field), from the cached split grids.
fn sample_gradients(
    field: &Field,
    grid: SearchGrid,
    work: &Work,
    split: Option<&mut SplitGradients>,
) -> Option<Vec<DVec2>> {
    let split_attractor = split.as_ref().and_then(|s| {
        field
            .attractors()
            .get(s.attractor)
            .map(|g| (s.attractor, *g))
    });
    match (split, split_attractor) {
        (Some(split), Some((index, gaussian))) => {
            split_gradients(field, grid, work, split, index, gaussian)
        }
        _ => counted_gradients(field, grid, work),
    }
}

/// ∇U at every node, row by row, each evaluation counted; `None` once the budget is spent.
fn counted_gradients(field: &Field, grid: SearchGrid, work: &Work) -> Option<Vec<DVec2>> {
    let mut gradients = Vec::with_capacity(grid.nx * grid.ny);
    for p in grid.nodes() {
        if work.exhausted() {
            return None;
        }
        gradients.push(work.gradient(field, p));
    }
    Some(gradients)
}

/// ∇U = ∇U_rest + A ∇g at every node, with the grids of ∇U_rest and ∇g (attractor `index`,
/// `gaussian`) sampled into `split` on first use of this grid size; `None` once the budget is
/// spent.
fn split_gradients(
    field: &Field,
    grid: SearchGrid,
    work: &Work,
    split: &mut SplitGradients,
    index: usize,
    gaussian: crate::field::Gaussian,
) -> Option<Vec<DVec2>> {
    let (nx, ny) = (grid.nx, grid.ny);
    let cached = split
        .grids
        .iter()
        .position(|(x, y, _, _)| (*x, *y) == (nx, ny));
    let cached = match cached {
        Some(k) => k,
        None => {
            let rest = field.with_attractor_alpha(index, 0.0);
            let unit = crate::field::Gaussian {
                amplitude: 1.0,
                ..gaussian
            };
            let rest_grid = counted_gradients(&rest, grid, work)?;
            work.spend(nx * ny);
            split.grids.push((
                nx,
                ny,
                rest_grid,
                grid.nodes().map(|p| unit.gradient(p)).collect(),
            ));
            split.grids.len() - 1
        }
    };
    let (_, _, rest, unit) = &split.grids[cached];
    Some(
        rest.iter()
            .zip(unit)
            .map(|(r, u)| *r + gaussian.amplitude * *u)
            .collect(),
    )
}

/// Step 2: the seeds of the solver: the inner nodes where |∇U|² is a discrete local minimum,
/// then the centres of the cells where ∇U may vanish, both in row-major order.
fn seeds(grid: SearchGrid, g: &impl Fn(usize, usize) -> DVec2) -> Vec<DVec2> {
    let (nx, ny) = (grid.nx, grid.ny);
    let mut seeds = Vec::new();
    for j in 1..ny - 1 {
        for i in 1..nx - 1 {
            let m = g(i, j).length_squared();
            let is_local_min = (j - 1..=j + 1)
                .flat_map(|jj| (i - 1..=i + 1).map(move |ii| (ii, jj)))
                .all(|(ii, jj)| (ii, jj) == (i, j) || g(ii, jj).length_squared() >= m);
            if is_local_min {
                seeds.push(grid.node(i, j));
            }
        }
    }
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            let corners = [g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)];
            if may_vanish(corners) {
                seeds.push(0.5 * (grid.node(i, j) + grid.node(i + 1, j + 1)));
            }
        }
    }
    seeds
}

/// Whether ∇U may vanish in the cell with these corner gradients: it winds around the cell, or
/// both components change sign (their zero lines cross).
fn may_vanish(corners: [DVec2; 4]) -> bool {
    // Most cells have every corner's ∇U strictly on one side of an axis: then ∇U cannot wind and
    // a component keeps its sign, so the cell is skipped without trigonometry.
    let one_sided = corners.iter().all(|v| v.x > 0.0)
        || corners.iter().all(|v| v.x < 0.0)
        || corners.iter().all(|v| v.y > 0.0)
        || corners.iter().all(|v| v.y < 0.0);
    if one_sided {
        return false;
    }
    let changes = |f: fn(DVec2) -> f64| {
        let values = corners.map(f);
        values.iter().any(|v| *v <= 0.0) && values.iter().any(|v| *v >= 0.0)
    };
    winding_number(corners) != 0 || (changes(|v| v.x) && changes(|v| v.y))
}

/// The stationary point the solver reaches from each seed, in seed order, until the budget is
/// spent.
fn stationary_points(solver: &Solver, seeds: &[DVec2]) -> Vec<DVec2> {
    let mut found: Vec<DVec2> = Vec::with_capacity(seeds.len());
    for &seed in seeds {
        if solver.work.exhausted() {
            break;
        }
        if let Some(p) = solver.stationary_point(seed) {
            found.push(p);
        }
    }
    found
}

/// Step 3: descends from each saddle among `found` along both sides of its unstable direction
/// (starting `kick` away), adding the minima reached to `found`; new saddles found this way are
/// handled too. Returns whether it stopped at the cap of 256 saddles.
fn descend_from_saddles(field: &Field, solver: &Solver, kick: f64, found: &mut Vec<DVec2>) -> bool {
    let work = solver.work;
    let mut saddles_done = 0;
    while !work.exhausted() {
        let classified = classify_all(field, &dedupe(found.clone(), solver.merge_distance), solver);
        let saddles: Vec<DVec2> = classified
            .iter()
            .filter(|p| p.kind == CriticalKind::Saddle)
            .map(|p| p.position)
            .collect();
        if saddles.len() <= saddles_done {
            break;
        }
        if saddles_done > 256 {
            return true;
        }
        for &saddle in &saddles[saddles_done..] {
            let unstable = work.sample(field, saddle).hessian.min_eigenvector();
            for sign in [1.0, -1.0] {
                if let Some(minimum) = solver.descend(saddle + sign * kick * unstable) {
                    found.push(minimum);
                }
            }
        }
        saddles_done = saddles.len();
    }
    false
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
        work: 0,
    }
}

fn incomplete() -> CriticalPoints {
    CriticalPoints {
        complete: false,
        ..CriticalPoints::default()
    }
}

/// The winding number of ∇U along the border of the grid, counter-clockwise.
fn boundary_winding(nx: usize, ny: usize, g: &impl Fn(usize, usize) -> DVec2) -> i64 {
    let mut ring = Vec::with_capacity(2 * (nx + ny));
    ring.extend((0..nx).map(|i| (i, 0)));
    ring.extend((1..ny).map(|j| (nx - 1, j)));
    ring.extend((0..nx - 1).rev().map(|i| (i, ny - 1)));
    ring.extend((1..ny - 1).rev().map(|j| (0, j)));
    let mut total = 0.0;
    for k in 0..ring.len() {
        let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
        let (a, b) = (g(a.0, a.1), g(b.0, b.1));
        total += a.perp_dot(b).atan2(a.dot(b));
    }
    (total / std::f64::consts::TAU).round() as i64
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
                eigenvalues,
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

/// The index of the cell: the number of turns ∇U makes around its four corners.
fn winding_number(corners: [DVec2; 4]) -> i32 {
    let mut total = 0.0;
    for k in 0..4 {
        let (a, b) = (corners[k], corners[(k + 1) % 4]);
        if a.length_squared() == 0.0 || b.length_squared() == 0.0 {
            return 0;
        }
        total += a.perp_dot(b).atan2(a.dot(b));
    }
    (total / std::f64::consts::TAU).round() as i32
}

/// Shared tolerances and the two iterative solvers.
struct Solver<'a> {
    field: &'a Field,
    region: Region,
    work: &'a Work,
    gradient_tolerance: f64,
    curvature_tolerance: f64,
    merge_distance: f64,
    max_step: f64,
}

impl<'a> Solver<'a> {
    fn new(field: &'a Field, region: Region, work: &'a Work) -> Self {
        let extent = region.size().max_element();
        let curvature = field.curvature_scale();
        Self {
            field,
            region,
            work,
            gradient_tolerance: 1e-11 * curvature * extent,
            curvature_tolerance: 1e-9 * curvature,
            merge_distance: 1e-6 * extent,
            max_step: 0.05 * extent,
        }
    }

    /// Levenberg–Marquardt on ∇U = 0 from `seed`. `None` if it does not converge inside the region.
    fn stationary_point(&self, seed: DVec2) -> Option<DVec2> {
        let mut p = seed;
        let mut sample = self.work.sample(self.field, p);
        let mut merit = sample.gradient.length_squared();
        let h = sample.hessian;
        let mut mu = 1e-6 * (h.xx * h.xx + 2.0 * h.xy * h.xy + h.yy * h.yy) + f64::MIN_POSITIVE;
        for _ in 0..200 {
            if merit.sqrt() <= self.gradient_tolerance {
                return self.region.contains(p).then_some(p);
            }
            if self.work.exhausted() {
                return None;
            }
            let Some(mut step) = sample.hessian.levenberg_marquardt_step(sample.gradient, mu)
            else {
                mu = mu.max(1e-300) * 10.0;
                continue;
            };
            if step.length() > self.max_step {
                step *= self.max_step / step.length();
            }
            let trial = p + step;
            let trial_sample = self.work.sample(self.field, trial);
            let trial_merit = trial_sample.gradient.length_squared();
            if trial_merit < merit {
                p = trial;
                sample = trial_sample;
                merit = trial_merit;
                mu *= 0.2;
                if !self
                    .region
                    .expanded(0.1 * self.region.size().max_element())
                    .contains(p)
                {
                    return None;
                }
            } else {
                mu = mu.max(1e-300) * 8.0;
                if mu > 1e30 {
                    break;
                }
            }
        }
        (merit.sqrt() <= self.gradient_tolerance && self.region.contains(p)).then_some(p)
    }

    /// Descends U_t from `start` to a minimum (Newton where the Hessian is positive definite,
    /// steepest descent elsewhere, with an Armijo line search), then polishes it. `None` if it
    /// leaves the region or does not converge.
    fn descend(&self, start: DVec2) -> Option<DVec2> {
        let mut p = start;
        let limit = self.region.expanded(0.1 * self.region.size().max_element());
        let max_move = 0.01 * self.region.size().max_element();
        for _ in 0..4000 {
            if self.work.exhausted() {
                return None;
            }
            let s = self.work.sample(self.field, p);
            let g = s.gradient;
            if g.length() <= self.gradient_tolerance {
                break;
            }
            let h = s.hessian;
            let newton = (h.xx > 0.0 && h.determinant() > 0.0).then(|| {
                let det = h.determinant();
                -DVec2::new(h.yy * g.x - h.xy * g.y, h.xx * g.y - h.xy * g.x) / det
            });
            let mut direction = newton.filter(|d| d.dot(g) < 0.0).unwrap_or(-g);
            if direction.length() > max_move {
                direction *= max_move / direction.length();
            }
            let slope = g.dot(direction);
            let mut t = 1.0;
            let mut moved = false;
            for _ in 0..60 {
                let trial = p + t * direction;
                if self.work.value(self.field, trial) <= s.value + 1e-4 * t * slope {
                    p = trial;
                    moved = true;
                    break;
                }
                t *= 0.5;
            }
            if !moved || !limit.contains(p) {
                break;
            }
        }
        if !limit.contains(p) {
            return None;
        }
        let polished = self.stationary_point(p)?;
        let [low, _] = self.work.sample(self.field, polished).hessian.eigenvalues();
        (low > self.curvature_tolerance).then_some(polished)
    }
}

#[cfg(test)]
mod tests {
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
    }
}
