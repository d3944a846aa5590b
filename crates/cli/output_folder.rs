//! Output folders: mien touches only the files it wrote, and a run either lands whole
//! or leaves the folder as it was.
//!
//! Every folder mien writes holds a manifest, `.mien-output`, that lists each file mien
//! wrote there (with the command that wrote it, its size and a hash of its bytes) and
//! each subfolder it created. A run:
//!
//! 1. refuses an existing, non-empty folder without a valid manifest unless `--force`,
//!    and even then never replaces a file the manifest does not list as mien's own
//!    with the same bytes (a file the user edited is theirs again);
//! 2. writes every output into a staging folder inside the output folder;
//! 3. on success, records old and new files in the manifest, renames each staged file
//!    into place (a rename: a reader sees the old file or the new one, never half of
//!    one), deletes the files its own command wrote last time and did not write again
//!    (stale frames), and writes the final manifest;
//! 4. on failure (a full disk, say) removes its staging folder, so the folder is as it
//!    was, without any of the run's outputs.
//!
//! Files written by another command (a render's frames when baking) are left alone.

use std::collections::{BTreeMap, BTreeSet};
use std::io::Write;
use std::path::{Component, Path, PathBuf};

use mien_files::{FileAccess, shown};

use crate::atomic_file;
use crate::error::CliError;

/// The manifest file mien leaves in every folder it writes.
pub const MARKER: &str = ".mien-output";

/// The plain-text marker of mien before manifests: no list of files, so a folder that
/// holds it counts as foreign (it needs `--force`), but the marker itself may be replaced.
const OLD_MARKER_TEXT: &str = "This folder was written by mien; a later run may replace it.\n";

/// The version of the manifest format.
const MANIFEST_VERSION: u32 = 1;

/// The folder a command writes to by default: `out/<input stem>/`.
pub fn default_for(input: &Path) -> PathBuf {
    let stem = input
        .file_stem()
        .map_or_else(|| "output".into(), |s| s.to_string_lossy().into_owned());
    PathBuf::from("out").join(stem)
}

/// One file mien wrote.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    /// The path relative to the folder, `/`-separated.
    path: String,
    /// The command that wrote it (`render`, `bake`).
    command: String,
    /// Its size in bytes.
    bytes: u64,
    /// The FNV-1a 64-bit hash of its bytes, in hex.
    fnv1a64: String,
}

impl Entry {
    /// Whether this entry describes a file of `on_disk`'s length and hash.
    fn describes(&self, on_disk: &(u64, String)) -> bool {
        self.bytes == on_disk.0 && self.fnv1a64 == on_disk.1
    }
}

/// The manifest: what mien wrote into a folder.
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Manifest {
    version: u32,
    /// The mien that last wrote it.
    written_by: String,
    /// The files, in path order; during a run's commit a path may appear twice (old and new).
    files: Vec<Entry>,
    /// The subfolders mien created, relative.
    folders: BTreeSet<String>,
    /// The staging folder of a run that was in progress, if one was.
    #[serde(default)]
    staging: Option<String>,
}

impl Manifest {
    /// Reads the manifest of `root`; `None` when there is none or it is not a valid one.
    fn read(root: &Path) -> Option<Manifest> {
        let path = root.join(MARKER);
        let bytes = FileAccess::unrestricted()
            .read(&path, 64 * 1024 * 1024, "the manifest")
            .ok()?;
        let manifest: Manifest = serde_json::from_slice(&bytes).ok()?;
        let paths_ok = manifest.files.iter().all(|e| is_plain_relative(&e.path))
            && manifest.folders.iter().all(|f| is_plain_relative(f))
            && manifest
                .staging
                .as_deref()
                .is_none_or(|s| s.starts_with(STAGING_PREFIX) && !s.contains('/'));
        (manifest.version == MANIFEST_VERSION && paths_ok).then_some(manifest)
    }

    /// Whether the file at `rel` in `root` is one mien wrote, byte for byte.
    fn owns(&self, root: &Path, rel: &str) -> bool {
        let mut candidates = self.files.iter().filter(|e| e.path == rel).peekable();
        if candidates.peek().is_none() {
            return false;
        }
        let Some(on_disk) = on_disk(root, rel) else {
            return false;
        };
        candidates.any(|e| e.describes(&on_disk))
    }

    fn write(&self, root: &Path) -> Result<(), CliError> {
        let mut text = serde_json::to_string_pretty(self).map_err(CliError::internal)?;
        text.push('\n');
        atomic_file::replace(&root.join(MARKER), text.as_bytes())
    }
}

/// Finishes in `root` a commit that a run killed while its files moved into place left
/// half done, once they are all in place (a batch item whose record checks out): the
/// staging folder the manifest names goes, and the manifest keeps one entry per file,
/// the one its bytes on disk match, as the commit would have left it.
pub fn finish_interrupted_commit(root: &Path) -> Result<(), CliError> {
    let Some(mut manifest) = Manifest::read(root) else {
        return Ok(());
    };
    let Some(staging) = manifest.staging.take() else {
        return Ok(());
    };
    let _ = std::fs::remove_dir_all(root.join(staging));
    let mut files: Vec<Entry> = Vec::new();
    for entry in &manifest.files {
        match files.iter().position(|kept| kept.path == entry.path) {
            None => files.push(entry.clone()),
            Some(i) => {
                let disk = on_disk(root, &entry.path);
                let describes = |e: &Entry| disk.as_ref().is_some_and(|d| e.describes(d));
                if !describes(&files[i]) && describes(entry) {
                    files[i] = entry.clone();
                }
            }
        }
    }
    manifest.files = files;
    manifest.folders.retain(|f| root.join(f).is_dir());
    manifest.write(root)
}

/// The length and FNV-1a hash of the regular file at `rel` in `root`; `None` when there
/// is none.
fn on_disk(root: &Path, rel: &str) -> Option<(u64, String)> {
    let meta = std::fs::symlink_metadata(root.join(rel)).ok()?;
    if !meta.is_file() {
        return None;
    }
    let bytes = std::fs::read(root.join(rel)).ok()?;
    Some((bytes.len() as u64, fnv1a64_hex(&bytes)))
}

/// A path of plain names below a folder: no root, no `..`, no `.`, not the manifest.
fn is_plain_relative(rel: &str) -> bool {
    !rel.is_empty()
        && rel != MARKER
        && !rel.contains('\\')
        && Path::new(rel)
            .components()
            .all(|c| matches!(c, Component::Normal(_)))
}

/// The prefix of a run's staging folder inside the output folder.
const STAGING_PREFIX: &str = ".mien-staging-";

/// An output folder being written by one run of one command.
pub struct OutputFolder {
    root: PathBuf,
    command: &'static str,
    manifest: Manifest,
    /// The folder did not exist before this run (so a failed run removes it).
    created_root: bool,
    /// The manifest's bytes before this run, put back when the run fails.
    previous_manifest: Option<Vec<u8>>,
    staging: PathBuf,
    /// The staged files: relative path → (size, hash).
    staged: BTreeMap<String, (u64, String)>,
    committed: bool,
}

impl OutputFolder {
    /// Opens `path` for a run of `command`, checking that mien may write there.
    pub fn open(
        path: &Path,
        command: &'static str,
        force: bool,
        access: &FileAccess,
    ) -> Result<OutputFolder, CliError> {
        access.check_write(path).map_err(CliError::input)?;
        let meta = std::fs::symlink_metadata(path);
        let created_root = match &meta {
            Ok(m) if m.is_dir() => false,
            Ok(m) if m.file_type().is_symlink() && path.is_dir() => false,
            Ok(_) => {
                return Err(CliError::input(format!(
                    "{} exists and is not a folder",
                    shown(path)
                )));
            }
            Err(_) => true,
        };
        let manifest = if created_root {
            None
        } else {
            Manifest::read(path)
        };
        if manifest.is_some() {
            // A folder mien wrote: what a killed run's whole-file writes left there.
            atomic_file::remove_temporaries(path, atomic_file::LEFTOVER_AGE);
        }
        if !created_root && manifest.is_none() && !force {
            // A folder whose manifest was being created when mien was killed holds only
            // that manifest's temporary file: it is as empty as it was.
            let entries: Vec<_> = std::fs::read_dir(path)
                .map_err(|e| CliError::input(format!("cannot read {}: {e}", shown(path))))?
                .filter_map(Result::ok)
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect();
            let empty = entries
                .iter()
                .all(|name| atomic_file::is_temporary_of(name, MARKER));
            if empty {
                for name in &entries {
                    let _ = std::fs::remove_file(path.join(name));
                }
            } else {
                let why = if path.join(MARKER).exists() {
                    format!("its {MARKER} is not a manifest this mien wrote")
                } else {
                    format!("it has no {MARKER} manifest")
                };
                return Err(CliError::input(format!(
                    "{} exists and mien did not write it ({why}); pass --force to add mien's files to it (nothing else in it is touched), or choose another --out",
                    shown(path)
                )));
            }
        }
        if !created_root && manifest.is_none() && path.join(MARKER).exists() {
            // mien replaces only a marker it wrote: an earlier version's plain-text one.
            let old = std::fs::read(path.join(MARKER)).unwrap_or_default();
            if old != OLD_MARKER_TEXT.as_bytes() {
                return Err(CliError::input(format!(
                    "{} is not a manifest mien wrote, and mien does not replace it; remove it to write into this folder",
                    shown(&path.join(MARKER))
                )));
            }
        }
        std::fs::create_dir_all(path)
            .map_err(|e| CliError::input(format!("cannot create {}: {e}", shown(path))))?;
        let mut manifest = manifest.unwrap_or_else(|| Manifest {
            version: MANIFEST_VERSION,
            ..Manifest::default()
        });
        // A run that was killed left its staging folder, named in the manifest.
        if let Some(old) = manifest.staging.take() {
            let _ = std::fs::remove_dir_all(path.join(old));
        }
        let staging_name = format!("{STAGING_PREFIX}{}", std::process::id());
        let staging = path.join(&staging_name);
        let previous_manifest = std::fs::read(path.join(MARKER)).ok();
        let folder = OutputFolder {
            root: path.to_path_buf(),
            command,
            manifest,
            created_root,
            previous_manifest,
            staging,
            staged: BTreeMap::new(),
            committed: false,
        };
        // The manifest names the staging folder before it exists, so that the next run
        // removes what a run killed now would leave.
        let mut marked = folder.manifest.clone();
        marked.staging = Some(staging_name);
        marked.written_by = written_by();
        marked.write(path)?;
        if folder.staging.exists() {
            return Err(CliError::internal(format!(
                "{} exists; another mien may be writing this folder",
                shown(&folder.staging)
            )));
        }
        std::fs::create_dir(&folder.staging)
            .map_err(|e| CliError::internal(format!("cannot write into {}: {e}", shown(path))))?;
        Ok(folder)
    }

    /// The folder's path.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// Checks that mien may put a file at `rel`: nothing is there, or mien's own file is.
    pub fn claim(&self, rel: &str) -> Result<(), CliError> {
        let target = self.root.join(rel);
        if std::fs::symlink_metadata(&target).is_ok() && !self.manifest.owns(&self.root, rel) {
            return Err(CliError::input(format!(
                "{} exists and mien did not write it (or it changed since); mien never replaces it: move it away or choose another --out",
                shown(&target)
            )));
        }
        Ok(())
    }

    /// Writes the output `rel` (a `/`-separated relative path) with `bytes`.
    pub fn write(&mut self, rel: &str, bytes: &[u8]) -> Result<(), CliError> {
        self.write_with(rel, |w| w.write_all(bytes))
    }

    /// Writes the output `rel` by streaming into `fill`.
    pub fn write_with(
        &mut self,
        rel: &str,
        fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), CliError> {
        self.claim(rel)?;
        let staged = self.staged_path(rel)?;
        let file = std::fs::File::create(&staged)
            .map_err(|e| CliError::internal(format!("cannot write {}: {e}", shown(&staged))))?;
        let mut writer = HashingWriter::new(std::io::BufWriter::new(file));
        fill(&mut writer)
            .and_then(|()| writer.flush())
            .map_err(|e| CliError::internal(format!("cannot write {}: {e}", self.shown(rel))))?;
        let (bytes, hash) = writer.finish();
        self.staged.insert(rel.to_owned(), (bytes, hash));
        Ok(())
    }

    /// A staging path for `rel` that an outside program (ffmpeg) writes; call
    /// [`OutputFolder::adopt`] when it has.
    pub fn external(&mut self, rel: &str) -> Result<PathBuf, CliError> {
        self.claim(rel)?;
        self.staged_path(rel)
    }

    /// Takes the file an outside program wrote at [`OutputFolder::external`]'s path.
    pub fn adopt(&mut self, rel: &str) -> Result<(), CliError> {
        let staged = self.staging.join(rel);
        let bytes = std::fs::read(&staged)
            .map_err(|e| CliError::internal(format!("cannot read {}: {e}", shown(&staged))))?;
        self.staged
            .insert(rel.to_owned(), (bytes.len() as u64, fnv1a64_hex(&bytes)));
        Ok(())
    }

    /// The outputs written so far in this run, in path order.
    pub fn staged_files(&self) -> Vec<String> {
        self.staged.keys().cloned().collect()
    }

    /// Where the output `rel` of this run lies until the commit (for outside programs
    /// that read what the run wrote; `rel` may be a pattern such as `frames/%06d.png`).
    pub fn staged_path_of(&self, rel: &str) -> PathBuf {
        self.staging.join(rel)
    }

    fn staged_path(&self, rel: &str) -> Result<PathBuf, CliError> {
        debug_assert!(is_plain_relative(rel), "output paths are plain: {rel}");
        let staged = self.staging.join(rel);
        if let Some(parent) = staged.parent() {
            std::fs::create_dir_all(parent)
                .map_err(|e| CliError::internal(format!("cannot create {}: {e}", shown(parent))))?;
        }
        Ok(staged)
    }

    fn shown(&self, rel: &str) -> String {
        shown(&self.root.join(rel))
    }

    /// Puts every staged file in place, drops this command's stale files, and writes
    /// the manifest.
    pub fn commit(mut self) -> Result<(), CliError> {
        for rel in self.staged.keys() {
            self.claim(rel)?;
        }
        let new_entries: Vec<Entry> = self
            .staged
            .iter()
            .map(|(rel, (bytes, hash))| Entry {
                path: rel.clone(),
                command: self.command.to_owned(),
                bytes: *bytes,
                fnv1a64: hash.clone(),
            })
            .collect();
        let mut folders = self.manifest.folders.clone();
        for rel in self.staged.keys() {
            let mut parent = Path::new(rel).parent();
            while let Some(p) = parent.filter(|p| !p.as_os_str().is_empty()) {
                if !self.root.join(p).is_dir() {
                    folders.insert(p.to_string_lossy().replace('\\', "/"));
                }
                parent = p.parent();
            }
        }
        // While files move, the manifest lists both the old and the new bytes of each,
        // so a run killed half way still knows every file in the folder that is mien's.
        let mut during = self.manifest.clone();
        during.files.extend(new_entries.iter().cloned());
        during.files.sort_by(|a, b| a.path.cmp(&b.path));
        during.folders = folders.clone();
        during.staging = self
            .staging
            .file_name()
            .map(|n| n.to_string_lossy().into_owned());
        during.written_by = written_by();
        during.write(&self.root)?;
        for rel in self.staged.keys() {
            let from = self.staging.join(rel);
            let to = self.root.join(rel);
            if let Some(parent) = to.parent() {
                std::fs::create_dir_all(parent).map_err(|e| {
                    CliError::internal(format!("cannot create {}: {e}", shown(parent)))
                })?;
            }
            std::fs::rename(&from, &to).map_err(|e| {
                CliError::internal(format!("cannot move {} into place: {e}", shown(&to)))
            })?;
        }
        // This command's files from its last run that it did not write again.
        let mut kept: Vec<Entry> = Vec::new();
        for entry in &self.manifest.files {
            if self.staged.contains_key(&entry.path) {
                continue;
            }
            if entry.command == self.command {
                if self.manifest.owns(&self.root, &entry.path) {
                    let _ = std::fs::remove_file(self.root.join(&entry.path));
                }
                continue;
            }
            if !kept.iter().any(|k| k.path == entry.path) {
                kept.push(entry.clone());
            }
        }
        kept.extend(new_entries);
        kept.sort_by(|a, b| a.path.cmp(&b.path));
        // Folders mien made that nothing of mien's needs any more go if they are empty.
        let needed: BTreeSet<String> = folders
            .iter()
            .filter(|f| kept.iter().any(|e| e.path.starts_with(&format!("{f}/"))))
            .cloned()
            .collect();
        for folder in folders.iter().rev() {
            if !needed.contains(folder) {
                let _ = std::fs::remove_dir(self.root.join(folder));
            }
        }
        let folders: BTreeSet<String> = folders
            .into_iter()
            .filter(|f| self.root.join(f).is_dir())
            .collect();
        let final_manifest = Manifest {
            version: MANIFEST_VERSION,
            written_by: written_by(),
            files: kept,
            folders,
            staging: None,
        };
        final_manifest.write(&self.root)?;
        let _ = std::fs::remove_dir_all(&self.staging);
        self.committed = true;
        Ok(())
    }
}

impl Drop for OutputFolder {
    /// A run that did not commit leaves nothing behind: its staging folder goes, and the
    /// output folder too when this run created it.
    fn drop(&mut self) {
        if self.committed {
            return;
        }
        let _ = std::fs::remove_dir_all(&self.staging);
        let _ = match &self.previous_manifest {
            Some(bytes) => atomic_file::replace(&self.root.join(MARKER), bytes),
            None => std::fs::remove_file(self.root.join(MARKER)).map_err(CliError::internal),
        };
        if self.created_root {
            let _ = std::fs::remove_dir(&self.root);
        }
    }
}

fn written_by() -> String {
    format!("mien {}", env!("CARGO_PKG_VERSION"))
}

/// The FNV-1a 64-bit hash of `bytes`, as 16 hex digits.
fn fnv1a64_hex(bytes: &[u8]) -> String {
    let mut hasher = Fnv1a64::default();
    hasher.update(bytes);
    format!("{:016x}", hasher.0)
}

/// The FNV-1a 64-bit hash, fed in pieces.
struct Fnv1a64(u64);

impl Default for Fnv1a64 {
    fn default() -> Self {
        Fnv1a64(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv1a64 {
    fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

/// A writer that counts and hashes what passes through it.
struct HashingWriter<W: Write> {
    inner: W,
    bytes: u64,
    hash: Fnv1a64,
}

impl<W: Write> HashingWriter<W> {
    fn new(inner: W) -> Self {
        HashingWriter {
            inner,
            bytes: 0,
            hash: Fnv1a64::default(),
        }
    }

    fn finish(self) -> (u64, String) {
        (self.bytes, format!("{:016x}", self.hash.0))
    }
}

impl<W: Write> Write for HashingWriter<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.hash.update(&buf[..n]);
        self.bytes += n as u64;
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("mien-output-folder-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    fn run(dir: &Path, command: &'static str, force: bool, files: &[(&str, &str)]) {
        let mut out = OutputFolder::open(dir, command, force, &FileAccess::unrestricted()).unwrap();
        for (rel, text) in files {
            out.write(rel, text.as_bytes()).unwrap();
        }
        out.commit().unwrap();
    }

    fn read(dir: &Path, rel: &str) -> String {
        std::fs::read_to_string(dir.join(rel)).unwrap()
    }

    #[test]
    fn a_run_replaces_its_own_files_and_drops_its_stale_ones() {
        let dir = scratch("own");
        run(
            &dir,
            "render",
            false,
            &[("frames/000000.png", "a"), ("frames/000001.png", "b")],
        );
        run(&dir, "render", false, &[("frames/000000.png", "c")]);
        assert_eq!(read(&dir, "frames/000000.png"), "c");
        assert!(
            !dir.join("frames/000001.png").exists(),
            "a stale frame goes"
        );
        let staging: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().starts_with(STAGING_PREFIX))
            .collect();
        assert!(staging.is_empty(), "no staging folder is left");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn commands_sharing_a_folder_replace_only_their_own_files() {
        let dir = scratch("shared");
        run(
            &dir,
            "render",
            false,
            &[
                ("frames/000000.png", "f"),
                ("contact.png", "c"),
                ("channels.csv", "r"),
            ],
        );
        run(
            &dir,
            "bake",
            false,
            &[("animation.glb", "g"), ("channels.csv", "b")],
        );
        assert_eq!(read(&dir, "frames/000000.png"), "f");
        assert_eq!(read(&dir, "contact.png"), "c");
        assert_eq!(read(&dir, "channels.csv"), "b");
        run(
            &dir,
            "render",
            false,
            &[("frames/000000.png", "f2"), ("contact.png", "c2")],
        );
        assert_eq!(read(&dir, "animation.glb"), "g", "the bake's file stays");
        assert_eq!(
            read(&dir, "channels.csv"),
            "b",
            "the bake owns channels.csv now"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_users_files_and_folders_are_never_touched() {
        let dir = scratch("user");
        std::fs::create_dir_all(dir.join("notes")).unwrap();
        std::fs::write(dir.join("mine.txt"), "keep").unwrap();
        std::fs::write(dir.join("notes/n.txt"), "keep").unwrap();
        assert!(
            OutputFolder::open(&dir, "bake", false, &FileAccess::unrestricted()).is_err(),
            "a folder mien did not write is refused"
        );
        run(&dir, "bake", true, &[("animation.glb", "g")]);
        // The folder is marked now; runs without --force still touch only mien's files.
        std::fs::create_dir_all(dir.join("frames")).unwrap();
        std::fs::write(dir.join("frames/user.png"), "keep").unwrap();
        run(&dir, "bake", false, &[("animation.glb", "g2")]);
        run(&dir, "render", false, &[("frames/000000.png", "f")]);
        run(&dir, "render", false, &[("contact.png", "c")]);
        assert_eq!(read(&dir, "mine.txt"), "keep");
        assert_eq!(read(&dir, "notes/n.txt"), "keep");
        assert_eq!(
            read(&dir, "frames/user.png"),
            "keep",
            "a folder mien did not create stays"
        );
        assert!(!dir.join("frames/000000.png").exists());
        // A file of the user's with an output's name is refused, even with --force.
        std::fs::write(dir.join("channels.csv"), "user's").unwrap();
        let mut out = OutputFolder::open(&dir, "bake", true, &FileAccess::unrestricted()).unwrap();
        assert!(out.write("channels.csv", b"x").is_err());
        drop(out);
        assert_eq!(read(&dir, "channels.csv"), "user's");
        // A file mien wrote that the user then edited is theirs.
        std::fs::write(dir.join("animation.glb"), "edited").unwrap();
        let mut out = OutputFolder::open(&dir, "bake", false, &FileAccess::unrestricted()).unwrap();
        assert!(out.write("animation.glb", b"x").is_err());
        drop(out);
        assert_eq!(read(&dir, "animation.glb"), "edited");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_planted_or_foreign_marker_is_no_manifest() {
        let dir = scratch("planted");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("mine.txt"), "keep").unwrap();
        for planted in [
            OLD_MARKER_TEXT.to_owned(),
            r#"{"version":1,"written_by":"x","files":[{"path":"../mine.txt","command":"bake","bytes":4,"fnv1a64":"0"}],"folders":[]}"#.to_owned(),
        ] {
            std::fs::write(dir.join(MARKER), planted).unwrap();
            assert!(OutputFolder::open(&dir, "bake", false, &FileAccess::unrestricted()).is_err());
        }
        // --force does not replace a marker mien did not write.
        assert!(OutputFolder::open(&dir, "bake", true, &FileAccess::unrestricted()).is_err());
        // An earlier mien's marker is replaced under --force.
        std::fs::write(dir.join(MARKER), OLD_MARKER_TEXT).unwrap();
        run(&dir, "bake", true, &[("channels.csv", "c")]);
        // A well-formed manifest naming the user's file with other bytes owns nothing.
        std::fs::write(
            dir.join(MARKER),
            r#"{"version":1,"written_by":"x","files":[{"path":"mine.txt","command":"bake","bytes":4,"fnv1a64":"0000000000000000"}],"folders":[]}"#,
        )
        .unwrap();
        run(&dir, "bake", false, &[("animation.glb", "g")]);
        assert_eq!(read(&dir, "mine.txt"), "keep");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_failed_run_leaves_the_folder_as_it_was() {
        let dir = scratch("failed");
        run(&dir, "bake", false, &[("animation.glb", "old")]);
        let before = read(&dir, MARKER);
        let mut out = OutputFolder::open(&dir, "bake", false, &FileAccess::unrestricted()).unwrap();
        out.write("animation.glb", b"new").unwrap();
        let failed = out.write_with("channels.csv", |_| {
            Err(std::io::Error::other("No space left on device"))
        });
        assert!(failed.is_err());
        drop(out);
        assert_eq!(read(&dir, "animation.glb"), "old");
        assert_eq!(read(&dir, MARKER), before);
        assert!(!dir.join("channels.csv").exists());
        let left: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(left.len(), 2, "only the file and the manifest: {left:?}");
        // A new folder that a run failed in is gone again.
        let fresh = dir.join("fresh");
        let out = OutputFolder::open(&fresh, "bake", false, &FileAccess::unrestricted()).unwrap();
        drop(out);
        assert!(!fresh.exists());
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(
            default_for(Path::new("timelines/greeting.ron")),
            PathBuf::from("out/greeting")
        );
    }
}
