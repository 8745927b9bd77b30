//! The guided lesson: one step of [`crate::lesson::LESSON`] at a time, with its equation, its
//! explanation, where to look, and a task that ticks itself once the live scene satisfies it.
//! Whether it is open and at which step is a setting, so the canvas's halo follows it.

use super::Panel;
use crate::command::{CommandQueue, DocumentCommand, UiCommand};
use crate::context::ViewerContext;
use crate::lesson::{LESSON, LessonContext, LessonState, Task};
use crate::math_text::MathLabel;

/// The lesson section.
pub struct LessonPanel;

impl Panel for LessonPanel {
    fn title(&self) -> &'static str {
        "Lesson: Table 1 step by step"
    }

    fn header_anchor(&self) -> Option<&'static str> {
        Some("lesson_header")
    }

    fn open(&self, ctx: &ViewerContext<'_>) -> Option<bool> {
        Some(ctx.settings.lesson.open)
    }

    fn header_clicked(&self, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        let lesson = ctx.settings.lesson;
        commands.push(UiCommand::Lesson(LessonState {
            open: !lesson.open,
            ..lesson
        }));
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        let current = ctx.settings.lesson.clamped().step;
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
        ui.add(MathLabel::new(lesson.title).strong());
        ui.add(MathLabel::new(lesson.equation));
        ui.add(MathLabel::new(lesson.explanation));
        ui.add(MathLabel::new(&format!(
            "Look at {} (highlighted in yellow-green).",
            lesson.highlight.describe()
        )));
        // A step moved keeps the lesson open; otherwise what the header did this frame stands
        // (the body is still drawn while it folds).
        let mut state = LessonState {
            open: ctx.settings.lesson.open || step != current,
            ..ctx.settings.lesson.at_step(step)
        };
        if lesson.needs_attractor() && ctx.scene().attractors.is_empty() {
            // Nothing on the canvas to look at or drag: say so, with the way back.
            ui.colored_label(
                ui.visuals().warn_fg_color,
                "This step is about the local attractor, and the scene has none: load test 1 \
                 (or add one from the toolbar).",
            );
            if ui.button("Load test1").clicked()
                && let Some(Ok(scene)) = apf_core::presets::preset("paper-test1").map(|p| p.scene())
            {
                commands.push(DocumentCommand::Load(Box::new(scene)));
            }
        } else if let Some(task) = lesson.task {
            task_line(ui, ctx, task, lesson.instruction, &mut state, commands);
        }
        if state != ctx.settings.lesson {
            commands.push(UiCommand::Lesson(state));
        }
    }
}

/// The task's line, ticked when it holds; `state` notes what the task needs remembered
/// ([`LessonState::noting`]).
fn task_line(
    ui: &mut egui::Ui,
    ctx: &ViewerContext<'_>,
    task: Task,
    instruction: &str,
    state: &mut LessonState,
    commands: &mut CommandQueue,
) {
    let done = ctx.outputs().is_some_and(|outputs| {
        let mut context = LessonContext {
            scene: &outputs.scene,
            report: &outputs.report,
            run: outputs.simulation(apf_core::sim::Model::Unicycle),
            raised_above_bound: state.raised_above_bound,
        };
        *state = state.noting(task, &context);
        context.raised_above_bound = state.raised_above_bound;
        task.is_done(&context)
    });
    let instruction = if task == Task::LowerAlphaBelowBound && !state.raised_above_bound {
        "First raise α_a above α̃ (the step before), then bring it back below: the spurious \
         minimum disappears."
    } else {
        instruction
    };
    let (mark, color) = if done {
        ("✔ Done: ", super::widgets::verdict_color(ui, Some(true)))
    } else {
        ("☐ Try it: ", ui.visuals().warn_fg_color)
    };
    ui.add(MathLabel::new(&format!("{mark}{instruction}")).color(color));
    let preset = match task {
        Task::LoadPreset(name) => Some(name),
        Task::RemoveAttractors => Some("paper-test2"),
        Task::SetAlphaRatio(_) | Task::PassOnAttractorSide => Some("paper-test1"),
        Task::RaiseAlphaAboveBound | Task::LowerAlphaBelowBound => None,
    };
    // Named as its button in the Presets section is.
    if let Some(preset) = preset.and_then(apf_core::presets::preset)
        && ui.button(format!("Load {}", preset.short_name())).clicked()
        && let Ok(scene) = preset.scene()
    {
        commands.push(DocumentCommand::Load(Box::new(scene)));
    }
}
