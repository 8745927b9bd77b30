//! Measures of a simulated path: curvature.

use glam::DVec2;

/// The largest curvature |dθ/ds| along `path`, in 1/m, from the turning angle between consecutive
/// chords. Vertices closer than `min_chord` to the previous kept vertex are skipped, so that the
/// slow start and the stop at the goal do not divide by tiny lengths. 0 for fewer than 3 vertices.
pub fn max_curvature(path: impl IntoIterator<Item = DVec2>, min_chord: f64) -> f64 {
    let mut kept: Vec<DVec2> = Vec::new();
    for p in path {
        if kept
            .last()
            .is_none_or(|last| p.distance(*last) >= min_chord)
        {
            kept.push(p);
        }
    }
    kept.windows(3)
        .map(|w| {
            let (a, b) = (w[1] - w[0], w[2] - w[1]);
            let turn = a.perp_dot(b).atan2(a.dot(b)).abs();
            turn / (0.5 * (a.length() + b.length()))
        })
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_circle_has_curvature_one_over_radius() {
        let radius = 0.5;
        let circle = (0..200).map(|k| {
            let t = k as f64 * 0.01;
            radius * DVec2::new(t.cos(), t.sin())
        });
        let kappa = max_curvature(circle, 1e-3);
        assert!((kappa - 1.0 / radius).abs() < 1e-3, "κ = {kappa}");
        assert_eq!(max_curvature([DVec2::ZERO, DVec2::X], 1e-3), 0.0);
    }
}
