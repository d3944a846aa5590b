//! Fuzzing the rule-file and mixing-rules readers with byte-level mutations of the
//! shipped files: never a panic, every error one clean located line.

#[path = "support/mutations.rs"]
mod mutations;

use mien_core::{ARYA2009_RON, DEFAULT_MIX_RON, MixRules, RuleSet};
use mutations::{WRONG_SHAPES, apply, check_error, config, mutations};
use proptest::prelude::*;

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mutated_rule_files_never_panic(m in mutations()) {
        let text = apply(ARYA2009_RON, DEFAULT_MIX_RON, &m);
        if let Err(e) = RuleSet::from_ron("rules.ron", &text) {
            check_error("rules.ron", &e.to_string())?;
        }
    }

    #[test]
    fn mutated_mix_files_never_panic(m in mutations()) {
        let text = apply(DEFAULT_MIX_RON, ARYA2009_RON, &m);
        if let Err(e) = MixRules::from_ron("mix.ron", &text) {
            check_error("mix.ron", &e.to_string())?;
        }
    }
}

#[test]
fn deep_nesting_in_a_rule_file_is_a_clean_error() {
    let deep = ARYA2009_RON.replacen("table: [", &format!("table: {}", "[".repeat(100_000)), 1);
    // A table row is `( … )`: the reader stops at the second bracket, cleanly.
    let e = RuleSet::from_ron("rules.ron", &deep).unwrap_err();
    let table_line = ARYA2009_RON
        .lines()
        .position(|l| l.contains("table: ["))
        .expect("the rule file has a table")
        + 1;
    assert_eq!(
        (e.line, e.message.as_str()),
        (table_line, "expected opening `(`"),
        "{e}"
    );
    let deep = DEFAULT_MIX_RON.replacen(
        "channels: {",
        &format!("channels: {}", "{".repeat(100_000)),
        1,
    );
    let e = MixRules::from_ron("mix.ron", &deep).unwrap_err();
    assert_eq!(e.line, 29, "{e}");
}

#[test]
fn wrong_shapes_name_no_rust_types() {
    for text in WRONG_SHAPES {
        let e = RuleSet::from_ron("rules.ron", text).unwrap_err();
        check_error("rules.ron", &e.to_string()).unwrap();
        let e = MixRules::from_ron("mix.ron", text).unwrap_err();
        check_error("mix.ron", &e.to_string()).unwrap();
    }
}
