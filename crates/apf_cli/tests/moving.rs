//! Moving obstacles from the command line: `--at` for `analyze` and `field`, the closest approach
//! in `simulate`, the obstacles' columns in its CSV, and a sweep over the noise seed.

use std::path::PathBuf;
use std::process::{Command, Output};

fn apf(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_apf"))
        .args(args)
        .output()
        .expect("apf runs")
}

fn preset(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../assets/scenes/{name}.json"))
        .display()
        .to_string()
}

fn json(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("JSON")
}

#[test]
fn analyze_and_field_at_a_time_see_the_obstacle_where_it_is_then() {
    let scene = preset("crossing-obstacle");
    // The obstacle starts at (1.5, −2.4) and moves up at 0.15 m/s.
    for (at, y) in [("0", -2.4), ("10", -0.9), ("16", 0.0)] {
        let report = json(&apf(&["analyze", &scene, "--no-onset", "--at", at]));
        let position = &report["obstacles"][0]["position"];
        assert!(
            (position[1].as_f64().expect("y") - y).abs() < 1e-9,
            "{at}: {position}"
        );
        // The attached attractor keeps its offset (−0.8, 0.4).
        let attractor = &report["attractors"][0]["position"];
        assert!(
            (attractor[1].as_f64().expect("y") - (y + 0.4)).abs() < 1e-9,
            "{attractor}"
        );
    }
    // U_t at the obstacle's place at t = 16 s holds its peak β = 1 over the bowl, less the
    // attached attractor's 0.6 e^{−1.6} = 0.12 that arrives with it.
    let later = json(&apf(&["field", &scene, "1.5", "0", "--at", "16"]));
    let earlier = json(&apf(&["field", &scene, "1.5", "0"]));
    let u = |report: &serde_json::Value| report["points"][0]["potential"].as_f64().expect("U");
    let rise = u(&later) - u(&earlier);
    assert!(
        (rise - (1.0 - 0.6 * (-1.6f64).exp())).abs() < 0.01,
        "{rise}"
    );
    for bad in ["-1", "nan", "1e300"] {
        let output = apf(&["analyze", &scene, "--at", bad]);
        assert!(!output.status.success(), "--at {bad}");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            stderr.starts_with("apf: --at: must be a time from 0"),
            "{stderr}"
        );
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
    // A time within range at which the obstacle has moved past the coordinates' bounds is
    // `--at`'s fault, not the file's: the line names `--at` and says where the obstacle is.
    for command in ["analyze", "field"] {
        let mut args = vec![command, scene.as_str(), "--at", "1e6"];
        if command == "field" {
            args.extend(["0", "0"]);
        }
        let output = apf(&args);
        assert_eq!(output.status.code(), Some(2), "{command}");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            stderr.starts_with(
                "apf: --at: at t = 1e6 s the moving scene is out of bounds: \
                 obstacles[0].position[1]: must be a finite coordinate within ±10000 m"
            ),
            "{stderr}"
        );
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
}

#[test]
fn simulate_reports_the_closest_approach_and_writes_the_obstacles_positions() {
    let folder = tempfile::tempdir().expect("temp dir");
    let dir = folder.path();
    let csv = dir.join("path.csv");
    let scene = preset("crossing-obstacle");
    let run = json(&apf(&[
        "simulate",
        &scene,
        "--csv",
        csv.to_str().expect("utf-8"),
    ]));
    assert_eq!(run["outcome"], "reached");
    let approach = &run["closest_approaches"][0];
    assert_eq!(approach["obstacle"], 0);
    let gap = approach["gap"].as_f64().expect("gap");
    assert!(gap > 0.0 && (gap - run["min_clearance"].as_f64().expect("clearance")).abs() < 1e-12);
    let text = std::fs::read_to_string(&csv).expect("CSV");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,x,y,theta,v,omega,o0_x,o0_y"));
    // The obstacle's column at t = 10 s: (1.5, −2.4 + 0.15 · 10).
    let row = lines
        .find(|l| l.starts_with("10.000000,"))
        .expect("a row at 10 s");
    let fields: Vec<f64> = row.split(',').map(|f| f.parse().expect("number")).collect();
    assert_eq!(fields.len(), 8);
    assert!(
        (fields[6] - 1.5).abs() < 1e-9 && (fields[7] + 0.9).abs() < 1e-9,
        "{row}"
    );
    // A still scene keeps its old columns and has no closest approaches.
    let still = json(&apf(&[
        "simulate",
        &preset("paper-test1"),
        "--csv",
        csv.to_str().expect("utf-8"),
    ]));
    assert!(still.get("closest_approaches").is_none());
    let text = std::fs::read_to_string(&csv).expect("CSV");
    assert_eq!(text.lines().next(), Some("t,x,y,theta,v,omega"));
}

#[test]
fn a_sweep_over_the_seed_spreads_the_noisy_outcomes() {
    let report = json(&apf(&[
        "sweep",
        &preset("paper-test1-short-sight-noisy"),
        "--param",
        "robot.seed",
        "--from",
        "1",
        "--to",
        "6",
        "--count",
        "6",
    ]));
    let runs = report["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 6);
    let clearances: Vec<f64> = runs
        .iter()
        .map(|r| r["min_clearance"].as_f64().expect("clearance"))
        .collect();
    let spread = clearances.iter().copied().fold(f64::MIN, f64::max)
        - clearances.iter().copied().fold(f64::MAX, f64::min);
    assert!(spread > 1e-3, "{clearances:?}");
    // A seed that is not a whole number is refused in one line.
    let output = apf(&[
        "sweep",
        &preset("paper-test1-short-sight-noisy"),
        "--param",
        "robot.seed",
        "--from",
        "0.5",
        "--to",
        "1",
        "--count",
        "2",
    ]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("robot.seed"), "{stderr}");
}
