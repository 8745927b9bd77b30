//! Text for messages: numbers that read well at any magnitude, echoed user text that can never
//! break the one-line error (control characters escaped, long names cut), and serde_json's
//! syntax messages in plain words (the CLI and the viewer both say them so).

use std::fmt;

/// A number with a fixed count of decimals whose rounding to zero drops the sign: `Fixed(-1e-9,
/// 5)` is `0.00000`, not `-0.00000` (a value that only rounds to zero is no negative number a
/// reader can use). The width and alignment of the format apply (`{:>11}`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fixed(pub f64, pub usize);

impl fmt::Display for Fixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Self(value, decimals) = *self;
        let text = format!("{value:.decimals$}");
        let unsigned = match text.strip_prefix('-') {
            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_owned(),
            _ => text,
        };
        f.pad(&unsigned)
    }
}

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

/// `value` rounded to `digits` significant digits (0 and non-finite values stay as they are).
pub fn significant(value: f64, digits: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let scale = 10f64.powi(digits - 1 - value.abs().log10().floor() as i32);
    // Below about 1e-292 the scale overflows to infinity: such a value is kept as it is.
    let rounded = (value * scale).round() / scale;
    if rounded.is_finite() { rounded } else { value }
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

/// A serde_json message split from its place: `("expected value", Some((1, 1)))` for
/// `expected value at line 1 column 1`, or for the plain form this module writes, `expected
/// value (line 1, column 1)`; the whole message and `None` when it names no place.
pub fn split_json_place(message: &str) -> (&str, Option<(u64, u64)>) {
    let serde_form = message.rsplit_once(" at line ").and_then(|(what, at)| {
        let (line, column) = at.split_once(" column ")?;
        Some((what, (line.parse().ok()?, column.parse().ok()?)))
    });
    let plain_form = || {
        let (what, at) = message.strip_suffix(')')?.rsplit_once(" (line ")?;
        let (line, column) = at.split_once(", column ")?;
        Some((what, (line.parse().ok()?, column.parse().ok()?)))
    };
    match serde_form.or_else(plain_form) {
        Some((what, place)) => (what, Some(place)),
        None => (message, None),
    }
}

/// `words` with the place of a JSON message in plain form: `words (line 1, column 5)`.
fn with_place(words: &str, place: Option<(u64, u64)>) -> String {
    match place {
        Some((line, column)) => format!("{words} (line {line}, column {column})"),
        None => words.to_owned(),
    }
}

/// A serde message with its place in the plain form of the others (`unknown field `zz`, …
/// (line 1, column 41)` for `… at line 1 column 41`).
pub fn plain_place(message: &str) -> String {
    let (what, place) = split_json_place(message);
    with_place(what, place)
}

/// The syntax message of a text with nothing but white space in it, or nothing at all.
pub const EMPTY_TEXT: &str = "the text is empty (a scene file starts with {)";

/// The syntax message of a text that does not start with `{` and is no JSON value either.
pub const NOT_JSON_TEXT: &str = "the text is not JSON (a scene file starts with {)";

/// What a value that is not JSON reads as (`NaN`, `.5`, `+1`, `nan`, `1.`).
const NOT_A_JSON_VALUE: &str =
    "a value is not JSON: write numbers as 0.5, -2 or 1e-3 (not NaN, Infinity, .5, +1 or 1.)";

/// serde_json's syntax messages ("expected value at line 1 column 1") in plain words, with
/// the place (`the text is not JSON (a scene file starts with {) (line 1, column 1)`), for the
/// error in `field` (`scene` for the whole text, else the path of a value, `goal.position[0]`);
/// `None` for a message that is not about JSON syntax (a schema error such as a missing field).
pub fn plain_json_syntax(field: &str, message: &str) -> Option<String> {
    let whole = field == "scene";
    let (what, place) = split_json_place(message);
    // The scene's own messages for a blank text or one that is not JSON (`Scene::from_json`
    // says them before serde).
    if what == EMPTY_TEXT || what == NOT_JSON_TEXT {
        return Some(what.to_owned());
    }
    if what.starts_with("EOF while parsing") {
        // The place is where the text ends: its column says nothing more (0 after a newline).
        return Some(match place {
            Some((line, _)) => format!(
                "the text ends in line {line} before the scene is complete (is it cut short?)"
            ),
            None => "the text ends before the scene is complete (is it cut short?)".to_owned(),
        });
    }
    let words = match what {
        "expected value" if whole => NOT_JSON_TEXT,
        "expected value" | "invalid number" | "expected ident" => NOT_A_JSON_VALUE,
        "number out of range" => "a number is beyond what a 64-bit float holds, about ±1.8e308",
        "trailing characters" if whole => "there is more text after the scene's closing }",
        // A fixed-length list (a point, a wall's two ends) with more in it.
        "trailing characters" => {
            "the list has more items than it takes (a point is [x, y]; a wall, its two ends)"
        }
        "key must be a string" => "a name is not in double quotes",
        "expected `,` or `}`" => "a comma or a closing } is missing",
        "expected `,` or `]`" => "a comma or a closing ] is missing",
        "expected `:`" => "a colon after a name is missing",
        "control character (\\u0000-\\u001F) found while parsing a string" => {
            "a string holds a line break or a control character"
        }
        "recursion limit exceeded" => "the lists and objects nest more than 128 deep",
        _ => return None,
    };
    Some(with_place(words, place))
}

/// serde's type errors ("invalid type: floating point `1.8e19`, expected u64 at line 1 column
/// 63") in plain words ("must be a whole number from 0 to 18446744073709551615, got 1.8e19
/// (line 1, column 63)"); `None` for any other message.
pub fn plain_type_error(message: &str) -> Option<String> {
    let (what, place) = split_json_place(message);
    let rest = what
        .strip_prefix("invalid type: ")
        .or_else(|| what.strip_prefix("invalid value: "))?;
    let (got, expected) = rest.rsplit_once(", expected ")?;
    let expected = match expected {
        "f64" => "a number",
        "u64" => "a whole number from 0 to 18446744073709551615",
        "usize" => "a whole number from 0 (an index)",
        "a boolean" => "true or false",
        "a sequence of 2 f64 values" => "a point [x, y]",
        "a sequence" => "a list [...]",
        "a string" => "text in double quotes",
        _ => return None,
    };
    let got = got
        .strip_prefix("floating point ")
        .or_else(|| got.strip_prefix("integer "))
        .or_else(|| got.strip_prefix("boolean "))
        .map(|value| value.trim_matches('`').to_owned())
        .unwrap_or_else(|| match got {
            "sequence" => "a list".to_owned(),
            "map" => "an object".to_owned(),
            "unit value" => "null".to_owned(),
            other => format!("the {other}"),
        });
    Some(with_place(&format!("must be {expected}, got {got}"), place))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_that_rounds_to_zero_has_no_sign() {
        assert_eq!(Fixed(-1e-9, 5).to_string(), "0.00000");
        assert_eq!(Fixed(-0.004, 2).to_string(), "0.00");
        assert_eq!(Fixed(-0.006, 2).to_string(), "-0.01");
        assert_eq!(Fixed(-0.0, 0).to_string(), "0");
        assert_eq!(format!("{:>6}", Fixed(-1e-9, 2)), "  0.00");
    }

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

    #[test]
    fn type_errors_read_as_plain_words() {
        let cases = [
            (
                "invalid type: floating point `1.8446744073709552e+19`, expected u64 at line 1 column 63",
                Some(
                    "must be a whole number from 0 to 18446744073709551615, got 1.8446744073709552e+19 (line 1, column 63)",
                ),
            ),
            (
                "invalid value: integer `-1`, expected usize at line 1 column 75",
                Some("must be a whole number from 0 (an index), got -1 (line 1, column 75)"),
            ),
            (
                "invalid type: string \"a\", expected f64",
                Some("must be a number, got the string \"a\""),
            ),
            (
                "invalid type: boolean `true`, expected f64",
                Some("must be a number, got true"),
            ),
            (
                "invalid type: map, expected a sequence of 2 f64 values",
                Some("must be a point [x, y], got an object"),
            ),
            (
                "invalid type: map, expected a sequence at line 1 column 49",
                Some("must be a list [...], got an object (line 1, column 49)"),
            ),
            ("invalid type: map, expected struct Goal", None),
            ("missing field `goal`", None),
        ];
        for (message, words) in cases {
            assert_eq!(plain_type_error(message).as_deref(), words, "{message}");
        }
    }

    #[test]
    fn json_syntax_reads_as_plain_words_with_its_place() {
        assert_eq!(
            plain_json_syntax("scene", "expected value at line 1 column 1").as_deref(),
            Some("the text is not JSON (a scene file starts with {) (line 1, column 1)")
        );
        assert_eq!(
            plain_json_syntax("scene", "EOF while parsing an object at line 3 column 0").as_deref(),
            Some("the text ends in line 3 before the scene is complete (is it cut short?)")
        );
        assert_eq!(
            plain_json_syntax("scene", EMPTY_TEXT).as_deref(),
            Some(EMPTY_TEXT)
        );
        assert_eq!(
            plain_json_syntax("scene", "number out of range at line 1 column 79").as_deref(),
            Some(
                "a number is beyond what a 64-bit float holds, about ±1.8e308 (line 1, column 79)"
            )
        );
        assert_eq!(
            plain_json_syntax("scene", "trailing characters").as_deref(),
            Some("there is more text after the scene's closing }")
        );
        // Inside the scene the same messages are about a value or a list.
        let value = plain_json_syntax("goal.position[0]", "expected value at line 1 column 22");
        assert_eq!(
            value,
            Some(format!("{NOT_A_JSON_VALUE} (line 1, column 22)"))
        );
        let misspelt = plain_json_syntax("goal.position[0]", "invalid number at line 1 column 24");
        assert_eq!(misspelt, value.map(|v| v.replace("22", "24")));
        assert_eq!(
            plain_json_syntax("goal.position", "trailing characters at line 1 column 28")
                .as_deref(),
            Some(
                "the list has more items than it takes (a point is [x, y]; a wall, its two ends) (line 1, column 28)"
            )
        );
        // A schema error is not about syntax: it keeps its own words.
        assert_eq!(
            plain_json_syntax("scene", "missing field `goal` at line 1 column 2"),
            None
        );
        assert_eq!(
            split_json_place("unknown field `x`, expected `goal` at line 1 column 341"),
            ("unknown field `x`, expected `goal`", Some((1, 341)))
        );
        // Only a place with both numbers is one.
        let odd = "a key `at line one column 2`";
        assert_eq!(split_json_place(odd), (odd, None));
        assert_eq!(
            split_json_place("x at line 2 column"),
            ("x at line 2 column", None)
        );
    }
}
