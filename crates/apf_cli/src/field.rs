//! `apf field`: U_t, ∇U_t and the Hessian of a scene at given points, as JSON: the way to script
//! and check the field without a grid. The points come as `X Y` pairs on the command line or as
//! `x,y` lines of a CSV file (`--points`).

use std::io::Read;
use std::path::Path;

use apf_core::{DVec2, Field};
use serde::Serialize;

use crate::cli_error::CliError;
use crate::io::{load_scene, print};

/// The most points one call evaluates (the output is about 200 bytes a point).
pub const MAX_POINTS: usize = 1_000_000;
/// The most bytes read from a `--points` file.
pub const MAX_POINTS_FILE_BYTES: u64 = 64 << 20;

/// The field at one point.
#[derive(Serialize)]
struct PointSample {
    x: f64,
    y: f64,
    /// U_t.
    potential: f64,
    /// ∇U_t.
    gradient: [f64; 2],
    /// The Hessian of U_t, row by row (symmetric).
    hessian: [[f64; 2]; 2],
}

/// The whole output.
#[derive(Serialize)]
struct FieldReport {
    points: Vec<PointSample>,
}

/// Prints the field of `scene` at time `at` at the points of `coordinates` (`X Y` pairs), then
/// at those of `points_file`.
pub fn run(
    scene_path: &Path,
    coordinates: &[f64],
    points_file: Option<&Path>,
    at: f64,
) -> Result<(), CliError> {
    let mut points = pairs(coordinates)?;
    if let Some(file) = points_file {
        points.extend(read_points(file)?);
    }
    if points.is_empty() {
        return Err(CliError::Usage(
            "points: give X Y pairs after the scene, or --points FILE.csv".to_owned(),
        ));
    }
    if points.len() > MAX_POINTS {
        return Err(CliError::Usage(format!(
            "points: {} points, more than the {MAX_POINTS} one call evaluates",
            points.len()
        )));
    }
    let scene = crate::io::frozen_at(&load_scene(scene_path)?, at, scene_path)?;
    let field = Field::new(&scene).map_err(|e| CliError::scene(scene_path, e))?;
    let report = FieldReport {
        points: points.into_iter().map(|p| sample(&field, p)).collect(),
    };
    let json = serde_json::to_string_pretty(&report)
        .map_err(|e| CliError::Internal(format!("cannot write the JSON: {e}")))?;
    print(&json)
}

fn sample(field: &Field, p: DVec2) -> PointSample {
    let s = field.sample(p);
    let h = s.hessian;
    PointSample {
        x: p.x,
        y: p.y,
        potential: s.value,
        gradient: [s.gradient.x, s.gradient.y],
        hessian: [[h.xx, h.xy], [h.xy, h.yy]],
    }
}

/// The points of `X Y` pairs, each coordinate finite and within the scene's coordinate range.
fn pairs(coordinates: &[f64]) -> Result<Vec<DVec2>, CliError> {
    if coordinates.len() % 2 == 1 {
        return Err(CliError::Usage(format!(
            "points: {} coordinates, an odd number; give X Y pairs",
            coordinates.len()
        )));
    }
    coordinates
        .chunks_exact(2)
        .enumerate()
        .map(|(k, pair)| point(pair[0], pair[1]).map_err(|why| format!("point {}: {why}", k + 1)))
        .collect::<Result<Vec<_>, String>>()
        .map_err(CliError::Usage)
}

/// A point, or why it is refused.
fn point(x: f64, y: f64) -> Result<DVec2, String> {
    let limit = apf_core::scene::MAX_COORDINATE;
    for (name, v) in [("x", x), ("y", y)] {
        if !v.is_finite() || v.abs() > limit {
            return Err(format!(
                "{name} = {}: must be a finite number within ±{limit} m",
                apf_core::text::Num(v)
            ));
        }
    }
    Ok(DVec2::new(x, y))
}

/// The `x,y` lines of a CSV file (blank lines skipped, a first line of words and no number,
/// such as `x,y`, taken as a header; a first line of numbers is data and must be two of them).
fn read_points(path: &Path) -> Result<Vec<DVec2>, CliError> {
    let file = std::fs::File::open(path).map_err(|e| CliError::read(path, &e))?;
    let mut bytes = Vec::new();
    file.take(MAX_POINTS_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| CliError::read(path, &e))?;
    let name = path.display();
    if bytes.len() as u64 > MAX_POINTS_FILE_BYTES {
        return Err(CliError::Usage(format!(
            "--points {name}: larger than {} MiB",
            MAX_POINTS_FILE_BYTES >> 20
        )));
    }
    let text = String::from_utf8(bytes)
        .map_err(|_| CliError::Usage(format!("--points {name}: not UTF-8 text")))?;
    // A spreadsheet's "CSV UTF-8" starts with a byte-order mark, invisible in a message.
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let mut points = Vec::new();
    let mut first = true;
    for (index, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let numbers: Vec<Option<f64>> = line.split(',').map(|v| v.trim().parse().ok()).collect();
        let header = std::mem::take(&mut first)
            && numbers.iter().all(Option::is_none)
            && line.chars().any(char::is_alphabetic);
        match numbers[..] {
            [Some(x), Some(y)] => points.push(point(x, y).map_err(|why| {
                CliError::Usage(format!("--points {name}, line {}: {why}", index + 1))
            })?),
            _ if header => {} // such as `x,y`
            _ => {
                return Err(CliError::Usage(format!(
                    "--points {name}, line {}: expected two numbers `x,y`, got `{}`",
                    index + 1,
                    apf_core::text::sanitize(line, 60)
                )));
            }
        }
        if points.len() > MAX_POINTS {
            break;
        }
    }
    if points.is_empty() {
        let first = text.lines().map(str::trim).find(|line| !line.is_empty());
        return Err(CliError::Usage(match first {
            Some(header) => format!(
                "--points {name}: no `x,y` line (its only line, `{}`, is read as a header)",
                apf_core::text::sanitize(header, 60)
            ),
            None => format!("--points {name}: the file has no `x,y` line"),
        }));
    }
    Ok(points)
}
