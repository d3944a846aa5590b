//! Sampling in any order gives the frames of sequential playback, bit for bit: the
//! sampler's cursors only speed playback up.

mod support;

use mien_timeline::{SampledFrame, Sampler};
use proptest::prelude::*;
use support::{greeting, same_bits, sequential};

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn random_frame_order_gives_the_sequential_frames(
        indices in proptest::collection::vec(0usize..271, 1..200),
    ) {
        let timeline = greeting();
        let expected = sequential(timeline, 0);
        prop_assert_eq!(expected.len(), 271);
        let character = &timeline.characters[0];
        let mut sampler = Sampler::new(timeline, character);
        let mut frame = SampledFrame::default();
        for &i in &indices {
            sampler.sample(timeline, character, i as f64 / timeline.fps, &mut frame);
            prop_assert!(same_bits(&frame, &expected[i]), "frame {}", i);
        }
    }

    #[test]
    fn any_times_in_any_order_give_what_a_fresh_sampler_gives(
        times in proptest::collection::vec(-1.0f64..6.0, 1..100),
    ) {
        let timeline = greeting();
        let character = &timeline.characters[0];
        let mut sampler = Sampler::new(timeline, character);
        let mut frame = SampledFrame::default();
        for &t in &times {
            sampler.sample(timeline, character, t, &mut frame);
            let mut fresh = SampledFrame::default();
            Sampler::new(timeline, character).sample(timeline, character, t, &mut fresh);
            prop_assert!(same_bits(&frame, &fresh), "at {} s", t);
        }
    }
}
