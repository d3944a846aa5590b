//! One full Expression-Unit evaluation: memberships, all 108 Table-6 rules, every channel.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use mien_core::{BlendMode, EmotionMix, EmotionPoint, EmotionState, RuleSet};

fn evaluation(c: &mut Criterion) {
    let rules = RuleSet::arya2009();
    let mut eval = rules.new_evaluation();
    let point = EmotionPoint::new(55.0, 33.3, 6.18);
    c.bench_function("eu_evaluate_point", |b| {
        b.iter(|| {
            rules.evaluate(black_box(point), &mut eval);
            black_box(&eval.frame);
        })
    });
    let mix = EmotionMix::parse(
        "joy=92.66,sadness=10.83,anger=1.83,disgust=1.09,surprise=79.74",
        rules.emotions(),
    )
    .expect("a valid mix");
    c.bench_function("eu_evaluate_mix", |b| {
        b.iter(|| {
            BlendMode::Eu
                .evaluate(&rules, EmotionState::Mix(black_box(&mix)), &mut eval)
                .expect("a mix blends");
            black_box(&eval.frame);
        })
    });
    c.bench_function("average_blend_mix", |b| {
        b.iter(|| {
            BlendMode::Average
                .evaluate(&rules, EmotionState::Mix(black_box(&mix)), &mut eval)
                .expect("a mix blends");
            black_box(&eval.frame);
        })
    });
}

criterion_group!(benches, evaluation);
criterion_main!(benches);
