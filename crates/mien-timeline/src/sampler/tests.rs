//! The timeline's promises, checked on timelines built in code.

use std::path::PathBuf;

use mien_core::{
    BlendMode, Channel, EmotionMix, EmotionPoint, MixRules, RegionSet, RuleSet, Viseme,
};
use mien_speech::{CoarticulationParams, ImportOptions, SpeechMotion, VisemeMaps, import};

use crate::curve::Curve;
use crate::document::{Ease, Layer};
use crate::timeline::{Character, Envelope, Timeline, Track, Voice};
use crate::{SampledFrame, Sampler};

const FPS: f64 = 60.0;

fn point_of(rules: &RuleSet, mix: &str) -> EmotionPoint {
    EmotionMix::parse(mix, rules.emotions())
        .unwrap()
        .point(rules.emotions())
}

fn track(name: &str, regions: RegionSet, keys: &[(f64, EmotionPoint, Ease)]) -> Track {
    let mut curve = Curve::new(3);
    for &(t, p, e) in keys {
        curve.push(t, e, &[p.arousal, p.valence, p.agency]);
    }
    Track {
        name: name.into(),
        regions,
        curve,
    }
}

/// A voice from a Rhubarb TSV timing (no audio needed for the mouth motion).
fn voice(start_s: f64, tsv: &str, gain: f64) -> Voice {
    let imported = import(tsv.as_bytes(), &ImportOptions::for_file("line.tsv")).unwrap();
    let mapped = VisemeMaps::builtin().map(&imported);
    Voice {
        start_s,
        duration_s: mapped.track.duration_s(),
        gain,
        audio: PathBuf::from("line.wav"),
        cues: Some(PathBuf::from("line.tsv")),
        audio_fallback: None,
        motion: SpeechMotion::new(&mapped.track, &CoarticulationParams::builtin()),
    }
}

/// "mama": Rhubarb shapes A (closed, p/b/m) and D (wide open), with rests around.
const MAMA: &str = "0.00\tX\n0.20\tA\n0.28\tD\n0.45\tA\n0.53\tD\n0.75\tX\n1.10\tX\n";

fn timeline(character: Character) -> Timeline {
    let mut t = Timeline::live(RuleSet::arya2009(), MixRules::builtin(), BlendMode::Eu, FPS);
    t.duration_s = character.end_s();
    t.characters.push(character);
    t
}

fn frames(t: &Timeline) -> Vec<SampledFrame> {
    let c = &t.characters[0];
    let mut sampler = Sampler::new(t, c);
    (0..t.frame_count())
        .map(|i| {
            let mut f = SampledFrame::default();
            sampler.sample(t, c, i as f64 / t.fps, &mut f);
            f
        })
        .collect()
}

#[test]
fn a_transition_passes_through_emotion_space() {
    let rules = RuleSet::arya2009();
    let (joy, sadness) = (point_of(&rules, "joy=100"), point_of(&rules, "sadness=100"));
    let mut c = Character::new("Mia");
    c.tracks.push(track(
        "mood",
        RegionSet::ALL,
        &[(0.0, joy, Ease::Linear), (2.0, sadness, Ease::Linear)],
    ));
    let t = timeline(c);
    let mut sampler = Sampler::new(&t, &t.characters[0]);
    let mut mid = SampledFrame::default();
    sampler.sample(&t, &t.characters[0], 1.0, &mut mid);
    let mut eu = rules.new_evaluation();
    rules.evaluate(joy.lerp(sadness, 0.5), &mut eu);
    assert_eq!(
        mid.frame.channels, eu.frame.channels,
        "the midpoint is the EU face at the midpoint"
    );
    let (mut a, mut b) = (rules.new_evaluation(), rules.new_evaluation());
    rules.evaluate(joy, &mut a);
    rules.evaluate(sadness, &mut b);
    let crossfade: Vec<f64> = a
        .frame
        .channels
        .iter()
        .zip(&b.frame.channels)
        .map(|(x, y)| (x + y) / 2.0)
        .collect();
    let differs = mid
        .frame
        .channels
        .iter()
        .zip(&crossfade)
        .any(|(x, y)| (x - y).abs() > 1.0);
    assert!(
        differs,
        "the EU midpoint is not the cross-fade of the end faces"
    );
    assert_eq!(sampler.evaluations()[0].point, joy.lerp(sadness, 0.5));
}

#[test]
fn masking_shows_the_masked_emotion_only_in_its_regions() {
    let rules = RuleSet::arya2009();
    let (joy, sadness) = (point_of(&rules, "joy=80"), point_of(&rules, "sadness=90"));
    let mut c = Character::new("Ana");
    c.tracks.push(track(
        "sadness",
        RegionSet::ALL,
        &[(0.0, sadness, Ease::Linear)],
    ));
    c.tracks.push(track(
        "smile",
        RegionSet::LOWER_FACE,
        &[(0.0, joy, Ease::Linear)],
    ));
    let mut t = timeline(c);
    t.duration_s = 0.5;
    let f = frames(&t)[10];
    let (mut sad, mut happy) = (rules.new_evaluation(), rules.new_evaluation());
    rules.evaluate(sadness, &mut sad);
    rules.evaluate(joy, &mut happy);
    for channel in Channel::ALL {
        let expected = if RegionSet::LOWER_FACE.contains(channel.region()) {
            &happy
        } else {
            &sad
        };
        assert_eq!(f.frame[channel], expected.frame[channel], "{channel}");
    }
    assert!(
        f.frame[Channel::LowerRaiseMouthCornerLeft] > 0.0,
        "the polite smile"
    );
    assert!(
        f.frame[Channel::LowerRaiseEyebrowInnerLeft] < 0.0,
        "the sad brows"
    );
}

#[test]
fn a_smile_over_mama_keeps_its_corners_up_and_closes_the_lips() {
    let rules = RuleSet::arya2009();
    let mut c = Character::new("Mia");
    c.tracks.push(track(
        "joy",
        RegionSet::ALL,
        &[(0.0, point_of(&rules, "joy=100,surprise=60"), Ease::Linear)],
    ));
    c.voices.push(voice(0.0, MAMA, 1.0));
    let t = timeline(c);
    let all = frames(&t);
    let corner = all[0].frame[Channel::LowerRaiseMouthCornerLeft];
    assert!(corner > 20.0, "a smile: {corner}");
    assert!(
        all[0].frame[Channel::OpenCloseJaw] < -20.0,
        "the surprise holds the jaw open"
    );
    for f in &all {
        assert_eq!(
            f.frame[Channel::LowerRaiseMouthCornerLeft],
            corner,
            "the corners stay up at {}",
            f.time_s
        );
    }
    for (start, end) in [(0.20, 0.28), (0.45, 0.53)] {
        let closed = all
            .iter()
            .filter(|f| f.time_s >= start && f.time_s <= end)
            .any(|f| f.lip_aperture == 0.0);
        assert!(closed, "the lips meet in the m at {start}..{end}");
    }
    assert!(all.iter().any(|f| f.lip_aperture > 20.0));
}

#[test]
fn rounding_rounds_under_a_smile() {
    let rules = RuleSet::arya2009();
    let mut c = Character::new("Mia");
    c.tracks.push(track(
        "joy",
        RegionSet::ALL,
        &[(0.0, point_of(&rules, "joy=100"), Ease::Linear)],
    ));
    // Rhubarb F: "oo" (rounded).
    c.voices
        .push(voice(0.0, "0.00\tX\n0.20\tF\n0.60\tX\n0.90\tX\n", 1.0));
    let t = timeline(c);
    let all = frames(&t);
    let smile_stretch = all[0].frame[Channel::StretchMouthCornerLeft];
    assert!(smile_stretch > 20.0);
    let rounded = all.iter().find(|f| (f.time_s - 0.45).abs() < 1e-9).unwrap();
    assert!(
        rounded.frame[Channel::StretchMouthCornerLeft] < -30.0,
        "{}",
        rounded.frame[Channel::StretchMouthCornerLeft]
    );
    assert!(rounded.frame[Channel::PushPullTopLip] > 30.0);
}

#[test]
fn half_mouth_dampening_halves_the_excursion_and_still_closes() {
    let rules = RuleSet::arya2009();
    let build = |gain: f64| {
        let mut c = Character::new("Mia");
        c.tracks.push(track(
            "calm",
            RegionSet::ALL,
            &[(0.0, EmotionPoint::NEUTRAL, Ease::Linear)],
        ));
        c.voices.push(voice(0.0, MAMA, 1.0));
        let mut curve = Curve::new(1);
        curve.push(0.0, Ease::Linear, &[gain]);
        c.envelopes.push(Envelope {
            layer: Layer::Speech,
            regions: RegionSet::MOUTH,
            curve,
        });
        timeline(c)
    };
    let (full, half) = (frames(&build(1.0)), frames(&build(0.5)));
    let peak =
        |fs: &[SampledFrame], c: Channel| fs.iter().map(|f| f.frame[c].abs()).fold(0.0, f64::max);
    for channel in [Channel::OpenCloseJaw, Channel::LowerRaiseTopLip] {
        let ratio = peak(&half, channel) / peak(&full, channel);
        assert!((ratio - 0.5).abs() <= 0.025, "{channel}: {ratio}");
    }
    let aperture_ratio = half.iter().map(|f| f.lip_aperture).fold(0.0, f64::max)
        / full.iter().map(|f| f.lip_aperture).fold(0.0, f64::max);
    assert!(
        (aperture_ratio - 0.5).abs() <= 0.025,
        "LipAperture peak: {aperture_ratio}"
    );
    for fs in [&full, &half] {
        for (start, end) in [(0.20, 0.28), (0.45, 0.53)] {
            assert!(
                fs.iter()
                    .filter(|f| f.time_s >= start && f.time_s <= end)
                    .any(|f| f.lip_aperture == 0.0)
            );
        }
    }
    // Speed scales too: away from the closures (which hold the lips shut at any
    // gain), the largest frame-to-frame jaw step halves.
    let speed = |fs: &[SampledFrame]| {
        fs.windows(2)
            .zip(full.windows(2))
            .filter(|(_, reference)| reference.iter().all(|f| f.contacts.closure == 0.0))
            .map(|(w, _)| {
                (w[1].frame[Channel::OpenCloseJaw] - w[0].frame[Channel::OpenCloseJaw]).abs()
            })
            .fold(0.0, f64::max)
    };
    let r = speed(&half) / speed(&full);
    assert!((r - 0.5).abs() <= 0.025, "jaw speed ratio {r}");
    let _ = rules;
}

#[test]
fn dampening_reaches_the_expression_layers_mouth_too() {
    let rules = RuleSet::arya2009();
    let mut c = Character::new("Mia");
    c.tracks.push(track(
        "joy",
        RegionSet::ALL,
        &[(0.0, point_of(&rules, "joy=100"), Ease::Linear)],
    ));
    let mut curve = Curve::new(1);
    curve.push(0.0, Ease::Linear, &[0.25]);
    c.envelopes.push(Envelope {
        layer: Layer::Both,
        regions: RegionSet::MOUTH,
        curve,
    });
    let mut t = timeline(c);
    t.duration_s = 0.2;
    let f = frames(&t)[0];
    let mut eu = rules.new_evaluation();
    rules.evaluate(point_of(&rules, "joy=100"), &mut eu);
    assert_eq!(
        f.frame[Channel::LowerRaiseMouthCornerLeft],
        0.25 * eu.frame[Channel::LowerRaiseMouthCornerLeft]
    );
    assert_eq!(
        f.frame[Channel::LowerRaiseEyebrowInnerLeft],
        eu.frame[Channel::LowerRaiseEyebrowInnerLeft]
    );
}

#[test]
fn random_order_gives_the_sequential_frames() {
    let rules = RuleSet::arya2009();
    let mut c = Character::new("Mia");
    c.tracks.push(track(
        "mood",
        RegionSet::ALL,
        &[
            (0.0, point_of(&rules, "joy=30"), Ease::Linear),
            (0.4, point_of(&rules, "surprise=80"), Ease::Smooth),
            (0.9, point_of(&rules, "anger=60"), Ease::Cubic),
        ],
    ));
    c.voices.push(voice(0.1, MAMA, 0.8));
    let t = timeline(c);
    let sequential = frames(&t);
    let mut sampler = Sampler::new(&t, &t.characters[0]);
    let n = sequential.len();
    for k in 0..n {
        let i = (k * 37 + 11) % n;
        let mut f = SampledFrame::default();
        sampler.sample(&t, &t.characters[0], i as f64 / FPS, &mut f);
        assert_eq!(
            f.frame.channels.map(f64::to_bits),
            sequential[i].frame.channels.map(f64::to_bits)
        );
        assert_eq!(
            f.frame.visemes.map(f64::to_bits),
            sequential[i].frame.visemes.map(f64::to_bits)
        );
    }
    assert!(sequential.iter().any(|f| f.frame.viseme(Viseme::PP) == 1.0));
}

#[test]
fn contacts_reweight_the_visemes_once() {
    // No expression and the voice at full gain: the mixed face is the speech face,
    // so its viseme weights are those of the speech-only face (contacts enforced
    // once), also during the ramps into and out of each closure.
    let mut c = Character::new("Mia");
    c.voices.push(voice(0.0, MAMA, 1.0));
    let t = timeline(c);
    let motion = &t.characters[0].voices[0].motion;
    let mut ramps = 0;
    for f in frames(&t) {
        let mut speech = mien_core::Frame::NEUTRAL;
        let contacts = motion.sample(f.time_s, &mut speech);
        assert_eq!(f.contacts, contacts);
        if contacts.closure > 0.0 && contacts.closure < 1.0 {
            ramps += 1;
        }
        for v in [Viseme::PP].into_iter().chain(Viseme::ALL) {
            assert!(
                (f.frame.viseme(v) - speech.viseme(v)).abs() < 1e-12,
                "{v} at {:.3} s (closure {:.3}): {} in the timeline, {} in the speech face",
                f.time_s,
                contacts.closure,
                f.frame.viseme(v),
                speech.viseme(v)
            );
        }
        let pp = f.frame.viseme(Viseme::PP);
        assert!(
            pp >= contacts.closure - 1e-12,
            "PP takes at least the closure's share"
        );
    }
    assert!(
        ramps >= 4,
        "the clip ramps into and out of its closures: {ramps}"
    );
}

#[test]
fn a_gaze_track_moves_the_eyes_of_the_mixed_face_over_the_expression_s_lids() {
    let text = r#"(version: 1, duration_s: 20, characters: [(name: "A",
        tracks: [(keys: [(time_s: 0, mix: {"surprise": 80})])],
        gaze: (seed: 4, keys: [(time_s: 0, direct: 0)]))])"#;
    let timeline = Timeline::from_text(
        "t.ron",
        text,
        std::path::Path::new("."),
        std::path::Path::new("t.ron"),
    )
    .unwrap()
    .timeline;
    let mut plain = timeline.clone();
    plain.characters[0].gaze = None;
    let (c, p) = (&timeline.characters[0], &plain.characters[0]);
    let (mut with, mut without) = (Sampler::new(&timeline, c), Sampler::new(&plain, p));
    let (mut a, mut b) = (SampledFrame::default(), SampledFrame::default());
    let mut moved = 0;
    for i in 0..1200 {
        let t = i as f64 / 60.0;
        with.sample(&timeline, c, t, &mut a);
        without.sample(&plain, p, t, &mut b);
        assert!(!with.gaze().on_target && without.gaze().on_target);
        if a.frame.channels[Channel::YawEyeballLeft.index()] != 0.0 {
            moved += 1;
        }
        // Surprise widens the lids; looking level with no blink, they stay as wide.
        let g = with.gaze();
        if g.blink == 0.0 && g.direction.pitch_deg == 0.0 {
            let lid = Channel::CloseEyelidTopLeft.index();
            assert_eq!(a.frame.channels[lid], b.frame.channels[lid]);
        }
    }
    assert!(
        moved > 1000,
        "the eyes are off the viewer: {moved} of 1200 frames"
    );
    assert!(b.frame.channels[Channel::CloseEyelidTopLeft.index()] < 0.0);
}
