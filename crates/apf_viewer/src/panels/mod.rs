//! The panels around the canvas: the toolbar, the status bar, the side panel (the α_a slider,
//! presets, parameters, Table 1, simulation, scene I/O) and the paste window. Each returns the
//! [`Command`]s it wants; none edits the scene directly.

pub mod alpha_slider;
mod lesson;
mod parameters;
mod plots;
mod scene_io;
mod simulation;
mod sweep;
mod table1;

use apf_core::analysis::LevelSpacing;
use egui::{Color32, RichText};

use crate::app::{App, Command};
use crate::compute::HeatScale;
use crate::lesson::{Highlight, LessonState};

/// Text from the core in the paper's notation, made drawable: egui does not compose combining
/// marks, so the combining tilde of α̃ becomes the spacing tilde (α˜).
pub(crate) fn notation(text: &str) -> String {
    text.replace('\u{303}', "\u{2dc}")
}

/// A labelled number with its tooltip; the value can be dragged or typed exactly.
/// Returns whether it changed.
pub(crate) fn number(
    ui: &mut egui::Ui,
    label: &str,
    tooltip: &str,
    value: &mut f64,
    speed: f64,
    range: std::ops::RangeInclusive<f64>,
) -> egui::Response {
    ui.horizontal(|ui| {
        let name = ui.label(label).on_hover_text(tooltip);
        ui.add(
            egui::DragValue::new(value)
                .speed(speed)
                .range(range)
                .max_decimals(6),
        )
        .labelled_by(name.id)
        .on_hover_text(tooltip)
    })
    .inner
}

/// The toolbar above the canvas.
pub fn toolbar(ui: &mut egui::Ui, app: &mut App) -> Vec<Command> {
    let mut commands = Vec::new();
    egui::Panel::top("toolbar").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.strong("APF Lab");
            ui.separator();
            if ui
                .button("⛶ Fit")
                .on_hover_text("Fit the view to the scene")
                .clicked()
            {
                commands.push(Command::Fit);
            }
            let at = app.transform.map_or(app.state.scene.goal.position, |t| {
                t.to_world(t.rect.center())
            });
            if ui
                .button("+ Obstacle")
                .on_hover_text("Add an obstacle at the view centre (or right-click the canvas)")
                .clicked()
            {
                commands.push(Command::AddObstacle(at));
            }
            if ui
                .button("+ Attractor")
                .on_hover_text(
                    "Add a local attractor at the view centre (or right-click the canvas)",
                )
                .clicked()
            {
                commands.push(Command::AddAttractor(at));
            }
            if ui
                .add_enabled(app.selection.is_some(), egui::Button::new("🗑 Delete"))
                .on_hover_text("Delete the selected obstacle or attractor (Delete key)")
                .clicked()
                && let Some(selection) = app.selection
            {
                commands.push(Command::Delete(selection));
            }
            ui.separator();
            if ui
                .add_enabled(app.history.can_undo(), egui::Button::new("⟲ Undo"))
                .on_hover_text("Ctrl+Z")
                .clicked()
            {
                commands.push(Command::Undo);
            }
            if ui
                .add_enabled(app.history.can_redo(), egui::Button::new("⟳ Redo"))
                .on_hover_text("Ctrl+Shift+Z")
                .clicked()
            {
                commands.push(Command::Redo);
            }
            ui.separator();
            let drawing = app.canvas.tool == crate::canvas::Tool::Section;
            if ui
                .selectable_label(drawing, "📏 Section")
                .on_hover_text("Drag on the canvas to draw a cross-section line (or Shift+drag); U_t along it is in Plots")
                .clicked()
            {
                app.canvas.tool = if drawing {
                    crate::canvas::Tool::Move
                } else {
                    crate::canvas::Tool::Section
                };
            }
            ui.menu_button("Layers", |ui| {
                let l = &mut app.state.layers;
                ui.checkbox(&mut l.heatmap, "Heatmap of U_t");
                ui.checkbox(&mut l.isolines, "Isolines");
                ui.checkbox(&mut l.streamlines, "Streamlines of −∇U_t");
                ui.checkbox(&mut l.obstacles, "Obstacles and R_o*");
                ui.checkbox(&mut l.attractors, "Attractors and R_a*");
                ui.checkbox(&mut l.goal_start, "Goal and start");
                ui.checkbox(&mut l.robot, "Robot path and footprint");
                ui.checkbox(&mut l.holonomic, "Holonomic path");
                ui.checkbox(&mut l.critical_points, "Critical points");
                ui.checkbox(&mut l.axis, "x' axis and x˜'");
            });
            egui::ComboBox::from_label("heatmap")
                .selected_text(match app.state.heat_scale {
                    HeatScale::Clamped => "clamped",
                    HeatScale::Log => "log",
                })
                .show_ui(ui, |ui| {
                    ui.selectable_value(
                        &mut app.state.heat_scale,
                        HeatScale::Clamped,
                        "Clamped (85th percentile)",
                    );
                    ui.selectable_value(&mut app.state.heat_scale, HeatScale::Log, "Logarithmic");
                });
            let name = ui.label("Isolines");
            ui.add(egui::DragValue::new(&mut app.state.isoline_count).range(0..=80))
                .labelled_by(name.id)
                .on_hover_text("The number of isolines");
            egui::ComboBox::from_label("spacing")
                .selected_text(match app.state.level_spacing {
                    LevelSpacing::Linear => "linear",
                    LevelSpacing::Quantile => "quantile",
                    LevelSpacing::Log => "log",
                })
                .show_ui(ui, |ui| {
                    ui.selectable_value(
                        &mut app.state.level_spacing,
                        LevelSpacing::Quantile,
                        "Quantile: equal areas, detail where it matters",
                    );
                    ui.selectable_value(
                        &mut app.state.level_spacing,
                        LevelSpacing::Log,
                        "Log: dense near the minimum",
                    );
                    ui.selectable_value(
                        &mut app.state.level_spacing,
                        LevelSpacing::Linear,
                        "Linear",
                    );
                });
        });
    });
    commands
}

/// The status bar: cursor position, U_t and |∇U_t|, timing, and the current message.
pub fn status_bar(ui: &mut egui::Ui, app: &mut App) -> Vec<Command> {
    egui::Panel::bottom("status").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            match (app.hover_world, app.cache.scene.as_ref()) {
                (Some(p), Some(outputs)) => {
                    let sample = outputs.field.sample(p);
                    ui.monospace(format!(
                        "x = ({:+.3}, {:+.3}) m   U_t = {:.5}   |∇U_t| = {:.5}",
                        p.x,
                        p.y,
                        sample.value,
                        sample.gradient.length()
                    ));
                }
                _ => {
                    ui.monospace("hover the canvas for x, U_t and |∇U_t|");
                }
            }
            ui.separator();
            let f = &app.frame;
            ui.weak(format!(
                "compute {:.1} ms (median {:.1})  {:.0} fps  grid {}×{}",
                f.compute_ms,
                f.median_compute_ms(),
                f.fps(),
                f.grid_nodes[0],
                f.grid_nodes[1]
            ));
            if !app.cache.onset_done() {
                ui.separator();
                ui.spinner();
                ui.weak("numeric onset…");
            }
        });
        if let Some(outputs) = &app.cache.scene {
            let incomplete: Vec<String> = outputs
                .report
                .attractors
                .iter()
                .enumerate()
                .filter(|(_, a)| a.numeric_onset_incomplete)
                .map(|(i, _)| format!("x_a[{i}]"))
                .collect();
            if !outputs.report.critical_points_complete {
                ui.colored_label(
                    Color32::from_rgb(240, 190, 80),
                    "⚠ the critical-point search ran out of its work budget: points may be missing",
                );
            }
            if !incomplete.is_empty() {
                ui.colored_label(
                    Color32::from_rgb(240, 190, 80),
                    format!(
                        "⚠ numeric onset not known (work budget spent) for {}",
                        incomplete.join(", ")
                    ),
                );
            }
        }
        if let Some(error) = app.error.clone() {
            ui.horizontal(|ui| {
                ui.colored_label(Color32::from_rgb(255, 110, 100), format!("⚠ {error}"));
                if ui.small_button("✖").on_hover_text("Dismiss").clicked() {
                    app.error = None;
                }
            });
        }
        if let Some(notice) = app.notice.clone() {
            ui.horizontal(|ui| {
                ui.colored_label(Color32::from_rgb(255, 210, 90), format!("ℹ {notice}"));
                if ui.small_button("✖").on_hover_text("Dismiss").clicked() {
                    app.notice = None;
                }
            });
        }
    });
    Vec::new()
}

/// A copy of `scene` with attractor `index` at intensity `alpha`, kept in the form the scene
/// gives it (`alpha_ratio` when α̃ exists, otherwise an absolute `alpha`).
pub(crate) fn scene_with_alpha(
    scene: &apf_core::Scene,
    index: usize,
    alpha: f64,
    alpha_tilde: Option<f64>,
) -> apf_core::Scene {
    let mut scene = scene.clone();
    if let Some(a) = scene.attractors.get_mut(index) {
        match (a.alpha_ratio, alpha_tilde) {
            (Some(_), Some(bound)) if bound > 0.0 => a.alpha_ratio = Some(alpha / bound),
            _ => {
                a.alpha = Some(alpha);
                a.alpha_ratio = None;
            }
        }
    }
    scene
}

/// The side panel with every section.
pub fn side_panel(ui: &mut egui::Ui, app: &mut App) -> Vec<Command> {
    let mut commands = Vec::new();
    egui::Panel::right("side")
        .resizable(true)
        .default_size(380.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                alpha_section(ui, app, &mut commands);
                let lesson_state = app.state.lesson;
                let lesson = egui::CollapsingHeader::new("Lesson: Table 1 step by step")
                    .open(Some(lesson_state.open))
                    .show(ui, |ui| lesson::ui(ui, app, &mut commands));
                crate::anchors::record(ui, "lesson_header", &lesson.header_response);
                if lesson.header_response.clicked() {
                    commands.push(Command::Lesson(LessonState {
                        open: !lesson_state.open,
                        ..lesson_state
                    }));
                }
                egui::CollapsingHeader::new("Plots: cross-section, bifurcation, time")
                    .default_open(false)
                    .show(ui, |ui| plots::ui(ui, app, &mut commands));
                let sweep = egui::CollapsingHeader::new("Sweep: a family of runs")
                    .default_open(false)
                    .show(ui, |ui| sweep::ui(ui, app, &mut commands));
                crate::anchors::record(ui, "sweep_header", &sweep.header_response);
                egui::CollapsingHeader::new("Presets")
                    .default_open(true)
                    .show(ui, |ui| scene_io::presets(ui, &mut commands));
                egui::CollapsingHeader::new("Simulation")
                    .default_open(true)
                    .show(ui, |ui| simulation::ui(ui, app, &mut commands));
                egui::CollapsingHeader::new("Table 1 checklist")
                    .default_open(true)
                    .show(ui, |ui| {
                        table1::ui(ui, app);
                        ui.separator();
                        ui.strong("Per attractor");
                        table1::per_attractor(ui, app);
                    });
                egui::CollapsingHeader::new("Parameters")
                    .default_open(false)
                    .show(ui, |ui| parameters::ui(ui, app, &mut commands));
                egui::CollapsingHeader::new("Scene file and sharing")
                    .default_open(true)
                    .show(ui, |ui| scene_io::io(ui, app, &mut commands));
            });
        });
    commands
}

fn alpha_section(ui: &mut egui::Ui, app: &mut App, commands: &mut Vec<Command>) {
    ui.heading("Local attractor intensity");
    let Some(outputs) = app.cache.scene.as_ref() else {
        return;
    };
    let reports = &outputs.report.attractors;
    if reports.is_empty() {
        ui.label("The scene has no local attractor. Add one with “+ Attractor” or a right-click on the canvas.");
        ui.separator();
        return;
    }
    if reports.len() > 1 {
        egui::ComboBox::from_label("plots and x' axis for")
            .selected_text(format!("a{}", app.state.slider_attractor))
            .show_ui(ui, |ui| {
                for i in 0..reports.len() {
                    ui.selectable_value(&mut app.state.slider_attractor, i, format!("a{i}"));
                }
            });
    }
    let highlighted = app.state.lesson.highlight() == Some(Highlight::AlphaBand);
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
                attractor_slider(ui, app, report, index, commands);
            }
        });
    let spurious = outputs.report.spurious_minima;
    if spurious == 0 {
        ui.colored_label(
            Color32::from_rgb(120, 220, 120),
            "No spurious minimum in U_t.",
        );
    } else {
        ui.colored_label(
            Color32::from_rgb(255, 110, 100),
            format!("{spurious} spurious local minimum(s) in U_t."),
        );
        if let Some(message) = interaction_flag(&outputs.report) {
            ui.colored_label(Color32::from_rgb(255, 110, 100), message);
        }
    }
    ui.separator();
}

/// The flag for a spurious minimum that the single-attractor bound does not explain: several
/// attractors, each below its own α̃, and still a spurious minimum found numerically.
pub fn interaction_flag(report: &apf_core::analysis::AnalysisReport) -> Option<String> {
    let all_below = report
        .attractors
        .iter()
        .all(|a| a.alpha_ratio.is_some_and(|r| r < 1.0));
    (report.attractors.len() > 1 && all_below && report.spurious_minima > 0).then(|| {
        format!(
            "⚠ The bound is derived for one attractor; a spurious minimum exists here. Every attractor is below its own α˜, so the minimum comes from their interaction (found by the critical-point search; {} spurious).",
            report.spurious_minima
        )
    })
}

/// One attractor's line (α_a, α/α̃) and its slider with its own α̃ mark and band.
fn attractor_slider(
    ui: &mut egui::Ui,
    app: &App,
    report: &apf_core::analysis::AttractorReport,
    index: usize,
    commands: &mut Vec<Command>,
) {
    ui.horizontal(|ui| {
        let name = if index == 0 && app.state.scene.attractors.len() == 1 {
            "α_a  (5)".to_owned()
        } else {
            format!("a{index}: α_a  (5)")
        };
        ui.label(RichText::new(name).strong())
            .on_hover_text("The depth α_a of the local attractor's negative Gaussian, eq. (5)");
        ui.monospace(format!("= {:.5}", report.alpha));
        match report.alpha_ratio {
            Some(ratio) => {
                let color = if ratio < 1.0 {
                    Color32::from_rgb(120, 220, 120)
                } else {
                    Color32::from_rgb(255, 110, 100)
                };
                ui.colored_label(color, format!("α/α˜ = {ratio:.3}"));
            }
            None => {
                ui.weak("α/α˜: no bound");
            }
        }
    });
    let sigma = app.state.scene.goal.sigma;
    if let Some(alpha) = alpha_slider::ui(ui, report, index, sigma) {
        commands.push(Command::Edit {
            scene: Box::new(scene_with_alpha(
                &app.state.scene,
                index,
                alpha,
                report.alpha_tilde,
            )),
            group: Some(egui::Id::NULL.with(("alpha_slider", index))),
        });
    }
    if report.alpha_tilde.is_none() {
        ui.colored_label(
            Color32::from_rgb(255, 170, 90),
            format!(
                "No bound α˜: condition (18) fails. The attractor is x'_a = {:.4} m from the goal, not above √(27/(4γ_a)) = {:.4} m, so the cubic (17) has one real root. Move it away from the goal or raise γ_a.",
                report.x_prime, report.condition_18_limit
            ),
        );
    }
}

/// The paste window, when open.
pub fn paste_window(ctx: &egui::Context, app: &mut App) -> Vec<Command> {
    let mut commands = Vec::new();
    let mut open = app.paste.is_some();
    if let Some(text) = app.paste.as_mut() {
        egui::Window::new("Paste scene JSON")
            .open(&mut open)
            .default_width(420.0)
            .show(ctx, |ui| {
                ui.label("Paste a scene file (the schema of `apf preset`), then load it.");
                egui::ScrollArea::vertical()
                    .max_height(300.0)
                    .show(ui, |ui| {
                        ui.add(
                            egui::TextEdit::multiline(text)
                                .code_editor()
                                .desired_rows(12)
                                .desired_width(f32::INFINITY),
                        );
                    });
                if ui.button("Load").clicked() {
                    commands.push(Command::LoadText(text.clone()));
                }
            });
    }
    if !open {
        app.paste = None;
    }
    commands
}
