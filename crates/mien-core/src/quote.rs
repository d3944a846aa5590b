//! Text echoed from input into messages: control characters escaped, tokens cut short.
//!
//! Every message that quotes something the user's file or argument said goes through
//! these, so a file can never make mien print terminal escape sequences or a long run
//! of someone else's bytes.

use std::fmt::Write as _;

/// The most characters of an input token a message quotes.
pub const MAX_QUOTED_CHARS: usize = 20;

/// `text` with every control character (C0, DEL, C1) and the Unicode bidi controls
/// written as `\u{…}` escapes (`\n`, `\r`, `\t` as themselves escaped).
pub fn escape_control(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        push_escaped(&mut out, c);
    }
    out
}

/// `token` escaped as [`escape_control`] does and cut to [`MAX_QUOTED_CHARS`]
/// characters, with `…` where it was cut: the form in which messages quote input.
pub fn quote_token(token: &str) -> String {
    let mut out = String::new();
    let mut chars = token.chars();
    for c in chars.by_ref().take(MAX_QUOTED_CHARS) {
        push_escaped(&mut out, c);
    }
    if chars.next().is_some() {
        out.push('…');
    }
    out
}

/// A time in seconds as messages print it: rounded to the millisecond, with its unit.
pub fn seconds(t: f64) -> String {
    if t.is_finite() {
        let rounded = (t * 1000.0).round() / 1000.0;
        // `-0.000` reads oddly; a time that rounds to zero is zero.
        let rounded = if rounded == 0.0 { 0.0 } else { rounded };
        if rounded.abs() >= 1e12 {
            // Past a trillion seconds digits stop helping: 1e30 s, not thirty-one of them.
            format!("{rounded:e} s")
        } else {
            format!("{rounded} s")
        }
    } else {
        format!("{t} s")
    }
}

fn push_escaped(out: &mut String, c: char) {
    match c {
        '\n' => out.push_str("\\n"),
        '\r' => out.push_str("\\r"),
        '\t' => out.push_str("\\t"),
        c if is_dangerous(c) => {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        }
        c => out.push(c),
    }
}

/// Control characters, and the Unicode controls that reorder or hide text.
fn is_dangerous(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{200b}'..='\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}' | '\u{feff}'
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_bytes_are_escaped() {
        assert_eq!(escape_control("a\u{1b}[31mb"), "a\\u{1b}[31mb");
        assert_eq!(
            escape_control("x\ny\t\u{7f}\u{9b}"),
            "x\\ny\\t\\u{7f}\\u{9b}"
        );
        assert_eq!(escape_control("\u{202e}evil"), "\\u{202e}evil");
        assert_eq!(escape_control("ʃə ok"), "ʃə ok");
    }

    #[test]
    fn tokens_are_cut_to_twenty_characters() {
        assert_eq!(quote_token("short"), "short");
        assert_eq!(quote_token(&"é".repeat(20)), "é".repeat(20));
        assert_eq!(quote_token(&"x".repeat(21)), format!("{}…", "x".repeat(20)));
        assert_eq!(quote_token("\u{1b}]0;t\u{7}"), "\\u{1b}]0;t\\u{7}");
    }

    #[test]
    fn times_are_rounded_to_the_millisecond() {
        assert_eq!(seconds(3.9978684807256233), "3.998 s");
        assert_eq!(seconds(2.0), "2 s");
        assert_eq!(seconds(-0.0001), "0 s");
        assert_eq!(seconds(f64::INFINITY), "inf s");
        assert_eq!(seconds(1e30), "1e30 s");
        assert_eq!(seconds(1e9), "1000000000 s");
    }
}
