//! Scene I/O: export and import JSON, paste, share links, and the figure (SVG, PNG) and path
//! (CSV) exports with the figure's size.

use super::Panel;
use crate::command::{CommandQueue, IoCommand, UiCommand};
use crate::context::ViewerContext;
use crate::export::FigureFormat;
use crate::settings::EXPORT_SIDE;

/// The scene file and sharing section.
pub struct SceneIoPanel;

impl Panel for SceneIoPanel {
    fn title(&self) -> &'static str {
        "Scene file and sharing"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        ui.horizontal_wrapped(|ui| {
            let export = if cfg!(target_arch = "wasm32") {
                "⬇ Export JSON"
            } else {
                "⬇ Export to apf-scene.json"
            };
            if ui.button(export).clicked() {
                commands.push(IoCommand::ExportScene);
            }
            if ui.button("⬆ Import JSON").clicked() {
                commands.push(IoCommand::Import);
            }
            if ui.button("📋 Paste JSON").clicked() {
                commands.push(UiCommand::TogglePaste);
            }
            let share = ui
                .button("🔗 Copy share link")
                .on_hover_text("A link that opens this scene, copied to the clipboard");
            crate::anchors::record(ui, "share_link", &share);
            if share.clicked() {
                commands.push(IoCommand::CopyShareLink);
            }
        });
        ui.horizontal_wrapped(|ui| {
            let about = "The figure of `apf render`: axes in metres, colorbar, legend; the visible \
                         layers. In the 3D view, the surface of `apf render --view 3d` from its \
                         azimuth and elevation and at its clip height (the whole region, \
                         whatever the zoom)";
            let svg = ui.button("⬇ Figure SVG").on_hover_text(about);
            crate::anchors::record(ui, "export_svg", &svg);
            if svg.clicked() {
                commands.push(IoCommand::ExportFigure(FigureFormat::Svg));
            }
            let png = ui.button("⬇ Figure PNG").on_hover_text(about);
            crate::anchors::record(ui, "export_png", &png);
            if png.clicked() {
                commands.push(IoCommand::ExportFigure(FigureFormat::Png));
            }
            if ui
                .button("⬇ Path CSV")
                .on_hover_text("t, x, y, θ, v, ω of the shown run, one row per control tick")
                .clicked()
            {
                commands.push(IoCommand::ExportPathCsv);
            }
        });
        let mut settings = ctx.settings.clone();
        ui.horizontal(|ui| {
            let name = ui.label("figure size");
            let [width, height] = &mut settings.export_size;
            ui.add(egui::DragValue::new(width).range(EXPORT_SIDE).suffix(" px"))
                .labelled_by(name.id);
            ui.label("×");
            ui.add(
                egui::DragValue::new(height)
                    .range(EXPORT_SIDE)
                    .suffix(" px"),
            );
        });
        if settings != *ctx.settings {
            commands.push(settings);
        }
        if let Some(link) = &ctx.session.share_link {
            let mut shown = link.clone();
            ui.add(egui::TextEdit::singleline(&mut shown).desired_width(f32::INFINITY))
                .on_hover_text("The link copied to the clipboard; select it to copy it again");
        }
    }
}
