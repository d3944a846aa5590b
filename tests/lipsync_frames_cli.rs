//! End-to-end tests of `mien lipsync` frames: cue-driven and audio-only, every output format.

mod support;

use support::{mien, root, voice};

use std::path::Path;
use std::process::Output;

fn ok(args: &[&str]) -> Output {
    let out = mien(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The CSV as a header and rows of numbers.
fn csv(out: &Output) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = String::from_utf8(out.stdout.clone()).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("numeric")).collect())
        .collect();
    (header, rows)
}

#[test]
fn csv_frames_of_a_demo_line() {
    let out = ok(&[
        "lipsync",
        "--phonemes",
        &voice("en_greeting.TextGrid"),
        "--audio",
        &voice("en_greeting.wav"),
        "--format",
        "table",
    ]);
    let table = String::from_utf8(out.stdout).unwrap();
    assert!(
        table.starts_with("222 frames at 60 fps (from the cues)"),
        "{table}"
    );
    // Frames default to CSV (`mien lipsync … > mouth.csv`).
    let default = ok(&[
        "lipsync",
        "--phonemes",
        &voice("en_greeting.TextGrid"),
        "--audio",
        &voice("en_greeting.wav"),
    ]);
    assert!(
        String::from_utf8(default.stdout.clone())
            .unwrap()
            .starts_with("time,OpenCloseJaw,")
    );

    let out = ok(&[
        "lipsync",
        "--phonemes",
        &voice("en_greeting.TextGrid"),
        "--audio",
        &voice("en_greeting.wav"),
        "--format",
        "csv",
    ]);
    assert_eq!(out.stdout, default.stdout);
    let (header, rows) = csv(&out);
    assert_eq!(header[0], "time");
    assert_eq!(header.last().unwrap(), "LipAperture");
    assert_eq!(
        &header[1..header.len() - 1],
        [
            "OpenCloseJaw",
            "LowerRaiseTopLip",
            "LowerRaiseBottomLip",
            "PushPullTopLip",
            "PushPullBottomLip",
            "PressLips",
            "StretchMouthCornerLeft",
            "StretchMouthCornerRight",
            "LowerRaiseMouthCornerLeft",
            "LowerRaiseMouthCornerRight",
            "RaiseChin"
        ]
    );
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row[0], i as f64 / 60.0, "frame {i} at i / fps");
        assert_eq!(row.len(), header.len());
    }
    let aperture = header.len() - 1;

    // Every p/b/m of the viseme track closes the lips on one of its frames.
    let out = ok(&[
        "lipsync",
        "--phonemes",
        &voice("en_greeting.TextGrid"),
        "--visemes",
        "--format",
        "json",
    ]);
    let visemes: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    let closures: Vec<(f64, f64)> = visemes
        .iter()
        .filter(|v| v["viseme"] == "PP")
        .map(|v| (v["start"].as_f64().unwrap(), v["end"].as_f64().unwrap()))
        .collect();
    assert!(closures.len() >= 3);
    for (start, end) in closures {
        let closed = rows
            .iter()
            .filter(|r| r[0] >= start && r[0] <= end)
            .any(|r| r[aperture] == 0.0);
        assert!(closed, "lips open through the p/b/m at {start}..{end}");
    }
    assert!(
        rows.iter().any(|r| r[aperture] > 15.0),
        "the vowels open the mouth"
    );
}

#[test]
fn json_frames_at_30_fps_and_identical_runs() {
    let args = [
        "lipsync",
        "--phonemes",
        &voice("es_greeting.TextGrid"),
        "--format",
        "json",
        "--fps",
        "30",
    ];
    let out = ok(&args);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["version"], 1);
    assert_eq!(v["fps"], 30.0);
    assert_eq!(v["source"], "cues");
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames[3]["time"], 0.1);
    assert!(frames[0]["channels"]["OpenCloseJaw"].is_number());
    let weights: f64 = frames[40]["visemes"]
        .as_object()
        .unwrap()
        .values()
        .map(|w| w.as_f64().unwrap())
        .sum();
    assert!((weights - 1.0).abs() < 1e-9);
    assert_eq!(
        ok(&args).stdout,
        out.stdout,
        "two runs give byte-identical output"
    );
}

#[test]
fn loudness_scales_only_the_jaw() {
    let base = [
        "lipsync",
        "--phonemes",
        &voice("de_bread.TextGrid"),
        "--audio",
        &voice("de_bread.wav"),
        "--format",
        "csv",
    ];
    let (header, plain) = csv(&ok(&base));
    let mut with = base.to_vec();
    with.push("--loudness-jaw");
    let (_, scaled) = csv(&ok(&with));
    let jaw = header.iter().position(|h| h == "OpenCloseJaw").unwrap();
    let top = header.iter().position(|h| h == "LowerRaiseTopLip").unwrap();
    assert!(plain.iter().zip(&scaled).any(|(a, b)| a[jaw] != b[jaw]));
    assert!(
        plain
            .iter()
            .zip(&scaled)
            .all(|(a, b)| a[top] == b[top] && b[jaw].abs() <= a[jaw].abs() + 1e-12)
    );
}

#[test]
fn the_audio_only_fallback_says_so_and_rests_in_silence() {
    let out = ok(&[
        "lipsync",
        "--audio",
        &voice("en_bread.wav"),
        "--format",
        "csv",
    ]);
    let note = String::from_utf8(out.stderr.clone()).unwrap();
    assert!(note.contains("audio-only fallback"), "{note}");
    let (header, rows) = csv(&out);
    let aperture = header.len() - 1;
    // The demo lines start with 0.25 s of silence.
    assert!(
        rows.iter()
            .take(10)
            .all(|r| r.iter().skip(1).all(|v| *v == 0.0))
    );
    assert!(rows.iter().filter(|r| r[aperture] > 5.0).count() > rows.len() / 4);
    let help = String::from_utf8(ok(&["lipsync", "--help"]).stdout).unwrap();
    assert!(help.contains("AUDIO-ONLY FALLBACK"), "{help}");
}

#[test]
fn every_audio_format_decodes_and_bad_audio_is_exit_2() {
    let fixtures = root().join("crates/mien-speech/tests/fixtures/audio");
    let mut formats = 0;
    for entry in std::fs::read_dir(&fixtures).unwrap() {
        let path = entry.unwrap().path();
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if !["mp3", "ogg", "flac", "wav", "m4a", "aiff", "caf"].contains(&ext) {
            continue;
        }
        formats += 1;
        let out = ok(&[
            "lipsync",
            "--audio",
            &path.display().to_string(),
            "--format",
            "csv",
        ]);
        let (_, rows) = csv(&out);
        // 0.25 s and more at the default 60 fps.
        assert!(rows.len() > 14, "{}", path.display());
        // Cut in half: a clear error.
        let bytes = std::fs::read(&path).unwrap();
        let cut = std::env::temp_dir().join(format!("mien-cut-{}.{ext}", std::process::id()));
        std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
        let out = mien(&["lipsync", "--audio", &cut.display().to_string()]);
        assert_eq!(out.status.code(), Some(2), "{}", path.display());
        let _ = std::fs::remove_file(&cut);
    }
    assert!(
        formats >= 7,
        "MP3, Ogg Vorbis, FLAC, two M4A, AIFF and CAF fixtures"
    );
    // Opus (in Ogg and in WebM) is refused with what to do instead.
    for name in ["tone440_mono_48000.opus", "tone440_mono_48000.webm"] {
        let path = fixtures.join(name).display().to_string();
        let out = mien(&["lipsync", "--audio", &path]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains("Opus") && err.contains("ffmpeg -i"), "{err}");
    }
    let not_audio = root().join("README.md");
    let out = mien(&["lipsync", "--audio", &not_audio.display().to_string()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("mien: error:") && err.contains("cannot read as audio"),
        "{err}"
    );
    let out = mien(&[
        "lipsync",
        "--audio",
        &Path::new("/no/such.wav").display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let out = mien(&["lipsync"]);
    assert_eq!(out.status.code(), Some(2));
}
