//! Isolines of a sampled grid by marching squares, as polylines.
//!
//! - Saddle cells are resolved with the cell's centre value (the mean of its corners).
//! - A line goes from cell to cell through the edges they share.
//! - A line cut by the domain edge stays open there; no segment is ever drawn along the border.
//!
//! The grid is visited block by block ([`Grid::BLOCK`] cells a side): a block whose recorded
//! value range ([`Grid::block_range`]) holds no level is skipped whole, and in the others each
//! level inside the block's range gets bit masks of its node rows, from which a row's crossed
//! cells come at once. Each line is traced cell to cell from the first of its segments that the
//! scan meets, so the cost follows the crossed blocks and the length of the lines rather than
//! cells × levels. The output is exactly that of marching squares over every cell with its
//! segments joined in row-major order (the reference of the tests).

use glam::DVec2;
use serde::Serialize;

use super::grid::Grid;

/// A polyline in world coordinates.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Polyline {
    /// The vertices, in order.
    pub points: Vec<DVec2>,
    /// Whether the last vertex joins the first. Open lines end on the domain edge.
    pub closed: bool,
}

/// Every polyline of one level.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Isoline {
    /// The value of U_t along the lines.
    pub level: f64,
    /// The lines, sorted by their first vertex (x, then y).
    pub polylines: Vec<Polyline>,
}

/// How [`isoline_levels`] spaces the levels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LevelSpacing {
    /// Evenly between the smallest and largest sampled values.
    Linear,
    /// At evenly spaced quantiles of the sampled values: each band covers the same area, which puts
    /// lines where the field has detail instead of in the steep quadratic rim.
    #[default]
    Quantile,
    /// Geometrically in U − min U, dense near the minimum.
    Log,
}

/// The most grid values sorted to estimate quantile levels.
const QUANTILE_SAMPLES: usize = 1 << 12;

/// `count` levels strictly inside the sampled range of `grid`, sorted and without duplicates.
pub fn isoline_levels(grid: &Grid, count: usize, spacing: LevelSpacing) -> Vec<f64> {
    let (lo, hi) = grid.range();
    if count == 0 || lo.is_nan() || hi.is_nan() || hi <= lo {
        return Vec::new();
    }
    let fraction = |k: usize| (k as f64 + 0.5) / count as f64;
    let mut levels: Vec<f64> = match spacing {
        LevelSpacing::Linear => (0..count).map(|k| lo + (hi - lo) * fraction(k)).collect(),
        LevelSpacing::Quantile => {
            // A strided subsample of at most QUANTILE_SAMPLES values estimates the quantiles well
            // without sorting the whole grid.
            let stride = grid.values.len().div_ceil(QUANTILE_SAMPLES).max(1);
            let mut sorted: Vec<f64> = grid
                .values
                .iter()
                .step_by(stride)
                .copied()
                .filter(|v| v.is_finite())
                .collect();
            sorted.sort_unstable_by(f64::total_cmp);
            (0..count)
                .map(|k| {
                    let index = (fraction(k) * (sorted.len() - 1) as f64).round() as usize;
                    sorted[index.min(sorted.len() - 1)]
                })
                .collect()
        }
        LevelSpacing::Log => {
            let span = hi - lo;
            let first = span * 1e-3;
            (0..count)
                .map(|k| lo + first * (span / first).powf(fraction(k)))
                .collect()
        }
    };
    levels.retain(|l| l.is_finite() && *l > lo && *l < hi);
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    levels
}

/// The isolines of `grid` at `levels` (sorted and deduplicated first; non-finite levels dropped).
///
/// A cell with a NaN corner has no segments, so a line that meets one ends open there.
pub fn isolines(grid: &Grid, levels: &[f64]) -> Vec<Isoline> {
    let levels = clean_levels(levels);
    if levels.is_empty() {
        return Vec::new();
    }
    let tracer = Tracer::new(grid, &levels);
    // One bit per segment of a crossed cell row (the first segment of a cell, and the second of a
    // saddle), at the offsets of the masks: each level's bits are its own, so they need no
    // clearing between levels.
    let mut visited = Visited {
        first: vec![0; tracer.masks.len()],
        second: vec![0; tracer.masks.len()],
    };
    levels
        .iter()
        .enumerate()
        .map(|(k, &level)| {
            let mut polylines = tracer.level(k, &mut visited);
            polylines.sort_by(|a, b| {
                let (pa, pb) = (a.points[0], b.points[0]);
                pa.x.total_cmp(&pb.x).then(pa.y.total_cmp(&pb.y))
            });
            Isoline { level, polylines }
        })
        .collect()
}

/// The finite levels, sorted and deduplicated, at most `u16::MAX` of them.
fn clean_levels(levels: &[f64]) -> Vec<f64> {
    let mut levels: Vec<f64> = levels.iter().copied().filter(|l| l.is_finite()).collect();
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    levels.truncate(usize::from(u16::MAX));
    levels
}

/// The sides of a cell: bottom, right, top, left.
const BOTTOM: u8 = 0;
const RIGHT: u8 = 1;
const TOP: u8 = 2;
const LEFT: u8 = 3;

/// The side of the neighbouring cell that is the same edge as `side`.
#[inline]
fn opposite(side: u8) -> u8 {
    (side + 2) & 3
}

/// The sides joined by the one segment of each case that is not a saddle (corner k at or above
/// the level at bit k: bottom-left, bottom-right, top-right, top-left).
const PAIRS: [[u8; 2]; 16] = [
    [0, 0],
    [LEFT, BOTTOM],
    [BOTTOM, RIGHT],
    [LEFT, RIGHT],
    [RIGHT, TOP],
    [0, 0],
    [BOTTOM, TOP],
    [LEFT, TOP],
    [LEFT, TOP],
    [BOTTOM, TOP],
    [0, 0],
    [RIGHT, TOP],
    [LEFT, RIGHT],
    [BOTTOM, RIGHT],
    [LEFT, BOTTOM],
    [0, 0],
];

/// A block of cells that some level crosses.
struct CrossedBlock {
    /// The node columns `i0..=i1` of the block.
    i0: usize,
    i1: usize,
    /// The block's first cell row.
    j0: usize,
    /// The levels `first..last` lie inside the block's range.
    first: usize,
    last: usize,
    /// Where the block's node-row masks start in the mask buffer: `BLOCK + 1` masks per level,
    /// level by level.
    masks: usize,
}

impl CrossedBlock {
    /// Where the masks of node row `r` of the block (counted from its first) at `level` lie;
    /// the next row's follow.
    #[inline]
    fn mask_at(&self, level: usize, r: usize) -> usize {
        self.masks + (Grid::BLOCK + 1) * (level - self.first) + r
    }
}

// A node-row mask holds the BLOCK + 1 nodes of a block row.
const _: () = assert!(Grid::BLOCK < u32::BITS as usize);

/// Bit n set where `nodes[n]` lies at or above `level` (a NaN lies at or above no level).
#[inline]
fn row_mask(nodes: &[f64], level: f64) -> u32 {
    nodes
        .iter()
        .enumerate()
        .fold(0, |mask, (n, &v)| mask | (u32::from(v >= level) << n))
}

/// [`row_mask`] of a full block row: its first [`Grid::BLOCK`] nodes, a power of two, as one
/// fixed-size loop (which compiles to packed compares), then the last.
#[inline]
fn full_row_mask(nodes: &[f64; Grid::BLOCK + 1], level: f64) -> u32 {
    let [head @ .., last] = nodes;
    let mut mask = 0u32;
    for (n, &v) in head.iter().enumerate() {
        mask |= u32::from(v >= level) << n;
    }
    mask | u32::from(*last >= level) << Grid::BLOCK
}

/// The segments of a crossed cell at one level: one, or two in a saddle, each the two sides it
/// joins, in the order marching squares gives them.
#[derive(Clone, Copy)]
struct CellSegments {
    /// Where the cell's row masks (and visited bits) lie, and the cell's bit in them.
    at: usize,
    bit: u32,
    /// The sides each segment joins.
    sides: [[u8; 2]; 2],
    /// 1, or 2 for a saddle.
    count: usize,
}

impl CellSegments {
    /// The segment of the cell that has `side`, and the index (0 or 1) of `side` in its pair.
    #[inline]
    fn with_side(&self, side: u8) -> Option<(usize, usize)> {
        (0..self.count).find_map(|s| {
            let [a, b] = self.sides[s];
            if a == side {
                Some((s, 0))
            } else if b == side {
                Some((s, 1))
            } else {
                None
            }
        })
    }
}

/// Which segments of each level a trace has taken: bit n of `first[at]` for the first segment of
/// cell n, of `second[at]` for the second segment of a saddle (and for the one segment of any
/// other cell, so that a cell wholly taken has both bits).
struct Visited {
    first: Vec<u32>,
    second: Vec<u32>,
}

impl Visited {
    #[inline]
    fn bits(&mut self, segment: usize) -> &mut Vec<u32> {
        if segment == 0 {
            &mut self.first
        } else {
            &mut self.second
        }
    }

    #[inline]
    fn is_set(&mut self, cell: &CellSegments, segment: usize) -> bool {
        self.bits(segment)[cell.at] & cell.bit != 0
    }

    /// Marks `segment` of `cell` taken; a cell of one segment is then wholly taken (both bits),
    /// which lets the scan skip it without looking at its corners.
    #[inline]
    fn set(&mut self, cell: &CellSegments, segment: usize) {
        if cell.count == 1 {
            self.first[cell.at] |= cell.bit;
            self.second[cell.at] |= cell.bit;
        } else {
            self.bits(segment)[cell.at] |= cell.bit;
        }
    }
}

/// The first segment of a closed line in row-major order, as a trace finds it: its key (cell
/// row, cell column, segment of the cell), the index in the trace of the vertex it was entered
/// at, and whether that is its first side (where the line starts).
struct LoopStart {
    key: (usize, usize, usize),
    vertex: usize,
    forward: bool,
}

/// A segment of a line: its cell, the cell's block, the cell's segments, and which of them.
type Position<'a> = ((usize, usize), &'a CrossedBlock, CellSegments, usize);

/// Where a line ends open: the segment (cell row, cell column, segment of the cell) and the
/// index of the end in it. Marching squares over every cell, joined, starts an open line at
/// the end that comes first in this order.
type EndKey = (usize, usize, usize, usize);

/// The isolines of a grid, traced cell to cell from the bit masks of the blocks whose recorded
/// value range some level crosses.
///
/// The band of a value is how many levels lie at or below it; a cell has a segment at a level
/// only if its corners' bands differ there. A block whose range `[lo, hi]` has both ends in one
/// band (no level in `(lo, hi]`) holds no such cell and is skipped whole. In a crossed block,
/// each level inside its range gets one bit mask per node row (bit k: node k of the row lies at
/// or above the level): a cell is crossed where the bits of its corners differ, which a few
/// shifts and xors find for a whole row of the block at once, and the bits are also the cell's
/// case. Each level's crossed cells are scanned in row-major order; the first segment not yet
/// traced starts a line, which is followed cell to cell through the edges its segments share,
/// each vertex interpolated once, while the nodes around it are in the cache. The start and the
/// direction of each line are those of marching squares over every cell with its segments
/// joined in that order: a closed line starts at its first segment's first side, an open line
/// at whichever of its two ends comes first.
struct Tracer<'a> {
    grid: &'a Grid,
    levels: &'a [f64],
    /// The node coordinates along x and y, exactly as [`Grid::node`] computes them.
    xs: Vec<f64>,
    ys: Vec<f64>,
    /// The crossed blocks, block row by block row, left to right.
    blocks: Vec<CrossedBlock>,
    /// Each block's index in `blocks`, or `u32::MAX` where no level crosses it.
    block_at: Vec<u32>,
    blocks_x: usize,
    /// The crossed blocks of each level, in row-major order.
    per_level: Vec<Vec<u32>>,
    /// The node-row masks of every crossed block and level, as [`CrossedBlock::mask_at`]
    /// indexes them (those past the grid's last row are zero).
    masks: Vec<u32>,
}

impl<'a> Tracer<'a> {
    /// The crossed blocks of `grid` at `levels` (not empty) and their masks.
    fn new(grid: &'a Grid, levels: &'a [f64]) -> Self {
        const B: usize = Grid::BLOCK;
        let (blocks_x, blocks_y) = grid.blocks();
        // Neighbouring blocks mostly share bands, so walking from the last block's band is O(1).
        let walk = |mut band: usize, x: f64| {
            while band < levels.len() && levels[band] <= x {
                band += 1;
            }
            while band > 0 && levels[band - 1] > x {
                band -= 1;
            }
            band
        };
        let mut blocks: Vec<CrossedBlock> = Vec::new();
        let mut block_at = vec![u32::MAX; blocks_x * blocks_y];
        let mut per_level = vec![Vec::new(); levels.len()];
        let mut row_starts = Vec::with_capacity(blocks_y + 1);
        let (mut low_band, mut high_band) = (0, 0);
        let mut masks = 0;
        for bj in 0..blocks_y {
            row_starts.push(blocks.len());
            for bi in 0..blocks_x {
                let (lo, hi) = grid.block_range(bi, bj);
                low_band = walk(low_band, lo);
                high_band = walk(high_band, hi);
                if low_band < high_band {
                    let i0 = bi * B;
                    let index = blocks.len() as u32;
                    block_at[bj * blocks_x + bi] = index;
                    for list in &mut per_level[low_band..high_band] {
                        list.push(index);
                    }
                    blocks.push(CrossedBlock {
                        i0,
                        i1: (i0 + B).min(grid.nx - 1),
                        j0: bj * B,
                        first: low_band,
                        last: high_band,
                        masks,
                    });
                    masks += (B + 1) * (high_band - low_band);
                }
            }
        }
        row_starts.push(blocks.len());
        let mut tracer = Self {
            grid,
            levels,
            xs: (0..grid.nx).map(|i| grid.node(i, 0).x).collect(),
            ys: (0..grid.ny).map(|j| grid.node(0, j).y).collect(),
            blocks,
            block_at,
            blocks_x,
            per_level,
            // Rows past the grid's last stay zero.
            masks: vec![0; masks],
        };
        for (bj, w) in row_starts.windows(2).enumerate() {
            tracer.fill_masks(w[0]..w[1], bj * B, (bj * B + B).min(grid.ny - 1));
        }
        tracer
    }

    /// Fills the masks of the crossed blocks `range` of the block row of node rows `j0..=j1`.
    fn fill_masks(&mut self, range: std::ops::Range<usize>, j0: usize, j1: usize) {
        const B: usize = Grid::BLOCK;
        let nx = self.grid.nx;
        // Node row by node row, each row's blocks left to right, so that the grid is read in
        // address order (one stream, which the hardware prefetches) rather than one 8-kB-strided
        // column of rows per block.
        for (r, j) in (j0..=j1).enumerate() {
            let row = &self.grid.values[j * nx..(j + 1) * nx];
            for block in &self.blocks[range.clone()] {
                let nodes = &row[block.i0..=block.i1];
                for (k, &level) in self.levels[block.first..block.last].iter().enumerate() {
                    self.masks[block.masks + (B + 1) * k + r] =
                        match <&[f64; B + 1]>::try_from(nodes) {
                            Ok(nodes) => full_row_mask(nodes, level),
                            Err(_) => row_mask(nodes, level),
                        };
                }
            }
        }
    }

    /// The lines of level `k`, found block by block.
    fn level(&self, k: usize, visited: &mut Visited) -> Vec<Polyline> {
        const B: usize = Grid::BLOCK;
        let mut lines = Vec::new();
        for &b in &self.per_level[k] {
            let block = &self.blocks[b as usize];
            let base = block.mask_at(k, 0);
            let rows = (block.j0 + B).min(self.grid.ny - 1) - block.j0;
            let cells_mask = (1u32 << (block.i1 - block.i0)) - 1;
            // Cell n of a row is crossed unless its corners' bits agree: bottom n with bottom
            // n + 1, bottom n with top n, top n with top n + 1; the cells whose segments are all
            // taken are left out.
            let untaken = |r: usize, visited: &Visited| {
                let (lower, upper) = (self.masks[base + r], self.masks[base + r + 1]);
                let crossed = (lower ^ (lower >> 1)) | (lower ^ upper) | (upper ^ (upper >> 1));
                crossed & cells_mask & !(visited.first[base + r] & visited.second[base + r])
            };
            // Most blocks are wholly taken by the lines traced through them from earlier ones.
            if (0..rows).fold(0, |any, r| any | untaken(r, visited)) == 0 {
                continue;
            }
            for r in 0..rows {
                let mut crossings = untaken(r, visited);
                let j = block.j0 + r;
                while crossings != 0 {
                    let n = crossings.trailing_zeros();
                    crossings &= crossings - 1;
                    let i = block.i0 + n as usize;
                    let Some(cell) = self.cell_in(block, i, j, k) else {
                        continue;
                    };
                    for segment in 0..cell.count {
                        if !visited.is_set(&cell, segment) {
                            let at = ((i, j), block, cell, segment);
                            lines.push(self.trace(k, at, visited));
                        }
                    }
                }
            }
        }
        lines
    }

    /// The crossed block of cell `(i, j)`, or `None` outside the grid or where no level crosses.
    #[inline(always)]
    fn block_of(&self, i: usize, j: usize) -> Option<&CrossedBlock> {
        const B: usize = Grid::BLOCK;
        if i + 1 >= self.grid.nx || j + 1 >= self.grid.ny {
            return None;
        }
        let index = self.block_at[(j / B) * self.blocks_x + i / B];
        self.blocks.get(index as usize)
    }

    /// The segments of cell `(i, j)` of `block` at level `k`, or `None` where it has none (a
    /// level outside the block's range, an uncrossed cell, or a NaN corner).
    #[inline(always)]
    fn cell_in(&self, block: &CrossedBlock, i: usize, j: usize, k: usize) -> Option<CellSegments> {
        if k < block.first || k >= block.last {
            return None;
        }
        let at = block.mask_at(k, j - block.j0);
        let (lower, upper) = (self.masks[at], self.masks[at + 1]);
        let n = (i - block.i0) as u32;
        let bit = |mask: u32, at: u32| ((mask >> at) & 1) as u8;
        let case =
            bit(lower, n) | bit(lower, n + 1) << 1 | bit(upper, n + 1) << 2 | bit(upper, n) << 3;
        if case == 0 || case == 15 {
            return None;
        }
        // The corners are read for every crossed cell: a NaN corner means no segments, and
        // reading them here brings in the nodes that the vertices are interpolated from.
        let c = self.corners(i, j);
        if c.iter().any(|x| x.is_nan()) {
            return None;
        }
        let mut cell = CellSegments {
            at,
            bit: 1 << n,
            sides: [PAIRS[usize::from(case)], [0, 0]],
            count: 1,
        };
        if case == 5 || case == 10 {
            // Saddles (5: corners 0 and 2 high, 10: corners 1 and 3 high) are resolved by the
            // centre value, the mean of the corners.
            let centre_high = 0.25 * (c[0] + c[1] + c[2] + c[3]) >= self.levels[k];
            cell.sides = if (case == 5) == centre_high {
                [[BOTTOM, RIGHT], [LEFT, TOP]]
            } else {
                [[LEFT, BOTTOM], [RIGHT, TOP]]
            };
            cell.count = 2;
        }
        Some(cell)
    }

    /// The corner values of cell `(i, j)`: bottom-left, bottom-right, top-right, top-left.
    #[inline]
    fn corners(&self, i: usize, j: usize) -> [f64; 4] {
        let (v, nx) = (&self.grid.values, self.grid.nx);
        let (row, above) = (j * nx, (j + 1) * nx);
        [v[row + i], v[row + i + 1], v[above + i + 1], v[above + i]]
    }

    /// The cell across `side` of cell `(i, j)`, if the grid has one.
    #[inline]
    fn across(&self, (i, j): (usize, usize), side: u8) -> Option<(usize, usize)> {
        match side {
            BOTTOM => Some((i, j.checked_sub(1)?)),
            RIGHT => Some((i + 1, j)),
            TOP => Some((i, j + 1)),
            _ => Some((i.checked_sub(1)?, j)),
        }
    }

    /// Where level `k` crosses `side` of cell `(i, j)`: linear interpolation from the edge's
    /// lower node, exactly as [`Grid::node`] and [`Grid::value`] give the nodes.
    #[inline(always)]
    fn vertex(&self, k: usize, (i, j): (usize, usize), side: u8) -> DVec2 {
        let ((ia, ja), (ib, jb)) = match side {
            BOTTOM => ((i, j), (i + 1, j)),
            RIGHT => ((i + 1, j), (i + 1, j + 1)),
            TOP => ((i, j + 1), (i + 1, j + 1)),
            _ => ((i, j), (i, j + 1)),
        };
        let (va, vb) = (self.grid.value(ia, ja), self.grid.value(ib, jb));
        let t = ((self.levels[k] - va) / (vb - va)).clamp(0.0, 1.0);
        let (a, b) = (
            DVec2::new(self.xs[ia], self.ys[ja]),
            DVec2::new(self.xs[ib], self.ys[jb]),
        );
        a.lerp(b, t)
    }

    /// Follows the line through from `side` of segment `segment` of `cell` at `(i, j)`, pushing
    /// the vertex of each further edge onto `out` and marking each segment taken. Returns where
    /// it ends open, or `None` if it came back to a segment already taken (the line is closed).
    fn follow(
        &self,
        k: usize,
        (mut ij, mut block, mut cell, mut segment): Position<'_>,
        mut side: u8,
        visited: &mut Visited,
        out: &mut Vec<DVec2>,
        first: &mut LoopStart,
    ) -> Option<EndKey> {
        const B: usize = Grid::BLOCK;
        loop {
            let next = self.across(ij, side).and_then(|(i, j)| {
                // A line crosses about a block's width of cells in each block: the block it is in
                // is mostly the next cell's too.
                let inside = i >= block.i0 && i < block.i1 && j >= block.j0 && j < block.j0 + B;
                let next_block = if inside && j + 1 < self.grid.ny {
                    block
                } else {
                    self.block_of(i, j)?
                };
                let next_cell = self.cell_in(next_block, i, j, k)?;
                Some((
                    (i, j),
                    next_block,
                    next_cell,
                    next_cell.with_side(opposite(side))?,
                ))
            });
            let Some((next, next_block, next_cell, (next_segment, entry))) = next else {
                let end = usize::from(cell.sides[segment][1] == side);
                return Some((ij.1, ij.0, segment, end));
            };
            if visited.is_set(&next_cell, next_segment) {
                return None;
            }
            visited.set(&next_cell, next_segment);
            (ij, block, cell, segment) = (next, next_block, next_cell, next_segment);
            side = cell.sides[segment][1 - entry];
            // The segment joins the last vertex (its side `entry`) and the one pushed now.
            let key = (ij.1, ij.0, segment);
            if key < first.key {
                *first = LoopStart {
                    key,
                    vertex: out.len() - 1,
                    forward: entry == 0,
                };
            }
            out.push(self.vertex(k, ij, side));
        }
    }

    /// The line through segment `segment` of `cell` at `(i, j)`, not yet taken.
    fn trace(&self, k: usize, at: Position<'_>, visited: &mut Visited) -> Polyline {
        let (ij, _, cell, segment) = at;
        visited.set(&cell, segment);
        let [first, second] = cell.sides[segment];
        let mut points = Vec::with_capacity(64);
        points.push(self.vertex(k, ij, first));
        points.push(self.vertex(k, ij, second));
        let mut start = LoopStart {
            key: (ij.1, ij.0, segment),
            vertex: 0,
            forward: true,
        };
        let Some(forward_end) = self.follow(k, at, second, visited, &mut points, &mut start) else {
            // Closed: back at the first vertex, which is not repeated. The line starts at the
            // first side of its first segment in row-major order, towards its second side.
            points.pop();
            // The first segment of a closed line is its bottom-left cell's, joining its right
            // side to its top (PAIRS and the saddles order them so). The scan meets a closed
            // line first at the bottom-left cell of its part in the first block it reaches,
            // which the trace leaves through the top and comes back to from the right: the
            // trace runs clockwise, and reaches the first segment from the right, through its
            // first side.
            debug_assert!(
                start.forward,
                "a closed line reaches its first segment backwards"
            );
            points.rotate_left(start.vertex);
            return Polyline {
                points,
                closed: true,
            };
        };
        // Open: follow the other way too, then start at the end that comes first.
        let mut backward = Vec::new();
        let backward_end = self
            .follow(k, at, first, visited, &mut backward, &mut start)
            .unwrap_or(forward_end);
        if !backward.is_empty() {
            backward.reverse();
            backward.append(&mut points);
            points = backward;
        }
        if forward_end < backward_end {
            points.reverse();
        }
        Polyline {
            points,
            closed: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::Field;
    use crate::scene::{Region, Scene};

    // The reference's edge numbering and joining: plain marching squares over every cell, with
    // its segments joined through the edges they share.

    /// Edge ids: `(j << 32) | slot`, where the horizontal edge `(i, j)` joins nodes `(i, j)` and
    /// `(i + 1, j)` and has the slot `(j mod 2) · nx + i`, and the vertical edge `(i, j)` joins nodes
    /// `(i, j)` and `(i, j + 1)` and has the slot `2 · nx + i`. The slot (the low 32 bits) picks one
    /// of three rows of `nx` entries, enough to pair segment ends that come in row-major cell order
    /// (see [`join_segments`]); with the row it makes the id unique (for fewer than 2³² rows and 2³⁰
    /// columns, far beyond any grid that fits in memory).
    #[derive(Clone, Copy)]
    struct EdgeIds {
        nx: usize,
    }

    impl EdgeIds {
        #[inline]
        fn horizontal(self, i: usize, j: usize) -> u64 {
            ((j as u64) << 32) | ((j & 1) * self.nx + i) as u64
        }

        #[inline]
        fn vertical(self, i: usize, j: usize) -> u64 {
            ((j as u64) << 32) | (2 * self.nx + i) as u64
        }

        /// The nodes `(i, j)` that `edge` joins, lower index first.
        #[inline]
        fn ends(self, edge: u64) -> ((usize, usize), (usize, usize)) {
            let j = (edge >> 32) as usize;
            let slot = Self::slot(edge);
            // Branch-free: horizontal and vertical edges alternate unpredictably along a line.
            let vertical = slot >= 2 * self.nx;
            let i = slot
                - if vertical {
                    2 * self.nx
                } else {
                    (j & 1) * self.nx
                };
            let (di, dj) = if vertical { (0, 1) } else { (1, 0) };
            ((i, j), (i + di, j + dj))
        }

        /// The slot of `edge`, in `0..3 · nx`.
        #[inline]
        fn slot(edge: u64) -> usize {
            (edge & u64::from(u32::MAX)) as usize
        }
    }

    /// The segments of one level, in row-major cell order: the edges each joins.
    type Segments = Vec<[u64; 2]>;

    /// Joins each level's segments into polylines, sorted by their first vertex. `point(edge,
    /// level)` is the vertex on an edge; `slot_of` maps an edge to its entry in `slots` (see
    /// [`join_segments`]).
    fn assemble(
        levels: &[f64],
        segments: Vec<Segments>,
        point: impl Fn(u64, f64) -> DVec2,
        slot_of: impl Fn(u64) -> usize + Copy,
        slots: &mut [u32],
    ) -> Vec<Isoline> {
        levels
            .iter()
            .zip(segments)
            .map(|(&level, segs)| {
                let mut polylines = join_segments(&segs, slot_of, slots, |edge| point(edge, level));
                polylines.sort_by(|a, b| {
                    let (pa, pb) = (a.points[0], b.points[0]);
                    pa.x.total_cmp(&pb.x).then(pa.y.total_cmp(&pb.y))
                });
                Isoline { level, polylines }
            })
            .collect()
    }

    /// Joins segments (pairs of edge ids, in row-major cell order) into polylines; `point(edge)` is
    /// the vertex on an edge. Each edge is shared by at most two segments. `slots[slot_of(edge)]`
    /// holds the first segment end seen on an edge until its partner arrives; it must hold
    /// `u32::MAX` everywhere on entry and is restored so on return. Edges may share a slot if, in
    /// that order, no other edge's end comes between the two ends of one edge (a slot is only
    /// trusted when its end lies on the same edge).
    fn join_segments(
        segments: &[[u64; 2]],
        slot_of: impl Fn(u64) -> usize,
        slots: &mut [u32],
        point: impl Fn(u64) -> DVec2,
    ) -> Vec<Polyline> {
        // End `2s + k` is end `k` of segment `s`.
        let edge_of = |end: u32| segments[(end / 2) as usize][(end % 2) as usize];
        // partner[end] = the end of another segment on the same edge.
        let mut partner = vec![u32::MAX; 2 * segments.len()];
        // Whether an end finds its partner waiting is close to a coin toss, so this is branch-free:
        // a miss writes only what a later hit overwrites.
        for (s, edges) in segments.iter().enumerate() {
            for (k, &edge) in edges.iter().enumerate() {
                let end = (2 * s + k) as u32;
                let slot = &mut slots[slot_of(edge)];
                let waiting = *slot;
                // With no end waiting, probe this segment's other end, which lies on another edge.
                let probe = if waiting == u32::MAX {
                    end ^ 1
                } else {
                    waiting
                };
                let hit = edge_of(probe) == edge;
                partner[end as usize] = if hit { waiting } else { u32::MAX };
                partner[if hit { waiting } else { end } as usize] =
                    if hit { end } else { u32::MAX };
                *slot = if hit { u32::MAX } else { end };
            }
        }
        let mut used = vec![false; segments.len()];
        let mut polylines = Vec::new();
        let mut walk = |start_end: u32, used: &mut Vec<bool>| {
            let mut points = vec![point(edge_of(start_end))];
            let mut end = start_end;
            let closed = loop {
                let segment = (end / 2) as usize;
                used[segment] = true;
                let other = end ^ 1;
                let next = partner[other as usize];
                if next == u32::MAX {
                    points.push(point(edge_of(other)));
                    break false;
                }
                if used[(next / 2) as usize] {
                    // Back at the start: a closed loop, whose first vertex is not repeated.
                    break true;
                }
                points.push(point(edge_of(other)));
                end = next;
            };
            polylines.push(Polyline { points, closed });
        };
        // Open chains first, from an end on the domain edge (no partner). The ends without partner
        // are the ones still in a slot (or overwritten there), so clearing their slots restores the
        // table.
        for end in 0..2 * segments.len() as u32 {
            if partner[end as usize] == u32::MAX {
                slots[slot_of(edge_of(end))] = u32::MAX;
                if !used[(end / 2) as usize] {
                    walk(end, &mut used);
                }
            }
        }
        for s in 0..segments.len() {
            if !used[s] {
                walk(2 * s as u32, &mut used);
            }
        }
        polylines
    }

    fn bowl_grid(n: usize, region: Region) -> Grid {
        let scene =
            Scene::from_json(r#"{"goal": {"position": [0, 0], "sigma": 2}}"#).expect("valid");
        Grid::sample(&Field::new(&scene).expect("valid"), region, n, n)
    }

    #[test]
    fn circle_inside_domain_is_one_closed_loop() {
        let grid = bowl_grid(
            81,
            Region {
                min: DVec2::splat(-1.0),
                max: DVec2::splat(1.0),
            },
        );
        // U = r², so the level 0.25 is the circle r = 0.5.
        let lines = isolines(&grid, &[0.25]);
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].polylines.len(), 1);
        let line = &lines[0].polylines[0];
        assert!(line.closed);
        for p in &line.points {
            assert!((p.length() - 0.5).abs() < 2e-3, "point {p} off the circle");
        }
    }

    #[test]
    fn circle_cut_by_the_edge_stays_open_without_border_segments() {
        let region = Region {
            min: DVec2::new(0.0, -1.0),
            max: DVec2::new(1.0, 1.0),
        };
        let grid = bowl_grid(61, region);
        let lines = isolines(&grid, &[0.25]);
        assert_eq!(lines[0].polylines.len(), 1);
        let line = &lines[0].polylines[0];
        assert!(!line.closed);
        // Both ends lie on x = 0; no interior vertex lies on the border.
        assert!(
            line.points[0].x.abs() < 1e-12 && line.points.last().expect("ends").x.abs() < 1e-12
        );
        for p in &line.points[1..line.points.len() - 1] {
            assert!(p.x > 1e-9, "interior vertex {p} on the border");
        }
    }

    #[test]
    fn saddle_cells_follow_the_centre_value() {
        // A single cell with corners 1, 0, 1, 0 (case 5) and centre 0.5.
        let grid = Grid::from_values(
            Region {
                min: DVec2::ZERO,
                max: DVec2::ONE,
            },
            2,
            2,
            vec![1.0, 0.0, 0.0, 1.0],
        )
        .expect("2 × 2 values");
        // values: (0,0)=1, (1,0)=0, (0,1)=0, (1,1)=1.
        let below = isolines(&grid, &[0.4]); // centre 0.5 is high: high corners joined.
        let above = isolines(&grid, &[0.6]); // centre low: high corners isolated.
        assert_eq!(below[0].polylines.len(), 2);
        assert_eq!(above[0].polylines.len(), 2);
        let cuts_corner = |line: &Polyline, corner: DVec2| {
            line.points.iter().all(|p| p.distance(corner) < 0.5 + 1e-9)
        };
        // Level 0.4, centre high: low corners (1,0) and (0,1) are cut off.
        assert!(
            below[0]
                .polylines
                .iter()
                .any(|l| cuts_corner(l, DVec2::new(1.0, 0.0)))
        );
        // Level 0.6, centre low: high corners (0,0) and (1,1) are cut off.
        assert!(
            above[0]
                .polylines
                .iter()
                .any(|l| cuts_corner(l, DVec2::ZERO))
        );
    }

    #[test]
    fn levels_are_sorted_unique_and_inside_the_range() {
        let grid = bowl_grid(
            41,
            Region {
                min: DVec2::splat(-1.0),
                max: DVec2::splat(1.0),
            },
        );
        for spacing in [
            LevelSpacing::Linear,
            LevelSpacing::Quantile,
            LevelSpacing::Log,
        ] {
            let levels = isoline_levels(&grid, 24, spacing);
            assert!(levels.len() >= 20, "{spacing:?}: {}", levels.len());
            assert!(levels.windows(2).all(|w| w[0] < w[1]));
            let (lo, hi) = grid.range();
            assert!(levels.iter().all(|l| *l > lo && *l < hi));
        }
    }

    /// Plain marching squares over every cell and every level, joined with one slot per edge and
    /// with vertices from [`Grid::node`] and [`Grid::value`]: what the block pass must reproduce.
    fn reference(grid: &Grid, levels: &[f64]) -> Vec<Isoline> {
        let levels = clean_levels(levels);
        let (nx, ny) = (grid.nx, grid.ny);
        let ids = EdgeIds { nx };
        let mut segments: Vec<Segments> = vec![Vec::new(); levels.len()];
        for j in 0..ny - 1 {
            for i in 0..nx - 1 {
                let c = [
                    grid.value(i, j),
                    grid.value(i + 1, j),
                    grid.value(i + 1, j + 1),
                    grid.value(i, j + 1),
                ];
                if c.iter().any(|v| v.is_nan()) {
                    continue;
                }
                let [b, r, t, l] = [
                    ids.horizontal(i, j),
                    ids.vertical(i + 1, j),
                    ids.horizontal(i, j + 1),
                    ids.vertical(i, j),
                ];
                for (&level, out) in levels.iter().zip(&mut segments) {
                    let case = (0..4).fold(0, |case, k| case | (u8::from(c[k] >= level) << k));
                    match case {
                        1 | 14 => out.push([l, b]),
                        2 | 13 => out.push([b, r]),
                        3 | 12 => out.push([l, r]),
                        4 | 11 => out.push([r, t]),
                        6 | 9 => out.push([b, t]),
                        7 | 8 => out.push([l, t]),
                        5 | 10 => {
                            let centre_high = 0.25 * (c[0] + c[1] + c[2] + c[3]) >= level;
                            if (case == 5) == centre_high {
                                out.push([b, r]);
                                out.push([l, t]);
                            } else {
                                out.push([l, b]);
                                out.push([r, t]);
                            }
                        }
                        _ => {}
                    }
                }
            }
        }
        let unique = |edge: u64| (edge >> 32) as usize * 3 * nx + EdgeIds::slot(edge);
        let mut slots = vec![u32::MAX; 3 * nx * ny];
        let point = |edge: u64, level: f64| {
            let ((i, j), (k, l)) = ids.ends(edge);
            let (va, vb) = (grid.value(i, j), grid.value(k, l));
            let t = ((level - va) / (vb - va)).clamp(0.0, 1.0);
            grid.node(i, j).lerp(grid.node(k, l), t)
        };
        assemble(&levels, segments, point, unique, &mut slots)
    }

    /// Levels for `grid`: each spacing, some node values exactly, and some values that are no
    /// level at all (outside the range, repeated, not finite).
    fn test_levels(grid: &Grid) -> Vec<Vec<f64>> {
        let mut sets: Vec<Vec<f64>> = [
            LevelSpacing::Linear,
            LevelSpacing::Quantile,
            LevelSpacing::Log,
        ]
        .into_iter()
        .map(|spacing| isoline_levels(grid, 24, spacing))
        .collect();
        let step = (grid.values.len() / 7).max(1);
        let exact: Vec<f64> = grid.values.iter().step_by(step).copied().collect();
        let (lo, hi) = grid.range();
        let mut mixed = exact.clone();
        mixed.extend([lo, hi, lo - 1.0, hi + 1.0, f64::NAN, f64::INFINITY]);
        mixed.extend(exact.iter().take(2));
        sets.push(exact);
        sets.push(mixed);
        sets
    }

    fn assert_matches_reference(grid: &Grid, what: &str) {
        for levels in test_levels(grid) {
            let fast = isolines(grid, &levels);
            assert_eq!(fast, reference(grid, &levels), "{what}, levels {levels:?}");
        }
    }

    #[test]
    fn block_pass_equals_every_cell_marching_squares_on_the_presets() {
        // One node short of, exactly at and one past a multiple of the block, blocks that are
        // whole and cut, and grids smaller than one block.
        let sizes = [
            (2, 2),
            (3, 2),
            (5, 4),
            (Grid::BLOCK, Grid::BLOCK + 1),
            (Grid::BLOCK + 1, Grid::BLOCK + 2),
            (2 * Grid::BLOCK + 1, 3 * Grid::BLOCK),
            (100, 37),
            (129, 65),
        ];
        for preset in crate::presets::PRESETS {
            let scene = preset.scene().expect("valid preset");
            let field = Field::new(&scene).expect("valid field");
            for &(nx, ny) in &sizes {
                let grid = Grid::sample(&field, scene.default_region(), nx, ny);
                assert_matches_reference(&grid, &format!("{} at {nx} × {ny}", preset.name));
            }
        }
    }

    #[test]
    fn block_pass_equals_every_cell_marching_squares_on_plateaus_and_saddles() {
        // Small integers: many nodes exactly on the levels, flat runs and saddle cells.
        let region = Region {
            min: DVec2::ZERO,
            max: DVec2::new(3.0, 2.0),
        };
        for (nx, ny) in [(2, 2), (7, 5), (Grid::BLOCK + 1, Grid::BLOCK + 1), (41, 23)] {
            let values = (0..nx * ny)
                .map(|k| ((k % nx) * 7 + (k / nx) * 3 + (k % nx) * (k / nx)) as f64 % 5.0)
                .collect();
            let grid = Grid::from_values(region, nx, ny, values).expect("dimensions");
            assert_matches_reference(&grid, &format!("plateaus at {nx} × {ny}"));
            let half = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0];
            assert_eq!(isolines(&grid, &half), reference(&grid, &half));
        }
    }

    #[test]
    fn block_pass_equals_every_cell_marching_squares_on_random_grids() {
        // Rough random values make many small closed lines, saddles and lines that wander from
        // block to block, traced from wherever the scan meets them first; smoothed ones make
        // long lines. A deterministic generator (SplitMix64) keeps the test reproducible.
        let mut state = 0x9E37_79B9_7F4A_7C15_u64;
        let mut next = move || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) as f64 / u64::MAX as f64
        };
        let region = Region {
            min: DVec2::ZERO,
            max: DVec2::ONE,
        };
        for round in 0..120 {
            let nx = 2 + (next() * 60.0) as usize;
            let ny = 2 + (next() * 60.0) as usize;
            let mut values: Vec<f64> = (0..nx * ny).map(|_| next()).collect();
            if round % 2 == 1 {
                // One pass of a box filter: smoother, longer lines.
                let raw = values.clone();
                for j in 0..ny {
                    for i in 0..nx {
                        let (mut sum, mut count) = (0.0, 0.0);
                        for (di, dj) in [(0, 0), (1, 0), (0, 1)] {
                            if let Some(v) = raw.get((j + dj) * nx + i + di)
                                && i + di < nx
                            {
                                sum += v;
                                count += 1.0;
                            }
                        }
                        values[j * nx + i] = sum / count;
                    }
                }
            }
            if round % 5 == 0 {
                values[nx * ny / 2] = f64::NAN;
            }
            let grid = Grid::from_values(region, nx, ny, values).expect("dimensions");
            let levels: Vec<f64> = (1..8).map(|k| f64::from(k) / 8.0).collect();
            assert_eq!(
                isolines(&grid, &levels),
                reference(&grid, &levels),
                "round {round}: {nx} × {ny}"
            );
        }
    }

    #[test]
    fn cells_with_a_nan_corner_have_no_segments() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let sampled = Grid::sample(&field, scene.default_region(), 70, 50);
        let mut values = sampled.values.clone();
        for k in (0..values.len()).step_by(37) {
            values[k] = f64::NAN;
        }
        // A whole block of NaN too.
        for j in 20..40 {
            values[j * 70..j * 70 + 20].fill(f64::NAN);
        }
        let grid = Grid::from_values(sampled.region, 70, 50, values).expect("dimensions");
        assert_matches_reference(&grid, "with NaN");
        let lines = isolines(&grid, &isoline_levels(&grid, 12, LevelSpacing::Linear));
        let points = lines
            .iter()
            .flat_map(|l| &l.polylines)
            .flat_map(|p| &p.points);
        assert!(points.clone().count() > 0);
        assert!(points.clone().all(|p| p.is_finite()));
    }
}
