//! The critical points of U_t as the search classified them, with a tooltip on hover.

use apf_core::analysis::{AnalysisReport, CriticalKind, CriticalPoint};
use egui::{Color32, Pos2, Shape, Stroke, vec2};

use super::Painting;

/// How close the pointer must be to a point for its tooltip, in screen points.
const HOVER: f32 = 9.0;

/// A point's kind in words.
fn describe(report: &AnalysisReport, p: &CriticalPoint) -> &'static str {
    match p.kind {
        CriticalKind::Minimum if report.global_minimum == Some(p.position) => "global minimum",
        CriticalKind::Minimum => "spurious local minimum",
        CriticalKind::Saddle => "saddle",
        CriticalKind::Maximum => "maximum",
        CriticalKind::Degenerate => "degenerate point",
    }
}

fn marker(painter: &egui::Painter, c: Pos2, kind: CriticalKind, spurious: bool) {
    match kind {
        CriticalKind::Minimum => {
            let color = if spurious {
                Color32::from_rgb(255, 60, 60)
            } else {
                Color32::from_rgb(80, 255, 120)
            };
            painter.circle(c, 6.0, color, Stroke::new(1.5, Color32::BLACK));
        }
        CriticalKind::Saddle => {
            let s = 6.0;
            let stroke = Stroke::new(3.0, Color32::from_rgb(255, 200, 0));
            painter.line_segment([c + vec2(-s, -s), c + vec2(s, s)], stroke);
            painter.line_segment([c + vec2(-s, s), c + vec2(s, -s)], stroke);
        }
        CriticalKind::Maximum => {
            painter.add(Shape::convex_polygon(
                vec![c + vec2(0.0, -7.0), c + vec2(6.5, 5.0), c + vec2(-6.5, 5.0)],
                Color32::from_rgb(220, 90, 255),
                Stroke::new(1.0, Color32::BLACK),
            ));
        }
        CriticalKind::Degenerate => {
            painter.rect_stroke(
                egui::Rect::from_center_size(c, vec2(10.0, 10.0)),
                0.0,
                Stroke::new(2.0, Color32::WHITE),
                egui::StrokeKind::Middle,
            );
        }
    }
}

/// Paints the layer.
pub fn paint(p: &mut Painting<'_>) {
    let report = &p.outputs.report;
    let hover = p.response.hover_pos();
    let mut hovered = None;
    for point in &report.critical_points {
        let c = p.t.to_screen(point.position);
        let spurious =
            point.kind == CriticalKind::Minimum && report.global_minimum != Some(point.position);
        marker(p.painter, c, point.kind, spurious);
        if hover.is_some_and(|h| h.distance(c) < HOVER) {
            hovered = Some(*point);
        }
    }
    if let Some(point) = hovered {
        let kind = describe(report, &point);
        p.response.clone().on_hover_ui_at_pointer(|ui| {
            ui.label(format!(
                "{kind}\nx = ({:.4}, {:.4}) m\nU_t = {:.5}\nHessian eigenvalues {:.3}, {:.3}",
                point.position.x,
                point.position.y,
                point.potential,
                point.eigenvalues[0],
                point.eigenvalues[1]
            ));
        });
    }
}
