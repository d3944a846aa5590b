//! Rhubarb Lip Sync's JSON output: `metadata.duration` and `mouthCues` of
//! `{start, end, value}`; `metadata.soundFile` is ignored.

use serde::Deserialize;
use serde_json::value::RawValue;

use mien_core::limits::MAX_CUES;

use crate::bounds::{check_count, check_time};
use crate::cue::{CueOrigin, Segment};
use crate::error::ParseResult;
use crate::importers::{Parsed, SetHint, parse_document, parse_located};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

#[derive(Deserialize)]
#[serde(expecting = "a Rhubarb JSON object with `mouthCues`")]
struct Document<'a> {
    #[serde(default)]
    metadata: Option<Metadata>,
    #[serde(rename = "mouthCues", borrow)]
    mouth_cues: Vec<&'a RawValue>,
}

#[derive(Deserialize)]
#[serde(expecting = "a `metadata` object")]
struct Metadata {
    #[serde(default)]
    duration: Option<f64>,
}

#[derive(Deserialize)]
#[serde(expecting = "a mouth cue object with `start`, `end` and `value`")]
struct MouthCue {
    start: f64,
    end: f64,
    value: String,
}

/// Reads Rhubarb's JSON.
pub(crate) fn parse(bytes: &[u8]) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let document: Document = parse_document(&text)?;
    let mut segments = Vec::with_capacity(document.mouth_cues.len().min(MAX_CUES));
    for (i, raw) in document.mouth_cues.iter().enumerate() {
        let (cue, location): (MouthCue, _) = parse_located(&text, raw)?;
        check_count(i + 1, Some(location), "mouth cues")?;
        let what = |end: &str| format!("the {end} of mouth cue {}", i + 1);
        segments.push(Segment {
            start_s: check_time(cue.start, Some(location), &what("start"))?,
            end_s: check_time(cue.end, Some(location), &what("end"))?,
            symbol: cue.value,
            origin: CueOrigin {
                line: location.line,
                entry: "mouth cue",
                tier: None,
                index: i + 1,
            },
            column: location.column,
        });
    }
    let clip_end_s = match document.metadata.and_then(|m| m.duration) {
        Some(duration) => Some(check_time(duration, None, "the `metadata.duration`")?),
        None => None,
    };
    Ok(Parsed {
        segments,
        clip_end_s,
        set: SetHint::Fixed(SymbolSet::Rhubarb),
        notes: Vec::new(),
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Location;

    pub(crate) const HI: &str = r#"{
  "metadata": {
    "soundFile": "C:\\Users\\player\\Desktop\\av\\hi\\hi.wav",
    "duration": 0.47
  },
  "mouthCues": [
    { "start": 0.00, "end": 0.05, "value": "X" },
    { "start": 0.05, "end": 0.27, "value": "D" },
    { "start": 0.27, "end": 0.31, "value": "C" },
    { "start": 0.31, "end": 0.43, "value": "B" },
    { "start": 0.43, "end": 0.47, "value": "X" }
  ]
}"#;

    #[test]
    fn reads_the_documented_example() {
        let parsed = parse(HI.as_bytes()).unwrap();
        assert_eq!(parsed.segments.len(), 5);
        assert_eq!(parsed.clip_end_s, Some(0.47));
        assert_eq!(parsed.segments[1].origin.line, 8);
    }

    #[test]
    fn errors_are_located() {
        let e = parse(HI.replace("\"end\": 0.27", "\"end\": \"0.27\"").as_bytes()).unwrap_err();
        assert_eq!(e.location.map(|l| l.line), Some(8));
        assert!(e.location.unwrap().column.unwrap() > 20);
        let e = parse(&HI.as_bytes()[..100]).unwrap_err();
        assert!(e.kind.to_string().contains("truncated"));
        let e = parse(b"{\"metadata\": {}}").unwrap_err();
        assert!(e.kind.to_string().contains("mouthCues"));
        assert_eq!(e.location, Some(Location::at(1, 16)));
    }

    #[test]
    fn limits_nesting_and_type_names() {
        let e = parse(HI.replace("\"end\": 0.27", "\"end\": 1e9").as_bytes()).unwrap_err();
        assert_eq!(e.location.map(|l| l.line), Some(8));
        assert!(e.kind.to_string().contains("24 hours"), "{}", e.kind);
        let e = parse(HI.replace("0.47\n", "1e300\n").as_bytes()).unwrap_err();
        assert!(
            e.kind.to_string().contains("metadata.duration"),
            "{}",
            e.kind
        );
        let deep = format!(
            "{{\"mouthCues\": {}{}}}",
            "[".repeat(20_000),
            "]".repeat(20_000)
        );
        let e = parse(deep.as_bytes()).unwrap_err();
        assert_eq!(
            e.kind.to_string(),
            "JSON arrays and objects nested more than 64 levels deep, past the limit of 64"
        );
        let e = parse(b"\"hi\"").unwrap_err();
        assert!(!e.kind.to_string().contains("struct"), "{}", e.kind);
        assert!(e.kind.to_string().contains("mouthCues"), "{}", e.kind);
        let e = parse(HI.replace("\"value\": \"D\"", "\"value\": 5").as_bytes()).unwrap_err();
        assert!(!e.kind.to_string().contains("String"), "{}", e.kind);
    }
}
