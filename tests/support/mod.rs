//! What the end-to-end tests share: running the `mien` binary, the repository
//! root, scratch folders and the output of a run as text.

#![allow(dead_code)] // each test binary uses its own part of it

use std::path::PathBuf;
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

/// A fresh, empty scratch folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mien-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

/// A run's standard output as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).expect("UTF-8 output")
}

/// A run's standard error as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}
