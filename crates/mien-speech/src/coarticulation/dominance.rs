//! The dominance kernel: how a segment's pull falls off with distance in time.

/// The pull of a segment at `distance_s` outside it (0 inside), for a reach of
/// `reach_s`: `(1 − x²)²` with `x = distance / reach`, 0 beyond the reach.
///
/// Smooth where it meets the plateau and where it reaches 0, so curves built
/// from it have no kinks.
#[inline]
pub(crate) fn falloff(distance_s: f64, reach_s: f64) -> f64 {
    if distance_s <= 0.0 {
        return 1.0;
    }
    let x = distance_s / reach_s;
    if x >= 1.0 {
        return 0.0;
    }
    let y = 1.0 - x * x;
    y * y
}

/// How much a hold `[start, end]` with fades of `ramp_s` applies at `t`: 1 inside,
/// a smoothstep down to 0 over the ramp on either side.
#[inline]
pub(crate) fn hold_weight(t: f64, start: f64, end: f64, ramp_s: f64) -> f64 {
    let distance = if t < start {
        start - t
    } else if t > end {
        t - end
    } else {
        return 1.0;
    };
    let x = (1.0 - distance / ramp_s).max(0.0);
    x * x * (3.0 - 2.0 * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn falloff_is_one_inside_and_zero_past_the_reach() {
        assert_eq!(falloff(0.0, 0.1), 1.0);
        assert_eq!(falloff(-1.0, 0.1), 1.0);
        assert_eq!(falloff(0.1, 0.1), 0.0);
        assert_eq!(falloff(0.5, 0.1), 0.0);
        let mid = falloff(0.05, 0.1);
        assert!((mid - 0.5625).abs() < 1e-12);
        let mut last = 1.0;
        for i in 1..100 {
            let v = falloff(i as f64 * 0.001, 0.1);
            assert!(v <= last);
            last = v;
        }
    }

    #[test]
    fn hold_weight_ramps() {
        assert_eq!(hold_weight(0.5, 0.4, 0.6, 0.04), 1.0);
        assert_eq!(hold_weight(0.3, 0.4, 0.6, 0.04), 0.0);
        assert!((hold_weight(0.38, 0.4, 0.6, 0.04) - 0.5).abs() < 1e-12);
        assert!((hold_weight(0.62, 0.4, 0.6, 0.04) - 0.5).abs() < 1e-12);
    }
}
