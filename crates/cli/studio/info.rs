//! `/api/info`: what the page needs to build its controls: the names of channels,
//! actions, visemes, regions and layers, the rule sets with their emotions (Table 3),
//! the face's weight layout and the timeline's length and voices.

use mien_core::{Action, Channel, Region, Viseme};
use serde::Serialize;

use crate::studio::session::{Content, StudioFace};

#[derive(Serialize)]
struct Info<'a> {
    version: u32,
    /// Bumped at every reload, so the page can tell a pushed change from its own.
    generation: u64,
    /// Why the last reload failed (the content shown is the last good one).
    error: Option<&'a str>,
    channels: Vec<&'static str>,
    actions: Vec<&'static str>,
    visemes: Vec<&'static str>,
    regions: Vec<&'static str>,
    layers: [&'static str; 2],
    rule_sets: Vec<RuleSetInfo<'a>>,
    face: FaceInfo<'a>,
    /// The styles' lights and colours (`assets/render/looks.ron`), which the page
    /// draws the face with as `mien render` does.
    looks: &'static mien_render::Looks,
    timeline: Option<TimelineInfo<'a>>,
}

#[derive(Serialize)]
struct RuleSetInfo<'a> {
    label: &'a str,
    name: &'a str,
    error: Option<&'a str>,
    emotions: Vec<EmotionInfo<'a>>,
}

#[derive(Serialize)]
struct EmotionInfo<'a> {
    name: &'a str,
    /// Arousal, valence, agency (Table 3).
    point: [f64; 3],
}

#[derive(Serialize)]
struct FaceInfo<'a> {
    label: &'a str,
    url: &'static str,
    weight_count: usize,
}

#[derive(Serialize)]
struct TimelineInfo<'a> {
    character: &'a str,
    duration_s: f64,
    fps: f64,
    blend: &'static str,
    voices: Vec<VoiceInfo>,
}

#[derive(Serialize)]
struct VoiceInfo {
    url: String,
    start_s: f64,
    duration_s: f64,
}

/// The info document as JSON.
pub fn info_json(
    content: &Content,
    face: &StudioFace,
    generation: u64,
    error: Option<&str>,
) -> Result<String, serde_json::Error> {
    let info = Info {
        version: 1,
        generation,
        error,
        channels: Channel::ALL.iter().map(|c| c.name()).collect(),
        actions: Action::ALL.iter().map(|a| a.name()).collect(),
        visemes: Viseme::ALL.iter().map(|v| v.name()).collect(),
        regions: Region::ALL.iter().map(|r| r.name()).collect(),
        layers: ["speech", "expression"],
        rule_sets: content
            .rule_sets
            .iter()
            .map(|c| RuleSetInfo {
                label: &c.label,
                name: c.rules.name(),
                error: c.error.as_deref(),
                emotions: c
                    .rules
                    .emotions()
                    .iter()
                    .map(|e| EmotionInfo {
                        name: &e.name,
                        point: [e.point.arousal, e.point.valence, e.point.agency],
                    })
                    .collect(),
            })
            .collect(),
        face: FaceInfo {
            label: &face.label,
            url: "/face",
            weight_count: face.binding.weight_count(),
        },
        looks: mien_render::Looks::shipped(),
        timeline: content.timeline.as_ref().map(|t| {
            let c = &t.characters[0];
            TimelineInfo {
                character: &c.name,
                duration_s: t.duration_s,
                fps: t.fps,
                blend: t.blend.name(),
                voices: c
                    .voices
                    .iter()
                    .enumerate()
                    .map(|(i, v)| VoiceInfo {
                        url: format!("/voice/{i}"),
                        start_s: v.start_s,
                        duration_s: v.duration_s,
                    })
                    .collect(),
            }
        }),
    };
    serde_json::to_string(&info)
}
