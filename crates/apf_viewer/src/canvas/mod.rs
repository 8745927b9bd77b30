//! The canvas: the world view with its layers. [`interaction`] turns the mouse into commands,
//! [`layers`] paints what the derived data holds, every symbol through [`style`] (the adapter
//! to `apf_figure`'s style table); neither changes any state but the canvas's own memory (the
//! drag under way, the heatmap texture).

mod colormap;
pub mod gpu_field;
pub mod interaction;
pub mod layers;
mod overlays;
pub mod style;
mod surface_marks;
mod surface_occlusion;
mod surface_view;
mod transform;

pub use colormap::{family as family_color, viridis};
pub use overlays::HALO as LESSON_HALO;
pub use surface_marks::{DrawnSymbols, drawn_last_frame as surface_drawn_last_frame};
pub use transform::ViewTransform;

use apf_core::DVec2;
use egui::{Color32, Sense, vec2};

use crate::command::{CommandQueue, ViewCommand};
use crate::context::ViewerContext;
use crate::settings::{View, ViewMode};
use interaction::Drag;
use layers::{HeatTexture, Painting};

/// What a drag on empty canvas does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Tool {
    /// Drag markers; drag empty space to pan (Shift+drag draws a cross-section).
    #[default]
    Move,
    /// Every drag draws the free cross-section line.
    Section,
}

/// The length of the start-heading arrow, in screen points.
pub const HEADING_ARROW: f32 = 42.0;

/// The canvas's own memory between frames (never persisted).
#[derive(Default)]
pub struct CanvasMemory {
    /// The drag under way.
    pub drag: Option<Drag>,
    /// Where the context menu was opened, in world metres.
    pub menu_at: Option<DVec2>,
    /// The element under the pointer where the context menu was opened.
    pub menu_on: Option<apf_core::edit::Element>,
    heat: Option<HeatTexture>,
    meshes: layers::MeshCaches,
}

impl CanvasMemory {
    /// The cached meshes of the streamlines and the paths (tessellated once per change of their
    /// data, the view or the background, not once per frame).
    pub fn meshes(&self) -> &layers::MeshCaches {
        &self.meshes
    }
}

/// What the canvas reports back to the app after a frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CanvasOutput {
    /// The transform it painted with.
    pub transform: ViewTransform,
    /// The cursor's world position, when over the canvas.
    pub hover_world: Option<DVec2>,
    /// Whether a drag on the canvas is under way.
    pub dragging: bool,
    /// The view mode it was drawn in.
    pub mode: ViewMode,
}

/// The transform for `view` in `rect`, fitting the scene when the view asks for it (the fit is
/// then queued as a view command).
fn transform_for(
    ctx: &ViewerContext<'_>,
    rect: egui::Rect,
    commands: &mut CommandQueue,
) -> ViewTransform {
    let view = ctx.settings.view;
    if !view.needs_fit() {
        return ViewTransform {
            rect,
            center: view.center,
            scale: rescaled_for_mode(ctx, view, rect, commands),
        };
    }
    let region = ctx
        .outputs()
        .map_or_else(|| ctx.scene().default_region(), |s| s.report.region);
    let fit = ViewTransform::fit(rect, region);
    commands.push(ViewCommand::SetView(View {
        center: fit.center,
        scale: fit.scale,
    }));
    fit
}

/// The scale of `view` in the plane's `rect` of this frame: when the view mode changed and with
/// it the plane's width (the split view halves it), scaled by the widths' ratio so that the
/// same extent stays in view, and queued; otherwise the view's own.
fn rescaled_for_mode(
    ctx: &ViewerContext<'_>,
    view: View,
    rect: egui::Rect,
    commands: &mut CommandQueue,
) -> f64 {
    match (ctx.transform, ctx.canvas_mode) {
        (Some(last), Some(mode))
            if mode != ctx.settings.view_mode
                && last.rect.width() > 1.0
                && (last.rect.width() - rect.width()).abs() > 1.0 =>
        {
            let scale = view.scale * f64::from(rect.width() / last.rect.width());
            commands.push(ViewCommand::SetView(View { scale, ..view }));
            scale
        }
        _ => view.scale,
    }
}

/// Draws the canvas in the whole of `ui`, as the view mode says (the plane, the surface, or the
/// plane on the left and the surface on the right, or the plane above the surface on a canvas
/// taller than wide, a phone held upright), and turns its input into commands.
pub fn ui(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    memory: &mut CanvasMemory,
    commands: &mut CommandQueue,
) -> CanvasOutput {
    let rect = ui.max_rect();
    match ctx.settings.view_mode {
        ViewMode::Plane => plane(ui, rect, ctx, memory, commands),
        ViewMode::Surface => {
            let hover_world = surface_view::ui(ui, rect, ctx, commands);
            // The plane's transform still sets the visible region (the isoline levels).
            CanvasOutput {
                transform: transform_for(ctx, rect, commands),
                hover_world,
                dragging: false,
                mode: ViewMode::Surface,
            }
        }
        ViewMode::Split => {
            // Two halves of 195 points side by side on a phone crowded their marks together
            // (the phone's canvas above its panel is still a little taller than wide).
            let ((first, second), gap) = if rect.height() > rect.width() {
                (rect.split_top_bottom_at_fraction(0.5), vec2(0.0, 1.0))
            } else {
                (rect.split_left_right_at_fraction(0.5), vec2(1.0, 0.0))
            };
            let output = plane(ui, first.shrink2(gap), ctx, memory, commands);
            let on_surface = surface_view::ui(ui, second.shrink2(gap), ctx, commands);
            CanvasOutput {
                hover_world: output.hover_world.or(on_surface),
                mode: ViewMode::Split,
                ..output
            }
        }
    }
}

/// The 2D canvas in `rect`.
fn plane(
    ui: &mut egui::Ui,
    rect: egui::Rect,
    ctx: &ViewerContext<'_>,
    memory: &mut CanvasMemory,
    commands: &mut CommandQueue,
) -> CanvasOutput {
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "field canvas"));
    let t = transform_for(ctx, rect, commands);
    let t = interaction::handle(ui, &response, ctx, memory, t, commands);

    let painter = ui.painter_at(rect);
    // Without the heatmap the scene lies on white, as in a figure: the style table's colours
    // are chosen for viridis and for white.
    let background = if layers::heatmap_shown(ctx) {
        Color32::from_gray(20)
    } else {
        Color32::WHITE
    };
    // The GPU heatmap covers the canvas: a fill under it would cost a full canvas of pixels
    // through egui's shader for nothing (a software rasteriser pays each one).
    let covered = ctx.gpu_field() && layers::heatmap_shown(ctx);
    if !covered {
        painter.rect_filled(rect, 0.0, background);
    }
    let hovered = response
        .hover_pos()
        .filter(|_| memory.drag.is_none())
        .and_then(|p| interaction::hit(ctx, &t, p));
    if let Some(outputs) = ctx.outputs() {
        layers::paint_all(&mut Painting {
            painter: &painter,
            t: &t,
            ctx,
            outputs,
            response: &response,
            heat: &mut memory.heat,
            meshes: &mut memory.meshes,
            hovered,
            tooltips: &mut Vec::new(),
        });
    }
    overlays::section_line(&painter, ctx, &t);
    let sweep_legend = overlays::sweep_legend(&painter, ctx, &t);
    overlays::lesson_halo(&painter, ctx, &t, sweep_legend);
    // The split view's pointer, while it is on the surface's half (last frame's reading).
    if ctx.settings.view_mode == ViewMode::Split
        && !response.hovered()
        && let Some(p) = ctx.hover_world
        && t.rect.contains(t.to_screen(p))
    {
        overlays::linked_pointer(&painter, t.to_screen(p));
    }
    interaction::context_menu(&response, ctx, memory, &t, commands);
    legend_button(ui, ctx, rect, commands);
    CanvasOutput {
        transform: t,
        hover_world: response.hover_pos().map(|p| t.to_world(p)),
        dragging: memory.drag.is_some(),
        mode: ViewMode::Plane,
    }
}

/// On a compact (phone) canvas the legend folds behind a button in the top-right corner; a tap
/// unfolds it below the button, another folds it again.
fn legend_button(
    ui: &egui::Ui,
    ctx: &ViewerContext<'_>,
    rect: egui::Rect,
    commands: &mut CommandQueue,
) {
    if rect.width() >= layers::legend::COMPACT_WIDTH || !ctx.settings.layers.is_shown("legend") {
        return;
    }
    let open = ctx.session.legend_open;
    let label = if open { "✖ Legend" } else { "☰ Legend" };
    egui::Area::new(egui::Id::NULL.with("legend_button"))
        .order(egui::Order::Foreground)
        .pivot(egui::Align2::RIGHT_TOP)
        .fixed_pos(rect.right_top() + vec2(-6.0, 6.0))
        .show(ui.ctx(), |ui| {
            // On one line: pinned by its right edge, the area would wrap a new label to the
            // few points left of it ("✖" above "Legend").
            let button = ui
                .add(egui::Button::new(label).wrap_mode(egui::TextWrapMode::Extend))
                .on_hover_text("The names of the symbols on the canvas");
            crate::anchors::record(ui, "legend_button", &button);
            if button.clicked() {
                commands.push(crate::command::UiCommand::ToggleLegend);
            }
        });
}
