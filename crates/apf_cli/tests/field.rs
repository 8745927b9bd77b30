//! `apf field`: the field at points, checked against central differences of its own printed
//! potential and gradient, and its refusals of bad points.

use std::path::PathBuf;
use std::process::{Command, Output};

fn apf(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_apf"))
        .args(args)
        .output()
        .expect("apf runs")
}

fn scene() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets/scenes/paper-test1.json")
        .display()
        .to_string()
}

/// The JSON points printed for `coordinates`.
fn field(coordinates: &[f64]) -> Vec<serde_json::Value> {
    let mut args = vec!["field".to_owned(), scene()];
    args.extend(coordinates.iter().map(|c| format!("{c}")));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let output = apf(&args);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    json["points"].as_array().expect("points").clone()
}

#[test]
fn the_gradient_and_hessian_match_differences_of_what_it_prints() {
    let h = 1e-5;
    // Near the obstacle, near the attractor, and far out in the bowl.
    for (x, y) in [(1.1, 0.1), (0.7, -0.4), (-0.5, 0.6)] {
        let points = field(&[x, y, x + h, y, x - h, y, x, y + h, x, y - h]);
        let num = |k: usize, key: &str| points[k][key].as_f64().expect("number");
        let grad = |k: usize, i: usize| points[k]["gradient"][i].as_f64().expect("number");
        let gx = (num(1, "potential") - num(2, "potential")) / (2.0 * h);
        let gy = (num(3, "potential") - num(4, "potential")) / (2.0 * h);
        assert!(
            (gx - grad(0, 0)).abs() < 1e-6 * (1.0 + gx.abs()),
            "{gx} {}",
            grad(0, 0)
        );
        assert!(
            (gy - grad(0, 1)).abs() < 1e-6 * (1.0 + gy.abs()),
            "{gy} {}",
            grad(0, 1)
        );
        let hessian = |i: usize, j: usize| points[0]["hessian"][i][j].as_f64().expect("number");
        let hxx = (grad(1, 0) - grad(2, 0)) / (2.0 * h);
        let hxy = (grad(3, 0) - grad(4, 0)) / (2.0 * h);
        let hyy = (grad(3, 1) - grad(4, 1)) / (2.0 * h);
        for (numeric, analytic) in [
            (hxx, hessian(0, 0)),
            (hxy, hessian(0, 1)),
            (hyy, hessian(1, 1)),
        ] {
            assert!(
                (numeric - analytic).abs() < 1e-4 * (1.0 + analytic.abs()),
                "{numeric} {analytic}"
            );
        }
        assert_eq!(hessian(0, 1), hessian(1, 0));
        assert_eq!((num(0, "x"), num(0, "y")), (x, y));
    }
}

#[test]
fn points_come_from_a_csv_file_too_and_bad_ones_are_refused_in_one_line() {
    let folder = tempfile::tempdir().expect("temp dir");
    let dir = folder.path();
    let csv = dir.join("points.csv");
    std::fs::write(&csv, "x,y\n1.0,0.2\n\n-0.3,0.1\n").expect("write");
    let csv = csv.display().to_string();
    let output = apf(&["field", &scene(), "2", "0", "--points", &csv]);
    assert!(output.status.success());
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let xs: Vec<f64> = json["points"]
        .as_array()
        .expect("points")
        .iter()
        .map(|p| p["x"].as_f64().expect("x"))
        .collect();
    assert_eq!(
        xs,
        [2.0, 1.0, -0.3],
        "the command line's points, then the file's"
    );
    // A spreadsheet's byte-order mark before a first line of numbers is no header.
    let bom = dir.join("bom.csv");
    std::fs::write(&bom, "\u{feff}1.0,0.2\n").expect("write");
    let output = apf(&["field", &scene(), "--points", &bom.display().to_string()]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    assert_eq!(json["points"].as_array().expect("points").len(), 1);
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "1,2\n3\n").expect("write");
    let bad = bad.display().to_string();
    let semicolons = dir.join("semicolons.csv");
    std::fs::write(&semicolons, "1;2\n").expect("write");
    let semicolons = semicolons.display().to_string();
    // A first line of numbers is data, not a header to skip in silence.
    let three = dir.join("three.csv");
    std::fs::write(&three, "1,0,5\n2,0\n").expect("write");
    let three = three.display().to_string();
    let header_only = dir.join("header.csv");
    std::fs::write(&header_only, "x,y\n").expect("write");
    let header_only = header_only.display().to_string();
    for (args, expected) in [
        (
            vec!["field", &scene(), "--points", &semicolons],
            "line 1: expected two numbers `x,y`, got `1;2`",
        ),
        (
            vec!["field", &scene(), "--points", &three],
            "line 1: expected two numbers `x,y`, got `1,0,5`",
        ),
        (
            vec!["field", &scene(), "--points", &header_only],
            "no `x,y` line (its only line, `x,y`, is read as a header)",
        ),
        (vec!["field", &scene(), "1e200", "0"], "x = 1e200: must be"),
        (vec!["field", &scene(), "1", "2", "3"], "an odd number"),
        (vec!["field", &scene()], "give X Y pairs"),
        (vec!["field", &scene(), "nan", "0"], "x = NaN"),
        (vec!["field", &scene(), "0", "1e9"], "within ±10000 m"),
        (
            vec!["field", &scene(), "--points", &bad],
            "line 2: expected two numbers",
        ),
    ] {
        let output = apf(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    }
}
