//! `mien experiment` end to end: a design's trials as tagged logs, a manifest and a
//! conditions file; resumed after a kill, in shards, and refused where it must be.

mod support;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use support::{mien, root, scratch, stderr, stdout};

fn design() -> String {
    root()
        .join("experiments/mouth-dampening.ron")
        .display()
        .to_string()
}

/// Every file under `dir` (hidden ones too) by relative path, with its bytes.
fn tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                let rel = path.strip_prefix(base).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn assert_same_tree(a: &Path, b: &Path) {
    let (ta, tb) = (tree(a), tree(b));
    assert_eq!(
        ta.keys().collect::<Vec<_>>(),
        tb.keys().collect::<Vec<_>>(),
        "the same files"
    );
    for (path, bytes) in &ta {
        assert!(bytes == &tb[path], "{path} differs");
    }
}

/// A CSV file as a header and rows of fields (no quoted fields in these files).
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    (header, rows)
}

fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

fn run_ok(args: &[&str]) -> String {
    let out = mien(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    stderr(&out)
}

#[test]
fn a_2_by_3_by_3_design_makes_18_tagged_logs_a_manifest_and_a_conditions_file() {
    let dir = scratch("experiment-full");
    let out = dir.join("out");
    run_ok(&["experiment", &design(), "--out", out.to_str().unwrap()]);
    let (mh, manifest) = csv(&out.join("manifest.csv"));
    assert_eq!(manifest.len(), 18);
    assert_eq!(manifest[0][column(&mh, "trial")], "greeting__full__g100");
    assert_eq!(manifest[17][column(&mh, "trial")], "bread__quarter__g0");
    let (ch, conditions) = csv(&out.join("conditions.csv"));
    assert_eq!(ch[..4], ["trial", "stimulus", "mouth", "gaze"]);
    let mut order: Vec<&str> = conditions.iter().map(|r| r[0].as_str()).collect();
    let listed: Vec<&str> = manifest.iter().map(|r| r[1].as_str()).collect();
    assert_ne!(order, listed, "the conditions file is shuffled");
    order.sort_unstable();
    let mut sorted = listed.clone();
    sorted.sort_unstable();
    assert_eq!(order, sorted, "every trial once");
    let design_json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("design.json")).unwrap()).unwrap();
    assert_eq!(design_json["trials"].as_array().unwrap().len(), 18);

    // Per trial: the tags, the gaze share, the mouth's opening.
    let mut peak: BTreeMap<(String, String), f64> = BTreeMap::new();
    for row in &manifest {
        let trial = &row[1];
        let log = out.join(&row[column(&mh, "log")]);
        let bytes = std::fs::read(&log).unwrap();
        let sha = &row[column(&mh, "log_sha256")];
        assert_eq!(sha.len(), 64);
        let (h, frames) = csv(&log);
        assert_eq!(h[..5], ["trial", "stimulus", "mouth", "gaze", "time"]);
        for name in [
            "LipAperture",
            "viseme.PP",
            "speech:OpenCloseJaw",
            "expression:CloseEyelidTopLeft",
            "gaze:direct",
            "gaze:target",
        ] {
            column(&h, name);
        }
        assert!(
            frames
                .iter()
                .all(|f| &f[0] == trial && f[2] == row[3] && f[3] == row[4])
        );
        let direct: f64 = row[4][1..].parse().unwrap();
        let on = column(&h, "gaze:direct");
        let share =
            frames.iter().filter(|f| f[on] == "1").count() as f64 / frames.len() as f64 * 100.0;
        assert!(
            (share - direct).abs() <= 10.0,
            "{trial}: {share} % at the viewer"
        );
        if direct == 100.0 {
            assert_eq!(share, 100.0);
        }
        if direct == 0.0 {
            assert_eq!(share, 0.0);
        }
        let ap = column(&h, "LipAperture");
        let pp = column(&h, "viseme.PP");
        let aperture: Vec<f64> = frames.iter().map(|f| f[ap].parse().unwrap()).collect();
        peak.insert(
            (row[2].clone(), row[3].clone()),
            aperture.iter().cloned().fold(0.0, f64::max),
        );
        // The lips still meet on p/b/m while any speech remains.
        let closures: Vec<f64> = frames
            .iter()
            .zip(&aperture)
            .filter(|(f, _)| f[pp].parse::<f64>().unwrap() >= 0.99)
            .map(|(_, a)| *a)
            .collect();
        if row[1].starts_with("bread") {
            assert!(!closures.is_empty(), "{trial}: bread has a b");
        }
        assert!(
            closures.iter().all(|&a| a < 1.0),
            "{trial}: open lips on p/b/m: {closures:?}"
        );
        assert!(!bytes.is_empty());
    }
    for stimulus in ["greeting", "bread"] {
        let p = |m: &str| peak[&(stimulus.to_owned(), m.to_owned())];
        let (full, half, quarter) = (p("full"), p("half"), p("quarter"));
        assert!(
            half < 0.7 * full && half > 0.4 * full,
            "{stimulus}: {full} {half}"
        );
        assert!(
            quarter < 0.7 * half && quarter > 0.2 * full,
            "{stimulus}: {half} {quarter}"
        );
    }
    // A second run finds everything done and changes nothing.
    let before = tree(&out);
    let note = run_ok(&["experiment", &design(), "--out", out.to_str().unwrap()]);
    assert!(note.contains("0 written, 18 already complete"), "{note}");
    assert!(tree(&out) == before);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A design of `n` conditions of one stimulus, written into `dir`.
fn many_trials(dir: &Path, n: usize) -> PathBuf {
    let stimulus = root().join("experiments/stimuli/greeting.ron");
    let conditions: Vec<String> = (0..n)
        .map(|i| format!("(name: \"c{i}\", direct_gaze: {})", (i * 37) % 101))
        .collect();
    let text = format!(
        "(version: 1, name: \"many\", seed: 3, stimuli: [(name: \"s\", timeline: {:?})], conditions: [{}])",
        stimulus.display().to_string(),
        conditions.join(", ")
    );
    let path = dir.join("many.ron");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_run_killed_mid_way_resumes_to_the_same_bytes() {
    let dir = scratch("experiment-kill");
    let design = many_trials(&dir, 16);
    let design = design.to_str().unwrap();
    let reference = dir.join("reference");
    run_ok(&["experiment", design, "--out", reference.to_str().unwrap()]);

    let killed = dir.join("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(["experiment", design, "--out", killed.to_str().unwrap()])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Kill it (SIGKILL) as soon as a few trials are in place.
    let started = std::time::Instant::now();
    while started.elapsed().as_secs() < 30 {
        let done = std::fs::read_dir(killed.join("trials"))
            .map(|d| {
                d.filter_map(Result::ok)
                    .filter(|e| e.path().join(".mien-item.json").exists())
                    .count()
            })
            .unwrap_or(0);
        if done >= 3 {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(
        !killed.join("manifest.csv").exists(),
        "the run was killed before it finished"
    );
    // And a trial killed while its files moved into place: its record is there (it
    // moves first), its log still in the staging folder its manifest names.
    let one = killed.join("trials/s__c1");
    std::fs::create_dir_all(&one).unwrap();
    let staging = one.join(".mien-staging-4242424");
    std::fs::create_dir_all(&staging).unwrap();
    std::fs::write(staging.join("channels.csv"), "trial,stimulus\ns__c1,s").unwrap();
    std::fs::write(
        one.join(".mien-item.json"),
        std::fs::read(reference.join("trials/s__c1/.mien-item.json")).unwrap(),
    )
    .unwrap();
    let _ = std::fs::remove_file(one.join("channels.csv"));
    let mut manifest: serde_json::Value = serde_json::from_slice(
        &std::fs::read(reference.join("trials/s__c1/.mien-output")).unwrap(),
    )
    .unwrap();
    manifest["staging"] = serde_json::Value::from(".mien-staging-4242424");
    std::fs::write(one.join(".mien-output"), manifest.to_string()).unwrap();
    let note = run_ok(&["experiment", design, "--out", killed.to_str().unwrap()]);
    assert!(note.contains("all 16 trials are complete"), "{note}");
    assert_same_tree(&reference, &killed);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn shards_in_one_folder_and_a_resume_equal_an_unsharded_run() {
    let dir = scratch("experiment-shards");
    let design = many_trials(&dir, 7);
    let design = design.to_str().unwrap();
    let whole = dir.join("whole");
    run_ok(&["experiment", design, "--out", whole.to_str().unwrap()]);
    let shared = dir.join("shared");
    let shared_s = shared.to_str().unwrap();
    let first = run_ok(&["experiment", design, "--out", shared_s, "--shard", "1/3"]);
    assert!(
        first.contains("3 of 7 trials here") && first.contains("manifest.csv is written by"),
        "{first}"
    );
    assert!(!shared.join("manifest.csv").exists());
    // Shard 2 as a Slurm array task (ids 5..7), shard 3 as a Kubernetes Indexed Job.
    let slurm = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(["experiment", design, "--out", shared_s])
        .env("SLURM_ARRAY_TASK_ID", "6")
        .env("SLURM_ARRAY_TASK_MIN", "5")
        .env("SLURM_ARRAY_TASK_COUNT", "3")
        .output()
        .unwrap();
    assert!(
        slurm.status.success() && stderr(&slurm).contains("shard 2/3 from the Slurm"),
        "{}",
        stderr(&slurm)
    );
    let k8s = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(["experiment", design, "--out", shared_s])
        .env("JOB_COMPLETION_INDEX", "2")
        .env("MIEN_SHARDS", "3")
        .output()
        .unwrap();
    assert!(k8s.status.success(), "{}", stderr(&k8s));
    // The last shard found every trial done and wrote the manifest; a plain run adds nothing.
    let resume = run_ok(&["experiment", design, "--out", shared_s]);
    assert!(resume.contains("0 written, 7 already complete"), "{resume}");
    assert_same_tree(&whole, &shared);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_dry_run_lists_the_trials_and_writes_nothing() {
    let dir = scratch("experiment-dry");
    let out = dir.join("out");
    let run = mien(&[
        "experiment",
        &design(),
        "--out",
        out.to_str().unwrap(),
        "--dry-run",
        "--shard",
        "2/4",
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let text = stdout(&run);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "index,trial,stimulus,mouth,gaze,in_this_shard,done"
    );
    assert_eq!(lines.len(), 19);
    assert_eq!(lines[2], "1,greeting__full__g50,greeting,full,g50,1,0");
    assert!(!out.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_changed_design_bad_input_and_foreign_folders_are_refused() {
    let dir = scratch("experiment-refused");
    let design = many_trials(&dir, 2);
    let design_s = design.to_str().unwrap();
    let out = dir.join("out");
    let out_s = out.to_str().unwrap();
    run_ok(&["experiment", design_s, "--out", out_s]);
    let text = std::fs::read_to_string(&design).unwrap();
    std::fs::write(&design, text.replace("seed: 3", "seed: 4")).unwrap();
    let refused = mien(&["experiment", design_s, "--out", out_s]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(
        stderr(&refused).contains("different experiment"),
        "{}",
        stderr(&refused)
    );
    let forced = run_ok(&["experiment", design_s, "--out", out_s, "--force"]);
    assert!(forced.contains("2 written"), "{forced}");

    std::fs::write(&design, text.replace("direct_gaze: 0", "direct_gaze: 120")).unwrap();
    let bad = mien(&["experiment", design_s, "--out", out_s]);
    assert_eq!(bad.status.code(), Some(2));
    let message = stderr(&bad);
    assert!(
        message.contains("many.ron:1:") && message.contains("direct_gaze 120 is outside 0..100"),
        "{message}"
    );

    let foreign = dir.join("foreign");
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("notes.txt"), "mine").unwrap();
    std::fs::write(&design, &text).unwrap();
    let refused = mien(&["experiment", design_s, "--out", foreign.to_str().unwrap()]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(
        stderr(&refused).contains("mien did not write it"),
        "{}",
        stderr(&refused)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn renders_and_bakes_land_in_each_trial_and_resume_to_the_same_bytes() {
    let dir = scratch("experiment-render");
    let stimulus = root().join("experiments/stimuli/bread.ron");
    let design = dir.join("styles.ron");
    let text = format!(
        "(version: 1, name: \"styles\", stimuli: [(name: \"bread\", timeline: {:?})],
          conditions: [(name: \"real\"), (name: \"draw\", style: drawing)],
          outputs: [channels, frames, glb], render: (size: 32))",
        stimulus.display().to_string()
    );
    std::fs::write(&design, &text).unwrap();
    let out = dir.join("out");
    let (design_s, out_s) = (design.to_str().unwrap(), out.to_str().unwrap());
    run_ok(&["experiment", design_s, "--out", out_s]);
    let trial = out.join("trials/bread__draw");
    let (_, rows) = csv(&trial.join("channels.csv"));
    let frames = std::fs::read_dir(trial.join("frames")).unwrap().count();
    assert_eq!(frames, rows.len(), "one image per logged frame");
    assert!(trial.join("animation.glb").exists());
    assert_ne!(
        std::fs::read(trial.join("frames/000080.png")).unwrap(),
        std::fs::read(out.join("trials/bread__real/frames/000080.png")).unwrap(),
        "the level's style"
    );
    let (mh, manifest) = csv(&out.join("manifest.csv"));
    assert_eq!(
        manifest[1][column(&mh, "frames")],
        "trials/bread__draw/frames/"
    );
    assert_eq!(manifest[1][column(&mh, "glb_sha256")].len(), 64);
    let before = tree(&out);
    std::fs::remove_file(trial.join("frames/000007.png")).unwrap();
    let note = run_ok(&["experiment", design_s, "--out", out_s]);
    assert!(note.contains("1 written, 1 already complete"), "{note}");
    assert!(tree(&out) == before, "the redone trial has the same bytes");

    // A movie needs ffmpeg: without it the run says so and writes nothing.
    let one = text
        .replace("frames, glb", "render")
        .replace(", (name: \"draw\", style: drawing)", "");
    std::fs::write(&design, one).unwrap();
    let movie = dir.join("movie");
    let run = mien(&["experiment", design_s, "--out", movie.to_str().unwrap()]);
    if std::process::Command::new("ffmpeg")
        .arg("-version")
        .output()
        .is_ok()
    {
        assert!(run.status.success(), "{}", stderr(&run));
        assert!(movie.join("trials/bread__real/movie.mp4").exists());
        let (ch, conditions) = csv(&movie.join("conditions.csv"));
        assert!(
            conditions
                .iter()
                .any(|r| r[column(&ch, "movie")] == "trials/bread__real/movie.mp4")
        );
    } else {
        assert_eq!(run.status.code(), Some(1));
        assert!(stderr(&run).contains("needs ffmpeg"), "{}", stderr(&run));
        assert!(!movie.exists());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
