//! Every character the UI can draw has a glyph in the fonts the viewer installs: the icons come
//! from two small subsets of egui's emoji fonts (`assets/fonts/README.md`), so an icon added to
//! the UI without adding it to a subset would draw as a box. This test finds it first.

use std::collections::BTreeSet;
use std::path::Path;

use egui::{FontFamily, FontId};

/// The non-ASCII characters of the Rust sources under `dir`, outside `//` comment lines: the
/// texts of the viewer and the messages of the core and the figures, which the UI shows.
fn characters_in_sources(dir: &Path, out: &mut BTreeSet<char>) {
    for entry in std::fs::read_dir(dir).expect("a source directory") {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            characters_in_sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).expect("UTF-8 source");
            for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
                out.extend(line.chars().filter(|c| !c.is_ascii()));
            }
        }
    }
}

#[test]
fn every_character_of_the_ui_has_a_glyph() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut characters = BTreeSet::new();
    for krate in ["apf_viewer", "apf_core", "apf_figure"] {
        characters_in_sources(&crates.join(krate).join("src"), &mut characters);
    }
    // The icons themselves must be among them, or the subsets carry glyphs nobody draws.
    for icon in apf_viewer::fonts::NOTO_EMOJI_ICONS
        .chars()
        .chain(apf_viewer::fonts::EMOJI_ICON_FONT_ICONS.chars())
    {
        assert!(
            characters.contains(&icon),
            "{icon} is in a font subset but nowhere in the UI"
        );
    }
    let ctx = egui::Context::default();
    ctx.set_fonts(apf_viewer::fonts::definitions());
    // The fonts apply from the next pass.
    ctx.run_ui(egui::RawInput::default(), |_| {})
        .textures_delta
        .clear();
    let missing: Vec<(char, &str)> = ctx.fonts_mut(|fonts| {
        let mut missing = Vec::new();
        for &c in &characters {
            for (family, name) in [
                (FontFamily::Proportional, "proportional"),
                (FontFamily::Monospace, "monospace"),
            ] {
                if !fonts.has_glyph(&FontId::new(14.0, family), c) {
                    missing.push((c, name));
                }
            }
        }
        missing
    });
    assert!(
        missing.is_empty(),
        "no glyph for {missing:?}: add them to the subsets (assets/fonts/README.md)"
    );
    assert!(
        characters.len() > 50,
        "only {} characters",
        characters.len()
    );
}

/// The paper's notation in widgets' own text: α̃'s tilde over its α (Hack's mark, shaped with
/// its letter), α_a's subscript lowered, in a checkbox, a button and a plain label.
#[test]
fn widgets_draw_the_notation() {
    use apf_viewer::math_text::widget_text;
    let mut harness = egui_kittest::Harness::builder()
        .with_size(egui::vec2(200.0, 90.0))
        .with_pixels_per_point(3.0)
        .wgpu()
        .build_ui(|ui| {
            let font = egui::TextStyle::Body.resolve(ui.style());
            let mut ticked = true;
            ui.checkbox(&mut ticked, widget_text("Obstacles and R_o*", &font));
            let _ = ui.button(widget_text("α/α̃ held, x̃' = 0.7", &font));
            ui.label(widget_text("α_a[0] / α̃ against U_t", &font));
        });
    apf_viewer::fonts::install(&harness.ctx);
    harness.run_steps(3);
    harness.snapshot("widget_notation");
}

/// The plots' legends are in the monospace font (egui_plot takes plain strings), where the
/// combining tilde of α̃ and x̃' is drawn over its letter; in the body font the letter is
/// Ubuntu-Light's and the mark is not drawn at all.
#[test]
fn the_monospace_font_sets_the_tilde_over_its_letter() {
    let ctx = egui::Context::default();
    ctx.set_fonts(apf_viewer::fonts::definitions());
    ctx.run_ui(egui::RawInput::default(), |_| {})
        .textures_delta
        .clear();
    // Whether the second glyph (the mark) has ink, centred within a point over the first's.
    let mark_over_letter = |text: &str, family: FontFamily| {
        let galley = ctx.fonts_mut(|fonts| {
            fonts.layout_no_wrap(
                text.to_owned(),
                FontId::new(14.0, family),
                egui::Color32::WHITE,
            )
        });
        let glyphs = &galley.rows[0].glyphs;
        let centre =
            |g: &egui::epaint::text::Glyph| g.pos.x + g.uv_rect.offset.x + 0.5 * g.uv_rect.size.x;
        glyphs[1].uv_rect.size.x > 0.0 && (centre(&glyphs[1]) - centre(&glyphs[0])).abs() < 1.0
    };
    for marked in ["α\u{303} (20)", "x\u{303}'"] {
        assert!(mark_over_letter(marked, FontFamily::Monospace), "{marked}");
    }
    assert!(!mark_over_letter("α\u{303}", FontFamily::Proportional));
}
