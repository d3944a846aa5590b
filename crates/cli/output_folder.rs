//! Output folders: created by mien, marked, and replaced only when mien wrote them.

use std::path::{Path, PathBuf};

use crate::error::CliError;

/// The marker file mien leaves in every folder it writes.
pub const MARKER: &str = ".mien-output";

/// The folder a command writes to by default: `out/<input stem>/`.
pub fn default_for(input: &Path) -> PathBuf {
    let stem = input
        .file_stem()
        .map_or_else(|| "output".into(), |s| s.to_string_lossy().into_owned());
    PathBuf::from("out").join(stem)
}

/// Makes `path` ready to write into.
///
/// A missing or empty folder is created and marked. A folder mien wrote (it holds
/// the marker) is emptied and reused. Any other existing folder is refused unless
/// `force`, and then only the files the command writes are replaced; nothing else
/// in it is touched.
pub fn prepare(path: &Path, force: bool) -> Result<(), CliError> {
    if path.exists() && !path.is_dir() {
        return Err(CliError::input(format!(
            "{} exists and is not a folder",
            path.display()
        )));
    }
    if path.is_dir() {
        let marked = path.join(MARKER).is_file();
        let empty = std::fs::read_dir(path)
            .map_err(|e| CliError::input(format!("cannot read {}: {e}", path.display())))?
            .next()
            .is_none();
        if marked {
            std::fs::remove_dir_all(path).map_err(|e| {
                CliError::internal(format!("cannot replace {}: {e}", path.display()))
            })?;
        } else if !empty && !force {
            return Err(CliError::input(format!(
                "{} exists and mien did not write it (no {MARKER} marker); pass --force to write into it, or choose another --out",
                path.display()
            )));
        }
    }
    std::fs::create_dir_all(path)
        .map_err(|e| CliError::input(format!("cannot create {}: {e}", path.display())))?;
    std::fs::write(
        path.join(MARKER),
        "This folder was written by mien; a later run may replace it.\n",
    )
    .map_err(|e| CliError::input(format!("cannot write into {}: {e}", path.display())))
}

/// Writes one output file of a folder [`prepare`] made ready.
pub fn write(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    std::fs::write(path, bytes)
        .map_err(|e| CliError::internal(format!("cannot write {}: {e}", path.display())))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_only_what_mien_wrote() {
        let dir = std::env::temp_dir().join(format!("mien-output-folder-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        prepare(&dir, false).unwrap();
        std::fs::write(dir.join("old.png"), b"x").unwrap();
        prepare(&dir, false).unwrap();
        assert!(
            !dir.join("old.png").exists(),
            "a folder mien wrote is replaced"
        );
        std::fs::remove_file(dir.join(MARKER)).unwrap();
        std::fs::write(dir.join("mine.txt"), b"keep").unwrap();
        assert!(
            prepare(&dir, false).is_err(),
            "a folder mien did not write is refused"
        );
        prepare(&dir, true).unwrap();
        assert_eq!(
            std::fs::read(dir.join("mine.txt")).unwrap(),
            b"keep",
            "--force touches nothing else"
        );
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(
            default_for(Path::new("timelines/greeting.ron")),
            PathBuf::from("out/greeting")
        );
    }
}
