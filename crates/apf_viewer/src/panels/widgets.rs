//! Small widgets and text helpers the panels share.

use egui::Color32;
use std::ops::RangeInclusive;

/// Text from the core in the paper's notation, made drawable: egui does not compose combining
/// marks, so the combining tilde of α̃ becomes the spacing tilde (α˜).
pub fn notation(text: &str) -> String {
    text.replace('\u{303}', "\u{2dc}")
}

/// A labelled number with its tooltip; the value can be dragged or typed exactly. Returns the
/// new value and the widget's response when the user changed it.
pub fn number(
    ui: &mut egui::Ui,
    label: &str,
    tooltip: &str,
    value: f64,
    speed: f64,
    range: RangeInclusive<f64>,
) -> Option<(f64, egui::Response)> {
    let mut edited = value;
    let response = ui
        .horizontal(|ui| {
            let name = ui
                .add(crate::math_text::MathLabel::new(label))
                .on_hover_text(tooltip);
            ui.add(
                egui::DragValue::new(&mut edited)
                    .speed(speed)
                    .range(range)
                    .max_decimals(6),
            )
            .labelled_by(name.id)
            .on_hover_text(tooltip)
        })
        .inner;
    response.changed().then_some((edited, response))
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
