//! The analysis plots (egui_plot): the Figure 5 cross-section on the selected attractor's x'
//! axis, the bifurcation diagram (click to set α), U_t along the free cross-section, and the
//! time plots of the current run with the shared timeline cursor. Every curve comes from the
//! derived data; this panel only asks for it and draws it.

use apf_core::analysis::CriticalKind;
use apf_core::analysis::cross_section::AxisProfile;
use egui::Color32;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, Points, VLine};

use super::Panel;
use crate::command::{CommandQueue, DocumentCommand, JobCommand, ViewCommand};
use crate::context::ViewerContext;
use crate::derived::{PlotData, SceneOutputs, bifurcation};
use crate::document::DocumentEdit;

const HEIGHT: f32 = 170.0;
/// A curve's legend name and its values, one per tick.
type NamedSeries = (&'static str, Vec<f64>);

/// The anchor name of the bifurcation plot (see [`crate::anchors`]).
pub const BIFURCATION_ANCHOR: &str = "bifurcation_plot";

fn line(name: &str, xs: &[f64], ys: &[f64]) -> Line<'static> {
    let points: Vec<[f64; 2]> = xs.iter().zip(ys).map(|(x, y)| [*x, *y]).collect();
    Line::new(name.to_owned(), PlotPoints::from(points))
}

/// The plots section.
pub struct PlotsPanel;

impl Panel for PlotsPanel {
    fn title(&self) -> &'static str {
        "Plots: cross-section, bifurcation, time"
    }

    fn default_open(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        let Some(outputs) = ctx.outputs() else {
            ui.weak("The scene is invalid; nothing to plot.");
            return;
        };
        let index = ctx.settings.slider_attractor;
        commands.push(JobCommand::RequestPlots(index));
        let Some(plots) = ctx
            .derived
            .plots
            .as_ref()
            .filter(|p| p.is_for(outputs, index, ctx.settings.section))
        else {
            ui.weak("Computing the plots…");
            return;
        };
        match &plots.axis {
            Some(profile) => axis_plots(ui, index, profile),
            None => {
                ui.weak("Add an attractor (away from the goal) to see its cross-section.");
            }
        }
        bifurcation_plot(ui, ctx, outputs, index, commands);
        section_plot(ui, plots, commands);
        time_plots(ui, ctx, outputs, plots);
    }
}

fn axis_plots(ui: &mut egui::Ui, index: usize, profile: &AxisProfile) {
    ui.label(format!(
        "Attractor {index}: along x' (goal at 0, attractor at x'_a = {:.3} m)",
        profile.x_prime
    ));
    Plot::new("cross_section_u")
        .height(HEIGHT)
        .legend(Legend::default())
        .x_axis_label("x' [m]")
        .show(ui, |plot| {
            plot.line(line("U_da (10)", &profile.x, &profile.u_da));
            plot.line(line("U_t", &profile.x, &profile.u_t).style(LineStyle::dashed_dense()));
            if let Some([x_tilde, _]) = profile.tangency {
                plot.vline(VLine::new("x˜'", x_tilde).color(Color32::from_rgb(90, 200, 120)));
            }
        });
    Plot::new("cross_section_ab")
        .height(HEIGHT)
        .legend(Legend::default())
        .x_axis_label("x' [m]")
        .show(ui, |plot| {
            plot.line(line("−A = −σx' (15)", &profile.x, &profile.minus_a));
            plot.line(line("B at α_a (15)", &profile.x, &profile.b));
            if let Some(b) = &profile.b_at_alpha_tilde {
                plot.line(line("B at α˜", &profile.x, b).style(LineStyle::dashed_loose()));
            }
            if let Some(tangency) = profile.tangency {
                plot.points(Points::new("tangency at x˜'", vec![tangency]).radius(5.0));
            }
        });
}

/// U_t along the free cross-section line drawn on the canvas.
fn section_plot(ui: &mut egui::Ui, plots: &PlotData, commands: &mut CommandQueue) {
    let Some(([from, to], profile)) = &plots.section else {
        ui.weak("Draw a cross-section on the canvas (📏 Section in the toolbar, or Shift+drag) to plot U_t along it.");
        return;
    };
    ui.label(format!(
        "U_t along the section A ({:.2}, {:.2}) → B ({:.2}, {:.2}), {:.3} m",
        from.x,
        from.y,
        to.x,
        to.y,
        from.distance(*to)
    ));
    if ui.small_button("✖ Clear the section").clicked() {
        commands.push(ViewCommand::SetSection(None));
    }
    Plot::new("free_section")
        .height(HEIGHT)
        .x_axis_label("distance from A [m]")
        .show(ui, |plot| {
            plot.line(Line::new("U_t", PlotPoints::from(profile.clone())));
        });
}

fn time_plots(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    outputs: &SceneOutputs,
    plots: &PlotData,
) {
    let run = &outputs.unicycle;
    if run.ticks.len() < 2 {
        return;
    }
    ui.label("The unicycle run against time (the cursor is the timeline's time)");
    let t: Vec<f64> = run.ticks.iter().map(|k| k.t).collect();
    let series =
        |f: &dyn Fn(&apf_core::sim::Tick) -> f64| -> Vec<f64> { run.ticks.iter().map(f).collect() };
    let goal = outputs.scene.goal.position;
    let curves: [(&str, Vec<NamedSeries>); 3] = [
        (
            "time_speeds",
            vec![
                ("v [m/s] (24)", series(&|k| k.v)),
                ("ω [rad/s] (22)", series(&|k| k.omega)),
            ],
        ),
        (
            "time_heading",
            vec![("φ [rad]", series(&|k| k.heading_error))],
        ),
        (
            "time_distance",
            vec![
                ("‖x − x_d‖ [m]", series(&|k| k.position.distance(goal))),
                ("U_t along the path", plots.path_potential.clone()),
            ],
        ),
    ];
    let now = ctx.session.playback.time;
    for (id, curves) in curves {
        Plot::new(id)
            .height(HEIGHT * 0.8)
            .legend(Legend::default())
            .x_axis_label("t [s]")
            .show(ui, |plot| {
                for (name, values) in &curves {
                    plot.line(line(name, &t, values));
                }
                plot.vline(VLine::new("t", now).color(Color32::from_gray(200)));
            });
    }
}

fn bifurcation_plot(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    outputs: &SceneOutputs,
    index: usize,
    commands: &mut CommandQueue,
) {
    let Some(report) = outputs.report.attractors.get(index) else {
        return;
    };
    if report.alpha_tilde.is_none() {
        ui.weak("No bifurcation diagram: α˜ does not exist (condition (18) fails).");
        return;
    }
    let Some(job) = ctx.derived.bifurcation_for(index) else {
        ui.weak("Bifurcation diagram: computed when the pointer rests.");
        return;
    };
    let alpha_tilde = job.alpha_tilde;
    if job.is_done() {
        ui.label("Critical points on the x' axis against α/α˜ (click to set α)");
    } else {
        ui.label(format!(
            "Critical points on the x' axis against α/α˜: {:.0} % searched",
            100.0 * job.progress()
        ));
    }
    let onset = report.numeric_alpha_onset.map(|onset| onset / alpha_tilde);
    let current = report.alpha_ratio.unwrap_or(report.alpha / alpha_tilde);
    let shown = Plot::new("bifurcation")
        .height(HEIGHT)
        .legend(Legend::default())
        .x_axis_label("α/α˜")
        .y_axis_label("x' [m]")
        .include_x(0.0)
        .include_x(bifurcation::MAX_RATIO)
        .allow_drag(false)
        .show(ui, |plot| {
            for (kind, name, color) in [
                (
                    CriticalKind::Minimum,
                    "minimum",
                    Color32::from_rgb(80, 160, 255),
                ),
                (
                    CriticalKind::Saddle,
                    "saddle",
                    Color32::from_rgb(255, 150, 60),
                ),
                (
                    CriticalKind::Maximum,
                    "maximum",
                    Color32::from_rgb(230, 90, 220),
                ),
            ] {
                let series: Vec<[f64; 2]> = job
                    .points()
                    .iter()
                    .filter(|p| p.kind == kind)
                    .map(|p| [p.ratio, p.x_prime])
                    .collect();
                plot.points(Points::new(name, series).radius(2.5).color(color));
            }
            plot.vline(VLine::new("α˜ (20)", 1.0).color(Color32::from_rgb(255, 110, 100)));
            if let Some(onset) = onset {
                plot.vline(VLine::new("numeric onset", onset).style(LineStyle::dashed_dense()));
            }
            plot.vline(VLine::new("current α", current).color(Color32::from_gray(220)));
        });
    crate::anchors::record(ui, BIFURCATION_ANCHOR, &shown.response);
    let clicked = shown.response.clicked();
    let pointer = shown
        .response
        .interact_pointer_pos()
        .or(shown.response.hover_pos());
    if let Some(pos) = pointer.filter(|_| clicked) {
        let ratio = shown
            .transform
            .value_from_position(pos)
            .x
            .clamp(0.0, bifurcation::MAX_RATIO);
        commands.push(DocumentCommand::edit(DocumentEdit::SetAlpha(
            index,
            ratio * alpha_tilde,
        )));
    }
}
