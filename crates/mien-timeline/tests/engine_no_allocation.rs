//! The engine's per-frame path does not allocate either: with the engine thread and
//! this one the only threads at work (this binary has one test), a counting allocator
//! counts what streaming thousands of frames allocates.
//!
//! The channel allocates once when a thread first parks on it (crossbeam registers
//! the thread's waker in a list that keeps its room afterwards); whether that happens
//! during the warm-up or later depends on scheduling, so the test allows those few
//! one-time allocations and fails on anything that grows with the number of frames.

mod support;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use mien_timeline::{Engine, EngineOptions, ManualClock, Mode};
use support::GUARD;
use support::counting::Counting;

// The counters `note` feeds: every allocation of the process while switched on.
static COUNTING: AtomicBool = AtomicBool::new(false);
static COUNT: AtomicU64 = AtomicU64::new(0);

fn note() {
    if COUNTING.load(Ordering::Relaxed) {
        COUNT.fetch_add(1, Ordering::Relaxed);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting { note };

/// The most one-time allocations of first parks: the two threads' wait contexts and
/// the wakers of the frame channel's two ends and of the command channel.
const ONE_TIME: u64 = 5;

#[test]
fn streaming_frames_does_not_allocate() {
    let timeline = support::greeting().clone();
    let n = 3000;
    let options = EngineOptions {
        capacity: 2,
        endless: true,
        ..EngineOptions::new(Mode::Offline)
    };
    let engine = Engine::spawn(timeline, Arc::new(ManualClock::new()), options).unwrap();
    let frames = engine.frames();
    // Warm-up: both threads have blocked on the channel at least once.
    for _ in 0..10 {
        frames.recv_timeout(GUARD).unwrap();
    }
    COUNTING.store(true, Ordering::SeqCst);
    let mut received = 10;
    while received < n {
        frames.recv_timeout(GUARD).unwrap();
        received += 1;
    }
    COUNTING.store(false, Ordering::SeqCst);
    let count = COUNT.load(Ordering::SeqCst);
    assert!(
        count <= ONE_TIME,
        "{count} allocations while streaming {} frames",
        n - 10
    );
    drop(engine);
}
