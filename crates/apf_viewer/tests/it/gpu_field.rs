//! The GPU field pass against the CPU path, pixel by pixel, rendered on the same wgpu device
//! (lavapipe in CI). Both draw the same scene, view, heat scale and isoline levels; they differ
//! in how: the CPU path samples U_t on a grid of about 260 cells across and lets the texture
//! interpolate colours between nodes, the GPU evaluates U_t at every pixel; the CPU draws the
//! isolines as feathered polylines through the grid's crossings, the GPU from the distance to
//! the nearest level over |∇U_t| in pixels. So the heatmaps agree to within a few 1/255 except
//! next to the obstacle's peak (where the grid cannot follow U_t), and the isolines lie within
//! a pixel or two of each other. The same holds of walls and polygons, whose distance the GPU
//! measures to their segments; a scene with more segments than the GPU holds is drawn on the
//! CPU path.

use apf_core::{DVec2, Field, Scene};
use apf_figure::style::Symbol;
use apf_viewer::App;
use apf_viewer::canvas::gpu_field::{self, FieldPicture, InstallOptions, MAX_SEGMENTS};
use apf_viewer::persistence::Stored;
use apf_viewer::settings::{Orbit, Renderer, Settings, ViewMode};
use eframe::egui_wgpu;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};

use crate::support::{report, spreading_fingers, touch_frames};

const SIZE: egui::Vec2 = egui::vec2(900.0, 600.0);

/// The default scene's app with `settings` changed by `change`, on a wgpu device with the GPU
/// field pass, after its first frames.
fn harness(change: impl FnOnce(&mut Settings)) -> Harness<'static, App> {
    harness_at(false, change)
}

/// [`harness`], at the software rasteriser's resolution if `software`.
fn harness_at(software: bool, change: impl FnOnce(&mut Settings)) -> Harness<'static, App> {
    harness_of(None, software, change)
}

/// [`harness_at`] with `scene` instead of the default one, when given.
fn harness_of(
    scene: Option<&Scene>,
    software: bool,
    change: impl FnOnce(&mut Settings),
) -> Harness<'static, App> {
    harness_installed(scene, software, InstallOptions::default(), change)
}

/// [`harness_of`] with the GPU passes made with `install`.
fn harness_installed(
    scene: Option<&Scene>,
    software: bool,
    install: InstallOptions,
    change: impl FnOnce(&mut Settings),
) -> Harness<'static, App> {
    let stored = Stored {
        scene: None,
        settings: Some(r#"{"intro_seen": true}"#.to_owned()),
    };
    let app = App::from_stored(&stored);
    let mut settings: Settings = app.settings().clone();
    change(&mut settings);
    let scene = scene.unwrap_or(app.document().scene()).clone();
    let mut app = App::with_scene(scene, settings).with_software_resolution(software);
    let render_state = create_render_state(
        default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    );
    app.install_gpu_field_with(&render_state, install);
    // lavapipe renders float targets: the cache is there when asked for.
    assert_eq!(
        gpu_field::surface::caches_heights(&render_state),
        install.cache_heights
    );
    let mut harness = Harness::builder()
        .with_size(SIZE)
        .renderer(WgpuTestRenderer::from_render_state(render_state))
        .build_ui_state(|ui, app: &mut App| app.ui_root(ui), app);
    harness.run_steps(4);
    harness
}

/// `scene` (the default one when `None`) with only the layers named shown, drawn by
/// `renderer`: the pixels of its canvas, row by row, and the canvas's size in pixels.
fn scene_pixels(
    scene: Option<&Scene>,
    renderer: Renderer,
    layers: &[&str],
) -> (Vec<[u8; 4]>, [usize; 2]) {
    pixels_of_canvas(&mut harness_of(scene, false, |settings| {
        show_only(settings, layers);
        settings.renderer = renderer;
    }))
}

/// `settings` with only the layers named shown.
fn show_only(settings: &mut Settings, layers: &[&str]) {
    for layer in apf_viewer::canvas::layers::LAYERS {
        settings.layers = settings
            .layers
            .clone()
            .with(layer.id, layers.contains(&layer.id));
    }
}

/// The pixels of the canvas the app drew last, row by row, and its size in pixels.
fn pixels_of_canvas(harness: &mut Harness<'static, App>) -> (Vec<[u8; 4]>, [usize; 2]) {
    let rect = harness.state().canvas_transform().expect("drawn").rect;
    let image = harness.render().expect("rendered");
    let ppp = f64::from(harness.ctx.pixels_per_point());
    // The canvas without its border pixel, where the two paths may round the edge differently.
    let x0 = (f64::from(rect.left()) * ppp).ceil() as u32 + 1;
    let y0 = (f64::from(rect.top()) * ppp).ceil() as u32 + 1;
    let x1 = (f64::from(rect.right()) * ppp).floor() as u32 - 1;
    let y1 = (f64::from(rect.bottom()) * ppp).floor() as u32 - 1;
    let mut pixels = Vec::new();
    for y in y0..y1 {
        for x in x0..x1 {
            pixels.push(image.get_pixel(x, y).0);
        }
    }
    (pixels, [(x1 - x0) as usize, (y1 - y0) as usize])
}

fn channel_difference(a: [u8; 4], b: [u8; 4]) -> u8 {
    (0..3).map(|k| a[k].abs_diff(b[k])).max().unwrap_or(0)
}

#[test]
fn the_gpu_heatmap_matches_the_cpu_heatmap() {
    assert_heatmaps_agree(None, "heatmap");
}

#[test]
fn the_gpu_heatmap_of_a_wall_and_a_polygon_matches_the_cpu_heatmap() {
    assert_heatmaps_agree(Some(&shaped_scene()), "heatmap with a wall and a polygon");
}

/// The default scene's disc obstacle and attractor, with a wall and a concave (L-shaped)
/// polygon in the view.
fn shaped_scene() -> Scene {
    Scene::from_json(
        r#"{"goal": {"position": [2.5, 0.0], "sigma": 0.5},
            "obstacles": [
                {"position": [1.25, 0.0]},
                {"wall": [[0.3, 0.45], [1.1, 0.75]], "radius": 0.05, "beta": 1, "gamma": 60},
                {"polygon": [[1.6, -0.75], [2.2, -0.75], [2.2, -0.6], [1.78, -0.6],
                             [1.78, -0.1], [1.6, -0.1]], "radius": 0.05, "beta": 1, "gamma": 60}],
            "attractors": [{"position": [0.64, -0.46], "gamma": 10, "alpha": 0.2}]}"#,
    )
    .expect("valid scene")
}

/// The GPU and CPU heatmaps of `scene` (the default one when `None`) agree, within the
/// tolerance below.
fn assert_heatmaps_agree(scene: Option<&Scene>, what: &str) {
    let (cpu, size) = scene_pixels(scene, Renderer::Cpu, &["heatmap"]);
    let (gpu, gpu_size) = scene_pixels(scene, Renderer::Gpu, &["heatmap"]);
    assert_eq!(size, gpu_size);
    let differences: Vec<u8> = cpu
        .iter()
        .zip(&gpu)
        .map(|(a, b)| channel_difference(*a, *b))
        .collect();
    let far = differences.iter().filter(|d| **d > 6).count();
    let mean = differences.iter().map(|d| f64::from(*d)).sum::<f64>() / differences.len() as f64;
    eprintln!(
        "{what}: mean difference {mean:.3}/255, {far} of {} pixels differ by more than 6/255",
        differences.len()
    );
    // Tolerance: 6/255 a channel, the step of the 8-bit colour map over the grid's cell plus
    // rounding; at most 1 % of the pixels further off (the obstacles' peaks and a polygon's
    // edges and notch, where the grid's bilinear interpolation cannot follow U_t).
    assert!(mean < 1.5, "{mean}");
    assert!(
        far * 100 < differences.len(),
        "{far} of {}",
        differences.len()
    );
    // And it is a picture: the colour map's ends are both on screen.
    let distinct: std::collections::BTreeSet<[u8; 4]> = gpu.iter().copied().collect();
    assert!(distinct.len() > 200, "{}", distinct.len());
}

/// The pixels an isoline changes: those that differ from the heatmap alone.
fn line_mask(with_lines: &[[u8; 4]], without: &[[u8; 4]]) -> Vec<bool> {
    with_lines
        .iter()
        .zip(without)
        .map(|(a, b)| channel_difference(*a, *b) > 24)
        .collect()
}

/// Whether some pixel within `radius` of pixel `k` is set in `mask`.
fn near(mask: &[bool], [w, h]: [usize; 2], k: usize, radius: usize) -> bool {
    let (x, y) = (k % w, k / w);
    (y.saturating_sub(radius)..=(y + radius).min(h - 1))
        .any(|yy| (x.saturating_sub(radius)..=(x + radius).min(w - 1)).any(|xx| mask[yy * w + xx]))
}

#[test]
fn the_gpu_isolines_lie_on_the_cpu_isolines() {
    assert_isolines_agree(None, "isolines");
}

#[test]
fn the_gpu_isolines_of_a_wall_and_a_polygon_lie_on_the_cpu_isolines() {
    assert_isolines_agree(Some(&shaped_scene()), "isolines with a wall and a polygon");
}

/// The GPU and CPU isolines of `scene` (the default one when `None`) lie on each other, within
/// the tolerance below.
fn assert_isolines_agree(scene: Option<&Scene>, what: &str) {
    let (cpu_heat, size) = scene_pixels(scene, Renderer::Cpu, &["heatmap"]);
    let (cpu_lines, _) = scene_pixels(scene, Renderer::Cpu, &["heatmap", "isolines"]);
    let (gpu_heat, _) = scene_pixels(scene, Renderer::Gpu, &["heatmap"]);
    let (gpu_lines, _) = scene_pixels(scene, Renderer::Gpu, &["heatmap", "isolines"]);
    let cpu = line_mask(&cpu_lines, &cpu_heat);
    let gpu = line_mask(&gpu_lines, &gpu_heat);
    let (cpu_count, gpu_count) = (
        cpu.iter().filter(|b| **b).count(),
        gpu.iter().filter(|b| **b).count(),
    );
    let on_cpu = (0..gpu.len())
        .filter(|&k| gpu[k] && near(&cpu, size, k, 2))
        .count();
    let on_gpu = (0..cpu.len())
        .filter(|&k| cpu[k] && near(&gpu, size, k, 2))
        .count();
    eprintln!(
        "{what}: {cpu_count} CPU and {gpu_count} GPU line pixels; {on_cpu} GPU ones within \
         2 px of a CPU one, {on_gpu} CPU ones within 2 px of a GPU one"
    );
    assert!(
        cpu_count > 2000 && gpu_count > 2000,
        "{cpu_count} {gpu_count}"
    );
    // Tolerance: the same lines, so nine in ten line pixels of each lie within 2 px of the
    // other's; the rest are where the lines crowd near the obstacles' peaks, which the grid
    // resolves coarsely.
    assert!(on_cpu * 10 >= gpu_count * 9, "{on_cpu} of {gpu_count}");
    assert!(on_gpu * 10 >= cpu_count * 9, "{on_gpu} of {cpu_count}");
}

/// The mean and the count over 16/255 of the channel differences of two pictures.
fn compare(a: &[[u8; 4]], b: &[[u8; 4]]) -> (f64, usize) {
    let differences: Vec<u8> = a
        .iter()
        .zip(b)
        .map(|(a, b)| channel_difference(*a, *b))
        .collect();
    let mean = differences.iter().map(|d| f64::from(*d)).sum::<f64>() / differences.len() as f64;
    (mean, differences.iter().filter(|d| **d > 16).count())
}

/// Loads the shown scene with its first attractor 0.3 m lower, as a user's file would be, and
/// returns that scene.
fn move_the_attractor(harness: &mut Harness<'static, App>) -> Scene {
    let mut scene = harness.state().document().scene().clone();
    scene.attractors[0].position.y -= 0.3;
    harness
        .state_mut()
        .load_text(&scene.to_json())
        .expect("valid scene");
    scene
}

#[test]
fn the_surface_from_cached_heights_is_the_one_whose_vertices_evaluate_the_field() {
    let surface = |settings: &mut Settings| settings.view_mode = ViewMode::Surface;
    let mut cached = harness_installed(None, false, InstallOptions::default(), surface);
    let per_vertex = InstallOptions {
        cache_heights: false,
        ..InstallOptions::default()
    };
    let mut evaluated = harness_installed(None, false, per_vertex, surface);
    let (a, _) = pixels_of_canvas(&mut cached);
    let (b, _) = pixels_of_canvas(&mut evaluated);
    let (mean, far) = compare(&a, &b);
    eprintln!("cached heights: mean difference {mean:.4}/255, {far} pixels over 16/255");
    // The same f32 arithmetic in a fragment shader instead of a vertex shader: a last-bit
    // difference moves an isoline's edge by a fraction of a pixel at most.
    assert!(mean < 0.2 && far * 1000 < a.len(), "{mean} {far}");
    // A change of the field rewrites the heights: both draw the stronger attractor.
    for harness in [&mut cached, &mut evaluated] {
        move_the_attractor(harness);
        harness.run_steps(3);
    }
    let (c, _) = pixels_of_canvas(&mut cached);
    let (d, _) = pixels_of_canvas(&mut evaluated);
    let (mean, far) = compare(&c, &d);
    assert!(
        mean < 0.2 && far * 1000 < c.len(),
        "after the change: {mean} {far}"
    );
    let (moved, _) = compare(&a, &c);
    assert!(moved > 1.0, "the change shows: {moved}");
}

#[test]
fn the_surface_is_multisampled_at_its_edges_and_nowhere_else() {
    let surface = |settings: &mut Settings| settings.view_mode = ViewMode::Surface;
    let mut smooth = harness_installed(None, false, InstallOptions::default(), surface);
    let single = InstallOptions {
        surface_samples: 1,
        ..InstallOptions::default()
    };
    let mut aliased = harness_installed(None, false, single, surface);
    assert_eq!(
        smooth.state().session().surface_samples,
        4,
        "lavapipe has 4"
    );
    assert_eq!(aliased.state().session().surface_samples, 1);
    let (a, [width, _]) = pixels_of_canvas(&mut smooth);
    let (b, _) = pixels_of_canvas(&mut aliased);
    let (mean, far) = compare(&a, &b);
    // The pixels that differ sit on an edge: the surface's outline or a crease of an isoline,
    // where a neighbour of the single-sampled picture differs from them too.
    let edge = |i: usize| {
        [i.wrapping_sub(1), i + 1, i.wrapping_sub(width), i + width]
            .into_iter()
            .filter_map(|j| b.get(j))
            .any(|&n| channel_difference(n, b[i]) > 16)
    };
    let changed: Vec<usize> = (0..a.len())
        .filter(|&i| channel_difference(a[i], b[i]) > 16)
        .collect();
    let on_edges = changed.iter().filter(|&&i| edge(i)).count();
    eprintln!(
        "4 samples against 1: mean difference {mean:.4}/255, {far} pixels over 16/255, {on_edges} on edges"
    );
    assert!(far > 100, "the edges are smoothed: {far} pixels changed");
    assert!(
        far * 20 < a.len(),
        "only the edges change: {far} of {}",
        a.len()
    );
    assert!(
        on_edges * 10 >= changed.len() * 9,
        "{on_edges} of {}",
        changed.len()
    );
}

#[test]
fn two_fingers_zoom_and_pan_the_surface_without_orbiting_it() {
    let mut harness = harness(|settings| settings.view_mode = ViewMode::Surface);
    let rect = harness.state().canvas_transform().expect("drawn").rect;
    let c = rect.center();
    let size = report(&harness).region.size();
    // Where the camera of `orbit` draws the ground at the point it looks at first.
    let before = harness.state().settings().orbit;
    let drawn = |orbit: Orbit| {
        let camera = gpu_field::surface::camera(
            [size.x, size.y],
            (orbit.azimuth, orbit.elevation, orbit.zoom),
            [orbit.target.x, orbit.target.y],
            rect.width() / rect.height(),
            (0.0, 1.0),
        );
        let ground = before.target.as_vec2();
        camera
            .project(rect, glam::Vec3::new(ground.x, ground.y, 0.0))
            .expect("in front")
    };
    // Two fingers move together 40 points right and 30 down: the ground follows them, and the
    // first finger, which also drives the pointer, does not orbit the camera. (The last frame
    // lifts them: the move counted is that of the frame before, six sevenths of the way.)
    let moved: Vec<[egui::Pos2; 2]> = (0..8)
        .map(|k| {
            let shift = egui::vec2(40.0, 30.0) * (k as f32 / 7.0);
            [
                c - egui::vec2(40.0, 0.0) + shift,
                c + egui::vec2(40.0, 0.0) + shift,
            ]
        })
        .collect();
    touch_frames(&mut harness, &moved);
    let panned = harness.state().settings().orbit;
    let followed = drawn(panned) - drawn(before);
    let fingers = egui::vec2(40.0, 30.0) * (6.0 / 7.0);
    assert!(
        (followed - fingers).length() < 0.15 * fingers.length(),
        "the ground moved {followed:?} for fingers moved {fingers:?}"
    );
    assert_eq!(
        (panned.azimuth, panned.elevation),
        (before.azimuth, before.elevation),
        "not orbited"
    );
    assert!(
        (panned.zoom - before.zoom).abs() < 1e-4,
        "not zoomed: {panned:?}"
    );
    // Spread from 60 to 180 points apart (the last frame lifts them): 3 times closer.
    touch_frames(&mut harness, &spreading_fingers(c));
    let zoomed = harness.state().settings().orbit;
    let ratio = zoomed.zoom / panned.zoom;
    assert!((ratio - 3.0).abs() < 0.05, "zoomed {ratio}x");
    assert_eq!(
        (zoomed.azimuth, zoomed.elevation),
        (panned.azimuth, panned.elevation)
    );
}

#[test]
fn the_status_bar_reads_the_field_where_the_pointer_is_on_the_surface() {
    let mut harness = harness(|settings| settings.view_mode = ViewMode::Surface);
    let rect = harness.state().canvas_transform().expect("drawn").rect;
    let hover = |harness: &mut Harness<'static, App>, pos: egui::Pos2| {
        harness.hover_at(pos);
        harness.run_steps(2);
        let state: serde_json::Value =
            serde_json::from_str(&apf_viewer::test_hook::state_json(harness.state()))
                .expect("json");
        state["frame"]["hover"]
            .as_array()
            .map(|xy| DVec2::new(xy[0].as_f64().expect("x"), xy[1].as_f64().expect("y")))
    };
    // The default camera looks at the middle of the region: the surface is there.
    let region = report(&harness).region;
    let middle = hover(&mut harness, rect.center()).expect("over the surface");
    assert!(
        region.contains(middle) && middle.distance(region.center()) < 0.5,
        "{middle:?} in {region:?}"
    );
    harness.get_by_label_contains(&format!("{:+8.3}", middle.x));
    // A little to the right on screen is elsewhere on the ground.
    let beside = hover(&mut harness, rect.center() + egui::vec2(60.0, 0.0)).expect("surface");
    assert!(beside.distance(middle) > 0.05, "{middle:?} {beside:?}");
    // The sky above the surface reads nothing.
    assert_eq!(
        hover(&mut harness, rect.left_top() + egui::vec2(300.0, 40.0)),
        None
    );
}

#[test]
fn in_the_split_view_each_half_shows_where_the_pointer_is_in_the_other() {
    let mut harness = harness(|settings| settings.view_mode = ViewMode::Split);
    // A canvas wider than tall, where the halves are side by side (on a taller one the plane
    // is above the surface).
    let wide = egui::vec2(1100.0, SIZE.y);
    harness.set_size(wide);
    harness.run_steps(3);
    let plane = harness.state().canvas_transform().expect("drawn");
    let full = plane.rect;
    // The pointer over the side panel, then on the surface's half.
    let away = egui::pos2(wide.x - 40.0, full.center().y);
    harness.hover_at(away);
    harness.run_steps(3);
    let (without, [width, _]) = pixels_of_canvas(&mut harness);
    let on_surface = egui::pos2(
        full.right() + 0.5 * (full.right() - full.left()),
        full.center().y,
    );
    harness.hover_at(on_surface);
    harness.run_steps(3);
    let (with, _) = pixels_of_canvas(&mut harness);
    let state: serde_json::Value =
        serde_json::from_str(&apf_viewer::test_hook::state_json(harness.state())).expect("json");
    let hover = state["frame"]["hover"]
        .as_array()
        .expect("read on the surface");
    let p = DVec2::new(hover[0].as_f64().expect("x"), hover[1].as_f64().expect("y"));
    // The plane's half changed only about the point read, where the marker is.
    let at = harness
        .state()
        .canvas_transform()
        .expect("drawn")
        .to_screen(p);
    let ppp = harness.ctx.pixels_per_point();
    let mut near = 0;
    for (i, (a, b)) in with.iter().zip(&without).enumerate() {
        let x = (i % width) as f32 / ppp + full.left();
        let y = (i / width) as f32 / ppp + full.top();
        if x < full.right() && channel_difference(*a, *b) > 64 {
            let d = egui::pos2(x, y).distance(at);
            assert!(
                d < 14.0,
                "a change at ({x}, {y}), {d} from the marker at {at:?}"
            );
            near += 1;
        }
    }
    assert!(near > 20, "the marker is drawn: {near} pixels");
    // The pointer on the plane: the surface's half changes in one small place, the marker.
    let surface_half = |harness: &mut Harness<'static, App>| {
        let image = harness.render().expect("rendered");
        let ppp = harness.ctx.pixels_per_point();
        let (x0, x1) = (
            (full.right() + 4.0) * ppp,
            (2.0 * full.right() - full.left()) * ppp,
        );
        let (y0, y1) = ((full.top() + 40.0) * ppp, full.bottom() * ppp);
        let mut pixels = Vec::new();
        for y in y0 as u32..y1 as u32 {
            for x in x0 as u32..x1 as u32 {
                pixels.push((
                    egui::pos2(x as f32, y as f32) / ppp,
                    image.get_pixel(x, y).0,
                ));
            }
        }
        pixels
    };
    harness.hover_at(away);
    harness.run_steps(3);
    let without = surface_half(&mut harness);
    harness.hover_at(full.center() + egui::vec2(30.0, 0.0));
    harness.run_steps(3);
    let with = surface_half(&mut harness);
    let changed: Vec<egui::Pos2> = with
        .iter()
        .zip(&without)
        .filter(|((_, a), (_, b))| channel_difference(*a, *b) > 64)
        .map(|((p, _), _)| *p)
        .collect();
    assert!(
        changed.len() > 20,
        "the marker is drawn on the surface: {}",
        changed.len()
    );
    let centre = changed
        .iter()
        .fold(egui::Vec2::ZERO, |sum, p| sum + p.to_vec2())
        / changed.len() as f32;
    assert!(
        changed.iter().all(|p| p.distance(centre.to_pos2()) < 14.0),
        "one small marker about {centre:?}"
    );
}

#[test]
fn the_surface_of_u_t_is_drawn_and_orbits() {
    let mut harness = harness(|settings| settings.view_mode = ViewMode::Surface);
    let (before, _) = pixels_of_canvas(&mut harness);
    let distinct: std::collections::BTreeSet<[u8; 4]> = before.iter().copied().collect();
    assert!(
        distinct.len() > 300,
        "a lit, colour-mapped surface: {}",
        distinct.len()
    );
    // Only the canvas is compared: the status bar shows measured timings, and the panels
    // have snapshot tests of their own.
    let canvas = harness.state().canvas_transform().expect("drawn").rect;
    for outside in [
        egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(SIZE.x, canvas.top())),
        egui::Rect::from_min_max(egui::pos2(0.0, canvas.bottom()), egui::pos2(SIZE.x, SIZE.y)),
        egui::Rect::from_min_max(egui::pos2(canvas.right(), 0.0), egui::pos2(SIZE.x, SIZE.y)),
    ] {
        harness.mask(outside);
    }
    harness.snapshot("surface_view");
    // A drag orbits the camera and changes the picture; the scene stays.
    let scene = harness.state().document().scene().clone();
    let rect = harness.state().canvas_transform().expect("drawn").rect;
    harness.drag_at(rect.center());
    for k in 1..=6 {
        harness.hover_at(rect.center() + egui::vec2(12.0 * k as f32, 0.0));
        harness.step();
    }
    harness.drop_at(rect.center() + egui::vec2(72.0, 0.0));
    harness.run_steps(2);
    let orbit = harness.state().settings().orbit;
    assert!(
        (orbit.azimuth - Orbit::default().azimuth).abs() > 10.0,
        "{orbit:?}"
    );
    assert_eq!(harness.state().document().scene(), &scene);
    let (after, _) = pixels_of_canvas(&mut harness);
    let changed = before
        .iter()
        .zip(&after)
        .filter(|(a, b)| channel_difference(**a, **b) > 24)
        .count();
    assert!(
        changed * 10 > before.len(),
        "{changed} of {} pixels",
        before.len()
    );
}

#[test]
fn at_half_resolution_the_picture_is_kept_while_the_field_stays_and_redrawn_when_it_changes() {
    let heatmap_and_isolines =
        |settings: &mut Settings| show_only(settings, &["heatmap", "isolines"]);
    let mut harness = harness_at(true, heatmap_and_isolines);
    // Past the draft grid of the first frames (its isoline levels are the coarse grid's).
    harness.run_steps(6);
    let (first, _) = pixels_of_canvas(&mut harness);
    // Frames that change nothing on the canvas draw the kept picture (the pointer moves
    // outside it: over the canvas the viewer marks the place it points at).
    let rect = harness.state().canvas_transform().expect("drawn").rect;
    harness.hover_at(egui::pos2(rect.right() + 20.0, rect.bottom() - 20.0));
    harness.run_steps(3);
    let (kept, _) = pixels_of_canvas(&mut harness);
    assert_eq!(compare(&first, &kept), (0.0, 0));
    // A moved attractor redraws it: the same pixels as a fresh app showing the moved one.
    let scene = move_the_attractor(&mut harness);
    harness.run_steps(9);
    let (moved, _) = pixels_of_canvas(&mut harness);
    // The fresh app with the same settings (the camera among them).
    let settings = harness.state().settings().clone();
    let mut fresh = harness_of(Some(&scene), true, move |s| *s = settings);
    fresh.run_steps(6);
    assert_eq!(
        fresh.state().canvas_transform(),
        harness.state().canvas_transform()
    );
    let (fresh, _) = pixels_of_canvas(&mut fresh);
    assert_eq!(compare(&moved, &fresh), (0.0, 0));
    assert!(compare(&first, &moved).0 > 10.0, "the change shows");
}

#[test]
fn at_half_resolution_the_heatmap_is_the_same_picture() {
    let only_heatmap = |settings: &mut Settings| {
        for layer in apf_viewer::canvas::layers::LAYERS {
            settings.layers = settings
                .layers
                .clone()
                .with(layer.id, layer.id == "heatmap");
        }
    };
    let (full, size) = pixels_of_canvas(&mut harness_at(false, only_heatmap));
    let mut half_harness = harness_at(true, only_heatmap);
    assert_eq!(half_harness.state().session().field_resolution(), 0.5);
    let (half, half_size) = pixels_of_canvas(&mut half_harness);
    assert_eq!(size, half_size);
    let differences: Vec<u8> = full
        .iter()
        .zip(&half)
        .map(|(a, b)| channel_difference(*a, *b))
        .collect();
    let mean = differences.iter().map(|d| f64::from(*d)).sum::<f64>() / differences.len() as f64;
    let far = differences.iter().filter(|d| **d > 12).count();
    eprintln!("half resolution: mean difference {mean:.3}/255, {far} pixels over 12/255");
    // Tolerance: the colour varies slowly but for the obstacle's peak, which half the pixels
    // resolve less sharply.
    assert!(mean < 1.5, "{mean}");
    assert!(far * 200 < differences.len(), "{far}");
}

/// A scene of `polygons` regular 64-gons side by side, `64 × polygons` segments in all.
fn scene_of_polygons(polygons: usize) -> Scene {
    let polygon = |k: usize| {
        let vertices: Vec<String> = (0..64)
            .map(|j| {
                let angle = std::f64::consts::TAU * j as f64 / 64.0;
                let (x, y) = (
                    0.4 * k as f64 + 0.15 * angle.cos(),
                    0.6 + 0.15 * angle.sin(),
                );
                format!("[{x}, {y}]")
            })
            .collect();
        format!(
            r#"{{"polygon": [{}], "beta": 1, "gamma": 60}}"#,
            vertices.join(", ")
        )
    };
    let obstacles: Vec<String> = (0..polygons).map(polygon).collect();
    Scene::from_json(&format!(
        r#"{{"goal": {{"position": [2.5, 0.0]}}, "obstacles": [{}]}}"#,
        obstacles.join(", ")
    ))
    .expect("valid scene")
}

#[test]
fn walls_and_polygons_are_packed_about_the_centre_within_the_caps() {
    let field = Field::new(&shaped_scene()).expect("valid field");
    let heat = apf_core::analysis::HeatScale {
        scaling: apf_core::analysis::HeatScaling::Clamped,
        low: 0.0,
        high: 1.0,
        knee: 1.0,
    };
    let center = DVec2::new(1.0, 0.5);
    let picture = FieldPicture::new(&field, center, heat, &[]);
    // The disc and the attractor are Gaussian terms; the wall and the polygon are shapes over
    // one and six segments.
    assert_eq!(picture.terms.len(), 2);
    assert_eq!(picture.shapes.len(), 2);
    assert_eq!(picture.segments.len(), 7);
    let [wall, polygon] = [picture.shapes[0], picture.shapes[1]];
    assert_eq!((wall.first_segment, wall.segment_count), (0, 1));
    assert_eq!((polygon.first_segment, polygon.segment_count), (1, 6));
    assert!(!wall.polygon && polygon.polygon);
    assert_eq!((polygon.amplitude, polygon.gamma), (1.0, 60.0));
    let expected = [-0.7, -0.05, 0.1, 0.25];
    let segment = picture.segments[0];
    assert!(
        segment
            .iter()
            .zip(expected)
            .all(|(a, b)| (a - b).abs() < 1e-6),
        "{segment:?}"
    );
    assert!(gpu_field::check(&field).is_ok());
    // Four 64-gons fill the segments; a fifth is refused.
    let full = Field::new(&scene_of_polygons(4)).expect("valid field");
    assert!(gpu_field::check(&full).is_ok());
    assert_eq!(
        FieldPicture::new(&full, center, heat, &[]).segments.len(),
        MAX_SEGMENTS
    );
    let over = Field::new(&scene_of_polygons(5)).expect("valid field");
    assert_eq!(
        gpu_field::check(&over),
        Err(gpu_field::TooManySegments { segments: 320 })
    );
}

#[test]
fn a_scene_past_the_caps_is_drawn_on_the_cpu_path() {
    let scene = scene_of_polygons(5);
    let layers = ["heatmap", "isolines"];
    let (cpu, _) = scene_pixels(Some(&scene), Renderer::Cpu, &layers);
    let mut harness = harness_of(Some(&scene), false, |settings| {
        show_only(settings, &layers);
        settings.renderer = Renderer::Gpu;
    });
    let (asked_gpu, _) = pixels_of_canvas(&mut harness);
    // The same path, so the same pixels, rather than a picture without the fifth polygon.
    let differing = cpu
        .iter()
        .zip(&asked_gpu)
        .filter(|(a, b)| channel_difference(**a, **b) > 0)
        .count();
    assert_eq!(differing, 0);
    // And the status bar says why.
    harness.get_by_label("CPU field");
}

/// The names the 3D view's legend lists, through the test hook.
fn surface_legend(harness: &Harness<'static, App>) -> Vec<String> {
    let state: serde_json::Value =
        serde_json::from_str(&apf_viewer::test_hook::state_json(harness.state())).expect("json");
    serde_json::from_value(state["legend"].clone()).expect("a list of names")
}

/// Whether `mask` (rows of `width`) is set `(dx, dy)` away from its index `k` (unset off it).
fn darkened_at(mask: &[bool], width: usize, k: usize, dx: isize, dy: isize) -> bool {
    let (x, y) = ((k % width) as isize + dx, (k / width) as isize + dy);
    x >= 0
        && (x as usize) < width
        && y >= 0
        && mask
            .get(y as usize * width + x as usize)
            .copied()
            .unwrap_or(false)
}

/// The names of `symbols`.
fn names(symbols: &[Symbol]) -> Vec<String> {
    symbols.iter().map(|s| s.name().to_owned()).collect()
}

#[test]
fn the_surface_legend_lists_exactly_the_symbols_drawn() {
    let with = |change: fn(&mut Settings)| {
        let mut harness = harness(|settings| {
            settings.view_mode = ViewMode::Surface;
            change(settings);
        });
        // The view is narrower than a compact canvas: the legend opens from its button.
        if let Some(button) = harness.query_by_label("☰ Legend") {
            button.click();
            harness.run_steps(3);
        }
        let legend = surface_legend(&harness);
        let (pixels, [width, _]) = pixels_of_canvas(&mut harness);
        (legend, pixels, width)
    };
    let (legend, shown, width) = with(|_| {});
    use Symbol::*;
    let drawn = [
        Goal,
        Start,
        Obstacle,
        ObstacleActiveRegion,
        Attractor,
        UnicyclePath,
        Robot,
        Isoline,
        GlobalMinimum,
        Saddle,
        Maximum,
    ];
    assert_eq!(legend, names(&drawn));

    // The obstacle's body is drawn on the surface as its outline, and goes with its layer.
    let (legend, hidden, _) = with(|s| s.layers = s.layers.clone().with("obstacles", false));
    let without: Vec<Symbol> = drawn
        .into_iter()
        .filter(|s| !matches!(s, Obstacle | ObstacleActiveRegion))
        .collect();
    assert_eq!(legend, names(&without));
    // Its line is the body's dark grey: a ring of the lit surface turns dark under it, but no
    // patch does (a fill covered the peak that rises inside the body; a review found the
    // maximum's mark sitting on a dark plate).
    let darkened: Vec<bool> = shown
        .iter()
        .zip(&hidden)
        .map(|(a, b)| a[..3].iter().all(|c| *c < 70) && b[..3].iter().any(|c| *c > 90))
        .collect();
    let line = darkened.iter().filter(|d| **d).count();
    let patch = (0..darkened.len())
        .filter(|k| (-2..=2).all(|dy| (-2..=2).all(|dx| darkened_at(&darkened, width, *k, dx, dy))))
        .count();
    assert!(line > 40, "{line} pixels along the body's outline");
    assert!(patch < 5, "{patch} pixels inside a filled body");

    // The path is the chosen model's.
    let (legend, _, _) = with(|s| s.model = apf_core::sim::Model::Point);
    assert!(
        legend.contains(&HolonomicPath.name().to_owned()),
        "{legend:?}"
    );
    assert!(
        !legend.contains(&UnicyclePath.name().to_owned()),
        "{legend:?}"
    );

    // Without the legend's layer the view shows no legend, and its top-right corner changes.
    let (legend, unlabelled, _) = with(|s| s.layers = s.layers.clone().with("legend", false));
    assert!(legend.is_empty());
    let changed = shown
        .iter()
        .zip(&unlabelled)
        .filter(|(a, b)| channel_difference(**a, **b) > 24)
        .count();
    assert!(changed > 2000, "{changed} pixels differ");
}

#[test]
fn a_mark_behind_the_obstacles_peak_is_hidden_by_it() {
    // Test 1 with its attractor moved right behind the obstacle's peak, seen from 20° above −y,
    // then from +y: the peak hides the attractor's mark from −y only (every mark was painted
    // over the surface, hidden or not). Along x the bowl's rim would hide most of it.
    let mut scene = apf_core::presets::preset("paper-test1")
        .expect("preset")
        .scene()
        .expect("valid");
    scene.attractors[0].position = DVec2::new(1.25, 0.4);
    let legend_from = |azimuth: f64| {
        let mut harness = harness_of(Some(&scene), false, |settings| {
            settings.view_mode = ViewMode::Surface;
            settings.orbit = Orbit {
                azimuth,
                elevation: 20.0,
                ..Orbit::default()
            };
        });
        if let Some(button) = harness.query_by_label("☰ Legend") {
            button.click();
            harness.run_steps(3);
        }
        surface_legend(&harness)
    };
    let attractor = Symbol::Attractor.name().to_owned();
    let behind = legend_from(270.0);
    assert!(!behind.contains(&attractor), "{behind:?}");
    // What is not behind the peak stays: the obstacle, the start and the goal.
    for seen in [Symbol::Obstacle, Symbol::Start, Symbol::Goal] {
        assert!(behind.contains(&seen.name().to_owned()), "{behind:?}");
    }
    let in_front = legend_from(90.0);
    assert!(in_front.contains(&attractor), "{in_front:?}");
}

#[test]
fn the_robot_stands_out_on_the_surface_during_playback() {
    let mut harness = harness(|settings| settings.view_mode = ViewMode::Surface);
    let at = |harness: &mut Harness<'static, App>, time: f64| {
        harness
            .state_mut()
            .submit(apf_viewer::command::PlaybackCommand::Seek(time))
            .expect("seek");
        harness.run_steps(3);
        pixels_of_canvas(harness)
    };
    let (early, [width, _]) = at(&mut harness, 2.0);
    let (late, _) = at(&mut harness, 12.0);
    // The robot moved: where it was and where it is now, pixels change strongly (its solid
    // dot, white ring and footprint), in two places a few points across.
    let changed: Vec<usize> = (0..early.len())
        .filter(|k| channel_difference(early[*k], late[*k]) > 80)
        .collect();
    assert!(
        changed.len() > 120,
        "{} pixels changed strongly",
        changed.len()
    );
    let spread = |k: &usize| ((k % width) as f32, (k / width) as f32);
    let (xs, ys): (Vec<f32>, Vec<f32>) = changed.iter().map(spread).unzip();
    let extent = |v: &[f32]| {
        v.iter().fold(f32::MIN, |a, b| a.max(*b)) - v.iter().fold(f32::MAX, |a, b| a.min(*b))
    };
    assert!(
        extent(&xs) < 0.8 * width as f32 && extent(&ys) < 400.0,
        "only where the robot was and is: {} × {} pixels",
        extent(&xs),
        extent(&ys)
    );
}
