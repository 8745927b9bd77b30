//! The bifurcation diagram: the critical points of U_t near an attractor's x' axis as its α_a
//! sweeps from 0 to 1.5 α̃. The saddle-node at the onset shows where a minimum and a saddle
//! branch are born.

use serde::Serialize;

use crate::field::Field;
use crate::scene::Region;

use super::critical_points::{CriticalKind, SearchOptions, find_critical_points};

/// One critical point at one α.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BranchPoint {
    /// α_a / α̃ (or α_a / reference when α̃ does not exist).
    pub ratio: f64,
    /// The point's coordinate along the x' axis (0 at the goal, x'_a at the attractor).
    pub x_prime: f64,
    /// Its distance from the x' axis.
    pub off_axis: f64,
    /// Its type.
    pub kind: CriticalKind,
}

/// The critical points within `band` metres of attractor `index`'s x' axis (the segment from the
/// goal through the attractor, extended by half its length beyond both ends) for `samples`
/// values of α/reference evenly spaced in [0, `max_ratio`]. Sorted by ratio, then x'.
/// Empty for an out-of-range index or an attractor on the goal.
pub fn bifurcation(
    field: &Field,
    region: Region,
    index: usize,
    reference_alpha: f64,
    max_ratio: f64,
    samples: usize,
    band: f64,
) -> Vec<BranchPoint> {
    let Some(attractor) = field.attractors().get(index) else {
        return Vec::new();
    };
    let goal = field.goal();
    let x_prime_a = attractor.center.distance(goal);
    let Some(direction) = (attractor.center - goal).try_normalize() else {
        return Vec::new();
    };
    let samples = samples.max(2);
    let mut points = Vec::new();
    for k in 0..samples {
        let ratio = max_ratio * k as f64 / (samples - 1) as f64;
        let trial = field.with_attractor_alpha(index, ratio * reference_alpha);
        for p in find_critical_points(&trial, region, SearchOptions::default()).points {
            let offset = p.position - goal;
            let along = offset.dot(direction);
            let off_axis = offset.perp_dot(direction).abs();
            if off_axis <= band && along >= -0.5 * x_prime_a && along <= 1.5 * x_prime_a {
                points.push(BranchPoint {
                    ratio,
                    x_prime: along,
                    off_axis,
                    kind: p.kind,
                });
            }
        }
    }
    points.sort_by(|a, b| {
        a.ratio
            .total_cmp(&b.ratio)
            .then(a.x_prime.total_cmp(&b.x_prime))
    });
    points
}

/// The smallest sampled ratio at which a minimum other than the one nearest the goal lies on the
/// axis: where the minimum branch is born. `None` if it never appears.
pub fn minimum_branch_birth(points: &[BranchPoint]) -> Option<f64> {
    let mut ratios: Vec<f64> = points.iter().map(|p| p.ratio).collect();
    ratios.dedup();
    ratios.into_iter().find(|&r| {
        points
            .iter()
            .filter(|p| p.ratio == r && p.kind == CriticalKind::Minimum)
            .count()
            >= 2
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;
    use crate::analysis::attractor_reports;

    #[test]
    fn the_branches_are_born_at_the_onset() {
        let scene = Scene::from_json(
            r#"{"goal": {"position": [2.5, 0.0]}, "attractors": [{"position": [0.64, -0.46], "alpha_ratio": 0.8}]}"#,
        )
        .expect("valid");
        let field = Field::new(&scene).expect("valid");
        let alpha_tilde = attractor_reports(&field)[0].alpha_tilde.expect("α̃ exists");
        // 74 samples of [0, 1.5] (step 1.5/73, so no sample sits exactly on the degenerate 1.0):
        // the minimum branch must be born at the first sample above 1.
        let step = 1.5f64 / 73.0;
        let points = bifurcation(&field, scene.default_region(), 0, alpha_tilde, 1.5, 74, 0.3);
        let birth = minimum_branch_birth(&points).expect("a minimum branch");
        let first_above = (1.0 / step).ceil() * step;
        assert!(
            (birth - first_above).abs() < 1e-12,
            "born at {birth}, expected {first_above}"
        );
        // Before the birth only the goal's minimum is on the axis; after it a saddle comes too,
        // between the new minimum and the goal.
        let at = |r: f64| {
            points
                .iter()
                .filter(|p| (p.ratio - r).abs() < 1e-9)
                .collect::<Vec<_>>()
        };
        assert_eq!(at(first_above - step).len(), 1);
        let after = at(first_above + 10.0 * step);
        assert_eq!(
            after
                .iter()
                .filter(|p| p.kind == CriticalKind::Saddle)
                .count(),
            1
        );
        assert_eq!(
            after
                .iter()
                .filter(|p| p.kind == CriticalKind::Minimum)
                .count(),
            2
        );
        let saddle = after
            .iter()
            .find(|p| p.kind == CriticalKind::Saddle)
            .expect("saddle")
            .x_prime;
        let new_min = after
            .iter()
            .filter(|p| p.kind == CriticalKind::Minimum)
            .map(|p| p.x_prime)
            .fold(0.0, f64::max);
        assert!(
            saddle < new_min && saddle > 0.0,
            "saddle at {saddle}, new minimum at {new_min}"
        );
    }
}
