//! The audio-only fallback on a 60-second recording (the demo voice lines, repeated),
//! at 60 fps, as it is and with steady noise mixed in (a noisy room: the analysis takes
//! the noise out and measures every frame again). Criterion reports the time per run;
//! divide 60 s by it for times-real-time.

use std::path::Path;

#[path = "../src/audio/test_noise.rs"]
mod test_noise;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use mien_speech::{
    AudioFallbackParams, DecodedAudio, LoudnessEnvelope, analyse_fallback, decode_file,
};

const SECONDS: f64 = 60.0;

fn sixty_seconds_of_speech() -> DecodedAudio {
    let voices = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices");
    let lines = [
        "en_greeting",
        "en_bread",
        "es_greeting",
        "de_bread",
        "fr_greeting",
    ]
    .map(|name| decode_file(&voices.join(format!("{name}.wav"))).expect("demo voice line decodes"));
    let rate = lines[0].sample_rate;
    let wanted = (SECONDS * f64::from(rate)) as usize;
    let mut samples = Vec::with_capacity(wanted);
    for line in lines.iter().cycle() {
        assert_eq!(line.sample_rate, rate);
        samples.extend_from_slice(&line.samples);
        if samples.len() >= wanted {
            break;
        }
    }
    samples.truncate(wanted);
    DecodedAudio {
        sample_rate: rate,
        samples,
        channels_in_source: 1,
    }
}

/// `audio` with white noise (a fixed pseudo-random sequence) that its vowels clear by
/// less than 16 dB mixed in.
fn in_a_noisy_room(audio: &DecodedAudio) -> DecodedAudio {
    let mut noise = test_noise::white_noise(2_024);
    let samples = audio
        .samples
        .iter()
        .map(|&s| s + noise() as f32 * 0.5)
        .collect();
    DecodedAudio {
        samples,
        ..audio.clone()
    }
}

fn bench(c: &mut Criterion) {
    let audio = sixty_seconds_of_speech();
    let noisy = in_a_noisy_room(&audio);
    let params = AudioFallbackParams::builtin();
    // The noisy room takes the second look: without it the result differs.
    let mut one_look = params.clone();
    one_look.denoise.clean_above_db = mien_speech::Positive(1e-3);
    assert_ne!(
        analyse_fallback(&noisy, 60.0, &params).expect("analysis runs"),
        analyse_fallback(&noisy, 60.0, &one_look).expect("analysis runs"),
        "the noise is taken out"
    );
    let mut group = c.benchmark_group("audio_fallback_60s");
    group.throughput(Throughput::Elements(audio.samples.len() as u64));
    group.bench_function("analyse_fallback_60fps", |b| {
        b.iter(|| {
            analyse_fallback(std::hint::black_box(&audio), 60.0, &params).expect("analysis runs")
        })
    });
    group.bench_function("analyse_fallback_60fps_noisy_room", |b| {
        b.iter(|| {
            analyse_fallback(std::hint::black_box(&noisy), 60.0, &params).expect("analysis runs")
        })
    });
    group.bench_function("loudness_envelope_60fps", |b| {
        b.iter(|| {
            LoudnessEnvelope::compute(std::hint::black_box(&audio), 60.0, &params)
                .expect("envelope runs")
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
