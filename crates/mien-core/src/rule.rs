//! Fuzzy rules: one or two label conditions setting a nominal activation of a target.

use std::fmt::Write;

use crate::{Comparison, Dimension, Label, Target};

/// One condition of a rule: `dimension is L`, `dimension < L` or `dimension > L`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct RuleInput {
    /// The dimension tested.
    pub dimension: Dimension,
    /// How it is compared with the label.
    pub comparison: Comparison,
    /// The label.
    pub label: Label,
}

impl RuleInput {
    /// The input as rule ids write it: `arousal.PM`, `agency.<PL`.
    pub fn id_part(&self) -> String {
        format!(
            "{}.{}{}",
            self.dimension,
            self.comparison.symbol(),
            self.label
        )
    }

    /// The membership of the input, given the memberships of every dimension.
    #[inline]
    pub fn membership(&self, memberships: &[[f64; Label::COUNT]; 3]) -> f64 {
        let m = &memberships[self.dimension.index()];
        let k = self.label.index();
        match self.comparison {
            Comparison::Is => m[k],
            Comparison::Below => m[..k].iter().sum(),
            Comparison::Above => m[k + 1..].iter().sum(),
        }
    }
}

/// A rule: `IF inputs THEN target = nominal` with strength `MIN(memberships)`
/// and output `nominal × strength` (Equation 2).
#[derive(Debug, Clone, PartialEq)]
pub struct Rule {
    id: String,
    inputs: Vec<RuleInput>,
    target: Target,
    nominal: f64,
}

impl Rule {
    /// The largest number of inputs a rule may have.
    pub const MAX_INPUTS: usize = 2;

    /// A rule from one or two inputs, a target and a nominal value in -100..100.
    ///
    /// Returns `None` when the inputs are not one or two or the nominal value is
    /// out of range; rule files report those with their position.
    pub fn new(inputs: Vec<RuleInput>, target: Target, nominal: f64) -> Option<Rule> {
        if inputs.is_empty()
            || inputs.len() > Self::MAX_INPUTS
            || !(-100.0..=100.0).contains(&nominal)
        {
            return None;
        }
        let id = Rule::id_of(&inputs, target);
        Some(Rule {
            id,
            inputs,
            target,
            nominal,
        })
    }

    /// The stable id of a rule with these inputs and target:
    /// `dimension.Action.LABEL` for one input (`valence.LowerRaiseMouthCorner.PL`),
    /// the inputs joined by `+` then the target for two
    /// (`arousal.PH+agency.PM.SqueezeEyebrow`).
    pub fn id_of(inputs: &[RuleInput], target: Target) -> String {
        match inputs {
            [one] => format!(
                "{}.{}.{}{}",
                one.dimension,
                target,
                one.comparison.symbol(),
                one.label
            ),
            _ => {
                let mut id = String::new();
                for (i, input) in inputs.iter().enumerate() {
                    if i > 0 {
                        id.push('+');
                    }
                    id.push_str(&input.id_part());
                }
                let _ = write!(id, ".{target}");
                id
            }
        }
    }

    /// The rule's stable id.
    pub fn id(&self) -> &str {
        &self.id
    }

    /// The rule's conditions, joined by AND.
    pub fn inputs(&self) -> &[RuleInput] {
        &self.inputs
    }

    /// What the rule sets.
    pub fn target(&self) -> Target {
        self.target
    }

    /// The activation at full strength, in percent.
    pub fn nominal(&self) -> f64 {
        self.nominal
    }

    /// The rule's strength: the minimum of its input memberships (AND = MIN).
    #[inline]
    pub fn strength(&self, memberships: &[[f64; Label::COUNT]; 3]) -> f64 {
        self.inputs
            .iter()
            .map(|input| input.membership(memberships))
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Action;

    fn input(dimension: Dimension, comparison: Comparison, label: Label) -> RuleInput {
        RuleInput {
            dimension,
            comparison,
            label,
        }
    }

    #[test]
    fn ids_follow_the_spec() {
        let one = Rule::new(
            vec![input(Dimension::Valence, Comparison::Is, Label::PL)],
            Target::Action(Action::LowerRaiseMouthCorner),
            20.0,
        )
        .unwrap();
        assert_eq!(one.id(), "valence.LowerRaiseMouthCorner.PL");
        let two = Rule::new(
            vec![
                input(Dimension::Arousal, Comparison::Is, Label::PH),
                input(Dimension::Agency, Comparison::Is, Label::PM),
            ],
            Target::Action(Action::SqueezeEyebrow),
            25.0,
        )
        .unwrap();
        assert_eq!(two.id(), "arousal.PH+agency.PM.SqueezeEyebrow");
        let below = Rule::id_of(
            &[
                input(Dimension::Arousal, Comparison::Is, Label::PM),
                input(Dimension::Agency, Comparison::Below, Label::PL),
            ],
            Target::Action(Action::OpenCloseJaw),
        );
        assert_eq!(below, "arousal.PM+agency.<PL.OpenCloseJaw");
    }

    #[test]
    fn below_and_above_sum_the_labels_beyond() {
        let mut m = [[0.0; Label::COUNT]; 3];
        m[2][Label::NM.index()] = 0.3;
        m[2][Label::NL.index()] = 0.7;
        let below_pl = input(Dimension::Agency, Comparison::Below, Label::PL);
        assert!((below_pl.membership(&m) - 1.0).abs() < 1e-12);
        let below_nl = input(Dimension::Agency, Comparison::Below, Label::NL);
        assert!((below_nl.membership(&m) - 0.3).abs() < 1e-12);
        let above_nm = input(Dimension::Agency, Comparison::Above, Label::NM);
        assert!((above_nm.membership(&m) - 0.7).abs() < 1e-12);
        assert_eq!(
            input(Dimension::Agency, Comparison::Above, Label::PVH).membership(&m),
            0.0
        );
    }

    #[test]
    fn and_is_min() {
        let mut m = [[0.0; Label::COUNT]; 3];
        m[0][Label::PM.index()] = 0.8;
        m[2][Label::PM.index()] = 0.3;
        let rule = Rule::new(
            vec![
                input(Dimension::Arousal, Comparison::Is, Label::PM),
                input(Dimension::Agency, Comparison::Is, Label::PM),
            ],
            Target::Action(Action::SqueezeEyebrow),
            25.0,
        )
        .unwrap();
        assert_eq!(rule.strength(&m), 0.3);
    }

    #[test]
    fn out_of_range_rules_are_refused() {
        let i = vec![input(Dimension::Arousal, Comparison::Is, Label::PM)];
        assert!(Rule::new(i.clone(), Target::Action(Action::OpenCloseJaw), 100.5).is_none());
        assert!(Rule::new(vec![], Target::Action(Action::OpenCloseJaw), 1.0).is_none());
        assert!(Rule::new(vec![i[0]; 3], Target::Action(Action::OpenCloseJaw), 1.0).is_none());
    }
}
