//! The canvas's mouse interaction, apart from painting: hit tests, and drags, clicks, the wheel
//! and pinches turned into commands. Marker drags move elements; a drag on empty canvas pans
//! (or draws the cross-section with the Section tool or Shift); the wheel zooms about the cursor.

use apf_core::DVec2;
use apf_core::edit::{Element, ObstacleKind};
use egui::{Pos2, Response};

use super::{CanvasMemory, HEADING_ARROW, Tool, ViewTransform, overlays};
use crate::command::{CommandQueue, DocumentCommand, UiCommand, ViewCommand};
use crate::context::ViewerContext;
use crate::document::DocumentEdit;
use crate::history::EditGroup;
use crate::session::Selection;
use crate::settings::View;

/// How close the pointer must be to a marker to grab it, in screen points.
const GRAB: f32 = 11.0;

/// A draggable marker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Handle {
    /// A scene element (the start, the goal, an obstacle, an attractor).
    Element(Element),
    /// The tip of the start-heading arrow.
    Heading,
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
        /// Whether the drag has drawn a section long enough to see.
        drawn: bool,
    },
}

/// The tip of the start-heading arrow on screen.
fn heading_tip(ctx: &ViewerContext<'_>, t: &ViewTransform) -> Pos2 {
    let heading = ctx.start_heading();
    t.to_screen(ctx.scene().robot.start)
        + HEADING_ARROW * egui::vec2(heading.cos() as f32, -(heading.sin() as f32))
}

/// The marker under screen point `p`, if any: the heading tip, the start, the goal, an
/// attractor, a wall's end or a polygon's vertex, then an obstacle (whose body counts when it is
/// larger than the grab radius).
pub fn hit(ctx: &ViewerContext<'_>, t: &ViewTransform, p: Pos2) -> Option<Handle> {
    let scene = ctx.shown_scene();
    let near = |w: DVec2, r: f32| t.to_screen(w).distance(p) <= r;
    if heading_tip(ctx, t).distance(p) <= GRAB {
        return Some(Handle::Heading);
    }
    if near(scene.robot.start, GRAB) {
        return Some(Handle::Element(Element::Start));
    }
    if near(scene.goal.position, GRAB) {
        return Some(Handle::Element(Element::Goal));
    }
    if let Some(i) = scene.attractors.iter().position(|a| near(a.position, GRAB)) {
        return Some(Handle::Element(Element::Attractor(i)));
    }
    // A wall's end or a polygon's vertex before any body, so that a vertex on a body can be
    // grabbed.
    for (i, o) in scene.obstacles.iter().enumerate() {
        if o.shape.is_disc() {
            continue;
        }
        if let Some(k) = o.shape.points().iter().position(|q| near(*q, GRAB)) {
            return Some(Handle::Element(Element::ObstaclePoint(i, k)));
        }
    }
    let world = t.to_world(p);
    scene
        .obstacles
        .iter()
        .position(|o| match &o.shape {
            apf_core::Shape::Disc(center) => near(*center, t.length(o.radius).max(GRAB)),
            shape => t.length(shape.distance(world)) <= t.length(o.radius).max(GRAB),
        })
        .map(|i| Handle::Element(Element::Obstacle(i)))
}

fn handle_position(ctx: &ViewerContext<'_>, handle: Handle, t: &ViewTransform) -> DVec2 {
    match handle {
        Handle::Heading => t.to_world(heading_tip(ctx, t)),
        Handle::Element(element) => element.position(ctx.shown_scene()).unwrap_or(DVec2::ZERO),
    }
}

fn selection_of(handle: Option<Handle>) -> Option<Selection> {
    match handle {
        Some(Handle::Element(element)) => Selection::of(element),
        _ => None,
    }
}

/// Handles this frame's input on the canvas. Returns the transform to paint with (panned and
/// zoomed by this frame's input; the view command that persists it is queued).
pub fn handle(
    ui: &egui::Ui,
    response: &Response,
    ctx: &ViewerContext<'_>,
    memory: &mut CanvasMemory,
    mut t: ViewTransform,
    commands: &mut CommandQueue,
) -> ViewTransform {
    let before = t;
    // Two fingers on the canvas: the pinch zooms and the pair's movement pans, about the
    // fingers' centre. The one-finger drag under way (a marker, a pan) stops until they lift.
    let two_fingers = ui
        .input(|i| i.multi_touch())
        .filter(|touch| t.rect.contains(touch.center_pos));
    if let Some(touch) = two_fingers {
        memory.drag = None;
        let d = touch.translation_delta;
        t.center -= DVec2::new(f64::from(d.x), -f64::from(d.y)) / t.scale;
        t = t.zoomed(f64::from(touch.zoom_delta), touch.center_pos);
    }
    if response.drag_started() && two_fingers.is_none() {
        let origin = ui
            .input(|i| i.pointer.press_origin())
            .unwrap_or(t.rect.center());
        let drawing = ctx.session.tool == Tool::Section || ui.input(|i| i.modifiers.shift);
        let under = hit(ctx, &t, origin).filter(|_| !drawing);
        memory.drag = Some(match under {
            Some(handle) => {
                if let Some(selection) = selection_of(Some(handle)) {
                    commands.push(ViewCommand::Select(Some(selection)));
                }
                let offset = handle_position(ctx, handle, &t) - t.to_world(origin);
                Drag::Handle { handle, offset }
            }
            None if drawing => Drag::Section {
                from: t.to_world(origin),
                drawn: false,
            },
            None => Drag::Pan,
        });
    }
    if response.dragged() {
        match memory.drag {
            Some(Drag::Handle { handle, offset }) => {
                if let Some(p) = response.interact_pointer_pos() {
                    let to = t.to_world(p) + offset;
                    let edit = match handle {
                        // Dragged where it is drawn (a moving obstacle at the timeline's
                        // time), moved by as much where the document places it.
                        Handle::Element(element) => DocumentEdit::Move(
                            element,
                            t.resolved(
                                to + element.position(ctx.scene()).unwrap_or(DVec2::ZERO)
                                    - element.position(ctx.shown_scene()).unwrap_or(DVec2::ZERO),
                            ),
                        ),
                        Handle::Heading => DocumentEdit::HeadingTowards(to),
                    };
                    commands.push(DocumentCommand::Edit {
                        edit,
                        group: Some(EditGroup(response.id.with("drag").value())),
                    });
                }
            }
            Some(Drag::Pan) => {
                let d = response.drag_delta();
                t.center -= DVec2::new(f64::from(d.x), -f64::from(d.y)) / t.scale;
            }
            Some(Drag::Section { from, .. }) => {
                if let Some(p) = response.interact_pointer_pos() {
                    // The old section stays until the new one is long enough to see.
                    let to = t.to_world(p);
                    if overlays::is_drawn_section(&t, from, to) {
                        commands.push(ViewCommand::SetSection(Some([from, to])));
                        memory.drag = Some(Drag::Section { from, drawn: true });
                    }
                }
            }
            None => {}
        }
    }
    if response.drag_stopped() {
        // A section drawn: its plot is opened (it is in the Plots section), and the Section
        // tool has done its one job, so that the next drag moves what it grabs again.
        if matches!(memory.drag, Some(Drag::Section { drawn: true, .. })) {
            commands.push(UiCommand::SideSection {
                title: crate::panels::PLOTS_TITLE,
                open: true,
            });
            commands.push(ViewCommand::SetTool(Tool::Move));
        }
        memory.drag = None;
    }
    if response.clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        commands.push(ViewCommand::Select(selection_of(hit(ctx, &t, p))));
    }
    if response.secondary_clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        memory.menu_at = Some(t.to_world(p));
        memory.menu_on = match hit(ctx, &t, p) {
            Some(Handle::Element(element)) => Some(element),
            _ => None,
        };
        if let Some(selection) = selection_of(hit(ctx, &t, p)) {
            commands.push(ViewCommand::Select(Some(selection)));
        }
    }
    // Zoom with the wheel or a trackpad pinch (Ctrl+wheel), about the cursor; a touch pinch
    // was handled above.
    if let Some(hover) = response.hover_pos().filter(|_| two_fingers.is_none()) {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta().y, i.zoom_delta()));
        let factor = f64::from(zoom) * (f64::from(scroll) * 0.002).exp();
        if (factor - 1.0).abs() > 1e-6 {
            t = t.zoomed(factor, hover);
        }
    }
    if t != before {
        commands.push(ViewCommand::SetView(View {
            center: t.center,
            scale: t.scale,
        }));
    }
    t
}

/// The canvas's context menu: add an obstacle (a disc, a wall or a polygon) or an attractor where
/// it was opened, add or delete a polygon's vertex there, delete the selection, fit the view.
pub fn context_menu(
    response: &Response,
    ctx: &ViewerContext<'_>,
    memory: &CanvasMemory,
    t: &ViewTransform,
    commands: &mut CommandQueue,
) {
    let at = t.resolved(
        memory
            .menu_at
            .unwrap_or_else(|| t.to_world(t.rect.center())),
    );
    let selection = ctx.session.selection;
    let on = memory.menu_on;
    // A drag on the canvas is not a click, which is what closes the menu by itself: without
    // this the menu stayed over the canvas, offering edits at a place the drag had left.
    if response.drag_started() {
        egui::Popup::close_id(&response.ctx, egui::Popup::default_response_id(response));
    }
    response.context_menu(|ui| {
        for (label, kind) in [
            ("Add obstacle here", ObstacleKind::Disc),
            ("Add wall here", ObstacleKind::Wall),
            ("Add polygon here", ObstacleKind::Polygon),
        ] {
            if ui.button(label).clicked() {
                commands.push(DocumentCommand::edit(DocumentEdit::AddObstacle(at, kind)));
                ui.close();
            }
        }
        // A polygon's vertex count; 0 for any other obstacle.
        let vertices = |i: usize| match ctx.scene().obstacles.get(i).map(|o| &o.shape) {
            Some(apf_core::Shape::Polygon(points)) => points.len(),
            _ => 0,
        };
        let polygon = |i: usize| vertices(i) > 0;
        // (label, edit, whether it can be made)
        let vertex_item = match on {
            Some(Element::Obstacle(i)) if polygon(i) => Some((
                "Add a vertex here".to_owned(),
                DocumentEdit::InsertVertex(i, at),
                true,
            )),
            Some(element @ Element::ObstaclePoint(i, k)) if polygon(i) => Some((
                format!("Delete vertex {k}"),
                DocumentEdit::Remove(element),
                vertices(i) > 3,
            )),
            _ => None,
        };
        if let Some((label, edit, possible)) = vertex_item
            && ui
                .add_enabled(possible, egui::Button::new(label))
                .on_disabled_hover_text("A polygon keeps at least 3 vertices")
                .clicked()
        {
            commands.push(DocumentCommand::edit(edit));
            ui.close();
        }
        if ui.button("Add attractor here").clicked() {
            commands.push(DocumentCommand::edit(DocumentEdit::AddAttractor(at)));
            ui.close();
        }
        if let Some(selection) = selection {
            let label = match selection {
                Selection::Obstacle(i) => format!("Delete obstacle {i}"),
                Selection::Attractor(i) => format!("Delete attractor {i}"),
            };
            if ui.button(label).clicked() {
                commands.push(DocumentCommand::edit(DocumentEdit::Remove(
                    selection.element(),
                )));
                ui.close();
            }
        }
        ui.separator();
        if ui.button("Fit view").clicked() {
            commands.push(ViewCommand::Fit);
            ui.close();
        }
    });
}
