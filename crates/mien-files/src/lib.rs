//! Reading the user's files safely, and keeping every path inside a sandbox.
//!
//! Every file mien reads goes through [`FileAccess::read`]: only regular files (a FIFO
//! would hang, a device never ends), at most a stated number of bytes (checked before
//! anything is allocated for the contents), and, with a [`Sandbox`], only inside its
//! folder after symbolic links are followed. Output paths are checked against the same
//! sandbox with [`FileAccess::check_write`].
//!
//! ```
//! use mien_files::{FileAccess, Sandbox};
//!
//! let dir = std::env::temp_dir();
//! let access = FileAccess::sandboxed(Sandbox::new(&dir).unwrap());
//! assert!(access.check_read(std::path::Path::new("/etc/hostname")).is_err());
//! ```

mod access;
mod error;
mod sandbox;

pub use access::FileAccess;
pub use error::FileError;
pub use sandbox::Sandbox;

/// The display form of a path in messages: control characters escaped.
pub fn shown(path: &std::path::Path) -> String {
    mien_core::escape_control(&path.display().to_string())
}
