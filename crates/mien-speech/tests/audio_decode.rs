//! Decoding every supported format: WAVs the test writes with hound (8/16/24-bit
//! integer and 32-bit float, mono and stereo) and the shipped MP3, Ogg Vorbis, FLAC,
//! M4A (AAC and Apple Lossless), AIFF and CAF fixtures; truncated, damaged and non-audio input are errors, never panics.

use std::io::Cursor;
use std::path::PathBuf;

use mien_speech::{DecodeError, decode, decode_file};
use proptest::prelude::*;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/audio")
        .join(name)
}

/// The test signal: a 440 Hz sine of amplitude `amp` at `rate`, `secs` long.
fn sine(rate: u32, secs: f64, amp: f64) -> Vec<f64> {
    (0..(secs * f64::from(rate)).round() as usize)
        .map(|n| amp * (2.0 * std::f64::consts::PI * 440.0 * n as f64 / f64::from(rate)).sin())
        .collect()
}

/// A WAV of `channels` channels where channel `c` carries the sine scaled by `c + 1`
/// (so the mono mix is the sine times the mean of 1..=channels).
fn wav(rate: u32, channels: u16, bits: u16, float: bool, signal: &[f64]) -> Vec<u8> {
    let spec = hound::WavSpec {
        channels,
        sample_rate: rate,
        bits_per_sample: bits,
        sample_format: if float {
            hound::SampleFormat::Float
        } else {
            hound::SampleFormat::Int
        },
    };
    let mut out = Cursor::new(Vec::new());
    let mut w = hound::WavWriter::new(&mut out, spec).unwrap();
    for &x in signal {
        for c in 0..channels {
            let v = x * f64::from(c + 1) / f64::from(channels);
            if float {
                w.write_sample(v as f32).unwrap();
            } else {
                let full = f64::from((1u32 << (bits - 1)) - 1);
                let q = (v * full).round() as i32;
                match bits {
                    8 => w.write_sample(q as i8).unwrap(),
                    16 => w.write_sample(q as i16).unwrap(),
                    _ => w.write_sample(q).unwrap(),
                }
            }
        }
    }
    w.finalize().unwrap();
    out.into_inner()
}

fn rms(x: &[f32]) -> f64 {
    (x.iter().map(|&s| f64::from(s) * f64::from(s)).sum::<f64>() / x.len() as f64).sqrt()
}

/// Crossings of zero from below, per second: about 440 for the test tone.
/// Asserts that `x` (at `rate`) is the fixtures' 440 Hz tone at RMS `level`.
fn assert_tone(x: &[f32], rate: u32, level: f64, what: &str) {
    assert!((rms(x) - level).abs() < 0.004, "{what}: RMS {}", rms(x));
    let hz = rising_crossings_per_s(x, rate);
    assert!((hz - 440.0).abs() < 10.0, "{what}: {hz} Hz");
}

fn rising_crossings_per_s(x: &[f32], rate: u32) -> f64 {
    let n = x.windows(2).filter(|w| w[0] < 0.0 && w[1] >= 0.0).count();
    n as f64 * f64::from(rate) / x.len() as f64
}

#[test]
fn wav_in_every_sample_format_and_layout() {
    let signal = sine(16_000, 0.25, 0.8);
    for (bits, float, tolerance) in [
        (8, false, 1.0 / 100.0),
        (16, false, 1e-4),
        (24, false, 1e-6),
        (32, true, 1e-7),
    ] {
        for channels in [1u16, 2] {
            let bytes = wav(16_000, channels, bits, float, &signal);
            let audio = decode(&bytes).unwrap_or_else(|e| panic!("{bits}-bit x{channels}: {e}"));
            assert_eq!(audio.sample_rate, 16_000);
            assert_eq!(audio.channels_in_source, channels);
            assert_eq!(audio.samples.len(), signal.len());
            assert_eq!(audio.duration_s(), 0.25);
            // Channel c carries (c+1)/channels of the sine: the mix is the mean.
            let gain = f64::from(channels + 1) / 2.0 / f64::from(channels);
            for (got, want) in audio.samples.iter().zip(&signal) {
                assert!(
                    (f64::from(*got) - want * gain).abs() <= tolerance * 1.5,
                    "{bits}-bit x{channels}: {got} vs {}",
                    want * gain
                );
            }
        }
    }
}

#[test]
fn mp3_fixture() {
    let audio = decode_file(&fixture("tone440_mono_22050.mp3")).unwrap();
    assert_eq!(audio.sample_rate, 22_050);
    assert_eq!(audio.channels_in_source, 1);
    // The encoder's delay and padding are trimmed (gapless): about the 0.5 s that went in.
    assert!(
        (audio.duration_s() - 0.5).abs() < 0.03,
        "{}",
        audio.duration_s()
    );
    // ffmpeg's sine source has amplitude 1/8; at volume 0.5: 1/16, RMS 0.0442.
    assert_tone(
        &audio.samples[2000..9000],
        22_050,
        0.0625 / 2f64.sqrt(),
        "mp3",
    );
}

#[test]
fn ogg_vorbis_fixture_mixes_stereo() {
    let audio = decode_file(&fixture("tone440_stereo_44100.ogg")).unwrap();
    assert_eq!(audio.sample_rate, 44_100);
    assert_eq!(audio.channels_in_source, 2);
    assert!(
        (audio.duration_s() - 0.5).abs() < 0.01,
        "{}",
        audio.duration_s()
    );
    // ffmpeg's mono-to-stereo upmix puts the 1/16 tone in both channels at -3 dB
    // (RMS 0.0313); the mix of two equal channels keeps it.
    assert_tone(&audio.samples[4000..18000], 44_100, 0.0625 / 2.0, "ogg");
}

#[test]
fn flac_fixture_mixes_a_one_sided_tone_to_half() {
    let audio = decode_file(&fixture("tone440_left_48000.flac")).unwrap();
    assert_eq!(audio.sample_rate, 48_000);
    assert_eq!(audio.channels_in_source, 2);
    assert_eq!(audio.samples.len(), 24_000);
    // FLAC is lossless: the mix is the left channel's 1/16 sine at half its amplitude.
    for (n, got) in audio.samples.iter().enumerate().skip(100).step_by(97) {
        let want = 0.03125 * (2.0 * std::f64::consts::PI * 440.0 * n as f64 / 48_000.0).sin();
        assert!(
            (f64::from(*got) - want).abs() < 1e-4,
            "sample {n}: {got} vs {want}"
        );
    }
}

/// The first sample whose magnitude passes `level`.
fn onset(x: &[f32], level: f32) -> usize {
    x.iter().position(|s| s.abs() > level).unwrap_or(x.len())
}

/// M4A as phones and Macs record it: AAC (lossy, with the encoder's priming and
/// padding, which the file's edit list cuts) and Apple Lossless. The tone starts at
/// 0.1 s: 4410 frames in, in the decoded samples as in the file's presented time.
#[test]
fn m4a_fixtures_present_what_the_file_says() {
    for name in ["onset440_mono_44100.m4a", "onset440_mono_44100_alac.m4a"] {
        let audio = decode_file(&fixture(name)).unwrap();
        assert_eq!(audio.sample_rate, 44_100, "{name}");
        assert_eq!(audio.channels_in_source, 1, "{name}");
        assert_eq!(
            audio.samples.len(),
            22_050,
            "{name}: 0.5 s, no priming or padding"
        );
        let at = onset(&audio.samples, 0.02);
        assert!(
            (4405..=4420).contains(&at),
            "{name}: the tone starts at frame {at}"
        );
        assert_tone(
            &audio.samples[6000..20000],
            44_100,
            0.0625 / 2f64.sqrt(),
            name,
        );
    }
}

#[test]
fn aiff_and_caf_fixtures() {
    let aiff = decode_file(&fixture("tone440_mono_22050.aiff")).unwrap();
    assert_eq!((aiff.sample_rate, aiff.channels_in_source), (22_050, 1));
    assert_eq!(aiff.samples.len(), 11_025);
    let caf = decode_file(&fixture("tone440_stereo_16000.caf")).unwrap();
    assert_eq!((caf.sample_rate, caf.channels_in_source), (16_000, 2));
    assert_eq!(caf.samples.len(), 4000);
    // Uncompressed 16-bit: the 1/16 sine itself; in the CAF, ffmpeg's mono-to-stereo
    // upmix put it in both channels at -3 dB, and the mix of two equal channels keeps it.
    for (audio, rate, amp) in [
        (&aiff, 22_050, 0.0625),
        (&caf, 16_000, 0.0625 / 2f64.sqrt()),
    ] {
        for (n, got) in audio.samples.iter().enumerate().skip(50).step_by(89) {
            let want =
                amp * (2.0 * std::f64::consts::PI * 440.0 * n as f64 / f64::from(rate)).sin();
            assert!(
                (f64::from(*got) - want).abs() < 1e-3,
                "sample {n}: {got} vs {want}"
            );
        }
    }
}

/// Opus (WhatsApp voice notes, browsers' recordings: `.opus`, `.webm`) is not
/// decoded; the error says so and how to convert it.
#[test]
fn opus_is_refused_clearly() {
    for name in ["tone440_mono_48000.opus", "tone440_mono_48000.webm"] {
        let err = decode_file(&fixture(name)).unwrap_err();
        assert!(
            matches!(err, DecodeError::Unsupported { .. }),
            "{name}: {err:?}"
        );
        let text = err.to_string();
        assert!(
            text.contains("Opus") && text.contains("ffmpeg -i line."),
            "{name}: {text}"
        );
        assert!(text.contains("M4A"), "{name}: {text}");
    }
}

#[test]
fn the_same_bytes_decode_the_same() {
    for name in [
        "tone440_mono_22050.mp3",
        "tone440_stereo_44100.ogg",
        "tone440_left_48000.flac",
        "onset440_mono_44100.m4a",
        "onset440_mono_44100_alac.m4a",
    ] {
        assert_eq!(
            decode_file(&fixture(name)).unwrap(),
            decode_file(&fixture(name)).unwrap()
        );
    }
}

#[test]
fn non_audio_empty_and_missing_files_are_clear_errors() {
    assert_eq!(decode(b""), Err(DecodeError::Empty));
    assert_eq!(
        decode(b"version: 1, this is a RON file, not audio"),
        Err(DecodeError::NotAudio)
    );
    let err = decode(b"%PDF-1.7 not audio").unwrap_err();
    assert!(err.to_string().contains("expected WAV"), "{err}");
    let err = decode_file(&fixture("no_such_file.wav")).unwrap_err();
    assert!(
        matches!(
            err,
            DecodeError::File(mien_files::FileError::NotFound { .. })
        ),
        "{err:?}"
    );
}

#[test]
fn truncated_files_are_truncation_errors() {
    let full = wav(8000, 1, 16, false, &sine(8000, 0.5, 0.5));
    for cut in [46, 100, full.len() / 2, full.len() - 2] {
        let err = decode(&full[..cut]).unwrap_err();
        assert!(
            matches!(err, DecodeError::Truncated { .. }),
            "cut at {cut}: {err:?}"
        );
        assert!(err.to_string().contains("truncated"), "{err}");
    }
    // Cut inside the header: the file is recognised as RIFF but cannot be read.
    let err = decode(&full[..30]).unwrap_err();
    assert!(
        matches!(
            err,
            DecodeError::Truncated { .. } | DecodeError::Malformed { .. }
        ),
        "{err:?}"
    );
    for name in [
        "tone440_mono_22050.mp3",
        "tone440_stereo_44100.ogg",
        "tone440_left_48000.flac",
    ] {
        let bytes = std::fs::read(fixture(name)).unwrap();
        let half = decode(&bytes[..bytes.len() / 2]);
        assert!(
            half.is_err(),
            "{name} cut in half decoded: {:?}",
            half.map(|a| a.duration_s())
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// Random bytes, alone or behind a valid WAV or fixture header, never panic.
    #[test]
    fn random_bytes_never_panic(
        bytes in prop::collection::vec(any::<u8>(), 0..2048),
        prefix in 0usize..4,
    ) {
        let mut input = match prefix {
            0 => Vec::new(),
            1 => wav(8000, 1, 16, false, &[])[..44].to_vec(),
            2 => std::fs::read(fixture("tone440_left_48000.flac")).unwrap()[..200].to_vec(),
            _ => std::fs::read(fixture("tone440_stereo_44100.ogg")).unwrap()[..300].to_vec(),
        };
        input.extend_from_slice(&bytes);
        let result = decode(&input);
        if let Err(e) = &result {
            prop_assert!(!e.to_string().is_empty());
        }
    }

    /// A valid WAV cut anywhere is an error; cut after its header, a truncation error.
    #[test]
    fn truncated_wav_is_an_error(cut in 0usize..1644) {
        let full = wav(8000, 2, 16, false, &sine(8000, 0.1, 0.5));
        prop_assume!(cut < full.len());
        let err = decode(&full[..cut]);
        prop_assert!(err.is_err(), "cut at {} decoded", cut);
        if cut > 44 {
            prop_assert!(matches!(err, Err(DecodeError::Truncated { .. })), "cut at {}: {:?}", cut, err);
        }
    }

    /// Damaged bytes inside the compressed fixtures never panic.
    #[test]
    fn damaged_fixtures_never_panic(which in 0usize..6, at in any::<prop::sample::Index>(), byte in any::<u8>(), n in 1usize..8) {
        let name = [
            "tone440_mono_22050.mp3",
            "tone440_stereo_44100.ogg",
            "tone440_left_48000.flac",
            "onset440_mono_44100.m4a",
            "onset440_mono_44100_alac.m4a",
            "tone440_stereo_16000.caf",
        ][which];
        let mut bytes = std::fs::read(fixture(name)).unwrap();
        let start = at.index(bytes.len());
        for b in bytes.iter_mut().skip(start).take(n) {
            *b ^= byte | 1;
        }
        let _ = decode(&bytes);
    }
}
