//! End-to-end tests of audio-only lip-sync beyond frames: the analyser's result saved
//! as a cue file and read back, viseme tracks without cues, flags that do not apply,
//! voices in timelines with only a recording, and cue files that run past their audio.

mod support;

use support::{mien, root, scratch, stderr, stdout, voice};

#[test]
fn the_audio_only_track_round_trips_as_a_cue_file() {
    let dir = scratch("audio-only-cues");
    let wav = voice("en_bread.wav");
    let out = mien(&["lipsync", "--audio", &wav, "--cues", "--format", "json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(doc["version"], 1);
    assert_eq!(doc["set"], "viseme");
    // The schema shipped for the format allows exactly these fields and sets.
    let schema: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root().join("assets/speech/cues.schema.json")).unwrap(),
    )
    .unwrap();
    let sets = schema["properties"]["set"]["enum"].as_array().unwrap();
    assert!(sets.contains(&doc["set"]));
    let cues = doc["cues"].as_array().unwrap();
    assert!(cues.len() > 5, "the line has several mouth shapes");
    assert!(cues.iter().any(|c| c["symbol"] != ""), "and speech");
    let file = dir.join("bread.json");
    std::fs::write(&file, &out.stdout).unwrap();
    // Read back through --phonemes: the same viseme track as audio-only --visemes.
    let from_file = mien(&[
        "lipsync",
        "--phonemes",
        &file.display().to_string(),
        "--visemes",
        "--format",
        "json",
    ]);
    assert!(from_file.status.success(), "{}", stderr(&from_file));
    let direct = mien(&["lipsync", "--audio", &wav, "--visemes", "--format", "json"]);
    assert!(direct.status.success(), "{}", stderr(&direct));
    assert_eq!(stdout(&from_file), stdout(&direct));
    // Byte-identical run to run.
    let again = mien(&["lipsync", "--audio", &wav, "--cues", "--format", "json"]);
    assert_eq!(again.stdout, out.stdout);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_flag_that_does_not_apply_is_an_error() {
    let wav = voice("en_bread.wav");
    let grid = voice("en_bread.TextGrid");
    for (args, flag) in [
        (
            vec!["lipsync", "--audio", &wav, "--tier", "phones"],
            "--tier",
        ),
        (vec!["lipsync", "--audio", &wav, "--strict"], "--strict"),
        (
            vec!["lipsync", "--audio", &wav, "--loudness-jaw"],
            "--loudness-jaw",
        ),
        (
            vec!["lipsync", "--audio", &wav, "--trim-cues"],
            "--trim-cues",
        ),
        (
            vec![
                "lipsync",
                "--phonemes",
                &grid,
                "--visemes",
                "--audio",
                &wav,
                "--loudness-jaw",
            ],
            "--loudness-jaw",
        ),
        (
            vec![
                "lipsync",
                "--phonemes",
                &grid,
                "--audio",
                &wav,
                "--audio-fallback",
                "any.ron",
            ],
            "--audio-fallback",
        ),
    ] {
        let out = mien(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = stderr(&out);
        assert!(
            err.contains(&format!("{flag} does not apply")),
            "{args:?}: {err}"
        );
        assert!(out.stdout.is_empty());
    }
}

#[test]
fn the_analysis_parameters_can_be_given_as_a_file() {
    let dir = scratch("audio-fallback-file");
    let wav = voice("en_bread.wav");
    let shipped = std::fs::read_to_string(root().join("assets/speech/audio_fallback.ron")).unwrap();
    let track = |file: Option<&std::path::Path>| {
        let mut args = vec![
            "lipsync".to_owned(),
            "--audio".to_owned(),
            wav.clone(),
            "--visemes".to_owned(),
        ];
        if let Some(f) = file {
            args.extend(["--audio-fallback".to_owned(), f.display().to_string()]);
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        mien(&args)
    };
    let builtin = track(None);
    assert!(builtin.status.success(), "{}", stderr(&builtin));
    // A copy of the shipped file gives the built-in track ...
    let copy = dir.join("copy.ron");
    std::fs::write(&copy, &shipped).unwrap();
    let same = track(Some(&copy));
    assert!(same.status.success(), "{}", stderr(&same));
    assert_eq!(same.stdout, builtin.stdout);
    // ... an edited one another (the gate opening far lower: more of the line speaks) ...
    let edited = dir.join("edited.ron");
    let open = "open_below_reference_db: 28.0,";
    assert!(shipped.contains(open));
    std::fs::write(
        &edited,
        shipped.replace(open, "open_below_reference_db: 5.0,"),
    )
    .unwrap();
    let other = track(Some(&edited));
    assert!(other.status.success(), "{}", stderr(&other));
    assert_ne!(other.stdout, builtin.stdout);
    // ... and a bad value is an error at its line and column, exit 2, nothing printed.
    let bad = dir.join("bad.ron");
    let window = "window_s: 0.03,";
    let line = shipped.lines().position(|l| l.contains(window)).unwrap() + 1;
    std::fs::write(&bad, shipped.replace(window, "window_s: -1.0,")).unwrap();
    let refused = track(Some(&bad));
    assert_eq!(refused.status.code(), Some(2));
    assert!(refused.stdout.is_empty());
    let err = stderr(&refused);
    assert!(err.contains(&format!("bad.ron:{line}:")), "{err}");
}

#[test]
fn a_timeline_voice_with_only_audio_checks_plays_and_bakes() {
    let dir = scratch("audio-only-timeline");
    let timeline = dir.join("line.ron");
    std::fs::write(
        &timeline,
        format!(
            r#"(version: 1, fps: 30, duration_s: 2.5, characters: [(name: "Mia",
                tracks: [(keys: [(time_s: 0, mix: {{"joy": 60}})])],
                voices: [(start_s: 0.0, audio: "{}")])])"#,
            voice("en_bread.wav")
        ),
    )
    .unwrap();
    let t = timeline.display().to_string();
    let check = mien(&["check", &t]);
    assert!(check.status.success(), "{}", stderr(&check));
    assert!(
        stdout(&check).contains("timed by the audio-only analyser"),
        "{}",
        stdout(&check)
    );
    let play = mien(&["play", &t]);
    assert!(play.status.success(), "{}", stderr(&play));
    let text = stdout(&play);
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let jaw = header.iter().position(|h| *h == "OpenCloseJaw").unwrap();
    let open = text
        .lines()
        .skip(1)
        .filter(|row| row.split(',').nth(jaw).unwrap().parse::<f64>().unwrap() < -5.0)
        .count();
    assert!(
        open > 10,
        "the mouth moves with the recording ({open} open frames)"
    );
    let bake = mien(&["bake", &t, "--out", &dir.join("out").display().to_string()]);
    assert!(bake.status.success(), "{}", stderr(&bake));
    assert!(dir.join("out/animation.glb").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn cues_past_their_audio_are_refused_or_trimmed() {
    let dir = scratch("audio-only-trim");
    // en_bread.wav lasts 2.4 s; these cues run to 3 s.
    let tsv = dir.join("long.tsv");
    std::fs::write(&tsv, "0.00\tX\n0.50\tB\n1.20\tC\n2.00\tA\n3.00\tX\n").unwrap();
    let (t, wav) = (tsv.display().to_string(), voice("en_bread.wav"));
    let refused = mien(&["lipsync", "--phonemes", &t, "--audio", &wav]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(
        stderr(&refused).contains("--trim-cues"),
        "{}",
        stderr(&refused)
    );
    let trimmed = mien(&[
        "lipsync",
        "--phonemes",
        &t,
        "--audio",
        &wav,
        "--trim-cues",
        "--visemes",
        "--format",
        "json",
    ]);
    assert!(trimmed.status.success(), "{}", stderr(&trimmed));
    let rows: serde_json::Value = serde_json::from_slice(&trimmed.stdout).unwrap();
    let end = rows.as_array().unwrap().last().unwrap()["end"]
        .as_f64()
        .unwrap();
    assert!(end <= 2.41, "the track ends with the audio: {end}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_timeline_voice_and_a_batch_of_lines_take_their_own_analysis_file() {
    let dir = scratch("audio-fallback-timeline");
    let shipped = std::fs::read_to_string(root().join("assets/speech/audio_fallback.ron")).unwrap();
    // A gate nothing this quiet opens: the mouth stays shut.
    let floor = "floor_dbfs: -90.0,";
    assert!(shipped.contains(floor));
    std::fs::write(
        dir.join("shut.ron"),
        shipped.replace(floor, "floor_dbfs: -1.0,"),
    )
    .unwrap();
    let window = "window_s: 0.03,";
    let bad_line = shipped.lines().position(|l| l.contains(window)).unwrap() + 1;
    std::fs::write(
        dir.join("bad.ron"),
        shipped.replace(window, "window_s: -1.0,"),
    )
    .unwrap();
    let timeline = |name: &str, voice_fields: &str| {
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!(
                "(version: 1, fps: 30, duration_s: 2.5, characters: [(name: \"Mia\",\n    \
                 voices: [(start_s: 0.0, audio: \"{}\", {voice_fields})])])",
                voice("en_bread.wav")
            ),
        )
        .unwrap();
        path.display().to_string()
    };
    let open_frames = |t: &str| {
        let play = mien(&["play", t]);
        assert!(play.status.success(), "{}", stderr(&play));
        let text = stdout(&play);
        let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
        let jaw = header.iter().position(|h| *h == "OpenCloseJaw").unwrap();
        text.lines()
            .skip(1)
            .filter(|row| row.split(',').nth(jaw).unwrap().parse::<f64>().unwrap() < -5.0)
            .count()
    };
    let plain = timeline("plain.ron", "");
    let own = timeline("own.ron", "audio_fallback: \"shut.ron\"");
    assert!(open_frames(&plain) > 10);
    assert_eq!(open_frames(&own), 0, "the voice's own gate keeps it shut");
    let check = mien(&["check", &own]);
    assert!(check.status.success(), "{}", stderr(&check));
    assert!(
        stdout(&check).contains("timed by the audio-only analyser with ")
            && stdout(&check).contains("shut.ron"),
        "{}",
        stdout(&check)
    );
    // A bad file is refused at its own line and column; beside a cue file, the field
    // is refused where it is written.
    let bad = timeline("bad-own.ron", "audio_fallback: \"bad.ron\"");
    let run = mien(&["check", &bad]);
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr(&run).contains(&format!("bad.ron:{bad_line}:")),
        "{}",
        stderr(&run)
    );
    let both = timeline(
        "both.ron",
        &format!(
            "cues: \"{}\", audio_fallback: \"shut.ron\"",
            voice("en_bread.TextGrid")
        ),
    );
    let run = mien(&["check", &both]);
    assert_eq!(run.status.code(), Some(2));
    let err = stderr(&run);
    assert!(
        err.contains("both.ron:2:")
            && err.contains("`audio_fallback` applies only to a voice without `cues`"),
        "{err}"
    );

    // `mien lines --audio-fallback`: the lines without cues use it.
    std::fs::write(
        dir.join("lines.csv"),
        format!("id,audio\nbread,{}\n", voice("en_bread.wav")),
    )
    .unwrap();
    let template = root().join("timelines/line_template.ron");
    let batch = |out: &str, extra: &[&str]| {
        let mut args: Vec<String> = vec![
            "lines".to_owned(),
            dir.join("lines.csv").display().to_string(),
            "--template".to_owned(),
            template.display().to_string(),
            "--formats".to_owned(),
            "channels".to_owned(),
            "--out".to_owned(),
            dir.join(out).display().to_string(),
        ];
        args.extend(extra.iter().map(|s| s.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        mien(&args)
    };
    // (A gate that opens far lower: more of the line speaks.)
    let open = "open_below_reference_db: 28.0,";
    assert!(shipped.contains(open));
    let lower = dir.join("lower.ron");
    std::fs::write(
        &lower,
        shipped.replace(open, "open_below_reference_db: 5.0,"),
    )
    .unwrap();
    let builtin = batch("lines-builtin", &[]);
    assert!(builtin.status.success(), "{}", stderr(&builtin));
    let with = batch(
        "lines-lower",
        &["--audio-fallback", &lower.display().to_string()],
    );
    assert!(with.status.success(), "{}", stderr(&with));
    let channels = |out: &str| std::fs::read(dir.join(out).join("bread/channels.csv")).unwrap();
    assert_ne!(channels("lines-builtin"), channels("lines-lower"));
    let refused = batch(
        "lines-bad",
        &[
            "--audio-fallback",
            &dir.join("bad.ron").display().to_string(),
        ],
    );
    assert_eq!(refused.status.code(), Some(2));
    assert!(
        stderr(&refused).contains(&format!("bad.ron:{bad_line}:")),
        "{}",
        stderr(&refused)
    );
    assert!(!dir.join("lines-bad").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
