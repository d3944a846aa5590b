//! The full per-frame pipeline (tracks in emotion space, EU evaluation, speech
//! coarticulation, dampening, the mix, contacts): one character of
//! `timelines/greeting.ron` frame after frame, and 1,000 characters per frame.
//!
//!     cargo bench -p mien-timeline --bench frame_pipeline

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mien_timeline::{SampledFrame, Sampler, Timeline};

fn greeting() -> Timeline {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../timelines/greeting.ron");
    match Timeline::load(&path) {
        Ok(loaded) => loaded.timeline,
        Err(e) => panic!("{e}"),
    }
}

fn one_character(c: &mut Criterion) {
    let timeline = greeting();
    let character = &timeline.characters[0];
    let mut sampler = Sampler::new(&timeline, character);
    let mut frame = SampledFrame::default();
    let n = timeline.frame_count();
    let mut i = 0;
    let mut group = c.benchmark_group("frame_pipeline");
    group.throughput(Throughput::Elements(1));
    group.bench_function("one_character", |b| {
        b.iter(|| {
            sampler.sample(&timeline, character, i as f64 / timeline.fps, &mut frame);
            i = (i + 1) % n;
            black_box(&frame);
        });
    });
    group.finish();
}

fn thousand_characters(c: &mut Criterion) {
    const CHARACTERS: usize = 1000;
    let mut timeline = greeting();
    let base = timeline.characters[0].clone();
    timeline.characters = (0..CHARACTERS)
        .map(|k| {
            let mut clone = base.clone();
            clone.name = format!("{}{k}", base.name);
            clone
        })
        .collect();
    let timeline = timeline;
    let mut samplers: Vec<Sampler> = timeline
        .characters
        .iter()
        .map(|ch| Sampler::new(&timeline, ch))
        .collect();
    // Staggered: character k is `k · 37` frames ahead, so the crowd is not in step.
    let n = timeline.frame_count();
    let mut frames = vec![SampledFrame::default(); CHARACTERS];
    let mut i = 0;
    let mut group = c.benchmark_group("frame_pipeline");
    group.throughput(Throughput::Elements(CHARACTERS as u64));
    group.bench_function("thousand_characters", |b| {
        b.iter(|| {
            for (k, ((character, sampler), out)) in timeline
                .characters
                .iter()
                .zip(&mut samplers)
                .zip(&mut frames)
                .enumerate()
            {
                let index = (i + k * 37) % n;
                sampler.sample(&timeline, character, index as f64 / timeline.fps, out);
            }
            i = (i + 1) % n;
            black_box(&frames);
        });
    });
    group.finish();
}

criterion_group!(benches, one_character, thousand_characters);
criterion_main!(benches);
