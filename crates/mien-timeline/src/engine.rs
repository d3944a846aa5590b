//! The engine: a thread that samples one character's frames and sends them over a
//! bounded channel, offline (lossless, paced by the consumer) or in real time (paced
//! by a clock it is given; a slow consumer gets the newest frames), with live control
//! over a command channel.
//!
//! ```
//! use std::sync::Arc;
//! use mien_core::{BlendMode, MixRules, RuleSet};
//! use mien_timeline::{Character, Engine, EngineOptions, ManualClock, Mode, Timeline};
//!
//! let mut timeline = Timeline::live(RuleSet::arya2009(), MixRules::builtin(), BlendMode::Eu, 60.0);
//! timeline.characters.push(Character::new("Mia"));
//! timeline.add_track(0, "mood").unwrap();
//! let clock = ManualClock::new();
//! let options = EngineOptions { endless: true, ..EngineOptions::new(Mode::RealTime) };
//! let engine = Engine::spawn(timeline, Arc::new(clock.clone()), options).unwrap();
//! let first = engine.frames().recv().unwrap();
//! assert_eq!(first.index, 0);
//! clock.set(0.5);
//! let later = engine.frames().recv().unwrap();
//! assert_eq!(later.index, 30);
//! let stats = engine.shutdown().unwrap();
//! assert_eq!(stats.frames_skipped, 29);
//! ```

mod command;
mod worker;

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::thread::JoinHandle;

use crossbeam_channel::{Receiver, Sender};
use mien_core::EmotionPoint;

use crate::clock::Clock;
use crate::sampler::SampledFrame;
use crate::timeline::Timeline;

pub use command::{Command, RejectedCommand};

/// How many tracks' points an [`EngineFrame`] carries.
pub const MAX_TRACK_POINTS: usize = 8;

/// The channel capacity of [`EngineOptions::new`].
pub const DEFAULT_CAPACITY: usize = 4;

/// How many rejected commands wait to be read before more are only counted.
const REJECTED_CAPACITY: usize = 64;

/// How the engine paces its frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Every frame in order, as fast as the consumer takes them; the clock is not read.
    Offline,
    /// The frame due on the clock; a slow consumer gets the newest frames, and the
    /// frames it misses are counted.
    RealTime,
}

/// What the engine runs and how.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EngineOptions {
    /// The index of the character to sample.
    pub character: usize,
    /// Offline or real time.
    pub mode: Mode,
    /// How many frames the channel holds (at least 1).
    pub capacity: usize,
    /// Run until stopped (live timelines) instead of ending after the timeline's last frame.
    pub endless: bool,
}

impl EngineOptions {
    /// The first character, in `mode`, with [`DEFAULT_CAPACITY`], ending with the timeline.
    pub fn new(mode: Mode) -> EngineOptions {
        EngineOptions {
            character: 0,
            mode,
            capacity: DEFAULT_CAPACITY,
            endless: false,
        }
    }
}

/// One frame as the engine sends it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineFrame {
    /// The frame's index: its time is `index / fps`.
    pub index: u64,
    /// The sampled face.
    pub sampled: SampledFrame,
    points: [EmotionPoint; MAX_TRACK_POINTS],
    point_count: usize,
}

impl EngineFrame {
    /// The frame's time (seconds).
    pub fn time_s(&self) -> f64 {
        self.sampled.time_s
    }

    /// Each track's point in emotion space (the first [`MAX_TRACK_POINTS`] tracks).
    pub fn points(&self) -> &[EmotionPoint] {
        &self.points[..self.point_count]
    }
}

/// What the engine has done so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EngineStats {
    /// Frames put into the channel.
    pub frames_sent: u64,
    /// Frames sent but replaced in a full channel by newer ones before the consumer
    /// took them (real time).
    pub frames_replaced: u64,
    /// Frames never sampled because the clock had passed them (real time).
    pub frames_skipped: u64,
    /// The index of the last frame sent.
    pub last_index: Option<u64>,
    /// Commands applied.
    pub commands_applied: u64,
    /// Commands refused (each also sent on [`Engine::rejected`] while there is room).
    pub commands_rejected: u64,
}

impl EngineStats {
    /// Frames the consumer did not get: replaced plus skipped (0 offline).
    pub fn frames_dropped(&self) -> u64 {
        self.frames_replaced + self.frames_skipped
    }
}

/// The counters the worker updates and the handle reads.
#[derive(Debug, Default)]
struct SharedStats {
    frames_sent: AtomicU64,
    frames_replaced: AtomicU64,
    frames_skipped: AtomicU64,
    /// The last index sent plus one; 0 before the first.
    sent_through: AtomicU64,
    commands_applied: AtomicU64,
    commands_rejected: AtomicU64,
}

impl SharedStats {
    fn snapshot(&self) -> EngineStats {
        let sent_through = self.sent_through.load(Ordering::Acquire);
        EngineStats {
            frames_sent: self.frames_sent.load(Ordering::Acquire),
            frames_replaced: self.frames_replaced.load(Ordering::Acquire),
            frames_skipped: self.frames_skipped.load(Ordering::Acquire),
            last_index: sent_through.checked_sub(1),
            commands_applied: self.commands_applied.load(Ordering::Acquire),
            commands_rejected: self.commands_rejected.load(Ordering::Acquire),
        }
    }
}

/// Why an engine could not start or did not end cleanly.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    /// No character at the index asked for.
    #[error("no character {index} (the timeline has {count})")]
    NoCharacter {
        /// The index asked for.
        index: usize,
        /// How many characters there are.
        count: usize,
    },
    /// A channel capacity of 0: real time needs room for the newest frame.
    #[error("the frame channel needs a capacity of at least 1")]
    ZeroCapacity,
    /// A frame rate that is not a positive number.
    #[error("fps {0} is not a positive frame rate")]
    Fps(f64),
    /// The operating system refused the thread.
    #[error("cannot start the engine thread: {0}")]
    Spawn(#[source] std::io::Error),
    /// The engine thread panicked.
    #[error("the engine thread panicked")]
    Panicked,
}

/// A running engine: its frames, its command channel and its counters.
///
/// Dropping it stops the thread and waits for it.
#[derive(Debug)]
pub struct Engine {
    frames: Receiver<EngineFrame>,
    commands: Sender<Command>,
    rejected: Receiver<RejectedCommand>,
    stats: Arc<SharedStats>,
    thread: Option<JoinHandle<()>>,
}

impl Engine {
    /// Starts an engine sampling `options.character` of `timeline`; `clock` paces it
    /// in real time.
    pub fn spawn(
        timeline: Timeline,
        clock: Arc<dyn Clock>,
        options: EngineOptions,
    ) -> Result<Engine, EngineError> {
        if options.character >= timeline.characters.len() {
            return Err(EngineError::NoCharacter {
                index: options.character,
                count: timeline.characters.len(),
            });
        }
        if options.capacity == 0 {
            return Err(EngineError::ZeroCapacity);
        }
        if !(timeline.fps.is_finite() && timeline.fps > 0.0) {
            return Err(EngineError::Fps(timeline.fps));
        }
        let (frames_tx, frames) = crossbeam_channel::bounded(options.capacity);
        let (commands, commands_rx) = crossbeam_channel::unbounded();
        let (rejected_tx, rejected) = crossbeam_channel::bounded(REJECTED_CAPACITY);
        let stats = Arc::new(SharedStats::default());
        let worker = worker::Worker::new(worker::Parts {
            timeline,
            character: options.character,
            clock,
            mode: options.mode,
            endless: options.endless,
            frames: frames_tx,
            drain: (options.mode == Mode::RealTime).then(|| frames.clone()),
            commands: commands_rx,
            rejected: rejected_tx,
            stats: Arc::clone(&stats),
        });
        let thread = std::thread::Builder::new()
            .name("mien-engine".into())
            .spawn(move || worker.run())
            .map_err(EngineError::Spawn)?;
        Ok(Engine {
            frames,
            commands,
            rejected,
            stats,
            thread: Some(thread),
        })
    }

    /// The frames, in increasing index order. After the engine ends (the timeline's
    /// last frame, or a stop) the frames still queued can be read, then it disconnects.
    pub fn frames(&self) -> &Receiver<EngineFrame> {
        &self.frames
    }

    /// A sender of commands, for any thread.
    pub fn commands(&self) -> Sender<Command> {
        self.commands.clone()
    }

    /// Sends `command`; returns it back when the engine has already ended.
    pub fn send(&self, command: Command) -> Result<(), Command> {
        self.commands.send(command).map_err(|e| e.into_inner())
    }

    /// Commands the engine refused, with why.
    pub fn rejected(&self) -> &Receiver<RejectedCommand> {
        &self.rejected
    }

    /// The counters so far.
    pub fn stats(&self) -> EngineStats {
        self.stats.snapshot()
    }

    /// Whether the thread has ended.
    pub fn is_finished(&self) -> bool {
        self.thread.as_ref().is_none_or(JoinHandle::is_finished)
    }

    /// Stops the engine at once and waits for its thread; frames already sent stay
    /// readable on a clone of [`Engine::frames`].
    pub fn shutdown(mut self) -> Result<EngineStats, EngineError> {
        // The engine may have ended already; then there is no one to tell.
        let _ = self.commands.send(Command::Stop);
        self.wait()
    }

    /// Waits for the engine to end by itself (after the timeline's last frame has been
    /// sent, or a [`Command::Stop`]). An endless engine ends only when stopped, and an
    /// offline one only once its frames have room: keep reading, or use
    /// [`Engine::shutdown`].
    pub fn join(mut self) -> Result<EngineStats, EngineError> {
        self.wait()
    }

    fn wait(&mut self) -> Result<EngineStats, EngineError> {
        if let Some(thread) = self.thread.take() {
            thread.join().map_err(|_| EngineError::Panicked)?;
        }
        Ok(self.stats.snapshot())
    }
}

impl Drop for Engine {
    fn drop(&mut self) {
        if self.thread.is_some() {
            let _ = self.commands.send(Command::Stop);
            let _ = self.wait();
        }
    }
}

#[cfg(test)]
mod tests;
