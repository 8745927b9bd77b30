//! The Table 1 checklist: the paper's 11 design steps from `report.table1`, each with ✓ or ✗, its
//! numbers and its sentence.

use apf_core::analysis::StepStatus;
use egui::{Color32, RichText};

use super::notation;
use crate::app::App;

/// Shows the checklist.
pub(super) fn ui(ui: &mut egui::Ui, app: &App) {
    let Some(outputs) = app.cache.scene.as_ref() else {
        return;
    };
    for step in &outputs.report.table1 {
        let (mark, color) = match step.status {
            StepStatus::Pass => ("✔", Color32::from_rgb(110, 220, 110)),
            StepStatus::Done => ("✔", Color32::from_rgb(150, 170, 190)),
            StepStatus::Fail => ("✖", Color32::from_rgb(255, 100, 90)),
            StepStatus::NotApplicable => ("–", Color32::GRAY),
        };
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(mark).color(color).strong());
            ui.label(RichText::new(notation(&format!("{}. {}", step.step, step.action))).strong());
            if !step.equations.is_empty() {
                ui.weak(step.equations);
            }
        });
        if !step.values.is_empty() {
            let values: Vec<String> = step
                .values
                .iter()
                .map(|v| match v.value {
                    Some(x) => format!("{} = {x:.4}", v.name),
                    None => format!("{} = none", v.name),
                })
                .collect();
            ui.label(
                RichText::new(notation(&values.join("   ")))
                    .small()
                    .monospace(),
            );
        }
        let note = RichText::new(notation(&step.note)).small();
        ui.label(if step.status == StepStatus::Fail {
            note.color(color)
        } else {
            note.weak()
        });
        ui.add_space(3.0);
    }
}
