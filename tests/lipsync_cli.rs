//! End-to-end tests of `mien lipsync`: the real binary on files of every format.

mod support;

use support::{mien, scratch, stderr, stdout};

use std::path::PathBuf;

fn fixture(name: &str) -> String {
    let path: PathBuf = [
        env!("CARGO_MANIFEST_DIR"),
        "tests",
        "fixtures",
        "speech",
        name,
    ]
    .iter()
    .collect();
    path.display().to_string()
}

/// Runs `mien lipsync --phonemes FILE --visemes --format json EXTRA…` and returns the
/// (start, end, viseme) rows, checking success.
fn visemes(file: &str, extra: &[&str]) -> Vec<(f64, f64, String)> {
    visemes_at(&fixture(file), extra)
}

/// [`visemes`] of the file at `path`.
fn visemes_at(path: &str, extra: &[&str]) -> Vec<(f64, f64, String)> {
    let mut args = vec![
        "lipsync",
        "--phonemes",
        path,
        "--visemes",
        "--format",
        "json",
    ];
    args.extend_from_slice(extra);
    let output = mien(&args);
    assert!(output.status.success(), "{path}: {}", stderr(&output));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&stdout(&output)).expect("JSON output");
    rows.iter()
        .map(|row| {
            let keys: Vec<&String> = row.as_object().unwrap().keys().collect();
            assert_eq!(
                keys,
                ["end", "start", "viseme"]
                    .iter()
                    .map(|s| s.to_string())
                    .collect::<Vec<_>>()
                    .iter()
                    .collect::<Vec<_>>()
            );
            (
                row["start"].as_f64().unwrap(),
                row["end"].as_f64().unwrap(),
                row["viseme"].as_str().unwrap().to_owned(),
            )
        })
        .collect()
}

fn names(rows: &[(f64, f64, String)]) -> Vec<&str> {
    rows.iter().map(|r| r.2.as_str()).collect()
}

fn assert_contiguous(rows: &[(f64, f64, String)]) {
    assert_eq!(rows[0].0, 0.0);
    for pair in rows.windows(2) {
        assert_eq!(pair[0].1, pair[1].0, "{rows:?}");
        assert!(pair[0].1 >= pair[0].0);
    }
}

#[test]
fn textgrid_from_an_aligner() {
    let rows = visemes("line01.TextGrid", &[]);
    assert_contiguous(&rows);
    assert_eq!(
        names(&rows),
        ["sil", "PP", "aa", "ih", "CH", "ih", "PP", "sil"]
    );
    assert_eq!(rows[2], (0.2, 0.2 + 0.25 * 0.6, "aa".to_owned()));
    assert_eq!(rows.last().unwrap().1, 1.2);
}

#[test]
fn textgrid_long_short_and_utf16_give_the_same_track() {
    let cues = |file: &str| {
        let path = fixture(file);
        let output = mien(&["lipsync", "--phonemes", &path, "--cues", "--format", "json"]);
        assert!(output.status.success(), "{file}: {}", stderr(&output));
        stdout(&output)
    };
    let long = cues("line01.TextGrid");
    assert!(long.contains("\"set\": \"arpabet\""), "{long}");
    assert_eq!(long, cues("line01_short.TextGrid"));
    assert_eq!(long, cues("line01_utf16.TextGrid"));
}

#[test]
fn textgrid_other_tier_and_ipa_of_several_languages() {
    let path = fixture("line01.TextGrid");
    let output = mien(&[
        "lipsync",
        "--phonemes",
        &path,
        "--tier",
        "words",
        "--cues",
        "--format",
        "json",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        stdout(&output).contains(r#""symbol": "my \"chip\"""#),
        "{}",
        stdout(&output)
    );

    let path = fixture("ipa.TextGrid");
    let output = mien(&[
        "lipsync",
        "--phonemes",
        &path,
        "--visemes",
        "--format",
        "csv",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("start,end,viseme_index"));
    let indices: Vec<&str> = lines.map(|l| l.rsplit(',').next().unwrap()).collect();
    // tʃ CH · aɪ aa ih · ʁ kk · yː ou · ɛ̃ E · ɲ nn · pt PP (warned) · silence
    assert_eq!(indices, ["6", "10", "12", "5", "14", "11", "8", "1", "0"]);
    let warnings = stderr(&output);
    assert!(
        warnings.contains("mien: warning: unknown ipa symbol `pt`"),
        "{warnings}"
    );
    assert!(
        warnings.contains("tier `phones`")
            && warnings.contains("interval 7")
            && warnings.contains("line 40"),
        "{warnings}"
    );

    let strict = mien(&["lipsync", "--phonemes", &path, "--visemes", "--strict"]);
    assert_eq!(strict.status.code(), Some(2));
    assert!(
        stderr(&strict).contains("mien: error: unknown ipa symbol `pt`"),
        "{}",
        stderr(&strict)
    );
    assert!(strict.stdout.is_empty());
}

/// Labels as real aligners and dictionaries write them in other languages: nasal vowels
/// precomposed (NFC text: Portuguese "mão"), a Yoruba labial-velar stop with its tie.
/// Each reads as what it is, with no warning, so `--strict` passes.
#[test]
fn precomposed_letters_and_labial_velars_read_as_what_they_are() {
    let dir = scratch("lipsync-nfc");
    let path = dir.join("mao_kpa.json");
    let cues = [
        ("m", 0.0, 0.08),
        ("ã", 0.08, 0.2),
        ("w̃", 0.2, 0.28),
        ("k͡p", 0.28, 0.36),
        ("a", 0.36, 0.5),
        ("õ", 0.5, 0.62),
        ("ẽ", 0.62, 0.74),
    ];
    let json = serde_json::json!({
        "version": 1,
        "set": "ipa",
        "cues": cues.iter().map(|(s, a, b)| serde_json::json!({"start_s": a, "end_s": b, "symbol": s})).collect::<Vec<_>>(),
    });
    std::fs::write(&path, json.to_string()).unwrap();
    // --strict fails on any symbol that had to be guessed.
    let rows = visemes_at(&path.display().to_string(), &["--strict"]);
    assert_eq!(names(&rows), ["PP", "aa", "ou", "PP", "aa", "oh", "E"]);
}

#[test]
fn rhubarb_tsv_xml_json_and_moho_agree() {
    let tsv = visemes("hi.tsv", &[]);
    assert_eq!(names(&tsv), ["sil", "aa", "E", "SS", "sil"]);
    assert_eq!(tsv.last().unwrap().1, 0.47);
    assert_eq!(tsv, visemes("hi.xml", &[]));
    assert_eq!(tsv, visemes("welcome.json", &[]));
    let cues = |file: &str| {
        let output = mien(&["lipsync", "--phonemes", &fixture(file), "--format", "json"]);
        assert!(output.status.success());
        stdout(&output)
    };
    assert_eq!(cues("hi.tsv"), cues("hi.xml"));
    assert_eq!(cues("hi.tsv"), cues("welcome.json"));
    let dat = visemes("hi.dat", &[]);
    assert_eq!(names(&dat), ["sil", "aa", "E", "SS", "sil", "sil"]);
    assert_eq!(dat[1].0, 1.0 / 24.0);
    let dat_fast = visemes("hi.dat", &["--fps", "100"]);
    assert_eq!(dat_fast[1].0, 0.01);
}

#[test]
fn polly_gentle_timit_papagayo() {
    let polly = visemes("mary.marks", &[]);
    assert_eq!(
        names(&polly),
        ["sil", "PP", "E", "RR", "ih", "kk", "aa", "DD", "sil"]
    );
    assert_eq!((polly[1].0, polly[1].1), (0.006, 0.073));

    let gentle = visemes("the.json", &[]);
    assert_eq!(names(&gentle), ["sil", "TH", "ih", "PP", "E", "CH"]);
    assert_eq!(gentle[1], (0.34, 0.51, "TH".to_owned()));

    let timit = visemes("sa1.phn", &[]);
    assert_eq!(timit[1].0, 3050.0 / 16000.0);
    assert_eq!(timit.last().unwrap().1, 28800.0 / 16000.0);
    let wav = std::env::temp_dir().join(format!("mien-sa1-8k-{}.wav", std::process::id()));
    write_silence(&wav, 8000, 3.7);
    let wav = wav.display().to_string();
    let output = mien(&[
        "lipsync",
        "--phonemes",
        &fixture("sa1.phn"),
        "--audio",
        &wav,
        "--visemes",
        "--format",
        "json",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let rows: Vec<serde_json::Value> = serde_json::from_str(&stdout(&output)).unwrap();
    assert_eq!(rows[1]["start"].as_f64(), Some(3050.0 / 8000.0));
    assert!(!stderr(&output).contains("error"), "{}", stderr(&output));
    // The same labels against a recording shorter than they are: an error, exit 2.
    let short = std::env::temp_dir().join(format!("mien-sa1-short-{}.wav", std::process::id()));
    write_silence(&short, 8000, 0.5);
    let output = mien(&[
        "lipsync",
        "--phonemes",
        &fixture("sa1.phn"),
        "--audio",
        &short.display().to_string(),
    ]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("the cue track ends at"),
        "{}",
        stderr(&output)
    );
    let _ = std::fs::remove_file(&short);
    let _ = std::fs::remove_file(&wav);

    let pgo = visemes("hello.pgo", &[]);
    assert_eq!(
        names(&pgo),
        [
            "sil", "SS", "E", "nn", "oh", "sil", "ou", "oh", "nn", "SS", "sil"
        ]
    );
    assert_eq!(pgo[1].0, 2.0 / 24.0);
    assert_eq!(pgo.last().unwrap().1, 40.0 / 24.0);
}

#[test]
fn table_and_overrides() {
    let path = fixture("hi.tsv");
    let output = mien(&["lipsync", "--phonemes", &path, "--visemes"]);
    assert!(output.status.success());
    let table = stdout(&output);
    assert!(table.lines().next().unwrap().contains("viseme"));
    assert!(table.contains("0.050") && table.contains("aa"), "{table}");

    let output = mien(&[
        "lipsync",
        "--phonemes",
        &path,
        "--input-format",
        "rhubarb-json",
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("line 1"), "{}", stderr(&output));

    let as_blair = mien(&[
        "lipsync",
        "--phonemes",
        &path,
        "--visemes",
        "--phoneme-set",
        "viseme",
        "--format",
        "csv",
    ]);
    assert!(as_blair.status.success());
    assert!(stderr(&as_blair).contains("unknown viseme symbol `X`"));

    let csv_cues = mien(&["lipsync", "--phonemes", &path, "--cues", "--format", "csv"]);
    assert_eq!(csv_cues.status.code(), Some(2));

    let bad_set = mien(&["lipsync", "--phonemes", &path, "--phoneme-set", "klingon"]);
    assert_eq!(bad_set.status.code(), Some(2));
    assert!(stderr(&bad_set).starts_with("mien: error:"));
}

#[test]
fn a_user_viseme_map_replaces_the_builtin() {
    let dir = std::env::temp_dir().join(format!("mien-lipsync-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let map = dir.join("rhubarb.ron");
    let text =
        include_str!("../assets/speech/rhubarb.ron").replace("\"B\": [\"SS\"]", "\"B\": [\"ih\"]");
    std::fs::write(&map, text).unwrap();
    let rows = visemes("hi.tsv", &["--viseme-map", map.to_str().unwrap()]);
    assert_eq!(names(&rows), ["sil", "aa", "E", "ih", "sil"]);
    std::fs::write(
        &map,
        "(version: 1, set: \"rhubarb\",\n symbols: { \"B\": [\"EE\"] })",
    )
    .unwrap();
    let output = mien(&[
        "lipsync",
        "--phonemes",
        &fixture("hi.tsv"),
        "--visemes",
        "--viseme-map",
        map.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("rhubarb.ron:2:"),
        "{}",
        stderr(&output)
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn malformed_files_are_clear_errors_with_exit_2() {
    let cases: &[(&str, &str)] = &[
        ("truncated.TextGrid", "ends early"),
        ("wrong_header.TextGrid", "line 1"),
        (
            "string_for_number.TextGrid",
            "line 43, column 20: found a string where a number was expected",
        ),
        ("unterminated.TextGrid", "unterminated string"),
        ("overlap.TextGrid", "line 46"),
        ("backwards.TextGrid", "backwards"),
        ("negative.TextGrid", "negative"),
        ("missing_tier.TextGrid", "no phone tier"),
        ("garbage.TextGrid", "not a Praat text file"),
        ("binary.TextGrid", "binary format"),
        ("chronological.TextGrid", "chronological"),
        ("bad_time.tsv", "line 3"),
        ("backwards.tsv", "out of order"),
        ("unclosed.xml", "not well-formed XML"),
        ("string_for_number.json", "line 8, column"),
        ("truncated.json", "truncated"),
        ("overlap.json", "overlap"),
        ("out_of_order.marks", "line 9"),
        ("bad_frame.pgo", "line 16"),
        ("truncated.dat", "line 3"),
        ("negative.phn", "line 2"),
        ("bad_phone.json", "line 6, column"),
    ];
    for (file, expected) in cases {
        let path = fixture(&format!("malformed/{file}"));
        let output = mien(&["lipsync", "--phonemes", &path, "--visemes"]);
        let err = stderr(&output);
        assert_eq!(output.status.code(), Some(2), "{file}: {err}");
        assert!(
            err.starts_with("mien: error: ") && err.contains(file),
            "{file}: {err}"
        );
        assert!(
            err.contains(expected),
            "{file}: expected `{expected}` in {err}"
        );
        assert!(!err.contains("panicked"), "{file}: {err}");
        assert!(output.stdout.is_empty(), "{file}");
    }
}

/// Writes `seconds` of 16-bit mono silence at `rate` to `path`.
fn write_silence(path: &std::path::Path, rate: u32, seconds: f64) {
    let spec = hound::WavSpec {
        channels: 1,
        sample_rate: rate,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut writer = hound::WavWriter::create(path, spec).expect("a temporary WAV");
    for _ in 0..(seconds * f64::from(rate)) as usize {
        writer.write_sample(0i16).expect("a sample");
    }
    writer.finalize().expect("the WAV is written");
}

/// A file in another notation (X-SAMPA's `@` in an IPA file) warns once per symbol,
/// with how many more cues have it, not once per cue.
#[test]
fn a_repeated_unknown_symbol_warns_once() {
    let dir = scratch("lipsync-repeated");
    let path = dir.join("xsampa.json");
    let cues: Vec<serde_json::Value> = (0..30)
        .map(|i| {
            serde_json::json!({
                "start_s": f64::from(i) * 0.1,
                "end_s": f64::from(i + 1) * 0.1,
                "symbol": if i % 2 == 0 { "@" } else { "a" },
            })
        })
        .collect();
    let json = serde_json::json!({"version": 1, "set": "ipa", "cues": cues});
    std::fs::write(&path, json.to_string()).unwrap();
    let output = mien(&[
        "lipsync",
        "--phonemes",
        &path.display().to_string(),
        "--visemes",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let warnings = stderr(&output);
    assert_eq!(warnings.matches("mien: warning:").count(), 1, "{warnings}");
    assert!(
        warnings.contains("unknown ipa symbol `@` (cue 1, line 1, 0 s–0.1 s, and 14 more cues)"),
        "{warnings}"
    );
}
