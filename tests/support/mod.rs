//! What the end-to-end tests share: running the `mien` binary, the repository
//! root, scratch folders and the output of a run as text.

#![allow(dead_code)] // each test binary uses its own part of it

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs the `mien` binary this build made with `args`.
pub fn mien(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(args)
        .output()
        .expect("the mien binary runs")
}

/// The repository's root folder.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The path of the demo voice file `name` (in `assets/voices/`), as an argument.
pub fn voice(name: &str) -> String {
    root()
        .join("assets/voices")
        .join(name)
        .display()
        .to_string()
}

/// A fresh, empty scratch folder for one test: removed when the test passes, kept
/// (under the system's temporary folder) when it fails, to look at.
pub fn scratch(name: &str) -> Scratch {
    let dir = std::env::temp_dir().join(format!("mien-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    Scratch(dir)
}

/// A test's scratch folder, used as its path; see [`scratch`].
pub struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = Path;

    fn deref(&self) -> &Path {
        &self.0
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// A run's standard output as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).expect("UTF-8 output")
}

/// A run's standard error as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The validator's error count for `file`, or `None` where it cannot run (outside CI).
pub fn validator_errors(file: &Path) -> Option<u64> {
    let dir = std::env::var_os("MIEN_GLTF_VALIDATOR_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/gltf-validator"));
    let available = dir
        .join("node_modules/gltf-validator/package.json")
        .is_file()
        && Command::new("node")
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success());
    if !available {
        assert!(
            std::env::var("CI").map_or(true, |v| v != "true"),
            "the Khronos glTF-Validator is required under CI=true (npm install --prefix target/gltf-validator gltf-validator)"
        );
        eprintln!(
            "note: skipping the glTF-Validator check: not installed in {}",
            dir.display()
        );
        return None;
    }
    let out = Command::new("node")
        .arg(root().join("crates/mien-rig/tests/validate.cjs"))
        .arg(file)
        .env("MIEN_GLTF_VALIDATOR_DIR", &dir)
        .output()
        .expect("node runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["errors"], 0, "{}: {v}", file.display());
    v["errors"].as_u64()
}

/// What three-vrm makes of `vrma` played on `vrm` (`tests/support/three_vrm.mjs`'s
/// report), or `None` where three-vrm is not installed in `target/three-vrm` (or
/// `MIEN_THREE_VRM_DIR`), with a note.
pub fn three_vrm_play(vrma: &Path, vrm: &Path) -> Option<serde_json::Value> {
    let dir = std::env::var_os("MIEN_THREE_VRM_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target/three-vrm"));
    let installed = ["three", "@pixiv/three-vrm", "@pixiv/three-vrm-animation"]
        .iter()
        .all(|p| {
            dir.join("node_modules")
                .join(p)
                .join("package.json")
                .is_file()
        });
    if !installed {
        eprintln!(
            "note: skipping the three-vrm check: three, @pixiv/three-vrm and @pixiv/three-vrm-animation are not installed in {}",
            dir.display()
        );
        return None;
    }
    let out = Command::new("node")
        .arg(root().join("tests/support/three_vrm.mjs"))
        .arg(vrma)
        .arg(vrm)
        .env("MIEN_THREE_VRM_DIR", &dir)
        .output()
        .expect("node runs");
    assert!(
        out.status.success(),
        "three-vrm fails on {} and {}: {}",
        vrma.display(),
        vrm.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    Some(serde_json::from_slice(&out.stdout).expect("three_vrm.mjs prints JSON"))
}
