//! `mien check`: validates a timeline and every file it names, reporting every problem.

use std::path::PathBuf;

use mien_files::{FileAccess, shown};

use crate::error::CliError;
use crate::{face_arg, timeline_arg, write_stdout};

/// Arguments of `mien check`.
#[derive(Debug, clap::Args)]
#[command(
    about = "Validate a timeline and every file it names; report every problem with file, line and column",
    after_help = "Example:\n  mien check timelines/greeting.ron"
)]
pub struct CheckArgs {
    /// The timeline (RON, or JSON for .json).
    #[arg(value_name = "TIMELINE")]
    timeline: PathBuf,

    /// The rule set, replacing the timeline's `rules`: a built-in set by name (`perceptual`,
    /// the default, fitted to the FACS prototypes; `arya2009`, the paper's Table 6) or a
    /// rule file in RON.
    #[arg(long, value_name = "NAME|FILE")]
    rules: Option<PathBuf>,
}

/// Runs `mien check`.
pub fn run(args: CheckArgs, access: &FileAccess) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline, args.rules.as_deref(), access)?;
    // Every character's face, as bake and render would load and bind it.
    let mut faces = Vec::new();
    for c in &timeline.characters {
        let face = face_arg::load_for(c, None, &[], access)?;
        faces.push(face.source.label());
    }
    let mut text = format!(
        "{}: ok: {:.3} s, {} frames at {} fps, blend {}\n",
        shown(&args.timeline),
        timeline.duration_s,
        timeline.frame_count(),
        timeline.fps,
        timeline.blend
    );
    for (c, face) in timeline.characters.iter().zip(&faces) {
        text.push_str(&format!(
            "  {}: {} track(s), {} voice clip(s), {} dampening envelope(s), face {face}\n",
            mien_core::escape_control(&c.name),
            c.tracks.len(),
            c.voices.len(),
            c.envelopes.len()
        ));
        for v in c.voices.iter().filter(|v| v.cues.is_none()) {
            let with = v
                .audio_fallback
                .as_ref()
                .map_or(String::new(), |p| format!(" with {}", shown(p)));
            text.push_str(&format!(
                "    voice at {}: {} has no cue file: timed by the audio-only analyser{with}\n",
                mien_core::seconds(v.start_s),
                shown(&v.audio)
            ));
        }
    }
    write_stdout(&text)
}
