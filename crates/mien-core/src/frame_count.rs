//! Frame times and counts: frame `i` is at `t = i / fps`, and a clip of duration `d`
//! has the frames `i = 0 ..= floor(d · fps + 1e-9)`, everywhere in mien.

use crate::limits::{MAX_FPS, MAX_FRAMES, MAX_TIME_S};

/// The number of frames `0 ..= floor(duration · fps + 1e-9)`, for any input: a
/// product that is negative or NaN gives 1 frame, and a huge one saturates at
/// `usize::MAX` instead of wrapping (callers that size anything from it use
/// [`checked_frame_count`]).
pub fn frame_count(duration_s: f64, fps: f64) -> usize {
    let last = (duration_s * fps + 1e-9).floor();
    if last.is_nan() || last < 0.0 {
        return 1;
    }
    // `as` saturates at `usize::MAX` for values beyond it (infinity included).
    (last as usize).saturating_add(1)
}

/// The number of frames of `duration_s` at `fps`, or `None` unless the duration is
/// finite, ≥ 0 and at most [`MAX_TIME_S`], the frame rate in (0, [`MAX_FPS`]], and the
/// count at most [`MAX_FRAMES`].
pub fn checked_frame_count(duration_s: f64, fps: f64) -> Option<usize> {
    let duration_ok = duration_s.is_finite() && (0.0..=MAX_TIME_S).contains(&duration_s);
    let fps_ok = fps.is_finite() && fps > 0.0 && fps <= MAX_FPS;
    if !(duration_ok && fps_ok) {
        return None;
    }
    let count = frame_count(duration_s, fps);
    (u64::try_from(count).ok()? <= MAX_FRAMES).then_some(count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_counts_saturate_instead_of_wrapping() {
        assert_eq!(frame_count(4.5, 60.0), 271);
        assert_eq!(frame_count(0.0, 60.0), 1);
        assert_eq!(frame_count(1e30, 60.0), usize::MAX);
        assert_eq!(frame_count(f64::INFINITY, 60.0), usize::MAX);
        assert_eq!(frame_count(f64::NAN, 60.0), 1);
        assert_eq!(frame_count(-5.0, 60.0), 1);
    }

    #[test]
    fn checked_frame_counts_keep_to_the_limits() {
        assert_eq!(checked_frame_count(4.5, 60.0), Some(271));
        // 24 h at 60 fps is one frame more than the limit (frames 0 ..= 5 184 000).
        assert_eq!(checked_frame_count(MAX_TIME_S, 60.0), None);
        assert_eq!(
            checked_frame_count(MAX_TIME_S - 1.0 / 60.0, 60.0),
            Some(MAX_FRAMES as usize)
        );
        assert_eq!(checked_frame_count(1e9, 60.0), None);
        assert_eq!(checked_frame_count(1e30, 60.0), None);
        assert_eq!(checked_frame_count(f64::NAN, 60.0), None);
        assert_eq!(checked_frame_count(1.0, 0.0), None);
        assert_eq!(checked_frame_count(1.0, 1e6), None);
        assert_eq!(checked_frame_count(MAX_TIME_S, 1000.0), None);
    }
}
