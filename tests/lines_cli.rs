//! End-to-end tests of `mien lines` on real recordings: the demo voices (WAV with their
//! TextGrids), an Ogg Vorbis made from one with oggenc, Rhubarb cues timed from a
//! TextGrid, lines without cues, broken lines; shards, resumes and the Khronos validator.

mod support;

use std::collections::BTreeMap;
use std::path::Path;
use std::process::Command;

use support::{mien, root, scratch, stderr, validator_errors, voice};

/// The phones tier of a demo TextGrid as Rhubarb TSV (`start<TAB>shape`): silence X,
/// closures A, open vowels D, other vowels C, the rest B, at the aligner's times.
fn rhubarb_from_textgrid(grid: &str) -> String {
    let phones = &grid[grid.find("name = \"phones\"").unwrap()..];
    let mut out = String::new();
    let mut start = None;
    for line in phones.lines().map(str::trim) {
        if let Some(v) = line.strip_prefix("xmin = ") {
            start = Some(v.to_owned());
        } else if let Some(text) = line.strip_prefix("text = ") {
            let p = text.trim_matches('"');
            let shape = match p {
                "" => "X",
                "m" | "b" | "p" => "A",
                _ if p.starts_with(['a', 'ɑ', 'æ']) => "D",
                _ if p
                    .starts_with(['e', 'i', 'o', 'u', 'ɛ', 'ɪ', 'ʊ', 'ə', 'ɔ', 'ʌ', 'y', 'ø']) =>
                {
                    "C"
                }
                _ => "B",
            };
            out.push_str(&format!("{}\t{shape}\n", start.take().unwrap()));
        }
    }
    let xmax = grid
        .lines()
        .find_map(|l| l.trim().strip_prefix("xmax = "))
        .unwrap();
    out.push_str(&format!("{xmax}\tX\n"));
    out
}

/// Every file under `dir` (relative path → bytes), less the runs' own bookkeeping.
fn tree(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let rel = path.strip_prefix(base).unwrap().display().to_string();
            if rel.starts_with(".mien-lines-parts") || rel.starts_with(".mien-staging") {
                continue;
            }
            if path.is_dir() {
                walk(base, &path, out);
            } else {
                out.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// The summary's rows by id: (status, frames, files, error).
fn summary(dir: &Path) -> BTreeMap<String, Vec<String>> {
    let mut reader = csv::Reader::from_path(dir.join("lines.csv")).unwrap();
    assert_eq!(
        reader.headers().unwrap().iter().collect::<Vec<_>>(),
        ["id", "status", "duration_s", "frames", "files", "error"]
    );
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            (
                r[0].to_owned(),
                r.iter().skip(1).map(str::to_owned).collect(),
            )
        })
        .collect()
}

/// `mien lines CSV --template <the line template> --out OUT` with `extra` arguments.
fn lines(csv: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    let template = template();
    let mut args = vec![
        "lines",
        csv.to_str().unwrap(),
        "--template",
        &template,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    mien(&args)
}

fn template() -> String {
    root()
        .join("timelines/line_template.ron")
        .display()
        .to_string()
}

#[test]
fn mixed_real_lines_every_format_a_summary_and_exit_2() {
    let dir = scratch("lines-mixed");
    let grid = std::fs::read_to_string(voice("en_bread.TextGrid")).unwrap();
    std::fs::write(dir.join("en_bread.tsv"), rhubarb_from_textgrid(&grid)).unwrap();
    let ogg = root().join("tests/fixtures/lines/es_greeting.ogg");
    let csv = format!(
        "id,audio,cues,arc,text\n\
         en_greeting,{g},{gt},,\"Hello! My name is Mia. Welcome to our village.\"\n\
         es_ogg,{ogg},{est},warm,\"¡Hola! Me llamo Mia.\"\n\
         en_bread_rhubarb,{b},en_bread.tsv,relief,\n\
         fr_alone,{f},,,\n\
         missing,no_such.wav,,,\n\
         misfit,{b},{gt},,\"cues of another line\"\n",
        g = voice("en_greeting.wav"),
        gt = voice("en_greeting.TextGrid"),
        ogg = ogg.display(),
        est = voice("es_greeting.TextGrid"),
        b = voice("en_bread.wav"),
        f = voice("fr_greeting.wav"),
    );
    std::fs::write(dir.join("lines.csv"), csv).unwrap();
    let out = dir.join("out");
    let run = || {
        mien(&[
            "lines",
            dir.join("lines.csv").to_str().unwrap(),
            "--template",
            &template(),
            "--out",
            out.to_str().unwrap(),
            "--formats",
            "arkit-csv,a2f-json,glb,glb-anim,channels,vrma",
            "--jobs",
            "2",
        ])
    };
    let first = run();
    assert_eq!(first.status.code(), Some(2), "{}", stderr(&first));
    let err = stderr(&first);
    assert!(
        err.contains("4 written, 0 already complete, 2 failed, of 6"),
        "{err}"
    );
    let rows = summary(&out);
    assert_eq!(rows.len(), 6);
    assert_eq!(rows["missing"][0], "failed");
    assert!(
        rows["missing"][4].contains("lines.csv:6:9:")
            && rows["missing"][4].contains("no such file"),
        "{:?}",
        rows["missing"]
    );
    assert_eq!(rows["misfit"][0], "failed");
    assert!(
        rows["misfit"][4].contains("en_greeting.TextGrid"),
        "{:?}",
        rows["misfit"]
    );
    assert!(!out.join("missing").exists() && !out.join("misfit").exists());
    for id in ["en_greeting", "es_ogg", "en_bread_rhubarb", "fr_alone"] {
        let row = &rows[id];
        assert_eq!(row[0], "ok", "{id}: {row:?}");
        let frames: usize = row[2].parse().unwrap();
        let files: Vec<&str> = row[3].split(';').collect();
        assert_eq!(files.len(), 6, "{row:?}");
        for file in files {
            let (name, hash) = file.split_once('=').unwrap();
            let bytes = std::fs::read(out.join(id).join(name)).unwrap();
            use sha2::Digest;
            let digest: String = sha2::Sha256::digest(&bytes)
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect();
            assert_eq!(digest, hash, "{id}/{name}");
        }
        // Live Link Face's columns, one row per frame.
        let weights = std::fs::read_to_string(out.join(id).join("weights.csv")).unwrap();
        let header = weights.lines().next().unwrap();
        assert_eq!(header, mien_rig_header());
        assert_eq!(weights.lines().count(), frames + 1);
        for row in weights.lines().skip(1) {
            let cells: Vec<&str> = row.split(',').collect();
            assert_eq!(cells.len(), 63);
            assert_eq!(cells[1], "61");
            for w in &cells[2..54] {
                let w: f64 = w.parse().unwrap();
                assert!((0.0..=1.0).contains(&w));
            }
        }
        // The mouth moves: jawOpen somewhere well open.
        let jaw = header.split(',').position(|h| h == "JawOpen").unwrap();
        let widest = weights
            .lines()
            .skip(1)
            .map(|r| r.split(',').nth(jaw).unwrap().parse::<f64>().unwrap())
            .fold(0.0, f64::max);
        assert!(widest > 0.2, "{id}: jawOpen at most {widest}");
        // Audio2Face's layout.
        let a2f: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join(id).join("weights.json")).unwrap())
                .unwrap();
        assert_eq!(a2f["numFrames"], frames);
        assert_eq!(a2f["numPoses"], 52);
        assert_eq!(a2f["exportFps"], 60.0);
        assert_eq!(a2f["facsNames"].as_array().unwrap().len(), 52);
        assert_eq!(a2f["weightMat"].as_array().unwrap().len(), frames);
        // channels.csv as `mien play` writes it: its header and one row per frame.
        let channels = std::fs::read_to_string(out.join(id).join("channels.csv")).unwrap();
        assert!(channels.starts_with("time,"));
        assert_eq!(channels.lines().count(), frames + 1);
        // Both glTF files validate; the animation-only one is a small fraction.
        let full = out.join(id).join("animation.glb");
        let small = out.join(id).join("animation_only.glb");
        assert!(
            std::fs::metadata(&small).unwrap().len() * 10 < std::fs::metadata(&full).unwrap().len()
        );
        // VRM Animation: the presets' nodes, one weight per frame, the mouth moving.
        let vrma = out.join(id).join("animation.vrma");
        let gltf = gltf::Gltf::from_slice(&std::fs::read(&vrma).unwrap()).unwrap();
        let aa = gltf
            .nodes()
            .find(|n| n.name() == Some("aa"))
            .unwrap()
            .index();
        let animation = gltf.animations().next().unwrap();
        let channel = animation
            .channels()
            .find(|c| c.target().node().index() == aa)
            .unwrap();
        assert_eq!(channel.sampler().input().count(), frames);
        if id == "en_greeting" {
            validator_errors(&full);
            validator_errors(&small);
            validator_errors(&vrma);
        }
    }
    // A rerun skips the complete lines, writes the same summary, and fails the same way.
    let before = tree(&out);
    let second = run();
    assert_eq!(second.status.code(), Some(2));
    assert!(
        stderr(&second).contains("0 written, 4 already complete, 2 failed"),
        "{}",
        stderr(&second)
    );
    assert_eq!(tree(&out), before);
}

/// The Live Link Face header as the rig crate writes it.
fn mien_rig_header() -> String {
    let shapes = "EyeBlinkLeft,EyeLookDownLeft,EyeLookInLeft,EyeLookOutLeft,EyeLookUpLeft,EyeSquintLeft,EyeWideLeft,EyeBlinkRight,EyeLookDownRight,EyeLookInRight,EyeLookOutRight,EyeLookUpRight,EyeSquintRight,EyeWideRight,JawForward,JawRight,JawLeft,JawOpen,MouthClose,MouthFunnel,MouthPucker,MouthRight,MouthLeft,MouthSmileLeft,MouthSmileRight,MouthFrownLeft,MouthFrownRight,MouthDimpleLeft,MouthDimpleRight,MouthStretchLeft,MouthStretchRight,MouthRollLower,MouthRollUpper,MouthShrugLower,MouthShrugUpper,MouthPressLeft,MouthPressRight,MouthLowerDownLeft,MouthLowerDownRight,MouthUpperUpLeft,MouthUpperUpRight,BrowDownLeft,BrowDownRight,BrowInnerUp,BrowOuterUpLeft,BrowOuterUpRight,CheekPuff,CheekSquintLeft,CheekSquintRight,NoseSneerLeft,NoseSneerRight,TongueOut";
    format!(
        "Timecode,BlendShapeCount,{shapes},HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll"
    )
}

/// Writes `samples` (mono 16-bit at `rate`) to `path`.
fn write_wav(path: &Path, rate: u32, samples: &[i16]) {
    let spec = hound::WavSpec {
        channels: 1,
        sample_rate: rate,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut w = hound::WavWriter::create(path, spec).unwrap();
    for s in samples {
        w.write_sample(*s).unwrap();
    }
    w.finalize().unwrap();
}

/// The valence of track `warm` over time, from a line's channels.csv.
fn valence(channels: &str) -> Vec<(f64, f64)> {
    let mut lines = channels.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == "track.arc.valence")
        .unwrap();
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[0].parse().unwrap(), cells[col].parse().unwrap())
        })
        .collect()
}

/// When `series` first reaches `level` (interpolated between frames).
fn crossing(series: &[(f64, f64)], level: f64) -> f64 {
    let i = series.iter().position(|(_, v)| *v >= level).unwrap();
    let ((t0, v0), (t1, v1)) = (series[i - 1], series[i]);
    t0 + (level - v0) / (v1 - v0) * (t1 - t0)
}

#[test]
fn an_arc_keyed_from_at_0_to_at_1_moves_the_same_on_a_short_and_a_long_line() {
    let dir = scratch("lines-arc");
    let read = |name: &str| -> (u32, Vec<i16>) {
        let mut r = hound::WavReader::open(voice(name)).unwrap();
        let rate = r.spec().sample_rate;
        (rate, r.samples::<i16>().map(Result::unwrap).collect())
    };
    let (rate, greeting) = read("en_greeting.wav");
    let (_, bread) = read("en_bread.wav");
    // One second: "Hello!" and the pause after it. Six: two lines one after the other.
    write_wav(&dir.join("short.wav"), rate, &greeting[..rate as usize]);
    let joined: Vec<i16> = greeting.iter().chain(&bread).copied().collect();
    let long_s = joined.len() as f64 / f64::from(rate);
    assert!(long_s > 6.0);
    write_wav(&dir.join("long.wav"), rate, &joined);
    std::fs::write(
        dir.join("t.ron"),
        r#"(version: 1, characters: [(name: "Mia", tracks: [
            (name: "arc", keys: [(at: 0.0, mix: {"joy": 0}), (at: 1.0, mix: {"joy": 100})]),
        ])])"#,
    )
    .unwrap();
    std::fs::write(
        dir.join("lines.csv"),
        "id,audio\nshort,short.wav\nlong,long.wav\n",
    )
    .unwrap();
    let out = dir.join("out");
    let run = mien(&[
        "lines",
        dir.join("lines.csv").to_str().unwrap(),
        "--template",
        dir.join("t.ron").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--formats",
        "channels,arkit-csv",
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let series =
        |id: &str| valence(&std::fs::read_to_string(out.join(id).join("channels.csv")).unwrap());
    let (short, long) = (series("short"), series("long"));
    // The same start and end.
    assert_eq!(short[0].1, long[0].1);
    assert_eq!(short.last().unwrap().1, long.last().unwrap().1);
    let (v0, v1) = (short[0].1, short.last().unwrap().1);
    assert!(v1 > v0 + 0.1, "joy raises valence: {v0} → {v1}");
    // The rise spans each line's speech: from a quarter and three quarters of the way,
    // the key times; halfway is then at their midpoint on both lines.
    let span = |s: &[(f64, f64)]| {
        let (q1, q3) = (
            crossing(s, v0 + 0.25 * (v1 - v0)),
            crossing(s, v0 + 0.75 * (v1 - v0)),
        );
        let half = (q3 - q1) / 2.0;
        (q1 - half, q3 + half, crossing(s, v0 + 0.5 * (v1 - v0)))
    };
    let (s0, s1, s_mid) = span(&short);
    let (l0, l1, l_mid) = span(&long);
    assert!(
        s1 - s0 < 1.0 && l1 - l0 > 4.5,
        "spans {s0}..{s1} and {l0}..{l1}"
    );
    assert!(
        s0 >= 0.25 && l0 >= 0.25,
        "the voice starts at line.start_s (0.25)"
    );
    assert!(s1 <= 1.25 + 1e-6 && l1 <= 0.25 + long_s + 1e-6);
    for (mid, a, b) in [(s_mid, s0, s1), (l_mid, l0, l1)] {
        assert!((mid - (a + b) / 2.0).abs() < 1e-6, "{mid} vs {a}..{b}");
    }
    // The faces at the end (the voice silent, the arc at 1.0) are the same.
    let last = |id: &str| {
        let w = std::fs::read_to_string(out.join(id).join("weights.csv")).unwrap();
        let row = w.lines().last().unwrap().to_owned();
        row.split_once(',').unwrap().1.to_owned()
    };
    assert_eq!(last("short"), last("long"));
}

#[test]
fn shards_run_at_once_plus_a_resume_equal_one_run() {
    let dir = scratch("lines-shards");
    let mut csv = String::from("id,audio,cues\n");
    for (i, name) in [
        "en_greeting",
        "en_bread",
        "es_greeting",
        "de_bread",
        "fr_greeting",
    ]
    .iter()
    .enumerate()
    {
        let cues = if i % 2 == 0 {
            voice(&format!("{name}.TextGrid"))
        } else {
            String::new()
        };
        csv.push_str(&format!(
            "{name},{},{cues}\n",
            voice(&format!("{name}.wav"))
        ));
        csv.push_str(&format!(
            "{name}_again,{},\n",
            voice(&format!("{name}.wav"))
        ));
    }
    std::fs::write(dir.join("lines.csv"), csv).unwrap();
    let lines = dir.join("lines.csv");
    let args = |out: &Path| -> Vec<String> {
        vec![
            "lines".into(),
            lines.display().to_string(),
            "--template".into(),
            template(),
            "--out".into(),
            out.display().to_string(),
            "--formats".into(),
            "arkit-csv,glb-anim,channels".into(),
            "--jobs".into(),
            "1".into(),
        ]
    };
    let whole = dir.join("whole");
    let one = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(args(&whole))
        .output()
        .unwrap();
    assert!(one.status.success(), "{}", stderr(&one));
    // Three shards into one folder: two at once (by --shard and by Slurm's variables),
    // then the third as a Kubernetes Indexed Job.
    let split = dir.join("split");
    let spawn = |mut c: Command| c.spawn().unwrap();
    let mut a = Command::new(env!("CARGO_BIN_EXE_mien"));
    a.args(args(&split)).arg("--shard").arg("1/3");
    let mut b = Command::new(env!("CARGO_BIN_EXE_mien"));
    b.args(args(&split))
        .env("SLURM_ARRAY_TASK_ID", "2")
        .env("SLURM_ARRAY_TASK_MIN", "1")
        .env("SLURM_ARRAY_TASK_COUNT", "3");
    let (mut a, mut b) = (spawn(a), spawn(b));
    assert!(a.wait().unwrap().success() && b.wait().unwrap().success());
    assert!(!split.join("lines.csv").exists(), "a shard is still to run");
    let third = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(args(&split))
        .env("JOB_COMPLETION_INDEX", "2")
        .env("MIEN_SHARDS", "3")
        .output()
        .unwrap();
    assert!(third.status.success(), "{}", stderr(&third));
    assert!(
        stderr(&third).contains("(shard 3/3): 3 written"),
        "{}",
        stderr(&third)
    );
    assert_eq!(tree(&split), tree(&whole));
    // A run killed half way: one line gone, one whose record never landed. The rerun
    // makes those two again and skips the rest.
    std::fs::remove_dir_all(split.join("en_bread")).unwrap();
    std::fs::remove_file(split.join("de_bread/.mien-item.json")).unwrap();
    let resume = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(args(&split))
        .output()
        .unwrap();
    assert!(resume.status.success(), "{}", stderr(&resume));
    assert!(
        stderr(&resume).contains("2 written, 8 already complete, 0 failed"),
        "{}",
        stderr(&resume)
    );
    assert_eq!(tree(&split), tree(&whole));
    // The user's files in line folders: a note beside a line stays when the line is
    // made again (another format list), and a file the user edited is never replaced:
    // that line fails, with its file as the user left it; the format dropped goes.
    std::fs::write(split.join("es_greeting/notes.txt"), "take 2 is better").unwrap();
    std::fs::write(split.join("fr_greeting/weights.csv"), "edited by hand").unwrap();
    let mut fewer = args(&split);
    fewer[7] = "arkit-csv,channels".into();
    let remade = Command::new(env!("CARGO_BIN_EXE_mien"))
        .args(&fewer)
        .output()
        .unwrap();
    assert_eq!(remade.status.code(), Some(2), "{}", stderr(&remade));
    assert!(
        stderr(&remade).contains("9 written, 0 already complete, 1 failed")
            && stderr(&remade).contains("fr_greeting/weights.csv exists and mien did not write it"),
        "{}",
        stderr(&remade)
    );
    assert_eq!(
        std::fs::read_to_string(split.join("es_greeting/notes.txt")).unwrap(),
        "take 2 is better"
    );
    assert_eq!(
        std::fs::read_to_string(split.join("fr_greeting/weights.csv")).unwrap(),
        "edited by hand"
    );
    assert!(!split.join("es_greeting/animation_only.glb").exists());
    assert!(split.join("es_greeting/weights.csv").exists());
    assert_eq!(summary(&split)["fr_greeting"][0], "failed");
}

#[test]
fn a_folder_of_an_earlier_mien_lines_is_left_as_it_is() {
    let dir = scratch("lines-earlier");
    let out = dir.join("out");
    std::fs::create_dir_all(out.join("a")).unwrap();
    std::fs::write(out.join(".mien-lines"), "{}").unwrap();
    std::fs::write(out.join("a/weights.csv"), "old").unwrap();
    std::fs::write(
        dir.join("lines.csv"),
        format!("id,audio\na,{}\n", voice("en_bread.wav")),
    )
    .unwrap();
    let run = lines(&dir.join("lines.csv"), &out, &["--force"]);
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr(&run).contains("lines of an earlier mien"),
        "{}",
        stderr(&run)
    );
    assert_eq!(
        std::fs::read_to_string(out.join("a/weights.csv")).unwrap(),
        "old"
    );
    assert!(!out.join(".mien-batch").exists());
}

#[test]
fn a_bad_lines_file_fails_before_anything_is_written_and_a_bad_key_is_placed() {
    let dir = scratch("lines-bad");
    std::fs::write(dir.join("lines.csv"), "id,audio\nok,a.wav\nok,b.wav\n").unwrap();
    let out = dir.join("out");
    let run = lines(&dir.join("lines.csv"), &out, &[]);
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr(&run).contains("lines.csv:3:1: the id `ok` is used twice"),
        "{}",
        stderr(&run)
    );
    assert!(!out.exists());
    // A word one line lacks fails that line, placed in the template.
    std::fs::write(
        dir.join("t.ron"),
        "(version: 1, characters: [(name: \"Mia\", tracks: [\n  (keys: [(at_word: \"bread\", mix: {\"joy\": 50})]),\n])])",
    )
    .unwrap();
    let csv = format!(
        "id,audio,cues\nbread,{},{}\ngreeting,{},{}\n",
        voice("en_bread.wav"),
        voice("en_bread.TextGrid"),
        voice("en_greeting.wav"),
        voice("en_greeting.TextGrid")
    );
    std::fs::write(dir.join("lines.csv"), csv).unwrap();
    let run = mien(&[
        "lines",
        dir.join("lines.csv").to_str().unwrap(),
        "--template",
        dir.join("t.ron").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2));
    let rows = summary(&out);
    assert_eq!(rows["bread"][0], "ok");
    assert!(
        rows["greeting"][4].contains("t.ron:2:22: no word `bread`"),
        "{:?}",
        rows["greeting"]
    );
    // A template with a voice clip is refused, placed.
    std::fs::write(
        dir.join("t.ron"),
        format!(
            "(version: 1, characters: [(name: \"Mia\", voices: [(start_s: 0, audio: {:?})])])",
            voice("en_bread.wav")
        ),
    )
    .unwrap();
    let run = mien(&[
        "lines",
        dir.join("lines.csv").to_str().unwrap(),
        "--template",
        dir.join("t.ron").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2));
    assert!(
        stderr(&run).contains("t.ron:1:60: a template has no voice clips"),
        "{}",
        stderr(&run)
    );
}
