//! A bounded fuzz of the timeline loader: the example timelines (and a JSON twin of
//! `greeting.ron`), mutated byte by byte (flips, inserts, deletes, duplicated and
//! spliced chunks, numbers replaced by extreme ones, deep nesting), never make it
//! panic; every timeline it accepts keeps to `mien_core::limits`; every problem it
//! reports is free of control characters and of the loader's type names.
//!
//! The run is deterministic (a fixed seed) and takes a few seconds.

mod support;

use std::path::Path;

use mien_core::limits::{
    MAX_CHARACTERS, MAX_FPS, MAX_FRAMES, MAX_KEYS, MAX_PER_CHARACTER, MAX_TIME_S,
};
use mien_timeline::{Loaded, Timeline, TimelineError};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// How many mutated timelines are loaded.
const CASES: u32 = 600;

/// The JSON twin of `timelines/greeting.ron` (its keys, voice and envelope).
const GREETING_JSON: &str = r#"{
  "version": 1, "fps": 60, "duration_s": 4.5, "blend": "eu",
  "characters": [{
    "name": "Mia",
    "tracks": [{"name": "mood", "keys": [
      {"time_s": 0.0, "mix": {"joy": 30}},
      {"time_s": 1.2, "mix": {"joy": 80, "surprise": 30}, "ease": "smooth"},
      {"time_s": 2.6, "mix": {"joy": 100}, "ease": "smooth"},
      {"time_s": 4.0, "point": {"arousal": 5, "valence": 30, "agency": 5}, "ease": "cubic"}
    ]}],
    "voices": [{"start_s": 0.3, "audio": "../assets/voices/en_greeting.wav",
                "cues": "../assets/voices/en_greeting.TextGrid", "gain": 1.0}],
    "dampening": [{"layer": "speech", "regions": ["mouth"], "keys": [{"time_s": 0.0, "gain": 1.0}]}]
  }]
}"#;

/// The seeds: every example timeline, and the JSON twin.
fn seeds() -> Vec<(String, bool)> {
    let mut seeds: Vec<(String, bool)> =
        ["greeting.ron", "cutscene.ron", "dampening.ron", "gaze.ron"]
            .iter()
            .map(|name| {
                let text = std::fs::read_to_string(support::timelines().join(name)).unwrap();
                (text, false)
            })
            .collect();
    seeds.push((GREETING_JSON.to_owned(), true));
    seeds
}

/// Numbers that have broken readers before.
const EXTREME: [&str; 16] = [
    "1e30",
    "-1e30",
    "1e9",
    "1e308",
    "-1e308",
    "NaN",
    "inf",
    "-inf",
    "-1",
    "0",
    "-0",
    "86400",
    "86400.001",
    "1000.5",
    "18446744073709551616",
    "1e-320",
];

/// One change to a timeline's bytes; positions are taken modulo the length.
#[derive(Debug, Clone)]
enum Mutation {
    Flip {
        at: usize,
        bit: u8,
    },
    Insert {
        at: usize,
        bytes: Vec<u8>,
    },
    Delete {
        at: usize,
        len: usize,
    },
    Duplicate {
        at: usize,
        len: usize,
        to: usize,
    },
    Splice {
        seed: usize,
        at: usize,
        len: usize,
        to: usize,
    },
    Number {
        nth: usize,
        with: usize,
    },
    Nest {
        at: usize,
        open: u8,
        depth: usize,
    },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let at = any::<usize>();
    prop_oneof![
        1 => (at, 0u8..8).prop_map(|(at, bit)| Mutation::Flip { at, bit }),
        1 => (at, prop::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
        1 => (at, 1usize..64).prop_map(|(at, len)| Mutation::Delete { at, len }),
        1 => (at, 1usize..256, any::<usize>())
            .prop_map(|(at, len, to)| Mutation::Duplicate { at, len, to }),
        1 => (any::<usize>(), at, 1usize..256, any::<usize>())
            .prop_map(|(seed, at, len, to)| Mutation::Splice { seed, at, len, to }),
        3 => (any::<usize>(), 0..EXTREME.len()).prop_map(|(nth, with)| Mutation::Number { nth, with }),
        1 => (at, prop::sample::select(vec![b'[', b'(', b'{']), 1usize..5000)
            .prop_map(|(at, open, depth)| Mutation::Nest { at, open, depth }),
    ]
}

/// The byte ranges of the numbers in `text`.
fn numbers(text: &[u8]) -> Vec<(usize, usize)> {
    let mut found = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let starts = text[i].is_ascii_digit()
            && (i == 0 || !(text[i - 1].is_ascii_alphanumeric() || text[i - 1] == b'_'));
        if starts {
            let start = if i > 0 && text[i - 1] == b'-' {
                i - 1
            } else {
                i
            };
            let mut end = i;
            while end < text.len() && (text[end].is_ascii_digit() || text[end] == b'.') {
                end += 1;
            }
            found.push((start, end));
            i = end;
        } else {
            i += 1;
        }
    }
    found
}

fn apply(text: &mut Vec<u8>, m: &Mutation, seeds: &[(String, bool)]) {
    let len = text.len().max(1);
    match m {
        Mutation::Flip { at, bit } => {
            if !text.is_empty() {
                text[at % len] ^= 1 << bit;
            }
        }
        Mutation::Insert { at, bytes } => {
            let at = at % (text.len() + 1);
            text.splice(at..at, bytes.iter().copied());
        }
        Mutation::Delete { at, len: n } => {
            let at = at % len;
            let end = (at + n).min(text.len());
            text.drain(at.min(end)..end);
        }
        Mutation::Duplicate { at, len: n, to } => {
            let at = at % len;
            let end = (at + n).min(text.len());
            let chunk: Vec<u8> = text[at.min(end)..end].to_vec();
            let to = to % (text.len() + 1);
            text.splice(to..to, chunk);
        }
        Mutation::Splice {
            seed,
            at,
            len: n,
            to,
        } => {
            let other = seeds[seed % seeds.len()].0.as_bytes();
            let at = at % other.len();
            let end = (at + n).min(other.len());
            let to = to % (text.len() + 1);
            text.splice(to..to, other[at..end].iter().copied());
        }
        Mutation::Number { nth, with } => {
            let found = numbers(text);
            if !found.is_empty() {
                let (start, end) = found[nth % found.len()];
                text.splice(start..end, EXTREME[*with].bytes());
            }
        }
        Mutation::Nest { at, open, depth } => {
            let at = at % (text.len() + 1);
            text.splice(at..at, std::iter::repeat_n(*open, *depth));
        }
    }
}

/// Checks what the loader made of one mutated timeline.
fn check(result: &Result<Loaded, TimelineError>, text: &str) -> Result<(), TestCaseError> {
    match result {
        Ok(loaded) => {
            let t = &loaded.timeline;
            let frames = t.checked_frame_count();
            prop_assert!(
                frames.is_some(),
                "{} s at {} fps\n{text}",
                t.duration_s,
                t.fps
            );
            prop_assert!(frames.is_some_and(|n| n as u64 <= MAX_FRAMES));
            prop_assert_eq!(Some(t.frame_count()), frames);
            prop_assert!(t.duration_s.is_finite() && (0.0..=MAX_TIME_S).contains(&t.duration_s));
            prop_assert!(t.fps > 0.0 && t.fps <= MAX_FPS);
            prop_assert!(!t.characters.is_empty() && t.characters.len() <= MAX_CHARACTERS);
            for c in &t.characters {
                prop_assert!(c.tracks.len() <= MAX_PER_CHARACTER);
                prop_assert!(c.voices.len() <= MAX_PER_CHARACTER);
                prop_assert!(c.envelopes.len() <= MAX_PER_CHARACTER);
                for curve in c
                    .tracks
                    .iter()
                    .map(|t| &t.curve)
                    .chain(c.envelopes.iter().map(|e| &e.curve))
                {
                    prop_assert!(curve.len() <= MAX_KEYS);
                    prop_assert!(
                        curve
                            .end_s()
                            .is_none_or(|e| (0.0..=MAX_TIME_S).contains(&e))
                    );
                }
                for v in &c.voices {
                    prop_assert!(v.start_s >= 0.0 && v.end_s() <= MAX_TIME_S, "{text}");
                }
                prop_assert!(c.end_s() <= MAX_TIME_S);
            }
        }
        Err(e) => {
            prop_assert!(!e.problems.is_empty());
            for p in &e.problems {
                for part in [&p.file, &p.message] {
                    prop_assert!(!part.chars().any(char::is_control), "{:?}", p.to_string());
                    prop_assert!(!part.contains("Raw"), "{}\n{text}", p);
                }
            }
        }
    }
    Ok(())
}

#[test]
fn mutated_timelines_never_panic_and_keep_to_the_limits() {
    let seeds = seeds();
    let base = support::timelines();
    let scratch = std::env::temp_dir().join(format!("mien-fuzz-load-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let config = Config {
        cases: CASES,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner =
        TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha));
    let strategy = (
        0..seeds.len(),
        prop::collection::vec(mutation(), 1..4),
        // A quarter through the file system.
        prop::bool::weighted(0.25),
    );
    let started = std::time::Instant::now();
    // How many mutants loaded: the limits are tested on those.
    let loaded = std::cell::Cell::new(0u32);
    let result = runner.run(&strategy, |(seed, mutations, from_disk)| {
        let (text, json) = &seeds[seed];
        let mut bytes = text.clone().into_bytes();
        for m in &mutations {
            apply(&mut bytes, m, &seeds);
        }
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let name = if *json { "fuzz.json" } else { "fuzz.ron" };
        let result = if from_disk {
            // Through the file system, as `mien check` reads it (the files it names are
            // then looked for next to it, in a scratch folder).
            let path = scratch.join(name);
            std::fs::write(&path, &bytes).unwrap();
            let result = Timeline::load(&path);
            std::fs::remove_file(&path).unwrap();
            result
        } else {
            Timeline::from_text(name, &text, &base, Path::new(name))
        };
        if result.is_ok() {
            loaded.set(loaded.get() + 1);
        }
        check(&result, &text)
    });
    std::fs::remove_dir_all(&scratch).unwrap();
    eprintln!(
        "{CASES} mutated timelines in {:.2?}: {} loaded",
        started.elapsed(),
        loaded.get()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(
        loaded.get() > CASES / 50,
        "too few mutants loaded to test the limits"
    );
}
