//! Checks the phone names espeak-ng reports in IPA mode.
//!
//! With `espeakINITIALIZE_PHONEME_IPA`, each phoneme event names the phoneme's IPA
//! rendering from espeak-ng's phoneme tables. A phoneme whose table entry has no IPA
//! override falls back to its mnemonic; the only such leftovers in the demo lines are
//! variant markers `-` (French `y-`, an unstressed /y/), which are removed here. Any other
//! character outside the IPA is an error so that a new line cannot slip mnemonics into
//! the TextGrid.

/// Whether `c` can appear in an IPA phone symbol.
fn is_ipa(c: char) -> bool {
    c.is_alphabetic()
        || matches!(c as u32,
            0x02B0..=0x02FF // spacing modifier letters: ː ʰ ʲ ˈ …
            | 0x0300..=0x036F // combining diacritics: nasal tilde, syllabic, …
            | 0x1D00..=0x1DBF) // phonetic extensions
}

/// The IPA symbol for espeak-ng's phone name `name`, or an error naming what is not IPA.
pub fn clean(name: &str) -> Result<String, String> {
    let cleaned: String = name.chars().filter(|&c| c != '-').collect();
    match cleaned.chars().find(|&c| !is_ipa(c)) {
        Some(c) => Err(format!(
            "phone `{name}` from espeak-ng contains `{c}`, which is not IPA"
        )),
        None => Ok(cleaned),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_ipa_and_strips_variant_markers() {
        assert_eq!(clean("ɔ̃").as_deref(), Ok("ɔ̃"));
        assert_eq!(clean("uː").as_deref(), Ok("uː"));
        assert_eq!(clean("y-").as_deref(), Ok("y"));
        assert!(clean("@2").is_err());
        assert!(clean("a#").is_err());
    }
}
