use mien_core::EmotionPoint;

use super::*;

#[test]
fn stats_start_empty_and_add_up_their_drops() {
    let shared = SharedStats::default();
    let stats = shared.snapshot();
    assert_eq!(stats, EngineStats::default());
    assert_eq!(stats.last_index, None);
    shared.sent_through.store(8, Ordering::Release);
    shared.frames_replaced.store(3, Ordering::Release);
    shared.frames_skipped.store(4, Ordering::Release);
    let stats = shared.snapshot();
    assert_eq!(stats.last_index, Some(7));
    assert_eq!(stats.frames_dropped(), 7);
}

#[test]
fn a_frame_carries_the_points_of_its_tracks_only() {
    let mut points = [EmotionPoint::NEUTRAL; MAX_TRACK_POINTS];
    points[1] = EmotionPoint::new(1.0, 2.0, 3.0);
    let frame = EngineFrame {
        index: 5,
        sampled: SampledFrame {
            time_s: 0.25,
            ..SampledFrame::default()
        },
        points,
        point_count: 2,
    };
    assert_eq!(frame.time_s(), 0.25);
    assert_eq!(
        frame.points(),
        &[EmotionPoint::NEUTRAL, EmotionPoint::new(1.0, 2.0, 3.0)]
    );
}

#[test]
fn options_default_to_the_first_character_and_a_small_channel() {
    let options = EngineOptions::new(Mode::RealTime);
    assert_eq!(options.character, 0);
    assert_eq!(options.capacity, DEFAULT_CAPACITY);
    assert!(!options.endless);
}
