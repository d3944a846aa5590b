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
    /// How formants are estimated.
    pub formants: Formants,
    /// How a noisy room's steady noise is taken out of every frame's spectrum.
    pub denoise: Denoise,
    /// How a frame's class is chosen.
    pub classify: Classify,
    /// Where the lips close.
    pub closures: Closures,
    /// The Viterbi pass over classes.
    pub smoothing: Smoothing,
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
    /// Which percentile of all frames' levels is the clip's noise floor (0..1).
    pub noise_percentile: Fraction,
    /// A noise floor less than this many dB below the reference is ignored.
    pub noise_within_db: Positive,
    /// The gate's levels stay at least this many dB above the noise floor (the close
    /// level keeps its hysteresis below the open level).
    pub above_noise_db: NonNegative,
    /// ... and at least this share (0..1) of the way from the noise floor up to the
    /// reference (a noisy recording has little room between them).
    pub above_noise_share: Fraction,
    /// An open gate shuts at once when the level falls this many dB below its recent
    /// peak ...
    pub release_drop_db: Positive,
    /// ... a peak that decays by this many dB a second ...
    pub peak_decay_db_per_s: NonNegative,
    /// ... and, so shut, opens again only when the level rises this many dB above its
    /// lowest since.
    pub reopen_rise_db: NonNegative,
    /// An open run of the gate whose loudest frame stays under the open level plus this
    /// many dB is a noise blip, not speech: the gate stays shut through it (0: none).
    pub min_peak_above_open_db: NonNegative,
    /// Look-ahead at onsets (the analysis is offline): an open run starts up to this
    /// many seconds earlier, over frames whose level rises toward it and lies at most
    /// `onset_lead_db` under the open level.
    pub onset_lead_s: NonNegative,
    /// See `onset_lead_s`.
    pub onset_lead_db: NonNegative,
    /// At offsets: the last frames of an open run that lie more than this many dB under
    /// the run's peak and under the open level plus `offset_trim_db` are shut (0: none).
    pub offset_trim_db: NonNegative,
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
    /// The band whose level the gate, the opening and the closure detector follow:
    /// the voice's, without the hum, rumble and DC offset below it.
    #[serde(deserialize_with = "band")]
    pub voice_hz: (f64, f64),
}

/// How the formants are estimated: an all-pole model of the spectrum below a cut-off.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Formants {
    /// The model covers the spectrum up to this frequency (Hz).
    pub max_hz: Positive,
    /// The number of poles (two per formant, plus two for the source's slope).
    pub order: u32,
    /// The first-difference pre-emphasis coefficient (0..1).
    pub pre_emphasis: Fraction,
    /// F1 is the first envelope peak at or above this frequency (Hz).
    pub min_f1_hz: Positive,
    /// F2 is the next peak at least this far above F1 (Hz).
    pub min_spacing_hz: Positive,
}

/// Spectral subtraction in a noisy room: the mean power spectrum of the clip's
/// quietest frames (those at or under the gate's noise floor) is taken out of every
/// frame's before anything is measured on it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Denoise {
    /// A clip whose reference level lies more than this many dB over its noise floor is
    /// clean: nothing is subtracted.
    pub clean_above_db: Positive,
    /// The voice band's level keeps at least this share of its power (0..1).
    pub level_floor: Fraction,
    /// Each bin loses this many times the noise's power in it ...
    pub over_subtraction: NonNegative,
    /// ... and keeps at least this share of its own (0..1).
    pub spectrum_floor: Fraction,
}

/// The costs by which a speaking frame's class is chosen. Each vowel class has a
/// prototype `(F1, F2)`; its cost grows with the Bark distance of the frame's formants
/// from it, and the mid-open default (`ih`, Rhubarb's B) costs a constant, so the
/// default wins wherever the evidence for a vowel is weak.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Classify {
    /// A frame whose high-band share exceeds this is a fricative (`SS`) ...
    pub fricative_high_share: Fraction,
    /// ... or whose zero-crossing rate exceeds this (per second).
    pub fricative_zero_crossings_per_s: Positive,
    /// The added cost of any vowel on a fricative frame.
    pub fricative_cost: NonNegative,
    /// Frames more than this many dB below the reference are weak (consonants) ...
    pub vowel_below_reference_db: Positive,
    /// ... and each further dB adds this much to every vowel's cost.
    pub weak_cost_per_db: NonNegative,
    /// The cost of the mid-open default.
    pub default_cost: NonNegative,
    /// The cost of one Bark of distance from a vowel prototype.
    pub cost_per_bark: Positive,
    /// The weight of F2's Bark distance against F1's.
    pub f2_weight: NonNegative,
    /// Prototype `(F1, F2)` in Hz of the open vowel (`aa`).
    pub aa_hz: (f64, f64),
    /// ... of the front mid vowel (`E`).
    pub e_hz: (f64, f64),
    /// ... of the rounded mid vowel (`oh`).
    pub oh_hz: (f64, f64),
    /// ... of the rounded close vowel (`ou`).
    pub ou_hz: (f64, f64),
    /// A cost added to each vowel class on every frame (how much more evidence it
    /// needs than its distance alone).
    pub vowel_extra_cost: VowelCosts,
    /// The speaker's median `(F1, F2)` expected by the prototypes, in Hz; the clip's own
    /// median is shifted onto it (in Bark, at most `max_speaker_shift_bark`).
    pub speaker_median_hz: (f64, f64),
    /// See `speaker_median_hz` (0: no speaker normalisation).
    pub max_speaker_shift_bark: NonNegative,
    /// A shut gap inside speech up to this long (seconds) that is not a lip closure is
    /// a stop's closure, shown mid-open (`DD`); a longer one is `sil`.
    pub gap_fill_max_s: NonNegative,
    /// The open vowel by the speaker's own F1 range: on a loud frame (at most
    /// `open_below_local_db` under the loudest within `open_local_s`), `aa` costs
    /// `open_rel_cost` times the amount by which the frame's F1, placed between the
    /// clip's `open_f1_percentiles` of F1 in Bark (0 at the lower, 1 at the upper),
    /// exceeds `open_rel_f1` less (0: none).
    pub open_rel_cost: f64,
    /// See `open_rel_cost`.
    pub open_rel_f1: f64,
    /// On every frame, `aa` costs `open_low_cost` times the amount by which the frame's
    /// placed F1 (see `open_rel_cost`) falls short of `open_low_f1` more (0: none).
    pub open_low_cost: f64,
    /// See `open_low_cost`.
    pub open_low_f1: f64,
    /// See `open_rel_cost`.
    pub open_f1_percentiles: (f64, f64),
    /// ... and `open_local_cost_per_db` for every dB the frame lies more than
    /// `open_below_local_db` under the loudest frame within `open_local_s` (0: none).
    pub open_local_cost_per_db: NonNegative,
    /// See `open_local_cost_per_db`.
    pub open_below_local_db: NonNegative,
    /// See `open_local_cost_per_db`.
    pub open_local_s: NonNegative,
    /// The front mid vowel (`E`) by the speaker's own F2 range (placed as F1 is for
    /// `open_rel_cost`): it costs `front_low_cost` times the amount by which the
    /// frame's placed F2 falls short of `front_low_f2` more (0: none) ...
    pub front_low_cost: f64,
    /// See `front_low_cost`.
    pub front_low_f2: f64,
    /// ... and `front_local_cost_per_db` for every dB the frame lies more than
    /// `open_below_local_db` under the local peak.
    pub front_local_cost_per_db: NonNegative,
}

/// One figure per vowel class of the classifier.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct VowelCosts {
    /// The open vowel (`aa`).
    pub aa: f64,
    /// The front mid vowel (`E`).
    pub E: f64,
    /// The rounded mid vowel (`oh`).
    pub oh: f64,
    /// The rounded close vowel (`ou`).
    pub ou: f64,
}

/// Where the lips close: energy dips and short gaps with the second formant falling
/// into them (the labial locus is low) on the sides that have speech.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Closures {
    /// A dip or gap longer than this (seconds) is not a closure.
    pub max_s: Positive,
    /// A frame this many dB below the loudest frame within `context_s` is in a dip.
    pub dip_db: Positive,
    /// How far either side (seconds) the dip's surroundings and the F2 transitions reach.
    pub context_s: Positive,
    /// F2 must fall by at least this much (Hz, mean of the sides with speech) over
    /// `context_s` into the dip.
    pub f2_fall_hz: f64,
    /// The same for a gap (frames the gate shut) and the edges of speech.
    pub gap_f2_fall_hz: f64,
    /// A frame of speech under the level this share of the way from the clip's noise
    /// floor up to its reference (or the gate's own floors above it) is, for the
    /// closures, a gap (as a frame the gate shut is).
    pub gap_above_noise_share: Fraction,
    /// A dip or gap more than this share of whose frames hiss (a fricative's spectrum,
    /// more than `hiss_above_noise_db` over the noise floor) is no closure.
    pub max_hissing_share: Fraction,
    /// See `max_hissing_share`.
    pub hiss_above_noise_db: NonNegative,
    /// At the start or end of speech, a closure of this length (seconds) is shown just
    /// outside it when F2 moves as it would out of (into) a labial closure.
    pub edge_s: NonNegative,
    /// A nasal murmur (the lips closed on a voiced `m`): F1 below this (Hz) ...
    pub murmur_max_f1_hz: Positive,
    /// ... F2 below this (Hz; an `n` or `ng` holds it higher) ...
    pub murmur_max_f2_hz: Positive,
    /// ... and the level more than this many dB below the reference ...
    pub murmur_below_reference_db: Positive,
    /// ... for at least this long (seconds).
    pub murmur_min_s: NonNegative,
    /// A closure found is shown for at most this long (seconds), at its middle.
    pub show_max_s: Positive,
}

/// The Viterbi pass over the speaking frames' classes.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Smoothing {
    /// The cost of changing class.
    pub switch_cost: NonNegative,
    /// A class, once entered, lasts at least this long (seconds).
    pub min_duration_s: NonNegative,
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
