//! The classes of the audio-only fallback's speaking frames: the mid-open default and
//! the vowel shapes, each frame's cost of each from its LPC formants (in Bark, shifted by
//! the speaker's own range), and what marks a fricative.

use mien_core::Viseme;

use super::features::FrameFeatures;
use super::smoothing::percentile;

/// The classes the Viterbi pass chooses among for a speaking frame: the mid-open
/// default and the four vowel shapes that differ from it.
pub(super) const CLASSES: [Viseme; 5] = [Viseme::Ih, Viseme::E, Viseme::Aa, Viseme::Oh, Viseme::Ou];

/// Hz to Bark (Traunmüller 1990).
fn bark(hz: f64) -> f64 {
    26.81 * hz / (1960.0 + hz) - 0.53
}

/// Whether a frame sounds like a fricative.
pub(super) fn is_fricative(f: &FrameFeatures, c: &super::params::Classify) -> bool {
    f.band_share[2] > c.fricative_high_share.0
        || f.zero_crossings_per_s > c.fricative_zero_crossings_per_s.0
}

/// The speaker's formant shift in Bark: the expected median minus the clip's median
/// over its strong voiced frames, each clamped to the allowed range.
pub(super) fn speaker_shift(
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
pub(super) fn f1_range(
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
pub(super) fn f2_range(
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

/// Each class's cost on one speaking frame (see [`super::params::Classify`]).
pub(super) fn class_costs(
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
