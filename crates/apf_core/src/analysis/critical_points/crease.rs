//! Critical points on a crease of a polygon's field. Where two edges of a polygon are equally
//! near (the bisector of a concave corner, the midline between two facing edges), the distance d
//! to the polygon, and with it U_o = β e^{−γ d²/2}, has a kink: there U_t = max(U_A, U_B) of the
//! two smooth fields that measure the distance to edge A alone or to edge B alone. ∇U_t jumps
//! across the crease and never vanishes on it, so the solve of ∇U = 0 cannot find the minimum a
//! robot stops at there, though ∇U winds around its cell.
//!
//! Such a point is where 0 lies between the one-sided gradients: Σ λ_k ∇U_k = 0 with the U_k
//! equal, every λ_k > 0 and Σ λ_k = 1, solved by Newton's method in (x, y, λ) from each cell
//! around which ∇U winds and where no smooth point was found, for every pair and every triple
//! of the polygon's edges that are about equally near there.
//!
//! - On a crease of two edges U_t is a V across it, each side rising away from it (the larger
//!   of the two fields, each larger on its own side). Along it the curvature of
//!   (1 − λ) ∇²U_A + λ ∇²U_B on the crease's tangent decides: positive, a minimum of U_t
//!   (index +1); negative, a saddle (index −1), so that Poincaré–Hopf holds with them counted.
//! - Where three creases meet (three edges equally near, as where a U-shaped notch's corner
//!   bisectors join its midline) with 0 strictly inside the triangle of the three gradients,
//!   U_t rises in every direction: a minimum.

use glam::DVec2;
use serde::Serialize;

use super::solver::Solver;
use super::{CriticalKind, CriticalPoint};
use crate::field::{Field, FieldSample};
use crate::shape::Shape;

/// How a critical point on a crease lies there.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Crease {
    /// The polygon obstacle, by index.
    pub obstacle: usize,
    /// Its edges that are equally near there, ascending (edge k runs from vertex k to k + 1):
    /// two on a crease, three where creases meet.
    pub edges: Vec<usize>,
    /// The curvature of U_t along the crease: positive at a minimum, negative at a saddle;
    /// `None` where creases meet (there is no one direction along).
    pub curvature_along: Option<f64>,
    /// The largest jump of ∇U_t between two of the sides, |∇U_A − ∇U_B|: how sharp the kink is.
    pub slope_jump: f64,
}

/// Newton steps before a start is given up.
const MAX_STEPS: usize = 60;

/// The most edges about equally near a start that are tried (in pairs and triples).
const MAX_NEAR_EDGES: usize = 6;

/// Adds to `found` the critical points on creases near `start` (a cell of side `cell` with a
/// winding), unless a smooth point of `smooth` lies within the cell; without duplicates. One
/// unit of the search's work: it stops early when the work budget runs out.
pub(super) fn creases_near(
    field: &Field,
    solver: &Solver,
    start: DVec2,
    smooth: &[CriticalPoint],
    found: &mut Vec<CriticalPoint>,
    cell: f64,
) {
    let near = |p: DVec2, points: &[CriticalPoint], distance: f64| {
        points.iter().any(|q| q.position.distance(p) <= distance)
    };
    if near(start, smooth, cell) {
        return;
    }
    for (index, term) in field.obstacles().iter().enumerate() {
        // A polygon whose term the field leaves out there has no crease to find.
        let Shape::Polygon(vertices) = &term.shape else {
            continue;
        };
        if !field.obstacle_reaches(index, start) {
            continue;
        }
        let edges = near_edges(vertices, start, cell);
        for sides in pairs_and_triples(&edges) {
            if solver.work.exhausted() {
                return;
            }
            let problem = Problem {
                field,
                solver,
                index,
                vertices,
                sides: &sides,
            };
            if let Some(point) = problem.solve(start, cell)
                && !near(point.position, smooth, solver.merge_distance)
                && !near(point.position, found, solver.merge_distance)
            {
                found.push(point);
            }
        }
    }
}

/// The polygon's edges whose distance from `p` is within `slack` of the nearest one's, nearest
/// first, at most [`MAX_NEAR_EDGES`].
fn near_edges(vertices: &[DVec2], p: DVec2, slack: f64) -> Vec<usize> {
    let n = vertices.len();
    let mut by_distance: Vec<(f64, usize)> =
        (0..n).map(|k| (edge(vertices, k).distance(p), k)).collect();
    by_distance.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let nearest = by_distance.first().map_or(0.0, |d| d.0);
    by_distance
        .into_iter()
        .take_while(|(d, _)| *d - nearest <= slack)
        .take(MAX_NEAR_EDGES)
        .map(|(_, k)| k)
        .collect()
}

/// Every pair and every triple of `edges`, in order.
fn pairs_and_triples(edges: &[usize]) -> Vec<Vec<usize>> {
    let n = edges.len();
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            out.push(vec![edges[i], edges[j]]);
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                out.push(vec![edges[i], edges[j], edges[k]]);
            }
        }
    }
    out
}

/// Edge `k` of the polygon as a wall.
fn edge(vertices: &[DVec2], k: usize) -> Shape {
    Shape::Wall([vertices[k], vertices[(k + 1) % vertices.len()]])
}

/// The balance of one polygon's `sides` (two or three edges) in a field.
struct Problem<'a> {
    field: &'a Field,
    solver: &'a Solver<'a>,
    index: usize,
    vertices: &'a [DVec2],
    sides: &'a [usize],
}

impl Problem<'_> {
    /// U_t with the polygon measured to each side alone, at `p`.
    fn samples(&self, p: DVec2) -> Vec<FieldSample> {
        self.sides
            .iter()
            .map(|&k| {
                let mut terms = 0;
                let sample = self.field.sample_with_core_counting(
                    p,
                    self.index,
                    &edge(self.vertices, k),
                    &mut terms,
                );
                self.solver.work.spend(terms);
                sample
            })
            .collect()
    }

    /// Newton's method from `start`, steps at most `cell` long; the point, classified, when it
    /// converges to a balance of the sides that is a crease point there.
    fn solve(&self, start: DVec2, cell: f64) -> Option<CriticalPoint> {
        let k = self.sides.len();
        let (mut p, mut lambda) = (start, vec![1.0 / k as f64; k]);
        for _ in 0..MAX_STEPS {
            if self.solver.work.exhausted() {
                return None;
            }
            let s = self.samples(p);
            let residual: DVec2 = s.iter().zip(&lambda).map(|(s, l)| *l * s.gradient).sum();
            let scale: f64 = s.iter().map(|s| s.gradient.length()).sum();
            let gaps: Vec<f64> = s[1..].iter().map(|b| s[0].value - b.value).collect();
            let level = s[0].value.abs() + 1.0;
            if residual.length() <= 1e-10 * scale && gaps.iter().all(|g| g.abs() <= 1e-13 * level) {
                return self.classify(p, &lambda, &s);
            }
            // Unknowns (x, y, λ_1 … λ_{k−1}), λ_0 = 1 − the rest. Rows: Σ λ ∇U = 0 (two), then
            // U_0 − U_j = 0 for each j ≥ 1.
            let n = k + 1;
            let h = s
                .iter()
                .zip(&lambda)
                .fold(crate::field::Hessian::default(), |h, (s, l)| {
                    h + s.hessian.scaled(*l)
                });
            let mut m = vec![vec![0.0; n + 1]; n];
            m[0][0] = h.xx;
            m[0][1] = h.xy;
            m[1][0] = h.xy;
            m[1][1] = h.yy;
            for j in 1..k {
                let dg = s[j].gradient - s[0].gradient;
                m[0][1 + j] = dg.x;
                m[1][1 + j] = dg.y;
                let dv = s[0].gradient - s[j].gradient;
                m[1 + j][0] = dv.x;
                m[1 + j][1] = dv.y;
                m[1 + j][n] = -gaps[j - 1];
            }
            m[0][n] = -residual.x;
            m[1][n] = -residual.y;
            let mut step = solve_linear(m)?;
            // Damped as a whole: a step of p cut to a cell cuts the step of λ alike.
            let length = DVec2::new(step[0], step[1]).length();
            if length > cell {
                step.iter_mut().for_each(|x| *x *= cell / length);
            }
            p += DVec2::new(step[0], step[1]);
            for j in 1..k {
                lambda[j] += step[1 + j];
            }
            lambda[0] = 1.0 - lambda[1..].iter().sum::<f64>();
            if !p.is_finite() || lambda.iter().any(|l| !l.is_finite()) {
                return None;
            }
        }
        None
    }

    /// The crease point at `p` if it is one: every weight strictly between 0 and 1, the sides
    /// the polygon's nearest edges there with different nearest points (a shared vertex is no
    /// crease), the fields different (the term reaches p), inside the region. Its kind from the
    /// curvature along the crease, or a minimum where creases meet.
    fn classify(&self, p: DVec2, lambda: &[f64], s: &[FieldSample]) -> Option<CriticalPoint> {
        let term = &self.field.obstacles()[self.index];
        let nearest = term.shape.distance(p);
        let tolerance = self.solver.merge_distance;
        let feet: Vec<DVec2> = self
            .sides
            .iter()
            .map(|&k| p - edge(self.vertices, k).nearest(p).offset)
            .collect();
        let distinct_feet = feet
            .iter()
            .enumerate()
            .all(|(i, a)| feet[i + 1..].iter().all(|b| a.distance(*b) > tolerance));
        let scale: f64 = s.iter().map(|s| s.gradient.length()).sum();
        let slope_jump = s
            .iter()
            .enumerate()
            .flat_map(|(i, a)| {
                s[i + 1..]
                    .iter()
                    .map(move |b| (a.gradient - b.gradient).length())
            })
            .fold(0.0, f64::max);
        let on_crease = lambda.iter().all(|l| *l > 0.0 && *l < 1.0)
            && self.solver.region().contains(p)
            && nearest > 0.0
            && self
                .sides
                .iter()
                .all(|&k| edge(self.vertices, k).distance(p) <= nearest + tolerance)
            && distinct_feet
            && slope_jump > 1e-9 * scale;
        if !on_crease {
            return None;
        }
        let (kind, curvature_along) = if let [a, b] = s {
            let tangent = (a.gradient - b.gradient).perp().normalize();
            let h = a.hessian.scaled(lambda[0]) + b.hessian.scaled(lambda[1]);
            let curvature = tangent.dot(h.mul_vec(tangent));
            let kind = if curvature.abs() <= self.solver.curvature_tolerance {
                CriticalKind::Degenerate
            } else if curvature > 0.0 {
                CriticalKind::Minimum
            } else {
                CriticalKind::Saddle
            };
            (kind, Some(curvature))
        } else {
            (CriticalKind::Minimum, None)
        };
        let mut edges = self.sides.to_vec();
        edges.sort_unstable();
        Some(CriticalPoint {
            kind,
            position: p,
            potential: s[0].value,
            eigenvalues: None,
            crease: Some(Crease {
                obstacle: self.index,
                edges,
                curvature_along,
                slope_jump,
            }),
        })
    }
}

/// Solves the n × n system in the augmented matrix `m` (n rows of n + 1) by Gaussian
/// elimination with partial pivoting; `None` when it is singular.
fn solve_linear(mut m: Vec<Vec<f64>>) -> Option<Vec<f64>> {
    let n = m.len();
    let size = m
        .iter()
        .flat_map(|row| row[..n].iter())
        .map(|v| v.abs())
        .fold(0.0, f64::max);
    for col in 0..n {
        let pivot = (col..n).max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))?;
        // NaN fails too.
        if m[pivot][col].abs().partial_cmp(&(1e-14 * size)) != Some(std::cmp::Ordering::Greater) {
            return None;
        }
        m.swap(col, pivot);
        let (upper, lower) = m.split_at_mut(col + 1);
        let pivot_row = &upper[col];
        for row in lower.iter_mut() {
            let factor = row[col] / pivot_row[col];
            for (value, above) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *value -= factor * above;
            }
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let tail: f64 = (row + 1..n).map(|c| m[row][c] * x[c]).sum();
        x[row] = (m[row][n] - tail) / m[row][row];
    }
    Some(x)
}
