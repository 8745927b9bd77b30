//! The fonts of the UI: egui's default fonts (Ubuntu-Light, Hack and egui's few icons), with Hack
//! after Ubuntu-Light in the proportional family, and the icons the UI draws from two subsets of
//! egui's emoji fonts (`assets/fonts/README.md`): 7 kB instead of the 0.74 MB of the whole
//! fonts, which the browser would otherwise download.

use std::sync::Arc;

use egui::{FontData, FontDefinitions, FontFamily, FontTweak};

/// The glyphs the UI draws that neither Ubuntu-Light nor Hack has, from Noto Emoji (OFL,
/// `assets/fonts/LICENSE-NotoEmoji.txt`).
pub const NOTO_EMOJI_ICONS: &str = "ℹ⚠✔✖📋📏🔗";

/// The glyphs the UI draws that neither Ubuntu-Light, Hack nor Noto Emoji has, from
/// emoji-icon-font (MIT, `assets/fonts/LICENSE-emoji-icon-font.txt`).
pub const EMOJI_ICON_FONT_ICONS: &str = "⏭⏮⏸☐☰⛶⟲⟳🗑⌘";

/// The subset of Noto Emoji with [`NOTO_EMOJI_ICONS`].
const NOTO_EMOJI_SUBSET: &[u8] =
    include_bytes!("../../../assets/fonts/NotoEmoji-Regular-subset.ttf");

/// The subset of emoji-icon-font with [`EMOJI_ICON_FONT_ICONS`].
const EMOJI_ICON_SUBSET: &[u8] = include_bytes!("../../../assets/fonts/emoji-icon-font-subset.ttf");

/// The fonts of the UI; see the module's documentation.
pub fn definitions() -> FontDefinitions {
    let mut fonts = FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&FontFamily::Proportional) {
        // Hack has the glyphs of the paper's notation that Ubuntu-Light lacks (∇, ‖, the
        // combining tilde of α̃).
        family.insert(1.min(family.len()), "Hack".to_owned());
    }
    // The same scales as egui gives the whole fonts, so the icons look as they did.
    for (name, bytes, scale) in [
        ("NotoEmoji-Regular-subset", NOTO_EMOJI_SUBSET, 0.81),
        ("emoji-icon-font-subset", EMOJI_ICON_SUBSET, 0.90),
    ] {
        let tweak = FontTweak {
            scale,
            ..FontTweak::default()
        };
        fonts.font_data.insert(
            name.to_owned(),
            Arc::new(FontData::from_static(bytes).tweak(tweak)),
        );
        for family in fonts.families.values_mut() {
            family.push(name.to_owned());
        }
    }
    fonts
}

/// Installs [`definitions`] in `ctx`; they apply from the next pass.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}
