//! Rhubarb Lip Sync's TSV output: `start<TAB>shape` per line; the last line is the
//! clip's end (its shape is not shown).

use mien_core::{quote_token, seconds};

use crate::bounds::{check_count, check_time};
use crate::cue::{CueOrigin, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::importers::{Parsed, SetHint};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

/// Sets a Rhubarb-style `time shape` file may hold.
const SHAPES: &[SymbolSet] = &[SymbolSet::Rhubarb, SymbolSet::PrestonBlair];

/// Reads Rhubarb's TSV.
pub(crate) fn parse(bytes: &[u8]) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let mut marks: Vec<(f64, String, usize)> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let number = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let (time, shape) = line.split_once('\t').ok_or_else(|| {
            ParseError::syntax(
                Location::at(number, 1),
                "expected `start<TAB>shape` (a time in seconds, a tab and a mouth shape)",
            )
        })?;
        let time_text = time.trim();
        let value = time_text
            .parse::<f64>()
            .ok()
            .filter(|v| {
                v.is_finite()
                    && time_text
                        .bytes()
                        .all(|b| b.is_ascii_digit() || b"+-.eE".contains(&b))
            })
            .ok_or_else(|| {
                ParseError::syntax(
                    Location::at(number, 1),
                    format!("`{}` is not a time in seconds", quote_token(time_text)),
                )
            })?;
        let value = check_time(
            value,
            Some(Location::at(number, 1)),
            &format!("the time of line {number}"),
        )?;
        check_count(marks.len() + 1, Some(Location::at(number, 1)), "lines")?;
        let shape = shape.trim();
        if shape.is_empty() || shape.contains('\t') {
            return Err(ParseError::syntax(
                Location::at(number, time.chars().count() + 2),
                "expected one mouth shape after the tab",
            ));
        }
        if let Some(&(previous, _, _)) = marks.last()
            && value < previous
        {
            return Err(ParseError::timing(
                Some(Location::at(number, 1)),
                format!(
                    "time {} is before the previous line's {}: lines are out of order",
                    seconds(value),
                    seconds(previous)
                ),
            ));
        }
        marks.push((value, shape.to_owned(), number));
    }
    let Some(&(end, _, _)) = marks.last() else {
        return Err(ParseError::syntax(
            Location::line(1),
            "no cues: expected lines of `start<TAB>shape`",
        ));
    };
    let segments = marks
        .windows(2)
        .enumerate()
        .map(|(i, pair)| Segment {
            start_s: pair[0].0,
            end_s: pair[1].0,
            symbol: pair[0].1.clone(),
            origin: CueOrigin {
                line: pair[0].2,
                entry: "line",
                tier: None,
                index: i + 1,
            },
            column: Some(1),
        })
        .collect();
    Ok(Parsed {
        segments,
        clip_end_s: Some(end),
        set: SetHint::Detect(SHAPES),
        notes: Vec::new(),
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terminal_line_ends_the_clip() {
        let parsed = parse(b"0.00\tX\n0.05\tD\n0.27\tC\n0.31\tB\n0.43\tX\n0.47\tX\n").unwrap();
        assert_eq!(parsed.segments.len(), 5);
        assert_eq!(parsed.segments[4].end_s, 0.47);
        assert_eq!(parsed.clip_end_s, Some(0.47));
        assert_eq!(parsed.segments[1].symbol, "D");
    }

    #[test]
    fn rejects_malformed() {
        assert_eq!(
            parse(b"0.00\tX\n0.1 D\n").unwrap_err().location,
            Some(Location::at(2, 1))
        );
        assert!(parse(b"abc\tX\n").is_err());
        assert!(parse(b"nan\tX\n").is_err());
        assert!(
            parse(b"0.2\tX\n0.1\tD\n")
                .unwrap_err()
                .kind
                .to_string()
                .contains("out of order")
        );
        assert!(parse(b"0.2\t\n").is_err());
        assert!(parse(b"").is_err());
    }

    #[test]
    fn times_past_a_day_are_refused() {
        let e = parse(b"0.00\tX\n1e9\tD\n").unwrap_err();
        assert_eq!(e.location, Some(Location::at(2, 1)));
        assert_eq!(
            e.kind.to_string(),
            "the time of line 2 is at 1000000000 s, past the limit of 24 hours (86400 s) for any time"
        );
        let e = parse(b"0.00\tX\n\x1b[2J99999999999999999999999\tD\n").unwrap_err();
        assert_eq!(
            e.kind.to_string(),
            "`\\u{1b}[2J9999999999999999…` is not a time in seconds"
        );
    }
}
