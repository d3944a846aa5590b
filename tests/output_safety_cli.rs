//! End-to-end tests of what mien may touch: sequences of `bake`, `render` and `play`
//! with and without `--force` never delete or truncate a file mien did not write; a
//! full disk or a kill leaves no half-written file; `--sandbox` holds; the binary
//! works away from its source tree.

mod support;

use support::{mien, root, scratch, stderr};

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A two-second timeline with one emotion key and no voice, in `dir`.
fn short_timeline(dir: &Path, seconds: f64) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join("short.ron");
    std::fs::write(
        &path,
        format!(
            r#"(
    version: 1,
    fps: 12,
    duration_s: {seconds},
    characters: [
        (
            name: "Ana",
            tracks: [(name: "mood", keys: [(time_s: 0.0, mix: {{"joy": 80}})])],
        ),
    ],
)"#
        ),
    )
    .unwrap();
    path
}

/// Every regular file under `dir` (relative path → bytes), the staging folders included.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                let rel = path
                    .strip_prefix(base)
                    .unwrap()
                    .to_string_lossy()
                    .into_owned();
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn run_ok(args: &[&str]) {
    let out = mien(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
}

#[test]
fn no_sequence_of_commands_touches_the_users_files() {
    let dir = scratch("safety-sequence");
    let timeline = short_timeline(&dir, 0.5);
    let timeline = timeline.to_str().unwrap();
    let out = dir.join("out");
    std::fs::create_dir_all(out.join("notes")).unwrap();
    std::fs::write(out.join("mine.txt"), "the user's").unwrap();
    std::fs::write(out.join("notes/n.txt"), "the user's too").unwrap();
    let out_s = out.to_str().unwrap();

    let refused = mien(&["bake", timeline, "--out", out_s]);
    assert_eq!(refused.status.code(), Some(2), "{}", stderr(&refused));
    assert!(stderr(&refused).contains("--force"), "{}", stderr(&refused));

    run_ok(&["bake", timeline, "--out", out_s, "--force"]);
    // Marked now, the folder takes later runs without --force, which touch only mien's files.
    run_ok(&["render", timeline, "--out", out_s, "--size", "48"]);
    let rendered = files(&out);
    assert!(rendered.contains_key("frames/000000.png"));
    assert!(rendered.contains_key("contact.png"));
    run_ok(&["bake", timeline, "--out", out_s]);
    let after_bake = files(&out);
    for kept in ["frames/000000.png", "frames/000006.png", "contact.png"] {
        assert_eq!(
            after_bake[kept], rendered[kept],
            "bake keeps the render's {kept}"
        );
    }
    std::fs::create_dir_all(out.join("frames/mine")).unwrap();
    std::fs::write(out.join("frames/mine/keep.txt"), "keep").unwrap();
    // A shorter render drops its own stale frames and nothing else.
    let shorter = short_timeline(&dir.join("shorter"), 0.25);
    run_ok(&[
        "render",
        shorter.to_str().unwrap(),
        "--out",
        out_s,
        "--size",
        "48",
        "--force",
    ]);
    let now = files(&out);
    assert!(now.contains_key("frames/000003.png") && !now.contains_key("frames/000004.png"));
    assert!(now["mine.txt"] == b"the user's");
    assert!(now["notes/n.txt"] == b"the user's too");
    assert!(now["frames/mine/keep.txt"] == b"keep");

    // A user's file with an output's name is never replaced, --force or not.
    std::fs::write(out.join("channels.csv"), "edited by the user").unwrap();
    let refused = mien(&["bake", timeline, "--out", out_s, "--force"]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(
        stderr(&refused).contains("mien did not write it"),
        "{}",
        stderr(&refused)
    );
    assert_eq!(
        std::fs::read(out.join("channels.csv")).unwrap(),
        b"edited by the user"
    );

    // `--out /` with --force cannot empty anything: nothing of the root is mien's.
    let planted = dir.join("planted");
    std::fs::create_dir_all(&planted).unwrap();
    std::fs::write(planted.join("precious.doc"), "x").unwrap();
    std::fs::write(planted.join(".mien-output"), "anything at all").unwrap();
    let refused = mien(&[
        "bake",
        timeline,
        "--out",
        planted.to_str().unwrap(),
        "--force",
    ]);
    assert_eq!(refused.status.code(), Some(2));
    assert_eq!(std::fs::read(planted.join("precious.doc")).unwrap(), b"x");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(unix)]
#[test]
fn a_full_disk_leaves_the_folder_as_it_was() {
    // RLIMIT_FSIZE makes every write past 40 kB fail as a full disk would (EFBIG, with
    // SIGXFSZ ignored), however big the disk really is.
    let dir = scratch("safety-full-disk");
    let timeline = short_timeline(&dir, 3.0);
    let out = dir.join("out");
    run_ok(&[
        "bake",
        timeline.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let before = files(&out);
    let limited = |args: &str| {
        Command::new("sh")
            .arg("-c")
            .arg(format!("trap '' XFSZ; ulimit -f 40; exec \"$0\" {args}"))
            .arg(env!("CARGO_BIN_EXE_mien"))
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    let failed = limited("bake short.ron --out out");
    assert_eq!(failed.status.code(), Some(1), "{}", stderr(&failed));
    assert!(
        stderr(&failed).contains("cannot write"),
        "{}",
        stderr(&failed)
    );
    assert_eq!(
        files(&out),
        before,
        "the folder is exactly as it was, no temporaries"
    );

    let failed = limited("play short.ron --out frames.csv");
    assert_eq!(failed.status.code(), Some(1), "{}", stderr(&failed));
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(
        !left.iter().any(|n| n.contains("frames.csv")),
        "no half file and no temporary: {left:?}"
    );
    // With room again, the same run writes the whole file.
    run_ok(&[
        "play",
        timeline.to_str().unwrap(),
        "--out",
        dir.join("frames.csv").to_str().unwrap(),
    ]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_killed_render_leaves_no_half_written_file() {
    let dir = scratch("safety-kill");
    let timeline = short_timeline(&dir, 120.0);
    let out = dir.join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args([
            "render",
            timeline.to_str().unwrap(),
            "--size",
            "32",
            "--out",
        ])
        .arg(&out)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Kill it in the middle: once frames are being written.
    let started = std::time::Instant::now();
    loop {
        let writing = std::fs::read_dir(&out).ok().is_some_and(|entries| {
            entries.filter_map(Result::ok).any(|e| {
                e.file_name()
                    .to_string_lossy()
                    .starts_with(".mien-staging-")
                    && std::fs::read_dir(e.path().join("frames"))
                        .is_ok_and(|mut f| f.nth(5).is_some())
            })
        });
        if writing || started.elapsed() > std::time::Duration::from_secs(60) {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the render of 1,441 frames ended before it could be killed"
    );
    child.kill().unwrap();
    child.wait().unwrap();
    // Whatever was there at the kill: no output at its final name, only staging.
    if out.exists() {
        for rel in files(&out).keys() {
            assert!(
                rel.starts_with(".mien-staging-") || rel == ".mien-output",
                "{rel} is at its final name although the run never finished"
            );
        }
    }
    let shorter = short_timeline(&dir.join("again"), 0.25);
    run_ok(&[
        "render",
        shorter.to_str().unwrap(),
        "--size",
        "32",
        "--out",
        out.to_str().unwrap(),
        "--force",
    ]);
    for rel in files(&out).keys() {
        assert!(
            !rel.starts_with(".mien-staging-"),
            "the next run clears {rel}"
        );
        if let Some(png) = rel.strip_suffix(".png") {
            let bytes = std::fs::read(out.join(rel)).unwrap();
            assert!(bytes.ends_with(b"IEND\xaeB`\x82"), "{png}.png is whole");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn play_refuses_to_replace_without_force_and_replaces_whole_with_it() {
    let dir = scratch("safety-play");
    let timeline = short_timeline(&dir, 0.5);
    let target = dir.join("frames.json");
    std::fs::write(&target, "the user's").unwrap();
    let args = [
        "play",
        timeline.to_str().unwrap(),
        "--format",
        "json",
        "--out",
        target.to_str().unwrap(),
    ];
    let refused = mien(&args);
    assert_eq!(refused.status.code(), Some(2));
    assert_eq!(std::fs::read(&target).unwrap(), b"the user's");
    let mut forced = args.to_vec();
    forced.push("--force");
    run_ok(&forced);
    let doc: serde_json::Value = serde_json::from_slice(&std::fs::read(&target).unwrap()).unwrap();
    assert_eq!(doc["frames"].as_array().unwrap().len(), 7);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(unix)]
#[test]
fn the_sandbox_holds_for_reads_and_writes() {
    let dir = scratch("safety-sandbox");
    let inside = dir.join("inside");
    std::fs::create_dir_all(&inside).unwrap();
    let timeline = short_timeline(&inside, 0.5);
    let sandbox = inside.to_str().unwrap();
    std::fs::write(dir.join("secret.ron"), "x").unwrap();
    std::os::unix::fs::symlink(dir.join("secret.ron"), inside.join("link.ron")).unwrap();
    let cases: Vec<Vec<String>> = vec![
        vec![
            "check".into(),
            inside.join("link.ron").display().to_string(),
        ],
        vec![
            "play".into(),
            timeline.display().to_string(),
            "--out".into(),
            dir.join("x.csv").display().to_string(),
        ],
        vec![
            "bake".into(),
            timeline.display().to_string(),
            "--out".into(),
            inside.join("../out").display().to_string(),
        ],
        vec![
            "eval".into(),
            "--point".into(),
            "1,2,3".into(),
            "--rules".into(),
            dir.join("secret.ron").display().to_string(),
        ],
    ];
    for args in cases {
        let mut with = args.clone();
        with.extend(["--sandbox".to_owned(), sandbox.to_owned()]);
        let refs: Vec<&str> = with.iter().map(String::as_str).collect();
        let out = mien(&refs);
        assert_eq!(out.status.code(), Some(2), "{with:?}: {}", stderr(&out));
        assert!(
            stderr(&out).contains("leaves the sandbox"),
            "{with:?}: {}",
            stderr(&out)
        );
    }
    assert!(!dir.join("x.csv").exists() && !dir.join("out").exists());
    run_ok(&[
        "bake",
        timeline.to_str().unwrap(),
        "--out",
        inside.join("out").to_str().unwrap(),
        "--sandbox",
        sandbox,
    ]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_binary_works_without_its_source_tree() {
    let dir = scratch("safety-standalone");
    let binary = dir.join("mien");
    std::fs::copy(env!("CARGO_BIN_EXE_mien"), &binary).unwrap();
    let timeline = short_timeline(&dir, 0.5);
    assert!(!dir.join("assets").exists() && *dir != *root());
    for args in [
        vec!["check", "short.ron"],
        vec!["bake", "short.ron"],
        vec!["render", "short.ron", "--size", "32"],
        vec!["eval", "--mix", "joy=50"],
    ] {
        // A test thread spawning a process while the copy was open for writing holds
        // that descriptor for a moment ("text file busy"): try again shortly.
        let run = || {
            Command::new(&binary)
                .args(&args)
                .current_dir(&dir)
                .env("CARGO_MANIFEST_DIR", "/nonexistent")
                .output()
        };
        let mut out = run();
        for _ in 0..50 {
            match &out {
                Err(e) if e.raw_os_error() == Some(26) => {
                    std::thread::sleep(std::time::Duration::from_millis(100));
                    out = run();
                }
                _ => break,
            }
        }
        let out = out.unwrap();
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    }
    assert!(timeline.exists());
    assert!(dir.join("out/short/animation.glb").is_file());
    assert!(dir.join("out/short/frames/000006.png").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}
