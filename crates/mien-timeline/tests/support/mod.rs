//! Helpers shared by the integration tests: the example timelines, bit-exact frame
//! comparison and deadlock guards.

#![allow(dead_code)]

pub mod counting;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use mien_timeline::{SampledFrame, Sampler, Timeline};

/// How long a test waits for something that should happen at once before it fails
/// instead of hanging: a deadlock guard, never a timing assumption.
pub const GUARD: Duration = Duration::from_secs(20);

/// The repository's folder of example timelines.
pub fn timelines() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../timelines")
}

/// The repository's demo voice lines.
pub fn voices() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices")
}

/// `timelines/<name>`, loaded.
pub fn load(name: &str) -> Timeline {
    Timeline::load(&timelines().join(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .timeline
}

/// `timelines/greeting.ron`, loaded once per test binary.
pub fn greeting() -> &'static Timeline {
    static GREETING: OnceLock<Timeline> = OnceLock::new();
    GREETING.get_or_init(|| load("greeting.ron"))
}

/// Whether two frames are bit for bit the same.
pub fn same_bits(a: &SampledFrame, b: &SampledFrame) -> bool {
    let bits = |f: &SampledFrame| {
        let mut v: Vec<u64> = vec![
            f.time_s.to_bits(),
            f.lip_aperture.to_bits(),
            f.contacts.closure.to_bits(),
            f.contacts.labiodental.to_bits(),
        ];
        v.extend(f.frame.channels.iter().map(|x| x.to_bits()));
        v.extend(f.frame.visemes.iter().map(|x| x.to_bits()));
        v
    };
    bits(a) == bits(b)
}

/// Every frame of character `character`, sampled in order by one sampler.
pub fn sequential(timeline: &Timeline, character: usize) -> Vec<SampledFrame> {
    let c = &timeline.characters[character];
    let mut sampler = Sampler::new(timeline, c);
    (0..timeline.frame_count())
        .map(|i| {
            let mut frame = SampledFrame::default();
            sampler.sample(timeline, c, i as f64 / timeline.fps, &mut frame);
            frame
        })
        .collect()
}

/// Waits until `condition` holds; fails the test after [`GUARD`].
pub fn wait_until(what: &str, mut condition: impl FnMut() -> bool) {
    let deadline = Instant::now() + GUARD;
    while !condition() {
        assert!(Instant::now() < deadline, "gave up waiting until {what}");
        std::thread::sleep(Duration::from_micros(50));
    }
}

/// Runs `f` on another thread and returns its result; fails the test if it has not
/// returned within [`GUARD`].
pub fn within_guard<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = crossbeam_channel::bounded(1);
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(GUARD)
        .unwrap_or_else(|_| panic!("{what} did not return"))
}
