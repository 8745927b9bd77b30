//! U_t sampled on a regular grid over a region.

use glam::DVec2;

use crate::field::Field;
use crate::scene::Region;

/// U_t sampled at `nx × ny` nodes spanning `region`, corners included. Row-major, row 0 at
/// `region.min.y` (world y up).
///
/// Besides the values, a grid records while it is built an interval holding the values of each
/// block of [`Grid::BLOCK`] × [`Grid::BLOCK`] cells ([`Grid::block_range`]) and the exact range of
/// the whole grid ([`Grid::range`]), so that [`isolines`](super::isolines()) can skip every block
/// that no level crosses and the level choice needs no pass over the values. The fields are public
/// for reading; a grid with other values must be built anew ([`Grid::sample`] or
/// [`Grid::from_values`]), since changing `values` in place would leave the recorded intervals
/// stale.
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// The region spanned by the nodes.
    pub region: Region,
    /// Nodes along x (at least 2).
    pub nx: usize,
    /// Nodes along y (at least 2).
    pub ny: usize,
    /// `values[j * nx + i]` = U_t at [`Grid::node`]`(i, j)`.
    pub values: Vec<f64>,
    /// `blocks[bj * blocks_x + bi]` = the interval of block `(bi, bj)` (see
    /// [`Grid::block_range`]).
    blocks: Vec<[f64; 2]>,
    /// Blocks along x.
    blocks_x: usize,
    /// The smallest and largest value, NaN left out.
    range: (f64, f64),
}

impl Grid {
    /// Cells along each side of the blocks whose value intervals a grid records. Block `(bi, bj)`
    /// holds the cells `(i, j)` with `i / BLOCK == bi` and `j / BLOCK == bj`, hence the nodes
    /// `BLOCK·bi ..= BLOCK·(bi + 1)` along x (fewer in the last block) and likewise along y.
    pub const BLOCK: usize = 16;

    /// Samples U_t on `nx × ny` nodes (each clamped to at least 2).
    ///
    /// Every Gaussian factorises on a grid, e^{−γ/2 (dx² + dy²)} = e^{−γ/2 dx²} e^{−γ/2 dy²}, so the
    /// exponentials are computed once per column and once per row and each node costs only a few
    /// multiply-adds per term. The result equals [`Field::value`] to rounding. Each row gets all
    /// its terms in the pass that writes it (or while it is still in cache, past two Gaussians), so
    /// the values are written to memory once. The block intervals come from the ranges of the
    /// terms over each block's columns and rows, without reading the values back; the exact range
    /// then only scans the few blocks whose interval reaches past the extremes found.
    pub fn sample(field: &Field, region: Region, nx: usize, ny: usize) -> Self {
        let nx = nx.max(2);
        let ny = ny.max(2);
        let xs = axis(region.min.x, region.max.x, nx);
        let ys = axis(region.min.y, region.max.y, ny);
        let goal = field.goal();
        let half_sigma = 0.5 * field.sigma();
        let gx: Vec<f64> = xs
            .iter()
            .map(|x| half_sigma * (x - goal.x).powi(2))
            .collect();
        // One column of factors per Gaussian: A e^{−γ/2 (x − c_x)²}.
        let gaussians: Vec<_> = field.gaussians().collect();
        let mut columns = Vec::with_capacity(gaussians.len() * nx);
        for gaussian in &gaussians {
            let half_gamma = 0.5 * gaussian.gamma;
            columns.extend(xs.iter().map(|&x| {
                gaussian.amplitude * (-half_gamma * (x - gaussian.center.x).powi(2)).exp()
            }));
        }
        let mut values = Vec::with_capacity(nx * ny);
        // The row factors e^{−γ/2 (y − c_y)²} of every Gaussian, kept for the block bounds.
        let mut factors = vec![0.0; gaussians.len() * ny];
        // The Gaussians that reach the row: (column, row factor), in field order.
        let mut active: Vec<(&[f64], f64)> = Vec::with_capacity(gaussians.len());
        for (j, &y) in ys.iter().enumerate() {
            let gy = half_sigma * (y - goal.y).powi(2);
            active.clear();
            for (g, (gaussian, column)) in
                gaussians.iter().zip(columns.chunks_exact(nx)).enumerate()
            {
                let half_gamma = 0.5 * gaussian.gamma;
                let ey = (-half_gamma * (y - gaussian.center.y).powi(2)).exp();
                factors[g * ny + j] = ey;
                if ey != 0.0 {
                    active.push((column, ey));
                }
            }
            // The terms are added in field order, one after the other as a pass per term would add
            // them (so the values are bit for bit those of that), the first two in the pass that
            // writes the row, any others while it is still in cache.
            let start = values.len();
            match *active.as_slice() {
                [] => values.extend(gx.iter().map(|g| g + gy)),
                [(a, ea)] => values.extend(gx.iter().zip(a).map(|(g, ca)| g + gy + ca * ea)),
                [(a, ea), (b, eb), ..] => values.extend(
                    gx.iter()
                        .zip(a)
                        .zip(b)
                        .map(|((g, ca), cb)| g + gy + ca * ea + cb * eb),
                ),
            }
            let row = &mut values[start..];
            for (column, ey) in active.iter().skip(2) {
                for (v, c) in row.iter_mut().zip(*column) {
                    *v += c * ey;
                }
            }
        }
        let gy: Vec<f64> = ys
            .iter()
            .map(|y| half_sigma * (y - goal.y).powi(2))
            .collect();
        if field.has_shaped_obstacles() {
            add_shaped_obstacles(field, &xs, &ys, &mut values);
            return Self::from_values(region, nx, ny, values)
                .expect("nx, ny ≥ 2 and one value per node");
        }
        let blocks = separable_bounds(nx, ny, &gx, &gy, &columns, &factors);
        let blocks_x = (nx - 1).div_ceil(Self::BLOCK);
        let range = exact_range(&values, nx, ny, blocks_x, &blocks);
        Self {
            region,
            nx,
            ny,
            values,
            blocks,
            blocks_x,
            range,
        }
    }

    /// A grid of given values: `values[j * nx + i]` at node `(i, j)` of `nx × ny` nodes spanning
    /// `region`, with the exact range of each block as its interval. `None` unless `nx` and `ny`
    /// are at least 2 and `values` holds `nx · ny` values.
    pub fn from_values(region: Region, nx: usize, ny: usize, values: Vec<f64>) -> Option<Self> {
        if nx < 2 || ny < 2 || nx.checked_mul(ny) != Some(values.len()) {
            return None;
        }
        let mut ranges = BlockRanges::new(nx, ny);
        for (j, row) in values.chunks_exact(nx).enumerate() {
            ranges.absorb(row);
            ranges.end_row(j, row);
        }
        Some(ranges.into_grid(region, values))
    }

    /// The world position of node `(i, j)`.
    pub fn node(&self, i: usize, j: usize) -> DVec2 {
        let size = self.region.size();
        DVec2::new(
            self.region.min.x + size.x * i as f64 / (self.nx - 1) as f64,
            self.region.min.y + size.y * j as f64 / (self.ny - 1) as f64,
        )
    }

    /// The node spacing along x and y.
    pub fn spacing(&self) -> DVec2 {
        self.region.size() / DVec2::new((self.nx - 1) as f64, (self.ny - 1) as f64)
    }

    /// U_t at node `(i, j)`.
    pub fn value(&self, i: usize, j: usize) -> f64 {
        self.values[j * self.nx + i]
    }

    /// The smallest and largest sampled values, NaN left out (`(∞, −∞)` if every value is NaN).
    /// Recorded while the grid was built, so this costs nothing.
    pub fn range(&self) -> (f64, f64) {
        self.range
    }

    /// The number of blocks along x and y: (nx − 1) / [`Grid::BLOCK`] and (ny − 1) /
    /// [`Grid::BLOCK`], rounded up.
    pub fn blocks(&self) -> (usize, usize) {
        (self.blocks_x, self.blocks.len() / self.blocks_x)
    }

    /// An interval `(lo, hi)` holding the value of every node of block `(bi, bj)` (see
    /// [`Grid::BLOCK`]), NaN left out: `lo` ≤ each value ≤ `hi`. For a grid from
    /// [`Grid::from_values`] it is the exact smallest and largest value (`(∞, −∞)` if all are
    /// NaN); for a sampled grid it adds up the ranges of the field's terms over the block, which
    /// can be somewhat wider where the terms partly cancel.
    pub fn block_range(&self, bi: usize, bj: usize) -> (f64, f64) {
        let [lo, hi] = self.blocks[bj * self.blocks_x + bi];
        (lo, hi)
    }
}

/// `a < b ? a : b`: leaves a NaN `a` out, one `minpd`.
#[inline]
fn lower(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

/// `a > b ? a : b`: leaves a NaN `a` out, one `maxpd`.
#[inline]
fn higher(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The node range `first..=last` of block `b` along an axis of `n` nodes.
fn block_span(b: usize, n: usize) -> (usize, usize) {
    let first = b * Grid::BLOCK;
    (first, (first + Grid::BLOCK).min(n - 1))
}

/// The smallest and largest of `values`, NaN left out (`[∞, −∞]` if all are NaN).
fn extremes<'a>(values: impl IntoIterator<Item = &'a f64>) -> [f64; 2] {
    values
        .into_iter()
        .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], &v| {
            [lower(v, lo), higher(v, hi)]
        })
}

/// The sign of a run of values.
enum Sign {
    /// None below zero.
    Positive,
    /// None above zero.
    Negative,
    /// Some of each, or NaN.
    Mixed,
}

/// Adds every wall and polygon of `field` to the grid `values` over the nodes `xs × ys` that it
/// reaches (its truncation window), node by node, in field order after the separable terms.
fn add_shaped_obstacles(field: &Field, xs: &[f64], ys: &[f64], values: &mut [f64]) {
    let nx = xs.len();
    // The nodes of a sorted axis within [lo, hi].
    let within = |axis: &[f64], lo: f64, hi: f64| {
        axis.partition_point(|&v| v < lo)..axis.partition_point(|&v| v <= hi)
    };
    for (obstacle, reach) in field.shaped_obstacles() {
        let c = obstacle.gaussian.center;
        let columns = within(xs, c.x - reach, c.x + reach);
        for j in within(ys, c.y - reach, c.y + reach) {
            let row = &mut values[j * nx..(j + 1) * nx];
            for i in columns.clone() {
                row[i] += obstacle.value(DVec2::new(xs[i], ys[j]));
            }
        }
    }
}

/// Per block, an interval holding every value of a sampled grid over its nodes, from the ranges of
/// the separable terms: the node value is gx[i] + gy[j] + Σ_g column_g[i] · factor_g[j] (a term
/// whose factor is 0 left out, which adds nothing), so it lies between the sums of the terms'
/// smallest and largest values over the block's columns and rows. Rounding is monotone and the
/// sums are taken in the order the values are, so that holds for the computed values too; the
/// interval is still widened by far more than any rounding, to stay safe if either changes.
/// `columns` and `factors` hold one run of `nx` and `ny` values per Gaussian.
fn separable_bounds(
    nx: usize,
    ny: usize,
    gx: &[f64],
    gy: &[f64],
    columns: &[f64],
    factors: &[f64],
) -> Vec<[f64; 2]> {
    let blocks_x = (nx - 1).div_ceil(Grid::BLOCK);
    let blocks_y = (ny - 1).div_ceil(Grid::BLOCK);
    // The ranges of a term over each block column (row).
    let spans = |values: &[f64], n: usize| -> Vec<[f64; 2]> {
        (0..(n - 1).div_ceil(Grid::BLOCK))
            .map(|b| {
                let (first, last) = block_span(b, n);
                extremes(&values[first..=last])
            })
            .collect()
    };
    let (qx, qy) = (spans(gx, nx), spans(gy, ny));
    // Per Gaussian: its column and factor ranges, and the column's sign (that of its amplitude;
    // the factors are never negative).
    let gaussians: Vec<_> = columns
        .chunks_exact(nx)
        .zip(factors.chunks_exact(ny))
        .map(|(column, factor)| {
            let sign = if column.iter().all(|&c| c >= 0.0) {
                Sign::Positive
            } else if column.iter().all(|&c| c <= 0.0) {
                Sign::Negative
            } else {
                Sign::Mixed
            };
            (spans(column, nx), spans(factor, ny), sign)
        })
        .collect();
    let mut blocks = Vec::with_capacity(blocks_x * blocks_y);
    let (mut lo, mut hi, mut size) = (
        vec![0.0; blocks_x],
        vec![0.0; blocks_x],
        vec![0.0; blocks_x],
    );
    for (bj, y) in qy.iter().enumerate() {
        for (((lo, hi), size), x) in lo.iter_mut().zip(&mut hi).zip(&mut size).zip(&qx) {
            *lo = x[0] + y[0];
            *hi = x[1] + y[1];
            *size = x[0].abs() + x[1].abs() + y[0].abs() + y[1].abs();
        }
        for (cx, ey, sign) in &gaussians {
            let [e0, e1] = ey[bj];
            let terms = lo.iter_mut().zip(&mut hi).zip(&mut size).zip(cx);
            // With e ≥ 0, the product's extremes pair the column's with the factor's by the
            // column's sign; the general pairing is for a column of mixed sign.
            let add = |p: f64, q: f64, ((lo, hi), size): ((&mut f64, &mut f64), &mut f64)| {
                *lo += p;
                *hi += q;
                *size += p.abs() + q.abs();
            };
            match sign {
                Sign::Positive => terms.for_each(|(t, c)| add(c[0] * e0, c[1] * e1, t)),
                Sign::Negative => terms.for_each(|(t, c)| add(c[0] * e1, c[1] * e0, t)),
                Sign::Mixed => terms.for_each(|(t, c)| {
                    add((c[0] * e0).min(c[0] * e1), (c[1] * e0).max(c[1] * e1), t)
                }),
            }
        }
        // Each sum, and each node value, is within (terms + 2) · 2⁻⁵³ · size of its exact value
        // (size bounds the sum of the terms' magnitudes); 1e-12 · size covers that for thousands
        // of terms.
        blocks.extend(lo.iter().zip(&hi).zip(&size).map(|((&lo, &hi), &size)| {
            let margin = 1e-12 * size;
            let (lo, hi) = (lo - margin, hi + margin);
            if lo.is_nan() || hi.is_nan() {
                [f64::NEG_INFINITY, f64::INFINITY]
            } else {
                [lo, hi]
            }
        }));
    }
    blocks
}

/// The smallest and largest of `values` (`nx` per row), NaN left out, found by scanning only the
/// blocks whose interval in `blocks` reaches beyond the extremes found so far, the block with the
/// lowest (highest) bound first.
fn exact_range(
    values: &[f64],
    nx: usize,
    ny: usize,
    blocks_x: usize,
    blocks: &[[f64; 2]],
) -> (f64, f64) {
    let scan = |b: usize| {
        let (i0, i1) = block_span(b % blocks_x, nx);
        let (j0, j1) = block_span(b / blocks_x, ny);
        (j0..=j1).fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], j| {
            let [l, h] = extremes(&values[j * nx + i0..=j * nx + i1]);
            [lower(l, lo), higher(h, hi)]
        })
    };
    // Start from the blocks with the lowest and the highest bound.
    let (lowest, highest) = blocks
        .iter()
        .enumerate()
        .fold((0, 0), |(l, h), (b, block)| {
            (
                if block[0] < blocks[l][0] { b } else { l },
                if block[1] > blocks[h][1] { b } else { h },
            )
        });
    let [mut lo, _] = scan(lowest);
    let [_, mut hi] = scan(highest);
    for (b, block) in blocks.iter().enumerate() {
        if block[0] < lo || block[1] > hi {
            let [l, h] = scan(b);
            lo = lower(l, lo);
            hi = higher(h, hi);
        }
    }
    (lo, hi)
}

/// Gathers the value ranges of the blocks row by row while a grid is built: each node row, still
/// in cache, is taken into the running extremes of the blocks it belongs to.
struct BlockRanges {
    nx: usize,
    ny: usize,
    blocks_x: usize,
    /// Per block of the block row being gathered, two lanes of running minima and of maxima. The
    /// running value is always the second operand of `lower`/`higher`, so no NaN gets in.
    running: Vec<[[f64; 2]; 2]>,
    /// The finished block rows.
    blocks: Vec<[f64; 2]>,
}

impl BlockRanges {
    const EMPTY: [[f64; 2]; 2] = [[f64::INFINITY; 2], [f64::NEG_INFINITY; 2]];

    fn new(nx: usize, ny: usize) -> Self {
        let blocks_x = (nx - 1).div_ceil(Grid::BLOCK);
        let blocks_y = (ny - 1).div_ceil(Grid::BLOCK);
        Self {
            nx,
            ny,
            blocks_x,
            running: vec![Self::EMPTY; blocks_x],
            blocks: Vec::with_capacity(blocks_x * blocks_y),
        }
    }

    /// Takes a node row into the running extremes of its blocks.
    fn absorb(&mut self, row: &[f64]) {
        const N: usize = Grid::BLOCK + 1;
        for (bi, running) in self.running.iter_mut().enumerate() {
            let first = bi * Grid::BLOCK;
            let [mut lo, mut hi] = *running;
            if let Some(nodes) = row
                .get(first..first + N)
                .and_then(|nodes| <&[f64; N]>::try_from(nodes).ok())
            {
                // A full block: fixed length, two lanes, so it compiles to packed min/max.
                for p in (0..Grid::BLOCK).step_by(2) {
                    lo = [lower(nodes[p], lo[0]), lower(nodes[p + 1], lo[1])];
                    hi = [higher(nodes[p], hi[0]), higher(nodes[p + 1], hi[1])];
                }
                lo[0] = lower(nodes[Grid::BLOCK], lo[0]);
                hi[0] = higher(nodes[Grid::BLOCK], hi[0]);
            } else {
                let last = (first + Grid::BLOCK).min(self.nx - 1);
                for &v in &row[first..=last] {
                    lo[0] = lower(v, lo[0]);
                    hi[0] = higher(v, hi[0]);
                }
            }
            *running = [lo, hi];
        }
    }

    /// Ends node row `j` (`row`, already absorbed; rows must come in order). Row j closes block
    /// row (j − 1) / BLOCK when it is its top row, a multiple of BLOCK or the last row; a row
    /// that closes one and is not the last also opens the next.
    fn end_row(&mut self, j: usize, row: &[f64]) {
        if j == 0 || (!j.is_multiple_of(Grid::BLOCK) && j != self.ny - 1) {
            return;
        }
        for [lo, hi] in &mut self.running {
            self.blocks
                .push([lower(lo[0], lo[1]), higher(hi[0], hi[1])]);
            *lo = [f64::INFINITY; 2];
            *hi = [f64::NEG_INFINITY; 2];
        }
        if j < self.ny - 1 {
            self.absorb(row);
        }
    }

    fn into_grid(self, region: Region, values: Vec<f64>) -> Grid {
        let range = self
            .blocks
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &[l, h]| {
                (lower(l, lo), higher(h, hi))
            });
        Grid {
            region,
            nx: self.nx,
            ny: self.ny,
            values,
            blocks: self.blocks,
            blocks_x: self.blocks_x,
            range,
        }
    }
}

fn axis(min: f64, max: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| min + (max - min) * i as f64 / (n - 1) as f64)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;

    #[test]
    fn separable_sampling_equals_direct_evaluation() {
        // The paper's scene, and walls and polygons (added node by node).
        for scene in [
            Scene::paper_default(),
            crate::presets::preset("room-with-a-door")
                .and_then(|p| p.scene().ok())
                .expect("preset"),
            crate::presets::preset("polygon-l-shape")
                .and_then(|p| p.scene().ok())
                .expect("preset"),
        ] {
            let field = Field::new(&scene).expect("valid");
            let grid = Grid::sample(&field, scene.default_region(), 37, 23);
            for j in 0..grid.ny {
                for i in 0..grid.nx {
                    let direct = field.value(grid.node(i, j));
                    assert!((grid.value(i, j) - direct).abs() < 1e-12, "node ({i}, {j})");
                }
            }
        }
    }

    /// The grids the tests look at: every preset, at sizes below, at and across block multiples.
    fn sampled_grids() -> Vec<(String, Field, Grid)> {
        let b = Grid::BLOCK;
        let sizes = [(2, 2), (5, 3), (b, b + 1), (b + 2, 2 * b + 1), (101, 47)];
        let mut grids = Vec::new();
        for preset in crate::presets::PRESETS {
            let scene = preset.scene().expect("valid preset");
            let field = Field::new(&scene).expect("valid field");
            for (nx, ny) in sizes {
                let grid = Grid::sample(&field, scene.default_region(), nx, ny);
                grids.push((
                    format!("{} at {nx} × {ny}", preset.name),
                    field.clone(),
                    grid,
                ));
            }
        }
        grids
    }

    #[test]
    fn one_pass_sampling_equals_a_pass_per_term() {
        // The former sampler: the quadratic, then one pass over the grid per Gaussian.
        for (what, field, grid) in sampled_grids() {
            if field.has_shaped_obstacles() {
                // Walls and polygons are added node by node, not by the separable pass.
                continue;
            }
            let xs = axis(grid.region.min.x, grid.region.max.x, grid.nx);
            let ys = axis(grid.region.min.y, grid.region.max.y, grid.ny);
            let (goal, half_sigma) = (field.goal(), 0.5 * field.sigma());
            let mut values = Vec::new();
            for &y in &ys {
                let gy = half_sigma * (y - goal.y).powi(2);
                values.extend(xs.iter().map(|x| half_sigma * (x - goal.x).powi(2) + gy));
            }
            for gaussian in field.gaussians() {
                let half_gamma = 0.5 * gaussian.gamma;
                let column: Vec<f64> = xs
                    .iter()
                    .map(|x| {
                        gaussian.amplitude * (-half_gamma * (x - gaussian.center.x).powi(2)).exp()
                    })
                    .collect();
                for (row, &y) in values.chunks_exact_mut(grid.nx).zip(&ys) {
                    let ey = (-half_gamma * (y - gaussian.center.y).powi(2)).exp();
                    if ey != 0.0 {
                        for (v, c) in row.iter_mut().zip(&column) {
                            *v += c * ey;
                        }
                    }
                }
            }
            assert!(
                values
                    .iter()
                    .zip(&grid.values)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "{what}"
            );
        }
    }

    /// For every block, the smallest and largest value of its nodes, NaN left out.
    fn brute_force_blocks(grid: &Grid) -> Vec<(usize, usize, f64, f64)> {
        let (bx, by) = grid.blocks();
        let mut out = Vec::new();
        for bj in 0..by {
            for bi in 0..bx {
                let (i0, i1) = block_span(bi, grid.nx);
                let (j0, j1) = block_span(bj, grid.ny);
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for j in j0..=j1 {
                    for i in i0..=i1 {
                        lo = lo.min(grid.value(i, j));
                        hi = hi.max(grid.value(i, j));
                    }
                }
                out.push((bi, bj, lo, hi));
            }
        }
        out
    }

    #[test]
    fn block_ranges_hold_every_node_of_their_block() {
        for (what, _, grid) in sampled_grids() {
            let (mut widening_sum, mut widening_max, mut blocks) = (0.0, 0.0f64, 0.0);
            let (bx, by) = grid.blocks();
            assert_eq!(bx, (grid.nx - 1).div_ceil(Grid::BLOCK), "{what}");
            assert_eq!(by, (grid.ny - 1).div_ceil(Grid::BLOCK), "{what}");
            for (bi, bj, lo, hi) in brute_force_blocks(&grid) {
                let (l, h) = grid.block_range(bi, bj);
                assert!(l <= lo && hi <= h, "{what}: block ({bi}, {bj})");
                let widening = (h - l) / (hi - lo).max(f64::MIN_POSITIVE);
                widening_sum += widening;
                widening_max = widening_max.max(widening);
                blocks += 1.0;
            }
            // The enclosure adds up the terms' ranges, which can partly cancel in the sum: on the
            // presets it is about 1.1 times the values' range on average, at most about 2.1.
            assert!(widening_sum / blocks < 1.6, "{what}");
            assert!(widening_max < 4.0, "{what}");
        }
    }

    #[test]
    fn given_values_get_exact_block_ranges() {
        let region = Region {
            min: DVec2::ZERO,
            max: DVec2::ONE,
        };
        for (nx, ny) in [(2, 2), (3, 7), (Grid::BLOCK + 1, Grid::BLOCK), (40, 21)] {
            let mut values: Vec<f64> = (0..nx * ny)
                .map(|k| ((k * 37) % 101) as f64 - 50.0)
                .collect();
            values[nx + 1] = f64::NAN;
            let grid = Grid::from_values(region, nx, ny, values).expect("dimensions");
            for (bi, bj, lo, hi) in brute_force_blocks(&grid) {
                assert_eq!(
                    grid.block_range(bi, bj),
                    (lo, hi),
                    "{nx} × {ny} ({bi}, {bj})"
                );
            }
        }
    }

    #[test]
    fn range_is_the_smallest_and_largest_value_without_nan() {
        let brute = |grid: &Grid| {
            grid.values
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                    (lo.min(v), hi.max(v))
                })
        };
        for (what, _, grid) in sampled_grids() {
            assert_eq!(grid.range(), brute(&grid), "{what}");
        }
        let region = Region {
            min: DVec2::ZERO,
            max: DVec2::ONE,
        };
        let values = vec![3.0, f64::NAN, -2.0, 7.0, f64::NAN, 1.0];
        let grid = Grid::from_values(region, 3, 2, values).expect("dimensions");
        assert_eq!(grid.range(), (-2.0, 7.0));
        let grid = Grid::from_values(region, 2, 2, vec![f64::NAN; 4]).expect("dimensions");
        assert_eq!(grid.range(), (f64::INFINITY, f64::NEG_INFINITY));
        assert_eq!(grid.block_range(0, 0), (f64::INFINITY, f64::NEG_INFINITY));
    }

    #[test]
    fn given_values_must_fill_at_least_two_by_two_nodes() {
        let region = Region {
            min: DVec2::ZERO,
            max: DVec2::ONE,
        };
        assert!(Grid::from_values(region, 1, 4, vec![0.0; 4]).is_none());
        assert!(Grid::from_values(region, 4, 1, vec![0.0; 4]).is_none());
        assert!(Grid::from_values(region, 2, 3, vec![0.0; 5]).is_none());
        assert!(Grid::from_values(region, 2, 3, vec![0.0; 6]).is_some());
    }
}
