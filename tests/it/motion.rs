//! Moving obstacles and limited, noisy sensing (the paper's future work: "dynamic obstacles" and
//! "how sensory data could affect collision-free trajectories").

use apf_core::sim::{Model, Outcome, simulate};
use apf_core::{DVec2, Field, Scene, Shape};
use apf_tests::{preset, run};

/// A disc that moves along waypoints and loops, with an attractor attached to it.
const MOVING: &str = r#"{
  "goal": {"position": [3, 0]},
  "obstacles": [
    {"position": [1.5, -1], "motion": {"waypoints": [[1.5, 1], [2, 1]], "speed": 0.2, "loop": true}},
    {"wall": [[0.5, 1], [1, 1]], "motion": {"velocity": [0, -0.05]}}
  ],
  "attractors": [
    {"position": [1.2, -1.2], "gamma": 10, "alpha_ratio": 0.5, "attached_to": 0},
    {"position": [2.2, 0.6], "gamma": 17, "alpha": 0.1}
  ]
}"#;

#[test]
fn motions_round_trip_and_bad_ones_are_one_line_naming_the_field() {
    let scene = Scene::from_json(MOVING).expect("valid");
    assert!(scene.is_dynamic());
    assert_eq!(
        Scene::from_json(&scene.to_json()).expect("round trip"),
        scene
    );
    let with = |obstacle: &str, attractor: &str| {
        format!(
            r#"{{"goal": {{"position": [3, 0]}}, "obstacles": [{obstacle}], "attractors": [{attractor}]}}"#
        )
    };
    let disc = r#"{"position": [1, 0]}"#;
    for (text, field, words) in [
        (
            with(
                r#"{"position": [1, 0], "motion": {"waypoints": [[2, 0]]}}"#,
                "",
            ),
            "obstacles[0].motion",
            "needs a `speed`",
        ),
        (
            with(
                r#"{"position": [1, 0], "motion": {"velocity": [0, 1], "speed": 1}}"#,
                "",
            ),
            "obstacles[0].motion",
            "go with `waypoints`",
        ),
        (
            with(r#"{"position": [1, 0], "motion": {}}"#, ""),
            "obstacles[0].motion",
            "give `velocity",
        ),
        (
            with(
                r#"{"position": [1, 0], "motion": {"velocity": [0, 1e9]}}"#,
                "",
            ),
            "obstacles[0].motion.velocity[1]",
            "at most 1000",
        ),
        (
            with(
                r#"{"position": [1, 0], "motion": {"waypoints": [[2, 0]], "speed": -1}}"#,
                "",
            ),
            "obstacles[0].motion.speed",
            "greater than zero",
        ),
        (
            with(
                disc,
                r#"{"position": [1, 1], "alpha": 0.1, "attached_to": 3}"#,
            ),
            "attractors[0].attached_to",
            "there is no obstacle 3",
        ),
    ] {
        let error = Scene::from_json(&text).expect_err(&text);
        let message = error.to_string();
        assert_eq!(error.field(), field, "{message}");
        assert!(message.contains(words), "{message}");
        assert!(!message.contains('\n'), "{message}");
    }
}

#[test]
fn the_field_at_a_time_is_the_scene_frozen_then() {
    let scene = Scene::from_json(MOVING).expect("valid");
    let field = Field::new(&scene).expect("valid");
    for t in [0.0, 3.0, 12.5, 40.0] {
        let frozen_scene = scene.frozen_at(t).expect("valid");
        assert!(!frozen_scene.is_dynamic());
        let expected = Field::new(&frozen_scene).expect("valid");
        let frozen = field.frozen_at(t);
        for (x, y) in [(1.5, 0.0), (1.2, 0.3), (0.7, 0.9), (2.0, 0.9), (1.3, -1.0)] {
            let p = DVec2::new(x, y);
            let (a, b) = (frozen.sample(p), expected.sample(p));
            assert!((a.value - b.value).abs() < 1e-12, "t {t} at {p}");
            assert!((a.gradient - b.gradient).length() < 1e-10, "t {t} at {p}");
        }
    }
    // The disc reaches the first waypoint after 2 m at 0.2 m/s, the attractor keeps its offset,
    // and the wall slides down.
    let at_10 = scene.frozen_at(10.0).expect("valid");
    assert_eq!(at_10.obstacles[0].shape, Shape::Disc(DVec2::new(1.5, 1.0)));
    assert!((at_10.attractors[0].position - DVec2::new(1.2, 0.8)).length() < 1e-12);
    assert_eq!(at_10.attractors[1].position, DVec2::new(2.2, 0.6));
    assert!((at_10.obstacles[1].position() - DVec2::new(0.75, 0.5)).length() < 1e-12);
    // The attached attractor keeps the α_a it has at time 0.
    let alpha_0 = scene.resolved_alphas().expect("valid")[0];
    assert_eq!(at_10.attractors[0].alpha, Some(alpha_0));
}

#[test]
fn the_crossing_obstacle_hits_the_robot_and_its_attached_attractor_leads_it_round() {
    let scene = preset("crossing-obstacle");
    let with = run(&scene, Model::Unicycle);
    assert_eq!(with.outcome, Outcome::Reached);
    let approach = with.closest_approaches[0];
    assert_eq!(approach.obstacle, 0);
    assert!(approach.gap > 0.0, "{approach:?}");
    // The closest tick is the one the report names.
    let field = Field::new(&scene).expect("valid");
    let tick = with.tick_at(approach.time).expect("a tick");
    assert_eq!(tick.position, approach.robot);
    assert_eq!(
        approach.obstacle_position,
        field.obstacle_position(0, approach.time)
    );
    let mut without = scene.clone();
    without.attractors.clear();
    let hit = run(&without, Model::Unicycle);
    assert_eq!(hit.outcome, Outcome::Collision);
    assert!(hit.closest_approaches[0].gap < 0.0);
    // Against the obstacle left where it starts, the robot would not have hit it.
    let mut still = without.clone();
    still.obstacles[0].motion = None;
    assert_eq!(run(&still, Model::Unicycle).outcome, Outcome::Reached);
}

#[test]
fn runs_on_moving_and_noisy_scenes_are_bit_identical_and_the_seed_changes_the_noise() {
    for name in ["crossing-obstacle", "paper-test1-short-sight-noisy"] {
        let scene = preset(name);
        let field = Field::new(&scene).expect("valid");
        let a = simulate(&field, &scene.robot, Model::Unicycle);
        let b = simulate(&field, &scene.robot, Model::Unicycle);
        assert_eq!(a, b, "{name}");
        assert_eq!(a.ticks, b.ticks, "{name}");
    }
    let noisy = preset("paper-test1-short-sight-noisy");
    let mut other = noisy.clone();
    other.robot.seed = 2;
    let (a, b) = (run(&noisy, Model::Unicycle), run(&other, Model::Unicycle));
    assert_ne!(a.ticks, b.ticks);
    assert_eq!(a.outcome, Outcome::Reached);
    assert_eq!(b.outcome, Outcome::Reached);
}

#[test]
fn a_short_sensing_range_delays_the_reaction_and_the_clearance_shrinks() {
    let short = preset("paper-test1-short-sight");
    let mut sighted = short.clone();
    sighted.robot.sensing_range = None;
    let (near, far) = (run(&short, Model::Unicycle), run(&sighted, Model::Unicycle));
    assert_eq!(near.outcome, Outcome::Reached);
    assert_eq!(far.outcome, Outcome::Reached);
    let (c_near, c_far) = (
        near.min_clearance.expect("an obstacle"),
        far.min_clearance.expect("an obstacle"),
    );
    assert!(c_near < 0.75 * c_far, "clearance {c_near} vs {c_far}");
    // At the start the obstacle is out of range: the robot heads straight for the goal.
    let field = Field::new(&short).expect("valid");
    let sensed = apf_core::sim::sensed_obstacles(&field, &short.robot, short.robot.start);
    assert_eq!(sensed, vec![false]);
    // So its first ticks are those of a scene with the goal alone.
    let mut bare = short.clone();
    bare.obstacles.clear();
    bare.attractors.clear();
    let alone = run(&bare, Model::Unicycle);
    assert_eq!(near.ticks[..30], alone.ticks[..30]);
    assert_ne!(far.ticks[..30], alone.ticks[..30]);
}

#[test]
fn dear_ticks_lower_the_cap_on_a_run_so_that_it_stays_a_few_seconds() {
    // 64 moving 64-gons and a short-sighted robot: (1 + 32) · 64 · 3 = 6336 per tick.
    let polygon = |k: usize| {
        let c = DVec2::new((k % 8) as f64 * 0.6, (k / 8) as f64 * 0.6);
        (0..64)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 64.0;
                c + 0.2 * DVec2::new(a.cos(), a.sin())
            })
            .collect::<Vec<_>>()
    };
    let mut scene = Scene::from_json(r#"{"goal": {"position": [5, 5]}}"#).expect("valid");
    for k in 0..64 {
        scene.obstacles.push(apf_core::Obstacle {
            shape: Shape::Polygon(polygon(k)),
            radius: 0.0,
            beta: 1.0,
            gamma: 60.0,
            motion: Some(apf_core::motion::Motion::Velocity(DVec2::new(0.01, 0.0))),
        });
    }
    scene.robot.sensing_range = Some(1.0);
    scene.robot.max_time = 2000.0;
    let error = scene.validate().expect_err("too dear");
    let message = error.to_string();
    assert_eq!(error.field(), "robot.max_time");
    assert!(
        message.contains("this scene allows at most 40404 ticks"),
        "{message}"
    );
    assert!(!message.contains('\n'), "{message}");
    scene.robot.max_time = 40_404.0 / 30.0;
    assert!(scene.validate().is_ok());
    // A scene of discs keeps the 2·10⁶ ticks of before.
    assert_eq!(preset("paper-test1").tick_cost(), 2.0);
}

#[test]
fn the_side_passed_is_measured_against_the_obstacle_where_it_is() {
    use apf_core::sim::{Side, passing_side, passing_side_of};
    let scene = preset("crossing-obstacle");
    let field = Field::new(&scene).expect("valid");
    let run = run(&scene, Model::Unicycle);
    let (start, goal) = (scene.robot.start, scene.goal.position);
    // At the closest approach the robot is below the obstacle, which has come up to y ≈ 0.67;
    // against where the obstacle starts (y = −2.4) the path would count as above it.
    assert_eq!(
        passing_side_of(&field, 0, &run.ticks, start, goal),
        Some(Side::Right)
    );
    assert_eq!(
        passing_side(
            run.ticks.iter().map(|t| t.position),
            &scene.obstacles[0].shape,
            start,
            goal
        ),
        Some(Side::Left)
    );
    // A still obstacle gives what passing_side gives.
    let still = preset("paper-test1");
    let still_run = apf_tests::run(&still, Model::Unicycle);
    assert_eq!(
        passing_side_of(
            &Field::new(&still).expect("valid"),
            0,
            &still_run.ticks,
            still.robot.start,
            still.goal.position
        ),
        passing_side(
            still_run.ticks.iter().map(|t| t.position),
            &still.obstacles[0].shape,
            still.robot.start,
            still.goal.position
        )
    );
}
