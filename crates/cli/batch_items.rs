//! Resumable batches: many items (an experiment's trials, `mien lines`' voice lines)
//! written into one output folder, each whole or not at all, by one process or by many
//! sharing the folder (cluster job arrays).
//!
//! The folder holds a marker, `.mien-batch`, with the command and a fingerprint of what
//! the batch is made from (an experiment's resolved design; for lines, whose items each
//! have their own inputs, the format). Each item has a key of what it is made from: the
//! batch's fingerprint, or its own (a line's recording, cues and template). A run:
//!
//! 1. [`Batch::open`]: creates the folder, or resumes one with the same fingerprint; a
//!    folder with another fingerprint is refused unless `force` (then every item is
//!    redone); a non-empty folder mien did not mark is refused unless `force`, and even
//!    then the batch's own top-level files may not already be there.
//! 2. [`Batch::complete`], [`Batch::item`]: an item is complete when its record
//!    (`.mien-item.json`, with its key, every file's size and SHA-256 and the command's
//!    own details of it) matches the files on disk; complete items are skipped.
//! 3. [`Batch::write_item`], [`Batch::write_item_as`]: writes an item's files through an
//!    [`OutputFolder`] on the item's own subfolder (staged, then renamed into place with
//!    its record; a run killed half way leaves a staging folder that the next run
//!    removes, and an item whose files do not match its record, which the next run
//!    redoes). A user's file in an item's folder is never replaced or removed, and
//!    [`Batch::remove_item`] takes away only mien's own files of an item.
//! 4. [`Batch::write_file`]: top-level files (an index of all items), replaced whole.
//!
//! Items written by different processes touch different subfolders, so shards that
//! split the items (see [`crate::shard`]) never collide; top-level files are written
//! whole under a temporary name, so two processes writing the same bytes do no harm.

use std::io::Write;
use std::path::{Path, PathBuf};

use mien_files::{FileAccess, shown};
use sha2::{Digest, Sha256};

use crate::atomic_file;
use crate::error::CliError;
use crate::output_folder::OutputFolder;

/// The marker file of a batch folder.
pub const BATCH_MARKER: &str = ".mien-batch";

/// The record of a complete item, inside its folder.
pub const ITEM_RECORD: &str = ".mien-item.json";

/// The batch marker's format version.
const BATCH_VERSION: u32 = 1;

/// The batch marker: which command writes the folder, from what.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Marker {
    version: u32,
    command: String,
    fingerprint: String,
}

/// One file of a complete item.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ItemFile {
    /// The path inside the item's folder, `/`-separated.
    pub path: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// The SHA-256 of its bytes, in lowercase hex.
    pub sha256: String,
}

/// The record of a complete item.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct ItemRecord {
    version: u32,
    /// The key of what the item is made from.
    fingerprint: String,
    files: Vec<ItemFile>,
    /// What the command records of the item besides its files (a line's length).
    #[serde(default, skip_serializing_if = "serde_json::Value::is_null")]
    details: serde_json::Value,
}

/// A complete item: its files and the command's details of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Item {
    /// Its files, in path order.
    pub files: Vec<ItemFile>,
    /// What the command recorded of it besides (`null` where nothing).
    pub details: serde_json::Value,
}

/// An open batch folder.
pub struct Batch {
    root: PathBuf,
    command: &'static str,
    fingerprint: String,
    access: FileAccess,
    /// Whether this run writes the folder (a dry run only reads it).
    writes: bool,
    /// Whether the run was told to write into folders mien did not write (`--force`):
    /// then an item's folder that is someone else's gets mien's files beside theirs.
    force: bool,
}

/// The SHA-256 of `bytes`, in lowercase hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// `bytes` in lowercase hex.
pub fn hex(bytes: &[u8]) -> String {
    use std::fmt::Write as _;
    let mut out = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        let _ = write!(out, "{b:02x}");
    }
    out
}

impl Batch {
    /// Opens `root` for the batch `fingerprint` of `command`, creating it or resuming it
    /// (see the module's documentation); `top_files` are the top-level files the batch
    /// writes, which a foreign folder opened with `force` must not already hold.
    pub fn open(
        root: &Path,
        command: &'static str,
        fingerprint: &str,
        force: bool,
        access: &FileAccess,
        top_files: &[&str],
    ) -> Result<Batch, CliError> {
        access.check_write(root).map_err(CliError::input)?;
        let marker_path = root.join(BATCH_MARKER);
        let wanted = Marker {
            version: BATCH_VERSION,
            command: command.to_owned(),
            fingerprint: fingerprint.to_owned(),
        };
        match std::fs::symlink_metadata(root) {
            Ok(m) if !(m.is_dir() || m.file_type().is_symlink() && root.is_dir()) => {
                return Err(CliError::input(format!(
                    "{} exists and is not a folder",
                    shown(root)
                )));
            }
            // The listing before the marker: mien writes a batch's marker before
            // anything else in it, so a folder found holding more than a marker being
            // written has its marker by the time it is read (a shard starting beside
            // another, as a Slurm array's do, sees the other's folder mid-creation).
            Ok(_) => match (is_empty(root)?, marker_at(&marker_path)) {
                (_, MarkerFound::Ours(found)) if found == wanted => {}
                (_, MarkerFound::Ours(found)) if found.command == command => {
                    if !force {
                        return Err(CliError::input(format!(
                            "{} holds the results of a different {command} (its design or stimuli changed); \
                             pass --force to redo every item there, or choose another --out",
                            shown(root)
                        )));
                    }
                }
                (_, MarkerFound::Ours(found)) => {
                    return Err(CliError::input(format!(
                        "{} holds the results of `mien {}`; choose another --out",
                        shown(root),
                        found.command
                    )));
                }
                (_, MarkerFound::Foreign) => {
                    return Err(CliError::input(format!(
                        "{} is not a marker mien wrote; remove it to write into this folder",
                        shown(&marker_path)
                    )));
                }
                (empty, MarkerFound::Absent) => {
                    if !empty {
                        if !force {
                            return Err(CliError::input(format!(
                                "{} exists and mien did not write it (it has no {BATCH_MARKER}); pass --force \
                                 to add mien's files to it (nothing else in it is touched), or choose another --out",
                                shown(root)
                            )));
                        }
                        if let Some(taken) = top_files.iter().find(|f| root.join(f).exists()) {
                            return Err(CliError::input(format!(
                                "{} exists and mien did not write it; mien never replaces it: move it away or choose another --out",
                                shown(&root.join(taken))
                            )));
                        }
                    }
                }
            },
            Err(_) => std::fs::create_dir_all(root)
                .map_err(|e| CliError::input(format!("cannot create {}: {e}", shown(root))))?,
        }
        atomic_file::remove_temporaries(root, atomic_file::LEFTOVER_AGE);
        if read_marker(&marker_path).as_ref() != Some(&wanted) {
            let mut text = serde_json::to_string_pretty(&wanted).map_err(CliError::internal)?;
            text.push('\n');
            write_shared(&marker_path, text.as_bytes())?;
        }
        Ok(Batch {
            root: root.to_path_buf(),
            command,
            fingerprint: fingerprint.to_owned(),
            access: access.clone(),
            writes: true,
            force,
        })
    }

    /// The batch at `root` when it exists with this fingerprint, opened to read only
    /// (for a dry run).
    pub fn existing(root: &Path, command: &'static str, fingerprint: &str) -> Option<Batch> {
        let marker = read_marker(&root.join(BATCH_MARKER))?;
        (marker.command == command && marker.fingerprint == fingerprint).then(|| Batch {
            root: root.to_path_buf(),
            command,
            fingerprint: fingerprint.to_owned(),
            access: FileAccess::unrestricted(),
            writes: false,
            force: false,
        })
    }

    /// The files of the item in subfolder `rel` when it is complete for the batch's
    /// fingerprint (see [`Batch::item`]).
    pub fn complete(&self, rel: &str) -> Option<Vec<ItemFile>> {
        self.item(rel, &self.fingerprint).map(|item| item.files)
    }

    /// The item in subfolder `rel` when it is complete for `key`: its record is this
    /// batch's with that key and every file it lists is on disk with the recorded
    /// bytes. A run that writes the folder also clears what a killed write left in a
    /// complete item (a temporary manifest, a commit killed after its files moved into
    /// place): no other process writes an item that is complete.
    pub fn item(&self, rel: &str, key: &str) -> Option<Item> {
        let item = self.recorded(rel, key)?;
        if self.writes {
            let dir = self.root.join(rel);
            atomic_file::remove_temporaries(&dir, std::time::Duration::ZERO);
            if let Err(e) = crate::output_folder::finish_interrupted_commit(&dir) {
                eprintln!("mien: warning: {e}");
            }
        }
        Some(item)
    }

    /// [`Batch::item`] without clearing anything.
    fn recorded(&self, rel: &str, key: &str) -> Option<Item> {
        let dir = self.root.join(rel);
        let bytes = std::fs::read(dir.join(ITEM_RECORD)).ok()?;
        let record: ItemRecord = serde_json::from_slice(&bytes).ok()?;
        if record.version != BATCH_VERSION || record.fingerprint != key {
            return None;
        }
        for file in &record.files {
            let meta = std::fs::symlink_metadata(dir.join(&file.path)).ok()?;
            if !meta.is_file() || meta.len() != file.bytes {
                return None;
            }
            let bytes = std::fs::read(dir.join(&file.path)).ok()?;
            if sha256_hex(&bytes) != file.sha256 {
                return None;
            }
        }
        Some(Item {
            files: record.files,
            details: record.details,
        })
    }

    /// Writes the item in subfolder `rel` for the batch's fingerprint (see
    /// [`Batch::write_item_as`]). Returns the item's files.
    pub fn write_item(
        &self,
        rel: &str,
        fill: impl FnOnce(&mut OutputFolder) -> Result<(), CliError>,
    ) -> Result<Vec<ItemFile>, CliError> {
        let key = self.fingerprint.clone();
        self.write_item_as(rel, &key, serde_json::Value::Null, fill)
            .map(|item| item.files)
    }

    /// Writes the item in subfolder `rel` made from `key`: `fill` writes its files into
    /// the item's output folder (paths relative to it), then the record (with `details`)
    /// is added and everything is put in place. mien's files of an earlier version of
    /// the item that this one lacks are removed; nothing else in the folder is touched.
    pub fn write_item_as(
        &self,
        rel: &str,
        key: &str,
        details: serde_json::Value,
        fill: impl FnOnce(&mut OutputFolder) -> Result<(), CliError>,
    ) -> Result<Item, CliError> {
        let dir = self.root.join(rel);
        let mut out = OutputFolder::open(&dir, self.command, self.force, &self.access)?;
        fill(&mut out)?;
        let mut files = Vec::new();
        for path in out.staged_files() {
            let bytes = std::fs::read(out.staged_path_of(&path)).map_err(|e| {
                CliError::internal(format!("cannot read {}: {e}", shown(&dir.join(&path))))
            })?;
            files.push(ItemFile {
                sha256: sha256_hex(&bytes),
                bytes: bytes.len() as u64,
                path,
            });
        }
        let record = ItemRecord {
            version: BATCH_VERSION,
            fingerprint: key.to_owned(),
            files,
            details,
        };
        let mut text = serde_json::to_string_pretty(&record).map_err(CliError::internal)?;
        text.push('\n');
        out.write(ITEM_RECORD, text.as_bytes())?;
        out.commit()?;
        Ok(Item {
            files: record.files,
            details: record.details,
        })
    }

    /// Removes mien's files of the item in subfolder `rel` (it failed this time, so
    /// they no longer match the batch's index), and the folder when nothing else is
    /// in it; a folder mien did not write, and a user's file in one it did, stay.
    pub fn remove_item(&self, rel: &str) -> Result<(), CliError> {
        let dir = self.root.join(rel);
        if !dir.join(crate::output_folder::MARKER).is_file() {
            return Ok(());
        }
        let Ok(out) = OutputFolder::open(&dir, self.command, false, &self.access) else {
            return Ok(());
        };
        out.commit()?;
        let only_manifest = std::fs::read_dir(&dir).is_ok_and(|entries| {
            entries
                .filter_map(Result::ok)
                .all(|e| e.file_name() == crate::output_folder::MARKER)
        });
        if only_manifest {
            let _ = std::fs::remove_file(dir.join(crate::output_folder::MARKER));
            let _ = std::fs::remove_dir(&dir);
        }
        Ok(())
    }

    /// Replaces the top-level file `rel` whole with `bytes` (see [`write_shared`]).
    pub fn write_file(&self, rel: &str, bytes: &[u8]) -> Result<(), CliError> {
        write_shared(&self.root.join(rel), bytes)
    }

    /// [`Batch::write_file`] with the bytes from `fill`.
    pub fn write_file_with(
        &self,
        rel: &str,
        fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), CliError> {
        let path = self.root.join(rel);
        let mut bytes = Vec::new();
        fill(&mut bytes)
            .map_err(|e| CliError::internal(format!("cannot write {}: {e}", shown(&path))))?;
        write_shared(&path, &bytes)
    }
}

/// Writes `path` whole with `bytes` where several processes, on several machines, may
/// write the same file at once: nothing is written when it already holds these bytes,
/// and the temporary file's name is unique to this host, process and moment (process
/// ids repeat across machines and containers, where mien is often process 1).
pub fn write_shared(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    if std::fs::read(path).is_ok_and(|old| old == bytes) {
        return Ok(());
    }
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .unwrap_or_default();
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let unique = sha256_hex(format!("{host}/{}/{nanos}", std::process::id()).as_bytes());
    let temp = atomic_file::temporary_with(path, &unique[..16]);
    let result = std::fs::write(&temp, bytes).and_then(|()| std::fs::rename(&temp, path));
    result.map_err(|e| {
        let _ = std::fs::remove_file(&temp);
        CliError::internal(format!("cannot write {}: {e}", shown(path)))
    })
}

fn read_marker(path: &Path) -> Option<Marker> {
    match marker_at(path) {
        MarkerFound::Ours(marker) => Some(marker),
        MarkerFound::Absent | MarkerFound::Foreign => None,
    }
}

/// What a batch folder's marker file holds, read once.
enum MarkerFound {
    /// No marker file.
    Absent,
    /// A marker this mien wrote.
    Ours(Marker),
    /// A file of the marker's name that is not one.
    Foreign,
}

fn marker_at(path: &Path) -> MarkerFound {
    let Ok(bytes) = std::fs::read(path) else {
        return if path.exists() {
            MarkerFound::Foreign
        } else {
            MarkerFound::Absent
        };
    };
    match serde_json::from_slice::<Marker>(&bytes) {
        Ok(marker) if marker.version == BATCH_VERSION => MarkerFound::Ours(marker),
        _ => MarkerFound::Foreign,
    }
}

/// Whether `root` holds nothing but another process's marker being written.
fn is_empty(root: &Path) -> Result<bool, CliError> {
    let entries = std::fs::read_dir(root)
        .map_err(|e| CliError::input(format!("cannot read {}: {e}", shown(root))))?;
    Ok(entries
        .filter_map(Result::ok)
        .all(|e| atomic_file::is_temporary_of(&e.file_name().to_string_lossy(), BATCH_MARKER)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("mien-batch-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    fn open(dir: &Path, fingerprint: &str, force: bool) -> Result<Batch, CliError> {
        Batch::open(
            dir,
            "experiment",
            fingerprint,
            force,
            &FileAccess::unrestricted(),
            &["index.csv"],
        )
    }

    #[test]
    fn items_are_complete_only_as_recorded() {
        let dir = scratch("items");
        let batch = open(&dir, "a", false).unwrap();
        assert!(batch.complete("items/one").is_none());
        let files = batch
            .write_item("items/one", |out| out.write("log.csv", b"1,2\n"))
            .unwrap();
        assert_eq!(files.len(), 1);
        assert_eq!(files[0].sha256, sha256_hex(b"1,2\n"));
        assert_eq!(files[0].bytes, 4);
        // The FIPS 180-2 test vector.
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(batch.complete("items/one"), Some(files.clone()));
        // What a write killed in a complete item left is cleared by a run that writes,
        // and only by one.
        let left = dir.join("items/one/..mien-output.mien-tmp-4242");
        std::fs::write(&left, "half a manifest").unwrap();
        let dry = Batch::existing(&dir, "experiment", "a").unwrap();
        assert_eq!(dry.complete("items/one"), Some(files.clone()));
        assert!(left.exists());
        assert_eq!(batch.complete("items/one"), Some(files));
        assert!(!left.exists());
        // An edited file makes the item incomplete; the edit is the user's and stays.
        std::fs::write(dir.join("items/one/log.csv"), "edited").unwrap();
        assert!(batch.complete("items/one").is_none());
        assert!(
            batch
                .write_item("items/one", |out| out.write("log.csv", b"x"))
                .is_err()
        );
        assert_eq!(
            std::fs::read_to_string(dir.join("items/one/log.csv")).unwrap(),
            "edited"
        );
        // A failed item leaves nothing.
        let failed = batch.write_item("items/two", |_| Err(CliError::internal("disk full")));
        assert!(failed.is_err() && !dir.join("items/two").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_run_killed_while_an_item_moved_into_place_is_finished_by_the_next() {
        let dir = scratch("killed-commit");
        let batch = open(&dir, "a", false).unwrap();
        let files = batch
            .write_item("items/one", |out| out.write("log.csv", b"1,2\n"))
            .unwrap();
        let item = dir.join("items/one");
        let manifest = std::fs::read(item.join(crate::output_folder::MARKER)).unwrap();
        // Killed after the files moved, before the manifest was final: it still names
        // the (empty) staging folder.
        let mut during: serde_json::Value = serde_json::from_slice(&manifest).unwrap();
        during["staging"] = serde_json::Value::from(".mien-staging-4242");
        std::fs::write(
            item.join(crate::output_folder::MARKER),
            serde_json::to_string_pretty(&during).unwrap() + "\n",
        )
        .unwrap();
        std::fs::create_dir(item.join(".mien-staging-4242")).unwrap();
        let dry = Batch::existing(&dir, "experiment", "a").unwrap();
        assert_eq!(dry.complete("items/one"), Some(files.clone()));
        assert!(
            item.join(".mien-staging-4242").exists(),
            "a dry look changes nothing"
        );
        assert_eq!(batch.complete("items/one"), Some(files));
        assert!(!item.join(".mien-staging-4242").exists());
        assert_eq!(
            std::fs::read(item.join(crate::output_folder::MARKER)).unwrap(),
            manifest,
            "the manifest as the commit would have left it"
        );
        // Killed while the item's folder was being created: only its manifest's
        // temporary file is there, and the item is written as into an empty folder.
        let two = dir.join("items/two");
        std::fs::create_dir_all(&two).unwrap();
        std::fs::write(two.join("..mien-output.mien-tmp-4242"), "half").unwrap();
        assert!(batch.complete("items/two").is_none());
        batch
            .write_item("items/two", |out| out.write("log.csv", b"3\n"))
            .unwrap();
        let mut names: Vec<String> = std::fs::read_dir(&two)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, [".mien-item.json", ".mien-output", "log.csv"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn items_keyed_by_their_own_inputs_keep_the_users_files() {
        let dir = scratch("keyed");
        let batch = open(&dir, "a", false).unwrap();
        let details = serde_json::json!({ "frames": 91 });
        let item = batch
            .write_item_as("line", "k1", details.clone(), |out| {
                out.write("weights.csv", b"1")?;
                out.write("channels.csv", b"2")
            })
            .unwrap();
        assert_eq!(item.details, details);
        assert_eq!(batch.item("line", "k1"), Some(item));
        assert!(batch.item("line", "k2").is_none());
        assert!(batch.complete("line").is_none(), "not the batch's key");
        // Made again from other inputs with fewer files: mien's dropped file goes, the
        // user's note stays.
        std::fs::write(dir.join("line/notes.txt"), "mine").unwrap();
        batch
            .write_item_as("line", "k2", serde_json::Value::Null, |out| {
                out.write("weights.csv", b"3")
            })
            .unwrap();
        assert!(batch.item("line", "k2").is_some());
        assert!(!dir.join("line/channels.csv").exists());
        // Removed (it failed): only mien's files go, and the folder stays for the note.
        batch.remove_item("line").unwrap();
        assert!(batch.item("line", "k2").is_none());
        assert!(!dir.join("line/weights.csv").exists());
        assert_eq!(
            std::fs::read_to_string(dir.join("line/notes.txt")).unwrap(),
            "mine"
        );
        // A folder of mien's files alone goes whole; one mien did not write stays.
        batch
            .write_item_as("solo", "k", serde_json::Value::Null, |out| {
                out.write("f", b"1")
            })
            .unwrap();
        batch.remove_item("solo").unwrap();
        assert!(!dir.join("solo").exists());
        std::fs::create_dir(dir.join("theirs")).unwrap();
        std::fs::write(dir.join("theirs/f"), "x").unwrap();
        batch.remove_item("theirs").unwrap();
        assert_eq!(std::fs::read_to_string(dir.join("theirs/f")).unwrap(), "x");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn another_fingerprint_needs_force_and_redoes_every_item() {
        let dir = scratch("fingerprint");
        let batch = open(&dir, "a", false).unwrap();
        batch.write_item("i", |out| out.write("f", b"1")).unwrap();
        assert!(open(&dir, "b", false).is_err());
        let again = open(&dir, "b", true).unwrap();
        assert!(again.complete("i").is_none());
        again.write_item("i", |out| out.write("f", b"2")).unwrap();
        assert!(again.complete("i").is_some());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_foreign_folder_needs_force_and_keeps_its_files() {
        let dir = scratch("foreign");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("notes.txt"), "mine").unwrap();
        assert!(open(&dir, "a", false).is_err());
        std::fs::write(dir.join("index.csv"), "mine").unwrap();
        assert!(
            open(&dir, "a", true).is_err(),
            "a top-level file of the user's"
        );
        std::fs::remove_file(dir.join("index.csv")).unwrap();
        // An item's folder that is someone else's: refused without --force, and with it
        // mien's files go in beside theirs.
        std::fs::create_dir_all(dir.join("items/one")).unwrap();
        std::fs::write(dir.join("items/one/theirs.txt"), "theirs").unwrap();
        let batch = open(&dir, "a", true).unwrap();
        batch.write_file("index.csv", b"all").unwrap();
        batch
            .write_item("items/one", |out| out.write("log.csv", b"1"))
            .unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.join("items/one/theirs.txt")).unwrap(),
            "theirs"
        );
        let careful = Batch::open(
            &dir,
            "experiment",
            "a",
            false,
            &FileAccess::unrestricted(),
            &["index.csv"],
        )
        .unwrap();
        std::fs::create_dir_all(dir.join("items/two")).unwrap();
        std::fs::write(dir.join("items/two/theirs.txt"), "theirs").unwrap();
        assert!(
            careful
                .write_item("items/two", |out| out.write("log.csv", b"2"))
                .is_err()
        );
        assert_eq!(
            std::fs::read_to_string(dir.join("notes.txt")).unwrap(),
            "mine"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
