//! The full refresh of the paper-test1 scene (grid, isolines, streamlines, critical points,
//! simulation) and of the room and polygon presets, and the parts of the first, plus the grid and
//! the 24 isolines at 1024² on their own and together (the work `bench/contourpy_compare.py`
//! compares with numpy + contourpy), and the critical points of the L-shaped polygon's corner.
#![allow(missing_docs)]

use apf_core::analysis::{self, LevelSpacing};
use apf_core::{Field, Scene, sim};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

/// The full refresh of `scene` at 512², as `apf bench` times it, under `name`.
fn refresh_of(c: &mut Criterion, name: &str, scene: &Scene) {
    let field = Field::new(scene).expect("valid");
    let region = scene.default_region();
    let seeds = analysis::streamline_seeds(region, 64);
    let options = analysis::StreamlineOptions::for_region(region);
    c.bench_function(name, |b| {
        b.iter(|| {
            let grid = analysis::Grid::sample(&field, region, 512, 512);
            let levels = analysis::isoline_levels(&grid, 24, LevelSpacing::Quantile);
            let lines = analysis::isolines(&grid, &levels);
            let streams = analysis::streamlines(&field, region, &seeds, options);
            let critical = analysis::find_critical_points(&field, region, Default::default());
            let run = sim::simulate(&field, &scene.robot, sim::Model::Unicycle);
            black_box((lines, streams, critical, run));
        });
    });
}

fn full_refresh(c: &mut Criterion) {
    let scene = Scene::paper_default();
    refresh_of(c, "full_refresh_512", &scene);
    // Issue 12's targets: the room of five walls (at most 20 ms) and the L-shaped polygon.
    for (name, preset) in [
        ("full_refresh_room_512", "room-with-a-door"),
        ("full_refresh_polygon_512", "polygon-l-shape"),
    ] {
        let shaped = apf_core::presets::preset(preset)
            .and_then(|p| p.scene().ok())
            .expect("preset");
        refresh_of(c, name, &shaped);
    }
    let field = Field::new(&scene).expect("valid");
    let region = scene.default_region();
    let seeds = analysis::streamline_seeds(region, 64);
    let options = analysis::StreamlineOptions::for_region(region);
    c.bench_function("grid_512", |b| {
        b.iter(|| analysis::Grid::sample(&field, region, 512, 512))
    });
    let grid = analysis::Grid::sample(&field, region, 512, 512);
    let levels = analysis::isoline_levels(&grid, 24, LevelSpacing::Quantile);
    c.bench_function("isolines_512_x24", |b| {
        b.iter(|| analysis::isolines(&grid, &levels))
    });
    c.bench_function("streamlines_64", |b| {
        b.iter(|| analysis::streamlines(&field, region, &seeds, options))
    });
    c.bench_function("critical_points", |b| {
        b.iter(|| analysis::find_critical_points(&field, region, Default::default()))
    });
    // The L-shaped polygon without its attractor: its spurious minimum lies on a crease of the
    // polygon's distance, which the search finds in its last stage (issue 11's notes).
    let mut corner = apf_core::presets::preset("polygon-l-shape")
        .and_then(|p| p.scene().ok())
        .expect("preset");
    corner.attractors.clear();
    let corner_field = Field::new(&corner).expect("valid");
    let corner_region = corner.default_region();
    c.bench_function("critical_points_l_corner", |b| {
        b.iter(|| analysis::find_critical_points(&corner_field, corner_region, Default::default()))
    });
    c.bench_function("simulate_unicycle", |b| {
        b.iter(|| sim::simulate(&field, &scene.robot, sim::Model::Unicycle))
    });
    c.bench_function("grid_1024", |b| {
        b.iter(|| analysis::Grid::sample(&field, region, 1024, 1024))
    });
    let grid = analysis::Grid::sample(&field, region, 1024, 1024);
    let levels = analysis::isoline_levels(&grid, 24, LevelSpacing::Quantile);
    c.bench_function("isoline_levels_1024_x24", |b| {
        b.iter(|| analysis::isoline_levels(&grid, 24, LevelSpacing::Quantile))
    });
    c.bench_function("isolines_1024_x24", |b| {
        b.iter(|| analysis::isolines(&grid, &levels))
    });
    c.bench_function("grid_plus_isolines_1024_x24", |b| {
        b.iter(|| {
            let grid = analysis::Grid::sample(&field, region, 1024, 1024);
            let levels = analysis::isoline_levels(&grid, 24, LevelSpacing::Quantile);
            analysis::isolines(&grid, &levels)
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = full_refresh
}
criterion_main!(benches);
