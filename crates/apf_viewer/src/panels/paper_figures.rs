//! "Figures of the paper": every figure of the paper that is made of data, as `apf figure list`
//! gives them, one click each to download it (the bytes of `apf figure ID --out FILE`; in the
//! browser a PNG is that SVG rasterised by the browser's canvas) or to open the preset it is
//! drawn from, in the view it is drawn in.

use apf_figure::paper::{FIGURES, FigureKind};

use super::Panel;
use crate::command::{
    CommandQueue, DocumentCommand, IoCommand, JobCommand, UiCommand, ViewCommand,
};
use crate::context::ViewerContext;
use crate::export::FigureFormat;
use crate::math_text::{MathLabel, body_text};
use crate::settings::ViewMode;
use crate::sweep::SweepSettings;

/// The figures section.
pub struct PaperFiguresPanel;

impl Panel for PaperFiguresPanel {
    fn title(&self) -> &'static str {
        "Figures of the paper"
    }

    fn default_open(&self) -> bool {
        false
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        ui.label(super::widgets::with_code(
            ui,
            &[
                ("Each regenerated from a preset, as ", false),
                ("apf figure ID", true),
                (" does.", false),
            ],
            true,
        ));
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
                    .on_hover_text(body_text(ui, &about));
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
                // In the view the figure is drawn in: a surface in 3D, a scene figure in 2D (the
                // split view shows both and stays); a line plot's curves are in the Plots.
                let mode = match (figure.kind, ctx.settings.view_mode) {
                    (FigureKind::Surface, ViewMode::Plane) => Some(ViewMode::Surface),
                    (FigureKind::Scene, ViewMode::Surface) => Some(ViewMode::Plane),
                    _ => None,
                };
                let hint = match mode {
                    Some(ViewMode::Surface) => " in the 3D view",
                    Some(_) => " in the 2D view",
                    None => "",
                };
                let family = figure.sweep.map(|sweep| {
                    let range = apf_core::sweep::parameter_range_label(
                        sweep.path,
                        sweep.from,
                        sweep.to,
                        sweep.count,
                    );
                    format!(", with its runs: the sweep of {range}")
                });
                let family = family.unwrap_or_default();
                if ui
                    .small_button("Scene")
                    .on_hover_text(body_text(
                        ui,
                        &format!("Open the preset {}{hint}{family}", figure.preset),
                    ))
                    .clicked()
                    && let Some(scene) =
                        apf_core::presets::preset(figure.preset).and_then(|p| p.scene().ok())
                {
                    commands.push(DocumentCommand::Load(Box::new(scene)));
                    if let Some(mode) = mode {
                        commands.push(ViewCommand::SetViewMode(mode));
                    }
                    // A figure of one run leaves no family of the figure before behind.
                    commands.push(match figure.sweep {
                        Some(sweep) => JobCommand::StartSweep(SweepSettings::from(sweep)),
                        None => JobCommand::ClearSweep,
                    });
                    // What was opened, also where a touch screen shows it (it has no hover).
                    commands.push(UiCommand::ShowNotice(format!(
                        "The scene of Figure {}: the preset {}{hint}{family}.",
                        figure.id, figure.preset
                    )));
                }
            });
            // What it shows, in view: a touch screen has no hover.
            ui.add(MathLabel::new(figure.title).color(ui.visuals().weak_text_color()))
                .on_hover_text(body_text(ui, &about));
        }
    }
}
