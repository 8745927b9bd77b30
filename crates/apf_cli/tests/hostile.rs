//! The `apf` command line against a careless or hostile user: closed pipes, endless or huge
//! input, broken error lines, outputs aimed at the input, values where f64 breaks down, runaway
//! work. Each test failed before the fix it guards.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn apf() -> Command {
    Command::new(env!("CARGO_BIN_EXE_apf"))
}

fn run(args: &[&str]) -> Output {
    apf().args(args).output().expect("apf runs")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A fresh folder for one test, removed when it is dropped (also when the test fails).
fn folder(test: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("apf-hostile-{test}-"))
        .tempdir()
        .expect("temp dir")
}

fn write(dir: &Path, name: &str, contents: impl AsRef<[u8]>) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write");
    path
}

fn paper_scene() -> String {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes/paper-test1.json");
    std::fs::read_to_string(path).expect("preset file")
}

/// One line on stderr, starting `apf: `, and exit status 2.
fn assert_refused(output: &Output, expected: &str) {
    let message = stderr(output);
    assert_eq!(output.status.code(), Some(2), "stderr: {message}");
    assert!(message.starts_with("apf: "), "{message}");
    assert_eq!(
        message.trim_end().lines().count(),
        1,
        "one line: {message:?}"
    );
    assert!(
        message.contains(expected),
        "want `{expected}` in: {message}"
    );
    assert!(!message.contains("panicked"), "{message}");
}

#[test]
fn a_closed_stdout_ends_every_printing_command_quietly() {
    let scratch = folder("pipe");
    let dir = scratch.path();
    let scene = write(dir, "scene.json", paper_scene());
    let scene = scene.to_str().expect("utf-8");
    let commands: [&[&str]; 6] = [
        &["presets"],
        &["preset", "paper-test1"],
        &["analyze", "--no-onset", scene],
        &["simulate", scene],
        &[
            "bench",
            "--grid",
            "16",
            "--levels",
            "2",
            "--streamlines",
            "2",
            "--repeat",
            "1",
        ],
        &[
            "sweep",
            scene,
            "--param",
            "robot.start.1",
            "--from",
            "0.05",
            "--to",
            "0.1",
            "--count",
            "2",
        ],
    ];
    for args in commands {
        // A pipe whose reader is gone: every write fails with EPIPE.
        let (reader, writer) = std::io::pipe().expect("pipe");
        drop(reader);
        let output = apf()
            .args(args)
            .stdout(writer)
            .stderr(Stdio::piped())
            .output()
            .expect("apf runs");
        let message = stderr(&output);
        assert!(
            output.status.success(),
            "{args:?}: {:?} {message}",
            output.status
        );
        assert!(message.is_empty(), "{args:?}: {message}");
    }
}

#[test]
fn endless_and_huge_input_is_refused_in_bounded_time() {
    let started = Instant::now();
    let output = run(&["analyze", "/dev/zero"]);
    assert_refused(
        &output,
        "scene: too large (1048577 bytes or more; at most 1048576",
    );
    let output = apf()
        .args(["analyze", "-"])
        .stdin(std::fs::File::open("/dev/urandom").expect("urandom"))
        .output()
        .expect("apf runs");
    assert_refused(&output, "too large");
    let scratch = folder("huge");
    let dir = scratch.path();
    let obstacles = vec![r#"{"position": [1, 0]}"#; 100_000].join(",");
    let huge = write(
        dir,
        "huge.json",
        format!(r#"{{"goal": {{"position": [0, 0]}}, "obstacles": [{obstacles}]}}"#),
    );
    assert_refused(
        &run(&["analyze", huge.to_str().expect("utf-8")]),
        "too large",
    );
    // Generous: the point is that nothing reads without bound (it took 20 s and 6.7 GB before).
    assert!(started.elapsed() < Duration::from_secs(30));
}

#[test]
fn the_error_line_cannot_be_broken() {
    let scratch = folder("line");
    let dir = scratch.path();
    let nasty = write(
        dir,
        "nasty.json",
        "{\"goal\": {\"position\": [0, 0]}, \"a\\nb\\u0007\\u001b[31m\\t\\u0000\": 1}",
    );
    let output = run(&["analyze", nasty.to_str().expect("utf-8")]);
    assert_refused(&output, r"unknown field `a\nb\u{7}\u{1b}[31m\t\u{0}`");
    assert!(!stderr(&output).trim_end().chars().any(char::is_control));

    let long_key = "k".repeat(1_000_000);
    let long = write(
        dir,
        "long.json",
        format!(r#"{{"goal": {{"position": [0, 0]}}, "{long_key}": 1}}"#),
    );
    let output = run(&["analyze", long.to_str().expect("utf-8")]);
    assert_refused(&output, "kkk…");
    assert!(
        stderr(&output).len() < 1000,
        "{} bytes",
        stderr(&output).len()
    );

    let array = write(dir, "array.json", "[[[1, 2]]]");
    assert_refused(
        &run(&["analyze", array.to_str().expect("utf-8")]),
        "scene: must be a JSON object, got an array",
    );
    // Arrays that serde cannot read as a scene either are refused for their shape too.
    for (name, text) in [
        ("numbers.json", "[1, 2]"),
        ("empty_list.json", "[]"),
        ("number.json", "7"),
    ] {
        let file = write(dir, name, text);
        let output = run(&["analyze", file.to_str().expect("utf-8")]);
        assert_refused(&output, "scene: must be a JSON object, got ");
    }
    // JSON syntax in plain words, after the field (the top level's is `scene`) and the place.
    for (name, text, expected) in [
        (
            "empty.json",
            "",
            "scene: the text is empty (a scene file starts with {)",
        ),
        (
            "blank.json",
            "  \n\n\t \n",
            "scene: the text is empty (a scene file starts with {)",
        ),
        (
            "newline.json",
            "{\"goal\": {\"position\": [0, 0]}, \"a\nb\": 1}",
            "scene: a string holds a line break or a control character (line 2, column 0)",
        ),
    ] {
        let file = write(dir, name, text);
        assert_refused(&run(&["analyze", file.to_str().expect("utf-8")]), expected);
    }
    let number = write(dir, "goal_number.json", r#"{"goal": 5}"#);
    assert_refused(
        &run(&["analyze", number.to_str().expect("utf-8")]),
        "goal: must be a JSON object, got a number",
    );
    let part = write(dir, "part.json", r#"{"goal": [[1, 2], 0.5]}"#);
    assert_refused(
        &run(&["analyze", part.to_str().expect("utf-8")]),
        "goal: must be a JSON object, got an array",
    );
    // serde's other words in plain ones, its place in the form of the rest.
    for (name, text, expected) in [
        (
            "map.json",
            r#"{"goal": {"position": [0, 0]}, "obstacles": {"a": 1}}"#,
            "obstacles: must be a list [...], got an object (line 1, column ",
        ),
        (
            "unknown.json",
            r#"{"goal": {"position": [0, 0]}, "zz": 1}"#,
            "zz: unknown field `zz`, expected one of `goal`",
        ),
    ] {
        let file = write(dir, name, text);
        let output = run(&["analyze", file.to_str().expect("utf-8")]);
        assert_refused(&output, expected);
        let line = stderr(&output);
        assert!(
            !line.contains(" at line ") && line.trim_end().ends_with(')'),
            "{line}"
        );
    }
    // Lists nested past serde's limit are refused as that, not at a path inside them.
    let deep = write(
        dir,
        "deep.json",
        format!(
            r#"{{"goal": {{"position": [0, 0]}}, "obstacles": [{}"#,
            "[".repeat(5000)
        ),
    );
    assert_refused(
        &run(&["analyze", deep.to_str().expect("utf-8")]),
        "scene: the lists and objects nest more than 128 deep (line 1, column ",
    );

    let mut bom = vec![0xef, 0xbb, 0xbf];
    bom.extend_from_slice(br#"{"goal": {"position": [1, 2]}}"#);
    let bom = write(dir, "bom.json", bom);
    let output = run(&["analyze", "--no-onset", bom.to_str().expect("utf-8")]);
    assert!(output.status.success(), "{}", stderr(&output));

    let latin1 = write(
        dir,
        "latin1.json",
        b"{\"goal\": {\"position\": [0, 0]}, \"\xe9\": 1}",
    );
    assert_refused(
        &run(&["analyze", latin1.to_str().expect("utf-8")]),
        "scene: not UTF-8 text (invalid byte at offset 32)",
    );
}

#[test]
fn values_where_the_mathematics_breaks_down_are_refused_with_their_range() {
    let scratch = folder("ranges");
    let dir = scratch.path();
    let cases = [
        (
            r#"{"goal": {"position": [2.5, 0]}, "obstacles": [{"position": [1, 0], "beta": 1e308}]}"#,
            "obstacles[0].beta: must be at most 1e6, got 1e308; beyond it the products",
        ),
        (
            r#"{"goal": {"position": [2.5, 0], "sigma": 1e308}}"#,
            "goal.sigma: must be between 1e-6 and 1e6, got 1e308",
        ),
        (
            r#"{"goal": {"position": [2.5, 0], "sigma": 1.5e308}, "attractors": [{"position": [0.6, -0.4], "alpha_ratio": 0.5}]}"#,
            "goal.sigma: must be between 1e-6 and 1e6, got 1.5e308",
        ),
        (
            r#"{"goal": {"position": [2.5, 0]}, "attractors": [{"position": [1, 0], "gamma": 1e300, "alpha": 1}]}"#,
            "attractors[0].gamma: must be between 1e-6 and 1e8, got 1e300",
        ),
        (
            r#"{"goal": {"position": [2.5, 0]}, "robot": {"control_rate": 5e-324}}"#,
            "robot.control_rate: must be between 0.1 and 10000, got 5e-324",
        ),
        (
            r#"{"goal": {"position": [2.5, 0]}, "robot": {"max_speed": 1e300}}"#,
            "robot.max_speed: must be at most 1000, got 1e300",
        ),
        (
            r#"{"goal": {"position": [2.5, 0]}, "region": {"min": [0, 0], "max": [1e-300, 1e-300]}}"#,
            "region: `max` must exceed `min` by at least 0.001 m",
        ),
        (
            r#"{"goal": {"position": [2.5, 0]}, "robot": {"max_time": 1e9}}"#,
            "robot.max_time: max_time × control_rate = 3e10 control ticks, more than the limit of 2e6",
        ),
    ];
    for (index, (text, expected)) in cases.iter().enumerate() {
        let path = write(dir, &format!("case{index}.json"), text);
        assert_refused(&run(&["analyze", path.to_str().expect("utf-8")]), expected);
    }
}

#[test]
fn an_output_file_is_never_the_input() {
    let scratch = folder("overwrite");
    let dir = scratch.path();
    let original = paper_scene();
    let scene = write(dir, "scene.json", &original);
    let link = dir.join("link.json");
    std::os::unix::fs::symlink(&scene, &link).expect("symlink");
    let scene_arg = scene.to_str().expect("utf-8");
    for target in [
        scene.to_str().expect("utf-8"),
        link.to_str().expect("utf-8"),
    ] {
        let attempts: [Vec<&str>; 3] = [
            vec![
                "sweep",
                scene_arg,
                "--param",
                "robot.start.1",
                "--from",
                "0",
                "--to",
                "0.1",
                "--count",
                "2",
                "--out",
                target,
            ],
            vec!["simulate", scene_arg, "--csv", target],
            vec!["render", scene_arg, "--out", target],
        ];
        for args in attempts {
            assert_refused(&run(&args), "this is the input file");
            assert_eq!(
                std::fs::read_to_string(&scene).expect("scene"),
                original,
                "{args:?}"
            );
        }
    }
    // A failed write leaves neither half a file nor a temporary one.
    let missing = dir.join("no-such-folder").join("out.csv");
    let output = run(&[
        "simulate",
        scene_arg,
        "--csv",
        missing.to_str().expect("utf-8"),
    ]);
    assert_refused(&output, "cannot write the file");
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .expect("dir")
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // A good output replaces an existing file whole.
    let csv = write(dir, "path.csv", "old contents that are longer than nothing");
    let output = run(&["simulate", scene_arg, "--csv", csv.to_str().expect("utf-8")]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        std::fs::read_to_string(&csv)
            .expect("csv")
            .starts_with("t,x,y,theta,v,omega\n")
    );
    // It keeps the file's permissions, and an output through a symbolic link writes the file
    // the link names and keeps the link (the rename replaced the link with a file, and an
    // existing file came back with the default mode).
    use std::os::unix::fs::PermissionsExt as _;
    std::fs::set_permissions(&csv, std::fs::Permissions::from_mode(0o600)).expect("chmod");
    let output = run(&["simulate", scene_arg, "--csv", csv.to_str().expect("utf-8")]);
    assert!(output.status.success(), "{}", stderr(&output));
    let mode = std::fs::metadata(&csv).expect("csv").permissions().mode();
    assert_eq!(mode & 0o777, 0o600, "{mode:o}");
    std::fs::create_dir(dir.join("real")).expect("folder");
    let figure = write(&dir.join("real"), "figure.svg", "old");
    let link = dir.join("figure-link.svg");
    std::os::unix::fs::symlink("real/figure.svg", &link).expect("symlink");
    let output = run(&["render", scene_arg, "--out", link.to_str().expect("utf-8")]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(link.is_symlink(), "the link stays a link");
    assert!(
        std::fs::read_to_string(&figure)
            .expect("figure")
            .starts_with("<svg"),
        "the file it names holds the figure"
    );
    // A chain of links that ends nowhere creates the file at its end, every link kept.
    let first = dir.join("first.svg");
    std::os::unix::fs::symlink("second.svg", &first).expect("symlink");
    std::os::unix::fs::symlink("real/third.svg", dir.join("second.svg")).expect("symlink");
    let output = run(&["render", scene_arg, "--out", first.to_str().expect("utf-8")]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(first.is_symlink() && dir.join("second.svg").is_symlink());
    assert!(
        std::fs::read_to_string(dir.join("real").join("third.svg"))
            .expect("created at the chain's end")
            .starts_with("<svg")
    );
}

#[test]
fn sweep_messages_name_the_file_and_never_blame_the_parameter_with_nan() {
    let scratch = folder("messages");
    let dir = scratch.path();
    let scene = write(dir, "scene.json", paper_scene());
    let scene = scene.to_str().expect("utf-8");
    let output = run(&[
        "sweep",
        scene,
        "--param",
        "goal.sigma",
        "--from",
        "-1",
        "--to",
        "1",
        "--count",
        "3",
    ]);
    assert_refused(
        &output,
        &format!(
            "{scene}: goal.sigma = -1: goal.sigma: must be a finite number greater than zero, got -1"
        ),
    );
    let output = run(&[
        "sweep",
        scene,
        "--param",
        "robot.start.1",
        "--from",
        "1e308",
        "--to",
        "-1e308",
        "--count",
        "3",
    ]);
    let message = stderr(&output);
    assert!(!message.contains("NaN"), "{message}");
    assert_refused(
        &output,
        "robot.start[1]: must be a finite coordinate within ±10000 m, got 1e308",
    );
    // The family's total work is capped before any run.
    let output = run(&[
        "sweep",
        scene,
        "--param",
        "robot.start.1",
        "--from",
        "0",
        "--to",
        "0.1",
        "--count",
        "30000",
    ]);
    assert_refused(&output, "apf: --count: 30000 runs of up to");
    assert_refused(
        &output,
        "more than the limit of 2e8; lower the count or robot.max_time",
    );
}

#[test]
fn a_long_run_renders_a_figure_of_bounded_size() {
    let scratch = folder("render");
    let dir = scratch.path();
    // 2·10⁵ ticks along a straight 100 m line.
    let scene = write(
        dir,
        "long.json",
        r#"{"goal": {"position": [50, 0]}, "robot": {"start": [-50, 0], "max_speed": 1, "max_acceleration": 1, "control_rate": 20, "max_time": 10000}}"#,
    );
    let out = dir.join("long.svg");
    let output = run(&[
        "render",
        scene.to_str().expect("utf-8"),
        "--layers",
        "path",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let svg = std::fs::read_to_string(&out).expect("svg");
    assert!(svg.len() < 400_000, "{} bytes", svg.len());
    // The longest path has no more points than a quarter-pixel spacing along the plot allows.
    let longest = svg
        .lines()
        .filter(|l| l.starts_with("<path d=\"M"))
        .map(|l| l.matches(" L").count())
        .max()
        .expect("a path");
    assert!((100..=4 * 1600).contains(&longest), "{longest} points");
}

#[test]
fn ctrl_c_stops_a_sweep_and_writes_the_finished_rows() {
    let scratch = folder("interrupt");
    let dir = scratch.path();
    // A start 40 m from the goal: every run lasts its full max_time (9000 ticks), so the
    // 20 000 runs (about the most the tick budget allows) take seconds, far longer than the wait
    // below. With the paper's start they once all finished before the signal came.
    let far = paper_scene().replacen("\"start\": [\n      0.0,", "\"start\": [\n      -40.0,", 1);
    assert_ne!(far, paper_scene(), "the preset's start moved");
    let scene = write(dir, "scene.json", &far);
    let out = dir.join("rows.csv");
    let mut child = apf()
        .args([
            "sweep",
            scene.to_str().expect("utf-8"),
            "--param",
            "robot.start.1",
            "--from",
            "0.05",
            "--to",
            "0.15",
            "--count",
            "20000",
            "--out",
            out.to_str().expect("utf-8"),
        ])
        .stderr(Stdio::piped())
        .spawn()
        .expect("apf runs");
    std::thread::sleep(Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(killed.success());
    let status = child.wait().expect("apf ends");
    let mut message = String::new();
    child
        .stderr
        .take()
        .expect("stderr")
        .read_to_string(&mut message)
        .expect("stderr text");
    assert_eq!(status.code(), Some(130), "{message}");
    assert!(message.contains("interrupted: "), "{message}");
    assert!(
        message.contains(" of 20000 runs finished and written"),
        "{message}"
    );
    let csv = std::fs::read_to_string(&out).expect("the finished rows were written");
    let rows = csv.lines().count() - 1;
    assert!(rows < 20000, "{rows} rows");
    assert!(
        message.contains(&format!("interrupted: {rows} of 20000")),
        "{rows}: {message}"
    );
}

#[test]
fn figures_stay_small_whatever_the_scene_and_size() {
    let scratch = folder("figure-size");
    let dir = scratch.path();
    let scene = write(dir, "scene.json", paper_scene());
    let out = dir.join("big.png");
    assert_refused(
        &run(&[
            "render",
            scene.to_str().expect("utf-8"),
            "--size",
            "8000x8000",
            "--out",
            out.to_str().expect("utf-8"),
        ]),
        "--size: at most 16000000 pixels (e.g. 4000x4000) are drawn, got 8000x8000",
    );
    // Active regions of millions of pixels (wide, strong Gaussians) are drawn as the arc over
    // the plot, not as dashed circles millions of pixels round (48 s and 14 GB before).
    let wide = write(
        dir,
        "wide.json",
        r#"{"goal": {"position": [2.5, 0], "sigma": 1e-6},
            "obstacles": [{"position": [1.25, 0], "beta": 1e6, "gamma": 1e-6}],
            "attractors": [{"position": [0.64, -0.46], "alpha": 1e6, "gamma": 1e-6}]}"#,
    );
    let out = dir.join("wide.png");
    let started = Instant::now();
    let output = run(&[
        "render",
        wide.to_str().expect("utf-8"),
        "--layers",
        "isolines",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(started.elapsed() < Duration::from_secs(60));
    let svg_out = dir.join("wide.svg");
    let output = run(&[
        "render",
        wide.to_str().expect("utf-8"),
        "--layers",
        "isolines",
        "--out",
        svg_out.to_str().expect("utf-8"),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let svg = std::fs::read_to_string(&svg_out).expect("svg");
    for radius in svg.split(" r=\"").skip(1) {
        let r: f64 = radius
            .split('"')
            .next()
            .and_then(|r| r.parse().ok())
            .expect("a radius");
        assert!(r < 4.0 * 2000.0, "a circle of radius {r} px");
    }
}

#[test]
fn bench_arguments_are_ranged() {
    for (flag, value, expected) in [
        (
            "--repeat",
            "0",
            "--repeat: must be between 1 and 1000, got 0",
        ),
        (
            "--levels",
            "100000000",
            "--levels: must be between 1 and 1000",
        ),
        (
            "--streamlines",
            "100000000",
            "--streamlines: must be at most 10000",
        ),
        ("--grid", "100000", "--grid: must be between 2 and 4096"),
    ] {
        assert_refused(&run(&["bench", flag, value]), expected);
    }
}

#[test]
fn names_typed_on_the_command_line_cannot_break_the_line() {
    let output = run(&["preset", "x\ny\u{1b}[2J"]);
    assert_refused(&output, r"unknown preset `x\ny\u{1b}[2J`");
    let scene =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes/paper-test1.json");
    let output = run(&[
        "sweep",
        scene.to_str().expect("utf-8"),
        "--param",
        "robot.\nstart",
        "--from",
        "0",
        "--to",
        "1",
        "--count",
        "2",
    ]);
    assert_refused(&output, "--param robot.\\n");
}
