//! `apf sweep`: one simulation per parameter value, in parallel over all cores, with a progress
//! bar on a terminal. The family and each run's measures come from `apf_core::sweep`.

use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use apf_core::Scene;
use apf_core::sim::Model;
use apf_core::sweep::{self, SweepRow, rows_to_csv};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::cli_error::CliError;
use crate::io::{print, write_file};

/// The rows of a sweep, and whether Ctrl-C stopped it before every run finished.
pub struct SweepOutcome {
    /// The finished runs, in parameter order (the first `rows.len()` values after Ctrl-C).
    pub rows: Vec<SweepRow>,
    /// Whether Ctrl-C stopped the sweep.
    pub interrupted: bool,
}

/// Set by Ctrl-C; runs not yet started are skipped.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Builds the family, runs it and returns the rows in parameter order. The family is capped at
/// [`sweep::MAX_SWEEP_TICKS`] control ticks in all (checked before any run); Ctrl-C stops it
/// cleanly, keeping the runs finished before the first one skipped.
pub fn run(
    path: &Path,
    scene: &Scene,
    param: &str,
    from: f64,
    to: f64,
    count: usize,
    model: Model,
) -> Result<SweepOutcome, CliError> {
    // Before the family is built, which takes seconds for 10⁵ members: a Ctrl-C then ended the
    // process with no line and no rows. Without a handler (another one is installed), Ctrl-C
    // still ends the process at once.
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    let members = sweep::members(scene, param, from, to, count)
        .map_err(|e| CliError::sweep(path, "--param", e))?;
    let progress = if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(members.len() as u64);
        if let Ok(style) = ProgressStyle::with_template(
            "{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta} (Ctrl-C stops and writes the finished rows)",
        ) {
            bar.set_style(style);
        }
        bar
    } else {
        ProgressBar::hidden()
    };
    let rows: Vec<Option<SweepRow>> = members
        .par_iter()
        .enumerate()
        .map(|(index, (value, member))| {
            if INTERRUPTED.load(Ordering::SeqCst) {
                return Ok(None);
            }
            let row = sweep::run_member(member, model, index, *value).map(|(row, _)| row);
            progress.inc(1);
            row.map(Some)
        })
        .collect::<Result<_, _>>()
        .map_err(|e| CliError::scene(path, e))?;
    progress.finish_and_clear();
    let interrupted = rows.iter().any(Option::is_none);
    // Keep the unbroken run of finished rows from the start, so the file is a prefix of the sweep.
    let rows = rows.into_iter().map_while(|row| row).collect();
    Ok(SweepOutcome { rows, interrupted })
}

/// Refuses an output file that is neither `.csv` nor `.json` before any work is done.
pub fn check_extension(out: &Path) -> Result<(), CliError> {
    match out.extension().and_then(|e| e.to_str()) {
        Some("csv" | "json") => Ok(()),
        _ => Err(CliError::Usage(format!(
            "--out {}: the file must end in .csv or .json",
            out.display()
        ))),
    }
}

/// Writes the rows to `out` (`.csv` or `.json`) or prints them as JSON.
pub fn write(param: &str, rows: &[SweepRow], out: Option<&Path>) -> Result<(), CliError> {
    let json =
        || serde_json::to_string_pretty(&serde_json::json!({ "param": param, "runs": rows }));
    match out {
        None => print(&json().map_err(CliError::internal)?),
        Some(path) => {
            check_extension(path)?;
            let text = match path.extension().and_then(|e| e.to_str()) {
                Some("csv") => rows_to_csv(param, rows),
                _ => json().map_err(CliError::internal)?,
            };
            write_file(path, text.as_bytes())
        }
    }
}
