//! Fuzzing the viseme-map, coarticulation and audio-parameter readers with
//! byte-level mutations of the shipped files: never a panic, every error one clean
//! located line.

#[path = "../../mien-core/tests/support/mutations.rs"]
mod mutations;

use mien_speech::{
    AUDIO_FALLBACK_RON, AudioFallbackParams, COARTICULATION_RON, CoarticulationParams,
    VISEME_TARGETS_RON, VisemeMaps,
};
use mutations::{WRONG_SHAPES, apply, check_error, config, mutations};
use proptest::prelude::*;

/// The shipped viseme maps.
const MAPS: [(&str, &str); 6] = [
    (
        "arpabet.ron",
        include_str!("../../../assets/speech/arpabet.ron"),
    ),
    ("ipa.ron", include_str!("../../../assets/speech/ipa.ron")),
    (
        "polly.ron",
        include_str!("../../../assets/speech/polly.ron"),
    ),
    (
        "preston_blair.ron",
        include_str!("../../../assets/speech/preston_blair.ron"),
    ),
    (
        "rhubarb.ron",
        include_str!("../../../assets/speech/rhubarb.ron"),
    ),
    (
        "timit.ron",
        include_str!("../../../assets/speech/timit.ron"),
    ),
];

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mutated_viseme_maps_never_panic(which in 0..MAPS.len(), donor in 0..MAPS.len(), m in mutations()) {
        let (name, text) = MAPS[which];
        let text = apply(text, MAPS[donor].1, &m);
        if let Err(e) = VisemeMaps::builtin().clone().with_map_file(&text, name) {
            check_error(name, &e.to_string())?;
        }
    }

    #[test]
    fn mutated_coarticulation_files_never_panic(targets in any::<bool>(), m in mutations()) {
        let (t, c) = if targets {
            (apply(VISEME_TARGETS_RON, COARTICULATION_RON, &m), COARTICULATION_RON.to_owned())
        } else {
            (VISEME_TARGETS_RON.to_owned(), apply(COARTICULATION_RON, VISEME_TARGETS_RON, &m))
        };
        if let Err(e) = CoarticulationParams::from_ron(("targets.ron", &t), ("coart.ron", &c)) {
            check_error(if targets { "targets.ron" } else { "coart.ron" }, &e.to_string())?;
        }
    }

    #[test]
    fn mutated_audio_parameters_never_panic(m in mutations()) {
        let text = apply(AUDIO_FALLBACK_RON, COARTICULATION_RON, &m);
        if let Err(e) = AudioFallbackParams::from_ron("audio.ron", &text) {
            check_error("audio.ron", &e.to_string())?;
        }
    }
}

#[test]
fn deep_nesting_is_a_clean_error_in_every_reader() {
    let deep = "[".repeat(100_000);
    let map = format!("(version: 1, set: \"rhubarb\", symbols: {{\"A\": {deep}");
    let e = VisemeMaps::builtin()
        .clone()
        .with_map_file(&map, "deep.ron")
        .unwrap_err();
    assert_eq!(e.line, 1, "{e}");
    let e = CoarticulationParams::from_ron(("deep.ron", &deep), ("c.ron", COARTICULATION_RON))
        .unwrap_err();
    assert_eq!(e.to_string(), "deep.ron:1:1: expected opening `(`");
    let e = AudioFallbackParams::from_ron("deep.ron", &format!("(version: 1, window_s: {deep}"))
        .unwrap_err();
    assert_eq!(e.line, 1, "{e}");
}

#[test]
fn quoted_words_of_the_file_are_not_mien_s_own() {
    // A mutation once made the token `LowerRawerRaiseBottomLip`: the message quotes
    // it, and quoting the file names no Rust type; mien's own words still must not.
    check_error(
        "targets.ron",
        "targets.ron:22:92: unknown channel `LowerRawerRaiseBotto…`",
    )
    .unwrap();
    assert!(
        check_error(
            "t.ron",
            "t.ron:1:2: invalid type: map, expected struct RawMap"
        )
        .is_err()
    );
}

#[test]
fn wrong_shapes_name_no_rust_types() {
    for text in WRONG_SHAPES {
        let e = VisemeMaps::builtin()
            .clone()
            .with_map_file(text, "map.ron")
            .unwrap_err();
        check_error("map.ron", &e.to_string()).unwrap();
        let e = CoarticulationParams::from_ron(("t.ron", text), ("c.ron", COARTICULATION_RON))
            .unwrap_err();
        check_error("t.ron", &e.to_string()).unwrap();
        let e = CoarticulationParams::from_ron(("t.ron", VISEME_TARGETS_RON), ("c.ron", text))
            .unwrap_err();
        check_error("c.ron", &e.to_string()).unwrap();
        let e = AudioFallbackParams::from_ron("a.ron", text).unwrap_err();
        check_error("a.ron", &e.to_string()).unwrap();
    }
}
