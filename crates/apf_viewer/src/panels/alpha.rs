//! The top of the side panel: each attractor's α_a with α/α̃, its slider, and whether U_t has a
//! spurious minimum (with the interaction flag of several attractors).

use apf_core::analysis::{AnalysisReport, AttractorReport};
use apf_core::edit::AlphaHold;

use super::widgets::verdict_color;
use super::{Panel, alpha_slider};
use crate::command::{CommandQueue, DocumentCommand};
use crate::context::ViewerContext;
use crate::document::DocumentEdit;
use crate::history::EditGroup;
use crate::lesson::Highlight;
use crate::math_text::{MathLabel, widget_text};

/// The α_a section.
pub struct AlphaSection;

/// The sentence for a spurious minimum that the single-attractor bound does not explain
/// ([`AnalysisReport::attractor_interaction`]).
pub fn interaction_message(report: &AnalysisReport) -> Option<String> {
    report.attractor_interaction.then(|| {
        format!(
            "⚠ The bound is derived for one attractor; a spurious minimum exists here. Every attractor is below its own α̃, so the minimum comes from their interaction (found by the critical-point search; {} spurious).",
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
        // The frame's stroke is always there, clear when not highlighted, so that the halo
        // does not widen the panel (by 6 points, moving the canvas) as the lesson reaches it.
        let stroke = if highlighted {
            egui::Stroke::new(3.0, crate::canvas::LESSON_HALO)
        } else {
            egui::Stroke::new(3.0, egui::Color32::TRANSPARENT)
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
        if outputs.searching() {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.add(MathLabel::new("Searching U_t for critical points…"));
            });
        } else if spurious == 0 {
            ui.add(
                MathLabel::new("✔ No spurious minimum in U_t.")
                    .color(verdict_color(ui, Some(true))),
            );
            moved_minimum(ui, ctx);
        } else {
            let bad = verdict_color(ui, Some(false));
            ui.add(
                MathLabel::new(&format!("✖ {spurious} spurious local minimum(s) in U_t."))
                    .color(bad),
            );
            if let Some(message) = interaction_message(&outputs.report) {
                ui.add(MathLabel::new(&message).color(bad));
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
        ui.add(MathLabel::new(&name).strong())
            .on_hover_text(crate::math_text::body_text(
                ui,
                "The depth α_a of the local attractor's negative Gaussian, eq. (5)",
            ));
        ui.monospace(format!("= {:.5}", report.alpha));
        match report.alpha_ratio {
            Some(ratio) => {
                let color = verdict_color(ui, Some(ratio < 1.0));
                ui.add(MathLabel::new(&format!("α/α̃ = {ratio:.3}")).color(color));
            }
            None => {
                ui.add(MathLabel::new("α/α̃: no bound").color(ui.visuals().weak_text_color()));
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
    if let Some((value, id)) = alpha_slider::ui(ui, report, index, onset) {
        let edit = match value {
            alpha_slider::SliderValue::Alpha(alpha) => DocumentEdit::SetAlpha(index, alpha),
            alpha_slider::SliderValue::Ratio(ratio) => DocumentEdit::SetAlphaRatio(index, ratio),
        };
        commands.push(DocumentCommand::Edit {
            edit,
            group: Some(EditGroup(id.value())),
        });
    }
    hold_toggle(ui, ctx, report, index, commands);
    if report.alpha_tilde.is_none() {
        let warn = ui.visuals().warn_fg_color;
        ui.add(
            MathLabel::new(&format!(
                "No bound α̃: {}",
                apf_core::bounds::condition_18_failure(report.x_prime, report.gamma)
            ))
            .color(warn),
        );
    }
}

/// What a move of x_a (or of x_d) keeps, said next to the slider, with the toggle between
/// holding α_a and holding α/α̃.
fn hold_toggle(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    report: &AttractorReport,
    index: usize,
    commands: &mut CommandQueue,
) {
    let Some(attractor) = ctx.scene().attractors.get(index) else {
        return;
    };
    let hold = AlphaHold::of(attractor);
    ui.horizontal_wrapped(|ui| {
        let font = egui::TextStyle::Body.resolve(ui.style());
        let text = |text: &str| widget_text(text, &font);
        ui.label(text("Moving x_a or x_d keeps"));
        let mut chosen = hold;
        ui.selectable_value(&mut chosen, AlphaHold::Alpha, text("α_a"))
            .on_hover_text(text("The depth α_a stays; α/α̃ changes as α̃ does"));
        let ratio = ui
            .add_enabled(
                report.alpha_tilde.is_some(),
                egui::Button::selectable(chosen == AlphaHold::Ratio, text("α/α̃")),
            )
            .on_hover_text(text(
                "α/α̃ stays, so α_a follows α̃ (which depends on x'_a and γ_a)",
            ))
            .on_disabled_hover_text(text("α̃ does not exist here, so only α_a can be held"));
        if ratio.clicked() {
            chosen = AlphaHold::Ratio;
        }
        if chosen != hold {
            commands.push(DocumentCommand::edit(DocumentEdit::Hold(index, chosen)));
        }
    });
    let weak = ui.visuals().weak_text_color();
    ui.add(
        MathLabel::new(&match hold {
            AlphaHold::Ratio => format!(
                "α_a changes when you drag: it is held at {:.3} α̃.",
                report.alpha_ratio.unwrap_or_default()
            ),
            AlphaHold::Alpha => format!("α_a stays {:.5} when you drag.", report.alpha),
        })
        .color(weak),
    );
}

/// Says so when the global minimum of U_t is no longer at the goal (an attractor near x_d pulls
/// it away): the robot then stops short of x_d although no minimum is spurious.
fn moved_minimum(ui: &mut egui::Ui, ctx: &ViewerContext<'_>) {
    let Some((global, offset)) = ctx
        .outputs()
        .and_then(|o| o.report.global_minimum.zip(o.report.global_minimum_offset))
    else {
        return;
    };
    if offset > ctx.scene().robot.goal_tolerance {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            format!(
                "But the global minimum of U_t has moved off the goal x_d, to ({:.3}, {:.3}), \
                 {offset:.3} m away (more than the goal tolerance): the robot stops there. An \
                 attractor close to x_d does this; see condition (9).",
                global.x, global.y
            ),
        );
    }
}
