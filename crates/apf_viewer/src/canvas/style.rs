//! The adapter from `apf_figure`'s style table to egui: colours, strokes, and the drawing of a
//! symbol's marker, line, ring, disc and legend swatch. Every layer draws its symbols through
//! here, so the canvas draws each symbol as the exported figure does.

use apf_figure::style::{Rgba, Shape as Form, Style, Symbol};
use egui::{Color32, Painter, Pos2, Rect, Shape, Stroke, Vec2, pos2, vec2};

/// A table colour as an egui colour.
pub fn color(rgba: Rgba) -> Color32 {
    Color32::from_rgba_unmultiplied(rgba.r, rgba.g, rgba.b, rgba.a)
}

/// The stroke of `style`, over the heatmap or over a white background.
pub fn stroke(style: &Style, heatmap: bool) -> Stroke {
    Stroke::new(style.width, color(style.stroke_over(heatmap)))
}

/// The strokes `style` draws with, bottom first: its casing (if any), then its own.
fn strokes(style: &Style, heatmap: bool) -> Vec<Stroke> {
    style
        .casing
        .map(|casing| Stroke::new(casing.width, color(casing.color)))
        .into_iter()
        .chain(std::iter::once(stroke(style, heatmap)))
        .collect()
}

/// A polyline of `style` through screen `points`: casing first, dashed when the style is.
pub fn line(painter: &Painter, points: &[Pos2], style: &Style, heatmap: bool) {
    painter.extend(line_shapes(points, style, heatmap));
}

/// The shapes [`line()`] paints.
pub fn line_shapes(points: &[Pos2], style: &Style, heatmap: bool) -> Vec<Shape> {
    if points.len() < 2 {
        return Vec::new();
    }
    let mut shapes = Vec::new();
    for stroke in strokes(style, heatmap) {
        match style.dash {
            Some(dash) => shapes.extend(Shape::dashed_line(points, stroke, dash.on, dash.off)),
            None => shapes.push(Shape::line(points.to_vec(), stroke)),
        }
    }
    shapes
}

/// A disc of `radius` screen points about `center`, filled and outlined as `style` says.
pub fn disc(painter: &Painter, center: Pos2, radius: f32, style: &Style) {
    let fill = style.fill.map_or(Color32::TRANSPARENT, color);
    painter.circle(center, radius, fill, stroke(style, true));
}

/// The shapes of a region bounded by the closed screen polyline `outline` (a wall's or polygon's
/// body), filled and outlined as `style` says. The fill comes from the core's ear clipping; an
/// outline that crosses itself (see [`apf_core::Shape::outline`]) is drawn unfilled.
pub fn region_shapes(outline: &[Pos2], style: &Style) -> Vec<Shape> {
    if outline.len() < 3 {
        return Vec::new();
    }
    let mut shapes = Vec::new();
    if let Some(fill) = style.fill.map(color) {
        let points: Vec<apf_core::DVec2> = outline
            .iter()
            .map(|p| apf_core::DVec2::new(f64::from(p.x), f64::from(p.y)))
            .collect();
        if let Some(triangles) = apf_core::shape::triangulate(&points) {
            let mut mesh = egui::Mesh::default();
            for p in outline {
                mesh.colored_vertex(*p, fill);
            }
            for [a, b, c] in triangles {
                mesh.add_triangle(a as u32, b as u32, c as u32);
            }
            shapes.push(Shape::mesh(mesh));
        }
    }
    shapes.push(Shape::closed_line(outline.to_vec(), stroke(style, true)));
    shapes
}

/// The vertices of a marker's polygon about `center`.
fn polygon(style: &Style, center: Pos2) -> Vec<Pos2> {
    style
        .shape
        .polygon(f64::from(style.size))
        .into_iter()
        .map(|[x, y]| center + vec2(x as f32, y as f32))
        .collect()
}

/// The fill of a polygon that may not be convex (the star) but is star-shaped about `center`:
/// one triangle from the centre to each edge, as one mesh so no seam shows between them.
fn fill_star_shaped(painter: &Painter, center: Pos2, points: &[Pos2], fill: Color32) {
    let mut mesh = egui::Mesh::default();
    mesh.colored_vertex(center, fill);
    for p in points {
        mesh.colored_vertex(*p, fill);
    }
    let n = points.len() as u32;
    for k in 0..n {
        mesh.add_triangle(0, 1 + k, 1 + (k + 1) % n);
    }
    painter.add(Shape::mesh(mesh));
}

/// The marker of `style` at `center`; a tick lies across the unit direction `along` (screen,
/// y down). Lines, rings and discs have no marker (see [`line()`], [`disc`]).
pub fn marker(painter: &Painter, center: Pos2, style: &Style, along: Vec2) {
    let size = style.size;
    let outline = stroke(style, true);
    match style.shape {
        Form::Circle => {
            if let Some(casing) = style.casing {
                painter.circle_stroke(center, size, Stroke::new(casing.width, color(casing.color)));
            }
            painter.circle(
                center,
                size,
                style.fill.map_or(Color32::TRANSPARENT, color),
                outline,
            );
        }
        Form::Star | Form::Diamond | Form::Square | Form::Triangle => {
            let points = polygon(style, center);
            if let Some(fill) = style.fill {
                fill_star_shaped(painter, center, &points, color(fill));
            }
            for stroke in strokes(style, true) {
                painter.add(Shape::closed_line(points.clone(), stroke));
            }
        }
        Form::Cross | Form::Tick => {
            let across = along.rot90();
            let place = |[x, y]: [f64; 2]| match style.shape {
                Form::Tick => center - across * (y as f32),
                _ => center + vec2(x as f32, y as f32),
            };
            for stroke in strokes(style, true) {
                for [a, b] in style.shape.segments(f64::from(size)) {
                    painter.line_segment([place(a), place(b)], stroke);
                }
            }
        }
        Form::Line | Form::Ring | Form::Disc => {}
    }
}

/// The swatch of `symbol` in a legend row `rect`: a short stroke for lines and rings, a disc
/// for discs, the marker otherwise, as on the legend's white box.
pub fn swatch(painter: &Painter, rect: Rect, symbol: Symbol) {
    let style = symbol.style();
    let c = rect.center();
    match style.shape {
        Form::Line | Form::Ring => line(
            painter,
            &[pos2(rect.left(), c.y), pos2(rect.right(), c.y)],
            style,
            false,
        ),
        Form::Disc => disc(painter, c, (rect.height() * 0.4).min(6.0), style),
        _ => {
            // A marker larger than the row is drawn to the row's size.
            let fitted = Style {
                size: style.size.min(rect.height() * 0.5),
                ..*style
            };
            marker(painter, c, &fitted, vec2(1.0, 0.0));
        }
    }
}
