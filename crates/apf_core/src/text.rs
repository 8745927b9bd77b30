//! Text for messages: numbers that read well at any magnitude, and echoed user text that can never
//! break the one-line error (control characters escaped, long names cut).

use std::fmt;

/// A number for a message: plain decimals from 10⁻⁴ up to 10⁶ (`0.135`, `80.35`, `250000`),
/// scientific notation outside (`1e308`, `5e-324`), never a 309-digit decimal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let magnitude = v.abs();
        if v == 0.0 || !v.is_finite() || (1e-4..1e6).contains(&magnitude) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// The longest run of echoed user text (a key, a name) kept in a message, in characters.
pub const MAX_ECHOED_CHARS: usize = 64;

/// The longest message kept, in characters.
pub const MAX_MESSAGE_CHARS: usize = 400;

/// Escapes control characters (newline, tab, NUL, ESC, BEL, …) as `\n`, `\t`, `\u{1b}` and cuts
/// the text to `max_chars` characters, marking a cut with `…`.
pub fn sanitize(text: &str, max_chars: usize) -> String {
    let mut out = String::with_capacity(text.len().min(4 * max_chars));
    for (count, c) in text.chars().enumerate() {
        if count >= max_chars {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// [`sanitize`] for a message that quotes user text between backticks, as serde does
/// (``unknown field `…`, expected one of `goal`, …``): each quoted run is cut to
/// [`MAX_ECHOED_CHARS`], then the whole message to [`MAX_MESSAGE_CHARS`].
pub fn sanitize_message(message: &str) -> String {
    let mut out = String::new();
    for (index, part) in message.split('`').enumerate() {
        if index > 0 {
            out.push('`');
        }
        let quoted = index % 2 == 1;
        out.push_str(&sanitize(
            part,
            if quoted {
                MAX_ECHOED_CHARS
            } else {
                MAX_MESSAGE_CHARS
            },
        ));
    }
    sanitize(&out, MAX_MESSAGE_CHARS)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_well_at_every_magnitude() {
        assert_eq!(Num(0.135).to_string(), "0.135");
        assert_eq!(Num(2.5e5).to_string(), "250000");
        assert_eq!(Num(2.0e6).to_string(), "2e6");
        assert_eq!(Num(1e308).to_string(), "1e308");
        assert_eq!(Num(-1.5e308).to_string(), "-1.5e308");
        assert_eq!(Num(5e-324).to_string(), "5e-324");
        assert_eq!(Num(0.0).to_string(), "0");
        assert_eq!(Num(f64::NAN).to_string(), "NaN");
    }

    #[test]
    fn control_characters_are_escaped_and_long_names_cut() {
        let message = sanitize_message("unknown field `a\nb\u{1b}[31m\u{7}\t\0`, expected `goal`");
        assert!(!message.chars().any(char::is_control), "{message}");
        assert!(
            message.contains("a\\nb\\u{1b}[31m\\u{7}\\t\\u{0}"),
            "{message}"
        );
        assert!(message.ends_with("expected `goal`"), "{message}");
        let long = format!("unknown field `{}`, expected `goal`", "k".repeat(1_000_000));
        let message = sanitize_message(&long);
        assert!(message.chars().count() < 200, "{}", message.len());
        assert!(message.contains("kkk…`, expected `goal`"), "{message}");
    }
}
