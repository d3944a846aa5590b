//! Checking a cue track's length against its audio.

/// A cue track that ends well before its audio: allowed, but worth a note.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the cue track ends at {track_end_s} s, {shortfall:.3} s before the audio ends at {audio_duration_s} s; the mouth rests for the rest",
    shortfall = audio_duration_s - track_end_s
)]
pub struct DurationWarning {
    /// The audio's length in seconds.
    pub audio_duration_s: f64,
    /// Where the cue track ends, in seconds.
    pub track_end_s: f64,
}

/// A cue track that cannot go with its audio.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DurationError {
    /// The track runs past the end of the audio by more than one frame.
    #[error(
        "the cue track ends at {track_end_s} s but the audio lasts only {audio_duration_s} s (more than one frame at {fps} fps); is it the track for this audio?"
    )]
    TrackPastAudio {
        /// The audio's length in seconds.
        audio_duration_s: f64,
        /// Where the cue track ends, in seconds.
        track_end_s: f64,
        /// The frame rate that sets the tolerance.
        fps: f64,
    },
    /// A duration or the frame rate is negative, zero (fps) or not a number.
    #[error("cannot compare durations: {0}")]
    InvalidInput(String),
}

/// Compares a cue track's end with its audio's length at `fps`.
///
/// A track that runs past the audio by more than one frame (`1 / fps` seconds) is an
/// error; one that ends more than a frame before the audio gives a warning; within a
/// frame either way is fine.
///
/// ```
/// use mien_speech::check_duration;
/// assert_eq!(check_duration(2.0, 2.01, 60.0), Ok(None));
/// assert!(check_duration(2.0, 2.1, 60.0).is_err());
/// assert!(check_duration(2.0, 1.5, 60.0).unwrap().is_some());
/// ```
pub fn check_duration(
    audio_duration_s: f64,
    track_end_s: f64,
    fps: f64,
) -> Result<Option<DurationWarning>, DurationError> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(DurationError::InvalidInput(format!(
            "the frame rate must be a positive number, not {fps}"
        )));
    }
    for (name, value) in [
        ("audio duration", audio_duration_s),
        ("track end", track_end_s),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(DurationError::InvalidInput(format!(
                "the {name} must be a number of seconds >= 0, not {value}"
            )));
        }
    }
    let frame_s = 1.0 / fps;
    if track_end_s > audio_duration_s + frame_s {
        Err(DurationError::TrackPastAudio {
            audio_duration_s,
            track_end_s,
            fps,
        })
    } else if track_end_s < audio_duration_s - frame_s {
        Ok(Some(DurationWarning {
            audio_duration_s,
            track_end_s,
        }))
    } else {
        Ok(None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn within_a_frame_either_way_is_fine() {
        assert_eq!(check_duration(3.0, 3.0, 60.0), Ok(None));
        assert_eq!(check_duration(3.0, 3.0 + 0.9 / 60.0, 60.0), Ok(None));
        assert_eq!(check_duration(3.0, 3.0 - 0.9 / 60.0, 60.0), Ok(None));
    }

    #[test]
    fn longer_track_is_an_error_shorter_a_warning() {
        assert!(matches!(
            check_duration(3.0, 3.0 + 1.1 / 60.0, 60.0),
            Err(DurationError::TrackPastAudio { .. })
        ));
        // At 24 fps a frame is longer, so the same overrun is tolerated.
        assert_eq!(check_duration(3.0, 3.0 + 1.1 / 60.0, 24.0), Ok(None));
        let w = check_duration(3.0, 2.0, 60.0).unwrap().unwrap();
        assert_eq!(w.track_end_s, 2.0);
        assert!(w.to_string().contains("1.000 s before"));
    }

    #[test]
    fn bad_inputs_are_errors() {
        for (a, t, f) in [
            (1.0, 1.0, 0.0),
            (1.0, 1.0, f64::NAN),
            (-1.0, 1.0, 60.0),
            (1.0, f64::INFINITY, 60.0),
        ] {
            assert!(matches!(
                check_duration(a, t, f),
                Err(DurationError::InvalidInput(_))
            ));
        }
    }
}
