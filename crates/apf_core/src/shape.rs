//! The core of an obstacle: the point, segment or polygon its Gaussian measures distance to.
//!
//! The paper's obstacle is a disc, whose field is a Gaussian of the distance to its centre,
//! eq. (2). Its future work asks for other shapes; here a wall is a segment and a polygon a simple
//! polygon (convex or not), and the field of either is the same Gaussian of the distance d(x) to
//! that core (0 inside a polygon). The body used for collisions is the core grown by the
//! obstacle's radius.
//!
//! Every query costs O(vertices).

use glam::DVec2;

use crate::field::Hessian;

/// The core of an obstacle, in world coordinates.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A disc's centre x_o: the paper's obstacle, eq. (2).
    Disc(DVec2),
    /// A wall: the segment between its two ends.
    Wall([DVec2; 2]),
    /// A simple polygon (at least three vertices, in either orientation), filled.
    Polygon(Vec<DVec2>),
}

/// The nearest point of a core to a point p, and the curvature there of half the squared
/// distance, q(p) = d(p)²/2, whose gradient is `offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest {
    /// p − (the nearest point of the core): ∇q. Zero inside a polygon.
    pub offset: DVec2,
    /// ∇²q: the identity where the nearest point is a point of the core (the disc's centre, a
    /// wall's end, a polygon's vertex), n nᵀ where it lies inside an edge of normal n, and zero
    /// inside a polygon.
    pub curvature: Hessian,
}

/// Why a shape is not a valid core.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShapeProblem {
    /// A wall whose two ends coincide.
    ZeroLengthWall,
    /// A polygon with fewer than three vertices.
    TooFewVertices,
    /// A polygon with more than [`MAX_POLYGON_VERTICES`] vertices.
    TooManyVertices,
    /// A polygon with two equal consecutive vertices (a zero-length edge), at this index.
    RepeatedVertex(usize),
    /// A polygon whose edges `first` and `second` (edge k runs from vertex k to vertex k + 1)
    /// cross or overlap.
    SelfIntersecting {
        /// The lower edge index.
        first: usize,
        /// The higher edge index.
        second: usize,
    },
    /// A polygon that encloses no area.
    ZeroArea,
}

impl std::fmt::Display for ShapeProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::ZeroLengthWall => write!(f, "the two ends coincide (a wall of zero length)"),
            Self::TooFewVertices => write!(f, "a polygon needs at least 3 vertices"),
            Self::TooManyVertices => {
                write!(f, "a polygon has at most {MAX_POLYGON_VERTICES} vertices")
            }
            Self::RepeatedVertex(k) => write!(
                f,
                "vertices {k} and {} coincide (an edge of zero length)",
                k + 1
            ),
            Self::SelfIntersecting { first, second } => write!(
                f,
                "the polygon is self-intersecting: edges {first} and {second} cross \
                 (edge k runs from vertex k to vertex k + 1)"
            ),
            Self::ZeroArea => write!(f, "the polygon encloses no area"),
        }
    }
}

/// The most vertices a polygon may have.
pub const MAX_POLYGON_VERTICES: usize = 64;

impl Shape {
    /// A point that stands for the shape: the disc's centre, the wall's midpoint, the mean of the
    /// polygon's vertices. Dragging an obstacle moves its shape with this point.
    pub fn anchor(&self) -> DVec2 {
        match self {
            Self::Disc(center) => *center,
            Self::Wall([a, b]) => 0.5 * (*a + *b),
            Self::Polygon(vertices) => {
                vertices.iter().copied().sum::<DVec2>() / vertices.len().max(1) as f64
            }
        }
    }

    /// The shape moved by `delta`.
    pub fn translated(&self, delta: DVec2) -> Self {
        match self {
            Self::Disc(center) => Self::Disc(*center + delta),
            Self::Wall([a, b]) => Self::Wall([*a + delta, *b + delta]),
            Self::Polygon(vertices) => Self::Polygon(vertices.iter().map(|v| *v + delta).collect()),
        }
    }

    /// The points that define the shape: the centre, the two ends, or the vertices in order.
    pub fn points(&self) -> &[DVec2] {
        match self {
            Self::Disc(center) => std::slice::from_ref(center),
            Self::Wall(ends) => ends,
            Self::Polygon(vertices) => vertices,
        }
    }

    /// The defining points, for editing in place (see [`Shape::points`]).
    pub fn points_mut(&mut self) -> &mut [DVec2] {
        match self {
            Self::Disc(center) => std::slice::from_mut(center),
            Self::Wall(ends) => ends,
            Self::Polygon(vertices) => vertices,
        }
    }

    /// Whether the shape is the paper's disc.
    pub fn is_disc(&self) -> bool {
        matches!(self, Self::Disc(_))
    }

    /// The smallest axis-aligned box holding the core, as (min, max).
    pub fn bounds(&self) -> (DVec2, DVec2) {
        let points = self.points();
        let first = points.first().copied().unwrap_or(DVec2::ZERO);
        points
            .iter()
            .fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p)))
    }

    /// A circle holding the core: its centre (the middle of [`Shape::bounds`]) and radius.
    pub fn bounding_circle(&self) -> (DVec2, f64) {
        let (lo, hi) = self.bounds();
        let center = 0.5 * (lo + hi);
        let radius = self
            .points()
            .iter()
            .map(|p| p.distance(center))
            .fold(0.0, f64::max);
        (center, radius)
    }

    /// The nearest point of the core to `p`, as [`Nearest`]. Of two equally near edges the
    /// first in order wins.
    pub fn nearest(&self, p: DVec2) -> Nearest {
        match self {
            Self::Disc(center) => Nearest {
                offset: p - *center,
                curvature: Hessian::scaled_identity(1.0),
            },
            Self::Wall([a, b]) => nearest_on_segment(p, *a, *b),
            Self::Polygon(vertices) => {
                // One pass over the edges: the even-odd crossings of the inside test (as
                // `contains`) and the nearest edge by squared distance alone; then that edge's
                // nearest point.
                let mut inside = false;
                let mut best = (f64::INFINITY, DVec2::ZERO, DVec2::ZERO);
                for (a, b) in edges(vertices) {
                    if (a.y > p.y) != (b.y > p.y)
                        && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)
                    {
                        inside = !inside;
                    }
                    let ab = b - a;
                    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
                    let d_sq = p.distance_squared(a + t * ab);
                    if d_sq < best.0 {
                        best = (d_sq, a, b);
                    }
                }
                if inside {
                    return Nearest {
                        offset: DVec2::ZERO,
                        curvature: Hessian::default(),
                    };
                }
                nearest_on_segment(p, best.1, best.2)
            }
        }
    }

    /// The distance d(p) from `p` to the core (0 inside a polygon).
    pub fn distance(&self, p: DVec2) -> f64 {
        match self {
            Self::Disc(center) => p.distance(*center),
            _ => self.nearest(p).offset.length(),
        }
    }

    /// The distance from the segment `a`–`b` to the core (0 where they meet).
    pub fn distance_to_segment(&self, a: DVec2, b: DVec2) -> f64 {
        match self {
            Self::Disc(center) => point_segment_distance(*center, a, b),
            Self::Wall([c, d]) => segment_distance(a, b, *c, *d),
            Self::Polygon(vertices) => {
                if contains(vertices, a) || contains(vertices, b) {
                    return 0.0;
                }
                edges(vertices)
                    .map(|(c, d)| segment_distance(a, b, c, d))
                    .fold(f64::INFINITY, f64::min)
            }
        }
    }

    /// A lower bound on the distance from the core to any point of the box `min`–`max`: the gap
    /// between the box and [`Shape::bounds`] (exact for a disc).
    pub fn distance_to_box_at_least(&self, min: DVec2, max: DVec2) -> f64 {
        let (lo, hi) = self.bounds();
        let gap = (lo - max).max(min - hi).max(DVec2::ZERO);
        gap.length()
    }

    /// The boundary of the set within `r` of the core, as a closed polyline (the last point not
    /// repeated), for drawing: a circle for a disc, a stadium for a wall, the polygon grown by `r`
    /// with round convex corners (the polygon itself when `r` is 0). Arcs take about
    /// `points_per_turn` points per full turn. Where a concave notch is narrower than 2`r` the
    /// outline crosses itself; filled with the non-zero rule it still covers the set.
    pub fn outline(&self, r: f64, points_per_turn: usize) -> Vec<DVec2> {
        let steps = points_per_turn.max(8);
        let arc = |out: &mut Vec<DVec2>, center: DVec2, from: f64, sweep: f64| {
            let n = ((sweep.abs() / std::f64::consts::TAU * steps as f64).ceil() as usize).max(1);
            for k in 0..=n {
                let angle = from + sweep * k as f64 / n as f64;
                out.push(center + r * DVec2::new(angle.cos(), angle.sin()));
            }
        };
        match self {
            Self::Disc(center) => {
                let mut out = Vec::with_capacity(steps);
                arc(&mut out, *center, 0.0, std::f64::consts::TAU);
                out.pop();
                out
            }
            Self::Wall([a, b]) => offset_loop(&[*a, *b], r, arc),
            Self::Polygon(vertices) => {
                if r <= 0.0 {
                    return vertices.clone();
                }
                // Counter-clockwise, so that outward is to the right of each edge.
                let twice_area: f64 = edges(vertices).map(|(a, b)| a.perp_dot(b)).sum();
                let mut ordered = vertices.clone();
                if twice_area < 0.0 {
                    ordered.reverse();
                }
                offset_loop(&ordered, r, arc)
            }
        }
    }

    /// Whether the core is valid: a wall of two distinct ends, a simple polygon of 3 to
    /// [`MAX_POLYGON_VERTICES`] vertices with an area. A disc always is.
    pub fn check(&self) -> Result<(), ShapeProblem> {
        match self {
            Self::Disc(_) => Ok(()),
            Self::Wall([a, b]) => {
                if a == b {
                    Err(ShapeProblem::ZeroLengthWall)
                } else {
                    Ok(())
                }
            }
            Self::Polygon(vertices) => check_polygon(vertices),
        }
    }
}

/// The outline at distance `r` of a counter-clockwise closed loop of points (two points: a
/// segment, gone round both ways): each edge shifted outward by `r`, joined by an arc round each
/// convex corner and by the crossing of the shifted edges at each concave one.
fn offset_loop(
    points: &[DVec2],
    r: f64,
    arc: impl Fn(&mut Vec<DVec2>, DVec2, f64, f64),
) -> Vec<DVec2> {
    let n = points.len();
    let outward = |k: usize| {
        let d = (points[(k + 1) % n] - points[k]).normalize();
        DVec2::new(d.y, -d.x)
    };
    let mut out = Vec::new();
    for (k, &corner) in points.iter().enumerate() {
        // The corner at points[k], between edge k − 1 and edge k.
        let (before, after) = (outward((k + n - 1) % n), outward(k));
        let turn = before.perp_dot(after);
        let from = before.y.atan2(before.x);
        let mut sweep = after.y.atan2(after.x) - from;
        if turn >= 0.0 && sweep < 0.0 {
            sweep += std::f64::consts::TAU;
        }
        if turn < 0.0 && sweep > 0.0 {
            sweep -= std::f64::consts::TAU;
        }
        if n == 2 || turn > 1e-12 {
            // Convex, or a wall's end (a half turn): round it.
            let sweep = if n == 2 { std::f64::consts::PI } else { sweep };
            arc(&mut out, corner, from, sweep);
        } else {
            // Concave or straight: where the two shifted edges meet.
            let bisector = (before + after).normalize_or_zero();
            let cos_half = bisector.dot(after).max(1e-6);
            out.push(corner + bisector * (r / cos_half));
        }
    }
    out
}

/// Triangles covering a simple polygon (either orientation), as indices into `points`, by ear
/// clipping: O(n²) for n points. `None` when no ear is found, as for a self-intersecting loop
/// (an outline whose concave notch is narrower than its radius, see [`Shape::outline`]).
pub fn triangulate(points: &[DVec2]) -> Option<Vec<[usize; 3]>> {
    let twice_area: f64 = edges(points).map(|(a, b)| a.perp_dot(b)).sum();
    let mut ring: Vec<usize> = (0..points.len()).collect();
    if twice_area < 0.0 {
        ring.reverse();
    }
    let mut triangles = Vec::with_capacity(points.len().saturating_sub(2));
    while ring.len() > 3 {
        let n = ring.len();
        let ear = (0..n).find(|&k| {
            let (a, b, c) = (
                points[ring[(k + n - 1) % n]],
                points[ring[k]],
                points[ring[(k + 1) % n]],
            );
            orientation(a, b, c) > 0.0
                && ring.iter().all(|&m| {
                    let p = points[m];
                    p == a
                        || p == b
                        || p == c
                        || orientation(a, b, p) < 0.0
                        || orientation(b, c, p) < 0.0
                        || orientation(c, a, p) < 0.0
                })
        })?;
        triangles.push([ring[(ear + n - 1) % n], ring[ear], ring[(ear + 1) % n]]);
        ring.remove(ear);
    }
    if ring.len() == 3 {
        triangles.push([ring[0], ring[1], ring[2]]);
    }
    Some(triangles)
}

/// The edges of a closed polygon: (vertex k, vertex k + 1), the last back to the first.
fn edges(vertices: &[DVec2]) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
    let n = vertices.len();
    (0..n).map(move |k| (vertices[k], vertices[(k + 1) % n]))
}

/// Whether `p` lies inside the polygon (even-odd rule; a point on the boundary may go either way,
/// where the distance is 0 anyway).
fn contains(vertices: &[DVec2], p: DVec2) -> bool {
    let mut inside = false;
    for (a, b) in edges(vertices) {
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// The nearest point to `p` of the segment `a`–`b` (`a` ≠ `b`, or a point when equal).
fn nearest_on_segment(p: DVec2, a: DVec2, b: DVec2) -> Nearest {
    let ab = b - a;
    let length_squared = ab.length_squared();
    let t = if length_squared > 0.0 {
        (p - a).dot(ab) / length_squared
    } else {
        0.0
    };
    if t > 0.0 && t < 1.0 {
        let n = DVec2::new(-ab.y, ab.x) / length_squared.sqrt();
        Nearest {
            offset: (p - a).dot(n) * n,
            curvature: Hessian {
                xx: n.x * n.x,
                xy: n.x * n.y,
                yy: n.y * n.y,
            },
        }
    } else {
        let end = if t <= 0.0 { a } else { b };
        Nearest {
            offset: p - end,
            curvature: Hessian::scaled_identity(1.0),
        }
    }
}

/// The distance from `p` to the segment `a`–`b` (to `a` when they coincide).
pub fn point_segment_distance(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let length_squared = ab.length_squared();
    if length_squared == 0.0 {
        return p.distance(a);
    }
    let t = ((p - a).dot(ab) / length_squared).clamp(0.0, 1.0);
    p.distance(a + t * ab)
}

/// The orientation of the triangle a, b, c: positive counter-clockwise, 0 when collinear.
fn orientation(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

/// Whether the closed segments a–b and c–d share a point.
fn segments_meet(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let (o1, o2) = (orientation(a, b, c), orientation(a, b, d));
    let (o3, o4) = (orientation(c, d, a), orientation(c, d, b));
    let within = |p: DVec2, q: DVec2, r: DVec2| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
        return true;
    }
    (o1 == 0.0 && within(a, b, c))
        || (o2 == 0.0 && within(a, b, d))
        || (o3 == 0.0 && within(c, d, a))
        || (o4 == 0.0 && within(c, d, b))
}

/// The distance between the segments a–b and c–d.
fn segment_distance(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> f64 {
    if segments_meet(a, b, c, d) {
        return 0.0;
    }
    [
        nearest_on_segment(a, c, d),
        nearest_on_segment(b, c, d),
        nearest_on_segment(c, a, b),
        nearest_on_segment(d, a, b),
    ]
    .iter()
    .map(|n| n.offset.length())
    .fold(f64::INFINITY, f64::min)
}

/// Whether a polygon is simple, with 3 to [`MAX_POLYGON_VERTICES`] vertices and an area.
fn check_polygon(vertices: &[DVec2]) -> Result<(), ShapeProblem> {
    let n = vertices.len();
    if n < 3 {
        return Err(ShapeProblem::TooFewVertices);
    }
    if n > MAX_POLYGON_VERTICES {
        return Err(ShapeProblem::TooManyVertices);
    }
    if let Some(k) = (0..n).find(|&k| vertices[k] == vertices[(k + 1) % n]) {
        return Err(ShapeProblem::RepeatedVertex(k));
    }
    let edge = |k: usize| (vertices[k], vertices[(k + 1) % n]);
    for first in 0..n {
        for second in first + 1..n {
            let (a, b) = edge(first);
            let (c, d) = edge(second);
            let adjacent = second == first + 1 || (first == 0 && second == n - 1);
            let problem = ShapeProblem::SelfIntersecting { first, second };
            if adjacent {
                // Neighbours share one vertex; they must not fold back along each other.
                let (shared, p, q) = if second == first + 1 {
                    (b, a, d)
                } else {
                    (a, b, c)
                };
                let folds = orientation(p, shared, q) == 0.0 && (p - shared).dot(q - shared) > 0.0;
                if folds {
                    return Err(problem);
                }
            } else if segments_meet(a, b, c, d) {
                return Err(problem);
            }
        }
    }
    let twice_area: f64 = edges(vertices).map(|(a, b)| a.perp_dot(b)).sum();
    if twice_area == 0.0 {
        return Err(ShapeProblem::ZeroArea);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn l_shape() -> Shape {
        Shape::Polygon(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 2.0),
            DVec2::new(0.0, 2.0),
        ])
    }

    #[test]
    fn distances_to_a_wall_follow_the_segment_and_its_ends() {
        let wall = Shape::Wall([DVec2::new(0.0, 0.0), DVec2::new(2.0, 0.0)]);
        assert_eq!(wall.distance(DVec2::new(1.0, 0.5)), 0.5);
        assert_eq!(wall.distance(DVec2::new(-3.0, 4.0)), 5.0);
        assert_eq!(wall.distance(DVec2::new(5.0, -4.0)), 5.0);
        assert_eq!(wall.distance(DVec2::new(1.5, 0.0)), 0.0);
    }

    #[test]
    fn distances_to_a_concave_polygon_are_zero_inside_and_reach_the_notch() {
        let l = l_shape();
        assert_eq!(l.distance(DVec2::new(0.5, 1.5)), 0.0);
        assert_eq!(l.distance(DVec2::new(1.5, 0.5)), 0.0);
        // In the notch, nearer the reflex vertex (1, 1) than either arm's far edge.
        assert!((l.distance(DVec2::new(1.5, 1.5)) - 0.5).abs() < 1e-15);
        assert!((l.distance(DVec2::new(3.0, 2.0)) - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(l.distance(DVec2::new(-1.0, 1.0)), 1.0);
    }

    #[test]
    fn the_half_squared_distance_has_the_stated_gradient_and_curvature() {
        let h = 1e-6;
        let shapes = [
            Shape::Disc(DVec2::new(0.3, -0.2)),
            Shape::Wall([DVec2::new(-1.0, 0.5), DVec2::new(1.0, -0.5)]),
            l_shape(),
        ];
        let points = [
            DVec2::new(0.7, 0.9),
            DVec2::new(-1.4, 0.8),
            DVec2::new(1.6, 1.3),
            DVec2::new(2.5, -0.3),
            DVec2::new(0.5, 1.5),
            DVec2::new(-0.6, -0.9),
        ];
        for shape in &shapes {
            let q = |p: DVec2| 0.5 * shape.distance(p).powi(2);
            for &p in &points {
                let n = shape.nearest(p);
                let fd = DVec2::new(
                    (q(p + DVec2::X * h) - q(p - DVec2::X * h)) / (2.0 * h),
                    (q(p + DVec2::Y * h) - q(p - DVec2::Y * h)) / (2.0 * h),
                );
                assert!((fd - n.offset).length() < 1e-8, "{shape:?} at {p}");
                let g = |p: DVec2| shape.nearest(p).offset;
                let gx = (g(p + DVec2::X * h) - g(p - DVec2::X * h)) / (2.0 * h);
                let gy = (g(p + DVec2::Y * h) - g(p - DVec2::Y * h)) / (2.0 * h);
                let c = n.curvature;
                assert!(
                    (gx.x - c.xx).abs() < 1e-6
                        && (gy.y - c.yy).abs() < 1e-6
                        && (gx.y - c.xy).abs() < 1e-6,
                    "{shape:?} at {p}: {gx} {gy} vs {c:?}"
                );
            }
        }
    }

    #[test]
    fn outlines_lie_at_their_distance_from_the_core() {
        let shapes = [
            Shape::Disc(DVec2::new(0.3, -0.2)),
            Shape::Wall([DVec2::new(-1.0, 0.5), DVec2::new(1.0, -0.5)]),
            l_shape(),
            Shape::Polygon(l_shape().points().iter().rev().copied().collect()),
        ];
        for shape in &shapes {
            for r in [0.1, 0.4] {
                let outline = shape.outline(r, 64);
                assert!(outline.len() >= 8, "{shape:?}");
                for p in &outline {
                    let d = shape.distance(*p);
                    assert!((d - r).abs() < 1e-9, "{shape:?} r {r}: {p} at {d}");
                }
            }
        }
        assert_eq!(l_shape().outline(0.0, 64), l_shape().points());
    }

    #[test]
    fn triangles_cover_a_concave_polygon_and_its_outline() {
        let area =
            |points: &[DVec2]| 0.5 * edges(points).map(|(a, b)| a.perp_dot(b)).sum::<f64>().abs();
        for points in [
            l_shape().points().to_vec(),
            l_shape().points().iter().rev().copied().collect(),
            l_shape().outline(0.2, 64),
            Shape::Wall([DVec2::ZERO, DVec2::X]).outline(0.1, 32),
        ] {
            let triangles = triangulate(&points).expect("simple");
            assert_eq!(triangles.len(), points.len() - 2);
            let covered: f64 = triangles
                .iter()
                .map(|t| area(&[points[t[0]], points[t[1]], points[t[2]]]))
                .sum();
            assert!((covered - area(&points)).abs() < 1e-9 * area(&points));
        }
    }

    #[test]
    fn bad_cores_are_named() {
        let p = DVec2::new(1.0, 1.0);
        assert_eq!(
            Shape::Wall([p, p]).check(),
            Err(ShapeProblem::ZeroLengthWall)
        );
        assert_eq!(
            Shape::Polygon(vec![p, DVec2::ZERO]).check(),
            Err(ShapeProblem::TooFewVertices)
        );
        let bowtie = Shape::Polygon(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
        ]);
        assert_eq!(
            bowtie.check(),
            Err(ShapeProblem::SelfIntersecting {
                first: 0,
                second: 2
            })
        );
        let flat = Shape::Polygon(vec![DVec2::ZERO, DVec2::X, DVec2::new(2.0, 0.0)]);
        assert!(flat.check().is_err());
        let repeated = Shape::Polygon(vec![DVec2::ZERO, DVec2::X, DVec2::X, DVec2::Y]);
        assert_eq!(repeated.check(), Err(ShapeProblem::RepeatedVertex(1)));
        assert_eq!(l_shape().check(), Ok(()));
    }

    #[test]
    fn segment_distances_meet_at_zero_and_take_the_nearest_ends() {
        let wall = Shape::Wall([DVec2::new(0.0, -1.0), DVec2::new(0.0, 1.0)]);
        assert_eq!(
            wall.distance_to_segment(DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0)),
            0.0
        );
        assert_eq!(
            wall.distance_to_segment(DVec2::new(1.0, 3.0), DVec2::new(1.0, 5.0)),
            (1.0f64 + 4.0).sqrt()
        );
        let l = l_shape();
        assert_eq!(
            l.distance_to_segment(DVec2::new(0.5, 0.5), DVec2::new(9.0, 9.0)),
            0.0
        );
        assert!(
            (l.distance_to_segment(DVec2::new(3.0, -1.0), DVec2::new(3.0, 5.0)) - 1.0).abs()
                < 1e-15
        );
    }
}
