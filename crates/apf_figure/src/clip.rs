//! What of a circle a plot shows, in screen coordinates (x right, y down): nothing, the whole
//! circle, or one arc. Shared by the figures and the viewer's canvas, so that an active region of
//! millions of pixels (a wide, strong Gaussian) costs an arc over the plot, not a dashed outline
//! around its whole circumference.

/// The part of a circle to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CircleOutline {
    /// The outline misses the plot: it is wholly outside, or encloses it.
    Hidden,
    /// The whole circle, which is at most a few times the plot's size.
    Whole,
    /// Only the arc from angle `start` to `end` (radians, `start < end`, measured from +x towards
    /// +y on screen): the circle is far larger than the plot and this arc covers it.
    Arc {
        /// The first angle.
        start: f64,
        /// The last angle.
        end: f64,
    },
}

/// What of the circle at `center` with radius `radius` (pixels) the rectangle
/// `[left, right] × [top, bottom]` shows.
pub fn circle_outline(
    center: (f64, f64),
    radius: f64,
    (left, top, right, bottom): (f64, f64, f64, f64),
) -> CircleOutline {
    let (x, y) = center;
    let nearest = ((left - x).max(x - right).max(0.0)).hypot((top - y).max(y - bottom).max(0.0));
    let farthest =
        ((x - left).abs().max((x - right).abs())).hypot((y - top).abs().max((y - bottom).abs()));
    if !(radius.is_finite() && (nearest..=farthest).contains(&radius)) {
        return CircleOutline::Hidden;
    }
    let diagonal = (right - left).hypot(bottom - top);
    if radius <= 4.0 * diagonal {
        return CircleOutline::Whole;
    }
    // The centre is outside the rectangle here (otherwise `farthest` < 4 diagonals < radius), so
    // the rectangle spans less than a half-turn as seen from it.
    let toward = (0.5 * (top + bottom) - y).atan2(0.5 * (left + right) - x);
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for (cx, cy) in [(left, top), (right, top), (right, bottom), (left, bottom)] {
        let angle = apf_core::sim::wrap_angle((cy - y).atan2(cx - x) - toward);
        low = low.min(angle);
        high = high.max(angle);
    }
    CircleOutline::Arc {
        start: toward + low,
        end: toward + high,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PLOT: (f64, f64, f64, f64) = (0.0, 0.0, 400.0, 300.0);

    #[test]
    fn small_circles_are_whole_and_missing_ones_hidden() {
        assert_eq!(
            circle_outline((200.0, 150.0), 50.0, PLOT),
            CircleOutline::Whole
        );
        assert_eq!(
            circle_outline((-500.0, 150.0), 50.0, PLOT),
            CircleOutline::Hidden
        );
        // A circle that encloses the plot shows nothing of its outline.
        assert_eq!(
            circle_outline((200.0, 150.0), 1e6, PLOT),
            CircleOutline::Hidden
        );
        assert_eq!(
            circle_outline((200.0, 150.0), f64::NAN, PLOT),
            CircleOutline::Hidden
        );
    }

    #[test]
    fn a_huge_circle_crossing_the_plot_is_the_arc_over_it() {
        // Centre 10⁶ px to the left, the outline crossing the plot's middle.
        let center = (200.0 - 1e6, 150.0);
        let CircleOutline::Arc { start, end } = circle_outline(center, 1e6, PLOT) else {
            panic!("an arc");
        };
        assert!(
            start < 0.0 && end > 0.0 && end - start < 1e-3,
            "{start} {end}"
        );
        // Its ends lie beyond the plot's top and bottom, so the arc spans the plot.
        let y = |a: f64| center.1 + 1e6 * a.sin();
        assert!(
            y(start) <= 0.0 && y(end) >= 300.0,
            "{} {}",
            y(start),
            y(end)
        );
    }
}
