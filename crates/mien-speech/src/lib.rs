//! Speech cues for mien: phoneme and viseme tracks read from forced aligners and
//! lip-sync tools, and the data-driven maps from every phoneme and mouth-shape set
//! onto the 15 visemes of [`mien_core::Viseme`].
//!
//! The flow is: bytes of a file → [`import`] → an [`Imported`] cue track (timed
//! symbols covering the clip from 0 to its end, with where each came from) →
//! [`VisemeMaps::map`] → a [`VisemeTrack`].
//!
//! ```
//! use mien_speech::{import, ImportOptions, VisemeMaps};
//!
//! let tsv = "0.00\tX\n0.05\tD\n0.27\tC\n0.31\tB\n0.43\tX\n0.47\tX\n";
//! let imported = import(tsv.as_bytes(), &ImportOptions::for_file("hi.tsv")).unwrap();
//! let maps = VisemeMaps::builtin();
//! let mapped = maps.map(&imported);
//! assert_eq!(mapped.track.cues()[1].viseme.name(), "aa");
//! assert!(mapped.unknown.is_empty());
//! ```
//!
//! Pure and I/O-free: the caller reads the files and passes their bytes.

mod audio;
mod bounds;
mod coarticulation;
mod cue;
mod detect;
mod error;
mod format;
mod import;
mod importers;
mod ipa;
mod lipsync_score;
mod map_file;
mod maps;
mod nesting;
mod quoted;
mod symbol_set;
mod text;
mod viseme_track;
mod words;

pub use audio::{
    AUDIO_FALLBACK_RON, AUDIO_FALLBACK_VERSION, AnalysisError, AudioFallbackParams, Bands,
    Classify, Closures, DecodeError, DecodedAudio, DurationError, DurationWarning, Envelope,
    FALLBACK_NOTE, FallbackFrame, FallbackTrack, Formants, Fraction, Gate, JawScaling,
    LoudnessEnvelope, NonNegative, Opening, Positive, SUPPORTED_FORMATS, Shape, Shapes, Smoothing,
    analyse_fallback, check_cue_duration, check_duration, decode, decode_file, decode_path,
    decode_with_hint,
};
pub use bounds::MAX_SAMPLE_RATE_HZ;
pub use coarticulation::{
    COARTICULATION_RON, CoarticulationParams, ContactRule, Contacts, Group, SPEECH_CHANNELS,
    SpeechMotion, VISEME_TARGETS_RON, VisemeDominance, fallback_mouth, lower_lip_at_teeth,
};
pub use cue::{Cue, CueOrigin, CueTrack, TrackError};
pub use error::{ImportError, ImportErrorKind, Location};
pub use format::{InputFormat, UnknownInputFormat};
pub use import::{AudioInfo, ImportOptions, Imported, import};
pub use importers::native_json as to_native_json;
pub use lipsync_score::{BILABIAL_WINDOW_S, LipsyncScore, openness_of, shape_of};
pub use maps::{Mapped, UnknownSymbol, VisemeMaps};
pub use symbol_set::{SymbolSet, UnknownSymbolSet};
pub use viseme_track::{VisemeCue, VisemeTrack};
pub use words::{Word, words};
