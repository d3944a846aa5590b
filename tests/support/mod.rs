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

/// Runs the mien binary with `args` and asserts that it succeeds (its stderr is the
/// failure's message).
pub fn mien_ok(args: &[&str]) -> Output {
    let out = mien(args);
    assert!(out.status.success(), "{}", stderr(&out));
    out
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

/// The folder an npm tool was installed into (`$var`, else `target/<default>`), where
/// every one of `packages` is there and `node` runs; else why not.
fn npm_tool(var: &str, default: &str, packages: &[&str]) -> Result<PathBuf, String> {
    let dir = std::env::var_os(var)
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target").join(default));
    let installed = packages.iter().all(|p| {
        dir.join("node_modules")
            .join(p)
            .join("package.json")
            .is_file()
    });
    let node = || {
        Command::new("node")
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    };
    if !installed {
        Err(format!(
            "{} not installed in {}",
            packages.join(", "),
            dir.display()
        ))
    } else if !node() {
        Err("no node on the PATH".to_owned())
    } else {
        Ok(dir)
    }
}

/// Runs the node `script` (under the repository root) with `args`, the tool's folder
/// `dir` in `$var`; it must succeed (`what` names it in the failure) and print JSON.
fn node_json(script: &str, args: &[&Path], var: &str, dir: &Path, what: &str) -> serde_json::Value {
    let out = Command::new("node")
        .arg(root().join(script))
        .args(args)
        .env(var, dir)
        .output()
        .expect("node runs");
    assert!(
        out.status.success(),
        "{what}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{script} prints JSON: {e}"))
}

/// The validator's error count for `file`, or `None` where it cannot run (outside CI).
pub fn validator_errors(file: &Path) -> Option<u64> {
    let var = "MIEN_GLTF_VALIDATOR_DIR";
    let dir = match npm_tool(var, "gltf-validator", &["gltf-validator"]) {
        Ok(dir) => dir,
        Err(why) => {
            assert!(
                std::env::var("CI").map_or(true, |v| v != "true"),
                "the Khronos glTF-Validator is required under CI=true (npm install --prefix target/gltf-validator gltf-validator): {why}"
            );
            eprintln!("note: skipping the glTF-Validator check: {why}");
            return None;
        }
    };
    let what = format!("the validator on {}", file.display());
    let v = node_json(
        "crates/mien-rig/tests/validate.cjs",
        &[file],
        var,
        &dir,
        &what,
    );
    assert_eq!(v["errors"], 0, "{}: {v}", file.display());
    v["errors"].as_u64()
}

/// What three-vrm makes of `vrma` played on `vrm` (`tests/support/three_vrm.mjs`'s
/// report), or `None` where three-vrm is not installed in `target/three-vrm` (or
/// `MIEN_THREE_VRM_DIR`), with a note.
pub fn three_vrm_play(vrma: &Path, vrm: &Path) -> Option<serde_json::Value> {
    let var = "MIEN_THREE_VRM_DIR";
    let packages = ["three", "@pixiv/three-vrm", "@pixiv/three-vrm-animation"];
    let dir = match npm_tool(var, "three-vrm", &packages) {
        Ok(dir) => dir,
        Err(why) => {
            eprintln!("note: skipping the three-vrm check: {why}");
            return None;
        }
    };
    let what = format!("three-vrm on {} and {}", vrma.display(), vrm.display());
    Some(node_json(
        "tests/support/three_vrm.mjs",
        &[vrma, vrm],
        var,
        &dir,
        &what,
    ))
}
