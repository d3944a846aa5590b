//! A checked timeline: characters with emotion tracks, voice clips and dampening
//! envelopes, and the shared rule set and mixing rules.

use std::path::PathBuf;

use mien_core::{BlendMode, MixRules, RegionSet, RuleSet, checked_frame_count, frame_count};
use mien_speech::SpeechMotion;

use crate::curve::Curve;
use crate::document::Layer;
use crate::gaze::Gaze;

/// The frame rate when a timeline gives none.
pub const DEFAULT_FPS: f64 = 60.0;

/// An emotion track: a curve of points (the `eu` blend) or of percentages per
/// emotion (the `average` blend), applied to its regions.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// The track's name (in logs: `track.<name>.arousal`).
    pub name: String,
    /// The regions the track sets; a later track overrides earlier ones there.
    pub regions: RegionSet,
    /// Points (3 values) or percentages (one per emotion).
    pub curve: Curve,
}

/// A voice clip: its mouth motion placed on the timeline.
#[derive(Debug, Clone, PartialEq)]
pub struct Voice {
    /// When the clip starts (seconds).
    pub start_s: f64,
    /// Its length: the recording's.
    pub duration_s: f64,
    /// The mouth gain (0..1) of the clip's speech layer.
    pub gain: f64,
    /// The recording.
    pub audio: PathBuf,
    /// The cue file, or `None` for a recording timed by the audio-only analyser.
    pub cues: Option<PathBuf>,
    /// The audio-only analyser's parameter file, where the voice names one.
    pub audio_fallback: Option<PathBuf>,
    /// The coarticulated mouth motion, in clip time.
    pub motion: SpeechMotion,
}

impl Voice {
    /// When the clip ends.
    pub fn end_s(&self) -> f64 {
        self.start_s + self.duration_s
    }
}

/// A dampening envelope: keyed gains (0..1) on one layer's regions.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    /// The layer it scales.
    pub layer: Layer,
    /// The regions it scales.
    pub regions: RegionSet,
    /// The gains (1 value per key).
    pub curve: Curve,
}

/// One character.
#[derive(Debug, Clone, PartialEq)]
pub struct Character {
    /// The character's name.
    pub name: String,
    /// The face to bake or render onto, where the timeline names one.
    pub face: Option<PathBuf>,
    /// The rig map that drives the face's targets, where the timeline names one (else
    /// the shipped ARKit and Oculus maps are tried).
    pub map: Option<PathBuf>,
    /// Emotion tracks; later ones override earlier ones on their regions.
    pub tracks: Vec<Track>,
    /// Voice clips, in time order, not overlapping.
    pub voices: Vec<Voice>,
    /// Dampening envelopes; gains on the same layer and region multiply.
    pub envelopes: Vec<Envelope>,
    /// The gaze track, where the character has one (else the eyes are the expression's).
    pub gaze: Option<Gaze>,
}

impl Character {
    /// A character with no track, voice or envelope.
    pub fn new(name: impl Into<String>) -> Character {
        Character {
            name: name.into(),
            face: None,
            map: None,
            tracks: Vec::new(),
            voices: Vec::new(),
            envelopes: Vec::new(),
            gaze: None,
        }
    }

    /// When the character's last key, voice or envelope key ends.
    pub fn end_s(&self) -> f64 {
        let tracks = self.tracks.iter().filter_map(|t| t.curve.end_s());
        let voices = self.voices.iter().map(Voice::end_s);
        let envelopes = self.envelopes.iter().filter_map(|e| e.curve.end_s());
        let gaze = self
            .gaze
            .iter()
            .flat_map(|g| g.keys.iter().map(|k| k.time_s));
        tracks
            .chain(voices)
            .chain(envelopes)
            .chain(gaze)
            .fold(0.0, f64::max)
    }
}

/// A checked timeline.
#[derive(Debug, Clone, PartialEq)]
pub struct Timeline {
    /// The file it was read from, where there is one.
    pub source: Option<PathBuf>,
    /// Frames per second for playback and baking.
    pub fps: f64,
    /// The length (seconds): frames `0 ..= floor(duration · fps + 1e-9)`.
    pub duration_s: f64,
    /// How emotional states become faces.
    pub blend: BlendMode,
    /// The Expression-Unit model.
    pub rules: RuleSet,
    /// How expression is modulated over speech.
    pub mix: MixRules,
    /// The characters, in file order.
    pub characters: Vec<Character>,
}

impl Timeline {
    /// An empty timeline for live use: no characters yet, nothing timed.
    pub fn live(rules: RuleSet, mix: MixRules, blend: BlendMode, fps: f64) -> Timeline {
        Timeline {
            source: None,
            fps,
            duration_s: 0.0,
            blend,
            rules,
            mix,
            characters: Vec::new(),
        }
    }

    /// The number of frames: `floor(duration · fps + 1e-9) + 1`, saturating (see
    /// [`frame_count`]). A loaded timeline's is at most [`MAX_FRAMES`].
    pub fn frame_count(&self) -> usize {
        frame_count(self.duration_s, self.fps)
    }

    /// The number of frames, or `None` where the duration or frame rate is out of
    /// bounds or the count is over [`MAX_FRAMES`] (never for a loaded timeline).
    pub fn checked_frame_count(&self) -> Option<usize> {
        checked_frame_count(self.duration_s, self.fps)
    }

    /// The character called `name`, with its index.
    pub fn character(&self, name: &str) -> Option<(usize, &Character)> {
        self.characters
            .iter()
            .enumerate()
            .find(|(_, c)| c.name == name)
    }
}
