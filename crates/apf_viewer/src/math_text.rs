//! A small math-text layout on egui's `LayoutJob`, for the paper's notation in the lesson, the
//! parameter labels and Table 1: subscripts (`α_a`, `U_da`, `x_{s}`), superscripts (`e^{…}`,
//! `R_o*`), slashed fractions (`\frac{a}{b}`: a raised numerator, a fraction slash and a lowered
//! denominator) and accents over a letter (the combining tilde of `α̃` and `x̃'`, a bar, a hat),
//! which egui does not compose: the accent is drawn over the laid-out glyph.
//!
//! An underscore is a subscript only before one or two letters or digits that end there, or
//! before `min` or `max` (`x_min`), so identifiers such as `alpha_ratio` stay as they are.

use egui::text::{CCursor, LayoutJob, TextFormat};
use egui::{Align, Color32, FontId, Galley, Pos2, Response, Sense, Stroke, Ui, Widget};
use std::sync::Arc;

/// How high a piece of text sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// On the baseline.
    Normal,
    /// Lowered and smaller.
    Sub,
    /// Raised and smaller.
    Sup,
}

/// A mark drawn over one character.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Accent {
    /// ˜ (U+0303).
    Tilde,
    /// ¯ (U+0304).
    Bar,
    /// ˆ (U+0302).
    Hat,
}

impl Accent {
    fn of_combining(c: char) -> Option<Self> {
        match c {
            '\u{303}' => Some(Self::Tilde),
            '\u{304}' => Some(Self::Bar),
            '\u{302}' => Some(Self::Hat),
            _ => None,
        }
    }
}

/// The parsed text: runs of plain characters at a level, and the accents by character index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MathText {
    /// The runs, in order.
    pub runs: Vec<(String, Level)>,
    /// The accents: (index of the accented character in the concatenated runs, accent).
    pub accents: Vec<(usize, Accent)>,
}

impl MathText {
    /// Parses `text` (see the module documentation for the notation).
    pub fn parse(text: &str) -> Self {
        let mut out = Self::default();
        let chars: Vec<char> = text.chars().collect();
        out.parse_into(&chars, Level::Normal);
        out
    }

    /// The characters so far.
    fn len(&self) -> usize {
        self.runs.iter().map(|(text, _)| text.chars().count()).sum()
    }

    fn push(&mut self, c: char, level: Level) {
        if let Some(accent) = Accent::of_combining(c) {
            if let Some(index) = self.len().checked_sub(1) {
                self.accents.push((index, accent));
            }
            return;
        }
        match self.runs.last_mut() {
            Some((text, last)) if *last == level => text.push(c),
            _ => self.runs.push((c.to_string(), level)),
        }
    }

    fn parse_into(&mut self, chars: &[char], level: Level) {
        let inner = |l: Level| if level == Level::Normal { l } else { level };
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            if c == '\\'
                && let Some((num, den, end)) = fraction(chars, i)
            {
                self.parse_into(num, inner(Level::Sup));
                self.push('\u{2044}', level);
                self.parse_into(den, inner(Level::Sub));
                i = end;
                continue;
            }
            if (c == '_' || c == '^') && i > 0 {
                let script = if c == '_' { Level::Sub } else { Level::Sup };
                if let Some((group, end)) = script_group(chars, i + 1, c == '_') {
                    self.parse_into(group, inner(script));
                    i = end;
                    // R_o* is R with o below and * above.
                    if script == Level::Sub && chars.get(i) == Some(&'*') {
                        self.push('*', inner(Level::Sup));
                        i += 1;
                    }
                    continue;
                }
            }
            self.push(c, level);
            i += 1;
        }
    }

    /// The layout job of the runs in `font` and `color`, scripts at 72 % of its size.
    pub fn layout_job(&self, font: &FontId, color: Color32, wrap_width: f32) -> LayoutJob {
        let mut job = LayoutJob::default();
        job.wrap.max_width = wrap_width;
        for (text, level) in &self.runs {
            let (size, valign) = match level {
                Level::Normal => (font.size, Align::BOTTOM),
                Level::Sub => (font.size * 0.72, Align::BOTTOM),
                Level::Sup => (font.size * 0.72, Align::TOP),
            };
            job.append(
                text,
                0.0,
                TextFormat {
                    font_id: FontId::new(size, font.family.clone()),
                    color,
                    valign,
                    ..TextFormat::default()
                },
            );
        }
        job
    }
}

impl Accent {
    /// The combining mark that writes it.
    fn combining(self) -> char {
        match self {
            Self::Tilde => '\u{303}',
            Self::Bar => '\u{304}',
            Self::Hat => '\u{302}',
        }
    }
}

/// `text` as a widget's own text (a checkbox's, a button's, a menu item's, a plot's axis), where
/// [`MathLabel`]'s painted accents cannot go: the scripts as [`MathText::layout_job`] sets them,
/// and each accented letter written with its combining mark in the monospace font (Hack), which
/// has both and sets the mark over the letter. egui shapes a mark only with a letter of the same
/// font, and the body font (Ubuntu-Light) has no marks. In the widget's own colour and `font`.
///
/// The `_` or `^` before a script stays in the text, drawn transparent at a point's size, so
/// that the widget's accessible name (what a screen reader says, what the UI tests look for)
/// and a copy of the text are the notation as written, `α_a` rather than the `αa` drawn.
pub fn widget_text(text: &str, font: &FontId) -> egui::WidgetText {
    job(text, font, Color32::PLACEHOLDER).into()
}

/// [`widget_text`] in `ui`'s body font: a tooltip's or a label's text.
pub fn body_text(ui: &Ui, text: &str) -> egui::WidgetText {
    widget_text(text, &egui::TextStyle::Body.resolve(ui.style()))
}

/// [`widget_text`]'s layout in `color`, for text painted on the canvas (its legend): one
/// galley, without [`MathLabel`]'s accents painted apart.
pub fn job(text: &str, font: &FontId, color: Color32) -> LayoutJob {
    let math = MathText::parse(text);
    let mut job = LayoutJob::default();
    let mut index = 0;
    let mut previous = Level::Normal;
    for (run, level) in &math.runs {
        let marker = match (previous, level) {
            (Level::Normal, Level::Sub) => Some("_"),
            (Level::Normal, Level::Sup) => Some("^"),
            _ => None,
        };
        previous = *level;
        if let Some(marker) = marker {
            job.append(
                marker,
                0.0,
                TextFormat {
                    font_id: FontId::new(1.0, font.family.clone()),
                    color: Color32::TRANSPARENT,
                    ..TextFormat::default()
                },
            );
        }
        let (size, valign) = match level {
            Level::Normal => (font.size, Align::BOTTOM),
            Level::Sub => (font.size * 0.72, Align::BOTTOM),
            Level::Sup => (font.size * 0.72, Align::TOP),
        };
        let format = |family: egui::FontFamily| TextFormat {
            font_id: FontId::new(size, family),
            color,
            valign,
            ..TextFormat::default()
        };
        let mut plain = String::new();
        for c in run.chars() {
            let accent = math.accents.iter().find(|(at, _)| *at == index);
            if let Some(&(_, accent)) = accent {
                job.append(
                    &std::mem::take(&mut plain),
                    0.0,
                    format(font.family.clone()),
                );
                job.append(
                    &format!("{c}{}", accent.combining()),
                    0.0,
                    format(egui::FontFamily::Monospace),
                );
            } else {
                plain.push(c);
            }
            index += 1;
        }
        job.append(&plain, 0.0, format(font.family.clone()));
    }
    job.sections
        .retain(|section| !section.byte_range.is_empty());
    job
}

/// `\frac{num}{den}` starting at `start`: the two groups and the index after them.
fn fraction(chars: &[char], start: usize) -> Option<(&[char], &[char], usize)> {
    let name: String = chars.get(start + 1..start + 5)?.iter().collect();
    if name != "frac" {
        return None;
    }
    let (num, after) = braced(chars, start + 5)?;
    let (den, end) = braced(chars, after)?;
    Some((num, den, end))
}

/// A `{…}` group at `start`: its content and the index after the closing brace.
fn braced(chars: &[char], start: usize) -> Option<(&[char], usize)> {
    if chars.get(start) != Some(&'{') {
        return None;
    }
    let mut depth = 0;
    for (offset, &c) in chars[start..].iter().enumerate() {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some((&chars[start + 1..start + offset], start + offset + 1));
                }
            }
            _ => {}
        }
    }
    None
}

/// The group of a sub- or superscript at `start`: `{…}`, or (a subscript) one or two letters or
/// digits that end there, or (a superscript) one character; with the index after it.
fn script_group(chars: &[char], start: usize, subscript: bool) -> Option<(&[char], usize)> {
    if let Some(group) = braced(chars, start) {
        return Some(group);
    }
    let is_word = |c: &char| c.is_alphanumeric() || Accent::of_combining(*c).is_some();
    if subscript {
        let run = chars[start..].iter().take_while(|c| is_word(c)).count();
        let letters = chars[start..start + run]
            .iter()
            .filter(|c| Accent::of_combining(**c).is_none())
            .count();
        let word: String = chars[start..start + run].iter().collect();
        ((1..=2).contains(&letters) || matches!(word.as_str(), "min" | "max"))
            .then(|| (&chars[start..start + run], start + run))
    } else {
        let first = chars.get(start).filter(|c| !c.is_whitespace())?;
        let mut end = start + 1;
        while chars
            .get(end)
            .is_some_and(|c| Accent::of_combining(*c).is_some())
        {
            end += 1;
        }
        let _ = first;
        Some((&chars[start..end], end))
    }
}

/// A label of math text: a widget with the body font (or `font`), wrapping to the available
/// width, with its accents drawn over their letters.
pub struct MathLabel {
    source: String,
    text: MathText,
    font: Option<FontId>,
    color: Option<Color32>,
    strong: bool,
    wrap_width: Option<f32>,
}

impl MathLabel {
    /// The label of `text`.
    pub fn new(text: &str) -> Self {
        Self {
            source: text.to_owned(),
            text: MathText::parse(text),
            font: None,
            color: None,
            strong: false,
            wrap_width: None,
        }
    }

    /// Wrapped at `width` points, whatever the width available (a column of a grid that
    /// scrolls sideways has no width of its own to wrap at); `f32::INFINITY` keeps it on one
    /// line, for a number that must not break.
    pub fn wrap_at(mut self, width: f32) -> Self {
        self.wrap_width = Some(width);
        self
    }

    /// In the strong text colour (a heading), unless a colour is given.
    pub fn strong(mut self) -> Self {
        self.strong = true;
        self
    }

    /// In the monospace font of the body size.
    pub fn monospace(self) -> Self {
        self.font(FontId::monospace(14.0))
    }

    /// In `font` instead of the body font.
    pub fn font(mut self, font: FontId) -> Self {
        self.font = Some(font);
        self
    }

    /// In `color` instead of the text colour.
    pub fn color(mut self, color: Color32) -> Self {
        self.color = Some(color);
        self
    }
}

impl Widget for MathLabel {
    fn ui(self, ui: &mut Ui) -> Response {
        let font = self
            .font
            .unwrap_or_else(|| egui::TextStyle::Body.resolve(ui.style()));
        let color = self.color.unwrap_or_else(|| {
            if self.strong {
                ui.visuals().strong_text_color()
            } else {
                ui.visuals().text_color()
            }
        });
        let wrap_width = self
            .wrap_width
            .unwrap_or_else(|| ui.available_width().max(40.0));
        let job = self.text.layout_job(&font, color, wrap_width);
        let galley = ui.fonts_mut(|f| f.layout_job(job));
        let (rect, response) = ui.allocate_exact_size(galley.size(), Sense::hover());
        // Screen readers (and the UI tests) get the text as written, accents included.
        response.widget_info(|| {
            egui::WidgetInfo::labeled(egui::Role::Label, true, self.source.clone())
        });
        if ui.is_rect_visible(rect) {
            for &(index, accent) in &self.text.accents {
                paint_accent(
                    ui.painter(),
                    &galley,
                    rect.min,
                    index,
                    accent,
                    font.size,
                    color,
                );
            }
            ui.painter().galley(rect.min, galley, color);
        }
        response
    }
}

/// Paints `text` as math text anchored at `pos` by `align`, as [`egui::Painter::text`] paints
/// plain text (for labels drawn over a widget, such as the α slider's α̃ mark).
pub fn paint(
    painter: &egui::Painter,
    pos: Pos2,
    align: egui::Align2,
    text: &str,
    font: FontId,
    color: Color32,
) {
    let math = MathText::parse(text);
    let job = math.layout_job(&font, color, f32::INFINITY);
    let galley = painter.layout_job(job);
    let origin = align.anchor_size(pos, galley.size()).min;
    for &(index, accent) in &math.accents {
        paint_accent(painter, &galley, origin, index, accent, font.size, color);
    }
    painter.galley(origin, galley, color);
}

/// The size of `text` as [`paint`] lays it out on one line in `font`.
pub fn size(painter: &egui::Painter, text: &str, font: FontId) -> egui::Vec2 {
    let job = MathText::parse(text).layout_job(&font, Color32::WHITE, f32::INFINITY);
    painter.layout_job(job).size()
}

/// Where an accent goes over character `index` of `galley`, laid out at `origin`: its centre x,
/// its height y and its width.
fn accent_place(galley: &Galley, origin: Pos2, index: usize, size: f32) -> (f32, f32, f32) {
    // The letter starts the next row when the text wraps right before it: a cursor at a row's
    // border would otherwise sit at the end of the row above (the accent was left there).
    let left = galley.pos_from_cursor(CCursor {
        prefer_next_row: true,
        ..CCursor::new(index)
    });
    let right = galley.pos_from_cursor(CCursor::new(index + 1));
    let right_x = if (right.min.y - left.min.y).abs() < 1.0 {
        right.min.x
    } else {
        left.min.x + 0.5 * size
    };
    let (x0, x1) = (origin.x + left.min.x, origin.x + right_x);
    // Just above a lowercase letter: a row's top is its ascent line.
    let y = origin.y + left.min.y + 0.27 * size;
    (0.5 * (x0 + x1), y, (x1 - x0).max(0.3 * size))
}

/// Draws `accent` over character `index` of `galley`, laid out at `origin`.
fn paint_accent(
    painter: &egui::Painter,
    galley: &Arc<Galley>,
    origin: Pos2,
    index: usize,
    accent: Accent,
    size: f32,
    color: Color32,
) {
    let (centre_x, y, width) = accent_place(galley, origin, index, size);
    let half = 0.36 * width;
    let stroke = Stroke::new((size / 14.0).max(1.0), color);
    match accent {
        Accent::Tilde => {
            let amplitude = 0.07 * size;
            let points: Vec<Pos2> = (0..=12)
                .map(|k| {
                    let u = k as f32 / 12.0;
                    Pos2::new(
                        centre_x - half + 2.0 * half * u,
                        y - amplitude * (std::f32::consts::TAU * u).sin(),
                    )
                })
                .collect();
            painter.add(egui::Shape::line(points, stroke));
        }
        Accent::Bar => {
            painter.line_segment(
                [Pos2::new(centre_x - half, y), Pos2::new(centre_x + half, y)],
                stroke,
            );
        }
        Accent::Hat => {
            let h = 0.1 * size;
            painter.add(egui::Shape::line(
                vec![
                    Pos2::new(centre_x - half, y + h),
                    Pos2::new(centre_x, y - h),
                    Pos2::new(centre_x + half, y + h),
                ],
                stroke,
            ));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn runs(text: &str) -> Vec<(String, Level)> {
        MathText::parse(text).runs
    }

    fn run(text: &str, level: Level) -> (String, Level) {
        (text.to_owned(), level)
    }

    #[test]
    fn subscripts_of_one_or_two_letters_and_braces() {
        assert_eq!(
            runs("α_a"),
            vec![run("α", Level::Normal), run("a", Level::Sub)]
        );
        assert_eq!(
            runs("U_da (10)"),
            vec![
                run("U", Level::Normal),
                run("da", Level::Sub),
                run(" (10)", Level::Normal)
            ]
        );
        assert_eq!(
            runs("x_{start}"),
            vec![run("x", Level::Normal), run("start", Level::Sub)]
        );
        assert_eq!(
            runs("|x_min − x_d|"),
            vec![
                run("|x", Level::Normal),
                run("min", Level::Sub),
                run(" − x", Level::Normal),
                run("d", Level::Sub),
                run("|", Level::Normal)
            ]
        );
        // An identifier stays as it is.
        assert_eq!(runs("alpha_ratio"), vec![run("alpha_ratio", Level::Normal)]);
        assert_eq!(runs("x_mine"), vec![run("x_mine", Level::Normal)]);
        assert_eq!(runs("_a"), vec![run("_a", Level::Normal)]);
    }

    #[test]
    fn superscripts_stars_and_fractions() {
        assert_eq!(
            runs("R_o*[0]"),
            vec![
                run("R", Level::Normal),
                run("o", Level::Sub),
                run("*", Level::Sup),
                run("[0]", Level::Normal)
            ]
        );
        assert_eq!(
            runs("e^{−γ_a x}"),
            vec![run("e", Level::Normal), run("−γa x", Level::Sup)],
            "a subscript inside a superscript stays raised"
        );
        assert_eq!(
            runs(r"\frac{27}{4γ_a}"),
            vec![
                run("27", Level::Sup),
                run("\u{2044}", Level::Normal),
                run("4γa", Level::Sub)
            ]
        );
    }

    #[test]
    fn an_accent_follows_its_letter_to_the_next_row() {
        // "x̃'" wrapped onto the second row: its tilde is over the x there, not at the end of
        // the row above (seen in Table 1's step 8 with two attractors).
        let ctx = egui::Context::default();
        ctx.run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
        let font = FontId::proportional(14.0);
        let math = MathText::parse("aaaa bbbb x̃'[1] = 1.6");
        let one_row = math.layout_job(&font, Color32::WHITE, f32::INFINITY);
        let width = ctx.fonts_mut(|f| f.layout_job(one_row)).size().x;
        let job = math.layout_job(&font, Color32::WHITE, 0.6 * width);
        let galley = ctx.fonts_mut(|f| f.layout_job(job));
        assert!(galley.rows.len() >= 2, "wrapped");
        let (index, _) = math.accents[0];
        let (x, y, _) = accent_place(&galley, Pos2::ZERO, index, 14.0);
        let second_row = galley.rows[1].rect();
        assert!(
            y > second_row.top() && y < second_row.bottom(),
            "{y} in {second_row:?}"
        );
        assert!(
            x < 0.5 * galley.size().x,
            "over the x at the row's start: {x}"
        );
    }

    #[test]
    fn accents_are_taken_off_the_text_and_placed_by_index() {
        let text = MathText::parse("x̃' and α̃_a");
        let plain: String = text.runs.iter().map(|(t, _)| t.as_str()).collect();
        assert_eq!(plain, "x' and αa");
        assert_eq!(text.accents, vec![(0, Accent::Tilde), (7, Accent::Tilde)]);
        assert!(!plain.contains('\u{303}'));
    }

    #[test]
    fn the_layout_has_a_section_per_run_with_smaller_scripts() {
        let font = FontId::proportional(14.0);
        let job = MathText::parse("α_a^2").layout_job(&font, Color32::WHITE, 200.0);
        let sizes: Vec<f32> = job.sections.iter().map(|s| s.format.font_id.size).collect();
        assert_eq!(sizes.len(), 3);
        assert_eq!(sizes[0], 14.0);
        assert!(sizes[1] < 11.0 && sizes[2] < 11.0);
        assert_eq!(job.sections[1].format.valign, Align::BOTTOM);
        assert_eq!(job.sections[2].format.valign, Align::TOP);
    }
}
