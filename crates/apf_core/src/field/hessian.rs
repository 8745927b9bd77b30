//! The symmetric 2×2 Hessian and its eigen-decomposition.

use glam::DVec2;

/// A symmetric 2×2 matrix [[xx, xy], [xy, yy]].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Hessian {
    /// ∂²U/∂x².
    pub xx: f64,
    /// ∂²U/∂x∂y.
    pub xy: f64,
    /// ∂²U/∂y².
    pub yy: f64,
}

impl std::ops::Add for Hessian {
    type Output = Self;
    fn add(self, other: Self) -> Self {
        Self {
            xx: self.xx + other.xx,
            xy: self.xy + other.xy,
            yy: self.yy + other.yy,
        }
    }
}

impl Hessian {
    /// s·I.
    pub fn scaled_identity(s: f64) -> Self {
        Self {
            xx: s,
            xy: 0.0,
            yy: s,
        }
    }

    /// Every entry times `s`.
    pub fn scaled(&self, s: f64) -> Self {
        Self {
            xx: s * self.xx,
            xy: s * self.xy,
            yy: s * self.yy,
        }
    }

    /// The determinant.
    pub fn determinant(&self) -> f64 {
        self.xx * self.yy - self.xy * self.xy
    }

    /// The matrix times `v`.
    pub fn mul_vec(&self, v: DVec2) -> DVec2 {
        DVec2::new(self.xx * v.x + self.xy * v.y, self.xy * v.x + self.yy * v.y)
    }

    /// The eigenvalues, ascending. Computed stably from the trace and the discriminant.
    pub fn eigenvalues(&self) -> [f64; 2] {
        let mean = 0.5 * (self.xx + self.yy);
        let radius = (0.5 * (self.xx - self.yy)).hypot(self.xy);
        [mean - radius, mean + radius]
    }

    /// A unit eigenvector for the smaller eigenvalue.
    pub fn min_eigenvector(&self) -> DVec2 {
        let [lambda, _] = self.eigenvalues();
        // Rows of (H − λI) are orthogonal to the eigenvector; use the larger row for stability.
        let r1 = DVec2::new(self.xx - lambda, self.xy);
        let r2 = DVec2::new(self.xy, self.yy - lambda);
        let row = if r1.length_squared() >= r2.length_squared() {
            r1
        } else {
            r2
        };
        row.perp().try_normalize().unwrap_or(DVec2::X)
    }

    /// Solves (H² + μI) δ = −H g, the Levenberg–Marquardt step for ∇U = 0.
    /// Returns `None` when the system is singular (μ = 0 and H singular).
    pub fn levenberg_marquardt_step(&self, gradient: DVec2, mu: f64) -> Option<DVec2> {
        // H² is symmetric: [[xx²+xy², xy(xx+yy)], [xy(xx+yy), yy²+xy²]].
        let a = Self {
            xx: self.xx * self.xx + self.xy * self.xy + mu,
            xy: self.xy * (self.xx + self.yy),
            yy: self.yy * self.yy + self.xy * self.xy + mu,
        };
        let rhs = -self.mul_vec(gradient);
        let det = a.determinant();
        if det.abs() <= f64::MIN_POSITIVE || !det.is_finite() {
            return None;
        }
        let step = DVec2::new(
            (a.yy * rhs.x - a.xy * rhs.y) / det,
            (a.xx * rhs.y - a.xy * rhs.x) / det,
        );
        step.is_finite().then_some(step)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigen_decomposition() {
        let h = Hessian {
            xx: 2.0,
            xy: 1.0,
            yy: 2.0,
        };
        let [a, b] = h.eigenvalues();
        assert!((a - 1.0).abs() < 1e-15 && (b - 3.0).abs() < 1e-15);
        let v = h.min_eigenvector();
        assert!((h.mul_vec(v) - a * v).length() < 1e-14);
        let d = Hessian::scaled_identity(-4.0).min_eigenvector();
        assert!((d.length() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn lm_step_with_zero_damping_is_newton() {
        let h = Hessian {
            xx: 3.0,
            xy: 0.5,
            yy: -1.0,
        };
        let g = DVec2::new(0.3, -0.7);
        let step = h.levenberg_marquardt_step(g, 0.0).expect("regular");
        assert!((h.mul_vec(step) + g).length() < 1e-13);
    }
}
