//! `apf analyze` on the largest scenes validation accepts: 64 obstacles and 64 attractors, spread
//! on a grid (every onset completes) and heaped on one spot (the work budgets bind). Target: each
//! under 5 s on one core of the project's 2-core CI machine (issue 8).

#![allow(missing_docs)]

use apf_core::Scene;
use apf_core::analysis::{AnalysisOptions, analyze};
use criterion::{Criterion, criterion_group, criterion_main};

/// 8 × 8 obstacles 1 m apart, each with an attractor beside it, as the paper places them.
fn spread() -> Scene {
    let mut obstacles = Vec::new();
    let mut attractors = Vec::new();
    for i in 0..8 {
        for j in 0..8 {
            let (x, y) = (1.0 + i as f64, -3.5 + j as f64);
            obstacles.push(format!(r#"{{"position": [{x}, {y}]}}"#));
            attractors.push(format!(
                r#"{{"position": [{}, {}], "alpha": 0.2}}"#,
                x - 0.6,
                y - 0.45
            ));
        }
    }
    scene(&obstacles, &attractors, 10.0)
}

/// 64 obstacles and 64 attractors within 0.7 m: every term reaches every other.
fn heaped() -> Scene {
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
    scene(&obstacles, &attractors, 2.5)
}

fn scene(obstacles: &[String], attractors: &[String], goal_x: f64) -> Scene {
    let text = format!(
        r#"{{"goal": {{"position": [{goal_x}, 0]}}, "obstacles": [{}], "attractors": [{}]}}"#,
        obstacles.join(","),
        attractors.join(",")
    );
    Scene::from_json(&text).unwrap_or_else(|e| panic!("the bench scene is valid: {e}"))
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("analyze_largest");
    group.sample_size(10);
    for (name, scene) in [("spread_64x64", spread()), ("heaped_64x64", heaped())] {
        group.bench_function(name, |b| {
            b.iter(|| analyze(&scene, AnalysisOptions::default()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
