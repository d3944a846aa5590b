//! Moho switch files (`MohoSwitch1`, `.dat`) from Papagayo or Rhubarb: `frame shape`
//! lines with 1-based frames. Each shape holds from its frame until the next line's;
//! the last line's shape is shown for its one frame, which ends the clip.

use mien_core::quote_token;

use crate::bounds::{check_count, check_fps, check_frame};
use crate::cue::{CueOrigin, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::import::DEFAULT_MOHO_FPS;
use crate::importers::{Parsed, SetHint};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

/// Sets a switch file may use.
const SETS: &[SymbolSet] = &[
    SymbolSet::PrestonBlair,
    SymbolSet::Rhubarb,
    SymbolSet::Arpabet,
];

/// Reads a switch file at `fps` frames per second (24 when not given).
pub(crate) fn parse(bytes: &[u8], fps: Option<f64>) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let fps = check_fps(fps.unwrap_or(DEFAULT_MOHO_FPS), None, "the frame rate")?;
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, header)) if header.trim() == "MohoSwitch1" => {}
        Some((_, header)) => {
            return Err(ParseError::syntax(
                Location::line(1),
                format!(
                    "the header is `{}`, expected `MohoSwitch1`",
                    quote_token(header.trim())
                ),
            ));
        }
        None => {
            return Err(ParseError::syntax(
                Location::line(1),
                "empty file; expected the header `MohoSwitch1`",
            ));
        }
    }
    let mut switches: Vec<(u64, String, usize)> = Vec::new();
    for (i, line) in lines {
        let number = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let mut fields = line.split_whitespace();
        let (Some(frame), Some(shape), None) = (fields.next(), fields.next(), fields.next()) else {
            return Err(ParseError::syntax(
                Location::at(number, 1),
                "expected `frame shape` (a frame number and a mouth shape)",
            ));
        };
        let frame = frame
            .parse::<u64>()
            .ok()
            .filter(|&f| f >= 1)
            .ok_or_else(|| {
                ParseError::syntax(
                    Location::at(number, 1),
                    format!(
                        "`{}` is not a frame number (expected a whole number ≥ 1)",
                        quote_token(frame)
                    ),
                )
            })?;
        // The frame's end, one frame later, must lie within the limit too.
        check_frame(
            frame as f64,
            fps,
            Some(Location::at(number, 1)),
            &format!("switch {} of line {number}", switches.len() + 1),
        )?;
        check_count(
            switches.len() + 1,
            Some(Location::at(number, 1)),
            "switches",
        )?;
        if let Some(&(previous, _, _)) = switches.last()
            && frame < previous
        {
            return Err(ParseError::timing(
                Some(Location::at(number, 1)),
                format!(
                    "frame {frame} is before the previous line's frame {previous}: lines are out of order"
                ),
            ));
        }
        switches.push((frame, shape.to_string(), number));
    }
    let segments: Vec<Segment> = switches
        .iter()
        .enumerate()
        .map(|(i, (frame, shape, number))| {
            let until = switches.get(i + 1).map_or(frame + 1, |next| next.0);
            Segment {
                start_s: (frame - 1) as f64 / fps,
                end_s: (until - 1) as f64 / fps,
                symbol: shape.clone(),
                origin: CueOrigin {
                    line: *number,
                    entry: "switch",
                    tier: None,
                    index: i + 1,
                },
                column: Some(1),
            }
        })
        .collect();
    Ok(Parsed {
        segments,
        clip_end_s: None,
        set: SetHint::Detect(SETS),
        notes: Vec::new(),
        frame_rate: Some(fps),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_become_times() {
        let parsed = parse(b"MohoSwitch1\n1 X\n2 D\n7 C\n8 B\n11 X\n12 X\n", None).unwrap();
        let got: Vec<(f64, f64, &str)> = parsed
            .segments
            .iter()
            .map(|s| (s.start_s * 24.0, s.end_s * 24.0, s.symbol.as_str()))
            .collect();
        assert_eq!(got[1], (1.0, 6.0, "D"));
        assert_eq!(got[5], (11.0, 12.0, "X"));
        let fast = parse(b"MohoSwitch1\n1 rest\n3 AI\n", Some(100.0)).unwrap();
        assert_eq!(fast.segments[1].start_s, 0.02);
    }

    #[test]
    fn rejects_malformed() {
        assert!(parse(b"Moho\n1 X\n", None).is_err());
        assert_eq!(
            parse(b"MohoSwitch1\n1 X\n0 D\n", None)
                .unwrap_err()
                .location,
            Some(Location::at(3, 1))
        );
        assert!(
            parse(b"MohoSwitch1\n5 X\n2 D\n", None)
                .unwrap_err()
                .kind
                .to_string()
                .contains("out of order")
        );
        assert!(parse(b"MohoSwitch1\n1\n", None).is_err());
        assert!(parse(b"", None).is_err());
    }

    #[test]
    fn frames_past_a_day_and_rates_past_the_limit_are_refused() {
        let e = parse(b"MohoSwitch1\n1 X\n999999999 D\n", None).unwrap_err();
        assert_eq!(e.location, Some(Location::at(3, 1)));
        assert_eq!(
            e.kind.to_string(),
            "switch 2 of line 3 (frame 999999999 at 24 fps) is at 41666666.625 s, past the limit of 24 hours (86400 s) for any time"
        );
        // The largest frame number does not overflow on its way to the check.
        let e = parse(b"MohoSwitch1\n18446744073709551615 X\n", None).unwrap_err();
        assert!(e.kind.to_string().contains("24 hours"), "{}", e.kind);
        assert!(parse(b"MohoSwitch1\n1 X\n", Some(5000.0)).is_err());
        assert!(parse(b"MohoSwitch1\n1 X\n", Some(1e-300)).is_err());
    }
}
