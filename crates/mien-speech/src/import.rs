//! Reading a file of any known format into a cue track.

use crate::cue::{CueOrigin, CueTrack, assemble};
use crate::detect::detect_set;
use crate::error::{ImportError, ImportErrorKind, ParseError};
use crate::format::InputFormat;
use crate::importers::{self, Parsed, SetHint};
use crate::maps::VisemeMaps;
use crate::symbol_set::SymbolSet;

/// What is known of the recording the cues belong to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AudioInfo {
    /// Samples per second (TIMIT's sample offsets are read at this rate).
    pub sample_rate_hz: u32,
    /// The recording's length in seconds; a track that ends sooner is filled with silence.
    pub duration_s: f64,
}

/// How to read a file.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ImportOptions {
    /// The file's name: its extension helps detect the format, and errors name it.
    pub file_name: String,
    /// The input format, instead of detecting it.
    pub format: Option<InputFormat>,
    /// The symbol set, instead of detecting it.
    pub set: Option<SymbolSet>,
    /// The TextGrid tier (or Papagayo voice) to read, instead of choosing one.
    pub tier: Option<String>,
    /// The recording, where known.
    pub audio: Option<AudioInfo>,
    /// Frames per second of a Moho switch file or, overriding the file's own
    /// rate, of a Papagayo project.
    pub fps: Option<f64>,
    /// The frame rate of a file that states none (a Moho switch file) when `fps`
    /// is not given: usually the animation's own rate (24 when neither is given).
    pub default_fps: Option<f64>,
}

impl ImportOptions {
    /// Options that detect everything, for a file named `file_name`.
    pub fn for_file(file_name: impl Into<String>) -> ImportOptions {
        ImportOptions {
            file_name: file_name.into(),
            ..ImportOptions::default()
        }
    }
}

/// A cue track read from a file, with where each cue came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The cues.
    pub track: CueTrack,
    /// `origins[i]` says where cue `i` came from; `None` for silence filling a gap.
    pub origins: Vec<Option<CueOrigin>>,
    /// The format the file was read as.
    pub format: InputFormat,
    /// Notes for the user (which tier was chosen, parts of the file skipped).
    pub notes: Vec<String>,
}

/// The default frame rate of Moho switch files without `--fps` (Rhubarb's default).
pub(crate) const DEFAULT_MOHO_FPS: f64 = 24.0;

/// The default TIMIT sample rate without audio.
pub(crate) const DEFAULT_TIMIT_RATE_HZ: u32 = 16_000;

/// Reads the bytes of a file into a cue track.
///
/// The format comes from `options.format` or is detected from the file's name and
/// content; the symbol set comes from `options.set`, from the format, or is
/// detected from the symbols. Never panics: malformed input is an [`ImportError`]
/// naming the file, line and column.
pub fn import(bytes: &[u8], options: &ImportOptions) -> Result<Imported, ImportError> {
    let file = options.file_name.as_str();
    let format = match options.format {
        Some(format) => format,
        None => InputFormat::detect(file, bytes).ok_or_else(|| {
            ParseError::whole(ImportErrorKind::UnknownFormat(
                "cannot tell the input format from the file's name or content (use --input-format)"
                    .into(),
            ))
            .in_file(file)
        })?,
    };
    let parsed = importers::parse(format, bytes, options).map_err(|e| e.in_file(file))?;
    let Parsed {
        segments,
        clip_end_s,
        set,
        mut notes,
    } = parsed;
    let clip_end_s = match (clip_end_s, options.audio) {
        (end, Some(audio)) if audio.duration_s.is_finite() => {
            let content_end = segments
                .last()
                .map_or(0.0, |s| s.end_s)
                .max(end.unwrap_or(0.0));
            if content_end > audio.duration_s + 1e-3 {
                notes.push(format!(
                    "the cues run to {content_end} s, past the audio's end at {} s",
                    audio.duration_s
                ));
            }
            Some(content_end.max(audio.duration_s))
        }
        (end, _) => end,
    };
    let (track, origins) =
        assemble(SymbolSet::Arpabet, segments, clip_end_s).map_err(|e| e.in_file(file))?;
    let set = match (options.set, set) {
        (Some(set), _) => set,
        (None, SetHint::Fixed(set)) => set,
        (None, SetHint::Detect(candidates)) => {
            detect_set(VisemeMaps::builtin(), track.cues(), candidates)
        }
    };
    Ok(Imported {
        track: track.with_set(set),
        origins,
        format,
        notes,
    })
}
