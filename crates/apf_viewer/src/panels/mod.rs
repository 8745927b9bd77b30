//! The panels around the canvas. Every panel has the same shape, [`Panel`]: it reads the
//! frame's [`ViewerContext`] and pushes commands; none changes any state itself. The toolbar
//! and the status bar frame the canvas; the side panel holds the sections, in order.

pub mod alpha;
pub mod alpha_slider;
mod help;
mod lesson;
mod paper_figures;
mod parameters;
mod paste;
mod plots;
pub use plots::TITLE as PLOTS_TITLE;
mod presets;
mod scene_io;
mod simulation;
mod status_bar;
mod sweep;
mod table1;
mod toolbar;
pub mod widgets;

pub use help::HelpWindow;
pub use paste::PasteWindow;
pub use status_bar::StatusBar;
pub use toolbar::Toolbar;

use crate::command::{CommandQueue, UiCommand};
use crate::context::ViewerContext;

/// A part of the UI: it draws from the context and asks for changes with commands.
pub trait Panel {
    /// The title of its section header.
    fn title(&self) -> &'static str;

    /// Whether its section starts open.
    fn default_open(&self) -> bool {
        true
    }

    /// Whether it sits in a collapsible section (else it is always shown, with a heading).
    fn collapsible(&self) -> bool {
        true
    }

    /// The name its header is recorded under for the browser test (see [`crate::anchors`]).
    fn header_anchor(&self) -> Option<&'static str> {
        None
    }

    /// Whether its section is open, when a setting of its own decides (the lesson); `None`
    /// leaves it to [`crate::settings::Settings::section_open`], which remembers the clicks on
    /// its header.
    fn open(&self, _ctx: &ViewerContext<'_>) -> Option<bool> {
        None
    }

    /// What a click on its header asks for, when [`Panel::open`] decides.
    fn header_clicked(&self, _ctx: &ViewerContext<'_>, _commands: &mut CommandQueue) {}

    /// Draws it.
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue);
}

/// The side panel: every section, in order.
pub struct SidePanel {
    sections: Vec<Box<dyn Panel>>,
}

impl Default for SidePanel {
    fn default() -> Self {
        Self {
            sections: vec![
                Box::new(alpha::AlphaSection),
                Box::new(lesson::LessonPanel),
                Box::new(plots::PlotsPanel),
                Box::new(sweep::SweepPanel),
                Box::new(presets::PresetsPanel),
                Box::new(paper_figures::PaperFiguresPanel),
                Box::new(simulation::SimulationPanel),
                Box::new(table1::Table1Panel),
                Box::new(parameters::ParametersPanel),
                Box::new(scene_io::SceneIoPanel),
            ],
        }
    }
}

impl Panel for SidePanel {
    fn title(&self) -> &'static str {
        "Side panel"
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &ViewerContext<'_>, commands: &mut CommandQueue) {
        // The scroll bar floats over the content; a margin on its side keeps the text that
        // fills a line (Figure 3's caption) from running under it.
        let margin = egui::Margin {
            right: 8,
            ..egui::Margin::ZERO
        };
        egui::ScrollArea::vertical()
            .content_margin(margin)
            .show(ui, |ui| {
                for section in &mut self.sections {
                    if !section.collapsible() {
                        ui.heading(section.title());
                        section.ui(ui, ctx, commands);
                        ui.separator();
                        continue;
                    }
                    let title = section.title();
                    let decided = section.open(ctx);
                    let open = decided.unwrap_or_else(|| {
                        ctx.settings.section_open(title, section.default_open())
                    });
                    let shown = egui::CollapsingHeader::new(title)
                        .open(Some(open))
                        .show(ui, |ui| section.ui(ui, ctx, commands));
                    if let Some(name) = section.header_anchor() {
                        crate::anchors::record(ui, name, &shown.header_response);
                    }
                    if shown.header_response.clicked() {
                        if decided.is_some() {
                            section.header_clicked(ctx, commands);
                        } else {
                            commands.push(UiCommand::SideSection { title, open: !open });
                        }
                    }
                }
            });
    }
}
