//! The timeline document as written (RON or JSON, `version: 1`), before checking.
//!
//! Every value a later check may object to is [`Located`], so the problem can be
//! reported with its line and column. Every list is bounded by its limit from
//! [`mien_core::limits`] while it is read. Each type is renamed for serde, and says
//! what it expects, so no message names a type of this crate.
//! `timelines/greeting.ron` is the commented example.

use std::collections::BTreeMap;

use mien_core::{BlendMode, EmotionPoint};
use serde::{Deserialize, Serialize};

use crate::bounded::{Characters, EnvelopeKeys, Envelopes, Keys, List, Regions, Tracks, Voices};
use crate::located::Located;

/// A whole timeline file.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "timeline",
    expecting = "a timeline: (version: 1, characters: [...], ...)"
)]
pub(crate) struct RawTimeline {
    pub version: Located<u64>,
    #[serde(default)]
    pub fps: Option<Located<f64>>,
    #[serde(default)]
    pub duration_s: Option<Located<f64>>,
    #[serde(default)]
    pub blend: RawBlend,
    #[serde(default)]
    pub rules: Option<Located<String>>,
    #[serde(default)]
    pub mix: Option<Located<String>>,
    pub characters: Located<List<RawCharacter, Characters>>,
    #[serde(default)]
    pub line: Option<Located<RawLine>>,
}

/// Where a template's voice starts and how long its line runs after it, as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "line",
    expecting = "a line: (start_s: …, tail_s: …)"
)]
pub(crate) struct RawLine {
    #[serde(default)]
    pub start_s: Option<Located<f64>>,
    #[serde(default)]
    pub tail_s: Option<Located<f64>>,
}

/// How emotional states become faces, as written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(
    rename_all = "snake_case",
    rename = "blend",
    expecting = "a blend: eu or average"
)]
pub(crate) enum RawBlend {
    #[default]
    Eu,
    Average,
}

impl From<RawBlend> for BlendMode {
    fn from(b: RawBlend) -> BlendMode {
        match b {
            RawBlend::Eu => BlendMode::Eu,
            RawBlend::Average => BlendMode::Average,
        }
    }
}

/// One character.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "character",
    expecting = "a character: (name: \"…\", tracks: [...], voices: [...], dampening: [...])"
)]
pub(crate) struct RawCharacter {
    pub name: Located<String>,
    #[serde(default)]
    pub face: Option<Located<String>>,
    #[serde(default)]
    pub map: Option<Located<String>>,
    #[serde(default)]
    pub tracks: List<RawTrack, Tracks>,
    #[serde(default)]
    pub voices: List<RawVoice, Voices>,
    #[serde(default)]
    pub dampening: List<RawEnvelope, Envelopes>,
    #[serde(default)]
    pub gaze: Option<RawGaze>,
}

/// A gaze track: where the eyes look and how much of the time (see `timelines/gaze.ron`).
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "gaze",
    expecting = "a gaze track: (seed: …, keys: [(time_s: …, direct: …, target: viewer), ...])"
)]
pub(crate) struct RawGaze {
    #[serde(default)]
    pub seed: u64,
    /// A gaze model file instead of the built-in `assets/gaze.ron`.
    #[serde(default)]
    pub model: Option<Located<String>>,
    pub keys: Located<List<RawGazeKey, Keys>>,
}

/// One key of a gaze track; `direct` and `target` default to the previous key's.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "gaze_key",
    expecting = "a gaze key: (time_s: …, direct: 0..100, target: viewer | character(\"…\") | point(yaw_deg: …, pitch_deg: …))"
)]
pub(crate) struct RawGazeKey {
    pub time_s: Located<f64>,
    #[serde(default)]
    pub direct: Option<Located<f64>>,
    #[serde(default)]
    pub target: Option<RawGazeTarget>,
}

/// What a gaze key looks at, as written.
#[derive(Debug, Deserialize)]
#[serde(
    rename_all = "snake_case",
    rename = "gaze_target",
    expecting = "a gaze target: viewer, character(\"…\") or point(yaw_deg: …, pitch_deg: …)"
)]
pub(crate) enum RawGazeTarget {
    Viewer,
    Character(Located<String>),
    Point { yaw_deg: f64, pitch_deg: f64 },
}

/// An emotion track.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "track",
    expecting = "an emotion track: (name: \"…\", keys: [...])"
)]
pub(crate) struct RawTrack {
    #[serde(default)]
    pub name: Option<Located<String>>,
    #[serde(default)]
    pub regions: Option<List<Located<String>, Regions>>,
    pub keys: Located<List<RawKey, Keys>>,
}

/// How a keyframe is eased into from the one before it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(
    rename_all = "snake_case",
    rename = "ease",
    expecting = "an easing: hold, linear, smooth or cubic"
)]
pub enum Ease {
    /// Keep the previous value until this key's time, then jump.
    Hold,
    /// A straight line.
    #[default]
    Linear,
    /// Smoothstep: starts and ends at rest.
    Smooth,
    /// A Catmull-Rom curve through the neighbouring keys: smooth across keys.
    Cubic,
}

/// One emotion keyframe: a mix or a point.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "keyframe",
    expecting = "a keyframe: (time_s: …, mix: {…}) or (time_s: …, point: (…)); `at: 0.0..1.0` or `at_word: \"…\"` instead of time_s place it on the line"
)]
pub(crate) struct RawKey {
    #[serde(default)]
    pub time_s: Option<Located<f64>>,
    #[serde(default)]
    pub at: Option<Located<f64>>,
    #[serde(default)]
    pub at_word: Option<Located<String>>,
    #[serde(default)]
    pub mix: Option<BTreeMap<Located<String>, Located<f64>>>,
    #[serde(default)]
    pub point: Option<RawPoint>,
    #[serde(default)]
    pub ease: Ease,
}

/// A keyframe's point in emotion space, as written.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "point",
    expecting = "a point: (arousal: …, valence: …, agency: …)"
)]
pub(crate) struct RawPoint {
    pub arousal: f64,
    pub valence: f64,
    pub agency: f64,
}

impl From<RawPoint> for EmotionPoint {
    fn from(p: RawPoint) -> EmotionPoint {
        EmotionPoint::new(p.arousal, p.valence, p.agency)
    }
}

/// One voice clip.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "voice",
    expecting = "a voice clip: (start_s: …, audio: \"…\", cues: \"…\")"
)]
pub(crate) struct RawVoice {
    pub start_s: Located<f64>,
    pub audio: Located<String>,
    #[serde(default)]
    pub cues: Option<Located<String>>,
    #[serde(default)]
    pub tier: Option<String>,
    #[serde(default)]
    pub gain: Option<Located<f64>>,
    #[serde(default)]
    pub audio_fallback: Option<Located<String>>,
}

/// Which layer a dampening envelope scales.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(
    rename_all = "snake_case",
    rename = "layer",
    expecting = "a layer: speech, expression or both"
)]
pub enum Layer {
    /// The speech (lip-sync) layer.
    Speech,
    /// The expression (emotion) layer.
    Expression,
    /// Both layers.
    Both,
}

/// A dampening envelope.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "envelope",
    expecting = "a dampening envelope: (layer: …, regions: [...], keys: [...])"
)]
pub(crate) struct RawEnvelope {
    pub layer: Layer,
    pub regions: Located<List<Located<String>, Regions>>,
    pub keys: Located<List<RawGainKey, EnvelopeKeys>>,
}

/// One keyframe of a dampening envelope.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    rename = "gain_key",
    expecting = "a dampening key: (time_s: …, gain: …), or with `at: 0.0..1.0` or `at_word: \"…\"` instead of time_s"
)]
pub(crate) struct RawGainKey {
    #[serde(default)]
    pub time_s: Option<Located<f64>>,
    #[serde(default)]
    pub at: Option<Located<f64>>,
    #[serde(default)]
    pub at_word: Option<Located<String>>,
    pub gain: Located<f64>,
    #[serde(default)]
    pub ease: Ease,
}
