//! Rule sets: emotions, membership sets, rules and aggregation, and their evaluation.

use crate::aggregation::Accumulator;
use crate::emotion::point_of_percents;
use crate::{
    Action, Aggregation, Channel, Dimension, Emotion, EmotionMix, EmotionPoint, Evaluation, Frame,
    MembershipSet, Rule, Target,
};

/// An emotion's nominal face: the values the `average` blend weighs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    /// The paper's side-less actions.
    pub actions: [f64; Action::COUNT],
    /// Every channel.
    pub channels: [f64; Channel::COUNT],
}

impl Face {
    /// The face with every action and channel at 0.
    pub const NEUTRAL: Face = Face {
        actions: [0.0; Action::COUNT],
        channels: [0.0; Channel::COUNT],
    };
}

/// A complete, validated Expression-Unit model: what a rules file holds.
#[derive(Debug, Clone, PartialEq)]
pub struct RuleSet {
    name: String,
    emotions: Vec<Emotion>,
    memberships: [MembershipSet; 3],
    rules: Vec<Rule>,
    aggregation: Aggregation,
    faces: Vec<Face>,
    given_faces: Vec<Option<Face>>,
    action_of_channel: [Option<Action>; Channel::COUNT],
}

impl RuleSet {
    /// A rule set from its parts. `faces` gives, per emotion, a nominal face for
    /// the `average` blend, or `None` to take the EU face at the emotion's point.
    pub fn new(
        name: String,
        emotions: Vec<Emotion>,
        memberships: [MembershipSet; 3],
        rules: Vec<Rule>,
        aggregation: Aggregation,
        faces: Vec<Option<Face>>,
    ) -> RuleSet {
        let mut set = RuleSet {
            name,
            emotions,
            memberships,
            rules,
            aggregation,
            faces: Vec::new(),
            given_faces: Vec::new(),
            action_of_channel: Channel::ALL.map(Action::of_channel),
        };
        let mut evaluation = set.new_evaluation();
        set.faces = (0..set.emotions.len())
            .map(|i| {
                faces.get(i).copied().flatten().unwrap_or_else(|| {
                    set.evaluate(set.emotions[i].point, &mut evaluation);
                    Face {
                        actions: evaluation.actions,
                        channels: evaluation.frame.channels,
                    }
                })
            })
            .collect();
        set.given_faces = (0..set.emotions.len())
            .map(|i| faces.get(i).copied().flatten())
            .collect();
        set
    }

    /// The same rule set with each rule's nominal value replaced by `nominals`
    /// (in rule order); `None` when the count differs or a value is outside -100..100.
    pub fn with_nominals(&self, nominals: &[f64]) -> Option<RuleSet> {
        if nominals.len() != self.rules.len() {
            return None;
        }
        let rules = self
            .rules
            .iter()
            .zip(nominals)
            .map(|(rule, &value)| Rule::new(rule.inputs().to_vec(), rule.target(), value))
            .collect::<Option<Vec<Rule>>>()?;
        Some(RuleSet::new(
            self.name.clone(),
            self.emotions.clone(),
            self.memberships,
            rules,
            self.aggregation,
            self.given_faces.clone(),
        ))
    }

    /// The rule set's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The emotions it defines, in file order.
    pub fn emotions(&self) -> &[Emotion] {
        &self.emotions
    }

    /// The membership set of `dimension`.
    pub fn membership_set(&self, dimension: Dimension) -> &MembershipSet {
        &self.memberships[dimension.index()]
    }

    /// The rules, in evaluation (file) order.
    pub fn rules(&self) -> &[Rule] {
        &self.rules
    }

    /// How outputs that reach the same channel combine.
    pub fn aggregation(&self) -> Aggregation {
        self.aggregation
    }

    /// The nominal face of the emotion at `index`, for the `average` blend.
    pub fn face(&self, index: usize) -> Option<&Face> {
        self.faces.get(index)
    }

    /// The nominal face the file gave the emotion at `index`, if it gave one
    /// (otherwise its face is the EU face at its point).
    pub fn given_face(&self, index: usize) -> Option<&Face> {
        self.given_faces.get(index).and_then(Option::as_ref)
    }

    /// An evaluation sized for this rule set.
    pub fn new_evaluation(&self) -> Evaluation {
        Evaluation::new(self.rules.len())
    }

    /// Evaluates the Expression Units at `point` (the `eu` blend) into `out`.
    ///
    /// Memberships per dimension, Equation 2 per rule, aggregation per action
    /// and channel, clamped to -100..100. Does not allocate once `out` is sized.
    pub fn evaluate(&self, point: EmotionPoint, out: &mut Evaluation) {
        out.point = point;
        for dimension in Dimension::ALL {
            out.memberships[dimension.index()] =
                self.memberships[dimension.index()].memberships(point[dimension]);
        }
        out.strengths.resize(self.rules.len(), 0.0);
        let mut by_action = [Accumulator::EMPTY; Action::COUNT];
        let mut by_channel = [Accumulator::EMPTY; Channel::COUNT];
        for (order, (rule, strength)) in self.rules.iter().zip(out.strengths.iter_mut()).enumerate()
        {
            let s = rule.strength(&out.memberships);
            *strength = s;
            let output = rule.nominal() * s;
            let acc = match rule.target() {
                Target::Action(a) => &mut by_action[a.index()],
                Target::Channel(c) => &mut by_channel[c.index()],
            };
            acc.add(order as u32, s, output);
        }
        for (value, acc) in out.actions.iter_mut().zip(&by_action) {
            *value = acc.value(self.aggregation);
        }
        for (i, value) in out.frame.channels.iter_mut().enumerate() {
            let mut acc = by_channel[i];
            if let Some(action) = self.action_of_channel[i] {
                acc = by_action[action.index()].merged(acc);
            }
            *value = acc.value(self.aggregation);
        }
        out.frame.visemes = Frame::NEUTRAL.visemes;
        // The expression layer alone: all of each channel is its part.
        out.frame.expression = out.frame.channels;
    }

    /// The classic weighted average of the mix's nominal faces (the `average`
    /// blend): `Σ e_i · face_i / Σ e_i`; an all-zero mix is the neutral face.
    ///
    /// `out.point` and `out.memberships` describe the mix's Equation-1 point for
    /// reference; no rule fires.
    pub fn average(&self, mix: &EmotionMix, out: &mut Evaluation) {
        let mut percents = vec![0.0; self.emotions.len()];
        for &(index, percent) in &mix.parts {
            percents[index] += percent;
        }
        self.average_percents(&percents, out);
    }

    /// The `average` blend of strengths given per emotion, in percent, indexed like
    /// [`RuleSet::emotions`] (missing entries are 0). Does not allocate once `out` is sized.
    pub fn average_percents(&self, percents: &[f64], out: &mut Evaluation) {
        let point = point_of_percents(&self.emotions, percents);
        out.point = point;
        for dimension in Dimension::ALL {
            out.memberships[dimension.index()] =
                self.memberships[dimension.index()].memberships(point[dimension]);
        }
        out.strengths.clear();
        out.strengths.resize(self.rules.len(), 0.0);
        let mut face = Face::NEUTRAL;
        let total: f64 = percents.iter().take(self.emotions.len()).sum();
        if total > 0.0 {
            for (nominal, &p) in self.faces.iter().zip(percents) {
                if p == 0.0 {
                    continue;
                }
                let weight = p / total;
                for (v, n) in face.actions.iter_mut().zip(&nominal.actions) {
                    *v += weight * n;
                }
                for (v, n) in face.channels.iter_mut().zip(&nominal.channels) {
                    *v += weight * n;
                }
            }
        }
        out.actions = face.actions;
        // The expression layer alone: all of each channel is its part.
        out.frame = Frame {
            channels: face.channels,
            visemes: Frame::NEUTRAL.visemes,
            expression: face.channels,
        };
    }
}

#[cfg(test)]
mod tests;
