//! The words of a cue file, where its format has a word tier: the times a timeline key
//! placed with `at_word` resolves to.

use crate::format::InputFormat;

/// One word of a cue file's word tier.
#[derive(Debug, Clone, PartialEq)]
pub struct Word {
    /// Start in seconds from the clip's start.
    pub start_s: f64,
    /// End in seconds.
    pub end_s: f64,
    /// The word as the file spells it (trimmed).
    pub text: String,
}

/// The words of the cue file `bytes` named `file_name`, in time order: a TextGrid's
/// interval tier named `words` or `word` (compared without case), its empty intervals
/// left out. Empty for formats without a word tier, a TextGrid without one, or a file
/// that is not a cue file (the cue import reports that).
///
/// ```
/// let grid = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n\
///             \"IntervalTier\"\n\"words\"\n0\n1\n2\n0\n0.4\n\"\"\n0.4\n1\n\"hi\"\n";
/// let words = mien_speech::words(grid.as_bytes(), "hi.TextGrid");
/// assert_eq!((words[0].text.as_str(), words[0].start_s), ("hi", 0.4));
/// ```
pub fn words(bytes: &[u8], file_name: &str) -> Vec<Word> {
    match InputFormat::detect(file_name, bytes) {
        Some(InputFormat::TextGrid) => crate::importers::textgrid_words(bytes)
            .ok()
            .flatten()
            .unwrap_or_default(),
        _ => Vec::new(),
    }
}
