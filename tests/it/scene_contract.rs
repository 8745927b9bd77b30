//! The scene-file contract: defaults, unknown fields and errors that name the field.

use apf_core::{DVec2, Scene, SceneError, paper};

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
    assert_eq!(Scene::from_json(&scene.to_json()).expect("valid"), scene);
}

/// The paper's defaults have one home (`apf_core::paper`): the scene file's defaults, the
/// preset file and `Scene::paper_default` must agree, but for the heading the paper does not
/// give (see `Scene::paper_default`).
#[test]
fn the_paper_test1_preset_is_paper_default_but_for_the_heading() {
    let preset = Scene::from_json(
        apf_core::presets::preset("paper-test1")
            .expect("preset")
            .json,
    )
    .expect("valid");
    assert_eq!(
        preset.robot.heading,
        Some(0.0),
        "the preset pins the heading"
    );
    let default = Scene::paper_default();
    assert_eq!(default.robot.heading, None, "the paper gives no heading");
    let mut headed = default.clone();
    headed.robot.heading = preset.robot.heading;
    assert_eq!(preset, headed, "every other field");
    // A file that gives only what the defaults cannot know reads as paper_default().
    let minimal = Scene::from_json(
        r#"{"goal": {"position": [2.5, 0.0]},
            "obstacles": [{"position": [1.25, 0.0]}],
            "attractors": [{"position": [0.64, -0.46], "alpha_ratio": 0.8}]}"#,
    )
    .expect("valid");
    assert_eq!(minimal, default);
    assert_eq!(
        (default.goal.position, default.obstacles[0].position()),
        (paper::GOAL, paper::OBSTACLE_POSITION)
    );
    assert_eq!(
        (default.attractors[0].position, default.robot.start),
        (paper::ATTRACTOR_POSITION, paper::START)
    );
}

#[test]
fn serialising_a_scene_never_yields_empty_text() {
    // Not a valid scene, but one that code can build: serde_json writes NaN and ∞ as null.
    let mut scene = Scene::paper_default();
    scene.goal.sigma = f64::NAN;
    scene.robot.start = DVec2::new(f64::INFINITY, 0.0);
    for text in [scene.to_json(), scene.to_json_pretty()] {
        let value: serde_json::Value = serde_json::from_str(&text).expect("JSON");
        assert_eq!(value["goal"]["sigma"], serde_json::Value::Null, "{text}");
        assert_eq!(
            value["robot"]["start"][0],
            serde_json::Value::Null,
            "{text}"
        );
        assert_eq!(value["obstacles"][0]["gamma"], 80.35, "{text}");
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
