//! Tidying a parser library's message (serde_json, roxmltree) for the user: the text
//! it quotes from the input is escaped and cut as mien quotes input, its own "at line
//! L column C" suffix goes (the location carries it), and Rust type names go.

use mien_core::quote_token;

/// The longest message [`tidy`] returns, in characters: a quoted span can hold
/// its own quote (serde_json does not escape a field name's backticks), and what
/// follows it is then no span to cut.
const MAX_CHARS: usize = 240;

/// `message` with every span quoted in backticks, single or double quotes cut by
/// [`quote_token`], every control character escaped, and the whole cut to
/// [`MAX_CHARS`].
pub(crate) fn tidy(message: &str) -> String {
    let chars: Vec<char> = message.chars().collect();
    let mut out = String::with_capacity(message.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let closing = matches!(c, '`' | '\'' | '"')
            .then(|| closing_quote(&chars, i + 1, c))
            .flatten();
        match closing {
            Some(end) => {
                let inner: String = chars[i + 1..end].iter().collect();
                out.push(c);
                out.push_str(&quote_token(&inner));
                out.push(c);
                i = end + 1;
            }
            None => {
                out.push_str(&mien_core::escape_control(c.encode_utf8(&mut [0; 4])));
                i += 1;
            }
        }
    }
    match out.char_indices().nth(MAX_CHARS) {
        Some((cut, _)) => format!("{}…", &out[..cut]),
        None => out,
    }
}

/// The index of the quote `q` closing a span that starts at `from` (a quote after a
/// backslash, as Rust's debug form escapes it, does not close), if any.
fn closing_quote(chars: &[char], from: usize, q: char) -> Option<usize> {
    let mut escaped = false;
    for (j, &c) in chars.iter().enumerate().skip(from) {
        match c {
            _ if escaped => escaped = false,
            '\\' if q == '"' => escaped = true,
            c if c == q => return Some(j),
            _ => {}
        }
    }
    None
}

/// `message` without a trailing " at line L column C" (serde_json) or " at L:C"
/// (roxmltree).
pub(crate) fn without_position(message: &str) -> &str {
    if let Some(i) = message.rfind(" at line ") {
        return &message[..i];
    }
    if let Some(i) = message.rfind(" at ") {
        let tail = &message[i + 4..];
        let number = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
        let is_position = tail
            .split_once(':')
            .is_some_and(|(l, c)| number(l) && number(c));
        if is_position {
            return &message[..i];
        }
    }
    message
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_span_holding_its_own_quote_still_gives_a_short_message() {
        let field = format!("<a>`{}end", "<mouthCues>".repeat(200));
        let message = tidy(&format!(
            "unknown field `{field}`, expected one of `start_s`, `end_s`"
        ));
        assert_eq!(message.chars().count(), MAX_CHARS + 1, "{message}");
        assert!(message.starts_with("unknown field `<a>`") && message.ends_with('…'));
    }

    #[test]
    fn quoted_spans_are_cut_and_escaped() {
        assert_eq!(
            tidy("unknown field `\u{1b}]0;pwned\u{7}aaaaaaaaaaaaaaaaaaaa`, expected `end`"),
            "unknown field `\\u{1b}]0;pwned\\u{7}aaaaaaaaaa…`, expected `end`"
        );
        assert_eq!(
            tidy("invalid type: string \"a\\\"bcdefghijklmnopqrstuvwxyz\", expected f64"),
            "invalid type: string \"a\\\"bcdefghijklmnopqr…\", expected f64"
        );
        assert_eq!(
            tidy("expected 'a' tag, not 'b'"),
            "expected 'a' tag, not 'b'"
        );
        assert_eq!(
            tidy("stray \u{1b} and ` alone"),
            "stray \\u{1b} and ` alone"
        );
    }

    #[test]
    fn positions_are_dropped() {
        assert_eq!(
            without_position("expected value at line 3 column 7"),
            "expected value"
        );
        assert_eq!(
            without_position("unclosed root node at 4:12"),
            "unclosed root node"
        );
        assert_eq!(without_position("look at me"), "look at me");
    }
}
