//! Critical points on a crease of a polygon's field. Where two edges of a polygon are equally
//! near (the bisector of a concave corner, the midline between two facing edges), the distance d
//! to the polygon, and with it U_o = β e^{−γ d²/2}, has a kink: there U_t = max(U_A, U_B) of the
//! two smooth fields that measure the distance to edge A alone or to edge B alone. ∇U_t jumps
//! across the crease and never vanishes on it, so the solve of ∇U = 0 cannot find the minimum a
//! robot stops at there, though ∇U winds around its cell.
//!
//! Such a point is where 0 lies between the two one-sided gradients, (1 − λ) ∇U_A + λ ∇U_B = 0
//! with U_A = U_B and 0 < λ < 1: Newton's method in (x, y, λ), started in each cell around which
//! ∇U winds and where no smooth point was found. Across the crease U_t is a V, each side rising
//! away from it (the larger of the two fields, each larger on its own side). Along it the
//! curvature of (1 − λ) ∇²U_A + λ ∇²U_B on the crease's tangent decides: positive, a minimum of
//! U_t (index +1); negative, a saddle (index −1), so that Poincaré–Hopf holds with them counted.

use glam::DVec2;
use serde::Serialize;

use super::solver::Solver;
use super::{CriticalKind, CriticalPoint};
use crate::field::{Field, FieldSample};
use crate::shape::Shape;

/// How a critical point on a crease lies there.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Crease {
    /// The polygon obstacle, by index.
    pub obstacle: usize,
    /// Its two edges that are equally near, ascending (edge k runs from vertex k to k + 1).
    pub edges: [usize; 2],
    /// The curvature of U_t along the crease: positive at a minimum, negative at a saddle.
    pub curvature_along: f64,
    /// |∇U_A − ∇U_B|, the jump of ∇U_t across the crease: how sharp the V is.
    pub slope_jump: f64,
}

/// Newton steps before a start is given up.
const MAX_STEPS: usize = 60;

/// The critical points on creases near `candidates` (cells of side `cell` with a winding and no
/// smooth point among `smooth`), in the order found, without duplicates. Stops early, with what
/// it has, when the work budget runs out.
pub(super) fn crease_points(
    field: &Field,
    solver: &Solver,
    candidates: &[DVec2],
    smooth: &[CriticalPoint],
    cell: f64,
) -> Vec<CriticalPoint> {
    let mut found: Vec<CriticalPoint> = Vec::new();
    let near = |p: DVec2, points: &[CriticalPoint], distance: f64| {
        points.iter().any(|q| q.position.distance(p) <= distance)
    };
    for &start in candidates {
        if solver.work.exhausted() {
            break;
        }
        if near(start, smooth, cell) {
            continue;
        }
        for (index, term) in field.obstacles().iter().enumerate() {
            let Shape::Polygon(vertices) = &term.shape else {
                continue;
            };
            let Some(edges) = facing_edges(vertices, start, cell) else {
                continue;
            };
            if let Some(point) = solve(field, solver, index, vertices, edges, start, cell)
                && !near(point.position, smooth, solver.merge_distance)
                && !near(point.position, &found, solver.merge_distance)
            {
                found.push(point);
            }
        }
    }
    found
}

/// The polygon's edge nearest `p` and the nearest other edge whose nearest point is elsewhere
/// and no more than `slack` farther: the two sides of a crease within `slack` of `p`. `None`
/// inside the polygon or with no such pair.
fn facing_edges(vertices: &[DVec2], p: DVec2, slack: f64) -> Option<[usize; 2]> {
    let n = vertices.len();
    let nearest = |k: usize| {
        let (a, b) = (vertices[k], vertices[(k + 1) % n]);
        let ab = b - a;
        let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
        a + t * ab
    };
    let feet: Vec<DVec2> = (0..n).map(nearest).collect();
    let first = (0..n).min_by(|&i, &j| p.distance(feet[i]).total_cmp(&p.distance(feet[j])))?;
    let d_first = p.distance(feet[first]);
    if d_first == 0.0 || Shape::Polygon(vertices.to_vec()).distance(p) == 0.0 {
        return None;
    }
    let second = (0..n)
        .filter(|&k| k != first && feet[k].distance(feet[first]) > 1e-9 * slack)
        .min_by(|&i, &j| p.distance(feet[i]).total_cmp(&p.distance(feet[j])))?;
    (p.distance(feet[second]) - d_first <= slack).then_some([first, second])
}

/// Newton's method on the crease of `edges` of polygon obstacle `index` from `start`, steps at
/// most `cell` long; the point, classified, when it converges to one that is a crease point
/// (0 < λ < 1, the two edges the nearest there, inside the region).
fn solve(
    field: &Field,
    solver: &Solver,
    index: usize,
    vertices: &[DVec2],
    edges: [usize; 2],
    start: DVec2,
    cell: f64,
) -> Option<CriticalPoint> {
    let n = vertices.len();
    let side = |k: usize| Shape::Wall([vertices[k], vertices[(k + 1) % n]]);
    let (side_a, side_b) = (side(edges[0]), side(edges[1]));
    let sample = |p: DVec2, core: &Shape| -> FieldSample {
        let mut terms = 0;
        let sample = field.sample_with_core_counting(p, index, core, &mut terms);
        solver.work.spend(terms);
        sample
    };
    let (mut p, mut lambda) = (start, 0.5);
    for _ in 0..MAX_STEPS {
        if solver.work.exhausted() {
            return None;
        }
        let (a, b) = (sample(p, &side_a), sample(p, &side_b));
        let residual = (1.0 - lambda) * a.gradient + lambda * b.gradient;
        let gap = a.value - b.value;
        let scale = a.gradient.length() + b.gradient.length();
        if residual.length() <= 1e-10 * scale && gap.abs() <= 1e-13 * (a.value.abs() + 1.0) {
            return classify(field, solver, index, edges, p, Balance { lambda, a, b });
        }
        // [[H, ∇U_B − ∇U_A], [(∇U_A − ∇U_B)ᵀ, 0]] (dp, dλ) = −(residual, gap).
        let h = a.hessian.scaled(1.0 - lambda) + b.hessian.scaled(lambda);
        let jump = a.gradient - b.gradient;
        let (dp, dlambda) = solve_bordered(h, jump, -residual, -gap)?;
        let step = dp.length();
        let dp = if step > cell { dp * (cell / step) } else { dp };
        p += dp;
        lambda += dlambda;
        if !p.is_finite() || !lambda.is_finite() {
            return None;
        }
    }
    None
}

/// Solves [[h, −w], [wᵀ, 0]] (x, μ) = (r, s) by Cramer's rule; `None` when it is singular.
fn solve_bordered(h: crate::field::Hessian, w: DVec2, r: DVec2, s: f64) -> Option<(DVec2, f64)> {
    // The 3×3 matrix by rows: (h.xx, h.xy, −w.x), (h.xy, h.yy, −w.y), (w.x, w.y, 0).
    let m = [[h.xx, h.xy, -w.x], [h.xy, h.yy, -w.y], [w.x, w.y, 0.0]];
    let rhs = [r.x, r.y, s];
    let det3 = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let det = det3(m);
    let size = m.iter().flatten().map(|v| v.abs()).fold(0.0, f64::max);
    // NaN fails too.
    if det.abs().partial_cmp(&(1e-14 * size * size * size)) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let column = |c: usize| {
        let mut replaced = m;
        for (row, value) in replaced.iter_mut().zip(rhs) {
            row[c] = value;
        }
        det3(replaced) / det
    };
    Some((DVec2::new(column(0), column(1)), column(2)))
}

/// The two sides' fields at a solution and the weight λ that balances their gradients.
struct Balance {
    lambda: f64,
    a: FieldSample,
    b: FieldSample,
}

/// The crease point at `p` if it is one, with its kind from the curvature along the crease.
fn classify(
    field: &Field,
    solver: &Solver,
    index: usize,
    edges: [usize; 2],
    p: DVec2,
    balance: Balance,
) -> Option<CriticalPoint> {
    let Balance { lambda, a, b } = balance;
    let jump = a.gradient - b.gradient;
    let term = &field.obstacles()[index];
    let Shape::Polygon(vertices) = &term.shape else {
        return None;
    };
    let n = vertices.len();
    let edge_distance = |k: usize| Shape::Wall([vertices[k], vertices[(k + 1) % n]]).distance(p);
    // The two edges must be the polygon's nearest there, with different nearest points (a
    // shared vertex is no crease), and the fields must differ (the term reaches p).
    let nearest = term.shape.distance(p);
    let tolerance = solver.merge_distance;
    let on_crease = lambda > 0.0
        && lambda < 1.0
        && solver.region().contains(p)
        && nearest > 0.0
        && edges
            .iter()
            .all(|&k| edge_distance(k) <= nearest + tolerance)
        && jump.length() > 1e-9 * (a.gradient.length() + b.gradient.length());
    if !on_crease {
        return None;
    }
    let tangent = jump.perp().normalize();
    let h = a.hessian.scaled(1.0 - lambda) + b.hessian.scaled(lambda);
    let curvature_along = tangent.dot(h.mul_vec(tangent));
    let kind = if curvature_along.abs() <= solver.curvature_tolerance {
        CriticalKind::Degenerate
    } else if curvature_along > 0.0 {
        CriticalKind::Minimum
    } else {
        CriticalKind::Saddle
    };
    Some(CriticalPoint {
        kind,
        position: p,
        potential: a.value,
        eigenvalues: None,
        crease: Some(Crease {
            obstacle: index,
            edges: [edges[0].min(edges[1]), edges[0].max(edges[1])],
            curvature_along,
            slope_jump: jump.length(),
        }),
    })
}
