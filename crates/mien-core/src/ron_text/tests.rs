use std::collections::BTreeMap;

use serde::Deserialize;

use super::*;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(dead_code)] // Read only to be refused.
struct InternalName {
    count: u32,
    ratio: f64,
    mode: InternalMode,
    pairs: Vec<(f64, f64)>,
    names: BTreeMap<String, InternalTuple>,
}

#[derive(Debug, Deserialize)]
enum InternalMode {
    #[serde(rename = "blend")]
    Blend,
    #[serde(rename = "add")]
    Add,
}

#[derive(Debug, Deserialize)]
#[allow(dead_code)] // Read only to be refused.
struct InternalTuple(f64, f64);

fn error(text: &str) -> LocatedError {
    parse::<InternalName>("f.ron", text).expect_err("the text should be refused")
}

const GOOD: &str = "(count: 1, ratio: 0.5, mode: blend, pairs: [(1, 2)], names: {\"a\": (1, 2)})";

#[test]
fn a_good_text_reads() {
    let v: InternalName = parse("f.ron", GOOD).unwrap();
    assert_eq!((v.count, v.pairs.len(), v.names.len()), (1, 1, 1));
}

#[test]
fn no_rust_type_names_reach_a_message() {
    let cases = [
        "3",
        "[]",
        "InternalName(count: 1)",
        "(count: 1.5, ratio: 0.5, mode: blend, pairs: [], names: {})",
        "(count: 1, ratio: \"x\", mode: blend, pairs: [], names: {})",
        "(count: 1, ratio: 0.5, mode: mix, pairs: [], names: {})",
        "(count: 1, ratio: 0.5, mode: [], pairs: [], names: {})",
        "(count: 1, ratio: 0.5, mode: blend, pairs: [(1)], names: {})",
        "(count: 1, ratio: 0.5, mode: blend, pairs: [], names: {\"a\": (1)})",
        "(count: 1, ratio: 0.5, mode: blend, pairs: [], names: {\"a\": 3})",
        "(count: 1, ratio: 0.5, mode: blend, pairs: [])",
        "(count: 1, count: 1)",
        "(colour: 1)",
        "(count: 1, ratio: 0.5, mode: blend, pairs: [], names: {}, colour: 2)",
    ];
    for text in cases {
        let e = error(text).to_string();
        for internal in [
            "Internal",
            "f64",
            "u32",
            "struct",
            "enum",
            "recursion_limit",
        ] {
            assert!(!e.contains(internal), "{text} -> {e}");
        }
        assert!(e.starts_with("f.ron:1:"), "{e}");
    }
    assert_eq!(error("3").message, "expected opening `(`");
    assert_eq!(
        error("(count: 1, ratio: 0.5, mode: blend, pairs: [], names: {\"a\": (1)})").message,
        "expected a `( … )` value with 2 elements but found 1 element"
    );
    let e = error("(count: 1, ratio: 0.5, mode: mix)");
    assert_eq!(
        e.message,
        "unknown value `mix`, expected one of `blend` or `add`"
    );
    assert_eq!(e.column, 30, "{e}");
}

#[test]
fn echoed_input_is_escaped_and_cut() {
    let long = format!("\u{1b}[31m{}", "x".repeat(100));
    let e = error(&format!(
        "(count: 1, ratio: 0.5, mode: {})",
        "m".repeat(100)
    ));
    assert_eq!(
        e.message,
        format!(
            "unknown value `{}…`, expected one of `blend` or `add`",
            "m".repeat(20)
        )
    );
    let e = error(&format!("(count: 1, {}: 2)", "field".repeat(40)));
    assert!(
        e.message
            .starts_with("unknown field `fieldfieldfieldfield…`"),
        "{e}"
    );
    let e = error("(count: 1, \u{7}: 2)");
    assert_eq!(e.message, "expected identifier");
    assert_eq!(
        describe(&RonError::UnexpectedChar('\u{7}')),
        "unexpected character `\\u{7}`"
    );
    let found = format!("the string {long:?}");
    let invalid = RonError::InvalidValueForType {
        expected: "struct RawRuleFile".into(),
        found,
    };
    assert_eq!(
        describe(&invalid),
        "expected a `( … )` value but found the string `\\u{1b}[31mxxxxxxxxxx…`"
    );
    assert_eq!(
        describe(&RonError::Message(long.clone())),
        escape_control(&long)
    );
}

#[test]
fn rust_type_names_are_put_in_a_file_s_terms() {
    for (serde, plain) in [
        ("f64", "a number"),
        ("u32", "an integer"),
        ("struct RawMap", "a `( … )` value"),
        (
            "tuple struct Pair with 2 elements",
            "a `( … )` value with 2 elements",
        ),
        ("enum MixMode", "a value name"),
        ("struct variant MixMode::SpeechOver", "a `( … )` value"),
        ("a sequence", "a sequence"),
    ] {
        assert_eq!(plain_expected(serde), plain, "{serde}");
    }
}

#[test]
fn positions_are_one_based_lines_and_columns() {
    let e = error("(\n  count: 1,\n  ratio: true,\n)");
    assert_eq!((e.line, e.column), (3, 9), "{e}");
    let e = error("");
    assert_eq!((e.line, e.column), (1, 1), "{e}");
    assert_eq!(e.message, "expected opening `(`");
    let e = error("(count: 1,");
    assert_eq!(
        (e.line, e.column, e.message.as_str()),
        (1, 10, "unexpected end of file")
    );
}

#[test]
fn deep_nesting_is_a_clean_error() {
    for text in [
        "[".repeat(100_000),
        "(a:".repeat(100_000),
        "{\"a\":".repeat(100_000),
    ] {
        let e = parse::<ron::Value>("deep.ron", &text).unwrap_err();
        assert!(
            e.message.contains(&format!(
                "nested more than {} levels",
                crate::limits::MAX_NESTING
            )),
            "{e}"
        );
        let e = error(&format!(
            "(count: 1, ratio: 0.5, mode: blend, pairs: {text}"
        ));
        assert!(e.line == 1 && !e.message.is_empty(), "{e}");
    }
}
