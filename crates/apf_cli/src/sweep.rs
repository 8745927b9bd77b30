//! `apf sweep`: one simulation per parameter value, in parallel over all cores, with a progress
//! bar on a terminal. The family and each run's measures come from `apf_core::sweep`.

use std::io::IsTerminal;
use std::path::Path;

use apf_core::Scene;
use apf_core::sim::Model;
use apf_core::sweep::{self, SweepRow, rows_to_csv};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::cli_error::CliError;

/// Builds the family, runs it and returns the rows in parameter order.
pub fn run(
    scene: &Scene,
    param: &str,
    from: f64,
    to: f64,
    count: usize,
    model: Model,
) -> Result<Vec<SweepRow>, CliError> {
    let members = sweep::members(scene, param, from, to, count)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let progress = if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(members.len() as u64);
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta}")
        {
            bar.set_style(style);
        }
        bar
    } else {
        ProgressBar::hidden()
    };
    let rows: Vec<SweepRow> = members
        .par_iter()
        .enumerate()
        .map(|(index, (value, member))| {
            let value = *value;
            let row = sweep::run_member(member, model, index, value).map(|(row, _)| row);
            progress.inc(1);
            row
        })
        .collect::<Result<_, _>>()
        .map_err(|e| CliError::Usage(e.to_string()))?;
    progress.finish_and_clear();
    Ok(rows)
}

/// Writes the rows to `out` (`.csv` or `.json`) or prints them as JSON.
pub fn write(param: &str, rows: &[SweepRow], out: Option<&Path>) -> Result<(), CliError> {
    let json =
        || serde_json::to_string_pretty(&serde_json::json!({ "param": param, "runs": rows }));
    match out {
        None => {
            println!("{}", json().map_err(CliError::internal)?);
            Ok(())
        }
        Some(path) => {
            let text = match path.extension().and_then(|e| e.to_str()) {
                Some("csv") => rows_to_csv(param, rows),
                Some("json") => json().map_err(CliError::internal)?,
                _ => {
                    return Err(CliError::Usage(format!(
                        "--out {}: the file must end in .csv or .json",
                        path.display()
                    )));
                }
            };
            std::fs::write(path, text).map_err(|e| CliError::write(path, &e))
        }
    }
}
