//! The simulation section: the model, playback (play/pause, reset, speed), the timeline, the
//! robot's parameters and the outcome with path length and minimum clearance.

use apf_core::sim::{Model, Outcome};
use egui::{Color32, RichText};

use super::number;
use crate::app::{App, Command};

/// Shows the section.
pub(super) fn ui(ui: &mut egui::Ui, app: &mut App, commands: &mut Vec<Command>) {
    ui.horizontal(|ui| {
        ui.label("Model");
        ui.radio_value(&mut app.state.model, Model::Unicycle, "unicycle (22)–(24)")
            .on_hover_text("A differential-drive robot tracking −∇U_t, eqs. (22)–(24)");
        ui.radio_value(&mut app.state.model, Model::Point, "point")
            .on_hover_text("A holonomic point moving along −∇U_t/|∇U_t| with the same speed law");
    });
    let Some(outputs) = app.cache.scene.as_ref() else {
        return;
    };
    let run = outputs.simulation(app.state.model);
    let (word, color) = match run.outcome {
        Outcome::Reached => ("REACHED", Color32::from_rgb(60, 170, 80)),
        Outcome::Stuck => ("STUCK", Color32::from_rgb(210, 140, 30)),
        Outcome::Collision => ("COLLISION", Color32::from_rgb(210, 60, 50)),
        Outcome::Timeout => ("TIMEOUT", Color32::from_rgb(120, 120, 140)),
    };
    ui.horizontal(|ui| {
        egui::Frame::new()
            .fill(color)
            .corner_radius(4.0)
            .inner_margin(egui::Margin::symmetric(8, 3))
            .show(ui, |ui| {
                ui.label(
                    RichText::new(format!("{word} at {:.1} s", run.time))
                        .color(Color32::WHITE)
                        .strong(),
                );
            });
        ui.label(format!("path {:.3} m", run.path_length));
        match run.min_clearance {
            Some(c) => ui.label(format!("min clearance {c:.3} m")),
            None => ui.label("no obstacle"),
        };
    });
    let end = run.time;
    ui.horizontal(|ui| {
        let play = if app.playing { "⏸ Pause" } else { "▶ Play" };
        if ui.button(play).clicked() {
            commands.push(Command::TogglePlay);
        }
        if ui.button("⏮ Reset").clicked() {
            commands.push(Command::ResetPlayback);
        }
        egui::ComboBox::from_label("speed")
            .selected_text(format!("{}×", app.state.speed))
            .show_ui(ui, |ui| {
                for speed in [0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0] {
                    ui.selectable_value(&mut app.state.speed, speed, format!("{speed}×"));
                }
            })
            .response
            .on_hover_text("Playback speed: simulated seconds per real second");
    });
    let mut t = app.time.min(end);
    let r = ui.add(
        egui::Slider::new(&mut t, 0.0..=end.max(1e-6))
            .text("t [s]")
            .max_decimals(2),
    );
    if r.changed() {
        commands.push(Command::Seek(t));
    }
    ui.label(RichText::new("Robot").strong());
    let mut scene = app.state.scene.clone();
    let robot = &mut scene.robot;
    let mut group = None;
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
        let response = number(ui, label, tip, value, speed, range);
        if response.changed() {
            group = Some(response.id);
        }
    }
    ui.horizontal(|ui| {
        ui.label("start heading");
        match robot.heading {
            Some(h) => {
                let mut degrees = h.to_degrees();
                let r = ui.add(egui::DragValue::new(&mut degrees).speed(1.0).suffix("°"));
                if r.changed() {
                    robot.heading = Some(degrees.to_radians());
                    group = Some(r.id);
                }
                if ui
                    .small_button("along −∇U")
                    .on_hover_text("Face −∇U_t at the start")
                    .clicked()
                {
                    robot.heading = None;
                    group = Some(r.id.with("auto"));
                }
            }
            None => {
                ui.weak("along −∇U_t (drag the arrow to set)");
            }
        }
    });
    if group.is_some() {
        commands.push(Command::Edit {
            scene: Box::new(scene),
            group,
        });
    }
}
