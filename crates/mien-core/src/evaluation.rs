//! The result of evaluating a rule set: memberships, rule strengths, actions and channels.

use crate::{Action, Dimension, EmotionPoint, Frame, Label};

/// Everything one evaluation produces, kept for explanation and logging.
///
/// Made once per rule set with [`RuleSet::new_evaluation`](crate::RuleSet::new_evaluation)
/// and refilled by every evaluation without allocating.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The point evaluated (for the `average` blend: the mix's Equation-1 point).
    pub point: EmotionPoint,
    /// The membership of each dimension's coordinate in each label.
    pub memberships: [[f64; Label::COUNT]; 3],
    /// Each rule's strength, in rule-set order (all 0 for the `average` blend).
    pub strengths: Vec<f64>,
    /// The paper's side-less actions, from the rules that target them.
    pub actions: [f64; Action::COUNT],
    /// The channels, from every rule that reaches them (visemes are not set here).
    pub frame: Frame,
}

impl Evaluation {
    /// A neutral evaluation with room for `rule_count` strengths.
    pub fn new(rule_count: usize) -> Evaluation {
        Evaluation {
            point: EmotionPoint::NEUTRAL,
            memberships: [[0.0; Label::COUNT]; 3],
            strengths: vec![0.0; rule_count],
            actions: [0.0; Action::COUNT],
            frame: Frame::NEUTRAL,
        }
    }

    /// The membership of `dimension`'s coordinate in `label`.
    pub fn membership(&self, dimension: Dimension, label: Label) -> f64 {
        self.memberships[dimension.index()][label.index()]
    }

    /// The value of `action`.
    pub fn action(&self, action: Action) -> f64 {
        self.actions[action.index()]
    }
}
