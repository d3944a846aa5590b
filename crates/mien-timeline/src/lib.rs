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

mod curve;
mod document;
mod load;
mod located;
mod problem;
mod sampler;
mod timeline;

pub use curve::Curve;
pub use document::{Ease, Layer};
pub use load::{Loaded, TIMELINE_VERSION};
pub use problem::{Problem, TimelineError};
pub use sampler::{SampledFrame, Sampler};
pub use timeline::{Character, DEFAULT_FPS, Envelope, Timeline, Track, Voice, frame_count};
