//! The studio's answers, computed with the library code `mien eval` and `mien play`
//! use: the page's state becomes a timeline character (the timeline's tracks, or one
//! track held at the page's point or mix, and its dampening plus the sliders'), sampled
//! by the timeline's [`Sampler`] at the page's time, and bound to the face's morph weights.

use mien_core::{Action, BlendMode, Channel, MixRules, RegionSet, RuleSet, Target, Viseme};
use mien_timeline::{
    Character, Ease, EmotionTarget, Envelope, SampledFrame, Sampler, Timeline, Track,
};
use serde::Serialize;

use crate::eval::{FiredRule, fired_rules};
use crate::studio::protocol::{Override, StateRequest, dampening_ron};
use crate::studio::session::{Content, StudioFace};

/// The most points a curves answer has.
const MAX_CURVE_POINTS: usize = 1200;

/// One emotion track's evaluation at the sampled time.
#[derive(Serialize)]
pub struct TrackAnswer<'a> {
    name: &'a str,
    /// Arousal, valence, agency.
    point: [f64; 3],
    /// What the rule set's rules set: the paper's actions (in their order), then the
    /// channels rules name directly (in channel order), e.g. the perceptual set's cheeks,
    /// nose and chin.
    targets: Vec<&'static str>,
    /// Each target's value, in `targets` order.
    actions: Vec<f64>,
    /// The rules that fired.
    fired: Vec<FiredRule<'a>>,
}

/// The face at one time.
#[derive(Serialize)]
pub struct FrameAnswer<'a> {
    t: f64,
    /// Every channel, in `info.channels` order.
    channels: Vec<f64>,
    #[serde(rename = "LipAperture")]
    lip_aperture: f64,
    /// The 15 viseme weights, in `info.visemes` order.
    visemes: Vec<f64>,
    /// The face's morph weights, in the binding's buffer order (each mesh of `/face` names
    /// its slice in `extras.mien`).
    weights: Vec<f32>,
    tracks: Vec<TrackAnswer<'a>>,
    /// The dampening sliders as timeline RON.
    dampening_ron: String,
}

/// Channels, LipAperture and the tracks' points over the whole timeline.
#[derive(Serialize)]
pub struct CurvesAnswer {
    times: Vec<f64>,
    #[serde(rename = "LipAperture")]
    lip_aperture: Vec<f64>,
    /// One list per channel, in `info.channels` order.
    channels: Vec<Vec<f64>>,
    /// Per track, its point at each time.
    points: Vec<Vec<[f64; 3]>>,
}

/// What `rules` sets: the paper's actions that some rule sets (in the paper's order),
/// then the channels rules name directly (in channel order).
fn rule_targets(rules: &RuleSet) -> Vec<Target> {
    let set = |t: Target| rules.rules().iter().any(|r| r.target() == t);
    Action::ALL
        .iter()
        .map(|&a| Target::Action(a))
        .chain(Channel::ALL.iter().map(|&c| Target::Channel(c)))
        .filter(|&t| set(t))
        .collect()
}

/// The character the page's state makes, in a timeline of its own (one character).
pub struct Work {
    timeline: Timeline,
}

impl Work {
    /// The working copy of `content`'s timeline (or an empty live one without a timeline).
    pub fn new(content: &Content) -> Work {
        let timeline = match &content.timeline {
            Some(t) => t.clone(),
            None => {
                let mut t = Timeline::live(
                    content.rule_sets[0].rules.clone(),
                    MixRules::builtin(),
                    BlendMode::Eu,
                    mien_timeline::DEFAULT_FPS,
                );
                t.characters.push(Character::new("studio"));
                t
            }
        };
        Work { timeline }
    }

    /// Makes the working character what `request` asks for on top of `content`.
    fn set(&mut self, content: &Content, request: &StateRequest) -> Result<(), String> {
        let choice = content.rule_sets.get(request.rules).ok_or_else(|| {
            format!(
                "no rule set {} (there are {})",
                request.rules,
                content.rule_sets.len()
            )
        })?;
        let base = content.timeline.as_ref().and_then(|t| t.characters.first());
        let work = &mut self.timeline;
        if work.rules != choice.rules {
            work.rules = choice.rules.clone();
        }
        let state = request.state();
        work.blend = match state {
            Override::None => content.blend(),
            _ => BlendMode::Eu,
        };
        let character = &mut work.characters[0];
        character.tracks = match state {
            Override::None => base.map(|c| c.tracks.clone()).unwrap_or_default(),
            Override::Point(p) => vec![held_track(&p)],
            Override::Mix(parts) => {
                let values = EmotionTarget::Mix(parts)
                    .values(&work.rules, BlendMode::Eu)
                    .map_err(|e| format!("the mix: {e}"))?;
                vec![held_track(&values)]
            }
        };
        if work.blend == BlendMode::Average {
            let needed = work.rules.emotions().len();
            if let Some(t) = character.tracks.iter().find(|t| t.curve.width() != needed) {
                return Err(format!(
                    "the timeline blends by average over {} emotions; rule set {} has {needed}: \
                     pick the timeline's rule set, or drag the point",
                    t.curve.width(),
                    choice.label
                ));
            }
        }
        character.envelopes = base.map(|c| c.envelopes.clone()).unwrap_or_default();
        for d in request.dampening.iter().filter(|d| d.gain != 1.0) {
            let mut curve = mien_timeline::Curve::new(1);
            curve.push(0.0, Ease::Linear, &[d.gain]);
            character.envelopes.push(Envelope {
                layer: d.layer,
                regions: RegionSet::of(&[d.region]),
                curve,
            });
        }
        Ok(())
    }

    /// The time `t` on the timeline, within it.
    fn clamp_time(&self, t: f64) -> f64 {
        t.clamp(0.0, self.timeline.duration_s.max(0.0))
    }

    /// The face at the request's time.
    pub fn frame_json(
        &mut self,
        content: &Content,
        face: &StudioFace,
        request: &StateRequest,
    ) -> Result<String, String> {
        self.set(content, request)?;
        let t = self.clamp_time(request.t);
        let timeline = &self.timeline;
        let character = &timeline.characters[0];
        let mut sampler = Sampler::new(timeline, character);
        let mut sampled = SampledFrame::default();
        sampler.sample(timeline, character, t, &mut sampled);
        let mut weights = vec![0.0; face.binding.weight_count()];
        face.binding
            .weights(&sampled.frame, &mut weights)
            .map_err(|e| e.to_string())?;
        // Eyes the face's bones turn: their weights follow the binding's.
        weights.extend(
            mien_render::gaze_weights(&face.binding, &sampled.frame)
                .into_iter()
                .flatten(),
        );
        let targets = rule_targets(&timeline.rules);
        let tracks = character
            .tracks
            .iter()
            .zip(sampler.evaluations())
            .map(|(track, eval)| TrackAnswer {
                name: &track.name,
                point: [eval.point.arousal, eval.point.valence, eval.point.agency],
                targets: targets.iter().map(|t| t.name()).collect(),
                actions: targets
                    .iter()
                    .map(|t| match *t {
                        Target::Action(a) => eval.action(a),
                        Target::Channel(c) => eval.frame.channels[c as usize],
                    })
                    .collect(),
                fired: fired_rules(&timeline.rules, eval),
            })
            .collect();
        let answer = FrameAnswer {
            t,
            channels: sampled.frame.channels.to_vec(),
            lip_aperture: sampled.lip_aperture,
            visemes: Viseme::ALL
                .iter()
                .map(|&v| sampled.frame.viseme(v))
                .collect(),
            weights,
            tracks,
            dampening_ron: dampening_ron(&request.dampening),
        };
        serde_json::to_string(&answer).map_err(|e| e.to_string())
    }

    /// Channels, LipAperture and the tracks' points over the timeline, at its frame
    /// times (every n-th frame of a long one).
    pub fn curves_json(
        &mut self,
        content: &Content,
        request: &StateRequest,
    ) -> Result<String, String> {
        self.set(content, request)?;
        let timeline = &self.timeline;
        let character = &timeline.characters[0];
        let count = timeline.frame_count();
        let stride = count.div_ceil(MAX_CURVE_POINTS).max(1);
        let mut sampler = Sampler::new(timeline, character);
        let mut sampled = SampledFrame::default();
        let mut answer = CurvesAnswer {
            times: Vec::new(),
            lip_aperture: Vec::new(),
            channels: vec![Vec::new(); Channel::COUNT],
            points: vec![Vec::new(); character.tracks.len()],
        };
        for i in (0..count).step_by(stride) {
            let t = i as f64 / timeline.fps;
            sampler.sample(timeline, character, t, &mut sampled);
            answer.times.push(t);
            answer.lip_aperture.push(sampled.lip_aperture);
            for (list, v) in answer.channels.iter_mut().zip(sampled.frame.channels) {
                list.push(v);
            }
            for (list, eval) in answer.points.iter_mut().zip(sampler.evaluations()) {
                list.push([eval.point.arousal, eval.point.valence, eval.point.agency]);
            }
        }
        serde_json::to_string(&answer).map_err(|e| e.to_string())
    }
}

/// A track over the whole face that holds `values` from the start.
fn held_track(values: &[f64]) -> Track {
    let mut curve = mien_timeline::Curve::new(values.len());
    curve.push(0.0, Ease::Linear, values);
    Track {
        name: "studio".to_owned(),
        regions: RegionSet::ALL,
        curve,
    }
}
