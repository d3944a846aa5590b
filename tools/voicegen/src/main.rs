//! Generates mien's demo voice lines: for each line, `assets/voices/<name>.wav` (16-bit
//! mono at espeak-ng's rate) and `assets/voices/<name>.TextGrid` (words and IPA phones
//! from libespeak-ng's own phoneme events).
//!
//! Usage: `cargo run --manifest-path tools/voicegen/Cargo.toml --release [-- OUT_DIR]`.
//!
//! With `--lines lines.txt --voice it --out DIR` it makes placeholder lines instead: one
//! line of speech per non-empty line of the text file, in any espeak-ng voice, written
//! as `DIR/<voice>_<NNNN>.wav` and `.TextGrid` with a `DIR/lines.csv` that `mien lines`
//! reads (id, audio, cues, text). A line whose check fails is reported with where it
//! failed (the time of a silence interval that carries sound) and the others are made.

mod align;
mod check;
mod espeak;
mod ipa;
mod lines;
mod placeholder;
mod textgrid;

use std::path::PathBuf;
use std::process::ExitCode;

/// Leading silence added before each line, in seconds, so every clip starts at rest.
const LEAD_SILENCE_S: f64 = 0.25;

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--lines") {
        return placeholder::run(&args);
    }
    let out_dir = match std::env::args_os().nth(1) {
        Some(dir) => PathBuf::from(dir),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../assets/voices"),
    };
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let engine = espeak::Espeak::new()?;
    println!("espeak-ng {}", engine.version());
    let extra = match std::env::var("VOICEGEN_LINES") {
        Ok(path) => std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?,
        Err(_) => String::new(),
    };
    let mut owned: Vec<lines::Line> = Vec::new();
    for row in extra.lines().filter(|l| !l.trim().is_empty()) {
        let mut cols = row.splitn(3, '\t');
        match (cols.next(), cols.next(), cols.next()) {
            (Some(name), Some(voice), Some(text)) => owned.push(lines::Line {
                name: Box::leak(name.to_string().into_boxed_str()),
                voice: Box::leak(voice.to_string().into_boxed_str()),
                text: Box::leak(text.to_string().into_boxed_str()),
            }),
            _ => {
                return Err(format!(
                    "VOICEGEN_LINES: expected NAME<tab>VOICE<tab>TEXT, found {row:?}"
                ));
            }
        }
    }
    // VOICEGEN_LINES (name, voice and text separated by tabs, one line each) replaces
    // the demo lines, e.g. to make a tuning set.
    let chosen: &[lines::Line] = if owned.is_empty() {
        lines::LINES
    } else {
        &owned
    };
    for line in chosen {
        let (wav_path, tg_path, phones) = write_line(&engine, line, &out_dir)?;
        check::check(line.name, &wav_path, &tg_path, &phones)?;
    }
    Ok(())
}

/// Synthesises `line` into `out_dir` (`<name>.wav` and `<name>.TextGrid`); returns their
/// paths and the phones, for the check.
pub(crate) fn write_line(
    engine: &espeak::Espeak,
    line: &lines::Line,
    out_dir: &std::path::Path,
) -> Result<(PathBuf, PathBuf, Vec<align::Interval>), String> {
    {
        let synth = engine.synthesize(line.voice, line.text)?;
        let offset = (LEAD_SILENCE_S * f64::from(synth.sample_rate)).round() as usize;
        let mut samples = vec![0i16; offset];
        samples.extend_from_slice(&synth.samples);
        let total = samples.len();
        let tiers = align::align(&synth.events, line.text, offset, total)
            .map_err(|e| format!("{}: {e}", line.name))?;

        let wav_path = out_dir.join(format!("{}.wav", line.name));
        let spec = hound::WavSpec {
            channels: 1,
            sample_rate: synth.sample_rate,
            bits_per_sample: 16,
            sample_format: hound::SampleFormat::Int,
        };
        let mut writer = hound::WavWriter::create(&wav_path, spec)
            .map_err(|e| format!("{}: {e}", wav_path.display()))?;
        for &s in &samples {
            writer
                .write_sample(s)
                .map_err(|e| format!("{}: {e}", wav_path.display()))?;
        }
        writer
            .finalize()
            .map_err(|e| format!("{}: {e}", wav_path.display()))?;

        let tg_path = out_dir.join(format!("{}.TextGrid", line.name));
        let tg = textgrid::write(
            &[("words", &tiers.words), ("phones", &tiers.phones)],
            total,
            synth.sample_rate,
        );
        std::fs::write(&tg_path, tg).map_err(|e| format!("{}: {e}", tg_path.display()))?;
        Ok((wav_path, tg_path, tiers.phones))
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
