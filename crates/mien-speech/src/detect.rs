//! Telling which symbol set a track's symbols come from.

use std::collections::BTreeSet;

use crate::cue::Cue;
use crate::maps::VisemeMaps;
use crate::symbol_set::SymbolSet;

/// The candidate that knows the most distinct symbols of `cues` (silence aside);
/// ties go to the earlier candidate, and no candidates to ARPAbet.
pub(crate) fn detect_set(maps: &VisemeMaps, cues: &[Cue], candidates: &[SymbolSet]) -> SymbolSet {
    let symbols: BTreeSet<&str> = cues
        .iter()
        .filter(|c| !c.is_silence())
        .map(|c| c.symbol.as_str())
        .collect();
    let mut best: Option<(usize, SymbolSet)> = None;
    for &set in candidates {
        let known = symbols.iter().filter(|s| maps.knows(set, s)).count();
        if best.is_none_or(|(count, _)| known > count) {
            best = Some((known, set));
        }
    }
    best.map_or(SymbolSet::Arpabet, |(_, set)| set)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cues(symbols: &[&str]) -> Vec<Cue> {
        symbols
            .iter()
            .enumerate()
            .map(|(i, s)| Cue::new(i as f64, i as f64 + 1.0, *s))
            .collect()
    }

    #[test]
    fn tells_sets_apart() {
        let maps = VisemeMaps::builtin();
        let phonemic = [SymbolSet::Arpabet, SymbolSet::Ipa, SymbolSet::Timit];
        let d = |symbols: &[&str]| detect_set(maps, &cues(symbols), &phonemic);
        assert_eq!(d(&["HH", "AH0", "L", "OW1", ""]), SymbolSet::Arpabet);
        assert_eq!(d(&["h", "ə", "l", "oʊ", "tʃ"]), SymbolSet::Ipa);
        assert_eq!(
            d(&["h#", "hh", "ax", "l", "ow", "pau", "bcl"]),
            SymbolSet::Timit
        );
        assert_eq!(d(&[]), SymbolSet::Arpabet);
        let shapes = [
            SymbolSet::PrestonBlair,
            SymbolSet::Rhubarb,
            SymbolSet::Arpabet,
        ];
        assert_eq!(
            detect_set(maps, &cues(&["rest", "AI", "MBP", "etc"]), &shapes),
            SymbolSet::PrestonBlair
        );
        assert_eq!(
            detect_set(maps, &cues(&["X", "D", "C", "B"]), &shapes),
            SymbolSet::Rhubarb
        );
    }
}
