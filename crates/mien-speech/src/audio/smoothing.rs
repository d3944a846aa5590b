//! Small deterministic helpers of the analyses: percentiles and attack/release smoothing.

/// The `p`-quantile (0..1) of `values` by the nearest-rank rule, or `None` when empty.
pub(crate) fn percentile(values: &[f64], p: f64) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let rank = (p.clamp(0.0, 1.0) * (sorted.len() - 1) as f64).round() as usize;
    Some(sorted[rank])
}

/// A one-pole follower with separate rise and fall time constants, stepped once a frame.
#[derive(Debug, Clone, Copy)]
pub(crate) struct AttackRelease {
    attack: f64,
    release: f64,
    value: f64,
}

/// The per-frame step of a one-pole filter with time constant `tau_s` at `fps`.
fn coefficient(tau_s: f64, fps: f64) -> f64 {
    if tau_s <= 0.0 {
        1.0
    } else {
        1.0 - (-1.0 / (fps * tau_s)).exp()
    }
}

impl AttackRelease {
    /// A follower at rest (0) with the given time constants in seconds.
    pub(crate) fn new(attack_s: f64, release_s: f64, fps: f64) -> AttackRelease {
        AttackRelease {
            attack: coefficient(attack_s, fps),
            release: coefficient(release_s, fps),
            value: 0.0,
        }
    }

    /// Moves toward `target` by one frame and returns the new value.
    pub(crate) fn step(&mut self, target: f64) -> f64 {
        let k = if target > self.value {
            self.attack
        } else {
            self.release
        };
        self.value += k * (target - self.value);
        self.value
    }

    /// Sets the value at once (e.g. to 0 when the gate shuts).
    pub(crate) fn reset(&mut self, value: f64) {
        self.value = value;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_percentile() {
        assert_eq!(percentile(&[], 0.5), None);
        assert_eq!(percentile(&[3.0, 1.0, 2.0], 0.5), Some(2.0));
        assert_eq!(percentile(&[3.0, 1.0, 2.0], 1.0), Some(3.0));
        assert_eq!(percentile(&[3.0, 1.0, 2.0], 0.0), Some(1.0));
    }

    #[test]
    fn follower_rises_fast_and_falls_slow() {
        let mut f = AttackRelease::new(0.0, 0.1, 60.0);
        assert_eq!(f.step(1.0), 1.0);
        let down = f.step(0.0);
        assert!(down > 0.8 && down < 1.0, "{down}");
        f.reset(0.0);
        assert_eq!(f.step(0.0), 0.0);
    }
}
