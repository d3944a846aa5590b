//! `mien render`: a timeline's character rendered frame by frame, with a contact
//! sheet, the baked glTF, the channel log and (with ffmpeg) a preview video.
//!
//! The timeline engine runs on its own thread and streams frames over its bounded
//! channel (offline: lossless) to the renderer on this one.

use std::path::PathBuf;
use std::process::Command;
use std::sync::Arc;

use indicatif::{ProgressBar, ProgressStyle};
use mien_core::Frame;
use mien_render::{Image, RenderOptions, Renderer, Style, View, contact_sheet};
use mien_timeline::{Engine, EngineOptions, ManualClock, Mode, Timeline};

use mien_files::{FileAccess, shown};

use crate::error::CliError;
use crate::face_arg::{self, FaceSource, SHIPPED_HEAD_GLB};
use crate::output_folder::{self, OutputFolder};
use crate::{bake, timeline_arg};

/// How many frames the contact sheet shows, at most.
const CONTACT_FRAMES: usize = 12;
/// The contact sheet's columns.
const CONTACT_COLUMNS: u32 = 4;

/// Arguments of `mien render`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Render a timeline's character to PNG frames, a contact sheet, animation.glb, channels.csv and a preview video",
    long_about = "Render a timeline's character frame by frame, headless on the GPU (or Mesa's llvmpipe).\n\n\
The output folder (default out/<timeline stem>/) gets frames/000000.png …, contact.png (evenly spaced frames to \
look at), animation.glb and channels.csv (as `mien bake` writes them), and preview.mp4 with the voices when ffmpeg \
is on the PATH. The face is --face, else the character's `face` in the timeline, else the shipped head. \
MIEN_RENDER_BACKEND=gl|vulkan picks the graphics backend.",
    after_help = "Examples:\n  cargo run --release -- render timelines/greeting.ron\n  \
mien render timelines/cutscene.ron --character Ana --style drawing --size 768\n  \
mien render timelines/greeting.ron --face my_character.glb --out out/mine"
)]
pub struct RenderArgs {
    /// The timeline (RON, or JSON for .json).
    #[arg(value_name = "TIMELINE")]
    timeline: PathBuf,

    /// The character to render (default: the first).
    #[arg(long, value_name = "NAME")]
    character: Option<String>,

    /// The face (glTF .glb or .gltf).
    #[arg(long, value_name = "FILE")]
    face: Option<PathBuf>,

    /// `realistic` (lit, skin-toned) or `drawing` (outlines and flat tones).
    #[arg(long, value_name = "STYLE", default_value = "realistic", value_parser = parse_style)]
    style: Style,

    /// The image size in pixels (square).
    #[arg(long, value_name = "PIXELS", default_value_t = 512, value_parser = clap::value_parser!(u32).range(16..=4096))]
    size: u32,

    /// The output folder (default: out/<timeline stem>/).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Add mien's files to an existing folder that mien did not write (nothing else in it is touched, and a file of yours with an output's name is never replaced).
    #[arg(long)]
    force: bool,
}

fn parse_style(s: &str) -> Result<Style, String> {
    s.parse()
        .map_err(|_| format!("unknown style `{s}` (expected `realistic` or `drawing`)"))
}

/// Runs `mien render`.
pub fn run(args: RenderArgs, access: &FileAccess) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline, access)?;
    let index = timeline_arg::character_index(&timeline, args.character.as_deref())?;
    let character = timeline.characters[index].clone();
    let face = face_arg::load(args.face.as_deref(), character.face.as_deref(), &[], access)?;
    let renderer =
        Renderer::new(&RenderOptions::default()).map_err(|e| CliError::internal(e.to_string()))?;
    let scene = match &face.source {
        FaceSource::Shipped => renderer.load_face(SHIPPED_HEAD_GLB, &face.binding),
        FaceSource::File(path) => renderer.open_face_with(path, &face.binding, access),
    }
    .map_err(|e| CliError::input(format!("{}: {e}", face.source.label())))?;
    let out_path = args
        .out
        .clone()
        .unwrap_or_else(|| output_folder::default_for(&args.timeline));
    let mut out = OutputFolder::open(&out_path, "render", args.force, access)?;
    let count = timeline.frame_count();
    for rel in ["contact.png", "preview.mp4"]
        .into_iter()
        .map(str::to_owned)
        .chain((0..count).map(frame_name))
    {
        out.claim(&rel)?;
    }

    let contact_indices: Vec<usize> = (0..CONTACT_FRAMES.min(count))
        .map(|k| {
            if CONTACT_FRAMES.min(count) <= 1 {
                0
            } else {
                k * (count - 1) / (CONTACT_FRAMES.min(count) - 1)
            }
        })
        .collect();
    let mut options = EngineOptions::new(Mode::Offline);
    options.character = index;
    let engine = Engine::spawn(timeline.clone(), Arc::new(ManualClock::new()), options)
        .map_err(|e| CliError::internal(e.to_string()))?;
    let progress = ProgressBar::new(count as u64);
    progress.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} frames ({eta})")
            .map_err(CliError::internal)?
            .progress_chars("=> "),
    );
    progress.set_message(format!(
        "rendering {}",
        mien_core::escape_control(&character.name)
    ));
    let view = View::square(args.style, args.size);
    let mut frames: Vec<Frame> = Vec::with_capacity(count);
    let mut sheet: Vec<Image> = Vec::new();
    for engine_frame in engine.frames().iter() {
        let i = engine_frame.index as usize;
        let frame = engine_frame.sampled.frame;
        let image = renderer
            .render_frame(&scene, &frame, &view)
            .map_err(|e| CliError::internal(e.to_string()))?;
        let png = image
            .to_png()
            .map_err(|e| CliError::internal(e.to_string()))?;
        out.write(&frame_name(i), &png)?;
        if contact_indices.contains(&i) {
            sheet.push(image);
        }
        frames.push(frame);
        progress.inc(1);
    }
    progress.finish_and_clear();
    let stats = engine
        .join()
        .map_err(|e| CliError::internal(e.to_string()))?;
    if frames.len() != count || stats.frames_dropped() > 0 {
        return Err(CliError::internal(format!(
            "the engine delivered {} of {count} frames ({} dropped)",
            frames.len(),
            stats.frames_dropped()
        )));
    }
    let contact =
        contact_sheet(&sheet, CONTACT_COLUMNS).map_err(|e| CliError::internal(e.to_string()))?;
    let contact_png = contact
        .to_png()
        .map_err(|e| CliError::internal(e.to_string()))?;
    out.write("contact.png", &contact_png)?;
    bake::write_outputs(&mut out, &timeline, index, &face, &frames)?;
    preview(&timeline, &mut out)?;
    out.commit()?;
    eprintln!(
        "mien: rendered {count} frames of {} ({} style, {}×{}) into {}; look at {}",
        mien_core::escape_control(&character.name),
        args.style,
        args.size,
        args.size,
        shown(&out_path),
        shown(&out_path.join("contact.png"))
    );
    Ok(())
}

/// The printf pattern of the frames' paths, as ffmpeg reads them.
fn frame_pattern() -> String {
    "frames/%06d.png".to_owned()
}

/// The output path of frame `i`.
fn frame_name(i: usize) -> String {
    format!("frames/{i:06}.png")
}

/// Encodes `preview.mp4` from the frames with every voice of the timeline, when ffmpeg is on the PATH.
fn preview(timeline: &Timeline, out: &mut OutputFolder) -> Result<(), CliError> {
    if Command::new("ffmpeg").arg("-version").output().is_err() {
        eprintln!(
            "mien: note: ffmpeg is not on the PATH, so there is no preview.mp4 (the frames are in {})",
            shown(&out.root().join("frames"))
        );
        return Ok(());
    }
    let voices: Vec<_> = timeline.characters.iter().flat_map(|c| &c.voices).collect();
    let mut cmd = Command::new("ffmpeg");
    cmd.args(["-hide_banner", "-loglevel", "error", "-y", "-framerate"])
        .arg(timeline.fps.to_string())
        .arg("-i")
        .arg(out.staged_path_of(&frame_pattern()));
    for v in &voices {
        cmd.arg("-i").arg(&v.audio);
    }
    if !voices.is_empty() {
        let mut filter = String::new();
        for (k, v) in voices.iter().enumerate() {
            let ms = (v.start_s * 1000.0).round() as u64;
            filter.push_str(&format!(
                "[{}:a]aresample=48000,adelay={ms}:all=1[a{k}];",
                k + 1
            ));
        }
        for k in 0..voices.len() {
            filter.push_str(&format!("[a{k}]"));
        }
        filter.push_str(&format!("amix=inputs={}:normalize=0[mix]", voices.len()));
        cmd.args([
            "-filter_complex",
            &filter,
            "-map",
            "0:v",
            "-map",
            "[mix]",
            "-c:a",
            "aac",
        ]);
    }
    cmd.args(["-c:v", "libx264", "-pix_fmt", "yuv420p", "-t"])
        .arg(timeline.duration_s.to_string())
        .arg(out.external("preview.mp4")?);
    let result = cmd
        .output()
        .map_err(|e| CliError::internal(format!("ffmpeg: {e}")))?;
    if !result.status.success() {
        return Err(CliError::internal(format!(
            "ffmpeg could not encode preview.mp4: {}",
            String::from_utf8_lossy(&result.stderr).trim()
        )));
    }
    out.adopt("preview.mp4")
}
