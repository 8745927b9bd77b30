//! The simulation section: the model, playback (play/pause, reset, speed), the timeline, the
//! robot's parameters and the outcome with path length and minimum clearance.

use apf_core::sim::{Model, Outcome};
use apf_core::text::Fixed;
use egui::{Color32, RichText};

use super::Panel;
use super::widgets::{checked_number, group as undo_group, number};
use crate::command::{CommandQueue, DocumentCommand, PlaybackCommand};
use crate::context::ViewerContext;
use crate::document::DocumentEdit;
use crate::math_text::body_text;
use crate::settings::SPEEDS;

/// The simulation section.
pub struct SimulationPanel;

impl Panel for SimulationPanel {
    fn title(&self) -> &'static str {
        "Simulation"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        let mut settings = ctx.settings.clone();
        ui.horizontal(|ui| {
            ui.label("Model");
            ui.radio_value(&mut settings.model, Model::Unicycle, "unicycle (22)–(24)")
                .on_hover_text(body_text(
                    ui,
                    "A differential-drive robot tracking −∇U_t, eqs. (22)–(24)",
                ));
            ui.radio_value(&mut settings.model, Model::Point, "point")
                .on_hover_text(body_text(
                    ui,
                    "A holonomic point moving along −∇U_t/|∇U_t| with the same speed law",
                ));
        });
        if ctx.outputs().is_some() {
            outcome(ui, ctx);
            playback(ui, ctx, &mut settings, commands);
            robot(ui, ctx, commands);
        }
        if settings != *ctx.settings {
            commands.push(settings);
        }
    }
}

/// The outcome of the run shown, with its path length and minimum clearance.
fn outcome(ui: &mut egui::Ui, ctx: &ViewerContext<'_>) {
    let Some(outputs) = ctx.outputs() else {
        return;
    };
    let run = outputs.simulation(ctx.settings.model);
    let (word, color) = match run.outcome {
        Outcome::Reached => ("REACHED", Color32::from_rgb(60, 170, 80)),
        Outcome::Stuck => ("STUCK", Color32::from_rgb(210, 140, 30)),
        Outcome::Collision => ("COLLISION", Color32::from_rgb(210, 60, 50)),
        Outcome::Timeout => ("TIMEOUT", Color32::from_rgb(120, 120, 140)),
        Outcome::Running => ("RUNNING…", Color32::from_rgb(70, 110, 170)),
    };
    // The lesson's step on the path points at this badge too: it gets the same halo.
    let highlighted = ctx.settings.lesson.highlight() == Some(crate::lesson::Highlight::Path);
    let halo = if highlighted {
        egui::Stroke::new(3.0, crate::canvas::LESSON_HALO)
    } else {
        egui::Stroke::NONE
    };
    ui.horizontal(|ui| {
        egui::Frame::new()
            .fill(color)
            .stroke(halo)
            .corner_radius(4.0)
            .inner_margin(egui::Margin::symmetric(8, 3))
            .show(ui, |ui| {
                ui.label(
                    // Tenths, but hundredths in the first second (a collision between the
                    // first ticks read "at 0.0 s").
                    RichText::new(format!(
                        "{word} at {} s",
                        Fixed(run.time, if run.time < 1.0 { 2 } else { 1 })
                    ))
                    .color(Color32::WHITE)
                    .strong(),
                );
            });
        ui.label(format!("path {:.3} m", run.path_length));
        match run.min_clearance {
            // A contact ends the run a nanometre into the body: "0.000", not "-0.000".
            Some(c) => ui.label(format!("min clearance {} m", Fixed(c, 3))),
            None => ui.label("no obstacle"),
        };
    });
}

/// Play, pause, reset, the speed and the timeline.
fn playback(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    settings: &mut crate::settings::Settings,
    commands: &mut CommandQueue,
) {
    let end = ctx.simulation_end();
    let playback = ctx.session.playback;
    ui.horizontal_wrapped(|ui| {
        let play = if playback.playing {
            "⏸ Pause"
        } else {
            "▶ Play"
        };
        let play = ui.button(play);
        crate::anchors::record(ui, "play", &play);
        if play.clicked() {
            commands.push(PlaybackCommand::TogglePlay);
        }
        if ui
            .button("⏭ Step")
            .on_hover_text("One control tick forward")
            .clicked()
        {
            commands.push(PlaybackCommand::Step(1.0 / ctx.scene().robot.control_rate));
        }
        if ui.button("⏮ Reset").clicked() {
            commands.push(PlaybackCommand::Reset);
        }
        ui.checkbox(&mut settings.looping, "loop")
            .on_hover_text("Start again from t = 0 at the end");
        egui::ComboBox::from_label("speed")
            .selected_text(format!("{}×", settings.speed))
            .show_ui(ui, |ui| {
                for speed in SPEEDS {
                    ui.selectable_value(&mut settings.speed, speed, format!("{speed}×"));
                }
            })
            .response
            .on_hover_text("Playback speed: simulated seconds per real second");
    });
    let shown = playback.time.min(end);
    let mut t = shown;
    let r = ui.add(
        egui::Slider::new(&mut t, 0.0..=end.max(1e-6))
            .text("t [s]")
            .max_decimals(2),
    );
    // The slider also reports a change when it rounds the value it is shown (the playing clock
    // to 2 decimals): only the user's own input seeks, or Play would stop after one frame.
    let typed = ui.input(|i| {
        i.events.iter().any(|e| {
            matches!(
                e,
                egui::Event::Key { pressed: true, .. } | egui::Event::Text(_)
            )
        })
    });
    let by_user = r.dragged() || r.clicked() || (r.has_focus() && typed);
    if r.changed() && by_user && t != shown {
        commands.push(PlaybackCommand::Seek(t));
    }
}

/// The robot's parameters, eqs. (22)–(24), and its start heading.
fn robot(ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
    ui.label(RichText::new("Robot").strong());
    let mut scene = ctx.scene().clone();
    let robot = &mut scene.robot;
    let mut group = None;
    let mut changed = false;
    for (label, tip, value, speed, range) in [
        (
            "a₀  (24)",
            "Maximum acceleration a₀ of the speed law v = min(a₀t, v₀, √(2a₀d)), m/s²",
            &mut robot.max_acceleration,
            0.005,
            1e-6..=100.0,
        ),
        (
            "v₀  (24)",
            "Maximum speed v₀ of the speed law, m/s",
            &mut robot.max_speed,
            0.005,
            1e-6..=100.0,
        ),
        (
            "K  (22)",
            "Heading gain K of ω = K φ, 1/s",
            &mut robot.heading_gain,
            0.1,
            0.0..=1000.0,
        ),
        (
            "control rate",
            "Control frequency, Hz",
            &mut robot.control_rate,
            1.0,
            0.1..=1000.0,
        ),
        (
            "radius",
            "Radius of the robot's footprint disc, m",
            &mut robot.radius,
            0.005,
            0.0..=10.0,
        ),
        (
            "max time",
            "Simulated time after which the run is a timeout, s",
            &mut robot.max_time,
            1.0,
            0.1..=10000.0,
        ),
    ] {
        if let Some((edited, response)) = number(ui, label, tip, *value, speed, range) {
            *value = edited;
            group = undo_group(&response);
        }
    }
    // Limited sensing (beyond the paper): a range, and noise on what is sensed.
    ui.horizontal(|ui| {
        let mut limited = robot.sensing_range.is_some();
        if ui
            .checkbox(&mut limited, "sensing range")
            .on_hover_text(
                "Limit what the robot knows to the obstacles whose body is within this range \
                 (and the attractors attached to them); off, it knows all, as in the paper",
            )
            .changed()
        {
            robot.sensing_range = limited.then_some(0.4);
            changed = true;
        }
        if let Some(range) = robot.sensing_range {
            let mut edited = range;
            let r = checked_number(ui, &mut edited, "sensing range", 0.01..=100.0, 0.01, " m");
            if r.changed() && edited != range {
                robot.sensing_range = Some(edited);
                group = undo_group(&r);
            }
        }
    });
    if let Some((edited, response)) = number(
        ui,
        "sensor noise",
        "The standard deviation of the error on each sensed obstacle position, drawn afresh at \
         each tick, m (0: exact)",
        robot.sensor_noise,
        0.002,
        0.0..=1.0,
    ) {
        robot.sensor_noise = edited;
        group = undo_group(&response);
    }
    if robot.sensor_noise > 0.0 {
        let mut seed = robot.seed;
        let r = ui
            .horizontal(|ui| {
                ui.label("noise seed");
                ui.add(egui::DragValue::new(&mut seed).speed(1.0))
            })
            .inner
            .on_hover_text("The seed of the noise: the same seed gives the same run, bit for bit");
        if r.changed() && seed != robot.seed {
            robot.seed = seed;
            group = undo_group(&r);
        }
    }
    ui.horizontal(|ui| {
        ui.label("start heading");
        match robot.heading {
            Some(h) => {
                let mut degrees = h.to_degrees();
                let r = checked_number(ui, &mut degrees, "start heading", -1e4..=1e4, 1.0, "°");
                if r.changed() {
                    robot.heading = Some(degrees.to_radians());
                    group = undo_group(&r);
                }
                if ui
                    .small_button("along −∇U")
                    .on_hover_text(body_text(ui, "Face −∇U_t at the start"))
                    .clicked()
                {
                    robot.heading = None;
                    group = None;
                    changed = true;
                }
            }
            None => {
                ui.add(
                    crate::math_text::MathLabel::new("along −∇U_t (drag the arrow to set)")
                        .color(ui.visuals().weak_text_color()),
                );
            }
        }
    });
    if group.is_some() || changed {
        commands.push(DocumentCommand::Edit {
            edit: DocumentEdit::Replace(Box::new(scene)),
            group,
        });
    }
}
