//! The nine fuzzy labels of a dimension and the comparisons rules make on them.

use std::fmt;

use serde::{Deserialize, Serialize};

/// A fuzzy label: Negative/Positive × Low, Medium, High, Very High, plus Zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Label {
    /// Negative very high.
    NVH,
    /// Negative high.
    NH,
    /// Negative medium.
    NM,
    /// Negative low.
    NL,
    /// Zero.
    Z,
    /// Positive low.
    PL,
    /// Positive medium.
    PM,
    /// Positive high.
    PH,
    /// Positive very high.
    PVH,
}

impl Label {
    /// The number of labels.
    pub const COUNT: usize = 9;

    /// Every label, from most negative to most positive.
    pub const ALL: [Label; Label::COUNT] = [
        Label::NVH,
        Label::NH,
        Label::NM,
        Label::NL,
        Label::Z,
        Label::PL,
        Label::PM,
        Label::PH,
        Label::PVH,
    ];

    /// The label's name (`PL`).
    pub const fn name(self) -> &'static str {
        match self {
            Label::NVH => "NVH",
            Label::NH => "NH",
            Label::NM => "NM",
            Label::NL => "NL",
            Label::Z => "Z",
            Label::PL => "PL",
            Label::PM => "PM",
            Label::PH => "PH",
            Label::PVH => "PVH",
        }
    }

    /// The label's position in [`Label::ALL`] (NVH = 0 … PVH = 8).
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The label with the same magnitude on the other side of zero.
    pub const fn mirrored(self) -> Label {
        Label::ALL[Label::COUNT - 1 - self as usize]
    }
}

impl fmt::Display for Label {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How a rule input compares a dimension with a label.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Comparison {
    /// `is L`: the membership of L.
    Is,
    /// `< L`: the sum of the memberships of the labels below L.
    Below,
    /// `> L`: the sum of the memberships of the labels above L.
    Above,
}

impl Comparison {
    /// The comparison as rule ids write it before the label: ``, `<` or `>`.
    pub const fn symbol(self) -> &'static str {
        match self {
            Comparison::Is => "",
            Comparison::Below => "<",
            Comparison::Above => ">",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_pairs() {
        assert_eq!(Label::PL.mirrored(), Label::NL);
        assert_eq!(Label::Z.mirrored(), Label::Z);
        assert_eq!(Label::NVH.mirrored(), Label::PVH);
        for l in Label::ALL {
            assert_eq!(l.mirrored().mirrored(), l);
        }
    }
}
