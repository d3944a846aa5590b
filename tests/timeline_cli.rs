//! End-to-end tests of `mien check` and `mien play` on the example timelines and on
//! malformed ones.

mod support;

use support::{mien, root, scratch, stderr};

use std::path::Path;

fn timeline(name: &str) -> String {
    root().join("timelines").join(name).display().to_string()
}

#[test]
fn the_example_timelines_check() {
    for name in ["greeting.ron", "cutscene.ron", "dampening.ron"] {
        let out = mien(&["check", &timeline(name)]);
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains(": ok:"), "{text}");
    }
}

#[test]
fn play_writes_every_frame_identically_twice() {
    let out = mien(&["play", &timeline("greeting.ron")]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "time");
    for column in [
        "OpenCloseJaw",
        "LipAperture",
        "viseme.PP",
        "track.mood.arousal",
        "track.mood.rule:valence.LowerRaiseMouthCorner.PL",
    ] {
        assert!(header.contains(&column), "{column}");
    }
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 271, "4.5 s at 60 fps: frames 0..=270");
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row[0], i as f64 / 60.0);
        assert_eq!(row.len(), header.len());
    }
    let aperture = header.iter().position(|h| *h == "LipAperture").unwrap();
    assert!(
        rows.iter().any(|r| r[aperture] > 10.0),
        "the line moves the mouth"
    );
    assert_eq!(
        mien(&["play", &timeline("greeting.ron")]).stdout,
        out.stdout,
        "byte-identical runs"
    );
}

#[test]
fn play_json_to_a_file_at_30_fps_and_characters() {
    let dir = scratch("json");
    let file = dir.join("frames.json");
    let f = file.display().to_string();
    let out = mien(&[
        "play",
        &timeline("dampening.ron"),
        "--format",
        "json",
        "--out",
        &f,
        "--fps",
        "30",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(out.stdout.is_empty());
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&file).unwrap()).unwrap();
    assert_eq!(v["version"], 1);
    assert_eq!(v["fps"], 30.0);
    assert_eq!(v["frames"].as_array().unwrap().len(), 511);
    assert!(v["frames"][100]["tracks"][0]["rules"]["valence.LowerRaiseMouthCorner.PL"].is_number());
    // The file exists now: not replaced without --force.
    let again = mien(&[
        "play",
        &timeline("dampening.ron"),
        "--format",
        "json",
        "--out",
        &f,
    ]);
    assert_eq!(again.status.code(), Some(2));
    assert!(stderr(&again).contains("--force"), "{}", stderr(&again));
    assert!(
        mien(&["play", &timeline("dampening.ron"), "--out", &f, "--force"])
            .status
            .success()
    );

    let ben = mien(&["play", &timeline("cutscene.ron"), "--character", "Ben"]);
    assert!(ben.status.success());
    assert!(
        String::from_utf8(ben.stdout)
            .unwrap()
            .lines()
            .next()
            .unwrap()
            .contains("track.reaction.arousal")
    );
    let nobody = mien(&["play", &timeline("cutscene.ron"), "--character", "Carl"]);
    assert_eq!(nobody.status.code(), Some(2));
    assert!(
        stderr(&nobody).contains("it has: Ana, Ben"),
        "{}",
        stderr(&nobody)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_dampening_timeline_quiets_the_mouth_step_by_step() {
    let out = mien(&["play", &timeline("dampening.ron")]);
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let jaw = header.iter().position(|h| *h == "OpenCloseJaw").unwrap();
    let aperture = header.iter().position(|h| *h == "LipAperture").unwrap();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let peak = |from: f64, to: f64| {
        rows.iter()
            .filter(|r| r[0] >= from && r[0] < to)
            .map(|r| -r[jaw])
            .fold(f64::MIN, f64::max)
    };
    let expression_jaw = -rows[0][jaw];
    let speech_peaks: Vec<f64> = [(0.0, 4.2), (4.2, 8.4), (8.4, 12.6), (12.6, 17.0)]
        .iter()
        .map(|&(a, b)| peak(a, b) - expression_jaw)
        .collect();
    for (k, gain) in [1.0, 0.75, 0.5, 0.25].iter().enumerate() {
        let ratio = speech_peaks[k] / speech_peaks[0];
        assert!(
            (ratio - gain).abs() <= 0.05 * gain,
            "clip {k}: {ratio} vs {gain}"
        );
    }
    // Every repetition still closes the lips.
    for (a, b) in [(0.0, 4.2), (4.2, 8.4), (8.4, 12.6), (12.6, 17.0)] {
        let closures = rows
            .iter()
            .filter(|r| r[0] >= a + 0.3 && r[0] < b - 0.3)
            .filter(|r| r[aperture] == 0.0)
            .count();
        assert!(closures > 3, "{a}..{b}: {closures}");
    }
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

#[test]
fn malformed_timelines_report_every_problem_with_line_and_column() {
    let dir = scratch("malformed");
    let voices = root().join("assets/voices").display().to_string();
    let text = format!(
        r#"(
    version: 1,
    duration_s: 2.0,
    characters: [
        (
            name: "Mia",
            tracks: [
                (regions: ["mouths"], keys: [
                    (time_s: 1.0, mix: {{"joyy": 50}}),
                    (time_s: 0.5, mix: {{"joy": 50}}),
                ]),
            ],
            voices: [
                (start_s: 0.5, audio: "{voices}/en_greeting.wav", cues: "{voices}/en_greeting.TextGrid"),
                (start_s: 0.0, audio: "missing.wav", cues: "missing.TextGrid"),
            ],
        ),
    ],
)
"#
    );
    let path = write(&dir, "bad.ron", &text);
    let out = mien(&["check", &path]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    let lines: Vec<&str> = err.lines().collect();
    let expect = [
        (8, "unknown region `mouths`"),
        (9, "unknown emotion `joyy`"),
        (10, "not after the previous keyframe"),
        (14, "past the timeline's end"),
        (15, "cannot read the audio file"),
        (15, "cannot read the cue file"),
    ];
    for (line, needle) in expect {
        let found = lines
            .iter()
            .find(|l| l.contains(needle))
            .unwrap_or_else(|| panic!("`{needle}` in:\n{err}"));
        assert!(found.starts_with("mien: error: "), "{found}");
        assert!(
            found.contains(&format!("bad.ron:{line}:")),
            "line {line}: {found}"
        );
    }
    assert_eq!(lines.len(), expect.len(), "{err}");
    assert!(out.stdout.is_empty());

    for (name, text, needle) in [
        (
            "syntax.ron",
            "(version: 1, characters: [(name: \"A\" tracks: [])])",
            "syntax.ron:1:",
        ),
        (
            "field.ron",
            "(version: 1, characters: [(name: \"A\", mood: [])])",
            "mood",
        ),
        ("empty.ron", "", "empty.ron:1:"),
        ("binary.ron", "\u{0}\u{1}\u{2}", "binary.ron:1:"),
        (
            "version.ron",
            "(version: 2, characters: [(name: \"A\")])",
            "version 2",
        ),
        (
            "json.json",
            "{\"version\": 1, \"characters\": [{\"name\": \"A\", \"tracks\": [{\"keys\": [{\"time_s\": -1, \"point\": {\"arousal\": 0, \"valence\": 0, \"agency\": 0}}]}]}]}",
            "json.json:1:",
        ),
    ] {
        let path = write(&dir, name, text);
        let out = mien(&["check", &path]);
        assert_eq!(out.status.code(), Some(2), "{name}: {}", stderr(&out));
        assert!(
            stderr(&out).contains(needle),
            "{name}: `{needle}` not in {}",
            stderr(&out)
        );
        let play = mien(&["play", &path]);
        assert_eq!(play.status.code(), Some(2));
    }
    let out = mien(&["check", "/no/such/timeline.ron"]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_json_timeline_plays_like_its_ron_twin() {
    let dir = scratch("json-twin");
    let json = r#"{"version": 1, "fps": 30, "duration_s": 1.0, "characters": [{"name": "A", "tracks": [{"keys": [
        {"time_s": 0.0, "mix": {"joy": 20}}, {"time_s": 1.0, "point": {"arousal": 40, "valence": -30, "agency": 10}, "ease": "smooth"}]}]}]}"#;
    let ron = r#"(version: 1, fps: 30, duration_s: 1.0, characters: [(name: "A", tracks: [(keys: [
        (time_s: 0.0, mix: {"joy": 20}), (time_s: 1.0, point: (arousal: 40, valence: -30, agency: 10), ease: smooth)])])])"#;
    let a = write(&dir, "twin.json", json);
    let b = write(&dir, "twin.ron", ron);
    let (out_a, out_b) = (mien(&["play", &a]), mien(&["play", &b]));
    assert!(out_a.status.success(), "{}", stderr(&out_a));
    assert!(out_b.status.success(), "{}", stderr(&out_b));
    assert_eq!(out_a.stdout, out_b.stdout);
    assert_eq!(String::from_utf8(out_a.stdout).unwrap().lines().count(), 32);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn rules_on_the_command_line_replace_the_timelines() {
    let six = timeline("six-emotions.ron");
    let default = mien(&["play", &six]);
    assert!(default.status.success(), "{}", stderr(&default));
    let named = mien(&["play", &six, "--rules", "perceptual"]);
    assert_eq!(named.stdout, default.stdout, "perceptual is the default");
    let paper = mien(&["play", &six, "--rules", "arya2009"]);
    assert!(paper.status.success(), "{}", stderr(&paper));
    assert_ne!(
        paper.stdout, default.stdout,
        "the paper's set moves the face otherwise"
    );
    let rule_file = root()
        .join("assets/rules/arya2009.ron")
        .display()
        .to_string();
    let from_file = mien(&["play", &six, "--rules", &rule_file]);
    assert_eq!(
        from_file.stdout, paper.stdout,
        "the file is the built-in set"
    );
    for command in ["play", "check", "bake", "render"] {
        let out = mien(&[command, &six, "--rules", "paper"]);
        assert_eq!(out.status.code(), Some(2), "{command}");
        assert!(
            stderr(&out).contains("built in: arya2009, perceptual"),
            "{command}: {}",
            stderr(&out)
        );
    }
}
