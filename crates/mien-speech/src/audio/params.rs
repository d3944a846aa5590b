//! The tunable parameters of the audio analyses, read from RON
//! (`assets/speech/audio_fallback.ron` is the default and its documentation).

use mien_core::{LocatedError, ron_text};
use serde::Deserialize;
use serde::de::{self, Deserializer};

/// The text of the default parameters.
pub const AUDIO_FALLBACK_RON: &str = include_str!("../../../../assets/speech/audio_fallback.ron");

/// The version of the parameter format this build reads.
pub const AUDIO_FALLBACK_VERSION: u32 = 1;

/// Every parameter of the loudness envelope and the audio-only fallback.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AudioFallbackParams {
    /// The format's version; always 1.
    version: mien_core::FormatVersion,
    /// Length of the analysis window centred on each frame, in seconds.
    pub window_s: Positive,
    /// When the mouth may open at all.
    #[serde(deserialize_with = "checked_gate")]
    pub gate: Gate,
    /// How loudness becomes opening.
    pub opening: Opening,
    /// The frequency bands the classifier compares.
    pub bands: Bands,
    /// How a frame's class is chosen.
    pub classify: Classify,
    /// Jaw and lip opening of each class at full loudness.
    pub shapes: Shapes,
    /// The loudness envelope that may scale jaw activity of cue-driven speech.
    pub envelope: Envelope,
}

/// The noise gate: levels are relative to the clip's reference level.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gate {
    /// Which percentile of the non-silent frames' levels is the clip's reference (0..1).
    pub reference_percentile: Fraction,
    /// A closed gate opens when the level rises above reference minus this many dB.
    pub open_below_reference_db: Positive,
    /// An open gate closes when the level falls below reference minus this many dB.
    pub close_below_reference_db: Positive,
    /// Below this absolute level (dBFS) the gate never opens.
    pub floor_dbfs: f64,
    /// How long the gate stays open after the level falls, in seconds.
    pub hold_s: NonNegative,
}

/// From level to opening.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Opening {
    /// The opening grows from 0 at the gate's open level to 1 this many dB above it.
    pub range_db: Positive,
    /// Time constant of a rising opening, in seconds (0: immediate).
    pub attack_s: NonNegative,
    /// Time constant of a falling opening, in seconds (0: immediate).
    pub release_s: NonNegative,
}

/// Low, mid and high frequency bands, each `(from_hz, to_hz)`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bands {
    /// Around the first formant and voicing.
    #[serde(deserialize_with = "band")]
    pub low_hz: (f64, f64),
    /// Around the second formant.
    #[serde(deserialize_with = "band")]
    pub mid_hz: (f64, f64),
    /// Frication.
    #[serde(deserialize_with = "band")]
    pub high_hz: (f64, f64),
}

/// Thresholds of the coarse classifier. The low and mid bands' spectral centroids
/// stand in for the first and second formants (F1, F2).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Classify {
    /// A frame whose high-band share exceeds this is a fricative (`SS`) ...
    pub fricative_high_share: Fraction,
    /// ... or whose zero-crossing rate exceeds this (per second).
    pub fricative_zero_crossings_per_s: Positive,
    /// A voiced frame with F1 below this and a level more than `murmur_below_reference_db`
    /// under the reference is a nasal or voiced closure: `PP` (closed) when F2 is below
    /// `back_f2_hz`, otherwise `nn`.
    pub murmur_max_f1_hz: Positive,
    /// See `murmur_max_f1_hz`.
    pub murmur_below_reference_db: Positive,
    /// F1 from which a vowel is open (`aa`).
    pub open_f1_hz: Positive,
    /// F1 below which a vowel is close (`ih` when front, `ou` when back).
    pub close_f1_hz: Positive,
    /// F2 from which a vowel is front (`E`, `ih`).
    pub front_f2_hz: Positive,
    /// F2 below which a vowel is back and rounded (`oh`, `ou`); between the two: `E`.
    pub back_f2_hz: Positive,
    /// A shut gap inside speech up to this long (seconds) is a lip closure (`PP`), longer is `sil`.
    pub closure_max_s: NonNegative,
    /// A new class must persist this long (seconds) before it is shown.
    pub hold_s: NonNegative,
}

/// Jaw and lip opening of one class at full loudness, each 0..1.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shape {
    /// Jaw opening at full loudness.
    pub jaw: Fraction,
    /// Lip opening at full loudness.
    pub lips: Fraction,
}

/// The shapes of the classes the fallback can give to an open mouth.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct Shapes {
    /// Open vowels.
    pub aa: Shape,
    /// Front mid vowels.
    pub E: Shape,
    /// Front close vowels.
    pub ih: Shape,
    /// Rounded open vowels.
    pub oh: Shape,
    /// Rounded close vowels.
    pub ou: Shape,
    /// Fricatives.
    pub SS: Shape,
    /// Nasals and voiced closures other than the lips'.
    pub nn: Shape,
}

/// The loudness envelope.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Envelope {
    /// RMS window centred on each frame, in seconds.
    pub window_s: Positive,
    /// Which percentile of the non-silent frames' levels maps to 1 (0..1).
    pub reference_percentile: Fraction,
    /// The envelope falls from 1 at the reference to 0 this many dB below it.
    pub range_db: Positive,
    /// Time constant of a rising envelope, in seconds.
    pub attack_s: NonNegative,
    /// Time constant of a falling envelope, in seconds.
    pub release_s: NonNegative,
    /// Whether, and how far, loudness scales jaw activity.
    pub jaw_scaling: JawScaling,
}

/// Scaling of speech jaw activity by loudness.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JawScaling {
    /// Whether jaw activity is scaled by loudness (off by default).
    pub enabled: bool,
    /// The jaw gain where the envelope is 0; it rises linearly to 1 at envelope 1.
    pub min_gain: Fraction,
}

impl AudioFallbackParams {
    /// The default parameters, `assets/speech/audio_fallback.ron`.
    pub fn builtin() -> AudioFallbackParams {
        // The embedded file is checked by the tests; reading it cannot fail.
        AudioFallbackParams::from_ron("assets/speech/audio_fallback.ron", AUDIO_FALLBACK_RON)
            .expect("the embedded audio fallback parameters are valid")
    }

    /// Reads and validates parameters from RON `text`; `source_name` names it in errors.
    pub fn from_ron(source_name: &str, text: &str) -> Result<AudioFallbackParams, LocatedError> {
        ron_text::parse(source_name, text)
    }
}

/// The gate, with its two levels checked against each other (reported at the
/// gate's closing parenthesis).
fn checked_gate<'de, D: Deserializer<'de>>(d: D) -> Result<Gate, D::Error> {
    let g = Gate::deserialize(d)?;
    if g.close_below_reference_db.0 < g.open_below_reference_db.0 {
        return Err(de::Error::custom(format!(
            "gate: close_below_reference_db ({}) must be at least open_below_reference_db ({}), or the gate flickers",
            g.close_below_reference_db.0, g.open_below_reference_db.0
        )));
    }
    Ok(g)
}

/// A number > 0.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "f64")]
pub struct Positive(pub f64);

impl TryFrom<f64> for Positive {
    type Error = String;
    fn try_from(v: f64) -> Result<Self, String> {
        if v.is_finite() && v > 0.0 {
            Ok(Positive(v))
        } else {
            Err(format!("expected a number > 0, found {v}"))
        }
    }
}

/// A number >= 0.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "f64")]
pub struct NonNegative(pub f64);

impl TryFrom<f64> for NonNegative {
    type Error = String;
    fn try_from(v: f64) -> Result<Self, String> {
        if v.is_finite() && v >= 0.0 {
            Ok(NonNegative(v))
        } else {
            Err(format!("expected a number >= 0, found {v}"))
        }
    }
}

/// A number in 0..1.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "f64")]
pub struct Fraction(pub f64);

impl TryFrom<f64> for Fraction {
    type Error = String;
    fn try_from(v: f64) -> Result<Self, String> {
        if (0.0..=1.0).contains(&v) {
            Ok(Fraction(v))
        } else {
            Err(format!("expected a number in 0..1, found {v}"))
        }
    }
}

/// A band `(from_hz, to_hz)` with `0 <= from < to`.
fn band<'de, D: Deserializer<'de>>(d: D) -> Result<(f64, f64), D::Error> {
    let (lo, hi) = <(f64, f64)>::deserialize(d)?;
    if lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo < hi {
        Ok((lo, hi))
    } else {
        Err(de::Error::custom(format!(
            "expected a band (from_hz, to_hz) with 0 <= from_hz < to_hz, found ({lo}, {hi})"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_parses() {
        let p = AudioFallbackParams::builtin();
        assert!(
            !p.envelope.jaw_scaling.enabled,
            "loudness scaling is off by default"
        );
        assert!(p.window_s.0 > 0.0);
    }

    #[test]
    fn unknown_fields_wrong_version_and_bad_values_are_refused() {
        let e = AudioFallbackParams::from_ron(
            "x.ron",
            &AUDIO_FALLBACK_RON.replace("window_s: 0.03,", "window_s: 0.03, extra: 1,"),
        )
        .unwrap_err();
        assert!(e.message.contains("extra"), "{e}");
        assert!(e.line > 1);
        let e = AudioFallbackParams::from_ron(
            "x.ron",
            &AUDIO_FALLBACK_RON.replace("version: 1", "version: 2"),
        )
        .unwrap_err();
        assert!(e.message.contains("version 2"), "{e}");
        let e = AudioFallbackParams::from_ron(
            "x.ron",
            &AUDIO_FALLBACK_RON.replace("window_s: 0.03,", "window_s: -1.0,"),
        )
        .unwrap_err();
        assert!(e.message.contains("> 0"), "{e}");
        assert!(e.to_string().starts_with("x.ron:"));
    }

    #[test]
    fn a_gate_that_would_flicker_is_refused_at_the_gate() {
        let open = AUDIO_FALLBACK_RON
            .lines()
            .find(|l| l.contains("open_below_reference_db"))
            .expect("the shipped file sets the open level");
        let text = AUDIO_FALLBACK_RON.replace(open, "        open_below_reference_db: 1000.0,");
        let e = AudioFallbackParams::from_ron("x.ron", &text).unwrap_err();
        assert!(e.message.contains("or the gate flickers"), "{e}");
        let lines: Vec<&str> = text.lines().collect();
        let gate = lines.iter().position(|l| l.trim() == "gate: (").unwrap();
        let close = (gate..lines.len())
            .find(|&i| lines[i].trim().starts_with(')'))
            .unwrap();
        assert_eq!(e.line, close + 1, "{e}");
    }
}
