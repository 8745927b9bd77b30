//! The critical-point search as a resumable computation: [`CriticalPointSearch::step`] does a
//! bounded amount of work and returns, so that a viewer can spread a heavy search over frames.
//! Pausing only ever happens between two units of work (a grid node, a seed, a saddle), so a
//! search stepped in any slices gives the same result, bit for bit, as one run to its end.

use glam::DVec2;

use super::crease::creases_near;
use super::grid::{
    Sampled, SearchGrid, Seeds, boundary_winding, sample_gradients, sample_more, seeds,
};
use super::solver::{Solver, Work};
use super::{
    CoarseGrid, CriticalKind, CriticalPoint, CriticalPoints, SearchOptions, SplitGradients,
    classify_all, dedupe, summarize,
};
use crate::field::Field;
use crate::scene::Region;

/// A search for every critical point of a field in a region (the steps of the module
/// [`super`]), under way or finished.
#[derive(Clone, Debug)]
pub struct CriticalPointSearch {
    region: Region,
    options: SearchOptions,
    used: u64,
    refinements: usize,
    /// The coarser grid's result, and that grid's cell, while a finer grid is searched.
    coarser: Option<(CriticalPoints, f64)>,
    pass: GridPass,
    result: Option<CriticalPoints>,
    /// The narrowest Gaussian's width 1/√γ: a grid cell much wider cannot vouch for its points
    /// ([`MAX_CELL_WIDTHS`]).
    narrowest: f64,
}

/// The widest grid cell, in widths 1/√γ of the narrowest Gaussian, for which the search calls
/// its points complete.
const MAX_CELL_WIDTHS: f64 = 2.0;

/// One search on one grid.
#[derive(Clone, Debug)]
struct GridPass {
    grid: SearchGrid,
    spacing: f64,
    stage: Stage,
}

/// Where a grid pass is.
#[derive(Clone, Debug)]
enum Stage {
    /// Step 1: ∇U at the nodes sampled so far.
    Sampling(Vec<DVec2>),
    /// Step 2: solving from the seeds, `next` the first not yet tried.
    Solving {
        boundary_index: i64,
        seeds: Vec<DVec2>,
        windings: Vec<DVec2>,
        next: usize,
        found: Vec<DVec2>,
    },
    /// The end of step 4: the points on creases near each cell with a winding, `next` the
    /// first cell not yet tried, after the smooth points classified.
    Creases {
        boundary_index: i64,
        capped: bool,
        smooth: Vec<CriticalPoint>,
        windings: Vec<DVec2>,
        next: usize,
        found: Vec<CriticalPoint>,
    },
    /// Step 3: descending from the saddles, in rounds (each round handles the saddles that the
    /// previous rounds found).
    Descending {
        boundary_index: i64,
        windings: Vec<DVec2>,
        found: Vec<DVec2>,
        saddles_done: usize,
        round: Vec<DVec2>,
        round_total: usize,
        next: usize,
    },
}

/// What advancing a grid pass came to.
enum PassState {
    Paused,
    Finished(CriticalPoints),
}

impl CriticalPointSearch {
    /// A search of `field` in `region`; nothing is evaluated yet.
    pub fn new(field: &Field, region: Region, options: SearchOptions) -> Self {
        let extent = region.size().max_element();
        let narrowest = field
            .gammas()
            .map(|gamma| 1.0 / gamma.sqrt())
            .fold(f64::INFINITY, f64::min);
        let spacing =
            (extent / options.base_cells.max(4) as f64).min(options.width_fraction * narrowest);
        Self {
            region,
            options,
            used: 0,
            refinements: 0,
            coarser: None,
            pass: GridPass::new(region, spacing, options.max_nodes_per_axis),
            result: None,
            narrowest,
        }
    }

    /// Runs at least one unit of work and stops at the first pause point after `work` more term
    /// evaluations, or at the end. `field` must be the field the search was made for. Returns
    /// whether the search is finished.
    pub fn step(&mut self, field: &Field, work: u64) -> bool {
        self.advance(field, None, work);
        self.is_finished()
    }

    /// Whether the search is finished.
    pub fn is_finished(&self) -> bool {
        self.result.is_some()
    }

    /// The result, once finished.
    pub fn result(&self) -> Option<&CriticalPoints> {
        self.result.as_ref()
    }

    /// The result, once finished.
    pub fn into_result(self) -> Option<CriticalPoints> {
        self.result
    }

    /// The term evaluations made so far.
    pub fn work_used(&self) -> u64 {
        self.used
    }

    /// The share of the work budget spent, in [0, 1]: a lower bound on the progress (a search
    /// usually finishes well before its budget).
    pub fn budget_spent(&self) -> f64 {
        (self.used as f64 / self.options.max_work.max(1) as f64).min(1.0)
    }

    /// Runs the search to its end, sampling through `split` when given.
    pub(super) fn run_to_end(
        mut self,
        field: &Field,
        split: Option<&mut SplitGradients>,
    ) -> CriticalPoints {
        self.advance(field, split, u64::MAX);
        self.result.unwrap_or_else(CriticalPoints::incomplete)
    }

    fn advance(&mut self, field: &Field, mut split: Option<&mut SplitGradients>, quantum: u64) {
        if self.result.is_some() {
            return;
        }
        let work = Work::resume(self.used, self.options.max_work);
        let pause_at = self.used.saturating_add(quantum.max(1));
        let pause = || work.used() >= pause_at;
        let solver = Solver::new(field, self.region, &work);
        loop {
            match self
                .pass
                .advance(field, &solver, split.as_deref_mut(), &pause)
            {
                PassState::Paused => break,
                PassState::Finished(found) => {
                    if self.pass_finished(found) {
                        break;
                    }
                }
            }
        }
        self.used = work.used();
        if let Some(result) = &mut self.result {
            result.work = self.used;
        }
    }

    /// Step 5: keeps the better of a finer grid's result and the coarser one's, and refines
    /// again (at most twice) while Poincaré–Hopf fails or the grid is too coarse for the
    /// narrowest Gaussian ([`MAX_CELL_WIDTHS`]). Returns whether the search is finished.
    fn pass_finished(&mut self, found: CriticalPoints) -> bool {
        let cell = self.pass.grid.cell_size();
        let (found, cell) = match self.coarser.take() {
            None => (found, cell),
            Some((mut coarser, coarser_cell)) if !found.complete => {
                // The finer grid did not finish: keep what the coarser one found, flagged.
                coarser.complete = false;
                (coarser, coarser_cell)
            }
            Some((coarser, coarser_cell)) => {
                if found.points.len() >= coarser.points.len() || found.consistent() {
                    (found, cell)
                } else {
                    (coarser, coarser_cell)
                }
            }
        };
        // A grid whose cells (at its cap of nodes) are more than twice as wide as the narrowest
        // Gaussian can step over a bump's maximum and saddle together, and their indices
        // cancel: Poincaré–Hopf then holds with both missing (a region of ±10⁴ m about test 2).
        // Up to twice, a bump still spans a cell or more of its slopes. Such a grid is refined
        // as an inconsistent one is.
        let resolved = cell <= MAX_CELL_WIDTHS * self.narrowest;
        if (found.consistent() && resolved) || !found.complete || self.refinements == 2 {
            let mut found = found;
            if !resolved {
                found.complete = false;
                found.coarse_grid = Some(CoarseGrid {
                    cell,
                    width: self.narrowest,
                });
            }
            self.result = Some(found);
            return true;
        }
        self.refinements += 1;
        let spacing = 0.5 * self.pass.spacing;
        self.coarser = Some((found, cell));
        self.pass = GridPass::new(self.region, spacing, self.options.max_nodes_per_axis * 2);
        false
    }
}

impl GridPass {
    fn new(region: Region, spacing: f64, max_nodes: usize) -> Self {
        Self {
            grid: SearchGrid::new(region, spacing, max_nodes),
            spacing,
            stage: Stage::Sampling(Vec::new()),
        }
    }

    /// Steps 1 to 4 on this grid, until `pause()` or the end.
    fn advance(
        &mut self,
        field: &Field,
        solver: &Solver,
        split: Option<&mut SplitGradients>,
        pause: &dyn Fn() -> bool,
    ) -> PassState {
        let work = solver.work;
        let mut split = split;
        loop {
            match &mut self.stage {
                Stage::Sampling(gradients) => {
                    let sampled = match split.take() {
                        Some(split) => {
                            match sample_gradients(field, self.grid, work, Some(split)) {
                                Some(all) => {
                                    *gradients = all;
                                    Sampled::Done
                                }
                                None => Sampled::Exhausted,
                            }
                        }
                        None => sample_more(field, self.grid, work, gradients, pause),
                    };
                    match sampled {
                        Sampled::Paused => return PassState::Paused,
                        Sampled::Exhausted => {
                            return PassState::Finished(CriticalPoints::incomplete());
                        }
                        Sampled::Done => {
                            let gradients = std::mem::take(gradients);
                            self.stage = self.solving(&gradients);
                        }
                    }
                }
                Stage::Solving {
                    boundary_index,
                    seeds,
                    windings,
                    next,
                    found,
                } => {
                    while *next < seeds.len() && !work.exhausted() {
                        if pause() {
                            return PassState::Paused;
                        }
                        if let Some(p) = solver.stationary_point(seeds[*next]) {
                            found.push(p);
                        }
                        *next += 1;
                    }
                    self.stage = Stage::Descending {
                        boundary_index: *boundary_index,
                        windings: std::mem::take(windings),
                        found: std::mem::take(found),
                        saddles_done: 0,
                        round: Vec::new(),
                        round_total: 0,
                        next: 0,
                    };
                }
                Stage::Descending { .. } => {
                    let extent = self.grid.size.max_element();
                    let kick = (0.25 * self.spacing).min(1e-3 * extent);
                    let Some(capped) = self.descend_more(field, solver, kick, pause) else {
                        return PassState::Paused;
                    };
                    let Stage::Descending {
                        boundary_index,
                        windings,
                        found,
                        ..
                    } = &mut self.stage
                    else {
                        unreachable!("descending");
                    };
                    let found = std::mem::take(found);
                    self.stage = Stage::Creases {
                        boundary_index: *boundary_index,
                        capped,
                        smooth: classify_all(field, &dedupe(found, solver.merge_distance), solver),
                        windings: std::mem::take(windings),
                        next: 0,
                        found: Vec::new(),
                    };
                }
                Stage::Creases {
                    boundary_index,
                    capped,
                    smooth,
                    windings,
                    next,
                    found,
                } => {
                    let cell = self.grid.cell_size();
                    while *next < windings.len() && !work.exhausted() {
                        if pause() {
                            return PassState::Paused;
                        }
                        creases_near(field, solver, windings[*next], smooth, found, cell);
                        *next += 1;
                    }
                    let complete = !work.exhausted() && !*capped;
                    let mut points = std::mem::take(smooth);
                    points.append(found);
                    return PassState::Finished(summarize(points, *boundary_index, complete));
                }
            }
        }
    }

    /// Step 2's inputs from the sampled gradients: the border's index and the seeds.
    fn solving(&self, gradients: &[DVec2]) -> Stage {
        let nx = self.grid.nx;
        let g = |i: usize, j: usize| gradients[j * nx + i];
        let Seeds { seeds, windings } = seeds(self.grid, &g);
        Stage::Solving {
            boundary_index: boundary_winding(self.grid.nx, self.grid.ny, &g),
            found: Vec::with_capacity(seeds.len()),
            seeds,
            windings,
            next: 0,
        }
    }

    /// Step 3: descends from each saddle found along both sides of its unstable direction
    /// (starting `kick` away), adding the minima reached; new saddles found this way are handled
    /// in the next round. `None` when paused; else whether it stopped at the cap of 256 saddles.
    fn descend_more(
        &mut self,
        field: &Field,
        solver: &Solver,
        kick: f64,
        pause: &dyn Fn() -> bool,
    ) -> Option<bool> {
        let work = solver.work;
        let Stage::Descending {
            found,
            saddles_done,
            round,
            round_total,
            next,
            ..
        } = &mut self.stage
        else {
            return Some(false);
        };
        loop {
            if *next == round.len() {
                *saddles_done = *round_total;
                if work.exhausted() {
                    return Some(false);
                }
                let classified =
                    classify_all(field, &dedupe(found.clone(), solver.merge_distance), solver);
                let saddles: Vec<DVec2> = classified
                    .iter()
                    .filter(|p| p.kind == CriticalKind::Saddle)
                    .map(|p| p.position)
                    .collect();
                if saddles.len() <= *saddles_done {
                    return Some(false);
                }
                if *saddles_done > 256 {
                    return Some(true);
                }
                *round = saddles[*saddles_done..].to_vec();
                *round_total = saddles.len();
                *next = 0;
            }
            if pause() {
                return None;
            }
            let saddle = round[*next];
            let unstable = work.sample(field, saddle).hessian.min_eigenvector();
            for sign in [1.0, -1.0] {
                if let Some(minimum) = solver.descend(saddle + sign * kick * unstable) {
                    found.push(minimum);
                }
            }
            *next += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;
    use crate::analysis::find_critical_points;

    /// The search stepped `quantum` evaluations at a time, and the number of steps it took.
    fn in_slices(
        field: &Field,
        region: Region,
        options: SearchOptions,
        quantum: u64,
    ) -> (CriticalPoints, usize) {
        let mut search = CriticalPointSearch::new(field, region, options);
        let mut steps = 1;
        while !search.step(field, quantum) {
            steps += 1;
            assert!(search.budget_spent() <= 1.0);
        }
        (search.into_result().expect("finished"), steps)
    }

    fn heaped_scene() -> Scene {
        let obstacles: Vec<String> = (0..6)
            .map(|k| {
                let gamma = if k % 2 == 0 { 4e4 } else { 30.0 };
                format!(
                    r#"{{"position": [{}, {}], "gamma": {gamma}}}"#,
                    0.5 + 0.03 * k as f64,
                    0.02 * k as f64
                )
            })
            .collect();
        let text = format!(
            r#"{{"goal": {{"position": [2.5, 0]}}, "obstacles": [{}]}}"#,
            obstacles.join(",")
        );
        Scene::from_json(&text).expect("valid")
    }

    #[test]
    fn a_search_in_slices_finds_what_one_run_finds_bit_for_bit() {
        // The L-shaped polygon without its attractor: a minimum on a crease, found in the last
        // stage, which pauses too.
        let mut corner = crate::presets::preset("polygon-l-shape")
            .and_then(|p| p.scene().ok())
            .expect("a preset");
        corner.attractors.clear();
        let cases = [
            (Scene::paper_default(), SearchOptions::default()),
            (heaped_scene(), SearchOptions::default()),
            (corner, SearchOptions::default()),
            // A budget that runs out part-way: the same incomplete result either way.
            (
                heaped_scene(),
                SearchOptions {
                    max_work: 150_000,
                    ..SearchOptions::default()
                },
            ),
        ];
        for (scene, options) in cases {
            let field = Field::new(&scene).expect("valid");
            let region = scene.default_region();
            let whole = find_critical_points(&field, region, options);
            assert_eq!(whole.complete, options.max_work > 150_000, "{}", whole.work);
            assert!(!whole.points.is_empty() || !whole.complete);
            for quantum in [1, 997, 40_000] {
                let (sliced, steps) = in_slices(&field, region, options, quantum);
                assert_eq!(sliced, whole, "quantum {quantum}");
                assert_eq!(sliced.work, whole.work, "quantum {quantum}");
                if quantum == 1 {
                    assert!(steps > 100, "one unit a step: {steps}");
                }
            }
        }
    }

    #[test]
    fn a_step_does_about_the_work_it_is_given() {
        let scene = heaped_scene();
        let field = Field::new(&scene).expect("valid");
        let mut search =
            CriticalPointSearch::new(&field, scene.default_region(), SearchOptions::default());
        let mut before = 0;
        while !search.step(&field, 10_000) {
            let spent = search.work_used() - before;
            // It stops at the first pause point past the quantum: one unit (a node, a seed's
            // solve, a saddle's descents or a round's classification) more at most.
            assert!(spent >= 10_000, "{spent}");
            assert!(spent < 400_000, "{spent}");
            before = search.work_used();
        }
        assert!(search.result().is_some_and(|r| r.complete));
    }
}
