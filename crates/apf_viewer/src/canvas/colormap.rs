//! The canvas's colour maps: `apf_figure`'s (the ones exported figures use) as egui colours, so
//! that the canvas and the figures share their colour scales.

use egui::Color32;

/// The viridis colour at `t` in [0, 1] (clamped; NaN gives the low end).
pub fn viridis(t: f64) -> Color32 {
    let [r, g, b] = apf_figure::colormap::viridis(t);
    Color32::from_rgb(r, g, b)
}

/// The colour of a sweep member at `t` in [0, 1]: `apf_figure`'s family map (cyan to magenta),
/// which the exported figures use too and which stays apart from the viridis heatmap.
pub fn family(t: f64) -> Color32 {
    let [r, g, b] = apf_figure::colormap::family(t);
    Color32::from_rgb(r, g, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_and_clamping() {
        // Matplotlib's ends, to within the polynomial fit's few 1/255.
        let close = |c: Color32, rgb: [u8; 3]| {
            [c.r(), c.g(), c.b()]
                .iter()
                .zip(rgb)
                .all(|(a, b)| a.abs_diff(b) <= 4)
        };
        assert!(close(viridis(0.0), [68, 1, 84]), "{:?}", viridis(0.0));
        assert!(close(viridis(1.0), [253, 231, 37]), "{:?}", viridis(1.0));
        assert_eq!(viridis(7.0), viridis(1.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
    }
}
