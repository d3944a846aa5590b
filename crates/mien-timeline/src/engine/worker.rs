//! The engine thread: the offline and real-time loops.
//!
//! Per frame it samples into its own buffers and sends a fixed-size value over a
//! bounded channel: nothing is allocated.

use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::Duration;

use crossbeam_channel::{Receiver, RecvTimeoutError, Sender, TryRecvError, TrySendError};
use mien_core::EmotionPoint;

use super::command::{Command, Flow, RejectedCommand, apply};
use super::{EngineFrame, MAX_TRACK_POINTS, Mode, SharedStats};
use crate::clock::Clock;
use crate::sampler::{SampledFrame, Sampler};
use crate::timeline::Timeline;

/// The longest a clock that runs by itself is left unread (seconds): a paused audio
/// clock is looked at again this often.
const MAX_WAIT_S: f64 = 0.05;

/// What the worker is made of.
pub(super) struct Parts {
    pub timeline: Timeline,
    pub character: usize,
    pub clock: Arc<dyn Clock>,
    pub mode: Mode,
    pub endless: bool,
    pub frames: Sender<EngineFrame>,
    /// A receiver of the frame channel, for taking out stale frames (real time only).
    pub drain: Option<Receiver<EngineFrame>>,
    pub commands: Receiver<Command>,
    pub rejected: Sender<RejectedCommand>,
    pub stats: Arc<SharedStats>,
}

/// The engine thread's state.
pub(super) struct Worker {
    parts: Parts,
    sampler: Sampler,
    scratch: SampledFrame,
    /// The number of frames, or `None` for an endless engine.
    end: Option<u64>,
}

impl Worker {
    pub(super) fn new(parts: Parts) -> Worker {
        let character = &parts.timeline.characters[parts.character];
        let sampler = Sampler::new(&parts.timeline, character);
        let end = (!parts.endless).then(|| parts.timeline.frame_count() as u64);
        Worker {
            parts,
            sampler,
            scratch: SampledFrame::default(),
            end,
        }
    }

    pub(super) fn run(mut self) {
        match self.parts.mode {
            Mode::Offline => self.offline(),
            Mode::RealTime => self.real_time(),
        }
    }

    fn time_of(&self, index: u64) -> f64 {
        index as f64 / self.parts.timeline.fps
    }

    fn is_last(&self, index: u64) -> bool {
        self.end.is_some_and(|n| index + 1 >= n)
    }

    /// Samples frame `index`.
    fn sample(&mut self, index: u64) -> EngineFrame {
        let t = self.time_of(index);
        let timeline = &self.parts.timeline;
        let character = &timeline.characters[self.parts.character];
        self.sampler
            .sample(timeline, character, t, &mut self.scratch);
        let mut points = [EmotionPoint::NEUTRAL; MAX_TRACK_POINTS];
        let evaluations = self.sampler.evaluations();
        let point_count = evaluations.len().min(MAX_TRACK_POINTS);
        for (p, e) in points.iter_mut().zip(evaluations) {
            *p = e.point;
        }
        EngineFrame {
            index,
            sampled: self.scratch,
            points,
            point_count,
        }
    }

    fn record_sent(&self, index: u64) {
        let stats = &self.parts.stats;
        stats.frames_sent.fetch_add(1, Ordering::AcqRel);
        stats.sent_through.store(index + 1, Ordering::Release);
    }

    /// Applies one command at `at_s`.
    fn handle(&mut self, command: Command, at_s: f64) -> Flow {
        let stats = &self.parts.stats;
        match apply(
            &mut self.parts.timeline,
            self.parts.character,
            at_s,
            command,
        ) {
            Ok(Flow::Stop) => Flow::Stop,
            Ok(Flow::Continue) => {
                stats.commands_applied.fetch_add(1, Ordering::AcqRel);
                Flow::Continue
            }
            Err(error) => {
                stats.commands_rejected.fetch_add(1, Ordering::AcqRel);
                // A full queue of rejections: this one is only counted.
                let _ = self
                    .parts
                    .rejected
                    .try_send(RejectedCommand { at_s, error });
                Flow::Continue
            }
        }
    }

    /// Applies every queued command at `at_s`; stops when told to or when no one can
    /// send commands any more.
    fn drain_commands(&mut self, at_s: f64) -> Flow {
        loop {
            match self.parts.commands.try_recv() {
                Ok(command) => {
                    if self.handle(command, at_s) == Flow::Stop {
                        return Flow::Stop;
                    }
                }
                Err(TryRecvError::Empty) => return Flow::Continue,
                Err(TryRecvError::Disconnected) => return Flow::Stop,
            }
        }
    }

    /// Every frame in order; each send waits for room, and commands (a stop
    /// included) are taken while it waits.
    fn offline(&mut self) {
        let mut index = 0;
        while self.end.is_none_or(|n| index < n) {
            if self.drain_commands(self.time_of(index)) == Flow::Stop {
                return;
            }
            let frame = self.sample(index);
            match self.parts.frames.try_send(frame) {
                Ok(()) => {}
                Err(TrySendError::Disconnected(_)) => return,
                Err(TrySendError::Full(_)) => {
                    if self.send_waiting(frame) == Flow::Stop {
                        return;
                    }
                }
            }
            self.record_sent(index);
            index += 1;
        }
    }

    /// Waits until `frame` is sent or the engine is stopped; commands that arrive
    /// meanwhile apply at the next frame's time.
    fn send_waiting(&mut self, frame: EngineFrame) -> Flow {
        let next_s = self.time_of(frame.index + 1);
        loop {
            let frames = self.parts.frames.clone();
            let commands = self.parts.commands.clone();
            crossbeam_channel::select! {
                send(frames, frame) -> sent => {
                    return if sent.is_ok() { Flow::Continue } else { Flow::Stop };
                }
                recv(commands) -> command => {
                    let Ok(command) = command else { return Flow::Stop };
                    if self.handle(command, next_s) == Flow::Stop {
                        return Flow::Stop;
                    }
                }
            }
        }
    }

    /// The frame due on the clock, newest first; never blocks on the consumer.
    fn real_time(&mut self) {
        let changes = self.parts.clock.changes();
        let fps = self.parts.timeline.fps;
        let mut next: u64 = 0;
        loop {
            let now = self.parts.clock.now_s();
            let at_s = if now.is_finite() { now.max(0.0) } else { now };
            if self.drain_commands(at_s) == Flow::Stop {
                return;
            }
            if now.is_finite() && now >= 0.0 {
                let mut due = (now * fps + 1e-9).floor() as u64;
                if let Some(n) = self.end {
                    due = due.min(n - 1);
                }
                if due >= next {
                    self.parts
                        .stats
                        .frames_skipped
                        .fetch_add(due - next, Ordering::AcqRel);
                    let frame = self.sample(due);
                    self.publish_newest(frame);
                    if self.is_last(due) {
                        return;
                    }
                    next = due + 1;
                    continue;
                }
            }
            if self.wait(changes.as_ref(), now, self.time_of(next)) == Flow::Stop {
                return;
            }
        }
    }

    /// Sends `frame`; when the channel is full, takes the oldest queued frames out
    /// until it fits, counting each as replaced.
    fn publish_newest(&mut self, frame: EngineFrame) {
        let mut frame = frame;
        loop {
            match self.parts.frames.try_send(frame) {
                Ok(()) => break,
                Err(TrySendError::Full(back)) => {
                    frame = back;
                    let Some(drain) = &self.parts.drain else {
                        return;
                    };
                    if drain.try_recv().is_ok() {
                        self.parts
                            .stats
                            .frames_replaced
                            .fetch_add(1, Ordering::AcqRel);
                    }
                }
                // The worker holds a receiver itself; this cannot happen, and there is
                // no one to send to if it did.
                Err(TrySendError::Disconnected(_)) => return,
            }
        }
        self.record_sent(frame.index);
    }

    /// Waits until the clock may have reached `next_s` or a command arrives.
    fn wait(&mut self, changes: Option<&Receiver<()>>, now: f64, next_s: f64) -> Flow {
        let commands = self.parts.commands.clone();
        let command = match changes {
            Some(changes) => crossbeam_channel::select! {
                recv(commands) -> command => command.ok(),
                recv(changes) -> _ => return Flow::Continue,
            },
            None => {
                let ahead = next_s - now;
                let wait_s = if ahead.is_finite() {
                    ahead.clamp(0.0, MAX_WAIT_S)
                } else {
                    MAX_WAIT_S
                };
                match commands.recv_timeout(Duration::from_secs_f64(wait_s)) {
                    Ok(command) => Some(command),
                    Err(RecvTimeoutError::Timeout) => return Flow::Continue,
                    Err(RecvTimeoutError::Disconnected) => None,
                }
            }
        };
        // No command: every sender is gone, so no one can ever stop the engine but this.
        let Some(command) = command else {
            return Flow::Stop;
        };
        let now = self.parts.clock.now_s();
        let at_s = if now.is_finite() { now.max(0.0) } else { now };
        self.handle(command, at_s)
    }
}
