//! The frame grid shared by the analyses: frame `i` at `t = i / fps`.

use mien_core::limits::{MAX_FPS, MAX_TIME_S};

use super::{AnalysisError, DecodedAudio};

/// The number of frames of a clip: mien's one frame rule, `floor(d · fps + 1e-9) + 1`.
pub(crate) use mien_core::frame_count;

/// The maximal runs `start..end` of the frames `0..n` on which `holds` is true, in order.
pub(crate) fn runs_where(n: usize, holds: impl Fn(usize) -> bool) -> Vec<(usize, usize)> {
    let mut runs = Vec::new();
    let mut i = 0;
    while i < n {
        if holds(i) {
            let start = i;
            while i < n && holds(i) {
                i += 1;
            }
            runs.push((start, i));
        } else {
            i += 1;
        }
    }
    runs
}

/// The time of frame `i` in seconds.
pub(crate) fn frame_time_s(i: usize, fps: f64) -> f64 {
    i as f64 / fps
}

/// Refuses a frame rate that is not a positive number of frames per second of at
/// most [`MAX_FPS`].
pub(crate) fn check_fps(fps: f64) -> Result<(), AnalysisError> {
    if fps.is_finite() && fps > 0.0 && fps <= MAX_FPS {
        Ok(())
    } else {
        Err(AnalysisError::InvalidFps(fps))
    }
}

/// Refuses what an analysis cannot run on, before it allocates per frame: a bad frame
/// rate, a sample rate of 0, or a clip longer than [`MAX_TIME_S`].
pub(crate) fn check_input(audio: &DecodedAudio, fps: f64) -> Result<(), AnalysisError> {
    check_fps(fps)?;
    if audio.sample_rate == 0 {
        return Err(AnalysisError::ZeroSampleRate);
    }
    let duration_s = audio.duration_s();
    if duration_s > MAX_TIME_S {
        return Err(AnalysisError::TooLong(duration_s));
    }
    Ok(())
}

/// The sample nearest to time `t_s` at `rate` Hz.
pub(crate) fn sample_at(t_s: f64, rate: u32) -> i64 {
    (t_s * f64::from(rate)).round() as i64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_grid_includes_both_ends() {
        assert_eq!(frame_count(0.0, 60.0), 1);
        assert_eq!(frame_count(1.0, 60.0), 61);
        // 0.1 s at 30 fps is 3 frames after 0 even though 0.1 * 30 = 3.0000000000000004.
        assert_eq!(frame_count(0.1, 30.0), 4);
        assert_eq!(frame_count(0.7, 10.0), 8);
        assert_eq!(frame_time_s(3, 60.0), 0.05);
    }

    #[test]
    fn fps_must_be_positive() {
        assert!(check_fps(60.0).is_ok());
        assert!(check_fps(1000.0).is_ok());
        for bad in [0.0, -1.0, 1000.5, f64::NAN, f64::INFINITY] {
            assert!(check_fps(bad).is_err());
        }
    }

    #[test]
    fn clips_past_a_day_are_refused_before_frames_are_allocated() {
        let audio = |rate: u32, samples: usize| DecodedAudio {
            sample_rate: rate,
            samples: vec![0.0; samples],
            channels_in_source: 1,
        };
        assert!(check_input(&audio(1, 86_400), 60.0).is_ok());
        let err = check_input(&audio(1, 86_401), 60.0).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the audio lasts 86401 s, past the limit of 24 hours (86400 s)"
        );
        assert_eq!(
            check_input(&audio(0, 10), 60.0),
            Err(AnalysisError::ZeroSampleRate)
        );
    }
}
