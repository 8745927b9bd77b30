//! The canvas: the world view with its layers, and the mouse interaction (drag markers, pan,
//! zoom about the cursor, select, context menu).

mod colormap;
mod layers;
mod overlays;
mod transform;

pub use colormap::{family as family_color, viridis};
pub use overlays::HALO as LESSON_HALO;
pub use transform::ViewTransform;

use apf_core::{DVec2, Scene, bounds, sim};
use egui::{Pos2, Sense};

use crate::app::{App, Command, Selection, View};

/// A draggable marker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Handle {
    /// The robot's start x_s.
    Start,
    /// The tip of the start-heading arrow.
    Heading,
    /// The goal x_d.
    Goal,
    /// An obstacle's centre.
    Obstacle(usize),
    /// An attractor's centre.
    Attractor(usize),
}

/// What a drag on the canvas is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Drag {
    /// Moving a marker; `offset` is marker minus pointer, in metres, so it does not jump.
    Handle {
        /// The marker.
        handle: Handle,
        /// Marker position minus pointer position at the press.
        offset: DVec2,
    },
    /// Panning the view.
    Pan,
    /// Drawing the free cross-section line from this world point.
    Section {
        /// Where the drag started, in metres.
        from: DVec2,
    },
}

/// What a drag on empty canvas does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Tool {
    /// Drag markers; drag empty space to pan (Shift+drag draws a cross-section).
    #[default]
    Move,
    /// Every drag draws the free cross-section line.
    Section,
}

/// The canvas's runtime state (never persisted).
#[derive(Default)]
pub struct CanvasState {
    /// The drag under way.
    pub drag: Option<Drag>,
    /// Where the context menu was opened, in world metres.
    pub menu_at: Option<DVec2>,
    /// The heatmap texture and the grid it shows.
    pub(crate) heat: Option<layers::HeatTexture>,
    /// What a drag does.
    pub tool: Tool,
}

impl CanvasState {
    /// Whether a drag is under way.
    pub fn dragging(&self) -> bool {
        self.drag.is_some()
    }
}

/// The length of the start-heading arrow, in screen points.
pub const HEADING_ARROW: f32 = 42.0;
/// How close the pointer must be to a marker to grab it, in screen points.
const GRAB: f32 = 11.0;

/// The start heading actually used (the scene's, or −∇U_t at the start).
pub fn start_heading(app: &App) -> f64 {
    let scene = &app.state.scene;
    scene.robot.heading.unwrap_or_else(|| {
        app.cache
            .scene
            .as_ref()
            .map_or(0.0, |s| sim::start_heading(&s.field, &scene.robot))
    })
}

/// The marker under screen point `p`, if any.
pub fn hit(app: &App, t: &ViewTransform, p: Pos2) -> Option<Handle> {
    let scene = &app.state.scene;
    let near = |w: DVec2, r: f32| t.to_screen(w).distance(p) <= r;
    let heading = start_heading(app);
    let tip = t.to_screen(scene.robot.start)
        + HEADING_ARROW * egui::vec2(heading.cos() as f32, -(heading.sin() as f32));
    if tip.distance(p) <= GRAB {
        return Some(Handle::Heading);
    }
    if near(scene.robot.start, GRAB) {
        return Some(Handle::Start);
    }
    if near(scene.goal.position, GRAB) {
        return Some(Handle::Goal);
    }
    if let Some(i) = scene.attractors.iter().position(|a| near(a.position, GRAB)) {
        return Some(Handle::Attractor(i));
    }
    scene
        .obstacles
        .iter()
        .position(|o| near(o.position, t.length(o.radius).max(GRAB)))
        .map(Handle::Obstacle)
}

fn handle_position(app: &App, handle: Handle, t: &ViewTransform) -> DVec2 {
    let scene = &app.state.scene;
    match handle {
        Handle::Start => scene.robot.start,
        Handle::Heading => {
            let h = start_heading(app);
            scene.robot.start + f64::from(HEADING_ARROW) / t.scale * DVec2::new(h.cos(), h.sin())
        }
        Handle::Goal => scene.goal.position,
        Handle::Obstacle(i) => scene.obstacles.get(i).map_or(DVec2::ZERO, |o| o.position),
        Handle::Attractor(i) => scene.attractors.get(i).map_or(DVec2::ZERO, |a| a.position),
    }
}

/// Attractors given by `alpha_ratio` need α̃, which vanishes when condition (18) fails (too near
/// the goal). Such attractors switch to their current absolute α instead of making the scene
/// invalid.
pub fn keep_valid(mut scene: Scene, current_alphas: &[f64]) -> Scene {
    let goal = scene.goal.position;
    let sigma = scene.goal.sigma;
    for (attractor, alpha) in scene.attractors.iter_mut().zip(current_alphas) {
        let x_prime = attractor.position.distance(goal);
        if attractor.alpha_ratio.is_some()
            && bounds::SaddleBound::new(sigma, x_prime, attractor.gamma).is_none()
        {
            attractor.alpha_ratio = None;
            attractor.alpha = Some(*alpha);
        }
    }
    scene
}

/// The scene with `handle` moved to world point `to`.
pub fn moved(app: &App, handle: Handle, to: DVec2) -> Scene {
    let mut scene = app.state.scene.clone();
    match handle {
        Handle::Start => scene.robot.start = to,
        Handle::Heading => {
            let d = to - scene.robot.start;
            if d.length_squared() > 0.0 {
                scene.robot.heading = Some(d.y.atan2(d.x));
            }
        }
        Handle::Goal => scene.goal.position = to,
        Handle::Obstacle(i) => {
            if let Some(o) = scene.obstacles.get_mut(i) {
                o.position = to;
            }
        }
        Handle::Attractor(i) => {
            if let Some(a) = scene.attractors.get_mut(i) {
                a.position = to;
            }
        }
    }
    let alphas = app.current_alphas();
    keep_valid(scene, &alphas)
}

/// Draws the canvas and handles its input. Interaction edits are applied at once, so that the
/// layers drawn this frame already show them.
pub fn ui(ui: &mut egui::Ui, app: &mut App) -> Vec<Command> {
    let mut commands = Vec::new();
    let rect = ui.max_rect();
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "field canvas"));

    if app.state.view.scale <= 0.0 {
        let region = app
            .cache
            .scene
            .as_ref()
            .map_or_else(|| app.state.scene.default_region(), |s| s.report.region);
        let fit = ViewTransform::fit(rect, region);
        app.state.view = View {
            center: fit.center,
            scale: fit.scale,
        };
    }
    let mut t = ViewTransform {
        rect,
        center: app.state.view.center,
        scale: app.state.view.scale,
    };

    // Press: decide what the drag moves.
    if response.drag_started() {
        let origin = ui
            .input(|i| i.pointer.press_origin())
            .unwrap_or(rect.center());
        let shift = ui.input(|i| i.modifiers.shift);
        let drawing = app.canvas.tool == Tool::Section || shift;
        app.canvas.drag = Some(match hit(app, &t, origin).filter(|_| !drawing) {
            Some(handle) => {
                let offset = handle_position(app, handle, &t) - t.to_world(origin);
                if let Handle::Obstacle(i) = handle {
                    app.apply(Command::Select(Some(Selection::Obstacle(i))));
                } else if let Handle::Attractor(i) = handle {
                    app.apply(Command::Select(Some(Selection::Attractor(i))));
                }
                Drag::Handle { handle, offset }
            }
            None if drawing => Drag::Section {
                from: t.to_world(origin),
            },
            None => Drag::Pan,
        });
    }
    if response.dragged() {
        match app.canvas.drag {
            Some(Drag::Handle { handle, offset }) => {
                if let Some(p) = response.interact_pointer_pos() {
                    let scene = moved(app, handle, t.to_world(p) + offset);
                    app.apply(Command::Edit {
                        scene: Box::new(scene),
                        group: Some(response.id.with("drag")),
                    });
                }
            }
            Some(Drag::Pan) => {
                let d = response.drag_delta();
                t.center -= DVec2::new(f64::from(d.x), -f64::from(d.y)) / t.scale;
            }
            Some(Drag::Section { from }) => {
                if let Some(p) = response.interact_pointer_pos() {
                    // The old section stays until the new one is long enough to see.
                    let to = t.to_world(p);
                    if overlays::is_drawn_section(&t, from, to) {
                        app.apply(Command::SetSection(Some([from, to])));
                    }
                }
            }
            None => {}
        }
    }
    if response.drag_stopped() {
        app.canvas.drag = None;
    }
    if response.clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        let selection = match hit(app, &t, p) {
            Some(Handle::Obstacle(i)) => Some(Selection::Obstacle(i)),
            Some(Handle::Attractor(i)) => Some(Selection::Attractor(i)),
            _ => None,
        };
        app.apply(Command::Select(selection));
    }
    if response.secondary_clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        app.canvas.menu_at = Some(t.to_world(p));
        match hit(app, &t, p) {
            Some(Handle::Obstacle(i)) => app.apply(Command::Select(Some(Selection::Obstacle(i)))),
            Some(Handle::Attractor(i)) => app.apply(Command::Select(Some(Selection::Attractor(i)))),
            _ => {}
        }
    }
    // Zoom with the wheel or a pinch, about the cursor.
    if let Some(hover) = response.hover_pos() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta().y, i.zoom_delta()));
        let factor = f64::from(zoom) * (f64::from(scroll) * 0.002).exp();
        if (factor - 1.0).abs() > 1e-6 {
            t = t.zoomed(factor, hover);
        }
        app.hover_world = Some(t.to_world(hover));
    } else {
        app.hover_world = None;
    }
    app.state.view = View {
        center: t.center,
        scale: t.scale,
    };
    app.transform = Some(t);

    // Everything derived is brought up to date before painting: same-frame layers.
    app.recompute(t.visible_region());
    let painter = ui.painter_at(rect);
    layers::paint(ui, &painter, &response, app, &t);
    overlays::section_line(&painter, app, &t);
    overlays::lesson_halo(&painter, app, &t);
    overlays::sweep_legend(&painter, app, &t);

    let selection = app.selection;
    let menu_at = app
        .canvas
        .menu_at
        .unwrap_or_else(|| t.to_world(rect.center()));
    response.context_menu(|ui| {
        if ui.button("Add obstacle here").clicked() {
            commands.push(Command::AddObstacle(menu_at));
            ui.close();
        }
        if ui.button("Add attractor here").clicked() {
            commands.push(Command::AddAttractor(menu_at));
            ui.close();
        }
        if let Some(selection) = selection {
            let label = match selection {
                Selection::Obstacle(i) => format!("Delete obstacle {i}"),
                Selection::Attractor(i) => format!("Delete attractor {i}"),
            };
            if ui.button(label).clicked() {
                commands.push(Command::Delete(selection));
                ui.close();
            }
        }
        ui.separator();
        if ui.button("Fit view").clicked() {
            commands.push(Command::Fit);
            ui.close();
        }
    });
    commands
}
