//! Eye gaze: a character's gaze track (keys of `direct`, the percent of time at the
//! target, and the `target`: the viewer, another character or a point), turned into
//! eyeball yaw and pitch, blinks and lids that follow the eyes.
//!
//! The track's schedule is built once, from its keys, its seed and the model
//! (`assets/gaze.ron`); a frame at any `t` is a lookup in it, so frames are the same in
//! any order. The share of time on the target matches `direct` over any stretch of at
//! least the model's `window_s` (5 s) within ±10 points.

mod model;
mod rng;
mod schedule;

use mien_core::{Channel, Frame};

pub use model::{DEFAULT_GAZE_RON, GazeModel};
pub use rng::SplitMix64;
pub use schedule::{Direction, GazeSample};
use schedule::{Schedule, ScheduleKey};

/// What a gaze key looks at.
#[derive(Debug, Clone, PartialEq)]
pub enum GazeTarget {
    /// The viewer (the camera): straight ahead.
    Viewer,
    /// Another character of the timeline, by name, at its place beside this one.
    Character(String),
    /// A direction (degrees from straight at the viewer).
    Point(Direction),
}

impl GazeTarget {
    /// The name in logs: `viewer`, the character's name, or `point`.
    pub fn label(&self) -> &str {
        match self {
            GazeTarget::Viewer => "viewer",
            GazeTarget::Character(name) => name,
            GazeTarget::Point(_) => "point",
        }
    }
}

/// One key of a gaze track: from `time_s` on, `direct_percent` of the time at `target`.
#[derive(Debug, Clone, PartialEq)]
pub struct GazeKey {
    /// When the key takes over (seconds).
    pub time_s: f64,
    /// The percent of time at the target, 0..100.
    pub direct_percent: f64,
    /// What the eyes look at.
    pub target: GazeTarget,
    /// Where the target is (degrees), resolved when the track was built.
    pub direction: Direction,
}

/// A character's gaze track with its schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct Gaze {
    /// The seed of its glances, fixations and blinks.
    pub seed: u64,
    /// The keys, in time order (at least one).
    pub keys: Vec<GazeKey>,
    model: GazeModel,
    schedule: Schedule,
}

impl Gaze {
    /// The track of `keys` (in time order; none means always at the viewer) for `seed`,
    /// scheduled to cover `0..=end_s`.
    pub fn new(model: &GazeModel, seed: u64, mut keys: Vec<GazeKey>, end_s: f64) -> Gaze {
        if keys.is_empty() {
            keys.push(GazeKey::viewer(0.0, 100.0));
        }
        let schedule_keys: Vec<ScheduleKey> = keys
            .iter()
            .map(|k| ScheduleKey {
                time_s: k.time_s,
                direct: k.direct_percent / 100.0,
                target: k.direction,
            })
            .collect();
        let schedule = Schedule::build(model, seed, &schedule_keys, end_s);
        Gaze {
            seed,
            keys,
            model: model.clone(),
            schedule,
        }
    }

    /// A track that looks at the viewer `direct_percent` of the time throughout.
    pub fn constant(model: &GazeModel, seed: u64, direct_percent: f64, end_s: f64) -> Gaze {
        Gaze::new(
            model,
            seed,
            vec![GazeKey::viewer(0.0, direct_percent)],
            end_s,
        )
    }

    /// The model it was built with.
    pub fn model(&self) -> &GazeModel {
        &self.model
    }

    /// The eyes at `t`.
    pub fn sample(&self, t: f64) -> GazeSample {
        self.schedule.sample(t)
    }

    /// The key in force in `sample`.
    pub fn key(&self, sample: &GazeSample) -> &GazeKey {
        &self.keys[sample.key.min(self.keys.len() - 1)]
    }

    /// Puts `sample` on the expression layer `frame`: the eyeball channels (replacing
    /// what the expression set there), the upper lids following the pitch and the
    /// blink closing them, on top of the expression's lids.
    pub fn apply(&self, sample: &GazeSample, frame: &mut Frame) {
        let m = &self.model;
        let yaw = (sample.direction.yaw_deg / m.yaw_full_scale_deg * 100.0).clamp(-100.0, 100.0);
        let pitch =
            (sample.direction.pitch_deg / m.pitch_full_scale_deg * 100.0).clamp(-100.0, 100.0);
        for c in [Channel::YawEyeballLeft, Channel::YawEyeballRight] {
            frame.channels[c.index()] = yaw;
        }
        for c in [Channel::PitchEyeballLeft, Channel::PitchEyeballRight] {
            frame.channels[c.index()] = pitch;
        }
        let p = sample.direction.pitch_deg;
        let follow = if p < 0.0 {
            -p * m.lid_follow_down_percent_per_deg
        } else {
            -p * m.lid_follow_up_percent_per_deg
        };
        for c in [Channel::CloseEyelidTopLeft, Channel::CloseEyelidTopRight] {
            let lid = (frame.channels[c.index()] + follow).clamp(-100.0, 100.0);
            frame.channels[c.index()] = lid + sample.blink * (100.0 - lid);
        }
        for c in [
            Channel::CloseEyelidBottomLeft,
            Channel::CloseEyelidBottomRight,
        ] {
            let lid = frame.channels[c.index()];
            frame.channels[c.index()] =
                (lid + sample.blink * m.blink_bottom_percent).clamp(-100.0, 100.0);
        }
    }
}

impl GazeKey {
    /// A key looking at the viewer.
    pub fn viewer(time_s: f64, direct_percent: f64) -> GazeKey {
        GazeKey {
            time_s,
            direct_percent,
            target: GazeTarget::Viewer,
            direction: Direction::VIEWER,
        }
    }
}

#[cfg(test)]
mod tests;
