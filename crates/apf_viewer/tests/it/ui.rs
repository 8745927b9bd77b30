//! Feature tests of the viewer through egui_kittest: widgets are found by role and label, and the
//! assertions are on the app's public state. Everything but the snapshot runs without a GPU;
//! the snapshot needs a wgpu adapter (lavapipe in CI) and fails without one.

use apf_core::DVec2;
use apf_core::presets::PRESETS;
use apf_core::sim::Outcome;
use apf_viewer::App;
use apf_viewer::command::{DocumentCommand, JobCommand, UiCommand};
use apf_viewer::panels::alpha_slider;
use apf_viewer::persistence::Stored;
use apf_viewer::test_hook;
use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::support::{
    default_app, drag, harness_with, report, screen, spreading_fingers, touch_frames,
};

const SIZE: egui::Vec2 = egui::vec2(1280.0, 800.0);

/// A fresh directory for the files a test exports, removed when it is dropped (also when the
/// test fails).
fn export_dir(test: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("apf-viewer-{test}-"))
        .tempdir()
        .expect("temporary directory")
}

fn harness(app: App) -> Harness<'static, App> {
    harness_with(app, SIZE, 3)
}

/// The error line's text, if one is shown.
fn error_line(harness: &Harness<'_, App>) -> Option<String> {
    harness
        .state()
        .session()
        .error
        .as_ref()
        .map(ToString::to_string)
}

fn scene(harness: &Harness<'_, App>) -> apf_core::Scene {
    harness.state().document().scene().clone()
}

fn load_preset(harness: &mut Harness<'_, App>, name: &str) {
    let label = apf_core::presets::preset(name)
        .expect("preset")
        .short_name();
    harness.get_by_role_and_label(Role::Button, label).click();
    harness.run_steps(3);
    assert_eq!(
        scene(harness),
        apf_core::presets::preset(name)
            .expect("preset")
            .scene()
            .expect("valid"),
        "{name}"
    );
}

#[test]
fn smoke_the_app_starts_and_draws_without_a_gpu() {
    let harness = harness(default_app());
    let app = harness.state();
    assert!(app.derived().grid.is_some() && app.derived().streams.is_some());
    assert!(app.canvas_transform().is_some());
    let json: serde_json::Value =
        serde_json::from_str(&test_hook::state_json(harness.state())).expect("json");
    for key in ["scene", "analysis", "simulation", "frame"] {
        assert!(json.get(key).is_some(), "{key}");
    }
    assert_eq!(json["simulation"]["outcome"], "reached");
}

#[test]
fn the_alpha_slider_makes_and_removes_the_spurious_minimum() {
    let mut harness = harness(default_app());
    let alpha_tilde = report(&harness).attractors[0]
        .alpha_tilde
        .expect("α̃ exists in test 1");
    assert_eq!(
        report(&harness).spurious_minima,
        0,
        "test 1 is below the bound"
    );

    harness
        .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
        .set_value_accesskit(1.5 * alpha_tilde);
    harness.run_steps(3);
    let above = report(&harness);
    assert!((above.attractors[0].alpha / alpha_tilde - 1.5).abs() < 1e-9);
    assert_eq!(above.spurious_minima, 1, "above α̃ a local minimum appears");
    assert!(
        above
            .critical_points
            .iter()
            .any(|p| p.kind == apf_core::analysis::CriticalKind::Saddle)
    );

    harness
        .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
        .set_value_accesskit(0.5 * alpha_tilde);
    harness.run_steps(3);
    assert_eq!(report(&harness).spurious_minima, 0, "below α̃ it disappears");

    // Every slider move is one undo step.
    harness
        .state_mut()
        .submit(DocumentCommand::Undo)
        .expect("undo");
    assert_eq!(report(&harness).spurious_minima, 1);
}

#[test]
fn every_preset_loads_with_one_click_and_has_its_outcome() {
    let mut harness = harness(default_app());
    for preset in PRESETS {
        load_preset(&mut harness, preset.name);
        let outcome = harness
            .state()
            .derived()
            .outputs()
            .expect("computed")
            .simulation(apf_core::sim::Model::Unicycle)
            .outcome;
        let expected = if preset.name == "paper-fig2b-local-minimum" {
            Outcome::Stuck
        } else {
            Outcome::Reached
        };
        assert_eq!(outcome, expected, "{}", preset.name);
    }
}

#[test]
fn dragging_the_attractor_changes_the_analysis() {
    let mut harness = harness(default_app());
    let before = report(&harness);
    let from = before.attractors[0].position;
    let to = from + DVec2::new(0.0, -0.35);
    let start = screen(&harness, from);
    let end = screen(&harness, to);
    drag(&mut harness, start, end);
    let after = report(&harness);
    let moved = after.attractors[0].position;
    assert!(
        moved.distance(to) < 0.02,
        "the attractor followed the mouse: {moved:?}"
    );
    // At the default scale a point is a few millimetres: the position keeps three decimals,
    // not the digits of the pointer's single precision.
    let scale = harness.state().canvas_transform().expect("drawn").scale;
    assert!((100.0..1000.0).contains(&scale), "{scale} points per metre");
    for c in [moved.x, moved.y] {
        assert_eq!((c * 1000.0).round() / 1000.0, c, "{moved:?}");
    }
    assert!((after.attractors[0].x_prime - before.attractors[0].x_prime).abs() > 1e-3);
    assert_ne!(
        after.attractors[0].alpha_tilde,
        before.attractors[0].alpha_tilde
    );
    // The whole drag is one undo step.
    harness
        .state_mut()
        .submit(DocumentCommand::Undo)
        .expect("undo");
    assert_eq!(scene(&harness).attractors[0].position, from);
}

#[test]
fn corrupt_stored_state_gives_the_default_scene_and_a_notice() {
    let stored = Stored {
        scene: Some("{\"goal\": 42".to_owned()),
        settings: Some(r#"{"isoline_count": 9}"#.to_owned()),
    };
    let harness = harness(App::from_stored(&stored));
    assert_eq!(scene(&harness), apf_core::Scene::paper_default());
    assert_eq!(
        harness.state().settings().isoline_count,
        9,
        "the settings survive"
    );
    let notice = harness.state().session().notice.clone().expect("a notice");
    assert!(notice.contains("default scene"), "{notice}");
    // The notice is on screen.
    let _ = harness.get_by_label_contains("could not be read");
}

#[test]
fn bad_json_keeps_the_scene_and_says_why() {
    let mut harness = harness(default_app());
    let before = scene(&harness);
    let error = harness
        .state_mut()
        .load_text("{\"goal\": {\"position\": [1, 2], \"sigma\": -1}}")
        .expect_err("invalid");
    assert_eq!(
        error.to_string(),
        "This is not a scene APF Lab can open: goal.sigma: must be a finite number greater \
         than zero, got -1. Your scene is unchanged."
    );
    harness.run_steps(2);
    assert_eq!(scene(&harness), before);
    let _ = harness.get_by_label_contains("goal.sigma");
}

/// One small image of the default scene, rendered with wgpu (lavapipe in CI). Without a wgpu
/// adapter it fails, so a green CI always compared an image; a developer without Vulkan can set
/// `APF_ALLOW_NO_GPU=1` to skip it, with a message.
#[test]
fn snapshot_of_the_default_scene() {
    let built = std::panic::catch_unwind(|| {
        let mut harness = Harness::builder()
            .with_size(egui::vec2(1100.0, 700.0))
            .wgpu()
            .build_ui_state(|ui, app: &mut App| app.ui_root(ui), default_app());
        harness.run_steps(4);
        harness.render().map(|_| harness)
    });
    let mut harness = match built {
        Ok(Ok(harness)) => harness,
        failed if std::env::var_os("APF_ALLOW_NO_GPU").is_some() => {
            let why = match failed {
                Ok(Err(e)) => e.to_string(),
                _ => "no wgpu adapter".to_owned(),
            };
            eprintln!("skipping the snapshot (APF_ALLOW_NO_GPU is set): {why}");
            return;
        }
        Ok(Err(e)) => panic!("no wgpu renderer ({e}); install mesa-vulkan-drivers (lavapipe)"),
        Err(_) => panic!("no wgpu adapter; install mesa-vulkan-drivers (lavapipe)"),
    };
    // Finish the numeric onset so the α slider shows its second mark.
    for _ in 0..120 {
        if harness.state().derived().onset_done() {
            break;
        }
        harness.step();
    }
    harness.run_steps(2);
    // The status bar shows measured timings, which differ from run to run.
    harness.mask(egui::Rect::from_min_max(
        egui::pos2(0.0, 655.0),
        egui::pos2(1100.0, 700.0),
    ));
    harness.snapshot("default_scene");
}

#[test]
fn the_lesson_steps_through_and_ticks_its_tasks() {
    let mut harness = harness(default_app());
    harness.get_by_label("Lesson: Table 1 step by step").click();
    harness.run_steps(3);
    // Step 1 asks to load test1; the default scene is that scene but for the heading.
    harness.get_by_label("Step 1 of 12");
    harness
        .get_by_role_and_label(Role::Button, "Load test1")
        .click();
    harness.run_steps(3);
    assert!(
        harness.query_by_label_contains("✔ Done").is_some(),
        "the task ticks itself"
    );
    for _ in 0..4 {
        harness
            .get_by_role_and_label(Role::Button, "Next ▶")
            .click();
        harness.run_steps(2);
    }
    // Step 5: raise α above α̃; not done at 0.8 α̃.
    harness.get_by_label("Step 5 of 12");
    assert!(harness.query_by_label_contains("☐ Try it").is_some());
    harness
        .get_by_role_and_label(Role::Button, "◀ Back")
        .click();
    harness.run_steps(2);
    harness.get_by_label("Step 4 of 12");
}

fn tall_harness(app: App) -> Harness<'static, App> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 1600.0))
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), app);
    harness.run_steps(3);
    harness
}

/// A press and a release at `pos`, each in its own frame, with the pointer moved there first.
fn click_at(harness: &mut Harness<'_, App>, pos: egui::Pos2) {
    harness.hover_at(pos);
    harness.step();
    harness.drag_at(pos);
    harness.step();
    harness.drop_at(pos);
    harness.run_steps(3);
}

#[test]
fn the_plots_open_and_clicking_the_bifurcation_diagram_sets_alpha() {
    let mut harness = tall_harness(default_app());
    assert!(harness.query_by_label_contains("click to set α").is_none());
    harness
        .get_by_label("Plots: cross-section, bifurcation, time")
        .click();
    harness.run_steps(2);
    // The diagram is a background job: it fills in over frames.
    let mut frames = 0;
    while !harness
        .state()
        .derived()
        .bifurcation_for(0)
        .is_some_and(|job| job.is_done())
    {
        harness.step();
        frames += 1;
        assert!(frames < 400, "the diagram finishes");
    }
    harness.run_steps(2);
    harness.get_by_label_contains("Attractor 0: along x' (goal at 0, attractor at x'_a = 1.916 m)");
    harness.get_by_label_contains("The unicycle run against time");
    harness.get_by_label_contains("click to set α");
    // Click at a fifth and at 85 % of the plot's width, low in the plot (the legend is in its
    // top-right corner): α/α̃ follows, low then high.
    let at = |harness: &Harness<'_, App>, fraction: f32| {
        let (plot, visible) =
            apf_viewer::anchors::get(&harness.ctx, "bifurcation_plot").expect("the plot was drawn");
        assert!(visible);
        egui::pos2(
            plot.left() + fraction * plot.width(),
            plot.top() + 0.85 * plot.height(),
        )
    };
    let before = report(&harness).attractors[0].alpha_ratio.expect("ratio");
    let low_at = at(&harness, 0.2);
    click_at(&mut harness, low_at);
    let low = report(&harness).attractors[0].alpha_ratio.expect("ratio");
    let high_at = at(&harness, 0.85);
    click_at(&mut harness, high_at);
    let high = report(&harness).attractors[0].alpha_ratio.expect("ratio");
    assert!(
        low < before && high > 1.0 && high <= 1.5,
        "clicks set α/α̃: {before} -> {low} -> {high}"
    );
    // Setting α keeps the diagram: it does not depend on the attractor's own α.
    assert!(
        harness
            .state()
            .derived()
            .bifurcation_for(0)
            .is_some_and(|j| j.is_done())
    );
}

/// The ends of the cross-section the tests draw, in metres.
const SECTION: [DVec2; 2] = [DVec2::new(0.3, 0.6), DVec2::new(2.2, -0.6)];

#[test]
fn shift_drag_draws_a_cross_section_and_its_plot() {
    let mut harness = tall_harness(default_app());
    // The Plots section starts folded.
    assert!(
        harness
            .query_by_label_contains("Draw a cross-section on the canvas")
            .is_none()
    );
    let [a, b] = SECTION.map(|p| screen(&harness, p));
    let view = harness.state().settings().view;
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::SHIFT));
    harness.hover_at(a);
    harness.step();
    harness.event(egui::Event::PointerButton {
        pos: a,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::SHIFT,
    });
    harness.step();
    for k in 1..=5 {
        harness.hover_at(a + (b - a) * (k as f32 / 5.0));
        harness.step();
    }
    harness.drop_at(b);
    harness.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    harness.run_steps(3);
    let [from, to] = harness
        .state()
        .settings()
        .section
        .expect("a section was drawn");
    assert!(from.distance(SECTION[0]) < 0.02, "{from:?}");
    assert!(to.distance(SECTION[1]) < 0.02, "{to:?}");
    assert_eq!(
        harness.state().settings().view,
        view,
        "Shift+drag does not pan"
    );
    // The plot is in view: the Plots section opened, with the section's plot first.
    let section = harness
        .get_by_label_contains("U_t along the section A (0.30, 0.60)")
        .rect();
    let axis = harness
        .get_by_label_contains("Attractor 0: along x'")
        .rect();
    assert!(section.top() < axis.top(), "{section:?} above {axis:?}");
}

#[test]
fn the_section_tool_draws_one_section_then_lets_drags_move_things_again() {
    let mut harness = tall_harness(default_app());
    harness
        .get_by_role_and_label(Role::Button, "📏 Section")
        .click();
    harness.run_steps(2);
    let [a, b] = SECTION.map(|p| screen(&harness, p));
    drag(&mut harness, a, b);
    assert!(harness.state().settings().section.is_some());
    assert_eq!(
        harness.state().session().tool,
        apf_viewer::canvas::Tool::Move,
        "one section, then the tool is off"
    );
    // A drag on the goal moves it, not a second section.
    let goal = scene(&harness).goal.position;
    let section = harness.state().settings().section;
    let (from, to) = (
        screen(&harness, goal),
        screen(&harness, goal + DVec2::new(0.0, 0.3)),
    );
    drag(&mut harness, from, to);
    assert!((scene(&harness).goal.position - goal).length() > 0.2);
    assert_eq!(harness.state().settings().section, section);
}

#[test]
fn the_figure_12a_button_sweeps_test_3_and_plots_its_measures() {
    let mut harness = tall_harness(default_app());
    harness.get_by_label("Sweep: a family of runs").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Button, "Figure 12a: test 3, α/α̃ 0.4–0.9")
        .click();
    harness.step();
    let mut frames = 0;
    while harness
        .state()
        .derived()
        .sweep
        .as_ref()
        .is_some_and(|j| !j.is_done())
    {
        harness.step();
        frames += 1;
        assert!(frames < 200, "the sweep finishes");
    }
    harness.run_steps(2);
    let job = harness.state().derived().sweep.as_ref().expect("a sweep");
    assert_eq!(job.param, "attractors.0.alpha_ratio");
    let values: Vec<f64> = job.members.iter().map(|m| m.row.value).collect();
    assert_eq!(values.len(), 6);
    assert!((values[2] - 0.6).abs() < 1e-12 && (values[5] - 0.9).abs() < 1e-12);
    assert!(
        job.members
            .iter()
            .all(|m| m.row.outcome == Outcome::Reached)
    );
    for name in [
        "outcome",
        "side of o0",
        "path length [m]",
        "min clearance [m]",
        "max curvature [1/m]",
    ] {
        // The parameter in the paper's notation, not its path in the scene file.
        harness.get_by_label(&format!("{name} against α_a[0] / α̃"));
    }
    // A bad path: one line, and the finished family is kept.
    let mut settings = harness.state().settings().clone();
    settings.sweep.path = "robot.strat.1".to_owned();
    harness.state_mut().submit(settings).expect("settings");
    harness.run_steps(1);
    harness
        .get_by_role_and_label(Role::Button, "▶ Run sweep")
        .click();
    harness.run_steps(2);
    assert_eq!(
        error_line(&harness),
        Some(
            "The sweep could not run: parameter robot.strat.1: `robot` has no field `strat`."
                .to_owned()
        )
    );
    harness.get_by_label_contains("The sweep could not run: parameter robot.strat.1");
    assert_eq!(
        harness
            .state()
            .derived()
            .sweep
            .as_ref()
            .map(|j| j.members.len()),
        Some(6)
    );
    // Another parameter picked brings a range around its value, not α̃'s 0.4–0.9.
    harness
        .get_by_role_and_label(Role::ComboBox, "parameter")
        .click();
    harness.run_steps(2);
    harness
        .get_by_label("x of x_o[0] [m]  (obstacles.0.position.0)")
        .click();
    harness.run_steps(2);
    let x_o = scene(&harness).obstacles[0].position().x;
    let sweep = &harness.state().settings().sweep;
    assert_eq!(sweep.path, "obstacles.0.position.0");
    assert!((sweep.from - (x_o - 0.1)).abs() < 1e-12 && (sweep.to - (x_o + 0.1)).abs() < 1e-12);
    // A new scene loaded drops the family of the old one; the scene it was made from keeps it.
    let same = scene(&harness);
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(same)))
        .expect("the same scene");
    assert!(harness.state().derived().sweep.is_some());
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(
            apf_core::Scene::paper_default(),
        )))
        .expect("another scene");
    assert!(harness.state().derived().sweep.is_none());
}

#[test]
fn the_lesson_step_drives_the_canvas_highlight() {
    let mut harness = harness(default_app());
    assert_eq!(harness.state().settings().lesson.highlight(), None);
    harness.get_by_label("Lesson: Table 1 step by step").click();
    harness.run_steps(3);
    use apf_viewer::lesson::Highlight;
    assert_eq!(
        harness.state().settings().lesson.highlight(),
        Some(Highlight::Goal)
    );
    for _ in 0..2 {
        harness
            .get_by_role_and_label(Role::Button, "Next ▶")
            .click();
        harness.run_steps(2);
    }
    assert_eq!(
        harness.state().settings().lesson.highlight(),
        Some(Highlight::ObstacleActiveRegion)
    );
    // Closing the lesson removes the highlight but keeps the step.
    harness.get_by_label("Lesson: Table 1 step by step").click();
    harness.run_steps(3);
    assert_eq!(harness.state().settings().lesson.highlight(), None);
    assert_eq!(harness.state().settings().lesson.step, 2);
}

#[test]
fn two_attractors_below_their_bounds_are_flagged_when_they_make_a_minimum() {
    let mut scene = apf_core::presets::preset("paper-test1")
        .and_then(|p| p.scene().ok())
        .expect("preset");
    let mut second = scene.attractors[0].clone();
    second.position.y -= 0.1;
    scene.attractors.push(second);
    let mut harness = tall_harness(default_app());
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(scene)))
        .expect("valid");
    harness.run_steps(3);
    let report = report(&harness);
    assert!(
        report
            .attractors
            .iter()
            .all(|a| a.alpha_ratio.is_some_and(|r| r < 1.0))
    );
    assert!(report.spurious_minima > 0);
    assert!(
        harness
            .query_all_by_label_contains(
                "The bound is derived for one attractor; a spurious minimum exists here"
            )
            .count()
            >= 1
    );
    // Each attractor has its own slider and its own column.
    harness.get_by_role_and_label(Role::Slider, &alpha_slider::label(0));
    harness.get_by_role_and_label(Role::Slider, &alpha_slider::label(1));
    harness.get_by_label("a1");
}

#[test]
fn the_figure_and_path_exports_write_the_cli_figure() {
    let folder = export_dir("exports");
    let dir = folder.path().to_path_buf();
    // Tall enough for the side panel's last section, "Scene file and sharing", to be in view.
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 2600.0))
        .build_ui_state(
            |ui, app: &mut App| app.ui_root(ui),
            default_app().with_export_dir(dir.clone()),
        );
    harness.run_steps(3);
    harness
        .get_by_role_and_label(Role::Button, "⬇ Figure SVG")
        .click();
    harness.run_steps(2);
    let (name, bytes) = harness
        .state()
        .session()
        .last_export
        .clone()
        .unwrap_or_else(|| panic!("exported: {:?}", harness.state().session().error));
    assert_eq!(name, "apf-figure.svg");
    let written = std::fs::read_to_string(dir.join(&name)).expect("written natively");
    assert_eq!(written.len(), bytes);
    // `apf render` of the default scene with its default layers and size draws the same bytes.
    let expected = apf_figure::figure_svg(
        &apf_core::Scene::paper_default(),
        &apf_figure::Figure {
            width: 1600,
            height: 1200,
            ..apf_figure::Figure::default()
        },
    )
    .expect("figure");
    assert_eq!(written, expected);
    assert!(written.contains("<svg") && written.contains("U_t"));
    harness
        .get_by_role_and_label(Role::Button, "⬇ Path CSV")
        .click();
    harness.run_steps(2);
    let csv = std::fs::read_to_string(dir.join("apf-path.csv")).expect("written natively");
    assert!(csv.starts_with("t,x,y,theta,v,omega\n"));
    let rows = harness
        .state()
        .derived()
        .outputs()
        .map(|s| s.simulation(apf_core::sim::Model::Unicycle).ticks.len())
        .expect("run");
    assert_eq!(csv.lines().count(), rows + 1);

    // With a finished sweep of the scene shown, the figure carries its family: the figure of
    // `apf render --sweep attractors.0.alpha_ratio --from 0.4 --to 0.9 --count 6`.
    let test3 = apf_core::presets::preset("paper-test3")
        .and_then(|p| p.scene().ok())
        .expect("preset");
    let settings = apf_viewer::sweep::SweepSettings::figure_12a();
    let app = harness.state_mut();
    app.submit(DocumentCommand::Load(Box::new(test3.clone())))
        .expect("valid");
    app.submit(JobCommand::StartSweep(settings.clone()))
        .expect("valid");
    for _ in 0..200 {
        if harness
            .state()
            .derived()
            .sweep
            .as_ref()
            .is_some_and(|j| j.is_done())
        {
            break;
        }
        harness.step();
    }
    harness
        .state_mut()
        .submit(apf_viewer::command::IoCommand::ExportFigure(
            apf_viewer::export::FigureFormat::Svg,
        ))
        .expect("exported");
    let written = std::fs::read_to_string(dir.join("apf-figure.svg")).expect("written natively");
    let family = apf_figure::PathFamily::simulate(
        &test3,
        &settings.path,
        settings.from,
        settings.to,
        settings.count,
        apf_core::sim::Model::Unicycle,
    )
    .expect("family");
    assert_eq!(family.members.len(), 6);
    let cli = apf_figure::figure_svg(
        &test3,
        &apf_figure::Figure {
            family: Some(family),
            ..apf_figure::Figure::default()
        },
    )
    .expect("figure");
    assert!(written.contains(r#"<g id="family">"#));
    assert_eq!(written, cli);
}

#[test]
fn play_runs_the_timeline_and_ctrl_z_undoes() {
    let mut harness = harness(default_app());
    harness
        .get_by_role_and_label(Role::Button, "▶ Play")
        .click();
    // 20 frames of at most 0.25 s at 4×: 20 s at most of the run's 26.8 s.
    harness.run_steps(20);
    let playback = harness.state().session().playback;
    assert!(playback.playing, "still playing after 20 frames");
    assert!(playback.time > 0.5, "the clock ran: t = {}", playback.time);
    harness
        .get_by_role_and_label(Role::Button, "⏸ Pause")
        .click();
    harness.run_steps(2);
    let paused = harness.state().session().playback.time;
    harness.run_steps(10);
    assert_eq!(harness.state().session().playback.time, paused);

    // An edit, then Ctrl+Z from the keyboard.
    let before = scene(&harness);
    harness
        .get_by_role_and_label(Role::Button, "+ Obstacle")
        .click();
    harness.run_steps(2);
    assert_eq!(scene(&harness).obstacles.len(), 2);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(2);
    assert_eq!(scene(&harness), before);
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    harness.run_steps(2);
    assert_eq!(scene(&harness).obstacles.len(), 2, "Ctrl+Shift+Z redoes");
}

#[test]
fn on_a_phone_the_canvas_comes_first_and_the_panel_is_a_sheet() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), default_app());
    harness.run_steps(3);
    let canvas = harness.state().canvas_transform().expect("drawn").rect;
    assert!(
        canvas.width() > 360.0,
        "the canvas spans the width: {canvas:?}"
    );
    assert!(
        canvas.height() > 600.0,
        "and most of the height: {canvas:?}"
    );
    assert!(
        canvas.top() < 60.0,
        "the toolbar is one row (the rest is in its More menu): {canvas:?}"
    );
    // The status bar keeps its height when a finger or the pointer is over the canvas.
    harness.event(egui::Event::PointerMoved(canvas.center()));
    harness.run_steps(4);
    assert_eq!(
        harness.state().canvas_transform().expect("drawn").rect,
        canvas,
        "the canvas does not jump"
    );
    // Nor when a job starts and the status bar shows it (the numeric onset after a drag did): a
    // canvas that moved mid-drag put the attractor 10 px off the finger.
    let sweep = apf_viewer::sweep::SweepSettings {
        path: "robot.start.1".to_owned(),
        from: 0.0,
        to: 0.2,
        count: 100,
    };
    harness
        .state_mut()
        .submit(JobCommand::StartSweep(sweep))
        .expect("valid");
    harness.step();
    assert!(!harness.state().derived().busy().is_empty(), "a job runs");
    assert_eq!(
        harness.state().canvas_transform().expect("drawn").rect,
        canvas,
        "the canvas does not jump while a job runs"
    );
    assert!(
        harness
            .query_by_label("Local attractor intensity")
            .is_none()
    );
    harness
        .get_by_role_and_label(Role::Button, "☰ Panel")
        .click();
    harness.run_steps(3);
    harness.get_by_label("Local attractor intensity");
    let canvas = harness.state().canvas_transform().expect("drawn").rect;
    assert!(
        canvas.height() > 250.0 && canvas.width() > 360.0,
        "the sheet leaves the canvas in view: {canvas:?}"
    );
    // The α slider works from the sheet.
    let alpha_tilde = report(&harness).attractors[0].alpha_tilde.expect("α̃");
    harness
        .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
        .set_value_accesskit(1.5 * alpha_tilde);
    harness.run_steps(3);
    assert_eq!(report(&harness).spurious_minima, 1);
    harness
        .get_by_role_and_label(Role::Button, "✖ Panel")
        .click();
    harness.run_steps(3);
    assert!(
        harness
            .query_by_label("Local attractor intensity")
            .is_none()
    );
}

#[test]
fn the_first_visit_explains_the_picture_and_help_comes_back_with_the_question_mark() {
    let mut first = harness(App::from_stored(&Stored::default()));
    assert!(
        first.state().session().help_open,
        "opened on the first visit"
    );
    first.get_by_label("What am I looking at?");
    first.get_by_label_contains("Open or close this help");
    // The window settles its size over a few frames; then the button is clicked where it is.
    first.run_steps(8);
    first.get_by_role_and_label(Role::Button, "Got it").click();
    first.run_steps(2);
    assert!(!first.state().session().help_open);
    assert!(first.state().settings().intro_seen, "remembered");
    assert!(first.query_by_label("What am I looking at?").is_none());
    first.key_press(egui::Key::Questionmark);
    first.run_steps(2);
    assert!(first.state().session().help_open, "? opens it");
    first.get_by_label("What am I looking at?");
    first.key_press(egui::Key::Questionmark);
    first.run_steps(2);
    assert!(!first.state().session().help_open, "? closes it");
    first.key_press(egui::Key::Questionmark);
    first.run_steps(2);
    first.key_press(egui::Key::Escape);
    first.run_steps(2);
    assert!(!first.state().session().help_open, "so does Escape");
    // A returning visitor is not greeted again.
    let texts =
        apf_viewer::persistence::texts(first.state().document().scene(), first.state().settings());
    let settings = texts
        .into_iter()
        .find(|(key, _)| *key == apf_viewer::persistence::SETTINGS_KEY)
        .map(|(_, text)| text);
    let again = harness(App::from_stored(&Stored {
        scene: None,
        settings,
    }));
    assert!(!again.state().session().help_open);
}

#[test]
fn reset_brings_back_the_paper_scene_and_undo_the_students_scene() {
    let mut harness = harness(default_app());
    load_preset(&mut harness, "corridor-two-attractors");
    let students = scene(&harness);
    harness
        .get_by_role_and_label(Role::Button, "↺ Paper scene")
        .click();
    harness.run_steps(3);
    assert_eq!(scene(&harness), apf_core::Scene::paper_default());
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(3);
    assert_eq!(scene(&harness), students);
}

#[test]
fn space_plays_and_f_fits() {
    let mut harness = harness(default_app());
    harness.key_press(egui::Key::Space);
    harness.run_steps(3);
    assert!(harness.state().session().playback.playing, "Space plays");
    harness.key_press(egui::Key::Space);
    harness.run_steps(1);
    assert!(!harness.state().session().playback.playing, "Space pauses");
    // The view fitted to the canvas as it is now (the first frames' canvas was a little larger).
    harness.key_press(egui::Key::F);
    harness.run_steps(2);
    let fitted = harness.state().settings().view;
    let mut moved = fitted;
    moved.center.x += 1.0;
    moved.scale *= 2.0;
    harness
        .state_mut()
        .submit(apf_viewer::command::ViewCommand::SetView(moved))
        .expect("a view");
    harness.run_steps(2);
    assert_ne!(harness.state().settings().view, fitted);
    harness.key_press(egui::Key::F);
    harness.run_steps(2);
    assert_eq!(harness.state().settings().view, fitted, "F fits");
}

#[test]
fn copying_the_share_link_says_so_and_a_bad_link_says_what_to_do() {
    let mut harness = harness(default_app());
    // At the bottom of the side panel: scrolled into view, as a user would.
    harness
        .get_by_role_and_label(Role::Button, "🔗 Copy share link")
        .scroll_to_me();
    harness.run_steps(3);
    harness
        .get_by_role_and_label(Role::Button, "🔗 Copy share link")
        .click();
    harness.run_steps(2);
    let notice = harness.state().session().notice.clone().expect("a notice");
    assert!(notice.contains("copied to the clipboard"), "{notice}");
    harness.get_by_label_contains("Share link copied");
    let before = scene(&harness);
    harness
        .state_mut()
        .submit(DocumentCommand::LoadText("{\"goal\": ".to_owned()))
        .expect_err("cut short");
    harness.run_steps(2);
    let error = harness.state().session().error.clone().expect("an error");
    assert_eq!(
        error.to_string(),
        "This is not a scene APF Lab can open: the text ends in line 1 before the scene is \
         complete (is it cut short?), in goal. Your scene is unchanged."
    );
    assert_eq!(scene(&harness), before);
}

#[test]
fn the_panel_says_what_a_drag_keeps_and_toggles_it() {
    let mut harness = harness(default_app());
    harness.get_by_label_contains("it is held at 0.800 α");
    let alpha = report(&harness).attractors[0].alpha;
    harness.get_by_role_and_label(Role::Button, "α_a").click();
    harness.run_steps(3);
    assert_eq!(scene(&harness).attractors[0].alpha, Some(alpha));
    assert_eq!(scene(&harness).attractors[0].alpha_ratio, None);
    harness.get_by_label_contains("α_a stays 0.26");
    // Now a drag keeps α_a.
    harness
        .state_mut()
        .submit(DocumentCommand::edit(
            apf_viewer::document::DocumentEdit::Move(
                apf_core::edit::Element::Attractor(0),
                DVec2::new(0.6, -0.5),
            ),
        ))
        .expect("valid");
    harness.run_steps(3);
    assert_eq!(report(&harness).attractors[0].alpha, alpha);
}

#[test]
fn a_global_minimum_pulled_off_the_goal_is_explained() {
    let mut harness = harness(default_app());
    let mut scene = scene(&harness);
    scene.attractors.push(apf_core::scene::Attractor {
        position: DVec2::new(2.3, 0.15),
        gamma: 17.02,
        alpha: Some(0.2),
        alpha_ratio: None,
        attached_to: None,
    });
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(scene)))
        .expect("valid");
    harness.run_steps(3);
    assert_eq!(report(&harness).spurious_minima, 0);
    harness.get_by_label_contains("No spurious minimum");
    harness.get_by_label_contains("the global minimum of U_t has moved off the goal x_d");
}

#[test]
fn a_goal_or_a_start_inside_an_obstacle_is_said_in_the_status_bar() {
    let mut harness = harness(default_app());
    harness.run_steps(3);
    assert!(
        harness
            .query_by_label_contains("a robot within the goal")
            .is_none()
    );
    let mut scene = scene(&harness);
    // The paper's obstacle is at (1.25, 0); the goal 0.2 m from its centre is within its
    // radius (0.135 m) plus the robot's (0.105 m).
    scene.goal.position = DVec2::new(1.25, 0.2);
    scene.robot.start = scene.obstacles[0].position();
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(scene)))
        .expect("valid");
    harness.run_steps(3);
    let report = report(&harness);
    assert_eq!(report.goal_blocked_by, [0]);
    assert_eq!(report.start_blocked_by, [0]);
    harness
        .get_by_label_contains("a robot within the goal tolerance of x_d would overlap o0's body");
    harness.get_by_label_contains("the robot at its start overlaps o0's body");
}

#[test]
fn a_pinch_zooms_and_two_fingers_pan_without_moving_the_scene() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), default_app());
    harness.run_steps(3);
    let before_scene = scene(&harness);
    let rect = harness.state().canvas_transform().expect("drawn").rect;
    // Away from every marker: the top of the canvas. The finger is there first, so that the
    // status bar's position line (which changes the canvas's height) is already shown.
    let c = egui::pos2(rect.center().x, rect.top() + 60.0);
    harness.event(egui::Event::PointerMoved(c));
    harness.run_steps(5);
    let view = harness.state().settings().view;
    let under = harness
        .state()
        .canvas_transform()
        .expect("drawn")
        .to_world(c);
    touch_frames(&mut harness, &spreading_fingers(c));
    let zoomed = harness.state().settings().view;
    assert!(
        zoomed.scale > 1.5 * view.scale,
        "the pinch zoomed in: {} -> {}",
        view.scale,
        zoomed.scale
    );
    // About the fingers' centre: what was under it still is (the first finger's own movement
    // does not pan the view as a one-finger drag would).
    let still = screen(&harness, under);
    assert!(
        still.distance(c) < 3.0,
        "the point under the pinch stayed: {still:?} vs {c:?}"
    );
    let pan: Vec<[egui::Pos2; 2]> = (0..8)
        .map(|k| {
            let dx = 10.0 * k as f32;
            [
                c + egui::vec2(dx - 40.0, 0.0),
                c + egui::vec2(dx + 40.0, 0.0),
            ]
        })
        .collect();
    touch_frames(&mut harness, &pan);
    let panned = harness.state().settings().view;
    let moved_px = (zoomed.center.x - panned.center.x) * panned.scale;
    assert!(
        (moved_px - 70.0).abs() < 15.0,
        "two fingers moved 70 px right, the world followed: {moved_px} px"
    );
    assert!(
        (panned.scale / zoomed.scale - 1.0).abs() < 0.05,
        "no zoom in a pan"
    );
    assert_eq!(scene(&harness), before_scene, "no marker moved");
}

#[test]
fn on_a_phone_the_introduction_fits_the_screen() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .build_ui_state(
            |ui, app: &mut App| app.ui_root(ui),
            App::from_stored(&Stored::default()),
        );
    harness.run_steps(10);
    let close = harness.get_by_role_and_label(Role::Button, "Got it").rect();
    assert!(
        close.min.x >= 0.0 && close.max.x <= 390.0 && close.max.y <= 844.0,
        "{close:?}"
    );
    let heading = harness.get_by_label("What am I looking at?").rect();
    assert!(
        heading.min.x >= 0.0 && heading.max.x <= 390.0,
        "{heading:?}"
    );
    harness
        .get_by_role_and_label(Role::Button, "Got it")
        .click();
    harness.run_steps(2);
    assert!(!harness.state().session().help_open);
}

#[test]
fn on_a_phone_the_legend_folds_behind_a_button() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(390.0, 844.0))
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), default_app());
    harness.run_steps(3);
    let legend = |harness: &Harness<'_, App>| -> Vec<serde_json::Value> {
        let json: serde_json::Value =
            serde_json::from_str(&test_hook::state_json(harness.state())).expect("json");
        json["legend"].as_array().cloned().unwrap_or_default()
    };
    assert!(legend(&harness).is_empty(), "folded at first");
    harness
        .get_by_role_and_label(Role::Button, "☰ Legend")
        .click();
    harness.run_steps(3);
    let names = legend(&harness);
    assert!(names.iter().any(|n| n == "goal x_d"), "unfolded: {names:?}");
    harness
        .get_by_role_and_label(Role::Button, "✖ Legend")
        .click();
    harness.run_steps(3);
    assert!(legend(&harness).is_empty(), "folded again");
}

#[test]
fn on_a_tablet_held_upright_the_panel_sits_under_a_full_width_canvas() {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(820.0, 1180.0))
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), default_app());
    harness.run_steps(3);
    let canvas = harness.state().canvas_transform().expect("drawn").rect;
    assert!(
        canvas.width() > 800.0,
        "the canvas spans the width: {canvas:?}"
    );
    assert!(
        canvas.height() > 550.0,
        "and over half the height: {canvas:?}"
    );
    // The panel is shown, under the canvas.
    let heading = harness.get_by_label("Local attractor intensity").rect();
    assert!(
        heading.top() > canvas.bottom(),
        "{heading:?} under {canvas:?}"
    );
    // The status bar is one line.
    let status = harness.get_by_label_contains("fps").rect();
    assert!(status.top() > 1180.0 - 36.0, "{status:?}");
}

#[test]
fn the_figures_of_the_paper_download_what_apf_figure_writes() {
    let folder = export_dir("paper_figures");
    let dir = folder.path().to_path_buf();
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 2600.0))
        .build_ui_state(
            |ui, app: &mut App| app.ui_root(ui),
            default_app().with_export_dir(dir.clone()),
        );
    harness.run_steps(3);
    harness.get_by_label("Figures of the paper").click();
    harness.run_steps(3);
    // Each with what it shows in view (a touch screen has no hover for the caption).
    for figure in apf_figure::paper::FIGURES {
        harness.get_by_label(&format!("Figure {}", figure.id));
        harness.get_by_label(figure.title);
    }
    // A click on figure `id`'s button `label` (each figure has one of each, in the table's order).
    let click = |harness: &mut Harness<'static, App>, label: &str, id: &str| {
        let index = apf_figure::paper::FIGURES
            .iter()
            .position(|f| f.id == id)
            .expect("a figure");
        harness
            .get_all_by_label(label)
            .nth(index)
            .expect("a button per figure")
            .click();
        harness.run_steps(3);
        apf_figure::paper::FIGURES[index]
    };
    // One click on figure 2a's SVG button writes the file `apf figure 2a --out F.svg` writes.
    click(&mut harness, "⬇ SVG", "2a");
    let written = std::fs::read(dir.join("figure-2a.svg")).expect("written natively");
    let cli =
        apf_figure::paper::render("2a", None, apf_figure::FigureFormat::Svg).expect("renders");
    assert_eq!(written, cli.bytes);
    assert_eq!(
        harness.state().session().last_export,
        Some(("figure-2a.svg".to_owned(), cli.bytes.len()))
    );
    // Its scene opens in the view the figure is drawn in: figure 2b's surface in 3D, then
    // figure 4's scene back in 2D.
    use apf_viewer::settings::ViewMode;
    for (id, mode) in [("2b", ViewMode::Surface), ("4", ViewMode::Plane)] {
        let figure = click(&mut harness, "Scene", id);
        assert_eq!(harness.state().settings().view_mode, mode, "figure {id}");
        let preset = apf_core::presets::preset(figure.preset).expect("a preset");
        assert_eq!(
            harness.state().document().scene(),
            &preset.scene().expect("valid")
        );
    }
    // A figure of a family opens with its sweep running, and says what it opened.
    click(&mut harness, "Scene", "12a");
    let sweep = harness.state().derived().sweep.as_ref().expect("a sweep");
    assert_eq!(
        sweep.settings,
        apf_viewer::sweep::SweepSettings::figure_12a()
    );
    let notice = harness.state().session().notice.clone().expect("a notice");
    assert_eq!(
        notice,
        "The scene of Figure 12a: the preset paper-test3, with its runs: the sweep of α_a[0] = \
         0.4 α̃ … 0.9 α̃ (6 runs)."
    );
    // A figure of one run on the same scene clears that family away.
    click(&mut harness, "Scene", "12b");
    assert!(harness.state().derived().sweep.is_none(), "12a's runs stay");
}

#[test]
fn the_side_panel_sections_stay_as_they_were_left_after_a_reload() {
    // Tall enough that every header is in view.
    let tall = egui::vec2(1280.0, 2400.0);
    let mut first = harness_with(default_app(), tall, 3);
    // Presets starts open, Parameters folded; a click on each header swaps them.
    assert!(first.query_by_label("test1-ys010").is_some());
    first.get_by_label("Presets").click();
    first.run_steps(3);
    first.get_by_label("Parameters").click();
    first.run_steps(3);
    assert!(
        first.query_by_label("test1-ys010").is_none(),
        "Presets folded"
    );
    assert!(first.state().settings().section_open("Parameters", false));
    let settings =
        apf_viewer::persistence::texts(first.state().document().scene(), first.state().settings())
            .into_iter()
            .find(|(key, _)| *key == apf_viewer::persistence::SETTINGS_KEY)
            .map(|(_, text)| text);
    let mut again = harness_with(
        App::from_stored(&Stored {
            scene: None,
            settings,
        }),
        tall,
        3,
    );
    again.run_steps(3);
    assert!(
        again.query_by_label("test1-ys010").is_none(),
        "still folded"
    );
    assert!(again.state().settings().section_open("Parameters", false));
}

#[test]
fn the_side_panel_keeps_the_width_it_was_dragged_to_after_a_reload() {
    let size = egui::vec2(1280.0, 800.0);
    let mut first = harness_with(default_app(), size, 3);
    let edge = |harness: &Harness<'_, App>| {
        harness
            .state()
            .canvas_transform()
            .expect("drawn")
            .rect
            .right()
    };
    let before = edge(&first);
    // The panel's left edge, dragged 120 points to the left.
    let from = egui::pos2(before + 2.0, 400.0);
    drag(&mut first, from, from - egui::vec2(120.0, 0.0));
    first.run_steps(3);
    let widened = edge(&first);
    assert!(
        (before - widened - 120.0).abs() < 8.0,
        "{before} -> {widened}"
    );
    let kept = first.state().settings().panel_size("side").expect("kept");
    let settings =
        apf_viewer::persistence::texts(first.state().document().scene(), first.state().settings())
            .into_iter()
            .find(|(key, _)| *key == apf_viewer::persistence::SETTINGS_KEY)
            .map(|(_, text)| text);
    let again = harness_with(
        App::from_stored(&Stored {
            scene: None,
            settings,
        }),
        size,
        3,
    );
    assert!(
        (edge(&again) - widened).abs() < 2.0,
        "{} against {widened} ({kept})",
        edge(&again)
    );
}

#[test]
fn many_attractors_never_widen_the_side_panel() {
    // 24 obstacles and 24 attractors in rows: the per-attractor checklist has a column for each.
    let mut scene = apf_core::Scene::paper_default();
    let (obstacle, attractor) = (scene.obstacles[0].clone(), scene.attractors[0].clone());
    for k in 1..24 {
        let step = DVec2::new(0.02 * f64::from(k), 0.0);
        scene.obstacles.push(apf_core::Obstacle {
            shape: obstacle.shape.translated(step),
            ..obstacle.clone()
        });
        scene.attractors.push(apf_core::Attractor {
            position: attractor.position + step,
            ..attractor.clone()
        });
    }
    let app = App::from_stored(&Stored {
        scene: Some(scene.to_json()),
        settings: Some(r#"{"intro_seen": true}"#.to_owned()),
    });
    let width = 1280.0;
    let mut harness = harness_with(app, egui::vec2(width, 2400.0), 3);
    assert_eq!(harness.state().document().scene().attractors.len(), 24);
    // The checklist's section is open by default, with a column for each attractor.
    harness.get_by_label("a23");
    harness.run_steps(6);
    // The play button may be scrolled out of view below the 24 sliders; where it is across
    // shows how wide the panel is. It keeps its 380 points: before the checklist scrolled
    // sideways, its columns widened the panel to its limit, and 64 of them pushed it off the
    // window.
    let (play, _) = apf_viewer::anchors::get(&harness.ctx, "play").expect("drawn");
    assert!(
        play.min.x >= width - 400.0 && play.max.x <= width,
        "the panel stays in the window: the play button at {play:?}"
    );
}

#[test]
fn the_per_attractor_checklist_keeps_each_number_on_one_line() {
    let width = 1280.0;
    let mut harness = harness_with(default_app(), egui::vec2(width, 2400.0), 3);
    let attractor = report(&harness).attractors[0].clone();
    harness.run_steps(3);
    let row_height = harness.get_by_label("a0").rect().height();
    for text in [
        format!(
            "✔ {:.4} > {:.4}",
            attractor.x_prime, attractor.condition_18_limit
        ),
        format!("✔ {:.3} α̃", attractor.alpha_ratio.expect("a ratio")),
        "✔ holds".to_owned(),
        // A check's name wraps at its column's width, not inside a word ("numer" over "ic").
        "numeric onset / α̃".to_owned(),
    ] {
        let cell = harness.get_by_label(&text).rect();
        // Before, the cells wrapped to the column's width: "2." above "5986" above "> 0.6298".
        assert!(
            cell.height() < 2.5 * row_height && cell.right() <= width,
            "{text}: {cell:?}, a line is {row_height}"
        );
    }
}

#[test]
fn on_a_phone_held_upright_the_split_view_puts_the_plane_above_the_surface() {
    let halves_with = |size: egui::Vec2, sheet: bool| {
        let mut harness = harness_with(default_app(), size, 3);
        harness
            .state_mut()
            .submit(apf_viewer::command::ViewCommand::SetViewMode(
                apf_viewer::settings::ViewMode::Split,
            ))
            .expect("a view command");
        if sheet {
            harness
                .state_mut()
                .submit(UiCommand::ToggleSheet)
                .expect("a UI command");
        }
        harness.run_steps(3);
        let rect = |label: &str| harness.get_by_role_and_label(Role::Canvas, label).rect();
        (rect("field canvas"), rect("surface of U_t"))
    };
    let halves = |size| halves_with(size, false);
    // Two halves of 195 points side by side crowded the marks; one above the other they are
    // as wide as the phone, with the panel's sheet open too (the canvas over it is about
    // as tall as wide).
    for sheet in [false, true] {
        let (plane, surface) = halves_with(egui::vec2(390.0, 844.0), sheet);
        assert!(
            plane.bottom() <= surface.top() + 1.0,
            "sheet {sheet}: {plane:?} {surface:?}"
        );
        assert!(
            plane.width() > 360.0 && surface.width() > 360.0,
            "sheet {sheet}: {plane:?}"
        );
    }
    // On a wide screen they stay side by side.
    let (plane, surface) = halves(egui::vec2(1280.0, 800.0));
    assert!(
        plane.right() <= surface.left() + 1.0,
        "{plane:?} {surface:?}"
    );
}

#[test]
fn the_split_view_keeps_the_plane_s_extent_in_its_half_and_back() {
    let mut harness = harness_with(default_app(), egui::vec2(1280.0, 800.0), 3);
    let visible = |harness: &Harness<'_, App>| {
        let t = harness.state().canvas_transform().expect("drawn");
        (t.visible_region(), t.scale)
    };
    let (full, scale) = visible(&harness);
    let mut switch = |mode| {
        harness
            .state_mut()
            .submit(apf_viewer::command::ViewCommand::SetViewMode(mode))
            .expect("a view command");
        harness.run_steps(3);
        visible(&harness)
    };
    // The plane's half shows what the whole canvas showed across (it was cut to its middle,
    // with the start and the goal outside it).
    let (half, _) = switch(apf_viewer::settings::ViewMode::Split);
    let width = |r: &apf_core::scene::Region| r.max.x - r.min.x;
    assert!(
        (width(&half) / width(&full) - 1.0).abs() < 0.02
            && (half.min.x - full.min.x).abs() < 0.02 * width(&full),
        "{half:?} against {full:?}"
    );
    // Back in the plane, the view is the one it left.
    let (back, back_scale) = switch(apf_viewer::settings::ViewMode::Plane);
    assert!(
        (back_scale / scale - 1.0).abs() < 0.01,
        "{back_scale} against {scale}"
    );
    assert!(
        (back.min.x - full.min.x).abs() < 0.02 * width(&full),
        "{back:?}"
    );
}

#[test]
fn the_paste_window_opens_below_the_toolbar_and_escape_closes_it() {
    let mut harness = harness(default_app());
    let toolbar = harness.get_by_role_and_label(Role::Button, "⛶ Fit").rect();
    harness
        .state_mut()
        .submit(UiCommand::TogglePaste)
        .expect("ui");
    harness.run_steps(6);
    // The window's title bar, its top.
    let window = harness.get_by_label("Paste scene JSON").rect();
    // It covered the toolbar's first buttons, where egui puts a new window.
    assert!(
        window.top() > toolbar.bottom(),
        "{window:?} below {toolbar:?}"
    );
    harness.key_press(egui::Key::Escape);
    harness.run_steps(2);
    assert!(
        harness.state().session().paste.is_none(),
        "Escape closes it"
    );
    // With no window open, Escape clears the selection.
    harness
        .state_mut()
        .submit(apf_viewer::command::ViewCommand::Select(Some(
            apf_viewer::session::Selection::Obstacle(0),
        )))
        .expect("select");
    harness.run_steps(2);
    assert!(harness.state().session().selection.is_some());
    harness.key_press(egui::Key::Escape);
    harness.run_steps(2);
    assert!(harness.state().session().selection.is_none());
}

/// Where the first attractor's α slider is.
fn alpha_slider_rect(harness: &Harness<'_, App>) -> egui::Rect {
    harness
        .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
        .rect()
}

#[test]
fn dragging_the_alpha_slider_stores_the_digits_the_track_resolves() {
    let mut harness = harness(default_app());
    let slider = alpha_slider_rect(&harness);
    // From 0.8 α̃ to about 1.4 α̃ (the track spans 2 α̃).
    let at = |fraction: f32| {
        egui::pos2(
            slider.left() + 8.0 + fraction * (slider.width() - 16.0),
            slider.top() + 13.0,
        )
    };
    drag(&mut harness, at(0.4), at(0.7058));
    let ratio = scene(&harness).attractors[0]
        .alpha_ratio
        .expect("the default attractor holds α/α̃");
    // Three decimals, the ratio's digits that a point of the track resolves; before, the
    // pointer's single precision left `1.4117647409439087`.
    assert!((ratio - 1.41).abs() < 0.02, "{ratio}");
    assert_eq!((ratio * 1000.0).round() / 1000.0, ratio, "{ratio}");
    assert!(ratio.to_string().len() <= 5, "{ratio}");
}

#[test]
fn the_alpha_slider_s_tooltip_leaves_its_readout_in_view() {
    let mut harness = harness(default_app());
    let slider = alpha_slider_rect(&harness);
    harness.hover_at(slider.center());
    harness.run_steps(6);
    // The tooltip's text (the tooltip's own node has no rect).
    let tooltip = harness
        .query_all_by_role(Role::Tooltip)
        .find_map(|t| {
            t.query_all_by_role(Role::Label).find(|l| {
                l.value()
                    .is_some_and(|v| v.contains("the depth of the local attractor"))
            })
        })
        .expect("the slider's tooltip")
        .rect();
    // The readout above the slider and the captions below it change as it moves: the tip
    // covers neither, nor the slider.
    let readout = harness.get_by_label_contains("α/α̃ = ").rect();
    let keeps = harness
        .get_by_label_contains("Moving x_a or x_d keeps")
        .rect();
    for (name, rect) in [
        ("readout", readout),
        ("slider", slider),
        ("captions", keeps),
    ] {
        assert!(
            !tooltip.intersects(rect),
            "the tooltip {tooltip:?} covers the {name} {rect:?}"
        );
    }
}

#[test]
fn the_lesson_s_halo_round_the_slider_moves_nothing() {
    use apf_viewer::lesson::{Highlight, LESSON, LessonState};
    let mut harness = harness(default_app());
    let at_step = |harness: &mut Harness<'static, App>, step: usize| {
        harness
            .state_mut()
            .submit(UiCommand::Lesson(LessonState {
                open: true,
                step,
                ..LessonState::default()
            }))
            .expect("ui");
        harness.run_steps(4);
        (
            alpha_slider_rect(harness),
            harness.state().canvas_transform().expect("drawn").rect,
        )
    };
    let band = LESSON
        .iter()
        .position(|s| s.highlight == Highlight::AlphaBand)
        .expect("a step on the slider");
    let other = LESSON
        .iter()
        .position(|s| s.highlight != Highlight::AlphaBand)
        .expect("a step elsewhere");
    let before = at_step(&mut harness, other);
    let halo = at_step(&mut harness, band);
    // The halo moved the slider 3 points in and down (in Chromium it widened the panel too).
    assert_eq!(before, halo);
}

#[test]
fn bringing_alpha_back_below_the_bound_is_done_only_after_raising_it() {
    use apf_viewer::lesson::{LESSON, LessonState, Task};
    let mut harness = harness(default_app());
    let step_of = |task: Task| {
        LESSON
            .iter()
            .position(|s| s.task == Some(task))
            .expect("a step")
    };
    let (raise, lower) = (
        step_of(Task::RaiseAlphaAboveBound),
        step_of(Task::LowerAlphaBelowBound),
    );
    assert_eq!(lower, raise + 1);
    let go_to = |harness: &mut Harness<'static, App>, step: usize| {
        let state = harness.state().settings().lesson;
        harness
            .state_mut()
            .submit(UiCommand::Lesson(LessonState {
                open: true,
                step,
                ..state
            }))
            .expect("ui");
        harness.run_steps(4);
    };
    let set_ratio = |harness: &mut Harness<'static, App>, ratio: f64| {
        harness
            .state_mut()
            .submit(DocumentCommand::edit(
                apf_viewer::document::DocumentEdit::SetAlphaRatio(0, ratio),
            ))
            .expect("valid");
        harness.run_steps(4);
    };
    // Its header opens and closes it, and the step is kept.
    let step = harness.state().settings().lesson.step;
    for open in [true, false] {
        harness.get_by_label("Lesson: Table 1 step by step").click();
        harness.run_steps(3);
        assert_eq!(harness.state().settings().lesson.open, open);
        assert_eq!(harness.state().settings().lesson.step, step);
    }
    // The paper's α_a is 0.8 α̃ already: arriving at the step does not tick it.
    go_to(&mut harness, lower);
    harness.get_by_label_contains("Try it: First raise α_a above α̃");
    assert!(harness.query_by_label_contains("Done:").is_none());
    go_to(&mut harness, raise);
    set_ratio(&mut harness, 1.2);
    harness.get_by_label_contains("Done: Drag α_a above α̃");
    assert!(harness.state().settings().lesson.raised_above_bound);
    go_to(&mut harness, lower);
    harness.get_by_label_contains("Try it: Bring α_a back below α̃");
    set_ratio(&mut harness, 0.8);
    harness.get_by_label_contains("Done: Bring α_a back below α̃");
}

#[test]
fn a_bad_link_says_which_scene_is_shown() {
    let bad = "#scene=!!!";
    // A first visit has no scene of its own: the paper's is shown.
    let mut first = App::from_stored(&Stored::default());
    first.load_fragment(bad, true);
    let error = first.session().error.clone().expect("an error").to_string();
    assert!(
        error.starts_with("This link cannot be opened: ")
            && error.ends_with("The paper's scene is shown instead."),
        "{error}"
    );
    assert_eq!(first.document().scene(), &apf_core::Scene::paper_default());
    // A returning visitor keeps the scene they had.
    let mut scene = apf_core::Scene::paper_default();
    scene.goal.position.x += 0.5;
    let mut again = App::from_stored(&Stored {
        scene: Some(scene.to_json()),
        settings: None,
    });
    again.load_fragment(bad, false);
    let error = again.session().error.clone().expect("an error").to_string();
    assert!(error.ends_with("Your scene is unchanged."), "{error}");
    assert_eq!(again.document().scene(), &scene);
}

#[test]
fn a_share_link_shows_the_run_of_its_robot_model() {
    use apf_core::sim::Model;
    let mut harness = harness(default_app());
    // A scene of the sender's own, not the one a new visitor starts from.
    let mut scene = apf_core::Scene::paper_default();
    scene.goal.position = DVec2::new(2.0, 0.3);
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(scene)))
        .expect("loaded");
    let mut settings = harness.state().settings().clone();
    settings.model = Model::Point;
    harness.state_mut().submit(settings).expect("settings");
    harness.run_steps(2);
    harness
        .state_mut()
        .submit(apf_viewer::command::IoCommand::CopyShareLink)
        .expect("copied");
    let link = harness
        .state()
        .session()
        .share_link
        .clone()
        .expect("a link");
    assert!(link.ends_with("&model=point"), "{link}");
    let fragment = &link[link.find('#').expect("a fragment")..];
    // Opened where the unicycle is shown, the link shows the point's run of its scene.
    let mut other = App::from_stored(&Stored::default());
    assert_eq!(other.settings().model, Model::Unicycle);
    other.load_fragment(fragment, true);
    assert_eq!(other.session().error, None);
    assert_eq!(other.settings().model, Model::Point);
    assert_eq!(other.document().scene(), harness.state().document().scene());
    // A model it does not know: one line; the link's scene opens, the model stays as it was
    // (on a first visit too, where the link's scene is all the user has).
    for first_visit in [false, true] {
        let mut kept = App::from_stored(&Stored::default());
        kept.load_fragment(&format!("{fragment}x"), first_visit);
        assert_eq!(
            kept.session().error.as_ref().map(ToString::to_string),
            Some(
                "This link's robot model “pointx” is neither “unicycle” nor “point”: its scene \
                 is shown, with the robot model as it was."
                    .to_owned()
            )
        );
        assert_eq!(kept.settings().model, Model::Unicycle);
        assert_eq!(kept.document().scene(), harness.state().document().scene());
    }
}

#[test]
fn a_typed_value_out_of_range_or_not_a_number_is_refused_in_one_line() {
    let tall = egui::vec2(1280.0, 2400.0);
    let mut harness = harness_with(default_app(), tall, 3);
    harness.get_by_label("Parameters").click();
    harness.run_steps(3);
    let sigma = scene(&harness).goal.sigma;
    let type_into = |harness: &mut Harness<'static, App>, text: &str| {
        harness
            .get_by_role_and_label(Role::SpinButton, "σ  (1)")
            .click();
        harness.run_steps(2);
        harness
            .get_by_role_and_label(Role::SpinButton, "σ  (1)")
            .type_text(text);
        harness.run_steps(1);
        harness.key_press(egui::Key::Enter);
        harness.run_steps(3);
    };
    // egui clamped -1 to 10⁻⁶ (ten spurious minima followed) and took NaN as the top.
    for (typed, why) in [
        ("-1", "σ: must be between 1e-6 and 1e6, got -1"),
        ("NaN", "σ: must be a finite number, got NaN"),
        (
            "1.3 m",
            "σ: `1.3 m` is not a number (write e.g. 0.25 or 1e-3)",
        ),
    ] {
        type_into(&mut harness, typed);
        assert_eq!(scene(&harness).goal.sigma, sigma, "{typed} kept σ");
        assert_eq!(
            error_line(&harness),
            Some(format!(
                "That value was not taken: {why}. The field keeps its value."
            )),
            "{typed}"
        );
    }
    // A number in range is taken.
    type_into(&mut harness, "0.8");
    assert_eq!(scene(&harness).goal.sigma, 0.8);
}

/// The default app with the toolbar's Layers menu opened.
fn layers_menu_open() -> Harness<'static, App> {
    let mut harness = harness(default_app());
    harness
        .get_by_role_and_label(Role::Button, "Layers")
        .click();
    harness.run_steps(3);
    assert!(menu_open(&harness), "the Layers menu opened");
    harness
}

fn menu_open(harness: &Harness<'_, App>) -> bool {
    egui::Popup::is_any_open(&harness.ctx)
}

#[test]
fn escape_closes_an_open_menu_first() {
    let mut harness = layers_menu_open();
    harness
        .state_mut()
        .submit(apf_viewer::command::ViewCommand::Select(Some(
            apf_viewer::session::Selection::Obstacle(0),
        )))
        .expect("select");
    harness.run_steps(2);
    // Escape closes the menu, and only that: the selection stays.
    harness.key_press(egui::Key::Escape);
    harness.run_steps(3);
    assert!(!menu_open(&harness), "Escape closed the menu");
    assert!(harness.state().session().selection.is_some());
}

#[test]
fn the_layers_menu_stays_open_while_layers_are_ticked() {
    let mut harness = layers_menu_open();
    for label in ["Heatmap of U_t", "Isolines"] {
        harness.get_by_label(label).click();
        harness.run_steps(3);
        assert!(menu_open(&harness), "the menu stays open after {label}");
    }
    let layers = &harness.state().settings().layers;
    assert!(!layers.is_shown("heatmap") && !layers.is_shown("isolines"));
    // A click outside it closes it.
    let outside = screen(&harness, scene(&harness).goal.position);
    harness.hover_at(outside);
    harness.run_steps(1);
    for pressed in [true, false] {
        harness.event(egui::Event::PointerButton {
            pos: outside,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        harness.step();
    }
    harness.run_steps(2);
    assert!(!menu_open(&harness), "a click outside closed the menu");
}

#[test]
fn a_triangle_s_vertex_cannot_be_deleted_from_the_menu() {
    let mut scene = apf_core::Scene::paper_default();
    let square =
        [(1.0, -0.9), (1.4, -0.9), (1.4, -0.5), (1.0, -0.5)].map(|(x, y)| DVec2::new(x, y));
    scene.obstacles.push(apf_core::Obstacle {
        shape: apf_core::Shape::Polygon(square.to_vec()),
        radius: 0.0,
        ..scene.obstacles[0].clone()
    });
    let app = App::from_stored(&Stored {
        scene: Some(scene.to_json()),
        settings: Some(r#"{"intro_seen": true}"#.to_owned()),
    });
    let mut harness = harness(app);
    let right_click = |harness: &mut Harness<'static, App>, at: DVec2| {
        let pos = screen(harness, at);
        harness.hover_at(pos);
        for pressed in [true, false] {
            harness.event(egui::Event::PointerButton {
                pos,
                button: egui::PointerButton::Secondary,
                pressed,
                modifiers: egui::Modifiers::NONE,
            });
        }
        harness.run_steps(3);
    };
    let delete_enabled = |harness: &Harness<'static, App>| {
        use egui_kittest::kittest::NodeT as _;
        !harness
            .get_by_role_and_label(Role::Button, "Delete vertex 0")
            .accesskit_node()
            .is_disabled()
    };
    right_click(&mut harness, square[0]);
    assert!(delete_enabled(&harness), "a square can lose a vertex");
    harness
        .get_by_role_and_label(Role::Button, "Delete vertex 0")
        .click();
    harness.run_steps(3);
    let polygon =
        |harness: &Harness<'static, App>| match &harness.state().document().scene().obstacles[1]
            .shape
        {
            apf_core::Shape::Polygon(points) => points.clone(),
            shape => panic!("{shape:?}"),
        };
    assert_eq!(polygon(&harness).len(), 3);
    // A triangle's menu offers the item disabled, saying why, instead of an error afterwards.
    let vertex = polygon(&harness)[0];
    right_click(&mut harness, vertex);
    assert!(!delete_enabled(&harness), "a triangle keeps its vertices");
    // A drag elsewhere on the canvas (here the goal's) closes the menu, as a click would.
    let goal = harness.state().document().scene().goal.position;
    let from = screen(&harness, goal);
    drag(&mut harness, from, from + egui::vec2(20.0, 0.0));
    assert!(harness.query_by_label("Delete vertex 0").is_none());
    assert_ne!(harness.state().document().scene().goal.position, goal);
}

#[test]
fn the_toolbar_adds_a_wall_and_a_polygon_clear_of_the_obstacle_in_view() {
    let mut harness = harness(default_app());
    // The view's centre is 0.16 m from the paper's obstacle: a wall put there crossed it.
    let center = harness.state().context().view_center();
    let obstacle = scene(&harness).obstacles[0].clone();
    assert!(obstacle.shape.distance(center) < 0.3, "{center:?}");
    for kind in ["Wall", "Polygon"] {
        crate::support::add_shape(&mut harness, kind);
        let added = scene(&harness).obstacles.last().cloned().expect("added");
        // The gap between the two bodies (the obstacle is a disc).
        let clearance = added.shape.distance(obstacle.position()) - added.radius - obstacle.radius;
        assert!(
            clearance > 0.0,
            "the {kind} touches the obstacle: {clearance}"
        );
    }
}

#[test]
fn the_toolbar_keeps_to_one_row_at_1280_whatever_its_menus_say() {
    let mut harness = harness_with(default_app(), egui::vec2(1280.0, 800.0), 3);
    let canvas_top = |harness: &Harness<'_, App>| {
        harness
            .state()
            .canvas_transform()
            .expect("drawn")
            .rect
            .top()
    };
    let one_row = canvas_top(&harness);
    for (scaling, isolines) in [
        (apf_core::analysis::HeatScaling::Clamped, 24),
        (apf_core::analysis::HeatScaling::Clamped, 100),
        (apf_core::analysis::HeatScaling::Log, 100),
    ] {
        let mut settings = harness.state().settings().clone();
        settings.heat_scale = scaling;
        settings.isoline_count = isolines;
        harness.state_mut().submit(settings).expect("valid");
        harness.run_steps(3);
        // A longer label wrapped the toolbar and moved the canvas down a row.
        assert_eq!(
            canvas_top(&harness),
            one_row,
            "{scaling:?}, {isolines} isolines"
        );
    }
}

#[test]
fn in_the_3d_view_the_figure_export_is_the_surface_figure() {
    let folder = export_dir("surface_figure");
    let dir = folder.path().to_path_buf();
    let mut harness = harness(default_app().with_export_dir(dir.clone()));
    for (mode, name) in [
        (apf_viewer::settings::ViewMode::Plane, "apf-figure.svg"),
        (apf_viewer::settings::ViewMode::Surface, "apf-surface.svg"),
    ] {
        harness
            .state_mut()
            .submit(apf_viewer::command::ViewCommand::SetViewMode(mode))
            .expect("a view command");
        harness.run_steps(3);
        harness
            .state_mut()
            .submit(apf_viewer::command::IoCommand::ExportFigure(
                apf_viewer::export::FigureFormat::Svg,
            ))
            .expect("exported");
        let svg = std::fs::read_to_string(dir.join(name)).expect("written");
        // The surface figure drapes its marks over the mesh; the plane figure has no mesh.
        assert_eq!(
            svg.contains(r#"<g id="over-surface">"#),
            mode == apf_viewer::settings::ViewMode::Surface,
            "{name}"
        );
    }
}

#[test]
fn ctrl_z_undoes_while_the_slider_has_the_keyboard_s_focus() {
    let mut harness = harness(default_app());
    let before = scene(&harness).attractors[0].alpha_ratio;
    // A keyboard user tabs to the slider and moves it with an arrow key.
    harness
        .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
        .focus();
    harness.run_steps(2);
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(3);
    assert_ne!(scene(&harness).attractors[0].alpha_ratio, before);
    assert!(
        harness.ctx.memory(|m| m.focused().is_some()),
        "the slider keeps the focus"
    );
    // Any focused widget kept every shortcut from working, Ctrl+Z included.
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(3);
    assert_eq!(scene(&harness).attractors[0].alpha_ratio, before);
}

#[test]
fn a_click_on_the_alpha_slider_gives_it_the_keys() {
    let mut harness = harness(default_app());
    let slider = || Role::Slider;
    harness
        .get_by_role_and_label(slider(), alpha_slider::LABEL)
        .click();
    harness.run_steps(3);
    assert!(
        harness
            .get_by_role_and_label(slider(), alpha_slider::LABEL)
            .is_focused(),
        "a click focuses the slider, as a browser's range input"
    );
    let before = scene(&harness).attractors[0].alpha_ratio.expect("a ratio");
    harness.key_press(egui::Key::ArrowLeft);
    harness.run_steps(3);
    let after = scene(&harness).attractors[0].alpha_ratio.expect("a ratio");
    assert!(after < before, "{before} → {after}");
}

#[test]
fn every_arrow_key_moves_the_focused_slider_and_keeps_the_focus_on_it() {
    let mut harness = harness(default_app());
    harness
        .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
        .focus();
    harness.run_steps(2);
    let ratio = |harness: &Harness<'static, App>| {
        scene(harness).attractors[0].alpha_ratio.expect("a ratio")
    };
    // Left and down lower α_a, right and up raise it, each press one step; egui moved the
    // focus to a neighbour with left, up and down, so that only the first press counted.
    for (key, lower) in [
        (egui::Key::ArrowLeft, true),
        (egui::Key::ArrowLeft, true),
        (egui::Key::ArrowDown, true),
        (egui::Key::ArrowUp, false),
        (egui::Key::ArrowRight, false),
    ] {
        let before = ratio(&harness);
        harness.key_press(key);
        harness.run_steps(3);
        let after = ratio(&harness);
        assert_eq!(after < before, lower, "{key:?}: {before} → {after}");
        assert_ne!(after, before, "{key:?}");
        assert!(
            harness
                .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
                .is_focused(),
            "{key:?} kept the focus on the slider"
        );
    }
    // Page Down takes a tenth of the track (twenty steps), Home and End go to its ends.
    let press = |harness: &mut Harness<'static, App>, key| {
        let before = ratio(harness);
        harness.key_press(key);
        harness.run_steps(3);
        before - ratio(harness)
    };
    let one_step = -press(&mut harness, egui::Key::ArrowUp);
    let page = press(&mut harness, egui::Key::PageDown);
    assert!(
        page > 15.0 * one_step,
        "Page Down: {page} against {one_step}"
    );
    press(&mut harness, egui::Key::Home);
    assert_eq!(ratio(&harness), 0.0, "Home");
    // From α_a = 0 the track ends at 2 α̃ (`range_max`: the onset is nearer).
    press(&mut harness, egui::Key::End);
    assert_eq!(ratio(&harness), 2.0, "End");
}

#[test]
fn a_preset_says_what_it_is_and_a_long_message_wraps_on_a_phone() {
    let (width, height) = (390.0, 844.0);
    let mut harness = harness_with(default_app(), egui::vec2(width, height), 3);
    // The panel is a bottom sheet there; a preset from it.
    harness
        .state_mut()
        .submit(UiCommand::ToggleSheet)
        .expect("ui");
    harness.run_steps(3);
    let preset = PRESETS
        .iter()
        .find(|p| p.name == "crossing-obstacle")
        .expect("a preset");
    harness
        .get_by_role_and_label(Role::Button, "crossing-obstacle")
        .click();
    harness.run_steps(3);
    let notice = harness.state().session().notice.clone().expect("a notice");
    assert_eq!(
        notice,
        format!("Preset crossing-obstacle: {}", preset.description)
    );
    // The message wraps to the screen and its dismiss button is in view.
    let line = harness.get_by_label_contains("An obstacle crosses").rect();
    assert!(line.right() <= width && line.height() > 30.0, "{line:?}");
    let dismiss = harness.get_by_label("✖").rect();
    assert!(
        dismiss.right() <= width && dismiss.bottom() <= height,
        "{dismiss:?}"
    );
    harness.get_by_label("✖").click();
    harness.run_steps(2);
    assert_eq!(harness.state().session().notice, None);
    // Another scene, or an undo back past the preset, ends what the line said about it.
    let show = |harness: &mut Harness<'_, App>| {
        let notice = UiCommand::ShowNotice("about the scene".to_owned());
        harness.state_mut().submit(notice).expect("ui");
    };
    let other = Box::new(apf_core::Scene::paper_default());
    for command in [
        DocumentCommand::Undo,
        DocumentCommand::Redo,
        DocumentCommand::Load(other),
    ] {
        show(&mut harness);
        let name = format!("{command:?}");
        harness.state_mut().submit(command).expect("applied");
        assert_eq!(harness.state().session().notice, None, "after {name}");
    }
}

/// The vertices egui tessellates for a frame after the scene is replaced by `scene`, as typed
/// values replace it: the view stays.
fn vertices_after_replacing(harness: &mut Harness<'_, App>, scene: apf_core::Scene) -> usize {
    harness
        .state_mut()
        .submit(DocumentCommand::edit(
            apf_viewer::document::DocumentEdit::Replace(Box::new(scene)),
        ))
        .expect("a valid scene");
    harness.run_steps(10);
    frame_vertices(harness)
}

/// The vertices egui tessellates for the last frame.
fn frame_vertices(harness: &Harness<'_, App>) -> usize {
    let primitives = harness.ctx.tessellate(harness.output().shapes.clone(), 1.0);
    primitives
        .iter()
        .map(|p| match &p.primitive {
            egui::epaint::Primitive::Mesh(mesh) => mesh.vertices.len(),
            egui::epaint::Primitive::Callback(_) => 0,
        })
        .sum()
}

#[test]
fn a_scene_far_past_the_view_draws_only_what_is_on_screen() {
    // Typed values refit nothing: the goal 10 km away at the default zoom, and an attractor
    // at 100 α̃. The streamlines then run millions of points off screen, and their arrow heads
    // made a mesh of 7.1 M vertices, a 290 MB buffer that wgpu refused with a panic.
    let mut scene = apf_core::Scene::paper_default();
    scene.attractors[0].alpha_ratio = Some(100.0);
    scene.goal.position.x = 1e4;
    let mut harness = harness(default_app());
    let vertices = vertices_after_replacing(&mut harness, scene);
    assert!(vertices < 300_000, "{vertices} vertices in the frame");
    // An obstacle at 1000 m/s (the most validation takes) runs 300 km in the run's 300 s: its
    // dashed trajectory is drawn only where it crosses the canvas.
    let mut fast = apf_core::Scene::paper_default();
    fast.obstacles[0].motion = Some(apf_core::motion::Motion::Velocity(DVec2::new(1e3, 0.0)));
    let vertices = vertices_after_replacing(&mut harness, fast);
    assert!(
        vertices < 300_000,
        "{vertices} vertices with the fast obstacle"
    );
    assert!(
        !harness
            .state()
            .derived()
            .streams
            .as_ref()
            .expect("traced")
            .lines
            .is_empty()
    );
}

/// On a phone the toolbar's "⋯ More" menu holds the view modes, adding and the layers; opening
/// it zoomed the canvas to the largest scale (a million pixels a metre) in the same frame.
#[test]
fn opening_the_phone_menu_keeps_the_view() {
    let mut harness = harness_with(default_app(), egui::vec2(390.0, 844.0), 3);
    let before = harness.state().canvas_transform().expect("drawn");
    harness.get_by_label("⋯ More").click();
    harness.run_steps(3);
    harness.get_by_label("+ Attractor");
    let after = harness.state().canvas_transform().expect("drawn");
    assert_eq!((after.center, after.scale), (before.center, before.scale));
}

/// A lesson step about the attractor, on a scene without one (deleted on the way), says so and
/// offers test 1 back, instead of asking to drag a slider that is not there.
#[test]
fn a_lesson_step_about_the_attractor_without_one_offers_test1() {
    use apf_viewer::lesson::{Highlight, LESSON, LessonState};
    let mut harness = harness(default_app());
    let mut bare = scene(&harness);
    bare.attractors.clear();
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(bare)))
        .expect("valid");
    let axis = LESSON
        .iter()
        .position(|s| s.highlight == Highlight::AlphaBand)
        .expect("a step on the slider");
    harness
        .state_mut()
        .submit(UiCommand::Lesson(LessonState {
            open: true,
            step: axis,
            ..LessonState::default()
        }))
        .expect("ui");
    harness.run_steps(4);
    harness.get_by_label_contains("the scene has none");
    assert!(harness.query_by_label_contains("Try it").is_none());
    harness.get_by_label("Load test1").click();
    harness.run_steps(4);
    assert_eq!(scene(&harness).attractors.len(), 1);
    assert!(
        harness
            .query_by_label_contains("the scene has none")
            .is_none()
    );
}
