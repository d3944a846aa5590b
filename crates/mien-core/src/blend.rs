//! Blend modes: the EU model (evaluate the mixed point) and the classic average baseline.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::{EmotionMix, EmotionPoint, Evaluation, RuleSet};

/// How an emotional state becomes a face.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BlendMode {
    /// Place the state in emotion space and evaluate the Expression Units there.
    #[default]
    Eu,
    /// The classic weighted average of each emotion's nominal face (mixes only).
    Average,
}

impl BlendMode {
    /// The mode's name as files and the command line spell it.
    pub const fn name(self) -> &'static str {
        match self {
            BlendMode::Eu => "eu",
            BlendMode::Average => "average",
        }
    }
}

impl fmt::Display for BlendMode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for BlendMode {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "eu" => Ok(BlendMode::Eu),
            "average" => Ok(BlendMode::Average),
            _ => Err(format!(
                "unknown blend mode `{s}` (expected `eu` or `average`)"
            )),
        }
    }
}

/// An emotional state: a mix of named emotions or a point given directly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EmotionState<'a> {
    /// Emotions with strengths in percent.
    Mix(&'a EmotionMix),
    /// A point (arousal, valence, agency).
    Point(EmotionPoint),
}

/// A state the blend mode cannot take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum BlendError {
    /// The average baseline needs emotions to average; a point has none.
    #[error("the `average` blend needs a mix of emotions; a point has no emotions to average")]
    AverageOfPoint,
}

impl BlendMode {
    /// Turns `state` into a face under this mode, into `out`.
    pub fn evaluate(
        self,
        rules: &RuleSet,
        state: EmotionState<'_>,
        out: &mut Evaluation,
    ) -> Result<(), BlendError> {
        match (self, state) {
            (BlendMode::Eu, EmotionState::Point(point)) => rules.evaluate(point, out),
            (BlendMode::Eu, EmotionState::Mix(mix)) => {
                rules.evaluate(mix.point(rules.emotions()), out)
            }
            (BlendMode::Average, EmotionState::Mix(mix)) => rules.average(mix, out),
            (BlendMode::Average, EmotionState::Point(_)) => return Err(BlendError::AverageOfPoint),
        }
        Ok(())
    }
}
