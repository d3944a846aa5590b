//! TIMIT `.phn` phone labels: `start end label` per line, in sample offsets.

use crate::cue::{CueOrigin, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::import::DEFAULT_TIMIT_RATE_HZ;
use crate::importers::{Parsed, SetHint};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

/// Reads a `.phn` file at `sample_rate_hz` (16 kHz, TIMIT's rate, when not given).
pub(crate) fn parse(bytes: &[u8], sample_rate_hz: Option<u32>) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let rate = f64::from(sample_rate_hz.unwrap_or(DEFAULT_TIMIT_RATE_HZ).max(1));
    let mut segments = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let number = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let mut fields = Vec::new();
        let mut column = 1;
        let mut rest = line;
        while let Some(start) = rest.find(|c: char| !c.is_whitespace()) {
            column += rest[..start].chars().count();
            rest = &rest[start..];
            let end = rest.find(char::is_whitespace).unwrap_or(rest.len());
            fields.push((&rest[..end], column));
            column += rest[..end].chars().count();
            rest = &rest[end..];
        }
        if fields.len() != 3 {
            return Err(ParseError::syntax(
                Location::at(number, 1),
                format!(
                    "expected `start end label` (sample offsets and a phone), found {} fields",
                    fields.len()
                ),
            ));
        }
        let sample = |(field, column): (&str, usize), what: &str| {
            field.parse::<u64>().map_err(|_| {
                ParseError::syntax(
                    Location::at(number, column),
                    format!("`{field}` is not a sample offset (expected a whole number ≥ 0 for the {what})"),
                )
            })
        };
        let start = sample(fields[0], "start")?;
        let end = sample(fields[1], "end")?;
        segments.push(Segment {
            start_s: start as f64 / rate,
            end_s: end as f64 / rate,
            symbol: fields[2].0.to_owned(),
            origin: CueOrigin {
                line: number,
                entry: "phone",
                tier: None,
                index: segments.len() + 1,
            },
            column: Some(1),
        });
    }
    Ok(Parsed {
        segments,
        clip_end_s: None,
        set: SetHint::Fixed(SymbolSet::Timit),
        notes: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_samples_at_the_rate() {
        let parsed = parse(b"0 3050 h#\n3050 4559 sh\n4559 5723 ix\n", None).unwrap();
        assert_eq!(parsed.segments[1].start_s, 3050.0 / 16000.0);
        assert_eq!(parsed.segments[2].symbol, "ix");
        let parsed = parse(b"0 8000 h#\n", Some(8000)).unwrap();
        assert_eq!(parsed.segments[0].end_s, 1.0);
    }

    #[test]
    fn rejects_bad_lines() {
        let e = parse(b"0 3050 h#\n3050 x sh\n", None).unwrap_err();
        assert_eq!(e.location, Some(Location::at(2, 6)));
        let e = parse(b"0 3050\n", None).unwrap_err();
        assert_eq!(e.location, Some(Location::at(1, 1)));
        assert!(parse(b"-5 3050 h#\n", None).is_err());
        assert!(parse(b"\xff\xfe\xfd", None).is_err());
    }
}
