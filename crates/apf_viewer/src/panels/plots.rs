//! The analysis plots (egui_plot): the Figure 5 cross-section on the selected attractor's x'
//! axis, the bifurcation diagram (click to set α), and the time plots of the current run with
//! the shared timeline cursor. Every curve comes from `apf_core`.

use std::sync::Arc;

use apf_core::analysis::CriticalKind;
use apf_core::analysis::bifurcation::{self, BranchPoint};
use apf_core::analysis::cross_section;
use egui::Color32;
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, Points, VLine};

use crate::app::{App, Command};

use super::scene_with_alpha;

const HEIGHT: f32 = 170.0;
/// A curve's legend name and its values, one per tick.
type NamedSeries = (&'static str, Vec<f64>);
/// Samples of α/α̃ in [0, 1.5] for the bifurcation diagram (step 1.5/40, never exactly 1).
const BIFURCATION_SAMPLES: usize = 41;

fn line(name: &str, xs: &[f64], ys: &[f64]) -> Line<'static> {
    let points: Vec<[f64; 2]> = xs.iter().zip(ys).map(|(x, y)| [*x, *y]).collect();
    Line::new(name.to_owned(), PlotPoints::from(points))
}

/// The plots' section of the side panel.
pub(super) fn ui(ui: &mut egui::Ui, app: &App, commands: &mut Vec<Command>) {
    let Some(outputs) = app.cache.scene.as_ref() else {
        ui.weak("The scene is invalid; nothing to plot.");
        return;
    };
    let index = app.state.slider_attractor;
    if let Some(profile) = cross_section::axis_profile(&outputs.field, index, 400) {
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
    } else {
        ui.weak("Add an attractor (away from the goal) to see its cross-section.");
    }

    bifurcation_plot(ui, app, outputs, index, commands);
    section_plot(ui, app, outputs, commands);

    let run = &outputs.unicycle;
    if run.ticks.len() > 1 {
        ui.label("The unicycle run against time (the cursor is the timeline's time)");
        let t: Vec<f64> = run.ticks.iter().map(|k| k.t).collect();
        let series = |f: &dyn Fn(&apf_core::sim::Tick) -> f64| -> Vec<f64> {
            run.ticks.iter().map(f).collect()
        };
        let goal = outputs.scene.goal.position;
        let plots: [(&str, Vec<NamedSeries>); 3] = [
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
                    (
                        "U_t along the path",
                        series(&|k| outputs.field.value(k.position)),
                    ),
                ],
            ),
        ];
        for (id, curves) in plots {
            Plot::new(id)
                .height(HEIGHT * 0.8)
                .legend(Legend::default())
                .x_axis_label("t [s]")
                .show(ui, |plot| {
                    for (name, values) in &curves {
                        plot.line(line(name, &t, values));
                    }
                    plot.vline(VLine::new("t", app.time).color(Color32::from_gray(200)));
                });
        }
    }
}

/// U_t along the free cross-section line drawn on the canvas.
fn section_plot(
    ui: &mut egui::Ui,
    app: &App,
    outputs: &crate::compute::SceneOutputs,
    commands: &mut Vec<Command>,
) {
    let Some([from, to]) = app.state.section else {
        ui.weak("Draw a cross-section on the canvas (📏 Section in the toolbar, or Shift+drag) to plot U_t along it.");
        return;
    };
    ui.label(format!(
        "U_t along the section A ({:.2}, {:.2}) → B ({:.2}, {:.2}), {:.3} m",
        from.x,
        from.y,
        to.x,
        to.y,
        from.distance(to)
    ));
    if ui.small_button("✖ Clear the section").clicked() {
        commands.push(Command::SetSection(None));
    }
    let profile = cross_section::line_profile(&outputs.field, from, to, 400);
    Plot::new("free_section")
        .height(HEIGHT)
        .x_axis_label("distance from A [m]")
        .show(ui, |plot| {
            plot.line(Line::new("U_t", PlotPoints::from(profile)));
        });
}

fn bifurcation_plot(
    ui: &mut egui::Ui,
    app: &App,
    outputs: &crate::compute::SceneOutputs,
    index: usize,
    commands: &mut Vec<Command>,
) {
    let Some(report) = outputs.report.attractors.get(index) else {
        return;
    };
    let Some(alpha_tilde) = report.alpha_tilde else {
        ui.weak("No bifurcation diagram: α˜ does not exist (condition (18) fails).");
        return;
    };
    // The diagram does not depend on this attractor's own α: key the cached data on the scene
    // with that α left out, so that moving the slider does not recompute it.
    let mut key_scene = outputs.scene.clone();
    if let Some(a) = key_scene.attractors.get_mut(index) {
        a.alpha = None;
        a.alpha_ratio = None;
    }
    let id = egui::Id::NULL.with(("bifurcation", index, key_scene.to_json()));
    let cached: Option<Arc<Vec<BranchPoint>>> = ui.data(|d| d.get_temp(id));
    let points = match cached {
        Some(points) => points,
        None if app.interacting => {
            ui.weak("Bifurcation diagram: computed when the pointer rests.");
            return;
        }
        None => {
            let region = outputs.scene.default_region();
            let computed = Arc::new(bifurcation::bifurcation(
                &outputs.field,
                region,
                index,
                alpha_tilde,
                1.5,
                BIFURCATION_SAMPLES,
                0.3,
            ));
            ui.data_mut(|d| d.insert_temp(id, Arc::clone(&computed)));
            computed
        }
    };
    ui.label("Critical points on the x' axis against α/α˜ (click to set α)");
    let onset = report.numeric_alpha_onset.map(|onset| onset / alpha_tilde);
    let current = report.alpha_ratio.unwrap_or(report.alpha / alpha_tilde);
    let response = Plot::new("bifurcation")
        .height(HEIGHT)
        .legend(Legend::default())
        .x_axis_label("α/α˜")
        .y_axis_label("x' [m]")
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
                let series: Vec<[f64; 2]> = points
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
    let clicked = response.response.clicked();
    let pointer = response
        .response
        .interact_pointer_pos()
        .or(response.response.hover_pos());
    if let Some(pos) = pointer.filter(|_| clicked) {
        let point = response.transform.value_from_position(pos);
        let ratio = point.x.clamp(0.0, 1.5);
        commands.push(Command::Edit {
            scene: Box::new(scene_with_alpha(
                &app.state.scene,
                index,
                ratio * alpha_tilde,
                Some(alpha_tilde),
            )),
            group: None,
        });
    }
}
