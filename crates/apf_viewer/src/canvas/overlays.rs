//! Overlays on top of the layers: the sweep's colour legend, the free cross-section line, and
//! the halo on what the current lesson step points at. Like the layers, they only draw what is
//! already computed.

use apf_core::DVec2;
use egui::{Align2, Color32, FontId, Painter, Pos2, Shape, Stroke, pos2, vec2};

use super::{ViewTransform, family_color};
use crate::context::ViewerContext;
use crate::lesson::Highlight;
use crate::math_text;

/// The colour of the lesson's halo: a highlighter yellow-green, a colour no symbol of the style
/// table uses (the attractor is magenta).
pub const HALO: Color32 = Color32::from_rgb(190, 255, 0);
const SECTION: Color32 = Color32::from_rgb(120, 255, 230);

/// The legend of the sweep, in the canvas's top-left corner: the parameter, a colour bar from
/// the first to the last value, and the progress. Returns where it was drawn.
pub fn sweep_legend(
    painter: &Painter,
    ctx: &ViewerContext<'_>,
    t: &ViewTransform,
) -> Option<egui::Rect> {
    let job = ctx.derived.sweep.as_ref()?;
    let origin = t.rect.left_top() + vec2(12.0, 12.0);
    // In math text, so that the tilde of α̃ sits over its letter.
    let title = format!(
        "sweep of {}",
        apf_core::sweep::parameter_axis_label(&job.param)
    );
    let title_font = FontId::proportional(13.0);
    let title_size = math_text::size(painter, &title, title_font.clone());
    let bar = egui::Rect::from_min_size(origin + vec2(0.0, 22.0), vec2(180.0, 10.0));
    let width = title_size.x.max(bar.width());
    let panel = egui::Rect::from_min_max(
        origin - vec2(6.0, 6.0),
        pos2(origin.x + width + 6.0, bar.bottom() + 36.0),
    );
    painter.rect_filled(panel, 4.0, Color32::from_black_alpha(170));
    math_text::paint(
        painter,
        origin,
        Align2::LEFT_TOP,
        &title,
        title_font,
        Color32::WHITE,
    );
    let steps = 48;
    for k in 0..steps {
        let f = k as f32 / steps as f32;
        let x0 = bar.left() + f * bar.width();
        let x1 = bar.left() + (k + 1) as f32 / steps as f32 * bar.width();
        painter.rect_filled(
            egui::Rect::from_min_max(pos2(x0, bar.top()), pos2(x1 + 0.5, bar.bottom())),
            0.0,
            family_color(f64::from(f)),
        );
    }
    let (first, last) = job.range();
    let label = |p: Pos2, align: Align2, text: String| {
        math_text::paint(
            painter,
            p,
            align,
            &text,
            FontId::monospace(11.0),
            Color32::WHITE,
        );
    };
    // With their unit, as the legends of the figures: 182°, 0.4 α̃, 0.05 m.
    let value = |v: f64| apf_core::sweep::parameter_value(&job.param, v);
    label(
        bar.left_bottom() + vec2(0.0, 3.0),
        Align2::LEFT_TOP,
        value(first),
    );
    label(
        bar.right_bottom() + vec2(0.0, 3.0),
        Align2::RIGHT_TOP,
        value(last),
    );
    let reached = job
        .members
        .iter()
        .filter(|m| m.row.outcome == apf_core::sim::Outcome::Reached)
        .count();
    let stale = if job.base == *ctx.scene() {
        ""
    } else {
        "  (scene changed)"
    };
    label(
        bar.left_bottom() + vec2(0.0, 18.0),
        Align2::LEFT_TOP,
        format!(
            "{}/{} runs, {reached} reached{stale}",
            job.members.len(),
            job.total()
        ),
    );
    Some(panel)
}

/// The free cross-section line, with its ends marked A and B.
pub fn section_line(painter: &Painter, ctx: &ViewerContext<'_>, t: &ViewTransform) {
    let Some([from, to]) = ctx.settings.section else {
        return;
    };
    let (a, b) = (t.to_screen(from), t.to_screen(to));
    painter.line_segment([a, b], Stroke::new(2.0, SECTION));
    for (p, name) in [(a, "A"), (b, "B")] {
        painter.circle_filled(p, 4.0, SECTION);
        painter.text(
            p + vec2(6.0, -6.0),
            Align2::LEFT_BOTTOM,
            name,
            FontId::proportional(13.0),
            SECTION,
        );
    }
}

/// Where the pointer is in the other half of the split view: a white ring with a dark rim and
/// a dot, so that a point read in one view is found in the other.
pub fn linked_pointer(painter: &Painter, at: Pos2) {
    painter.circle_stroke(at, 7.0, Stroke::new(4.0, Color32::from_black_alpha(200)));
    painter.circle_stroke(at, 7.0, Stroke::new(2.0, Color32::WHITE));
    painter.circle_filled(at, 1.5, Color32::WHITE);
}

fn ring(painter: &Painter, center: Pos2, radius: f32) {
    painter.circle_stroke(center, radius, Stroke::new(5.0, HALO));
}

/// The halo along the set within `r` metres of a wall's or polygon's core.
fn outline(painter: &Painter, t: &ViewTransform, shape: &apf_core::Shape, r: f64) {
    let points = shape
        .outline(r, 64)
        .into_iter()
        .map(|p| t.to_screen(p))
        .collect();
    painter.add(Shape::closed_line(points, Stroke::new(5.0, HALO)));
}

/// The halo on what the lesson's current step points at (nothing when the lesson is closed).
pub fn lesson_halo(
    painter: &Painter,
    ctx: &ViewerContext<'_>,
    t: &ViewTransform,
    below: Option<egui::Rect>,
) {
    let Some(highlight) = ctx.settings.lesson.highlight() else {
        return;
    };
    let Some(outputs) = ctx.outputs() else {
        return;
    };
    let scene = ctx.shown_scene();
    let report = &outputs.report;
    let goal = scene.goal.position;
    match highlight {
        Highlight::Goal => ring(painter, t.to_screen(goal), 16.0),
        Highlight::Obstacles => {
            for o in &scene.obstacles {
                match &o.shape {
                    apf_core::Shape::Disc(center) => {
                        ring(painter, t.to_screen(*center), t.length(o.radius) + 6.0);
                    }
                    shape => outline(painter, t, shape, o.radius + 6.0 / t.scale),
                }
            }
        }
        Highlight::ObstacleActiveRegion => {
            for (o, r) in scene.obstacles.iter().zip(&report.obstacles) {
                if let Some(active) = r.active_radius {
                    match &o.shape {
                        apf_core::Shape::Disc(center) => {
                            ring(painter, t.to_screen(*center), t.length(active));
                        }
                        shape => outline(painter, t, shape, active),
                    }
                }
            }
        }
        Highlight::Attractors => {
            for a in &scene.attractors {
                ring(painter, t.to_screen(a.position), 14.0);
            }
        }
        Highlight::AttractorActiveRegion => {
            for (a, r) in scene.attractors.iter().zip(&report.attractors) {
                if let Some(active) = r.active_radius {
                    ring(painter, t.to_screen(a.position), t.length(active));
                }
            }
        }
        Highlight::Axis | Highlight::AlphaBand => {
            for a in &report.attractors {
                let dir = (a.position - goal).normalize_or_zero();
                let end = goal + dir * a.x_prime * 1.25;
                painter.line_segment(
                    [t.to_screen(goal), t.to_screen(end)],
                    Stroke::new(6.0, HALO),
                );
                if let Some(x_tilde) = a.x_tilde_prime {
                    ring(painter, t.to_screen(goal + dir * x_tilde), 10.0);
                }
            }
        }
        Highlight::CriticalPoints => {
            for p in &report.critical_points {
                ring(painter, t.to_screen(p.position), 12.0);
            }
        }
        Highlight::Path => {
            let run = outputs.simulation(ctx.settings.model);
            let points: Vec<Pos2> = run.ticks.iter().map(|k| t.to_screen(k.position)).collect();
            painter.add(Shape::line(points, Stroke::new(7.0, HALO)));
        }
    }
    // In the top-left corner, which the legend, the colour bar and the scale bar leave free
    // (under the sweep's legend, `below`, when there is one), on a dark backing so that it
    // reads over any colour of the heatmap.
    let galley = painter.layout(
        "lesson: the highlighted part is what this step explains".to_owned(),
        FontId::proportional(12.0),
        HALO,
        0.5 * t.rect.width(),
    );
    let top = below.map_or(t.rect.top(), |legend| legend.bottom());
    let at = pos2(t.rect.left(), top) + vec2(12.0, 12.0);
    let backing = egui::Rect::from_min_size(at, galley.size()).expand(4.0);
    painter.rect_filled(backing, 4.0, Color32::from_black_alpha(170));
    painter.galley(at, galley, HALO);
}

/// Whether `from` and `to` are far enough apart on screen (3 points) for a drawn section to count.
pub fn is_drawn_section(t: &ViewTransform, from: DVec2, to: DVec2) -> bool {
    t.to_screen(from).distance(t.to_screen(to)) > 3.0
}
