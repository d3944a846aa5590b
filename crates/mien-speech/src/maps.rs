//! The viseme maps of every symbol set, and mapping a cue track onto visemes.

use std::collections::BTreeMap;
use std::fmt;
use std::sync::OnceLock;

use mien_core::{LocatedError, Viseme};

use crate::cue::{CueOrigin, CueTrack};
use crate::import::Imported;
use crate::ipa::IpaChart;
use crate::map_file::{Case, MapFile};
use crate::symbol_set::SymbolSet;
use crate::viseme_track::{VisemeCue, VisemeTrack};

/// The built-in map files, embedded from `assets/speech/`.
const BUILTIN: [(&str, &str); 6] = [
    (
        "assets/speech/arpabet.ron",
        include_str!("../../../assets/speech/arpabet.ron"),
    ),
    (
        "assets/speech/ipa.ron",
        include_str!("../../../assets/speech/ipa.ron"),
    ),
    (
        "assets/speech/timit.ron",
        include_str!("../../../assets/speech/timit.ron"),
    ),
    (
        "assets/speech/rhubarb.ron",
        include_str!("../../../assets/speech/rhubarb.ron"),
    ),
    (
        "assets/speech/polly.ron",
        include_str!("../../../assets/speech/polly.ron"),
    ),
    (
        "assets/speech/preston_blair.ron",
        include_str!("../../../assets/speech/preston_blair.ron"),
    ),
];

/// One set's symbol table.
#[derive(Debug, Clone)]
struct Table {
    case: Case,
    strip_stress: bool,
    split_first: f64,
    symbols: BTreeMap<String, Vec<Viseme>>,
}

impl Table {
    /// `symbol` in the table's case.
    fn cased(&self, symbol: &str) -> String {
        match self.case {
            Case::Exact => symbol.to_owned(),
            Case::Upper => symbol.to_uppercase(),
            Case::Lower => symbol.to_lowercase(),
        }
    }

    fn normalize(&self, symbol: &str) -> String {
        let mut s = self.cased(symbol);
        if self.strip_stress {
            let kept = s.trim_end_matches(['0', '1', '2']).len();
            if kept > 0 {
                s.truncate(kept);
            }
        }
        s
    }

    /// The visemes of `symbol`: a row for it with its stress digit (`AH0`, the
    /// unstressed schwa), else the row of the symbol without it.
    fn get(&self, symbol: &str) -> Option<&Vec<Viseme>> {
        self.symbols
            .get(&self.cased(symbol))
            .or_else(|| self.symbols.get(&self.normalize(symbol)))
    }

    /// The longest known symbol that `symbol` starts with, shorter than all of it.
    fn longest_prefix(&self, symbol: &str) -> Option<(&str, &Vec<Viseme>)> {
        let normalized = self.normalize(symbol);
        let ends: Vec<usize> = normalized.char_indices().map(|(i, _)| i).skip(1).collect();
        ends.into_iter()
            .rev()
            .find_map(|end| self.symbols.get_key_value(&normalized[..end]))
            .map(|(k, v)| (k.as_str(), v))
    }
}

/// How one symbol maps: its visemes (empty: takes its context) and, when the
/// symbol is not in its set, how the visemes were guessed.
#[derive(Debug, Clone, PartialEq)]
struct Resolution {
    visemes: Vec<Viseme>,
    split_first: f64,
    guess: Option<String>,
}

/// A symbol that is not in its set, and the visemes it was mapped to instead.
#[derive(Debug, Clone, PartialEq)]
pub struct UnknownSymbol {
    /// The symbol as written.
    pub symbol: String,
    /// The set it was looked up in.
    pub set: SymbolSet,
    /// Where it came from.
    pub origin: Option<CueOrigin>,
    /// The cue's start in seconds.
    pub start_s: f64,
    /// The cue's end in seconds.
    pub end_s: f64,
    /// The visemes it was mapped to.
    pub visemes: Vec<Viseme>,
    /// How they were chosen.
    pub reason: String,
}

impl UnknownSymbol {
    /// The message, saying where the symbol first is and, when it is there `more`
    /// times again, so; `varies` when those map to other visemes (a symbol with no
    /// shape of its own takes its neighbours').
    fn describe(&self, f: &mut dyn fmt::Write, more: usize, varies: bool) -> fmt::Result {
        write!(
            f,
            "unknown {} symbol `{}` (",
            self.set,
            mien_core::quote_token(&self.symbol)
        )?;
        if let Some(origin) = &self.origin {
            if let Some(tier) = &origin.tier {
                write!(f, "tier `{}`, ", mien_core::quote_token(tier))?;
            }
            write!(
                f,
                "{} {}, line {}, ",
                origin.entry, origin.index, origin.line
            )?;
        }
        write!(
            f,
            "{}–{}",
            mien_core::seconds(self.start_s),
            mien_core::seconds(self.end_s)
        )?;
        if more > 0 {
            let cues = if more == 1 { "cue" } else { "cues" };
            write!(f, ", and {more} more {cues}")?;
        }
        let names: Vec<&str> = self.visemes.iter().map(|v| v.name()).collect();
        write!(f, "): {}; mapped to {}", self.reason, names.join(" "))?;
        if varies {
            write!(f, " there, elsewhere as its neighbours")?;
        }
        Ok(())
    }
}

impl fmt::Display for UnknownSymbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.describe(f, 0, false)
    }
}

/// A viseme track and the symbols that had to be guessed on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Mapped {
    /// The timed visemes, covering the same clip as the cue track.
    pub track: VisemeTrack,
    /// The symbols not in their set, in time order.
    pub unknown: Vec<UnknownSymbol>,
}

impl Mapped {
    /// One warning per unknown symbol, in the order first met: where it first is and
    /// how many more cues have it (a file written in another notation would
    /// otherwise warn once per cue).
    pub fn warnings(&self) -> Vec<String> {
        // Each group's place in `groups`, by symbol and reason: a track of two million
        // distinct unknown symbols groups in n log n, not n².
        let mut place: BTreeMap<(&str, &str), usize> = BTreeMap::new();
        let mut groups: Vec<(&UnknownSymbol, usize, bool)> = Vec::new();
        for unknown in &self.unknown {
            let key = (unknown.symbol.as_str(), unknown.reason.as_str());
            match place.get(&key) {
                Some(&g) => {
                    let (first, more, varies) = &mut groups[g];
                    *more += 1;
                    *varies |= first.visemes != unknown.visemes;
                }
                None => {
                    place.insert(key, groups.len());
                    groups.push((unknown, 0, false));
                }
            }
        }
        groups
            .into_iter()
            .map(|(first, more, varies)| {
                let mut text = String::new();
                // Writing to a String cannot fail.
                let _ = first.describe(&mut text, more, varies);
                text
            })
            .collect()
    }
}

/// The maps of every symbol set onto the 15 visemes.
#[derive(Debug, Clone)]
pub struct VisemeMaps {
    tables: BTreeMap<SymbolSet, Table>,
    ipa: IpaChart,
}

impl VisemeMaps {
    /// The built-in maps (the files under `assets/speech/`).
    pub fn builtin() -> &'static VisemeMaps {
        static MAPS: OnceLock<VisemeMaps> = OnceLock::new();
        MAPS.get_or_init(|| {
            let mut maps = VisemeMaps {
                tables: BTreeMap::new(),
                ipa: IpaChart::default(),
            };
            for (file, text) in BUILTIN {
                // The embedded files are checked by this crate's tests.
                if let Ok(map) = MapFile::parse(text, file) {
                    maps.install(map);
                }
            }
            maps
        })
    }

    /// These maps with the map file `text` (named `file` in errors) in place of the
    /// built-in map of its set; returns the set it replaced too.
    pub fn with_map_file(
        mut self,
        text: &str,
        file: &str,
    ) -> Result<(VisemeMaps, SymbolSet), LocatedError> {
        let map = MapFile::parse(text, file)?;
        let set = map.set;
        self.install(map);
        Ok((self, set))
    }

    fn install(&mut self, map: MapFile) {
        let table = Table {
            case: map.case,
            strip_stress: map.strip_stress,
            split_first: map.split_first,
            symbols: map
                .symbols
                .into_iter()
                .map(|(k, v)| (k, v.into_iter().map(|n| n.0).collect()))
                .collect(),
        };
        if map.set == SymbolSet::Ipa {
            self.ipa = IpaChart {
                consonants: map.consonants,
                vowels: map.vowels,
                consonant_rules: map.consonant_rules,
                vowel_rules: map.vowel_rules,
            };
        }
        self.tables.insert(map.set, table);
    }

    /// The IPA chart in use.
    #[cfg(test)]
    pub(crate) fn ipa_chart(&self) -> &IpaChart {
        &self.ipa
    }

    /// Whether `symbol` is a symbol of `set` (silence, the empty symbol, is in every set).
    pub fn knows(&self, set: SymbolSet, symbol: &str) -> bool {
        self.resolve(set, symbol).guess.is_none()
    }

    /// The visemes `symbol` of `set` shows (empty: it takes its neighbours' viseme),
    /// and how they were guessed when the symbol is not in the set.
    pub fn visemes_of(&self, set: SymbolSet, symbol: &str) -> (Vec<Viseme>, Option<String>) {
        let resolution = self.resolve(set, symbol);
        (resolution.visemes, resolution.guess)
    }

    fn split_first(&self, set: SymbolSet) -> f64 {
        self.tables.get(&set).map_or(0.6, |t| t.split_first)
    }

    fn resolve(&self, set: SymbolSet, symbol: &str) -> Resolution {
        let split_first = self.split_first(set);
        let known = |visemes: Vec<Viseme>| Resolution {
            visemes,
            split_first,
            guess: None,
        };
        let guessed = |visemes: Vec<Viseme>, guess: String| Resolution {
            visemes,
            split_first,
            guess: Some(guess),
        };
        let symbol = symbol.trim();
        if symbol.is_empty() {
            return known(vec![Viseme::Sil]);
        }
        if set == SymbolSet::Viseme {
            if let Some(v) = Viseme::from_name(symbol) {
                return known(vec![v]);
            }
            if let Some(v) = Viseme::ALL
                .into_iter()
                .find(|v| v.name().eq_ignore_ascii_case(symbol))
            {
                return guessed(vec![v], format!("read as the viseme `{}`", v.name()));
            }
            return guessed(vec![Viseme::Sil], "not a viseme name".into());
        }
        let table = self.tables.get(&set);
        if let Some(visemes) = table.and_then(|t| t.get(symbol)) {
            return known(visemes.clone());
        }
        if set == SymbolSet::Ipa {
            if let Some(reading) = self.ipa.read(symbol) {
                return match reading.note {
                    None => known(reading.visemes),
                    Some(note) => guessed(reading.visemes, note),
                };
            }
        } else if let Some((prefix, visemes)) = table.and_then(|t| t.longest_prefix(symbol)) {
            return guessed(
                visemes.clone(),
                format!(
                    "not in the set; mapped by its first phoneme `{}`",
                    mien_core::quote_token(prefix)
                ),
            );
        }
        for other in [SymbolSet::Arpabet, SymbolSet::Ipa] {
            if other == set || !set.is_phonemic() {
                continue;
            }
            if other == SymbolSet::Ipa {
                if let Some(reading) = self.ipa.read(symbol) {
                    return guessed(reading.visemes, "not in the set; read as IPA".into());
                }
            } else if let Some(visemes) = self.tables.get(&other).and_then(|t| t.get(symbol)) {
                return guessed(visemes.clone(), format!("not in the set; read as {other}"));
            }
        }
        guessed(vec![Viseme::Sil], "no known phoneme or shape in it".into())
    }

    /// Maps an imported track onto visemes, naming each unknown symbol's origin.
    pub fn map(&self, imported: &Imported) -> Mapped {
        self.map_track(&imported.track, &imported.origins)
    }

    /// Maps `track` onto visemes; `origins[i]` (if present) says where cue `i` came from.
    pub fn map_track(&self, track: &CueTrack, origins: &[Option<CueOrigin>]) -> Mapped {
        let set = track.set();
        let resolutions: Vec<Resolution> = track
            .cues()
            .iter()
            .map(|cue| self.resolve(set, &cue.symbol))
            .collect();
        let resolved = resolve_context(&resolutions);
        let mut cues = Vec::with_capacity(track.cues().len());
        let mut unknown = Vec::new();
        for (i, (cue, visemes)) in track.cues().iter().zip(&resolved).enumerate() {
            let resolution = &resolutions[i];
            if let Some(reason) = &resolution.guess {
                unknown.push(UnknownSymbol {
                    symbol: cue.symbol.clone(),
                    set,
                    origin: origins.get(i).cloned().flatten(),
                    start_s: cue.start_s,
                    end_s: cue.end_s,
                    visemes: visemes.clone(),
                    reason: reason.clone(),
                });
            }
            split(
                cue.start_s,
                cue.end_s,
                visemes,
                resolution.split_first,
                &mut cues,
            );
        }
        Mapped {
            track: VisemeTrack::from_contiguous(cues),
            unknown,
        }
    }
}

/// Gives every context-taking cue (no visemes of its own) the first viseme of the
/// next cue that has one and is not silence, else the last of the previous such
/// cue, else silence.
fn resolve_context(resolutions: &[Resolution]) -> Vec<Vec<Viseme>> {
    let own = |r: &Resolution| -> Option<Viseme> {
        match r.visemes.as_slice() {
            [] | [Viseme::Sil] => None,
            v => Some(v[0]),
        }
    };
    resolutions
        .iter()
        .enumerate()
        .map(|(i, r)| {
            if !r.visemes.is_empty() {
                return r.visemes.clone();
            }
            let next = resolutions[i + 1..]
                .iter()
                .take_while(|r| r.visemes.is_empty() || r.visemes != [Viseme::Sil])
                .find_map(own);
            let previous = || {
                resolutions[..i]
                    .iter()
                    .rev()
                    .take_while(|r| r.visemes.is_empty() || r.visemes != [Viseme::Sil])
                    .find_map(|r| r.visemes.last().copied().filter(|v| *v != Viseme::Sil))
            };
            vec![next.or_else(previous).unwrap_or(Viseme::Sil)]
        })
        .collect()
}

/// Splits `[start, end]` over `visemes`: the first takes `split_first` of it, the
/// others share the rest equally.
fn split(start: f64, end: f64, visemes: &[Viseme], split_first: f64, out: &mut Vec<VisemeCue>) {
    let n = visemes.len();
    if n <= 1 {
        out.push(VisemeCue {
            start_s: start,
            end_s: end,
            viseme: visemes.first().copied().unwrap_or(Viseme::Sil),
        });
        return;
    }
    let length = end - start;
    let first_end = start + length * split_first;
    let rest = (end - first_end) / (n - 1) as f64;
    let mut from = start;
    for (k, &viseme) in visemes.iter().enumerate() {
        let to = if k + 1 == n {
            end
        } else {
            first_end + rest * k as f64
        };
        out.push(VisemeCue {
            start_s: from,
            end_s: to,
            viseme,
        });
        from = to;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cue::Cue;

    #[test]
    fn builtin_files_parse() {
        for (file, text) in BUILTIN {
            MapFile::parse(text, file).unwrap_or_else(|e| panic!("{e}"));
        }
        let maps = VisemeMaps::builtin();
        for set in SymbolSet::ALL {
            if set != SymbolSet::Viseme {
                assert!(maps.tables.contains_key(&set), "{set}");
            }
        }
    }

    #[test]
    fn every_set_reaches_visemes() {
        let maps = VisemeMaps::builtin();
        let check = |set, symbol: &str, names: &[&str]| {
            let (visemes, guess) = maps.visemes_of(set, symbol);
            let got: Vec<&str> = visemes.iter().map(|v| v.name()).collect();
            assert_eq!(got, names, "{set} {symbol}");
            assert!(guess.is_none(), "{set} {symbol}: {guess:?}");
        };
        check(SymbolSet::Arpabet, "AA1", &["aa"]);
        check(SymbolSet::Arpabet, "ay2", &["aa", "ih"]);
        check(SymbolSet::Arpabet, "M", &["PP"]);
        check(SymbolSet::Arpabet, "", &["sil"]);
        check(SymbolSet::Timit, "bcl", &["PP"]);
        check(SymbolSet::Timit, "h#", &["sil"]);
        check(SymbolSet::Timit, "ax-h", &["E"]);
        check(SymbolSet::Arpabet, "AH0", &["E"]);
        check(SymbolSet::Arpabet, "ah1", &["aa"]);
        check(SymbolSet::Rhubarb, "G", &["FF"]);
        check(SymbolSet::Polly, "S", &["CH"]);
        check(SymbolSet::Polly, "s", &["SS"]);
        check(SymbolSet::PrestonBlair, "MBP", &["PP"]);
        check(SymbolSet::PrestonBlair, "rest", &["sil"]);
        check(SymbolSet::Ipa, "tʃ", &["CH"]);
        check(SymbolSet::Viseme, "kk", &["kk"]);
    }

    /// The same sound shows the same visemes whichever notation an aligner writes
    /// it in: each ARPAbet and TIMIT phone as its IPA equivalent through the chart.
    #[test]
    fn arpabet_and_timit_show_what_their_ipa_shows() {
        let maps = VisemeMaps::builtin();
        let shows = |set, symbol: &str| {
            let (visemes, guess) = maps.visemes_of(set, symbol);
            assert!(guess.is_none(), "{set} {symbol}: {guess:?}");
            visemes
        };
        let arpabet = [
            ("AA1", "ɑ"),
            ("AE1", "æ"),
            ("AH1", "ʌ"),
            ("AH2", "ʌ"),
            ("AH0", "ə"),
            ("AO1", "ɔ"),
            ("AW1", "aʊ"),
            ("AY1", "aɪ"),
            ("EH1", "ɛ"),
            ("ER1", "ɝ"),
            ("EY1", "eɪ"),
            ("IH1", "ɪ"),
            ("IY1", "i"),
            ("OW1", "oʊ"),
            ("OY1", "ɔɪ"),
            ("UH1", "ʊ"),
            ("UW1", "u"),
            ("B", "b"),
            ("P", "p"),
            ("M", "m"),
            ("F", "f"),
            ("V", "v"),
            ("TH", "θ"),
            ("DH", "ð"),
            ("T", "t"),
            ("D", "d"),
            ("N", "n"),
            ("L", "l"),
            ("K", "k"),
            ("G", "ɡ"),
            ("NG", "ŋ"),
            ("CH", "tʃ"),
            ("JH", "dʒ"),
            ("SH", "ʃ"),
            ("ZH", "ʒ"),
            ("S", "s"),
            ("Z", "z"),
            ("R", "ɹ"),
            ("W", "w"),
            ("Y", "j"),
            ("HH", "h"),
            ("AX", "ə"),
            ("AXR", "ɚ"),
            ("IX", "ɨ"),
            ("UX", "ʉ"),
            ("DX", "ɾ"),
            ("EL", "l̩"),
            ("EM", "m̩"),
            ("EN", "n̩"),
            ("Q", "ʔ"),
            ("WH", "ʍ"),
        ];
        let timit = [
            ("iy", "i"),
            ("ih", "ɪ"),
            ("eh", "ɛ"),
            ("ey", "eɪ"),
            ("ae", "æ"),
            ("aa", "ɑ"),
            ("aw", "aʊ"),
            ("ay", "aɪ"),
            ("ah", "ʌ"),
            ("ao", "ɔ"),
            ("oy", "ɔɪ"),
            ("ow", "oʊ"),
            ("uh", "ʊ"),
            ("uw", "u"),
            ("ux", "ʉ"),
            ("er", "ɝ"),
            ("ax", "ə"),
            ("ix", "ɨ"),
            ("axr", "ɚ"),
            ("ax-h", "ə"),
            ("b", "b"),
            ("bcl", "b"),
            ("p", "p"),
            ("pcl", "p"),
            ("d", "d"),
            ("dcl", "d"),
            ("t", "t"),
            ("tcl", "t"),
            ("g", "ɡ"),
            ("gcl", "ɡ"),
            ("k", "k"),
            ("kcl", "k"),
            ("dx", "ɾ"),
            ("q", "ʔ"),
            ("jh", "dʒ"),
            ("ch", "tʃ"),
            ("s", "s"),
            ("sh", "ʃ"),
            ("z", "z"),
            ("zh", "ʒ"),
            ("f", "f"),
            ("th", "θ"),
            ("v", "v"),
            ("dh", "ð"),
            ("m", "m"),
            ("n", "n"),
            ("ng", "ŋ"),
            ("em", "m̩"),
            ("en", "n̩"),
            ("eng", "ŋ̍"),
            ("l", "l"),
            ("r", "ɹ"),
            ("w", "w"),
            ("y", "j"),
            ("hh", "h"),
            ("hv", "ɦ"),
            ("el", "l̩"),
        ];
        for (set, pairs) in [
            (SymbolSet::Arpabet, &arpabet[..]),
            (SymbolSet::Timit, &timit[..]),
        ] {
            for (symbol, ipa) in pairs {
                assert_eq!(
                    shows(set, symbol),
                    shows(SymbolSet::Ipa, ipa),
                    "{set} {symbol} against IPA {ipa}"
                );
            }
        }
    }

    #[test]
    fn unknown_symbols_are_guessed_sensibly() {
        let maps = VisemeMaps::builtin();
        let (visemes, guess) = maps.visemes_of(SymbolSet::Arpabet, "PT");
        assert_eq!(visemes, [Viseme::PP]);
        assert!(guess.unwrap().contains("`P`"));
        let (visemes, guess) = maps.visemes_of(SymbolSet::Arpabet, "ʃ");
        assert_eq!(visemes, [Viseme::CH]);
        assert!(guess.unwrap().contains("IPA"));
        let (visemes, guess) = maps.visemes_of(SymbolSet::Rhubarb, "Q");
        assert_eq!(visemes, [Viseme::Sil]);
        assert!(guess.is_some());
        let (visemes, guess) = maps.visemes_of(SymbolSet::Ipa, "AA1");
        assert_eq!(visemes, [Viseme::Aa]);
        assert!(guess.unwrap().contains("arpabet"));
        assert!(!maps.knows(SymbolSet::Viseme, "AA"));
        assert!(maps.knows(SymbolSet::Viseme, "aa"));
    }

    #[test]
    fn maps_tracks_with_context_and_diphthong_splits() {
        let maps = VisemeMaps::builtin();
        let track = CueTrack::new(
            SymbolSet::Arpabet,
            vec![
                Cue::new(0.0, 0.1, ""),
                Cue::new(0.1, 0.2, "HH"),
                Cue::new(0.2, 0.7, "AY1"),
                Cue::new(0.7, 0.8, "HH"),
                Cue::new(0.8, 1.0, "PT"),
            ],
        )
        .unwrap();
        let origins = vec![
            None,
            None,
            None,
            None,
            Some(CueOrigin {
                line: 9,
                entry: "interval",
                tier: Some("phones".into()),
                index: 5,
            }),
        ];
        let mapped = maps.map_track(&track, &origins);
        let got: Vec<(f64, f64, &str)> = mapped
            .track
            .cues()
            .iter()
            .map(|c| {
                (
                    (c.start_s * 1e9).round() / 1e9,
                    (c.end_s * 1e9).round() / 1e9,
                    c.viseme.name(),
                )
            })
            .collect();
        assert_eq!(
            got,
            [
                (0.0, 0.1, "sil"),
                (0.1, 0.2, "aa"),
                (0.2, 0.5, "aa"),
                (0.5, 0.7, "ih"),
                (0.7, 0.8, "PP"),
                (0.8, 1.0, "PP"),
            ]
        );
        assert_eq!(mapped.unknown.len(), 1);
        let message = mapped.unknown[0].to_string();
        assert!(
            message.contains("`PT`") && message.contains("phones") && message.contains("line 9"),
            "{message}"
        );
    }

    #[test]
    fn a_repeated_unknown_symbol_warns_once() {
        let maps = VisemeMaps::builtin();
        // X-SAMPA's schwa `@` in an IPA file, three times; a `§` with it once.
        let symbols = ["@", "a", "@", "§", "i", "@"];
        let cues = symbols
            .iter()
            .enumerate()
            .map(|(i, s)| Cue::new(i as f64 * 0.1, (i + 1) as f64 * 0.1, *s))
            .collect();
        let track = CueTrack::new(SymbolSet::Ipa, cues).unwrap();
        let mapped = maps.map_track(&track, &[]);
        assert_eq!(mapped.unknown.len(), 4);
        let warnings = mapped.warnings();
        assert_eq!(warnings.len(), 2, "{warnings:?}");
        assert!(
            warnings[0].starts_with("unknown ipa symbol `@` (0 s–0.1 s, and 2 more cues): "),
            "{}",
            warnings[0]
        );
        assert!(
            warnings[1].contains("`§` (0.3 s–0.4 s): "),
            "{}",
            warnings[1]
        );
        // One occurrence reads as the symbol's own message.
        assert_eq!(warnings[1], mapped.unknown[2].to_string());
    }

    #[test]
    fn user_map_files_replace_a_set_and_report_errors() {
        let text = "(version: 1, set: \"rhubarb\", symbols: { \"A\": [\"aa\"] })";
        let (maps, set) = VisemeMaps::builtin()
            .clone()
            .with_map_file(text, "my.ron")
            .unwrap();
        assert_eq!(set, SymbolSet::Rhubarb);
        assert_eq!(maps.visemes_of(SymbolSet::Rhubarb, "A").0, [Viseme::Aa]);
        let bad = "(version: 1,\n set: \"rhubarb\",\n symbols: { \"A\": [\"AA\"] })";
        let err = VisemeMaps::builtin()
            .clone()
            .with_map_file(bad, "bad.ron")
            .unwrap_err();
        assert_eq!(err.line, 3);
        assert!(err.to_string().contains("unknown viseme"), "{err}");
        let version = "(version: 2, set: \"rhubarb\")";
        assert!(
            VisemeMaps::builtin()
                .clone()
                .with_map_file(version, "v.ron")
                .is_err()
        );
        let unknown_field = "(version: 1, set: \"rhubarb\", colour: 3)";
        assert!(
            VisemeMaps::builtin()
                .clone()
                .with_map_file(unknown_field, "u.ron")
                .is_err()
        );
    }
}
