//! Decoding audio files (WAV, MP3, Ogg Vorbis, FLAC) into one mono channel of `f32`.

use std::io::Cursor;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

use symphonia::core::codecs::audio::AudioDecoderOptions;
use symphonia::core::errors::Error as SymphoniaError;
use symphonia::core::formats::probe::Hint;
use symphonia::core::formats::{FormatOptions, TrackType};
use symphonia::core::io::{MediaSourceStream, MediaSourceStreamOptions};
use symphonia::core::meta::MetadataOptions;

/// The formats [`decode`] reads, as named in its errors.
pub const SUPPORTED_FORMATS: &str =
    "WAV (8-, 16-, 24-, 32-bit integer or float PCM), MP3, Ogg Vorbis or FLAC";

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
    /// The file could not be read from disk.
    #[error("cannot read {path}: {detail}")]
    Io {
        /// The file's path as given.
        path: String,
        /// The operating system's reason.
        detail: String,
    },
}

/// Decodes the file at `path` (its extension is used as a hint, the content decides).
pub fn decode_file(path: &Path) -> Result<DecodedAudio, DecodeError> {
    let bytes = std::fs::read(path).map_err(|e| DecodeError::Io {
        path: path.display().to_string(),
        detail: e.to_string(),
    })?;
    let extension = path.extension().and_then(|e| e.to_str());
    decode_with_hint(&bytes, extension)
}

/// Decodes `bytes` of a WAV, MP3, Ogg Vorbis or FLAC file into a mono mix.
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
    // The decoders are meant never to panic; should one do so on a damaged stream, the
    // caller still gets an error, not an abort.
    catch_unwind(AssertUnwindSafe(|| decode_inner(bytes, extension))).unwrap_or_else(|_| {
        Err(DecodeError::Malformed {
            detail: "the decoder failed on damaged data".to_owned(),
        })
    })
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
    let mut channels = params.channels.as_ref().map_or(0, |c| c.count());
    let mut mono: Vec<f32> = Vec::new();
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
    Ok(DecodedAudio {
        sample_rate: rate,
        samples: mono,
        channels_in_source: u16::try_from(channels).unwrap_or(u16::MAX),
    })
}
