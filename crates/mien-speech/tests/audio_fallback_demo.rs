//! The audio-only fallback on the demo voice lines (`assets/voices/`): the mouth is
//! closed where the line's TextGrid says silence and open in most vowel frames.

use std::path::PathBuf;

use mien_speech::{AudioFallbackParams, analyse_fallback, decode_file};

const LINES: [&str; 5] = [
    "en_greeting",
    "en_bread",
    "es_greeting",
    "de_bread",
    "fr_greeting",
];
const FPS: f64 = 60.0;
/// Frames this close to a speech boundary are left out of the silence check: the
/// analysis window (30 ms) centred on them still hears the speech.
const MARGIN_S: f64 = 0.05;

/// The `phones` tier of a long-format TextGrid as (xmin, xmax, text).
fn phones(textgrid: &str) -> Vec<(f64, f64, String)> {
    let tier = &textgrid[textgrid.find("name = \"phones\"").expect("a phones tier")..];
    let (mut xmin, mut xmax, mut out) = (0.0, 0.0, Vec::new());
    for line in tier.lines().map(str::trim) {
        if let Some(v) = line.strip_prefix("xmin = ") {
            xmin = v.parse().unwrap();
        } else if let Some(v) = line.strip_prefix("xmax = ") {
            xmax = v.parse().unwrap();
        } else if let Some(v) = line.strip_prefix("text = ") {
            out.push((xmin, xmax, v.trim_matches('"').to_owned()));
        }
    }
    out
}

/// Whether an IPA phone is a vowel (or diphthong).
fn is_vowel(phone: &str) -> bool {
    phone
        .chars()
        .any(|c| "aeiouyæɑɒɐəɚɛɜɪɔʊʌøœɤɯɨʉ".contains(c))
}

/// Deterministic noise, uniform in `-amp..amp`.
fn noise(n: usize, amp: f32) -> impl Iterator<Item = f32> {
    let mut state = 0x2545_f491_u32;
    (0..n).map(move |_| {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        (state as f32 / u32::MAX as f32 * 2.0 - 1.0) * amp
    })
}

#[test]
fn closed_in_silence_open_in_vowels_on_every_demo_line() {
    check_demo_lines(0.0);
}

/// The same with a noise floor about 45 dB under the speech, which the gate must ignore.
#[test]
fn closed_in_silence_over_a_noise_floor() {
    check_demo_lines(0.002);
}

fn check_demo_lines(noise_amp: f32) {
    let voices = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices");
    let params = AudioFallbackParams::builtin();
    let (mut silent, mut silent_closed, mut vowel, mut vowel_open) = (0, 0, 0, 0);
    for name in LINES {
        let mut audio = decode_file(&voices.join(format!("{name}.wav"))).unwrap();
        let n = audio.samples.len();
        audio
            .samples
            .iter_mut()
            .zip(noise(n, noise_amp))
            .for_each(|(s, e)| *s += e);
        let grid =
            phones(&std::fs::read_to_string(voices.join(format!("{name}.TextGrid"))).unwrap());
        let track = analyse_fallback(&audio, FPS, &params).unwrap();
        assert_eq!(
            track.frames.len(),
            (audio.duration_s() * FPS + 1e-9).floor() as usize + 1
        );
        let (mut s, mut sc, mut v, mut vo) = (0, 0, 0, 0);
        for (i, frame) in track.frames.iter().enumerate() {
            let t = track.time_s(i);
            let Some((xmin, xmax, text)) = grid.iter().find(|(a, b, _)| *a <= t && t < *b) else {
                continue;
            };
            if text.is_empty() {
                let after_speech = *xmin > 0.0;
                if (!after_speech || t >= xmin + MARGIN_S) && t <= xmax - MARGIN_S {
                    s += 1;
                    if frame.jaw_open == 0.0 && frame.lip_open == 0.0 {
                        sc += 1;
                    } else {
                        eprintln!("{name}: open in silence at {t} s: {frame:?}");
                    }
                }
            } else if is_vowel(text) {
                v += 1;
                if frame.jaw_open > 0.05 && frame.lip_open > 0.05 {
                    vo += 1;
                }
            }
        }
        eprintln!(
            "{name} (noise {noise_amp}): silence {sc}/{s} frames closed; vowels {vo}/{v} frames open"
        );
        assert!(s > 10, "{name}: the line has silence to check");
        assert_eq!(sc, s, "{name}: the mouth must be closed in silence");
        assert!(
            vo as f64 >= 0.8 * v as f64,
            "{name}: only {vo} of {v} vowel frames open"
        );
        (silent, silent_closed, vowel, vowel_open) =
            (silent + s, silent_closed + sc, vowel + v, vowel_open + vo);
    }
    eprintln!(
        "all lines (noise {noise_amp}): silence {silent_closed}/{silent} frames closed; vowels {vowel_open}/{vowel} frames open"
    );
}
