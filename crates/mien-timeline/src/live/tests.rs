use std::path::{Path, PathBuf};

use mien_core::{BlendError, BlendMode, MixError, MixRules, Region, RegionSet, RuleSet};

use super::*;
use crate::voice_build::AnalysisFile;

fn live(blend: BlendMode) -> Timeline {
    let mut timeline = Timeline::live(RuleSet::arya2009(), MixRules::builtin(), blend, 60.0);
    timeline.characters.push(Character::new("Mia"));
    timeline.add_track(0, "mood").unwrap();
    timeline
}

fn values_at(timeline: &Timeline, t: f64) -> Vec<f64> {
    let curve = &timeline.characters[0].tracks[0].curve;
    let mut out = vec![0.0; curve.width()];
    curve.sample(t, &mut 0, &mut out);
    out
}

fn joy_point(rules: &RuleSet) -> Vec<f64> {
    let joy = rules.emotions().iter().find(|e| e.name == "joy").unwrap();
    vec![joy.point.arousal, joy.point.valence, joy.point.agency]
}

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices")
}

#[test]
fn set_emotion_moves_from_the_current_value_to_the_target() {
    let mut timeline = live(BlendMode::Eu);
    let joy = joy_point(&timeline.rules);
    let change = EmotionChange {
        ease: Ease::Linear,
        ..EmotionChange::new(EmotionTarget::mix([("joy", 100.0)]), 0.5)
    };
    timeline.set_emotion(0, 1.0, &change).unwrap();
    assert_eq!(
        values_at(&timeline, 0.5),
        vec![0.0; 3],
        "the past keeps its value"
    );
    assert_eq!(values_at(&timeline, 1.0), vec![0.0; 3]);
    assert_eq!(values_at(&timeline, 1.5), joy);
    assert_eq!(values_at(&timeline, 9.0), joy);
    let halfway = values_at(&timeline, 1.25);
    for (h, j) in halfway.iter().zip(&joy) {
        assert!((h - j / 2.0).abs() < 1e-9, "{halfway:?}");
    }

    // A new target half way: the track goes on from where it is, not from the old target.
    let before = values_at(&timeline, 1.25);
    let surprise = EmotionTarget::mix([("surprise", 100.0)]);
    timeline
        .set_emotion(0, 1.25, &EmotionChange::new(surprise.clone(), 0.2))
        .unwrap();
    let after = values_at(&timeline, 1.25);
    assert_eq!(before, after);
    let target = surprise.values(&timeline.rules, BlendMode::Eu).unwrap();
    assert_eq!(values_at(&timeline, 1.45), target);
    assert_eq!(timeline.characters[0].tracks[0].curve.end_s(), Some(1.45));
}

#[test]
fn a_transition_of_zero_switches_just_after_now() {
    let mut timeline = live(BlendMode::Eu);
    let change = EmotionChange::new(
        EmotionTarget::Point(EmotionPoint::new(10.0, 20.0, 30.0)),
        0.0,
    );
    timeline.set_emotion(0, 2.0, &change).unwrap();
    assert_eq!(values_at(&timeline, 2.0), vec![0.0; 3]);
    assert_eq!(values_at(&timeline, 2.0 + 1e-9), vec![10.0, 20.0, 30.0]);
}

#[test]
fn the_average_blend_keys_percentages() {
    let mut timeline = live(BlendMode::Average);
    let n = timeline.rules.emotions().len();
    assert_eq!(timeline.characters[0].tracks[0].curve.width(), n);
    let change = EmotionChange::new(EmotionTarget::mix([("joy", 80.0), ("surprise", 20.0)]), 0.1);
    timeline.set_emotion(0, 0.0, &change).unwrap();
    let values = values_at(&timeline, 1.0);
    let names: Vec<&str> = timeline
        .rules
        .emotions()
        .iter()
        .map(|e| e.name.as_str())
        .collect();
    for (name, v) in names.iter().zip(&values) {
        let expected = match *name {
            "joy" => 80.0,
            "surprise" => 20.0,
            _ => 0.0,
        };
        assert_eq!(*v, expected, "{name}");
    }
    let point = EmotionChange::new(EmotionTarget::Point(EmotionPoint::NEUTRAL), 0.1);
    assert_eq!(
        timeline.set_emotion(0, 0.0, &point),
        Err(LiveError::Blend(BlendError::AverageOfPoint))
    );
}

/// Whether an error is the one a case expects.
type Expected = fn(&LiveError) -> bool;

#[test]
fn bad_changes_are_refused_and_change_nothing() {
    let mut timeline = live(BlendMode::Eu);
    let untouched = timeline.clone();
    let joy = EmotionTarget::mix([("joy", 50.0)]);
    let cases: Vec<(f64, EmotionChange, Expected)> = vec![
        (f64::NAN, EmotionChange::new(joy.clone(), 0.5), |e| {
            matches!(e, LiveError::Time(_))
        }),
        (-1.0, EmotionChange::new(joy.clone(), 0.5), |e| {
            matches!(e, LiveError::Time(_))
        }),
        (1.0, EmotionChange::new(joy.clone(), -0.5), |e| {
            matches!(e, LiveError::Transition(_))
        }),
        (1.0, EmotionChange::new(joy.clone(), f64::INFINITY), |e| {
            matches!(e, LiveError::Transition(_))
        }),
        (
            1.0,
            EmotionChange::new(EmotionTarget::mix([("glee", 50.0)]), 0.5),
            |e| matches!(e, LiveError::Mix(MixError::UnknownEmotion { .. })),
        ),
        (
            1.0,
            EmotionChange::new(EmotionTarget::mix([("joy", -5.0)]), 0.5),
            |e| matches!(e, LiveError::Mix(MixError::Negative { .. })),
        ),
        (
            1.0,
            EmotionChange::new(EmotionTarget::mix([("joy", 5.0), ("joy", 6.0)]), 0.5),
            |e| matches!(e, LiveError::Mix(MixError::Duplicate(_))),
        ),
        (
            1.0,
            EmotionChange::new(EmotionTarget::Mix(Vec::new()), 0.5),
            |e| matches!(e, LiveError::Mix(MixError::Empty)),
        ),
        (
            1.0,
            EmotionChange::new(
                EmotionTarget::Point(EmotionPoint::new(f64::NAN, 0.0, 0.0)),
                0.5,
            ),
            |e| matches!(e, LiveError::NotFinite),
        ),
        (
            1.0,
            EmotionChange {
                track: 3,
                ..EmotionChange::new(joy.clone(), 0.5)
            },
            |e| {
                matches!(
                    e,
                    LiveError::NoTrack {
                        index: 3,
                        count: 1,
                        ..
                    }
                )
            },
        ),
    ];
    for (now, change, expected) in cases {
        let error = timeline.set_emotion(0, now, &change).unwrap_err();
        assert!(expected(&error), "{change:?} at {now}: {error}");
        assert_eq!(timeline, untouched);
    }
    assert!(matches!(
        timeline.set_emotion(4, 0.0, &EmotionChange::new(joy, 0.5)),
        Err(LiveError::NoCharacter { index: 4, count: 1 })
    ));
    let mut wide = Curve::new(2);
    wide.push(0.0, Ease::Linear, &[0.0, 0.0]);
    timeline.characters[0].tracks[0].curve = wide;
    assert!(matches!(
        timeline.set_emotion(
            0,
            0.0,
            &EmotionChange::new(EmotionTarget::mix([("joy", 5.0)]), 0.5)
        ),
        Err(LiveError::Width {
            width: 2,
            needed: 3,
            ..
        })
    ));
}

fn gain_at(character: &Character, envelope: usize, t: f64) -> f64 {
    let mut out = [0.0];
    character.envelopes[envelope]
        .curve
        .sample(t, &mut 0, &mut out);
    out[0]
}

#[test]
fn set_dampening_adds_an_envelope_then_moves_it() {
    let mut character = Character::new("Mia");
    let mouth = DampeningChange {
        layer: Layer::Speech,
        regions: RegionSet::MOUTH,
        gain: 0.2,
        transition_s: 0.5,
    };
    character.set_dampening(1.0, &mouth).unwrap();
    assert_eq!(character.envelopes.len(), 1);
    assert_eq!(
        gain_at(&character, 0, 0.0),
        1.0,
        "no dampening before the change"
    );
    assert_eq!(gain_at(&character, 0, 1.0), 1.0);
    assert!((gain_at(&character, 0, 1.25) - 0.6).abs() < 1e-12);
    assert_eq!(gain_at(&character, 0, 1.5), 0.2);

    // The same layer and regions: the same envelope moves on from where it is.
    let back = DampeningChange {
        gain: 1.0,
        transition_s: 0.0,
        ..mouth
    };
    character.set_dampening(1.25, &back).unwrap();
    assert_eq!(character.envelopes.len(), 1);
    assert!((gain_at(&character, 0, 1.25) - 0.6).abs() < 1e-12);
    assert_eq!(gain_at(&character, 0, 1.3), 1.0);

    // Another layer: a second envelope.
    let jaw = DampeningChange {
        layer: Layer::Expression,
        regions: RegionSet::of(&[Region::Jaw]),
        ..mouth
    };
    character.set_dampening(0.0, &jaw).unwrap();
    assert_eq!(character.envelopes.len(), 2);

    let untouched = character.clone();
    for bad in [
        DampeningChange { gain: 1.5, ..mouth },
        DampeningChange {
            gain: f64::NAN,
            ..mouth
        },
        DampeningChange {
            regions: RegionSet::EMPTY,
            ..mouth
        },
        DampeningChange {
            transition_s: -1.0,
            ..mouth
        },
    ] {
        assert!(character.set_dampening(1.0, &bad).is_err(), "{bad:?}");
        assert_eq!(character, untouched);
    }
}

fn greeting() -> Voice {
    let dir = assets();
    Voice::from_files(
        &dir.join("en_greeting.wav"),
        Some(&dir.join("en_greeting.TextGrid")),
        &VoiceOptions::default(),
    )
    .unwrap()
    .voice
}

#[test]
fn a_live_voice_is_the_voice_a_timeline_file_builds() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../timelines/greeting.ron");
    let loaded = Timeline::load(&path).unwrap();
    let from_file = &loaded.timeline.characters[0].voices[0];
    let mut live = greeting();
    assert_eq!(live.start_s, 0.0);
    live.start_s = from_file.start_s;
    assert_eq!(live.motion, from_file.motion);
    assert_eq!(live.duration_s, from_file.duration_s);
    assert_eq!(live.gain, from_file.gain);
}

#[test]
fn starting_a_voice_cuts_the_line_playing_and_drops_later_ones() {
    let mut character = Character::new("Mia");
    let voice = greeting();
    let length = voice.duration_s;
    assert!(length > 1.0);
    character.start_voice(0.0, voice.clone()).unwrap();
    character.start_voice(10.0, voice.clone()).unwrap();
    assert_eq!(character.voices.len(), 2);
    character.start_voice(0.5, voice.clone()).unwrap();
    let starts: Vec<f64> = character.voices.iter().map(|v| v.start_s).collect();
    assert_eq!(starts, vec![0.0, 0.5], "the line at 10 s was dropped");
    assert_eq!(character.voices[0].duration_s, 0.5, "the first line is cut");
    assert_eq!(character.voices[1].duration_s, length);

    let untouched = character.clone();
    let loud = Voice {
        gain: 2.0,
        ..voice.clone()
    };
    assert_eq!(character.start_voice(1.0, loud), Err(LiveError::Gain(2.0)));
    assert!(matches!(
        character.start_voice(f64::NAN, voice),
        Err(LiveError::Time(_))
    ));
    assert_eq!(character, untouched);
}

fn files<'a>(audio: &'a [u8], cues: &'a [u8]) -> VoiceFiles<'a> {
    VoiceFiles {
        audio_path: Path::new("line.wav"),
        audio,
        cues: Some(CueFile {
            path: Path::new("line.TextGrid"),
            bytes: cues,
        }),
        analysis: None,
    }
}

#[test]
fn voice_files_that_cannot_be_used_say_why() {
    let dir = assets();
    let audio = std::fs::read(dir.join("en_greeting.wav")).unwrap();
    let cues = std::fs::read(dir.join("en_greeting.TextGrid")).unwrap();
    let missing = Voice::from_files(
        &dir.join("no_such.wav"),
        Some(&dir.join("en_greeting.TextGrid")),
        &VoiceOptions::default(),
    );
    assert!(matches!(
        missing,
        Err(VoiceError::Read {
            what: "audio file",
            ..
        })
    ));
    let options = VoiceOptions::default();
    assert!(matches!(
        Voice::from_bytes(&files(b"not audio", &cues), &options),
        Err(VoiceError::Audio { .. })
    ));
    assert!(matches!(
        Voice::from_bytes(
            &files(&audio, b"File type = \"ooTextFile\"\nnonsense"),
            &options
        ),
        Err(VoiceError::Cues { .. })
    ));
    let loud = VoiceOptions {
        gain: 1.5,
        ..VoiceOptions::default()
    };
    assert!(matches!(
        Voice::from_bytes(&files(&audio, &cues), &loud),
        Err(VoiceError::Gain(_))
    ));
    let built = Voice::from_bytes(&files(&audio, &cues), &options).unwrap();
    assert_eq!(
        built.voice.cues.as_deref(),
        Some(Path::new("line.TextGrid"))
    );
    // A recording alone: the audio-only analyser times it, and the mouth moves.
    let alone = Voice::from_bytes(
        &VoiceFiles {
            audio_path: Path::new("line.wav"),
            audio: &audio,
            cues: None,
            analysis: None,
        },
        &options,
    )
    .unwrap();
    assert_eq!(alone.voice.cues, None);
    let opens = |voice: &Voice| {
        let mut frame = mien_core::Frame::NEUTRAL;
        (0..200).any(|i| {
            voice.motion.sample(i as f64 * 0.01, &mut frame);
            frame[mien_core::Channel::OpenCloseJaw] < -5.0
        })
    };
    assert!(
        opens(&alone.voice),
        "the jaw opens while the line is spoken"
    );

    // With its own analysis parameters: a gate that nothing this quiet opens.
    let shut = mien_speech::AUDIO_FALLBACK_RON.replace("floor_dbfs: -90.0", "floor_dbfs: -1.0");
    assert_ne!(shut, mien_speech::AUDIO_FALLBACK_RON);
    let with = |bytes: &[u8], cues: Option<CueFile<'_>>| {
        Voice::from_bytes(
            &VoiceFiles {
                audio_path: Path::new("line.wav"),
                audio: &audio,
                cues,
                analysis: Some(AnalysisFile {
                    path: Path::new("quiet-room.ron"),
                    bytes,
                }),
            },
            &options,
        )
    };
    let closed = with(shut.as_bytes(), None).unwrap();
    assert!(
        !opens(&closed.voice),
        "the edited gate keeps the mouth shut"
    );
    assert_eq!(
        closed.voice.audio_fallback.as_deref(),
        Some(Path::new("quiet-room.ron"))
    );
    // The shipped figures, from a file, give what the built-in ones give.
    let same = with(mien_speech::AUDIO_FALLBACK_RON.as_bytes(), None).unwrap();
    assert_eq!(same.voice.motion, alone.voice.motion);
    let bad = mien_speech::AUDIO_FALLBACK_RON.replacen("window_s: 0.03", "window_s: -1", 1);
    match with(bad.as_bytes(), None) {
        Err(VoiceError::AnalysisParams { source, .. }) => {
            assert!(
                source.to_string().starts_with("quiet-room.ron:"),
                "{source}"
            );
            assert!(source.line > 1, "{source}");
        }
        other => panic!("{other:?}"),
    }
    let cue_file = CueFile {
        path: Path::new("line.TextGrid"),
        bytes: &cues,
    };
    assert!(matches!(
        with(shut.as_bytes(), Some(cue_file)),
        Err(VoiceError::AnalysisWithCues { .. })
    ));
}
