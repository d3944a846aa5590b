//! Decoding audio files (WAV, AIFF, CAF, MP3, M4A, Ogg Vorbis, FLAC) into one mono
//! channel of `f32`.

use std::io::Cursor;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

use mien_core::limits::{MAX_BINARY_BYTES, MAX_TIME_S, MAX_TIME_TEXT};
use mien_core::seconds;
use mien_files::{FileAccess, FileError};
use symphonia::core::codecs::audio::AudioDecoderOptions;
use symphonia::core::codecs::audio::well_known::CODEC_ID_OPUS;
use symphonia::core::errors::Error as SymphoniaError;
use symphonia::core::formats::probe::Hint;
use symphonia::core::formats::{FormatOptions, TrackType};
use symphonia::core::io::{MediaSourceStream, MediaSourceStreamOptions};
use symphonia::core::meta::MetadataOptions;

use super::mp4_edit::{PresentedSpan, presented_span};
use crate::bounds::MAX_SAMPLE_RATE_HZ;

/// The formats [`decode`] reads, as named in its errors.
pub const SUPPORTED_FORMATS: &str = "WAV (8-, 16-, 24-, 32-bit integer or float PCM), AIFF, CAF, MP3, M4A/MP4 (AAC or Apple Lossless), Ogg Vorbis or FLAC";

/// How a WebM or Matroska file begins (its EBML header).
const EBML_MAGIC: [u8; 4] = [0x1A, 0x45, 0xDF, 0xA3];

/// Why Opus is refused, and what to do instead.
const OPUS_REFUSED: &str = "Opus audio (as WhatsApp voice notes and Discord record it) is not decoded here: convert it first, e.g. `ffmpeg -i line.opus line.wav`";

/// Why WebM and Matroska are refused, and what to do instead.
const WEBM_REFUSED: &str = "a WebM or Matroska file (as browsers record, in Opus) is not read here: convert it first, e.g. `ffmpeg -i line.webm line.wav`";

/// A decoded clip: every channel of the source mixed down to one, at the source's rate.
#[derive(Debug, Clone, PartialEq)]
pub struct DecodedAudio {
    /// Samples per second of the source.
    pub sample_rate: u32,
    /// The mono mix (the mean of the source's channels), nominally in -1..1.
    pub samples: Vec<f32>,
    /// How many channels the source had before the mix.
    pub channels_in_source: u16,
}

impl DecodedAudio {
    /// The clip's length in seconds: samples / rate.
    pub fn duration_s(&self) -> f64 {
        if self.sample_rate == 0 {
            return 0.0;
        }
        self.samples.len() as f64 / f64::from(self.sample_rate)
    }
}

/// Why a file could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    /// The input has no bytes at all.
    #[error("the audio file is empty (expected {SUPPORTED_FORMATS})")]
    Empty,
    /// The bytes are not a container this build can read.
    #[error("not an audio file this build reads (expected {SUPPORTED_FORMATS})")]
    NotAudio,
    /// The file ends before its headers or its data say it should.
    #[error("the audio file is truncated: {detail}")]
    Truncated {
        /// What was cut short.
        detail: String,
    },
    /// The container holds no audio track.
    #[error("the file contains no audio track")]
    NoAudioTrack,
    /// The audio track uses a codec or feature this build does not decode.
    #[error("unsupported audio: {detail} (expected {SUPPORTED_FORMATS})")]
    Unsupported {
        /// What is not supported.
        detail: String,
    },
    /// The stream is damaged.
    #[error("malformed audio stream: {detail}")]
    Malformed {
        /// What the decoder found wrong.
        detail: String,
    },
    /// The track decodes to no samples.
    #[error("the audio track contains no samples")]
    NoSamples,
    /// The recording (as its header states, or as decoded so far) is longer than
    /// [`MAX_TIME_S`].
    #[error(
        "the recording lasts {}{}, past the limit of {MAX_TIME_TEXT}",
        if *.at_least { "at least " } else { "" },
        seconds(*.frames as f64 / f64::from(*.rate))
    )]
    TooLong {
        /// Sample frames, as stated or decoded so far.
        frames: u64,
        /// Samples per second.
        rate: u32,
        /// Whether decoding stopped at the limit (the whole may be longer still).
        at_least: bool,
    },
    /// The samples do not fit in memory.
    #[error("the recording's {frames} sample frames do not fit in memory")]
    OutOfMemory {
        /// The sample frames that could not be held.
        frames: u64,
    },
    /// The file could not be read (missing, not a regular file, too large, outside
    /// the sandbox, or refused by the system).
    #[error("{0}")]
    File(FileError),
}

/// Decodes the file at `path`, read with no sandbox (see [`decode_path`]).
pub fn decode_file(path: &Path) -> Result<DecodedAudio, DecodeError> {
    decode_path(&FileAccess::unrestricted(), path)
}

/// Decodes the file at `path`, read through `access` (a regular file of at most
/// [`MAX_BINARY_BYTES`], inside the sandbox if any); its extension is a hint, the
/// content decides.
pub fn decode_path(access: &FileAccess, path: &Path) -> Result<DecodedAudio, DecodeError> {
    let bytes = access
        .read(path, MAX_BINARY_BYTES, "an audio file")
        .map_err(DecodeError::File)?;
    let extension = path.extension().and_then(|e| e.to_str());
    decode_with_hint(&bytes, extension)
}

/// Decodes `bytes` of an audio file (see [`SUPPORTED_FORMATS`]) into a mono mix.
///
/// ```
/// let err = mien_speech::decode(b"definitely not audio").unwrap_err();
/// assert_eq!(err, mien_speech::DecodeError::NotAudio);
/// ```
pub fn decode(bytes: &[u8]) -> Result<DecodedAudio, DecodeError> {
    decode_with_hint(bytes, None)
}

/// Decodes `bytes`, with a file extension (`wav`, `mp3`, …) as a hint to the prober.
pub fn decode_with_hint(
    bytes: &[u8],
    extension: Option<&str>,
) -> Result<DecodedAudio, DecodeError> {
    if bytes.is_empty() {
        return Err(DecodeError::Empty);
    }
    if bytes.starts_with(&EBML_MAGIC) {
        return Err(DecodeError::Unsupported {
            detail: WEBM_REFUSED.to_owned(),
        });
    }
    // The decoders are meant never to panic; should one do so on a damaged stream, the
    // caller still gets an error, not an abort.
    catch_unwind(AssertUnwindSafe(|| decode_inner(bytes, extension))).unwrap_or_else(|_| {
        Err(DecodeError::Malformed {
            detail: "the decoder failed on damaged data".to_owned(),
        })
    })
}

/// The most sample frames a recording at `rate` Hz may hold: [`MAX_TIME_S`] of them.
fn max_frames(rate: u32) -> u64 {
    (MAX_TIME_S * f64::from(rate)) as u64
}

/// Refuses a sample rate past [`MAX_SAMPLE_RATE_HZ`] (0, unknown, is resolved later).
fn check_rate(rate: u32) -> Result<(), DecodeError> {
    if rate > MAX_SAMPLE_RATE_HZ {
        return Err(DecodeError::Unsupported {
            detail: format!(
                "a sample rate of {rate} Hz, past the limit of {MAX_SAMPLE_RATE_HZ} Hz"
            ),
        });
    }
    Ok(())
}

/// Makes room in `mono` for `frames` in all, or says they do not fit in memory.
fn reserve(mono: &mut Vec<f32>, frames: u64) -> Result<(), DecodeError> {
    let more = usize::try_from(frames)
        .ok()
        .and_then(|total| total.checked_sub(mono.len()))
        .ok_or(DecodeError::OutOfMemory { frames })?;
    mono.try_reserve(more)
        .map_err(|_| DecodeError::OutOfMemory { frames })
}

fn is_eof(e: &SymphoniaError) -> bool {
    matches!(e, SymphoniaError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof)
}

/// Turns a symphonia error met while reading packets into ours.
fn stream_error(e: SymphoniaError, frames_so_far: usize, rate: u32) -> DecodeError {
    let at = if rate > 0 {
        format!(" after {:.3} s", frames_so_far as f64 / f64::from(rate))
    } else {
        String::new()
    };
    match e {
        e if is_eof(&e) => DecodeError::Truncated {
            detail: format!("the stream ends inside a packet{at}"),
        },
        SymphoniaError::Unsupported(what) => DecodeError::Unsupported {
            detail: what.to_owned(),
        },
        SymphoniaError::ResetRequired => DecodeError::Unsupported {
            detail: "a chained stream whose parameters change midway".to_owned(),
        },
        other => DecodeError::Malformed {
            detail: format!("{other}{at}"),
        },
    }
}

/// The part of the decoded `mono` that an MP4's edit list presents: its delay as
/// silence, then the decoded frames less the encoder's priming and padding.
fn presented(mut mono: Vec<f32>, span: PresentedSpan, rate: u32) -> Result<Vec<f32>, DecodeError> {
    let skip = usize::try_from(span.skip)
        .unwrap_or(usize::MAX)
        .min(mono.len());
    mono.drain(..skip);
    if let Some(keep) = span.keep {
        mono.truncate(usize::try_from(keep).unwrap_or(usize::MAX));
    }
    if mono.is_empty() {
        return Err(DecodeError::NoSamples);
    }
    if span.lead_in > 0 {
        let frames = span.lead_in.saturating_add(mono.len() as u64);
        if frames > max_frames(rate) {
            return Err(DecodeError::TooLong {
                frames,
                rate,
                at_least: false,
            });
        }
        let mut out = Vec::new();
        reserve(&mut out, frames)?;
        out.resize(span.lead_in as usize, 0.0);
        out.extend_from_slice(&mono);
        mono = out;
    }
    Ok(mono)
}

fn decode_inner(bytes: &[u8], extension: Option<&str>) -> Result<DecodedAudio, DecodeError> {
    let mss = MediaSourceStream::new(
        Box::new(Cursor::new(bytes)),
        MediaSourceStreamOptions::default(),
    );
    let mut hint = Hint::new();
    if let Some(ext) = extension {
        hint.with_extension(ext);
    }
    let mut format = symphonia::default::get_probe()
        .probe(
            &hint,
            mss,
            FormatOptions::default(),
            MetadataOptions::default(),
        )
        .map_err(|e| match e {
            e if is_eof(&e) => DecodeError::Truncated {
                detail: "the file ends inside its headers".to_owned(),
            },
            SymphoniaError::Unsupported(_) => DecodeError::NotAudio,
            other => DecodeError::Malformed {
                detail: other.to_string(),
            },
        })?;
    let track = format
        .default_track(TrackType::Audio)
        .ok_or(DecodeError::NoAudioTrack)?;
    let track_id = track.id;
    let expected_frames = track.num_frames;
    let params = track
        .codec_params
        .as_ref()
        .and_then(|p| p.audio())
        .ok_or(DecodeError::NoAudioTrack)?
        .clone();
    if params.codec == CODEC_ID_OPUS {
        return Err(DecodeError::Unsupported {
            detail: OPUS_REFUSED.to_owned(),
        });
    }
    let mut decoder = symphonia::default::get_codecs()
        .make_audio_decoder(&params, &AudioDecoderOptions::default())
        .map_err(|e| match e {
            SymphoniaError::Unsupported(what) => DecodeError::Unsupported {
                detail: format!("codec: {what}"),
            },
            other => DecodeError::Malformed {
                detail: other.to_string(),
            },
        })?;

    let mut rate = params.sample_rate.unwrap_or(0);
    check_rate(rate)?;
    let mut channels = params.channels.as_ref().map_or(0, |c| c.count());
    let mut mono: Vec<f32> = Vec::new();
    if let Some(frames) = expected_frames
        && rate > 0
    {
        // The header states the length: refuse it, or make room for it, up front.
        if frames > max_frames(rate) {
            return Err(DecodeError::TooLong {
                frames,
                rate,
                at_least: false,
            });
        }
        reserve(&mut mono, frames)?;
    }
    let mut interleaved: Vec<f32> = Vec::new();
    loop {
        let packet = match format.next_packet() {
            Ok(Some(packet)) => packet,
            Ok(None) => break,
            Err(e) => return Err(stream_error(e, mono.len(), rate)),
        };
        if packet.track_id != track_id {
            continue;
        }
        let buf = decoder
            .decode(&packet)
            .map_err(|e| stream_error(e, mono.len(), rate))?;
        let spec = buf.spec();
        let (buf_rate, buf_channels) = (spec.rate(), spec.channels().count());
        if buf_channels == 0 || buf_rate == 0 {
            return Err(DecodeError::Malformed {
                detail: "a packet decodes to zero channels or a zero sample rate".to_owned(),
            });
        }
        if mono.is_empty() && rate == 0 {
            check_rate(buf_rate)?;
            rate = buf_rate;
        }
        if channels == 0 {
            channels = buf_channels;
        }
        if buf_rate != rate || buf_channels != channels {
            return Err(DecodeError::Unsupported {
                detail: format!(
                    "the stream changes from {channels} channel(s) at {rate} Hz to {buf_channels} at {buf_rate} Hz"
                ),
            });
        }
        let frames = (mono.len() + buf.frames()) as u64;
        if frames > max_frames(rate) {
            return Err(DecodeError::TooLong {
                frames,
                rate,
                at_least: true,
            });
        }
        reserve(&mut mono, frames)?;
        interleaved.clear();
        buf.copy_to_vec_interleaved(&mut interleaved);
        let scale = 1.0 / channels as f32;
        mono.extend(
            interleaved
                .chunks_exact(channels)
                .map(|frame| frame.iter().sum::<f32>() * scale),
        );
    }
    if mono.is_empty() {
        return Err(match expected_frames {
            Some(n) if n > 0 => DecodeError::Truncated {
                detail: format!("the header announces {n} sample frames but none could be read"),
            },
            _ => DecodeError::NoSamples,
        });
    }
    if let Some(expected) = expected_frames
        && (mono.len() as u64) < expected
    {
        let secs = |n: u64| n as f64 / f64::from(rate);
        return Err(DecodeError::Truncated {
            detail: format!(
                "the header announces {expected} sample frames ({:.3} s) but the data holds {} ({:.3} s)",
                secs(expected),
                mono.len(),
                secs(mono.len() as u64)
            ),
        });
    }
    if !mono.iter().all(|s| s.is_finite()) {
        return Err(DecodeError::Malformed {
            detail: "the stream contains samples that are not finite numbers".to_owned(),
        });
    }
    if let Some(span) = presented_span(bytes, rate) {
        mono = presented(mono, span, rate)?;
    }
    Ok(DecodedAudio {
        sample_rate: rate,
        samples: mono,
        channels_in_source: u16::try_from(channels).unwrap_or(u16::MAX),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A mono 8-bit PCM WAV at `rate` whose header states `stated` data bytes and
    /// which holds `held` of them.
    fn wav8(rate: u32, stated: u32, held: usize) -> Vec<u8> {
        let mut b = Vec::new();
        b.extend_from_slice(b"RIFF");
        b.extend_from_slice(&stated.saturating_add(36).to_le_bytes());
        b.extend_from_slice(b"WAVEfmt ");
        b.extend_from_slice(&16u32.to_le_bytes());
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&rate.to_le_bytes());
        b.extend_from_slice(&rate.to_le_bytes());
        b.extend_from_slice(&1u16.to_le_bytes());
        b.extend_from_slice(&8u16.to_le_bytes());
        b.extend_from_slice(b"data");
        b.extend_from_slice(&stated.to_le_bytes());
        b.extend(std::iter::repeat_n(128u8, held));
        b
    }

    #[test]
    fn a_short_wav_decodes() {
        let audio = decode(&wav8(8000, 800, 800)).unwrap();
        assert_eq!(audio.samples.len(), 800);
        assert_eq!(audio.duration_s(), 0.1);
    }

    #[test]
    fn recordings_past_a_day_are_refused() {
        // 100 000 one-byte samples at 1 Hz: 27.8 hours in 100 kB.
        let err = decode(&wav8(1, 100_000, 100_000)).unwrap_err();
        assert!(
            matches!(err, DecodeError::TooLong { rate: 1, .. }),
            "{err:?}"
        );
        assert!(
            err.to_string()
                .ends_with("past the limit of 24 hours (86400 s)"),
            "{err}"
        );
        // A header stating 4 GB at 8 kHz (149 hours) is refused before decoding.
        let err = decode(&wav8(8000, u32::MAX - 64, 8000)).unwrap_err();
        assert!(
            matches!(
                err,
                DecodeError::TooLong {
                    rate: 8000,
                    at_least: false,
                    ..
                }
            ),
            "{err:?}"
        );
    }

    #[test]
    fn sample_rates_past_the_limit_are_refused() {
        let err = decode(&wav8(4_000_000_000, 100, 100)).unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "unsupported audio: a sample rate of 4000000000 Hz, past the limit of 768000 Hz (expected {SUPPORTED_FORMATS})"
            )
        );
    }

    #[cfg(unix)]
    #[test]
    fn paths_are_read_through_file_access() {
        let err = decode_path(&FileAccess::unrestricted(), Path::new("/dev/zero")).unwrap_err();
        assert!(
            matches!(
                err,
                DecodeError::File(FileError::NotAFile {
                    kind: "a device",
                    ..
                })
            ),
            "{err:?}"
        );
        let dir = std::env::temp_dir().join(format!("mien-speech-decode-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("inside")).unwrap();
        std::fs::write(dir.join("inside/a.wav"), wav8(8000, 80, 80)).unwrap();
        std::fs::write(dir.join("b.wav"), wav8(8000, 80, 80)).unwrap();
        let sandbox = mien_files::Sandbox::new(&dir.join("inside")).unwrap();
        let access = FileAccess::sandboxed(sandbox);
        assert_eq!(
            decode_path(&access, &dir.join("inside/a.wav"))
                .unwrap()
                .samples
                .len(),
            80
        );
        let err = decode_path(&access, &dir.join("b.wav")).unwrap_err();
        assert!(
            matches!(err, DecodeError::File(FileError::OutsideSandbox { .. })),
            "{err:?}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
