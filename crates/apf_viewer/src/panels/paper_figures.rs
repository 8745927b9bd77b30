//! "Figures of the paper": every figure of the paper that is made of data, as `apf figure list`
//! gives them, one click each to download it (the same bytes as `apf figure ID --out FILE`) or
//! to open the preset it is drawn from.

use apf_figure::paper::FIGURES;

use super::Panel;
use crate::command::{CommandQueue, DocumentCommand, IoCommand};
use crate::context::ViewerContext;
use crate::export::FigureFormat;
use crate::math_text::MathLabel;

/// The figures section.
pub struct PaperFiguresPanel;

impl Panel for PaperFiguresPanel {
    fn title(&self) -> &'static str {
        "Figures of the paper"
    }

    fn default_open(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, _ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        ui.weak("Each regenerated from a preset, as `apf figure ID` does.");
        for figure in FIGURES {
            let about = if figure.change.is_empty() {
                format!("{}\n\nThe paper: {}", figure.title, figure.paper_caption)
            } else {
                format!(
                    "{}\n\nThe paper: {}\n\nHere: {}",
                    figure.title, figure.paper_caption, figure.change
                )
            };
            ui.add_space(2.0);
            ui.horizontal(|ui| {
                ui.strong(format!("Figure {}", figure.id))
                    .on_hover_text(about.clone());
                for format in [FigureFormat::Svg, FigureFormat::Png] {
                    let name = format.extension().to_uppercase();
                    if ui
                        .small_button(format!("⬇ {name}"))
                        .on_hover_text(format!("Download figure {} as {name}", figure.id))
                        .clicked()
                    {
                        commands.push(IoCommand::ExportPaperFigure(figure.id, format));
                    }
                }
                if ui
                    .small_button("Scene")
                    .on_hover_text(format!("Open the preset {}", figure.preset))
                    .clicked()
                    && let Some(scene) =
                        apf_core::presets::preset(figure.preset).and_then(|p| p.scene().ok())
                {
                    commands.push(DocumentCommand::Load(Box::new(scene)));
                }
            });
            // What it shows, in view: a touch screen has no hover.
            ui.add(MathLabel::new(figure.title).color(ui.visuals().weak_text_color()))
                .on_hover_text(about);
        }
    }
}
