//! Timelines for mien: emotion keyframes mixed in emotion space, the expression
//! layer modulated over the speech layer with per-region dampening, sampled at any
//! time into frames.
//!
//! ```no_run
//! use mien_timeline::{SampledFrame, Sampler, Timeline};
//!
//! let loaded = Timeline::load("timelines/greeting.ron".as_ref()).unwrap();
//! let timeline = &loaded.timeline;
//! let character = &timeline.characters[0];
//! let mut sampler = Sampler::new(timeline, character);
//! let mut frame = SampledFrame::default();
//! for i in 0..timeline.frame_count() {
//!     sampler.sample(timeline, character, i as f64 / timeline.fps, &mut frame);
//! }
//! ```

mod bounded;
mod clock;
mod curve;
mod document;
mod engine;
mod file_message;
mod gaze;
mod key_place;
mod live;
mod load;
mod located;
mod problem;
mod sampler;
mod template;
mod timeline;
mod voice_build;

pub use clock::{AudioClock, Clock, ManualClock, WallClock};
pub use curve::Curve;
pub use document::{Ease, Layer};
pub use engine::{
    Command, DEFAULT_CAPACITY, Engine, EngineError, EngineFrame, EngineOptions, EngineStats,
    MAX_TRACK_POINTS, Mode, RejectedCommand,
};
pub use gaze::{
    DEFAULT_GAZE_RON, Direction, Gaze, GazeKey, GazeModel, GazeSample, GazeTarget, SplitMix64,
};
pub use key_place::VoiceMarks;
pub use live::{DampeningChange, EmotionChange, EmotionTarget, LiveError};
pub use load::{LoadOptions, Loaded, TIMELINE_VERSION};
pub use mien_core::{checked_frame_count, frame_count};
pub use problem::{MAX_PROBLEMS, Problem, TimelineError};
pub use sampler::{SampledFrame, Sampler};
pub use template::{DEFAULT_LINE_START_S, DEFAULT_LINE_TAIL_S, LineTiming, Template};
pub use timeline::{Character, DEFAULT_FPS, Envelope, Timeline, Track, Voice};
pub use voice_build::{
    AUDIO_ONLY_FPS, AnalysisFile, BuiltVoice, CueFile, VoiceError, VoiceFiles, VoiceOptions,
};
