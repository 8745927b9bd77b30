//! The heatmap's colour bar in the canvas's bottom-right corner: viridis along the scene's heat
//! scale, with ticks at nice values of U_t (`apf_figure::ticks::heat_ticks`, as the figure's
//! colour bar) and the scaling in its title.

use apf_core::analysis::HeatScale;
use egui::{Align2, Painter, Rect, Stroke, pos2, vec2};

use super::legend::{KeyMetrics, TEXT, key_box};
use crate::canvas::viridis;

/// The least gap between two tick labels, in screen points.
const LABEL_GAP: f32 = 30.0;

/// Paints the colour bar of `scale` in the bottom-right corner of `canvas`; returns its box.
pub fn paint(painter: &Painter, canvas: Rect, scale: &HeatScale, m: &KeyMetrics) -> Rect {
    let title = apf_figure::colorbar_title(scale.scaling);
    let bar_height = (m.row * 0.6).round();
    let text = m.font + 3.0;
    // Title above the bar, tick labels under it.
    let inner = Rect::from_min_size(
        pos2(
            canvas.right() - 2.0 * m.margin - m.bar,
            canvas.bottom() - 2.0 * m.margin - 2.0 * text - bar_height,
        ),
        vec2(m.bar, 2.0 * text + bar_height),
    );
    let outer = key_box(painter, inner.expand2(vec2(4.0, 0.0)), m);
    painter.text(inner.left_top(), Align2::LEFT_TOP, title, m.font_id(), TEXT);
    let bar = Rect::from_min_size(inner.left_top() + vec2(0.0, text), vec2(m.bar, bar_height));
    let steps = 48;
    for k in 0..steps {
        let (a, b) = (k as f32 / steps as f32, (k + 1) as f32 / steps as f32);
        let cell = Rect::from_min_max(
            pos2(bar.left() + a * bar.width(), bar.top()),
            pos2(bar.left() + b * bar.width() + 0.5, bar.bottom()),
        );
        painter.rect_filled(cell, 0.0, viridis(f64::from((a + b) * 0.5)));
    }
    painter.rect_stroke(bar, 0.0, Stroke::new(1.0, TEXT), egui::StrokeKind::Outside);
    let ticks =
        apf_figure::ticks::heat_ticks(scale, 4, f64::from(bar.width()), f64::from(LABEL_GAP));
    for (position, label) in ticks {
        let x = bar.left() + position as f32 * bar.width();
        painter.line_segment(
            [pos2(x, bar.bottom()), pos2(x, bar.bottom() + 3.0)],
            Stroke::new(1.0, TEXT),
        );
        let align = if position < 0.05 {
            Align2::LEFT_TOP
        } else if position > 0.95 {
            Align2::RIGHT_TOP
        } else {
            Align2::CENTER_TOP
        };
        painter.text(pos2(x, bar.bottom() + 3.0), align, label, m.font_id(), TEXT);
    }
    outer
}
