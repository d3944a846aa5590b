//! The gaze model's parameters (`assets/gaze.ron`, built in), read and checked.

use mien_core::{LocatedError, ron_text};
use serde::Deserialize;

/// The built-in gaze model's text: `assets/gaze.ron`, which documents every parameter.
pub const DEFAULT_GAZE_RON: &str = include_str!("../../../../assets/gaze.ron");

/// The gaze model: scheduling, glances, saccades, blinks and lids (see `assets/gaze.ron`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, rename = "gaze_model")]
pub struct GazeModel {
    /// The file format's version (1).
    pub version: u32,
    /// Degrees of yaw at ±100 % of the yaw channels.
    pub yaw_full_scale_deg: f64,
    /// Degrees of pitch at ±100 % of the pitch channels.
    pub pitch_full_scale_deg: f64,
    /// The shortest stretch over which the share at the target holds.
    pub window_s: f64,
    /// The most time per window that scheduling may put on the wrong side.
    pub window_error_s: f64,
    /// The longest cycle (a look at the target and the glances after it).
    pub cycle_max_s: f64,
    /// The share by which a cycle's length is shortened at random (0..1).
    pub cycle_jitter: f64,
    /// The shortest look at the target.
    pub min_direct_s: f64,
    /// The shortest time away from the target.
    pub min_away_s: f64,
    /// The smallest averted glance.
    pub glance_min_deg: f64,
    /// The largest averted glance.
    pub glance_max_deg: f64,
    /// The share of averted glances below the horizontal.
    pub glance_down_share: f64,
    /// Vertical offsets as a share of horizontal ones.
    pub glance_vertical_scale: f64,
    /// The shortest fixation.
    pub min_fixation_s: f64,
    /// The longest averted fixation before the eyes move on.
    pub glance_fixation_max_s: f64,
    /// Saccade duration at zero amplitude (ms).
    pub saccade_intercept_ms: f64,
    /// Saccade duration per degree of amplitude (ms).
    pub saccade_slope_ms_per_deg: f64,
    /// The mean time between blinks.
    pub blink_mean_interval_s: f64,
    /// The shortest time between blinks.
    pub blink_min_interval_s: f64,
    /// How long a blink takes to close.
    pub blink_close_s: f64,
    /// How long a blink stays closed.
    pub blink_closed_s: f64,
    /// How long a blink takes to reopen.
    pub blink_open_s: f64,
    /// How far the lower lid rises in a blink (percent).
    pub blink_bottom_percent: f64,
    /// Upper-lid closing per degree of downward pitch (percent).
    pub lid_follow_down_percent_per_deg: f64,
    /// Upper-lid widening per degree of upward pitch (percent).
    pub lid_follow_up_percent_per_deg: f64,
    /// How far to the side another character stands (degrees of yaw).
    pub character_yaw_deg: f64,
}

impl GazeModel {
    /// The built-in model, `assets/gaze.ron`.
    pub fn builtin() -> GazeModel {
        GazeModel::from_ron("assets/gaze.ron", DEFAULT_GAZE_RON)
            .expect("the built-in gaze model is valid (a test reads it)")
    }

    /// Reads a gaze model from RON text; `source_name` names it in errors.
    pub fn from_ron(source_name: &str, text: &str) -> Result<GazeModel, LocatedError> {
        let model: GazeModel = ron_text::parse(source_name, text)?;
        model
            .problem()
            .map_or(Ok(model), |m| Err(LocatedError::new(source_name, 1, 1, &m)))
    }

    /// What is wrong with the parameters, if anything.
    fn problem(&self) -> Option<String> {
        if self.version != 1 {
            return Some(format!(
                "unsupported gaze model version {}; this build reads version 1",
                self.version
            ));
        }
        let positive = [
            ("yaw_full_scale_deg", self.yaw_full_scale_deg),
            ("pitch_full_scale_deg", self.pitch_full_scale_deg),
            ("window_s", self.window_s),
            ("window_error_s", self.window_error_s),
            ("cycle_max_s", self.cycle_max_s),
            ("min_direct_s", self.min_direct_s),
            ("min_away_s", self.min_away_s),
            ("glance_min_deg", self.glance_min_deg),
            ("glance_max_deg", self.glance_max_deg),
            ("min_fixation_s", self.min_fixation_s),
            ("glance_fixation_max_s", self.glance_fixation_max_s),
            ("blink_mean_interval_s", self.blink_mean_interval_s),
            ("blink_min_interval_s", self.blink_min_interval_s),
            ("blink_close_s", self.blink_close_s),
            ("blink_open_s", self.blink_open_s),
        ];
        if let Some((name, v)) = positive.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Some(format!("{name} {v} is not a number > 0"));
        }
        let rest = [
            ("saccade_intercept_ms", self.saccade_intercept_ms),
            ("saccade_slope_ms_per_deg", self.saccade_slope_ms_per_deg),
            ("blink_closed_s", self.blink_closed_s),
            ("blink_bottom_percent", self.blink_bottom_percent),
            (
                "lid_follow_down_percent_per_deg",
                self.lid_follow_down_percent_per_deg,
            ),
            (
                "lid_follow_up_percent_per_deg",
                self.lid_follow_up_percent_per_deg,
            ),
            ("character_yaw_deg", self.character_yaw_deg),
        ];
        if let Some((name, v)) = rest.iter().find(|(_, v)| !(v.is_finite() && *v >= 0.0)) {
            return Some(format!("{name} {v} is not a number ≥ 0"));
        }
        for (name, v) in [
            ("cycle_jitter", self.cycle_jitter),
            ("glance_down_share", self.glance_down_share),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Some(format!("{name} {v} is outside 0..1"));
            }
        }
        if self.glance_min_deg > self.glance_max_deg {
            return Some("glance_min_deg is above glance_max_deg".to_owned());
        }
        if self.min_away_s < self.min_fixation_s + 2.0 * self.saccade_ms(1.0) / 1000.0 {
            return Some(
                "min_away_s is too short for a saccade out, a fixation and a saccade back"
                    .to_owned(),
            );
        }
        None
    }

    /// The duration (seconds) of a saccade of `amplitude_deg` (the main sequence).
    pub fn saccade_s(&self, amplitude_deg: f64) -> f64 {
        self.saccade_ms(amplitude_deg) / 1000.0
    }

    fn saccade_ms(&self, amplitude_deg: f64) -> f64 {
        self.saccade_intercept_ms + self.saccade_slope_ms_per_deg * amplitude_deg
    }

    /// The longest cycle that keeps the share `direct` (0..1) within the window's error.
    pub fn cycle_s(&self, direct: f64) -> f64 {
        if direct <= 0.0 || direct >= 1.0 {
            return self.cycle_max_s;
        }
        (self.window_error_s / (direct * (1.0 - direct))).min(self.cycle_max_s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_builtin_model_reads_and_bad_values_are_placed() {
        let model = GazeModel::builtin();
        assert_eq!(model.version, 1);
        assert!((model.saccade_s(10.0) - 0.043).abs() < 1e-12);
        let bad = DEFAULT_GAZE_RON.replace("cycle_jitter: 0.45", "cycle_jitter: 1.5");
        let e = GazeModel::from_ron("g.ron", &bad).unwrap_err();
        assert!(e.message.contains("cycle_jitter"), "{e}");
        let unknown = DEFAULT_GAZE_RON.replace("version: 1,", "version: 1, colour: 3,");
        let e = GazeModel::from_ron("g.ron", &unknown).unwrap_err();
        assert!(e.line > 1 && e.message.contains("colour"), "{e}");
    }
}
