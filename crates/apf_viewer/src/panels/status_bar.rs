//! The status bar: the cursor's position with U_t and |∇U_t| there, timings, the jobs under way,
//! the work-budget warnings, and the error and notice lines.

use egui::Color32;

use super::Panel;
use crate::command::{CommandQueue, UiCommand};
use crate::context::ViewerContext;

/// The colour of warnings.
pub const WARNING: Color32 = Color32::from_rgb(240, 190, 80);
/// The colour of errors.
pub const ERROR: Color32 = Color32::from_rgb(255, 110, 100);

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
            // One template, blank or filled, in monospace: the line keeps its width (and so its
            // wrapping and the canvas's height) whether or not the pointer is over the canvas.
            let line = match (ctx.hover_world, ctx.outputs()) {
                (Some(p), Some(outputs)) => {
                    let sample = outputs.field.sample(p);
                    format!(
                        "x = ({:+8.3}, {:+8.3}) m  U_t = {:>11.5}  |∇U_t| = {:>11.5}",
                        p.x,
                        p.y,
                        sample.value,
                        sample.gradient.length()
                    )
                }
                _ => format!(
                    "x = ({:>8}, {:>8}) m  U_t = {:>11}  |∇U_t| = {:>11}",
                    "–", "–", "–", "–"
                ),
            };
            ui.monospace(line)
                .on_hover_text("Hover the canvas for x, U_t and |∇U_t| there");
            ui.separator();
            let f = ctx.frame;
            ui.weak(format!(
                "compute {:.1} ms (median {:.1})  {:.0} fps  grid {}×{}",
                f.compute_ms,
                f.median_compute_ms(),
                f.fps(),
                f.grid_nodes[0],
                f.grid_nodes[1]
            ));
            let busy = ctx.derived.busy();
            if !busy.is_empty() {
                ui.separator();
                ui.spinner();
                let progress = ctx.outputs().map(|o| o.progress()).unwrap_or_default();
                let names: Vec<String> = busy
                    .iter()
                    .filter(|name| **name != "analysis")
                    .map(|name| (*name).to_owned())
                    .collect();
                ui.weak(format!("{}…", [progress, names].concat().join(", ")));
            }
        });
        budget_warnings(ui, ctx);
        if let Some(error) = &ctx.session.error {
            ui.horizontal(|ui| {
                ui.colored_label(ERROR, format!("⚠ {error}"));
                if ui.small_button("✖").on_hover_text("Dismiss").clicked() {
                    commands.push(UiCommand::DismissError);
                }
            });
        }
        if let Some(notice) = &ctx.session.notice {
            ui.horizontal(|ui| {
                ui.colored_label(Color32::from_rgb(255, 210, 90), format!("ℹ {notice}"));
                if ui.small_button("✖").on_hover_text("Dismiss").clicked() {
                    commands.push(UiCommand::DismissNotice);
                }
            });
        }
    }
}

fn budget_warnings(ui: &mut egui::Ui, ctx: &ViewerContext<'_>) {
    let Some(outputs) = ctx.outputs() else {
        return;
    };
    if !outputs.report.critical_points_complete && !outputs.searching() {
        ui.colored_label(
            WARNING,
            "⚠ the critical-point search ran out of its work budget: points may be missing",
        );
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
        ui.colored_label(
            WARNING,
            format!(
                "⚠ numeric onset not known (work budget spent) for {}",
                incomplete.join(", ")
            ),
        );
    }
}
