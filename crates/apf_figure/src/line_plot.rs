//! A line plot: curves y(x) in solid, dashed or dotted lines, square markers with labels,
//! vertical guide lines, axes with nice ticks and a legend, as a self-contained SVG. The
//! paper's profiles (Figures 5, 7b and B1) are drawn with it.

use std::fmt::Write as _;

use crate::FigureError;
use crate::layout::{PlotRect, escape, legend_box};
use crate::style::{Rgba, Shape};
use crate::ticks::{nice_ticks, tick_label};

/// The dash pattern of a curve or a guide.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineDash {
    /// A continuous line.
    Solid,
    /// Dashes four times the line's width long.
    Dashed,
    /// Round dots one line width apart.
    Dotted,
}

impl LineDash {
    /// The SVG stroke attributes of the pattern for a line `width` pixels wide (empty for solid).
    fn attrs(self, width: f32) -> String {
        let w = f64::from(width);
        match self {
            Self::Solid => String::new(),
            Self::Dashed => format!(
                r#" stroke-dasharray="{:.1} {:.1}""#,
                4.0 * w + 4.0,
                2.0 * w + 3.0
            ),
            Self::Dotted => format!(
                r#" stroke-dasharray="0.1 {:.1}" stroke-linecap="round""#,
                2.0 * w + 1.0
            ),
        }
    }
}

/// One curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Its name in the legend.
    pub label: String,
    /// Its points (x, y), in the order they are joined; a point that is not finite breaks the
    /// line.
    pub points: Vec<[f64; 2]>,
    /// Its colour.
    pub color: Rgba,
    /// Its width, in pixels.
    pub width: f32,
    /// Its dash pattern.
    pub dash: LineDash,
}

/// A square marker at a point of the plot (a saddle, a tangency), with an optional text beside it.
#[derive(Clone, Debug, PartialEq)]
pub struct PointMark {
    /// Its name in the legend (one entry for all the marks of one name).
    pub legend: String,
    /// Where it is, (x, y).
    pub at: [f64; 2],
    /// A short text written beside it, e.g. `x̃'`.
    pub text: Option<String>,
}

/// A vertical line across the plot at one x (a radius, a root), named in the legend.
#[derive(Clone, Debug, PartialEq)]
pub struct Guide {
    /// Its name in the legend (one entry for all the guides of one name).
    pub legend: String,
    /// Where it is.
    pub x: f64,
    /// Its colour.
    pub color: Rgba,
    /// Its dash pattern.
    pub dash: LineDash,
}

/// What a line plot shows.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePlot {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// An optional title above the plot.
    pub title: Option<String>,
    /// The x axis' title, with its unit.
    pub x_label: String,
    /// The y axis' title.
    pub y_label: String,
    /// The curves, drawn in order.
    pub series: Vec<Series>,
    /// The square markers, drawn over the curves.
    pub marks: Vec<PointMark>,
    /// The vertical guides, drawn under the curves.
    pub guides: Vec<Guide>,
    /// The x range shown; `None` fits the curves.
    pub x_range: Option<[f64; 2]>,
    /// The y range shown; `None` fits the curves and the marks. Curves that leave it are cut at
    /// its border.
    pub y_range: Option<[f64; 2]>,
}

impl Default for LinePlot {
    fn default() -> Self {
        Self {
            width: 1200,
            height: 900,
            title: None,
            x_label: String::new(),
            y_label: String::new(),
            series: Vec::new(),
            marks: Vec::new(),
            guides: Vec::new(),
            x_range: None,
            y_range: None,
        }
    }
}

const MARGIN_LEFT: f64 = 90.0;
const MARGIN_RIGHT: f64 = 30.0;
const MARGIN_TOP: f64 = 50.0;
const MARGIN_BOTTOM: f64 = 70.0;
/// The half-side of a square marker, in pixels.
const MARK_SIZE: f64 = 6.0;

/// Data (x, y) to pixels (y down) over a plot rectangle.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Axes {
    rect: PlotRect,
    x: [f64; 2],
    y: [f64; 2],
}

impl Axes {
    fn px(&self, [x, y]: [f64; 2]) -> (f64, f64) {
        (
            self.rect.left + (x - self.x[0]) / (self.x[1] - self.x[0]) * self.rect.width,
            self.rect.top + (self.y[1] - y) / (self.y[1] - self.y[0]) * self.rect.height,
        )
    }
}

/// The plot as a self-contained SVG document. Refused when the size is out of range or no curve
/// has two finite points to fit the axes to.
pub fn line_plot_svg(plot: &LinePlot) -> Result<String, FigureError> {
    crate::parse_size(&format!("{}x{}", plot.width, plot.height))?;
    let x = plot.x_range.or_else(|| fitted(plot, 0)).ok_or_else(empty)?;
    let y = plot.y_range.or_else(|| fitted(plot, 1)).ok_or_else(empty)?;
    let (width, height) = (f64::from(plot.width), f64::from(plot.height));
    let axes = Axes {
        rect: PlotRect {
            left: MARGIN_LEFT,
            top: MARGIN_TOP,
            width: (width - MARGIN_LEFT - MARGIN_RIGHT).max(50.0),
            height: (height - MARGIN_TOP - MARGIN_BOTTOM).max(50.0),
        },
        x,
        y,
    };
    let rect = axes.rect;
    let mut svg = String::with_capacity(1 << 16);
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" font-family="DejaVu Sans, sans-serif" font-size="14">"#,
        plot.width, plot.height, plot.width, plot.height
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        svg,
        r#"<defs><clipPath id="plot"><rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}"/></clipPath></defs>"#,
        rect.left, rect.top, rect.width, rect.height
    );
    if let Some(title) = &plot.title {
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="30" font-size="18" text-anchor="middle">{}</text>"#,
            rect.left + rect.width / 2.0,
            escape(title)
        );
    }
    grid_and_ticks(&mut svg, &axes, plot);
    let _ = writeln!(svg, r#"<g clip-path="url(#plot)">"#);
    let mut entries: Vec<(String, String)> = Vec::new();
    for guide in &plot.guides {
        let (px, _) = axes.px([guide.x, y[0]]);
        let _ = writeln!(
            svg,
            r#"<line x1="{px:.2}" y1="{:.2}" x2="{px:.2}" y2="{:.2}" stroke="{}" stroke-width="1.4"{}/>"#,
            rect.top,
            rect.top + rect.height,
            guide.color.hex(),
            guide.dash.attrs(1.4)
        );
        push_once(&mut entries, &guide.legend, || {
            line_swatch(guide.color, 1.4, guide.dash)
        });
    }
    let mut keep_clear = Vec::new();
    for series in &plot.series {
        let d = series_path(&axes, &series.points, &mut keep_clear);
        if !d.is_empty() {
            let _ = writeln!(
                svg,
                r#"<path d="{d}" fill="none" stroke="{}" stroke-width="{}" stroke-linejoin="round"{}/>"#,
                series.color.hex(),
                series.width,
                series.dash.attrs(series.width)
            );
        }
        push_once(&mut entries, &series.label, || {
            line_swatch(series.color, series.width, series.dash)
        });
    }
    let mut markers = Vec::new();
    for mark in &plot.marks {
        let (mx, my) = axes.px(mark.at);
        markers.push((mx, my));
        let _ = writeln!(svg, "{}", square(mx, my));
        if let Some(text) = &mark.text {
            let _ = writeln!(
                svg,
                r#"<text x="{:.2}" y="{:.2}" font-size="14">{}</text>"#,
                mx + MARK_SIZE + 4.0,
                my - MARK_SIZE - 4.0,
                escape(text)
            );
        }
        push_once(&mut entries, &mark.legend, || square(11.0, 0.0));
    }
    let _ = writeln!(svg, "</g>");
    let _ = writeln!(
        svg,
        r#"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="none" stroke="black" stroke-width="1.2"/>"#,
        rect.left, rect.top, rect.width, rect.height
    );
    legend_box(&mut svg, rect, &entries, &markers, &keep_clear);
    svg.push_str("</svg>\n");
    Ok(svg)
}

fn empty() -> FigureError {
    FigureError::Render("a line plot needs a curve with two finite points".to_owned())
}

/// The range of coordinate `axis` (0: x, 1: y) over the finite points of the curves and marks,
/// padded by 6 % of its span on the y axis; `None` without two distinct values.
fn fitted(plot: &LinePlot, axis: usize) -> Option<[f64; 2]> {
    let values = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p[0].is_finite() && p[1].is_finite())
        .map(|p| p[axis])
        .chain(plot.marks.iter().map(|m| m.at[axis]))
        .filter(|v| v.is_finite());
    let (low, high) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if high.partial_cmp(&low) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    let pad = if axis == 1 { 0.06 * (high - low) } else { 0.0 };
    Some([low - pad, high + pad])
}

/// The curve through `points` as SVG path data, cut where it leaves the y range by more than
/// the plot's height (so that no coordinate runs off to millions of pixels) and broken at points
/// that are not finite; every tenth point drawn is added to `keep_clear`.
fn series_path(axes: &Axes, points: &[[f64; 2]], keep_clear: &mut Vec<(f64, f64)>) -> String {
    let span = axes.y[1] - axes.y[0];
    let (low, high) = (axes.y[0] - span, axes.y[1] + span);
    let mut d = String::new();
    let mut pen_down = false;
    for (k, pair) in points.windows(2).enumerate() {
        let ([x0, y0], [x1, y1]) = (pair[0], pair[1]);
        if ![x0, y0, x1, y1].iter().all(|v| v.is_finite()) {
            pen_down = false;
            continue;
        }
        // The part of the segment within [low, high], by the parameter t along it.
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        if (y1 - y0).abs() > 0.0 {
            let (ta, tb) = ((low - y0) / (y1 - y0), (high - y0) / (y1 - y0));
            t0 = t0.max(ta.min(tb));
            t1 = t1.min(ta.max(tb));
        } else if !(low..=high).contains(&y0) {
            pen_down = false;
            continue;
        }
        if t0 > t1 {
            pen_down = false;
            continue;
        }
        let at = |t: f64| [x0 + (x1 - x0) * t, y0 + (y1 - y0) * t];
        let (ax, ay) = axes.px(at(t0));
        let (bx, by) = axes.px(at(t1));
        if !pen_down || t0 > 0.0 {
            let _ = write!(d, "M{ax:.2},{ay:.2}");
        }
        let _ = write!(d, "L{bx:.2},{by:.2}");
        pen_down = t1 >= 1.0;
        if k % 10 == 0 {
            keep_clear.push((bx, by));
        }
    }
    d
}

/// The legend entry `label` with the swatch `swatch()`, unless one of that label is there.
fn push_once(entries: &mut Vec<(String, String)>, label: &str, swatch: impl FnOnce() -> String) {
    if !label.is_empty() && !entries.iter().any(|(l, _)| l == label) {
        entries.push((label.to_owned(), swatch()));
    }
}

fn line_swatch(color: Rgba, width: f32, dash: LineDash) -> String {
    format!(
        r#"<line x1="0" y1="0" x2="22" y2="0" stroke="{}" stroke-width="{width}"{}/>"#,
        color.hex(),
        dash.attrs(width)
    )
}

/// An open black square (the style table's square shape) centred on (x, y).
fn square(x: f64, y: f64) -> String {
    let mut d = String::new();
    for (k, [px, py]) in Shape::Square.polygon(MARK_SIZE).iter().enumerate() {
        let _ = write!(
            d,
            "{}{:.2},{:.2}",
            if k == 0 { "M" } else { " L" },
            x + px,
            y + py
        );
    }
    format!(
        r#"<path d="{d} Z" fill="white" fill-opacity="0.6" stroke="black" stroke-width="1.6"/>"#
    )
}

/// The light grid, the zero line, the ticks with their labels and the axis titles.
fn grid_and_ticks(out: &mut String, axes: &Axes, plot: &LinePlot) {
    let rect = axes.rect;
    let bottom = rect.top + rect.height;
    let xs = nice_ticks(axes.x[0], axes.x[1], (rect.width / 110.0).max(2.0) as usize);
    let step_x = xs.get(1).zip(xs.first()).map_or(1.0, |(b, a)| b - a);
    for x in &xs {
        let (px, _) = axes.px([*x, axes.y[0]]);
        let _ = writeln!(
            out,
            r##"<line x1="{px:.2}" y1="{:.2}" x2="{px:.2}" y2="{bottom:.2}" stroke="#e6e6e6"/><line x1="{px:.2}" y1="{bottom:.2}" x2="{px:.2}" y2="{:.2}" stroke="black"/><text x="{px:.2}" y="{:.2}" text-anchor="middle">{}</text>"##,
            rect.top,
            bottom + 6.0,
            bottom + 24.0,
            tick_label(*x, step_x)
        );
    }
    let ys = nice_ticks(axes.y[0], axes.y[1], (rect.height / 80.0).max(2.0) as usize);
    let step_y = ys.get(1).zip(ys.first()).map_or(1.0, |(b, a)| b - a);
    for y in &ys {
        let (_, py) = axes.px([axes.x[0], *y]);
        let zero = *y == 0.0 || (y.abs() < 1e-9 * step_y);
        let _ = writeln!(
            out,
            r##"<line x1="{:.2}" y1="{py:.2}" x2="{:.2}" y2="{py:.2}" stroke="{}"/><line x1="{:.2}" y1="{py:.2}" x2="{:.2}" y2="{py:.2}" stroke="black"/><text x="{:.2}" y="{:.2}" text-anchor="end">{}</text>"##,
            rect.left,
            rect.left + rect.width,
            if zero { "#9a9a9a" } else { "#e6e6e6" },
            rect.left - 6.0,
            rect.left,
            rect.left - 10.0,
            py + 5.0,
            tick_label(*y, step_y)
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{:.2}" y="{:.2}" text-anchor="middle" font-size="16">{}</text>"#,
        rect.left + rect.width / 2.0,
        bottom + 52.0,
        escape(&plot.x_label)
    );
    let (cx, cy) = (22.0, rect.top + rect.height / 2.0);
    let _ = writeln!(
        out,
        r#"<text x="{cx:.2}" y="{cy:.2}" text-anchor="middle" font-size="16" transform="rotate(-90 {cx:.2} {cy:.2})">{}</text>"#,
        escape(&plot.y_label)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plot() -> LinePlot {
        let parabola: Vec<[f64; 2]> = (0..=40)
            .map(|k| {
                let x = -1.0 + f64::from(k) / 20.0;
                [x, x * x]
            })
            .collect();
        LinePlot {
            width: 600,
            height: 400,
            title: Some("a <test>".to_owned()),
            x_label: "x [m]".to_owned(),
            y_label: "y".to_owned(),
            series: vec![
                Series {
                    label: "x²".to_owned(),
                    points: parabola,
                    color: Rgba::rgb(0, 0, 0),
                    width: 2.0,
                    dash: LineDash::Dashed,
                },
                Series {
                    label: "a line that leaves the range".to_owned(),
                    points: vec![[-1.0, 0.0], [0.0, f64::NAN], [0.5, 0.5], [1.0, 1e12]],
                    color: Rgba::rgb(0, 90, 200),
                    width: 1.5,
                    dash: LineDash::Dotted,
                },
            ],
            marks: vec![PointMark {
                legend: "minimum".to_owned(),
                at: [0.0, 0.0],
                text: Some("x̃'".to_owned()),
            }],
            guides: vec![Guide {
                legend: "guide".to_owned(),
                x: 0.5,
                color: Rgba::rgb(200, 0, 0),
                dash: LineDash::Solid,
            }],
            x_range: None,
            y_range: Some([-0.2, 1.2]),
        }
    }

    #[test]
    fn the_plot_has_its_axes_legend_styles_and_marks() {
        let svg = line_plot_svg(&plot()).expect("plot");
        assert!(svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("a &lt;test&gt;"), "the title is escaped");
        assert!(svg.contains(">x [m]<") && svg.contains(r#"id="legend""#));
        for label in ["x²", "a line that leaves the range", "minimum", "guide"] {
            assert!(svg.contains(&format!(">{label}<")), "legend names {label}");
        }
        assert!(svg.contains("stroke-dasharray=\"12.0 7.0\""), "dashed");
        assert!(svg.contains("stroke-dasharray=\"0.1 4.0\""), "dotted");
        // The plot spans x from −1 to 1 over 480 px from 90 px: the mark at (0, 0) is at x = 330;
        // y from −0.2 to 1.2 over 280 px from 50 px: y = 0 is at 50 + 280 · 1.2 / 1.4 = 290.
        let square = square(330.0, 290.0);
        assert!(svg.contains(&square), "{square}");
        // The ticks are nice numbers in range.
        for tick in [">-1.0<", ">0.0<", ">1.0<"] {
            assert!(svg.contains(tick), "{tick}");
        }
        // The far point is cut where the segment leaves the band (y ≤ 2.6), not written as 1e12.
        assert!(!svg.contains("e12") && !svg.contains("NaN"));
        assert_eq!(line_plot_svg(&plot()).expect("plot"), svg, "deterministic");
    }

    #[test]
    fn a_segment_is_cut_at_the_band_and_broken_at_gaps() {
        let axes = Axes {
            rect: PlotRect {
                left: 0.0,
                top: 0.0,
                width: 100.0,
                height: 100.0,
            },
            x: [0.0, 1.0],
            y: [0.0, 1.0],
        };
        let mut clear = Vec::new();
        // From (0, 0) to (1, 10): cut at y = 2 (the band is one span beyond the range), t = 0.2.
        let d = series_path(&axes, &[[0.0, 0.0], [1.0, 10.0]], &mut clear);
        assert_eq!(d, "M0.00,100.00L20.00,-100.00");
        let d = series_path(
            &axes,
            &[
                [0.0, 0.0],
                [0.5, 0.5],
                [0.6, f64::INFINITY],
                [0.8, 0.5],
                [1.0, 0.0],
            ],
            &mut clear,
        );
        assert_eq!(d.matches('M').count(), 2, "{d}");
        assert!(
            line_plot_svg(&LinePlot::default()).is_err(),
            "nothing to fit"
        );
    }
}
