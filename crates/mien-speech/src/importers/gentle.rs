//! Gentle's alignment JSON: words with `start`/`end` in seconds and phones with only
//! a `duration`, so a phone starts where the previous one (or its word) ends.
//! Phones are lowercase ARPAbet with a word-position suffix `_B`, `_I`, `_E` or `_S`,
//! which is dropped. Words Gentle could not align (no times) are skipped.

use serde::Deserialize;
use serde_json::value::RawValue;

use mien_core::quote_token;

use crate::bounds::{check_count, check_time};
use crate::cue::{CueOrigin, Segment};
use crate::error::{Location, ParseError, ParseResult};
use crate::importers::{Parsed, SetHint, parse_document, parse_located};
use crate::symbol_set::SymbolSet;
use crate::text::{Fallback, decode};

/// Phone times are rounded to 10 ms by Gentle; a last phone ending within half
/// of that of its word's end ends with the word.
const ROUNDING_S: f64 = 0.005;

/// How many of the words Gentle did not align the note names.
const SKIPPED_SHOWN: usize = 10;

#[derive(Deserialize)]
#[serde(expecting = "a Gentle JSON object with `words`")]
struct Document<'a> {
    #[serde(borrow)]
    words: Vec<&'a RawValue>,
}

#[derive(Deserialize)]
#[serde(expecting = "a word object")]
struct Word {
    #[serde(default)]
    case: Option<String>,
    #[serde(default)]
    word: Option<String>,
    #[serde(default)]
    start: Option<f64>,
    #[serde(default)]
    end: Option<f64>,
    #[serde(default)]
    phones: Option<Vec<Phone>>,
}

#[derive(Deserialize)]
#[serde(expecting = "a phone object with `duration` and `phone`")]
struct Phone {
    duration: f64,
    phone: String,
}

/// The phone without its position suffix, upper-cased as ARPAbet.
fn phone_symbol(phone: &str) -> String {
    let bare = match phone.rsplit_once('_') {
        Some((base, "B" | "I" | "E" | "S")) => base,
        _ => phone,
    };
    bare.to_uppercase()
}

/// Reads Gentle's JSON.
pub(crate) fn parse(bytes: &[u8]) -> ParseResult<Parsed> {
    let text = decode(bytes, Fallback::None)?;
    let document: Document = parse_document(&text)?;
    let mut segments = Vec::new();
    let mut skipped = Vec::new();
    for raw in &document.words {
        let (word, location): (Word, Location) = parse_located(&text, raw)?;
        let name = quote_token(word.word.as_deref().unwrap_or_default());
        let aligned = word.case.as_deref().is_none_or(|c| c == "success");
        let (Some(start), Some(end), Some(phones), true) =
            (word.start, word.end, word.phones, aligned)
        else {
            skipped.push(name);
            continue;
        };
        let word_time = |t: f64, which: &str| {
            check_time(t, Some(location), &format!("the {which} of word `{name}`"))
        };
        let mut at = word_time(start, "start")?;
        let end = word_time(end, "end")?;
        let count = phones.len();
        for (i, phone) in phones.into_iter().enumerate() {
            if !(phone.duration.is_finite() && phone.duration >= 0.0) {
                return Err(ParseError::timing(
                    Some(location),
                    format!(
                        "phone {} of word `{name}` has duration {}, expected a length ≥ 0 in seconds",
                        i + 1,
                        phone.duration
                    ),
                ));
            }
            let mut phone_end = check_time(
                at + phone.duration,
                Some(location),
                &format!("the end of phone {} of word `{name}`", i + 1),
            )?;
            check_count(segments.len() + 1, Some(location), "phones")?;
            if i + 1 == count && (phone_end - end).abs() <= ROUNDING_S {
                phone_end = end;
            }
            segments.push(Segment {
                start_s: at,
                end_s: phone_end,
                symbol: phone_symbol(&phone.phone),
                origin: CueOrigin {
                    line: location.line,
                    entry: "phone",
                    tier: Some(format!("word `{name}`")),
                    index: i + 1,
                },
                column: location.column,
            });
            at = phone_end;
        }
    }
    let notes = if skipped.is_empty() {
        Vec::new()
    } else {
        let shown = skipped.len().min(SKIPPED_SHOWN);
        let more = if skipped.len() > shown { " …" } else { "" };
        vec![format!(
            "skipped {} word(s) Gentle did not align: {}{more}",
            skipped.len(),
            skipped[..shown].join(" ")
        )]
    };
    Ok(Parsed {
        segments,
        clip_end_s: None,
        set: SetHint::Fixed(SymbolSet::Arpabet),
        notes,
        frame_rate: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const THE: &str = r#"{"transcript": "the birch", "words": [
  { "alignedWord": "the", "case": "success", "end": 0.5900000000000001, "endOffset": 3,
    "phones": [ { "duration": 0.17, "phone": "dh_B" }, { "duration": 0.08, "phone": "iy_E" } ],
    "start": 0.34, "startOffset": 0, "word": "the" },
  { "case": "not-found-in-audio", "word": "birch", "startOffset": 4, "endOffset": 9 }
]}"#;

    #[test]
    fn phones_take_cumulative_times_within_words() {
        let parsed = parse(THE.as_bytes()).unwrap();
        let got: Vec<(f64, f64, &str)> = parsed
            .segments
            .iter()
            .map(|s| (s.start_s, s.end_s, s.symbol.as_str()))
            .collect();
        assert_eq!(got, [(0.34, 0.51, "DH"), (0.51, 0.5900000000000001, "IY")]);
        assert!(parsed.notes[0].contains("birch"));
        assert_eq!(parsed.segments[0].origin.line, 2);
    }

    #[test]
    fn suffixes_and_errors() {
        assert_eq!(phone_symbol("ah_S"), "AH");
        assert_eq!(phone_symbol("oov"), "OOV");
        assert!(parse(THE.replace("0.17", "-0.17").as_bytes()).is_err());
        assert!(
            parse(
                THE.replace("\"duration\": 0.08", "\"duration\": \"x\"")
                    .as_bytes()
            )
            .is_err()
        );
        assert!(parse(b"{\"words\": 3}").is_err());
    }

    #[test]
    fn times_past_a_day_are_refused() {
        let e = parse(THE.replace("\"start\": 0.34", "\"start\": 1e9").as_bytes()).unwrap_err();
        assert_eq!(e.location.map(|l| l.line), Some(2));
        assert_eq!(
            e.kind.to_string(),
            "the start of word `the` is at 1000000000 s, past the limit of 24 hours (86400 s) for any time"
        );
        let e = parse(THE.replace("0.17", "86400").as_bytes()).unwrap_err();
        assert!(
            e.kind.to_string().contains("phone 1 of word `the`"),
            "{}",
            e.kind
        );
        let many: Vec<String> = (0..30).map(|i| format!("{{\"word\": \"w{i}\"}}")).collect();
        let parsed = parse(format!("{{\"words\": [{}]}}", many.join(",")).as_bytes()).unwrap();
        assert!(
            parsed.notes[0].starts_with("skipped 30 word(s)"),
            "{}",
            parsed.notes[0]
        );
        assert!(parsed.notes[0].ends_with("w9 …"), "{}", parsed.notes[0]);
    }
}
