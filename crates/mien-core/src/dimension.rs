//! The three dimensions of emotion space and points in it.

use std::fmt;
use std::ops::{Index, IndexMut};

use serde::{Deserialize, Serialize};

/// One axis of emotion space, each on a scale of about -100..100.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dimension {
    /// Level of excitement.
    Arousal,
    /// Level of pleasantness.
    Valence,
    /// Self-directed (positive, e.g. anger) versus other-directed (negative, e.g. fear).
    Agency,
}

impl Dimension {
    /// The three dimensions, in the order points are written.
    pub const ALL: [Dimension; 3] = [Dimension::Arousal, Dimension::Valence, Dimension::Agency];

    /// The dimension's name as files spell it (`arousal`).
    pub const fn name(self) -> &'static str {
        match self {
            Dimension::Arousal => "arousal",
            Dimension::Valence => "valence",
            Dimension::Agency => "agency",
        }
    }

    /// The dimension's position in [`Dimension::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A point in emotion space: (arousal, valence, agency).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmotionPoint {
    /// Level of excitement.
    pub arousal: f64,
    /// Level of pleasantness.
    pub valence: f64,
    /// Self- (positive) versus other-directed (negative).
    pub agency: f64,
}

impl EmotionPoint {
    /// The neutral point (0, 0, 0).
    pub const NEUTRAL: EmotionPoint = EmotionPoint::new(0.0, 0.0, 0.0);

    /// The point (arousal, valence, agency).
    pub const fn new(arousal: f64, valence: f64, agency: f64) -> EmotionPoint {
        EmotionPoint {
            arousal,
            valence,
            agency,
        }
    }

    /// The point on the straight line from `self` (at `t = 0`) to `other` (at `t = 1`).
    pub fn lerp(self, other: EmotionPoint, t: f64) -> EmotionPoint {
        EmotionPoint::new(
            self.arousal + (other.arousal - self.arousal) * t,
            self.valence + (other.valence - self.valence) * t,
            self.agency + (other.agency - self.agency) * t,
        )
    }

    /// Whether every coordinate is a finite number.
    pub fn is_finite(self) -> bool {
        self.arousal.is_finite() && self.valence.is_finite() && self.agency.is_finite()
    }
}

impl Index<Dimension> for EmotionPoint {
    type Output = f64;

    fn index(&self, dimension: Dimension) -> &f64 {
        match dimension {
            Dimension::Arousal => &self.arousal,
            Dimension::Valence => &self.valence,
            Dimension::Agency => &self.agency,
        }
    }
}

impl IndexMut<Dimension> for EmotionPoint {
    fn index_mut(&mut self, dimension: Dimension) -> &mut f64 {
        match dimension {
            Dimension::Arousal => &mut self.arousal,
            Dimension::Valence => &mut self.valence,
            Dimension::Agency => &mut self.agency,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indexing_and_lerp() {
        let mut p = EmotionPoint::new(1.0, 2.0, 3.0);
        p[Dimension::Valence] = -4.0;
        assert_eq!(p.valence, -4.0);
        let mid = p.lerp(EmotionPoint::NEUTRAL, 0.5);
        assert_eq!(mid, EmotionPoint::new(0.5, -2.0, 1.5));
        assert_eq!(p.lerp(EmotionPoint::NEUTRAL, 0.0), p);
    }
}
