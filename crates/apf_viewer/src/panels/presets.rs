//! One button per preset of `apf presets`, by its short name (which `apf preset` also takes).

use apf_core::presets::PRESETS;

use super::Panel;
use crate::command::{CommandQueue, DocumentCommand, UiCommand};
use crate::context::ViewerContext;

/// The presets section.
pub struct PresetsPanel;

impl Panel for PresetsPanel {
    fn title(&self) -> &'static str {
        "Presets"
    }

    fn ui(&mut self, ui: &mut egui::Ui, _ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        ui.horizontal_wrapped(|ui| {
            for preset in PRESETS {
                let label = preset.short_name();
                let about = if label == preset.name {
                    format!("{label}: {}", preset.description)
                } else {
                    format!("{label} ({}): {}", preset.name, preset.description)
                };
                if ui
                    .button(label)
                    .on_hover_text(crate::math_text::body_text(ui, &about))
                    .clicked()
                    && let Ok(scene) = preset.scene()
                {
                    commands.push(DocumentCommand::Load(Box::new(scene)));
                    // What it is, also where a touch screen shows it (it has no hover).
                    commands.push(UiCommand::ShowNotice(format!("Preset {about}")));
                }
            }
        });
    }
}
