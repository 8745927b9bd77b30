//! Lays a scene out as an SVG figure: plot frame with equal axes in metres, layers, colorbar and
//! legend.

use std::fmt::Write as _;

use apf_core::analysis::{self, HeatScale, HeatScaling, LevelSpacing};
use apf_core::{DVec2, Field, Region, Scene};
use base64::Engine as _;

use crate::clip::{CircleOutline, circle_outline};
use crate::colormap::{family, viridis};
use crate::decimate::{MAX_FIGURE_PATH_POINTS, simplify_to};
use crate::family::PathFamily;
use crate::scene_marks::{
    draw_attractor_axes, draw_attractors, draw_critical_points, draw_goal_and_start,
    draw_obstacles, draw_paths,
};
use crate::style::{Rgba, Symbol};
use crate::symbols::{stroke_layers, swatch};
use crate::ticks::{heat_ticks, nice_ticks, tick_label};
use crate::{FigureError, Layers};

/// How a figure's heatmap maps U_t to colours.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HeatmapScale {
    /// Fitted to the scene with this scaling, by [`HeatScale::for_scene`] over the scene's
    /// region, as the viewer fits its canvas: `apf render`'s default.
    Fitted(HeatScaling),
    /// This scale, as it is: the viewer's export passes its canvas's.
    Fixed(HeatScale),
}

impl Default for HeatmapScale {
    /// Fitted, with the default scaling (the viewer's default too).
    fn default() -> Self {
        Self::Fitted(HeatScaling::default())
    }
}

impl HeatmapScale {
    /// The scale for the field of `scene`.
    pub fn resolve(&self, field: &Field, scene: &Scene) -> HeatScale {
        match *self {
            Self::Fitted(scaling) => HeatScale::for_scene(field, scene.default_region(), scaling),
            Self::Fixed(scale) => scale,
        }
    }
}

/// What to draw and how large.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The layers.
    pub layers: Layers,
    /// The number of isolines.
    pub isolines: usize,
    /// The number of streamline seeds.
    pub streamlines: usize,
    /// An optional title above the plot.
    pub title: Option<String>,
    /// A family of paths (a sweep) drawn over the layers, coloured by value, with the legend.
    pub family: Option<PathFamily>,
    /// The heatmap's colour scale.
    pub heat_scale: HeatmapScale,
}

impl Default for Figure {
    fn default() -> Self {
        Self {
            width: 1600,
            height: 1200,
            layers: Layers::default(),
            isolines: 20,
            streamlines: 48,
            title: None,
            family: None,
            heat_scale: HeatmapScale::default(),
        }
    }
}

const MARGIN_LEFT: f64 = 78.0;
const MARGIN_RIGHT: f64 = 120.0;
const MARGIN_TOP: f64 = 44.0;
const MARGIN_BOTTOM: f64 = 64.0;

/// World (metres, y up) to SVG pixels (y down), with equal scales on both axes.
pub(crate) struct Frame {
    /// The world region the plot shows.
    pub world: Region,
    /// The plot's left edge, in pixels.
    pub left: f64,
    /// The plot's top edge, in pixels.
    pub top: f64,
    /// Pixels per metre.
    pub scale: f64,
}

impl Frame {
    /// World → pixels.
    pub fn px(&self, p: DVec2) -> (f64, f64) {
        (
            self.left + (p.x - self.world.min.x) * self.scale,
            self.top + (self.world.max.y - p.y) * self.scale,
        )
    }
    fn width(&self) -> f64 {
        self.world.size().x * self.scale
    }
    fn height(&self) -> f64 {
        self.world.size().y * self.scale
    }
}

/// A path through world `points` with the attributes `style`.
pub(crate) fn polyline(
    out: &mut String,
    frame: &Frame,
    points: &[DVec2],
    closed: bool,
    style: &str,
) {
    if points.len() < 2 {
        return;
    }
    let mut d = String::with_capacity(points.len() * 16);
    for (k, p) in points.iter().enumerate() {
        let (x, y) = frame.px(*p);
        let _ = write!(d, "{}{x:.2},{y:.2}", if k == 0 { "M" } else { " L" });
    }
    if closed {
        d.push_str(" Z");
    }
    let _ = writeln!(out, r#"<path d="{d}" {style}/>"#);
}

/// A circle of `radius_m` metres. One that misses the plot is left out; one far larger than the
/// plot (an active region R* of thousands of pixels) is drawn as the arc over the plot only, so
/// that its dashes do not run around millions of pixels of circumference.
pub(crate) fn circle(out: &mut String, frame: &Frame, center: DVec2, radius_m: f64, style: &str) {
    let (x, y) = frame.px(center);
    let r = radius_m * frame.scale;
    let plot = (
        frame.left,
        frame.top,
        frame.left + frame.width(),
        frame.top + frame.height(),
    );
    match circle_outline((x, y), r, plot) {
        CircleOutline::Hidden => {}
        CircleOutline::Whole => {
            let _ = writeln!(
                out,
                r#"<circle cx="{x:.2}" cy="{y:.2}" r="{r:.2}" {style}/>"#
            );
        }
        CircleOutline::Arc { start, end } => {
            let samples = 512;
            let mut d = String::with_capacity(samples * 20);
            for k in 0..=samples {
                let angle = start + (end - start) * k as f64 / samples as f64;
                let (px, py) = (x + r * angle.cos(), y + r * angle.sin());
                let _ = write!(d, "{}{px:.2},{py:.2}", if k == 0 { "M" } else { " L" });
            }
            let _ = writeln!(out, r#"<path d="{d}" {style}/>"#);
        }
    }
}

/// The figure of `scene` as a self-contained SVG document.
pub fn figure_svg(scene: &Scene, figure: &Figure) -> Result<String, FigureError> {
    // The size limits of `parse_size` hold for every caller (the viewer's export too).
    crate::parse_size(&format!("{}x{}", figure.width, figure.height))?;
    let field = Field::new(scene)?;
    let plot = plot_size(figure);
    let frame = plot_frame(scene, plot);
    let mut svg = String::with_capacity(1 << 20);
    open_svg(&mut svg, figure, &frame);

    let grid = sample_grid(&field, frame.world, plot);
    // The scale of `apf_core`, fitted to the scene as the viewer's canvas fits it.
    let color = figure.heat_scale.resolve(&field, scene);
    let mut legend = Legend::for_scene(scene);
    if figure.layers.heatmap {
        draw_heatmap(&mut svg, &frame, &grid, &color)?;
    }
    if figure.layers.isolines {
        draw_isolines(&mut svg, &frame, &grid, figure, &mut legend);
    }
    if figure.layers.streamlines {
        draw_streamlines(&mut svg, &frame, &field, figure.streamlines, &mut legend);
    }
    draw_attractor_axes(&mut svg, &frame, scene, &mut legend);
    draw_obstacles(&mut svg, &frame, scene, &mut legend);
    draw_attractors(&mut svg, &frame, scene, &field, &mut legend);
    if figure.layers.path {
        draw_paths(
            &mut svg,
            &frame,
            scene,
            &field,
            figure.layers.heatmap,
            &mut legend,
        );
    }
    if let Some(paths) = &figure.family {
        family_paths(&mut svg, &frame, paths, &mut legend);
        legend.keep_clear.extend(
            paths
                .members
                .iter()
                .flat_map(|(_, path)| path.iter().copied()),
        );
    }
    draw_goal_and_start(&mut svg, &frame, scene, &field, &mut legend);
    if figure.layers.critical {
        draw_critical_points(&mut svg, &frame, scene, &field, &mut legend);
    }
    let _ = writeln!(svg, "</g>");

    axes(&mut svg, &frame);
    if figure.layers.heatmap {
        colorbar(&mut svg, &frame, &color);
    }
    legend.sort();
    draw_legend(
        &mut svg,
        &frame,
        &legend.entries,
        &legend.markers,
        &legend.keep_clear,
    );
    svg.push_str("</svg>\n");
    Ok(svg)
}

/// What the layers give the legend: its entries, and the points it must not hide.
pub(crate) struct Legend {
    /// Each entry's label and its swatch (SVG drawn about the origin): the scene's symbols in
    /// the style table's order once sorted, then the family's.
    pub entries: Vec<(String, String)>,
    /// The symbol of each entry (`None` for the family's), by which they are sorted.
    symbols: Vec<Option<Symbol>>,
    /// The markers (goal, start, obstacles, attractors, critical points): never hidden.
    pub markers: Vec<DVec2>,
    /// The points of the paths drawn, kept clear where the legend can be placed elsewhere.
    pub keep_clear: Vec<DVec2>,
}

impl Legend {
    /// No entry yet; the scene's own markers: the goal, the start, then the obstacles and the
    /// attractors.
    pub(crate) fn for_scene(scene: &Scene) -> Self {
        Self {
            entries: Vec::new(),
            symbols: Vec::new(),
            markers: [scene.goal.position, scene.robot.start]
                .into_iter()
                .chain(scene.obstacles.iter().map(apf_core::Obstacle::position))
                .chain(scene.attractors.iter().map(|a| a.position))
                .collect(),
            keep_clear: Vec::new(),
        }
    }

    /// An entry for `symbol`, named as the style table names it.
    pub fn push_symbol(&mut self, symbol: Symbol) {
        self.push_named(symbol, symbol.name().to_owned());
    }

    /// An entry for `symbol` with its swatch and this `label` (the table's name and more).
    pub fn push_named(&mut self, symbol: Symbol, label: String) {
        self.entries.push((label, swatch(symbol.style())));
        self.symbols.push(Some(symbol));
    }

    /// An entry that is not a symbol of the table (a member of the family).
    pub(crate) fn push_other(&mut self, label: String, swatch: String) {
        self.entries.push((label, swatch));
        self.symbols.push(None);
    }

    /// The entries in the style table's order, the family's last in their own order.
    pub(crate) fn sort(&mut self) {
        let mut keyed: Vec<_> = self
            .symbols
            .drain(..)
            .zip(self.entries.drain(..))
            .enumerate()
            .map(|(k, (symbol, entry))| ((symbol.is_none(), symbol, k), symbol, entry))
            .collect();
        keyed.sort_by_key(|(key, _, _)| *key);
        for (_, symbol, entry) in keyed {
            self.symbols.push(symbol);
            self.entries.push(entry);
        }
    }
}

/// The plot's size in pixels: the figure less its margins, at least 50 px each way.
fn plot_size(figure: &Figure) -> DVec2 {
    let (width, height) = (f64::from(figure.width), f64::from(figure.height));
    DVec2::new(
        (width - MARGIN_LEFT - MARGIN_RIGHT).max(50.0),
        (height - MARGIN_TOP - MARGIN_BOTTOM).max(50.0),
    )
}

/// The frame of a plot of `plot` pixels: the scene's region grown to the plot's aspect ratio,
/// about its centre, at one scale for both axes.
fn plot_frame(scene: &Scene, plot: DVec2) -> Frame {
    let region = scene.default_region();
    let scale = (plot.x / region.size().x).min(plot.y / region.size().y);
    let half = plot / scale * 0.5;
    let world = Region {
        min: region.center() - half,
        max: region.center() + half,
    };
    Frame {
        world,
        left: MARGIN_LEFT,
        top: MARGIN_TOP,
        scale,
    }
}

/// The document's opening: the `<svg>` element, a white background, the plot's clip path, the
/// optional title, and the opening of the clipped group that holds the layers.
fn open_svg(svg: &mut String, figure: &Figure, frame: &Frame) {
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" font-family="DejaVu Sans, sans-serif" font-size="14">"#,
        figure.width, figure.height, figure.width, figure.height
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        svg,
        r#"<defs><clipPath id="plot"><rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}"/></clipPath></defs>"#,
        frame.left,
        frame.top,
        frame.width(),
        frame.height()
    );
    if let Some(title) = &figure.title {
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="28" font-size="18" text-anchor="middle">{}</text>"#,
            frame.left + frame.width() / 2.0,
            escape(title)
        );
    }
    let _ = writeln!(svg, r#"<g clip-path="url(#plot)">"#);
}

/// The grid behind the heatmap and the isolines: about one node per 3 px along the plot's longer
/// side (64 to 480 nodes), at least 16 along each.
fn sample_grid(field: &Field, world: Region, plot: DVec2) -> analysis::Grid {
    let (plot_w, plot_h) = (plot.x, plot.y);
    let resolution = (plot_w.max(plot_h) / 3.0).clamp(64.0, 480.0) as usize;
    let nx = ((resolution as f64) * plot_w / plot_w.max(plot_h)).max(16.0) as usize;
    let ny = ((resolution as f64) * plot_h / plot_w.max(plot_h)).max(16.0) as usize;
    analysis::Grid::sample(field, world, nx, ny)
}

/// U on the grid as an embedded PNG in viridis, one pixel centred on each node.
fn draw_heatmap(
    svg: &mut String,
    frame: &Frame,
    grid: &analysis::Grid,
    color: &HeatScale,
) -> Result<(), FigureError> {
    let (nx, ny) = (grid.nx, grid.ny);
    let mut rgb = Vec::with_capacity(nx * ny * 3);
    for j in (0..ny).rev() {
        for i in 0..nx {
            rgb.extend(viridis(color.position(grid.value(i, j))));
        }
    }
    let png = encode_png(&rgb, nx as u32, ny as u32)?;
    // The grid's nodes span the world region; each pixel is centred on a node.
    let (dx, dy) = (
        frame.width() / (nx - 1) as f64,
        frame.height() / (ny - 1) as f64,
    );
    let _ = writeln!(
        svg,
        r#"<image x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" preserveAspectRatio="none" style="image-rendering:optimizeQuality" href="data:image/png;base64,{}"/>"#,
        frame.left - dx / 2.0,
        frame.top - dy / 2.0,
        frame.width() + dx,
        frame.height() + dy,
        base64::engine::general_purpose::STANDARD.encode(png)
    );
    Ok(())
}

/// `figure.isolines` isolines at quantile levels, in the style table's stroke over the heatmap
/// or over white.
fn draw_isolines(
    svg: &mut String,
    frame: &Frame,
    grid: &analysis::Grid,
    figure: &Figure,
    legend: &mut Legend,
) {
    let levels = analysis::isoline_levels(grid, figure.isolines, LevelSpacing::Quantile);
    let strokes = stroke_layers(Symbol::Isoline.style(), figure.layers.heatmap, false);
    for isoline in analysis::isolines(grid, &levels) {
        for line in &isoline.polylines {
            for style in &strokes {
                polyline(svg, frame, &line.points, line.closed, style);
            }
        }
    }
    legend.push_named(
        Symbol::Isoline,
        format!("{} (quantile levels)", Symbol::Isoline.name()),
    );
}

/// Streamlines of −∇U from `count` seeds over the frame's world, each with an arrow head.
fn draw_streamlines(
    svg: &mut String,
    frame: &Frame,
    field: &Field,
    count: usize,
    legend: &mut Legend,
) {
    let world = frame.world;
    let seeds = analysis::streamline_seeds(world, count);
    let options = analysis::StreamlineOptions::for_region(world);
    let style = Symbol::Streamline.style();
    let strokes = stroke_layers(style, true, false);
    for line in analysis::streamlines(field, world, &seeds, options) {
        for attrs in &strokes {
            polyline(svg, frame, &line.points, false, attrs);
        }
        arrow_head(svg, frame, &line.points, style.stroke);
    }
    legend.push_symbol(Symbol::Streamline);
}

/// Each member of the family, outlined in black under its colour; the legend lists up to three
/// members by value, or gives the range with a swatch of the family's colours.
fn family_paths(out: &mut String, frame: &Frame, paths: &PathFamily, legend: &mut Legend) {
    let _ = writeln!(out, r#"<g id="family">"#);
    // Each member is drawn twice (outline and colour); together they stay within the budget.
    let cap = (MAX_FIGURE_PATH_POINTS / 2 / paths.members.len().max(1)).max(16);
    for (value, path) in &paths.members {
        let [r, g, b] = family(paths.position(*value));
        let path = &simplify_to(path, 0.25 / frame.scale, cap);
        polyline(
            out,
            frame,
            path,
            false,
            r#"fill="none" stroke="black" stroke-opacity="0.6" stroke-width="3.6""#,
        );
        polyline(
            out,
            frame,
            path,
            false,
            &format!(r#"fill="none" stroke="rgb({r},{g},{b})" stroke-width="2""#),
        );
    }
    let _ = writeln!(out, "</g>");
    let count = paths.members.len();
    if count <= 3 {
        for (value, _) in &paths.members {
            let [r, g, b] = family(paths.position(*value));
            legend.push_other(
                apf_core::sweep::parameter_label(&paths.param, *value),
                format!(
                    r#"<line x1="0" y1="0" x2="22" y2="0" stroke="rgb({r},{g},{b})" stroke-width="3"/>"#
                ),
            );
        }
    } else {
        // One entry: a swatch running through the family's colours, first to last value.
        let stops: String = (0..=4)
            .map(|k| {
                let t = f64::from(k) / 4.0;
                let [r, g, b] = family(t);
                format!(r#"<stop offset="{t}" stop-color="rgb({r},{g},{b})"/>"#)
            })
            .collect();
        let first = paths.members.first().map_or(0.0, |m| m.0);
        let last = paths.members.last().map_or(0.0, |m| m.0);
        legend.push_other(
            apf_core::sweep::parameter_range_label(&paths.param, first, last, count),
            format!(
                r#"<defs><linearGradient id="family-swatch">{stops}</linearGradient></defs><rect x="0" y="-2.5" width="22" height="5" fill="url(#family-swatch)"/>"#
            ),
        );
    }
}

/// `text` as XML character data: `&`, `<` and `>` escaped, and each character that XML 1.0
/// cannot hold at all (the controls below U+0020 other than tab, newline and carriage return,
/// U+FFFE and U+FFFF) replaced by U+FFFD, so that no title makes the SVG unreadable.
pub(crate) fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '\t' | '\n' | '\r' => out.push(c),
            '\u{0}'..='\u{1f}' | '\u{fffe}' | '\u{ffff}' => out.push('\u{fffd}'),
            c => out.push(c),
        }
    }
    out
}

pub(crate) fn encode_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, FigureError> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder
        .write_header()
        .map_err(|e| FigureError::Render(e.to_string()))?;
    writer
        .write_image_data(rgb)
        .map_err(|e| FigureError::Render(e.to_string()))?;
    writer
        .finish()
        .map_err(|e| FigureError::Render(e.to_string()))?;
    Ok(bytes)
}

/// An arrow head of `color` at the middle of a streamline, pointing along it.
fn arrow_head(out: &mut String, frame: &Frame, points: &[DVec2], color: Rgba) {
    if points.len() < 8 {
        return;
    }
    let mid = points.len() / 2;
    let (a, b) = (frame.px(points[mid - 1]), frame.px(points[mid + 1]));
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length = dx.hypot(dy);
    if length < 1e-9 {
        return;
    }
    let (ux, uy) = (dx / length, dy / length);
    let (tip_x, tip_y) = frame.px(points[mid]);
    let (bx, by) = (tip_x - 7.0 * ux, tip_y - 7.0 * uy);
    let _ = writeln!(
        out,
        r#"<path d="M{tip_x:.2},{tip_y:.2} L{:.2},{:.2} L{:.2},{:.2} Z" fill="{}" fill-opacity="{:.3}"/>"#,
        bx - 3.5 * uy,
        by + 3.5 * ux,
        bx + 3.5 * uy,
        by - 3.5 * ux,
        color.hex(),
        color.opacity()
    );
}

fn axes(out: &mut String, frame: &Frame) {
    let (w, h) = (frame.width(), frame.height());
    let _ = writeln!(
        out,
        r#"<rect x="{:.2}" y="{:.2}" width="{w:.2}" height="{h:.2}" fill="none" stroke="black" stroke-width="1.2"/>"#,
        frame.left, frame.top
    );
    let bottom = frame.top + h;
    let xs = nice_ticks(
        frame.world.min.x,
        frame.world.max.x,
        (w / 110.0).max(2.0) as usize,
    );
    let step_x = xs.get(1).zip(xs.first()).map_or(1.0, |(b, a)| b - a);
    for x in &xs {
        let (px, _) = frame.px(DVec2::new(*x, 0.0));
        let _ = writeln!(
            out,
            r#"<line x1="{px:.2}" y1="{bottom:.2}" x2="{px:.2}" y2="{:.2}" stroke="black"/><text x="{px:.2}" y="{:.2}" text-anchor="middle">{}</text>"#,
            bottom + 6.0,
            bottom + 24.0,
            tick_label(*x, step_x)
        );
    }
    let ys = nice_ticks(
        frame.world.min.y,
        frame.world.max.y,
        (h / 90.0).max(2.0) as usize,
    );
    let step_y = ys.get(1).zip(ys.first()).map_or(1.0, |(b, a)| b - a);
    for y in &ys {
        let (_, py) = frame.px(DVec2::new(0.0, *y));
        let _ = writeln!(
            out,
            r#"<line x1="{:.2}" y1="{py:.2}" x2="{:.2}" y2="{py:.2}" stroke="black"/><text x="{:.2}" y="{:.2}" text-anchor="end">{}</text>"#,
            frame.left - 6.0,
            frame.left,
            frame.left - 10.0,
            py + 5.0,
            tick_label(*y, step_y)
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{:.2}" y="{:.2}" text-anchor="middle" font-size="16">x [m]</text>"#,
        frame.left + w / 2.0,
        bottom + 50.0
    );
    let (cx, cy) = (24.0, frame.top + h / 2.0);
    let _ = writeln!(
        out,
        r#"<text x="{cx:.2}" y="{cy:.2}" text-anchor="middle" font-size="16" transform="rotate(-90 {cx:.2} {cy:.2})">y [m]</text>"#
    );
}

/// The colour bar right of the plot, in a group that records the scale it shows
/// (`data-scaling`, `data-low`, `data-high`: the values at its ends, exactly).
fn colorbar(out: &mut String, frame: &Frame, color: &HeatScale) {
    colorbar_at(
        out,
        frame.left + frame.width() + 24.0,
        frame.top,
        frame.height(),
        color,
    );
}

/// The colour bar of [`colorbar`] with its left edge at `x` and its top at `top`, `height`
/// pixels tall: the 2D figure's and the surface figure's.
pub(crate) fn colorbar_at(out: &mut String, x: f64, top: f64, height: f64, color: &HeatScale) {
    let width = 22.0;
    let scaling = match color.scaling {
        HeatScaling::Log => "log",
        HeatScaling::Clamped => "clamped",
    };
    let _ = writeln!(
        out,
        r#"<g id="colorbar" data-scaling="{scaling}" data-low="{}" data-high="{}">"#,
        color.low, color.high
    );
    let steps = 64;
    for k in 0..steps {
        let t0 = k as f64 / steps as f64;
        let [r, g, b] = viridis(1.0 - t0 - 0.5 / steps as f64);
        let _ = writeln!(
            out,
            r#"<rect x="{x:.2}" y="{:.2}" width="{width}" height="{:.2}" fill="rgb({r},{g},{b})"/>"#,
            top + t0 * height,
            height / steps as f64 + 0.5
        );
    }
    let _ = writeln!(
        out,
        r#"<rect x="{x:.2}" y="{top:.2}" width="{width}" height="{height:.2}" fill="none" stroke="black"/>"#
    );
    // Ticks at nice values of U, placed through the same scaling.
    for (position, label) in heat_ticks(color, 6, height, 16.0) {
        let y = top + (1.0 - position) * height;
        let _ = writeln!(
            out,
            r#"<line x1="{:.2}" y1="{y:.2}" x2="{:.2}" y2="{y:.2}" stroke="black"/><text x="{:.2}" y="{:.2}" font-size="12">{label}</text>"#,
            x + width,
            x + width + 5.0,
            x + width + 8.0,
            y + 4.0,
        );
    }
    let _ = writeln!(
        out,
        r#"<text x="{:.2}" y="{:.2}" font-size="14">{}</text>"#,
        x - 6.0,
        top - 10.0,
        colorbar_title(color.scaling)
    );
    let _ = writeln!(out, "</g>");
}

/// The colour bar's title: U_t and its scaling, as the canvas's colour bar names it.
pub fn colorbar_title(scaling: HeatScaling) -> &'static str {
    match scaling {
        HeatScaling::Log => "U_t (log)",
        HeatScaling::Clamped => "U_t (clamped)",
    }
}

/// The legend box, in the corner of the plot that hides the fewest `markers` (the goal, the
/// start, obstacles, attractors, critical points), then the fewest of `keep_clear`'s path points (top-left,
/// top-right, bottom-left, bottom-right on a tie).
fn draw_legend(
    out: &mut String,
    frame: &Frame,
    entries: &[(String, String)],
    markers: &[DVec2],
    keep_clear: &[DVec2],
) {
    let markers: Vec<(f64, f64)> = markers.iter().map(|&p| frame.px(p)).collect();
    let keep_clear: Vec<(f64, f64)> = keep_clear.iter().map(|&p| frame.px(p)).collect();
    let plot = PlotRect {
        left: frame.left,
        top: frame.top,
        width: frame.width(),
        height: frame.height(),
    };
    legend_box(out, plot, entries, &markers, &keep_clear);
}

/// A plot's rectangle on the page, in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PlotRect {
    /// The left edge.
    pub left: f64,
    /// The top edge.
    pub top: f64,
    /// The width.
    pub width: f64,
    /// The height.
    pub height: f64,
}

/// The legend box of [`draw_legend`] in `plot`, with the points it must not hide already in
/// pixels: `markers` first, then `keep_clear`, as there. A legend of one column that hides a
/// marker in every corner (a tall legend on a small figure) goes in two columns, half as tall,
/// where that hides fewer.
pub(crate) fn legend_box(
    out: &mut String,
    plot: PlotRect,
    entries: &[(String, String)],
    markers: &[(f64, f64)],
    keep_clear: &[(f64, f64)],
) {
    let row = 22.0;
    let column = legend_column_width(entries);
    // Where a box of `columns` goes, and what it hides there: (markers, path points).
    let place = |columns: usize| {
        let rows = entries.len().div_ceil(columns);
        let (width, height) = (column * columns as f64, 10.0 + row * rows as f64);
        let (left, top) = (plot.left + 12.0, plot.top + 12.0);
        let right = plot.left + plot.width - 12.0 - width;
        let bottom = plot.top + plot.height - 12.0 - height;
        let count = |points: &[(f64, f64)], (x, y): (f64, f64), margin: f64| {
            points
                .iter()
                .filter(|&&(px, py)| {
                    px >= x - margin
                        && px <= x + width + margin
                        && py >= y - margin
                        && py <= y + height + margin
                })
                .count()
        };
        let corners = [(left, top), (right, top), (left, bottom), (right, bottom)];
        let hidden = |corner| (count(markers, corner, 12.0), count(keep_clear, corner, 8.0));
        let corner = corners
            .into_iter()
            .min_by_key(|&corner| hidden(corner))
            .unwrap_or((left, top));
        (hidden(corner), corner, (width, height))
    };
    let one = place(1);
    let two_fit = entries.len() > 1 && 2.0 * column <= plot.width - 24.0;
    let (columns, (_, (x, y), (width, height))) = match two_fit.then(|| place(2)) {
        Some(two) if one.0.0 > 0 && two.0 < one.0 => (2, two),
        _ => (1, one),
    };
    open_legend_box(out, x, y, width, height);
    let rows = entries.len().div_ceil(columns);
    // Down the first column, then the second.
    legend_cells(out, (x, y), column, entries, |k| (k % rows, k / rows));
}

/// Writes `entries` into the legend's open box at `origin`, entry `k` in the (row, column)
/// `cell(k)` of columns `column` pixels wide, and closes its group.
fn legend_cells(
    out: &mut String,
    (x, y): (f64, f64),
    column: f64,
    entries: &[(String, String)],
    cell: impl Fn(usize) -> (usize, usize),
) {
    for (k, (label, symbol)) in entries.iter().enumerate() {
        let (r, c) = cell(k);
        legend_entry(
            out,
            x + column * c as f64,
            y + 16.0 + 22.0 * r as f64,
            label,
            symbol,
        );
    }
    let _ = writeln!(out, "</g>");
}

/// The width of a column of legend entries: the swatch, and the longest label at about 7.6
/// pixels a character of the 13 px font.
fn legend_column_width(entries: &[(String, String)]) -> f64 {
    let longest = entries
        .iter()
        .map(|(label, _)| label.chars().count())
        .max()
        .unwrap_or(0);
    16.0 + 30.0 + longest as f64 * 7.6
}

/// Opens the legend's group with its white box at `x`, `y` of `width` × `height` pixels (the
/// caller closes the group).
fn open_legend_box(out: &mut String, x: f64, y: f64, width: f64, height: f64) {
    let _ = writeln!(
        out,
        r##"<g id="legend"><rect x="{x:.2}" y="{y:.2}" width="{width:.2}" height="{height:.2}" fill="white" fill-opacity="0.85" stroke="#444" rx="4"/>"##
    );
}

/// One legend entry, its swatch `symbol` and its `label`, in the column at `x`, centred on the
/// row at `cy`.
fn legend_entry(out: &mut String, x: f64, cy: f64, label: &str, symbol: &str) {
    let _ = writeln!(
        out,
        r#"<g transform="translate({:.2} {cy:.2})">{symbol}</g><text x="{:.2}" y="{:.2}" font-size="13">{}</text>"#,
        x + 8.0,
        x + 40.0,
        cy + 5.0,
        escape(label)
    );
}

/// The legend's entries in columns, row by row, in a box at `left`, `top` at most `width`
/// pixels wide (one column at least); its height in pixels.
pub(crate) fn legend_grid(
    out: &mut String,
    left: f64,
    top: f64,
    width: f64,
    entries: &[(String, String)],
) -> f64 {
    if entries.is_empty() {
        return 0.0;
    }
    let row = 22.0;
    let column = legend_column_width(entries);
    let columns = ((width - 8.0) / column)
        .floor()
        .clamp(1.0, entries.len() as f64) as usize;
    let rows = entries.len().div_ceil(columns);
    let height = 10.0 + row * rows as f64;
    let box_width = 8.0 + column * columns as f64;
    open_legend_box(out, left, top, box_width, height);
    // Along the first row, then the next.
    legend_cells(out, (left, top), column, entries, |k| {
        (k / columns, k % columns)
    });
    height
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbols::marker;

    /// The legend's box (x, y, width, height) in `svg`.
    fn legend_rect(svg: &str) -> [f64; 4] {
        let rect = svg
            .split(r#"<g id="legend"><rect "#)
            .nth(1)
            .expect("a legend");
        ["x", "y", "width", "height"].map(|name| {
            let value = rect
                .split(&format!(r#"{name}=""#))
                .nth(1)
                .and_then(|rest| rest.split('"').next())
                .expect("attribute");
            value.parse().expect("number")
        })
    }

    #[test]
    fn a_tall_legend_goes_in_two_columns_where_one_hides_a_marker_in_every_corner() {
        let plot = PlotRect {
            left: 0.0,
            top: 0.0,
            width: 800.0,
            height: 500.0,
        };
        let entries: Vec<(String, String)> = (0..14)
            .map(|k| (format!("entry {k}"), String::new()))
            .collect();
        // One column is 318 px tall: a marker at mid-height on each side is under it in every
        // corner; two columns (164 px) clear them.
        let markers = [(30.0, 250.0), (770.0, 250.0)];
        let mut out = String::new();
        legend_box(&mut out, plot, &entries, &markers, &[]);
        let [x, y, width, height] = legend_rect(&out);
        assert_eq!(height, 10.0 + 22.0 * 7.0, "two columns of seven");
        for (px, py) in markers {
            assert!(
                !(px >= x && px <= x + width && py >= y && py <= y + height),
                "{px}, {py} under the legend at {x}, {y}"
            );
        }
        // Where one column hides nothing, it stays one column.
        let mut out = String::new();
        legend_box(&mut out, plot, &entries, &[(400.0, 250.0)], &[]);
        assert_eq!(legend_rect(&out)[3], 10.0 + 22.0 * 14.0);
    }

    fn svg(scene: &Scene, heat_scale: HeatmapScale) -> String {
        let figure = Figure {
            width: 800,
            height: 600,
            heat_scale,
            ..Figure::default()
        };
        figure_svg(scene, &figure).expect("figure")
    }

    #[test]
    fn the_symbols_and_legend_names_come_from_the_style_table() {
        let scene = Scene::paper_default();
        let out = svg(&scene, HeatmapScale::default());
        let frame = plot_frame(
            &scene,
            plot_size(&Figure {
                width: 800,
                height: 600,
                ..Figure::default()
            }),
        );
        let (x, y) = frame.px(scene.goal.position);
        let goal = marker(Symbol::Goal.style(), x, y, (1.0, 0.0));
        assert!(out.contains(&goal), "the goal is the table's star");
        let (x, y) = frame.px(scene.attractors[0].position);
        assert!(out.contains(&marker(Symbol::Attractor.style(), x, y, (1.0, 0.0))));
        // Every symbol of the default scene but the paths (named with their outcome) and the
        // canvas's robot and sensing; no spurious minimum nor degenerate point there, and
        // nothing moves.
        let absent = [
            Symbol::SpuriousMinimum,
            Symbol::Degenerate,
            Symbol::ObstacleTrajectory,
        ];
        let named_apart = [
            Symbol::UnicyclePath,
            Symbol::HolonomicPath,
            Symbol::Robot,
            Symbol::SensingRange,
            Symbol::SensedObstacle,
        ];
        for symbol in Symbol::ALL
            .into_iter()
            .filter(|s| !absent.contains(s) && !named_apart.contains(s))
        {
            let name = escape(symbol.name());
            assert!(out.contains(&format!(">{name}")), "the legend names {name}");
        }
        assert!(out.contains("unicycle path (reached)"));
        // Below the bound there is no spurious minimum, so the legend does not list one.
        assert!(!out.contains(Symbol::SpuriousMinimum.name()));
        let active = Symbol::ObstacleActiveRegion.style();
        assert!(out.contains(&format!(r#"stroke="{}""#, active.stroke.hex())));
        assert!(!out.contains("#ffd92f"), "the old goal colour is gone");
    }

    #[test]
    fn a_moving_obstacle_s_way_is_drawn_and_named() {
        let scene = apf_core::presets::preset("crossing-obstacle")
            .and_then(|p| p.scene().ok())
            .expect("a preset");
        let out = svg(&scene, HeatmapScale::default());
        let way = Symbol::ObstacleTrajectory.style();
        let name = escape(Symbol::ObstacleTrajectory.name());
        assert!(out.contains(&format!(">{name}")));
        // Over the heatmap, in the table's faint white, dashed.
        let attrs = stroke_layers(way, true, false);
        assert!(out.contains(&attrs[0]), "{}", attrs[0]);
        assert!(!svg(&Scene::paper_default(), HeatmapScale::default()).contains(&name));
    }

    #[test]
    fn the_heatmap_uses_the_scale_passed_in() {
        let scene = Scene::paper_default();
        let field = Field::new(&scene).expect("valid");
        let fitted = HeatScale::for_scene(&field, scene.default_region(), HeatScaling::Clamped);
        let clamped = svg(&scene, HeatmapScale::Fitted(HeatScaling::Clamped));
        assert!(clamped.contains(&format!(
            r#"<g id="colorbar" data-scaling="clamped" data-low="{}" data-high="{}">"#,
            fitted.low, fitted.high
        )));
        assert!(clamped.contains("U_t (clamped)"));
        // The same scale passed as it is draws the same figure.
        assert_eq!(svg(&scene, HeatmapScale::Fixed(fitted)), clamped);
        // Another scale draws other colours.
        let narrow = HeatScale {
            high: fitted.low + 0.5 * (fitted.high - fitted.low),
            ..fitted
        };
        let other = svg(&scene, HeatmapScale::Fixed(narrow));
        assert!(other.contains(&format!(r#"data-high="{}""#, narrow.high)));
        let image = |s: &str| {
            s.split("base64,")
                .nth(1)
                .and_then(|r| r.split('"').next())
                .map(str::to_owned)
        };
        assert_ne!(image(&other), image(&clamped));
        let log = svg(&scene, HeatmapScale::default());
        assert!(log.contains(r#"data-scaling="log""#) && log.contains("U_t (log)"));
    }
}
