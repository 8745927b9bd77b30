//! U_t sampled on a regular grid over a region.

use glam::DVec2;

use crate::field::Field;
use crate::scene::Region;

/// U_t sampled at `nx × ny` nodes spanning `region`, corners included. Row-major, row 0 at
/// `region.min.y` (world y up).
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
}

impl Grid {
    /// Samples U_t on `nx × ny` nodes (each clamped to at least 2).
    ///
    /// Every Gaussian factorises on a grid, e^{−γ/2 (dx² + dy²)} = e^{−γ/2 dx²} e^{−γ/2 dy²}, so the
    /// exponentials are computed once per column and once per row and each node costs only a few
    /// multiply-adds per term. The result equals [`Field::value`] to rounding.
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
        let mut values = Vec::with_capacity(nx * ny);
        for &y in &ys {
            let gy = half_sigma * (y - goal.y).powi(2);
            values.extend(gx.iter().map(|g| g + gy));
        }
        let mut column = vec![0.0; nx];
        for gaussian in field.gaussians() {
            let half_gamma = 0.5 * gaussian.gamma;
            for (c, &x) in column.iter_mut().zip(&xs) {
                *c = gaussian.amplitude * (-half_gamma * (x - gaussian.center.x).powi(2)).exp();
            }
            for (row, &y) in values.chunks_exact_mut(nx).zip(&ys) {
                let ey = (-half_gamma * (y - gaussian.center.y).powi(2)).exp();
                if ey == 0.0 {
                    continue;
                }
                for (v, c) in row.iter_mut().zip(&column) {
                    *v += c * ey;
                }
            }
        }
        Self {
            region,
            nx,
            ny,
            values,
        }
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

    /// The smallest and largest sampled values.
    pub fn range(&self) -> (f64, f64) {
        self.values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            })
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
        let scene = Scene::paper_default();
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
