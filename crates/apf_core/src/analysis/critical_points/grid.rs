//! The search grid: its nodes, ∇U sampled on them (resumably, or from the split grids of an
//! onset search), the seeds of the solver and the winding numbers of ∇U around cells and around
//! the border.

use glam::DVec2;

use super::SplitGradients;
use super::solver::Work;
use crate::field::Field;
use crate::scene::Region;

/// The nodes of one search grid: `nx` × `ny`, evenly spaced over `region`, corners included.
#[derive(Clone, Copy, Debug)]
pub(super) struct SearchGrid {
    region: Region,
    pub(super) size: DVec2,
    pub(super) nx: usize,
    pub(super) ny: usize,
}

impl SearchGrid {
    /// Nodes about `spacing` apart: 8 to `max_nodes` (at least 8) along each axis.
    pub(super) fn new(region: Region, spacing: f64, max_nodes: usize) -> Self {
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
    pub(super) fn node(self, i: usize, j: usize) -> DVec2 {
        self.region.min
            + self.size
                * DVec2::new(
                    i as f64 / (self.nx - 1) as f64,
                    j as f64 / (self.ny - 1) as f64,
                )
    }

    /// The larger side of a cell.
    pub(super) fn cell_size(self) -> f64 {
        (self.size.x / (self.nx - 1) as f64).max(self.size.y / (self.ny - 1) as f64)
    }

    /// Every node, row by row.
    pub(super) fn nodes(self) -> impl Iterator<Item = DVec2> {
        (0..self.ny).flat_map(move |j| (0..self.nx).map(move |i| self.node(i, j)))
    }
}

/// Step 1: ∇U at every node, row by row, counted; `None` once the work budget is spent. With
/// `split` (and its attractor in the field), from the cached split grids.
pub(super) fn sample_gradients(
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
    match sample_more(field, grid, work, &mut gradients, &|| false) {
        Sampled::Done => Some(gradients),
        Sampled::Exhausted | Sampled::Paused => None,
    }
}

/// Where [`sample_more`] stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Sampled {
    /// Every node is sampled.
    Done,
    /// The work budget ran out.
    Exhausted,
    /// `pause()` said to stop; call again to go on.
    Paused,
}

/// Appends ∇U at the nodes after those already in `gradients`, row by row, each evaluation
/// counted, until every node is sampled, the budget is spent or `pause()` says to stop (checked
/// between nodes).
pub(super) fn sample_more(
    field: &Field,
    grid: SearchGrid,
    work: &Work,
    gradients: &mut Vec<DVec2>,
    pause: &dyn Fn() -> bool,
) -> Sampled {
    let total = grid.nx * grid.ny;
    while gradients.len() < total {
        if work.exhausted() {
            return Sampled::Exhausted;
        }
        if pause() {
            return Sampled::Paused;
        }
        let k = gradients.len();
        gradients.push(work.gradient(field, grid.node(k % grid.nx, k / grid.nx)));
    }
    Sampled::Done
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
pub(super) fn seeds(grid: SearchGrid, g: &impl Fn(usize, usize) -> DVec2) -> Seeds {
    let (nx, ny) = (grid.nx, grid.ny);
    let mut seeds = Vec::new();
    let mut windings = Vec::new();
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
            let center = 0.5 * (grid.node(i, j) + grid.node(i + 1, j + 1));
            match vanishing(corners) {
                Vanishing::No => {}
                Vanishing::Crossing => seeds.push(center),
                Vanishing::Winding => {
                    seeds.push(center);
                    windings.push(center);
                }
            }
        }
    }
    Seeds { seeds, windings }
}

/// The starting points of step 2, and the cells around which ∇U winds.
pub(super) struct Seeds {
    /// Where to start a solve of ∇U = 0, in row-major order.
    pub(super) seeds: Vec<DVec2>,
    /// The centres of the cells with a non-zero index, in row-major order: each holds a critical
    /// point, smooth or on a crease.
    pub(super) windings: Vec<DVec2>,
}

/// Whether ∇U may vanish in a cell, and why.
enum Vanishing {
    /// ∇U cannot vanish in the cell.
    No,
    /// Both components change sign in the cell, with no winding.
    Crossing,
    /// ∇U winds around the cell.
    Winding,
}

/// Whether ∇U may vanish in the cell with these corner gradients: it winds around the cell, or
/// both components change sign (their zero lines cross).
fn vanishing(corners: [DVec2; 4]) -> Vanishing {
    // Most cells have every corner's ∇U strictly on one side of an axis: then ∇U cannot wind and
    // a component keeps its sign, so the cell is skipped without trigonometry.
    let one_sided = corners.iter().all(|v| v.x > 0.0)
        || corners.iter().all(|v| v.x < 0.0)
        || corners.iter().all(|v| v.y > 0.0)
        || corners.iter().all(|v| v.y < 0.0);
    if one_sided {
        return Vanishing::No;
    }
    let changes = |f: fn(DVec2) -> f64| {
        let values = corners.map(f);
        values.iter().any(|v| *v <= 0.0) && values.iter().any(|v| *v >= 0.0)
    };
    if winding_number(corners) != 0 {
        Vanishing::Winding
    } else if changes(|v| v.x) && changes(|v| v.y) {
        Vanishing::Crossing
    } else {
        Vanishing::No
    }
}

/// The winding number of ∇U along the border of the grid, counter-clockwise.
pub(super) fn boundary_winding(nx: usize, ny: usize, g: &impl Fn(usize, usize) -> DVec2) -> i64 {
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

/// The index of the cell: the number of turns ∇U makes around its four corners.
pub(super) fn winding_number(corners: [DVec2; 4]) -> i32 {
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
