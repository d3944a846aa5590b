//! `mien fit`: the shipped perceptual set is its output, the report, CSV targets and faults.

mod support;

use support::{mien, scratch, stderr, stdout};

const TARGETS: &str = "assets/rules/perceptual-targets.ron";
const BASE: &str = "assets/rules/perceptual-base.ron";

#[test]
fn refitting_the_shipped_set_writes_it_byte_for_byte() {
    let dir = scratch("fit-shipped");
    let out_file = dir.join("perceptual.ron");
    let out = mien(&[
        "fit",
        TARGETS,
        "--rules",
        BASE,
        "--out",
        out_file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let written = std::fs::read(&out_file).unwrap();
    let shipped = std::fs::read("assets/rules/perceptual.ron").unwrap();
    assert!(
        written == shipped,
        "assets/rules/perceptual.ron is not the fit's output"
    );
    // Data on stdout, messages on stderr.
    let table = stdout(&out);
    assert!(table.starts_with("channel "), "{table}");
    assert!(table.contains("leave-one-out"), "{table}");
    assert!(
        table.lines().any(|l| l.starts_with("RaiseNose ")),
        "{table}"
    );
    let all: Vec<f64> = table
        .lines()
        .find(|l| l.starts_with("all "))
        .unwrap()
        .split_whitespace()
        .skip(1)
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        all[1] < all[0] / 3.0,
        "the fit should cut the error: {all:?}"
    );
    assert!(
        all[2] >= all[1],
        "left-out rows cannot fit better than fitted ones: {all:?}"
    );
    assert!(stderr(&out).contains("wrote"), "{}", stderr(&out));
    // The file exists now: without --force it is kept.
    let again = mien(&[
        "fit",
        TARGETS,
        "--rules",
        BASE,
        "--out",
        out_file.to_str().unwrap(),
    ]);
    assert_eq!(again.status.code(), Some(2));
    assert!(
        stderr(&again).contains("without --force"),
        "{}",
        stderr(&again)
    );
    let json_out = mien(&[
        "fit",
        TARGETS,
        "--rules",
        BASE,
        "--out",
        out_file.to_str().unwrap(),
        "--force",
        "--format",
        "json",
    ]);
    assert_eq!(json_out.status.code(), Some(0), "{}", stderr(&json_out));
    let v: serde_json::Value = serde_json::from_slice(&json_out.stdout).unwrap();
    assert_eq!(v["base"], "perceptual");
    assert!(
        v["overall"]["rmse_after"].as_f64().unwrap()
            < v["overall"]["rmse_before"].as_f64().unwrap()
    );
    assert!(
        v["channels"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["channel"] == "RaiseChin")
    );
    assert_eq!(std::fs::read(&out_file).unwrap(), shipped);
}

#[test]
fn csv_targets_fit_a_named_base_and_the_result_loads() {
    let dir = scratch("fit-csv");
    let targets = dir.join("ratings.csv");
    std::fs::write(
        &targets,
        "# version: 1\nname,mix,weight,others,OpenCloseJaw,RaiseNose\n\
         p1,\"disgust=100\",3,free,-10,40\np2,\"surprise=100\",,free,-70,\n",
    )
    .unwrap();
    let new = dir.join("study.ron");
    let out = mien(&[
        "fit",
        targets.to_str().unwrap(),
        "--rules",
        "arya2009",
        "--out",
        new.to_str().unwrap(),
        "--ridge",
        "0.001",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let eval = |mix: &str, rules: &str| -> serde_json::Value {
        serde_json::from_slice(
            &mien(&["eval", "--mix", mix, "--rules", rules, "--format", "json"]).stdout,
        )
        .unwrap()
    };
    let fitted = new.to_str().unwrap();
    assert_eq!(eval("disgust=100", fitted)["rules"], "arya2009");
    let jaw = |v: serde_json::Value| v["channels"]["OpenCloseJaw"].as_f64().unwrap();
    assert!((jaw(eval("disgust=100", fitted)) - -10.0).abs() < 0.5);
    assert!((jaw(eval("surprise=100", fitted)) - -70.0).abs() < 0.5);
    assert!((jaw(eval("surprise=100", "arya2009")) - -70.0).abs() > 10.0);
    // The paper's set has no rule for the nose: nothing can fit it, and it stays 0.
    assert_eq!(eval("disgust=100", fitted)["channels"]["RaiseNose"], 0.0);
    let table = stdout(&out);
    assert!(
        table.lines().any(|l| l.starts_with("RaiseNose ")),
        "{table}"
    );
}

#[test]
fn bad_targets_are_one_located_error_and_exit_2() {
    let dir = scratch("fit-bad");
    let targets = dir.join("t.ron");
    std::fs::write(
        &targets,
        "(\n    version: 1,\n    rows: [\n        (name: \"x\", mix: {\"awe\": 100}, values: {}),\n    ],\n)\n",
    )
    .unwrap();
    let out_file = dir.join("new.ron");
    let out = mien(&[
        "fit",
        targets.to_str().unwrap(),
        "--rules",
        "perceptual",
        "--out",
        out_file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("t.ron:4:"), "{err}");
    assert!(err.contains("unknown emotion `awe`"), "{err}");
    assert!(!out_file.exists());
    std::fs::write(
        &targets,
        "(\n    version: 1,\n    rows: [\n        (name: \"x\", mix: {\"joy\": 100}, values: {}),\n    ],\n)\n",
    )
    .unwrap();
    let ridge = mien(&[
        "fit",
        targets.to_str().unwrap(),
        "--rules",
        "perceptual",
        "--out",
        out_file.to_str().unwrap(),
        "--ridge",
        "0",
    ]);
    assert_eq!(ridge.status.code(), Some(2));
    assert!(
        stderr(&ridge).contains("ridge must be a number > 0"),
        "{}",
        stderr(&ridge)
    );
    assert!(!out_file.exists());
}
