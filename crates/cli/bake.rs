//! `mien bake`: a timeline's characters baked into glTF morph-target animation.

use std::path::PathBuf;

use mien_core::Frame;
use mien_files::{FileAccess, shown};
use mien_timeline::{SampledFrame, Sampler, Timeline, frame_count};

use crate::error::CliError;
use crate::face_arg::{self, BoundFace};
use crate::output_folder::{self, OutputFolder};
use crate::{play, timeline_arg};

/// Arguments of `mien bake`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Bake a timeline into glTF animation of each character's face (animation.glb) and channels.csv",
    long_about = "Bake a timeline into glTF animation of a face's morph-target weights at the timeline's frame rate.\n\n\
Writes animation.glb (the face with the animation appended, the rest of the asset intact; playable in any glTF \
viewer, engine or Blender) and channels.csv (as `mien play` writes it) into the output folder. With one character \
(or one --character) they lie at the folder's root; with several, each character's are in a subfolder named after \
it (`Ana/animation.glb`, `Ana/channels.csv`), since each may have its own face. The face is --face, else the \
character's `face` in the timeline, else the shipped head (assets/faces/head.glb, built into mien). Faces with \
ARKit-52, Oculus-viseme, VRoid (Fcl_...) or Ready Player Me (mouthSmile, eyesClosed, ...) target names need no configuration (eyes that the skeleton's eye bones \
turn are baked as those bones' rotations), nor do VRM avatars (.vrm), driven through the preset expressions they \
declare; any other face needs a rig map (--map, or the character's `map` in the timeline). A VRM avatar also gets \
animation.vrma (VRM Animation: its presets' weights and the gaze), which VRM runtimes such as three-vrm and UniVRM \
play on any avatar; they set preset-bound targets themselves, overriding animation.glb's weights of them.",
    after_help = "Examples:\n  mien bake timelines/greeting.ron --face my_character.glb --out out/greeting\n  \
mien bake timelines/cutscene.ron                  # Ana/ and Ben/\n  \
mien bake timelines/cutscene.ron --character Ana  # Ana's files at the root\n  \
mien bake timelines/greeting.ron --face robot.glb --map robot_map.ron"
)]
pub struct BakeArgs {
    /// The timeline (RON, or JSON for .json).
    #[arg(value_name = "TIMELINE")]
    timeline: PathBuf,

    /// The rule set, replacing the timeline's `rules`: a built-in set by name (`perceptual`,
    /// the default, fitted to the FACS prototypes; `arya2009`, the paper's Table 6) or a
    /// rule file in RON.
    #[arg(long, value_name = "NAME|FILE")]
    rules: Option<PathBuf>,

    /// The face (glTF .glb or .gltf, or a VRM avatar .vrm), for every character baked.
    #[arg(long, value_name = "FILE")]
    face: Option<PathBuf>,

    /// A rig map in RON (repeatable), for every character baked; replaces the shipped maps
    /// and the timeline's `map`.
    #[arg(long, value_name = "FILE")]
    map: Vec<PathBuf>,

    /// A character to bake (repeatable; default: every character).
    #[arg(long, value_name = "NAME")]
    character: Vec<String>,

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

/// Writes `animation.glb` (the face with `frames` baked onto it), for a VRM avatar
/// `animation.vrma` (its presets' weights and gaze), and `channels.csv` of character
/// `index` into `out`, under `prefix` (`""` or `"Ana/"`).
pub fn write_outputs(
    out: &mut OutputFolder,
    prefix: &str,
    timeline: &Timeline,
    index: usize,
    face: &BoundFace,
    frames: &[Frame],
) -> Result<(), CliError> {
    let character = &timeline.characters[index];
    let (glb_path, csv_path) = (
        format!("{prefix}animation.glb"),
        format!("{prefix}channels.csv"),
    );
    out.claim(&glb_path)?;
    out.claim(&csv_path)?;
    let glb = mien_rig::bake_with_eyes(
        &face.face,
        &face.binding,
        frames,
        timeline.fps,
        &character.name,
        face.eye_turns(),
    )
    .map_err(|e| CliError::input(format!("{}: {e}", face.source.label())))?;
    out.write(&glb_path, &glb)?;
    // A VRM runtime sets the preset-bound targets from its presets at every frame,
    // overriding the baked weights: a VRM avatar also gets the presets' own animation.
    if face.face.vrm().is_some() {
        let vrma_path = format!("{prefix}animation.vrma");
        out.claim(&vrma_path)?;
        let vrma = mien_rig::write_vrma(frames, timeline.fps, &character.name)
            .map_err(|e| CliError::input(format!("{}: {e}", face.source.label())))?;
        out.write(&vrma_path, &vrma)?;
    }
    out.write_with(&csv_path, |w| {
        play::write_csv(w, timeline, index, timeline.fps)
    })
}

/// Runs `mien bake`.
pub fn run(args: BakeArgs, access: &FileAccess) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline, args.rules.as_deref(), access)?;
    let picked = timeline_arg::character_indices(&timeline, &args.character)?;
    let prefixes = timeline_arg::output_prefixes(&timeline, &picked);
    let mut faces = Vec::new();
    for &index in &picked {
        let character = &timeline.characters[index];
        faces.push(face_arg::load_for(
            character,
            args.face.as_deref(),
            &args.map,
            access,
        )?);
    }
    let out_path = args
        .out
        .clone()
        .unwrap_or_else(|| output_folder::default_for(&args.timeline));
    let mut out = OutputFolder::open(&out_path, "bake", args.force, access)?;
    let mut summary = Vec::new();
    for ((&index, face), prefix) in picked.iter().zip(&faces).zip(&prefixes) {
        let frames = frames(&timeline, index);
        write_outputs(&mut out, prefix, &timeline, index, face, &frames)?;
        summary.push(format!(
            "{} onto {}",
            mien_core::escape_control(&timeline.characters[index].name),
            face.source.label()
        ));
    }
    out.commit()?;
    eprintln!(
        "mien: baked {} frames at {} fps of {} into {}",
        timeline.frame_count(),
        timeline.fps,
        summary.join(", "),
        shown(&out_path)
    );
    Ok(())
}
