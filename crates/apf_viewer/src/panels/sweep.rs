//! The sweep section: pick a parameter, a range and a count; the runs go a few per frame, their
//! paths are overlaid on the canvas and their measures plotted against the parameter (outcome,
//! side passed, path length, minimum clearance, maximum curvature). The paper's Figures 10a and
//! 12a are one click each.

use apf_core::sim::{Outcome, Side};
use egui_plot::{Plot, Points};

use super::Panel;
use super::widgets::checked_number;
use crate::canvas::family_color;
use crate::command::{CommandQueue, DocumentCommand, IoCommand, JobCommand};
use crate::context::ViewerContext;
use crate::math_text::{MathLabel, body_text, widget_text};
use crate::sweep::{SweepJob, SweepSettings, parameter_choices};

const PLOT_HEIGHT: f32 = 110.0;

fn outcome_code(outcome: Outcome) -> f64 {
    match outcome {
        Outcome::Reached => 3.0,
        Outcome::Stuck => 2.0,
        Outcome::Collision => 1.0,
        Outcome::Timeout => 0.0,
        // A sweep's rows are finished runs; never plotted.
        Outcome::Running => -1.0,
    }
}

fn outcome_label(code: f64) -> &'static str {
    match code.round() as i64 {
        3 => "reached",
        2 => "stuck",
        1 => "collision",
        0 => "timeout",
        _ => "",
    }
}

fn side_code(side: Option<Side>) -> f64 {
    match side {
        Some(Side::Left) => 1.0,
        Some(Side::Right) => -1.0,
        None => 0.0,
    }
}

fn side_label(code: f64) -> &'static str {
    match code.round() as i64 {
        1 => "left",
        -1 => "right",
        0 => "none",
        _ => "",
    }
}

/// The sweep section.
pub struct SweepPanel;

impl Panel for SweepPanel {
    fn title(&self) -> &'static str {
        "Sweep: a family of runs"
    }

    fn default_open(&self) -> bool {
        false
    }

    fn header_anchor(&self) -> Option<&'static str> {
        Some("sweep_header")
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        figure_buttons(ui, commands);
        let settings = settings_form(ui, ctx, commands);
        let job = ctx.derived.sweep.as_ref();
        ui.horizontal(|ui| {
            if ui.button("▶ Run sweep").clicked() {
                commands.push(JobCommand::StartSweep(settings));
            }
            if ui
                .add_enabled(job.is_some(), egui::Button::new("✖ Clear"))
                .clicked()
            {
                commands.push(JobCommand::ClearSweep);
            }
            if ui
                .add_enabled(
                    job.is_some_and(SweepJob::is_done),
                    egui::Button::new("⬇ Sweep CSV"),
                )
                .clicked()
            {
                commands.push(IoCommand::ExportSweepCsv);
            }
        });
        match job {
            Some(job) => results(ui, ctx, job),
            None => {
                ui.weak(
                    "No sweep yet. The family of paths is drawn on the canvas, coloured by value.",
                );
            }
        }
    }
}

/// The paper's Figures 10a and 12a, one click each.
fn figure_buttons(ui: &mut egui::Ui, commands: &mut CommandQueue) {
    ui.horizontal_wrapped(|ui| {
        let font = egui::TextStyle::Button.resolve(ui.style());
        for (label, preset, settings) in [
            (
                "Figure 10a: test 1, y_s 0.05–0.15 m",
                "paper-test1",
                SweepSettings::figure_10a(),
            ),
            (
                "Figure 12a: test 3, α/α̃ 0.4–0.9",
                "paper-test3",
                SweepSettings::figure_12a(),
            ),
        ] {
            let button = ui.button(widget_text(label, &font));
            if preset == "paper-test3" {
                crate::anchors::record(ui, "sweep_figure_12a", &button);
            }
            if button.clicked()
                && let Some(scene) = apf_core::presets::preset(preset).and_then(|p| p.scene().ok())
            {
                commands.push(DocumentCommand::Load(Box::new(scene)));
                commands.push(JobCommand::StartSweep(settings));
            }
        }
    });
}

/// The parameter, the range and the count; returns the settings as edited this frame.
fn settings_form(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    commands: &mut CommandQueue,
) -> SweepSettings {
    let mut edited = ctx.settings.sweep.clone();
    let settings = &mut edited;
    let choices = parameter_choices(ctx.scene());
    let selected = choices
        .iter()
        .find(|(path, _)| *path == settings.path)
        .map_or_else(|| settings.path.clone(), |(_, d)| d.clone());
    let font = egui::TextStyle::Button.resolve(ui.style());
    let before = settings.path.clone();
    egui::ComboBox::from_label("parameter")
        .selected_text(widget_text(&selected, &font))
        .show_ui(ui, |ui| {
            for (path, description) in &choices {
                let picked = ui
                    .selectable_value(
                        &mut settings.path,
                        path.clone(),
                        widget_text(&format!("{description}  ({path})"), &font),
                    )
                    .clicked();
                // A new parameter brings a range of its own: y_s's metres are no α̃.
                if picked
                    && *path != before
                    && let Some((from, to)) = apf_core::sweep::suggested_range(ctx.scene(), path)
                {
                    (settings.from, settings.to) = (from, to);
                }
            }
        });
    ui.horizontal(|ui| {
        let name = ui.label("path");
        ui.add(egui::TextEdit::singleline(&mut settings.path).desired_width(200.0))
            .labelled_by(name.id)
            .on_hover_text(
                "Any number in the scene schema, e.g. obstacles.0.gamma or goal.sigma, or robot.start_angle",
            );
    });
    ui.horizontal(|ui| {
        let name = ui.label("from");
        checked_number(ui, &mut settings.from, "from", -1e6..=1e6, 0.01, "").labelled_by(name.id);
        let name = ui.label("to");
        checked_number(ui, &mut settings.to, "to", -1e6..=1e6, 0.01, "").labelled_by(name.id);
        let name = ui.label("runs");
        ui.add(egui::DragValue::new(&mut settings.count).range(1..=crate::sweep::MAX_RUNS))
            .labelled_by(name.id);
    });
    if edited != ctx.settings.sweep {
        let mut settings = ctx.settings.clone();
        settings.sweep = edited.clone();
        commands.push(settings);
    }
    edited
}

/// The progress and the measures of the runs against the swept value.
fn results(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, job: &SweepJob) {
    if !job.is_done() {
        let done = job.members.len() as f32 / job.total().max(1) as f32;
        ui.add(egui::ProgressBar::new(done).text(format!(
            "{}/{} runs",
            job.members.len(),
            job.total()
        )));
    }
    if job.base != *ctx.scene() {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            "The scene changed since this sweep: its paths are faded. Run it again.",
        );
    }
    let param = apf_core::sweep::parameter_axis_label(&job.param);
    let series = |f: &dyn Fn(&apf_core::sweep::SweepRow) -> Option<f64>| -> Vec<[f64; 2]> {
        job.members
            .iter()
            .filter_map(|m| f(&m.row).map(|y| [m.row.value, y]))
            .collect()
    };
    type Measure<'a> = (&'a str, Vec<[f64; 2]>, Option<fn(f64) -> &'static str>);
    let measures: [Measure<'_>; 5] = [
        (
            "outcome",
            series(&|r| Some(outcome_code(r.outcome))),
            Some(outcome_label),
        ),
        (
            "side of o0",
            series(&|r| Some(side_code(r.side))),
            Some(side_label),
        ),
        ("path length [m]", series(&|r| Some(r.path_length)), None),
        ("min clearance [m]", series(&|r| r.min_clearance), None),
        (
            "max curvature [1/m]",
            series(&|r| Some(r.max_curvature)),
            None,
        ),
    ];
    for (name, points, labels) in measures {
        ui.add(MathLabel::new(&format!("{name} against {param}")));
        let mut plot = super::plots::readable_ticks(Plot::new(("sweep_plot", name)))
            .height(PLOT_HEIGHT)
            .x_axis_label(body_text(ui, &param))
            .allow_drag(false)
            .allow_scroll(false);
        if let Some(labels) = labels {
            // A tick and a label for each category a run had, and none for the others.
            let mut present: Vec<f64> = points.iter().map(|p| p[1]).collect();
            present.sort_by(f64::total_cmp);
            present.dedup();
            plot = plot
                .y_grid_spacer(move |_| {
                    present
                        .iter()
                        // A step of two categories: egui_plot shows a label at full strength
                        // once its step spans 20 points, which one category does not in a
                        // plot this low.
                        .map(|&value| egui_plot::GridMark {
                            value,
                            step_size: 2.0,
                        })
                        .collect()
                })
                .y_axis_formatter(move |mark, _| labels(mark.value).to_owned())
                .include_y(-1.2)
                .include_y(3.2);
        }
        plot.show(ui, |plot| {
            for point in points {
                let color = family_color(job.position_in_range(point[0]));
                plot.points(Points::new(name, vec![point]).radius(3.5).color(color));
            }
        });
    }
}
