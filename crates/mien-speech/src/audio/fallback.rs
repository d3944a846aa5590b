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
use super::frames::{check_input, frame_count, frame_time_s};
use super::params::{AudioFallbackParams, Shape};
use super::smoothing::{AttackRelease, percentile};
use super::viterbi::best_path;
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

/// The noise gate's state machine. Besides the levels, it shuts fast when the level
/// falls far below its recent peak (the end of a word, even in a reverberant room), and
/// then opens again only on a new onset: a rise above the lowest level since it shut.
struct Gate {
    open_db: f64,
    close_db: f64,
    floor_dbfs: f64,
    hold_frames: usize,
    release_drop_db: f64,
    peak_decay_db: f64,
    reopen_rise_db: f64,
    open: bool,
    below_for: usize,
    peak: f64,
    trough: f64,
}

impl Gate {
    fn step(&mut self, level: f64) -> bool {
        if level <= self.floor_dbfs {
            self.open = false;
            self.trough = level;
        } else if !self.open {
            self.trough = self.trough.min(level);
            self.open = level > self.open_db && level >= self.trough + self.reopen_rise_db;
            self.below_for = 0;
            self.peak = level;
        } else {
            self.peak = level.max(self.peak - self.peak_decay_db);
            if level < self.peak - self.release_drop_db {
                self.open = false;
                self.trough = level;
            } else if level < self.close_db {
                self.below_for += 1;
                if self.below_for > self.hold_frames {
                    self.open = false;
                    self.trough = level;
                }
            } else {
                self.below_for = 0;
            }
        }
        self.open
    }
}

/// The classes the Viterbi pass chooses among for a speaking frame: the mid-open
/// default and the four vowel shapes that differ from it.
const CLASSES: [Viseme; 5] = [Viseme::Ih, Viseme::E, Viseme::Aa, Viseme::Oh, Viseme::Ou];

/// Hz to Bark (Traunmüller 1990).
fn bark(hz: f64) -> f64 {
    26.81 * hz / (1960.0 + hz) - 0.53
}

/// Whether a frame sounds like a fricative.
fn is_fricative(f: &FrameFeatures, c: &super::params::Classify) -> bool {
    f.band_share[2] > c.fricative_high_share.0
        || f.zero_crossings_per_s > c.fricative_zero_crossings_per_s.0
}

/// The speaker's formant shift in Bark: the expected median minus the clip's median
/// over its strong voiced frames, each clamped to the allowed range.
fn speaker_shift(
    features: &[FrameFeatures],
    speaking: &[bool],
    reference: f64,
    c: &super::params::Classify,
) -> (f64, f64) {
    let max = c.max_speaker_shift_bark.0;
    if max <= 0.0 {
        return (0.0, 0.0);
    }
    let (mut b1, mut b2) = (Vec::new(), Vec::new());
    for (f, _) in features.iter().zip(speaking).filter(|(_, s)| **s) {
        if let Some((f1, f2)) = f.formants
            && reference - f.level_dbfs <= c.vowel_below_reference_db.0
            && !is_fricative(f, c)
        {
            b1.push(bark(f1));
            b2.push(bark(f2));
        }
    }
    match (percentile(&b1, 0.5), percentile(&b2, 0.5)) {
        (Some(m1), Some(m2)) => (
            (bark(c.speaker_median_hz.0) - m1).clamp(-max, max),
            (bark(c.speaker_median_hz.1) - m2).clamp(-max, max),
        ),
        _ => (0.0, 0.0),
    }
}

/// The clip's own F1 range in Bark: the `open_f1_percentiles` of the F1 of its strong
/// voiced frames (`None` when it has none, or when the open vowel does not use it).
fn f1_range(
    features: &[FrameFeatures],
    speaking: &[bool],
    reference: f64,
    c: &super::params::Classify,
) -> Option<(f64, f64)> {
    if c.open_rel_cost == 0.0 && c.open_low_cost == 0.0 {
        return None;
    }
    speaker_range(features, speaking, reference, c, |(f1, _)| f1)
}

/// The same for F2, for the front mid vowel (`None` when it does not use it).
fn f2_range(
    features: &[FrameFeatures],
    speaking: &[bool],
    reference: f64,
    c: &super::params::Classify,
) -> Option<(f64, f64)> {
    if c.front_low_cost == 0.0 {
        return None;
    }
    speaker_range(features, speaking, reference, c, |(_, f2)| f2)
}

/// The `open_f1_percentiles` in Bark of one formant (`pick`) over the clip's strong
/// voiced frames.
fn speaker_range(
    features: &[FrameFeatures],
    speaking: &[bool],
    reference: f64,
    c: &super::params::Classify,
    pick: impl Fn((f64, f64)) -> f64,
) -> Option<(f64, f64)> {
    let b: Vec<f64> = features
        .iter()
        .zip(speaking)
        .filter(|(f, s)| {
            **s && reference - f.level_dbfs <= c.vowel_below_reference_db.0 && !is_fricative(f, c)
        })
        .filter_map(|(f, _)| f.formants.map(|p| bark(pick(p))))
        .collect();
    Some((
        percentile(&b, c.open_f1_percentiles.0)?,
        percentile(&b, c.open_f1_percentiles.1)?,
    ))
}

/// The gate's open runs, refined with what an offline analysis can see: runs that never
/// rise clearly above the open level are noise (shut), onsets move earlier over a rising
/// level just under the open level, and a run's quiet tail is shut.
fn refine_runs(
    speaking: &mut [bool],
    levels: &[f64],
    open_db: f64,
    g: &super::params::Gate,
    fps: f64,
) {
    let n = speaking.len();
    let lead = (g.onset_lead_s.0 * fps).round() as usize;
    let mut runs = Vec::new();
    let mut i = 0;
    while i < n {
        if !speaking[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && speaking[i] {
            i += 1;
        }
        runs.push((start, i));
    }
    for (start, end) in runs {
        let peak = levels[start..end]
            .iter()
            .copied()
            .fold(SILENCE_DBFS, f64::max);
        if g.min_peak_above_open_db.0 > 0.0 && peak < open_db + g.min_peak_above_open_db.0 {
            speaking[start..end].iter_mut().for_each(|s| *s = false);
            continue;
        }
        if g.offset_trim_db.0 > 0.0 {
            let mut e = end;
            while e > start + 1
                && levels[e - 1] < peak - g.offset_trim_db.0
                && levels[e - 1] < open_db + g.offset_trim_db.0
            {
                e -= 1;
                speaking[e] = false;
            }
        }
        let mut s = start;
        while s > 0
            && start - s < lead
            && !speaking[s - 1]
            && levels[s - 1] > open_db - g.onset_lead_db.0
            && levels[s - 1] <= levels[s]
        {
            s -= 1;
            speaking[s] = true;
        }
    }
}

/// Each class's cost on one speaking frame (see [`super::params::Classify`]).
fn class_costs(
    f: &FrameFeatures,
    below_reference_db: f64,
    below_local_db: f64,
    shift: (f64, f64),
    open: Option<(f64, f64)>,
    front: Option<(f64, f64)>,
    c: &super::params::Classify,
) -> [f64; 5] {
    let default = c.default_cost.0;
    let Some((f1, f2)) = f.formants else {
        return [
            default,
            f64::MAX / 4.0,
            f64::MAX / 4.0,
            f64::MAX / 4.0,
            f64::MAX / 4.0,
        ];
    };
    let (b1, b2) = (bark(f1) + shift.0, bark(f2) + shift.1);
    let penalty = c.weak_cost_per_db.0
        * (below_reference_db - c.vowel_below_reference_db.0).max(0.0)
        + if is_fricative(f, c) {
            c.fricative_cost.0
        } else {
            0.0
        };
    let cost = |(p1, p2): (f64, f64)| {
        let d1 = b1 - bark(p1);
        let d2 = c.f2_weight.0 * (b2 - bark(p2));
        c.cost_per_bark.0 * (d1 * d1 + d2 * d2).sqrt() + penalty
    };
    let extra = &c.vowel_extra_cost;
    let open_extra = open.map_or(0.0, |(lo, hi)| {
        let r = if hi > lo {
            (bark(f1) - lo) / (hi - lo)
        } else {
            0.5
        };
        let bonus = if below_local_db <= c.open_below_local_db.0 {
            c.open_rel_cost * (r - c.open_rel_f1).max(0.0)
        } else {
            0.0
        };
        c.open_low_cost * (c.open_low_f1 - r).max(0.0) - bonus
    }) + c.open_local_cost_per_db.0
        * (below_local_db - c.open_below_local_db.0).max(0.0);
    let front_extra = front.map_or(0.0, |(lo, hi)| {
        let r = if hi > lo {
            (bark(f2) - lo) / (hi - lo)
        } else {
            0.5
        };
        c.front_low_cost * (c.front_low_f2 - r).max(0.0)
    }) + c.front_local_cost_per_db.0
        * (below_local_db - c.open_below_local_db.0).max(0.0);
    [
        default,
        cost(c.e_hz) + extra.E + front_extra,
        cost(c.aa_hz) + extra.aa + open_extra,
        cost(c.oh_hz) + extra.oh,
        cost(c.ou_hz) + extra.ou,
    ]
}

/// The F2 (Hz) of the nearest frame with formants to `i`, looking `dir` (±1) at most
/// `reach` frames, among speaking frames.
fn f2_near(
    features: &[FrameFeatures],
    speaking: &[bool],
    i: usize,
    dir: i64,
    reach: usize,
) -> Option<f64> {
    (0..=reach as i64)
        .map(|k| i as i64 + dir * k)
        .take_while(|&j| j >= 0 && (j as usize) < features.len() && speaking[j as usize])
        .find_map(|j| features[j as usize].formants.map(|(_, f2)| f2))
}

/// How far F2 falls over `reach` frames toward frame `edge` from the side `dir`
/// points to (the frame `edge + dir · reach` and beyond is farther away), in Hz.
fn f2_fall(
    features: &[FrameFeatures],
    speaking: &[bool],
    edge: usize,
    dir: i64,
    reach: usize,
) -> Option<f64> {
    let near = f2_near(features, speaking, edge, dir, reach / 2)?;
    let far_i = edge as i64 + dir * reach as i64;
    if far_i < 0 || far_i as usize >= features.len() {
        return None;
    }
    let far = f2_near(features, speaking, far_i as usize, -dir, reach / 2)?;
    Some(far - near)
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

/// The clip's reference level: the gate's `reference_percentile` of its audible
/// frames' `levels` (`None` when none is audible).
fn reference_level(levels: &[f64], g: &super::params::Gate) -> Option<f64> {
    let audible: Vec<f64> = levels
        .iter()
        .copied()
        .filter(|&l| l > SILENCE_DBFS && l > g.floor_dbfs)
        .collect();
    percentile(&audible, g.reference_percentile.0)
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

/// Every frame's level.
fn levels_of(features: &[FrameFeatures]) -> Vec<f64> {
    features.iter().map(|f| f.level_dbfs).collect()
}

/// The noise floor over every frame's `levels` (digital silence is no noise); one
/// too close to the reference is no floor but the speech itself (a clip without
/// pauses), and [`SILENCE_DBFS`] is returned.
fn noise_floor(levels: &[f64], g: &super::params::Gate, reference: f64) -> f64 {
    percentile(levels, g.noise_percentile.0)
        .filter(|&l| l < reference - g.noise_within_db.0)
        .unwrap_or(SILENCE_DBFS)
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
    let mut gate = Gate {
        open_db,
        close_db: (reference - g.close_below_reference_db.0).max(open_db - hysteresis),
        floor_dbfs: g.floor_dbfs,
        hold_frames: frames_of(g.hold_s.0),
        release_drop_db: g.release_drop_db.0,
        peak_decay_db: g.peak_decay_db_per_s.0 / fps,
        reopen_rise_db: g.reopen_rise_db.0,
        open: false,
        below_for: 0,
        peak: SILENCE_DBFS,
        trough: SILENCE_DBFS,
    };
    let gate_level = gate.open_db;
    let range = params.opening.range_db.0;
    let mut speaking: Vec<bool> = features.iter().map(|f| gate.step(f.level_dbfs)).collect();
    refine_runs(&mut speaking, &all_levels, gate_level, g, fps);
    let openings: Vec<f64> = features
        .iter()
        .zip(&speaking)
        .map(|(f, &s)| {
            if s {
                ((f.level_dbfs - gate_level) / range).clamp(0.0, 1.0)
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
    let mut i = 0;
    while i < n {
        if speaking[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && !speaking[i] {
            i += 1;
        }
        if start > 0 && i < n && i - start <= gap_fill {
            decided[start..i]
                .iter_mut()
                .for_each(|d| *d = Some(Viseme::DD));
        }
    }

    // What each frame was before the closure detector (a closure trimmed away
    // returns to it).
    let before_closures = decided.clone();
    // Lip closures: dips (or gaps) with F2 falling into them.
    let cl = &params.closures;
    let context = frames_of(cl.context_s.0).max(1);
    let max_len = frames_of(cl.max_s.0).max(1);
    let levels: Vec<f64> = features
        .iter()
        .zip(&speaking)
        .map(|(f, &s)| if s { f.level_dbfs } else { SILENCE_DBFS })
        .collect();
    // The closures' own view of speech: the gate's open frames, less those under the
    // closures' gap level (a stop's silence the gate, set low for weak sounds, spans).
    let gap_db = speech_level(cl.gap_above_noise_share.0);
    let sounding: Vec<bool> = levels.iter().map(|&l| l >= gap_db).collect();
    let closure_levels: Vec<f64> = levels
        .iter()
        .zip(&sounding)
        .map(|(&l, &s)| if s { l } else { SILENCE_DBFS })
        .collect();
    let in_dip: Vec<bool> = (0..n)
        .map(|i| {
            let (lo, hi) = (i.saturating_sub(context), (i + context + 1).min(n));
            let peak = closure_levels[lo..hi]
                .iter()
                .copied()
                .fold(SILENCE_DBFS, f64::max);
            closure_levels[i] < peak - cl.dip_db.0
        })
        .collect();
    let mut i = 0;
    while i < n {
        if !in_dip[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && in_dip[i] {
            i += 1;
        }
        let end = i;
        let left = start > 0 && sounding[start - 1];
        let right = end < n && sounding[end];
        let len = end - start;
        let (from, to) = if left && right {
            if len > max_len {
                continue;
            }
            (start, end)
        } else if left || right {
            // The start or end of speech: a short closure just outside it.
            let edge = frames_of(cl.edge_s.0);
            if edge == 0 || sounding[start..end].iter().any(|&s| s) {
                continue;
            }
            if right {
                (end.saturating_sub(edge).max(start), end)
            } else {
                (start, (start + edge).min(end))
            }
        } else {
            continue;
        };
        let falls: Vec<f64> = [
            left.then(|| f2_fall(&features, &speaking, start - 1, -1, context))
                .flatten(),
            right
                .then(|| f2_fall(&features, &speaking, end, 1, context))
                .flatten(),
        ]
        .into_iter()
        .flatten()
        .collect();
        // A dip the gate stayed open through needs F2 to fall into it; a gap (or the
        // edge of speech) needs gap_f2_fall_hz.
        let needed = if sounding[start..end].iter().all(|&s| s) {
            cl.f2_fall_hz
        } else {
            cl.gap_f2_fall_hz
        };
        // A stretch that hisses is a fricative the gate or the dip took in, not the
        // silence of closed lips.
        let hissing = features[start..end]
            .iter()
            .filter(|f| {
                f.level_dbfs > noise + cl.hiss_above_noise_db.0 && is_fricative(f, &params.classify)
            })
            .count();
        if hissing as f64 > cl.max_hissing_share.0 * len as f64 {
            continue;
        }
        if !falls.is_empty() && falls.iter().sum::<f64>() / falls.len() as f64 >= needed {
            decided[from..to]
                .iter_mut()
                .for_each(|d| *d = Some(Viseme::PP));
        }
    }

    // Voiced lip closures: runs of nasal murmur with a low second resonance.
    let murmur = |i: usize| {
        speaking[i]
            && features[i]
                .formants
                .is_some_and(|(f1, f2)| f1 < cl.murmur_max_f1_hz.0 && f2 < cl.murmur_max_f2_hz.0)
            && reference - features[i].level_dbfs > cl.murmur_below_reference_db.0
            && !is_fricative(&features[i], &params.classify)
    };
    let murmur_min = frames_of(cl.murmur_min_s.0).max(1);
    let mut i = 0;
    while i < n {
        if !murmur(i) {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && murmur(i) {
            i += 1;
        }
        if i - start >= murmur_min {
            decided[start..i]
                .iter_mut()
                .for_each(|d| *d = Some(Viseme::PP));
        }
    }
    // A lip closure found spans the stop gap next to it (an m running into a p or b, a
    // b's voice bar before its silence), up to the longest closure.
    let extendable = |d: Option<Viseme>| d == Some(Viseme::DD);
    let mut i = 0;
    while i < n {
        if decided[i] != Some(Viseme::PP) {
            i += 1;
            continue;
        }
        let mut start = i;
        while i < n && decided[i] == Some(Viseme::PP) {
            i += 1;
        }
        let mut end = i;
        while start > 0 && end - start < max_len && extendable(decided[start - 1]) {
            start -= 1;
            decided[start] = Some(Viseme::PP);
        }
        while end < n && end - start < max_len && extendable(decided[end]) {
            decided[end] = Some(Viseme::PP);
            end += 1;
        }
        i = end;
    }

    // A closure is shown for at most show_max_s, at its middle: the evidence says that
    // the lips close somewhere in it, not that they stay shut throughout.
    let show_max = frames_of(cl.show_max_s.0).max(1);
    let mut i = 0;
    while i < n {
        if decided[i] != Some(Viseme::PP) {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && decided[i] == Some(Viseme::PP) {
            i += 1;
        }
        if i - start > show_max {
            let keep = start + (i - start - show_max) / 2;
            for k in (start..keep).chain(keep + show_max..i) {
                decided[k] = before_closures[k];
            }
        }
    }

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
    let mut i = 0;
    while i < n {
        if decided[i].is_some() {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && decided[i].is_none() {
            i += 1;
        }
        let costs: Vec<f64> = (start..i)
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
