//! The limits every input is checked against before anything is allocated for it.
//!
//! They are far above anything a real timeline, cue file or face needs, and low
//! enough that no input can make mien allocate without bound or run for days. An
//! input past one is a clear error that names the limit.

/// The longest time a cue, a key or a timeline may reach: 24 hours, in seconds.
pub const MAX_TIME_S: f64 = 24.0 * 3600.0;

/// The highest frame rate anywhere (timelines, `--fps`, cue files' own rates).
pub const MAX_FPS: f64 = 1000.0;

/// The most frames one run may produce (24 h at 60 fps).
pub const MAX_FRAMES: u64 = 24 * 3600 * 60;

/// The most intervals (phones, cues, marks) one cue file may hold.
pub const MAX_CUES: usize = 2_000_000;

/// The most keys of one emotion track, and of envelope points of one envelope.
pub const MAX_KEYS: usize = 1_000_000;

/// The most characters of one timeline.
pub const MAX_CHARACTERS: usize = 256;

/// The most voice clips of one character, tracks of one character, or envelopes.
pub const MAX_PER_CHARACTER: usize = 10_000;

/// The deepest nesting of XML elements or JSON arrays and objects any reader accepts.
pub const MAX_NESTING: usize = 64;

/// The largest text file (timeline, cue file, rule or map file) read, in bytes: 256 MiB.
pub const MAX_TEXT_BYTES: u64 = 256 * 1024 * 1024;

/// The largest face (glTF) or audio file read, in bytes: 2 GiB.
pub const MAX_BINARY_BYTES: u64 = 2 * 1024 * 1024 * 1024;

/// `"24 h"`-style wording of [`MAX_TIME_S`] for messages.
pub const MAX_TIME_TEXT: &str = "24 hours (86400 s)";
