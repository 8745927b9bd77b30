//! Shapes the layers share: clipped circles, polylines, arrow heads and labels, and the tests of
//! what is on screen that the legend's entries rest on.

use apf_core::DVec2;
use apf_figure::style::Symbol;
use egui::{Align2, Color32, FontId, Painter, Pos2, Shape, Stroke, pos2, vec2};

use crate::canvas::ViewTransform;

/// The visible outline of a circle as screen points: empty when it misses the canvas, the arc
/// over the canvas when it is far larger than it (see `apf_figure::clip`).
pub fn circle_points(t: &ViewTransform, center: DVec2, radius: f64) -> Vec<Pos2> {
    use apf_figure::clip::{CircleOutline, circle_outline};
    let c = t.to_screen(center);
    let r = f64::from(t.length(radius));
    let rect = t.rect;
    let bounds = (
        f64::from(rect.left()),
        f64::from(rect.top()),
        f64::from(rect.right()),
        f64::from(rect.bottom()),
    );
    let (start, end, n) = match circle_outline((f64::from(c.x), f64::from(c.y)), r, bounds) {
        CircleOutline::Hidden => return Vec::new(),
        CircleOutline::Whole => (
            0.0,
            std::f64::consts::TAU,
            ((r * 0.5) as usize).clamp(24, 256),
        ),
        CircleOutline::Arc { start, end } => (start, end, 256),
    };
    (0..=n)
        .map(|k| {
            let a = start + (end - start) * k as f64 / n as f64;
            pos2(
                (f64::from(c.x) + r * a.cos()) as f32,
                (f64::from(c.y) + r * a.sin()) as f32,
            )
        })
        .collect()
}

/// World points as screen points.
///
/// Points less than [`MIN_STEP_PX`] from the last one kept are dropped (the last point is always
/// kept), so that a path of millions of ticks becomes at most a few thousand screen points: a
/// line never needs more points than it has pixels, and egui's index buffer has a size limit
/// (a 2·10⁶-tick run once made a 573 MB mesh and a wgpu validation panic). Then the points
/// that the line passes within [`SIMPLIFY_TOLERANCE_PX`] of anyway are dropped ([`simplified`]):
/// a smooth streamline needs a few points where it bends, and every point egui draws costs
/// triangles (six a segment, feathered), which a software rasteriser pays one by one.
pub fn polyline(t: &ViewTransform, points: impl IntoIterator<Item = DVec2>) -> Vec<Pos2> {
    let mut out: Vec<Pos2> = Vec::new();
    let mut pending = None;
    for p in points {
        let p = t.to_screen(p);
        match out.last() {
            Some(last) if last.distance_sq(p) < MIN_STEP_PX * MIN_STEP_PX => pending = Some(p),
            _ => {
                out.push(p);
                pending = None;
            }
        }
    }
    out.extend(pending);
    // Zoomed far in, a long run still has a point per tick: thin it evenly (the view shows a
    // small piece of it there) rather than ask egui for a mesh it cannot hold.
    if out.len() > MAX_POLYLINE_POINTS {
        let stride = out.len().div_ceil(MAX_POLYLINE_POINTS);
        let last = out[out.len() - 1];
        out = out.into_iter().step_by(stride).collect();
        out.push(last);
    }
    simplified(&out, SIMPLIFY_TOLERANCE_PX)
}

/// The points of the polyline `points` that keep it within `tolerance` of every point dropped
/// (Ramer–Douglas–Peucker), its ends always kept. It works on runs of at most
/// [`SIMPLIFY_RUN`] points, whose ends are kept, so that no input makes it quadratic in the
/// whole length.
pub fn simplified(points: &[Pos2], tolerance: f32) -> Vec<Pos2> {
    if points.len() <= 2 {
        return points.to_vec();
    }
    let last = points.len() - 1;
    let mut keep = vec![false; points.len()];
    let mut stack: Vec<(usize, usize)> = (0..last)
        .step_by(SIMPLIFY_RUN)
        .map(|a| (a, (a + SIMPLIFY_RUN).min(last)))
        .collect();
    for &(a, b) in &stack {
        keep[a] = true;
        keep[b] = true;
    }
    while let Some((a, b)) = stack.pop() {
        let farthest = (a + 1..b)
            .map(|k| (k, distance_sq_to_segment(points[k], points[a], points[b])))
            .max_by(|x, y| x.1.total_cmp(&y.1));
        if let Some((k, d2)) = farthest
            && d2 > tolerance * tolerance
        {
            keep[k] = true;
            stack.push((a, k));
            stack.push((k, b));
        }
    }
    points
        .iter()
        .zip(keep)
        .filter_map(|(p, kept)| kept.then_some(*p))
        .collect()
}

/// The squared distance from `p` to the segment `a`–`b` (to `a` when they coincide).
fn distance_sq_to_segment(p: Pos2, a: Pos2, b: Pos2) -> f32 {
    let ab = b - a;
    let length_sq = ab.length_sq();
    let t = if length_sq > 0.0 {
        ((p - a).dot(ab) / length_sq).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + t * ab)).length_sq()
}

/// How far, in screen points, a drawn polyline may pass from the points it drops.
pub const SIMPLIFY_TOLERANCE_PX: f32 = 0.2;
/// The longest run [`simplified`] works on at once.
pub const SIMPLIFY_RUN: usize = 512;

/// The shortest step between two points of a drawn polyline, in screen points.
pub const MIN_STEP_PX: f32 = 0.75;
/// The most points of one drawn polyline.
pub const MAX_POLYLINE_POINTS: usize = 20_000;

/// A filled triangular arrow head at `tip`, pointing along `dir`.
pub fn arrow_head(painter: &Painter, tip: Pos2, dir: egui::Vec2, size: f32, color: Color32) {
    painter.add(arrow_head_shape(tip, dir, size, color));
}

/// The triangle [`arrow_head`] paints.
pub fn arrow_head_shape(tip: Pos2, dir: egui::Vec2, size: f32, color: Color32) -> Shape {
    let d = dir.normalized();
    let n = d.rot90();
    Shape::convex_polygon(
        vec![
            tip,
            tip - d * size + n * size * 0.5,
            tip - d * size - n * size * 0.5,
        ],
        color,
        Stroke::NONE,
    )
}

/// How far outside the canvas a marker's centre may lie and still show, in screen points.
const MARKER_REACH: f32 = 8.0;

/// Whether the marker at world point `p` shows on the canvas.
pub fn on_screen(t: &ViewTransform, p: DVec2) -> bool {
    t.rect.expand(MARKER_REACH).contains(t.to_screen(p))
}

/// Whether any of the world `points` shows on the canvas.
pub fn any_on_screen(t: &ViewTransform, points: impl IntoIterator<Item = DVec2>) -> bool {
    points.into_iter().any(|p| t.rect.contains(t.to_screen(p)))
}

/// Whether the disc of `radius` metres about `center` shows on the canvas.
pub fn circle_on_screen(t: &ViewTransform, center: DVec2, radius: f64) -> bool {
    let r = t.length(radius).max(2.0);
    t.rect.distance_to_pos(t.to_screen(center)) <= r
}

/// Whether the outline of any of the circles (centre and radius in metres; `None` for none)
/// shows on the canvas.
pub fn any_outline_on_screen(
    t: &ViewTransform,
    circles: impl IntoIterator<Item = (DVec2, Option<f64>)>,
) -> bool {
    circles.into_iter().any(|(center, radius)| {
        radius.is_some_and(|radius| !circle_points(t, center, radius).is_empty())
    })
}

/// The legend entries of a kind of scene element with an active region: `[marker, region]`,
/// the marker's when `markers` show, the region's when the outline of one of `regions` (centre
/// and R*, `None` where there is none) does.
pub fn element_symbols(
    t: &ViewTransform,
    [marker, region]: [Symbol; 2],
    markers: bool,
    regions: impl IntoIterator<Item = (DVec2, Option<f64>)>,
) -> Vec<Symbol> {
    shown([
        (marker, markers),
        (region, any_outline_on_screen(t, regions)),
    ])
}

/// The symbols whose flag is set, in the order given: a layer's legend entries.
pub fn shown(flags: impl IntoIterator<Item = (Symbol, bool)>) -> Vec<Symbol> {
    flags
        .into_iter()
        .filter_map(|(symbol, shown)| shown.then_some(symbol))
        .collect()
}

/// Whether the segment from `a` to `b` (metres) crosses the canvas.
pub fn segment_on_screen(t: &ViewTransform, a: DVec2, b: DVec2) -> bool {
    clipped_segment(t.to_screen(a), t.to_screen(b), t.rect).is_some()
}

/// The part of the screen segment from `a` to `b` inside `rect` (Liang–Barsky), or `None`
/// where it misses it.
fn clipped_segment(a: Pos2, b: Pos2, rect: egui::Rect) -> Option<(Pos2, Pos2)> {
    // Clip in the segment's parameter against each side.
    let (mut low, mut high) = (0.0f32, 1.0f32);
    let d = b - a;
    for (p, q) in [
        (-d.x, a.x - rect.left()),
        (d.x, rect.right() - a.x),
        (-d.y, a.y - rect.top()),
        (d.y, rect.bottom() - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                low = low.max(r);
            } else {
                high = high.min(r);
            }
        }
    }
    // Ends inside stay exact, so that the segments of a polyline join where it does not leave.
    let start = if low > 0.0 { a + d * low } else { a };
    let end = if high < 1.0 { a + d * high } else { b };
    (low <= high).then_some((start, end))
}

/// How far past the canvas, in points, a clipped polyline still runs: its casing and
/// feathering at the edge are drawn whole.
const CLIP_MARGIN: f32 = 16.0;

/// The parts of the screen polyline `points` that cross the canvas (grown by [`CLIP_MARGIN`]),
/// each cut where the line leaves and enters: what is drawn of a line that runs far off
/// screen. A streamline towards a goal 10 km away is millions of points long on screen at the
/// default zoom, and its arrow heads every 70 points made a 290 MB vertex buffer, past what
/// wgpu allows, and a panic.
pub fn visible_runs(t: &ViewTransform, points: &[Pos2]) -> Vec<Vec<Pos2>> {
    let rect = t.rect.expand(CLIP_MARGIN);
    let mut runs = Vec::new();
    let mut run: Vec<Pos2> = Vec::new();
    for pair in points.windows(2) {
        match clipped_segment(pair[0], pair[1], rect) {
            Some((a, b)) => {
                if run.last() != Some(&a) {
                    if run.len() >= 2 {
                        runs.push(std::mem::take(&mut run));
                    }
                    run = vec![a];
                }
                run.push(b);
            }
            None => {
                if run.len() >= 2 {
                    runs.push(std::mem::take(&mut run));
                }
                run.clear();
            }
        }
    }
    if run.len() >= 2 {
        runs.push(run);
    }
    runs
}

/// The part of the screen segment from `a` to `b` that crosses the canvas (grown by
/// [`CLIP_MARGIN`]), its start moved back to a whole number of `period` points from `a`, so that
/// a dashed line keeps its dashes where they were; `None` where it misses the canvas. A dashed
/// x' axis from a goal 10 km away was 350 000 dashes a frame.
pub fn visible_segment(t: &ViewTransform, a: Pos2, b: Pos2, period: f32) -> Option<[Pos2; 2]> {
    let (start, end) = clipped_segment(a, b, t.rect.expand(CLIP_MARGIN))?;
    let along = start - a;
    let length = along.length();
    if period <= 0.0 || length == 0.0 {
        return Some([start, end]);
    }
    let whole = (length / period).floor() * period;
    Some([a + along * (whole / length), end])
}

/// The most points a layer of many lines (the streamlines, a sweep's family) draws in all:
/// past it each run is thinned evenly, so that no scene asks egui for a mesh larger than a
/// GPU buffer can hold (six vertices a segment, feathered: about 14 MB here).
pub const LAYER_POINTS: usize = 120_000;

/// `runs` thinned evenly, each keeping its ends, to at most about [`LAYER_POINTS`] in all; so
/// many runs that their ends alone pass it (a field folding into a loop in every cell) keep
/// every k-th run whole and leave the others empty, so that the runs stay in step with
/// whatever the caller keeps beside them (a sweep member's colour).
pub fn within_layer_budget(mut runs: Vec<Vec<Pos2>>) -> Vec<Vec<Pos2>> {
    let points = |runs: &[Vec<Pos2>]| runs.iter().map(Vec::len).sum::<usize>();
    if points(&runs) <= LAYER_POINTS {
        return runs;
    }
    // Each run kept keeps its two ends: their share is at most half the budget.
    let ends = 2 * runs.len();
    if ends > LAYER_POINTS / 2 {
        let every = ends.div_ceil(LAYER_POINTS / 2);
        for (k, run) in runs.iter_mut().enumerate() {
            if k % every != 0 {
                run.clear();
            }
        }
    }
    let stride = points(&runs).div_ceil(LAYER_POINTS);
    if stride <= 1 {
        return runs;
    }
    runs.into_iter()
        .map(|run| {
            let Some(&last) = run.last() else {
                return run;
            };
            let mut thinned: Vec<Pos2> = run.into_iter().step_by(stride).collect();
            if thinned.last() != Some(&last) {
                thinned.push(last);
            }
            thinned
        })
        .collect()
}

/// What a label is drawn over.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ground {
    /// The heatmap's colours or the 3D view: white on a dark shadow.
    Colour,
    /// The white of the plane without its heatmap: black on a white shadow.
    White,
}

/// A short text label beside a marker, on its `ground`; in math text, so that an accent (the
/// tilde of x̃') sits over its letter.
pub fn label(painter: &Painter, at: Pos2, align: Align2, text: &str, ground: Ground) {
    let (ink, shadow) = match ground {
        Ground::Colour => (Color32::WHITE, Color32::from_black_alpha(200)),
        Ground::White => (Color32::BLACK, Color32::from_white_alpha(220)),
    };
    let font = FontId::proportional(13.0);
    for offset in [
        vec2(1.0, 1.0),
        vec2(-1.0, -1.0),
        vec2(1.0, -1.0),
        vec2(-1.0, 1.0),
    ] {
        crate::math_text::paint(painter, at + offset, align, text, font.clone(), shadow);
    }
    crate::math_text::paint(painter, at, align, text, font, ink);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An 800 × 600 canvas at 100 points per metre, the origin in its middle.
    fn canvas_800_by_600() -> ViewTransform {
        ViewTransform {
            rect: egui::Rect::from_min_size(pos2(0.0, 0.0), vec2(800.0, 600.0)),
            center: DVec2::ZERO,
            scale: 100.0,
        }
    }

    #[test]
    fn a_polyline_is_cut_to_its_runs_across_the_canvas() {
        let t = canvas_800_by_600();
        let m = CLIP_MARGIN;
        // In, far out to the right, back in, then out below: two runs, cut at the grown edge.
        let points = [
            pos2(100.0, 100.0),
            pos2(300.0, 100.0),
            pos2(1e7, 100.0),
            pos2(1e7, 300.0),
            pos2(300.0, 300.0),
            pos2(300.0, 1e7),
        ];
        let runs = visible_runs(&t, &points);
        assert_eq!(
            runs,
            vec![
                vec![
                    pos2(100.0, 100.0),
                    pos2(300.0, 100.0),
                    pos2(800.0 + m, 100.0)
                ],
                vec![
                    pos2(800.0 + m, 300.0),
                    pos2(300.0, 300.0),
                    pos2(300.0, 600.0 + m)
                ],
            ]
        );
        // A line wholly inside is one run, as it was; one wholly outside, none.
        let inside = [pos2(10.0, 10.0), pos2(20.0, 30.0), pos2(40.0, 5.0)];
        assert_eq!(visible_runs(&t, &inside), vec![inside.to_vec()]);
        assert!(visible_runs(&t, &[pos2(-500.0, -500.0), pos2(-400.0, 1e6)]).is_empty());
        assert!(visible_runs(&t, &[pos2(10.0, 10.0)]).is_empty());
        // A dashed segment keeps its phase: its start moves back to a whole number of periods.
        let [start, end] =
            visible_segment(&t, pos2(-1000.0, 200.0), pos2(400.0, 200.0), 10.0).expect("crosses");
        assert_eq!((start, end), (pos2(-20.0, 200.0), pos2(400.0, 200.0)));
        assert_eq!(
            visible_segment(&t, pos2(10.0, 10.0), pos2(20.0, 10.0), 10.0),
            Some([pos2(10.0, 10.0), pos2(20.0, 10.0)])
        );
        assert_eq!(
            visible_segment(&t, pos2(-1e6, -10.0), pos2(1e6, -1e3), 10.0),
            None
        );
        // A segment that only crosses the canvas is kept, cut at both ends.
        assert_eq!(
            visible_runs(&t, &[pos2(-1e6, 200.0), pos2(1e6, 200.0)]),
            vec![vec![pos2(-m, 200.0), pos2(800.0 + m, 200.0)]]
        );
    }

    #[test]
    fn many_lines_are_thinned_to_the_layer_s_budget_keeping_their_ends() {
        let line =
            |y: f32, n: usize| -> Vec<Pos2> { (0..n).map(|k| pos2(k as f32 * 0.01, y)).collect() };
        let small = vec![line(0.0, 10), line(1.0, 20), Vec::new()];
        assert_eq!(within_layer_budget(small.clone()), small);
        let mut runs: Vec<Vec<Pos2>> = (0..60).map(|k| line(k as f32, 20_000)).collect();
        runs.push(Vec::new());
        let thinned = within_layer_budget(runs.clone());
        assert_eq!(thinned.len(), 61);
        let total: usize = thinned.iter().map(Vec::len).sum();
        assert!(total <= LAYER_POINTS + 60, "{total}");
        assert!(thinned[60].is_empty());
        for (before, after) in runs.iter().zip(&thinned) {
            assert_eq!(after.first(), before.first());
            assert_eq!(after.last(), before.last());
        }
        // A hundred thousand small loops: their ends alone pass the budget, so some are left
        // out whole, the count of runs staying the same.
        let loops: Vec<Vec<Pos2>> = (0..100_000).map(|k| line(k as f32, 3)).collect();
        let kept = within_layer_budget(loops);
        assert_eq!(kept.len(), 100_000);
        let total: usize = kept.iter().map(Vec::len).sum();
        assert!(total <= LAYER_POINTS, "{total}");
        assert!(kept.iter().filter(|run| !run.is_empty()).count() > 10_000);
    }

    #[test]
    fn a_long_path_is_drawn_with_at_most_a_point_per_pixel_and_keeps_its_ends() {
        let t = canvas_800_by_600();
        // Two million ticks along 4 m of a wave: 400 px across on screen.
        let n = 2_000_000;
        let wave = |k: usize| {
            let x = -2.0 + 4.0 * k as f64 / n as f64;
            DVec2::new(x, 0.5 * (3.0 * x).sin())
        };
        let drawn = polyline(&t, (0..=n).map(wave));
        assert!(
            drawn.len() < 600 && drawn.len() > 20,
            "{} points",
            drawn.len()
        );
        assert_eq!(drawn[0], t.to_screen(wave(0)));
        assert_eq!(*drawn.last().expect("points"), t.to_screen(wave(n)));
        // Zoomed in a million-fold the count is capped.
        let close = ViewTransform { scale: 1e8, ..t };
        assert!(polyline(&close, (0..=n).map(wave)).len() <= MAX_POLYLINE_POINTS + 1);
    }

    /// The distance from `p` to the polyline `points`.
    fn distance_to_polyline(p: Pos2, points: &[Pos2]) -> f32 {
        points
            .windows(2)
            .map(|pair| distance_sq_to_segment(p, pair[0], pair[1]).sqrt())
            .fold(f32::INFINITY, f32::min)
    }

    #[test]
    fn a_simplified_polyline_passes_within_the_tolerance_of_every_point() {
        // A spiral, a zigzag of 0.1 px (all of it within the tolerance) and a loop that ends
        // where it starts, with far more points than a run.
        let spiral: Vec<Pos2> = (0..3000)
            .map(|k| {
                let a = k as f32 * 0.01;
                pos2(300.0 + a * 10.0 * a.cos(), 300.0 + a * 10.0 * a.sin())
            })
            .collect();
        let zigzag: Vec<Pos2> = (0..2000)
            .map(|k| pos2(k as f32 * 0.8, if k % 2 == 0 { 0.0 } else { 0.1 }))
            .collect();
        let circle: Vec<Pos2> = (0..=1000)
            .map(|k| {
                let a = std::f32::consts::TAU * k as f32 / 1000.0;
                pos2(100.0 * a.cos(), 100.0 * a.sin())
            })
            .collect();
        for (name, points) in [("spiral", spiral), ("zigzag", zigzag), ("circle", circle)] {
            let kept = simplified(&points, SIMPLIFY_TOLERANCE_PX);
            assert_eq!(kept.first(), points.first(), "{name}");
            assert_eq!(kept.last(), points.last(), "{name}");
            assert!(
                kept.len() < points.len() / 3,
                "{name}: {} of {}",
                kept.len(),
                points.len()
            );
            let worst = points
                .iter()
                .map(|p| distance_to_polyline(*p, &kept))
                .fold(0.0, f32::max);
            assert!(worst <= SIMPLIFY_TOLERANCE_PX + 1e-4, "{name}: {worst}");
            // Kept points keep their order: the simplified line is a subsequence.
            let mut rest = points.iter();
            assert!(kept.iter().all(|k| rest.any(|p| p == k)), "{name}");
        }
        assert_eq!(simplified(&[pos2(1.0, 2.0)], 0.2), vec![pos2(1.0, 2.0)]);
        assert!(simplified(&[], 0.2).is_empty());
    }
}
