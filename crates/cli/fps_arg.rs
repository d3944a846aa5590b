//! Frame-rate arguments (`--fps`, `--cue-fps`): a number in (0, 1000], and the frame
//! count a run at such a rate may produce.

use mien_core::{limits, quote_token};

use crate::error::CliError;

/// Parses a frame rate, refusing anything that is not a number in (0, [`limits::MAX_FPS`]].
pub fn parse(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(fps) if fps.is_finite() && fps > 0.0 && fps <= limits::MAX_FPS => Ok(fps),
        _ => Err(format!(
            "`{}` is not a frame rate (expected a number in (0, {}])",
            quote_token(s),
            limits::MAX_FPS
        )),
    }
}

/// The number of frames of `duration_s` at `fps`, refused past the frames one run may produce.
pub fn checked_frame_count(duration_s: f64, fps: f64) -> Result<usize, CliError> {
    mien_core::checked_frame_count(duration_s, fps).ok_or_else(|| {
        CliError::input(format!(
            "{} at {fps} fps is over the limit of {} frames a run may produce (24 hours at 60 fps); use a lower --fps",
            mien_core::seconds(duration_s),
            mien_core::limits::MAX_FRAMES
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_rates_are_bounded() {
        assert_eq!(parse("30"), Ok(30.0));
        assert_eq!(parse("1000"), Ok(1000.0));
        for bad in ["0", "-5", "1e9", "1000.5", "NaN", "inf", "x"] {
            assert!(parse(bad).is_err(), "{bad}");
        }
        assert_eq!(
            parse("\u{1b}[31m").unwrap_err(),
            "`\\u{1b}[31m` is not a frame rate (expected a number in (0, 1000])"
        );
    }
}
