//! Reading input files: regular files only, bounded in size, inside the sandbox if any.

use std::io::Read as _;
use std::path::{Path, PathBuf};

use crate::{FileError, Sandbox, shown};

/// How a run may touch the file system: everywhere, or only inside a [`Sandbox`].
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct FileAccess {
    sandbox: Option<Sandbox>,
}

impl FileAccess {
    /// Access everywhere the user can reach (the default).
    pub fn unrestricted() -> FileAccess {
        FileAccess { sandbox: None }
    }

    /// Access only inside `sandbox`.
    pub fn sandboxed(sandbox: Sandbox) -> FileAccess {
        FileAccess {
            sandbox: Some(sandbox),
        }
    }

    /// The sandbox, if there is one.
    pub fn sandbox(&self) -> Option<&Sandbox> {
        self.sandbox.as_ref()
    }

    /// Checks that `path` may be read: inside the sandbox, if any. Returns the path to
    /// open (resolved when sandboxed, so a link cannot be swapped between check and open).
    pub fn check_read(&self, path: &Path) -> Result<PathBuf, FileError> {
        match &self.sandbox {
            Some(s) => s.check(path),
            None => Ok(path.to_path_buf()),
        }
    }

    /// Checks that `path` may be written or created: inside the sandbox, if any.
    pub fn check_write(&self, path: &Path) -> Result<PathBuf, FileError> {
        self.check_read(path)
    }

    /// Reads the regular file `path`, of at most `limit` bytes (`what` names the kind of
    /// file in the error, e.g. "a timeline").
    pub fn read(&self, path: &Path, limit: u64, what: &str) -> Result<Vec<u8>, FileError> {
        let open_path = self.check_read(path)?;
        let io = |e: std::io::Error| {
            if e.kind() == std::io::ErrorKind::NotFound {
                FileError::NotFound {
                    path: shown(path),
                    what: what.to_owned(),
                }
            } else {
                FileError::Io {
                    path: shown(path),
                    what: what.to_owned(),
                    message: e.to_string(),
                }
            }
        };
        // Look before opening: opening a FIFO for reading blocks until a writer comes.
        let meta = std::fs::metadata(&open_path).map_err(io)?;
        if let Some(kind) = special_kind(&meta) {
            return Err(FileError::NotAFile {
                path: shown(path),
                what: what.to_owned(),
                kind,
            });
        }
        let file = std::fs::File::open(&open_path).map_err(io)?;
        let meta = file.metadata().map_err(io)?;
        if let Some(kind) = special_kind(&meta) {
            return Err(FileError::NotAFile {
                path: shown(path),
                what: what.to_owned(),
                kind,
            });
        }
        let too_large = |size: u64| FileError::TooLarge {
            path: shown(path),
            size,
            limit,
            what: what.to_owned(),
        };
        if meta.len() > limit {
            return Err(too_large(meta.len()));
        }
        let mut bytes = Vec::with_capacity(meta.len() as usize);
        file.take(limit + 1).read_to_end(&mut bytes).map_err(io)?;
        if bytes.len() as u64 > limit {
            return Err(too_large(bytes.len() as u64));
        }
        Ok(bytes)
    }

    /// Reads the regular file `path` as text (UTF-8, with invalid bytes replaced), of at
    /// most [`mien_core::limits::MAX_TEXT_BYTES`] bytes.
    pub fn read_text(&self, path: &Path, what: &str) -> Result<String, FileError> {
        let bytes = self.read(path, mien_core::limits::MAX_TEXT_BYTES, what)?;
        Ok(match String::from_utf8(bytes) {
            Ok(text) => text,
            Err(e) => String::from_utf8_lossy(e.as_bytes()).into_owned(),
        })
    }
}

impl FileAccess {
    /// Reads the file that `uri` names relative to the file `beside` (as glTF buffers and
    /// images are named): percent-decoded, a relative path of plain names only — no
    /// scheme, no absolute path, no backslash — and read as [`FileAccess::read`] does.
    pub fn read_beside(
        &self,
        beside: &Path,
        uri: &str,
        limit: u64,
        what: &str,
    ) -> Result<Vec<u8>, FileError> {
        let relative = percent_decode(uri);
        let refused = |why: &str| FileError::Io {
            path: mien_core::quote_token(uri),
            what: what.to_owned(),
            message: format!("{why}; only data URIs and relative file paths are read"),
        };
        if relative.contains("://") || relative.contains(':') && relative.len() > 1 {
            return Err(refused("a URI with a scheme"));
        }
        if relative.starts_with('/') || relative.contains('\\') {
            return Err(refused("an absolute path"));
        }
        let dir = beside.parent().map(Path::to_path_buf).unwrap_or_default();
        self.read(&dir.join(relative), limit, what)
    }
}

/// `uri` with its `%XX` escapes decoded (invalid UTF-8 replaced).
fn percent_decode(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%'
            && let Some(hex) = uri.get(i + 1..i + 3)
            && let Ok(b) = u8::from_str_radix(hex, 16)
        {
            out.push(b);
            i += 3;
            continue;
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// What a non-regular file is, in words; `None` for a regular file.
fn special_kind(meta: &std::fs::Metadata) -> Option<&'static str> {
    let t = meta.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a folder");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if t.is_char_device() || t.is_block_device() {
            return Some("a device");
        }
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_regular_files_within_their_limit() {
        let dir = std::env::temp_dir().join(format!("mien-files-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("a.txt");
        std::fs::write(&file, b"hello").unwrap();
        let access = FileAccess::unrestricted();
        assert_eq!(access.read(&file, 5, "a test").unwrap(), b"hello");
        let err = access.read(&file, 4, "the test file").unwrap_err();
        assert_eq!(
            err.to_string(),
            format!(
                "{}: cannot read the test file: it is 5 bytes, over the limit of 4 bytes",
                file.display()
            )
        );
        assert!(matches!(
            access.read(&dir, 100, "x"),
            Err(FileError::NotAFile {
                kind: "a folder",
                ..
            })
        ));
        assert!(matches!(
            access.read(&dir.join("missing"), 100, "x"),
            Err(FileError::NotFound { .. })
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn devices_and_fifos_are_refused_without_blocking() {
        let access = FileAccess::unrestricted();
        assert!(matches!(
            access.read(Path::new("/dev/zero"), 100, "x"),
            Err(FileError::NotAFile {
                kind: "a device",
                ..
            })
        ));
        let dir = std::env::temp_dir().join(format!("mien-files-fifo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|s| s.success()) {
            let err = access.read(&fifo, 100, "x").unwrap_err();
            assert!(err.to_string().contains("FIFO"), "{err}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn files_beside_another_are_relative_plain_paths() {
        let dir = std::env::temp_dir().join(format!("mien-files-beside-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("a b.bin"), b"buf").unwrap();
        let face = dir.join("face.gltf");
        let access = FileAccess::unrestricted();
        assert_eq!(
            access.read_beside(&face, "a%20b.bin", 10, "x").unwrap(),
            b"buf"
        );
        assert_eq!(percent_decode("face%20data.bin"), "face data.bin");
        assert_eq!(percent_decode("a%2"), "a%2");
        for bad in ["/etc/passwd", "http://x/a.bin", "c:\\a.bin", "file:a.bin"] {
            assert!(access.read_beside(&face, bad, 10, "x").is_err(), "{bad}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn messages_escape_control_characters_in_paths() {
        let err = FileAccess::unrestricted()
            .read(Path::new("/nonexistent/\u{1b}[2Jx"), 10, "x")
            .unwrap_err();
        assert!(err.to_string().contains("\\u{1b}[2Jx"), "{err}");
    }
}
