//! `apf bench`: wall-clock timings of each step of a full refresh of the paper scene or a preset.

use std::time::Instant;

use apf_core::analysis::{self, LevelSpacing};
use apf_core::{Field, Scene, sim};
use serde::Serialize;

use crate::cli_error::CliError;

/// Median milliseconds per step, plus what a comparison needs to redo the same work.
#[derive(Serialize)]
pub struct BenchReport {
    grid: usize,
    repeat: usize,
    grid_ms: f64,
    isolines_ms: f64,
    grid_plus_isolines_ms: f64,
    streamlines_ms: f64,
    critical_points_ms: f64,
    simulation_ms: f64,
    total_ms: f64,
    isoline_vertices: usize,
    region: [[f64; 2]; 2],
    levels: Vec<f64>,
}

fn median(mut samples: Vec<f64>) -> f64 {
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

fn time<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let start = Instant::now();
    let out = f();
    (out, start.elapsed().as_secs_f64() * 1e3)
}

/// Runs the refresh of `scene` `repeat` times on one thread.
pub fn run(
    scene: &Scene,
    grid_size: usize,
    level_count: usize,
    streamline_count: usize,
    repeat: usize,
) -> Result<BenchReport, CliError> {
    if !(2..=4096).contains(&grid_size) {
        return Err(CliError::Usage(
            "--grid: must be between 2 and 4096".to_owned(),
        ));
    }
    if !(1..=1000).contains(&level_count) {
        return Err(CliError::Usage(format!(
            "--levels: must be between 1 and 1000, got {level_count}"
        )));
    }
    if streamline_count > 10_000 {
        return Err(CliError::Usage(format!(
            "--streamlines: must be at most 10000, got {streamline_count}"
        )));
    }
    if !(1..=1000).contains(&repeat) {
        return Err(CliError::Usage(format!(
            "--repeat: must be between 1 and 1000, got {repeat}"
        )));
    }
    let repeat = repeat.max(1);
    let field = Field::new(scene).map_err(CliError::internal)?;
    let region = scene.default_region();
    let seeds = analysis::streamline_seeds(region, streamline_count);
    let options = analysis::StreamlineOptions::for_region(region);
    let mut columns: [Vec<f64>; 6] = Default::default();
    let mut last_levels = Vec::new();
    let mut vertices = 0;
    for _ in 0..repeat {
        let (grid, grid_ms) = time(|| analysis::Grid::sample(&field, region, grid_size, grid_size));
        let ((levels, lines), isolines_ms) = time(|| {
            let levels = analysis::isoline_levels(&grid, level_count, LevelSpacing::Quantile);
            let lines = analysis::isolines(&grid, &levels);
            (levels, lines)
        });
        let (_, streamlines_ms) = time(|| analysis::streamlines(&field, region, &seeds, options));
        let (_, critical_ms) =
            time(|| analysis::find_critical_points(&field, region, Default::default()));
        let (_, simulation_ms) = time(|| sim::simulate(&field, &scene.robot, sim::Model::Unicycle));
        vertices = lines
            .iter()
            .flat_map(|l| &l.polylines)
            .map(|p| p.points.len())
            .sum();
        last_levels = levels;
        let total = grid_ms + isolines_ms + streamlines_ms + critical_ms + simulation_ms;
        for (column, value) in columns.iter_mut().zip([
            grid_ms,
            isolines_ms,
            streamlines_ms,
            critical_ms,
            simulation_ms,
            total,
        ]) {
            column.push(value);
        }
    }
    let [
        grid_ms,
        isolines_ms,
        streamlines_ms,
        critical_ms,
        simulation_ms,
        total,
    ] = columns;
    let grid_plus_isolines: Vec<f64> = grid_ms
        .iter()
        .zip(&isolines_ms)
        .map(|(a, b)| a + b)
        .collect();
    Ok(BenchReport {
        grid: grid_size,
        repeat,
        grid_ms: median(grid_ms),
        isolines_ms: median(isolines_ms),
        grid_plus_isolines_ms: median(grid_plus_isolines),
        streamlines_ms: median(streamlines_ms),
        critical_points_ms: median(critical_ms),
        simulation_ms: median(simulation_ms),
        total_ms: median(total),
        isoline_vertices: vertices,
        region: [region.min.to_array(), region.max.to_array()],
        levels: last_levels,
    })
}
