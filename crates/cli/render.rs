//! `mien render`: a timeline's characters rendered side by side frame by frame, with a
//! contact sheet, the baked glTF, the channel log and (with ffmpeg) a preview video.
//!
//! The timeline engine runs on its own thread per character and streams frames over
//! its bounded channel (offline: lossless) to the renderer on this one.

use std::path::PathBuf;
use std::process::Command;
use std::sync::Arc;

use indicatif::{ProgressBar, ProgressStyle};
use mien_core::Frame;
use mien_render::{FaceScene, Image, Orbit, RenderOptions, Renderer, Style, View, contact_sheet};
use mien_timeline::{Engine, EngineOptions, ManualClock, Mode, Timeline};

use mien_files::{FileAccess, shown};

use crate::error::CliError;
use crate::face_arg::{self, BoundFace};
use crate::output_folder::{self, OutputFolder};
use crate::{bake, timeline_arg};

/// How many frames the contact sheet shows, at most.
const CONTACT_FRAMES: usize = 12;
/// The contact sheet's columns.
const CONTACT_COLUMNS: u32 = 4;

/// Arguments of `mien render`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Render a timeline's characters to PNG frames, a contact sheet, animation.glb, channels.csv and a preview video",
    long_about = "Render a timeline's characters frame by frame, side by side (each with its own face and \
framing), headless on the GPU (or Mesa's llvmpipe).\n\n\
The output folder (default out/<timeline stem>/) gets frames/000000.png …, contact.png (evenly spaced frames with \
their times, to look at), animation.glb and channels.csv (as `mien bake` writes them, with animation.vrma for a \
VRM avatar: per character in a subfolder when there are several), and preview.mp4 with every voice when ffmpeg is on the PATH. The face is \
--face, else the character's `face` in the timeline, else the shipped head; --map, else the character's `map`, \
else the shipped rig maps drive it. Each face is turned upright and toward the camera whatever axes its file \
uses (from its targets: the eyes above the mouth; else a head bone; else node transforms) and framed on the head; \
--camera turns or moves the camera from there. MIEN_RENDER_BACKEND=gl|vulkan picks the graphics backend.",
    after_help = "Examples:\n  cargo run --release -- render timelines/greeting.ron\n  \
mien render timelines/cutscene.ron                # Ana and Ben side by side\n  \
mien render timelines/cutscene.ron --character Ana --style drawing --size 768\n  \
mien render timelines/greeting.ron --face my_character.glb --out out/mine\n  \
mien render timelines/greeting.ron --camera yaw=35,pitch=-10,distance=1.3"
)]
pub struct RenderArgs {
    /// The timeline (RON, or JSON for .json).
    #[arg(value_name = "TIMELINE")]
    timeline: PathBuf,

    /// The rule set, replacing the timeline's `rules`: a built-in set by name (`perceptual`,
    /// the default, fitted to the FACS prototypes; `arya2009`, the paper's Table 6) or a
    /// rule file in RON.
    #[arg(long, value_name = "NAME|FILE")]
    rules: Option<PathBuf>,

    /// A character to render (repeatable; default: every character, side by side).
    #[arg(long, value_name = "NAME")]
    character: Vec<String>,

    /// The face (glTF .glb or .gltf, or a VRM avatar .vrm), for every character rendered.
    #[arg(long, value_name = "FILE")]
    face: Option<PathBuf>,

    /// A rig map in RON (repeatable), for every character rendered; replaces the shipped
    /// maps and the timeline's `map`.
    #[arg(long, value_name = "FILE")]
    map: Vec<PathBuf>,

    /// `realistic` (lit, skin-toned) or `drawing` (outlines, the expression's creases and flat tones).
    #[arg(long, value_name = "STYLE", default_value = "realistic", value_parser = parse_style)]
    style: Style,

    /// Where the camera stands: yaw and pitch in degrees from the front (yaw
    /// positive toward the character's left, pitch positive from above) and
    /// distance as a multiple of the portrait's, e.g. `yaw=30,pitch=10,distance=1.5`.
    #[arg(long, value_name = "yaw=DEG,pitch=DEG,distance=X", default_value = "yaw=0,pitch=0,distance=1", value_parser = parse_camera, allow_hyphen_values = true)]
    camera: Orbit,

    /// The size in pixels of each character's square of the image.
    #[arg(long, value_name = "PIXELS", default_value_t = 512, value_parser = clap::value_parser!(u32).range(16..=4096))]
    size: u32,

    /// The output folder (default: out/<timeline stem>/).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,

    /// Add mien's files to an existing folder that mien did not write (nothing else in it is touched, and a file of yours with an output's name is never replaced).
    #[arg(long)]
    force: bool,
}

fn parse_camera(s: &str) -> Result<Orbit, String> {
    s.parse()
        .map_err(|e: mien_render::ParseOrbitError| e.to_string())
}

fn parse_style(s: &str) -> Result<Style, String> {
    s.parse()
        .map_err(|_| format!("unknown style `{s}` (expected `realistic` or `drawing`)"))
}

/// Runs `mien render`.
pub fn run(args: RenderArgs, access: &FileAccess) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline, args.rules.as_deref(), access)?;
    let picked = timeline_arg::character_indices(&timeline, &args.character)?;
    let prefixes = timeline_arg::output_prefixes(&timeline, &picked);
    let mut faces = Vec::new();
    for &index in &picked {
        faces.push(face_arg::load_for(
            &timeline.characters[index],
            args.face.as_deref(),
            &args.map,
            access,
        )?);
    }
    let renderer =
        Renderer::new(&RenderOptions::default()).map_err(|e| CliError::internal(e.to_string()))?;
    let mut scenes = Vec::new();
    for face in &faces {
        scenes.push(load_scene(&renderer, face)?);
    }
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

    let shown_frames = CONTACT_FRAMES.min(count);
    let contact_indices: Vec<usize> = (0..shown_frames)
        .map(|k| {
            if shown_frames <= 1 {
                0
            } else {
                k * (count - 1) / (shown_frames - 1)
            }
        })
        .collect();
    let names: Vec<String> = picked
        .iter()
        .map(|&i| mien_core::escape_control(&timeline.characters[i].name))
        .collect();
    let view = View {
        camera: args.camera,
        ..View::square(args.style, args.size)
    };
    let rendered = render_frames(
        &timeline,
        &picked,
        &renderer,
        &scenes,
        &view,
        &mut out,
        &contact_indices,
    )?;
    let (frames, sheet, labels) = (rendered.frames, rendered.sheet, rendered.labels);
    let columns = if picked.len() > 1 {
        CONTACT_COLUMNS.div_ceil(2)
    } else {
        CONTACT_COLUMNS
    };
    let contact =
        contact_sheet(&sheet, &labels, columns).map_err(|e| CliError::internal(e.to_string()))?;
    let contact_png = contact
        .to_png()
        .map_err(|e| CliError::internal(e.to_string()))?;
    out.write("contact.png", &contact_png)?;
    for (k, &index) in picked.iter().enumerate() {
        bake::write_outputs(
            &mut out,
            &prefixes[k],
            &timeline,
            index,
            &faces[k],
            &frames[k],
        )?;
    }
    encode_movie(&timeline, &mut out, "preview.mp4")?;
    out.commit()?;
    eprintln!(
        "mien: rendered {count} frames of {} ({} style, {}×{} each) into {}; look at {}",
        names.join(", "),
        args.style,
        args.size,
        args.size,
        shown(&out_path),
        shown(&out_path.join("contact.png"))
    );
    Ok(())
}

/// The renderer's scene of a bound face (the shipped head, or a face file).
pub fn load_scene(renderer: &Renderer, face: &BoundFace) -> Result<FaceScene, CliError> {
    let scene = renderer
        .load(&face.face, &face.binding)
        .map_err(|e| CliError::input(format!("{}: {e}", face.source.label())))?;
    for w in scene.warnings() {
        eprintln!("mien: warning: {}: {w}", face.source.label());
    }
    Ok(scene)
}

/// What [`render_frames`] made: each character's frames, and the contact sheet's images
/// with their labels.
pub struct RenderedFrames {
    /// The frames of each picked character, in order.
    pub frames: Vec<Vec<Frame>>,
    /// The images of the frames at the contact indices.
    pub sheet: Vec<Image>,
    /// Their times, as the contact sheet labels them.
    pub labels: Vec<String>,
}

/// Renders every frame of the `picked` characters of `timeline` side by side (each
/// with its scene) into `out` as `frames/000000.png` …, streaming from one timeline
/// engine per character, with a progress bar on a terminal.
pub fn render_frames(
    timeline: &Timeline,
    picked: &[usize],
    renderer: &Renderer,
    scenes: &[FaceScene],
    view: &View,
    out: &mut OutputFolder,
    contact_indices: &[usize],
) -> Result<RenderedFrames, CliError> {
    let mut engines = Vec::new();
    for &index in picked {
        let mut options = EngineOptions::new(Mode::Offline);
        options.character = index;
        engines.push(
            Engine::spawn(timeline.clone(), Arc::new(ManualClock::new()), options)
                .map_err(|e| CliError::internal(e.to_string()))?,
        );
    }
    let names: Vec<String> = picked
        .iter()
        .map(|&i| mien_core::escape_control(&timeline.characters[i].name))
        .collect();
    let count = timeline.frame_count();
    let progress = ProgressBar::new(count as u64);
    progress.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} frames ({eta})")
            .map_err(CliError::internal)?
            .progress_chars("=> "),
    );
    progress.set_message(format!("rendering {}", names.join(", ")));
    let mut frames: Vec<Vec<Frame>> = vec![Vec::with_capacity(count); picked.len()];
    let mut sheet: Vec<Image> = Vec::new();
    let mut labels: Vec<String> = Vec::new();
    for i in 0..count {
        let mut images = Vec::with_capacity(picked.len());
        for (k, engine) in engines.iter().enumerate() {
            let Ok(engine_frame) = engine.frames().recv() else {
                break;
            };
            if engine_frame.index as usize != i {
                return Err(CliError::internal(format!(
                    "the engine sent frame {} where frame {i} was due",
                    engine_frame.index
                )));
            }
            let frame = engine_frame.sampled.frame;
            images.push(
                renderer
                    .render_frame(&scenes[k], &frame, view)
                    .map_err(|e| CliError::internal(e.to_string()))?,
            );
            frames[k].push(frame);
        }
        if images.len() != picked.len() {
            break;
        }
        let image = side_by_side(&images)?;
        let png = image
            .to_png()
            .map_err(|e| CliError::internal(e.to_string()))?;
        out.write(&frame_name(i), &png)?;
        if contact_indices.contains(&i) {
            sheet.push(image);
            labels.push(format!("{:.2} s", i as f64 / timeline.fps));
        }
        progress.inc(1);
    }
    progress.finish_and_clear();
    for engine in engines {
        let stats = engine
            .join()
            .map_err(|e| CliError::internal(e.to_string()))?;
        if stats.frames_dropped() > 0 {
            return Err(CliError::internal(format!(
                "the engine dropped {} frames",
                stats.frames_dropped()
            )));
        }
    }
    if frames.iter().any(|f| f.len() != count) {
        return Err(CliError::internal(format!(
            "the engines delivered fewer than the timeline's {count} frames"
        )));
    }
    Ok(RenderedFrames {
        frames,
        sheet,
        labels,
    })
}

/// The characters' images of one frame side by side, left to right in timeline order.
fn side_by_side(images: &[Image]) -> Result<Image, CliError> {
    if let [one] = images {
        return Ok(one.clone());
    }
    let (w, h) = (images[0].width(), images[0].height());
    let mut pixels = Vec::with_capacity((w * h * 4) as usize * images.len());
    for y in 0..h as usize {
        for image in images {
            let row = w as usize * 4;
            pixels.extend_from_slice(&image.pixels()[y * row..(y + 1) * row]);
        }
    }
    Image::from_rgba(w * images.len() as u32, h, pixels)
        .ok_or_else(|| CliError::internal("the characters' images differ in size"))
}

/// The printf pattern of the frames' paths, as ffmpeg reads them.
fn frame_pattern() -> String {
    "frames/%06d.png".to_owned()
}

/// The output path of frame `i`.
fn frame_name(i: usize) -> String {
    format!("frames/{i:06}.png")
}

/// Whether ffmpeg is on the PATH.
pub fn have_ffmpeg() -> bool {
    Command::new("ffmpeg").arg("-version").output().is_ok()
}

/// Encodes the movie `rel` from the frames with every voice of the timeline, when
/// ffmpeg is on the PATH (else says so and returns `false`). The encoding is bit-exact,
/// so the same frames and voices give the same file.
pub fn encode_movie(
    timeline: &Timeline,
    out: &mut OutputFolder,
    rel: &str,
) -> Result<bool, CliError> {
    if !have_ffmpeg() {
        eprintln!(
            "mien: note: ffmpeg is not on the PATH, so there is no {rel} (the frames are in {})",
            shown(&out.root().join("frames"))
        );
        return Ok(false);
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
    cmd.args(["-c:v", "libx264", "-pix_fmt", "yuv420p", "-threads", "1"])
        .args([
            "-fflags",
            "+bitexact",
            "-flags",
            "+bitexact",
            "-map_metadata",
            "-1",
            "-t",
        ])
        .arg(timeline.duration_s.to_string())
        .arg(out.external(rel)?);
    let result = cmd
        .output()
        .map_err(|e| CliError::internal(format!("ffmpeg: {e}")))?;
    if !result.status.success() {
        return Err(CliError::internal(format!(
            "ffmpeg could not encode {rel}: {}",
            String::from_utf8_lossy(&result.stderr).trim()
        )));
    }
    out.adopt(rel)?;
    Ok(true)
}
