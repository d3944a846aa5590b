//! The rule sets built into mien, by name: `arya2009` (the paper's) and
//! `perceptual` (the default, fitted to the FACS prototypes).

use crate::{ARYA2009_RON, RuleSet};

/// The text of the `perceptual` set: the output of `mien fit` on
/// `assets/rules/perceptual-targets.ron` from `assets/rules/perceptual-base.ron`.
pub const PERCEPTUAL_RON: &str = include_str!("../../../assets/rules/perceptual.ron");

/// The rule structure the `perceptual` set is fitted on (which rules exist).
pub const PERCEPTUAL_BASE_RON: &str = include_str!("../../../assets/rules/perceptual-base.ron");

/// The targets the `perceptual` set is fitted to.
pub const PERCEPTUAL_TARGETS_RON: &str =
    include_str!("../../../assets/rules/perceptual-targets.ron");

/// The name of the rule set used where none is named.
pub const DEFAULT_RULE_SET: &str = "perceptual";

/// The built-in rule sets: name, the file they were made from, and its text.
pub const BUILTIN_RULE_SETS: [(&str, &str, &str); 2] = [
    ("arya2009", "assets/rules/arya2009.ron", ARYA2009_RON),
    ("perceptual", "assets/rules/perceptual.ron", PERCEPTUAL_RON),
];

/// Whether a `--rules` or timeline `rules` value names a built-in set rather than a
/// file: it has no path separator and no `.ron` extension.
pub fn names_builtin_rule_set(value: &str) -> bool {
    !value.contains(['/', '\\']) && !value.to_ascii_lowercase().ends_with(".ron")
}

impl RuleSet {
    /// The built-in rule set called `name`, if there is one.
    pub fn builtin(name: &str) -> Option<RuleSet> {
        BUILTIN_RULE_SETS
            .iter()
            .find(|(known, _, _)| *known == name)
            .map(|(_, file, text)| {
                // The embedded files are checked by the tests; reading them cannot fail.
                RuleSet::from_ron(file, text).expect("the embedded rule set is valid")
            })
    }

    /// The names of the built-in rule sets, for messages: `arya2009, perceptual`.
    pub fn builtin_names() -> String {
        BUILTIN_RULE_SETS
            .iter()
            .map(|(name, _, _)| *name)
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The default rule set, `perceptual`: the EU model with rules for every
    /// facial action of the six emotions' FACS prototypes.
    pub fn perceptual() -> RuleSet {
        RuleSet::builtin("perceptual").expect("perceptual is built in")
    }

    /// The rule set used where none is named ([`DEFAULT_RULE_SET`]).
    pub fn default_set() -> RuleSet {
        RuleSet::builtin(DEFAULT_RULE_SET).expect("the default set is built in")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_set_loads_under_its_name() {
        for (name, file, text) in BUILTIN_RULE_SETS {
            let set = RuleSet::builtin(name).unwrap();
            assert_eq!(set.name(), name, "{file}");
            assert_eq!(set, RuleSet::from_ron(file, text).unwrap());
        }
        assert_eq!(RuleSet::builtin("arya2009"), Some(RuleSet::arya2009()));
        assert_eq!(RuleSet::builtin("nosuch"), None);
        assert_eq!(RuleSet::builtin_names(), "arya2009, perceptual");
        assert_eq!(RuleSet::default_set(), RuleSet::perceptual());
    }

    #[test]
    fn names_and_files() {
        assert!(names_builtin_rule_set("perceptual"));
        assert!(names_builtin_rule_set("arya2009"));
        assert!(!names_builtin_rule_set("my-study.ron"));
        assert!(!names_builtin_rule_set("rules/perceptual"));
        assert!(!names_builtin_rule_set("rules\\perceptual"));
        assert!(!names_builtin_rule_set("STUDY.RON"));
    }

    #[test]
    fn valence_drives_the_mouth_corners() {
        // The paper's strongest dimensional finding holds in the perceptual set too:
        // along the valence axis the corners rise with valence (or hold, where the
        // memberships are flat), with its sign.
        let rules = RuleSet::perceptual();
        let mut e = rules.new_evaluation();
        let mut previous = f64::NEG_INFINITY;
        for v in (-80..=80).step_by(10) {
            let v = f64::from(v);
            rules.evaluate(crate::EmotionPoint::new(0.0, v, 0.0), &mut e);
            let corner = e.frame[crate::Channel::LowerRaiseMouthCornerLeft];
            assert!(corner >= previous, "valence {v}: {corner} after {previous}");
            if v.abs() >= 20.0 {
                assert_eq!(corner.signum(), v.signum(), "valence {v}: {corner}");
            }
            previous = corner;
        }
    }

    #[test]
    fn the_base_keeps_the_perceptual_structure() {
        let base = RuleSet::from_ron("perceptual-base.ron", PERCEPTUAL_BASE_RON).unwrap();
        let fitted = RuleSet::perceptual();
        let ids = |s: &RuleSet| {
            s.rules()
                .iter()
                .map(|r| r.id().to_owned())
                .collect::<Vec<_>>()
        };
        assert_eq!(ids(&base), ids(&fitted));
        assert_eq!(base.emotions(), fitted.emotions());
    }
}
