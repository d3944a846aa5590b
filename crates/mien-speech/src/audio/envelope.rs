//! The loudness envelope of a clip: one value in 0..1 per frame, which can scale the
//! jaw activity of cue-driven speech by how loud the voice is.

use super::features::{SILENCE_DBFS, level_dbfs};
use super::frames::{check_input, frame_count, frame_time_s, sample_at};
use super::params::AudioFallbackParams;
use super::smoothing::{AttackRelease, percentile};
use super::{AnalysisError, DecodedAudio};

/// Loudness per frame: frame `i` at `t = i / fps`, values in 0..1.
#[derive(Debug, Clone, PartialEq)]
pub struct LoudnessEnvelope {
    /// Frames per second of the grid.
    pub fps: f64,
    /// The envelope of each frame, 0 (silent, or `range_db` below the reference) .. 1.
    pub values: Vec<f64>,
    /// The clip's reference level in dBFS (`None` for a silent clip).
    pub reference_dbfs: Option<f64>,
    /// Whether loudness scales jaw activity (the parameters' `jaw_scaling.enabled`).
    pub jaw_scaling_enabled: bool,
    /// The jaw gain at envelope 0.
    pub min_jaw_gain: f64,
}

impl LoudnessEnvelope {
    /// Computes the envelope of `audio` on the frame grid of `fps`.
    ///
    /// The RMS over `envelope.window_s` centred on each frame time is taken in dB,
    /// mapped linearly from `reference - range_db` (0) to the reference (1) and
    /// smoothed with the attack and release time constants.
    pub fn compute(
        audio: &DecodedAudio,
        fps: f64,
        params: &AudioFallbackParams,
    ) -> Result<LoudnessEnvelope, AnalysisError> {
        check_input(audio, fps)?;
        let p = &params.envelope;
        let half = ((p.window_s.0 * f64::from(audio.sample_rate) / 2.0).round() as i64).max(1);
        let n = frame_count(audio.duration_s(), fps);
        let levels: Vec<f64> = (0..n)
            .map(|i| {
                level_dbfs(
                    &audio.samples,
                    sample_at(frame_time_s(i, fps), audio.sample_rate),
                    half,
                )
            })
            .collect();
        let audible: Vec<f64> = levels
            .iter()
            .copied()
            .filter(|&l| l > SILENCE_DBFS)
            .collect();
        let reference = percentile(&audible, p.reference_percentile.0);
        let mut follower = AttackRelease::new(p.attack_s.0, p.release_s.0, fps);
        let values = levels
            .iter()
            .map(|&level| {
                let target = match reference {
                    Some(r) if level > SILENCE_DBFS => {
                        ((level - (r - p.range_db.0)) / p.range_db.0).clamp(0.0, 1.0)
                    }
                    _ => 0.0,
                };
                follower.step(target).clamp(0.0, 1.0)
            })
            .collect();
        Ok(LoudnessEnvelope {
            fps,
            values,
            reference_dbfs: reference,
            jaw_scaling_enabled: p.jaw_scaling.enabled,
            min_jaw_gain: p.jaw_scaling.min_gain.0,
        })
    }

    /// The envelope at time `t_s`: the value of the nearest frame (0 outside the clip).
    pub fn at(&self, t_s: f64) -> f64 {
        if !(t_s.is_finite() && t_s >= 0.0) {
            return 0.0;
        }
        let i = (t_s * self.fps).round() as usize;
        self.values.get(i).copied().unwrap_or(0.0)
    }

    /// Scales the jaw's opening in `frame` by [`LoudnessEnvelope::jaw_gain`] at `t_s`
    /// (a closing jaw is left alone, so closures stay closed).
    pub fn scale_jaw(&self, t_s: f64, frame: &mut mien_core::Frame) {
        let jaw = &mut frame[mien_core::Channel::OpenCloseJaw];
        if *jaw < 0.0 {
            *jaw *= self.jaw_gain(t_s);
        }
    }

    /// The factor for jaw activity at `t_s`: 1 when scaling is off, otherwise from
    /// `min_jaw_gain` (silence) to 1 (reference loudness).
    pub fn jaw_gain(&self, t_s: f64) -> f64 {
        if self.jaw_scaling_enabled {
            self.min_jaw_gain + (1.0 - self.min_jaw_gain) * self.at(t_s)
        } else {
            1.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clip(rate: u32, parts: &[(f64, f32)]) -> DecodedAudio {
        let mut samples = Vec::new();
        for &(secs, amp) in parts {
            let n = (secs * f64::from(rate)) as usize;
            samples.extend((0..n).map(|k| amp * (k as f32 * 0.3).sin()));
        }
        DecodedAudio {
            sample_rate: rate,
            samples,
            channels_in_source: 1,
        }
    }

    #[test]
    fn louder_is_higher_silence_is_zero_and_the_grid_is_complete() {
        let audio = clip(16_000, &[(0.5, 0.0), (0.5, 0.05), (0.5, 0.5)]);
        let env = LoudnessEnvelope::compute(&audio, 60.0, &AudioFallbackParams::builtin()).unwrap();
        assert_eq!(env.values.len(), 91);
        assert_eq!(env.at(0.2), 0.0);
        assert!(env.at(0.75) > 0.1 && env.at(0.75) < 0.7, "{}", env.at(0.75));
        assert!(env.at(1.25) > 0.95);
        // Off by default: the jaw is not scaled.
        assert_eq!(env.jaw_gain(0.75), 1.0);
        let mut on = env.clone();
        on.jaw_scaling_enabled = true;
        assert!((on.jaw_gain(0.2) - on.min_jaw_gain).abs() < 1e-12);
    }

    #[test]
    fn deterministic_and_rejects_bad_fps() {
        let audio = clip(8000, &[(0.3, 0.2)]);
        let p = AudioFallbackParams::builtin();
        assert_eq!(
            LoudnessEnvelope::compute(&audio, 30.0, &p),
            LoudnessEnvelope::compute(&audio, 30.0, &p)
        );
        assert!(LoudnessEnvelope::compute(&audio, 0.0, &p).is_err());
    }
}
