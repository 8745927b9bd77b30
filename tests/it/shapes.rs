//! Walls and polygons (the paper's future work: obstacles "with different shapes besides disc"):
//! the scene-file contract, the field's analytic derivatives, and the two presets.

use apf_core::sim::{Model, Outcome};
use apf_core::{DVec2, Field, Scene, Shape};
use apf_tests::{analyze_without_onset, preset, run};

/// A scene with a wall, an L-shaped polygon and a disc, as a scene file writes them.
const SHAPED: &str = r#"{
  "goal": {"position": [3, 0]},
  "obstacles": [
    {"wall": [[1, -1], [1, 0.4]], "radius": 0.05, "beta": 1, "gamma": 60},
    {"polygon": [[1.8, 0.2], [2.4, 0.2], [2.4, 0.4], [2.0, 0.4], [2.0, 1.0], [1.8, 1.0]],
     "beta": 0.8, "gamma": 40},
    {"position": [0.5, 0.8]}
  ],
  "attractors": [{"position": [1.2, 0.8], "gamma": 6, "alpha": 0.2}]
}"#;

#[test]
fn shaped_obstacles_parse_round_trip_and_take_their_defaults() {
    let scene = Scene::from_json(SHAPED).expect("valid");
    assert!(matches!(scene.obstacles[0].shape, Shape::Wall(_)));
    assert!(matches!(scene.obstacles[1].shape, Shape::Polygon(ref v) if v.len() == 6));
    assert!(matches!(scene.obstacles[2].shape, Shape::Disc(_)));
    // A polygon's margin defaults to 0, a disc's radius to the paper's R_c.
    assert_eq!(scene.obstacles[1].radius, 0.0);
    assert_eq!(scene.obstacles[2].radius, apf_core::paper::OBSTACLE_RADIUS);
    let again = Scene::from_json(&scene.to_json()).expect("round trip");
    assert_eq!(again, scene);
    let pretty = Scene::from_json(&scene.to_json_pretty()).expect("round trip");
    assert_eq!(pretty, scene);
    // A disc is written as before: `position`, no `wall` or `polygon` key.
    let disc = scene.to_json();
    assert!(disc.contains(r#""position":[0.5,0.8]"#), "{disc}");
}

#[test]
fn bad_shapes_are_refused_with_one_line_naming_the_field() {
    let with = |obstacle: &str| {
        format!(r#"{{"goal": {{"position": [3, 0]}}, "obstacles": [{obstacle}]}}"#)
    };
    for (obstacle, field, words) in [
        (
            r#"{"wall": [[1, 1], [1, 1]]}"#,
            "obstacles[0].wall",
            "zero length",
        ),
        (
            r#"{"polygon": [[0, 0], [1, 1], [1, 0], [0, 1]]}"#,
            "obstacles[0].polygon",
            "self-intersecting",
        ),
        (
            r#"{"polygon": [[0, 0], [1, 1]]}"#,
            "obstacles[0].polygon",
            "at least 3 vertices",
        ),
        (
            r#"{"polygon": [[0, 0], [1, 0], [2, 0]]}"#,
            "obstacles[0].polygon",
            "self-intersecting",
        ),
        (
            r#"{"position": [1, 1], "wall": [[0, 0], [1, 0]]}"#,
            "obstacles[0]",
            "only one of",
        ),
        (r#"{"beta": 1}"#, "obstacles[0]", "give one of"),
        (
            r#"{"wall": [[0, 0], [1e9, 0]]}"#,
            "obstacles[0].wall[1][0]",
            "finite coordinate",
        ),
    ] {
        let error = Scene::from_json(&with(obstacle)).expect_err(obstacle);
        let message = error.to_string();
        assert_eq!(error.field(), field, "{obstacle}: {message}");
        assert!(message.contains(words), "{obstacle}: {message}");
        assert!(!message.contains('\n'), "{message}");
    }
}

#[test]
fn the_field_of_shapes_has_its_analytic_gradient_and_hessian() {
    let field = Field::new(&Scene::from_json(SHAPED).expect("valid")).expect("valid");
    let h = 1e-6;
    // Beside the wall, past its ends, near the polygon's convex and reflex vertices, inside the
    // polygon (where U_o is flat), in its notch (off the line where two edges are equally near,
    // across which ∇U_o jumps), and near the disc.
    for (x, y) in [
        (0.9, 0.0),
        (1.0, 0.55),
        (1.08, -1.1),
        (2.45, 0.45),
        (2.15, 0.5),
        (1.9, 0.5),
        (2.2, 0.3),
        (1.95, 0.1),
        (0.6, 0.9),
    ] {
        let p = DVec2::new(x, y);
        let s = field.sample(p);
        assert!((s.value - field.value(p)).abs() < 1e-13, "value at {p}");
        assert!(
            (s.gradient - field.gradient(p)).length() < 1e-12,
            "gradient at {p}"
        );
        let fd = DVec2::new(
            (field.value(p + DVec2::X * h) - field.value(p - DVec2::X * h)) / (2.0 * h),
            (field.value(p + DVec2::Y * h) - field.value(p - DVec2::Y * h)) / (2.0 * h),
        );
        assert!(
            (fd - s.gradient).length() < 1e-6,
            "∇U at {p}: {fd} vs {}",
            s.gradient
        );
        let gx = (field.gradient(p + DVec2::X * h) - field.gradient(p - DVec2::X * h)) / (2.0 * h);
        let gy = (field.gradient(p + DVec2::Y * h) - field.gradient(p - DVec2::Y * h)) / (2.0 * h);
        let hs = s.hessian;
        let scale = 1e-5 * (1.0 + hs.xx.abs() + hs.yy.abs() + hs.xy.abs());
        assert!(
            (gx.x - hs.xx).abs() < scale && (gy.y - hs.yy).abs() < scale,
            "H at {p}: fd ({}, {}) vs ({}, {})",
            gx.x,
            gy.y,
            hs.xx,
            hs.yy
        );
        assert!(
            (gx.y - hs.xy).abs() < scale && (gy.x - hs.xy).abs() < scale,
            "Hxy at {p}: fd ({}, {}) vs {}",
            gx.y,
            gy.x,
            hs.xy
        );
    }
    // Inside the polygon the obstacle's own term is flat at its peak β.
    let inside = DVec2::new(1.9, 0.6);
    let polygon = &field.obstacles()[1];
    assert_eq!(polygon.value(inside), 0.8);
    assert_eq!(polygon.gradient(inside), DVec2::ZERO);
}

#[test]
fn the_room_s_door_attractor_brings_the_robot_through_and_without_it_the_robot_is_stuck() {
    let scene = preset("room-with-a-door");
    assert!(
        scene
            .obstacles
            .iter()
            .all(|o| matches!(o.shape, Shape::Wall(_)))
    );
    let with = run(&scene, Model::Unicycle);
    assert_eq!(with.outcome, Outcome::Reached);
    assert!(with.min_clearance.is_some_and(|c| c > 0.0));
    // Through the door: the path crosses the door's wall line x = 1.5 between its two walls.
    let crossing = with
        .ticks
        .windows(2)
        .find(|w| w[0].position.x < 1.5 && w[1].position.x >= 1.5)
        .expect("the path crosses x = 1.5");
    assert!(
        (0.35..1.05).contains(&crossing[1].position.y),
        "{}",
        crossing[1].position
    );
    let mut without = scene.clone();
    without.attractors.clear();
    let stuck = run(&without, Model::Unicycle);
    assert_eq!(stuck.outcome, Outcome::Stuck);
    assert!(stuck.final_position.x < 1.5, "{}", stuck.final_position);
    // The analysis finds the trap: a spurious minimum in front of the door's wall.
    let report = analyze_without_onset(&without);
    assert!(report.critical_points_complete);
    assert!(report.spurious_minima >= 1);
    assert!(report.critical_points.iter().any(|p| {
        p.kind == apf_core::analysis::CriticalKind::Minimum
            && p.position.distance(stuck.final_position) < 0.1
    }));
}

#[test]
fn the_l_shape_s_concave_corner_traps_the_robot_and_the_attractor_leads_it_round() {
    let scene = preset("polygon-l-shape");
    assert!(matches!(scene.obstacles[0].shape, Shape::Polygon(_)));
    let with = run(&scene, Model::Unicycle);
    assert_eq!(with.outcome, Outcome::Reached);
    // Round the L's lower end, below y = −0.8.
    assert!(with.ticks.iter().any(|t| t.position.y < -0.8));
    let mut without = scene.clone();
    without.attractors.clear();
    let stuck = run(&without, Model::Unicycle);
    assert_eq!(stuck.outcome, Outcome::Stuck);
    // In the corner: left of the L's upright, below its arm.
    let end = stuck.final_position;
    assert!(end.x < 1.4 && end.y < 0.15, "{end}");
}

#[test]
fn critical_points_of_shaped_scenes_satisfy_poincare_hopf() {
    for name in ["room-with-a-door", "polygon-l-shape"] {
        let report = analyze_without_onset(&preset(name));
        assert!(report.critical_points_complete, "{name}");
        assert_eq!(report.index_sum, report.boundary_index, "{name}");
        assert!(report.global_minimum.is_some(), "{name}");
        let step3 = &report.table1[2];
        assert!(
            step3.note.contains("our extension"),
            "{name}: {}",
            step3.note
        );
    }
}
