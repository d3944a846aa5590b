//! Checking a cue track's length against its audio.

use mien_core::seconds;

/// A cue track that does not quite match its audio: allowed, but worth a note.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DurationWarning {
    /// The track ends more than a frame before the audio.
    #[error(
        "the cue track ends at {}, {} before the audio ends at {}; the mouth rests for the rest",
        seconds(*track_end_s),
        seconds(audio_duration_s - track_end_s),
        seconds(*audio_duration_s)
    )]
    EndsEarly {
        /// The audio's length in seconds.
        audio_duration_s: f64,
        /// Where the cue track ends, in seconds.
        track_end_s: f64,
    },
    /// The track runs past the audio by less than one frame of the cue file's own rate
    /// (a file that counts frames rounds its end up to a whole frame).
    #[error(
        "the cue track ends at {}, {} past the audio's end at {}: within one frame at the file's {cue_fps} fps, so it is accepted (the mouth rests after the audio ends)",
        seconds(*track_end_s),
        seconds(track_end_s - audio_duration_s),
        seconds(*audio_duration_s)
    )]
    RunsPastByAFrame {
        /// The audio's length in seconds.
        audio_duration_s: f64,
        /// Where the cue track ends, in seconds.
        track_end_s: f64,
        /// The cue file's frame rate.
        cue_fps: f64,
    },
}

/// A cue track that cannot go with its audio.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DurationError {
    /// The track runs past the end of the audio by more than one frame.
    #[error(
        "the cue track ends at {} but the audio lasts only {} (more than one frame at {fps} fps); is it the track for this audio? (`--trim-cues` cuts it at the audio's end)",
        seconds(*track_end_s),
        seconds(*audio_duration_s)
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
    check_cue_duration(audio_duration_s, track_end_s, fps, None)
}

/// [`check_duration`] for a cue file that counts its times in frames of `cue_fps`
/// (Papagayo, Moho): a track past the audio by more than a frame at `fps` but at most
/// one frame at `cue_fps` is accepted with a warning.
///
/// ```
/// use mien_speech::{DurationWarning, check_cue_duration};
/// // A Papagayo project at 24 fps ends 34 ms after its recording.
/// let w = check_cue_duration(2.0, 2.034, 60.0, Some(24.0)).unwrap();
/// assert!(matches!(w, Some(DurationWarning::RunsPastByAFrame { .. })));
/// assert!(check_cue_duration(2.0, 2.05, 60.0, Some(24.0)).is_err());
/// ```
pub fn check_cue_duration(
    audio_duration_s: f64,
    track_end_s: f64,
    fps: f64,
    cue_fps: Option<f64>,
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
        match cue_fps.filter(|f| f.is_finite() && *f > 0.0) {
            Some(cue_fps) if track_end_s <= audio_duration_s + 1.0 / cue_fps + 1e-9 => {
                Ok(Some(DurationWarning::RunsPastByAFrame {
                    audio_duration_s,
                    track_end_s,
                    cue_fps,
                }))
            }
            _ => Err(DurationError::TrackPastAudio {
                audio_duration_s,
                track_end_s,
                fps,
            }),
        }
    } else if track_end_s < audio_duration_s - frame_s {
        Ok(Some(DurationWarning::EndsEarly {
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
        assert!(matches!(
            w,
            DurationWarning::EndsEarly {
                track_end_s: 2.0,
                ..
            }
        ));
        assert!(w.to_string().contains(", 1 s before"), "{w}");
    }

    #[test]
    fn a_frame_counting_file_may_end_a_frame_late() {
        // Papagayo rounds to its frame rate: a real project ends 34 ms after its WAV.
        let w = check_cue_duration(2.5, 2.534, 60.0, Some(24.0))
            .unwrap()
            .unwrap();
        assert!(matches!(w, DurationWarning::RunsPastByAFrame { .. }));
        assert!(
            w.to_string().contains("34 ms") || w.to_string().contains("0.034 s"),
            "{w}"
        );
        assert!(check_cue_duration(2.5, 2.55, 60.0, Some(24.0)).is_err());
        assert!(check_cue_duration(2.5, 2.534, 60.0, None).is_err());
        let e = check_cue_duration(2.5, 2.6, 60.0, Some(24.0)).unwrap_err();
        assert!(e.to_string().contains("--trim-cues"), "{e}");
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
