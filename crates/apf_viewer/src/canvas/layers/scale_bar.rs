//! The scale bar in the canvas's bottom-left corner: a nice length in metres (1, 2 or 5 times a
//! power of ten, `apf_figure::ticks::nice_length`) of about a fifth of the canvas's width.

use egui::{Align2, Painter, Pos2, Rect, Stroke, pos2, vec2};

use super::legend::{KeyMetrics, TEXT, key_box};
use crate::canvas::ViewTransform;

/// The scale bar's length in metres for the view `t`: the nice length nearest to a fifth of
/// the canvas's width (`None` for a degenerate view).
pub fn length(t: &ViewTransform) -> Option<f64> {
    apf_figure::ticks::nice_length(f64::from(t.rect.width()) / 5.0 / t.scale)
}

/// Paints the scale bar in the bottom-left corner. Returns its box (`None` for a degenerate
/// view).
pub fn paint(painter: &Painter, t: &ViewTransform, m: &KeyMetrics) -> Option<Rect> {
    let metres = length(t)?;
    let pixels = t.length(metres);
    let label = format!("{} m", apf_figure::ticks::tick_label(metres, metres));
    let text = m.font + 3.0;
    let bottom = t.rect.bottom() - 2.0 * m.margin;
    let inner = Rect::from_min_max(
        pos2(t.rect.left() + 2.0 * m.margin, bottom - text - 6.0),
        pos2(t.rect.left() + 2.0 * m.margin + pixels, bottom),
    );
    let outer = key_box(painter, inner.expand2(vec2(4.0, 0.0)), m);
    let y = inner.bottom() - 3.0;
    let (a, b): (Pos2, Pos2) = (pos2(inner.left(), y), pos2(inner.right(), y));
    let stroke = Stroke::new(2.0, TEXT);
    painter.line_segment([a, b], stroke);
    for end in [a, b] {
        painter.line_segment([end, end - vec2(0.0, 5.0)], stroke);
    }
    painter.text(
        pos2(inner.center().x, inner.top()),
        Align2::CENTER_TOP,
        label,
        m.font_id(),
        TEXT,
    );
    Some(outer)
}
