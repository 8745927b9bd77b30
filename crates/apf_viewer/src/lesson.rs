//! The guided lesson: the paper's Table 1 step by step on the live scene, then its three tests as
//! short experiments. Pure data and checks (no egui); `panels::lesson` draws it and names, in
//! words, what [`LessonStep::highlight`] points at.

use apf_core::Scene;
use apf_core::analysis::AnalysisReport;
use apf_core::sim::{self, Outcome, Side, Simulation};
use serde::{Deserialize, Serialize};

/// Where the learner is: whether the lesson is open, and at which step of [`LESSON`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct LessonState {
    /// Whether the lesson section is open (the canvas highlights only then).
    pub open: bool,
    /// The step, from 0.
    pub step: usize,
    /// Whether the learner has raised α_a above α̃ in this lesson (the task of step 8, "The
    /// bound α̃"): bringing it back below is the next step's task, which an α_a that was never
    /// raised does not complete.
    pub raised_above_bound: bool,
}

impl LessonState {
    /// The same state with `step` inside the lesson.
    pub fn clamped(self) -> Self {
        Self {
            step: self.step.min(LESSON.len() - 1),
            ..self
        }
    }

    /// The highlight of the current step, when the lesson is open.
    pub fn highlight(self) -> Option<Highlight> {
        self.open.then(|| LESSON[self.clamped().step].highlight)
    }

    /// The state moved to `step`: arriving at the step that asks to raise α_a above α̃, or at
    /// one before it, forgets that it was raised, so that the next step asks for it afresh.
    pub fn at_step(self, step: usize) -> Self {
        let raise = LESSON
            .iter()
            .position(|s| s.task == Some(Task::RaiseAlphaAboveBound));
        let forget = step != self.step && raise.is_some_and(|raise| step <= raise);
        Self {
            step,
            raised_above_bound: self.raised_above_bound && !forget,
            ..self
        }
    }

    /// The state after a frame of `task` on `context`: on the steps that raise α_a above α̃ and
    /// bring it back, α_a above the bound with its spurious minimum is remembered.
    pub fn noting(self, task: Task, context: &LessonContext<'_>) -> Self {
        let watched = matches!(
            task,
            Task::RaiseAlphaAboveBound | Task::LowerAlphaBelowBound
        );
        Self {
            raised_above_bound: self.raised_above_bound
                || (watched && Task::RaiseAlphaAboveBound.is_done(context)),
            ..self
        }
    }
}

/// What the canvas or the side panel emphasises during a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Highlight {
    /// The goal and its quadratic bowl.
    Goal,
    /// The obstacles' physical discs.
    Obstacles,
    /// The obstacles' active regions R_o*.
    ObstacleActiveRegion,
    /// The attractors.
    Attractors,
    /// The x' axis from the goal through each attractor, with x̃.
    Axis,
    /// The α_a slider and its band above α̃.
    AlphaBand,
    /// The attractors' active regions R_a*.
    AttractorActiveRegion,
    /// The critical points.
    CriticalPoints,
    /// The robot's path.
    Path,
}

/// Something the learner is asked to do; the step is complete once it holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Task {
    /// Raise attractor 0 above α̃ until the search finds a spurious minimum.
    RaiseAlphaAboveBound,
    /// Bring attractor 0 back below α̃, with no spurious minimum left.
    LowerAlphaBelowBound,
    /// Load the named preset.
    LoadPreset(&'static str),
    /// Reach the goal passing the first obstacle on the attractor's side.
    PassOnAttractorSide,
    /// Delete every attractor and reach the goal on the other side.
    RemoveAttractors,
    /// Set attractor 0 to about this fraction of α̃ (±0.05) and reach the goal.
    SetAlphaRatio(f64),
}

/// One step of the lesson.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LessonStep {
    /// A short title.
    pub title: &'static str,
    /// The equation it uses, in readable notation, with its number.
    pub equation: &'static str,
    /// One or two sentences.
    pub explanation: &'static str,
    /// What to emphasise.
    pub highlight: Highlight,
    /// What to do, if the step teaches by doing.
    pub task: Option<Task>,
    /// The instruction for the task, in words.
    pub instruction: &'static str,
}

impl LessonStep {
    /// Whether the step is about an attractor (what it highlights or asks), so that a scene
    /// without one cannot show or do it.
    pub fn needs_attractor(&self) -> bool {
        matches!(
            self.highlight,
            Highlight::Attractors
                | Highlight::Axis
                | Highlight::AlphaBand
                | Highlight::AttractorActiveRegion
        ) || matches!(
            self.task,
            Some(
                Task::RaiseAlphaAboveBound
                    | Task::LowerAlphaBelowBound
                    | Task::SetAlphaRatio(_)
                    | Task::PassOnAttractorSide
            )
        )
    }
}

/// The lesson, in order: Table 1's steps, then tests 1 to 3.
pub const LESSON: &[LessonStep] = &[
    LessonStep {
        title: "1–2. The goal and σ",
        equation: "U_d(x) = ½ σ ‖x − x_d‖²   (1)",
        explanation: "The goal x_d is the bottom of a quadratic bowl; σ sets how steep it is. Alone, −∇U_d points straight at the goal from everywhere.",
        highlight: Highlight::Goal,
        task: Some(Task::LoadPreset("paper-test1")),
        instruction: "Load the preset test1 (paper-test1) to start from the paper's layout.",
    },
    LessonStep {
        title: "3–4. The obstacle",
        equation: "U_o(x) = β_o exp(−γ_o/2 ‖x − x_o‖²)   (2)",
        explanation: "Each obstacle adds a Gaussian hill of height β_o and decay γ_o. The paper picks γ_o = 80.35 so that |∇U_o| at 0.25 m is 30% of its peak.",
        highlight: Highlight::Obstacles,
        task: None,
        instruction: "",
    },
    LessonStep {
        title: "5. The active region R_o*",
        equation: "R_o* = [−W₋₁(−s_ε² / (β_o² γ_o)) / γ_o]^½   (3)",
        explanation: "Beyond R_o* the obstacle's gradient is below the zero threshold s_ε: there U_o ≈ 0. The lower Lambert branch W₋₁ picks the radius beyond the gradient peak.",
        highlight: Highlight::ObstacleActiveRegion,
        task: None,
        instruction: "",
    },
    LessonStep {
        title: "6–7. The attractor and condition (18)",
        equation: "U_a(x) = −α_a exp(−γ_a/2 ‖x − x_a‖²)   (5);   x'_a > √(27 / (4γ_a))   (18)",
        explanation: "The local attractor is a Gaussian dip placed outside U_o*. On the axis x' from the goal through it, condition (18) makes the cubic (17) have three real roots, so that a bound on α_a exists.",
        highlight: Highlight::Axis,
        task: None,
        instruction: "",
    },
    LessonStep {
        title: "8. The bound α̃",
        equation: "x̃' = ⅔ x'_a [cos((θ + 4π)/3) + 1],  θ = arccos(27/(2γ_a x'_a²) − 1)   (19);   α̃ = −σ x̃' / (γ_a (x̃' − x'_a) e^{−γ_a (x̃' − x'_a)²/2})   (20)",
        explanation: "At α_a = α̃ the curves −A = −σx' and B of eq. (15) touch at x̃': a saddle-node. Above it a local minimum and a saddle appear near the attractor.",
        highlight: Highlight::AlphaBand,
        task: Some(Task::RaiseAlphaAboveBound),
        instruction: "Drag α_a above α̃ (into the tinted band) and watch a minimum and a saddle appear on the canvas.",
    },
    LessonStep {
        title: "8. Choose α_a < α̃",
        equation: "α_a < α̃",
        explanation: "Below the bound the attractor bends the field without trapping the robot. The paper takes α_a = 0.8 α̃.",
        highlight: Highlight::AlphaBand,
        task: Some(Task::LowerAlphaBelowBound),
        instruction: "Bring α_a back below α̃: the spurious minimum disappears.",
    },
    LessonStep {
        title: "9. ε̃ and condition (8)",
        equation: "ε̃ = 0 if x_a x_d ∩ U_o* = ∅, else ε = x'_a − x̃'   (21);   ‖x_a − x_o‖ > R_o* + ε̃   (8)",
        explanation: "The saddle sits ε before the attractor on the axis. If the segment to the goal crosses an obstacle's active region, the attractor must keep ε further away so the saddle stays out of it.",
        highlight: Highlight::ObstacleActiveRegion,
        task: None,
        instruction: "",
    },
    LessonStep {
        title: "10. R_a* and condition (9)",
        equation: "R_a* = [−W₋₁(−s_ε² / (α_a² γ_a)) / γ_a]^½   (6);   ‖x_a − x_d‖ ≥ R_a*   (9)",
        explanation: "The attractor's own active region must not reach the goal, or it would move the global minimum.",
        highlight: Highlight::AttractorActiveRegion,
        task: None,
        instruction: "",
    },
    LessonStep {
        title: "11. The total field",
        equation: "U_t = U_d + ΣU_o + ΣU_a   (7)",
        explanation: "The critical-point search checks U_t itself, obstacles included: one minimum at the goal, the obstacle's maximum and its classical saddle, and no spurious minimum.",
        highlight: Highlight::CriticalPoints,
        task: None,
        instruction: "",
    },
    LessonStep {
        title: "Test 1: the attractor's side",
        equation: "ω = Kφ   (22);   v_d = −∇U_t   (23);   v = min(a₀t, v₀, √(2a₀d))   (24)",
        explanation: "The robot tracks −∇U_t. With the attractor at (0.64, −0.46) it passes the obstacle on the attractor's side.",
        highlight: Highlight::Path,
        task: Some(Task::PassOnAttractorSide),
        instruction: "Keep test1 (or try test1-ys010 and test1-ys015, y_s = 0.10 and 0.15): the path must reach the goal on the attractor's side.",
    },
    LessonStep {
        title: "Test 2: without the attractor",
        equation: "U_t = U_d + U_o",
        explanation: "Remove the attractor and the same start passes on the other side, with a sharper swerve.",
        highlight: Highlight::Path,
        task: Some(Task::RemoveAttractors),
        instruction: "Select the attractor and press Delete (or load the preset test2).",
    },
    LessonStep {
        title: "Test 3: the intensity",
        equation: "α_a = 0.9, 0.6, 0.4 α̃",
        explanation: "Lower intensities still guide the robot to the attractor's side; near α̃ the path bends hardest near x̃.",
        highlight: Highlight::AlphaBand,
        task: Some(Task::SetAlphaRatio(0.4)),
        instruction: "Load test1 again and set α_a to 0.4 α̃ with the slider.",
    },
];

/// What the task checks see: the live scene, its analysis and its unicycle run.
pub struct LessonContext<'a> {
    /// The scene.
    pub scene: &'a Scene,
    /// Its analysis.
    pub report: &'a AnalysisReport,
    /// Its unicycle run.
    pub run: &'a Simulation,
    /// [`LessonState::raised_above_bound`].
    pub raised_above_bound: bool,
}

impl Highlight {
    /// Where to look, in words.
    pub fn describe(self) -> &'static str {
        match self {
            Self::Goal => "the goal x_d (the white star) and the bowl of isolines around it",
            Self::Obstacles => "the obstacle's disc and the hill of isolines around it",
            Self::ObstacleActiveRegion => "the red dashed circle R_o* around the obstacle",
            Self::Attractors => "the attractor's magenta diamond",
            Self::Axis => {
                "the dashed magenta x' axis from the goal through the attractor, with x̃' marked by a tick"
            }
            Self::AlphaBand => "the α_a slider: the α̃ mark and the tinted band above it",
            Self::AttractorActiveRegion => "the dotted magenta circle R_a* around the attractor",
            Self::CriticalPoints => "the critical-point markers (minimum, saddle, maximum)",
            Self::Path => "the robot's path and the outcome badge",
        }
    }
}

fn passing_side(context: &LessonContext<'_>) -> Option<Side> {
    let scene = context.scene;
    let obstacle = scene.obstacles.first()?;
    sim::passing_side(
        context.run.ticks.iter().map(|t| t.position),
        &obstacle.shape,
        scene.robot.start,
        scene.goal.position,
    )
}

impl Task {
    /// Whether the task holds for this state.
    pub fn is_done(self, context: &LessonContext<'_>) -> bool {
        let ratio = context
            .report
            .attractors
            .first()
            .and_then(|a| a.alpha_ratio);
        match self {
            Self::RaiseAlphaAboveBound => {
                ratio.is_some_and(|r| r > 1.0) && context.report.spurious_minima > 0
            }
            Self::LowerAlphaBelowBound => {
                context.raised_above_bound
                    && ratio.is_some_and(|r| r < 1.0)
                    && context.report.spurious_minima == 0
            }
            Self::LoadPreset(name) => apf_core::presets::preset(name)
                .and_then(|p| p.scene().ok())
                .is_some_and(|scene| &scene == context.scene),
            Self::PassOnAttractorSide => {
                let scene = context.scene;
                let (Some(obstacle), Some(attractor)) =
                    (scene.obstacles.first(), scene.attractors.first())
                else {
                    return false;
                };
                let attractor_side = sim::side_of(
                    attractor.position,
                    obstacle.position(),
                    scene.robot.start,
                    scene.goal.position,
                );
                context.run.outcome == Outcome::Reached
                    && attractor_side.is_some()
                    && passing_side(context) == attractor_side
            }
            Self::RemoveAttractors => {
                context.scene.attractors.is_empty()
                    && context.run.outcome == Outcome::Reached
                    && passing_side(context) == Some(Side::Left)
            }
            Self::SetAlphaRatio(target) => {
                ratio.is_some_and(|r| (r - target).abs() <= 0.05)
                    && context.run.outcome == Outcome::Reached
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use apf_core::analysis::{self, AnalysisOptions};
    use apf_core::sim::Model;
    use apf_core::{Field, presets};

    fn context_check(scene: &Scene, task: Task) -> bool {
        check_after_raising(scene, task, true)
    }

    fn check_after_raising(scene: &Scene, task: Task, raised_above_bound: bool) -> bool {
        let field = Field::new(scene).expect("valid");
        let report = analysis::analyze(
            scene,
            AnalysisOptions {
                onset: None,
                ..Default::default()
            },
        )
        .expect("valid");
        let run = sim::simulate(&field, &scene.robot, Model::Unicycle);
        task.is_done(&LessonContext {
            scene,
            report: &report,
            run: &run,
            raised_above_bound,
        })
    }

    fn preset(name: &str) -> Scene {
        presets::preset(name)
            .expect("preset")
            .scene()
            .expect("valid")
    }

    #[test]
    fn raising_alpha_is_noted_on_its_two_steps_and_forgotten_on_going_back() {
        let raise = LESSON
            .iter()
            .position(|s| s.task == Some(Task::RaiseAlphaAboveBound))
            .expect("a step");
        let above = preset("paper-fig2b-local-minimum");
        let field = Field::new(&above).expect("valid");
        let report = analysis::analyze(
            &above,
            AnalysisOptions {
                onset: None,
                ..Default::default()
            },
        )
        .expect("valid");
        let run = sim::simulate(&field, &above.robot, Model::Unicycle);
        let context = LessonContext {
            scene: &above,
            report: &report,
            run: &run,
            raised_above_bound: false,
        };
        let at_lower = LessonState {
            open: true,
            step: raise + 1,
            raised_above_bound: false,
        };
        // Raised while on the step that brings it back counts; elsewhere it is not watched.
        let noted = at_lower.noting(Task::LowerAlphaBelowBound, &context);
        assert!(noted.raised_above_bound);
        assert!(
            !at_lower
                .noting(Task::SetAlphaRatio(0.4), &context)
                .raised_above_bound
        );
        assert!(
            !noted.at_step(raise).raised_above_bound,
            "back to the raise"
        );
        assert!(!noted.at_step(0).raised_above_bound, "back to the start");
        assert!(
            noted.at_step(raise + 1).raised_above_bound,
            "staying keeps it"
        );
        assert!(
            noted.at_step(raise + 2).raised_above_bound,
            "going on keeps it"
        );
    }

    #[test]
    fn the_tasks_check_what_they_say() {
        let test1 = preset("paper-test1");
        assert!(context_check(&test1, Task::LoadPreset("paper-test1")));
        // The steps about the attractor say so; the goal's and test 2's (without it) do not.
        let needs = |title: &str| {
            LESSON
                .iter()
                .find(|s| s.title.starts_with(title))
                .expect(title)
                .needs_attractor()
        };
        for title in ["6–7.", "8. The bound", "8. Choose", "Test 1", "Test 3"] {
            assert!(needs(title), "{title}");
        }
        for title in ["1–2.", "3–4.", "Test 2"] {
            assert!(!needs(title), "{title}");
        }
        assert!(!context_check(
            &preset("paper-test2"),
            Task::LoadPreset("paper-test1")
        ));
        assert!(context_check(&test1, Task::PassOnAttractorSide));
        assert!(context_check(&test1, Task::LowerAlphaBelowBound));
        // Below α̃ from the start, it is not yet brought back below.
        assert!(!check_after_raising(
            &test1,
            Task::LowerAlphaBelowBound,
            false
        ));
        assert!(!context_check(&test1, Task::RaiseAlphaAboveBound));
        let above = preset("paper-fig2b-local-minimum");
        assert!(context_check(&above, Task::RaiseAlphaAboveBound));
        assert!(context_check(
            &preset("paper-test2"),
            Task::RemoveAttractors
        ));
        assert!(!context_check(&test1, Task::RemoveAttractors));
        assert!(context_check(
            &preset("paper-test3-alpha040"),
            Task::SetAlphaRatio(0.4)
        ));
        assert!(!context_check(&test1, Task::SetAlphaRatio(0.4)));
    }

    #[test]
    fn every_step_has_an_equation_and_an_explanation() {
        assert!(LESSON.len() >= 12);
        for step in LESSON {
            assert!(
                !step.equation.is_empty() && !step.explanation.is_empty(),
                "{}",
                step.title
            );
            assert_eq!(
                step.task.is_some(),
                !step.instruction.is_empty(),
                "{}",
                step.title
            );
        }
    }
}
