//! Property tests: random bytes and random mutations of valid files never make the
//! TextGrid and Rhubarb parsers panic; errors carry a place, and accepted input
//! gives a valid track.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

use crate::error::ImportErrorKind;
use crate::format::InputFormat;
use crate::import::{ImportOptions, import};

const TEXTGRID: &str = include_str!("../../../../tests/fixtures/speech/line01.TextGrid");
const TEXTGRID_SHORT: &str =
    include_str!("../../../../tests/fixtures/speech/line01_short.TextGrid");
const RHUBARB_TSV: &str = include_str!("../../../../tests/fixtures/speech/hi.tsv");
const RHUBARB_XML: &str = include_str!("../../../../tests/fixtures/speech/hi.xml");
const RHUBARB_JSON: &str = include_str!("../../../../tests/fixtures/speech/welcome.json");

/// One edit of a file's bytes.
#[derive(Debug, Clone)]
enum Mutation {
    Replace(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Duplicate(usize, usize),
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (
            any::<usize>(),
            prop::sample::select(b"\"0123456789.-+ \t\n<>!xX/%e\xff\x00".to_vec())
        )
            .prop_map(|(i, b)| Mutation::Replace(i, b)),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..6))
            .prop_map(|(i, b)| Mutation::Insert(i, b)),
        (any::<usize>(), 1usize..40).prop_map(|(i, n)| Mutation::Delete(i, n)),
        (any::<usize>(), 1usize..80).prop_map(|(i, n)| Mutation::Duplicate(i, n)),
        any::<usize>().prop_map(Mutation::Truncate),
    ]
}

fn apply(bytes: &mut Vec<u8>, mutation: &Mutation) {
    let len = bytes.len().max(1);
    match mutation {
        Mutation::Replace(i, b) => {
            if !bytes.is_empty() {
                bytes[i % len] = *b;
            }
        }
        Mutation::Insert(i, new) => {
            let at = i % (bytes.len() + 1);
            bytes.splice(at..at, new.iter().copied());
        }
        Mutation::Delete(i, n) => {
            let at = i % len;
            let end = (at + n).min(bytes.len());
            bytes.drain(at.min(end)..end);
        }
        Mutation::Duplicate(i, n) => {
            let at = i % len;
            let end = (at + n).min(bytes.len());
            let copy = bytes[at.min(end)..end].to_vec();
            bytes.splice(end..end, copy);
        }
        Mutation::Truncate(i) => bytes.truncate(i % len),
    }
}

/// Imports `bytes` as `format` and checks the result; `Err` only on a broken property.
fn check(bytes: &[u8], format: InputFormat) -> Result<(), TestCaseError> {
    let options = ImportOptions {
        file_name: "fuzz".into(),
        format: Some(format),
        ..ImportOptions::default()
    };
    match import(bytes, &options) {
        Ok(imported) => {
            let track = &imported.track;
            prop_assert_eq!(imported.origins.len(), track.cues().len());
            prop_assert!(track.cues().first().is_none_or(|c| c.start_s == 0.0));
            for pair in track.cues().windows(2) {
                prop_assert_eq!(pair[0].end_s, pair[1].start_s);
            }
            let mapped = crate::maps::VisemeMaps::builtin().map(&imported);
            prop_assert_eq!(mapped.track.duration_s(), track.duration_s());
        }
        Err(err) => {
            let whole_file = matches!(
                err.kind,
                ImportErrorKind::Refused(_)
                    | ImportErrorKind::MissingTier(_)
                    | ImportErrorKind::Encoding(_)
                    | ImportErrorKind::Timing(_)
            );
            prop_assert!(err.location.is_some() || whole_file, "no place: {}", err);
            prop_assert!(err.to_string().starts_with("fuzz: "));
        }
    }
    Ok(())
}

/// Runs `cases` random cases of `strategy` through `check` as `format`, returning
/// how many inputs ran.
fn run<S: Strategy<Value = Vec<u8>>>(cases: u32, strategy: S, format: InputFormat) -> usize {
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    let count = std::cell::Cell::new(0usize);
    let result = runner.run(&strategy, |bytes| {
        count.set(count.get() + 1);
        check(&bytes, format)
    });
    if let Err(err) = result {
        panic!("{format}: {err}");
    }
    count.get()
}

fn mutated(base: &'static str) -> impl Strategy<Value = Vec<u8>> {
    prop::collection::vec(mutation(), 1..6).prop_map(move |mutations| {
        let mut bytes = base.as_bytes().to_vec();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        bytes
    })
}

fn random_bytes() -> impl Strategy<Value = Vec<u8>> {
    prop::collection::vec(any::<u8>(), 0..400)
}

fn with_header(header: &'static str) -> impl Strategy<Value = Vec<u8>> {
    prop::collection::vec(any::<u8>(), 0..300).prop_map(move |tail| {
        let mut bytes = header.as_bytes().to_vec();
        bytes.extend(tail);
        bytes
    })
}

#[test]
fn textgrid_parser_survives_random_and_mutated_input() {
    let mut ran = 0;
    ran += run(300, random_bytes(), InputFormat::TextGrid);
    ran += run(
        200,
        with_header("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n"),
        InputFormat::TextGrid,
    );
    ran += run(700, mutated(TEXTGRID), InputFormat::TextGrid);
    ran += run(500, mutated(TEXTGRID_SHORT), InputFormat::TextGrid);
    eprintln!("TextGrid property inputs run: {ran}");
    assert_eq!(ran, 1700);
}

#[test]
fn rhubarb_parsers_survive_random_and_mutated_input() {
    let mut ran = 0;
    for (base, format) in [
        (RHUBARB_TSV, InputFormat::RhubarbTsv),
        (RHUBARB_XML, InputFormat::RhubarbXml),
        (RHUBARB_JSON, InputFormat::RhubarbJson),
    ] {
        ran += run(150, random_bytes(), format);
        ran += run(350, mutated(base), format);
    }
    eprintln!("Rhubarb property inputs run: {ran}");
    assert_eq!(ran, 1500);
}
