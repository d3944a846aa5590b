//! The importers, one module per format; each turns text into timed segments.

mod gentle;
mod moho;
mod native;
mod papagayo;
mod polly;
mod rhubarb_json;
mod rhubarb_tsv;
mod rhubarb_xml;
mod textgrid;
mod timit;

#[cfg(test)]
mod fuzz_tests;

use crate::cue::Segment;
use crate::error::ParseResult;
use crate::format::InputFormat;
use crate::import::ImportOptions;
use crate::symbol_set::SymbolSet;

pub use native::to_json as native_json;

/// How a format tells the symbol set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SetHint {
    /// The format has one set.
    Fixed(SymbolSet),
    /// One of these sets, told by the symbols (ties to the earlier).
    Detect(&'static [SymbolSet]),
}

/// What an importer read: entries in time order, the clip's end where the file
/// states it, the symbol set, and notes for the user.
#[derive(Debug, Clone)]
pub(crate) struct Parsed {
    pub segments: Vec<Segment>,
    pub clip_end_s: Option<f64>,
    pub set: SetHint,
    pub notes: Vec<String>,
    /// The frame rate the file's times are counted in, for formats that count frames.
    pub frame_rate: Option<f64>,
}

/// Phoneme sets a TextGrid or similar may hold.
pub(crate) const PHONEMIC: &[SymbolSet] = &[SymbolSet::Arpabet, SymbolSet::Ipa, SymbolSet::Timit];

/// The words of a TextGrid's word tier, `None` when it has none.
pub(crate) fn textgrid_words(bytes: &[u8]) -> ParseResult<Option<Vec<crate::Word>>> {
    textgrid::words(bytes)
}

/// Reads `bytes` as `format`.
pub(crate) fn parse(
    format: InputFormat,
    bytes: &[u8],
    options: &ImportOptions,
) -> ParseResult<Parsed> {
    match format {
        InputFormat::TextGrid => textgrid::parse(bytes, options.tier.as_deref()),
        InputFormat::Timit => timit::parse(bytes, options.audio.map(|a| a.sample_rate_hz)),
        InputFormat::Gentle => gentle::parse(bytes),
        InputFormat::RhubarbTsv => rhubarb_tsv::parse(bytes),
        InputFormat::RhubarbXml => rhubarb_xml::parse(bytes),
        InputFormat::RhubarbJson => rhubarb_json::parse(bytes),
        InputFormat::Polly => polly::parse(bytes, options.audio.map(|a| a.duration_s)),
        InputFormat::Papagayo => papagayo::parse(bytes, options.tier.as_deref(), options.fps),
        InputFormat::Moho => moho::parse(bytes, options.fps.or(options.default_fps)),
        InputFormat::Native => native::parse(bytes),
    }
}

/// Converts a serde_json error into a located syntax error, its quotes of the input
/// escaped and cut.
pub(crate) fn json_error(err: &serde_json::Error) -> crate::error::ParseError {
    let full = err.to_string();
    let message = crate::quoted::tidy(crate::quoted::without_position(&full));
    let location = crate::error::Location::at(err.line().max(1), err.column().max(1));
    match err.classify() {
        serde_json::error::Category::Eof => crate::error::ParseError::syntax(
            location,
            format!("the JSON ends early (truncated?): {message}"),
        ),
        _ => crate::error::ParseError::syntax(location, message),
    }
}

/// Parses `text` as a whole JSON document of type `T`, after checking its nesting.
pub(crate) fn parse_document<'a, T: serde::Deserialize<'a>>(text: &'a str) -> ParseResult<T> {
    crate::nesting::check_json(text)?;
    serde_json::from_str(text).map_err(|e| json_error(&e))
}

/// Parses the JSON value `raw`, a slice of `text`, as `T`, reporting errors at
/// their place in `text`; returns the value and where it starts.
pub(crate) fn parse_located<T: serde::de::DeserializeOwned>(
    text: &str,
    raw: &serde_json::value::RawValue,
) -> ParseResult<(T, crate::error::Location)> {
    let slice = raw.get();
    let offset = (slice.as_ptr() as usize).saturating_sub(text.as_ptr() as usize);
    let base = crate::text::location_of(text, offset);
    serde_json::from_str::<T>(slice)
        .map(|value| (value, base))
        .map_err(|err| {
            let mut located = json_error(&err);
            if let Some(location) = located.location.as_mut() {
                if location.line == 1 {
                    location.column =
                        Some(base.column.unwrap_or(1) + location.column.unwrap_or(1) - 1);
                }
                location.line += base.line - 1;
            }
            located
        })
}
