//! A cheap, non-recursive scan that bounds the nesting of XML elements and JSON arrays
//! and objects to [`MAX_NESTING`] before a parser (which may recurse) sees the text.
//!
//! The scans only count; the parsers still judge whether the text is well formed. So a
//! scan may be lenient about what it skips (comments, strings, declarations), but it
//! never lets a deeper nesting through than the limit.

use mien_core::limits::MAX_NESTING;

use crate::bounds::limit_error;
use crate::error::ParseResult;
use crate::text::location_of;

/// The error for nesting past the limit at byte `offset` of `text`.
fn too_deep(text: &str, offset: usize, what: &str) -> crate::error::ParseError {
    limit_error(
        Some(location_of(text, offset)),
        format!(
            "{what} nested more than {MAX_NESTING} levels deep, past the limit of {MAX_NESTING}"
        ),
    )
}

/// The offset just past the first `needle` at or after `from`, or the end of `bytes`.
fn skip_past(bytes: &[u8], from: usize, needle: &[u8]) -> usize {
    bytes[from.min(bytes.len())..]
        .windows(needle.len())
        .position(|w| w == needle)
        .map_or(bytes.len(), |i| from + i + needle.len())
}

/// Checks that no XML element in `text` lies more than [`MAX_NESTING`] elements deep.
pub(crate) fn check_xml(text: &str) -> ParseResult<()> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] != b'<' {
            i += 1;
            continue;
        }
        let rest = &bytes[i..];
        if rest.starts_with(b"<!--") {
            i = skip_past(bytes, i + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_past(bytes, i + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = skip_past(bytes, i + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = skip_past(bytes, i + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_past(bytes, i + 2, b">");
        } else {
            let start = i;
            // A start tag: up to its `>`, skipping quoted attribute values.
            let mut j = i + 1;
            let mut quote: Option<u8> = None;
            while j < bytes.len() {
                match (quote, bytes[j]) {
                    (Some(q), b) if b == q => quote = None,
                    (Some(_), _) => {}
                    (None, b'"' | b'\'') => quote = Some(bytes[j]),
                    (None, b'>') => break,
                    (None, _) => {}
                }
                j += 1;
            }
            let self_closing = j > start + 1 && bytes.get(j - 1) == Some(&b'/');
            if !self_closing {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(too_deep(text, start, "XML elements"));
                }
            }
            i = j + 1;
        }
    }
    Ok(())
}

/// Checks that no JSON array or object in `text` lies more than [`MAX_NESTING`] deep.
pub(crate) fn check_json(text: &str) -> ParseResult<()> {
    let mut depth = 0usize;
    let mut in_string = false;
    let mut escaped = false;
    for (i, b) in text.bytes().enumerate() {
        if in_string {
            match b {
                _ if escaped => escaped = false,
                b'\\' => escaped = true,
                b'"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match b {
            b'"' => in_string = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Err(too_deep(text, i, "JSON arrays and objects"));
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::{ImportErrorKind, Location};

    fn nested_xml(depth: usize) -> String {
        format!("{}{}", "<a>".repeat(depth), "</a>".repeat(depth))
    }

    #[test]
    fn xml_depth_is_bounded_without_recursion() {
        assert!(check_xml(&nested_xml(MAX_NESTING)).is_ok());
        let e = check_xml(&nested_xml(MAX_NESTING + 1)).unwrap_err();
        assert_eq!(e.location, Some(Location::at(1, 3 * MAX_NESTING + 1)));
        assert!(matches!(e.kind, ImportErrorKind::Limit(_)));
        assert_eq!(
            e.kind.to_string(),
            "XML elements nested more than 64 levels deep, past the limit of 64"
        );
        assert!(check_xml(&nested_xml(1_000_000)).is_err());
        // Siblings, self-closing tags, comments, CDATA and quoted `>` do not nest.
        let flat = format!(
            "<?xml version=\"1.0\"?><!-- <a><a> --><r>{}<![CDATA[<a><a>]]></r>",
            "<c x=\"<a>\"/><d>t</d>".repeat(200)
        );
        assert!(check_xml(&flat).is_ok());
    }

    #[test]
    fn json_depth_is_bounded_without_recursion() {
        let nested = |d: usize| format!("{}{}", "[".repeat(d), "]".repeat(d));
        assert!(check_json(&nested(MAX_NESTING)).is_ok());
        let e = check_json(&format!("{{\"a\":\n{}", nested(MAX_NESTING))).unwrap_err();
        assert_eq!(e.location, Some(Location::at(2, MAX_NESTING)));
        assert!(e.kind.to_string().contains("limit of 64"), "{}", e.kind);
        assert!(check_json(&nested(100_000)).is_err());
        // Brackets inside strings, escaped quotes included, do not count.
        let in_strings = format!("[\"{}\\\"{}\"]", "[".repeat(500), "{".repeat(500));
        assert!(check_json(&in_strings).is_ok());
    }
}
