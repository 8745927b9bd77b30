//! The α_a slider: a custom-painted track that shows α̃ (eq. 20) as a line with its value, tints
//! the band above it where a local minimum appears, marks the numeric onset with obstacles
//! included, and reads out α/α̃. When condition (18) fails it says so in words instead.

use apf_core::analysis::AttractorReport;

use super::widgets::themed;
use crate::derived::OnsetView;
use crate::resolution::rounded;
use apf_core::text::Num;
use egui::{Align2, Color32, FontId, Rect, Sense, Stroke, pos2, vec2};

/// The accessible label of the slider; tests find it by this label and the slider role.
pub const LABEL: &str = "α_a";

/// What the slider shows of the numeric onset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnsetMark {
    /// What is known.
    pub view: OnsetView,
    /// While it is searched: the searches so far and the bracket, if bisecting.
    pub progress: Option<(usize, Option<[f64; 2]>)>,
}

impl OnsetMark {
    /// The value to mark (known or stale).
    fn value(&self) -> Option<f64> {
        match self.view {
            OnsetView::Known(v) | OnsetView::Stale(v) => Some(v),
            _ => None,
        }
    }

    /// The line under the track that says what the mark is, or why there is none: short, as it
    /// must fit under the track of a narrow panel ([`OnsetMark::progress_text`] has the rest).
    pub fn caption(&self) -> String {
        let searching = match self.progress {
            Some((_, Some([low, high]))) => {
                // Significant digits: a bracket of 10⁻⁶ read "[0.0000, 0.0000]".
                let four = |v| Num(apf_core::text::significant(v, 4));
                format!("in [{}, {}]", four(low), four(high))
            }
            Some(_) => "searching".to_owned(),
            None => "searched when you let go".to_owned(),
        };
        match self.view {
            OnsetView::Known(v) => format!("▼ numeric onset {v:.4}"),
            OnsetView::Stale(v) => format!("▽ onset was {v:.4}; now {searching}"),
            OnsetView::Pending => format!("numeric onset: {searching}"),
            OnsetView::Unknown => "numeric onset not known: the search ran out of work".to_owned(),
            OnsetView::None => "no numeric onset up to 8 × the reference α".to_owned(),
        }
    }

    /// The search under way, in full, for the slider's tooltip; `None` when none is.
    pub fn progress_text(&self) -> Option<String> {
        if !matches!(self.view, OnsetView::Stale(_) | OnsetView::Pending) {
            return None;
        }
        let before = match self.view {
            OnsetView::Stale(v) => format!("Before the last change the onset was {v:.4}. "),
            _ => String::new(),
        };
        Some(match self.progress {
            Some((steps, Some([low, high]))) => format!(
                "{before}The search for the changed scene has it in [{}, {}] after {steps} \
                 searches.",
                Num(apf_core::text::significant(low, 6)),
                Num(apf_core::text::significant(high, 6))
            ),
            Some((steps, None)) => {
                format!("{before}The search for the changed scene has made {steps} searches.")
            }
            None => format!("{before}The search starts when you let go of what you drag."),
        })
    }
}

/// The slider's upper end for this attractor: room above α̃ (or the reference α) and above
/// the onset.
pub fn range_max(report: &AttractorReport, onset: Option<f64>) -> f64 {
    let mut top = 2.0 * report.reference_alpha;
    if let Some(onset) = onset {
        top = top.max(1.25 * onset);
    }
    top.max(1.2 * report.alpha).max(1e-6)
}

/// The accessible label of attractor `index`'s slider: [`LABEL`] for the first, `α_a[i]` after.
pub fn label(index: usize) -> String {
    if index == 0 {
        LABEL.to_owned()
    } else {
        format!("{LABEL}[{index}]")
    }
}

/// What the user set on the slider.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SliderValue {
    /// An absolute α: asked for by a screen reader (exactly), or from the pointer or the keys
    /// where there is no α̃ (rounded as below).
    Alpha(f64),
    /// α/α̃, from the pointer or the keys, rounded to the decimals that one point of the track
    /// resolves: a position on screen holds no more digits than that, and a stored
    /// `1.4117647409439087` would be only the single-precision pointer's rounding.
    Ratio(f64),
}

impl SliderValue {
    /// The α it stands for, given the attractor's α̃.
    pub fn alpha(self, alpha_tilde: Option<f64>) -> f64 {
        match (self, alpha_tilde) {
            (Self::Alpha(alpha), _) => alpha,
            (Self::Ratio(ratio), Some(bound)) => ratio * bound,
            // Not made without α̃ (see `snapped`).
            (Self::Ratio(ratio), None) => ratio,
        }
    }
}

/// `alpha` as the pointer or the keys set it on a track where a point spans `per_point` of α:
/// α/α̃ rounded to the decimals of a point's share of α̃ where α̃ exists, else α to those of
/// `per_point`.
fn snapped(alpha: f64, per_point: f64, alpha_tilde: Option<f64>) -> SliderValue {
    match alpha_tilde.filter(|bound| *bound > 0.0) {
        Some(bound) => SliderValue::Ratio(rounded(alpha / bound, per_point / bound)),
        None => SliderValue::Alpha(rounded(alpha, per_point)),
    }
}

/// Shows the slider for attractor `index`. Returns what the user set and the slider's id when
/// the user changed it.
pub fn ui(
    ui: &mut egui::Ui,
    report: &AttractorReport,
    index: usize,
    onset: OnsetMark,
) -> Option<(SliderValue, egui::Id)> {
    let max = range_max(report, onset.value());
    let width = ui.available_width().clamp(180.0, 420.0);
    let (rect, response) = ui.allocate_exact_size(vec2(width, 52.0), Sense::click_and_drag());
    let track = Rect::from_min_max(
        pos2(rect.left() + 8.0, rect.top() + 6.0),
        pos2(rect.right() - 8.0, rect.top() + 20.0),
    );
    let scale = Scale { track, max };
    let changed = input(ui, &response, &scale, report);
    let value = changed.map_or(report.alpha, |v| v.alpha(report.alpha_tilde));
    accessibility(ui, &response, index, value, max);
    paint(ui, &response, rect, &scale, report, value, onset);
    changed.map(|value| (value, response.id))
}

/// The track on screen and the α at its right end.
struct Scale {
    track: Rect,
    max: f64,
}

impl Scale {
    fn x_of(&self, a: f64) -> f32 {
        self.track.left() + (a / self.max).clamp(0.0, 1.0) as f32 * self.track.width()
    }

    fn a_of(&self, x: f32) -> f64 {
        f64::from(((x - self.track.left()) / self.track.width()).clamp(0.0, 1.0)) * self.max
    }
}

/// The arrow-key steps that Page Up and Page Down take at once, as a browser's range input does
/// (a tenth of the track).
const PAGE_STEPS: f64 = 20.0;

/// What the user set this frame with the pointer, the keys (an arrow a 200th of the track, Page
/// Up and Down a tenth, Home and End to its ends) or a screen reader, if any.
fn input(
    ui: &egui::Ui,
    response: &egui::Response,
    scale: &Scale,
    report: &AttractorReport,
) -> Option<SliderValue> {
    let max = scale.max;
    let id = response.id;
    let per_point = max / f64::from(scale.track.width().max(1.0));
    let snap = |alpha: f64| snapped(alpha, per_point, report.alpha_tilde);
    let mut value = report.alpha;
    let mut changed = None;
    // A press on the track gives the slider the keys, as a browser's range input has them after
    // a click (egui focuses a widget by Tab only).
    if (response.is_pointer_button_down_on() || response.clicked()) && !response.has_focus() {
        response.request_focus();
    }
    if let Some(p) = response.interact_pointer_pos() {
        let v = snap(scale.a_of(p.x));
        if (v.alpha(report.alpha_tilde) - value).abs() > 0.0 {
            changed = Some(v);
            value = v.alpha(report.alpha_tilde);
        }
    }
    // Keyboard and screen-reader control, as egui's own slider offers, with the arrow keys held
    // by the slider while it has the focus (egui would move the focus to a neighbour with them):
    // right and up raise α_a, left and down lower it, as a browser's range input and the page's
    // accessibility mirror do; Home and End go to its ends.
    let step = max / 200.0;
    if response.has_focus() {
        ui.memory_mut(|memory| {
            memory.set_focus_lock_filter(
                id,
                egui::EventFilter {
                    horizontal_arrows: true,
                    vertical_arrows: true,
                    ..Default::default()
                },
            );
        });
        let (lower, raise, to_start, to_end) = ui.input(|i| {
            let presses = |key| i.num_presses(key) as f64;
            (
                presses(egui::Key::ArrowLeft)
                    + presses(egui::Key::ArrowDown)
                    + PAGE_STEPS * presses(egui::Key::PageDown),
                presses(egui::Key::ArrowRight)
                    + presses(egui::Key::ArrowUp)
                    + PAGE_STEPS * presses(egui::Key::PageUp),
                i.key_pressed(egui::Key::Home),
                i.key_pressed(egui::Key::End),
            )
        });
        let steps = raise - lower;
        let target = match (to_start, to_end) {
            (true, _) => Some(0.0),
            (false, true) => Some(max),
            (false, false) => (steps != 0.0).then(|| (value + steps * step).clamp(0.0, max)),
        };
        if let Some(target) = target {
            let v = snap(target);
            value = v.alpha(report.alpha_tilde);
            changed = Some(v);
        }
    }
    let requested = ui.input(|input| {
        use egui::accesskit::{Action, ActionData};
        input
            .accesskit_action_requests(id, Action::SetValue)
            .filter_map(|request| match request.data {
                Some(ActionData::NumericValue(v)) => Some(v),
                _ => None,
            })
            .last()
    });
    if let Some(v) = requested.filter(|v| v.is_finite()) {
        value = v.max(0.0);
        changed = Some(SliderValue::Alpha(value));
    }
    let increments = ui.input(|input| {
        use egui::accesskit::Action;
        input.num_accesskit_action_requests(id, Action::Increment) as f64
            - input.num_accesskit_action_requests(id, Action::Decrement) as f64
    });
    if increments != 0.0 {
        changed = Some(snap((value + increments * step).clamp(0.0, max)));
    }
    changed
}

/// The slider's role, label, value and range for screen readers and tests.
fn accessibility(ui: &egui::Ui, response: &egui::Response, index: usize, value: f64, max: f64) {
    response.widget_info(|| egui::WidgetInfo::slider(true, value, label(index)));
    ui.ctx().accesskit_node_builder(response.id, |builder| {
        use egui::accesskit::Action;
        builder.set_min_numeric_value(0.0);
        builder.set_max_numeric_value(max);
        builder.set_numeric_value_step(max / 200.0);
        builder.add_action(Action::SetValue);
        builder.add_action(Action::Increment);
        builder.add_action(Action::Decrement);
    });
}

/// The track, the band above α̃ with its mark, the onset mark and the handle.
fn paint(
    ui: &egui::Ui,
    response: &egui::Response,
    rect: Rect,
    scale: &Scale,
    report: &AttractorReport,
    value: f64,
    onset: OnsetMark,
) {
    let track = scale.track;
    let x_of = |a: f64| scale.x_of(a);
    let painter = ui.painter_at(rect.expand(2.0));
    let visuals = ui.visuals();
    painter.rect_filled(track, 4.0, visuals.extreme_bg_color);
    let text = visuals.text_color();
    let font = FontId::proportional(11.0);
    if let Some(alpha_tilde) = report.alpha_tilde {
        // The band above α̃: a spurious minimum appears on the x' axis there.
        let band = Rect::from_min_max(pos2(x_of(alpha_tilde), track.top()), track.right_bottom());
        painter.rect_filled(band, 4.0, Color32::from_rgba_unmultiplied(230, 60, 40, 90));
        let x = x_of(alpha_tilde);
        painter.line_segment(
            [pos2(x, track.top() - 4.0), pos2(x, track.bottom() + 4.0)],
            Stroke::new(2.0, Color32::from_rgb(230, 60, 40)),
        );
        crate::math_text::paint(
            &painter,
            pos2(x, track.bottom() + 5.0),
            Align2::CENTER_TOP,
            &format!("α̃ = {alpha_tilde:.4}"),
            font.clone(),
            themed(
                visuals,
                Color32::from_rgb(240, 100, 80),
                Color32::from_rgb(185, 45, 25),
            ),
        );
    }
    if let Some(value) = onset.value() {
        // A known onset is a solid mark; one from before the last change is hollow and faded.
        let stale = matches!(onset.view, OnsetView::Stale(_));
        let color = if stale {
            Color32::from_rgba_unmultiplied(180, 120, 255, 110)
        } else {
            Color32::from_rgb(180, 120, 255)
        };
        let x = x_of(value);
        let top = track.top();
        let stroke = Stroke::new(2.0, color);
        if stale {
            painter.extend(egui::Shape::dashed_line(
                &[pos2(x, top - 4.0), pos2(x, track.bottom() + 4.0)],
                stroke,
                3.0,
                2.0,
            ));
        } else {
            painter.line_segment([pos2(x, top - 4.0), pos2(x, track.bottom() + 4.0)], stroke);
        }
        let triangle = vec![
            pos2(x, top - 1.0),
            pos2(x - 4.0, top - 7.0),
            pos2(x + 4.0, top - 7.0),
        ];
        let (fill, outline) = if stale {
            (Color32::TRANSPARENT, stroke)
        } else {
            (color, Stroke::NONE)
        };
        painter.add(egui::Shape::convex_polygon(triangle, fill, outline));
    }
    // One line, cut with "…" at the slider's right edge: a long one ran out of the panel.
    let caption_color = themed(
        visuals,
        Color32::from_rgb(190, 150, 255),
        Color32::from_rgb(110, 60, 190),
    );
    let mut job =
        egui::text::LayoutJob::simple_singleline(onset.caption(), font.clone(), caption_color);
    job.wrap = egui::text::TextWrapping::truncate_at_width(rect.right() - track.left());
    let galley = painter.layout_job(job);
    painter.galley(
        pos2(track.left(), track.bottom() + 18.0),
        galley,
        caption_color,
    );
    // The handle.
    let hx = x_of(value);
    let handle_color = if response.dragged() || response.has_focus() {
        visuals.selection.bg_fill
    } else {
        text
    };
    painter.circle(
        pos2(hx, track.center().y),
        8.0,
        handle_color,
        Stroke::new(1.5, visuals.extreme_bg_color),
    );
    painter.text(
        pos2(track.left(), track.bottom() + 5.0),
        Align2::LEFT_TOP,
        "0",
        font,
        text,
    );
    if response.hovered() && !response.dragged() {
        let mut tip = "α_a, eq. (5): the depth of the local attractor.".to_owned();
        if report.alpha_tilde.is_some() {
            tip.push_str(
                " Above α̃ (red line and band) the attractor makes a local minimum and a saddle \
                 on the x' axis, by the closed form that ignores obstacles.",
            );
        }
        if onset.value().is_some() {
            tip.push_str(
                " The purple mark is where the numeric search, with the obstacles, finds the \
                 first spurious minimum.",
            );
        }
        if let Some(progress) = onset.progress_text() {
            tip.push(' ');
            tip.push_str(&progress);
        }
        // Beside the panel, over the canvas's edge: above, it hid the α readout (which changes
        // as the slider moves), below, the captions and the status line. Where there is no room
        // beside it (a phone's sheet), above.
        let mut tooltip = egui::Tooltip::for_enabled(response);
        tooltip.popup = tooltip
            .popup
            .align(egui::RectAlign::LEFT_START)
            .align_alternatives(&[egui::RectAlign::TOP_START]);
        tooltip.show(|ui| {
            let width = ui.spacing().tooltip_width;
            ui.add(crate::math_text::MathLabel::new(&tip).wrap_at(width))
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_onset_caption_gives_a_tiny_bracket_in_significant_digits() {
        let mark = OnsetMark {
            view: OnsetView::Stale(0.3325),
            progress: Some((3, Some([1.234_44e-6, 2.5e-6]))),
        };
        assert_eq!(
            mark.caption(),
            "▽ onset was 0.3325; now in [1.234e-6, 2.5e-6]"
        );
        assert_eq!(
            mark.progress_text().as_deref(),
            Some(
                "Before the last change the onset was 0.3325. The search for the changed scene \
                 has it in [1.23444e-6, 2.5e-6] after 3 searches."
            )
        );
        let mark = OnsetMark {
            view: OnsetView::Pending,
            progress: Some((2, Some([0.812_345, 0.9]))),
        };
        assert_eq!(mark.caption(), "numeric onset: in [0.8123, 0.9]");
        let known = OnsetMark {
            view: OnsetView::Known(0.3325),
            progress: None,
        };
        assert_eq!(known.progress_text(), None);
    }

    #[test]
    fn a_pointer_value_keeps_the_digits_a_point_resolves() {
        // A point of a 340-point track of 2 α̃ is 0.0059 α̃: three decimals of the ratio.
        let bound = 0.3326;
        let per_point = 2.0 * bound / 340.0;
        let from_pointer = f64::from(0.705_882_4_f32) * 2.0 * bound;
        assert_eq!(
            snapped(from_pointer, per_point, Some(bound)),
            SliderValue::Ratio(1.412)
        );
        // Without α̃, α itself: a point is 0.00196 of α here, so three decimals too.
        assert_eq!(
            snapped(0.471_123_4, per_point, None),
            SliderValue::Alpha(0.471)
        );
        // The α a ratio stands for.
        assert!((SliderValue::Ratio(1.5).alpha(Some(bound)) - 1.5 * bound).abs() < 1e-15);
        assert_eq!(SliderValue::Alpha(0.2).alpha(Some(bound)), 0.2);
    }
}
