//! The audio-only fallback scored against exact phone timings (the demo voices, made
//! by espeak-ng with its phoneme events), by Rhubarb's rule: mouth shape and openness
//! frame by frame at 100 fps, and p/b/m closed within ±50 ms. Prints the table (run with
//! `--nocapture`) and holds the figures above their floor, so a change to the analyser
//! that makes them worse fails here.
//!
//! For tuning, `MIEN_FALLBACK_RON=FILE` scores with other parameters, and
//! `MIEN_TUNING_DIR=DIR` also scores every `NAME.wav` with a `NAME.TextGrid` or a TIMIT
//! `NAME.phn` beside it anywhere under `DIR` (a TIMIT tree with RIFF WAV files, as
//! NLTK's sample has them; printed, not held to the floors).

use std::path::{Path, PathBuf};

#[path = "../src/audio/test_noise.rs"]
mod test_noise;

use mien_speech::{
    AudioFallbackParams, ImportOptions, LipsyncScore, VisemeMaps, analyse_fallback, decode, import,
    shape_of,
};

const FPS: f64 = 100.0;

fn voices() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices")
}

/// Real human speech with phone alignments (sources and licences in its README.md).
fn human() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/speech/human")
}

/// The human clips the fallback's constants were tuned on (the two `mfa_` clips are
/// excerpts of longer recordings that were tuned on whole).
const HUMAN_TUNING: [&str; 4] = ["mary", "slt_a0009", "mfa_acoustic", "mfa_cold"];
/// The human clips held out of tuning (`michael` is the speaker of the `mfa_` clips,
/// `mary_hp300` is `mary` high-pass filtered; `bobby` and `damon` were never tuned on).
const HUMAN_HELD_OUT: [&str; 4] = ["bobby", "michael", "damon", "mary_hp300"];

/// The score of the fallback on one demo line, and of the baseline any analyser must
/// beat: the mouth closed in the reference's silences and mid-open (`ih`, Rhubarb's B)
/// whenever it speaks, as a perfect voice-activity detector alone would give.
fn score(
    dir: &std::path::Path,
    line: &str,
    params: &AudioFallbackParams,
) -> (LipsyncScore, LipsyncScore) {
    let alignment = dir.join(format!("{line}.TextGrid"));
    score_clip(&dir.join(format!("{line}.wav")), &alignment, line, params)
}

/// The score of one recording against its phone alignment (any format mien imports),
/// and of the perfect-voice-detector baseline; `line` names it in the frame dump.
fn score_clip(
    wav: &Path,
    alignment: &Path,
    line: &str,
    params: &AudioFallbackParams,
) -> (LipsyncScore, LipsyncScore) {
    score_clip_in_noise(wav, alignment, line, params, 0.0)
}

/// [`score_clip`] with white noise up to `noise` of full scale (a fixed pseudo-random
/// sequence, uniform, as sox's `synth whitenoise vol NOISE`) mixed into the recording.
fn score_clip_in_noise(
    wav: &Path,
    alignment: &Path,
    line: &str,
    params: &AudioFallbackParams,
    noise: f32,
) -> (LipsyncScore, LipsyncScore) {
    let audio = std::fs::read(wav).unwrap();
    let aligned = std::fs::read(alignment).unwrap();
    let mut decoded = decode(&audio).unwrap();
    if noise > 0.0 {
        // Uniform in -1..1 times `noise`.
        let mut white = test_noise::white_noise(31_337);
        for s in &mut decoded.samples {
            *s += (2.0 * white()) as f32 * noise;
        }
    }
    let imported = import(
        &aligned,
        &ImportOptions {
            file_name: alignment
                .file_name()
                .unwrap()
                .to_string_lossy()
                .into_owned(),
            ..ImportOptions::default()
        },
    )
    .unwrap();
    let reference = VisemeMaps::builtin().map(&imported).track;
    let fallback = analyse_fallback(&decoded, FPS, params).unwrap();
    let frames: Vec<_> = fallback.frames.iter().map(|f| f.viseme).collect();
    let constant: Vec<_> = (0..frames.len())
        .map(|i| match reference.viseme_at(i as f64 / FPS) {
            Some(mien_core::Viseme::Sil) | None => mien_core::Viseme::Sil,
            Some(_) => mien_core::Viseme::Ih,
        })
        .collect();
    if let Ok(path) = std::env::var("MIEN_CONFUSION_OUT") {
        // Tuning aid: append the truth's and the prediction's shape letters and the
        // reference viseme per scored frame (tools/lipsync-score/confusion.py, openness.py).
        let mut text = String::new();
        for (i, &v) in frames.iter().enumerate() {
            if let Some(t) = reference.viseme_at(i as f64 / FPS) {
                text.push_str(&format!(
                    "{line} {i} {} {} {}\n",
                    shape_of(t),
                    shape_of(v),
                    t.name()
                ));
            }
        }
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .unwrap();
        f.write_all(text.as_bytes()).unwrap();
    }
    (
        LipsyncScore::of_frames(&reference, &frames, FPS),
        LipsyncScore::of_frames(&reference, &constant, FPS),
    )
}

/// The parameters to score: the shipped ones, or `MIEN_FALLBACK_RON`'s.
fn params() -> AudioFallbackParams {
    match std::env::var("MIEN_FALLBACK_RON") {
        Ok(path) => {
            let text = std::fs::read_to_string(&path).unwrap();
            AudioFallbackParams::from_ron(&path, &text).unwrap()
        }
        Err(_) => AudioFallbackParams::builtin(),
    }
}

#[test]
fn the_fallback_on_a_tuning_set() {
    let Ok(dir) = std::env::var("MIEN_TUNING_DIR") else {
        return;
    };
    let dir = PathBuf::from(dir);
    let mut clips = Vec::new();
    recordings_under(&dir, &mut clips);
    clips.sort();
    let params = params();
    let (mut total, mut baseline) = (LipsyncScore::default(), LipsyncScore::default());
    for (wav, alignment) in &clips {
        let name = wav.strip_prefix(&dir).unwrap_or(wav).with_extension("");
        let name = name.to_string_lossy().replace(['/', '\\'], "_");
        let (s, b) = score_clip(wav, alignment, &name, &params);
        total.add(&s);
        baseline.add(&b);
    }
    println!(
        "tuning set: {} clips, {} frames: exact {:.1} %, openness {:.1} %, p/b/m {}/{} ({:.0} %); baseline {:.1} / {:.1}",
        clips.len(),
        total.frames,
        total.exact_percent(),
        total.openness_percent(),
        total.bilabials_closed,
        total.bilabials,
        total.bilabial_percent(),
        baseline.exact_percent(),
        baseline.openness_percent()
    );
}

/// Every `NAME.wav` under `dir` with a `NAME.TextGrid` or `NAME.phn` beside it.
fn recordings_under(dir: &Path, out: &mut Vec<(PathBuf, PathBuf)>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            recordings_under(&path, out);
        } else if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("wav"))
        {
            let found = ["TextGrid", "phn", "PHN"]
                .iter()
                .map(|ext| path.with_extension(ext))
                .find(|a| a.exists());
            if let Some(alignment) = found {
                out.push((path, alignment));
            }
        }
    }
}

#[test]
fn the_fallback_on_human_speech() {
    let params = params();
    println!("human clip     frames  exact %  openness %  p/b/m closed");
    let mut halves = Vec::new();
    for (half, lines) in [("tuned on", HUMAN_TUNING), ("held out", HUMAN_HELD_OUT)] {
        let (mut total, mut baseline) = (LipsyncScore::default(), LipsyncScore::default());
        for line in lines {
            let (s, b) = score(&human(), line, &params);
            println!(
                "{line:<14} {:>6}  {:>7.1}  {:>10.1}  {}/{}",
                s.frames,
                s.exact_percent(),
                s.openness_percent(),
                s.bilabials_closed,
                s.bilabials
            );
            total.add(&s);
            baseline.add(&b);
        }
        println!(
            "{half:<14} {:>6}  {:>7.1}  {:>10.1}  {}/{}; baseline {:.1} / {:.1}",
            total.frames,
            total.exact_percent(),
            total.openness_percent(),
            total.bilabials_closed,
            total.bilabials,
            baseline.exact_percent(),
            baseline.openness_percent()
        );
        halves.push(total);
    }
    let mut all = LipsyncScore::default();
    halves.iter().for_each(|h| all.add(h));
    assert!(all.frames > 2500, "every clip is scored");
    // Today's figures on all eight clips, as floors: the analyser may only get better.
    assert!(all.exact_percent() >= HUMAN_FLOOR_EXACT, "{all:?}");
    assert!(all.openness_percent() >= HUMAN_FLOOR_OPENNESS, "{all:?}");
    assert!(all.bilabials_closed >= HUMAN_FLOOR_BILABIALS, "{all:?}");
}

#[test]
fn the_fallback_on_human_speech_in_a_noisy_room() {
    // The eight clips with white noise mixed in (as tools/lipsync-score/make_hard.sh
    // does with sox): the noise is taken out before the gate and the formants see it.
    let params = params();
    let mut all = LipsyncScore::default();
    for line in HUMAN_TUNING.iter().chain(&HUMAN_HELD_OUT) {
        let dir = human();
        let (s, _) = score_clip_in_noise(
            &dir.join(format!("{line}.wav")),
            &dir.join(format!("{line}.TextGrid")),
            line,
            &params,
            0.03,
        );
        all.add(&s);
    }
    println!(
        "human clips with noise: {} frames, exact {:.1} %, openness {:.1} %, p/b/m {}/{}",
        all.frames,
        all.exact_percent(),
        all.openness_percent(),
        all.bilabials_closed,
        all.bilabials
    );
    assert!(all.exact_percent() >= NOISY_FLOOR_EXACT, "{all:?}");
    assert!(all.openness_percent() >= NOISY_FLOOR_OPENNESS, "{all:?}");
    assert!(all.bilabials_closed >= NOISY_FLOOR_BILABIALS, "{all:?}");
}

/// Exact-shape agreement on the human clips with noise today (55.5; 52.7 without the
/// noise taken out), rounded down.
const NOISY_FLOOR_EXACT: f64 = 55.0;
/// Openness agreement on the human clips with noise today (63.1; 59.9 without), rounded
/// down.
const NOISY_FLOOR_OPENNESS: f64 = 63.0;
/// P/b/m closed on the human clips with noise today (21 of 22; 17 without the noise
/// taken out, 20 before an edge closure could lie next to an onset's first frames).
const NOISY_FLOOR_BILABIALS: usize = 21;

/// Exact-shape agreement on the human clips today (66.4), rounded down.
const HUMAN_FLOOR_EXACT: f64 = 66.0;
/// Openness agreement on the human clips today (73.5), rounded down.
const HUMAN_FLOOR_OPENNESS: f64 = 73.0;
/// P/b/m closed on the human clips today (of 22).
const HUMAN_FLOOR_BILABIALS: usize = 20;

#[test]
fn the_fallback_on_the_demo_voices() {
    let params = params();
    let mut total = LipsyncScore::default();
    let mut baseline = LipsyncScore::default();
    println!("line           frames  exact %  openness %  p/b/m closed");
    for line in [
        "en_greeting",
        "en_bread",
        "es_greeting",
        "de_bread",
        "fr_greeting",
    ] {
        let (s, b) = score(&voices(), line, &params);
        baseline.add(&b);
        println!(
            "{line:<14} {:>6}  {:>7.1}  {:>10.1}  {}/{}",
            s.frames,
            s.exact_percent(),
            s.openness_percent(),
            s.bilabials_closed,
            s.bilabials
        );
        total.add(&s);
    }
    println!(
        "{:<14} {:>6}  {:>7.1}  {:>10.1}  {}/{} ({:.0} %)",
        "all",
        total.frames,
        total.exact_percent(),
        total.openness_percent(),
        total.bilabials_closed,
        total.bilabials,
        total.bilabial_percent()
    );
    println!(
        "{:<14} {:>6}  {:>7.1}  {:>10.1}  (closed in silence, mid-open in speech)",
        "baseline",
        baseline.frames,
        baseline.exact_percent(),
        baseline.openness_percent()
    );
    assert!(total.frames > 1000, "every line is scored");
    // The demo voices' vowels are clean, yet the classes that real speech does not
    // support are off: the fallback beats the baseline in openness, not in exact shape.
    assert!(total.openness_percent() > baseline.openness_percent());
    // Today's figures, as floors: the analyser may only get better.
    assert!(total.exact_percent() >= FLOOR_EXACT, "{total:?}");
    assert!(total.openness_percent() >= FLOOR_OPENNESS, "{total:?}");
    assert!(total.bilabial_percent() >= FLOOR_BILABIAL, "{total:?}");
}

/// Exact-shape agreement of the fallback today (64.4), rounded down: 65.0 before an
/// edge closure could lie next to an onset's first frames, which closes the lips on
/// the 19th p/b/m and shows a few closures in silence (closed either way).
const FLOOR_EXACT: f64 = 64.0;
/// Openness agreement of the fallback today, rounded down.
const FLOOR_OPENNESS: f64 = 82.0;
/// Share of p/b/m the fallback closes today (19 of 19).
const FLOOR_BILABIAL: f64 = 100.0;
