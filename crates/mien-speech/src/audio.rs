//! Audio: decoding voice clips, checking them against cue tracks, their loudness
//! envelope, and the audio-only lip-sync fallback.
//!
//! ```
//! use mien_speech::{AudioFallbackParams, LoudnessEnvelope, analyse_fallback, decode};
//!
//! # fn wav(rate: u32, samples: &[i16]) -> Vec<u8> {
//! #     let mut b = Vec::new();
//! #     let data = (samples.len() * 2) as u32;
//! #     b.extend_from_slice(b"RIFF"); b.extend_from_slice(&(36 + data).to_le_bytes());
//! #     b.extend_from_slice(b"WAVEfmt "); b.extend_from_slice(&16u32.to_le_bytes());
//! #     b.extend_from_slice(&1u16.to_le_bytes()); b.extend_from_slice(&1u16.to_le_bytes());
//! #     b.extend_from_slice(&rate.to_le_bytes()); b.extend_from_slice(&(rate * 2).to_le_bytes());
//! #     b.extend_from_slice(&2u16.to_le_bytes()); b.extend_from_slice(&16u16.to_le_bytes());
//! #     b.extend_from_slice(b"data"); b.extend_from_slice(&data.to_le_bytes());
//! #     for s in samples { b.extend_from_slice(&s.to_le_bytes()); }
//! #     b
//! # }
//! let bytes = wav(8000, &[0; 8000]); // one second of silence
//! let audio = decode(&bytes).unwrap();
//! assert_eq!(audio.duration_s(), 1.0);
//! let params = AudioFallbackParams::builtin();
//! let track = analyse_fallback(&audio, 60.0, &params).unwrap();
//! assert!(track.frames.iter().all(|f| f.jaw_open == 0.0));
//! let envelope = LoudnessEnvelope::compute(&audio, 60.0, &params).unwrap();
//! assert_eq!(envelope.values.len(), 61);
//! ```

mod decode;
mod duration;
mod envelope;
mod fallback;
mod features;
mod frames;
mod gate;
mod lip_closures;
mod lpc;
mod mp4_edit;
mod params;
mod smoothing;
mod viterbi;
mod vowel_classes;

#[cfg(test)]
mod test_noise;
#[cfg(test)]
use test_noise::white_noise;

pub use decode::{
    DecodeError, DecodedAudio, SUPPORTED_FORMATS, decode, decode_file, decode_path,
    decode_with_hint,
};
pub use duration::{DurationError, DurationWarning, check_cue_duration, check_duration};
pub use envelope::LoudnessEnvelope;
pub use fallback::{FALLBACK_NOTE, FallbackFrame, FallbackTrack, analyse_fallback};
pub use params::{
    AUDIO_FALLBACK_RON, AUDIO_FALLBACK_VERSION, AudioFallbackParams, Bands, Classify, Closures,
    Envelope, Formants, Fraction, Gate, JawScaling, NonNegative, Opening, Positive, Shape, Shapes,
    Smoothing,
};

/// Why an analysis of decoded audio could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The frame rate is not a positive number of at most [`mien_core::limits::MAX_FPS`].
    #[error(
        "the frame rate must be a positive number of frames per second (at most {max}), not {0}",
        max = mien_core::limits::MAX_FPS
    )]
    InvalidFps(f64),
    /// The audio claims a sample rate of 0 Hz.
    #[error("the audio has a sample rate of 0 Hz")]
    ZeroSampleRate,
    /// The audio (its duration in seconds) is longer than [`mien_core::limits::MAX_TIME_S`].
    #[error(
        "the audio lasts {}, past the limit of {}",
        mien_core::seconds(*.0),
        mien_core::limits::MAX_TIME_TEXT
    )]
    TooLong(f64),
}
