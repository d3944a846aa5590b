//! Live control of a character, as a game drives it: move an emotion track to a new
//! state over a transition, start a voice line now, change a region's dampening.
//!
//! Each change edits the character's curves from `now_s` on (keys after it are
//! dropped), so frames before `now_s` keep their values at their ends and frames
//! after it follow the change. The engine's commands call these; a game that samples
//! by itself can call them directly.
//!
//! ```
//! use mien_core::{BlendMode, MixRules, RuleSet};
//! use mien_timeline::{Character, EmotionChange, EmotionTarget, Timeline};
//!
//! let mut timeline = Timeline::live(RuleSet::arya2009(), MixRules::builtin(), BlendMode::Eu, 60.0);
//! timeline.characters.push(Character::new("Mia"));
//! timeline.add_track(0, "mood").unwrap();
//! let joy = EmotionChange::new(EmotionTarget::mix([("joy", 100.0)]), 0.5);
//! timeline.set_emotion(0, 1.0, &joy).unwrap();
//! assert_eq!(timeline.characters[0].tracks[0].curve.end_s(), Some(1.5));
//! ```

use std::path::Path;

use mien_core::limits::{MAX_BINARY_BYTES, MAX_TEXT_BYTES};
use mien_core::{BlendError, BlendMode, EmotionMix, EmotionPoint, MixError, RegionSet, RuleSet};

use mien_files::FileAccess;

use crate::curve::Curve;
use crate::document::{Ease, Layer};
use crate::timeline::{Character, Envelope, Timeline, Track, Voice};
use crate::voice_build::{BuiltVoice, CueFile, VoiceError, VoiceFiles, VoiceOptions, build_voice};

/// An emotional state to move a track to.
#[derive(Debug, Clone, PartialEq)]
pub enum EmotionTarget {
    /// A point (arousal, valence, agency); the `eu` blend only.
    Point(EmotionPoint),
    /// Emotions of the rule set by name, with strengths in percent.
    Mix(Vec<(String, f64)>),
}

impl EmotionTarget {
    /// A mix of emotions by name, in percent: `EmotionTarget::mix([("joy", 80.0)])`.
    pub fn mix<S: Into<String>>(parts: impl IntoIterator<Item = (S, f64)>) -> EmotionTarget {
        EmotionTarget::Mix(parts.into_iter().map(|(n, p)| (n.into(), p)).collect())
    }

    /// The track values of this state: a point's 3 coordinates (`eu`) or one
    /// percentage per emotion of `rules` (`average`).
    pub fn values(&self, rules: &RuleSet, blend: BlendMode) -> Result<Vec<f64>, LiveError> {
        match (self, blend) {
            (EmotionTarget::Point(p), BlendMode::Eu) => {
                if !p.is_finite() {
                    return Err(LiveError::NotFinite);
                }
                Ok(vec![p.arousal, p.valence, p.agency])
            }
            (EmotionTarget::Point(_), BlendMode::Average) => {
                Err(LiveError::Blend(BlendError::AverageOfPoint))
            }
            (EmotionTarget::Mix(parts), _) => {
                let mix = EmotionMix::from_named(
                    parts.iter().map(|(n, p)| (n.as_str(), *p)),
                    rules.emotions(),
                )?;
                match blend {
                    BlendMode::Eu => {
                        let p = mix.point(rules.emotions());
                        Ok(vec![p.arousal, p.valence, p.agency])
                    }
                    BlendMode::Average => {
                        let mut percents = vec![0.0; rules.emotions().len()];
                        for (index, percent) in mix.parts {
                            percents[index] = percent;
                        }
                        Ok(percents)
                    }
                }
            }
        }
    }
}

/// A change of one emotion track: to `target` over `transition_s`, eased by `ease`.
#[derive(Debug, Clone, PartialEq)]
pub struct EmotionChange {
    /// The track's index in the character's tracks.
    pub track: usize,
    /// The state to reach.
    pub target: EmotionTarget,
    /// How long the move takes (seconds; 0 switches at once).
    pub transition_s: f64,
    /// The easing of the move.
    pub ease: Ease,
}

impl EmotionChange {
    /// A smooth move of the first track to `target` over `transition_s`.
    pub fn new(target: EmotionTarget, transition_s: f64) -> EmotionChange {
        EmotionChange {
            track: 0,
            target,
            transition_s,
            ease: Ease::Smooth,
        }
    }
}

/// A change of the dampening of one layer in some regions: to `gain` over `transition_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DampeningChange {
    /// The layer to scale.
    pub layer: Layer,
    /// The regions to scale.
    pub regions: RegionSet,
    /// The gain to reach (0..1).
    pub gain: f64,
    /// How long the change takes (seconds; 0 switches at once), linearly.
    pub transition_s: f64,
}

/// Why a live change was refused; the character is left as it was.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LiveError {
    /// The time of the change is not a number of seconds ≥ 0.
    #[error("time {0} is not a number of seconds ≥ 0")]
    Time(f64),
    /// The transition is not a number of seconds ≥ 0.
    #[error("transition {0} s is not a number of seconds ≥ 0")]
    Transition(f64),
    /// No character at this index.
    #[error("no character {index} (the timeline has {count})")]
    NoCharacter {
        /// The index asked for.
        index: usize,
        /// How many characters there are.
        count: usize,
    },
    /// No track at this index.
    #[error("no track {index} (`{character}` has {count})")]
    NoTrack {
        /// The character.
        character: String,
        /// The index asked for.
        index: usize,
        /// How many tracks it has.
        count: usize,
    },
    /// A track whose values do not fit the blend (not made by the loader or [`Timeline::add_track`]).
    #[error("track `{track}` holds {width} values per key; this state needs {needed}")]
    Width {
        /// The track.
        track: String,
        /// Its width.
        width: usize,
        /// The width the blend needs.
        needed: usize,
    },
    /// A mix the rule set cannot take.
    #[error(transparent)]
    Mix(#[from] MixError),
    /// A state the blend cannot take.
    #[error(transparent)]
    Blend(#[from] BlendError),
    /// A point with a coordinate that is not a finite number.
    #[error("the point has a coordinate that is not a finite number")]
    NotFinite,
    /// A gain outside 0..1.
    #[error("gain {0} is outside 0..1")]
    Gain(f64),
    /// A dampening change naming no region.
    #[error("a dampening change names at least one region")]
    NoRegions,
}

fn check_time(now_s: f64) -> Result<(), LiveError> {
    if now_s.is_finite() && now_s >= 0.0 {
        Ok(())
    } else {
        Err(LiveError::Time(now_s))
    }
}

fn check_transition(transition_s: f64) -> Result<(), LiveError> {
    if transition_s.is_finite() && transition_s >= 0.0 {
        Ok(())
    } else {
        Err(LiveError::Transition(transition_s))
    }
}

fn check_gain(gain: f64) -> Result<(), LiveError> {
    if (0.0..=1.0).contains(&gain) {
        Ok(())
    } else {
        Err(LiveError::Gain(gain))
    }
}

/// Moves `curve` from `from` at `now_s` to `target` over `transition_s`, dropping its
/// keys at or after `now_s`. A transition of 0 (or one too short to be represented
/// after `now_s`) switches just after `now_s`.
fn retarget(
    curve: &mut Curve,
    now_s: f64,
    from: &[f64],
    target: &[f64],
    transition_s: f64,
    ease: Ease,
) {
    curve.truncate_from(now_s);
    curve.push(now_s, Ease::Linear, from);
    let end_s = now_s + transition_s;
    if end_s > now_s {
        curve.push(end_s, ease, target);
    } else {
        curve.push(now_s.next_up(), Ease::Hold, target);
    }
}

impl Character {
    /// Moves track `change.track` from its value at `now_s` to `change.target` over
    /// the transition, in emotion space (`eu`) or in percentages (`average`).
    pub fn set_emotion(
        &mut self,
        rules: &RuleSet,
        blend: BlendMode,
        now_s: f64,
        change: &EmotionChange,
    ) -> Result<(), LiveError> {
        check_time(now_s)?;
        check_transition(change.transition_s)?;
        let target = change.target.values(rules, blend)?;
        let count = self.tracks.len();
        let Some(track) = self.tracks.get_mut(change.track) else {
            return Err(LiveError::NoTrack {
                character: self.name.clone(),
                index: change.track,
                count,
            });
        };
        if track.curve.width() != target.len() {
            return Err(LiveError::Width {
                track: track.name.clone(),
                width: track.curve.width(),
                needed: target.len(),
            });
        }
        let mut from = vec![0.0; target.len()];
        track.curve.sample(now_s, &mut 0, &mut from);
        retarget(
            &mut track.curve,
            now_s,
            &from,
            &target,
            change.transition_s,
            change.ease,
        );
        Ok(())
    }

    /// Starts `voice` at `now_s`: the line playing then is cut there, and lines
    /// scheduled after it are dropped (a character speaks one line at a time, the
    /// latest asked for).
    pub fn start_voice(&mut self, now_s: f64, mut voice: Voice) -> Result<(), LiveError> {
        check_time(now_s)?;
        check_gain(voice.gain)?;
        self.voices.retain(|v| v.start_s < now_s);
        if let Some(playing) = self.voices.last_mut()
            && playing.end_s() > now_s
        {
            playing.duration_s = now_s - playing.start_s;
        }
        voice.start_s = now_s;
        self.voices.push(voice);
        Ok(())
    }

    /// Moves the dampening of `change.layer` in `change.regions` to `change.gain` over
    /// the transition. The envelope on exactly that layer and those regions changes
    /// (a new one, at gain 1 before `now_s`, when there is none); gains of other
    /// envelopes on the same regions still multiply with it.
    pub fn set_dampening(&mut self, now_s: f64, change: &DampeningChange) -> Result<(), LiveError> {
        check_time(now_s)?;
        check_transition(change.transition_s)?;
        check_gain(change.gain)?;
        if change.regions.is_empty() {
            return Err(LiveError::NoRegions);
        }
        let index = match self
            .envelopes
            .iter()
            .rposition(|e| e.layer == change.layer && e.regions == change.regions)
        {
            Some(i) => i,
            None => {
                self.envelopes.push(Envelope {
                    layer: change.layer,
                    regions: change.regions,
                    curve: Curve::new(1),
                });
                self.envelopes.len() - 1
            }
        };
        let curve = &mut self.envelopes[index].curve;
        let mut from = [1.0];
        if !curve.is_empty() {
            curve.sample(now_s, &mut 0, &mut from);
        }
        retarget(
            curve,
            now_s,
            &from,
            &[change.gain],
            change.transition_s,
            Ease::Linear,
        );
        Ok(())
    }
}

impl Timeline {
    fn character_mut(&mut self, index: usize) -> Result<&mut Character, LiveError> {
        let count = self.characters.len();
        self.characters
            .get_mut(index)
            .ok_or(LiveError::NoCharacter { index, count })
    }

    /// Adds an emotion track covering the whole face to character `character`, at the
    /// neutral state, sized for the timeline's blend; returns its index.
    pub fn add_track(&mut self, character: usize, name: &str) -> Result<usize, LiveError> {
        let width = match self.blend {
            BlendMode::Eu => 3,
            BlendMode::Average => self.rules.emotions().len(),
        };
        let mut curve = Curve::new(width);
        curve.push(0.0, Ease::Linear, &vec![0.0; width]);
        let c = self.character_mut(character)?;
        c.tracks.push(Track {
            name: name.to_owned(),
            regions: RegionSet::ALL,
            curve,
        });
        Ok(c.tracks.len() - 1)
    }

    /// [`Character::set_emotion`] on character `character`, with the timeline's rules and blend.
    pub fn set_emotion(
        &mut self,
        character: usize,
        now_s: f64,
        change: &EmotionChange,
    ) -> Result<(), LiveError> {
        let count = self.characters.len();
        let Some(c) = self.characters.get_mut(character) else {
            return Err(LiveError::NoCharacter {
                index: character,
                count,
            });
        };
        c.set_emotion(&self.rules, self.blend, now_s, change)
    }

    /// [`Character::start_voice`] on character `character`.
    pub fn start_voice(
        &mut self,
        character: usize,
        now_s: f64,
        voice: Voice,
    ) -> Result<(), LiveError> {
        self.character_mut(character)?.start_voice(now_s, voice)
    }

    /// [`Character::set_dampening`] on character `character`.
    pub fn set_dampening(
        &mut self,
        character: usize,
        now_s: f64,
        change: &DampeningChange,
    ) -> Result<(), LiveError> {
        self.character_mut(character)?.set_dampening(now_s, change)
    }
}

impl Voice {
    /// Builds a voice line (starting at 0; [`Character::start_voice`] places it) from
    /// its recording and cue file on disk, wherever they are; without a cue file the
    /// audio-only analyser times the recording.
    pub fn from_files(
        audio: &Path,
        cues: Option<&Path>,
        options: &VoiceOptions,
    ) -> Result<BuiltVoice, VoiceError> {
        Voice::from_files_with(audio, cues, options, &FileAccess::unrestricted())
    }

    /// [`Voice::from_files`], reading the files as `access` allows: regular files only,
    /// of bounded size, inside its sandbox if it has one.
    pub fn from_files_with(
        audio: &Path,
        cues: Option<&Path>,
        options: &VoiceOptions,
        access: &FileAccess,
    ) -> Result<BuiltVoice, VoiceError> {
        let read = |what: &'static str, path: &Path, limit: u64| {
            access
                .read(path, limit, &format!("a {what}"))
                .map_err(|source| VoiceError::Read {
                    what,
                    path: path.to_path_buf(),
                    source,
                })
        };
        let audio_bytes = read("audio file", audio, MAX_BINARY_BYTES)?;
        let cue_bytes = cues
            .map(|path| read("cue file", path, MAX_TEXT_BYTES).map(|bytes| (path, bytes)))
            .transpose()?;
        Voice::from_bytes(
            &VoiceFiles {
                audio_path: audio,
                audio: &audio_bytes,
                cues: cue_bytes
                    .as_ref()
                    .map(|(path, bytes)| CueFile { path, bytes }),
                analysis: None,
            },
            options,
        )
    }

    /// Builds a voice line (starting at 0) from its files' bytes, as a game that packs
    /// its assets has them.
    pub fn from_bytes(
        files: &VoiceFiles<'_>,
        options: &VoiceOptions,
    ) -> Result<BuiltVoice, VoiceError> {
        if !(0.0..=1.0).contains(&options.gain) {
            return Err(VoiceError::Gain(options.gain));
        }
        build_voice(files, options, 0.0)
    }
}

#[cfg(test)]
mod tests;
