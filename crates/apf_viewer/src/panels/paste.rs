//! The paste window, where scene JSON can be pasted and loaded (natively the import opens it).

use super::Panel;
use crate::command::{CommandQueue, DocumentCommand, UiCommand};
use crate::context::ViewerContext;

/// The paste window; drawn only while open.
pub struct PasteWindow;

impl Panel for PasteWindow {
    fn title(&self) -> &'static str {
        "Paste scene JSON"
    }

    fn collapsible(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        let Some(text) = ctx.session.paste.as_deref() else {
            return;
        };
        let mut edited = text.to_owned();
        let mut open = true;
        // Below the toolbar, in the middle: egui's first place for a window is its top-left
        // corner, over the toolbar's first buttons.
        let screen = ui.ctx().content_rect();
        let shown = egui::Window::new(self.title())
            .open(&mut open)
            .default_width(420.0_f32.min(screen.width() - 16.0))
            .pivot(egui::Align2::CENTER_TOP)
            .default_pos(screen.center_top() + egui::vec2(0.0, 56.0))
            .show(ui.ctx(), |ui| {
                ui.label(super::widgets::with_code(
                    ui,
                    &[
                        ("Paste a scene file (the schema of ", false),
                        ("apf preset", true),
                        ("), then load it.", false),
                    ],
                    false,
                ));
                egui::ScrollArea::vertical()
                    .max_height(300.0)
                    .show(ui, |ui| {
                        ui.add(
                            egui::TextEdit::multiline(&mut edited)
                                .code_editor()
                                .desired_rows(12)
                                .desired_width(f32::INFINITY),
                        );
                    });
                if ui.button("Load").clicked() {
                    commands.push(DocumentCommand::LoadText(edited.clone()));
                }
            });
        if let Some(shown) = shown {
            super::widgets::repaint_until_settled(ui.ctx(), "paste_window", shown.response.rect);
        }
        if !open {
            commands.push(UiCommand::TogglePaste);
        } else if edited != text {
            commands.push(UiCommand::SetPasteText(edited));
        }
    }
}
