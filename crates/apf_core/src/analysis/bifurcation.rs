//! The bifurcation diagram: the critical points of U_t near an attractor's x' axis as its α_a
//! sweeps from 0 to 1.5 α̃. The saddle-node at the onset shows where a minimum and a saddle
//! branch are born.

use glam::DVec2;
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
    let Some(mut scan) = BifurcationScan::new(
        field,
        region,
        index,
        reference_alpha,
        max_ratio,
        samples,
        band,
    ) else {
        return Vec::new();
    };
    while scan.step() {}
    scan.into_points()
}

/// [`bifurcation`] one sample at a time, so that a single-threaded caller (the browser) can
/// spread its searches over frames. Each [`BifurcationScan::step`] runs one critical-point search.
#[derive(Clone, Debug)]
pub struct BifurcationScan {
    field: Field,
    region: Region,
    index: usize,
    reference_alpha: f64,
    max_ratio: f64,
    samples: usize,
    band: f64,
    goal: DVec2,
    direction: DVec2,
    x_prime: f64,
    next: usize,
    points: Vec<BranchPoint>,
}

impl BifurcationScan {
    /// Prepares the scan of [`bifurcation`] with the same arguments; `None` for an out-of-range
    /// index or an attractor on the goal.
    pub fn new(
        field: &Field,
        region: Region,
        index: usize,
        reference_alpha: f64,
        max_ratio: f64,
        samples: usize,
        band: f64,
    ) -> Option<Self> {
        let attractor = field.attractors().get(index)?;
        let goal = field.goal();
        let direction = (attractor.center - goal).try_normalize()?;
        Some(Self {
            field: field.clone(),
            region,
            index,
            reference_alpha,
            max_ratio,
            samples: samples.max(2),
            band,
            goal,
            direction,
            x_prime: attractor.center.distance(goal),
            next: 0,
            points: Vec::new(),
        })
    }

    /// Runs the search of the next sample. Returns whether samples remain.
    pub fn step(&mut self) -> bool {
        if self.next >= self.samples {
            return false;
        }
        let ratio = self.max_ratio * self.next as f64 / (self.samples - 1) as f64;
        self.next += 1;
        let trial = self
            .field
            .with_attractor_alpha(self.index, ratio * self.reference_alpha);
        for p in find_critical_points(&trial, self.region, SearchOptions::default()).points {
            let offset = p.position - self.goal;
            let along = offset.dot(self.direction);
            let off_axis = offset.perp_dot(self.direction).abs();
            if off_axis <= self.band && along >= -0.5 * self.x_prime && along <= 1.5 * self.x_prime
            {
                self.points.push(BranchPoint {
                    ratio,
                    x_prime: along,
                    off_axis,
                    kind: p.kind,
                });
            }
        }
        sort(&mut self.points);
        self.next < self.samples
    }

    /// The fraction of samples searched, from 0 to 1.
    pub fn progress(&self) -> f64 {
        self.next as f64 / self.samples as f64
    }

    /// Whether every sample is searched.
    pub fn is_done(&self) -> bool {
        self.next >= self.samples
    }

    /// The points found so far, sorted by ratio, then x'.
    pub fn points(&self) -> &[BranchPoint] {
        &self.points
    }

    /// The points, sorted by ratio, then x'.
    pub fn into_points(self) -> Vec<BranchPoint> {
        self.points
    }
}

fn sort(points: &mut [BranchPoint]) {
    points.sort_by(|a, b| {
        a.ratio
            .total_cmp(&b.ratio)
            .then(a.x_prime.total_cmp(&b.x_prime))
    });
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

    #[test]
    fn the_scan_runs_one_sample_per_step_in_order() {
        let field = Field::new(&Scene::paper_default()).expect("valid");
        let region = Scene::paper_default().default_region();
        let mut scan = BifurcationScan::new(&field, region, 0, 0.1, 1.5, 11, 0.3).expect("scan");
        assert!(BifurcationScan::new(&field, region, 3, 0.1, 1.5, 11, 0.3).is_none());
        for k in 1..=3 {
            assert!(scan.step());
            assert!((scan.progress() - k as f64 / 11.0).abs() < 1e-12);
            // Only the ratios of the samples searched so far, in order.
            let highest = 0.15 * (k - 1) as f64 + 1e-9;
            assert!(scan.points().iter().all(|p| p.ratio <= highest));
            assert!(
                scan.points()
                    .iter()
                    .any(|p| (p.ratio - (highest - 1e-9)).abs() < 1e-9)
            );
            assert!(
                scan.points()
                    .is_sorted_by(|a, b| (a.ratio, a.x_prime) <= (b.ratio, b.x_prime))
            );
        }
        while scan.step() {}
        assert!(scan.is_done() && !scan.step());
        assert_eq!(scan.points().last().map(|p| p.ratio), Some(1.5));
    }
}
