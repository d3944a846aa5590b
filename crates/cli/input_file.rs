//! Reading the files a command names, through the run's [`FileAccess`].

use std::path::Path;

use mien_files::FileAccess;

use crate::error::CliError;

/// Reads the text file `path` (`what` names its kind in errors: "the rule file").
pub fn read_text(access: &FileAccess, path: &Path, what: &str) -> Result<String, CliError> {
    access.read_text(path, what).map_err(CliError::input)
}

/// Reads the file `path` of at most `limit` bytes.
pub fn read_bytes(
    access: &FileAccess,
    path: &Path,
    limit: u64,
    what: &str,
) -> Result<Vec<u8>, CliError> {
    access.read(path, limit, what).map_err(CliError::input)
}
