//! The top of the side panel: each attractor's α_a with α/α̃, its slider, and whether U_t has a
//! spurious minimum (with the interaction flag of several attractors).

use apf_core::analysis::{AnalysisReport, AttractorReport};
use egui::{Color32, RichText};

use super::status_bar::ERROR;
use super::{Panel, alpha_slider};
use crate::command::{CommandQueue, DocumentCommand};
use crate::context::ViewerContext;
use crate::document::DocumentEdit;
use crate::history::EditGroup;
use crate::lesson::Highlight;

const GOOD: Color32 = Color32::from_rgb(120, 220, 120);

/// The α_a section.
pub struct AlphaSection;

/// The sentence for a spurious minimum that the single-attractor bound does not explain
/// ([`AnalysisReport::attractor_interaction`]).
pub fn interaction_message(report: &AnalysisReport) -> Option<String> {
    report.attractor_interaction.then(|| {
        format!(
            "⚠ The bound is derived for one attractor; a spurious minimum exists here. Every attractor is below its own α˜, so the minimum comes from their interaction (found by the critical-point search; {} spurious).",
            report.spurious_minima
        )
    })
}

impl Panel for AlphaSection {
    fn title(&self) -> &'static str {
        "Local attractor intensity"
    }

    fn collapsible(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        let Some(outputs) = ctx.outputs() else {
            return;
        };
        let reports = &outputs.report.attractors;
        if reports.is_empty() {
            ui.label("The scene has no local attractor. Add one with “+ Attractor” or a right-click on the canvas.");
            return;
        }
        if reports.len() > 1 {
            let mut settings = ctx.settings.clone();
            egui::ComboBox::from_label("plots and x' axis for")
                .selected_text(format!("a{}", settings.slider_attractor))
                .show_ui(ui, |ui| {
                    for i in 0..reports.len() {
                        ui.selectable_value(&mut settings.slider_attractor, i, format!("a{i}"));
                    }
                });
            if settings != *ctx.settings {
                commands.push(settings);
            }
        }
        let highlighted = ctx.settings.lesson.highlight() == Some(Highlight::AlphaBand);
        let stroke = if highlighted {
            egui::Stroke::new(3.0, crate::canvas::LESSON_HALO)
        } else {
            egui::Stroke::NONE
        };
        egui::Frame::new()
            .stroke(stroke)
            .inner_margin(4)
            .show(ui, |ui| {
                for (index, report) in reports.iter().enumerate() {
                    attractor_row(ui, ctx, report, index, commands);
                }
            });
        let spurious = outputs.report.spurious_minima;
        if spurious == 0 {
            ui.colored_label(GOOD, "No spurious minimum in U_t.");
        } else {
            ui.colored_label(
                ERROR,
                format!("{spurious} spurious local minimum(s) in U_t."),
            );
            if let Some(message) = interaction_message(&outputs.report) {
                ui.colored_label(ERROR, message);
            }
        }
    }
}

/// One attractor's line (α_a, α/α̃) and its slider with its own α̃ mark and band.
fn attractor_row(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    report: &AttractorReport,
    index: usize,
    commands: &mut CommandQueue,
) {
    ui.horizontal(|ui| {
        let name = if index == 0 && ctx.scene().attractors.len() == 1 {
            "α_a  (5)".to_owned()
        } else {
            format!("a{index}: α_a  (5)")
        };
        ui.label(RichText::new(name).strong())
            .on_hover_text("The depth α_a of the local attractor's negative Gaussian, eq. (5)");
        ui.monospace(format!("= {:.5}", report.alpha));
        match report.alpha_ratio {
            Some(ratio) => {
                let color = if ratio < 1.0 { GOOD } else { ERROR };
                ui.colored_label(color, format!("α/α˜ = {ratio:.3}"));
            }
            None => {
                ui.weak("α/α˜: no bound");
            }
        }
    });
    let onset = alpha_slider::OnsetMark {
        view: ctx.derived.onset_view(index),
        progress: ctx
            .derived
            .onset
            .as_ref()
            .and_then(|job| job.progress(index)),
    };
    if let Some((alpha, id)) = alpha_slider::ui(ui, report, index, onset) {
        commands.push(DocumentCommand::Edit {
            edit: DocumentEdit::SetAlpha(index, alpha),
            group: Some(EditGroup(id.value())),
        });
    }
    if report.alpha_tilde.is_none() {
        ui.colored_label(
            Color32::from_rgb(255, 170, 90),
            super::widgets::notation(&format!(
                "No bound α̃: {}",
                apf_core::bounds::condition_18_failure(report.x_prime, report.gamma)
            )),
        );
    }
}
