//! The engine driven by the manual clock: offline loses nothing, real time stays
//! bounded and counts what it drops, commands take effect, shutdown is prompt.

mod support;

use std::sync::Arc;

use mien_core::{BlendMode, Channel, EmotionPoint, MixRules, RegionSet, RuleSet, Viseme};
use mien_timeline::{
    AudioClock, Character, Command, DampeningChange, EmotionChange, EmotionTarget, Engine,
    EngineError, EngineFrame, EngineOptions, Layer, LiveError, ManualClock, Mode, Timeline, Voice,
    VoiceOptions,
};
use support::{GUARD, greeting, same_bits, sequential, voices, wait_until, within_guard};

fn at(i: u64) -> f64 {
    i as f64 / 60.0
}

fn corners(frame: &EngineFrame) -> f64 {
    let f = &frame.sampled.frame;
    (f[Channel::LowerRaiseMouthCornerLeft] + f[Channel::LowerRaiseMouthCornerRight]) / 2.0
}

/// A live timeline with one character whose one track is neutral.
fn live() -> Timeline {
    let mut timeline = Timeline::live(
        RuleSet::arya2009(),
        MixRules::builtin(),
        BlendMode::Eu,
        60.0,
    );
    timeline.characters.push(Character::new("Mia"));
    timeline.add_track(0, "mood").unwrap();
    timeline
}

fn real_time(capacity: usize, endless: bool) -> EngineOptions {
    EngineOptions {
        capacity,
        endless,
        ..EngineOptions::new(Mode::RealTime)
    }
}

#[test]
fn offline_with_a_slow_consumer_loses_no_frame() {
    let timeline = greeting().clone();
    let expected = sequential(&timeline, 0);
    let options = EngineOptions {
        capacity: 3,
        ..EngineOptions::new(Mode::Offline)
    };
    let engine = Engine::spawn(timeline, Arc::new(ManualClock::new()), options).unwrap();
    let frames = engine.frames().clone();
    let mut received = Vec::new();
    let mut waited_on_a_full_channel = 0;
    loop {
        // The slowest consumer: it reads only when the engine can send no more.
        wait_until("the channel is full or the engine is done", || {
            frames.is_full() || engine.is_finished()
        });
        if frames.is_full() {
            waited_on_a_full_channel += 1;
        }
        match frames.recv_timeout(GUARD) {
            Ok(frame) => received.push(frame),
            Err(_) => break,
        }
    }
    let stats = engine.join().unwrap();
    assert_eq!(received.len(), expected.len());
    for (i, (got, want)) in received.iter().zip(&expected).enumerate() {
        assert_eq!(got.index, i as u64);
        assert!(same_bits(&got.sampled, want), "frame {i} differs");
    }
    assert!(waited_on_a_full_channel > expected.len() / 2);
    assert_eq!(stats.frames_sent, expected.len() as u64);
    assert_eq!(stats.frames_dropped(), 0);
    assert_eq!(stats.last_index, Some(expected.len() as u64 - 1));
}

#[test]
fn real_time_with_a_slow_consumer_stays_bounded_and_counts_drops() {
    let timeline = greeting().clone();
    let expected = sequential(&timeline, 0);
    let clock = ManualClock::new();
    let capacity = 4;
    let engine = Engine::spawn(
        timeline,
        Arc::new(clock.clone()),
        real_time(capacity, false),
    )
    .unwrap();
    let frames = engine.frames().clone();
    // The consumer reads nothing while the clock runs 100 frames on, one at a time.
    for i in 0..=100 {
        clock.set(at(i));
        wait_until("the due frame is sent", || {
            engine.stats().last_index == Some(i)
        });
        assert!(frames.len() <= capacity);
    }
    let stats = engine.stats();
    assert_eq!(stats.frames_sent, 101);
    assert_eq!(stats.frames_replaced, 101 - capacity as u64);
    assert_eq!(stats.frames_skipped, 0);
    // A jump of 50 frames: the ones passed are never sampled.
    clock.set(at(150));
    wait_until("the frame after the jump is sent", || {
        engine.stats().last_index == Some(150)
    });
    let stats = engine.shutdown().unwrap();
    assert_eq!(stats.frames_skipped, 49);
    assert_eq!(stats.frames_replaced, 101 - capacity as u64 + 1);
    assert_eq!(stats.frames_dropped(), 97 + 1 + 49);
    // What is left: the newest frames, in order, as sampling them directly gives.
    let left: Vec<EngineFrame> = frames.iter().collect();
    let indices: Vec<u64> = left.iter().map(|f| f.index).collect();
    assert_eq!(indices, vec![98, 99, 100, 150]);
    for frame in &left {
        assert!(same_bits(&frame.sampled, &expected[frame.index as usize]));
    }
}

#[test]
fn real_time_ends_after_the_last_frame() {
    let timeline = greeting().clone();
    let last = timeline.frame_count() as u64 - 1;
    let clock = ManualClock::new();
    clock.set(1000.0);
    let engine = Engine::spawn(timeline, Arc::new(clock), real_time(2, false)).unwrap();
    let frames = engine.frames().clone();
    let stats = within_guard("join", move || engine.join().unwrap());
    assert_eq!(stats.frames_sent, 1);
    assert_eq!(stats.frames_skipped, last);
    let left: Vec<u64> = frames.iter().map(|f| f.index).collect();
    assert_eq!(left, vec![last], "the engine has let go of the channel");
}

#[test]
fn live_commands_take_effect() {
    let clock = ManualClock::new();
    let engine = Engine::spawn(live(), Arc::new(clock.clone()), real_time(64, true)).unwrap();
    let recv = || engine.frames().recv_timeout(GUARD).expect("a frame");
    let neutral = recv();
    assert_eq!(neutral.index, 0);
    assert_eq!(neutral.points(), &[EmotionPoint::NEUTRAL]);

    // Joy over 0.2 s, applied at 0 (the clock's time when the engine takes it).
    let joy = EmotionChange::new(EmotionTarget::mix([("joy", 100.0)]), 0.2);
    engine.send(Command::SetEmotion(joy)).unwrap();
    wait_until("the command is applied", || {
        engine.stats().commands_applied == 1
    });
    clock.set(0.5);
    let smiling = recv();
    assert_eq!(smiling.index, 30);
    let rules = RuleSet::arya2009();
    let joy_point = rules
        .emotions()
        .iter()
        .find(|e| e.name == "joy")
        .unwrap()
        .point;
    assert_eq!(smiling.points(), &[joy_point]);
    assert!(
        corners(&smiling) > corners(&neutral) + 10.0,
        "the mouth corners rise: {} → {}",
        corners(&neutral),
        corners(&smiling)
    );

    // No expression in the mouth: the smile leaves the corners.
    let mute = DampeningChange {
        layer: Layer::Expression,
        regions: RegionSet::MOUTH,
        gain: 0.0,
        transition_s: 0.0,
    };
    engine.send(Command::SetDampening(mute)).unwrap();
    wait_until("the command is applied", || {
        engine.stats().commands_applied == 2
    });
    clock.set(1.0);
    let muted = recv();
    assert_eq!(muted.index, 60);
    assert!(corners(&muted).abs() < 1e-9, "{}", corners(&muted));
    assert_eq!(
        muted.sampled.frame[Channel::LowerRaiseEyebrowInnerLeft],
        smiling.sampled.frame[Channel::LowerRaiseEyebrowInnerLeft],
        "the brows are not dampened"
    );

    // A voice line: the mouth speaks.
    let dir = voices();
    let voice = Voice::from_files(
        &dir.join("en_greeting.wav"),
        Some(&dir.join("en_greeting.TextGrid")),
        &VoiceOptions::default(),
    )
    .unwrap()
    .voice;
    assert_eq!(muted.sampled.frame.viseme(Viseme::Sil), 1.0);
    engine.send(Command::StartVoice(Box::new(voice))).unwrap();
    wait_until("the command is applied", || {
        engine.stats().commands_applied == 3
    });
    let mut spoke = false;
    for i in 61..=150 {
        clock.set(at(i));
        let frame = recv();
        assert_eq!(frame.index, i);
        spoke |= frame.sampled.frame.viseme(Viseme::Sil) < 0.5;
    }
    assert!(spoke, "a viseme other than silence leads at some frame");

    // A refused command is reported, and the engine goes on.
    let bad = EmotionChange::new(EmotionTarget::mix([("glee", 10.0)]), 0.2);
    engine.send(Command::SetEmotion(bad)).unwrap();
    let rejected = engine.rejected().recv_timeout(GUARD).unwrap();
    assert!(matches!(rejected.error, LiveError::Mix(_)), "{rejected:?}");
    assert_eq!(rejected.at_s, at(150));
    clock.set(at(151));
    assert_eq!(recv().index, 151);
    let stats = engine.shutdown().unwrap();
    assert_eq!(stats.commands_applied, 3);
    assert_eq!(stats.commands_rejected, 1);
}

#[test]
fn offline_commands_apply_at_the_next_frame() {
    let options = EngineOptions {
        capacity: 1,
        endless: true,
        ..EngineOptions::new(Mode::Offline)
    };
    let engine = Engine::spawn(live(), Arc::new(ManualClock::new()), options).unwrap();
    let recv = || engine.frames().recv_timeout(GUARD).expect("a frame");
    assert_eq!(recv().index, 0);
    // Frame 1 is in the channel: it was sampled before the command.
    wait_until("frame 1 is sent", || engine.stats().frames_sent == 2);
    let switch = EmotionChange::new(EmotionTarget::Point(EmotionPoint::new(0.0, 50.0, 0.0)), 0.0);
    engine.send(Command::SetEmotion(switch)).unwrap();
    wait_until("the command is applied", || {
        engine.stats().commands_applied == 1
    });
    // It applies at the first frame not yet sampled (2, or 3 if 2 was waiting to be
    // sent): that frame still shows the state before, every later one the new state.
    let valence: Vec<f64> = (1..=6).map(|_| recv().points()[0].valence).collect();
    let first_new = valence.iter().position(|&v| v == 50.0).expect("the switch") + 1;
    assert!((3..=4).contains(&first_new), "{valence:?}");
    assert!(
        valence[..first_new - 1].iter().all(|&v| v == 0.0),
        "{valence:?}"
    );
    assert!(
        valence[first_new - 1..].iter().all(|&v| v == 50.0),
        "{valence:?}"
    );
    let stats = engine.shutdown().unwrap();
    assert_eq!(stats.frames_dropped(), 0);
}

#[test]
fn shutdown_is_prompt_and_keeps_what_was_sent() {
    // Offline, the consumer not reading: the engine waits on a full channel.
    let options = EngineOptions {
        capacity: 2,
        ..EngineOptions::new(Mode::Offline)
    };
    let engine = Engine::spawn(greeting().clone(), Arc::new(ManualClock::new()), options).unwrap();
    let frames = engine.frames().clone();
    wait_until("the channel is full", || frames.is_full());
    let stats = within_guard("shutdown", move || engine.shutdown().unwrap());
    assert_eq!(stats.frames_sent, 2);
    let left: Vec<u64> = frames.iter().map(|f| f.index).collect();
    assert_eq!(left, vec![0, 1]);

    // Real time on a clock that never moves: the engine waits on the clock.
    let engine = Engine::spawn(live(), Arc::new(ManualClock::new()), real_time(2, true)).unwrap();
    wait_until("the first frame is sent", || {
        engine.stats().frames_sent == 1
    });
    let stats = within_guard("shutdown", move || engine.shutdown().unwrap());
    assert_eq!(stats.frames_sent, 1);

    // Dropping the handle stops it too.
    let engine = Engine::spawn(live(), Arc::new(ManualClock::new()), real_time(2, true)).unwrap();
    within_guard("drop", move || drop(engine));
}

#[test]
fn the_audio_clock_paces_real_time() {
    let clock = AudioClock::new(48_000);
    let engine = Engine::spawn(live(), Arc::new(clock.clone()), real_time(8, true)).unwrap();
    assert_eq!(engine.frames().recv_timeout(GUARD).unwrap().index, 0);
    clock.add_samples(24_000);
    assert_eq!(engine.frames().recv_timeout(GUARD).unwrap().index, 30);
}

#[test]
fn spawning_checks_its_options() {
    let clock = Arc::new(ManualClock::new());
    let bad_character = EngineOptions {
        character: 1,
        ..EngineOptions::new(Mode::Offline)
    };
    assert!(matches!(
        Engine::spawn(live(), clock.clone(), bad_character),
        Err(EngineError::NoCharacter { index: 1, count: 1 })
    ));
    assert!(matches!(
        Engine::spawn(live(), clock.clone(), real_time(0, true)),
        Err(EngineError::ZeroCapacity)
    ));
    let mut slow = live();
    slow.fps = f64::NAN;
    assert!(matches!(
        Engine::spawn(slow, clock.clone(), real_time(1, true)),
        Err(EngineError::Fps(_))
    ));
}
