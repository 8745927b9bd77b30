//! The canvas's key and its agreement with the exported figure, through egui_kittest and the
//! public API: the legend names exactly the symbols drawn, the heat scale belongs to the scene
//! (a zoom keeps it, the default view has next to no flat colour), the export draws with the
//! canvas's scale, the key fits a phone's canvas, and the markers have readable tooltips. No
//! GPU is needed.

use apf_core::analysis::{Grid, HeatScale, HeatScaling};
use apf_figure::style::Symbol;
use apf_viewer::App;
use apf_viewer::canvas::layers::{COMPACT_WIDTH, key_rects};
use apf_viewer::panels::alpha_slider;
use apf_viewer::settings::View;
use apf_viewer::test_hook;
use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::support::{default_app, harness_with, report};

fn harness_of_size(size: egui::Vec2) -> Harness<'static, App> {
    harness_with(default_app(), size, 4)
}

fn harness() -> Harness<'static, App> {
    harness_of_size(egui::vec2(1280.0, 800.0))
}

/// Loads preset `name` and lets the app draw it.
fn load_preset(harness: &mut Harness<'_, App>, name: &str) {
    let scene = apf_core::presets::preset(name)
        .expect("a preset")
        .scene()
        .expect("valid");
    harness
        .state_mut()
        .submit(apf_viewer::command::DocumentCommand::Load(Box::new(scene)))
        .expect("valid");
    harness.run_steps(6);
}

fn state(harness: &Harness<'_, App>) -> serde_json::Value {
    serde_json::from_str(&test_hook::state_json(harness.state())).expect("json")
}

fn legend(harness: &Harness<'_, App>) -> Vec<String> {
    serde_json::from_value(state(harness)["legend"].clone()).expect("a list of names")
}

/// The region the visible grid samples.
fn grid_region(harness: &Harness<'_, App>) -> apf_core::scene::Region {
    let grid = harness.state().derived().grid.as_ref().expect("grid");
    grid.key.region
}

fn names(symbols: &[Symbol]) -> Vec<String> {
    symbols.iter().map(|s| s.name().to_owned()).collect()
}

/// Applies `edit` to a copy of the settings and submits it.
fn change_settings(
    harness: &mut Harness<'_, App>,
    edit: impl FnOnce(&mut apf_viewer::settings::Settings),
) {
    let mut settings = harness.state().settings().clone();
    edit(&mut settings);
    harness
        .state_mut()
        .submit(settings)
        .expect("valid settings");
    harness.run_steps(3);
}

/// The share of the grid's nodes at either end of the colour map (position ≤ 0.01 or ≥ 0.99):
/// the part of the view painted one flat colour.
fn flat_fraction(grid: &Grid, scale: &HeatScale) -> f64 {
    let flat = grid
        .values
        .iter()
        .map(|v| scale.position(*v))
        .filter(|t| *t <= 0.01 || *t >= 0.99)
        .count();
    flat as f64 / grid.values.len() as f64
}

#[test]
fn the_legend_lists_exactly_the_symbols_drawn() {
    let mut harness = harness();
    // The default scene draws every symbol but a spurious minimum and a degenerate point (its
    // critical points are the global minimum, the obstacle's peak and the saddle beside it), and
    // a moving obstacle's way (nothing moves), and the sensing (the robot sees everything).
    let default_view: Vec<Symbol> = Symbol::ALL
        .into_iter()
        .filter(|s| {
            !matches!(
                s,
                Symbol::SpuriousMinimum
                    | Symbol::Degenerate
                    | Symbol::ObstacleTrajectory
                    | Symbol::SensingRange
                    | Symbol::SensedObstacle
            )
        })
        .collect();
    assert_eq!(legend(&harness), names(&default_view));
    let report = &report(&harness);
    let kinds: Vec<_> = report.critical_points.iter().map(|p| p.kind).collect();
    use apf_core::analysis::CriticalKind;
    assert_eq!(
        kinds,
        [
            CriticalKind::Minimum,
            CriticalKind::Saddle,
            CriticalKind::Maximum
        ]
    );

    // A layer turned off takes its entries with it.
    change_settings(&mut harness, |s| {
        s.layers = s
            .layers
            .clone()
            .with("streamlines", false)
            .with("obstacles", false);
    });
    let without: Vec<Symbol> = default_view
        .iter()
        .copied()
        .filter(|s| {
            !matches!(
                s,
                Symbol::Streamline | Symbol::Obstacle | Symbol::ObstacleActiveRegion
            )
        })
        .collect();
    assert_eq!(legend(&harness), names(&without));

    // Past the saddle bound a spurious minimum (and a second saddle) appear, and so does the
    // spurious minimum's entry.
    let alpha_tilde = harness
        .state()
        .derived()
        .outputs()
        .expect("computed")
        .report
        .attractors[0]
        .alpha_tilde
        .expect("α̃ exists in test 1");
    harness
        .get_by_role_and_label(Role::Slider, alpha_slider::LABEL)
        .set_value_accesskit(1.5 * alpha_tilde);
    harness.run_steps(3);
    let mut expected = without.clone();
    expected.insert(
        expected
            .iter()
            .position(|s| *s == Symbol::Saddle)
            .expect("saddle"),
        Symbol::SpuriousMinimum,
    );
    assert_eq!(legend(&harness), names(&expected));

    // With the legend layer off there is no legend.
    change_settings(&mut harness, |s| {
        s.layers = s.layers.clone().with("legend", false)
    });
    assert!(legend(&harness).is_empty());
}

#[test]
fn the_heat_scale_is_the_scenes_and_a_zoom_keeps_it() {
    let mut harness = harness();
    let before = state(&harness)["heat_scale"].clone();
    let region_before = grid_region(&harness);
    let view = harness.state().settings().view;
    harness
        .state_mut()
        .submit(apf_viewer::command::ViewCommand::SetView(View {
            center: view.center + apf_core::DVec2::new(0.4, -0.2),
            scale: view.scale * 3.0,
        }))
        .expect("zoomed");
    harness.run_steps(3);
    let region_after = grid_region(&harness);
    assert!(
        region_after.size().x < 0.5 * region_before.size().x,
        "the view zoomed in: {region_before:?} → {region_after:?}"
    );
    assert_eq!(
        state(&harness)["heat_scale"],
        before,
        "the same scale after the zoom"
    );
    // The scale is the scene's: the outputs of the revision hold it, whatever the view.
    let outputs = harness.state().derived().outputs().expect("computed");
    let scene_scale = HeatScale::for_scene(&outputs.field, outputs.report.region, HeatScaling::Log);
    assert_eq!(outputs.heat_scale(HeatScaling::Log), scene_scale);
    assert_eq!(before["scaling"], "log");
    assert_eq!(before["low"], scene_scale.low);
    assert_eq!(before["high"], scene_scale.high);
}

#[test]
fn the_default_view_has_almost_no_flat_colour() {
    let harness = harness();
    let app = harness.state();
    assert_eq!(app.settings().heat_scale, HeatScaling::Log, "the default");
    let grid = &app.derived().grid.as_ref().expect("the visible grid").grid;
    let scale = app
        .derived()
        .outputs()
        .expect("computed")
        .heat_scale(app.settings().heat_scale);
    let now = flat_fraction(grid, &scale);
    // What the canvas did before: the clamped scale fitted to the visible grid.
    let before = flat_fraction(grid, &HeatScale::for_grid(grid, HeatScaling::Clamped));
    eprintln!("flat share of the default view: {before:.4} before, {now:.4} now");
    assert!(now < 0.02, "{now}");
    assert!(before > 0.10, "the old scale saturated the view: {before}");
    // The clamped scale, still offered, is fitted to the scene too.
    let clamped = app
        .derived()
        .outputs()
        .expect("computed")
        .heat_scale(HeatScaling::Clamped);
    eprintln!(
        "flat share with the scene's clamped scale: {:.4}",
        flat_fraction(grid, &clamped)
    );
}

/// The `data-…` attribute `name` of the figure's colour bar.
fn colorbar_attribute(svg: &str, name: &str) -> String {
    let group = svg
        .split(r#"<g id="colorbar""#)
        .nth(1)
        .expect("a colour bar");
    let value = group
        .split(&format!(r#"{name}=""#))
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .expect("the attribute");
    value.to_owned()
}

#[test]
fn the_export_draws_with_the_canvas_scale() {
    let folder = tempfile::tempdir().expect("temporary directory");
    let dir = folder.path().to_path_buf();
    let mut harness = harness_with(
        default_app().with_export_dir(dir.clone()),
        egui::vec2(1280.0, 800.0),
        4,
    );
    for scaling in [HeatScaling::Clamped, HeatScaling::Log] {
        change_settings(&mut harness, |s| s.heat_scale = scaling);
        let canvas = state(&harness)["heat_scale"].clone();
        let app = harness.state();
        let file = apf_viewer::export::figure(
            app.document().scene(),
            app.settings().layers.figure_layers(),
            [800, 600],
            None,
            apf_viewer::export::canvas_heat_scale(&app.context()),
            apf_viewer::export::FigureFormat::Svg,
        )
        .expect("figure");
        let svg = file.svg;
        assert_eq!(canvas["scaling"], colorbar_attribute(&svg, "data-scaling"));
        for end in ["low", "high"] {
            let value: f64 = colorbar_attribute(&svg, &format!("data-{end}"))
                .parse()
                .expect("a number");
            assert_eq!(canvas[end], value, "{scaling:?} {end}");
        }
        assert!(svg.contains(apf_figure::colorbar_title(scaling)));
    }
    // The export button of the app (the default scaling): the same scale as the canvas.
    harness
        .state_mut()
        .submit(apf_viewer::command::IoCommand::ExportFigure(
            apf_viewer::export::FigureFormat::Svg,
        ))
        .expect("exported");
    let svg = std::fs::read_to_string(dir.join("apf-figure.svg")).expect("written");
    let canvas = state(&harness)["heat_scale"].clone();
    assert_eq!(canvas["scaling"], colorbar_attribute(&svg, "data-scaling"));
    let high: f64 = colorbar_attribute(&svg, "data-high")
        .parse()
        .expect("a number");
    assert_eq!(canvas["high"], high);
    // Its legend names its symbols as the canvas legend does.
    for name in legend(&harness) {
        let name = name.replace('<', "&lt;");
        if name != Symbol::Robot.name() {
            assert!(svg.contains(&name), "the figure's legend names {name}");
        }
    }
}

/// The key's three parts in a canvas of `size`: inside it, apart, off its centre and clear
/// of the scene's markers. Returns the canvas and the parts.
fn check_key(size: egui::Vec2) -> (egui::Rect, [egui::Rect; 3]) {
    let mut harness = harness_of_size(size);
    if size.x < COMPACT_WIDTH {
        // On a phone the legend is folded behind its button until it is tapped.
        harness
            .state_mut()
            .submit(apf_viewer::command::UiCommand::ToggleLegend)
            .expect("unfolded");
        harness.run_steps(3);
    }
    let canvas = harness.state().canvas_transform().expect("drawn").rect;
    let rects = key_rects(&harness.ctx).expect("the key was drawn");
    let parts = [
        rects.legend.expect("a legend"),
        rects.colorbar.expect("a colour bar"),
        rects.scale_bar.expect("a scale bar"),
    ];
    for (k, part) in parts.iter().enumerate() {
        assert!(canvas.contains_rect(*part), "{part:?} inside {canvas:?}");
        assert!(!part.contains(canvas.center()), "{part:?} off the centre");
        for other in &parts[k + 1..] {
            assert!(!part.intersects(*other), "{part:?} and {other:?} apart");
        }
    }
    // The default scene's markers and critical points stay clear of the key.
    let app = harness.state();
    let scene = app.document().scene();
    let report = &app.derived().outputs().expect("computed").report;
    let markers = [
        scene.goal.position,
        scene.robot.start,
        scene.attractors[0].position,
    ]
    .into_iter()
    .chain(scene.obstacles.iter().map(apf_core::Obstacle::position))
    .chain(report.critical_points.iter().map(|p| p.position));
    for p in markers {
        let [x, y] = test_hook::world_to_screen(app, p.x, p.y).expect("drawn");
        let at = egui::pos2(x as f32, y as f32);
        assert!(
            parts.iter().all(|r| !r.contains(at)),
            "{at:?} hidden by the key in {size:?}"
        );
    }
    (canvas, parts)
}

#[test]
fn the_key_keeps_to_the_corners_and_is_compact_on_a_phone() {
    let (desktop, parts) = check_key(egui::vec2(1280.0, 800.0));
    assert!(desktop.width() >= COMPACT_WIDTH);
    let [legend, ..] = parts;
    assert!(
        legend.height() < 0.3 * desktop.height(),
        "two columns: {legend:?}"
    );
    let (phone, parts) = check_key(egui::vec2(390.0, 844.0));
    assert!(phone.width() < COMPACT_WIDTH, "{phone:?}");
    for part in parts {
        assert!(part.width() < 0.5 * phone.width(), "{part:?} is compact");
    }
}

#[test]
fn the_phone_s_legend_button_stays_on_one_line_open_or_folded() {
    let mut harness = harness_of_size(egui::vec2(390.0, 844.0));
    let folded = harness
        .get_by_role_and_label(Role::Button, "☰ Legend")
        .rect();
    harness
        .get_by_role_and_label(Role::Button, "☰ Legend")
        .click();
    harness.run_steps(3);
    let open = harness
        .get_by_role_and_label(Role::Button, "✖ Legend")
        .rect();
    // Pinned by its right edge, the button wrapped its new label: "✖" above "Legend".
    assert!(
        open.height() < 1.3 * folded.height(),
        "{open:?} against {folded:?}"
    );
}

/// Hovers `p` (world metres) and lets the tooltip appear; the text of the tooltip that holds
/// `name`.
fn tooltip_at(harness: &mut Harness<'_, App>, p: apf_core::DVec2, name: &str) -> String {
    let [x, y] = test_hook::world_to_screen(harness.state(), p.x, p.y).expect("drawn");
    harness.hover_at(egui::pos2(x as f32, y as f32));
    harness.run_steps(6);
    let texts: Vec<String> = harness
        .query_all_by_role(Role::Tooltip)
        .flat_map(|tooltip| {
            tooltip
                .query_all_by_role(Role::Label)
                .filter_map(|label| label.value())
                .collect::<Vec<_>>()
        })
        .collect();
    texts
        .iter()
        .find(|text| text.contains(name))
        .cloned()
        .unwrap_or_else(|| panic!("no tooltip with {name}: {texts:?}"))
}

#[test]
fn the_markers_have_tooltips_with_their_names_and_numbers() {
    let mut harness = harness();
    let scene = harness.state().document().scene().clone();
    let goal = tooltip_at(&mut harness, scene.goal.position, "goal x_d");
    assert!(goal.contains("x = (2.500, 0.000) m"), "{goal}");
    let start = tooltip_at(&mut harness, scene.robot.start, "start x_s");
    assert!(start.contains("heading"), "{start}");
    let obstacle = tooltip_at(
        &mut harness,
        scene.obstacles[0].position(),
        "obstacle x_o[0]",
    );
    assert!(
        obstacle.contains("β_o = 1") && obstacle.contains("γ_o = 80.35"),
        "{obstacle}"
    );
    let attractor = tooltip_at(
        &mut harness,
        scene.attractors[0].position,
        "local attractor x_a[0]",
    );
    assert!(
        attractor.contains("α_a = ") && attractor.contains("γ_a = 17.02"),
        "{attractor}"
    );
    // The tangency point of eq. (19) on the x' axis names itself too.
    let report = apf_core::analysis::analyze(&scene, Default::default()).expect("valid");
    let a = &report.attractors[0];
    let x_tilde = a.x_tilde_prime.expect("condition (18) holds in test 1");
    let goal = scene.goal.position;
    let at = goal + (a.position - goal).normalize() * x_tilde;
    let tangency = tooltip_at(&mut harness, at, "tangency point x̃' of a0");
    assert!(
        tangency.contains(&format!("x̃' = {x_tilde:.3} m")),
        "{tangency}"
    );
}

/// The tessellations so far of the streamlines and of the path.
fn tessellations(harness: &Harness<'static, App>) -> [u64; 2] {
    let meshes = harness.state().canvas_memory().meshes();
    [
        meshes.streamlines.tessellations(),
        meshes.path.tessellations(),
    ]
}

#[test]
fn the_streamlines_and_the_path_are_tessellated_once_per_change_not_per_frame() {
    let mut harness = harness();
    let first = tessellations(&harness);
    assert!(first.iter().all(|&n| n >= 1), "drawn: {first:?}");
    // Frames with nothing changed draw the cached mesh.
    for _ in 0..5 {
        harness.step();
    }
    assert_eq!(tessellations(&harness), first);
    // A zoom changes the view: they are tessellated again, once.
    let view = harness.state().settings().view;
    let zoomed = View {
        scale: 1.25 * view.scale,
        ..view
    };
    harness
        .state_mut()
        .submit(apf_viewer::command::ViewCommand::SetView(zoomed))
        .expect("a valid view");
    harness.run_steps(3);
    let after = tessellations(&harness);
    assert!(
        after.iter().zip(&first).all(|(a, f)| a > f),
        "{first:?} -> {after:?}"
    );
    for _ in 0..5 {
        harness.step();
    }
    assert_eq!(tessellations(&harness), after);
}

#[test]
fn a_moving_obstacle_adds_its_way_to_the_legend() {
    let mut harness = harness();
    let way = Symbol::ObstacleTrajectory.name().to_owned();
    assert!(!legend(&harness).contains(&way));
    load_preset(&mut harness, "crossing-obstacle");
    assert!(legend(&harness).contains(&way), "{:?}", legend(&harness));
}

/// With a sensing range the canvas draws the range about the robot and a ring on each obstacle
/// it senses: the legend names both, the ring only while an obstacle is sensed.
#[test]
fn the_robot_s_sensing_is_in_the_legend() {
    let mut harness = harness();
    let range = Symbol::SensingRange.name().to_owned();
    let sensed = Symbol::SensedObstacle.name().to_owned();
    load_preset(&mut harness, "paper-test1-short-sight");
    let at = |harness: &mut Harness<'static, App>, t: f64| {
        harness
            .state_mut()
            .submit(apf_viewer::command::PlaybackCommand::Seek(t))
            .expect("valid");
        harness.run_steps(3);
        legend(harness)
    };
    // At the start the obstacle (1.25 m away) is beyond the 0.4 m range; at 12 s it is sensed.
    let start = at(&mut harness, 0.0);
    assert!(
        start.contains(&range) && !start.contains(&sensed),
        "{start:?}"
    );
    let near = at(&mut harness, 12.0);
    assert!(near.contains(&range) && near.contains(&sensed), "{near:?}");
}
