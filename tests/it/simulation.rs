//! Simulation contracts: determinism, outcomes, and never NaN or a hang on odd scenes.

use apf_core::sim::{Model, Outcome};
use apf_core::{DVec2, Scene};
use apf_tests::{preset, run};

#[test]
fn simulation_is_deterministic() {
    let scene = preset("paper-test1");
    let (a, b) = (run(&scene, Model::Unicycle), run(&scene, Model::Unicycle));
    assert_eq!(a, b);
    assert_eq!(a.ticks.len(), a.steps + 1);
    assert_eq!(a.ticks[0].position, scene.robot.start);
    assert!((a.time - a.steps as f64 / 30.0).abs() < 1e-12);
}

#[test]
fn the_point_model_also_reaches_in_test1() {
    let sim = run(&preset("paper-test1"), Model::Point);
    assert_eq!(sim.outcome, Outcome::Reached);
    assert!(sim.final_position.distance(DVec2::new(2.5, 0.0)) <= 0.01);
}

#[test]
fn a_missing_heading_faces_down_the_gradient() {
    let scene = Scene::from_json(r#"{"goal": {"position": [0, 1]}, "robot": {"start": [0, 0]}}"#)
        .expect("valid");
    let sim = run(&scene, Model::Unicycle);
    assert!((sim.ticks[0].heading - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    assert_eq!(sim.outcome, Outcome::Reached);
}

#[test]
fn collision_and_timeout_are_reported() {
    // A weak obstacle in the way: the robot drives into it.
    let scene = Scene::from_json(
        r#"{"goal": {"position": [2, 0]}, "obstacles": [{"position": [1, 0], "radius": 0.3, "beta": 0.01}],
            "robot": {"start": [0, 0]}}"#,
    )
    .expect("valid");
    let sim = run(&scene, Model::Unicycle);
    assert_eq!(sim.outcome, Outcome::Collision);
    assert!(sim.min_clearance.expect("an obstacle") < 0.0);
    let slow = Scene::from_json(
        r#"{"goal": {"position": [5, 0]}, "robot": {"start": [0, 0], "max_time": 3}}"#,
    )
    .expect("valid");
    let sim = run(&slow, Model::Point);
    assert_eq!(sim.outcome, Outcome::Timeout);
    assert!((sim.time - 3.0).abs() < 1e-9);
    assert_eq!(sim.min_clearance, None);
}

#[test]
fn odd_scenes_never_give_nan() {
    let scenes = [
        // Start on the goal.
        r#"{"goal": {"position": [1, 1]}, "robot": {"start": [1, 1]}}"#,
        // Start exactly on the classical saddle line, behind an obstacle.
        r#"{"goal": {"position": [2, 0]}, "obstacles": [{"position": [1, 0]}], "robot": {"start": [0, 0]}}"#,
        // Start at an obstacle's centre, where ∇U_o = 0.
        r#"{"goal": {"position": [2, 0]}, "obstacles": [{"position": [0, 0], "radius": 0}], "robot": {"start": [0, 0], "radius": 0}}"#,
        // A huge attractor on the way.
        r#"{"goal": {"position": [2, 0]}, "attractors": [{"position": [1, 0.01], "alpha": 50}], "robot": {"start": [0, 0]}}"#,
    ];
    for text in scenes {
        let scene = Scene::from_json(text).expect("valid");
        for model in [Model::Unicycle, Model::Point] {
            let sim = run(&scene, model);
            assert!(
                sim.final_position.is_finite()
                    && sim.time.is_finite()
                    && sim.path_length.is_finite(),
                "{text}"
            );
            assert!(
                sim.ticks
                    .iter()
                    .all(|t| t.position.is_finite() && t.v.is_finite() && t.omega.is_finite())
            );
            assert!(sim.time <= scene.robot.max_time + 1e-9);
        }
    }
}
