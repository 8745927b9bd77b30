//! The streamlines of −∇U_t, with an arrow head every 70 points of screen length, drawn from
//! the style table.

use apf_figure::style::Symbol;

use super::shapes::{any_on_screen, arrow_head, polyline};
use super::{LayerView, Painting};
use crate::canvas::style;

/// The legend's symbols of the layer: the streamlines, when one is on screen.
pub fn symbols(view: &LayerView<'_>) -> Vec<Symbol> {
    let drawn = view.ctx.derived.streams.as_ref().is_some_and(|streams| {
        streams.lines.iter().any(|line| {
            line.points.len() >= 2 && any_on_screen(view.t, line.points.iter().copied())
        })
    });
    if drawn {
        vec![Symbol::Streamline]
    } else {
        Vec::new()
    }
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let Some(streams) = &p.ctx.derived.streams else {
        return;
    };
    let streamline = Symbol::Streamline.style();
    let heatmap = p.heatmap_shown();
    let head = style::color(streamline.stroke_over(heatmap));
    for line in &streams.lines {
        let points = polyline(p.t, line.points.iter().copied());
        if points.len() < 2 {
            continue;
        }
        style::line(p.painter, &points, streamline, heatmap);
        let mut travelled = 0.0;
        for pair in points.windows(2) {
            let step = pair[1] - pair[0];
            travelled += step.length();
            if travelled > 70.0 && step.length() > 0.01 {
                travelled = 0.0;
                arrow_head(p.painter, pair[1], step, 6.0, head);
            }
        }
    }
}
