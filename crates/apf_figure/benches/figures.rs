//! Every figure of the paper (`apf_figure::paper::render`, what `apf figure ID` does) at its own
//! size, as SVG and as PNG, and the surface figure of the paper's scene alone. Target: each
//! figure under 1 s (issue 11); `docs/figures.md` has the numbers and the wall time of the
//! release binary.

#![allow(missing_docs)]

use std::hint::black_box;
use std::time::Duration;

use apf_core::Scene;
use apf_figure::paper::{FIGURES, render};
use apf_figure::{FigureFormat, SurfaceFigure, surface_svg};
use criterion::{Criterion, criterion_group, criterion_main};

fn paper_figures(c: &mut Criterion) {
    for figure in FIGURES {
        for format in [FigureFormat::Svg, FigureFormat::Png] {
            let name = format!("figure_{}_{}", figure.id, format.extension());
            c.bench_function(&name, |b| {
                b.iter(|| render(black_box(figure.id), None, format).expect("renders"))
            });
        }
    }
}

fn surface(c: &mut Criterion) {
    let scene = Scene::paper_default();
    let figure = SurfaceFigure::default();
    c.bench_function("surface_svg_paper_default_1600x1200", |b| {
        b.iter(|| surface_svg(black_box(&scene), &figure).expect("renders"))
    });
}

criterion_group! {
    name = figures;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = paper_figures, surface
}
criterion_main!(figures);
