//! Paths thinned to a figure's resolution: a path never needs more points than the figure can
//! show, so that any figure stays a few megabytes however long the run.

use apf_core::DVec2;

/// The most path points one figure draws, over all its paths (each point is about 16 bytes of
/// SVG, and a family member is drawn twice, outline and colour).
pub const MAX_FIGURE_PATH_POINTS: usize = 120_000;

/// `points` thinned so that consecutive kept points are more than `tolerance` apart: every
/// dropped point lies within `tolerance` of a kept one, so the polyline moves by at most that.
/// The first and last points are kept. One pass, linear in the number of points whatever the
/// path's shape (a line simplification such as Ramer–Douglas–Peucker is quadratic on a zigzag).
pub fn simplify(points: &[DVec2], tolerance: f64) -> Vec<DVec2> {
    let (Some(&first), Some(&last)) = (points.first(), points.last()) else {
        return Vec::new();
    };
    let mut kept = vec![first];
    let mut anchor = first;
    for &p in &points[1..] {
        if anchor.distance(p) > tolerance {
            kept.push(p);
            anchor = p;
        }
    }
    if points.len() > 1 && kept.last() != Some(&last) {
        kept.push(last);
    }
    kept
}

/// [`simplify`] at `tolerance`, doubling the tolerance until at most `max_points` remain.
pub fn simplify_to(points: &[DVec2], tolerance: f64, max_points: usize) -> Vec<DVec2> {
    let mut tolerance = tolerance.max(f64::MIN_POSITIVE);
    loop {
        let simplified = simplify(points, tolerance);
        if simplified.len() <= max_points.max(2) || !tolerance.is_finite() {
            return simplified;
        }
        tolerance *= 2.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_run_keeps_one_point_per_tolerance() {
        let points: Vec<DVec2> = (0..1_000_000)
            .map(|k| DVec2::new(k as f64 * 1e-4, 0.0))
            .collect();
        let simplified = simplify(&points, 1e-2);
        // 100 m at one point per 1 cm (each kept point just over 1 cm from the last).
        assert!(
            (9_000..=10_002).contains(&simplified.len()),
            "{}",
            simplified.len()
        );
        assert_eq!(simplified.first(), points.first());
        assert_eq!(simplified.last(), points.last());
    }

    #[test]
    fn every_dropped_point_is_within_the_tolerance_of_a_kept_one() {
        let points: Vec<DVec2> = (0..5000)
            .map(|k| {
                let t = k as f64 * 0.01;
                DVec2::new(t.cos() * (1.0 + 0.1 * t), t.sin() * (1.0 + 0.1 * t))
            })
            .collect();
        let tolerance = 0.2;
        let simplified = simplify(&points, tolerance);
        assert!(simplified.len() < points.len() / 4, "{}", simplified.len());
        for p in &points {
            let nearest = simplified
                .iter()
                .map(|q| q.distance(*p))
                .fold(f64::INFINITY, f64::min);
            assert!(nearest <= tolerance, "{p}: {nearest}");
        }
    }

    #[test]
    fn the_point_budget_is_kept_even_for_a_zigzag() {
        // A robot oscillating across one pixel for a million ticks.
        let points: Vec<DVec2> = (0..1_000_000)
            .map(|k| DVec2::new(k as f64 * 1e-3, if k % 2 == 0 { 0.0 } else { 1.0 }))
            .collect();
        let simplified = simplify_to(&points, 0.01, 500);
        assert!(simplified.len() <= 500, "{}", simplified.len());
        assert!(simplified.len() >= 2);
        assert!(simplify(&[], 1.0).is_empty());
        assert_eq!(simplify(&points[..1], 1.0), vec![points[0]]);
    }
}
