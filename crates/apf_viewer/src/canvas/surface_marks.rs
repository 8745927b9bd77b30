//! What the 3D view draws over the surface, from the same camera: the run draped on it with the
//! robot at the playback time, the obstacles' bodies and active regions draped on it, the goal,
//! the start, the attractors and the critical points at their heights, each where its layer is
//! shown and cut where the surface hides it ([`OccludingSurface`]), and the symbols that were
//! drawn, for the view's legend.

use apf_core::DVec2;
use apf_figure::style::Symbol;
use egui::{Align2, Rect, Stroke, vec2};
use glam::Vec3;

use super::gpu_field::surface::SurfaceCamera;
use super::layers::shapes::{Ground, label};
use super::style;
use super::surface_occlusion::OccludingSurface;
use crate::context::ViewerContext;
use crate::derived::SceneOutputs;

/// The most path points drawn (the path is thinned to this many, evenly by tick).
const PATH_POINTS: usize = 1500;
/// The points per full turn of a draped outline.
const OUTLINE_POINTS: usize = 96;

/// A set of the style table's symbols, each once: what a view drew, which its legend lists.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawnSymbols(u32);

// One bit per symbol.
const _: () = assert!(Symbol::ALL.len() <= 32);

impl DrawnSymbols {
    /// The set with `symbol` in it.
    fn insert(&mut self, symbol: Symbol) {
        self.0 |= 1 << symbol as u32;
    }

    /// The symbols, in the style table's order (the legends' order).
    pub fn to_vec(self) -> Vec<Symbol> {
        Symbol::ALL
            .into_iter()
            .filter(|symbol| self.0 & (1 << *symbol as u32) != 0)
            .collect()
    }
}

fn drawn_id() -> egui::Id {
    egui::Id::NULL.with("apf_surface_drawn_symbols")
}

/// Keeps `drawn`, this frame's symbols of the 3D view, for [`drawn_last_frame`].
pub fn record(ctx: &egui::Context, drawn: DrawnSymbols) {
    ctx.data_mut(|d| d.insert_temp(drawn_id(), drawn));
}

/// The symbols the 3D view drew in its last frame (what its legend lists); `None` before it
/// was first drawn.
pub fn drawn_last_frame(ctx: &egui::Context) -> Option<DrawnSymbols> {
    ctx.data(|d| d.get_temp::<DrawnSymbols>(drawn_id()))
}

/// What the marks are drawn with, and what has been drawn so far.
pub struct Marks<'a> {
    /// The view's painter, clipped to it.
    pub painter: &'a egui::Painter,
    /// The view.
    pub rect: Rect,
    /// The camera of this frame's picture.
    pub camera: &'a SurfaceCamera,
    /// The region's centre, the origin of the surface's coordinates.
    pub center: DVec2,
    /// The field the surface shows.
    pub field: &'a apf_core::Field,
    /// What tells the points the surface hides; `None` draws every point (a field too costly
    /// to sample).
    pub occluder: Option<OccludingSurface<'a>>,
    /// The symbols drawn so far (inside the view).
    pub drawn: DrawnSymbols,
}

impl Marks<'_> {
    /// The world point `p` on the surface, lifted by `lift` metres, in the surface's
    /// coordinates.
    fn surface_point(&self, p: DVec2, lift: f32) -> Vec3 {
        let d = p - self.center;
        let z = self.camera.height_of(self.field.value(p)) + lift;
        Vec3::new(d.x as f32, d.y as f32, z)
    }

    /// Where the surface shows the world point `p`, lifted by `lift` metres.
    pub fn on_surface(&self, p: DVec2, lift: f32) -> Option<egui::Pos2> {
        self.camera.project(self.rect, self.surface_point(p, lift))
    }

    /// Where the surface shows `p`, lifted by `lift` metres, if the surface does not hide it.
    fn seen(&self, p: DVec2, lift: f32) -> Option<egui::Pos2> {
        let point = self.surface_point(p, lift);
        if let Some(occluder) = &self.occluder
            && !occluder.visible(point)
        {
            return None;
        }
        self.camera.project(self.rect, point)
    }

    /// The parts of the line through `points` draped on the surface (lifted by `lift`) that
    /// the surface does not hide, on screen: the line is resampled every cell of the
    /// occluder's grid (a wall's outline has sides of one segment), tested about once a cell,
    /// and a segment is kept where both its ends are seen.
    fn seen_runs(
        &self,
        points: impl IntoIterator<Item = DVec2>,
        lift: f32,
    ) -> Vec<Vec<egui::Pos2>> {
        let step = self.occluder.as_ref().map(OccludingSurface::cell);
        let mut runs = Vec::new();
        let mut run: Vec<egui::Pos2> = Vec::new();
        // A point within a cell of the last one tested shares its answer: the grid resolves
        // nothing finer, and a run's 800 ticks a few millimetres apart cost a march each.
        let mut tested: Option<(DVec2, bool)> = None;
        for p in resampled(points, step) {
            let point = self.surface_point(p, lift);
            let visible = match (tested, &self.occluder, step) {
                (_, None, _) => true,
                (Some((q, visible)), _, Some(step)) if q.distance(p) < step => visible,
                (_, Some(occluder), _) => {
                    let visible = occluder.visible(point);
                    tested = Some((p, visible));
                    visible
                }
            };
            match visible
                .then(|| self.camera.project(self.rect, point))
                .flatten()
            {
                Some(at) => run.push(at),
                None if run.len() > 1 => runs.push(std::mem::take(&mut run)),
                None => run.clear(),
            }
        }
        if run.len() > 1 {
            runs.push(run);
        }
        runs
    }

    /// The line of `symbol` through `points` draped on the surface, cut where it is hidden.
    fn draped_line(
        &mut self,
        points: impl IntoIterator<Item = DVec2>,
        lift: f32,
        symbol: Symbol,
        style: &apf_figure::style::Style,
    ) {
        for run in self.seen_runs(points, lift) {
            style::line(self.painter, &run, style, true);
            self.note(symbol, &run);
        }
    }

    /// The world point whose place on the surface is drawn at `pos`, if the surface is there.
    pub fn under(&self, pos: egui::Pos2) -> Option<DVec2> {
        let at = |x: f32, y: f32| self.center + DVec2::new(f64::from(x), f64::from(y));
        let height = |x, y| self.camera.height_of(self.field.value(at(x, y)));
        let picked = self.camera.pick(self.rect, pos, height)?;
        Some(at(picked.x, picked.y))
    }

    /// Notes `symbol` as drawn when any of `points` lies in the view.
    fn note(&mut self, symbol: Symbol, points: &[egui::Pos2]) {
        if points.iter().any(|p| self.rect.contains(*p)) {
            self.drawn.insert(symbol);
        }
    }

    /// The marker of `symbol` at `p` on the surface, with its `label` beside it.
    fn mark(&mut self, p: DVec2, symbol: Symbol, label_text: Option<&str>) {
        let Some(at) = self.seen(p, 0.0) else {
            return;
        };
        style::marker(self.painter, at, symbol.style(), vec2(1.0, 0.0));
        if let Some(text) = label_text {
            label(
                self.painter,
                at + vec2(8.0, -8.0),
                Align2::LEFT_BOTTOM,
                text,
                Ground::Colour,
            );
        }
        self.note(symbol, &[at]);
    }

    /// The run of the chosen model draped on the surface.
    pub fn path(&mut self, ctx: &ViewerContext<'_>, outputs: &SceneOutputs) {
        if !ctx.settings.layers.is_shown("robot") {
            return;
        }
        let model = ctx.settings.model;
        let run = outputs.simulation(model);
        let step = (run.ticks.len() / PATH_POINTS).max(1);
        let lift = self.path_lift();
        let points = run
            .ticks
            .iter()
            .step_by(step)
            .chain(run.ticks.last())
            .map(|tick| tick.position);
        let symbol = super::layers::path_symbol(model);
        self.draped_line(points, lift, symbol, symbol.style());
    }

    /// How far the run is lifted above the surface, so that it is not hidden in it.
    fn path_lift(&self) -> f32 {
        0.004 * self.camera.grid[2].max(self.camera.grid[3])
    }

    /// The robot at the playback time, over everything else (it is what moves): its footprint
    /// draped on the surface and its heading, as on the plane, with a solid dot that reads at
    /// any distance (the footprint is a few points across when the camera is far).
    pub fn robot(&mut self, ctx: &ViewerContext<'_>, outputs: &SceneOutputs) {
        if !ctx.settings.layers.is_shown("robot") {
            return;
        }
        let run = outputs.simulation(ctx.settings.model);
        let Some(tick) = run.tick_at(ctx.session.playback.time) else {
            return;
        };
        let (lift, radius) = (self.path_lift(), ctx.scene().robot.radius);
        let Some(at) = self.seen(tick.position, lift) else {
            return;
        };
        let robot = Symbol::Robot.style();
        let footprint: Vec<egui::Pos2> = apf_core::Shape::Disc(tick.position)
            .outline(radius, OUTLINE_POINTS / 2)
            .into_iter()
            .filter_map(|p| self.on_surface(p, lift))
            .collect();
        self.painter.extend(style::region_shapes(&footprint, robot));
        let nose = tick.position + radius * DVec2::new(tick.heading.cos(), tick.heading.sin());
        if let Some(nose) = self.on_surface(nose, lift) {
            self.painter
                .line_segment([at, nose], Stroke::new(2.5, style::color(robot.stroke)));
        }
        self.painter.circle(
            at,
            5.0,
            style::color(robot.stroke),
            Stroke::new(1.5, egui::Color32::WHITE),
        );
        self.note(Symbol::Robot, &[at]);
    }

    /// The closed outline of the set within `r` of `shape`'s core, in the world.
    fn closed_outline(shape: &apf_core::Shape, r: f64) -> Vec<DVec2> {
        let mut outline = shape.outline(r, OUTLINE_POINTS);
        outline.extend(outline.first().copied());
        outline
    }

    /// Each obstacle's body R_c as a line along its outline (a fill would cover the peak that
    /// rises inside it) and its active region R_o* (eq. 3), draped on the surface (where the
    /// surface is clipped, on its cut) and cut where it is hidden, as `apf render --view 3d`
    /// draws them. Nothing when the obstacles' layer is hidden.
    pub fn obstacles(&mut self, ctx: &ViewerContext<'_>, outputs: &SceneOutputs) {
        if !ctx.settings.layers.is_shown("obstacles") {
            return;
        }
        let scene = ctx.shown_scene();
        for (k, (obstacle, report)) in scene
            .obstacles
            .iter()
            .zip(&outputs.report.obstacles)
            .enumerate()
        {
            if let Some(active) = report.active_radius {
                let ring = Self::closed_outline(&obstacle.shape, active);
                let symbol = Symbol::ObstacleActiveRegion;
                self.draped_line(ring, 0.0, symbol, symbol.style());
            }
            let body = Self::closed_outline(&obstacle.shape, obstacle.radius);
            let outline = Symbol::Obstacle.style().as_draped_outline();
            self.draped_line(body, 0.0, Symbol::Obstacle, &outline);
            if let Some(at) = self.seen(obstacle.position(), 0.0) {
                label(
                    self.painter,
                    at + vec2(8.0, -8.0),
                    Align2::LEFT_BOTTOM,
                    &format!("o{k}"),
                    Ground::Colour,
                );
            }
        }
    }

    /// The attractors, the goal, the start and the critical points at their heights, where
    /// their layers are shown.
    pub fn markers(&mut self, ctx: &ViewerContext<'_>, outputs: &SceneOutputs) {
        let layers = &ctx.settings.layers;
        let scene = ctx.shown_scene();
        if layers.is_shown("attractors") {
            for (k, attractor) in scene.attractors.iter().enumerate() {
                self.mark(
                    attractor.position,
                    Symbol::Attractor,
                    Some(&format!("a{k}")),
                );
            }
        }
        if layers.is_shown("goal_start") {
            self.mark(scene.goal.position, Symbol::Goal, Some("x_d"));
            self.mark(scene.robot.start, Symbol::Start, Some("x_s"));
        }
        if layers.is_shown("critical_points") {
            let report = &outputs.report;
            for point in &report.critical_points {
                let global = report.global_minimum == Some(point.position);
                self.mark(
                    point.position,
                    Symbol::critical_point(point.kind, global),
                    None,
                );
            }
        }
    }

    /// Notes the isolines as drawn, when the picture drew them.
    pub fn isolines(&mut self, drawn: bool) {
        if drawn {
            self.drawn.insert(Symbol::Isoline);
        }
    }
}

/// `points` with points added along each segment, so that none is longer than `step` (as they
/// are without a step).
fn resampled(
    points: impl IntoIterator<Item = DVec2>,
    step: Option<f64>,
) -> impl Iterator<Item = DVec2> {
    let mut previous: Option<DVec2> = None;
    points.into_iter().flat_map(move |p| {
        let from = previous.replace(p);
        let pieces = match (from, step) {
            (Some(from), Some(step)) if step > 0.0 => {
                (from.distance(p) / step).ceil().clamp(1.0, 1e4) as usize
            }
            _ => 1,
        };
        (1..=pieces).map(move |k| match from {
            Some(from) => from.lerp(p, k as f64 / pieces as f64),
            None => p,
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_segment_is_resampled_and_a_short_one_kept() {
        let points = [DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(1.05, 0.0)];
        let out: Vec<DVec2> = resampled(points, Some(0.25)).collect();
        assert_eq!(out.len(), 1 + 4 + 1, "{out:?}");
        assert_eq!(out[2], DVec2::new(0.5, 0.0));
        assert_eq!(*out.last().expect("points"), DVec2::new(1.05, 0.0));
        assert_eq!(resampled(points, None).count(), 3);
    }

    #[test]
    fn the_drawn_symbols_come_out_once_each_in_the_tables_order() {
        let mut drawn = DrawnSymbols::default();
        assert!(drawn.to_vec().is_empty());
        for symbol in [
            Symbol::Saddle,
            Symbol::Goal,
            Symbol::Saddle,
            Symbol::Degenerate,
        ] {
            drawn.insert(symbol);
        }
        assert_eq!(
            drawn.to_vec(),
            [Symbol::Goal, Symbol::Saddle, Symbol::Degenerate]
        );
        for symbol in Symbol::ALL {
            drawn.insert(symbol);
        }
        assert_eq!(drawn.to_vec(), Symbol::ALL);
    }
}
