//! `mien bake`: a timeline's character baked into glTF morph-target animation.

use std::path::PathBuf;

use mien_core::Frame;
use mien_timeline::{SampledFrame, Sampler, Timeline, frame_count};

use mien_files::{FileAccess, shown};

use crate::error::CliError;
use crate::face_arg::{self, BoundFace};
use crate::output_folder::{self, OutputFolder};
use crate::{play, timeline_arg};

/// Arguments of `mien bake`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Bake a timeline into glTF animation of a face's morph targets (animation.glb) and channels.csv",
    long_about = "Bake a timeline into glTF animation of a face's morph-target weights at the timeline's frame rate.\n\n\
Writes animation.glb (the face with the animation appended, the rest of the asset intact; playable in any glTF \
viewer, engine or Blender) and channels.csv (as `mien play` writes it) into the output folder. The face is --face, \
else the character's `face` in the timeline, else the shipped head (assets/faces/head.glb, built into mien). Faces with ARKit-52 or \
Oculus-viseme target names need no configuration.",
    after_help = "Examples:\n  mien bake timelines/greeting.ron --face my_character.glb --out out/greeting\n  \
mien bake timelines/cutscene.ron --character Ana"
)]
pub struct BakeArgs {
    /// The timeline (RON, or JSON for .json).
    #[arg(value_name = "TIMELINE")]
    timeline: PathBuf,

    /// The face (glTF .glb or .gltf).
    #[arg(long, value_name = "FILE")]
    face: Option<PathBuf>,

    /// The character to bake (default: the first).
    #[arg(long, value_name = "NAME")]
    character: Option<String>,

    /// The output folder (default: out/<timeline stem>/).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Add mien's files to an existing folder that mien did not write (nothing else in it is touched, and a file of yours with an output's name is never replaced).
    #[arg(long)]
    force: bool,
}

/// Samples every frame of character `index` at the timeline's frame rate.
pub fn frames(timeline: &Timeline, index: usize) -> Vec<Frame> {
    let character = &timeline.characters[index];
    let mut sampler = Sampler::new(timeline, character);
    let mut sampled = SampledFrame::default();
    (0..frame_count(timeline.duration_s, timeline.fps))
        .map(|i| {
            sampler.sample(timeline, character, i as f64 / timeline.fps, &mut sampled);
            sampled.frame
        })
        .collect()
}

/// Writes `animation.glb` (the face with `frames` baked onto it) and `channels.csv` into `out`.
pub fn write_outputs(
    out: &mut OutputFolder,
    timeline: &Timeline,
    index: usize,
    face: &BoundFace,
    frames: &[Frame],
) -> Result<(), CliError> {
    let character = &timeline.characters[index];
    out.claim("animation.glb")?;
    out.claim("channels.csv")?;
    let glb = mien_rig::bake(
        &face.face,
        &face.binding,
        frames,
        timeline.fps,
        &character.name,
    )
    .map_err(|e| CliError::input(format!("{}: {e}", face.source.label())))?;
    out.write("animation.glb", &glb)?;
    out.write_with("channels.csv", |w| {
        play::write_csv(w, timeline, index, timeline.fps)
    })
}

/// Runs `mien bake`.
pub fn run(args: BakeArgs, access: &FileAccess) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline, access)?;
    let index = timeline_arg::character_index(&timeline, args.character.as_deref())?;
    let character = &timeline.characters[index];
    let face = face_arg::load(args.face.as_deref(), character.face.as_deref(), &[], access)?;
    let out_path = args
        .out
        .clone()
        .unwrap_or_else(|| output_folder::default_for(&args.timeline));
    let mut out = OutputFolder::open(&out_path, "bake", args.force, access)?;
    let frames = frames(&timeline, index);
    write_outputs(&mut out, &timeline, index, &face, &frames)?;
    out.commit()?;
    eprintln!(
        "mien: baked {} frames of {} at {} fps onto {} into {}",
        frames.len(),
        mien_core::escape_control(&character.name),
        timeline.fps,
        face.source.label(),
        shown(&out_path)
    );
    Ok(())
}
