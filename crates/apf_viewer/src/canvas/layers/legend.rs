//! The canvas's key, one layer of the table: the legend naming every symbol the shown layers
//! draw (top-right corner), the heatmap's colour bar (bottom-right, when the heatmap is shown)
//! and the scale bar in metres (bottom-left). All three keep to the corners, away from the
//! scene's centre, and shrink on a narrow (phone) canvas.

use apf_figure::style::Symbol;
use egui::{Color32, FontId, Painter, Pos2, Rect, Stroke, StrokeKind, pos2, vec2};

use super::{LayerView, Painting, colorbar, legend_symbols, scale_bar};
use crate::canvas::style;

/// Below this canvas width, in points, the key is drawn compact, and the legend folds behind
/// its "Legend" button (it would cover a third of a phone's canvas).
pub const COMPACT_WIDTH: f32 = 520.0;
/// The height kept above a compact legend for its button.
pub const BUTTON_ROOM: f32 = 28.0;

/// Whether the legend is drawn on a canvas of `rect`: always on a wide one; on a compact one
/// once its button opened it.
pub fn expanded(session: &crate::session::Session, rect: Rect) -> bool {
    rect.width() >= COMPACT_WIDTH || session.legend_open
}

/// The sizes of the key's parts, in screen points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeyMetrics {
    /// The text size.
    pub font: f32,
    /// A legend row's height.
    pub row: f32,
    /// A swatch's width.
    pub swatch: f32,
    /// The gap from the canvas's edges and the boxes' padding.
    pub margin: f32,
    /// The colour bar's length.
    pub bar: f32,
}

impl KeyMetrics {
    /// The sizes on a canvas of `rect`: compact below [`COMPACT_WIDTH`].
    pub fn for_canvas(rect: Rect) -> Self {
        if rect.width() < COMPACT_WIDTH {
            Self {
                font: 10.5,
                row: 13.0,
                swatch: 16.0,
                margin: 6.0,
                bar: 110.0,
            }
        } else {
            Self {
                font: 12.5,
                row: 16.0,
                swatch: 22.0,
                margin: 10.0,
                bar: 170.0,
            }
        }
    }

    /// The font of the key's text.
    pub fn font_id(&self) -> FontId {
        FontId::proportional(self.font)
    }
}

/// The key's boxes: white and nearly opaque, as a figure's legend, so that the swatches read
/// as on paper.
pub const BOX_FILL: Color32 = Color32::from_rgba_premultiplied(240, 240, 240, 235);
/// The key's text.
pub const TEXT: Color32 = Color32::from_rgb(25, 25, 25);

/// A box of the key behind `rect`, grown by the padding.
pub fn key_box(painter: &Painter, rect: Rect, metrics: &KeyMetrics) -> Rect {
    let outer = rect.expand(metrics.margin * 0.6);
    painter.rect(
        outer,
        4.0,
        BOX_FILL,
        Stroke::new(1.0, Color32::from_gray(90)),
        StrokeKind::Inside,
    );
    outer
}

/// The most rows in one column of the legend on a wide canvas; past it, the legend takes two
/// columns, to keep out of the scene below it. A compact (phone) canvas has the height to
/// spare and keeps one.
const ROWS_PER_COLUMN: usize = 8;

/// The legend box in the top corner that hides the fewest of `markers` (screen points; the
/// top-right one on a tie, the top-left one only when `left_free`): one row per symbol, its
/// swatch and its name. Returns where it was drawn (`None` when there is nothing to list).
fn legend_box(
    painter: &Painter,
    canvas: Rect,
    symbols: &[Symbol],
    markers: &[Pos2],
    left_free: bool,
    m: &KeyMetrics,
) -> Option<Rect> {
    if symbols.is_empty() {
        return None;
    }
    let galleys: Vec<_> = symbols
        .iter()
        .map(|s| painter.layout_job(crate::math_text::job(s.name(), &m.font_id(), TEXT)))
        .collect();
    let compact = canvas.width() < COMPACT_WIDTH;
    let rows = if compact {
        symbols.len()
    } else {
        symbols
            .len()
            .div_ceil(symbols.len().div_ceil(ROWS_PER_COLUMN))
    };
    let gap = 12.0;
    let column_widths: Vec<f32> = galleys
        .chunks(rows)
        .map(|column| m.swatch + 6.0 + column.iter().map(|g| g.size().x).fold(0.0, f32::max))
        .collect();
    let width = column_widths.iter().sum::<f32>() + gap * (column_widths.len() - 1) as f32;
    let size = vec2(width, m.row * rows as f32);
    let top = canvas.top() + 2.0 * m.margin + if compact { BUTTON_ROOM } else { 0.0 };
    let right = Rect::from_min_size(pos2(canvas.right() - 2.0 * m.margin - width, top), size);
    let left = Rect::from_min_size(pos2(canvas.left() + 2.0 * m.margin, top), size);
    let hidden = |r: Rect| {
        markers
            .iter()
            .filter(|p| r.expand(10.0).contains(**p))
            .count()
    };
    let inner = if left_free && hidden(left) < hidden(right) {
        left
    } else {
        right
    };
    let outer = key_box(painter, inner, m);
    let mut column_lefts = vec![inner.left()];
    for width in &column_widths {
        let last = column_lefts.last().copied().unwrap_or(inner.left());
        column_lefts.push(last + width + gap);
    }
    for (k, (symbol, galley)) in symbols.iter().zip(galleys).enumerate() {
        let (column, row) = (k / rows, k % rows);
        let row_top = inner.top() + m.row * row as f32;
        let swatch = Rect::from_min_size(
            pos2(column_lefts[column], row_top + 1.0),
            vec2(m.swatch, m.row - 2.0),
        );
        style::swatch(painter, swatch, *symbol);
        let text_at = pos2(
            swatch.right() + 6.0,
            row_top + (m.row - galley.size().y) * 0.5,
        );
        painter.galley(text_at, galley, TEXT);
    }
    Some(outer)
}

/// The legend of `symbols` in the top-right corner of a view of `rect`, where the legend is
/// expanded there (see [`expanded`]): the 3D view's legend, whose top-left corner holds the
/// camera's controls. Returns where it was drawn.
pub fn paint_at_right(
    painter: &Painter,
    session: &crate::session::Session,
    rect: Rect,
    symbols: &[Symbol],
) -> Option<Rect> {
    let metrics = KeyMetrics::for_canvas(rect);
    expanded(session, rect)
        .then(|| legend_box(painter, rect, symbols, &[], false, &metrics))
        .flatten()
}

/// Where the key's parts were drawn in the last frame, in egui points (for the tests).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KeyRects {
    /// The legend box, when it listed anything.
    pub legend: Option<Rect>,
    /// The colour bar's box, when the heatmap was shown.
    pub colorbar: Option<Rect>,
    /// The scale bar's box.
    pub scale_bar: Option<Rect>,
}

fn key_rects_id() -> egui::Id {
    egui::Id::NULL.with("apf_canvas_key_rects")
}

/// Where the key's parts were drawn in the last frame; `None` when the key was not drawn.
pub fn key_rects(ctx: &egui::Context) -> Option<KeyRects> {
    ctx.data(|d| d.get_temp::<KeyRects>(key_rects_id()))
}

/// The scene's markers on screen, which the legend should not hide: the goal, the start, the
/// obstacles, the attractors and the critical points.
fn marker_points(view: &LayerView<'_>) -> Vec<Pos2> {
    let scene = view.ctx.shown_scene();
    [scene.goal.position, scene.robot.start]
        .into_iter()
        .chain(scene.obstacles.iter().map(apf_core::Obstacle::position))
        .chain(scene.attractors.iter().map(|a| a.position))
        .chain(
            view.outputs
                .report
                .critical_points
                .iter()
                .map(|p| p.position),
        )
        .map(|p| view.t.to_screen(p))
        .collect()
}

/// The legend's symbols of the layer: none of its own.
pub fn symbols(_view: &LayerView<'_>) -> Vec<Symbol> {
    Vec::new()
}

/// Paints the layer: the legend, the colour bar and the scale bar.
pub fn paint(p: &mut Painting<'_>) {
    let view = p.view();
    let metrics = KeyMetrics::for_canvas(p.t.rect);
    let legend = expanded(p.ctx.session, p.t.rect)
        .then(|| {
            legend_box(
                p.painter,
                p.t.rect,
                &legend_symbols(&view),
                &marker_points(&view),
                p.ctx.derived.sweep.is_none(),
                &metrics,
            )
        })
        .flatten();
    let colorbar = view.heatmap_shown().then(|| {
        let scale = p.outputs.heat_scale(p.ctx.settings.heat_scale);
        colorbar::paint(p.painter, p.t.rect, &scale, &metrics)
    });
    let scale_bar = scale_bar::paint(p.painter, p.t, &metrics);
    let rects = KeyRects {
        legend,
        colorbar,
        scale_bar,
    };
    p.painter
        .ctx()
        .data_mut(|d| d.insert_temp(key_rects_id(), rects));
}
