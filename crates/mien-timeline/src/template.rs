//! Templates: a timeline with one character and no voice clips, whose keys may be
//! placed on the line (`at`, `at_word`); each line of `mien lines` gives it a voice.
//!
//! The template is read and checked once (rule set, mixing rules, the character's
//! tracks and envelopes); [`Template::line`] only places the keys on a line's voice.
//! `timelines/line_template.ron` is the commented example.

use std::path::Path;

use mien_core::limits::MAX_FRAMES;
use mien_core::{checked_frame_count, quote_token, seconds};

use crate::document::RawTimeline;
use crate::key_place::{PendingCharacter, Placement};
use crate::load::{LoadOptions, is_json, located_error, read_document, read_file, time_problem};
use crate::problem::{Problem, TimelineError};
use crate::timeline::{Character, Timeline};
use crate::voice_build::BuiltVoice;

/// Where a line's voice starts when the template's `line` does not say (seconds).
pub const DEFAULT_LINE_START_S: f64 = 0.25;
/// How long a line runs after its voice ends when the template's `line` does not say.
pub const DEFAULT_LINE_TAIL_S: f64 = 0.25;

/// Where a template's voice starts and how long its line runs after the voice ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineTiming {
    /// When the voice starts (seconds).
    pub start_s: f64,
    /// How long the line runs after the voice ends (seconds).
    pub tail_s: f64,
}

impl Default for LineTiming {
    fn default() -> LineTiming {
        LineTiming {
            start_s: DEFAULT_LINE_START_S,
            tail_s: DEFAULT_LINE_TAIL_S,
        }
    }
}

/// A checked template, ready to be given a voice per line.
///
/// ```no_run
/// use mien_timeline::{Template, Voice, VoiceOptions};
///
/// let template = Template::load("timelines/line_template.ron".as_ref()).unwrap();
/// let voice = Voice::from_files(
///     "assets/voices/en_greeting.wav".as_ref(),
///     Some("assets/voices/en_greeting.TextGrid".as_ref()),
///     &VoiceOptions { fps: template.timeline().fps, ..VoiceOptions::default() },
/// )
/// .unwrap();
/// let line = template.line(&voice, None).unwrap();
/// println!("{} frames", line.frame_count());
/// ```
#[derive(Debug, Clone)]
pub struct Template {
    name: String,
    text: String,
    json: bool,
    /// The timeline without its character's tracks, envelopes and voices.
    timeline: Timeline,
    pending: PendingCharacter,
    line: LineTiming,
    warnings: Vec<String>,
}

impl Template {
    /// Reads and checks the template at `path` (RON, or JSON for `.json`), anywhere.
    pub fn load(path: &Path) -> Result<Template, TimelineError> {
        Template::load_with(path, &LoadOptions::default())
    }

    /// Reads and checks the template at `path` as `options` allow.
    pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Template, TimelineError> {
        let (name, text, base) = read_file(path, options, "template")?;
        Template::from_text_with(&name, &text, &base, path, options)
    }

    /// Reads and checks a template from `text`; `name` names it in problems, `base` is
    /// the folder its paths are relative to, `source` its path (`.json` reads JSON).
    pub fn from_text_with(
        name: &str,
        text: &str,
        base: &Path,
        source: &Path,
        options: &LoadOptions,
    ) -> Result<Template, TimelineError> {
        let mut line = LineTiming::default();
        let mut check = |raw: &RawTimeline, problems: &mut Vec<(usize, String)>| {
            check(raw, &mut line, problems)
        };
        let (timeline, mut pending, warnings) =
            read_document(name, text, base, source, options, Some(&mut check))?;
        let pending = pending.pop().ok_or_else(|| TimelineError {
            problems: vec![Problem {
                file: name.to_owned(),
                position: None,
                message: "a template has one character".into(),
            }],
        })?;
        Ok(Template {
            name: name.to_owned(),
            text: text.to_owned(),
            json: is_json(source),
            timeline,
            pending,
            line,
            warnings,
        })
    }

    /// The template as a timeline: its frame rate, rule set, mixing rules and one
    /// character (name, face and rig map), without tracks, envelopes or voices.
    pub fn timeline(&self) -> &Timeline {
        &self.timeline
    }

    /// The template's one character.
    pub fn character(&self) -> &Character {
        &self.timeline.characters[0]
    }

    /// Where each line's voice starts and how long the line runs after it.
    pub fn line_timing(&self) -> LineTiming {
        self.line
    }

    /// The warnings its files gave.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The names of the character's emotion tracks, in file order.
    pub fn track_names(&self) -> impl Iterator<Item = &str> {
        self.pending.tracks.iter().map(|t| t.name.as_str())
    }

    /// The template spoken with `voice`: the voice starts at the line's `start_s`, keys
    /// placed on the line resolve against it, and the line ends `tail_s` after it.
    /// With `arc`, only the emotion track of that name is used (else every track, in
    /// file order); dampening envelopes are always used. Problems are placed in the
    /// template (a word the line does not have, keys out of order on this line).
    pub fn line(&self, voice: &BuiltVoice, arc: Option<&str>) -> Result<Timeline, TimelineError> {
        let tracks: Vec<_> = match arc {
            None => self.pending.tracks.iter().collect(),
            Some(arc) => {
                let track: Vec<_> = self
                    .pending
                    .tracks
                    .iter()
                    .filter(|t| t.name == arc)
                    .collect();
                if track.is_empty() {
                    let known: Vec<String> = self
                        .track_names()
                        .map(|n| format!("`{}`", quote_token(n)))
                        .collect();
                    return Err(self.unplaced(format!(
                        "no track `{}` in the template (tracks: {})",
                        quote_token(arc),
                        known.join(", ")
                    )));
                }
                track
            }
        };
        let mut placed = voice.voice.clone();
        placed.start_s = self.line.start_s;
        let duration_s = placed.end_s() + self.line.tail_s;
        if checked_frame_count(duration_s, self.timeline.fps).is_none() {
            return Err(self.unplaced(format!(
                "the line runs to {}, which at {} fps is over the limit of {MAX_FRAMES} frames",
                seconds(duration_s),
                self.timeline.fps
            )));
        }
        let mut character = self.character().clone();
        let placement = Placement::new(&character.name, &[(placed.start_s, &voice.marks)]);
        let mut problems = Vec::new();
        for track in tracks {
            let (track, mut p) = track.place(&placement);
            problems.append(&mut p);
            character.tracks.push(track);
        }
        for envelope in &self.pending.envelopes {
            let (envelope, mut p) = envelope.place(&placement);
            problems.append(&mut p);
            character.envelopes.push(envelope);
        }
        if !problems.is_empty() {
            return Err(located_error(&self.name, &self.text, self.json, problems));
        }
        character.voices.push(placed);
        Ok(Timeline {
            duration_s,
            characters: vec![character],
            ..self.timeline.clone()
        })
    }

    fn unplaced(&self, message: String) -> TimelineError {
        TimelineError {
            problems: vec![
                Problem {
                    file: self.name.clone(),
                    position: None,
                    message,
                }
                .escaped(),
            ],
        }
    }
}

/// The checks a template passes beyond a timeline's, and its `line`.
fn check(raw: &RawTimeline, line: &mut LineTiming, problems: &mut Vec<(usize, String)>) {
    let characters = &raw.characters.value;
    if characters.len() != 1 {
        problems.push((
            raw.characters.id,
            format!(
                "a template has one character, the one who speaks every line; this one has {}",
                characters.len()
            ),
        ));
    }
    for c in characters.iter() {
        if let Some(v) = c.voices.first() {
            problems.push((
                v.start_s.id,
                format!(
                    "a template has no voice clips: each line of `mien lines` gives `{}` its voice",
                    quote_token(&c.name.value)
                ),
            ));
        }
    }
    if let Some(d) = &raw.duration_s {
        problems.push((
            d.id,
            "a template's length is its line's (line.start_s + the voice + line.tail_s); remove duration_s".into(),
        ));
    }
    if let Some(l) = &raw.line {
        if let Some(s) = &l.value.start_s {
            match time_problem("line.start_s", s.value) {
                Some(message) => problems.push((s.id, message)),
                None => line.start_s = s.value,
            }
        }
        if let Some(t) = &l.value.tail_s {
            match time_problem("line.tail_s", t.value) {
                Some(message) => problems.push((t.id, message)),
                None => line.tail_s = t.value,
            }
        }
    }
}

#[cfg(test)]
mod tests;
