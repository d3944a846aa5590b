//! `mien play` streaming its output: the time to write a minute of frames, and the peak
//! resident memory of writing an hour of 60 fps JSON (which must stay well under 1 GB,
//! whatever the timeline's length, because frames are written one by one).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};

/// A timeline of `seconds` at 60 fps with an emotion arc, written into `dir`.
fn timeline(dir: &Path, seconds: f64) -> PathBuf {
    std::fs::create_dir_all(dir).expect("a scratch folder");
    let path = dir.join(format!("play-{seconds}.ron"));
    std::fs::write(
        &path,
        format!(
            r#"(
    version: 1,
    fps: 60,
    duration_s: {seconds},
    characters: [(
        name: "Mia",
        tracks: [(name: "mood", keys: [
            (time_s: 0.0, mix: {{"joy": 30}}),
            (time_s: {half}, mix: {{"sadness": 80, "anger": 20}}, ease: smooth),
            (time_s: {seconds}, mix: {{"surprise": 70}}, ease: smooth),
        ])],
    )],
)"#,
            half = seconds / 2.0
        ),
    )
    .expect("the timeline is written");
    path
}

/// Runs `mien play` to a null sink and returns its wall time and peak resident set (VmHWM, bytes).
fn play(path: &Path, format: &str) -> (Duration, u64) {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args([
            "play",
            path.to_str().expect("a UTF-8 path"),
            "--format",
            format,
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("mien runs");
    let status = format!("/proc/{}/status", child.id());
    let mut peak = 0;
    loop {
        if let Ok(text) = std::fs::read_to_string(&status)
            && let Some(kb) = text
                .lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        {
            peak = peak.max(kb * 1024);
        }
        if child.try_wait().expect("mien can be waited for").is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    (start.elapsed(), peak)
}

fn streaming(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("mien-bench-play-{}", std::process::id()));
    let minute = timeline(&dir, 60.0);
    let mut group = c.benchmark_group("play_one_minute_60fps");
    group.sample_size(10);
    for format in ["csv", "json"] {
        group.bench_function(format, |b| b.iter(|| play(&minute, format)));
    }
    group.finish();
    let hour = timeline(&dir, 3600.0);
    let (time, peak) = play(&hour, "json");
    println!(
        "play --format json of one hour at 60 fps (216,001 frames): {:.1} s, peak resident memory {:.1} MB",
        time.as_secs_f64(),
        peak as f64 / 1e6
    );
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, streaming);
criterion_main!(benches);
