//! The limits every cue file is checked against as it is read, before anything is
//! allocated in proportion to a time, a count or a rate it states.
//!
//! Times may not pass [`MAX_TIME_S`] (24 hours), a file may hold at most [`MAX_CUES`]
//! entries, frame rates may not pass [`MAX_FPS`], and sample rates must lie in
//! `1 ..= MAX_SAMPLE_RATE_HZ`. Each check is a located [`ParseError`] naming the limit.

use mien_core::limits::{MAX_CUES, MAX_FPS, MAX_TIME_S, MAX_TIME_TEXT};
use mien_core::seconds;

use crate::error::{ImportErrorKind, Location, ParseError, ParseResult};

/// The highest sample rate mien accepts from a file or a caller, in Hz (768 kHz, the
/// highest rate of common recording hardware).
pub const MAX_SAMPLE_RATE_HZ: u32 = 768_000;

/// An error past a limit at `location`.
pub(crate) fn limit_error(location: Option<Location>, message: String) -> ParseError {
    ParseError {
        location,
        kind: ImportErrorKind::Limit(message),
    }
}

/// Checks that `t` (seconds; `what` names it, e.g. "the start of mouth cue 3") is a
/// finite number no later than [`MAX_TIME_S`]. Negative times are left to the caller,
/// which words them for its format.
pub(crate) fn check_time(t: f64, location: Option<Location>, what: &str) -> ParseResult<f64> {
    if !t.is_finite() {
        return Err(ParseError::timing(
            location,
            format!("{what} is not a finite number of seconds"),
        ));
    }
    if t > MAX_TIME_S {
        return Err(limit_error(
            location,
            format!(
                "{what} is at {}, past the limit of {MAX_TIME_TEXT} for any time",
                seconds(t)
            ),
        ));
    }
    Ok(t)
}

/// Checks that frame `frame` at `fps` frames per second lies within [`MAX_TIME_S`],
/// returning its time in seconds.
pub(crate) fn check_frame(
    frame: f64,
    fps: f64,
    location: Option<Location>,
    what: &str,
) -> ParseResult<f64> {
    let t = frame / fps;
    if t > MAX_TIME_S {
        return Err(limit_error(
            location,
            format!(
                "{what} (frame {frame} at {fps} fps) is at {}, past the limit of {MAX_TIME_TEXT} for any time",
                seconds(t)
            ),
        ));
    }
    check_time(t, location, what)
}

/// Checks that a file's entries so far, `count`, stay within [`MAX_CUES`] (`what`
/// names them in the plural, e.g. "phones").
pub(crate) fn check_count(count: usize, location: Option<Location>, what: &str) -> ParseResult<()> {
    if count > MAX_CUES {
        return Err(limit_error(
            location,
            format!("more than {MAX_CUES} {what}, the limit for one cue file"),
        ));
    }
    Ok(())
}

/// Checks that `fps` (`what` names it) is a positive frame rate of at most [`MAX_FPS`].
pub(crate) fn check_fps(fps: f64, location: Option<Location>, what: &str) -> ParseResult<f64> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(ParseError::syntax_or_whole(
            location,
            format!("{what} {fps} is not a positive number of frames per second"),
        ));
    }
    if fps > MAX_FPS {
        return Err(limit_error(
            location,
            format!("{what} {fps} fps is past the limit of {MAX_FPS} fps"),
        ));
    }
    Ok(fps)
}

/// Checks that `rate` (`what` names it) is a sample rate in `1 ..= MAX_SAMPLE_RATE_HZ`.
pub(crate) fn check_sample_rate(
    rate: u32,
    location: Option<Location>,
    what: &str,
) -> ParseResult<u32> {
    if rate == 0 {
        return Err(ParseError::syntax_or_whole(
            location,
            format!("{what} is 0 Hz; expected a positive number of samples per second"),
        ));
    }
    if rate > MAX_SAMPLE_RATE_HZ {
        return Err(limit_error(
            location,
            format!("{what} {rate} Hz is past the limit of {MAX_SAMPLE_RATE_HZ} Hz"),
        ));
    }
    Ok(rate)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_past_a_day_name_the_limit() {
        assert_eq!(check_time(86_400.0, None, "x"), Ok(86_400.0));
        let e = check_time(1e9, Some(Location::at(2, 1)), "the time").unwrap_err();
        assert_eq!(e.location, Some(Location::at(2, 1)));
        assert_eq!(
            e.kind.to_string(),
            "the time is at 1000000000 s, past the limit of 24 hours (86400 s) for any time"
        );
        assert!(check_time(f64::NAN, None, "x").is_err());
        assert!(check_time(f64::INFINITY, None, "x").is_err());
        assert!(check_time(f64::NEG_INFINITY, None, "x").is_err());
        // Negative finite times are the caller's to word.
        assert_eq!(check_time(-1.0, None, "x"), Ok(-1.0));
    }

    #[test]
    fn frames_counts_and_rates() {
        assert_eq!(check_frame(48.0, 24.0, None, "x"), Ok(2.0));
        let e = check_frame(999_999_998.0, 24.0, None, "switch 2").unwrap_err();
        assert!(e.kind.to_string().contains("24 hours"), "{}", e.kind);
        assert!(check_count(MAX_CUES, None, "cues").is_ok());
        assert!(check_count(MAX_CUES + 1, None, "cues").is_err());
        assert_eq!(check_fps(1000.0, None, "fps"), Ok(1000.0));
        assert!(check_fps(1000.5, None, "fps").is_err());
        assert!(check_fps(0.0, None, "fps").is_err());
        assert!(check_fps(f64::NAN, None, "fps").is_err());
        assert_eq!(check_sample_rate(16_000, None, "rate"), Ok(16_000));
        assert!(check_sample_rate(0, None, "rate").is_err());
        assert!(check_sample_rate(MAX_SAMPLE_RATE_HZ + 1, None, "rate").is_err());
    }
}
