//! A folder that every path a run reads or writes must stay inside.

use std::path::{Component, Path, PathBuf};

use crate::{FileError, shown};

/// A folder, resolved once; paths are checked against it after their links are followed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sandbox {
    root: PathBuf,
}

impl Sandbox {
    /// The sandbox `dir`, which must be an existing folder.
    pub fn new(dir: &Path) -> Result<Sandbox, FileError> {
        let root = std::fs::canonicalize(dir).map_err(|e| FileError::Io {
            path: shown(dir),
            what: "the sandbox folder".to_owned(),
            message: e.to_string(),
        })?;
        if !root.is_dir() {
            return Err(FileError::NotAFolder { path: shown(dir) });
        }
        Ok(Sandbox { root })
    }

    /// The sandbox folder, resolved.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// Resolves `path` (following every link; for a path that does not exist yet, its
    /// deepest existing ancestor) and checks that it lies inside the sandbox.
    pub fn check(&self, path: &Path) -> Result<PathBuf, FileError> {
        let resolved = resolve(path).map_err(|e| FileError::Io {
            path: shown(path),
            what: "the path".to_owned(),
            message: format!("cannot resolve it: {e}"),
        })?;
        if resolved.starts_with(&self.root) {
            Ok(resolved)
        } else {
            Err(FileError::OutsideSandbox {
                path: shown(path),
                resolved: shown(&resolved),
                sandbox: shown(&self.root),
            })
        }
    }
}

/// `path` made absolute with every link followed; the part that does not exist yet is
/// appended to its deepest existing ancestor, with `.` dropped and `..` taken literally
/// (applied to the resolved ancestor, as the system will).
fn resolve(path: &Path) -> std::io::Result<PathBuf> {
    let absolute = if path.is_absolute() {
        path.to_path_buf()
    } else {
        std::env::current_dir()?.join(path)
    };
    let mut existing = absolute.as_path();
    let mut rest: Vec<Component> = Vec::new();
    loop {
        match std::fs::canonicalize(existing) {
            Ok(mut resolved) => {
                for c in rest.iter().rev() {
                    match c {
                        Component::ParentDir => {
                            resolved.pop();
                        }
                        Component::CurDir => {}
                        other => resolved.push(other.as_os_str()),
                    }
                }
                return Ok(resolved);
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let Some(parent) = existing.parent() else {
                    return Err(e);
                };
                if let Some(last) = existing.components().next_back() {
                    rest.push(last);
                }
                existing = parent;
            }
            Err(e) => return Err(e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("mien-sandbox-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("inside")).unwrap();
        dir
    }

    #[test]
    fn paths_inside_pass_and_paths_outside_fail() {
        let dir = scratch("basic");
        let sandbox = Sandbox::new(&dir.join("inside")).unwrap();
        std::fs::write(dir.join("inside/a.txt"), b"a").unwrap();
        std::fs::write(dir.join("outside.txt"), b"b").unwrap();
        assert!(sandbox.check(&dir.join("inside/a.txt")).is_ok());
        assert!(sandbox.check(&dir.join("inside/new/file.png")).is_ok());
        assert!(sandbox.check(&dir.join("outside.txt")).is_err());
        assert!(sandbox.check(&dir.join("inside/../outside.txt")).is_err());
        assert!(sandbox.check(&dir.join("inside/new/../../x")).is_err());
        assert!(sandbox.check(Path::new("/")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn links_are_followed_before_the_check() {
        let dir = scratch("links");
        let sandbox = Sandbox::new(&dir.join("inside")).unwrap();
        std::fs::write(dir.join("secret.txt"), b"s").unwrap();
        std::os::unix::fs::symlink(dir.join("secret.txt"), dir.join("inside/link.txt")).unwrap();
        std::os::unix::fs::symlink(&dir, dir.join("inside/up")).unwrap();
        let err = sandbox.check(&dir.join("inside/link.txt")).unwrap_err();
        assert!(matches!(err, FileError::OutsideSandbox { .. }), "{err}");
        assert!(sandbox.check(&dir.join("inside/up/new.txt")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
