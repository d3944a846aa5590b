//! `mien lipsync`: a voice line's phoneme or mouth-shape timing into mouth motion,
//! frame by frame (or its viseme track, or its cue track); the audio-only fallback
//! when there is no timing.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use mien_speech::{
    AudioInfo, COARTICULATION_RON, CoarticulationParams, DecodedAudio, FALLBACK_NOTE,
    ImportOptions, Imported, InputFormat, LoudnessEnvelope, Mapped, SpeechMotion, SymbolSet,
    VISEME_TARGETS_RON, VisemeMaps, analyse_fallback, check_cue_duration, decode_with_hint, import,
};

use mien_core::limits;
use mien_files::{FileAccess, shown};

use crate::error::CliError;
use crate::input_file;
use crate::lipsync_frames;
use crate::output_format::OutputFormat;
use crate::write_stdout;

/// Turn a voice line's timing into mouth motion, frame by frame.
#[derive(Debug, clap::Args)]
#[command(
    about = "Turn a voice line's phoneme or viseme timing into mouth motion, frame by frame",
    long_about = "Turn a voice line's phoneme or viseme timing into mouth motion, frame by frame.\n\n\
Reads a Praat/MFA TextGrid, TIMIT .phn, Gentle JSON, Rhubarb TSV/XML/JSON, Amazon Polly speech marks, \
Papagayo .pgo, Moho .dat or mien JSON; maps it onto the 15 Oculus/MPEG-4 visemes; and coarticulates them into \
smooth mouth channels (the lips always meet on p/b/m, the lower lip touches the teeth on f/v). Prints one row per \
frame (frame i at i / fps): `time`, the mouth channels, then LipAperture (the opening between the lips in percent \
of its largest value, 0 = touching).\n\n\
Without --phonemes, the AUDIO-ONLY FALLBACK derives jaw and lip opening and a coarse viseme from the recording's \
energy and spectrum (--audio required); it is rougher than cue-driven lip-sync.",
    after_help = "Examples:\n  mien lipsync --phonemes line01.TextGrid --audio line01.wav > mouth.csv\n  \
mien lipsync --phonemes line01.json --format json --fps 30\n  mien lipsync --audio line01.ogg                 \
# no cues at hand: the audio-only fallback\n  mien lipsync --phonemes line01.TextGrid --visemes    # the timed viseme track"
)]
pub struct LipsyncArgs {
    /// The timing file: a forced aligner's phonemes or a lip-sync tool's mouth shapes.
    /// Without it, the audio-only fallback reads --audio.
    #[arg(long, value_name = "FILE", required_unless_present = "audio")]
    phonemes: Option<PathBuf>,

    /// Print the timed viseme track (`sil PP FF TH DD kk CH SS nn RR aa E ih oh ou`) instead
    /// of frames (from the cues, or from the audio-only fallback without --phonemes).
    #[arg(long, conflicts_with = "cues")]
    visemes: bool,

    /// Print the imported cue track (as read, before mapping) instead of frames; without
    /// --phonemes, the audio-only fallback's timed viseme track. With --format json it is
    /// mien's own cue file (assets/speech/cues.schema.json), which --phonemes and
    /// timelines read back.
    #[arg(long)]
    cues: bool,

    /// The recording (WAV, AIFF, CAF, MP3, M4A (AAC or Apple Lossless), Ogg Vorbis or FLAC): its length is checked against the cues
    /// (a track past the audio by more than a frame is an error), its rate times TIMIT labels,
    /// and without --phonemes the fallback analyses it.
    #[arg(long, value_name = "AUDIO")]
    audio: Option<PathBuf>,

    /// Frames per second of the output (frame i at i / fps; default 60). A Moho .dat file, which has no
    /// rate of its own, is read at this rate too (24 when not given), unless --cue-fps says otherwise.
    #[arg(long, value_name = "FPS", value_parser = crate::fps_arg::parse)]
    fps: Option<f64>,

    /// The frame rate of a Moho .dat or Papagayo .pgo file's frame numbers, instead of the
    /// file's own (.pgo) or --fps (.dat).
    #[arg(long, value_name = "FPS", value_parser = crate::fps_arg::parse)]
    cue_fps: Option<f64>,

    /// Cut a cue track that runs past the recording at the recording's end (needs --audio);
    /// without it, a track past the audio by more than a frame is an error.
    #[arg(long, requires = "audio")]
    trim_cues: bool,

    /// Scale the jaw's opening by the recording's loudness (needs --audio; off by default).
    #[arg(long, requires = "audio")]
    loudness_jaw: bool,

    /// The output format (default: csv for frames, table for --visemes and --cues).
    #[arg(long, value_enum)]
    format: Option<OutputFormat>,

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

    /// Make an unknown symbol an error instead of a warning.
    #[arg(long)]
    strict: bool,

    /// A viseme-map file (RON, like those in assets/speech/) replacing the built-in
    /// map of its set; may be given several times.
    #[arg(long, value_name = "FILE")]
    viseme_map: Vec<PathBuf>,

    /// Viseme targets (RON, like assets/speech/viseme_targets.ron) instead of the built-in ones.
    #[arg(long, value_name = "FILE")]
    viseme_targets: Option<PathBuf>,

    /// Coarticulation parameters (RON, like assets/speech/coarticulation.ron) instead of the built-in ones.
    #[arg(long, value_name = "FILE")]
    coarticulation: Option<PathBuf>,

    /// Audio analysis parameters (RON, like assets/speech/audio_fallback.ron) instead of
    /// the built-in ones: for the audio-only fallback, and for --loudness-jaw's envelope.
    #[arg(long, value_name = "FILE")]
    audio_fallback: Option<PathBuf>,
}

fn parse_input_format(s: &str) -> Result<InputFormat, String> {
    s.parse()
        .map_err(|e: mien_speech::UnknownInputFormat| e.to_string())
}

fn parse_symbol_set(s: &str) -> Result<SymbolSet, String> {
    s.parse()
        .map_err(|e: mien_speech::UnknownSymbolSet| e.to_string())
}

/// The default output frame rate.
const DEFAULT_FPS: f64 = 60.0;

/// Runs `mien lipsync`.
pub fn run(args: LipsyncArgs, access: &FileAccess) -> Result<(), CliError> {
    check_flags(&args)?;
    let fps = args.fps.unwrap_or(DEFAULT_FPS);
    let audio = args
        .audio
        .as_deref()
        .map(|p| read_audio(p, access))
        .transpose()?;
    let params = load_params(
        args.viseme_targets.as_deref(),
        args.coarticulation.as_deref(),
        access,
    )?;
    let analysis = crate::audio_fallback_arg::or_builtin(args.audio_fallback.as_deref(), access)?;
    let Some(phonemes) = &args.phonemes else {
        let (path, decoded) = audio.as_ref().ok_or_else(|| {
            CliError::input(
                "give a timing with --phonemes, or a recording with --audio for the fallback",
            )
        })?;
        eprintln!("mien: note: {FALLBACK_NOTE}");
        crate::fps_arg::checked_frame_count(decoded.duration_s(), fps)?;
        let fallback = analyse_fallback(decoded, fps, &analysis)
            .map_err(|e| CliError::input(format!("{}: {e}", shown(path))))?;
        let text = if args.cues || args.visemes {
            // The analyser's result as a timed viseme track: a cue file to save, reuse
            // and correct by hand, which --phonemes and timelines read back.
            let track = fallback.cue_track(decoded.duration_s());
            let imported = Imported {
                origins: vec![None; track.cues().len()],
                track,
                format: InputFormat::Native,
                notes: Vec::new(),
                frame_rate: None,
            };
            if args.cues {
                cues_output(&imported, args.format.unwrap_or(OutputFormat::Table))?
            } else {
                let mapped = VisemeMaps::builtin().map(&imported);
                visemes_output(&mapped, args.format.unwrap_or(OutputFormat::Table))?
            }
        } else {
            let frames = lipsync_frames::from_fallback(&fallback, &params);
            lipsync_frames::render(
                &frames,
                fps,
                "audio_fallback",
                args.format.unwrap_or(OutputFormat::Csv),
            )?
        };
        return write_stdout(&text);
    };
    let maps = load_maps(&args.viseme_map, access)?;
    let name = shown(phonemes);
    let bytes = input_file::read_bytes(access, phonemes, limits::MAX_TEXT_BYTES, "the cue file")?;
    let options = ImportOptions {
        file_name: name.clone(),
        format: args.input_format,
        set: args.phoneme_set,
        tier: args.tier.clone(),
        audio: audio.as_ref().map(|(_, a)| AudioInfo {
            sample_rate_hz: a.sample_rate,
            duration_s: a.duration_s(),
        }),
        fps: args.cue_fps,
        default_fps: args.fps,
    };
    let mut imported = import(&bytes, &options).map_err(CliError::input)?;
    for note in &imported.notes {
        eprintln!("mien: note: {note}");
    }
    if let Some((path, decoded)) = &audio {
        if args.trim_cues && imported.track.duration_s() > decoded.duration_s() {
            eprintln!(
                "mien: note: {name}: cut at the end of {} ({}; the cues ran to {})",
                shown(path),
                mien_core::seconds(decoded.duration_s()),
                mien_core::seconds(imported.track.duration_s())
            );
            imported.track = imported.track.trimmed(decoded.duration_s());
            imported.origins.truncate(imported.track.cues().len());
        }
        match check_cue_duration(
            decoded.duration_s(),
            imported.track.duration_s(),
            fps,
            imported.frame_rate,
        ) {
            Ok(None) => {}
            Ok(Some(note)) => {
                eprintln!("mien: note: {name} against {}: {note}", shown(path))
            }
            Err(e) => {
                return Err(CliError::input(format!(
                    "{name} against {}: {e}",
                    shown(path)
                )));
            }
        }
    }
    let mapped = maps.map(&imported);
    report_unknown(&mapped, args.strict)?;
    let text = if args.visemes {
        visemes_output(&mapped, args.format.unwrap_or(OutputFormat::Table))?
    } else if args.cues {
        cues_output(&imported, args.format.unwrap_or(OutputFormat::Table))?
    } else {
        let motion = SpeechMotion::new(&mapped.track, &params);
        let envelope = match (&audio, args.loudness_jaw) {
            (Some((path, decoded)), true) => {
                let mut envelope = LoudnessEnvelope::compute(decoded, fps, &analysis)
                    .map_err(|e| CliError::input(format!("{}: {e}", shown(path))))?;
                envelope.jaw_scaling_enabled = true;
                Some(envelope)
            }
            _ => None,
        };
        let frames = lipsync_frames::from_motion(&motion, fps, envelope.as_ref())?;
        lipsync_frames::render(
            &frames,
            fps,
            "cues",
            args.format.unwrap_or(OutputFormat::Csv),
        )?
    };
    write_stdout(&text)
}

/// Refuses a flag that does not apply to the mode in use, instead of ignoring it.
fn check_flags(args: &LipsyncArgs) -> Result<(), CliError> {
    let refuse = |flag: &str, why: &str| {
        Err(CliError::input(format!(
            "{flag} does not apply {why} (see `mien lipsync --help`)"
        )))
    };
    if args.phonemes.is_none() {
        let cue_flags = [
            ("--tier", args.tier.is_some()),
            ("--input-format", args.input_format.is_some()),
            ("--phoneme-set", args.phoneme_set.is_some()),
            ("--cue-fps", args.cue_fps.is_some()),
            ("--strict", args.strict),
            ("--viseme-map", !args.viseme_map.is_empty()),
            ("--trim-cues", args.trim_cues),
            ("--loudness-jaw", args.loudness_jaw),
        ];
        if let Some((flag, _)) = cue_flags.iter().find(|(_, given)| *given) {
            let why = if *flag == "--loudness-jaw" {
                "without --phonemes: the audio-only fallback's jaw follows the loudness already"
            } else {
                "without --phonemes: the audio-only fallback reads no cue file"
            };
            return refuse(flag, why);
        }
    }
    if args.phonemes.is_some() && args.audio_fallback.is_some() && !args.loudness_jaw {
        return refuse(
            "--audio-fallback",
            "with --phonemes unless --loudness-jaw: the cues, not the audio analysis, drive the mouth",
        );
    }
    if args.cues || args.visemes {
        let mode = if args.cues { "--cues" } else { "--visemes" };
        let frame_flags = [
            ("--loudness-jaw", args.loudness_jaw),
            ("--viseme-targets", args.viseme_targets.is_some()),
            ("--coarticulation", args.coarticulation.is_some()),
        ];
        if let Some((flag, _)) = frame_flags.iter().find(|(_, given)| *given) {
            return refuse(
                flag,
                &format!("with {mode}, which prints a track, not frames"),
            );
        }
        if args.cues && !args.viseme_map.is_empty() {
            return refuse("--viseme-map", "with --cues, which prints the cues as read");
        }
    }
    Ok(())
}

/// Reads coarticulation files, or the built-in ones where none is given.
fn load_params(
    targets: Option<&Path>,
    coarticulation: Option<&Path>,
    access: &FileAccess,
) -> Result<CoarticulationParams, CliError> {
    if targets.is_none() && coarticulation.is_none() {
        return Ok(CoarticulationParams::builtin());
    }
    let read_text = |path: Option<&Path>,
                     builtin: &'static str,
                     default_name: &str|
     -> Result<(String, String), CliError> {
        match path {
            None => Ok((default_name.to_owned(), builtin.to_owned())),
            Some(p) => input_file::read_text(access, p, "the coarticulation file")
                .map(|text| (shown(p), text)),
        }
    };
    let t = read_text(
        targets,
        VISEME_TARGETS_RON,
        "assets/speech/viseme_targets.ron",
    )?;
    let c = read_text(
        coarticulation,
        COARTICULATION_RON,
        "assets/speech/coarticulation.ron",
    )?;
    CoarticulationParams::from_ron((&t.0, &t.1), (&c.0, &c.1)).map_err(CliError::input)
}

fn load_maps(files: &[PathBuf], access: &FileAccess) -> Result<VisemeMaps, CliError> {
    let mut maps = VisemeMaps::builtin().clone();
    for file in files {
        let bytes = input_file::read_bytes(access, file, limits::MAX_TEXT_BYTES, "the viseme map")?;
        let text = String::from_utf8(bytes).map_err(|_| {
            CliError::input(format!("{}: a viseme map must be UTF-8 text", shown(file)))
        })?;
        maps = maps
            .with_map_file(&text, &shown(file))
            .map_err(CliError::input)?
            .0;
    }
    Ok(maps)
}

/// Decodes a recording (any format symphonia reads here) into a mono mix.
fn read_audio(path: &Path, access: &FileAccess) -> Result<(PathBuf, DecodedAudio), CliError> {
    let bytes = input_file::read_bytes(access, path, limits::MAX_BINARY_BYTES, "the recording")?;
    let hint = path.extension().and_then(|e| e.to_str());
    let decoded = decode_with_hint(&bytes, hint)
        .map_err(|e| CliError::input(format!("{}: cannot read as audio: {e}", shown(path))))?;
    eprintln!(
        "mien: note: {}: {} at {} Hz, {} channel(s) mixed to mono",
        shown(path),
        mien_core::seconds(decoded.duration_s()),
        decoded.sample_rate,
        decoded.channels_in_source
    );
    Ok((path.to_path_buf(), decoded))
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
    for warning in mapped.warnings() {
        eprintln!("mien: warning: {warning}");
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
                // A table is for a terminal: the file's symbols are shown escaped.
                let symbol = if c.is_silence() {
                    "(silence)".to_owned()
                } else {
                    mien_core::escape_control(&c.symbol)
                };
                let _ = writeln!(text, "{:>9.3}  {:>9.3}  {symbol}", c.start_s, c.end_s);
            }
            text
        }
    })
}
