//! Values set on screen keep the digits the screen resolves: a position under the pointer is
//! known to a fraction of a point, so a dragged attractor at `0.64235123455524` m, or a slider's
//! `1.4117647409439087` (the pointer's single precision), would store digits nobody chose.

use apf_core::DVec2;

/// `value` rounded to the fewest decimals whose last digit is finer than `resolution`; the
/// value itself where the resolution is not a positive finite number.
pub fn rounded(value: f64, resolution: f64) -> f64 {
    if !(resolution.is_finite() && resolution > 0.0) {
        return value;
    }
    let decimals = (-resolution.log10()).ceil().clamp(0.0, 12.0) as i32;
    let factor = 10f64.powi(decimals);
    // + 0.0: no "-0.0" in the scene's JSON for a value that rounds to zero from below.
    (value * factor).round() / factor + 0.0
}

/// The point `p` with each coordinate [`rounded`] to `resolution`.
pub fn rounded_point(p: DVec2, resolution: f64) -> DVec2 {
    DVec2::new(rounded(p.x, resolution), rounded(p.y, resolution))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_keep_the_digits_their_resolution_resolves() {
        // A point of 228 points per metre is 4.4 mm: millimetres.
        assert_eq!(
            rounded_point(DVec2::new(0.642_351_234_555_24, -0.460_79), 1.0 / 228.0),
            DVec2::new(0.642, -0.461)
        );
        assert_eq!(rounded(7.6, 3.0), 8.0);
        assert_eq!(rounded(-0.000_4, 0.001).to_bits(), 0.0f64.to_bits());
        // A degenerate resolution leaves the value as it is.
        assert_eq!(rounded(0.123_456_7, 0.0), 0.123_456_7);
        assert_eq!(rounded(0.123_456_7, f64::NAN), 0.123_456_7);
        assert_eq!(rounded(0.123_456_7, f64::INFINITY), 0.123_456_7);
    }
}
