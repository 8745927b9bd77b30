//! What the canvas draws of the field: the sampled grid with its isolines over the visible
//! region, and the streamlines over the analysis region. Both are keyed by the document
//! revision and their settings, never by a copy of the scene.

use apf_core::analysis::{self, Grid, Isoline, LevelSpacing, Streamline, StreamlineOptions};
use apf_core::scene::Region;

use super::SceneOutputs;

/// How finely the field is sampled and how many streamlines are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Detail {
    /// Grid cells along the larger side of the visible region.
    pub grid_cells: usize,
    /// Streamline seeds over the analysis region.
    pub streamline_seeds: usize,
}

impl Detail {
    /// At rest.
    pub const FULL: Self = Self {
        grid_cells: 260,
        streamline_seeds: 56,
    };
    /// While dragging: a quarter of the nodes, so that every frame stays cheap.
    pub const DRAFT: Self = Self {
        grid_cells: 130,
        streamline_seeds: 32,
    };
}

/// The most grid nodes along a side.
const MAX_NODES: usize = 1024;

/// The inputs of a [`GridOutputs`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridKey {
    /// The document revision, and the bits of the time shown ([`SceneOutputs::shown_time`]).
    pub revision: (u64, u64),
    /// The sampled region (the visible part of the world).
    pub region: Region,
    /// Nodes along x and y.
    pub nodes: [usize; 2],
    /// The number of isolines.
    pub isoline_count: usize,
    /// Their spacing.
    pub spacing: LevelSpacing,
    /// Whether the isolines are traced as polylines (the CPU path; the GPU draws them from
    /// the levels alone).
    pub traced: bool,
}

impl GridKey {
    /// The key of `region` sampled at `detail`.
    pub fn new(
        revision: (u64, u64),
        region: Region,
        detail: Detail,
        isoline_count: usize,
        spacing: LevelSpacing,
        traced: bool,
    ) -> Self {
        let size = region.size();
        let cell = size.max_element() / detail.grid_cells.max(8) as f64;
        let nodes = [
            ((size.x / cell).ceil() as usize + 1).clamp(2, MAX_NODES),
            ((size.y / cell).ceil() as usize + 1).clamp(2, MAX_NODES),
        ];
        Self {
            revision,
            region,
            nodes,
            isoline_count,
            spacing,
            traced,
        }
    }
}

/// The sampled field and its isolines.
#[derive(Clone, Debug)]
pub struct GridOutputs {
    /// What these were computed from.
    pub key: GridKey,
    /// A number that changes whenever the grid is resampled (for the heatmap's texture).
    pub generation: u64,
    /// U_t on the grid.
    pub grid: Grid,
    /// The isoline levels the core chose for this grid ([`analysis::isoline_levels`]).
    pub levels: Vec<f64>,
    /// The isolines at those levels, when [`GridKey::traced`] (else empty).
    pub isolines: Vec<Isoline>,
}

impl GridOutputs {
    /// Samples the field of `outputs` for `key`.
    pub fn new(outputs: &SceneOutputs, key: GridKey, generation: u64) -> Self {
        let grid = Grid::sample(&outputs.field, key.region, key.nodes[0], key.nodes[1]);
        let levels = analysis::isoline_levels(&grid, key.isoline_count, key.spacing);
        let isolines = if key.traced {
            analysis::isolines(&grid, &levels)
        } else {
            Vec::new()
        };
        Self {
            key,
            generation,
            grid,
            levels,
            isolines,
        }
    }
}

/// The streamlines and what they were computed from.
#[derive(Clone, Debug)]
pub struct StreamOutputs {
    /// The document revision, and the bits of the time shown.
    pub revision: (u64, u64),
    /// The seed count.
    pub seeds: usize,
    /// One streamline per seed.
    pub lines: Vec<Streamline>,
}

impl StreamOutputs {
    /// The streamlines of `outputs` from `seeds` seeds over its analysis region.
    pub fn new(outputs: &SceneOutputs, seeds: usize) -> Self {
        let region = outputs.report.region;
        let starts = analysis::streamline_seeds(region, seeds);
        let lines = analysis::streamlines(
            &outputs.field,
            region,
            &starts,
            StreamlineOptions::for_region(region),
        );
        Self {
            revision: (outputs.revision, outputs.shown_time.to_bits()),
            seeds,
            lines,
        }
    }
}
