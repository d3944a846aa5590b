use proptest::prelude::*;

use super::*;

const FPS: f64 = 60.0;

fn on_target_frames(gaze: &Gaze, seconds: f64) -> Vec<bool> {
    (0..=(seconds * FPS) as usize)
        .map(|i| gaze.sample(i as f64 / FPS).on_target)
        .collect()
}

/// The largest distance, in points, between `direct` and the share on the target over
/// any window of `window_frames` frames.
fn worst_window_error(frames: &[bool], window_frames: usize, direct: f64) -> f64 {
    let mut on = frames[..window_frames].iter().filter(|&&f| f).count();
    let mut worst = (on as f64 / window_frames as f64 * 100.0 - direct).abs();
    for i in window_frames..frames.len() {
        on += usize::from(frames[i]);
        on -= usize::from(frames[i - window_frames]);
        worst = worst.max((on as f64 / window_frames as f64 * 100.0 - direct).abs());
    }
    worst
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn the_share_on_the_viewer_matches_direct_over_every_5_s_window(
        seed in any::<u64>(),
        direct in 0.0f64..=100.0,
        window_s in 5.0f64..12.0,
    ) {
        let model = GazeModel::builtin();
        let gaze = Gaze::constant(&model, seed, direct, 40.0);
        let frames = on_target_frames(&gaze, 40.0);
        let worst = worst_window_error(&frames, (window_s * FPS) as usize, direct);
        prop_assert!(worst <= 10.0, "seed {seed}, direct {direct}: off by {worst} points over {window_s} s");
    }

    #[test]
    fn a_short_stimulus_as_a_whole_matches_direct(
        seed in any::<u64>(),
        direct in 0.0f64..=100.0,
        duration_s in 1.5f64..5.0,
    ) {
        let model = GazeModel::builtin();
        let gaze = Gaze::constant(&model, seed, direct, duration_s);
        let frames = on_target_frames(&gaze, duration_s);
        let share = frames.iter().filter(|&&f| f).count() as f64 / frames.len() as f64 * 100.0;
        prop_assert!((share - direct).abs() <= 10.0, "seed {seed}, {duration_s} s: {share} % for {direct}");
    }

    #[test]
    fn frames_are_the_same_in_any_order(seed in any::<u64>(), direct in 0.0f64..=100.0) {
        let model = GazeModel::builtin();
        let gaze = Gaze::constant(&model, seed, direct, 10.0);
        let forward: Vec<GazeSample> = (0..600).map(|i| gaze.sample(i as f64 / FPS)).collect();
        for i in (0..600).rev().step_by(7) {
            prop_assert_eq!(gaze.sample(i as f64 / FPS), forward[i]);
        }
        let again = Gaze::constant(&model, seed, direct, 10.0);
        prop_assert_eq!(again, gaze);
    }
}

#[test]
fn direct_100_stays_on_the_viewer_and_only_blinks() {
    let model = GazeModel::builtin();
    let gaze = Gaze::constant(&model, 11, 100.0, 60.0);
    let mut blinks = 0;
    let mut closed = false;
    for i in 0..=3600 {
        let s = gaze.sample(i as f64 / FPS);
        assert!(s.on_target);
        assert_eq!(s.direction, Direction::VIEWER);
        if s.blink > 0.9 && !closed {
            blinks += 1;
        }
        closed = s.blink > 0.9;
    }
    // About 26 a minute in conversation (the model's mean interval is 2.3 s).
    assert!((15..=40).contains(&blinks), "{blinks} blinks in a minute");
}

#[test]
fn direct_0_never_rests_on_the_viewer() {
    let model = GazeModel::builtin();
    for seed in 0..20 {
        let gaze = Gaze::constant(&model, seed, 0.0, 30.0);
        for i in 0..=1800 {
            let s = gaze.sample(i as f64 / FPS);
            assert!(!s.on_target, "seed {seed} frame {i}");
            assert!(s.direction.distance(Direction::VIEWER) > 0.1);
        }
    }
}

#[test]
fn glances_are_of_realistic_size_and_saccades_follow_the_main_sequence() {
    let model = GazeModel::builtin();
    let gaze = Gaze::constant(&model, 5, 50.0, 60.0);
    // Sampled at 1 kHz: the largest offset and the fastest movement.
    let step = 0.001;
    let mut largest: f64 = 0.0;
    let mut fastest: f64 = 0.0;
    let mut previous = gaze.sample(0.0).direction;
    for i in 1..60_000 {
        let d = gaze.sample(i as f64 * step).direction;
        largest = largest.max(d.distance(Direction::VIEWER));
        fastest = fastest.max(d.distance(previous) / step);
        previous = d;
    }
    assert!(
        (4.0..=15.0 + 1e-9).contains(&largest),
        "largest glance {largest}°"
    );
    // A minimum-jerk saccade peaks at 1.875 × A / D; D = 21 ms + 2.2 ms/° · A, so at 15°
    // (the largest glance; two glances apart are at most 30°) below 1.875 × 30 / 0.087.
    assert!(
        fastest > 150.0 && fastest < 650.0,
        "peak velocity {fastest} °/s"
    );
}

#[test]
fn the_eyes_drive_the_eyeball_channels_and_the_lids_follow_and_blink() {
    let model = GazeModel::builtin();
    let gaze = Gaze::constant(&model, 1, 100.0, 1.0);
    let mut frame = Frame::NEUTRAL;
    frame.channels[Channel::CloseEyelidTopLeft.index()] = 20.0;
    let down = GazeSample {
        direction: Direction {
            yaw_deg: 15.0,
            pitch_deg: -10.0,
        },
        on_target: false,
        key: 0,
        blink: 0.0,
    };
    gaze.apply(&down, &mut frame);
    assert_eq!(frame.channels[Channel::YawEyeballLeft.index()], 50.0);
    assert_eq!(frame.channels[Channel::PitchEyeballRight.index()], -40.0);
    // The expression's 20 % plus 2 % per degree looking down.
    assert_eq!(frame.channels[Channel::CloseEyelidTopLeft.index()], 40.0);
    assert_eq!(frame.channels[Channel::CloseEyelidTopRight.index()], 20.0);
    let mut blinking = Frame::NEUTRAL;
    let closed = GazeSample {
        blink: 1.0,
        ..GazeSample::default()
    };
    gaze.apply(&closed, &mut blinking);
    assert_eq!(
        blinking.channels[Channel::CloseEyelidTopLeft.index()],
        100.0
    );
}

#[test]
fn a_new_target_is_reached_by_a_saccade() {
    let model = GazeModel::builtin();
    let right = Direction {
        yaw_deg: -25.0,
        pitch_deg: 0.0,
    };
    let keys = vec![
        GazeKey::viewer(0.0, 100.0),
        GazeKey {
            time_s: 2.0,
            direct_percent: 100.0,
            target: GazeTarget::Character("Ana".to_owned()),
            direction: right,
        },
    ];
    let gaze = Gaze::new(&model, 3, keys, 4.0);
    assert_eq!(gaze.sample(1.99).direction, Direction::VIEWER);
    let mid = gaze.sample(2.02);
    assert!(!mid.on_target && mid.direction.yaw_deg < 0.0 && mid.direction.yaw_deg > -25.0);
    let after = gaze.sample(2.5);
    assert!(after.on_target);
    assert_eq!(after.direction, right);
    assert_eq!(gaze.key(&after).target.label(), "Ana");
}
