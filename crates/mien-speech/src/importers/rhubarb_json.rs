//! Rhubarb Lip Sync's JSON output: `metadata.duration` and `mouthCues` of
//! `{start, end, value}`; `metadata.soundFile` is ignored.

use serde::Deserialize;
use serde_json::value::RawValue;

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
    let mut segments = Vec::with_capacity(document.mouth_cues.len());
    for (i, raw) in document.mouth_cues.iter().enumerate() {
        let (cue, location): (MouthCue, _) = parse_located(&text, raw)?;
        segments.push(Segment {
            start_s: cue.start,
            end_s: cue.end,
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
    let clip_end_s = document.metadata.and_then(|m| m.duration);
    Ok(Parsed {
        segments,
        clip_end_s,
        set: SetHint::Fixed(SymbolSet::Rhubarb),
        notes: Vec::new(),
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
}
