//! Viridis, the perceptually uniform, colour-blind-safe colormap, as a polynomial fit.

/// Viridis at `t` in [0, 1] (clamped), as sRGB bytes.
///
/// The sixth-degree polynomial fit by Matt Zucker (public domain) stays within a few 1/255 of
/// matplotlib's table.
pub fn viridis(t: f64) -> [u8; 3] {
    const C: [[f64; 3]; 7] = [
        [0.277_727_327_2, 0.005_407_344_544, 0.334_099_805_3],
        [0.105_093_043_1, 1.404_613_529, 1.384_590_162],
        [-0.330_861_828_4, 0.214_847_559_5, 0.095_095_163_92],
        [-4.634_230_499, -5.799_100_973, -19.332_440_88],
        [6.228_269_936, 14.179_933_36, 56.690_552_6],
        [4.776_384_997, -13.745_145_38, -65.353_032_21],
        [-5.435_455_855, 4.645_852_612, 26.312_435_24],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut rgb = [0.0f64; 3];
    for (channel, value) in rgb.iter_mut().enumerate() {
        *value = C.iter().rev().fold(0.0, |acc, c| acc * t + c[channel]);
    }
    rgb.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}

/// The colour of a path-family member at `t` in [0, 1] (clamped; NaN gives the low end): "cool",
/// cyan to magenta, which stays apart from viridis so that the family reads over the heatmap.
pub fn family(t: f64) -> [u8; 3] {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    [
        (255.0 * t).round() as u8,
        (255.0 * (1.0 - t)).round() as u8,
        255,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_match_matplotlib() {
        // matplotlib: viridis(0) = #440154, viridis(1) = #fde725.
        let close = |a: [u8; 3], b: [u8; 3]| {
            a.iter()
                .zip(b)
                .all(|(x, y)| (*x as i32 - y as i32).abs() <= 5)
        };
        assert!(
            close(viridis(0.0), [0x44, 0x01, 0x54]),
            "{:?}",
            viridis(0.0)
        );
        assert!(
            close(viridis(1.0), [0xfd, 0xe7, 0x25]),
            "{:?}",
            viridis(1.0)
        );
        assert_eq!(viridis(f64::NAN), viridis(0.0));
    }
}
