//! The viseme-map file (`assets/speech/*.ron`, `version: 1`): one symbol set onto
//! the 15 visemes, as a table of symbols and, for IPA, a feature chart with rules.

use std::collections::BTreeMap;

use mien_core::Viseme;
use serde::Deserialize;

use crate::ipa::{ConsonantFeatures, ConsonantRule, VowelFeatures, VowelRule};
use crate::symbol_set::SymbolSet;

/// A viseme spelled by its name in a map file (`"aa"`, `"PP"`, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct VisemeName(pub Viseme);

impl<'de> Deserialize<'de> for VisemeName {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        name.parse::<Viseme>()
            .map(VisemeName)
            .map_err(serde::de::Error::custom)
    }
}

/// How a symbol is normalised before it is looked up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
pub(crate) enum Case {
    /// As written.
    #[default]
    Exact,
    /// Upper-cased (`aa1` → `AA1`).
    Upper,
    /// Lower-cased.
    Lower,
}

/// The visemes one symbol maps to: one, several in sequence (a diphthong, split in
/// time), or none (the symbol takes the viseme of its neighbours).
pub(crate) type Targets = Vec<VisemeName>;

/// A parsed map file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct MapFile {
    /// The file format's version; must be 1.
    pub version: u32,
    /// The symbol set the file maps.
    pub set: SymbolSet,
    /// How symbols are normalised before lookup.
    #[serde(default)]
    pub case: Case,
    /// Whether trailing stress digits (0, 1, 2) are dropped before lookup.
    #[serde(default)]
    pub strip_stress: bool,
    /// The fraction of a cue's time the first viseme of a sequence takes (0..1).
    #[serde(default = "default_split_first")]
    pub split_first: f64,
    /// Symbols and their visemes.
    #[serde(default)]
    pub symbols: BTreeMap<String, Targets>,
    /// IPA only: the consonant chart.
    #[serde(default)]
    pub consonants: BTreeMap<String, ConsonantFeatures>,
    /// IPA only: the vowel chart.
    #[serde(default)]
    pub vowels: BTreeMap<String, VowelFeatures>,
    /// IPA only: consonant features onto visemes, first match wins.
    #[serde(default)]
    pub consonant_rules: Vec<ConsonantRule>,
    /// IPA only: vowel features onto visemes, first match wins.
    #[serde(default)]
    pub vowel_rules: Vec<VowelRule>,
}

fn default_split_first() -> f64 {
    0.6
}

/// Why a map file could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{file}: line {line}, column {column}: {message}")]
pub struct MapFileError {
    /// The file's name.
    pub file: String,
    /// The 1-based line.
    pub line: usize,
    /// The 1-based column.
    pub column: usize,
    /// What was wrong and what was expected.
    pub message: String,
}

impl MapFile {
    /// Parses and checks the map file `text`, named `file` in errors.
    pub(crate) fn parse(text: &str, file: &str) -> Result<MapFile, MapFileError> {
        let error = |line: usize, column: usize, message: String| MapFileError {
            file: file.to_owned(),
            line,
            column,
            message,
        };
        let map: MapFile = ron::from_str(text).map_err(|err| {
            error(
                err.span.start.line,
                err.span.start.col,
                err.code.to_string(),
            )
        })?;
        let at = |key: &str| {
            text.lines()
                .position(|l| l.contains(key))
                .map_or((1, 1), |i| (i + 1, 1))
        };
        if map.version != 1 {
            let (line, column) = at("version");
            return Err(error(
                line,
                column,
                format!("version {} is not supported (expected 1)", map.version),
            ));
        }
        if !(map.split_first > 0.0 && map.split_first < 1.0) {
            let (line, column) = at("split_first");
            return Err(error(
                line,
                column,
                format!("split_first {} must be between 0 and 1", map.split_first),
            ));
        }
        let has_chart = !(map.consonants.is_empty()
            && map.vowels.is_empty()
            && map.consonant_rules.is_empty()
            && map.vowel_rules.is_empty());
        if map.set != SymbolSet::Ipa && has_chart {
            let (line, column) = at("consonants");
            return Err(error(
                line,
                column,
                format!(
                    "a feature chart is only for the `ipa` set, not `{}`",
                    map.set
                ),
            ));
        }
        if map.set == SymbolSet::Ipa {
            for symbol in map.consonants.keys().chain(map.vowels.keys()) {
                if symbol.chars().count() != 1 {
                    let (line, column) = at(&format!("\"{symbol}\""));
                    return Err(error(
                        line,
                        column,
                        format!("chart symbol `{symbol}` must be one character"),
                    ));
                }
            }
        }
        Ok(map)
    }
}
