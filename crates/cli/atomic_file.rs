//! Files written whole or not at all: into a temporary name beside the target, then
//! renamed into place, so a reader (or a run killed half way) never sees half a file.

use std::io::Write;
use std::path::{Path, PathBuf};

use mien_files::shown;

use crate::error::CliError;

/// The temporary name for `path` in its own folder.
fn temporary(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    path.with_file_name(format!(".{name}.mien-tmp-{}", std::process::id()))
}

/// Writes `path` by streaming into `fill`, replacing it whole when everything was
/// written; on any failure the temporary file is removed and `path` is as it was.
pub fn write_with(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let temp = temporary(path);
    let result = (|| {
        let file = std::fs::File::create(&temp)
            .map_err(|e| CliError::input(format!("cannot create {}: {e}", shown(path))))?;
        let mut writer = std::io::BufWriter::new(file);
        fill(&mut writer)?;
        writer
            .flush()
            .map_err(|e| CliError::internal(format!("cannot write {}: {e}", shown(path))))?;
        drop(writer);
        std::fs::rename(&temp, path)
            .map_err(|e| CliError::internal(format!("cannot write {}: {e}", shown(path))))
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    result
}

/// Replaces `path` whole with `bytes`.
pub fn replace(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    write_with(path, |w| {
        w.write_all(bytes)
            .map_err(|e| CliError::internal(format!("cannot write {}: {e}", shown(path))))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_write_leaves_the_old_file_and_no_temporary() {
        let dir = std::env::temp_dir().join(format!("mien-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("frames.csv");
        replace(&path, b"old").unwrap();
        let failed = write_with(&path, |w| {
            w.write_all(b"half").unwrap();
            Err(CliError::internal("No space left on device"))
        });
        assert!(failed.is_err());
        assert_eq!(std::fs::read(&path).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        replace(&path, b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
