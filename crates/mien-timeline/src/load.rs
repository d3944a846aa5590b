//! Loading a timeline file: reading it and every file it names (through
//! [`FileAccess`], so only regular files of bounded size, inside the sandbox if there is
//! one), checking all of it against [`mien_core::limits`], and reporting every problem
//! at once with its line and column.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use mien_core::limits::{
    MAX_BINARY_BYTES, MAX_FPS, MAX_FRAMES, MAX_NESTING, MAX_TEXT_BYTES, MAX_TIME_S, MAX_TIME_TEXT,
};
use mien_core::{
    BlendMode, EmotionPoint, MixRules, RegionSet, RuleSet, names_builtin_rule_set,
    point_of_percents, quote_token, seconds,
};
use mien_files::{FileAccess, Sandbox, shown};

use crate::document::{
    RawCharacter, RawEnvelope, RawGaze, RawGazeTarget, RawTimeline, RawTrack, RawVoice,
};
use crate::file_message::file_message;
use crate::gaze::{Direction, Gaze, GazeKey, GazeModel, GazeTarget};
use crate::key_place::{
    KeyAt, PendingCharacter, PendingEnvelope, PendingKey, PendingTrack, Placement, VoiceMarks,
};
use crate::located::{Located, with_numbering};
use crate::problem::{MAX_PROBLEMS, Problem, TimelineError};
use crate::timeline::{Character, DEFAULT_FPS, Timeline, Voice};
use crate::voice_build::{
    AnalysisFile, CueFile, VoiceError, VoiceFiles, VoiceOptions, build_voice,
};
use mien_core::{checked_frame_count, frame_count};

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

/// How a timeline and the files it names are read.
///
/// ```no_run
/// use mien_files::Sandbox;
/// use mien_timeline::{LoadOptions, Timeline};
///
/// let sandbox = Sandbox::new("project".as_ref()).unwrap();
/// let options = LoadOptions::sandboxed(sandbox);
/// match Timeline::load_with("project/scene.ron".as_ref(), &options) {
///     Ok(loaded) => println!("{} frames", loaded.timeline.frame_count()),
///     // Every path that leaves the sandbox is one problem, all of them at once.
///     Err(e) => eprintln!("{e}"),
/// }
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct LoadOptions {
    /// Where the timeline and the files it names may be read: everywhere (the
    /// default), or only inside a sandbox. A character's face is not read by the
    /// loader, but its path is checked against the sandbox too.
    pub access: FileAccess,
    /// A rule set that replaces the timeline's own `rules` (a command's `--rules`);
    /// the timeline's emotions and mixes are checked against it.
    pub rules: Option<RuleSet>,
}

impl LoadOptions {
    /// Options that keep the timeline and every file it names inside `sandbox`.
    pub fn sandboxed(sandbox: Sandbox) -> LoadOptions {
        LoadOptions {
            access: FileAccess::sandboxed(sandbox),
            rules: None,
        }
    }
}

impl Timeline {
    /// Reads and checks the timeline at `path` (RON, or JSON for `.json`) and every
    /// file it names (paths are relative to the timeline's folder), anywhere.
    pub fn load(path: &Path) -> Result<Loaded, TimelineError> {
        Timeline::load_with(path, &LoadOptions::default())
    }

    /// Reads and checks the timeline at `path` and every file it names, as `options`
    /// allow (inside the sandbox, if any).
    pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Loaded, TimelineError> {
        let (name, text, base) = read_file(path, options, "timeline")?;
        Timeline::from_text_with(&name, &text, &base, path, options)
    }

    /// Reads and checks a timeline from `text`; `name` names it in problems and `base`
    /// is the folder its paths are relative to; files it names are read anywhere.
    pub fn from_text(
        name: &str,
        text: &str,
        base: &Path,
        source: &Path,
    ) -> Result<Loaded, TimelineError> {
        Timeline::from_text_with(name, text, base, source, &LoadOptions::default())
    }

    /// [`Timeline::from_text`], reading the files the timeline names as `options` allow.
    pub fn from_text_with(
        name: &str,
        text: &str,
        base: &Path,
        source: &Path,
        options: &LoadOptions,
    ) -> Result<Loaded, TimelineError> {
        let (timeline, _, warnings) = read_document(name, text, base, source, options, None)?;
        Ok(Loaded { timeline, warnings })
    }
}

/// Reads the document at `path` (a `what`: timeline or template) as `options` allow:
/// its name for problems, its text and the folder its paths are relative to.
pub(crate) fn read_file(
    path: &Path,
    options: &LoadOptions,
    what: &str,
) -> Result<(String, String, PathBuf), TimelineError> {
    let name = shown(path);
    let text = options
        .access
        .read_text(path, &format!("a {what}"))
        .map_err(|e| TimelineError {
            problems: vec![
                Problem {
                    file: name.clone(),
                    position: None,
                    message: file_message(&e, what, None),
                }
                .escaped(),
            ],
        })?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    Ok((name, text, base))
}

/// Checks a template's document before it is read as a timeline, noting problems by
/// the number of the value at fault.
pub(crate) type TemplateCheck<'a> = &'a mut dyn FnMut(&RawTimeline, &mut Vec<(usize, String)>);

/// Whether `source` is read as JSON (else RON).
pub(crate) fn is_json(source: &Path) -> bool {
    source
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// Reads and checks a timeline document. With `template`, it is a template: `template`
/// checks it first, and each character's tracks and envelopes come back unplaced (to
/// be placed on each line's voice) instead of placed on the character's voices.
pub(crate) fn read_document(
    name: &str,
    text: &str,
    base: &Path,
    source: &Path,
    options: &LoadOptions,
    template: Option<TemplateCheck<'_>>,
) -> Result<(Timeline, Vec<PendingCharacter>, Vec<String>), TimelineError> {
    let json = is_json(source);
    let raw = parse(text, json, None).map_err(|(position, message)| TimelineError {
        problems: vec![
            Problem {
                file: name.to_owned(),
                position: Some(position),
                message,
            }
            .escaped(),
        ],
    })?;
    let mut checker = Checker {
        base: base.to_path_buf(),
        access: options.access.clone(),
        rules: options.rules.clone(),
        located: Vec::new(),
        external: Vec::new(),
        warnings: Vec::new(),
        keep_pending: template.is_some(),
        pending: Vec::new(),
    };
    if let Some(check) = template {
        check(&raw, &mut checker.located);
    }
    let timeline = checker.check(raw);
    if checker.located.is_empty() && checker.external.is_empty() {
        // A check that noted no problem has built the timeline.
        if let Some(mut timeline) = timeline {
            timeline.source = Some(source.to_path_buf());
            return Ok((timeline, checker.pending, checker.warnings));
        }
    }
    Err(TimelineError {
        problems: checker.problems(name, text, json),
    })
}

/// The problems `located` (by the number of the value at fault) of the document `text`
/// named `name`, placed at their lines and columns.
pub(crate) fn located_error(
    name: &str,
    text: &str,
    json: bool,
    located: Vec<(usize, String)>,
) -> TimelineError {
    let checker = Checker {
        base: PathBuf::new(),
        access: FileAccess::default(),
        rules: None,
        located,
        external: Vec::new(),
        warnings: Vec::new(),
        keep_pending: false,
        pending: Vec::new(),
    };
    TimelineError {
        problems: checker.problems(name, text, json),
    }
}

/// A problem noted while checking: to be placed at a value of the timeline, or
/// already placed in another file.
enum Noted {
    /// At the numbered value of the timeline.
    At(String),
    /// In a file the timeline names.
    Placed(Problem),
}

/// One reading pass; with `fail_at`, the numbered value fails with its message.
fn parse(
    text: &str,
    json: bool,
    fail_at: Option<(usize, String)>,
) -> Result<RawTimeline, ((usize, usize), String)> {
    with_numbering(fail_at, || {
        if json {
            // serde_json stops at 128 levels; the document's types stop far sooner.
            serde_json::from_str::<RawTimeline>(text)
                .map_err(|e| ((e.line().max(1), e.column().max(1)), e.to_string()))
        } else {
            ron::Options::default()
                .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
                .with_recursion_limit(MAX_NESTING)
                .from_str::<RawTimeline>(text)
                .map_err(|e| ((e.span.start.line, e.span.start.col), e.code.to_string()))
        }
    })
}

/// Why `t` cannot be the time `what` of a timeline, if it cannot: it must be finite,
/// ≥ 0 and at most [`MAX_TIME_S`].
pub(crate) fn time_problem(what: &str, t: f64) -> Option<String> {
    if !(t.is_finite() && t >= 0.0) {
        Some(format!(
            "{what} {} is not a number of seconds ≥ 0",
            seconds(t)
        ))
    } else if t > MAX_TIME_S {
        Some(format!(
            "{what} {} is over the limit of {MAX_TIME_TEXT}",
            seconds(t)
        ))
    } else {
        None
    }
}

/// Checks a document, noting problems by the number of the value at fault.
struct Checker {
    base: PathBuf,
    access: FileAccess,
    /// The rule set that replaces the timeline's own, if a command gave one.
    rules: Option<RuleSet>,
    located: Vec<(usize, String)>,
    /// Problems inside other files, with the number of the value naming the file.
    external: Vec<(usize, Problem)>,
    warnings: Vec<String>,
    /// Keep each character's tracks and envelopes unplaced (a template's, placed on
    /// each line's voice later) instead of placing them on the character's voices.
    keep_pending: bool,
    /// The unplaced tracks and envelopes of each character, with `keep_pending`.
    pending: Vec<PendingCharacter>,
}

impl Checker {
    fn problem<T>(&mut self, at: &Located<T>, message: impl Into<String>) {
        self.located.push((at.id, message.into()));
    }

    /// Every problem noted, in the order of the document, placed in `text` (at most
    /// [`MAX_PROBLEMS`], and then one that counts the rest), escaped.
    fn problems(self, name: &str, text: &str, json: bool) -> Vec<Problem> {
        let mut noted: Vec<(usize, Noted)> = self
            .located
            .into_iter()
            .map(|(id, message)| (id, Noted::At(message)))
            .chain(
                self.external
                    .into_iter()
                    .map(|(id, problem)| (id, Noted::Placed(problem))),
            )
            .collect();
        noted.sort_by_key(|(id, _)| *id);
        let more = noted.len().saturating_sub(MAX_PROBLEMS);
        noted.truncate(MAX_PROBLEMS);
        let mut problems: Vec<Problem> = noted
            .into_iter()
            .map(|(id, noted)| match noted {
                Noted::Placed(problem) => problem,
                Noted::At(message) => {
                    let position = match parse(text, json, Some((id, message.clone()))) {
                        Err((position, _)) => Some(position),
                        Ok(_) => None,
                    };
                    Problem {
                        file: name.to_owned(),
                        position,
                        message,
                    }
                }
            })
            .collect();
        if more > 0 {
            problems.push(Problem {
                file: name.to_owned(),
                position: None,
                message: format!(
                    "and {more} more problem(s); only the first {MAX_PROBLEMS} are listed"
                ),
            });
        }
        if problems.is_empty() {
            problems.push(Problem {
                file: name.to_owned(),
                position: None,
                message: "the timeline could not be built from its files".to_owned(),
            });
        }
        problems.into_iter().map(Problem::escaped).collect()
    }

    fn resolve(&self, path: &str) -> PathBuf {
        self.base.join(path)
    }

    /// Reads a text file the timeline names, noting a problem at its path when it
    /// cannot be read (missing, not a regular file, too large, outside the sandbox).
    fn read(&mut self, path: &Located<String>, what: &str) -> Option<(PathBuf, Vec<u8>)> {
        self.read_up_to(path, what, MAX_TEXT_BYTES)
    }

    /// [`Checker::read`] for a file of at most `limit` bytes.
    fn read_up_to(
        &mut self,
        path: &Located<String>,
        what: &str,
        limit: u64,
    ) -> Option<(PathBuf, Vec<u8>)> {
        let resolved = self.resolve(&path.value);
        match self.access.read(&resolved, limit, &format!("a {what}")) {
            Ok(bytes) => Some((resolved, bytes)),
            Err(e) => {
                self.problem(path, file_message(&e, what, Some(&resolved)));
                None
            }
        }
    }

    /// Checks a path the timeline names but mien reads elsewhere (a face), against the
    /// sandbox if any; returns the path to open.
    fn check_path(&mut self, path: &Located<String>, what: &str) -> Option<PathBuf> {
        let resolved = self.resolve(&path.value);
        match self.access.check_read(&resolved) {
            Ok(open) => Some(open),
            Err(e) => {
                self.problem(path, file_message(&e, what, Some(&resolved)));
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
            Some(f) if !(f.value.is_finite() && f.value > 0.0 && f.value <= MAX_FPS) => {
                self.problem(
                    f,
                    format!("fps {} is not a frame rate in (0, {MAX_FPS}]", f.value),
                );
                DEFAULT_FPS
            }
            Some(f) => f.value,
            None => DEFAULT_FPS,
        };
        let rules = match &raw.rules {
            _ if self.rules.is_some() => self.rules.clone(),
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
        let blend = BlendMode::from(raw.blend);
        if raw.characters.value.is_empty() {
            self.problem(&raw.characters, "a timeline has at least one character");
        }
        // The length the timeline gives, where it gives a valid one.
        let given =
            raw.duration_s
                .as_ref()
                .and_then(|d| match time_problem("duration_s", d.value) {
                    Some(message) => {
                        self.problem(d, message);
                        None
                    }
                    None => Some(d.value),
                });
        let mut characters = Vec::new();
        let mut names = BTreeSet::new();
        for c in raw.characters.value.iter() {
            if !names.insert(c.name.value.as_str()) {
                self.problem(
                    &c.name,
                    format!(
                        "character `{}` is defined twice",
                        quote_token(&c.name.value)
                    ),
                );
            }
            if c.name.value.trim().is_empty() {
                self.problem(&c.name, "a character needs a name");
            }
            characters.push(self.character(c, &rules_for_check, blend, fps, given));
        }
        // Gaze keys count toward the length; their tracks are scheduled once it is known.
        let gaze_end = raw
            .characters
            .value
            .iter()
            .filter_map(|c| c.gaze.as_ref())
            .flat_map(|g| g.keys.value.iter().map(|k| k.time_s.value))
            .filter(|&t| time_problem("", t).is_none())
            .fold(0.0, f64::max);
        let end = characters
            .iter()
            .map(Character::end_s)
            .fold(gaze_end, f64::max);
        // An invalid duration_s is a problem already; the timeline is not built then.
        let duration_s = match &raw.duration_s {
            Some(_) => given,
            None => Some(end),
        };
        if let Some(duration_s) = duration_s
            && checked_frame_count(duration_s, fps).is_none()
        {
            let frames = frame_count(duration_s, fps);
            let limit = format!("over the limit of {MAX_FRAMES} frames (24 hours at 60 fps)");
            match (&raw.duration_s, &raw.fps) {
                (Some(d), _) => self.problem(
                    d,
                    format!(
                        "duration_s {} at {fps} fps makes {frames} frames, {limit}",
                        seconds(duration_s)
                    ),
                ),
                (None, Some(f)) => self.problem(
                    f,
                    format!(
                        "the timeline runs to {} (its last key or voice clip), which at {fps} fps makes {frames} frames, {limit}",
                        seconds(duration_s)
                    ),
                ),
                (None, None) => self.problem(
                    &raw.characters,
                    format!(
                        "the timeline runs to {} (its last key or voice clip), which at {fps} fps makes {frames} frames, {limit}",
                        seconds(duration_s)
                    ),
                ),
            }
        }
        let names: Vec<String> = characters.iter().map(|c| c.name.clone()).collect();
        for (i, c) in raw.characters.value.iter().enumerate() {
            if let Some(g) = &c.gaze {
                characters[i].gaze = self.gaze(g, i, &names, duration_s.unwrap_or(end));
            }
        }
        Some(Timeline {
            source: None,
            fps,
            duration_s: duration_s?,
            blend,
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
                Err(_) => self.problem(
                    name,
                    format!(
                        "unknown region `{}` (expected one of: {})",
                        quote_token(&name.value),
                        RegionSet::NAMES.join(", ")
                    ),
                ),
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
        duration_s: Option<f64>,
    ) -> Character {
        let mut character = Character::new(c.name.value.clone());
        // The loader does not read the face (the command that bakes or renders does),
        // but its path must keep to the sandbox like every other.
        character.face = c.face.as_ref().and_then(|f| self.check_path(f, "face"));
        // Nor the rig map that drives it, which belongs with the face.
        character.map = c.map.as_ref().and_then(|m| self.check_path(m, "rig map"));
        // Voices first: keys placed on the line (`at`, `at_word`) resolve against them.
        let mut marks = Vec::new();
        for v in c.voices.iter() {
            let Some((voice, voice_marks)) = self.voice(v, fps) else {
                continue;
            };
            if voice.end_s() > MAX_TIME_S || voice.end_s().is_nan() {
                self.problem(
                    &v.start_s,
                    format!(
                        "this voice clip runs to {}, over the limit of {MAX_TIME_TEXT}",
                        seconds(voice.end_s())
                    ),
                );
                continue;
            }
            if let Some(d) = duration_s
                && voice.end_s() > d + 1.0 / fps
            {
                self.problem(
                    &v.start_s,
                    format!(
                        "this voice clip runs to {}, past the timeline's end at {} (duration_s)",
                        seconds(voice.end_s()),
                        seconds(d)
                    ),
                );
            }
            if let Some(previous) = character.voices.last()
                && voice.start_s < previous.end_s()
            {
                self.problem(
                    &v.start_s,
                    format!(
                        "this voice clip starts at {}, before the previous one ends at {} (one character speaks one line at a time; voice clips are listed in time order)",
                        seconds(voice.start_s),
                        seconds(previous.end_s())
                    ),
                );
            }
            character.voices.push(voice);
            marks.push(voice_marks);
        }
        let mut tracks = Vec::new();
        let mut track_names = BTreeSet::new();
        for (i, t) in c.tracks.iter().enumerate() {
            let track = self.track(t, i, rules, blend);
            if !track_names.insert(track.name.clone())
                && let Some(name) = &t.name
            {
                self.problem(
                    name,
                    format!(
                        "track `{}` is defined twice in `{}`",
                        quote_token(&track.name),
                        quote_token(&c.name.value)
                    ),
                );
            }
            tracks.push(track);
        }
        let envelopes: Vec<PendingEnvelope> =
            c.dampening.iter().map(|e| self.envelope(e)).collect();
        if self.keep_pending {
            self.pending.push(PendingCharacter { tracks, envelopes });
            return character;
        }
        let voices: Vec<(f64, &VoiceMarks)> = character
            .voices
            .iter()
            .map(|v| v.start_s)
            .zip(&marks)
            .collect();
        let placement = Placement::new(&character.name, &voices);
        // A clip that could not be built is a problem already; the keys placed on the
        // line would only repeat it.
        let voices_built = character.voices.len() == c.voices.len();
        let relative: BTreeSet<usize> = tracks
            .iter()
            .flat_map(|t| &t.keys)
            .chain(envelopes.iter().flat_map(|e| &e.keys))
            .filter(|k| !matches!(k.at, KeyAt::Seconds(_)))
            .map(|k| k.id)
            .collect();
        let keep = |(id, _): &(usize, String)| voices_built || !relative.contains(id);
        for track in &tracks {
            let (track, problems) = track.place(&placement);
            self.located.extend(problems.into_iter().filter(keep));
            character.tracks.push(track);
        }
        for envelope in &envelopes {
            let (envelope, problems) = envelope.place(&placement);
            self.located.extend(problems.into_iter().filter(keep));
            character.envelopes.push(envelope);
        }
        character
    }

    /// When a key is, from its `time_s`, `at` or `at_word` (exactly one), and the
    /// number of the value to place its problems at; `None` (a problem noted) when
    /// the key has none, several, or a bad one.
    fn key_at(
        &mut self,
        time_s: &Option<Located<f64>>,
        at: &Option<Located<f64>>,
        at_word: &Option<Located<String>>,
        list_id: usize,
        what: &str,
    ) -> Option<(KeyAt, usize)> {
        let given = [
            time_s.as_ref().map(|t| t.id),
            at.as_ref().map(|a| a.id),
            at_word.as_ref().map(|w| w.id),
        ];
        let ids: Vec<usize> = given.iter().flatten().copied().collect();
        match ids.as_slice() {
            [] => {
                self.located.push((
                    list_id,
                    format!("a {what} needs a time: `time_s` (seconds), `at` (0..1 of the line) or `at_word` (a word of the line)"),
                ));
                None
            }
            [_, second, ..] => {
                self.located.push((
                    *second,
                    format!("a {what} has one of `time_s`, `at` and `at_word`"),
                ));
                None
            }
            [_] => {
                if let Some(t) = time_s {
                    let label = if what == "keyframe" {
                        "keyframe time"
                    } else {
                        "key time"
                    };
                    if let Some(message) = time_problem(label, t.value) {
                        self.problem(t, message);
                        return None;
                    }
                    Some((KeyAt::Seconds(t.value), t.id))
                } else if let Some(a) = at {
                    if let Some(message) = KeyAt::fraction_problem(a.value) {
                        self.problem(a, message);
                        return None;
                    }
                    Some((KeyAt::Fraction(a.value), a.id))
                } else {
                    let w = at_word.as_ref()?;
                    if w.value.trim().is_empty() {
                        self.problem(w, "at_word names a word of the line; it is empty");
                        return None;
                    }
                    Some((KeyAt::Word(w.value.clone()), w.id))
                }
            }
        }
    }

    /// A track checked, its keys still to be placed on the line.
    fn track(
        &mut self,
        t: &RawTrack,
        index: usize,
        rules: &RuleSet,
        blend: BlendMode,
    ) -> PendingTrack {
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
        if t.keys.value.is_empty() {
            self.problem(
                &t.keys,
                format!("track `{}` has no keyframes", quote_token(&name)),
            );
        }
        let mut keys = Vec::new();
        for key in t.keys.value.iter() {
            let Some((at, id)) =
                self.key_at(&key.time_s, &key.at, &key.at_word, t.keys.id, "keyframe")
            else {
                continue;
            };
            let mut percents = vec![0.0; rules.emotions().len()];
            let mut valid = true;
            let point = match (&key.mix, &key.point) {
                (Some(_), Some(_)) | (None, None) => {
                    self.located.push((id, "a keyframe has either `mix` (emotions in percent) or `point` (arousal, valence, agency)".to_owned()));
                    // It still has a time, which the next key must be after.
                    keys.push(PendingKey {
                        at,
                        id,
                        ease: key.ease,
                        values: None,
                    });
                    continue;
                }
                (None, Some(point)) => {
                    let point = EmotionPoint::from(*point);
                    if !point.is_finite() {
                        self.located.push((
                            id,
                            "the keyframe's point has a coordinate that is not a finite number"
                                .to_owned(),
                        ));
                        valid = false;
                    }
                    if blend == BlendMode::Average {
                        self.located.push((
                            id,
                            "the `average` blend needs mixes of emotions; a point has no emotions to average".to_owned(),
                        ));
                        valid = false;
                    }
                    point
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
                                        quote_token(&emotion.value),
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
            // A key with a bad value still has a time, which the next key must be after.
            let values = valid.then(|| match blend {
                BlendMode::Eu => vec![point.arousal, point.valence, point.agency],
                BlendMode::Average => percents,
            });
            keys.push(PendingKey {
                at,
                id,
                ease: key.ease,
                values,
            });
        }
        PendingTrack {
            name,
            regions,
            width,
            keys,
        }
    }

    fn voice(&mut self, v: &RawVoice, fps: f64) -> Option<(Voice, VoiceMarks)> {
        let start_s = v.start_s.value;
        let start_problem = time_problem("start_s", start_s);
        let start_ok = start_problem.is_none();
        if let Some(message) = start_problem {
            self.problem(&v.start_s, message);
        }
        let gain = match &v.gain {
            Some(g) if !(0.0..=1.0).contains(&g.value) => {
                self.problem(g, format!("gain {} is outside 0..1", g.value));
                1.0
            }
            Some(g) => g.value,
            None => 1.0,
        };
        let audio = self.read_up_to(&v.audio, "audio file", MAX_BINARY_BYTES);
        let cues = match &v.cues {
            Some(c) => Some(Some(self.read(c, "cue file")?)),
            None => Some(None),
        };
        let analysis = match &v.audio_fallback {
            Some(a) => Some(Some(self.read(a, "audio analysis file")?)),
            None => Some(None),
        };
        let (audio_path, audio_bytes) = audio?;
        let cues = cues?;
        let analysis = analysis?;
        let files = VoiceFiles {
            audio_path: &audio_path,
            audio: &audio_bytes,
            cues: cues.as_ref().map(|(path, bytes)| CueFile { path, bytes }),
            analysis: analysis
                .as_ref()
                .map(|(path, bytes)| AnalysisFile { path, bytes }),
        };
        let options = VoiceOptions {
            gain,
            fps,
            tier: v.tier.clone(),
        };
        match build_voice(&files, &options, start_s) {
            Ok(built) => {
                self.warnings.extend(built.warnings);
                start_ok.then_some((built.voice, built.marks))
            }
            Err(VoiceError::Cues { path, source }) => {
                let position = source
                    .location
                    .as_ref()
                    .map(|l| (l.line, l.column.unwrap_or(1)));
                let at = v.cues.as_ref().map_or(v.audio.id, |c| c.id);
                self.external.push((
                    at,
                    Problem {
                        file: shown(&path),
                        position,
                        message: source.kind.to_string(),
                    },
                ));
                None
            }
            Err(VoiceError::AnalysisWithCues { .. }) => {
                if let Some(a) = &v.audio_fallback {
                    self.problem(
                        a,
                        "`audio_fallback` applies only to a voice without `cues` (its recording \
                         is then timed by the audio-only analyser); this voice has a cue file",
                    );
                }
                None
            }
            Err(VoiceError::AnalysisParams { path, source }) => {
                let at = v.audio_fallback.as_ref().map_or(v.audio.id, |a| a.id);
                self.external.push((
                    at,
                    Problem {
                        file: shown(&path),
                        position: Some((source.line, source.column)),
                        message: source.message,
                    },
                ));
                None
            }
            Err(e @ VoiceError::Duration { .. }) => {
                match &v.cues {
                    Some(c) => self.problem(c, e.to_string()),
                    None => self.problem(&v.audio, e.to_string()),
                }
                None
            }
            Err(e) => {
                self.problem(&v.audio, e.to_string());
                None
            }
        }
    }

    /// An envelope checked, its keys still to be placed on the line.
    fn envelope(&mut self, e: &RawEnvelope) -> PendingEnvelope {
        let regions = self.regions(&e.regions.value);
        if e.regions.value.is_empty() {
            self.problem(&e.regions, "a dampening envelope names at least one region");
        }
        if e.keys.value.is_empty() {
            self.problem(&e.keys, "a dampening envelope has at least one key");
        }
        let mut keys = Vec::new();
        for key in e.keys.value.iter() {
            let Some((at, id)) = self.key_at(
                &key.time_s,
                &key.at,
                &key.at_word,
                e.keys.id,
                "dampening key",
            ) else {
                continue;
            };
            if !(0.0..=1.0).contains(&key.gain.value) {
                self.problem(
                    &key.gain,
                    format!("gain {} is outside 0..1", key.gain.value),
                );
                continue;
            }
            keys.push(PendingKey {
                at,
                id,
                ease: key.ease,
                values: Some(vec![key.gain.value]),
            });
        }
        PendingEnvelope {
            layer: e.layer,
            regions,
            keys,
        }
    }
}

impl Checker {
    /// The gaze track of character `me` (of `names`), scheduled to cover `0..=end_s`.
    fn gaze(&mut self, g: &RawGaze, me: usize, names: &[String], end_s: f64) -> Option<Gaze> {
        let model = match &g.model {
            None => GazeModel::builtin(),
            Some(path) => {
                let (resolved, bytes) = self.read(path, "gaze model")?;
                let text = String::from_utf8_lossy(&bytes);
                match GazeModel::from_ron(&shown(&resolved), &text) {
                    Ok(model) => model,
                    Err(e) => {
                        self.external.push((path.id, rule_problem(e)));
                        return None;
                    }
                }
            }
        };
        if g.keys.value.is_empty() {
            self.problem(&g.keys, "a gaze track has at least one key");
        }
        let mut keys: Vec<GazeKey> = Vec::new();
        let mut valid = true;
        for key in g.keys.value.iter() {
            let time = key.time_s.value;
            if let Some(message) = time_problem("key time", time) {
                self.problem(&key.time_s, message);
                valid = false;
                continue;
            }
            if let Some(p) = keys.last().map(|k| k.time_s)
                && time <= p
            {
                self.problem(
                    &key.time_s,
                    format!(
                        "gaze key at {} is not after the previous key at {} (keys are in time order)",
                        seconds(time),
                        seconds(p)
                    ),
                );
                valid = false;
                continue;
            }
            let mut next = keys
                .last()
                .cloned()
                .unwrap_or_else(|| GazeKey::viewer(time, 100.0));
            next.time_s = time;
            if let Some(d) = &key.direct {
                if (0.0..=100.0).contains(&d.value) {
                    next.direct_percent = d.value;
                } else {
                    self.problem(
                        d,
                        format!(
                            "direct {} is outside 0..100 (the percent of time at the target)",
                            d.value
                        ),
                    );
                    valid = false;
                }
            }
            match &key.target {
                None => {}
                Some(RawGazeTarget::Viewer) => {
                    next.target = GazeTarget::Viewer;
                    next.direction = Direction::VIEWER;
                }
                Some(RawGazeTarget::Character(name)) => {
                    match names.iter().position(|n| *n == name.value) {
                        Some(j) if j == me => {
                            self.problem(name, "a character does not look at itself");
                            valid = false;
                        }
                        Some(j) => {
                            // Later characters stand to this one's own left (positive yaw).
                            let side = if j > me { 1.0 } else { -1.0 };
                            next.target = GazeTarget::Character(name.value.clone());
                            next.direction = Direction {
                                yaw_deg: side * model.character_yaw_deg,
                                pitch_deg: 0.0,
                            };
                        }
                        None => {
                            self.problem(
                                name,
                                format!(
                                    "no character `{}` to look at (the timeline has: {})",
                                    quote_token(&name.value),
                                    names.join(", ")
                                ),
                            );
                            valid = false;
                        }
                    }
                }
                Some(RawGazeTarget::Point { yaw_deg, pitch_deg }) => {
                    if !(yaw_deg.abs() <= 90.0 && pitch_deg.abs() <= 90.0) {
                        self.problem(
                            &key.time_s,
                            "a gaze point's yaw_deg and pitch_deg are degrees within ±90",
                        );
                        valid = false;
                    }
                    next.target = GazeTarget::Point(Direction {
                        yaw_deg: *yaw_deg,
                        pitch_deg: *pitch_deg,
                    });
                    next.direction = Direction {
                        yaw_deg: *yaw_deg,
                        pitch_deg: *pitch_deg,
                    };
                }
            }
            keys.push(next);
        }
        (valid && !keys.is_empty()).then(|| Gaze::new(&model, g.seed, keys, end_s))
    }
}

fn rule_problem(e: mien_core::LocatedError) -> Problem {
    Problem {
        file: e.source_name,
        position: Some((e.line, e.column)),
        message: e.message,
    }
}

#[cfg(test)]
mod tests;
