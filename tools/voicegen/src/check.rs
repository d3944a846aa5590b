//! A cheap listen-check of the written files: the WAV's duration equals the TextGrid's
//! `xmax`, phones carry energy and silences do not.

use crate::align::Interval;
use std::path::Path;

/// The RMS of `samples[start..end]` in dB relative to full scale (−∞ for digital silence).
fn rms_db(samples: &[i16], start: usize, end: usize) -> f64 {
    let span = &samples[start.min(samples.len())..end.min(samples.len())];
    if span.is_empty() {
        return f64::NEG_INFINITY;
    }
    let sum: f64 = span.iter().map(|&s| (f64::from(s) / 32768.0).powi(2)).sum();
    10.0 * (sum / span.len() as f64).log10()
}

/// Below this RMS a span counts as silent.
const SILENT_DBFS: f64 = -60.0;

/// Reads back `wav` and `textgrid` and prints one line of checks; returns an error when
/// the durations disagree.
pub fn check(name: &str, wav: &Path, textgrid: &Path, phones: &[Interval]) -> Result<(), String> {
    let mut reader = hound::WavReader::open(wav).map_err(|e| format!("{}: {e}", wav.display()))?;
    let rate = reader.spec().sample_rate;
    let samples: Vec<i16> = reader
        .samples::<i16>()
        .collect::<Result<_, _>>()
        .map_err(|e| format!("{}: {e}", wav.display()))?;
    let wav_s = samples.len() as f64 / f64::from(rate);
    let tg =
        std::fs::read_to_string(textgrid).map_err(|e| format!("{}: {e}", textgrid.display()))?;
    let xmax: f64 = tg
        .lines()
        .find_map(|l| l.trim().strip_prefix("xmax = "))
        .and_then(|v| v.parse().ok())
        .ok_or_else(|| format!("{}: no xmax", textgrid.display()))?;
    if wav_s != xmax {
        return Err(format!(
            "{name}: WAV lasts {wav_s} s but the TextGrid's xmax is {xmax} s"
        ));
    }
    let mut loudest_silence = f64::NEG_INFINITY;
    let mut loudest_at = (0, 0);
    let mut quietest_phone = f64::INFINITY;
    let mut silent_phones = Vec::new();
    let mut n_phones = 0;
    for iv in phones {
        let db = rms_db(&samples, iv.start, iv.end);
        if std::env::var_os("VOICEGEN_DEBUG").is_some() {
            eprintln!("  {:>8} {:>8} {:>6} {db:.1}", iv.start, iv.end, iv.text);
        }
        if iv.text.is_empty() {
            if db > loudest_silence {
                loudest_silence = db;
                loudest_at = (iv.start, iv.end);
            }
        } else {
            n_phones += 1;
            quietest_phone = quietest_phone.min(db);
            if db < SILENT_DBFS {
                silent_phones.push(format!(
                    "/{}/ at {:.3} s",
                    iv.text,
                    iv.start as f64 / f64::from(rate)
                ));
            }
        }
    }
    println!(
        "{name}: {wav_s:.3} s = TextGrid xmax; {n_phones} phones, quietest {quietest_phone:.1} dBFS, loudest silence {loudest_silence:.1} dBFS"
    );
    if !silent_phones.is_empty() {
        println!(
            "  note: phones without energy (espeak-ng's event sits on a closure): {}",
            silent_phones.join(", ")
        );
    }
    if loudest_silence >= SILENT_DBFS {
        let at = |sample: usize| sample as f64 / f64::from(rate);
        return Err(format!(
            "{name}: the silence interval at {:.3}–{:.3} s carries sound ({loudest_silence:.1} dBFS, over {SILENT_DBFS} dBFS)",
            at(loudest_at.0),
            at(loudest_at.1)
        ));
    }
    Ok(())
}
