//! The help window: what the picture shows (opened by itself on the first visit), how to work
//! the canvas, the keyboard shortcuts (from the shortcut table) and which graphics backend draws.

use super::Panel;
use crate::command::{CommandQueue, UiCommand};
use crate::context::ViewerContext;
use crate::shortcuts::SHORTCUTS;

/// The help window; drawn only while open.
pub struct HelpWindow;

/// What the picture shows, one paragraph a line.
const INTRO: &[&str] = &[
    "The colours are the artificial potential U_t = U_d + ΣU_o + ΣU_a of the paper: dark is low, \
     bright is high, and the thin lines are its isolines. The colour bar gives the values.",
    "The robot starts at x_s and follows the slope down, −∇U_t (the faint streamlines), to the \
     goal x_d at the bottom of the bowl U_d.",
    "Each obstacle x_o is a Gaussian hill U_o that pushes the robot away; each local attractor \
     x_a is a Gaussian dip U_a that pulls it, so that it passes the obstacle on the attractor's \
     side.",
    "An attractor that is too strong makes a spurious local minimum where the robot stops. The \
     paper's bound α̃ says how strong is safe: move the α_a slider past its mark and watch the \
     minimum and the saddle appear.",
    "The legend in the canvas corner names every symbol on screen. The Lesson section walks \
     through the paper step by step.",
];

/// The canvas gestures, as (gesture, effect).
const GESTURES: &[(&str, &str)] = &[
    (
        "Drag a marker",
        "move the start, the goal, an obstacle or an attractor",
    ),
    ("Drag empty canvas", "pan (with a finger too)"),
    ("Wheel, or pinch", "zoom about the pointer"),
    ("Two-finger drag", "pan on a touch screen"),
    (
        "Right-click (long press)",
        "add an obstacle or an attractor there",
    ),
    ("Shift+drag", "draw a cross-section line (see Plots)"),
    (
        "Hover",
        "x, U_t and |∇U_t| in the status bar; names in tooltips",
    ),
];

/// The 3D view's gestures, as (gesture, effect).
const SURFACE_GESTURES: &[(&str, &str)] = &[
    ("Drag", "orbit the camera about the region"),
    ("Wheel, or pinch", "zoom"),
    ("Right or Shift+drag, two fingers", "pan along the ground"),
    ("Double-click, or ⟲ Camera", "back to the first view"),
    (
        "clip at",
        "cut the surface at that multiple of the colour scale's top (the peaks of the \
         obstacles would dwarf the rest)",
    ),
];

impl Panel for HelpWindow {
    fn title(&self) -> &'static str {
        "Help"
    }

    fn collapsible(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        if !ctx.session.help_open {
            return;
        }
        let first_visit = !ctx.settings.intro_seen;
        let mut open = true;
        let screen = ui.ctx().content_rect();
        // Over the canvas, so that it leaves the side panel whole (centred on the screen it hid
        // the panel's left edge); the whole screen until the canvas is laid out.
        let over = ctx.transform.map_or(screen, |t| t.rect);
        let width = (over.width() - 24.0).clamp(200.0, 560.0);
        let window = egui::Window::new(if first_visit {
            "Welcome to APF Lab"
        } else {
            "Help"
        })
        .open(&mut open)
        .collapsible(false)
        // Sized by its content (the scrolled text is capped below), so the button always shows.
        .resizable(false)
        // On a phone it must fit the screen: a fixed width, and the text wraps inside it.
        .default_width(width)
        .min_width(width)
        .max_width(width)
        .anchor(egui::Align2::CENTER_CENTER, over.center() - screen.center());
        let shown = window.show(ui.ctx(), |ui| {
            // The close button stays in view below the scrolled text, even on a phone.
            egui::ScrollArea::vertical()
                // Room for the toolbar, the status bar, the title and the button.
                .max_height((screen.height() - 280.0).max(120.0))
                .show(ui, |ui| body(ui, ctx));
            ui.separator();
            let close = ui.button(if first_visit { "Got it" } else { "Close" });
            crate::anchors::record(ui, "help_close", &close);
            if close.clicked() {
                commands.push(UiCommand::CloseHelp);
            }
        });
        if let Some(shown) = shown {
            super::widgets::repaint_until_settled(ui.ctx(), "help_window", shown.response.rect);
        }
        if !open {
            commands.push(UiCommand::CloseHelp);
        }
    }
}

/// A table of (gesture, effect), the effect as math text (`U_t`).
fn gestures(ui: &mut egui::Ui, id: &str, rows: &[(&str, &str)]) {
    egui::Grid::new(id)
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            for (gesture, effect) in rows {
                ui.strong(*gesture);
                ui.add(crate::math_text::MathLabel::new(effect));
                ui.end_row();
            }
        });
}

fn body(ui: &mut egui::Ui, ctx: &ViewerContext<'_>) {
    ui.heading("What am I looking at?");
    for paragraph in INTRO {
        ui.add(crate::math_text::MathLabel::new(paragraph));
    }
    ui.add_space(6.0);
    ui.heading("The canvas");
    gestures(ui, "help_gestures", GESTURES);
    ui.add_space(6.0);
    ui.heading("The 3D view (3D, 2D | 3D)");
    gestures(ui, "help_surface_gestures", SURFACE_GESTURES);
    ui.add_space(6.0);
    ui.heading("Keyboard shortcuts");
    egui::Grid::new("help_shortcuts")
        .num_columns(2)
        .striped(true)
        .show(ui, |ui| {
            for shortcut in SHORTCUTS {
                let keys: Vec<String> = shortcut
                    .keys
                    .iter()
                    .map(|keys| crate::shortcuts::key_text(ui.ctx(), keys))
                    .collect();
                ui.monospace(keys.join(" or "));
                ui.add(egui::Label::new(shortcut.description).wrap());
                ui.end_row();
            }
        });
    ui.add_space(6.0);
    ui.heading("About");
    ui.label(format!(
        "APF Lab {}: the artificial potential field with local attractors.",
        env!("CARGO_PKG_VERSION")
    ));
    ui.label(match &ctx.session.graphics {
        Some(graphics) => format!("Drawn with {graphics}."),
        None => "The graphics backend is not known yet.".to_owned(),
    });
    if cfg!(target_arch = "wasm32") {
        ui.weak("Add ?webgpu to the address to draw with WebGPU instead of WebGL2.");
    }
}
