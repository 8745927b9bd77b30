//! Feature tests of the viewer through egui_kittest: widgets are found by role and label, and the
//! assertions are on the app's state. Everything but the snapshot runs without a GPU.

use apf_core::presets::PRESETS;
use apf_core::sim::Outcome;
use apf_viewer::App;
use apf_viewer::app::Command;
use apf_viewer::panels::alpha_slider;
use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

const SIZE: egui::Vec2 = egui::vec2(1280.0, 800.0);

fn harness(app: App) -> Harness<'static, App> {
    let mut harness = Harness::builder()
        .with_size(SIZE)
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), app);
    harness.run_steps(3);
    harness
}

fn report(harness: &Harness<'_, App>) -> apf_core::analysis::AnalysisReport {
    harness
        .state()
        .cache
        .scene
        .as_ref()
        .expect("computed")
        .report
        .clone()
}

fn load_preset(harness: &mut Harness<'_, App>, name: &str) {
    let label = name.trim_start_matches("paper-");
    harness.get_by_role_and_label(Role::Button, label).click();
    harness.run_steps(3);
    assert_eq!(
        harness.state().state.scene,
        apf_core::presets::preset(name)
            .expect("preset")
            .scene()
            .expect("valid"),
        "{name}"
    );
}

#[test]
fn smoke_the_app_starts_and_draws_without_a_gpu() {
    let harness = harness(App::from_stored(None));
    let app = harness.state();
    assert!(app.cache.grid.is_some() && app.cache.streams.is_some());
    assert!(app.transform.is_some());
    let json: serde_json::Value =
        serde_json::from_str(&harness.state().clone_state_json()).expect("json");
    for key in ["scene", "analysis", "simulation", "frame"] {
        assert!(json.get(key).is_some(), "{key}");
    }
    assert_eq!(json["simulation"]["outcome"], "reached");
}

#[test]
fn the_alpha_slider_makes_and_removes_the_spurious_minimum() {
    let mut harness = harness(App::from_stored(None));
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
    harness.state_mut().apply(Command::Undo);
    assert_eq!(
        harness
            .state()
            .cache
            .scene
            .as_ref()
            .map(|s| s.report.spurious_minima),
        Some(1)
    );
}

#[test]
fn every_preset_loads_with_one_click_and_has_its_outcome() {
    let mut harness = harness(App::from_stored(None));
    for preset in PRESETS {
        load_preset(&mut harness, preset.name);
        let outcome = harness
            .state()
            .cache
            .scene
            .as_ref()
            .expect("computed")
            .unicycle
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
    let mut harness = harness(App::from_stored(None));
    let before = report(&harness);
    let from = before.attractors[0].position;
    let to = from + apf_core::DVec2::new(0.0, -0.35);
    let screen = |h: &Harness<'_, App>, p: apf_core::DVec2| {
        let [x, y] = h.state().world_to_screen(p.x, p.y).expect("drawn");
        egui::pos2(x as f32, y as f32)
    };
    let start = screen(&harness, from);
    let end = screen(&harness, to);
    harness.hover_at(start);
    harness.step();
    harness.drag_at(start);
    harness.step();
    for k in 1..=6 {
        harness.hover_at(start + (end - start) * (k as f32 / 6.0));
        harness.step();
    }
    harness.drop_at(end);
    harness.run_steps(3);
    let after = report(&harness);
    let moved = after.attractors[0].position;
    assert!(
        moved.distance(to) < 0.02,
        "the attractor followed the mouse: {moved:?}"
    );
    assert!((after.attractors[0].x_prime - before.attractors[0].x_prime).abs() > 1e-3);
    assert_ne!(
        after.attractors[0].alpha_tilde,
        before.attractors[0].alpha_tilde
    );
    // The whole drag is one undo step.
    harness.state_mut().apply(Command::Undo);
    assert_eq!(harness.state().state.scene.attractors[0].position, from);
}

#[test]
fn corrupt_stored_state_gives_the_default_scene_and_a_notice() {
    let harness = harness(App::from_stored(Some("{\"scene\": {\"goal\": 42")));
    assert_eq!(
        harness.state().state.scene,
        apf_core::Scene::paper_default()
    );
    let notice = harness.state().notice.clone().expect("a notice");
    assert!(notice.contains("default scene"), "{notice}");
    // The notice is on screen.
    let _ = harness.get_by_label_contains("could not be read");
}

#[test]
fn bad_json_keeps_the_scene_and_says_why() {
    let mut harness = harness(App::from_stored(None));
    let before = harness.state().state.scene.clone();
    let error = harness
        .state_mut()
        .load_text("{\"goal\": {\"position\": [1, 2], \"sigma\": -1}}")
        .expect_err("invalid");
    assert_eq!(
        error,
        "goal.sigma: must be a finite number greater than zero, got -1"
    );
    harness.run_steps(2);
    assert_eq!(harness.state().state.scene, before);
    let _ = harness.get_by_label_contains("goal.sigma");
}

/// One small image of the default scene, rendered with wgpu (lavapipe in CI). Skipped with a
/// message when no wgpu adapter exists, unless `APF_REQUIRE_GPU` is set.
#[test]
fn snapshot_of_the_default_scene() {
    let built = std::panic::catch_unwind(|| {
        let mut harness = Harness::builder()
            .with_size(egui::vec2(1100.0, 700.0))
            .wgpu()
            .build_ui_state(|ui, app: &mut App| app.ui_root(ui), App::from_stored(None));
        harness.run_steps(4);
        harness.render().map(|_| harness)
    });
    let mut harness = match built {
        Ok(Ok(harness)) => harness,
        Ok(Err(e)) if std::env::var_os("APF_REQUIRE_GPU").is_none() => {
            eprintln!("skipping the snapshot: no wgpu renderer ({e})");
            return;
        }
        Err(_) if std::env::var_os("APF_REQUIRE_GPU").is_none() => {
            eprintln!("skipping the snapshot: no wgpu adapter");
            return;
        }
        _ => panic!("APF_REQUIRE_GPU is set but wgpu rendering failed"),
    };
    // Finish the numeric onset so the α slider shows its second mark.
    for _ in 0..120 {
        if harness.state().cache.onset_done() {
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
    let mut harness = harness(App::from_stored(None));
    harness.get_by_label("Lesson: Table 1 step by step").click();
    harness.run_steps(3);
    // Step 1 asks to load paper-test1; the default scene is that scene but for the heading.
    harness.get_by_label("Step 1 of 12");
    harness
        .get_by_role_and_label(Role::Button, "Load paper-test1")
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
    let mut harness = tall_harness(App::from_stored(None));
    assert!(harness.query_by_label_contains("click to set α").is_none());
    harness
        .get_by_label("Plots: cross-section, bifurcation, time")
        .click();
    harness.run_steps(4);
    harness.get_by_label_contains("Attractor 0: along x' (goal at 0, attractor at x'_a = 1.916 m)");
    harness.get_by_label_contains("The unicycle run against time");
    let title = harness.get_by_label_contains("click to set α").rect();
    // The plot is the 170-point-high widget right below its title; click at its left and its
    // right third: α/α̃ must follow, low then high.
    let y = title.bottom() + 90.0;
    let before = report(&harness).attractors[0].alpha_ratio.expect("ratio");
    click_at(&mut harness, egui::pos2(title.left() + 0.2 * 340.0, y));
    let low = report(&harness).attractors[0].alpha_ratio.expect("ratio");
    click_at(&mut harness, egui::pos2(title.left() + 0.85 * 340.0, y));
    let high = report(&harness).attractors[0].alpha_ratio.expect("ratio");
    assert!(
        low < before && high > 1.0 && high <= 1.5,
        "clicks set α/α̃: {before} -> {low} -> {high}"
    );
}

#[test]
fn shift_drag_draws_a_cross_section_and_its_plot() {
    let mut harness = tall_harness(App::from_stored(None));
    harness
        .get_by_label("Plots: cross-section, bifurcation, time")
        .click();
    harness.run_steps(3);
    harness.get_by_label_contains("Draw a cross-section on the canvas");
    let screen = |h: &Harness<'_, App>, x: f64, y: f64| {
        let [px, py] = h.state().world_to_screen(x, y).expect("drawn");
        egui::pos2(px as f32, py as f32)
    };
    let (a, b) = (screen(&harness, 0.3, 0.6), screen(&harness, 2.2, -0.6));
    let view = harness.state().state.view;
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
    let [from, to] = harness.state().state.section.expect("a section was drawn");
    assert!(
        from.distance(apf_core::DVec2::new(0.3, 0.6)) < 0.02,
        "{from:?}"
    );
    assert!(
        to.distance(apf_core::DVec2::new(2.2, -0.6)) < 0.02,
        "{to:?}"
    );
    assert_eq!(harness.state().state.view, view, "Shift+drag does not pan");
    harness.get_by_label_contains("U_t along the section A (0.30, 0.60)");
}

#[test]
fn the_figure_12a_button_sweeps_test_3_and_plots_its_measures() {
    let mut harness = tall_harness(App::from_stored(None));
    harness.get_by_label("Sweep: a family of runs").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Button, "Figure 12a: test 3, α/α˜ 0.4–0.9")
        .click();
    harness.step();
    let mut frames = 0;
    while harness.state().sweep.as_ref().is_some_and(|j| !j.is_done()) {
        harness.step();
        frames += 1;
        assert!(frames < 200, "the sweep finishes");
    }
    harness.run_steps(2);
    let job = harness.state().sweep.as_ref().expect("a sweep");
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
        harness.get_by_label(&format!("{name} against attractors.0.alpha_ratio"));
    }
    // A bad path: one line, and the finished family is kept.
    harness.state_mut().state.sweep.path = "robot.strat.1".to_owned();
    harness
        .get_by_role_and_label(Role::Button, "▶ Run sweep")
        .click();
    harness.run_steps(2);
    assert_eq!(
        harness.state().error.as_deref(),
        Some("sweep: --param robot.strat.1: `robot` has no field `strat`")
    );
    assert_eq!(
        harness.state().sweep.as_ref().map(|j| j.members.len()),
        Some(6)
    );
}

#[test]
fn the_lesson_step_drives_the_canvas_highlight() {
    let mut harness = harness(App::from_stored(None));
    assert_eq!(harness.state().state.lesson.highlight(), None);
    harness.get_by_label("Lesson: Table 1 step by step").click();
    harness.run_steps(3);
    use apf_viewer::lesson::Highlight;
    assert_eq!(
        harness.state().state.lesson.highlight(),
        Some(Highlight::Goal)
    );
    for _ in 0..2 {
        harness
            .get_by_role_and_label(Role::Button, "Next ▶")
            .click();
        harness.run_steps(2);
    }
    assert_eq!(
        harness.state().state.lesson.highlight(),
        Some(Highlight::ObstacleActiveRegion)
    );
    // Closing the lesson removes the highlight but keeps the step.
    harness.get_by_label("Lesson: Table 1 step by step").click();
    harness.run_steps(3);
    assert_eq!(harness.state().state.lesson.highlight(), None);
    assert_eq!(harness.state().state.lesson.step, 2);
}

#[test]
fn two_attractors_below_their_bounds_are_flagged_when_they_make_a_minimum() {
    let mut scene = apf_core::presets::preset("paper-test1")
        .and_then(|p| p.scene().ok())
        .expect("preset");
    let mut second = scene.attractors[0].clone();
    second.position.y -= 0.1;
    scene.attractors.push(second);
    let mut harness = tall_harness(App::from_stored(None));
    harness.state_mut().apply(Command::Load(Box::new(scene)));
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
    // Tall enough for the side panel's last section, "Scene file and sharing", to be in view.
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1280.0, 2600.0))
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), App::from_stored(None));
    harness.run_steps(3);
    harness
        .get_by_role_and_label(Role::Button, "⬇ Figure SVG")
        .click();
    harness.run_steps(2);
    let (name, bytes) = harness
        .state()
        .last_export
        .clone()
        .unwrap_or_else(|| panic!("exported: {:?}", harness.state().error));
    assert_eq!(name, "apf-figure.svg");
    let written = std::fs::read_to_string(&name).expect("written natively");
    std::fs::remove_file(&name).expect("removed");
    assert_eq!(written.len(), bytes);
    let expected = apf_viewer::export::figure(
        &apf_core::Scene::paper_default(),
        &apf_viewer::app::Layers::default(),
        [1600, 1200],
        None,
        apf_viewer::export::FigureFormat::Svg,
    )
    .expect("figure");
    assert_eq!(written.as_bytes(), expected.bytes.as_slice());
    assert!(written.contains("<svg") && written.contains("U_t"));
    harness
        .get_by_role_and_label(Role::Button, "⬇ Path CSV")
        .click();
    harness.run_steps(2);
    let csv = std::fs::read_to_string("apf-path.csv").expect("written natively");
    std::fs::remove_file("apf-path.csv").expect("removed");
    assert!(csv.starts_with("t,x,y,theta,v,omega\n"));
    let rows = harness
        .state()
        .cache
        .scene
        .as_ref()
        .map(|s| s.unicycle.ticks.len())
        .expect("run");
    assert_eq!(csv.lines().count(), rows + 1);

    // With a finished sweep of the scene shown, the figure carries its family: the figure of
    // `apf render --sweep attractors.0.alpha_ratio --from 0.4 --to 0.9 --count 6`.
    let test3 = apf_core::presets::preset("paper-test3")
        .and_then(|p| p.scene().ok())
        .expect("preset");
    let settings = apf_viewer::sweep::SweepSettings::figure_12a();
    harness
        .state_mut()
        .apply(Command::Load(Box::new(test3.clone())));
    harness
        .state_mut()
        .apply(Command::StartSweep(settings.clone()));
    for _ in 0..200 {
        if harness.state().sweep.as_ref().is_some_and(|j| j.is_done()) {
            break;
        }
        harness.step();
    }
    harness
        .state_mut()
        .apply(Command::ExportFigure(apf_viewer::export::FigureFormat::Svg));
    let written = std::fs::read_to_string("apf-figure.svg").expect("written natively");
    std::fs::remove_file("apf-figure.svg").expect("removed");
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
