//! The audio-only fallback: jaw and lip opening and a coarse viseme per frame, from the
//! audio's energy and spectrum alone, for voice clips that have no cue file.
//!
//! Per frame: a noise gate relative to the clip's own level decides whether the mouth
//! may open (with hysteresis and a hold); the level above the gate sets how far; the
//! high band's share and the zero-crossing rate mark fricatives (`SS`), and the low and
//! mid bands' centroids, rough stand-ins for the first two formants, pick a vowel class
//! (`aa`, `E`, `ih`, `oh`, `ou`) or a quiet voiced closure (`PP` closed, `nn`). A class
//! must persist a little before it shows. While the gate is shut the mouth is closed:
//! `PP` for a short gap inside speech (a stop closure), `sil` otherwise.

use mien_core::Viseme;

use crate::{Cue, CueTrack, SymbolSet};

use super::features::{FeatureExtractor, FrameFeatures, SILENCE_DBFS};
use super::frames::{check_input, frame_count, frame_time_s};
use super::params::{AudioFallbackParams, Shape};
use super::smoothing::{AttackRelease, percentile};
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

/// The noise gate's state machine.
struct Gate {
    open_db: f64,
    close_db: f64,
    floor_dbfs: f64,
    hold_frames: usize,
    open: bool,
    below_for: usize,
}

impl Gate {
    fn step(&mut self, level: f64) -> bool {
        if level <= self.floor_dbfs {
            self.open = false;
        } else if !self.open {
            self.open = level > self.open_db;
            self.below_for = 0;
        } else if level < self.close_db {
            self.below_for += 1;
            if self.below_for > self.hold_frames {
                self.open = false;
            }
        } else {
            self.below_for = 0;
        }
        self.open
    }
}

/// The class of an open frame from its features and its level above the reference.
fn classify(f: &FrameFeatures, below_reference_db: f64, p: &AudioFallbackParams) -> Viseme {
    let c = &p.classify;
    let (f1, f2) = (f.low_centroid_hz, f.mid_centroid_hz);
    if f.band_share[2] > c.fricative_high_share.0
        || f.zero_crossings_per_s > c.fricative_zero_crossings_per_s.0
    {
        Viseme::SS
    } else if f1 < c.murmur_max_f1_hz.0 && below_reference_db > c.murmur_below_reference_db.0 {
        if f2 < c.back_f2_hz.0 {
            Viseme::PP
        } else {
            Viseme::Nn
        }
    } else if f1 >= c.open_f1_hz.0 {
        Viseme::Aa
    } else if f2 >= c.front_f2_hz.0 {
        if f1 < c.close_f1_hz.0 {
            Viseme::Ih
        } else {
            Viseme::E
        }
    } else if f2 < c.back_f2_hz.0 {
        if f1 < c.close_f1_hz.0 {
            Viseme::Ou
        } else {
            Viseme::Oh
        }
    } else {
        Viseme::E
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
        Viseme::Nn => Some(s.nn),
        _ => None,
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
    let mut extractor = FeatureExtractor::new(audio.sample_rate, params.window_s.0, &params.bands);
    let features: Vec<FrameFeatures> = (0..n)
        .map(|i| extractor.measure(&audio.samples, i, fps))
        .collect();

    let g = &params.gate;
    let audible: Vec<f64> = features
        .iter()
        .map(|f| f.level_dbfs)
        .filter(|&l| l > SILENCE_DBFS && l > g.floor_dbfs)
        .collect();
    let Some(reference) = percentile(&audible, g.reference_percentile.0) else {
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
    let frames_of = |secs: f64| (secs * fps).round() as usize;
    let mut gate = Gate {
        open_db: reference - g.open_below_reference_db.0,
        close_db: reference - g.close_below_reference_db.0,
        floor_dbfs: g.floor_dbfs,
        hold_frames: frames_of(g.hold_s.0),
        open: false,
        below_for: 0,
    };
    let gate_level = gate.open_db;
    let range = params.opening.range_db.0;
    let class_hold = frames_of(params.classify.hold_s.0).max(1);

    // Gate, opening and class per frame.
    let mut open = Vec::with_capacity(n);
    let mut classes = Vec::with_capacity(n);
    let mut openings = Vec::with_capacity(n);
    let (mut shown, mut candidate, mut candidate_for) = (Viseme::Sil, Viseme::Sil, 0usize);
    for f in &features {
        let is_open = gate.step(f.level_dbfs);
        let opening = if is_open {
            ((f.level_dbfs - gate_level) / range).clamp(0.0, 1.0)
        } else {
            0.0
        };
        if is_open {
            let class = classify(f, reference - f.level_dbfs, params);
            if class == candidate {
                candidate_for += 1;
            } else {
                (candidate, candidate_for) = (class, 1);
            }
            // The first class after a closure shows at once; later changes must persist.
            if shown == Viseme::Sil || candidate_for >= class_hold {
                shown = candidate;
            }
        } else {
            (shown, candidate, candidate_for) = (Viseme::Sil, Viseme::Sil, 0);
        }
        open.push(is_open);
        openings.push(opening);
        classes.push(shown);
    }

    // Short shut gaps inside speech are lip closures.
    let closure_max = frames_of(params.classify.closure_max_s.0);
    let mut i = 0;
    while i < n {
        if open[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && !open[i] {
            i += 1;
        }
        if start > 0 && i < n && i - start <= closure_max {
            classes[start..i].iter_mut().for_each(|c| *c = Viseme::PP);
        }
    }

    // Jaw and lips follow their targets smoothly, and close at once with the gate.
    let o = &params.opening;
    let mut jaw = AttackRelease::new(o.attack_s.0, o.release_s.0, fps);
    let mut lips = AttackRelease::new(o.attack_s.0, o.release_s.0, fps);
    let frames = (0..n)
        .map(|i| match shape(classes[i], params).filter(|_| open[i]) {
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
        })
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
    fn closed_in_silence_open_in_vowels_and_pp_in_short_gaps() {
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
        assert_eq!(at(0.84).viseme, Viseme::PP);
        assert_eq!(at(0.84).lip_open, 0.0);
    }

    #[test]
    fn classes_follow_the_spectrum() {
        let rate = 16_000;
        let class_of = |formants: [f64; 2]| {
            let audio = clip(vec![vowel(rate, 0.5, 110.0, formants, 0.5)]);
            let track = analyse_fallback(&audio, 60.0, &AudioFallbackParams::builtin()).unwrap();
            track.frames[15].viseme
        };
        assert_eq!(class_of([750.0, 1250.0]), Viseme::Aa);
        assert!(matches!(class_of([400.0, 2300.0]), Viseme::E | Viseme::Ih));
        assert!(matches!(class_of([300.0, 650.0]), Viseme::Oh | Viseme::Ou));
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
