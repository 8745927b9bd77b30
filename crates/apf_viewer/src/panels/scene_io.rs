//! Presets (one click each) and scene I/O: export and import JSON, paste, share links, and the
//! figure (SVG, PNG) and path (CSV) exports.

use apf_core::presets::PRESETS;

use crate::app::{App, Command};
use crate::export::FigureFormat;

/// One button per preset of `apf presets`.
pub(super) fn presets(ui: &mut egui::Ui, commands: &mut Vec<Command>) {
    ui.horizontal_wrapped(|ui| {
        for preset in PRESETS {
            let label = preset.name.trim_start_matches("paper-");
            if ui.button(label).on_hover_text(preset.description).clicked()
                && let Ok(scene) = preset.scene()
            {
                commands.push(Command::Load(Box::new(scene)));
            }
        }
    });
}

/// Export, import, paste and share.
pub(super) fn io(ui: &mut egui::Ui, app: &mut App, commands: &mut Vec<Command>) {
    ui.horizontal_wrapped(|ui| {
        let export = if cfg!(target_arch = "wasm32") {
            "⬇ Export JSON"
        } else {
            "⬇ Export to apf-scene.json"
        };
        if ui.button(export).clicked() {
            commands.push(Command::Export);
        }
        if ui.button("⬆ Import JSON").clicked() {
            commands.push(Command::Import);
        }
        if ui.button("📋 Paste JSON").clicked() {
            commands.push(Command::TogglePaste);
        }
        if ui.button("🔗 Copy share link").clicked() {
            commands.push(Command::CopyShareLink);
        }
    });
    ui.horizontal_wrapped(|ui| {
        let svg = ui.button("⬇ Figure SVG").on_hover_text(
            "The figure of `apf render`: axes in metres, colorbar, legend; the visible layers",
        );
        crate::anchors::record(ui, "export_svg", &svg);
        if svg.clicked() {
            commands.push(Command::ExportFigure(FigureFormat::Svg));
        }
        let png = ui.button("⬇ Figure PNG");
        crate::anchors::record(ui, "export_png", &png);
        if png.clicked() {
            commands.push(Command::ExportFigure(FigureFormat::Png));
        }
        if ui
            .button("⬇ Path CSV")
            .on_hover_text("t, x, y, θ, v, ω of the shown run, one row per control tick")
            .clicked()
        {
            commands.push(Command::ExportPathCsv);
        }
    });
    ui.horizontal(|ui| {
        let name = ui.label("figure size");
        let [width, height] = &mut app.state.export_size;
        ui.add(egui::DragValue::new(width).range(200..=4000).suffix(" px"))
            .labelled_by(name.id);
        ui.label("×");
        ui.add(egui::DragValue::new(height).range(200..=4000).suffix(" px"));
    });
    if let Some(link) = &app.share_link {
        let mut shown = link.clone();
        ui.add(egui::TextEdit::singleline(&mut shown).desired_width(f32::INFINITY))
            .on_hover_text("Copied to the clipboard");
    }
}
