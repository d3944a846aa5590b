//! The loader's limits, messages and file access, with a regression test for each
//! reproducer users found.

use std::path::{Path, PathBuf};

use mien_core::limits::{MAX_CHARACTERS, MAX_FRAMES, MAX_KEYS, MAX_PER_CHARACTER};
use mien_files::Sandbox;

use super::*;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A fresh folder for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mien-load-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `text` loaded as `t.ron` (or `t.json`) from the repository's `timelines` folder.
fn load_text(text: &str, json: bool) -> Result<Loaded, TimelineError> {
    let source = if json { "t.json" } else { "t.ron" };
    Timeline::from_text(source, text, &root().join("timelines"), Path::new(source))
}

/// The problems of a timeline that must not load, as printed.
fn problems(text: &str, json: bool) -> Vec<String> {
    match load_text(text, json) {
        Ok(_) => panic!("loaded:\n{text}"),
        Err(e) => e.problems.iter().map(ToString::to_string).collect(),
    }
}

/// A one-character timeline with `fields` added to its header.
fn with_header(fields: &str) -> String {
    format!(
        "(version: 1, {fields} characters: [(name: \"A\", tracks: [(keys: [(time_s: 0, mix: {{\"joy\": 50}})])])])"
    )
}

#[test]
fn a_duration_of_a_billion_seconds_is_over_the_limit() {
    let text = with_header("duration_s: 1e9,");
    assert_eq!(
        problems(&text, false),
        ["t.ron:1:26: duration_s 1000000000 s is over the limit of 24 hours (86400 s)"]
    );
}

#[test]
fn a_duration_of_1e30_does_not_wrap_to_zero_frames() {
    let text = with_header("duration_s: 1e30,");
    let got = problems(&text, false);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].starts_with("t.ron:1:26: duration_s 1e30 s is over the limit of 24 hours"),
        "{got:?}"
    );
    let json = r#"{"version": 1, "duration_s": 1e30, "characters": [{"name": "A"}]}"#;
    let got = problems(json, true);
    assert!(got[0].contains("over the limit of 24 hours"), "{got:?}");
    assert_eq!(
        problems(&with_header("duration_s: inf,"), false)[0],
        "t.ron:1:26: duration_s inf s is not a number of seconds ≥ 0"
    );
}

#[test]
fn the_frame_count_is_bounded_at_the_timeline_s_rate() {
    // 24 hours fit the time limit, but not at 1000 fps.
    let got = problems(&with_header("fps: 1000, duration_s: 86400,"), false);
    assert_eq!(
        got,
        [format!(
            "t.ron:1:37: duration_s 86400 s at 1000 fps makes 86400001 frames, over the limit of {MAX_FRAMES} frames (24 hours at 60 fps)"
        )]
    );
    // Without duration_s, the last key sets the length: the problem is at fps.
    let text = "(version: 1, fps: 1000, characters: [(name: \"A\", tracks: [(keys: [(time_s: 0, mix: {\"joy\": 50}), (time_s: 80000, mix: {\"joy\": 50})])])])";
    let got = problems(text, false);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].starts_with("t.ron:1:19: the timeline runs to 80000 s (its last key or voice clip), which at 1000 fps makes 80000001 frames"),
        "{got:?}"
    );
    // The longest that fits loads, and its frame count is the limit's.
    let text = with_header(&format!(
        "fps: 60, duration_s: {},",
        (MAX_FRAMES - 1) as f64 / 60.0
    ));
    let loaded = load_text(&text, false).unwrap();
    assert_eq!(loaded.timeline.frame_count() as u64, MAX_FRAMES);
    assert_eq!(
        loaded.timeline.checked_frame_count(),
        Some(MAX_FRAMES as usize)
    );
}

#[test]
fn every_time_is_finite_and_within_a_day() {
    let text = r#"(version: 1, characters: [(name: "A",
        tracks: [(keys: [(time_s: 0, mix: {"joy": 50}), (time_s: 1e30, mix: {"joy": 50})])],
        voices: [(start_s: 1e9, audio: "../assets/voices/en_greeting.wav", cues: "../assets/voices/en_greeting.TextGrid")],
        dampening: [(layer: speech, regions: ["mouth"], keys: [(time_s: 90000, gain: 1)])],
    )])"#;
    assert_eq!(
        problems(text, false),
        [
            "t.ron:2:66: keyframe time 1e30 s is over the limit of 24 hours (86400 s)",
            "t.ron:3:28: start_s 1000000000 s is over the limit of 24 hours (86400 s)",
            "t.ron:4:73: key time 90000 s is over the limit of 24 hours (86400 s)",
        ]
    );
    let got = problems(&with_header("fps: 1e6,"), false);
    assert_eq!(
        got,
        ["t.ron:1:19: fps 1000000 is not a frame rate in (0, 1000]"]
    );
}

#[test]
fn times_in_messages_are_rounded_to_the_millisecond() {
    let text = r#"(version: 1, characters: [(name: "A", tracks: [(keys: [
        (time_s: 3.9978684807256233, mix: {"joy": 50}),
        (time_s: 3.9978684807256233, mix: {"joy": 50}),
    ])])])"#;
    assert_eq!(
        problems(text, false),
        [
            "t.ron:3:18: keyframe at 3.998 s is not after the previous keyframe at 3.998 s (keyframes are in time order)"
        ]
    );
    // A voice clip past the end: the clip's end comes from its recording.
    let text = r#"(version: 1, duration_s: 1, characters: [(name: "A",
        voices: [(start_s: 0.3, audio: "../assets/voices/en_greeting.wav", cues: "../assets/voices/en_greeting.TextGrid")],
    )])"#;
    let got = problems(text, false);
    assert_eq!(got.len(), 1, "{got:?}");
    let end = got[0]
        .split("runs to ")
        .nth(1)
        .and_then(|r| r.split(" s,").next())
        .unwrap_or_else(|| panic!("{got:?}"));
    let decimals = end.split('.').nth(1).map_or(0, str::len);
    assert!(decimals <= 3, "{got:?}");
    assert!(
        got[0].ends_with("past the timeline's end at 1 s (duration_s)"),
        "{got:?}"
    );
}

/// `count` copies of `item`, comma-separated.
fn repeat(item: &str, count: usize) -> String {
    vec![item; count].join(",")
}

#[test]
fn lists_are_bounded_while_they_are_read() {
    let character = |i: usize| format!("(name: \"c{i}\")");
    let characters: Vec<String> = (0..=MAX_CHARACTERS).map(character).collect();
    let text = format!("(version: 1, characters: [{}])", characters.join(","));
    let got = problems(&text, false);
    assert_eq!(got.len(), 1);
    assert!(
        got[0].ends_with(&format!(
            "more than {MAX_CHARACTERS} characters in one timeline (the limit)"
        )),
        "{got:?}"
    );
    assert!(got[0].starts_with("t.ron:1:"), "{got:?}");

    let voices = repeat(
        "(start_s: 0, audio: \"a\", cues: \"b\")",
        MAX_PER_CHARACTER + 1,
    );
    let text = format!("(version: 1, characters: [(name: \"A\", voices: [{voices}])])");
    assert!(
        problems(&text, false)[0]
            .ends_with("more than 10000 voice clips in one character (the limit)")
    );
    let tracks = repeat("(keys: [])", MAX_PER_CHARACTER + 1);
    let text = format!(
        "{{\"version\": 1, \"characters\": [{{\"name\": \"A\", \"tracks\": [{}]}}]}}",
        repeat("{\"keys\": []}", MAX_PER_CHARACTER + 1)
    );
    assert!(problems(&text, true)[0].contains("more than 10000 tracks in one character"));
    let text = format!("(version: 1, characters: [(name: \"A\", tracks: [{tracks}])])");
    assert!(problems(&text, false)[0].contains("more than 10000 tracks in one character"));
    let envelopes = repeat(
        "(layer: both, regions: [], keys: [])",
        MAX_PER_CHARACTER + 1,
    );
    let text = format!("(version: 1, characters: [(name: \"A\", dampening: [{envelopes}])])");
    assert!(
        problems(&text, false)[0].contains("more than 10000 dampening envelopes in one character")
    );
}

#[test]
fn keys_are_bounded_while_they_are_read() {
    let keys = repeat("(time_s:0)", MAX_KEYS + 1);
    let text = format!("(version: 1, characters: [(name: \"A\", tracks: [(keys: [{keys}])])])");
    let got = problems(&text, false);
    assert_eq!(got.len(), 1);
    assert!(
        got[0].ends_with("more than 1000000 keyframes in one track (the limit)"),
        "{got:?}"
    );
}

#[test]
fn thousands_of_bad_keys_give_a_bounded_list_of_problems() {
    let keys = repeat(
        "(time_s: -1, point: (arousal: 0, valence: 0, agency: 0))",
        5000,
    );
    let text = format!("(version: 1, characters: [(name: \"A\", tracks: [(keys: [{keys}])])])");
    let got = problems(&text, false);
    assert_eq!(got.len(), MAX_PROBLEMS + 1);
    assert_eq!(
        got[MAX_PROBLEMS],
        format!(
            "t.ron: and {} more problem(s); only the first {MAX_PROBLEMS} are listed",
            5000 - MAX_PROBLEMS
        )
    );
}

/// Malformed timelines of every kind, RON and JSON.
fn malformed() -> Vec<(&'static str, bool)> {
    vec![
        ("", false),
        ("[]", false),
        ("(version: 1)", false),
        ("(version: 1, characters: 5)", false),
        ("(version: 1, characters: [5])", false),
        ("(version: 1, characters: [(name: 5)])", false),
        ("(version: 1, characters: [(name: \"A\", mood: 1)])", false),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [5])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [(keys: 5)])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [(keys: [5])])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [(keys: [(time: 1)])])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [(keys: [(time_s: 1, point: 3)])])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [(keys: [(time_s: 1, point: (x: 1))])])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [(keys: [(time_s: 1, ease: wobbly)])])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", tracks: [(keys: [Key(time_s: 1)])])])",
            false,
        ),
        ("Timeline(version: 1, characters: [])", false),
        (
            "(version: 1, blend: fancy, characters: [(name: \"A\")])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", voices: [(start_s: 0)])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", voices: [5])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", dampening: [(layer: nose)])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", dampening: [5])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", dampening: [(layer: speech, regions: [\"mouth\"], keys: [5])])])",
            false,
        ),
        (
            "(version: 1, characters: [(name: \"A\", dampening: [(layer: speech, regions: [\"mouth\"], keys: [(time_s: 0, gain: 1, x: 1)])])])",
            false,
        ),
        ("{}", true),
        ("[]", true),
        ("{\"version\": 1, \"characters\": [5]}", true),
        (
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"tracks\": [5]}]}",
            true,
        ),
        (
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"tracks\": [{\"keys\": [5]}]}]}",
            true,
        ),
        (
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"tracks\": [{\"keys\": [{\"time_s\": 0, \"point\": 5}]}]}]}",
            true,
        ),
        (
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"tracks\": [{\"keys\": [{\"time_s\": 0, \"ease\": 5}]}]}]}",
            true,
        ),
        (
            "{\"version\": 1, \"blend\": 5, \"characters\": [{\"name\": \"A\"}]}",
            true,
        ),
        (
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"voices\": [5]}]}",
            true,
        ),
        (
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"dampening\": [{\"layer\": 5}]}]}",
            true,
        ),
        (
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"dampening\": [{\"layer\": \"both\", \"regions\": [], \"keys\": [5]}]}]}",
            true,
        ),
        ("{\"version\": 1, \"characters\": {}}", true),
    ]
}

#[test]
fn no_message_names_an_internal_type() {
    for (text, json) in malformed() {
        for p in problems(text, json) {
            for name in ["Raw", "EmotionPoint", "BlendMode", "Located", "List"] {
                assert!(!p.contains(name), "`{name}` in: {p}\n(from {text})");
            }
        }
    }
    // What a keyframe was expected to be is said in words.
    let got = problems(
        "(version: 1, characters: [(name: \"A\", tracks: [(keys: [5])])])",
        false,
    );
    assert!(got[0].contains("keyframe"), "{got:?}");
}

#[test]
fn text_echoed_from_the_input_is_escaped_and_cut() {
    let evil = "\u{1b}]0;pwned\u{7}\u{1b}[2J-and-a-very-long-tail";
    let text = format!("(version: 1, characters: [(name: {evil:?}), (name: {evil:?})])");
    let got = problems(&text, false);
    assert_eq!(got.len(), 1, "{got:?}");
    assert!(
        got[0].ends_with("character `\\u{1b}]0;pwned\\u{7}\\u{1b}[2J-and-a…` is defined twice"),
        "{got:?}"
    );
    let text = format!("(version: 1, characters: [(name: \"A\", mood{evil:?}: 1)])");
    for (text, json) in [
        (text.as_str(), false),
        (
            &format!("{{\"version\": 1, \"characters\": [{{\"name\": \"A\", {evil:?}: 1}}]}}"),
            true,
        ),
        (
            &format!(
                "(version: 1, characters: [(name: \"A\", tracks: [(regions: [{evil:?}], keys: [(time_s: 0, mix: {{{evil:?}: 1}})])])])"
            ),
            false,
        ),
    ] {
        for p in problems(text, json) {
            assert!(!p.chars().any(char::is_control), "{p:?}");
        }
    }
}

#[test]
fn deep_nesting_is_a_clean_error() {
    let deep = "[".repeat(100_000);
    let cases = [
        (deep.clone(), false),
        (deep.clone(), true),
        (format!("(version: 1, characters: {deep}"), false),
        (format!("{{\"version\": 1, \"characters\": {deep}"), true),
        (
            format!(
                "(version: 1, characters: [(name: \"A\", tracks: [(keys: [(time_s: 0, mix: {{\"joy\": {deep}"
            ),
            false,
        ),
        (
            format!(
                "{{\"version\": 1, \"characters\": [{{\"name\": \"A\", \"tracks\": [{{\"keys\": [{{\"time_s\": 0, \"point\": {deep}"
            ),
            true,
        ),
        ("(".repeat(100_000), false),
        ("{\"a\":".repeat(100_000), true),
        (
            format!("(version: 1, characters: [(name: \"A\", tier: {deep}"),
            false,
        ),
        (
            format!(
                "(version: 1, characters: [(name: \"A\", voices: [(start_s: 0, audio: \"a\", cues: \"b\", tier: Some({deep}"
            ),
            false,
        ),
    ];
    for (text, json) in cases {
        let got = problems(&text, json);
        assert_eq!(got.len(), 1, "{got:?}");
        assert!(
            got[0].starts_with(if json { "t.json:1:" } else { "t.ron:1:" }),
            "{got:?}"
        );
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_as_a_cue_file_is_refused_without_hanging() {
    let dir = scratch("fifo");
    let fifo = dir.join("cues.TextGrid");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let voices = root().join("assets/voices");
    let text = format!(
        "(version: 1, characters: [(name: \"A\", voices: [(start_s: 0, audio: {:?}, cues: \"cues.TextGrid\")])])",
        voices.join("en_greeting.wav")
    );
    let got = match Timeline::from_text("t.ron", &text, &dir, Path::new("t.ron")) {
        Ok(_) => panic!("a FIFO loaded"),
        Err(e) => e.problems,
    };
    assert_eq!(got.len(), 1, "{got:?}");
    assert_eq!(
        got[0].message,
        format!(
            "cannot read the cue file `{}`: it is a FIFO (named pipe), not a regular file (mien reads only regular files)",
            shown(&fifo)
        )
    );
    // The timeline itself.
    let err = Timeline::load(&fifo).unwrap_err();
    assert!(err.to_string().contains("FIFO"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A sandbox with the demo voice line in it, and a file outside it.
fn sandbox_fixture(name: &str) -> (PathBuf, PathBuf) {
    let dir = scratch(name);
    let inside = dir.join("inside");
    std::fs::create_dir_all(inside.join("voices")).unwrap();
    for file in ["en_greeting.wav", "en_greeting.TextGrid"] {
        let from = root().join("assets/voices").join(file);
        std::fs::copy(&from, inside.join("voices").join(file)).unwrap();
        std::fs::copy(&from, dir.join(file)).unwrap();
    }
    (dir, inside)
}

#[test]
fn a_sandbox_reports_every_path_that_leaves_it() {
    let (dir, inside) = sandbox_fixture("escape");
    let outside_wav = dir.join("en_greeting.wav");
    #[cfg(unix)]
    std::os::unix::fs::symlink(
        dir.join("en_greeting.TextGrid"),
        inside.join("link.TextGrid"),
    )
    .unwrap();
    #[cfg(not(unix))]
    std::fs::copy(
        dir.join("en_greeting.TextGrid"),
        inside.join("link.TextGrid"),
    )
    .unwrap();
    let text = format!(
        r#"(version: 1,
    rules: "../rules.ron",
    mix: "/etc/mien-mix.ron",
    characters: [(name: "A",
        face: "../../face.glb",
        voices: [
            (start_s: 0, audio: {outside_wav:?}, cues: "../en_greeting.TextGrid"),
            (start_s: 5, audio: "voices/en_greeting.wav", cues: "link.TextGrid"),
        ],
    )],
)"#
    );
    let timeline = inside.join("scene.ron");
    std::fs::write(&timeline, &text).unwrap();
    let options = LoadOptions::sandboxed(Sandbox::new(&inside).unwrap());
    let err = Timeline::load_with(&timeline, &options).unwrap_err();
    let root = shown(&std::fs::canonicalize(&inside).unwrap());
    let got: Vec<(Option<(usize, usize)>, &str)> = err
        .problems
        .iter()
        .map(|p| (p.position, p.message.as_str()))
        .collect();
    let lines: Vec<usize> = got.iter().map(|(p, _)| p.map_or(0, |p| p.0)).collect();
    assert_eq!(lines, [2, 3, 5, 7, 7, 8], "{err}");
    for (_, message) in &got {
        assert!(
            message.contains(&format!("leaves the sandbox {root} (it resolves to ")),
            "{err}"
        );
    }
    assert!(got[0].1.starts_with("the rule file `"), "{err}");
    assert!(got[2].1.starts_with("the face `"), "{err}");
    assert!(got[5].1.starts_with("the cue file `"), "{err}");
    for p in &err.problems {
        assert_eq!(p.file, shown(&timeline));
    }
    // Without the sandbox only the missing files are problems.
    let err = Timeline::load(&timeline).unwrap_err();
    assert!(!err.to_string().contains("sandbox"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_sandboxed_timeline_inside_loads_and_one_outside_does_not() {
    let (dir, inside) = sandbox_fixture("inside");
    std::fs::create_dir_all(inside.join("faces")).unwrap();
    let text = r#"(version: 1, characters: [(name: "A", face: "faces/head.glb",
        voices: [(start_s: 0, audio: "voices/en_greeting.wav", cues: "voices/en_greeting.TextGrid")])])"#;
    let timeline = inside.join("scene.ron");
    std::fs::write(&timeline, text).unwrap();
    let sandbox = Sandbox::new(&inside).unwrap();
    let options = LoadOptions::sandboxed(sandbox.clone());
    let loaded = Timeline::load_with(&timeline, &options).unwrap_or_else(|e| panic!("{e}"));
    let face = loaded.timeline.characters[0].face.clone().unwrap();
    assert_eq!(face, sandbox.root().join("faces/head.glb"));
    assert_eq!(loaded.timeline.characters[0].voices.len(), 1);

    let outside = dir.join("scene.ron");
    std::fs::write(&outside, text).unwrap();
    let err = Timeline::load_with(&outside, &options).unwrap_err();
    assert_eq!(err.problems.len(), 1, "{err}");
    assert_eq!(err.problems[0].file, shown(&outside));
    assert!(
        err.problems[0].message.starts_with(&format!(
            "the timeline leaves the sandbox {}",
            shown(sandbox.root())
        )),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn live_voices_are_read_through_the_file_access() {
    let (dir, inside) = sandbox_fixture("live");
    let access = FileAccess::sandboxed(Sandbox::new(&inside).unwrap());
    let ok = Voice::from_files_with(
        &inside.join("voices/en_greeting.wav"),
        Some(&inside.join("voices/en_greeting.TextGrid")),
        &VoiceOptions::default(),
        &access,
    );
    assert!(ok.is_ok());
    let err = Voice::from_files_with(
        &dir.join("en_greeting.wav"),
        Some(&inside.join("voices/en_greeting.TextGrid")),
        &VoiceOptions::default(),
        &access,
    )
    .unwrap_err();
    assert!(err.to_string().starts_with("the audio file `"), "{err}");
    assert!(err.to_string().contains("leaves the sandbox"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

// Rule sets by name.
fn timeline_with_rules(rules: &str) -> String {
    format!(
        "(\n    version: 1,\n{rules}    characters: [(name: \"A\", tracks: [(name: \"t\", keys: [(time_s: 0, mix: {{\"disgust\": 100}})])])],\n)\n"
    )
}

fn load_ron(text: &str) -> Result<Loaded, TimelineError> {
    Timeline::from_text("t.ron", text, Path::new("."), Path::new("t.ron"))
}

#[test]
fn rules_by_name_and_the_perceptual_default() {
    let default = load_ron(&timeline_with_rules("")).unwrap().timeline;
    assert_eq!(default.rules, RuleSet::perceptual());
    let named = load_ron(&timeline_with_rules("    rules: \"arya2009\",\n"))
        .unwrap()
        .timeline;
    assert_eq!(named.rules, RuleSet::arya2009());
    let perceptual = load_ron(&timeline_with_rules("    rules: \"perceptual\",\n"))
        .unwrap()
        .timeline;
    assert_eq!(perceptual.rules, RuleSet::perceptual());
}

#[test]
fn an_unknown_name_is_a_located_problem_and_a_path_is_a_file() {
    let err = load_ron(&timeline_with_rules("    rules: \"paper\",\n")).unwrap_err();
    assert_eq!(err.problems.len(), 1, "{err}");
    let problem = &err.problems[0];
    assert_eq!(problem.position, Some((3, 13)), "{problem}");
    assert!(
        problem
            .message
            .contains("no built-in rule set is called `paper` (built in: arya2009, perceptual"),
        "{problem}"
    );
    let err = load_ron(&timeline_with_rules("    rules: \"no/such.ron\",\n")).unwrap_err();
    assert!(
        err.problems[0]
            .message
            .contains("cannot read the rule file"),
        "{err}"
    );
}

#[test]
fn gaze_tracks_load_and_their_faults_are_placed() {
    let loaded = Timeline::load(&root().join("timelines/gaze.ron")).unwrap();
    let ana = &loaded.timeline.characters[0];
    let gaze = ana.gaze.as_ref().unwrap();
    assert_eq!(gaze.seed, 1);
    assert_eq!(gaze.keys[1].target.label(), "Ben");
    // Ben stands to Ana's own left (later in the timeline), Ana to Ben's right.
    assert!(gaze.keys[1].direction.yaw_deg > 0.0);
    let ben = loaded.timeline.characters[1].gaze.as_ref().unwrap();
    assert!(ben.keys[0].direction.yaw_deg < 0.0);
    let one = |gaze: &str| {
        format!(
            "(version: 1, duration_s: 2, characters: [(name: \"A\", gaze: {gaze}), (name: \"B\")])"
        )
    };
    for (gaze, expected) in [
        (
            "(keys: [(time_s: 0, direct: 120)])",
            "direct 120 is outside 0..100",
        ),
        (
            "(keys: [(time_s: 0, target: character(\"Zed\"))])",
            "no character `Zed`",
        ),
        (
            "(keys: [(time_s: 0, target: character(\"A\"))])",
            "does not look at itself",
        ),
        (
            "(keys: [(time_s: 1), (time_s: 0.5)])",
            "not after the previous key",
        ),
        ("(keys: [])", "at least one key"),
        ("(keys: [(time_s: 0, looking: 3)])", "looking"),
        (
            "(model: \"missing.ron\", keys: [(time_s: 0)])",
            "gaze model",
        ),
    ] {
        let p = problems(&one(gaze), false);
        assert!(p.len() == 1 && p[0].contains(expected), "{gaze}: {p:?}");
        assert!(p[0].starts_with("t.ron:1:"), "{p:?}");
    }
    // A model of one's own: a copy of assets/gaze.ron with changes, or a fault in it.
    let dir = scratch("gaze-model");
    let model =
        crate::gaze::DEFAULT_GAZE_RON.replace("glance_max_deg: 15.0", "glance_max_deg: 8.0");
    std::fs::write(dir.join("calm.ron"), &model).unwrap();
    std::fs::write(
        dir.join("bad.ron"),
        model.replace("cycle_jitter: 0.45", "cycle_jitter: 2"),
    )
    .unwrap();
    let text = |file: &str| {
        format!(
            "(version: 1, duration_s: 2, characters: [(name: \"A\", gaze: (model: \"{file}\", keys: [(time_s: 0, direct: 50)]))])"
        )
    };
    let loaded = Timeline::from_text("t.ron", &text("calm.ron"), &dir, Path::new("t.ron")).unwrap();
    let gaze = loaded.timeline.characters[0].gaze.as_ref().unwrap();
    assert_eq!(gaze.model().glance_max_deg, 8.0);
    let e = Timeline::from_text("t.ron", &text("bad.ron"), &dir, Path::new("t.ron")).unwrap_err();
    assert!(e.problems[0].to_string().contains("cycle_jitter"), "{e:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}
