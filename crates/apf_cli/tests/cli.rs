//! The `apf` command line, end to end: JSON out, CSV out, and every kind of bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn apf(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_apf"))
        .args(args)
        .output()
        .expect("apf runs")
}

fn stdout_json(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

/// A fresh folder for one test's files, removed when it is dropped (also when the test fails).
fn temp_folder() -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix("apf-cli-")
        .tempdir()
        .expect("temp dir")
}

/// Writes `contents` to the file `name` in `dir`.
fn scratch(dir: &tempfile::TempDir, name: &str, contents: &str) -> PathBuf {
    let path = dir.path().join(name);
    std::fs::write(&path, contents).expect("write scene");
    path
}

fn preset_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets/scenes")
        .join(format!("{name}.json"))
}

#[test]
fn analyze_prints_the_report() {
    let path = preset_file("paper-test1");
    let report = stdout_json(&apf(&["analyze", path.to_str().expect("utf-8")]));
    let attractor = &report["attractors"][0];
    for key in [
        "x_prime",
        "condition_18",
        "x_tilde_prime",
        "alpha_tilde",
        "epsilon",
        "alpha",
        "alpha_ratio",
        "active_radius",
        "epsilon_tilde",
        "segment_crosses_obstacle",
        "condition_8",
        "condition_9",
        "numeric_alpha_onset",
    ] {
        assert!(attractor.get(key).is_some(), "missing {key}");
    }
    assert!((attractor["alpha"].as_f64().expect("number") - 0.266).abs() < 5e-4);
    assert!((attractor["alpha_ratio"].as_f64().expect("number") - 0.8).abs() < 1e-12);
    let onset = attractor["numeric_alpha_onset"].as_f64().expect("number");
    let alpha_tilde = attractor["alpha_tilde"].as_f64().expect("number");
    assert!((onset / alpha_tilde - 1.0).abs() < 1e-3);
    assert!(
        report["obstacles"][0]["active_radius"]
            .as_f64()
            .expect("number")
            > 0.25
    );
    assert_eq!(report["spurious_minima"], 0);
    assert_eq!(report["table1"].as_array().expect("steps").len(), 11);
    let first = &report["critical_points"][0];
    assert_eq!(first["kind"], "minimum");
    assert_eq!(first["position"].as_array().expect("pair").len(), 2);
    let global = report["global_minimum"].as_array().expect("pair");
    assert!((global[0].as_f64().expect("x") - 2.5).abs() < 1e-3);
}

#[test]
fn analyze_writes_null_where_a_value_does_not_exist() {
    let dir = temp_folder();
    let path = scratch(
        &dir,
        "near.json",
        r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [0.2, 0], "alpha": 0.1}]}"#,
    );
    let report = stdout_json(&apf(&[
        "analyze",
        "--no-onset",
        path.to_str().expect("utf-8"),
    ]));
    let attractor = &report["attractors"][0];
    assert_eq!(attractor["condition_18"], false);
    for key in [
        "alpha_tilde",
        "x_tilde_prime",
        "epsilon",
        "alpha_ratio",
        "numeric_alpha_onset",
    ] {
        assert!(attractor[key].is_null(), "{key} should be null");
    }
}

#[test]
fn simulate_prints_json_and_writes_csv() {
    let path = preset_file("paper-test1");
    let dir = temp_folder();
    let csv = dir.path().join("run.csv");
    let out = apf(&[
        "simulate",
        path.to_str().expect("utf-8"),
        "--csv",
        csv.to_str().expect("utf-8"),
    ]);
    let run = stdout_json(&out);
    assert_eq!(run["model"], "unicycle");
    assert_eq!(run["outcome"], "reached");
    for key in [
        "time",
        "final_position",
        "path_length",
        "min_clearance",
        "steps",
    ] {
        assert!(run.get(key).is_some(), "missing {key}");
    }
    let text = std::fs::read_to_string(&csv).expect("csv written");
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,x,y,theta,v,omega"));
    let first: Vec<f64> = lines
        .next()
        .expect("a row")
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    assert_eq!(first[..3], [0.0, 0.0, 0.05]);
    let rows = text.lines().count() - 1;
    assert_eq!(rows as u64, run["steps"].as_u64().expect("steps") + 1);
    // `--csv -` prints the same CSV on standard output, in place of the JSON (it wrote a file
    // named `-`), and leaves no such file.
    let piped = apf(&["simulate", path.to_str().expect("utf-8"), "--csv", "-"]);
    assert!(piped.status.success());
    assert_eq!(String::from_utf8_lossy(&piped.stdout), text);
    assert!(!Path::new("-").exists());

    let point = stdout_json(&apf(&[
        "simulate",
        path.to_str().expect("utf-8"),
        "--model",
        "point",
    ]));
    assert_eq!(point["model"], "point");
    assert_eq!(point["outcome"], "reached");
}

#[test]
fn presets_list_and_print() {
    let out = apf(&["presets"]);
    assert!(out.status.success());
    let list = String::from_utf8_lossy(&out.stdout);
    for name in [
        "paper-test1",
        "paper-test1-ys010",
        "paper-test1-ys015",
        "paper-test2",
        "paper-test3",
        "paper-test3-alpha060",
        "paper-test3-alpha040",
        "paper-fig2b-local-minimum",
    ] {
        assert!(
            list.lines().any(|l| l.starts_with(name)),
            "{name} not listed"
        );
        let scene = stdout_json(&apf(&["preset", name]));
        assert!(scene["goal"]["position"].is_array());
    }
    let unknown = apf(&["preset", "nope"]);
    assert_eq!(unknown.status.code(), Some(2));
    // The short name on the viewer's button is the same preset.
    assert_eq!(
        stdout_json(&apf(&["preset", "test1"])),
        stdout_json(&apf(&["preset", "paper-test1"]))
    );
}

#[test]
fn bench_prints_timings_of_the_work_it_was_asked_for() {
    let report = stdout_json(&apf(&[
        "bench", "--grid", "64", "--levels", "6", "--repeat", "3",
    ]));
    assert_eq!(
        (report["grid"].as_u64(), report["repeat"].as_u64()),
        (Some(64), Some(3))
    );
    assert_eq!(
        report["levels"].as_array().map(Vec::len),
        Some(6),
        "the isoline levels asked for"
    );
    assert!(
        report["isoline_vertices"].as_u64().expect("a count") > 0,
        "the isolines drawn"
    );
    let ms = |key: &str| {
        report[key]
            .as_f64()
            .unwrap_or_else(|| panic!("{key}: not a number"))
    };
    let steps = [
        "grid_ms",
        "isolines_ms",
        "streamlines_ms",
        "critical_points_ms",
        "simulation_ms",
    ];
    for key in steps
        .into_iter()
        .chain(["grid_plus_isolines_ms", "total_ms"])
    {
        assert!(ms(key).is_finite() && ms(key) > 0.0, "{key} = {}", ms(key));
    }
    // Every step does real work, so the total is the longest step at least.
    let longest = steps.map(ms).into_iter().fold(0.0, f64::max);
    assert!(
        ms("total_ms") >= longest,
        "total {} < {longest}",
        ms("total_ms")
    );
}

/// Each bad input exits with 2 and one stderr line naming the file, the field and the problem.
#[test]
fn bad_input_is_one_line_naming_file_and_field() {
    let deep = "[".repeat(100_000);
    let cases = [
        (
            "broken.json",
            r#"{"goal": {"position": [0, 0]"#,
            "goal: the text ends in line 1 before the scene is complete (is it cut short?)",
        ),
        (
            "nogoal.json",
            r#"{"obstacles": []}"#,
            "scene: missing field `goal`",
        ),
        (
            "gamma.json",
            r#"{"goal": {"position": [0, 0]}, "obstacles": [{"position": [1, 0], "gamma": -3}]}"#,
            "obstacles[0].gamma: must be a finite number greater than zero, got -3",
        ),
        (
            "zerogamma.json",
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [1, 0], "gamma": 0, "alpha": 1}]}"#,
            "attractors[0].gamma: must be a finite number greater than zero, got 0",
        ),
        (
            "sigma.json",
            r#"{"goal": {"position": [0, 0], "sigma": 0}}"#,
            "goal.sigma: must be a finite number greater than zero, got 0",
        ),
        (
            "both.json",
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [3, 0], "alpha": 0.1, "alpha_ratio": 0.5}]}"#,
            "attractors[0]: give exactly one of `alpha` and `alpha_ratio`",
        ),
        (
            "ratio.json",
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [0.1, 0], "alpha_ratio": 0.5}]}"#,
            "attractors[0].alpha_ratio: alpha_ratio needs the bound α̃",
        ),
        (
            "three.json",
            r#"{"goal": {"position": [2.5, 0, 1]}}"#,
            "goal.position: the list has more items than it takes (a point is [x, y]",
        ),
        (
            "nan.json",
            r#"{"goal": {"position": [NaN, 0]}}"#,
            "goal.position[0]: a value is not JSON: write numbers as 0.5",
        ),
        (
            "seed.json",
            r#"{"goal": {"position": [0, 0]}, "robot": {"seed": 18446744073709551616}}"#,
            "robot.seed: must be a whole number from 0 to 18446744073709551615, got 1.8",
        ),
        (
            "link.json",
            r#"{"goal": {"position": [0, 0]}, "attractors": [{"position": [1, 1], "attached_to": -1}]}"#,
            "attractors[0].attached_to: must be a whole number from 0 (an index), got -1",
        ),
        (
            "deep.json",
            deep.as_str(),
            "scene: must be a JSON object, got an array",
        ),
    ];
    let dir = temp_folder();
    for (file, contents, expected) in cases {
        let path = scratch(&dir, file, contents);
        let path_text = path.to_str().expect("utf-8");
        for command in ["analyze", "simulate"] {
            let out = apf(&[command, path_text]);
            assert_eq!(out.status.code(), Some(2), "{command} {file}");
            assert!(out.stdout.is_empty());
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(stderr.lines().count(), 1, "{command} {file}: {stderr}");
            let want = format!("apf: {path_text}: {expected}");
            assert!(
                stderr.starts_with(&want),
                "{command} {file}:\n  gave {stderr}  want {want}"
            );
            assert!(!stderr.contains("panicked") && !stderr.contains("backtrace"));
        }
    }
    // Usage errors are one line too (clap's usage block left to `apf help`).
    let paper = preset_file("paper-test1");
    let paper = paper.to_str().expect("utf-8");
    for args in [
        vec!["field", paper, "0x10", "0"],
        vec![
            "sweep",
            paper,
            "--param",
            "robot.start.1",
            "--from",
            "0",
            "--to",
            "1",
            "--count",
            "-1",
        ],
        vec!["render"],
        vec!["simulate", paper, "--model", "bad"],
        vec!["bogus"],
    ] {
        let out = apf(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(stderr.lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.starts_with("apf: ") && stderr.contains("apf help"),
            "{stderr}"
        );
    }
    let model =
        String::from_utf8_lossy(&apf(&["simulate", paper, "--model", "bad"]).stderr).into_owned();
    assert!(
        model.contains("[possible values: unicycle, point]"),
        "{model}"
    );
    let help = apf(&["--help"]);
    assert_eq!(help.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&help.stdout).contains("Usage: apf"));
    let missing = apf(&["analyze", "/no/such/scene.json"]);
    assert_eq!(missing.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert_eq!(stderr.lines().count(), 1);
    assert!(
        stderr.starts_with("apf: /no/such/scene.json: cannot read the file:"),
        "{stderr}"
    );
}

#[test]
fn render_writes_an_svg_with_the_expected_elements_and_a_png_of_the_asked_size() {
    let scene = preset_file("paper-test1");
    let folder = temp_folder();
    let dir = folder.path();
    let svg_path = dir.join("fig.svg");
    let out = apf(&[
        "render",
        scene.to_str().expect("utf-8"),
        "--out",
        svg_path.to_str().expect("utf-8"),
        "--size",
        "900x700",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&svg_path).expect("svg written");
    assert!(svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains(r#"width="900" height="700""#));
    assert!(svg.contains("data:image/png;base64,"), "the heatmap raster");
    assert!(
        svg.contains("x [m]") && svg.contains("y [m]"),
        "axes in metres"
    );
    assert!(svg.contains("U_t (log)"), "the colorbar");
    assert!(svg.contains(r#"id="legend""#) && svg.contains("unicycle path (reached)"));
    assert!(
        svg.matches("<path ").count() > 50,
        "isolines and streamlines"
    );

    let png_path = dir.join("fig.png");
    let out = apf(&[
        "render",
        scene.to_str().expect("utf-8"),
        "--out",
        png_path.to_str().expect("utf-8"),
        "--size",
        "640x480",
        "--layers",
        "heatmap,path",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let png = std::fs::read(&png_path).expect("png written");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let width = u32::from_be_bytes([png[16], png[17], png[18], png[19]]);
    let height = u32::from_be_bytes([png[20], png[21], png[22], png[23]]);
    assert_eq!((width, height), (640, 480));

    let bad = apf(&[
        "render",
        scene.to_str().expect("utf-8"),
        "--out",
        png_path.to_str().expect("utf-8"),
        "--layers",
        "heatmap,colour",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&bad.stderr).starts_with("apf: --layers: unknown layer `colour`")
    );
}

/// A figure error about the input exits with 2 and names `apf render`'s flag; no title, however
/// strange, makes the PNG fail to render.
#[test]
fn render_refuses_bad_input_with_2_and_draws_any_title() {
    let scene = preset_file("paper-test1");
    let scene = scene.to_str().expect("utf-8");
    let folder = temp_folder();
    let dir = folder.path();
    let png = dir.join("title.png");
    let png = png.to_str().expect("utf-8");
    let refused = |args: &[&str], expected: &str| {
        let out = apf(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end(), expected, "{args:?}");
    };
    refused(
        &["render", scene, "--out", png, "--size", "100x100"],
        "apf: --size: each side must be between 200 and 8000 pixels, got 100x100",
    );
    // One range for a count of paths, whichever end it misses.
    for count in ["501", "0"] {
        refused(
            &[
                "render",
                scene,
                "--out",
                png,
                "--sweep",
                "robot.start.1",
                "--from",
                "0",
                "--to",
                "0.1",
                "--count",
                count,
            ],
            &format!(
                "apf: --count: must be between 1 and 500 (the paths a figure draws), got {count}"
            ),
        );
    }
    refused(
        &[
            "render",
            scene,
            "--out",
            png,
            "--sweep",
            "robot.start.1",
            "--from",
            "0",
            "--to",
            "inf",
            "--count",
            "2",
        ],
        "apf: --from, --to: must be finite numbers, got 0 and inf",
    );
    // A control character cannot be written in XML; it used to make the PNG fail with status 1.
    let out = apf(&[
        "render",
        scene,
        "--out",
        png,
        "--size",
        "400x300",
        "--layers",
        "path",
        "--title",
        "test\u{1} 1\u{1b}[2J",
    ]);
    assert!(
        out.status.success(),
        "{:?}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let bytes = std::fs::read(png).expect("png written");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn sweep_gives_one_row_per_run_deterministically() {
    let scene = preset_file("paper-test1");
    let path = scene.to_str().expect("utf-8");
    let args = [
        "sweep",
        path,
        "--param",
        "robot.start.1",
        "--from",
        "0.05",
        "--to",
        "0.15",
        "--count",
        "5",
    ];
    let first = stdout_json(&apf(&args));
    let second = stdout_json(&apf(&args));
    assert_eq!(first, second, "parallel runs give the same rows");
    let runs = first["runs"].as_array().expect("rows");
    assert_eq!(runs.len(), 5);
    for (k, run) in runs.iter().enumerate() {
        assert_eq!(run["index"], k);
        assert_eq!(run["outcome"], "reached");
        assert_eq!(run["side"], "right");
    }
    assert!((runs[4]["value"].as_f64().expect("value") - 0.15).abs() < 1e-12);

    let dir = temp_folder();
    let csv = dir.path().join("sweep.csv");
    let out = apf(&[
        "sweep",
        path,
        "--param",
        "attractors.0.alpha_ratio",
        "--from",
        "0.4",
        "--to",
        "0.9",
        "--count",
        "3",
        "--model",
        "point",
        "--out",
        csv.to_str().expect("utf-8"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).expect("csv");
    assert_eq!(text.lines().count(), 4);
    assert!(text.starts_with("index,attractors.0.alpha_ratio,outcome,side,"));

    let bad = apf(&[
        "sweep",
        path,
        "--param",
        "robot.strat.1",
        "--from",
        "0",
        "--to",
        "1",
        "--count",
        "3",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(
        stderr.trim_end(),
        "apf: --param robot.strat.1: `robot` has no field `strat`"
    );
    let none = apf(&[
        "sweep",
        path,
        "--param",
        "robot.start.1",
        "--from",
        "0",
        "--to",
        "1",
        "--count",
        "0",
    ]);
    assert_eq!(none.status.code(), Some(2));
    assert_eq!(
        String::from_utf8_lossy(&none.stderr).trim_end(),
        "apf: --count: must be between 1 and 100000, got 0"
    );
}

#[test]
fn render_overlays_a_sweep_family_as_in_figure_12a() {
    let scene = preset_file("paper-test3");
    let folder = temp_folder();
    let dir = folder.path();
    // `apf render` of test 3 with the family of α/α̃ from 0.4 to 0.9 in 6 runs, over `param`.
    let render = |out: &Path, param: &str| {
        apf(&[
            "render",
            scene.to_str().expect("utf-8"),
            "--out",
            out.to_str().expect("utf-8"),
            "--layers",
            "isolines,path",
            "--sweep",
            param,
            "--from",
            "0.4",
            "--to",
            "0.9",
            "--count",
            "6",
        ])
    };
    let svg_path = dir.join("fig12a.svg");
    let out = render(&svg_path, "attractors.0.alpha_ratio");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&svg_path).expect("svg written");
    let family = svg
        .split(r#"<g id="family">"#)
        .nth(1)
        .and_then(|rest| rest.split("</g>").next())
        .expect("a family group");
    // Each member: a black outline and its coloured line.
    assert_eq!(family.matches("<path ").count(), 12);
    assert!(
        svg.contains("α_a[0] = 0.4 α̃ … 0.9 α̃ (6 runs)"),
        "the family's legend entry"
    );
    // The same family, drawn twice, is the same figure.
    let again = dir.join("again.svg");
    assert!(render(&again, "attractors.0.alpha_ratio").status.success());
    assert_eq!(std::fs::read_to_string(&again).expect("svg"), svg);

    let bad = render(&svg_path, "attractors.7.alpha_ratio");
    assert_eq!(bad.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(
        stderr.trim_end(),
        "apf: --sweep attractors.7.alpha_ratio: index 7 is out of range: `attractors` has 1 entry, index 0"
    );
    // The failed render left the earlier figure as it was.
    assert_eq!(std::fs::read_to_string(&svg_path).expect("svg"), svg);
}
