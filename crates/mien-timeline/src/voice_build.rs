//! Building a voice clip from its recording and cue file: decoding, importing the
//! cues, checking they fit the audio, mapping to visemes and coarticulating.
//!
//! Shared by the timeline loader and by live control, so a voice line started live
//! moves the mouth exactly as the same line in a timeline file.

use std::path::{Path, PathBuf};

use mien_files::{FileError, shown};
use mien_speech::{
    AudioInfo, CoarticulationParams, DecodeError, DurationError, ImportError, ImportOptions,
    SpeechMotion, VisemeMaps, check_duration, decode_with_hint, import,
};

use crate::timeline::{DEFAULT_FPS, Voice};

/// A voice line's two files, already read into memory.
#[derive(Debug, Clone, Copy)]
pub struct VoiceFiles<'a> {
    /// The recording's path (its extension hints the audio format; problems name it).
    pub audio_path: &'a Path,
    /// The recording's bytes (WAV, MP3, Ogg Vorbis or FLAC).
    pub audio: &'a [u8],
    /// The cue file's path (its extension hints the cue format; problems name it).
    pub cues_path: &'a Path,
    /// The cue file's bytes (any format `mien lipsync` reads).
    pub cues: &'a [u8],
}

/// How a voice clip is built from its files.
#[derive(Debug, Clone, PartialEq)]
pub struct VoiceOptions {
    /// The mouth gain (0..1) of the clip's speech layer.
    pub gain: f64,
    /// The timeline's frame rate: the cue track's end must keep within one frame of
    /// the recording's, and a Moho switch file's frames count at this rate.
    pub fps: f64,
    /// The TextGrid tier (or Papagayo voice) to read, instead of choosing one.
    pub tier: Option<String>,
}

impl Default for VoiceOptions {
    fn default() -> Self {
        VoiceOptions {
            gain: 1.0,
            fps: DEFAULT_FPS,
            tier: None,
        }
    }
}

/// A built voice clip and the warnings its files gave (unknown phonemes, a short cue track).
#[derive(Debug, Clone, PartialEq)]
pub struct BuiltVoice {
    /// The clip.
    pub voice: Voice,
    /// Warnings, each naming its file.
    pub warnings: Vec<String>,
}

/// Why a voice clip could not be built.
#[derive(Debug, thiserror::Error)]
pub enum VoiceError {
    /// A file could not be read (missing, not a regular file, too large, or outside
    /// the sandbox).
    #[error("{}", crate::file_message::file_message(source, what, Some(path)))]
    Read {
        /// Which file (`audio file`, `cue file`).
        what: &'static str,
        /// Its path.
        path: PathBuf,
        /// The reason.
        source: FileError,
    },
    /// The recording is not audio this build decodes.
    #[error("`{}` cannot be read as audio: {source}", shown(path))]
    Audio {
        /// The recording's path.
        path: PathBuf,
        /// The reason.
        source: DecodeError,
    },
    /// The cue file could not be read into a cue track.
    #[error("{source}")]
    Cues {
        /// The cue file's path.
        path: PathBuf,
        /// The reason, with the line and column where known.
        source: ImportError,
    },
    /// The cue track does not fit the recording.
    #[error("`{}` against `{}`: {source}", shown(cues), shown(audio))]
    Duration {
        /// The cue file's path.
        cues: PathBuf,
        /// The recording's path.
        audio: PathBuf,
        /// The mismatch.
        source: DurationError,
    },
    /// A mouth gain outside 0..1.
    #[error("gain {0} is outside 0..1")]
    Gain(f64),
}

/// Builds the clip of `files` under `options`, starting at `start_s`. The gain is
/// taken as given (callers check it where they can say where it came from).
pub(crate) fn build_voice(
    files: &VoiceFiles<'_>,
    options: &VoiceOptions,
    start_s: f64,
) -> Result<BuiltVoice, VoiceError> {
    let hint = files.audio_path.extension().and_then(|e| e.to_str());
    let decoded = decode_with_hint(files.audio, hint).map_err(|source| VoiceError::Audio {
        path: files.audio_path.to_path_buf(),
        source,
    })?;
    let import_options = ImportOptions {
        file_name: shown(files.cues_path),
        format: None,
        set: None,
        tier: options.tier.clone(),
        audio: Some(AudioInfo {
            sample_rate_hz: decoded.sample_rate,
            duration_s: decoded.duration_s(),
        }),
        fps: None,
        // A Moho switch file counts frames of the animation: the timeline's rate.
        default_fps: Some(options.fps),
    };
    let imported = import(files.cues, &import_options).map_err(|source| VoiceError::Cues {
        path: files.cues_path.to_path_buf(),
        source,
    })?;
    let mut warnings = Vec::new();
    match check_duration(
        decoded.duration_s(),
        imported.track.duration_s(),
        options.fps,
    ) {
        Ok(None) => {}
        Ok(Some(w)) => warnings.push(format!("{}: {w}", shown(files.cues_path))),
        Err(source) => {
            return Err(VoiceError::Duration {
                cues: files.cues_path.to_path_buf(),
                audio: files.audio_path.to_path_buf(),
                source,
            });
        }
    }
    let mapped = VisemeMaps::builtin().map(&imported);
    warnings.extend(mapped.unknown.iter().map(ToString::to_string));
    Ok(BuiltVoice {
        voice: Voice {
            start_s,
            duration_s: decoded.duration_s().max(imported.track.duration_s()),
            gain: options.gain,
            audio: files.audio_path.to_path_buf(),
            cues: files.cues_path.to_path_buf(),
            motion: SpeechMotion::new(&mapped.track, &CoarticulationParams::builtin()),
        },
        warnings,
    })
}
