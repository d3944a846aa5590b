//! `mien lipsync`: reads a phoneme or mouth-shape timing and prints its cue track or
//! its timed viseme track.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use mien_speech::{
    AudioInfo, ImportOptions, Imported, InputFormat, Mapped, SymbolSet, VisemeMaps, import,
};

use crate::error::CliError;
use crate::output_format::OutputFormat;
use crate::write_stdout;

/// Read a phoneme or mouth-shape timing (Praat/MFA TextGrid, TIMIT .phn, Gentle JSON,
/// Rhubarb TSV/XML/JSON, Amazon Polly speech marks, Papagayo .pgo, Moho .dat, mien JSON)
/// and print its cues, or with --visemes its timed track of the 15 Oculus/MPEG-4 visemes.
#[derive(Debug, clap::Args)]
pub struct LipsyncArgs {
    /// The timing file: a forced aligner's phonemes or a lip-sync tool's mouth shapes.
    #[arg(long, value_name = "FILE")]
    phonemes: PathBuf,

    /// Print the timed viseme track (`sil PP FF TH DD kk CH SS nn RR aa E ih oh ou`).
    #[arg(long)]
    visemes: bool,

    /// The recording (WAV): its sample rate times TIMIT labels; its length ends the clip.
    #[arg(long, value_name = "WAV")]
    audio: Option<PathBuf>,

    /// The output format.
    #[arg(long, value_enum, default_value_t = OutputFormat::Table)]
    format: OutputFormat,

    /// The input format, instead of detecting it: textgrid, timit, gentle, rhubarb-tsv,
    /// rhubarb-xml, rhubarb-json, polly, papagayo, moho or mien.
    #[arg(long, value_name = "FORMAT", value_parser = parse_input_format)]
    input_format: Option<InputFormat>,

    /// The symbol set, instead of detecting it: arpabet, ipa, timit, rhubarb, polly,
    /// preston-blair or viseme.
    #[arg(long, value_name = "SET", value_parser = parse_symbol_set)]
    phoneme_set: Option<SymbolSet>,

    /// The TextGrid tier (or Papagayo voice) to read, instead of the phone tier.
    #[arg(long, value_name = "NAME")]
    tier: Option<String>,

    /// Frames per second of a Moho .dat file (default 24), or instead of a .pgo's own.
    #[arg(long, value_name = "FPS", value_parser = parse_fps)]
    fps: Option<f64>,

    /// Make an unknown symbol an error instead of a warning.
    #[arg(long)]
    strict: bool,

    /// A viseme-map file (RON, like those in assets/speech/) replacing the built-in
    /// map of its set; may be given several times.
    #[arg(long, value_name = "FILE")]
    viseme_map: Vec<PathBuf>,
}

fn parse_input_format(s: &str) -> Result<InputFormat, String> {
    s.parse()
        .map_err(|e: mien_speech::UnknownInputFormat| e.to_string())
}

fn parse_symbol_set(s: &str) -> Result<SymbolSet, String> {
    s.parse()
        .map_err(|e: mien_speech::UnknownSymbolSet| e.to_string())
}

fn parse_fps(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(fps) if fps.is_finite() && fps > 0.0 => Ok(fps),
        _ => Err(format!("`{s}` is not a frame rate (expected a number > 0)")),
    }
}

/// Runs `mien lipsync`.
pub fn run(args: LipsyncArgs) -> Result<(), CliError> {
    let maps = load_maps(&args.viseme_map)?;
    let audio = args.audio.as_deref().map(read_audio).transpose()?;
    let name = args.phonemes.display().to_string();
    let bytes = read(&args.phonemes)?;
    let options = ImportOptions {
        file_name: name,
        format: args.input_format,
        set: args.phoneme_set,
        tier: args.tier.clone(),
        audio,
        fps: args.fps,
    };
    let imported = import(&bytes, &options).map_err(CliError::input)?;
    for note in &imported.notes {
        eprintln!("mien: note: {note}");
    }
    let mapped = maps.map(&imported);
    report_unknown(&mapped, args.strict)?;
    let text = if args.visemes {
        visemes_output(&mapped, args.format)?
    } else {
        cues_output(&imported, args.format)?
    };
    write_stdout(&text)
}

fn read(path: &Path) -> Result<Vec<u8>, CliError> {
    std::fs::read(path).map_err(|e| CliError::input(format!("cannot read {}: {e}", path.display())))
}

fn load_maps(files: &[PathBuf]) -> Result<VisemeMaps, CliError> {
    let mut maps = VisemeMaps::builtin().clone();
    for file in files {
        let bytes = read(file)?;
        let text = String::from_utf8(bytes).map_err(|_| {
            CliError::input(format!(
                "{}: a viseme map must be UTF-8 text",
                file.display()
            ))
        })?;
        maps = maps
            .with_map_file(&text, &file.display().to_string())
            .map_err(CliError::input)?
            .0;
    }
    Ok(maps)
}

/// Reads what TIMIT labels and Polly marks need from a WAV file: its rate and length.
fn read_audio(path: &Path) -> Result<AudioInfo, CliError> {
    let reader = hound::WavReader::open(path).map_err(|e| {
        CliError::input(format!("{}: cannot read as WAV audio: {e}", path.display()))
    })?;
    let spec = reader.spec();
    if spec.sample_rate == 0 {
        return Err(CliError::input(format!(
            "{}: the WAV header has a sample rate of 0",
            path.display()
        )));
    }
    Ok(AudioInfo {
        sample_rate_hz: spec.sample_rate,
        duration_s: f64::from(reader.duration()) / f64::from(spec.sample_rate),
    })
}

fn report_unknown(mapped: &Mapped, strict: bool) -> Result<(), CliError> {
    if strict && let Some(first) = mapped.unknown.first() {
        let more = match mapped.unknown.len() {
            1 => String::new(),
            n => format!(" (and {} more)", n - 1),
        };
        return Err(CliError::input(format!(
            "{first}{more}; --strict allows none"
        )));
    }
    for unknown in &mapped.unknown {
        eprintln!("mien: warning: {unknown}");
    }
    Ok(())
}

/// A row of `--visemes --format json`.
#[derive(serde::Serialize)]
struct VisemeRow {
    start: f64,
    end: f64,
    viseme: &'static str,
}

fn visemes_output(mapped: &Mapped, format: OutputFormat) -> Result<String, CliError> {
    let cues = mapped.track.cues();
    Ok(match format {
        OutputFormat::Json => {
            let rows: Vec<VisemeRow> = cues
                .iter()
                .map(|c| VisemeRow {
                    start: c.start_s,
                    end: c.end_s,
                    viseme: c.viseme.name(),
                })
                .collect();
            let mut text = serde_json::to_string_pretty(&rows).map_err(CliError::internal)?;
            text.push('\n');
            text
        }
        OutputFormat::Csv => {
            let mut text = String::from("start,end,viseme_index\n");
            for c in cues {
                let _ = writeln!(text, "{},{},{}", c.start_s, c.end_s, c.viseme.index());
            }
            text
        }
        OutputFormat::Table => {
            let mut text = format!("{:>9}  {:>9}  {}\n", "start s", "end s", "viseme");
            for c in cues {
                let _ = writeln!(
                    text,
                    "{:>9.3}  {:>9.3}  {}",
                    c.start_s,
                    c.end_s,
                    c.viseme.name()
                );
            }
            text
        }
    })
}

fn cues_output(imported: &Imported, format: OutputFormat) -> Result<String, CliError> {
    let track = &imported.track;
    Ok(match format {
        OutputFormat::Json => {
            let mut text = mien_speech::to_native_json(track);
            text.push('\n');
            text
        }
        OutputFormat::Csv => {
            return Err(CliError::input(
                "the cue track's symbols are not numeric, so it has no CSV form; add --visemes for `start,end,viseme_index`, or use --format json",
            ));
        }
        OutputFormat::Table => {
            let mut text = format!(
                "{} cues ({}, {})\n",
                track.cues().len(),
                track.set(),
                imported.format
            );
            let _ = writeln!(text, "{:>9}  {:>9}  symbol", "start s", "end s");
            for c in track.cues() {
                let symbol = if c.is_silence() {
                    "(silence)"
                } else {
                    c.symbol.as_str()
                };
                let _ = writeln!(text, "{:>9.3}  {:>9.3}  {symbol}", c.start_s, c.end_s);
            }
            text
        }
    })
}
