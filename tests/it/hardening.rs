//! Hostile scenes against the core: budgets that run out say so, Table 1 never passes what it
//! could not check, the truncated field equals the full sum, and no input makes the parser panic
//! or break its one-line error.

use apf_core::analysis::{
    self, AnalysisOptions, CriticalKind, CriticalPoints, OnsetOptions, SearchOptions, StepStatus,
    find_critical_points,
};
use apf_core::{DVec2, Field, Scene};
use proptest::prelude::*;

fn step_11(report: &analysis::AnalysisReport) -> &analysis::Table1Step {
    report
        .table1
        .iter()
        .find(|s| s.step == 11)
        .expect("step 11")
}

#[test]
fn a_search_that_runs_out_of_budget_is_incomplete_and_never_a_pass() {
    let scene = Scene::paper_default();
    let options = AnalysisOptions {
        search: SearchOptions {
            max_work: 10_000,
            ..SearchOptions::default()
        },
        onset: Some(OnsetOptions {
            max_work: 10_000,
            ..OnsetOptions::default()
        }),
        ..AnalysisOptions::default()
    };
    let report = analysis::analyze(&scene, options).expect("valid");
    assert!(!report.critical_points_complete);
    assert!(report.attractors[0].numeric_onset_incomplete);
    assert_eq!(report.attractors[0].numeric_alpha_onset, None);
    let step = step_11(&report);
    assert_eq!(step.status, StepStatus::Unknown, "{}", step.note);
    assert!(
        step.note.contains("ran out of its work budget"),
        "{}",
        step.note
    );

    // With the default budget the same scene is complete and passes.
    let report = analysis::analyze(&scene, AnalysisOptions::default()).expect("valid");
    assert!(report.critical_points_complete);
    assert!(!report.attractors[0].numeric_onset_incomplete);
    assert_eq!(report.index_sum, report.boundary_index);
    assert_eq!(step_11(&report).status, StepStatus::Pass);
}

#[test]
fn an_inconsistent_search_is_never_a_pass() {
    let scene = Scene::paper_default();
    let report = analysis::analyze(
        &scene,
        AnalysisOptions {
            onset: None,
            ..AnalysisOptions::default()
        },
    )
    .expect("valid");
    let field = Field::new(&scene).expect("valid");
    let found = find_critical_points(&field, scene.default_region(), SearchOptions::default());
    // Drop the saddle: the index sum no longer matches the border's index.
    let mut broken = found.clone();
    broken.points.retain(|p| p.kind != CriticalKind::Saddle);
    assert!(!broken.consistent());
    // And a search that lost its global minimum.
    let no_minimum = CriticalPoints {
        points: Vec::new(),
        global_minimum: None,
        spurious_minima: 0,
        ..found.clone()
    };
    for (critical, expected) in [
        (&broken, "Poincaré–Hopf fails"),
        (&no_minimum, "no minimum at all"),
    ] {
        let steps = analysis::table1(
            &scene,
            &report.obstacles,
            &report.attractors,
            Some(critical),
        );
        let step = steps.iter().find(|s| s.step == 11).expect("step 11");
        assert_eq!(step.status, StepStatus::Unknown, "{}", step.note);
        assert!(step.note.contains(expected), "{}", step.note);
    }
}

#[test]
fn the_largest_scene_the_parser_accepts_is_analysed_within_its_budget() {
    // 64 obstacles and 64 attractors heaped on one spot: no locality helps.
    let obstacles: Vec<String> = (0..64)
        .map(|k| {
            format!(
                r#"{{"position": [{}, {}]}}"#,
                1.25 + 0.01 * k as f64,
                0.01 * (k % 5) as f64
            )
        })
        .collect();
    let attractors: Vec<String> = (0..64)
        .map(|k| {
            format!(
                r#"{{"position": [{}, -0.46], "alpha": 0.2}}"#,
                0.64 + 0.01 * k as f64
            )
        })
        .collect();
    let scene = Scene::from_json(&format!(
        r#"{{"goal": {{"position": [2.5, 0]}}, "obstacles": [{}], "attractors": [{}]}}"#,
        obstacles.join(","),
        attractors.join(",")
    ))
    .expect("valid");
    let options = AnalysisOptions {
        onset_work: 20_000_000,
        ..AnalysisOptions::default()
    };
    let report = analysis::analyze(&scene, options).expect("valid");
    // The shared onset budget runs out part of the way; those attractors say so.
    assert!(report.attractors.iter().any(|a| a.numeric_onset_incomplete));
    for attractor in &report.attractors {
        if attractor.numeric_onset_incomplete {
            assert_eq!(attractor.numeric_alpha_onset, None);
        }
    }
}

#[test]
fn the_truncated_field_equals_the_sum_of_every_term() {
    let scene = Scene::from_json(
        r#"{"goal": {"position": [2.5, 0]},
            "obstacles": [{"position": [1.25, 0]}, {"position": [4, 3], "beta": 3, "gamma": 2},
                          {"position": [-2, 1], "beta": 1e6, "gamma": 1e8}],
            "attractors": [{"position": [0.64, -0.46], "alpha_ratio": 0.8},
                           {"position": [3, -3], "alpha": 5, "gamma": 0.5}]}"#,
    )
    .expect("valid");
    let field = Field::new(&scene).expect("valid");
    for k in 0..400 {
        let p = DVec2::new(-4.0 + 0.021 * k as f64, -3.5 + 0.0173 * k as f64);
        let full: f64 = 0.5 * scene.goal.sigma * p.distance_squared(scene.goal.position)
            + field.gaussians().map(|g| g.value(p)).sum::<f64>();
        let gradient = scene.goal.sigma * (p - scene.goal.position)
            + field.gaussians().map(|g| g.gradient(p)).sum::<DVec2>();
        let floor = 1e-12 * scene.goal.sigma;
        assert!(
            (field.value(p) - full).abs() <= floor,
            "{p}: {} vs {full}",
            field.value(p)
        );
        assert!((field.gradient(p) - gradient).length() <= floor, "{p}");
        assert!(
            (field.sample(p).gradient - gradient).length() <= floor,
            "{p}"
        );
    }
}

/// The error of a rejected text is one line, without control characters, of bounded length.
fn check_text(text: &str) {
    match Scene::from_json(text) {
        Ok(scene) => {
            // An accepted scene has a finite field everywhere the robot starts.
            let field = Field::new(&scene).expect("a parsed scene is valid");
            assert!(field.value(scene.robot.start).is_finite());
            assert!(field.gradient(scene.robot.start).is_finite());
        }
        Err(error) => {
            let message = error.to_string();
            assert!(!message.chars().any(char::is_control), "{message:?}");
            assert!(message.chars().count() <= 600, "{} chars", message.len());
        }
    }
}

fn json_value() -> impl Strategy<Value = serde_json::Value> {
    use serde_json::Value;
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>().prop_filter_map("finite", |v| serde_json::Number::from_f64(v)
            .map(Value::Number)),
        prop_oneof![
            Just(-1e308),
            Just(1e308),
            Just(5e-324),
            Just(0.0),
            Just(-0.0),
            Just(1e6),
            Just(1e-6)
        ]
        .prop_filter_map("finite", |v| serde_json::Number::from_f64(v)
            .map(Value::Number)),
        ".{0,12}".prop_map(Value::String),
    ];
    let key = prop_oneof![
        Just("goal".to_owned()),
        Just("position".to_owned()),
        Just("sigma".to_owned()),
        Just("obstacles".to_owned()),
        Just("attractors".to_owned()),
        Just("robot".to_owned()),
        Just("region".to_owned()),
        Just("min".to_owned()),
        Just("max".to_owned()),
        Just("alpha".to_owned()),
        Just("alpha_ratio".to_owned()),
        Just("gamma".to_owned()),
        Just("beta".to_owned()),
        Just("radius".to_owned()),
        Just("start".to_owned()),
        Just("max_time".to_owned()),
        Just("control_rate".to_owned()),
        ".{0,8}",
    ];
    leaf.prop_recursive(5, 64, 6, move |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::btree_map(key.clone(), inner, 0..6)
                .prop_map(|m| Value::Object(m.into_iter().collect())),
        ]
    })
}

/// 512 cases in CI; `PROPTEST_CASES=100000` for a long run.
fn fuzz_cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(512)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: fuzz_cases(), ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic_the_parser(bytes in prop::collection::vec(any::<u8>(), 0..256)) {
        match Scene::from_json_bytes(&bytes) {
            Ok(_) => {}
            Err(error) => {
                let message = error.to_string();
                prop_assert!(!message.chars().any(char::is_control), "{:?}", message);
            }
        }
    }

    #[test]
    fn arbitrary_json_never_panics_the_parser(value in json_value()) {
        check_text(&value.to_string());
    }

    #[test]
    fn any_number_in_a_valid_scene_is_accepted_or_refused_in_one_line(
        slot in 0usize..14,
        number in prop_oneof![any::<f64>(), Just(1e308), Just(-1e308), Just(5e-324), Just(1e-300), Just(0.0)],
    ) {
        let Some(number) = serde_json::Number::from_f64(number) else { return Ok(()) };
        let mut scene: serde_json::Value = serde_json::from_str(
            r#"{"goal": {"position": [2.5, 0], "sigma": 0.5},
                "obstacles": [{"position": [1.25, 0], "radius": 0.135, "beta": 1, "gamma": 80.35}],
                "attractors": [{"position": [0.64, -0.46], "gamma": 17.02, "alpha_ratio": 0.8}],
                "zero_threshold": 0.01,
                "robot": {"start": [0, 0.05], "radius": 0.105, "max_speed": 0.1, "max_acceleration": 0.15,
                          "heading_gain": 5, "control_rate": 30, "goal_tolerance": 0.01, "max_time": 300},
                "region": {"min": [-1, -1.5], "max": [3.5, 1.5]}}"#,
        ).expect("valid JSON");
        let pointer = [
            "/goal/position/0", "/goal/sigma", "/obstacles/0/beta", "/obstacles/0/gamma",
            "/obstacles/0/radius", "/attractors/0/gamma", "/attractors/0/alpha_ratio",
            "/zero_threshold", "/robot/max_speed", "/robot/control_rate", "/robot/max_time",
            "/robot/heading_gain", "/region/max/0", "/region/min/1",
        ][slot];
        if let Some(target) = scene.pointer_mut(pointer) {
            *target = serde_json::Value::Number(number);
        }
        check_text(&scene.to_string());
    }
}
