//! `mien lines` over generated batches of three-second lines with cue files, to
//! `arkit-csv`: lines per second and audio seconds per wall second, end to end (reading
//! the CSV and every recording and cue file, building each voice, sampling every frame,
//! writing and hashing every file, the summary). The target: 10,000 lines in under a
//! minute on 2 cores. `MIEN_LINES_BENCH_N` sets the batch of the printed run (default
//! 10,000); the criterion group times batches of 200.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};

/// The length of every generated line (seconds).
const LINE_S: f64 = 3.0;

/// Three-second recordings cut from the demo voices, each with a Rhubarb cue file of
/// mouth shapes every 80 ms (silence in the first and last quarter second), in `dir`.
fn voices(dir: &Path) -> Vec<(PathBuf, PathBuf)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::create_dir_all(dir).expect("a scratch folder");
    [
        "en_greeting",
        "en_bread",
        "es_greeting",
        "de_bread",
        "fr_greeting",
    ]
    .iter()
    .map(|name| {
        let mut reader = hound::WavReader::open(root.join(format!("assets/voices/{name}.wav")))
            .expect("a demo voice");
        let spec = reader.spec();
        let keep = (LINE_S * f64::from(spec.sample_rate)) as usize;
        let samples: Vec<i16> = reader.samples::<i16>().map(|s| s.unwrap_or(0)).collect();
        let wav = dir.join(format!("{name}.wav"));
        let mut writer = hound::WavWriter::create(&wav, spec).expect("a WAV is written");
        for i in 0..keep {
            writer
                .write_sample(samples.get(i).copied().unwrap_or(0))
                .expect("a sample is written");
        }
        writer.finalize().expect("the WAV is finished");
        let mut tsv = String::from("0.00\tX\n");
        let shapes = ["B", "C", "D", "B", "E", "F", "A", "C", "G", "H"];
        let mut t = 0.25;
        let mut i = 0;
        while t < LINE_S - 0.25 {
            tsv.push_str(&format!("{t:.2}\t{}\n", shapes[i % shapes.len()]));
            t += 0.08;
            i += 1;
        }
        tsv.push_str(&format!("{:.2}\tX\n{LINE_S:.2}\tX\n", LINE_S - 0.25));
        let cues = dir.join(format!("{name}.tsv"));
        std::fs::write(&cues, tsv).expect("the cues are written");
        (wav, cues)
    })
    .collect()
}

/// A LINES.csv of `n` lines over `voices`, in `dir`.
fn lines(dir: &Path, voices: &[(PathBuf, PathBuf)], n: usize) -> PathBuf {
    let mut csv = String::from("id,audio,cues,arc\n");
    for i in 0..n {
        let (wav, cues) = &voices[i % voices.len()];
        let arc = ["warm", "relief", ""][i % 3];
        csv.push_str(&format!(
            "line{i:05},{},{},{arc}\n",
            wav.display(),
            cues.display()
        ));
    }
    let path = dir.join(format!("lines-{n}.csv"));
    std::fs::write(&path, csv).expect("the lines are written");
    path
}

/// One run of `mien lines` into a fresh folder; its wall time.
fn run(csv: &Path, out: &Path) -> Duration {
    let _ = std::fs::remove_dir_all(out);
    let template = Path::new(env!("CARGO_MANIFEST_DIR")).join("timelines/line_template.ron");
    let start = Instant::now();
    let status = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args([
            "lines",
            csv.to_str().expect("a UTF-8 path"),
            "--template",
            template.to_str().expect("a UTF-8 path"),
            "--out",
            out.to_str().expect("a UTF-8 path"),
            "--formats",
            "arkit-csv",
        ])
        .stderr(std::process::Stdio::null())
        .status()
        .expect("mien runs");
    assert!(status.success(), "mien lines failed");
    start.elapsed()
}

fn batch(c: &mut Criterion) {
    let dir = std::env::temp_dir().join(format!("mien-bench-lines-{}", std::process::id()));
    let voices = voices(&dir);
    let small = lines(&dir, &voices, 200);
    let out = dir.join("out");
    let mut group = c.benchmark_group("lines_arkit_csv");
    group.sample_size(10);
    group.bench_function("200_three_second_lines", |b| b.iter(|| run(&small, &out)));
    group.finish();
    let n: usize = std::env::var("MIEN_LINES_BENCH_N")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000);
    let big = lines(&dir, &voices, n);
    let wall = run(&big, &out).as_secs_f64();
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    println!(
        "mien lines, {n} three-second lines with cue files to arkit-csv on {cores} core(s): {wall:.1} s, {:.0} lines/s, {:.0} audio seconds per wall second",
        n as f64 / wall,
        n as f64 * LINE_S / wall
    );
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group!(benches, batch);
criterion_main!(benches);
