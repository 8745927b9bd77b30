//! The Table 1 checklist: the paper's 11 design steps from `report.table1`, each with ✓ or ✗, its
//! numbers and its sentence; then the attractor checks with one column per attractor, since each
//! has its own x'_a, α̃ and conditions.

use apf_core::analysis::{AttractorReport, StepStatus, StepValue, ValueKind};
use egui::RichText;

use super::Panel;
use super::widgets::verdict_color;
use crate::command::CommandQueue;
use crate::context::ViewerContext;
use crate::math_text::MathLabel;

/// The Table 1 checklist section.
pub struct Table1Panel;

impl Panel for Table1Panel {
    fn title(&self) -> &'static str {
        "Table 1 checklist"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, _commands: &mut CommandQueue) {
        let Some(outputs) = ctx.outputs() else {
            return;
        };
        if outputs.moving_field.is_dynamic() {
            ui.label(
                RichText::new(format!(
                    "Obstacles move: this is the field frozen at t = {:.2} s, the timeline's time.",
                    outputs.shown_time
                ))
                .strong(),
            );
        }
        steps(ui, &outputs.report);
        ui.separator();
        ui.strong("Per attractor");
        per_attractor(ui, &outputs.report);
    }
}

/// The 11 steps.
fn steps(ui: &mut egui::Ui, report: &apf_core::analysis::AnalysisReport) {
    for step in &report.table1 {
        // A shape and a word as well as a colour, so that pass and fail read without colour.
        let (mark, color) = match step.status {
            StepStatus::Pass => ("✔ pass", verdict_color(ui, Some(true))),
            StepStatus::Done => ("✔ done", ui.visuals().text_color()),
            StepStatus::Fail => ("✖ fail", verdict_color(ui, Some(false))),
            StepStatus::NotApplicable => ("– n/a", ui.visuals().weak_text_color()),
            StepStatus::Unknown => ("? unknown", ui.visuals().warn_fg_color),
        };
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(mark).color(color).strong());
            ui.add(MathLabel::new(&format!("{}. {}", step.step, step.action)).strong());
            if !step.equations.is_empty() {
                ui.weak(step.equations);
            }
        });
        if !step.values.is_empty() {
            let values: Vec<String> = step.values.iter().map(shown).collect();
            ui.add(MathLabel::new(&values.join("   ")));
        }
        let note = MathLabel::new(&step.note);
        ui.add(if step.status == StepStatus::Fail {
            note.color(color)
        } else {
            note
        });
        ui.add_space(3.0);
    }
}

/// `name = value`, a count as a whole number, a flag as yes or no, a measure with at most four
/// decimals (trailing zeros dropped).
fn shown(value: &StepValue) -> String {
    let text = match (value.value, value.kind) {
        (None, _) => "none".to_owned(),
        (Some(v), ValueKind::Count) => format!("{v:.0}"),
        (Some(v), ValueKind::Flag) => if v != 0.0 { "yes" } else { "no" }.to_owned(),
        (Some(v), ValueKind::Number) => decimal(v),
    };
    format!("{} = {text}", value.name)
}

/// At most four decimals, trailing zeros dropped ("1", "0.135", "80.35").
fn decimal(v: f64) -> String {
    let text = format!("{v:.4}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" { "0" } else { text }.to_owned()
}

/// A cell of the per-attractor grid: a verdict (`Some(true)` passes) and its text.
type Cell = (Option<bool>, String);

fn number(value: Option<f64>) -> String {
    value.map_or_else(|| "none".to_owned(), decimal)
}

/// The rows of the per-attractor checklist: (label, cell of one attractor).
#[allow(clippy::type_complexity)]
const ROWS: [(&str, fn(&AttractorReport) -> Cell); 8] = [
    ("x'_a [m]", |a| (None, format!("{:.4}", a.x_prime))),
    ("(18) x'_a > √(27/(4γ_a))", |a| {
        (
            Some(a.condition_18),
            format!("{:.4} > {:.4}", a.x_prime, a.condition_18_limit),
        )
    }),
    ("α̃ (20)", |a| {
        (a.alpha_tilde.map(|_| true), number(a.alpha_tilde))
    }),
    ("α_a < α̃", |a| {
        (
            a.alpha_ratio.map(|r| r < 1.0),
            a.alpha_ratio
                .map_or_else(|| "no bound".to_owned(), |r| format!("{r:.3} α̃")),
        )
    }),
    ("ε̃ (21)", |a| (None, number(a.epsilon_tilde))),
    ("(8) clear of every U_o*", |a| {
        (
            a.condition_8,
            match a.condition_8 {
                Some(true) => "holds".to_owned(),
                Some(false) => "fails".to_owned(),
                None => "no ε̃".to_owned(),
            },
        )
    }),
    ("(9) ‖x_a − x_d‖ ≥ R_a*", |a| {
        (
            Some(a.condition_9),
            format!("R_a* = {}", number(a.active_radius)),
        )
    }),
    ("numeric onset / α̃", |a| {
        let ratio = a
            .numeric_alpha_onset
            .zip(a.alpha_tilde)
            .map(|(onset, bound)| onset / bound);
        (
            None,
            ratio.map_or_else(|| "…".to_owned(), |r| format!("{r:.4}")),
        )
    }),
];

/// The attractor checks in a grid, one column per attractor.
fn per_attractor(ui: &mut egui::Ui, report: &apf_core::analysis::AnalysisReport) {
    let attractors = &report.attractors;
    if attractors.is_empty() {
        ui.weak("No attractor: nothing to check per attractor.");
        return;
    }
    // One column per attractor: with many, the grid scrolls sideways instead of widening the
    // panel past the window, by its scroll bar or the wheel, not by dragging its content, so
    // that a finger's vertical swipe over it still scrolls the panel.
    egui::ScrollArea::horizontal()
        .id_salt("per_attractor_checklist_scroll")
        .scroll_source(egui::scroll_area::ScrollSource {
            drag: egui::scroll_area::DragScroll::Never,
            ..Default::default()
        })
        .show(ui, |ui| per_attractor_grid(ui, attractors));
    if let Some(message) = super::alpha::interaction_message(report) {
        ui.add(MathLabel::new(&message).color(verdict_color(ui, Some(false))));
    }
}

/// The widest a check's name in the grid's first column is before it wraps, in points.
const LABEL_WIDTH: f32 = 150.0;

/// The grid of [`per_attractor`].
fn per_attractor_grid(ui: &mut egui::Ui, attractors: &[AttractorReport]) {
    egui::Grid::new("per_attractor_checklist")
        .striped(true)
        .show(ui, |ui| {
            ui.strong("check");
            for i in 0..attractors.len() {
                ui.strong(format!("a{i}"));
            }
            ui.end_row();
            for (label, cell) in ROWS {
                ui.add(MathLabel::new(label).wrap_at(LABEL_WIDTH));
                for attractor in attractors {
                    let (verdict, text) = cell(attractor);
                    let color = verdict_color(ui, verdict);
                    // A value stays on one line: a number broken after its point misreads.
                    let value = match verdict {
                        Some(true) => MathLabel::new(&format!("✔ {text}")).color(color),
                        Some(false) if text == "fails" => MathLabel::new("✖ fails").color(color),
                        Some(false) => MathLabel::new(&format!("✖ {text} (fails)")).color(color),
                        None => MathLabel::new(&text),
                    };
                    ui.add(value.wrap_at(f32::INFINITY));
                }
                ui.end_row();
            }
        });
}
