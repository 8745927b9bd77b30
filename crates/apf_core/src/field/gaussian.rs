//! One Gaussian term A e^{−γ/2 ‖x − c‖²}: an obstacle (A = β_o > 0, eq. 2) or a local attractor
//! (A = −α_a < 0, eq. 5).

use glam::DVec2;

use super::{FieldSample, Hessian};

/// A e^{−γ/2 ‖x − c‖²}.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gaussian {
    /// The centre c.
    pub center: DVec2,
    /// The signed amplitude A: β_o for an obstacle, −α_a for an attractor.
    pub amplitude: f64,
    /// The decay γ > 0.
    pub gamma: f64,
}

impl Gaussian {
    /// A Gaussian centred at `center`.
    pub fn new(center: DVec2, amplitude: f64, gamma: f64) -> Self {
        Self {
            center,
            amplitude,
            gamma,
        }
    }

    /// The value at `p`.
    pub fn value(&self, p: DVec2) -> f64 {
        self.amplitude * (-0.5 * self.gamma * p.distance_squared(self.center)).exp()
    }

    /// The gradient at `p`: −Aγ (p − c) e^{…}, eq. (A1).
    pub fn gradient(&self, p: DVec2) -> DVec2 {
        let d = p - self.center;
        -self.amplitude * self.gamma * (-0.5 * self.gamma * d.length_squared()).exp() * d
    }

    /// The value, gradient and Hessian Aγ e^{…} (γ d dᵀ − I) at `p`.
    pub fn sample(&self, p: DVec2) -> FieldSample {
        let d = p - self.center;
        let value = self.amplitude * (-0.5 * self.gamma * d.length_squared()).exp();
        let k = value * self.gamma;
        FieldSample {
            value,
            gradient: -k * d,
            hessian: Hessian {
                xx: k * (self.gamma * d.x * d.x - 1.0),
                xy: k * self.gamma * d.x * d.y,
                yy: k * (self.gamma * d.y * d.y - 1.0),
            },
        }
    }

    /// The largest gradient magnitude, |A| √γ e^{−1/2}, reached at distance 1/√γ (from eq. A2).
    pub fn peak_gradient(&self) -> f64 {
        self.amplitude.abs() * self.gamma.sqrt() * (-0.5f64).exp()
    }
}
