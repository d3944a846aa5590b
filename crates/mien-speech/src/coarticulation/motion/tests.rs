//! The articulatory guarantees on crafted tracks.

use mien_core::{Channel, Frame, Viseme, lip_aperture};

use crate::coarticulation::{
    CoarticulationParams, SPEECH_CHANNELS, SpeechMotion, lower_lip_at_teeth,
};
use crate::{VisemeCue, VisemeTrack};

const FPS: f64 = 60.0;

/// A track from `(viseme, duration in seconds)` pairs, back to back from 0.
fn track(parts: &[(&str, f64)]) -> VisemeTrack {
    let mut t = 0.0;
    let cues = parts
        .iter()
        .map(|&(name, d)| {
            let cue = VisemeCue {
                start_s: t,
                end_s: t + d,
                viseme: name.parse().expect("a viseme name"),
            };
            t += d;
            cue
        })
        .collect();
    VisemeTrack::from_contiguous(cues)
}

/// Every frame at 60 fps: `(t, frame)`.
fn frames(motion: &SpeechMotion) -> Vec<(f64, Frame)> {
    let n = (motion.duration_s() * FPS + 1e-9).floor() as usize;
    (0..=n)
        .map(|i| {
            let t = i as f64 / FPS;
            let mut f = Frame::NEUTRAL;
            motion.sample(t, &mut f);
            (t, f)
        })
        .collect()
}

/// The frames inside a cue, or, when none falls inside, those of the widened hold.
fn frames_of<'a>(
    all: &'a [(f64, Frame)],
    cue: &VisemeCue,
    min_hold_s: f64,
) -> Vec<&'a (f64, Frame)> {
    let inside: Vec<_> = all
        .iter()
        .filter(|(t, _)| *t >= cue.start_s && *t <= cue.end_s)
        .collect();
    if !inside.is_empty() {
        return inside;
    }
    let mid = (cue.start_s + cue.end_s) / 2.0;
    all.iter()
        .filter(|(t, _)| (t - mid).abs() <= min_hold_s / 2.0)
        .collect()
}

/// Checks every guarantee on one track; returns the frames for further checks.
fn check_guarantees(track: &VisemeTrack) -> Vec<(f64, Frame)> {
    let p = CoarticulationParams::builtin();
    let motion = SpeechMotion::new(track, &p);
    let all = frames(&motion);
    for cue in track.cues() {
        if cue.viseme == Viseme::PP {
            let fs = frames_of(&all, cue, p.closure.min_hold_s);
            assert!(!fs.is_empty(), "a frame near {cue:?}");
            assert!(
                fs.iter().any(|(_, f)| lip_aperture(f) == 0.0),
                "lips never meet in {cue:?}: {:?}",
                fs.iter().map(|(_, f)| lip_aperture(f)).collect::<Vec<_>>()
            );
        }
        if cue.viseme == Viseme::FF {
            let fs = frames_of(&all, cue, p.labiodental.min_hold_s);
            assert!(
                fs.iter()
                    .any(|(_, f)| lower_lip_at_teeth(f, &p.labiodental)),
                "no f/v contact in {cue:?}"
            );
        }
    }
    for (_, f) in &all {
        for c in SPEECH_CHANNELS {
            assert!((-100.0..=100.0).contains(&f[c]), "{c} = {}", f[c]);
        }
        let sum: f64 = f.visemes.iter().sum();
        assert!((sum - 1.0).abs() < 1e-9, "viseme weights sum to {sum}");
    }
    check_no_flicker(&all);
    all
}

/// No channel reverses direction twice within 50 ms (an excursion of 2 points counts).
fn check_no_flicker(all: &[(f64, Frame)]) {
    let series: Vec<(String, Vec<f64>)> = SPEECH_CHANNELS
        .iter()
        .map(|&c| (c.name().to_owned(), all.iter().map(|(_, f)| f[c]).collect()))
        .chain([(
            "LipAperture".to_owned(),
            all.iter().map(|(_, f)| lip_aperture(f)).collect(),
        )])
        .collect();
    for (name, values) in series {
        let reversals = reversals(&values, 2.0);
        for pair in reversals.windows(2) {
            let gap_s = (pair[1] - pair[0]) as f64 / FPS;
            assert!(
                gap_s >= 0.05 - 1e-9,
                "{name} flickers: reversals at frames {} and {}",
                pair[0],
                pair[1]
            );
        }
    }
}

/// The frames where a series turns around after moving at least `threshold`.
fn reversals(values: &[f64], threshold: f64) -> Vec<usize> {
    let mut out = Vec::new();
    let (mut extreme, mut extreme_at, mut rising): (f64, usize, Option<bool>) =
        (values[0], 0, None);
    for (i, &v) in values.iter().enumerate() {
        match rising {
            None => {
                if (v - extreme).abs() >= threshold {
                    rising = Some(v > extreme);
                    extreme = v;
                    extreme_at = i;
                }
            }
            Some(up) => {
                if (up && v > extreme) || (!up && v < extreme) {
                    extreme = v;
                    extreme_at = i;
                } else if (v - extreme).abs() >= threshold {
                    out.push(extreme_at);
                    rising = Some(!up);
                    extreme = v;
                    extreme_at = i;
                }
            }
        }
    }
    out
}

#[test]
fn mama_closes_twice_and_opens_between() {
    let t = track(&[
        ("sil", 0.2),
        ("PP", 0.07),
        ("aa", 0.15),
        ("PP", 0.07),
        ("aa", 0.2),
        ("sil", 0.4),
    ]);
    let all = check_guarantees(&t);
    let open = all
        .iter()
        .filter(|(t, _)| (0.3..0.4).contains(t))
        .map(|(_, f)| lip_aperture(f))
        .fold(0.0, f64::max);
    assert!(open > 15.0, "the first vowel opens the mouth: {open}");
}

#[test]
fn bob_closes_at_both_ends() {
    check_guarantees(&track(&[
        ("sil", 0.15),
        ("PP", 0.06),
        ("oh", 0.18),
        ("PP", 0.08),
        ("sil", 0.3),
    ]));
}

#[test]
fn five_brings_the_lip_to_the_teeth() {
    check_guarantees(&track(&[
        ("sil", 0.2),
        ("FF", 0.09),
        ("aa", 0.12),
        ("ih", 0.08),
        ("FF", 0.06),
        ("sil", 0.3),
    ]));
}

#[test]
fn a_20_ms_closure_before_an_open_vowel_still_closes() {
    for offset in [0.0, 0.004, 0.008, 0.012, 0.016] {
        check_guarantees(&track(&[
            ("sil", 0.2 + offset),
            ("aa", 0.2),
            ("PP", 0.02),
            ("aa", 0.25),
            ("sil", 0.3),
        ]));
    }
    // Even a closure shorter than a frame interval.
    check_guarantees(&track(&[
        ("sil", 0.205),
        ("aa", 0.2),
        ("PP", 0.008),
        ("aa", 0.25),
        ("sil", 0.3),
    ]));
}

#[test]
fn who_rounds_ahead_of_the_vowel() {
    let t = track(&[("sil", 0.3), ("kk", 0.08), ("ou", 0.25), ("sil", 0.4)]);
    let p = CoarticulationParams::builtin();
    let motion = SpeechMotion::new(&t, &p);
    let target = p.target(Viseme::Ou, Channel::PushPullTopLip);
    let at = |time: f64| {
        let mut f = Frame::NEUTRAL;
        motion.sample(time, &mut f);
        f[Channel::PushPullTopLip]
    };
    let vowel_start = 0.38;
    assert!(
        at(vowel_start - 0.06) > 0.3 * target,
        "rounding under way 60 ms early: {}",
        at(vowel_start - 0.06)
    );
    assert!(at(vowel_start - 0.06) > at(vowel_start - 0.15));
    assert!(at(vowel_start + 0.1) > 0.8 * target);
    check_guarantees(&t);
}

#[test]
fn fast_speech_does_not_flicker() {
    let mut parts = vec![("sil", 0.2)];
    for _ in 0..12 {
        parts.extend([
            ("aa", 0.035),
            ("ih", 0.035),
            ("DD", 0.03),
            ("E", 0.035),
            ("PP", 0.03),
            ("oh", 0.04),
        ]);
    }
    parts.push(("sil", 0.3));
    check_guarantees(&track(&parts));
}

#[test]
fn the_mouth_rests_after_speech_and_in_long_silences() {
    let t = track(&[
        ("sil", 0.5),
        ("aa", 0.2),
        ("E", 0.1),
        ("sil", 0.8),
        ("oh", 0.2),
        ("sil", 0.5),
    ]);
    let all = check_guarantees(&t);
    let rest = |from: f64, to: f64| {
        for (time, f) in all.iter().filter(|(time, _)| (from..=to).contains(time)) {
            for c in SPEECH_CHANNELS {
                assert_eq!(f[c], 0.0, "{c} at {time}");
            }
            assert_eq!(f.viseme(Viseme::Sil), 1.0, "at {time}");
        }
    };
    rest(0.0, 0.35);
    // Speech stops at 0.8 s: at rest 0.15 s later, through the long silence.
    rest(0.95, 1.38);
    rest(2.0 + 0.15, 2.3);
    // Outside the clip too.
    let motion = SpeechMotion::new(&t, &CoarticulationParams::builtin());
    let mut f = Frame::NEUTRAL;
    motion.sample(10.0, &mut f);
    assert_eq!(f.channels, Frame::NEUTRAL.channels);
}

#[test]
fn sampling_is_deterministic_in_any_order() {
    let t = track(&[
        ("sil", 0.1),
        ("PP", 0.05),
        ("aa", 0.1),
        ("FF", 0.06),
        ("ou", 0.2),
        ("sil", 0.2),
    ]);
    let motion = SpeechMotion::new(&t, &CoarticulationParams::builtin());
    let forward = frames(&motion);
    for (time, expected) in forward.iter().rev() {
        let mut f = Frame::NEUTRAL;
        motion.sample(*time, &mut f);
        assert_eq!(
            f.channels.map(f64::to_bits),
            expected.channels.map(f64::to_bits)
        );
        assert_eq!(
            f.visemes.map(f64::to_bits),
            expected.visemes.map(f64::to_bits)
        );
    }
}

#[test]
fn the_closure_viseme_wins_the_weights_during_the_hold() {
    let t = track(&[("sil", 0.2), ("PP", 0.08), ("aa", 0.2)]);
    let motion = SpeechMotion::new(&t, &CoarticulationParams::builtin());
    let mut f = Frame::NEUTRAL;
    let contacts = motion.sample(0.24, &mut f);
    assert_eq!(contacts.closure, 1.0);
    assert_eq!(f.viseme(Viseme::PP), 1.0);
    motion.sample(0.37, &mut f);
    assert!(f.viseme(Viseme::Aa) > 0.9);
}
