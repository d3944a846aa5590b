//! Byte-level mutations of a real file for fuzzing its reader, and the checks every
//! reader's error must pass. Shared by the fuzz tests of mien-core, mien-rig and
//! mien-speech (included with `#[path]`).

use proptest::prelude::*;
use proptest::sample::Index;

/// One change to a file's bytes.
#[derive(Debug, Clone)]
pub enum Mutation {
    /// Flip one bit of one byte.
    Flip(Index, u8),
    /// Insert bytes (control characters, brackets, quotes, odd Unicode) at a place.
    Insert(Index, Vec<u8>),
    /// Delete a run of bytes.
    Delete(Index, usize),
    /// Repeat a run of bytes in place.
    Duplicate(Index, usize, usize),
    /// Put a run of another file's bytes at a place.
    Splice(Index, Index, usize),
    /// Insert an extreme number.
    Number(Index, &'static str),
    /// Insert `depth` opening brackets of one kind.
    Nest(Index, &'static str, usize),
}

const NUMBERS: &[&str] = &[
    "1e309",
    "-1e309",
    "99999999999999999999999999999",
    "-9223372036854775809",
    "18446744073709551616",
    "NaN",
    "inf",
    "-inf",
    "0x7fffffffffffffffff",
    "1e-400",
    "-0",
    "4.9e-324",
];

const OPENERS: &[&str] = &["[", "(", "{", "(a:", "{\"a\":", "Some("];

fn chunk() -> impl Strategy<Value = Vec<u8>> {
    let interesting = prop::sample::select(vec![
        b"\x00".to_vec(),
        b"\x1b[31m".to_vec(),
        b"\r\n".to_vec(),
        b"\x7f".to_vec(),
        "\u{202e}".as_bytes().to_vec(),
        "\u{9b}".as_bytes().to_vec(),
        b"\xff\xfe".to_vec(),
        b"\"".to_vec(),
        b"(".to_vec(),
        b")".to_vec(),
        b"[".to_vec(),
        b"]".to_vec(),
        b",".to_vec(),
        b":".to_vec(),
        b"/*".to_vec(),
        b"//".to_vec(),
        b"r#".to_vec(),
        b"#![enable(unwrap_newtypes)]".to_vec(),
    ]);
    prop_oneof![interesting, prop::collection::vec(any::<u8>(), 1..16)]
}

/// Any one mutation.
pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<Index>(), 0u8..8).prop_map(|(i, b)| Mutation::Flip(i, b)),
        (any::<Index>(), chunk()).prop_map(|(i, c)| Mutation::Insert(i, c)),
        (any::<Index>(), 1usize..64).prop_map(|(i, n)| Mutation::Delete(i, n)),
        (any::<Index>(), 1usize..64, 1usize..8).prop_map(|(i, n, k)| Mutation::Duplicate(i, n, k)),
        (any::<Index>(), any::<Index>(), 1usize..256)
            .prop_map(|(i, j, n)| Mutation::Splice(i, j, n)),
        (any::<Index>(), prop::sample::select(NUMBERS)).prop_map(|(i, n)| Mutation::Number(i, n)),
        (any::<Index>(), prop::sample::select(OPENERS), 1usize..5_000)
            .prop_map(|(i, o, d)| Mutation::Nest(i, o, d)),
    ]
}

/// A few mutations in a row.
pub fn mutations() -> impl Strategy<Value = Vec<Mutation>> {
    prop::collection::vec(mutation(), 1..5)
}

/// `original` with `mutations` applied; `donor` gives the spliced bytes. The result
/// is read as text the way the readers' callers do (invalid UTF-8 replaced).
pub fn apply(original: &str, donor: &str, mutations: &[Mutation]) -> String {
    let mut bytes = original.as_bytes().to_vec();
    let donor = donor.as_bytes();
    for m in mutations {
        let at = |i: &Index, len: usize| if len == 0 { 0 } else { i.index(len + 1) };
        match m {
            Mutation::Flip(i, bit) => {
                if !bytes.is_empty() {
                    let p = i.index(bytes.len());
                    bytes[p] ^= 1 << bit;
                }
            }
            Mutation::Insert(i, c) => {
                let p = at(i, bytes.len());
                bytes.splice(p..p, c.iter().copied());
            }
            Mutation::Delete(i, n) => {
                let p = at(i, bytes.len());
                let end = (p + n).min(bytes.len());
                bytes.drain(p..end);
            }
            Mutation::Duplicate(i, n, k) => {
                let p = at(i, bytes.len());
                let end = (p + n).min(bytes.len());
                let run: Vec<u8> = bytes[p..end].to_vec();
                for _ in 0..*k {
                    bytes.splice(end..end, run.iter().copied());
                }
            }
            Mutation::Splice(i, j, n) => {
                let p = at(i, bytes.len());
                let q = at(j, donor.len());
                let end = (q + n).min(donor.len());
                bytes.splice(p..p, donor[q..end].iter().copied());
            }
            Mutation::Number(i, n) => {
                let p = at(i, bytes.len());
                bytes.splice(p..p, n.bytes());
            }
            Mutation::Nest(i, o, d) => {
                let p = at(i, bytes.len());
                bytes.splice(p..p, o.repeat(*d).into_bytes());
            }
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

/// Checks a reader's error as printed: one line `file:line:column: message`, no
/// control characters, no Rust type names.
pub fn check_error(file: &str, printed: &str) -> Result<(), TestCaseError> {
    prop_assert!(
        !printed.chars().any(char::is_control),
        "a control character in: {printed:?}"
    );
    let rest = printed.strip_prefix(file).and_then(|r| r.strip_prefix(':'));
    prop_assert!(rest.is_some(), "not `{file}:…`: {printed}");
    let mut parts = rest.unwrap_or_default().splitn(3, ':');
    let line = parts.next().unwrap_or_default();
    let column = parts.next().unwrap_or_default();
    let message = parts.next().unwrap_or_default();
    for n in [line, column] {
        prop_assert!(
            n.parse::<usize>().is_ok_and(|n| n >= 1),
            "not a 1-based line and column: {printed}"
        );
    }
    prop_assert!(
        message.starts_with(' ') && message.trim().len() > 1,
        "no message: {printed}"
    );
    // What the file itself says is quoted in backticks (`LowerRawerRaiseBotto…`, a
    // token the mutation made): only mien's own words must name no Rust type.
    let own: String = message.split('`').step_by(2).collect::<Vec<_>>().join("``");
    for internal in [
        "Raw", "struct ", "enum ", "f64", "u32", "u64", "usize", "ron::", "serde",
    ] {
        prop_assert!(!own.contains(internal), "`{internal}` in: {printed}");
    }
    Ok(())
}

/// The proptest settings of every reader's fuzz test: few cases, so that all of
/// them together run in a few seconds.
pub fn config() -> ProptestConfig {
    ProptestConfig {
        cases: 128,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// Files of the wrong shape: the top value, a field's value, a struct name.
pub const WRONG_SHAPES: &[&str] = &[
    "3",
    "[]",
    "\"text\"",
    "()",
    "Name(version: 1)",
    "(version: 1, colour: 3)",
    "(version: [])",
    "(version: 1, version: 1)",
];
