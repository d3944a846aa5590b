//! Why a file could not be read or a path may not be used.

/// A file that could not be read, or a path that may not be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FileError {
    /// The path names nothing.
    #[error("{path}: cannot read {what}: no such file")]
    NotFound {
        /// The path, as shown.
        path: String,
        /// What kind of file was expected ("the timeline").
        what: String,
    },
    /// The path names something other than a regular file.
    #[error(
        "{path}: cannot read {what}: it is {kind}, not a regular file (mien reads only regular files)"
    )]
    NotAFile {
        /// The path, as shown.
        path: String,
        /// What kind of file was expected.
        what: String,
        /// What it is: "a folder", "a FIFO (named pipe)", "a device", "a socket".
        kind: &'static str,
    },
    /// The path names something other than a folder where a folder is needed.
    #[error("{path}: not a folder")]
    NotAFolder {
        /// The path, as shown.
        path: String,
    },
    /// The file is larger than files of its kind may be.
    #[error("{path}: cannot read {what}: it is {size} bytes, over the limit of {limit} bytes")]
    TooLarge {
        /// The path, as shown.
        path: String,
        /// Its size in bytes.
        size: u64,
        /// The limit in bytes.
        limit: u64,
        /// What kind of file it is ("a timeline", "the face").
        what: String,
    },
    /// The path leaves the sandbox (after links are followed).
    #[error("{path}: leaves the sandbox {sandbox} (it resolves to {resolved})")]
    OutsideSandbox {
        /// The path, as shown.
        path: String,
        /// Where it leads.
        resolved: String,
        /// The sandbox folder.
        sandbox: String,
    },
    /// The operating system refused, or the path is not one mien reads.
    #[error("{path}: cannot read {what}: {message}")]
    Io {
        /// The path, as shown.
        path: String,
        /// What kind of file it is.
        what: String,
        /// The system's message, or why the path is refused.
        message: String,
    },
}
