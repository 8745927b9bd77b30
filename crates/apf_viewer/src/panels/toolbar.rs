//! The toolbar above the canvas: fit, add and delete, undo and redo, the section tool, the
//! layers menu (from the layer table), the heatmap scaling and the isolines.

use apf_core::analysis::{HeatScaling, LevelSpacing};
use apf_core::edit::ObstacleKind;

use super::Panel;
use crate::canvas::Tool;
use crate::canvas::layers::LAYERS;
use crate::command::{CommandQueue, DocumentCommand, UiCommand, ViewCommand};
use crate::context::ViewerContext;
use crate::document::DocumentEdit;
use crate::math_text::widget_text;
use crate::settings::{MAX_ISOLINES, Renderer, ViewMode};
use crate::shortcuts;

/// The toolbar.
pub struct Toolbar {
    /// Whether the screen is narrow: the panel is then a bottom sheet, opened from here.
    pub narrow: bool,
}

impl Panel for Toolbar {
    fn title(&self) -> &'static str {
        "Toolbar"
    }

    fn collapsible(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        ui.horizontal_wrapped(|ui| {
            // Buttons a little closer than egui's 8 points: at 1280 points the row is full, and
            // a longer label ("Heatmap: clamped", "Isolines: 100") wrapped it, moving the canvas.
            ui.spacing_mut().item_spacing.x = 5.0;
            ui.strong("APF Lab");
            if self.narrow {
                let open = ctx.session.sheet_open;
                let label = if open { "✖ Panel" } else { "☰ Panel" };
                let toggle = ui
                    .selectable_label(open, label)
                    .on_hover_text("The α_a slider, Table 1, the simulation and the rest");
                crate::anchors::record(ui, "sheet_toggle", &toggle);
                if toggle.clicked() {
                    commands.push(UiCommand::ToggleSheet);
                }
            }
            let help = ui
                .selectable_label(ctx.session.help_open, "? Help")
                .on_hover_text(shortcuts::hint(
                    ui.ctx(),
                    "What the picture shows, the gestures and the shortcuts",
                    shortcuts::HELP,
                ));
            crate::anchors::record(ui, "help_button", &help);
            if help.clicked() {
                commands.push(UiCommand::ToggleHelp);
            }
            ui.separator();
            view_and_history_buttons(ui, ctx, commands, self.narrow);
            if self.narrow {
                // On a phone the rest is one menu, so the toolbar stays one row and the canvas
                // keeps the screen.
                ui.menu_button("⋯ More", |ui| {
                    scene_buttons(ui, ctx, commands);
                    ui.separator();
                    section_tool(ui, ctx, commands);
                    display_settings(ui, ctx, commands);
                });
            } else {
                ui.separator();
                scene_buttons(ui, ctx, commands);
                ui.separator();
                section_tool(ui, ctx, commands);
                display_settings(ui, ctx, commands);
            }
        });
    }
}

/// The draw-a-section tool.
fn section_tool(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
    let drawing = ctx.session.tool == Tool::Section;
    if ui
        .selectable_label(drawing, "📏 Section")
        .on_hover_text(
            "Drag on the canvas to draw a cross-section line (or Shift+drag); U_t along it is in Plots",
        )
        .clicked()
    {
        let tool = if drawing { Tool::Move } else { Tool::Section };
        commands.push(ViewCommand::SetTool(tool));
    }
}

/// Fit, undo and redo: on every screen.
fn view_and_history_buttons(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    commands: &mut CommandQueue,
    narrow: bool,
) {
    // On a phone the icons alone (their tooltips and the help say what they do).
    let label = |icon: &'static str, word: &'static str| {
        if narrow {
            icon.to_owned()
        } else {
            format!("{icon} {word}")
        }
    };
    if ui
        .button(label("⛶", "Fit"))
        .on_hover_text(shortcuts::hint(
            ui.ctx(),
            "Fit the view to the scene",
            shortcuts::FIT,
        ))
        .clicked()
    {
        commands.push(ViewCommand::Fit);
    }
    let history = ctx.document.history();
    if ui
        .add_enabled(history.can_undo(), egui::Button::new(label("⟲", "Undo")))
        .on_hover_text(shortcuts::hint(ui.ctx(), "Undo", shortcuts::UNDO))
        .clicked()
    {
        commands.push(DocumentCommand::Undo);
    }
    if ui
        .add_enabled(history.can_redo(), egui::Button::new(label("⟳", "Redo")))
        .on_hover_text(shortcuts::hint(ui.ctx(), "Redo", shortcuts::REDO))
        .clicked()
    {
        commands.push(DocumentCommand::Redo);
    }
}

/// Reset to the paper's scene, add an obstacle (a disc, a wall, a polygon) or an attractor, delete
/// the selection.
fn scene_buttons(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
    let reset = ui.button("↺ Paper scene").on_hover_text(
        "Reset to the paper's scene (test 1), fitted to the view; Undo brings this one back",
    );
    crate::anchors::record(ui, "reset_scene", &reset);
    if reset.clicked() {
        commands.push(DocumentCommand::Load(Box::new(
            apf_core::Scene::paper_default(),
        )));
    }
    // Near the view's centre, where nothing is in the way (the context menu adds exactly where
    // it was opened).
    let at = |kind: ObstacleKind| {
        ctx.transform.map_or(ctx.view_center(), |t| {
            t.resolved(apf_core::edit::free_spot(
                ctx.scene(),
                ctx.view_center(),
                kind.reach(ctx.scene()),
            ))
        })
    };
    if ui
        .button("+ Obstacle")
        .on_hover_text(
            "Add a disc obstacle near the view centre, clear of the others (or right-click the canvas)",
        )
        .clicked()
    {
        commands.push(DocumentCommand::edit(DocumentEdit::AddObstacle(
            at(ObstacleKind::Disc),
            ObstacleKind::Disc,
        )));
    }
    ui.menu_button("+ Shape", |ui| {
        for (label, hint, kind) in [
            (
                "Wall",
                "A wall 1 m long near the view centre, clear of the others; drag its ends to place it",
                ObstacleKind::Wall,
            ),
            (
                "Polygon",
                "A square near the view centre, clear of the others; drag its vertices, right-click an edge to add one",
                ObstacleKind::Polygon,
            ),
        ] {
            if ui.button(label).on_hover_text(hint).clicked() {
                commands.push(DocumentCommand::edit(DocumentEdit::AddObstacle(at(kind), kind)));
                ui.close();
            }
        }
    })
    .response
    .on_hover_text("Add a wall or a polygon obstacle (or right-click the canvas)");
    if ui
        .button("+ Attractor")
        .on_hover_text("Add a local attractor at the view centre (or right-click the canvas)")
        .clicked()
    {
        commands.push(DocumentCommand::edit(DocumentEdit::AddAttractor(
            ctx.view_center(),
        )));
    }
    let selection = ctx.session.selection;
    if ui
        .add_enabled(selection.is_some(), egui::Button::new("🗑 Delete"))
        .on_hover_text(shortcuts::hint(
            ui.ctx(),
            "Delete the selected obstacle or attractor",
            shortcuts::DELETE,
        ))
        .clicked()
        && let Some(selection) = selection
    {
        commands.push(DocumentCommand::edit(DocumentEdit::Remove(
            selection.element(),
        )));
    }
}

/// The plane, the surface of U_t, or both side by side.
fn view_mode(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
    for (mode, label, hint) in [
        (
            ViewMode::Plane,
            "2D",
            "The plane: heatmap, isolines, streamlines, the run",
        ),
        (
            ViewMode::Surface,
            "3D",
            "The surface of U_t (drag to orbit, wheel to zoom)",
        ),
        (
            ViewMode::Split,
            "2D | 3D",
            "The plane and the surface side by side",
        ),
    ] {
        if ui
            .selectable_label(ctx.settings.view_mode == mode, label)
            .on_hover_text(hint)
            .clicked()
        {
            commands.push(ViewCommand::SetViewMode(mode));
        }
    }
}

/// A menu (a submenu inside another) that stays open while its checkboxes are ticked: a
/// click outside it closes it, a click inside does not (egui's menus close on any click).
fn lasting_menu(ui: &mut egui::Ui, label: &str, add_contents: impl FnOnce(&mut egui::Ui)) {
    use egui::containers::menu::{MenuButton, MenuConfig, SubMenuButton, is_in_menu};
    let config = MenuConfig::new().close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
    if is_in_menu(ui) {
        SubMenuButton::new(label)
            .config(config)
            .ui(ui, add_contents);
    } else {
        MenuButton::new(label).config(config).ui(ui, add_contents);
    }
}

/// The layers, the heatmap's scaling and the isolines, each a menu (so that they also fit in
/// the phone's "More" menu).
fn display_settings(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
    view_mode(ui, ctx, commands);
    let mut settings = ctx.settings.clone();
    lasting_menu(ui, "Layers", |ui| {
        let font = egui::TextStyle::Button.resolve(ui.style());
        for layer in LAYERS {
            let mut shown = settings.layers.is_shown(layer.id);
            if ui
                .checkbox(&mut shown, widget_text(layer.label, &font))
                .changed()
            {
                settings.layers = settings.layers.clone().with(layer.id, shown);
            }
        }
    });
    let scaling = match settings.heat_scale {
        HeatScaling::Clamped => "clamped",
        HeatScaling::Log => "log",
    };
    ui.menu_button(format!("Heatmap: {scaling}"), |ui| {
        ui.radio_value(
            &mut settings.heat_scale,
            HeatScaling::Log,
            "Logarithmic (the default)",
        );
        ui.radio_value(
            &mut settings.heat_scale,
            HeatScaling::Clamped,
            "Clamped (85th percentile)",
        );
        ui.separator();
        ui.label("Drawn by");
        ui.add_enabled_ui(ctx.session.gpu_field, |ui| {
            ui.radio_value(
                &mut settings.renderer,
                Renderer::Gpu,
                "the GPU, per pixel (with the isolines)",
            )
            .on_disabled_hover_text("No wgpu device runs the field pass here");
        });
        ui.radio_value(
            &mut settings.renderer,
            Renderer::Cpu,
            "the CPU, from a sampled grid (as the export)",
        );
    });
    ui.menu_button(format!("Isolines: {}", settings.isoline_count), |ui| {
        let name = ui.label("Number");
        ui.add(egui::DragValue::new(&mut settings.isoline_count).range(0..=MAX_ISOLINES))
            .labelled_by(name.id)
            .on_hover_text("The number of isolines");
        ui.separator();
        for (spacing, label) in [
            (
                LevelSpacing::Quantile,
                "Quantile: equal areas, detail where it matters",
            ),
            (LevelSpacing::Log, "Log: dense near the minimum"),
            (LevelSpacing::Linear, "Linear"),
        ] {
            ui.radio_value(&mut settings.level_spacing, spacing, label);
        }
    });
    if settings != *ctx.settings {
        commands.push(settings);
    }
}
