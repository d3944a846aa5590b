//! mien's own cue-track JSON, which round-trips exactly:
//! `{"version": 1, "set": "arpabet", "cues": [{"start_s", "end_s", "symbol"}, …]}`.

use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;

use mien_core::limits::MAX_CUES;

use crate::bounds::{check_count, check_time};
use crate::cue::{CueOrigin, CueTrack, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::importers::{Parsed, SetHint, parse_document, parse_located};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
#[serde(expecting = "a mien cue-track object with `version`, `set` and `cues`")]
struct Document<'a> {
    version: u32,
    set: SymbolSet,
    #[serde(borrow)]
    cues: Vec<&'a RawValue>,
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
#[serde(expecting = "a cue object with `start_s`, `end_s` and `symbol`")]
struct NativeCue {
    start_s: f64,
    end_s: f64,
    symbol: String,
}

#[derive(Serialize)]
struct Output<'a> {
    version: u32,
    set: SymbolSet,
    cues: Vec<NativeCueRef<'a>>,
}

#[derive(Serialize)]
struct NativeCueRef<'a> {
    start_s: f64,
    end_s: f64,
    symbol: &'a str,
}

/// Writes `track` in the native form (pretty-printed JSON).
pub fn to_json(track: &CueTrack) -> String {
    let output = Output {
        version: 1,
        set: track.set(),
        cues: track
            .cues()
            .iter()
            .map(|c| NativeCueRef {
                start_s: c.start_s,
                end_s: c.end_s,
                symbol: &c.symbol,
            })
            .collect(),
    };
    serde_json::to_string_pretty(&output).unwrap_or_default()
}

/// Reads the native form.
pub(crate) fn parse(bytes: &[u8]) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let document: Document = parse_document(&text)?;
    if document.version != 1 {
        let at = text
            .find("\"version\"")
            .map_or(Location::line(1), |i| crate::text::location_of(&text, i));
        return Err(ParseError::syntax(
            at,
            format!("version {} is not supported (expected 1)", document.version),
        ));
    }
    let mut segments = Vec::with_capacity(document.cues.len().min(MAX_CUES));
    for (i, raw) in document.cues.iter().enumerate() {
        let (cue, location): (NativeCue, _) = parse_located(&text, raw)?;
        check_count(i + 1, Some(location), "cues")?;
        let what = |end: &str| format!("the {end} of cue {}", i + 1);
        segments.push(Segment {
            start_s: check_time(cue.start_s, Some(location), &what("start"))?,
            end_s: check_time(cue.end_s, Some(location), &what("end"))?,
            symbol: cue.symbol,
            origin: CueOrigin {
                line: location.line,
                entry: "cue",
                tier: None,
                index: i + 1,
            },
            column: location.column,
        });
    }
    let clip_end_s = segments.last().map(|s| s.end_s);
    Ok(Parsed {
        segments,
        clip_end_s,
        set: SetHint::Fixed(document.set),
        notes: Vec::new(),
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cue::Cue;

    #[test]
    fn round_trips() {
        let track = CueTrack::new(
            SymbolSet::Ipa,
            vec![
                Cue::new(0.0, 0.1, ""),
                Cue::new(0.1, 0.30000000000000004, "tʃ"),
                Cue::new(0.30000000000000004, 1.0 / 3.0, "a\"b"),
            ],
        )
        .unwrap();
        let json = to_json(&track);
        let parsed = parse(json.as_bytes()).unwrap();
        let (back, _) =
            crate::cue::assemble(SymbolSet::Ipa, parsed.segments, parsed.clip_end_s).unwrap();
        assert_eq!(back, track);
        assert_eq!(parsed.set, SetHint::Fixed(SymbolSet::Ipa));
    }

    #[test]
    fn rejects_unknown_fields_and_versions() {
        assert!(parse(br#"{"version": 1, "set": "ipa", "cues": [], "extra": 1}"#).is_err());
        assert!(parse(br#"{"version": 2, "set": "ipa", "cues": []}"#).is_err());
        assert!(parse(br#"{"version": 1, "set": "klingon", "cues": []}"#).is_err());
        let e = parse(b"{\"version\": 1, \"set\": \"ipa\", \"cues\": [\n {\"start_s\": 0, \"end_s\": 1, \"sym\": \"a\"}]}").unwrap_err();
        assert_eq!(e.location.map(|l| l.line), Some(2));
    }

    #[test]
    fn times_past_a_day_and_hostile_fields() {
        let e = parse(b"{\"version\": 1, \"set\": \"ipa\", \"cues\": [\n {\"start_s\": 0, \"end_s\": 1e9, \"symbol\": \"a\"}]}").unwrap_err();
        assert_eq!(e.location, Some(Location::at(2, 2)));
        assert!(
            e.kind
                .to_string()
                .contains("the end of cue 1 is at 1000000000 s"),
            "{}",
            e.kind
        );
        let e = parse("{\"version\": 1, \"set\": \"ipa\", \"cues\": [], \"\\u001b[31mxxxxxxxxxxxxxxxxxxxxxxxxxxxx\": 1}".as_bytes()).unwrap_err();
        let message = e.kind.to_string();
        assert!(
            !message.contains('\u{1b}') && message.contains("\\u{1b}[31m"),
            "{message}"
        );
        assert!(!message.contains(&"x".repeat(20)), "{message}");
        assert!(!message.contains("struct"), "{message}");
    }
}
