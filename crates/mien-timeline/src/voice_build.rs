//! Building a voice clip from its recording and cue file: decoding, importing the
//! cues (or, for a recording alone, running the audio-only analyser), checking they fit
//! the audio, mapping to visemes and coarticulating.
//!
//! Shared by the timeline loader and by live control, so a voice line started live
//! moves the mouth exactly as the same line in a timeline file.

use std::collections::BTreeMap;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use mien_core::LocatedError;
use mien_files::{FileError, shown};
use mien_speech::{
    AnalysisError, AudioFallbackParams, AudioInfo, CoarticulationParams, CueTrack, DecodeError,
    DecodedAudio, DurationError, ImportError, ImportOptions, Imported, InputFormat, SpeechMotion,
    VisemeMaps, analyse_fallback, check_cue_duration, decode_with_hint, import,
};

use crate::key_place::VoiceMarks;
use crate::timeline::{DEFAULT_FPS, Voice};

/// A voice line's files, already read into memory.
#[derive(Debug, Clone, Copy)]
pub struct VoiceFiles<'a> {
    /// The recording's path (its extension hints the audio format; problems name it).
    pub audio_path: &'a Path,
    /// The recording's bytes (any format `mien_speech::decode` reads: WAV, AIFF, CAF, MP3, M4A, Ogg Vorbis, FLAC).
    pub audio: &'a [u8],
    /// The cue file, or `None` for a recording alone (the audio-only analyser times it).
    pub cues: Option<CueFile<'a>>,
    /// The audio-only analyser's parameters for a recording alone (`None`: the built-in
    /// ones, `assets/speech/audio_fallback.ron`); an error beside a cue file.
    pub analysis: Option<AnalysisFile<'a>>,
}

/// A file of audio analysis parameters (RON, like `assets/speech/audio_fallback.ron`),
/// already read into memory.
#[derive(Debug, Clone, Copy)]
pub struct AnalysisFile<'a> {
    /// Its path (problems name it).
    pub path: &'a Path,
    /// Its bytes.
    pub bytes: &'a [u8],
}

/// A cue file, already read into memory.
#[derive(Debug, Clone, Copy)]
pub struct CueFile<'a> {
    /// Its path (its extension hints the cue format; problems name it).
    pub path: &'a Path,
    /// Its bytes (any format `mien lipsync` reads).
    pub bytes: &'a [u8],
}

/// The frame rate the audio-only analyser times a recording at: cue boundaries to
/// 10 ms, whatever the timeline's own rate.
pub const AUDIO_ONLY_FPS: f64 = 100.0;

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
    /// Where the clip speaks (its first and last non-silent cue, its words): what keys
    /// placed on the line resolve against.
    pub marks: VoiceMarks,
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
    /// The audio analysis parameters are not valid.
    #[error("{source}")]
    AnalysisParams {
        /// The parameter file's path.
        path: PathBuf,
        /// The reason, with its line and column.
        source: LocatedError,
    },
    /// Audio analysis parameters were given for a voice that has a cue file.
    #[error(
        "`{}`: audio analysis parameters apply only to a recording without a cue file (the audio-only analyser); this voice has `{}`",
        shown(path),
        shown(cues)
    )]
    AnalysisWithCues {
        /// The parameter file's path.
        path: PathBuf,
        /// The voice's cue file.
        cues: PathBuf,
    },
    /// The audio-only analyser could not time the recording.
    #[error("`{}`: the audio-only analyser cannot time it: {source}", shown(path))]
    Analysis {
        /// The recording's path.
        path: PathBuf,
        /// The reason.
        source: AnalysisError,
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

/// The most recordings whose audio-only timing is kept in memory.
const AUDIO_ONLY_CACHE_ENTRIES: usize = 256;

/// The audio-only analyser's viseme track of a recording under `params`, computed once
/// per recording and parameter file (by their bytes; `params_bytes` is `None` for the
/// built-in parameters) in this process: a timeline that plays one line twice, or a game
/// that loads many timelines sharing lines, analyses each recording once.
fn audio_only_track(
    audio: &[u8],
    decoded: &DecodedAudio,
    params: &AudioFallbackParams,
    params_bytes: Option<&[u8]>,
) -> Result<CueTrack, AnalysisError> {
    type Cache = BTreeMap<(usize, u64), CueTrack>;
    static CACHE: Mutex<Cache> = Mutex::new(BTreeMap::new());
    let mut hasher = std::hash::DefaultHasher::new();
    audio.hash(&mut hasher);
    params_bytes.hash(&mut hasher);
    let key = (audio.len(), hasher.finish());
    if let Some(track) = CACHE.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return Ok(track);
    }
    let fallback = analyse_fallback(decoded, AUDIO_ONLY_FPS, params)?;
    let track = fallback.cue_track(decoded.duration_s());
    if let Ok(mut cache) = CACHE.lock() {
        if cache.len() >= AUDIO_ONLY_CACHE_ENTRIES {
            cache.clear();
        }
        cache.insert(key, track.clone());
    }
    Ok(track)
}

/// The audio analysis parameters `analysis` holds, or the built-in ones.
fn analysis_params(analysis: Option<AnalysisFile<'_>>) -> Result<AudioFallbackParams, VoiceError> {
    match analysis {
        None => Ok(AudioFallbackParams::builtin()),
        Some(file) => {
            AudioFallbackParams::from_ron(&shown(file.path), &String::from_utf8_lossy(file.bytes))
                .map_err(|source| VoiceError::AnalysisParams {
                    path: file.path.to_path_buf(),
                    source,
                })
        }
    }
}

/// Reads a voice's cue file into a cue track, timed against its recording.
fn import_cues(
    cues: &CueFile<'_>,
    decoded: &DecodedAudio,
    options: &VoiceOptions,
) -> Result<Imported, VoiceError> {
    let import_options = ImportOptions {
        file_name: shown(cues.path),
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
    import(cues.bytes, &import_options).map_err(|source| VoiceError::Cues {
        path: cues.path.to_path_buf(),
        source,
    })
}

/// Builds the clip of `files` under `options`, starting at `start_s`. The gain is
/// taken as given (callers check it where they can say where it came from).
pub(crate) fn build_voice(
    files: &VoiceFiles<'_>,
    options: &VoiceOptions,
    start_s: f64,
) -> Result<BuiltVoice, VoiceError> {
    if let (Some(analysis), Some(cues)) = (files.analysis, files.cues) {
        return Err(VoiceError::AnalysisWithCues {
            path: analysis.path.to_path_buf(),
            cues: cues.path.to_path_buf(),
        });
    }
    let hint = files.audio_path.extension().and_then(|e| e.to_str());
    let decoded = decode_with_hint(files.audio, hint).map_err(|source| VoiceError::Audio {
        path: files.audio_path.to_path_buf(),
        source,
    })?;
    let mut warnings = Vec::new();
    let imported = match files.cues {
        Some(cues) => {
            let imported = import_cues(&cues, &decoded, options)?;
            match check_cue_duration(
                decoded.duration_s(),
                imported.track.duration_s(),
                options.fps,
                imported.frame_rate,
            ) {
                Ok(None) => {}
                Ok(Some(w)) => warnings.push(format!("{}: {w}", shown(cues.path))),
                Err(source) => {
                    return Err(VoiceError::Duration {
                        cues: cues.path.to_path_buf(),
                        audio: files.audio_path.to_path_buf(),
                        source,
                    });
                }
            }
            imported
        }
        None => {
            let params = analysis_params(files.analysis)?;
            let track = audio_only_track(
                files.audio,
                &decoded,
                &params,
                files.analysis.map(|a| a.bytes),
            )
            .map_err(|source| VoiceError::Analysis {
                path: files.audio_path.to_path_buf(),
                source,
            })?;
            Imported {
                origins: vec![None; track.cues().len()],
                track,
                format: InputFormat::Native,
                notes: Vec::new(),
                frame_rate: None,
            }
        }
    };
    let mapped = VisemeMaps::builtin().map(&imported);
    warnings.extend(mapped.warnings());
    let words = files.cues.and_then(|cues| {
        let words = mien_speech::words(cues.bytes, &shown(cues.path));
        (!words.is_empty()).then_some(words)
    });
    let marks = VoiceMarks::of(&mapped.track, words);
    Ok(BuiltVoice {
        marks,
        voice: Voice {
            start_s,
            duration_s: decoded.duration_s().max(imported.track.duration_s()),
            gain: options.gain,
            audio: files.audio_path.to_path_buf(),
            cues: files.cues.map(|c| c.path.to_path_buf()),
            audio_fallback: files.analysis.map(|a| a.path.to_path_buf()),
            motion: SpeechMotion::new(&mapped.track, &CoarticulationParams::builtin()),
        },
        warnings,
    })
}
