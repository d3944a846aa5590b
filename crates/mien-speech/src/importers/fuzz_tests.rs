//! The fuzz harness: byte-level mutations of the real fixtures of every timing format
//! (and of audio files), random bytes, numbers swapped for huge, negative and
//! non-numeric values, and deep nesting, through [`import`] and [`decode`]. No input
//! may panic, overflow the stack or allocate without bound; errors are one located,
//! clean line; what parses stays within [`mien_core::limits`].
//!
//! Case counts are set so that the whole harness runs in a few seconds in a debug
//! build; the runner's seed is fixed (proptest's default), so runs are repeatable.

use mien_core::limits::{MAX_CUES, MAX_TIME_S};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

use crate::audio::decode;
use crate::bounds::MAX_SAMPLE_RATE_HZ;
use crate::error::ImportErrorKind;
use crate::format::InputFormat;
use crate::import::{ImportOptions, import};

macro_rules! fixture {
    ($name:literal) => {
        include_bytes!(concat!("../../../../tests/fixtures/speech/", $name)).as_slice()
    };
}

macro_rules! audio_fixture {
    ($name:literal) => {
        include_bytes!(concat!("../../tests/fixtures/audio/", $name)).as_slice()
    };
}

/// Every fixture of every timing format, with the format and a file name whose
/// extension names it (for the runs that detect the format).
fn fixtures() -> Vec<(&'static str, InputFormat, Vec<u8>)> {
    let mut all = vec![
        (
            "a.TextGrid",
            InputFormat::TextGrid,
            fixture!("line01.TextGrid"),
        ),
        (
            "b.TextGrid",
            InputFormat::TextGrid,
            fixture!("line01_short.TextGrid"),
        ),
        (
            "c.TextGrid",
            InputFormat::TextGrid,
            fixture!("line01_utf16.TextGrid"),
        ),
        (
            "d.TextGrid",
            InputFormat::TextGrid,
            fixture!("ipa.TextGrid"),
        ),
        ("a.phn", InputFormat::Timit, fixture!("sa1.phn")),
        ("a.json", InputFormat::Gentle, fixture!("the.json")),
        ("a.tsv", InputFormat::RhubarbTsv, fixture!("hi.tsv")),
        ("a.xml", InputFormat::RhubarbXml, fixture!("hi.xml")),
        ("b.json", InputFormat::RhubarbJson, fixture!("welcome.json")),
        ("a.marks", InputFormat::Polly, fixture!("mary.marks")),
        ("a.pgo", InputFormat::Papagayo, fixture!("hello.pgo")),
        ("a.dat", InputFormat::Moho, fixture!("hi.dat")),
    ]
    .into_iter()
    .map(|(name, format, bytes)| (name, format, bytes.to_vec()))
    .collect::<Vec<_>>();
    // The native form has no fixture file: it is what mien writes, so write one.
    let imported = import(fixture!("hi.tsv"), &ImportOptions::for_file("hi.tsv")).unwrap();
    let native = crate::importers::native_json(&imported.track).into_bytes();
    all.push(("c.json", InputFormat::Native, native));
    all
}

/// Values a number in a file is swapped for.
const HOSTILE_NUMBERS: [&str; 14] = [
    "99999999999",
    "1e9",
    "86400.001",
    "-1",
    "-0",
    "NaN",
    "nan",
    "inf",
    "1e308",
    "1e-320",
    "18446744073709551616",
    "999999999",
    "0.0000001",
    "\u{1b}[2J",
];

/// Openers repeated to nest deeply.
const OPENERS: [&str; 4] = ["<a>", "[", "{\"a\":", "<mouthCues>"];

/// One edit of a file's bytes.
#[derive(Debug, Clone)]
enum Mutation {
    Replace(usize, u8),
    Flip(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Duplicate(usize, usize),
    /// Copy `len` bytes from `from` to `to`.
    Splice(usize, usize, usize),
    Truncate(usize),
    /// Replace the `n`-th number (run of digits) with one of [`HOSTILE_NUMBERS`].
    Number(usize, usize),
    /// Insert one of [`OPENERS`] `count` times at a place.
    Nest(usize, usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (
            any::<usize>(),
            prop::sample::select(b"\"0123456789.-+ \t\n<>!xX/%e[]{}:,\xff\x00\x1b".to_vec())
        )
            .prop_map(|(i, b)| Mutation::Replace(i, b)),
        (any::<usize>(), 0u8..8).prop_map(|(i, bit)| Mutation::Flip(i, bit)),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..6))
            .prop_map(|(i, b)| Mutation::Insert(i, b)),
        (any::<usize>(), 1usize..40).prop_map(|(i, n)| Mutation::Delete(i, n)),
        (any::<usize>(), 1usize..80).prop_map(|(i, n)| Mutation::Duplicate(i, n)),
        (any::<usize>(), 1usize..120, any::<usize>())
            .prop_map(|(from, n, to)| Mutation::Splice(from, n, to)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), 0..HOSTILE_NUMBERS.len()).prop_map(|(n, v)| Mutation::Number(n, v)),
        (
            any::<usize>(),
            0..OPENERS.len(),
            prop_oneof![60usize..70, 100usize..3000]
        )
            .prop_map(|(i, o, n)| Mutation::Nest(i, o, n)),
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
        Mutation::Flip(i, bit) => {
            if !bytes.is_empty() {
                bytes[i % len] ^= 1 << bit;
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
        Mutation::Splice(from, n, to) => {
            let at = from % len;
            let end = (at + n).min(bytes.len());
            let copy = bytes[at.min(end)..end].to_vec();
            let to = to % (bytes.len() + 1);
            bytes.splice(to..to, copy);
        }
        Mutation::Truncate(i) => bytes.truncate(i % len),
        Mutation::Number(n, v) => {
            let mut runs = Vec::new();
            let mut i = 0;
            while i < bytes.len() {
                if bytes[i].is_ascii_digit() {
                    let start = i;
                    while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.') {
                        i += 1;
                    }
                    runs.push(start..i);
                } else {
                    i += 1;
                }
            }
            if !runs.is_empty() {
                let run = runs[n % runs.len()].clone();
                bytes.splice(run, HOSTILE_NUMBERS[*v].bytes());
            }
        }
        Mutation::Nest(i, o, n) => {
            let at = i % (bytes.len() + 1);
            let nest = OPENERS[*o].repeat(*n);
            bytes.splice(at..at, nest.into_bytes());
        }
    }
}

/// Checks an error message: one clean line, naming the file, quoting little.
fn check_message(message: &str) -> Result<(), TestCaseError> {
    prop_assert!(message.starts_with("fuzz: "), "{}", message);
    prop_assert!(
        !message.chars().any(|c| c.is_control()),
        "control characters in {:?}",
        message
    );
    prop_assert!(message.chars().count() <= 400, "long message: {}", message);
    prop_assert!(
        !message.contains("expected struct") && !message.contains("RawValue"),
        "a Rust type name in {}",
        message
    );
    Ok(())
}

/// Imports `bytes` as `format` (detected from `name` when `format` is `None`) and
/// checks the result; `Err` only on a broken property.
fn check(bytes: &[u8], name: &str, format: Option<InputFormat>) -> Result<(), TestCaseError> {
    let options = ImportOptions {
        file_name: name.into(),
        format,
        ..ImportOptions::default()
    };
    match import(bytes, &options) {
        Ok(imported) => {
            let track = &imported.track;
            prop_assert_eq!(imported.origins.len(), track.cues().len());
            prop_assert!(track.cues().first().is_none_or(|c| c.start_s == 0.0));
            prop_assert!(track.cues().len() <= 2 * MAX_CUES + 1);
            prop_assert!(track.duration_s() <= MAX_TIME_S);
            for pair in track.cues().windows(2) {
                prop_assert_eq!(pair[0].end_s, pair[1].start_s);
            }
            let mapped = crate::maps::VisemeMaps::builtin().map(&imported);
            prop_assert_eq!(mapped.track.duration_s(), track.duration_s());
            for note in &imported.notes {
                prop_assert!(!note.chars().any(|c| c.is_control()), "{:?}", note);
            }
        }
        Err(err) => {
            let whole_file = matches!(
                err.kind,
                ImportErrorKind::Refused(_)
                    | ImportErrorKind::MissingTier(_)
                    | ImportErrorKind::Encoding(_)
                    | ImportErrorKind::Timing(_)
                    | ImportErrorKind::Limit(_)
            );
            prop_assert!(err.location.is_some() || whole_file, "no place: {}", err);
            check_message(&err.to_string().replacen(name, "fuzz", 1))?;
        }
    }
    Ok(())
}

/// Runs `cases` random inputs of `strategy` through `property`, returning how many ran.
fn run<S: Strategy>(
    cases: u32,
    strategy: S,
    what: &str,
    property: impl Fn(&S::Value) -> Result<(), TestCaseError>,
) -> usize {
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    let count = std::cell::Cell::new(0usize);
    let result = runner.run(&strategy, |value| {
        count.set(count.get() + 1);
        property(&value)
    });
    if let Err(err) = result {
        panic!("{what}: {err}");
    }
    count.get()
}

fn mutated(base: Vec<u8>) -> impl Strategy<Value = Vec<u8>> {
    prop::collection::vec(mutation(), 1..6).prop_map(move |mutations| {
        let mut bytes = base.clone();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        bytes
    })
}

fn random_bytes() -> impl Strategy<Value = Vec<u8>> {
    prop::collection::vec(any::<u8>(), 0..400)
}

/// Mutated fixtures per format, read as that format.
const MUTATED_CASES: u32 = 300;
/// Mutated fixtures per format, with the format detected from the file's name.
const DETECTED_CASES: u32 = 60;
/// Random bytes per format.
const RANDOM_CASES: u32 = 60;

#[test]
fn every_timing_format_survives_mutated_and_random_input() {
    let fixtures = fixtures();
    let mut ran = 0;
    for (name, format, bytes) in &fixtures {
        // The fixture itself reads, so mutations start from a valid file.
        check(bytes, name, Some(*format)).unwrap();
        assert!(
            import(bytes, &ImportOptions::for_file(*name)).is_ok(),
            "{name}"
        );
        ran += run(
            MUTATED_CASES,
            mutated(bytes.clone()),
            name,
            |b: &Vec<u8>| check(b, "fuzz", Some(*format)),
        );
        ran += run(
            DETECTED_CASES,
            mutated(bytes.clone()),
            name,
            |b: &Vec<u8>| check(b, name, None),
        );
        ran += run(RANDOM_CASES, random_bytes(), name, |b: &Vec<u8>| {
            check(b, "fuzz", Some(*format))
        });
    }
    let per_format = (MUTATED_CASES + DETECTED_CASES + RANDOM_CASES) as usize;
    eprintln!("timing-format fuzz inputs run: {ran}");
    assert_eq!(ran, fixtures.len() * per_format);
}

/// Decodes `bytes` and checks the result.
fn check_audio(bytes: &[u8]) -> Result<(), TestCaseError> {
    match decode(bytes) {
        Ok(audio) => {
            prop_assert!(audio.sample_rate > 0 && audio.sample_rate <= MAX_SAMPLE_RATE_HZ);
            prop_assert!(audio.duration_s() <= MAX_TIME_S);
            prop_assert!(!audio.samples.is_empty());
            prop_assert!(audio.samples.iter().all(|s| s.is_finite()));
        }
        Err(err) => {
            let message = format!("fuzz: {err}");
            check_message(&message)?;
        }
    }
    Ok(())
}

/// A small mono 16-bit WAV: 0.05 s of a ramp at 8 kHz.
fn small_wav() -> Vec<u8> {
    let samples: Vec<i16> = (0..400).map(|i| (i * 80 - 16_000) as i16).collect();
    let data = (samples.len() * 2) as u32;
    let mut b = Vec::new();
    b.extend_from_slice(b"RIFF");
    b.extend_from_slice(&(36 + data).to_le_bytes());
    b.extend_from_slice(b"WAVEfmt ");
    b.extend_from_slice(&16u32.to_le_bytes());
    b.extend_from_slice(&1u16.to_le_bytes());
    b.extend_from_slice(&1u16.to_le_bytes());
    b.extend_from_slice(&8000u32.to_le_bytes());
    b.extend_from_slice(&16000u32.to_le_bytes());
    b.extend_from_slice(&2u16.to_le_bytes());
    b.extend_from_slice(&16u16.to_le_bytes());
    b.extend_from_slice(b"data");
    b.extend_from_slice(&data.to_le_bytes());
    for s in samples {
        b.extend_from_slice(&s.to_le_bytes());
    }
    b
}

/// Mutations of audio headers: the WAV's every field, and the compressed fixtures.
const WAV_CASES: u32 = 200;
const COMPRESSED_CASES: u32 = 25;

#[test]
fn audio_decoding_survives_mutated_input() {
    let wav = small_wav();
    check_audio(&wav).unwrap();
    let mut ran = run(WAV_CASES, mutated(wav), "wav", |b: &Vec<u8>| check_audio(b));
    // A header field set to a hostile 32-bit value: sizes, rates, channel counts.
    ran += run(
        WAV_CASES,
        (0usize..44, any::<u32>()),
        "wav header",
        |(at, value)| {
            let mut bytes = small_wav();
            let at = (*at).min(40);
            bytes[at..at + 4].copy_from_slice(&value.to_le_bytes());
            check_audio(&bytes)
        },
    );
    for (name, bytes) in [
        ("flac", audio_fixture!("tone440_left_48000.flac")),
        ("mp3", audio_fixture!("tone440_mono_22050.mp3")),
        ("ogg", audio_fixture!("tone440_stereo_44100.ogg")),
    ] {
        check_audio(bytes).unwrap();
        ran += run(
            COMPRESSED_CASES,
            mutated(bytes.to_vec()),
            name,
            |b: &Vec<u8>| check_audio(b),
        );
    }
    eprintln!("audio fuzz inputs run: {ran}");
    assert_eq!(ran, (2 * WAV_CASES + 3 * COMPRESSED_CASES) as usize);
}
