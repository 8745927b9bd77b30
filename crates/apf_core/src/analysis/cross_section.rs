//! Cross-sections of the field (the paper's Figure 5): U_da and U_t along an attractor's x' axis
//! with the graphical solution of eq. (15), and U_t along any segment.

use glam::DVec2;
use serde::Serialize;

use crate::bounds::SaddleBound;
use crate::field::Field;

/// The curves of Figure 5 along one attractor's x' axis (goal at x' = 0, attractor at x'_a).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AxisProfile {
    /// x'_a.
    pub x_prime: f64,
    /// The sample abscissae x', ascending.
    pub x: Vec<f64>,
    /// U_da(x', 0), eq. (10): the goal and this attractor only.
    pub u_da: Vec<f64>,
    /// U_t along the same line, every obstacle and attractor included.
    pub u_t: Vec<f64>,
    /// −A = −σx', eq. (15).
    pub minus_a: Vec<f64>,
    /// B = α_a γ_a (x' − x'_a) e^{−γ_a/2 (x' − x'_a)²}, eq. (15), at the attractor's current α_a.
    pub b: Vec<f64>,
    /// B at α_a = α̃, the curve tangent to −A at x̃'; `None` when α̃ does not exist.
    pub b_at_alpha_tilde: Option<Vec<f64>>,
    /// The tangency (x̃', −σx̃'), where −A and B at α̃ touch.
    pub tangency: Option<[f64; 2]>,
}

/// The Figure 5 curves for attractor `index`, sampled at `samples` points (at least 2) from
/// x' = −0.25 x'_a to 1.25 x'_a. `None` for an out-of-range index or an attractor on the goal.
pub fn axis_profile(field: &Field, index: usize, samples: usize) -> Option<AxisProfile> {
    let attractor = field.attractors().get(index)?;
    let goal = field.goal();
    let x_prime = attractor.center.distance(goal);
    let direction = (attractor.center - goal).try_normalize()?;
    let (sigma, gamma, alpha) = (field.sigma(), attractor.gamma, -attractor.amplitude);
    let samples = samples.max(2);
    let x: Vec<f64> = (0..samples)
        .map(|k| x_prime * (-0.25 + 1.5 * k as f64 / (samples - 1) as f64))
        .collect();
    let b_of = |alpha: f64, x: f64| {
        let d = x - x_prime;
        alpha * gamma * d * (-0.5 * gamma * d * d).exp()
    };
    let bound = SaddleBound::new(sigma, x_prime, gamma);
    Some(AxisProfile {
        x_prime,
        u_da: x
            .iter()
            .map(|&x| 0.5 * sigma * x * x - alpha * (-0.5 * gamma * (x - x_prime).powi(2)).exp())
            .collect(),
        u_t: x
            .iter()
            .map(|&x| field.value(goal + x * direction))
            .collect(),
        minus_a: x.iter().map(|&x| -sigma * x).collect(),
        b: x.iter().map(|&x| b_of(alpha, x)).collect(),
        b_at_alpha_tilde: bound.map(|b| x.iter().map(|&x| b_of(b.alpha_tilde, x)).collect()),
        tangency: bound.map(|b| [b.x_tilde_prime, -sigma * b.x_tilde_prime]),
        x,
    })
}

/// U_t at `samples` points (at least 2) evenly spaced from `from` to `to`, as
/// (distance along the segment, U_t) pairs.
pub fn line_profile(field: &Field, from: DVec2, to: DVec2, samples: usize) -> Vec<[f64; 2]> {
    let samples = samples.max(2);
    let length = from.distance(to);
    (0..samples)
        .map(|k| {
            let t = k as f64 / (samples - 1) as f64;
            [t * length, field.value(from.lerp(to, t))]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Scene;

    #[test]
    fn minus_a_and_b_are_tangent_at_x_tilde_for_alpha_tilde() {
        let field = Field::new(&Scene::paper_default()).expect("valid");
        let profile = axis_profile(&field, 0, 3001).expect("one attractor");
        let [x_tilde, y] = profile.tangency.expect("α̃ exists");
        let b_tilde = profile.b_at_alpha_tilde.as_ref().expect("α̃ exists");
        // Tangent: B(α̃) − (−A) has a double root at x̃': it touches zero there without crossing,
        // and stays on one side nearby.
        let gap: Vec<f64> = b_tilde
            .iter()
            .zip(&profile.minus_a)
            .map(|(b, a)| b - a)
            .collect();
        let k = profile
            .x
            .iter()
            .position(|&x| x >= x_tilde)
            .expect("x̃' inside the range");
        let h = profile.x[1] - profile.x[0];
        assert!(gap[k].abs() < 1e-4, "gap at x̃' = {}", gap[k]);
        assert!((y + 0.5 * x_tilde).abs() < 1e-15);
        for offset in [5usize, 20, 60] {
            assert!(
                gap[k - offset].signum() == gap[k + offset].signum(),
                "B(α̃) crosses −A near x̃' (h = {h})"
            );
        }
        // At the current α = 0.8 α̃ the curves do not meet near x̃'.
        let current: Vec<f64> = profile
            .b
            .iter()
            .zip(&profile.minus_a)
            .map(|(b, a)| b - a)
            .collect();
        assert!(current[k].abs() > 1e-3);
        // U_da matches U_t where the obstacle is negligible: at the goal.
        let at_goal = profile
            .x
            .iter()
            .position(|&x| x >= 0.0)
            .expect("goal inside the range");
        assert!((profile.u_da[at_goal] - profile.u_t[at_goal]).abs() < 1e-3);
    }

    #[test]
    fn line_profile_samples_the_field() {
        let field = Field::new(&Scene::paper_default()).expect("valid");
        let line = line_profile(&field, DVec2::ZERO, DVec2::new(2.5, 0.0), 11);
        assert_eq!(line.len(), 11);
        assert!((line[10][0] - 2.5).abs() < 1e-15);
        assert!((line[10][1] - field.value(DVec2::new(2.5, 0.0))).abs() < 1e-15);
    }
}
