//! Emotions as data, mixes of them in percent, and Equation 1.

use crate::EmotionPoint;

/// A named emotion at full strength, placed in emotion space (the paper's Table 3).
#[derive(Debug, Clone, PartialEq)]
pub struct Emotion {
    /// The emotion's name, as mixes spell it (`joy`).
    pub name: String,
    /// Its coordinates at 100%.
    pub point: EmotionPoint,
}

/// A mix of emotions with strengths in percent (100% = full strength).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EmotionMix {
    /// `(index into the rule set's emotions, percent)`, in the order given.
    pub parts: Vec<(usize, f64)>,
}

/// Why a mix could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MixError {
    /// A part that is not `name=percent`.
    #[error("`{0}` is not `emotion=percent` (e.g. joy=80,surprise=20)")]
    Syntax(String),
    /// An emotion the rule set does not define.
    #[error("unknown emotion `{name}` (known: {known})")]
    UnknownEmotion {
        /// The name given.
        name: String,
        /// The known names, comma-separated.
        known: String,
    },
    /// A strength that is not a number.
    #[error("the strength of `{name}` is `{value}`, not a number")]
    NotANumber {
        /// The emotion.
        name: String,
        /// The text given.
        value: String,
    },
    /// A negative or non-finite strength.
    #[error("the strength of `{name}` is {value}%; strengths are percentages ≥ 0")]
    Negative {
        /// The emotion.
        name: String,
        /// The value given.
        value: f64,
    },
    /// The same emotion twice.
    #[error("`{0}` appears twice in the mix")]
    Duplicate(String),
    /// Nothing at all.
    #[error("the mix is empty (expected e.g. joy=80,surprise=20)")]
    Empty,
}

impl EmotionMix {
    /// Reads `joy=92.66,sadness=10.83` against `emotions` (names match exactly).
    pub fn parse(text: &str, emotions: &[Emotion]) -> Result<EmotionMix, MixError> {
        let mut named = Vec::new();
        for part in text.split(',').map(str::trim) {
            if part.is_empty() {
                continue;
            }
            let (name, value) = part
                .split_once('=')
                .ok_or_else(|| MixError::Syntax(part.to_owned()))?;
            let (name, value) = (name.trim(), value.trim());
            let percent: f64 = value.parse().map_err(|_| MixError::NotANumber {
                name: name.to_owned(),
                value: value.to_owned(),
            })?;
            named.push((name, percent));
        }
        EmotionMix::from_named(named, emotions)
    }

    /// A mix from `(emotion name, percent)` pairs, checked against `emotions`:
    /// known names, each once, percentages ≥ 0, at least one.
    pub fn from_named<'a>(
        parts: impl IntoIterator<Item = (&'a str, f64)>,
        emotions: &[Emotion],
    ) -> Result<EmotionMix, MixError> {
        let mut mix = EmotionMix::default();
        for (name, percent) in parts {
            let index = emotions
                .iter()
                .position(|e| e.name == name)
                .ok_or_else(|| MixError::UnknownEmotion {
                    name: name.to_owned(),
                    known: emotions
                        .iter()
                        .map(|e| e.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", "),
                })?;
            if !(percent.is_finite() && percent >= 0.0) {
                return Err(MixError::Negative {
                    name: name.to_owned(),
                    value: percent,
                });
            }
            if mix.parts.iter().any(|&(i, _)| i == index) {
                return Err(MixError::Duplicate(name.to_owned()));
            }
            mix.parts.push((index, percent));
        }
        if mix.parts.is_empty() {
            return Err(MixError::Empty);
        }
        Ok(mix)
    }

    /// Equation 1: `d_j = Σ e_i · v_ij`, with `e_i` the strength as a fraction.
    /// Not normalised: values past ±100 saturate in the memberships.
    pub fn point(&self, emotions: &[Emotion]) -> EmotionPoint {
        let mut point = EmotionPoint::NEUTRAL;
        for &(index, percent) in &self.parts {
            add_scaled(&mut point, percent, emotions[index].point);
        }
        point
    }
}

/// Equation 1 for strengths given per emotion, in percent, indexed like `emotions`
/// (missing entries are 0).
pub fn point_of_percents(emotions: &[Emotion], percents: &[f64]) -> EmotionPoint {
    let mut point = EmotionPoint::NEUTRAL;
    for (emotion, &percent) in emotions.iter().zip(percents) {
        add_scaled(&mut point, percent, emotion.point);
    }
    point
}

/// Adds `percent / 100` times the emotion's coordinates `v` to `point`.
#[inline]
fn add_scaled(point: &mut EmotionPoint, percent: f64, v: EmotionPoint) {
    let e = percent / 100.0;
    point.arousal += e * v.arousal;
    point.valence += e * v.valence;
    point.agency += e * v.agency;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table3() -> Vec<Emotion> {
        [
            ("joy", 17.3, 42.2, 12.5),
            ("sadness", -17.2, -40.1, -52.4),
            ("fear", 14.8, -44.4, -79.4),
            ("anger", 34.0, -35.6, 20.0),
            ("disgust", 60.0, -60.0, 30.0),
            ("surprise", 60.0, 0.0, 0.0),
        ]
        .into_iter()
        .map(|(name, a, v, g)| Emotion {
            name: name.into(),
            point: EmotionPoint::new(a, v, g),
        })
        .collect()
    }

    #[test]
    fn equation_1_reproduces_the_papers_example() {
        let emotions = table3();
        let mix = EmotionMix::parse(
            "joy=92.66,sadness=10.83,anger=1.83,disgust=1.09,surprise=79.74",
            &emotions,
        )
        .unwrap();
        let p = mix.point(&emotions);
        assert!((p.valence - 33.45).abs() < 0.005, "{p:?}");
        assert!((p.agency - 6.60).abs() < 0.005, "{p:?}");
    }

    #[test]
    fn bad_mixes_say_what_is_wrong() {
        let emotions = table3();
        assert!(matches!(
            EmotionMix::parse("joyy=5", &emotions),
            Err(MixError::UnknownEmotion { .. })
        ));
        assert!(matches!(
            EmotionMix::parse("joy=-5", &emotions),
            Err(MixError::Negative { .. })
        ));
        assert!(matches!(
            EmotionMix::parse("joy=5x", &emotions),
            Err(MixError::NotANumber { .. })
        ));
        assert!(matches!(
            EmotionMix::parse("joy", &emotions),
            Err(MixError::Syntax(_))
        ));
        assert!(matches!(
            EmotionMix::parse("joy=1,joy=2", &emotions),
            Err(MixError::Duplicate(_))
        ));
        assert_eq!(EmotionMix::parse(" , ", &emotions), Err(MixError::Empty));
        assert!(matches!(
            EmotionMix::parse("joy=inf", &emotions),
            Err(MixError::Negative { .. })
        ));
    }
}
