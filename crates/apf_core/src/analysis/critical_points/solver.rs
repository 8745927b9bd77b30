//! The search's work budget, counted in term evaluations, and its two iterative solvers:
//! Levenberg–Marquardt on ∇U = 0 and a descent of U_t to a minimum.

use std::cell::Cell;

use glam::DVec2;

use crate::field::{Field, FieldSample};
use crate::scene::Region;

/// Counts term evaluations against a budget. A `Cell`: the search is single-threaded.
pub(super) struct Work {
    used: Cell<u64>,
    limit: u64,
}

impl Work {
    /// A budget of `limit` evaluations of which `used` are spent.
    pub(super) fn resume(used: u64, limit: u64) -> Self {
        Self {
            used: Cell::new(used),
            limit,
        }
    }

    /// The evaluations spent.
    pub(super) fn used(&self) -> u64 {
        self.used.get()
    }

    /// Records `terms` term evaluations; `false` once the budget is spent.
    pub(super) fn spend(&self, terms: usize) -> bool {
        let used = self.used.get().saturating_add(terms as u64);
        self.used.set(used);
        used <= self.limit
    }

    pub(super) fn exhausted(&self) -> bool {
        self.used.get() > self.limit
    }

    /// ∇U at `p`, counted.
    pub(super) fn gradient(&self, field: &Field, p: DVec2) -> DVec2 {
        let mut terms = 0;
        let gradient = field.gradient_counting(p, &mut terms);
        self.spend(terms);
        gradient
    }

    /// U, ∇U and the Hessian at `p`, counted.
    pub(super) fn sample(&self, field: &Field, p: DVec2) -> FieldSample {
        let mut terms = 0;
        let sample = field.sample_counting(p, &mut terms);
        self.spend(terms);
        sample
    }

    /// U at `p`, counted.
    pub(super) fn value(&self, field: &Field, p: DVec2) -> f64 {
        let mut terms = 0;
        let value = field.value_counting(p, &mut terms);
        self.spend(terms);
        value
    }
}

/// Shared tolerances and the two iterative solvers.
pub(super) struct Solver<'a> {
    field: &'a Field,
    region: Region,
    pub(super) work: &'a Work,
    gradient_tolerance: f64,
    pub(super) curvature_tolerance: f64,
    pub(super) merge_distance: f64,
    max_step: f64,
}

impl<'a> Solver<'a> {
    pub(super) fn new(field: &'a Field, region: Region, work: &'a Work) -> Self {
        let extent = region.size().max_element();
        let curvature = field.curvature_scale();
        Self {
            field,
            region,
            work,
            gradient_tolerance: 1e-11 * curvature * extent,
            curvature_tolerance: 1e-9 * curvature,
            merge_distance: 1e-6 * extent,
            max_step: 0.05 * extent,
        }
    }

    /// The region searched.
    pub(super) fn region(&self) -> Region {
        self.region
    }

    /// Levenberg–Marquardt on ∇U = 0 from `seed`. `None` if it does not converge inside the region.
    pub(super) fn stationary_point(&self, seed: DVec2) -> Option<DVec2> {
        let mut p = seed;
        let mut sample = self.work.sample(self.field, p);
        let mut merit = sample.gradient.length_squared();
        let h = sample.hessian;
        let mut mu = 1e-6 * (h.xx * h.xx + 2.0 * h.xy * h.xy + h.yy * h.yy) + f64::MIN_POSITIVE;
        for _ in 0..200 {
            if merit.sqrt() <= self.gradient_tolerance {
                let p = self.polish(p, sample);
                return self.region.contains(p).then_some(p);
            }
            if self.work.exhausted() {
                return None;
            }
            let Some(mut step) = sample.hessian.levenberg_marquardt_step(sample.gradient, mu)
            else {
                mu = mu.max(1e-300) * 10.0;
                continue;
            };
            if step.length() > self.max_step {
                step *= self.max_step / step.length();
            }
            let trial = p + step;
            let trial_sample = self.work.sample(self.field, trial);
            let trial_merit = trial_sample.gradient.length_squared();
            if trial_merit < merit {
                p = trial;
                sample = trial_sample;
                merit = trial_merit;
                mu *= 0.2;
                if !self
                    .region
                    .expanded(0.1 * self.region.size().max_element())
                    .contains(p)
                {
                    return None;
                }
            } else {
                mu = mu.max(1e-300) * 8.0;
                if mu > 1e30 {
                    break;
                }
            }
        }
        if merit.sqrt() > self.gradient_tolerance {
            return None;
        }
        let p = self.polish(p, sample);
        self.region.contains(p).then_some(p)
    }

    /// A few Newton steps past the tolerance, each kept only while |∇U| falls: the tolerance
    /// scales with the steepest term's curvature, which with a γ of 10⁸ left a point of the
    /// goal's gentle bowl millimetres off, and three "minima" around one.
    fn polish(&self, mut p: DVec2, mut sample: FieldSample) -> DVec2 {
        for _ in 0..8 {
            let (h, g) = (sample.hessian, sample.gradient);
            let det = h.determinant();
            if g == DVec2::ZERO || !det.is_normal() {
                break;
            }
            // A correction, not a search: capped at a fiftieth of the solve's longest step, so
            // that next to a saddle-node pair it cannot jump to the other point.
            let mut step = DVec2::new(h.yy * g.x - h.xy * g.y, h.xx * g.y - h.xy * g.x) / det;
            let cap = 0.02 * self.max_step;
            if step.length() > cap {
                step *= cap / step.length();
            }
            let trial = p - step;
            let trial_sample = self.work.sample(self.field, trial);
            // A NaN ends it too.
            let smaller = trial_sample.gradient.length().partial_cmp(&g.length());
            if smaller != Some(std::cmp::Ordering::Less) {
                break;
            }
            (p, sample) = (trial, trial_sample);
        }
        p
    }

    /// Descends U_t from `start` to a minimum (Newton where the Hessian is positive definite,
    /// steepest descent elsewhere, with an Armijo line search), then polishes it. `None` if it
    /// leaves the region or does not converge.
    pub(super) fn descend(&self, start: DVec2) -> Option<DVec2> {
        let mut p = start;
        let limit = self.region.expanded(0.1 * self.region.size().max_element());
        let max_move = 0.01 * self.region.size().max_element();
        for _ in 0..4000 {
            if self.work.exhausted() {
                return None;
            }
            let s = self.work.sample(self.field, p);
            let g = s.gradient;
            if g.length() <= self.gradient_tolerance {
                break;
            }
            let h = s.hessian;
            let newton = (h.xx > 0.0 && h.determinant() > 0.0).then(|| {
                let det = h.determinant();
                -DVec2::new(h.yy * g.x - h.xy * g.y, h.xx * g.y - h.xy * g.x) / det
            });
            let mut direction = newton.filter(|d| d.dot(g) < 0.0).unwrap_or(-g);
            if direction.length() > max_move {
                direction *= max_move / direction.length();
            }
            let slope = g.dot(direction);
            let mut t = 1.0;
            let mut moved = false;
            for _ in 0..60 {
                let trial = p + t * direction;
                if self.work.value(self.field, trial) <= s.value + 1e-4 * t * slope {
                    p = trial;
                    moved = true;
                    break;
                }
                t *= 0.5;
            }
            if !moved || !limit.contains(p) {
                break;
            }
        }
        if !limit.contains(p) {
            return None;
        }
        let polished = self.stationary_point(p)?;
        let [low, _] = self.work.sample(self.field, polished).hessian.eigenvalues();
        (low > self.curvature_tolerance).then_some(polished)
    }
}
