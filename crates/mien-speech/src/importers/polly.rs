//! Amazon Polly speech marks: one JSON object per line, `{"time": ms, "type": …,
//! "value": …}`. Viseme marks have a time and no duration: each lasts until the
//! next viseme mark; the last lasts until the clip's end (the audio's, when known).
//! Other mark types (sentence, word, ssml) are skipped.

use serde::Deserialize;

use mien_core::{quote_token, seconds};

use crate::bounds::{check_count, check_time};
use crate::cue::{CueOrigin, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::importers::{Parsed, SetHint, parse_document};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

#[derive(Deserialize)]
#[serde(expecting = "a speech mark object with `time`, `type` and `value`")]
struct Mark {
    time: f64,
    #[serde(rename = "type")]
    kind: String,
    value: serde_json::Value,
}

/// Reads Polly speech marks.
pub(crate) fn parse(bytes: &[u8], audio_end_s: Option<f64>) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let mut visemes: Vec<(f64, String, usize)> = Vec::new();
    let mut previous_time = f64::NEG_INFINITY;
    for (i, line) in text.lines().enumerate() {
        let number = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let mark: Mark = parse_document(line).map_err(|mut err| {
            if let Some(location) = err.location.as_mut() {
                location.line = number;
            }
            err
        })?;
        if !(mark.time.is_finite() && mark.time >= 0.0) {
            return Err(ParseError::timing(
                Some(Location::line(number)),
                format!(
                    "mark time {} is negative; expected milliseconds from the audio's start",
                    seconds(mark.time / 1000.0)
                ),
            ));
        }
        if mark.time < previous_time {
            return Err(ParseError::timing(
                Some(Location::line(number)),
                format!(
                    "mark time {} is before the previous mark's {}: marks are out of order",
                    seconds(mark.time / 1000.0),
                    seconds(previous_time / 1000.0)
                ),
            ));
        }
        previous_time = mark.time;
        if mark.kind != "viseme" {
            continue;
        }
        let serde_json::Value::String(value) = mark.value else {
            return Err(ParseError::syntax(
                Location::line(number),
                "a viseme mark's `value` must be a string",
            ));
        };
        let time = check_time(
            mark.time / 1000.0,
            Some(Location::line(number)),
            &format!("viseme mark {}", visemes.len() + 1),
        )?;
        check_count(
            visemes.len() + 1,
            Some(Location::line(number)),
            "viseme marks",
        )?;
        visemes.push((time, value, number));
    }
    let mut notes = Vec::new();
    let mut segments = Vec::with_capacity(visemes.len());
    for (i, (time, value, line)) in visemes.iter().enumerate() {
        let end = visemes.get(i + 1).map_or_else(
            || audio_end_s.map_or(*time, |a| a.max(*time)),
            |next| next.0,
        );
        if i + 1 == visemes.len() && value != "sil" && audio_end_s.is_none() {
            notes.push(format!(
                "the last viseme mark (`{}` at {}, line {line}) has no duration; it lasts until the audio's end when --audio is given",
                quote_token(value),
                seconds(*time)
            ));
        }
        segments.push(Segment {
            start_s: *time,
            end_s: end,
            symbol: value.clone(),
            origin: CueOrigin {
                line: *line,
                entry: "viseme mark",
                tier: None,
                index: i + 1,
            },
            column: Some(1),
        });
    }
    Ok(Parsed {
        segments,
        clip_end_s: None,
        set: SetHint::Fixed(SymbolSet::Polly),
        notes,
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const MARY: &str = r#"{"time":0,"type":"sentence","start":0,"end":23,"value":"Mary had a little lamb."}
{"time":6,"type":"word","start":0,"end":4,"value":"Mary"}
{"time":6,"type":"viseme","value":"p"}
{"time":73,"type":"viseme","value":"E"}
{"time":180,"type":"viseme","value":"r"}
{"time":292,"type":"viseme","value":"i"}
{"time":373,"type":"word","start":5,"end":8,"value":"had"}
{"time":373,"type":"viseme","value":"k"}
{"time":460,"type":"viseme","value":"a"}
{"time":521,"type":"viseme","value":"t"}
"#;

    #[test]
    fn viseme_marks_last_until_the_next() {
        let parsed = parse(MARY.as_bytes(), None).unwrap();
        let with_audio = parse(MARY.as_bytes(), Some(0.6)).unwrap();
        assert_eq!(with_audio.segments[6].end_s, 0.6);
        assert!(with_audio.notes.is_empty());
        assert_eq!(parsed.segments.len(), 7);
        assert_eq!(
            (parsed.segments[0].start_s, parsed.segments[0].end_s),
            (0.006, 0.073)
        );
        assert_eq!(parsed.segments[6].end_s, 0.521);
        assert_eq!(parsed.segments[6].origin.line, 10);
        assert_eq!(parsed.notes.len(), 1);
    }

    #[test]
    fn rejects_malformed_lines() {
        let e = parse(
            MARY.replace("\"time\":180", "\"time\":\"180\"").as_bytes(),
            None,
        )
        .unwrap_err();
        assert_eq!(e.location.map(|l| l.line), Some(5));
        let e = parse(MARY.replace("\"time\":460", "\"time\":60").as_bytes(), None).unwrap_err();
        assert!(e.kind.to_string().contains("out of order"));
        assert!(parse(b"{\"time\":-5,\"type\":\"viseme\",\"value\":\"p\"}", None).is_err());
        assert!(parse(b"{\"time\":5,\"type\":\"viseme\",\"value\":\"p\"", None).is_err());
    }

    #[test]
    fn limits_and_nesting() {
        let e = parse(
            MARY.replace("\"time\":521", "\"time\":1e12").as_bytes(),
            None,
        )
        .unwrap_err();
        assert_eq!(e.location, Some(Location::line(10)));
        assert!(e.kind.to_string().contains("24 hours"), "{}", e.kind);
        let deep = format!(
            "{{\"time\":1,\"type\":\"x\",\"value\":{}}}",
            "[".repeat(5000)
        );
        let e = parse(format!("{MARY}{deep}\n").as_bytes(), None).unwrap_err();
        assert_eq!(e.location.map(|l| l.line), Some(11));
        assert!(e.kind.to_string().contains("limit of 64"), "{}", e.kind);
    }
}
