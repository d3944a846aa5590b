//! `--audio-fallback FILE`: the audio analysis's parameters from a file, for `lipsync`
//! and `lines`.

use std::path::Path;

use mien_files::{FileAccess, shown};
use mien_speech::AudioFallbackParams;

use crate::error::CliError;
use crate::input_file;

/// Reads and checks the parameter file at `path`: its text and what it says (an error
/// at its line and column, exit 2, when it is not valid).
pub fn read(access: &FileAccess, path: &Path) -> Result<(String, AudioFallbackParams), CliError> {
    let text = input_file::read_text(access, path, "the audio fallback parameters")?;
    let params = AudioFallbackParams::from_ron(&shown(path), &text).map_err(CliError::input)?;
    Ok((text, params))
}

/// The parameters of `--audio-fallback` where given, else the built-in ones.
pub fn or_builtin(
    path: Option<&Path>,
    access: &FileAccess,
) -> Result<AudioFallbackParams, CliError> {
    match path {
        None => Ok(AudioFallbackParams::builtin()),
        Some(p) => read(access, p).map(|(_, params)| params),
    }
}
