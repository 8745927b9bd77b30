//! The surface figure of a scene (`apf render --view 3d`): U_t over the scene's region as a
//! colour-mapped, lit mesh seen by an orthographic camera, clipped at a height, with its isolines
//! on the surface and on the floor, the scene's marks at their heights (and on the floor), the
//! robot's paths draped on the surface, axes in metres, a colour bar and a legend.
//!
//! The drawing order: the floor with what lies on it (isolines, obstacles, attractors, the goal,
//! the critical points), the U_t axis, the mesh back to front ([`crate::surface`]), then every
//! line and marker over the surface, cut where the surface hides it ([`crate::overlay`]), then
//! the ticks, the colour bar and the legend.

use std::fmt::Write as _;

use apf_core::analysis::{self, HeatScale, LevelSpacing};
use apf_core::bounds::{self, SaddleBound};
use apf_core::sim::{self, Model};
use apf_core::{DVec2, Field, Scene};
use glam::DVec3;

use crate::axes3d::{AxisBox, draw_floor, draw_ticks, draw_z_axis_line, z_axis_corner};
use crate::camera::{BoxScale, Camera, Projection};
use crate::colormap::family;
use crate::decimate::{MAX_FIGURE_PATH_POINTS, simplify_to};
use crate::family::PathFamily;
use crate::layout::{HeatmapScale, Legend, PlotRect, colorbar_at, escape, legend_grid};
use crate::overlay::{Overlay, stroke_path};
use crate::style::{Rgba, Shape, Style, Symbol};
use crate::surface::{Mesh, SurfaceClip, heat_colour};
use crate::symbols::stroke_layers;
use crate::{FigureError, Layers};

/// What a surface figure draws and how.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceFigure {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The layers: `heatmap` colours the mesh by U_t (a plain grey mesh without it) and adds the
    /// colour bar; `isolines` draws them on the surface and on the floor; `path` drapes the robot
    /// paths on the surface; `critical` marks the critical points. `streamlines` is not drawn in
    /// this view.
    pub layers: Layers,
    /// The number of isolines.
    pub isolines: usize,
    /// How the isolines' levels are spaced over the surface's heights.
    pub level_spacing: LevelSpacing,
    /// The camera.
    pub camera: Camera,
    /// Where the surface is clipped.
    pub clip: SurfaceClip,
    /// An optional title above the plot.
    pub title: Option<String>,
    /// A family of paths (a sweep), draped on the surface and coloured by value.
    pub family: Option<PathFamily>,
    /// The colour scale of the mesh: [`HeatmapScale::Fitted`] fits the scaling to the heights
    /// drawn (the clipped surface), [`HeatmapScale::Fixed`] is used as it is.
    pub heat_scale: HeatmapScale,
}

impl Default for SurfaceFigure {
    fn default() -> Self {
        Self {
            width: 1600,
            height: 1200,
            layers: Layers::default(),
            isolines: 16,
            level_spacing: LevelSpacing::Quantile,
            camera: Camera::default(),
            clip: SurfaceClip::default(),
            title: None,
            family: None,
            heat_scale: HeatmapScale::default(),
        }
    }
}

/// The box's height (floor to top) in units of the region's longer side.
const BOX_HEIGHT: f64 = 0.6;
/// The gap between the floor and the lowest point of the surface, as a fraction of the surface's
/// height range: room for the floor's isolines to show under the surface, as in MATLAB's `surfc`.
const FLOOR_GAP: f64 = 0.4;
const MARGIN_LEFT: f64 = 90.0;
const MARGIN_RIGHT: f64 = 130.0;
const MARGIN_TOP: f64 = 50.0;
const MARGIN_BOTTOM: f64 = 40.0;
/// The legend's left edge.
const LEGEND_LEFT: f64 = 12.0;
/// Room kept inside the plot for the tick labels around the box.
const AXIS_ROOM: f64 = 60.0;

/// The surface figure of `scene` as a self-contained SVG document.
pub fn surface_svg(scene: &Scene, figure: &SurfaceFigure) -> Result<String, FigureError> {
    crate::parse_size(&format!("{}x{}", figure.width, figure.height))?;
    let camera = Camera::new(figure.camera.azimuth, figure.camera.elevation)?;
    let field = Field::new(scene)?;
    let region = scene.default_region();
    let mesh = Mesh::sample(&field, region, figure.clip)?;
    let axis_box = AxisBox {
        region,
        floor: mesh.low - FLOOR_GAP * (mesh.top - mesh.low),
        low: mesh.low,
        top: mesh.top,
    };
    let critical = figure
        .layers
        .critical
        .then(|| analysis::find_critical_points(&field, region, Default::default()));
    let runs: Vec<(Symbol, sim::Simulation)> = if figure.layers.path {
        [
            (Symbol::HolonomicPath, Model::Point),
            (Symbol::UnicyclePath, Model::Unicycle),
        ]
        .into_iter()
        .map(|(symbol, model)| (symbol, sim::simulate(&field, &scene.robot, model)))
        .collect()
    } else {
        Vec::new()
    };
    let levels: Vec<f64> = if figure.layers.isolines {
        analysis::isoline_levels(&mesh.heights, figure.isolines, figure.level_spacing)
            .into_iter()
            .filter(|level| *level < mesh.top)
            .collect()
    } else {
        Vec::new()
    };
    let isolines = analysis::isolines(&mesh.heights, &levels);

    // The legend across the top, then the box fitted into what is left.
    let (width, height) = (f64::from(figure.width), f64::from(figure.height));
    let content = PlotRect {
        left: MARGIN_LEFT,
        top: MARGIN_TOP,
        width: (width - MARGIN_LEFT - MARGIN_RIGHT).max(50.0),
        height: (height - MARGIN_TOP - MARGIN_BOTTOM).max(50.0),
    };
    let mut legend_svg = String::new();
    let entries = legend_entries(scene, figure, &runs, critical.as_ref());
    // The legend may run over the colour bar's column, which starts below it.
    let legend_height = legend_grid(
        &mut legend_svg,
        LEGEND_LEFT,
        content.top,
        width - 2.0 * LEGEND_LEFT,
        &entries,
    );
    let plot = PlotRect {
        top: content.top + legend_height + 10.0,
        height: (content.height - legend_height - 10.0).max(50.0),
        ..content
    };
    let scale = BoxScale::new(
        region.min,
        region.max,
        axis_box.floor,
        axis_box.top,
        BOX_HEIGHT,
    );
    let room = AXIS_ROOM.min(0.2 * plot.width.min(plot.height));
    let points = drawn_points(&mesh, &axis_box, &camera, &scale);
    let fit = |narrower: f64| {
        Projection::fit(
            camera,
            scale,
            &points,
            plot.left + room,
            plot.top + 0.25 * room,
            DVec2::new(
                (plot.width - 2.0 * room - narrower).max(50.0),
                plot.height - 1.25 * room,
            ),
        )
    };
    // The box narrower by what its axis labels and titles would take from the colour bar's
    // column (at an azimuth near 0 the y axis' title ran under the bar).
    let bar_x = content.left + content.width + 24.0;
    let labels_right = draw_ticks(&mut String::new(), &fit(0.0), &axis_box);
    let projection = fit((labels_right + 14.0 - bar_x).max(0.0));
    let colour = match figure.heat_scale {
        HeatmapScale::Fitted(scaling) => HeatScale::for_grid(&mesh.heights, scaling),
        HeatmapScale::Fixed(scale) => scale,
    };
    let overlay = Overlay {
        mesh: &mesh,
        projection: &projection,
    };

    let mut svg = String::with_capacity(1 << 20);
    open(&mut svg, figure, width);
    draw_floor(&mut svg, &projection, &axis_box);
    let _ = writeln!(svg, r#"<g id="floor-marks" clip-path="url(#floor)">"#);
    let mut d = String::new();
    for line in isolines.iter().flat_map(|i| &i.polylines) {
        let points = overlay.at_height(&line.points, axis_box.floor);
        overlay.path_data(&points, line.closed, &mut d);
    }
    stroke_path(&mut svg, &d, &floor_isoline_style(), false);
    floor_marks(&mut svg, &overlay, scene, &field, axis_box.floor);
    if let Some(found) = &critical {
        for p in &found.points {
            let symbol = Symbol::critical_point(p.kind, found.global_minimum == Some(p.position));
            overlay.marker(
                &mut svg,
                symbol.style(),
                p.position.extend(axis_box.floor),
                (1.0, 0.0),
            );
        }
    }
    let _ = writeln!(svg, "</g>");
    draw_z_axis_line(&mut svg, &projection, &axis_box);

    if figure.layers.heatmap {
        mesh.write_faces(&mut svg, &projection, &heat_colour(&colour), light(&camera));
    } else {
        mesh.write_faces(&mut svg, &projection, &|_| PLAIN_MESH, light(&camera));
    }

    let _ = writeln!(svg, r#"<g id="over-surface">"#);
    let mut d = String::new();
    // Draped rather than at their level: inside a cell the drawn surface is not level, and a
    // chord at the level would dip under a convex top.
    for line in isolines.iter().flat_map(|i| &i.polylines) {
        let mut points = line.points.clone();
        if line.closed {
            points.extend(line.points.first());
        }
        overlay.visible_path_data(&overlay.draped(&points), &mut d);
    }
    stroke_path(&mut svg, &d, Symbol::Isoline.style(), figure.layers.heatmap);
    draped_obstacles(&mut svg, &overlay, scene);
    for (symbol, run) in &runs {
        draped_path(&mut svg, &overlay, run, symbol.style());
    }
    if let Some(paths) = &figure.family {
        draped_family(&mut svg, &overlay, paths);
    }
    for attractor in &scene.attractors {
        surface_mark(&mut svg, &overlay, Symbol::Attractor, attractor.position);
    }
    surface_mark(&mut svg, &overlay, Symbol::Start, scene.robot.start);
    surface_mark(&mut svg, &overlay, Symbol::Goal, scene.goal.position);
    if let Some(found) = &critical {
        for p in &found.points {
            let symbol = Symbol::critical_point(p.kind, found.global_minimum == Some(p.position));
            surface_mark(&mut svg, &overlay, symbol, p.position);
        }
    }
    let _ = writeln!(svg, "</g>");

    draw_ticks(&mut svg, &projection, &axis_box);
    if figure.layers.heatmap {
        colorbar_at(
            &mut svg,
            bar_x,
            plot.top + 0.05 * plot.height,
            0.85 * plot.height,
            &colour,
        );
    }
    note(&mut svg, &mesh, &camera, height);
    svg.push_str(&legend_svg);
    svg.push_str("</svg>\n");
    Ok(svg)
}

/// The legend's entries, in the style table's order (the family's last): the symbols the figure
/// draws.
fn legend_entries(
    scene: &Scene,
    figure: &SurfaceFigure,
    runs: &[(Symbol, sim::Simulation)],
    critical: Option<&analysis::CriticalPoints>,
) -> Vec<(String, String)> {
    let mut legend = Legend::for_scene(scene);
    let region = scene.default_region();
    if region.contains(scene.goal.position) {
        legend.push_symbol(Symbol::Goal);
    }
    if region.contains(scene.robot.start) {
        legend.push_symbol(Symbol::Start);
    }
    if !scene.obstacles.is_empty() {
        legend.push_symbol(Symbol::Obstacle);
        if scene
            .obstacles
            .iter()
            .any(|o| bounds::active_radius(o.beta, o.gamma, scene.zero_threshold).is_some())
        {
            legend.push_symbol(Symbol::ObstacleActiveRegion);
        }
    }
    if scene.attractors.iter().any(|a| region.contains(a.position)) {
        legend.push_symbol(Symbol::Attractor);
        legend.push_symbol(Symbol::AttractorActiveRegion);
        legend.push_symbol(Symbol::AttractorAxis);
        if scene.attractors.iter().any(|a| {
            SaddleBound::new(
                scene.goal.sigma,
                a.position.distance(scene.goal.position),
                a.gamma,
            )
            .is_some()
        }) {
            legend.push_symbol(Symbol::TangencyPoint);
        }
    }
    for (symbol, run) in runs {
        legend.push_named(
            *symbol,
            format!("{} ({})", symbol.name(), run.outcome.name()),
        );
    }
    if figure.layers.isolines {
        let spacing = match figure.level_spacing {
            LevelSpacing::Linear => "linear",
            LevelSpacing::Quantile => "quantile",
            LevelSpacing::Log => "log",
        };
        legend.push_named(
            Symbol::Isoline,
            format!("{} ({spacing} levels)", Symbol::Isoline.name()),
        );
    }
    if let Some(found) = critical {
        let mut kinds: Vec<Symbol> = found
            .points
            .iter()
            .map(|p| Symbol::critical_point(p.kind, found.global_minimum == Some(p.position)))
            .collect();
        kinds.sort_unstable();
        kinds.dedup();
        for symbol in kinds {
            legend.push_symbol(symbol);
        }
    }
    if let Some(paths) = &figure.family {
        for (value, _) in &paths.members {
            let [r, g, b] = family(paths.position(*value));
            legend.push_other(
                format!("{} = {value:.4}", paths.param),
                format!(
                    r#"<line x1="0" y1="0" x2="22" y2="0" stroke="rgb({r},{g},{b})" stroke-width="3"/>"#
                ),
            );
        }
    }
    legend.sort();
    legend.entries
}

/// The `<svg>` element, the white background and the optional title.
fn open(svg: &mut String, figure: &SurfaceFigure, width: f64) {
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" font-family="DejaVu Sans, sans-serif" font-size="14">"#,
        figure.width, figure.height, figure.width, figure.height
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    if let Some(title) = &figure.title {
        let _ = writeln!(
            svg,
            r#"<text x="{:.1}" y="30" font-size="18" text-anchor="middle">{}</text>"#,
            0.5 * (MARGIN_LEFT + width - MARGIN_RIGHT),
            escape(title)
        );
    }
}

/// The light: from the viewer, raised towards the top of the page and a little to the left,
/// so that level ground is bright and the slopes facing away from it darker.
fn light(camera: &Camera) -> DVec3 {
    (camera.toward_viewer() + 0.8 * camera.up() - 0.3 * camera.right()).normalize()
}

/// The colour of the mesh without the heatmap layer: a light grey, shaded by the light.
const PLAIN_MESH: [u8; 3] = [224, 224, 224];

/// The floor's isolines: thin and grey, under everything.
fn floor_isoline_style() -> Style {
    Style {
        name: "isoline on the floor",
        shape: Shape::Line,
        size: 0.0,
        fill: None,
        stroke: Rgba::rgb(120, 120, 120),
        width: 0.8,
        dash: None,
        casing: None,
        stroke_on_white: None,
    }
}

/// What the 2D figure shows of the scene, projected on the floor: the obstacles' discs and
/// active regions, the attractors' active regions and x' axes with x̃', the attractors, the
/// start and the goal.
fn floor_marks(out: &mut String, overlay: &Overlay, scene: &Scene, field: &Field, floor: f64) {
    let circle = |center: DVec2, radius: f64| -> Vec<DVec3> {
        (0..=96)
            .map(|k| {
                let angle = std::f64::consts::TAU * f64::from(k) / 96.0;
                (center + radius * DVec2::new(angle.cos(), angle.sin())).extend(floor)
            })
            .collect()
    };
    // The set within `radius` of an obstacle's core: a circle for a disc, else its outline.
    let region = |shape: &apf_core::Shape, radius: f64| -> Vec<DVec3> {
        match shape {
            apf_core::Shape::Disc(center) => circle(*center, radius),
            _ => shape
                .outline(radius, 96)
                .into_iter()
                .map(|p| p.extend(floor))
                .collect(),
        }
    };
    let ring = |out: &mut String, points: Vec<DVec3>, style: &Style, filled: bool| {
        let mut d = String::new();
        overlay.path_data(&points, true, &mut d);
        for attrs in stroke_layers(style, false, filled) {
            let _ = writeln!(out, r#"<path d="{d}" {attrs}/>"#);
        }
    };
    for obstacle in &scene.obstacles {
        ring(
            out,
            region(&obstacle.shape, obstacle.radius),
            Symbol::Obstacle.style(),
            true,
        );
        if let Some(r) = bounds::active_radius(obstacle.beta, obstacle.gamma, scene.zero_threshold)
        {
            ring(
                out,
                region(&obstacle.shape, r),
                Symbol::ObstacleActiveRegion.style(),
                false,
            );
        }
    }
    let goal = scene.goal.position;
    for (attractor, gaussian) in scene.attractors.iter().zip(field.attractors()) {
        if let Some(r) =
            bounds::active_radius(gaussian.amplitude, gaussian.gamma, scene.zero_threshold)
        {
            ring(
                out,
                circle(attractor.position, r),
                Symbol::AttractorActiveRegion.style(),
                false,
            );
        }
        let mut d = String::new();
        overlay.path_data(
            &[goal.extend(floor), attractor.position.extend(floor)],
            false,
            &mut d,
        );
        stroke_path(out, &d, Symbol::AttractorAxis.style(), false);
        let x_prime = attractor.position.distance(goal);
        if let Some(bound) = SaddleBound::new(scene.goal.sigma, x_prime, attractor.gamma) {
            let x_tilde = goal + (attractor.position - goal) * (bound.x_tilde_prime / x_prime);
            let (gx, gy) = overlay.projection.px(goal.extend(floor));
            let (ax, ay) = overlay.projection.px(attractor.position.extend(floor));
            let length = (ax - gx).hypot(ay - gy).max(1e-9);
            overlay.marker(
                out,
                Symbol::TangencyPoint.style(),
                x_tilde.extend(floor),
                ((ax - gx) / length, (ay - gy) / length),
            );
        }
        overlay.marker(
            out,
            Symbol::Attractor.style(),
            attractor.position.extend(floor),
            (1.0, 0.0),
        );
    }
    overlay.marker(
        out,
        Symbol::Start.style(),
        scene.robot.start.extend(floor),
        (1.0, 0.0),
    );
    overlay.marker(out, Symbol::Goal.style(), goal.extend(floor), (1.0, 0.0));
}

/// The outline of each obstacle's disc R_c draped on the surface (its dark fill as the line, its
/// outline as the casing).
fn draped_obstacles(out: &mut String, overlay: &Overlay, scene: &Scene) {
    let style = Symbol::Obstacle.style().as_draped_outline();
    let mut d = String::new();
    for obstacle in &scene.obstacles {
        let circle: Vec<DVec2> = match &obstacle.shape {
            apf_core::Shape::Disc(center) => (0..=96)
                .map(|k| {
                    let angle = std::f64::consts::TAU * f64::from(k) / 96.0;
                    *center + obstacle.radius * DVec2::new(angle.cos(), angle.sin())
                })
                .collect(),
            shape => {
                let mut outline = shape.outline(obstacle.radius, 96);
                outline.extend(outline.first().copied());
                outline
            }
        };
        overlay.visible_path_data(&overlay.draped(&circle), &mut d);
    }
    stroke_path(out, &d, &style, true);
}

/// A run's path draped on the surface, thinned to a quarter cell.
fn draped_path(out: &mut String, overlay: &Overlay, run: &sim::Simulation, style: &Style) {
    let tolerance = 0.25 * overlay.mesh.heights.spacing().min_element();
    let points: Vec<DVec2> = run.ticks.iter().map(|t| t.position).collect();
    let path = simplify_to(&points, tolerance, MAX_FIGURE_PATH_POINTS / 8);
    let mut d = String::new();
    overlay.visible_path_data(&overlay.draped(&path), &mut d);
    stroke_path(out, &d, style, true);
}

/// Each member of the family draped on the surface, outlined in black under its colour.
fn draped_family(out: &mut String, overlay: &Overlay, paths: &PathFamily) {
    let tolerance = 0.25 * overlay.mesh.heights.spacing().min_element();
    let cap = (MAX_FIGURE_PATH_POINTS / 8 / paths.members.len().max(1)).max(16);
    let _ = writeln!(out, r#"<g id="family">"#);
    for (value, path) in &paths.members {
        let [r, g, b] = family(paths.position(*value));
        let mut d = String::new();
        overlay.visible_path_data(&overlay.draped(&simplify_to(path, tolerance, cap)), &mut d);
        if d.is_empty() {
            continue;
        }
        let _ = writeln!(
            out,
            r#"<path d="{d}" fill="none" stroke="black" stroke-opacity="0.6" stroke-width="3.6"/><path d="{d}" fill="none" stroke="rgb({r},{g},{b})" stroke-width="2"/>"#
        );
    }
    let _ = writeln!(out, "</g>");
}

/// The marker of `symbol` at `p` on the surface, at its height there, where the surface does not
/// hide it.
fn surface_mark(out: &mut String, overlay: &Overlay, symbol: Symbol, p: DVec2) {
    let at = p.extend(overlay.mesh.height_at(p));
    overlay.marker_if_visible(out, symbol.style(), at);
}

/// What the page must hold: the floor's corners, the top of the U_t axis, and the mesh's border
/// nodes (the surface's outline; its inside projects within them and the floor).
fn drawn_points(mesh: &Mesh, axis_box: &AxisBox, camera: &Camera, scale: &BoxScale) -> Vec<DVec3> {
    let (nx, ny) = (mesh.heights.nx, mesh.heights.ny);
    let border = (0..nx)
        .flat_map(|i| [(i, 0), (i, ny - 1)])
        .chain((0..ny).flat_map(|j| [(0, j), (nx - 1, j)]));
    let axis = z_axis_corner(camera, scale, axis_box);
    axis_box
        .floor_corners()
        .into_iter()
        .chain([DVec3::new(axis.x, axis.y, axis_box.top)])
        .chain(border.map(|(i, j)| mesh.node(i, j)))
        .collect()
}

/// A line under the plot: the view and the clip.
fn note(out: &mut String, mesh: &Mesh, camera: &Camera, height: f64) {
    let clip = match mesh.clipped_at {
        Some(at) => format!("surface clipped at U_t = {}", significant(at)),
        None => "surface not clipped".to_owned(),
    };
    let _ = writeln!(
        out,
        r##"<text x="12" y="{:.1}" font-size="12" fill="#555">view: azimuth {}°, elevation {}°; mesh {} × {} cells; {clip}</text>"##,
        height - 12.0,
        camera.azimuth,
        camera.elevation,
        mesh.heights.nx - 1,
        mesh.heights.ny - 1,
    );
}

/// `value` with four significant digits.
fn significant(value: f64) -> String {
    let digits = (3 - value.abs().max(1e-300).log10().floor() as i32).clamp(0, 12) as usize;
    format!("{value:.digits$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The x of the first `<text …>` element holding `title`, and of the colour bar's frame.
    fn title_and_bar_x(svg: &str, title: &str) -> (f64, f64) {
        let x_of = |tag: &str| {
            let x = tag.split("x=\"").nth(1).expect("an x").split('"').next();
            x.and_then(|x| x.parse::<f64>().ok()).expect("a number")
        };
        let end = svg.find(&format!(">{title}</text>")).expect("the title");
        let start = svg[..end].rfind("<text").expect("its tag");
        let bar = svg.find(r#"<g id="colorbar""#).expect("a colour bar");
        let bar_rect = &svg[bar..][svg[bar..].find("<rect").expect("a rect")..];
        (x_of(&svg[start..end]), x_of(bar_rect))
    }

    #[test]
    fn the_y_axis_title_clears_the_colour_bar_at_every_azimuth() {
        let scene = Scene::paper_default();
        for azimuth in [0.0, 2.0, 30.0, 90.0, 150.0, 182.0, 270.0, 330.0] {
            let figure = SurfaceFigure {
                camera: Camera {
                    azimuth,
                    elevation: 26.0,
                },
                ..SurfaceFigure::default()
            };
            let svg = surface_svg(&scene, &figure).expect("a figure");
            let (title, bar) = title_and_bar_x(&svg, "y [m]");
            // The title is centred at its x and about 42 px wide.
            assert!(
                title + 21.0 < bar,
                "azimuth {azimuth}: title at {title}, bar at {bar}"
            );
        }
    }
}
