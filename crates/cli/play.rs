//! `mien play`: every frame of a timeline's character, broken down into its
//! expression units: channels, LipAperture, visemes, each track's emotion point and
//! the strength of every rule.

use std::fmt::Write as _;
use std::io::Write;
use std::path::PathBuf;

use mien_core::{Channel, Viseme};
use mien_files::{FileAccess, shown};
use mien_timeline::{SampledFrame, Sampler, Timeline, frame_count};

use crate::error::CliError;
use crate::{atomic_file, timeline_arg, write_stdout_with};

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

    /// The rule set, replacing the timeline's `rules`: a built-in set by name (`perceptual`,
    /// the default, fitted to the FACS prototypes; `arya2009`, the paper's Table 6) or a
    /// rule file in RON.
    #[arg(long, value_name = "NAME|FILE")]
    rules: Option<PathBuf>,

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
    #[arg(long, value_name = "FPS", value_parser = crate::fps_arg::parse)]
    fps: Option<f64>,

    /// The character to play (default: the first).
    #[arg(long, value_name = "NAME")]
    character: Option<String>,
}

/// Runs `mien play`.
pub fn run(args: PlayArgs, access: &FileAccess) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline, args.rules.as_deref(), access)?;
    let index = timeline_arg::character_index(&timeline, args.character.as_deref())?;
    let fps = args.fps.unwrap_or(timeline.fps);
    crate::fps_arg::checked_frame_count(timeline.duration_s, fps)?;
    let write = |w: &mut dyn Write| -> std::io::Result<()> {
        match args.format {
            PlayFormat::Csv => write_csv(w, &timeline, index, fps),
            PlayFormat::Json => write_json(w, &timeline, index, fps),
        }
    };
    match &args.out {
        None => write_stdout_with(write),
        Some(path) => {
            access.check_write(path).map_err(CliError::input)?;
            if std::fs::symlink_metadata(path).is_ok() && !args.force {
                return Err(CliError::input(format!(
                    "{} exists; mien does not overwrite it without --force",
                    shown(path)
                )));
            }
            atomic_file::write_with(path, |w| {
                write(w)
                    .map_err(|e| CliError::internal(format!("cannot write {}: {e}", shown(path))))
            })
        }
    }
}

/// Every frame of one character as CSV (as `mien bake` also writes it), streamed row by row.
pub fn write_csv(
    w: &mut dyn Write,
    timeline: &Timeline,
    index: usize,
    fps: f64,
) -> std::io::Result<()> {
    let character = &timeline.characters[index];
    let mut row = String::from("time");
    for c in Channel::ALL {
        let _ = write!(row, ",{c}");
    }
    row.push_str(",LipAperture");
    for v in Viseme::ALL {
        let _ = write!(row, ",viseme.{v}");
    }
    for track in &character.tracks {
        for d in ["arousal", "valence", "agency"] {
            let _ = write!(row, ",track.{}.{d}", track.name);
        }
        for rule in timeline.rules.rules() {
            let _ = write!(row, ",track.{}.rule:{}", track.name, rule.id());
        }
    }
    row.push('\n');
    w.write_all(row.as_bytes())?;
    let mut sampler = Sampler::new(timeline, character);
    let mut frame = SampledFrame::default();
    for i in 0..frame_count(timeline.duration_s, fps) {
        let t = i as f64 / fps;
        sampler.sample(timeline, character, t, &mut frame);
        row.clear();
        let _ = write!(row, "{t}");
        for v in frame.frame.channels {
            let _ = write!(row, ",{v}");
        }
        let _ = write!(row, ",{}", frame.lip_aperture);
        for v in frame.frame.visemes {
            let _ = write!(row, ",{v}");
        }
        for eval in sampler.evaluations() {
            let p = eval.point;
            let _ = write!(row, ",{},{},{}", p.arousal, p.valence, p.agency);
            for s in &eval.strengths {
                let _ = write!(row, ",{s}");
            }
        }
        row.push('\n');
        w.write_all(row.as_bytes())?;
    }
    Ok(())
}

/// Every frame of one character as one JSON document, streamed frame by frame.
fn write_json(
    w: &mut dyn Write,
    timeline: &Timeline,
    index: usize,
    fps: f64,
) -> std::io::Result<()> {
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
    let character = &timeline.characters[index];
    w.write_all(b"{\"version\":1,\"character\":")?;
    serde_json::to_writer(&mut *w, &character.name)?;
    w.write_all(b",\"fps\":")?;
    serde_json::to_writer(&mut *w, &fps)?;
    w.write_all(b",\"duration_s\":")?;
    serde_json::to_writer(&mut *w, &timeline.duration_s)?;
    w.write_all(b",\"blend\":")?;
    serde_json::to_writer(&mut *w, timeline.blend.name())?;
    w.write_all(b",\"frames\":[")?;
    let mut sampler = Sampler::new(timeline, character);
    let mut sampled = SampledFrame::default();
    for i in 0..frame_count(timeline.duration_s, fps) {
        let t = i as f64 / fps;
        sampler.sample(timeline, character, t, &mut sampled);
        if i > 0 {
            w.write_all(b",")?;
        }
        let frame = Frame {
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
        };
        serde_json::to_writer(&mut *w, &frame)?;
    }
    w.write_all(b"]}\n")
}
