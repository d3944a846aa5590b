//! Loading a timeline file: reading it and every file it names, checking all of it,
//! and reporting every problem at once with its line and column.

use std::path::{Path, PathBuf};

use mien_core::{
    BlendMode, MixRules, RegionSet, RuleSet, names_builtin_rule_set, point_of_percents,
};

use crate::curve::Curve;
use crate::document::{RawCharacter, RawEnvelope, RawTimeline, RawTrack, RawVoice};
use crate::located::{Located, with_numbering};
use crate::problem::{Problem, TimelineError};
use crate::timeline::{Character, DEFAULT_FPS, Envelope, Timeline, Track, Voice};
use crate::voice_build::{VoiceError, VoiceFiles, VoiceOptions, build_voice};

/// The timeline format's version.
pub const TIMELINE_VERSION: u64 = 1;

/// A loaded timeline and the warnings its files gave (unknown phonemes, short cue tracks).
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The timeline.
    pub timeline: Timeline,
    /// Warnings, each naming its file.
    pub warnings: Vec<String>,
}

impl Timeline {
    /// Reads and checks the timeline at `path` (RON, or JSON for `.json`) and every
    /// file it names (paths are relative to the timeline's folder).
    pub fn load(path: &Path) -> Result<Loaded, TimelineError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| TimelineError {
            problems: vec![Problem {
                file: name.clone(),
                position: None,
                message: format!("cannot read the timeline: {e}"),
            }],
        })?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Timeline::from_text(&name, &text, &base, path)
    }

    /// Reads and checks a timeline from `text`; `name` names it in problems and `base`
    /// is the folder its paths are relative to.
    pub fn from_text(
        name: &str,
        text: &str,
        base: &Path,
        source: &Path,
    ) -> Result<Loaded, TimelineError> {
        let json = source
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        let raw = parse(text, json, None).map_err(|(position, message)| TimelineError {
            problems: vec![Problem {
                file: name.to_owned(),
                position: Some(position),
                message,
            }],
        })?;
        let mut checker = Checker {
            base: base.to_path_buf(),
            located: Vec::new(),
            external: Vec::new(),
            warnings: Vec::new(),
        };
        let timeline = checker.check(raw);
        if checker.located.is_empty() && checker.external.is_empty() {
            // A check that noted no problem has built the timeline.
            if let Some(mut timeline) = timeline {
                timeline.source = Some(source.to_path_buf());
                return Ok(Loaded {
                    timeline,
                    warnings: checker.warnings,
                });
            }
        }
        let mut problems: Vec<(usize, Problem)> = checker
            .located
            .into_iter()
            .map(|(id, message)| {
                let position = match parse(text, json, Some((id, message.clone()))) {
                    Err((position, _)) => Some(position),
                    Ok(_) => None,
                };
                (
                    id,
                    Problem {
                        file: name.to_owned(),
                        position,
                        message,
                    },
                )
            })
            .collect();
        problems.extend(checker.external);
        problems.sort_by_key(|(id, _)| *id);
        if problems.is_empty() {
            problems.push((
                0,
                Problem {
                    file: name.to_owned(),
                    position: None,
                    message: "the timeline could not be built from its files".to_owned(),
                },
            ));
        }
        Err(TimelineError {
            problems: problems.into_iter().map(|(_, p)| p).collect(),
        })
    }
}

/// One reading pass; with `fail_at`, the numbered value fails with its message.
fn parse(
    text: &str,
    json: bool,
    fail_at: Option<(usize, String)>,
) -> Result<RawTimeline, ((usize, usize), String)> {
    with_numbering(fail_at, || {
        if json {
            serde_json::from_str::<RawTimeline>(text)
                .map_err(|e| ((e.line().max(1), e.column().max(1)), e.to_string()))
        } else {
            ron::Options::default()
                .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
                .from_str::<RawTimeline>(text)
                .map_err(|e| ((e.span.start.line, e.span.start.col), e.code.to_string()))
        }
    })
}

/// Checks a document, noting problems by the number of the value at fault.
struct Checker {
    base: PathBuf,
    located: Vec<(usize, String)>,
    /// Problems inside other files, with the number of the value naming the file.
    external: Vec<(usize, Problem)>,
    warnings: Vec<String>,
}

impl Checker {
    fn problem<T>(&mut self, at: &Located<T>, message: impl Into<String>) {
        self.located.push((at.id, message.into()));
    }

    fn resolve(&self, path: &str) -> PathBuf {
        self.base.join(path)
    }

    /// Reads a file the timeline names, noting a problem at its path when it cannot be read.
    fn read(&mut self, path: &Located<String>, what: &str) -> Option<(PathBuf, Vec<u8>)> {
        let resolved = self.resolve(&path.value);
        match std::fs::read(&resolved) {
            Ok(bytes) => Some((resolved, bytes)),
            Err(e) => {
                self.problem(
                    path,
                    format!("cannot read the {what} `{}`: {e}", resolved.display()),
                );
                None
            }
        }
    }

    fn check(&mut self, raw: RawTimeline) -> Option<Timeline> {
        if raw.version.value != TIMELINE_VERSION {
            self.problem(
                &raw.version,
                format!(
                    "unsupported timeline version {}; this build reads version 1",
                    raw.version.value
                ),
            );
        }
        let fps = match &raw.fps {
            Some(f) if !(f.value.is_finite() && f.value > 0.0 && f.value <= 1000.0) => {
                self.problem(
                    f,
                    format!("fps {} is not a frame rate in (0, 1000]", f.value),
                );
                DEFAULT_FPS
            }
            Some(f) => f.value,
            None => DEFAULT_FPS,
        };
        let rules = match &raw.rules {
            None => Some(RuleSet::default_set()),
            Some(name) if names_builtin_rule_set(&name.value) => {
                let set = RuleSet::builtin(&name.value);
                if set.is_none() {
                    self.problem(
                        name,
                        format!(
                            "no built-in rule set is called `{}` (built in: {}; a rule file's path needs \
                             a path separator or the .ron extension, e.g. ./{}.ron)",
                            mien_core::quote_token(&name.value),
                            RuleSet::builtin_names(),
                            mien_core::quote_token(&name.value)
                        ),
                    );
                }
                set
            }
            Some(path) => self.read(path, "rule file").and_then(|(resolved, bytes)| {
                let text = String::from_utf8_lossy(&bytes);
                match RuleSet::from_ron(&resolved.display().to_string(), &text) {
                    Ok(r) => Some(r),
                    Err(e) => {
                        self.external.push((path.id, rule_problem(e)));
                        None
                    }
                }
            }),
        };
        let mix = match &raw.mix {
            None => Some(MixRules::builtin()),
            Some(path) => self
                .read(path, "mixing-rules file")
                .and_then(|(resolved, bytes)| {
                    match MixRules::from_ron(
                        &resolved.display().to_string(),
                        &String::from_utf8_lossy(&bytes),
                    ) {
                        Ok(m) => Some(m),
                        Err(e) => {
                            self.external.push((
                                path.id,
                                Problem {
                                    file: e.source_name.clone(),
                                    position: Some((e.line, e.column)),
                                    message: e.message,
                                },
                            ));
                            None
                        }
                    }
                }),
        };
        let rules_for_check = rules.clone().unwrap_or_else(RuleSet::default_set);
        if raw.characters.value.is_empty() {
            self.problem(&raw.characters, "a timeline has at least one character");
        }
        let mut characters = Vec::new();
        for c in &raw.characters.value {
            if characters
                .iter()
                .any(|known: &Character| known.name == c.name.value)
            {
                self.problem(
                    &c.name,
                    format!("character `{}` is defined twice", c.name.value),
                );
            }
            if c.name.value.trim().is_empty() {
                self.problem(&c.name, "a character needs a name");
            }
            characters.push(self.character(c, &rules_for_check, raw.blend, fps));
        }
        let end = characters.iter().map(Character::end_s).fold(0.0, f64::max);
        let duration_s = match &raw.duration_s {
            Some(d) if !(d.value.is_finite() && d.value >= 0.0) => {
                self.problem(
                    d,
                    format!("duration_s {} is not a number of seconds ≥ 0", d.value),
                );
                end
            }
            Some(d) => {
                for (raw_c, c) in raw.characters.value.iter().zip(&characters) {
                    for (raw_v, v) in raw_c.voices.iter().zip(&c.voices) {
                        if v.end_s() > d.value + 1.0 / fps {
                            self.problem(
                                &raw_v.start_s,
                                format!(
                                    "this voice clip runs to {} s, past the timeline's end at {} s (duration_s)",
                                    v.end_s(),
                                    d.value
                                ),
                            );
                        }
                    }
                }
                d.value
            }
            None => end,
        };
        Some(Timeline {
            source: None,
            fps,
            duration_s,
            blend: raw.blend,
            rules: rules?,
            mix: mix?,
            characters,
        })
    }

    fn regions(&mut self, names: &[Located<String>]) -> RegionSet {
        let mut set = RegionSet::EMPTY;
        for name in names {
            match name.value.parse::<RegionSet>() {
                Ok(r) => set = set.union(r),
                Err(e) => self.problem(name, e.to_string()),
            }
        }
        set
    }

    fn character(
        &mut self,
        c: &RawCharacter,
        rules: &RuleSet,
        blend: BlendMode,
        fps: f64,
    ) -> Character {
        let mut character = Character::new(c.name.value.clone());
        character.face = c.face.as_ref().map(|f| self.resolve(&f.value));
        for (i, t) in c.tracks.iter().enumerate() {
            let track = self.track(t, i, rules, blend);
            if character
                .tracks
                .iter()
                .any(|known| known.name == track.name)
                && let Some(name) = &t.name
            {
                self.problem(
                    name,
                    format!(
                        "track `{}` is defined twice in `{}`",
                        track.name, c.name.value
                    ),
                );
            }
            character.tracks.push(track);
        }
        for v in &c.voices {
            if let Some(voice) = self.voice(v, fps) {
                if let Some(previous) = character.voices.last()
                    && voice.start_s < previous.end_s()
                {
                    self.problem(
                        &v.start_s,
                        format!(
                            "this voice clip starts at {} s, before the previous one ends at {} s (one character speaks one line at a time; voice clips are listed in time order)",
                            voice.start_s,
                            previous.end_s()
                        ),
                    );
                }
                character.voices.push(voice);
            }
        }
        for e in &c.dampening {
            character.envelopes.push(self.envelope(e));
        }
        character
    }

    fn track(&mut self, t: &RawTrack, index: usize, rules: &RuleSet, blend: BlendMode) -> Track {
        let name = t
            .name
            .as_ref()
            .map_or_else(|| format!("track{}", index + 1), |n| n.value.clone());
        let regions = match &t.regions {
            None => RegionSet::ALL,
            Some(names) => self.regions(names),
        };
        let width = match blend {
            BlendMode::Eu => 3,
            BlendMode::Average => rules.emotions().len(),
        };
        let mut curve = Curve::new(width);
        if t.keys.value.is_empty() {
            self.problem(&t.keys, format!("track `{name}` has no keyframes"));
        }
        let mut previous: Option<f64> = None;
        for key in &t.keys.value {
            let time = key.time_s.value;
            if !(time.is_finite() && time >= 0.0) {
                self.problem(
                    &key.time_s,
                    format!("keyframe time {time} is not a number of seconds ≥ 0"),
                );
                continue;
            }
            if let Some(p) = previous
                && time <= p
            {
                self.problem(
                    &key.time_s,
                    format!("keyframe at {time} s is not after the previous keyframe at {p} s (keyframes are in time order)"),
                );
                continue;
            }
            previous = Some(time);
            let mut percents = vec![0.0; rules.emotions().len()];
            let mut valid = true;
            let point = match (&key.mix, &key.point) {
                (Some(_), Some(_)) | (None, None) => {
                    self.problem(&key.time_s, "a keyframe has either `mix` (emotions in percent) or `point` (arousal, valence, agency)");
                    continue;
                }
                (None, Some(point)) => {
                    if !point.is_finite() {
                        self.problem(
                            &key.time_s,
                            "the keyframe's point has a coordinate that is not a finite number",
                        );
                        valid = false;
                    }
                    if blend == BlendMode::Average {
                        self.problem(
                            &key.time_s,
                            "the `average` blend needs mixes of emotions; a point has no emotions to average",
                        );
                        valid = false;
                    }
                    *point
                }
                (Some(mix), None) => {
                    for (emotion, percent) in mix {
                        match rules
                            .emotions()
                            .iter()
                            .position(|e| e.name == emotion.value)
                        {
                            Some(i) => percents[i] = percent.value,
                            None => {
                                let known: Vec<&str> =
                                    rules.emotions().iter().map(|e| e.name.as_str()).collect();
                                self.problem(
                                    emotion,
                                    format!(
                                        "unknown emotion `{}` (known: {})",
                                        emotion.value,
                                        known.join(", ")
                                    ),
                                );
                                valid = false;
                            }
                        }
                        if !(percent.value.is_finite() && percent.value >= 0.0) {
                            self.problem(
                                percent,
                                format!("strength {}% is not a percentage ≥ 0", percent.value),
                            );
                            valid = false;
                        }
                    }
                    point_of_percents(rules.emotions(), &percents)
                }
            };
            if !valid {
                continue;
            }
            match blend {
                BlendMode::Eu => curve.push(
                    time,
                    key.ease,
                    &[point.arousal, point.valence, point.agency],
                ),
                BlendMode::Average => curve.push(time, key.ease, &percents),
            }
        }
        Track {
            name,
            regions,
            curve,
        }
    }

    fn voice(&mut self, v: &RawVoice, fps: f64) -> Option<Voice> {
        let start_s = v.start_s.value;
        if !(start_s.is_finite() && start_s >= 0.0) {
            self.problem(
                &v.start_s,
                format!("start_s {start_s} is not a number of seconds ≥ 0"),
            );
        }
        let gain = match &v.gain {
            Some(g) if !(0.0..=1.0).contains(&g.value) => {
                self.problem(g, format!("gain {} is outside 0..1", g.value));
                1.0
            }
            Some(g) => g.value,
            None => 1.0,
        };
        let audio = self.read(&v.audio, "audio file");
        let cues = self.read(&v.cues, "cue file");
        let ((audio_path, audio_bytes), (cue_path, cue_bytes)) = (audio?, cues?);
        let files = VoiceFiles {
            audio_path: &audio_path,
            audio: &audio_bytes,
            cues_path: &cue_path,
            cues: &cue_bytes,
        };
        let options = VoiceOptions {
            gain,
            fps,
            tier: v.tier.clone(),
        };
        match build_voice(&files, &options, start_s) {
            Ok(built) => {
                self.warnings.extend(built.warnings);
                Some(built.voice)
            }
            Err(VoiceError::Cues { path, source }) => {
                let position = source
                    .location
                    .as_ref()
                    .map(|l| (l.line, l.column.unwrap_or(1)));
                self.external.push((
                    v.cues.id,
                    Problem {
                        file: path.display().to_string(),
                        position,
                        message: source.kind.to_string(),
                    },
                ));
                None
            }
            Err(e @ VoiceError::Duration { .. }) => {
                self.problem(&v.cues, e.to_string());
                None
            }
            Err(e) => {
                self.problem(&v.audio, e.to_string());
                None
            }
        }
    }

    fn envelope(&mut self, e: &RawEnvelope) -> Envelope {
        let regions = self.regions(&e.regions.value);
        if e.regions.value.is_empty() {
            self.problem(&e.regions, "a dampening envelope names at least one region");
        }
        let mut curve = Curve::new(1);
        if e.keys.value.is_empty() {
            self.problem(&e.keys, "a dampening envelope has at least one key");
        }
        let mut previous: Option<f64> = None;
        for key in &e.keys.value {
            let time = key.time_s.value;
            if !(time.is_finite() && time >= 0.0) {
                self.problem(
                    &key.time_s,
                    format!("key time {time} is not a number of seconds ≥ 0"),
                );
                continue;
            }
            if let Some(p) = previous
                && time <= p
            {
                self.problem(&key.time_s, format!("key at {time} s is not after the previous key at {p} s (keys are in time order)"));
                continue;
            }
            if !(0.0..=1.0).contains(&key.gain.value) {
                self.problem(
                    &key.gain,
                    format!("gain {} is outside 0..1", key.gain.value),
                );
                continue;
            }
            previous = Some(time);
            curve.push(time, key.ease, &[key.gain.value]);
        }
        Envelope {
            layer: e.layer,
            regions,
            curve,
        }
    }
}

fn rule_problem(e: mien_core::RuleFileError) -> Problem {
    Problem {
        file: e.source_name,
        position: Some((e.line, e.column)),
        message: e.message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn timeline(rules: &str) -> String {
        format!(
            "(\n    version: 1,\n{rules}    characters: [(name: \"A\", tracks: [(name: \"t\", keys: [(time_s: 0, mix: {{\"disgust\": 100}})])])],\n)\n"
        )
    }

    fn load(text: &str) -> Result<Loaded, TimelineError> {
        Timeline::from_text("t.ron", text, Path::new("."), Path::new("t.ron"))
    }

    #[test]
    fn rules_by_name_and_the_perceptual_default() {
        let default = load(&timeline("")).unwrap().timeline;
        assert_eq!(default.rules, RuleSet::perceptual());
        let named = load(&timeline("    rules: \"arya2009\",\n"))
            .unwrap()
            .timeline;
        assert_eq!(named.rules, RuleSet::arya2009());
        let perceptual = load(&timeline("    rules: \"perceptual\",\n"))
            .unwrap()
            .timeline;
        assert_eq!(perceptual.rules, RuleSet::perceptual());
    }

    #[test]
    fn an_unknown_name_is_a_located_problem_and_a_path_is_a_file() {
        let err = load(&timeline("    rules: \"paper\",\n")).unwrap_err();
        assert_eq!(err.problems.len(), 1, "{err}");
        let problem = &err.problems[0];
        assert_eq!(problem.position, Some((3, 13)), "{problem}");
        assert!(
            problem
                .message
                .contains("no built-in rule set is called `paper` (built in: arya2009, perceptual"),
            "{problem}"
        );
        let err = load(&timeline("    rules: \"no/such.ron\",\n")).unwrap_err();
        assert!(
            err.problems[0]
                .message
                .contains("cannot read the rule file"),
            "{err}"
        );
    }
}
