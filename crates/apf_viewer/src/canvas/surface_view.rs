//! The 3D view: the surface of U_t over the scene's region (the paper's Figures 2, 3 and 7),
//! drawn on the GPU by [`gpu_field::surface`], with the scene's marks over it from the same
//! camera ([`surface_marks`]), its colour bar and the legend of what it drew. Dragging orbits, the wheel
//! or a pinch zooms, a right or Shift drag (or two fingers) pans, a double click resets the
//! camera.

use apf_core::DVec2;
use apf_core::analysis::HeatScaling;
use egui::{Align2, Color32, FontId, Rect, Sense, vec2};

use super::gpu_field::FieldPicture;
use super::gpu_field::surface;
use super::surface_marks::{self, DrawnSymbols, Marks};
use crate::command::{CommandQueue, ViewCommand};
use crate::context::ViewerContext;
use crate::settings::{Orbit, ViewMode};

/// Degrees of azimuth per point dragged sideways.
const ORBIT_PER_POINT: f64 = 0.4;

/// The 3D view in `rect`: its picture, its markers and its camera's gestures. Returns the point
/// of the ground under the pointer where it is over the surface (the status bar's x, U_t and
/// |∇U_t| are for it).
pub fn ui(
    ui: &mut egui::Ui,
    rect: Rect,
    ctx: &ViewerContext<'_>,
    commands: &mut CommandQueue,
) -> Option<DVec2> {
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "surface of U_t"));
    let painter = ui.painter_at(rect);
    let background = Color32::from_gray(28);
    painter.rect_filled(rect, 0.0, background);
    let refusal = ctx.gpu_field_refusal();
    if !ctx.session.gpu_field || refusal.is_some() {
        let why = refusal.map_or_else(
            || "The 3D view is drawn by the GPU,\nand no wgpu device runs here.".to_owned(),
            |r| {
                format!(
                    "The 3D view is drawn by the GPU, which holds {} wall and\npolygon edges; \
                     this scene has {}.",
                    super::gpu_field::MAX_SEGMENTS,
                    r.segments
                )
            },
        );
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            why,
            FontId::proportional(15.0),
            Color32::from_gray(220),
        );
        return None;
    }
    let outputs = ctx.outputs()?;
    let region = outputs.report.region;
    let size = region.size();
    let step = surface::metres_per_point([size.x, size.y], ctx.settings.orbit.zoom, rect);
    let orbit = gestures(ui, &response, ctx.settings.orbit, step);
    if orbit != ctx.settings.orbit {
        commands.push(ViewCommand::SetOrbit(orbit));
    }
    let clamped = outputs.heat_scale(HeatScaling::Clamped);
    let top = orbit.clip_height(&clamped);
    let camera = surface::camera(
        [size.x, size.y],
        (orbit.azimuth, orbit.elevation, orbit.zoom),
        [orbit.target.x, orbit.target.y],
        rect.width() / rect.height().max(1.0),
        (clamped.low, top),
    );
    let levels = ctx
        .derived
        .grid
        .as_ref()
        .map_or(&[][..], |grid| &grid.levels[..]);
    let heat = outputs.heat_scale(ctx.settings.heat_scale);
    let mut picture = FieldPicture::new(&outputs.field, region.center(), heat, levels);
    let isolines = ctx.settings.layers.is_shown("isolines");
    picture.isolines = isolines;
    picture.resolution = ctx.session.field_resolution();
    surface::paint(&painter, rect, picture, camera, background);
    let occluder = super::surface_occlusion::Occluder::cached(
        ui.ctx(),
        (outputs.revision, outputs.shown_time.to_bits()),
        &outputs.field,
        region,
    );
    let mut marks = Marks {
        painter: &painter,
        rect,
        camera: &camera,
        center: region.center(),
        field: &outputs.field,
        occluder: occluder.as_deref().map(|o| o.under(&camera)),
        drawn: DrawnSymbols::default(),
    };
    marks.isolines(isolines);
    marks.obstacles(ctx, outputs);
    marks.path(ctx, outputs);
    marks.markers(ctx, outputs);
    marks.robot(ctx, outputs);
    if super::layers::heatmap_shown(ctx) {
        super::layers::colour_bar(&painter, rect, &heat);
    }
    // In the split view the plane beside it has the legend, of the same symbols.
    let legend_shown =
        ctx.settings.view_mode == ViewMode::Surface && ctx.settings.layers.is_shown("legend");
    if legend_shown {
        super::layers::legend::paint_at_right(&painter, ctx.session, rect, &marks.drawn.to_vec());
        super::legend_button(ui, ctx, rect, commands);
    }
    surface_marks::record(ui.ctx(), marks.drawn);
    // The split view's pointer, while it is on the plane's half (last frame's reading).
    if ctx.settings.view_mode == ViewMode::Split
        && !response.hovered()
        && let Some(at) = ctx.hover_world.and_then(|p| marks.on_surface(p, 0.0))
    {
        super::overlays::linked_pointer(&painter, at);
    }
    camera_controls(ui, rect, orbit, commands);
    // Not while the camera turns under the pointer: the reading would only flicker.
    response
        .hover_pos()
        .filter(|_| !response.dragged())
        .and_then(|pos| marks.under(pos))
}

/// The camera after this frame's gestures on the view, where a point of the view spans
/// `metres_per_point` of ground at the point looked at.
fn gestures(
    ui: &egui::Ui,
    response: &egui::Response,
    orbit: Orbit,
    metres_per_point: f64,
) -> Orbit {
    let mut next = orbit;
    // Two fingers pinch to zoom and move together to pan, as on the 2D canvas; the first
    // finger's drag, which the browser also reports, does not orbit meanwhile.
    let two_fingers = ui
        .input(|i| i.multi_touch())
        .filter(|touch| response.rect.contains(touch.center_pos));
    if let Some(touch) = two_fingers {
        next.target = panned(orbit, touch.translation_delta, metres_per_point);
        next.zoom *= f64::from(touch.zoom_delta);
        return next.clamped();
    }
    if response.dragged() {
        let d = response.drag_delta();
        let pan =
            response.dragged_by(egui::PointerButton::Secondary) || ui.input(|i| i.modifiers.shift);
        if pan {
            next.target = panned(orbit, d, metres_per_point);
        } else {
            next.azimuth -= f64::from(d.x) * ORBIT_PER_POINT;
            next.elevation += f64::from(d.y) * 0.3;
        }
    }
    if response.hovered() {
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        next.zoom *= (f64::from(scroll) * 0.002).exp() * f64::from(pinch);
    }
    if response.double_clicked() {
        next = Orbit {
            clip: orbit.clip,
            ..Orbit::default()
        };
    }
    next.clamped()
}

/// The camera's target moved along the ground by a drag of `delta` points, `metres_per_point`
/// across and foreshortened by the elevation along the view, so that the ground follows the
/// pointer: a drag down moves the target away from the camera and the ground down the view.
fn panned(orbit: Orbit, delta: egui::Vec2, metres_per_point: f64) -> DVec2 {
    let (sin, cos) = orbit.azimuth.to_radians().sin_cos();
    let right = DVec2::new(-sin, cos);
    let towards_camera = DVec2::new(cos, sin);
    let across = f64::from(delta.x) * metres_per_point;
    let along = f64::from(delta.y) * metres_per_point / orbit.elevation.to_radians().sin().max(0.2);
    orbit.target - right * across - towards_camera * along
}

/// The reset button and the clip height, in the view's top-left corner.
fn camera_controls(ui: &mut egui::Ui, rect: Rect, orbit: Orbit, commands: &mut CommandQueue) {
    let area = Rect::from_min_size(rect.min + vec2(8.0, 8.0), vec2(260.0, 24.0));
    let mut child = ui.new_child(egui::UiBuilder::new().max_rect(area));
    child.horizontal(|ui| {
        if ui
            .button("⟲ Camera")
            .on_hover_text("Back to the first view (or double-click the view)")
            .clicked()
        {
            commands.push(ViewCommand::SetOrbit(Orbit {
                clip: orbit.clip,
                ..Orbit::default()
            }));
        }
        let mut clip = orbit.clip;
        let label = ui.label("clip at");
        let changed = ui
            .add(
                egui::DragValue::new(&mut clip)
                    .range(0.1..=20.0)
                    .speed(0.02)
                    .suffix(" ×"),
            )
            .labelled_by(label.id)
            .on_hover_text(
                "Where the surface is cut, as a multiple of the clamped heat scale's top \
                 (the 85th percentile of U_t): the obstacles' peaks would dwarf the rest",
            )
            .changed();
        if changed {
            commands.push(ViewCommand::SetOrbit(Orbit { clip, ..orbit }));
        }
    });
}
