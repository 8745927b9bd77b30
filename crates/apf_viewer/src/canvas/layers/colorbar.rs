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
    crate::math_text::paint(
        painter,
        inner.left_top(),
        Align2::LEFT_TOP,
        title,
        m.font_id(),
        TEXT,
    );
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
    for (x, label) in fitting_labels(painter, bar, ticks, m) {
        painter.line_segment(
            [pos2(x, bar.bottom()), pos2(x, bar.bottom() + 3.0)],
            Stroke::new(1.0, TEXT),
        );
        painter.galley(label.0, label.1, TEXT);
    }
    outer
}

/// A tick label laid out: where its galley goes and the galley.
type PlacedLabel = (egui::Pos2, std::sync::Arc<egui::Galley>);

/// The ticks whose labels fit under `bar` without touching the one before (measured, not
/// guessed: a label of U_t in the millions is wider than the gap the ticks were spaced by),
/// each with its x on the bar; the first and the last are kept before those between.
fn fitting_labels(
    painter: &Painter,
    bar: Rect,
    ticks: Vec<(f64, String)>,
    m: &KeyMetrics,
) -> Vec<(f32, PlacedLabel)> {
    let placed: Vec<(f32, Rect, PlacedLabel)> = ticks
        .into_iter()
        .map(|(position, label)| {
            let x = bar.left() + position as f32 * bar.width();
            let galley = painter.layout_no_wrap(label, m.font_id(), TEXT);
            let align = if position < 0.05 {
                Align2::LEFT_TOP
            } else if position > 0.95 {
                Align2::RIGHT_TOP
            } else {
                Align2::CENTER_TOP
            };
            let rect = align.anchor_size(pos2(x, bar.bottom() + 3.0), galley.size());
            (x, rect, (rect.min, galley))
        })
        .collect();
    let Some(last) = placed.len().checked_sub(1) else {
        return Vec::new();
    };
    let mut kept: Vec<usize> = Vec::new();
    // The ends first, then each inner label that clears every one kept by a few points.
    for k in [0, last].into_iter().chain(1..last) {
        let rect = placed[k].1.expand2(vec2(2.0, 0.0));
        if !kept.contains(&k) && kept.iter().all(|&j| !placed[j].1.intersects(rect)) {
            kept.push(k);
        }
    }
    kept.sort_unstable();
    kept.into_iter()
        .map(|k| (placed[k].0, placed[k].2.clone()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The labels kept of `ticks` under a 170-point bar, as rects.
    fn kept(ticks: &[(f64, &str)]) -> Vec<Rect> {
        let ctx = egui::Context::default();
        let mut rects = Vec::new();
        let mut output = ctx.run_pass(egui::RawInput::default(), |ctx| {
            let painter = ctx.layer_painter(egui::LayerId::background());
            let bar = Rect::from_min_size(pos2(0.0, 0.0), vec2(170.0, 8.0));
            let m = KeyMetrics::for_canvas(Rect::from_min_size(pos2(0.0, 0.0), vec2(900.0, 600.0)));
            let ticks = ticks.iter().map(|(p, l)| (*p, (*l).to_owned())).collect();
            rects = fitting_labels(&painter, bar, ticks, &m)
                .into_iter()
                .map(|(_, (at, galley))| Rect::from_min_size(at, galley.size()))
                .collect();
        });
        // The font atlas was made: nothing draws it here.
        output.textures_delta.clear();
        rects
    }

    #[test]
    fn labels_that_would_touch_are_left_out_the_ends_first() {
        // Labels of U_t in the tens of millions, as the ticks were spaced for short ones.
        let wide = kept(&[
            (0.0, "15237000"),
            (0.25, "24000000"),
            (0.5, "38000000"),
            (0.75, "60000000"),
            (1.0, "130000000"),
        ]);
        assert!(wide.len() >= 2 && wide.len() < 5, "{wide:?}");
        assert!(
            wide[0].left() <= 0.5 && wide[wide.len() - 1].right() >= 169.5,
            "{wide:?}"
        );
        for (k, a) in wide.iter().enumerate() {
            for b in &wide[k + 1..] {
                assert!(!a.intersects(*b), "{a:?} and {b:?} touch");
            }
        }
        // Short labels all fit.
        let short = kept(&[(0.0, "0.00"), (0.33, "0.86"), (0.66, "2.4"), (1.0, "6.3")]);
        assert_eq!(short.len(), 4);
        assert!(kept(&[]).is_empty());
    }
}
