//! The Khronos glTF-Validator on baked faces: every source it passes, its bake
//! passes too, with no errors.
//!
//! The validator is the npm package `gltf-validator`, run through node by
//! `validate.cjs`; `.ci/run` installs it into `target/gltf-validator`
//! (`MIEN_GLTF_VALIDATOR_DIR` names another folder). Where node or the package
//! is missing the test prints a note and passes, except under `CI=true`, where
//! it fails.

use std::path::{Path, PathBuf};
use std::process::Command;

use mien_core::{Channel, Frame, Viseme};
use mien_rig::synthetic::{SyntheticFace, SyntheticMesh};
use mien_rig::{Face, RigBinding, bake};

/// The folder holding `node_modules/gltf-validator`.
fn validator_dir() -> PathBuf {
    std::env::var_os("MIEN_GLTF_VALIDATOR_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/gltf-validator")
        })
}

/// Whether the validator can run here; under CI its absence is a failure.
fn validator_available() -> bool {
    let dir = validator_dir();
    let node = Command::new("node")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    let package = dir
        .join("node_modules/gltf-validator/package.json")
        .is_file();
    if node && package {
        return true;
    }
    let why = if node {
        format!("no gltf-validator in {}", dir.display())
    } else {
        "node is not installed".to_owned()
    };
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!(
            "the Khronos glTF-Validator is required under CI=true: {why} (run `npm install --no-save --prefix target/gltf-validator gltf-validator`)"
        );
    }
    eprintln!("note: skipping the glTF-Validator check: {why}");
    false
}

/// The validator's error count and messages for each file.
fn validate(files: &[PathBuf]) -> Vec<(u64, Vec<String>)> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/validate.cjs");
    let out = Command::new("node")
        .arg(script)
        .args(files)
        .env("MIEN_GLTF_VALIDATOR_DIR", validator_dir())
        .output()
        .expect("node runs");
    assert!(
        out.status.success(),
        "the validator failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    text.lines()
        .map(|line| {
            let v: serde_json::Value = serde_json::from_str(line).unwrap();
            let messages = v["messages"]
                .as_array()
                .unwrap()
                .iter()
                .map(|m| m.as_str().unwrap().to_owned())
                .collect();
            (v["errors"].as_u64().unwrap(), messages)
        })
        .collect()
}

/// A 1×1 PNG.
const PNG: [u8; 69] = [
    137, 80, 78, 71, 13, 10, 26, 10, 0, 0, 0, 13, 73, 72, 68, 82, 0, 0, 0, 1, 0, 0, 0, 1, 8, 2, 0,
    0, 0, 144, 119, 83, 222, 0, 0, 0, 12, 73, 68, 65, 84, 120, 156, 99, 248, 223, 192, 0, 0, 4, 1,
    1, 128, 197, 42, 24, 93, 0, 0, 0, 0, 73, 69, 78, 68, 174, 66, 96, 130,
];

/// A minute of speech-like motion: the jaw, a one-sided smile, blinks, visemes.
fn frames(count: usize) -> Vec<Frame> {
    (0..count)
        .map(|i| {
            let t = i as f64 / 30.0;
            let mut f = Frame::NEUTRAL;
            f[Channel::OpenCloseJaw] = -50.0 * (1.0 + (t * 9.0).sin());
            f[Channel::LowerRaiseMouthCornerLeft] = 80.0 * (t * 0.5).sin();
            f[Channel::CloseEyelidTopLeft] = if i % 90 < 6 { 100.0 } else { -10.0 };
            f[Channel::CloseEyelidTopRight] = if i % 90 < 6 { 100.0 } else { -10.0 };
            f.visemes[Viseme::Aa.index()] = (0.5 + 0.5 * (t * 9.0).sin()).clamp(0.0, 1.0);
            f.visemes[Viseme::PP.index()] = (0.5 - 0.5 * (t * 9.0).sin()).clamp(0.0, 1.0);
            f
        })
        .collect()
}

#[test]
fn bakes_pass_the_khronos_validator_wherever_the_source_does() {
    if !validator_available() {
        return;
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("validator");
    std::fs::create_dir_all(&dir).unwrap();
    let mut arkit = SyntheticFace::new(vec![
        SyntheticMesh::new(
            "head",
            &[
                "jawOpen",
                "mouthSmile_L",
                "mouthSmile_R",
                "eyeBlink_L",
                "eyeBlink_R",
                "tongueOut",
            ],
        ),
        SyntheticMesh::new("teeth", &["jawOpen"]),
        SyntheticMesh::new("hat", &["flop"]),
    ]);
    arkit.skinned = true;
    let visemes = SyntheticFace::new(vec![SyntheticMesh::new(
        "avatar",
        &[
            "viseme_sil",
            "viseme_PP",
            "viseme_aa",
            "viseme_I",
            "viseme_O",
            "viseme_U",
            "eyeBlinkLeft",
        ],
    )]);
    let mut textured = arkit.clone();
    textured.image_uri = Some("arkit.png".to_owned());
    let (json, bin) = textured.to_gltf_with_buffer_file("arkit.bin");
    std::fs::write(dir.join("arkit.png"), PNG).unwrap();
    std::fs::write(dir.join("arkit_external.gltf"), json).unwrap();
    std::fs::write(dir.join("arkit.bin"), bin).unwrap();
    std::fs::write(dir.join("arkit.glb"), arkit.to_glb()).unwrap();
    std::fs::write(dir.join("arkit_embedded.gltf"), arkit.to_gltf()).unwrap();
    std::fs::write(dir.join("visemes.glb"), visemes.to_glb()).unwrap();

    // A face whose first accessor runs past its buffer view: the harness must see it.
    let mut broken: serde_json::Value = serde_json::from_slice(&arkit.to_gltf()).unwrap();
    broken["accessors"][0]["count"] = serde_json::json!(1000);
    std::fs::write(dir.join("broken.gltf"), broken.to_string()).unwrap();
    let broken_report = validate(&[dir.join("broken.gltf")]);
    assert!(
        broken_report[0].0 > 0,
        "the validator missed a broken file: {broken_report:?}"
    );

    let mut files = Vec::new();
    for (source, count) in [
        ("arkit.glb", 1800),
        ("arkit_embedded.gltf", 300),
        ("arkit_external.gltf", 30),
        ("visemes.glb", 900),
        ("visemes.glb", 1),
    ] {
        let face = Face::open(&dir.join(source)).unwrap();
        let binding = RigBinding::automatic(&face).unwrap();
        let glb = bake(&face, &binding, &frames(count), 30.0, "validator").unwrap();
        let out = dir.join(format!("{source}.{count}.baked.glb"));
        std::fs::write(&out, glb).unwrap();
        files.push(dir.join(source));
        files.push(out);
    }
    let reports = validate(&files);
    assert_eq!(reports.len(), files.len());
    for (file, (errors, messages)) in files.iter().zip(&reports) {
        assert_eq!(*errors, 0, "{}: {messages:#?}", file.display());
    }
}
