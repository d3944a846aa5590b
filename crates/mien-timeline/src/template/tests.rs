//! Templates placed on real voices: the demo lines' TextGrids and the audio-only analyser.

use std::path::{Path, PathBuf};

use super::*;
use crate::timeline::Voice;
use crate::voice_build::{VoiceError, VoiceOptions};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn template(text: &str) -> Result<Template, TimelineError> {
    Template::from_text_with(
        "t.ron",
        text,
        &root(),
        Path::new("t.ron"),
        &LoadOptions::default(),
    )
}

fn problems(r: Result<Template, TimelineError>) -> Vec<String> {
    match r {
        Ok(_) => panic!("accepted"),
        Err(e) => e.problems.iter().map(ToString::to_string).collect(),
    }
}

fn demo(name: &str, cues: bool) -> Result<BuiltVoice, VoiceError> {
    let audio = root().join(format!("assets/voices/{name}.wav"));
    let grid = root().join(format!("assets/voices/{name}.TextGrid"));
    Voice::from_files(
        &audio,
        cues.then_some(grid.as_path()),
        &VoiceOptions::default(),
    )
}

const ARC: &str = r#"(
    version: 1,
    line: (start_s: 0.5, tail_s: 0.125),
    characters: [(
        name: "Mia",
        tracks: [
            (name: "warm", keys: [(at: 0.0, mix: {"joy": 0}), (at: 1.0, mix: {"joy": 100})]),
            (name: "welcome", keys: [(time_s: 0, mix: {"joy": 0}), (at_word: "welcome", mix: {"joy": 80})]),
        ],
        dampening: [(layer: speech, regions: ["mouth"], keys: [(at: 0.5, gain: 1.0)])],
    )],
)"#;

#[test]
fn keys_on_the_line_follow_each_voice() {
    let t = template(ARC).unwrap();
    assert_eq!(
        t.line_timing(),
        LineTiming {
            start_s: 0.5,
            tail_s: 0.125
        }
    );
    assert_eq!(t.track_names().collect::<Vec<_>>(), ["warm", "welcome"]);
    let voice = demo("en_greeting", true).unwrap();
    let (first, last) = voice.marks.speech.unwrap();
    let line = t.line(&voice, None).unwrap();
    assert_eq!(line.duration_s, 0.5 + voice.voice.duration_s + 0.125);
    assert_eq!(line.characters[0].voices[0].start_s, 0.5);
    let warm = &line.characters[0].tracks[0].curve;
    assert_eq!(warm.len(), 2);
    assert_eq!(warm.end_s(), Some(0.5 + last));
    let mut cursor = 0;
    let mut out = [0.0; 3];
    warm.sample(0.5 + first, &mut cursor, &mut out);
    let words = voice.marks.words.as_ref().unwrap();
    let welcome = words.iter().find(|w| w.text == "Welcome").unwrap();
    assert_eq!(
        line.characters[0].tracks[1].curve.end_s(),
        Some(0.5 + welcome.start_s)
    );
    // One arc only.
    let one = t.line(&voice, Some("warm")).unwrap();
    assert_eq!(one.characters[0].tracks.len(), 1);
    let e = t.line(&voice, Some("cold")).unwrap_err().to_string();
    assert_eq!(
        e,
        "t.ron: no track `cold` in the template (tracks: `warm`, `welcome`)"
    );
}

#[test]
fn a_word_the_line_lacks_is_placed_in_the_template() {
    let t = template(ARC).unwrap();
    let bread = demo("en_bread", true).unwrap();
    let e = t.line(&bread, None).unwrap_err().to_string();
    assert!(
        e.starts_with(
            "t.ron:8:79: no word `welcome` in the word tier of `Mia`'s voice (words: `Would`, `you`"
        ),
        "{e}"
    );
    // Without cues there is no word tier; `at` still works from the audio-only timing.
    let alone = demo("en_bread", false).unwrap();
    assert!(alone.marks.words.is_none());
    let e = t.line(&alone, None).unwrap_err().to_string();
    assert!(e.contains("needs a word tier"), "{e}");
    let line = t.line(&alone, Some("warm")).unwrap();
    assert_eq!(line.characters[0].tracks[0].curve.len(), 2);
}

#[test]
fn a_template_has_one_character_and_no_voice() {
    let two = r#"(version: 1, duration_s: 2, characters: [(name: "A"), (name: "B")])"#;
    let got = problems(template(two));
    assert_eq!(got.len(), 2, "{got:?}");
    assert!(
        got[0].starts_with("t.ron:1:26: a template's length is its line's"),
        "{got:?}"
    );
    assert!(got[1].contains("a template has one character"), "{got:?}");
    let voiced = r#"(version: 1, characters: [(name: "A", voices: [(start_s: 0, audio: "assets/voices/en_bread.wav")])])"#;
    let got = problems(template(voiced));
    assert!(got[0].contains("a template has no voice clips"), "{got:?}");
    let bad_line = r#"(version: 1, line: (start_s: -1), characters: [(name: "A")])"#;
    let got = problems(template(bad_line));
    assert_eq!(
        got,
        ["t.ron:1:30: line.start_s -1 s is not a number of seconds ≥ 0"]
    );
}

#[test]
fn bad_keys_on_the_line_are_located() {
    let text = r#"(version: 1, characters: [(name: "A", tracks: [(keys: [
        (at: 1.5, mix: {"joy": 10}),
        (time_s: 0, at: 0.5, mix: {"joy": 10}),
        (mix: {"joy": 10}),
        (at_word: " ", mix: {"joy": 10}),
    ])])])"#;
    let got = problems(template(text));
    assert_eq!(got.len(), 4, "{got:?}");
    assert!(
        got[0].starts_with("t.ron:2:14: at 1.5 is not a fraction of the line in 0..1"),
        "{got:?}"
    );
    assert!(
        got[1].starts_with("t.ron:3:25: a keyframe has one of `time_s`, `at` and `at_word`"),
        "{got:?}"
    );
    assert!(
        got[2].starts_with("t.ron:5:20: at_word names a word"),
        "{got:?}"
    );
    assert!(
        got[3].starts_with("t.ron:6:5: a keyframe needs a time"),
        "{got:?}"
    );
}

#[test]
fn a_timeline_places_keys_on_its_own_voice() {
    let text = r#"(version: 1, characters: [(name: "A",
        tracks: [(keys: [(at: 0.0, mix: {"joy": 0}), (at_word: "bread", mix: {"joy": 90})])],
        voices: [(start_s: 1.0, audio: "assets/voices/en_bread.wav", cues: "assets/voices/en_bread.TextGrid")],
    )])"#;
    let loaded = Timeline::from_text("t.ron", text, &root(), Path::new("t.ron")).unwrap();
    let c = &loaded.timeline.characters[0];
    let voice = demo("en_bread", true).unwrap();
    let bread = voice
        .marks
        .words
        .as_ref()
        .unwrap()
        .iter()
        .find(|w| w.text == "bread")
        .unwrap();
    assert_eq!(c.tracks[0].curve.end_s(), Some(1.0 + bread.start_s));
    // Without a voice, the key cannot be placed.
    let text = r#"(version: 1, characters: [(name: "A", tracks: [(keys: [(at: 0.5, mix: {"joy": 0})])])])"#;
    let e = Timeline::from_text("t.ron", text, &root(), Path::new("t.ron")).unwrap_err();
    assert_eq!(e.problems.len(), 1);
    assert_eq!(e.problems[0].position, Some((1, 61)));
    assert!(
        e.problems[0].message.contains("`A` has no voice clip"),
        "{e}"
    );
}
