//! Rule files: the RON text of a rule set, validated while it is read.
//!
//! Every check runs inside deserialization, so each error carries the line and
//! column of the value at fault. The paper's set, `assets/rules/arya2009.ron`, is
//! embedded here; the built-in sets by name are in `builtin_rules`.

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};

use crate::membership::{Magnitude, Shape};
use crate::{
    Aggregation, Comparison, Dimension, Emotion, EmotionPoint, Face, Label, MembershipSet, Rule,
    RuleInput, RuleSet, Target,
};
use crate::{FormatVersion, LocatedError, quote_token, ron_text};

/// The text of the paper's rule set (`arya2009`): its Tables 3 and 6.
pub const ARYA2009_RON: &str = include_str!("../../../assets/rules/arya2009.ron");

/// The version of the rule-file format this build reads.
pub const RULE_FILE_VERSION: u64 = crate::FORMAT_VERSION;

impl RuleSet {
    /// The paper's rule set (`arya2009`): its Table 3 and Table 6 with the spec's
    /// default memberships and `sum` aggregation.
    pub fn arya2009() -> RuleSet {
        // The embedded file is checked by the tests; reading it cannot fail.
        RuleSet::from_ron("assets/rules/arya2009.ron", ARYA2009_RON)
            .expect("the embedded rule set is valid")
    }

    /// Reads and validates a rule set from RON `text`; `source_name` names it in errors.
    pub fn from_ron(source_name: &str, text: &str) -> Result<RuleSet, LocatedError> {
        CONTEXT.with(|c| *c.borrow_mut() = ParseContext::default());
        let parsed = ron_text::parse::<RawRuleFile>(source_name, text);
        CONTEXT.with(|c| *c.borrow_mut() = ParseContext::default());
        let raw = parsed?;
        Ok(raw.into_rule_set())
    }
}

/// What the readers of one file share: the rule ids seen so far and the next rule's position.
#[derive(Default)]
struct ParseContext {
    ids: BTreeSet<String>,
}

thread_local! {
    static CONTEXT: RefCell<ParseContext> = RefCell::new(ParseContext::default());
}

/// Registers a rule id, refusing one seen before in the same file.
fn register_rule(id: &str) -> Result<(), String> {
    CONTEXT.with(|c| {
        if c.borrow_mut().ids.insert(id.to_owned()) {
            Ok(())
        } else {
            Err(format!(
                "duplicate rule `{id}`: a rule with these inputs and target is already defined"
            ))
        }
    })
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRuleFile {
    /// Checked while read; nothing else needs it.
    #[serde(rename = "version")]
    _version: FormatVersion,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    aggregation: Aggregation,
    memberships: RawMembershipSet,
    #[serde(default)]
    memberships_by_dimension: RawDimensionMemberships,
    emotions: RawEmotions,
    #[serde(default)]
    table: Vec<RawRow>,
    #[serde(default)]
    rules: Vec<RawRule>,
}

impl RawRuleFile {
    fn into_rule_set(self) -> RuleSet {
        let by_dim = &self.memberships_by_dimension;
        let memberships = [&by_dim.arousal, &by_dim.valence, &by_dim.agency]
            .map(|own| own.as_ref().map_or(self.memberships.0, |s| s.0));
        let mut rules = Vec::new();
        for row in self.table {
            rules.extend(row.rules);
        }
        rules.extend(self.rules.into_iter().map(|r| r.0));
        let (emotions, faces) = self.emotions.0.into_iter().unzip();
        RuleSet::new(
            self.name.unwrap_or_else(|| "unnamed".to_owned()),
            emotions,
            memberships,
            rules,
            self.aggregation,
            faces,
        )
    }
}

/// A nominal activation: a percentage in -100..100.
struct Nominal(f64);

impl<'de> Deserialize<'de> for Nominal {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = f64::deserialize(d)?;
        if (-100.0..=100.0).contains(&v) {
            Ok(Nominal(v))
        } else {
            Err(de::Error::custom(format!(
                "nominal value {v} is outside -100..100"
            )))
        }
    }
}

/// A list of breakpoints making one [`Shape`].
struct RawShape(Shape);

impl<'de> Deserialize<'de> for RawShape {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let points = Vec::<f64>::deserialize(d)?;
        Shape::from_breakpoints(&points)
            .map(RawShape)
            .map_err(de::Error::custom)
    }
}

/// The five shapes of a membership set, checked to sum to 1.
struct RawMembershipSet(MembershipSet);

impl<'de> Deserialize<'de> for RawMembershipSet {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        #[allow(non_snake_case)]
        struct Shapes {
            Z: RawShape,
            L: RawShape,
            M: RawShape,
            H: RawShape,
            VH: RawShape,
        }
        let s = Shapes::deserialize(d)?;
        debug_assert_eq!(Magnitude::ALL.len(), 5);
        MembershipSet::new([s.Z.0, s.L.0, s.M.0, s.H.0, s.VH.0])
            .map(RawMembershipSet)
            .map_err(de::Error::custom)
    }
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawDimensionMemberships {
    #[serde(default)]
    arousal: Option<RawMembershipSet>,
    #[serde(default)]
    valence: Option<RawMembershipSet>,
    #[serde(default)]
    agency: Option<RawMembershipSet>,
}

/// A rule target named by a bare identifier: an action or a channel.
struct RawTarget(Target);

impl<'de> Deserialize<'de> for RawTarget {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_identifier(TargetVisitor)
    }
}

struct TargetVisitor;

impl Visitor<'_> for TargetVisitor {
    type Value = RawTarget;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an action or channel name")
    }

    fn visit_str<E: de::Error>(self, name: &str) -> Result<RawTarget, E> {
        Target::from_name(name).map(RawTarget).ok_or_else(|| {
            E::custom(format!(
                "unknown action `{}` (expected one of the paper's actions, e.g. OpenCloseJaw, \
                 LowerRaiseMouthCorner, SqueezeEyebrow, or a channel name, e.g. LowerRaiseMouthCornerLeft)",
                quote_token(name)
            ))
        })
    }
}

/// One Table-6 row: nine single-input rules.
struct RawRow {
    rules: Vec<Rule>,
}

impl<'de> Deserialize<'de> for RawRow {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Row {
            dimension: Dimension,
            action: RawTarget,
            values: Vec<Nominal>,
        }
        let row = Row::deserialize(d)?;
        if row.values.len() != Label::COUNT {
            return Err(de::Error::custom(format!(
                "a table row has 9 values (NVH NH NM NL Z PL PM PH PVH), not {}",
                row.values.len()
            )));
        }
        let mut rules = Vec::with_capacity(Label::COUNT);
        for (label, nominal) in Label::ALL.into_iter().zip(row.values) {
            let input = RuleInput {
                dimension: row.dimension,
                comparison: Comparison::Is,
                label,
            };
            let rule = Rule::new(vec![input], row.action.0, nominal.0)
                .ok_or_else(|| de::Error::custom("invalid table row"))?;
            register_rule(rule.id()).map_err(de::Error::custom)?;
            rules.push(rule);
        }
        Ok(RawRow { rules })
    }
}

/// One explicit rule of one or two inputs.
struct RawRule(Rule);

impl<'de> Deserialize<'de> for RawRule {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Explicit {
            when: Vec<(Dimension, Comparison, Label)>,
            then: RawTarget,
            value: Nominal,
        }
        let r = Explicit::deserialize(d)?;
        if r.when.is_empty() || r.when.len() > Rule::MAX_INPUTS {
            return Err(de::Error::custom(format!(
                "a rule has one or two inputs in `when`, not {}",
                r.when.len()
            )));
        }
        let inputs = r
            .when
            .into_iter()
            .map(|(dimension, comparison, label)| RuleInput {
                dimension,
                comparison,
                label,
            })
            .collect();
        let rule = Rule::new(inputs, r.then.0, r.value.0)
            .ok_or_else(|| de::Error::custom("invalid rule"))?;
        register_rule(rule.id()).map_err(de::Error::custom)?;
        Ok(RawRule(rule))
    }
}

/// The emotions, checked for unique, well-formed names.
struct RawEmotions(Vec<(Emotion, Option<Face>)>);

impl<'de> Deserialize<'de> for RawEmotions {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_seq(EmotionsVisitor)
    }
}

struct EmotionsVisitor;

impl<'de> Visitor<'de> for EmotionsVisitor {
    type Value = RawEmotions;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a list of emotions")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<RawEmotions, A::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct RawEmotion {
            name: String,
            arousal: f64,
            valence: f64,
            agency: f64,
            #[serde(default)]
            face: Option<BTreeMap<String, Nominal>>,
        }
        let mut emotions: Vec<(Emotion, Option<Face>)> = Vec::new();
        while let Some(e) = seq.next_element::<RawEmotion>()? {
            let valid_name = !e.name.is_empty()
                && e.name
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
            if !valid_name {
                return Err(de::Error::custom(format!(
                    "emotion name `{}` must be lowercase letters, digits and `_`",
                    quote_token(&e.name)
                )));
            }
            if emotions.iter().any(|(known, _)| known.name == e.name) {
                return Err(de::Error::custom(format!(
                    "emotion `{}` is defined twice",
                    quote_token(&e.name)
                )));
            }
            let point = EmotionPoint::new(e.arousal, e.valence, e.agency);
            if !point.is_finite() {
                return Err(de::Error::custom(format!(
                    "emotion `{}` has a coordinate that is not finite",
                    quote_token(&e.name)
                )));
            }
            let face = match e.face {
                None => None,
                Some(values) => {
                    let mut face = Face::NEUTRAL;
                    for (name, value) in values {
                        let target = Target::from_name(&name).ok_or_else(|| {
                            de::Error::custom(format!(
                                "unknown action `{}` in the face of `{}`",
                                quote_token(&name),
                                quote_token(&e.name)
                            ))
                        })?;
                        if let Target::Action(a) = target {
                            face.actions[a.index()] = value.0;
                        }
                        for c in target.channels() {
                            face.channels[c.index()] = value.0;
                        }
                    }
                    Some(face)
                }
            };
            emotions.push((
                Emotion {
                    name: e.name,
                    point,
                },
                face,
            ));
        }
        if emotions.is_empty() {
            return Err(de::Error::custom("a rule set defines at least one emotion"));
        }
        Ok(RawEmotions(emotions))
    }
}

#[cfg(test)]
mod tests;
