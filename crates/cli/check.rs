//! `mien check`: validates a timeline and every file it names, reporting every problem.

use std::path::PathBuf;

use crate::error::CliError;
use crate::{timeline_arg, write_stdout};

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
}

/// Runs `mien check`.
pub fn run(args: CheckArgs) -> Result<(), CliError> {
    let timeline = timeline_arg::load(&args.timeline)?;
    let mut text = format!(
        "{}: ok: {:.3} s, {} frames at {} fps, blend {}\n",
        args.timeline.display(),
        timeline.duration_s,
        timeline.frame_count(),
        timeline.fps,
        timeline.blend
    );
    for c in &timeline.characters {
        text.push_str(&format!(
            "  {}: {} track(s), {} voice clip(s), {} dampening envelope(s)\n",
            c.name,
            c.tracks.len(),
            c.voices.len(),
            c.envelopes.len()
        ));
    }
    write_stdout(&text)
}
