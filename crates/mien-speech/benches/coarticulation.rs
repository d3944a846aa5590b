//! Coarticulating a 60-second line at 60 fps: the demo lines' viseme tracks back to
//! back, every frame sampled. Divide 60 s by the time per run for times-real-time.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use mien_core::Frame;
use mien_speech::{
    CoarticulationParams, Cue, CueTrack, ImportOptions, SpeechMotion, SymbolSet, VisemeMaps, import,
};

const SECONDS: f64 = 60.0;
const FPS: f64 = 60.0;

/// One minute of IPA cues: the demo lines' phones repeated and shifted back to back.
fn sixty_seconds_of_cues() -> CueTrack {
    let voices = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices");
    let lines: Vec<CueTrack> = [
        "en_greeting",
        "en_bread",
        "es_greeting",
        "de_bread",
        "fr_greeting",
    ]
    .iter()
    .map(|name| {
        let file = format!("{name}.TextGrid");
        let bytes = std::fs::read(voices.join(&file)).expect("a demo line");
        import(&bytes, &ImportOptions::for_file(file))
            .expect("it imports")
            .track
    })
    .collect();
    let mut cues = Vec::new();
    let mut offset = 0.0;
    'fill: for line in lines.iter().cycle() {
        for cue in line.cues() {
            let end = (offset + cue.end_s).min(SECONDS);
            cues.push(Cue::new(offset + cue.start_s, end, cue.symbol.clone()));
            if end >= SECONDS {
                break 'fill;
            }
        }
        offset += line.duration_s();
    }
    CueTrack::new(SymbolSet::Ipa, cues).expect("contiguous cues")
}

fn coarticulation(c: &mut Criterion) {
    let cues = sixty_seconds_of_cues();
    let track = VisemeMaps::builtin()
        .map_track(&cues, &vec![None; cues.cues().len()])
        .track;
    let params = CoarticulationParams::builtin();
    let frames = (SECONDS * FPS) as usize + 1;
    c.bench_function("coarticulate_60s_line_60fps", |b| {
        b.iter(|| {
            let motion = SpeechMotion::new(black_box(&track), &params);
            let mut frame = Frame::NEUTRAL;
            for i in 0..frames {
                motion.sample(i as f64 / FPS, &mut frame);
                black_box(&frame);
            }
        })
    });
}

criterion_group!(benches, coarticulation);
criterion_main!(benches);
