//! Reading a file of any known format into a cue track.

use mien_core::seconds;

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
    /// The frame rate the file counts its times in (Papagayo, Moho), where it does: a
    /// track may run past its audio by up to one such frame (see [`check_duration`](crate::check_duration)).
    pub frame_rate: Option<f64>,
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
        frame_rate,
    } = parsed;
    let clip_end_s = match (clip_end_s, options.audio) {
        (end, Some(audio)) if audio.duration_s.is_finite() => {
            let content_end = segments
                .last()
                .map_or(0.0, |s| s.end_s)
                .max(end.unwrap_or(0.0));
            if content_end > audio.duration_s + 1e-3 {
                notes.push(format!(
                    "the cues run to {}, past the audio's end at {}",
                    seconds(content_end),
                    seconds(audio.duration_s)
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
        frame_rate,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(name: &str, bytes: &[u8]) -> ImportError {
        match import(bytes, &ImportOptions::for_file(name)) {
            Err(e) => e,
            Ok(imported) => panic!("{name} accepted: {:?}", imported.track.duration_s()),
        }
    }

    /// The reproducers users found, each a one-line located error through `import`.
    #[test]
    fn reproducers_are_clean_errors() {
        let cases: [(&str, Vec<u8>, &str); 5] = [
            (
                "a.phn",
                b"0 99999999999 h#\n".to_vec(),
                "a.phn: line 1, column 3: the end of phone 1 (sample 99999999999) is at 6250000 s, past the limit of 24 hours (86400 s) for any time",
            ),
            (
                "a.tsv",
                b"0.00\tX\n1e9\tD\n".to_vec(),
                "a.tsv: line 2, column 1: the time of line 2 is at 1000000000 s, past the limit of 24 hours (86400 s) for any time",
            ),
            (
                "a.dat",
                b"MohoSwitch1\n1 X\n999999999 D\n".to_vec(),
                "a.dat: line 3, column 1: switch 2 of line 3 (frame 999999999 at 24 fps) is at 41666666.625 s, past the limit of 24 hours (86400 s) for any time",
            ),
            (
                "a.xml",
                format!(
                    "<rhubarbResult>{}{}</rhubarbResult>",
                    "<a>".repeat(20_000),
                    "</a>".repeat(20_000)
                )
                .into_bytes(),
                "a.xml: line 1, column 205: XML elements nested more than 64 levels deep, past the limit of 64",
            ),
            (
                "a.json",
                b"<rhubarbResult><mouthCues/></rhubarbResult>".to_vec(),
                "a.json: line 1, column 1: expected value",
            ),
        ];
        for (name, bytes, expected) in cases {
            let e = error(name, &bytes);
            assert_eq!(e.to_string(), expected);
            assert!(!e.to_string().contains('\n'));
        }
    }

    #[test]
    fn escape_sequences_and_long_lines_are_not_echoed() {
        let hostile = format!("\u{1b}]0;owned\u{7}\u{1b}[2J{}", "z".repeat(5000));
        let inputs: [(&str, String); 6] = [
            ("a.tsv", format!("0.00\tX\n{hostile}\tD\n")),
            ("a.phn", format!("0 {hostile} h#\n")),
            ("a.dat", format!("MohoSwitch1\n1 X\n2 {hostile} D\n")),
            ("b.dat", format!("{hostile}\n1 X\n")),
            ("a.pgo", format!("{hostile}\n")),
            (
                "a.json",
                format!(
                    "{{\"mouthCues\": [{{\"start\": 0, \"end\": 1, \"{}\": 2}}]}}",
                    hostile
                        .replace('\u{1b}', "\\u001b")
                        .replace('\u{7}', "\\u0007")
                ),
            ),
        ];
        for (name, text) in inputs {
            let message = error(name, text.as_bytes()).to_string();
            assert!(
                !message.chars().any(|c| c.is_control()),
                "{name}: control characters in {message:?}"
            );
            assert!(!message.contains(&"z".repeat(21)), "{name}: {message}");
            assert!(message.chars().count() < 200, "{name}: {message}");
        }
    }

    #[test]
    fn audio_past_a_day_is_refused() {
        let options = ImportOptions {
            audio: Some(AudioInfo {
                sample_rate_hz: 16_000,
                duration_s: 1e9,
            }),
            ..ImportOptions::for_file("a.tsv")
        };
        let e = import(b"0.00\tX\n0.5\tX\n", &options).unwrap_err();
        assert!(matches!(e.kind, ImportErrorKind::Limit(_)), "{e}");
    }
}
