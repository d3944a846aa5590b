//! The timeline document as written (RON or JSON, `version: 1`), before checking.
//!
//! Every value a later check may object to is [`Located`], so the problem can be
//! reported with its line and column. `timelines/greeting.ron` is the commented example.

use std::collections::BTreeMap;

use mien_core::{BlendMode, EmotionPoint};
use serde::Deserialize;

use crate::located::Located;

/// A whole timeline file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTimeline {
    pub version: Located<u64>,
    #[serde(default)]
    pub fps: Option<Located<f64>>,
    #[serde(default)]
    pub duration_s: Option<Located<f64>>,
    #[serde(default)]
    pub blend: BlendMode,
    #[serde(default)]
    pub rules: Option<Located<String>>,
    #[serde(default)]
    pub mix: Option<Located<String>>,
    pub characters: Located<Vec<RawCharacter>>,
}

/// One character.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCharacter {
    pub name: Located<String>,
    #[serde(default)]
    pub face: Option<Located<String>>,
    #[serde(default)]
    pub tracks: Vec<RawTrack>,
    #[serde(default)]
    pub voices: Vec<RawVoice>,
    #[serde(default)]
    pub dampening: Vec<RawEnvelope>,
}

/// An emotion track.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTrack {
    #[serde(default)]
    pub name: Option<Located<String>>,
    #[serde(default)]
    pub regions: Option<Vec<Located<String>>>,
    pub keys: Located<Vec<RawKey>>,
}

/// How a keyframe is eased into from the one before it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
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
#[serde(deny_unknown_fields)]
pub(crate) struct RawKey {
    pub time_s: Located<f64>,
    #[serde(default)]
    pub mix: Option<BTreeMap<Located<String>, Located<f64>>>,
    #[serde(default)]
    pub point: Option<EmotionPoint>,
    #[serde(default)]
    pub ease: Ease,
}

/// One voice clip.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawVoice {
    pub start_s: Located<f64>,
    pub audio: Located<String>,
    pub cues: Located<String>,
    #[serde(default)]
    pub tier: Option<String>,
    #[serde(default)]
    pub gain: Option<Located<f64>>,
}

/// Which layer a dampening envelope scales.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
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
#[serde(deny_unknown_fields)]
pub(crate) struct RawEnvelope {
    pub layer: Layer,
    pub regions: Located<Vec<Located<String>>>,
    pub keys: Located<Vec<RawGainKey>>,
}

/// One keyframe of a dampening envelope.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawGainKey {
    pub time_s: Located<f64>,
    pub gain: Located<f64>,
    #[serde(default)]
    pub ease: Ease,
}
