//! The audio-only fallback: jaw and lip opening and a coarse viseme per frame, from the
//! audio alone, for voice clips that have no cue file.
//!
//! Per frame: a noise gate on the level of the voice band (no rumble, hum or DC),
//! opening a share of the way from the clip's own noise floor to its reference level,
//! decides whether the mouth may open, and shuts fast when the level falls far below
//! its recent peak (the end of speech); the analysis being offline, the gate's open
//! runs are then refined: a run that never rises clearly above the open level is room
//! noise (shut), and a run's quiet tail is shut. The level above the gate sets how far. The
//! lips close (`PP`) only on evidence: a quiet nasal murmur with a low second resonance
//! (an `m`), an energy dip with the second formant falling into it, or a short gap in
//! speech or the edge of speech (frames low in the clip's range from noise to speech
//! count as a gap there even where the gate, set lower for weak sounds, stays open; a
//! dip or gap that hisses is a fricative, no closure); each closure is shown for a
//! moment at its middle. Other short gaps inside speech are a stop's closure, shown
//! mid-open (`DD`); long ones are `sil`. The remaining speaking frames are classed by
//! cost, from their LPC formants (F1 for openness, F2 for rounding): the mid-open
//! default (`ih`, or `SS` on a fricative, `nn` when weak) unless a vowel prototype
//! (`aa`, `oh`; `E` and `ou` where their extra cost allows) is near; the open vowel
//! also weighs the frame's F1 within the speaker's own F1 range (percentiles of the
//! clip) and its level under the local peak. The path is smoothed by a
//! Viterbi pass with a switching cost and minimum durations.
//! Everything is deterministic; every tuned figure is in `assets/speech/audio_fallback.ron`.

use mien_core::Viseme;

use crate::{Cue, CueTrack, SymbolSet};

use super::features::{FeatureExtractor, FrameFeatures, SILENCE_DBFS, measure_frames};
use super::frames::{check_input, frame_count, frame_time_s, runs_where};
use super::gate::{Gate, levels_of, noise_floor, reference_level, refine_runs};
use super::lip_closures::{ClipFrames, mark_lip_closures};
use super::params::{AudioFallbackParams, Shape};
use super::smoothing::{AttackRelease, percentile};
use super::viterbi::best_path;
use super::vowel_classes::{CLASSES, class_costs, f1_range, f2_range, is_fricative, speaker_shift};
use super::{AnalysisError, DecodedAudio};

/// The note to show when a clip's mouth motion comes from this fallback.
pub const FALLBACK_NOTE: &str = "no cue file: using the audio-only fallback (jaw and lip opening and a coarse viseme from the audio's energy and spectrum); give phoneme or viseme cues for accurate lip-sync";

/// The fallback's result for one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FallbackFrame {
    /// Jaw opening, 0 (closed) .. 1 (fully open).
    pub jaw_open: f64,
    /// Lip opening, 0 (closed) .. 1 (fully open).
    pub lip_open: f64,
    /// The coarse mouth shape.
    pub viseme: Viseme,
}

/// The fallback's frames of one clip: frame `i` at `t = i / fps`.
#[derive(Debug, Clone, PartialEq)]
pub struct FallbackTrack {
    /// Frames per second of the grid.
    pub fps: f64,
    /// One entry per frame, `0 ..= floor(duration · fps + 1e-9)`.
    pub frames: Vec<FallbackFrame>,
}

impl FallbackTrack {
    /// The time of frame `i` in seconds.
    pub fn time_s(&self, i: usize) -> f64 {
        frame_time_s(i, self.fps)
    }

    /// The frames' visemes as a timed track of the `viseme` set, for a clip of
    /// `duration_s`: each run of frames with one viseme becomes one cue, from halfway to
    /// the frame before it to halfway to the frame after it (the clip's ends at its
    /// ends); `sil` becomes silence. It can be saved as a cue file, corrected by hand and
    /// read back like any other.
    pub fn cue_track(&self, duration_s: f64) -> CueTrack {
        let mut cues: Vec<Cue> = Vec::new();
        let n = self.frames.len();
        let mut start = 0;
        while start < n {
            let viseme = self.frames[start].viseme;
            let mut end = start + 1;
            while end < n && self.frames[end].viseme == viseme {
                end += 1;
            }
            let start_s = if start == 0 {
                0.0
            } else {
                cues.last().map_or(0.0, |c| c.end_s)
            };
            let end_s = if end == n {
                duration_s.max(start_s)
            } else {
                ((end as f64 - 0.5) / self.fps).clamp(start_s, duration_s.max(start_s))
            };
            let symbol = if viseme == Viseme::Sil {
                ""
            } else {
                viseme.name()
            };
            cues.push(Cue::new(start_s, end_s, symbol));
            start = end;
        }
        // Contiguous from zero and finite by construction.
        CueTrack::new(SymbolSet::Viseme, cues).unwrap_or_else(|_| {
            CueTrack::new(SymbolSet::Viseme, Vec::new()).expect("an empty track is valid")
        })
    }
}

/// The shape of an open class (closed classes have none).
fn shape(v: Viseme, p: &AudioFallbackParams) -> Option<Shape> {
    let s = &p.shapes;
    match v {
        Viseme::Aa => Some(s.aa),
        Viseme::E => Some(s.E),
        Viseme::Ih => Some(s.ih),
        Viseme::Oh => Some(s.oh),
        Viseme::Ou => Some(s.ou),
        Viseme::SS => Some(s.SS),
        Viseme::Nn | Viseme::DD => Some(s.nn),
        _ => None,
    }
}

/// Frames `0..n` of `audio` at `fps` measured; in a noisy room (the reference less than
/// `clean_above_db` over the noise floor, or the floor too near it to be one), measured
/// again less the room's steady noise, the mean spectrum of the frames at or under the
/// floor.
fn measured(
    audio: &DecodedAudio,
    params: &AudioFallbackParams,
    n: usize,
    fps: f64,
) -> Vec<FrameFeatures> {
    let features = measure_frames(audio, params, n, fps, None);
    let g = &params.gate;
    let levels = levels_of(&features);
    let (Some(reference), Some(noise)) = (
        reference_level(&levels, g),
        percentile(&levels, g.noise_percentile.0),
    ) else {
        return features;
    };
    if noise <= SILENCE_DBFS || reference - noise >= params.denoise.clean_above_db.0 {
        return features;
    }
    let quietest: Vec<usize> = (0..n).filter(|&i| levels[i] <= noise).collect();
    match FeatureExtractor::for_params(audio.sample_rate, params).noise_spectrum(
        &audio.samples,
        &quietest,
        fps,
    ) {
        Some(spectrum) => measure_frames(audio, params, n, fps, Some((&spectrum, &params.denoise))),
        None => features,
    }
}

/// Runs the fallback on `audio` at `fps` with `params`.
///
/// ```
/// use mien_speech::{AudioFallbackParams, DecodedAudio, analyse_fallback};
/// let silent = DecodedAudio { sample_rate: 16_000, samples: vec![0.0; 16_000], channels_in_source: 1 };
/// let track = analyse_fallback(&silent, 60.0, &AudioFallbackParams::builtin()).unwrap();
/// assert_eq!(track.frames.len(), 61);
/// assert!(track.frames.iter().all(|f| f.jaw_open == 0.0 && f.viseme.name() == "sil"));
/// ```
pub fn analyse_fallback(
    audio: &DecodedAudio,
    fps: f64,
    params: &AudioFallbackParams,
) -> Result<FallbackTrack, AnalysisError> {
    check_input(audio, fps)?;
    let n = frame_count(audio.duration_s(), fps);
    let features = measured(audio, params, n, fps);
    let g = &params.gate;
    let all_levels = levels_of(&features);
    let Some(reference) = reference_level(&all_levels, g) else {
        let closed = FallbackFrame {
            jaw_open: 0.0,
            lip_open: 0.0,
            viseme: Viseme::Sil,
        };
        return Ok(FallbackTrack {
            fps,
            frames: vec![closed; n],
        });
    };
    let noise = noise_floor(&all_levels, g, reference);
    let frames_of = |secs: f64| (secs * fps).round() as usize;
    // A level that speech reaches: under the reference by at most
    // open_below_reference_db, and at least above_noise_db and `share` of the way from
    // the noise floor up to the reference.
    let speech_level = |share: f64| {
        (reference - g.open_below_reference_db.0)
            .max(noise + g.above_noise_db.0)
            .max(noise + share * (reference - noise))
    };
    let open_db = speech_level(g.above_noise_share.0);
    let hysteresis = g.close_below_reference_db.0 - g.open_below_reference_db.0;
    let mut gate = Gate::new(
        g,
        open_db,
        (reference - g.close_below_reference_db.0).max(open_db - hysteresis),
        fps,
    );
    let range = params.opening.range_db.0;
    let mut speaking: Vec<bool> = features.iter().map(|f| gate.step(f.level_dbfs)).collect();
    refine_runs(&mut speaking, &all_levels, open_db, g, fps);
    let openings: Vec<f64> = features
        .iter()
        .zip(&speaking)
        .map(|(f, &s)| {
            if s {
                ((f.level_dbfs - open_db) / range).clamp(0.0, 1.0)
            } else {
                0.0
            }
        })
        .collect();

    // None: to be classified; Some: decided by the gate and the closure detector.
    let mut decided: Vec<Option<Viseme>> = speaking
        .iter()
        .map(|&s| if s { None } else { Some(Viseme::Sil) })
        .collect();

    // Shut gaps inside speech, short enough, are a stop's closure: mid-open.
    let gap_fill = frames_of(params.classify.gap_fill_max_s.0);
    for (start, end) in runs_where(n, |i| !speaking[i]) {
        if start > 0 && end < n && end - start <= gap_fill {
            decided[start..end]
                .iter_mut()
                .for_each(|d| *d = Some(Viseme::DD));
        }
    }

    // Lip closures: murmurs, and dips or gaps with F2 falling into them.
    let levels: Vec<f64> = features
        .iter()
        .zip(&speaking)
        .map(|(f, &s)| if s { f.level_dbfs } else { SILENCE_DBFS })
        .collect();
    let clip = ClipFrames {
        features: &features,
        speaking: &speaking,
        levels: &levels,
        reference,
        noise,
        fps,
    };
    mark_lip_closures(
        &mut decided,
        clip,
        speech_level(params.closures.gap_above_noise_share.0),
        params,
    );

    // The remaining speaking frames: classes by Viterbi over each run.
    let c = &params.classify;
    let shift = speaker_shift(&features, &speaking, reference, c);
    let open_range = f1_range(&features, &speaking, reference, c);
    let front_range = f2_range(&features, &speaking, reference, c);
    let local = frames_of(c.open_local_s.0);
    let local_peak: Vec<f64> = (0..n)
        .map(|k| {
            let (lo, hi) = (k.saturating_sub(local), (k + local + 1).min(n));
            levels[lo..hi].iter().copied().fold(SILENCE_DBFS, f64::max)
        })
        .collect();
    let sm = &params.smoothing;
    let min_frames = frames_of(sm.min_duration_s.0).max(1);
    let mut classes: Vec<Viseme> = decided.iter().map(|d| d.unwrap_or(Viseme::Sil)).collect();
    for (start, end) in runs_where(n, |i| decided[i].is_none()) {
        let costs: Vec<f64> = (start..end)
            .flat_map(|k| {
                let f = &features[k];
                class_costs(
                    f,
                    reference - f.level_dbfs,
                    local_peak[k] - f.level_dbfs,
                    shift,
                    open_range,
                    front_range,
                    c,
                )
            })
            .collect();
        let path = best_path(&costs, CLASSES.len(), sm.switch_cost.0, min_frames);
        for (k, &s) in path.iter().enumerate() {
            let f = &features[start + k];
            classes[start + k] = match CLASSES[s] {
                Viseme::Ih if is_fricative(f, c) => Viseme::SS,
                Viseme::Ih if reference - f.level_dbfs > c.vowel_below_reference_db.0 => Viseme::Nn,
                v => v,
            };
        }
    }

    // Jaw and lips follow their targets smoothly, and close at once with the gate.
    let o = &params.opening;
    let mut jaw = AttackRelease::new(o.attack_s.0, o.release_s.0, fps);
    let mut lips = AttackRelease::new(o.attack_s.0, o.release_s.0, fps);
    let frames = (0..n)
        .map(
            |i| match shape(classes[i], params).filter(|_| speaking[i]) {
                Some(s) => FallbackFrame {
                    jaw_open: jaw.step(openings[i] * s.jaw.0).clamp(0.0, 1.0),
                    lip_open: lips.step(openings[i] * s.lips.0).clamp(0.0, 1.0),
                    viseme: classes[i],
                },
                None => {
                    jaw.reset(0.0);
                    lips.reset(0.0);
                    FallbackFrame {
                        jaw_open: 0.0,
                        lip_open: 0.0,
                        viseme: classes[i],
                    }
                }
            },
        )
        .collect();
    Ok(FallbackTrack { fps, frames })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_of_frames_become_contiguous_cues() {
        let frame = |viseme| FallbackFrame {
            jaw_open: 0.0,
            lip_open: 0.0,
            viseme,
        };
        let track = FallbackTrack {
            fps: 10.0,
            frames: vec![
                frame(Viseme::Sil),
                frame(Viseme::Aa),
                frame(Viseme::Aa),
                frame(Viseme::PP),
                frame(Viseme::Sil),
            ],
        };
        let cues = track.cue_track(0.42);
        let spans: Vec<(f64, f64, &str)> = cues
            .cues()
            .iter()
            .map(|c| (c.start_s, c.end_s, c.symbol.as_str()))
            .collect();
        assert_eq!(
            spans,
            vec![
                (0.0, 0.05, ""),
                (0.05, 0.25, "aa"),
                (0.25, 0.35, "PP"),
                (0.35, 0.42, "")
            ]
        );
        assert_eq!(cues.set(), SymbolSet::Viseme);
        // Read back as a cue file, it is the same track.
        let text = crate::to_native_json(&cues);
        let back = crate::import(
            text.as_bytes(),
            &crate::ImportOptions {
                file_name: "a.json".into(),
                ..crate::ImportOptions::default()
            },
        )
        .unwrap();
        assert_eq!(back.track, cues);
    }

    /// A vowel-like buzz: harmonics of `f0` shaped by two formants.
    fn vowel(rate: u32, secs: f64, f0: f64, formants: [f64; 2], amp: f64) -> Vec<f32> {
        let n = (secs * f64::from(rate)) as usize;
        let nyquist = f64::from(rate) / 2.0;
        (0..n)
            .map(|k| {
                let t = k as f64 / f64::from(rate);
                let mut s = 0.0;
                let mut h = 1.0;
                while h * f0 < nyquist.min(5000.0) {
                    let f = h * f0;
                    let gain: f64 = formants
                        .iter()
                        .map(|&fm| 1.0 / (1.0 + ((f - fm) / 120.0).powi(2)))
                        .sum();
                    s += gain * (2.0 * std::f64::consts::PI * f * t).sin();
                    h += 1.0;
                }
                (amp * s / 3.0) as f32
            })
            .collect()
    }

    fn clip(parts: Vec<Vec<f32>>) -> DecodedAudio {
        DecodedAudio {
            sample_rate: 16_000,
            samples: parts.concat(),
            channels_in_source: 1,
        }
    }

    #[test]
    fn closed_in_silence_open_in_vowels_and_mid_in_short_gaps() {
        let rate = 16_000;
        let silence = |s: f64| vec![0.0f32; (s * f64::from(rate)) as usize];
        let audio = clip(vec![
            silence(0.4),
            vowel(rate, 0.4, 120.0, [750.0, 1200.0], 0.5),
            silence(0.08),
            vowel(rate, 0.4, 120.0, [750.0, 1200.0], 0.5),
            silence(0.5),
        ]);
        let track = analyse_fallback(&audio, 60.0, &AudioFallbackParams::builtin()).unwrap();
        let at = |t: f64| track.frames[(t * 60.0).round() as usize];
        for t in [0.0, 0.2, 0.35, 1.5, 1.7] {
            assert_eq!(at(t).jaw_open, 0.0, "t = {t}");
            assert_eq!(at(t).viseme, Viseme::Sil, "t = {t}");
        }
        assert!(at(0.6).jaw_open > 0.5, "{:?}", at(0.6));
        assert!(at(1.1).jaw_open > 0.5, "{:?}", at(1.1));
        // A short gap between vowels is a stop's closure: mid-open (no lip opening)
        // but for a blink of the lips at its middle, at most show_max_s long (the lips
        // close in most stops' gaps; a gap says too little to tell which).
        let gap: Vec<Viseme> = (49..=51).map(|i| track.frames[i].viseme).collect();
        assert!(
            gap.iter().all(|v| matches!(v, Viseme::DD | Viseme::PP)),
            "{gap:?}"
        );
        assert!(gap.contains(&Viseme::DD), "{gap:?}");
        assert!(
            gap.iter().filter(|v| **v == Viseme::PP).count() <= 2,
            "{gap:?}"
        );
        assert_eq!(at(0.84).lip_open, 0.0);
        // Elsewhere the lips close only just outside speech (speech starts at 0.4 s
        // and ends at 1.28 s; a closure there is edge_s long).
        for (i, f) in track.frames.iter().enumerate() {
            if f.viseme == Viseme::PP && !(49..=51).contains(&i) {
                let t = i as f64 / 60.0;
                assert!(
                    (0.33..0.4).contains(&t) || (1.28..1.35).contains(&t),
                    "t = {t}"
                );
            }
        }
    }

    #[test]
    fn the_mouth_closes_soon_after_speech_even_with_a_reverberant_tail() {
        let rate = 16_000;
        let mut samples = vec![0.0f32; 4000];
        samples.extend(vowel(rate, 0.4, 120.0, [750.0, 1200.0], 0.5));
        // A tail decaying by 30 dB over 0.5 s, far above the gate's levels throughout.
        let tail = vowel(rate, 0.5, 120.0, [750.0, 1200.0], 0.5);
        samples.extend(
            tail.iter()
                .enumerate()
                .map(|(k, s)| s * 10f32.powf(-1.5 * k as f32 / tail.len() as f32) * 0.3),
        );
        samples.extend(vec![0.0f32; 4000]);
        let track =
            analyse_fallback(&clip(vec![samples]), 100.0, &AudioFallbackParams::builtin()).unwrap();
        // Speech ends at 0.65 s; by 0.8 s the mouth is shut.
        assert!(track.frames[50].jaw_open > 0.3);
        assert!(
            track.frames[80..]
                .iter()
                .all(|f| f.jaw_open == 0.0 && f.viseme == Viseme::Sil),
            "{:?}",
            &track.frames[65..90]
        );
    }

    /// The frames shown closed (PP) among `frames` of a 16 kHz clip at 100 fps: a
    /// quarter second of silence, an open vowel, `middle` (from 0.55 s), the vowel
    /// again and silence.
    fn closed_frames_around(middle: Vec<f32>, frames: std::ops::Range<usize>) -> usize {
        let open = || vowel(16_000, 0.3, 120.0, [750.0, 1200.0], 0.5);
        let audio = clip(vec![
            vec![0.0; 4000],
            open(),
            middle,
            open(),
            vec![0.0; 4000],
        ]);
        let track = analyse_fallback(&audio, 100.0, &AudioFallbackParams::builtin()).unwrap();
        track.frames[frames]
            .iter()
            .filter(|f| f.viseme == Viseme::PP)
            .count()
    }

    #[test]
    fn speech_that_starts_softly_still_has_its_lips_close_before_it() {
        let rate = 16_000;
        let track = |onset_s: f64| {
            let audio = clip(vec![
                vec![0.0; 6400],
                // The first 20 ms of the word 16 dB under its vowel (a release, or a
                // voice rising): speech already, yet inside the dip before the vowel.
                vowel(rate, onset_s, 120.0, [750.0, 1200.0], 0.08),
                vowel(rate, 0.4, 120.0, [750.0, 1200.0], 0.5),
                vec![0.0; 6400],
            ]);
            analyse_fallback(&audio, 100.0, &AudioFallbackParams::builtin()).unwrap()
        };
        for onset_s in [0.0, 0.02] {
            let t = track(onset_s);
            // The speech starts at 0.40 s: a closure just before it, in the silence.
            let closed: Vec<usize> = (30..42)
                .filter(|&i| t.frames[i].viseme == Viseme::PP)
                .collect();
            assert!(
                !closed.is_empty(),
                "onset {onset_s} s: {:?}",
                &t.frames[30..45]
            );
            assert!(closed.iter().all(|&i| i < 40), "in the silence: {closed:?}");
        }
    }

    #[test]
    fn a_quiet_murmur_with_a_low_second_resonance_closes_the_lips() {
        let rate = 16_000;
        // The murmur spans 0.55 .. 0.63 s.
        let with_murmur = |formants: [f64; 2]| {
            closed_frames_around(vowel(rate, 0.08, 120.0, formants, 0.1), 55..64)
        };
        // (A closure is shown for show_max_s, one frame at 100 fps.)
        assert!(with_murmur([220.0, 1000.0]) >= 1, "an m closes the lips");
        assert_eq!(with_murmur([380.0, 1800.0]), 0, "an n does not");
    }

    #[test]
    fn in_a_noisy_room_weak_sounds_speak_and_a_stop_still_closes_the_lips() {
        let rate = 16_000;
        // A room's steady noise (a fixed pseudo-random sequence) about 23 dB under the
        // vowels, under everything.
        let mut white = crate::audio::white_noise(12_345);
        let mut noise = move || white() as f32 * 0.06;
        let speech = [
            vec![0.0; 6400],
            vowel(rate, 0.3, 120.0, [750.0, 1200.0], 0.5),
            // A weak consonant, 14 dB under the vowels (less than a dip or the gate's
            // release asks) and 9 dB over the noise: more than a fifth of the way up
            // to the vowels (the gate opens), less than half (a gap for the closures).
            vowel(rate, 0.08, 120.0, [300.0, 900.0], 0.1),
            vowel(rate, 0.3, 120.0, [750.0, 1200.0], 0.5),
            vec![0.0; 6400],
        ]
        .concat();
        let audio = clip(vec![speech.iter().map(|&s| s + noise()).collect()]);
        let track = analyse_fallback(&audio, 100.0, &AudioFallbackParams::builtin()).unwrap();
        // The weak stretch spans 0.7 .. 0.78 s; the pauses are shut.
        let weak = &track.frames[70..78];
        assert!(
            weak.iter().filter(|f| f.jaw_open > 0.0).count() >= weak.len() / 2,
            "{weak:?}"
        );
        assert!(weak.iter().any(|f| f.viseme == Viseme::PP), "{weak:?}");
        assert!(track.frames[..30].iter().all(|f| f.viseme == Viseme::Sil));
        assert!(
            track.frames[track.frames.len() - 30..]
                .iter()
                .all(|f| f.viseme == Viseme::Sil)
        );
    }

    #[test]
    fn in_a_very_noisy_room_words_open_and_the_pause_between_them_closes() {
        let rate = 16_000;
        let word = || {
            [
                vowel(rate, 0.25, 120.0, [750.0, 1200.0], 0.5),
                vowel(rate, 0.1, 120.0, [400.0, 2000.0], 0.4),
            ]
            .concat()
        };
        // Two words with a pause of 0.2 s between them, under steady noise that the
        // vowels barely clear: at the first level, without the noise taken out, the
        // gate never opens; at the second, it never shuts.
        for scale in [0.5, 0.7] {
            let mut white = crate::audio::white_noise(4_242);
            let mut noise = move || white() as f32 * scale;
            let speech = [
                vec![0.0; 4800],
                word(),
                vec![0.0; 3200],
                word(),
                vec![0.0; 4800],
            ]
            .concat();
            let audio = clip(vec![speech.iter().map(|&s| s + noise()).collect()]);
            let closed_and_open = |params: &AudioFallbackParams| {
                let track = analyse_fallback(&audio, 100.0, params).unwrap();
                // The pause spans 0.65 .. 0.85 s, the words 0.3 .. 0.65 and 0.85 .. 1.2.
                let pause = track.frames[68..83]
                    .iter()
                    .filter(|f| f.jaw_open == 0.0)
                    .count();
                let words = track.frames[33..62]
                    .iter()
                    .chain(&track.frames[88..117])
                    .filter(|f| f.jaw_open > 0.0)
                    .count();
                (pause, words)
            };
            let (pause, words) = closed_and_open(&AudioFallbackParams::builtin());
            assert!(pause >= 13, "{scale}: {pause} of 15 pause frames closed");
            assert!(words >= 54, "{scale}: {words} of 58 word frames open");
            let mut plain = AudioFallbackParams::builtin();
            plain.denoise.clean_above_db = crate::audio::params::Positive(1e-3);
            let (pause, words) = closed_and_open(&plain);
            assert!(pause < 13 || words < 54, "{scale}: {pause} {words}");
        }
    }

    #[test]
    fn a_hiss_between_vowels_is_no_lip_closure() {
        let mut white = crate::audio::white_noise(777);
        // The gap spans 0.55 .. 0.63 s.
        let with_gap = |gap: Vec<f32>| closed_frames_around(gap, 54..65);
        // A voiceless fricative: 80 ms of differentiated (high-frequency) noise some
        // 25 dB under the vowels ...
        let mut previous = 0.0;
        let hiss: Vec<f32> = (0..1280)
            .map(|_| {
                let w = white();
                let s = (w - previous) * 0.05;
                previous = w;
                s as f32
            })
            .collect();
        assert_eq!(with_gap(hiss), 0, "a hiss");
        // ... where the silence of a stop closes the lips.
        assert!(with_gap(vec![0.0; 1280]) >= 1, "a silence");
    }

    #[test]
    fn classes_follow_the_spectrum() {
        let rate = 16_000;
        let class_with = |formants: [f64; 2], p: &AudioFallbackParams| {
            let audio = clip(vec![vowel(rate, 0.5, 110.0, formants, 0.5)]);
            analyse_fallback(&audio, 60.0, p).unwrap().frames[15].viseme
        };
        let builtin = AudioFallbackParams::builtin();
        let class_of = |formants: [f64; 2]| class_with(formants, &builtin);
        assert_eq!(class_of([750.0, 1250.0]), Viseme::Aa);
        assert!(matches!(class_of([400.0, 2300.0]), Viseme::E | Viseme::Ih));
        // The shipped figures keep the rounded classes out of reach (on real speech
        // they were wrong more often than right): a close back vowel is mid-open ...
        assert_eq!(class_of([330.0, 850.0]), Viseme::Ih);
        // ... and with their extra cost taken away it is rounded.
        let mut rounding = builtin.clone();
        rounding.classify.vowel_extra_cost.oh = 0.0;
        rounding.classify.vowel_extra_cost.ou = 0.0;
        assert!(matches!(
            class_with([330.0, 850.0], &rounding),
            Viseme::Oh | Viseme::Ou
        ));
        // White-ish noise (a hash of the index) reads as a fricative.
        let noise: Vec<f32> = (0..8000u32)
            .map(|k| ((k.wrapping_mul(2_654_435_761) >> 8) as f32 / 16_777_216.0 - 0.5) * 0.5)
            .collect();
        let track =
            analyse_fallback(&clip(vec![noise]), 60.0, &AudioFallbackParams::builtin()).unwrap();
        assert_eq!(track.frames[15].viseme, Viseme::SS);
    }

    #[test]
    fn a_quiet_clip_opens_like_a_loud_one_and_output_is_deterministic() {
        let rate = 16_000;
        let loud = clip(vec![
            vec![0.0; 4000],
            vowel(rate, 0.4, 120.0, [750.0, 1200.0], 0.5),
        ]);
        let quiet = DecodedAudio {
            samples: loud.samples.iter().map(|s| s * 0.01).collect(),
            ..loud.clone()
        };
        let p = AudioFallbackParams::builtin();
        let a = analyse_fallback(&loud, 60.0, &p).unwrap();
        let b = analyse_fallback(&quiet, 60.0, &p).unwrap();
        assert_eq!(a.frames.len(), b.frames.len());
        for (x, y) in a.frames.iter().zip(&b.frames) {
            assert_eq!(x.viseme, y.viseme);
            assert!((x.jaw_open - y.jaw_open).abs() < 1e-3);
        }
        assert_eq!(a, analyse_fallback(&loud, 60.0, &p).unwrap());
        assert!(analyse_fallback(&loud, f64::NAN, &p).is_err());
    }
}
