//! Generates mien's demo voice lines: for each line, `assets/voices/<name>.wav` (16-bit
//! mono at espeak-ng's rate) and `assets/voices/<name>.TextGrid` (words and IPA phones
//! from libespeak-ng's own phoneme events).
//!
//! Usage: `cargo run --manifest-path tools/voicegen/Cargo.toml --release [-- OUT_DIR]`.

mod align;
mod check;
mod espeak;
mod ipa;
mod lines;
mod textgrid;

use std::path::PathBuf;
use std::process::ExitCode;

/// Leading silence added before each line, in seconds, so every clip starts at rest.
const LEAD_SILENCE_S: f64 = 0.25;

fn run() -> Result<(), String> {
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
        check::check(line.name, &wav_path, &tg_path, &tiers.phones)?;
    }
    Ok(())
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
