//! The keyboard shortcuts, each beside the command it triggers, in one table that the key
//! handling and the tooltips both read.

use egui::{Key, KeyboardShortcut, Modifiers};

use crate::command::{Command, DocumentCommand, PlaybackCommand, UiCommand, ViewCommand};
use crate::context::ViewerContext;
use crate::document::DocumentEdit;

/// What a shortcut does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Undo the last step.
    Undo,
    /// Redo the last undone step.
    Redo,
    /// Delete the selected element.
    DeleteSelection,
    /// Play or pause the run.
    TogglePlay,
    /// Fit the view to the scene.
    Fit,
    /// Open or close the help window.
    ToggleHelp,
    /// Close the help window, else the paste window, else clear the selection.
    Close,
}

impl Action {
    /// The command it stands for in this frame, if any.
    pub fn command(self, ctx: &ViewerContext<'_>) -> Option<Command> {
        match self {
            Self::Undo => Some(DocumentCommand::Undo.into()),
            Self::Redo => Some(DocumentCommand::Redo.into()),
            Self::DeleteSelection => ctx.session.selection.map(|selection| {
                DocumentCommand::edit(DocumentEdit::Remove(selection.element())).into()
            }),
            Self::TogglePlay => Some(PlaybackCommand::TogglePlay.into()),
            Self::Fit => Some(ViewCommand::Fit.into()),
            Self::ToggleHelp => Some(UiCommand::ToggleHelp.into()),
            Self::Close => {
                if ctx.session.help_open {
                    Some(UiCommand::CloseHelp.into())
                } else if ctx.session.paste.is_some() {
                    Some(UiCommand::TogglePaste.into())
                } else {
                    ctx.session
                        .selection
                        .map(|_| ViewCommand::Select(None).into())
                }
            }
        }
    }
}

/// The keys of an action; the first is the one shown in tooltips.
#[derive(Clone, Copy, Debug)]
pub struct Shortcut {
    /// The key combinations.
    pub keys: &'static [KeyboardShortcut],
    /// What they do.
    pub action: Action,
    /// What they do, in words, for the help window.
    pub description: &'static str,
}

/// Redo: Ctrl+Shift+Z or Ctrl+Y (⌘ on a Mac).
pub const REDO: Shortcut = Shortcut {
    keys: &[
        KeyboardShortcut::new(Modifiers::COMMAND.plus(Modifiers::SHIFT), Key::Z),
        KeyboardShortcut::new(Modifiers::COMMAND, Key::Y),
    ],
    action: Action::Redo,
    description: "Redo",
};
/// Undo: Ctrl+Z.
pub const UNDO: Shortcut = Shortcut {
    keys: &[KeyboardShortcut::new(Modifiers::COMMAND, Key::Z)],
    action: Action::Undo,
    description: "Undo",
};
/// Delete the selection: Delete or Backspace.
pub const DELETE: Shortcut = Shortcut {
    keys: &[
        KeyboardShortcut::new(Modifiers::NONE, Key::Delete),
        KeyboardShortcut::new(Modifiers::NONE, Key::Backspace),
    ],
    action: Action::DeleteSelection,
    description: "Delete the selected obstacle or attractor",
};
/// Play or pause: Space.
pub const PLAY: Shortcut = Shortcut {
    keys: &[KeyboardShortcut::new(Modifiers::NONE, Key::Space)],
    action: Action::TogglePlay,
    description: "Play or pause the robot's run",
};
/// Fit the view: F.
pub const FIT: Shortcut = Shortcut {
    keys: &[KeyboardShortcut::new(Modifiers::NONE, Key::F)],
    action: Action::Fit,
    description: "Fit the view to the scene",
};
/// Help: ? (Shift is not required, so it works on every layout).
pub const HELP: Shortcut = Shortcut {
    keys: &[KeyboardShortcut::new(Modifiers::NONE, Key::Questionmark)],
    action: Action::ToggleHelp,
    description: "Open or close this help",
};

/// Close: Escape.
pub const CLOSE: Shortcut = Shortcut {
    keys: &[KeyboardShortcut::new(Modifiers::NONE, Key::Escape)],
    action: Action::Close,
    description: "Close this help or the paste window, or clear the selection",
};

/// Every shortcut, in the order they are matched (Ctrl+Shift+Z before Ctrl+Z).
pub const SHORTCUTS: [Shortcut; 7] = [REDO, UNDO, DELETE, PLAY, FIT, HELP, CLOSE];

/// The commands of this frame's shortcuts (none while a text field has the keyboard; another
/// focused widget, such as the α slider after a drag, leaves Ctrl+Z and the rest to them).
pub fn commands(egui_ctx: &egui::Context, ctx: &ViewerContext<'_>) -> Vec<Command> {
    if egui_ctx.text_edit_focused() {
        return Vec::new();
    }
    // A focused button takes Space and Enter itself (egui clicks it): no second action then.
    let focused = egui_ctx.memory(|m| m.focused().is_some());
    // An open menu or popup takes Escape itself (it closes).
    let popup_open = egui::Popup::is_any_open(egui_ctx);
    let mut commands = Vec::new();
    for shortcut in SHORTCUTS {
        if focused && shortcut.action == Action::TogglePlay {
            continue;
        }
        if popup_open && shortcut.action == Action::Close {
            continue;
        }
        let pressed =
            egui_ctx.input_mut(|i| shortcut.keys.iter().any(|keys| i.consume_shortcut(keys)));
        if pressed && let Some(command) = shortcut.action.command(ctx) {
            commands.push(command);
        }
    }
    commands
}

/// A tooltip: `text` and the shortcut's first key combination, e.g. "Undo (Ctrl+Z)".
pub fn hint(egui_ctx: &egui::Context, text: &str, shortcut: Shortcut) -> String {
    match shortcut.keys.first() {
        Some(keys) => format!("{text} ({})", key_text(egui_ctx, keys)),
        None => text.to_owned(),
    }
}

/// A key combination as the keyboard shows it: egui's words, with `?` for its "Questionmark".
pub fn key_text(egui_ctx: &egui::Context, keys: &KeyboardShortcut) -> String {
    egui_ctx.format_shortcut(keys).replace("Questionmark", "?")
}
