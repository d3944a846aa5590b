//! `mien play`: every frame of a timeline's character, broken down into its
//! expression units: channels, LipAperture, visemes, each track's emotion point and
//! the strength of every rule.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use mien_core::{Channel, Viseme};
use mien_timeline::{SampledFrame, Sampler, Timeline, frame_count};

use crate::error::CliError;
use crate::{timeline_arg, write_stdout};

/// The output formats of `mien play`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum PlayFormat {
    /// One header row and one numeric row per frame.
    #[default]
    Csv,
    /// A document with one object per frame.
    Json,
}

/// Arguments of `mien play`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Play a timeline: every frame's channels, LipAperture, emotion points and rule strengths",
    long_about = "Play a timeline: every frame (frame i at i / fps) of one character, broken down into its expression \
units: the mixed channels, LipAperture, the 15 viseme weights, each emotion track's point (arousal, valence, agency) \
and the strength of every rule of every track by its stable id.",
    after_help = "Examples:\n  mien play timelines/greeting.ron > frames.csv\n  \
mien play timelines/dampening.ron --format json --out frames.json --fps 30\n  \
mien play timelines/cutscene.ron --character Ben"
)]
pub struct PlayArgs {
    /// The timeline (RON, or JSON for .json).
    #[arg(value_name = "TIMELINE")]
    timeline: PathBuf,

    /// Output format.
    #[arg(long, value_enum, default_value_t)]
    format: PlayFormat,

    /// Write to this file instead of standard output.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,

    /// Replace the --out file if it exists.
    #[arg(long)]
    force: bool,

    /// Frames per second, instead of the timeline's.
    #[arg(long, value_name = "FPS", value_parser = parse_fps)]
    fps: Option<f64>,

    /// The character to play (default: the first).
    #[arg(long, value_name = "NAME")]
    character: Option<String>,
}

fn parse_fps(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(fps) if fps.is_finite() && fps > 0.0 && fps <= 1000.0 => Ok(fps),
        _ => Err(format!(
            "`{s}` is not a frame rate (expected a number in (0, 1000])"
        )),
    }
}

/// Runs `mien play`.
pub fn run(args: PlayArgs) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline)?;
    let index = timeline_arg::character_index(&timeline, args.character.as_deref())?;
    let fps = args.fps.unwrap_or(timeline.fps);
    let text = match args.format {
        PlayFormat::Csv => csv(&timeline, index, fps),
        PlayFormat::Json => json(&timeline, index, fps)?,
    };
    match &args.out {
        None => write_stdout(&text),
        Some(path) => write_file(path, &text, args.force),
    }
}

/// Writes `text` to `path`, refusing to replace a file without `force`.
pub fn write_file(path: &Path, text: &str, force: bool) -> Result<(), CliError> {
    if path.exists() && !force {
        return Err(CliError::input(format!(
            "{} exists; mien does not overwrite it without --force",
            path.display()
        )));
    }
    let mut file = std::fs::File::create(path)
        .map_err(|e| CliError::input(format!("cannot create {}: {e}", path.display())))?;
    file.write_all(text.as_bytes())
        .map_err(|e| CliError::internal(format!("cannot write {}: {e}", path.display())))
}

/// Every frame of one character as CSV (as `mien bake` also writes it).
pub fn csv(timeline: &Timeline, index: usize, fps: f64) -> String {
    let character = &timeline.characters[index];
    let mut text = String::from("time");
    for c in Channel::ALL {
        let _ = write!(text, ",{c}");
    }
    text.push_str(",LipAperture");
    for v in Viseme::ALL {
        let _ = write!(text, ",viseme.{v}");
    }
    for track in &character.tracks {
        for d in ["arousal", "valence", "agency"] {
            let _ = write!(text, ",track.{}.{d}", track.name);
        }
        for rule in timeline.rules.rules() {
            let _ = write!(text, ",track.{}.rule:{}", track.name, rule.id());
        }
    }
    text.push('\n');
    let mut sampler = Sampler::new(timeline, character);
    let mut frame = SampledFrame::default();
    for i in 0..frame_count(timeline.duration_s, fps) {
        let t = i as f64 / fps;
        sampler.sample(timeline, character, t, &mut frame);
        let _ = write!(text, "{t}");
        for v in frame.frame.channels {
            let _ = write!(text, ",{v}");
        }
        let _ = write!(text, ",{}", frame.lip_aperture);
        for v in frame.frame.visemes {
            let _ = write!(text, ",{v}");
        }
        for eval in sampler.evaluations() {
            let p = eval.point;
            let _ = write!(text, ",{},{},{}", p.arousal, p.valence, p.agency);
            for s in &eval.strengths {
                let _ = write!(text, ",{s}");
            }
        }
        text.push('\n');
    }
    text
}

fn json(timeline: &Timeline, index: usize, fps: f64) -> Result<String, CliError> {
    use crate::ordered_json::OrderedMap;
    #[derive(serde::Serialize)]
    struct Track<'a> {
        name: &'a str,
        point: OrderedMap<f64>,
        rules: OrderedMap<f64>,
    }
    #[derive(serde::Serialize)]
    struct Frame<'a> {
        time: f64,
        channels: OrderedMap<f64>,
        #[serde(rename = "LipAperture")]
        lip_aperture: f64,
        visemes: OrderedMap<f64>,
        tracks: Vec<Track<'a>>,
    }
    #[derive(serde::Serialize)]
    struct Doc<'a> {
        version: u32,
        character: &'a str,
        fps: f64,
        duration_s: f64,
        blend: &'static str,
        frames: Vec<Frame<'a>>,
    }
    let character = &timeline.characters[index];
    let mut sampler = Sampler::new(timeline, character);
    let mut sampled = SampledFrame::default();
    let mut frames = Vec::new();
    for i in 0..frame_count(timeline.duration_s, fps) {
        let t = i as f64 / fps;
        sampler.sample(timeline, character, t, &mut sampled);
        frames.push(Frame {
            time: t,
            channels: sampled.frame.iter().map(|(c, v)| (c.name(), v)).collect(),
            lip_aperture: sampled.lip_aperture,
            visemes: Viseme::ALL
                .iter()
                .map(|&v| (v.name(), sampled.frame.viseme(v)))
                .collect(),
            tracks: character
                .tracks
                .iter()
                .zip(sampler.evaluations())
                .map(|(track, eval)| Track {
                    name: &track.name,
                    point: [
                        ("arousal", eval.point.arousal),
                        ("valence", eval.point.valence),
                        ("agency", eval.point.agency),
                    ]
                    .into_iter()
                    .collect(),
                    rules: timeline
                        .rules
                        .rules()
                        .iter()
                        .zip(&eval.strengths)
                        .map(|(r, s)| (r.id(), *s))
                        .collect(),
                })
                .collect(),
        });
    }
    let doc = Doc {
        version: 1,
        character: &character.name,
        fps,
        duration_s: timeline.duration_s,
        blend: timeline.blend.name(),
        frames,
    };
    let mut text = serde_json::to_string(&doc).map_err(CliError::internal)?;
    text.push('\n');
    Ok(text)
}
