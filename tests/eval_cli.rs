//! End-to-end tests of `mien eval`: the real binary on real arguments and files.

mod support;

use support::{mien, stderr, stdout};

use std::path::PathBuf;

fn json(args: &[&str]) -> serde_json::Value {
    let out = mien(args);
    assert!(out.status.success(), "{}", stderr(&out));
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

fn fixture(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/rules")
        .join(name)
        .display()
        .to_string()
}

fn close(v: &serde_json::Value, expected: f64, tol: f64) -> bool {
    (v.as_f64().expect("a number") - expected).abs() <= tol
}

#[test]
fn json_carries_the_worked_example_at_full_precision() {
    let v = json(&[
        "eval",
        "--point",
        "55,33.3,6.18",
        "--rules",
        "arya2009",
        "--format",
        "json",
    ]);
    assert_eq!(v["version"], 1);
    assert_eq!(v["rules"], "arya2009");
    assert_eq!(v["blend"], "eu");
    assert_eq!(v["point"]["agency"], 6.18);
    assert_eq!(v["memberships"]["arousal"]["PM"], 0.8);
    assert!(close(&v["actions"]["OpenCloseJaw"], -34.0, 1e-9));
    assert!(close(&v["actions"]["LowerRaiseMouthCorner"], 26.64, 1e-9));
    assert!(close(&v["actions"]["SqueezeEyebrow"], 21.63, 1e-9));
    assert_eq!(
        v["channels"]["LowerRaiseMouthCornerLeft"],
        v["actions"]["LowerRaiseMouthCorner"]
    );
    assert_eq!(
        v["channels"]["SqueezeEyebrowRight"],
        v["actions"]["SqueezeEyebrow"]
    );
    assert_eq!(v["channels"]["RaiseNose"], 0.0);
    let actions = v["actions"].as_object().unwrap();
    assert_eq!(actions.len(), 9);
    assert!(
        v.get("fired").is_none(),
        "rules are listed only with --explain"
    );
}

#[test]
fn a_mix_goes_through_equation_1() {
    let v = json(&[
        "eval",
        "--mix",
        "joy=92.66,sadness=10.83,anger=1.83,disgust=1.09,surprise=79.74",
        "--format",
        "json",
    ]);
    assert!(close(&v["point"]["valence"], 33.45, 0.005));
    assert!(close(&v["point"]["agency"], 6.60, 0.005));
    assert_eq!(v["mix"]["surprise"], 79.74);
}

#[test]
fn the_table_is_for_people() {
    let out = mien(&[
        "eval",
        "--mix",
        "joy=92.66,sadness=10.83,anger=1.83,disgust=1.09,surprise=79.74",
    ]);
    assert!(out.status.success());
    let text = stdout(&out);
    assert!(
        text.contains("point     arousal 63.29  valence 33.45  agency 6.60"),
        "{text}"
    );
    assert!(text.contains("LowerRaiseMouthCorner"), "{text}");
    assert!(text.contains("LowerRaiseEyebrowOuterLeft"), "{text}");
    assert!(out.stderr.is_empty());
}

#[test]
fn explain_lists_every_fired_rule() {
    let v = json(&[
        "eval",
        "--point",
        "-20,-45.5,-60",
        "--rules",
        "arya2009",
        "--explain",
        "--format",
        "json",
    ]);
    let fired = v["fired"].as_array().unwrap();
    let ids: Vec<&str> = fired.iter().map(|r| r["id"].as_str().unwrap()).collect();
    assert!(ids.contains(&"valence.LowerRaiseMouthCorner.NM"), "{ids:?}");
    assert!(ids.contains(&"agency.OpenCloseJaw.NH"), "{ids:?}");
    // arousal -20 → NL 1; valence -45.5 → NM 0.82, NL 0.18; agency -60 → NM 0.6, NH 0.4: 3 + 6·2 + 3·2 rules.
    assert_eq!(fired.len(), 21);
    let corner = fired
        .iter()
        .find(|r| r["id"] == "valence.LowerRaiseMouthCorner.NM")
        .unwrap();
    assert!(close(&corner["strength"], 0.82, 1e-12));
    assert!(close(&corner["output"], -32.8, 1e-9));
    assert_eq!(corner["inputs"][0]["label"], "NM");
    assert!(close(&v["actions"]["LowerRaiseMouthCorner"], -36.4, 1e-9));

    let table = stdout(&mien(&[
        "eval",
        "--point",
        "-20,-45.5,-60",
        "--rules",
        "arya2009",
        "--explain",
    ]));
    assert!(table.contains("rules fired (21 of 108)"), "{table}");
    assert!(table.contains("agency.OpenCloseJaw.NH"), "{table}");
}

#[test]
fn csv_is_one_header_and_one_numeric_row() {
    let out = mien(&[
        "eval",
        "--point",
        "55,33.3,6.18",
        "--rules",
        "arya2009",
        "--format",
        "csv",
        "--explain",
    ]);
    assert!(out.status.success());
    let text = stdout(&out);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2);
    let header: Vec<&str> = lines[0].split(',').collect();
    let row: Vec<f64> = lines[1]
        .split(',')
        .map(|v| v.parse().expect("numeric"))
        .collect();
    assert_eq!(header.len(), row.len());
    assert_eq!(&header[..3], ["arousal", "valence", "agency"]);
    let at = |name: &str| row[header.iter().position(|h| *h == name).expect(name)];
    assert_eq!(at("agency"), 6.18);
    assert_eq!(at("arousal.PM"), 0.8);
    assert!((at("OpenCloseJaw") - -34.0).abs() < 1e-9);
    assert_eq!(at("rule:arousal.OpenCloseJaw.PM"), 0.8);
    assert_eq!(
        header.iter().filter(|h| h.starts_with("rule:")).count(),
        108
    );
}

#[test]
fn average_is_the_baseline() {
    let avg = json(&[
        "eval",
        "--mix",
        "surprise=50,anger=50",
        "--blend",
        "average",
        "--format",
        "json",
        "--explain",
    ]);
    let surprise = json(&["eval", "--mix", "surprise=100", "--format", "json"]);
    let anger = json(&["eval", "--mix", "anger=100", "--format", "json"]);
    for (name, value) in avg["actions"].as_object().unwrap() {
        let mean = (surprise["actions"][name].as_f64().unwrap()
            + anger["actions"][name].as_f64().unwrap())
            / 2.0;
        assert!(close(value, mean, 1e-9), "{name}");
    }
    assert_eq!(avg["weights"]["anger"], 0.5);
    let eu = json(&["eval", "--mix", "surprise=50,anger=50", "--format", "json"]);
    assert_ne!(eu["actions"], avg["actions"]);
    let neutral = json(&[
        "eval", "--mix", "joy=0", "--blend", "average", "--format", "json",
    ]);
    assert!(
        neutral["channels"]
            .as_object()
            .unwrap()
            .values()
            .all(|v| v == 0.0)
    );
}

#[test]
fn a_studys_rule_file_with_an_added_emotion() {
    let rules = fixture("study.ron");
    let v = json(&[
        "eval",
        "--mix",
        "pride=100",
        "--rules",
        &rules,
        "--format",
        "json",
        "--explain",
    ]);
    assert_eq!(v["rules"], "study");
    // pride (20, 30, 40): valence 30 → PL 0.8, PM 0.2 → corner 0.8·20 + 0.2·40 = 24;
    // arousal 20 → PL 1 and agency 40 → >PL = 0.6 → squeeze 40 · 0.6 = 24.
    assert!(close(&v["actions"]["LowerRaiseMouthCorner"], 24.0, 1e-9));
    assert!(close(&v["actions"]["SqueezeEyebrow"], 24.0, 1e-9));
    let ids: Vec<&str> = v["fired"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["id"].as_str().unwrap())
        .collect();
    assert!(
        ids.contains(&"arousal.PL+agency.>PL.SqueezeEyebrow"),
        "{ids:?}"
    );
    let avg = json(&[
        "eval",
        "--mix",
        "pride=100",
        "--rules",
        &rules,
        "--blend",
        "average",
        "--format",
        "json",
    ]);
    assert_eq!(avg["actions"]["LowerRaiseMouthCorner"], 30.0);
    assert_eq!(avg["channels"]["SqueezeEyebrowLeft"], 10.0);
    let out = mien(&["eval", "--mix", "anger=100", "--rules", &rules]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("unknown emotion `anger` (known: joy, pride)"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    let dir = std::env::temp_dir().join(format!("mien-eval-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let broken = dir.join("broken.ron");
    std::fs::write(
        &broken,
        "(\n    version: 1,\n    memberships: (Z: [0, 0, 10], L: [0, 10, 25, 50], M: [25, 50, 75], H: [50, 75, 100], VH: [75, 100]),\n    \
         emotions: [(name: \"joy\", arousal: 1, valence: 1, agency: 1)],\n    \
         table: [(dimension: valence, action: LowerRaiseMouthCorner, values: [0, 0, 0, 0, 0, 0, 0, 0, 150])],\n)\n",
    )
    .unwrap();
    let broken = broken.display().to_string();
    let cases: Vec<(Vec<&str>, String)> = vec![
        (
            vec!["eval", "--mix", "joyy=10"],
            "unknown emotion `joyy`".into(),
        ),
        (vec!["eval", "--mix", "joy=-10"], "percentages ≥ 0".into()),
        (vec!["eval", "--mix", "joy=ten"], "not a number".into()),
        (vec!["eval", "--mix", "joy"], "emotion=percent".into()),
        (vec!["eval", "--point", "1,2"], "three numbers".into()),
        (
            vec!["eval", "--point", "1,,3"],
            "valence `` is not a finite number".into(),
        ),
        (
            vec!["eval", "--point", "1,2,3", "--blend", "average"],
            "needs a mix".into(),
        ),
        (vec!["eval"], "--mix".into()),
        (
            vec!["eval", "--mix", "joy=1", "--point", "1,2,3"],
            "cannot be used with".into(),
        ),
        (
            vec!["eval", "--point", "1,2,3", "--rules", "/no/such/rules.ron"],
            "cannot read the rule file".into(),
        ),
        (
            vec!["eval", "--point", "1,2,3", "--rules", &broken],
            format!("{broken}:5:"),
        ),
        (
            vec!["eval", "--point", "1,2,3", "--format", "xml"],
            "invalid value 'xml'".into(),
        ),
    ];
    for (args, needle) in cases {
        let out = mien(&args);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
        assert_eq!(err.lines().count(), 1, "{args:?}: one line, got: {err}");
        assert!(err.starts_with("mien: error: "), "{err}");
        assert!(err.contains(&needle), "{args:?}: `{needle}` not in {err}");
    }
    assert!(
        stderr(&mien(&["eval", "--point", "1,2,3", "--rules", &broken]))
            .contains("150 is outside -100..100")
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_default_is_perceptual_and_sets_are_named() {
    let default = json(&["eval", "--mix", "disgust=100", "--format", "json"]);
    assert_eq!(default["rules"], "perceptual");
    let named = json(&[
        "eval",
        "--mix",
        "disgust=100",
        "--rules",
        "perceptual",
        "--format",
        "json",
    ]);
    assert_eq!(default, named);
    let file = json(&[
        "eval",
        "--mix",
        "disgust=100",
        "--rules",
        &format!("{}/assets/rules/perceptual.ron", env!("CARGO_MANIFEST_DIR")),
        "--format",
        "json",
    ]);
    assert_eq!(default["channels"], file["channels"]);
    // The paper's Table 6 has no nose rule; the perceptual set wrinkles disgust's nose.
    let paper = json(&[
        "eval",
        "--mix",
        "disgust=100",
        "--rules",
        "arya2009",
        "--format",
        "json",
    ]);
    assert_eq!(paper["channels"]["RaiseNose"], 0.0);
    assert!(default["channels"]["RaiseNose"].as_f64().unwrap() > 30.0);
    let out = mien(&["eval", "--point", "1,2,3", "--rules", "paper"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out)
            .contains("no built-in rule set is called `paper` (built in: arya2009, perceptual"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn help_explains_the_emotion_space() {
    let out = mien(&["eval", "--help"]);
    assert!(out.status.success());
    let text = stdout(&out);
    assert!(
        text.contains("arousal is excitement, valence pleasantness, agency"),
        "{text}"
    );
    assert!(text.contains("Equation 1"), "{text}");
    assert!(
        text.contains("The rules are the built-in `perceptual` set unless --rules names another"),
        "{text}"
    );
    assert!(
        text.contains("`--rules arya2009` is the paper's Table 6 unchanged"),
        "{text}"
    );
}

#[test]
fn output_is_identical_across_runs() {
    let args = [
        "eval",
        "--mix",
        "fear=40,surprise=70",
        "--format",
        "json",
        "--explain",
    ];
    assert_eq!(mien(&args).stdout, mien(&args).stdout);
}
