//! The analysis plots (egui_plot): the Figure 5 cross-section on the selected attractor's x'
//! axis, the bifurcation diagram (click to set α), U_t along the free cross-section, and the
//! time plots of the current run with the shared timeline cursor. Every curve comes from the
//! derived data; this panel only asks for it and draws it.

use apf_core::analysis::CriticalKind;
use apf_core::analysis::cross_section::AxisProfile;
use apf_core::text::Fixed;
use egui::Color32;
use egui_plot::{
    AxisHints, Corner, GridInput, GridMark, Legend, Line, LineStyle, Plot, PlotPoints, Points,
    VLine,
};

use super::Panel;
use crate::command::{CommandQueue, DocumentCommand, JobCommand, ViewCommand};
use crate::context::ViewerContext;
use crate::derived::{PlotData, SceneOutputs, bifurcation};
use crate::document::DocumentEdit;
use crate::math_text::{MathLabel, body_text};

const HEIGHT: f32 = 170.0;
/// A curve's legend name and its values, one per tick.
type NamedSeries = (&'static str, Vec<f64>);

/// The anchor name of the bifurcation plot (see [`crate::anchors`]).
pub const BIFURCATION_ANCHOR: &str = "bifurcation_plot";

/// `plot` with tick labels wherever they fit, from this many points apart (fading in up to the
/// range's end). egui_plot's defaults (60–80 points across, 20–30 up) suit a wide window: in a
/// 340-point side panel they left one label on a y axis and none, or faint ones, on an x axis.
/// The y axis gets steps of 1, 2 or 5 × 10ᵏ (see [`nice_y_grid`]).
pub fn readable_ticks(plot: Plot<'_>) -> Plot<'_> {
    plot.custom_x_axes(vec![AxisHints::new_x().label_spacing(36.0..=52.0)])
        .custom_y_axes(vec![
            AxisHints::new_y().label_spacing(14.0..=Y_LABEL_POINTS),
        ])
        .y_grid_spacer(nice_y_grid)
        .y_axis_formatter(|mark, _| y_tick_label(mark))
}

/// A y tick's label with the decimals its step needs: one for 0.5 and 0.2, two for 0.05.
/// egui_plot's own rounds the step's decimals, fit for its steps of ten: 0.5 gave none, so the
/// ticks at 0.5 and −0.5 read "0" and "-0".
fn y_tick_label(mark: GridMark) -> String {
    let decimals = if mark.step_size > 0.0 && mark.step_size.is_finite() {
        (-mark.step_size.log10() - 1e-9).ceil().clamp(0.0, 12.0) as usize
    } else {
        0
    };
    // No "-0.0" for a tick at zero.
    let value = if mark.value.abs() < mark.step_size * 1e-6 {
        0.0
    } else {
        mark.value
    };
    format!("{value:.decimals$}")
}

/// How far apart, in points, y tick labels are drawn at full strength.
const Y_LABEL_POINTS: f32 = 20.0;
/// egui_plot's finest grid spacing, in points: what `GridInput::base_step_size` spans.
const GRID_MIN_POINTS: f64 = 8.0;

/// Grid lines and labels at the smallest step of 1, 2 or 5 × 10ᵏ that leaves
/// [`Y_LABEL_POINTS`] between labels. egui_plot's own grid steps by powers of ten only, so a
/// low plot of 2.2–2.7 got 0.1 (too close to label) or 1 (one label).
fn nice_y_grid(input: GridInput) -> Vec<GridMark> {
    let (low, high) = input.bounds;
    let least = input.base_step_size * f64::from(Y_LABEL_POINTS) / GRID_MIN_POINTS;
    if !(least.is_finite() && least > 0.0 && low.is_finite() && high.is_finite()) {
        return Vec::new();
    }
    let step = nice_step_at_least(least);
    let (first, last) = ((low / step).ceil(), (high / step).floor());
    let count = last - first;
    if !count.is_finite() || count >= 1000.0 {
        return Vec::new();
    }
    (0..=count as i64)
        .map(|k| GridMark {
            value: (first + k as f64) * step,
            step_size: step,
        })
        .collect()
}

/// The smallest 1, 2 or 5 × 10ᵏ at least `least` (positive and finite).
fn nice_step_at_least(least: f64) -> f64 {
    let power = 10f64.powf(least.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|step| *step >= least * (1.0 - 1e-12))
        .unwrap_or(10.0 * power)
}

/// A plot of this panel: the wheel scrolls the panel (not the plot), the legend sits in
/// `corner` on a see-through background, in the monospace font (Hack), which sets the tilde of
/// α̃ and x̃' over its letter (egui_plot takes its names as plain strings: no math text), and `reset` (the panel's "Reset the plots" button)
/// brings back the automatic bounds of a plot that was panned or zoomed away.
fn plot(id: &'static str, corner: Corner, reset: bool) -> Plot<'static> {
    let plot = readable_ticks(Plot::new(id)).allow_scroll(false).legend(
        Legend::default()
            .position(corner)
            .background_alpha(0.55)
            .text_style(egui::TextStyle::Monospace),
    );
    if reset { plot.reset() } else { plot }
}

/// The current α as a line that does not read as a grid line: thick, in the highlight colour.
fn current_alpha_line(name: String, x: f64) -> VLine {
    VLine::new(name, x)
        .color(Color32::from_rgb(255, 200, 0))
        .width(2.5)
}

fn line(name: &str, xs: &[f64], ys: &[f64]) -> Line<'static> {
    let points: Vec<[f64; 2]> = xs.iter().zip(ys).map(|(x, y)| [*x, *y]).collect();
    Line::new(name.to_owned(), PlotPoints::from(points))
}

/// The section's title, by which the canvas opens it when a cross-section is drawn.
pub const TITLE: &str = "Plots: cross-section, bifurcation, time";

/// The plots section.
pub struct PlotsPanel;

impl Panel for PlotsPanel {
    fn title(&self) -> &'static str {
        TITLE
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
        let reset = ui
            .small_button("⟲ Reset the plots")
            .on_hover_text("Bring back the whole of every plot (after a drag or a zoom; a double-click resets one plot)")
            .clicked();
        // A section drawn on the canvas is plotted first, where the opened section shows it.
        if plots.section.is_some() {
            section_plot(ui, plots, commands, reset);
        }
        match &plots.axis {
            Some(profile) => axis_plots(ui, index, profile, reset),
            None => {
                ui.weak("Add an attractor (away from the goal) to see its cross-section.");
            }
        }
        bifurcation_plot(ui, ctx, outputs, index, commands, reset);
        if plots.section.is_none() {
            section_plot(ui, plots, commands, reset);
        }
        time_plots(ui, ctx, outputs, plots, reset);
    }
}

fn axis_plots(ui: &mut egui::Ui, index: usize, profile: &AxisProfile, reset: bool) {
    ui.add(MathLabel::new(&format!(
        "Attractor {index}: along x' (goal at 0, attractor at x'_a = {:.3} m)",
        profile.x_prime
    )));
    // U_da rises away from the goal and dips at the attractor: the top left is clear of it.
    plot("cross_section_u", Corner::LeftTop, reset)
        .height(HEIGHT)
        .x_axis_label("x' [m]")
        .show(ui, |plot| {
            plot.line(line("U_da (10)", &profile.x, &profile.u_da));
            plot.line(line("U_t", &profile.x, &profile.u_t).style(LineStyle::dashed_dense()));
            if let Some([x_tilde, _]) = profile.tangency {
                plot.vline(VLine::new("x̃'", x_tilde).color(Color32::from_rgb(90, 200, 120)));
            }
        });
    // −A falls and B is a bump: the bottom left is clear of both.
    plot("cross_section_ab", Corner::LeftBottom, reset)
        .height(HEIGHT)
        .x_axis_label("x' [m]")
        .show(ui, |plot| {
            plot.line(line("−A = −σx' (15)", &profile.x, &profile.minus_a));
            plot.line(line("B at α_a (15)", &profile.x, &profile.b));
            if let Some(b) = &profile.b_at_alpha_tilde {
                plot.line(line("B at α̃", &profile.x, b).style(LineStyle::dashed_loose()));
            }
            if let Some(tangency) = profile.tangency {
                plot.points(Points::new("tangency at x̃'", vec![tangency]).radius(5.0));
            }
        });
}

/// U_t along the free cross-section line drawn on the canvas.
fn section_plot(ui: &mut egui::Ui, plots: &PlotData, commands: &mut CommandQueue, reset: bool) {
    let Some(([from, to], profile)) = &plots.section else {
        ui.add(
            MathLabel::new("Draw a cross-section on the canvas (📏 Section in the toolbar, or Shift+drag) to plot U_t along it.")
                .color(ui.visuals().weak_text_color()),
        );
        return;
    };
    ui.add(MathLabel::new(&format!(
        "U_t along the section A ({}, {}) → B ({}, {}), {:.3} m",
        Fixed(from.x, 2),
        Fixed(from.y, 2),
        Fixed(to.x, 2),
        Fixed(to.y, 2),
        from.distance(*to)
    )));
    if ui.small_button("✖ Clear the section").clicked() {
        commands.push(ViewCommand::SetSection(None));
    }
    plot("free_section", Corner::RightTop, reset)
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
    reset: bool,
) {
    let run = outputs.simulation(apf_core::sim::Model::Unicycle);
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
        plot(id, Corner::RightTop, reset)
            .height(HEIGHT * 0.8)
            .x_axis_label("t [s]")
            .show(ui, |plot| {
                for (name, values) in &curves {
                    plot.line(line(name, &t, values));
                }
                plot.vline(current_alpha_line(format!("t = {now:.2} s"), now));
            });
    }
}

fn bifurcation_plot(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    outputs: &SceneOutputs,
    index: usize,
    commands: &mut CommandQueue,
    reset: bool,
) {
    let Some(report) = outputs.report.attractors.get(index) else {
        return;
    };
    if report.alpha_tilde.is_none() {
        ui.add(
            MathLabel::new("No bifurcation diagram: α̃ does not exist (condition (18) fails).")
                .color(ui.visuals().weak_text_color()),
        );
        return;
    }
    let Some(job) = ctx.derived.bifurcation_for(index) else {
        ui.weak("Bifurcation diagram: computed when the pointer rests.");
        return;
    };
    let alpha_tilde = job.alpha_tilde;
    if job.is_done() {
        ui.add(MathLabel::new(
            "Critical points on the x' axis against α/α̃ (click to set α_a)",
        ));
    } else {
        ui.add(MathLabel::new(&format!(
            "Critical points on the x' axis against α/α̃: {:.0} % searched",
            100.0 * job.progress()
        )));
    }
    let onset = report.numeric_alpha_onset.map(|onset| onset / alpha_tilde);
    let current = report.alpha_ratio.unwrap_or(report.alpha / alpha_tilde);
    // The branches born above α/α̃ = 1 are on the right, and the goal's minimum at x' = 0 at
    // the bottom: the top left is clear.
    let shown = plot("bifurcation", Corner::LeftTop, reset)
        .height(HEIGHT)
        .x_axis_label(body_text(ui, "α/α̃"))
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
            plot.vline(VLine::new("α̃ (20)", 1.0).color(Color32::from_rgb(255, 110, 100)));
            if let Some(onset) = onset {
                plot.vline(VLine::new("numeric onset", onset).style(LineStyle::dashed_dense()));
            }
            plot.vline(current_alpha_line(
                format!("current α/α̃ = {current:.2}"),
                current,
            ));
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_y_grid_steps_by_one_two_or_five_and_leaves_room_for_labels() {
        assert_eq!(nice_step_at_least(0.13), 0.2);
        assert_eq!(nice_step_at_least(0.2), 0.2);
        assert_eq!(nice_step_at_least(3.1), 5.0);
        assert_eq!(nice_step_at_least(6.0), 10.0);
        // 2.2–2.7 m over 80 points: a grid step of 8 points is 0.05, a label needs 0.125.
        let marks = nice_y_grid(GridInput {
            bounds: (2.2, 2.7),
            base_step_size: 0.5 / 80.0 * 8.0,
        });
        let values: Vec<f64> = marks.iter().map(|m| m.value).collect();
        assert_eq!(values.len(), 3, "{values:?}");
        assert!(
            (values[0] - 2.2).abs() < 1e-9 && (values[2] - 2.6).abs() < 1e-9,
            "{values:?}"
        );
        assert!(marks.iter().all(|m| (m.step_size - 0.2).abs() < 1e-12));
        let label = |value, step_size| y_tick_label(GridMark { value, step_size });
        assert_eq!(label(-0.5, 0.5), "-0.5");
        assert_eq!(label(1e-17, 0.5), "0.0");
        assert_eq!(label(2.64, 0.02), "2.64");
        assert_eq!(label(20.0, 10.0), "20");
        assert_eq!(label(0.1, 0.1), "0.1");
        // Degenerate input draws no grid.
        for (bounds, base) in [
            ((0.0, 1.0), 0.0),
            ((f64::NAN, 1.0), 0.1),
            ((0.0, 1e300), 1e-300),
        ] {
            assert!(
                nice_y_grid(GridInput {
                    bounds,
                    base_step_size: base
                })
                .is_empty()
            );
        }
    }
}
