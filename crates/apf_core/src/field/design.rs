//! The paper's obstacle design rule (section 3): choose γ_o so that |∇U_o| at a given distance is a
//! given fraction of its peak.

/// γ_o such that |∇U_o|(distance) = `fraction` · max |∇U_o|, on the decaying side of the peak.
///
/// From eq. (A2), |∇U_o|(r) / max = √u e^{(1−u)/2} with u = γ r², so u = −W₋₁(−fraction²/e): the
/// lower branch gives u ≥ 1, i.e. `distance` lies beyond the peak at 1/√γ. The result does not
/// depend on β_o. The paper gets γ_o = 80.35 from 30% at 0.25 m.
///
/// Returns `None` unless `distance > 0` and `0 < fraction ≤ 1` (both finite).
pub fn gamma_for_gradient_fraction(distance: f64, fraction: f64) -> Option<f64> {
    if !(distance.is_finite() && distance > 0.0 && fraction.is_finite()) {
        return None;
    }
    if !(fraction > 0.0 && fraction <= 1.0) {
        return None;
    }
    let u = -crate::bounds::lower_branch_w(-(fraction * fraction) / std::f64::consts::E);
    let gamma = u / (distance * distance);
    (gamma.is_finite() && gamma > 0.0).then_some(gamma)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::Gaussian;
    use glam::DVec2;

    #[test]
    fn paper_value() {
        let gamma = gamma_for_gradient_fraction(0.25, 0.3).expect("defined");
        assert!((gamma - 80.35).abs() < 0.01, "gamma = {gamma}");
        let g = Gaussian::new(DVec2::ZERO, 1.0, gamma);
        let ratio = g.gradient(DVec2::new(0.25, 0.0)).length() / g.peak_gradient();
        assert!((ratio - 0.3).abs() < 1e-9, "ratio = {ratio}");
    }

    #[test]
    fn degenerate_inputs() {
        assert_eq!(gamma_for_gradient_fraction(0.0, 0.3), None);
        assert_eq!(gamma_for_gradient_fraction(0.25, 0.0), None);
        assert_eq!(gamma_for_gradient_fraction(0.25, 1.5), None);
        assert_eq!(gamma_for_gradient_fraction(f64::NAN, 0.3), None);
        let at_peak = gamma_for_gradient_fraction(0.5, 1.0).expect("peak");
        assert!((at_peak - 4.0).abs() < 1e-6);
    }
}
