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

#[test]
fn a_goal_within_the_robots_reach_of_a_body_is_reported_and_never_reached() {
    let mut scene = preset("paper-test1");
    // A second obstacle, so that the list has an order to keep.
    let mut second = scene.obstacles[0].clone();
    second.shape = apf_core::Shape::Disc(DVec2::new(1.25, 0.35));
    scene.obstacles.push(second);
    // 0.17 m above the first's centre and 0.18 m below the second's: the bodies' radius
    // (0.135 m) plus the robot's (0.105 m) is 0.24 m, so both overlap a robot at the goal.
    scene.goal.position = DVec2::new(1.25, 0.17);
    assert_eq!(
        scene.obstacles_overlapping_robot_at(scene.goal.position),
        [0, 1]
    );
    let report = apf_tests::analyze_without_onset(&scene);
    assert_eq!(report.goal_blocked_by, [0, 1]);
    assert!(report.start_blocked_by.is_empty());
    assert_ne!(run(&scene, Model::Unicycle).outcome, Outcome::Reached);
    // Just outside the first's reach and the second moved away: clear.
    scene.obstacles.pop();
    scene.goal.position = DVec2::new(1.25, 0.241);
    assert!(
        scene
            .obstacles_overlapping_robot_at(scene.goal.position)
            .is_empty()
    );
    // The start on the first obstacle: the run's collision test agrees at t = 0.
    scene.robot.start = DVec2::new(1.25, -0.2);
    assert_eq!(
        apf_tests::analyze_without_onset(&scene).start_blocked_by,
        [0]
    );
    let sim = run(&scene, Model::Unicycle);
    assert_eq!((sim.outcome, sim.steps), (Outcome::Collision, 0));
}

/// Between two ticks the robot moves v·dt and an obstacle its speed times dt: when that is more
/// than the bodies' size, checking the gap at the ticks alone let either pass through the other
/// unseen ("reached", clearance +0.06). The run now ends at the first contact, wherever it falls.
#[test]
fn a_contact_between_ticks_is_a_collision_at_its_time() {
    // A disc at 30 m/s crosses the robot's start 1 m per tick: it touches the robot's disc when
    // its centre is R_r + R_c = 0.24 m below the robot, at t = (1.7 − 0.24) / 30.
    let fast_obstacle = Scene::from_json(
        r#"{"goal": {"position": [3, 0]},
            "obstacles": [{"position": [0, -1.7], "radius": 0.135, "motion": {"velocity": [0, 30]}}],
            "robot": {"start": [0, 0], "heading": 0}}"#,
    )
    .expect("valid");
    let sim = run(&fast_obstacle, Model::Unicycle);
    assert_eq!(sim.outcome, Outcome::Collision);
    let robot_y = sim.final_position.y;
    let expected = (1.7 - 0.24 + robot_y) / 30.0;
    assert!(
        (sim.time - expected).abs() < 1e-8,
        "{} vs {expected}",
        sim.time
    );
    let approach = sim.closest_approaches[0];
    assert!(
        approach.gap < 0.0 && approach.gap > -1e-8,
        "{}",
        approach.gap
    );
    assert_eq!(approach.time, sim.time);
    assert_eq!(sim.ticks.last().expect("ticks").t, sim.time);
    // A robot at 2 m/s and 2 Hz (1 m a tick), not steering (or a point, the obstacle too weak
    // to turn it), drives into a still disc at x = 1.25 and stops where its disc touches the
    // body, 0.24 m before the centre; the ticks fall at x = 1.0 (gap 0.01) and x = 2.0.
    let fast_robot = Scene::from_json(
        r#"{"goal": {"position": [2.5, 0]}, "obstacles": [{"position": [1.25, 0], "radius": 0.135, "beta": 0.001}],
            "robot": {"start": [0, 0], "heading": 0, "max_acceleration": 1000, "max_speed": 2,
                      "heading_gain": 0, "control_rate": 2}}"#,
    )
    .expect("valid");
    for model in [Model::Unicycle, Model::Point] {
        let sim = run(&fast_robot, model);
        assert_eq!(sim.outcome, Outcome::Collision, "{model:?}");
        assert!(
            (sim.final_position.x - 1.01).abs() < 1e-6,
            "{model:?}: {}",
            sim.final_position
        );
        assert!(sim.min_clearance.expect("an obstacle") < 0.0);
    }
    // A slow near miss stays a near miss: the paper's test 1 is unchanged.
    let test1 = run(&preset("paper-test1"), Model::Unicycle);
    assert_eq!(test1.outcome, Outcome::Reached);
    assert!(test1.min_clearance.expect("an obstacle") > 0.05);
}
