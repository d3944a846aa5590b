//! The articulatory guarantees on every demo voice line: real espeak-ng timings,
//! imported from their TextGrids and mapped to visemes.

use std::path::PathBuf;

use mien_core::{Frame, Viseme, lip_aperture};
use mien_speech::{
    CoarticulationParams, ImportOptions, SPEECH_CHANNELS, SpeechMotion, VisemeMaps, import,
    lower_lip_at_teeth,
};

const FPS: f64 = 60.0;

fn voices() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices");
    let mut lines: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("assets/voices exists")
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "TextGrid"))
        .collect();
    lines.sort();
    assert!(lines.len() >= 4, "demo lines: {lines:?}");
    lines
}

#[test]
fn every_demo_line_keeps_the_guarantees() {
    let params = CoarticulationParams::builtin();
    for path in voices() {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let bytes = std::fs::read(&path).unwrap();
        let imported = import(&bytes, &ImportOptions::for_file(&name))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mapped = VisemeMaps::builtin().map(&imported);
        assert!(
            mapped.unknown.is_empty(),
            "{name}: unknown symbols {:?}",
            mapped.unknown
        );
        let track = mapped.track;
        let motion = SpeechMotion::new(&track, &params);
        let n = (motion.duration_s() * FPS + 1e-9).floor() as usize;
        let frames: Vec<(f64, Frame)> = (0..=n)
            .map(|i| {
                let t = i as f64 / FPS;
                let mut f = Frame::NEUTRAL;
                motion.sample(t, &mut f);
                (t, f)
            })
            .collect();
        let near = |start: f64, end: f64, hold: f64| -> Vec<&Frame> {
            let inside: Vec<&Frame> = frames
                .iter()
                .filter(|(t, _)| *t >= start && *t <= end)
                .map(|(_, f)| f)
                .collect();
            if !inside.is_empty() {
                return inside;
            }
            let mid = (start + end) / 2.0;
            frames
                .iter()
                .filter(|(t, _)| (t - mid).abs() <= hold / 2.0)
                .map(|(_, f)| f)
                .collect()
        };
        let (mut closures, mut contacts) = (0, 0);
        for cue in track.cues() {
            if cue.viseme == Viseme::PP {
                closures += 1;
                let fs = near(cue.start_s, cue.end_s, params.closure.min_hold_s);
                assert!(
                    fs.iter().any(|f| lip_aperture(f) == 0.0),
                    "{name}: lips stay open in {cue:?}"
                );
            }
            if cue.viseme == Viseme::FF {
                contacts += 1;
                let fs = near(cue.start_s, cue.end_s, params.labiodental.min_hold_s);
                assert!(
                    fs.iter()
                        .any(|f| lower_lip_at_teeth(f, &params.labiodental)),
                    "{name}: no contact in {cue:?}"
                );
            }
        }
        assert!(closures > 0, "{name} has p/b/m");
        // Silences longer than half a second are at rest in their middle.
        for cue in track
            .cues()
            .iter()
            .filter(|c| c.viseme == Viseme::Sil && c.end_s - c.start_s > 0.5)
        {
            for (t, f) in frames
                .iter()
                .filter(|(t, _)| *t > cue.start_s + 0.2 && *t < cue.end_s - 0.25)
            {
                for c in SPEECH_CHANNELS {
                    assert_eq!(f[c], 0.0, "{name}: {c} at {t} in the silence {cue:?}");
                }
            }
        }
        // Vowels open the mouth.
        let vowels: Vec<_> = track
            .cues()
            .iter()
            .filter(|c| c.viseme == Viseme::Aa && c.end_s - c.start_s > 0.06)
            .collect();
        for cue in &vowels {
            let open = near(cue.start_s, cue.end_s, 0.0)
                .iter()
                .map(|f| lip_aperture(f))
                .fold(0.0, f64::max);
            assert!(open > 10.0, "{name}: {cue:?} opens only {open}");
        }
        eprintln!(
            "{name}: {} frames, {closures} closures, {contacts} f/v contacts, {} open vowels",
            frames.len(),
            vowels.len()
        );
    }
}

/// The audio-only fallback against the cue-driven mouth on the demo lines: the share of
/// frames where both agree on whether the lips are apart (`LipAperture` above 2%).
#[test]
fn the_fallback_agrees_with_the_cues_on_most_frames() {
    use mien_speech::{AudioFallbackParams, analyse_fallback, decode, fallback_mouth};
    let params = CoarticulationParams::builtin();
    let (mut agree, mut total) = (0usize, 0usize);
    for path in voices() {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let imported = import(
            &std::fs::read(&path).unwrap(),
            &ImportOptions::for_file(&name),
        )
        .unwrap();
        let motion = SpeechMotion::new(&VisemeMaps::builtin().map(&imported).track, &params);
        let audio = decode(&std::fs::read(path.with_extension("wav")).unwrap()).unwrap();
        let fallback = analyse_fallback(&audio, FPS, &AudioFallbackParams::builtin()).unwrap();
        let (mut line_agree, mut line_total) = (0usize, 0usize);
        for (i, ff) in fallback.frames.iter().enumerate() {
            let (mut cued, mut heard) = (Frame::NEUTRAL, Frame::NEUTRAL);
            motion.sample(i as f64 / FPS, &mut cued);
            fallback_mouth(ff, &params, &mut heard);
            line_total += 1;
            if (lip_aperture(&cued) > 2.0) == (lip_aperture(&heard) > 2.0) {
                line_agree += 1;
            }
        }
        eprintln!("{name}: fallback agrees on {line_agree}/{line_total} frames");
        agree += line_agree;
        total += line_total;
    }
    let share = agree as f64 / total as f64;
    eprintln!(
        "all demo lines: the fallback agrees with the cues on {agree}/{total} frames ({:.1}%)",
        share * 100.0
    );
    assert!(share > 0.7, "agreement {share}");
}
