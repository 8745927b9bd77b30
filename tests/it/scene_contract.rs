//! The scene-file contract: defaults, unknown fields and errors that name the field.

use apf_core::{DVec2, Scene, SceneError};

fn error(text: &str) -> String {
    Scene::from_json(text)
        .expect_err("must be rejected")
        .to_string()
}

#[test]
fn only_the_goal_is_required_and_defaults_are_the_papers() {
    let scene = Scene::from_json(r#"{"goal": {"position": [2.5, 0.0]}}"#).expect("valid");
    assert_eq!(scene.goal.sigma, 0.5);
    assert!(scene.obstacles.is_empty() && scene.attractors.is_empty());
    assert_eq!(scene.zero_threshold, 0.01);
    assert_eq!(scene.robot.start, DVec2::new(0.0, 0.05));
    assert_eq!(scene.robot.heading, None, "a missing heading faces −∇U_t");
    assert_eq!(
        (
            scene.robot.max_acceleration,
            scene.robot.max_speed,
            scene.robot.heading_gain
        ),
        (0.15, 0.1, 5.0)
    );
    assert_eq!(
        (
            scene.robot.control_rate,
            scene.robot.goal_tolerance,
            scene.robot.max_time
        ),
        (30.0, 0.01, 300.0)
    );
    let with_obstacle =
        Scene::from_json(r#"{"goal": {"position": [0, 0]}, "obstacles": [{"position": [1, 0]}]}"#)
            .expect("valid");
    let o = &with_obstacle.obstacles[0];
    assert_eq!((o.radius, o.beta, o.gamma), (0.135, 1.0, 80.35));
}

#[test]
fn the_issue_example_round_trips() {
    let text = apf_core::presets::preset("paper-test1")
        .expect("preset")
        .json;
    let scene = Scene::from_json(text).expect("valid");
    let again = Scene::from_json(&scene.to_json_pretty()).expect("valid");
    assert_eq!(scene, again);
    assert_eq!(scene, Scene::paper_default_with_heading());
}

trait PaperDefault {
    fn paper_default_with_heading() -> Scene;
}
impl PaperDefault for Scene {
    fn paper_default_with_heading() -> Scene {
        let mut scene = Scene::paper_default();
        scene.robot.heading = Some(0.0);
        scene
    }
}

#[test]
fn bad_input_names_the_field() {
    let cases = [
        (r#"{"goal": "#, "goal: EOF while parsing a value"),
        (r#"{}"#, "scene: missing field `goal`"),
        (
            r#"{"goal": {"position": [0, 0], "sigma": -1}}"#,
            "goal.sigma: must be a finite number greater than zero, got -1",
        ),
        (
            r#"{"goal": {"position": [0, 0], "sigma": 0}}"#,
            "goal.sigma: must be a finite number greater than zero, got 0",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "obstacles": [{"position": [1, 0], "gamma": -2}]}"#,
            "obstacles[0].gamma: must be",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [1, 0], "gamma": 0, "alpha": 1}]}"#,
            "attractors[0].gamma: must be",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [2, 0], "alpha": 0.1, "alpha_ratio": 0.8}]}"#,
            "attractors[0]: give exactly one of `alpha` and `alpha_ratio`",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [2, 0]}]}"#,
            "attractors[0]: give one of",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [0.1, 0], "alpha_ratio": 0.8}]}"#,
            "attractors[0].alpha_ratio: alpha_ratio needs the bound α̃",
        ),
        (
            r#"{"goal": {"position": [0, 0], "colour": 1}}"#,
            "goal.colour: unknown field `colour`",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "obstacles": [{"position": [1, 0], "gama": 3}]}"#,
            "obstacles[0].gama: unknown field `gama`",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "region": {"min": [1, 1], "max": [0, 2]}}"#,
            "region: `max` must exceed `min` by at least 0.001 m",
        ),
        (
            r#"{"goal": {"position": [0, 0]}, "robot": {"max_time": 1e9}}"#,
            "robot.max_time:",
        ),
    ];
    for (text, expected) in cases {
        let message = error(text);
        assert!(
            message.starts_with(expected),
            "{text}\n  gave: {message}\n  want: {expected}…"
        );
        assert!(!message.contains('\n'), "one line: {message}");
    }
}

#[test]
fn too_large_scenes_are_rejected() {
    let obstacles: Vec<String> = (0..65)
        .map(|i| format!(r#"{{"position": [{i}, 5]}}"#))
        .collect();
    let text = format!(
        r#"{{"goal": {{"position": [0, 0]}}, "obstacles": [{}]}}"#,
        obstacles.join(",")
    );
    let err = Scene::from_json(&text).expect_err("too large");
    assert!(
        matches!(err, SceneError::TooMany { count: 65, .. }),
        "{err}"
    );
    assert_eq!(err.field(), "obstacles");
}
