//! Named widget rectangles, recorded as the panels draw, so that the browser test can click the
//! real widgets (egui draws into one canvas, so the page has no DOM element to find). Recording
//! costs a map insert per named widget per frame; nothing else reads them.

/// The names in use, so the test hook can list them.
pub const NAMES: [&str; 14] = [
    "bifurcation_plot",
    "help_button",
    "help_close",
    "legend_button",
    "reset_scene",
    "share_link",
    "lesson_header",
    "lesson_next",
    "play",
    "sheet_toggle",
    "export_svg",
    "export_png",
    "sweep_header",
    "sweep_figure_12a",
];

fn id(name: &str) -> egui::Id {
    egui::Id::NULL.with(("apf_anchor", name))
}

/// Records where `response`'s widget was drawn this frame, under `name`, with the clip rect it
/// was visible in (a widget scrolled out of view has no visible part).
pub fn record(ui: &egui::Ui, name: &'static str, response: &egui::Response) {
    let visible = response.rect.intersect(ui.clip_rect());
    let rect = if visible.is_positive() {
        Some(response.rect)
    } else {
        None
    };
    ui.ctx()
        .data_mut(|d| d.insert_temp(id(name), (response.rect, rect)));
}

/// Where the widget `name` was last drawn, in egui points, and whether it is in view: `None` if
/// it was never drawn.
pub fn get(ctx: &egui::Context, name: &str) -> Option<(egui::Rect, bool)> {
    ctx.data(|d| d.get_temp::<(egui::Rect, Option<egui::Rect>)>(id(name)))
        .map(|(rect, visible)| (rect, visible.is_some()))
}
