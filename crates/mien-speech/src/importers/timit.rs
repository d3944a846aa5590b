//! TIMIT `.phn` phone labels: `start end label` per line, in sample offsets.

use mien_core::quote_token;

use crate::bounds::{check_count, check_sample_rate, check_time};
use crate::cue::{CueOrigin, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::import::DEFAULT_TIMIT_RATE_HZ;
use crate::importers::{Parsed, SetHint};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

/// Reads a `.phn` file at `sample_rate_hz` (16 kHz, TIMIT's rate, when not given).
pub(crate) fn parse(bytes: &[u8], sample_rate_hz: Option<u32>) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let rate = f64::from(check_sample_rate(
        sample_rate_hz.unwrap_or(DEFAULT_TIMIT_RATE_HZ),
        None,
        "the sample rate to read TIMIT offsets at",
    )?);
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
                    format!(
                        "`{}` is not a sample offset (expected a whole number ≥ 0 for the {what})",
                        quote_token(field)
                    ),
                )
            })
            .and_then(|offset| {
                check_time(
                    offset as f64 / rate,
                    Some(Location::at(number, column)),
                    &format!("the {what} of phone {} (sample {offset})", segments.len() + 1),
                )
            })
        };
        let start_s = sample(fields[0], "start")?;
        let end_s = sample(fields[1], "end")?;
        check_count(segments.len() + 1, Some(Location::at(number, 1)), "phones")?;
        segments.push(Segment {
            start_s,
            end_s,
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
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::ImportErrorKind;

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

    #[test]
    fn offsets_past_a_day_are_refused_before_anything_is_built() {
        let e = parse(b"0 99999999999 h#\n", None).unwrap_err();
        assert_eq!(e.location, Some(Location::at(1, 3)));
        assert!(matches!(e.kind, ImportErrorKind::Limit(_)), "{:?}", e.kind);
        assert_eq!(
            e.kind.to_string(),
            "the end of phone 1 (sample 99999999999) is at 6250000 s, past the limit of 24 hours (86400 s) for any time"
        );
        let e = parse(b"0 16000 h#\n", Some(10_000_000)).unwrap_err();
        assert!(e.kind.to_string().contains("768000 Hz"), "{}", e.kind);
        assert!(parse(b"0 16000 h#\n", Some(0)).is_err());
    }
}
