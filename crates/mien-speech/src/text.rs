//! Turning a file's bytes into text: byte-order marks, UTF-8, UTF-16 and Latin-1.

use crate::error::{ImportErrorKind, Location, ParseError, ParseResult};

/// Which fallback to allow when the bytes are not UTF-8.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fallback {
    /// Only UTF-8 (or UTF-16 with a byte-order mark) is text.
    None,
    /// Bytes that are not UTF-8 are read as ISO Latin-1, as Praat does.
    Latin1,
}

/// Decodes `bytes` as text: UTF-8 (with or without a byte-order mark), UTF-16 with a
/// byte-order mark, or Latin-1 when `fallback` allows it.
pub(crate) fn decode(bytes: &[u8], fallback: Fallback) -> ParseResult<String> {
    if let Some(rest) = bytes.strip_prefix(&[0xEF, 0xBB, 0xBF]) {
        return utf8(rest, Fallback::None);
    }
    if let Some(rest) = bytes.strip_prefix(&[0xFF, 0xFE]) {
        return utf16(rest, u16::from_le_bytes);
    }
    if let Some(rest) = bytes.strip_prefix(&[0xFE, 0xFF]) {
        return utf16(rest, u16::from_be_bytes);
    }
    utf8(bytes, fallback)
}

fn utf8(bytes: &[u8], fallback: Fallback) -> ParseResult<String> {
    match std::str::from_utf8(bytes) {
        Ok(text) => Ok(text.to_owned()),
        Err(_) if fallback == Fallback::Latin1 => {
            Ok(bytes.iter().map(|&b| char::from(b)).collect())
        }
        Err(err) => {
            let valid = &bytes[..err.valid_up_to()];
            let line = 1 + valid.iter().filter(|&&b| b == b'\n').count();
            let line_start = valid.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            let column = 1 + String::from_utf8_lossy(&valid[line_start..])
                .chars()
                .count();
            Err(ParseError {
                location: Some(Location::at(line, column)),
                kind: ImportErrorKind::Encoding(format!(
                    "byte 0x{:02X} is not UTF-8 text (expected UTF-8, or UTF-16 with a byte-order mark)",
                    bytes[err.valid_up_to()]
                )),
            })
        }
    }
}

fn utf16(bytes: &[u8], unit: fn([u8; 2]) -> u16) -> ParseResult<String> {
    if !bytes.len().is_multiple_of(2) {
        return Err(ParseError::whole(ImportErrorKind::Encoding(
            "UTF-16 text with an odd number of bytes (truncated?)".into(),
        )));
    }
    let units = bytes.chunks_exact(2).map(|pair| unit([pair[0], pair[1]]));
    let mut text = String::with_capacity(bytes.len() / 2);
    let mut line = 1;
    let mut column = 1;
    for decoded in char::decode_utf16(units) {
        match decoded {
            Ok(c) => {
                text.push(c);
                if c == '\n' {
                    line += 1;
                    column = 1;
                } else {
                    column += 1;
                }
            }
            Err(err) => {
                return Err(ParseError {
                    location: Some(Location::at(line, column)),
                    kind: ImportErrorKind::Encoding(format!(
                        "unpaired UTF-16 surrogate 0x{:04X}",
                        err.unpaired_surrogate()
                    )),
                });
            }
        }
    }
    Ok(text)
}

/// The 1-based line and column (in characters) of byte offset `offset` in `text`.
pub(crate) fn location_of(text: &str, offset: usize) -> Location {
    let offset = offset.min(text.len());
    let mut start = offset;
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let before = &text[..start];
    let line = 1 + before.bytes().filter(|&b| b == b'\n').count();
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    Location::at(line, 1 + before[line_start..].chars().count())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_boms_and_fallbacks() {
        assert_eq!(decode(b"\xEF\xBB\xBFab", Fallback::None).unwrap(), "ab");
        assert_eq!(
            decode(b"\xFF\xFEa\x00\x83\x02", Fallback::None).unwrap(),
            "aʃ"
        );
        assert_eq!(
            decode(b"\xFE\xFF\x00a\x02\x83", Fallback::None).unwrap(),
            "aʃ"
        );
        assert_eq!(decode(b"caf\xE9", Fallback::Latin1).unwrap(), "café");
        let err = decode(b"ok\nca\xFF", Fallback::None).unwrap_err();
        assert_eq!(err.location, Some(Location::at(2, 3)));
        assert!(decode(b"\xFF\xFEa", Fallback::None).is_err());
        assert!(decode(b"\xFF\xFE\x00\xD8", Fallback::None).is_err());
    }

    #[test]
    fn locates_offsets() {
        assert_eq!(location_of("ab\ncdé f", 8), Location::at(2, 5));
        assert_eq!(location_of("", 3), Location::at(1, 1));
    }
}
