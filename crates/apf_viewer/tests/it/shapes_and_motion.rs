//! Walls, polygons, moving obstacles and limited sensing in the viewer (issue 12), through
//! egui_kittest: the toolbar adds shapes, their points drag, the timeline moves the world and the
//! analysis with it. No GPU needed.

use apf_core::edit::Element;
use apf_core::{DVec2, Shape};
use apf_viewer::App;
use apf_viewer::command::{DocumentCommand, PlaybackCommand};
use apf_viewer::persistence::Stored;
use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;

use crate::support::{add_shape, default_app, drag, harness_with, report, screen};

fn harness() -> Harness<'static, App> {
    harness_of_height(800.0)
}

/// The app in a window 1280 points wide and `height` tall (tall enough to click the side
/// panel's lower sections without scrolling).
fn harness_of_height(height: f32) -> Harness<'static, App> {
    harness_with(default_app(), egui::vec2(1280.0, height), 3)
}

fn load(harness: &mut Harness<'_, App>, name: &str) {
    let scene = apf_core::presets::preset(name)
        .and_then(|p| p.scene().ok())
        .expect("preset");
    harness
        .state_mut()
        .submit(DocumentCommand::Load(Box::new(scene)))
        .expect("valid");
    harness.run_steps(4);
}

#[test]
fn the_toolbar_adds_a_wall_whose_end_drags_and_a_polygon() {
    let mut harness = harness();
    add_shape(&mut harness, "Wall");
    let scene = harness.state().document().scene().clone();
    assert_eq!(scene.obstacles.len(), 2);
    let Shape::Wall([_, end]) = scene.obstacles[1].shape else {
        panic!("a wall: {:?}", scene.obstacles[1].shape);
    };
    let to = end + DVec2::new(0.3, 0.1);
    let (from_px, to_px) = (screen(&harness, end), screen(&harness, to));
    drag(&mut harness, from_px, to_px);
    let after = harness.state().document().scene().obstacles[1]
        .shape
        .clone();
    let Shape::Wall([_, moved]) = after else {
        panic!("still a wall: {after:?}");
    };
    assert!(
        moved.distance(to) < 0.02,
        "the end followed the mouse: {moved}"
    );
    // The analysis sees the wall where it now is.
    let report = &report(&harness);
    assert_eq!(report.obstacles[1].kind, Some("wall"));

    add_shape(&mut harness, "Polygon");
    let scene = harness.state().document().scene().clone();
    assert!(matches!(scene.obstacles[2].shape, Shape::Polygon(ref v) if v.len() == 4));
    // A vertex that would make the polygon cross itself is refused, and the scene stays.
    // (Vertex 0, the lower left, taken across the right edge.)
    let across = scene.obstacles[2].position() + DVec2::new(0.4, 0.0);
    let result = harness.state_mut().submit(DocumentCommand::edit(
        apf_viewer::document::DocumentEdit::Move(Element::ObstaclePoint(2, 0), across),
    ));
    assert!(result.is_err());
    assert_eq!(harness.state().document().scene(), &scene);
}

#[test]
fn the_timeline_moves_the_obstacle_the_field_and_the_analysis() {
    let mut harness = harness();
    load(&mut harness, "crossing-obstacle");
    let outputs = harness.state().derived().outputs().expect("computed");
    assert_eq!(outputs.shown_time, 0.0);
    let start = outputs.report.obstacles[0].position;
    let u_before = outputs.field.value(DVec2::new(1.5, 0.0));
    harness
        .state_mut()
        .submit(PlaybackCommand::Seek(16.0))
        .expect("seek");
    harness.run_steps(3);
    let outputs = harness.state().derived().outputs().expect("computed");
    assert_eq!(outputs.shown_time, 16.0);
    let moved = outputs.report.obstacles[0].position;
    assert!(
        (moved - (start + DVec2::new(0.0, 0.15 * 16.0))).length() < 1e-9,
        "{moved}"
    );
    assert!(outputs.field.value(DVec2::new(1.5, 0.0)) > u_before + 0.5);
    // The run is the one on the moving field, not restarted by the seek.
    let run = outputs.simulation(apf_core::sim::Model::Unicycle);
    assert_eq!(run.outcome, apf_core::sim::Outcome::Reached);
    // The analysis panel says which time it describes.
    harness.get_by_label_contains("frozen at t = 16.00 s");
    // The obstacle is drawn, hit and dragged where it is at 16 s; the drag moves its start.
    let grab = screen(&harness, moved);
    let to = moved + DVec2::new(0.2, 0.0);
    let to_px = screen(&harness, to);
    drag(&mut harness, grab, to_px);
    let scene = harness.state().document().scene().clone();
    assert!(
        (scene.obstacles[0].position() - (start + DVec2::new(0.2, 0.0))).length() < 0.02,
        "{}",
        scene.obstacles[0].position()
    );
}

#[test]
fn a_short_sighted_robot_senses_the_obstacle_only_when_near() {
    let mut harness = harness();
    load(&mut harness, "paper-test1-short-sight");
    let outputs = harness.state().derived().outputs().expect("computed");
    let run = outputs.simulation(apf_core::sim::Model::Unicycle).clone();
    let robot = harness.state().document().scene().robot.clone();
    let sensed_at = |t: f64| {
        let tick = run.tick_at(t).expect("a tick");
        apf_core::sim::sensed_obstacles(&outputs.field, &robot, tick.position)[0]
    };
    assert!(!sensed_at(0.0));
    assert!((0..270).any(|k| sensed_at(f64::from(k) * 0.1)));
}

#[test]
fn shapes_motion_and_sensing_round_trip_through_share_links_and_stored_state() {
    use apf_viewer::{persistence, settings::Settings, share};
    for name in [
        "room-with-a-door",
        "polygon-l-shape",
        "crossing-obstacle",
        "paper-test1-short-sight-noisy",
    ] {
        let scene = apf_core::presets::preset(name)
            .and_then(|p| p.scene().ok())
            .expect("preset");
        let fragment = share::fragment_for(&scene, apf_core::sim::Model::Unicycle);
        assert_eq!(
            share::scene_from_fragment(&fragment).expect("link"),
            scene,
            "{name}"
        );
        let [(_, scene_text), (_, settings_text)] =
            persistence::texts(&scene, &Settings::default());
        let (restored, _, notice) = persistence::restore(&Stored {
            scene: Some(scene_text),
            settings: Some(settings_text),
        });
        assert_eq!(restored, scene, "{name}");
        assert_eq!(notice, None);
    }
    // A broken shape in a link is refused in one line and names the field.
    let mut broken = apf_core::presets::preset("polygon-l-shape")
        .and_then(|p| p.scene().ok())
        .expect("preset");
    broken.obstacles[0].shape = Shape::Polygon(vec![
        DVec2::ZERO,
        DVec2::new(1.0, 1.0),
        DVec2::new(1.0, 0.0),
        DVec2::new(0.0, 1.0),
    ]);
    let error = share::scene_from_fragment(&share::fragment_for(
        &broken,
        apf_core::sim::Model::Unicycle,
    ))
    .expect_err("self-intersecting")
    .to_string();
    assert!(
        error.contains("obstacles[0].polygon") && !error.contains('\n'),
        "{error}"
    );
}

#[test]
fn the_robot_panel_turns_limited_sensing_on_and_the_run_follows() {
    let mut harness = harness();
    let clearance = |harness: &Harness<'_, App>| {
        harness
            .state()
            .derived()
            .outputs()
            .expect("computed")
            .simulation(apf_core::sim::Model::Unicycle)
            .min_clearance
    };
    let sighted = clearance(&harness);
    harness
        .get_by_role_and_label(Role::CheckBox, "sensing range")
        .click();
    harness.run_steps(4);
    let scene = harness.state().document().scene().clone();
    assert_eq!(scene.robot.sensing_range, Some(0.4));
    let short = clearance(&harness);
    assert_ne!(short, sighted, "the run is the short-sighted one");
    // One undo step turns it off again.
    harness
        .state_mut()
        .submit(DocumentCommand::Undo)
        .expect("undo");
    assert_eq!(harness.state().document().scene().robot.sensing_range, None);
}

#[test]
fn an_obstacle_set_moving_in_the_panel_moves_on_the_timeline() {
    let mut harness = harness_of_height(2400.0);
    // The Parameters section starts folded.
    harness.get_by_label("Parameters").click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::CheckBox, "moves")
        .click();
    harness.run_steps(4);
    let scene = harness.state().document().scene().clone();
    assert_eq!(
        scene.obstacles[0].motion,
        Some(apf_core::motion::Motion::Velocity(DVec2::new(0.0, 0.05)))
    );
    let start = scene.obstacles[0].position();
    harness
        .state_mut()
        .submit(PlaybackCommand::Seek(10.0))
        .expect("seek");
    harness.run_steps(3);
    let outputs = harness.state().derived().outputs().expect("computed");
    let shown = outputs.report.obstacles[0].position;
    assert!(
        (shown - (start + DVec2::new(0.0, 0.5))).length() < 1e-9,
        "{shown}"
    );
}

#[test]
fn walls_and_polygons_are_tessellated_once_per_change_not_per_frame() {
    let mut harness = harness();
    load(&mut harness, "room-with-a-door");
    let count = |harness: &Harness<'_, App>| {
        harness
            .state()
            .canvas_memory()
            .meshes()
            .obstacles
            .tessellations()
    };
    let first = count(&harness);
    assert!(first >= 1);
    for _ in 0..5 {
        harness.step();
    }
    assert_eq!(count(&harness), first, "idle frames draw the cached mesh");
    // Moving a wall changes the scene: tessellated again.
    let end = harness.state().document().scene().obstacles[0]
        .shape
        .points()[0];
    harness
        .state_mut()
        .submit(DocumentCommand::edit(
            apf_viewer::document::DocumentEdit::Move(
                Element::ObstaclePoint(0, 0),
                end + DVec2::new(-0.1, 0.0),
            ),
        ))
        .expect("valid");
    harness.run_steps(3);
    assert!(count(&harness) > first);
}

#[test]
fn an_attractor_is_attached_to_an_obstacle_and_let_go_in_the_parameters() {
    let mut harness = harness_of_height(2400.0);
    load(&mut harness, "crossing-obstacle");
    let attached =
        |harness: &Harness<'_, App>| harness.state().document().scene().attractors[0].attached_to;
    assert_eq!(attached(&harness), Some(0));
    harness.get_by_label("Parameters").click();
    harness.run_steps(3);
    // The attractor says what it rides on; choosing "nothing" lets it go, as one undo step.
    harness
        .get_by_role_and_label(Role::ComboBox, "moves with")
        .click_accesskit();
    harness.run_steps(3);
    harness.get_by_label("nothing (still)").click_accesskit();
    harness.run_steps(3);
    assert_eq!(attached(&harness), None);
    harness
        .state_mut()
        .submit(DocumentCommand::Undo)
        .expect("undo");
    harness.run_steps(3);
    assert_eq!(attached(&harness), Some(0));
}
