//! The frames `mien lipsync` prints: the mouth channels and `LipAperture` per frame.

use std::fmt::Write as _;

use mien_core::{Channel, Frame, RegionSet, Viseme, lip_aperture};
use mien_speech::{
    CoarticulationParams, FallbackTrack, LoudnessEnvelope, SpeechMotion, fallback_mouth,
};
use serde::Serialize;

use crate::error::CliError;
use crate::ordered_json::OrderedMap;
use crate::output_format::OutputFormat;

/// The channels of the mouth (regions jaw, lips, mouth corners), in frame order.
pub fn mouth_channels() -> impl Iterator<Item = Channel> {
    Channel::ALL
        .into_iter()
        .filter(|c| RegionSet::MOUTH.contains(c.region()))
}

/// Samples `motion` at every frame; with `envelope`, the jaw opens by the loudness too.
///
/// The contacts are enforced once, on the finished frame (after the loudness has
/// moved the jaw), so the lips still close on p/b/m.
pub fn from_motion(
    motion: &SpeechMotion,
    fps: f64,
    envelope: Option<&LoudnessEnvelope>,
) -> Result<Vec<Frame>, CliError> {
    let count = crate::fps_arg::checked_frame_count(motion.duration_s(), fps)?;
    Ok((0..count)
        .map(|i| {
            let t = i as f64 / fps;
            let mut frame = Frame::NEUTRAL;
            let contacts = motion.sample_layer(t, &mut frame);
            if let Some(envelope) = envelope {
                envelope.scale_jaw(t, &mut frame);
            }
            motion.enforce_contacts(contacts, &mut frame);
            frame
        })
        .collect())
}

/// The fallback's frames as mouth frames.
pub fn from_fallback(track: &FallbackTrack, params: &CoarticulationParams) -> Vec<Frame> {
    track
        .frames
        .iter()
        .map(|f| {
            let mut frame = Frame::NEUTRAL;
            fallback_mouth(f, params, &mut frame);
            frame
        })
        .collect()
}

/// One frame of `--format json`.
#[derive(Serialize)]
struct JsonFrame {
    time: f64,
    channels: OrderedMap<f64, &'static str>,
    #[serde(rename = "LipAperture")]
    lip_aperture: f64,
    visemes: OrderedMap<f64, &'static str>,
}

/// The whole `--format json` document.
#[derive(Serialize)]
struct JsonFrames {
    version: u32,
    fps: f64,
    source: &'static str,
    frames: Vec<JsonFrame>,
}

/// Prints `frames` (frame `i` at `i / fps`) as CSV, JSON or a table for people.
pub fn render(
    frames: &[Frame],
    fps: f64,
    source: &'static str,
    format: OutputFormat,
) -> Result<String, CliError> {
    let channels: Vec<Channel> = mouth_channels().collect();
    let time = |i: usize| i as f64 / fps;
    Ok(match format {
        OutputFormat::Csv => {
            let mut text = String::from("time");
            for c in &channels {
                text.push(',');
                text.push_str(c.name());
            }
            text.push_str(",LipAperture\n");
            for (i, f) in frames.iter().enumerate() {
                let _ = write!(text, "{}", time(i));
                for &c in &channels {
                    let _ = write!(text, ",{}", f[c]);
                }
                let _ = writeln!(text, ",{}", lip_aperture(f));
            }
            text
        }
        OutputFormat::Json => {
            let doc = JsonFrames {
                version: 1,
                fps,
                source,
                frames: frames
                    .iter()
                    .enumerate()
                    .map(|(i, f)| JsonFrame {
                        time: time(i),
                        channels: channels.iter().map(|&c| (c.name(), f[c])).collect(),
                        lip_aperture: lip_aperture(f),
                        visemes: Viseme::ALL
                            .iter()
                            .map(|&v| (v.name(), f.viseme(v)))
                            .collect(),
                    })
                    .collect(),
            };
            let mut text = serde_json::to_string_pretty(&doc).map_err(CliError::internal)?;
            text.push('\n');
            text
        }
        OutputFormat::Table => {
            let mut text = format!(
                "{} frames at {fps} fps ({})\n{:>8}  {:>6}  {:>6}  {:>6}  {:>6}  {:>6}  {:>8}  viseme\n",
                frames.len(),
                if source == "cues" {
                    "from the cues"
                } else {
                    "audio-only fallback"
                },
                "time s",
                "jaw",
                "top",
                "bottom",
                "push",
                "press",
                "aperture"
            );
            for (i, f) in frames.iter().enumerate() {
                let top = Viseme::ALL
                    .into_iter()
                    .max_by(|a, b| f.viseme(*a).total_cmp(&f.viseme(*b)).then(b.cmp(a)))
                    .unwrap_or(Viseme::Sil);
                let _ = writeln!(
                    text,
                    "{:>8.3}  {:>6.1}  {:>6.1}  {:>6.1}  {:>6.1}  {:>6.1}  {:>8.1}  {}",
                    time(i),
                    f[Channel::OpenCloseJaw],
                    f[Channel::LowerRaiseTopLip],
                    f[Channel::LowerRaiseBottomLip],
                    f[Channel::PushPullTopLip],
                    f[Channel::PressLips],
                    lip_aperture(f),
                    top
                );
            }
            text
        }
    })
}
