//! Small widgets and text helpers the panels share.

use egui::Color32;
use std::ops::RangeInclusive;

/// Text with commands in it: the pieces in turn, each `(text, is_code)`, a command in egui's
/// code style (monospace on a faint background) rather than between backticks; the rest in the
/// weak text colour where `weak`.
pub fn with_code(ui: &egui::Ui, pieces: &[(&str, bool)], weak: bool) -> egui::WidgetText {
    let mut job = egui::text::LayoutJob::default();
    for &(text, code) in pieces {
        let text = egui::RichText::new(text);
        let text = match (code, weak) {
            (true, _) => text.code(),
            (false, true) => text.weak(),
            (false, false) => text,
        };
        text.append_to(
            &mut job,
            ui.style(),
            egui::FontSelection::Default,
            egui::Align::Center,
        );
    }
    job.into()
}

/// A labelled number with its tooltip; the value can be dragged or typed exactly (see
/// [`checked_number`]). Returns the new value and the widget's response when the user changed
/// it.
pub fn number(
    ui: &mut egui::Ui,
    label: &str,
    tooltip: &str,
    value: f64,
    speed: f64,
    range: RangeInclusive<f64>,
) -> Option<(f64, egui::Response)> {
    let mut edited = value;
    // The label without its equation's number: "σ" of "σ  (1)", "max time" as it is.
    let field = label.split("  (").next().unwrap_or(label).trim();
    let response = ui
        .horizontal(|ui| {
            let tip = crate::math_text::body_text(ui, tooltip);
            let name = ui
                .add(crate::math_text::MathLabel::new(label))
                .on_hover_text(tip.clone());
            checked_number(ui, &mut edited, field, range, speed, "")
                .labelled_by(name.id)
                .on_hover_text(tip)
        })
        .inner;
    response.changed().then_some((edited, response))
}

/// A number field for `value` that can be dragged (by `speed` a point) or typed, shown with
/// `suffix`. A typed value is taken when the field is left (Enter, Tab or a click elsewhere);
/// one that is not a finite number in `range` is refused, the value kept, and the refusal,
/// named by `field`, left for [`take_typed_refusal`], which the app turns into its one-line
/// error: egui's own field clamps it (σ = −1 became 10⁻⁶) or drops it (`abc`) silently.
pub fn checked_number(
    ui: &mut egui::Ui,
    value: &mut f64,
    field: &str,
    range: RangeInclusive<f64>,
    speed: f64,
    suffix: &str,
) -> egui::Response {
    let refused = std::cell::RefCell::new(None);
    let response = ui.add(
        egui::DragValue::new(value)
            .speed(speed)
            .range(range.clone())
            .max_decimals(6)
            .suffix(suffix)
            .update_while_editing(false)
            .custom_parser(|text| {
                let text = text.strip_suffix(suffix.trim()).unwrap_or(text);
                typed_number(text, &range)
                    .map_err(|why| *refused.borrow_mut() = Some(why))
                    .ok()
            }),
    );
    if let Some(why) = refused.into_inner() {
        ui.data_mut(|d| d.insert_temp(refusal_id(), format!("{field}: {why}")));
    }
    response
}

fn refusal_id() -> egui::Id {
    egui::Id::NULL.with("apf_typed_refusal")
}

/// The refusal of a value typed into a [`checked_number`] (or a [`number`]) this frame, if any:
/// the field and why.
pub fn take_typed_refusal(ctx: &egui::Context) -> Option<String> {
    ctx.data_mut(|d| d.remove_temp::<String>(refusal_id()))
}

/// The number typed as `text`, as egui reads it (spaces ignored, `−` a minus), if it is a
/// finite number within `range`; else why not, in words.
fn typed_number(text: &str, range: &RangeInclusive<f64>) -> Result<f64, String> {
    use apf_core::text::{Num, sanitize};
    let cleaned: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == '−' { '-' } else { c })
        .collect();
    if cleaned.is_empty() {
        return Err("empty; type a number".to_owned());
    }
    let value: f64 = cleaned.parse().map_err(|_| {
        format!(
            "`{}` is not a number (write e.g. 0.25 or 1e-3)",
            sanitize(text.trim(), 24)
        )
    })?;
    if !value.is_finite() {
        return Err(format!("must be a finite number, got {}", Num(value)));
    }
    if !range.contains(&value) {
        return Err(format!(
            "must be between {} and {}, got {}",
            Num(*range.start()),
            Num(*range.end()),
            Num(value)
        ));
    }
    Ok(value)
}

/// The undo group of a widget: the edits it makes during one press are one step.
pub fn group(response: &egui::Response) -> Option<crate::history::EditGroup> {
    Some(crate::history::EditGroup(response.id.value()))
}

/// The colour of a verdict that reads on the current theme: a pass green and a fail red dark
/// enough on a light panel and light enough on a dark one.
pub fn verdict_color(ui: &egui::Ui, verdict: Option<bool>) -> Color32 {
    let dark = ui.visuals().dark_mode;
    match (verdict, dark) {
        (Some(true), true) => Color32::from_rgb(120, 225, 120),
        (Some(true), false) => Color32::from_rgb(0, 110, 20),
        (Some(false), true) => Color32::from_rgb(255, 120, 110),
        (Some(false), false) => Color32::from_rgb(180, 20, 10),
        (None, _) => ui.visuals().text_color(),
    }
}

/// What a message line of the status bar says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MessageKind {
    /// Something failed (an input refused, an export that could not be written).
    Error,
    /// A result may be incomplete (a work budget spent).
    Warning,
    /// Information (what a loaded preset is, an export written).
    Notice,
}

/// The colour of a message of `kind` that reads on the current theme: dark enough on a light
/// panel and light enough on a dark one.
pub fn message_color(ui: &egui::Ui, kind: MessageKind) -> Color32 {
    let visuals = ui.visuals();
    match kind {
        MessageKind::Error => verdict_color(ui, Some(false)),
        MessageKind::Warning => themed(
            visuals,
            Color32::from_rgb(240, 190, 80),
            Color32::from_rgb(150, 90, 0),
        ),
        MessageKind::Notice => themed(
            visuals,
            Color32::from_rgb(140, 195, 255),
            Color32::from_rgb(0, 85, 160),
        ),
    }
}

/// `dark` on a dark theme, `light` on a light one: a colour that reads on both.
pub fn themed(visuals: &egui::Visuals, dark: Color32, light: Color32) -> Color32 {
    if visuals.dark_mode { dark } else { light }
}

/// Asks for another frame while the window `name` is still changing its rectangle. An egui
/// window settles its size over a few frames, and without input (a touch screen before the
/// first tap) nothing else asks for them: the window would stay half-drawn.
pub fn repaint_until_settled(ctx: &egui::Context, name: &'static str, rect: egui::Rect) {
    let id = egui::Id::NULL.with(("window_rect", name));
    let before = ctx.data(|d| d.get_temp::<egui::Rect>(id));
    ctx.data_mut(|d| d.insert_temp(id, rect));
    if before != Some(rect) {
        ctx.request_repaint();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_typed_number_is_taken_only_when_finite_and_in_range() {
        let range = 1e-6..=1000.0;
        assert_eq!(typed_number(" 0.25 ", &range), Ok(0.25));
        assert_eq!(typed_number("1e2", &range), Ok(100.0));
        assert_eq!(typed_number("1 000", &range), Ok(1000.0));
        assert_eq!(typed_number("−1", &(-5.0..=5.0)), Ok(-1.0));
        assert_eq!(
            typed_number("-1", &range),
            Err("must be between 1e-6 and 1000, got -1".to_owned())
        );
        assert_eq!(
            typed_number("1e400", &range),
            Err("must be a finite number, got inf".to_owned())
        );
        for nan in ["NaN", "inf", "-infinity"] {
            assert!(
                typed_number(nan, &range)
                    .expect_err(nan)
                    .starts_with("must be a finite")
            );
        }
        assert_eq!(
            typed_number("1.3 m", &range),
            Err("`1.3 m` is not a number (write e.g. 0.25 or 1e-3)".to_owned())
        );
        assert!(typed_number("2,5", &range).is_err());
        assert_eq!(
            typed_number("", &range),
            Err("empty; type a number".to_owned())
        );
        // Echoed text is cut and its control characters escaped.
        let long = typed_number(&format!("x\n{}", "9".repeat(100)), &range).expect_err("long");
        assert!(long.len() < 120 && !long.contains('\n'), "{long}");
    }
}
