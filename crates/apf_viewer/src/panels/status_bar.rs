//! The status bar: the cursor's position with U_t and |∇U_t| there, timings, the jobs under way,
//! the work-budget warnings, and the error and notice lines.

use super::Panel;
use super::widgets::{MessageKind, message_color};
use crate::command::{CommandQueue, UiCommand};
use crate::context::ViewerContext;

/// The status bar.
pub struct StatusBar;

impl Panel for StatusBar {
    fn title(&self) -> &'static str {
        "Status"
    }

    fn collapsible(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        ui.horizontal_wrapped(|ui| {
            // Templates, blank or filled, in monospace and never wrapped inside: each keeps its
            // width (and so the line's wrapping and the canvas's height) whether or not the
            // pointer is over the canvas; on a narrow screen whole pieces move to the next row.
            let (place, values) = match (ctx.hover_world, ctx.outputs()) {
                (Some(p), Some(outputs)) => {
                    let sample = outputs.field.sample(p);
                    (
                        format!("x = ({:+8.3}, {:+8.3}) m", p.x, p.y),
                        format!(
                            "U_t = {:>11.5}  |∇U_t| = {:>11.5}",
                            sample.value,
                            sample.gradient.length()
                        ),
                    )
                }
                _ => (
                    format!("x = ({:>8}, {:>8}) m", "-", "-"),
                    format!("U_t = {:>11}  |∇U_t| = {:>11}", "-", "-"),
                ),
            };
            // A phone has no hover, so no place to read the field at: the room goes to the rest.
            let narrow = ui.available_width() < crate::app::NARROW_WIDTH;
            if !narrow {
                for text in [place, values] {
                    fixed_math_text(ui, &text)
                        .on_hover_text("Hover the canvas for x, U_t and |∇U_t| there");
                }
                ui.separator();
            }
            // Short, so that the line fits a tablet held upright, and of one width whatever the
            // numbers (so the line wraps the same way each frame and the canvas never jumps);
            // the details on hover.
            let f = ctx.frame;
            let timing = format!(
                "{:>6.1} ms {:>3.0} fps",
                f.compute_ms.min(99_999.0),
                f.fps().min(999.0)
            );
            fixed_text(ui, egui::RichText::new(timing).weak()).on_hover_text(format!(
                "The last frame that recomputed spent {:.1} ms on the field, its analysis \
                     and the drawing data (median of recent frames {:.1} ms); {:.0} frames per \
                     second; the heatmap grid is {}×{} nodes.",
                f.compute_ms,
                f.median_compute_ms(),
                f.fps(),
                f.grid_nodes[0],
                f.grid_nodes[1]
            ));
            if ctx.gpu_field() && ctx.session.software_renderer {
                // Constant for the session, so the line keeps its wrapping.
                fixed_text(ui, egui::RichText::new("½ res").weak()).on_hover_text(
                    "A software rasteriser draws this page (no GPU): the heatmap, the \
                     isolines and the 3D view render at half resolution, which it fills four \
                     times faster",
                );
            }
            if let Some(refusal) = ctx.gpu_field_refusal().filter(|_| ctx.session.gpu_field) {
                fixed_text(ui, egui::RichText::new("CPU field").weak()).on_hover_text(format!(
                    "The heatmap and the isolines are drawn on the CPU, and the 3D view is off: \
                     {refusal}"
                ));
            }
            // What is left of the row, within bounds: the items before are of fixed widths.
            let room = ui.available_size_before_wrap().x.clamp(100.0, 260.0);
            busy_slot(ui, ctx, room);
        });
        budget_warnings(ui, ctx);
        blocked_warnings(ui, ctx);
        if let Some(error) = &ctx.session.error
            && dismissible_line(ui, MessageKind::Error, format!("⚠ {error}"))
        {
            commands.push(UiCommand::DismissError);
        }
        if let Some(notice) = &ctx.session.notice
            && dismissible_line(ui, MessageKind::Notice, format!("ℹ {notice}"))
        {
            commands.push(UiCommand::DismissNotice);
        }
    }
}

/// A message with its dismiss button first, so that the button stays in view however long the
/// message (it wraps, on a phone over several lines). Returns whether the button was clicked.
fn dismissible_line(ui: &mut egui::Ui, kind: MessageKind, text: String) -> bool {
    ui.horizontal(|ui| {
        let dismissed = ui.small_button("✖").on_hover_text("Dismiss").clicked();
        message(ui, kind, text);
        dismissed
    })
    .inner
}

/// A message in its colour, wrapped to the width there is. A notice is our own text and may
/// hold the paper's notation (a preset's "1.5 α̃"), so it is math text; an error echoes what the
/// user typed (a key such as `x_s`), which is shown as typed.
fn message(ui: &mut egui::Ui, kind: MessageKind, text: impl Into<String>) {
    let color = message_color(ui, kind);
    let text = text.into();
    if kind == MessageKind::Notice {
        ui.add(crate::math_text::MathLabel::new(&text).color(color));
    } else {
        ui.add(egui::Label::new(egui::RichText::new(text).color(color)).wrap());
    }
}

/// A monospace text that never wraps inside (a narrow line moves it to the next row whole).
fn fixed_text(ui: &mut egui::Ui, text: impl Into<egui::RichText>) -> egui::Response {
    ui.add(egui::Label::new(text.into().monospace()).wrap_mode(egui::TextWrapMode::Extend))
}

/// [`fixed_text`] of math text, its subscripts set (`U_t`).
fn fixed_math_text(ui: &mut egui::Ui, text: &str) -> egui::Response {
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    ui.add(
        egui::Label::new(crate::math_text::widget_text(text, &font))
            .wrap_mode(egui::TextWrapMode::Extend),
    )
}

/// A spinner and what is under way (cut to `width` points, in full on hover), or the same room
/// left blank: the room is kept whether or not a job runs, because a line that wrapped
/// differently when a job starts would move the canvas under a finger mid-drag.
fn busy_slot(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, width: f32) {
    let busy = ctx.derived.busy();
    let progress = ctx.outputs().map(|o| o.progress()).unwrap_or_default();
    let names: Vec<String> = busy
        .iter()
        .filter(|name| **name != "analysis")
        .map(|name| (*name).to_owned())
        .collect();
    let text = [progress, names].concat().join(", ");
    let height = ui.spacing().interact_size.y;
    ui.allocate_ui_with_layout(
        egui::vec2(width, height),
        egui::Layout::left_to_right(egui::Align::Center),
        |ui| {
            ui.set_min_size(egui::vec2(width, height));
            if !busy.is_empty() {
                ui.spinner();
                ui.add(egui::Label::new(egui::RichText::new(format!("{text}…")).weak()).truncate())
                    .on_hover_text(text);
            }
        },
    );
}

/// Says so when the robot, at the goal or at its start, would overlap an obstacle's body
/// ([`apf_core::analysis::AnalysisReport::goal_blocked_by`]): no run can then reach the goal, or
/// every run ends at once.
fn blocked_warnings(ui: &mut egui::Ui, ctx: &ViewerContext<'_>) {
    let Some(outputs) = ctx.outputs() else {
        return;
    };
    let report = &outputs.report;
    if let Some(names) = obstacle_names(&report.goal_blocked_by) {
        math_warning(
            ui,
            &format!(
                "⚠ a robot within the goal tolerance of x_d would overlap {names}: no run can \
                 reach the goal"
            ),
        );
    }
    if let Some(names) = obstacle_names(&report.start_blocked_by) {
        message(
            ui,
            MessageKind::Warning,
            format!(
                "⚠ the robot at its start overlaps {names}: the run ends in a collision at once"
            ),
        );
    }
}

/// A warning with symbols in it (x_d), set as math text as notices are.
fn math_warning(ui: &mut egui::Ui, text: &str) {
    let color = message_color(ui, MessageKind::Warning);
    ui.add(crate::math_text::MathLabel::new(text).color(color));
}

/// "o1's body" or "the bodies of o0 and o2", as the canvas labels obstacles; `None` for none.
fn obstacle_names(indices: &[usize]) -> Option<String> {
    let names: Vec<String> = indices.iter().map(|i| format!("o{i}")).collect();
    match names.as_slice() {
        [] => None,
        [one] => Some(format!("{one}'s body")),
        [first @ .., last] => Some(format!("the bodies of {} and {last}", first.join(", "))),
    }
}

fn budget_warnings(ui: &mut egui::Ui, ctx: &ViewerContext<'_>) {
    let Some(outputs) = ctx.outputs() else {
        return;
    };
    let coarse = outputs.report.critical_points_coarse_grid;
    if !outputs.report.critical_points_complete && !outputs.searching() {
        let problem = coarse.map_or_else(
            || {
                "the critical-point search ran out of its work budget: points may be missing"
                    .to_owned()
            },
            |coarse| coarse.problem(),
        );
        message(ui, MessageKind::Warning, format!("⚠ {problem}"));
    }
    let incomplete: Vec<String> = outputs
        .report
        .attractors
        .iter()
        .enumerate()
        .filter(|(_, a)| a.numeric_onset_incomplete)
        .map(|(i, _)| format!("x_a[{i}]"))
        .collect();
    if !incomplete.is_empty() {
        message(
            ui,
            MessageKind::Warning,
            format!(
                "⚠ numeric onset not known ({}) for {}",
                if coarse.is_some() {
                    "the search grid is too coarse"
                } else {
                    "work budget spent"
                },
                incomplete.join(", ")
            ),
        );
    }
}
