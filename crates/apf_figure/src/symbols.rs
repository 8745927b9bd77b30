//! The style table ([`crate::style`]) as SVG: the attributes of a symbol's strokes and fill, its
//! marker at a point, and its swatch in the legend.

use std::fmt::Write as _;

use crate::style::{Rgba, Shape, Style};

/// `fill="…"` with its opacity, or `fill="none"`.
fn fill_attrs(fill: Option<Rgba>) -> String {
    match fill {
        Some(color) if color.a == 255 => format!(r#"fill="{}""#, color.hex()),
        Some(color) => format!(
            r#"fill="{}" fill-opacity="{:.3}""#,
            color.hex(),
            color.opacity()
        ),
        None => r#"fill="none""#.to_owned(),
    }
}

/// `stroke="…"` with its opacity and width (and the dash pattern when `dashed`).
fn stroke_attrs(color: Rgba, width: f32, dash: Option<(f32, f32)>) -> String {
    let mut attrs = format!(r#"stroke="{}""#, color.hex());
    if color.a != 255 {
        let _ = write!(attrs, r#" stroke-opacity="{:.3}""#, color.opacity());
    }
    let _ = write!(attrs, r#" stroke-width="{width}""#);
    if let Some((on, off)) = dash {
        let _ = write!(attrs, r#" stroke-dasharray="{on} {off}""#);
    }
    attrs
}

/// The attributes of each stroke a line or ring of `style` is drawn with, bottom first: its
/// casing (if any), then its own stroke (the one for a white background when there is no
/// `heatmap`). With `filled`, the last one also carries the style's fill.
pub fn stroke_layers(style: &Style, heatmap: bool, filled: bool) -> Vec<String> {
    let dash = style.dash.map(|d| (d.on, d.off));
    let mut layers = Vec::with_capacity(2);
    if let Some(casing) = style.casing {
        layers.push(format!(
            r#"fill="none" {}"#,
            stroke_attrs(casing.color, casing.width, dash)
        ));
    }
    let fill = if filled { style.fill } else { None };
    layers.push(format!(
        "{} {}",
        fill_attrs(fill),
        stroke_attrs(style.stroke_over(heatmap), style.width, dash)
    ));
    layers
}

/// `points` (pixels) as an SVG path's data, closed or not.
fn path_data(points: &[[f64; 2]], closed: bool) -> String {
    let mut d = String::with_capacity(points.len() * 16);
    for (k, [x, y]) in points.iter().enumerate() {
        let _ = write!(d, "{}{x:.2},{y:.2}", if k == 0 { "M" } else { " L" });
    }
    if closed {
        d.push_str(" Z");
    }
    d
}

/// The marker of `style` centred on `(x, y)`, for the fixed-size shapes; a [`Shape::Tick`] lies
/// across the direction `along` (a unit vector in pixels, y down). Empty for lines, rings and
/// discs, which are drawn at their world size.
pub fn marker(style: &Style, x: f64, y: f64, along: (f64, f64)) -> String {
    let size = f64::from(style.size);
    let at = |[px, py]: [f64; 2]| [x + px, y + py];
    let mut out = String::new();
    match style.shape {
        Shape::Circle => {
            for attrs in stroke_layers(style, true, true) {
                let _ = write!(
                    out,
                    r#"<circle cx="{x:.2}" cy="{y:.2}" r="{size:.2}" {attrs}/>"#
                );
            }
        }
        Shape::Star | Shape::Diamond | Shape::Square | Shape::Triangle => {
            let points: Vec<[f64; 2]> = style.shape.polygon(size).into_iter().map(at).collect();
            let d = path_data(&points, true);
            for attrs in stroke_layers(style, true, true) {
                let _ = write!(out, r#"<path d="{d}" {attrs}/>"#);
            }
        }
        Shape::Cross | Shape::Tick => {
            // The tick's bar is upright in the table; turn it to lie across `along`.
            let (ux, uy) = along;
            let turn = |[px, py]: [f64; 2]| match style.shape {
                Shape::Tick => [x - py * uy, y + py * ux],
                _ => [x + px, y + py],
            };
            let d: String = style
                .shape
                .segments(size)
                .into_iter()
                .map(|[a, b]| path_data(&[turn(a), turn(b)], false))
                .collect::<Vec<_>>()
                .join(" ");
            for attrs in stroke_layers(style, true, false) {
                let _ = write!(out, r#"<path d="{d}" {attrs}/>"#);
            }
        }
        Shape::Line | Shape::Ring | Shape::Disc => {}
    }
    out
}

/// The legend's swatch of `style`, drawn about the origin in a box 22 pixels wide, on the
/// legend's white box: a short stroke for lines and rings, a disc for discs, the marker
/// otherwise.
pub fn swatch(style: &Style) -> String {
    match style.shape {
        Shape::Line | Shape::Ring => stroke_layers(style, false, false)
            .into_iter()
            .map(|attrs| format!(r#"<line x1="0" y1="0" x2="22" y2="0" {attrs}/>"#))
            .collect(),
        Shape::Disc => stroke_layers(style, false, true)
            .into_iter()
            .map(|attrs| format!(r#"<circle cx="11" cy="0" r="6" {attrs}/>"#))
            .collect(),
        _ => marker(style, 11.0, 0.0, (1.0, 0.0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::style::Symbol;

    #[test]
    fn the_markup_carries_the_table() {
        let goal = Symbol::Goal.style();
        let star = marker(goal, 10.0, 20.0, (1.0, 0.0));
        assert!(star.starts_with("<path d=\"M10.00,10.00 L"), "{star}");
        assert!(star.contains(&format!(r#"fill="{}""#, goal.fill.expect("filled").hex())));
        let path = Symbol::HolonomicPath.style();
        let layers = stroke_layers(path, true, false);
        assert_eq!(layers.len(), 2, "casing and stroke");
        assert!(
            layers[1].contains(&path.stroke.hex())
                && layers[1].contains("stroke-dasharray=\"6 3\"")
        );
        let isoline = Symbol::Isoline.style();
        assert!(
            swatch(isoline).contains("#555555"),
            "grey on the legend's white"
        );
        assert!(
            stroke_layers(isoline, true, false)[0].contains("#ffffff"),
            "white on the heatmap"
        );
        // A tick across a horizontal axis is upright; across a vertical one, level.
        let tick = Symbol::TangencyPoint.style();
        assert!(marker(tick, 0.0, 0.0, (1.0, 0.0)).contains("M0.00,-7.00 L0.00,7.00"));
        assert!(marker(tick, 0.0, 0.0, (0.0, 1.0)).contains("M7.00,0.00 L-7.00,0.00"));
    }
}
