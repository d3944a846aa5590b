//! Keys placed on the line: `at: 0.0..1.0` (a fraction of the character's voice, from
//! its first to its last non-silent cue) or `at_word: "…"` (the start of that word in
//! the cues' word tier), resolved into seconds against the character's voice clips.
//!
//! One rule for every key that has a time (emotion keyframes and dampening keys), in a
//! timeline whose voices are known when it loads and in a template that gets its voice
//! from each line of `mien lines`.

use mien_core::{quote_token, seconds};
use mien_speech::{VisemeTrack, Word};

use mien_core::RegionSet;

use crate::curve::Curve;
use crate::document::{Ease, Layer};
use crate::timeline::{Envelope, Track};

/// Where a voice clip speaks: what keys placed on the line resolve against.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VoiceMarks {
    /// From the first non-silent cue's start to the last non-silent cue's end, in clip
    /// time; `None` when the clip is silent throughout.
    pub speech: Option<(f64, f64)>,
    /// The words of the cue file's word tier, in clip time; `None` when the cues have
    /// no word tier (the audio-only analyser has none either).
    pub words: Option<Vec<Word>>,
}

impl VoiceMarks {
    /// The marks of a clip's viseme track (silence is the `sil` viseme) and words.
    pub fn of(track: &VisemeTrack, words: Option<Vec<Word>>) -> VoiceMarks {
        let spoken = |c: &&mien_speech::VisemeCue| c.viseme != mien_core::Viseme::Sil;
        let first = track.cues().iter().find(spoken).map(|c| c.start_s);
        let last = track.cues().iter().rev().find(spoken).map(|c| c.end_s);
        VoiceMarks {
            speech: first.zip(last),
            words,
        }
    }
}

/// When a key is, as written.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum KeyAt {
    /// `time_s`: seconds on the timeline.
    Seconds(f64),
    /// `at`: a fraction (0..1) of the voice from its first to its last non-silent cue.
    Fraction(f64),
    /// `at_word`: the start of the first word so spelled (compared without case).
    Word(String),
}

impl KeyAt {
    /// How the key was written, for messages.
    fn written(&self) -> String {
        match self {
            KeyAt::Seconds(t) => format!("time_s: {t}"),
            KeyAt::Fraction(f) => format!("at: {f}"),
            KeyAt::Word(w) => format!("at_word: \"{}\"", quote_token(w)),
        }
    }

    /// Why `at` is not a fraction of the line, if it is not.
    pub(crate) fn fraction_problem(f: f64) -> Option<String> {
        (!(0.0..=1.0).contains(&f)).then(|| {
            format!(
                "at {f} is not a fraction of the line in 0..1 (0 is the voice's first non-silent cue, 1 the end of its last)"
            )
        })
    }
}

/// A key whose time may still need the voice: its time as written, the number of the
/// value to place a problem at, its easing and values (`None` for a key whose values
/// are at fault: a problem noted already, but its time still orders the next key).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PendingKey {
    pub at: KeyAt,
    pub id: usize,
    pub ease: Ease,
    pub values: Option<Vec<f64>>,
}

/// What a run of keys is called in messages: `keyframe`/`keyframes` or `key`/`keys`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct KeyNoun {
    pub one: &'static str,
    pub many: &'static str,
}

/// The voice of one character, as keys are placed against it (timeline time).
#[derive(Debug, Clone)]
pub(crate) struct Placement {
    character: String,
    voices: usize,
    speech: Option<(f64, f64)>,
    /// `(lower-cased word, start)`, in time order; `None` when no clip has a word tier.
    words: Option<Vec<(String, f64)>>,
    /// The first words, for a message about a word that is not there.
    listed: Vec<String>,
}

/// How many words a message about an unknown word lists.
const WORDS_LISTED: usize = 12;

impl Placement {
    /// The placement against `voices`: each clip's start on the timeline and its marks.
    pub(crate) fn new(character: &str, voices: &[(f64, &VoiceMarks)]) -> Placement {
        let first = voices
            .iter()
            .find_map(|(start, m)| m.speech.map(|(s, _)| start + s));
        let last = voices
            .iter()
            .rev()
            .find_map(|(start, m)| m.speech.map(|(_, e)| start + e));
        let mut words: Option<Vec<(String, f64)>> = None;
        for (start, marks) in voices {
            if let Some(list) = &marks.words {
                words.get_or_insert_with(Vec::new).extend(
                    list.iter()
                        .map(|w| (w.text.to_lowercase(), start + w.start_s)),
                );
            }
        }
        let listed = voices
            .iter()
            .filter_map(|(_, m)| m.words.as_ref())
            .flatten()
            .map(|w| w.text.clone())
            .take(WORDS_LISTED + 1)
            .collect();
        Placement {
            character: character.to_owned(),
            voices: voices.len(),
            speech: first.zip(last),
            words,
            listed,
        }
    }

    /// The time of a key written as `at`, or why it has none.
    pub(crate) fn time(&self, at: &KeyAt) -> Result<f64, String> {
        let who = quote_token(&self.character);
        match at {
            KeyAt::Seconds(t) => Ok(*t),
            _ if self.voices == 0 => Err(format!(
                "`{}` places the key on the character's voice, and `{who}` has no voice clip (a template gets its voice from each line of `mien lines`)",
                at.written()
            )),
            KeyAt::Fraction(f) => match self.speech {
                Some((first, last)) => Ok(first + f * (last - first)),
                None => Err(format!(
                    "`{}` places the key between the voice's first and last non-silent cue, and the voice of `{who}` is silent throughout",
                    at.written()
                )),
            },
            KeyAt::Word(word) => {
                let Some(words) = &self.words else {
                    return Err(format!(
                        "`{}` needs a word tier, and the cues of `{who}`'s voice have none (a TextGrid with a `words` tier has one; the audio-only analyser has none)",
                        at.written()
                    ));
                };
                let wanted = word.trim().to_lowercase();
                words
                    .iter()
                    .find(|(w, _)| *w == wanted)
                    .map(|(_, t)| *t)
                    .ok_or_else(|| {
                        let mut list: Vec<String> = self
                            .listed
                            .iter()
                            .take(WORDS_LISTED)
                            .map(|w| format!("`{}`", quote_token(w)))
                            .collect();
                        if self.listed.len() > WORDS_LISTED {
                            list.push("…".into());
                        }
                        let list = if list.is_empty() {
                            "none".to_owned()
                        } else {
                            list.join(", ")
                        };
                        format!(
                            "no word `{}` in the word tier of `{who}`'s voice (words: {list})",
                            quote_token(word)
                        )
                    })
            }
        }
    }
}

/// Places `keys` into a curve of `width` values against `placement`, in time order;
/// returns the curve and the problems, by the number of the value at fault.
pub(crate) fn place(
    keys: &[PendingKey],
    width: usize,
    placement: &Placement,
    noun: KeyNoun,
) -> (Curve, Vec<(usize, String)>) {
    let mut curve = Curve::new(width);
    let mut problems = Vec::new();
    let mut previous: Option<f64> = None;
    for key in keys {
        let time = match placement.time(&key.at) {
            Ok(t) => t,
            Err(message) => {
                problems.push((key.id, message));
                continue;
            }
        };
        if let Some(p) = previous
            && time <= p
        {
            let resolved = match key.at {
                KeyAt::Seconds(_) => String::new(),
                _ => format!(" (`{}`)", key.at.written()),
            };
            problems.push((
                key.id,
                format!(
                    "{} at {}{resolved} is not after the previous {} at {} ({} are in time order)",
                    noun.one,
                    seconds(time),
                    noun.one,
                    seconds(p),
                    noun.many
                ),
            ));
            continue;
        }
        previous = Some(time);
        if let Some(values) = &key.values {
            curve.push(time, key.ease, values);
        }
    }
    (curve, problems)
}

/// An emotion track checked, its keys not yet placed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PendingTrack {
    pub name: String,
    pub regions: RegionSet,
    pub width: usize,
    pub keys: Vec<PendingKey>,
}

impl PendingTrack {
    /// The track with its keys placed against `placement`, and the problems.
    pub(crate) fn place(&self, placement: &Placement) -> (Track, Vec<(usize, String)>) {
        let noun = KeyNoun {
            one: "keyframe",
            many: "keyframes",
        };
        let (curve, problems) = place(&self.keys, self.width, placement, noun);
        let track = Track {
            name: self.name.clone(),
            regions: self.regions,
            curve,
        };
        (track, problems)
    }
}

/// A dampening envelope checked, its keys not yet placed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PendingEnvelope {
    pub layer: Layer,
    pub regions: RegionSet,
    pub keys: Vec<PendingKey>,
}

impl PendingEnvelope {
    /// The envelope with its keys placed against `placement`, and the problems.
    pub(crate) fn place(&self, placement: &Placement) -> (Envelope, Vec<(usize, String)>) {
        let noun = KeyNoun {
            one: "key",
            many: "keys",
        };
        let (curve, problems) = place(&self.keys, 1, placement, noun);
        let envelope = Envelope {
            layer: self.layer,
            regions: self.regions,
            curve,
        };
        (envelope, problems)
    }
}

/// One character's tracks and envelopes, not yet placed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PendingCharacter {
    pub tracks: Vec<PendingTrack>,
    pub envelopes: Vec<PendingEnvelope>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn marks(speech: Option<(f64, f64)>, words: &[(&str, f64)]) -> VoiceMarks {
        VoiceMarks {
            speech,
            words: Some(
                words
                    .iter()
                    .map(|(w, t)| Word {
                        start_s: *t,
                        end_s: t + 0.1,
                        text: (*w).to_owned(),
                    })
                    .collect(),
            ),
        }
    }

    const KEYFRAME: KeyNoun = KeyNoun {
        one: "keyframe",
        many: "keyframes",
    };

    #[test]
    fn fractions_run_from_the_first_to_the_last_spoken_cue() {
        let m = marks(Some((0.25, 1.25)), &[("Welcome", 0.5)]);
        let p = Placement::new("Mia", &[(2.0, &m)]);
        assert_eq!(p.time(&KeyAt::Fraction(0.0)), Ok(2.25));
        assert_eq!(p.time(&KeyAt::Fraction(0.5)), Ok(2.75));
        assert_eq!(p.time(&KeyAt::Fraction(1.0)), Ok(3.25));
        assert_eq!(p.time(&KeyAt::Word("welcome".into())), Ok(2.5));
        assert_eq!(p.time(&KeyAt::Seconds(7.0)), Ok(7.0));
        let e = p.time(&KeyAt::Word("goodbye".into())).unwrap_err();
        assert!(
            e.contains("no word `goodbye`") && e.contains("`Welcome`"),
            "{e}"
        );
    }

    #[test]
    fn several_clips_span_from_the_first_to_the_last() {
        let a = marks(Some((0.1, 0.9)), &[("one", 0.1)]);
        let silent = VoiceMarks::default();
        let b = marks(Some((0.2, 0.8)), &[("two", 0.2)]);
        let p = Placement::new("Mia", &[(0.0, &a), (1.0, &silent), (2.0, &b)]);
        assert_eq!(p.time(&KeyAt::Fraction(1.0)), Ok(2.8));
        assert_eq!(p.time(&KeyAt::Word("TWO".into())), Ok(2.2));
    }

    #[test]
    fn a_key_on_the_line_needs_a_voice_that_speaks() {
        let none = Placement::new("Mia", &[]);
        assert!(
            none.time(&KeyAt::Fraction(0.5))
                .unwrap_err()
                .contains("has no voice clip")
        );
        let silent = VoiceMarks::default();
        let p = Placement::new("Mia", &[(0.0, &silent)]);
        assert!(
            p.time(&KeyAt::Fraction(0.5))
                .unwrap_err()
                .contains("silent throughout")
        );
        assert!(
            p.time(&KeyAt::Word("hi".into()))
                .unwrap_err()
                .contains("needs a word tier")
        );
        assert!(KeyAt::fraction_problem(1.5).is_some());
        assert!(KeyAt::fraction_problem(f64::NAN).is_some());
        assert!(KeyAt::fraction_problem(1.0).is_none());
    }

    #[test]
    fn placed_keys_keep_time_order() {
        let m = marks(Some((1.0, 2.0)), &[]);
        let p = Placement::new("Mia", &[(0.0, &m)]);
        let key = |at, id| PendingKey {
            at,
            id,
            ease: Ease::Linear,
            values: Some(vec![id as f64]),
        };
        let keys = [
            key(KeyAt::Seconds(0.0), 0),
            key(KeyAt::Fraction(0.0), 1),
            key(KeyAt::Seconds(1.5), 2),
            key(KeyAt::Fraction(0.25), 3),
        ];
        let (curve, problems) = place(&keys, 1, &p, KEYFRAME);
        assert_eq!(curve.len(), 3);
        assert_eq!(problems.len(), 1);
        assert_eq!(problems[0].0, 3);
        assert_eq!(
            problems[0].1,
            "keyframe at 1.25 s (`at: 0.25`) is not after the previous keyframe at 1.5 s (keyframes are in time order)"
        );
    }

    #[test]
    fn marks_skip_silence_at_both_ends() {
        let tsv = "0.00\tX\n0.25\tD\n0.5\tX\n0.75\tB\n1.0\tX\n1.2\tX\n";
        let imported = mien_speech::import(
            tsv.as_bytes(),
            &mien_speech::ImportOptions::for_file("a.tsv"),
        )
        .unwrap();
        let mapped = mien_speech::VisemeMaps::builtin().map(&imported);
        let m = VoiceMarks::of(&mapped.track, None);
        assert_eq!(m.speech, Some((0.25, 1.0)));
    }
}
