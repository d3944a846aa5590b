//! The phoneme sets and mouth-shape sets a cue's symbol can come from.

use std::fmt;
use std::str::FromStr;

/// A known set of phoneme or mouth-shape symbols.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum SymbolSet {
    /// ARPAbet phonemes with optional stress digits (CMUdict, MFA's English ARPA models, Gentle).
    Arpabet,
    /// The International Phonetic Alphabet (MFA's default dictionaries, Praat).
    Ipa,
    /// The 61 phones of TIMIT, with closures (`bcl`), pauses (`pau`, `h#`, `epi`).
    Timit,
    /// Rhubarb Lip Sync's mouth shapes A–H and X.
    Rhubarb,
    /// Amazon Polly's viseme names (`sil p t S T f k i r s u @ a e E o O`).
    Polly,
    /// Papagayo's Preston Blair mouth names (`AI E O U etc L WQ MBP FV rest`).
    PrestonBlair,
    /// The 15 Oculus / MPEG-4 viseme names themselves (`sil PP FF … ou`).
    Viseme,
}

impl SymbolSet {
    /// Every set, in a fixed order.
    pub const ALL: [SymbolSet; 7] = [
        SymbolSet::Arpabet,
        SymbolSet::Ipa,
        SymbolSet::Timit,
        SymbolSet::Rhubarb,
        SymbolSet::Polly,
        SymbolSet::PrestonBlair,
        SymbolSet::Viseme,
    ];

    /// The set's name in files and on the command line (`arpabet`, `preston-blair`, …).
    pub const fn name(self) -> &'static str {
        match self {
            SymbolSet::Arpabet => "arpabet",
            SymbolSet::Ipa => "ipa",
            SymbolSet::Timit => "timit",
            SymbolSet::Rhubarb => "rhubarb",
            SymbolSet::Polly => "polly",
            SymbolSet::PrestonBlair => "preston-blair",
            SymbolSet::Viseme => "viseme",
        }
    }

    /// Whether the set's symbols are phonemes (rather than mouth shapes or visemes).
    pub const fn is_phonemic(self) -> bool {
        matches!(self, SymbolSet::Arpabet | SymbolSet::Ipa | SymbolSet::Timit)
    }
}

impl fmt::Display for SymbolSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of the known symbol sets.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown symbol set `{}` (expected one of: arpabet ipa timit rhubarb polly preston-blair viseme)",
    mien_core::quote_token(&self.0)
)]
pub struct UnknownSymbolSet(pub String);

impl FromStr for SymbolSet {
    type Err = UnknownSymbolSet;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        SymbolSet::ALL
            .into_iter()
            .find(|set| set.name() == s)
            .ok_or_else(|| UnknownSymbolSet(s.to_owned()))
    }
}

impl serde::Serialize for SymbolSet {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.name())
    }
}

impl<'de> serde::Deserialize<'de> for SymbolSet {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for set in SymbolSet::ALL {
            assert_eq!(set.name().parse::<SymbolSet>(), Ok(set));
        }
        assert!("Arpabet".parse::<SymbolSet>().is_err());
        assert!(SymbolSet::Ipa.is_phonemic());
        assert!(!SymbolSet::Rhubarb.is_phonemic());
    }
}
