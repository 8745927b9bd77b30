//! Isolines of a sampled grid by marching squares, joined into polylines.
//!
//! - Saddle cells are resolved with the cell's centre value (the mean of its corners).
//! - Segments are joined into polylines through the cell edges they share.
//! - A line cut by the domain edge stays open there; no segment is ever drawn along the border.
//!
//! Every level is handled in one pass over the cells: each node's band (how many levels lie below
//! it) is found once, and a cell visits only the levels between its corners' bands, so the cost
//! grows with the number of crossings rather than with cells × levels.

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
            sorted.sort_by(f64::total_cmp);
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
pub fn isolines(grid: &Grid, levels: &[f64]) -> Vec<Isoline> {
    let mut levels: Vec<f64> = levels.iter().copied().filter(|l| l.is_finite()).collect();
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    levels.truncate(usize::from(u16::MAX));
    let (nx, ny) = (grid.nx, grid.ny);
    let horizontal_edges = (nx - 1) * ny;
    let h_edge = |i: usize, j: usize| (j * (nx - 1) + i) as u32;
    let v_edge = |i: usize, j: usize| (horizontal_edges + j * nx + i) as u32;
    let mut segments: Vec<Vec<[u32; 2]>> = vec![Vec::new(); levels.len()];
    let v = &grid.values;
    // The band of each node: how many levels lie at or below its value. Neighbouring nodes mostly
    // share a band, so walking from the previous node's band costs O(1) with predictable branches.
    let mut bands: Vec<u16> = Vec::with_capacity(v.len());
    let mut band = 0usize;
    for &value in v {
        while band < levels.len() && levels[band] <= value {
            band += 1;
        }
        while band > 0 && levels[band - 1] > value {
            band -= 1;
        }
        bands.push(band as u16);
    }
    for j in 0..ny - 1 {
        let row = j * nx;
        let above = row + nx;
        let (lower, upper) = (&bands[row..row + nx], &bands[above..above + nx]);
        for i in 0..nx - 1 {
            let b = [lower[i], lower[i + 1], upper[i + 1], upper[i]];
            // Most cells lie inside one band: a branch-free test skips them.
            if (b[0] ^ b[1]) | (b[0] ^ b[2]) | (b[0] ^ b[3]) == 0 {
                continue;
            }
            let first = b[0].min(b[1]).min(b[2].min(b[3])) as usize;
            let last = b[0].max(b[1]).max(b[2].max(b[3])) as usize;
            let c = [v[row + i], v[row + i + 1], v[above + i + 1], v[above + i]];
            // Edges: bottom, right, top, left.
            let edges = [
                h_edge(i, j),
                v_edge(i + 1, j),
                h_edge(i, j + 1),
                v_edge(i, j),
            ];
            for (k, &level) in levels.iter().enumerate().take(last).skip(first) {
                let case = (c[0] >= level) as u8
                    | ((c[1] >= level) as u8) << 1
                    | ((c[2] >= level) as u8) << 2
                    | ((c[3] >= level) as u8) << 3;
                let out = &mut segments[k];
                let [b, r, t, l] = edges;
                match case {
                    1 | 14 => out.push([l, b]),
                    2 | 13 => out.push([b, r]),
                    3 | 12 => out.push([l, r]),
                    4 | 11 => out.push([r, t]),
                    6 | 9 => out.push([b, t]),
                    7 | 8 => out.push([l, t]),
                    5 | 10 => {
                        let centre_high = 0.25 * (c[0] + c[1] + c[2] + c[3]) >= level;
                        // Case 5: corners 0 and 2 high. Case 10: corners 1 and 3 high.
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
    let crossing = |edge: u32, level: f64| -> DVec2 {
        let edge = edge as usize;
        let (a, b) = if edge < horizontal_edges {
            let (i, j) = (edge % (nx - 1), edge / (nx - 1));
            ((i, j), (i + 1, j))
        } else {
            let e = edge - horizontal_edges;
            let (i, j) = (e % nx, e / nx);
            ((i, j), (i, j + 1))
        };
        let (va, vb) = (grid.value(a.0, a.1), grid.value(b.0, b.1));
        let t = ((level - va) / (vb - va)).clamp(0.0, 1.0);
        grid.node(a.0, a.1).lerp(grid.node(b.0, b.1), t)
    };
    let mut slots = vec![u32::MAX; horizontal_edges + nx * (ny - 1)];
    levels
        .iter()
        .zip(segments)
        .map(|(&level, segs)| {
            let mut polylines: Vec<Polyline> = join_segments(&segs, &mut slots)
                .into_iter()
                .map(|(edges, closed)| Polyline {
                    points: edges.into_iter().map(|e| crossing(e, level)).collect(),
                    closed,
                })
                .collect();
            polylines.sort_by(|a, b| {
                let (pa, pb) = (a.points[0], b.points[0]);
                pa.x.total_cmp(&pb.x).then(pa.y.total_cmp(&pb.y))
            });
            Isoline { level, polylines }
        })
        .collect()
}

/// Joins segments (pairs of edge ids) into chains of edge ids. Each edge is shared by at most two
/// segments. `slots` maps an edge id to the first segment end seen on it; it must hold `u32::MAX`
/// everywhere on entry and is restored so on return. Returns each chain with whether it closes.
fn join_segments(segments: &[[u32; 2]], slots: &mut [u32]) -> Vec<(Vec<u32>, bool)> {
    // partner[end] = the end of another segment on the same edge.
    let mut partner = vec![u32::MAX; 2 * segments.len()];
    for (s, edges) in segments.iter().enumerate() {
        for (k, &edge) in edges.iter().enumerate() {
            let end = (2 * s + k) as u32;
            let slot = &mut slots[edge as usize];
            if *slot == u32::MAX {
                *slot = end;
            } else {
                partner[end as usize] = *slot;
                partner[*slot as usize] = end;
            }
        }
    }
    for edges in segments {
        for &edge in edges {
            slots[edge as usize] = u32::MAX;
        }
    }
    let mut used = vec![false; segments.len()];
    let mut chains = Vec::new();
    let edge_of = |end: u32| segments[(end / 2) as usize][(end % 2) as usize];
    let walk = |start_end: u32, used: &mut Vec<bool>| -> (Vec<u32>, bool) {
        let mut chain = vec![edge_of(start_end)];
        let mut end = start_end;
        loop {
            let segment = (end / 2) as usize;
            used[segment] = true;
            let other = end ^ 1;
            chain.push(edge_of(other));
            let next = partner[other as usize];
            if next == u32::MAX {
                return (chain, false);
            }
            if used[(next / 2) as usize] {
                // Back at the start: a closed loop; drop the repeated first vertex.
                chain.pop();
                return (chain, true);
            }
            end = next;
        }
    };
    // Open chains first, from an end on the domain edge (no partner).
    for end in 0..2 * segments.len() as u32 {
        if !used[(end / 2) as usize] && partner[end as usize] == u32::MAX {
            chains.push(walk(end, &mut used));
        }
    }
    for s in 0..segments.len() {
        if !used[s] {
            chains.push(walk(2 * s as u32, &mut used));
        }
    }
    chains
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::Field;
    use crate::scene::{Region, Scene};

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
        let grid = Grid {
            region: Region {
                min: DVec2::ZERO,
                max: DVec2::ONE,
            },
            nx: 2,
            ny: 2,
            values: vec![1.0, 0.0, 0.0, 1.0],
        };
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
}
