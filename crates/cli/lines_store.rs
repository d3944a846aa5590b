//! The output folder of `mien lines`: one folder per line, each written whole or not at
//! all, so that a run killed half way leaves only complete lines and a rerun skips them.
//!
//! A line's files are written into a staging folder inside the output folder with a
//! record (`.mien-line`: the key of its inputs and the SHA-256 of each file), then
//! renamed into place as `DIR/<id>/`. A line whose folder holds a record with the same
//! key and files with those hashes is complete. The output folder itself carries a
//! marker (`.mien-lines`); mien writes into a folder that is new, empty, or marked,
//! or, with `--force`, into any folder, where it still never replaces a folder of a
//! line that has no record (someone else's).

use std::path::{Path, PathBuf};

use mien_files::{FileAccess, shown};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::atomic_file;
use crate::error::CliError;
use crate::lines_render::{Rendered, hex};

/// The marker of a folder `mien lines` writes.
pub const MARKER: &str = ".mien-lines";
/// The record in each line's folder.
pub const RECORD: &str = ".mien-line";
/// The version of the marker's and the record's format.
const FORMAT_VERSION: u32 = 1;
/// The prefix of a run's staging folder.
const STAGING_PREFIX: &str = ".mien-staging-lines-";

/// The marker's content.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Marker {
    version: u32,
    written_by: String,
}

/// One file of a line, and its hash.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FileHash {
    /// The file's name in the line's folder.
    pub name: String,
    /// The SHA-256 of its bytes, in lowercase hex.
    pub sha256: String,
}

/// What a complete line's folder holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    version: u32,
    /// The key of the inputs it was made from.
    pub key: String,
    /// The line's length (seconds).
    pub duration_s: f64,
    /// Its number of frames.
    pub frames: usize,
    /// Its files, in format order.
    pub files: Vec<FileHash>,
}

/// The output folder of one run.
pub struct LineStore {
    root: PathBuf,
    staging: PathBuf,
}

impl LineStore {
    /// Opens `root` for writing lines, checking that mien may write there.
    pub fn open(root: &Path, force: bool, access: &FileAccess) -> Result<LineStore, CliError> {
        access.check_write(root).map_err(CliError::input)?;
        let marker = root.join(MARKER);
        match std::fs::symlink_metadata(root) {
            Ok(m) if m.is_dir() || (m.file_type().is_symlink() && root.is_dir()) => {
                let marked = std::fs::read(&marker)
                    .ok()
                    .and_then(|b| serde_json::from_slice::<Marker>(&b).ok())
                    .is_some_and(|m| m.version == FORMAT_VERSION);
                let empty = std::fs::read_dir(root)
                    .map_err(|e| CliError::input(format!("cannot read {}: {e}", shown(root))))?
                    .next()
                    .is_none();
                if !marked && marker.exists() {
                    return Err(CliError::input(format!(
                        "{} is not a marker mien wrote, and mien does not replace it; remove it to write lines into this folder",
                        shown(&marker)
                    )));
                }
                if !marked && !empty && !force {
                    return Err(CliError::input(format!(
                        "{} exists and mien did not write it (it has no {MARKER} marker); pass --force to add the lines to it (nothing else in it is touched), or choose another --out",
                        shown(root)
                    )));
                }
            }
            Ok(_) => {
                return Err(CliError::input(format!(
                    "{} exists and is not a folder",
                    shown(root)
                )));
            }
            Err(_) => std::fs::create_dir_all(root)
                .map_err(|e| CliError::input(format!("cannot create {}: {e}", shown(root))))?,
        }
        if !marker.exists() {
            let text = serde_json::to_string_pretty(&Marker {
                version: FORMAT_VERSION,
                written_by: format!("mien {} lines", env!("CARGO_PKG_VERSION")),
            })
            .map_err(CliError::internal)?;
            atomic_file::replace(&marker, format!("{text}\n").as_bytes())?;
        }
        let staging = root.join(format!("{STAGING_PREFIX}{}", std::process::id()));
        // One left by a killed run of this process id is this process's to clear.
        let _ = std::fs::remove_dir_all(&staging);
        std::fs::create_dir(&staging)
            .map_err(|e| CliError::internal(format!("cannot write into {}: {e}", shown(root))))?;
        Ok(LineStore {
            root: root.to_path_buf(),
            staging,
        })
    }

    /// The folder's path.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The record of line `id`'s folder, where it has one mien wrote.
    fn record(&self, id: &str) -> Option<Record> {
        let bytes = std::fs::read(self.root.join(id).join(RECORD)).ok()?;
        serde_json::from_slice::<Record>(&bytes)
            .ok()
            .filter(|r| r.version == FORMAT_VERSION)
    }

    /// The record of line `id` when its folder is complete for `key`: the same key, and
    /// every file there with its recorded hash.
    pub fn completed(&self, id: &str, key: &str) -> Option<Record> {
        let record = self.record(id).filter(|r| r.key == key)?;
        let folder = self.root.join(id);
        record
            .files
            .iter()
            .all(|f| {
                std::fs::read(folder.join(&f.name))
                    .is_ok_and(|bytes| hex(&Sha256::digest(&bytes)) == f.sha256)
            })
            .then_some(record)
    }

    /// Whether `DIR/<id>` is a folder mien wrote (or nothing is there).
    fn ours_or_free(&self, id: &str) -> bool {
        let target = self.root.join(id);
        std::fs::symlink_metadata(&target).is_err()
            || (target.is_dir() && !target.is_symlink() && self.record(id).is_some())
    }

    /// Writes line `id` made from inputs of `key`: staged whole, then renamed into place
    /// over its earlier folder, if mien wrote that one.
    pub fn write(&self, id: &str, key: &str, rendered: &Rendered) -> Result<Record, String> {
        let target = self.root.join(id);
        if !self.ours_or_free(id) {
            return Err(format!(
                "{} exists and mien did not write it (it has no {RECORD} record); mien never replaces it: move it away or choose another --out",
                shown(&target)
            ));
        }
        let staged = self.staging.join(id);
        let _ = std::fs::remove_dir_all(&staged);
        let result = (|| {
            std::fs::create_dir(&staged)
                .map_err(|e| format!("cannot write {}: {e}", shown(&staged)))?;
            let mut files = Vec::new();
            for (name, bytes) in &rendered.files {
                let path = staged.join(name);
                std::fs::write(&path, bytes)
                    .map_err(|e| format!("cannot write {}: {e}", shown(&target.join(name))))?;
                files.push(FileHash {
                    name: (*name).to_owned(),
                    sha256: hex(&Sha256::digest(bytes)),
                });
            }
            let record = Record {
                version: FORMAT_VERSION,
                key: key.to_owned(),
                duration_s: rendered.duration_s,
                frames: rendered.frames,
                files,
            };
            let text = serde_json::to_string_pretty(&record).map_err(|e| e.to_string())?;
            std::fs::write(staged.join(RECORD), format!("{text}\n"))
                .map_err(|e| format!("cannot write {}: {e}", shown(&target.join(RECORD))))?;
            self.replace(id, &staged)?;
            Ok(record)
        })();
        if result.is_err() {
            let _ = std::fs::remove_dir_all(&staged);
        }
        result
    }

    /// Puts the staged folder in place of line `id`'s earlier one (mien's own).
    fn replace(&self, id: &str, staged: &Path) -> Result<(), String> {
        let target = self.root.join(id);
        let old = self.staging.join(format!("{id}.old"));
        if target.exists() {
            let _ = std::fs::remove_dir_all(&old);
            std::fs::rename(&target, &old)
                .map_err(|e| format!("cannot replace {}: {e}", shown(&target)))?;
        }
        std::fs::rename(staged, &target)
            .map_err(|e| format!("cannot write {}: {e}", shown(&target)))?;
        let _ = std::fs::remove_dir_all(&old);
        Ok(())
    }

    /// Removes line `id`'s folder when mien wrote it (the line failed this time, so its
    /// old files no longer match the summary).
    pub fn remove(&self, id: &str) {
        if self.record(id).is_some() {
            let old = self.staging.join(format!("{id}.old"));
            if std::fs::rename(self.root.join(id), &old).is_ok() {
                let _ = std::fs::remove_dir_all(&old);
            }
        }
    }

    /// Removes the run's staging folder.
    pub fn close(self) {
        let _ = std::fs::remove_dir_all(&self.staging);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("mien-lines-store-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    fn rendered(text: &str) -> Rendered {
        Rendered {
            duration_s: 1.5,
            frames: 91,
            files: vec![("weights.csv", text.as_bytes().to_vec())],
            warnings: Vec::new(),
        }
    }

    #[test]
    fn lines_land_whole_and_are_found_complete() {
        let dir = scratch("whole");
        let access = FileAccess::unrestricted();
        let store = LineStore::open(&dir, false, &access).unwrap();
        assert!(store.completed("a", "k1").is_none());
        store.write("a", "k1", &rendered("one")).unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join("a/weights.csv")).unwrap(),
            "one"
        );
        assert_eq!(store.completed("a", "k1").unwrap().frames, 91);
        assert!(store.completed("a", "k2").is_none());
        // A file changed since is not complete.
        std::fs::write(dir.join("a/weights.csv"), "edited").unwrap();
        assert!(store.completed("a", "k1").is_none());
        store.write("a", "k2", &rendered("two")).unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join("a/weights.csv")).unwrap(),
            "two"
        );
        // Someone else's folder is never replaced.
        std::fs::create_dir(dir.join("b")).unwrap();
        let e = store.write("b", "k", &rendered("x")).unwrap_err();
        assert!(e.contains("mien did not write it"), "{e}");
        store.remove("b");
        assert!(dir.join("b").exists());
        store.remove("a");
        assert!(!dir.join("a").exists());
        store.close();
        let left: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(left.len(), 2, "{left:?}"); // the marker and b
        // Reopened: marked, so no --force is needed.
        LineStore::open(&dir, false, &access).unwrap().close();
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_folder_mien_did_not_write_needs_force() {
        let dir = scratch("foreign");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("notes.txt"), "mine").unwrap();
        let access = FileAccess::unrestricted();
        let e = LineStore::open(&dir, false, &access)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("pass --force"), "{e}");
        LineStore::open(&dir, true, &access).unwrap().close();
        assert_eq!(
            std::fs::read_to_string(dir.join("notes.txt")).unwrap(),
            "mine"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
