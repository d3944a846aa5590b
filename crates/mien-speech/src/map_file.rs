//! The viseme-map file (`assets/speech/*.ron`, `version: 1`): one symbol set onto
//! the 15 visemes, as a table of symbols and, for IPA, a feature chart with rules.

use std::collections::BTreeMap;
use std::fmt;

use mien_core::{LocatedError, Viseme, quote_token, ron_text};
use serde::Deserialize;
use serde::de::{self, MapAccess, Visitor};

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

/// A parsed map file, checked while it is read so that every fault is reported
/// at the value at fault.
#[derive(Debug, Clone)]
pub(crate) struct MapFile {
    /// The symbol set the file maps.
    pub set: SymbolSet,
    /// How symbols are normalised before lookup.
    pub case: Case,
    /// Whether trailing stress digits (0, 1, 2) are dropped for a symbol that has no
    /// row with its digit (`AH0` has one; `AH1` reads as `AH`).
    pub strip_stress: bool,
    /// The fraction of a cue's time the first viseme of a sequence takes (0..1).
    pub split_first: f64,
    /// Symbols and their visemes.
    pub symbols: BTreeMap<String, Targets>,
    /// IPA only: the consonant chart.
    pub consonants: BTreeMap<String, ConsonantFeatures>,
    /// IPA only: the vowel chart.
    pub vowels: BTreeMap<String, VowelFeatures>,
    /// IPA only: consonant features onto visemes, first match wins.
    pub consonant_rules: Vec<ConsonantRule>,
    /// IPA only: vowel features onto visemes, first match wins.
    pub vowel_rules: Vec<VowelRule>,
}

/// The fields of a map file, by the names the file writes.
#[derive(Deserialize, PartialEq, Eq, Clone, Copy)]
#[serde(field_identifier, rename_all = "snake_case")]
enum Field {
    Version,
    Set,
    Case,
    StripStress,
    SplitFirst,
    Symbols,
    Consonants,
    Vowels,
    ConsonantRules,
    VowelRules,
}

impl Field {
    /// Whether the field is part of the IPA feature chart.
    fn is_chart(self) -> bool {
        matches!(
            self,
            Field::Consonants | Field::Vowels | Field::ConsonantRules | Field::VowelRules
        )
    }
}

const FIELDS: &[&str] = &[
    "version",
    "set",
    "case",
    "strip_stress",
    "split_first",
    "symbols",
    "consonants",
    "vowels",
    "consonant_rules",
    "vowel_rules",
];

/// `split_first`: strictly between 0 and 1.
struct SplitFirst(f64);

impl<'de> Deserialize<'de> for SplitFirst {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = f64::deserialize(d)?;
        if v > 0.0 && v < 1.0 {
            Ok(SplitFirst(v))
        } else {
            Err(de::Error::custom(format!(
                "split_first {v} must be between 0 and 1"
            )))
        }
    }
}

/// A symbol of the feature chart: one character.
#[derive(PartialEq, Eq, PartialOrd, Ord)]
struct ChartSymbol(String);

impl<'de> Deserialize<'de> for ChartSymbol {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let symbol = String::deserialize(d)?;
        if symbol.chars().count() == 1 {
            Ok(ChartSymbol(symbol))
        } else {
            Err(de::Error::custom(format!(
                "chart symbol `{}` must be one character",
                quote_token(&symbol)
            )))
        }
    }
}

/// A chart keyed by its checked symbols.
fn chart<'de, A: MapAccess<'de>, T: Deserialize<'de>>(
    map: &mut A,
) -> Result<BTreeMap<String, T>, A::Error> {
    let chart: BTreeMap<ChartSymbol, T> = map.next_value()?;
    Ok(chart.into_iter().map(|(k, v)| (k.0, v)).collect())
}

/// The refusal of a feature chart in a file of another set than IPA.
fn chart_outside_ipa<E: de::Error>(set: SymbolSet) -> E {
    E::custom(format!(
        "a feature chart is only for the `ipa` set, not `{set}`"
    ))
}

impl<'de> Deserialize<'de> for MapFile {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_struct("map file", FIELDS, MapFileVisitor)
    }
}

struct MapFileVisitor;

impl<'de> Visitor<'de> for MapFileVisitor {
    type Value = MapFile;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a map file `(version: 1, set: …, …)`")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<MapFile, A::Error> {
        let mut seen: Vec<Field> = Vec::new();
        let mut version = false;
        let mut set: Option<SymbolSet> = None;
        let mut file = MapFile {
            set: SymbolSet::Ipa,
            case: Case::default(),
            strip_stress: false,
            split_first: 0.6,
            symbols: BTreeMap::new(),
            consonants: BTreeMap::new(),
            vowels: BTreeMap::new(),
            consonant_rules: Vec::new(),
            vowel_rules: Vec::new(),
        };
        let mut chart_seen = false;
        while let Some(field) = map.next_key::<Field>()? {
            if seen.contains(&field) {
                return Err(de::Error::custom(format!(
                    "duplicate field `{}`",
                    FIELDS[field as usize]
                )));
            }
            seen.push(field);
            match field {
                Field::Version => {
                    let v: u64 = map.next_value()?;
                    if v != 1 {
                        return Err(de::Error::custom(format!(
                            "version {v} is not supported (expected 1)"
                        )));
                    }
                    version = true;
                }
                Field::Set => {
                    let s: SymbolSet = map.next_value()?;
                    if s == SymbolSet::Viseme {
                        return Err(de::Error::custom(
                            "the `viseme` set maps onto itself and takes no map file",
                        ));
                    }
                    if chart_seen && s != SymbolSet::Ipa {
                        return Err(chart_outside_ipa(s));
                    }
                    set = Some(s);
                }
                Field::Case => file.case = map.next_value()?,
                Field::StripStress => file.strip_stress = map.next_value()?,
                Field::SplitFirst => file.split_first = map.next_value::<SplitFirst>()?.0,
                Field::Symbols => file.symbols = map.next_value()?,
                Field::Consonants => file.consonants = chart(&mut map)?,
                Field::Vowels => file.vowels = chart(&mut map)?,
                Field::ConsonantRules => file.consonant_rules = map.next_value()?,
                Field::VowelRules => file.vowel_rules = map.next_value()?,
            }
            if field.is_chart() && !file.is_chart_empty() {
                chart_seen = true;
                if let Some(s) = set.filter(|s| *s != SymbolSet::Ipa) {
                    return Err(chart_outside_ipa(s));
                }
            }
        }
        if !version {
            return Err(de::Error::missing_field("version"));
        }
        file.set = set.ok_or_else(|| de::Error::missing_field("set"))?;
        Ok(file)
    }
}

impl MapFile {
    /// Whether the file has no feature chart.
    fn is_chart_empty(&self) -> bool {
        self.consonants.is_empty()
            && self.vowels.is_empty()
            && self.consonant_rules.is_empty()
            && self.vowel_rules.is_empty()
    }

    /// Parses and checks the map file `text`, named `file` in errors.
    pub(crate) fn parse(text: &str, file: &str) -> Result<MapFile, LocatedError> {
        ron_text::parse(file, text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(text: &str) -> LocatedError {
        MapFile::parse(text, "m.ron").expect_err("the file should be refused")
    }

    #[test]
    fn semantic_faults_are_located_at_the_value() {
        let e = error("(\n set: \"rhubarb\",\n version: 2,\n)");
        assert_eq!(
            (e.line, e.message.as_str()),
            (3, "version 2 is not supported (expected 1)")
        );
        let e = error("(version: 1, set: \"rhubarb\",\n split_first: 1.5)");
        assert_eq!(e.line, 2, "{e}");
        assert!(e.message.contains("split_first 1.5"), "{e}");
        // The key `consonants` appears in a comment first: the fault is still found
        // at the chart, not at the first line that mentions it.
        let e = error(
            "// consonants are for ipa only\n(version: 1, set: \"rhubarb\",\n consonants: {\"p\": (Bilabial, Plosive)},\n)",
        );
        assert_eq!(e.line, 3, "{e}");
        assert!(
            e.message.contains("only for the `ipa` set, not `rhubarb`"),
            "{e}"
        );
        let e = error("(version: 1,\n consonants: {\"p\": (Bilabial, Plosive)},\n set: \"timit\")");
        assert_eq!(e.line, 3, "{e}");
        assert!(e.message.contains("not `timit`"), "{e}");
        let e =
            error("(version: 1, set: \"ipa\",\n vowels: {\n \"ab\": (Close, Front, Unrounded)})");
        assert_eq!(e.line, 3, "{e}");
        assert!(
            e.message
                .contains("chart symbol `ab` must be one character"),
            "{e}"
        );
        let e = error("(version: 1,\n set: \"viseme\")");
        assert_eq!(e.line, 2, "{e}");
        assert!(e.message.contains("maps onto itself"), "{e}");
        let e = error("(version: 1, set: \"rhubarb\", set: \"rhubarb\")");
        assert_eq!(e.message, "duplicate field `set`");
        assert_eq!(error("(version: 1)").message, "missing field `set`");
        let e = error("(set: \"rhubarb\", colour: 1)");
        assert!(e.message.starts_with("unknown field `colour`"), "{e}");
        assert!(!error("[]").message.contains("MapFile"));
    }

    #[test]
    fn a_map_file_without_a_chart_reads() {
        let map = MapFile::parse(
            "(version: 1, set: \"rhubarb\", case: Upper, symbols: {\"A\": [\"PP\"]})",
            "m.ron",
        )
        .unwrap();
        assert_eq!(map.set, SymbolSet::Rhubarb);
        assert_eq!(map.case, Case::Upper);
        assert_eq!(map.split_first, 0.6);
        assert!(map.is_chart_empty());
    }
}
