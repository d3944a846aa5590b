//! IPA by articulatory features: a symbol's segments are looked up in the chart of
//! the map file, and the file's rules turn their features into visemes.

use std::collections::BTreeMap;

use mien_core::Viseme;
use serde::Deserialize;

use crate::map_file::{Targets, VisemeName};

/// Where a consonant is articulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub(crate) enum Place {
    Bilabial,
    Labiodental,
    Dental,
    Alveolar,
    Postalveolar,
    Retroflex,
    AlveoloPalatal,
    Palatal,
    Velar,
    Uvular,
    Pharyngeal,
    Epiglottal,
    Glottal,
    LabialVelar,
    LabialPalatal,
}

/// How a consonant is articulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub(crate) enum Manner {
    Plosive,
    Nasal,
    Trill,
    Tap,
    Fricative,
    LateralFricative,
    Approximant,
    LateralApproximant,
    LateralTap,
    Affricate,
    Implosive,
    Click,
}

/// A vowel's height.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub(crate) enum Height {
    Close,
    NearClose,
    CloseMid,
    Mid,
    OpenMid,
    NearOpen,
    Open,
}

/// A vowel's backness.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub(crate) enum Backness {
    Front,
    Central,
    Back,
}

/// Whether a vowel's lips are rounded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub(crate) enum Rounding {
    Rounded,
    Unrounded,
}

/// A consonant's chart entry: `(Place, Manner)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub(crate) struct ConsonantFeatures(pub Place, pub Manner);

/// A vowel's chart entry: `(Height, Backness, Rounding)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub(crate) struct VowelFeatures(pub Height, pub Backness, pub Rounding);

/// A consonant rule: an empty list matches any value.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ConsonantRule {
    #[serde(default)]
    pub place: Vec<Place>,
    #[serde(default)]
    pub manner: Vec<Manner>,
    pub visemes: Targets,
}

/// A vowel rule: an empty list matches any value.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct VowelRule {
    #[serde(default)]
    pub height: Vec<Height>,
    #[serde(default)]
    pub backness: Vec<Backness>,
    #[serde(default)]
    pub rounding: Vec<Rounding>,
    pub visemes: Targets,
}

fn any_or<T: PartialEq>(allowed: &[T], value: &T) -> bool {
    allowed.is_empty() || allowed.contains(value)
}

/// One segment of an IPA symbol.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Segment {
    Consonant(ConsonantFeatures),
    Vowel(VowelFeatures),
}

/// How an IPA symbol was read.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct IpaReading {
    /// The visemes (empty: takes its context).
    pub visemes: Vec<Viseme>,
    /// Whether the symbol is a well-formed phone (one segment, an affricate or a
    /// diphthong) made only of chart symbols and marks.
    pub known: bool,
    /// What was odd about it, for a warning.
    pub note: Option<String>,
}

/// The IPA chart and rules of a map file.
#[derive(Debug, Clone, Default)]
pub(crate) struct IpaChart {
    pub consonants: BTreeMap<String, ConsonantFeatures>,
    pub vowels: BTreeMap<String, VowelFeatures>,
    pub consonant_rules: Vec<ConsonantRule>,
    pub vowel_rules: Vec<VowelRule>,
}

/// Whether `c` is a mark that modifies a segment (length, stress, tone, diacritics,
/// tie bars, superscripts) rather than being one.
pub(crate) fn is_mark(c: char) -> bool {
    matches!(c as u32,
        0x02B0..=0x02FF   // spacing modifier letters: ʰ ʷ ʲ ˈ ˌ ː ˑ ˞ ˥…
        | 0x0300..=0x036F // combining diacritics, tie bars ͡ ͜
        | 0x1AB0..=0x1AFF
        | 0x1D2C..=0x1D6A // modifier letters ᵊ ᵐ …
        | 0x1DC0..=0x1DFF
        | 0x2070..=0x209F // superscripts ⁿ
        | 0x20D0..=0x20FF
        | 0xA700..=0xA71F) // tone letters
        || matches!(c, '\'' | '.' | '|' | '‖' | '‿')
}

impl IpaChart {
    fn consonant_visemes(&self, features: ConsonantFeatures) -> Option<Vec<Viseme>> {
        self.consonant_rules
            .iter()
            .find(|r| any_or(&r.place, &features.0) && any_or(&r.manner, &features.1))
            .map(|r| r.visemes.iter().map(|v| v.0).collect())
    }

    fn vowel_visemes(&self, features: VowelFeatures) -> Option<Vec<Viseme>> {
        self.vowel_rules
            .iter()
            .find(|r| {
                any_or(&r.height, &features.0)
                    && any_or(&r.backness, &features.1)
                    && any_or(&r.rounding, &features.2)
            })
            .map(|r| r.visemes.iter().map(|v: &VisemeName| v.0).collect())
    }

    fn visemes_of(&self, segment: Segment) -> Vec<Viseme> {
        match segment {
            Segment::Consonant(f) => self.consonant_visemes(f),
            Segment::Vowel(f) => self.vowel_visemes(f),
        }
        .unwrap_or_default()
    }

    /// The chart's segment for the letter `c`, if it has one.
    fn segment(&self, c: char, buffer: &mut [u8; 4]) -> Option<Segment> {
        let key: &str = c.encode_utf8(buffer);
        if let Some(&f) = self.consonants.get(key) {
            Some(Segment::Consonant(f))
        } else {
            self.vowels.get(key).map(|&f| Segment::Vowel(f))
        }
    }

    /// Reads `symbol` by its segments' features, or `None` when it has no chart symbol.
    pub(crate) fn read(&self, symbol: &str) -> Option<IpaReading> {
        let mut segments = Vec::new();
        let mut strange = Vec::new();
        let mut buffer = [0u8; 4];
        for c in symbol.chars() {
            if is_mark(c) || c.is_whitespace() {
                continue;
            }
            if let Some(segment) = self.segment(c, &mut buffer) {
                segments.push(segment);
                continue;
            }
            // A precomposed letter the chart lacks (ã, ẽ, õ: Portuguese's nasal vowels
            // as NFC text writes them; é, ǎ with tone marks) reads as its letter and
            // marks; letters the chart has whole (ç, ä) are read whole above.
            let mut base = None;
            unicode_normalization::char::decompose_canonical(c, |d| {
                if base.is_none() && !is_mark(d) {
                    base = Some(d);
                }
            });
            match base
                .filter(|&b| b != c)
                .and_then(|b| self.segment(b, &mut buffer))
            {
                Some(segment) => segments.push(segment),
                None => strange.push(c),
            }
        }
        let first = *segments.first()?;
        let is_glide = |s: &Segment| {
            matches!(
                s,
                Segment::Consonant(ConsonantFeatures(
                    Place::Palatal | Place::LabialVelar | Place::LabialPalatal | Place::Velar,
                    Manner::Approximant
                ))
            )
        };
        let diphthong = matches!(first, Segment::Vowel(_))
            && segments[1..]
                .iter()
                .all(|s| matches!(s, Segment::Vowel(_)) || is_glide(s));
        let affricate = matches!(
            segments.as_slice(),
            [
                Segment::Consonant(ConsonantFeatures(_, Manner::Plosive)),
                Segment::Consonant(ConsonantFeatures(
                    _,
                    Manner::Fricative | Manner::LateralFricative
                ))
            ]
        );
        // A labial-velar stop or nasal (k͡p, ɡ͡b, ŋ͡m of West African languages, with or
        // without the tie): both closures at once, and the lips' is the one seen. Other
        // pairs of stops (pt) are clusters, read by the first with a note.
        let labial_velar = match segments.as_slice() {
            [
                Segment::Consonant(ConsonantFeatures(p1, m1)),
                Segment::Consonant(ConsonantFeatures(p2, m2)),
            ] if m1 == m2
                && matches!(m1, Manner::Plosive | Manner::Nasal | Manner::Implosive)
                && matches!(
                    (p1, p2),
                    (Place::Bilabial, Place::Velar) | (Place::Velar, Place::Bilabial)
                ) =>
            {
                Some(if p1 == &Place::Bilabial {
                    segments[0]
                } else {
                    segments[1]
                })
            }
            _ => None,
        };
        let (visemes, shape_note) = if segments.len() == 1 {
            (self.visemes_of(first), None)
        } else if diphthong {
            let mut visemes: Vec<Viseme> = Vec::new();
            for segment in &segments {
                for v in self.visemes_of(*segment) {
                    if visemes.last() != Some(&v) {
                        visemes.push(v);
                    }
                }
            }
            (visemes, None)
        } else if affricate {
            (self.visemes_of(segments[1]), None)
        } else if let Some(labial) = labial_velar {
            (self.visemes_of(labial), None)
        } else {
            (
                self.visemes_of(first),
                Some(format!(
                    "{} segments in one label; mapped by the first",
                    segments.len()
                )),
            )
        };
        let strange_note = (!strange.is_empty()).then(|| {
            let list: String = strange.iter().collect();
            format!("`{list}` not in the IPA chart")
        });
        let note = match (strange_note, shape_note) {
            (Some(a), Some(b)) => Some(format!("{a}; {b}")),
            (a, b) => a.or(b),
        };
        Some(IpaReading {
            visemes,
            known: note.is_none(),
            note,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart() -> IpaChart {
        crate::maps::VisemeMaps::builtin().ipa_chart().clone()
    }

    fn names(reading: &IpaReading) -> Vec<&'static str> {
        reading.visemes.iter().map(|v| v.name()).collect()
    }

    #[test]
    fn reads_single_segments_with_marks() {
        let chart = chart();
        for (symbol, viseme) in [
            ("p", "PP"),
            ("bʰ", "PP"),
            ("f", "FF"),
            ("θ", "TH"),
            ("t̪", "DD"),
            ("d", "DD"),
            ("n̩", "nn"),
            ("l", "nn"),
            ("ɫ", "nn"),
            ("s", "SS"),
            ("ʃ", "CH"),
            ("ʒ", "CH"),
            ("ɹ", "RR"),
            ("r", "RR"),
            ("k", "kk"),
            ("ɡ", "kk"),
            ("ŋ", "kk"),
            ("j", "ih"),
            ("w", "ou"),
            ("ɑː", "aa"),
            ("æ", "aa"),
            ("ʌ", "aa"),
            ("ɛ", "E"),
            ("ə", "E"),
            ("ɚ", "E"),
            ("ɝ", "E"),
            ("ˈiː", "ih"),
            ("ɪ", "ih"),
            ("ɔ", "oh"),
            ("o", "oh"),
            ("ʊ", "ou"),
            ("uː", "ou"),
            ("y", "ou"),
            ("ø", "oh"),
            ("ɯ", "ih"),
            ("ɲ", "nn"),
            ("ç", "CH"),
            ("x", "kk"),
            ("ʁ", "kk"),
            ("ɾ", "DD"),
            ("ʂ", "CH"),
            ("ɕ", "CH"),
            ("ɥ", "ou"),
            ("ʘ", "PP"),
            ("ɓ", "PP"),
            // espeak-ng's reduced vowels.
            ("ᵻ", "ih"),
            ("ᵿ", "ou"),
            // Precomposed letters the chart lacks read as letter and marks.
            ("ã", "aa"),
            ("ẽ", "E"),
            ("ĩ", "ih"),
            ("õ", "oh"),
            ("ũ", "ou"),
            ("ɐ̃", "aa"),
            ("ǎ", "aa"),
            ("é", "E"),
            // Letters it has whole stay whole: ç is no c.
            ("ç", "CH"),
            // Labial-velar stops show the lips' closure.
            ("k͡p", "PP"),
            ("kp", "PP"),
            ("ɡ͡b", "PP"),
            ("ŋ͡m", "PP"),
        ] {
            let reading = chart
                .read(symbol)
                .unwrap_or_else(|| panic!("{symbol} unread"));
            assert_eq!(names(&reading), [viseme], "{symbol}");
            assert!(reading.known, "{symbol}: {:?}", reading.note);
        }
        assert!(
            chart.read("h").unwrap().visemes.is_empty(),
            "h takes its context"
        );
        assert!(chart.read("ʔ").unwrap().visemes.is_empty());
    }

    #[test]
    fn reads_affricates_diphthongs_and_combinations() {
        let chart = chart();
        assert_eq!(names(&chart.read("tʃ").unwrap()), ["CH"]);
        assert_eq!(names(&chart.read("t͡ʃ").unwrap()), ["CH"]);
        assert_eq!(names(&chart.read("dʒ").unwrap()), ["CH"]);
        assert_eq!(names(&chart.read("ʦ").unwrap()), ["SS"]);
        assert_eq!(names(&chart.read("ts").unwrap()), ["SS"]);
        assert_eq!(names(&chart.read("pf").unwrap()), ["FF"]);
        assert_eq!(names(&chart.read("aɪ").unwrap()), ["aa", "ih"]);
        assert_eq!(names(&chart.read("aj").unwrap()), ["aa", "ih"]);
        assert_eq!(names(&chart.read("aʊ").unwrap()), ["aa", "ou"]);
        assert_eq!(names(&chart.read("ɔɪ").unwrap()), ["oh", "ih"]);
        assert_eq!(names(&chart.read("eɪ").unwrap()), ["E", "ih"]);
        assert!(chart.read("aɪ").unwrap().known);
        let combined = chart.read("pt").unwrap();
        assert_eq!(names(&combined), ["PP"]);
        assert!(!combined.known);
        let strange = chart.read("a5").unwrap();
        assert!(!strange.known && strange.note.unwrap().contains('5'));
        assert!(chart.read("XYZ").is_none());
        assert!(chart.read("").is_none());
    }
}
