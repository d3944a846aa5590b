//! Lip closures (`PP`) in the audio-only fallback: the lips close only on evidence, a
//! quiet nasal murmur with a low second resonance (an `m`), an energy dip with the second
//! formant falling into it, or a short gap in speech or the edge of speech (a dip or gap
//! that hisses is a fricative, no closure); a closure found spans the stop gap next to it
//! and is shown for a moment at its middle.

use mien_core::Viseme;

use super::features::{FrameFeatures, SILENCE_DBFS};
use super::frames::runs_where;
use super::params::AudioFallbackParams;
use super::vowel_classes::is_fricative;

/// The clip as the closure detector sees it.
#[derive(Debug, Clone, Copy)]
pub(super) struct ClipFrames<'a> {
    /// Every frame's measurements.
    pub features: &'a [FrameFeatures],
    /// Whether the gate is open on each frame.
    pub speaking: &'a [bool],
    /// Each frame's level where the gate is open, [`SILENCE_DBFS`] where it is shut.
    pub levels: &'a [f64],
    /// The clip's reference level (dBFS).
    pub reference: f64,
    /// The clip's noise floor (dBFS).
    pub noise: f64,
    /// Frames per second.
    pub fps: f64,
}

/// Marks the lip closures of `clip` as `PP` in `decided` (`None`: still to be classed),
/// frames under `gap_db` counting as a gap in speech.
pub(super) fn mark_lip_closures(
    decided: &mut [Option<Viseme>],
    clip: ClipFrames<'_>,
    gap_db: f64,
    params: &AudioFallbackParams,
) {
    let ClipFrames {
        features,
        speaking,
        levels,
        reference,
        noise,
        fps,
    } = clip;
    let n = decided.len();
    let frames_of = |secs: f64| (secs * fps).round() as usize;
    // What each frame was before the closure detector (a closure trimmed away
    // returns to it).
    let before_closures = decided.to_vec();
    // Lip closures: dips (or gaps) with F2 falling into them.
    let cl = &params.closures;
    let context = frames_of(cl.context_s.0).max(1);
    let max_len = frames_of(cl.max_s.0).max(1);
    // The closures' own view of speech: the gate's open frames, less those under the
    // closures' gap level (a stop's silence the gate, set low for weak sounds, spans).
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
    for (start, end) in runs_where(n, |i| in_dip[i]) {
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
            if edge == 0 {
                continue;
            }
            // The closure lies in the dip's silent part, next to the speech: the dip
            // may end on the onset's first frames (a burst or a rising voice, already
            // over the gap level) or begin on the last ones.
            if right {
                let onset = (start..end).find(|&k| sounding[k]).unwrap_or(end);
                if onset == start {
                    continue;
                }
                (onset.saturating_sub(edge).max(start), onset)
            } else {
                let offset = (start..end)
                    .rev()
                    .find(|&k| sounding[k])
                    .map_or(start, |k| k + 1);
                if offset == end {
                    continue;
                }
                (offset, (offset + edge).min(end))
            }
        } else {
            continue;
        };
        let falls: Vec<f64> = [
            left.then(|| f2_fall(features, speaking, start - 1, -1, context))
                .flatten(),
            right
                .then(|| f2_fall(features, speaking, end, 1, context))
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
    for (start, end) in runs_where(n, murmur) {
        if end - start >= murmur_min {
            decided[start..end]
                .iter_mut()
                .for_each(|d| *d = Some(Viseme::PP));
        }
    }
    // A lip closure found spans the stop gap next to it (an m running into a p or b, a
    // b's voice bar before its silence), up to the longest closure.
    let extendable = |d: Option<Viseme>| d == Some(Viseme::DD);
    for (mut start, mut end) in runs_where(n, |i| decided[i] == Some(Viseme::PP)) {
        while start > 0 && end - start < max_len && extendable(decided[start - 1]) {
            start -= 1;
            decided[start] = Some(Viseme::PP);
        }
        while end < n && end - start < max_len && extendable(decided[end]) {
            decided[end] = Some(Viseme::PP);
            end += 1;
        }
    }

    // A closure is shown for at most show_max_s, at its middle: the evidence says that
    // the lips close somewhere in it, not that they stay shut throughout.
    let show_max = frames_of(cl.show_max_s.0).max(1);
    for (start, end) in runs_where(n, |i| decided[i] == Some(Viseme::PP)) {
        if end - start > show_max {
            let keep = start + (end - start - show_max) / 2;
            for k in (start..keep).chain(keep + show_max..end) {
                decided[k] = before_closures[k];
            }
        }
    }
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
