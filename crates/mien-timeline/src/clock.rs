//! Clocks that pace the real-time engine: the wall clock, the game's audio clock, and a
//! manual clock that tests and deterministic game loops step by hand.
//!
//! ```
//! use mien_timeline::{Clock, ManualClock};
//!
//! let clock = ManualClock::new();
//! let handle = clock.clone();
//! handle.advance(1.0 / 60.0);
//! assert_eq!(clock.now_s(), 1.0 / 60.0);
//! ```

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use crossbeam_channel::{Receiver, Sender, TrySendError};

/// A source of the current time in seconds, shared between the engine and the game.
pub trait Clock: Send + Sync {
    /// The current time in seconds.
    fn now_s(&self) -> f64;

    /// For a clock that moves only when told to (the manual clock): a channel that
    /// receives a message after each move, so a waiting engine wakes at once. `None`
    /// (the default) for clocks that run by themselves at about real speed; the engine
    /// then waits for the wall time until the next frame is due.
    fn changes(&self) -> Option<Receiver<()>> {
        None
    }
}

/// The wall clock: seconds since the clock was made.
#[derive(Debug, Clone, Copy)]
pub struct WallClock {
    start: Instant,
}

impl WallClock {
    /// A wall clock at 0 now.
    pub fn new() -> WallClock {
        WallClock {
            start: Instant::now(),
        }
    }
}

impl Default for WallClock {
    fn default() -> Self {
        WallClock::new()
    }
}

impl Clock for WallClock {
    fn now_s(&self) -> f64 {
        self.start.elapsed().as_secs_f64()
    }
}

/// A clock stepped by hand; clones share one time.
///
/// Setting the time wakes an engine waiting on it, so a test (or a fixed-step game
/// loop) decides exactly which frames are due, without depending on real time.
#[derive(Debug, Clone, Default)]
pub struct ManualClock {
    shared: Arc<ManualShared>,
}

#[derive(Debug, Default)]
struct ManualShared {
    /// The time's `f64` bits.
    bits: AtomicU64,
    /// One sender per waiter; each holds at most one pending wake-up.
    listeners: Mutex<Vec<Sender<()>>>,
}

impl ManualClock {
    /// A manual clock at 0.
    pub fn new() -> ManualClock {
        ManualClock::default()
    }

    /// Sets the time to `t_s` seconds and wakes every waiter.
    pub fn set(&self, t_s: f64) {
        self.shared.bits.store(t_s.to_bits(), Ordering::SeqCst);
        self.notify();
    }

    /// Moves the time on by `dt_s` seconds and wakes every waiter.
    pub fn advance(&self, dt_s: f64) {
        let mut current = self.shared.bits.load(Ordering::SeqCst);
        loop {
            let next = (f64::from_bits(current) + dt_s).to_bits();
            match self.shared.bits.compare_exchange_weak(
                current,
                next,
                Ordering::SeqCst,
                Ordering::SeqCst,
            ) {
                Ok(_) => break,
                Err(actual) => current = actual,
            }
        }
        self.notify();
    }

    fn notify(&self) {
        // A poisoned lock only means a waiter's thread panicked; the list is still valid.
        let mut listeners = self
            .shared
            .listeners
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        listeners.retain(|tx| !matches!(tx.try_send(()), Err(TrySendError::Disconnected(_))));
    }
}

impl Clock for ManualClock {
    fn now_s(&self) -> f64 {
        f64::from_bits(self.shared.bits.load(Ordering::SeqCst))
    }

    fn changes(&self) -> Option<Receiver<()>> {
        let (tx, rx) = crossbeam_channel::bounded(1);
        self.shared
            .listeners
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .push(tx);
        Some(rx)
    }
}

/// The game's audio clock: the playback position its audio callback reports, as
/// samples played at a sample rate. Clones share one position.
///
/// Updating it is one atomic store, safe in a real-time audio callback.
///
/// ```
/// use mien_timeline::{AudioClock, Clock};
///
/// let clock = AudioClock::new(48_000);
/// clock.add_samples(24_000);
/// assert_eq!(clock.now_s(), 0.5);
/// ```
#[derive(Debug, Clone)]
pub struct AudioClock {
    samples: Arc<AtomicU64>,
    sample_rate_hz: u32,
}

impl AudioClock {
    /// An audio clock at sample 0 for audio at `sample_rate_hz` (0 is taken as 1 Hz).
    pub fn new(sample_rate_hz: u32) -> AudioClock {
        AudioClock {
            samples: Arc::new(AtomicU64::new(0)),
            sample_rate_hz: sample_rate_hz.max(1),
        }
    }

    /// The sample rate the position is counted in.
    pub fn sample_rate_hz(&self) -> u32 {
        self.sample_rate_hz
    }

    /// Sets the number of samples played (per channel).
    pub fn set_samples(&self, samples: u64) {
        self.samples.store(samples, Ordering::Release);
    }

    /// Adds `samples` to the number played (what one audio callback has just played).
    pub fn add_samples(&self, samples: u64) {
        self.samples.fetch_add(samples, Ordering::AcqRel);
    }

    /// The number of samples played.
    pub fn samples(&self) -> u64 {
        self.samples.load(Ordering::Acquire)
    }
}

impl Clock for AudioClock {
    fn now_s(&self) -> f64 {
        self.samples() as f64 / f64::from(self.sample_rate_hz)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn manual_clones_share_one_time_and_wake_waiters() {
        let clock = ManualClock::new();
        let changes = clock.changes().expect("a manual clock reports its changes");
        let handle = clock.clone();
        assert_eq!(clock.now_s(), 0.0);
        handle.set(2.5);
        handle.advance(0.25);
        assert_eq!(clock.now_s(), 2.75);
        // Two moves leave one pending wake-up: a waiter needs to know only that it moved.
        assert!(changes.try_recv().is_ok());
        assert!(changes.try_recv().is_err());
        drop(changes);
        handle.advance(1.0);
        assert!(clock.shared.listeners.lock().unwrap().is_empty());
    }

    #[test]
    fn audio_position_is_samples_over_rate() {
        let clock = AudioClock::new(44_100);
        clock.set_samples(44_100 * 3);
        clock.add_samples(22_050);
        assert_eq!(clock.now_s(), 3.5);
        assert_eq!(AudioClock::new(0).sample_rate_hz(), 1);
        assert!(clock.changes().is_none());
    }

    #[test]
    fn wall_clock_moves_forward() {
        let clock = WallClock::new();
        let a = clock.now_s();
        let b = clock.now_s();
        assert!(a >= 0.0 && b >= a);
    }
}
