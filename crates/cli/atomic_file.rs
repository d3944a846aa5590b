//! Files written whole or not at all: into a temporary name beside the target, then
//! renamed into place, so a reader (or a run killed half way) never sees half a file.

use std::io::Write;
use std::path::{Path, PathBuf};

use mien_files::shown;

use crate::error::CliError;

/// How old a temporary file must be before a later run takes it for a killed write's.
pub const LEFTOVER_AGE: std::time::Duration = std::time::Duration::from_secs(60);

/// What marks a temporary file's name, between the target's name and a tag.
const TEMPORARY: &str = ".mien-tmp-";

/// The temporary name for `path` in its own folder, ending in `tag` (unique to the
/// writer).
pub fn temporary_with(path: &Path, tag: &str) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    path.with_file_name(format!(".{name}{TEMPORARY}{tag}"))
}

/// The temporary name for `path` of this process.
fn temporary(path: &Path) -> PathBuf {
    temporary_with(path, &std::process::id().to_string())
}

/// Whether `name` is one of these temporary files' names.
pub fn is_temporary(name: &str) -> bool {
    name.starts_with('.') && name.contains(TEMPORARY)
}

/// Whether the file name `name` is a temporary file of a write of the file `file`.
pub fn is_temporary_of(name: &str, file: &str) -> bool {
    name.strip_prefix('.')
        .and_then(|rest| rest.strip_prefix(file))
        .is_some_and(|rest| rest.starts_with(TEMPORARY))
}

/// Removes the temporary files in `dir` that are at least `min_age` old: what writes
/// killed half way left (a write takes milliseconds, so a younger one may be another
/// process's, still being written).
pub fn remove_temporaries(dir: &Path, min_age: std::time::Duration) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.filter_map(Result::ok) {
        let old = min_age.is_zero()
            || entry
                .metadata()
                .and_then(|m| m.modified())
                .ok()
                .and_then(|t| t.elapsed().ok())
                .is_some_and(|age| age >= min_age);
        if old && is_temporary(&entry.file_name().to_string_lossy()) {
            let _ = std::fs::remove_file(entry.path());
        }
    }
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
    fn a_temporary_is_told_apart_by_the_file_it_writes() {
        let name = temporary_with(Path::new("dir/.mien-output"), "42");
        let name = name.file_name().unwrap().to_string_lossy();
        assert!(is_temporary_of(&name, ".mien-output"));
        assert!(!is_temporary_of(&name, ".mien-item.json"));
        assert!(!is_temporary_of(".mien-output", ".mien-output"));
        assert!(!is_temporary_of("notes.txt", ".mien-output"));
    }

    #[test]
    fn temporaries_are_told_by_name_and_cleared_when_old_enough() {
        let dir = std::env::temp_dir().join(format!("mien-atomic-tmp-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let temp = temporary_with(&dir.join("manifest.csv"), "x1");
        assert_eq!(temp.file_name().unwrap(), ".manifest.csv.mien-tmp-x1");
        assert!(is_temporary(".manifest.csv.mien-tmp-x1"));
        assert!(!is_temporary("manifest.csv") && !is_temporary(".mien-output"));
        std::fs::write(&temp, "half").unwrap();
        std::fs::write(dir.join("kept.csv"), "mine").unwrap();
        remove_temporaries(&dir, LEFTOVER_AGE);
        assert!(temp.exists(), "a young one may still be being written");
        remove_temporaries(&dir, std::time::Duration::ZERO);
        assert!(!temp.exists() && dir.join("kept.csv").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }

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
