//! The paper's closed forms: the active-region radii (eqs. 3 and 6, through Lambert W₋₁) and the
//! saddle bound α̃ on a local attractor's intensity (eqs. 17–20).

use std::f64::consts::{E, PI};

/// The active-region radius R* of a Gaussian with peak `peak` and decay `gamma`: the distance
/// beyond the gradient peak where |∇U| falls to the zero threshold s_ε. Eq. (3) for an obstacle
/// (peak β_o), eq. (6) for an attractor (peak α_a).
///
/// R* = [−W₋₁(−s_ε² / (peak² γ)) / γ]^{1/2}.
///
/// Returns `None` when s_ε² > peak²·γ/e (the gradient never reaches s_ε, so there is no active
/// region), or when any input is not a finite positive number.
pub fn active_radius(peak: f64, gamma: f64, zero_threshold: f64) -> Option<f64> {
    let peak = peak.abs();
    if !(peak.is_finite() && gamma.is_finite() && zero_threshold.is_finite()) {
        return None;
    }
    if !(peak > 0.0 && gamma > 0.0 && zero_threshold > 0.0) {
        return None;
    }
    let s2 = zero_threshold * zero_threshold;
    if s2 > peak * peak * gamma / E {
        return None;
    }
    let w = lower_branch_w(-s2 / (peak * peak * gamma));
    let radius = (-w / gamma).sqrt();
    radius.is_finite().then_some(radius)
}

/// W₋₁(x) for x in [−1/e, 0), from the `lambert_w` crate, with the branch point −1/e (where the
/// crate may round to NaN) mapped to −1. `NaN` outside the domain.
pub fn lower_branch_w(x: f64) -> f64 {
    let branch_point = -1.0 / E;
    if x >= branch_point - 1e-15 && x <= branch_point + 1e-15 {
        -1.0
    } else {
        lambert_w::lambert_wm1(x)
    }
}

/// √(27 / (4γ_a)): condition (18) holds when x'_a is above this.
pub fn condition_18_limit(gamma_a: f64) -> f64 {
    (27.0 / (4.0 * gamma_a)).sqrt()
}

/// The reference intensity of an attractor x'_a metres from the goal: α̃ when it exists,
/// otherwise σ x'_a² / 2, the goal's potential at the attractor (the depth at which the
/// attractor's well is as deep as the bowl there). It scales the α_a slider, the numeric onset
/// search and the bifurcation diagram.
pub fn reference_alpha(sigma: f64, x_prime: f64, alpha_tilde: Option<f64>) -> f64 {
    alpha_tilde
        .filter(|a| a.is_finite() && *a > 0.0)
        .unwrap_or(0.5 * sigma * x_prime * x_prime)
}

/// Why α̃ does not exist for an attractor x'_a metres from the goal when condition (18) fails,
/// in one sentence with the numbers and what to do.
pub fn condition_18_failure(x_prime: f64, gamma_a: f64) -> String {
    format!(
        "condition (18) fails: x'_a = {:.4} m is not above √(27/(4γ_a)) = {:.4} m, so the cubic (17) has one real root and α̃ does not exist; move the attractor away from the goal or raise γ_a.",
        x_prime,
        condition_18_limit(gamma_a)
    )
}

/// Condition (18): x'_a > √(27/(4γ_a)), so that the cubic (17) has three real roots.
pub fn condition_18(x_prime: f64, gamma_a: f64) -> bool {
    x_prime.is_finite() && gamma_a > 0.0 && x_prime > condition_18_limit(gamma_a)
}

/// The saddle bound of one local attractor against the goal, ignoring obstacles (eqs. 17–20).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SaddleBound {
    /// x'_a = ‖x_a − x_d‖.
    pub x_prime: f64,
    /// x̃', eq. (19): where the inflection (the saddle-node) appears on the x' axis.
    pub x_tilde_prime: f64,
    /// α̃, eq. (20): below it U_da has no local stationary point besides the goal.
    pub alpha_tilde: f64,
    /// ε = x'_a − x̃'.
    pub epsilon: f64,
}

impl SaddleBound {
    /// Computes x̃' by eq. (19) and α̃ by eq. (20).
    ///
    /// Returns `None` when condition (18) fails, or when σ or γ_a is not a finite positive number.
    pub fn new(sigma: f64, x_prime: f64, gamma_a: f64) -> Option<Self> {
        if !(sigma.is_finite() && sigma > 0.0 && gamma_a.is_finite() && gamma_a > 0.0) {
            return None;
        }
        if !condition_18(x_prime, gamma_a) {
            return None;
        }
        let x_tilde_prime = CubicRoots::new(x_prime, gamma_a)?.third;
        let alpha_tilde = stationary_alpha(sigma, x_prime, gamma_a, x_tilde_prime);
        let valid = x_tilde_prime.is_finite() && alpha_tilde.is_finite() && alpha_tilde > 0.0;
        valid.then_some(Self {
            x_prime,
            x_tilde_prime,
            alpha_tilde,
            epsilon: x_prime - x_tilde_prime,
        })
    }
}

/// The three real roots of the cubic (17) (in the form B2), by the trigonometric cubic formula
/// of eq. (B4), for an attractor x'_a metres from the goal with decay γ_a. Each root is an x' at
/// which U_da(x', 0) has a stationary inflection for the α_a that [`stationary_alpha`] gives
/// there (eqs. 14 and 16 vanish together); Figure B1 shows all three.
///
/// Numeric caveat: (B4) prints the shift as −b₂/3 with b₂ = 2x'_a, but (B2) is
/// x'³ − b₂x'² + b₁x' + b₀ = 0, whose roots are shifted by +b₂/3 = 2x'_a/3, as (19) writes x'_III.
/// That shift is used here. Near the limit of condition (18) the roots x'_I and x'_III merge and
/// the formula loses accuracy like any double root.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicRoots {
    /// x'_I = ⅔x'_a [cos(θ/3) + 1]: the largest root, beyond the attractor (x'_I > x'_a), where
    /// the α_a of (14) is negative.
    pub first: f64,
    /// x'_II = ⅔x'_a [cos((θ + 2π)/3) + 1]: the smallest root, near the goal (0 < x'_II <
    /// x'_a/3), where α_a is large and positive.
    pub second: f64,
    /// x'_III = ⅔x'_a [cos((θ + 4π)/3) + 1] = x̃' of eq. (19), between x'_a/3 and x'_a: the root
    /// that gives α̃.
    pub third: f64,
}

impl CubicRoots {
    /// The roots for `x_prime` = x'_a and `gamma_a` = γ_a, with θ of eq. (19).
    ///
    /// Returns `None` when condition (18) fails (one real root), or when γ_a is not a finite
    /// positive number.
    pub fn new(x_prime: f64, gamma_a: f64) -> Option<Self> {
        if !(gamma_a.is_finite() && gamma_a > 0.0 && condition_18(x_prime, gamma_a)) {
            return None;
        }
        let cos_argument = (27.0 / (2.0 * gamma_a * x_prime * x_prime) - 1.0).clamp(-1.0, 1.0);
        let theta = cos_argument.acos();
        let root = |angle: f64| 2.0 / 3.0 * x_prime * (angle.cos() + 1.0);
        let roots = Self {
            first: root(theta / 3.0),
            second: root((theta + 2.0 * PI) / 3.0),
            third: root((theta + 4.0 * PI) / 3.0),
        };
        roots.all().iter().all(|x| x.is_finite()).then_some(roots)
    }

    /// The roots in the paper's order: x'_I, x'_II, x'_III.
    pub fn all(&self) -> [f64; 3] {
        [self.first, self.second, self.third]
    }
}

/// The α_a that makes `x` a stationary point of U_da on the x' axis: eq. (14) solved for α_a,
/// α_a = −σx' / (γ_a (x' − x'_a) e^{−γ_a/2 (x' − x'_a)²}) (eq. B1); at x' = x̃' this is α̃, eq. (20).
/// Negative for x' beyond x'_a; infinite or NaN at x' = x'_a, where no α_a makes it stationary.
pub fn stationary_alpha(sigma: f64, x_prime: f64, gamma_a: f64, x: f64) -> f64 {
    let offset = x - x_prime;
    -sigma * x / (gamma_a * offset * (-0.5 * gamma_a * offset * offset).exp())
}

/// Eq. (10) on the x' axis (y' = 0, goal at 0, attractor at `x_prime`):
/// U_da(x', 0) = σx'²/2 − α_a e^{−γ_a/2 (x' − x'_a)²}.
pub fn axis_potential(sigma: f64, x_prime: f64, gamma_a: f64, alpha: f64, x: f64) -> f64 {
    let d = x - x_prime;
    0.5 * sigma * x * x - alpha * (-0.5 * gamma_a * d * d).exp()
}

/// B of eq. (15): α_a γ_a (x' − x'_a) e^{−γ_a/2 (x' − x'_a)²}, the attractor's part of eq. (14),
/// which meets −A = −σx' where U_da is stationary.
pub fn axis_b(x_prime: f64, gamma_a: f64, alpha: f64, x: f64) -> f64 {
    let d = x - x_prime;
    alpha * gamma_a * d * (-0.5 * gamma_a * d * d).exp()
}

/// Eq. (14): ∂U_da/∂x' on the x' axis (goal at 0, attractor at `x_prime`).
pub fn axis_slope(sigma: f64, x_prime: f64, gamma_a: f64, alpha: f64, x: f64) -> f64 {
    let d = x - x_prime;
    sigma * x + alpha * gamma_a * d * (-0.5 * gamma_a * d * d).exp()
}

/// Eq. (16): ∂²U_da/∂x'² on the x' axis.
pub fn axis_curvature(sigma: f64, x_prime: f64, gamma_a: f64, alpha: f64, x: f64) -> f64 {
    let d = x - x_prime;
    sigma + (1.0 / gamma_a - d * d) * alpha * gamma_a * gamma_a * (-0.5 * gamma_a * d * d).exp()
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The α that makes x a stationary point of U_da on the axis, from eq. (14) alone.
    fn alpha_for_stationary(sigma: f64, x_prime: f64, gamma_a: f64, x: f64) -> f64 {
        let d = x - x_prime;
        -sigma * x / (gamma_a * d * (-0.5 * gamma_a * d * d).exp())
    }

    /// An independent tangency solve: the tangency of eqs. (14) and (16) is a local minimum of
    /// α(x) on (x'_a/3, x'_a), found by a dense scan refined by golden-section search. No cubic.
    fn numeric_tangency(sigma: f64, x_prime: f64, gamma_a: f64) -> Option<(f64, f64)> {
        let f = |x: f64| alpha_for_stationary(sigma, x_prime, gamma_a, x);
        let n = 4000;
        let (lo, hi) = (1e-9, x_prime * (1.0 - 1e-9));
        let xs: Vec<f64> = (0..=n)
            .map(|i| lo + (hi - lo) * i as f64 / n as f64)
            .collect();
        let mut best = None;
        for i in 1..n {
            let (a, b, c) = (f(xs[i - 1]), f(xs[i]), f(xs[i + 1]));
            if b <= a && b <= c && b > 0.0 {
                best = Some(i);
            }
        }
        let i = best?;
        let (mut a, mut b) = (xs[i - 1], xs[i + 1]);
        let phi = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..200 {
            let c = b - phi * (b - a);
            let d = a + phi * (b - a);
            if f(c) < f(d) {
                b = d;
            } else {
                a = c;
            }
        }
        let x = 0.5 * (a + b);
        Some((x, f(x)))
    }

    #[test]
    fn paper_test1_bound() {
        let x_prime = (0.64f64 - 2.5).hypot(-0.46);
        let bound = SaddleBound::new(0.5, x_prime, 17.02).expect("condition (18) holds");
        assert!(
            (0.8 * bound.alpha_tilde - 0.266).abs() < 5e-4,
            "0.8 α̃ = {}",
            0.8 * bound.alpha_tilde
        );
        // The tangency: both (14) and (16) vanish at x̃' for α = α̃.
        let slope = axis_slope(0.5, x_prime, 17.02, bound.alpha_tilde, bound.x_tilde_prime);
        let curvature = axis_curvature(0.5, x_prime, 17.02, bound.alpha_tilde, bound.x_tilde_prime);
        assert!(
            slope.abs() < 1e-12 && curvature.abs() < 1e-12,
            "{slope} {curvature}"
        );
    }

    /// The real roots of γx³ − 2x'_aγx² + x'_a²γx − x'_a (eq. 17) by a dense scan for sign
    /// changes refined by bisection: no trigonometric formula.
    fn numeric_cubic_roots(x_prime: f64, gamma_a: f64) -> Vec<f64> {
        let p = |x: f64| {
            gamma_a * x * x * x - 2.0 * x_prime * gamma_a * x * x + x_prime * x_prime * gamma_a * x
                - x_prime
        };
        let n = 20_000;
        let (lo, hi) = (-x_prime, 3.0 * x_prime);
        let at = |k: usize| lo + (hi - lo) * k as f64 / n as f64;
        let mut roots = Vec::new();
        for k in 0..n {
            let (mut a, mut b) = (at(k), at(k + 1));
            if p(a) == 0.0 {
                roots.push(a);
                continue;
            }
            if p(a).signum() == p(b).signum() {
                continue;
            }
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if p(m).signum() == p(a).signum() {
                    a = m;
                } else {
                    b = m;
                }
            }
            roots.push(0.5 * (a + b));
        }
        roots
    }

    #[test]
    fn the_three_roots_of_the_cubic_match_a_numeric_solution() {
        for &(x_prime, gamma_a) in &[(0.8, 17.02), (1.915, 17.02), (2.0, 5.0), (0.3, 80.35)] {
            let roots = CubicRoots::new(x_prime, gamma_a).expect("condition (18) holds");
            let numeric = numeric_cubic_roots(x_prime, gamma_a);
            assert_eq!(numeric.len(), 3, "{numeric:?}");
            // Ascending: x'_II < x'_III < x'_I.
            let formula = [roots.second, roots.third, roots.first];
            for (f, n) in formula.iter().zip(&numeric) {
                assert!((f - n).abs() < 1e-9 * x_prime, "{formula:?} vs {numeric:?}");
            }
            assert!(roots.first > x_prime && roots.second < x_prime / 3.0);
            assert!(roots.third > x_prime / 3.0 && roots.third < x_prime);
            // Each root with its α makes (14) and (16) vanish together.
            for x in roots.all() {
                let alpha = stationary_alpha(0.5, x_prime, gamma_a, x);
                let scale = 0.5 * x_prime;
                let slope = axis_slope(0.5, x_prime, gamma_a, alpha, x);
                let curvature = axis_curvature(0.5, x_prime, gamma_a, alpha, x);
                assert!(slope.abs() < 1e-9 * scale, "(14) at {x}: {slope}");
                assert!(
                    curvature.abs() < 1e-7 * alpha.abs().max(1.0) * gamma_a,
                    "(16) at {x}: {curvature}"
                );
            }
            assert!(stationary_alpha(0.5, x_prime, gamma_a, roots.first) < 0.0);
            let bound = SaddleBound::new(0.5, x_prime, gamma_a).expect("bound");
            assert_eq!(roots.third, bound.x_tilde_prime);
            assert_eq!(
                stationary_alpha(0.5, x_prime, gamma_a, roots.third),
                bound.alpha_tilde
            );
        }
        assert_eq!(CubicRoots::new(0.5, 17.02), None, "condition (18) fails");
        assert_eq!(CubicRoots::new(1.0, -1.0), None);
    }

    #[test]
    fn the_axis_curves_are_eq_10_and_15() {
        let (sigma, x_prime, gamma_a, alpha) = (0.5, 1.915, 17.02, 0.3);
        for x in [-0.3, 0.0, 0.7, 1.6, 1.915, 2.4] {
            // (14) is the derivative of (10), and equals A + B.
            let h = 1e-6;
            let slope = (axis_potential(sigma, x_prime, gamma_a, alpha, x + h)
                - axis_potential(sigma, x_prime, gamma_a, alpha, x - h))
                / (2.0 * h);
            let exact = axis_slope(sigma, x_prime, gamma_a, alpha, x);
            assert!((slope - exact).abs() < 1e-7, "{slope} vs {exact}");
            let sum = sigma * x + axis_b(x_prime, gamma_a, alpha, x);
            assert!((sum - exact).abs() < 1e-14, "{sum} vs {exact}");
        }
    }

    #[test]
    fn condition_18_fails_gives_none() {
        assert_eq!(SaddleBound::new(0.5, 0.5, 17.02), None);
        assert_eq!(SaddleBound::new(0.5, 0.0, 17.02), None);
        assert_eq!(SaddleBound::new(-1.0, 2.0, 17.02), None);
        assert!(!condition_18(condition_18_limit(17.02), 17.02));
    }

    #[test]
    fn active_radius_gradient_is_zero_threshold() {
        for &(peak, gamma, s) in &[(1.0, 80.35, 0.01), (0.266, 17.02, 0.01), (2.0, 3.0, 0.2)] {
            let r = active_radius(peak, gamma, s).expect("exists");
            let grad = peak * gamma * r * (-0.5 * gamma * r * r).exp();
            assert!(
                (grad - s).abs() < 1e-9 * s.max(1.0),
                "|∇U(R*)| = {grad}, s = {s}"
            );
            assert!(r > 1.0 / gamma.sqrt(), "R* lies beyond the gradient peak");
        }
    }

    #[test]
    fn active_radius_none_above_the_peak() {
        // s² > peak²γ/e: with peak 0.01, γ = 1 the peak gradient is 0.0061 < s = 0.01.
        assert_eq!(active_radius(0.01, 1.0, 0.01), None);
        assert_eq!(active_radius(0.0, 1.0, 0.01), None);
        assert_eq!(active_radius(1.0, 0.0, 0.01), None);
    }

    proptest! {
        #[test]
        fn alpha_tilde_matches_numeric_tangency(
            sigma in 0.05f64..5.0,
            gamma_a in 1.0f64..200.0,
            stretch in 1.05f64..6.0,
        ) {
            let x_prime = stretch * condition_18_limit(gamma_a);
            let bound = SaddleBound::new(sigma, x_prime, gamma_a).expect("condition (18) holds");
            let (x_num, alpha_num) = numeric_tangency(sigma, x_prime, gamma_a).expect("a tangency");
            prop_assert!((bound.alpha_tilde - alpha_num).abs() <= 1e-7 * alpha_num,
                "α̃ = {}, numeric {}", bound.alpha_tilde, alpha_num);
            prop_assert!((bound.x_tilde_prime - x_num).abs() <= 1e-4 * x_prime,
                "x̃' = {}, numeric {}", bound.x_tilde_prime, x_num);
            prop_assert!(bound.epsilon > 0.0 && bound.x_tilde_prime > x_prime / 3.0);
        }

        #[test]
        fn active_radius_solves_its_equation(
            peak in 0.01f64..10.0, gamma in 0.5f64..500.0, s in 1e-4f64..0.1,
        ) {
            match active_radius(peak, gamma, s) {
                Some(r) => {
                    let grad = peak * gamma * r * (-0.5 * gamma * r * r).exp();
                    prop_assert!((grad - s).abs() <= 1e-8 * s, "|∇U(R*)| = {}, s = {}", grad, s);
                }
                None => prop_assert!(s * s > peak * peak * gamma / E),
            }
        }
    }
}
