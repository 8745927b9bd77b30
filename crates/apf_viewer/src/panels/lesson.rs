//! The guided lesson panel: one step of [`crate::lesson::LESSON`] at a time, with its equation,
//! its explanation, where to look, and a task that ticks itself once the live scene satisfies it.

use crate::app::{App, Command};
use crate::lesson::{LESSON, LessonContext, LessonState, Task};

use super::notation;

/// The lesson's section of the side panel. The current step is `app.state.lesson`, persisted,
/// and the canvas highlights what the step points at.
pub(super) fn ui(ui: &mut egui::Ui, app: &App, commands: &mut Vec<Command>) {
    let current = app.state.lesson.clamped().step;
    let mut step = current;
    ui.horizontal(|ui| {
        if ui
            .add_enabled(step > 0, egui::Button::new("◀ Back"))
            .clicked()
        {
            step -= 1;
        }
        ui.label(format!("Step {} of {}", step + 1, LESSON.len()));
        let next = ui.add_enabled(step + 1 < LESSON.len(), egui::Button::new("Next ▶"));
        crate::anchors::record(ui, "lesson_next", &next);
        if next.clicked() {
            step += 1;
        }
    });
    let lesson = &LESSON[step];
    ui.strong(notation(lesson.title));
    ui.label(egui::RichText::new(notation(lesson.equation)).monospace());
    ui.label(notation(lesson.explanation));
    ui.label(
        egui::RichText::new(format!(
            "Look at {} (highlighted in magenta).",
            notation(lesson.highlight.describe())
        ))
        .italics(),
    );
    if let Some(task) = lesson.task {
        let done = app.cache.scene.as_ref().is_some_and(|outputs| {
            task.is_done(&LessonContext {
                scene: &outputs.scene,
                report: &outputs.report,
                run: &outputs.unicycle,
            })
        });
        let (mark, color) = if done {
            ("✔ Done: ", egui::Color32::from_rgb(90, 200, 120))
        } else {
            ("☐ Try it: ", ui.visuals().warn_fg_color)
        };
        ui.label(
            egui::RichText::new(format!("{mark}{}", notation(lesson.instruction))).color(color),
        );
        let preset = match task {
            Task::LoadPreset(name) => Some(name),
            Task::RemoveAttractors => Some("paper-test2"),
            Task::SetAlphaRatio(_) | Task::PassOnAttractorSide => Some("paper-test1"),
            Task::RaiseAlphaAboveBound | Task::LowerAlphaBelowBound => None,
        };
        if let Some(name) = preset
            && ui.button(format!("Load {name}")).clicked()
            && let Some(scene) = apf_core::presets::preset(name).and_then(|p| p.scene().ok())
        {
            commands.push(Command::Load(Box::new(scene)));
        }
    }
    if step != current {
        commands.push(Command::Lesson(LessonState { open: true, step }));
    }
}
