//! The 15 visemes of the Oculus / MPEG-4 set that a frame carries weights for.

use std::fmt;
use std::str::FromStr;

/// One mouth shape of the Oculus / MPEG-4 viseme set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(u8)]
pub enum Viseme {
    /// Silence: the mouth at rest.
    Sil,
    /// p, b, m: the lips closed.
    PP,
    /// f, v: the lower lip to the upper teeth.
    FF,
    /// th: the tongue between the teeth.
    TH,
    /// t, d: the tongue tip behind the upper teeth.
    DD,
    /// k, g: the tongue back raised.
    Kk,
    /// tʃ, dʒ, ʃ: the lips forward, teeth close.
    CH,
    /// s, z: the teeth close.
    SS,
    /// n, l: the tongue tip up, the jaw a little open.
    Nn,
    /// r: the lips a little rounded.
    RR,
    /// a: the jaw open.
    Aa,
    /// e: the mouth spread and half open.
    E,
    /// i: the mouth spread, nearly closed.
    Ih,
    /// o: the lips rounded, open.
    Oh,
    /// u: the lips rounded and pushed forward.
    Ou,
}

impl Viseme {
    /// The number of visemes.
    pub const COUNT: usize = 15;

    /// Every viseme, in the set's standard order (its index is the Oculus index).
    pub const ALL: [Viseme; Viseme::COUNT] = [
        Viseme::Sil,
        Viseme::PP,
        Viseme::FF,
        Viseme::TH,
        Viseme::DD,
        Viseme::Kk,
        Viseme::CH,
        Viseme::SS,
        Viseme::Nn,
        Viseme::RR,
        Viseme::Aa,
        Viseme::E,
        Viseme::Ih,
        Viseme::Oh,
        Viseme::Ou,
    ];

    const NAMES: [&'static str; Viseme::COUNT] = [
        "sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS", "nn", "RR", "aa", "E", "ih", "oh", "ou",
    ];

    /// The viseme's name as the Oculus set spells it (`sil`, `PP`, `kk`, `aa`, …).
    pub const fn name(self) -> &'static str {
        Viseme::NAMES[self as usize]
    }

    /// The viseme's index in [`Viseme::ALL`] (0 = `sil` … 14 = `ou`).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The viseme at `index`.
    pub fn from_index(index: usize) -> Option<Viseme> {
        Viseme::ALL.get(index).copied()
    }

    /// The viseme spelled `name`, exactly as the set spells it.
    pub fn from_name(name: &str) -> Option<Viseme> {
        Viseme::ALL.into_iter().find(|v| v.name() == name)
    }
}

impl fmt::Display for Viseme {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of the 15 visemes.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown viseme `{}` (expected one of: sil PP FF TH DD kk CH SS nn RR aa E ih oh ou)", crate::quote_token(.0))]
pub struct UnknownViseme(pub String);

impl FromStr for Viseme {
    type Err = UnknownViseme;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Viseme::from_name(s).ok_or_else(|| UnknownViseme(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_in_order() {
        for (i, v) in Viseme::ALL.into_iter().enumerate() {
            assert_eq!(v.index(), i);
            assert_eq!(v.name().parse::<Viseme>(), Ok(v));
        }
        assert_eq!(Viseme::Ou.index(), 14);
        assert!("Sil".parse::<Viseme>().is_err());
    }
}
