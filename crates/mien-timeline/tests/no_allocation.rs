//! The per-frame path does not allocate: a counting allocator sees no allocation
//! while a warmed-up sampler samples frames, in order and at random times.

mod support;

use std::cell::Cell;

use mien_timeline::{SampledFrame, Sampler, Timeline};
use support::counting::Counting;

// The counters `note` feeds: the allocations made on threads that ask it to.
thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

fn note() {
    // `try_with`: during thread teardown the locals may be gone; nothing is counted then.
    let _ = COUNTING.try_with(|counting| {
        if counting.get() {
            let _ = COUNT.try_with(|count| count.set(count.get() + 1));
        }
    });
}

#[global_allocator]
static ALLOCATOR: Counting = Counting { note };

/// The allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> u64 {
    COUNT.with(|c| c.set(0));
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    COUNT.with(Cell::get)
}

/// A fixed, spread-out sequence of times in and around the timeline (a small LCG, so
/// the test needs no random source that might allocate).
fn scattered(timeline: &Timeline, n: usize) -> Vec<f64> {
    let span = timeline.duration_s + 1.0;
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    (0..n)
        .map(|_| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64 * span - 0.5
        })
        .collect()
}

fn check(name: &str) {
    let timeline = support::load(name);
    let times = scattered(&timeline, 500);
    for (index, character) in timeline.characters.iter().enumerate() {
        let mut sampler = Sampler::new(&timeline, character);
        let mut frame = SampledFrame::default();
        sampler.sample(&timeline, character, 0.0, &mut frame);
        let fps = timeline.fps;
        let n = timeline.frame_count();
        let sequential = allocations(|| {
            for i in 0..n {
                sampler.sample(&timeline, character, i as f64 / fps, &mut frame);
            }
        });
        assert_eq!(
            sequential, 0,
            "{name}, character {index}: allocations over {n} frames in order"
        );
        let random = allocations(|| {
            for &t in &times {
                sampler.sample(&timeline, character, t, &mut frame);
            }
        });
        assert_eq!(
            random, 0,
            "{name}, character {index}: allocations over 500 random times"
        );
    }
}

#[test]
fn the_counter_sees_allocations() {
    let n = allocations(|| drop(std::hint::black_box(vec![1u8; 64])));
    assert_eq!(n, 1);
}

#[test]
fn sampling_the_greeting_does_not_allocate() {
    check("greeting.ron");
}

#[test]
fn sampling_the_cutscene_does_not_allocate() {
    check("cutscene.ron");
}

#[test]
fn sampling_with_dampening_does_not_allocate() {
    check("dampening.ron");
}
