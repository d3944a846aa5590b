//! Loading the timeline a command names, with its warnings on standard error.

use std::path::Path;

use mien_files::FileAccess;
use mien_timeline::{LoadOptions, Timeline, TimelineError};

use crate::error::CliError;

/// Loads the timeline at `path` and every file it names through `access` (so a sandbox
/// holds for all of them), printing its warnings; every problem becomes one error line.
pub fn load(path: &Path, access: &FileAccess) -> Result<Timeline, CliError> {
    let options = LoadOptions {
        access: access.clone(),
    };
    match Timeline::load_with(path, &options) {
        Ok(loaded) => {
            for w in &loaded.warnings {
                eprintln!("mien: warning: {w}");
            }
            Ok(loaded.timeline)
        }
        Err(TimelineError { problems }) => {
            let lines: Vec<String> = problems.iter().map(ToString::to_string).collect();
            Err(CliError::input(lines.join("\nmien: error: ")))
        }
    }
}

/// The index of the character `name`, or the first one.
pub fn character_index(timeline: &Timeline, name: Option<&str>) -> Result<usize, CliError> {
    match name {
        None => Ok(0),
        Some(name) => timeline.character(name).map(|(i, _)| i).ok_or_else(|| {
            let known: Vec<&str> = timeline
                .characters
                .iter()
                .map(|c| c.name.as_str())
                .collect();
            CliError::input(format!(
                "no character `{}` in the timeline (it has: {})",
                mien_core::quote_token(name),
                known.join(", ")
            ))
        }),
    }
}
